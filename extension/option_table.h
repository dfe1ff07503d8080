#pragma once
/// Registering vecsym::for_each_option (the one table of detect options, options.h) on a CLI11
/// command, with each default appended to its help line.
#include <string>

#include <CLI/CLI.hpp>

#include "vecsym/pipeline.h"

namespace vecsym {

/// Adds `--<name>` for every option of `options` (booleans accept `--name`, `--name=true` and
/// `--name=false`, as Inkscape passes them). `options` must outlive `app`'s parsing.
void add_detect_options(CLI::App& app, DetectOptions& options);

/// "(default: X)" text for help lines.
std::string default_text(const std::string& value);

}  // namespace vecsym
