#pragma once
/// What the tagging and overlay writers share for one document: the prefixes it uses for each
/// namespace, the id allocator, and which arrangement each element belongs to.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "ids.h"
#include "namespaces.h"
#include "vecsym/pipeline.h"

namespace vecsym {

struct ArrangementSlot {
  std::size_t arrangement_ = 0;  ///< index into Detection::arrangements_
  std::size_t entry_ = 0;        ///< index into its elements_/positions_
};

class TagContext {
 public:
  /// Resolves (and declares on the root where missing) the vecsym, inkscape and sodipodi
  /// prefixes; records the declarations it added in vecsym:declared.
  TagContext(pugi::xml_node root, const Detection& detection);

  std::string svg(std::string_view local) const { return qualify(svg_, local); }
  std::string inkscape(std::string_view local) const { return qualify(inkscape_, local); }
  std::string sodipodi(std::string_view local) const { return qualify(sodipodi_, local); }
  std::string vecsym(std::string_view local) const { return qualify(vecsym_, local); }

  /// Set vecsym:`local` = value.
  void set(pugi::xml_node node, std::string_view local, const std::string& value) const;
  /// Append `value` to the space-separated list vecsym:`local`.
  void append(pugi::xml_node node, std::string_view local, const std::string& value) const;
  /// A child element `local` (SVG namespace) with a fresh id derived from `id_base`.
  pugi::xml_node add_svg_child(pugi::xml_node parent, std::string_view local,
                               std::string_view id_base);
  /// The node's id, giving it a fresh one (marked vecsym:added-id) when it has none.
  std::string ensure_id(pugi::xml_node node);

  IdAllocator& ids() { return ids_; }
  /// First arrangement that lists element `e`, if any.
  const std::optional<ArrangementSlot>& slot(std::size_t element) const { return slots_[element]; }

 private:
  std::string svg_, inkscape_, sodipodi_, vecsym_;
  IdAllocator ids_;
  std::vector<std::optional<ArrangementSlot>> slots_;
};

/// What an arrangement's label and overlay caption say after its id: "12 elements · spacing
/// 40.2" ("groups" when every element is a group of symbols, "× size" for proportional spacing).
std::string arrangement_caption(const Arrangement& arrangement, const Elements& elements);

}  // namespace vecsym
