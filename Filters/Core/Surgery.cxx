// SPDX-License-Identifier: BSD-3-Clause
#include "Surgery.h"

#include "DisjointSets.h"
#include "Embedding.h"
#include "ShortestBasis.h"
#include "SigmaSearch.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>

namespace curvaturecycles
{

namespace
{

Id AppendPoint(SurgeryResult& r, const Vec3& p, Id source)
{
  r.PointSource.push_back(source);
  return r.Soup.AddPoint(p.x(), p.y(), p.z());
}

void SetPoint(PolygonSoup& s, Id v, const Vec3& p)
{
  s.Points[3 * v] = p.x();
  s.Points[3 * v + 1] = p.y();
  s.Points[3 * v + 2] = p.z();
}

/**
 * The input corner of the point a real half-edge starts from. HalfEdgeSource names the
 * input side; a side starts at its corner in an unflipped face, but the half-edges of a
 * face the mesh reversed run along the sides backwards, so they start at the side's end.
 */
Id CornerOf(const PolygonSoup& soup, const SurfaceMesh& mesh, Id h)
{
  const Id f = mesh.HalfEdgeFace[h], side = mesh.HalfEdgeSource[h], v = mesh.Origin(h);
  const Id input = mesh.FaceSource[f];
  const Id begin = soup.Offsets[input], end = soup.Offsets[input + 1];
  Id corner = side;
  if (mesh.FaceFlipped[f])
  {
    corner = side + 1 < end ? side + 1 : begin;
  }
  if (soup.Connectivity[corner] != v)
  {
    // A face the mesh cleaned (a repeated point dropped): find the corner by its point.
    for (corner = begin; corner < end && soup.Connectivity[corner] != v; ++corner)
    {
    }
  }
  return corner;
}

SurgeryResult Identity(const PolygonSoup& soup)
{
  SurgeryResult r;
  r.Soup = soup;
  r.PointSource.resize(soup.NumberOfPoints());
  std::iota(r.PointSource.begin(), r.PointSource.end(), 0);
  r.FaceSource.resize(soup.NumberOfFaces());
  std::iota(r.FaceSource.begin(), r.FaceSource.end(), 0);
  return r;
}

/** Checks that the loops can be cut: simple, disjoint, closed walks on valid components. */
bool CheckLoops(const SurfaceMesh& mesh, const std::vector<Cycle>& loops, std::string& problem)
{
  std::vector<unsigned char> used(mesh.NumberOfPoints, 0);
  for (size_t k = 0; k < loops.size(); ++k)
  {
    const Cycle& c = loops[k];
    const size_t n = c.Vertices.size();
    std::ostringstream why;
    if (n < 3 || c.Edges.size() != n)
    {
      why << "loop " << k << " has " << n << " vertices, fewer than 3";
    }
    for (size_t i = 0; i < n && why.str().empty(); ++i)
    {
      const Id v = c.Vertices[i], w = c.Vertices[(i + 1) % n], e = c.Edges[i];
      if (v < 0 || v >= mesh.NumberOfPoints || mesh.VertexComponent[v] == NoId ||
        !mesh.Components[mesh.VertexComponent[v]].Valid())
      {
        why << "loop " << k << " passes through point " << v << ", not on a valid component";
      }
      else if (e < 0 || e >= mesh.NumberOfEdges() ||
        !((mesh.EdgeVertices[e][0] == v && mesh.EdgeVertices[e][1] == w) ||
          (mesh.EdgeVertices[e][0] == w && mesh.EdgeVertices[e][1] == v)))
      {
        why << "loop " << k << " is not a closed edge walk at point " << v;
      }
      else if (used[v])
      {
        why << "loop " << k << " meets itself or another loop at point " << v;
      }
      used[v] = 1;
    }
    if (!why.str().empty())
    {
      problem = why.str();
      return false;
    }
  }
  return true;
}

/** Centroid of the faces of one wedge around v (half-edges h from first to last ccw). */
Vec3 WedgeCentroid(const SurfaceMesh& mesh, Id first, Id last, const Vec3& fallback)
{
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (Id h = first; h != last; h = mesh.RotateCcw(h))
  {
    const Id f = mesh.HalfEdgeFace[h];
    if (mesh.IsVirtualFace(f))
    {
      continue;
    }
    Vec3 c = Vec3::Zero();
    for (Id k = mesh.FaceOffsets[f]; k < mesh.FaceOffsets[f + 1]; ++k)
    {
      c += PointOf(mesh, mesh.FaceVertices[k]);
    }
    sum += c / (mesh.FaceOffsets[f + 1] - mesh.FaceOffsets[f]);
    ++count;
  }
  return count > 0 ? Vec3(sum / count) : fallback;
}

/** Cuts one loop: right-side corners get new points; both sides capped. */
void CutOneLoop(const PolygonSoup& soup, const SurfaceMesh& mesh, const Cycle& loop,
  double separation, SurgeryResult& r)
{
  const size_t n = loop.Vertices.size();
  std::vector<Id> right(n);
  std::vector<Vec3> leftPoint(n), rightPoint(n);
  for (size_t i = 0; i < n; ++i)
  {
    const Id v = loop.Vertices[i];
    const Id out = mesh.HalfEdgeFrom(loop.Edges[i], v);
    const Id back = mesh.HalfEdgeFrom(loop.Edges[(i + n - 1) % n], v);
    const Vec3 p = PointOf(mesh, v);
    // Left of the walk: the faces counter-clockwise from `out` to `back` (Intersection.h);
    // the others are on the right and get the copy.
    right[i] = AppendPoint(r, p, r.PointSource[v]);
    for (Id h = back; h != out; h = mesh.RotateCcw(h))
    {
      if (!mesh.IsVirtualFace(mesh.HalfEdgeFace[h]))
      {
        r.Soup.Connectivity[CornerOf(soup, mesh, h)] = right[i];
      }
    }
    leftPoint[i] = p + separation * (WedgeCentroid(mesh, out, back, p) - p);
    rightPoint[i] = p + separation * (WedgeCentroid(mesh, back, out, p) - p);
  }
  Vec3 leftCentre = Vec3::Zero(), rightCentre = Vec3::Zero();
  for (size_t i = 0; i < n; ++i)
  {
    SetPoint(r.Soup, loop.Vertices[i], leftPoint[i]);
    SetPoint(r.Soup, right[i], rightPoint[i]);
    leftCentre += leftPoint[i] / static_cast<double>(n);
    rightCentre += rightPoint[i] / static_cast<double>(n);
  }
  // The left faces hold the half-edges v_i -> v_i+1, the right ones their twins: each cap
  // runs the other way round its loop, so the result stays consistently oriented.
  const Id cl = AppendPoint(r, leftCentre, NoId), cr = AppendPoint(r, rightCentre, NoId);
  for (size_t i = 0; i < n; ++i)
  {
    const size_t j = (i + 1) % n;
    r.Soup.AddFace(std::array<Id, 3>{ cl, loop.Vertices[j], loop.Vertices[i] });
    r.FaceSource.push_back(NoId);
    r.Soup.AddFace(std::array<Id, 3>{ cr, right[i], right[j] });
    r.FaceSource.push_back(NoId);
  }
}

Id TotalGenus(const SurfaceMesh& mesh, Id* validComponents = nullptr)
{
  Id genus = 0, valid = 0;
  for (const ComponentInfo& c : mesh.Components)
  {
    if (c.Valid())
    {
      genus += c.Genus;
      ++valid;
    }
  }
  if (validComponents)
  {
    *validComponents = valid;
  }
  return genus;
}

/** A loop to cut in this round. */
struct RoundLoop
{
  double Length;
  Id Component;
  LoopType Type;
  Cycle Walk;
};

/** The short handle / tunnel loops of the wanted kinds on every classifiable component. */
std::vector<RoundLoop> ShortLoops(const SurfaceMesh& mesh, const HandleRemovalOptions& options,
  std::vector<std::string>& problems, bool reportProblems)
{
  const LinkingContext context(mesh, options.Linking);
  const std::vector<Cycle> reference = ReferenceBasis(mesh);
  std::vector<RoundLoop> found;
  for (Id c = 0; c < static_cast<Id>(mesh.Components.size()); ++c)
  {
    const ComponentInfo& ci = mesh.Components[c];
    if (ci.Valid() && ci.Genus == 0)
    {
      continue;
    }
    if (!context.Classifiable(c)) // invalid, bounded, self-intersecting, no volume
    {
      if (reportProblems)
      {
        problems.push_back(context.Problem(c) + "; its handles are left alone");
      }
      continue;
    }
    const ReferenceLinking ref = ComputeReferenceLinking(context, c, reference);
    if (!ref.Valid)
    {
      problems.push_back(ref.Problem + "; its handles are left alone");
      continue;
    }
    std::vector<Id> roots;
    for (const Cycle& r : ref.Cycles)
    {
      roots.insert(roots.end(), r.Vertices.begin(), r.Vertices.end());
    }
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    HandleTunnelBasisOptions basisOptions;
    basisOptions.SearchCover = false; // loops longer than the limit are of no use here
    // Per root only its typed greedy basis of the wanted kinds: the same loops (Surgery.h).
    // The searches run through the filters' parallel hook; the stream does not depend on it.
    const ShortLoopCandidates candidates(mesh, c, roots, options.MaximumLoopLength, 0,
      options.Linking.For, options.ReducePerRoot ? &ref : nullptr, options.Kinds);
    const HandleTunnelBasis basis = ComputeHandleTunnelBasis(ref, candidates.View(), basisOptions);
    for (size_t k = 0; k < basis.Loops.size(); ++k)
    {
      const LoopType t = basis.Types[k];
      const bool wanted = options.Kinds == LoopKinds::HandlesAndTunnels ||
        (options.Kinds == LoopKinds::Handles && t == LoopType::Handle) ||
        (options.Kinds == LoopKinds::Tunnels && t == LoopType::Tunnel);
      if (wanted && basis.Loops[k].Length < options.MaximumLoopLength)
      {
        found.push_back({ basis.Loops[k].Length, c, t, basis.Loops[k] });
      }
    }
  }
  std::sort(found.begin(), found.end(),
    [](const RoundLoop& a, const RoundLoop& b)
    {
      if (a.Length != b.Length)
      {
        return a.Length < b.Length;
      }
      return a.Component != b.Component ? a.Component < b.Component
                                        : a.Walk.Vertices < b.Walk.Vertices;
    });
  return found;
}

/** Shortest first, each vertex-disjoint from those taken. */
std::vector<RoundLoop> DisjointPrefix(const SurfaceMesh& mesh, std::vector<RoundLoop> loops)
{
  std::vector<unsigned char> used(mesh.NumberOfPoints, 0);
  std::vector<RoundLoop> taken;
  for (RoundLoop& l : loops)
  {
    const bool free = std::none_of(
      l.Walk.Vertices.begin(), l.Walk.Vertices.end(), [&](Id v) { return used[v] != 0; });
    if (free)
    {
      for (Id v : l.Walk.Vertices)
      {
        used[v] = 1;
      }
      taken.push_back(std::move(l));
    }
  }
  return taken;
}

} // namespace

bool CutAndCap(const PolygonSoup& soup, const SurfaceMesh& mesh, const std::vector<Cycle>& loops,
  double separation, SurgeryResult& result, std::string& problem)
{
  if (!CheckLoops(mesh, loops, problem))
  {
    return false;
  }
  result = Identity(soup);
  for (const Cycle& loop : loops)
  {
    CutOneLoop(soup, mesh, loop, separation, result);
  }
  return true;
}

struct ShortLoopCandidates::Impl
{
  const SurfaceMesh* Mesh = nullptr;
  Id Component = NoId;
  std::vector<Id> Roots;
  size_t MaxCount = 0;
  ParallelFor For;
  bool Exceeded = false;
  BasisMetric Metric;
  ShortestBasisSeed Seed;
  std::unique_ptr<SigmaSearch> Search;
  SigmaCandidates Items;
  const ReferenceLinking* Typed = nullptr;
  SigmaLabels Labels;
};

namespace
{

/** Vertices within `radius` of v (edge lengths), by a plain Dijkstra on a closed component:
 * the size of the ball a sigma search from v to that radius settles; stops past `cap`. */
size_t BallSize(
  const SurfaceMesh& mesh, Id v, double radius, size_t cap, std::vector<double>& distance)
{
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<Id> touched{ v };
  distance[v] = 0.0;
  heap.push({ 0.0, v });
  size_t settled = 0;
  while (!heap.empty() && settled <= cap)
  {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > distance[u])
    {
      continue;
    }
    ++settled;
    const Id first = mesh.VertexHalfEdge[u];
    Id h = first;
    do
    {
      const Id w = mesh.Target(h);
      const double dw = d + mesh.EdgeLength(mesh.HalfEdgeEdge[h]);
      if (dw <= radius && dw < distance[w])
      {
        if (distance[w] == std::numeric_limits<double>::infinity())
        {
          touched.push_back(w);
        }
        distance[w] = dw;
        heap.push({ dw, w });
      }
      h = mesh.RotateCcw(h);
    } while (h != first && h != NoId);
  }
  for (Id t : touched)
  {
    distance[t] = std::numeric_limits<double>::infinity();
  }
  return settled;
}

/**
 * The labels of the typed reduction: per edge the push-off cochain entries of the reference
 * cycles (their sum over a closed walk is w = (I(r_j, c))_j), and a filter that takes a
 * candidate iff it is of the wanted kinds: x = I^-1 w its coordinates (exact integers), the
 * row L^T x zero and the column L x not (handle), or the reverse (tunnel), as TypeOf. One
 * kind alone: its classes span g dimensions mod 2, the rank where a root's search stops.
 */
SigmaLabels TypeLabels(const ReferenceLinking& ref, LoopKinds kinds)
{
  const SurfaceMesh& mesh = ref.Surface();
  const Id ne = mesh.NumberOfEdges();
  const int n = static_cast<int>(ref.Cycles.size());
  SigmaLabels l;
  l.Count = n;
  l.EdgeStart.assign(static_cast<size_t>(ne) + 1, 0);
  for (Id e = 0; e < ne; ++e)
  {
    ref.ForEachCochainEntry(e,
      [&](Id cycle, int value)
      {
        l.EntryLabel.push_back(static_cast<int>(cycle));
        l.EntryValue.push_back(value);
      });
    l.EdgeStart[e + 1] = static_cast<Id>(l.EntryLabel.size());
  }
  // Row(x) = L^T I^-1 w and Column(x) = L I^-1 w as integer matrices of w.
  const std::vector<std::int64_t>& inv = ref.InverseIntersectionMatrix();
  std::vector<std::int64_t> row(static_cast<size_t>(n) * n, 0), column(row.size(), 0);
  for (int j = 0; j < n; ++j)
  {
    for (int m = 0; m < n; ++m)
    {
      for (int k = 0; k < n; ++k)
      {
        row[j * n + m] += ref.Linking[k * n + j] * inv[k * n + m];
        column[j * n + m] += ref.Linking[j * n + k] * inv[k * n + m];
      }
    }
  }
  l.Rank = kinds == LoopKinds::HandlesAndTunnels ? 0 : static_cast<int>(ref.Genus);
  l.Accept = [n, kinds, row = std::move(row), column = std::move(column)](const std::int64_t* w)
  {
    bool rowZero = true, columnZero = true;
    for (int j = 0; j < n && (rowZero || columnZero); ++j)
    {
      std::int64_t r = 0, c = 0;
      for (int m = 0; m < n; ++m)
      {
        r += row[j * n + m] * w[m];
        c += column[j * n + m] * w[m];
      }
      rowZero = rowZero && r == 0;
      columnZero = columnZero && c == 0;
    }
    switch (kinds)
    {
      case LoopKinds::Handles:
        return rowZero && !columnZero; // trivial inside only
      case LoopKinds::Tunnels:
        return columnZero && !rowZero; // trivial outside only
      default:
        return rowZero != columnZero; // a handle or a tunnel, not mixed (or trivial)
    }
  };
  return l;
}

} // namespace

