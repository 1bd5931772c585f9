// SPDX-License-Identifier: BSD-3-Clause
#include "HandleTunnel.h"

#include "BitMatrix.h"
#include "Intersection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace curvaturecycles
{

namespace
{

/** L - L^T = SeifertSign * o * I, o = +1 when the faces point out of the bounded side: L
 * depends on the sides in space only, I on the face orientation (Intersection.h's push-off
 * to the left). Fixed by TestHandleTunnel on tori, reversed tori, plates and a trefoil. */
constexpr int SeifertSign = -1;

using Vector = std::vector<std::int64_t>;

/** One entry of a push-off cochain: cycle's push-off crosses edge with this value. */
struct CochainEntry
{
  Id Edge, Cycle;
  int Value;
};

/** Entries in cycle order sorted by (edge, cycle, value): stably by edge, least significant
 * 11 bits first (a few passes over the few entries, none over all edges), then the few
 * entries of one cycle on one edge by value. */
void SortCochainEntries(std::vector<CochainEntry>& entries, Id edges)
{
  std::vector<CochainEntry> sorted(entries.size());
  for (int shift = 0; shift < 31 && ((edges - 1) >> shift) > 0; shift += 11)
  {
    std::array<size_t, 2049> start{};
    for (const CochainEntry& x : entries)
    {
      ++start[((x.Edge >> shift) & 2047) + 1];
    }
    for (size_t d = 1; d < start.size(); ++d)
    {
      start[d] += start[d - 1];
    }
    for (const CochainEntry& x : entries)
    {
      sorted[start[(x.Edge >> shift) & 2047]++] = x;
    }
    entries.swap(sorted);
  }
  for (size_t k = 1; k < entries.size(); ++k)
  {
    for (size_t to = k; to > 0 && entries[to - 1].Edge == entries[to].Edge &&
         entries[to - 1].Cycle == entries[to].Cycle && entries[to - 1].Value > entries[to].Value;
         --to)
    {
      std::swap(entries[to - 1], entries[to]);
    }
  }
}

/** Rank over Q of a small integer matrix. */
int RationalRank(const std::vector<int>& m, Id rows, Id cols)
{
  if (rows == 0 || cols == 0)
  {
    return 0;
  }
  Eigen::MatrixXd a(rows, cols);
  for (Id i = 0; i < rows; ++i)
  {
    for (Id j = 0; j < cols; ++j)
    {
      a(i, j) = m[i * cols + j];
    }
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  lu.setThreshold(1e-9);
  return static_cast<int>(lu.rank());
}

/** Integer inverse of a unimodular matrix (false if it is not unimodular). */
bool IntegerInverse(const std::vector<int>& m, Id n, std::vector<std::int64_t>& inverse)
{
  inverse.assign(static_cast<size_t>(n) * n, 0);
  if (n == 0)
  {
    return true;
  }
  Eigen::MatrixXd a(n, n);
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = 0; j < n; ++j)
    {
      a(i, j) = m[i * n + j];
    }
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (!lu.isInvertible())
  {
    return false;
  }
  const Eigen::MatrixXd inv = lu.inverse();
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = 0; j < n; ++j)
    {
      inverse[i * n + j] = std::llround(inv(i, j));
    }
  }
  // Exact check of m * inverse = identity.
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = 0; j < n; ++j)
    {
      std::int64_t sum = 0;
      for (Id k = 0; k < n; ++k)
      {
        sum += m[i * n + k] * inverse[k * n + j];
      }
      if (sum != (i == j ? 1 : 0))
      {
        return false;
      }
    }
  }
  return true;
}

double MinimumOffset(const std::vector<const PushedCycle*>& pushed)
{
  double m = std::numeric_limits<double>::infinity();
  for (const PushedCycle* p : pushed)
  {
    for (double d : p->Offset)
    {
      m = std::min(m, d);
    }
  }
  return m;
}

LoopType TypeFromLinking(bool trivialInside, bool trivialOutside)
{
  if (trivialInside && trivialOutside)
  {
    return LoopType::Trivial;
  }
  return trivialInside ? LoopType::Handle : (trivialOutside ? LoopType::Tunnel : LoopType::Mixed);
}

bool IsZero(const Vector& v)
{
  return std::all_of(v.begin(), v.end(), [](std::int64_t x) { return x == 0; });
}

std::vector<std::vector<Vec3>> Inner(const std::vector<const PushedCycle*>& p)
{
  std::vector<std::vector<Vec3>> out;
  for (const PushedCycle* c : p)
  {
    out.push_back(c->Inner);
  }
  return out;
}

std::vector<std::vector<Vec3>> Outer(const std::vector<const PushedCycle*>& p)
{
  std::vector<std::vector<Vec3>> out;
  for (const PushedCycle* c : p)
  {
    out.push_back(c->Outer);
  }
  return out;
}

/** L - L^T = s o I and rank L = g; empty when both hold. */
std::string CheckSeifertIdentity(
  const std::vector<int>& l, const std::vector<int>& im, Id n, Id genus, int outward)
{
  for (Id i = 0; i < n; ++i)
  {
    for (Id j = 0; j < n; ++j)
    {
      if (l[i * n + j] - l[j * n + i] != SeifertSign * outward * im[i * n + j])
      {
        return "the linking numbers of the reference basis disagree with its intersection "
               "numbers (entry " +
          std::to_string(i) + "," + std::to_string(j) + "): a push-off crossed the surface";
      }
    }
  }
  const int rank = RationalRank(l, n, n);
  if (rank != genus)
  {
    return "the linking matrix of the reference basis has rank " + std::to_string(rank) +
      ", expected the genus " + std::to_string(genus);
  }
  return "";
}

} // namespace

