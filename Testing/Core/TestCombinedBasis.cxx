// SPDX-License-Identifier: BSD-3-Clause
// Unit test of CombinedBasis (issue 12, item 3): the greedy over the Euclidean and the
// curvature-aware candidates.
// - SelectIndependent against a brute force written here: on random GF(2) classes with
//   random (and tied) scores, the greedy's total score is the least of every independent
//   subset of the right size, and the same items come out whatever the input order.
// - On every valid test mesh (TestMeshes.h) and tuning shapes of Testing/Meshes: 2g closed
//   walks per component with a full-rank intersection form; the guard's promise (the set
//   returned routes no worse, in the run's field, than the Euclidean shortest basis, and is
//   at most MaxLengthRatio x as long); the greedy's total score at most that of both
//   shortest bases (both are in the pool); AngleWeight 0 gives the Euclidean shortest
//   basis's total length (the oracle: ComputeShortestBasis, exact).
// - Scored against another frame (ComputeCombinedBasisScored, the raw tensor): a valid
//   basis; the Euclidean route is the one measured here in that frame, the guard's promise
//   holds in it, and the greedy's score is at most that of the Euclidean and of both
//   line-metric shortest bases (computed here with LineEdgeWeight; all in the pool).
// - A frame of the wrong size is an error, not a crash.
#include "Alignment.h"
#include "CombinedBasis.h"
#include "CurvatureFrame.h"
#include "CycleInvariants.h"
#include "CycleTightening.h"
#include "GeneratedMeshes.h"
#include "ShortestBasis.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Rank of a set of small classes (bits <= 64) by elimination written here. */
int RankOf(std::vector<Word> rows)
{
  int rank = 0;
  for (int bit = 0; bit < 64; ++bit)
  {
    auto pivot =
      std::find_if(rows.begin() + rank, rows.end(), [bit](Word w) { return (w >> bit) & 1u; });
    if (pivot == rows.end())
    {
      continue;
    }
    std::iter_swap(rows.begin() + rank, pivot);
    for (size_t r = 0; r < rows.size(); ++r)
    {
      if (static_cast<int>(r) != rank && ((rows[r] >> bit) & 1u))
      {
        rows[r] ^= rows[rank];
      }
    }
    ++rank;
  }
  return rank;
}

void CheckGreedyOracle(Checker& check)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int bits = 1 + trial % 4;
    const int n = bits + static_cast<int>(rng() % 7);
    std::vector<ScoredCandidate> items(n);
    std::vector<Word> classes(n);
    for (int i = 0; i < n; ++i)
    {
      items[i] = { static_cast<double>(rng() % 5), static_cast<int>(rng() % 2), static_cast<Id>(i),
        static_cast<Id>(n - i) };
      classes[i] = rng() % (Word(1) << bits); // zero classes too: never independent
    }
    const std::vector<size_t> kept = SelectIndependent(items, classes, bits);
    std::vector<Word> keptClasses;
    double keptScore = 0.0;
    for (size_t k : kept)
    {
      keptClasses.push_back(classes[k]);
      keptScore += items[k].Score;
    }
    const int fullRank = RankOf(classes);
    check(static_cast<int>(kept.size()) == fullRank && RankOf(keptClasses) == fullRank,
      "greedy keeps an independent set of the pool's rank");
    // Brute force: the least total score over all independent subsets of that size.
    double best = 1e300;
    for (unsigned mask = 0; mask < (1u << n); ++mask)
    {
      if (__builtin_popcount(mask) != fullRank)
      {
        continue;
      }
      std::vector<Word> rows;
      double score = 0.0;
      for (int i = 0; i < n; ++i)
      {
        if (mask & (1u << i))
        {
          rows.push_back(classes[i]);
          score += items[i].Score;
        }
      }
      if (RankOf(rows) == fullRank)
      {
        best = std::min(best, score);
      }
    }
    check(keptScore == best, "greedy total score is the brute-force least", keptScore - best);
    // Input order does not matter (ties broken by source, root, edge).
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i)
    {
      perm[i] = n - 1 - i;
    }
    std::vector<ScoredCandidate> items2(n);
    std::vector<Word> classes2(n);
    for (int i = 0; i < n; ++i)
    {
      items2[i] = items[perm[i]];
      classes2[i] = classes[perm[i]];
    }
    std::vector<size_t> kept2 = SelectIndependent(items2, classes2, bits);
    for (size_t& k : kept2)
    {
      k = static_cast<size_t>(perm[k]);
    }
    check(kept2 == kept, "greedy independent of the input order");
  }
}

