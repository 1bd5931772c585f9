// SPDX-License-Identifier: BSD-3-Clause
#include "CycleTightening.h"

#include <cmath>

namespace curvaturecycles
{

namespace
{

double Distance(const SurfaceMesh& m, Id a, Id b)
{
  const double* p = &m.Points[3 * static_cast<size_t>(a)];
  const double* q = &m.Points[3 * static_cast<size_t>(b)];
  return std::sqrt(
    (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

/** The walk as a circular doubly linked list, so local moves cost O(1). */
struct Walk
{
  std::vector<Id> Vertex, Prev, Next;
  std::vector<unsigned char> Alive;
  Id Live = 0;
  Id Add(Id v)
  {
    this->Vertex.push_back(v);
    this->Prev.push_back(NoId);
    this->Next.push_back(NoId);
    this->Alive.push_back(1);
    ++this->Live;
    return static_cast<Id>(this->Vertex.size()) - 1;
  }
  void Link(Id a, Id b)
  {
    this->Next[a] = b;
    this->Prev[b] = a;
  }
  void Kill(Id a)
  {
    this->Alive[a] = 0;
    --this->Live;
  }
};

/**
 * The star of v: the ring of neighbours in ccw order, and for each ring[i] the third vertex
 * of the face of the half-edge v -> ring[i] when that face is a real triangle (NoId
 * otherwise). Both local moves read it, so each popped walk vertex costs one rotation
 * (Gather) or one read of the precomputed VertexStars (View) instead of three rotations.
 */
struct Star
{
  std::vector<Id> OwnRing, OwnThird;
  const Id* Ring = nullptr;
  const Id* Third = nullptr;
  Id Size = 0;
  bool AllTriangles = true; ///< every face at v is a real triangle: the star is a disk

  void Gather(const SurfaceMesh& m, Id v)
  {
    this->OwnRing.clear();
    this->OwnThird.clear();
    this->AllTriangles = true;
    const Id h0 = m.VertexHalfEdge[v];
    Id h = h0;
    do
    {
      const Id f = m.HalfEdgeFace[h];
      const bool triangle = !m.IsVirtualFace(f) && m.FaceOffsets[f + 1] - m.FaceOffsets[f] == 3;
      this->AllTriangles = this->AllTriangles && triangle;
      this->OwnRing.push_back(m.Target(h));
      this->OwnThird.push_back(triangle ? m.Target(m.Next(h)) : NoId);
      h = m.RotateCcw(h);
    } while (h != h0);
    this->Ring = this->OwnRing.data();
    this->Third = this->OwnThird.data();
    this->Size = static_cast<Id>(this->OwnRing.size());
  }

  void View(const VertexStars& stars, Id v)
  {
    const Id b = stars.Start[v];
    this->Ring = stars.Ring.data() + b;
    this->Third = stars.Third.data() + b;
    this->Size = stars.Start[v + 1] - b;
    this->AllTriangles = stars.AllTriangles[v] != 0;
  }

  void Load(const SurfaceMesh& m, const VertexStars* stars, Id v)
  {
    if (stars)
    {
      this->View(*stars, v);
    }
    else
    {
      this->Gather(m, v);
    }
  }

  /** The paper's rule: u, v, w span a real triangle (the edges u-v and v-w are two of its
   * sides), so the walk u-v-w may go u-w. */
  bool Shortcut(Id u, Id w) const
  {
    for (Id i = 0; i < this->Size; ++i)
    {
      if ((this->Ring[i] == u && this->Third[i] == w) ||
        (this->Ring[i] == w && this->Third[i] == u))
      {
        return true;
      }
    }
    return false;
  }
};

/**
 * Shorter ring arc from u to w around v (excluding u and w), if shorter than u-v-w. The
 * walk goes t-u-v-w-s: an arc that starts at t (or ends at s) makes a backtrack t-u-t that
 * the next move cancels, so its length counts minus twice |tu| (|ws|). This lets a U-turn
 * of the walk (along an arc, across, and back along the next arc) shrink one vertex at a
 * time, where the arc alone is no shorter than u-v-w.
 */
bool ShorterRingArc(const SurfaceMesh& m, Id t, Id u, Id v, Id w, Id s, const Star& star,
  std::vector<Id>& arc, bool& cancelFirst, bool& cancelLast)
{
  if (!star.AllTriangles)
  {
    return false;
  }
  const Id* ring = star.Ring;
  const Id n = star.Size;
  Id iu = NoId, iw = NoId;
  for (Id i = 0; i < n; ++i)
  {
    iu = ring[i] == u ? i : iu;
    iw = ring[i] == w ? i : iw;
  }
  if (iu == NoId || iw == NoId || iu == iw)
  {
    return false;
  }
  const double through = Distance(m, u, v) + Distance(m, v, w);
  double best = through * (1.0 - 1e-9);
  bool found = false;
  for (int dir : { 1, -1 })
  {
    double len = 0.0;
    for (Id i = iu; i != iw; i = (i + dir + n) % n)
    {
      len += Distance(m, ring[i], ring[(i + dir + n) % n]);
    }
    const Id first = ring[(iu + dir + n) % n], last = ring[(iw - dir + n) % n];
    const bool backFirst = first != w && first == t;
    const bool backLast = last != u && last == s && first != last;
    len -= (backFirst ? 2.0 * Distance(m, t, u) : 0.0) + (backLast ? 2.0 * Distance(m, w, s) : 0.0);
    if (len < best)
    {
      best = len;
      found = true;
      cancelFirst = backFirst;
      cancelLast = backLast;
      arc.clear();
      for (Id i = (iu + dir + n) % n; i != iw; i = (i + dir + n) % n)
      {
        arc.push_back(ring[i]);
      }
    }
  }
  return found;
}

/** The cycle's walk as a circular list, vertex i linked to i + 1. */
Walk WalkOf(const Cycle& cycle)
{
  const Id n = static_cast<Id>(cycle.Vertices.size());
  Walk walk;
  for (Id i = 0; i < n; ++i)
  {
    walk.Add(cycle.Vertices[i]);
  }
  for (Id i = 0; i < n; ++i)
  {
    walk.Link(i, (i + 1) % n);
  }
  return walk;
}

/** Move 1, a backtrack u-v-u (contractible): drop v and the second u. */
void CancelBacktrack(Walk& walk, Id x, std::vector<Id>& work)
{
  const Id p = walk.Prev[x], q = walk.Next[x];
  walk.Kill(x);
  walk.Kill(q);
  walk.Link(p, walk.Next[q]);
  work.push_back(p);
  work.push_back(walk.Next[p]);
}

/** Move 2, the paper's (Sec. 3.3): u-v-w spans a real triangle, so the walk goes u-w. */
void ShortcutTriangle(Walk& walk, Id x, std::vector<Id>& work)
{
  const Id p = walk.Prev[x], q = walk.Next[x];
  walk.Kill(x);
  walk.Link(p, q);
  work.push_back(p);
  work.push_back(q);
}

/**
 * Move 3, the wider search: u-v-w becomes the shorter arc of v's ring (ShorterRingArc),
 * and the backtracks the arc was measured without are cancelled at once, so that no other
 * move counts on the same edges (the walk is at least 6 long, so the ends differ).
 */
void TakeRingArc(Walk& walk, Id x, const std::vector<Id>& arc, bool cancelFirst, bool cancelLast,
  std::vector<Id>& work)
{
  const Id p = walk.Prev[x], q = walk.Next[x];
  walk.Kill(x);
  Id last = p, first = NoId;
  for (Id a : arc)
  {
    const Id y = walk.Add(a);
    walk.Link(last, y);
    work.push_back(y);
    first = first == NoId ? y : first;
    last = y;
  }
  walk.Link(last, q);
  work.push_back(p);
  work.push_back(q);
  if (cancelFirst)
  {
    const Id before = walk.Prev[p];
    walk.Kill(p);
    walk.Kill(first);
    walk.Link(before, walk.Next[first]);
    work.push_back(before);
  }
  if (cancelLast)
  {
    const Id after = walk.Next[q], back = walk.Prev[q];
    walk.Kill(q);
    walk.Kill(after);
    walk.Link(back, walk.Next[after]);
    work.push_back(back);
  }
}

} // namespace

Id FindEdge(const SurfaceMesh& m, Id a, Id b)
{
  const Id h0 = m.VertexHalfEdge[a];
  Id h = h0;
  do
  {
    if (m.Target(h) == b)
    {
      return m.HalfEdgeEdge[h];
    }
    h = m.RotateCcw(h);
  } while (h != h0);
  return NoId;
}

double WalkLength(const SurfaceMesh& mesh, const Cycle& cycle)
{
  double length = 0.0;
  for (Id e : cycle.Edges)
  {
    length += mesh.EdgeLength(e);
  }
  return length;
}

namespace
{

/** FindEdge, read from the stars when there are some (the same first match). */
Id EdgeBetween(const SurfaceMesh& m, const VertexStars* stars, Id a, Id b)
{
  if (!stars)
  {
    return FindEdge(m, a, b);
  }
  for (Id i = stars->Start[a]; i < stars->Start[a + 1]; ++i)
  {
    if (stars->Ring[i] == b)
    {
      return stars->Edge[i];
    }
  }
  return NoId;
}

/** The walk's live vertices from the first, with their edges, as a cycle like `like`. */
Cycle CycleOfWalk(
  const SurfaceMesh& m, const VertexStars* stars, const Walk& walk, const Cycle& like)
{
  Id start = 0;
  while (!walk.Alive[start])
  {
    ++start;
  }
  Cycle out = like;
  out.Vertices.clear();
  out.Edges.clear();
  Id x = start;
  do
  {
    out.Vertices.push_back(walk.Vertex[x]);
    out.Edges.push_back(EdgeBetween(m, stars, walk.Vertex[x], walk.Vertex[walk.Next[x]]));
    x = walk.Next[x];
  } while (x != start);
  out.Length = WalkLength(m, out);
  return out;
}

} // namespace

VertexStars BuildVertexStars(const SurfaceMesh& m, const ParallelFor& parallelFor)
{
  VertexStars stars;
  const Id np = m.NumberOfPoints;
  auto valid = [&](Id v)
  {
    const Id c = m.VertexComponent[v];
    return c != NoId && m.VertexHalfEdge[v] != NoId && m.Components[c].Valid();
  };
  // Ring sizes are the vertex degrees: one streaming pass over the half-edges.
  stars.Start.assign(static_cast<size_t>(np) + 1, 0);
  for (Id h = 0; h < m.NumberOfHalfEdges(); ++h)
  {
    ++stars.Start[m.Origin(h) + 1];
  }
  for (Id v = 0; v < np; ++v)
  {
    stars.Start[v + 1] = stars.Start[v] + (valid(v) ? stars.Start[v + 1] : 0);
  }
  const size_t slots = static_cast<size_t>(stars.Start[np]);
  stars.Ring.resize(slots);
  stars.Third.resize(slots);
  stars.Edge.resize(slots);
  stars.AllTriangles.assign(np, 0);
  auto fill = [&](Id begin, Id end)
  {
    for (Id v = begin; v < end; ++v)
    {
      if (stars.Start[v] == stars.Start[v + 1])
      {
        continue;
      }
      bool all = true;
      Id i = stars.Start[v];
      const Id h0 = m.VertexHalfEdge[v];
      Id h = h0;
      do
      {
        const Id f = m.HalfEdgeFace[h];
        const bool triangle = !m.IsVirtualFace(f) && m.FaceOffsets[f + 1] - m.FaceOffsets[f] == 3;
        all = all && triangle;
        stars.Ring[i] = m.Target(h);
        stars.Third[i] = triangle ? m.Target(m.Next(h)) : NoId;
        stars.Edge[i] = m.HalfEdgeEdge[h];
        ++i;
        h = m.RotateCcw(h);
      } while (h != h0 && i < stars.Start[v + 1]);
      stars.AllTriangles[v] = all ? 1 : 0;
    }
  };
  if (parallelFor)
  {
    parallelFor(np, fill);
  }
  else
  {
    fill(0, np);
  }
  return stars;
}

Id TightenCycle(const SurfaceMesh& m, Cycle& cycle, bool widerSearch, const VertexStars* stars)
{
  const Id n = static_cast<Id>(cycle.Vertices.size());
  if (n < 3)
  {
    return 0;
  }
  Walk walk = WalkOf(cycle);
  std::vector<Id> work(walk.Vertex.size());
  for (Id i = 0; i < n; ++i)
  {
    work[i] = n - 1 - i;
  }
  Star star;
  std::vector<Id> arc;
  bool cancelFirst = false, cancelLast = false;
  Id moves = 0;
  const Id budget = 64 * n + 4096; // strict shortening terminates; this guards rounding
  while (!work.empty() && walk.Live > 3 && moves < budget)
  {
    const Id x = work.back();
    work.pop_back();
    if (!walk.Alive[x])
    {
      continue;
    }
    const Id p = walk.Prev[x], q = walk.Next[x];
    const Id u = walk.Vertex[p], v = walk.Vertex[x], w = walk.Vertex[q];
    if (u == w)
    {
      CancelBacktrack(walk, x, work);
      ++moves;
      continue;
    }
    star.Load(m, stars, v);
    if (star.Shortcut(u, w))
    {
      ShortcutTriangle(walk, x, work);
      ++moves;
    }
    else if (widerSearch &&
      ShorterRingArc(m, walk.Live > 5 ? walk.Vertex[walk.Prev[p]] : NoId, u, v, w,
        walk.Live > 5 ? walk.Vertex[walk.Next[q]] : NoId, star, arc, cancelFirst, cancelLast))
    {
      TakeRingArc(walk, x, arc, cancelFirst, cancelLast, work);
      ++moves;
    }
  }
  if (walk.Live < 3)
  {
    return 0; // only a contractible walk collapses; keep the input unchanged
  }
  cycle = CycleOfWalk(m, stars, walk, cycle);
  return moves;
}

} // namespace curvaturecycles
