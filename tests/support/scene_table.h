#pragma once
/// The table of generated scene categories (the paper's and those past its limits): each row a
/// scene factory, the options it runs with and the switch that turns its capability off, and the
/// one way every suite runs a category's scenes and tallies arrangements (arrangement_truth.h's
/// rule) and symmetries.
#include <functional>
#include <string>
#include <vector>

#include "support/scenes.h"

namespace vecsym::testing {

using SceneMaker = std::function<void(GeneratedScene&, Rng&, Encoding)>;
using SceneFactory = std::function<GeneratedScene(int)>;
using OptionsTweak = std::function<void(DetectOptions&)>;

struct SceneCategory {
  std::string name_;
  SceneFactory scene_;         ///< scene k of the category
  OptionsTweak options_ = {};  ///< this row's options on top of the defaults (empty: the defaults)
  OptionsTweak off_ = {};      ///< switches the row's own capability off (empty: none, an earlier category)
  int scenes_ = 10;            ///< scenes its suite runs
};

/// The encodings scene k uses in turn (k mod 5).
const std::vector<Encoding>& scene_encodings();

/// Scene k of a category as the arrangement suite builds it: RNG seeded from k and the category
/// name, encoding k mod 5, 0.3% control-point jitter, the arrangement(s), then two distractors.
GeneratedScene category_scene(const std::string& name, const SceneMaker& make, int k);

/// A category whose scene k is category_scene(name, make, k).
SceneCategory placed_category(const std::string& name, const SceneMaker& make, OptionsTweak options = {},
                              OptionsTweak off = {});

/// What a scene and its detection looked like (truth centroids, elements, arrangements), printed.
void dump_scene(const std::string& category, int k, const GeneratedScene& g, const Detection& d);

/// Scores summed over the scenes of one category: arrangements by arrangement_truth.h's rule
/// (score_arrangements), symmetries by recall (score_symmetries, all types together).
struct CategoryTally {
  int scenes_ = 0, truth_ = 0, recovered_ = 0, false_ = 0;
  int symmetry_truth_ = 0, symmetry_recalled_ = 0;
  int detected_ = 0, elements_truth_ = 0, elements_found_ = 0;
  double worst_ = 0.0;  ///< worst centroid error, fraction of scene size
  void add(const ArrangementScore& a, const SymmetryScore& s);
  double recall() const { return truth_ ? double(recovered_) / truth_ : 1.0; }
  double element_recall() const { return elements_truth_ ? double(elements_found_) / elements_truth_ : 1.0; }
  /// Precision: detected arrangements that are not false; F1 of it and recall().
  double precision() const { return detected_ ? double(detected_ - false_) / detected_ : 1.0; }
  double f1() const { return recall() + precision() > 0 ? 2 * recall() * precision() / (recall() + precision()) : 0.0; }
  double symmetry_recall() const { return symmetry_truth_ ? double(symmetry_recalled_) / symmetry_truth_ : 1.0; }
};

/// Run the category's scenes_ scenes: default options, the row's options_, then `extra`. With
/// VECSYM_DUMP set, scenes not fully recovered (or with a false arrangement) are dumped.
CategoryTally run_category(const SceneCategory& category, const OptionsTweak& extra = {});

/// Every capability past the paper switched off: un-warping, corners, gap bridging, offset paths,
/// glide reflections and hierarchies. The "off" column of the comparison table.
void capabilities_off(DetectOptions& options);

/// One row of the comparison: a category with every capability on (the defaults) and off.
struct ComparisonRow {
  std::string name_;
  CategoryTally on_, off_;
};
/// Run every category both ways (`off` applied after the row's own options; empty: each row's
/// own off_).
std::vector<ComparisonRow> compare(const std::vector<SceneCategory>& categories,
                                   const OptionsTweak& off = capabilities_off);
/// The header line of comparison_table() and the line of one row: arrangements recovered and
/// recall, symmetries recalled and recall, false arrangements, on and off.
std::string comparison_header();
std::string comparison_line(const ComparisonRow& row);
std::string comparison_table(const std::vector<ComparisonRow>& rows);

}  // namespace vecsym::testing
