/// parse_transform: every form of SVG 1.1 §7.6, lists, and the rule that an invalid list is
/// ignored as a whole (returns nullopt).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "vecsym/scene.h"

using vecsym::Affine;
using vecsym::Point;
using vecsym::parse_transform;

namespace {

/// Where the transform parsed from `text` maps `p` (REQUIREs that it parses).
Point apply(const char* text, Point p) {
  const auto m = parse_transform(text);
  INFO(text);
  REQUIRE(m.has_value());
  return p * *m;
}

void check_point(Point got, Point expected) {
  INFO("got " << got[0] << "," << got[1] << " expected " << expected[0] << "," << expected[1]);
  CHECK(got[0] == Approx(expected[0]).margin(1e-9));
  CHECK(got[1] == Approx(expected[1]).margin(1e-9));
}

}  // namespace

TEST_CASE("empty transform is the identity") {
  REQUIRE(parse_transform("").has_value());
  CHECK(parse_transform("")->isIdentity());
  CHECK(parse_transform("  \n\t ")->isIdentity());
}

TEST_CASE("matrix") {
  check_point(apply("matrix(1 2 3 4 5 6)", {1, 1}), {1 + 3 + 5, 2 + 4 + 6});
  check_point(apply("matrix(1,2,3,4,5,6)", {2, 0}), {2 + 5, 4 + 6});
  check_point(apply("matrix( 1 , 2 ,3,4 5 6 )", {0, 1}), {3 + 5, 4 + 6});
}

TEST_CASE("translate with one or two arguments") {
  check_point(apply("translate(10)", {1, 1}), {11, 1});
  check_point(apply("translate(10,20)", {1, 1}), {11, 21});
  check_point(apply("translate(10-20)", {0, 0}), {10, -20});  // sign separates numbers
  check_point(apply("translate(.5.5)", {0, 0}), {0.5, 0.5});
  check_point(apply("translate(1e1 -1E-1)", {0, 0}), {10, -0.1});
}

TEST_CASE("scale with one or two arguments") {
  check_point(apply("scale(2)", {3, 4}), {6, 8});
  check_point(apply("scale(2 -1)", {3, 4}), {6, -4});
}

TEST_CASE("rotate about the origin and about a centre") {
  // SVG angles run from +x towards +y.
  check_point(apply("rotate(90)", {1, 0}), {0, 1});
  check_point(apply("rotate(-90)", {1, 0}), {0, -1});
  check_point(apply("rotate(180, 10, 10)", {0, 0}), {20, 20});
  check_point(apply("rotate(90 10 0)", {10, 0}), {10, 0});  // the centre is fixed
  check_point(apply("rotate(90 10 0)", {11, 0}), {10, 1});
}

TEST_CASE("skewX and skewY") {
  check_point(apply("skewX(45)", {0, 1}), {1, 1});
  check_point(apply("skewX(45)", {1, 0}), {1, 0});
  check_point(apply("skewY(45)", {1, 0}), {1, 1});
  check_point(apply("skewY(45)", {0, 1}), {0, 1});
}

TEST_CASE("lists apply right to left, separated by whitespace and/or commas") {
  // translate(10) rotate(90): first rotate, then translate.
  check_point(apply("translate(10) rotate(90)", {1, 0}), {10, 1});
  check_point(apply("rotate(90) translate(10)", {1, 0}), {0, 11});
  check_point(apply("translate(10),rotate(90)", {1, 0}), {10, 1});
  check_point(apply("translate(10) , rotate(90)", {1, 0}), {10, 1});
  check_point(apply("translate(10)rotate(90)", {1, 0}), {10, 1});
  check_point(apply("scale(2) translate(1 1) scale(3)", {1, 1}), {8, 8});
}

TEST_CASE("invalid lists are rejected as a whole") {
  for (const char* bad : {"translate(", "translate(1,)", "translate()", "rotate(1 2)", "matrix(1 2 3 4 5)",
                          "scale(1 2 3)", "frobnicate(1)", "translate(1) junk", "translate(1),",
                          "translate 1", "translate(1 2) ,, scale(2)", "translate(1e)", "translate(nan)",
                          "translate(inf)", "skewX(1 2)", "(1)", ",translate(1)"}) {
    INFO(bad);
    CHECK_FALSE(parse_transform(bad).has_value());
  }
}

TEST_CASE("huge numbers give non-finite transforms instead of failing to parse") {
  const auto m = parse_transform("scale(1e999)");
  REQUIRE(m.has_value());
  CHECK(std::isinf((*m)[0]));
  const auto tiny = parse_transform("scale(1e-999)");
  REQUIRE(tiny.has_value());
  CHECK((*tiny)[0] == 0.0);
}

TEST_CASE("a list of 10,000 entries parses in order") {
  std::string text;
  for (int i = 0; i < 10000; ++i) text += "translate(1 0) ";
  check_point(apply(text.c_str(), {0, 0}), {10000, 0});
}
