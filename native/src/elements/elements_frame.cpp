// Frames of elements relative to their class prototype (paper §4.4).
#include "transform_fit.h"
#include "vecsym/elements.h"

namespace vecsym {

Frame frame_from_affine(const Affine& from_prototype) {
  Frame f;
  f.mirrored_ = is_mirrored(from_prototype);
  f.scale_ = similarity_scale(from_prototype);
  f.angle_deg_ = rotation_angle(from_prototype) / kDegree;
  return f;
}

}  // namespace vecsym
