#pragma once
/// What the benchmark ran on: CPU, cores, memory, kernel, and how busy the machine was.
#include <string>

namespace vecsym::bench {

struct Machine {
  std::string cpu_;       ///< /proc/cpuinfo "model name"
  unsigned cores_ = 0;    ///< logical CPUs
  double memory_gb_ = 0;  ///< MemTotal
  std::string kernel_;    ///< uname sysname + release
};

Machine this_machine();

/// The 1, 5 and 15 minute load averages, formatted "a b c".
std::string load_average();
/// The 1-minute load average (negative when unknown).
double load_now();

}  // namespace vecsym::bench
