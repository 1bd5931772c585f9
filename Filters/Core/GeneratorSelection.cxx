// SPDX-License-Identifier: BSD-3-Clause
#include "GeneratorSelection.h"

#include "DisjointSets.h"

#include "RadixSort.h"

#include <algorithm>
#include <numeric>

namespace curvaturecycles
{

namespace
{

/** Strict total order on edges: shorter cycle first, then lower edge id. */
struct ShorterCycle
{
  const std::vector<double>& Length;
  bool operator()(Id a, Id b) const
  {
    return this->Length[a] < this->Length[b] || (this->Length[a] == this->Length[b] && a < b);
  }
};

std::vector<Id> PresentEdges(const Multigraph& g)
{
  std::vector<Id> edges;
  for (Id e = 0; e < static_cast<Id>(g.Ends.size()); ++e)
  {
    if (g.Ends[e][0] != NoId)
    {
      edges.push_back(e);
    }
  }
  return edges;
}

} // namespace

std::vector<Id> SelectGeneratorsByRepeatedBridges(
  const Multigraph& cograph, const std::vector<double>& length)
{
  std::vector<unsigned char> active(cograph.Ends.size(), 0);
  const std::vector<Id> present = PresentEdges(cograph);
  for (Id e : present)
  {
    active[e] = 1;
  }
  const ShorterCycle shorter{ length };
  std::vector<Id> chosen;
  for (;;)
  {
    // Sec. 3.4: candidates are the non-bridges of what is left of the cograph.
    const std::vector<unsigned char> bridge = FindBridges(cograph, active);
    Id best = NoId;
    for (Id e : present)
    {
      if (active[e] && !bridge[e] && (best == NoId || shorter(e, best)))
      {
        best = e;
      }
    }
    if (best == NoId)
    {
      break;
    }
    active[best] = 0;
    chosen.push_back(best);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<Id> SelectGeneratorsByMatroid(
  const Multigraph& cograph, const std::vector<double>& length)
{
  // Longest first, ties by higher id: the reverse of the (length, id) order, which a stable
  // radix sort of the ids listed ascending gives (RadixSort.h).
  std::vector<KeyedId> edges;
  for (Id e : PresentEdges(cograph))
  {
    edges.push_back({ OrderedKey(length[e]), e });
  }
  RadixSortByKey(edges);
  DisjointSets forest(cograph.NumberOfNodes);
  std::vector<Id> chosen;
  for (auto it = edges.rbegin(); it != edges.rend(); ++it)
  {
    const Id e = it->Value;
    if (!forest.Union(cograph.Ends[e][0], cograph.Ends[e][1]))
    {
      chosen.push_back(e); // closes a cycle of longer edges: a generator
    }
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

} // namespace curvaturecycles