std::vector<double> NearerWeights(const SurfaceMesh& m, const CurvatureField& frame)
{
  std::vector<double> w(m.NumberOfEdges());
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    w[e] = NearerEdgeWeight(m.Points, frame, m.EdgeVertices[e][0], m.EdgeVertices[e][1]);
  }
  return w;
}

double TotalScore(const SurfaceMesh& m, const CurvatureField& frame,
  const std::vector<Cycle>& cycles, Id component, double angleWeight)
{
  double total = 0.0;
  for (const Cycle& c : cycles)
  {
    if (c.Component != component)
    {
      continue;
    }
    const CycleAlignment a = MeasureAlignment(m.Points, frame, { c.Vertices });
    const double angle = a.Route.Weight > 0.0 ? a.Route.Angle : 22.5;
    total += WalkLength(m, c) * (1.0 + angleWeight * angle / 22.5);
  }
  return total;
}

/** The shortest basis (exact) in the min- or max-line metric, computed here. */
ShortestBasisResult LineBasis(const SurfaceMesh& m, const CurvatureField& frame, bool maxLine)
{
  std::vector<double> w(m.NumberOfEdges());
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    w[e] = LineEdgeWeight(m.Points, frame, m.EdgeVertices[e][0], m.EdgeVertices[e][1], maxLine);
  }
  ShortestBasisOptions exact;
  exact.Tolerance = 0.0;
  return ComputeShortestBasis(m, w, exact);
}

void CheckScored(Checker& check, const std::string& name, const PolygonSoup& soup,
  const SurfaceMesh& m, const CurvatureField& frame, const std::vector<double>& w,
  const CombinedBasisOptions& o, const ShortestBasisResult& euclid)
{
  CurvatureFrameOptions rawOptions;
  rawOptions.SmoothingIterations = 0;
  const CurvatureField raw = ComputeCurvatureFrame(soup, rawOptions);
  const CombinedBasisResult r = ComputeCombinedBasisScored(m, frame, raw, w, o);
  check(r.Error.empty(), name + " scored: no error (" + r.Error + ")");
  CycleSet set;
  set.Cycles = r.Cycles;
  CheckCycleSet(check, m, set, name + " scored");
  const ShortestBasisResult lines[2] = { LineBasis(m, frame, false), LineBasis(m, frame, true) };
  for (const CombinedBasisComponent& c : r.Components)
  {
    const std::string where = name + " scored component " + std::to_string(c.Component);
    std::vector<std::vector<Id>> walks;
    for (const Cycle& cy : euclid.Cycles)
    {
      if (cy.Component == c.Component)
      {
        walks.push_back(cy.Vertices);
      }
    }
    const CycleAlignment e = MeasureAlignment(m.Points, raw, walks);
    check(!(e.Route.Weight > 0.0) || std::abs(c.Route[2] - e.Route.Angle) < 1e-9,
      where + ": Euclidean route in the scoring frame", c.Route[2] - e.Route.Angle);
    const int s = static_cast<int>(c.Choice);
    check(!std::isfinite(c.Route[2]) || c.Route[s] <= c.Route[2],
      where + ": routes no worse than the Euclidean basis", c.Route[s] - c.Route[2]);
    if (c.Choice == CombinedChoice::Combined)
    {
      const double mine = TotalScore(m, raw, r.Cycles, c.Component, o.AngleWeight);
      for (const ShortestBasisResult& line : lines)
      {
        const double other = TotalScore(m, raw, line.Cycles, c.Component, o.AngleWeight);
        check(mine <= other * (1 + 1e-9), where + ": greedy score <= a line basis's", mine / other);
      }
      const double e2 = TotalScore(m, raw, euclid.Cycles, c.Component, o.AngleWeight);
      check(mine <= e2 * (1 + 1e-9), where + ": greedy score <= Euclidean basis's", mine / e2);
    }
  }
}

