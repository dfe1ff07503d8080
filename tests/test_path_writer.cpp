/// write_path_data (path_writer.h) against the writer it stands in for: lib2geom's
/// Geom::write_svg_path without length optimisation must give the same text, byte for byte, for
/// every curve type, shorthand case, closed and open subpaths and numbers of any magnitude.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include <2geom/elliptical-arc.h>
#include <2geom/path.h>
#include <2geom/svg-path-parser.h>
#include <2geom/svg-path-writer.h>

#include "vecsym/path_writer.h"

namespace {

void check_same(const Geom::PathVector& paths) {
  for (int precision : {1, 4, 6, 8, 10, 15, 17})
    for (bool shorthands : {true, false}) {
      INFO("precision " << precision << (shorthands ? ", shorthands" : ""));
      CHECK(vecsym::write_path_data(paths, precision, shorthands) ==
            Geom::write_svg_path(paths, precision, false, shorthands));
    }
}

}  // namespace

TEST_CASE("write_path_data writes what lib2geom writes for SVG path data of every command") {
  for (const char* d : {"M 0 0 L 10 0 L 10 10 L 0 10 z",                                    // H, V
                        "M 1 1 C 2 3 4 5 6 7 C 8 9 10 11 12 13 S 1 2 3 4",                   // S
                        "M 0 0 Q 5 5 10 0 T 20 0 Q 1 1 2 2 T 4 0 L 4 4",                      // T
                        "M 0 0 A 10 5 30 0 1 10 10 A 3 3 0 1 0 20 0 z",                       // arcs
                        "M 1e-12 -0 L -1e-12 5 L 123456789.123 -987654321.5 L 0.000123 4e20",  // magnitudes
                        "M 0 0 L 1e-9 10 L 10 10.0000000001 M 5 5 L 6 6 z M 7 7 z",          // near H/V
                        "M 0.1 0.2 C 0.1 0.2 0.3 0.4 0.5 0.6 C 0.7 0.8000000001 1 1 1 2"}) {  // near S
    INFO(d);
    check_same(Geom::parse_svg_path(d));
  }
}

TEST_CASE("write_path_data writes what lib2geom writes for random smooth and broken paths") {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> coord(-500.0, 500.0);
  std::uniform_int_distribution<int> kind(0, 5);
  for (int trial = 0; trial < 200; ++trial) {
    Geom::PathVector paths;
    const int subpaths = 1 + trial % 3;
    for (int s = 0; s < subpaths; ++s) {
      Geom::Path path(Geom::Point(coord(rng), coord(rng)));
      for (int k = 0; k < 12; ++k) {
        const Geom::Point p0 = path.finalPoint(), p(coord(rng), coord(rng));
        switch (kind(rng)) {
          case 0: path.appendNew<Geom::LineSegment>(p); break;
          case 1: path.appendNew<Geom::LineSegment>(Geom::Point(p0[Geom::X], p[Geom::Y])); break;  // V
          case 2: path.appendNew<Geom::QuadraticBezier>(Geom::Point(coord(rng), coord(rng)), p); break;
          case 3: path.appendNew<Geom::CubicBezier>(Geom::Point(coord(rng), coord(rng)),
                                                    Geom::Point(coord(rng), coord(rng)), p);
            break;
          case 4: {  // smooth continuation, as the arrangement paths are written
            auto* last = path.empty() ? nullptr : dynamic_cast<const Geom::CubicBezier*>(&path.back());
            const Geom::Point c0 = last ? p0 + (p0 - (*last)[2]) : p0;
            path.appendNew<Geom::CubicBezier>(c0, Geom::Point(coord(rng), coord(rng)), p);
            break;
          }
          default: path.appendNew<Geom::EllipticalArc>(std::abs(coord(rng)) + 1, std::abs(coord(rng)) + 1,
                                                        coord(rng) / 100, trial % 2 == 0, k % 2 == 0, p);
        }
      }
      path.close(s % 2 == 0);
      paths.push_back(path);
    }
    check_same(paths);
  }
}
