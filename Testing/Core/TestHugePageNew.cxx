// SPDX-License-Identifier: BSD-3-Clause
// HugePageNew (issue 16): the executable's operator new returns usable, aligned memory at
// every size of each of its paths (plain malloc, the advised heap from 1 MiB, 2 MiB-aligned
// blocks from 32 MiB), keeps its contents through vector growth, and fails the way the
// standard says (std::bad_alloc, the new_handler called first, nullptr for nothrow). The
// page-fault saving itself is a measurement (Testing/Benchmarks/README.md), printed here.
#include "StageTimes.h"
#include "TestChecker.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <numeric>
#include <string>
#include <vector>

#include "AddressSanitizer.h" // CURVATURECYCLES_ASAN

using namespace curvaturecycles;

namespace
{

testing::Checker Check;

#if !defined(CURVATURECYCLES_ASAN)
int handlerCalls = 0;

void CountingHandler()
{
  ++handlerCalls;
  std::set_new_handler(nullptr); // the next failure throws
}

/** A size no allocator can satisfy, hidden from the optimizer. */
std::size_t Impossible()
{
  volatile std::size_t n = std::numeric_limits<std::size_t>::max() / 4;
  return n;
}
#endif

} // namespace

int main()
{
#if defined(CURVATURECYCLES_ASAN)
  const bool enabled = false; // AddressSanitizer's operator new is kept
#else
  const bool enabled = !(std::getenv("CURVATURECYCLES_HUGE_PAGES") &&
    std::getenv("CURVATURECYCLES_HUGE_PAGES")[0] == '0');
#endif
  const std::size_t MiB = std::size_t(1) << 20;
  for (std::size_t n : { std::size_t(0), std::size_t(1), std::size_t(100), MiB - 1, MiB,
         3 * MiB + 5, 33 * MiB, 40 * MiB + 3 })
  {
    auto* p = new unsigned char[n];
    const auto address = reinterpret_cast<std::uintptr_t>(p);
    Check(address % alignof(std::max_align_t) == 0, "aligned for any type, " + std::to_string(n));
    if (n >= 32 * MiB && enabled)
    {
      Check(address % (2 * MiB) == 0, "blocks from 32 MiB start on a huge page");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      p[i] = static_cast<unsigned char>(i * 7 + 3);
    }
    bool same = true;
    for (std::size_t i = 0; i < n; ++i)
    {
      same = same && p[i] == static_cast<unsigned char>(i * 7 + 3);
    }
    Check(same, "contents kept, " + std::to_string(n) + " bytes");
    delete[] p;
  }

  // A vector growing through every path: the values survive each reallocation.
  std::vector<std::int64_t> v;
  const long long faults0 = ProcessUsage::Now().MinorFaults;
  for (std::int64_t i = 0; i < 6000000; ++i) // 48 MB at the end
  {
    v.push_back(i);
  }
  const long long faults = ProcessUsage::Now().MinorFaults - faults0;
  std::int64_t expected = 0;
  for (std::int64_t i = 0; i < 6000000; ++i)
  {
    expected += i;
  }
  Check(std::accumulate(v.begin(), v.end(), std::int64_t(0)) == expected, "vector growth");
  std::printf("growing a vector to 48 MB: %lld minor page faults (%s)\n", faults,
    enabled ? "huge pages advised" : "CURVATURECYCLES_HUGE_PAGES=0");

#if !defined(CURVATURECYCLES_ASAN)
  // Failure: the handler runs, then std::bad_alloc; nothrow gives nullptr. (AddressSanitizer's
  // own operator new reports an impossible size as an error instead, by default.)
  bool threw = false;
  std::set_new_handler(CountingHandler);
  try
  {
    auto* p = new unsigned char[Impossible()];
    delete[] p;
  }
  catch (const std::bad_alloc&)
  {
    threw = true;
  }
  Check(threw && handlerCalls == 1, "new_handler called once, then std::bad_alloc");
  auto* q = new (std::nothrow) unsigned char[Impossible()];
  Check(q == nullptr, "nothrow new returns nullptr");
  threw = false;
  try
  {
    void* r = ::operator new(Impossible());
    ::operator delete(r);
  }
  catch (const std::bad_alloc&)
  {
    threw = true;
  }
  Check(threw, "operator new throws std::bad_alloc");
#endif

  return Check.Result("TestHugePageNew");
}
