// Shared state of the SVG writers (tag_context.h).
#include "tag_context.h"

#include <algorithm>
#include <cstdio>

#include "tag_schema.h"
#include "vecsym/document.h"

namespace vecsym {

TagContext::TagContext(pugi::xml_node root, const Detection& detection)
    : svg_(element_prefix(root)), ids_(root), slots_(detection.elements_.elements_.size()) {
  std::vector<std::string> declared;
  bool added = false;
  vecsym_ = ensure_prefix(root, kVecsymNamespace, tag::kPreferredPrefix, &added);
  added = false;
  inkscape_ = ensure_prefix(root, kInkscapeNamespace, "inkscape", &added);
  if (added) declared.push_back(inkscape_);
  added = false;
  sodipodi_ = ensure_prefix(root, kSodipodiNamespace, "sodipodi", &added);
  if (added) declared.push_back(sodipodi_);
  std::string list;
  for (const auto& p : declared) list += (list.empty() ? "" : " ") + p;
  if (!list.empty()) set(root, tag::kDeclared, list);

  for (std::size_t a = 0; a < detection.arrangements_.size(); ++a) {
    const auto& elements = detection.arrangements_[a].elements_;
    for (std::size_t k = 0; k < elements.size(); ++k)
      if (elements[k] < slots_.size() && !slots_[elements[k]]) slots_[elements[k]] = ArrangementSlot{a, k};
  }
}

void TagContext::set(pugi::xml_node node, std::string_view local, const std::string& value) const {
  std::string name = vecsym(local);
  pugi::xml_attribute a = node.attribute(name.c_str());
  if (!a) a = node.append_attribute(name.c_str());
  a.set_value(value.c_str());
}

void TagContext::append(pugi::xml_node node, std::string_view local, const std::string& value) const {
  std::string name = vecsym(local);
  pugi::xml_attribute a = node.attribute(name.c_str());
  if (!a) {
    node.append_attribute(name.c_str()).set_value(value.c_str());
    return;
  }
  a.set_value((std::string(a.value()) + " " + value).c_str());
}

pugi::xml_node TagContext::add_svg_child(pugi::xml_node parent, std::string_view local,
                                         std::string_view id_base) {
  pugi::xml_node child = parent.append_child(svg(local).c_str());
  child.append_attribute("id").set_value(ids_.make(id_base).c_str());
  return child;
}

std::string TagContext::ensure_id(pugi::xml_node node) {
  if (auto id = node.attribute("id"); id && *id.value()) return id.value();
  std::string id = ids_.make("vecsym-" + std::string(local_name(node)));
  pugi::xml_attribute a = node.attribute("id");
  // An empty id="" the user wrote must come back on clear: added-id="empty" says so.
  const bool had_empty = static_cast<bool>(a);
  if (!a) a = node.append_attribute("id");
  a.set_value(id.c_str());
  set(node, tag::kAddedId, had_empty ? "empty" : "1");
  return id;
}

std::string arrangement_caption(const Arrangement& a, const Elements& elements) {
  const bool groups = std::all_of(a.elements_.begin(), a.elements_.end(), [&](std::size_t e) {
    return e < elements.elements_.size() && !elements.elements_[e].members_.empty();
  });
  // As a designer reads a length: about three significant digits, no exponent.
  const double v = std::abs(a.spacing_);
  char spacing[32];
  std::snprintf(spacing, sizeof spacing, v >= 100 ? "%.0f" : v >= 10 ? "%.1f" : "%.2f", a.spacing_);
  std::string number = spacing;
  if (number.find('.') != std::string::npos) {  // 20.0 reads 20, 1.50 reads 1.5
    number.erase(number.find_last_not_of('0') + 1);
    if (number.back() == '.') number.pop_back();
  }
  std::string text =
      std::to_string(a.elements_.size()) + (groups ? " groups" : " elements") + " · spacing " + number;
  if (a.rule_ == SpacingRule::kProportional) text += " × size";
  return text;
}

}  // namespace vecsym
