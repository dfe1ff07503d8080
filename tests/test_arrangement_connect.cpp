// Units of the arrangement stage: distance clustering, redundancy removal (§4.4) and the
// path-connection heuristic (§4.4, Fig. 5).
#include <catch2/catch.hpp>

#include <cmath>

#include "arrangement_detail.h"

using namespace vecsym;
using namespace vecsym::arrangement_detail;

namespace {

std::vector<Item> items_at(const std::vector<Point>& points, double size = 10.0) {
  std::vector<Item> items;
  for (std::size_t k = 0; k < points.size(); ++k) items.push_back({points[k], size, {k}});
  return items;
}

/// Elements at equal arc length along a circle arc of the given radius.
std::vector<Point> arc(int n, double spacing, double radius) {
  std::vector<Point> p;
  for (int k = 0; k < n; ++k) {
    const double th = k * spacing / radius;
    p.emplace_back(radius * std::sin(th), radius * (1 - std::cos(th)));
  }
  return p;
}

/// The cluster whose mode is nearest to d.
const Cluster& cluster_near(const std::vector<Cluster>& clusters, double d) {
  const Cluster* best = &clusters.front();
  for (const Cluster& c : clusters)
    if (std::abs(std::log(c.mode_ / d)) < std::abs(std::log(best->mode_ / d))) best = &c;
  return *best;
}

}  // namespace

TEST_CASE("distance clusters: base spacing and its chords are separate clusters") {
  const auto items = items_at(arc(5, 50.0, 200.0));
  const auto pairs = candidate_pairs(items, 10);
  REQUIRE(pairs.size() == 10);  // all pairs of 5
  const auto clusters = distance_clusters(pairs, {});
  REQUIRE(clusters.size() == 4);  // d1 and the chords d2 < 2 d1, d3, d4 (§4.4)
  CHECK(clusters[0].edges_.size() == 4);
  CHECK(clusters[1].edges_.size() == 3);
  CHECK(clusters[2].edges_.size() == 2);
  CHECK(clusters[3].edges_.size() == 1);
  CHECK(clusters[0].mode_ == Approx(2 * 200.0 * std::sin(50.0 / 400.0)).epsilon(1e-3));
  CHECK(clusters[1].mode_ < 2 * clusters[0].mode_);
}

TEST_CASE("redundancy removal drops the chords of a chain found at the base spacing") {
  const auto items = items_at(arc(5, 50.0, 200.0));
  const auto clusters = distance_clusters(candidate_pairs(items, 10), {});
  const auto chains = connect_chains(items, clusters[0].edges_, {});
  REQUIRE(chains.size() == 1);
  REQUIRE(chains[0].items_.size() == 5);
  std::vector<int> chain_of(items.size(), -1);
  for (std::uint32_t i : chains[0].items_) chain_of[i] = 0;
  for (std::size_t k = 1; k < clusters.size(); ++k) CHECK(remove_redundant(clusters[k].edges_, chain_of).empty());
  // Pairs of items on no chain stay.
  std::vector<int> none(items.size(), -1);
  CHECK(remove_redundant(clusters[1].edges_, none).size() == clusters[1].edges_.size());
  // A pair from a chain to an item outside it is dropped too.
  chain_of.assign(items.size(), -1);
  chain_of[0] = 0;
  const auto kept = remove_redundant(clusters[1].edges_, chain_of);
  for (const Edge& e : kept) CHECK((e.a_ != 0 && e.b_ != 0));
  CHECK(kept.size() == clusters[1].edges_.size() - 1);
}

TEST_CASE("two parallel rows at the spacing distance stay two rows (Fig. 5)") {
  for (double shift : {0.0, 0.25, 0.5}) {
    std::vector<Point> p;
    const double d = 40.0, gap = std::sqrt(d * d - shift * shift * d * d);
    for (int k = 0; k < 6; ++k) p.emplace_back(k * d, 0.0);
    for (int k = 0; k < 6; ++k) p.emplace_back(k * d + shift * d, gap);
    const auto items = items_at(p);
    const auto clusters = distance_clusters(candidate_pairs(items, 10), {});
    const auto chains = connect_chains(items, cluster_near(clusters, d).edges_, {});
    INFO("shift " << shift);
    REQUIRE(chains.size() == 2);
    CHECK(chains[0].items_ == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5});
    CHECK(chains[1].items_ == std::vector<std::uint32_t>{6, 7, 8, 9, 10, 11});
  }
}

