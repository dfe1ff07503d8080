// measure_case(): --timing runs for the report, then timed runs of vecsym and inkex, alternating.
#include "measure.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "process.h"

namespace vecsym::bench {
namespace {

std::string first_line(const std::string& s) {
  std::string line = s.substr(0, s.find('\n'));
  constexpr std::size_t kShown = 120;
  return line.size() > kShown ? line.substr(0, kShown) + "…" : line;
}

std::string failure(const std::string& what, const ProcessResult& r) {
  if (!r.started_) return what + " did not start: " + first_line(r.stderr_);
  if (r.timed_out_) return what + " timed out";
  return what + " exit " + std::to_string(r.exit_code_) + (r.stderr_.empty() ? "" : ": " + first_line(r.stderr_));
}

/// Reads timing_ms and document from a report; false (and `error`) when it is not one.
bool read_report(const std::string& path, std::map<std::string, std::vector<double>>& stages,
                 std::map<std::string, double>& document, std::string& stopped_at, std::string& error) {
  // Keep only the two small top-level objects: the benchmark's own RSS must stay small, since a
  // spawned child's ru_maxrss starts from it.
  std::ifstream in(path);
  auto keep = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (depth == 1 && event == nlohmann::json::parse_event_t::key)
      return parsed == "timing_ms" || parsed == "document";
    return true;
  };
  nlohmann::json report = nlohmann::json::parse(in, keep, false);
  if (report.is_discarded() || !report.is_object()) {
    error = "report is not JSON";
    return false;
  }
  if (auto t = report.find("timing_ms"); t != report.end() && t->is_object())
    for (const auto& [stage, ms] : t->items())
      if (ms.is_number()) stages[stage].push_back(ms.get<double>());
  if (auto d = report.find("document"); d != report.end() && d->is_object()) {
    for (const auto& [key, value] : d->items()) {
      if (value.is_number()) document[key] = value.get<double>();
      else if (key == "stopped_at" && value.is_string()) stopped_at = value.get<std::string>();
    }
  }
  return true;
}

/// The per-stage summaries of the report runs, in pipeline order.
void set_stages(const std::map<std::string, std::vector<double>>& stages, CaseResult& out) {
  for (const auto& [stage, values] : stages) {
    out.stages_ms_[stage] = summarize(values);
    out.stage_order_.push_back(stage);
  }
  out.stage_order_ = pipeline_order(out.stage_order_);
}

}  // namespace

std::vector<std::string> pipeline_order(std::vector<std::string> stages) {
  static const std::vector<std::string> kOrder = {"load",     "scan",         "sample", "match",  "symmetry",
                                                  "elements", "arrangements", "unwarp", "report", "total"};
  auto rank = [](const std::string& s) {
    auto it = std::find(kOrder.begin(), kOrder.end(), s);
    return it == kOrder.end() ? kOrder.size() - 1 : static_cast<std::size_t>(it - kOrder.begin());
  };
  std::stable_sort(stages.begin(), stages.end(), [&](const std::string& a, const std::string& b) {
    const auto ra = rank(a), rb = rank(b);
    return ra != rb ? ra < rb : (a == "total" ? false : b == "total" ? true : a < b);
  });
  return stages;
}

std::vector<std::string> detect_argv(const BenchConfig& config, const Case& c, bool timing) {
  std::vector<std::string> argv = {config.exe_, "detect", "--format=json"};
  if (timing) argv.push_back("--timing");
  argv.insert(argv.end(), config.detect_options_.begin(), config.detect_options_.end());
  argv.insert(argv.end(), c.options_.begin(), c.options_.end());
  argv.push_back(c.path_);
  return argv;
}

