// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LoopFilterTestUtilities.h
 * @brief Helpers of the tests of vtkHandleTunnelLoops, vtkRemoveSmallHandles and
 * vtkCutToDisk: soups to polydata and back, the topology of an output, the loops of an
 * output as point lists.
 */
#ifndef LoopFilterTestUtilities_h
#define LoopFilterTestUtilities_h

#include "ArrayNames.h"
#include "Embedding.h"
#include "SoupPolyData.h"
#include "SurfaceMesh.h"
#include "vtkCurvatureCyclesConversion.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <string>
#include <vector>

namespace curvaturecycles
{
namespace looptesting
{

using vtktesting::ToPolyData; // SoupPolyData.h, double points

/** The mesh of a filter's surface output. */
inline SurfaceMesh MeshOf(vtkPolyData* pd)
{
  return BuildSurfaceMesh(PolyDataToSoup(pd).Soup);
}

inline Id TotalGenus(const SurfaceMesh& m)
{
  Id g = 0;
  for (const ComponentInfo& c : m.Components)
  {
    g += c.Valid() ? c.Genus : 0;
  }
  return g;
}

/** Points of each polyline of a loops output. */
inline std::vector<std::vector<Vec3>> LoopPoints(vtkPolyData* loops)
{
  std::vector<std::vector<Vec3>> out;
  for (vtkIdType c = 0; c < loops->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    loops->GetCellPoints(c, n, pts);
    std::vector<Vec3> p;
    for (vtkIdType k = 0; k + 1 < n; ++k) // closed: the last point repeats the first
    {
      double x[3];
      loops->GetPoint(pts[k], x);
      p.emplace_back(x[0], x[1], x[2]);
    }
    out.push_back(p);
  }
  return out;
}

/** A single value of a field data array (or -1e300). */
inline double FieldValue(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : -1e300;
}

} // namespace looptesting
} // namespace curvaturecycles

#endif