const char* LoopTypeName(LoopType type)
{
  switch (type)
  {
    case LoopType::Handle:
      return "handle";
    case LoopType::Tunnel:
      return "tunnel";
    case LoopType::Mixed:
      return "mixed";
    case LoopType::Trivial:
      return "trivial";
    default:
      return "unclassified";
  }
}

std::vector<Cycle> ReferenceBasis(const SurfaceMesh& mesh)
{
  FundamentalCycleOptions options;
  options.Tree = TreeKind::ShortestPath;
  options.Length = CycleLength::Geometric;
  CycleSet set = ComputeFundamentalCycles(mesh, {}, options);
  std::vector<Cycle> cycles;
  for (Cycle& c : set.Cycles)
  {
    if (!c.IsBoundaryLoop)
    {
      cycles.push_back(std::move(c));
    }
  }
  return cycles;
}

void ReferenceLinking::BuildCochainIndex()
{
  // Per edge, the entries (cycle, value) of every reference cycle's push-off cochain,
  // ordered by (edge, cycle, value): the few entries sorted as such, then EdgeStart written
  // in one pass (no counting over all edges, no second array of their size).
  const SurfaceMesh& mesh = *this->Mesh;
  const Id ne = mesh.NumberOfEdges();
  std::vector<CochainEntry> entries;
  for (size_t j = 0; j < this->Cycles.size(); ++j)
  {
    const PushOffCochain cochain = LeftPushOff(mesh, this->Cycles[j]);
    for (size_t k = 0; k < cochain.Edges.size(); ++k)
    {
      entries.push_back({ cochain.Edges[k], static_cast<Id>(j), cochain.Values[k] });
    }
  }
  SortCochainEntries(entries, ne);
  const size_t n = entries.size();
  this->EdgeStart.clear();
  this->EdgeStart.reserve(static_cast<size_t>(ne) + 1);
  this->EntryCycle.resize(n);
  this->EntryValue.resize(n);
  for (size_t k = 0; k < n; ++k)
  {
    // Edges up to this entry's start here.
    this->EdgeStart.resize(static_cast<size_t>(entries[k].Edge) + 1, static_cast<Id>(k));
    this->EntryCycle[k] = entries[k].Cycle;
    this->EntryValue[k] = entries[k].Value;
  }
  this->EdgeStart.resize(static_cast<size_t>(ne) + 1, static_cast<Id>(n));
}

ReferenceLinking ComputeReferenceLinking(const LinkingContext& context, Id c,
  const std::vector<Cycle>& reference, const NearbyTriangles* nearby)
{
  const SurfaceMesh& mesh = context.Mesh();
  ReferenceLinking r;
  r.Mesh = &mesh;
  r.Component = c;
  r.Genus = mesh.Components[c].Genus;
  if (!context.Classifiable(c))
  {
    r.Problem = context.Problem(c);
    return r;
  }
  for (const Cycle& cy : reference)
  {
    if (!cy.Vertices.empty() && mesh.VertexComponent[cy.Vertices[0]] == c)
    {
      r.Cycles.push_back(cy);
    }
  }
  const Id n = static_cast<Id>(r.Cycles.size());
  if (n != 2 * r.Genus)
  {
    r.Problem = "the reference basis of component " + std::to_string(c) + " has " +
      std::to_string(n) + " cycles, expected " + std::to_string(2 * r.Genus);
    return r;
  }
  NearbyTriangles own;
  if (nearby == nullptr && n > 0)
  {
    std::vector<const Cycle*> list;
    for (const Cycle& cy : r.Cycles)
    {
      list.push_back(&cy);
    }
    own = context.TrianglesNear(list);
    nearby = &own;
  }
  std::vector<const Cycle*> list;
  for (const Cycle& cy : r.Cycles)
  {
    list.push_back(&cy);
  }
  std::vector<std::string> why;
  const std::vector<unsigned char> pushed = context.PushOffAll(list, r.Pushed, why, nearby);
  std::vector<const PushedCycle*> pointers;
  for (Id k = 0; k < n; ++k)
  {
    if (!pushed[k])
    {
      r.Problem = "reference cycle " + std::to_string(k) + " of component " + std::to_string(c) +
        " cannot be pushed off: " + why[k];
      return r;
    }
    pointers.push_back(&r.Pushed[k]);
  }
  // The cochains walk the stars of the cycles' vertices, which the push-offs have just
  // read: while they are still in cache.
  r.BuildCochainIndex();
  const LinkingNumbers ln = ComputeLinkingNumbers(
    Inner(pointers), Outer(pointers), 0.25 * MinimumOffset(pointers), context.Options());
  r.MaximumRoundingError = ln.MaximumRoundingError;
  r.SegmentPairs = ln.SegmentPairs;
  if (!ln.Valid)
  {
    std::ostringstream why;
    why << "linking numbers on component " << c << " are " << ln.MaximumRoundingError
        << " from an integer (tolerance " << context.Options().RoundingTolerance
        << "): the push-offs are too close to be summed reliably";
    r.Problem = why.str();
    return r;
  }
  r.Linking = ln.Matrix;
  // I(r_i, r_j) = IntersectionsWith(r_j)[i], as IntersectionMatrix sums it (the same
  // integers, without a second pass over the cochains): diagonal and pairs of cycles
  // labelled with different components zero.
  r.Intersection.assign(static_cast<size_t>(n) * n, 0);
  for (Id j = 0; j < n; ++j)
  {
    const Vector w = r.IntersectionsWith(r.Cycles[j]);
    for (Id i = 0; i < n; ++i)
    {
      r.Intersection[i * n + j] =
        i == j || r.Cycles[i].Component != r.Cycles[j].Component ? 0 : static_cast<int>(w[i]);
    }
  }
  r.Problem = CheckSeifertIdentity(r.Linking, r.Intersection, n, r.Genus, context.OutwardSign(c));
  if (!r.Problem.empty())
  {
    r.Problem = "component " + std::to_string(c) + ": " + r.Problem;
    return r;
  }
  if (!IntegerInverse(r.Intersection, n, r.InverseIntersection))
  {
    r.Problem = "the reference cycles of component " + std::to_string(c) +
      " are not a basis of its integer homology (intersection matrix not unimodular)";
    return r;
  }
  r.Valid = true;
  return r;
}

