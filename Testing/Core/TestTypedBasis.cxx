// SPDX-License-Identifier: BSD-3-Clause
// The g handle + g tunnel loops of ComputeHandleTunnelLoops (Surgery.h: the typed greedy
// over the classified sigma stream of the reference basis' vertices) against a typed-basis
// oracle written here: every simple loop sigma(x, e) from every vertex x by plain Dijkstra
// (BruteForceCandidates), shortest first, each typed, and its class mod 2 read, by plain
// linking numbers with the analytic curves (crossing counts with the cores inside and the
// meridian circles outside: no push-off, no cochain, no coordinates), kept when independent
// mod 2 of those kept and of a type still needed. On a torus, genus-2 and genus-3 plates, a
// torus inside a sphere and a trefoil tube. The oracle's greedy is optimal over its family,
// which contains the fast stream's loops, so fast >= oracle always; the test asserts
// equality. The trefoil's Seifert longitude is no sigma(x, e) (TestHandleTunnel), so there
// neither stream completes the tunnels: the fast path falls back to the cover search and
// only the handle loops are compared.
//
// The per-root typed reduction (ShortLoopCandidates with a ReferenceLinking) against the
// unreduced stream: the typed greedy over both, at length bounds where it completes and
// where it does not, on jittered surfaces (random metrics) and generated shapes, must keep
// the same loops in the same order, and its one-kind variants (RemoveSmallHandles with
// handles or tunnels only) the loops of their type; and the net stream (over budget) must give 2g
// loops, g of each type by their own push-offs, full rank mod 2, no longer than the fallback.
#include "GeneratedMeshes.h"
#include "HandleTunnel.h"
#include "Intersection.h"
#include "LoopTestMeshes.h"
#include "Surgery.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Type and class of a loop by plain linking numbers: lk(c, mu_k) (trivial inside when all
 * vanish) and lk(gamma_k, c) (trivial outside); the class mod 2 is both lists mod 2. */
struct Plain
{
  LoopType Type = LoopType::Trivial;
  std::vector<unsigned char> Bits;
};

Plain PlainLinking(const SurfaceMesh& m, const Cycle& c, const SpaceSurface& s)
{
  Plain p;
  const Polygon3 points = WalkPoints(m, c);
  bool in = true, out = true;
  std::vector<unsigned char> outside;
  for (size_t k = 0; k < s.Cores.size(); ++k)
  {
    const int a = CrossingLinkingNumber(points, s.Meridians[k]);
    const int b = CrossingLinkingNumber(s.Cores[k], points);
    in = in && a == 0;
    out = out && b == 0;
    p.Bits.push_back(static_cast<unsigned char>(std::abs(a) % 2));
    outside.push_back(static_cast<unsigned char>(std::abs(b) % 2));
  }
  p.Bits.insert(p.Bits.end(), outside.begin(), outside.end());
  p.Type = in && out ? LoopType::Trivial
                     : (in ? LoopType::Handle : (out ? LoopType::Tunnel : LoopType::Mixed));
  return p;
}

/** GF(2) elimination: inserts `bits` and returns true when independent of the rows. */
bool InsertIndependent(
  std::vector<std::vector<unsigned char>>& rows, std::vector<unsigned char> bits)
{
  for (const std::vector<unsigned char>& r : rows)
  {
    const size_t pivot = static_cast<size_t>(std::find(r.begin(), r.end(), 1) - r.begin());
    if (bits[pivot])
    {
      for (size_t k = 0; k < bits.size(); ++k)
      {
        bits[k] ^= r[k];
      }
    }
  }
  if (std::find(bits.begin(), bits.end(), 1) == bits.end())
  {
    return false;
  }
  // Keep the rows reduced: clear the new pivot from the others.
  const size_t pivot = static_cast<size_t>(std::find(bits.begin(), bits.end(), 1) - bits.begin());
  for (std::vector<unsigned char>& r : rows)
  {
    if (r[pivot])
    {
      for (size_t k = 0; k < r.size(); ++k)
      {
        r[k] ^= bits[k];
      }
    }
  }
  rows.push_back(bits);
  return true;
}

