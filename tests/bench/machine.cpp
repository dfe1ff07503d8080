// this_machine() and load averages, from /proc and uname.
#include "machine.h"

#include <sys/utsname.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

namespace vecsym::bench {

Machine this_machine() {
  Machine m;
  m.cores_ = std::thread::hardware_concurrency();
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      m.cpu_ = line.substr(line.find(':') + 2);
      break;
    }
  std::ifstream mem("/proc/meminfo");
  for (std::string key; mem >> key;) {
    double kb = 0;
    mem >> kb;
    if (key == "MemTotal:") {
      m.memory_gb_ = kb / (1024.0 * 1024.0);
      break;
    }
    mem.ignore(256, '\n');
  }
  utsname u{};
  if (uname(&u) == 0) m.kernel_ = std::string(u.sysname) + " " + u.release;
  return m;
}

std::string load_average() {
  double l[3] = {-1, -1, -1};
  if (getloadavg(l, 3) != 3) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

double load_now() {
  double l[1] = {-1};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

}  // namespace vecsym::bench
