// SPDX-License-Identifier: BSD-3-Clause
#include "FundamentalCycles.h"

#include "Cograph.h"
#include "CycleTightening.h"
#include "GeneratorSelection.h"
#include "TreeLca.h"

#include <algorithm>
#include <cmath>

namespace curvaturecycles
{

std::vector<double> EdgeWeightsFromSides(
  const SurfaceMesh& mesh, const std::vector<double>& sideWeights)
{
  std::vector<double> sum(mesh.NumberOfEdges(), 0.0);
  std::vector<int> count(mesh.NumberOfEdges(), 0);
  for (Id h = 0; h < mesh.NumberOfHalfEdges(); ++h)
  {
    const Id s = mesh.HalfEdgeSource[h];
    if (s != NoId && s < static_cast<Id>(sideWeights.size()) && std::isfinite(sideWeights[s]))
    {
      sum[mesh.HalfEdgeEdge[h]] += sideWeights[s];
      ++count[mesh.HalfEdgeEdge[h]];
    }
  }
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    sum[e] = count[e] > 0 ? sum[e] / count[e] : mesh.EdgeLength(e);
  }
  return sum;
}

std::vector<double> TreeEdgeWeights(const SurfaceMesh& mesh, const FundamentalCycleOptions& options,
  const std::vector<double>* sideWeights)
{
  if (options.Tree == TreeKind::BreadthFirst ||
    (options.Tree == TreeKind::ShortestPath && sideWeights == nullptr))
  {
    return {}; // breadth first needs none; shortest paths default to Euclidean length
  }
  if (sideWeights != nullptr)
  {
    return EdgeWeightsFromSides(mesh, *sideWeights);
  }
  std::vector<double> weights;
  if (options.Weights == WeightMode::EdgeLength)
  {
    weights.resize(mesh.NumberOfEdges());
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      weights[e] = mesh.EdgeLength(e);
    }
  }
  return weights;
}

std::vector<Id> RootsAtPoint(const SurfaceMesh& mesh, Id point)
{
  if (point < 0 || point >= mesh.NumberOfPoints || mesh.VertexComponent[point] == NoId)
  {
    return {};
  }
  std::vector<Id> roots(mesh.Components.size(), NoId);
  roots[mesh.VertexComponent[point]] = point;
  return roots;
}

namespace
{

/** Sec. 3.3: the generator edge plus the tree path between its ends, through the LCA. */
Cycle ExtractTreeCycle(const SurfaceMesh& mesh, const RootedTree& tree, const TreeLca& lca, Id e)
{
  Cycle c;
  const Id a = mesh.EdgeVertices[e][0], b = mesh.EdgeVertices[e][1];
  const Id m = lca.Query(a, b);
  c.Component = mesh.VertexComponent[a];
  c.GeneratorEdge = e;
  for (Id v = a; v != m; v = tree.Parent[v])
  {
    c.Vertices.push_back(v);
    c.Edges.push_back(tree.ParentEdge[v]);
  }
  std::vector<Id> down;
  for (Id v = b; v != m; v = tree.Parent[v])
  {
    down.push_back(v);
  }
  c.Vertices.push_back(m);
  for (auto it = down.rbegin(); it != down.rend(); ++it)
  {
    c.Edges.push_back(tree.ParentEdge[*it]);
    c.Vertices.push_back(*it);
  }
  c.Edges.push_back(e); // back from b to a
  c.Length = WalkLength(mesh, c);
  return c;
}

/** The boundary loops of each bounded component but its last: with the 2g cycles they
 * span H1 of the bounded surface (rank 2g + b - 1). */
std::vector<Cycle> BoundaryLoopCycles(const SurfaceMesh& mesh)
{
  std::vector<Cycle> loops;
  std::vector<Id> seen(mesh.Components.size(), 0);
  for (Id f = mesh.NumberOfFaces() - 1; f >= mesh.NumberOfRealFaces; --f)
  {
    const Id comp = mesh.FaceComponent[f];
    if (!mesh.Components[comp].Valid() || seen[comp]++ == 0)
    {
      continue; // skip the last loop of each component
    }
    Cycle c;
    c.Component = comp;
    c.IsBoundaryLoop = true;
    // Walk the real boundary half-edges (twins of the virtual face), in their direction.
    for (Id h = mesh.FaceOffsets[f + 1] - 1; h >= mesh.FaceOffsets[f]; --h)
    {
      const Id real = mesh.HalfEdgeTwin[h];
      c.Vertices.push_back(mesh.Origin(real));
      c.Edges.push_back(mesh.HalfEdgeEdge[real]);
    }
    c.Length = WalkLength(mesh, c);
    loops.push_back(std::move(c));
  }
  std::stable_sort(loops.begin(), loops.end(),
    [](const Cycle& x, const Cycle& y) { return x.Component < y.Component; });
  return loops;
}

/** Per edge of the cograph: dangling (1) and the other bridges (1), Fig. 4. */
struct CographBridges
{
  std::vector<unsigned char> Dangling;
  std::vector<unsigned char> Bridge;
};

CographBridges FindCographBridges(const Multigraph& cograph)
{
  // Dangling edges are bridges and no cycle uses them, so the other bridges are those of
  // the 2-core left after shaving: a search over it alone, which is the cut graph, small
  // next to the cograph (Fig. 4).
  CographBridges b;
  b.Dangling = FindDanglingEdges(cograph);
  std::vector<unsigned char> core(b.Dangling.size());
  for (size_t e = 0; e < core.size(); ++e)
  {
    core[e] = b.Dangling[e] ? 0 : 1;
  }
  b.Bridge = FindBridges(cograph, core);
  return b;
}

std::vector<EdgeRole> ClassifyEdges(const SurfaceMesh& mesh, const RootedTree& tree,
  const CographBridges& bridges, const std::vector<Id>& generators)
{
  const std::vector<unsigned char>& dangling = bridges.Dangling;
  const std::vector<unsigned char>& bridge = bridges.Bridge;
  std::vector<EdgeRole> roles(mesh.NumberOfEdges(), EdgeRole::Ignored);
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (!mesh.Components[mesh.VertexComponent[mesh.EdgeVertices[e][0]]].Valid())
    {
      continue;
    }
    roles[e] = tree.InTree[e] ? EdgeRole::Tree
      : dangling[e]           ? EdgeRole::DanglingBridge
      : bridge[e]             ? EdgeRole::InternalBridge
                              : EdgeRole::Cotree;
  }
  for (Id e : generators)
  {
    roles[e] = EdgeRole::Generator;
  }
  return roles;
}

} // namespace

