// The time limit and the memory budget stage by stage: scan, sample and match stop at an
// expired deadline, and a match budget lowers the candidates per sample and says so
// (the whole runs are in test_bad_input.cpp).
#include <catch2/catch.hpp>

#include <string>
#include <thread>

#include "vecsym/document.h"
#include "vecsym/matching.h"
#include "vecsym/pipeline.h"
#include "vecsym/sampling.h"
#include "vecsym/scene.h"

using namespace vecsym;

namespace {

/// `count` copies of one leaf in a grid of 70 columns (two curves and about four samples each).
Document leaf_grid(int count) {
  std::string doc = "<svg xmlns=\"http://www.w3.org/2000/svg\">\n";
  for (int i = 0; i < count; ++i)
    doc += "<path transform=\"translate(" + std::to_string((i % 70) * 30) + " " + std::to_string((i / 70) * 30) +
           ")\" d=\"M 0 0 C 5 -9 17 -8 21 0 C 16 4 6 6 0 0 Z M 2 0 C 8 -1 14 -1 18 0\"/>\n";
  auto loaded = load_document(doc + "</svg>\n");
  REQUIRE(loaded);
  return *loaded;
}

/// A deadline that has passed.
Deadline expired() {
  const Deadline d = Deadline::after(1e-9);
  while (!d.expired()) std::this_thread::yield();
  return d;
}

}  // namespace

TEST_CASE("scan, sample and match stop at an expired deadline") {
  const Document doc = leaf_grid(200);
  ScanOptions scan_options;
  scan_options.deadline_ = expired();
  CHECK(scan(doc, scan_options).curves_.empty());
  const Scene scene = scan(doc);
  REQUIRE(scene.curves_.size() == 400);
  SampleOptions sample_options;
  sample_options.deadline_ = expired();
  CHECK(sample(scene, sample_options).size() == 0);
  const Samples samples = sample(scene);
  REQUIRE(samples.size() > 0);
  MatchOptions match_options;
  match_options.deadline_ = expired();
  CHECK(match(samples, match_options).empty());
  CHECK_FALSE(match(samples).empty());
}

TEST_CASE("a match budget lowers the candidates per sample, and a budget the matches keep within") {
  const Scene scene = scan(leaf_grid(5000));  // 20,000 samples: enough chunks for the pilot
  const Samples samples = sample(scene);
  const std::vector<Match> all = match(samples);
  MatchDegraded degraded;
  MatchOptions budget;
  budget.max_matches_ = all.size() / 10;
  budget.degraded_ = &degraded;
  const std::vector<Match> some = match(samples, budget, 2);
  CHECK(degraded.candidates_ > 0);
  CHECK(degraded.candidates_ < MatchOptions{}.max_candidates_);
  CHECK(some.size() <= 2 * budget.max_matches_);
  CHECK(some.size() < all.size());
  // The same on one thread: the pilot and the caps do not depend on the number of threads.
  MatchDegraded one_thread;
  budget.degraded_ = &one_thread;
  CHECK(match(samples, budget, 1).size() == some.size());
  CHECK(one_thread.candidates_ == degraded.candidates_);
  // A budget that holds changes nothing.
  MatchDegraded none;
  budget.max_matches_ = all.size() * 2;
  budget.degraded_ = &none;
  CHECK(match(samples, budget, 2).size() == all.size());
  CHECK(none.candidates_ == 0);
  CHECK_FALSE(none.cut_);
}

TEST_CASE("the memory budget widens the sample spacing and leaves curves out, and says so") {
  const Document doc = leaf_grid(2000);
  ScanOptions scan_options;
  scan_options.max_bytes_ = 400 * 1000;  // a few hundred of the 4,000 curves
  const Scene cut = scan(doc, scan_options);
  CHECK(cut.curves_.size() < 4000);
  CHECK(cut.curves_.size() > 0);
  CHECK(cut.memory_cut_ == 4000 - cut.curves_.size());
  CHECK(cut.skipped_.use_limit_ == int(cut.memory_cut_));
  SampleOptions sample_options;
  sample_options.spacing_ = 0.0005;  // ~20 samples a curve
  const Samples fine = sample(cut, sample_options);
  sample_options.max_bytes_ = fine.size() * 400 / 2;  // half of them (400 bytes a sample)
  const Samples sparse = sample(cut, sample_options);
  CHECK(sparse.size() < fine.size());
  CHECK(sparse.unbudgeted_spacing_ == Approx(fine.spacing_));
  CHECK(sparse.spacing_ > fine.spacing_);
  CHECK(fine.unbudgeted_spacing_ == 0);
}
