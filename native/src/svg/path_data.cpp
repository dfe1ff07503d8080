/// Path data with SVG's error rule (SVG 1.1 §8.3.9 grammar, §F.2 error processing) on top of
/// lib2geom's SVGPathParser. lib2geom keeps the last segment back until the next one arrives, so on
/// an error it loses that segment; this file finds where the error is and re-parses the complete
/// commands before it, so the result is what SVG renderers draw.
#include <2geom/elliptical-arc.h>
#include <2geom/path-sink.h>
#include <2geom/svg-path-parser.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "svg_path_data.h"
#include "svg_values.h"

namespace vecsym::svg {

namespace {

/// Number of parameters one repetition of a path command takes; -1 for a non-command.
int parameter_count(char c) {
  switch (c) {
    case 'M': case 'm': case 'L': case 'l': case 'T': case 't': return 2;
    case 'H': case 'h': case 'V': case 'v': return 1;
    case 'C': case 'c': return 6;
    case 'S': case 's': case 'Q': case 'q': return 4;
    case 'A': case 'a': return 7;
    case 'Z': case 'z': return 0;
    default: return -1;
  }
}

/// Parse the whole string; returns false on a parse error (what was flushed stays in `out`).
bool parse_all(std::string_view d, Geom::PathVector& out) {
  Geom::PathBuilder builder(out);
  // Stitching: with NaN coordinates (inf - inf) consecutive curves do not meet, and without it
  // lib2geom throws from inside Path::append and leaks the curve. The NaN geometry is dropped later.
  builder.setStitching(true);
  Geom::SVGPathParser parser(builder);
  parser.setZSnapThreshold(Geom::EPSILON);  // as Inkscape's sp_svg_read_pathv
  try {
    parser.parse(d.data(), static_cast<int>(d.size()));
    return true;
  } catch (const std::exception&) {  // SVGPathParseError; any other lib2geom error alike
    builder.flush();
    return false;
  }
}

/// Offset of the character at which lib2geom's parser fails (d.size() when it fails only at the end).
std::size_t error_offset(std::string_view d) {
  Geom::PathBuilder builder;
  builder.setStitching(true);
  Geom::SVGPathParser parser(builder);
  std::size_t i = 0;
  try {
    for (; i < d.size(); ++i) parser.feed(d.data() + i, 1);
    parser.finish();
  } catch (const std::exception&) {
  }
  return i;
}

/// End of the last complete command (every parameter group filled) in `prefix`, which lib2geom
/// has accepted so far; 0 when there is none.
std::size_t complete_prefix(std::string_view prefix) {
  std::size_t pos = 0, complete = 0;
  int needed = -1, have = 0;
  char command = 0;
  while (true) {
    skip_comma_wsp(prefix, pos);
    if (pos >= prefix.size()) break;
    const char c = prefix[pos];
    const int count = parameter_count(c);
    if (count >= 0) {
      if (have != 0) break;
      command = c;
      needed = count;
      ++pos;
      if (count == 0) complete = pos;
      continue;
    }
    if (needed <= 0) break;
    const bool flag = (command == 'A' || command == 'a') && (have == 3 || have == 4);
    if (flag) {
      if (c != '0' && c != '1') break;
      ++pos;
    } else {
      double v = 0.0;
      if (!scan_number(prefix, pos, v)) break;
    }
    if (++have == needed) {
      have = 0;
      complete = pos;
    }
  }
  return complete;
}

/// Zero-radius arcs are straight lines (SVG 1.1 §F.6.2); lib2geom keeps them as flat arcs.
void straighten_degenerate_arcs(Geom::PathVector& paths) {
  for (Geom::Path& path : paths) {
    bool any = false;
    for (const Geom::Curve& curve : path) {
      const auto* arc = dynamic_cast<const Geom::EllipticalArc*>(&curve);
      if (arc && arc->isChord()) any = true;
    }
    if (!any) continue;
    Geom::Path fixed(path.initialPoint());
    for (const Geom::Curve& curve : path) {
      const auto* arc = dynamic_cast<const Geom::EllipticalArc*>(&curve);
      if (arc && arc->isChord()) {
        fixed.appendNew<Geom::LineSegment>(arc->finalPoint());
      } else {
        fixed.append(curve);
      }
    }
    fixed.close(path.closed());
    path = fixed;
  }
}

/// Numbers too large for a double. lib2geom turns them into infinities, and inf - inf (a relative
/// command after one) into NaN, on which it leaks memory. So each such number is replaced by 0
/// before parsing, and the subpaths that held one are returned as a single point at infinity
/// (non-finite, so the scene drops and counts them). Subpaths are numbered as lib2geom numbers
/// them: a moveto starts one, and so does a drawing command right after a closepath.
struct Overflow {
  std::string cleaned;
  std::vector<std::size_t> subpaths;
};

std::optional<Overflow> find_overflow(std::string_view d) {
  // Cheap test first: overflow needs an exponent or a run of more than 300 digits.
  bool possible = d.find_first_of("eE") != std::string_view::npos;
  for (std::size_t i = 0, run = 0; i < d.size() && !possible; ++i) {
    run = (d[i] >= '0' && d[i] <= '9') ? run + 1 : 0;
    possible = run > 300;
  }
  if (!possible) return std::nullopt;
  Overflow result;
  result.cleaned.reserve(d.size());
  std::size_t pos = 0;
  long long subpath = -1;
  bool after_close = false;
  while (pos < d.size()) {
    const char c = d[pos];
    const int count = parameter_count(c);
    if (count >= 0) {
      if (c == 'M' || c == 'm') {
        ++subpath;
        after_close = false;
      } else if (c == 'Z' || c == 'z') {
        after_close = true;
      } else if (after_close) {
        ++subpath;
        after_close = false;
      }
      result.cleaned.push_back(c);
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    double v = 0.0;
    if (scan_number(d, pos, v)) {
      if (std::isinf(v)) {
        result.cleaned.push_back('0');
        const auto index = static_cast<std::size_t>(std::max(subpath, 0LL));
        if (result.subpaths.empty() || result.subpaths.back() != index) result.subpaths.push_back(index);
      } else {
        result.cleaned.append(d.substr(start, pos - start));
      }
      continue;
    }
    result.cleaned.push_back(c);
    ++pos;
  }
  if (result.subpaths.empty()) return std::nullopt;
  return result;
}

Geom::PathVector parse_checked(std::string_view d, bool* bad_data) {
  Geom::PathVector result;
  const bool ok = parse_all(d, result);
  if (bad_data) *bad_data = !ok;
  if (!ok) {
    const std::size_t end = complete_prefix(d.substr(0, error_offset(d)));
    Geom::PathVector recovered;
    if (parse_all(d.substr(0, end), recovered)) result = std::move(recovered);
  }
  straighten_degenerate_arcs(result);
  return result;
}

}  // namespace

Geom::PathVector parse_path_data(std::string_view d, bool* bad_data) {
  const auto overflow = find_overflow(d);
  if (!overflow) return parse_checked(d, bad_data);
  Geom::PathVector result = parse_checked(overflow->cleaned, bad_data);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t index : overflow->subpaths)
    if (index < result.size()) result[index] = Geom::Path(Geom::Point(inf, inf));
  return result;
}

}  // namespace vecsym::svg