ShortLoopCandidates::ShortLoopCandidates(const SurfaceMesh& mesh, Id c,
  const std::vector<Id>& roots, double maxLength, size_t maxCount, const ParallelFor& pfor,
  const ReferenceLinking* typed, LoopKinds kinds)
  : P(std::make_unique<Impl>())
{
  P->Mesh = &mesh;
  P->Component = c;
  P->Roots = roots;
  P->MaxCount = maxCount;
  P->For = pfor;
  P->Typed = typed;
  if (typed)
  {
    P->Labels = TypeLabels(*typed, kinds);
  }
  this->Collect(maxLength);
}

ShortLoopCandidates::~ShortLoopCandidates() = default;

void ShortLoopCandidates::Collect(double maxLength)
{
  Impl& p = *P;
  const SurfaceMesh& mesh = *p.Mesh;
  p.Items = SigmaCandidates();
  p.Exceeded = false;
  if (p.Roots.empty())
  {
    return;
  }
  if (p.MaxCount > 0 && mesh.Components[p.Component].BoundaryLoops == 0)
  {
    // The roots of one basis see balls of similar size: a few of them estimate the cost
    // of all the searches (a sigma of length <= L has both ends within L/2 of its root).
    const size_t samples = std::min<size_t>(4, p.Roots.size());
    const size_t allowed = 8 * p.MaxCount * samples / p.Roots.size(); // settles of the samples
    std::vector<double> distance(mesh.NumberOfPoints, std::numeric_limits<double>::infinity());
    size_t settled = 0;
    for (size_t k = 0; k < samples && settled <= allowed; ++k)
    {
      settled += BallSize(
        mesh, p.Roots[k * p.Roots.size() / samples], 0.5 * maxLength, allowed - settled, distance);
    }
    if (settled > allowed)
    {
      p.Exceeded = true;
      return;
    }
  }
  if (!p.Search)
  {
    p.Metric = ComputeBasisMetric(mesh, {}, FundamentalCycleOptions().WeightEpsilon);
    if (!p.Metric.Error.empty())
    {
      return;
    }
    p.Seed = BuildShortestBasisSeed(mesh, p.Metric.Cost);
    p.Search = std::make_unique<SigmaSearch>(mesh, p.Metric.Cost, p.Seed.Annotation);
  }
  p.Items = p.Typed ? p.Search->CollectTyped(p.Roots, maxLength, p.Labels, p.For)
                    : p.Search->Collect(p.Roots, maxLength, false, p.For);
  if (p.MaxCount > 0 && p.Items.Items.size() > p.MaxCount)
  {
    p.Items = SigmaCandidates();
    p.Exceeded = true;
  }
}

