// SPDX-License-Identifier: BSD-3-Clause
// Issue 3: curvature-guided cycles follow the principal directions (paper Sec. 5, Fig. 6).
//
// On an analytic torus (an isosurface projected exactly onto R=2, r=0.7: irregular
// triangles, exact frame), with the measure of Testing/Cxx/CycleAlignment.h (the one
// BenchCycleAlignment tabulates in Testing/Benchmarks/README.md, "Cycle alignment"):
//  - the min set contains a parallel (class (1,0)) and the max set a meridian (class
//    (0,1)), each within 5 degrees of the exact principal directions (measured: both about
//    3 degrees: chord polylines on an irregular mesh zigzag a little);
//  - the merged set (Sec. 4.2) is exactly a parallel and a meridian, within 5 degrees
//    (measured 2.2, against 14 for uniform weights);
//  - curvature-weighted sets are better aligned than the uniform one (nearer angle), and
//    the merged set by at least a factor 2, on the analytic torus and on the bundled
//    torus.off, eight.obj and genus3.off (measured factors 3-6).
// What is NOT asserted because it is false: that the min (or max) set alone is a parallel
// and a meridian. Its second cycle spirals (class (1,1) on this torus): every cycle of the
// min-weight tree that goes around the tube is about 35 meridians long before tightening,
// whatever its class, so no candidate measure (Geometric or Weighted) can pick a meridian
// from that tree (README.md, "Cycle alignment"). Only the merge fixes it.
#include "CurvatureCyclesTestUtilities.h"
#include "CycleAlignment.h"
#include "vtkCurvatureEdgeWeights.h"
#include "vtkCurvatureFrame.h"
#include "vtkCyclePairing.h"
#include "vtkFundamentalCycles.h"
#include "vtkOFFReader.h"

#include <vtkOBJReader.h>

#include <cstdlib>

using namespace cyclealignment;

namespace
{

constexpr double MaxAngle = 5.0 / Deg; // see the header comment

struct Sets
{
  SetStats Uniform, Min, Max, Merged;
  bool MergedOk = false;
};

Sets AllSets(vtkPolyData* surface, bool analytic, int lengthMeasure)
{
  vtkNew<vtkCurvatureFrame> frame;
  frame->SetInputData(surface);
  frame->Update();
  auto cycles = [&](vtkAlgorithmOutput* input)
  {
    auto c = vtkSmartPointer<vtkFundamentalCycles>::New();
    c->SetInputConnection(input);
    c->SetLengthMeasure(lengthMeasure);
    return c;
  };
  vtkNew<vtkCurvatureEdgeWeights> minWeights, maxWeights;
  minWeights->SetInputConnection(frame->GetOutputPort());
  minWeights->SetDirectionToMinimum();
  maxWeights->SetInputConnection(frame->GetOutputPort());
  maxWeights->SetDirectionToMaximum();
  auto uniform = cycles(frame->GetOutputPort());
  uniform->SetWeightModeToUniform();
  auto alongMin = cycles(minWeights->GetOutputPort());
  auto alongMax = cycles(maxWeights->GetOutputPort());
  vtkNew<vtkCyclePairing> merge;
  merge->SetInputConnection(0, frame->GetOutputPort());
  merge->SetCyclesConnection(alongMin->GetOutputPort(0));
  merge->SetSecondCyclesConnection(alongMax->GetOutputPort(0));
  merge->Update();
  uniform->Update();
  Sets s;
  vtkPolyData* f = frame->GetOutput();
  s.Uniform = MeasureAlignment(uniform->GetOutput(0), f, Guide::Nearer, analytic);
  s.Min = MeasureAlignment(alongMin->GetOutput(0), f, Guide::Min, analytic);
  s.Max = MeasureAlignment(alongMax->GetOutput(0), f, Guide::Max, analytic);
  s.Merged = MeasureAlignment(merge->GetOutput(), f, Guide::Nearer, analytic);
  vtkDataArray* merged = merge->GetOutput()->GetFieldData()->GetArray("Merged");
  s.MergedOk = merged != nullptr && merged->GetTuple1(0) != 0;
  return s;
}

/** A cycle of the set with class (parallel turns, tube turns) = +-(z, tube) within MaxAngle. */
bool HasAlignedCycle(const SetStats& s, int z, int tube)
{
  for (const CycleStats& c : s.PerCycle)
  {
    const bool same =
      (c.TurnsZ == z && c.TurnsTube == tube) || (c.TurnsZ == -z && c.TurnsTube == -tube);
    if (same && c.Exact < MaxAngle)
    {
      return true;
    }
  }
  return false;
}

void CheckBetterThanUniform(
  const Sets& s, const std::string& name, curvaturecycles::vtktesting::Failures& check)
{
  check(s.Uniform.Cycles > 0 && s.Min.Cycles == s.Uniform.Cycles &&
      s.Max.Cycles == s.Uniform.Cycles && s.Merged.Cycles == s.Uniform.Cycles,
    name + ": 2g cycles in every set");
  check(s.Min.Nearer < s.Uniform.Nearer, name + ": min set better aligned than uniform");
  check(s.Max.Nearer < s.Uniform.Nearer, name + ": max set better aligned than uniform");
  check(s.MergedOk, name + ": min and max sets merged");
  check(s.Merged.Nearer < 0.5 * s.Uniform.Nearer,
    name + ": merged set at least twice as well aligned as uniform");
  std::printf("%s: nearer angle uniform %.2f, min %.2f, max %.2f, merged %.2f degrees\n",
    name.c_str(), s.Uniform.Nearer * Deg, s.Min.Nearer * Deg, s.Max.Nearer * Deg,
    s.Merged.Nearer * Deg);
}


} // namespace

int TestCycleAlignment(int, char*[])
{
  curvaturecycles::vtktesting::Failures check;
  vtkSmartPointer<vtkPolyData> torus = AnalyticIsoTorus();
  for (int measure :
    { vtkFundamentalCycles::GEOMETRIC_LENGTH, vtkFundamentalCycles::WEIGHTED_LENGTH })
  {
    const std::string name = std::string("analytic torus, ") +
      (measure == vtkFundamentalCycles::WEIGHTED_LENGTH ? "weighted" : "geometric");
    const Sets s = AllSets(torus, true, measure);
    check(HasAlignedCycle(s.Min, 1, 0), name + ": min set has a parallel within 5 degrees");
    check(HasAlignedCycle(s.Max, 0, 1), name + ": max set has a meridian within 5 degrees");
    check(
      s.Merged.Cycles == 2 && HasAlignedCycle(s.Merged, 1, 0) && HasAlignedCycle(s.Merged, 0, 1),
      name + ": merged set is a parallel and a meridian within 5 degrees");
    check(s.Merged.Exact < MaxAngle, name + ": merged set within 5 degrees of the exact frame");
    std::printf("%s: min %s, max %s, merged %s (exact nearer %.2f degrees)\n", name.c_str(),
      s.Min.Classes().c_str(), s.Max.Classes().c_str(), s.Merged.Classes().c_str(),
      s.Merged.Exact * Deg);
    CheckBetterThanUniform(s, name, check);
  }
  for (const char* file : { "torus.off", "eight.obj", "genus3.off" })
  {
    CheckBetterThanUniform(
      AllSets(ReadMeshFile(curvaturecycles::vtktesting::DataFile(file)), false, vtkFundamentalCycles::GEOMETRIC_LENGTH), file, check);
  }
  return check.Count == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
