// Namespace prefixes (namespaces.h).
#include "namespaces.h"

#include <cstring>

namespace vecsym {

std::optional<std::string> declared_prefix(pugi::xml_node element, std::string_view uri) {
  for (auto a : element.attributes()) {
    std::string_view name = a.name();
    if (name.substr(0, 6) == "xmlns:" && uri == a.value()) return std::string(name.substr(6));
  }
  return std::nullopt;
}

std::string ensure_prefix(pugi::xml_node root, std::string_view uri, std::string_view preferred,
                          bool* added) {
  if (auto p = declared_prefix(root, uri)) return *p;
  std::string prefix(preferred);
  for (int n = 2; root.attribute(("xmlns:" + prefix).c_str()); ++n)
    prefix = std::string(preferred) + std::to_string(n);
  root.append_attribute(("xmlns:" + prefix).c_str()).set_value(std::string(uri).c_str());
  if (added) *added = true;
  return prefix;
}

std::string qualify(std::string_view prefix, std::string_view local) {
  if (prefix.empty()) return std::string(local);
  std::string name(prefix);
  name += ':';
  name += local;
  return name;
}

std::string element_prefix(pugi::xml_node root) {
  std::string_view name = root.name();
  auto colon = name.find(':');
  return colon == std::string_view::npos ? std::string() : std::string(name.substr(0, colon));
}

}  // namespace vecsym
