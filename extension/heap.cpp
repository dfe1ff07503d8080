// prepare_heap(): glibc's allocator for a short run that allocates much (heap.h).
#include "heap.h"

#include <cstdint>
#include <cstdlib>  // before the test: defines __GLIBC__

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace vecsym {

void prepare_heap(const HeapOptions& options) {
#if defined(__GLIBC__)
  const std::size_t reserve = std::size_t(options.reserve_mb_) << 20;
  // Blocks below twice the reserve come from the heap (each block mapped apart was faulted in
  // page by page and unmapped when freed: the wreath took 1,000 faults with a quarter of the
  // reserve, 730 with twice); larger ones are still mapped apart, so that their address space
  // goes back when they are freed. Nothing is trimmed.
  const std::size_t mapped = 2 * reserve;
  mallopt(M_MMAP_THRESHOLD, int(mapped));
  mallopt(M_TRIM_THRESHOLD, int(4 * reserve));
  mallopt(M_TOP_PAD, int(reserve));
  mallopt(M_ARENA_MAX, 1);
  if (!options.huge_pages_) return;
  // Growing the heap by `reserve` now (a block taken and given back: volatile, so that the
  // pair is not elided) puts the room to be marked between the first block and the break.
  void* volatile first = std::malloc(1);
  void* volatile room = std::malloc(reserve / 2);
  const auto begin = reinterpret_cast<std::uintptr_t>(first);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(room);
  std::free(first);
  constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
  const std::uintptr_t from = (begin + kHugePage - 1) & ~(kHugePage - 1);
  // Only the room just taken: an allocator that does not use the break (a sanitizer's, or
  // valgrind's) leaves its blocks far from it, and nothing is marked.
  if (first && end > from && end - from <= 2 * reserve)
    madvise(reinterpret_cast<void*>(from), end - from, MADV_HUGEPAGE);
#else
  (void)options;
#endif
}

}  // namespace vecsym
