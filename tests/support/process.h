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
  double seconds_ = 0;
  std::string out_, err_;
};

/// Runs `argv` (argv[0] looked up on PATH), stdin from `stdin_path`, killed after
/// `deadline_seconds`. Output goes through files in `scratch`.
ProcessRun run_process(const std::vector<std::string>& argv, double deadline_seconds,
                       const std::filesystem::path& stdin_path, const std::filesystem::path& scratch);
/// The executable under test (VECSYM_EXE) with `args`.
ProcessRun run_vecsym(const std::vector<std::string>& args, double deadline_seconds,
                      const std::filesystem::path& stdin_path, const std::filesystem::path& scratch);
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