TEST_CASE("alternating elements across a stem are not connected as a zig-zag") {
  std::vector<Point> p;
  for (int k = 0; k < 8; ++k) p.emplace_back(k * 20.0, k % 2 ? 34.6 : 0.0);  // |zig| = 40 = row step
  const auto items = items_at(p);
  const auto clusters = distance_clusters(candidate_pairs(items, 10), {});
  for (const Chain& c : connect_chains(items, cluster_near(clusters, 40.0).edges_, {})) {
    for (std::size_t k = 1; k < c.items_.size(); ++k)
      CHECK(c.items_[k] % 2 == c.items_[0] % 2);  // each chain stays on one side
  }
}

TEST_CASE("rings close, and a stray near a ring is left out") {
  for (int n : {5, 8, 16}) {
    std::vector<Point> p;
    for (int k = 0; k < n; ++k) p.push_back(100.0 * Point(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n)));
    const double d = 200.0 * std::sin(kPi / n);
    p.push_back(p[2] + d * Point(std::cos(2 * kPi * 2 / n), std::sin(2 * kPi * 2 / n)));  // radial stray
    const auto items = items_at(p);
    const auto clusters = distance_clusters(candidate_pairs(items, 10), {});
    const auto chains = connect_chains(items, cluster_near(clusters, d).edges_, {});
    INFO("n " << n);
    REQUIRE(chains.size() == 1);
    CHECK(chains[0].closed_);
    CHECK(chains[0].items_.size() == std::size_t(n));
    CHECK(chains[0].items_.front() == 0);
  }
}

TEST_CASE("a sharp corner ends a row, and equal scale factors chain scaled elements") {
  ArrangementOptions options;
  std::vector<Point> p;
  for (int k = 0; k < 5; ++k) p.emplace_back(k * 30.0, 0.0);
  for (int k = 1; k < 5; ++k) p.emplace_back(120.0, k * 30.0);  // turns 90° at item 4
  auto items = items_at(p);
  auto clusters = distance_clusters(candidate_pairs(items, 10), options);
  auto chains = connect_chains(items, cluster_near(clusters, 30.0).edges_, options);
  for (const Chain& c : chains) CHECK(c.items_.size() <= 5);
  // Sizes growing by 1.2 each step chain; a jump in the growth ends the chain.
  std::vector<Point> row;
  for (int k = 0; k < 6; ++k) row.emplace_back(k * 30.0, 0.0);
  items = items_at(row);
  for (int k = 0; k < 6; ++k) items[std::size_t(k)].size_ = 10.0 * std::pow(1.2, k);
  clusters = distance_clusters(candidate_pairs(items, 10), options);
  chains = connect_chains(items, cluster_near(clusters, 30.0).edges_, options);
  REQUIRE(chains.size() == 1);
  CHECK(chains[0].items_.size() == 6);
  items[5].size_ = items[4].size_ * 2.0;
  chains = connect_chains(items, cluster_near(clusters, 30.0).edges_, options);
  REQUIRE(chains.size() == 1);
  CHECK(chains[0].items_.size() == 5);
}

TEST_CASE("distance / size clusters chain spacing that grows with the elements (§4.6)") {
  std::vector<Point> p;
  std::vector<double> size;
  double x = 0.0, w = 10.0;
  for (int k = 0; k < 7; ++k) {
    p.emplace_back(x, 0.0);
    size.push_back(w);
    x += 2.5 * w;
    w *= 1.2;
  }
  auto items = items_at(p);
  for (std::size_t k = 0; k < items.size(); ++k) items[k].size_ = size[k];
  const auto pairs = candidate_pairs(items, 10);
  const auto ratios = ratio_clusters(items, pairs, {});
  const auto chains = connect_chains(items, cluster_near(ratios, 2.5).edges_, {});
  REQUIRE(chains.size() == 1);
  CHECK(chains[0].items_.size() == 7);
  // In plain distance no cluster holds more than two consecutive steps.
  for (const Cluster& c : distance_clusters(pairs, {}))
    for (const Chain& ch : connect_chains(items, c.edges_, {})) CHECK(ch.items_.size() <= 3);
}
