// SPDX-License-Identifier: BSD-3-Clause
#include "SigmaSearch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>

namespace curvaturecycles
{

namespace
{

bool ValidEdge(const SurfaceMesh& mesh, Id e)
{
  const Id c = mesh.VertexComponent[mesh.EdgeVertices[e][0]];
  return c != NoId && mesh.Components[c].Valid();
}

std::string DescribeEdge(const SurfaceMesh& mesh, Id e)
{
  std::ostringstream os;
  os << "edge " << e << " (points " << mesh.EdgeVertices[e][0] << "-" << mesh.EdgeVertices[e][1]
     << ")";
  return os.str();
}

} // namespace

BasisMetric ComputeBasisMetric(
  const SurfaceMesh& mesh, const std::vector<double>& edgeWeights, double weightEpsilon)
{
  BasisMetric m;
  const Id ne = mesh.NumberOfEdges();
  if (!edgeWeights.empty() && static_cast<Id>(edgeWeights.size()) != ne)
  {
    m.Error = "edge weights: " + std::to_string(edgeWeights.size()) + " values for " +
      std::to_string(ne) + " edges";
    return m;
  }
  if (!edgeWeights.empty() && !(std::isfinite(weightEpsilon) && weightEpsilon >= 0.0))
  {
    m.Error = "weight epsilon must be finite and non-negative";
    return m;
  }
  m.Cost.assign(ne, 0.0);
  for (Id e = 0; e < ne; ++e)
  {
    const double length = mesh.EdgeLength(e);
    if (edgeWeights.empty())
    {
      m.Cost[e] = length;
      continue;
    }
    const double w = edgeWeights[e];
    if (ValidEdge(mesh, e) && !(std::isfinite(w) && w >= 0.0) && m.BadEdge == NoId)
    {
      std::ostringstream os;
      os << "edge weight " << w << " of " << DescribeEdge(mesh, e)
         << " is not a finite non-negative number";
      m.Error = os.str();
      m.BadEdge = e;
    }
    m.Cost[e] = length * (weightEpsilon + w);
  }
  if (m.BadEdge != NoId)
  {
    m.Cost.clear();
  }
  return m;
}

BasisMetric CheckBasisCosts(const SurfaceMesh& mesh, const std::vector<double>& costs)
{
  BasisMetric m;
  const Id ne = mesh.NumberOfEdges();
  if (static_cast<Id>(costs.size()) != ne)
  {
    m.Error = "edge costs: " + std::to_string(costs.size()) + " values for " + std::to_string(ne) +
      " edges";
    return m;
  }
  for (Id e = 0; e < ne; ++e)
  {
    if (ValidEdge(mesh, e) && !(std::isfinite(costs[e]) && costs[e] >= 0.0))
    {
      std::ostringstream os;
      os << "edge cost " << costs[e] << " of " << DescribeEdge(mesh, e)
         << " is not a finite non-negative number";
      m.Error = os.str();
      m.BadEdge = e;
      return m;
    }
  }
  m.Cost = costs;
  return m;
}

/**
 * Monotone priority queue of Dijkstra (popped keys never decrease), keyed by the bits of
 * non-negative doubles, which order like the values: 65 buckets by the highest bit in which
 * a key differs from the last key popped (Ahuja, Mehlhorn, Orlin, Tarjan 1990). A binary
 * heap costs about 100 ns per pop and push on the benchmark machine; this a fraction. The
 * order among equal keys is fixed by the sequence of operations, so searches stay
 * deterministic, and a search stopped at a radius is a prefix of the unstopped one.
 */
class RadixHeap
{
public:
  struct Item
  {
    std::uint64_t Key;
    Id Vertex;
  };
  static std::uint64_t KeyOf(double d)
  {
    std::uint64_t k;
    std::memcpy(&k, &d, sizeof k);
    return k;
  }
  static double ValueOf(std::uint64_t k)
  {
    double d;
    std::memcpy(&d, &k, sizeof d);
    return d;
  }
  void Clear()
  {
    for (auto& b : this->Buckets)
    {
      b.clear();
    }
    this->Last = 0;
    this->Size = 0;
    this->Used = 0;
  }
  bool Empty() const { return this->Size == 0; }
  /** d >= the last value popped, d >= 0. */
  void Push(double d, Id v)
  {
    const std::uint64_t k = KeyOf(d);
    const int i = this->Index(k);
    this->Buckets[i].push_back({ k, v });
    this->Used |= std::uint64_t(i > 0) << ((i - 1) & 63);
    ++this->Size;
  }
  Item Pop()
  {
    if (this->Buckets[0].empty())
    {
      const int i = 1 + __builtin_ctzll(this->Used); // the first non-empty bucket
      std::vector<Item>& b = this->Buckets[i];
      std::uint64_t least = b[0].Key;
      for (const Item& item : b)
      {
        least = std::min(least, item.Key);
      }
      this->Last = least;
      this->Used &= ~(std::uint64_t(1) << (i - 1));
      for (const Item& item : b)
      {
        const int j = this->Index(item.Key);
        this->Buckets[j].push_back(item);
        this->Used |= std::uint64_t(j > 0) << ((j - 1) & 63);
      }
      b.clear();
    }
    const Item item = this->Buckets[0].back();
    this->Buckets[0].pop_back();
    --this->Size;
    return item;
  }

private:
  int Index(std::uint64_t k) const
  {
    return k == this->Last ? 0 : 64 - __builtin_clzll(k ^ this->Last);
  }
  std::vector<Item> Buckets[65];
  std::uint64_t Last = 0;
  std::uint64_t Used = 0; ///< bit i - 1: bucket i (1..64) is not empty
  size_t Size = 0;
};

/**
 * Per-search memory, sized to the mesh once and reused (stamps instead of clearing). One
 * 32-byte record per vertex, so that a relaxation touches one cache line.
 */
struct SigmaSearch::Scratch
{
  struct Node
  {
    double Dist;
    std::uint32_t Stamp; ///< Base: reached this search; Base + 1: settled
    Id Parent;
    Id ParentEdge;
    Id Local;    ///< settle index (classes of more than 64 bits live in Prefix)
    Word Prefix; ///< class of the tree path root -> vertex, up to 64 generators
  };
  std::vector<Node> Nodes;
  std::vector<std::uint32_t> Mark;
  std::uint32_t Base = 0, MarkBase = 0;
  Id Count = 0;             ///< settled vertices
  std::vector<Word> Prefix; ///< more than 64 generators: Words per settled vertex
  RadixHeap Heap;
  struct Raw
  {
    double Length;
    Id Edge;
  };
  std::vector<Raw> Raws;
  std::vector<Word> RawClasses;
  std::vector<Id> Sorted;
  /** With a stop rank: indices of Raws not yet in Flushed, a min-heap in the greedy's order. */
  std::vector<Id> Pending;
  bool Track = false;
  int Words = 1;
  /** A typed reduction (SigmaLabels): its labels, and their sums per settled vertex,
   * computed on demand (HasSum per settle index). */
  const SigmaLabels* Labels = nullptr;
  std::vector<std::int32_t> Sums;
  std::vector<unsigned char> HasSum;
  std::vector<Id> SumPath;
  std::vector<std::int64_t> CandidateSums;

