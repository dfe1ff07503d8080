// Colour parameters (colour.h).
#include "colour.h"

#include <cctype>
#include <charconv>
#include <cstdio>

namespace vecsym {

std::optional<Rgba> parse_colour(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text.front() == '#') {
    std::string_view hex = text.substr(1);
    if (hex.size() != 6 && hex.size() != 8) return std::nullopt;
    std::uint32_t value = 0;
    auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), value, 16);
    if (ec != std::errc() || end != hex.data() + hex.size()) return std::nullopt;
    return hex.size() == 6 ? (value << 8) | 0xffu : value;
  }
  // Decimal: Inkscape 1.x sends an unsigned 32-bit integer, 0.92 a signed one.
  long long value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 10);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  if (value < -2147483648LL || value > 4294967295LL) return std::nullopt;
  return static_cast<Rgba>(static_cast<std::uint32_t>(value));
}

std::string css_colour(Rgba colour) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%06x", static_cast<unsigned>(colour >> 8));
  return buffer;
}

double colour_alpha(Rgba colour) { return static_cast<double>(colour & 0xffu) / 255.0; }

std::string colour_text(Rgba colour) {
  char buffer[10];
  std::snprintf(buffer, sizeof buffer, "#%08x", static_cast<unsigned>(colour));
  return buffer;
}

}  // namespace vecsym
