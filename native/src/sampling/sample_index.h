#pragma once
/// Nearest-sample queries over all samples, for verifying that a transform maps a sample onto the
/// art (patch growing, paper §4.3 after Mitra et al. 2006). A uniform grid of about one sample
/// spacing per cell: a query only ever needs the samples within one spacing plus the tolerance, so
/// it reads a handful of cells, allocates nothing and is safe to call from several threads.
#include <cmath>
#include <cstdint>
#include <vector>

#include "vecsym/geometry.h"
#include "vecsym/sampling.h"

namespace vecsym {

class SampleIndex {
 public:
  explicit SampleIndex(const Samples& samples);

  /// Does `t` map sample i onto the art? True when the curve through a nearby sample (its
  /// Hermite interpolant, Samples::point_along) passes within `tol` of t(p_i) and that sample's
  /// tangent line agrees with the mapped one (within 30°; corners exempt). The candidates are the
  /// four samples nearest t(p_i) that lie within tol + d_s of it. `hit` is that sample (of these,
  /// the one whose curve passes closest; ties to the nearer sample, then by index) and `foot` the
  /// closest point to t(p_i) on the curve.
  bool maps_onto(std::size_t i, const Affine& t, double tol, std::uint32_t& hit, Point& foot) const;

 private:
  /// Candidates examined per query (the nearest ones).
  static constexpr std::size_t kCandidates = 4;
  /// Most cells per sample; the cell grows beyond one spacing to respect it.
  static constexpr double kCellsPerSample = 4.0;

  const Samples& s_;
  double x0_ = 0.0, y0_ = 0.0;     ///< lower-left corner of cell (0, 0)
  double inv_cell_ = 1.0;          ///< 1 / cell size
  long nx_ = 0, ny_ = 0;           ///< cells per row, rows
  std::vector<std::uint32_t> start_;  ///< per cell: first entry in items_ (size nx·ny + 1)
  std::vector<std::uint32_t> items_;  ///< sample indices grouped by cell, ascending within a cell
  std::vector<double> item_x_, item_y_;  ///< their positions, in the same order (read in sequence)
  /// Cell coordinate of x along one axis of `cells` cells, clamped to [−1, cells] (outside).
  long cell_of(double x, double origin, long cells) const {
    const double c = std::floor((x - origin) * inv_cell_);
    return c < 0 ? -1 : c >= double(cells) ? cells : static_cast<long>(c);
  }
};

}  // namespace vecsym