bool ShortLoopCandidates::Exceeded() const
{
  return P->Exceeded;
}

size_t ShortLoopCandidates::Size() const
{
  return P->Items.Items.size();
}

long long ShortLoopCandidates::SettledVertices() const
{
  return P->Search ? P->Search->SettledVertices() : 0;
}

ClassedCandidates ShortLoopCandidates::View() const
{
  ClassedCandidates view;
  const Impl* p = P.get();
  view.Count = p->Items.Items.size();
  view.Bits = p->Items.Bits;
  view.Class = [p](size_t i) { return p->Items.Class(i); };
  view.Walk = [p](size_t i, Cycle& walk)
  {
    const SigmaCandidate& s = p->Items.Items[i];
    walk = p->Search->Walk(s.Root, s.Edge);
    return !walk.Vertices.empty() && walk.Component == p->Component;
  };
  return view;
}

HandleRemovalResult RemoveSmallHandles(const PolygonSoup& soup, const HandleRemovalOptions& options)
{
  HandleRemovalResult result;
  result.Surface = Identity(soup);
  SurfaceMesh mesh = BuildSurfaceMesh(soup);
  Id validBefore = 0;
  result.GenusBefore = TotalGenus(mesh, &validBefore);
  result.GenusAfter = result.GenusBefore;
  if (!(options.MaximumLoopLength > 0.0))
  {
    result.Problems.push_back("the maximum loop length must be positive");
    return result;
  }
  result.Verified = true;
  for (Id round = 0; round < options.MaximumRounds; ++round)
  {
    const std::vector<RoundLoop> loops =
      DisjointPrefix(mesh, ShortLoops(mesh, options, result.Problems, round == 0));
    if (loops.empty())
    {
      break;
    }
    std::vector<Cycle> walks;
    for (const RoundLoop& l : loops)
    {
      walks.push_back(l.Walk);
    }
    SurgeryResult cut;
    std::string problem;
    if (!CutAndCap(result.Surface.Soup, mesh, walks, options.Separation, cut, problem))
    {
      result.Problems.push_back("round " + std::to_string(round) + ": " + problem);
      result.Verified = false;
      break;
    }
    for (const RoundLoop& l : loops)
    {
      RemovedLoop removed{ l.Type, l.Length, round, {} };
      for (Id v : l.Walk.Vertices)
      {
        removed.InputPoints.push_back(result.Surface.PointSource[v]);
      }
      result.Removed.push_back(std::move(removed));
    }
    // Compose the maps back to the input.
    for (Id& p : cut.PointSource)
    {
      p = p == NoId ? NoId : result.Surface.PointSource[p];
    }
    for (Id& f : cut.FaceSource)
    {
      f = f == NoId ? NoId : result.Surface.FaceSource[f];
    }
    result.Surface = std::move(cut);
    const Id genusBefore = TotalGenus(mesh);
    const Id componentsBefore = static_cast<Id>(mesh.Components.size());
    mesh = BuildSurfaceMesh(result.Surface.Soup);
    Id valid = 0;
    const Id genus = TotalGenus(mesh, &valid);
    if (genus != genusBefore - static_cast<Id>(loops.size()) || valid != validBefore ||
      static_cast<Id>(mesh.Components.size()) != componentsBefore)
    {
      std::ostringstream why;
      why << "round " << round << " cut " << loops.size() << " loops but the genus went from "
          << genusBefore << " to " << genus << " (" << valid << " valid components of "
          << mesh.Components.size() << ")";
      result.Problems.push_back(why.str());
      result.Verified = false;
      break;
    }
  }
  result.GenusAfter = TotalGenus(mesh);
  result.Verified = result.Verified &&
    result.GenusBefore - result.GenusAfter == static_cast<Id>(result.Removed.size());
  return result;
}

