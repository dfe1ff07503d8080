// detect_unwarped(): paper §4.8 as a pipeline stage (pipeline.h). Findings in the straightened
// space are carried back into the document: elements by their sources, centroids and paths
// through PathFrame::to_plane.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "vecsym/curve_length.h"
#include "vecsym/gaps.h"
#include "vecsym/pipeline.h"
#include "vecsym/smooth_path.h"

#include "parallel.h"

#include <2geom/transforms.h>

namespace vecsym {
namespace {

using SourceKey = std::set<std::pair<std::size_t, int>>;

/// A drawn curve within this many element sizes of every centroid is the curve an arrangement
/// follows (drawn_path()).
constexpr double kOnCurve = 0.5;

SourceKey key_of(const Element& e) {
  SourceKey k;
  for (const SourceRef& r : e.sources_)
    for (int s : r.subpaths_) k.insert({r.node_, s});
  return k;
}

double element_size(const Element& e) { return std::max(e.bbox_.width(), e.bbox_.height()); }

/// Bounding box of whole source subpaths in the document, or nothing when not whole.
Geom::OptRect source_bounds(const Scene& scene, const SourceKey& key) {
  Geom::OptRect box;
  for (const SceneCurve& c : scene.curves_)
    if (key.count({c.node_, c.subpath_})) box.unionWith(c.path_.boundsExact());
  return box;
}

/// Were all the curves of `key` carried into straightened space rigidly (unwarp_scene)? Stretches
/// of longer curves are bent by the straightening; elements made of them are not the document's.
bool carried_rigidly(const Scene& scene, const SourceKey& key, double rigid_extent) {
  for (const SceneCurve& c : scene.curves_) {
    if (!key.count({c.node_, c.subpath_})) continue;
    const Geom::OptRect b = c.path_.boundsFast();
    if (!b || std::max(b->width(), b->height()) > rigid_extent) return false;
  }
  return true;
}

/// The path of a straightened arrangement, carried back: points along it mapped to the plane.
Geom::Path map_path_back(const Geom::Path& flat, const PathFrame& frame, double step) {
  std::vector<Point> pts;
  for (const Geom::Curve& c : flat) {
    const int n = std::max(2, static_cast<int>(curve_length(c, 0.01 * step) / step));
    for (int k = pts.empty() ? 0 : 1; k <= n; ++k) pts.push_back(frame.to_plane(c.pointAt(double(k) / n)));
  }
  if (pts.size() < 2) pts = {frame.to_plane(flat.initialPoint()), frame.to_plane(flat.finalPoint())};
  return catmull_rom_path(pts, flat.closed());
}

/// The rigid move that carried an element centred at `flat` (straightened space) out of the
/// document (unwarp_scene): its centroid to (s, d), turned by minus the tangent angle at s.
Affine carried_by(const PathFrame& frame, Point flat) {
  const Point t = frame.tangent(flat.x());
  return Geom::Translate(-frame.to_plane(flat)) * Geom::Rotate(Point(t.x(), -t.y())) * Geom::Translate(flat);
}

/// A drawn curve that the arrangement follows, e.g. the stem under its leaves: at least as long
/// as most of the arrangement path and within `reach` of every centroid, the nearest such curve
/// (rms distance) when there are several. The path through the centroids only approximates the
/// curve the elements were placed along: it cuts corners, and where centroids sit ahead of their
/// place along the tangent its normals tilt by that offset times the curvature, which shifts a
/// row one or two element sizes away by tens of percent of its spacing. When the art draws the
/// curve, §4.8 straightens along it.
template <class Excluded>
std::optional<Geom::Path> drawn_path(const Scene& scene, const Excluded& excluded, const std::vector<Point>& centroids,
                                     double path_length, double reach, double step) {
  std::optional<Geom::Path> best;
  double best_rms = INFINITY;
  for (const SceneCurve& c : scene.curves_) {
    if (excluded(c)) continue;
    Geom::OptRect box = c.path_.boundsFast();
    if (!box) continue;
    box->expandBy(reach);
    if (!std::all_of(centroids.begin(), centroids.end(), [&](Point p) { return box->contains(p); })) continue;
    const PathFrame frame(c.path_, step);
    if (frame.length() < 0.8 * path_length) continue;
    double sum = 0, worst = 0;
    for (Point p : centroids) {
      const Point q = frame.to_straight(p);
      const bool beyond = q.x() < 0 || q.x() > frame.length();
      const double d = beyond ? INFINITY : std::abs(q.y());
      worst = std::max(worst, d);
      sum += d * d;
    }
    const double rms = std::sqrt(sum / double(centroids.size()));
    if (worst <= reach && rms < best_rms) {
      best_rms = rms;
      best = c.path_;
    }
  }
  return best;
}

/// The document's elements, carried into the straightened space of `frame` (§4.8 without
/// re-detection, UnwarpOptions::redetect_ off). An element is carried when it is not excluded,
/// its centroid lies in the band and it is at most `rigid_extent` across: it moves rigidly, its
/// centroid to (s, d) and its orientation along the tangent at s, as unwarp_scene() moves its
/// curves. Rigid moves keep every shape, so these are the elements that re-detection in the
/// band finds among rigidly carried curves, the only ones whose findings map back. Indices stay
/// those of the document; classes list only the carried elements.
/// `bounds` holds the frame's polyline (the bounds of the path it was made from). A carried
/// centroid lies within √2·band of that polyline: within band of it beside the path, or within
/// band along and band across the end tangent beyond an end. So a centroid more than 2·band from
/// `bounds` is not carried, and is skipped without projecting it (arrangements × elements
/// projections made un-warping quadratic).
/// Only what find_arrangements() reads is carried: an element's curves and sources (ranges_,
/// sources_) stay in the document, so the copy per arrangement allocates nothing for them.
Elements carried_elements(const Elements& doc, const std::vector<bool>& excluded, const PathFrame& frame,
                          const Geom::OptRect& bounds, double band, double rigid_extent) {
  Elements flat;
  flat.classes_ = doc.classes_;
  for (ElementClass& c : flat.classes_) c.elements_.clear();
  flat.elements_.resize(doc.elements_.size());
  for (std::size_t i = 0; i < doc.elements_.size(); ++i) {
    const Element& e = doc.elements_[i];
    Element& f = flat.elements_[i];
    f.centroid_ = e.centroid_;
    f.length_ = e.length_;
    f.bbox_ = e.bbox_;
    f.signature_min_ = e.signature_min_;
    f.signature_max_ = e.signature_max_;
    f.normal_sum_ = e.normal_sum_;
    f.class_ = e.class_;
    f.frame_ = e.frame_;
    f.from_prototype_ = e.from_prototype_;
    f.whole_subpaths_ = e.whole_subpaths_;
    f.members_ = e.members_;
  }
  for (std::size_t i = 0; i < doc.elements_.size(); ++i) {
    const Element& e = doc.elements_[i];
    if (excluded[i] || element_size(e) > rigid_extent) continue;
    if (bounds && Geom::distance(e.centroid_, *bounds) > 2 * band) continue;
    const Point q = frame.to_straight(e.centroid_);
    if (!(std::abs(q.y()) <= band && q.x() >= -band && q.x() <= frame.length() + band)) continue;
    const Affine carried = carried_by(frame, q);
    Element& f = flat.elements_[i];
    f.centroid_ = q;
    f.from_prototype_ = e.from_prototype_ * carried;
    f.frame_ = frame_from_affine(f.from_prototype_);
    f.normal_sum_ = e.normal_sum_ * carried.withoutTranslation();
    Geom::Rect box(e.bbox_.corner(0) * carried, e.bbox_.corner(2) * carried);
    box.expandTo(e.bbox_.corner(1) * carried);
    box.expandTo(e.bbox_.corner(3) * carried);
    f.bbox_ = box;
    flat.classes_[e.class_].elements_.push_back(i);
  }
  return flat;
}

}  // namespace

void detect_unwarped(Detection& d, const DetectOptions& options, const Deadline& deadline) {
  const Scene& scene = d.scene_;
  const std::size_t primary = d.arrangements_.size();
  std::size_t next_id = primary;
  for (const Arrangement& a : d.arrangements_) next_id += a.merged_from_.size();
  std::map<SourceKey, std::size_t> known;
  for (std::size_t i = 0; i < d.elements_.elements_.size(); ++i) known.emplace(key_of(d.elements_.elements_[i]), i);
  // The document elements' source keys, made once: straightening reads every one of them for
  // every arrangement. Carrying back appends elements (redetect_), so it grows before each batch.
  std::vector<SourceKey> keys;
  auto extend_keys = [&] {
    for (std::size_t i = keys.size(); i < d.elements_.elements_.size(); ++i) keys.push_back(key_of(d.elements_.elements_[i]));
  };

  // Un-warping one arrangement has two parts. Straightening (the frame, the elements in the
  // straightened space and the arrangements found there) reads only what the stages before
  // found, unless redetect_ is on: then the elements carried back by one arrangement are known
  // to the next. Carrying back changes the detection and runs in arrangement order. So without
  // redetect_ the straightening of a batch of arrangements runs on all threads, each into its
  // own slot, and the batch is then carried back in order: the same result as one by one. A
  // batch, not all at once: each holds a copy of the elements (N = 3000: 539 arrangements).
  struct Straightened {
    std::optional<PathFrame> frame;
    double step = 0.0, rigid_extent = 0.0;
    Elements elements;
    std::vector<std::optional<std::size_t>> doc_of;  // straightened element -> document element
    std::vector<Arrangement> found;
  };
  auto straighten = [&](std::size_t ai) -> std::optional<Straightened> {
    const Arrangement& base = d.arrangements_[ai];
    if (base.path_.empty() || base.elements_.size() < 2) return std::nullopt;
    double size = 0;
    for (std::size_t e : base.elements_) size += element_size(d.elements_.elements_[e]);
    size /= static_cast<double>(base.elements_.size());
    const double band = options.unwarp_.band_ * size;
    const double rigid_extent = options.unwarp_.rigid_ * size;
    const double step = std::max(d.samples_.spacing_ * options.unwarp_.resolution_, 1e-9 * scene.size_);
    // The band without the arrangement's own curves: they would only be found again.
    SourceKey own;
    std::vector<Point> centroids;
    for (std::size_t e : base.elements_) {
      const Element& el = d.elements_.elements_[e];
      centroids.push_back(el.centroid_);
      if (el.whole_subpaths_) for (const auto& k : keys[e]) own.insert(k);
    }
    auto is_own = [&](const SceneCurve& c) { return own.count({c.node_, c.subpath_}) > 0; };
    const PathFrame centroid_frame(base.path_, step);
    const std::optional<Geom::Path> drawn =
        drawn_path(scene, is_own, centroids, centroid_frame.length(), kOnCurve * size, step);
    Straightened out;
    out.step = step;
    out.rigid_extent = rigid_extent;
    out.frame.emplace(drawn ? PathFrame(*drawn, step) : centroid_frame);
    const PathFrame& frame = *out.frame;
    const Geom::OptRect frame_bounds = drawn ? drawn->boundsFast() : base.path_.boundsFast();

    // What the straightened space holds: the document's elements carried rigidly, or (redetect_)
    // the elements found again on the straightened curves.
    Elements& elements = out.elements;
    std::vector<std::optional<std::size_t>>& doc_of = out.doc_of;
    if (options.unwarp_.redetect_) {
      Scene source = scene;
      source.curves_.erase(std::remove_if(source.curves_.begin(), source.curves_.end(), is_own), source.curves_.end());
      const Scene flat = unwarp_scene(source, frame, band, step, rigid_extent);
      if (flat.curves_.empty()) return std::nullopt;
      const Samples samples = sample(flat, options.sample_);
      const std::vector<Match> matches = match(samples, options.match_);
      elements = find_elements_across_gaps(flat, samples, matches, options);
      for (const Element& ue : elements.elements_) {
        // Elements made of curves the straightening bent are not the document's.
        const SourceKey key = key_of(ue);
        if (!carried_rigidly(scene, key, rigid_extent)) {
          doc_of.push_back(std::nullopt);
          continue;
        }
        const auto it = known.find(key);
        doc_of.push_back(it != known.end() ? std::optional<std::size_t>(it->second) : std::nullopt);
      }
    } else {
      std::vector<bool> excluded(d.elements_.elements_.size(), false);
      for (std::size_t i = 0; i < excluded.size(); ++i)
        excluded[i] = std::any_of(keys[i].begin(), keys[i].end(), [&](const auto& k) { return own.count(k) > 0; });
      for (std::size_t e : base.elements_) excluded[e] = true;
      elements = carried_elements(d.elements_, excluded, frame, frame_bounds, band, rigid_extent);
      for (std::size_t i = 0; i < elements.elements_.size(); ++i) doc_of.push_back(i);
    }
    out.found = find_arrangements(elements, options.arrangement_, scene.size_);
    return out;
  };
  auto carry_back = [&](Straightened& st) {
    const PathFrame& frame = *st.frame;
    const double step = st.step, rigid_extent = st.rigid_extent;
    Elements& elements = st.elements;
    std::vector<std::optional<std::size_t>>& doc_of = st.doc_of;
    std::vector<Arrangement>& found = st.found;

    std::map<std::size_t, std::size_t> class_map;  // straightened class -> document class
    std::map<std::size_t, Affine> prototype_flat;    // document class -> M_first · F(first)⁻¹
    for (Arrangement& f : found) {
      if (f.unwarped_) continue;
      const bool bent = std::any_of(f.elements_.begin(), f.elements_.end(), [&](std::size_t fe) {
        return options.unwarp_.redetect_ && !carried_rigidly(scene, key_of(elements.elements_[fe]), rigid_extent);
      });
      if (bent) continue;
      // Carry the elements back.
      std::vector<std::size_t> doc_elements;
      bool all_known = true;
      for (std::size_t fe : f.elements_) {
        if (!doc_of[fe])  // found again by an earlier arrangement of this path
          if (auto it = known.find(key_of(elements.elements_[fe])); it != known.end()) doc_of[fe] = it->second;
        if (doc_of[fe]) {
          doc_elements.push_back(*doc_of[fe]);
          continue;
        }
        const Element& ue = elements.elements_[fe];
        const SourceKey key = key_of(ue);
        all_known = false;
        Element e = ue;
        e.centroid_ = frame.to_plane(ue.centroid_);
        e.normal_sum_ = ue.normal_sum_;
        Geom::OptRect box = ue.whole_subpaths_ ? source_bounds(scene, key) : Geom::OptRect();
        if (!box) {
          Geom::Rect r(frame.to_plane(ue.bbox_.corner(0)), frame.to_plane(ue.bbox_.corner(2)));
          r.expandTo(frame.to_plane(ue.bbox_.corner(1)));
          r.expandTo(frame.to_plane(ue.bbox_.corner(3)));
          box = r;
        }
        e.bbox_ = *box;
        // Frames relative to the document class's prototype, the first element carried back:
        // doc(e) = doc(first) · M_first · F(first)⁻¹ · F(e) · M_e⁻¹, M the moves into flat space.
        const Affine carried = carried_by(frame, ue.centroid_);
        auto [cls, inserted] = class_map.emplace(ue.class_, d.elements_.classes_.size());
        if (inserted) {
          ElementClass added;
          added.prototype_ = d.elements_.elements_.size();
          d.elements_.classes_.push_back(added);
          prototype_flat[cls->second] = carried * ue.from_prototype_.inverse();
        }
        e.from_prototype_ = prototype_flat[cls->second] * ue.from_prototype_ * carried.inverse();
        e.frame_ = frame_from_affine(e.from_prototype_);
        e.class_ = cls->second;
        d.elements_.classes_[e.class_].elements_.push_back(d.elements_.elements_.size());
        known.emplace(key, d.elements_.elements_.size());
        doc_elements.push_back(d.elements_.elements_.size());
        d.elements_.elements_.push_back(e);
      }
      // Pieces of one long curve (a drawn stem) carry back to one element: an arrangement holds
      // each element once.
      if (std::set<std::size_t>(doc_elements.begin(), doc_elements.end()).size() < doc_elements.size()) continue;
      // Nothing new when an existing arrangement already holds most of these elements.
      if (all_known) {
        bool covered = false;
        for (const Arrangement& x : d.arrangements_) {
          std::size_t inside = 0;
          for (std::size_t e : doc_elements)
            inside += std::count(x.elements_.begin(), x.elements_.end(), e) > 0;
          if (inside >= 0.8 * doc_elements.size()) covered = true;
        }
        if (covered) continue;
      }
      Arrangement out = f;
      out.elements_ = doc_elements;
      std::map<std::size_t, std::size_t> to_doc;
      for (std::size_t k = 0; k < f.elements_.size(); ++k) to_doc[f.elements_[k]] = doc_elements[k];
      out.pairs_.clear();
      for (auto [p, q] : f.pairs_)
        if (to_doc.count(p) && to_doc.count(q)) out.pairs_.push_back({to_doc[p], to_doc[q]});
      out.path_ = map_path_back(f.path_, frame, step);
      out.kind_ = ArrangementKind::kCurvilinear;
      out.unwarped_ = true;
      out.id_ = "a" + std::to_string(++next_id);
      for (std::string& m : out.merged_from_) m = "a" + std::to_string(++next_id);
      // Positions along the carried-back path.
      const PathFrame out_frame(out.path_, step);
      out.positions_.clear();
      for (std::size_t e : out.elements_) out.positions_.push_back(out_frame.to_straight(d.elements_.elements_[e].centroid_).x());
      d.arrangements_.push_back(out);
    }
  };

  // lib2geom fills a path's bounds cache on first use, in data that copies of the path share
  // (see scan()): fill it here, before threads read the arrangements' paths.
  for (std::size_t ai = 0; ai < primary; ++ai) d.arrangements_[ai].path_.boundsFast();
  const bool batched = !options.unwarp_.redetect_;
  const std::size_t batch = batched ? 8 * std::size_t(effective_threads(options.threads_)) : 1;
  for (std::size_t first = 0; first < primary; first += batch) {
    const std::size_t last = std::min(primary, first + batch);
    extend_keys();
    std::vector<std::optional<Straightened>> straightened(last - first);
    std::vector<char> reached(last - first, 0);
    auto run = [&](std::size_t k) {
      if (deadline.expired()) return;
      reached[k] = 1;
      straightened[k] = straighten(first + k);
    };
    if (batched) parallel_for(last - first, effective_threads(options.threads_), run);
    for (std::size_t ai = first; ai < last; ++ai) {
      if (!batched) run(ai - first);
      if (!reached[ai - first]) {
        d.stopped_at_ = "unwarp";
        return;
      }
      if (straightened[ai - first]) carry_back(*straightened[ai - first]);
    }
  }
}

}  // namespace vecsym
