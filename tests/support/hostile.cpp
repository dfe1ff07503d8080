// Hostile documents (hostile.h).
#include "hostile.h"

#include <cstdio>

namespace vecsym::testing {
namespace {

constexpr const char* kOpen =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\">\n";
/// One leaf: a closed outline and an open midrib (three cubic segments and a line in all).
constexpr const char* kLeaf = "M 0 0 C 5 -9 17 -8 21 0 C 16 4 6 6 0 0 Z M 2 0 C 8 -1 14 -1 18 0";

}  // namespace

std::string leaf_row(std::size_t leaves) {
  std::string doc = kOpen;
  doc.reserve(leaves * 100 + 200);
  char line[256];
  for (std::size_t i = 0; i < leaves; ++i) {
    std::snprintf(line, sizeof line, "<path id=\"l%zu\" transform=\"translate(%zu 0)\" d=\"%s\"/>\n", i, i * 30, kLeaf);
    doc += line;
  }
  return doc + "</svg>\n";
}

std::string use_fan_out(const std::vector<int>& fans) {
  std::string doc = kOpen;
  doc += std::string("<defs><path id=\"u0\" d=\"") + kLeaf + "\"/>\n";
  double step = 30;  // each level's copies sit side by side, the row of the level below apart
  for (std::size_t level = 1; level <= fans.size(); ++level) {
    doc += "<g id=\"u" + std::to_string(level) + "\">";
    for (int j = 0; j < fans[level - 1]; ++j) {
      char use[128];
      std::snprintf(use, sizeof use, "<use xlink:href=\"#u%zu\" x=\"%.0f\"/>", level - 1, j * step);
      doc += use;
    }
    doc += "</g>\n";
    step *= fans[level - 1];
  }
  return doc + "</defs><use id=\"top\" xlink:href=\"#u" + std::to_string(fans.size()) + "\"/>\n</svg>\n";
}

std::size_t use_fan_out_elements(const std::vector<int>& fans) {
  std::size_t below = 1;  // the leaf
  for (int fan : fans) below = 1 + std::size_t(fan) * (1 + below);
  return below;
}

std::string use_chain(int depth) {
  std::string doc = kOpen;
  doc += std::string("<defs><path id=\"c0\" d=\"") + kLeaf + "\"/>\n";
  for (int level = 1; level < depth; ++level)
    doc += "<g id=\"c" + std::to_string(level) + "\"><use xlink:href=\"#c" + std::to_string(level - 1) +
           "\" x=\"1\"/></g>\n";
  doc += "</defs><use id=\"top\" xlink:href=\"#c" + std::to_string(depth - 1) + "\"/>\n";
  // Three plain leaves beside it, so that a cut chain still leaves something to detect.
  for (int k = 0; k < 3; ++k)
    doc += "<path id=\"p" + std::to_string(k) + "\" transform=\"translate(" + std::to_string(100 + 40 * k) +
           " 50)\" d=\"" + kLeaf + "\"/>\n";
  return doc + "</svg>\n";
}

std::string huge_symbol(std::size_t paths) {
  std::string doc = kOpen;
  doc.reserve(paths * 100 + 300);
  doc += "<defs><symbol id=\"big\" overflow=\"visible\">\n";
  char line[256];
  for (std::size_t i = 0; i < paths; ++i) {
    std::snprintf(line, sizeof line, "<path transform=\"translate(%zu %zu)\" d=\"%s\"/>\n", (i % 500) * 30,
                  (i / 500) * 30, kLeaf);
    doc += line;
  }
  return doc + "</symbol></defs>\n<use id=\"once\" xlink:href=\"#big\"/>\n</svg>\n";
}

}  // namespace vecsym::testing
