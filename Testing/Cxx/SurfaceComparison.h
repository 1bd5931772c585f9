// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceComparison.h
 * @brief Two surfaces compared point by point and polygon by polygon (VTK only, no test
 * framework), for the reader tests (ReaderTestUtilities.h) and BenchMeshReaders.
 */
#ifndef SurfaceComparison_h
#define SurfaceComparison_h

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkIdList.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace curvaturecycles
{
namespace vtktesting
{

/**
 * "" if a and b have the same points (bit for bit after rounding both to float when
 * asFloat) and the same polygons in the same order, else the first difference.
 */
inline std::string CompareSurfaces(vtkPolyData* a, vtkPolyData* b, bool asFloat = false)
{
  if (!a || !b)
  {
    return "missing output";
  }
  const vtkIdType np = a->GetNumberOfPoints();
  if (np != b->GetNumberOfPoints())
  {
    return std::to_string(np) + " points vs " + std::to_string(b->GetNumberOfPoints());
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      const bool same = asFloat ? static_cast<float>(p[k]) == static_cast<float>(q[k])
                                : p[k] == q[k] || (p[k] != p[k] && q[k] != q[k]);
      if (!same)
      {
        return "point " + std::to_string(i) + " differs";
      }
    }
  }
  const vtkIdType nc = a->GetNumberOfPolys();
  if (nc != b->GetNumberOfPolys() || a->GetNumberOfStrips() + b->GetNumberOfStrips() != 0)
  {
    return std::to_string(nc) + " polygons vs " + std::to_string(b->GetNumberOfPolys());
  }
  auto ia = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto ib = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  vtkIdType c = 0;
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell(), ++c)
  {
    vtkIdList* x = ia->GetCurrentCell();
    vtkIdList* y = ib->GetCurrentCell();
    bool same = x->GetNumberOfIds() == y->GetNumberOfIds();
    for (vtkIdType k = 0; same && k < x->GetNumberOfIds(); ++k)
    {
      same = x->GetId(k) == y->GetId(k);
    }
    if (!same)
    {
      return "polygon " + std::to_string(c) + " differs";
    }
  }
  return "";
}

} // namespace vtktesting
} // namespace curvaturecycles

#endif
