// Connecting centroids of one distance cluster into chains (paper §4.4, Fig. 5).
#include <algorithm>
#include <cmath>
#include <tuple>

#include "arrangement_detail.h"

namespace vecsym::arrangement_detail {
namespace {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr double kSpacingWeight = 0.5;

/// A candidate continuation u → a → v through item a.
struct Triple {
  double cost_;
  std::uint32_t a_, u_, v_;
};

/// Neighbour of an item inside the cluster, with the directions in which the edge is in it.
struct Link {
  std::uint32_t other_;
  bool out_;  ///< item → other is a reading of the edge that lies in the cluster
  bool in_;   ///< other → item is
};

double signed_turn(Point u, Point a, Point v) {
  const Point s1 = a - u, s2 = v - a;
  return std::atan2(Geom::cross(s1, s2), Geom::dot(s1, s2));
}
double turn_angle(Point u, Point a, Point v) { return std::abs(signed_turn(u, a, v)); }

/// Turn at position k of an open sequence (1 ≤ k ≤ size − 2), or cyclically.
double turn_at(const std::vector<Item>& items, const std::vector<std::uint32_t>& c, std::size_t k) {
  const std::size_t n = c.size();
  return signed_turn(items[c[(k + n - 1) % n]].centroid_, items[c[k]].centroid_,
                     items[c[(k + 1) % n]].centroid_);
}

/// The path bends steadily: an end whose turn differs from the next one's by more than the
/// limit is a stray attached to the chain (Fig. 5 smoothness), and is cut off.
void trim_ends(const std::vector<Item>& items, Chain& chain, double max_change) {
  auto& c = chain.items_;
  while (c.size() > 3 && std::abs(turn_at(items, c, 1) - turn_at(items, c, 2)) > max_change)
    c.erase(c.begin());
  while (c.size() > 3 &&
         std::abs(turn_at(items, c, c.size() - 2) - turn_at(items, c, c.size() - 3)) > max_change)
    c.pop_back();
}

/// An open chain whose ends are a pair of the cluster closes into a ring when the closing turns
/// are as smooth as the rest. A stray caught at one end (it continued more smoothly than the
/// ring itself) is dropped when that lets the ring close.
void close_ring(const std::vector<Item>& items, Chain& chain, const std::vector<std::uint64_t>& edge_keys,
                double max_turn, double max_change) {
  if (chain.closed_ || chain.items_.size() < 3) return;
  auto closes = [&](const std::vector<std::uint32_t>& c) {
    if (c.size() < 3) return false;
    const std::uint64_t key =
        (std::uint64_t(std::min(c.front(), c.back())) << 32) | std::max(c.front(), c.back());
    if (!std::binary_search(edge_keys.begin(), edge_keys.end(), key)) return false;
    const std::size_t n = c.size();
    const double at_last = turn_at(items, c, n - 1), at_first = turn_at(items, c, 0);
    if (std::abs(at_last) > max_turn || std::abs(at_first) > max_turn) return false;
    return n == 3 || (std::abs(at_last - turn_at(items, c, n - 2)) <= max_change &&
                      std::abs(at_first - turn_at(items, c, 1)) <= max_change);
  };
  const auto& whole = chain.items_;
  for (auto [front, back] : {std::pair{0, 0}, {0, 1}, {1, 0}}) {
    std::vector<std::uint32_t> c(whole.begin() + front, whole.end() - back);
    if (!closes(c)) continue;
    // Cycles start at their smallest item, towards the smaller neighbour.
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    if (c.back() < c[1]) std::reverse(c.begin() + 1, c.end());
    chain.items_ = std::move(c);
    chain.closed_ = true;
    return;
  }
}

/// Degree ≤ 2 adjacency; `through_[a]` once a's continuation is fixed.
class Linker {
 public:
  explicit Linker(std::size_t n) : nb_(n, {kNone, kNone}), through_(n, false) {}
  int degree(std::uint32_t a) const { return (nb_[a][0] != kNone) + (nb_[a][1] != kNone); }
  bool has(std::uint32_t a, std::uint32_t b) const { return nb_[a][0] == b || nb_[a][1] == b; }
  std::uint32_t first(std::uint32_t a) const { return nb_[a][0] != kNone ? nb_[a][0] : nb_[a][1]; }
  bool through(std::uint32_t a) const { return through_[a]; }
  void add(std::uint32_t a, std::uint32_t b) {
    if (has(a, b)) return;
    (nb_[a][0] == kNone ? nb_[a][0] : nb_[a][1]) = b;
  }
  void fix(std::uint32_t a) { through_[a] = true; }
  std::uint32_t other(std::uint32_t a, std::uint32_t from) const {
    return nb_[a][0] == from ? nb_[a][1] : nb_[a][0];
  }

