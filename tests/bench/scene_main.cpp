// vecsym_bench_scene N [FILE]: writes the generated benchmark scene of N elements (see
// scene_layout.h) to FILE or stdout. A program of its own so that the benchmark, which spawns
// the processes it measures, stays small (a child's ru_maxrss starts at its parent's RSS).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "generated_scene.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || std::atoi(argv[1]) <= 0) {
    std::cerr << "usage: vecsym_bench_scene N [FILE]\n";
    return 2;
  }
  const std::string svg = vecsym::bench::generated_svg(std::atoi(argv[1]));
  if (argc == 2) {
    std::cout << svg;
    return std::cout ? 0 : 1;
  }
  std::ofstream out(argv[2]);
  out << svg;
  return out ? 0 : 1;
}
