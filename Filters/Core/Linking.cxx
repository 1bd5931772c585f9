// SPDX-License-Identifier: BSD-3-Clause
#include "Linking.h"

#include "Intersection.h"

#include <Eigen/Dense>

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

const double Pi = std::acos(-1.0);

/** Signed solid angle of the triangle abc seen from the origin (Van Oosterom, Strackee). */
double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

/** An axis-aligned box. */
struct Box
{
  Vec3 Lo, Hi;
  /** Is it disjoint from [lo, hi]? (Six comparisons, no early exit: cheaper than branches.) */
  bool Disjoint(const Vec3& lo, const Vec3& hi) const
  {
    // int, not bool, operands: '|' on bools is what clang's -Wbitwise-instead-of-logical flags.
    const int apart = int(this->Lo[0] > hi[0]) | int(this->Lo[1] > hi[1]) |
      int(this->Lo[2] > hi[2]) | int(this->Hi[0] < lo[0]) | int(this->Hi[1] < lo[1]) |
      int(this->Hi[2] < lo[2]);
    return apart != 0;
  }
};

/**
 * Segments of closed polygons in a bounding-volume tree over runs of consecutive
 * segments (curves are coherent in space, so runs are compact): leaves of 8 segments, each
 * level pairs the nodes of the level below. A node is one box, a segment one record (its
 * ends and box): a query reads them in few cache lines. Traversed with an explicit stack
 * (one per thread: curves are shortened in parallel). Which segments are tested exactly
 * does not depend on the layout: a query is true iff some segment is within the margin.
 */
class SegmentTree
{
public:
  explicit SegmentTree(const std::vector<std::vector<Vec3>>& curves)
  {
    for (const auto& c : curves)
    {
      const size_t n = c.size();
      for (size_t i = 0; i < n; ++i)
      {
        const Vec3 &p = c[i], &q = c[(i + 1) % n];
        this->Segments.push_back({ p, q, { p.cwiseMin(q), p.cwiseMax(q) } });
      }
    }
    DropRepeatedSegments();
    const size_t count = this->Segments.size();
    const size_t leaves = (count + LeafSize - 1) / LeafSize;
    this->Nodes.emplace_back(leaves);
    for (size_t l = 0; l < leaves; ++l)
    {
      Box box = this->Segments[l * LeafSize].Bounds;
      for (size_t s = l * LeafSize; s < std::min(count, (l + 1) * LeafSize); ++s)
      {
        box.Lo = box.Lo.cwiseMin(this->Segments[s].Bounds.Lo);
        box.Hi = box.Hi.cwiseMax(this->Segments[s].Bounds.Hi);
      }
      this->Nodes[0][l] = box;
    }
    while (this->Nodes.back().size() > 1)
    {
      const std::vector<Box>& below = this->Nodes.back();
      std::vector<Box> level((below.size() + 1) / 2);
      for (size_t i = 0; i < level.size(); ++i)
      {
        level[i] = below[2 * i];
        if (2 * i + 1 < below.size())
        {
          level[i].Lo = level[i].Lo.cwiseMin(below[2 * i + 1].Lo);
          level[i].Hi = level[i].Hi.cwiseMax(below[2 * i + 1].Hi);
        }
      }
      this->Nodes.push_back(std::move(level));
    }
    // One array, level by level (a node is read without a second indirection).
    for (const std::vector<Box>& level : this->Nodes)
    {
      this->LevelStart.push_back(this->Flat.size());
      this->LevelSize.push_back(level.size());
      this->Flat.insert(this->Flat.end(), level.begin(), level.end());
    }
    this->Nodes.clear();
  }

  /**
   * A query triangle abc: its box grown by the margin, and (prepared on the first segment
   * that reaches it) its unit normal and edge normals for the quick rejections.
   */
  struct Query
  {
    Vec3 A, B, C, Lo, Hi;
    Vec3 Normal;
    std::array<Vec3, 3> EdgeNormal;
    bool Planar = false, Prepared = false;

    Query(const Vec3& a, const Vec3& b, const Vec3& c, double margin)
      : A(a)
      , B(b)
      , C(c)
      , Lo(a.cwiseMin(b).cwiseMin(c).array() - margin)
      , Hi(a.cwiseMax(b).cwiseMax(c).array() + margin)
    {
    }

    void Prepare()
    {
      this->Prepared = true;
      this->Normal = (this->B - this->A).cross(this->C - this->A);
      const double area2 = this->Normal.norm();
      this->Planar =
        area2 > 1e-12 * ((this->B - this->A).squaredNorm() + (this->C - this->A).squaredNorm());
      if (this->Planar)
      {
        this->Normal /= area2;
        this->EdgeNormal = { (this->B - this->A).cross(this->Normal).normalized(),
          (this->C - this->B).cross(this->Normal).normalized(),
          (this->A - this->C).cross(this->Normal).normalized() };
      }
    }
  };

  /**
   * The first of the query triangles [0, count) that some segment comes within margin of
   * (count if none), in one traversal with the box of them all. A segment is tested
   * against a triangle exactly (SegmentTriangleDistance) unless its box misses the
   * triangle's, both its ends lie beyond margin on one side of the triangle's plane, or
   * beyond 1.000001 margin outside one edge's plane (through the edge, across the
   * triangle's plane, outward): a margin far above rounding, so the exact distance would
   * agree.
   */
  size_t FirstNear(Query* queries, size_t count, double margin) const
  {
    if (this->Segments.empty() || count == 0)
    {
      return count;
    }
    Vec3 lo = queries[0].Lo, hi = queries[0].Hi;
    for (size_t t = 1; t < count; ++t)
    {
      lo = lo.cwiseMin(queries[t].Lo);
      hi = hi.cwiseMax(queries[t].Hi);
    }
    size_t first = count;
    // Depth-first: at most one pending sibling per level, so the stack stays shallow. (A
    // struct without initializers: the stack is not zeroed on every query, as an array of
    // std::pair would be.)
    struct Pending
    {
      size_t Level, Index;
    };
    std::array<Pending, 2 * MaximumLevels> stack;
    size_t top = 0;
    stack[top++] = { this->LevelStart.size() - 1, 0 };
    while (top > 0 && first > 0)
    {
      const auto [level, i] = stack[--top];
      if (this->Flat[this->LevelStart[level] + i].Disjoint(lo, hi))
      {
        continue;
      }
      if (level > 0)
      {
        stack[top++] = { level - 1, 2 * i };
        if (2 * i + 1 < this->LevelSize[level - 1])
        {
          stack[top++] = { level - 1, 2 * i + 1 };
        }
        continue;
      }
      for (size_t s = i * LeafSize; s < std::min(this->Segments.size(), (i + 1) * LeafSize); ++s)
      {
        const Segment& g = this->Segments[s];
        if (g.Bounds.Disjoint(lo, hi))
        {
          continue;
        }
        for (size_t t = 0; t < first; ++t)
        {
          if (SegmentNear(g, queries[t], margin))
          {
            first = t;
            break;
          }
        }
      }
    }
    return first;
  }

private:
  struct Segment
  {
    Vec3 P, Q;
    Box Bounds;
  };

  static bool SegmentNear(const Segment& g, Query& q, double margin)
  {
    if (g.Bounds.Disjoint(q.Lo, q.Hi))
    {
      return false;
    }
    if (!q.Prepared)
    {
      q.Prepare();
    }
    if (q.Planar)
    {
      const double dp = q.Normal.dot(g.P - q.A), dq = q.Normal.dot(g.Q - q.A);
      if ((dp > margin && dq > margin) || (dp < -margin && dq < -margin))
      {
        return false;
      }
      const double slab = 1.000001 * margin;
      const std::array<const Vec3*, 3> edgeStart{ &q.A, &q.B, &q.C };
      for (int k = 0; k < 3; ++k)
      {
        if (q.EdgeNormal[k].dot(g.P - *edgeStart[k]) > slab &&
          q.EdgeNormal[k].dot(g.Q - *edgeStart[k]) > slab)
        {
          return false;
        }
      }
    }
    return SegmentTriangleDistance(g.P, g.Q, q.A, q.B, q.C) <= margin;
  }

  /**
   * Drops repeated segments (the same two end points in the same order: the exact distance
   * is not symmetric to the last bit), keeping the first of each: push-offs of cycles that
   * share edges often coincide there, and a query asks only whether some segment is near.
   */
  void DropRepeatedSegments()
  {
    const size_t count = this->Segments.size();
    const auto key = [&](size_t s)
    {
      const Segment& g = this->Segments[s];
      return std::array<double, 6>{ g.P[0], g.P[1], g.P[2], g.Q[0], g.Q[1], g.Q[2] };
    };
    std::vector<std::pair<std::array<double, 6>, std::uint32_t>> keys(count);
    for (size_t s = 0; s < count; ++s)
    {
      keys[s] = { key(s), static_cast<std::uint32_t>(s) };
    }
    std::sort(keys.begin(), keys.end());
    std::vector<unsigned char> repeated(count, 0);
    for (size_t k = 1; k < count; ++k)
    {
      repeated[keys[k].second] = keys[k].first == keys[k - 1].first;
    }
    size_t kept = 0;
    for (size_t s = 0; s < count; ++s)
    {
      if (!repeated[s])
      {
        this->Segments[kept++] = this->Segments[s];
      }
    }
    this->Segments.resize(kept);
  }