std::vector<std::int64_t> ReferenceLinking::IntersectionsWith(const Cycle& c) const
{
  Vector w(this->Cycles.size(), 0);
  for (size_t i = 0; i < c.Edges.size(); ++i)
  {
    const Id e = c.Edges[i];
    const int sign = this->Mesh->EdgeVertices[e][0] == c.Vertices[i] ? 1 : -1;
    for (Id k = this->EdgeStart[e]; k < this->EdgeStart[e + 1]; ++k)
    {
      w[this->EntryCycle[k]] += sign * this->EntryValue[k];
    }
  }
  return w;
}

std::vector<std::int64_t> ReferenceLinking::Coordinates(const Cycle& c) const
{
  const Vector w = this->IntersectionsWith(c);
  const size_t n = w.size();
  Vector x(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = 0; j < n; ++j)
    {
      x[i] += this->InverseIntersection[i * n + j] * w[j];
    }
  }
  return x;
}

std::vector<std::int64_t> ReferenceLinking::Row(const std::vector<std::int64_t>& x) const
{
  const size_t n = x.size();
  Vector row(n, 0);
  for (size_t k = 0; k < n; ++k)
  {
    for (size_t j = 0; j < n; ++j)
    {
      row[j] += x[k] * this->Linking[k * n + j];
    }
  }
  return row;
}

std::vector<std::int64_t> ReferenceLinking::Column(const std::vector<std::int64_t>& x) const
{
  const size_t n = x.size();
  Vector col(n, 0);
  for (size_t j = 0; j < n; ++j)
  {
    for (size_t k = 0; k < n; ++k)
    {
      col[j] += this->Linking[j * n + k] * x[k];
    }
  }
  return col;
}

std::int64_t ReferenceLinking::LinkingOf(
  const std::vector<std::int64_t>& xa, const std::vector<std::int64_t>& xb) const
{
  const Vector col = this->Column(xb);
  std::int64_t sum = 0;
  for (size_t k = 0; k < xa.size(); ++k)
  {
    sum += xa[k] * col[k];
  }
  return sum;
}

LoopType ReferenceLinking::TypeOf(const std::vector<std::int64_t>& x) const
{
  return TypeFromLinking(IsZero(this->Row(x)), IsZero(this->Column(x)));
}

