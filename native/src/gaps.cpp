// Gap bridging (paper §5, §6; gaps.h): bridges between open run ends found through an rtree,
// chains of bridged runs joined into single runs, and elements carried back to the original
// samples.
#include "vecsym/gaps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace vecsym {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

/// An open end: where it is and the direction in which its curve leaves it.
struct EndPoint {
  RunEnd end_;
  Point at_, out_;
};

std::size_t end_sample(const Samples& s, const RunEnd& e) {
  const SampleRun& run = s.runs_[e.run_];
  return e.at_end_ ? run.end_ - 1 : run.begin_;
}

/// Unit tangent of sample i in the direction of travel (the normal is to its left).
Point tangent_of(const Samples& s, std::size_t i) { return Point(s.ny_[i], -s.nx_[i]); }

/// Does the gap from a to b continue both curves, or hide a corner that both tangents reach?
bool bridgeable(const EndPoint& a, const EndPoint& b, double max_distance, double cos_angle) {
  const Point g = b.at_ - a.at_;
  const double d = Geom::L2(g);
  if (d > max_distance) return false;
  if (d <= 1e-9 * max_distance) return true;  // ends that touch
  const Point u = g / d;
  if (Geom::dot(a.out_, u) >= cos_angle && Geom::dot(b.out_, -u) >= cos_angle) return true;
  // A corner cut away: a.at_ + s·a.out_ = b.at_ + t·b.out_ with 0 ≤ s, t ≤ max_distance.
  const double det = Geom::cross(a.out_, b.out_);
  if (std::abs(det) < 1e-6) return false;
  const double s = Geom::cross(g, b.out_) / det;
  const double t = Geom::cross(g, a.out_) / det;
  return s >= 0 && t >= 0 && s <= max_distance && t <= max_distance;
}

/// Lexicographic order of points: breaks ties without looking at drawing order.
bool point_less(Point a, Point b) { return std::tie(a[Geom::X], a[Geom::Y]) < std::tie(b[Geom::X], b[Geom::Y]); }

}  // namespace

std::vector<GapBridge> find_gap_bridges(const Samples& samples, double max_distance, double max_angle_deg) {
  std::vector<EndPoint> ends;
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r) {
    const SampleRun& run = samples.runs_[r];
    if (run.closed_ || run.size() < 2) continue;
    for (bool at_end : {false, true}) {
      const RunEnd e{r, at_end};
      const std::size_t i = end_sample(samples, e);
      const Point t = tangent_of(samples, i);
      ends.push_back({e, samples.point(i), at_end ? t : -t});
    }
  }
  if (ends.empty() || !(max_distance > 0)) return {};
  std::vector<std::pair<BPoint, std::size_t>> points;
  for (std::size_t k = 0; k < ends.size(); ++k) points.emplace_back(BPoint(ends[k].at_.x(), ends[k].at_.y()), k);
  const bgi::rtree<std::pair<BPoint, std::size_t>, bgi::rstar<16>> tree(points.begin(), points.end());
  const double cos_angle = std::cos(max_angle_deg * kDegree);

  struct Candidate {
    double length_;
    Point first_, second_;  ///< the two end positions, first_ ≤ second_
    std::size_t a_, b_;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < ends.size(); ++a) {
    const Point p = ends[a].at_;
    const BBox box(BPoint(p.x() - max_distance, p.y() - max_distance), BPoint(p.x() + max_distance, p.y() + max_distance));
    std::vector<std::pair<BPoint, std::size_t>> hits;
    tree.query(bgi::intersects(box), std::back_inserter(hits));
    for (const auto& [where, b] : hits) {
      if (b <= a) continue;  // each pair once
      const EndPoint &ea = ends[a], &eb = ends[b];
      // Both ends of one run close it only when the run is much longer than the gap.
      const double gap = Geom::distance(ea.at_, eb.at_);
      if (ea.end_.run_ == eb.end_.run_ && samples.runs_[ea.end_.run_].length_ <= 4 * gap) continue;
      if (!bridgeable(ea, eb, max_distance, cos_angle)) continue;
      Point first = ea.at_, second = eb.at_;
      if (point_less(second, first)) std::swap(first, second);
      candidates.push_back({gap, first, second, a, b});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.length_ != y.length_) return x.length_ < y.length_;
    if (x.first_ != y.first_) return point_less(x.first_, y.first_);
    return point_less(x.second_, y.second_);
  });
  std::vector<bool> taken(ends.size(), false);
  std::vector<GapBridge> out;
  for (const Candidate& c : candidates) {
    if (taken[c.a_] || taken[c.b_]) continue;
    taken[c.a_] = taken[c.b_] = true;
    out.push_back({ends[c.a_].end_, ends[c.b_].end_, c.length_});
  }
  return out;
}

