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
  Table t({"N", "k", "{N/1} ms", "{N/1} CPU", "{N/k} ms", "{N/k} CPU", "{N/k} samples", "{N/k} matches"});
  auto run = [&](int n, int k, CaseResult& r) {
    const std::string label = "{" + std::to_string(n) + "/" + std::to_string(k) + "}";
    const std::string path = config.scratch_dir_ + "/star-" + std::to_string(n) + "-" + std::to_string(k) + ".svg";
    std::cerr << "[stars] " << label << " … " << std::flush;
    const ProcessResult made =
        run_process({{scene_exe, "--star", std::to_string(n), std::to_string(k), path}, {}, "/dev/null"});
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
  auto cells = [](const CaseResult& r) -> std::vector<std::string> {
    if (!r.wall_ms_.count_) return {"failed", "-"};
    return {fixed(r.wall_ms_.median_, 1), fixed(r.cpu_ms_.median_, 1)};
  };
  for (int n = first; n <= last; ++n) {
    const int k = testing::spikiest_step(n);
    CaseResult polygon, star;
    run(n, 1, polygon);
    if (k > 1) run(n, k, star);
    std::vector<std::string> row = {std::to_string(n), std::to_string(k)};
    for (const auto& c : cells(polygon)) row.push_back(c);
    if (k > 1) {
      for (const auto& c : cells(star)) row.push_back(c);
      row.push_back(document_count(star, "samples"));
      row.push_back(document_count(star, "matches"));
    }
    t.add(row);
  }
  out << "\nStar series: regular star polygons {N/k} as one closed path (k = 1: the polygon; k = N/2 rounded down "
         "to a step coprime with N), each `vecsym detect --format=json --timing FILE` once; wall and CPU ms\n";
  t.print(out);
  return result;
}

}  // namespace vecsym::bench
