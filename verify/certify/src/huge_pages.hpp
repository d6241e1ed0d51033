#pragma once
// The certifier's large arrays (a few bytes to a few dozen per simplex, hundreds of megabytes
// at scale) on transparent huge pages where Linux offers them on request (madvise mode):
// each fresh 4 KiB page otherwise costs a page fault when first written, a tenth of the
// certifier's time on a virtual machine. Advice only: without it the arrays are the same.

#include <cstddef>
#include <cstdint>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace tents::verify::detail {

// The whole 2 MiB pages inside [data, data + bytes).
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHuge - 1);
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// v.reserve(n), its buffer advised before anything is written to it.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(T));
}

// v.assign(n, value) on huge pages.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& value) {
  reserve_huge(v, n);
  v.assign(n, value);
}

}  // namespace tents::verify::detail
