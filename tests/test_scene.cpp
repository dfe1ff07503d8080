#include <catch2/catch.hpp>

#include "support/scene_fixture.h"

TEST_CASE("a rect gives one closed curve") {
  const auto scene = vecsym::test::scan_svg("<rect id='r' width='10' height='5'/>");
  REQUIRE(scene.curves_.size() == 1);
  CHECK(scene.curves_[0].closed_);
  CHECK(scene.nodes_[0].id_ == "r");
}
