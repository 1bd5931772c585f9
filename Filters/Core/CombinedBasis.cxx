// SPDX-License-Identifier: BSD-3-Clause
#include "CombinedBasis.h"

#include "Alignment.h"
#include "CycleTightening.h"
#include "HomologyAnnotation.h"
#include "SigmaSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace curvaturecycles
{
namespace
{

/** Random directions' mean nearer angle: what a cycle that sees no anisotropy scores. */
constexpr double RandomRouteAngle = 22.5;

/** A candidate of the pool with what the score and the guard need. */
struct PoolItem
{
  ScoredCandidate Key;
  Id Component = NoId;
  Cycle Walk;
  double Route = 0.0; ///< degrees, NaN when the walk sees no anisotropy
  double RouteWeight = 0.0;
};

/** Progress of one of the two shortest bases, as a share of the whole. */
struct ProgressShare
{
  bool (*Progress)(void*, double);
  void* Data;
  double Begin, Span;
  static bool Call(void* self, double t)
  {
    const ProgressShare* s = static_cast<const ProgressShare*>(self);
    return s->Progress(s->Data, s->Begin + s->Span * t);
  }
};

ShortestBasisResult BasisWithShare(const SurfaceMesh& mesh, const std::vector<double>& weights,
  const ShortestBasisOptions& options, bool (*progress)(void*, double), void* data, double begin)
{
  if (progress == nullptr)
  {
    return ComputeShortestBasis(mesh, weights, options);
  }
  ProgressShare share{ progress, data, begin, 0.4 };
  return ComputeShortestBasis(mesh, weights, options, &ProgressShare::Call, &share);
}

void Measure(const SurfaceMesh& mesh, const CurvatureField& frame, PoolItem& item)
{
  const CycleAlignment a = MeasureAlignment(mesh.Points, frame, { item.Walk.Vertices });
  item.Route = a.Route.Weight > 0.0 ? a.Route.Angle : std::numeric_limits<double>::quiet_NaN();
  item.RouteWeight = a.Route.Weight;
}

double ScoreOf(double length, double route, double angleWeight)
{
  const double angle = std::isfinite(route) ? route : RandomRouteAngle;
  return length * (1.0 + angleWeight * angle / RandomRouteAngle);
}

/** Route angle (degrees, NaN when no weight) and Euclidean length of a set of walks. */
void SetMeasures(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<const Cycle*>& set, double& route, double& length)
{
  std::vector<std::vector<Id>> walks;
  length = 0.0;
  for (const Cycle* c : set)
  {
    walks.push_back(c->Vertices);
    length += WalkLength(mesh, *c);
  }
  const CycleAlignment a = MeasureAlignment(mesh.Points, frame, walks);
  route = a.Route.Weight > 0.0 ? a.Route.Angle : std::numeric_limits<double>::quiet_NaN();
}

/** RootsPerCycle vertices of each cycle of `basis` in component c, evenly spaced. */
void AddRoots(const ShortestBasisResult& basis, Id c, int perCycle, std::vector<Id>& roots)
{
  for (const Cycle& cy : basis.Cycles)
  {
    if (cy.Component != c || cy.Vertices.empty())
    {
      continue;
    }
    const size_t n = cy.Vertices.size();
    const size_t k = std::min(n, static_cast<size_t>(std::max(1, perCycle)));
    for (size_t i = 0; i < k; ++i)
    {
      roots.push_back(cy.Vertices[(i * n) / k]);
    }
  }
}

double LongestIn(const ShortestBasisResult& basis, Id c)
{
  double longest = 0.0;
  for (size_t i = 0; i < basis.Cycles.size(); ++i)
  {
    if (basis.Cycles[i].Component == c)
    {
      longest = std::max(longest, basis.WeightedLength[i]);
    }
  }
  return longest;
}

/** The pool of one search metric: the basis's own cycles and the roots' sigma(x, e). */
void AddPool(const SurfaceMesh& mesh, const CurvatureField& frame, const HomologyAnnotation& ann,
  const SigmaSearch& search, const ShortestBasisResult& basis, int source, Id c,
  const std::vector<Id>& roots, const std::vector<double>& caps, const ParallelFor& pfor,
  double angleWeight, std::vector<PoolItem>& pool, std::vector<std::vector<Word>>& classes)
{
  const size_t first = pool.size();
  for (size_t i = 0; i < basis.Cycles.size(); ++i)
  {
    if (basis.Cycles[i].Component != c)
    {
      continue;
    }
    PoolItem item;
    item.Walk = basis.Cycles[i];
    item.Component = item.Walk.Component;
    item.Key = { 0.0, source, basis.Roots[i], item.Walk.GeneratorEdge };
    classes.push_back(WalkClass(mesh, ann, item.Walk));
    pool.push_back(std::move(item));
  }
  std::vector<std::vector<SigmaFound>> found = search.FromRoots(roots, caps, true, true, pfor);
  for (std::vector<SigmaFound>& perRoot : found)
  {
    for (SigmaFound& f : perRoot)
    {
      PoolItem item;
      item.Walk = std::move(f.Walk);
      item.Component = item.Walk.Component;
      item.Key = { 0.0, source, f.Candidate.Root, f.Candidate.Edge };
      classes.push_back(std::move(f.Class));
      pool.push_back(std::move(item));
    }
  }
  for (size_t i = first; i < pool.size(); ++i)
  {
    Measure(mesh, frame, pool[i]);
    pool[i].Key.Score = ScoreOf(WalkLength(mesh, pool[i].Walk), pool[i].Route, angleWeight);
  }
}

/** What a pool item adds to a set's route angle (Sum / Weight, degrees) and length. */
struct SetTerms
{
  double Sum = 0.0;
  double Weight = 0.0;
  double Length = 0.0;
};

/**
 * Basis exchange toward the least route angle of the whole set: from the basis `set`
 * (indices of terms; classes: ClassWords(bits) words per index), the swap of one kept
 * cycle for a candidate that keeps the set a basis (the candidate is not in the span of
 * the others) and its length at most maxLength, and lowers the set's route angle most
 * (ties: first position, then lowest index); repeated until no swap lowers it by more
 * than 1e-9 degrees or maxSwaps were made. Returns the number of swaps made.
 */
int ExchangeForRoute(const std::vector<SetTerms>& terms, const std::vector<Word>& classes, int bits,
  double maxLength, int maxSwaps, std::vector<size_t>& set)
{
  const size_t words = static_cast<size_t>(ClassWords(bits));
  int swaps = 0;
  std::vector<unsigned char> inSet(terms.size(), 0);
  for (size_t i : set)
  {
    inSet[i] = 1;
  }
  while (swaps < maxSwaps)
  {
    double sum = 0.0, weight = 0.0, length = 0.0;
    for (size_t i : set)
    {
      sum += terms[i].Sum;
      weight += terms[i].Weight;
      length += terms[i].Length;
    }
    double best = (weight > 0.0 ? sum / weight : std::numeric_limits<double>::infinity()) - 1e-9;
    size_t bestPos = set.size(), bestItem = 0;
    for (size_t p = 0; p < set.size(); ++p)
    {
      ClassElimination others(bits);
      for (size_t q = 0; q < set.size(); ++q)
      {
        if (q != p)
        {
          others.Insert(classes.data() + set[q] * words);
        }
      }
      const SetTerms& out = terms[set[p]];
      for (size_t j = 0; j < terms.size(); ++j)
      {
        const double w = weight - out.Weight + terms[j].Weight;
        if (inSet[j] || w <= 0.0 || length - out.Length + terms[j].Length > maxLength ||
          !((sum - out.Sum + terms[j].Sum) / w < best) || others.InSpan(classes.data() + j * words))
        {
          continue;
        }
        best = (sum - out.Sum + terms[j].Sum) / w;
        bestPos = p;
        bestItem = j;
      }
    }
    if (bestPos == set.size())
    {
      break;
    }
    inSet[set[bestPos]] = 0;
    inSet[bestItem] = 1;
    set[bestPos] = bestItem;
    ++swaps;
  }
  return swaps;
}

/** Least sum of keys over the bases of the items (the matroid greedy, ties by index). */
double LeastBasisKey(const std::vector<double>& keys, const std::vector<Word>& classes, int bits,
  std::vector<size_t>& order)
{
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(),
    [&](size_t x, size_t y) { return keys[x] != keys[y] ? keys[x] < keys[y] : x < y; });
  const size_t words = static_cast<size_t>(ClassWords(bits));
  ClassElimination elimination(bits);
  double total = 0.0;
  for (size_t i : order)
  {
    if (elimination.Rank() >= bits)
    {
      break;
    }
    if (elimination.Insert(classes.data() + i * words))
    {
      total += keys[i];
    }
  }
  return total;
}

/**
 * Whether every basis of the items within maxLength has Sum / Weight >= lambda: true when
 * some mu >= 0 gives min over bases of Sum(S - lambda W + mu L) >= mu maxLength (for a basis
 * within the bound, Sum(S - lambda W) is at least that minimum minus mu maxLength). The
 * left side minus the right is concave in mu: searched from 0 by doubling, then by golden
 * section.
 */
bool RouteAtLeast(const std::vector<SetTerms>& terms, const std::vector<Word>& classes, int bits,
  double maxLength, double lambda)
{
  std::vector<double> keys(terms.size());
  std::vector<size_t> order(terms.size());
  double scale = 0.0, longest = 0.0;
  for (const SetTerms& t : terms)
  {
    scale = std::max(scale, std::abs(t.Sum - lambda * t.Weight));
    longest = std::max(longest, t.Length);
  }
  auto gap = [&](double mu)
  {
    for (size_t i = 0; i < terms.size(); ++i)
    {
      keys[i] = terms[i].Sum - lambda * terms[i].Weight + mu * terms[i].Length;
    }
    return LeastBasisKey(keys, classes, bits, order) - mu * maxLength;
  };
  double a = 0.0, ga = gap(0.0);
  if (ga >= 0.0)
  {
    return true;
  }
  // Doubling until the gap drops: the maximum lies in [a / 2, b].
  double step = longest > 0.0 ? scale / longest * 1e-3 : 1.0, b = step, gb = gap(b);
  for (int k = 0; k < 60 && gb > ga; ++k)
  {
    if (gb >= 0.0)
    {
      return true;
    }
    a = b;
    ga = gb;
    b *= 2.0;
    gb = gap(b);
  }
  double lo = a / 2.0, hi = b;
  for (int k = 0; k < 60; ++k)
  {
    const double m1 = lo + (hi - lo) * 0.381966, m2 = hi - (hi - lo) * 0.381966;
    const double g1 = gap(m1), g2 = gap(m2);
    if (std::max(g1, g2) >= 0.0)
    {
      return true;
    }
    (g1 < g2 ? lo : hi) = g1 < g2 ? m1 : m2;
  }
  return false;
}

/** The largest lambda RouteAtLeast proves, by bisection on [0, upper] (degrees). */
double RouteLowerBound(const std::vector<SetTerms>& terms, const std::vector<Word>& classes,
  int bits, double maxLength, double upper)
{
  double lo = 0.0, hi = upper;
  for (int k = 0; k < 30 && hi - lo > 1e-4; ++k)
  {
    const double mid = 0.5 * (lo + hi);
    (RouteAtLeast(terms, classes, bits, maxLength, mid) ? lo : hi) = mid;
  }
  return lo;
}

} // namespace

