#include "support/arrangement_truth.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace vecsym::test {
namespace {

/// Ranks strictly monotone in one direction (cyclically for rings).
bool ordered(const std::vector<int>& r, bool closed) {
  if (r.size() < 2) return true;
  for (int dir : {1, -1}) {
    int descents = 0;
    const std::size_t steps = closed ? r.size() : r.size() - 1;
    for (std::size_t k = 0; k < steps; ++k) {
      const int d = (r[(k + 1) % r.size()] - r[k]) * dir;
      if (d == 0) return false;
      if (d < 0) ++descents;
    }
    if (descents == 0 || (closed && descents == 1)) return true;
  }
  return false;
}

}  // namespace

bool recovers(const Arrangement& found, const TruthArrangement& truth) {
  std::map<std::size_t, int> rank;
  for (std::size_t k = 0; k < truth.elements_.size(); ++k) rank[truth.elements_[k]] = truth.rank_[k];
  std::vector<int> seq;
  std::set<std::size_t> hit;
  for (std::size_t e : found.elements_) {
    auto it = rank.find(e);
    if (it == rank.end()) continue;
    hit.insert(e);
    if (seq.empty() || seq.back() != it->second) seq.push_back(it->second);
  }
  const double common = double(hit.size());
  if (common < 0.8 * double(truth.elements_.size())) return false;
  if (common < 0.8 * double(found.elements_.size())) return false;
  // A ring's order is cyclic; an open true arrangement found as a ring is checked as open.
  return ordered(seq, truth.closed_ && found.closed_);
}

ArrangementScore score_arrangements(const std::vector<Arrangement>& found,
                                    const std::vector<TruthArrangement>& truth) {
  ArrangementScore s;
  s.truth_ = int(truth.size());
  s.detected_ = int(found.size());
  std::vector<bool> useful(found.size(), false);
  for (const TruthArrangement& t : truth) {
    bool ok = false;
    for (std::size_t k = 0; k < found.size(); ++k)
      if (recovers(found[k], t)) ok = useful[k] = true;
    s.recovered_ += ok;
  }
  s.false_ = int(std::count(useful.begin(), useful.end(), false));
  return s;
}

void ScoreBoard::add(const std::string& category, const ArrangementScore& s) {
  ArrangementScore& t = by_category_[category];
  t.truth_ += s.truth_;
  t.recovered_ += s.recovered_;
  t.detected_ += s.detected_;
  t.false_ += s.false_;
  ++scenes_[category];
}

double ScoreBoard::recovered_fraction(const std::string& category) const {
  auto it = by_category_.find(category);
  if (it == by_category_.end() || it->second.truth_ == 0) return 1.0;
  return double(it->second.recovered_) / double(it->second.truth_);
}

int ScoreBoard::scenes() const {
  int n = 0;
  for (const auto& [c, k] : scenes_) n += k;
  return n;
}

int ScoreBoard::false_arrangements() const {
  int n = 0;
  for (const auto& [c, s] : by_category_) n += s.false_;
  return n;
}

std::string ScoreBoard::table() const {
  std::string out = "category                 scenes  truth  recovered  false\n";
  char line[160];
  for (const auto& [c, s] : by_category_) {
    std::snprintf(line, sizeof line, "%-24s %6d %6d %7.1f%% %6d\n", c.c_str(), scenes_.at(c), s.truth_,
                  100.0 * recovered_fraction(c), s.false_);
    out += line;
  }
  std::snprintf(line, sizeof line, "false arrangements per 10 scenes: %.2f\n",
                scenes() ? 10.0 * false_arrangements() / scenes() : 0.0);
  return out + line;
}

}  // namespace vecsym::test
