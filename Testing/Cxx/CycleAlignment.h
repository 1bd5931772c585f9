// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CycleAlignment.h
 * @brief How well cycles follow the principal directions (issue 3): the measure shared by
 * Testing/Benchmarks/BenchCycleAlignment and the test TestCycleAlignment.
 *
 * For an edge (a, b) of a cycle and angle(a, b, d) the sign-free angle between the segment
 * ab and the line d (as vtkCurvatureEdgeWeights measures it, paper Sec. 5):
 *  - angMin(e) = mean of angle(a, b, MinCurvatureDirection) at a and at b; angMax likewise;
 *  - Guide: the length-weighted mean over the set's edges of angMin (Guide::Min, the min
 *    set), angMax (Guide::Max) or min(angMin, angMax) (Guide::Nearer: uniform and merged);
 *  - Nearer: the length-weighted mean of min(angMin, angMax), whatever the set;
 *  - Worst: the largest per-cycle (length-weighted) nearer angle of the set;
 *  - Edges, Length: total edge count and Euclidean length of the set's cycles.
 * The fields are the point data of `frame` (vtkCurvatureFrame's output), indexed by the
 * cycles' vtkOriginalPointIds. On the analytic torus (R=2, r=0.7 around z) the exact frame,
 * the parallel and the meridian, gives Exact (the nearer angle against it) and each cycle's
 * homology class (turns around the z axis, turns around the tube): (1,0) a parallel, (0,1)
 * a meridian.
 * Limit: the measure is per edge, so a staircase of parallel and meridian edges scores as
 * aligned although it runs diagonally; the classes on the analytic torus catch that.
 */
#ifndef CycleAlignment_h
#define CycleAlignment_h

#include "ArrayNames.h"
#include "CurvatureTestMeshes.h" // analytic torus (Testing/Meshes)
#include "SoupPolyData.h"

#include "vtkOFFReader.h"
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace cyclealignment
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Deg = 180.0 / Pi;
constexpr double TorusR = 2.0, Torusr = 0.7;

inline double LineAngle(const double* a, const double* b, const double* d)
{
  const double e[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double le = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  const double ld = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(le > 0) || !(ld > 0))
  {
    return Pi / 2;
  }
  return std::acos(std::min(1.0, std::abs(e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / (le * ld)));
}

/** Exact frame of the torus at x: the parallel (minimum) and the meridian (maximum). */
inline void ExactTorusFrame(const double* x, double* minDir, double* maxDir)
{
  const double p = std::atan2(x[1], x[0]);
  const double rho = std::hypot(x[0], x[1]);
  const double n[3] = { (rho - TorusR) * std::cos(p), (rho - TorusR) * std::sin(p), x[2] };
  minDir[0] = -std::sin(p);
  minDir[1] = std::cos(p);
  minDir[2] = 0.0;
  maxDir[0] = n[1] * minDir[2] - n[2] * minDir[1]; // meridian = normal x parallel
  maxDir[1] = n[2] * minDir[0] - n[0] * minDir[2];
  maxDir[2] = n[0] * minDir[1] - n[1] * minDir[0];
}

inline double WrapAngle(double a)
{
  return std::remainder(a, 2 * Pi);
}

enum class Guide
{
  Min,
  Max,
  Nearer
};

struct CycleStats
{
  double Length = 0, Nearer = 0, Exact = 0;
  long Edges = 0;
  int TurnsZ = 0, TurnsTube = 0; ///< analytic torus only
};

struct SetStats
{
  int Cycles = 0;
  long Edges = 0;
  double Length = 0, Guide = 0, Nearer = 0, Worst = 0, Exact = 0; ///< angles in radians
  std::vector<CycleStats> PerCycle;
  std::string Classes() const
  {
    std::string s;
    for (const CycleStats& c : this->PerCycle)
    {
      s += (s.empty() ? "(" : " (") + std::to_string(c.TurnsZ) + "," + std::to_string(c.TurnsTube) +
        ")";
    }
    return s;
  }
};

/** The statistics above for the closed polylines of `cycles` on `frame`'s points. */
inline SetStats MeasureAlignment(
  vtkPolyData* cycles, vtkPolyData* frame, Guide guide, bool analytic)
{
  SetStats s;
  vtkDataArray* ids =
    cycles->GetPointData()->GetArray(curvaturecycles::ArrayNames::OriginalPointIds);
  vtkDataArray* dmin =
    frame->GetPointData()->GetArray(curvaturecycles::ArrayNames::MinCurvatureDirection);
  vtkDataArray* dmax =
    frame->GetPointData()->GetArray(curvaturecycles::ArrayNames::MaxCurvatureDirection);
  if (ids == nullptr || dmin == nullptr || dmax == nullptr)
  {
    return s;
  }
  double guideSum = 0, nearerSum = 0, exactSum = 0;
  vtkNew<vtkIdList> cell;
  vtkCellArray* lines = cycles->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(cell);)
  {
    CycleStats c;
    double turnsZ = 0, turnsTube = 0;
    for (vtkIdType i = 0; i + 1 < cell->GetNumberOfIds(); ++i) // first point repeated at end
    {
      const auto u = static_cast<vtkIdType>(ids->GetTuple1(cell->GetId(i)));
      const auto v = static_cast<vtkIdType>(ids->GetTuple1(cell->GetId(i + 1)));
      double a[3], b[3], d[3];
      frame->GetPoint(u, a);
      frame->GetPoint(v, b);
      const double len = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      auto atBothEnds = [&](vtkDataArray* field)
      {
        field->GetTuple(u, d);
        const double x = LineAngle(a, b, d);
        field->GetTuple(v, d);
        return 0.5 * (x + LineAngle(a, b, d));
      };
      const double angMin = atBothEnds(dmin), angMax = atBothEnds(dmax);
      const double nearer = std::min(angMin, angMax);
      guideSum += len * (guide == Guide::Min ? angMin : guide == Guide::Max ? angMax : nearer);
      nearerSum += len * nearer;
      c.Nearer += len * nearer;
      c.Length += len;
      ++c.Edges;
      if (analytic)
      {
        double minA[3], maxA[3], minB[3], maxB[3];
        ExactTorusFrame(a, minA, maxA);
        ExactTorusFrame(b, minB, maxB);
        const double exMin = 0.5 * (LineAngle(a, b, minA) + LineAngle(a, b, minB));
        const double exMax = 0.5 * (LineAngle(a, b, maxA) + LineAngle(a, b, maxB));
        exactSum += len * std::min(exMin, exMax);
        c.Exact += len * std::min(exMin, exMax);
        turnsZ += WrapAngle(std::atan2(b[1], b[0]) - std::atan2(a[1], a[0]));
        turnsTube += WrapAngle(std::atan2(b[2], std::hypot(b[0], b[1]) - TorusR) -
          std::atan2(a[2], std::hypot(a[0], a[1]) - TorusR));
      }
    }
    if (c.Length > 0)
    {
      c.Nearer /= c.Length;
      c.Exact /= c.Length;
    }
    c.TurnsZ = static_cast<int>(std::lround(turnsZ / (2 * Pi)));
    c.TurnsTube = static_cast<int>(std::lround(turnsTube / (2 * Pi)));
    ++s.Cycles;
    s.Edges += c.Edges;
    s.Length += c.Length;
    s.Worst = std::max(s.Worst, c.Nearer);
    s.PerCycle.push_back(c);
  }
  if (s.Length > 0)
  {
    s.Guide = guideSum / s.Length;
    s.Nearer = nearerSum / s.Length;
    s.Exact = exactSum / s.Length;
  }
  return s;
}

/** A bundled mesh file (.obj, else .off) as polydata. */
inline vtkSmartPointer<vtkPolyData> ReadMeshFile(const std::string& path)
{
  vtkSmartPointer<vtkPolyDataAlgorithm> reader;
  if (path.size() > 4 && path.substr(path.size() - 4) == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(path.c_str());
    reader = obj;
  }
  else
  {
    auto off = vtkSmartPointer<vtkOFFReader>::New();
    off->SetFileName(path.c_str());
    reader = off;
  }
  reader->Update();
  return reader->GetOutput();
}

/** Torus R=2, r=0.7 around z as a jittered grid (0.3 grid steps) with alternating
 * diagonals, as in BenchCurvatureAccuracy: 2 nu nv triangles of about equal size whose exact
 * principal directions are the parallels (minimum) and the meridians (maximum). */
inline vtkSmartPointer<vtkPolyData> AnalyticTorus(int nu = 150, int nv = 50)
{
  const auto s = curvaturecycles::testing::MakeTorus(TorusR, Torusr, nu, nv, 0.3, true);
  return curvaturecycles::vtktesting::ToPolyData(s.Soup, VTK_FLOAT); // float, as always
}

/** The same torus as an isosurface of its distance function (flying edges on a grid of
 * `spacing`, as Testing/Meshes/make_test_meshes.py makes torus.off), points then projected
 * exactly onto the torus: an irregular triangulation with no edge direction favoured, and
 * exact principal directions (parallels and meridians). */
inline vtkSmartPointer<vtkPolyData> AnalyticIsoTorus(double spacing = 0.08)
{
  const double lo[3] = { -2.9, -2.9, -0.9 };
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = static_cast<int>(std::ceil(-2 * lo[k] / spacing)) + 1;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetOrigin(lo[0], lo[1], lo[2]);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType i = 0;
  for (int z = 0; z < dims[2]; ++z)
  {
    for (int y = 0; y < dims[1]; ++y)
    {
      for (int x = 0; x < dims[0]; ++x)
      {
        const double px = lo[0] + x * spacing, py = lo[1] + y * spacing, pz = lo[2] + z * spacing;
        values->SetValue(
          i++, static_cast<float>(std::hypot(std::hypot(px, py) - TorusR, pz) - Torusr));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(contour->GetOutputPort());
  clean->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(clean->GetOutput());
  vtkPoints* points = mesh->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const double rho = std::hypot(x[0], x[1]);
    const double c[3] = { TorusR * x[0] / rho, TorusR * x[1] / rho, 0.0 };
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, c));
    for (int k = 0; k < 3; ++k)
    {
      x[k] = c[k] + Torusr * (x[k] - c[k]) / d;
    }
    points->SetPoint(p, x);
  }
  return mesh;
}

} // namespace cyclealignment

#endif
