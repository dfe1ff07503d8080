#include "sample_index.h"

#include "transform_fit.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace vecsym {

SampleIndex::SampleIndex(const Samples& samples) : s_(samples) {
  const std::size_t n = samples.size();
  if (n == 0) return;
  double x1 = samples.x_[0], y1 = samples.y_[0];
  x0_ = x1;
  y0_ = y1;
  for (std::size_t i = 1; i < n; ++i) {
    x0_ = std::min(x0_, samples.x_[i]);
    y0_ = std::min(y0_, samples.y_[i]);
    x1 = std::max(x1, samples.x_[i]);
    y1 = std::max(y1, samples.y_[i]);
  }
  const double w = x1 - x0_, h = y1 - y0_;
  double cell = samples.spacing_ > 0 ? samples.spacing_ : std::max({w, h, 1.0}) / 64.0;
  const double max_cells = std::max(1024.0, kCellsPerSample * double(n));
  const double cells = (w / cell + 1) * (h / cell + 1);
  if (cells > max_cells) cell *= std::sqrt(cells / max_cells);
  if (!(cell > 0) || !std::isfinite(cell)) cell = 1.0;
  inv_cell_ = 1.0 / cell;
  nx_ = static_cast<long>(std::floor(w * inv_cell_)) + 1;
  ny_ = static_cast<long>(std::floor(h * inv_cell_)) + 1;
  // Counting sort by cell: within a cell, samples stay in ascending index order.
  std::vector<std::uint32_t> cell_index(n);
  start_.assign(std::size_t(nx_ * ny_) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = std::clamp(cell_of(samples.x_[i], x0_, nx_), 0L, nx_ - 1);
    const long cy = std::clamp(cell_of(samples.y_[i], y0_, ny_), 0L, ny_ - 1);
    cell_index[i] = static_cast<std::uint32_t>(cy * nx_ + cx);
    ++start_[cell_index[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(n);
  item_x_.resize(n);
  item_y_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t at = fill[cell_index[i]]++;
    items_[at] = static_cast<std::uint32_t>(i);
    item_x_[at] = samples.x_[i];
    item_y_[at] = samples.y_[i];
  }
}

namespace {
Point closest_on_segment(Point a, Point b, Point p) {
  const Point d = b - a;
  const double len2 = Geom::dot(d, d);
  if (len2 <= 0) return a;
  const double u = std::clamp(Geom::dot(p - a, d) / len2, 0.0, 1.0);
  return a + d * u;
}
}  // namespace

bool SampleIndex::maps_onto(std::size_t i, const Affine& t, double tol, std::uint32_t& hit,
                            Point& foot) const {
  if (items_.empty()) return false;
  const Point q = transformed(s_.point(i), t);
  const double qx = q[Geom::X], qy = q[Geom::Y];
  if (!std::isfinite(qx) || !std::isfinite(qy)) return false;
  // A sample up to one spacing further away can still have the curve pass within tol of q.
  const double reach = tol + s_.spacing_;
  const long cx0 = std::max(0L, cell_of(qx - reach, x0_, nx_));
  const long cx1 = std::min(nx_ - 1, cell_of(qx + reach, x0_, nx_));
  const long cy0 = std::max(0L, cell_of(qy - reach, y0_, ny_));
  const long cy1 = std::min(ny_ - 1, cell_of(qy + reach, y0_, ny_));
  if (cx0 > cx1 || cy0 > cy1) return false;
  // The kCandidates nearest samples within reach, by (squared distance, index).
  std::array<std::pair<double, std::uint32_t>, kCandidates> near;
  std::size_t count = 0;
  const double reach2 = reach * reach;
  // The cells cx0..cx1 of a row are consecutive in items_: one stretch per row.
  for (long cy = cy0; cy <= cy1; ++cy) {
    const std::size_t row = std::size_t(cy * nx_);
    for (std::uint32_t k = start_[row + std::size_t(cx0)]; k < start_[row + std::size_t(cx1) + 1]; ++k) {
      const double dx = item_x_[k] - qx, dy = item_y_[k] - qy;
      const std::pair<double, std::uint32_t> entry(dx * dx + dy * dy, items_[k]);
      if (!(entry.first < reach2)) continue;
      if (count == kCandidates && !(entry < near[kCandidates - 1])) continue;
      std::size_t at = count < kCandidates ? count++ : kCandidates - 1;
      while (at > 0 && entry < near[at - 1]) {
        near[at] = near[at - 1];
        --at;
      }
      near[at] = entry;
    }
  }
  const Point n = transformed_direction(s_.normal(i), t);
  const double nlen = std::sqrt(Geom::dot(n, n));
  const Point unit_n = nlen > 0 ? n / nlen : n;
  constexpr double kCos30 = 0.8660254037844386;
  // The curve passing closest wins, not the nearest sample: between two samples of a short
  // stroke the image can lie nearer a sample of another curve. Candidates stop at a foot this
  // close (a fraction of tol), the common case.
  constexpr double kExact = 0.1;
  double found2 = tol * tol;  // squared distance of the best foot so far
  for (std::size_t c = 0; c < count; ++c) {
    const auto [near2, j] = near[c];
    const bool corner = ((s_.flags_[i] | s_.flags_[j]) & kCornerFlag) != 0;
    if (!corner && nlen > 0 && std::abs(Geom::dot(unit_n, s_.normal(j))) < kCos30) continue;
    // Foot of q on the curve through j: project on the chords to the neighbours, then refine on
    // the Hermite interpolant (exact repeats then land within a tiny tolerance).
    double offset = 0.0, best2 = near2;
    for (long k : {-1L, 1L}) {
      const long nb = s_.neighbour(j, k);
      if (nb < 0) continue;
      const Point a = s_.point(j), b = s_.point(std::size_t(nb));
      const Point g = closest_on_segment(a, b, q);
      const double e2 = Geom::dot(g - q, g - q);
      if (e2 < best2) {
        best2 = e2;
        const double chord2 = Geom::dot(b - a, b - a);
        offset = chord2 > 0 ? k * std::sqrt(Geom::dot(g - a, g - a)) : 0.0;
      }
    }
    Samples::Along along(s_, j);  // the queries below mostly fall in one piece
    Point f = s_.point(j);
    if (!along.at(offset, f)) f = s_.point(j);
    for (int it = 0; it < 2; ++it) {
      Point g;
      const double h = 1e-3 * s_.spacing_;
      if (!along.at(offset + h, g)) break;
      const Point tangent = (g - f) / h;
      const double len2 = Geom::dot(tangent, tangent);
      if (len2 <= 0) break;
      const double step = Geom::dot(q - f, tangent) / len2;
      Point next;
      if (!along.at(offset + step, next)) break;
      offset += step;
      f = next;
    }
    const double foot2 = Geom::dot(f - q, f - q);
    if (foot2 >= found2) continue;
    found2 = foot2;
    hit = j;
    foot = f;
    if (found2 < kExact * kExact * tol * tol) break;
  }
  return found2 < tol * tol;
}

}  // namespace vecsym
