#include "support/synthetic_elements.h"

#include <cmath>
#include <random>

#include <2geom/transforms.h>

namespace vecsym::test {
namespace {

constexpr double kMotif = 30.0;      // motif length at scale 1 (user units)
constexpr double kJitter = 0.003;    // centroid jitter as a fraction of the motif size

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen_); }
  double normal(double sigma) { return std::normal_distribution<double>(0.0, sigma)(gen_); }
  bool coin() { return integer(0, 1) == 1; }

 private:
  std::mt19937_64 gen_;
};

/// One arrangement's poses and their order.
struct Layout {
  std::vector<Pose> poses_;
  std::vector<int> rank_;
  bool closed_ = false;
};

Layout along(const std::function<Point(double)>& f, double t0, double t1, int n, double first,
             double spacing, double angle_offset_deg, double scale = 1.0) {
  std::vector<double> s;
  for (int k = 0; k < n; ++k) s.push_back(first + k * spacing);
  Layout l;
  int k = 0;
  for (const CurvePoint& c : along_curve(f, t0, t1, s)) {
    l.poses_.push_back({c.point_, c.tangent_ / kDegree + angle_offset_deg, scale, false});
    l.rank_.push_back(k++);
  }
  return l;
}

/// Open curves of roughly 600 units, for the curved categories.
std::function<Point(double)> curve_of(const std::string& category, Rng& rng) {
  if (category == "sine") {
    const double amp = rng.uniform(40, 60), wave = rng.uniform(450, 600);
    return [=](double t) { return Point(600 * t, 300 + amp * std::sin(2 * kPi * 600 * t / wave)); };
  }
  if (category == "spiral") {
    const double a = rng.uniform(120, 160), b = rng.uniform(25, 40), th0 = rng.uniform(0, 2 * kPi);
    return [=](double t) {
      const double th = th0 + 3.0 * t;  // about 170°
      return Point(400, 400) + (a + b * 3.0 * t) * Point(std::cos(th), std::sin(th));
    };
  }
  // S-curve: two opposite arcs as one cubic Bézier.
  const double bend = rng.uniform(150, 250);
  return [=](double t) {
    const Point p0(100, 300), p1(300, 300 - 2 * bend), p2(500, 300 + 2 * bend), p3(700, 300);
    const double u = 1 - t;
    return u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
  };
}

void jitter(std::vector<Pose>& poses, Rng& rng) {
  for (Pose& p : poses) {
    p.centroid_ += Point(rng.normal(kJitter * kMotif * p.scale_), rng.normal(kJitter * kMotif * p.scale_));
    p.angle_deg_ += rng.normal(0.2);
  }
}

void add_truth(SyntheticScene& scene, const std::vector<std::size_t>& ids, const Layout& layout,
               std::size_t per_rank = 1) {
  TruthArrangement t;
  t.category_ = scene.category_;
  t.elements_ = ids;
  for (std::size_t k = 0; k < ids.size(); ++k) t.rank_.push_back(layout.rank_[k / per_rank]);
  t.closed_ = layout.closed_;
  scene.truth_.push_back(std::move(t));
}

/// Poses of one layout plus `extra` poses of the same class placed at random.
std::vector<std::size_t> add_with_extras(SyntheticScene& scene, std::vector<Pose> poses, int extra,
                                         Rng& rng, bool symmetric) {
  const std::size_t n = poses.size();
  for (int k = 0; k < extra; ++k)
    poses.push_back({Point(rng.uniform(0, 800), rng.uniform(0, 800)), rng.uniform(-180, 180), 1.0, false});
  jitter(poses, rng);
  auto ids = add_class(scene.elements_, poses, kMotif, symmetric);
  ids.resize(n);
  return ids;
}

void add_distractors(SyntheticScene& scene, Rng& rng) {
  std::vector<Pose> poses;
  const int n = rng.integer(2, 3);
  for (int k = 0; k < n; ++k)
    poses.push_back({Point(rng.uniform(0, 800), rng.uniform(0, 800)), rng.uniform(-180, 180),
                     rng.uniform(0.7, 1.3), false});
  add_class(scene.elements_, poses, 2.3 * kMotif);
}

/// Mirrored pairs along a curve (§4.5): the left one turned off the tangent, the right one its
/// reflection across the tangent line. A symmetric motif may be reported with rotated frames.
void mirrored_stem(SyntheticScene& scene, Rng& rng) {
  auto f = curve_of(rng.coin() ? "s-curve" : "sine", rng);
  const int n = rng.integer(4, 8);
  const double len = curve_length(f, 0, 1), spacing = len / (n + 1) * rng.uniform(0.8, 1.0);
  const double width = rng.uniform(1.2, 2.0) * kMotif, tilt = rng.uniform(30, 60);
  const bool symmetric = rng.coin();
  std::vector<double> s;
  for (int k = 0; k < n; ++k) s.push_back(spacing * (k + 1));
  std::vector<Pose> poses;
  Layout layout;
  int k = 0;
  for (const CurvePoint& c : along_curve(f, 0, 1, s)) {
    const Point u(std::cos(c.tangent_), std::sin(c.tangent_)), nrm = Geom::rot90(u);
    const Pose left{c.point_ + 0.5 * width * nrm, c.tangent_ / kDegree + tilt, 1.0, false};
    // Reflection across the tangent line: angle 2·tangent − angle, mirrored.
    Pose right{c.point_ - 0.5 * width * nrm, 2 * c.tangent_ / kDegree - left.angle_deg_, 1.0, true};
    if (symmetric) right = {right.centroid_, right.angle_deg_, 1.0, false};  // motif = its mirror
    poses.push_back(left);
    poses.push_back(right);
    layout.rank_.push_back(k++);
  }
  const auto ids = add_with_extras(scene, poses, 0, rng, symmetric);
  add_truth(scene, ids, layout, 2);
}

}  // namespace

