// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CandidateStreams.h
 * @brief Given cycles as the candidate stream of ComputeHandleTunnelBasis (HandleTunnel.h).
 *
 * For the tests and benchmarks that feed the greedy a basis they already have (the
 * shortest basis of a component, say): the stream reads the cycles in their order, one per
 * call, and is exhausted after the last. It refers to `cycles`, which must outlive it.
 */
#ifndef curvaturecycles_CandidateStreams_h
#define curvaturecycles_CandidateStreams_h

#include "HandleTunnel.h"

#include <vector>

namespace curvaturecycles
{
namespace testing
{

inline CandidateStream StreamOf(const std::vector<Cycle>& cycles)
{
  return [&cycles, at = size_t(0)](Cycle& next) mutable
  {
    if (at >= cycles.size())
    {
      return false;
    }
    next = cycles[at++];
    return true;
  };
}

} // namespace testing
} // namespace curvaturecycles

#endif
