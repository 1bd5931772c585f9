// SPDX-License-Identifier: BSD-3-Clause
/**
 * BenchCurvatureBasis: route angle, edge angle and length of the cycle sets of issue 12, per
 * mesh and line field (Laplacian: the paper's 3 passes; Optimal: the Knoppel cross field of
 * CrossField.h, FieldAlignment 0.3):
 * - default: curvature-cycles with no option (Euclidean minimum spanning tree cycles);
 * - min: --weights min (Sec. 5: tree on the angle weights of the min field);
 * - merge: --merge (the min and max sets merged, Sec. 4.2);
 * - shortest: the exact Euclidean shortest basis (ShortestBasis.h, Erickson-Whittlesey);
 * - min-shortest, merge-shortest: --weights min / --merge with --basis shortest
 *   --basis-tolerance 0 (the exact shortest bases in the min / max angle metrics, merged);
 * - combined-W: CombinedBasis.h (what --curvature runs) with AngleWeight W, exact bases;
 * - nearer: the exact shortest basis in the metric length x (0.1 + w), w = NearerEdgeWeight
 *   (Alignment.h) of the run's field: a x nearer angle + (1 - a) x pi / 8; checked equal in
 *   length to curvature-cycles --weights nearer --basis shortest --basis-tolerance 0.
 * Angles (Alignment.h, degrees) are measured against ONE reference frame for every set and
 * field: the raw per-vertex curvature tensor (Rusinkiewicz, no smoothing), so no set is
 * scored against the field it was built on. Length: total Euclidean length of the set, and
 * its ratio to the exact Euclidean shortest basis. Poincare-Hopf of the optimal field is
 * checked on every mesh (exit 1 when it fails or a set lacks its 2g cycles).
 *
 *   BenchCurvatureBasis [--combined W1,W2,..] [--roots N] [--tolerance T] [--exchange 0|1]
 *       [--floor 0|1] [--quick 0|1] [--lines 0|1] [--line-roots N] [--score-passes N]
 *       [--reference tensor|covariance] [--smoke] [FILE.off ...]
 * --smoke: the generated "animal" only (the CTest run). --combined: the AngleWeights of the
 * combined sets (CombinedBasis.h; default the core's); --roots: their RootsPerCycle; --exchange:
 * their Exchange; --lines, --line-roots, --score-passes: their LinePools, LineRootsPerCycle
 * and ScoringPasses; --reference
 * covariance: every set scored against the raw normal-covariance frame (2 rings, an
 * estimator independent of the tensor the selection scores with) instead; --floor 1: a "floor" row,
 * the combined selection run with the reference frame itself as its field (greedy, guard and
 * exchange optimise the very measure the rows report: what the pool allows within the length
 * bound); --quick 1: only the shortest, nearer, combined (and floor) sets on the Laplacian field;
 * --tolerance: the trees' weight tolerance of the tree-cotree sets (default
 * FundamentalCycleOptions'). The note column says whether a merge found a mixed basis and which set
 * the combined guard returned; the summary gives per set the route ratio to the Euclidean shortest
 * basis (mean, worst, meshes within 1.05x), the length ratio and the merges' mixed-basis rate.
 */
#include "Alignment.h"
#include "ArrayNames.h"
#include "BenchCommon.h"
#include "CombinedBasis.h"
#include "CurvatureFrame.h"
#include "CycleBasis.h"
#include "GeneratedMeshes.h"
#include "ShortestBasis.h"
#include "SurfaceMesh.h"
#include "TestChecker.h"
#include "vtkCurvatureCyclesChain.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

using namespace curvaturecycles;

