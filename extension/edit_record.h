#pragma once
/// Reading and writing the stored arrangement records (tag_schema.h) for Edit, Brush and Clone:
/// which arrangement and element the user selected, where each element's nodes are, and the
/// coordinate maps needed to write a root-space motion back as a `transform` attribute.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "vecsym/edit.h"
#include "vecsym/error.h"

namespace vecsym {

/// Names in the vecsym namespace as this document spells them (declared on the root if missing).
class VecsymNames {
 public:
  explicit VecsymNames(pugi::xml_node root);
  std::string operator()(const char* local) const;
  std::string inkscape(const char* local) const;
  const std::string& svg_prefix() const { return svg_; }
  /// vecsym:`local` of `node`, or "".
  std::string get(pugi::xml_node node, const char* local) const;
  void set(pugi::xml_node node, const char* local, const std::string& value) const;

 private:
  std::string vecsym_, inkscape_, svg_;
};

/// One element of a stored arrangement.
struct RecordElement {
  std::string id_;                      ///< "e3"
  std::string class_;                   ///< "c1"
  std::vector<pugi::xml_node> records_; ///< nodes holding position/centroid/…: overlay mark, element group
  std::vector<pugi::xml_node> nodes_;   ///< what moves: the element group, or its artwork nodes tagged in place
  std::vector<pugi::xml_node> artwork_; ///< the artwork nodes themselves (children of a group, or nodes_)
  bool movable_ = true;                 ///< false when a node also holds other elements or parts of them
};

/// A stored arrangement and its elements, in arrangement order.
struct RecordArrangement {
  std::string id_;                      ///< "a1"
  std::vector<pugi::xml_node> records_; ///< nodes holding the record: overlay path item, arrangement group
  pugi::xml_node group_;                ///< the arrangement group, when there is one
  EditArrangement arrangement_;
  std::vector<RecordElement> elements_;
};

/// Every arrangement stored in the document.
std::vector<RecordArrangement> read_arrangements(pugi::xml_node root, const VecsymNames& names);

/// The element (first of its list) or arrangement a selected node belongs to: the node itself or
/// its nearest tagged ancestor; empty strings for untagged nodes and overlay items.
struct SelectedRecord {
  std::string element_, arrangement_;
};
SelectedRecord selected_record(pugi::xml_node node, pugi::xml_node root, const VecsymNames& names);

/// Every element with an id under `root`, by id.
std::map<std::string, pugi::xml_node> nodes_by_id(pugi::xml_node root);

/// The node a `sources` word ("id" or "id:0,2") names, when the word covers all of its subpaths;
/// an empty node otherwise (partial nodes cannot move or be cloned on their own).
pugi::xml_node whole_source(const std::string& word, const std::map<std::string, pugi::xml_node>& by_id);

/// A basic shape or path (what Brush draws along and Clone replaces).
bool is_shape(pugi::xml_node node);

/// What a selection (`--id`s) picks: arrangements, each with the picked element, if any.
struct Picked {
  std::size_t arrangement_ = 0;              ///< index into the read arrangements
  std::optional<std::size_t> element_;       ///< index into its elements_
};
/// The arrangements the ids select, in the order first selected (all of them for no ids).
std::vector<Picked> pick(const std::vector<RecordArrangement>& arrangements,
                         const std::vector<std::string>& ids, pugi::xml_node root,
                         const VecsymNames& names);

/// Map of `node`'s parent user space to root user space (the product of the ancestors'
/// transforms). Fails inside nested `<svg>` viewports.
Expected<Affine> parent_to_root(pugi::xml_node node);
/// The node's own `transform` attribute (identity when absent or invalid).
Affine own_transform(pugi::xml_node node);

/// Apply root-space `motion` after `node`'s current map: its transform becomes
/// own · parent · motion · parent⁻¹.
Expected<bool> move_node(pugi::xml_node node, const Affine& motion);

/// `matrix(…)` with enough digits that repeated edits do not drift (10 significant).
std::string precise_matrix(const Affine& m);

/// Numbers of a space-separated attribute value.
std::vector<double> parse_numbers(const std::string& text);
/// Words of a space-separated attribute value.
std::vector<std::string> split_words(const std::string& text, char separator = ' ');

/// Write the state after an edit back into the records (positions, centroids, sizes, frames,
/// prototype maps, marks, spacing and scale step).
void write_edited_record(const RecordArrangement& a, const EditArrangement& after,
                         const std::vector<Affine>& motions, const VecsymNames& names);

/// The stored spacing value (§4.4/§4.6) of an arrangement: mean centroid distance between
/// consecutive units, or that distance ÷ the first unit's size for proportional ones.
double stored_spacing(const EditArrangement& a);

}  // namespace vecsym
