// The star series: {N/1} and {N/k} for each N, one detection each.
#include "star_series.h"

#include <iostream>

#include "process.h"
#include "stage_table.h"
#include "support/star_polygon.h"
#include "table.h"

namespace vecsym::bench {

StarSeriesResult run_star_series(int first, int last, const std::string& scene_exe, const BenchConfig& config,
                                 std::ostream& out) {
  StarSeriesResult result;
  constexpr const char* kDrawings[] = {"path", "edges", "clones"};
  Table t({"N", "k", "{N/1} path", "edges", "clones", "{N/k} path", "edges", "clones", "{N/k} path CPU",
           "samples", "matches"});
  auto run = [&](int n, int k, const std::string& drawing, CaseResult& r) {
    const std::string label = "{" + std::to_string(n) + "/" + std::to_string(k) + "} " + drawing;
    const std::string path = config.scratch_dir_ + "/star-" + std::to_string(n) + "-" + std::to_string(k) + "-" +
                             drawing + ".svg";
    std::cerr << "[stars] " << label << " … " << std::flush;
    const ProcessResult made = run_process(
        {{scene_exe, "--star", std::to_string(n), std::to_string(k), path, drawing}, {}, "/dev/null"});
    if (!made.ok()) {
      r.error_ = "writing " + label + " failed";
    } else {
      r = measure_once({label, "stars", path, n, {}}, config);
    }
    ++result.runs_;
    if (!r.wall_ms_.count_) {
      ++result.failed_;
      std::cerr << "failed\n";
      return;
    }
    std::cerr << fixed(r.wall_ms_.median_, 1) << " ms\n";
    if (!result.max_ms_ || r.wall_ms_.median_ > *result.max_ms_) {
      result.max_ms_ = r.wall_ms_.median_;
      result.slowest_ = label;
    }
  };
  auto wall = [](const CaseResult& r) { return r.wall_ms_.count_ ? fixed(r.wall_ms_.median_, 1) : "failed"; };
  for (int n = first; n <= last; ++n) {
    const int k = testing::spikiest_step(n);
    std::vector<std::string> row = {std::to_string(n), std::to_string(k)};
    CaseResult star_path;
    for (int step : {1, k}) {
      for (const char* drawing : kDrawings) {
        if (step == k && k == 1) {
          row.push_back("-");
          continue;
        }
        CaseResult r;
        run(n, step, drawing, r);
        row.push_back(wall(r));
        if (step == k && std::string(drawing) == "path") star_path = r;
      }
    }
    if (k > 1 && star_path.wall_ms_.count_) {
      row.push_back(fixed(star_path.cpu_ms_.median_, 1));
      row.push_back(document_count(star_path, "samples"));
      row.push_back(document_count(star_path, "matches"));
    } else {
      for (int c = 0; c < 3; ++c) row.push_back("-");
    }
    t.add(row);
  }
  out << "\nStar series: regular star polygons {N/k} (k = 1: the polygon; k = N/2 rounded down to a step "
         "coprime with N) drawn as one closed path, as N one-edge paths and as N <use> clones of one spike; "
         "each `vecsym detect --format=json --timing FILE` once; wall ms\n";
  t.print(out);
  return result;
}

}  // namespace vecsym::bench
