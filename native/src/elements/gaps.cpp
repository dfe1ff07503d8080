// Gap bridging (paper §5, §6; gaps.h): bridges between open run ends found through an rtree,
// chains of bridged curves joined into continuous curves, elements found on them and carried
// back to the original samples.
#include "vecsym/gaps.h"

#include "parallel.h"
#include "rtree.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <2geom/path.h>


namespace vecsym {
namespace {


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

/// Can the gap from a to b be bridged, and at what cost: the length of the curve that fills it,
/// the gap itself when it continues both end tangents, or the two legs to the corner where the
/// tangent lines meet when a corner was lost in it. Negative when it cannot be bridged.
double bridge_cost(const EndPoint& a, const EndPoint& b, double max_distance, double cos_angle) {
  const Point g = b.at_ - a.at_;
  const double d = Geom::L2(g);
  if (d > max_distance) return -1;
  if (d <= 1e-9 * max_distance) return 0;  // ends that touch
  const Point u = g / d;
  if (Geom::dot(a.out_, u) >= cos_angle && Geom::dot(b.out_, -u) >= cos_angle) return d;
  // A corner cut away: a.at_ + s·a.out_ = b.at_ + t·b.out_ with 0 ≤ s, t ≤ max_distance.
  const double det = Geom::cross(a.out_, b.out_);
  // Parallel tangents meet at no corner. Ends that touch up to the rounding of their coordinates
  // (clones placed by transforms meet ~1e-7 apart) and continue each other are one curve
  // whichever way the noise points the gap: the end of a star's spike and the start of the next.
  if (std::abs(det) < 1e-6) return d <= 1e-6 * max_distance && Geom::dot(a.out_, b.out_) < 0 ? d : -1;
  const double s = Geom::cross(g, b.out_) / det;
  const double t = Geom::cross(g, a.out_) / det;
  if (s >= 0 && t >= 0 && s <= max_distance && t <= max_distance) return s + t;
  return -1;
}

/// Lexicographic order of points: breaks ties without looking at drawing order.
bool point_less(Point a, Point b) { return std::tie(a[Geom::X], a[Geom::Y]) < std::tie(b[Geom::X], b[Geom::Y]); }

/// Per scene curve (of `curves`), its run in `samples`, or −1 (a curve with no samples).
std::vector<long> run_of_curves(const Samples& samples, std::size_t curves) {
  std::vector<long> out(curves, -1);
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r) out[samples.runs_[r].curve_] = long(r);
  return out;
}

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
    double cost_, length_;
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
      const double cost = bridge_cost(ea, eb, max_distance, cos_angle);
      if (cost < 0) continue;
      Point first = ea.at_, second = eb.at_;
      if (point_less(second, first)) std::swap(first, second);
      candidates.push_back({cost, gap, first, second, a, b});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.cost_ != y.cost_) return x.cost_ < y.cost_;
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

