// SPDX-License-Identifier: BSD-3-Clause
#include "CyclePairing.h"

#include "CycleTightening.h"
#include "Intersection.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace curvaturecycles
{

namespace
{

/** Maximum cardinality matching of an n-node graph (Edmonds, Boost.Graph): mate or NoId. */
std::vector<Id> MaximumMatching(Id n, const std::vector<std::array<Id, 2>>& edges)
{
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  Graph graph(static_cast<std::size_t>(n));
  for (const auto& edge : edges)
  {
    boost::add_edge(static_cast<Vertex>(edge[0]), static_cast<Vertex>(edge[1]), graph);
  }
  std::vector<Vertex> mate(static_cast<std::size_t>(n));
  boost::edmonds_maximum_cardinality_matching(graph, mate.data());
  std::vector<Id> result(static_cast<std::size_t>(n), NoId);
  for (Id i = 0; i < n; ++i)
  {
    if (mate[i] != boost::graph_traits<Graph>::null_vertex())
    {
      result[i] = static_cast<Id>(mate[i]);
    }
  }
  return result;
}

bool IsPerfect(const std::vector<Id>& mate)
{
  return std::find(mate.begin(), mate.end(), NoId) == mate.end();
}

/** First entry (i, j) breaking "partners +-1, all else 0", or (NoId, NoId). */
std::array<Id, 2> FirstSymplecticViolation(
  const std::vector<int>& matrix, const std::vector<Id>& mate)
{
  const Id n = static_cast<Id>(mate.size());
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = 0; j < n; ++j)
    {
      const int value = matrix[i * n + j];
      if (j == mate[i] ? std::abs(value) != 1 : value != 0)
      {
        return { i, j };
      }
    }
  }
  return { NoId, NoId };
}

/** Perfect, partners cross +-1 and every other pair 0. */
bool IsSymplectic(const std::vector<int>& matrix, const std::vector<Id>& mate)
{
  return IsPerfect(mate) && FirstSymplecticViolation(matrix, mate)[0] == NoId;
}

/** One cycle of a pair of set 0 and one of a pair of set 1 crossing +-1. */
struct PairChoice
{
  Id Cycle0 = NoId;
  Id Cycle1 = NoId;
  double Weight = 0.0;
};

/** All choices of one cycle in each of two pairs with signed crossing +-1, lightest first. */
std::vector<PairChoice> PairChoices(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
  const std::vector<int>& cross, const std::array<Id, 2>& p, const std::array<Id, 2>& q)
{
  const std::size_t n1 = set1.Lengths.size();
  std::vector<PairChoice> list;
  for (Id a : p)
  {
    for (Id b : q)
    {
      if (std::abs(cross[a * n1 + b]) == 1)
      {
        list.push_back({ a, b, set0.Lengths[a] + set1.Lengths[b] });
      }
    }
  }
  std::stable_sort(list.begin(), list.end(),
    [](const PairChoice& x, const PairChoice& y) { return x.Weight < y.Weight; });
  return list;
}

/** The returned set when no mixed basis is accepted (Sec. 4.2: either set is valid). */
void FallBack(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
  const std::string& reason, CycleMerge& merge)
{
  const Id chosen = !set0.Pairing.Symplectic && set1.Pairing.Symplectic ? 1 : 0;
  const CycleSetCrossings& set = chosen == 0 ? set0 : set1;
  merge.Merged = false;
  merge.Reason = reason;
  merge.FallbackSet = chosen;
  merge.Verified = set.Pairing.Symplectic;
  merge.Matrix = set.Matrix;
  merge.Cycles.clear();
  merge.TotalLength = 0.0;
  for (Id i = 0; i < set.Pairing.NumberOfCycles; ++i)
  {
    merge.Cycles.push_back({ chosen, i, set.Pairing.PairId[i], set.Pairing.PairedCycleId[i] });
    merge.TotalLength += set.Lengths[i];
  }
}

} // namespace

