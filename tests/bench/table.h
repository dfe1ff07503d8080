#pragma once
/// A plain-text table: first column left-aligned, the others right-aligned, widths from content.
#include <ostream>
#include <string>
#include <vector>

namespace vecsym::bench {

class Table {
 public:
  explicit Table(std::vector<std::string> headers) : headers_(std::move(headers)) {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

/// `value` with `digits` decimals; "-" for a missing value (NaN).
std::string fixed(double value, int digits);

}  // namespace vecsym::bench
