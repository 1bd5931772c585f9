// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RadixSort.h
 * @brief Stable O(n) sort of ids by a double key, for the Kruskal passes (Sec. 3.2, 3.4).
 *
 * The spanning tree and the matroid selection both sort every edge by a double (weight,
 * cycle length) with ties broken by edge id. A comparison sort through an index array
 * misses the cache on every comparison; an LSD radix sort on (order-preserving 64-bit key,
 * id) pairs streams through memory and skips the digit positions all keys share, which is
 * most of the exponent bits. Stable, so ids given in ascending order stay ascending among
 * equal keys: the same total order (key, id) as the comparison sorts it replaces.
 */
#ifndef curvaturecycles_RadixSort_h
#define curvaturecycles_RadixSort_h

#include "CoreTypes.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace curvaturecycles
{

/** An id and the key it is sorted by. */
struct KeyedId
{
  std::uint64_t Key;
  Id Value;
};

/** Unsigned key with a < b iff OrderedKey(a) < OrderedKey(b) for non-NaN doubles; -0 and
 * +0 get the same key (they compare equal), NaN sorts after +infinity. */
inline std::uint64_t OrderedKey(double x)
{
  if (std::isnan(x))
  {
    return ~std::uint64_t(0);
  }
  if (x == 0.0)
  {
    x = 0.0; // -0 == +0
  }
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return (u >> 63) ? ~u : (u | (std::uint64_t(1) << 63));
}

/** Stable LSD radix sort by Key: 6 passes of 11 bits, passes whose digit is the same in
 * every key skipped. */
inline void RadixSortByKey(std::vector<KeyedId>& items)
{
  constexpr int Bits = 11, Passes = 6;
  constexpr std::uint64_t Mask = (std::uint64_t(1) << Bits) - 1;
  const size_t n = items.size();
  if (n < 2)
  {
    return;
  }
  std::vector<std::array<size_t, Mask + 1>> count(Passes);
  for (auto& c : count)
  {
    c.fill(0);
  }
  for (const KeyedId& item : items)
  {
    for (int b = 0; b < Passes; ++b)
    {
      ++count[b][(item.Key >> (Bits * b)) & Mask];
    }
  }
  std::vector<KeyedId> buffer(n);
  for (int b = 0; b < Passes; ++b)
  {
    auto& c = count[b];
    if (c[(items[0].Key >> (Bits * b)) & Mask] == n)
    {
      continue; // every key has the same digit here
    }
    size_t sum = 0;
    for (size_t& x : c)
    {
      const size_t k = x;
      x = sum;
      sum += k;
    }
    for (const KeyedId& item : items)
    {
      buffer[c[(item.Key >> (Bits * b)) & Mask]++] = item;
    }
    items.swap(buffer);
  }
}

} // namespace curvaturecycles

#endif
