// Placeholder entry point until the command line lands (branch ext replaces this file).
#include <cstdio>

#include "version.h"

int main() {
  std::puts(vecsym::version_string());
  return 0;
}