namespace
{
using Walks = std::vector<std::vector<Id>>;
/** AngleWeight of each combined set measured (--combined W1,W2,..; default: the core's). */
std::vector<double> CombinedWeights{ CombinedBasisOptions().AngleWeight };
/** Per field and set: route angle / that of the Euclidean shortest basis, and length ratio. */
struct Ratios
{
  std::vector<double> Route, Length;
  int Mixed = 0, Merges = 0;
};
std::map<std::string, Ratios> Summary;
/** Roots per cycle of the combined sets (--roots N; default: CombinedBasisOptions'). */
int RootsPerCycle = CombinedBasisOptions().RootsPerCycle;
/** The trees' weight tolerance (--tolerance T; default: FundamentalCycleOptions'). */
double TreeTolerance = FundamentalCycleOptions().WeightTolerance;
double ShortestRoute = 0.0;
/** --exchange 0|1: CombinedBasisOptions::Exchange of the combined sets (default the core's). */
bool Exchange = CombinedBasisOptions().Exchange;
/** --floor 1: also the "floor" set, the combined selection scored and exchanged against the
 * reference frame itself (what the pool allows within the length bound, by the measure). */
bool Floor = false;
/** --lines 0|1: CombinedBasisOptions::LinePools of the combined and floor sets (default
 * the core's). */
bool LinePools = CombinedBasisOptions().LinePools;
/** --line-roots N: CombinedBasisOptions::LineRootsPerCycle (default the core's). */
int LineRoots = CombinedBasisOptions().LineRootsPerCycle;
/** --score-passes N: CombinedBasisOptions::ScoringPasses of the combined sets (default the
 * core's): scored against the tensor after N Laplacian passes, as the chain does (-1: the
 * run's field). */
int ScorePasses = CombinedBasisOptions().ScoringPasses;
/** --reference covariance: score every set against the raw normal-covariance frame (2
 * rings) instead of the raw curvature tensor. */
bool CovarianceReference = false;
/** --quick 1: only the shortest, nearer and combined sets, Laplacian field. */
bool Quick = false;
/** --cli 1: also a row for `--curvature` exactly as the command line runs it (certified
 * bases, not the exact ones of the combined-W rows), with the Laplacian field. */
bool CliRow = false;
testing::Checker Check; // the tests' one checker (Testing/Core/TestChecker.h)

/** The cycles of a chain output as walks of input point ids. */
Walks WalksOf(vtkPolyData* cycles)
{
  Walks walks;
  vtkDataArray* ids = cycles->GetPointData()->GetArray(ArrayNames::OriginalPointIds);
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < cycles->GetNumberOfCells(); ++c)
  {
    cycles->GetCellPoints(c, cell);
    std::vector<Id> walk;
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = cell->GetId(k);
      walk.push_back(ids != nullptr ? static_cast<Id>(ids->GetTuple1(p)) : static_cast<Id>(p));
    }
    walks.push_back(walk);
  }
  return walks;
}

Walks WalksOf(const std::vector<Cycle>& cycles)
{
  Walks walks;
  for (const Cycle& c : cycles)
  {
    walks.push_back(c.Vertices);
  }
  return walks;
}

double TotalLength(const std::vector<double>& x, const Walks& walks)
{
  double total = 0.0;
  for (const std::vector<Id>& w : walks)
  {
    for (size_t i = 0; i + 1 < w.size(); ++i)
    {
      total += std::sqrt(std::pow(x[3 * w[i + 1]] - x[3 * w[i]], 2) +
        std::pow(x[3 * w[i + 1] + 1] - x[3 * w[i] + 1], 2) +
        std::pow(x[3 * w[i + 1] + 2] - x[3 * w[i] + 2], 2));
    }
    if (w.size() > 1 && w.front() != w.back())
    {
      const Id a = w.back(), b = w.front();
      total += std::sqrt(std::pow(x[3 * b] - x[3 * a], 2) +
        std::pow(x[3 * b + 1] - x[3 * a + 1], 2) + std::pow(x[3 * b + 2] - x[3 * a + 2], 2));
    }
  }
  return total;
}