JoinedScene join_gaps(const Scene& scene, const Samples& samples, const std::vector<GapBridge>& bridges) {
  std::map<std::pair<std::uint32_t, bool>, RunEnd> partner;
  for (const GapBridge& b : bridges) {
    partner[{b.a_.run_, b.a_.at_end_}] = b.b_;
    partner[{b.b_.run_, b.b_.at_end_}] = b.a_;
  }
  const std::vector<long> run_of = run_of_curves(samples, scene.curves_.size());
  auto bridged = [&](std::uint32_t r) { return partner.count({r, false}) + partner.count({r, true}) > 0; };

  JoinedScene out;
  out.scene_ = scene;
  out.scene_.curves_.clear();
  std::vector<bool> done(samples.runs_.size(), false);
  // The chain from run `start`, leaving it through its end (`forward`) or its start, until an
  // unbridged end or back at `start` (then closed).
  auto chain = [&](std::uint32_t start, bool forward) {
    Geom::Path path;
    std::vector<std::size_t> pieces;
    bool closed = false;
    for (std::uint32_t r = start;;) {
      done[r] = true;
      const std::size_t c = samples.runs_[r].curve_;
      const Geom::Path piece = forward ? scene.curves_[c].path_ : scene.curves_[c].path_.reversed();
      if (pieces.empty()) {
        path = piece;
      } else {
        if (path.finalPoint() != piece.initialPoint()) path.appendNew<Geom::LineSegment>(piece.initialPoint());
        path.append(piece);
      }
      pieces.push_back(c);
      const auto it = partner.find({r, forward});
      if (it == partner.end()) break;
      if (it->second.run_ == start) {
        closed = true;
        break;
      }
      r = it->second.run_;
      forward = !it->second.at_end_;  // entering at its start: forwards
    }
    path.close(closed);
    const SceneCurve& first = scene.curves_[pieces.front()];
    out.scene_.curves_.push_back({path, first.node_, first.subpath_, closed});
    out.pieces_.push_back(pieces);
  };
  for (std::size_t c = 0; c < scene.curves_.size(); ++c) {
    const long r = run_of[c];
    if (r < 0 || samples.runs_[std::size_t(r)].closed_ || !bridged(std::uint32_t(r))) {  // kept as it is
      out.scene_.curves_.push_back(scene.curves_[c]);
      out.pieces_.push_back({c});
      continue;
    }
    if (done[std::size_t(r)]) continue;
    const std::uint32_t run = std::uint32_t(r);
    const bool start_free = !partner.count({run, false}), end_free = !partner.count({run, true});
    if (start_free || end_free) chain(run, start_free);  // a chain starts at a free end
  }
  for (std::uint32_t r = 0; r < samples.runs_.size(); ++r)  // what is left are cycles
    if (!done[r] && !samples.runs_[r].closed_ && bridged(r)) chain(r, true);
  // Longest curves first, ties by position: elements grow from the matches of the first samples
  // (§4.4 is greedy), and a motif's outline must take in its small parts whatever order the
  // pieces were drawn in.
  std::vector<double> length(out.scene_.curves_.size(), 0.0);
  std::vector<Point> corner(out.scene_.curves_.size(), Point(0, 0));
  for (std::size_t c = 0; c < out.scene_.curves_.size(); ++c) {
    for (std::size_t piece : out.pieces_[c])
      if (run_of[piece] >= 0) length[c] += samples.runs_[std::size_t(run_of[piece])].length_;
    if (const Geom::OptRect b = out.scene_.curves_[c].path_.boundsFast()) corner[c] = b->min();
  }
  std::vector<std::size_t> order(out.scene_.curves_.size());
  for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (length[a] != length[b]) return length[a] > length[b];
    return point_less(corner[a], corner[b]);
  });
  JoinedScene sorted;
  sorted.scene_ = out.scene_;
  sorted.scene_.curves_.clear();
  for (std::size_t c : order) {
    sorted.scene_.curves_.push_back(out.scene_.curves_[c]);
    sorted.pieces_.push_back(out.pieces_[c]);
  }
  return sorted;
}

