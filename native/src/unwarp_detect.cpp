// detect_unwarped(): paper §4.8 as a pipeline stage (pipeline.h). Findings in the straightened
// space are carried back into the document: elements by their sources, centroids and paths
// through PathFrame::to_plane.
#include <algorithm>
#include <map>
#include <set>

#include "vecsym/pipeline.h"
#include "vecsym/smooth_path.h"

namespace vecsym {
namespace {

using SourceKey = std::set<std::pair<std::size_t, int>>;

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

/// The path of a straightened arrangement, carried back: points along it mapped to the plane.
Geom::Path map_path_back(const Geom::Path& flat, const PathFrame& frame, double step) {
  std::vector<Point> pts;
  for (const Geom::Curve& c : flat) {
    const int n = std::max(2, static_cast<int>(c.length(0.01 * step) / step));
    for (int k = pts.empty() ? 0 : 1; k <= n; ++k) pts.push_back(frame.to_plane(c.pointAt(double(k) / n)));
  }
  if (pts.size() < 2) pts = {frame.to_plane(flat.initialPoint()), frame.to_plane(flat.finalPoint())};
  return catmull_rom_path(pts, flat.closed());
}

double tangent_angle_deg(const PathFrame& frame, double s) {
  Point t = frame.tangent(s);
  return std::atan2(t.y(), t.x()) / kDegree;
}

}  // namespace

void detect_unwarped(Detection& d, const DetectOptions& options, const Deadline& deadline) {
  const Scene& scene = d.scene_;
  const std::size_t primary = d.arrangements_.size();
  std::size_t next_id = primary;
  for (const Arrangement& a : d.arrangements_) next_id += a.merged_from_.size();
  std::map<SourceKey, std::size_t> known;
  for (std::size_t i = 0; i < d.elements_.elements_.size(); ++i) known.emplace(key_of(d.elements_.elements_[i]), i);

  for (std::size_t ai = 0; ai < primary; ++ai) {
    if (deadline.expired()) {
      d.stopped_at_ = "unwarp";
      break;
    }
    const Arrangement base = d.arrangements_[ai];  // copy: d.arrangements_ grows below
    if (base.path_.empty() || base.elements_.size() < 2) continue;
    double size = 0;
    for (std::size_t e : base.elements_) size += element_size(d.elements_.elements_[e]);
    size /= static_cast<double>(base.elements_.size());
    const double band = options.unwarp_.band_ * size;
    const double step = std::max(d.samples_.spacing_ * options.unwarp_.resolution_, 1e-9 * scene.size_);
    const PathFrame frame(base.path_, step);

    // The band without the arrangement's own curves: they would only be found again.
    Scene source = scene;
    SourceKey own;
    for (std::size_t e : base.elements_) {
      const Element& el = d.elements_.elements_[e];
      if (el.whole_subpaths_) for (const auto& k : key_of(el)) own.insert(k);
    }
    source.curves_.erase(std::remove_if(source.curves_.begin(), source.curves_.end(),
                                        [&](const SceneCurve& c) { return own.count({c.node_, c.subpath_}) > 0; }),
                         source.curves_.end());
    Scene flat = unwarp_scene(source, frame, band, step);
    if (flat.curves_.empty()) continue;

    const Samples samples = sample(flat, options.sample_);
    const std::vector<Match> matches = match(samples, options.match_);
    const std::vector<Symmetry> symmetries = detect_symmetries(flat, samples, matches, options.symmetry_);
    const Elements elements = find_elements(flat, samples, matches, symmetries, options.element_);
    std::vector<Arrangement> found = find_arrangements(elements, options.arrangement_, scene.size_);

    std::map<std::size_t, std::size_t> class_map;  // straightened class -> document class
    for (Arrangement& f : found) {
      if (f.unwarped_) continue;
      // Carry the elements back.
      std::vector<std::size_t> doc_elements;
      bool all_known = true;
      for (std::size_t fe : f.elements_) {
        const Element& ue = elements.elements_[fe];
        SourceKey key = key_of(ue);
        auto it = known.find(key);
        if (it != known.end()) {
          doc_elements.push_back(it->second);
          continue;
        }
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
        e.frame_.angle_deg_ = ue.frame_.angle_deg_ + tangent_angle_deg(frame, ue.centroid_.x());
        auto [cls, inserted] = class_map.emplace(ue.class_, d.elements_.classes_.size());
        if (inserted) d.elements_.classes_.push_back({{}, d.elements_.elements_.size()});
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
  }
}

}  // namespace vecsym
