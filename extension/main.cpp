// The executable `vecsym` (cli.h does the work).
#include <cstdio>
#include <new>

#include "cli.h"
#include "heap.h"

namespace {

/// Exit status when memory runs out despite the budget (the clear errors exit kExitError).
constexpr int kExitOutOfMemory = 1;

}  // namespace

int main(int argc, char** argv) {
  vecsym::prepare_heap();
  // Never die of std::bad_alloc: one line (written without allocating), nothing on stdout (the
  // commands print only after they succeed), exit 1.
  try {
    return vecsym::run_cli(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("vecsym: out of memory (a lower detect --max-memory-mb degrades detection to fit)\n", stderr);
    std::fflush(stderr);
    return kExitOutOfMemory;
  }
}
