#pragma once
/// Running the executable (and other programs) from tests, the way Inkscape and shell users run
/// it: stdout and stderr captured separately, every child under a deadline.
#include <filesystem>
#include <string>
#include <vector>

namespace vecsym::testing {

struct ProcessRun {
  int code_ = -1;  ///< exit status; -1 when killed by a signal or the deadline
  bool timed_out_ = false;
  int signal_ = 0;  ///< the signal that ended the child (SIGKILL for the deadline), or 0
  double seconds_ = 0;
  long peak_rss_kb_ = 0;  ///< the child's peak resident set size (getrusage ru_maxrss), KiB
  std::string out_, err_;
};

/// Resource limits set in the child before it runs the program.
struct ProcessLimits {
  /// RLIMIT_AS, bytes (default 0: unlimited). Allocation past it fails (std::bad_alloc), as on
  /// a machine without that much memory.
  std::size_t address_space_bytes_ = 0;
};

/// Runs `argv` (argv[0] looked up on PATH), stdin from `stdin_path`, killed after
/// `deadline_seconds`. Output goes through files in `scratch`.
ProcessRun run_process(const std::vector<std::string>& argv, double deadline_seconds,
                       const std::filesystem::path& stdin_path, const std::filesystem::path& scratch,
                       const ProcessLimits& limits = {});
/// The executable under test (VECSYM_EXE) with `args`.
ProcessRun run_vecsym(const std::vector<std::string>& args, double deadline_seconds,
                      const std::filesystem::path& stdin_path, const std::filesystem::path& scratch,
                      const ProcessLimits& limits = {});
/// The executable under test with `shell_args`: shell words, quoted as needed.
ProcessRun run_vecsym_shell(const std::string& shell_args, double deadline_seconds,
                            const std::filesystem::path& stdin_path, const std::filesystem::path& scratch);
/// stdout of a shell command (popen), no deadline.
std::string capture(const std::string& command);
/// Newlines in `s`.
int count_lines(const std::string& s);
/// Catch2 checks of the error contract: not timed out, exit 2, nothing on stdout, exactly one
/// stderr line, which starts with `prefix`.
void require_clear_error(const ProcessRun& r, const std::string& prefix);

}  // namespace vecsym::testing
