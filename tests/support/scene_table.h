#pragma once
/// The table of generated scene categories (issues 3 and 5): each row a scene factory, the options
/// it runs with and the switch that turns its capability off, and the one way every suite builds
/// scene k of a category (seed, encoding, jitter, distractors), runs it and tallies the score.
#include <functional>
#include <string>
#include <vector>

#include "support/scenes.h"

namespace vecsym::testing {

using SceneMaker = std::function<void(GeneratedScene&, Rng&, Encoding)>;
using OptionsTweak = std::function<void(DetectOptions&)>;

struct SceneCategory {
  std::string name_;
  SceneMaker make_;
  OptionsTweak options_ = {};  ///< this row's options on top of the defaults (empty: the defaults)
  OptionsTweak off_ = {};      ///< switches the row's own capability off (empty: none, an earlier category)
};

/// The encodings scene k uses in turn (k mod 5).
const std::vector<Encoding>& scene_encodings();

/// Scene k of a category as issue 3's suite builds it: RNG seeded from k and the category name,
/// encoding k mod 5, 0.3% control-point jitter, the arrangement(s), then two distractors.
GeneratedScene category_scene(const std::string& name, const SceneMaker& make, int k);

/// What a scene and its detection looked like (truth centroids, elements, arrangements), printed.
void dump_scene(const std::string& category, int k, const GeneratedScene& g, const Detection& d);

/// Scores summed over the scenes of one category.
struct CategoryTally {
  int scenes_ = 0, truth_ = 0, recovered_ = 0, false_ = 0;
  double worst_ = 0.0;  ///< worst centroid error, fraction of scene size
  void add(const ArrangementScore& s);
  double recall() const { return truth_ ? double(recovered_) / truth_ : 1.0; }
};

/// Run `scenes` scenes of a category: default options, the row's options_, then `extra`. With
/// VECSYM_DUMP set, scenes not fully recovered (or with a false arrangement) are dumped.
CategoryTally run_category(const SceneCategory& category, int scenes, const OptionsTweak& extra = {});

/// Every issue-5 capability switched off: the "off" column of the comparison table.
void issue5_off(DetectOptions& options);

/// One row of the comparison: a category with every capability on (the defaults) and off.
struct ComparisonRow {
  std::string name_;
  CategoryTally on_, off_;
};
/// Run every category both ways (`off` applied after the row's own options).
std::vector<ComparisonRow> compare(const std::vector<SceneCategory>& categories, int scenes,
                                   const OptionsTweak& off = issue5_off);
/// One line per category: recall and false arrangements with the capabilities on and off.
std::string comparison_table(const std::vector<ComparisonRow>& rows);

}  // namespace vecsym::testing
