// SPDX-License-Identifier: BSD-3-Clause
#include "ShortestBasis.h"

#include "Cograph.h"
#include "ContourCrossing.h"
#include "CycleTightening.h"
#include "GeneratorSelection.h"
#include "TreeLca.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>

namespace curvaturecycles
{

namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

/**
 * The order of the global greedy: length, then the least edge id of the walk, then root
 * and edge. The same cycle found from different roots then ties with itself, so a basis
 * cycle is not replaced by an identical one from another root (every replacement brings
 * new vertices to search). Any order that refines length gives the same lengths: the
 * per-root reduction in SigmaSearch only needs that.
 */
struct BasisKey
{
  SigmaCandidate Candidate;
  Id Canon = NoId;
  static BasisKey Of(const SigmaCandidate& c, const Cycle& walk)
  {
    BasisKey k{ c, NoId };
    for (Id e : walk.Edges)
    {
      k.Canon = k.Canon == NoId ? e : std::min(k.Canon, e);
    }
    return k;
  }
  bool operator<(const BasisKey& o) const
  {
    if (this->Candidate.Length != o.Candidate.Length)
    {
      return this->Candidate.Length < o.Candidate.Length;
    }
    return this->Canon != o.Canon ? this->Canon < o.Canon : this->Candidate < o.Candidate;
  }
};

/**
 * The greedy basis of every candidate offered so far (a matroid's minimum basis is unique
 * under a strict total order, so it does not depend on the order of the offers). Offer()
 * adds a candidate and drops the longest element of the circuit it closes, when that is
 * longer: the exchange step. Coefficients over the basis come from the inverse of the
 * class matrix, updated in O(2g x words) per exchange.
 */
class MinimumBasis
{
public:
  /** Seeds with classes = unit vectors (the leftover classes of the annotation). */
  MinimumBasis(std::vector<BasisKey> keys, std::vector<Cycle> walks)
    : N(static_cast<int>(keys.size()))
    , W(ClassWords(static_cast<int>(keys.size())))
    , Keys(std::move(keys))
    , Walks(std::move(walks))
    , Classes(BitMatrix::Identity(N))
    , Inverse(BitMatrix::Identity(N))
    , Coefficients(W)
  {
    this->UpdateLongest();
  }

  bool Offer(const SigmaFound& f)
  {
    const BasisKey key = BasisKey::Of(f.Candidate, f.Walk);
    if (!(key < this->Keys[this->Longest]))
    {
      return false; // not shorter than any element: it can replace none
    }
    Word* x = this->Coefficients.data();
    std::fill(x, x + this->W, Word(0));
    for (int k = 0; k < this->W; ++k)
    {
      for (Word bits = f.Class[k]; bits; bits &= bits - 1)
      {
        XorWords(x, this->Inverse.Row(64 * k + __builtin_ctzll(bits)), this->W);
      }
    }
    int drop = -1;
    for (int k = 0; k < this->W; ++k)
    {
      for (Word bits = x[k]; bits; bits &= bits - 1)
      {
        const int j = 64 * k + __builtin_ctzll(bits);
        drop = drop < 0 || this->Keys[drop] < this->Keys[j] ? j : drop;
      }
    }
    if (drop < 0 || !(key < this->Keys[drop]))
    {
      return false;
    }
    // y' = y + y_drop x (without its own bit) re-expresses every class over the new basis.
    FlipBit(x, drop);
    for (int k = 0; k < this->N; ++k)
    {
      if (TestBit(this->Inverse.Row(k), drop))
      {
        XorWords(this->Inverse.Row(k), x, this->W);
      }
    }
    this->Keys[drop] = key;
    std::copy(f.Class.begin(), f.Class.end(), this->Classes.Row(drop));
    this->Walks[drop] = f.Walk;
    this->UpdateLongest();
    return true;
  }

