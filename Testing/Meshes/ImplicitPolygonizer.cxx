// SPDX-License-Identifier: BSD-3-Clause
#include "ImplicitPolygonizer.h"

#include "PolygonizerSteps.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

namespace curvaturecycles
{
namespace testing
{
namespace
{

// Cube corner c sits at offset (c & 1, c >> 1 & 1, c >> 2 & 1). The 6 tetrahedra share the
// main diagonal 0-7; every tetrahedron is a monotone chain 0 < a < b < 7, so each of its
// edges runs from a corner to a componentwise larger one: an edge is named by its lower
// grid point and a direction code in 1..7 (one welded vertex per crossed edge).
constexpr int Tets[6][4] = { { 0, 1, 3, 7 }, { 0, 3, 2, 7 }, { 0, 2, 6, 7 }, { 0, 6, 4, 7 },
  { 0, 4, 5, 7 }, { 0, 5, 1, 7 } };
constexpr int BlockCells = 8;

struct Grid
{
  Point3 Origin;
  double H = 1;
  int N[3] = { 1, 1, 1 }; // cells per axis
  std::int64_t PointIndex(int i, int j, int k) const
  {
    return i +
      static_cast<std::int64_t>(this->N[0] + 1) *
      (j + static_cast<std::int64_t>(this->N[1] + 1) * k);
  }
  Point3 Position(int i, int j, int k) const { return this->Origin + this->H * Point3(i, j, k); }
};

Grid MakeGrid(const ImplicitSurface& s, double h)
{
  Grid g;
  g.H = h;
  // An offset that is no simple fraction of h keeps axis-aligned faces off grid planes.
  g.Origin = s.Lower - Point3::Constant(2.3819660112501 * h);
  for (int d = 0; d < 3; ++d)
  {
    g.N[d] = static_cast<int>(std::ceil((s.Upper[d] - s.Lower[d]) / h)) + 5;
    // The outermost grid points must lie beyond Margin, else a bulge of the surface is cut
    // open there (boundary loops). Whole cells keep the lattice: a grid that already covers
    // the margin is unchanged.
    const double below = s.Lower[d] - g.Origin[d];
    if (s.Margin >= below)
    {
      const int extra = static_cast<int>(std::floor((s.Margin - below) / h)) + 1;
      g.Origin[d] -= extra * h;
      g.N[d] += extra;
    }
    const double above = g.Origin[d] + (g.N[d] - 1) * h - s.Upper[d];
    if (s.Margin >= above)
    {
      g.N[d] += static_cast<int>(std::floor((s.Margin - above) / h)) + 1;
    }
  }
  return g;
}

/** Grid value nudged off exact zero so that no vertex sits on a grid point. */
double Nudged(double v, double tiny)
{
  if (!std::isfinite(v))
  {
    return tiny;
  }
  if (v >= 0 && v < tiny)
  {
    return tiny;
  }
  return v < 0 && v > -tiny ? -tiny : v;
}

/** Root of f on the segment p0-p1 (values v0, v1 of opposite signs), Illinois method,
 * returned as a parameter clamped to [0.01, 0.99] to keep triangles away from zero area. */
double EdgeRoot(const ImplicitSurface& s, const Point3& p0, const Point3& p1, double v0, double v1,
  double tolerance)
{
  double a = 0, fa = v0, b = 1, fb = v1, t = v0 / (v0 - v1);
  int side = 0;
  for (int it = 0; it < 30; ++it)
  {
    t = (a * fb - b * fa) / (fb - fa);
    const double ft = s.Value(p0 + t * (p1 - p0));
    if (std::abs(ft) <= tolerance || !std::isfinite(ft))
    {
      break;
    }
    if ((ft > 0) == (fb > 0))
    {
      b = t;
      fb = ft;
      if (side == -1)
      {
        fa *= 0.5;
      }
      side = -1;
    }
    else
    {
      a = t;
      fa = ft;
      if (side == 1)
      {
        fb *= 0.5;
      }
      side = 1;
    }
  }
  return std::clamp(t, 0.01, 0.99);
}

/** Marching state: grid, welded vertices, output. */
struct Marcher
{
  const ImplicitSurface& S;
  Grid G;
  PolygonSoup Out;
  std::unordered_map<std::int64_t, Id> EdgeVertex;
  double Tiny;