struct TypedTotals
{
  double Handle = 0.0, Tunnel = 0.0;
  Id Handles = 0, Tunnels = 0;
  size_t Read = 0;
};

/** The oracle: typed greedy over every vertex's simple sigma loops. */
TypedTotals OracleBasis(const SurfaceMesh& m, const SpaceSurface& s, Id g)
{
  BruteForceCandidates stream(m, s.Component);
  std::vector<std::vector<unsigned char>> rows;
  std::set<std::vector<Id>> seen; // one loop appears once per vertex on it
  TypedTotals t;
  Cycle c;
  while ((t.Handles < g || t.Tunnels < g) && stream.Next(c))
  {
    std::vector<Id> key = c.Edges;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second)
    {
      continue;
    }
    ++t.Read;
    const Plain p = PlainLinking(m, c, s);
    const bool wanted = (p.Type == LoopType::Handle && t.Handles < g) ||
      (p.Type == LoopType::Tunnel && t.Tunnels < g);
    if (wanted && InsertIndependent(rows, p.Bits))
    {
      (p.Type == LoopType::Handle ? t.Handle : t.Tunnel) += c.Length;
      ++(p.Type == LoopType::Handle ? t.Handles : t.Tunnels);
    }
  }
  return t;
}

void Compare(Checker& check, const SpaceSurface& s, bool tunnelsBySigma = true)
{
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  const Id g = m.Components[s.Component].Genus;
  LinkingOptions lo;
  const LinkingContext context(m, lo);
  const HandleTunnelLoopsResult fast = ComputeHandleTunnelLoops(context);
  TypedTotals f;
  int agree = 0, mine = 0;
  for (size_t k = 0; k < fast.Loops.size(); ++k)
  {
    const Cycle& c = fast.Loops[k];
    if (c.Component != s.Component)
    {
      continue;
    }
    ++mine;
    agree += PlainLinking(m, c, s).Type == fast.Types[k];
    (fast.Types[k] == LoopType::Handle ? f.Handle : f.Tunnel) += c.Length;
    ++(fast.Types[k] == LoopType::Handle ? f.Handles : f.Tunnels);
  }
  check(f.Handles == g && f.Tunnels == g && agree == mine,
    s.Name + ": g handle + g tunnel loops, each of the type plain linking numbers give");
  check(fast.FromStream[s.Component] == (tunnelsBySigma ? 1 : 0),
    s.Name +
      (tunnelsBySigma ? ": the loops come from the classified stream"
                      : ": the stream cannot complete, the cover search does"));
  const TypedTotals o = OracleBasis(m, s, g);
  check(o.Handles == g && (o.Tunnels == g) == tunnelsBySigma,
    s.Name + ": the oracle's typed greedy " +
      (tunnelsBySigma ? "completes" : "finds the handles, and no tunnel loop among sigma loops"));
  const double fastTotal = f.Handle + (tunnelsBySigma ? f.Tunnel : 0.0);
  const double oracleTotal = o.Handle + (tunnelsBySigma ? o.Tunnel : 0.0);
  const double ratio = fastTotal / oracleTotal;
  check(std::abs(ratio - 1.0) <= 1e-12,
    s.Name + ": total length equals the oracle's (ratio " + std::to_string(ratio) + ")", ratio);
  std::printf("  %-22s genus %lld  fast %.6f (handles %.6f, tunnels %.6f)  oracle %.6f "
              "(handles %.6f, tunnels %.6f, %zu loops read)  ratio %.9f%s\n",
    s.Name.c_str(), static_cast<long long>(g), fastTotal, f.Handle, f.Tunnel, oracleTotal, o.Handle,
    o.Tunnel, o.Read, ratio, tunnelsBySigma ? "" : " (handles only)");
}

/** The soup with every point moved by up to `fraction` of the mean edge length per axis
 * (a random metric on the same connectivity). */