namespace
{

/** Edge costs length * (epsilon + weight): the shortest-path tree on weights and the
 * Weighted cycle length both measure aligned edges as short. Empty when neither is asked. */
std::vector<double> EdgeCosts(const SurfaceMesh& mesh, const std::vector<double>& edgeWeights,
  const FundamentalCycleOptions& options, bool weightedPaths)
{
  std::vector<double> cost;
  if (weightedPaths || options.Length == CycleLength::Weighted)
  {
    cost.resize(mesh.NumberOfEdges());
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      cost[e] =
        mesh.EdgeLength(e) * (options.WeightEpsilon + (edgeWeights.empty() ? 0.0 : edgeWeights[e]));
    }
  }
  return cost;
}

/** Sec. 3.3: the length of the cycle of every non-tree edge, as options.Length measures. */
std::vector<double> CandidateLengths(const SurfaceMesh& mesh, const RootedTree& tree,
  const std::vector<double>& cost, const FundamentalCycleOptions& options)
{
  if (options.Length == CycleLength::Weighted)
  {
    // The tree distance replaced by a weighted one: candidates that follow the guiding
    // field are short, so the greedy of Sec. 3.4 prefers aligned cycles.
    return CandidateCycleCosts(mesh, tree, cost);
  }
  return CandidateCycleLengths(mesh, tree, options.Length == CycleLength::Geometric);
}

/** The generators by component, then candidate length, then edge id. */
std::vector<Id> OrderGenerators(
  const SurfaceMesh& mesh, std::vector<Id> generators, const std::vector<double>& length)
{
  std::sort(generators.begin(), generators.end(),
    [&](Id x, Id y)
    {
      const Id cx = mesh.VertexComponent[mesh.EdgeVertices[x][0]];
      const Id cy = mesh.VertexComponent[mesh.EdgeVertices[y][0]];
      if (cx != cy)
      {
        return cx < cy;
      }
      const double lx = length[x], ly = length[y];
      return lx < ly || (lx == ly && x < y);
    });
  return generators;
}

/** Runs body over [0, n) through options.For, or serially. */
void ForAll(const FundamentalCycleOptions& options, Id n, const std::function<void(Id, Id)>& body)
{
  if (options.For)
  {
    options.For(n, body);
  }
  else
  {
    body(0, n);
  }
}

/**
 * Extraction, then tightening, cycle by cycle (independent: read-only mesh and tree), the
 * tightening in blocks so that progress and abort are reported from this thread between
 * them. When the raw walks together visit more vertices than a quarter of the mesh has, the stars
 * are read from a table built once (VertexStars: at genus 1000, 2000 walks of 745 vertices
 * on average), else each walk rotates around its own vertices. False when aborted.
 */