  Marcher(const ImplicitSurface& s, double h)
    : S(s)
    , G(MakeGrid(s, h))
    , Tiny(1e-9 * h)
  {
  }

  Id VertexOnEdge(const int lo[3], const int hi[3], double vlo, double vhi)
  {
    const int code = (hi[0] - lo[0]) + 2 * (hi[1] - lo[1]) + 4 * (hi[2] - lo[2]);
    const std::int64_t key = this->G.PointIndex(lo[0], lo[1], lo[2]) * 8 + code;
    auto it = this->EdgeVertex.find(key);
    if (it != this->EdgeVertex.end())
    {
      return it->second;
    }
    const Point3 p0 = this->G.Position(lo[0], lo[1], lo[2]);
    const Point3 p1 = this->G.Position(hi[0], hi[1], hi[2]);
    const double t = EdgeRoot(this->S, p0, p1, vlo, vhi, 1e-10 * this->G.H);
    const Point3 x = p0 + t * (p1 - p0);
    const Id id = this->Out.AddPoint(x.x(), x.y(), x.z());
    this->EdgeVertex.emplace(key, id);
    return id;
  }

  Point3 At(Id v) const
  {
    return Point3(
      this->Out.Points[3 * v], this->Out.Points[3 * v + 1], this->Out.Points[3 * v + 2]);
  }

  /** Emits the polygon `ids` (a triangle or a quad cycle) with its normal along `dir`. */
  void Emit(std::array<Id, 4> ids, int n, const Point3& dir)
  {
    Point3 normal = Point3::Zero();
    for (int i = 0; i < n; ++i)
    {
      normal += this->At(ids[i]).cross(this->At(ids[(i + 1) % n]));
    }
    if (normal.dot(dir) < 0)
    {
      std::reverse(ids.begin(), ids.begin() + n);
    }
    if (n == 3)
    {
      this->Out.AddFace(std::array<Id, 3>{ ids[0], ids[1], ids[2] });
      return;
    }
    // Split the quad along its shorter diagonal (better angles).
    const bool d02 = (this->At(ids[0]) - this->At(ids[2])).squaredNorm() <=
      (this->At(ids[1]) - this->At(ids[3])).squaredNorm();
    if (d02)
    {
      this->Out.AddFace(std::array<Id, 3>{ ids[0], ids[1], ids[2] });
      this->Out.AddFace(std::array<Id, 3>{ ids[0], ids[2], ids[3] });
    }
    else
    {
      this->Out.AddFace(std::array<Id, 3>{ ids[0], ids[1], ids[3] });
      this->Out.AddFace(std::array<Id, 3>{ ids[1], ids[2], ids[3] });
    }
  }

  void Tetrahedron(const int corner[8][3], const double value[8], const int tet[4])
  {
    int in[4], out[4], nin = 0, nout = 0;
    Point3 cin = Point3::Zero(), cout = Point3::Zero();
    for (int k = 0; k < 4; ++k)
    {
      const int c = tet[k];
      const Point3 p(corner[c][0], corner[c][1], corner[c][2]);
      if (value[c] < 0)
      {
        in[nin++] = c;
        cin += p;
      }
      else
      {
        out[nout++] = c;
        cout += p;
      }
    }
    if (nin == 0 || nout == 0)
    {
      return;
    }
    const Point3 dir = cout / nout - cin / nin; // toward f > 0
    auto vertex = [&](int a, int b)
    {
      // Chains are monotone: the corner with the smaller code is the lower grid point.
      const int lo = std::min(a, b), hi = std::max(a, b);
      return this->VertexOnEdge(corner[lo], corner[hi], value[lo], value[hi]);
    };
    if (nin == 1 || nout == 1)
    {
      const int a = nin == 1 ? in[0] : out[0];
      const int* others = nin == 1 ? out : in;
      this->Emit(
        { vertex(a, others[0]), vertex(a, others[1]), vertex(a, others[2]), NoId }, 3, dir);
      return;
    }
    this->Emit({ vertex(in[0], out[0]), vertex(in[0], out[1]), vertex(in[1], out[1]),
                 vertex(in[1], out[0]) },
      4, dir);
  }