ChainResult RunSet(vtkPolyData* input, CurvatureFrameOptions::Smoothing field, const char* set)
{
  ChainOptions o;
  o.Frame.FieldSmoothing = field;
  o.Cycles.WeightTolerance = TreeTolerance;
  if (std::strcmp(set, "min") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
  }
  else if (std::strcmp(set, "merge") == 0 || std::strcmp(set, "merge-shortest") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
    o.SecondSet = ChainOptions::Second::OtherField;
  }
  else if (std::strcmp(set, "min-shortest") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
  }
  else if (std::strcmp(set, "nearer-cli") == 0)
  {
    o.Weighting = ChainOptions::Field::Nearer;
  }
  else if (std::strcmp(set, "curvature-cli") == 0)
  {
    // --curvature as the command line runs it: certified bases (the default tolerance), the
    // chain's own field, scoring frame and nearer weights.
    o.Weighting = ChainOptions::Field::Nearer;
    o.Basis.Method = BasisMethod::Shortest;
    o.CombinedSelection = true;
    return RunChain(input, o, OptionNames::CommandLine());
  }
  if (std::strstr(set, "-shortest") != nullptr || std::strcmp(set, "nearer-cli") == 0)
  {
    // --basis shortest --basis-tolerance 0: the exact shortest basis in the set's metric.
    o.Basis.Method = BasisMethod::Shortest;
    o.Basis.Shortest.Tolerance = 0.0;
  }
  return RunChain(input, o, OptionNames::CommandLine());
}

/** "mixed" / "fell back" for a merged set (its Merged field data), "" otherwise. */
std::string MergeNote(vtkPolyData* result)
{
  vtkDataArray* merged = result->GetFieldData()->GetArray(ArrayNames::Merged);
  if (merged == nullptr || merged->GetNumberOfTuples() == 0)
  {
    return "";
  }
  return merged->GetTuple1(0) != 0 ? "mixed" : "fell back";
}

void Row(const std::string& mesh, const char* field, const std::string& set,
  const std::vector<double>& x, const CurvatureField& reference, const Walks& walks,
  double shortest, size_t expected, const std::string& note = "")
{
  const CycleAlignment a = MeasureAlignment(x, reference, walks);
  const double length = TotalLength(x, walks);
  std::printf("| %s | %s | %s | %zu | %.1f | %.1f | %.3g | %.2f | %s |\n", mesh.c_str(), field,
    set.c_str(), walks.size(), a.Route.Angle, a.Edge.Angle, length, length / shortest,
    note.c_str());
  if (set == "shortest")
  {
    ShortestRoute = a.Route.Angle;
  }
  Ratios& r = Summary[std::string(field) + " " + set];
  r.Route.push_back(a.Route.Angle / ShortestRoute);
  r.Length.push_back(length / shortest);
  r.Merges += note == "mixed" || note == "fell back" ? 1 : 0;
  r.Mixed += note == "mixed" ? 1 : 0;
  Check(walks.size() == expected,
    mesh + " " + field + " " + set + ": " + std::to_string(walks.size()) + " cycles, not " +
      std::to_string(expected));
}

/** The combined greedy (CombinedBasis.h) with each AngleWeight asked, exact bases. */
/** What the combined and floor sets share: exact shortest paths (tolerance 0) and the pools
 * of the command line (--roots, --line-roots, --lines). */
CombinedBasisOptions PoolOptions()
{
  CombinedBasisOptions co;
  co.Shortest.Tolerance = 0.0;
  co.RootsPerCycle = RootsPerCycle;
  co.LineRootsPerCycle = LineRoots;
  co.LinePools = LinePools;
  return co;
}

