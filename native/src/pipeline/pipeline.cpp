// detect(): the stages in the order of docs/design "Pipeline", each timed.
#include "vecsym/pipeline.h"

#include "vecsym/gaps.h"

#include <chrono>
#include <future>
#include <thread>

#include "memory_budget.h"
#include "parallel.h"

namespace vecsym {
namespace {

class StageClock {
 public:
  explicit StageClock(std::map<std::string, double>& out) : out_(out), start_(now()), last_(start_) {}
  void lap(const char* stage) {
    auto t = now();
    out_[stage] = ms(last_, t);
    last_ = t;
  }
  /// Starts the next lap now (the time since the last lap belongs to no stage).
  void skip() { last_ = now(); }
  void finish() { out_["total"] = ms(start_, now()); }

 private:
  using Clock = std::chrono::steady_clock;
  static Clock::time_point now() { return Clock::now(); }
  static double ms(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  }
  std::map<std::string, double>& out_;
  Clock::time_point start_, last_;
};

}  // namespace

Detection detect(const Document& document, const DetectOptions& options) {
  Detection d;
  StageClock clock(d.timing_ms_);
  const Deadline deadline = Deadline::after(options.time_limit_);
  d.deadline_ = deadline;
  DetectOptions limited = options;  // the stages that check the deadline themselves
  limited.element_.deadline_ = deadline;
  limited.element_.circle_tolerance_ = options.analytic_.enabled_ ? options.analytic_.shape_tolerance_ : 0.0;
  limited.symmetry_.deadline_ = deadline;
  limited.scan_.deadline_ = deadline;
  limited.sample_.deadline_ = deadline;
  limited.match_.deadline_ = deadline;
  limited.arrangement_.deadline_ = deadline;
  share_memory(limited);
  MatchDegraded match_degraded;
  // Each stage runs only while there is time left; a stage that is not reached is named.
  auto go_on = [&](const char* next) {
    if (!deadline.expired()) return true;
    if (d.stopped_at_.empty()) d.stopped_at_ = next;
    return false;
  };
  d.scene_ = scan(document, limited.scan_);
  if (deadline.expired()) d.stopped_at_ = "scan";  // cut short inside the stage
  clock.lap("scan");
  if (d.scene_.curves_.empty() || !(d.scene_.size_ > 0)) {
    clock.finish();
    return d;
  }
  const int threads = effective_threads(options.threads_);
  if (go_on("sample")) {
    d.samples_ = sample(d.scene_, limited.sample_, threads);
    if (deadline.expired()) d.stopped_at_ = "sample";  // cut short inside the stage
    clock.lap("sample");
  }
  if (go_on("match")) {
    MatchOptions match_options = limited.match_;
    match_options.degraded_ = &match_degraded;
    d.matches_ = match(d.samples_, match_options, threads);
    if (deadline.expired()) d.stopped_at_ = "match";  // cut short inside the stage
    clock.lap("match");
  }
  note_degraded(d, options, match_degraded);
  if (!deadline.expired()) fit_gap_bridging(d, limited);
  // Symmetries and elements both read only the samples and matches (elements come from the
  // matches alone, §4.4), and nothing after elements reads the symmetries: with two threads,
  // symmetry detection runs beside elements, arrangements and un-warping, so that each fills
  // the core the other leaves idle in its serial parts (mean-shift per space, greedy element
  // growing). Each stage keeps its own time in timing_ms, so concurrent stages overlap there.
  bool symmetry_cut = false;
  auto find_symmetries = [&]() -> double {
    const auto start = std::chrono::steady_clock::now();
    // Patches grown onto one piece of an outline cut by short gaps try the others (§5, §6).
    d.symmetries_ = detect_symmetries(d.scene_, d.samples_, d.matches_, limited.symmetry_, threads,
                                      bridged_curves(d.samples_, gap_bridges(d.samples_, limited.element_)));
    symmetry_cut = deadline.expired();  // cut short inside the stage
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  std::future<double> symmetry_ms;
  if (options.symmetries_ && go_on("symmetry"))  // nothing but the report reads them
    symmetry_ms = std::async(threads > 1 ? std::launch::async : std::launch::deferred,
                             find_symmetries);
  clock.skip();
  // Elements are found for symmetries too: what a symmetry maps onto itself is told in elements.
  if ((options.arrangements_ || options.symmetries_) && go_on("elements")) {
    d.elements_ = find_elements_across_gaps(d.scene_, d.samples_, d.matches_, limited);
    drop_stacked_copies(d.elements_, options.element_.stack_distance_);
    if (!options.element_.outline_pieces_)
      drop_outline_pieces(d.elements_, d.samples_, options.match_.rigid_scale_tolerance_);
    const double scene_size = d.samples_.scale_.scene_size_;
    if (!deadline.expired())  // circles and strokes, which the matches cannot tell apart
      add_analytic_elements(d.scene_, d.samples_, options.analytic_, options.element_.distance_tolerance_ * scene_size,
                            options.element_.min_length_ * scene_size, d.elements_);
    if (deadline.expired()) d.stopped_at_ = "elements";  // cut short inside the stage
    if (options.arrangement_.glide_) join_mirrored_classes(d.samples_, d.elements_);
    if (options.arrangement_.hierarchy_) add_groups(d.elements_, options.arrangement_);
    clock.lap("elements");
    if (options.arrangements_ && go_on("arrangements")) {
      d.arrangements_ = find_arrangements(d.elements_, limited.arrangement_, d.scene_.size_, &d.samples_);
      rate_arrangements(d.arrangements_, d.elements_, d.samples_, limited.arrangement_);
      if (deadline.expired()) d.stopped_at_ = "arrangements";  // cut short inside the stage
      clock.lap("arrangements");
    }
    if (options.arrangements_ && options.unwarping_ && go_on("unwarp")) {
      detect_unwarped(d, limited, deadline);
      rate_arrangements(d.arrangements_, d.elements_, d.samples_, limited.arrangement_);
      clock.lap("unwarp");
    }
    if (options.arrangements_ && options.arrangement_.rings_) arrange_rings(d.elements_, limited.arrangement_, d.arrangements_);
    if (options.arrangements_ && options.arrangement_.hand_rows_)
      arrange_hand_rows(d.elements_, d.samples_, limited.arrangement_, d.arrangements_);
    orient_free_frames(d.arrangements_, d.elements_);
  }
  if (symmetry_ms.valid()) {
    d.timing_ms_["symmetry"] = symmetry_ms.get();
    if (symmetry_cut) d.stopped_at_ = "symmetry";  // the first stage cut, in pipeline order
    clock.skip();
    if (!deadline.expired())
      add_analytic_symmetries(d.samples_, d.elements_, d.arrangements_, options.analytic_,
                              options.element_.distance_tolerance_ * d.samples_.scale_.scene_size_, d.symmetries_);
    if (!deadline.expired() && options.match_.translation_)
      add_class_translations(d.samples_, d.elements_, options.element_.distance_tolerance_ * d.samples_.scale_.scene_size_,
                             options.analytic_.size_tolerance_, d.symmetries_);
    d.symmetries_ = name_symmetries(std::move(d.symmetries_), d.scene_, d.samples_, d.elements_, options.symmetry_);
    clock.lap("structure");
    if (options.patterns_ && go_on("patterns")) {
      PatternOptions po = options.pattern_;
      po.deadline_ = deadline;
      d.patterns_ = find_patterns(d.scene_, d.samples_, d.symmetries_, d.elements_, po);
      if (options.arrangements_ && options.arrangement_.lattice_rows_) arrange_lattice_rows(d.patterns_, d.elements_, limited.arrangement_, d.arrangements_);
      clock.lap("patterns");
    }
  }
  clock.finish();
  return d;
}

}  // namespace vecsym
