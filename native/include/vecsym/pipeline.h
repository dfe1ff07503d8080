#pragma once
/// The whole detection: document → scene → samples → matches → symmetries → elements →
/// arrangements. Each stage's options keep their documented defaults (the paper's values).
#include <map>
#include <string>
#include <vector>

#include "vecsym/analytic_shapes.h"
#include "vecsym/arrangement.h"
#include "vecsym/deadline.h"
#include "vecsym/document.h"
#include "vecsym/elements.h"
#include "vecsym/matching.h"
#include "vecsym/patterns.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"
#include "vecsym/symmetry.h"
#include "vecsym/unwarp.h"

namespace vecsym {

struct DetectOptions {
  ScanOptions scan_;
  SampleOptions sample_;
  MatchOptions match_;
  SymmetryOptions symmetry_;
  ElementOptions element_;
  ArrangementOptions arrangement_;
  UnwarpOptions unwarp_;
  PatternOptions pattern_;
  AnalyticOptions analytic_;   ///< circles and straight strokes as elements (analytic_shapes.h)
  bool symmetries_ = true;     ///< report symmetries
  bool patterns_ = true;       ///< name the lattices of repeating translations (needs symmetries_)
  bool arrangements_ = true;   ///< find elements and arrangements
  bool unwarping_ = true;      ///< §4.8: detect again in the straightened space around each path
  /// Worker threads for independent work (matching sources, transformation spaces, un-warped
  /// paths); 0 (default): the hardware concurrency, at most 2. Results do not depend on it.
  int threads_ = 0;
  /// Wall-clock limit of one detection in seconds (default 30; 0: none). When it passes, the stage
  /// running stops at its next look at it (every stage looks every few hundred items at most),
  /// detection keeps what it found and records where it stopped (Detection::stopped_at_).
  /// Generous, so that normal drawings never reach it.
  double time_limit_ = 30.0;
  /// Memory budget of one detection in MiB (default 2048; 0: none). Each heavy stage estimates its
  /// memory from its counts before allocating (memory_budget.h) and, where it would pass its share,
  /// degrades: fewer curves, a sparser sample spacing, fewer candidates and matches per sample.
  /// Detection::degraded_ says what.
  std::size_t max_memory_mb_ = 2048;
};

struct Detection {
  Scene scene_;
  Samples samples_;
  std::vector<Match> matches_;
  std::vector<Symmetry> symmetries_;
  std::vector<Pattern> patterns_;     ///< friezes and wallpaper patterns, named by group
  Elements elements_;
  std::vector<Arrangement> arrangements_;
  /// Wall time per stage in milliseconds ("scan", "sample", "match", "symmetry", "elements",
  /// "arrangements", "total").
  std::map<std::string, double> timing_ms_;
  /// The stage that the time limit cut short: "scan", "sample", "match", "symmetry", "elements",
  /// "arrangements" or "unwarp" ("" when detection ran to the end).
  std::string stopped_at_;
  /// What the memory budget degraded, one entry each, e.g. "sample-spacing 0.01→0.023" (empty when
  /// nothing was).
  std::vector<std::string> degraded_;
  /// The time limit detection ran under; writers that take long (tagging) stop at it too.
  Deadline deadline_;
};

Detection detect(const Document& document, const DetectOptions& options = {});

/// Paper §4.8, the last stage: for each arrangement found so far, straighten the band around
/// its path, detect arrangements there among the elements carried into it (or, with
/// UnwarpOptions::redetect_, run sampling, matching, symmetries and elements there again), and
/// append what is new (mapped back into the document) to `detection` with `unwarped_ = true`.
/// Stops before the next path once `deadline` has passed (then stopped_at_ = "unwarp").
void detect_unwarped(Detection& detection, const DetectOptions& options, const Deadline& deadline = {});

}  // namespace vecsym
