// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvatureFrame: the documented arrays on a torus of quads (unit, tangent, orthogonal,
// along the parallels), both estimators, parameters passed through, and bad input (isolated
// and NaN points, a degenerate face) giving one warning with counts and finite output.
#include "ArrayNames.h"
#include "CurvatureTestMeshes.h"
#include "SoupPolyData.h"
#include "TestChecker.h"
#include "vtkCurvatureFrame.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkTestErrorObserver.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ArrayNames = curvaturecycles::ArrayNames;

using curvaturecycles::testing::Checker;
using curvaturecycles::testing::Quantile;
using curvaturecycles::testing::TestPi;
using curvaturecycles::vtktesting::QuadTorusPolyData;

namespace
{
Checker check;

/** Sign-free angle between the line field at point p and the torus parallel there. */
double ParallelError(vtkPolyData* mesh, vtkDataArray* field, vtkIdType p)
{
  double x[3], d[3];
  mesh->GetPoint(p, x);
  field->GetTuple(p, d);
  const double rho = std::hypot(x[0], x[1]);
  const double c = std::abs(-x[1] / rho * d[0] + x[0] / rho * d[1]) /
    std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return std::acos(std::min(1.0, c));
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** Worst defect of the frame arrays: unit length, tangency, orthogonality, finiteness. */
double FrameDefect(vtkPolyData* out)
{
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* mn = pd->GetArray(ArrayNames::MinCurvatureDirection);
  vtkDataArray* mx = pd->GetArray(ArrayNames::MaxCurvatureDirection);
  vtkDataArray* n = pd->GetNormals();
  double worst = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3], c[3];
    mn->GetTuple(p, a);
    mx->GetTuple(p, b);
    n->GetTuple(p, c);
    for (double d :
      { Dot(a, a) - 1, Dot(b, b) - 1, Dot(c, c) - 1, Dot(a, c), Dot(b, c), Dot(a, b) })
    {
      worst = std::isfinite(d) ? std::max(worst, std::abs(d)) : 1e300;
    }
    for (const char* name :
      { ArrayNames::MinCurvature, ArrayNames::MaxCurvature, ArrayNames::FieldTurbulence })
    {
      worst = std::isfinite(pd->GetArray(name)->GetComponent(p, 0)) ? worst : 1e300;
    }
  }
  return worst;
}

void TestTorus()
{
  auto torus = QuadTorusPolyData(2.0, 0.7, 90, 32);
  double median[2];
  for (int estimator :
    { vtkCurvatureFrame::NORMAL_COVARIANCE, vtkCurvatureFrame::CURVATURE_TENSOR })
  {
    vtkNew<vtkCurvatureFrame> frame;
    frame->SetInputData(torus);
    frame->SetEstimator(estimator);
    frame->Update();
    vtkPolyData* out = frame->GetOutput();
    vtkPointData* pd = out->GetPointData();
    for (const char* name : { ArrayNames::MinCurvatureDirection, ArrayNames::MaxCurvatureDirection,
           ArrayNames::Normals, ArrayNames::MinCurvature, ArrayNames::MaxCurvature,
           ArrayNames::FieldTurbulence, ArrayNames::Singular, ArrayNames::SingularKind })
    {
      check(pd->GetArray(name) != nullptr, "array present");
    }
    if (check.Failures)
    {
      return;
    }
    check(pd->GetNormals() == pd->GetArray(ArrayNames::Normals), "Normals are the active normals");
    check(out->GetNumberOfPolys() == torus->GetNumberOfPolys(), "polygons passed through");
    check(FrameDefect(out) < 1e-9, "frame valid", FrameDefect(out));
    std::vector<double> errors;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      errors.push_back(
        ParallelError(out, pd->GetArray(ArrayNames::MinCurvatureDirection), p) * 180 / TestPi);
    }
    median[estimator] = Quantile(errors, 0.5);
    check(Quantile(errors, 0.5) < (estimator ? 1.0 : 10.0), "min direction along parallels",
      Quantile(errors, 0.5));
    vtkDataArray* singular = pd->GetArray(ArrayNames::Singular);
    check(singular->GetRange()[1] == 0, "no hubs on a torus", singular->GetRange()[1]);
    // Outer equator: k_min = 1 / (R + r), k_max = 1 / r (outward normals).
    check(std::abs(pd->GetArray(ArrayNames::MaxCurvature)->GetComponent(0, 0) - 1 / 0.7) < 0.05,
      "MaxCurvature at the outer equator",
      pd->GetArray(ArrayNames::MaxCurvature)->GetComponent(0, 0));
    check(std::abs(pd->GetArray(ArrayNames::MinCurvature)->GetComponent(0, 0) - 1 / 2.7) < 0.05,
      "MinCurvature at the outer equator",
      pd->GetArray(ArrayNames::MinCurvature)->GetComponent(0, 0));
  }
  check(median[1] < median[0], "tensor more accurate than covariance", median[1]);
}

