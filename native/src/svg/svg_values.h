#pragma once
/// Scanning of SVG attribute values shared by the scene stage: numbers, number lists,
/// lengths with units (SVG 1.1 §4.2 "Basic data types", SVG 2 §4.3). Private to native/src.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace vecsym::svg {

/// SVG whitespace (SVG 1.1 §8.3.9 "wsp": space, tab, CR, LF).
inline bool is_wsp(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }

/// Skip whitespace from `pos`.
void skip_wsp(std::string_view text, std::size_t& pos);
/// Skip "comma-wsp" (SVG 1.1 §8.3.9: wsp* comma? wsp*). Returns true when a comma was skipped.
bool skip_comma_wsp(std::string_view text, std::size_t& pos);

/// Read one SVG number (sign? (digits ('.' digits?)? | '.' digits) exponent?) at `pos`.
/// On success advances `pos`. Values too large for a double become ±infinity (so that the
/// caller can count them as non-finite), values too small become ±0. Never reads "nan"/"inf".
bool scan_number(std::string_view text, std::size_t& pos, double& value);

/// Parse a list of numbers separated by comma-wsp (points, viewBox). Numbers before a syntax
/// error are kept in `out`; returns false when there was an error.
bool parse_number_list(std::string_view text, std::vector<double>& out);

/// Size of the nearest viewport, in user units: what SVG percentages refer to (SVG 1.1 §7.10).
struct ViewportSize {
  double width_ = 100.0;
  double height_ = 100.0;
};

/// Which viewport dimension a percentage refers to (SVG 1.1 §7.10 "Units").
enum class Axis { kX, kY, kDiagonal };

/// Parse an SVG length ("12", "3.5mm", "50%", "1e2px") to user units at 96 dpi, as Inkscape
/// does. nullopt for syntax errors and unknown units; huge values come back as ±infinity.
std::optional<double> parse_length(std::string_view text, Axis axis, const ViewportSize& viewport);

}  // namespace vecsym::svg