  static constexpr size_t LeafSize = 8;
  /** Levels of a tree over 2^62 segments: more than memory holds. */
  static constexpr size_t MaximumLevels = 64;
  std::vector<Segment> Segments;
  std::vector<std::vector<Box>> Nodes; ///< per level, level 0 = leaves (while building)
  std::vector<Box> Flat;               ///< the nodes, level 0 first
  std::vector<size_t> LevelStart, LevelSize;
};

/** Fan triangles tried at most at once by a run of ShortenScan (doubling from 1). */
constexpr size_t MaximumFan = 64;

/**
 * One scan of Shorten over points (a closed polygon read as a path from points[0] to its
 * last vertex, both kept): from each kept vertex p_i (the anchor) the run p_{i+1}, p_{i+2},
 * ... is dropped for as long as each fan triangle p_i p_k p_{k+1} is clear of the obstacles
 * and its chord p_i p_{k+1} at most sqrt(longest): dropping p_k across that triangle is a
 * homotopy in their complement, given that p_{i+1} .. p_{k-1} are gone. The first p_k that
 * cannot go is kept and becomes the next anchor. The triangles are tested in blocks of
 * doubling size (one tree traversal per block), so a long run costs few traversals. At
 * least 3 vertices stay.
 */
std::vector<Vec3> ShortenScan(const std::vector<Vec3>& points, const SegmentTree& obstacles,
  double margin, double longest, std::vector<SegmentTree::Query>& fan)
{
  const size_t n = points.size();
  std::vector<Vec3> kept{ points[0] };
  kept.reserve(n);
  size_t anchor = 0, k = 1, block = 1;
  while (k + 1 < n)
  {
    // Vertices now: kept, then points k .. n-1; each drop removes one.
    const size_t allowed = kept.size() + (n - k) - 3;
    const size_t most = std::min({ block, n - 1 - k, allowed });
    fan.clear();
    while (
      fan.size() < most && (points[k + fan.size() + 1] - points[anchor]).squaredNorm() <= longest)
    {
      fan.emplace_back(points[anchor], points[k + fan.size()], points[k + fan.size() + 1], margin);
    }
    const size_t clear = obstacles.FirstNear(fan.data(), fan.size(), margin);
    k += clear;
    if (clear == most && clear == block && k + 1 < n)
    {
      block = std::min(2 * block, MaximumFan); // the whole block went: try a longer one
      continue;
    }
    if (clear == allowed)
    {
      break; // no vertex may go any more
    }
    // p_k stays (its triangle meets an obstacle or its chord is too long): the next anchor.
    kept.push_back(points[k]);
    anchor = k++;
    block = 1;
  }
  kept.insert(kept.end(), points.begin() + k, points.end());
  return kept;
}

/**
 * Vertex removal along a closed polygon by ShortenScan (each drop a homotopy across a
 * triangle clear of the obstacles). A scan never drops its first or last vertex, so scans
 * start at rotated positions until two in a row drop nothing. At least 3 vertices stay.
 */
std::vector<Vec3> Shorten(std::vector<Vec3> points, const SegmentTree& obstacles, double margin)
{
  // Chords at most 64 median edges long: longer triangles cost more to test than the
  // Gauss terms they save.
  std::vector<double> lengths;
  for (size_t i = 0; i < points.size(); ++i)
  {
    lengths.push_back((points[(i + 1) % points.size()] - points[i]).squaredNorm());
  }
  double longest = 0.0;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    longest = 64.0 * 64.0 * lengths[lengths.size() / 2];
  }
  std::vector<SegmentTree::Query> fan;
  fan.reserve(MaximumFan);
  int quiet = 0;
  while (points.size() > 3 && quiet < 2)
  {
    const size_t n = points.size();
    std::vector<Vec3> kept = ShortenScan(points, obstacles, margin, longest, fan);
    quiet = kept.size() < n ? 0 : quiet + 1;
    points = std::move(kept);
    std::rotate(points.begin(), points.begin() + points.size() / 2, points.end());
  }
  return points;
}

} // namespace

double SegmentPairLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4)
{
  // The directions from a point of p1p2 to a point of p3p4 are those of the parallelogram
  // (p3p4) - (p1p2), a planar convex polygon; its solid angle is the Gauss integral * 4 pi.
  const Vec3 u1 = p3 - p1, u2 = p4 - p1, u3 = p4 - p2, u4 = p3 - p2;
  const double omega = TriangleSolidAngle(u1, u2, u3) + TriangleSolidAngle(u1, u3, u4);
  return -omega / (4.0 * Pi);
}

double PolygonLinking(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  double sum = 0.0;
  const size_t na = a.size(), nb = b.size();
  for (size_t i = 0; i < na; ++i)
  {
    const Vec3& p1 = a[i];
    const Vec3& p2 = a[(i + 1) % na];
    for (size_t j = 0; j < nb; ++j)
    {
      sum += SegmentPairLinking(p1, p2, b[j], b[(j + 1) % nb]);
    }
  }
  return sum;
}

std::vector<std::vector<Vec3>> ShortenAgainst(const std::vector<std::vector<Vec3>>& curves,
  const std::vector<std::vector<Vec3>>& obstacles, double margin, const ParallelFor& pfor)
{
  const SegmentTree tree(obstacles);
  std::vector<std::vector<Vec3>> out(curves.size());
  const auto body = [&](Id begin, Id end)
  {
    for (Id k = begin; k < end; ++k)
    {
      out[k] = Shorten(curves[k], tree, margin);
    }
  };
  if (pfor)
  {
    pfor(static_cast<Id>(curves.size()), body);
  }
  else
  {
    body(0, static_cast<Id>(curves.size()));
  }
  return out;
}

LinkingNumbers ComputeLinkingNumbers(const std::vector<std::vector<Vec3>>& inner,
  const std::vector<std::vector<Vec3>>& outer, double margin, const LinkingOptions& options)
{
  LinkingNumbers result;
  result.Rows = static_cast<Id>(inner.size());
  result.Columns = static_cast<Id>(outer.size());
  result.Matrix.assign(static_cast<size_t>(result.Rows) * result.Columns, 0);
  // Inner curves shortened in the complement of the outer ones, then the outer curves in
  // the complement of the shortened inner ones: both homotopies keep every linking number.
  const std::vector<std::vector<Vec3>> a = ShortenAgainst(inner, outer, margin, options.For);
  const std::vector<std::vector<Vec3>> b = ShortenAgainst(outer, a, margin, options.For);
  std::vector<double> values(result.Matrix.size(), 0.0);
  const auto rows = [&](Id begin, Id end)
  {
    for (Id i = begin; i < end; ++i)
    {
      for (Id j = 0; j < result.Columns; ++j)
      {
        values[static_cast<size_t>(i) * result.Columns + j] = PolygonLinking(a[i], b[j]);
      }
    }
  };
  if (options.For)
  {
    options.For(result.Rows, rows);
  }
  else
  {
    rows(0, result.Rows);
  }
  for (size_t k = 0; k < values.size(); ++k)
  {
    const double r = std::round(values[k]);
    result.MaximumRoundingError = std::max(result.MaximumRoundingError, std::abs(values[k] - r));
    result.Matrix[k] = static_cast<int>(r);
  }
  for (const auto& c : a)
  {
    for (const auto& d : b)
    {
      result.SegmentPairs += static_cast<Id>(c.size() * d.size());
    }
  }
  result.Valid = result.MaximumRoundingError <= options.RoundingTolerance;
  return result;
}

