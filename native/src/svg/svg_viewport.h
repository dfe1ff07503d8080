#pragma once
/// Viewports: `viewBox` and `preserveAspectRatio` (SVG 1.1 §7.7–7.8), used for nested `<svg>`
/// and for `<symbol>` drawn through `<use>` (SVG 1.1 §5.6, §5.7).
#include <array>
#include <optional>
#include <string_view>

#include "vecsym/geometry.h"

namespace vecsym::svg {

/// `viewBox="x y w h"`; nullopt when missing, malformed or with a non-positive/non-finite size
/// (SVG 1.1 §7.7: such a viewBox is an error or disables rendering; here it is ignored).
std::optional<std::array<double, 4>> parse_viewbox(std::string_view text);

/// The map from a viewBox to the viewport rectangle (x, y, width, height), honouring
/// `preserveAspectRatio` (SVG 1.1 §7.8; default "xMidYMid meet"; an unreadable value is the default).
Affine viewbox_transform(const std::array<double, 4>& viewbox, std::string_view preserve_aspect_ratio,
                         double x, double y, double width, double height);

}  // namespace vecsym::svg
