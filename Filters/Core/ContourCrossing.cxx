// SPDX-License-Identifier: BSD-3-Clause
#include "ContourCrossing.h"

#include <algorithm>
#include <array>

namespace curvaturecycles
{

namespace
{

/** First outgoing tree half-edge of v in counter-clockwise order, NoId if none. */
Id FirstTreeHalfEdge(const SurfaceMesh& mesh, const RootedTree& tree, Id v)
{
  const Id start = mesh.VertexHalfEdge[v];
  if (start == NoId)
  {
    return NoId;
  }
  Id h = start;
  do
  {
    if (tree.InTree[mesh.HalfEdgeEdge[h]])
    {
      return h;
    }
    h = mesh.RotateCcw(h);
  } while (h != start);
  return NoId;
}

/** x strictly inside the cyclic interval going up from lo to hi (all in one component). */
bool CyclicallyBetween(Id x, Id lo, Id hi)
{
  return lo < hi ? (lo < x && x < hi) : (x > lo || x < hi);
}

} // namespace

TreeContour BuildTreeContour(const SurfaceMesh& mesh, const RootedTree& tree)
{
  TreeContour contour;
  const Id numberOfComponents = static_cast<Id>(mesh.Components.size());
  contour.Position.assign(mesh.NumberOfHalfEdges(), NoId);
  contour.Preorder.assign(mesh.NumberOfPoints, NoId);
  contour.Postorder.assign(mesh.NumberOfPoints, NoId);
  contour.ComponentStart.assign(numberOfComponents + 1, 0);
  Id position = 0;
  Id preorder = 0;
  Id postorder = 0;
  for (Id c = 0; c < numberOfComponents; ++c)
  {
    contour.ComponentStart[c] = position;
    const Id root = c < static_cast<Id>(tree.Roots.size()) ? tree.Roots[c] : NoId;
    if (root == NoId || !mesh.Components[c].Valid())
    {
      continue;
    }
    contour.Preorder[root] = preorder++;
    const Id first = FirstTreeHalfEdge(mesh, tree, root);
    if (first != NoId)
    {
      // Walk with T on the left: at each vertex turn counter-clockwise from the edge we
      // came by, passing (and numbering) non-tree corners, until the next tree edge. Each
      // half-edge of the component is met exactly once; the bound guards a broken tree.
      Id h = first;
      Id steps = 0;
      do
      {
        const Id e = mesh.HalfEdgeEdge[h];
        if (tree.InTree[e])
        {
          const Id from = mesh.Origin(h);
          const Id to = mesh.Target(h);
          if (tree.ParentEdge[to] == e && tree.Parent[to] == from)
          {
            contour.Preorder[to] = preorder++;
          }
          else
          {
            contour.Postorder[from] = postorder++;
          }
          h = mesh.RotateCcw(mesh.HalfEdgeTwin[h]);
        }
        else
        {
          contour.Position[h] = position++;
          h = mesh.RotateCcw(h);
        }
      } while (h != first && ++steps <= mesh.NumberOfHalfEdges());
    }
    contour.Postorder[root] = postorder++;
  }
  contour.ComponentStart[numberOfComponents] = position;
  return contour;
}

int ContourCrossing(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f)
{
  if (e == f)
  {
    return 0;
  }
  // C_e leaves the contracted tree through the corner of a->b and comes back through the
  // corner of b->a; inside the small disk it is the chord from "in" to "out".
  const Id eOut = contour.Position[mesh.EdgeHalfEdges[e][0]];
  const Id eIn = contour.Position[mesh.EdgeHalfEdges[e][1]];
  const Id fOut = contour.Position[mesh.EdgeHalfEdges[f][0]];
  const Id fIn = contour.Position[mesh.EdgeHalfEdges[f][1]];
  if (eOut == NoId || eIn == NoId || fOut == NoId || fIn == NoId ||
    mesh.VertexComponent[mesh.EdgeVertices[e][0]] != mesh.VertexComponent[mesh.EdgeVertices[f][0]])
  {
    return 0;
  }
  const bool fInInside = CyclicallyBetween(fIn, eIn, eOut);
  const bool fOutInside = CyclicallyBetween(fOut, eIn, eOut);
  if (fInInside == fOutInside)
  {
    return 0;
  }
  // Counter-clockwise order eIn, fIn, eOut, fOut: C_f enters on the right of chord e
  // and leaves on its left, which SignedIntersection counts as +1.
  return fInInside ? 1 : -1;
}

bool HasAncestorEndpoints(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f)
{
  const std::array<Id, 4> v = { mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1],
    mesh.EdgeVertices[f][0], mesh.EdgeVertices[f][1] };
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (v[i] != v[j] && contour.Preorder[v[i]] < contour.Preorder[v[j]] &&
        contour.Postorder[v[i]] > contour.Postorder[v[j]])
      {
        return true;
      }
    }
  }
  return false;
}

