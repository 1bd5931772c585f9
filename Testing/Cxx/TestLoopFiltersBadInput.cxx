// SPDX-License-Identifier: BSD-3-Clause
// Bad input to the three loop filters (vtkHandleTunnelLoops, vtkRemoveSmallHandles,
// vtkCutToDisk), the rows of the README's bad-input table that concern them: an empty
// input, a non-manifold surface (a fin on a torus) and a non-orientable one (a Klein bottle)
// each give an error that names the problem and a failed request, never an empty output
// that looks like success; the same bad component beside a valid torus gives the error,
// names the component in LoopProblems (or as a warning, for the cut), and the torus is
// still processed.
#include "ArrayNames.h"
#include "CurvatureCyclesTestUtilities.h"
#include "LoopFilterTestUtilities.h"
#include "TestChecker.h"
#include "TestMeshes.h"
#include "vtkCutToDisk.h"
#include "vtkHandleTunnelLoops.h"
#include "vtkRemoveSmallHandles.h"

#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>

#include <functional>
#include <string>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using namespace curvaturecycles::looptesting;

namespace
{

/** A torus with a fin: one more triangle on the edge of points 0 and 1 (3 faces there). */
PolygonSoup FinTorus(double shift = 0.0)
{
  PolygonSoup s = Torus(16, 10, true);
  for (size_t k = 0; k < s.Points.size(); k += 3)
  {
    s.Points[k] += shift;
  }
  const Id tip = s.AddPoint(shift, 0.0, 5.0);
  s.AddFace(std::array<Id, 3>{ 0, 1, tip });
  return s;
}

struct Outcome
{
  int Status = 0;
  vtktesting::EventCounter Events;
  vtkSmartPointer<vtkPolyData> Output;
  bool Says(const char* words) const
  {
    return this->Events.LastError.find(words) != std::string::npos;
  }
  /** Entries of LoopProblems in the output's field data. */
  std::string Problems() const
  {
    auto* a = vtkStringArray::SafeDownCast(
      this->Output->GetFieldData()->GetAbstractArray(ArrayNames::LoopProblems));
    std::string all;
    for (vtkIdType k = 0; a && k < a->GetNumberOfValues(); ++k)
    {
      all += a->GetValue(k) + "; ";
    }
    return all;
  }
};

/** Runs a filter made by `make` on `input` (its status, its messages, output 0). */
Outcome Run(const std::function<vtkSmartPointer<vtkPolyDataAlgorithm>()>& make, vtkPolyData* input)
{
  Outcome o;
  vtkSmartPointer<vtkPolyDataAlgorithm> f = make();
  o.Events.Watch(f);
  f->SetInputData(0, input);
  o.Status = f->GetExecutive()->Update();
  o.Output = f->GetOutput(0);
  return o;
}

} // namespace

int TestLoopFiltersBadInput(int, char*[])
{
  Checker check;
  const vtktesting::QuietPipeline quiet; // expected errors: counted by the observers
  const std::vector<std::pair<std::string, std::function<vtkSmartPointer<vtkPolyDataAlgorithm>()>>>
    filters = {
      { "vtkHandleTunnelLoops", [] { return vtkSmartPointer<vtkHandleTunnelLoops>::New(); } },
      { "vtkRemoveSmallHandles",
        []
        {
          auto r = vtkSmartPointer<vtkRemoveSmallHandles>::New();
          r->SetMaximumLoopLength(100.0); // every loop of these meshes
          return vtkSmartPointer<vtkPolyDataAlgorithm>(r);
        } },
      { "vtkCutToDisk", [] { return vtkSmartPointer<vtkCutToDisk>::New(); } },
    };
  vtkNew<vtkPolyData> empty;
  const vtkSmartPointer<vtkPolyData> fin = ToPolyData(FinTorus());
  const vtkSmartPointer<vtkPolyData> klein = ToPolyData(KleinBottle(12, 8));
  const vtkSmartPointer<vtkPolyData> beside =
    ToPolyData(Concatenate({ Torus(16, 10, true), FinTorus(10.0) }));
  for (const auto& [name, make] : filters)
  {
    const Outcome e = Run(make, empty);
    check(e.Status == 0 && e.Events.Errors == 1 && e.Says("no polygons"),
      name + ", empty input: one error, failed request (" + e.Events.LastError + ")");

    const Outcome n = Run(make, fin);
    check(n.Status == 0 && n.Events.Errors >= 1 && n.Says("non-manifold"),
      name + ", non-manifold surface: an error naming it, failed request (status " +
        std::to_string(n.Status) + ", " + std::to_string(n.Events.Errors) +
        " errors: " + n.Events.LastError + ")");

    const Outcome k = Run(make, klein);
    check(k.Status == 0 && k.Events.Errors >= 1 && k.Says("non-orientable"),
      name + ", Klein bottle: an error naming it, failed request (status " +
        std::to_string(k.Status) + ", " + std::to_string(k.Events.Errors) +
        " errors: " + k.Events.LastError + ")");

    // A valid torus beside the fin torus: the error, and the torus still processed.
    const Outcome b = Run(make, beside);
    check(b.Status == 1 && b.Events.Errors == 1 && b.Says("non-manifold"),
      name + ", torus beside a non-manifold one: the error, the request succeeds (status " +
        std::to_string(b.Status) + ", " + std::to_string(b.Events.Errors) + " errors)");
    if (name == "vtkHandleTunnelLoops")
    {
      check(
        b.Output->GetNumberOfCells() == 2 && b.Problems().find("component 1") != std::string::npos,
        name + ": the torus's 2 loops, LoopProblems names component 1 (" + b.Problems() + ")");
    }
    else if (name == "vtkRemoveSmallHandles")
    {
      check(FieldValue(b.Output, ArrayNames::RemovedLoops) == 1 &&
          FieldValue(b.Output, ArrayNames::GenusAfter) == 0 &&
          b.Problems().find("component 1") != std::string::npos,
        name + ": the torus's loop cut (genus 1 -> 0), LoopProblems names component 1 (" +
          b.Problems() + ")");
    }
    else
    {
      Id disks = 0;
      for (const ComponentInfo& c : MeshOf(b.Output).Components)
      {
        disks += c.Valid() && c.EulerCharacteristic == 1 && c.BoundaryLoops == 1;
      }
      check(disks == 1 && b.Events.LastWarning.find("component 1") != std::string::npos,
        name + ": the torus cut to a disk, a warning names component 1 (" + b.Events.LastWarning +
          ")");
    }
  }
  return check.Result("TestLoopFiltersBadInput");
}
