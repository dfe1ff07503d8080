#pragma once
/// The memory budget of one detection (DetectOptions::max_memory_mb_), shared among the stages
/// that hold the most: the scene's curves, the samples and the matches are alive together until
/// the end, and everything after them (symmetries, elements, arrangements) is built from them.
/// Each stage estimates its memory from its counts before allocating and degrades to stay
/// within its share; the rest of the budget is headroom for the later stages, the parsed
/// document (about 8 bytes per input byte in pugixml) and the output.
#include <algorithm>
#include <cstddef>

namespace vecsym {

/// Estimated memory of one scene curve and of each of its segments (lib2geom keeps every
/// segment as its own heap object with heap-held coefficients), and of one scene node, in bytes.
/// Peak RSS over curves scanned on rows of leaves (cubic segments) is ~800 bytes a curve.
constexpr std::size_t kCurveBytes = 400;
constexpr std::size_t kSegmentBytes = 160;
constexpr std::size_t kNodeBytes = 200;

/// Estimated bytes per sample while matching: the sample arrays (109 bytes) twice while the
/// chunks are joined, the matcher's per-sample tables and signature indices, and the spatial
/// index of the later stages. Rounded up from peak RSS over samples on long rows of leaves.
constexpr std::size_t kBytesPerSample = 400;
/// Estimated bytes per match: the Match itself (80 bytes), the chunk it is found in, and what
/// mean-shift and element growing keep per match.
constexpr std::size_t kBytesPerMatch = 240;

struct DetectOptions;
struct Detection;
struct MatchDegraded;

/// Shares of the budget, in 1/16ths: scene 4, samples 4, matches 5 (the remaining 3: headroom).
struct MemoryShares {
  std::size_t scene_bytes_ = 0;    ///< ScanOptions::max_bytes_
  std::size_t sample_bytes_ = 0;   ///< SampleOptions::max_bytes_
  std::size_t matches_ = 0;        ///< MatchOptions::max_matches_
};

/// The shares of a budget of `megabytes` MiB (0: no budget, every share 0 = no limit).
inline MemoryShares memory_shares(std::size_t megabytes) {
  MemoryShares shares;
  if (megabytes == 0) return shares;
  const std::size_t sixteenth = (megabytes << 20) / 16;
  shares.scene_bytes_ = 4 * sixteenth;
  shares.sample_bytes_ = 4 * sixteenth;
  shares.matches_ = std::max<std::size_t>(1, 5 * sixteenth / kBytesPerMatch);
  return shares;
}

/// The shares of options.max_memory_mb_ into the stages' options: ScanOptions::max_bytes_,
/// SampleOptions::max_bytes_, MatchOptions::max_matches_.
void share_memory(DetectOptions& options);

/// Appends to d.degraded_ what the budget degraded in scanning, sampling and matching (`options`:
/// the options as given; `matching`: what match() reported).
void note_degraded(Detection& d, const DetectOptions& options, const MatchDegraded& matching);

/// Under a budget, after matching: the elements stage bridges gaps by scanning, sampling and
/// matching the bridged scene again (gaps.h), which holds the scene, samples and matches a second
/// time. When twice what d holds would pass three quarters of the budget, bridging is turned off
/// in `limited` for the rest of the run, and d.degraded_ says so.
void fit_gap_bridging(Detection& d, DetectOptions& limited);

}  // namespace vecsym