CyclePairing PairCycles(const std::vector<int>& matrix, Id n)
{
  CyclePairing pairing;
  pairing.NumberOfCycles = n;
  std::vector<std::array<Id, 2>> unitCrossings;
  std::vector<Id> oddDegree(n, 0);
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = i + 1; j < n; ++j)
    {
      const int value = matrix[i * n + j];
      if (value % 2 != 0)
      {
        pairing.OddCrossings.push_back({ i, j });
        ++oddDegree[i];
        ++oddDegree[j];
      }
      if (std::abs(value) == 1)
      {
        unitCrossings.push_back({ i, j });
      }
    }
  }
  pairing.CanonicalSchema =
    std::all_of(oddDegree.begin(), oddDegree.end(), [](Id d) { return d == 1; });

  std::vector<Id> mate(n, NoId);
  if (pairing.CanonicalSchema)
  {
    for (const auto& edge : pairing.OddCrossings)
    {
      mate[edge[0]] = edge[1];
      mate[edge[1]] = edge[0];
    }
  }
  else
  {
    // Partners crossing exactly once are the complementary ones; any odd crossing will do
    // when those cannot pair everything (Sec. 4.1 asks only for odd crossings).
    mate = MaximumMatching(n, unitCrossings);
    if (!IsPerfect(mate))
    {
      mate = MaximumMatching(n, pairing.OddCrossings);
    }
  }

  pairing.PairId.assign(n, NoId);
  pairing.PairedCycleId = mate;
  for (Id i = 0; i < n; ++i)
  {
    if (mate[i] == NoId)
    {
      ++pairing.UnmatchedCycles;
    }
    else if (i < mate[i])
    {
      pairing.PairId[i] = pairing.PairId[mate[i]] = static_cast<Id>(pairing.Pairs.size());
      pairing.Pairs.push_back({ i, mate[i] });
    }
  }
  pairing.PerfectMatching = pairing.UnmatchedCycles == 0;
  pairing.Symplectic = IsSymplectic(matrix, mate);
  return pairing;
}

namespace
{

/** Signed crossing of two cycles of the union of the sets, (set, index) each. */
int UnionCrossing(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
  const std::vector<int>& cross, const MergedCycle& x, const MergedCycle& y)
{
  const std::size_t n0 = set0.Lengths.size();
  const std::size_t n1 = set1.Lengths.size();
  const std::size_t a = x.SourceCycle;
  const std::size_t b = y.SourceCycle;
  if (x.SourceSet == y.SourceSet)
  {
    return x.SourceSet == 0 ? set0.Matrix[a * n0 + b] : set1.Matrix[a * n1 + b];
  }
  return x.SourceSet == 0 ? cross[a * n1 + b] : -cross[b * n1 + a];
}

/** Fills merge.Cycles/Matrix/TotalLength from one choice per pair of set 0; verifies. */
bool TakeChoice(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
  const std::vector<int>& cross, const std::vector<PairChoice>& chosen, CycleMerge& merge)
{
  merge.Cycles.clear();
  merge.TotalLength = 0.0;
  for (std::size_t p = 0; p < chosen.size(); ++p)
  {
    const Id first = static_cast<Id>(merge.Cycles.size());
    const Id pair = static_cast<Id>(p);
    merge.Cycles.push_back({ 0, chosen[p].Cycle0, pair, first + 1 });
    merge.Cycles.push_back({ 1, chosen[p].Cycle1, pair, first });
    merge.TotalLength += chosen[p].Weight;
  }
  const std::size_t m = merge.Cycles.size();
  merge.Matrix.assign(m * m, 0);
  std::vector<Id> mate(m);
  for (std::size_t i = 0; i < m; ++i)
  {
    mate[i] = merge.Cycles[i].PairedCycle;
    for (std::size_t j = 0; j < m; ++j)
    {
      merge.Matrix[i * m + j] = UnionCrossing(set0, set1, cross, merge.Cycles[i], merge.Cycles[j]);
    }
  }
  return IsSymplectic(merge.Matrix, mate);
}

/**
 * Branch and bound over one B pair and one +-1 choice per A pair, keeping only choices
 * that cross 0 with everything chosen before: the lightest complete mixed basis, exact
 * unless more than nodeLimit nodes are needed (then Exhausted is false).
 */
class VerifiedChoiceSearch
{
public:
  VerifiedChoiceSearch(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
    const std::vector<int>& cross, const std::vector<std::vector<PairChoice>>& options, Id g,
    long long nodeLimit)
    : Set0(set0)
    , Set1(set1)
    , Cross(cross)
    , Options(options)
    , G(g)
    , NodeLimit(nodeLimit)
    , UsedB(g, 0)
    , Current(g)
    , LowerBound(g + 1, 0.0)
  {
    for (Id p = g; p-- > 0;)
    {
      double lightest = std::numeric_limits<double>::infinity();
      for (Id q = 0; q < g; ++q)
      {
        for (const PairChoice& c : options[p * g + q])
        {
          lightest = std::min(lightest, c.Weight);
        }
      }
      this->LowerBound[p] = this->LowerBound[p + 1] + lightest;
    }
    this->Visit(0, 0.0);
  }
  bool Found() const { return !this->Best.empty(); }
  bool Exhausted() const { return this->Nodes <= this->NodeLimit; }
  const std::vector<PairChoice>& BestChoice() const { return this->Best; }
  long long NodesVisited() const { return this->Nodes; }

private:
  bool Compatible(Id p, const PairChoice& c) const
  {
    const MergedCycle a{ 0, c.Cycle0, NoId, NoId };
    const MergedCycle b{ 1, c.Cycle1, NoId, NoId };
    for (Id k = 0; k < p; ++k)
    {
      const MergedCycle a2{ 0, this->Current[k].Cycle0, NoId, NoId };
      const MergedCycle b2{ 1, this->Current[k].Cycle1, NoId, NoId };
      for (const MergedCycle& x : { a, b })
      {
        for (const MergedCycle& y : { a2, b2 })
        {
          if (UnionCrossing(this->Set0, this->Set1, this->Cross, x, y) != 0)
          {
            return false;
          }
        }
      }
    }
    return true;
  }
  void Visit(Id p, double weight)
  {
    if (++this->Nodes > this->NodeLimit ||
      (!this->Best.empty() && weight + this->LowerBound[p] >= this->BestWeight))
    {
      return;
    }
    if (p == this->G)
    {
      this->Best = this->Current;
      this->BestWeight = weight;
      return;
    }
    for (Id q = 0; q < this->G; ++q)
    {
      if (this->UsedB[q])
      {
        continue;
      }
      for (const PairChoice& c : this->Options[p * this->G + q])
      {
        if (this->Compatible(p, c))
        {
          this->UsedB[q] = 1;
          this->Current[p] = c;
          this->Visit(p + 1, weight + c.Weight);
          this->UsedB[q] = 0;
        }
      }
    }
  }

