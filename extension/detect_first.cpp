// Detection before editing (detect_first.h).
#include "detect_first.h"

#include "clear.h"
#include "tag.h"
#include "vecsym/pipeline.h"

namespace vecsym {

std::vector<std::string> detect_and_tag(Document& document, const std::vector<std::string>& ids) {
  const ClearResult cleared = clear_tagging(document.xml_mutable());
  DetectOptions options;
  options.scan_.ids_ = carry_selection(ids, cleared);
  if (!ids.empty() && options.scan_.ids_.empty()) return {};
  const Detection detection = detect(document, options);
  tag_document(document.xml_mutable(), detection);
  return options.scan_.ids_;
}

Expected<Document> load_input(const std::string& input, const CommonOptions& common) {
  LoadOptions options;
  options.max_bytes_ = common.max_input_bytes();
  auto loaded = load_document(input, options);
  if (!loaded) {
    Error e = loaded.error();
    e.message_ = "cannot read document: " + e.message_;
    return e;
  }
  return *loaded;
}

}  // namespace vecsym
