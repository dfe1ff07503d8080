// The executable's command line (extension/cli.h), run as a process the way Inkscape and shell
// users run it: conventions, stdin, options, and the error contract (one stderr line, nothing
// on stdout, exit 2).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/files.h"
#include "support/process.h"
#include "colour.h"
#include "vecsym/options.h"

namespace fs = std::filesystem;

namespace {

using Run = vecsym::testing::ProcessRun;
using vecsym::testing::read_file;

fs::path scratch() {
  static const fs::path dir = vecsym::testing::scratch_dir("vecsym_test_cli_");
  return dir;
}

fs::path write_file(const std::string& name, const std::string& bytes) {
  return vecsym::testing::write_file(scratch() / name, bytes);
}

/// Run the executable with `args` (shell words, already quoted as needed), stdin from `stdin_path`.
Run run(const std::string& args, const std::string& stdin_path = "/dev/null") {
  return vecsym::testing::run_vecsym_shell(args, 600, stdin_path, scratch());
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// Two triangles, `small` and `big`; scene_size tells which took part.
const std::string kTwo =
    "<svg xmlns=\"http://www.w3.org/2000/svg\">\n"
    "  <path id=\"small\" d=\"M 0 0 L 3 0 L 3 4 Z\"/>\n"
    "  <path id=\"big\" d=\"M 100 100 L 130 100 L 130 140 Z\"/>\n"
    "</svg>\n";

double scene_size(const std::string& json) { return nlohmann::json::parse(json)["document"]["scene_size"]; }

void require_error(const Run& r, const std::string& prefix) { vecsym::testing::require_clear_error(r, prefix); }

}  // namespace

TEST_CASE("version and help: every option with its default") {
  Run v = run("--version");
  CHECK(v.code_ == 0);
  CHECK(v.out_ == "vecsym 0.1.0\n");
  CHECK(v.err_.empty());
  Run top = run("--help"), detect = run("detect --help");
  CHECK(top.code_ == 0);
  CHECK(detect.code_ == 0);
  vecsym::DetectOptions options;
  vecsym::for_each_option(options, [&](const vecsym::OptionInfo& info) {
    std::string name = std::string("--") + info.name_ + " ";
    for (const std::string* help : {&top.out_, &detect.out_}) {
      auto at = help->find(name);
      INFO(name);
      REQUIRE(at != std::string::npos);
      std::string line = help->substr(at, help->find('\n', at) - at);
      CHECK(line.find("(default: ") != std::string::npos);
    }
  });
  for (const char* own : {"--format", "--report", "--timing", "--verbose", "--id", "--overlay", "--symmetry-colour"})
    CHECK(detect.out_.find(own) != std::string::npos);
  CHECK(top.out_.find("clear") != std::string::npos);
}

TEST_CASE("unknown options are ignored, in any order, and the temp file need not end in .svg") {
  fs::path in = write_file("ink_ext_XXXXXX.svgQ63TZ3", kTwo);
  Run r = run("--tab=detect --foo=bar detect --unknown=1 --format=json --another " + q(in));
  INFO(r.err_);
  CHECK(r.code_ == 0);
  CHECK(r.err_.empty());
  CHECK(scene_size(r.out_) == Approx(std::hypot(130.0, 140.0)));
}

TEST_CASE("the hidden command parameter selects the command, a positional one wins") {
  fs::path in = write_file("two.svg", kTwo);
  Run r = run("--command=detect --format=json " + q(in));
  CHECK(r.code_ == 0);
  CHECK(nlohmann::json::parse(r.out_)["format"] == "vecsym-report");
  Run c = run("--command=clear " + q(in));
  CHECK(c.code_ == 0);
  CHECK(c.out_ == kTwo);  // nothing to clear: byte for byte
  Run p = run("detect --command=clear --format=json " + q(in));
  CHECK(nlohmann::json::parse(p.out_)["format"] == "vecsym-report");
  require_error(run("--command=frobnicate " + q(in)), "vecsym: unknown command");
  require_error(run(q(in)), "vecsym: no command given");
}

TEST_CASE("the id option repeats and restricts the analysis") {
  fs::path in = write_file("two.svg", kTwo);
  CHECK(scene_size(run("detect --format=json --id=small " + q(in)).out_) == Approx(5.0));
  CHECK(scene_size(run("detect --format=json --id=small --id=big " + q(in)).out_) == Approx(std::hypot(130.0, 140.0)));
  CHECK(scene_size(run("detect --format=json --id big " + q(in)).out_) == Approx(50.0));
}

TEST_CASE("an argument file holds one argument per line") {
  fs::path in = write_file("two.svg", kTwo);
  fs::path args = write_file("args.txt", "--command=detect\n--format=json\r\n\n--id=small\n--ignored=yes\n");
  Run r = run("--arg-file=" + q(args) + " " + q(in));
  INFO(r.err_);
  CHECK(r.code_ == 0);
  CHECK(scene_size(r.out_) == Approx(5.0));
  require_error(run("--arg-file=" + q(scratch() / "missing.txt") + " " + q(in)), "vecsym: cannot read argument file");
}

TEST_CASE("stdin: no path, or '-'") {
  fs::path in = write_file("two.svg", kTwo);
  Run file = run("detect --format=json " + q(in));
  Run none = run("detect --format=json", in.string());
  Run dash = run("detect --format=json -", in.string());
  CHECK(none.code_ == 0);
  CHECK(none.out_ == file.out_);
  CHECK(dash.out_ == file.out_);
}

TEST_CASE("colours: decimal RGBA (signed or unsigned) or #rrggbbaa") {
  using vecsym::parse_colour;
  CHECK(parse_colour("4278190335") == 0xff0000ffu);
  CHECK(parse_colour("-16776961") == 0xff0000ffu);
  CHECK(parse_colour("#11223344") == 0x11223344u);
  CHECK(parse_colour("#112233") == 0x112233ffu);
  CHECK_FALSE(parse_colour("#1122"));
  CHECK_FALSE(parse_colour("red"));
  CHECK_FALSE(parse_colour("4294967296"));
  CHECK_FALSE(parse_colour(""));
  CHECK(vecsym::css_colour(0x11223344u) == "#112233");
  fs::path in = write_file("two.svg", kTwo);
  CHECK(run("detect --symmetry-colour=4278190335 " + q(in)).code_ == 0);
  CHECK(run("detect --symmetry-colour=#11223344 " + q(in)).code_ == 0);
  require_error(run("detect --symmetry-colour=red " + q(in)), "vecsym: bad argument");
}

TEST_CASE("booleans as Inkscape passes them") {
  fs::path in = write_file("two.svg", kTwo);
  CHECK(run("detect --overlay=false --group-elements=true --timing " + q(in)).code_ == 0);
  CHECK(run("detect --overlay=true " + q(in)).code_ == 0);
  require_error(run("detect --overlay=maybe " + q(in)), "vecsym: bad argument");
  require_error(run("detect --sample-spacing=abc " + q(in)), "vecsym: bad argument");
  Run timing = run("detect --format=json --timing=true " + q(in));
  CHECK(nlohmann::json::parse(timing.out_).contains("timing_ms"));
  CHECK_FALSE(nlohmann::json::parse(run("detect --format=json " + q(in)).out_).contains("timing_ms"));
}

TEST_CASE("bad input: one line on stderr, nothing on stdout, exit 2") {
  Run broken = run("detect " + q(write_file("broken.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path d=\"M 0 0\"\n")));
  require_error(broken, "vecsym: cannot read document: ");
  CHECK(broken.err_.find("(line ") != std::string::npos);
  CHECK(broken.err_.find(", column ") != std::string::npos);
  require_error(run("detect " + q(write_file("html.svg", "<html><body/></html>"))), "vecsym: cannot read document: ");
  require_error(run("detect " + q(write_file("empty.svg", ""))), "vecsym: cannot read document: ");
  require_error(run("clear " + q(write_file("empty.svg", ""))), "vecsym: cannot read document: ");
  require_error(run("detect --format=json", write_file("garbage", "\x01\x02 not xml").string()),
                "vecsym: cannot read document: ");
  require_error(run("detect " + q(scratch() / "does-not-exist.svg")), "vecsym: cannot read input: ");
  require_error(run("detect --format=xml " + q(write_file("two.svg", kTwo))), "vecsym: bad argument");
}

TEST_CASE("no geometry: the document unchanged, a valid empty report") {
  std::string text = "<?xml version=\"1.0\"?>\n<!-- nothing to see -->\n<svg xmlns=\"http://www.w3.org/2000/svg\">\n  <text x=\"1\" y=\"2\">only words</text>\n</svg>";
  fs::path in = write_file("text.svg", text);
  Run svg = run("detect " + q(in));
  CHECK(svg.code_ == 0);
  CHECK(svg.err_.empty());
  CHECK(svg.out_ == text);
  Run json = run("detect --format=json " + q(in));
  auto report = nlohmann::json::parse(json.out_);
  CHECK(report["elements"].empty());
  CHECK(report["symmetries"].empty());
  CHECK(report["arrangements"].empty());
}

TEST_CASE("the report option writes the JSON as well, and failing to write it is an error with empty stdout") {
  fs::path in = write_file("two.svg", kTwo);
  fs::path report = scratch() / "report.json";
  Run r = run("detect --report=" + q(report) + " " + q(in));
  CHECK(r.code_ == 0);
  CHECK(r.err_.empty());
  CHECK(read_file(report) == run("detect --format=json " + q(in)).out_);
  require_error(run("detect --report=" + q(scratch() / "no" / "such" / "dir.json") + " " + q(in)),
                "vecsym: cannot write report: ");
}

TEST_CASE("verbose prints one summary line, and without it stderr stays empty") {
  fs::path in = write_file("two.svg", kTwo);
  Run quiet = run("detect " + q(in));
  CHECK(quiet.err_.empty());
  Run verbose = run("detect --verbose=true " + q(in));
  CHECK(verbose.code_ == 0);
  CHECK(vecsym::testing::count_lines(verbose.err_) == 1);
  CHECK(verbose.err_.rfind("vecsym: ", 0) == 0);
  CHECK(verbose.out_ == quiet.out_);
}

TEST_CASE("the argument list Inkscape 1.2.2 passes for org.vecsym.detect") {
  // Captured from a real run (tests/e2e/inkscape_detect.sh installs the same .inx).
  fs::path in = write_file("ink_ext_XXXXXX.svgAB12CD", kTwo);
  Run r = run("--id=small --command=detect --tab=detect --symmetries=true --reflection=true --rotation=true "
              "--translation=true --scaling=true --corners=true --arrangements=true --mirrored=true "
              "--scaled=true --merge-paths=true --sample-spacing=0.01 --distance-tolerance=0.01 "
              "--signature-tolerance=0.1 --neighbourhood=10 --element-tolerance=0.01 --cluster-window=0.1 "
              "--min-elements=3 --group-elements=true --group-arrangements=true --overlay=true "
              "--symmetry-colour=3760294655 " + q(in));
  INFO(r.err_);
  CHECK(r.code_ == 0);
  CHECK(r.err_.empty());
  CHECK(r.out_.rfind("<svg", 0) == 0);
}

TEST_CASE("reports are byte-identical with --threads=1 and --threads=2") {
  const std::string leaves = std::string(VECSYM_TEST_DATA) + "/examples/leaves.svg";
  for (const std::string& file : {leaves, write_file("two.svg", kTwo).string()}) {
    INFO(file);
    Run one = run("detect --format=json --threads=1 '" + file + "'");
    Run two = run("detect --format=json --threads=2 '" + file + "'");
    CHECK(one.code_ == 0);
    CHECK(one.err_.empty());
    CHECK(!one.out_.empty());
    CHECK(two.out_ == one.out_);
  }
}

TEST_CASE("without symmetries the report is the default one less its symmetries") {
  // Nothing after matching reads the symmetries, so switching them off skips the stage and
  // leaves elements, classes and arrangements as they were.
  const std::string leaves = std::string(VECSYM_TEST_DATA) + "/examples/leaves.svg";
  Run all = run("detect --format=json '" + leaves + "'");
  Run none = run("detect --format=json --symmetries=false '" + leaves + "'");
  REQUIRE(all.code_ == 0);
  REQUIRE(none.code_ == 0);
  CHECK(none.err_.empty());
  nlohmann::json a = nlohmann::json::parse(all.out_), b = nlohmann::json::parse(none.out_);
  REQUIRE_FALSE(a["symmetries"].empty());
  CHECK(b["symmetries"].empty());
  REQUIRE_FALSE(a["arrangements"].empty());
  for (const char* key : {"elements", "classes", "arrangements"}) {
    INFO(key);
    CHECK(b[key] == a[key]);
  }
}

TEST_CASE("edit as a live preview: the document on disk stays as it was and every run starts from it") {
  // Inkscape's live preview runs the extension on a copy of the document each time a parameter
  // changes and, when the dialog is cancelled, shows the document it kept. What the executable
  // must give it: the file it reads is never written, a run carries nothing over from the run
  // before, and the dialog's opening values (no slide, spacing 1, scale 1) change nothing.
  const std::string leaves = std::string(VECSYM_TEST_DATA) + "/examples/leaves.svg";
  Run detected = run("detect '" + leaves + "'");
  REQUIRE(detected.code_ == 0);
  const fs::path doc = write_file("preview.svg", detected.out_);
  const std::string edit = "edit --id=leaf1 --slide-unit=user ";
  Run first = run(edit + "--spacing=1.4 --slide=0 --scale=1 " + q(doc));
  Run second = run(edit + "--spacing=0.8 --slide=12 --scale=1.1 " + q(doc));
  Run fresh = run(edit + "--spacing=0.8 --slide=12 --scale=1.1 " + q(doc));
  Run opening = run(edit + "--spacing=1 --slide=0 --scale=1 " + q(doc));
  for (const Run* r : {&first, &second, &fresh, &opening}) {
    CHECK(r->code_ == 0);
    CHECK(r->err_.empty());
  }
  CHECK(first.out_ != detected.out_);
  CHECK(second.out_ != first.out_);
  CHECK(second.out_ == fresh.out_);
  CHECK(read_file(doc) == detected.out_);
  CHECK(opening.out_ == detected.out_);
}
