#pragma once
/// One table of every user-visible option of `vecsym detect`: name, help, default. The command
/// line registers from it and the report's "parameters" is written from it, so an option is
/// declared exactly once.
#include <functional>
#include <string>
#include <variant>

#include "vecsym/pipeline.h"

namespace vecsym {

/// A reference to one option field.
using OptionRef = std::variant<double*, int*, bool*, std::uint64_t*>;

struct OptionInfo {
  const char* name_;   ///< command-line name without dashes, e.g. "sample-spacing"
  const char* help_;   ///< one line; the default is appended by the caller
  OptionRef ref_;
  /// False for options that change only how fast detection runs, never what it finds (left out
  /// of the report's "parameters", so that reports compare equal).
  bool result_ = true;
};

/// Call `visit` for every option of `options`, in a fixed order.
void for_each_option(DetectOptions& options, const std::function<void(const OptionInfo&)>& visit);
void for_each_option(const DetectOptions& options,
                     const std::function<void(const OptionInfo&)>& visit);

}  // namespace vecsym
