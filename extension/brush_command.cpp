// `vecsym brush` / Brush Along Path…: copies of a learned arrangement along a drawn path
// (paper §5.1, Fig. 13; edit_document.h).
#include <memory>

#include "command.h"
#include "detect_first.h"
#include "edit_document.h"
#include "option_table.h"
#include "svg_write.h"
#include "vecsym/document.h"

namespace vecsym {
namespace {

Expected<CommandResult> run_brush(const BrushDocumentOptions& options, const std::string& input,
                                  const CommonOptions& common) {
  auto loaded = load_input(input, common);
  if (!loaded) return loaded.error();
  Document document = *loaded;
  // The path is found before any detection, which might tag it, and is not detected in.
  BrushDocumentOptions with_path = options;
  with_path.path_id_ = brush_path_id(document.xml(), common.ids_);
  std::vector<std::string> sources;
  for (const std::string& id : common.ids_)
    if (id != with_path.path_id_) sources.push_back(id);
  if (with_path.path_id_.empty() || sources.empty())
    return Error{"select one arrangement (or one element or mirrored pair of it) and one path to brush along"};
  auto placed = with_detection(document, sources, [&](std::vector<std::string> ids) {
    ids.push_back(with_path.path_id_);
    return brush_document(document.xml_mutable(), ids, with_path);
  });
  if (!placed) return placed.error();
  if (*placed == 0) return Error{"no arrangement found in the selection to brush with"};
  CommandResult result;
  result.stdout_ = serialize_document(document.xml());
  result.summary_ = "vecsym: brushed " + std::to_string(*placed) + " copies";
  return result;
}

}  // namespace

Command brush_command() {
  return Command{
      "brush", "place copies of a detected arrangement's elements along a selected path by its rule",
      [](CLI::App& app) -> CommandAction {
        auto options = std::make_shared<BrushDocumentOptions>();
        app.add_option("--count", options->count_,
                       "number of copies; 0: as many as fit on the path" + default_text("0"))
            ->check(CLI::NonNegativeNumber);
        app.add_flag("--clones", options->clones_,
                     "make <use> clones of the prototype instead of plain copies" + default_text("false"));
        return [options](const std::string& input, const CommonOptions& common) {
          return run_brush(*options, input, common);
        };
      }};
}

}  // namespace vecsym
