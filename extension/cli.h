#pragma once
/// The command line, following Inkscape's calling conventions (docs/design "Who uses it"):
/// `--name=value` in any order, unknown options ignored, `--id=X` repeated, `--arg-file=PATH`,
/// the subcommand either first or as the hidden `.inx` parameter `--command=NAME`, the input
/// path last (missing or `-`: stdin). Exit codes: 0 success, 2 any error (one line on stderr,
/// nothing on stdout).
#include <string>
#include <vector>

#include "vecsym/error.h"

namespace vecsym {

constexpr int kExitOk = 0;
constexpr int kExitError = 2;

/// Apply the conventions that CLI11 does not know: expand `--arg-file=PATH` (one argument per
/// line, blank lines skipped) and move the subcommand (named by `--command=NAME` or the first
/// non-option argument that names a command) to the front. `args` excludes the program name.
Expected<std::vector<std::string>> normalize_arguments(std::vector<std::string> args,
                                                       const std::vector<std::string>& command_names);

/// The whole executable: parse, read the input, run the command, write the output.
int run_cli(int argc, char** argv);

}  // namespace vecsym