void CheckMesh(Checker& check, const std::string& name, const PolygonSoup& soup)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  const CurvatureField frame = ComputeCurvatureFrame(soup, CurvatureFrameOptions());
  const std::vector<double> w = NearerWeights(m, frame);
  CombinedBasisOptions o;
  o.Shortest.Tolerance = 0.0;
  const CombinedBasisResult r = ComputeCombinedBasis(m, frame, w, o);
  check(r.Error.empty(), name + ": no error (" + r.Error + ")");
  CycleSet set;
  set.Cycles = r.Cycles;
  CheckCycleSet(check, m, set, name + " combined");
  check(r.Source.size() == r.Cycles.size() && r.Score.size() == r.Cycles.size() &&
      r.RouteAngle.size() == r.Cycles.size(),
    name + ": per-cycle arrays");

  size_t withGenus = 0;
  for (const ComponentInfo& ci : m.Components)
  {
    withGenus += ci.Valid() && ci.Genus > 0 ? 1 : 0;
  }
  check(r.Components.size() == withGenus, name + ": one report per component with genus");
  std::printf(
    "%s: %zu components, %zu cycles, choices", name.c_str(), r.Components.size(), r.Cycles.size());
  for (const CombinedBasisComponent& c : r.Components)
  {
    std::printf(" %d", static_cast<int>(c.Choice));
  }
  std::printf("\n");
  ShortestBasisOptions exact;
  exact.Tolerance = 0.0;
  const ShortestBasisResult euclid = ComputeShortestBasis(m, {}, exact);
  const ShortestBasisResult curved = ComputeShortestBasis(m, w, exact);
  for (const CombinedBasisComponent& c : r.Components)
  {
    const std::string where = name + " component " + std::to_string(c.Component);
    const int s = static_cast<int>(c.Choice);
    check(c.Length[s] <= o.MaxLengthRatio * c.Length[2] * (1 + 1e-12),
      where + ": within the length bound", c.Length[s] / c.Length[2]);
    check(!std::isfinite(c.Route[2]) || c.Route[s] <= c.Route[2],
      where + ": routes no worse than the Euclidean basis", c.Route[s] - c.Route[2]);
    // The greedy's set has the least score of the pool, which holds both bases.
    // The greedy's set is returned only when chosen; its score bound is checked then.
    if (c.Choice == CombinedChoice::Combined)
    {
      const double mine = TotalScore(m, frame, r.Cycles, c.Component, o.AngleWeight);
      const double e = TotalScore(m, frame, euclid.Cycles, c.Component, o.AngleWeight);
      const double k = TotalScore(m, frame, curved.Cycles, c.Component, o.AngleWeight);
      check(mine <= std::min(e, k) * (1 + 1e-9), where + ": greedy score <= both bases'",
        mine / std::min(e, k));
    }
    // Lengths reported match the oracle's Euclidean basis.
    double euclidLength = 0.0;
    for (const Cycle& cy : euclid.Cycles)
    {
      euclidLength += cy.Component == c.Component ? WalkLength(m, cy) : 0.0;
    }
    check(std::abs(c.Length[2] - euclidLength) <= 1e-9 * euclidLength,
      where + ": Euclidean length as the oracle's");
  }

  // With the curvature-metric basis handed in (as the chain does): the same result.
  const CombinedBasisResult given =
    ComputeCombinedBasis(m, frame, w, o, ComputeShortestBasis(m, w, o.Shortest));
  bool same = given.Error == r.Error && given.Cycles.size() == r.Cycles.size() &&
    given.Source == r.Source && given.Score == r.Score &&
    given.WeightedLength == r.WeightedLength && given.Components.size() == r.Components.size();
  for (size_t i = 0; same && i < r.Cycles.size(); ++i)
  {
    same = given.Cycles[i].Vertices == r.Cycles[i].Vertices &&
      given.Cycles[i].Edges == r.Cycles[i].Edges;
  }
  for (size_t i = 0; same && i < r.Components.size(); ++i)
  {
    same = given.Components[i].Choice == r.Components[i].Choice &&
      given.Components[i].Candidates == r.Components[i].Candidates;
  }
  check(same, name + ": a given curvature basis changes nothing");

  // Scored against another frame (the raw tensor, as the chain scores with
  // ScoringPasses): a valid basis; the guard's promise and the greedy's least score hold in
  // that frame, against the oracle's Euclidean and line-metric bases too (all in the pool).
  CheckScored(check, name, soup, m, frame, w, o, euclid);

  // The exchange keeps a valid basis within the bound and never routes worse than the
  // guard's set; the proven floor lies below every pool basis within the bound that the
  // guard saw (the three sets) and the exchanged one.
  CombinedBasisOptions ex = o;
  ex.Exchange = true;
  ex.RouteBound = true;
  const CombinedBasisResult x = ComputeCombinedBasis(m, frame, w, ex);
  CycleSet exchanged;
  exchanged.Cycles = x.Cycles;
  CheckCycleSet(check, m, exchanged, name + " exchanged");
  for (size_t i = 0; i < x.Components.size() && i < r.Components.size(); ++i)
  {
    const CombinedBasisComponent &a = x.Components[i], &b = r.Components[i];
    const std::string where = name + " component " + std::to_string(a.Component);
    const int s = static_cast<int>(a.Choice), t = static_cast<int>(b.Choice);
    check(a.Length[s] <= ex.MaxLengthRatio * a.Length[2] * (1 + 1e-12),
      where + ": exchanged set within the length bound", a.Length[s] / a.Length[2]);
    check(!std::isfinite(b.Route[t]) || a.Route[s] <= b.Route[t] + 1e-9,
      where + ": exchange routes no worse than the guard's set", a.Route[s] - b.Route[t]);
    for (int k = 0; k < 3; ++k)
    {
      const bool within = a.Length[k] <= ex.MaxLengthRatio * a.Length[2] * (1 + 1e-12);
      check(!within || !std::isfinite(a.Route[k]) || a.RouteLowerBound <= a.Route[k] + 1e-6,
        where + ": floor below set " + std::to_string(k), a.RouteLowerBound - a.Route[k]);
    }
    check(a.RouteLowerBound >= 0.0, where + ": floor non-negative", a.RouteLowerBound);
  }

  // AngleWeight 0 ranks by length alone: the Euclidean shortest basis's total (or the
  // guard's better-routed set within the bound).
  CombinedBasisOptions plain = o;
  plain.AngleWeight = 0.0;
  const CombinedBasisResult p = ComputeCombinedBasis(m, frame, w, plain);
  for (const CombinedBasisComponent& c : p.Components)
  {
    check(std::abs(c.Length[0] - c.Length[2]) <= 1e-9 * c.Length[2],
      name + ": AngleWeight 0 gives the shortest basis's length", c.Length[0] / c.Length[2]);
  }
}

