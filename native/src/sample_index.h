#pragma once
/// Nearest-sample queries over all samples (Boost.Geometry rtree), for verifying that a
/// transform maps a sample onto the art (patch growing, paper §4.3 after Mitra et al. 2006).
#include <cstdint>
#include <utility>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "vecsym/geometry.h"
#include "vecsym/sampling.h"

namespace vecsym {

class SampleIndex {
 public:
  explicit SampleIndex(const Samples& samples);

  /// Does `t` map sample i onto the art? True when the curve through a nearby sample (its
  /// Hermite interpolant, Samples::point_along) passes within `tol` of t(p_i) and that sample's
  /// tangent line agrees with the mapped one (within 30°; corners exempt). `hit` is that sample
  /// (of the few nearest, the one whose curve passes closest; ties to the nearer sample, then by
  /// index) and `foot` the closest point to t(p_i) on the curve.
  bool maps_onto(std::size_t i, const Affine& t, double tol, std::uint32_t& hit, Point& foot) const;

 private:
  using BPoint = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
  using Value = std::pair<BPoint, std::uint32_t>;
  const Samples& s_;
  boost::geometry::index::rtree<Value, boost::geometry::index::rstar<16>> tree_;
};

}  // namespace vecsym
