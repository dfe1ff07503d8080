// `vecsym clone` / Replace Repeats with Clones (beyond the paper; edit_document.h).
#include <memory>

#include "command.h"
#include "detect_first.h"
#include "edit_document.h"
#include "option_table.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace vecsym {
namespace {

Expected<CommandResult> run_clone(const CloneDocumentOptions& options, const std::string& input,
                                  const CommonOptions& common) {
  auto loaded = load_input(input, common);
  if (!loaded) return loaded.error();
  Document document = *loaded;
  CloneSummary summary;
  auto done = with_detection(document, common.ids_, [&](const std::vector<std::string>& ids) -> Expected<int> {
    summary = clone_document(document.xml_mutable(), ids, options);
    return summary.clones_ + summary.skipped_;
  });
  if (!done) return done.error();
  CommandResult result;
  result.stdout_ = summary.clones_ > 0 ? serialize_document(document.xml()) : input;
  result.summary_ = "vecsym: " + std::to_string(summary.clones_) + " nodes replaced by clones in " +
                    std::to_string(summary.classes_) + " classes; " + std::to_string(summary.skipped_) +
                    " instances kept (other style, structure or not exact)";
  return result;
}

}  // namespace

Command clone_command() {
  return Command{
      "clone", "replace exact repeats of each detected element class by <use> clones of its prototype",
      [](CLI::App& app) -> CommandAction {
        auto options = std::make_shared<CloneDocumentOptions>();
        app.add_option("--tolerance", options->tolerance_,
                       "largest geometric difference accepted, fraction of the element size" +
                           default_text("1e-05"))
            ->check(CLI::NonNegativeNumber);
        return [options](const std::string& input, const CommonOptions& common) {
          return run_clone(*options, input, common);
        };
      }};
}

}  // namespace vecsym