PolygonSoup Jittered(const PolygonSoup& soup, double fraction, unsigned seed)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  double mean = 0.0;
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    mean += m.EdgeLength(e) / static_cast<double>(m.NumberOfEdges());
  }
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> move(-fraction * mean, fraction * mean);
  PolygonSoup out = soup;
  for (double& x : out.Points)
  {
    x += move(random);
  }
  return out;
}

bool SameLoops(const HandleTunnelBasis& a, const HandleTunnelBasis& b)
{
  if (a.Loops.size() != b.Loops.size() || a.Types != b.Types || a.Complete != b.Complete)
  {
    return false;
  }
  for (size_t k = 0; k < a.Loops.size(); ++k)
  {
    if (a.Loops[k].Edges != b.Loops[k].Edges || a.Loops[k].Vertices != b.Loops[k].Vertices)
    {
      return false;
    }
  }
  return true;
}

/** The loops of one type of a basis, in its order: what RemoveSmallHandles cuts of it. */
bool SameLoopsOfType(const HandleTunnelBasis& all, const HandleTunnelBasis& one, LoopType type)
{
  std::vector<const Cycle*> mine;
  for (size_t k = 0; k < all.Loops.size(); ++k)
  {
    if (all.Types[k] == type)
    {
      mine.push_back(&all.Loops[k]);
    }
  }
  bool same = mine.size() == one.Loops.size();
  for (size_t k = 0; same && k < mine.size(); ++k)
  {
    same = one.Types[k] == type && mine[k]->Edges == one.Loops[k].Edges &&
      mine[k]->Vertices == one.Loops[k].Vertices;
  }
  return same;
}

/** The one-kind reductions of ShortLoopCandidates (RemoveSmallHandles with one kind) keep
 * the loops of that type that the greedy over the unreduced stream keeps, and at most g
 * candidates per root. */
bool OneKindSame(const SurfaceMesh& m, Id c, const std::vector<Id>& roots, double bound,
  const ReferenceLinking& ref, const HandleTunnelBasis& unreduced)
{
  HandleTunnelBasisOptions bo;
  bo.SearchCover = false;
  bool same = true;
  for (LoopKinds kinds : { LoopKinds::Handles, LoopKinds::Tunnels })
  {
    const ShortLoopCandidates one(m, c, roots, bound, 0, {}, &ref, kinds);
    same = same && one.Size() <= static_cast<size_t>(m.Components[c].Genus) * roots.size() &&
      SameLoopsOfType(unreduced, ComputeHandleTunnelBasis(ref, one.View(), bo),
        kinds == LoopKinds::Handles ? LoopType::Handle : LoopType::Tunnel);
  }
  return same;
}

struct ReductionCounts
{
  int Compared = 0, Complete = 0, Incomplete = 0;
};

/**
 * On every classifiable component: the typed greedy over the reduced and the unreduced
 * stream of the reference basis' vertices at 0.3, 0.6, 1 and 1.5 times the longest
 * reference cycle (incomplete below, complete above, on most shapes) keeps the same loops;
 * the reduced stream holds at most 2g candidates per root.
 */
