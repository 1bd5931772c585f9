// SPDX-License-Identifier: BSD-3-Clause
// vtkCurvatureCycles, the whole pipeline in one filter, against the separate filters
// (vtkCurvatureFrame -> vtkCurvatureEdgeWeights -> vtkFundamentalCycles -> vtkCyclePairing)
// with the same parameters: the same cycles (count, points, point ids, lengths: every point,
// cell and field array) and decomposition, on bundled meshes of genus 1 to 3 and a
// multi-component one, for its defaults (the paper's min + max merge) and the other
// settings of Weighting, SecondSet and Pair; its defaults are the core's; parameters reach
// the stages they name (the frame's Normal Covariance sub-options and TurbulenceThreshold as
// the separate filters with them, the combined selection's AngleWeight, MaxLengthRatio and
// RootsPerCycle as the chain with them, each changing the result and doing what it says);
// bad input fails the request with one error.
#include "ArrayNames.h"
#include "ChainTestUtilities.h"
#include "CombinedBasis.h"
#include "PipelineOptions.h"
#include "TestChecker.h"
#include "vtkCurvatureCycles.h"
#include "vtkCurvatureCyclesChain.h"

#include <vtkDataArray.h>
#include <vtkExecutive.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using namespace curvaturecycles;
using namespace curvaturecycles::vtktesting;

