// vecsym_bench: times the whole `vecsym detect --format=json` process on named real drawings and
// on generated scenes of growing size, next to a no-op inkex effect, on a seeded sample of
// openclipart drawings and on star polygons, and prints its tables (wall time, stages, peak RSS,
// counts, log-log slope, percentiles, targets; docs/performance.md). `--only` picks the suites.
// Always exits 0 once the tables are printed: a benchmark reports, it does not judge.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "machine.h"
#include "measure.h"
#include "real_series.h"
#include "process.h"
#include "scene_layout.h"
#include "stage_table.h"
#include "star_series.h"
#include "table.h"
#include "vecsym/options.h"

namespace fs = std::filesystem;

namespace vecsym::bench {
namespace {

/// Real drawings: (label, path under the openclipart svg folder). The wreath comes first.
struct Drawing {
  const char* label_;
  const char* path_;
};
constexpr Drawing kDrawings[] = {
    {"wreath", "decorations/wreath_of_evergreen_with_red_berries_01.svg"},
    {"holly wreath", "decorations/evergreen_wreath_with_large_holly_01.svg"},
    {"gold chain", "signs_and_symbols/money/gold_chain_curved_as_a__01.svg"},
    {"heart tiles", "recreation/holiday/valentines/heart_tiles_jon_phillips_01.svg"},
    {"geometric tiles", "decorations/motivo_geometrico_archit_01.svg"},
};
constexpr const char* kWreath = "wreath";
/// The floor: a one-line drawing, so that what every run pays (exec, dynamic loading of lib2geom
/// and its dependencies, exit) shows on its own row.
constexpr const char* kFloorLabel = "floor: one line";
constexpr const char* kFloorSvg =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\"><path d=\"M 10 10 L 90 90\"/></svg>\n";

const std::vector<int> kDefaultSizes = {10, 30, 100, 300, 1000, 3000};
constexpr int kQuickMaxSize = 100;
constexpr int kDefaultStageRuns = 3;
constexpr const char* kSeriesDefaults = "defaults";  ///< plain `vecsym detect --format=json`
constexpr const char* kSeriesPerTile = "per-tile";   ///< scene-size fractions scaled to one tile

// The suites `--only` chooses from.
constexpr const char* kSuiteDrawings = "drawings";    ///< the floor and the five named drawings
constexpr const char* kSuiteGenerated = "generated";  ///< generated scenes of N elements
constexpr const char* kSuiteReal = "real";            ///< the seeded openclipart sample
constexpr const char* kSuiteStars = "stars";          ///< star polygons {N/k}
constexpr const char* kRealPackage = "openclipart-svg";
constexpr int kRealCount = 200, kQuickRealCount = 5, kRealSlowest = 10;
constexpr std::uint64_t kRealSeed = 20;
constexpr int kStarFirst = 5, kStarLast = 120, kQuickStarLast = 8;

// Performance targets (docs/performance.md): informative, never the exit code.
constexpr double kWreathMedianMs = 50.0;
constexpr double kWreathSpeedup = 4.0;
constexpr int kLargeN = 3000;
constexpr double kLargeMedianMs = 3000.0;
constexpr int kSlopeFrom = 100, kSlopeTo = 3000;
constexpr double kMaxSlope = 1.2;
constexpr double kRealP90Ms = 500.0, kRealP99Ms = 2000.0, kRealMaxMs = 10000.0;
constexpr double kStarMaxMs = 100.0;
constexpr double kLargeRssMb = 300.0;
constexpr double kAllN = 1e300;  ///< upper bound of "all N"

/// Options of the per-tile series: every option given as a fraction of the scene size is scaled
/// by tile/canvas, so that each tile is sampled and matched as finely as a one-tile scene is.
std::vector<std::string> per_tile_options(double factor) {
  std::vector<std::string> out;
  DetectOptions defaults;
  for_each_option(defaults, [&](const OptionInfo& o) {
    auto* value = std::get_if<double*>(&o.ref_);
    if (!value || std::string(o.help_).find("fraction of scene size") == std::string::npos) return;
    std::ostringstream arg;
    arg.precision(6);
    arg << "--" << o.name_ << "=" << **value * factor;
    out.push_back(arg.str());
  });
  return out;
}

void print_main_table(const std::vector<Row>& rows, bool inkex) {
  std::vector<std::string> headers = {"case", "KB", "N", "curves", "samples", "matches", "median ms", "min",
                                      "max", "runs", "CPU ms", "RSS MB"};
  if (inkex) headers.insert(headers.end(), {"inkex ms", "inkex min", "inkex/vecsym"});
  Table t(headers);
  for (const Row& row : rows) {
    const CaseResult& r = row.result_;
    std::vector<std::string> cells = {row.case_.name_, fixed(r.file_kb_, 0),
                                      row.case_.n_ ? std::to_string(row.case_.n_) : "-"};
    if (row.skipped_) {
      cells.push_back("skipped");
      t.add(cells);
      continue;
    }
    cells.insert(cells.end(), {document_count(r, "curves"), document_count(r, "samples"), document_count(r, "matches"),
                               summary_ms(r.wall_ms_, &Summary::median_), summary_ms(r.wall_ms_, &Summary::min_),
                               summary_ms(r.wall_ms_, &Summary::max_), std::to_string(r.wall_ms_.count_),
                               summary_ms(r.cpu_ms_, &Summary::median_), r.wall_ms_.count_ ? fixed(r.max_rss_mb_, 1) : "-"});
    if (inkex) {
      if (r.inkex_ms_) {
        cells.insert(cells.end(), {summary_ms(*r.inkex_ms_, &Summary::median_), summary_ms(*r.inkex_ms_, &Summary::min_)});
        cells.push_back(r.wall_ms_.count_ && r.wall_ms_.median_ > 0
                            ? fixed(r.inkex_ms_->median_ / r.wall_ms_.median_, 1) + "x"
                            : "-");
      } else {
        cells.insert(cells.end(), {"-", "-", "-"});
      }
    }
    t.add(cells);
  }
  t.print(std::cout);
}

void print_stages(const std::vector<Row>& rows, int stage_runs) {
  std::cout << "\nStage times, ms: the report's timing_ms, median of " << stage_runs
            << " --timing run(s);\n"
            << "outside = that run's wall time − its total (exec, reading and parsing the SVG, writing the report, "
               "exit)\n";
  std::vector<const Row*> shown;
  for (const Row& row : rows) shown.push_back(&row);
  print_stage_table(shown, std::cout);
}

/// N and median wall time of the successful rows of one series.
void series_points(const std::vector<Row>& rows, const std::string& series, std::vector<double>& n,
                   std::vector<double>& t) {
  for (const Row& row : rows)
    if (row.case_.series_ == series && !row.skipped_ && row.result_.wall_ms_.count_) {
      n.push_back(row.case_.n_);
      t.push_back(row.result_.wall_ms_.median_);
    }
}

std::optional<LogLogFit> series_slope(const std::vector<Row>& rows, const std::string& series, double lo, double hi) {
  std::vector<double> n, t;
  series_points(rows, series, n, t);
  return log_log_slope(n, t, lo, hi);
}

const Row* find_row(const std::vector<Row>& rows, const std::string& series, int n, const std::string& name = "") {
  for (const Row& row : rows)
    if (row.case_.series_ == series && row.case_.n_ == n && (name.empty() || row.case_.name_ == name))
      return &row;
  return nullptr;
}

/// "1.12", or "1.12 (N 100..1000)" when the points do not span [lo, hi].
std::string slope_text(const std::optional<LogLogFit>& s, double lo, double hi) {
  if (!s) return "-";
  std::string text = fixed(s->slope_, 2);
  if (s->x_min_ > lo || s->x_max_ < hi)
    text += " (N " + fixed(s->x_min_, 0) + ".." + fixed(s->x_max_, 0) + ")";
  return text;
}

void print_slopes(const std::vector<Row>& rows, const std::vector<std::string>& series) {
  std::cout << "\nLog-log slope of median wall time against N (least squares)\n";
  Table t({"series", "N " + std::to_string(kSlopeFrom) + ".." + std::to_string(kSlopeTo), "all N",
           "samples slope (all N)"});
  for (const auto& s : series) {
    std::vector<double> n, samples;
    for (const Row& row : rows)
      if (row.case_.series_ == s && !row.skipped_ && row.result_.document_.count("samples")) {
        n.push_back(row.case_.n_);
        samples.push_back(row.result_.document_.at("samples"));
      }
    t.add({s, slope_text(series_slope(rows, s, kSlopeFrom, kSlopeTo), kSlopeFrom, kSlopeTo),
           slope_text(series_slope(rows, s, 0, kAllN), 0, kAllN), slope_text(log_log_slope(n, samples, 0, kAllN), 0, kAllN)});
  }
  t.print(std::cout);
}

void print_targets(const std::vector<Row>& rows, const std::vector<std::string>& series,
                   const std::optional<RealSeriesResult>& real, const std::optional<StarSeriesResult>& stars) {
  std::cout << "\nTargets (informative, the exit code does not depend on them)\n";
  Table t({"target", "measured", "limit", "result"});
  auto verdict = [](std::optional<double> v, bool pass) { return !v ? "n/a" : pass ? "PASS" : "FAIL"; };
  auto add = [&](const std::string& name, std::optional<double> v, const std::string& unit, bool at_most,
                 double limit, int digits) {
    const bool pass = v && (at_most ? *v <= limit : *v >= limit);
    t.add({name, v ? fixed(*v, digits) + unit : "-", std::string(at_most ? "≤ " : "≥ ") + fixed(limit, digits) + unit,
           verdict(v, pass)});
  };
  const Row* wreath = find_row(rows, "drawing", 0, kWreath);
  std::optional<double> wreath_ms, wreath_ratio;
  if (wreath && wreath->result_.wall_ms_.count_) {
    wreath_ms = wreath->result_.wall_ms_.median_;
    if (wreath->result_.inkex_ms_ && *wreath_ms > 0) wreath_ratio = wreath->result_.inkex_ms_->median_ / *wreath_ms;
  }
  if (wreath) {
    add("wreath median", wreath_ms, " ms", true, kWreathMedianMs, 1);
    add("wreath: inkex no-op / vecsym", wreath_ratio, "x", false, kWreathSpeedup, 1);
  }
  if (real) {
    add("real drawings p90", real->p90_ms_, " ms", true, kRealP90Ms, 0);
    add("real drawings p99", real->p99_ms_, " ms", true, kRealP99Ms, 0);
    add("real drawings max", real->max_ms_, " ms", true, kRealMaxMs, 0);
    add("real drawings stopped by the time limit", real->stopped_, "", true, 0, 0);
  }
  if (stars) add("slowest star " + stars->slowest_, stars->max_ms_, " ms", true, kStarMaxMs, 1);
  for (const auto& s : series) {
    const Row* large = find_row(rows, s, kLargeN);
    if (!large) continue;
    std::optional<double> large_ms, large_rss;
    if (!large->skipped_ && large->result_.wall_ms_.count_) {
      large_ms = large->result_.wall_ms_.median_;
      large_rss = large->result_.max_rss_mb_;
    } else if (large->skipped_ || large->result_.timed_out_) {
      large_ms = 1e300;  // did not finish: fails the time target
    }
    const std::string tag = " (" + s + ")";
    if (large_ms && *large_ms >= 1e300)
      t.add({"N=" + std::to_string(kLargeN) + " median" + tag, "timeout", "≤ " + fixed(kLargeMedianMs, 0) + " ms",
             "FAIL"});
    else
      add("N=" + std::to_string(kLargeN) + " median" + tag, large_ms, " ms", true, kLargeMedianMs, 0);
    // The slope target needs both ends of the range measured.
    std::optional<double> slope;
    if (auto fit = series_slope(rows, s, kSlopeFrom, kSlopeTo); fit && fit->x_min_ == kSlopeFrom && fit->x_max_ == kSlopeTo)
      slope = fit->slope_;
    add("slope N " + std::to_string(kSlopeFrom) + ".." + std::to_string(kSlopeTo) + tag, slope, "", true, kMaxSlope,
        2);
    add("peak RSS at N=" + std::to_string(kLargeN) + tag, large_rss, " MB", true, kLargeRssMb, 0);
  }
  t.print(std::cout);
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

}  // namespace
}  // namespace vecsym::bench

int main(int argc, char** argv) {
  using namespace vecsym::bench;
  CLI::App app{"vecsym_bench: wall time, stages, peak RSS and counts of `vecsym detect --format=json`, "
               "next to a no-op inkex effect"};
  BenchConfig config;
  config.exe_ = VECSYM_BENCH_EXE;
  config.python_ = "/usr/bin/python3";
  config.inkex_dir_ = "/usr/share/inkscape/extensions";
  config.inkex_script_ = VECSYM_BENCH_INKEX_SCRIPT;
  std::string drawings_dir = "/usr/share/openclipart/svg", work_dir, scene_exe = VECSYM_BENCH_SCENE_EXE;
  std::vector<int> sizes = kDefaultSizes;
  std::vector<std::string> series = {kSeriesDefaults, kSeriesPerTile};
  bool quick = false, no_inkex = false, no_drawings = false;
  std::vector<std::string> suites = {kSuiteDrawings, kSuiteGenerated, kSuiteReal, kSuiteStars};
  int real_count = kRealCount, real_slowest = kRealSlowest;
  std::uint64_t real_seed = kRealSeed;
  std::vector<int> star_range = {kStarFirst, kStarLast};
  int stage_runs = kDefaultStageRuns;
  double timeout_s = static_cast<double>(config.timeout_.count()) / 1000.0;
  double budget_s = static_cast<double>(config.case_budget_.count()) / 1000.0;
  app.add_flag("--quick", quick, "smoke run: N <= " + std::to_string(kQuickMaxSize) + ", " +
                                     std::to_string(kQuickRealCount) + " real drawings, stars N <= " +
                                     std::to_string(kQuickStarLast) + ", 1 run each, inkex skipped when absent");
  app.add_option("--only", suites, "suites to run: drawings, generated, real, stars")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--real-count", real_count, "files in the real-drawing sample")->capture_default_str();
  app.add_option("--real-seed", real_seed, "seed of the real-drawing sample")->capture_default_str();
  app.add_option("--real-slowest", real_slowest, "slowest real drawings shown with their stages")
      ->capture_default_str();
  app.add_option("--stars", star_range, "first and last N of the star series")
      ->expected(2)
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--exe", config.exe_, "the vecsym executable")->capture_default_str();
  app.add_option("--detect-option", config.detect_options_,
                 "an option added to every vecsym detect run, e.g. --detect-option=--analytic-shapes=false (repeatable)");
  app.add_option("--runs", config.runs_, "timed runs per case (median, min, max)")->capture_default_str();
  app.add_option("--stage-runs", stage_runs, "--timing runs per case for the stage table")->capture_default_str();
  app.add_option("--sizes", sizes, "generated scene sizes N")->delimiter(',')->capture_default_str();
  app.add_option("--series", series, "generated series: defaults, per-tile")->delimiter(',')->capture_default_str();
  app.add_option("--scene-exe", scene_exe, "the scene generator")->capture_default_str();
  app.add_option("--drawings-dir", drawings_dir, "openclipart svg folder")->capture_default_str();
  app.add_flag("--no-drawings", no_drawings, "skip the real drawings");
  app.add_flag("--no-inkex", no_inkex, "do not time the inkex no-op");
  app.add_option("--python", config.python_, "python with Inkscape's inkex")->capture_default_str();
  app.add_option("--inkex-dir", config.inkex_dir_, "PYTHONPATH for inkex")->capture_default_str();
  app.add_option("--inkex-script", config.inkex_script_, "the no-op effect")->capture_default_str();
  app.add_option("--timeout", timeout_s, "seconds before a run is killed")->capture_default_str();
  app.add_option("--case-budget", budget_s, "seconds per case after which no more runs start")
      ->capture_default_str();
  app.add_option("--workdir", work_dir, "where generated scenes are written (default: a new temp dir)");
  CLI11_PARSE(app, argc, argv);

  if (quick) {
    config.runs_ = 1;
    stage_runs = 1;
    std::erase_if(sizes, [](int n) { return n > kQuickMaxSize; });
    real_count = std::min(real_count, kQuickRealCount);
    star_range[1] = std::min(star_range[1], kQuickStarLast);
  }
  auto chosen = [&](const char* suite) { return std::find(suites.begin(), suites.end(), suite) != suites.end(); };
  for (const auto& suite : suites)
    if (suite != kSuiteDrawings && suite != kSuiteGenerated && suite != kSuiteReal && suite != kSuiteStars) {
      std::cerr << "vecsym_bench: unknown suite " << suite << "\n";
      return 2;
    }
  if (no_drawings) std::erase(suites, std::string(kSuiteDrawings));
  if (!chosen(kSuiteGenerated)) sizes.clear();
  config.stage_runs_ = std::max(1, stage_runs);
  config.runs_ = std::max(1, config.runs_);
  config.timeout_ = std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000.0));
  config.case_budget_ = std::chrono::milliseconds(static_cast<long long>(budget_s * 1000.0));
  if (!fs::exists(config.exe_)) {
    std::cerr << "vecsym_bench: no executable at " << config.exe_ << "\n";
    return 1;
  }
  std::string inkex_note;
  config.inkex_ = !no_inkex && chosen(kSuiteDrawings);
  if (config.inkex_ && !(fs::exists(config.python_) && fs::exists(config.inkex_script_) &&
                         fs::exists(fs::path(config.inkex_dir_) / "inkex"))) {
    config.inkex_ = false;
    inkex_note = "inkex no-op skipped: " + config.python_ + ", " + config.inkex_script_ + " or " +
                 config.inkex_dir_ + "/inkex missing";
  }
  if (work_dir.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "vecsym-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
      std::cerr << "vecsym_bench: cannot create a temp dir\n";
      return 1;
    }
    work_dir = tmpl;
  }
  fs::create_directories(work_dir);
  config.scratch_dir_ = work_dir;

  // The cases: drawings first, then each generated series by increasing N.
  std::vector<Row> rows;
  std::vector<std::string> notes;
  if (!inkex_note.empty()) notes.push_back(inkex_note);
  if (chosen(kSuiteDrawings)) {
    const fs::path floor_path = fs::path(work_dir) / "floor.svg";
    std::ofstream(floor_path) << kFloorSvg;
    rows.push_back({{kFloorLabel, "drawing", floor_path.string(), 0, {}}, {}});
    for (const Drawing& d : kDrawings) {
      const fs::path path = fs::path(drawings_dir) / d.path_;
      if (fs::exists(path)) rows.push_back({{d.label_, "drawing", path.string(), 0, {}}, {}});
      else notes.push_back(std::string("drawing missing: ") + path.string());
    }
  }
  std::sort(sizes.begin(), sizes.end());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  for (int n : sizes) {
    const SceneLayout layout = scene_layout(n);
    const fs::path path = fs::path(work_dir) / ("generated-" + std::to_string(n) + ".svg");
    const ProcessResult made = run_process({{scene_exe, std::to_string(n), path.string()}, {}, "/dev/null"});
    if (!made.ok()) {
      std::cerr << "vecsym_bench: " << scene_exe << " " << n << " failed: " << made.stderr_ << "\n";
      return 1;
    }
    for (const auto& s : series) {
      Case c{"gen N=" + std::to_string(n) + " " + s, s, path.string(), n, {}};
      if (s == kSeriesPerTile) c.options_ = per_tile_options(layout.tile_ / layout.canvas_);
      else if (s != kSeriesDefaults) {
        std::cerr << "vecsym_bench: unknown series " << s << "\n";
        return 2;
      }
      rows.push_back({c, {}});
    }
  }

  const Machine machine = this_machine();
  const std::string load_start = load_average();
  std::set<std::string> timed_out_series;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Row& row = rows[i];
    std::cerr << "[" << i + 1 << "/" << rows.size() << "] " << row.case_.name_ << " … " << std::flush;
    if (timed_out_series.count(row.case_.series_)) {
      row.skipped_ = true;
      notes.push_back(row.case_.name_ + ": skipped, a smaller N of this series timed out");
      std::cerr << "skipped\n";
      continue;
    }
    // The inkex no-op depends only on the file: time it once per file.
    const Row* same_file = nullptr;
    for (std::size_t j = 0; j < i; ++j)
      if (rows[j].case_.path_ == row.case_.path_ && rows[j].result_.inkex_ms_) same_file = &rows[j];
    BenchConfig case_config = config;
    case_config.inkex_ = config.inkex_ && !same_file;
    row.result_ = measure_case(row.case_, case_config);
    if (same_file) row.result_.inkex_ms_ = same_file->result_.inkex_ms_;
    if (row.result_.timed_out_ && row.case_.series_ != "drawing") timed_out_series.insert(row.case_.series_);
    if (!row.result_.error_.empty()) notes.push_back(row.case_.name_ + ": " + row.result_.error_);
    std::cerr << (row.result_.wall_ms_.count_ ? fixed(row.result_.wall_ms_.median_, 1) + " ms" : "failed") << "\n";
  }
  // The series of many files, printed after the main tables.
  std::ostringstream series_out;
  std::optional<RealSeriesResult> real;
  if (chosen(kSuiteReal)) {
    std::string error;
    const std::vector<std::string> all = package_svgs(kRealPackage, error);
    if (all.empty()) {
      notes.push_back("real-drawing series skipped: " + error);
    } else {
      const std::vector<std::string> sample = seeded_sample(all, real_count, real_seed);
      series_out << "\nReal-drawing sample: " << sample.size() << " of the " << all.size() << " .svg files of `dpkg -L "
                 << kRealPackage << "`, sorted, then a partial Fisher–Yates shuffle on mt19937_64 seeded "
                 << real_seed << " (--real-count, --real-seed)\n";
      real = run_real_series(sample, config, drawings_dir, real_slowest, series_out);
    }
  }
  std::optional<StarSeriesResult> stars;
  if (chosen(kSuiteStars)) stars = run_star_series(star_range[0], star_range[1], scene_exe, config, series_out);
  const std::string load_end = load_average();

  std::cout << "vecsym_bench: " << machine.cpu_ << ", " << machine.cores_ << " logical CPUs, "
            << fixed(machine.memory_gb_, 0) << " GB, " << machine.kernel_ << "\n"
            << "load average at start " << load_start << ", at end " << load_end;
  if (load_now() > 0.5 * machine.cores_) std::cout << " (busy machine: timings are noisy, compare min columns)";
  std::cout << "\nexe " << config.exe_ << "; " << config.runs_ << " timed run(s) per case; generated scenes in "
            << work_dir << "\n";
  std::cout << "wall time: `vecsym detect --format=json FILE > /dev/null`, spawn to reaped; CPU: median user+sys of "
               "the same runs; RSS: largest ru_maxrss";
  if (config.inkex_)
    std::cout << "\ninkex: PYTHONPATH=" << config.inkex_dir_ << " " << config.python_ << " " << config.inkex_script_
              << " FILE > /dev/null, runs alternating with vecsym's";
  if (!sizes.empty()) {
    const SceneLayout largest = scene_layout(sizes.back());
    std::cout << "\nseries: " << kSeriesDefaults << " = no options; " << kSeriesPerTile
              << " = every 'fraction of scene size' option × tile/canvas, e.g. at N=" << sizes.back() << ": "
              << join(per_tile_options(largest.tile_ / largest.canvas_), " ");
  }
  std::cout << "\n";
  const ProcessResult floor = run_process({{"/bin/true"}, {}, "/dev/null"});
  std::cout << "RSS floor (the same measurement of /bin/true): " << fixed(floor.max_rss_mb_, 1) << " MB\n\n";
  if (!rows.empty()) {
    print_main_table(rows, config.inkex_);
    print_stages(rows, config.stage_runs_);
  }
  if (!sizes.empty()) print_slopes(rows, series);
  std::cout << series_out.str();
  print_targets(rows, sizes.empty() ? std::vector<std::string>{} : series, real, stars);
  if (!notes.empty()) {
    std::cout << "\nNotes\n";
    for (const auto& n : notes) std::cout << "- " << n << "\n";
  }
  return 0;
}
