// SPDX-License-Identifier: BSD-3-Clause
// The shortest homology basis (ShortestBasis.h) against a brute-force oracle written here,
// independently: plain Dijkstra from every vertex, every sigma(x, e), classes as crossing
// parities with the push-off of a tree-cotree basis (Intersection.h, not the annotation),
// dense GF(2) elimination. Equal totals and equal sorted lengths on every test mesh, with
// Euclidean lengths, weighted lengths from random integer weights, and integer costs (many
// ties), for every root strategy. Also: the exact total is at most that of every
// tree-cotree method (mst, bfs, spt; with and without tightening), the usual invariants (2g
// closed walks, full-rank intersection matrix), identical results for any partition of the
// For hook, certified runs between exact and their bound, the candidate stream, and errors
// for bad weights. Test meshes: TestMeshes.h and tuning shapes of Testing/Meshes.
#include "CycleInvariants.h"
#include "CycleTightening.h"
#include "GeneratedMeshes.h"
#include "OracleDijkstra.h"
#include "ShortestBasis.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <thread>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Per component: the sorted lengths of the shortest basis, by brute force. */
struct Oracle
{
  std::vector<std::vector<double>> Lengths;
};

/** Mod-2 crossing cochains of a basis of each component: class of a walk = its parities. */
std::vector<std::vector<std::vector<unsigned char>>> CrossingCochains(const SurfaceMesh& m)
{
  FundamentalCycleOptions o;
  const CycleSet basis = ComputeFundamentalCycles(m, {}, o);
  std::vector<std::vector<std::vector<unsigned char>>> cochains(m.Components.size());
  for (const Cycle& z : basis.Cycles)
  {
    std::vector<unsigned char> dense(m.NumberOfEdges(), 0);
    const PushOffCochain p = LeftPushOff(m, z);
    for (size_t k = 0; k < p.Edges.size(); ++k)
    {
      dense[p.Edges[k]] ^= static_cast<unsigned char>(p.Values[k] & 1);
    }
    cochains[z.Component].push_back(std::move(dense));
  }
  return cochains;
}

/** Dense elimination: true when v is independent of the rows (and then adds it). */
bool InsertDense(std::vector<std::vector<unsigned char>>& rows, std::vector<int>& pivots,
  std::vector<unsigned char> v)
{
  for (size_t r = 0; r < rows.size(); ++r)
  {
    if (v[pivots[r]])
    {
      for (size_t k = 0; k < v.size(); ++k)
      {
        v[k] ^= rows[r][k];
      }
    }
  }
  const auto it = std::find(v.begin(), v.end(), 1);
  if (it == v.end())
  {
    return false;
  }
  pivots.push_back(static_cast<int>(it - v.begin()));
  rows.push_back(std::move(v));
  return true;
}

Oracle BruteForce(const SurfaceMesh& m, const std::vector<double>& cost)
{
  Oracle out;
  out.Lengths.resize(m.Components.size());
  const auto cochains = CrossingCochains(m);
  std::vector<std::vector<std::pair<Id, Id>>> adj(m.NumberOfPoints); // (neighbour, edge)
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    adj[m.EdgeVertices[e][0]].push_back({ m.EdgeVertices[e][1], e });
    adj[m.EdgeVertices[e][1]].push_back({ m.EdgeVertices[e][0], e });
  }
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    const size_t bits = cochains[c].size();
    if (!m.Components[c].Valid() || bits == 0)
    {
      continue;
    }
    struct Candidate
    {
      double Length;
      std::vector<unsigned char> Class;
    };
    std::vector<Candidate> all;
    for (Id x = 0; x < m.NumberOfPoints; ++x)
    {
      if (m.VertexComponent[x] != static_cast<Id>(c))
      {
        continue;
      }
      std::vector<double> dist(m.NumberOfPoints, -1.0);
      std::vector<Id> via(m.NumberOfPoints, NoId), order;
      dist[x] = 0.0;
      SettleByDistance(m.NumberOfPoints, x,
        [&](double d, Id v, const std::vector<unsigned char>& done, const auto& push)
        {
          order.push_back(v);
          for (const auto& [u, e] : adj[v])
          {
            if (!done[u] && (dist[u] < 0.0 || d + cost[e] < dist[u]))
            {
              dist[u] = d + cost[e];
              via[u] = e;
              push(dist[u], u);
            }
          }
        });
      // Parities of the tree path x -> v with every cochain, parents first.
      std::vector<std::vector<unsigned char>> prefix(m.NumberOfPoints);
      for (Id v : order)
      {
        prefix[v].assign(bits, 0);
        if (via[v] != NoId)
        {
          const Id p =
            m.EdgeVertices[via[v]][0] == v ? m.EdgeVertices[via[v]][1] : m.EdgeVertices[via[v]][0];
          for (size_t j = 0; j < bits; ++j)
          {
            prefix[v][j] = prefix[p][j] ^ cochains[c][j][via[v]];
          }
        }
      }
      for (Id e = 0; e < m.NumberOfEdges(); ++e)
      {
        const Id a = m.EdgeVertices[e][0], b = m.EdgeVertices[e][1];
        if (m.VertexComponent[a] != static_cast<Id>(c) || via[a] == e || via[b] == e)
        {
          continue;
        }
        Candidate cand{ dist[a] + dist[b] + cost[e], std::vector<unsigned char>(bits) };
        for (size_t j = 0; j < bits; ++j)
        {
          cand.Class[j] = prefix[a][j] ^ prefix[b][j] ^ cochains[c][j][e];
        }
        if (std::find(cand.Class.begin(), cand.Class.end(), 1) != cand.Class.end())
        {
          all.push_back(std::move(cand));
        }
      }
    }
    std::sort(all.begin(), all.end(),
      [](const Candidate& p, const Candidate& q) { return p.Length < q.Length; });
    std::vector<std::vector<unsigned char>> rows;
    std::vector<int> pivots;
    for (const Candidate& cand : all)
    {
      if (rows.size() < bits && InsertDense(rows, pivots, cand.Class))
      {
        out.Lengths[c].push_back(cand.Length);
      }
    }
  }
  return out;
}

