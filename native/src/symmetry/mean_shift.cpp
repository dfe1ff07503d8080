#include "mean_shift.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace vecsym {
namespace {

constexpr std::size_t kMaxDim = 4;
using Cell = std::array<std::int64_t, kMaxDim>;

/// The `combo`-th of the 3^dim cells around `base` (each coordinate −1, 0, +1; combo 0 first).
Cell neighbour_cell(const Cell& base, std::size_t combo, std::size_t dim) {
  Cell c = base;
  for (std::size_t d = 0; d < dim; ++d) {
    c[d] += static_cast<std::int64_t>(combo % 3) - 1;
    combo /= 3;
  }
  return c;
}

struct CellHash {
  std::size_t operator()(const Cell& c) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// A cell without its first coordinate: the column of cells along dimension 0 it lies in.
using Column = std::array<std::int64_t, kMaxDim - 1>;

struct ColumnHash {
  std::size_t operator()(const Column& c) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// Cells ordered by their last coordinate first and their first coordinate last, so that the
/// cells of one column follow each other by their first coordinate.
bool column_less(const Cell& a, const Cell& b) {
  for (std::size_t d = kMaxDim; d-- > 0;)
    if (a[d] != b[d]) return a[d] < b[d];
  return false;
}

Column column_of(const Cell& c) { return {c[1], c[2], c[3]}; }

/// Points sorted by grid cell, for "all points within one bandwidth" queries. The occupied
/// cells are grouped by column (cells that differ in their first coordinate only), and the
/// columns hashed to their cells: a query looks up 3^(dim−1) columns, each in O(1), and reads
/// the up to three cells it needs of each as one stretch of points (27 lookups per step of a
/// rotation mode were most of mean shift's time). The coordinates and weights are copied in
/// cell order, so that a query reads them in sequence.
class Grid {
 public:
  Grid(const std::vector<double>& scaled, const std::vector<double>& weights, std::size_t dim)
      : dim_(dim) {
    const std::size_t n = scaled.size() / dim;
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    cells_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cells_[i] = cell_of(&scaled[i * dim]);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](std::size_t a, std::size_t b) { return column_less(cells_[a], cells_[b]); });
    sorted_.resize(scaled.size());
    weight_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      std::copy_n(&scaled[order_[k] * dim], dim, &sorted_[k * dim]);
      weight_[k] = weights.empty() ? 1.0 : weights[order_[k]];
    }
    for (std::size_t k = 0; k < n;) {
      std::size_t e = k + 1;
      while (e < n && cells_[order_[e]] == cells_[order_[k]]) ++e;
      const Column column = column_of(cells_[order_[k]]);
      if (cell_runs_.empty() || column_of(cells_[order_[cell_runs_.back().begin_]]) != column)
        columns_.emplace(column, std::make_pair(cell_runs_.size(), cell_runs_.size()));
      columns_[column].second = cell_runs_.size() + 1;
      cell_runs_.push_back({cells_[order_[k]][0], k, e});
      k = e;
    }
  }

  Cell cell_of(const double* x) const {
    Cell c{};
    for (std::size_t d = 0; d < dim_; ++d) c[d] = static_cast<std::int64_t>(std::floor(x[d]));
    return c;
  }

  /// Calls f(k, d2) for every point within distance `radius` (≤ 1) of x, the cells around x's
  /// in the order of their offsets with the first coordinate varying fastest; k is the point's
  /// position in order() (its coordinates: at(k), its weight: weight(k)). Dim is the
  /// dimension, fixed at compile time so that the distance loop unrolls.
  template <std::size_t Dim, class F>
  void for_each_near(const double* x, double radius, F&& f) const {
    const Cell base = cell_of(x);
    constexpr std::size_t kColumns = Dim == 1 ? 1 : Dim == 2 ? 3 : Dim == 3 ? 9 : 27;
    static const std::array<Cell, kColumns> kOffsets = [] {
      std::array<Cell, kColumns> offsets{};
      for (std::size_t combo = 0; combo < kColumns; ++combo) {
        const Cell c = neighbour_cell(Cell{}, combo, Dim - 1);
        for (std::size_t d = 0; d + 1 < Dim; ++d) offsets[combo][d + 1] = c[d];
      }
      return offsets;
    }();
    for (std::size_t combo = 0; combo < kColumns; ++combo) {
      Cell cell = base;
      for (std::size_t d = 1; d < Dim; ++d) cell[d] += kOffsets[combo][d];
      const auto column = columns_.find(column_of(cell));
      if (column == columns_.end()) continue;
      // Its cells from base − 1 to base + 1 along the first coordinate: one stretch of points.
      auto first = std::lower_bound(cell_runs_.begin() + long(column->second.first),
                                    cell_runs_.begin() + long(column->second.second), base[0] - 1,
                                    [](const CellRun& r, std::int64_t v) { return r.x_ < v; });
      auto last = first;
      while (last != cell_runs_.begin() + long(column->second.second) && last->x_ <= base[0] + 1) ++last;
      if (first == last) continue;
      for (std::size_t k = first->begin_; k < (last - 1)->end_; ++k) {
        const double* p = &sorted_[k * Dim];
        double d2 = 0.0;
        for (std::size_t d = 0; d < Dim; ++d) d2 += (p[d] - x[d]) * (p[d] - x[d]);
        if (d2 <= radius * radius) f(k, d2);
      }
    }
  }