namespace
{

/** Removes dangling branches (vertices with one cut edge), repeatedly. */
void Prune(const SurfaceMesh& mesh, std::vector<unsigned char>& cut)
{
  std::vector<Id> degree(mesh.NumberOfPoints, 0);
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (cut[e])
    {
      ++degree[mesh.EdgeVertices[e][0]];
      ++degree[mesh.EdgeVertices[e][1]];
    }
  }
  std::vector<Id> queue;
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (degree[v] == 1)
    {
      queue.push_back(v);
    }
  }
  while (!queue.empty())
  {
    const Id v = queue.back();
    queue.pop_back();
    if (degree[v] != 1)
    {
      continue;
    }
    const Id h0 = mesh.VertexHalfEdge[v];
    Id h = h0;
    do
    {
      const Id e = mesh.HalfEdgeEdge[h];
      if (cut[e])
      {
        cut[e] = 0;
        --degree[v];
        const Id w = mesh.Target(h);
        if (--degree[w] == 1)
        {
          queue.push_back(w);
        }
        break;
      }
      h = mesh.RotateCcw(h);
    } while (h != h0);
  }
}

bool Interior(const SurfaceMesh& mesh, Id e)
{
  const auto& he = mesh.EdgeHalfEdges[e];
  return he[0] != NoId && he[1] != NoId && !mesh.EdgeOnBoundary[e] &&
    mesh.Components[mesh.FaceComponent[mesh.HalfEdgeFace[he[0]]]].Valid();
}