void MeasureCombined(const std::string& name, const char* fieldName, const SurfaceMesh& mesh,
  const CurvatureField& frame, const std::vector<double>& w, const PolygonSoup& soup,
  const CurvatureField& reference, double shortest, size_t generators)
{
  static const char* choices[] = { "greedy", "curvature", "euclidean" };
  const std::vector<double>& x = soup.Points;
  // The scoring frame as the chain computes it (ScoringPasses Laplacian passes of the tensor).
  CurvatureField scoring;
  if (ScorePasses >= 0)
  {
    CurvatureFrameOptions so;
    so.SmoothingIterations = ScorePasses;
    scoring = ComputeCurvatureFrame(soup, so);
  }
  for (double weight : CombinedWeights)
  {
    CombinedBasisOptions co = PoolOptions();
    co.AngleWeight = weight;
    co.Exchange = Exchange;
    co.ScoringPasses = ScorePasses;
    const CombinedBasisResult combined = ScorePasses >= 0
      ? ComputeCombinedBasisScored(mesh, frame, scoring, w, co)
      : ComputeCombinedBasis(mesh, frame, w, co);
    const Walks walks = WalksOf(combined.Cycles);
    std::string note;
    for (const CombinedBasisComponent& c : combined.Components)
    {
      note += std::string(note.empty() ? "" : ", ") + choices[static_cast<int>(c.Choice)] + " (" +
        std::to_string(c.FromCurvature) + " curv., " + std::to_string(c.Candidates) + " cand., " +
        std::to_string(c.Exchanges) + " swaps)";
    }
    char set[64];
    std::snprintf(set, sizeof(set), "combined-%g", weight);
    Row(name, fieldName, set, x, reference, walks, shortest, generators, note);
    Check(combined.Error.empty(), name + " " + fieldName + " " + set + ": " + combined.Error);
  }
  if (Floor)
  {
    CombinedBasisOptions co = PoolOptions();
    co.Exchange = true;
    co.RouteBound = true;
    const CombinedBasisResult floor = ComputeCombinedBasisScored(mesh, frame, reference, w, co);
    const Walks walks = WalksOf(floor.Cycles);
    // The set's angle is a ratio over all its components: at least the least bound.
    double bound = std::numeric_limits<double>::infinity();
    for (const CombinedBasisComponent& c : floor.Components)
    {
      bound = std::min(bound, c.RouteLowerBound);
    }
    char note[96];
    std::snprintf(note, sizeof(note), "no pool basis within %.2fx below %.2f (%.2fx)",
      co.MaxLengthRatio, bound, bound / ShortestRoute);
    Row(name, fieldName, "floor", x, reference, walks, shortest, generators, note);
    Ratios& r = Summary[std::string(fieldName) + " floor-bound"];
    r.Route.push_back(bound / ShortestRoute);
    r.Length.push_back(0.0);
  }
}