  /** True when the box of cells lo..hi (clipped to the grid) cannot hold a root. */
  bool Culled(const int lo[3], const int hi[3]) const
  {
    const Point3 centre =
      this->G.Origin + 0.5 * this->G.H * Point3(lo[0] + hi[0], lo[1] + hi[1], lo[2] + hi[2]);
    const double halfDiagonal =
      0.5 * this->G.H * Point3(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]).norm();
    return std::abs(this->S.Value(centre)) > this->S.Lipschitz * halfDiagonal * (1 + 1e-9);
  }

  /**
   * One block of BlockCells^3 cells: culled as a whole, then by octants of 4 and 2 cells,
   * so that only cells within about 2 cells of the surface are visited. Grid values are
   * computed lazily into a block-local array.
   */
  void Block(int b0, int b1, int b2, PolygonizeReport* report)
  {
    const int lo[3] = { b0 * BlockCells, b1 * BlockCells, b2 * BlockCells };
    int hi[3];
    for (int d = 0; d < 3; ++d)
    {
      hi[d] = std::min(lo[d] + BlockCells, this->G.N[d]);
    }
    if (this->Culled(lo, hi))
    {
      return;
    }
    this->Values.assign(static_cast<size_t>(BlockCells + 1) * (BlockCells + 1) * (BlockCells + 1),
      std::numeric_limits<double>::quiet_NaN());
    this->BlockLo[0] = lo[0];
    this->BlockLo[1] = lo[1];
    this->BlockLo[2] = lo[2];
    this->Octants(lo, hi, BlockCells / 2, report);
  }

  void Octants(const int lo[3], const int hi[3], int size, PolygonizeReport* report)
  {
    for (int k = lo[2]; k < hi[2]; k += size)
    {
      for (int j = lo[1]; j < hi[1]; j += size)
      {
        for (int i = lo[0]; i < hi[0]; i += size)
        {
          const int sl[3] = { i, j, k };
          const int sh[3] = { std::min(i + size, hi[0]), std::min(j + size, hi[1]),
            std::min(k + size, hi[2]) };
          if (this->Culled(sl, sh))
          {
            continue;
          }
          if (size > 2)
          {
            this->Octants(sl, sh, size / 2, report);
            continue;
          }
          for (int ck = sl[2]; ck < sh[2]; ++ck)
          {
            for (int cj = sl[1]; cj < sh[1]; ++cj)
            {
              for (int ci = sl[0]; ci < sh[0]; ++ci)
              {
                this->Cell(ci, cj, ck, report);
              }
            }
          }
        }
      }
    }
  }

  double GridValue(int i, int j, int k, PolygonizeReport* report)
  {
    const int n = BlockCells + 1;
    double& v =
      this->Values[(static_cast<size_t>(k - this->BlockLo[2]) * n + (j - this->BlockLo[1])) * n +
        (i - this->BlockLo[0])];
    if (std::isnan(v))
    {
      v = Nudged(this->S.Value(this->G.Position(i, j, k)), this->Tiny);
      if (report)
      {
        ++report->EvaluatedPoints;
      }
    }
    return v;
  }