 private:
  std::vector<std::array<std::uint32_t, 2>> nb_;
  std::vector<bool> through_;
};

}  // namespace

std::vector<Chain> connect_chains(const std::vector<Item>& items, const std::vector<Edge>& edges,
                                  const ArrangementOptions& options) {
  const std::size_t n = items.size();
  std::vector<std::vector<Link>> links(n);
  for (const Edge& e : edges) {
    links[e.a_].push_back({e.b_, e.forward_, e.backward_});
    links[e.b_].push_back({e.a_, e.backward_, e.forward_});
  }
  const double max_turn = options.max_turn_deg_ * kDegree;
  const double max_scale_jump = std::log1p(options.scale_tolerance_);
  const double spacing_window = std::log1p(options.distance_tolerance_);
  auto log_size = [&](std::uint32_t i) { return std::log(std::max(items[i].size_, 1e-300)); };

  std::vector<Triple> triples;
  for (std::uint32_t a = 0; a < n; ++a) {
    const auto& la = links[a];
    for (std::size_t x = 0; x < la.size(); ++x) {
      for (std::size_t y = x + 1; y < la.size(); ++y) {
        const Link& lu = la[x];
        const Link& lv = la[y];
        // One reading along the chain: u → a → v or v → a → u (§4.6 case 2 orders pairs).
        if (!((lu.in_ && lv.out_) || (lv.in_ && lu.out_))) continue;
        const std::uint32_t u = lu.other_, v = lv.other_;
        const double turn = turn_angle(items[u].centroid_, items[a].centroid_, items[v].centroid_);
        if (turn > max_turn) continue;
        // §4.6 case 1: consecutive pairs have the same scale factor.
        const double jump = std::abs((log_size(a) - log_size(u)) - (log_size(v) - log_size(a)));
        if (jump > max_scale_jump) continue;
        // Equal steps are smoother than unequal ones: a mismatch of the whole tolerance weighs as
        // much as a turn of kSpacingWeight radians (keeps strays off the ends of rows and rings).
        const double du = Geom::distance(items[u].centroid_, items[a].centroid_);
        const double dv = Geom::distance(items[v].centroid_, items[a].centroid_);
        const double uneven = std::abs(std::log(du / dv)) / spacing_window;
        triples.push_back({turn + jump + kSpacingWeight * uneven, a, std::min(u, v), std::max(u, v)});
      }
    }
  }
  std::sort(triples.begin(), triples.end(), [](const Triple& p, const Triple& q) {
    return std::tie(p.cost_, p.a_, p.u_, p.v_) < std::tie(q.cost_, q.a_, q.u_, q.v_);
  });

  // Smoothest continuations first. An item gets two neighbours only through its own accepted
  // continuation, so no item is ever the sharp corner of a hairpin or zig-zag.
  Linker linker(n);
  auto can_join = [&](std::uint32_t x, std::uint32_t a) {
    if (linker.has(x, a) || linker.degree(x) == 0) return true;
    if (linker.through(x) || linker.degree(x) == 2) return false;
    return turn_angle(items[linker.first(x)].centroid_, items[x].centroid_, items[a].centroid_) <=
           max_turn;  // x becomes a middle item: its own turn must be smooth too
  };
  for (const Triple& t : triples) {
    if (linker.through(t.a_)) continue;
    if (linker.degree(t.a_) == 2 && !(linker.has(t.a_, t.u_) && linker.has(t.a_, t.v_))) continue;
    if (linker.degree(t.a_) == 1 && !linker.has(t.a_, t.u_) && !linker.has(t.a_, t.v_)) continue;
    if (!can_join(t.u_, t.a_) || !can_join(t.v_, t.a_)) continue;
    for (std::uint32_t x : {t.u_, t.v_}) {
      if (!linker.has(x, t.a_) && linker.degree(x) == 1) linker.fix(x);
      linker.add(x, t.a_);
      linker.add(t.a_, x);
    }
    linker.fix(t.a_);
  }

  // Walk the degree ≤ 2 graph into chains.
  std::vector<Chain> chains;
  std::vector<bool> seen(n, false);
  auto walk = [&](std::uint32_t start, std::uint32_t next) {
    Chain c;
    std::uint32_t prev = start, cur = next;
    c.items_.push_back(start);
    seen[start] = true;
    while (cur != kNone && !seen[cur]) {
      c.items_.push_back(cur);
      seen[cur] = true;
      const std::uint32_t nx = linker.other(cur, prev);
      prev = cur;
      cur = nx;
    }
    c.closed_ = (cur == start && c.items_.size() > 2);
    return c;
  };
  for (std::uint32_t a = 0; a < n; ++a)  // open chains from their smaller end
    if (!seen[a] && linker.degree(a) == 1) chains.push_back(walk(a, linker.first(a)));
  for (std::uint32_t a = 0; a < n; ++a) {  // cycles from their smallest item, towards the smaller neighbour
    if (seen[a] || linker.degree(a) != 2) continue;
    const std::uint32_t next = linker.first(a);
    const std::uint32_t alt = linker.other(a, next);
    chains.push_back(walk(a, std::min(next, alt)));
  }
  std::vector<std::uint64_t> edge_keys;
  for (const Edge& e : edges)
    edge_keys.push_back((std::uint64_t(std::min(e.a_, e.b_)) << 32) | std::max(e.a_, e.b_));
  std::sort(edge_keys.begin(), edge_keys.end());
  const double max_change = options.max_turn_change_deg_ * kDegree;
  for (Chain& c : chains) {
    if (c.closed_) continue;
    trim_ends(items, c, max_change);
    close_ring(items, c, edge_keys, max_turn, max_change);
    if (!c.closed_ && c.items_.back() < c.items_.front()) std::reverse(c.items_.begin(), c.items_.end());
  }
  return chains;
}

}  // namespace vecsym::arrangement_detail