void TestParameters()
{
  vtkNew<vtkCurvatureFrame> frame;
  frame->SetEstimatorToNormalCovariance();
  check(frame->GetEstimator() == vtkCurvatureFrame::NORMAL_COVARIANCE, "SetEstimatorTo");
  frame->SetTurbulenceThreshold(10.0);
  check(frame->GetTurbulenceThreshold() <= 1.5707963267948966, "threshold clamped");
  frame->SetSmoothingIterations(-3);
  check(frame->GetSmoothingIterations() == 0, "iterations clamped");
  std::ostringstream print;
  frame->Print(print);
  for (const char* name : { "Estimator: NormalCovariance", "AreaWeighted", "NeighborhoodRings",
         "SmoothingIterations", "SmoothingSelfWeight", "TurbulenceThreshold", "FlatTolerance",
         "UmbilicTolerance", "MarkFlatAsSingular" })
  {
    check(print.str().find(name) != std::string::npos, "PrintSelf lists every parameter");
  }
  // A zero threshold makes every point with any field variation a twirl.
  auto torus = QuadTorusPolyData(2.0, 0.7, 20, 8);
  frame->SetInputData(torus);
  frame->SetEstimatorToCurvatureTensor();
  frame->SetTurbulenceThreshold(0.0);
  frame->Update();
  vtkDataArray* kind = frame->GetOutput()->GetPointData()->GetArray(ArrayNames::SingularKind);
  check(kind->GetRange()[1] == 1, "threshold 0 gives twirls", kind->GetRange()[1]);
}

void TestBadInput()
{
  auto mesh = QuadTorusPolyData(2.0, 0.7, 20, 8);
  const vtkIdType isolated = mesh->GetPoints()->InsertNextPoint(9, 9, 9);
  const vtkIdType nanPoint = mesh->GetPoints()->InsertNextPoint(std::nan(""), 0, 0);
  const vtkIdType degenerate[3] = { 0, 1, 1 };
  const vtkIdType withNan[3] = { 2, 3, nanPoint };
  mesh->GetPolys()->InsertNextCell(3, degenerate);
  mesh->GetPolys()->InsertNextCell(3, withNan);
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkCurvatureFrame> frame;
  frame->AddObserver(vtkCommand::WarningEvent, observer);
  frame->SetInputData(mesh);
  frame->Update();
  check(observer->GetWarning(), "bad input warns");
  const std::string message = observer->GetWarningMessage();
  std::ostringstream isolatedText, nanText;
  isolatedText << "1 isolated points (first point " << isolated << ")";
  nanText << "1 points with non-finite coordinates (first point " << nanPoint << ")";
  check(message.find(isolatedText.str()) != std::string::npos, "warning names isolated point");
  check(message.find(nanText.str()) != std::string::npos, "warning names the NaN point");
  check(message.find("2 degenerate faces") != std::string::npos, "warning counts faces");
  check(FrameDefect(frame->GetOutput()) < 1e-9, "finite frame despite bad input");
  vtkDataArray* singular = frame->GetOutput()->GetPointData()->GetArray(ArrayNames::Singular);
  check(singular->GetComponent(nanPoint, 0) == 1, "NaN point is Singular");
}
} // namespace

int TestCurvatureFrameFilter(int, char*[])
{
  TestTorus();
  TestParameters();
  TestBadInput();
  return check.Result("TestCurvatureFrameFilter");
}