Affine pose_affine(const Pose& p) {
  return Geom::Scale(1.0, p.mirrored_ ? -1.0 : 1.0) * Geom::Scale(p.scale_) *
         Geom::Rotate(p.angle_deg_ * kDegree) * Geom::Translate(p.centroid_);
}

Elements moved_by(const Elements& elements, const Affine& t) {
  Elements moved = elements;
  for (Element& e : moved.elements_) {
    e.centroid_ = e.centroid_ * t;
    e.bbox_ = e.bbox_ * t;
    e.from_prototype_ = e.from_prototype_ * t;
    e.frame_ = frame_from_affine(e.from_prototype_);
  }
  return moved;
}

std::vector<std::size_t> add_class(Elements& elements, const std::vector<Pose>& poses,
                                   double motif_length, bool symmetric) {
  ElementClass cls;
  const std::size_t class_index = elements.classes_.size();
  const Affine proto = pose_affine(poses.front());
  for (const Pose& p : poses) {
    Element e;
    e.centroid_ = p.centroid_;
    e.length_ = motif_length * p.scale_;
    const double r = 0.3 * motif_length * p.scale_;
    e.bbox_ = Geom::Rect(p.centroid_ - Point(r, r), p.centroid_ + Point(r, r));
    e.class_ = class_index;
    e.from_prototype_ = proto.inverse() * pose_affine(p);
    e.frame_ = frame_from_affine(e.from_prototype_);
    cls.elements_.push_back(elements.elements_.size());
    elements.elements_.push_back(std::move(e));
  }
  cls.prototype_ = cls.elements_.front();
  cls.symmetric_ = symmetric;
  if (symmetric) cls.self_reflection_ = proto.inverse() * Geom::Scale(1.0, -1.0) * proto;
  elements.classes_.push_back(std::move(cls));
  return elements.classes_.back().elements_;
}

double curve_length(const std::function<Point(double)>& f, double t0, double t1) {
  constexpr int kSteps = 4000;
  double len = 0.0;
  for (int i = 0; i < kSteps; ++i)
    len += Geom::distance(f(t0 + (t1 - t0) * i / kSteps), f(t0 + (t1 - t0) * (i + 1) / kSteps));
  return len;
}

std::vector<CurvePoint> along_curve(const std::function<Point(double)>& f, double t0, double t1,
                                    const std::vector<double>& arc_lengths) {
  constexpr int kSteps = 4000;
  std::vector<CurvePoint> out;
  std::size_t next = 0;
  double len = 0.0;
  Point prev = f(t0);
  for (int i = 1; i <= kSteps && next < arc_lengths.size(); ++i) {
    const Point cur = f(t0 + (t1 - t0) * i / kSteps);
    const double step = Geom::distance(prev, cur);
    while (next < arc_lengths.size() && len + step >= arc_lengths[next]) {
      const double a = step > 0 ? (arc_lengths[next] - len) / step : 0.0;
      const Point d = cur - prev;
      out.push_back({prev + a * d, std::atan2(d.y(), d.x())});
      ++next;
    }
    len += step;
    prev = cur;
  }
  return out;
}

const std::vector<std::string>& scene_categories() {
  static const std::vector<std::string> kCategories = {
      "row", "ring", "s-curve", "sine", "spiral", "mirrored-stem", "scaled-constant",
      "scaled-proportional", "parallel-rows", "merged"};
  return kCategories;
}