void CheckBadInput(Checker& check)
{
  const std::vector<TestMesh> meshes = ValidTestMeshes();
  const SurfaceMesh m = BuildSurfaceMesh(meshes.front().Soup);
  CurvatureField frame; // empty: covers no point
  const CombinedBasisResult r = ComputeCombinedBasis(m, frame, {}, CombinedBasisOptions());
  check(!r.Error.empty() && r.Cycles.empty(), "a frame of the wrong size is an error");
  const CurvatureField good = ComputeCurvatureFrame(meshes.front().Soup, CurvatureFrameOptions());
  std::vector<double> w = NearerWeights(m, good);
  w[0] = -1.0;
  const CombinedBasisResult bad = ComputeCombinedBasis(m, good, w, CombinedBasisOptions());
  check(!bad.Error.empty() && bad.Cycles.empty() && bad.BadEdge == 0,
    "a negative weight is an error naming its edge");
}

} // namespace

int main()
{
  Checker check;
  CheckGreedyOracle(check);
  for (const TestMesh& t : ValidTestMeshes())
  {
    CheckMesh(check, t.Name, t.Soup);
  }
  // Tuning shapes only (the held-out set is for the benchmark's figures), coarse.
  for (const char* name : { "pretzel2-3k", "pretzel3-3k-noise", "animal-bounded", "trefoil" })
  {
    MeshRequest request;
    request.Faces = 1500;
    const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase(name), request);
    check(g.Set == MeshSet::Tuning, std::string(name) + " is a tuning case");
    CheckMesh(check, name, g.Soup);
  }
  CheckBadInput(check);
  return check.Result("TestCombinedBasis");
}
