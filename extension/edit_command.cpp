// `vecsym edit` / Edit Arrangement…: slide, spacing and scale (paper §5.1, edit_document.h).
#include <memory>

#include "command.h"
#include "detect_first.h"
#include "edit_document.h"
#include "option_table.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace vecsym {
namespace {

struct EditState {
  EditDocumentOptions options_;
  std::string slide_unit_ = "user";
};

Expected<CommandResult> run_edit(const EditState& state, const std::string& input,
                                 const CommonOptions& common) {
  auto loaded = load_input(input, common);
  if (!loaded) return loaded.error();
  Document document = *loaded;
  EditDocumentOptions options = state.options_;
  options.edit_.slide_fraction_ = state.slide_unit_ == "spacing";
  auto edited = with_detection(document, common.ids_, [&](const std::vector<std::string>& ids) {
    return edit_document(document.xml_mutable(), ids, options);
  });
  if (!edited) return edited.error();
  if (*edited == 0)
    return Error{"no arrangement found in the selection (select an element of a detected "
                 "arrangement, or the objects to detect one in)"};
  CommandResult result;
  result.stdout_ = serialize_document(document.xml());
  result.summary_ = "vecsym: edited " + std::to_string(*edited) + " arrangement(s)";
  return result;
}

}  // namespace

Command edit_command() {
  return Command{
      "edit", "slide, space out and scale the elements of a detected arrangement along its path",
      [](CLI::App& app) -> CommandAction {
        auto state = std::make_shared<EditState>();
        EditOptions& o = state->options_.edit_;
        app.add_option("--slide", o.slide_, "move every element along the path by this distance" +
                                                default_text("0"));
        app.add_option("--slide-unit", state->slide_unit_,
                       "user: --slide in user units; spacing: a fraction of the mean gap" +
                           default_text(state->slide_unit_))
            ->check(CLI::IsMember({"user", "spacing"}));
        app.add_option("--spacing", o.spacing_,
                       "multiply the gaps between elements; the picked element stays" + default_text("1"))
            ->check(CLI::PositiveNumber);
        app.add_option("--scale", o.scale_,
                       "scale the k-th element from the picked one by scale^k" + default_text("1"))
            ->check(CLI::PositiveNumber);
        return [state](const std::string& input, const CommonOptions& common) {
          return run_edit(*state, input, common);
        };
      }};
}

}  // namespace vecsym
