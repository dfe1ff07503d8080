#pragma once
/// Writing what detect found into the document (docs/design "SVG written back — invariants"):
/// element groups and arrangement groups where wrapping keeps the paint order, attributes on
/// the artwork nodes where it would not, and the overlay layer. Nothing that renders changes.
#include <pugixml.hpp>

#include "overlay.h"
#include "vecsym/pipeline.h"

namespace vecsym {

struct TagOptions {
  /// Wrap each element in a `<g vecsym:role="element">` where paint order allows (default on).
  bool group_elements_ = true;
  /// Wrap the element groups of an arrangement in `<g vecsym:role="arrangement">` (default on).
  bool group_arrangements_ = true;
  /// Draw the "vecsym detections" layer (default on).
  bool overlay_ = true;
  OverlayOptions overlay_options_;
  /// Tagging stops at the next element group or arrangement, and draws no overlay, once this has
  /// passed (default: no limit). Under a time limit detect gives tagging a tenth of it (at least
  /// 1 s, at most 5 s) after detection, so that what detection found by its limit is written
  /// while a run still ends within --time-limit plus the time to write. What is tagged by then
  /// stays valid.
  Deadline deadline_;
};

struct TagSummary {
  int element_groups_ = 0;       ///< elements wrapped in a group
  int elements_in_place_ = 0;    ///< elements tagged with attributes on their nodes
  int arrangement_groups_ = 0;   ///< arrangements wrapped in a group
  int overlay_items_ = 0;
  bool changed_ = false;         ///< false: the document was not touched at all
};

/// Tag `xml` with `detection`, whose scene was scanned from this same document (its node handles
/// point into it). A detection that found nothing leaves the document untouched. The document
/// must carry no earlier tagging (clear_tagging first).
TagSummary tag_document(pugi::xml_document& xml, const Detection& detection,
                        const TagOptions& options = {});

/// True when the document's `<style>` sheets use selectors that wrapping nodes in a new `<g>`
/// could change (descendant, child and sibling combinators, pseudo-classes): then nothing is
/// grouped.
bool styles_depend_on_structure(pugi::xml_node root);

}  // namespace vecsym