void Measure(const std::string& name, vtkPolyData* input)
{
  const SoupConversion conv = PolyDataToSoup(input);
  const PolygonSoup& soup = conv.Soup;
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  long long capped = 0;
  size_t generators = 0;
  for (const ComponentInfo& c : mesh.Components)
  {
    capped += c.Valid() ? 4 * (2 - 2 * c.Genus) : 0;
    generators += c.Valid() ? static_cast<size_t>(2 * c.Genus) : 0;
  }
  if (generators == 0)
  {
    // No cycles to measure; the optimal field must still satisfy Poincare-Hopf.
    CurvatureFrameOptions fo;
    fo.FieldSmoothing = CurvatureFrameOptions::Smoothing::GloballyOptimal;
    const CurvatureField frame = ComputeCurvatureFrame(soup, fo);
    const bool ok = frame.IndexSum + frame.BoundaryIndexSum == capped;
    std::printf("| %s | optimal | (genus 0: no cycles; index sum %lld, Poincare-Hopf %s) |||||\n",
      name.c_str(), frame.IndexSum + frame.BoundaryIndexSum, ok ? "exact" : "FAILED");
    Check(ok, name + ": Poincare-Hopf of the optimal field");
    return;
  }
  CurvatureFrameOptions raw;
  raw.SmoothingIterations = 0;
  if (CovarianceReference)
  {
    // --reference covariance: an estimator independent of the tensor the selection scores
    // with (the paper's normal covariance, 2 rings).
    raw.Method = CurvatureFrameOptions::Estimator::NormalCovariance;
    raw.NeighborhoodRings = 2;
  }
  const CurvatureField reference = ComputeCurvatureFrame(soup, raw);
  ShortestBasisOptions exact;
  exact.Tolerance = 0.0;
  const ShortestBasisResult euclid = ComputeShortestBasis(mesh, {}, exact);
  const double shortest = TotalLength(soup.Points, WalksOf(euclid.Cycles));
  Row(name, "-", "shortest", soup.Points, reference, WalksOf(euclid.Cycles), shortest, generators);
  if (!Quick)
  {
    Row(name, "-", "default", soup.Points, reference,
      WalksOf(RunSet(input, CurvatureFrameOptions::Smoothing::Laplacian, "default").Result),
      shortest, generators);
  }
  for (const auto field : { CurvatureFrameOptions::Smoothing::Laplacian,
         CurvatureFrameOptions::Smoothing::GloballyOptimal })
  {
    const char* fieldName =
      field == CurvatureFrameOptions::Smoothing::Laplacian ? "laplacian" : "optimal";
    if (Quick && field != CurvatureFrameOptions::Smoothing::Laplacian)
    {
      continue;
    }
    for (const char* set : { "min", "merge", "min-shortest", "merge-shortest" })
    {
      if (Quick)
      {
        break;
      }
      const ChainResult run = RunSet(input, field, set);
      Row(name, fieldName, set, soup.Points, reference, WalksOf(run.Result), shortest, generators,
        MergeNote(run.Result));
    }
    CurvatureFrameOptions fo;
    fo.FieldSmoothing = field;
    const CurvatureField frame = ComputeCurvatureFrame(soup, fo);
    std::vector<double> w(mesh.NumberOfEdges());
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      w[e] = NearerEdgeWeight(soup.Points, frame, mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1]);
    }
    const ShortestBasisResult nearer = ComputeShortestBasis(mesh, w, exact);
    Row(name, fieldName, "nearer", soup.Points, reference, WalksOf(nearer.Cycles), shortest,
      generators);
    MeasureCombined(name, fieldName, mesh, frame, w, soup, reference, shortest, generators);
    if (CliRow && field == CurvatureFrameOptions::Smoothing::Laplacian)
    {
      const ChainResult run = RunSet(input, field, "curvature-cli");
      Row(name, fieldName, "curvature-cli", soup.Points, reference, WalksOf(run.Result), shortest,
        generators);
      Check(run.Computed, name + ": --curvature as the CLI runs it: " + run.Failure);
    }
    if (Quick)
    {
      continue;
    }
    // The same set as the command line makes it (--weights nearer --basis shortest): the
    // chain's weights are NearerSideWeights of its own frame, so the totals must agree.
    const Walks cli = WalksOf(RunSet(input, field, "nearer-cli").Result);
    const double a = TotalLength(soup.Points, WalksOf(nearer.Cycles)),
                 b = TotalLength(soup.Points, cli);
    Check(std::abs(a - b) <= 1e-9 * a,
      name + " " + fieldName + ": --weights nearer --basis shortest length against the core's",
      b - a);
    Check(field != CurvatureFrameOptions::Smoothing::GloballyOptimal ||
        frame.IndexSum + frame.BoundaryIndexSum == capped,
      name + ": Poincare-Hopf, indices sum to " +
        std::to_string(frame.IndexSum + frame.BoundaryIndexSum) + ", not " +
        std::to_string(capped));
  }
}

vtkSmartPointer<vtkPolyData> ToPolyData(const PolygonSoup& soup)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (Id p = 0; p < soup.NumberOfPoints(); ++p)
  {
    points->InsertNextPoint(&soup.Points[3 * p]);
  }
  vtkNew<vtkCellArray> polys;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(soup.Offsets[f + 1] - soup.Offsets[f]));
    for (Id k = soup.Offsets[f]; k < soup.Offsets[f + 1]; ++k)
    {
      polys->InsertCellPoint(soup.Connectivity[k]);
    }
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

