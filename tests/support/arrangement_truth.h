#pragma once
/// Ground truth for arrangements and the scoring rule of the arrangement suites: a true
/// arrangement is recovered when one detected arrangement holds ≥ 80% of its elements, ≥ 80% of
/// what that one holds are those elements, and the order along the path is right (either
/// direction; any starting point on closed rings; mirrored pairs in pair order).
#include <map>
#include <string>
#include <vector>

#include "vecsym/arrangement.h"

namespace vecsym::test {

struct TruthArrangement {
  std::string category_;
  std::vector<std::size_t> elements_;  ///< detected-element indices of its members
  std::vector<int> rank_;              ///< order along the path of each member (pairs share one)
  bool closed_ = false;
};

struct ArrangementScore {
  int truth_ = 0;
  int recovered_ = 0;
  int detected_ = 0;
  int false_ = 0;  ///< detected arrangements that recover no true one
};

/// Is `truth` recovered by `found`?
bool recovers(const Arrangement& found, const TruthArrangement& truth);

/// Score of one scene.
ArrangementScore score_arrangements(const std::vector<Arrangement>& found,
                                    const std::vector<TruthArrangement>& truth);

/// Per-category totals over many scenes, printable.
class ScoreBoard {
 public:
  void add(const std::string& category, const ArrangementScore& s);
  /// Recovered fraction of a category (1 when it has no truth).
  double recovered_fraction(const std::string& category) const;
  int scenes() const;
  int false_arrangements() const;
  std::string table() const;
  const std::map<std::string, ArrangementScore>& categories() const { return by_category_; }

 private:
  std::map<std::string, ArrangementScore> by_category_;
  std::map<std::string, int> scenes_;
};

}  // namespace vecsym::test
