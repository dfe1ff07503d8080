// find_arrangements(): per class, phantoms for mirrored pairs first (§4.5), then the elements
// themselves; chains from the distance space (§4.4, §4.6 case 1) and the distance ÷ size space
// (§4.6 case 2); then merging (§4.7).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "arrangement_limits.h"

namespace vecsym {

const char* to_string(ArrangementKind kind) {
  switch (kind) {
    case ArrangementKind::kLinear: return "linear";
    case ArrangementKind::kCircular: return "circular";
    case ArrangementKind::kCurvilinear: return "curvilinear";
  }
  return "curvilinear";
}

const char* to_string(SpacingRule rule) {
  return rule == SpacingRule::kProportional ? "proportional" : "constant";
}

namespace arrangement_detail {
namespace {

double log_size(double size) { return std::log(std::max(size, 1e-300)); }

double variance(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / double(v.size());
}

/// Chains of one item set, from one transformation space: clusters by increasing mode, each
/// cluster's redundant edges (chords of chains already found) removed before connecting.
void chains_in_space(const std::vector<Item>& items, const std::vector<Cluster>& clusters,
                     const ArrangementOptions& options, std::vector<Chain>& out) {
  std::vector<int> chain_of(items.size(), -1);
  std::vector<Chain> found;
  for (const Cluster& cluster : clusters) {
    if (options.deadline_.expired()) break;  // out of time: the chains found so far are kept
    const auto edges = remove_redundant(cluster.edges_, chain_of);
    for (Chain& c : connect_chains(items, edges, options)) {
      if (int(c.items_.size()) < options.min_elements_) continue;
      for (std::uint32_t i : c.items_)
        if (chain_of[i] < 0) chain_of[i] = int(found.size());
      found.push_back(std::move(c));
    }
  }
  out.insert(out.end(), found.begin(), found.end());
}

/// All chains of an item set: from both spaces, longest first; a chain sharing two or more items
/// with one already taken is the same arrangement seen again (or a piece of it) and is dropped.
std::vector<Chain> find_chains(const std::vector<Item>& items, const ArrangementOptions& options) {
  if (int(items.size()) < options.min_elements_) return {};
  const auto pairs = candidate_pairs(items, options.neighbours_);
  std::vector<Chain> candidates;
  chains_in_space(items, distance_clusters(pairs, options), options, candidates);
  if (options.scaling_) chains_in_space(items, ratio_clusters(items, pairs, options), options, candidates);
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].items_.size() > candidates[b].items_.size();
  });
  std::vector<int> taken(items.size(), 0);
  std::vector<Chain> chains;
  for (std::size_t k : order) {
    const Chain& c = candidates[k];
    int shared = 0;
    for (std::uint32_t i : c.items_)
      if (taken[i] > 0) ++shared;
    if (shared >= 2) continue;
    for (std::uint32_t i : c.items_) ++taken[i];
    chains.push_back(c);
  }
  std::stable_sort(chains.begin(), chains.end(),
                   [](const Chain& a, const Chain& b) { return a.items_.front() < b.items_.front(); });
  return chains;
}

/// §4.5: phantoms lie on the path between their pair, so the path runs across the width
/// vectors. A chain of phantoms whose pairs lie along it (neighbours of a row paired up) is not
/// a mirrored arrangement.
bool pairs_straddle_path(const std::vector<Item>& phantoms, const Chain& chain, const Elements& elements) {
  double sum = 0.0;
  const std::size_t n = chain.items_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Item& p = phantoms[chain.items_[k]];
    const Point prev = phantoms[chain.items_[k == 0 ? (chain.closed_ ? n - 1 : 0) : k - 1]].centroid_;
    const Point next = phantoms[chain.items_[k + 1 == n ? (chain.closed_ ? 0 : n - 1) : k + 1]].centroid_;
    const Point width = elements.elements_[p.elements_[1]].centroid_ - elements.elements_[p.elements_[0]].centroid_;
    const Point along = next - prev;
    const double norm = Geom::L2(width) * Geom::L2(along);
    sum += norm > 0 ? std::abs(Geom::dot(width, along)) / norm : 1.0;
  }
  return sum / double(n) < 0.5;  // mean |cos| below cos 60°
}

std::size_t longest(const std::vector<Chain>& chains) {
  std::size_t n = 0;
  for (const Chain& c : chains) n = std::max(n, c.items_.size());
  return n;
}

}  // namespace

double element_size(const Elements& elements, std::size_t e) {
  const Element& el = elements.elements_[e];
  const ElementClass& cls = elements.classes_[el.class_];
  return elements.elements_[cls.prototype_].length_ * el.frame_.scale_;
}

Item element_item(const Elements& elements, std::size_t e) {
  return {elements.elements_[e].centroid_, element_size(elements, e), {e}};
}

std::vector<Item> arrangement_items(const Arrangement& arrangement, const Elements& elements) {
  std::vector<Item> items;
  if (arrangement.mirrored_) {
    for (const auto& [a, b] : arrangement.pairs_) {
      const Point ca = elements.elements_[a].centroid_, cb = elements.elements_[b].centroid_;
      items.push_back({0.5 * (ca + cb), Geom::distance(ca, cb), {a, b}});
    }
  } else {
    for (std::size_t e : arrangement.elements_)
      items.push_back(element_item(elements, e));
  }
  return items;
}