  void Cell(int i, int j, int k, PolygonizeReport* report)
  {
    int corner[8][3];
    double value[8];
    bool anyIn = false, anyOut = false;
    for (int c = 0; c < 8; ++c)
    {
      corner[c][0] = i + (c & 1);
      corner[c][1] = j + ((c >> 1) & 1);
      corner[c][2] = k + ((c >> 2) & 1);
      value[c] = this->GridValue(corner[c][0], corner[c][1], corner[c][2], report);
      anyIn = anyIn || value[c] < 0;
      anyOut = anyOut || value[c] >= 0;
    }
    if (report)
    {
      ++report->VisitedCells;
    }
    if (!(anyIn && anyOut))
    {
      return;
    }
    for (const auto& tet : Tets)
    {
      this->Tetrahedron(corner, value, tet);
    }
  }

  std::vector<double> Values;
  int BlockLo[3] = { 0, 0, 0 };
};

Point3 PointOf(const PolygonSoup& s, Id v)
{
  return Point3(s.Points[3 * v], s.Points[3 * v + 1], s.Points[3 * v + 2]);
}

/** Vertex -> incident faces and vertex -> neighbours, as CSR arrays. */
struct Adjacency
{
  std::vector<Id> FaceStart, Faces, NeighbourStart, Neighbours;
};

Adjacency BuildAdjacency(const PolygonSoup& soup)
{
  Adjacency a;
  const Id n = soup.NumberOfPoints();
  a.FaceStart.assign(n + 1, 0);
  for (Id c = 0; c < static_cast<Id>(soup.Connectivity.size()); ++c)
  {
    ++a.FaceStart[soup.Connectivity[c] + 1];
  }
  for (Id v = 0; v < n; ++v)
  {
    a.FaceStart[v + 1] += a.FaceStart[v];
  }
  a.Faces.resize(soup.Connectivity.size());
  std::vector<Id> fill(a.FaceStart.begin(), a.FaceStart.end() - 1);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      a.Faces[fill[soup.Connectivity[c]]++] = f;
    }
  }
  a.NeighbourStart.assign(1, 0);
  std::vector<Id> ring;
  for (Id v = 0; v < n; ++v)
  {
    ring.clear();
    for (Id k = a.FaceStart[v]; k < a.FaceStart[v + 1]; ++k)
    {
      const Id f = a.Faces[k];
      for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
      {
        if (soup.Connectivity[c] != v)
        {
          ring.push_back(soup.Connectivity[c]);
        }
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    a.Neighbours.insert(a.Neighbours.end(), ring.begin(), ring.end());
    a.NeighbourStart.push_back(static_cast<Id>(a.Neighbours.size()));
  }
  return a;
}

/** Twice-area normal of triangle f with vertex v moved to x. */
Point3 FaceNormalWith(const PolygonSoup& soup, Id f, Id v, const Point3& x)
{
  Point3 p[3];
  for (int i = 0; i < 3; ++i)
  {
    const Id w = soup.Connectivity[soup.Offsets[f] + i];
    p[i] = w == v ? x : PointOf(soup, w);
  }
  return (p[1] - p[0]).cross(p[2] - p[0]);
}

/** True when moving v to x flips none of its triangles. */
bool MoveKeepsOrientation(const PolygonSoup& soup, const Adjacency& adj, Id v, const Point3& x,
  const std::vector<Point3>& normal)
{
  const Point3 p = PointOf(soup, v);
  for (Id k = adj.FaceStart[v]; k < adj.FaceStart[v + 1]; ++k)
  {
    const Id f = adj.Faces[k];
    const Point3 before = FaceNormalWith(soup, f, v, p);
    const Point3 after = FaceNormalWith(soup, f, v, x);
    Point3 surfaceNormal = Point3::Zero();
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      surfaceNormal += normal[soup.Connectivity[c]];
    }
    // A flip against the old triangle (unless it is a sliver, whose normal means nothing),
    // or against the surface where it agreed before.
    const bool sliver = before.squaredNorm() < 1e-4 * (after.squaredNorm() + 1e-300);
    if ((!sliver && after.dot(before) <= 0) ||
      (after.dot(surfaceNormal) <= 0 && before.dot(surfaceNormal) > 0))
    {
      return false;
    }
  }
  return true;
}

/** The target of a relaxation move: the 1-ring centroid in the tangent plane, or for a
 * crease vertex the midpoint of its two neighbours along the crease. */
bool RelaxationTarget(const PolygonSoup& soup, const VertexTags& tags, const Adjacency& adj, Id v,
  const std::vector<Point3>& normal, Point3& target)
{
  const Point3 p = PointOf(soup, v);
  Point3 sum = Point3::Zero();
  int count = 0;
  for (Id k = adj.NeighbourStart[v]; k < adj.NeighbourStart[v + 1]; ++k)
  {
    const Id w = adj.Neighbours[k];
    if (!tags.IsCrease(v) || tags.OnCrease(w, tags.Crease[v]))
    {
      sum += PointOf(soup, w);
      ++count;
    }
  }
  if (tags.IsCorner(v) || (tags.IsCrease(v) ? count != 2 : count == 0))
  {
    return false; // a corner, or an end of a crease chain: it stays
  }
  const Point3 d = sum / count - p;
  target = tags.IsCrease(v) ? Point3(p + d) : Point3(p + d - d.dot(normal[v]) * normal[v]);
  return true;
}

/** Relaxes vertex v once; returns false when the move was refused. */
bool RelaxVertex(PolygonSoup& soup, const VertexTags& tags, const ImplicitSurface& s,
  const Adjacency& adj, Id v, std::vector<Point3>& normal, double h)
{
  Point3 target;
  if (!RelaxationTarget(soup, tags, adj, v, normal, target))
  {
    return false;
  }
  const Point3 p = PointOf(soup, v);
  Point3 gradient = normal[v], x;
  if (tags.IsCrease(v))
  {
    bool ok = false;
    x = ProjectOntoCrease(s, tags.Crease[v], target, h, ok);
    if (!ok)
    {
      return false;
    }
  }
  else
  {
    x = ProjectOnto(s, target, h, gradient);
  }
  if (!x.allFinite() || (x - p).norm() > 2 * h || !MoveKeepsOrientation(soup, adj, v, x, normal))
  {
    return false;
  }
  if (s.Csg)
  {
    // A smooth vertex stays on its leaf; a crease vertex on one of its two.
    int leaf = -1;
    s.Csg->Value(x, &leaf);
    if (tags.IsCrease(v) ? (leaf != tags.Crease[v][0] && leaf != tags.Crease[v][1])
                         : leaf != tags.Label[v])
    {
      return false;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    soup.Points[3 * v + i] = x[i];
  }
  const double g = gradient.norm();
  normal[v] =
    tags.IsCrease(v) ? ImplicitNormal(s, x, 1e-5 * h) : (g > 0 ? Point3(gradient / g) : normal[v]);
  return true;
}

double TriangleMinAngle(const Point3& a, const Point3& b, const Point3& c)
{
  auto angle = [](const Point3& o, const Point3& u, const Point3& w)
  {
    const Point3 e1 = u - o, e2 = w - o;
    return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
  };
  const double deg = 180.0 / std::acos(-1.0);
  return deg * std::min({ angle(a, b, c), angle(b, c, a), angle(c, a, b) });
}

} // namespace

Point3 ImplicitNormal(const ImplicitSurface& s, const Point3& p, double step)
{
  Point3 g;
  for (int d = 0; d < 3; ++d)
  {
    Point3 e = Point3::Zero();
    e[d] = step;
    g[d] = s.Value(p + e) - s.Value(p - e);
  }
  const double n = g.norm();
  return n > 0 ? Point3(g / n) : Point3(0, 0, 1);
}

PolygonSoup MarchTetrahedra(const ImplicitSurface& s, double h, PolygonizeReport* report)
{
  Marcher m(s, h);
  int nb[3];
  for (int d = 0; d < 3; ++d)
  {
    nb[d] = (m.G.N[d] + BlockCells - 1) / BlockCells;
  }
  for (int b2 = 0; b2 < nb[2]; ++b2)
  {
    for (int b1 = 0; b1 < nb[1]; ++b1)
    {
      for (int b0 = 0; b0 < nb[0]; ++b0)
      {
        m.Block(b0, b1, b2, report);
      }
    }
  }
  if (report)
  {
    report->Spacing = h;
  }
  return std::move(m.Out);
}

void RelaxOnSurface(PolygonSoup& soup, const ImplicitSurface& s, int passes, double creaseAngle,
  PolygonizeReport* report)
{
  RelaxTagged(soup, TagVertices(soup, s), s, passes, creaseAngle, report);
}

void RelaxTagged(PolygonSoup& soup, const VertexTags& tags, const ImplicitSurface& s, int passes,
  double creaseAngle, PolygonizeReport* report)
{
  const Id n = soup.NumberOfPoints();
  if (n == 0 || passes <= 0)
  {
    return;
  }
  const double h = MeanEdgeLength(soup);
  const Adjacency adj = BuildAdjacency(soup);
  std::vector<Point3> normal(n);
  for (Id v = 0; v < n; ++v)
  {
    normal[v] = ImplicitNormal(s, PointOf(soup, v), 1e-5 * h);
  }
  // Sharp edges not meshed as creases: the normal jumps between neighbours across them.
  const double cosCrease = std::cos(creaseAngle * std::acos(-1.0) / 180.0);
  std::vector<unsigned char> frozen(n, 0);
  for (Id v = 0; v < n; ++v)
  {
    for (Id k = adj.NeighbourStart[v]; k < adj.NeighbourStart[v + 1]; ++k)
    {
      frozen[v] = frozen[v] || normal[v].dot(normal[adj.Neighbours[k]]) < cosCrease;
    }
  }
  Id refused = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    for (Id v = 0; v < n; ++v)
    {
      if (!frozen[v] && !RelaxVertex(soup, tags, s, adj, v, normal, h))
      {
        ++refused;
      }
    }
  }
  if (report)
  {
    report->FrozenVertices = static_cast<Id>(std::count(frozen.begin(), frozen.end(), 1));
    report->RefusedMoves = refused;
  }
}

