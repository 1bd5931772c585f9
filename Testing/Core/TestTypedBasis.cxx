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
#include "HandleTunnel.h"
#include "LoopTestMeshes.h"
#include "Surgery.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  return check.Result("TestTypedBasis");
}
