// The command line (cli.h).
#include "cli.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "command.h"
#include "io.h"
#include "svg_values.h"
#include "version.h"

namespace vecsym {
namespace {

constexpr const char* kArgFile = "--arg-file";
constexpr const char* kCommand = "--command";
/// Largest --arg-file read: a list of parameters, never a document.
constexpr std::size_t kMaxArgFileBytes = 1u << 20;

/// The value of `--name=value` or `--name value` at args[i] (advancing i past a separate
/// value); nullopt when args[i] is not that option.
std::optional<std::string> option_value(const std::vector<std::string>& args, std::size_t& i,
                                        const std::string& name) {
  const std::string& a = args[i];
  if (a.rfind(name + "=", 0) == 0) return a.substr(name.size() + 1);
  if (a == name && i + 1 < args.size()) return args[++i];
  return std::nullopt;
}

}  // namespace

Expected<std::vector<std::string>> normalize_arguments(std::vector<std::string> args,
                                                       const std::vector<std::string>& command_names) {
  std::vector<std::string> expanded;
  for (std::size_t i = 0; i < args.size(); ++i) {
    auto path = option_value(args, i, kArgFile);
    if (!path) {
      expanded.push_back(args[i]);
      continue;
    }
    auto bytes = read_input(*path, kMaxArgFileBytes);
    if (!bytes) return Error{"cannot read argument file: " + bytes.error().message_};
    std::istringstream lines(*bytes);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      if (line.rfind(kArgFile, 0) == 0) return Error{"argument file names another argument file"};
      expanded.push_back(line);
    }
  }

  std::optional<std::string> command;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < expanded.size(); ++i) {
    if (auto c = option_value(expanded, i, kCommand)) command = *c;
    else rest.push_back(expanded[i]);
  }
  auto is_command = [&](const std::string& a) {
    return std::find(command_names.begin(), command_names.end(), a) != command_names.end();
  };
  // A positional subcommand wins over --command; it moves to the front so that options given
  // before it reach it.
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == "--") break;
    if (!rest[i].empty() && rest[i][0] == '-') continue;
    if (is_command(rest[i])) {
      command = rest[i];
      rest.erase(rest.begin() + static_cast<long>(i));
    }
    break;
  }
  if (command) {
    if (!is_command(*command)) return Error{"unknown command '" + *command + "'"};
    rest.insert(rest.begin(), *command);
  }
  return rest;
}

int run_cli(int argc, char** argv) {
  std::vector<Command> commands = all_commands();
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.name_);

  auto normalized = normalize_arguments(std::vector<std::string>(argv + 1, argv + argc), names);
  if (!normalized) {
    print_stderr_line(error_line(normalized.error()));
    return kExitError;
  }

  CLI::App app("vecsym: detect symmetries and curvilinear arrangements in vector art "
               "(Yeh & Mech, Eurographics 2009)",
               "vecsym");
  app.allow_extras();
  app.get_formatter()->column_width(42);  // the longest option names stay on one line with their help
  app.set_version_flag("--version", version_string());
  app.footer("Input: the SVG file given last; missing or '-' reads standard input.\n"
             "Inkscape conventions: --name=value in any order, unknown options are ignored, "
             "--id=X may repeat, --arg-file=PATH reads one argument per line, "
             "--command=NAME selects the command.");

  CommonOptions common;
  std::vector<std::string> inputs;
  std::vector<std::pair<CLI::App*, CommandAction>> actions;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name_, c.description_);
    sub->allow_extras();
    sub->add_option("--id", common.ids_, "object to work on; repeat for several (default: whole document)")
        ->type_size(1)
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sub->add_flag("--verbose", common.verbose_,
                  "print a one-line summary to stderr (default: false)");
    sub->add_option("--max-input-mb", common.max_input_mb_,
                    "largest document read, in MiB (default: " + std::to_string(common.max_input_mb_) + ")")
        ->check(CLI::Range(std::size_t{1}, std::size_t{4096}));
    sub->add_option("input", inputs, "SVG file; '-' or none: standard input");
    actions.emplace_back(sub, c.setup_(*sub));
  }

  std::vector<std::string> args = std::move(*normalized);
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::string help = app.get_subcommands().empty() ? app.help("", CLI::AppFormatMode::All)
                                                     : app.get_subcommands().front()->help();
    write_stdout(help);
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    write_stdout(std::string(version_string()) + "\n");
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    print_stderr_line(error_line(Error{std::string("bad argument: ") + e.what()}));
    return kExitError;
  }

  const CommandAction* action = nullptr;
  for (const auto& [sub, act] : actions)
    if (sub->parsed()) action = &act;
  if (!action) {
    print_stderr_line(
        error_line(Error{"no command given (one of: " + join(names, ", ") + "; see vecsym --help)"}));
    return kExitError;
  }

  // The input is the last positional argument (unknown options may leave values before it).
  auto input = read_input(inputs.empty() ? std::string("-") : inputs.back(), common.max_input_bytes());
  if (!input) {
    print_stderr_line(error_line(Error{"cannot read input: " + input.error().message_}));
    return kExitError;
  }
  auto result = (*action)(*input, common);
  if (!result) {
    print_stderr_line(error_line(result.error()));
    return kExitError;
  }
  if (!write_stdout(result->stdout_)) return kExitError;
  if (common.verbose_ && !result->summary_.empty()) print_stderr_line(result->summary_);
  return kExitOk;
}

}  // namespace vecsym
