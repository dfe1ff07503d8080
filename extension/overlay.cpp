// The "vecsym detections" layer (overlay.h).
#include "overlay.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "svg_values.h"
#include "tag_schema.h"
#include "vecsym/report.h"

namespace vecsym {
namespace {

/// Tableau 10: distinguishable on white and on most artwork.
constexpr std::array<Rgba, 10> kPalette = {0x4e79a7ffu, 0xf28e2bffu, 0x59a14fffu, 0xe15759ffu,
                                           0x76b7b2ffu, 0xedc948ffu, 0xb07aa1ffu, 0xff9da7ffu,
                                           0x9c755fffu, 0xbab0acffu};

std::string stroke_style(Rgba colour, double width, const std::string& dash) {
  std::string s = "fill:none;stroke:" + css_colour(colour) +
                  ";stroke-opacity:" + format_number(colour_alpha(colour)) +
                  ";stroke-width:" + format_number(width) + ";stroke-linecap:round";
  if (!dash.empty()) s += ";stroke-dasharray:" + dash;
  return s;
}

/// The part of the line p + t·dir inside `box` (slab clipping), as path data.
std::string clipped_line(Point p, Point dir, const Geom::Rect& box) {
  double t0 = -1e300, t1 = 1e300;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < kEpsilon) {
      if (p[k] < box[k].min() || p[k] > box[k].max()) return {};
      continue;
    }
    double a = (box[k].min() - p[k]) / dir[k], b = (box[k].max() - p[k]) / dir[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  if (!(t0 < t1)) return {};
  return "M " + format_point(p + t0 * dir) + " L " + format_point(p + t1 * dir);
}

/// A circle of radius r with a cross through it, as path data.
std::string centre_mark(Point c, double r) {
  std::string rr = format_number(r);
  return "M " + format_point(c - Point(r, 0)) + " A " + rr + " " + rr + " 0 1 0 " +
         format_point(c + Point(r, 0)) + " A " + rr + " " + rr + " 0 1 0 " +
         format_point(c - Point(r, 0)) + " Z M " + format_point(c - Point(1.5 * r, 0)) + " L " +
         format_point(c + Point(1.5 * r, 0)) + " M " + format_point(c - Point(0, 1.5 * r)) + " L " +
         format_point(c + Point(0, 1.5 * r));
}

std::string sources_text(const Element& e, const Scene& scene) {
  std::vector<std::string> words;
  for (const auto& s : e.sources_) {
    if (s.node_ >= scene.nodes_.size()) continue;
    std::string w = scene.nodes_[s.node_].instance_.attribute("id").value();
    if (w.empty()) continue;
    std::string list;
    for (int sp : s.subpaths_) list += (list.empty() ? "" : ",") + std::to_string(sp);
    if (!list.empty()) w += ":" + list;
    words.push_back(w);
  }
  return join(words);
}

/// Bounding box of the samples on both sides of a symmetry's patches.
std::optional<Geom::Rect> support_box(const Symmetry& s, const Samples& samples) {
  std::optional<Geom::Rect> box;
  for (const auto* side : {&s.patch_a_, &s.patch_b_})
    for (auto i : *side) {
      if (i >= samples.size()) continue;
      const Point p = samples.point(i);
      if (box) box->expandTo(p);
      else box = Geom::Rect(p, p);
    }
  return box;
}

/// Centre of the samples that support a symmetry (where a translation arrow starts).
std::optional<Point> support_centre(const Symmetry& s, const Samples& samples) {
  if (s.patch_a_.empty()) return std::nullopt;
  Point sum(0, 0);
  std::size_t n = 0;
  for (auto i : s.patch_a_)
    if (i < samples.size()) sum += samples.point(i), ++n;
  if (!n) return std::nullopt;
  return sum / static_cast<double>(n);
}

}  // namespace

Rgba class_colour(std::size_t index) { return kPalette[index % kPalette.size()]; }

int draw_overlay(pugi::xml_node root, const Detection& d, TagContext& ctx,
                 const OverlayOptions& options) {
  const Scene& scene = d.scene_;
  double size = scene.size_ > 0 ? scene.size_ : 1.0;
  double w = options.stroke_width_ * size;
  Geom::Rect box = scene.bbox_ ? *scene.bbox_ : Geom::Rect(Point(0, 0), Point(size, size));
  box.expandBy(0.05 * size);
  const auto& elements = d.elements_.elements_;
  int items = 0;

  pugi::xml_node layer = ctx.add_svg_child(root, "g", "vecsym-overlay");
  layer.append_attribute(ctx.inkscape("groupmode").c_str()).set_value("layer");
  layer.append_attribute(ctx.inkscape("label").c_str()).set_value(tag::kOverlayLabel);
  layer.append_attribute(ctx.sodipodi("insensitive").c_str()).set_value("true");
  ctx.set(layer, tag::kRole, tag::kRoleOverlay);
  ctx.set(layer, tag::kSceneSize, format_number(scene.size_));

  auto label = [&](pugi::xml_node n, const std::string& text) {
    n.append_attribute(ctx.inkscape("label").c_str()).set_value(text.c_str());
  };
  // A bold sans-serif text at `at`, of font size `em` stroke widths, labelled and linked to what
  // it shows; `centred`: centred on `at` instead of starting there.
  auto text_at = [&](Point at, double em, Rgba colour, const std::string& id_base, const std::string& content,
                     const std::string& name, const std::string& shows, bool centred = false) {
    pugi::xml_node t = ctx.add_svg_child(layer, "text", id_base);
    t.append_attribute("x").set_value(format_number(at[0]).c_str());
    t.append_attribute("y").set_value(format_number(at[1]).c_str());
    t.append_attribute("style").set_value(("font-size:" + format_number(em * w) + "px;text-anchor:" +
                                           (centred ? "middle" : "start") +
                                           ";font-family:sans-serif;font-weight:bold;fill:" + css_colour(colour) +
                                           ";fill-opacity:" + format_number(colour_alpha(colour)) + ";stroke:none")
                                              .c_str());
    t.text().set(content.c_str());
    label(t, name);
    ctx.set(t, tag::kShows, shows);
  };

  // Arrangement paths, dashed, in the colour of their first element's class.
  std::vector<Geom::Rect> captions;  // where captions are, so that the next clears them
  for (const auto& a : d.arrangements_) {
    std::size_t first_class = a.elements_.empty() || a.elements_[0] >= elements.size()
                                  ? 0 : elements[a.elements_[0]].class_;
    pugi::xml_node p = ctx.add_svg_child(layer, "path", "vecsym-path-" + a.id_);
    std::string data = format_path(a.path_);
    p.append_attribute("d").set_value(data.c_str());
    p.append_attribute("style").set_value(
        stroke_style(class_colour(first_class), w, format_number(4 * w) + "," + format_number(2 * w)).c_str());
    // Named as the Objects dialog lists it where the elements cannot be wrapped in one group
    // (a card's pips between other shapes): what it holds, and its spacing.
    label(p, "Path of arrangement " + a.id_ + " · " + arrangement_caption(a, d.elements_));
    std::vector<std::string> ids, positions, pairs, merged;
    for (std::size_t e : a.elements_) ids.push_back(element_id(e));
    for (double s : a.positions_) positions.push_back(format_number(s));
    for (auto [x, y] : a.pairs_) pairs.push_back(element_id(x) + " " + element_id(y));
    ctx.set(p, tag::kShows, a.id_);
    ctx.set(p, tag::kArrangement, a.id_);
    ctx.set(p, tag::kKind, to_string(a.kind_));
    ctx.set(p, tag::kPath, data);
    ctx.set(p, tag::kElements, join(ids));
    ctx.set(p, tag::kPositions, join(positions));
    ctx.set(p, tag::kClosed, a.closed_ ? "true" : "false");
    ctx.set(p, tag::kSpacingRule, to_string(a.rule_));
    ctx.set(p, tag::kSpacing, format_number(a.spacing_));
    ctx.set(p, tag::kScaleStep, format_number(a.scale_step_));
    ctx.set(p, tag::kMirrored, a.mirrored_ ? "true" : "false");
    ctx.set(p, tag::kPairs, join(pairs, ";"));
    ctx.set(p, tag::kUnwarped, a.unwarped_ ? "true" : "false");
    ctx.set(p, tag::kMergedFrom, join(a.merged_from_));
    ctx.set(p, tag::kConfidence, format_number(a.confidence_));
    ++items;
    // The elements numbered in path order, and the arrangement's caption at the path's start.
    const Rgba colour = class_colour(first_class);
    for (std::size_t k = 0; k < a.elements_.size(); ++k) {
      if (a.elements_[k] >= elements.size()) continue;
      const std::string n = std::to_string(k + 1);
      text_at(elements[a.elements_[k]].centroid_ + Point(3 * w, -3 * w), 7, colour, "vecsym-" + a.id_ + "-n" + n, n,
              "Element " + n + " of " + a.id_, a.id_);
    }
    // The caption centred below the arrangement (its path and its elements' boxes).
    Geom::OptRect extent = a.path_.boundsFast();
    for (std::size_t e : a.elements_)
      if (e < elements.size()) extent.unionWith(elements[e].bbox_);
    if (extent) {
      // Captions of neighbouring arrangements (a card's two columns) would overprint: each goes
      // a line lower until it clears those placed before (width estimated at 0.6 em a glyph).
      const std::string caption = a.id_ + " · " + arrangement_caption(a, d.elements_);
      const double em = 7 * w, half = 0.3 * em * double(caption.size());
      Point at(extent->midpoint()[0], extent->bottom() + 9 * w);
      auto box_at = [&](Point q) { return Geom::Rect(q - Point(half, em), q + Point(half, 0.3 * em)); };
      for (std::size_t tries = 0; tries < captions.size(); ++tries) {
        const bool clear = std::none_of(captions.begin(), captions.end(), [&](const Geom::Rect& r) {
          return r.intersects(box_at(at));
        });
        if (clear) break;
        at += Point(0, 1.4 * em);
      }
      captions.push_back(box_at(at));
      text_at(at, 7, colour, "vecsym-" + a.id_ + "-caption", caption, "Caption of " + a.id_, a.id_, true);
    }
  }

  // One mark per element at its centroid, holding the element's record.
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    std::string eid = element_id(i);
    pugi::xml_node c = ctx.add_svg_child(layer, "circle", "vecsym-mark-" + eid);
    c.append_attribute("cx").set_value(format_number(e.centroid_[0]).c_str());
    c.append_attribute("cy").set_value(format_number(e.centroid_[1]).c_str());
    c.append_attribute("r").set_value(format_number(2 * w).c_str());
    Rgba colour = class_colour(e.class_);
    c.append_attribute("style").set_value(("fill:" + css_colour(colour) + ";fill-opacity:" +
                                           format_number(colour_alpha(colour)) + ";stroke:none").c_str());
    label(c, "Element " + eid + " · class " + class_id(e.class_));
    ctx.set(c, tag::kShows, eid);
    ctx.set(c, tag::kElement, eid);
    ctx.set(c, tag::kClass, class_id(e.class_));
    if (const auto& slot = ctx.slot(i)) {
      const Arrangement& a = d.arrangements_[slot->arrangement_];
      ctx.set(c, tag::kArrangement, a.id_);
      if (slot->entry_ < a.positions_.size()) ctx.set(c, tag::kPosition, format_number(a.positions_[slot->entry_]));
    }
    ctx.set(c, tag::kCentroid, format_point(e.centroid_));
    ctx.set(c, tag::kFrame, format_number(e.frame_.angle_deg_) + " " + format_number(e.frame_.scale_) +
                                (e.frame_.mirrored_ ? " 1" : " 0"));
    ctx.set(c, tag::kTransform, format_matrix(e.from_prototype_));
    ctx.set(c, tag::kSources, sources_text(e, scene));
    ctx.set(c, tag::kLength, format_number(e.length_));
    ctx.set(c, tag::kBbox, format_point(e.bbox_.min()) + " " + format_point(e.bbox_.max()));
    ++items;
  }

