// SPDX-License-Identifier: BSD-3-Clause
#include "Intersection.h"

#include <algorithm>
#include <array>

#include <cstdint>

namespace curvaturecycles
{

PushOffCochain LeftPushOff(const SurfaceMesh& mesh, const Cycle& a)
{
  // The pushed curve passes v on its left: it crosses the edges leaving v strictly
  // counter-clockwise after the outgoing edge and before the incoming one. On a large mesh
  // each rotation step is a chain of cache misses: Lanes vertices rotate in turn, so that
  // their misses overlap, and their crossings are appended in vertex order.
  constexpr Id Lanes = 8;
  PushOffCochain cochain;
  std::array<std::vector<Id>, Lanes> edges;
  const Id n = static_cast<Id>(a.Vertices.size());
  for (Id base = 0; base < n; base += Lanes)
  {
    const Id k = std::min(Lanes, n - base);
    std::array<Id, Lanes> h, back;
    Id live = 0;
    for (Id i = 0; i < k; ++i)
    {
      const Id v = a.Vertices[base + i];
      back[i] = mesh.HalfEdgeFrom(a.Edges[(base + i + n - 1) % n], v);
      h[i] = mesh.RotateCcw(mesh.HalfEdgeFrom(a.Edges[base + i], v));
      edges[i].clear();
      live += h[i] != back[i];
    }
    while (live > 0)
    {
      for (Id i = 0; i < k; ++i)
      {
        if (h[i] == back[i])
        {
          continue;
        }
        edges[i].push_back(mesh.HalfEdgeEdge[h[i]]);
        h[i] = mesh.RotateCcw(h[i]);
        live -= h[i] == back[i];
      }
    }
    for (Id i = 0; i < k; ++i)
    {
      const Id v = a.Vertices[base + i];
      for (Id e : edges[i])
      {
        cochain.Edges.push_back(e);
        cochain.Values.push_back(mesh.EdgeVertices[e][0] == v ? 1 : -1);
      }
    }
  }
  return cochain;
}

namespace
{

int Evaluate(const SurfaceMesh& mesh, const std::vector<int>& dense, const Cycle& b)
{
  int sum = 0;
  const Id n = static_cast<Id>(b.Vertices.size());
  for (Id i = 0; i < n; ++i)
  {
    const Id e = b.Edges[i];
    const int value = dense[e];
    if (value != 0)
    {
      sum += mesh.EdgeVertices[e][0] == b.Vertices[i] ? value : -value;
    }
  }
  return sum;
}

void Scatter(const PushOffCochain& c, std::vector<int>& dense, int sign)
{
  for (size_t k = 0; k < c.Edges.size(); ++k)
  {
    dense[c.Edges[k]] += sign * c.Values[k];
  }
}

} // namespace

int SignedIntersection(const SurfaceMesh& mesh, const Cycle& a, const Cycle& b)
{
  std::vector<int> dense(mesh.NumberOfEdges(), 0);
  Scatter(LeftPushOff(mesh, a), dense, 1);
  return Evaluate(mesh, dense, b);
}

std::vector<int> IntersectionMatrix(const SurfaceMesh& mesh, const std::vector<Cycle>& cycles)
{
  // I(A_i, B_j) = sum over B_j's steps of the push-off cochain of A_i on that edge, signed
  // by the step's direction. Evaluating every B_j against every cochain costs O(n^2 L) (20 s
  // at genus 1000); instead every step of every cycle is listed under its edge once, and
  // each cochain entry adds its value to exactly the cycles stepping on that edge: O(n L)
  // plus the steps shared with a push-off. Same sums, so the same matrix.
  const size_t n = cycles.size();
  std::vector<int> matrix(n * n, 0);
  const Id ne = mesh.NumberOfEdges();
  std::vector<Id> start(static_cast<size_t>(ne) + 1, 0);
  for (const Cycle& c : cycles)
  {
    for (Id e : c.Edges)
    {
      ++start[e + 1];
    }
  }
  for (Id e = 0; e < ne; ++e)
  {
    start[e + 1] += start[e];
  }
  struct Step
  {
    Id CycleIndex;
    int Sign; ///< +1 when the step runs from EdgeVertices[e][0] to [1]
  };
  std::vector<Step> steps(start[ne]);
  std::vector<Id> fill(start.begin(), start.end() - 1);
  for (size_t j = 0; j < n; ++j)
  {
    const Cycle& c = cycles[j];
    for (size_t k = 0; k < c.Edges.size(); ++k)
    {
      const Id e = c.Edges[k];
      steps[fill[e]++] = { static_cast<Id>(j), mesh.EdgeVertices[e][0] == c.Vertices[k] ? 1 : -1 };
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    const PushOffCochain c = LeftPushOff(mesh, cycles[i]);
    int* row = &matrix[i * n];
    for (size_t k = 0; k < c.Edges.size(); ++k)
    {
      const Id e = c.Edges[k];
      for (Id s = start[e]; s < start[e + 1]; ++s)
      {
        row[steps[s].CycleIndex] += c.Values[k] * steps[s].Sign;
      }
    }
    for (size_t j = 0; j < n; ++j)
    {
      if (j == i || cycles[j].Component != cycles[i].Component)
      {
        row[j] = 0;
      }
    }
  }
  return matrix;
}

int RankMod2(const std::vector<int>& matrix, int n)
{
  const int words = (n + 63) / 64;
  std::vector<std::uint64_t> rows(static_cast<size_t>(n) * words, 0);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      if (matrix[static_cast<size_t>(i) * n + j] % 2 != 0)
      {
        rows[static_cast<size_t>(i) * words + j / 64] |= std::uint64_t(1) << (j % 64);
      }
    }
  }
  int rank = 0;
  for (int col = 0; col < n && rank < n; ++col)
  {
    const int w = col / 64;
    const std::uint64_t bit = std::uint64_t(1) << (col % 64);
    int pivot = -1;
    for (int r = rank; r < n && pivot < 0; ++r)
    {
      pivot = (rows[static_cast<size_t>(r) * words + w] & bit) ? r : -1;
    }
    if (pivot < 0)
    {
      continue;
    }
    for (int k = 0; k < words; ++k)
    {
      std::swap(
        rows[static_cast<size_t>(pivot) * words + k], rows[static_cast<size_t>(rank) * words + k]);
    }
    for (int r = 0; r < n; ++r)
    {
      if (r != rank && (rows[static_cast<size_t>(r) * words + w] & bit))
      {
        for (int k = 0; k < words; ++k)
        {
          rows[static_cast<size_t>(r) * words + k] ^= rows[static_cast<size_t>(rank) * words + k];
        }
      }
    }
    ++rank;
  }
  return rank;
}

} // namespace curvaturecycles
