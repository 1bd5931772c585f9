// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TestThreads.h
 * A ParallelFor on plain std::threads for the core tests: runs a body over [0, n) in
 * `threads` contiguous chunks, so a test can compare a core result on 1 and N threads
 * without VTK's SMP backend (the core is VTK-free).
 */
#ifndef curvaturecycles_TestThreads_h
#define curvaturecycles_TestThreads_h

#include "CurvatureFrame.h" // ParallelFor

#include <functional>
#include <thread>
#include <vector>

namespace curvaturecycles
{
namespace testing
{

/** Runs body over [0, n) in `threads` contiguous chunks on std::threads. */
inline ParallelFor ThreadedFor(int threads)
{
  return [threads](Id n, const std::function<void(Id, Id)>& body)
  {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      const Id begin = static_cast<Id>(static_cast<long long>(n) * t / threads);
      const Id end = static_cast<Id>(static_cast<long long>(n) * (t + 1) / threads);
      if (begin < end)
      {
        pool.emplace_back([&body, begin, end] { body(begin, end); });
      }
    }
    for (std::thread& th : pool)
    {
      th.join();
    }
  };
}

} // namespace testing
} // namespace curvaturecycles

#endif
