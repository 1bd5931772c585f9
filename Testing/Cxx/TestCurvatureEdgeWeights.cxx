// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvatureEdgeWeights on a torus of quads after vtkCurvatureFrame: the EdgeWeights
// contract (component i of cell c weights side i, recomputed here by brute force), weights
// in [0, pi/2], parallels preferred by Minimum and meridians by Maximum, port 1 with one
// line per edge, a custom field chosen by SetInputArrayToProcess, hubs, a clear error
// without a field, and Direction Nearer refusing an input array 0 it would not read.
#include "ArrayNames.h"
#include "CurvatureTestMeshes.h"
#include "SoupPolyData.h"
#include "TestChecker.h"
#include "vtkCurvatureEdgeWeights.h"
#include "vtkCurvatureFrame.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkTestErrorObserver.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace ArrayNames = curvaturecycles::ArrayNames;

using curvaturecycles::testing::Checker;
using curvaturecycles::testing::TestPi;
using curvaturecycles::vtktesting::QuadTorusPolyData;

namespace
{
Checker check;
constexpr double Deg = TestPi / 180;

double SideAngle(vtkPolyData* mesh, vtkDataArray* field, vtkIdType a, vtkIdType b)
{
  double pa[3], pb[3], angle = 0;
  mesh->GetPoint(a, pa);
  mesh->GetPoint(b, pb);
  const double e[3] = { pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2] };
  for (vtkIdType p : { a, b })
  {
    double d[3];
    field->GetTuple(p, d);
    const double c = std::abs(e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) /
      std::sqrt(
        (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
    angle += 0.5 * std::acos(std::min(1.0, c));
  }
  return angle;
}

void TestTorus()
{
  const int nu = 60, nv = 24;
  auto torus = QuadTorusPolyData(2.0, 0.7, nu, nv);
  vtkNew<vtkCurvatureFrame> frame;
  frame->SetInputData(torus);
  vtkNew<vtkCurvatureEdgeWeights> weights;
  weights->SetInputConnection(frame->GetOutputPort());
  for (int direction : { vtkCurvatureEdgeWeights::MINIMUM, vtkCurvatureEdgeWeights::MAXIMUM })
  {
    weights->SetDirection(direction);
    weights->Update();
    vtkPolyData* out = weights->GetOutput(0);
    vtkDataArray* w = out->GetCellData()->GetArray(ArrayNames::EdgeWeights);
    check(w != nullptr && w->GetNumberOfComponents() == 4 &&
        w->GetNumberOfTuples() == out->GetNumberOfCells(),
      "EdgeWeights: 4 components per quad");
    if (w == nullptr)
    {
      return;
    }
    vtkDataArray* field = out->GetPointData()->GetArray(
      direction == vtkCurvatureEdgeWeights::MINIMUM ? ArrayNames::MinCurvatureDirection
                                                    : ArrayNames::MaxCurvatureDirection);
    std::vector<double> along, across;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      out->GetCellPoints(c, n, ids);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const double value = w->GetComponent(c, static_cast<int>(i));
        check(value >= 0 && value <= 0.5 * TestPi, "weight in [0, pi/2]", value);
        check(std::abs(value - SideAngle(out, field, ids[i], ids[(i + 1) % n])) < 1e-9,
          "component i weights side i -> i+1");
        // Sides 0 and 2 of quad (i, j) run along the parallel, 1 and 3 along the meridian.
        ((i % 2 == 0) == (direction == vtkCurvatureEdgeWeights::MINIMUM) ? along : across)
          .push_back(value);
      }
    }
    // Chords turn by half their arc: 3 degrees for parallels, 7.5 for meridians.
    const double worstAlong = *std::max_element(along.begin(), along.end());
    const double bestAcross = *std::min_element(across.begin(), across.end());
    check(worstAlong < 8 * Deg, "sides along the field small", worstAlong / Deg);
    check(bestAcross > 80 * Deg, "sides across the field large", bestAcross / Deg);
    vtkPolyData* lines = weights->GetOutput(1);
    check(lines->GetNumberOfLines() == 2 * nu * nv, "port 1: one line per edge (E = 2 V)",
      lines->GetNumberOfLines());
    vtkDataArray* lw = lines->GetCellData()->GetArray(ArrayNames::EdgeWeight);
    check(lw != nullptr && lw->GetNumberOfTuples() == lines->GetNumberOfLines(),
      ArrayNames::EdgeWeight);
    for (vtkIdType e = 0; lw && e < lines->GetNumberOfLines(); e += 37)
    {
      vtkIdType n;
      const vtkIdType* ids;
      lines->GetCellPoints(e, n, ids);
      check(
        n == 2 && std::abs(lw->GetComponent(e, 0) - SideAngle(out, field, ids[0], ids[1])) < 1e-9,
        "port 1 weight of its edge");
    }
  }
}