  const std::vector<std::size_t>& order() const { return order_; }
  const Cell& cell(std::size_t i) const { return cells_[i]; }
  const double* at(std::size_t k) const { return &sorted_[k * dim_]; }
  double weight(std::size_t k) const { return weight_[k]; }

 private:
  /// An occupied cell: its first coordinate and its points, [begin_, end_) in order_.
  struct CellRun {
    std::int64_t x_;
    std::size_t begin_, end_;
  };
  std::size_t dim_;
  std::vector<std::size_t> order_;
  std::vector<Cell> cells_;
  std::vector<double> sorted_;  ///< coordinates in order_'s order
  std::vector<double> weight_;  ///< weights in order_'s order
  std::vector<CellRun> cell_runs_;  ///< occupied cells in order_'s order
  std::unordered_map<Column, std::pair<std::size_t, std::size_t>, ColumnHash> columns_;  ///< into cell_runs_
};

struct Seed {
  std::array<double, kMaxDim> x{};
  double w = 0.0;
};

/// Shifts every seed to its mode (flat kernel of radius 1 in scaled units): the seeds shifted
/// before the deadline, with the weight in their final window.
template <std::size_t Dim>
std::vector<Seed> shift_seeds(const Grid& grid, const std::vector<Seed>& seeds, const MeanShiftOptions& options) {
  std::vector<Seed> found;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (k % 64 == 0 && options.deadline_.expired()) break;
    Seed s = seeds[k];
    double w = 0.0;
    for (int it = 0; it < options.max_iterations_; ++it) {
      std::array<double, Dim> sum{};
      w = 0.0;
      grid.for_each_near<Dim>(s.x.data(), 1.0, [&](std::size_t q, double) {
        const double wq = grid.weight(q);
        const double* p = grid.at(q);
        for (std::size_t d = 0; d < Dim; ++d) sum[d] += wq * p[d];
        w += wq;
      });
      if (w <= 0) break;
      double step2 = 0.0;
      for (std::size_t d = 0; d < Dim; ++d) {
        const double next = sum[d] / w;
        step2 += (next - s.x[d]) * (next - s.x[d]);
        s.x[d] = next;
      }
      if (step2 < options.tolerance_ * options.tolerance_) break;
    }
    s.w = w;
    if (w > 0) found.push_back(s);
  }
  return found;
}

/// For each point (by input index), its nearest mode within one bandwidth, or −1.
template <std::size_t Dim>
std::vector<long> assign_points(const Grid& grid, const std::vector<Seed>& kept, std::size_t n) {
  std::vector<double> best(n, 2.0);
  std::vector<long> owner(n, -1);
  const std::vector<std::size_t>& order = grid.order();
  for (std::size_t m = 0; m < kept.size(); ++m)
    grid.for_each_near<Dim>(kept[m].x.data(), 1.0, [&](std::size_t q, double d2) {
      const std::size_t i = order[q];
      if (d2 < best[i]) {
        best[i] = d2;
        owner[i] = static_cast<long>(m);
      }
    });
  return owner;
}

/// f(std::integral_constant<std::size_t, dim>{}) for dim in 1..kMaxDim: the templates above
/// instantiated for the dimension known at run time.
template <class F>
auto with_dim(std::size_t dim, F&& f) {
  switch (dim) {
    case 1: return f(std::integral_constant<std::size_t, 1>{});
    case 2: return f(std::integral_constant<std::size_t, 2>{});
    case 3: return f(std::integral_constant<std::size_t, 3>{});
    default: return f(std::integral_constant<std::size_t, 4>{});
  }
}

}  // namespace

