#pragma once
/// Boost.Geometry's rtree vocabulary, shared by every stage that makes spatial queries
/// (docs/design "Spatial queries and dependencies").
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace vecsym {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

}  // namespace vecsym
