#pragma once
/// Colour parameters as Inkscape passes them: a decimal RGBA integer (what an `.inx`
/// `type="color"` parameter sends, e.g. 4278190335 for opaque red; older Inkscape sends it
/// signed) or `#rrggbbaa` / `#rrggbb` as a person types them.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vecsym {

/// 0xRRGGBBAA.
using Rgba = std::uint32_t;

/// Parse a colour parameter; nullopt when it is neither form.
std::optional<Rgba> parse_colour(std::string_view text);

/// `#rrggbb` for a style property (the alpha goes into a separate opacity property).
std::string css_colour(Rgba colour);

/// Alpha in [0, 1].
double colour_alpha(Rgba colour);

/// `#rrggbbaa`, the form `--help` shows defaults in.
std::string colour_text(Rgba colour);

}  // namespace vecsym