namespace
{

/** Does cycle a run through the same vertices and edges as b? */
bool SameCycle(const Cycle& a, const Cycle& b)
{
  return a.Edges == b.Edges && a.Vertices == b.Vertices;
}

/** The cycles whose near triangles one pass finds: cycles `which`, then the reference cycles
 * of component c that are not one of them (a reference cycle that is one of them once: the
 * same triangles). */
std::vector<const Cycle*> CyclesToIndex(const SurfaceMesh& mesh, Id c,
  const std::vector<Cycle>& cycles, const std::vector<Id>& which,
  const std::vector<Cycle>& reference)
{
  std::vector<const Cycle*> near;
  for (Id k : which)
  {
    near.push_back(&cycles[k]);
  }
  for (const Cycle& r : reference)
  {
    if (!r.Vertices.empty() && mesh.VertexComponent[r.Vertices[0]] == c &&
      std::none_of(which.begin(), which.end(), [&](Id k) { return SameCycle(cycles[k], r); }))
    {
      near.push_back(&r);
    }
  }
  return near;
}

/** The slots of the labelled cycles: the reference cycles 0..2g-1, then the pushed-off
 * cycles that are not one of them (Own, in order). */
struct CycleSlots
{
  std::vector<Id> Labelled, Slot;
  std::vector<PushedCycle> Own;
};

/** Slots of cycles `which`: a reference cycle keeps its slot; the others are pushed off
 * together (shared vertices and edges once), and those that cannot be get a problem. */
CycleSlots PushOffOwn(const LinkingContext& context, const std::vector<Cycle>& cycles,
  const std::vector<Id>& which, const ReferenceLinking& ref, const NearbyTriangles& nearby,
  LoopClassification& result)
{
  const Id g2 = static_cast<Id>(ref.Cycles.size());
  std::vector<Id> refSlot(which.size(), NoId);
  std::vector<const Cycle*> toPush;
  for (size_t w = 0; w < which.size(); ++w)
  {
    const Cycle& cy = cycles[which[w]];
    const auto same = std::find_if(
      ref.Cycles.begin(), ref.Cycles.end(), [&](const Cycle& r) { return SameCycle(r, cy); });
    if (same != ref.Cycles.end())
    {
      refSlot[w] = static_cast<Id>(same - ref.Cycles.begin());
    }
    else
    {
      toPush.push_back(&cy);
    }
  }
  std::vector<PushedCycle> pushed;
  std::vector<std::string> why;
  const std::vector<unsigned char> ok = context.PushOffAll(toPush, pushed, why, &nearby);
  CycleSlots slots;
  slots.Own.reserve(which.size());
  size_t next = 0;
  for (size_t w = 0; w < which.size(); ++w)
  {
    const Id k = which[w];
    const size_t q = refSlot[w] == NoId ? next++ : 0;
    if (refSlot[w] == NoId && !ok[q])
    {
      result.Problems[k] = "cycle " + std::to_string(k) + " cannot be pushed off: " + why[q];
      continue;
    }
    if (refSlot[w] == NoId)
    {
      slots.Own.push_back(std::move(pushed[q]));
    }
    slots.Labelled.push_back(k);
    slots.Slot.push_back(
      refSlot[w] != NoId ? refSlot[w] : g2 + static_cast<Id>(slots.Own.size()) - 1);
  }
  return slots;
}

/** Geometric linking numbers lk(slot i-, slot j+) of every slot pair (size x size, the
 * reference block known); empty why when they are all within the rounding tolerance. */
std::vector<int> SlotLinking(const LinkingContext& context, Id c, const ReferenceLinking& ref,
  const std::vector<PushedCycle>& own, LoopClassification& result, std::string& why)
{
  const Id g2 = static_cast<Id>(ref.Cycles.size());
  std::vector<const PushedCycle*> all;
  for (const PushedCycle& p : ref.Pushed)
  {
    all.push_back(&p);
  }
  std::vector<const PushedCycle*> mine;
  for (const PushedCycle& p : own)
  {
    all.push_back(&p);
    mine.push_back(&p);
  }
  const Id size = static_cast<Id>(all.size()), m = static_cast<Id>(mine.size());
  std::vector<int> lk(static_cast<size_t>(size) * size, 0);
  for (Id i = 0; i < g2; ++i)
  {
    std::copy_n(&ref.Linking[i * g2], g2, &lk[i * size]);
  }
  if (mine.empty())
  {
    return lk;
  }
  const double margin = 0.25 * MinimumOffset(all);
  // Rows of the own cycles against every slot, then the reference rows against them.
  const LinkingNumbers rows =
    ComputeLinkingNumbers(Inner(mine), Outer(all), margin, context.Options());
  std::vector<const PushedCycle*> refs(all.begin(), all.begin() + g2);
  const LinkingNumbers cols =
    ComputeLinkingNumbers(Inner(refs), Outer(mine), margin, context.Options());
  result.MaximumRoundingError =
    std::max({ result.MaximumRoundingError, rows.MaximumRoundingError, cols.MaximumRoundingError });
  result.SegmentPairs += rows.SegmentPairs + cols.SegmentPairs;
  if (!rows.Valid || !cols.Valid)
  {
    std::ostringstream text;
    text << "linking numbers on component " << c << " are "
         << std::max(rows.MaximumRoundingError, cols.MaximumRoundingError)
         << " from an integer: the push-offs are too close to be summed reliably";
    why = text.str();
    return lk;
  }
  for (Id a = 0; a < m; ++a)
  {
    std::copy_n(&rows.Matrix[a * size], size, &lk[(g2 + a) * size]);
    for (Id i = 0; i < g2; ++i)
    {
      lk[i * size + g2 + a] = cols.Matrix[i * m + a];
    }
  }
  return lk;
}

/** Labels and linking matrix of the slotted cycles from lk (size x size); empty when the
 * same by coordinates in the reference basis agrees, else why not. */
std::string LabelBySlots(Id c, const std::vector<Cycle>& cycles, const ReferenceLinking& ref,
  const CycleSlots& slots, const std::vector<int>& lk, LoopClassification& result)
{
  const Id g2 = static_cast<Id>(ref.Cycles.size()), size = g2 + static_cast<Id>(slots.Own.size());
  const Id total = static_cast<Id>(cycles.size()), n = static_cast<Id>(slots.Labelled.size());
  const std::vector<Id>& labelled = slots.Labelled;
  const std::vector<Id>& slot = slots.Slot;
  std::vector<Vector> x(n);
  for (Id a = 0; a < n; ++a)
  {
    bool inside = true, outside = true;
    for (Id j = 0; j < g2; ++j)
    {
      inside = inside && lk[slot[a] * size + j] == 0;   // lk(c-, r_j+)
      outside = outside && lk[j * size + slot[a]] == 0; // lk(r_j-, c+)
    }
    result.Types[labelled[a]] = TypeFromLinking(inside, outside);
    x[a] = ref.Coordinates(cycles[labelled[a]]);
  }
  for (Id a = 0; a < n; ++a)
  {
    for (Id b = 0; b < n; ++b)
    {
      const int geometric = lk[slot[a] * size + slot[b]];
      result.LinkingMatrix[labelled[a] * total + labelled[b]] = geometric;
      if (geometric != ref.LinkingOf(x[a], x[b]) || result.Types[labelled[a]] != ref.TypeOf(x[a]))
      {
        return "component " + std::to_string(c) + ": the linking numbers of cycle " +
          std::to_string(labelled[a]) +
          " by push-offs and by coordinates in the reference basis disagree";
      }
    }
  }
  return "";
}

/**
 * Labels and linking matrix of cycles `which` of component c by their own push-offs, then
 * the same by coordinates in the reference basis; a disagreement refuses the component.
 */
void ClassifyComponent(const LinkingContext& context, Id c, const std::vector<Cycle>& cycles,
  const std::vector<Id>& which, const std::vector<Cycle>& reference, LoopClassification& result)
{
  const auto refuse = [&](const std::string& why)
  {
    result.ComponentProblems[c] = why;
    for (Id k : which)
    {
      result.Types[k] = LoopType::Unclassified;
      result.Problems[k] = why;
    }
  };
  if (!context.Classifiable(c))
  {
    refuse(context.Problem(c));
    return;
  }
  const NearbyTriangles nearby =
    context.TrianglesNear(CyclesToIndex(context.Mesh(), c, cycles, which, reference));
  const ReferenceLinking ref = ComputeReferenceLinking(context, c, reference, &nearby);
  result.MaximumRoundingError = std::max(result.MaximumRoundingError, ref.MaximumRoundingError);
  result.SegmentPairs += ref.SegmentPairs;
  if (!ref.Valid)
  {
    refuse(ref.Problem);
    return;
  }
  const CycleSlots slots = PushOffOwn(context, cycles, which, ref, nearby, result);
  std::string why;
  const std::vector<int> lk = SlotLinking(context, c, ref, slots.Own, result, why);
  if (why.empty())
  {
    why = LabelBySlots(c, cycles, ref, slots, lk, result);
  }
  if (!why.empty())
  {
    refuse(why);
  }
}

} // namespace

