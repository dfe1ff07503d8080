#pragma once
/// Classes and frames from element correspondences (find_elements, paper §4.4). Private to
/// native/src.
#include <cstddef>
#include <vector>

#include "vecsym/elements.h"

namespace vecsym {

/// A correspondence between two elements: `t_` carries element a_ onto element b_.
struct Correspondence {
  std::size_t a_, b_;
  Affine t_;
};

/// Classes by union-find over `ranked` (best first), and each element's from_prototype_ and
/// frame_ composed along the spanning forest from its class's prototype (the element of smallest
/// index) outwards. Elements whose composed scale is off the prototype's by more than
/// `scaled_class` take their scale from the ratio of curve lengths (§4.6 "size of the elements").
void build_classes(Elements& out, const std::vector<Correspondence>& ranked, double scaled_class);

}  // namespace vecsym