void SortByLengthDescending(const SurfaceMesh& mesh, std::vector<Id>& edges)
{
  std::vector<double> len(edges.size());
  for (size_t k = 0; k < edges.size(); ++k)
  {
    len[k] = mesh.EdgeLength(edges[k]);
  }
  std::vector<size_t> order(edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](size_t a, size_t b) { return len[a] != len[b] ? len[a] > len[b] : edges[a] < edges[b]; });
  std::vector<Id> sorted;
  for (size_t k : order)
  {
    sorted.push_back(edges[k]);
  }
  edges = std::move(sorted);
}

} // namespace

CutGraph CutGraphFromDualTree(const SurfaceMesh& mesh, const std::vector<Id>& keep)
{
  CutGraph graph;
  const Id ne = mesh.NumberOfEdges();
  std::vector<unsigned char> listed(ne, 0), inTree(ne, 0);
  std::vector<Id> order;
  for (Id e : keep)
  {
    if (e >= 0 && e < ne && !listed[e] && Interior(mesh, e))
    {
      listed[e] = 1;
      order.push_back(e);
    }
  }
  std::vector<Id> rest;
  for (Id e = 0; e < ne; ++e)
  {
    if (!listed[e] && Interior(mesh, e))
    {
      rest.push_back(e);
    }
  }
  SortByLengthDescending(mesh, rest);
  order.insert(order.end(), rest.begin(), rest.end());
  DisjointSets faces(mesh.NumberOfFaces());
  for (Id e : order)
  {
    const auto& he = mesh.EdgeHalfEdges[e];
    inTree[e] = faces.Union(mesh.HalfEdgeFace[he[0]], mesh.HalfEdgeFace[he[1]]);
  }
  graph.Cut.assign(ne, 0);
  for (Id e = 0; e < ne; ++e)
  {
    const Id h =
      mesh.EdgeHalfEdges[e][0] != NoId ? mesh.EdgeHalfEdges[e][0] : mesh.EdgeHalfEdges[e][1];
    const bool valid =
      h != NoId && mesh.Components[mesh.FaceComponent[mesh.HalfEdgeFace[h]]].Valid();
    graph.Cut[e] = valid && !inTree[e];
  }
  Prune(mesh, graph.Cut);
  // A closed sphere has nothing left: keep a path of two edges so that it opens to a disk.
  std::vector<unsigned char> hasCut(mesh.Components.size(), 0);
  for (Id e = 0; e < ne; ++e)
  {
    if (graph.Cut[e])
    {
      hasCut[mesh.VertexComponent[mesh.EdgeVertices[e][0]]] = 1;
    }
  }
  for (size_t c = 0; c < mesh.Components.size(); ++c)
  {
    const ComponentInfo& ci = mesh.Components[c];
    if (ci.Valid() && !hasCut[c] && ci.BoundaryLoops == 0 && ci.Edges >= 2)
    {
      const Id h = mesh.VertexHalfEdge[ci.FirstVertex];
      graph.Cut[mesh.HalfEdgeEdge[h]] = 1;
      graph.Cut[mesh.HalfEdgeEdge[mesh.RotateCcw(h)]] = 1;
    }
  }
  for (Id e = 0; e < ne; ++e)
  {
    if (graph.Cut[e] && !mesh.EdgeOnBoundary[e])
    {
      graph.SeamLength += mesh.EdgeLength(e);
      ++graph.SeamEdges;
    }
  }
  return graph;
}

