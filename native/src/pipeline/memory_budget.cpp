// The memory budget's shares and the report of what it degraded (memory_budget.h).
#include "memory_budget.h"

#include <cstdio>
#include <string>

#include "vecsym/pipeline.h"

namespace vecsym {
namespace {

/// `value` with three significant digits.
std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

/// The memory budget's shares into the stages' options (memory_budget.h).
void share_memory(DetectOptions& options) {
  const MemoryShares shares = memory_shares(options.max_memory_mb_);
  options.scan_.max_bytes_ = shares.scene_bytes_;
  options.sample_.max_bytes_ = shares.sample_bytes_;
  options.match_.max_matches_ = shares.matches_;
}

/// What the memory budget degraded in scanning, sampling and matching (Detection::degraded_).
void note_degraded(Detection& d, const DetectOptions& options, const MatchDegraded& matching) {
  const Scene& scene = d.scene_;
  if (scene.memory_cut_ > 0)
    d.degraded_.push_back("curves " + std::to_string(scene.curves_.size() + scene.memory_cut_) + "→" +
                          std::to_string(scene.curves_.size()));
  if (d.samples_.unbudgeted_spacing_ > 0 && scene.size_ > 0)
    d.degraded_.push_back("sample-spacing " + short_number(d.samples_.unbudgeted_spacing_ / scene.size_) + "→" +
                          short_number(d.samples_.spacing_ / scene.size_));
  if (matching.candidates_ > 0)
    d.degraded_.push_back("max-candidates " + std::to_string(options.match_.max_candidates_) + "→" +
                          std::to_string(matching.candidates_));
  if (matching.cut_) d.degraded_.push_back("matches cut at " + std::to_string(d.matches_.size()));
}

void fit_gap_bridging(Detection& d, DetectOptions& limited) {
  const std::size_t budget = limited.max_memory_mb_ << 20;
  if (budget == 0 || !limited.element_.bridge_gaps_) return;
  std::size_t held = d.scene_.nodes_.size() * kNodeBytes + d.samples_.size() * kBytesPerSample +
                     d.matches_.size() * kBytesPerMatch;
  for (const SceneCurve& curve : d.scene_.curves_) held += kCurveBytes + kSegmentBytes * curve.path_.size_closed();
  if (2 * held <= budget / 4 * 3) return;
  limited.element_.bridge_gaps_ = false;
  d.degraded_.push_back("bridge-gaps true→false");
}

}  // namespace vecsym
