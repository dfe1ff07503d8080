#include "svg_values.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace vecsym::svg {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Sign of the decimal exponent of the number in `token` (already known to be out of range):
/// true when it is too large, false when too small. Looks at where the first non-zero digit is
/// relative to the decimal point, plus the written exponent.
bool overflows(std::string_view token) {
  std::size_t i = 0;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
  long long magnitude = 0;  // decimal position of the first significant digit
  bool seen_point = false, seen_significant = false;
  long long integer_digits = 0, leading_fraction_zeros = 0;
  for (; i < token.size() && token[i] != 'e' && token[i] != 'E'; ++i) {
    if (token[i] == '.') {
      seen_point = true;
      continue;
    }
    if (!seen_point) {
      if (seen_significant || token[i] != '0') {
        seen_significant = true;
        ++integer_digits;
      }
    } else if (!seen_significant) {
      if (token[i] == '0') {
        ++leading_fraction_zeros;
      } else {
        seen_significant = true;
      }
    }
  }
  magnitude = integer_digits > 0 ? integer_digits : -leading_fraction_zeros;
  long long exponent = 0;
  if (i < token.size()) {
    ++i;
    bool negative = false;
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) negative = token[i++] == '-';
    for (; i < token.size(); ++i) {
      if (exponent < (1LL << 40)) exponent = exponent * 10 + (token[i] - '0');
    }
    if (negative) exponent = -exponent;
  }
  return magnitude + exponent > 0;
}

}  // namespace

void skip_wsp(std::string_view text, std::size_t& pos) {
  while (pos < text.size() && is_wsp(text[pos])) ++pos;
}

bool skip_comma_wsp(std::string_view text, std::size_t& pos) {
  skip_wsp(text, pos);
  bool comma = false;
  if (pos < text.size() && text[pos] == ',') {
    comma = true;
    ++pos;
    skip_wsp(text, pos);
  }
  return comma;
}

bool scan_number(std::string_view text, std::size_t& pos, double& value) {
  std::size_t i = pos;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < text.size() && is_digit(text[i])) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    std::size_t j = i + 1, fraction = 0;
    while (j < text.size() && is_digit(text[j])) ++j, ++fraction;
    if (fraction > 0 || digits > 0) {
      digits += fraction;
      i = j;
    }
  }
  if (digits == 0) return false;
  // An exponent only counts when digits follow it ("1e" is the number 1 followed by "e").
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
    if (j < text.size() && is_digit(text[j])) {
      while (j < text.size() && is_digit(text[j])) ++j;
      i = j;
    }
  }
  std::string_view token = text.substr(pos, i - pos);
  // from_chars does not accept a leading '+'.
  std::string_view parse = token.front() == '+' ? token.substr(1) : token;
  double result = 0.0;
  auto [end, error] = std::from_chars(parse.data(), parse.data() + parse.size(), result);
  if (error == std::errc::result_out_of_range) {
    const bool negative = token.front() == '-';
    result = overflows(token) ? std::numeric_limits<double>::infinity() : 0.0;
    if (negative) result = -result;
  } else if (error != std::errc() || end != parse.data() + parse.size()) {
    return false;
  }
  value = result;
  pos = i;
  return true;
}

bool parse_number_list(std::string_view text, std::vector<double>& out) {
  std::size_t pos = 0;
  skip_wsp(text, pos);
  bool need_number = false;  // after a comma another number must follow
  while (pos < text.size()) {
    double v = 0.0;
    if (!scan_number(text, pos, v)) return false;
    out.push_back(v);
    need_number = skip_comma_wsp(text, pos);
  }
  return !need_number;
}

std::optional<double> parse_length(std::string_view text, Axis axis, const ViewportSize& viewport) {
  std::size_t pos = 0;
  skip_wsp(text, pos);
  double v = 0.0;
  if (!scan_number(text, pos, v)) return std::nullopt;
  std::size_t end = text.size();
  while (end > pos && is_wsp(text[end - 1])) --end;
  std::string_view unit = text.substr(pos, end - pos);
  // CSS absolute units at 96 user units per inch (CSS 2.1 §4.3.2, as Inkscape uses).
  double factor = 1.0;
  if (unit.empty() || unit == "px") {
    factor = 1.0;
  } else if (unit == "in") {
    factor = 96.0;
  } else if (unit == "cm") {
    factor = 96.0 / 2.54;
  } else if (unit == "mm") {
    factor = 96.0 / 25.4;
  } else if (unit == "pt") {
    factor = 96.0 / 72.0;
  } else if (unit == "pc") {
    factor = 16.0;
  } else if (unit == "em") {
    factor = 16.0;  // the initial font size; styles are not cascaded here
  } else if (unit == "ex") {
    factor = 8.0;
  } else if (unit == "%") {
    switch (axis) {
      case Axis::kX: factor = viewport.width_ / 100.0; break;
      case Axis::kY: factor = viewport.height_ / 100.0; break;
      case Axis::kDiagonal:
        // SVG 1.1 §7.10: sqrt((w² + h²) / 2).
        factor = std::sqrt((viewport.width_ * viewport.width_ + viewport.height_ * viewport.height_) / 2.0) /
                 100.0;
        break;
    }
  } else {
    return std::nullopt;
  }
  // Non-finite results are returned as they are: the caller counts such geometry as non-finite.
  return v * factor;
}

}  // namespace vecsym::svg