void CheckReduction(
  Checker& check, const std::string& name, const PolygonSoup& soup, ReductionCounts& counts)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  const LinkingContext context(m, LinkingOptions());
  const std::vector<Cycle> reference = ReferenceBasis(m);
  for (Id c = 0; c < static_cast<Id>(m.Components.size()); ++c)
  {
    if (!context.Classifiable(c) || m.Components[c].Genus == 0)
    {
      continue;
    }
    const ReferenceLinking ref = ComputeReferenceLinking(context, c, reference);
    if (!ref.Valid)
    {
      continue;
    }
    std::vector<Id> roots;
    double longest = 0.0;
    for (const Cycle& r : ref.Cycles)
    {
      roots.insert(roots.end(), r.Vertices.begin(), r.Vertices.end());
      longest = std::max(longest, r.Length);
    }
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    HandleTunnelBasisOptions bo;
    bo.SearchCover = false;
    for (double f : { 0.3, 0.6, 1.0, 1.5 })
    {
      const ShortLoopCandidates all(m, c, roots, f * longest);
      const ShortLoopCandidates reduced(m, c, roots, f * longest, 0, {}, &ref);
      const HandleTunnelBasis a = ComputeHandleTunnelBasis(ref, all.View(), bo);
      const HandleTunnelBasis b = ComputeHandleTunnelBasis(ref, reduced.View(), bo);
      check(SameLoops(a, b) && OneKindSame(m, c, roots, f * longest, ref, a) &&
          reduced.Size() <= all.Size() &&
          reduced.Size() <= static_cast<size_t>(2 * m.Components[c].Genus) * roots.size(),
        name + " component " + std::to_string(c) + " at " + std::to_string(f) +
          " x the longest reference cycle: the reduced stream (" + std::to_string(reduced.Size()) +
          " of " + std::to_string(all.Size()) + " candidates) keeps the unreduced stream's " +
          std::to_string(a.Loops.size()) +
          " loops, and so do the handles-only and "
          "tunnels-only streams of theirs");
      ++counts.Compared;
      ++(a.Complete ? counts.Complete : counts.Incomplete);
    }
    // One root alone: the global greedy is that root's own, so a reduction that drops a
    // candidate its own typed greedy keeps shows here even where other roots cover for it.
    int singleSame = 0, singles = 0;
    for (size_t k = 0; k < roots.size(); k += std::max<size_t>(1, roots.size() / 24))
    {
      const std::vector<Id> one{ roots[k] };
      const ShortLoopCandidates all(m, c, one, 1.5 * longest);
      const ShortLoopCandidates reduced(m, c, one, 1.5 * longest, 0, {}, &ref);
      const HandleTunnelBasis unreduced = ComputeHandleTunnelBasis(ref, all.View(), bo);
      singleSame += SameLoops(unreduced, ComputeHandleTunnelBasis(ref, reduced.View(), bo)) &&
        OneKindSame(m, c, one, 1.5 * longest, ref, unreduced);
      ++singles;
    }
    check(singleSame == singles,
      name + " component " + std::to_string(c) + ": " + std::to_string(singleSame) + " of " +
        std::to_string(singles) +
        " single roots keep the unreduced stream's loops (both "
        "kinds, handles only, tunnels only)");
    HandleTunnelLoopsOptions on, off;
    off.ReducePerRoot = false;
    on.NetStream = off.NetStream = false;
    const HandleTunnelLoopsResult x = ComputeHandleTunnelLoops(context, on);
    const HandleTunnelLoopsResult y = ComputeHandleTunnelLoops(context, off);
    bool same =
      x.Loops.size() == y.Loops.size() && x.Types == y.Types && x.FromStream == y.FromStream;
    for (size_t k = 0; same && k < x.Loops.size(); ++k)
    {
      same = x.Loops[k].Edges == y.Loops[k].Edges;
    }
    check(same,
      name +
        ": ComputeHandleTunnelLoops gives the same loops with and without the "
        "per-root reduction");
  }
}

/**
 * Over budget (MaximumCandidates small enough that the exact stream is refused but a net
 * fits): 2g loops per component, g handles and g tunnels by their own push-offs
 * (ClassifyLoops), full rank mod 2, total no longer than the fallback's.
 */