  double Bottleneck() const { return this->Keys[this->Longest].Candidate.Length; }
  double Shortest() const
  {
    double s = Infinity;
    for (const BasisKey& k : this->Keys)
    {
      s = std::min(s, k.Candidate.Length);
    }
    return s;
  }
  /** Sum of the lengths over their number: the scale of the certified covering radius. */
  double Mean() const
  {
    double sum = 0.0;
    for (const BasisKey& k : this->Keys)
    {
      sum += k.Candidate.Length;
    }
    return sum / this->N;
  }
  int Size() const { return this->N; }
  const BasisKey& Key(int i) const { return this->Keys[i]; }
  const Cycle& Walk(int i) const { return this->Walks[i]; }
  const BitMatrix& ClassMatrix() const { return this->Classes; }

private:
  void UpdateLongest()
  {
    this->Longest = 0;
    for (int i = 1; i < this->N; ++i)
    {
      this->Longest = this->Keys[this->Longest] < this->Keys[i] ? i : this->Longest;
    }
  }
  int N, W;
  std::vector<BasisKey> Keys;
  std::vector<Cycle> Walks;
  BitMatrix Classes;
  BitMatrix Inverse; ///< row k: coefficients of the unit class e_k over the basis
  std::vector<Word> Coefficients;
  int Longest = 0;
};

/**
 * The covering radius that certifies 1 + 2 eps for a basis of mean length m: rho = eps m /
 * (1 + 2 eps). The k-th greedy cycle is at most 2 rho above the k-th optimal one, so over the
 * N cycles total <= optimum + 2 N rho = optimum + 2 eps total / (1 + 2 eps), that is total
 * <= (1 + 2 eps) optimum. The mean, not the shortest cycle: on genus1000 the shortest cycle
 * is a third of the mean, and eps x shortest was below one edge (every vertex a root).
 */
double CertifiedRadius(double eps, const MinimumBasis& basis)
{
  return eps > 0.0 ? eps * basis.Mean() / (1.0 + 2.0 * eps) : 0.0;
}

/** Bit-reversal permutation of 0..n-1: early prefixes spread over the whole list. */
std::vector<Id> SpreadOrder(Id n)
{
  int bits = 0;
  while ((Id(1) << bits) < n)
  {
    ++bits;
  }
  std::vector<Id> order;
  order.reserve(n);
  for (Id i = 0; i < (Id(1) << bits); ++i)
  {
    Id r = 0;
    for (int b = 0; b < bits; ++b)
    {
      r |= ((i >> b) & 1) << (bits - 1 - b);
    }
    if (r < n)
    {
      order.push_back(r);
    }
  }
  return order;
}

/** The work and the state of one component. */
class ComponentSolver
{
public:
  ComponentSolver(const SigmaSearch& search, const ShortestBasisOptions& options, Id component,
    MinimumBasis basis, std::vector<double>& searched, const std::function<bool()>& keepGoing)
    : Basis(std::move(basis))
    , Search(search)
    , Options(options)
    , Searched(searched)
    , KeepGoing(keepGoing)
  {
    this->Report.Component = component;
  }

  /** Searches the roots (radius capped at U / 2 when the batch starts), in batches of 1,
   * 2, 4, .. 64 roots: a fixed schedule, so the result never depends on the threads. */
  bool Process(const std::vector<Id>& roots, const std::vector<double>& radius);