template<typename Report>
bool ExtractCycles(
  const SurfaceMesh& mesh, const FundamentalCycleOptions& options, CycleSet& result, Report& report)
{
  const TreeLca lca(result.Tree);
  const std::vector<Id>& order = result.Generators;
  result.Cycles.resize(order.size());
  const Id count = static_cast<Id>(order.size());
  ForAll(options, count,
    [&](Id begin, Id end)
    {
      for (Id i = begin; i < end; ++i)
      {
        result.Cycles[i] = ExtractTreeCycle(mesh, result.Tree, lca, order[i]);
      }
    });
  if (!options.Tighten)
  {
    return true;
  }
  size_t walked = 0;
  for (const Cycle& c : result.Cycles)
  {
    walked += c.Vertices.size();
  }
  const bool table = walked > static_cast<size_t>(mesh.NumberOfPoints) / 4;
  const VertexStars stars = table ? BuildVertexStars(mesh, options.For) : VertexStars();
  const Id block = options.For ? 256 : 16;
  for (Id first = 0; first < count; first += block)
  {
    const Id last = std::min(count, first + block);
    ForAll(options, last - first,
      [&](Id begin, Id end)
      {
        for (Id i = first + begin; i < first + end; ++i)
        {
          TightenCycle(mesh, result.Cycles[i], options.WiderTightening, table ? &stars : nullptr);
        }
      });
    if (last < count && !report(0.7 + 0.3 * static_cast<double>(last) / count))
    {
      return false;
    }
  }
  return true;
}

/** The cycles with the boundary loops of each component after its own cycles. */
std::vector<Cycle> WithBoundaryLoops(std::vector<Cycle> cycles, std::vector<Cycle> loops)
{
  std::vector<Cycle> merged;
  size_t k = 0;
  for (Cycle& c : cycles)
  {
    while (k < loops.size() && loops[k].Component < c.Component)
    {
      merged.push_back(std::move(loops[k++]));
    }
    merged.push_back(std::move(c));
  }
  while (k < loops.size())
  {
    merged.push_back(std::move(loops[k++]));
  }
  return merged;
}

} // namespace

std::vector<Cycle> AppendBoundaryLoops(const SurfaceMesh& mesh, std::vector<Cycle> cycles)
{
  return WithBoundaryLoops(std::move(cycles), BoundaryLoopCycles(mesh));
}

CycleSet ComputeFundamentalCycles(const SurfaceMesh& mesh, const std::vector<double>& edgeWeights,
  const FundamentalCycleOptions& options, bool (*progress)(void*, double), void* progressData)
{
  auto report = [&](double f) { return progress == nullptr || progress(progressData, f); };
  CycleSet result;
  StageClock clock;
  // Sec. 3.2: the tree T (shortest paths on weights use the edge costs).
  const bool weightedPaths = options.Tree == TreeKind::ShortestPath && !edgeWeights.empty();
  const std::vector<double> cost = EdgeCosts(mesh, edgeWeights, options, weightedPaths);
  result.Tree = BuildSpanningTree(mesh, options.Tree, weightedPaths ? cost : edgeWeights,
    options.Roots.empty() ? RootsAtPoint(mesh, options.RootPoint) : options.Roots,
    options.WeightTolerance);
  clock.Lap(StageNames::Tree, result.Times);
  if (!report(0.3))
  {
    return CycleSet();
  }
  // Sec. 3.2-3.3: the cograph, its bridges and the length of every candidate cycle.
  const Multigraph cograph = BuildCograph(mesh, result.Tree);
  const CographBridges bridges = FindCographBridges(cograph);
  clock.Lap(StageNames::Cograph, result.Times);
  result.CandidateLength = CandidateLengths(mesh, result.Tree, cost, options);
  clock.Lap(StageNames::Lengths, result.Times);
  if (!report(0.5))
  {
    return CycleSet();
  }
  // Sec. 3.4: the 2g generators, and the role of every edge (Fig. 2 and 4).
  result.Generators = options.Selection == SelectionMethod::Matroid
    ? SelectGeneratorsByMatroid(cograph, result.CandidateLength)
    : SelectGeneratorsByRepeatedBridges(cograph, result.CandidateLength);
  result.Roles = ClassifyEdges(mesh, result.Tree, bridges, result.Generators);
  clock.Lap(StageNames::Selection, result.Times);
  if (!report(0.7))
  {
    return CycleSet();
  }
  result.Generators = OrderGenerators(mesh, result.Generators, result.CandidateLength);
  if (!ExtractCycles(mesh, options, result, report))
  {
    return CycleSet();
  }
  if (options.BoundaryGenerators)
  {
    result.Cycles = AppendBoundaryLoops(mesh, std::move(result.Cycles));
  }
  clock.Lap(StageNames::Extraction, result.Times);
  report(1.0);
  return result;
}

} // namespace curvaturecycles