CaseResult measure_case(const Case& c, const BenchConfig& config) {
  CaseResult out;
  std::error_code ec;
  out.file_kb_ = static_cast<double>(std::filesystem::file_size(c.path_, ec)) / 1024.0;

  // Report runs first: the first of them also warms the page cache for the timed runs.
  double spent_ms = 0.0;
  const double budget_ms = static_cast<double>(config.case_budget_.count());
  std::map<std::string, std::vector<double>> stages;
  std::vector<double> outside;
  const std::string report_path = config.scratch_dir_ + "/report.json";
  for (int k = 0; k < config.stage_runs_ && out.error_.empty() && (k == 0 || spent_ms < budget_ms); ++k) {
    ProcessSpec spec{detect_argv(config, c, true), {}, report_path, config.timeout_};
    ProcessResult r = run_process(spec);
    spent_ms += r.wall_ms_;
    if (!r.ok()) {
      out.error_ = failure("vecsym", r);
      out.timed_out_ = r.timed_out_;
    } else if (read_report(report_path, stages, out.document_, out.stopped_at_, out.error_) && stages.count("total") &&
               stages["total"].size() == outside.size() + 1) {
      outside.push_back(r.wall_ms_ - stages["total"].back());
    }
  }
  out.outside_ms_ = summarize(outside);
  set_stages(stages, out);

  // Timed runs, vecsym and inkex alternating so that drifting load hits both alike.
  std::vector<double> wall, cpu, inkex;
  const ProcessSpec detect{detect_argv(config, c, false), {}, "/dev/null", config.timeout_};
  const ProcessSpec noop{{config.python_, config.inkex_script_, c.path_},
                         {{"PYTHONPATH", config.inkex_dir_}}, "/dev/null", config.timeout_};
  std::string inkex_error;
  for (int k = 0; k < config.runs_ && (k == 0 || spent_ms < budget_ms); ++k) {
    if (out.error_.empty()) {
      ProcessResult r = run_process(detect);
      spent_ms += r.wall_ms_;
      if (r.ok()) {
        wall.push_back(r.wall_ms_);
        cpu.push_back(r.cpu_ms_);
        out.max_rss_mb_ = std::max(out.max_rss_mb_, r.max_rss_mb_);
      } else {
        out.error_ = failure("vecsym", r);
        out.timed_out_ = r.timed_out_;
      }
    }
    if (config.inkex_ && inkex_error.empty()) {
      ProcessResult r = run_process(noop);
      spent_ms += r.wall_ms_;
      if (r.ok()) inkex.push_back(r.wall_ms_);
      else inkex_error = failure("inkex", r);
    }
  }
  out.wall_ms_ = summarize(wall);
  out.cpu_ms_ = summarize(cpu);
  if (config.inkex_ && inkex_error.empty()) out.inkex_ms_ = summarize(inkex);
  if (!inkex_error.empty()) out.error_ += (out.error_.empty() ? "" : "; ") + inkex_error;
  return out;
}

CaseResult measure_once(const Case& c, const BenchConfig& config) {
  CaseResult out;
  std::error_code ec;
  out.file_kb_ = static_cast<double>(std::filesystem::file_size(c.path_, ec)) / 1024.0;
  const std::string report_path = config.scratch_dir_ + "/report.json";
  const ProcessResult r = run_process({detect_argv(config, c, true), {}, report_path, config.timeout_});
  if (!r.ok()) {
    out.error_ = failure("vecsym", r);
    out.timed_out_ = r.timed_out_;
    return out;
  }
  std::map<std::string, std::vector<double>> stages;
  if (!read_report(report_path, stages, out.document_, out.stopped_at_, out.error_)) return out;
  out.wall_ms_ = summarize({r.wall_ms_});
  out.cpu_ms_ = summarize({r.cpu_ms_});
  out.max_rss_mb_ = r.max_rss_mb_;
  set_stages(stages, out);
  if (auto total = out.stages_ms_.find("total"); total != out.stages_ms_.end())
    out.outside_ms_ = summarize({r.wall_ms_ - total->second.median_});
  return out;
}

}  // namespace vecsym::bench