std::vector<size_t> SelectIndependent(
  const std::vector<ScoredCandidate>& items, const std::vector<Word>& classes, int bits)
{
  std::vector<size_t> order(items.size());
  std::iota(order.begin(), order.end(), size_t(0));
  auto less = [&](size_t x, size_t y)
  {
    const ScoredCandidate &a = items[x], &b = items[y];
    if (a.Score != b.Score)
    {
      return a.Score < b.Score;
    }
    if (a.Source != b.Source)
    {
      return a.Source < b.Source;
    }
    if (a.Root != b.Root)
    {
      return a.Root < b.Root;
    }
    return a.Edge != b.Edge ? a.Edge < b.Edge : x < y;
  };
  std::sort(order.begin(), order.end(), less);
  const size_t words = static_cast<size_t>(ClassWords(bits));
  ClassElimination elimination(bits);
  std::vector<size_t> kept;
  for (size_t i : order)
  {
    if (elimination.Rank() >= bits)
    {
      break;
    }
    if (elimination.Insert(classes.data() + i * words))
    {
      kept.push_back(i);
    }
  }
  return kept;
}

namespace
{

/** The frame covers the mesh's points; else the error to report. */
std::string CheckFrame(const SurfaceMesh& mesh, const CurvatureField& frame)
{
  if (frame.MinDirection.size() != mesh.Points.size() ||
    frame.MaxDirection.size() != mesh.Points.size() ||
    frame.MinCurvature.size() != static_cast<size_t>(mesh.NumberOfPoints) ||
    frame.MaxCurvature.size() != static_cast<size_t>(mesh.NumberOfPoints))
  {
    return "the curvature frame does not cover the mesh's points (" +
      std::to_string(frame.MinCurvature.size()) + " of " + std::to_string(mesh.NumberOfPoints) +
      ")";
  }
  return std::string();
}

/** Copies a basis' failure into out; true when there was one. */
bool Failed(const ShortestBasisResult& basis, CombinedBasisResult& out)
{
  if (basis.Error.empty() && !basis.Aborted)
  {
    return false;
  }
  out.Error = basis.Error;
  out.BadEdge = basis.BadEdge;
  out.Aborted = basis.Aborted;
  return true;
}

/** The two frames of a run: the field the candidates come from, and the one they are
 * scored against (the same field, except for the benchmark's floor). */
struct Frames
{
  const CurvatureField& Field;
  const CurvatureField& Scoring;
};

CombinedBasisResult Combine(const SurfaceMesh& mesh, const Frames& frames,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult& euclid, const ShortestBasisResult& curved,
  bool (*progress)(void*, double), void* progressData);

/** Both bases, then Combine; the frames are checked first. */
CombinedBasisResult CombineWithBases(const SurfaceMesh& mesh, const Frames& frames,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult* given, bool (*progress)(void*, double), void* progressData)
{
  CombinedBasisResult out;
  out.Error = CheckFrame(mesh, frames.Field);
  if (out.Error.empty())
  {
    out.Error = CheckFrame(mesh, frames.Scoring);
  }
  if (!out.Error.empty() || (given != nullptr && Failed(*given, out)))
  {
    return out;
  }
  const ShortestBasisResult euclid =
    BasisWithShare(mesh, {}, options.Shortest, progress, progressData, 0.0);
  if (Failed(euclid, out))
  {
    return out;
  }
  if (given != nullptr)
  {
    return Combine(mesh, frames, curvatureWeights, options, euclid, *given, progress, progressData);
  }
  const ShortestBasisResult curved =
    BasisWithShare(mesh, curvatureWeights, options.Shortest, progress, progressData, 0.4);
  if (Failed(curved, out))
  {
    return out;
  }
  return Combine(mesh, frames, curvatureWeights, options, euclid, curved, progress, progressData);
}

} // namespace