bool PaperPrePostOddCrossing(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f)
{
  // Labels 0, 0 for the ends of e and 1, 1 for the ends of f.
  const std::array<Id, 4> v = { mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1],
    mesh.EdgeVertices[f][0], mesh.EdgeVertices[f][1] };
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      if (v[i] == v[j])
      {
        return false;
      }
    }
  }
  std::array<int, 4> byPre = { 0, 1, 2, 3 };
  std::array<int, 4> byPost = byPre;
  std::sort(byPre.begin(), byPre.end(),
    [&](int i, int j) { return contour.Preorder[v[i]] < contour.Preorder[v[j]]; });
  std::sort(byPost.begin(), byPost.end(),
    [&](int i, int j) { return contour.Postorder[v[i]] < contour.Postorder[v[j]]; });
  for (int k = 0; k < 4; ++k)
  {
    if (byPre[k] != byPost[k])
    {
      return false; // "ancestor-descendant relationship ... may be perturbed" (Sec. 4.1)
    }
  }
  return byPre[0] / 2 != byPre[1] / 2 && byPre[1] / 2 != byPre[2] / 2 &&
    byPre[2] / 2 != byPre[3] / 2;
}

Cycle TreeCycle(const SurfaceMesh& mesh, const RootedTree& tree, Id e)
{
  const Id a = mesh.EdgeVertices[e][0];
  const Id b = mesh.EdgeVertices[e][1];
  // Climb both ends to their lowest common ancestor.
  std::vector<Id> upFromA{ a };
  std::vector<Id> upFromB{ b };
  Id x = a;
  Id y = b;
  while (x != y)
  {
    if (tree.Depth[x] >= tree.Depth[y])
    {
      x = tree.Parent[x];
      upFromA.push_back(x);
    }
    else
    {
      y = tree.Parent[y];
      upFromB.push_back(y);
    }
  }
  // The tree path from b to a: up from b to the LCA, then down to a.
  std::vector<Id> path = std::move(upFromB);
  upFromA.pop_back(); // the LCA, already the last vertex of the path
  path.insert(path.end(), upFromA.rbegin(), upFromA.rend());

  Cycle cycle;
  cycle.Component = mesh.VertexComponent[a];
  cycle.GeneratorEdge = e;
  cycle.Vertices.push_back(a);
  cycle.Edges.push_back(e);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    const Id u = path[i];
    const Id w = path[i + 1];
    cycle.Vertices.push_back(u);
    cycle.Edges.push_back(tree.Parent[u] == w ? tree.ParentEdge[u] : tree.ParentEdge[w]);
  }
  for (Id edge : cycle.Edges)
  {
    cycle.Length += mesh.EdgeLength(edge);
  }
  return cycle;
}

int TreeCycleOrientation(const SurfaceMesh& mesh, const RootedTree& tree, const Cycle& cycle)
{
  const Id g = cycle.GeneratorEdge;
  if (g == NoId || cycle.IsBoundaryLoop || tree.InTree[g] ||
    cycle.Edges.size() != cycle.Vertices.size())
  {
    return 0;
  }
  // Any closed walk made of g once and tree edges otherwise is homotopic to +-C_g,
  // since the tree part is a walk in a contractible graph between the ends of g.
  int orientation = 0;
  for (std::size_t i = 0; i < cycle.Edges.size(); ++i)
  {
    const Id e = cycle.Edges[i];
    if (tree.InTree[e])
    {
      continue;
    }
    if (e != g || orientation != 0)
    {
      return 0;
    }
    orientation = cycle.Vertices[i] == mesh.EdgeVertices[g][0] ? 1 : -1;
  }
  return orientation;
}

std::vector<int> ContourIntersectionMatrix(const SurfaceMesh& mesh, const RootedTree& tree,
  const TreeContour& contour, const std::vector<Cycle>& cycles)
{
  const std::size_t n = cycles.size();
  std::vector<int> orientation(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    orientation[i] = TreeCycleOrientation(mesh, tree, cycles[i]);
    if (orientation[i] == 0)
    {
      return {};
    }
  }
  std::vector<int> matrix(n * n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      const int value = orientation[i] * orientation[j] *
        ContourCrossing(mesh, contour, cycles[i].GeneratorEdge, cycles[j].GeneratorEdge);
      matrix[i * n + j] = value;
      matrix[j * n + i] = -value;
    }
  }
  return matrix;
}

} // namespace curvaturecycles
