// Running independent work on several threads (native/src/util/parallel.h) and the promise that
// goes with it: detection finds the same, byte for byte, on any number of threads.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "parallel.h"
#include "support/scenes.h"
#include "vecsym/report.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

/// Leaves on a wavy stem with drops beside it (un-warping has a path to straighten), a ring of
/// hearts (rotation and reflection) and a row of stars (translation), plus distractors.
std::string mixed_scene(std::uint64_t seed) {
  Rng rng(seed);
  GeneratedScene g;
  GuideCurve stem = sine_curve(Point(80, 300), 840, 110, 1.0, rng.uniform(-0.3, 0.3));
  g.add_path(stem.as_path());
  g.place(motif("leaf"), along(stem, 9, 40, stem.length() / 9.5, 45), Encoding::kPaths, 0);
  g.place(motif("drop"), along(stem, 11, 20, stem.length() / 11.8, 22, -70.0), Encoding::kTransformAttr, 1);
  g.place(motif("heart"), along(circle_curve(Point(300, 750), 150), 8, 0, 2 * kPi * 150 / 8, 40),
          Encoding::kUse, 2);
  g.place(motif("star"), along(line_curve(Point(550, 650), Point(950, 650)), 6, 20, 70, 35), Encoding::kSubpaths, 3);
  for (int k = 0; k < 3; ++k) g.distractor(rng, Point(rng.uniform(100, 900), rng.uniform(100, 900)), 40);
  return g.svg();
}

std::string report_with(const std::string& svg, int threads) {
  DetectOptions options;
  options.threads_ = threads;
  return dump_report(make_report(run_detect(svg, options), options));
}

}  // namespace

TEST_CASE("parallel_for: every task runs exactly once, on any number of threads") {
  for (int threads : {1, 2, 5}) {
    std::vector<int> runs(37, 0);
    std::atomic<int> total{0};
    parallel_for(runs.size(), threads, [&](std::size_t k) {
      ++runs[k];
      ++total;
    });
    CHECK(total == 37);
    CHECK(std::all_of(runs.begin(), runs.end(), [](int r) { return r == 1; }));
  }
  int none = 0;
  parallel_for(0, 2, [&](std::size_t) { ++none; });
  CHECK(none == 0);
}

TEST_CASE("parallel_for_chunks: the chunks cover every index once, in order within a chunk") {
  for (std::size_t count : {0u, 1u, 31u, 32u, 33u, 100u})
    for (int threads : {1, 2, 3}) {
      INFO("count " << count << ", threads " << threads);
      std::vector<int> seen(count, 0);
      std::vector<std::pair<std::size_t, std::size_t>> spans(chunk_count(count, 32));
      parallel_for_chunks(count, 32, threads, [&](std::size_t c, std::size_t begin, std::size_t end) {
        spans[c] = {begin, end};
        for (std::size_t k = begin; k < end; ++k) ++seen[k];
      });
      CHECK(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
      for (std::size_t c = 0; c < spans.size(); ++c) {
        CHECK(spans[c].first == c * 32);
        CHECK(spans[c].second == std::min(count, (c + 1) * 32));
      }
    }
}

TEST_CASE("parallel_for: an exception thrown by a task reaches the caller") {
  for (int threads : {1, 2}) {
    CHECK_THROWS_AS(parallel_for(10, threads,
                                 [](std::size_t k) {
                                   if (k == 3) throw std::runtime_error("task 3");
                                 }),
                    std::runtime_error);
  }
}

TEST_CASE("effective_threads: 0 is the hardware concurrency, at most two, and other values are kept") {
  CHECK(effective_threads(0) >= 1);
  CHECK(effective_threads(0) <= kMaxDefaultThreads);
  CHECK(effective_threads(1) == 1);
  CHECK(effective_threads(3) == 3);
}

TEST_CASE("detect: one thread and two threads give byte-identical reports") {
  std::vector<std::string> scenes = {mixed_scene(1), mixed_scene(2), mixed_scene(3)};
  std::ifstream leaves(std::string(VECSYM_TEST_DATA) + "/examples/leaves.svg");
  std::stringstream text;
  text << leaves.rdbuf();
  REQUIRE(!text.str().empty());
  scenes.push_back(text.str());
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    INFO("scene " << k);
    const std::string one = report_with(scenes[k], 1);
    CHECK(one.find("\"arrangements\"") != std::string::npos);
    CHECK(report_with(scenes[k], 2) == one);
    CHECK(report_with(scenes[k], 3) == one);
  }
}
