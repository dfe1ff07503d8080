/// viewBox and preserveAspectRatio (SVG 1.1 §7.7 "The viewBox attribute", §7.8
/// "The preserveAspectRatio attribute").
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "svg_values.h"
#include "svg_viewport.h"

namespace vecsym::svg {

std::optional<std::array<double, 4>> parse_viewbox(std::string_view text) {
  std::vector<double> v;
  if (!parse_number_list(text, v) || v.size() != 4) return std::nullopt;
  for (double x : v)
    if (!std::isfinite(x)) return std::nullopt;
  if (!(v[2] > 0) || !(v[3] > 0)) return std::nullopt;
  return std::array<double, 4>{v[0], v[1], v[2], v[3]};
}

Affine viewbox_transform(const std::array<double, 4>& viewbox, std::string_view preserve_aspect_ratio,
                         double x, double y, double width, double height) {
  // Tokens: [defer] <align> [meet | slice]
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (true) {
    skip_wsp(preserve_aspect_ratio, pos);
    if (pos >= preserve_aspect_ratio.size()) break;
    const std::size_t start = pos;
    while (pos < preserve_aspect_ratio.size() && !is_wsp(preserve_aspect_ratio[pos])) ++pos;
    tokens.push_back(preserve_aspect_ratio.substr(start, pos - start));
  }
  if (!tokens.empty() && tokens.front() == "defer") tokens.erase(tokens.begin());
  std::string_view align = "xMidYMid";
  bool slice = false;
  static constexpr std::array<std::string_view, 10> kAligns = {
      "none", "xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid",
      "xMidYMid", "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
  const bool valid = !tokens.empty() && tokens.size() <= 2 &&
                     std::find(kAligns.begin(), kAligns.end(), tokens[0]) != kAligns.end() &&
                     (tokens.size() == 1 || tokens[1] == "meet" || tokens[1] == "slice");
  if (valid) {
    align = tokens[0];
    slice = tokens.size() == 2 && tokens[1] == "slice";
  }
  const double sx = width / viewbox[2], sy = height / viewbox[3];
  if (align == "none") {
    return Affine(sx, 0, 0, sy, x - viewbox[0] * sx, y - viewbox[1] * sy);
  }
  const double s = slice ? std::max(sx, sy) : std::min(sx, sy);
  double tx = x - viewbox[0] * s, ty = y - viewbox[1] * s;
  const double free_x = width - viewbox[2] * s, free_y = height - viewbox[3] * s;
  if (align.substr(0, 4) == "xMid") tx += free_x / 2;
  if (align.substr(0, 4) == "xMax") tx += free_x;
  if (align.substr(4) == "YMid") ty += free_y / 2;
  if (align.substr(4) == "YMax") ty += free_y;
  return Affine(s, 0, 0, s, tx, ty);
}

}  // namespace vecsym::svg
