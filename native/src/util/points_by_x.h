#pragma once
/// Points sorted by x, and whether one lies within a distance of a query point: a sweep over the
/// x-window [q.x − tol, q.x + tol]. For the small sets that need no tree (a figure's corners, the
/// centres of a pattern's elements).
#include <algorithm>
#include <vector>

#include "vecsym/geometry.h"

namespace vecsym {

inline void sort_by_x(std::vector<Point>& points) {
  std::sort(points.begin(), points.end(), [](Point a, Point b) { return a[Geom::X] < b[Geom::X]; });
}

/// Is a point of `by_x` (sorted by sort_by_x) within `tol` of q?
inline bool point_near(const std::vector<Point>& by_x, Point q, double tol) {
  auto it = std::lower_bound(by_x.begin(), by_x.end(), q[Geom::X] - tol,
                             [](Point a, double x) { return a[Geom::X] < x; });
  for (; it != by_x.end() && (*it)[Geom::X] <= q[Geom::X] + tol; ++it)
    if (Geom::L2(*it - q) <= tol) return true;
  return false;
}

}  // namespace vecsym
