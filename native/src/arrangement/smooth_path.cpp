// Catmull-Rom paths (smooth_path.h).
#include "vecsym/smooth_path.h"

#include <algorithm>

namespace vecsym {

Geom::Path catmull_rom_path(const std::vector<Point>& p, bool closed) {
  Geom::Path path(p.front());
  const long n = static_cast<long>(p.size());
  const long segments = closed ? n : n - 1;
  auto at = [&](long k) {
    if (closed) return p[static_cast<std::size_t>((k % n + n) % n)];
    return p[static_cast<std::size_t>(std::clamp<long>(k, 0, n - 1))];
  };
  for (long i = 0; i < segments; ++i) {
    Point p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    path.appendNew<Geom::CubicBezier>(p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0, p2);
  }
  path.close(closed);
  return path;
}

}  // namespace vecsym