  MinimumBasis Basis;
  ShortestBasisComponent Report;
  Id Changes = 0; ///< offers that improved the basis
  const SigmaSearch& Search;
  const ShortestBasisOptions& Options;
  std::vector<double>& Searched; ///< per vertex: the radius it was searched to (-1: never)

private:
  const std::function<bool()>& KeepGoing;
};

bool ComponentSolver::Process(const std::vector<Id>& roots, const std::vector<double>& radius)
{
  size_t next = 0, batch = 1;
  while (next < roots.size())
  {
    const double cap = 0.5 * this->Basis.Bottleneck();
    std::vector<Id> batchRoots;
    std::vector<double> limits, radii;
    for (; next < roots.size() && batchRoots.size() < batch; ++next)
    {
      const double r = std::min(radius[next], cap);
      if (this->Searched[roots[next]] < r)
      {
        batchRoots.push_back(roots[next]);
        radii.push_back(r);
        limits.push_back(2.0 * r);
      }
    }
    batch = std::min<size_t>(2 * batch, 64);
    const std::vector<std::vector<SigmaFound>> found =
      this->Search.FromRoots(batchRoots, limits, true, true, this->Options.For);
    for (size_t i = 0; i < found.size(); ++i)
    {
      for (const SigmaFound& f : found[i])
      {
        this->Changes += this->Basis.Offer(f) ? 1 : 0;
      }
      const Id root = batchRoots[i];
      this->Report.Roots += this->Searched[root] < 0.0 ? 1 : 0;
      this->Searched[root] = std::max(this->Searched[root], radii[i]);
      ++this->Report.Searches;
    }
    if (!this->KeepGoing())
    {
      return false;
    }
  }
  return true;
}

/**
 * A good basis cheaply, before any certified work: searches to radius R from a net of
 * spacing R / 2 of the whole component, R doubling from twice the seed's shortest loop
 * while R < U / 2 (starting at half or once that loop, or not sweeping, settled 5-15% more
 * vertices on genus4 and genus100, Testing/Benchmarks/README.md). Such a sweep finds every class
 * whose shortest cycle is at most R long to within R (a net argument), at a few searches per
 * vertex, where a single seed root's loops can be as long as the component (genus 100: 100 loops
 * from one corner). Only which candidates are offered first changes, not what is proven afterwards.
 */
bool SweepSeed(ComponentSolver& solver, Id c)
{
  for (double r = 2.0 * solver.Basis.Shortest(); r > 0.0 && r < 0.5 * solver.Basis.Bottleneck();
       r *= 2.0)
  {
    const std::vector<Id> net = solver.Search.Net(c, 0.5 * r);
    std::vector<Id> roots;
    for (Id k : SpreadOrder(static_cast<Id>(net.size())))
    {
      roots.push_back(net[k]);
    }
    if (!solver.Process(roots, std::vector<double>(roots.size(), r)))
    {
      return false;
    }
  }
  return true;
}

/** Per basis element i: the radius its vertices need, max { L_j : D_j uses B_i } / 2. */
std::vector<double> DualRadii(const MinimumBasis& basis, const BitMatrix& form)
{
  const int n = basis.Size();
  std::vector<double> need(n, 0.5 * basis.Bottleneck());
  BitMatrix inverse;
  if (!ClassIntersections(form, basis.ClassMatrix()).Inverse(inverse))
  {
    return need; // cannot happen for a basis; U / 2 is always enough
  }
  for (int i = 0; i < n; ++i)
  {
    double r = 0.0;
    for (int j = 0; j < n; ++j)
    {
      r = inverse.Get(i, j) ? std::max(r, basis.Key(j).Candidate.Length) : r;
    }
    need[i] = 0.5 * r;
  }
  return need;
}

/**
 * Arc distance along a closed walk from each of its vertices to the nearest vertex searched
 * to at least `need` (Infinity if none): two sweeps around the walk, twice each.
 */
std::vector<double> DistanceToSearched(const Cycle& walk, const std::vector<double>& cost,
  const std::vector<double>& searched, double need)
{
  const size_t m = walk.Vertices.size();
  std::vector<double> dist(m, Infinity);
  for (int dir : { 1, -1 })
  {
    double run = Infinity;
    for (size_t step = 0; step < 2 * m; ++step)
    {
      const size_t k = dir > 0 ? step % m : (2 * m - 1 - step) % m;
      if (searched[walk.Vertices[k]] >= need)
      {
        run = 0.0;
      }
      dist[k] = std::min(dist[k], run);
      // the edge to the next vertex of the sweep
      const size_t edgeIndex = dir > 0 ? k : (k + m - 1) % m;
      run += cost[walk.Edges[edgeIndex]];
    }
  }
  return dist;
}

/** Roots on one basis walk so that every vertex lies within rho (along the walk) of a
 * vertex searched to `need`: a greedy cover, walking once around. */
std::vector<Id> WalkNet(const Cycle& walk, const std::vector<double>& cost,
  const std::vector<double>& searched, double need, double rho)
{
  const std::vector<double> dist = DistanceToSearched(walk, cost, searched, need);
  const size_t m = walk.Vertices.size();
  size_t start = 0;
  while (start < m && dist[start] > rho)
  {
    ++start;
  }
  start = start == m ? 0 : start;
  std::vector<Id> roots;
  double coveredUntil = -Infinity, pos = 0.0;
  std::vector<double> at(m + 1, 0.0); // arc position of the k-th vertex of the sweep
  for (size_t s = 0; s < m; ++s)
  {
    at[s + 1] = at[s] + cost[walk.Edges[(start + s) % m]];
  }
  for (size_t s = 0; s < m; ++s)
  {
    pos = at[s];
    if (dist[(start + s) % m] <= rho || pos <= coveredUntil)
    {
      continue;
    }
    size_t t = s; // the farthest vertex ahead still within rho of s
    while (t + 1 < m && at[t + 1] - pos <= rho)
    {
      ++t;
    }
    roots.push_back(walk.Vertices[(start + t) % m]);
    coveredUntil = at[t] + rho;
  }
  return roots;
}

/** Roots of all basis walks, each with the radius of its walk (the maximum over walks),
 * interleaved over the walks so that the first batches touch every cycle. */
void BasisJobs(const ComponentSolver& solver, const std::vector<double>& need, double rho,
  std::vector<Id>& roots, std::vector<double>& radius)
{
  const int n = solver.Basis.Size();
  std::vector<std::vector<Id>> perWalk(n);
  size_t longest = 0;
  for (int i = 0; i < n; ++i)
  {
    std::vector<Id> net =
      WalkNet(solver.Basis.Walk(i), solver.Search.Cost(), solver.Searched, need[i], rho);
    for (Id k : SpreadOrder(static_cast<Id>(net.size())))
    {
      perWalk[i].push_back(net[k]);
    }
    longest = std::max(longest, perWalk[i].size());
  }
  std::vector<double> best(solver.Searched.size(), -1.0);
  std::vector<Id> order;
  for (size_t k = 0; k < longest; ++k)
  {
    for (int i = 0; i < n; ++i)
    {
      if (k < perWalk[i].size())
      {
        const Id v = perWalk[i][k];
        order.push_back(best[v] < 0.0 ? v : NoId);
        best[v] = std::max(best[v], need[i]);
      }
    }
  }
  roots.clear();
  radius.clear();
  for (Id v : order)
  {
    if (v != NoId)
    {
      roots.push_back(v);
      radius.push_back(best[v]);
    }
  }
}

/** Covering radius of the final basis and whether every vertex meets its own need. */
void CertifyBasis(ComponentSolver& solver, const std::vector<double>& need)
{
  double rho = 0.0;
  Id vertices = 0;
  for (int i = 0; i < solver.Basis.Size(); ++i)
  {
    const Cycle& w = solver.Basis.Walk(i);
    vertices += static_cast<Id>(w.Vertices.size());
    for (double d : DistanceToSearched(w, solver.Search.Cost(), solver.Searched, need[i]))
    {
      rho = std::max(rho, d);
    }
  }
  solver.Report.RootSetVertices = vertices;
  solver.Report.CoveringRadius = rho;
  solver.Report.Optimal = rho == 0.0;
}

/**
 * BasisCycles: nets on the basis walks, coarse to fine (spacing s/4, s/8, ...: a good basis
 * cheaply first), then the target (every vertex when exact); a level that leaves the basis
 * unchanged, or needs no root, skips to the target. Radii from the dual basis.
 */
bool SolveOnBasis(ComponentSolver& solver, const BitMatrix& form)
{
  const double eps = solver.Options.Tolerance;
  std::vector<Id> roots;
  std::vector<double> radius;
  bool target = false;
  for (int level = 0, iteration = 0; iteration < 4096; ++iteration)
  {
    const double s = solver.Basis.Shortest();
    const double rho = CertifiedRadius(eps, solver.Basis);
    const double coarse = std::ldexp(s, -(level + 2));
    target = target || coarse <= rho || coarse < 1e-12 * s;
    const std::vector<double> need = DualRadii(solver.Basis, form);
    BasisJobs(solver, need, target ? rho : coarse, roots, radius);
    if (roots.empty())
    {
      if (target)
      {
        CertifyBasis(solver, need);
        return true;
      }
      target = true;
      continue;
    }
    const Id changes = solver.Changes;
    ++solver.Report.Passes;
    if (!solver.Process(roots, radius))
    {
      return false;
    }
    target = target || solver.Changes == changes;
    ++level;
  }
  CertifyBasis(solver, DualRadii(solver.Basis, form));
  return true;
}

/** The cut graph as a graph of its own (local ids), for the nets of certified mode. */
struct CutGraph
{
  std::vector<Id> Vertices; ///< in search order
  std::vector<Id> Start;
  std::vector<std::pair<Id, double>> Adjacent; ///< local neighbour, edge cost
};

CutGraph BuildCutGraph(const SurfaceMesh& mesh, const RootedTree& tree,
  const std::vector<Id>& generators, Id c, const std::vector<double>& cost)
{
  CutGraph g;
  const std::vector<Id> sorted = CutGraphVertices(mesh, tree, generators, c);
  std::vector<Id> local(mesh.NumberOfPoints, NoId);
  for (Id k : SpreadOrder(static_cast<Id>(sorted.size())))
  {
    local[sorted[k]] = static_cast<Id>(g.Vertices.size());
    g.Vertices.push_back(sorted[k]);
  }
  std::vector<std::vector<std::pair<Id, double>>> adj(g.Vertices.size());
  auto add = [&](Id e)
  {
    const Id a = local[mesh.EdgeVertices[e][0]], b = local[mesh.EdgeVertices[e][1]];
    if (a != NoId && b != NoId)
    {
      adj[a].push_back({ b, cost[e] });
      adj[b].push_back({ a, cost[e] });
    }
  };
  for (Id v : g.Vertices)
  {
    if (tree.ParentEdge[v] != NoId)
    {
      add(tree.ParentEdge[v]);
    }
  }
  for (Id e : generators)
  {
    add(e);
  }
  g.Start.assign(1, 0);
  for (const auto& list : adj)
  {
    g.Adjacent.insert(g.Adjacent.end(), list.begin(), list.end());
    g.Start.push_back(static_cast<Id>(g.Adjacent.size()));
  }
  return g;
}

/** Distance along the cut graph to the nearest vertex searched to `need`, then greedy new
 * centers (in search order) for every vertex farther than rho; returns the new centers. */
std::vector<Id> CutGraphNet(
  const CutGraph& g, const std::vector<double>& searched, double need, double rho, double& covering)
{
  const Id n = static_cast<Id>(g.Vertices.size());
  std::vector<double> dist(n, Infinity);
  using Item = std::pair<double, Id>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  auto grow = [&]()
  {
    while (!heap.empty())
    {
      const auto [d, v] = heap.top();
      heap.pop();
      if (d > dist[v] || d > rho)
      {
        continue;
      }
      for (Id i = g.Start[v]; i < g.Start[v + 1]; ++i)
      {
        const auto [u, w] = g.Adjacent[i];
        if (d + w < dist[u])
        {
          dist[u] = d + w;
          heap.push({ dist[u], u });
        }
      }
    }
  };
  for (Id v = 0; v < n; ++v)
  {
    if (searched[g.Vertices[v]] >= need)
    {
      dist[v] = 0.0;
      heap.push({ 0.0, v });
    }
  }
  grow();
  std::vector<Id> centers;
  covering = 0.0;
  for (Id v = 0; v < n; ++v)
  {
    if (dist[v] > rho)
    {
      centers.push_back(g.Vertices[v]);
      dist[v] = 0.0;
      heap.push({ 0.0, v });
      grow();
    }
    covering = std::max(covering, dist[v]);
  }
  return centers;
}

/** Cut graph roots: a net of the cut graph, every search to U / 2. */
bool SolveOnCutGraph(ComponentSolver& solver, const CutGraph& g)
{
  const double eps = solver.Options.Tolerance;
  solver.Report.RootSetVertices = static_cast<Id>(g.Vertices.size());
  for (int iteration = 0; iteration < 4096; ++iteration)
  {
    const double rho = CertifiedRadius(eps, solver.Basis);
    const double need = 0.5 * solver.Basis.Bottleneck();
    double covering = 0.0;
    const std::vector<Id> roots = CutGraphNet(g, solver.Searched, need, rho, covering);
    if (roots.empty())
    {
      solver.Report.CoveringRadius = covering;
      solver.Report.Optimal = covering == 0.0;
      return true;
    }
    ++solver.Report.Passes;
    if (!solver.Process(roots, std::vector<double>(roots.size(), need)))
    {
      return false;
    }
  }
  return true;
}

/** The greedy loops of the seed tree as the first basis of component c. */
MinimumBasis SeedBasis(
  const SurfaceMesh& mesh, const ShortestBasisSeed& seed, const SigmaSearch& search, Id c)
{
  std::vector<BasisKey> keys;
  std::vector<Cycle> walks;
  for (Id e : seed.Annotation.GeneratorEdges[c])
  {
    walks.push_back(TreeCycle(mesh, seed.Tree, e));
    keys.push_back(
      BasisKey::Of({ search.WalkCost(walks.back()), seed.Tree.Roots[c], e }, walks.back()));
  }
  return MinimumBasis(std::move(keys), std::move(walks));
}

/** Final cycles of a component, shortest first, tightened where not longer. */
void AppendCycles(const ComponentSolver& solver, ShortestBasisResult& result)
{
  const int n = solver.Basis.Size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](int x, int y) { return solver.Basis.Key(x) < solver.Basis.Key(y); });
  const SurfaceMesh& mesh = solver.Search.Mesh();
  std::vector<Cycle> cycles(n);
  std::vector<double> costs(n);
  std::vector<signed char> tightened(n, 0); // 1 kept, -1 rejected
  auto body = [&](Id begin, Id end)
  {
    for (Id i = begin; i < end; ++i)
    {
      Cycle c = solver.Basis.Walk(order[i]);
      c.Length = WalkLength(mesh, c);
      double cost = solver.Search.WalkCost(c);
      if (solver.Options.Tighten)
      {
        Cycle t = c;
        if (TightenCycle(mesh, t, solver.Options.WiderTightening) > 0)
        {
          const double tightCost = solver.Search.WalkCost(t);
          tightened[i] = tightCost <= cost ? 1 : -1;
          if (tightCost <= cost)
          {
            c = std::move(t);
            cost = tightCost;
          }
        }
      }
      costs[i] = cost;
      cycles[i] = std::move(c);
    }
  };
  if (solver.Options.For)
  {
    solver.Options.For(n, body);
  }
  else
  {
    body(0, n);
  }
  ShortestBasisComponent report = solver.Report;
  double lower = 0.0;
  for (int i = 0; i < n; ++i)
  {
    result.Cycles.push_back(std::move(cycles[i]));
    result.WeightedLength.push_back(costs[i]);
    result.Roots.push_back(solver.Basis.Key(order[i]).Candidate.Root);
    report.Total += costs[i];
    report.Tightened += tightened[i] > 0 ? 1 : 0;
    report.TighteningRejected += tightened[i] < 0 ? 1 : 0;
    lower += std::max(0.0, solver.Basis.Key(i).Candidate.Length - 2.0 * report.CoveringRadius);
  }
  // The k-th greedy length is at most the k-th optimal one plus 2 rho (ShortestBasis.h), so
  // the optimum is at least the sum of max(0, L_k - 2 rho); with rho <= eps x mean length /
  // (1 + 2 eps) (CertifiedRadius) this ratio is at most 1 + 2 eps.
  report.Bound =
    report.Optimal ? 1.0 : (lower > 0.0 ? std::max(1.0, report.Total / lower) : Infinity);
  result.BasisOptimal = result.BasisOptimal && report.Optimal;
  result.BasisBound = std::max(result.BasisBound, report.Bound);
  result.Components.push_back(report);
}

