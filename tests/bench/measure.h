#pragma once
/// Measuring one benchmark case: the `vecsym detect` process (wall time, peak RSS), its report
/// (stage times, sample and match counts) and, side by side, the inkex no-op on the same file.
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stats.h"

namespace vecsym::bench {

struct BenchConfig {
  std::string exe_;                  ///< the vecsym executable
  int runs_ = 5;                     ///< timed runs of each process
  int stage_runs_ = 3;               ///< --timing runs whose report is read
  std::chrono::milliseconds timeout_{120'000};
  /// Once a case has spent this long, no further runs are started (the runs column says how many
  /// were made); keeps the whole benchmark bounded while a stage is still slow.
  std::chrono::milliseconds case_budget_{90'000};
  bool inkex_ = true;                ///< also time the inkex no-op
  std::string python_, inkex_dir_, inkex_script_;
  std::string scratch_dir_;          ///< where reports of the --timing runs go
  std::vector<std::string> detect_options_;  ///< added to every `vecsym detect` (--detect-option)
};

struct Case {
  std::string name_;                 ///< row label
  std::string series_;               ///< "drawing", or the generated series name
  std::string path_;                 ///< the SVG file
  int n_ = 0;                        ///< generated elements (0 for drawings)
  std::vector<std::string> options_; ///< extra `vecsym detect` options
};

struct CaseResult {
  Summary wall_ms_;                            ///< vecsym detect --format=json > /dev/null
  Summary cpu_ms_;                             ///< user + system CPU time of the same runs
  double max_rss_mb_ = 0.0;                    ///< largest ru_maxrss over the timed runs
  std::map<std::string, Summary> stages_ms_;   ///< report's timing_ms, per stage
  std::vector<std::string> stage_order_;       ///< keys of stages_ms_ in pipeline order
  Summary outside_ms_;                         ///< per --timing run: its wall time − its "total"
  std::map<std::string, double> document_;     ///< numbers of the report's "document"
  std::string stopped_at_;                     ///< document.stopped_at: the stage the time limit cut
  std::optional<Summary> inkex_ms_;            ///< the no-op effect, when run
  std::string error_;                          ///< empty when every run succeeded
  bool timed_out_ = false;
  double file_kb_ = 0.0;
};

/// The vecsym command line of a case (without the file), as run by measure_case.
std::vector<std::string> detect_argv(const BenchConfig& config, const Case& c, bool timing);

/// Run every measurement of one case.
CaseResult measure_case(const Case& c, const BenchConfig& config);

/// One `--timing` run of a case, for series of many files: its wall and CPU time, RSS, stage
/// times and report counts (config's runs, stage runs and inkex are not used).
CaseResult measure_once(const Case& c, const BenchConfig& config);

/// A case and what was measured on it, as the tables print it.
struct Row {
  Case case_;
  CaseResult result_;
  bool skipped_ = false;
};

/// Pipeline order for stage names (docs/design "Pipeline"); names not listed follow alphabetically.
std::vector<std::string> pipeline_order(std::vector<std::string> stages);

}  // namespace vecsym::bench