void TestCustomFieldAndHubs()
{
  auto torus = QuadTorusPolyData(2.0, 0.7, 30, 12);
  // A field along z: every parallel side is orthogonal to it.
  vtkNew<vtkDoubleArray> up;
  up->SetName("Up");
  up->SetNumberOfComponents(3);
  up->SetNumberOfTuples(torus->GetNumberOfPoints());
  vtkNew<vtkUnsignedCharArray> singular;
  singular->SetName(ArrayNames::Singular);
  singular->SetNumberOfTuples(torus->GetNumberOfPoints());
  for (vtkIdType p = 0; p < torus->GetNumberOfPoints(); ++p)
  {
    up->SetTuple3(p, 0, 0, 1);
    singular->SetValue(p, p == 0);
  }
  torus->GetPointData()->AddArray(up);
  torus->GetPointData()->AddArray(singular);
  vtkNew<vtkCurvatureEdgeWeights> weights;
  weights->SetInputData(torus);
  weights->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Up");
  weights->Update();
  vtkDataArray* w = weights->GetOutput()->GetCellData()->GetArray(ArrayNames::EdgeWeights);
  // Quad 0 touches the hub point 0 with its sides 0 and 3; side 1, 2 do not.
  check(w->GetComponent(0, 0) == 0 && w->GetComponent(0, 3) == 0, "hub sides weigh 0");
  check(std::abs(w->GetComponent(1, 0) - 0.5 * TestPi) < 1e-9, "parallel side across Up",
    w->GetComponent(1, 0));
  weights->UseHubsOff();
  weights->Update();
  w = weights->GetOutput()->GetCellData()->GetArray(ArrayNames::EdgeWeights);
  check(w->GetComponent(0, 0) > 1.0, "UseHubsOff measures hub sides", w->GetComponent(0, 0));
  std::ostringstream print;
  weights->Print(print);
  for (const char* name : { "Direction: Minimum", "UseHubs: Off", "HubWeight", "LengthWeight" })
  {
    check(print.str().find(name) != std::string::npos, "PrintSelf lists every parameter");
  }
  // No field at all: an error, not a crash.
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkCurvatureEdgeWeights> missing;
  missing->AddObserver(vtkCommand::ErrorEvent, observer);
  missing->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  missing->SetInputData(QuadTorusPolyData(2.0, 0.7, 8, 4));
  missing->Update();
  check(observer->GetError(), "missing field is an error");
  check(observer->GetErrorMessage().find(ArrayNames::MinCurvatureDirection) != std::string::npos,
    "error names the expected array");
  // A field chosen by name and missing: the error names that array, not Direction's
  // (issue 14: it named MinCurvatureDirection).
  vtkNew<vtkTest::ErrorObserver> chosen;
  vtkNew<vtkCurvatureEdgeWeights> custom;
  custom->AddObserver(vtkCommand::ErrorEvent, chosen);
  custom->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, chosen);
  custom->SetInputData(QuadTorusPolyData(2.0, 0.7, 8, 4));
  custom->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MyField");
  custom->Update();
  const std::string message = chosen->GetErrorMessage();
  check(chosen->GetError() && message.find("'MyField'") != std::string::npos &&
      message.find("missing") != std::string::npos &&
      message.find(ArrayNames::MinCurvatureDirection) == std::string::npos,
    "a missing chosen field is reported under its own name");
  // A field of the wrong shape says what it has.
  vtkSmartPointer<vtkPolyData> flat = QuadTorusPolyData(2.0, 0.7, 8, 4);
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("MyField");
  scalar->SetNumberOfTuples(flat->GetNumberOfPoints());
  scalar->Fill(1.0);
  flat->GetPointData()->AddArray(scalar);
  custom->SetInputData(flat);
  custom->Update();
  check(chosen->GetErrorMessage().find("has 1 components") != std::string::npos,
    "a chosen field of the wrong shape says its shape");
}
/** Direction Nearer reads both principal directions by name: an input array 0 that selects
 * anything but MinCurvatureDirection fails the request with an error that says so (before,
 * SetInputArrayToProcess(0, ..., MaxCurvatureDirection) after SetDirectionToNearer() gave
 * the angle to the maximum direction alone, silently); SetDirectionToNearer() last works. */
