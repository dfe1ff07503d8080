// Frames of elements relative to their class prototype (paper §4.4).
#include <cmath>

#include "vecsym/elements.h"

namespace vecsym {

Frame frame_from_affine(const Affine& m) {
  // x' = m[0] x + m[2] y + m[4], y' = m[1] x + m[3] y + m[5]. R(a)·S(s)·[mirror] has first column
  // s (cos a, sin a) with or without the mirror (the mirror flips the second column only).
  Frame f;
  f.mirrored_ = m.det() < 0;
  f.scale_ = std::sqrt(std::abs(m.det()));
  f.angle_deg_ = std::atan2(m[1], m[0]) / kDegree;
  return f;
}

}  // namespace vecsym
