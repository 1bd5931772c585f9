// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GeneratorSelection.h
 * @brief Choosing the 2g generating edges among the candidate connections (Sec. 3.4).
 *
 * The paper's greedy takes the shortest candidate, removes it from the cograph, recomputes
 * the bridges (candidates that became bridges would only repeat homology already chosen)
 * and repeats 2g times: O(gn). Removing, in increasing order, every edge that is not a
 * bridge is the reverse-delete algorithm for a maximum spanning tree, so the same edges
 * are the complement of the maximum spanning tree of the cograph weighted by cycle length
 * (Kruskal, O(n log n)). Both break ties by edge id, so the order on edges is total and
 * the results are identical.
 */
#ifndef curvaturecycles_GeneratorSelection_h
#define curvaturecycles_GeneratorSelection_h

#include "Cograph.h"

#include <vector>

namespace curvaturecycles
{

/** The paper's O(gn) greedy with repeated bridge removal (the reference). */
std::vector<Id> SelectGeneratorsByRepeatedBridges(
  const Multigraph& cograph, const std::vector<double>& length);

/** Complement of the maximum spanning forest of the cograph (the default). */
std::vector<Id> SelectGeneratorsByMatroid(
  const Multigraph& cograph, const std::vector<double>& length);

} // namespace curvaturecycles

#endif
