// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HugePageNew.cxx
 * @brief Global operator new that puts large arrays on transparent huge pages (issue 16).
 *
 * Linked into an executable (the command line, the benchmarks), never into a library: a
 * program opts in by listing this file among its sources, so Python and ParaView processes
 * keep their allocator. Every block comes from malloc (or posix_memalign) and goes back
 * with free(). From the first block of 1 MiB on, glibc's heap is advised with
 * madvise(MADV_HUGEPAGE) as it grows (the effect of glibc's glibc.malloc.hugetlb=1 tunable
 * for the main arena, without an environment variable), blocks under 32 MiB always come
 * from that heap, and blocks of 32 MiB and more are mapped 2 MiB-aligned and advised.
 *
 * Why: the core's arrays (half-edges, edges, frame, trees) are fresh memory at each stage,
 * and on Linux with transparent huge pages in "madvise" mode (Debian's default) each
 * first-touched 4 KiB page is one page fault, several microseconds in a VM; one huge-page
 * fault maps 512 of them. Measured in Testing/Benchmarks/README.md ("Page faults, huge
 * pages, threads and genus 1000"). The addresses change, never the contents: results are
 * bit-identical. Disabled by CURVATURECYCLES_HUGE_PAGES=0 in the environment (for
 * comparisons); plain malloc where MADV_HUGEPAGE or glibc is missing; absent under
 * AddressSanitizer.
 */
#include "AddressSanitizer.h" // CURVATURECYCLES_ASAN
#if defined(CURVATURECYCLES_ASAN)
// AddressSanitizer has its own operator new (it checks new/delete pairs): keep it.
#else
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h> // sbrk
#endif
#if defined(__GLIBC__)
#include <malloc.h> // mallopt
#endif

namespace
{

constexpr std::size_t HugePage = std::size_t(1) << 21;
/** Blocks from here up are heap arrays worth advising (a third of the points or faces of a
 * 500k-face mesh), and from Mapped up glibc maps them apart (mmap). */
constexpr std::size_t Large = std::size_t(1) << 20;
constexpr std::size_t Mapped = std::size_t(32) << 20;

#if defined(__linux__) && defined(MADV_HUGEPAGE) && defined(__GLIBC__)
#define CURVATURECYCLES_HUGE_PAGE_NEW 1
/**
 * The heap's state: glibc's main arena grows by brk, so its memory is the range from the
 * break at start-up to the current break. Advising that whole range (again whenever the
 * break moved) is what glibc's own glibc.malloc.hugetlb=1 tunable does for the main arena,
 * without an environment variable: small and large blocks side by side share huge pages.
 */
struct Heap
{
  std::mutex Lock;
  std::uintptr_t Start = 0;
  std::uintptr_t Break = 0;
  bool Enabled = false;

  Heap()
  {
    const char* v = std::getenv("CURVATURECYCLES_HUGE_PAGES");
    this->Enabled = !(v && v[0] == '0');
    if (this->Enabled)
    {
      // A fixed threshold: blocks under 32 MiB always come from the (advised) heap; glibc's
      // dynamic threshold would otherwise map some of them apart. Freed heap memory is kept
      // up to 64 MiB above the top, as the dynamic threshold does, so that the next stage
      // reuses it instead of faulting it in again.
      mallopt(M_MMAP_THRESHOLD, static_cast<int>(Mapped));
      mallopt(M_TRIM_THRESHOLD, static_cast<int>(2 * Mapped));
      // The heap grows by at least 16 MiB of (untouched) address space at a time: memory
      // advised before its first touch, whose end (not on a huge page) is reached less often.
      mallopt(M_TOP_PAD, static_cast<int>(Mapped / 2));
      this->Start = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(HugePage - 1);
    }
  }

  /** Advises the heap if the break moved since the last call. */
  void Advise()
  {
    std::lock_guard<std::mutex> guard(this->Lock);
    const auto now = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (now != this->Break && now > this->Start)
    {
      madvise(reinterpret_cast<void*>(this->Start), (now - this->Start) & ~std::uintptr_t(4095),
        MADV_HUGEPAGE);
      this->Break = now;
    }
  }
};

Heap& TheHeap()
{
  static Heap heap;
  return heap;
}
#endif

void* Allocate(std::size_t n) noexcept
{
#if CURVATURECYCLES_HUGE_PAGE_NEW
  if (n >= Large)
  {
    Heap& heap = TheHeap();
    if (heap.Enabled && n >= Mapped)
    {
      // Mapped apart: aligned, so that all of it but the tail is in whole huge pages.
      void* p = nullptr;
      if (posix_memalign(&p, HugePage, n) != 0)
      {
        return nullptr;
      }
      madvise(p, n & ~(HugePage - 1), MADV_HUGEPAGE);
      return p;
    }
    void* p = std::malloc(n);
    if (p && heap.Enabled)
    {
      heap.Advise();
    }
    return p;
  }
#endif
  return std::malloc(n ? n : 1);
}

void* AllocateOrThrow(std::size_t n)
{
  for (;;)
  {
    if (void* p = Allocate(n))
    {
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (!handler)
    {
      throw std::bad_alloc();
    }
    handler();
  }
}

} // namespace

void* operator new(std::size_t n)
{
  return AllocateOrThrow(n);
}

void* operator new[](std::size_t n)
{
  return AllocateOrThrow(n);
}

void* operator new(std::size_t n, const std::nothrow_t&) noexcept
{
  try
  {
    return AllocateOrThrow(n);
  }
  catch (...)
  {
    return nullptr;
  }
}

void* operator new[](std::size_t n, const std::nothrow_t&) noexcept
{
  try
  {
    return AllocateOrThrow(n);
  }
  catch (...)
  {
    return nullptr;
  }
}

void operator delete(void* p) noexcept
{
  std::free(p);
}

void operator delete[](void* p) noexcept
{
  std::free(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  std::free(p);
}

void operator delete[](void* p, std::size_t) noexcept
{
  std::free(p);
}

void operator delete(void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}

void operator delete[](void* p, const std::nothrow_t&) noexcept
{
  std::free(p);
}

#endif // CURVATURECYCLES_ASAN