/** Per vertex: the cost of its tree path from the root (-1 outside the tree). */
std::vector<double> TreeCostDistance(const RootedTree& tree, const std::vector<double>& costs)
{
  std::vector<double> dist(tree.Parent.size(), -1.0);
  for (Id v : tree.Preorder)
  {
    dist[v] = tree.Parent[v] == NoId ? 0.0 : dist[tree.Parent[v]] + costs[tree.ParentEdge[v]];
  }
  return dist;
}

/** Per component: its farthest vertex from the tree's root (ties: lowest id). */
std::vector<Id> FarthestVertices(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<double>& dist)
{
  std::vector<Id> far(tree.Roots.size(), NoId);
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const Id c = mesh.VertexComponent[v];
    if (c != NoId && c < static_cast<Id>(far.size()) && tree.Roots[c] != NoId && dist[v] >= 0.0 &&
      (far[c] == NoId || dist[v] > dist[far[c]]))
    {
      far[c] = v;
    }
  }
  return far;
}

} // namespace

std::vector<Id> CentralVertices(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<double>& costs)
{
  const std::vector<Id> a = FarthestVertices(mesh, tree, TreeCostDistance(tree, costs));
  const RootedTree fromA = BuildSpanningTree(mesh, TreeKind::ShortestPath, costs, a);
  const std::vector<double> dist = TreeCostDistance(fromA, costs);
  std::vector<Id> center = FarthestVertices(mesh, fromA, dist);
  for (Id& v : center)
  {
    if (v == NoId)
    {
      continue;
    }
    const double half = 0.5 * dist[v];
    while (fromA.Parent[v] != NoId && dist[fromA.Parent[v]] >= half)
    {
      v = fromA.Parent[v];
    }
    // v is the last vertex of the path at or beyond the middle; its parent may be nearer.
    const Id p = fromA.Parent[v];
    v = p != NoId && half - dist[p] < dist[v] - half ? p : v;
  }
  return center;
}