bool Near(double a, double b)
{
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

double WalkCostOf(const Cycle& c, const std::vector<double>& cost)
{
  double s = 0.0;
  for (Id e : c.Edges)
  {
    s += cost[e];
  }
  return s;
}

/** Per component: sorted weighted lengths of the result. */
std::vector<std::vector<double>> ResultLengths(const SurfaceMesh& m, const ShortestBasisResult& r)
{
  std::vector<std::vector<double>> out(m.Components.size());
  for (size_t i = 0; i < r.Cycles.size(); ++i)
  {
    out[r.Cycles[i].Component].push_back(r.WeightedLength[i]);
  }
  for (auto& v : out)
  {
    std::sort(v.begin(), v.end());
  }
  return out;
}

void CheckInvariants(Checker& check, const SurfaceMesh& m, const ShortestBasisResult& r,
  const std::vector<double>& cost, const std::string& name)
{
  CycleSet set;
  set.Cycles = r.Cycles;
  CheckCycleSet(check, m, set, name);
  bool costs = r.WeightedLength.size() == r.Cycles.size() && r.Roots.size() == r.Cycles.size();
  for (size_t i = 0; costs && i < r.Cycles.size(); ++i)
  {
    costs = Near(r.WeightedLength[i], WalkCostOf(r.Cycles[i], cost)) &&
      Near(r.Cycles[i].Length, WalkLength(m, r.Cycles[i]));
  }
  check(costs, name + ": WeightedLength and Length are those of the walks");
}

bool SameCycles(const ShortestBasisResult& a, const ShortestBasisResult& b)
{
  if (a.Cycles.size() != b.Cycles.size())
  {
    return false;
  }
  for (size_t i = 0; i < a.Cycles.size(); ++i)
  {
    if (a.Cycles[i].Vertices != b.Cycles[i].Vertices || a.Cycles[i].Edges != b.Cycles[i].Edges)
    {
      return false;
    }
  }
  return a.BasisBound == b.BasisBound && a.BasisOptimal == b.BasisOptimal;
}

/** For hooks with different partitions: chunks of 1 in reverse order, and two threads. */
void ReverseSingles(Id n, const std::function<void(Id, Id)>& body)
{
  for (Id i = n; i-- > 0;)
  {
    body(i, i + 1);
  }
}

void TwoThreads(Id n, const std::function<void(Id, Id)>& body)
{
  std::thread t([&] { body(n / 2, n); });
  body(0, n / 2);
  t.join();
}

/** Totals of the paper's method in the basis metric: every tree, tightened or not. */
void CheckBeatsTreeCotree(Checker& check, const SurfaceMesh& m, const std::vector<double>& weights,
  const std::vector<double>& cost, double exact, const std::string& name)
{
  for (TreeKind tree : AllTreeKinds)
  {
    for (bool tighten : { false, true })
    {
      FundamentalCycleOptions o;
      o.Tree = tree;
      o.Length = weights.empty() ? CycleLength::Geometric : CycleLength::Weighted;
      o.Tighten = tighten;
      const CycleSet set = ComputeFundamentalCycles(m, weights, o);
      double total = 0.0;
      for (const Cycle& c : set.Cycles)
      {
        total += WalkCostOf(c, cost);
      }
      check(exact <= total + 1e-9 * std::max(1.0, total),
        name + ": exact total <= tree-cotree total (tree " +
          std::to_string(static_cast<int>(tree)) + (tighten ? ", tightened)" : ")"));
    }
  }
}

struct Metric
{
  std::string Name;
  std::vector<double> Weights; ///< for ComputeShortestBasis (empty: Euclidean)
  std::vector<double> Costs;   ///< the basis metric
  bool DirectCosts = false;    ///< run ComputeShortestBasisWithCosts
};

std::vector<Metric> Metrics(const SurfaceMesh& m, unsigned seed)
{
  std::vector<Metric> metrics;
  const BasisMetric euclid = ComputeBasisMetric(m, {}, 0.1);
  metrics.push_back({ "euclidean", {}, euclid.Cost, false });
  std::mt19937 rng(seed);
  std::vector<double> w(m.NumberOfEdges());
  for (double& x : w)
  {
    x = static_cast<double>(rng() % 4);
  }
  ShortestBasisOptions defaults;
  metrics.push_back(
    { "weighted", w, ComputeBasisMetric(m, w, defaults.WeightEpsilon).Cost, false });
  std::vector<double> integer(m.NumberOfEdges());
  for (double& x : integer)
  {
    x = static_cast<double>(1 + rng() % 3);
  }
  metrics.push_back({ "integer costs", {}, integer, true });
  return metrics;
}

ShortestBasisResult Run(const SurfaceMesh& m, const Metric& metric, const ShortestBasisOptions& o)
{
  return metric.DirectCosts ? ComputeShortestBasisWithCosts(m, metric.Costs, o)
                            : ComputeShortestBasis(m, metric.Weights, o);
}

void CheckMesh(Checker& check, const std::string& meshName, const PolygonSoup& soup, unsigned seed)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  for (const Metric& metric : Metrics(m, seed))
  {
    const std::string name = meshName + " " + metric.Name;
    const Oracle oracle = BruteForce(m, metric.Costs);
    ShortestBasisResult reference;
    for (ShortestBasisRoots roots :
      { ShortestBasisRoots::BasisCycles, ShortestBasisRoots::LoopCutGraph,
        ShortestBasisRoots::TreeCotreeCutGraph, ShortestBasisRoots::CentralLoopCutGraph })
    {
      const std::string tag = name + " roots " + std::to_string(static_cast<int>(roots));
      ShortestBasisOptions o;
      o.Roots = roots;
      o.Tolerance = 0.0;
      const ShortestBasisResult r = Run(m, metric, o);
      check(r.Error.empty(), tag + ": no error (" + r.Error + ")");
      check(r.BasisOptimal && r.BasisBound == 1.0, tag + ": proven optimal");
      const auto lengths = ResultLengths(m, r);
      bool same = true;
      for (size_t c = 0; c < m.Components.size(); ++c)
      {
        same = same && lengths[c].size() == oracle.Lengths[c].size();
        for (size_t k = 0; same && k < lengths[c].size(); ++k)
        {
          same = Near(lengths[c][k], oracle.Lengths[c][k]);
        }
      }
      check(same, tag + ": sorted lengths equal the brute-force oracle's");
      CheckInvariants(check, m, r, metric.Costs, tag);
      if (roots == ShortestBasisRoots::BasisCycles)
      {
        reference = r;
      }
    }
    double exact = 0.0;
    for (double x : reference.WeightedLength)
    {
      exact += x;
    }
    if (!metric.DirectCosts)
    {
      CheckBeatsTreeCotree(check, m, metric.Weights, metric.Costs, exact, name);
    }
    // Any partition of the For hook: identical cycles, exact and certified.
    for (double tol : { 0.0, 0.1 })
    {
      ShortestBasisOptions o;
      o.Tolerance = tol;
      const ShortestBasisResult serial = Run(m, metric, o);
      o.For = ReverseSingles;
      const ShortestBasisResult reversed = Run(m, metric, o);
      o.For = TwoThreads;
      const ShortestBasisResult threads = Run(m, metric, o);
      check(SameCycles(serial, reversed) && SameCycles(serial, threads),
        name + ": identical for every partition of For, tolerance " + std::to_string(tol));
    }
    // Certified runs: exact <= total <= bound x exact, bound <= 1 + 2 eps.
    for (double tol : { 0.02, 0.25, 1.0 })
    {
      for (ShortestBasisRoots roots : { ShortestBasisRoots::BasisCycles,
             ShortestBasisRoots::LoopCutGraph, ShortestBasisRoots::CentralLoopCutGraph })
      {
        ShortestBasisOptions o;
        o.Tolerance = tol;
        o.Roots = roots;
        const ShortestBasisResult r = Run(m, metric, o);
        double total = 0.0;
        for (double x : r.WeightedLength)
        {
          total += x;
        }
        const std::string tag = name + " tolerance " + std::to_string(tol) + " roots " +
          std::to_string(static_cast<int>(roots));
        check(total >= exact - 1e-9 * std::max(1.0, exact), tag + ": not below exact");
        check(total <= r.BasisBound * exact * (1 + 1e-9) + 1e-12, tag + ": within its bound");
        check(r.BasisBound <= 1.0 + 2.0 * tol + 1e-9, tag + ": bound <= 1 + 2 eps");
        CheckInvariants(check, m, r, metric.Costs, tag);
      }
    }
  }
}

