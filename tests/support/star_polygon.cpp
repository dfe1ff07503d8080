// star_svg(): regular star polygons {n/k} as one path, as separate edges or as <use> clones of one spike.
#include "support/star_polygon.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace vecsym::testing {

std::string star_svg(int n, int k, Point c, double r, double turn, StarDrawing drawing) {
  auto corner = [&](int i) {
    const double a = turn + 2 * kPi * double(i) * k / n;
    return c + r * Point(std::cos(a), std::sin(a));
  };
  std::string body;
  char buf[200];
  if (drawing == StarDrawing::kClones) {  // one spike (half edge, corner, half edge) in <defs>, turned by <use> clones
    const Point a = 0.5 * (corner(-1) + corner(0)), b = corner(0), e = 0.5 * (corner(0) + corner(1));
    std::snprintf(buf, sizeof buf, "<defs><path id=\"spike\" d=\"M %.6f %.6f L %.6f %.6f L %.6f %.6f\"/></defs>\n",
                  a[0], a[1], b[0], b[1], e[0], e[1]);
    body += buf;
    for (int i = 0; i < n; ++i) {
      std::snprintf(buf, sizeof buf, "<use xlink:href=\"#spike\" transform=\"rotate(%.9f %.6f %.6f)\"/>\n",
                    360.0 * double(i) * k / n, c[0], c[1]);
      body += buf;
    }
  } else if (drawing == StarDrawing::kEdges) {
    for (int i = 0; i < n; ++i) {
      const Point a = corner(i), b = corner(i + 1);
      std::snprintf(buf, sizeof buf, "<path d=\"M %.6f %.6f L %.6f %.6f\"/>\n", a[0], a[1], b[0], b[1]);
      body += buf;
    }
  } else {
    body = "<path d=\"M";
    for (int i = 0; i < n; ++i) {
      const Point p = corner(i);
      std::snprintf(buf, sizeof buf, " %.6f %.6f", p[0], p[1]);
      body += buf;
      if (i == 0) body += " L";
    }
    body += " Z\"/>\n";
  }
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"1000\" height=\"1000\" viewBox=\"0 0 1000 1000\">"
         "<g style=\"fill:none;stroke:#000;stroke-width:1\">\n" + body + "</g></svg>\n";
}

int spikiest_step(int n) {
  int k = n / 2;
  while (k > 1 && std::gcd(n, k) != 1) --k;
  return std::max(k, 1);
}

}  // namespace vecsym::testing
