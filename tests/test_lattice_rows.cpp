// Rows of a lattice (arrange_lattice_rows): a wallpaper pattern's elements come out as one linear
// arrangement per row along the lattice direction of the longest rows, replacing the fragments
// the chains of §4.4 give on a grid; friezes keep their own arrangement; turning the drawing
// turns the rows with it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "support/scenes.h"

using namespace vecsym;
using namespace vecsym::testing;

namespace {

std::string svg_of(const std::string& body, double turn_deg = 0) {
  char g[128];
  std::snprintf(g, sizeof g, "<g transform=\"rotate(%g 500 500)\">", turn_deg);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000\" height=\"1000\" viewBox=\"0 0 1000 1000\">" +
         std::string(g) + body + "</g></svg>\n";
}

/// An asymmetric motif (a flag: a pole and a pennant) at (x, y).
std::string flag(double x, double y) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<path style=\"fill:none;stroke:#000\" d=\"M %g %g L %g %g L %g %g C %g %g %g %g %g %g\"/>", x, y, x,
                y - 40, x + 25, y - 32, x + 15, y - 28, x + 8, y - 24, x, y - 22);
  return buf;
}

std::string dot(double x, double y, double r) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "<circle cx=\"%g\" cy=\"%g\" r=\"%g\"/>", x, y, r);
  return buf;
}

/// Arrangements, and how many of them are linear with `count` elements at `spacing`.
struct Rows {
  std::size_t arrangements_ = 0, rows_ = 0, elements_ = 0;
};

Rows rows_of(const Detection& d, std::size_t count, double spacing) {
  Rows r;
  r.arrangements_ = d.arrangements_.size();
  r.elements_ = d.elements_.elements_.size();
  for (const Arrangement& a : d.arrangements_)
    r.rows_ += a.kind_ == ArrangementKind::kLinear && a.elements_.size() == count &&
               std::abs(a.spacing_ - spacing) < 0.01 * spacing;
  return r;
}

}  // namespace

TEST_CASE("lattice rows: a grid of 6 x 5 dots is five rows of six, square or hexagonal, at any turn") {
  for (const bool hexagonal : {false, true})
    for (const double turn : {0.0, 30.0, 117.0}) {
      INFO((hexagonal ? "hexagonal" : "square") << " grid turned by " << turn);
      std::string body;
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 6; ++i)
          body += hexagonal ? dot(250 + 100 * i + 50 * (j % 2), 300 + 86.6025 * j, 12)
                            : dot(250 + 100 * i, 300 + 100 * j, 12);
      const Detection d = run_detect(svg_of(body, turn));
      REQUIRE(d.patterns_.size() == 1);
      const Rows r = rows_of(d, 6, 100);
      CHECK(r.elements_ == 30);
      CHECK(r.rows_ == 5);
      CHECK(r.arrangements_ == 5);
      std::set<std::string> ids;
      for (const Arrangement& a : d.arrangements_) {
        CHECK(a.confidence_ == 1.0);
        ids.insert(a.id_);
      }
      CHECK(ids == std::set<std::string>{"a1", "a2", "a3", "a4", "a5"});  // the fragments' ids are free again
      if (turn == 0.0 && !hexagonal) {  // the chains of §4.4 alone fragment the square grid
        DetectOptions chains;
        chains.arrangement_.lattice_rows_ = false;
        CHECK(rows_of(run_detect(svg_of(body, turn), chains), 6, 100).rows_ < 5);
      }
    }
}

TEST_CASE("lattice rows: a grid of asymmetric motifs is rows along its longer side") {
  std::string body;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 7; ++i) body += flag(150 + 110 * i, 250 + 120 * j);
  const Detection d = run_detect(svg_of(body));
  REQUIRE(d.patterns_.size() == 1);
  CHECK(d.patterns_[0].kind_ == PatternKind::kWallpaper);
  const Rows r = rows_of(d, 7, 110);
  CHECK(r.rows_ == 4);
  CHECK(r.arrangements_ == 4);
  DetectOptions chains;
  chains.arrangement_.lattice_rows_ = false;
  INFO("without lattice rows: " << rows_of(run_detect(svg_of(body), chains), 7, 110).rows_ << " rows of 7");
}

TEST_CASE("lattice rows: a frieze keeps its one arrangement") {
  std::string body;
  for (int i = 0; i < 8; ++i) body += flag(150 + 90 * i, 500);
  const Detection d = run_detect(svg_of(body));
  const Rows r = rows_of(d, 8, 90);
  CHECK(r.rows_ == 1);
  CHECK(r.arrangements_ == 1);
}