/** The stream of SigmaSearch from every vertex: its greedy has the oracle's lengths. */
void CheckCandidateStream(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(GenusPlate(2, true, 3));
  const std::vector<double> cost = ComputeBasisMetric(m, {}, 0.1).Cost;
  const ShortestBasisSeed seed = BuildShortestBasisSeed(m, cost);
  const SigmaSearch search(m, cost, seed.Annotation);
  std::vector<Id> all(m.NumberOfPoints);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    all[v] = v;
  }
  const Oracle oracle = BruteForce(m, cost);
  for (bool reduce : { false, true })
  {
    const SigmaCandidates stream = search.Collect(all, 1e30, reduce, nullptr);
    ClassElimination elim(stream.Bits);
    std::vector<double> greedy;
    bool sorted = true, walks = true;
    for (size_t i = 0; i < stream.Items.size(); ++i)
    {
      sorted = sorted && (i == 0 || !(stream.Items[i] < stream.Items[i - 1]));
      if (elim.Insert(stream.Class(i)))
      {
        greedy.push_back(stream.Items[i].Length);
        const Cycle w = search.Walk(stream.Items[i].Root, stream.Items[i].Edge);
        walks = walks && IsClosedWalk(m, w) &&
          WalkClass(m, seed.Annotation, w) ==
            std::vector<Word>(stream.Class(i), stream.Class(i) + stream.Words) &&
          search.WalkCost(w) <= stream.Items[i].Length * (1 + 1e-12);
      }
    }
    bool same = greedy.size() == oracle.Lengths[0].size();
    for (size_t k = 0; same && k < greedy.size(); ++k)
    {
      same = Near(greedy[k], oracle.Lengths[0][k]);
    }
    check(sorted, "candidate stream is sorted");
    check(same,
      std::string("greedy over the candidate stream equals the oracle, reduce ") +
        (reduce ? "on" : "off"));
    check(walks, "Walk(root, edge) is a closed walk of the candidate's class, not longer");
  }
}

