// Offset paths (paper §6, the T shapes): the path an arrangement follows at a fixed offset from
// its element centroids, estimated from the element frames.
#include <algorithm>
#include <cmath>

#include "arrangement_limits.h"

namespace vecsym::arrangement_detail {
namespace {

/// Fewest neighbour pairs that fix the offset.
constexpr std::size_t kMinPairs = 4;
/// Spread (standard deviation) of 2 sin(φ/2) needed to tell the offset from the chord: turns
/// varying by about ±3°. Straight rows and rings turn evenly and need no offset.
constexpr double kMinTurnSpread = 0.05;
/// Robust refits: residuals beyond kOutlierFactor × their median (and beyond kResidualFloor of
/// the chord) are dropped, e.g. a pair that skips an element at the end of a row.
constexpr int kRefits = 3;
constexpr double kOutlierFactor = 3.0;
constexpr double kResidualFloor = 0.02;

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

/// One neighbour pair: 2 sin(φ/2) and the centroid chord in the middle frame, prototype units.
struct Observation {
  double x_;
  Eigen::Vector2d v_;
};

/// v = g + b·x fitted to the observations flagged in `in`, each component on the common x.
struct LineFit {
  Eigen::Vector2d g_ = Eigen::Vector2d::Zero(), b_ = Eigen::Vector2d::Zero();
  double spread_ = 0.0;  ///< standard deviation of x
};

LineFit fit_line(const std::vector<Observation>& obs, const std::vector<bool>& in) {
  double n = 0, mx = 0;
  Eigen::Vector2d mv = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < obs.size(); ++k)
    if (in[k]) {
      n += 1;
      mx += obs[k].x_;
      mv += obs[k].v_;
    }
  LineFit f;
  if (n < 2) return f;
  mx /= n;
  mv /= n;
  double sxx = 0;
  Eigen::Vector2d sxv = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < obs.size(); ++k)
    if (in[k]) {
      sxx += (obs[k].x_ - mx) * (obs[k].x_ - mx);
      sxv += (obs[k].x_ - mx) * (obs[k].v_ - mv);
    }
  f.spread_ = std::sqrt(sxx / n);
  f.b_ = sxx > 0 ? Eigen::Vector2d(sxv / sxx) : Eigen::Vector2d::Zero();
  f.g_ = mv - f.b_ * mx;
  return f;
}

}  // namespace

Eigen::Matrix2d unit_frame(const Elements& elements, const ElementClass& element_class, std::size_t e) {
  Affine f = elements.elements_[e].from_prototype_;
  if (element_class.symmetric_ && f.det() < 0) f = element_class.self_reflection_ * f;
  Eigen::Matrix2d m;
  m << f[0], f[2], f[1], f[3];  // lib2geom maps row vectors: columns are the images of x and y
  const double s = std::sqrt(std::abs(m.determinant()));
  return s > 0 ? Eigen::Matrix2d(m / s) : Eigen::Matrix2d::Identity();
}

std::optional<Point> path_offset(const Elements& elements, const ElementClass& element_class,
                                 const ArrangementOptions& options) {
  const auto& members = element_class.elements_;
  if (members.size() < std::max<std::size_t>(std::size_t(std::max(options.min_elements_, 1)), kMinPairs))
    return std::nullopt;
  std::vector<Item> items;
  for (std::size_t e : members) items.push_back(element_item(elements, e));
  const double max_turn = options.max_turn_deg_ * kDegree;
  // Frames of one orientation (the more common one): a mirrored element's chord is mirrored too.
  long orientation = 0;
  for (std::size_t e : members) orientation += unit_frame(elements, element_class, e).determinant() > 0 ? 1 : -1;
  std::vector<Observation> obs;
  for (const Pair& p : candidate_pairs(items, 2)) {
    const std::size_t i = members[p.a_], j = members[p.b_];
    const Eigen::Matrix2d ri = unit_frame(elements, element_class, i);
    const Eigen::Matrix2d rj = unit_frame(elements, element_class, j);
    if ((ri.determinant() > 0) != (orientation >= 0) || (rj.determinant() > 0) != (orientation >= 0)) continue;
    const Eigen::Matrix2d m = ri.transpose() * rj;
    const double phi = std::atan2(m(1, 0), m(0, 0));
    if (std::abs(phi) > max_turn) continue;
    const Eigen::Matrix2d mid = ri * rotation(0.5 * phi);
    const double s = std::sqrt(elements.elements_[i].frame_.scale_ * elements.elements_[j].frame_.scale_);
    const Point chord = elements.elements_[j].centroid_ - elements.elements_[i].centroid_;
    const Eigen::Vector2d v = mid.transpose() * Eigen::Vector2d(chord.x(), chord.y()) / std::max(s, 1e-300);
    obs.push_back({2 * std::sin(0.5 * phi), v});
  }
  if (obs.size() < kMinPairs) return std::nullopt;
  // Pairs read either way (v, x) or (−v, −x): orient them along the main chord direction.
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Observation& o : obs) scatter += o.v_ * o.v_.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  for (Observation& o : obs)
    if (o.v_.dot(axis) < 0) {
      o.v_ = -o.v_;
      o.x_ = -o.x_;
    }
  std::vector<bool> in(obs.size(), true);
  LineFit fit = fit_line(obs, in);
  for (int round = 0; round < kRefits; ++round) {
    std::vector<double> r;
    for (const Observation& o : obs) r.push_back((o.v_ - fit.g_ - fit.b_ * o.x_).norm());
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    const double limit = std::max(kOutlierFactor * sorted[sorted.size() / 2], kResidualFloor * fit.g_.norm());
    std::size_t kept = 0;
    for (std::size_t k = 0; k < obs.size(); ++k) kept += (in[k] = r[k] <= limit);
    if (kept < kMinPairs) return std::nullopt;
    fit = fit_line(obs, in);
  }
  if (fit.spread_ < kMinTurnSpread) return std::nullopt;
  // b = −J·d with J the quarter turn, so d = J·b.
  const Point d(-fit.b_.y(), fit.b_.x());
  const Geom::Rect& box = elements.elements_[element_class.prototype_].bbox_;
  const double diagonal = std::hypot(box.width(), box.height());
  if (Geom::L2(d) < options.min_path_offset_ * diagonal) return std::nullopt;
  return d;
}

Item offset_item(const Elements& elements, const ElementClass& element_class, std::size_t e, Point offset) {
  Item item = element_item(elements, e);
  const Eigen::Vector2d w = elements.elements_[e].frame_.scale_ * unit_frame(elements, element_class, e) *
                            Eigen::Vector2d(offset.x(), offset.y());
  item.centroid_ += Point(w.x(), w.y());
  return item;
}

}  // namespace vecsym::arrangement_detail
