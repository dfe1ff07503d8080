// Brushing a learned arrangement along a new path (edit.h, paper §5.1, Fig. 13).
#include <algorithm>
#include <cmath>

#include "vecsym/edit.h"

namespace vecsym {

namespace {

/// Most copies one brush stroke places (a guard against a degenerate gap).
constexpr int kMaxCopies = 10000;

}  // namespace

BrushResult brush_along_path(const EditArrangement& source, const Geom::Path& path, bool closed,
                             const BrushOptions& options) {
  BrushResult result;
  if (source.elements_.empty()) return result;
  const PathWalk from(source.path_, source.closed_, options.resolution_);
  const PathWalk to(path, closed, options.resolution_);
  const std::vector<EditUnit> units = edit_units(source, from);
  const std::size_t wanted = std::min(options.prototype_, source.elements_.size() - 1);
  const EditUnit* prototype = &units.front();
  for (const EditUnit& u : units)
    if (std::find(u.members_.begin(), u.members_.end(), wanted) != u.members_.end()) prototype = &u;

  const LearnedSpacing learned = learned_spacing(source, units, from);
  const bool proportional = source.rule_ == SpacingRule::kProportional;
  const double step = source.scale_step_ > 0 ? source.scale_step_ : 1.0;
  // The gap after a unit of size w: constant, or proportional to w (§4.6).
  auto gap_after = [&](double w) {
    double g = proportional ? learned.ratio_ * w : learned.gap_;
    return g > kEpsilon ? g : std::max(prototype->size_, kEpsilon);
  };
  result.arc_gap_ = proportional ? learned.ratio_ : learned.gap_;

  // Arc-length positions of the copies on the new path.
  const double length = to.length();
  std::vector<double> positions;
  double equal_gap = 0;
  if (closed && options.count_ <= 0 && !proportional && step == 1.0) {
    const int n = std::max(1, static_cast<int>(std::lround(length / gap_after(prototype->size_))));
    equal_gap = length / n;
    for (int k = 0; k < n; ++k) positions.push_back(options.start_ + k * equal_gap);
  } else {
    double s = options.start_, w = prototype->size_;
    const double end = options.start_ + length;
    for (int k = 0; k < kMaxCopies; ++k) {
      if (options.count_ > 0 ? k >= options.count_
                             : (closed ? s > end - 0.5 * gap_after(w) + kEpsilon : s > end + kEpsilon))
        break;
      positions.push_back(s);
      s += gap_after(w);
      w *= step;
    }
  }

  result.arrangement_.path_ = path;
  result.arrangement_.closed_ = closed;
  result.arrangement_.rule_ = source.rule_;
  result.arrangement_.scale_step_ = step;
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const double scale = std::pow(step, static_cast<double>(k));
    const Affine motion =
        unit_motion(from, prototype->position_, to, positions[k], prototype->reference_, scale);
    for (std::size_t m : prototype->members_) {
      const EditElement& e = source.elements_[m];
      BrushCopy copy;
      copy.unit_ = k;
      copy.source_ = m;
      copy.transform_ = motion;
      copy.element_ = {e.centroid_ * motion, to.wrap(positions[k]), e.size_ * scale};
      result.copies_.push_back(copy);
      result.arrangement_.elements_.push_back(copy.element_);
    }
    if (prototype->members_.size() == 2) {
      const std::size_t last = result.copies_.size() - 1;
      result.pairs_.emplace_back(last - 1, last);
    }
  }
  result.arrangement_.pairs_ = result.pairs_;
  return result;
}

}  // namespace vecsym