/** The same searches, sample by sample, whether the adjacency was built serially or through
 * a ParallelFor with other partitions (the arcs of each vertex are its rotation either way):
 * the candidate streams from every vertex, walks and nets of every test mesh (bounded and
 * multi-component ones among them). */
void CheckParallelAdjacency(Checker& check)
{
  for (const TestMesh& t : ValidTestMeshes())
  {
    const SurfaceMesh m = BuildSurfaceMesh(t.Soup);
    const std::vector<double> cost = ComputeBasisMetric(m, {}, 0.1).Cost;
    const ShortestBasisSeed seed = BuildShortestBasisSeed(m, cost);
    const SigmaSearch serial(m, cost, seed.Annotation);
    bool same = true;
    for (const ParallelFor& pfor : { ParallelFor(ReverseSingles), ParallelFor(TwoThreads) })
    {
      const SigmaSearch built(m, cost, seed.Annotation, pfor);
      for (Id c = 0; c < static_cast<Id>(m.Components.size()); ++c)
      {
        std::vector<Id> roots;
        for (Id v = 0; v < m.NumberOfPoints; ++v)
        {
          if (m.VertexComponent[v] == c)
          {
            roots.push_back(v);
          }
        }
        if (roots.empty() || !m.Components[c].Valid())
        {
          continue;
        }
        const SigmaCandidates a = serial.Collect(roots, 1e30, false, nullptr);
        const SigmaCandidates b = built.Collect(roots, 1e30, false, nullptr);
        same = same && a.Classes == b.Classes && a.Items.size() == b.Items.size();
        for (size_t i = 0; same && i < a.Items.size(); ++i)
        {
          same = !(a.Items[i] < b.Items[i]) && !(b.Items[i] < a.Items[i]);
        }
        for (size_t i = 0; same && i < a.Items.size(); i += 1 + a.Items.size() / 16)
        {
          const Cycle x = serial.Walk(a.Items[i].Root, a.Items[i].Edge);
          const Cycle y = built.Walk(a.Items[i].Root, a.Items[i].Edge);
          same = x.Vertices == y.Vertices && x.Edges == y.Edges;
        }
        same = same && serial.Net(c, 0.5) == built.Net(c, 0.5);
      }
    }
    check(
      same, t.Name + ": searches are the same with the adjacency built serially or in parallel");
  }
}

