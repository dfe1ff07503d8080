// Detect options on the command line (option_table.h).
#include "option_table.h"

#include <sstream>
#include <type_traits>
#include <variant>

#include "vecsym/options.h"

namespace vecsym {

std::string default_text(const std::string& value) { return " (default: " + value + ")"; }

void add_detect_options(CLI::App& app, DetectOptions& options) {
  for_each_option(options, [&app](const OptionInfo& info) {
    std::string name = std::string("--") + info.name_;
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          std::ostringstream value;
          if constexpr (std::is_same_v<T, bool>) {
            value << (*field ? "true" : "false");
            app.add_flag(name, *field, info.help_ + default_text(value.str()));
          } else {
            value << *field;
            app.add_option(name, *field, info.help_ + default_text(value.str()));
          }
        },
        info.ref_);
  });
}

}  // namespace vecsym
