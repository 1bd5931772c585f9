// SPDX-License-Identifier: BSD-3-Clause
// Z/2 annotations (HomologyAnnotation.h) on every test mesh, from the tree-cotree
// decomposition of each spanning tree: every face boundary, virtual faces included, sums
// to zero; tree edges are zero and leftover i is the unit vector i; tightening (a homotopy)
// keeps every class; and the intersection form on classes, C J C^T, equals the push-off
// intersection count of the walks mod 2 (Intersection.h, an independent computation), also
// for cycles of another tree. Multi-word classes on genus 40 and 70 plates. Bad leftover
// lists are rejected. BitMatrix and ClassElimination against dense references.
#include "BitMatrix.h"
#include "CycleInvariants.h"
#include "CycleTightening.h"
#include "HomologyAnnotation.h"
#include "TestChecker.h"

#include <random>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Every face of every valid component sums to zero. */
bool FacesSumToZero(const SurfaceMesh& m, const HomologyAnnotation& a)
{
  for (Id f = 0; f < m.NumberOfFaces(); ++f)
  {
    const Id c = m.FaceComponent[f];
    if (!m.Components[c].Valid())
    {
      continue;
    }
    std::vector<Word> v(a.Words(c), 0);
    for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
    {
      a.XorInto(m.HalfEdgeEdge[h], v.data());
    }
    if (!IsZeroWords(v.data(), static_cast<int>(v.size())))
    {
      return false;
    }
  }
  return true;
}

bool TreeAndLeftoversAreUnits(
  const SurfaceMesh& m, const RootedTree& t, const HomologyAnnotation& a)
{
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    if (t.InTree[e] && a.End[e] != a.Begin[e])
    {
      return false;
    }
  }
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    for (size_t i = 0; i < a.GeneratorEdges[c].size(); ++i)
    {
      Cycle edge;
      edge.Component = static_cast<Id>(c);
      edge.Vertices = { m.EdgeVertices[a.GeneratorEdges[c][i]][0] };
      edge.Edges = { a.GeneratorEdges[c][i] };
      std::vector<Word> unit(a.Words(static_cast<Id>(c)), 0);
      FlipBit(unit.data(), static_cast<int>(i));
      if (WalkClass(m, a, edge) != unit)
      {
        return false;
      }
    }
  }
  return true;
}

/** Rows = classes of the component's cycles. */
BitMatrix ClassRows(const SurfaceMesh& m, const HomologyAnnotation& a, const std::vector<Cycle>& cs)
{
  BitMatrix rows(static_cast<int>(cs.size()), cs.empty() ? 0 : a.Generators[cs[0].Component]);
  for (size_t i = 0; i < cs.size(); ++i)
  {
    const std::vector<Word> cls = WalkClass(m, a, cs[i]);
    for (size_t k = 0; k < cls.size(); ++k)
    {
      rows.Row(static_cast<int>(i))[k] = cls[k];
    }
  }
  return rows;
}

/** C J C^T against the push-off intersection matrix mod 2, and full rank of C. */
void CheckForm(Checker& check, const SurfaceMesh& m, const HomologyAnnotation& a,
  const std::vector<BitMatrix>& forms, const std::vector<Cycle>& all, const std::string& name)
{
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    std::vector<Cycle> cs;
    for (const Cycle& cy : all)
    {
      if (cy.Component == static_cast<Id>(c))
      {
        cs.push_back(cy);
      }
    }
    if (cs.empty())
    {
      continue;
    }
    const BitMatrix rows = ClassRows(m, a, cs);
    ClassElimination elim(a.Generators[c]);
    for (int i = 0; i < rows.RowCount(); ++i)
    {
      elim.Insert(rows.Row(i));
    }
    check(elim.Rank() == a.Generators[c], name + ": classes of the 2g cycles have full rank");
    const BitMatrix byClass = ClassIntersections(forms[c], rows);
    const std::vector<int> pushOff = IntersectionMatrix(m, cs);
    const int n = static_cast<int>(cs.size());
    bool same = true;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        same = same && byClass.Get(i, j) == ((pushOff[i * n + j] & 1) != 0);
      }
    }
    check(same, name + ": C J C^T equals the push-off intersections mod 2");
  }
}