namespace
{

/** The defaults are the core's (PipelineOptions and the stages' option structs). */
void CheckDefaults(Checker& check)
{
  vtkNew<vtkCurvatureCycles> filter;
  const PipelineOptions pipeline;
  const CurvatureFrameOptions frame;
  const FundamentalCycleOptions cycles;
  check(filter->GetWeighting() == static_cast<int>(pipeline.Weighting) &&
      filter->GetWeighting() == vtkCurvatureCycles::MINIMUM_CURVATURE,
    "Weighting defaults to the minimum curvature field");
  check(filter->GetSecondSet() == vtkCurvatureCycles::OTHER_FIELD && filter->GetPair(),
    "SecondSet defaults to the other field (the paper's merge), Pair on");
  check(filter->GetSmoothingIterations() == frame.SmoothingIterations &&
      filter->GetTighten() == cycles.Tighten &&
      filter->GetTreeType() == static_cast<int>(cycles.Tree),
    "frame and cycle defaults are the core's");
  const CombinedBasisOptions combined;
  check(filter->GetAreaWeighted() == frame.AreaWeighted &&
      filter->GetNeighborhoodRings() == frame.NeighborhoodRings &&
      filter->GetTurbulenceThreshold() == frame.TurbulenceThreshold,
    "Normal Covariance sub-options and TurbulenceThreshold default to CurvatureFrameOptions'");
  check(filter->GetAngleWeight() == combined.AngleWeight &&
      filter->GetMaxLengthRatio() == combined.MaxLengthRatio &&
      filter->GetRootsPerCycle() == combined.RootsPerCycle,
    "AngleWeight, MaxLengthRatio, RootsPerCycle default to CombinedBasisOptions'");
  std::ostringstream printed;
  filter->Print(printed);
  // Each parameter as PrintSelf names it ("Name: value").
  for (const char* name : { "Weighting: ", "SecondSet: ", "Pair: ", "SmoothingIterations: ",
         "TreeType: ", "Tighten: ", "RootPointId: ", "MergeDuplicatePoints: ", "MergeTolerance: ",
         "SplitNonManifold: ", "SearchVerifiedChoice: ", "AreaWeighted: ", "NeighborhoodRings: ",
         "TurbulenceThreshold: ", "AngleWeight: ", "MaxLengthRatio: ", "RootsPerCycle: " })
  {
    check(printed.str().find(name) != std::string::npos, std::string("PrintSelf prints ") + name);
  }
}

/** Sum of the Length cell array (the cycles' lengths, as the pipeline computed them). */
double TotalLength(vtkPolyData* cycles)
{
  vtkDataArray* length = cycles->GetCellData()->GetArray(ArrayNames::Length);
  double total = 0.0;
  for (vtkIdType c = 0; length != nullptr && c < length->GetNumberOfTuples(); ++c)
  {
    total += length->GetTuple1(c);
  }
  return length != nullptr ? total : -1.0;
}

void CheckEqualsPipeline(Checker& check)
{
  struct Run
  {
    const char* Name;
    int Weighting;
    int Second;
    bool Pair;
    const char* PipelineField;
    const char* PipelineSecond;
  };
  using C = vtkCurvatureCycles;
  const Run runs[] = { { "defaults (min + max merged)", -1, -1, true, "min", "max" },
    { "max + min merged", C::MAXIMUM_CURVATURE, C::OTHER_FIELD, true, "max", "min" },
    { "min + shortest paths", C::MINIMUM_CURVATURE, C::SHORTEST_PATHS, true, "min", "shortest" },
    { "min, paired", C::MINIMUM_CURVATURE, C::NO_SECOND_SET, true, "min", nullptr },
    { "max", C::MAXIMUM_CURVATURE, C::NO_SECOND_SET, false, "max", nullptr },
    { "no field", C::NO_FIELD, C::NO_SECOND_SET, false, nullptr, nullptr } };
  for (const char* mesh : { "torus.off", "genus3.off", "multi.vtp" })
  {
    vtkSmartPointer<vtkPolyData> surface = Read(mesh);
    for (const Run& run : runs)
    {
      vtkNew<vtkCurvatureCycles> filter;
      EventCounter events;
      events.Watch(filter);
      filter->SetInputData(surface);
      if (run.Weighting >= 0)
      {
        filter->SetWeighting(run.Weighting);
        filter->SetSecondSet(run.Second);
        filter->SetPair(run.Pair);
      }
      filter->Update();
      Pipeline filters(surface, run.PipelineField, run.PipelineSecond, run.Pair);
      const std::string label = std::string(mesh) + " " + run.Name;
      check(events.Errors == 0 && events.Warnings == 0, label + ": computed, quietly");
      vtkPolyData* cycles = filter->GetOutput(0);
      std::string why = Compare(cycles, filters.Result);
      check(why.empty(), label + ": cycles as the filter pipeline's (" + why + ")");
      why = Compare(filter->GetOutput(1), filters.First->GetOutput(1));
      check(why.empty(), label + ": decomposition as vtkFundamentalCycles' (" + why + ")");
      if (run.PipelineSecond == nullptr && !run.Pair)
      {
        CheckHomologyBasis(surface, cycles, label, check);
      }
      std::printf("%-44s %lld cycles, length %.6g, as the filter pipeline: %s\n", label.c_str(),
        static_cast<long long>(cycles->GetNumberOfCells()), TotalLength(cycles),
        why.empty() ? "yes" : "NO");
    }
  }
}

/** SmoothingIterations, TreeType and the repairs reach the stages: as the chain with the
 * same options (which equals the filter pipeline, TestCurvatureCyclesChain). */
void CheckParameters(Checker& check)
{
  vtkSmartPointer<vtkPolyData> surface = Read("genus3.off");
  vtkNew<vtkCurvatureCycles> filter;
  filter->SetInputData(surface);
  filter->SetSmoothingIterations(0);
  filter->SetTreeType(vtkFundamentalCycles::BREADTH_FIRST_TREE);
  filter->SetSecondSetToNone();
  filter->PairOff();
  filter->SetMergeDuplicatePoints(true);
  filter->Update();
  ChainOptions o;
  o.Weighting = ChainOptions::Field::Minimum;
  o.Frame.SmoothingIterations = 0;
  o.Cycles.Tree = TreeKind::BreadthFirst;
  o.Prepare.MergePoints = true;
  const ChainResult chain = RunChain(surface, o, OptionNames());
  const std::string why = Compare(filter->GetOutput(0), chain.Result);
  check(chain.Computed && why.empty(),
    "smoothing 0, breadth-first tree, merged points: as the "
    "chain with those options (" +
      why + ")");
  CheckHomologyBasis(surface, filter->GetOutput(0), "genus3.off, breadth-first", check);
}

/** The all-in-one filter's single set (no second set, no pairing) on `surface`. */
vtkSmartPointer<vtkCurvatureCycles> SingleSet(vtkPolyData* surface)
{
  auto filter = vtkSmartPointer<vtkCurvatureCycles>::New();
  filter->SetInputData(surface);
  filter->SetSecondSetToNone();
  filter->PairOff();
  return filter;
}

/** Sum of the Length cell array over the cycles of component `c` (all when c < 0). */
double ComponentLength(vtkPolyData* cycles, int c)
{
  vtkDataArray* length = cycles->GetCellData()->GetArray(ArrayNames::Length);
  vtkDataArray* component = cycles->GetCellData()->GetArray(ArrayNames::Component);
  double total = 0.0;
  for (vtkIdType i = 0;
       length != nullptr && component != nullptr && i < length->GetNumberOfTuples(); ++i)
  {
    total += c < 0 || component->GetTuple1(i) == c ? length->GetTuple1(i) : 0.0;
  }
  return total;
}

/**
 * The Normal Covariance sub-options and TurbulenceThreshold reach the frame: each one set
 * gives the cycles and the decomposition of the separate filters with that option set on
 * vtkCurvatureFrame (-> vtkCurvatureEdgeWeights -> vtkFundamentalCycles), and not those of
 * the filter without it (so the option changes the result on this mesh).
 */
void CheckFrameOptions(Checker& check, vtkPolyData* surface, const char* mesh)
{
  struct Setting
  {
    const char* Name;
    bool Covariance;
    bool AreaWeighted;
    int Rings;
    double Turbulence;
  };
  const CurvatureFrameOptions d;
  const Setting settings[] = {
    { "AreaWeighted off", true, false, d.NeighborhoodRings, d.TurbulenceThreshold },
    { "NeighborhoodRings 2", true, d.AreaWeighted, 2, d.TurbulenceThreshold },
    { "TurbulenceThreshold 0.1", false, d.AreaWeighted, d.NeighborhoodRings, 0.1 },
  };
  for (const Setting& setting : settings)
  {
    vtkSmartPointer<vtkCurvatureCycles> filter = SingleSet(surface);
    vtkSmartPointer<vtkCurvatureCycles> unset = SingleSet(surface);
    vtkNew<vtkCurvatureFrame> frame;
    frame->SetInputData(surface);
    if (setting.Covariance)
    {
      filter->SetEstimatorToNormalCovariance();
      unset->SetEstimatorToNormalCovariance();
      frame->SetEstimatorToNormalCovariance();
    }
    filter->SetAreaWeighted(setting.AreaWeighted);
    filter->SetNeighborhoodRings(setting.Rings);
    filter->SetTurbulenceThreshold(setting.Turbulence);
    frame->SetAreaWeighted(setting.AreaWeighted);
    frame->SetNeighborhoodRings(setting.Rings);
    frame->SetTurbulenceThreshold(setting.Turbulence);
    vtkNew<vtkCurvatureEdgeWeights> weights;
    weights->SetInputConnection(frame->GetOutputPort());
    vtkNew<vtkFundamentalCycles> cycles;
    cycles->SetInputConnection(weights->GetOutputPort());
    cycles->Update();
    filter->Update();
    unset->Update();
    const std::string label = std::string(mesh) + " " + setting.Name;
    std::string why = Compare(filter->GetOutput(0), cycles->GetOutput(0));
    const std::string decomposition = Compare(filter->GetOutput(1), cycles->GetOutput(1));
    check(why.empty() && decomposition.empty(),
      label + ": the separate filters' cycles and decomposition with " + setting.Name + " (" + why +
        decomposition + ")");
    why = Compare(filter->GetOutput(1), unset->GetOutput(1));
    check(!why.empty(), label + ": another decomposition than without it");
    std::printf("%-44s length %.6g (without it %.6g), as the filter pipeline: %s\n", label.c_str(),
      TotalLength(filter->GetOutput(0)), TotalLength(unset->GetOutput(0)),
      decomposition.empty() ? "yes" : "NO");
  }
}

/**
 * The combined selection's options (BasisMethod COMBINED, exact bases) reach it: each one
 * set gives the chain's cycles with that CombinedBasisOptions field set (what --curvature
 * runs), differs from the run without it, and does what it says: MaxLengthRatio 1 returns a
 * set no longer than the Euclidean shortest basis (the filter with no field and BasisMethod
 * SHORTEST); AngleWeight 0 ranks by length alone, so every component whose set is not the
 * curvature-metric basis has the Euclidean minimum length.
 */
void CheckCombinedOptions(Checker& check, vtkPolyData* surface, const char* mesh)
{
  vtkSmartPointer<vtkCurvatureCycles> euclidean = SingleSet(surface);
  euclidean->SetWeightingToNoField();
  euclidean->SetBasisMethodToShortest();
  euclidean->SetShortestBasisTolerance(0.0);
  euclidean->Update();
  auto combined = [&](double angleWeight, double ratio, int roots)
  {
    vtkSmartPointer<vtkCurvatureCycles> filter = SingleSet(surface);
    filter->SetWeightingToNearerAngle();
    filter->SetBasisMethodToCombined();
    filter->SetShortestBasisTolerance(0.0);
    filter->SetAngleWeight(angleWeight);
    filter->SetMaxLengthRatio(ratio);
    filter->SetRootsPerCycle(roots);
    filter->Update();
    return filter;
  };
  const CombinedBasisOptions d;
  vtkSmartPointer<vtkCurvatureCycles> unset =
    combined(d.AngleWeight, d.MaxLengthRatio, d.RootsPerCycle);
  struct Setting
  {
    const char* Name;
    double AngleWeight;
    double Ratio;
    int Roots;
  };
  const Setting settings[] = { { "AngleWeight 0", 0.0, d.MaxLengthRatio, d.RootsPerCycle },
    { "MaxLengthRatio 1", d.AngleWeight, 1.0, d.RootsPerCycle },
    { "RootsPerCycle 1", d.AngleWeight, d.MaxLengthRatio, 1 } };
  const double shortest = ComponentLength(euclidean->GetOutput(0), -1);
  for (const Setting& setting : settings)
  {
    vtkSmartPointer<vtkCurvatureCycles> filter =
      combined(setting.AngleWeight, setting.Ratio, setting.Roots);
    ChainOptions o;
    o.Weighting = ChainOptions::Field::Nearer;
    o.Basis.Method = BasisMethod::Shortest;
    o.Basis.Shortest.Tolerance = 0.0;
    o.CombinedSelection = true;
    o.Combined.AngleWeight = setting.AngleWeight;
    o.Combined.MaxLengthRatio = setting.Ratio;
    o.Combined.RootsPerCycle = setting.Roots;
    const ChainResult chain = RunChain(surface, o, OptionNames());
    vtkPolyData* cycles = filter->GetOutput(0);
    const std::string label = std::string(mesh) + " combined, " + setting.Name;
    const std::string why = Compare(cycles, chain.Result);
    check(chain.Computed && why.empty(), label + ": the chain's cycles with it (" + why + ")");
    check(!Compare(cycles, unset->GetOutput(0)).empty(), label + ": other cycles than without it");
    CheckHomologyBasis(surface, cycles, label, check);
    vtkDataArray* choice = cycles->GetFieldData()->GetArray(ArrayNames::CurvatureSelection);
    if (setting.Ratio == 1.0)
    {
      check(ComponentLength(cycles, -1) <= shortest * (1 + 1e-9),
        label + ": no longer than the Euclidean shortest basis");
    }
    for (vtkIdType c = 0;
         setting.AngleWeight == 0.0 && choice != nullptr && c < choice->GetNumberOfTuples(); ++c)
    {
      const double length = ComponentLength(cycles, static_cast<int>(c));
      const double minimum = ComponentLength(euclidean->GetOutput(0), static_cast<int>(c));
      check(choice->GetTuple1(c) == static_cast<int>(CombinedChoice::Curvature) ||
          std::abs(length - minimum) <= 1e-9 * minimum,
        label + ": component " + std::to_string(c) + " has the Euclidean minimum length");
    }
    std::printf("%-44s length %.10g (without it %.10g, Euclidean %.10g)\n", label.c_str(),
      ComponentLength(cycles, -1), ComponentLength(unset->GetOutput(0), -1), shortest);
  }
  check(ComponentLength(unset->GetOutput(0), -1) > shortest * (1 + 1e-9),
    std::string(mesh) +
      ": the default combined set is longer than the Euclidean one (so "
      "MaxLengthRatio 1 had something to bound)");
}

/** Bad input and a contradictory setting fail the request with an error. */
void CheckFailures(Checker& check)
{
  const QuietPipeline quiet;
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkCurvatureCycles> filter;
  EventCounter events;
  events.Watch(filter);
  filter->SetInputData(empty);
  check(filter->GetExecutive()->Update() == 0 && events.Errors == 1 &&
      events.LastError.find("no polygons") != std::string::npos &&
      filter->GetOutput(0)->GetNumberOfCells() == 0,
    "no polygons: the request fails with one error (" + events.LastError + ")");
  vtkNew<vtkCurvatureCycles> contradictory;
  EventCounter second;
  second.Watch(contradictory);
  contradictory->SetInputData(Read("torus.off"));
  contradictory->SetWeightingToNoField();
  check(contradictory->GetExecutive()->Update() == 0 && second.Errors == 1 &&
      second.LastError.find("OTHER_FIELD") != std::string::npos,
    "SecondSet OTHER_FIELD without a field: the request fails and says why");
}

} // namespace

int TestCurvatureCyclesFilter(int, char*[])
{
  Checker check;
  CheckDefaults(check);
  CheckEqualsPipeline(check);
  CheckParameters(check);
  vtkSmartPointer<vtkPolyData> multi = Read("multi.vtp");
  CheckFrameOptions(check, multi, "multi.vtp");
  CheckCombinedOptions(check, multi, "multi.vtp");
  CheckFailures(check);
  return check.Result("TestCurvatureCyclesFilter");
}