std::vector<MeanShiftMode> mean_shift(const std::vector<double>& points, std::size_t dim,
                                      const std::vector<double>& weights,
                                      const MeanShiftOptions& options) {
  assert(dim >= 1 && dim <= kMaxDim);
  const std::size_t n = points.size() / dim;
  std::vector<MeanShiftMode> modes;
  if (n == 0) return modes;
  std::vector<double> bw(dim, 1.0);
  for (std::size_t d = 0; d < dim && d < options.bandwidth_.size(); ++d)
    if (options.bandwidth_[d] > 0) bw[d] = options.bandwidth_[d];
  std::vector<double> scaled(points.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dim; ++d) scaled[i * dim + d] = points[i * dim + d] / bw[d];
  const Grid grid(scaled, weights, dim);
  std::vector<double>().swap(scaled);  // the grid holds its own copy, in cell order

  // Bin seeding: one seed per occupied cell, at the weighted mean of its points.
  std::vector<Seed> seeds;
  const auto& order = grid.order();
  for (std::size_t k = 0; k < order.size();) {
    std::size_t e = k;
    Seed s;
    while (e < order.size() && grid.cell(order[e]) == grid.cell(order[k])) {
      for (std::size_t d = 0; d < dim; ++d) s.x[d] += grid.weight(e) * grid.at(e)[d];
      s.w += grid.weight(e);
      ++e;
    }
    if (s.w > 0)
      for (std::size_t d = 0; d < dim; ++d) s.x[d] /= s.w;
    seeds.push_back(s);
    k = e;
  }

  // Shift every seed to its mode.
  std::vector<Seed> found =
      with_dim(dim, [&](auto d) { return shift_seeds<decltype(d)::value>(grid, seeds, options); });

  // Merge modes: heaviest first, drop any within merge_radius_ of a kept one.
  std::stable_sort(found.begin(), found.end(), [](const Seed& a, const Seed& b) {
    if (a.w != b.w) return a.w > b.w;
    return a.x < b.x;
  });
  // The kept modes are hashed by cells of side merge_radius_, so that "is a kept mode near"
  // looks at the 3^dim cells around instead of every kept mode (quadratic with 18,000 modes).
  std::vector<Seed> kept;
  const double merge = options.merge_radius_;
  std::unordered_map<Cell, std::vector<std::size_t>, CellHash> kept_cells;
  auto merge_cell = [&](const Seed& s) {
    Cell c{};
    for (std::size_t d = 0; d < dim; ++d) c[d] = static_cast<std::int64_t>(std::floor(s.x[d] / merge));
    return c;
  };
  const std::size_t combos = static_cast<std::size_t>(std::pow(3, dim));
  for (std::size_t f = 0; f < found.size(); ++f) {
    if (f % 64 == 0 && options.deadline_.expired()) break;  // out of time: the lighter modes go
    const Seed& s = found[f];
    if (s.w < options.min_weight_) continue;
    const Cell base = merge > 0 ? merge_cell(s) : Cell{};
    bool near = false;
    for (std::size_t combo = 0; combo < combos && !near && merge > 0; ++combo) {
      const auto cell = kept_cells.find(neighbour_cell(base, combo, dim));
      if (cell == kept_cells.end()) continue;
      for (std::size_t m : cell->second) {
        double d2 = 0.0;
        for (std::size_t d = 0; d < dim; ++d) d2 += (kept[m].x[d] - s.x[d]) * (kept[m].x[d] - s.x[d]);
        if (d2 < merge * merge) {
          near = true;
          break;
        }
      }
    }
    if (near) continue;
    if (merge > 0) kept_cells[base].push_back(kept.size());
    kept.push_back(s);
  }

  // Assign each point to its nearest kept mode within one bandwidth.
  const std::vector<long> owner =
      with_dim(dim, [&](auto d) { return assign_points<decltype(d)::value>(grid, kept, n); });
  modes.resize(kept.size());
  for (std::size_t m = 0; m < kept.size(); ++m) {
    modes[m].center_.resize(dim);
    for (std::size_t d = 0; d < dim; ++d) modes[m].center_[d] = kept[m].x[d] * bw[d];
    modes[m].weight_ = kept[m].w;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (owner[i] >= 0) modes[static_cast<std::size_t>(owner[i])].members_.push_back(i);
  return modes;
}

}  // namespace vecsym