  void Begin(Id n, int words)
  {
    if (static_cast<Id>(this->Nodes.size()) < n)
    {
      this->Nodes.assign(n, Node{ 0.0, 0, NoId, NoId, 0, 0 });
      this->Mark.assign(n, 0);
      this->Base = 0;
      this->MarkBase = 0;
    }
    if (this->Base >= std::numeric_limits<std::uint32_t>::max() - 4)
    {
      for (Node& node : this->Nodes)
      {
        node.Stamp = 0;
      }
      this->Base = 0;
    }
    this->Base += 2;
    this->Words = words;
    this->Count = 0;
    this->Prefix.clear();
    this->Heap.Clear();
    this->Raws.clear();
    this->RawClasses.clear();
    this->Pending.clear();
    this->Track = false;
    this->Labels = nullptr;
    this->Sums.clear();
    this->HasSum.clear();
  }
  /** The greedy's order of Raws (Select's sort): shorter first, then by edge. */
  bool Before(Id x, Id y) const
  {
    const Raw& p = this->Raws[x];
    const Raw& q = this->Raws[y];
    return p.Length < q.Length || (p.Length == q.Length && p.Edge < q.Edge);
  }
  void Found(double length, Id edge)
  {
    this->Raws.push_back({ length, edge });
    if (this->Track)
    {
      this->Pending.push_back(static_cast<Id>(this->Raws.size()) - 1);
      std::push_heap(this->Pending.begin(), this->Pending.end(),
        [this](Id x, Id y) { return this->Before(y, x); });
    }
  }
  bool Settled(Id v) const { return this->Nodes[v].Stamp == this->Base + 1; }
  const Word* PrefixOf(Id v) const
  {
    return this->Words == 1
      ? &this->Nodes[v].Prefix
      : this->Prefix.data() + static_cast<size_t>(this->Nodes[v].Local) * this->Words;
  }
};

SigmaSearch::SigmaSearch(const SurfaceMesh& mesh, const std::vector<double>& cost,
  const HomologyAnnotation& annotation, const ParallelFor& pfor)
  : MeshRef(mesh)
  , CostRef(cost)
  , AnnotationRef(annotation)
{
  // Arcs in the rotation of each vertex of a valid component, contiguous per vertex. A
  // vertex's rotation visits its outgoing half-edges (boundaries have virtual faces), so
  // their count, one pass over the half-edges, places each vertex's arcs; the rotations
  // then fill their slices through pfor (and fault the fresh pages in on both cores).
  const Id nv = mesh.NumberOfPoints;
  auto valid = [&](Id v)
  {
    const Id c = mesh.VertexComponent[v];
    return c != NoId && mesh.Components[c].Valid();
  };
  this->ArcStart.assign(static_cast<size_t>(nv) + 1, 0);
  for (Id h = 0; h < mesh.NumberOfHalfEdges(); ++h)
  {
    const Id v = mesh.Origin(h);
    if (valid(v))
    {
      ++this->ArcStart[v + 1];
    }
  }
  for (Id v = 0; v < nv; ++v)
  {
    this->ArcStart[v + 1] += this->ArcStart[v];
  }
  this->Arcs.reset(new Arc[static_cast<size_t>(this->ArcStart[nv])]);
  std::atomic<bool> mismatch{ false };
  auto fill = [&](Id begin, Id end)
  {
    for (Id v = begin; v < end; ++v)
    {
      if (!valid(v))
      {
        continue;
      }
      const Id h0 = mesh.VertexHalfEdge[v];
      Id h = h0, i = this->ArcStart[v];
      do
      {
        if (i == this->ArcStart[v + 1])
        {
          mismatch = true; // a rotation longer than the vertex's half-edges: not manifold
          return;
        }
        const Id e = mesh.HalfEdgeEdge[h];
        this->Arcs[i++] = { mesh.Target(h), e, cost[e], annotation.First[e] };
        h = mesh.RotateCcw(h);
      } while (h != h0);
      if (i != this->ArcStart[v + 1])
      {
        mismatch = true;
      }
    }
  };
  if (pfor)
  {
    pfor(nv, fill);
  }
  else
  {
    fill(0, nv);
  }
  if (mismatch)
  {
    // Not reached on valid components (manifold, closed by virtual faces); kept so that the
    // arcs are the rotations whatever the half-edge counts say.
    std::vector<Arc> arcs;
    for (Id v = 0; v < nv; ++v)
    {
      this->ArcStart[v] = static_cast<Id>(arcs.size());
      if (valid(v))
      {
        const Id h0 = mesh.VertexHalfEdge[v];
        Id h = h0;
        do
        {
          const Id e = mesh.HalfEdgeEdge[h];
          arcs.push_back({ mesh.Target(h), e, cost[e], annotation.First[e] });
          h = mesh.RotateCcw(h);
        } while (h != h0);
      }
    }
    this->ArcStart[nv] = static_cast<Id>(arcs.size());
    this->Arcs.reset(new Arc[arcs.size()]);
    std::copy(arcs.begin(), arcs.end(), this->Arcs.get());
  }
}

SigmaSearch::~SigmaSearch() = default;

std::unique_ptr<SigmaSearch::Scratch> SigmaSearch::Acquire() const
{
  std::lock_guard<std::mutex> lock(this->PoolMutex);
  if (this->Pool.empty())
  {
    return std::make_unique<Scratch>();
  }
  std::unique_ptr<Scratch> s = std::move(this->Pool.back());
  this->Pool.pop_back();
  return s;
}

void SigmaSearch::Release(std::unique_ptr<Scratch> s) const
{
  std::lock_guard<std::mutex> lock(this->PoolMutex);
  this->Pool.push_back(std::move(s));
}

/** The candidates closed by settling v (edges to settled neighbours other than its tree
 * edge), and the relaxation of the others. */
void SigmaSearch::SettleCandidates(Scratch& s, Id v, double d, double maxLength) const
{
  const int words = s.Words;
  const Word* pv = s.PrefixOf(v);
  const Id viaEdge = s.Nodes[v].ParentEdge;
  const std::uint32_t settled = s.Base + 1;
  for (Id i = this->ArcStart[v]; i < this->ArcStart[v + 1]; ++i)
  {
    const Arc& arc = this->Arcs[i];
    Scratch::Node& u = s.Nodes[arc.To];
    if (u.Stamp == settled)
    {
      const double length = (d + u.Dist) + arc.Cost;
      if (arc.Edge == viaEdge || length > maxLength)
      {
        continue;
      }
      if (words == 1)
      {
        const Word cls = pv[0] ^ u.Prefix ^ arc.Ann;
        if (cls != 0)
        {
          s.RawClasses.push_back(cls);
          s.Found(length, arc.Edge);
        }
        continue;
      }
      const Word* pu = s.PrefixOf(arc.To);
      const size_t at = s.RawClasses.size();
      s.RawClasses.resize(at + words);
      Word* cls = s.RawClasses.data() + at;
      for (int k = 0; k < words; ++k)
      {
        cls[k] = pv[k] ^ pu[k];
      }
      this->AnnotationRef.XorInto(arc.Edge, cls);
      if (IsZeroWords(cls, words))
      {
        s.RawClasses.resize(at); // null-homologous: never part of a basis
        continue;
      }
      s.Found(length, arc.Edge);
    }
    else
    {
      const double nd = d + arc.Cost;
      if (u.Stamp != s.Base || nd < u.Dist)
      {
        if (u.Stamp != s.Base)
        {
          // Its arcs are read when it is settled, a few hundred settles later: start the
          // (random) memory access now.
          __builtin_prefetch(&this->Arcs[this->ArcStart[arc.To]]);
        }
        u.Dist = nd;
        u.Stamp = s.Base;
        u.Parent = v;
        u.ParentEdge = arc.Edge;
        if (words == 1)
        {
          u.Prefix = pv[0] ^ arc.Ann; // final once u is settled: v is its parent then
        }
        s.Heap.Push(nd, arc.To);
      }
    }
  }
}

/**
 * Whether the root's greedy is complete before a vertex at distance d is settled: the
 * candidates shorter than 2d (all found by now, SigmaSearch.h) go into `flushed` in the
 * greedy's order, and the rank reached `rank` (flushed's bits, or SigmaLabels::Rank).
 */
bool SigmaSearch::Complete(Scratch& s, ClassElimination& flushed, int rank, double d) const
{
  // A candidate found later closes at a vertex settled at D >= d, and is at least 2D long
  // up to three roundings (D <= d(a) + c(e) as relaxed): 1e-9 is far above them.
  const double bound = 2.0 * d * (1.0 - 1e-9);
  auto after = [&s](Id x, Id y) { return s.Before(y, x); };
  while (!s.Pending.empty() && s.Raws[s.Pending.front()].Length < bound)
  {
    const Id i = s.Pending.front();
    std::pop_heap(s.Pending.begin(), s.Pending.end(), after);
    s.Pending.pop_back();
    const Word* cls = s.RawClasses.data() + static_cast<size_t>(i) * s.Words;
    const bool kept = s.Labels ? !flushed.InSpan(cls) && this->Accepted(s, i) && flushed.Insert(cls)
                               : flushed.Insert(cls);
    if (kept && flushed.Rank() == rank)
    {
      return true;
    }
  }
  return false;
}

/** Whether the typed reduction's filter takes candidate `raw` (both ends are settled). */
bool SigmaSearch::Accepted(Scratch& s, Id raw) const
{
  const SigmaLabels& l = *s.Labels;
  const Id e = s.Raws[raw].Edge;
  const Id a = this->MeshRef.EdgeVertices[e][0], b = this->MeshRef.EdgeVertices[e][1];
  const size_t ia = this->SumAt(s, a), ib = this->SumAt(s, b); // may grow Sums: offsets
  const std::int32_t* sa = s.Sums.data() + ia;
  const std::int32_t* sb = s.Sums.data() + ib;
  s.CandidateSums.resize(l.Count);
  for (int k = 0; k < l.Count; ++k)
  {
    s.CandidateSums[k] = static_cast<std::int64_t>(sa[k]) - sb[k];
  }
  for (Id k = l.EdgeStart[e]; k < l.EdgeStart[e + 1]; ++k)
  {
    s.CandidateSums[l.EntryLabel[k]] += l.EntryValue[k];
  }
  return l.Accept(s.CandidateSums.data());
}

/**
 * Dijkstra from root (RadixHeap), up to radius (stopA, stopB != NoId: until
 * both are settled instead); collects the candidates of length <= maxLength. With
 * stopRank > 0 (the component's generators, for a reducing search) it stops as soon as the
 * root's greedy has that rank among the candidates it is sure to have (Complete): the
 * greedy keeps nothing after, so Select returns what the whole search would.
 */
void SigmaSearch::Run(Scratch& s, Id root, double radius, double maxLength, Id stopA, Id stopB,
  int stopRank, const SigmaLabels* labels) const
{
  const Id c = this->MeshRef.VertexComponent[root];
  s.Begin(this->MeshRef.NumberOfPoints, this->AnnotationRef.Words(c));
  s.Labels = labels;
  const int words = s.Words;
  s.Nodes[root] = Scratch::Node{ 0.0, s.Base, NoId, NoId, 0, 0 };
  s.Heap.Push(0.0, root);
  ClassElimination flushed(stopRank > 0 ? stopRank : 0);
  const int rank = labels && labels->Rank > 0 ? std::min(labels->Rank, stopRank) : stopRank;
  s.Track = stopRank > 0;
  Id pending = stopA == NoId ? 0 : (stopA == stopB ? 1 : 2);
  while (!s.Heap.Empty())
  {
    const RadixHeap::Item item = s.Heap.Pop();
    const Id v = item.Vertex;
    const double d = RadixHeap::ValueOf(item.Key);
    Scratch::Node& node = s.Nodes[v];
    if (node.Stamp == s.Base + 1)
    {
      continue;
    }
    if (stopA == NoId && d > radius)
    {
      break;
    }
    if (!s.Pending.empty() && this->Complete(s, flushed, rank, d))
    {
      break;
    }
    node.Stamp = s.Base + 1;
    node.Local = s.Count++;
    if (words > 1)
    {
      const size_t at = s.Prefix.size();
      s.Prefix.resize(at + words, 0);
      if (node.Parent != NoId)
      {
        const Word* pp = s.PrefixOf(node.Parent);
        std::copy(pp, pp + words, s.Prefix.data() + at);
        this->AnnotationRef.XorInto(node.ParentEdge, s.Prefix.data() + at);
      }
    }
    this->SettleCandidates(s, v, d, maxLength);
    if (pending > 0 && (v == stopA || v == stopB) && --pending == 0)
    {
      break;
    }
  }
  this->Settled += static_cast<long long>(s.Count);
  ++this->SearchCount;
}

Cycle SigmaSearch::ExtractWalk(Scratch& s, Id edge) const
{
  const SurfaceMesh& mesh = this->MeshRef;
  const Id a = mesh.EdgeVertices[edge][0], b = mesh.EdgeVertices[edge][1];
  ++s.MarkBase;
  for (Id y = a; y != NoId; y = s.Nodes[y].Parent)
  {
    s.Mark[y] = s.MarkBase;
  }
  Id lca = b;
  while (s.Mark[lca] != s.MarkBase)
  {
    lca = s.Nodes[lca].Parent;
  }
  Cycle c;
  c.Component = mesh.VertexComponent[a];
  c.GeneratorEdge = edge;
  for (Id v = a; v != lca; v = s.Nodes[v].Parent)
  {
    c.Vertices.push_back(v);
    c.Edges.push_back(s.Nodes[v].ParentEdge);
  }
  std::vector<Id> down;
  for (Id v = b; v != lca; v = s.Nodes[v].Parent)
  {
    down.push_back(v);
  }
  c.Vertices.push_back(lca);
  for (auto it = down.rbegin(); it != down.rend(); ++it)
  {
    c.Edges.push_back(s.Nodes[*it].ParentEdge);
    c.Vertices.push_back(*it);
  }
  c.Edges.push_back(edge); // back from b to a
  for (Id e : c.Edges)
  {
    c.Length += mesh.EdgeLength(e);
  }
  return c;
}

/**
 * Offset in Sums of S(v) for a settled vertex v (SigmaLabels): S(root) = 0 and S(u) =
 * S(parent) + l(parent -> u), computed for v and its tree ancestors that lack it, top down.
 * Only candidates the filter is asked about need sums (a few thousand per search at most,
 * against every settled vertex when summed while settling).
 */
size_t SigmaSearch::SumAt(Scratch& s, Id v) const
{
  const SigmaLabels& l = *s.Labels;
  const size_t n = static_cast<size_t>(l.Count);
  if (s.HasSum.size() < static_cast<size_t>(s.Count))
  {
    s.HasSum.resize(s.Count, 0);
    s.Sums.resize(static_cast<size_t>(s.Count) * n, 0);
  }
  s.SumPath.clear();
  for (Id u = v; u != NoId && !s.HasSum[s.Nodes[u].Local]; u = s.Nodes[u].Parent)
  {
    s.SumPath.push_back(u);
  }
  for (auto it = s.SumPath.rbegin(); it != s.SumPath.rend(); ++it)
  {
    const Scratch::Node& node = s.Nodes[*it];
    std::int32_t* mine = s.Sums.data() + static_cast<size_t>(node.Local) * n;
    if (node.Parent != NoId)
    {
      const std::int32_t* parent =
        s.Sums.data() + static_cast<size_t>(s.Nodes[node.Parent].Local) * n;
      std::copy(parent, parent + n, mine);
      const Id e = node.ParentEdge;
      const int sign = this->MeshRef.EdgeVertices[e][0] == node.Parent ? 1 : -1;
      for (Id k = l.EdgeStart[e]; k < l.EdgeStart[e + 1]; ++k)
      {
        mine[l.EntryLabel[k]] += sign * l.EntryValue[k];
      }
    }
    s.HasSum[node.Local] = 1; // the root's stays 0
  }
  return static_cast<size_t>(s.Nodes[v].Local) * n;
}

/** Sorts the search's candidates, keeps the root's greedy basis when reduce (of the
 * accepted candidates only, with a typed reduction). */
std::vector<SigmaFound> SigmaSearch::Select(Scratch& s, Id root, bool reduce, bool withWalks) const
{
  const int words = s.Words;
  s.Sorted.resize(s.Raws.size());
  std::iota(s.Sorted.begin(), s.Sorted.end(), 0);
  std::sort(s.Sorted.begin(), s.Sorted.end(),
    [&](Id x, Id y)
    {
      const auto& p = s.Raws[x];
      const auto& q = s.Raws[y];
      return p.Length < q.Length || (p.Length == q.Length && p.Edge < q.Edge);
    });
  const int bits = this->AnnotationRef.Generators[this->MeshRef.VertexComponent[root]];
  const int rank = s.Labels && s.Labels->Rank > 0 ? std::min(s.Labels->Rank, bits) : bits;
  ClassElimination elimination(reduce ? bits : 0);
  std::vector<SigmaFound> out;
  for (Id i : s.Sorted)
  {
    const Word* cls = s.RawClasses.data() + static_cast<size_t>(i) * words;
    const bool kept = !reduce ||
      (s.Labels ? !elimination.InSpan(cls) && this->Accepted(s, i) && elimination.Insert(cls)
                : elimination.Insert(cls));
    if (!kept)
    {
      if (elimination.Rank() == rank)
      {
        break;
      }
      continue;
    }
    SigmaFound f;
    f.Candidate = { s.Raws[i].Length, root, s.Raws[i].Edge };
    f.Class.assign(cls, cls + words);
    if (withWalks)
    {
      f.Walk = this->ExtractWalk(s, s.Raws[i].Edge);
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<SigmaFound> SigmaSearch::FromRoot(
  Id root, double maxLength, bool reduce, bool withWalks) const
{
  const Id c = this->MeshRef.VertexComponent[root];
  if (c == NoId || !this->MeshRef.Components[c].Valid() || this->AnnotationRef.Generators[c] == 0)
  {
    return {};
  }
  std::unique_ptr<Scratch> s = this->Acquire();
  this->Run(*s, root, 0.5 * maxLength, maxLength, NoId, NoId,
    reduce ? this->AnnotationRef.Generators[c] : 0);
  std::vector<SigmaFound> out = this->Select(*s, root, reduce, withWalks);
  this->Release(std::move(s));
  return out;
}

std::vector<std::vector<SigmaFound>> SigmaSearch::FromRoots(const std::vector<Id>& roots,
  const std::vector<double>& maxLength, bool reduce, bool withWalks, const ParallelFor& pfor) const
{
  std::vector<std::vector<SigmaFound>> out(roots.size());
  auto body = [&](Id begin, Id end)
  {
    for (Id i = begin; i < end; ++i)
    {
      out[i] = this->FromRoot(roots[i], maxLength[i], reduce, withWalks);
    }
  };
  if (pfor)
  {
    pfor(static_cast<Id>(roots.size()), body);
  }
  else
  {
    body(0, static_cast<Id>(roots.size()));
  }
  return out;
}

SigmaCandidates SigmaSearch::Collect(
  const std::vector<Id>& roots, double maxLength, bool reduce, const ParallelFor& pfor) const
{
  SigmaCandidates out;
  if (roots.empty())
  {
    return out;
  }
  const std::vector<double> limits(roots.size(), maxLength);
  std::vector<std::vector<SigmaFound>> found = this->FromRoots(roots, limits, reduce, false, pfor);
  return this->Merge(this->MeshRef.VertexComponent[roots[0]], found);
}

std::vector<SigmaFound> SigmaSearch::FromRootTyped(
  Id root, double maxLength, const SigmaLabels& labels) const
{
  const Id c = this->MeshRef.VertexComponent[root];
  if (c == NoId || !this->MeshRef.Components[c].Valid() || this->AnnotationRef.Generators[c] == 0)
  {
    return {};
  }
  std::unique_ptr<Scratch> s = this->Acquire();
  this->Run(
    *s, root, 0.5 * maxLength, maxLength, NoId, NoId, this->AnnotationRef.Generators[c], &labels);
  std::vector<SigmaFound> out = this->Select(*s, root, true, false);
  this->Release(std::move(s));
  return out;
}

SigmaCandidates SigmaSearch::CollectTyped(const std::vector<Id>& roots, double maxLength,
  const SigmaLabels& labels, const ParallelFor& pfor) const
{
  if (roots.empty())
  {
    return SigmaCandidates();
  }
  std::vector<std::vector<SigmaFound>> found(roots.size());
  auto body = [&](Id begin, Id end)
  {
    for (Id i = begin; i < end; ++i)
    {
      found[i] = this->FromRootTyped(roots[i], maxLength, labels);
    }
  };
  if (pfor)
  {
    pfor(static_cast<Id>(roots.size()), body);
  }
  else
  {
    body(0, static_cast<Id>(roots.size()));
  }
  return this->Merge(this->MeshRef.VertexComponent[roots[0]], found);
}

/** The roots' lists merged into one stream sorted by the greedy's order. */
SigmaCandidates SigmaSearch::Merge(Id component, std::vector<std::vector<SigmaFound>>& found) const
{
  SigmaCandidates out;
  out.Component = component;
  out.Bits = this->AnnotationRef.Generators[out.Component];
  out.Words = this->AnnotationRef.Words(out.Component);
  std::vector<std::pair<SigmaCandidate, const Word*>> all;
  for (const auto& list : found)
  {
    for (const SigmaFound& f : list)
    {
      all.push_back({ f.Candidate, f.Class.data() });
    }
  }
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [cand, cls] : all)
  {
    out.Items.push_back(cand);
    out.Classes.insert(out.Classes.end(), cls, cls + out.Words);
  }
  return out;
}

Cycle SigmaSearch::Walk(Id root, Id edge) const
{
  const SurfaceMesh& mesh = this->MeshRef;
  const Id c = mesh.VertexComponent[root];
  if (c == NoId || !mesh.Components[c].Valid() ||
    mesh.VertexComponent[mesh.EdgeVertices[edge][0]] != c)
  {
    return Cycle();
  }
  std::unique_ptr<Scratch> s = this->Acquire();
  this->Run(*s, root, std::numeric_limits<double>::infinity(), -1.0, mesh.EdgeVertices[edge][0],
    mesh.EdgeVertices[edge][1], 0);
  Cycle walk = this->ExtractWalk(*s, edge);
  this->Release(std::move(s));
  return walk;
}

std::vector<Id> SigmaSearch::Net(Id component, double spacing) const
{
  const SurfaceMesh& mesh = this->MeshRef;
  std::vector<double> covered(mesh.NumberOfPoints, std::numeric_limits<double>::infinity());
  std::vector<Id> centers;
  RadixHeap heap;
  for (Id y = 0; y < mesh.NumberOfPoints; ++y)
  {
    if (mesh.VertexComponent[y] != component || covered[y] <= spacing)
    {
      continue;
    }
    centers.push_back(y);
    covered[y] = 0.0;
    heap.Clear();
    heap.Push(0.0, y);
    while (!heap.Empty())
    {
      const RadixHeap::Item item = heap.Pop();
      const double d = RadixHeap::ValueOf(item.Key);
      if (d > covered[item.Vertex])
      {
        continue; // stale, or reached closer from an earlier center
      }
      for (Id i = this->ArcStart[item.Vertex]; i < this->ArcStart[item.Vertex + 1]; ++i)
      {
        const double nd = d + this->Arcs[i].Cost;
        if (nd <= spacing && nd < covered[this->Arcs[i].To])
        {
          covered[this->Arcs[i].To] = nd;
          heap.Push(nd, this->Arcs[i].To);
        }
      }
    }
  }
  return centers;
}

double SigmaSearch::WalkCost(const Cycle& walk) const
{
  double sum = 0.0;
  for (Id e : walk.Edges)
  {
    sum += this->CostRef[e];
  }
  return sum;
}

} // namespace curvaturecycles