void AddNormalNoise(PolygonSoup& soup, double fraction, unsigned seed)
{
  const Id n = soup.NumberOfPoints();
  if (fraction <= 0 || n == 0)
  {
    return;
  }
  const double amplitude = fraction * MeanEdgeLength(soup);
  std::vector<Point3> normal(n, Point3::Zero());
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const Id* ids = soup.Connectivity.data() + soup.Offsets[f];
    const Id k = soup.Offsets[f + 1] - soup.Offsets[f];
    Point3 fn = Point3::Zero();
    for (Id i = 0; i < k; ++i)
    {
      fn += PointOf(soup, ids[i]).cross(PointOf(soup, ids[(i + 1) % k]));
    }
    for (Id i = 0; i < k; ++i)
    {
      normal[ids[i]] += fn;
    }
  }
  // The engine is specified by the standard; the conversion to [-1, 1) is written out so
  // that the noise is the same with every standard library.
  std::mt19937_64 rng(seed);
  for (Id v = 0; v < n; ++v)
  {
    const double u = static_cast<double>(rng() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
    const double len = normal[v].norm();
    if (len > 0)
    {
      const Point3 d = amplitude * u / len * normal[v];
      for (int i = 0; i < 3; ++i)
      {
        soup.Points[3 * v + i] += d[i];
      }
    }
  }
}

