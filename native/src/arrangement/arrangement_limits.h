#pragma once
/// Building blocks of the arrangement stage past the paper's limits (§4.5 future work, §6),
/// private to native/src and the tests: offset paths (the paper's T shapes) and glide phantoms.
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "arrangement_detail.h"

namespace vecsym::arrangement_detail {

/// The orthonormal linear part of element e's frame (prototype → element, scale divided out).
/// In a symmetric class an orientation-reversing frame is replaced by its other, rotation-only
/// frame, so that congruent elements have comparable frames.
Eigen::Matrix2d unit_frame(const Elements& elements, const ElementClass& element_class, std::size_t e);

/// §6 "T shapes": elements follow a path whose points lie at a fixed offset from their centroids,
/// turning with the path (the offset is constant in the element's frame). Consecutive elements i,
/// j turned by φ satisfy, in prototype units and their middle frame R_m,
///     R_mᵀ (C_j − C_i) / s = g − 2 sin(φ/2) · J·d
/// (g the chord of the path, J the quarter turn, d the offset): a line in 2 sin(φ/2), fitted
/// robustly over each element's two nearest neighbours. The offset d (prototype coordinates)
/// when the turns vary enough to fix it and it is at least min_path_offset_ of the prototype's
/// bounding-box diagonal; nullopt otherwise (straight rows and rings are found without it).
std::optional<Point> path_offset(const Elements& elements, const ElementClass& element_class,
                                 const ArrangementOptions& options);

/// The item of element e at its point on the path: centroid + s·R·d.
Item offset_item(const Elements& elements, const ElementClass& element_class, std::size_t e, Point offset);

/// Glide reflection (§4.5 future work): consecutive elements of one class that are flipped
/// against each other, by an orientation-reversing map with a glide along its axis (not a mirror
/// pair: it is no involution), or by a turn larger than any path turn (max_turn_deg_: a motif
/// whose mirror image is close to a turned copy gets rotated frames) and among each other's two
/// nearest neighbours. Elements that are each other's flipped partners form alternating sequences; a phantom sits at the
/// midpoint of every other consecutive pair (on the glide axis), size = mean element size, so
/// that the phantoms are evenly spaced where the path bends. `skip[e]`: elements already taken.
/// In a symmetric class only turns between rotation frames count (its mirrored frames are arbitrary).
std::vector<Item> glide_phantoms(const Elements& elements, const ElementClass& element_class,
                                 const std::vector<bool>& skip, const ArrangementOptions& options);

/// A chain of glide phantoms is a glide arrangement when its pairs follow it (mean |cos| between
/// a pair's chord and the chain direction above cos 60°), unlike §4.5's pairs across the path.
bool glide_chain(const std::vector<Item>& phantoms, const Chain& chain, const Elements& elements);

/// The arrangement of a glide chain: path through the phantoms (the glide axis), both elements of
/// each phantom in order along it, a quarter of the phantom step before and after it; spacing the
/// distance between consecutive elements along the path (half the glide's period).
Arrangement build_glide_arrangement(const std::vector<Item>& units, bool closed, const Elements& elements,
                                    const ArrangementOptions& options);

}  // namespace vecsym::arrangement_detail
