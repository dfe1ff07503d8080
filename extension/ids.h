#pragma once
/// Fresh XML ids that never collide with an id already in the document (docs/design
/// "SVG written back — invariants").
#include <string>
#include <string_view>
#include <unordered_set>

#include <pugixml.hpp>

namespace vecsym {

class IdAllocator {
 public:
  /// Collects every `id` attribute under `root` (the document, or its root element).
  explicit IdAllocator(pugi::xml_node root);
  /// `base` if unused, else `base-2`, `base-3`, …; the result is marked as used.
  std::string make(std::string_view base);
  bool used(const std::string& id) const { return used_.count(id) != 0; }

 private:
  std::unordered_set<std::string> used_;
};

}  // namespace vecsym