LoopClassification ClassifyLoops(const LinkingContext& context, const std::vector<Cycle>& cycles,
  const std::vector<Cycle>& reference)
{
  const SurfaceMesh& mesh = context.Mesh();
  const std::vector<Cycle> computed =
    reference.empty() ? ReferenceBasis(mesh) : std::vector<Cycle>();
  const std::vector<Cycle>& ref = reference.empty() ? computed : reference;
  const Id n = static_cast<Id>(cycles.size());
  LoopClassification result;
  result.Types.assign(n, LoopType::Unclassified);
  result.Problems.assign(n, "");
  result.LinkingMatrix.assign(static_cast<size_t>(n) * n, 0);
  result.ComponentProblems.assign(mesh.Components.size(), "");
  std::vector<std::vector<Id>> byComponent(mesh.Components.size());
  for (Id k = 0; k < n; ++k)
  {
    const Cycle& cy = cycles[k];
    if (cy.Vertices.empty() || cy.Vertices[0] < 0 || cy.Vertices[0] >= mesh.NumberOfPoints ||
      mesh.VertexComponent[cy.Vertices[0]] == NoId)
    {
      result.Problems[k] = "cycle " + std::to_string(k) + " is not on the surface";
      continue;
    }
    byComponent[mesh.VertexComponent[cy.Vertices[0]]].push_back(k);
  }
  for (Id c = 0; c < static_cast<Id>(byComponent.size()); ++c)
  {
    if (!byComponent[c].empty())
    {
      ClassifyComponent(context, c, cycles, byComponent[c], ref, result);
    }
  }
  return result;
}

namespace
{

/** Gaussian elimination over GF(2), rows kept reduced at their distinct pivots. */
struct Gf2Basis
{
  std::vector<std::vector<std::uint64_t>> Rows;
  std::vector<Id> Pivot;

  static std::vector<std::uint64_t> Parity(const Vector& x)
  {
    std::vector<std::uint64_t> v((x.size() + 63) / 64, 0);
    for (size_t i = 0; i < x.size(); ++i)
    {
      if (x[i] & 1)
      {
        v[i / 64] |= std::uint64_t(1) << (i % 64);
      }
    }
    return v;
  }
  static Id Lead(const std::vector<std::uint64_t>& v)
  {
    for (size_t w = 0; w < v.size(); ++w)
    {
      if (v[w])
      {
        return static_cast<Id>(64 * w) + __builtin_ctzll(v[w]);
      }
    }
    return NoId;
  }
  std::vector<std::uint64_t> Reduce(std::vector<std::uint64_t> v) const
  {
    for (size_t r = 0; r < this->Rows.size(); ++r)
    {
      if ((v[this->Pivot[r] / 64] >> (this->Pivot[r] % 64)) & 1)
      {
        for (size_t w = 0; w < v.size(); ++w)
        {
          v[w] ^= this->Rows[r][w];
        }
      }
    }
    return v;
  }
  void Add(const std::vector<std::uint64_t>& reduced)
  {
    const Id p = Lead(reduced);
    for (auto& row : this->Rows)
    {
      if ((row[p / 64] >> (p % 64)) & 1)
      {
        for (size_t w = 0; w < row.size(); ++w)
        {
          row[w] ^= reduced[w];
        }
      }
    }
    this->Rows.push_back(reduced);
    this->Pivot.push_back(p);
  }
};

/** The greedy's state: kept loops, their span mod 2, and what is still missing. */
struct Greedy
{
  const ReferenceLinking& Ref;
  HandleTunnelBasis& Basis;
  Gf2Basis Span;