  const CycleSetCrossings& Set0;
  const CycleSetCrossings& Set1;
  const std::vector<int>& Cross;
  const std::vector<std::vector<PairChoice>>& Options;
  const Id G;
  const long long NodeLimit;
  long long Nodes = 0;
  std::vector<unsigned char> UsedB;
  std::vector<PairChoice> Current;
  std::vector<double> LowerBound; ///< lightest possible weight of pairs p..g-1
  std::vector<PairChoice> Best;
  double BestWeight = 0.0;
};

} // namespace

CycleMerge MergeCycleSets(const CycleSetCrossings& set0, const CycleSetCrossings& set1,
  const std::vector<int>& cross, const CycleMergeOptions& options)
{
  CycleMerge merge;
  merge.Pairings = { set0.Pairing, set1.Pairing };
  const auto& pairs0 = set0.Pairing.Pairs;
  const auto& pairs1 = set1.Pairing.Pairs;
  if (!set0.Pairing.PerfectMatching || !set1.Pairing.PerfectMatching)
  {
    FallBack(set0, set1,
      std::string("set ") + (set0.Pairing.PerfectMatching ? "1" : "0") +
        " has cycles without a complementary partner, so its pairs cannot be merged",
      merge);
    return merge;
  }
  if (pairs0.size() != pairs1.size())
  {
    std::ostringstream reason;
    reason << "the sets have different numbers of pairs (" << pairs0.size() << " and "
           << pairs1.size() << "); they do not describe the same surface";
    FallBack(set0, set1, reason.str(), merge);
    return merge;
  }

  // Sec. 4.2: the bipartite graph G^P of pairs, weighted by the two cycles' lengths.
  const Id g = static_cast<Id>(pairs0.size());
  if (g == 0)
  {
    merge.Merged = merge.Verified = merge.MinimumMatchingVerified = true; // genus 0
    return merge;
  }
  std::vector<std::vector<PairChoice>> choices(static_cast<std::size_t>(g) * g);
  std::vector<double> cost(choices.size(), 0.0);
  std::vector<unsigned char> allowed(choices.size(), 0);
  for (Id p = 0; p < g; ++p)
  {
    for (Id q = 0; q < g; ++q)
    {
      std::vector<PairChoice>& list = choices[p * g + q];
      list = PairChoices(set0, set1, cross, pairs0[p], pairs1[q]);
      if (!list.empty())
      {
        allowed[p * g + q] = 1;
        cost[p * g + q] = list.front().Weight;
        merge.PairGraphEdges.push_back({ p, q });
        merge.PairGraphWeights.push_back(list.front().Weight);
      }
    }
  }
  const std::vector<Id> assignment = MinimumCostAssignment(cost, allowed, g);
  if (assignment.empty())
  {
    std::ostringstream reason;
    reason << "no perfect matching of the pairs: the bipartite pair graph has "
           << merge.PairGraphEdges.size() << " edges for " << g
           << " pairs per set, so no cycle choice crosses +-1 across the sets for every "
              "pair (as in the torus example of Sec. 4.2)";
    FallBack(set0, set1, reason.str(), merge);
    return merge;
  }
  std::vector<PairChoice> chosen(g);
  for (Id p = 0; p < g; ++p)
  {
    chosen[p] = choices[p * g + assignment[p]].front();
  }
  merge.MinimumMatchingVerified = TakeChoice(set0, set1, cross, chosen, merge);
  if (merge.MinimumMatchingVerified)
  {
    merge.Merged = merge.Verified = true;
    return merge;
  }
  // The paper's minimum weight matching is not a basis; describe why, then look for the
  // lightest choice that is.
  std::vector<Id> mate(merge.Cycles.size());
  for (std::size_t i = 0; i < mate.size(); ++i)
  {
    mate[i] = merge.Cycles[i].PairedCycle;
  }
  const auto bad = FirstSymplecticViolation(merge.Matrix, mate);
  std::ostringstream why;
  why << "the minimum weight matching of the pairs is not a complete basis: cycle "
      << merge.Cycles[bad[0]].SourceCycle << " of set " << merge.Cycles[bad[0]].SourceSet
      << " and cycle " << merge.Cycles[bad[1]].SourceCycle << " of set "
      << merge.Cycles[bad[1]].SourceSet << " cross "
      << merge.Matrix[bad[0] * merge.Cycles.size() + bad[1]]
      << (bad[1] == mate[bad[0]] ? " (partners must cross +-1)" : " (must be 0)");
  if (options.SearchVerifiedChoice)
  {
    const VerifiedChoiceSearch search(set0, set1, cross, choices, g, options.SearchNodeLimit);
    merge.SearchNodes = search.NodesVisited();
    if (search.Found() && TakeChoice(set0, set1, cross, search.BestChoice(), merge))
    {
      merge.Merged = merge.Verified = true;
      return merge;
    }
    why << (search.Exhausted() ? "; no other choice of one cycle per pair from each set is"
                                 " a complete basis either"
                               : "; the search for another choice hit its node limit");
  }
  FallBack(set0, set1, why.str(), merge);
  return merge;
}

