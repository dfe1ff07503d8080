// The catalogue of hostile input, run through the executable the way Inkscape and
// shell users run it. Each case expects one of two behaviours:
//   a clear error: exactly one line on stderr starting "vecsym: ", nothing on stdout, exit 2;
//   correct handling: exit 0, empty stderr, output that loads again, and (for detect) a
//     `vecsym clear` of the output that equals the input after canonicalisation.
// Every child runs under a deadline and is killed when it passes it, so nothing here can hang.
// The limit that applies to each case is named in a comment above it. Big inputs (1,000,000
// segments, 10,000 transforms, 10,000 groups, use bombs, 50 MB, rows of 400,000 and 4,000,000
// leaves, a symbol of 200,000) are generated into a temp dir (support/hostile.h).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/bad_input.h"
#include "support/canonical.h"
#include "support/files.h"
#include "support/hostile.h"
#include "vecsym/document.h"

using namespace vecsym::testing::bad_input;
using vecsym::testing::read_file;

// --- Unreadable documents: one error line. Limit: none needed (the parser is linear). ---

TEST_CASE("bad input: empty file, for detect, clear and edit") {
  fs::path empty = write_file("empty.svg", "");
  for (const char* command : {"detect", "clear", "edit"})
    require_error(run({command, empty.string()}), "cannot read document: ");
  require_error(run({"detect", "-"}, kSmallSeconds, empty), "cannot read document: ");
}

TEST_CASE("bad input: binary garbage") {
  std::string garbage;
  std::uint32_t x = 12345;
  for (int i = 0; i < 4096; ++i) {
    x = x * 1103515245u + 12345u;
    garbage.push_back(static_cast<char>(x >> 24));
  }
  fs::path in = write_file("garbage.bin", garbage);
  for (const char* command : {"detect", "clear", "edit"})
    require_error(run({command, in.string()}), "cannot read document: ");
  // NUL bytes inside an otherwise good document.
  fs::path nul = write_file("nul.svg", kSvgOpen + std::string("\0\0\0", 3) + triangle("a", 1, 1) + "</svg>");
  Run r = run({"detect", nul.string()});
  REQUIRE_FALSE(r.timed_out_);
  if (r.code_ == 0)
    require_document(r);
  else
    require_error(r, "cannot read document: ");
}

TEST_CASE("bad input: truncated document names the line and column") {
  for (const char* command : {"detect", "clear", "edit"}) {
    Run r = run({command, bad("truncated.svg").string()});
    require_error(r, "cannot read document: ");
    CHECK(r.err_.find("(line ") != std::string::npos);
  }
}

TEST_CASE("bad input: XML that is not SVG") {
  for (const char* command : {"detect", "clear", "edit"}) {
    Run r = run({command, bad("not_svg.xml").string()});
    require_error(r, "cannot read document: ");
    CHECK(r.err_.find("html") != std::string::npos);
  }
}

// --- Documents that must be handled. ---

TEST_CASE("bad input: an svg:svg prefixed root is read and tagged") {
  std::string tagged = require_round_trip(bad("prefixed_root.svg"));
  CHECK(tagged.find("<svg:svg") != std::string::npos);
  auto report = require_report(run({"detect", "--format=json", bad("prefixed_root.svg").string()}));
  CHECK(report["elements"].size() == 3);
  require_edit_is_safe(bad("prefixed_root.svg"), {"t1"});
}

// Limit: input read as UTF-8 (no BOM, no other encoding declared) must be UTF-8; otherwise the
// clear error names the first bad byte's offset (the output would carry invalid UTF-8 through).
TEST_CASE("bad input: bytes that are not UTF-8 and no declared encoding give the clear error") {
  for (const char* command : {"detect", "clear", "edit"}) {
    INFO(command);
    Run r = run({command, bad("non_utf8.svg").string()});
    require_error(r, "cannot read document: invalid UTF-8 at byte offset 75");
    CHECK(r.err_.find("(line 2") != std::string::npos);
  }
  // Latin-1 without a declaration: <title>café</title>, é a single byte 0xE9.
  const std::string latin1 = kSvgOpen + "<title>caf\xe9</title>" + triangle("a", 1, 1) + triangle("b", 40, 1) + "</svg>\n";
  fs::path undeclared = write_file("latin1_undeclared.svg", latin1);
  Run r = run({"detect", "--format=json", undeclared.string()});
  require_error(r, "cannot read document: invalid UTF-8 at byte offset " + std::to_string(latin1.find('\xe9')));
  // Overlong forms and surrogates are not UTF-8 either.
  for (const char* bytes : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    fs::path in = write_file("bad_sequence.svg", kSvgOpen + "<title>" + bytes + "</title></svg>\n");
    require_error(run({"detect", in.string()}), "cannot read document: invalid UTF-8 at byte offset ");
  }
}