  bool Done() const
  {
    return this->Basis.Handles == this->Basis.Genus && this->Basis.Tunnels == this->Basis.Genus;
  }
  /** Offers one candidate; true if it was kept. */
  bool Offer(const Cycle& c)
  {
    if (c.Vertices.empty() ||
      this->Ref.Surface().VertexComponent[c.Vertices[0]] != this->Basis.Component)
    {
      return false;
    }
    const Vector x = this->Ref.Coordinates(c);
    const std::vector<std::uint64_t> reduced = this->Span.Reduce(Gf2Basis::Parity(x));
    if (Gf2Basis::Lead(reduced) == NoId)
    {
      return false; // even class, or dependent on the loops kept
    }
    const LoopType type = this->Ref.TypeOf(x);
    this->Basis.CandidatesMixed += type == LoopType::Mixed;
    Id& count = type == LoopType::Handle ? this->Basis.Handles : this->Basis.Tunnels;
    if ((type != LoopType::Handle && type != LoopType::Tunnel) || count >= this->Basis.Genus)
    {
      return false;
    }
    this->Span.Add(reduced);
    ++count;
    this->Basis.Loops.push_back(c);
    this->Basis.Types.push_back(type);
    return true;
  }
};

/**
 * The cover where a loop closes iff it is trivial on the side opposite to `wanted`: each
 * edge e shifts the sheet by phi(e) in Z^g, phi = g independent rows of C w, where C maps
 * the reference intersections w of a cycle to its column L x (tunnels: trivial outside) or
 * its row L^T x (handles), x = I^-1 w. Sheets are truncated to |z_i| <= range.
 */
struct Cover
{
  Id Rank = 0, Range = 0, Sheets = 1;
  std::vector<int> Phi; ///< per edge, Rank entries (direction EdgeVertices[e][0] -> [1])

  bool Build(const ReferenceLinking& ref, LoopType wanted, const HandleTunnelBasisOptions& o)
  {
    const SurfaceMesh& m = ref.Surface();
    const Id n = static_cast<Id>(ref.Cycles.size());
    const std::vector<std::int64_t>& inv = ref.InverseIntersectionMatrix();
    // C = L' I^-1 with L' = L (column) or L^T (row).
    Eigen::MatrixXd c(n, n);
    for (Id i = 0; i < n; ++i)
    {
      for (Id j = 0; j < n; ++j)
      {
        double sum = 0.0;
        for (Id k = 0; k < n; ++k)
        {
          const int l =
            wanted == LoopType::Tunnel ? ref.Linking[i * n + k] : ref.Linking[k * n + i];
          sum += static_cast<double>(l) * static_cast<double>(inv[k * n + j]);
        }
        c(i, j) = sum;
      }
    }
    std::vector<Id> rows;
    Eigen::MatrixXd chosen(0, n);
    for (Id i = 0; i < n && static_cast<Id>(rows.size()) < ref.Genus; ++i)
    {
      Eigen::MatrixXd trial(chosen.rows() + 1, n);
      trial << chosen, c.row(i);
      Eigen::FullPivLU<Eigen::MatrixXd> lu(trial);
      lu.setThreshold(1e-9);
      if (lu.rank() == trial.rows())
      {
        chosen = trial;
        rows.push_back(i);
      }
    }
    this->Rank = static_cast<Id>(rows.size());
    for (this->Range = std::max<Id>(o.CoverRange, 1);; --this->Range)
    {
      double sheets = std::pow(2.0 * this->Range + 1.0, static_cast<double>(this->Rank));
      if (sheets * m.NumberOfPoints <= static_cast<double>(o.MaximumCoverSize))
      {
        this->Sheets = static_cast<Id>(sheets);
        break;
      }
      if (this->Range == 1)
      {
        return false;
      }
    }
    this->Phi.assign(static_cast<size_t>(m.NumberOfEdges()) * this->Rank, 0);
    for (Id e = 0; e < m.NumberOfEdges(); ++e)
    {
      ref.ForEachCochainEntry(e,
        [&](Id j, int value)
        {
          for (Id r = 0; r < this->Rank; ++r)
          {
            this->Phi[e * this->Rank + r] += value * static_cast<int>(std::llround(c(rows[r], j)));
          }
        });
    }
    return true;
  }

  /** Sheet reached from sheet s along edge e taken from vertex u; NoId outside the range. */
  Id Step(const SurfaceMesh& m, Id s, Id e, Id u) const
  {
    const int sign = m.EdgeVertices[e][0] == u ? 1 : -1;
    const Id width = 2 * this->Range + 1;
    Id result = 0, scale = 1;
    for (Id r = 0; r < this->Rank; ++r)
    {
      const Id z = (s / scale) % width - this->Range + sign * this->Phi[e * this->Rank + r];
      if (z < -this->Range || z > this->Range)
      {
        return NoId;
      }
      result += (z + this->Range) * scale;
      scale *= width;
    }
    return result;
  }
  Id ZeroSheet() const
  {
    const Id width = 2 * this->Range + 1;
    Id result = 0, scale = 1;
    for (Id r = 0; r < this->Rank; ++r)
    {
      result += this->Range * scale;
      scale *= width;
    }
    return result;
  }
};

/** Dijkstra from (x, 0) in the cover; the short loops sigma(x, e) closing there. */
class CoverSearch
{
public:
  CoverSearch(const SurfaceMesh& m, const Cover& cover)
    : M(m)
    , C(cover)
  {
    const size_t nodes = static_cast<size_t>(m.NumberOfPoints) * cover.Sheets;
    this->Dist.assign(nodes, std::numeric_limits<double>::infinity());
    this->Parent.assign(nodes, NoId);
    this->ParentEdge.assign(nodes, NoId);
    this->Branch.assign(nodes, NoId);
  }

