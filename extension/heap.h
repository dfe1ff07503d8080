#pragma once
/// The process heap, set up once at the start of main() for a short run that allocates much:
/// see prepare_heap().

namespace vecsym {

/// How the heap is set up (defaults: the ones measured in docs/performance.md).
struct HeapOptions {
  /// Room the heap takes from the system at once, in MiB (default 64). Pages not touched are
  /// never resident: this is address space, not memory.
  int reserve_mb_ = 64;
  /// Mark the reserved room for transparent huge pages (default true): one page fault per
  /// 2 MiB touched instead of one per 4 KiB.
  bool huge_pages_ = true;
};

/// Sets up glibc's allocator for one detection (a process that allocates, frees and exits):
/// - blocks below twice reserve_mb_ come from the one heap, which grows reserve_mb_ at
///   a time, is not trimmed before exit and is shared by all threads (one arena), so that
///   memory freed by one stage or thread is reused by the next instead of being mapped again;
///   larger blocks are mapped apart, as before, and give their address space back when freed;
/// - the first reserve_mb_ are marked for transparent huge pages (madvise, the kernel's
///   "madvise" mode).
/// On a virtual machine whose page faults cost ~20 µs, the wreath's run touched ~5,000 fresh
/// pages, a third of its CPU time. Does nothing on other C libraries. Results do not depend on it.
void prepare_heap(const HeapOptions& options = {});

}  // namespace vecsym
