// The process heap (extension/heap.h): prepare_heap() takes its reserve at once, gives nothing
// back when a large block is freed, and serves blocks up to twice it from the heap.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "heap.h"

using namespace vecsym;

TEST_CASE("prepare_heap takes its reserve at once and keeps it") {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  if (mallinfo2().arena == 0) {  // the heap exists by now unless malloc is another's (valgrind)
    WARN("malloc is not glibc's: nothing to set up");
    return;
  }
  HeapOptions options;
  options.reserve_mb_ = 32;
  prepare_heap(options);
  const std::size_t reserve = std::size_t(options.reserve_mb_) << 20;
  // The heap holds the reserve before anything asks for it.
  CHECK(mallinfo2().arena >= reserve);
  // A block larger than the default mmap threshold (128 KiB) comes from the heap, not from a
  // mapping of its own, and the heap keeps its room once it is freed (no trim).
  const std::size_t mapped_before = mallinfo2().hblkhd;
  void* big = std::malloc(4u << 20);  // below the reserve
  REQUIRE(big);
  std::memset(big, 1, 4u << 20);
  CHECK(mallinfo2().hblkhd == mapped_before);
  const std::size_t arena = mallinfo2().arena;
  std::free(big);
  CHECK(mallinfo2().arena == arena);
  // Threads share the one arena: blocks taken on another thread come from the same heap.
  std::thread worker([] {
    std::vector<char> v(1u << 20, 2);
    CHECK(v.back() == 2);
  });
  worker.join();
  CHECK(mallinfo2().hblkhd == mapped_before);
#else
  WARN("glibc's allocator is not in use (a sanitizer's or another C library's): nothing to set up");
  prepare_heap();
#endif
}
