#pragma once
/// Edit, Brush and Clone on a tagged document (paper §5.1): the document-level steps
/// between reading the stored records and writing transforms back. The commands
/// (edit_command.cpp, brush_command.cpp, clone_command.cpp) add the command line and the
/// "detect first" fallback.
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "vecsym/edit.h"
#include "vecsym/error.h"

namespace vecsym {

struct EditDocumentOptions {
  EditOptions edit_;  ///< anchor_ is set per arrangement from the selection
};

/// Slide / spacing / scale every selected arrangement (all of them for no ids): rewrites the
/// elements' `transform` attributes and the stored records. Returns how many arrangements were
/// edited (0: the selection holds no tagged arrangement; the document is untouched).
Expected<int> edit_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                            const EditDocumentOptions& options);

struct BrushDocumentOptions {
  /// Number of copies (default 0: as many as fit on the path).
  int count_ = 0;
  /// `<use>` clones of the prototype's nodes instead of plain copies (default false).
  bool clones_ = false;
  /// Id of the path to brush along (default empty: brush_path_id of the selection).
  std::string path_id_;
};

/// The id of the selected shape that no detection owns (the path to brush along; the last one
/// selected when there are several), or "".
std::string brush_path_id(const pugi::xml_document& xml, const std::vector<std::string>& ids);

/// Brush the selected arrangement (or the selected element or mirrored pair of one) along the one
/// selected path that is not part of any detection (paper §5.1, Fig. 13). The copies go into a
/// new arrangement group right after the path, carrying the same records as detected ones, so
/// that Edit works on them. Returns the number of copies (0: the selection holds no tagged
/// arrangement; the document is untouched).
Expected<int> brush_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                             const BrushDocumentOptions& options);

struct CloneDocumentOptions {
  /// Largest distance between an instance's geometry and the prototype's mapped onto it, as a
  /// fraction of the instance's size (default 1e-5): only exact repeats become clones.
  double tolerance_ = 1e-5;
};

struct CloneSummary {
  int classes_ = 0;   ///< classes that got clones
  int clones_ = 0;    ///< nodes replaced by `<use>`
  int skipped_ = 0;   ///< instances left as they were (other style, structure or not exact)
};

/// Replace repeats by clones (beyond the paper): for every class of tagged elements, each
/// instance node whose own style equals its prototype node's and whose geometry is the
/// prototype's under an affine map becomes a `<use>` of the prototype node with that map,
/// keeping its id, label and tags. The rendering does not change.
/// With ids, only the classes of the selected elements.
CloneSummary clone_document(pugi::xml_document& xml, const std::vector<std::string>& ids,
                            const CloneDocumentOptions& options);

}  // namespace vecsym
