// SPDX-License-Identifier: BSD-3-Clause
// Analytic test surfaces as vtkPolyData for the curvature filter tests: a torus of quads
// (R, r around z) whose minimum curvature direction is the parallel (-sin p, cos p, 0).
#ifndef CurvatureTestPolyData_h
#define CurvatureTestPolyData_h

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace curvaturetest
{
constexpr double Pi = 3.14159265358979323846;

/** nu x nv quads; quad (i, j) = (i,j), (i+1,j), (i+1,j+1), (i,j+1), outward oriented. */
inline vtkSmartPointer<vtkPolyData> MakeQuadTorus(double R, double r, int nu, int nv)
{
  vtkNew<vtkPoints> points;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double p = 2 * Pi * i / nu, t = 2 * Pi * j / nv, rho = R + r * std::cos(t);
      points->InsertNextPoint(rho * std::cos(p), rho * std::sin(p), r * std::sin(t));
    }
  }
  vtkNew<vtkCellArray> polys;
  auto id = [nu, nv](int i, int j) { return vtkIdType((j % nv) * nu + i % nu); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType quad[4] = { id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) };
      polys->InsertNextCell(4, quad);
    }
  }
  auto torus = vtkSmartPointer<vtkPolyData>::New();
  torus->SetPoints(points);
  torus->SetPolys(polys);
  return torus;
}

/** Sign-free angle between the line field at point p and the torus parallel there. */
inline double ParallelError(vtkPolyData* mesh, vtkDataArray* field, vtkIdType p)
{
  double x[3], d[3];
  mesh->GetPoint(p, x);
  field->GetTuple(p, d);
  const double rho = std::hypot(x[0], x[1]);
  const double c = std::abs(-x[1] / rho * d[0] + x[0] / rho * d[1]) /
    std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return std::acos(std::min(1.0, c));
}

/** Value at fraction q of the sorted values. */
inline double Quantile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::llround(q * (v.size() - 1)))];
}
} // namespace curvaturetest

#endif
