#pragma once
/// "With no tagged arrangement in the selection, run detection on the selection first" (issue 6):
/// Edit, Brush and Clone call this, then read the records the tagging wrote.
#include <string>
#include <vector>

#include "vecsym/document.h"

namespace vecsym {

/// Clear earlier tagging, detect (default options) in the selected objects (the whole document
/// for no ids) and tag the document. Returns the selection carried over to the new tagging.
std::vector<std::string> detect_and_tag(Document& document, const std::vector<std::string>& ids);

}  // namespace vecsym