namespace
{

/** A fan triangle of a real face around a vertex. */
struct StarTriangle
{
  std::array<Id, 3> Ids;
  std::array<Vec3, 3> Points;
  Vec3 Normal; ///< unit, outward
  Vec3 Area;   ///< outward, twice the area
};

/** The fan triangles of the real faces around a vertex, with outward unit normals: one
 * record each (one allocation per star, not one per field). */
using Star = std::vector<StarTriangle>;

/**
 * The outgoing half-edges of each of `vertices`, ccw from VertexHalfEdge, as CSR (start,
 * halfEdges). The rotations of Lanes vertices advance in turn: on a large mesh every step
 * is a cache miss, and independent chains let the misses overlap.
 */
void StarHalfEdges(const SurfaceMesh& m, const std::vector<Id>& vertices, std::vector<Id>& start,
  std::vector<Id>& halfEdges)
{
  constexpr size_t Lanes = 8;
  thread_local std::array<std::vector<Id>, Lanes> lane;
  const size_t n = vertices.size();
  start.assign(n + 1, 0);
  halfEdges.clear();
  for (size_t base = 0; base < n; base += Lanes)
  {
    const size_t k = std::min(Lanes, n - base);
    std::array<Id, Lanes> first, h;
    size_t live = 0;
    for (size_t i = 0; i < k; ++i)
    {
      first[i] = h[i] = m.VertexHalfEdge[vertices[base + i]];
      lane[i].clear();
      live += h[i] != NoId;
    }
    while (live > 0)
    {
      for (size_t i = 0; i < k; ++i)
      {
        if (h[i] == NoId)
        {
          continue;
        }
        lane[i].push_back(h[i]);
        const Id next = m.RotateCcw(h[i]);
        h[i] = next == first[i] ? NoId : next;
        live -= h[i] == NoId;
      }
    }
    for (size_t i = 0; i < k; ++i)
    {
      halfEdges.insert(halfEdges.end(), lane[i].begin(), lane[i].end());
      start[base + i + 1] = static_cast<Id>(halfEdges.size());
    }
  }
}

/** The star of v from its outgoing half-edges (StarHalfEdges); returns the squared length of the
 * shortest edge at v (each edge at v is the edge of one outgoing half-edge), computed as
 * SurfaceMesh::EdgeLength does. */
double GatherStar(
  const SurfaceMesh& m, Id v, const Id* halfEdges, const Id* halfEdgesEnd, int outward, Star& star)
{
  // Cleared, not freed: the frames of PushOff are reused (thread_local), so after the
  // first cycles no allocation happens here.
  if (star.capacity() == 0)
  {
    // A first use: room for a typical star at once (the frames are reused afterwards).
    constexpr size_t Typical = 8;
    star.reserve(Typical);
  }
  star.clear();
  double shortest = std::numeric_limits<double>::infinity();
  for (const Id* it = halfEdges; it != halfEdgesEnd; ++it)
  {
    const Id h = *it;
    const Id f = m.HalfEdgeFace[h];
    const Id begin = m.FaceOffsets[f], end = m.FaceOffsets[f + 1];
    {
      const Id w = m.FaceVertices[h + 1 < end ? h + 1 : begin];
      const double* a = &m.Points[3 * static_cast<size_t>(std::min(v, w))];
      const double* b = &m.Points[3 * static_cast<size_t>(std::max(v, w))];
      shortest = std::min(shortest,
        (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
    }
    if (!m.IsVirtualFace(f))
    {
      for (Id k = begin + 1; k + 1 < end; ++k)
      {
        const std::array<Id, 3> ids{ m.FaceVertices[begin], m.FaceVertices[k],
          m.FaceVertices[k + 1] };
        const std::array<Vec3, 3> p{ PointOf(m, ids[0]), PointOf(m, ids[1]), PointOf(m, ids[2]) };
        const Vec3 area = outward * (p[1] - p[0]).cross(p[2] - p[0]);
        const double len = area.norm();
        star.push_back({ ids, p, len > 0.0 ? Vec3(area / len) : Vec3::Zero(), area });
      }
    }
  }
  return shortest;
}

/**
 * Push direction at a vertex: the area-weighted normal of its star when it clears every
 * triangle's plane by a margin of 0.1 (then the unit-weighted one); otherwise the direction
 * with the largest margin, the point of the hull of the unit normals nearest the origin
 * (max over |d| = 1 of min n . d is its distance; by Caratheodory a triangle of normals
 * holds it). kappa = the margin; false if no direction clears them all.
 */
bool PushDirection(const Star& star, Vec3& direction, double& kappa)
{
  const auto margin = [&](const Vec3& d)
  {
    double k = std::numeric_limits<double>::infinity();
    for (const StarTriangle& t : star)
    {
      k = std::min(k, d.dot(t.Normal));
    }
    return k;
  };
  Vec3 sum = Vec3::Zero(), unitSum = Vec3::Zero();
  for (const StarTriangle& t : star)
  {
    sum += t.Area;
    unitSum += t.Normal;
  }
  for (const Vec3& candidate : { sum, unitSum })
  {
    if (candidate.norm() > 0.0)
    {
      direction = candidate.normalized();
      kappa = margin(direction);
      if (kappa >= 0.1)
      {
        return true;
      }
    }
  }
  Vec3 best = Vec3::Zero();
  double bestNorm = std::numeric_limits<double>::infinity();
  const size_t n = star.size();
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i; j < n; ++j)
    {
      for (size_t k = j; k < n; ++k)
      {
        const Vec3 p =
          ClosestPointOnTriangle(Vec3::Zero(), star[i].Normal, star[j].Normal, star[k].Normal);
        if (p.norm() < bestNorm)
        {
          bestNorm = p.norm();
          best = p;
        }
      }
    }
  }
  if (bestNorm <= 1e-3)
  {
    return false;
  }
  direction = best / bestNorm;
  kappa = margin(direction);
  return kappa >= 1e-3;
}

/** The directed edge a -> b as one sortable key. */
std::uint64_t EdgeKey(Id a, Id b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

bool Contains(const std::array<Id, 3>& ids, Id v)
{
  return ids[0] == v || ids[1] == v || ids[2] == v;
}

bool FaceTouches(const SurfaceMesh& m, Id f, Id a, Id b)
{
  for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
  {
    if (m.FaceVertices[h] == a || m.FaceVertices[h] == b)
    {
      return true;
    }
  }
  return false;
}

/** A pushed vertex: where it is, which way it goes, its star. */
struct PushFrame
{
  Vec3 Point, Direction;
  double Kappa = 0.0, Want = 0.0;
  Star Around;
};

/** d > 0 on the side sign of the plane through the origin with this normal, by a relative
 * margin far above rounding. */
bool StrictlyOnSide(const Vec3& x, const Vec3& normal, double sign)
{
  const double d = sign * normal.dot(x);
  return d > 0.0 && d * d > 1e-18 * x.squaredNorm() * normal.squaredNorm();
}

/**
 * Is there a plane through the line o + t d (d a unit vector) with x1 and x2 strictly on
 * one side and y1 and y2 strictly on the other? Tried: the normal towards x1 made
 * orthogonal to d, then the difference of the unit directions of the x's and the y's
 * (both orthogonal to d). false says only that neither plane separates them. The line and
 * the x's are one ribbon's, the y's those of each triangle around its end: what depends on
 * the ribbon alone is computed once (the same operations in the same order as for each
 * triangle, so the same bits).
 */
class LineSeparation
{
public:
  LineSeparation(const Vec3& o, const Vec3& d, const Vec3& x1, const Vec3& x2)
    : O(o)
    , D(d)
    , Rx1(x1 - o)
    , Rx2(x2 - o)
    , Fx1(Flat(Rx1))
    , Fx2(Flat(Rx2))
    , XsOnFirst(StrictlyOnSide(Rx1, Fx1, 1.0) && StrictlyOnSide(Rx2, Fx1, 1.0))
  {
  }

  bool Separates(const Vec3& y1, const Vec3& y2) const
  {
    const Vec3 ry1 = y1 - this->O, ry2 = y2 - this->O;
    if (this->XsOnFirst && StrictlyOnSide(ry1, this->Fx1, -1.0) &&
      StrictlyOnSide(ry2, this->Fx1, -1.0))
    {
      return true;
    }
    const Vec3 m = Vec3(this->Fx1 + this->Fx2 - Flat(ry1) - Flat(ry2));
    return StrictlyOnSide(this->Rx1, m, 1.0) && StrictlyOnSide(this->Rx2, m, 1.0) &&
      StrictlyOnSide(ry1, m, -1.0) && StrictlyOnSide(ry2, m, -1.0);
  }

private:
  /** r made orthogonal to d, unit (zero if parallel). */
  Vec3 Flat(const Vec3& r) const
  {
    const Vec3 f = r - r.dot(this->D) * this->D;
    const double n = f.norm();
    return n > 0.0 ? Vec3(f / n) : Vec3::Zero();
  }

  Vec3 O, D, Rx1, Rx2, Fx1, Fx2;
  bool XsOnFirst;
};

/**
 * The ribbon from edge ab (frames fa, fb, offsets da, db) to its push-off on one side (+1
 * outer, -1 inner): the triangles r1 = a b b2 and r2 = a b2 a2 (a2, b2 the pushed ends;
 * ids -1, -2 are never shared).
 */
struct Ribbon
{
  const PushFrame &Fa, &Fb;
  Id A, B;
  double Side;
  Vec3 A2, B2;
  std::array<Vec3, 3> R1, R2;
  std::array<Id, 3> I1, I2;
  double Tolerance; ///< of the sign tests that certify a triangle by its normal

  Ribbon(const PushFrame& fa, Id a, double da, const PushFrame& fb, Id b, double db, double side)
    : Fa(fa)
    , Fb(fb)
    , A(a)
    , B(b)
    , Side(side)
    , A2(fa.Point + side * da * fa.Direction)
    , B2(fb.Point + side * db * fb.Direction)
    , R1{ fa.Point, fb.Point, B2 }
    , R2{ fa.Point, B2, A2 }
    , I1{ a, b, -2 }
    , I2{ a, -2, -1 }
    , Tolerance(1e-12 * (fb.Point - fa.Point).norm())
  {
  }

  /** Does triangle t (of a star, sharing no vertex with the ribbon) meet it? */
  bool MeetsApart(const StarTriangle& t) const
  {
    return TrianglesMeetImproperly(this->R1, this->I1, t.Points, t.Ids) ||
      TrianglesMeetImproperly(this->R2, this->I2, t.Points, t.Ids);
  }
};

/**
 * The first, quick test of TrianglesMeetImproperly for triangles sharing one vertex: they
 * meet only there when the other two corners of one lie strictly on one side of the
 * other's plane (tp: the triangle's plane, r1o r2o: the ribbon triangle's other corners;
 * rp, t1 t2 the other way round).
 */
bool SharedOneApart(const OrientedPlane& tp, const Vec3& r1o, const Vec3& r2o,
  const OrientedPlane& rp, const Vec3& t1, const Vec3& t2)
{
  const int s1 = tp.Sign(r1o), s2 = tp.Sign(r2o);
  if (s1 == s2 && s1 != 0)
  {
    return true;
  }
  const int s3 = rp.Sign(t1), s4 = rp.Sign(t2);
  return s3 == s4 && s3 != 0;
}

/** Are all three signs strictly one way? */
bool OneSide(int s0, int s1, int s2)
{
  return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
}

/** Index of v among ids (2 if not the first two). */
int CornerOf(const std::array<Id, 3>& ids, Id v)
{
  return ids[0] == v ? 0 : (ids[1] == v ? 1 : 2);
}

/** Does T (of a's star, at a alone, corners t1 t2 besides a) meet r1 or r2 away from a?
 * The exact tests, each after its quick one (the planes made here: this is rare). */
bool MeetsAwayFromA(const Ribbon& r, const StarTriangle& t, const Vec3& t1, const Vec3& t2)
{
  const OrientedPlane tp(t.Points[0], t.Points[1], t.Points[2]);
  const OrientedPlane p1(r.R1[0], r.R1[1], r.R1[2]), p2(r.R2[0], r.R2[1], r.R2[2]);
  return !(SharedOneApart(tp, r.Fb.Point, r.B2, p1, t1, t2) ||
           !TrianglesMeetImproperly(r.R1, r.I1, t.Points, t.Ids)) ||
    !(SharedOneApart(tp, r.B2, r.A2, p2, t1, t2) ||
      !TrianglesMeetImproperly(r.R2, r.I2, t.Points, t.Ids));
}

/** Does T (of b's star, at b and not at a, corners t1 t2 besides b) meet r1 away from b,
 * or r2 (which does not hold b) at all? */
bool MeetsAwayFromB(const Ribbon& r, const StarTriangle& t, const Vec3& t1, const Vec3& t2)
{
  const OrientedPlane tp(t.Points[0], t.Points[1], t.Points[2]);
  const OrientedPlane p1(r.R1[0], r.R1[1], r.R1[2]), p2(r.R2[0], r.R2[1], r.R2[2]);
  const auto& pt = t.Points;
  const bool clear1 = SharedOneApart(tp, r.Fa.Point, r.B2, p1, t1, t2) ||
    !TrianglesMeetImproperly(r.R1, r.I1, pt, t.Ids);
  return !clear1 ||
    !(OneSide(p2.Sign(pt[0]), p2.Sign(pt[1]), p2.Sign(pt[2])) ||
      OneSide(tp.Sign(r.R2[0]), tp.Sign(r.R2[1]), tp.Sign(r.R2[2])) ||
      !TrianglesMeetImproperly(r.R2, r.I2, pt, t.Ids));
}

/**
 * Is the ribbon clear of the triangles around a? A triangle T at a (and not at b) is
 * certified without a test when the ribbon lies strictly on the pushed side of T's plane:
 * side * n_T . (b - a) > 0 and n_T . d_b >= 0 (then side * n_T . (x - a) > 0 on the
 * ribbon away from a, because n_T . d_a >= kappa_a > 0), or T also holds b. Across the
 * push line of a: a plane through a and a2 (the line a + t d_a) with b and b2 strictly on
 * one side meets r1 in a and r2 in the segment a a2 only, so a T whose other two corners
 * lie strictly on the other side meets the ribbon in a alone. Others get the exact tests.
 */
bool ClearAroundA(const Ribbon& r)
{
  const PushFrame &fa = r.Fa, &fb = r.Fb;
  const LineSeparation across(fa.Point, fa.Direction, fb.Point, r.B2);
  for (const StarTriangle& t : fa.Around)
  {
    if (!Contains(t.Ids, r.A))
    {
      if (r.MeetsApart(t))
      {
        return false;
      }
      continue;
    }
    const Vec3& n = t.Normal;
    if (Contains(t.Ids, r.B) ||
      (r.Side * n.dot(fb.Point - fa.Point) > r.Tolerance && n.dot(fb.Direction) >= 0.0))
    {
      continue;
    }
    const int j = CornerOf(t.Ids, r.A);
    const Vec3 &t1 = t.Points[(j + 1) % 3], &t2 = t.Points[(j + 2) % 3];
    if (!across.Separates(t1, t2) && MeetsAwayFromA(r, t, t1, t2))
    {
      return false;
    }
  }
  return true;
}

/** Is the ribbon clear of the triangles around b that do not hold a (those were seen from
 * a)? The same certificates as ClearAroundA, from b (the line b + t d_b; a and a2 on the
 * ribbon's side). */
bool ClearAroundB(const Ribbon& r)
{
  const PushFrame &fa = r.Fa, &fb = r.Fb;
  const LineSeparation across(fb.Point, fb.Direction, fa.Point, r.A2);
  for (const StarTriangle& t : fb.Around)
  {
    if (Contains(t.Ids, r.A))
    {
      continue; // seen from a
    }
    if (!Contains(t.Ids, r.B))
    {
      if (r.MeetsApart(t))
      {
        return false;
      }
      continue;
    }
    const Vec3& n = t.Normal;
    if (r.Side * n.dot(fa.Point - fb.Point) > r.Tolerance && n.dot(fa.Direction) >= 0.0)
    {
      continue;
    }
    const int j = CornerOf(t.Ids, r.B);
    const Vec3 &t1 = t.Points[(j + 1) % 3], &t2 = t.Points[(j + 2) % 3];
    if (!across.Separates(t1, t2) && MeetsAwayFromB(r, t, t1, t2))
    {
      return false;
    }
  }
  return true;
}

/** Does the ribbon from edge ab to its push-off (side +1 outer, -1 inner) stay clear of the
 * triangles around a and b? */
bool RibbonIsClear(
  const PushFrame& fa, Id a, double da, const PushFrame& fb, Id b, double db, double side)
{
  const Ribbon r(fa, a, da, fb, b, db, side);
  return ClearAroundA(r) && ClearAroundB(r);
}

} // namespace

namespace
{

/**
 * Per component, 1 when it is closed and embedded and encloses no volume: |V| <= 1e-9 A^1.5.
 * Where the area bound clears that (with room for rounding: the bound is >= A, both summed to
 * 1e-10) A cannot fail it either; otherwise the areas, summed as always, decide.
 */
std::vector<unsigned char> EnclosesNoVolume(const SurfaceMesh& mesh,
  const std::vector<unsigned char>& closed, const std::vector<ComponentEmbedding>& geometry,
  const std::vector<ComponentVolume>& volumes, const ParallelFor& pfor)
{
  const size_t nc = closed.size();
  std::vector<unsigned char> none(nc, 0);
  bool areas = false;
  for (size_t c = 0; c < nc && !areas; ++c)
  {
    areas = closed[c] && geometry[c].Embedded &&
      std::abs(geometry[c].SignedVolume) <= 1e-9 * std::pow(1.001 * volumes[c].AreaBound, 1.5);
  }
  if (areas)
  {
    const std::vector<ComponentVolume> exact = ComponentVolumes(mesh, nullptr, pfor, true);
    for (size_t c = 0; c < nc; ++c)
    {
      none[c] = std::abs(geometry[c].SignedVolume) <= 1e-9 * std::pow(exact[c].Area, 1.5);
    }
  }
  return none;
}

/** Why the loops of component c cannot be classified (empty: they can). */
std::string ComponentProblem(
  const SurfaceMesh& mesh, Id c, const ComponentEmbedding& ge, bool enclosesNoVolume)
{
  const ComponentInfo& ci = mesh.Components[c];
  std::ostringstream why;
  if (!ci.Valid())
  {
    why << "component " << c << " is not a valid surface (" << ci.Problem << ")";
  }
  else if (ci.BoundaryLoops > 0)
  {
    why << "component " << c << " has " << ci.BoundaryLoops << " boundary loop"
        << (ci.BoundaryLoops > 1 ? "s" : "")
        << ": handles and tunnels are defined for closed surfaces only (fill the holes first)";
  }
  else if (!ge.Embedded)
  {
    why << "component " << c << " intersects itself (faces " << ge.FirstIntersection[0] << " and "
        << ge.FirstIntersection[1] << " meet, " << ge.IntersectingPairs
        << " triangle pairs in all): it has no inside, so handles and tunnels are undefined";
  }
  else if (enclosesNoVolume)
  {
    why << "component " << c << " encloses no volume (signed volume " << ge.SignedVolume
        << "): its inside is undefined";
  }
  return why.str();
}

} // namespace

LinkingContext::LinkingContext(const SurfaceMesh& mesh, const LinkingOptions& options)
  : M(mesh)
  , Opt(options)
{
  const size_t nc = mesh.Components.size();
  this->Closed.assign(nc, 0);
  for (size_t c = 0; c < nc; ++c)
  {
    const ComponentInfo& ci = mesh.Components[c];
    this->Closed[c] = ci.Valid() && ci.BoundaryLoops == 0 && ci.Faces > 0;
  }
  std::vector<ComponentVolume> volumes = ComponentVolumes(mesh, &this->Extent, options.For, false);
  if (options.CheckEmbedding)
  {
    // The embedding check needs every triangle in a grid: keep it for the push-offs.
    this->All = std::make_unique<NearbyTriangles>();
    std::vector<unsigned char> every(nc, 1);
    this->All->Triangles = TriangulateFaces(mesh, every);
    this->All->Grid.Build(mesh, this->All->Triangles);
    this->Geometry =
      CheckEmbedding(mesh, this->All->Triangles, this->All->Grid, this->Closed, true, options.For);
  }
  else
  {
    this->Geometry.resize(nc);
    for (size_t c = 0; c < nc; ++c)
    {
      this->Geometry[c].Checked = this->Closed[c] != 0;
      this->Geometry[c].Embedded = this->Closed[c] != 0; // trusted
      this->Geometry[c].SignedVolume = volumes[c].SignedVolume;
    }
  }
  const std::vector<unsigned char> none =
    EnclosesNoVolume(mesh, this->Closed, this->Geometry, volumes, options.For);
  this->Outward.assign(nc, 1);
  this->Problems.assign(nc, "");
  for (size_t c = 0; c < nc; ++c)
  {
    this->Problems[c] = ComponentProblem(mesh, static_cast<Id>(c), this->Geometry[c], none[c]);
    this->Outward[c] = this->Geometry[c].SignedVolume >= 0.0 ? 1 : -1;
  }
}

const NearbyTriangles& LinkingContext::AllTriangles() const
{
  std::call_once(this->AllOnce,
    [this]
    {
      if (!this->All)
      {
        this->All = std::make_unique<NearbyTriangles>();
        std::vector<unsigned char> every(this->M.Components.size(), 1);
        this->All->Triangles = TriangulateFaces(this->M, every);
        this->All->Grid.Build(this->M, this->All->Triangles);
      }
    });
  return *this->All;
}

namespace
{

/** The bitmap grid of TrianglesNear over the mesh's box: cells of one size, at most 64M. */
struct NearGrid
{
  Vec3 Lo = Vec3::Zero();
  double Inverse = 1.0;
  std::array<std::int64_t, 3> Dims{ 1, 1, 1 };
  std::vector<std::uint64_t> Marked, Dilated; ///< one bit per cell

