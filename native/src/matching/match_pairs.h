#pragma once
/// One candidate pair of matching (paper §4.3): the hypotheses that align the two samples'
/// feature directions (rigid, mirrored, or scaled by a given factor), the neighbourhood test of
/// Eq. 2 on each, and the least-squares transform with the best sub-sample phase. Private to
/// matching: matching.cpp decides which pairs are tested.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "vecsym/matching.h"

namespace vecsym {

/// A candidate transform from one pair before the neighbourhood test: x ↦ M·(x − p) + q.
struct Hypothesis {
  double m_[4];      ///< linear part, row-major (m00 m01 m10 m11)
  bool mirrored_ = false;
  double scale_ = 1.0;
  int direction_ = 1;  ///< +1: neighbour i+k ↔ j+k; −1: i+k ↔ j−k
};

/// A hypothesis of one pair that passed the neighbourhood test, refined, not yet classified.
struct Refined {
  Match match_;
  bool mirrored_ = false;
  bool scaled_ = false;  ///< a similarity hypothesis (scale ≠ 1)
};

class PairTest {
 public:
  /// The per-sample features it reads belong to the caller and are filled before the first
  /// test: corner flags, feature angles (radians) and, at corners, the arc length to the
  /// previous and next corner.
  PairTest(const Samples& samples, const MatchOptions& options, const std::vector<char>& corner,
           const std::vector<double>& feature_angle, const std::vector<std::pair<double, double>>& edge);

  /// Rigid (or similarity with `scale`) and mirrored hypotheses aligning the feature directions;
  /// each classified match goes to `out`.
  void try_pair(std::uint32_t i, std::uint32_t j, double scale, std::vector<Match>& out) const;

  /// Straight-line art has no curvature ratio: a scaled corner is recognised by the ratio of the
  /// edges on both sides (arc length to the previous and next corner), which must agree.
  void try_corner_scaling(std::uint32_t i, std::uint32_t j, std::vector<Match>& out) const;

  /// The hypotheses of try_pair() that pass the test, refined, in its order and not classified
  /// (at most two); with `identity`, also the rigid one of a sample onto itself, which try_pair
  /// leaves out: the pair of originals that two copies of one sample repeat (matching.cpp).
  int refined(std::uint32_t i, std::uint32_t j, double scale, std::array<Refined, 2>& out,
              bool identity = false) const;

  /// The scale try_corner_scaling() tests the pair at, or 0 when it tests none.
  double corner_scale(std::uint32_t i, std::uint32_t j) const;

 private:
  Point apply(const Hypothesis& h, std::size_t i, std::size_t j, Point x) const;
  bool offsets(std::size_t i, std::array<double, 64>& off, std::array<long, 64>& idx) const;
  int needed(std::size_t i) const;
  bool quick_test(std::size_t i, std::size_t j, const Hypothesis& h) const;
  bool refine(std::uint32_t i, std::uint32_t j, const Hypothesis& h, Match& m) const;

  const Samples& s_;
  const MatchOptions& o_;
  const std::vector<char>& corner_;
  const std::vector<double>& feature_angle_;
  const std::vector<std::pair<double, double>>& edge_;
  double eps_;  ///< d_ε in user units
  int half_;    ///< N_nb / 2
};

}  // namespace vecsym
