// SPDX-License-Identifier: BSD-3-Clause
#include "CycleBasis.h"

#include <utility>

namespace curvaturecycles
{

namespace
{

/** Sum of the metric costs along a walk. */
double MetricLength(const Cycle& c, const std::vector<double>& cost)
{
  double sum = 0.0;
  for (Id e : c.Edges)
  {
    sum += cost[e];
  }
  return sum;
}

/** Roles of the shared shortest-path tree: tree, its greedy loops' edges, the rest. */
std::vector<EdgeRole> SeedRoles(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<Id>& generators)
{
  std::vector<EdgeRole> roles(mesh.NumberOfEdges(), EdgeRole::Ignored);
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const Id comp = mesh.VertexComponent[mesh.EdgeVertices[e][0]];
    if (comp != NoId && mesh.Components[comp].Valid())
    {
      roles[e] = !tree.InTree.empty() && tree.InTree[e] ? EdgeRole::Tree : EdgeRole::Cotree;
    }
  }
  for (Id e : generators)
  {
    roles[e] = EdgeRole::Generator;
  }
  return roles;
}

/** The shortest basis as a CycleSet (ShortestBasis.h), its guarantee in `report`. */
CycleSet ShortestCycleSet(const SurfaceMesh& mesh, const BasisMetric& metric,
  const FundamentalCycleOptions& options, const CycleBasisOptions& basis, CycleBasisReport& report,
  bool (*progress)(void*, double), void* progressData, ShortestBasisResult* keep)
{
  ShortestBasisOptions shortest = basis.Shortest;
  shortest.WeightEpsilon = options.WeightEpsilon;
  shortest.Tighten = options.Tighten;
  shortest.WiderTightening = options.WiderTightening;
  shortest.For = options.For;
  ShortestBasisResult result =
    ComputeShortestBasisWithCosts(mesh, metric.Cost, shortest, progress, progressData);
  CycleSet set;
  if (!result.Error.empty() || result.Aborted)
  {
    report.Error = result.Error;
    report.BadEdge = result.BadEdge;
    report.Aborted = result.Aborted;
    return set;
  }
  report.Optimal = result.BasisOptimal;
  report.Bound = result.BasisBound;
  set.Roles = SeedRoles(mesh, result.Tree, result.Generators);
  set.CandidateLength = std::move(result.LoopLength);
  set.Tree = std::move(result.Tree);
  set.Generators = std::move(result.Generators);
  if (keep == nullptr)
  {
    set.Cycles = std::move(result.Cycles);
    return set;
  }
  set.Cycles = result.Cycles;
  // The rest of the result is kept: all of it but what the set took over.
  result.LoopLength = {};
  result.Tree = RootedTree();
  result.Generators = {};
  *keep = std::move(result);
  return set;
}

} // namespace

BasisMetric CycleBasisMetric(const SurfaceMesh& mesh, const std::vector<double>& metricWeights,
  const FundamentalCycleOptions& options)
{
  if (metricWeights.empty() && options.Weights == WeightMode::Uniform)
  {
    BasisMetric hops;
    hops.Cost.assign(mesh.NumberOfEdges(), 1.0);
    return hops;
  }
  return ComputeBasisMetric(mesh, metricWeights, options.WeightEpsilon);
}

namespace
{

CycleSet CycleBasisOf(const SurfaceMesh& mesh, const std::vector<double>& treeWeights,
  const std::vector<double>& metricWeights, const FundamentalCycleOptions& options,
  const CycleBasisOptions& basis, CycleBasisReport& report, bool (*progress)(void*, double),
  void* progressData, ShortestBasisResult* keep)
{
  report = CycleBasisReport();
  report.Method = basis.Method;
  const BasisMetric metric = CycleBasisMetric(mesh, metricWeights, options);
  CycleSet set;
  if (basis.Method == BasisMethod::Shortest)
  {
    if (!metric.Error.empty())
    {
      report.Error = metric.Error;
      report.BadEdge = metric.BadEdge;
      return set;
    }
    set = ShortestCycleSet(mesh, metric, options, basis, report, progress, progressData, keep);
    if (!report.Error.empty() || report.Aborted)
    {
      return CycleSet();
    }
    if (options.BoundaryGenerators)
    {
      set.Cycles = AppendBoundaryLoops(mesh, std::move(set.Cycles));
    }
  }
  else
  {
    set = ComputeFundamentalCycles(mesh, treeWeights, options, progress, progressData);
    if (!metric.Error.empty())
    {
      return set; // Sec. 3 copes with such weights as it always did; no metric to report
    }
  }
  report.WeightedLength.reserve(set.Cycles.size());
  for (const Cycle& c : set.Cycles)
  {
    report.WeightedLength.push_back(MetricLength(c, metric.Cost));
  }
  return set;
}

} // namespace

CycleSet ComputeCycleBasis(const SurfaceMesh& mesh, const std::vector<double>& treeWeights,
  const std::vector<double>& metricWeights, const FundamentalCycleOptions& options,
  const CycleBasisOptions& basis, CycleBasisReport& report, bool (*progress)(void*, double),
  void* progressData)
{
  return CycleBasisOf(
    mesh, treeWeights, metricWeights, options, basis, report, progress, progressData, nullptr);
}

CycleSet ComputeShortestCycleBasis(const SurfaceMesh& mesh,
  const std::vector<double>& metricWeights, const FundamentalCycleOptions& options,
  const CycleBasisOptions& basis, CycleBasisReport& report, ShortestBasisResult& shortest,
  bool (*progress)(void*, double), void* progressData)
{
  CycleBasisOptions method = basis;
  method.Method = BasisMethod::Shortest;
  return CycleBasisOf(
    mesh, {}, metricWeights, options, method, report, progress, progressData, &shortest);
}

} // namespace curvaturecycles
