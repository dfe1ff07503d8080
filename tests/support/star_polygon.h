#pragma once
/// Regular star polygons {n/k} as SVG: the shapes of high-order rotation and mirror symmetry
/// (the dihedral group D_n) that the symmetry tests and the benchmark's star series run.
#include <string>

#include "vecsym/geometry.h"

namespace vecsym::testing {

/// How a star is drawn.
enum class StarDrawing {
  kOnePath,  ///< one closed path through the n corners
  kEdges,    ///< n paths, one straight edge each
  kClones,   ///< one spike in <defs> and n <use> clones turned about the centre (as Inkscape's
             ///< Transform dialog or Tiled Clones make them)
};

/// A regular star polygon {n/k} (k = 1: the polygon) about `c`, radius r, first corner at angle
/// `turn`.
std::string star_svg(int n, int k, Point c, double r, double turn, StarDrawing drawing);

/// The step of the spikiest star {n/k}: n/2 rounded down to the nearest k coprime with n (1 for
/// n = 6, where no star with 2 ≤ k ≤ n/2 is one closed path).
int spikiest_step(int n);

}  // namespace vecsym::testing