SyntheticScene make_scene(const std::string& category, std::uint64_t seed) {
  Rng rng(seed * 7919 + std::hash<std::string>{}(category));
  SyntheticScene scene;
  scene.category_ = category;
  const int extras = rng.integer(0, 2);  // stray elements of the arranged class
  if (category == "row") {
    const double angle = rng.uniform(-kPi, kPi), spacing = rng.uniform(1.5, 3.0) * kMotif;
    const int n = rng.integer(4, 12);
    const Point start = Point(400, 400) - 0.5 * (n - 1) * spacing * Point(std::cos(angle), std::sin(angle));
    auto f = [=](double t) { return start + t * Point(std::cos(angle), std::sin(angle)); };
    Layout l = along(f, 0, n * spacing, n, 0.0, spacing, rng.uniform(-180, 180));
    add_truth(scene, add_with_extras(scene, l.poses_, extras, rng, false), l);
  } else if (category == "ring") {
    const int n = rng.integer(5, 16);
    const double radius = rng.uniform(1.0, 1.6) * kMotif * n / kPi, phase = rng.uniform(0, 2 * kPi);
    const double offset = rng.uniform(-180, 180);
    Layout l;
    l.closed_ = true;
    for (int k = 0; k < n; ++k) {
      const double th = phase + 2 * kPi * k / n;
      l.poses_.push_back({Point(400, 400) + radius * Point(std::cos(th), std::sin(th)), th / kDegree + offset});
      l.rank_.push_back(k);
    }
    add_truth(scene, add_with_extras(scene, l.poses_, extras, rng, false), l);
  } else if (category == "s-curve" || category == "sine" || category == "spiral") {
    auto f = curve_of(category, rng);
    const double len = curve_length(f, 0, 1);
    const double spacing = rng.uniform(1.6, 2.4) * kMotif;
    const int n = std::min(int(len / spacing) - 1, 14);
    Layout l = along(f, 0, 1, n, 0.5 * (len - (n - 1) * spacing), spacing, rng.uniform(-180, 180));
    add_truth(scene, add_with_extras(scene, l.poses_, extras, rng, false), l);
  } else if (category == "mirrored-stem") {
    mirrored_stem(scene, rng);
  } else if (category == "scaled-constant" || category == "scaled-proportional") {
    const bool proportional = category == "scaled-proportional";
    auto f = curve_of(rng.coin() ? "s-curve" : "spiral", rng);
    const int n = rng.integer(5, 8);
    const double growth = rng.uniform(1.08, 1.15), ratio = rng.uniform(1.8, 2.4);
    const double offset = rng.uniform(-180, 180);
    Layout l;
    std::vector<double> s{20.0};
    std::vector<double> scale{0.7};
    for (int k = 1; k < n; ++k) {
      scale.push_back(scale.back() * growth);
      s.push_back(s.back() + (proportional ? ratio * kMotif * scale[k - 1] : ratio * kMotif * 1.2));
    }
    int k = 0;
    for (const CurvePoint& c : along_curve(f, 0, 1, s)) {
      l.poses_.push_back({c.point_, c.tangent_ / kDegree + offset, scale[std::size_t(k)], false});
      l.rank_.push_back(k++);
    }
    add_truth(scene, add_with_extras(scene, l.poses_, 0, rng, false), l);
  } else if (category == "parallel-rows") {
    const double angle = rng.uniform(-kPi, kPi), spacing = rng.uniform(1.5, 2.5) * kMotif;
    const int n = rng.integer(5, 10);
    const Point u(std::cos(angle), std::sin(angle)), v = Geom::rot90(u);
    const double shift = rng.uniform(0.0, 0.5) * spacing;
    const double gap = std::sqrt(std::max(0.0, std::pow(rng.uniform(0.9, 1.1) * spacing, 2) - shift * shift));
    const double offset = rng.uniform(-180, 180);
    std::vector<Pose> poses;
    Layout a, b;
    for (int k = 0; k < n; ++k) {
      a.poses_.push_back({Point(200, 300) + k * spacing * u, angle / kDegree + offset});
      b.poses_.push_back({Point(200, 300) + (k * spacing + shift) * u + gap * v, angle / kDegree + offset});
      a.rank_.push_back(k);
      b.rank_.push_back(k);
    }
    poses = a.poses_;
    poses.insert(poses.end(), b.poses_.begin(), b.poses_.end());
    auto ids = add_with_extras(scene, poses, 0, rng, false);
    add_truth(scene, {ids.begin(), ids.begin() + n}, a);
    add_truth(scene, {ids.begin() + n, ids.end()}, b);
  } else if (category == "merged") {
    // Two element types alternating along one path (§4.7): one arrangement when merged.
    auto f = curve_of(rng.coin() ? "s-curve" : "sine", rng);
    const double len = curve_length(f, 0, 1), step = rng.uniform(1.3, 1.8) * kMotif;
    const int n = std::min(int(len / step) - 1, 16) / 2 * 2;
    Layout all = along(f, 0, 1, n, 0.5 * (len - (n - 1) * step), step, rng.uniform(-180, 180));
    std::vector<Pose> even, odd;
    for (int k = 0; k < n; ++k) (k % 2 ? odd : even).push_back(all.poses_[std::size_t(k)]);
    jitter(even, rng);
    jitter(odd, rng);
    const auto ea = add_class(scene.elements_, even, kMotif);
    const auto ob = add_class(scene.elements_, odd, 1.7 * kMotif);
    std::vector<std::size_t> ids;
    for (int k = 0; k < n; ++k) ids.push_back(k % 2 ? ob[std::size_t(k / 2)] : ea[std::size_t(k / 2)]);
    add_truth(scene, ids, all);
  }
  add_distractors(scene, rng);
  Geom::OptRect box;
  for (const Element& e : scene.elements_.elements_) box.unionWith(e.bbox_);
  scene.scene_size_ = box ? std::hypot(box->width(), box->height()) : 1.0;
  return scene;
}

}  // namespace vecsym::test