namespace
{

/** Push-off matrix of the union of two sets: one scatter per cycle (IntersectionMatrix). */
std::vector<int> UnionIntersectionMatrix(
  const SurfaceMesh& mesh, const std::vector<Cycle>& a, const std::vector<Cycle>& b)
{
  std::vector<Cycle> both(a);
  both.insert(both.end(), b.begin(), b.end());
  return IntersectionMatrix(mesh, both);
}

/** Block [rows, rows + nr) x [cols, cols + nc) of an n x n matrix. */
std::vector<int> Block(const std::vector<int>& m, std::size_t n, std::size_t rows, std::size_t nr,
  std::size_t cols, std::size_t nc)
{
  std::vector<int> block(nr * nc);
  for (std::size_t i = 0; i < nr; ++i)
  {
    for (std::size_t j = 0; j < nc; ++j)
    {
      block[i * nc + j] = m[(rows + i) * n + cols + j];
    }
  }
  return block;
}

} // namespace

std::vector<int> CrossIntersectionMatrix(
  const SurfaceMesh& mesh, const std::vector<Cycle>& a, const std::vector<Cycle>& b)
{
  return Block(
    UnionIntersectionMatrix(mesh, a, b), a.size() + b.size(), 0, a.size(), a.size(), b.size());
}

CycleMerge MergeCycleSets(const SurfaceMesh& mesh, const std::vector<Cycle>& set0,
  const std::vector<Cycle>& set1, const CycleMergeOptions& options)
{
  const std::size_t n0 = set0.size();
  const std::size_t n1 = set1.size();
  const std::vector<int> all = UnionIntersectionMatrix(mesh, set0, set1);
  CycleSetCrossings crossings[2];
  crossings[0].Matrix = Block(all, n0 + n1, 0, n0, 0, n0);
  crossings[1].Matrix = Block(all, n0 + n1, n0, n1, n0, n1);
  const std::vector<Cycle>* sets[2] = { &set0, &set1 };
  for (int s = 0; s < 2; ++s)
  {
    for (const Cycle& cycle : *sets[s])
    {
      crossings[s].Lengths.push_back(cycle.Length);
    }
    crossings[s].Pairing =
      PairCycles(crossings[s].Matrix, static_cast<Id>(crossings[s].Lengths.size()));
  }
  return MergeCycleSets(crossings[0], crossings[1], Block(all, n0 + n1, 0, n0, n0, n1), options);
}