Arrangement build_arrangement(const std::vector<Item>& units, bool closed, const Elements& elements,
                              const ArrangementOptions& options) {
  Arrangement a;
  std::vector<Point> points;
  for (const Item& u : units) points.push_back(u.centroid_);
  FittedPath fitted = fit_path(points, closed, options);
  a.kind_ = fitted.kind_;
  a.closed_ = closed;
  a.path_ = std::move(fitted.path_);
  for (std::size_t k = 0; k < units.size(); ++k) {
    std::vector<std::size_t> members = units[k].elements_;
    if (members.size() == 2) {  // left of the path direction first
      const Point dir = points[std::min(k + 1, units.size() - 1)] - points[k == 0 ? 0 : k - 1];
      const Point rel = elements.elements_[members[0]].centroid_ - units[k].centroid_;
      if (Geom::cross(dir, rel) > 0) std::swap(members[0], members[1]);
      a.pairs_.emplace_back(members[0], members[1]);
      a.mirrored_ = true;
    }
    for (std::size_t e : members) {
      a.elements_.push_back(e);
      a.positions_.push_back(fitted.positions_[k]);
    }
  }
  // Steps between consecutive units (and around, for rings); §4.6 rule by the steadier ratio.
  std::vector<double> log_d, log_ratio, log_growth;
  const std::size_t steps = closed ? units.size() : units.size() - 1;
  for (std::size_t k = 0; k < steps; ++k) {
    const Item& u = units[k];
    const Item& v = units[(k + 1) % units.size()];
    const double d = std::max(Geom::distance(u.centroid_, v.centroid_), 1e-300);
    log_d.push_back(std::log(d));
    log_ratio.push_back(std::log(d) - log_size(u.size_));
    log_growth.push_back(log_size(v.size_) - log_size(u.size_));
  }
  auto mean = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  };
  a.scale_step_ = std::exp(mean(log_growth));
  const bool grows = std::abs(std::log(a.scale_step_)) > 0.5 * std::log1p(options.scale_tolerance_);
  if (grows && variance(log_ratio) < 0.5 * variance(log_d)) {
    a.rule_ = SpacingRule::kProportional;
    a.spacing_ = std::exp(mean(log_ratio));
  } else {
    a.rule_ = SpacingRule::kConstant;
    a.spacing_ = std::exp(mean(log_d));
  }
  return a;
}

}  // namespace arrangement_detail

std::vector<Arrangement> find_arrangements(const Elements& elements, const ArrangementOptions& options,
                                           double scene_size, const Samples* samples) {
  using namespace arrangement_detail;
  std::vector<Arrangement> found;
  std::vector<bool> consumed(elements.elements_.size(), false);
  auto take = [&](const std::vector<Item>& items, const Chain& chain, bool glide = false) {
    std::vector<Item> units;
    for (std::uint32_t i : chain.items_) units.push_back(items[i]);
    for (const Item& u : units)
      for (std::size_t e : u.elements_) {
        consumed[e] = true;
        for (std::size_t m : elements.elements_[e].members_) consumed[m] = true;  // a group's parts
      }
    found.push_back(glide ? build_glide_arrangement(units, chain.closed_, elements, options)
                          : build_arrangement(units, chain.closed_, elements, options));
  };
  // Groups (add_groups) before the classes of their parts: the group is the element (Fig. 13).
  std::vector<std::size_t> class_order(elements.classes_.size());
  std::iota(class_order.begin(), class_order.end(), 0);
  auto is_group = [&](std::size_t c) { return !elements.elements_[elements.classes_[c].prototype_].members_.empty(); };
  std::stable_partition(class_order.begin(), class_order.end(), is_group);
  for (std::size_t c : class_order) {
    if (options.deadline_.expired()) break;  // out of time: the classes left are not arranged
    const ElementClass& element_class = elements.classes_[c];
    if (is_group(c) && !options.hierarchy_) continue;
    if (options.mirrored_) {
      const auto phantoms = mirrored_phantoms(elements, element_class, options, options.neighbours_);
      for (const Chain& chain : find_chains(phantoms, options))
        if (pairs_straddle_path(phantoms, chain, elements)) take(phantoms, chain);
    }
    if (options.glide_) {
      const auto phantoms = glide_phantoms(elements, element_class, consumed, options);
      for (const Chain& chain : find_chains(phantoms, options))
        if (glide_chain(phantoms, chain, elements)) take(phantoms, chain, true);
    }
    std::vector<Item> singles;
    for (std::size_t e : element_class.elements_)
      if (!consumed[e]) singles.push_back(element_item(elements, e));
    std::vector<Chain> chains = find_chains(singles, options);
    // §6: the same elements at their points on an offset path, when that gives a longer chain.
    if (options.offset_paths_) {
      if (const auto offset = path_offset(elements, element_class, options)) {
        std::vector<Item> shifted;
        for (const Item& item : singles) shifted.push_back(offset_item(elements, element_class, item.elements_[0], *offset));
        std::vector<Chain> shifted_chains = find_chains(shifted, options);
        if (longest(shifted_chains) > longest(chains)) {
          singles = std::move(shifted);
          chains = std::move(shifted_chains);
        }
      }
    }
    for (const Chain& chain : chains) take(singles, chain);
  }
  for (std::size_t k = 0; k < found.size(); ++k) found[k].id_ = "a" + std::to_string(k + 1);
  const std::size_t next_id = found.size();
  if (samples) rate_arrangements(found, elements, *samples, options);  // only confident fragments merge
  if (options.merge_paths_ && !options.deadline_.expired()) found = merge_arrangements(std::move(found), elements, options, next_id);
  return found;
}

}  // namespace vecsym
