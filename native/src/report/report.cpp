// Detection ─► JSON report, (docs/report-format.md).
#include "vecsym/report.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vecsym/options.h"
#include "vecsym/path_writer.h"

#include "parallel.h"

namespace vecsym {
namespace {

using json = nlohmann::ordered_json;

/// Numbers in the report are rounded to 1e-6 and never NaN, Inf or -0 (docs/report-format.md "Conventions").
double clean(double v) {
  if (!std::isfinite(v)) return 0.0;
  double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;
}

json point(Point p) { return json::array({clean(p.x()), clean(p.y())}); }

json sources(const Scene& scene, const std::vector<SourceRef>& refs) {
  // Several scene nodes may share one id (a <use> instancing a group): merge per id, in order
  // of first appearance, each id's subpaths ascending and once.
  std::vector<std::pair<std::string_view, std::vector<int>>> merged;
  std::unordered_map<std::string_view, std::size_t> slot;
  for (const SourceRef& r : refs) {
    const std::string& id = scene.nodes_.at(r.node_).id_;
    const auto [it, added] = slot.try_emplace(id, merged.size());
    if (added) merged.emplace_back(id, std::vector<int>());
    std::vector<int>& subpaths = merged[it->second].second;
    subpaths.insert(subpaths.end(), r.subpaths_.begin(), r.subpaths_.end());
  }
  json out = json::array();
  for (auto& [id, subpaths] : merged) {
    std::sort(subpaths.begin(), subpaths.end());
    subpaths.erase(std::unique(subpaths.begin(), subpaths.end()), subpaths.end());
    out.push_back({{"node", std::string(id)}, {"subpaths", subpaths}});
  }
  return out;
}

json id_list(const std::vector<std::size_t>& indices, std::string (*make)(std::size_t)) {
  json out = json::array();
  for (std::size_t i : indices) out.push_back(make(i));
  return out;
}

json parameters(const DetectOptions& options) {
  json p = json::object();
  for_each_option(options, [&](const OptionInfo& info) {
    if (!info.result_) return;
    std::visit([&](auto* ref) {
      using T = std::remove_pointer_t<decltype(ref)>;
      if constexpr (std::is_same_v<T, double>) p[info.name_] = clean(*ref);
      else p[info.name_] = *ref;
    }, info.ref_);
  });
  json ids = json::array();
  for (const std::string& id : options.scan_.ids_) ids.push_back(id);
  p["id"] = ids;
  return p;
}

json symmetry_json(const Scene& scene, const Symmetry& s, std::size_t index) {
  json j = {{"id", symmetry_id(index)}, {"type", to_string(s.type_)}};
  switch (s.type_) {
    case SymmetryType::kReflection:
      j["axis"] = {{"point", point(s.axis_point_)}, {"direction", point(s.axis_direction_)}};
      break;
    case SymmetryType::kRotation:
      j["center"] = point(s.center_);
      j["angle"] = clean(s.angle_deg_);
      j["order"] = std::max(0, s.order_);
      j["dihedral"] = std::max(0, s.dihedral_);
      break;
    case SymmetryType::kTranslation:
      j["vector"] = point(s.vector_);
      break;
    case SymmetryType::kScaling:
      j["center"] = point(s.center_);
      j["factor"] = clean(s.factor_ > 0 ? s.factor_ : 1.0);
      j["angle"] = clean(s.angle_deg_);
      break;
  }
  j["support"] = sources(scene, s.support_);
  j["elements"] = id_list(s.elements_, element_id);
  j["score"] = clean(s.score_);
  j["kind"] = to_string(s.kind_);
  j["coverage"] = clean(s.coverage_);
  j["class"] = s.class_ >= 0 ? json(class_id(std::size_t(s.class_))) : json(nullptr);
  return j;
}

json element_json(const Scene& scene, const Element& e, std::size_t index) {
  json j = {{"id", element_id(index)},
          {"class", class_id(e.class_)},
          {"centroid", point(e.centroid_)},
          {"length", clean(e.length_)},
          {"bbox", json::array({clean(e.bbox_.left()), clean(e.bbox_.top()), clean(e.bbox_.right()),
                                clean(e.bbox_.bottom())})},
          {"frame", {{"angle", clean(e.frame_.angle_deg_)},
                     {"scale", clean(e.frame_.scale_ > 0 ? e.frame_.scale_ : 1.0)},
                     {"mirrored", e.frame_.mirrored_}}},
          {"sources", sources(scene, e.sources_)}};
  if (!e.members_.empty()) j["members"] = id_list(e.members_, element_id);  // a group (Fig. 13)
  if (e.analytic_) j["shape"] = e.free_rotation_ ? "circles" : "strokes";    // analytic_shapes.h
  return j;
}

json pattern_json(const Pattern& p, std::size_t index) {
  json vectors = json::array();
  for (const Point& v : p.vectors_) vectors.push_back(point(v));
  return {{"id", pattern_id(index)},
          {"kind", p.kind_ == PatternKind::kFrieze ? "frieze" : "wallpaper"},
          {"group", p.group_},
          {"vectors", vectors},
          {"origin", point(p.origin_)},
          {"elements", id_list(p.elements_, element_id)},
          {"symmetries", id_list(p.symmetries_, symmetry_id)}};
}

json arrangement_json(const Arrangement& a) {
  json pairs = json::array();
  for (auto [x, y] : a.pairs_) pairs.push_back({element_id(x), element_id(y)});
  json merged = json::array();
  for (const std::string& id : a.merged_from_) merged.push_back(id);
  return {{"id", a.id_},
          {"kind", to_string(a.kind_)},
          {"elements", id_list(a.elements_, element_id)},
          {"closed", a.closed_},
          {"spacing", {{"rule", to_string(a.rule_)}, {"value", clean(a.spacing_)}}},
          {"scale_step", clean(a.scale_step_ > 0 ? a.scale_step_ : 1.0)},
          {"mirrored", a.mirrored_},
          {"pairs", pairs},
          {"path", a.path_.empty() ? std::string() : write_path_data(Geom::PathVector(a.path_), 8)},
          {"unwarped", a.unwarped_},
          {"merged_from", merged},
          {"glide", a.glide_},
          {"confidence", clean(a.confidence_)}};
}

}  // namespace

std::string element_id(std::size_t index) { return "e" + std::to_string(index + 1); }
std::string class_id(std::size_t index) { return "c" + std::to_string(index + 1); }
std::string pattern_id(std::size_t index) { return "p" + std::to_string(index + 1); }
std::string symmetry_id(std::size_t index) { return "s" + std::to_string(index + 1); }

json make_report(const Detection& d, const DetectOptions& options, const ReportOptions& report_options) {
  const Scene& scene = d.scene_;
  json doc = {{"viewBox", nullptr}, {"scene_size", clean(scene.size_)}};
  if (scene.viewbox_) {
    const auto& v = *scene.viewbox_;
    doc["viewBox"] = json::array({clean(v[0]), clean(v[1]), clean(v[2]), clean(v[3])});
  }
  const SkipCounts& k = scene.skipped_;
  doc["skipped"] = {{"text", k.text_}, {"hidden", k.hidden_}, {"not_rendered", k.not_rendered_},
                    {"non_finite", k.non_finite_}, {"bad_path_data", k.bad_path_data_},
                    {"use_limit", k.use_limit_}, {"images", k.images_}};
  doc["curves"] = scene.curves_.size();
  doc["samples"] = d.samples_.size();
  doc["matches"] = d.matches_.size();
  if (!d.stopped_at_.empty()) doc["stopped_at"] = d.stopped_at_;  // the time limit cut detection short
  if (!d.degraded_.empty()) doc["degraded"] = d.degraded_;  // what the memory budget gave up

  json report = {{"format", "vecsym-report"}, {"version", 1}, {"generator", "vecsym " VECSYM_VERSION},
                 {"document", doc}, {"parameters", parameters(options)}};
  if (report_options.timing_) {
    json t = json::object();
    for (const auto& [stage, ms] : d.timing_ms_) t[stage] = std::max(0.0, clean(ms));
    report["timing_ms"] = t;
  }
  // The elements, symmetries and arrangements are written on both threads, each into its own
  // slot, and joined in order (the same text for any number of threads): the report is built
  // after detection, when nothing else runs, so one thread would leave the other core idle.
  const std::size_t ne = d.elements_.elements_.size(), ns = d.symmetries_.size(), na = d.arrangements_.size();
  std::vector<json> items(ne + ns + na);
  parallel_for(items.size(), effective_threads(options.threads_), [&](std::size_t k) {
    if (k < ne) items[k] = element_json(scene, d.elements_.elements_[k], k);
    else if (k < ne + ns) items[k] = symmetry_json(scene, d.symmetries_[k - ne], k - ne);
    else items[k] = arrangement_json(d.arrangements_[k - ne - ns]);
  });
  auto array_of = [&](std::size_t begin, std::size_t end) {
    json out = json::array();
    for (std::size_t k = begin; k < end; ++k) out.push_back(std::move(items[k]));
    return out;
  };
  json classes = json::array();
  for (std::size_t i = 0; i < d.elements_.classes_.size(); ++i) {
    const ElementClass& c = d.elements_.classes_[i];
    classes.push_back({{"id", class_id(i)}, {"prototype", element_id(c.prototype_)},
                       {"elements", id_list(c.elements_, element_id)}});
  }
  report["elements"] = array_of(0, ne);
  report["classes"] = std::move(classes);
  report["symmetries"] = array_of(ne, ne + ns);
  json patterns = json::array();
  for (std::size_t i = 0; i < d.patterns_.size(); ++i) patterns.push_back(pattern_json(d.patterns_[i], i));
  report["patterns"] = std::move(patterns);
  report["arrangements"] = array_of(ne + ns, ne + ns + na);
  return report;
}

// Ids and labels come from the document as bytes; invalid UTF-8 (a Latin-1 document) becomes
// U+FFFD instead of throwing (found by the fuzzer: `detect --format=json` aborted).
std::string dump_report(const json& report) {
  return report.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace vecsym
