#pragma once
// Large arrays filled once (topology, sheets, chords of a mesh of millions of hexes): reserve
// them with a request for transparent huge pages, so that filling one costs a page fault per
// 2 MiB rather than per 4 KiB (and fewer TLB misses when it is read). Only a request: where
// the kernel does not grant huge pages (THP "never", or not Linux) it is a plain reserve.
#include <cstdint>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace funsheet {

/// v.reserve(n), then madvise(MADV_HUGEPAGE) over the whole 2 MiB pages of the reserved
/// range (none for a small array). Pages are only used as they are written.
template <class T>
void reserve_huge(std::vector<T>& v, size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto b = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t lo = (b + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t hi = (b + v.capacity() * sizeof(T)) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

}  // namespace funsheet