/**
 * The early stop of a reducing search (SigmaSearch.h: it ends once the root's greedy has
 * rank 2g) against the greedy run here over the same root's whole candidate list (a search
 * that does not reduce never stops early): the same candidates, classes and walks, from
 * every vertex, under the Euclidean and a random metric, with an unbounded cap (every
 * search reaches rank 2g) and a cap near the basis' longest cycle (some do); and it does
 * stop early, or it would test nothing.
 */
void CheckEarlyStop(Checker& check)
{
  std::vector<TestMesh> meshes = ValidTestMeshes();
  MeshRequest request;
  request.Faces = 1500;
  meshes.push_back(
    { "torus-bumps", MakeGeneratedMesh(*FindMeshCase("torus-bumps"), request).Soup, { 1 }, { 0 } });
  std::mt19937 random(7);
  for (const TestMesh& t : meshes)
  {
    const SurfaceMesh m = BuildSurfaceMesh(t.Soup);
    std::vector<double> weights(m.NumberOfEdges());
    for (double& w : weights)
    {
      w = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    }
    for (bool weighted : { false, true })
    {
      const std::vector<double> cost =
        ComputeBasisMetric(m, weighted ? weights : std::vector<double>(), 0.1).Cost;
      const ShortestBasisSeed seed = BuildShortestBasisSeed(m, cost);
      const SigmaSearch search(m, cost, seed.Annotation);
      const ShortestBasisResult basis = ComputeShortestBasisWithCosts(m, cost, {});
      double longest = 0.0;
      for (double l : basis.WeightedLength)
      {
        longest = std::max(longest, l);
      }
      bool same = true;
      long long reducedSettled = 0, fullSettled = 0;
      for (double cap : { 1e30, 1.25 * longest })
      {
        for (Id v = 0; v < m.NumberOfPoints; ++v)
        {
          const Id c = m.VertexComponent[v];
          if (c == NoId || !m.Components[c].Valid())
          {
            continue;
          }
          const long long s0 = search.SettledVertices();
          const std::vector<SigmaFound> reduced = search.FromRoot(v, cap, true, true);
          const long long s1 = search.SettledVertices();
          const std::vector<SigmaFound> all = search.FromRoot(v, cap, false, true);
          reducedSettled += s1 - s0;
          fullSettled += search.SettledVertices() - s1;
          const int bits = seed.Annotation.Generators[c];
          ClassElimination greedy(bits);
          std::vector<const SigmaFound*> expected;
          for (const SigmaFound& f : all)
          {
            if (greedy.Insert(f.Class.data()))
            {
              expected.push_back(&f);
            }
          }
          same = same && reduced.size() == expected.size();
          for (size_t i = 0; same && i < reduced.size(); ++i)
          {
            const SigmaFound& a = reduced[i];
            const SigmaFound& b = *expected[i];
            same = a.Candidate.Length == b.Candidate.Length &&
              a.Candidate.Edge == b.Candidate.Edge && a.Class == b.Class &&
              a.Walk.Vertices == b.Walk.Vertices && a.Walk.Edges == b.Walk.Edges;
          }
        }
      }
      const std::string name = t.Name + (weighted ? " weighted" : " euclidean");
      check(same, name + ": a reducing search that stops at rank 2g keeps the greedy of all");
      if (fullSettled > 0) // genus 0: no searches
      {
        check(reducedSettled < fullSettled, name + ": reducing searches stop early",
          static_cast<double>(reducedSettled));
      }
    }
  }
}