  NearGrid(const MeshExtent& extent, double size)
    : Lo(extent.Lo)
  {
    for (;;)
    {
      double cells = 1.0;
      for (int d = 0; d < 3; ++d)
      {
        this->Dims[d] =
          static_cast<std::int64_t>(std::floor((extent.Hi[d] - this->Lo[d]) / size)) + 1;
        cells *= static_cast<double>(this->Dims[d]);
      }
      if (cells <= 64.0 * 1024 * 1024)
      {
        break;
      }
      size *= 1.25; // coarser cells keep more faces, never fewer
    }
    this->Inverse = 1.0 / size;
    const size_t words =
      static_cast<size_t>((this->Dims[0] * this->Dims[1] * this->Dims[2] + 63) / 64);
    this->Marked.assign(words, 0);
    this->Dilated.assign(words, 0);
  }
  std::int64_t Cell(const Vec3& p, int d) const
  {
    // Truncation is floor here: every coordinate of interest is >= Lo.
    const double x = std::max(0.0, (p[d] - this->Lo[d]) * this->Inverse);
    return std::min(static_cast<std::int64_t>(x), this->Dims[d] - 1);
  }
  size_t Index(std::int64_t x, std::int64_t y, std::int64_t z) const
  {
    return static_cast<size_t>((z * this->Dims[1] + y) * this->Dims[0] + x);
  }
  static void Set(std::vector<std::uint64_t>& bits, size_t k)
  {
    bits[k / 64] |= std::uint64_t(1) << (k % 64);
  }
  static bool Get(const std::vector<std::uint64_t>& bits, size_t k)
  {
    return ((bits[k / 64] >> (k % 64)) & 1) != 0;
  }
  /** Does the box [lo, hi] touch a marked cell? */
  bool TouchesMarked(const Vec3& lo, const Vec3& hi) const
  {
    for (auto z = this->Cell(lo, 2); z <= this->Cell(hi, 2); ++z)
      for (auto y = this->Cell(lo, 1); y <= this->Cell(hi, 1); ++y)
        for (auto x = this->Cell(lo, 0); x <= this->Cell(hi, 0); ++x)
          if (Get(this->Marked, this->Index(x, y, z)))
          {
            return true;
          }
    return false;
  }
};

/** Marks the cells that the edges' boxes, enlarged by reach times their length, touch;
 * then each marked cell once, with its 26 neighbours, in Dilated. */
void MarkCells(
  const SurfaceMesh& m, const std::vector<const Cycle*>& cycles, double reach, NearGrid& grid)
{
  std::vector<std::array<std::int64_t, 3>> marked;
  for (const Cycle* c : cycles)
  {
    const size_t n = c->Vertices.size();
    for (size_t i = 0; i < n; ++i)
    {
      const Vec3 a = PointOf(m, c->Vertices[i]), b = PointOf(m, c->Vertices[(i + 1) % n]);
      const double r = reach * (b - a).norm();
      const Vec3 blo = a.cwiseMin(b).array() - r, bhi = a.cwiseMax(b).array() + r;
      for (auto z = grid.Cell(blo, 2); z <= grid.Cell(bhi, 2); ++z)
        for (auto y = grid.Cell(blo, 1); y <= grid.Cell(bhi, 1); ++y)
          for (auto x = grid.Cell(blo, 0); x <= grid.Cell(bhi, 0); ++x)
          {
            const size_t k = grid.Index(x, y, z);
            if (!NearGrid::Get(grid.Marked, k))
            {
              NearGrid::Set(grid.Marked, k);
              marked.push_back({ x, y, z });
            }
          }
    }
  }
  const auto& dims = grid.Dims;
  for (const auto& [x, y, z] : marked)
  {
    for (auto dz = std::max<std::int64_t>(z - 1, 0); dz <= std::min(z + 1, dims[2] - 1); ++dz)
      for (auto dy = std::max<std::int64_t>(y - 1, 0); dy <= std::min(y + 1, dims[1] - 1); ++dy)
        for (auto dx = std::max<std::int64_t>(x - 1, 0); dx <= std::min(x + 1, dims[0] - 1); ++dx)
          NearGrid::Set(grid.Dilated, grid.Index(dx, dy, dz));
  }
}

/** Point codes: the cell index in the low bits, InMarked and InDilated above it. */
constexpr std::uint32_t InMarked = 1u << 30, InDilated = 1u << 31, CellBits = InMarked - 1;

/** The code of every point (NearGrid cells number at most 2^26). */
std::vector<std::uint32_t> PointCodes(
  const SurfaceMesh& m, const NearGrid& grid, const ParallelFor& pfor)
{
  std::vector<std::uint32_t> code(m.NumberOfPoints);
  const auto body = [&](Id begin, Id end)
  {
    for (Id v = begin; v < end; ++v)
    {
      const Vec3 p = PointOf(m, v);
      const size_t k = grid.Index(grid.Cell(p, 0), grid.Cell(p, 1), grid.Cell(p, 2));
      code[v] = static_cast<std::uint32_t>(k) | (NearGrid::Get(grid.Marked, k) ? InMarked : 0u) |
        (NearGrid::Get(grid.Dilated, k) ? InDilated : 0u);
    }
  };
  pfor ? pfor(m.NumberOfPoints, body) : body(0, m.NumberOfPoints);
  return code;
}

/**
 * Does face f's box touch a marked cell? Cells are at least as long as any edge, so such a
 * face has every corner in a dilated cell: a face with none is skipped (nearly all), one with
 * a corner in a marked cell is kept (its box holds the corner), one within a single unmarked
 * cell is skipped, and only the others get the box test.
 */
bool KeepFace(
  const SurfaceMesh& m, const NearGrid& grid, const std::uint32_t* code, Id first, Id last)
{
  const Id* corner = &m.FaceVertices[first];
  // Triangles (nearly all faces) without a branch per corner.
  const std::uint32_t c0 = code[corner[0]];
  std::uint32_t any = c0 | code[corner[1]] | code[corner[2]];
  std::uint32_t differ = (c0 ^ code[corner[1]]) | (c0 ^ code[corner[2]]);
  for (Id h = 3; h < last - first; ++h)
  {
    any |= code[corner[h]];
    differ |= c0 ^ code[corner[h]];
  }
  if (!(any & InDilated) || ((any & InMarked) == 0 && (differ & CellBits) == 0))
  {
    return false;
  }
  if (any & InMarked)
  {
    return true;
  }
  Vec3 flo = PointOf(m, corner[0]), fhi = flo;
  for (Id h = 1; h < last - first; ++h)
  {
    const Vec3 p = PointOf(m, corner[h]);
    flo = flo.cwiseMin(p);
    fhi = fhi.cwiseMax(p);
  }
  return grid.TouchesMarked(flo, fhi);
}

/** The fan triangles of the kept faces among [begin, end), in face order, appended to t
 * while the corners are at hand (as AppendFaceTriangles appends them). */
void KeepFaces(const SurfaceMesh& m, const NearGrid& grid, const std::vector<std::uint32_t>& code,
  Id begin, Id end, FaceTriangles& t)
{
  // Only triangles (each face has at least 3 corners): no offsets to read.
  const bool triangles = m.FaceOffsets[m.NumberOfRealFaces] == 3 * m.NumberOfRealFaces;
  const Id* corners = m.FaceVertices.data();
  for (Id f = begin; f < end; ++f)
  {
    const Id first = triangles ? 3 * f : m.FaceOffsets[f],
             last = triangles ? first + 3 : m.FaceOffsets[f + 1];
    if (!KeepFace(m, grid, code.data(), first, last))
    {
      continue;
    }
    if (last - first != 3)
    {
      AppendFaceTriangles(m, f, t);
      continue;
    }
    t.Vertices.push_back({ corners[first], corners[first + 1], corners[first + 2] });
    t.Face.push_back(f);
    t.WholeFace.push_back(1);
  }
}

/** KeepFaces over all real faces: in fixed blocks of faces when parallel, joined in order. */
FaceTriangles KeptFaces(const SurfaceMesh& m, const NearGrid& grid,
  const std::vector<std::uint32_t>& code, const ParallelFor& pfor)
{
  FaceTriangles t;
  const Id faces = m.NumberOfRealFaces;
  constexpr Id BlockSize = 16384;
  const Id blocks = (faces + BlockSize - 1) / BlockSize;
  if (!pfor || blocks <= 1)
  {
    KeepFaces(m, grid, code, 0, faces, t);
    return t;
  }
  std::vector<FaceTriangles> part(blocks);
  pfor(blocks,
    [&](Id begin, Id end)
    {
      for (Id k = begin; k < end; ++k)
      {
        KeepFaces(m, grid, code, k * BlockSize, std::min(faces, (k + 1) * BlockSize), part[k]);
      }
    });
  size_t n = 0;
  for (const FaceTriangles& p : part)
  {
    n += p.Face.size();
  }
  t.Vertices.reserve(n);
  t.Face.reserve(n);
  t.WholeFace.reserve(n);
  for (const FaceTriangles& p : part)
  {
    t.Vertices.insert(t.Vertices.end(), p.Vertices.begin(), p.Vertices.end());
    t.Face.insert(t.Face.end(), p.Face.begin(), p.Face.end());
    t.WholeFace.insert(t.WholeFace.end(), p.WholeFace.begin(), p.WholeFace.end());
  }
  return t;
}

} // namespace

NearbyTriangles LinkingContext::TrianglesNear(const std::vector<const Cycle*>& cycles) const
{
  // PushOff searches around edge ab up to (OffsetFraction / ClearanceFraction) |ab|. The
  // cells of a bitmap over the mesh's box that those boxes touch are marked, and dilated by
  // one cell into a second bitmap; with cells at least as long as the longest edge, a face
  // whose box touches a marked cell has all its corners in dilated cells. So: a sequential
  // pass codes the points by cell, and the faces are kept by their corners' codes (KeepFaces).
  const double reach = this->Opt.OffsetFraction / this->Opt.ClearanceFraction;
  double edge = 0.0;
  for (const Cycle* c : cycles)
  {
    const size_t n = c->Vertices.size();
    for (size_t i = 0; i < n; ++i)
    {
      const Vec3 a = PointOf(this->M, c->Vertices[i]),
                 b = PointOf(this->M, c->Vertices[(i + 1) % n]);
      edge = std::max(edge, (b - a).norm());
    }
  }
  NearbyTriangles near;
  if (edge <= 0.0)
  {
    return near;
  }
  NearGrid grid(this->Extent, std::max((1.0 + 2.0 * reach) * edge, this->Extent.LongestEdge));
  MarkCells(this->M, cycles, reach, grid);
  near.Triangles =
    KeptFaces(this->M, grid, PointCodes(this->M, grid, this->Opt.For), this->Opt.For);
  // Cells of about one edge: the clearance boxes are a little longer than an edge.
  near.Grid.Build(this->M, near.Triangles, (1.0 + 2.0 * reach) * edge / 2.0);
  return near;
}

namespace
{

/** Are all three corners strictly beyond reach on one side of a plane (values d_k =
 * normal . (p_k - origin), reach scaled by |normal|)? */
bool CornersBeyond(double d0, double d1, double d2, double reach)
{
  return (d0 > reach && d1 > reach && d2 > reach) || (d0 < -reach && d1 < -reach && d2 < -reach);
}

/**
 * Is triangle p0 p1 p2 provably further than bound from the segment pa pb (u = pb - pa)?
 * Lower bounds of the distance, each by a plane that puts the two apart: the triangle's
 * own plane (both ends beyond bound on one side), the plane through the segment across
 * the triangle's plane (all corners beyond bound on one side), and the plane through each
 * edge across the triangle's plane, outward (both ends beyond bound outside it). The
 * margin 1.000001 is far above rounding, so the exact distance would not be below bound.
 */
bool TriangleBeyond(const Vec3& pa, const Vec3& pb, const Vec3& u, const Vec3& p0, const Vec3& p1,
  const Vec3& p2, double bound)
{
  const Vec3 nrm = (p1 - p0).cross(p2 - p0);
  const double len = nrm.norm();
  if (len <= 0.0)
  {
    return false;
  }
  const double da = nrm.dot(pa - p0) / len, db = nrm.dot(pb - p0) / len;
  if (da * db > 0.0 && std::min(std::abs(da), std::abs(db)) >= bound)
  {
    return true;
  }
  const Vec3 across = u.cross(nrm);
  const double mlen = across.norm();
  if (mlen > 0.0 &&
    CornersBeyond(
      across.dot(p0 - pa), across.dot(p1 - pa), across.dot(p2 - pa), 1.000001 * bound * mlen))
  {
    return true;
  }
  // Edge k from corner k: (p_{k+1} - p_k) x nrm points out of the triangle. Compared in
  // squares (no root per edge): s > 0 and s^2 > (1.000001 bound |edge x nrm|)^2.
  const std::array<const Vec3*, 3> corner{ &p0, &p1, &p2 };
  const double reach2 = 1.000001 * 1.000001 * bound * bound;
  for (int k = 0; k < 3; ++k)
  {
    const Vec3& c = *corner[k];
    const Vec3 out = (*corner[(k + 1) % 3] - c).cross(nrm);
    const double sa = out.dot(pa - c), sb = out.dot(pb - c), limit = reach2 * out.squaredNorm();
    if (sa > 0.0 && sb > 0.0 && sa * sa > limit && sb * sb > limit)
    {
      return true;
    }
  }
  return false;
}

/** The distance from edge ab (frames fa, fb) to the nearest triangle of a face touching
 * neither end, searched as far as it can bound the offsets (infinity: none that near).
 * A triangle TriangleBeyond the smaller of the nearest so far and the search radius is
 * skipped: a nearer one would be found anyway, and a clearance beyond the radius gives the
 * wanted offsets whatever its value. */
double EdgeClearance(const SurfaceMesh& m, const NearbyTriangles& index, Id a, Id b,
  const PushFrame& fa, const PushFrame& fb, double clearanceFraction)
{
  const Vec3 &pa = fa.Point, &pb = fb.Point;
  const double radius = std::max(fa.Want, fb.Want) / clearanceFraction;
  double best = std::numeric_limits<double>::infinity();
  const Vec3 segment = pb - pa;
  index.Grid.ForEachInBox(pa.cwiseMin(pb).array() - radius, pa.cwiseMax(pb).array() + radius,
    [&](Id t)
    {
      const auto& tv = index.Triangles.Vertices[t];
      if (Contains(tv, a) || Contains(tv, b) ||
        (!index.Triangles.WholeFace[t] && FaceTouches(m, index.Triangles.Face[t], a, b)))
      {
        return; // adjacent: the ribbon test handles it
      }
      const Vec3 p0 = PointOf(m, tv[0]), p1 = PointOf(m, tv[1]), p2 = PointOf(m, tv[2]);
      if (!TriangleBeyond(pa, pb, segment, p0, p1, p2, std::min(best, radius)))
      {
        best = std::min(best, SegmentTriangleDistance(pa, pb, p0, p1, p2));
      }
    });
  return best;
}

/** Vertices (edges) per parallel block of PushOffAll. */
constexpr size_t FrameBlock = 64;

/** Runs body(begin, end) over [0, n) with pfor when given and n is worth it. */
void RunBlocks(const ParallelFor& pfor, Id n, const std::function<void(Id, Id)>& body)
{
  if (pfor && n > 1)
  {
    pfor(n, body);
  }
  else if (n > 0)
  {
    body(0, n);
  }
}

/** Both ribbons of edge ab, outer then inner, clear of the faces around a and b? */
bool RibbonsAreClear(const PushFrame& fa, Id a, double da, const PushFrame& fb, Id b, double db)
{
  return RibbonIsClear(fa, a, da, fb, b, db, 1.0) && RibbonIsClear(fa, a, da, fb, b, db, -1.0);
}

/** The first offsets of a cycle: delta_i = min(want_i, ClearanceFraction * the smaller
 * clearance of its two edges); false (and why) when an edge touches a face. */
bool InitialOffsets(const LinkingOptions& options, const Cycle& cycle,
  const std::vector<const PushFrame*>& frame, const std::vector<double>& clearance,
  std::vector<double>& offset, std::string& problem)
{
  const Id n = static_cast<Id>(cycle.Vertices.size());
  for (Id i = 0; i < n; ++i)
  {
    if (clearance[i] <= 0.0)
    {
      std::ostringstream why;
      why << "edge " << cycle.Vertices[i] << "-" << cycle.Vertices[(i + 1) % n]
          << " touches a face that is not adjacent to it";
      problem = why.str();
      return false;
    }
  }
  offset.resize(n);
  for (Id i = 0; i < n; ++i)
  {
    offset[i] = std::min(frame[i]->Want,
      options.ClearanceFraction * std::min(clearance[i], clearance[(i + n - 1) % n]));
  }
  return true;
}

/**
 * From the initial offsets in pushed.Offset: halves the offsets at both ends of every edge
 * whose ribbons meet a face, until none does (PushOff), then places the push-offs.
 * clearFirst[i]: RibbonsAreClear of edge i at the initial offsets (the caller computes it
 * once per distinct ribbon).
 */
bool HalveUntilClear(const LinkingOptions& options, const Cycle& cycle,
  const std::vector<const PushFrame*>& frame, const std::vector<unsigned char>& clearFirst,
  PushedCycle& pushed, std::string& problem)
{
  const Id n = static_cast<Id>(cycle.Vertices.size());
  std::vector<unsigned char> pending(n, 1);
  for (int round = 0;; ++round)
  {
    std::vector<unsigned char> bad(n, 0);
    bool any = false;
    for (Id i = 0; i < n; ++i)
    {
      const Id j = (i + 1) % n;
      if (pending[i] &&
        (round == 0 ? !clearFirst[i]
                    : !RibbonsAreClear(*frame[i], cycle.Vertices[i], pushed.Offset[i], *frame[j],
                        cycle.Vertices[j], pushed.Offset[j])))
      {
        bad[i] = 1;
        any = true;
      }
    }
    if (!any)
    {
      break;
    }
    if (round >= options.MaximumOffsetHalvings)
    {
      const Id i = static_cast<Id>(std::find(bad.begin(), bad.end(), 1) - bad.begin());
      std::ostringstream why;
      why << "the push-off of edge " << cycle.Vertices[i] << "-" << cycle.Vertices[(i + 1) % n]
          << " meets the faces around it even at 1/" << (1 << round) << " of its offset";
      problem = why.str();
      return false;
    }
    std::fill(pending.begin(), pending.end(), 0);
    for (Id i = 0; i < n; ++i)
    {
      if (bad[i])
      {
        const Id j = (i + 1) % n;
        pushed.Offset[i] *= 0.5;
        pushed.Offset[j] *= 0.5;
        pending[(i + n - 1) % n] = pending[i] = pending[j] = 1;
      }
    }
  }
  pushed.Inner.resize(n);
  pushed.Outer.resize(n);
  for (Id i = 0; i < n; ++i)
  {
    pushed.Inner[i] = frame[i]->Point - pushed.Offset[i] * frame[i]->Direction;
    pushed.Outer[i] = frame[i]->Point + pushed.Offset[i] * frame[i]->Direction;
  }
  return true;
}

/** Frames (star, direction, wanted offset) of the sorted distinct `vertices`; fold[i] = 1
 * where no direction clears the star. Blocks of vertices in parallel with pfor. */
void ComputeFrames(const SurfaceMesh& m, const std::vector<int>& outward, double offsetFraction,
  const std::vector<Id>& vertices, PushFrame* frame, std::vector<unsigned char>& fold,
  const ParallelFor& pfor)
{
  const Id blocks = static_cast<Id>((vertices.size() + FrameBlock - 1) / FrameBlock);
  RunBlocks(pfor, blocks,
    [&](Id begin, Id end)
    {
      thread_local std::vector<Id> starStart, starHalfEdges, block;
      for (Id k = begin; k < end; ++k)
      {
        const size_t from = static_cast<size_t>(k) * FrameBlock;
        const size_t to = std::min(vertices.size(), from + FrameBlock);
        block.assign(vertices.begin() + from, vertices.begin() + to);
        StarHalfEdges(m, block, starStart, starHalfEdges);
        for (size_t i = from; i < to; ++i)
        {
          const Id v = vertices[i];
          PushFrame& f = frame[i];
          f.Point = PointOf(m, v);
          const size_t local = i - from;
          const double shortest = std::sqrt(GatherStar(m, v,
            starHalfEdges.data() + starStart[local], starHalfEdges.data() + starStart[local + 1],
            outward[m.VertexComponent[v]], f.Around));
          if (!PushDirection(f.Around, f.Direction, f.Kappa))
          {
            fold[i] = 1;
            continue;
          }
          f.Want = offsetFraction * shortest * f.Kappa;
        }
      }
    });
}

/** One cycle's frames, edges (indices into the distinct edges) and their clearances,
 * looked up in the shared ones (Clear: after EdgeClearances). */
struct CycleFrames
{
  std::vector<const PushFrame*> Frame;
  std::vector<size_t> Edge;
  std::vector<double> Clear;