CombinedBasisResult ComputeCombinedBasis(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  bool (*progress)(void*, double), void* progressData)
{
  return CombineWithBases(
    mesh, { frame, frame }, curvatureWeights, options, nullptr, progress, progressData);
}

CombinedBasisResult ComputeCombinedBasis(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult& curved, bool (*progress)(void*, double), void* progressData)
{
  return CombineWithBases(
    mesh, { frame, frame }, curvatureWeights, options, &curved, progress, progressData);
}

CombinedBasisResult ComputeCombinedBasisScored(const SurfaceMesh& mesh, const CurvatureField& field,
  const CurvatureField& scoring, const std::vector<double>& curvatureWeights,
  const CombinedBasisOptions& options, const ShortestBasisResult* curved)
{
  return CombineWithBases(
    mesh, { field, scoring }, curvatureWeights, options, curved, nullptr, nullptr);
}

namespace
{

/**
 * The exchange after the guard (CombinedBasisOptions::Exchange, when `exchange`): `chosen`
 * (pool indices, a basis) moves toward the least route angle within maxLength; with
 * `bound`, report.RouteLowerBound is set from the set returned; when a swap was made the
 * set is sorted in the greedy's order and report's Choice, Route[0], Length[0],
 * FromCurvature and Exchanges describe it.
 */
void ImproveByExchange(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<PoolItem>& pool, const std::vector<std::vector<Word>>& classes, int bits,
  double maxLength, bool exchange, bool bound, std::vector<size_t>& chosen,
  CombinedBasisComponent& report)
{
  std::vector<SetTerms> terms(pool.size());
  std::vector<Word> packed;
  for (size_t i = 0; i < pool.size(); ++i)
  {
    terms[i].Weight = pool[i].RouteWeight > 0.0 ? pool[i].RouteWeight : 0.0;
    terms[i].Sum = terms[i].Weight > 0.0 ? pool[i].Route * pool[i].RouteWeight : 0.0;
    terms[i].Length = WalkLength(mesh, pool[i].Walk);
    packed.insert(packed.end(), classes[i].begin(), classes[i].end());
  }
  const int swaps =
    exchange ? ExchangeForRoute(terms, packed, bits, maxLength, 16 * bits, chosen) : 0;
  if (bound)
  {
    double sum = 0.0, weight = 0.0;
    for (size_t i : chosen)
    {
      sum += terms[i].Sum;
      weight += terms[i].Weight;
    }
    report.RouteLowerBound = weight > 0.0
      ? RouteLowerBound(terms, packed, bits, maxLength, sum / weight)
      : std::numeric_limits<double>::quiet_NaN();
  }
  if (swaps == 0)
  {
    return;
  }
  std::vector<ScoredCandidate> keys;
  for (size_t i : chosen)
  {
    keys.push_back(pool[i].Key);
  }
  std::vector<size_t> order(chosen.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(),
    [&](size_t x, size_t y)
    {
      const ScoredCandidate &a = keys[x], &b = keys[y];
      if (a.Score != b.Score)
      {
        return a.Score < b.Score;
      }
      if (a.Source != b.Source)
      {
        return a.Source < b.Source;
      }
      return a.Root != b.Root ? a.Root < b.Root : chosen[x] < chosen[y];
    });
  std::vector<size_t> sorted;
  std::vector<const Cycle*> walks;
  report.FromCurvature = 0;
  for (size_t k : order)
  {
    sorted.push_back(chosen[k]);
    walks.push_back(&pool[chosen[k]].Walk);
    report.FromCurvature += pool[chosen[k]].Key.Source != 0 ? 1 : 0;
  }
  chosen = sorted;
  report.Choice = CombinedChoice::Combined;
  report.Exchanges = swaps;
  SetMeasures(mesh, frame, walks, report.Route[0], report.Length[0]);
}

/** Pool sources: the Euclidean and the run's curvature-aware metric, then the optional
 * line metrics (CombinedBasisOptions::LinePools). */
constexpr int CurvatureSource = 1;

/** What the pools of every component share: per source its metric, basis and search. */
struct PoolSetup
{
  HomologyAnnotation Annotation;              ///< of the Euclidean basis' own tree and generators
  std::vector<BasisMetric> Metrics;           ///< by source
  std::vector<ShortestBasisResult> LineBases; ///< with LinePools: min, max
  std::vector<const ShortestBasisResult*> Bases;      ///< by source
  std::vector<std::unique_ptr<SigmaSearch>> Searches; ///< by source
};

/** The metrics, bases, annotation and searches of the pools; an error, or empty. */
std::string SetUpPools(const SurfaceMesh& mesh, const CurvatureField& field,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult& euclid, const ShortestBasisResult& curved, PoolSetup& s)
{
  const double epsilon = options.Shortest.WeightEpsilon;
  s.Metrics.push_back(ComputeBasisMetric(mesh, {}, epsilon));
  s.Metrics.push_back(ComputeBasisMetric(mesh, curvatureWeights, epsilon));
  s.Bases = { &euclid, &curved };
  if (options.LinePools)
  {
    s.LineBases.reserve(2);
    for (const bool maxLine : { false, true })
    {
      std::vector<double> w(mesh.NumberOfEdges());
      for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
      {
        w[e] = LineEdgeWeight(
          mesh.Points, field, mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1], maxLine);
      }
      s.Metrics.push_back(ComputeBasisMetric(mesh, w, epsilon));
      s.LineBases.push_back(ComputeShortestBasis(mesh, w, options.Shortest));
      if (!s.LineBases.back().Error.empty())
      {
        return s.LineBases.back().Error;
      }
    }
    s.Bases.push_back(&s.LineBases[0]);
    s.Bases.push_back(&s.LineBases[1]);
  }
  // The annotation of the Euclidean basis' own seed (its tree and generators, what
  // BuildShortestBasisSeed(mesh, s.Metrics[0].Cost) gives), not a second seed.
  s.Annotation = BuildHomologyAnnotation(mesh, euclid.Tree, euclid.Generators);
  if (!s.Annotation.Error.empty())
  {
    return s.Annotation.Error;
  }
  for (const BasisMetric& m : s.Metrics)
  {
    s.Searches.push_back(
      std::make_unique<SigmaSearch>(mesh, m.Cost, s.Annotation, options.Shortest.For));
  }
  return std::string();
}

