#pragma once
/// `vecsym clear`: take out everything vecsym added to a document (docs/design "SVG written
/// back — invariants": clear after detect gives back the input). Also the first step of every
/// detect run, so that re-running replaces the earlier tagging instead of nesting it.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <pugixml.hpp>

namespace vecsym {

struct ClearResult {
  bool changed_ = false;
  /// Id of each vecsym group taken apart → ids of the nodes it held (through nested vecsym
  /// groups), so that a selection of a group can be carried over to its contents.
  std::map<std::string, std::vector<std::string>> members_;
  /// Ids of the overlay and its items, which no longer exist.
  std::set<std::string> removed_;
};

/// Remove the overlay layer, ungroup the groups vecsym created (only those: a group with
/// attributes other than its id, label and transform keeps existing, untagged; a transform
/// given to it later is pushed down into its children), remove every attribute in the vecsym
/// namespace, ids vecsym added, and the namespace declarations vecsym added.
ClearResult clear_tagging(pugi::xml_document& xml);

/// Ids of `ids` with every id of a removed vecsym group replaced by its members and ids of
/// removed overlay items dropped (order kept, duplicates removed).
std::vector<std::string> carry_selection(const std::vector<std::string>& ids, const ClearResult& cleared);

}  // namespace vecsym
