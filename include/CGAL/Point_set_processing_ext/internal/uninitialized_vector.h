// Copyright (c) 2026 Point_set_processing_ext contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_UNINITIALIZED_VECTOR_H
#define CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_UNINITIALIZED_VECTOR_H

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Point_set_processing_ext {
namespace internal {

// The allocator of the large per-point and per-neighbor arrays (hundreds of megabytes for 10^6
// points):
// - resize() leaves new elements uninitialized: they are written right after, and zero-filling
//   first, in one thread, costs a quarter of an all-points query pass;
// - on Linux, large blocks are 2 MiB aligned and marked MADV_HUGEPAGE: first-touch page faults
//   of 4 KiB pages cost as much again as the queries on virtual machines (the manual's
//   10^7-point table), huge pages cut their number 512-fold. Elsewhere plain new/delete. From 4 MiB on:
//   rounding up to whole huge pages then wastes less than a third.
template <typename T>
struct Uninitialized_allocator : std::allocator<T>
{
  using value_type = T;
  template <typename U>
  struct rebind
  {
    using other = Uninitialized_allocator<U>;
  };
  Uninitialized_allocator() = default;
  template <typename U>
  Uninitialized_allocator(const Uninitialized_allocator<U>&) noexcept
  {}
  static constexpr std::size_t huge_page = std::size_t(1) << 21;
  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if(bytes >= 2 * huge_page) {
      void* p = std::aligned_alloc(huge_page, (bytes + huge_page - 1) / huge_page * huge_page);
      if(p == nullptr)
        throw std::bad_alloc();
      madvise(p, bytes, MADV_HUGEPAGE); // a hint: failure only costs speed
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n * sizeof(T) >= 2 * huge_page) {
      std::free(p);
      return;
    }
#endif
    std::allocator<T>::deallocate(p, n);
  }
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new(static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new(static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <typename T>
using Uninitialized_vector = std::vector<T, Uninitialized_allocator<T>>;

} // namespace internal
} // namespace Point_set_processing_ext
} // namespace CGAL

#endif // CGAL_POINT_SET_PROCESSING_EXT_INTERNAL_UNINITIALIZED_VECTOR_H
