// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParallelFor.h
 * @brief The core's parallel-for hook, one type for every option struct's `For`.
 *
 * The core stays free of threading libraries: a unit that has independent per-element
 * loops takes a ParallelFor in its options, and the VTK filters plug vtkSMPTools::For in
 * (vtkCurvatureCyclesConversion.h, SMPFor). Results never depend on the partition.
 */
#ifndef curvaturecycles_ParallelFor_h
#define curvaturecycles_ParallelFor_h

#include "CoreTypes.h"

#include <functional>

namespace curvaturecycles
{

/**
 * Runs body(begin, end) over a partition of [0, n). The default runs it serially; the VTK
 * filters plug vtkSMPTools::For in here. The body only writes entries of its own range.
 */
using ParallelFor = std::function<void(Id n, const std::function<void(Id, Id)>& body)>;

/** Runs body(0, n) on the calling thread (nothing when n <= 0). */
inline void SerialFor(Id n, const std::function<void(Id, Id)>& body)
{
  if (n > 0)
  {
    body(0, n);
  }
}

} // namespace curvaturecycles

#endif