  /** Up to `keep` shortest loops through x that pass `wanted` (most short loops are
   * contractible: they close in every cover), appended to loops. */
  void LoopsThrough(Id x, size_t keep, const std::function<bool(const Cycle&)>& wanted,
    std::vector<std::pair<double, Cycle>>& loops)
  {
    this->Run(x);
    struct Closing
    {
      double Length;
      Id A, B, Edge;
    };
    std::vector<Closing> closing;
    for (Id a : this->Touched)
    {
      const Id va = a / this->C.Sheets, sa = a % this->C.Sheets;
      const Id h0 = this->M.VertexHalfEdge[va];
      Id h = h0;
      do
      {
        const Id e = this->M.HalfEdgeEdge[h], vb = this->M.Target(h);
        const Id sb = this->C.Step(this->M, sa, e, va);
        const Id b = sb == NoId ? NoId : vb * this->C.Sheets + sb;
        if (b != NoId && a < b && std::isfinite(this->Dist[b]) &&
          !(this->Parent[b] == a && this->ParentEdge[b] == e) &&
          !(this->Parent[a] == b && this->ParentEdge[a] == e) && this->Branch[a] != this->Branch[b])
        {
          closing.push_back({ this->Dist[a] + this->Dist[b] + this->M.EdgeLength(e), a, b, e });
        }
        h = this->M.RotateCcw(h);
      } while (h != h0);
    }
    std::sort(closing.begin(), closing.end(),
      [](const Closing& p, const Closing& q) {
        return p.Length != q.Length ? p.Length < q.Length : (p.A != q.A ? p.A < q.A : p.B < q.B);
      });
    size_t kept = 0;
    for (size_t k = 0; k < closing.size() && kept < keep; ++k)
    {
      Cycle loop = this->Loop(closing[k].A, closing[k].B, closing[k].Edge);
      if (wanted(loop))
      {
        loops.emplace_back(closing[k].Length, std::move(loop));
        ++kept;
      }
    }
  }

private:
  void Run(Id x)
  {
    for (Id t : this->Touched)
    {
      this->Dist[t] = std::numeric_limits<double>::infinity();
      this->Parent[t] = this->ParentEdge[t] = this->Branch[t] = NoId;
    }
    this->Touched.clear();
    using Entry = std::pair<double, Id>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    const Id root = x * this->C.Sheets + this->C.ZeroSheet();
    this->Dist[root] = 0.0;
    this->Branch[root] = root;
    this->Touched.push_back(root);
    heap.push({ 0.0, root });
    while (!heap.empty())
    {
      const auto [d, a] = heap.top();
      heap.pop();
      if (d > this->Dist[a])
      {
        continue;
      }
      const Id va = a / this->C.Sheets, sa = a % this->C.Sheets;
      const Id h0 = this->M.VertexHalfEdge[va];
      Id h = h0;
      do
      {
        const Id e = this->M.HalfEdgeEdge[h];
        const Id sb = this->C.Step(this->M, sa, e, va);
        if (sb != NoId)
        {
          const Id b = this->M.Target(h) * this->C.Sheets + sb;
          const double nd = d + this->M.EdgeLength(e);
          if (nd < this->Dist[b])
          {
            if (!std::isfinite(this->Dist[b]))
            {
              this->Touched.push_back(b);
            }
            this->Dist[b] = nd;
            this->Parent[b] = a;
            this->ParentEdge[b] = e;
            this->Branch[b] = a == root ? b : this->Branch[a];
            heap.push({ nd, b });
          }
        }
        h = this->M.RotateCcw(h);
      } while (h != h0);
    }
    this->Root = root;
  }

  /** The loop root ... a, b ... root projected to the surface. */
  Cycle Loop(Id a, Id b, Id e) const
  {
    std::vector<Id> up;
    for (Id n = a; n != NoId; n = this->Parent[n])
    {
      up.push_back(n);
    }
    std::reverse(up.begin(), up.end()); // root ... a
    Cycle c;
    for (size_t k = 0; k < up.size(); ++k)
    {
      c.Vertices.push_back(up[k] / this->C.Sheets);
      c.Edges.push_back(k + 1 < up.size() ? this->ParentEdge[up[k + 1]] : e);
    }
    for (Id n = b; n != this->Root; n = this->Parent[n])
    {
      c.Vertices.push_back(n / this->C.Sheets);
      c.Edges.push_back(this->ParentEdge[n]);
    }
    c.Component = this->M.VertexComponent[c.Vertices[0]];
    for (Id edge : c.Edges)
    {
      c.Length += this->M.EdgeLength(edge);
    }
    return c;
  }

