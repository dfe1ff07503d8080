// The table of generated scene categories (see scene_table.h).
#include "support/scene_table.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <utility>

namespace vecsym::testing {

const std::vector<Encoding>& scene_encodings() {
  static const std::vector<Encoding> kEncodings = {Encoding::kPaths, Encoding::kSubpaths, Encoding::kUse,
                                                   Encoding::kNestedGroups, Encoding::kTransformAttr};
  return kEncodings;
}

GeneratedScene category_scene(const std::string& name, const SceneMaker& make, int k) {
  Rng rng(std::uint64_t(1000 + k) * 31 + std::hash<std::string>{}(name) % 1000);
  GeneratedScene g;
  g.jitter_ = 0.003;
  g.jitter_seed_ = std::uint64_t(k + 1);
  make(g, rng, scene_encodings()[std::size_t(k) % scene_encodings().size()]);
  g.distractor(rng, Point(rng.uniform(80, 200), rng.uniform(80, 200)), 70);
  g.distractor(rng, Point(rng.uniform(800, 920), rng.uniform(800, 920)), 70);
  return g;
}

SceneCategory placed_category(const std::string& name, const SceneMaker& make, OptionsTweak options, OptionsTweak off) {
  return {name, [name, make](int k) { return category_scene(name, make, k); }, std::move(options), std::move(off)};
}

void dump_scene(const std::string& category, int k, const GeneratedScene& g, const Detection& d) {
  std::printf("-- %s %d: %zu elements in %zu classes\n", category.c_str(), k, d.elements_.elements_.size(),
              d.elements_.classes_.size());
  for (const TruthArrangement& t : g.arrangements_) {
    std::printf("  truth:");
    for (int e : t.elements_)
      std::printf(" (%.0f,%.0f)", g.elements_[std::size_t(e)].centroid_.x(), g.elements_[std::size_t(e)].centroid_.y());
    std::printf("\n");
  }
  for (std::size_t i = 0; i < d.elements_.elements_.size(); ++i) {
    const Element& e = d.elements_.elements_[i];
    std::printf("  e%zu c%zu (%.0f,%.0f) len %.1f angle %.1f scale %.3f mirrored %d members %zu\n", i, e.class_,
                e.centroid_.x(), e.centroid_.y(), e.length_, e.frame_.angle_deg_, e.frame_.scale_,
                int(e.frame_.mirrored_), e.members_.size());
  }
  for (const Arrangement& a : d.arrangements_) {
    std::printf("  %s %s mirrored %d glide %d unwarped %d rule %s:", a.id_.c_str(), to_string(a.kind_),
                int(a.mirrored_), int(a.glide_), int(a.unwarped_), to_string(a.rule_));
    for (std::size_t e : a.elements_) std::printf(" e%zu", e);
    std::printf("\n");
  }
}

void CategoryTally::add(const ArrangementScore& a, const SymmetryScore& s) {
  ++scenes_;
  truth_ += a.truth_;
  recovered_ += a.recovered_;
  false_ += a.false_;
  detected_ += a.detected_;
  elements_truth_ += a.elements_truth_;
  elements_found_ += a.elements_found_;
  worst_ = std::max(worst_, a.worst_centroid_error_);
  for (int k = 0; k < 4; ++k) {
    symmetry_truth_ += s.truth_[k];
    symmetry_recalled_ += s.recalled_[k];
  }
}

CategoryTally run_category(const SceneCategory& category, const OptionsTweak& extra) {
  DetectOptions options;
  if (category.options_) category.options_(options);
  if (extra) extra(options);
  CategoryTally tally;
  for (int k = 0; k < category.scenes_; ++k) {
    const GeneratedScene g = category.scene_(k);
    const Detection d = run_detect(g.svg(), options);
    const ArrangementScore score = score_arrangements(g, d);
    if (std::getenv("VECSYM_DUMP") && (score.recovered_ < score.truth_ || score.false_ > 0))
      dump_scene(category.name_, k, g, d);
    tally.add(score, score_symmetries(g, d));
  }
  return tally;
}

void capabilities_off(DetectOptions& options) {
  options.unwarping_ = false;
  options.match_.corners_ = false;
  options.element_.bridge_gaps_ = false;
  options.arrangement_.offset_paths_ = false;
  options.arrangement_.glide_ = false;
  options.arrangement_.hierarchy_ = false;
  options.arrangement_.rings_ = false;
  options.arrangement_.hand_rows_ = false;
  options.element_.stack_distance_ = 0.0;
}

std::vector<ComparisonRow> compare(const std::vector<SceneCategory>& categories, const OptionsTweak& off) {
  std::vector<ComparisonRow> rows;
  for (const SceneCategory& c : categories) rows.push_back({c.name_, run_category(c), run_category(c, off ? off : c.off_)});
  return rows;
}

std::string comparison_header() {
  return "category              on: arrangements        symmetries      false | off: arrangements        "
         "symmetries      false";
}

std::string comparison_line(const ComparisonRow& row) {
  auto part = [](const CategoryTally& r) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%4d/%-4d %5.1f%%  %3d/%-3d %5.1f%%  %5d", r.recovered_, r.truth_, 100.0 * r.recall(),
                  r.symmetry_recalled_, r.symmetry_truth_, 100.0 * r.symmetry_recall(), r.false_);
    return std::string(buf);
  };
  char line[256];
  std::snprintf(line, sizeof line, "%-21s %s | %s", row.name_.c_str(), part(row.on_).c_str(), part(row.off_).c_str());
  return line;
}

std::string comparison_table(const std::vector<ComparisonRow>& rows) {
  std::string out = comparison_header() + "\n";
  for (const ComparisonRow& r : rows) out += comparison_line(r) + "\n";
  return out;
}

}  // namespace vecsym::testing