/** The benchmark's options, bound to the globals above (flags take 0 or 1). */
bench::CommandLine Options(std::vector<std::string>& meshes, bool& smoke)
{
  bench::CommandLine args("BenchCurvatureBasis [--smoke] [--combined W,W,...] [--tolerance T] "
                          "[--roots N] [--line-roots N] [--exchange 0|1] [--floor 0|1] "
                          "[--quick 0|1] [--lines 0|1] [--cli 0|1] [--score-passes N] "
                          "[--reference tensor|covariance] [MESH.off ...]");
  const auto flag = [&args](const char* name, bool& target)
  { args.With(name, [&target](const std::string& v) { target = std::atoi(v.c_str()) != 0; }); };
  flag("--exchange", Exchange);
  flag("--floor", Floor);
  flag("--quick", Quick);
  flag("--lines", LinePools);
  flag("--cli", CliRow);
  args.Int("--roots", RootsPerCycle);
  args.Int("--line-roots", LineRoots);
  args.Int("--score-passes", ScorePasses);
  args.With("--reference", [](const std::string& v) { CovarianceReference = v == "covariance"; });
  args.With("--tolerance", [](const std::string& v) { TreeTolerance = std::atof(v.c_str()); });
  args.With("--combined",
    [](const std::string& v)
    {
      CombinedWeights.clear();
      for (const char* p = v.c_str(); *p;)
      {
        char* end = nullptr;
        CombinedWeights.push_back(std::strtod(p, &end));
        if (end == p)
        {
          break;
        }
        p = *end == ',' ? end + 1 : end;
      }
    });
  args.Flag("--smoke", smoke);
  args.Operands(meshes);
  return args;
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> meshes;
  bool smoke = false;
  if (!Options(meshes, smoke).Parse(argc, argv))
  {
    return 2;
  }
  std::printf(
    "| mesh | field | set | cycles | route angle | edge angle | length | x shortest | note |\n"
    "|---|---|---|---:|---:|---:|---:|---:|---|\n");
  if (meshes.empty() || smoke)
  {
    const testing::MeshCase* animal = testing::FindMeshCase("animal");
    Check(animal != nullptr, "a generated animal");
    if (animal == nullptr)
    {
      return Check.Result("BenchCurvatureBasis");
    }
    Measure("animal", ToPolyData(testing::MakeGeneratedMesh(*animal).Soup));
  }
  for (const std::string& file : meshes)
  {
    vtkNew<vtkOFFReader> reader;
    reader->SetFileName(file.c_str());
    const bool read = reader->GetExecutive()->Update() != 0;
    Check(read && reader->GetOutput()->GetNumberOfPolys() > 0, file + ": read as an OFF surface");
    if (!read)
    {
      continue;
    }
    std::string name = file.substr(file.find_last_of('/') + 1);
    Measure(name.substr(0, name.find_last_of('.')), reader->GetOutput());
  }
  std::printf("\n| field set | route / shortest mean | worst | meshes <= 1.05 | length mean | max "
              "| mixed (merges) |\n|---|---:|---:|---:|---:|---:|---|\n");
  for (const auto& [set, r] : Summary)
  {
    double mean = 0, worst = 0, length = 0, longest = 0;
    int within = 0;
    for (size_t k = 0; k < r.Route.size(); ++k)
    {
      mean += r.Route[k] / r.Route.size();
      worst = std::max(worst, r.Route[k]);
      within += r.Route[k] <= 1.05 ? 1 : 0;
      length += r.Length[k] / r.Length.size();
      longest = std::max(longest, r.Length[k]);
    }
    std::printf("| %s | %.2f | %.2f | %d/%zu | %.2f | %.2f | %d/%d |\n", set.c_str(), mean, worst,
      within, r.Route.size(), length, longest, r.Mixed, r.Merges);
  }
  return Check.Result("BenchCurvatureBasis");
}
