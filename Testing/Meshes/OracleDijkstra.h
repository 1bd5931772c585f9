// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OracleDijkstra.h
 * @brief The test oracles' own Dijkstra loop (lazy deletion), written apart from the core's
 * SpanningTree and ShortestBasis so that the oracles built on it stay independent of the
 * code they check.
 */
#ifndef curvaturecycles_testing_OracleDijkstra_h
#define curvaturecycles_testing_OracleDijkstra_h

#include "CoreTypes.h"

#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace curvaturecycles
{
namespace testing
{

/**
 * Settles the vertices in [0, n) reachable from source in order of distance (ties by the
 * smaller vertex id): for each, once, settle(d, v, done, push) with its distance d, where
 * done marks the vertices settled so far (v included) and push(d', u) offers u at
 * distance d'. The caller keeps its own distances and decides which offers to push.
 */
template<typename Settle>
void SettleByDistance(Id n, Id source, Settle&& settle)
{
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<unsigned char> done(static_cast<size_t>(n), 0);
  const auto push = [&heap](double d, Id u) { heap.push({ d, u }); };
  heap.push({ 0.0, source });
  while (!heap.empty())
  {
    const auto [d, v] = heap.top();
    heap.pop();
    if (!done[v])
    {
      done[v] = 1;
      settle(d, v, static_cast<const std::vector<unsigned char>&>(done), push);
    }
  }
}

} // namespace testing
} // namespace curvaturecycles

#endif
