#pragma once
/// Running one child process the way the benchmark measures it: posix_spawn, stdout to a file
/// (or /dev/null), wall time from spawn to reaped, peak RSS from wait4's rusage.
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vecsym::bench {

struct ProcessResult {
  bool started_ = false;    ///< posix_spawn succeeded
  bool timed_out_ = false;  ///< killed by the watchdog
  int exit_code_ = -1;      ///< exit status, or 128 + signal
  double wall_ms_ = 0.0;    ///< spawn → reaped, steady clock
  double cpu_ms_ = 0.0;     ///< user + system CPU time of the child (robust to a busy machine)
  double max_rss_mb_ = 0.0; ///< ru_maxrss of the child, MiB
  std::string stderr_;      ///< first bytes the child wrote on stderr (for error messages)
  bool ok() const { return started_ && !timed_out_ && exit_code_ == 0; }
};

struct ProcessSpec {
  std::vector<std::string> argv_;                ///< argv_[0] is the executable path
  std::map<std::string, std::string> env_;       ///< added to (or replacing in) the environment
  std::string stdout_path_ = "/dev/null";        ///< where the child's stdout goes
  std::chrono::milliseconds timeout_{60'000};    ///< SIGKILL after this long
};

/// Run the child to completion (or the timeout) and measure it.
ProcessResult run_process(const ProcessSpec& spec);

/// argv joined for printing (shell-quoted where needed).
std::string command_line(const ProcessSpec& spec);

}  // namespace vecsym::bench
