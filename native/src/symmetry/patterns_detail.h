#pragma once
/// Private to patterns.cpp and patterns_verify.cpp: the lattice of a periodic pattern, the region
/// its tiles cover, and the verification of candidate isometries on the art (Liu, Collins & Tsin,
/// PAMI 2004: the lattice proposes the candidates, the art decides).
#include <cstdint>
#include <vector>

#include "sample_index.h"
#include "vecsym/geometry.h"
#include "vecsym/patterns.h"
#include "vecsym/sampling.h"

namespace vecsym::patterns_detail {

/// x ↦ L·x + u as a 2×2 matrix (rows) and a vector.
struct Iso {
  double m00 = 1, m01 = 0, m10 = 0, m11 = 1;
  Point u{0, 0};
  Point linear(Point p) const { return {m00 * p.x() + m01 * p.y(), m10 * p.x() + m11 * p.y()}; }
  Point apply(Point p) const { return linear(p) + u; }
  double det() const { return m00 * m11 - m01 * m10; }
  Affine affine() const { return Affine(m00, m10, m01, m11, u.x(), u.y()); }
  /// this ∘ other: other first.
  Iso after(const Iso& o) const;
  static Iso rotation(double radians);
  /// Reflection across the line through the origin with direction angle `radians`.
  static Iso reflection(double radians);
  /// Same linear part within `eps` (entrywise).
  bool same_linear(const Iso& o, double eps) const;
};

/// One generator (a frieze) or two (a wallpaper lattice), Gauss-reduced.
struct Lattice {
  Point t1_{0, 0}, t2_{0, 0};
  bool two_ = false;
  /// Coordinates of v in the basis (for one generator: along t1, and across in units of |t1|).
  Point coords(Point v) const;
  /// v minus the nearest lattice vector (for one generator, only multiples of t1 are removed).
  Point reduce(Point v) const;
  /// Is v a lattice vector, within `tol` (absolute)?
  bool contains(Point v, double tol) const;
  /// Does L map the lattice onto itself (relative tolerance `rel`)?
  bool preserved_by(const Iso& l, double rel) const;
  /// Smallest positive projection of lattice vectors on the unit direction d (0: none, as for
  /// the direction across a frieze), and the shortest lattice vector along d (0: none).
  double projection_step(Point d) const;
  double length_along(Point d) const;
  double area() const { return two_ ? std::abs(Geom::cross(t1_, t2_)) : 0.0; }
};

/// Gauss (Lagrange) reduction of a 2D basis: |a| ≤ |b| and |a·b| ≤ |a|²/2.
void gauss_reduce(Point& a, Point& b);

/// Where images of pattern samples may be tested: the cells the pattern's samples occupy,
/// holes closed and the outline eroded by half a period (a boundary tile's image lands where
/// no tile is drawn). A frieze uses its band's extent along t1 instead, shrunk the same way.
class Region {
 public:
  Region(const Samples& samples, const std::vector<std::uint32_t>& members, const Lattice& lattice);
  bool inside(Point p) const;

 private:
  Lattice lattice_;
  // Wallpaper: occupancy grid.
  double x0_ = 0, y0_ = 0, cell_ = 1;
  long nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> mask_;
  // Frieze: the interval along t1 (unit direction dir_).
  Point dir_{1, 0};
  double lo_ = 0, hi_ = 0;
};

/// Test tolerances as shares of the shortest period. Tiled clones repeat exactly, so translations
/// are held to half a percent: a near-repeat (a motif nearly symmetric in itself makes the
/// pattern nearly repeat at half a period, eastern-motive-P4G) is no lattice vector. Rotations and
/// reflections get 3%: on eastern-motive-P4G the half-turns and glides hold exactly but the
/// quarter-turns only within 2–5 px of a 130 px period (its clones are offset by 92.2 and 91.2,
/// apparently the tile's width and height). In a tessellation
/// whose tiles share their outlines (tesselation-P3), the documented tolerance of 0.5% of scene
/// size alone (12 px against a 140 px period) lets a wrong mirror send most outlines onto others.
constexpr double kLatticeShare = 0.005;
constexpr double kIsometryShare = 0.03;

/// The art of one pattern and the tests on it.
class Verifier {
 public:
  /// Tests at PatternOptions::tolerance_, and at most `period_share` of the shortest period:
  /// kLatticeShare for the lattice's own translations (the detector verifies translations far
  /// tighter, paper §4.3), kIsometryShare for the rest of the group.
  Verifier(const Samples& samples, const SampleIndex& index, std::vector<std::uint32_t> members,
           const Lattice& lattice, const PatternOptions& options, double period_share);

  /// Candidate maps with linear part L (translation part by voting on corresponding curve
  /// samples), refined and verified, best agreement first; at most `cap`. With `verify` false,
  /// the refined candidates are returned whether they hold or not.
  std::vector<Iso> find(const Iso& linear, int cap, bool verify = true) const;
  /// The centres of the pattern's elements (centroids, and circles' centres): an isometry that
  /// maps elements onto elements maps centres onto centres, so u = c_q − L·c_p proposes
  /// translation parts where the curves give no votes (straight strokes) or the centres decide.
  /// With `decisive`, the pattern's elements are congruent circles (or concentric rings), which
  /// any isometry that maps centres onto centres maps onto each other: holds() then tests the
  /// centres, exact where a dot of a few samples is not.
  void set_centres(std::vector<Point> centres, bool decisive);
  /// Share (by weight) of the tested samples that the map sends onto the art; `tested` is the
  /// share of the subset whose images fall inside the region.
  double agreement(const Iso& map, double tol, double& tested) const;
  /// Does the map hold (agreement ≥ min_agreement_, and near that of the lattice translations,
  /// with enough samples tested)?
  bool holds(const Iso& map) const;
  /// Refine the translation part by point-to-curve steps (the linear part stays).
  Iso refine(Iso map) const;
  /// The translation part reduced by the lattice so that the map moves the pattern's centroid
  /// least (its image then overlaps the pattern most).
  Iso centred(Iso map) const;

  const Region& region() const { return region_; }
  const std::vector<std::uint32_t>& members() const { return members_; }
  Point centroid() const { return centroid_; }
  double tolerance() const { return tol_; }

 private:
  const Samples& s_;
  const SampleIndex& index_;
  std::vector<std::uint32_t> members_;  ///< the pattern's samples, ascending
  std::vector<std::uint32_t> subset_;   ///< at most kMaxTested of them, evenly spread
  std::vector<std::uint32_t> refs_;     ///< reference samples for voting
  std::vector<Point> centres_;          ///< element centres (set_centres), sorted by x
  bool decisive_ = false;               ///< the centres decide (set_centres)
  /// Share of the centres whose images inside the region land on a centre (−1: none inside).
  double centre_agreement(const Iso& map) const;
  Lattice lattice_;
  Region region_;
  PatternOptions options_;
  Point centroid_;
  double tol_ = 0;
  double threshold_ = 0.8;  ///< agreement a map needs
};

}  // namespace vecsym::patterns_detail
