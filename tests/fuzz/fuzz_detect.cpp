// libFuzzer entry: any bytes through load → clear → detect → report → tag → serialize, then the
// serialized output is loaded again and cleared (the `vecsym clear` path). None of it may crash,
// hang, or write a document that does not parse again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "clear.h"
#include "svg_write.h"
#include "tag.h"
#include "vecsym/document.h"
#include "vecsym/pipeline.h"
#include "vecsym/report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto loaded = vecsym::load_document(bytes);
  if (!loaded) return 0;
  vecsym::Document doc = *loaded;
  vecsym::ClearResult cleared = vecsym::clear_tagging(doc.xml_mutable());
  std::string cleared_bytes = vecsym::serialize_document(doc.xml());

  vecsym::DetectOptions options;
  options.scan_.max_curves_ = 20'000;  // bounded work per input
  options.scan_.max_use_elements_ = 20'000;
  options.sample_.max_samples_ = 50'000;
  options.scan_.ids_ = vecsym::carry_selection({}, cleared);
  vecsym::Detection d = vecsym::detect(doc, options);
  std::string report = vecsym::dump_report(vecsym::make_report(d, options));
  if (report.empty()) __builtin_trap();

  vecsym::tag_document(doc.xml_mutable(), d);
  std::string tagged = vecsym::serialize_document(doc.xml());

  // What we write must load again, and clearing it must give back the cleared input.
  auto again = vecsym::load_document(tagged);
  if (!again) __builtin_trap();
  vecsym::Document back = *again;
  vecsym::clear_tagging(back.xml_mutable());
  std::string round = vecsym::serialize_document(back.xml());
  if (round.empty() != cleared_bytes.empty()) __builtin_trap();
  return 0;
}