void CheckNetStream(Checker& check, const std::string& name, const PolygonSoup& soup, size_t budget)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  const LinkingContext context(m, LinkingOptions());
  HandleTunnelLoopsOptions o;
  o.MaximumCandidates = budget;
  o.NetSettledVertices = 6 * budget; // a net of fewer roots than the reference basis
  const HandleTunnelLoopsResult r = ComputeHandleTunnelLoops(context, o);
  const LoopClassification types = ClassifyLoops(context, r.Loops);
  for (Id c = 0; c < static_cast<Id>(m.Components.size()); ++c)
  {
    const Id g = m.Components[c].Genus;
    if (g == 0 || !context.Classifiable(c))
    {
      continue;
    }
    std::vector<Cycle> mine;
    Id handles = 0, tunnels = 0;
    double total = 0.0;
    for (size_t k = 0; k < r.Loops.size(); ++k)
    {
      if (r.Loops[k].Component == c)
      {
        mine.push_back(r.Loops[k]);
        handles += types.Types[k] == LoopType::Handle && r.Types[k] == LoopType::Handle;
        tunnels += types.Types[k] == LoopType::Tunnel && r.Types[k] == LoopType::Tunnel;
        total += r.Loops[k].Length;
      }
    }
    const int n = static_cast<int>(mine.size());
    const bool rank = RankMod2(IntersectionMatrix(m, mine), n) == n;
    check(r.Streams[c].OverBudget && r.FromStream[c] != 1,
      name + ": the exact stream is over a budget of " + std::to_string(budget));
    check(r.NetStreams[c].Roots > 0 && r.NetStreams[c].Roots < r.Streams[c].Roots,
      name + ": the net has fewer roots (" + std::to_string(r.NetStreams[c].Roots) +
        ") than the reference basis (" + std::to_string(r.Streams[c].Roots) + ")");
    check(n == 2 * g && handles == g && tunnels == g && rank,
      name + ": 2g loops, g of each type by their push-offs, full rank mod 2");
    check(total <= r.FallbackTotal[c] && r.FallbackTotal[c] > 0.0,
      name + ": total " + std::to_string(total) + " <= the fallback's " +
        std::to_string(r.FallbackTotal[c]) + " (from " +
        (r.FromStream[c] == 2 ? "the net stream)" : "the fallback)"));
    std::printf("  %-22s over budget %zu: net %lld roots of %lld, total %.6f, fallback %.6f, "
                "FromStream %d\n",
      name.c_str(), budget, static_cast<long long>(r.NetStreams[c].Roots),
      static_cast<long long>(r.Streams[c].Roots), total, r.FallbackTotal[c], r.FromStream[c]);
  }
}

} // namespace

int main()
{
  Checker check;
  Compare(check, TorusWithCurves(16, 10));
  SpaceSurface thin = TorusWithCurves(20, 6, 2.0, 0.5);
  thin.Name = "thin torus";
  Compare(check, thin);
  Compare(check, PlateWithCurves(2));
  Compare(check, PlateWithCurves(3, true, 4));
  SpaceSurface inSphere = TorusWithCurves(16, 10);
  inSphere.Name = "torus inside a sphere";
  inSphere.Soup = Concatenate({ inSphere.Soup, UvSphere(4.0) });
  Compare(check, inSphere);
  SpaceSurface trefoil = TrefoilWithCurves(60, 6, 0.35);
  Compare(check, trefoil, false);

  ReductionCounts counts;
  CheckReduction(check, "jittered torus", Jittered(TorusWithCurves(16, 10).Soup, 0.2, 1), counts);
  CheckReduction(
    check, "jittered genus-2 plate", Jittered(PlateWithCurves(2).Soup, 0.2, 2), counts);
  CheckReduction(
    check, "jittered genus-3 plate", Jittered(PlateWithCurves(3, true, 4).Soup, 0.2, 3), counts);
  CheckReduction(
    check, "jittered trefoil", Jittered(TrefoilWithCurves(60, 6, 0.35).Soup, 0.1, 4), counts);
  // Budgets (MaximumCandidates) under the exact streams' estimated cost, over a net's.
  const std::pair<const char*, size_t> shapes[] = { { "pretzel2-3k-noise", 4000 },
    { "torus-bumps", 0 }, { "pretzel3-bent-6k", 20000 } };
  for (const auto& [name, budget] : shapes)
  {
    const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase(name));
    CheckReduction(check, name, g.Soup, counts);
    if (budget > 0)
    {
      CheckNetStream(check, name, g.Soup, budget);
    }
  }
  std::printf("  reduction: %d streams compared, %d complete, %d incomplete\n", counts.Compared,
    counts.Complete, counts.Incomplete);
  check(counts.Complete > 0 && counts.Incomplete > 0,
    "the comparison covers complete and incomplete streams");
  return check.Result("TestTypedBasis");
}