BridgedSamples join_bridged(const Samples& samples, const std::vector<GapBridge>& bridges) {
  std::map<std::pair<std::uint32_t, bool>, RunEnd> partner;
  for (const GapBridge& b : bridges) {
    partner[{b.a_.run_, b.a_.at_end_}] = b.b_;
    partner[{b.b_.run_, b.b_.at_end_}] = b.a_;
  }
  auto bridged = [&](std::uint32_t run, bool at_end) { return partner.count({run, at_end}) > 0; };

  BridgedSamples out;
  Samples& j = out.samples_;
  j.spacing_ = samples.spacing_;
  j.scale_ = samples.scale_;
  out.joined_.assign(samples.size(), 0);
  const std::size_t n = samples.size();
  for (auto* v : {&j.x_, &j.y_, &j.nx_, &j.ny_, &j.curvature_, &j.curvature_slope_, &j.weight_, &j.arclen_, &j.turn_})
    v->reserve(n);

  // Appends original run `r`, forwards or backwards, `gap` past the arc length reached so far.
  auto append = [&](std::uint32_t r, bool forward, double base) {
    const SampleRun& run = samples.runs_[r];
    const double first = samples.arclen_[run.begin_], last = samples.arclen_[run.end_ - 1];
    const double sign = forward ? 1.0 : -1.0;
    for (std::size_t step = 0; step < run.size(); ++step) {
      const std::size_t k = forward ? run.begin_ + step : run.end_ - 1 - step;
      out.joined_[k] = static_cast<std::uint32_t>(j.x_.size());
      out.original_.push_back(static_cast<std::uint32_t>(k));
      j.x_.push_back(samples.x_[k]);
      j.y_.push_back(samples.y_[k]);
      j.nx_.push_back(sign * samples.nx_[k]);
      j.ny_.push_back(sign * samples.ny_[k]);
      j.curvature_.push_back(sign * samples.curvature_[k]);
      j.curvature_slope_.push_back(samples.curvature_slope_[k]);  // dκ/ds keeps its sign reversed
      j.weight_.push_back(samples.weight_[k]);
      j.arclen_.push_back(base + (forward ? samples.arclen_[k] - first : last - samples.arclen_[k]));
      j.turn_.push_back(sign * samples.turn_[k]);
      j.flags_.push_back(samples.flags_[k]);
      j.run_.push_back(static_cast<std::uint32_t>(j.runs_.size()));
    }
  };
  std::vector<bool> done(samples.runs_.size(), false);
  // A chain from run `start` traversed in direction `forward`, until an unbridged end or back at
  // the start (then closed).
  auto chain = [&](std::uint32_t start, bool forward) {
    SampleRun joined;
    joined.begin_ = j.x_.size();
    joined.curve_ = samples.runs_[start].curve_;
    std::uint32_t r = start;
    double base = 0.0;
    while (true) {
      done[r] = true;
      if (j.x_.size() > joined.begin_)
        base = j.arclen_.back() + Geom::distance(Point(j.x_.back(), j.y_.back()),
                                                  samples.point(forward ? samples.runs_[r].begin_ : samples.runs_[r].end_ - 1));
      append(r, forward, base);
      const auto it = partner.find({r, forward});  // leaving through the end (forward) or the start
      if (it == partner.end()) break;
      const RunEnd next = it->second;
      if (next.run_ == start && done[next.run_]) {
        joined.closed_ = true;
        break;
      }
      r = next.run_;
      forward = !next.at_end_;  // entering at its start: forwards
    }
    joined.end_ = j.x_.size();
    const Point back(j.x_.back(), j.y_.back()), front(j.x_[joined.begin_], j.y_[joined.begin_]);
    joined.length_ = j.arclen_.back() + (joined.closed_ ? Geom::distance(back, front) : 0.0);
    j.runs_.push_back(joined);
  };
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r) {
    if (done[r]) continue;
    const SampleRun& run = samples.runs_[r];
    const bool start_bridged = !run.closed_ && bridged(r, false), end_bridged = !run.closed_ && bridged(r, true);
    if (run.closed_ || (!start_bridged && !end_bridged)) {  // copied as it is
      done[r] = true;
      const std::size_t begin = j.x_.size();
      append(r, true, samples.arclen_[run.begin_]);
      SampleRun copy = run;
      copy.begin_ = begin;
      copy.end_ = j.x_.size();
      j.runs_.push_back(copy);
    } else if (!start_bridged || !end_bridged) {  // one end free: a chain starts here
      chain(r, end_bridged);
    }
  }
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r)  // what is left are cycles
    if (!done[r]) chain(r, true);
  return out;
}