void CheckMesh(Checker& check, const std::string& name, const PolygonSoup& soup)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  std::vector<CycleSet> sets;
  for (TreeKind kind : AllTreeKinds)
  {
    FundamentalCycleOptions o;
    o.Tree = kind;
    o.Length = CycleLength::Geometric;
    o.Tighten = false;
    sets.push_back(ComputeFundamentalCycles(m, {}, o));
  }
  for (size_t k = 0; k < sets.size(); ++k)
  {
    const std::string tag = name + " tree " + std::to_string(k);
    const HomologyAnnotation a = BuildHomologyAnnotation(m, sets[k].Tree, sets[k].Generators);
    check(a.Error.empty(), tag + ": annotation built (" + a.Error + ")");
    check(FacesSumToZero(m, a), tag + ": every face boundary sums to zero");
    check(TreeAndLeftoversAreUnits(m, sets[k].Tree, a), tag + ": tree 0, leftover i = e_i");
    bool same = true;
    for (Cycle c : sets[k].Cycles)
    {
      const std::vector<Word> before = WalkClass(m, a, c);
      TightenCycle(m, c, true);
      same = same && WalkClass(m, a, c) == before;
    }
    check(same, tag + ": tightening keeps every class");
    const std::vector<BitMatrix> forms = GeneratorIntersectionForms(m, sets[k].Tree, a);
    for (size_t j = 0; j < sets.size(); ++j)
    {
      std::vector<Cycle> tight = sets[j].Cycles;
      for (Cycle& c : tight)
      {
        TightenCycle(m, c, true);
      }
      CheckForm(check, m, a, forms, tight, tag + " on cycles of tree " + std::to_string(j));
    }
  }
  // Bad leftover lists: one missing, a tree edge, a duplicate.
  const CycleSet& s = sets[1];
  if (!s.Generators.empty())
  {
    std::vector<Id> fewer(s.Generators.begin() + 1, s.Generators.end());
    check(!BuildHomologyAnnotation(m, s.Tree, fewer).Error.empty(), name + ": missing leftover");
    std::vector<Id> twice = s.Generators;
    twice.push_back(s.Generators[0]);
    check(!BuildHomologyAnnotation(m, s.Tree, twice).Error.empty(), name + ": duplicate leftover");
    Id treeEdge = 0;
    while (!s.Tree.InTree[treeEdge])
    {
      ++treeEdge;
    }
    std::vector<Id> wrong = s.Generators;
    wrong[0] = treeEdge;
    check(
      !BuildHomologyAnnotation(m, s.Tree, wrong).Error.empty(), name + ": tree edge as leftover");
  }
}

/** Dense GF(2) rank, the reference for ClassElimination. */
int DenseRank(std::vector<std::vector<int>> rows, int bits)
{
  int rank = 0;
  for (int col = 0; col < bits && rank < static_cast<int>(rows.size()); ++col)
  {
    size_t p = rank;
    while (p < rows.size() && !rows[p][col])
    {
      ++p;
    }
    if (p == rows.size())
    {
      continue;
    }
    std::swap(rows[p], rows[rank]);
    for (size_t r = 0; r < rows.size(); ++r)
    {
      if (r != static_cast<size_t>(rank) && rows[r][col])
      {
        for (int k = 0; k < bits; ++k)
        {
          rows[r][k] ^= rows[rank][k];
        }
      }
    }
    ++rank;
  }
  return rank;
}

void CheckBitMatrix(Checker& check)
{
  std::mt19937 rng(5);
  for (int bits : { 3, 64, 65, 130 })
  {
    for (int trial = 0; trial < 20; ++trial)
    {
      // Low-density random vectors, so that dependencies occur.
      const int count = bits + 5;
      std::vector<std::vector<int>> dense(count, std::vector<int>(bits, 0));
      ClassElimination elim(bits);
      bool agree = true;
      for (int r = 0; r < count; ++r)
      {
        std::vector<Word> v(ClassWords(bits), 0);
        for (int k = 0; k < bits; ++k)
        {
          if (rng() % 16 == 0)
          {
            dense[r][k] = 1;
            FlipBit(v.data(), k);
          }
        }
        const int before = DenseRank({ dense.begin(), dense.begin() + r }, bits);
        const int after = DenseRank({ dense.begin(), dense.begin() + r + 1 }, bits);
        agree = agree && elim.Insert(v.data()) == (after > before) && elim.Rank() == after;
      }
      check(
        agree, "ClassElimination agrees with the dense rank, " + std::to_string(bits) + " bits");
    }
    // Inverse: a random invertible matrix (identity times random row additions).
    BitMatrix a = BitMatrix::Identity(bits);
    for (int k = 0; k < 4 * bits; ++k)
    {
      const int i = static_cast<int>(rng() % bits), j = static_cast<int>(rng() % bits);
      if (i != j)
      {
        XorWords(a.Row(i), a.Row(j), a.WordCount());
      }
    }
    BitMatrix inv;
    check(a.Inverse(inv) && a.Multiply(inv) == BitMatrix::Identity(bits) &&
        inv.Multiply(a) == BitMatrix::Identity(bits),
      "BitMatrix inverse, " + std::to_string(bits) + " bits");
    check(a.Transpose().Transpose() == a, "BitMatrix transpose");
    BitMatrix singular = a;
    for (int k = 0; k < singular.WordCount(); ++k)
    {
      singular.Row(bits - 1)[k] = singular.Row(0)[k];
    }
    check(bits == 1 || !singular.Inverse(inv), "BitMatrix singular detected");
  }
}

} // namespace

int main()
{
  Checker check;
  CheckBitMatrix(check);
  for (const TestMesh& t : ValidTestMeshes())
  {
    CheckMesh(check, t.Name, t.Soup);
  }
  // Multi-word classes (80 and 140 bits), and components of different word counts.
  CheckMesh(check, "genus40", GenusPlate(40, true));
  CheckMesh(
    check, "genus70-quads+torus", Concatenate({ GenusPlate(70, false), Torus(8, 6, true) }));
  return check.Result("TestHomologyAnnotation");
}