namespace {

/// Elements found on the joined scene's samples `js`, described by the original samples again:
/// an element over a whole joined curve holds all samples of its pieces, one over part of it the
/// original samples nearest to its own (on those pieces).
void restore(Elements& elements, const JoinedScene& joined, const Samples& js, const Scene& scene,
             const Samples& original) {
  std::vector<std::pair<BPoint, std::uint32_t>> points;
  for (std::uint32_t k = 0; k < original.size(); ++k) points.emplace_back(BPoint(original.x_[k], original.y_[k]), k);
  const bgi::rtree<std::pair<BPoint, std::uint32_t>, bgi::rstar<16>> tree(points.begin(), points.end());
  const std::vector<long> run_of = run_of_curves(original, scene.curves_.size());

  for (Element& e : elements.elements_) {
    std::map<std::uint32_t, std::vector<std::size_t>> per_run;  // original run -> its samples in e
    for (const SampleRange& range : e.ranges_) {
      const SampleRun& run = js.runs_[range.run_];
      const std::vector<std::size_t>& pieces = joined.pieces_[run.curve_];
      if (range.begin_ == run.begin_ && range.end_ == run.end_) {
        for (std::size_t c : pieces) {
          if (run_of[c] < 0) continue;
          const SampleRun& o = original.runs_[std::size_t(run_of[c])];
          for (std::size_t k = o.begin_; k < o.end_; ++k) per_run[std::uint32_t(run_of[c])].push_back(k);
        }
        continue;
      }
      std::size_t k = range.begin_;  // to end_, wrapping past the run end on closed runs
      do {
        std::vector<std::pair<BPoint, std::uint32_t>> hits;
        tree.query(bgi::nearest(BPoint(js.x_[k], js.y_[k]), 16), std::back_inserter(hits));
        double best = INFINITY;
        long at = -1;
        for (const auto& [where, o] : hits) {
          const std::size_t c = original.runs_[original.run_[o]].curve_;
          if (std::find(pieces.begin(), pieces.end(), c) == pieces.end()) continue;
          const double d = Geom::distance(original.point(o), js.point(k));
          if (d < best || (d == best && long(o) < at)) best = d, at = long(o);
        }
        if (at >= 0) per_run[original.run_[std::size_t(at)]].push_back(std::size_t(at));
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

/// The original samples, for sampling the joined scene: the runs of the curves it keeps as they were.
EarlierSamples recurring_curves(const JoinedScene& joined, const Scene& scene, const Samples& original) {
  EarlierSamples out;
  out.samples_ = &original;
  const std::vector<long> run_of = run_of_curves(original, scene.curves_.size());
  for (std::size_t c = 0; c < joined.scene_.curves_.size(); ++c) {
    const std::vector<std::size_t>& pieces = joined.pieces_[c];
    const SceneCurve& now = joined.scene_.curves_[c];
    long run = -1;
    if (pieces.size() == 1) {
      const SceneCurve& before = scene.curves_[pieces.front()];
      if (now.closed_ == before.closed_ && now.path_ == before.path_) run = run_of[pieces.front()];
    }
    out.run_of_curve_.push_back(run);
  }
  return out;
}

/// The earlier matching of the original samples, for the joined scene's samples `js`: the runs of
/// the curves that `kept` (recurring_curves) names are the original ones when every field says so.
EarlierMatch shared_runs(const EarlierSamples& kept, const Samples& js, const std::vector<Match>& matches) {
  const Samples& original = *kept.samples_;
  EarlierMatch out;
  out.samples_ = &original;
  out.matches_ = &matches;
  out.same_.assign(js.size(), -1);
  if (js.spacing_ != original.spacing_ || js.scale_.scene_size_ != original.scale_.scene_size_) return out;
  for (const SampleRun& run : js.runs_) {
    if (kept.run_of_curve_[run.curve_] < 0) continue;
    const SampleRun& o = original.runs_[std::size_t(kept.run_of_curve_[run.curve_])];
    if (o.size() != run.size() || o.closed_ != run.closed_ || o.length_ != run.length_) continue;
    using Field = std::vector<double> Samples::*;
    bool same = true;
    for (std::size_t k = 0; k < run.size() && same; ++k) {
      const std::size_t a = run.begin_ + k, b = o.begin_ + k;
      for (Field field : {&Samples::x_, &Samples::y_, &Samples::nx_, &Samples::ny_, &Samples::curvature_,
                                &Samples::curvature_slope_, &Samples::weight_, &Samples::arclen_, &Samples::turn_,
                                &Samples::in_x_, &Samples::in_y_, &Samples::out_x_, &Samples::out_y_})
        same = same && (js.*field)[a] == (original.*field)[b];
      same = same && js.flags_[a] == original.flags_[b];
    }
    if (!same) continue;
    for (std::size_t k = 0; k < run.size(); ++k) out.same_[run.begin_ + k] = long(o.begin_ + k);
  }
  return out;
}

}  // namespace

std::vector<GapBridge> gap_bridges(const Samples& samples, const ElementOptions& options) {
  if (!options.bridge_gaps_ || samples.size() == 0) return {};
  return find_gap_bridges(samples, samples.scale_.length(options.gap_distance_), options.gap_angle_);
}

std::vector<std::pair<std::size_t, std::size_t>> bridged_curves(const Samples& samples,
                                                                 const std::vector<GapBridge>& bridges) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const GapBridge& b : bridges) {
    const std::size_t x = samples.runs_[b.a_.run_].curve_, y = samples.runs_[b.b_.run_].curve_;
    out.push_back({std::min(x, y), std::max(x, y)});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Elements find_elements_across_gaps(const Scene& scene, const Samples& samples, const std::vector<Match>& matches,
                                   const DetectOptions& options) {
  const ElementOptions& eo = options.element_;
  const std::vector<GapBridge> bridges = gap_bridges(samples, eo);
  const int threads = effective_threads(options.threads_);
  if (bridges.empty()) return find_elements(scene, samples, matches, eo, threads);
  const JoinedScene joined = join_gaps(scene, samples, bridges);
  // All of it joined into one closed outline (a star drawn as clones of its spikes, or as its
  // edges): find_elements pairs no two pieces of one closed outline without outline_pieces_, so
  // sampling and matching it again would find nothing.
  if (!eo.outline_pieces_ && joined.scene_.curves_.size() == 1 && joined.scene_.curves_.front().closed_) return {};
  const EarlierSamples kept = recurring_curves(joined, scene, samples);
  const Samples js = sample(joined.scene_, options.sample_, threads, kept);
  const std::vector<Match> jm = match(js, options.match_, threads, shared_runs(kept, js, matches));
  Elements out = find_elements(joined.scene_, js, jm, eo, threads);
  restore(out, joined, js, scene, samples);
  return out;
}

}  // namespace vecsym