  CycleFrames() = default;
  CycleFrames(const Cycle& cycle, const std::vector<size_t>& at, const PushFrame* frame,
    const std::vector<std::uint64_t>& edges)
  {
    const size_t n = cycle.Vertices.size();
    for (size_t i = 0; i < n; ++i)
    {
      this->Frame.push_back(&frame[at[i]]);
      const std::uint64_t key = EdgeKey(cycle.Vertices[i], cycle.Vertices[(i + 1) % n]);
      this->Edge.push_back(
        static_cast<size_t>(std::lower_bound(edges.begin(), edges.end(), key) - edges.begin()));
    }
  }
};

/**
 * EdgeClearance of each of the edgeCount distinct directed edges of the cycles with frames
 * (work[k].Edge), in key order, in parallel blocks; the frames of an edge's ends are those
 * of its first use (no search by vertex).
 */
std::vector<double> EdgeClearances(const SurfaceMesh& m, const NearbyTriangles* index,
  const std::vector<const Cycle*>& cycles, const std::vector<CycleFrames>& work, size_t edgeCount,
  double clearanceFraction, const ParallelFor& pfor)
{
  std::vector<double> clearance(edgeCount);
  constexpr size_t Unused = std::numeric_limits<size_t>::max();
  // (cycle, position) of each edge's first use.
  std::vector<std::pair<size_t, size_t>> first(edgeCount, { Unused, 0 });
  for (size_t k = 0; k < work.size(); ++k)
  {
    for (size_t i = 0; i < work[k].Edge.size(); ++i)
    {
      if (first[work[k].Edge[i]].first == Unused)
      {
        first[work[k].Edge[i]] = { k, i };
      }
    }
  }
  const Id blocks = static_cast<Id>((edgeCount + FrameBlock - 1) / FrameBlock);
  RunBlocks(pfor, blocks,
    [&](Id begin, Id end)
    {
      for (size_t e = static_cast<size_t>(begin) * FrameBlock;
           e < std::min(edgeCount, static_cast<size_t>(end) * FrameBlock); ++e)
      {
        const auto [k, i] = first[e];
        const std::vector<Id>& cv = cycles[k]->Vertices;
        const size_t j = (i + 1) % cv.size();
        clearance[e] = EdgeClearance(
          m, *index, cv[i], cv[j], *work[k].Frame[i], *work[k].Frame[j], clearanceFraction);
      }
    });
  return clearance;
}

/**
 * Frames reused (cleared, not freed) by the next PushOffAll on this thread: no allocation
 * per star. A call that starts on this thread while one is running here (a parallel loop's
 * thread may take up other work while it waits) uses frames of its own.
 */
class FramePool
{
public:
  explicit FramePool(size_t count)
    : Owner(!Busy())
  {
    Busy() = true;
    std::vector<PushFrame>& frames = this->Owner ? Shared() : this->Own;
    if (frames.size() < count)
    {
      frames.resize(count);
    }
    this->Data = frames.data();
  }
  ~FramePool()
  {
    if (this->Owner)
    {
      Busy() = false;
    }
  }
  FramePool(const FramePool&) = delete;
  FramePool& operator=(const FramePool&) = delete;

