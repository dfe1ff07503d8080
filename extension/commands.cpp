// The list of subcommands (command.h): one line per command, each defined in its own file.
#include "command.h"

namespace vecsym {

Command detect_command();
Command clear_command();
Command edit_command();
Command brush_command();
Command clone_command();

std::vector<Command> all_commands() {
  return {
      detect_command(),
      clear_command(),
      edit_command(),
      brush_command(),
      clone_command(),
  };
}

}  // namespace vecsym