void TestNearerSelection()
{
  vtkNew<vtkCurvatureFrame> frame;
  frame->SetInputData(QuadTorusPolyData(2.0, 0.7, 30, 12));
  frame->Update();
  vtkPolyData* surface = frame->GetOutput();
  auto weightsOf = [](vtkCurvatureEdgeWeights* filter)
  { return filter->GetOutput(0)->GetCellData()->GetArray(ArrayNames::EdgeWeights); };

  vtkNew<vtkCurvatureEdgeWeights> reference;
  reference->SetInputData(surface);
  reference->SetDirectionToNearer();
  reference->Update();
  vtkDataArray* expected = weightsOf(reference);
  check(expected != nullptr, "Nearer computes with the frame's arrays");

  struct Selection
  {
    const char* What;
    int Attribute; // -1: by name
    const char* Name;
    const char* Said; // what the error must name
  };
  const Selection wrong[] = {
    { "MaxCurvatureDirection after SetDirectionToNearer()", -1, ArrayNames::MaxCurvatureDirection,
      "'MaxCurvatureDirection'" },
    { "a field of its own", -1, "Up", "'Up'" },
    { "the active normals", vtkDataSetAttributes::NORMALS, nullptr, "attribute type ('Normals')" },
  };
  for (const Selection& selection : wrong)
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkCurvatureEdgeWeights> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->SetInputData(surface);
    filter->SetDirectionToNearer();
    if (selection.Attribute < 0)
    {
      filter->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, selection.Name);
    }
    else
    {
      filter->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, selection.Attribute);
    }
    const int status = filter->GetExecutive()->Update();
    const std::string message = observer->GetErrorMessage();
    check(status == 0 && observer->GetError() && weightsOf(filter) == nullptr,
      std::string("Nearer with input array 0 = ") + selection.What + ": the request fails");
    check(message.find(selection.Said) != std::string::npos &&
        message.find("Nearer") != std::string::npos &&
        message.find("SetDirectionToNearer() last") != std::string::npos,
      std::string("the error names ") + selection.Said + " and the fix: " + message);
  }

  // SetDirectionToNearer() after a selection re-selects MinCurvatureDirection: computes, and
  // gives the reference's weights.
  vtkNew<vtkCurvatureEdgeWeights> last;
  last->SetInputData(surface);
  last->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, ArrayNames::MaxCurvatureDirection);
  last->SetDirectionToNearer();
  last->Update();
  vtkDataArray* got = weightsOf(last);
  bool same = got != nullptr && expected != nullptr &&
    got->GetNumberOfTuples() == expected->GetNumberOfTuples() &&
    got->GetNumberOfComponents() == expected->GetNumberOfComponents();
  for (vtkIdType c = 0; same && c < got->GetNumberOfTuples(); ++c)
  {
    for (int i = 0; i < got->GetNumberOfComponents(); ++i)
    {
      same = same && got->GetComponent(c, i) == expected->GetComponent(c, i);
    }
  }
  check(same, "SetDirectionToNearer() after SetInputArrayToProcess(Max): the Nearer weights");
  // The Maximum direction followed alone differs from Nearer (so the refusal above is no
  // formality: those were different weights).
  vtkNew<vtkCurvatureEdgeWeights> maximum;
  maximum->SetInputData(surface);
  maximum->SetDirectionToMaximum();
  maximum->Update();
  vtkDataArray* max = weightsOf(maximum);
  double largest = 0.0;
  for (vtkIdType c = 0; max != nullptr && expected != nullptr && c < max->GetNumberOfTuples(); ++c)
  {
    largest = std::max(largest, std::abs(max->GetComponent(c, 0) - expected->GetComponent(c, 0)));
  }
  check(largest > 0.1, "Maximum's weights differ from Nearer's", largest);
}
} // namespace

int TestCurvatureEdgeWeights(int, char*[])
{
  TestTorus();
  TestCustomFieldAndHubs();
  TestNearerSelection();
  return check.Result("TestCurvatureEdgeWeights");
}
