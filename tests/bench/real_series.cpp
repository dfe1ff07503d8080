// The real-drawing series: seeded sample of openclipart-svg, one detection each, percentiles.
#include "real_series.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <random>

#include "stage_table.h"
#include "table.h"

namespace vecsym::bench {
namespace {

constexpr double kOverMs = 2000.0;  ///< the "runs over 2 s" column

std::string shown_path(const std::string& path, const std::string& root) {
  if (!root.empty() && path.rfind(root, 0) == 0) {
    std::string rest = path.substr(root.size());
    while (!rest.empty() && rest.front() == '/') rest.erase(rest.begin());
    return rest;
  }
  return path;
}

}  // namespace

std::vector<std::string> package_svgs(const std::string& package, std::string& error) {
  std::vector<std::string> out;
  const std::string command = "dpkg -L " + package + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (pipe) {
    std::string line;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe.get())) {
      line += buf;
      if (line.empty() || line.back() != '\n') continue;
      line.pop_back();
      if (line.size() > 4 && line.compare(line.size() - 4, 4, ".svg") == 0) out.push_back(line);
      line.clear();
    }
  }
  if (out.empty()) error = "`dpkg -L " + package + "` lists no .svg file (apt-get install " + package + ")";
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> seeded_sample(std::vector<std::string> files, int count, std::uint64_t seed) {
  std::sort(files.begin(), files.end());
  std::mt19937_64 engine(seed);
  const std::size_t n = std::min(files.size(), static_cast<std::size_t>(std::max(count, 0)));
  for (std::size_t i = 0; i < n; ++i) {
    // engine() % (size - i): a slight modulo bias, but the same picks on every platform (the
    // standard distributions are not specified bit for bit).
    const std::size_t j = i + static_cast<std::size_t>(engine() % (files.size() - i));
    std::swap(files[i], files[j]);
  }
  files.resize(n);
  std::sort(files.begin(), files.end());
  return files;
}

RealSeriesResult run_real_series(const std::vector<std::string>& files, const BenchConfig& config,
                                 const std::string& root, int slowest, std::ostream& out) {
  RealSeriesResult result;
  result.files_ = static_cast<int>(files.size());
  std::vector<Row> rows;
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < files.size(); ++i) {
    Row row{{shown_path(files[i], root), "real", files[i], 0, {}}, {}};
    std::cerr << "[real " << i + 1 << "/" << files.size() << "] " << row.case_.name_ << " … " << std::flush;
    row.result_ = measure_once(row.case_, config);
    if (row.result_.wall_ms_.count_) {
      std::cerr << fixed(row.result_.wall_ms_.median_, 1) << " ms\n";
      rows.push_back(std::move(row));
    } else {
      std::cerr << "failed\n";
      failures.push_back(row.case_.name_ + ": " + row.result_.error_);
    }
  }
  std::vector<double> wall, cpu;
  std::vector<const Row*> stopped;
  int over = 0;
  for (const Row& row : rows) {
    wall.push_back(row.result_.wall_ms_.median_);
    cpu.push_back(row.result_.cpu_ms_.median_);
    over += row.result_.wall_ms_.median_ > kOverMs;
    if (!row.result_.stopped_at_.empty()) stopped.push_back(&row);
  }
  result.ok_ = static_cast<int>(rows.size());
  result.stopped_ = static_cast<int>(stopped.size());
  if (!wall.empty()) {
    result.p50_ms_ = percentile(wall, 50);
    result.p90_ms_ = percentile(wall, 90);
    result.p99_ms_ = percentile(wall, 99);
    result.max_ms_ = percentile(wall, 100);
  }

  out << "\nReal-drawing series: " << files.size() << " files, each `vecsym detect --format=json --timing FILE`"
      << " once with the default options (time limit 30 s); wall and CPU (user+sys) time in ms, percentiles by"
      << " nearest rank\n";
  Table t({"files", "reports", "rejected", "p50", "p90", "p99", "max", "CPU p50", "CPU p90", "CPU p99", "CPU max",
           "over 2 s", "stopped by the time limit"});
  auto cell = [](const std::vector<double>& v, double p) { return v.empty() ? "-" : fixed(percentile(v, p), 1); };
  t.add({std::to_string(files.size()), std::to_string(rows.size()), std::to_string(failures.size()), cell(wall, 50),
         cell(wall, 90), cell(wall, 99), cell(wall, 100), cell(cpu, 50), cell(cpu, 90), cell(cpu, 99), cell(cpu, 100),
         std::to_string(over), std::to_string(stopped.size())});
  t.print(out);

  std::vector<const Row*> order;
  for (const Row& row : rows) order.push_back(&row);
  std::stable_sort(order.begin(), order.end(), [](const Row* a, const Row* b) {
    return a->result_.wall_ms_.median_ > b->result_.wall_ms_.median_;
  });
  if (order.size() > static_cast<std::size_t>(slowest)) order.resize(static_cast<std::size_t>(slowest));
  out << "\nThe " << order.size() << " slowest: wall and CPU ms, counts, where the time limit stopped\n";
  Table s({"case", "wall ms", "CPU ms", "KB", "curves", "samples", "matches", "stopped_at"});
  for (const Row* row : order) {
    const CaseResult& r = row->result_;
    s.add({row->case_.name_, fixed(r.wall_ms_.median_, 1), fixed(r.cpu_ms_.median_, 1), fixed(r.file_kb_, 0),
           document_count(r, "curves"), document_count(r, "samples"), document_count(r, "matches"), r.stopped_at_.empty() ? "-" : r.stopped_at_});
  }
  s.print(out);
  out << "\nThe " << order.size() << " slowest: the report's timing_ms, ms (outside = wall time − total)\n";
  print_stage_table(order, out);
  if (!failures.empty()) {
    out << "\nRejected (no report)\n";
    for (const auto& f : failures) out << "- " << f << "\n";
  }
  return result;
}

}  // namespace vecsym::bench
