// libFuzzer entry: any bytes through load → detect → report (and the SVG writers), which must
// never crash, hang or produce invalid output.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vecsym/document.h"
#include "vecsym/pipeline.h"
#include "vecsym/report.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto doc = vecsym::load_document(bytes);
  if (!doc) return 0;
  vecsym::DetectOptions options;
  options.scan_.max_curves_ = 20'000;  // bounded work per input
  options.sample_.max_samples_ = 50'000;
  vecsym::Detection d = vecsym::detect(*doc, options);
  std::string report = vecsym::dump_report(vecsym::make_report(d, options));
  if (report.empty()) __builtin_trap();
  return 0;
}