std::vector<Id> MinimumCostAssignment(
  const std::vector<double>& cost, const std::vector<unsigned char>& allowed, Id n)
{
  if (n == 0)
  {
    return {};
  }
  // A forbidden entry costs more than any assignment of allowed entries, so the optimum
  // uses one only when no perfect assignment of allowed entries exists.
  double largest = 0.0;
  for (std::size_t k = 0; k < cost.size(); ++k)
  {
    if (allowed[k])
    {
      largest = std::max(largest, std::abs(cost[k]));
    }
  }
  const double forbidden = 2.0 * (n + 1) * (largest + 1.0);
  auto at = [&](Id i, Id j) { return allowed[i * n + j] ? cost[i * n + j] : forbidden; };

  // Hungarian method with potentials (rows 1..n, columns 1..n, 0 is the sentinel).
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<Id> rowOfColumn(n + 1, 0), way(n + 1, 0);
  for (Id i = 1; i <= n; ++i)
  {
    rowOfColumn[0] = i;
    Id j0 = 0;
    std::vector<double> minv(n + 1, infinity);
    std::vector<unsigned char> used(n + 1, 0);
    do
    {
      used[j0] = 1;
      const Id i0 = rowOfColumn[j0];
      double delta = infinity;
      Id j1 = 0;
      for (Id j = 1; j <= n; ++j)
      {
        if (!used[j])
        {
          const double reduced = at(i0 - 1, j - 1) - u[i0] - v[j];
          if (reduced < minv[j])
          {
            minv[j] = reduced;
            way[j] = j0;
          }
          if (minv[j] < delta)
          {
            delta = minv[j];
            j1 = j;
          }
        }
      }
      for (Id j = 0; j <= n; ++j)
      {
        if (used[j])
        {
          u[rowOfColumn[j]] += delta;
          v[j] -= delta;
        }
        else
        {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (rowOfColumn[j0] != 0);
    do
    {
      const Id j1 = way[j0];
      rowOfColumn[j0] = rowOfColumn[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<Id> columnOfRow(n, NoId);
  for (Id j = 1; j <= n; ++j)
  {
    const Id i = rowOfColumn[j] - 1;
    if (!allowed[i * n + (j - 1)])
    {
      return {};
    }
    columnOfRow[i] = j - 1;
  }
  return columnOfRow;
}

long long IntegerDeterminant(const std::vector<int>& matrix, Id n)
{
  std::vector<long long> m(matrix.begin(), matrix.end());
  long long sign = 1;
  long long previous = 1;
  for (Id k = 0; k + 1 < n; ++k)
  {
    if (m[k * n + k] == 0)
    {
      Id r = k + 1;
      while (r < n && m[r * n + k] == 0)
      {
        ++r;
      }
      if (r == n)
      {
        return 0;
      }
      for (Id j = 0; j < n; ++j)
      {
        std::swap(m[k * n + j], m[r * n + j]);
      }
      sign = -sign;
    }
    for (Id i = k + 1; i < n; ++i)
    {
      for (Id j = k + 1; j < n; ++j)
      {
        // Bareiss: the division is exact.
        m[i * n + j] = (m[i * n + j] * m[k * n + k] - m[i * n + k] * m[k * n + j]) / previous;
      }
    }
    previous = m[k * n + k];
  }
  return n == 0 ? 1 : sign * m[(n - 1) * n + (n - 1)];
}

bool CycleFromVertexLoop(const SurfaceMesh& mesh, const std::vector<Id>& vertices, Cycle& cycle)
{
  cycle = Cycle();
  std::size_t n = vertices.size();
  if (n > 1 && vertices.front() == vertices.back())
  {
    --n;
  }
  if (n < 2)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    // FindEdge walks the rotation, complete on valid components only.
    const Id v = vertices[i];
    if (v < 0 || v >= mesh.NumberOfPoints || mesh.VertexComponent[v] == NoId ||
      !mesh.Components[mesh.VertexComponent[v]].Valid())
    {
      return false;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const Id e = FindEdge(mesh, vertices[i], vertices[(i + 1) % n]);
    if (e == NoId)
    {
      return false;
    }
    cycle.Vertices.push_back(vertices[i]);
    cycle.Edges.push_back(e);
  }
  cycle.Length = WalkLength(mesh, cycle);
  cycle.Component = mesh.VertexComponent[vertices[0]];
  return true;
}

} // namespace curvaturecycles
