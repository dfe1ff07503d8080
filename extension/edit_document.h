#pragma once
/// Edit, Brush and Clone on a tagged document (issue 6, paper §5.1): the document-level steps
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

}  // namespace vecsym
