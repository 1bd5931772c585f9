// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SoupPolyData.h
 * @brief The VTK-level tests' one conversion of a code-made mesh (Testing/Meshes, a
 * VTK-free PolygonSoup) to the vtkPolyData a filter reads.
 */
#ifndef SoupPolyData_h
#define SoupPolyData_h

#include "CoreTypes.h"
#include "CurvatureTestMeshes.h" // MakeQuadTorus

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

namespace curvaturecycles
{
namespace vtktesting
{

/** The soup's points (of `pointType`: VTK_DOUBLE keeps them exactly, VTK_FLOAT as vtkPoints
 * makes them by default) and its faces as polygons, both in the soup's order. */
inline vtkSmartPointer<vtkPolyData> ToPolyData(const PolygonSoup& soup, int pointType = VTK_DOUBLE)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(pointType);
  points->SetNumberOfPoints(static_cast<vtkIdType>(soup.NumberOfPoints()));
  for (Id v = 0; v < soup.NumberOfPoints(); ++v)
  {
    points->SetPoint(static_cast<vtkIdType>(v), &soup.Points[3 * static_cast<size_t>(v)]);
  }
  vtkNew<vtkCellArray> polys;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(static_cast<int>(soup.Offsets[f + 1] - soup.Offsets[f]));
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      polys->InsertCellPoint(static_cast<vtkIdType>(soup.Connectivity[c]));
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

/** The analytic quad torus of Testing/Meshes (MakeQuadTorus) with vtkPoints' default float
 * points, as the curvature filters' tests read it. */
inline vtkSmartPointer<vtkPolyData> QuadTorusPolyData(double R, double r, int nu, int nv)
{
  return ToPolyData(testing::MakeQuadTorus(R, r, nu, nv), VTK_FLOAT);
}

} // namespace vtktesting
} // namespace curvaturecycles

#endif
