// Removing vecsym's tagging (clear.h).
#include "clear.h"

#include <algorithm>
#include <sstream>
#include <string_view>

#include "namespaces.h"
#include "tag_schema.h"
#include "vecsym/document.h"

namespace vecsym {
namespace {

std::vector<pugi::xml_node> elements_preorder(pugi::xml_node root) {
  std::vector<pugi::xml_node> out;
  struct Walker : pugi::xml_tree_walker {
    std::vector<pugi::xml_node>* out_;
    bool for_each(pugi::xml_node& node) override {
      if (node.type() == pugi::node_element) out_->push_back(node);
      return true;
    }
  } walker;
  walker.out_ = &out;
  out.push_back(root);
  root.traverse(walker);
  return out;
}

bool has_prefix(std::string_view name, const std::set<std::string>& prefixes) {
  auto colon = name.find(':');
  return colon != std::string_view::npos && prefixes.count(std::string(name.substr(0, colon)));
}

/// The value of `local` in any of the vecsym prefixes.
pugi::xml_attribute vecsym_attribute(pugi::xml_node node, const std::set<std::string>& prefixes,
                                     std::string_view local) {
  for (const auto& p : prefixes)
    if (auto a = node.attribute(qualify(p, local).c_str())) return a;
  return {};
}

/// A vecsym group may be taken apart when it holds nothing a person added later except a
/// transform (pushed down into its children).
bool ungroupable(pugi::xml_node group, const std::set<std::string>& prefixes,
                 const std::string& inkscape) {
  for (auto a : group.attributes()) {
    std::string_view name = a.name();
    if (name == "id" || name == "transform" || name.substr(0, 6) == "xmlns:" ||
        has_prefix(name, prefixes) || name == qualify(inkscape, "label"))
      continue;
    return false;
  }
  return true;
}

void ungroup(pugi::xml_node group) {
  pugi::xml_node parent = group.parent();
  std::string transform = group.attribute("transform").value();
  while (pugi::xml_node child = group.first_child()) {
    if (!transform.empty() && child.type() == pugi::node_element) {
      pugi::xml_attribute t = child.attribute("transform");
      std::string combined = transform;
      if (t && *t.value()) combined += std::string(" ") + t.value();
      if (!t) t = child.append_attribute("transform");
      t.set_value(combined.c_str());
    }
    parent.insert_move_before(child, group);
  }
  parent.remove_child(group);
}

void collect_ids(pugi::xml_node node, std::set<std::string>& out) {
  for (auto n : elements_preorder(node))
    if (auto id = n.attribute("id")) out.insert(id.value());
}

}  // namespace

ClearResult clear_tagging(pugi::xml_document& xml) {
  ClearResult result;
  pugi::xml_node root = xml.document_element();
  if (!root) return result;
  std::vector<pugi::xml_node> all = elements_preorder(root);

  std::set<std::string> prefixes;
  for (auto node : all)
    if (auto p = declared_prefix(node, kVecsymNamespace)) prefixes.insert(*p);
  if (prefixes.empty()) return result;
  result.changed_ = true;
  std::string inkscape = declared_prefix(root, kInkscapeNamespace).value_or("inkscape");

  // 1. The overlay.
  std::vector<pugi::xml_node> overlays, groups;
  for (auto node : all) {
    std::string_view role = vecsym_attribute(node, prefixes, tag::kRole).value();
    if (role == tag::kRoleOverlay) overlays.push_back(node);
    else if (role == tag::kRoleElement || role == tag::kRoleArrangement) groups.push_back(node);
  }
  // Overlays nested in one another (not written by vecsym, but possible after hand edits).
  std::vector<pugi::xml_node> kept_groups;
  for (auto group : groups) {
    bool inside_overlay = false;
    for (auto o : overlays)
      for (auto p = group.parent(); p; p = p.parent())
        if (p == o) inside_overlay = true;
    if (!inside_overlay) kept_groups.push_back(group);
  }
  for (auto o : overlays) {
    bool nested = false;
    for (auto p = o.parent(); p; p = p.parent())
      for (auto other : overlays)
        if (p == other) nested = true;
    if (nested) continue;
    collect_ids(o, result.removed_);
    o.parent().remove_child(o);
  }

  // 2. Groups vecsym created, innermost first (reverse pre-order).
  std::reverse(kept_groups.begin(), kept_groups.end());
  for (auto group : kept_groups) {
    if (!ungroupable(group, prefixes, inkscape)) continue;
    std::string id = group.attribute("id").value();
    std::vector<std::string> members;
    for (auto child : group.children()) {
      if (child.type() != pugi::node_element) continue;
      std::string child_id = child.attribute("id").value();
      if (child_id.empty()) continue;
      auto nested = result.members_.find(child_id);
      if (nested != result.members_.end())
        members.insert(members.end(), nested->second.begin(), nested->second.end());
      else
        members.push_back(child_id);
    }
    if (!id.empty()) result.members_[id] = std::move(members);
    ungroup(group);
  }

  // 3. Attributes, ids vecsym added, namespace declarations.
  std::set<std::string> declared_by_us;
  if (auto declared = vecsym_attribute(root, prefixes, tag::kDeclared)) {
    std::istringstream in(declared.value());
    for (std::string p; in >> p;) declared_by_us.insert(p);
  }
  for (auto node : elements_preorder(root)) {
    if (auto added = vecsym_attribute(node, prefixes, tag::kAddedId)) {
      if (std::string_view(added.value()) == "empty")
        node.attribute("id").set_value("");
      else
        node.remove_attribute("id");
    }
    for (pugi::xml_attribute a = node.first_attribute(); a;) {
      pugi::xml_attribute next = a.next_attribute();
      std::string_view name = a.name();
      bool ours = has_prefix(name, prefixes);
      if (name.substr(0, 6) == "xmlns:") {
        std::string p(name.substr(6));
        ours = prefixes.count(p) || (node == root && declared_by_us.count(p));
      }
      if (ours) node.remove_attribute(a);
      a = next;
    }
    // Elements in our namespace (vecsym writes none, but they are ours by definition).
    for (pugi::xml_node child = node.first_child(); child;) {
      pugi::xml_node next = child.next_sibling();
      if (child.type() == pugi::node_element && has_prefix(child.name(), prefixes))
        node.remove_child(child);
      child = next;
    }
  }
  return result;
}

std::vector<std::string> carry_selection(const std::vector<std::string>& ids,
                                         const ClearResult& cleared) {
  std::vector<std::string> out;
  auto add = [&](const std::string& id) {
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  for (const auto& id : ids) {
    if (cleared.removed_.count(id)) continue;
    auto group = cleared.members_.find(id);
    if (group == cleared.members_.end()) add(id);
    else for (const auto& m : group->second) add(m);
  }
  return out;
}

}  // namespace vecsym