namespace
{

double SurfaceArea(const PolygonSoup& s)
{
  double area = 0;
  for (Id f = 0; f < s.NumberOfFaces(); ++f)
  {
    const Id* v = s.Connectivity.data() + s.Offsets[f];
    area +=
      0.5 * (PointOf(s, v[1]) - PointOf(s, v[0])).cross(PointOf(s, v[2]) - PointOf(s, v[0])).norm();
  }
  return area;
}

/** The target edge length for a face count, from the area of a coarse probe mesh: a
 * mesh of near-equilateral triangles of side L has about 2.31 A / L^2 faces. */
double TargetEdgeLength(const ImplicitSurface& s, Id faces)
{
  const Point3 e = s.Upper - s.Lower;
  const double boxArea = 2 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
  double probe = std::sqrt(boxArea / 500.0);
  PolygonSoup coarse;
  for (int attempt = 0; attempt < 8; ++attempt)
  {
    coarse = MarchTetrahedra(s, probe, nullptr);
    if (coarse.NumberOfFaces() >= 2000)
    {
      break;
    }
    probe *= 0.6;
  }
  return std::sqrt(2.31 * SurfaceArea(coarse) / std::max<Id>(faces, 100));
}

} // namespace

PolygonSoup Polygonize(
  const ImplicitSurface& s, const PolygonizeOptions& o, PolygonizeReport* report)
{
  // Marching tetrahedra edges average about 0.54 h: march at the target edge length, finer
  // where the features need it, then coarsen to the target (which also removes the
  // slivers marching leaves).
  double edge = 0.54 * o.Spacing;
  double h = o.Spacing;
  if (!(h > 0))
  {
    // Collapsed meshes keep edges between 0.8 and 1.6 x the target: 0.88 brings the face
    // count to the target (measured on the pretzels and tori).
    edge = 0.88 * TargetEdgeLength(s, o.TargetFaces);
    h = edge / 0.54;
    if (s.FeatureSize > 0)
    {
      h = std::min(h, 0.7 * s.FeatureSize);
    }
  }
  PolygonSoup soup = MarchTetrahedra(s, h, report);
  if (report)
  {
    report->Before = MinAngleQuantiles(soup);
  }
  VertexTags tags = TagVertices(soup, s);
  InsertCreases(soup, tags, s);
  // Rounds of collapses and short relaxations (which even out the edge lengths, so that
  // the next round finds collapses that keep every edge below 1.6 x the target).
  for (int round = 0; round < 8; ++round)
  {
    const Id before = soup.NumberOfPoints();
    const int collapsed = CoarsenOnSurface(soup, tags, s, edge);
    RelaxTagged(soup, tags, s, 1, o.CreaseAngle, nullptr);
    if (collapsed * 100 < before)
    {
      break;
    }
  }
  RelaxTagged(soup, tags, s, o.RelaxationPasses, o.CreaseAngle, report);
  AddNormalNoise(soup, o.Noise, o.Seed);
  if (report)
  {
    report->After = MinAngleQuantiles(soup);
  }
  return soup;
}