CutGraph CutGraphFromCycles(const SurfaceMesh& mesh, const std::vector<Cycle>& cycles)
{
  // Seams must join the cycles to each other and to the boundary loops. Shortest paths
  // from that set (multi-source Dijkstra) make those joins short: the edges of the
  // shortest-path forest are kept uncut last but one, the other edges first, those whose
  // loop through the forest d(a) + |ab| + d(b) is longest first (Erickson-Whittlesey's
  // order for short cut graphs), the cycle edges last.
  const Id ne = mesh.NumberOfEdges();
  std::vector<unsigned char> onCycle(ne, 0);
  std::vector<double> dist(mesh.NumberOfPoints, std::numeric_limits<double>::infinity());
  std::vector<Id> parentEdge(mesh.NumberOfPoints, NoId);
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  const auto source = [&](Id v)
  {
    if (dist[v] != 0.0)
    {
      dist[v] = 0.0;
      heap.push({ 0.0, v });
    }
  };
  for (const Cycle& c : cycles)
  {
    for (size_t i = 0; i < c.Edges.size(); ++i)
    {
      onCycle[c.Edges[i]] = 1;
      source(c.Vertices[i]);
    }
  }
  for (Id e = 0; e < ne; ++e)
  {
    if (mesh.EdgeOnBoundary[e])
    {
      source(mesh.EdgeVertices[e][0]);
      source(mesh.EdgeVertices[e][1]);
    }
  }
  // Components with neither: one source, the lowest vertex.
  std::vector<unsigned char> seeded(mesh.Components.size(), 0);
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (dist[v] == 0.0)
    {
      seeded[mesh.VertexComponent[v]] = 1;
    }
  }
  for (size_t c = 0; c < mesh.Components.size(); ++c)
  {
    if (!seeded[c] && mesh.Components[c].Valid())
    {
      source(mesh.Components[c].FirstVertex);
    }
  }
  while (!heap.empty())
  {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v])
    {
      continue;
    }
    const Id c = mesh.VertexComponent[v];
    if (c == NoId || !mesh.Components[c].Valid())
    {
      continue;
    }
    const Id h0 = mesh.VertexHalfEdge[v];
    Id h = h0;
    do
    {
      const Id e = mesh.HalfEdgeEdge[h], w = mesh.Target(h);
      const double nd = d + mesh.EdgeLength(e);
      if (nd < dist[w])
      {
        dist[w] = nd;
        parentEdge[w] = e;
        heap.push({ nd, w });
      }
      h = mesh.RotateCcw(h);
    } while (h != h0);
  }
  std::vector<unsigned char> inForest(ne, 0);
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    if (parentEdge[v] != NoId)
    {
      inForest[parentEdge[v]] = 1;
    }
  }
  std::vector<std::pair<double, Id>> others, forest;
  std::vector<Id> seams;
  for (Id e = 0; e < ne; ++e)
  {
    const double loop =
      dist[mesh.EdgeVertices[e][0]] + dist[mesh.EdgeVertices[e][1]] + mesh.EdgeLength(e);
    if (onCycle[e])
    {
      seams.push_back(e);
    }
    else
    {
      (inForest[e] ? forest : others).push_back({ -loop, e });
    }
  }
  std::sort(others.begin(), others.end());
  std::sort(forest.begin(), forest.end());
  SortByLengthDescending(mesh, seams);
  std::vector<Id> keep;
  for (const auto& o : others)
  {
    keep.push_back(o.second);
  }
  for (const auto& f : forest)
  {
    keep.push_back(f.second);
  }
  keep.insert(keep.end(), seams.begin(), seams.end());
  return CutGraphFromDualTree(mesh, keep);
}

CutGraph CutGraphFromTreeCotree(const SurfaceMesh& mesh, const CycleSet& set)
{
  std::vector<Id> cotree;
  for (Id e = 0; e < static_cast<Id>(set.Roles.size()); ++e)
  {
    const EdgeRole r = set.Roles[e];
    if (r == EdgeRole::Cotree || r == EdgeRole::DanglingBridge || r == EdgeRole::InternalBridge)
    {
      cotree.push_back(e);
    }
  }
  return CutGraphFromDualTree(mesh, cotree);
}

namespace
{

/** Branch ids of the seam edges: maximal paths through cut-graph vertices of degree 2. */
void LabelSeams(const SurfaceMesh& mesh, const CutGraph& graph, CutToDiskResult& r)
{
  const Id ne = mesh.NumberOfEdges();
  std::vector<Id> degree(mesh.NumberOfPoints, 0), label(ne, NoId);
  for (Id e = 0; e < ne; ++e)
  {
    if (graph.Cut[e])
    {
      ++degree[mesh.EdgeVertices[e][0]];
      ++degree[mesh.EdgeVertices[e][1]];
    }
  }
  const auto seam = [&](Id e) { return graph.Cut[e] && !mesh.EdgeOnBoundary[e]; };
  // The other seam edge at v when v continues a branch (degree 2, both edges seams).
  const auto through = [&](Id v, Id from)
  {
    if (degree[v] != 2)
    {
      return NoId;
    }
    const Id h0 = mesh.VertexHalfEdge[v];
    Id h = h0;
    do
    {
      const Id e = mesh.HalfEdgeEdge[h];
      if (e != from && graph.Cut[e])
      {
        return seam(e) ? e : NoId;
      }
      h = mesh.RotateCcw(h);
    } while (h != h0);
    return NoId;
  };
  Id branches = 0;
  for (Id e = 0; e < ne; ++e)
  {
    if (!seam(e) || label[e] != NoId)
    {
      continue;
    }
    label[e] = branches;
    for (Id end : { mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1] })
    {
      Id v = end, from = e;
      for (Id next = through(v, from); next != NoId && label[next] == NoId; next = through(v, from))
      {
        label[next] = branches;
        v =
          mesh.EdgeVertices[next][0] == v ? mesh.EdgeVertices[next][1] : mesh.EdgeVertices[next][0];
        from = next;
      }
    }
    ++branches;
  }
  for (Id e = 0; e < ne; ++e)
  {
    if (seam(e))
    {
      r.SeamEdges.push_back(e);
      r.SeamId.push_back(label[e]);
      r.SeamLength += mesh.EdgeLength(e);
    }
  }
}

} // namespace

