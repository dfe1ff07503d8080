#pragma once
/// Hostile documents for the bad-input catalogue (tests/test_bad_input.cpp), generated rather
/// than stored: rows of hundreds of thousands of copies, `<use>` fan-outs, huge symbols.
#include <cstddef>
#include <string>
#include <vector>

namespace vecsym::testing {

/// A flat `<svg>` of `leaves` copies of one leaf in a row, each a `<path>` with its own
/// translate and id (about 123 bytes a leaf: 400,000 leaves are 49 MB).
std::string leaf_row(std::size_t leaves);

/// `<use>` fan-out: a leaf in `<defs>`, then one group per entry of `fans`, each group holding
/// fans[level] uses of the group below (x offsets keep the copies apart), and one `<use>` of the
/// top group. The copies drawn are the product of `fans`.
std::string use_fan_out(const std::vector<int>& fans);

/// Elements the scanner instantiates through `<use>` for use_fan_out(fans): each group and use
/// inside an instance, and each leaf (ScanOptions::max_use_elements_ counts these).
std::size_t use_fan_out_elements(const std::vector<int>& fans);

/// A chain of `depth` nested `<use>`: use_k references group k−1, which holds one `<use>` of
/// group k−2 …, down to the leaf (ScanOptions::max_use_depth_ counts the links).
std::string use_chain(int depth);

/// One `<symbol>` of `paths` leaves in a grid, referenced once by a `<use>`.
std::string huge_symbol(std::size_t paths);

}  // namespace vecsym::testing