std::vector<Match> BridgedSamples::carry(const std::vector<Match>& matches) const {
  std::vector<Match> out = matches;
  for (Match& m : out) {
    m.i_ = joined_[m.i_];
    m.j_ = joined_[m.j_];
  }
  return out;
}

void BridgedSamples::restore(Elements& elements, const Scene& scene, const Samples& original) const {
  for (Element& e : elements.elements_) {
    // The original samples of the element, per original run.
    std::map<std::uint32_t, std::vector<std::size_t>> per_run;
    for (const SampleRange& range : e.ranges_) {
      const SampleRun& run = samples_.runs_[range.run_];
      std::size_t k = range.begin_;  // to end_, wrapping past the run end on closed runs
      do {
        per_run[original.run_[original_[k]]].push_back(original_[k]);
        if (++k == range.end_) break;
        if (k == run.end_) k = run.begin_;
      } while (k != range.begin_);
    }
    e.ranges_.clear();
    e.sources_.clear();
    e.whole_subpaths_ = true;
    std::map<std::size_t, std::set<int>> sources;
    for (auto& [r, members] : per_run) {
      const SampleRun& run = original.runs_[r];
      const SceneCurve& curve = scene.curves_[run.curve_];
      sources[curve.node_].insert(curve.subpath_);
      std::sort(members.begin(), members.end());
      members.erase(std::unique(members.begin(), members.end()), members.end());
      if (members.size() == run.size()) {
        e.ranges_.push_back({r, run.begin_, run.end_});
        continue;
      }
      e.whole_subpaths_ = false;
      // Maximal stretches of consecutive samples; on a closed run the last one may wrap into the first.
      std::vector<SampleRange> stretches;
      for (std::size_t k = 0; k < members.size(); ++k) {
        if (k == 0 || members[k] != members[k - 1] + 1)
          stretches.push_back({r, members[k], members[k] + 1});
        else
          stretches.back().end_ = members[k] + 1;
      }
      if (run.closed_ && stretches.size() > 1 && stretches.front().begin_ == run.begin_ &&
          stretches.back().end_ == run.end_) {
        stretches.front().begin_ = stretches.back().begin_;
        stretches.pop_back();
      }
      e.ranges_.insert(e.ranges_.end(), stretches.begin(), stretches.end());
    }
    for (const auto& [node, subs] : sources) e.sources_.push_back({node, {subs.begin(), subs.end()}});
  }
}

}  // namespace vecsym