AngleQuantiles MinAngleQuantiles(const PolygonSoup& soup)
{
  std::vector<double> angles;
  angles.reserve(soup.NumberOfFaces());
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    if (soup.Offsets[f + 1] - soup.Offsets[f] == 3)
    {
      const Id* ids = soup.Connectivity.data() + soup.Offsets[f];
      angles.push_back(
        TriangleMinAngle(PointOf(soup, ids[0]), PointOf(soup, ids[1]), PointOf(soup, ids[2])));
    }
  }
  AngleQuantiles q;
  if (angles.empty())
  {
    return q;
  }
  std::sort(angles.begin(), angles.end());
  auto at = [&](double t) { return angles[static_cast<size_t>(t * (angles.size() - 1))]; };
  q.Min = angles.front();
  q.Q01 = at(0.01);
  q.Q05 = at(0.05);
  q.Median = at(0.5);
  return q;
}

double MeanEdgeLength(const PolygonSoup& soup)
{
  double sum = 0;
  Id count = 0;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const Id k = soup.Offsets[f + 1] - soup.Offsets[f];
    for (Id i = 0; i < k; ++i)
    {
      const Id a = soup.Connectivity[soup.Offsets[f] + i];
      const Id b = soup.Connectivity[soup.Offsets[f] + (i + 1) % k];
      sum += (PointOf(soup, a) - PointOf(soup, b)).norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

} // namespace testing
} // namespace curvaturecycles