// The same bytes with their encoding declared (ISO-8859-1), or in UTF-16 with a BOM: read,
// detected and written back as UTF-8 with a declaration that says so.
TEST_CASE("bad input: ISO-8859-1 and UTF-16 documents that say so are read") {
  const std::string body = kSvgOpen + "<title>caf\xe9</title>" + triangle("a", 1, 1) + triangle("b", 40, 1) +
                           triangle("c", 70, 1) + "</svg>\n";
  fs::path latin1 = write_file("latin1.svg", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + body);
  Run detected = run({"detect", latin1.string()});
  require_document(detected);
  CHECK(detected.out_.find("caf\xc3\xa9") != std::string::npos);
  CHECK(detected.out_.find("encoding=\"UTF-8\"") != std::string::npos);
  auto report = require_report(run({"detect", "--format=json", latin1.string()}));
  CHECK(report["elements"].size() == 3);
  require_round_trip(latin1);
  std::string utf16 = "\xff\xfe";  // UTF-16LE BOM, then the ASCII of the UTF-8 document widened
  const std::string ascii = kSvgOpen + triangle("a", 1, 1) + triangle("b", 40, 1) + triangle("c", 70, 1) + "</svg>\n";
  for (char c : ascii) utf16 += std::string{c, '\0'};
  auto wide = require_report(run({"detect", "--format=json", write_file("utf16.svg", utf16).string()}));
  CHECK(wide["elements"].size() == 3);
}

TEST_CASE("bad input: a UTF-8 byte order mark") {
  require_round_trip(bad("bom.svg"));
  auto report = require_report(run({"detect", "--format=json", bad("bom.svg").string()}));
  CHECK(report["elements"].size() == 2);
}

// Limit: entities are never expanded, so the output stays the size of the input.
TEST_CASE("bad input: billion laughs stays harmless and its references survive") {
  Run r = run({"detect", bad("billion_laughs.svg").string()});
  require_document(r);
  CHECK(r.seconds_ < kSmallSeconds);
  CHECK(r.out_.size() < 20 * read_file(bad("billion_laughs.svg")).size());
  CHECK(r.out_.find("lollol") == std::string::npos);
  // The entity reference is written back as a reference, not as the text "&lol9;".
  CHECK(r.out_.find("<title>&lol9;</title>") != std::string::npos);
  require_round_trip(bad("billion_laughs.svg"));
  Run cleared = run({"clear", bad("billion_laughs.svg").string()});
  require_document(cleared);
  CHECK(cleared.out_ == read_file(bad("billion_laughs.svg")));
}

// External entities are never fetched or read: the content of the file they name never appears.
TEST_CASE("bad input: external entities are never read") {
  const std::string secret = "vecsym-secret-7f3a9c";
  fs::path secret_file = write_file("secret.txt", secret);
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n  <!ENTITY xxe SYSTEM \"file://" +
                    secret_file.string() + "\">\n  <!ENTITY rel SYSTEM \"" + secret_file.string() +
                    "\">\n]>\n" + kSvgOpen + "<title>&xxe;&rel;</title><desc>&xxe;</desc>" +
                    triangle("a", 1, 1) + triangle("b", 40, 1) + "<path id=\"c\" d=\"M0 0 L 5 5\" class=\"&xxe;\"/></svg>\n";
  fs::path in = write_file("xxe_local.svg", doc);
  for (const char* command : {"detect", "clear"}) {
    Run r = run({command, in.string()});
    require_document(r);
    CHECK(r.out_.find(secret) == std::string::npos);
    CHECK(r.out_.find("&xxe;") != std::string::npos);
  }
  auto report = require_report(run({"detect", "--format=json", in.string()}));
  CHECK(report.dump().find(secret) == std::string::npos);
  Run passwd = run({"detect", bad("xxe.svg").string()});
  require_document(passwd);
  CHECK(passwd.out_.find("root:") == std::string::npos);
  require_round_trip(bad("xxe.svg"));
  require_edit_is_safe(in);
}