  const SurfaceMesh& M;
  const Cover& C;
  std::vector<double> Dist;
  std::vector<Id> Parent, ParentEdge, Branch, Touched;
  Id Root = NoId;
};

/** Loops of the wanted type through the basepoints, shortest first. */
std::vector<Cycle> CoverLoops(const ReferenceLinking& ref, LoopType wanted,
  const std::vector<Id>& basepoints, const HandleTunnelBasisOptions& options, std::string& note)
{
  Cover cover;
  if (!cover.Build(ref, wanted, options))
  {
    note = "the cover for " + std::string(LoopTypeName(wanted)) + " loops exceeds " +
      std::to_string(options.MaximumCoverSize) + " nodes";
    return {};
  }
  CoverSearch search(ref.Surface(), cover);
  std::vector<std::pair<double, Cycle>> found;
  const auto nontrivial = [&](const Cycle& c)
  {
    const Vector x = ref.Coordinates(c);
    return std::any_of(x.begin(), x.end(), [](std::int64_t v) { return (v & 1) != 0; });
  };
  for (Id x : basepoints)
  {
    search.LoopsThrough(x, 4, nontrivial, found);
  }
  std::stable_sort(
    found.begin(), found.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  std::vector<Cycle> loops;
  for (auto& f : found)
  {
    loops.push_back(std::move(f.second));
  }
  return loops;
}

} // namespace

namespace
{

/** After the candidates: the cover search for missing types, then the checks. */
void FinishBasis(const ReferenceLinking& ref, Greedy& greedy, const std::vector<Cycle>& mixed,
  const HandleTunnelBasisOptions& options, HandleTunnelBasis& basis)
{
  std::string note;
  for (LoopType wanted : { LoopType::Handle, LoopType::Tunnel })
  {
    const Id& count = wanted == LoopType::Handle ? basis.Handles : basis.Tunnels;
    if (!options.SearchCover || count >= basis.Genus)
    {
      continue;
    }
    // A missing loop crosses a kept loop of the other type (the pairing of handles and
    // tunnels is perfect), so it passes through one of its vertices.
    std::vector<Id> basepoints;
    for (const Cycle& c : basis.Loops)
    {
      basepoints.insert(basepoints.end(), c.Vertices.begin(), c.Vertices.end());
    }
    for (const Cycle& c : mixed)
    {
      basepoints.insert(basepoints.end(), c.Vertices.begin(), c.Vertices.end());
    }
    std::sort(basepoints.begin(), basepoints.end());
    basepoints.erase(std::unique(basepoints.begin(), basepoints.end()), basepoints.end());
    for (const Cycle& loop : CoverLoops(ref, wanted, basepoints, options, note))
    {
      basis.CoverLoops += greedy.Offer(loop);
      if (count >= basis.Genus)
      {
        break;
      }
    }
  }
  const SurfaceMesh& mesh = ref.Surface();
  const Id n = static_cast<Id>(basis.Loops.size());
  const bool rank = n != 2 * basis.Genus || RankMod2(IntersectionMatrix(mesh, basis.Loops), n) == n;
  bool typed = true;
  for (Id k = 0; k < n; ++k)
  {
    typed = typed && ref.TypeOf(ref.Coordinates(basis.Loops[k])) == basis.Types[k];
  }
  basis.Complete = n == 2 * basis.Genus && basis.Handles == basis.Genus &&
    basis.Tunnels == basis.Genus && rank && typed;
  if (!basis.Complete)
  {
    std::ostringstream why;
    why << "component " << basis.Component << ": found " << basis.Handles << " handle and "
        << basis.Tunnels << " tunnel loops of the " << basis.Genus << " + " << basis.Genus
        << " wanted after " << basis.CandidatesRead << " candidates";
    if (!rank)
    {
      why << " (their mod-2 intersection matrix is singular)";
    }
    if (!note.empty())
    {
      why << "; " << note;
    }
    basis.Problem = why.str();
  }
}

HandleTunnelBasis StartBasis(const ReferenceLinking& ref)
{
  HandleTunnelBasis basis;
  basis.Component = ref.Component;
  basis.Genus = ref.Genus;
  if (!ref.Valid)
  {
    basis.Problem = ref.Problem;
  }
  return basis;
}

} // namespace

HandleTunnelBasis ComputeHandleTunnelBasis(const ReferenceLinking& ref,
  const CandidateStream& candidates, const HandleTunnelBasisOptions& options)
{
  HandleTunnelBasis basis = StartBasis(ref);
  if (!ref.Valid)
  {
    return basis;
  }
  Greedy greedy{ ref, basis, {} };
  std::vector<Cycle> mixed; // the shortest mixed candidates: basepoints for the cover
  Cycle next;
  while (!greedy.Done() &&
    (options.MaximumCandidates <= 0 || basis.CandidatesRead < options.MaximumCandidates) &&
    candidates(next))
  {
    ++basis.CandidatesRead;
    const Id before = basis.CandidatesMixed;
    greedy.Offer(next);
    if (basis.CandidatesMixed > before && mixed.size() < 4)
    {
      mixed.push_back(next);
    }
  }
  FinishBasis(ref, greedy, mixed, options, basis);
  return basis;
}

HandleTunnelBasis ComputeHandleTunnelBasis(const ReferenceLinking& ref,
  const ClassedCandidates& candidates, const HandleTunnelBasisOptions& options)
{
  HandleTunnelBasis basis = StartBasis(ref);
  if (!ref.Valid)
  {
    return basis;
  }
  Greedy greedy{ ref, basis, {} };
  std::vector<Cycle> mixed;
  ClassElimination kept(candidates.Bits);
  Cycle next;
  for (size_t i = 0; i < candidates.Count && !greedy.Done() &&
       (options.MaximumCandidates <= 0 || basis.CandidatesRead < options.MaximumCandidates);
       ++i)
  {
    ++basis.CandidatesRead;
    // Dependent on kept loops in any coordinates, dependent in these: no walk needed.
    const Word* c = candidates.Class(i);
    if (kept.InSpan(c) || !candidates.Walk(i, next))
    {
      continue;
    }
    const Id before = basis.CandidatesMixed;
    if (greedy.Offer(next))
    {
      kept.Insert(c);
    }
    else if (basis.CandidatesMixed > before && mixed.size() < 4)
    {
      mixed.push_back(next);
    }
  }
  FinishBasis(ref, greedy, mixed, options, basis);
  return basis;
}

} // namespace curvaturecycles