/** The pool of one component: candidates, their classes, and where each source's own
 * basis cycles start (they come first in the source's part, in the basis' order). */
struct ComponentPool
{
  std::vector<PoolItem> Items;
  std::vector<std::vector<Word>> Classes;
  std::vector<size_t> BasisFirst; ///< by source
};

/** The roots of component c: perCycle vertices of every cycle of the Euclidean and the
 * curvature basis, sorted, without repeats (the line bases' cycles as roots too: tuning
 * mean 0.65 against 0.67 for twice the searches; a net of the component as roots besides:
 * no gain). */
std::vector<Id> PoolRoots(const PoolSetup& s, int perCycle, Id c)
{
  std::vector<Id> roots;
  AddRoots(*s.Bases[0], c, perCycle, roots);
  AddRoots(*s.Bases[CurvatureSource], c, perCycle, roots);
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

ComponentPool BuildPool(const SurfaceMesh& mesh, const CurvatureField& scoring, const PoolSetup& s,
  const CombinedBasisOptions& options, Id c)
{
  const std::vector<Id> roots[2] = { PoolRoots(s, options.RootsPerCycle, c),
    PoolRoots(s, options.LineRootsPerCycle, c) };
  const double ratio = std::max(1.0, options.MaxLengthRatio);
  ComponentPool pool;
  for (size_t src = 0; src < s.Searches.size(); ++src)
  {
    const std::vector<Id>& from = roots[src > CurvatureSource ? 1 : 0];
    pool.BasisFirst.push_back(pool.Items.size());
    AddPool(mesh, scoring, s.Annotation, *s.Searches[src], *s.Bases[src], static_cast<int>(src), c,
      from, std::vector<double>(from.size(), ratio * LongestIn(*s.Bases[src], c)),
      options.Shortest.For, options.AngleWeight, pool.Items, pool.Classes);
  }
  return pool;
}

/**
 * The greedy and the guard on a component's pool: report's sets (greedy, curvature basis,
 * Euclidean basis) measured in the scoring frame, the one of least route angle within
 * ratio x the Euclidean length chosen (the Euclidean basis always qualifies, ties go to
 * it, then to the greedy's set); returns the set as pool indices.
 */
std::vector<size_t> SelectAndGuard(const SurfaceMesh& mesh, const CurvatureField& scoring,
  const PoolSetup& s, const ComponentPool& pool, Id c, int bits, double ratio,
  CombinedBasisComponent& report)
{
  std::vector<ScoredCandidate> keys;
  std::vector<Word> packed;
  for (size_t i = 0; i < pool.Items.size(); ++i)
  {
    keys.push_back(pool.Items[i].Key);
    packed.insert(packed.end(), pool.Classes[i].begin(), pool.Classes[i].end());
  }
  std::vector<size_t> candidates[3];
  candidates[0] = SelectIndependent(keys, packed, bits);
  report.Candidates = static_cast<Id>(keys.size());
  for (int set : { 1, 2 })
  {
    const int src = set == 1 ? CurvatureSource : 0;
    const ShortestBasisResult& basis = *s.Bases[src];
    size_t k = pool.BasisFirst[src];
    for (const Cycle& cy : basis.Cycles)
    {
      if (cy.Component == c)
      {
        candidates[set].push_back(k++);
      }
    }
  }
  for (int set = 0; set < 3; ++set)
  {
    std::vector<const Cycle*> walks;
    for (size_t i : candidates[set])
    {
      walks.push_back(&pool.Items[i].Walk);
    }
    SetMeasures(mesh, scoring, walks, report.Route[set], report.Length[set]);
  }
  for (size_t i : candidates[0])
  {
    report.FromCurvature += pool.Items[i].Key.Source != 0 ? 1 : 0;
  }
  int best = 2;
  for (int set : { 0, 1 })
  {
    const bool complete = static_cast<int>(candidates[set].size()) == bits;
    const bool shortEnough = report.Length[set] <= ratio * report.Length[2];
    const bool better = std::isfinite(report.Route[set]) &&
      (!std::isfinite(report.Route[best]) || report.Route[set] < report.Route[best]);
    if (complete && shortEnough && better)
    {
      best = set;
    }
  }
  report.Choice = static_cast<CombinedChoice>(best);
  return candidates[best];
}

/** Appends the chosen pool items to out. */
void Emit(const ComponentPool& pool, const std::vector<size_t>& chosen, CombinedBasisResult& out)
{
  for (size_t i : chosen)
  {
    const PoolItem& item = pool.Items[i];
    out.Cycles.push_back(item.Walk);
    out.Source.push_back(item.Key.Source);
    out.Score.push_back(item.Key.Score);
    out.RouteAngle.push_back(item.Route);
  }
}

/** The pools, the greedy and the guard on both finished shortest bases. */
CombinedBasisResult Combine(const SurfaceMesh& mesh, const Frames& frames,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult& euclid, const ShortestBasisResult& curved,
  bool (*progress)(void*, double), void* progressData)
{
  CombinedBasisResult out;
  out.Messages = euclid.Messages;
  out.BasisOptimal = euclid.BasisOptimal && curved.BasisOptimal;
  out.BasisBound = std::max(euclid.BasisBound, curved.BasisBound);
  PoolSetup s;
  out.Error = SetUpPools(mesh, frames.Field, curvatureWeights, options, euclid, curved, s);
  if (!out.Error.empty())
  {
    return out;
  }
  const double ratio = std::max(1.0, options.MaxLengthRatio);
  for (const ShortestBasisComponent& sc : euclid.Components)
  {
    const Id c = sc.Component;
    const int bits = s.Annotation.Generators[c];
    if (bits == 0)
    {
      continue;
    }
    const ComponentPool pool = BuildPool(mesh, frames.Scoring, s, options, c);
    CombinedBasisComponent report;
    report.Component = c;
    std::vector<size_t> chosen =
      SelectAndGuard(mesh, frames.Scoring, s, pool, c, bits, ratio, report);
    if ((options.Exchange || options.RouteBound) && bits <= 64)
    {
      ImproveByExchange(mesh, frames.Scoring, pool.Items, pool.Classes, bits,
        ratio * report.Length[2], options.Exchange, options.RouteBound, chosen, report);
    }
    Emit(pool, chosen, out);
    out.Components.push_back(report);
    if (progress != nullptr &&
      !progress(progressData, 0.8 + 0.2 * (c + 1) / mesh.Components.size()))
    {
      out = CombinedBasisResult();
      out.Aborted = true;
      return out;
    }
  }
  for (const Cycle& cy : out.Cycles)
  {
    out.WeightedLength.push_back(s.Searches[CurvatureSource]->WalkCost(cy));
  }
  return out;
}

} // namespace

} // namespace curvaturecycles