// Path data errors: the commands before the error are used (as SVG says), the document is kept.
TEST_CASE("bad input: path data errors in the middle") {
  std::string tagged = require_round_trip(bad("path_errors.svg"));
  CHECK(tagged.find("d=\"M 10 10 L 20 10 L 15 20 X 5 5 L 0 0 Z\"") != std::string::npos);
  auto report = require_report(run({"detect", "--format=json", bad("path_errors.svg").string()}));
  CHECK(report["document"]["skipped"]["bad_path_data"].get<int>() >= 4);
  require_edit_is_safe(bad("path_errors.svg"), {"ok1"});
}

// Non-finite numbers: geometry with NaN/Inf is skipped (counted), nothing non-finite is written.
TEST_CASE("bad input: 1e999, nan and -0 in path data, shapes and transforms") {
  std::string tagged = require_round_trip(bad("numbers.svg"));
  auto report = require_report(run({"detect", "--format=json", bad("numbers.svg").string()}));
  CHECK(report["document"]["skipped"]["non_finite"].get<int>() >= 1);
  // Whatever vecsym wrote is finite: no attribute of ours holds nan or inf.
  for (const char* word : {"nan", "inf"}) {
    for (std::size_t at = tagged.find("vecsym:"); at != std::string::npos; at = tagged.find("vecsym:", at + 1)) {
      std::size_t end = tagged.find('"', tagged.find('"', at) + 1);
      std::string attr = tagged.substr(at, end - at);
      INFO(attr);
      CHECK(attr.find(word) == std::string::npos);
    }
  }
  require_edit_is_safe(bad("numbers.svg"), {"ok1"});
}

TEST_CASE("bad input: zero-length segments and degenerate arcs") {
  require_round_trip(bad("degenerate.svg"));
  require_report(run({"detect", "--format=json", bad("degenerate.svg").string()}));
  require_edit_is_safe(bad("degenerate.svg"));
}

// Singular transforms: what they draw has no area; skipped as non-finite geometry.
TEST_CASE("bad input: scale(0) and singular matrices") {
  require_round_trip(bad("singular.svg"));
  auto report = require_report(run({"detect", "--format=json", bad("singular.svg").string()}));
  CHECK(report["document"]["scene_size"].get<double>() > 0);
  require_edit_is_safe(bad("singular.svg"), {"ok1"});
}

// Limit: --max-samples (default 4,000,000) bounds the samples along smooth curves; parsing,
// scanning and sampling are linear in the segment count (~35 s on a loaded 2-core machine).
// Every corner carries a sample regardless of --max-samples, so 1,000,000 equal corners (a zigzag)
// are 1,000,000 samples; --time-limit and the match budget bound them (10.6 s at 470 MB peak RSS
// with --time-limit=10: max-candidates 64→1, stopped in matching). Not covered here.
TEST_CASE("bad input: a path of 1,000,000 segments") {
  std::string d = "M 1000 0";
  d.reserve(24'000'000);
  char buffer[64];
  for (int i = 1; i <= 1'000'000; ++i) {
    const double a = 6 * 3.14159265358979 * i / 1e6, r = 1000 - 0.0009 * i;
    std::snprintf(buffer, sizeof buffer, " L %.4f %.4f", r * std::cos(a), r * std::sin(a));
    d += buffer;
  }
  fs::path in = write_file("million.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><path id=\"spiral\" "
                                          "fill=\"none\" stroke=\"black\" d=\"" + d + "\"/></svg>\n");
  auto report = require_report(run({"detect", "--format=json", in.string()}, kBigSeconds));
  CHECK(report["document"]["curves"].get<int>() == 1);
  CHECK(report["document"]["scene_size"].get<double>() > 2000);
  Run cleared = run({"clear", in.string()}, kBigSeconds);
  require_document(cleared);
  CHECK(cleared.out_ == read_file(in));
}