CutGraphDecomposition BuildCutGraphDecomposition(const SurfaceMesh& mesh,
  const std::vector<double>& costs, const ShortestBasisSeed& seed, ShortestBasisRoots roots)
{
  CutGraphDecomposition cut;
  if (roots == ShortestBasisRoots::TreeCotreeCutGraph)
  {
    // The paper's decomposition: breadth-first tree, leftovers by hop length (Sec. 3.4).
    cut.Tree = BuildSpanningTree(mesh, TreeKind::BreadthFirst, {});
    cut.Generators = SelectGeneratorsByMatroid(
      BuildCograph(mesh, cut.Tree), CandidateCycleLengths(mesh, cut.Tree, false));
  }
  else if (roots == ShortestBasisRoots::LoopCutGraph)
  {
    cut.Tree = seed.Tree;
    cut.Generators = seed.Generators;
  }
  else if (roots == ShortestBasisRoots::CentralLoopCutGraph)
  {
    cut.Tree = BuildSpanningTree(
      mesh, TreeKind::ShortestPath, costs, CentralVertices(mesh, seed.Tree, costs));
    cut.Generators = SelectGeneratorsByMatroid(
      BuildCograph(mesh, cut.Tree), CandidateCycleCosts(mesh, cut.Tree, costs));
  }
  return cut;
}

