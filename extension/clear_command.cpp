// `vecsym clear`: give back the document as it was before detect (clear.h).
#include "clear.h"
#include "command.h"
#include "detect_first.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace vecsym {

Command clear_command() {
  return Command{"clear", "remove the overlay and everything vecsym added; ungroup vecsym's groups",
                 [](CLI::App&) -> CommandAction {
                   return [](const std::string& input, const CommonOptions& common) -> Expected<CommandResult> {
                     auto loaded = load_input(input, common);
                     if (!loaded) return loaded.error();
                     Document document = *loaded;
                     ClearResult cleared = clear_tagging(document.xml_mutable());
                     CommandResult result;
                     result.stdout_ = cleared.changed_ ? serialize_document(document.xml()) : input;
                     result.summary_ = "vecsym: " + std::to_string(cleared.members_.size()) +
                                       " groups taken apart" +
                                       (cleared.changed_ ? "" : "; nothing to clear");
                     return result;
                   };
                 }};
}

}  // namespace vecsym