// Limit: transform lists are parsed linearly; no count limit needed.
TEST_CASE("bad input: a transform list of 10,000 entries") {
  std::string list;
  for (int i = 0; i < 2'500; ++i) list += "translate(0.001 0) rotate(0.01) scale(1.00001) skewX(0.001) ";
  fs::path in = write_file("transforms.svg", kSvgOpen + "<path id=\"a\" transform=\"" + list +
                                                 "\" d=\"M 10 10 L 20 10 L 15 20 Z\"/>" +
                                                 triangle("b", 40, 10) + "</svg>\n");
  require_round_trip(in, kBigSeconds);
  auto report = require_report(run({"detect", "--format=json", in.string()}, kBigSeconds));
  CHECK(report["document"]["scene_size"].get<double>() > 0);
}

// Limit: --max-depth (default 100,000) nesting levels; every walk is iterative (no stack overflow).
TEST_CASE("bad input: 10,000 nested groups") {
  std::string open, close;
  for (int i = 0; i < 10'000; ++i) {
    open += "<g id=\"g" + std::to_string(i) + "\" transform=\"translate(0.001 0)\">";
    close += "</g>";
  }
  fs::path in = write_file("nested.svg", kSvgOpen + open + triangle("a", 10, 10) + triangle("b", 40, 10) +
                                             triangle("c", 70, 10) + close + "</svg>\n");
  require_round_trip(in, kBigSeconds);
  auto report = require_report(run({"detect", "--format=json", in.string()}, kBigSeconds));
  CHECK(report["elements"].size() == 3);
  require_edit_is_safe(in, {"a"}, kBigSeconds);
  // A lower --max-depth skips the deep subtree instead.
  auto shallow = require_report(run({"detect", "--format=json", "--max-depth=100", in.string()}, kBigSeconds));
  CHECK(shallow["elements"].empty());
  CHECK(shallow["document"]["skipped"]["not_rendered"].get<int>() >= 1);
}

// Limit: cycles are cut where they close and counted in skipped.use_limit.
TEST_CASE("bad input: <use> cycles and self-references") {
  require_round_trip(bad("use_cycles.svg"));
  auto report = require_report(run({"detect", "--format=json", bad("use_cycles.svg").string()}));
  CHECK(report["document"]["skipped"]["use_limit"].get<int>() >= 3);
  require_edit_is_safe(bad("use_cycles.svg"), {"pa"});
}

// Limit: --max-use-elements (default 1,000,000 instantiated elements) and --max-use-depth
// (default 32): 10 levels of 10 uses each would be 10^9 copies. Small limits keep this quick; at
// the default limits the same fan-out is bounded by --time-limit and --max-memory-mb (below).
TEST_CASE("bad input: <use> chains that multiply into millions of copies are bounded") {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                    "viewBox=\"0 0 100 100\"><defs><path id=\"g0\" d=\"M 0 0 L 1 0 L 0.5 1 Z\"/>";
  for (int level = 1; level <= 9; ++level) {
    doc += "<g id=\"g" + std::to_string(level) + "\">";
    for (int j = 0; j < 10; ++j)
      doc += "<use xlink:href=\"#g" + std::to_string(level - 1) + "\" x=\"" + std::to_string(j * 2) + "\"/>";
    doc += "</g>";
  }
  doc += "</defs><use id=\"top\" xlink:href=\"#g9\"/></svg>\n";
  fs::path in = write_file("use_bomb.svg", doc);
  auto small = require_report(run({"detect", "--format=json", "--max-use-elements=200", in.string()}, kBigSeconds));
  CHECK(small["document"]["skipped"]["use_limit"].get<int>() >= 1);
  Run cleared = run({"clear", in.string()});
  require_document(cleared);
  CHECK(cleared.out_ == doc);
  auto bounded = require_report(run({"detect", "--format=json", "--max-use-depth=2", in.string()}, kBigSeconds));
  CHECK(bounded["document"]["skipped"]["use_limit"].get<int>() >= 1);
}

// Limit: --max-input-mb (default 256 MiB; larger input is an error); time and memory grow linearly
// with size.
TEST_CASE("bad input: a 50 MB document") {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10000 10000\">\n  <desc>";
  // Mostly text and metadata (what makes real documents big: embedded fonts, base64, comments),
  // with a few thousand shapes to detect in.
  while (doc.size() < 50u << 20) doc += "lorem ipsum dolor sit amet, consectetur adipiscing elit &amp; more. ";
  doc += "</desc>\n";
  for (int i = 0; i < 2'000; ++i) doc += "  " + triangle("t" + std::to_string(i), (i % 50) * 20.0, (i / 50) * 20.0) + "\n";
  doc += "</svg>\n";
  fs::path in = write_file("big.svg", doc);
  // No --time-limit: in a loaded sanitizer build the default 30 s can pass before anything is
  // found, and then (correctly) nothing is tagged; the deadline still bounds the run.
  Run detected = run({"detect", "--time-limit=0", in.string()}, kBigSeconds);
  require_document(detected);
  CHECK(detected.out_.size() > doc.size());
  Run cleared = run({"clear", in.string()}, kBigSeconds);
  require_document(cleared);
  CHECK(cleared.out_ == doc);
  fs::path tagged = write_file("big.tagged.svg", detected.out_);
  Run back = run({"clear", tagged.string()}, kBigSeconds);
  require_document(back);
  CHECK(vecsym::test::canonical_xml(back.out_) == vecsym::test::canonical_xml(doc));
}

// Limit: --max-input-mb (default 256). Over it: the clear error, for every command, from a file
// and from stdin; under it the same document is read.
TEST_CASE("bad input: a document over --max-input-mb is refused, for every command") {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n  <desc>";
  while (doc.size() < (3u << 20) / 2) doc += "lorem ipsum dolor sit amet ";
  doc += "</desc>\n  " + triangle("t1", 0, 0) + "\n</svg>\n";
  fs::path in = write_file("one_and_a_half_mb.svg", doc);
  for (const char* command : {"detect", "clear", "edit", "brush", "clone"}) {
    INFO(command);
    Run over = run({command, "--max-input-mb=1", in.string()});
    require_error(over, "cannot read document: document is larger than the limit of 1048576 bytes");
  }
  require_document(run({"detect", "--max-input-mb=2", in.string()}));
  require_document(run({"clear", "--max-input-mb=2", in.string()}));
}

// Limit: --time-limit (default 30 s). A detection that reaches it stops (inside symmetry
// verification and element growing, otherwise after the step it is in),
// exits 0 with empty stderr and a valid document and report, and names the stage it stopped at.
TEST_CASE("bad input: a detection that reaches --time-limit stops early and says where") {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1000 1000\">\n";
  for (int i = 0; i < 400; ++i) doc += "  " + triangle("t" + std::to_string(i), (i % 20) * 50.0, (i / 20) * 50.0) + "\n";
  doc += "</svg>\n";
  fs::path in = write_file("time_limit.svg", doc);
  nlohmann::json cut = require_report(run({"detect", "--format=json", "--time-limit=0.000001", in.string()}));
  REQUIRE(cut["document"].contains("stopped_at"));
  const std::string stage = cut["document"]["stopped_at"].get<std::string>();
  CHECK((stage == "scan" || stage == "sample" || stage == "match" || stage == "symmetry" || stage == "elements" ||
         stage == "arrangements" || stage == "unwarp"));
  CHECK(require_round_trip(in, kSmallSeconds, {"--time-limit=0.000001"}).size() > 0);
  nlohmann::json full = require_report(run({"detect", "--format=json", "--time-limit=0", in.string()}));
  CHECK_FALSE(full["document"].contains("stopped_at"));
  CHECK(full["elements"].size() >= 400);
}

// --- Bounded in time and memory: --time-limit and --max-memory-mb (default 2048 MiB). ---
// The heavy cases run each child under a 4 GiB address-space limit (RLIMIT_AS): memory the
// budget does not hold shows here as an "out of memory" line (exit 1) or a signal, never as a
// machine that swaps. They pass --time-limit=10 (5 for the neighbours of the two reported
// cases): the default 30 s would only keep CI waiting longer for the same check, that a run ends
// within the limit plus the time to write what it has (5 s allowed), at no more than 2 GiB peak
// RSS. They are skipped in the sanitizer build (kSanitized): ASan reserves terabytes of address
// space, and time and memory there are several times a release build's, so neither bound would
// mean anything. Together they take about a minute in a release build.

namespace {

constexpr double kLimitSeconds = 10;
constexpr double kWriteSeconds = 5;
constexpr long kMaxRssKiB = 2L << 20;
const vecsym::testing::ProcessLimits kFourGiB{std::size_t{4} << 30};

/// detect with --time-limit=`limit` and the JSON report beside the tagged SVG, under 4 GiB; checks the bounds and that the output loads,
/// and returns the report's document object.
nlohmann::json require_bounded(const fs::path& in, double limit = kLimitSeconds) {
  const fs::path report = scratch() / (in.filename().string() + ".json");
  std::ostringstream time_limit;
  time_limit << "--time-limit=" << limit;
  const std::vector<std::string> args{"detect", time_limit.str(), "--report=" + report.string(), in.string()};
  Run r = run(args, kBigSeconds, "/dev/null", kFourGiB);
  INFO("stderr: " << r.err_.substr(0, 500) << " (" << r.seconds_ << " s, " << r.peak_rss_kb_ / 1024 << " MiB)");
  CHECK(r.signal_ == 0);
  REQUIRE_FALSE(r.timed_out_);
  REQUIRE(r.code_ == 0);
  CHECK(r.err_.empty());
  CHECK(r.seconds_ <= limit + kWriteSeconds);
  CHECK(r.peak_rss_kb_ <= kMaxRssKiB);
  CHECK(static_cast<bool>(vecsym::load_document(r.out_)));
  nlohmann::json parsed = nlohmann::json::parse(read_file(report), nullptr, false);
  REQUIRE_FALSE(parsed.is_discarded());
  INFO("document: " << parsed["document"].dump());
  return parsed["document"];
}

}  // namespace

// Limits: --time-limit (scanning, sampling and matching look at it too) and --max-memory-mb.
// Before both: 103 s and 9.3 GB peak RSS, 98 s of it matching.
TEST_CASE("bad input: 400,000 copies of one leaf in a row end within --time-limit and 2 GiB") {
  if (kSanitized) return;
  const fs::path in = write_file("leaf_row.svg", vecsym::testing::leaf_row(400'000));
  const nlohmann::json doc = require_bounded(in);
  CHECK(doc["curves"].get<std::size_t>() > 0);
  CHECK((doc.contains("stopped_at") || doc.contains("degraded")));
}

// Limit: --max-input-mb (default 256 MiB): ten times that row (4,000,000 leaves, 490 MB; the
// leaves of the 400,000 repeated, ids and all, which is quicker to generate) is the clear error,
// read no further than the limit.
TEST_CASE("bad input: a flat row ten times larger is refused at --max-input-mb") {
  if (kSanitized) return;
  const std::string row = vecsym::testing::leaf_row(400'000);
  const std::size_t begin = row.find('\n') + 1, end = row.rfind("</svg>");
  const fs::path in = scratch() / "leaf_row_x10.svg";
  {
    std::ofstream out(in, std::ios::binary);
    out.write(row.data(), std::streamsize(end));
    for (int k = 1; k < 10; ++k) out.write(row.data() + begin, std::streamsize(end - begin));
    out << "</svg>\n";
  }
  Run r = run({"detect", in.string()}, kBigSeconds, "/dev/null", kFourGiB);
  require_error(r, "cannot read document: document is larger than the limit of 268435456 bytes");
  CHECK(r.peak_rss_kb_ <= kMaxRssKiB);
  std::error_code ignored;
  fs::remove(in, ignored);
}

// Limits: --max-use-elements (default 1,000,000 instantiated), then --max-memory-mb. Ten uses of
// a group of ten uses of … four levels, forty at the top: 400,000 leaves from 888,881 instanced
// elements, just under the limit. Before the budget this aborted in std::bad_alloc under 6 GB.
// The curves the budget leaves out are counted with the cut references (skipped.use_limit).
TEST_CASE("bad input: <use> fan-out to 400,000 leaves just under --max-use-elements") {
  if (kSanitized) return;
  const std::vector<int> fans{10, 10, 10, 10, 40};
  REQUIRE(vecsym::testing::use_fan_out_elements(fans) < 1'000'000);
  const nlohmann::json doc = require_bounded(write_file("use_fan_out.svg", vecsym::testing::use_fan_out(fans)));
  if (doc.contains("degraded") && doc["degraded"].dump().find("curves ") != std::string::npos)
    CHECK(doc["skipped"]["use_limit"].get<int>() > 0);
  // 10^9 copies at the default limits: cut at 1,000,000 elements, counted, bounded as well.
  const nlohmann::json bomb =
      require_bounded(write_file("use_bomb_default.svg", vecsym::testing::use_fan_out({10, 10, 10, 10, 10, 10, 10, 10, 10})), 5);
  // Cut at the limit, or (on a loaded machine) stopped by the deadline while still reading it.
  INFO(bomb.dump());
  CHECK((bomb["skipped"]["use_limit"].get<int>() >= 1 || bomb.value("stopped_at", std::string()) == "scan"));
}

// Limit: none beyond the others: a <symbol> of 200,000 leaves drawn once through one <use>
// (200,001 instanced elements) is an ordinary big drawing.
TEST_CASE("bad input: a huge <symbol> referenced once") {
  if (kSanitized) return;
  const nlohmann::json doc = require_bounded(write_file("huge_symbol.svg", vecsym::testing::huge_symbol(200'000)), 5);
  CHECK(doc["skipped"]["use_limit"].get<int>() == 0);
  CHECK(doc["curves"].get<std::size_t>() > 0);
}

// Limit: --max-memory-mb. Without a budget (0) the 10^9 bomb runs out of a 512 MiB address space:
// one line, nothing on stdout, exit 1, no signal. A budget of 256 MiB keeps it within 1 GiB.
TEST_CASE("bad input: memory that runs out is one line and exit 1, and a smaller budget fits") {
  if (kSanitized) return;
  const fs::path in = write_file("use_bomb_memory.svg", vecsym::testing::use_fan_out({10, 10, 10, 10, 10, 10, 10, 10, 10}));
  Run r = run({"detect", "--max-memory-mb=0", "--time-limit=30", in.string()}, kBigSeconds, "/dev/null",
              vecsym::testing::ProcessLimits{std::size_t{512} << 20});
  INFO("stderr: " << r.err_ << " (" << r.seconds_ << " s)");
  CHECK(r.signal_ == 0);
  CHECK(r.code_ == 1);
  CHECK(r.out_.empty());
  CHECK(r.err_.rfind("vecsym: out of memory", 0) == 0);
  CHECK(vecsym::testing::count_lines(r.err_) == 1);
  Run fits = run({"detect", "--max-memory-mb=256", "--time-limit=5", "--format=json", in.string()}, kBigSeconds,
                 "/dev/null", vecsym::testing::ProcessLimits{std::size_t{1} << 30});
  const nlohmann::json report = require_report(fits);
  CHECK(report["document"]["degraded"].size() >= 1);
}

// Limits: --max-use-elements, --max-use-depth and --max-curves, each one under and one over
// (small limits, so that this runs in the sanitizer build as well).
TEST_CASE("bad input: <use> fan-out, <use> chains and curves just under and just over each limit") {
  auto cut = [](const fs::path& in, const std::string& option) {
    auto report = require_report(run({"detect", "--format=json", "--time-limit=0", option, in.string()}));
    return report["document"]["skipped"]["use_limit"].get<int>();
  };
  using vecsym::testing::use_fan_out;
  REQUIRE(vecsym::testing::use_fan_out_elements({10, 10, 4}) == 889);
  CHECK(cut(write_file("fan_889.svg", use_fan_out({10, 10, 4})), "--max-use-elements=889") == 0);
  CHECK(cut(write_file("fan_889.svg", use_fan_out({10, 10, 4})), "--max-use-elements=888") >= 1);
  const fs::path chain = write_file("chain_32.svg", vecsym::testing::use_chain(32));
  CHECK(cut(chain, "--max-use-depth=32") == 0);
  CHECK(cut(chain, "--max-use-depth=31") >= 1);
  const fs::path row = write_file("row_100.svg", vecsym::testing::leaf_row(100));  // 200 curves
  CHECK(cut(row, "--max-curves=200") == 0);
  CHECK(cut(row, "--max-curves=199") >= 1);
}

// Limit: none needed (the parser is linear): 1,000 small documents concatenated into one file
// are either the clear error or read as far as XML allows; never anything else, quickly.
TEST_CASE("bad input: many small documents concatenated") {
  const std::string one = "<?xml version=\"1.0\"?>\n" + kSvgOpen + triangle("a", 1, 1) + triangle("b", 40, 1) + "</svg>\n";
  const std::string bare = one.substr(one.find('\n') + 1);  // without the XML declaration
  std::string many, many_bare;
  for (int k = 0; k < 1'000; ++k) {
    many += one;
    many_bare += bare;
  }
  for (const std::string& doc : {many, many_bare}) {
    Run r = run({"detect", write_file("concatenated.svg", doc).string()});
    INFO("stderr: " << r.err_);
    CHECK(r.signal_ == 0);
    REQUIRE_FALSE(r.timed_out_);
    if (r.code_ == 0)
      require_document(r);
    else
      require_error(r, "cannot read document: ");
  }
}

// --- Tagging and editing. ---

TEST_CASE("bad input: ids with quotes, spaces, unicode, the CDATA end marker and markup characters") {
  std::string tagged = require_round_trip(bad("odd_ids.svg"));
  CHECK(tagged.find("vecsym:added-id=\"empty\"") != std::string::npos);  // id="" comes back on clear
  for (const char* id : {"a\"b", "with space", "ünïcødé-✓", "]]>", "<tag>&", "it's"}) {
    INFO(id);
    Run r = run({"detect", "--format=json", std::string("--id=") + id, bad("odd_ids.svg").string()});
    require_report(r);
    require_edit_is_safe(bad("odd_ids.svg"), {id});
  }
  fs::path tagged_file = write_file("odd_ids.tagged.svg", tagged);
  require_edit_is_safe(tagged_file, {"a\"b"});
  // New ids never collide with the document's, however odd those are.
  auto doc = vecsym::load_document(tagged);
  REQUIRE(doc);
  std::vector<std::string> ids;
  for (pugi::xpath_node n : doc->xml().select_nodes("//*[@id]")) ids.push_back(n.node().attribute("id").value());
  std::sort(ids.begin(), ids.end());
  auto dup = std::adjacent_find(ids.begin(), ids.end(), [](const std::string& a, const std::string& b) {
    return a == b && a != "dup" && !a.empty();
  });
  CHECK(dup == ids.end());
}

// Re-running is safe: detect replaces its earlier tagging, groups never nest deeper.
TEST_CASE("bad input: a document tagged by an earlier run") {
  fs::path leaves = fs::path(VECSYM_TEST_DATA) / "examples" / "leaves.svg";
  Run first = run({"detect", leaves.string()});
  require_document(first);
  fs::path once = write_file("leaves.once.svg", first.out_);
  Run second = run({"detect", once.string()});
  require_document(second);
  CHECK(vecsym::test::canonical_xml(second.out_) == vecsym::test::canonical_xml(first.out_));
  fs::path twice = write_file("leaves.twice.svg", second.out_);
  Run cleared = run({"clear", twice.string()});
  require_document(cleared);
  CHECK(vecsym::test::canonical_xml(cleared.out_) == vecsym::test::canonical_xml(read_file(leaves)));
  // Edit works on the older run's markup, without detecting again.
  Run edited = run({"edit", "--spacing=1.2", "--id=drop3", once.string()});
  require_document(edited);
}

// Hand-edited and broken markup: read as far as it makes sense, never trusted further.
TEST_CASE("bad input: hand-edited and broken vecsym markup") {
  for (const char* command : {"detect", "clear"}) {
    INFO(command);
    require_document(run({command, bad("broken_markup.svg").string()}));
  }
  Run cleared = run({"clear", bad("broken_markup.svg").string()});
  CHECK(cleared.out_.find("vecsym:") == std::string::npos);
  require_edit_is_safe(bad("broken_markup.svg"), {"t1"});
  require_edit_is_safe(bad("broken_markup.svg"), {"arr"});
  require_edit_is_safe(bad("broken_markup.svg"));

  // A real run's markup, damaged value by value.
  fs::path leaves = fs::path(VECSYM_TEST_DATA) / "examples" / "leaves.svg";
  Run first = run({"detect", leaves.string()});
  require_document(first);
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"vecsym:positions=\"", "vecsym:positions=\"nan x 1e999 "},
      {"vecsym:frame=\"", "vecsym:frame=\"1e999 "},
      {"vecsym:elements=\"", "vecsym:elements=\"nowhere "},
      {"vecsym:path=\"", "vecsym:path=\"M nan "},
      {"vecsym:transform=\"", "vecsym:transform=\"matrix(0 0 0 0 "},
      {"vecsym:role=\"overlay\"", "vecsym:role=\"overlay-old\""},
      {"vecsym:role=\"element\"", "vecsym:role=\"arrangement\""},
      {"vecsym:spacing=\"", "vecsym:spacing=\"-"},
      {"xmlns:vecsym=\"urn:vecsym:1\"", "xmlns:vecsym=\"urn:vecsym:0\""},
  };
  int index = 0;
  for (const auto& [from, to] : damages) {
    INFO(to);
    std::string damaged = first.out_;
    for (std::size_t at = damaged.find(from); at != std::string::npos; at = damaged.find(from, at + to.size()))
      damaged.replace(at, from.size(), to);
    fs::path in = write_file("damaged" + std::to_string(index++) + ".svg", damaged);
    require_document(run({"detect", in.string()}));
    require_document(run({"clear", in.string()}));
    require_edit_is_safe(in, {"drop3"});
    require_edit_is_safe(in, {"leaf2"});
  }
}