std::vector<Id> CutGraphVertices(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<Id>& generators, Id c)
{
  std::vector<Id> degree(mesh.NumberOfPoints, 0);
  std::vector<std::vector<Id>> incident; // only for the cut graph's own edges
  std::vector<Id> edges;
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (mesh.VertexComponent[v] == c && tree.ParentEdge[v] != NoId)
    {
      edges.push_back(tree.ParentEdge[v]);
    }
  }
  for (Id e : generators)
  {
    if (mesh.VertexComponent[mesh.EdgeVertices[e][0]] == c)
    {
      edges.push_back(e);
    }
  }
  std::vector<Id> start(static_cast<size_t>(mesh.NumberOfPoints) + 1, 0);
  for (Id e : edges)
  {
    ++start[mesh.EdgeVertices[e][0] + 1];
    ++start[mesh.EdgeVertices[e][1] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Id> other(start.back()), fill(start.begin(), start.end() - 1);
  for (Id e : edges)
  {
    const auto [a, b] = mesh.EdgeVertices[e];
    other[fill[a]++] = b;
    other[fill[b]++] = a;
    ++degree[a];
    ++degree[b];
  }
  // Shave dangling branches: repeatedly remove vertices of degree 1.
  std::vector<Id> queue;
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (degree[v] == 1)
    {
      queue.push_back(v);
    }
  }
  for (size_t qi = 0; qi < queue.size(); ++qi)
  {
    const Id v = queue[qi];
    degree[v] = 0;
    for (Id i = start[v]; i < start[v + 1]; ++i)
    {
      if (degree[other[i]] > 0 && --degree[other[i]] == 1)
      {
        queue.push_back(other[i]);
      }
    }
  }
  std::vector<Id> vertices;
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (degree[v] > 0)
    {
      vertices.push_back(v);
    }
  }
  return vertices;
}

