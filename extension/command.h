#pragma once
/// One subcommand of the executable (detect, clear; edit, brush and clone later): each lives in
/// its own `<name>_command.cpp` and is listed once in commands.cpp. A command registers its
/// options on its CLI11 subcommand and returns the action that runs after parsing.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vecsym/error.h"

namespace vecsym {

/// Options every command takes, following Inkscape's calling conventions.
struct CommonOptions {
  /// `--id=X`, repeated: the objects Inkscape has selected (empty: the whole document).
  std::vector<std::string> ids_;
  /// `--verbose`: a one-line summary on stderr (off by default: Inkscape shows stderr in a dialog).
  bool verbose_ = false;
  /// `--max-input-mb`: largest document read, in MiB (default 256). Larger input is an error, read
  /// no further than one byte past the limit.
  std::size_t max_input_mb_ = 256;
  std::size_t max_input_bytes() const { return max_input_mb_ << 20; }
};

struct CommandResult {
  std::string stdout_;   ///< everything the command prints, written only after it succeeded
  std::string summary_;  ///< printed to stderr with --verbose
};

using CommandAction =
    std::function<Expected<CommandResult>(const std::string& input, const CommonOptions& common)>;

struct Command {
  const char* name_;
  const char* description_;
  /// Register the command's own options on `app`; the returned action reads them (so they
  /// must live as long as the action: capture a shared state).
  std::function<CommandAction(CLI::App& app)> setup_;
};

/// Every command, in the order `--help` lists them (commands.cpp).
std::vector<Command> all_commands();

}  // namespace vecsym