  // Symmetries: the report sorts them by coverage; the first max_drawn_symmetries_ are drawn.
  const std::size_t drawn = options.max_drawn_symmetries_ > 0
                                ? std::min(d.symmetries_.size(), std::size_t(options.max_drawn_symmetries_))
                                : d.symmetries_.size();
  // Translations of a periodic pattern are drawn as its lattice, below, not one by one.
  std::vector<char> in_lattice(d.symmetries_.size(), 0);
  for (const Pattern& pat : d.patterns_)
    for (std::size_t k : pat.symmetries_)
      if (k < in_lattice.size() && d.symmetries_[k].type_ == SymmetryType::kTranslation) in_lattice[k] = 1;
  for (std::size_t i = 0, shown = 0; i < d.symmetries_.size() && shown < drawn; ++i) {
    if (in_lattice[i]) continue;
    ++shown;
    const Symmetry& s = d.symmetries_[i];
    std::string sid = symmetry_id(i);
    std::string data, text, dash, mark;
    switch (s.type_) {
      case SymmetryType::kReflection: {
        // Across its support's bounding box (grown a little), not across the page.
        Geom::Rect reach = support_box(s, d.samples_).value_or(box);
        reach.expandBy(0.05 * std::max(reach.width(), reach.height()) + 4 * w);
        data = clipped_line(s.axis_point_, s.axis_direction_, reach);
        text = "Reflection axis " + sid;
        dash = format_number(8 * w) + "," + format_number(2 * w) + "," + format_number(2 * w) + "," +
               format_number(2 * w);
        break;
      }
      case SymmetryType::kRotation:
        data = centre_mark(s.center_, 4 * w);
        mark = s.dihedral_ ? "D" + std::to_string(s.dihedral_)
                           : s.order_ ? "\u00d7" + std::to_string(s.order_) : format_number(s.angle_deg_) + "\u00b0";
        text = "Rotation centre " + sid + (s.order_ ? " · order " + std::to_string(s.order_)
                                                    : " · " + format_number(s.angle_deg_) + "°") +
               (s.dihedral_ ? " · " + std::to_string(s.dihedral_) + " mirror axes" : "");
        break;
      case SymmetryType::kScaling:
        data = centre_mark(s.center_, 3 * w);
        text = "Scaling centre " + sid + " · factor " + format_number(s.factor_);
        break;
      case SymmetryType::kTranslation: {
        Point from = support_centre(s, d.samples_).value_or(box.midpoint());
        Point to = from + s.vector_;
        double len = Geom::L2(s.vector_);
        data = "M " + format_point(from) + " L " + format_point(to);
        if (len > kEpsilon) {
          Point u = s.vector_ / len, n = Geom::rot90(u);
          double head = std::min(6 * w, 0.3 * len);
          data += " M " + format_point(to - head * u + 0.5 * head * n) + " L " + format_point(to) +
                  " L " + format_point(to - head * u - 0.5 * head * n);
        }
        text = "Translation " + sid;
        break;
      }
    }
    if (data.empty()) continue;
    pugi::xml_node p = ctx.add_svg_child(layer, "path", "vecsym-" + sid);
    p.append_attribute("d").set_value(data.c_str());
    p.append_attribute("style").set_value(stroke_style(options.symmetry_colour_, w, dash).c_str());
    label(p, text);
    ctx.set(p, tag::kShows, sid);
    ctx.set(p, tag::kSymmetry, sid);
    ctx.set(p, tag::kType, to_string(s.type_));
    switch (s.type_) {
      case SymmetryType::kReflection:
        ctx.set(p, tag::kAxisPoint, format_point(s.axis_point_));
        ctx.set(p, tag::kAxisDirection, format_point(s.axis_direction_));
        break;
      case SymmetryType::kRotation:
        ctx.set(p, tag::kCenter, format_point(s.center_));
        ctx.set(p, tag::kAngle, format_number(s.angle_deg_));
        ctx.set(p, tag::kOrder, std::to_string(s.order_));
        break;
      case SymmetryType::kScaling:
        ctx.set(p, tag::kCenter, format_point(s.center_));
        ctx.set(p, tag::kAngle, format_number(s.angle_deg_));
        ctx.set(p, tag::kFactor, format_number(s.factor_));
        break;
      case SymmetryType::kTranslation:
        ctx.set(p, tag::kVector, format_point(s.vector_));
        break;
    }
    ctx.set(p, tag::kScore, format_number(s.score_));
    ++items;
    if (!mark.empty())  // the order beside the centre ("×12", "D6")
      text_at(s.center_ + Point(6 * w, -6 * w), 14, options.symmetry_colour_, "vecsym-" + sid + "-order", mark,
              "Order of " + sid, sid);
  }
  // Periodic patterns: the lattice's vectors at one cell, the cell dashed, the group named.
  for (std::size_t i = 0; i < d.patterns_.size(); ++i) {
    const Pattern& pat = d.patterns_[i];
    if (pat.vectors_.empty()) continue;
    const std::string pid = pattern_id(i);
    const Point o = pat.origin_;
    std::string data;
    for (const Point& v : pat.vectors_) {
      const double len = Geom::L2(v);
      if (!(len > kEpsilon)) continue;
      const Point to = o + v, u = v / len, n = Geom::rot90(u);
      const double head = std::min(6 * w, 0.3 * len);
      data += "M " + format_point(o) + " L " + format_point(to) + " M " + format_point(to - head * u + 0.5 * head * n) +
              " L " + format_point(to) + " L " + format_point(to - head * u - 0.5 * head * n) + " ";
    }
    if (data.empty()) continue;
    pugi::xml_node p = ctx.add_svg_child(layer, "path", "vecsym-" + pid);
    p.append_attribute("d").set_value(data.c_str());
    p.append_attribute("style").set_value(stroke_style(options.symmetry_colour_, 1.5 * w, "").c_str());
    const std::string kind = pat.kind_ == PatternKind::kFrieze ? "Frieze" : "Wallpaper pattern";
    label(p, kind + " " + pid + " · " + pat.group_);
    ctx.set(p, tag::kShows, pid);
    ++items;
    if (pat.vectors_.size() == 2) {  // the cell
      const Point a = pat.vectors_[0], b = pat.vectors_[1];
      pugi::xml_node cell = ctx.add_svg_child(layer, "path", "vecsym-" + pid + "-cell");
      cell.append_attribute("d").set_value(("M " + format_point(o + a) + " L " + format_point(o + a + b) + " L " +
                                            format_point(o + b)).c_str());
      cell.append_attribute("style").set_value(
          stroke_style(options.symmetry_colour_, w, format_number(3 * w) + "," + format_number(2 * w)).c_str());
      label(cell, "Cell of " + pid);
      ctx.set(cell, tag::kShows, pid);
    }
    text_at(o + Point(4 * w, -4 * w), 16, options.symmetry_colour_, "vecsym-" + pid + "-group", pat.group_,
            "Group of " + pid, pid);
  }
  return items;
}

}  // namespace vecsym
