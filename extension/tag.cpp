// Element and arrangement groups, tags in place, then the overlay (tag.h).
#include "tag.h"

#include <algorithm>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "svg_values.h"
#include "tag_context.h"
#include "tag_schema.h"
#include "vecsym/report.h"

namespace vecsym {
namespace {

using Part = std::pair<std::size_t, int>;  // (scene node, subpath)
using NodeKey = pugi::xml_node_struct*;

/// The artwork nodes one element occupies, and whether it occupies them completely.
struct Placement {
  std::vector<pugi::xml_node> nodes_;  // instance nodes (what a user selects), document order
  bool whole_ = true;                  // every subpath of every node is this element's alone
};

std::map<NodeKey, std::set<Part>> parts_by_instance(const Scene& scene) {
  std::map<NodeKey, std::set<Part>> out;
  for (const auto& c : scene.curves_)
    out[scene.nodes_[c.node_].instance_.internal_object()].insert({c.node_, c.subpath_});
  return out;
}

std::vector<Placement> place_elements(const Detection& d) {
  const Scene& scene = d.scene_;
  auto all_parts = parts_by_instance(scene);
  std::map<NodeKey, int> claims;
  std::vector<std::map<NodeKey, std::set<Part>>> per_element;
  for (const auto& e : d.elements_.elements_) {
    std::map<NodeKey, std::set<Part>> parts;
    for (const auto& src : e.sources_) {
      if (src.node_ >= scene.nodes_.size()) continue;
      NodeKey key = scene.nodes_[src.node_].instance_.internal_object();
      auto& mine = parts[key];
      if (src.subpaths_.empty()) {
        for (const auto& p : all_parts[key])
          if (p.first == src.node_) mine.insert(p);
      } else {
        for (int s : src.subpaths_) mine.insert({src.node_, s});
      }
    }
    for (const auto& [key, _] : parts) ++claims[key];
    per_element.push_back(std::move(parts));
  }
  std::vector<Placement> out;
  for (std::size_t i = 0; i < per_element.size(); ++i) {
    Placement p;
    p.whole_ = d.elements_.elements_[i].whole_subpaths_ && !per_element[i].empty();
    for (const auto& [key, parts] : per_element[i]) {
      p.nodes_.push_back(pugi::xml_node(key));
      if (claims[key] != 1 || parts != all_parts[key]) p.whole_ = false;
    }
    out.push_back(std::move(p));
  }
  return out;
}

/// Pre-order position of every element (document order).
std::map<NodeKey, std::size_t> document_order(pugi::xml_node root) {
  std::map<NodeKey, std::size_t> order;
  struct Walker : pugi::xml_tree_walker {
    std::map<NodeKey, std::size_t>* order_;
    bool for_each(pugi::xml_node& node) override {
      if (node.type() == pugi::node_element) order_->emplace(node.internal_object(), order_->size());
      return true;
    }
  } walker;
  walker.order_ = &order;
  order.emplace(root.internal_object(), 0);
  root.traverse(walker);
  return order;
}

/// `nodes` (one parent, sorted in document order) are consecutive siblings: no other element
/// lies between the first and the last, so a group around them keeps the paint order.
bool consecutive_siblings(const std::vector<pugi::xml_node>& nodes) {
  if (nodes.empty()) return false;
  pugi::xml_node parent = nodes.front().parent();
  if (!parent || local_name(parent) == "switch") return false;
  std::set<NodeKey> wanted;
  for (auto n : nodes) {
    if (n.parent() != parent) return false;
    wanted.insert(n.internal_object());
  }
  std::size_t seen = 0;
  for (pugi::xml_node n = nodes.front(); n; n = n.next_sibling()) {
    if (n.type() == pugi::node_element) {
      if (!wanted.count(n.internal_object())) return false;
      if (++seen == wanted.size()) return true;
    }
  }
  return false;
}

/// Wrap the sibling range [first, last] in a new `<g>` placed where `first` was.
pugi::xml_node wrap(pugi::xml_node first, pugi::xml_node last, TagContext& ctx,
                    std::string_view id_base) {
  pugi::xml_node parent = first.parent();
  pugi::xml_node group = parent.insert_child_before(ctx.svg("g").c_str(), first);
  group.append_attribute("id").set_value(ctx.ids().make(id_base).c_str());
  for (pugi::xml_node n = first; n;) {
    pugi::xml_node next = n.next_sibling();
    group.append_move(n);
    if (n == last) break;
    n = next;
  }
  return group;
}

}  // namespace

bool styles_depend_on_structure(pugi::xml_node root) {
  std::vector<pugi::xml_node> stack{root};
  while (!stack.empty()) {
    pugi::xml_node node = stack.back();
    stack.pop_back();
    if (local_name(node) == "style") {
      std::string css = node.text().get();
      for (auto c : node.children())
        if (c.type() == pugi::node_cdata) css += c.value();
      // Selector text is what lies outside braces (comments removed).
      std::string selectors;
      int depth = 0;
      for (std::size_t i = 0; i < css.size(); ++i) {
        if (css.compare(i, 2, "/*") == 0) {
          auto end = css.find("*/", i + 2);
          if (end == std::string::npos) break;
          i = end + 1;
          continue;
        }
        char ch = css[i];
        if (ch == '{') { ++depth; selectors += ','; continue; }
        if (ch == '}') { --depth; continue; }
        if (depth == 0) selectors += ch;
      }
      std::size_t start = 0;
      while (start <= selectors.size()) {
        auto end = selectors.find(',', start);
        if (end == std::string::npos) end = selectors.size();
        std::string_view s(selectors.data() + start, end - start);
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
        while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
        if (s.find_first_of(" \t\r\n>+~:@") != std::string_view::npos) return true;
        start = end + 1;
      }
    }
    for (auto c : node.children())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  return false;
}

TagSummary tag_document(pugi::xml_document& xml, const Detection& d, const TagOptions& options) {
  TagSummary summary;
  bool found = !d.elements_.elements_.empty() || !d.symmetries_.empty() || !d.arrangements_.empty();
  pugi::xml_node root = xml.document_element();
  if (!found || !root || options.deadline_.expired()) return summary;
  summary.changed_ = true;
  TagContext ctx(root, d);
  const auto& elements = d.elements_.elements_;

  std::vector<Placement> placements = place_elements(d);
  auto order = document_order(root);
  for (auto& p : placements)
    std::sort(p.nodes_.begin(), p.nodes_.end(), [&](pugi::xml_node a, pugi::xml_node b) {
      return order[a.internal_object()] < order[b.internal_object()];
    });
  bool may_group = !styles_depend_on_structure(root);

  // Sources get ids so that the overlay's records can name them.
  for (auto& p : placements)
    for (auto n : p.nodes_) ctx.ensure_id(n);

  // Elements: a group where the nodes are whole and consecutive, attributes in place otherwise.
  // Out of time (the deadline is looked at every kDeadlineStride elements): the elements and
  // arrangements not yet tagged stay untagged, the overlay is not drawn; what is tagged is valid.
  constexpr std::size_t kDeadlineStride = 64;
  std::vector<pugi::xml_node> element_group(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (i % kDeadlineStride == 0 && options.deadline_.expired()) return summary;
    const Placement& p = placements[i];
    std::string eid = element_id(i), cid = class_id(elements[i].class_);
    const auto& slot = ctx.slot(i);
    std::string aid = slot ? d.arrangements_[slot->arrangement_].id_ : std::string();
    if (options.group_elements_ && may_group && p.whole_ && consecutive_siblings(p.nodes_)) {
      pugi::xml_node g = wrap(p.nodes_.front(), p.nodes_.back(), ctx, "vecsym-" + eid);
      g.append_attribute(ctx.inkscape("label").c_str())
          .set_value(("Element " + eid + " · class " + cid).c_str());
      ctx.set(g, tag::kRole, tag::kRoleElement);
      ctx.set(g, tag::kElement, eid);
      ctx.set(g, tag::kClass, cid);
      if (!aid.empty()) ctx.set(g, tag::kArrangement, aid);
      element_group[i] = g;
      ++summary.element_groups_;
    } else {
      for (auto n : p.nodes_) {
        ctx.append(n, tag::kElement, eid);
        ctx.append(n, tag::kClass, cid);
        if (!aid.empty()) ctx.append(n, tag::kArrangement, aid);
      }
      if (!p.nodes_.empty()) ++summary.elements_in_place_;
    }
  }

  // Arrangements: a group of element groups where they are consecutive siblings.
  std::vector<bool> grouped_in_arrangement(elements.size(), false);
  // Position of each child among its parent's children, for the parents met so far: wrapping
  // keeps the relative order of the siblings left, so one pass per parent serves every
  // arrangement under it (a pass per arrangement was quadratic in a flat document).
  std::unordered_map<NodeKey, std::size_t> sibling_index;
  std::unordered_set<NodeKey> indexed;
  for (const auto& a : d.arrangements_) {
    if (options.deadline_.expired()) return summary;
    if (!options.group_arrangements_ || a.elements_.empty()) continue;
    std::vector<pugi::xml_node> groups;
    bool ok = true;
    for (std::size_t e : a.elements_) {
      if (e >= elements.size() || !element_group[e] || grouped_in_arrangement[e]) ok = false;
      else groups.push_back(element_group[e]);
    }
    if (!ok) continue;
    pugi::xml_node parent = groups.front().parent();
    if (indexed.insert(parent.internal_object()).second) {
      std::size_t k = 0;
      for (auto c : parent.children()) sibling_index[c.internal_object()] = k++;
    }
    std::sort(groups.begin(), groups.end(), [&](pugi::xml_node x, pugi::xml_node y) {
      return sibling_index[x.internal_object()] < sibling_index[y.internal_object()];
    });
    if (!consecutive_siblings(groups)) continue;
    pugi::xml_node g = wrap(groups.front(), groups.back(), ctx, "vecsym-" + a.id_);
    std::string label = "Arrangement " + a.id_ + " · " + arrangement_caption(a, d.elements_);
    g.append_attribute(ctx.inkscape("label").c_str()).set_value(label.c_str());
    ctx.set(g, tag::kRole, tag::kRoleArrangement);
    ctx.set(g, tag::kArrangement, a.id_);
    ctx.set(g, tag::kKind, to_string(a.kind_));
    ctx.set(g, tag::kPath, format_path(a.path_));
    for (std::size_t e : a.elements_) grouped_in_arrangement[e] = true;
    ++summary.arrangement_groups_;
  }

  if (options.overlay_ && !options.deadline_.expired()) summary.overlay_items_ = draw_overlay(root, d, ctx, options.overlay_options_);
  return summary;
}

}  // namespace vecsym