CutToDiskResult CutToDisk(const PolygonSoup& soup, const SurfaceMesh& mesh, const CutGraph& graph)
{
  CutToDiskResult result;
  result.Surface = Identity(soup);
  SurgeryResult& s = result.Surface;
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    const Id c = mesh.VertexComponent[v];
    if (c == NoId || !mesh.Components[c].Valid())
    {
      continue;
    }
    const Id h0 = mesh.VertexHalfEdge[v];
    Id start = NoId;
    for (Id h = h0;;)
    {
      if (graph.Cut[mesh.HalfEdgeEdge[h]])
      {
        start = h;
        break;
      }
      h = mesh.RotateCcw(h);
      if (h == h0)
      {
        break;
      }
    }
    if (start == NoId)
    {
      continue;
    }
    // One copy per wedge between cut edges; the first wedge keeps the point's id.
    Id copy = NoId;
    bool first = true;
    Id h = start;
    do
    {
      const Id f = mesh.HalfEdgeFace[h];
      if (!mesh.IsVirtualFace(f))
      {
        if (copy == NoId)
        {
          copy = first ? v : AppendPoint(s, PointOf(mesh, v), v);
          first = false;
        }
        s.Soup.Connectivity[CornerOf(soup, mesh, h)] = copy;
      }
      h = mesh.RotateCcw(h);
      if (graph.Cut[mesh.HalfEdgeEdge[h]])
      {
        copy = NoId;
      }
    } while (h != start);
  }
  LabelSeams(mesh, graph, result);
  // Verify: every output component from a valid input component is a disk.
  const SurfaceMesh out = BuildSurfaceMesh(s.Soup);
  std::vector<Id> soupFaceComponent(soup.NumberOfFaces(), NoId);
  for (Id f = 0; f < mesh.NumberOfRealFaces; ++f)
  {
    soupFaceComponent[mesh.FaceSource[f]] = mesh.FaceComponent[f];
  }
  Id disks = 0, validInput = 0;
  for (const ComponentInfo& ci : mesh.Components)
  {
    validInput += ci.Valid();
  }
  std::vector<unsigned char> counted(out.Components.size(), 0);
  result.Verified = true;
  for (Id f = 0; f < out.NumberOfRealFaces; ++f)
  {
    const Id oc = out.FaceComponent[f], ic = soupFaceComponent[out.FaceSource[f]];
    if (ic == NoId || !mesh.Components[ic].Valid() || counted[oc])
    {
      continue;
    }
    counted[oc] = 1;
    const ComponentInfo& ci = out.Components[oc];
    const bool disk = ci.Valid() && ci.EulerCharacteristic == 1 && ci.BoundaryLoops == 1;
    disks += disk;
    result.Verified = result.Verified && disk;
  }
  result.Verified = result.Verified && disks == validInput;
  for (size_t c = 0; c < mesh.Components.size(); ++c)
  {
    if (!mesh.Components[c].Valid())
    {
      result.Problems.push_back("component " + std::to_string(c) + " is not a valid surface (" +
        mesh.Components[c].Problem + "): left uncut");
    }
  }
  return result;
}

