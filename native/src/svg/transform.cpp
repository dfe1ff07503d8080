/// The SVG `transform` attribute (SVG 1.1 §7.6 "The transform attribute", grammar in §7.6).
#include <cmath>
#include <string_view>
#include <vector>

#include "svg_values.h"
#include "vecsym/scene.h"

namespace vecsym {

namespace {

/// One transform function by name and arguments (SVG 1.1 §7.6), or nullopt when the argument
/// count is wrong. Affine(a b c d e f) is SVG's matrix(a b c d e f): lib2geom maps row vectors,
/// p' = p * M.
std::optional<Affine> transform_function(std::string_view name, const std::vector<double>& a) {
  const std::size_t n = a.size();
  if (name == "matrix") {
    if (n != 6) return std::nullopt;
    return Affine(a[0], a[1], a[2], a[3], a[4], a[5]);
  }
  if (name == "translate") {
    if (n == 1) return Affine(1, 0, 0, 1, a[0], 0);
    if (n == 2) return Affine(1, 0, 0, 1, a[0], a[1]);
    return std::nullopt;
  }
  if (name == "scale") {
    if (n == 1) return Affine(a[0], 0, 0, a[0], 0, 0);
    if (n == 2) return Affine(a[0], 0, 0, a[1], 0, 0);
    return std::nullopt;
  }
  if (name == "rotate") {
    if (n != 1 && n != 3) return std::nullopt;
    const double angle = a[0] * kDegree;
    const double c = std::cos(angle), s = std::sin(angle);
    const Affine rotation(c, s, -s, c, 0, 0);
    if (n == 1) return rotation;
    // rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(-cx, -cy)
    return Affine(1, 0, 0, 1, -a[1], -a[2]) * rotation * Affine(1, 0, 0, 1, a[1], a[2]);
  }
  if (name == "skewX") {
    if (n != 1) return std::nullopt;
    return Affine(1, 0, std::tan(a[0] * kDegree), 1, 0, 0);
  }
  if (name == "skewY") {
    if (n != 1) return std::nullopt;
    return Affine(1, std::tan(a[0] * kDegree), 0, 1, 0, 0);
  }
  return std::nullopt;
}

bool is_name_char(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

std::optional<Affine> parse_transform(std::string_view text) {
  using svg::skip_comma_wsp;
  using svg::skip_wsp;
  Affine result = Affine::identity();
  std::size_t pos = 0;
  skip_wsp(text, pos);
  std::vector<double> args;
  bool need_item = false;  // a comma between items must be followed by another item
  while (pos < text.size()) {
    const std::size_t name_start = pos;
    while (pos < text.size() && is_name_char(text[pos])) ++pos;
    const std::string_view name = text.substr(name_start, pos - name_start);
    skip_wsp(text, pos);
    if (name.empty() || pos >= text.size() || text[pos] != '(') return std::nullopt;
    ++pos;
    skip_wsp(text, pos);
    args.clear();
    while (pos < text.size() && text[pos] != ')') {
      double v = 0.0;
      if (!svg::scan_number(text, pos, v)) return std::nullopt;
      args.push_back(v);
      const bool comma = skip_comma_wsp(text, pos);
      if (comma && pos < text.size() && text[pos] == ')') return std::nullopt;
    }
    if (pos >= text.size()) return std::nullopt;  // no closing parenthesis
    ++pos;
    const auto item = transform_function(name, args);
    if (!item) return std::nullopt;
    // The list applies right to left: "A B" maps p to A(B(p)), i.e. p * B * A in row vectors.
    result = *item * result;
    need_item = skip_comma_wsp(text, pos);
  }
  if (need_item) return std::nullopt;
  return result;
}

}  // namespace vecsym
