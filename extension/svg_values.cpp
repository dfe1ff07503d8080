// Attribute value text (svg_values.h).
#include "svg_values.h"

#include <cmath>
#include <cstdio>

#include <2geom/pathvector.h>

#include "vecsym/path_writer.h"

namespace vecsym {

std::string format_number(double value) {
  if (!std::isfinite(value)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", value);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string format_point(Point p) { return format_number(p[0]) + " " + format_number(p[1]); }

std::string format_matrix(const Affine& m) {
  std::string s = "matrix(";
  for (int i = 0; i < 6; ++i) s += (i ? "," : "") + format_number(m[i]);
  return s + ")";
}

std::string format_path(const Geom::Path& path) {
  return write_path_data(Geom::PathVector(path), 6, false);
}

std::string join(const std::vector<std::string>& words, const char* separator) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s += separator;
    s += w;
  }
  return s;
}

}  // namespace vecsym