namespace
{

/** The vertices of the reference cycles, sorted, once each. */
std::vector<Id> RootsOf(const ReferenceLinking& ref)
{
  std::vector<Id> roots;
  for (const Cycle& r : ref.Cycles)
  {
    roots.insert(roots.end(), r.Vertices.begin(), r.Vertices.end());
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

double TotalLength(const std::vector<Cycle>& cycles)
{
  double total = 0.0;
  for (const Cycle& cy : cycles)
  {
    total += cy.Length;
  }
  return total;
}

/** The longest cycle: the stream's first length bound. */
double LongestCycle(const std::vector<Cycle>& cycles)
{
  double bound = 0.0;
  for (const Cycle& cy : cycles)
  {
    bound = std::max(bound, cy.Length);
  }
  return bound;
}

/** The typed greedy over the classified stream of `roots`, its length bound doubled until
 * complete (or over budget). */
HandleTunnelBasis StreamBasis(const ReferenceLinking& ref, const std::vector<Id>& roots,
  double bound, const HandleTunnelLoopsOptions& options, const ParallelFor& pfor,
  HandleTunnelStreamStats& stats)
{
  HandleTunnelBasis basis;
  if (!(bound > 0.0) || roots.empty())
  {
    return basis;
  }
  HandleTunnelBasisOptions bo;
  bo.SearchCover = false; // the fallback searches the cover
  ShortLoopCandidates candidates(ref.Surface(), ref.Component, roots, bound,
    options.MaximumCandidates, pfor, options.ReducePerRoot ? &ref : nullptr);
  stats.Roots = static_cast<Id>(roots.size());
  for (int round = 0;; ++round)
  {
    stats.Collects = round + 1;
    stats.Bound = bound;
    stats.Candidates = candidates.Size();
    stats.OverBudget = candidates.Exceeded();
    if (candidates.Exceeded())
    {
      break;
    }
    basis = ComputeHandleTunnelBasis(ref, candidates.View(), bo);
    if (basis.Complete || round >= options.LengthDoublings)
    {
      break;
    }
    bound *= 2.0;
    candidates.Collect(bound);
  }
  stats.Settled = candidates.SettledVertices();
  stats.Total = basis.Complete ? TotalLength(basis.Loops) : 0.0;
  return basis;
}

/** Vertices every `spacing` of arc length along each cycle, from its first one; sorted,
 * once each. */
std::vector<Id> NetAlongCycles(
  const SurfaceMesh& mesh, const std::vector<Cycle>& cycles, double spacing)
{
  std::vector<Id> roots;
  for (const Cycle& c : cycles)
  {
    double since = spacing;
    for (size_t i = 0; i < c.Vertices.size() && i < c.Edges.size(); ++i)
    {
      if (since >= spacing)
      {
        roots.push_back(c.Vertices[i]);
        since = 0.0;
      }
      since += mesh.EdgeLength(c.Edges[i]);
    }
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

/**
 * The net tier (FromStream 2) when the exact stream is over budget: roots on a net along
 * the component's shortest basis cycles (a basis too: every non-trivial loop meets it),
 * as dense as the budget allows. Its per-root search cost is estimated from up to 4 roots
 * (BallSize), the spacing set so that the searches settle about `budget` vertices. Empty
 * when even 2 roots per cycle would not fit.
 */
std::vector<Id> NetRoots(
  const SurfaceMesh& mesh, const std::vector<Cycle>& mine, double bound, size_t budget)
{
  double total = 0.0;
  std::vector<Id> all;
  for (const Cycle& c : mine)
  {
    total += c.Length;
    all.insert(all.end(), c.Vertices.begin(), c.Vertices.end());
  }
  if (all.empty() || !(total > 0.0))
  {
    return {};
  }
  const size_t samples = std::min<size_t>(4, mine.size());
  std::vector<double> distance(mesh.NumberOfPoints, std::numeric_limits<double>::infinity());
  size_t settled = 0;
  for (size_t k = 0; k < samples; ++k)
  {
    const Cycle& c = mine[k * mine.size() / samples];
    settled += BallSize(mesh, c.Vertices[c.Vertices.size() / 2], 0.5 * bound, budget, distance);
  }
  const double perRoot = std::max<double>(1.0, static_cast<double>(settled) / samples);
  const double allowed = static_cast<double>(budget) / perRoot;
  if (allowed < 2.0 * static_cast<double>(mine.size()))
  {
    return {};
  }
  return NetAlongCycles(mesh, mine, total / allowed);
}

/** The loops of the component's shortest basis of the right types, then the cover. */
HandleTunnelBasis ShortestBasisByType(const ReferenceLinking& ref, const std::vector<Cycle>& mine)
{
  size_t at = 0;
  return ComputeHandleTunnelBasis(ref,
    [&](Cycle& next)
    {
      if (at >= mine.size())
      {
        return false;
      }
      next = mine[at++];
      return true;
    });
}

} // namespace

HandleTunnelLoopsResult ComputeHandleTunnelLoops(
  const LinkingContext& context, const HandleTunnelLoopsOptions& options)
{
  const SurfaceMesh& mesh = context.Mesh();
  HandleTunnelLoopsResult result;
  result.FromStream.assign(mesh.Components.size(), 0);
  result.Streams.assign(mesh.Components.size(), HandleTunnelStreamStats());
  result.NetStreams = result.Streams;
  result.FallbackTotal.assign(mesh.Components.size(), 0.0);
  const std::vector<Cycle> reference = ReferenceBasis(mesh);
  ShortestBasisOptions so;
  so.For = context.Options().For;
  const ShortestBasisResult shortest = ComputeShortestBasis(mesh, {}, so);
  for (Id c = 0; c < static_cast<Id>(mesh.Components.size()); ++c)
  {
    const ComponentInfo& ci = mesh.Components[c];
    if (!ci.Valid())
    {
      result.Problems.push_back(context.Problem(c)); // "component c is not a valid surface"
      continue;
    }
    if (ci.Genus == 0)
    {
      continue;
    }
    const ReferenceLinking ref = ComputeReferenceLinking(context, c, reference);
    if (!ref.Valid)
    {
      result.Problems.push_back(ref.Problem);
      continue;
    }
    std::vector<Cycle> mine;
    for (const Cycle& cy : shortest.Cycles)
    {
      if (cy.Component == c)
      {
        mine.push_back(cy);
      }
    }
    const ParallelFor& pfor = context.Options().For;
    const double bound = LongestCycle(mine);
    HandleTunnelBasis basis =
      StreamBasis(ref, RootsOf(ref), bound, options, pfor, result.Streams[c]);
    result.FromStream[c] = basis.Complete ? 1 : 0;
    if (!basis.Complete)
    {
      HandleTunnelBasis net;
      if (options.NetStream && result.Streams[c].OverBudget)
      {
        HandleTunnelLoopsOptions netOptions = options;
        netOptions.MaximumCandidates = std::max<size_t>(1, options.NetSettledVertices / 6);
        const std::vector<Id> roots = NetRoots(mesh, mine, bound, options.NetSettledVertices);
        net = StreamBasis(ref, roots, bound, netOptions, pfor, result.NetStreams[c]);
      }
      basis = ShortestBasisByType(ref, mine);
      result.FallbackTotal[c] = basis.Complete ? TotalLength(basis.Loops) : 0.0;
      if (net.Complete && (!basis.Complete || TotalLength(net.Loops) < result.FallbackTotal[c]))
      {
        basis = std::move(net);
        result.FromStream[c] = 2;
      }
    }
    if (!basis.Complete)
    {
      result.Problems.push_back(basis.Problem);
    }
    result.Loops.insert(result.Loops.end(), basis.Loops.begin(), basis.Loops.end());
    result.Types.insert(result.Types.end(), basis.Types.begin(), basis.Types.end());
  }
  return result;
}

} // namespace curvaturecycles
