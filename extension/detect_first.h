#pragma once
/// With no tagged arrangement in the selection, detection runs on the selection first:
/// Edit, Brush and Clone call this, then read the records the tagging wrote.
#include <string>
#include <vector>

#include "command.h"
#include "vecsym/document.h"
#include "vecsym/error.h"

namespace vecsym {

/// Clear earlier tagging, detect (default options) in the selected objects (the whole document
/// for no ids) and tag the document. Returns the selection carried over to the new tagging.
std::vector<std::string> detect_and_tag(Document& document, const std::vector<std::string>& ids);

/// The document of a command's input, with "cannot read document: " before a load error; the
/// size limit is `common.max_input_bytes()`.
Expected<Document> load_input(const std::string& input, const CommonOptions& common);

/// Run `step(ids)` (an Expected<int> count of things done); when it did nothing, detect in the
/// selection and run it again on the carried-over selection. When the selected objects alone
/// form no arrangement (one leaf of a wreath), detect in the whole drawing and pick theirs.
template <class Step>
Expected<int> with_detection(Document& document, const std::vector<std::string>& ids, Step step) {
  Expected<int> done = step(ids);
  if (!done || *done != 0) return done;
  const std::vector<std::string> carried = detect_and_tag(document, ids);
  if (!ids.empty() && carried.empty()) return 0;
  done = step(carried);
  if (!done || *done != 0 || ids.empty()) return done;
  detect_and_tag(document, {});
  return step(carried);
}

}  // namespace vecsym
