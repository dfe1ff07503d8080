// Brushing a tagged arrangement along a drawn path (edit_document.h, paper §5.1, Fig. 13).
#include <algorithm>
#include <set>

#include <2geom/pathvector.h>

#include "edit_document.h"
#include "edit_record.h"
#include "ids.h"
#include "namespaces.h"
#include "svg_values.h"
#include "tag_schema.h"
#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym {
namespace {

constexpr const char* kXlinkNamespace = "http://www.w3.org/1999/xlink";

/// A drawn shape that no detection owns: no vecsym tag on it or on an ancestor.
bool untagged(pugi::xml_node n, const VecsymNames& names) {
  for (; n && n.type() == pugi::node_element; n = n.parent())
    if (!names.get(n, tag::kRole).empty() || !names.get(n, tag::kElement).empty() ||
        !names.get(n, tag::kShows).empty())
      return false;
  return true;
}

/// Largest N of the ids "<prefix>N" written in `local` anywhere in the document.
int largest_number(pugi::xml_node root, const VecsymNames& names, const char* local, char prefix) {
  int best = 0;
  std::vector<pugi::xml_node> stack{root};
  while (!stack.empty()) {
    pugi::xml_node n = stack.back();
    stack.pop_back();
    for (const auto& w : split_words(names.get(n, local))) {
      if (w.size() > 1 && w[0] == prefix && std::all_of(w.begin() + 1, w.end(), ::isdigit))
        best = std::max(best, std::stoi(w.substr(1)));
    }
    for (auto c : n.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  return best;
}

/// Strip vecsym attributes from a copied subtree and give every id in it a fresh one.
void make_copy_independent(pugi::xml_node copy, const std::string& vecsym_colon, IdAllocator& ids) {
  std::vector<pugi::xml_node> stack{copy};
  while (!stack.empty()) {
    pugi::xml_node n = stack.back();
    stack.pop_back();
    for (pugi::xml_attribute a = n.first_attribute(); a;) {
      pugi::xml_attribute next = a.next_attribute();
      if (std::string_view(a.name()).rfind(vecsym_colon, 0) == 0) n.remove_attribute(a);
      a = next;
    }
    if (auto id = n.attribute("id")) id.set_value(ids.make(id.value()).c_str());
    for (auto c : n.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
}

}  // namespace

std::string brush_path_id(const pugi::xml_document& xml, const std::vector<std::string>& ids) {
  pugi::xml_node root = xml.document_element();
  const VecsymNames names(root);
  const std::map<std::string, pugi::xml_node> by_id = nodes_by_id(root);
  std::vector<std::string> found;
  for (const std::string& id : ids)
    if (auto n = by_id.find(id); n != by_id.end() && is_shape(n->second) && untagged(n->second, names))
      found.push_back(id);
  // Before detection the artwork is untagged too: the path is the last one selected.
  return found.empty() ? std::string() : found.back();
}

Expected<int> brush_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                             const BrushDocumentOptions& options) {
  pugi::xml_node root = xml.document_element();
  const VecsymNames names(root);
  const std::map<std::string, pugi::xml_node> by_id = nodes_by_id(root);
  std::vector<pugi::xml_node> drawn;
  const std::string path_id = options.path_id_.empty() ? brush_path_id(xml, ids) : options.path_id_;
  if (auto n = by_id.find(path_id); !path_id.empty() && n != by_id.end() && is_shape(n->second))
    drawn.push_back(n->second);
  if (drawn.size() != 1)
    return Error{"select one arrangement (or one element or mirrored pair of it) and one path to brush along"};
  std::vector<std::string> source_ids;
  for (const std::string& id : ids)
    if (id != drawn[0].attribute("id").value()) source_ids.push_back(id);
  if (source_ids.empty()) return 0;
  const std::vector<RecordArrangement> arrangements = read_arrangements(root, names);
  const std::vector<Picked> picked = pick(arrangements, source_ids, root, names);
  if (picked.empty()) return 0;
  const RecordArrangement& source = arrangements[picked.front().arrangement_];

  // The drawn path in root user space.
  auto to_root = parent_to_root(drawn[0]);
  if (!to_root) return to_root.error();
  const Geom::PathVector geometry = element_geometry(drawn[0]) * (own_transform(drawn[0]) * *to_root);
  if (geometry.empty() || geometry[0].size() == 0) return Error{"the path to brush along has no length"};
  const Geom::Path& path = geometry[0];

  BrushOptions brush;
  brush.prototype_ = picked.front().element_.value_or(0);
  brush.count_ = options.count_;
  const BrushResult result = brush_along_path(source.arrangement_, path, path.closed(), brush);
  if (result.copies_.empty()) return Error{"the path is too short for one copy"};
  for (const BrushCopy& c : result.copies_)
    if (source.elements_[c.source_].artwork_.empty())
      return Error{"element " + source.elements_[c.source_].id_ + " has no nodes to copy"};

  IdAllocator id_maker(root);
  bool added = false;
  const std::string xlink = ensure_prefix(root, kXlinkNamespace, "xlink", &added);
  const std::string aid = "a" + std::to_string(largest_number(root, names, tag::kArrangement, 'a') + 1);
  const int first_element = largest_number(root, names, tag::kElement, 'e') + 1;

  const std::string g_name = qualify(names.svg_prefix(), "g");
  pugi::xml_node group = drawn[0].parent().insert_child_after(g_name.c_str(), drawn[0]);
  group.append_attribute("id").set_value(id_maker.make("vecsym-" + aid).c_str());
  group.append_attribute(names.inkscape("label").c_str())
      .set_value(("Arrangement " + aid + " · " + std::to_string(result.copies_.size()) +
                  " elements · brushed from " + source.id_).c_str());
  const Affine group_inverse = to_root->inverse();

  std::vector<std::string> element_ids, positions, pairs;
  for (std::size_t k = 0; k < result.copies_.size(); ++k) {
    const BrushCopy& copy = result.copies_[k];
    const RecordElement& from = source.elements_[copy.source_];
    const std::string eid = "e" + std::to_string(first_element + static_cast<int>(k));
    element_ids.push_back(eid);
    positions.push_back(format_number(copy.element_.position_));
    pugi::xml_node eg = group.append_child(g_name.c_str());
    eg.append_attribute("id").set_value(id_maker.make("vecsym-" + eid).c_str());
    eg.append_attribute(names.inkscape("label").c_str())
        .set_value(("Element " + eid + " · class " + from.class_).c_str());
    names.set(eg, tag::kRole, tag::kRoleElement);
    names.set(eg, tag::kElement, eid);
    names.set(eg, tag::kClass, from.class_);
    names.set(eg, tag::kArrangement, aid);
    names.set(eg, tag::kPosition, format_number(copy.element_.position_));
    names.set(eg, tag::kCentroid, format_point(copy.element_.centroid_));
    names.set(eg, tag::kLength, format_number(copy.element_.size_));
    for (pugi::xml_node node : from.artwork_) {
      auto node_parent = parent_to_root(node);
      if (!node_parent) return node_parent.error();
      const Affine placed = *node_parent * copy.transform_ * group_inverse;
      if (options.clones_) {
        pugi::xml_node use = eg.append_child(qualify(names.svg_prefix(), "use").c_str());
        std::string target = node.attribute("id").value();
        if (target.empty()) {
          target = id_maker.make("vecsym-" + std::string(local_name(node)));
          node.append_attribute("id").set_value(target.c_str());
        }
        // An id vecsym added would be taken away again by clear; a clone now needs it.
        node.remove_attribute(names(tag::kAddedId).c_str());
        use.append_attribute("id").set_value(id_maker.make(target + "-clone").c_str());
        use.append_attribute(qualify(xlink, "href").c_str()).set_value(("#" + target).c_str());
        use.append_attribute("transform").set_value(precise_matrix(placed).c_str());
      } else {
        pugi::xml_node c = eg.append_copy(node);
        make_copy_independent(c, names(""), id_maker);
        pugi::xml_attribute t = c.attribute("transform");
        if (!t) t = c.append_attribute("transform");
        t.set_value(precise_matrix(own_transform(node) * placed).c_str());
      }
    }
  }
  for (auto [x, y] : result.pairs_) pairs.push_back(element_ids[x] + " " + element_ids[y]);

  names.set(group, tag::kRole, tag::kRoleArrangement);
  names.set(group, tag::kArrangement, aid);
  names.set(group, tag::kKind, to_string(ArrangementKind::kCurvilinear));
  names.set(group, tag::kPath, format_path(path));
  names.set(group, tag::kElements, join(element_ids));
  names.set(group, tag::kPositions, join(positions));
  names.set(group, tag::kClosed, path.closed() ? "true" : "false");
  names.set(group, tag::kSpacingRule, to_string(result.arrangement_.rule_));
  names.set(group, tag::kSpacing, format_number(stored_spacing(result.arrangement_)));
  names.set(group, tag::kScaleStep, format_number(result.arrangement_.scale_step_));
  names.set(group, tag::kMirrored, result.pairs_.empty() ? "false" : "true");
  names.set(group, tag::kPairs, join(pairs, ";"));
  return static_cast<int>(result.copies_.size());
}

}  // namespace vecsym
