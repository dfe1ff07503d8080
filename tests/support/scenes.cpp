// Generated test scenes with ground truth (see scenes.h).
#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include <2geom/elliptical-arc.h>
#include <2geom/svg-path-parser.h>
#include <2geom/svg-path-writer.h>
#include <2geom/transforms.h>


namespace vecsym::testing {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << (std::abs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

std::string matrix_attr(const Affine& a) {
  return "matrix(" + fmt(a[0]) + "," + fmt(a[1]) + "," + fmt(a[2]) + "," + fmt(a[3]) + "," + fmt(a[4]) +
         "," + fmt(a[5]) + ")";
}

std::string path_data(const Geom::PathVector& pv) { return Geom::write_svg_path(pv, 10); }

Geom::PathVector jittered(const Geom::PathVector& pv, double amount, Rng& rng) {
  if (amount <= 0) return pv;
  Geom::PathVector out;
  for (const Geom::Path& p : pv) {
    Geom::Path q(p.initialPoint());
    for (const Geom::Curve& c : p) {
      auto* bez = dynamic_cast<const Geom::BezierCurve*>(&c);
      if (!bez) { q.append(c); continue; }
      std::vector<Point> pts = bez->controlPoints();
      for (std::size_t k = 1; k + 1 < pts.size(); ++k)
        pts[k] += Point(rng.uniform(-amount, amount), rng.uniform(-amount, amount));
      pts.front() = q.finalPoint();
      if (pts.size() == 4) q.appendNew<Geom::CubicBezier>(pts[1], pts[2], pts[3]);
      else if (pts.size() == 3) q.appendNew<Geom::QuadraticBezier>(pts[1], pts[2]);
      else q.appendNew<Geom::LineSegment>(pts.back());
    }
    q.close(p.closed());
    out.push_back(q);
  }
  return out;
}

/// A subpath that is a circle made of arcs as `<circle cx=… cy=… r=…`, a single straight segment as
/// `<line x1=… …`; empty for anything else.
std::string circle_or_line(const Geom::Path& sub) {
  if (!sub.closed() && sub.size() == 1 && sub[0].isLineSegment()) {
    const Point a = sub.initialPoint(), b = sub.finalPoint();
    return "<line x1=\"" + fmt(a.x()) + "\" y1=\"" + fmt(a.y()) + "\" x2=\"" + fmt(b.x()) + "\" y2=\"" + fmt(b.y()) + "\"";
  }
  if (!sub.closed() || sub.empty()) return "";
  for (const Geom::Curve& c : sub) {
    const auto* arc = dynamic_cast<const Geom::EllipticalArc*>(&c);
    if (!arc && !c.isDegenerate()) return "";
    if (arc && std::abs(arc->ray(Geom::X) - arc->ray(Geom::Y)) > 1e-9 * arc->ray(Geom::X)) return "";
  }
  const Geom::OptRect box = sub.boundsExact();
  if (!box) return "";
  return "<circle cx=\"" + fmt(box->midpoint().x()) + "\" cy=\"" + fmt(box->midpoint().y()) + "\" r=\"" +
         fmt(0.5 * box->width()) + "\"";
}

}  // namespace

Motif motif(const std::string& name) {
  static const std::map<std::string, std::pair<const char*, int>> kData = {
      // name -> (path data in a unit frame, flags: 1 self-symmetric, 2 straight)
      {"leaf", {"M 0 0 C 0.2 -0.55 0.75 -0.5 1.05 0.02 C 0.75 0.1 0.35 0.14 0 0 Z "
                "M 0.1 0.0 C 0.35 -0.12 0.6 -0.12 0.9 -0.02", 0}},
      {"hook", {"M -0.4 0.5 C -0.5 -0.2 0.1 -0.7 0.5 -0.45 C 0.8 -0.25 0.55 0.15 0.25 0.0 "
                "C 0.1 -0.08 0.15 -0.25 0.3 -0.25", 0}},
      {"drop", {"M 0 -0.7 C 0.45 -0.25 0.62 0.2 0.35 0.52 C 0.12 0.78 -0.3 0.7 -0.38 0.42 "
                "C -0.48 0.05 -0.25 -0.35 0 -0.7 Z", 0}},
      {"paisley", {"M -0.5 0.3 C -0.2 -0.5 0.6 -0.6 0.62 0.0 C 0.64 0.45 0.1 0.55 -0.08 0.25 "
                   "C -0.2 0.05 0.05 -0.1 0.2 0.05 M -0.25 0.15 C -0.1 -0.15 0.2 -0.3 0.4 -0.1", 0}},
      {"wave", {"M -0.6 0.1 C -0.4 -0.5 -0.1 -0.5 0.0 0.0 C 0.1 0.35 0.35 0.45 0.6 0.05 "
                "C 0.55 0.35 0.3 0.6 0.05 0.45", 0}},
      {"fern", {"M -0.6 0.1 C -0.2 -0.25 0.25 -0.1 0.65 -0.45 M -0.35 -0.05 C -0.45 -0.4 -0.2 -0.6 0.05 -0.7 "
                "M 0.05 -0.16 C 0.1 0.15 0.3 0.35 0.55 0.4", 0}},
      {"heart", {"M 0 0.45 C -0.25 0.1 -0.75 -0.05 -0.72 -0.42 C -0.69 -0.75 -0.2 -0.8 0 -0.45 "
                 "C 0.2 -0.8 0.69 -0.75 0.72 -0.42 C 0.75 -0.05 0.25 0.1 0 0.45 Z", 1}},
      {"star", {"M 0 -0.6 L 0.14 -0.19 L 0.57 -0.19 L 0.23 0.07 L 0.35 0.49 L 0 0.24 L -0.35 0.49 "
                "L -0.23 0.07 L -0.57 -0.19 L -0.14 -0.19 Z", 3}},
      {"arrow", {"M -0.6 -0.12 L 0.15 -0.12 L 0.15 -0.35 L 0.6 0.0 L 0.15 0.35 L 0.15 0.12 L -0.6 0.12 Z", 3}},
      {"chevron", {"M -0.5 -0.5 L 0.1 0.0 L -0.5 0.5 L -0.25 0.5 L 0.35 0.0 L -0.25 -0.5 Z", 3}},
      {"tee", {"M -0.5 -0.6 L 0.5 -0.6 L 0.5 -0.4 L 0.1 -0.4 L 0.1 0.6 L -0.1 0.6 L -0.1 -0.4 L -0.5 -0.4 Z", 3}},
      {"bolt", {"M -0.1 -0.6 L 0.35 -0.6 L 0.1 -0.1 L 0.4 -0.1 L -0.25 0.65 L -0.05 0.05 L -0.35 0.05 Z", 2}},
      // Shapes of constant curvature and straight strokes (analytic_shapes.h): a dot as arcs and
      // as Inkscape's four-Bézier circle, a dot inside a ring both ways, upright and slanted strokes.
      {"dot-arc", {"M 0.5 0 A 0.5 0.5 0 0 1 -0.5 0 A 0.5 0.5 0 0 1 0.5 0 Z", 1}},
      {"dot-bezier", {"M 0.5 0 C 0.5 0.27614 0.27614 0.5 0 0.5 C -0.27614 0.5 -0.5 0.27614 -0.5 0 "
                      "C -0.5 -0.27614 -0.27614 -0.5 0 -0.5 C 0.27614 -0.5 0.5 -0.27614 0.5 0 Z", 1}},
      {"ring-dot-arc", {"M 0.5 0 A 0.5 0.5 0 0 1 -0.5 0 A 0.5 0.5 0 0 1 0.5 0 Z "
                        "M 0.2 0 A 0.2 0.2 0 0 1 -0.2 0 A 0.2 0.2 0 0 1 0.2 0 Z", 1}},
      {"ring-dot-bezier", {"M 0.5 0 C 0.5 0.27614 0.27614 0.5 0 0.5 C -0.27614 0.5 -0.5 0.27614 -0.5 0 "
                           "C -0.5 -0.27614 -0.27614 -0.5 0 -0.5 C 0.27614 -0.5 0.5 -0.27614 0.5 0 Z "
                           "M 0.2 0 C 0.2 0.110456 0.110456 0.2 0 0.2 C -0.110456 0.2 -0.2 0.110456 -0.2 0 "
                           "C -0.2 -0.110456 -0.110456 -0.2 0 -0.2 C 0.110456 -0.2 0.2 -0.110456 0.2 0 Z", 1}},
      {"rung", {"M 0 -0.5 L 0 0.5", 3}},
      {"hatch", {"M -0.25 -0.45 L 0.25 0.45", 3}},
  };
  auto it = kData.find(name);
  if (it == kData.end()) throw std::invalid_argument("unknown motif " + name);
  Motif m;
  m.name_ = name;
  m.paths_ = Geom::parse_svg_path(it->second.first);
  m.self_symmetric_ = it->second.second & 1;
  m.straight_ = it->second.second & 2;
  return m;
}

std::vector<std::string> curved_motifs() { return {"leaf", "hook", "drop", "paisley", "wave", "fern"}; }
std::vector<std::string> straight_motifs() { return {"star", "arrow", "chevron", "tee", "bolt"}; }

Point curve_centroid(const Geom::PathVector& pv) {
  Point sum(0, 0);
  double total = 0;
  for (const Geom::Path& p : pv)
    for (const Geom::Curve& c : p) {
      const int n = 200;
      Point prev = c.pointAt(0);
      for (int k = 1; k <= n; ++k) {
        Point q = c.pointAt(double(k) / n);
        double w = Geom::distance(prev, q);
        sum += w * 0.5 * (prev + q);
        total += w;
        prev = q;
      }
    }
  return total > 0 ? sum / total : Point(0, 0);
}

std::string GeneratedScene::new_id(const char* prefix) { return std::string(prefix) + std::to_string(next_id_++); }

std::vector<int> GeneratedScene::place(const Motif& m, const std::vector<Affine>& transforms, Encoding encoding,
                                       int group, const std::string& style) {
  std::vector<int> ids;
  last_motif_ = m.name_;
  Rng rng(jitter_seed_ + next_id_ * 7919);
  const Point local_centroid = curve_centroid(m.paths_);
  std::string motif_def_id;
  if (encoding == Encoding::kUse) {
    motif_def_id = new_id("motif");
    defs_ += "<path id=\"" + motif_def_id + "\" style=\"" + style + "\" d=\"" + path_data(m.paths_) + "\"/>\n";
  }
  std::string subpaths;
  for (const Affine& t : transforms) {
    TruthElement e;
    e.transform_ = t;
    e.centroid_ = local_centroid * t;
    e.size_ = std::sqrt(std::abs(t.det()));
    e.group_ = group;
    ids.push_back(static_cast<int>(elements_.size()));
    elements_.push_back(e);
    const double amount = jitter_;  // control-point jitter in motif units
    Geom::PathVector local = jittered(m.paths_, amount, rng);
    if (reshape_) local = reshape_(local, ids.back());
    switch (encoding) {
      case Encoding::kPaths:
        body_ += "<path id=\"" + new_id("p") + "\" style=\"" + style + "\" d=\"" + path_data(local * t) + "\"/>\n";
        break;
      case Encoding::kTransformAttr:
        body_ += "<path id=\"" + new_id("p") + "\" style=\"" + style + "\" transform=\"" + matrix_attr(t) +
                 "\" d=\"" + path_data(local) + "\"/>\n";
        break;
      case Encoding::kSubpaths:
        subpaths += path_data(local * t) + " ";
        break;
      case Encoding::kUse:
        body_ += "<use id=\"" + new_id("u") + "\" href=\"#" + motif_def_id + "\" xlink:href=\"#" + motif_def_id +
                 "\" transform=\"" + matrix_attr(t) + "\"/>\n";
        break;
      case Encoding::kShapes:
        for (const Geom::Path& sub : local * t) {
          if (const std::string shape = circle_or_line(sub); !shape.empty()) {
            body_ += shape.substr(0, shape.find(' ')) + " id=\"" + new_id("s") + "\" style=\"" + style + "\"" +
                     shape.substr(shape.find(' ')) + "/>\n";
            continue;
          }
          bool straight = true;
          for (const Geom::Curve& c : sub) straight = straight && c.isLineSegment();
          if (!straight) {
            body_ += "<path id=\"" + new_id("p") + "\" style=\"" + style + "\" d=\"" + path_data(Geom::PathVector(sub)) + "\"/>\n";
            continue;
          }
          std::string points = fmt(sub.initialPoint().x()) + "," + fmt(sub.initialPoint().y());
          const std::size_t n = sub.closed() && sub.size() > 0 && Geom::are_near(sub.back().finalPoint(), sub.initialPoint())
                                    ? sub.size() - 1 : sub.size();
          for (std::size_t k = 0; k < n; ++k) points += " " + fmt(sub[k].finalPoint().x()) + "," + fmt(sub[k].finalPoint().y());
          body_ += std::string(sub.closed() ? "<polygon" : "<polyline") + " id=\"" + new_id("s") + "\" style=\"" + style +
                   "\" points=\"" + points + "\"/>\n";
        }
        break;
      case Encoding::kNestedGroups: {
        // Split t into an outer translation and an inner linear part.
        Affine inner = t;
        inner[4] = inner[5] = 0;
        Affine outer = Geom::Translate(t[4], t[5]);
        body_ += "<g id=\"" + new_id("g") + "\" transform=\"" + matrix_attr(outer) + "\"><g transform=\"" +
                 matrix_attr(inner) + "\"><path id=\"" + new_id("p") + "\" style=\"" + style + "\" d=\"" +
                 path_data(local) + "\"/></g></g>\n";
        break;
      }
    }
  }
  if (encoding == Encoding::kSubpaths && !subpaths.empty())
    body_ += "<path id=\"" + new_id("p") + "\" style=\"" + style + "\" d=\"" + subpaths + "\"/>\n";
  return ids;
}

void GeneratedScene::distractor(Rng& rng, Point where, double size) {
  // A random closed blob or open squiggle: unique, so it repeats nowhere.
  const int n = rng.integer(3, 5);
  const bool closed = rng.uniform(0, 1) < 0.5;
  std::vector<Point> pts;
  for (int k = 0; k < n; ++k) {
    double a = 2 * kPi * k / n + rng.uniform(-0.4, 0.4);
    double r = size * rng.uniform(0.3, 0.6);
    pts.push_back(where + Point(std::cos(a), std::sin(a)) * r);
  }
  Geom::Path p(pts[0]);
  const int segs = closed ? n : n - 1;
  for (int k = 0; k < segs; ++k) {
    Point a = pts[k], b = pts[(k + 1) % n];
    Point d = b - a;
    Point c1 = a + d * rng.uniform(0.2, 0.45) + Point(-d.y(), d.x()) * rng.uniform(-0.5, 0.5);
    Point c2 = a + d * rng.uniform(0.55, 0.8) + Point(-d.y(), d.x()) * rng.uniform(-0.5, 0.5);
    p.appendNew<Geom::CubicBezier>(c1, c2, b);
  }
  p.close(closed);
  add_path(Geom::PathVector(p), "fill:none;stroke:#888;stroke-width:1");
}

void GeneratedScene::add_translation(Point vector) {
  TruthSymmetry t;
  t.type_ = SymmetryType::kTranslation;
  t.vector_ = vector;
  symmetries_.push_back(t);
}

void GeneratedScene::add_rotation(Point centre, int order) {
  TruthSymmetry t;
  t.type_ = SymmetryType::kRotation;
  t.center_ = centre;
  t.order_ = order;
  symmetries_.push_back(t);
}

void GeneratedScene::add_path(const Geom::PathVector& pv, const std::string& style) {
  body_ += "<path id=\"" + new_id("x") + "\" style=\"" + style + "\" d=\"" + path_data(pv) + "\"/>\n";
}

std::string GeneratedScene::svg() const {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
                  "width=\"" + fmt(size_) + "\" height=\"" + fmt(size_) + "\" viewBox=\"0 0 " + fmt(size_) + " " +
                  fmt(size_) + "\">\n";
  if (!defs_.empty()) s += "<defs>\n" + defs_ + "</defs>\n";
  return s + body_ + "</svg>\n";
}

// --- guide curves ---

namespace {
GuideCurve from_function(const std::function<Point(double)>& f, int n = 4000) {
  GuideCurve c;
  for (int k = 0; k <= n; ++k) {
    Point p = f(double(k) / n);
    c.arclen_.push_back(c.points_.empty() ? 0.0 : c.arclen_.back() + Geom::distance(c.points_.back(), p));
    c.points_.push_back(p);
  }
  return c;
}
std::size_t segment_at(const GuideCurve& c, double s) {
  auto it = std::upper_bound(c.arclen_.begin(), c.arclen_.end(), s);
  std::size_t k = it == c.arclen_.begin() ? 1 : static_cast<std::size_t>(it - c.arclen_.begin());
  return std::clamp<std::size_t>(k, 1, c.points_.size() - 1);
}
}  // namespace

Point GuideCurve::at(double s) const {
  std::size_t k = segment_at(*this, s);
  double l0 = arclen_[k - 1], l1 = arclen_[k];
  double u = l1 > l0 ? (s - l0) / (l1 - l0) : 0.0;
  return points_[k - 1] * (1 - u) + points_[k] * u;
}

Point GuideCurve::tangent(double s) const {
  std::size_t k = segment_at(*this, s);
  return Geom::unit_vector(points_[k] - points_[k - 1]);
}

Geom::PathVector GuideCurve::as_path() const {
  Geom::Path p(points_.front());
  for (std::size_t k = 4; k < points_.size(); k += 4) p.appendNew<Geom::LineSegment>(points_[k]);
  return Geom::PathVector(p);
}

GuideCurve line_curve(Point a, Point b) {
  return from_function([=](double t) { return a * (1 - t) + b * t; }, 200);
}
GuideCurve circle_curve(Point c, double r, double a0) {
  return from_function([=](double t) { double a = a0 + 2 * kPi * t; return c + r * Point(std::cos(a), std::sin(a)); });
}
GuideCurve s_curve(Point o, double length, double amp, double angle) {
  Point u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
  return from_function([=](double t) { return o + u * (length * t) + v * (amp * std::sin(2 * kPi * t) * std::exp(-0.0 * t)); });
}
GuideCurve sine_curve(Point o, double length, double amp, double waves, double angle) {
  Point u(std::cos(angle), std::sin(angle)), v(-u.y(), u.x());
  return from_function([=](double t) { return o + u * (length * t) + v * (amp * std::sin(2 * kPi * waves * t)); });
}
GuideCurve spiral_curve(Point c, double r0, double r1, double turns) {
  return from_function([=](double t) {
    double a = 2 * kPi * turns * t, r = r0 + (r1 - r0) * t;
    return c + r * Point(std::cos(a), std::sin(a));
  });
}

std::vector<Affine> along(const GuideCurve& c, int count, double start, double spacing, double size, double offset,
                          double scale_step, bool proportional, bool mirror) {
  std::vector<Affine> out;
  double s = start, k_size = size;
  for (int k = 0; k < count; ++k) {
    Point p = c.at(s), t = c.tangent(s), n(-t.y(), t.x());
    // Motif frame: x along the tangent, y along the normal (mirrored: y flipped), offset sideways.
    Point ny = mirror ? -n : n;
    Point origin = p + n * (mirror ? -offset : offset);
    out.push_back(Affine(t.x() * k_size, t.y() * k_size, ny.x() * k_size, ny.y() * k_size, origin.x(), origin.y()));
    s += proportional ? spacing * (k_size / size) : spacing;
    k_size *= scale_step;
  }
  return out;
}

// --- scoring ---

namespace {
/// For each truth element, the detected element whose centroid is nearest (within 1%), or -1.
std::vector<long> match_elements(const GeneratedScene& truth, const Detection& d, double tol, double* worst) {
  std::vector<long> out(truth.elements_.size(), -1);
  for (std::size_t t = 0; t < truth.elements_.size(); ++t) {
    double best = tol;
    for (std::size_t e = 0; e < d.elements_.elements_.size(); ++e) {
      double dist = Geom::distance(truth.elements_[t].centroid_, d.elements_.elements_[e].centroid_);
      if (dist < best) { best = dist; out[t] = static_cast<long>(e); }
    }
    if (out[t] >= 0 && worst) *worst = std::max(*worst, best);
  }
  return out;
}
}  // namespace

ArrangementScore score_arrangements(const GeneratedScene& truth, const Detection& d) {
  ArrangementScore score;
  const double size = d.scene_.size_ > 0 ? d.scene_.size_ : truth.size_;
  double worst = 0;
  std::vector<long> to_detected = match_elements(truth, d, 0.01 * size, &worst);
  score.worst_centroid_error_ = worst / size;
  score.elements_truth_ = int(truth.elements_.size());
  score.elements_found_ = int(std::count_if(to_detected.begin(), to_detected.end(), [](long e) { return e >= 0; }));
  score.detected_ = int(d.arrangements_.size());
  std::vector<bool> used(d.arrangements_.size(), false);
  for (const TruthArrangement& ta : truth.arrangements_) {
    ++score.truth_;
    std::vector<long> want;
    for (int t : ta.elements_) want.push_back(to_detected[t]);
    for (std::size_t a = 0; a < d.arrangements_.size(); ++a) {
      const auto& got = d.arrangements_[a].elements_;
      std::vector<long> order;  // positions in `want` of the detected elements, in detected order
      for (std::size_t e : got) {
        auto it = std::find(want.begin(), want.end(), static_cast<long>(e));
        if (it != want.end()) order.push_back(it - want.begin());
      }
      bool holds = order.size() >= 0.8 * want.size();
      bool pure = !got.empty() && order.size() >= 0.8 * got.size();
      if (!holds || !pure) continue;
      // Order along the path: monotone in one direction (a ring may start anywhere).
      auto monotone = [&](bool forward) {
        int breaks = 0;
        for (std::size_t k = 1; k < order.size(); ++k)
          if ((order[k] > order[k - 1]) != forward) ++breaks;
        return breaks <= (ta.closed_ ? 1 : 0);
      };
      if (ta.mirrored_ || monotone(true) || monotone(false)) {
        ++score.recovered_;
        used[a] = true;
        break;
      }
    }
  }
  for (std::size_t a = 0; a < d.arrangements_.size(); ++a) {
    if (used[a]) continue;
    // An arrangement is false when it is not (mostly) a sub-row of some truth arrangement.
    bool part_of_truth = false;
    for (const TruthArrangement& ta : truth.arrangements_) {
      int inside = 0;
      for (std::size_t e : d.arrangements_[a].elements_)
        for (int t : ta.elements_)
          if (to_detected[t] == static_cast<long>(e)) ++inside;
      if (inside >= 0.8 * d.arrangements_[a].elements_.size()) part_of_truth = true;
    }
    if (!part_of_truth) ++score.false_;
  }
  return score;
}

void SymmetryScore::add(const SymmetryScore& o) {
  for (int k = 0; k < 4; ++k) {
    truth_[k] += o.truth_[k];
    recalled_[k] += o.recalled_[k];
    detected_[k] += o.detected_[k];
    correct_[k] += o.correct_[k];
  }
}
double SymmetryScore::recall(SymmetryType t) const {
  int k = static_cast<int>(t);
  return truth_[k] ? double(recalled_[k]) / truth_[k] : 1.0;
}
double SymmetryScore::precision(SymmetryType t) const {
  int k = static_cast<int>(t);
  return detected_[k] ? double(correct_[k]) / detected_[k] : 1.0;
}

namespace {
bool same_symmetry(const TruthSymmetry& t, const Symmetry& s, double size) {
  if (t.type_ != s.type_) return false;
  const double tol = 0.01 * size;
  switch (t.type_) {
    case SymmetryType::kReflection: {
      Point a = Geom::unit_vector(t.direction_), b = Geom::unit_vector(s.axis_direction_);
      double angle = std::acos(std::min(1.0, std::abs(Geom::dot(a, b))));
      Point n(-b.y(), b.x());
      double offset = std::abs(Geom::dot(t.point_ - s.axis_point_, n));
      return angle <= 3 * kDegree && offset <= tol;
    }
    case SymmetryType::kRotation:
      return Geom::distance(t.center_, s.center_) <= tol && t.order_ == s.order_;
    case SymmetryType::kTranslation:
      return Geom::distance(t.vector_, s.vector_) <= tol || Geom::distance(t.vector_, -s.vector_) <= tol;
    case SymmetryType::kScaling: {
      double f = s.factor_, g = t.factor_;
      bool factor_ok = std::abs(f / g - 1) < 0.02 || std::abs(f * g - 1) < 0.02;
      return Geom::distance(t.center_, s.center_) <= tol && factor_ok;
    }
  }
  return false;
}
}  // namespace

SymmetryScore score_symmetries(const GeneratedScene& truth, const Detection& d) {
  SymmetryScore score;
  const double size = d.scene_.size_ > 0 ? d.scene_.size_ : truth.size_;
  for (const TruthSymmetry& t : truth.symmetries_) {
    int k = static_cast<int>(t.type_);
    ++score.truth_[k];
    for (const Symmetry& s : d.symmetries_)
      if (same_symmetry(t, s, size)) { ++score.recalled_[k]; break; }
  }
  for (const Symmetry& s : d.symmetries_) {
    int k = static_cast<int>(s.type_);
    ++score.detected_[k];
    for (const TruthSymmetry& t : truth.symmetries_)
      if (same_symmetry(t, s, size)) { ++score.correct_[k]; break; }
  }
  return score;
}

}  // namespace vecsym::testing
