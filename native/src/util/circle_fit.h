#pragma once
/// Least-squares circle through points: Kåsa's algebraic fit, about the points' mean (which keeps
/// it well conditioned far from the origin). For dots recognised as circles, rings of
/// arrangements and hand-placed rings alike.
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "vecsym/geometry.h"

namespace vecsym {

/// Centre and radius, or nothing when the points lie on a line (or are fewer than three).
inline std::optional<std::pair<Point, double>> fit_circle(const std::vector<Point>& pts) {
  if (pts.size() < 3) return std::nullopt;
  Point mean(0, 0);
  for (const Point& p : pts) mean += p;
  mean /= double(pts.size());
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Point& p : pts) {
    const Point q = p - mean;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    a += row * row.transpose();
    b -= row * (q.x() * q.x() + q.y() * q.y());
  }
  const Eigen::Vector3d x = a.ldlt().solve(b);
  const Point c(-0.5 * x[0], -0.5 * x[1]);
  const double r2 = c.x() * c.x() + c.y() * c.y() - x[2];
  if (!x.allFinite() || !(r2 > 0)) return std::nullopt;
  return std::make_pair(c + mean, std::sqrt(r2));
}

}  // namespace vecsym
