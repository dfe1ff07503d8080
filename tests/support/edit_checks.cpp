// Measurements for the edit and brush tests (edit_checks.h).
#include "support/edit_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <2geom/svg-path-writer.h>

#include "vecsym/curve_length.h"
#include "vecsym/document.h"
#include "vecsym/scene.h"

namespace vecsym::testing {

double foot(const GuideCurve& c, Point p) {
  double best = INFINITY, best_s = 0;
  for (std::size_t k = 1; k < c.points_.size(); ++k) {
    const Point a = c.points_[k - 1], b = c.points_[k], d = b - a;
    const double u = std::clamp(Geom::dot(p - a, d) / Geom::dot(d, d), 0.0, 1.0);
    const double dist = Geom::distance(p, a + d * u);
    if (dist < best) best = dist, best_s = c.arclen_[k - 1] + u * (c.arclen_[k] - c.arclen_[k - 1]);
  }
  return best_s;
}

double relative_angle(const GuideCurve& c, const Affine& m, double s) {
  return wrap_angle(std::atan2(m[1], m[0]) - Geom::atan2(c.tangent(s)));
}

double length_of(const Geom::PathVector& pv) {
  double sum = 0;
  for (const auto& p : pv)
    for (const auto& c : p) sum += vecsym::curve_length(c, 1e-6);
  return sum;
}

namespace {
Geom::PathVector centred_motif(const std::string& name) {
  Geom::PathVector pv = motif(name).paths_;
  return pv * Geom::Translate(-curve_centroid(pv));
}
}  // namespace

GeneratedArrangement generate_arrangement(const GuideCurve& curve, const Layout& l) {
  GeneratedArrangement g;
  g.curve_ = curve;
  g.motif_ = centred_motif("leaf");
  std::vector<Affine> left = along(curve, l.count, l.start, l.spacing, l.size, l.offset, l.scale_step,
                                   l.proportional, false);
  std::vector<Affine> right;
  if (l.mirrored)
    right = along(curve, l.count, l.start, l.spacing, l.size, l.offset, l.scale_step, l.proportional, true);
  double s = l.start, w = l.size;
  EditArrangement& a = g.arrangement_;
  a.path_ = curve.as_path()[0];
  a.closed_ = l.closed;
  if (l.closed) a.path_.close(true);
  a.rule_ = l.proportional ? SpacingRule::kProportional : SpacingRule::kConstant;
  a.scale_step_ = l.scale_step;
  for (int k = 0; k < l.count; ++k) {
    for (int side = 0; side < (l.mirrored ? 2 : 1); ++side) {
      const Affine f = side == 0 ? left[k] : right[k];
      const Geom::PathVector placed = g.motif_ * f;
      g.frames_.push_back(f);
      g.arc_.push_back(s);
      a.elements_.push_back({curve_centroid(placed), s, length_of(placed)});
    }
    if (l.mirrored) a.pairs_.emplace_back(a.elements_.size() - 2, a.elements_.size() - 1);
    s += l.proportional ? l.spacing * (w / l.size) : l.spacing;
    w *= l.scale_step;
  }
  return g;
}

namespace {
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
std::string matrix(const Affine& m) {
  std::string s = "matrix(";
  for (int i = 0; i < 6; ++i) s += (i ? "," : "") + num(m[i]);
  return s + ")";
}
}  // namespace

std::string tagged_svg(const GeneratedArrangement& g, const TaggedSvgOptions& options) {
  const bool in_place = options.in_place_;
  const EditArrangement& a = g.arrangement_;
  const std::string motif_data = Geom::write_svg_path(g.motif_, 10, false, false);
  const std::string path_data = Geom::write_svg_path(Geom::PathVector(a.path_), 10, false, false);
  std::string ids, positions, pairs;
  for (std::size_t k = 0; k < a.elements_.size(); ++k) {
    ids += (k ? " e" : "e") + std::to_string(k + 1);
    positions += (k ? " " : "") + num(a.elements_[k].position_);
  }
  for (auto [x, y] : a.pairs_)
    pairs += (pairs.empty() ? "e" : ";e") + std::to_string(x + 1) + " e" + std::to_string(y + 1);
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:vecsym=\"urn:vecsym:1\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" width=\"1200\" height=\"1000\" "
      "viewBox=\"0 0 1200 1000\">\n";
  svg += options.extra_;
  if (!in_place)
    svg += "<g id=\"vecsym-a1\" vecsym:role=\"arrangement\" vecsym:arrangement=\"a1\" vecsym:path=\"" +
           path_data + "\">\n";
  for (std::size_t k = 0; k < a.elements_.size(); ++k) {
    const std::string e = "e" + std::to_string(k + 1);
    const std::string tags = " vecsym:element=\"" + e + "\" vecsym:class=\"c1\" vecsym:arrangement=\"a1\"";
    const std::string path = "<path id=\"p" + std::to_string(k + 1) +
                             "\" style=\"" + options.style_ + "\"" +
                             (options.baked_ ? "" : " transform=\"" + matrix(g.frames_[k]) + "\"") + " d=\"" +
                             (options.baked_ ? Geom::write_svg_path(g.motif_ * g.frames_[k], 10, false, false) : motif_data) +
                             "\"" + (in_place ? tags : "") + "/>";
    if (in_place) svg += path + "\n";
    else svg += "<g id=\"vecsym-" + e + "\" vecsym:role=\"element\"" + tags + ">" + path + "</g>\n";
  }
  if (!in_place) svg += "</g>\n";
  svg += "<g id=\"vecsym-overlay\" inkscape:groupmode=\"layer\" vecsym:role=\"overlay\">\n";
  svg += "<path id=\"vecsym-path-a1\" d=\"" + path_data + "\" style=\"fill:none;stroke:#f0f\" vecsym:shows=\"a1\" "
         "vecsym:arrangement=\"a1\" vecsym:kind=\"curvilinear\" vecsym:path=\"" + path_data +
         "\" vecsym:elements=\"" + ids + "\" vecsym:positions=\"" + positions + "\" vecsym:closed=\"" +
         (a.closed_ ? "true" : "false") + "\" vecsym:spacing-rule=\"" +
         (a.rule_ == SpacingRule::kProportional ? "proportional" : "constant") + "\" vecsym:spacing=\"1\" "
         "vecsym:scale-step=\"" + num(a.scale_step_) + "\" vecsym:mirrored=\"" + (a.pairs_.empty() ? "false" : "true") +
         "\" vecsym:pairs=\"" + pairs + "\"/>\n";
  for (std::size_t k = 0; k < a.elements_.size(); ++k) {
    const EditElement& e = a.elements_[k];
    const std::string id = "e" + std::to_string(k + 1);
    svg += "<circle id=\"vecsym-mark-" + id + "\" cx=\"" + num(e.centroid_.x()) + "\" cy=\"" + num(e.centroid_.y()) +
           "\" r=\"2\" vecsym:shows=\"" + id + "\" vecsym:element=\"" + id +
           "\" vecsym:class=\"c1\" vecsym:arrangement=\"a1\" vecsym:position=\"" + num(e.position_) +
           "\" vecsym:centroid=\"" + num(e.centroid_.x()) + " " + num(e.centroid_.y()) +
           "\" vecsym:frame=\"0 1 0\" vecsym:transform=\"" + matrix(g.frames_[0].inverse() * g.frames_[k]) +
           "\" vecsym:sources=\"p" + std::to_string(k + 1) + "\" vecsym:length=\"" + num(e.size_) + "\"/>\n";
  }
  return svg + "</g>\n</svg>\n";
}

std::map<std::string, Point> node_centroids(const std::string& svg) {
  std::map<std::string, Point> out;
  auto doc = load_document(svg);
  if (!doc) return out;
  const Scene scene = scan(*doc);
  std::map<std::string, Geom::PathVector> curves;
  for (const SceneCurve& c : scene.curves_) {
    const std::string& id = scene.nodes_[c.node_].id_;
    if (!id.empty() && id.rfind("vecsym-", 0) != 0) curves[id].push_back(c.path_);
  }
  for (const auto& [id, pv] : curves) out[id] = curve_centroid(pv);
  return out;
}
}  // namespace vecsym::testing
