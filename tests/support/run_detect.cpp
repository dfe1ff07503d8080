// run_detect(): the whole pipeline on an SVG string, for tests (kept apart from scenes.cpp so
// that tests of single stages do not link the whole pipeline).
#include <stdexcept>

#include "scenes.h"
#include "vecsym/document.h"

namespace vecsym::testing {

Detection run_detect(const std::string& svg, const DetectOptions& options) {
  auto doc = load_document(svg);
  if (!doc) throw std::runtime_error("generated scene does not load: " + doc.error().message_);
  return detect(*doc, options);
}

}  // namespace vecsym::testing
