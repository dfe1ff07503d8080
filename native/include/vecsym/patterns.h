#pragma once
/// Verified translations ─► periodic patterns: a lattice of one generator (a frieze) or two (a
/// wallpaper pattern), named by its symmetry group (one of the 7 frieze groups or the 17
/// wallpaper groups). Past the paper (§4.3 reports translations one by one); the classification
/// follows Liu, Collins & Tsin, "A computational model for periodic pattern perception based on
/// frieze and wallpaper groups" (PAMI 2004): the lattice gives the candidate isometries, each is
/// verified on the art, and the set that holds names the group.
#include <string>
#include <vector>

#include "vecsym/deadline.h"
#include "vecsym/elements.h"
#include "vecsym/geometry.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"
#include "vecsym/symmetry.h"

namespace vecsym {

enum class PatternKind { kFrieze, kWallpaper };

struct Pattern {
  PatternKind kind_ = PatternKind::kFrieze;
  /// The group's name in IUC notation. Friezes: p1, p11g, p1m1, p11m, p2, p2mg, p2mm (the
  /// mirror letters read across, then along, the translation). Wallpaper: p1, p2, pm, pg, cm,
  /// pmm, pmg, pgg, cmm, p4, p4m, p4g, p3, p3m1, p31m, p6, p6m.
  std::string group_;
  std::vector<Point> vectors_;           ///< the lattice's generators: one (frieze) or two (wallpaper), reduced
  Point origin_;                         ///< a lattice point inside the pattern (where the overlay draws one cell)
  std::vector<std::size_t> elements_;    ///< the elements the pattern covers (indices, ascending)
  std::vector<std::size_t> symmetries_;  ///< the reported symmetries it is made of (indices, ascending)
};

struct PatternOptions {
  /// Stops before the next candidate isometry once this has passed (default: no limit).
  Deadline deadline_;
  /// A candidate isometry holds when it maps at least this share of the pattern's samples whose
  /// images stay inside the pattern onto the art (default 0.8).
  double min_agreement_ = 0.8;
  /// Distance tolerance of that test, a fraction of scene size (default 0.005).
  double tolerance_ = 0.005;
  /// Two translations make a lattice when the angle between them is at least this (degrees,
  /// default 15); a frieze needs at least this many periods in its support (default 3).
  double min_lattice_angle_deg_ = 15.0;
  int min_periods_ = 3;
};

/// Lattices of the verified translations in `symmetries`, each named by its group.
std::vector<Pattern> find_patterns(const Scene& scene, const Samples& samples,
                                   const std::vector<Symmetry>& symmetries, const Elements& elements,
                                   const PatternOptions& options = {});

}  // namespace vecsym
