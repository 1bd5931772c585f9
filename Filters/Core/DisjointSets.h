// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DisjointSets.h
 * @brief Union-find on integer ids, shared by the units that grow forests (components,
 * Kruskal's minimum spanning tree, the matroid selection, fans of corners).
 *
 * Path halving; the smaller root wins a union, so results never depend on the order of
 * calls beyond the order of the unions themselves (determinism, DESIGN.md).
 */
#ifndef curvaturecycles_DisjointSets_h
#define curvaturecycles_DisjointSets_h

#include "CoreTypes.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace curvaturecycles
{

class DisjointSets
{
public:
  explicit DisjointSets(Id n)
    : Parent(static_cast<size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  Id Find(Id x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  /** Joins the sets of a and b; false if they were one set already. */
  bool Union(Id a, Id b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<Id> Parent;
};

} // namespace curvaturecycles

#endif