  PushFrame* Frames() const { return this->Data; }

private:
  static bool& Busy()
  {
    thread_local bool busy = false;
    return busy;
  }
  static std::vector<PushFrame>& Shared()
  {
    thread_local std::vector<PushFrame> pool;
    return pool;
  }

  const bool Owner;
  std::vector<PushFrame> Own;
  PushFrame* Data = nullptr;
};

/** The sorted distinct vertices of the cycles that can be pushed off (eligible[k] = 1); the
 * others (empty, or on a component that cannot be classified) get their problem. */
std::vector<Id> DistinctVertices(const LinkingContext& context,
  const std::vector<const Cycle*>& cycles, std::vector<unsigned char>& eligible,
  std::vector<std::string>& problems)
{
  std::vector<Id> vertices;
  for (size_t k = 0; k < cycles.size(); ++k)
  {
    const Cycle& cycle = *cycles[k];
    const Id c = cycle.Vertices.empty() ? NoId : context.Mesh().VertexComponent[cycle.Vertices[0]];
    if (c == NoId || !context.Classifiable(c))
    {
      problems[k] = c == NoId ? "empty cycle" : context.Problem(c);
      continue;
    }
    eligible[k] = 1;
    vertices.insert(vertices.end(), cycle.Vertices.begin(), cycle.Vertices.end());
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

/**
 * Per eligible cycle, the index in `vertices` of each of its vertices (at[k]); a cycle
 * through a fold is refused at its first folded vertex (eligible[k] = 0, problems[k]).
 * Returns the sorted distinct directed edges (EdgeKey) of the others.
 */
std::vector<std::uint64_t> CycleEdges(const std::vector<const Cycle*>& cycles,
  const std::vector<Id>& vertices, const std::vector<unsigned char>& fold,
  std::vector<unsigned char>& eligible, std::vector<std::string>& problems,
  std::vector<std::vector<size_t>>& at)
{
  std::vector<std::uint64_t> edges;
  for (size_t k = 0; k < cycles.size(); ++k)
  {
    if (!eligible[k])
    {
      continue;
    }
    const std::vector<Id>& cv = cycles[k]->Vertices;
    const size_t n = cv.size();
    at[k].resize(n);
    for (size_t i = 0; i < n && eligible[k]; ++i)
    {
      at[k][i] = static_cast<size_t>(
        std::lower_bound(vertices.begin(), vertices.end(), cv[i]) - vertices.begin());
      if (fold[at[k][i]])
      {
        std::ostringstream why;
        why << "no direction at vertex " << cv[i] << " points out of all its faces (a fold)";
        problems[k] = why.str();
        eligible[k] = 0;
      }
    }
    for (size_t i = 0; i < n && eligible[k]; ++i)
    {
      edges.push_back(EdgeKey(cv[i], cv[(i + 1) % n]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/** The ribbons of the cycles with initial offsets (has[k]) as (cycle, position), grouped
 * by edge (a counting sort), and which[x]: the first of member x's group with its offsets
 * (by value: positive, so equal values are equal bits), numbered in order of appearance;
 * distinct: those first ones. */
void GroupRibbons(const std::vector<unsigned char>& has, const std::vector<CycleFrames>& work,
  const std::vector<PushedCycle>& pushed, size_t edgeCount,
  std::vector<std::pair<size_t, size_t>>& member, std::vector<size_t>& which,
  std::vector<size_t>& distinct)
{
  const size_t cycles = has.size();
  std::vector<size_t> start(edgeCount + 1, 0);
  for (size_t k = 0; k < cycles; ++k)
  {
    for (size_t i = 0; has[k] && i < work[k].Edge.size(); ++i)
    {
      ++start[work[k].Edge[i] + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  member.resize(start.back());
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (size_t k = 0; k < cycles; ++k)
  {
    for (size_t i = 0; has[k] && i < work[k].Edge.size(); ++i)
    {
      member[fill[work[k].Edge[i]]++] = { k, i };
    }
  }
  // Within an edge's group, a ribbon with the offsets of an earlier one is that one.
  const auto offsets = [&](const std::pair<size_t, size_t>& m)
  {
    const std::vector<double>& o = pushed[m.first].Offset;
    return std::make_pair(o[m.second], o[(m.second + 1) % o.size()]);
  };
  which.resize(member.size());
  for (size_t e = 0; e < edgeCount; ++e)
  {
    for (size_t x = start[e]; x < start[e + 1]; ++x)
    {
      size_t y = start[e];
      while (y < x && offsets(member[y]) != offsets(member[x]))
      {
        ++y;
      }
      which[x] = y < x ? which[y] : distinct.size();
      if (y == x)
      {
        distinct.push_back(x);
      }
    }
  }
}

/**
 * RibbonsAreClear of every edge of the cycles with initial offsets (has[k]; offsets in
 * pushed[k].Offset), once per distinct ribbon (GroupRibbons: the directed edge and both
 * offsets, which cycles along a shared path share), in parallel blocks with pfor.
 */
std::vector<std::vector<unsigned char>> FirstRoundRibbons(const std::vector<const Cycle*>& cycles,
  const std::vector<unsigned char>& has, const std::vector<CycleFrames>& work,
  const std::vector<PushedCycle>& pushed, size_t edgeCount, const ParallelFor& pfor)
{
  std::vector<std::pair<size_t, size_t>> member;
  std::vector<size_t> which, distinct;
  GroupRibbons(has, work, pushed, edgeCount, member, which, distinct);
  std::vector<unsigned char> clear(distinct.size(), 0);
  RunBlocks(pfor, static_cast<Id>((distinct.size() + FrameBlock - 1) / FrameBlock),
    [&](Id begin, Id end)
    {
      for (size_t r = static_cast<size_t>(begin) * FrameBlock;
           r < std::min(distinct.size(), static_cast<size_t>(end) * FrameBlock); ++r)
      {
        const auto [k, i] = member[distinct[r]];
        const std::vector<Id>& cv = cycles[k]->Vertices;
        const size_t j = (i + 1) % cv.size();
        clear[r] = RibbonsAreClear(*work[k].Frame[i], cv[i], pushed[k].Offset[i], *work[k].Frame[j],
          cv[j], pushed[k].Offset[j]);
      }
    });
  std::vector<std::vector<unsigned char>> out(cycles.size());
  for (size_t k = 0; k < cycles.size(); ++k)
  {
    out[k].resize(has[k] ? work[k].Edge.size() : 0);
  }
  for (size_t x = 0; x < member.size(); ++x)
  {
    out[member[x].first][member[x].second] = clear[which[x]];
  }
  return out;
}

} // namespace

bool LinkingContext::PushOff(const Cycle& cycle, PushedCycle& pushed, std::string& problem,
  const NearbyTriangles* nearby) const
{
  std::vector<PushedCycle> out(1);
  std::vector<std::string> problems(1);
  const std::vector<unsigned char> ok = this->PushOffAll({ &cycle }, out, problems, nearby, false);
  pushed = std::move(out[0]);
  problem = std::move(problems[0]);
  return ok[0] != 0;
}

std::vector<unsigned char> LinkingContext::PushOffAll(const std::vector<const Cycle*>& cycles,
  std::vector<PushedCycle>& pushed, std::vector<std::string>& problems,
  const NearbyTriangles* nearby, bool parallel) const
{
  const size_t count = cycles.size();
  pushed.resize(count);
  problems.assign(count, "");
  std::vector<unsigned char> ok(count, 0), eligible(count, 0);
  const ParallelFor none;
  const ParallelFor& pfor = parallel ? this->Opt.For : none;
  // The frames of the distinct vertices, in mesh order (their stars are read in turn).
  const std::vector<Id> vertices = DistinctVertices(*this, cycles, eligible, problems);
  const FramePool pool(vertices.size());
  const PushFrame* frame = pool.Frames();
  std::vector<unsigned char> fold(vertices.size(), 0);
  ComputeFrames(
    this->M, this->Outward, this->Opt.OffsetFraction, vertices, pool.Frames(), fold, pfor);
  // The clearance of each distinct directed edge once.
  std::vector<std::vector<size_t>> at(count);
  const std::vector<std::uint64_t> edges =
    CycleEdges(cycles, vertices, fold, eligible, problems, at);
  const NearbyTriangles* index = nearby;
  if (index == nullptr && !edges.empty())
  {
    index = &this->AllTriangles();
  }
  std::vector<CycleFrames> work(count);
  for (size_t k = 0; k < count; ++k)
  {
    if (eligible[k])
    {
      work[k] = CycleFrames(*cycles[k], at[k], frame, edges);
    }
  }
  const std::vector<double> clearance =
    EdgeClearances(this->M, index, cycles, work, edges.size(), this->Opt.ClearanceFraction, pfor);
  // Initial offsets per cycle; the first ribbons once per distinct ribbon; then the
  // (rare, short) halvings cycle by cycle.
  std::vector<unsigned char> has(count, 0);
  for (size_t k = 0; k < count; ++k)
  {
    for (const size_t e : work[k].Edge)
    {
      work[k].Clear.push_back(clearance[e]);
    }
    has[k] = eligible[k] &&
      InitialOffsets(
        this->Opt, *cycles[k], work[k].Frame, work[k].Clear, pushed[k].Offset, problems[k]);
  }
  const std::vector<std::vector<unsigned char>> clearFirst =
    FirstRoundRibbons(cycles, has, work, pushed, edges.size(), pfor);
  for (size_t k = 0; k < count; ++k)
  {
    ok[k] = has[k] &&
      HalveUntilClear(this->Opt, *cycles[k], work[k].Frame, clearFirst[k], pushed[k], problems[k]);
  }
  return ok;
}

} // namespace curvaturecycles