ShortestBasisSeed BuildShortestBasisSeed(const SurfaceMesh& mesh, const std::vector<double>& costs)
{
  ShortestBasisSeed seed;
  seed.Tree = BuildSpanningTree(mesh, TreeKind::ShortestPath, costs);
  seed.LoopLength = CandidateCycleCosts(mesh, seed.Tree, costs);
  seed.Generators = SelectGeneratorsByMatroid(BuildCograph(mesh, seed.Tree), seed.LoopLength);
  seed.Annotation = BuildHomologyAnnotation(mesh, seed.Tree, seed.Generators);
  return seed;
}

ShortestBasisResult ComputeShortestBasis(const SurfaceMesh& mesh,
  const std::vector<double>& edgeWeights, const ShortestBasisOptions& options,
  bool (*progress)(void*, double), void* progressData)
{
  const BasisMetric metric = ComputeBasisMetric(mesh, edgeWeights, options.WeightEpsilon);
  if (!metric.Error.empty())
  {
    ShortestBasisResult result;
    result.Error = metric.Error;
    result.BadEdge = metric.BadEdge;
    result.BasisOptimal = false;
    return result;
  }
  return ComputeShortestBasisWithCosts(mesh, metric.Cost, options, progress, progressData);
}

ShortestBasisResult ComputeShortestBasisWithCosts(const SurfaceMesh& mesh,
  const std::vector<double>& costs, const ShortestBasisOptions& options,
  bool (*progress)(void*, double), void* progressData)
{
  ShortestBasisResult result;
  const BasisMetric checked = CheckBasisCosts(mesh, costs);
  if (!checked.Error.empty() || !(options.Tolerance >= 0.0 && std::isfinite(options.Tolerance)))
  {
    result.Error =
      checked.Error.empty() ? "the basis tolerance must be finite and non-negative" : checked.Error;
    result.BadEdge = checked.BadEdge;
    result.BasisOptimal = false;
    return result;
  }
  for (const ComponentInfo& info : mesh.Components)
  {
    if (!info.Valid())
    {
      result.Messages.push_back("component skipped: " + info.Problem);
    }
  }
  ShortestBasisSeed seed = BuildShortestBasisSeed(mesh, costs);
  if (!seed.Annotation.Error.empty())
  {
    result.Error = seed.Annotation.Error;
    result.BasisOptimal = false;
    return result;
  }
  const SigmaSearch search(mesh, costs, seed.Annotation, options.For);
  std::vector<BitMatrix> forms;
  CutGraphDecomposition cut;
  if (options.Roots == ShortestBasisRoots::BasisCycles)
  {
    forms = GeneratorIntersectionForms(mesh, seed.Tree, seed.Annotation);
  }
  else
  {
    cut = BuildCutGraphDecomposition(mesh, costs, seed, options.Roots);
  }
  std::vector<double> searched(mesh.NumberOfPoints, -1.0);
  const Id nc = static_cast<Id>(mesh.Components.size());
  for (Id c = 0; c < nc; ++c)
  {
    if (!mesh.Components[c].Valid() || seed.Annotation.Generators[c] == 0)
    {
      continue;
    }
    std::function<bool()> keepGoing = [&]()
    { return progress == nullptr || progress(progressData, static_cast<double>(c) / nc); };
    ComponentSolver solver(
      search, options, c, SeedBasis(mesh, seed, search, c), searched, keepGoing);
    const long long settledBefore = search.SettledVertices();
    bool ok = SweepSeed(solver, c);
    solver.Report.SweepSettledVertices = search.SettledVertices() - settledBefore;
    if (ok && options.Roots == ShortestBasisRoots::BasisCycles)
    {
      ok = SolveOnBasis(solver, forms[c]);
    }
    else if (ok)
    {
      ok = SolveOnCutGraph(solver, BuildCutGraph(mesh, cut.Tree, cut.Generators, c, costs));
    }
    if (!ok)
    {
      ShortestBasisResult aborted;
      aborted.Aborted = true;
      aborted.BasisOptimal = false;
      return aborted;
    }
    AppendCycles(solver, result);
    result.Components.back().SettledVertices = search.SettledVertices() - settledBefore;
  }
  if (progress)
  {
    progress(progressData, 1.0);
  }
  result.Tree = std::move(seed.Tree);
  result.Generators = std::move(seed.Generators);
  result.LoopLength = std::move(seed.LoopLength);
  return result;
}

} // namespace curvaturecycles
