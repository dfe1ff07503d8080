// vecsym_bench_scene N [FILE]: writes the generated benchmark scene of N elements (see
// scene_layout.h) to FILE or stdout; vecsym_bench_scene --star N K [FILE [path|edges|clones]]:
// the regular star polygon {N/K} as one closed path, as N paths of one edge each or as N <use>
// clones of one spike (tests/support/star_polygon.h). A program of its own so that
// the benchmark, which spawns the processes it measures, stays small (a child's ru_maxrss starts
// at its parent's RSS).
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "generated_scene.h"
#include "support/star_polygon.h"

namespace {

int write(const std::string& svg, const char* path) {
  if (!path) {
    std::cout << svg;
    return std::cout ? 0 : 1;
  }
  std::ofstream out(path);
  out << svg;
  return out ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 4 && argc <= 6 && std::strcmp(argv[1], "--star") == 0 && std::atoi(argv[2]) >= 3 &&
      std::atoi(argv[3]) >= 1) {
    using vecsym::testing::StarDrawing;
    const std::string how = argc == 6 ? argv[5] : "path";
    if (how != "path" && how != "edges" && how != "clones") {
      std::cerr << "vecsym_bench_scene: drawing must be path, edges or clones\n";
      return 2;
    }
    const StarDrawing drawing = how == "edges"    ? StarDrawing::kEdges
                                : how == "clones" ? StarDrawing::kClones
                                                  : StarDrawing::kOnePath;
    const std::string svg = vecsym::testing::star_svg(std::atoi(argv[2]), std::atoi(argv[3]),
                                                      vecsym::Point(500, 500), 400, 0.2, drawing);
    return write(svg, argc >= 5 ? argv[4] : nullptr);
  }
  if (argc < 2 || argc > 3 || std::atoi(argv[1]) <= 0) {
    std::cerr << "usage: vecsym_bench_scene N [FILE] | vecsym_bench_scene --star N K [FILE [path|edges|clones]]\n";
    return 2;
  }
  return write(vecsym::bench::generated_svg(std::atoi(argv[1])), argc == 3 ? argv[2] : nullptr);
}