void CheckBadInput(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(Torus(8, 6, true));
  for (double bad : { std::nan(""), std::numeric_limits<double>::infinity(), -1.0 })
  {
    std::vector<double> w(m.NumberOfEdges(), 1.0);
    w[7] = bad;
    w[11] = bad;
    const ShortestBasisResult r = ComputeShortestBasis(m, w, ShortestBasisOptions());
    check(!r.Error.empty() && r.BadEdge == 7 && r.Error.find("edge 7 ") != std::string::npos &&
        r.Cycles.empty(),
      "bad weight " + std::to_string(bad) + " names the first offending edge: " + r.Error);
  }
  const ShortestBasisResult few =
    ComputeShortestBasis(m, std::vector<double>(3, 1.0), ShortestBasisOptions());
  check(!few.Error.empty() && few.Cycles.empty(), "wrong weight count: " + few.Error);
  std::vector<double> costs(m.NumberOfEdges(), 1.0);
  costs[4] = -2.0;
  const ShortestBasisResult neg = ComputeShortestBasisWithCosts(m, costs, ShortestBasisOptions());
  check(
    neg.BadEdge == 4 && neg.Error.find("edge 4 ") != std::string::npos, "bad cost: " + neg.Error);
  ShortestBasisOptions badTolerance;
  badTolerance.Tolerance = -0.5;
  check(!ComputeShortestBasis(m, {}, badTolerance).Error.empty(), "negative tolerance rejected");
  // An invalid component is skipped with a message, the valid one is processed.
  const SurfaceMesh mixed = BuildSurfaceMesh(Concatenate({ MoebiusBand(), Torus(8, 6, true) }));
  const ShortestBasisResult r = ComputeShortestBasis(mixed, {}, ShortestBasisOptions());
  check(r.Error.empty() && !r.Messages.empty() && r.Cycles.size() == 2,
    "Moebius band skipped with a message, torus processed");
}

/** The progress callback: values in [0, 1], 1 last; returning false aborts (no cycles). */
void CheckProgress(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(Concatenate({ Torus(12, 8, true), GenusPlate(3, true) }));
  struct Log
  {
    std::vector<double> Values;
    size_t StopAfter = 0; ///< 0: never
  };
  auto callback = [](void* data, double f)
  {
    Log* log = static_cast<Log*>(data);
    log->Values.push_back(f);
    return log->StopAfter == 0 || log->Values.size() < log->StopAfter;
  };
  Log full;
  const ShortestBasisResult r =
    ComputeShortestBasis(m, {}, ShortestBasisOptions(), callback, &full);
  bool inRange = !full.Values.empty() && full.Values.back() == 1.0;
  for (double f : full.Values)
  {
    inRange = inRange && f >= 0.0 && f <= 1.0;
  }
  check(inRange && !r.Aborted && r.Cycles.size() == 8, "progress in [0, 1], ending at 1");
  Log stop;
  stop.StopAfter = 2;
  const ShortestBasisResult a =
    ComputeShortestBasis(m, {}, ShortestBasisOptions(), callback, &stop);
  check(a.Aborted && a.Cycles.empty() && !a.BasisOptimal, "abort from the progress callback");
}

} // namespace

int main()
{
  Checker check;
  unsigned seed = 1;
  for (const TestMesh& t : ValidTestMeshes())
  {
    CheckMesh(check, t.Name, t.Soup, seed++);
  }
  CheckMesh(check, "genus4-random-diagonals", Shuffle(GenusPlate(4, true, 9), 3, true), seed++);
  // Realistic shapes of the tuning set (Testing/Meshes; the held-out set is kept for the
  // final figures), coarse so that the oracle stays quick.
  for (const char* name :
    { "pretzel2-3k", "pretzel3-3k-noise", "animal-bounded", "torus-in-sphere", "trefoil" })
  {
    MeshRequest request;
    request.Faces = 1500;
    const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase(name), request);
    check(g.Set == MeshSet::Tuning, std::string(name) + " is a tuning case");
    CheckMesh(check, name, g.Soup, seed++);
  }
  CheckCandidateStream(check);
  CheckParallelAdjacency(check);
  CheckEarlyStop(check);
  CheckBadInput(check);
  CheckProgress(check);
  return check.Result("TestShortestBasis");
}
