// `vecsym detect`: find symmetries, elements and arrangements; write the tagged SVG or the JSON
// report (docs/report-format.md).
#include <algorithm>
#include <memory>

#include "clear.h"
#include "colour.h"
#include "command.h"
#include "detect_first.h"
#include "io.h"
#include "option_table.h"
#include "svg_write.h"
#include "tag.h"
#include "vecsym/document.h"
#include "vecsym/report.h"

namespace vecsym {
namespace {

struct DetectState {
  DetectOptions detect_;
  TagOptions tag_;
  std::string format_ = "svg";
  std::string report_path_;
  bool timing_ = false;
};

/// Seconds tagging may take after a time-limited detection (TagOptions::deadline_).
double tag_seconds(double time_limit) { return std::clamp(0.1 * time_limit, 1.0, 5.0); }

std::string summary(const Detection& d, const TagSummary& t, bool svg) {
  std::string s = "vecsym: " + std::to_string(d.elements_.elements_.size()) + " elements in " +
                  std::to_string(d.elements_.classes_.size()) + " classes, " +
                  std::to_string(d.symmetries_.size()) + " symmetries, " +
                  std::to_string(d.arrangements_.size()) + " arrangements";
  if (svg)
    s += "; " + std::to_string(t.element_groups_) + " element groups, " +
         std::to_string(t.elements_in_place_) + " elements tagged in place, " +
         std::to_string(t.arrangement_groups_) + " arrangement groups, " +
         std::to_string(t.overlay_items_) + " overlay items";
  if (auto total = d.timing_ms_.find("total"); total != d.timing_ms_.end())
    s += "; " + std::to_string(static_cast<long>(total->second + 0.5)) + " ms";
  return s;
}

Expected<CommandResult> run_detect(const DetectState& state, const std::string& input,
                                   const CommonOptions& common) {
  auto loaded = load_input(input, common);
  if (!loaded) return loaded.error();
  Document document = *loaded;
  // Earlier tagging goes first: re-running replaces it, and the overlay is not artwork.
  ClearResult cleared = clear_tagging(document.xml_mutable());
  DetectOptions options = state.detect_;
  options.scan_.ids_ = carry_selection(common.ids_, cleared);
  bool nothing_selected = !common.ids_.empty() && options.scan_.ids_.empty();
  Detection detection = nothing_selected ? Detection{} : detect(document, options);

  CommandResult result;
  bool svg = state.format_ == "svg";
  std::string report;
  if (!svg || !state.report_path_.empty())
    report = dump_report(make_report(detection, options, ReportOptions{state.timing_}));
  TagSummary tagged;
  if (svg) {
    TagOptions tag = state.tag_;
    if (detection.deadline_.limited()) tag.deadline_ = Deadline::after(tag_seconds(options.time_limit_));
    tagged = tag_document(document.xml_mutable(), detection, tag);
    // Untouched documents go back byte for byte.
    result.stdout_ = (cleared.changed_ || tagged.changed_) ? serialize_document(document.xml()) : input;
  } else {
    result.stdout_ = report;
  }
  if (!state.report_path_.empty()) {
    auto written = write_file(state.report_path_, report);
    if (!written) return Error{"cannot write report: " + written.error().message_};
  }
  result.summary_ = summary(detection, tagged, svg);
  return result;
}

}  // namespace

Command detect_command() {
  return Command{
      "detect", "find symmetries, repeated elements and arrangements; print the tagged SVG or the JSON report",
      [](CLI::App& app) -> CommandAction {
        auto state = std::make_shared<DetectState>();
        app.add_option("--format", state->format_,
                       "svg: the document with groups and overlay; json: the report" +
                           default_text(state->format_))
            ->check(CLI::IsMember({"svg", "json"}));
        app.add_option("--report", state->report_path_,
                       "also write the JSON report to this file" + default_text("none"));
        app.add_flag("--timing", state->timing_,
                     "add per-stage timing_ms to the report" + default_text("false"));
        app.add_flag("--group-elements", state->tag_.group_elements_,
                     "wrap elements in groups where paint order allows" + default_text("true"));
        app.add_flag("--group-arrangements", state->tag_.group_arrangements_,
                     "wrap the elements of an arrangement in a group" + default_text("true"));
        app.add_flag("--overlay", state->tag_.overlay_,
                     "draw the locked 'vecsym detections' layer" + default_text("true"));
        app.add_option("--overlay-width", state->tag_.overlay_options_.stroke_width_,
                       "overlay stroke width, fraction of scene size" +
                           default_text(CLI::detail::to_string(state->tag_.overlay_options_.stroke_width_)));
        app.add_option("--max-drawn-symmetries", state->tag_.overlay_options_.max_drawn_symmetries_,
                       "most symmetries drawn on the overlay, largest coverage first; 0 draws all" +
                           default_text(std::to_string(state->tag_.overlay_options_.max_drawn_symmetries_)));
        app.add_option_function<std::string>(
               "--symmetry-colour",
               [state](const std::string& text) {
                 auto colour = parse_colour(text);
                 if (!colour) throw CLI::ValidationError("--symmetry-colour", "not a colour: " + text);
                 state->tag_.overlay_options_.symmetry_colour_ = *colour;
               },
               "colour of axes and centres: decimal RGBA or #rrggbbaa" +
                   default_text(colour_text(state->tag_.overlay_options_.symmetry_colour_)));
        add_detect_options(app, state->detect_);
        return [state](const std::string& input, const CommonOptions& common) {
          return run_detect(*state, input, common);
        };
      }};
}

}  // namespace vecsym
