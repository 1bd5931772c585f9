// SPDX-License-Identifier: BSD-3-Clause
#include "CrossField.h"

#include "ConnectionMultigrid.h"
#include "Vec3Arrays.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <utility>

namespace curvaturecycles
{
namespace
{
using Complex = std::complex<double>;
using SparseMatrix = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;
/** The conjugate gradient's copy of the matrix: single precision halves the memory it
 * streams per iteration; the iterates and sums stay double. */
using FloatComplex = std::complex<float>;
using FloatMatrix = Eigen::SparseMatrix<FloatComplex, Eigen::ColMajor, int>;
using ComplexVector = Eigen::Matrix<Complex, Eigen::Dynamic, 1>;

constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;
constexpr int N = CrossFieldSymmetry;
/** Largest |cot| of one corner in the edge weights: slivers stay finite (1e3 is a corner
 * of 0.06 degrees). */
constexpr double CotanClamp = 1e3;
/** A face is degenerate when its area is at most this times its squared perimeter. */
constexpr double ZeroAreaRatio = 1e-12;

Vec3 PointOf(const SurfaceMesh& m, Id v)
{
  const double* p = &m.Points[3 * static_cast<size_t>(v)];
  return Vec3(p[0], p[1], p[2]);
}

/** x reduced to [0, 2 pi). */
double WrapTwoPi(double x)
{
  double r = std::fmod(x, TwoPi);
  r = r < 0.0 ? r + TwoPi : r;
  return r >= TwoPi ? 0.0 : r;
}

/** The deterministic tangent of CurvatureFrame: the axis least aligned with n, projected. */
Vec3 AnyTangent(const Vec3& n)
{
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    k = std::abs(n[i]) < std::abs(n[k]) ? i : k;
  }
  Vec3 a = Vec3::Zero();
  a[k] = 1.0;
  return (a - a.dot(n) * n).normalized();
}

/** A vertex is part of the field when its component is valid and it has a half-edge. */
bool Usable(const SurfaceMesh& m, Id v)
{
  const Id c = m.VertexComponent[v];
  return c != NoId && m.Components[c].Valid() && m.VertexHalfEdge[v] != NoId;
}

/** Size of the rotation of v (outgoing half-edges), 0 if it does not close. */
Id RingSize(const SurfaceMesh& m, Id v)
{
  const Id h0 = m.VertexHalfEdge[v], limit = m.NumberOfHalfEdges();
  Id h = h0, n = 0;
  do
  {
    ++n;
    h = m.RotateCcw(h);
  } while (h != h0 && h != NoId && n <= limit);
  return h == h0 ? n : 0;
}

/**
 * The outgoing half-edges of every usable vertex counter-clockwise from VertexHalfEdge[v],
 * in compressed rows: HalfEdges[Offsets[v]] .. HalfEdges[Offsets[v + 1] - 1]. Every stage
 * walks these rings; one walk of the rotation builds them.
 */
struct Rings
{
  std::vector<Id> Offsets;
  std::vector<Id> HalfEdges;
  std::vector<Id> Targets; ///< Target(HalfEdges[k]): the neighbour, without the face lookup
  Id Size(Id v) const { return this->Offsets[v + 1] - this->Offsets[v]; }
  const Id* Begin(Id v) const { return this->HalfEdges.data() + this->Offsets[v]; }
  const Id* End(Id v) const { return this->HalfEdges.data() + this->Offsets[v + 1]; }
};

Rings BuildRings(const SurfaceMesh& m, const ParallelFor& parallel)
{
  Rings r;
  const Id np = m.NumberOfPoints;
  r.Offsets.assign(np + 1, 0);
  parallel(np,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        r.Offsets[v + 1] = Usable(m, v) ? RingSize(m, v) : 0;
      }
    });
  for (Id v = 0; v < np; ++v)
  {
    r.Offsets[v + 1] += r.Offsets[v];
  }
  r.HalfEdges.resize(r.Offsets[np]);
  r.Targets.resize(r.Offsets[np]);
  parallel(np,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        Id h = m.VertexHalfEdge[v];
        for (Id k = r.Offsets[v]; k < r.Offsets[v + 1]; ++k)
        {
          r.HalfEdges[k] = h;
          r.Targets[k] = m.Target(h);
          h = m.RotateCcw(h);
        }
      }
    });
  return r;
}

/**
 * Per vertex the tangent frame (oriented normal, axis along the projection of its first
 * outgoing half-edge), lumped mass and mean edge length. The connection is built from the
 * edges' angles in these frames: transport along an edge keeps the angle to the edge, so
 * it rotates by the difference of the edge's angles at its two ends (plus pi). The frames
 * are the tangent planes themselves, so directions need no further map: a line maps to a
 * line.
 */
struct Frames
{
  std::vector<double> Normal; ///< per point, oriented like the mesh faces
  std::vector<double> Axis;   ///< per point, the frame angle 0
  std::vector<std::uint8_t> Folded;
  std::vector<double> Mass;     ///< lumped area
  std::vector<double> MeanEdge; ///< mean length of the incident edges
};

/** Sum of the corner normals of the real faces around v: the mesh's own orientation. */
Vec3 MeshNormalAt(const SurfaceMesh& m, const Rings& rings, Id v)
{
  Vec3 sum = Vec3::Zero();
  const Vec3 p = PointOf(m, v);
  for (const Id* h = rings.Begin(v); h != rings.End(v); ++h)
  {
    if (!m.IsVirtualFace(m.HalfEdgeFace[*h]))
    {
      sum += (PointOf(m, m.Target(*h)) - p).cross(PointOf(m, m.Origin(m.Prev(*h))) - p);
    }
  }
  return sum;
}

/** The frame normal of v: the given one (or the mesh's where it is unusable), turned to
 * the mesh orientation so that the rotation order is counter-clockwise about it. */
Vec3 FrameNormal(const SurfaceMesh& m, const Rings& rings, const std::vector<double>& normals, Id v)
{
  const Vec3 meshNormal = MeshNormalAt(m, rings, v);
  Vec3 n = Get3(normals, v);
  if (!IsFinite(n) || !(n.norm() > 0.5))
  {
    n = meshNormal.norm() > 0 && IsFinite(meshNormal) ? Vec3(meshNormal) : Vec3(0, 0, 1);
  }
  n.normalize();
  return n.dot(meshNormal) < 0 ? Vec3(-n) : n;
}

/** Frame, mass and mean edge of v in one walk of its ring. A real corner that does not turn
 * counter-clockwise about the normal means the ring folds over in the tangent plane. */
void VertexFrame(const SurfaceMesh& m, const Rings& rings, const std::vector<double>& normals,
  const std::vector<double>& faceArea, Id v, Frames& fr)
{
  const Id* ring = rings.Begin(v);
  const Id size = rings.Size(v);
  const Vec3 n = FrameNormal(m, rings, normals, v), p = PointOf(m, v);
  Vec3 e1 = PointOf(m, m.Target(ring[0])) - p;
  e1 -= e1.dot(n) * n;
  e1 = e1.norm() > 0 && IsFinite(e1) ? Vec3(e1.normalized()) : AnyTangent(n);
  bool folded = false;
  double mass = 0.0, length = 0.0;
  for (Id k = 0; k < size; ++k)
  {
    const Id f = m.HalfEdgeFace[ring[k]];
    const Vec3 d = PointOf(m, m.Target(ring[k])) - p;
    length += d.norm();
    if (!m.IsVirtualFace(f))
    {
      const Vec3 next = PointOf(m, m.Target(ring[k + 1 < size ? k + 1 : 0])) - p;
      folded = folded || !(d.cross(next).dot(n) > 0);
      mass += faceArea[f] / (m.FaceOffsets[f + 1] - m.FaceOffsets[f]);
    }
  }
  Set3(fr.Normal, v, n);
  Set3(fr.Axis, v, e1);
  fr.Folded[v] = folded ? 1 : 0;
  fr.Mass[v] = mass;
  fr.MeanEdge[v] = size > 0 ? length / size : 0.0;
}

/** Angle of h's edge in the frame of its origin, in [0, 2 pi); exactly 0 for the first
 * half-edge of the ring (the frame wraps at the corner ending there). */
double EdgeAngle(const SurfaceMesh& m, const Frames& fr, Id h)
{
  const Id v = m.Origin(h);
  if (h == m.VertexHalfEdge[v])
  {
    return 0.0;
  }
  const Vec3 n = Get3(fr.Normal, v), e1 = Get3(fr.Axis, v);
  const Vec3 d = PointOf(m, m.Target(h)) - PointOf(m, v);
  return WrapTwoPi(std::atan2(d.dot(n.cross(e1)), d.dot(e1)));
}

/** Whether the corner of h's face at Origin(h) ends at the frame's first half-edge. */
bool FrameWraps(const SurfaceMesh& m, Id h)
{
  return m.RotateCcw(h) == m.VertexHalfEdge[m.Origin(h)];
}

/** Newell area of each real face; 0 for degenerate faces (area <= ZeroAreaRatio * perimeter^2). */
std::vector<double> FaceAreas(const SurfaceMesh& m, const ParallelFor& parallel)
{
  std::vector<double> area(m.NumberOfRealFaces, 0.0);
  parallel(m.NumberOfRealFaces,
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        Vec3 sum = Vec3::Zero();
        double perimeter = 0.0;
        for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
        {
          const Vec3 a = PointOf(m, m.Origin(h)), b = PointOf(m, m.Target(h));
          sum += a.cross(b);
          perimeter += (b - a).norm();
        }
        const double a = 0.5 * sum.norm();
        area[f] = std::isfinite(a) && a > ZeroAreaRatio * perimeter * perimeter ? a : 0.0;
      }
    });
  return area;
}

Frames BuildFrames(const SurfaceMesh& m, const Rings& rings, const std::vector<double>& normals,
  const std::vector<double>& faceArea, const ParallelFor& parallel)
{
  Frames fr;
  const Id np = m.NumberOfPoints;
  fr.Normal.assign(3 * static_cast<size_t>(np), 0.0);
  fr.Axis.assign(3 * static_cast<size_t>(np), 0.0);
  fr.Folded.assign(np, 0);
  fr.Mass.assign(np, 0.0);
  fr.MeanEdge.assign(np, 0.0);
  parallel(np,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        if (rings.Size(v) > 0)
        {
          VertexFrame(m, rings, normals, faceArea, v, fr);
        }
      }
    });
  return fr;
}

/** Unit tangent at frame angle phi of v. */
Vec3 DirectionAt(const Frames& fr, Id v, double phi)
{
  const Vec3 n = Get3(fr.Normal, v), e1 = Get3(fr.Axis, v);
  return std::cos(phi) * e1 + std::sin(phi) * n.cross(e1);
}

/** Frame angle of the tangent direction d at v (d projected to the tangent plane). */
double FrameAngleOf(const Frames& fr, Id v, const Vec3& d)
{
  const Vec3 n = Get3(fr.Normal, v), e1 = Get3(fr.Axis, v);
  return WrapTwoPi(std::atan2(d.dot(n.cross(e1)), d.dot(e1)));
}

/** Cotan weight of the side h of a triangle: cot of the corner opposite h, clamped. */
double TriangleSideWeight(const SurfaceMesh& m, Id h)
{
  const Vec3 c = PointOf(m, m.Origin(m.Prev(h)));
  const Vec3 a = PointOf(m, m.Origin(h)) - c, b = PointOf(m, m.Target(h)) - c;
  const double s = a.cross(b).norm(), d = a.dot(b);
  const double cot = s > 0 ? d / s : (d >= 0 ? CotanClamp : -CotanClamp);
  return 0.5 * std::clamp(cot, -CotanClamp, CotanClamp);
}

/** Weight of the side h of a usable real face: cotan on triangles; on polygons
 * area / (deg / 2 |e|^2), which is the cotan weight on rectangles and equilateral triangles. */
double SideWeight(const SurfaceMesh& m, const std::vector<double>& faceArea, Id h)
{
  const Id f = m.HalfEdgeFace[h];
  if (m.IsVirtualFace(f) || !(faceArea[f] > 0))
  {
    return 0.0;
  }
  const Id deg = m.FaceOffsets[f + 1] - m.FaceOffsets[f];
  if (deg == 3)
  {
    return TriangleSideWeight(m, h);
  }
  const double len2 = (PointOf(m, m.Target(h)) - PointOf(m, m.Origin(h))).squaredNorm();
  return len2 > 0 ? std::min(CotanClamp, faceArea[f] / (0.5 * deg * len2)) : 0.0;
}

/** Per edge: the non-negative energy weight and the transport angle rho = phi(twin) -
 * phi(h) + pi of its half-edge h = EdgeHalfEdges[e][0] (from EdgeVertices[e][0] to [1]),
 * not reduced modulo 2 pi (the indices count its turns); the cross transports by
 * exp(4 i rho). */
struct EdgeData
{
  std::vector<double> Weight;
  std::vector<double> Rho;
  /** -Weight exp(4 i Rho): the matrix entry A(b, a) of the edge a -> b, one sincos per edge. */
  std::vector<Complex> Transport;
};

/** Transport angle along half-edge h (origin to target); the twin turns back by 2 pi - rho. */
double TransportAngle(const SurfaceMesh& m, const EdgeData& ed, Id h)
{
  const Id e = m.HalfEdgeEdge[h];
  return m.EdgeHalfEdges[e][0] == h ? ed.Rho[e] : TwoPi - ed.Rho[e];
}

EdgeData BuildEdges(const SurfaceMesh& m, const Frames& fr, const std::vector<double>& faceArea,
  const ParallelFor& parallel)
{
  EdgeData ed;
  const Id ne = m.NumberOfEdges();
  ed.Weight.assign(ne, 0.0);
  ed.Rho.assign(ne, 0.0);
  ed.Transport.assign(ne, Complex(0.0, 0.0));
  parallel(ne,
    [&](Id begin, Id end)
    {
      for (Id e = begin; e < end; ++e)
      {
        const Id h = m.EdgeHalfEdges[e][0];
        if (!Usable(m, m.EdgeVertices[e][0]) || h == NoId || m.HalfEdgeTwin[h] == NoId)
        {
          continue;
        }
        const double w = SideWeight(m, faceArea, h) + SideWeight(m, faceArea, m.HalfEdgeTwin[h]);
        ed.Weight[e] = std::isfinite(w) ? std::max(0.0, w) : 0.0;
        ed.Rho[e] = EdgeAngle(m, fr, m.HalfEdgeTwin[h]) - EdgeAngle(m, fr, h) + Pi;
        ed.Transport[e] = std::polar(-ed.Weight[e], N * ed.Rho[e]);
      }
    });
  return ed;
}

/** The tensor at v, its anisotropy, alignment weight and 4-direction q = exp(4 i phi_min). */
struct Alignment
{
  std::vector<Complex> Target;    ///< q per point
  std::vector<double> Raw;        ///< anisotropy before the tolerance
  std::vector<double> Weight;     ///< alpha per point
  std::vector<std::uint8_t> Flat; ///< flat points
};

Alignment BuildAlignment(const SurfaceMesh& m, const CurvatureField& curv, const Frames& fr,
  const CrossFieldOptions& o, const ParallelFor& parallel)
{
  Alignment al;
  const Id np = m.NumberOfPoints;
  al.Target.assign(np, Complex(0.0, 0.0));
  al.Raw.assign(np, 0.0);
  al.Weight.assign(np, 0.0);
  al.Flat.assign(np, 0);
  const double tol = std::clamp(o.IsotropyTolerance, 0.0, 0.999);
  parallel(np,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        const double k1 = std::abs(curv.MinCurvature[v]), k2 = std::abs(curv.MaxCurvature[v]);
        const Vec3 d = Get3(curv.MinDirection, v);
        if (!Usable(m, v) || !std::isfinite(k1 + k2) || !IsFinite(d))
        {
          continue;
        }
        al.Target[v] = std::polar(1.0, N * FrameAngleOf(fr, v, d));
        al.Flat[v] = std::max(k1, k2) * fr.MeanEdge[v] <= o.FlatTolerance ? 1 : 0;
        const double raw = al.Flat[v] ? 0.0 : std::abs(k2 - k1) / (k1 + k2);
        al.Raw[v] = raw;
        al.Weight[v] = std::max(0.0, raw - tol) / (1.0 - tol);
      }
    });
  return al;
}

/** The unknowns of one solve: the usable points of some components, in ascending id. */
struct Group
{
  std::vector<Id> Points;
  std::vector<Id> Local; ///< per mesh point: index in Points, NoId outside the group
};

Group MakeGroup(const SurfaceMesh& m, const std::vector<std::uint8_t>& inGroup)
{
  Group g;
  g.Local.assign(m.NumberOfPoints, NoId);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (Usable(m, v) && inGroup[m.VertexComponent[v]])
    {
      g.Local[v] = static_cast<Id>(g.Points.size());
      g.Points.push_back(v);
    }
  }
  return g;
}

/**
 * The Hermitian matrix A + diag(shift) of a group, built column by column: per point its
 * incident edges, A(w, v) = -w_e exp(4 i rho(v -> w)), then the diagonal. Rows within a
 * column are sorted only when asked (the Cholesky factor needs them sorted, the conjugate
 * gradient does not).
 */
template<typename Value>
Eigen::SparseMatrix<Value, Eigen::ColMajor, int> AssembleFieldMatrix(const SurfaceMesh& m,
  const Rings& rings, const EdgeData& ed, const Group& g, const std::vector<double>& shift,
  bool sorted, const ParallelFor& parallel)
{
  const Id n = static_cast<Id>(g.Points.size());
  Eigen::SparseMatrix<Value, Eigen::ColMajor, int> a(n, n);
  int* outer = a.outerIndexPtr();
  outer[0] = 0;
  for (Id j = 0; j < n; ++j)
  {
    outer[j + 1] = outer[j] + rings.Size(g.Points[j]) + 1;
  }
  a.resizeNonZeros(outer[n]);
  int* rows = a.innerIndexPtr();
  Value* values = a.valuePtr();
  parallel(n,
    [&](Id begin, Id end)
    {
      for (Id j = begin; j < end; ++j)
      {
        const Id v = g.Points[j];
        int k = outer[j];
        double diagonal = shift[j];
        for (Id r = rings.Offsets[v]; r < rings.Offsets[v + 1]; ++r, ++k)
        {
          const Id e = m.HalfEdgeEdge[rings.HalfEdges[r]];
          // -w exp(4 i rho) from EdgeVertices[e][0]; its conjugate the other way (exactly
          // polar(-w, -4 rho): cos is even and sin odd).
          const Complex t = ed.Transport[e];
          rows[k] = g.Local[rings.Targets[r]];
          values[k] = Value(m.EdgeVertices[e][0] == v ? t : std::conj(t));
          diagonal += ed.Weight[e];
        }
        rows[k] = static_cast<int>(j);
        values[k] = Value(diagonal);
        for (int i = outer[j] + 1; sorted && i <= k; ++i) // insertion sort: about 7 entries
        {
          for (int t = i; t > outer[j] && rows[t - 1] > rows[t]; --t)
          {
            std::swap(rows[t - 1], rows[t]);
            std::swap(values[t - 1], values[t]);
          }
        }
      }
    });
  return a;
}

/** The matrix by rows for ConnectionMultigrid.h: a Hermitian matrix's row i is its column
 * i conjugated. */
HermitianRows ToRows(const FloatMatrix& a)
{
  HermitianRows rows;
  rows.Offsets.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
  rows.Columns.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
  rows.Values.resize(a.nonZeros());
  for (Eigen::Index k = 0; k < a.nonZeros(); ++k)
  {
    rows.Values[k] = std::conj(a.valuePtr()[k]);
  }
  return rows;
}

/** Mean lumped mass of each component's usable points. */
std::vector<double> MeanMassPerComponent(const SurfaceMesh& m, const Frames& fr)
{
  std::vector<double> sum(m.Components.size(), 0.0), count(m.Components.size(), 0.0);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (Usable(m, v))
    {
      sum[m.VertexComponent[v]] += fr.Mass[v];
      count[m.VertexComponent[v]] += 1.0;
    }
  }
  for (size_t c = 0; c < sum.size(); ++c)
  {
    sum[c] = count[c] > 0 && sum[c] > 0 ? sum[c] / count[c] : 1.0;
  }
  return sum;
}

/** Alignment weight mu per mean vertex area; FieldAlignment 1 is a weight of 1e12. */
double AlignmentFactor(double a)
{
  a = std::clamp(a, 0.0, 1.0);
  return a >= 1.0 ? 1e12 : a / (1.0 - a);
}

/** Relative diagonal shift epsilon * m_v that keeps a singular energy (flat holonomy)
 * factorizable; far below any eigenvalue that matters. */
constexpr double RegularisingShift = 1e-10;

/** State shared by the stages of ComputeCrossField. */
struct Work
{
  const SurfaceMesh& Mesh;
  const CurvatureField& Curvature;
  const CrossFieldOptions& Options;
  ParallelFor For;
  Rings Ring;
  std::vector<double> FaceArea;
  Frames Fr;
  EdgeData Edges;
  Alignment Align;
  std::vector<double> MeanMass;
  std::vector<Complex> U;  ///< the solved field per point
  std::vector<double> Psi; ///< arg(U): the field's 4-angle per point
};

/** Per component: the mean of the diagonal energy per unit mass, for the shift scale. */
double ShiftScale(const Work& w, const Group& g)
{
  double energy = 0.0, mass = 0.0;
  for (Id v : g.Points)
  {
    mass += w.Fr.Mass[v];
  }
  for (Id e = 0; e < w.Mesh.NumberOfEdges(); ++e)
  {
    energy += g.Local[w.Mesh.EdgeVertices[e][0]] != NoId ? 2.0 * w.Edges.Weight[e] : 0.0;
  }
  return mass > 0 && energy > 0 ? energy / mass : 1.0;
}

/** Mass used in the matrices: lumped area, floored so that no row is empty. */
double FlooredMass(const Work& w, Id v)
{
  return std::max(w.Fr.Mass[v], 1e-12 * w.MeanMass[w.Mesh.VertexComponent[v]]);
}

/** Aligned solve (A + mu M_alpha + eps M) u = mu M_alpha q on the group's points. */
void SolveAligned(Work& w, const Group& g, CrossFieldDiagnostics& diagnostics)
{
  const Id n = static_cast<Id>(g.Points.size());
  if (n == 0)
  {
    return;
  }
  const double factor = AlignmentFactor(w.Options.FieldAlignment);
  const double eps = RegularisingShift * ShiftScale(w, g);
  std::vector<double> shift(n);
  ComplexVector rhs(n), guess(n);
  for (Id j = 0; j < n; ++j)
  {
    const Id v = g.Points[j];
    const double mu = factor / w.MeanMass[w.Mesh.VertexComponent[v]];
    const double align = mu * w.Fr.Mass[v] * w.Align.Weight[v];
    shift[j] = align + eps * FlooredMass(w, v);
    rhs[j] = align * w.Align.Target[v];
    guess[j] = w.Align.Target[v];
  }
  ComplexVector u;
  StageClock clock;
  if (w.Options.Solver != CrossFieldOptions::SolverType::Cholesky)
  {
    const HermitianRows a =
      ToRows(AssembleFieldMatrix<FloatComplex>(w.Mesh, w.Ring, w.Edges, g, shift, false, w.For));
    clock.Lap(CrossFieldStages::Assembly, diagnostics.Times);
    std::unique_ptr<ConnectionMultigrid> multigrid;
    if (w.Options.Solver == CrossFieldOptions::SolverType::Multigrid)
    {
      MultigridOptions mo;
      mo.For = w.For;
      multigrid = std::make_unique<ConnectionMultigrid>(a, mo);
      diagnostics.SolverLevels = multigrid->NumberOfLevels();
    }
    clock.Lap(CrossFieldStages::Hierarchy, diagnostics.Times);
    std::vector<Complex> x(guess.data(), guess.data() + n), b(rhs.data(), rhs.data() + n);
    const int limit = static_cast<int>(std::max<Id>(1000, n));
    const KrylovReport report =
      SolveHermitianCG(a, multigrid.get(), b, x, w.Options.SolverTolerance, limit, w.For);
    diagnostics.SolverIterations = report.Iterations;
    diagnostics.SolverResidual = report.RelativeResidual;
    diagnostics.SolverConverged = report.Converged;
    u = Eigen::Map<const ComplexVector>(x.data(), n);
    clock.Lap(CrossFieldStages::Solve, diagnostics.Times);
  }
  else
  {
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt(
      AssembleFieldMatrix<Complex>(w.Mesh, w.Ring, w.Edges, g, shift, true, w.For));
    u = ldlt.info() == Eigen::Success ? ComplexVector(ldlt.solve(rhs)) : guess;
    clock.Lap(CrossFieldStages::Solve, diagnostics.Times);
  }
  for (Id j = 0; j < n; ++j)
  {
    const Complex z = u[j];
    w.U[g.Points[j]] = std::isfinite(z.real()) && std::isfinite(z.imag()) ? z : guess[j];
  }
}

/** A deterministic pseudo-random unit complex number per point (power-iteration start). */
Complex StartValue(Id v)
{
  std::uint64_t x = static_cast<std::uint64_t>(v) * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull;
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 29;
  return std::polar(1.0, TwoPi * static_cast<double>(x >> 11) / 9007199254740992.0);
}

/** Per component of the group: M-norm of x, and the M-inner product <y, x>. */
void ComponentSums(const Work& w, const Group& g, const ComplexVector& x, const ComplexVector& y,
  std::vector<double>& norm2, std::vector<Complex>& inner)
{
  norm2.assign(w.Mesh.Components.size(), 0.0);
  inner.assign(w.Mesh.Components.size(), Complex(0.0, 0.0));
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    const Id v = g.Points[j], c = w.Mesh.VertexComponent[v];
    const double mass = FlooredMass(w, v);
    norm2[c] += mass * std::norm(x[j]);
    inner[c] += mass * std::conj(y[j]) * x[j];
  }
}

/** Per component: the M-norm of y - p x, p the unit phase of <x, y> (the eigenvector's
 * free rotation does not count as change). */
std::vector<double> ComponentChange(const Work& w, const Group& g, const ComplexVector& y,
  const ComplexVector& x, const std::vector<Complex>& inner)
{
  std::vector<double> change(w.Mesh.Components.size(), 0.0);
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    const Id v = g.Points[j], c = w.Mesh.VertexComponent[v];
    const double len = std::abs(inner[c]);
    const Complex p = len > 0 ? inner[c] / len : Complex(1.0, 0.0);
    change[c] += FlooredMass(w, v) * std::norm(y[j] - p * x[j]);
  }
  for (double& c : change)
  {
    c = std::sqrt(c);
  }
  return change;
}

/** Per component: the Rayleigh quotient x^H A x / x^H M x of the unshifted energy. */
void SetEigenvalues(const Work& w, const Group& g, const ComplexVector& ax, double eps,
  const ComplexVector& x, std::vector<CrossFieldComponent>& comps)
{
  std::vector<double> norm2;
  std::vector<Complex> inner;
  ComponentSums(w, g, x, x, norm2, inner);
  std::vector<double> energy(comps.size(), 0.0);
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    energy[w.Mesh.VertexComponent[g.Points[j]]] += std::real(std::conj(x[j]) * ax[j]);
  }
  for (size_t c = 0; c < comps.size(); ++c)
  {
    if (norm2[c] > 0)
    {
      comps[c].Eigenvalue = std::max(0.0, energy[c] / norm2[c] - eps);
    }
  }
}

/** The smoothest field is defined up to one rotation per component: turn it to agree best
 * with the tensor's 4-direction (raw anisotropy weights, so isotropic components follow
 * what little anisotropy they have) and store it in w.U. */
void TurnToTensor(Work& w, const Group& g, const ComplexVector& x)
{
  std::vector<Complex> agreement(w.Mesh.Components.size(), Complex(0.0, 0.0));
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    const Id v = g.Points[j];
    agreement[w.Mesh.VertexComponent[v]] +=
      w.Fr.Mass[v] * w.Align.Raw[v] * w.Align.Target[v] * std::conj(x[j]);
  }
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    const Id v = g.Points[j];
    const Complex s = agreement[w.Mesh.VertexComponent[v]];
    const double len = std::abs(s);
    w.U[v] = len > 0 && std::isfinite(len) ? x[j] * (s / len) : x[j];
  }
}

/** Scales x to unit M-norm on every component of the group (entries of a component with
 * zero norm become those of fallback). */
void NormalisePerComponent(
  const Work& w, const Group& g, ComplexVector& x, const ComplexVector& fallback)
{
  std::vector<double> norm2;
  std::vector<Complex> inner;
  ComponentSums(w, g, x, x, norm2, inner);
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    const double s = norm2[w.Mesh.VertexComponent[g.Points[j]]];
    x[j] = s > 0 ? Complex(x[j] / std::sqrt(s)) : fallback[j];
  }
}

/** Records the iteration on the components still iterating; true while any is. */
bool UpdateConvergence(const Work& w, const std::vector<double>& change, int iteration,
  std::vector<std::uint8_t>& active, std::vector<CrossFieldComponent>& comps,
  const std::vector<double>& energyDrop = std::vector<double>())
{
  bool any = false;
  for (size_t c = 0; c < comps.size(); ++c)
  {
    const bool smooth =
      comps[c].Mode == CrossFieldMode::Smoothest || comps[c].Mode == CrossFieldMode::Isotropic;
    if (active[c] && smooth)
    {
      comps[c].PowerIterations = iteration + 1;
      comps[c].Converged = change[c] < w.Options.PowerTolerance ||
        (c < energyDrop.size() && energyDrop[c] < w.Options.EnergyTolerance);
      active[c] = comps[c].Converged ? 0 : 1;
      any = any || active[c];
    }
  }
  return any;
}

/** Inverse power iteration with one factor (Knoppel Sec. 5): x <- (A + eps M)^-1 M x. */
void InverseIterationCholesky(Work& w, const Group& g, const std::vector<double>& mass,
  const std::vector<double>& shift, double eps, ComplexVector& x,
  std::vector<CrossFieldComponent>& comps)
{
  const Id n = static_cast<Id>(g.Points.size());
  const SparseMatrix a =
    AssembleFieldMatrix<Complex>(w.Mesh, w.Ring, w.Edges, g, shift, true, w.For);
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> ldlt(a);
  std::vector<std::uint8_t> active(w.Mesh.Components.size(), 1);
  std::vector<double> norm2;
  std::vector<Complex> inner;
  bool iterating = ldlt.info() == Eigen::Success;
  for (int it = 0; iterating && it < std::max(1, w.Options.MaxPowerIterations); ++it)
  {
    ComplexVector y = ldlt.solve(ComplexVector(
      x.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(mass.data(), n).cast<Complex>())));
    NormalisePerComponent(w, g, y, x);
    ComponentSums(w, g, y, x, norm2, inner);
    iterating = UpdateConvergence(w, ComponentChange(w, g, y, x, inner), it, active, comps);
    x.swap(y);
  }
  SetEigenvalues(w, g, ComplexVector(a * x), eps, x, comps);
}

/** Per component of the group: the Rayleigh quotient x^H A x / x^H M x (A shifted). */
std::vector<double> RayleighQuotients(
  const Work& w, const Group& g, const ComplexVector& x, const ComplexVector& ax)
{
  std::vector<double> energy(w.Mesh.Components.size(), 0.0), norm2;
  std::vector<Complex> inner;
  ComponentSums(w, g, x, x, norm2, inner);
  for (size_t j = 0; j < g.Points.size(); ++j)
  {
    energy[w.Mesh.VertexComponent[g.Points[j]]] += std::real(std::conj(x[j]) * ax[j]);
  }
  for (size_t c = 0; c < energy.size(); ++c)
  {
    energy[c] = norm2[c] > 0 && energy[c] > 0 ? energy[c] / norm2[c] : 0.0;
  }
  return energy;
}

/**
 * The same inverse power iteration with each solve a multigrid conjugate gradient started at
 * x / lambda (lambda the component's Rayleigh quotient): the exact next iterate when x is an
 * eigenvector, so the solves get cheaper as the iteration converges. The solves reach
 * PowerTolerance / 10 in relative residual, below the change the iteration stops at.
 */
constexpr int CoarseIterations = 200;
constexpr double InnerReduction = 0.01;

void InverseIterationMultigrid(Work& w, const Group& g, const std::vector<double>& mass,
  const std::vector<double>& shift, double eps, ComplexVector& x,
  std::vector<CrossFieldComponent>& comps, CrossFieldDiagnostics& diagnostics)
{
  const Id n = static_cast<Id>(g.Points.size());
  const HermitianRows a =
    ToRows(AssembleFieldMatrix<FloatComplex>(w.Mesh, w.Ring, w.Edges, g, shift, false, w.For));
  MultigridOptions mo;
  mo.For = w.For;
  const ConnectionMultigrid multigrid(a, mo);
  diagnostics.SolverLevels = std::max(diagnostics.SolverLevels, multigrid.NumberOfLevels());
  std::vector<std::uint8_t> active(w.Mesh.Components.size(), 1);
  std::vector<double> norm2;
  std::vector<Complex> inner;
  std::vector<Complex> xs(x.data(), x.data() + n), ys(n), b(n), ax(n);
  std::vector<int> label(n);
  for (Id j = 0; j < n; ++j)
  {
    label[j] = static_cast<int>(w.Mesh.VertexComponent[g.Points[j]]);
  }
  multigrid.CoarseEigenvector(mass, label, CoarseIterations, xs);
  x = Eigen::Map<const ComplexVector>(xs.data(), n);
  NormalisePerComponent(w, g, x, Eigen::Map<const ComplexVector>(xs.data(), n));
  std::copy(x.data(), x.data() + n, xs.begin());
  const int limit = static_cast<int>(std::max<Id>(1000, n));
  MultiplyHermitian(a, xs.data(), ax.data(), w.For);
  std::vector<double> lambda =
    RayleighQuotients(w, g, x, Eigen::Map<const ComplexVector>(ax.data(), n));
  bool iterating = true;
  for (int it = 0; iterating && it < std::max(1, w.Options.MaxPowerIterations); ++it)
  {
    double bb = 0.0, rr = 0.0; // |b|^2 and the start's |b - A y|^2 (A y = A x / lambda)
    for (Id j = 0; j < n; ++j)
    {
      const double l = lambda[w.Mesh.VertexComponent[g.Points[j]]];
      b[j] = mass[j] * xs[j];
      ys[j] = l > 0 ? xs[j] / l : xs[j];
      bb += std::norm(b[j]);
      rr += std::norm(b[j] - (l > 0 ? ax[j] / l : ax[j]));
    }
    // Inexact inverse iteration: each solve cuts its start's residual by InnerReduction.
    const double start = bb > 0 ? std::sqrt(rr / bb) : 0.0;
    const double tol = std::max(w.Options.SolverTolerance, InnerReduction * start);
    const KrylovReport r = SolveHermitianCG(a, &multigrid, b, ys, tol, limit, w.For);
    diagnostics.SolverIterations += r.Iterations;
    diagnostics.SolverResidual = r.RelativeResidual; // the last solve's
    ComplexVector y = Eigen::Map<const ComplexVector>(ys.data(), n);
    NormalisePerComponent(w, g, y, x);
    std::copy(y.data(), y.data() + n, ys.begin());
    MultiplyHermitian(a, ys.data(), ax.data(), w.For);
    const std::vector<double> next =
      RayleighQuotients(w, g, y, Eigen::Map<const ComplexVector>(ax.data(), n));
    std::vector<double> drop(next.size(), 0.0);
    for (size_t c = 0; c < next.size(); ++c)
    {
      drop[c] = next[c] > 0 ? (lambda[c] - next[c]) / next[c] : 0.0;
    }
    ComponentSums(w, g, y, x, norm2, inner);
    iterating = UpdateConvergence(w, ComponentChange(w, g, y, x, inner), it, active, comps, drop);
    lambda = next;
    x.swap(y);
    std::copy(x.data(), x.data() + n, xs.begin());
  }
  MultiplyHermitian(a, xs.data(), ax.data(), w.For);
  SetEigenvalues(w, g, Eigen::Map<const ComplexVector>(ax.data(), n), eps, x, comps);
}

/** The smoothest field of each component of the group (Knoppel Sec. 5): the smallest
 * eigenvector of A x = lambda M x by inverse power iteration, normalised per component,
 * until every component moved by less than PowerTolerance; then turned to the tensor. */
void SolveSmoothest(Work& w, const Group& g, std::vector<CrossFieldComponent>& comps,
  CrossFieldDiagnostics& diagnostics)
{
  const Id n = static_cast<Id>(g.Points.size());
  if (n == 0)
  {
    return;
  }
  const double eps = RegularisingShift * ShiftScale(w, g);
  std::vector<double> shift(n), mass(n);
  ComplexVector x(n);
  for (Id j = 0; j < n; ++j)
  {
    mass[j] = FlooredMass(w, g.Points[j]);
    shift[j] = eps * mass[j];
    x[j] = StartValue(g.Points[j]);
  }
  NormalisePerComponent(w, g, x, x);
  if (w.Options.Solver == CrossFieldOptions::SolverType::Cholesky)
  {
    InverseIterationCholesky(w, g, mass, shift, eps, x, comps);
  }
  else
  {
    InverseIterationMultigrid(w, g, mass, shift, eps, x, comps, diagnostics);
  }
  TurnToTensor(w, g, x);
}

/** The two lines of the cross at v (frame angles psi / 4 and psi / 4 + pi / 2), and which
 * one the tensor calls "min": 0 or 1, or -1 when it cannot tell them apart. */
struct CrossLines
{
  std::vector<double> Angle; ///< frame angle of line 0 per point
  std::vector<int> Label;    ///< 0 or 1 once chosen, -1 before
};

/** |normal curvature| of the vertex tensor along d, from its principal frame. */
double TensorMagnitude(const CurvatureField& curv, Id v, const Vec3& d)
{
  const double a = d.dot(Get3(curv.MinDirection, v)), b = d.dot(Get3(curv.MaxDirection, v));
  return std::abs(curv.MinCurvature[v] * a * a + curv.MaxCurvature[v] * b * b);
}

/** Raw score of line 0 per point: (|II(line 1)| - |II(line 0)|) / (|k1| + |k2|) in
 * [-1, 1], positive when line 0 has the smaller |curvature|; 0 on flat points. */
CrossLines RawScores(const Work& w, std::vector<double>& score)
{
  const SurfaceMesh& m = w.Mesh;
  CrossLines lines;
  lines.Angle.assign(m.NumberOfPoints, 0.0);
  lines.Label.assign(m.NumberOfPoints, -1);
  score.assign(m.NumberOfPoints, 0.0);
  w.For(m.NumberOfPoints,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        if (!Usable(m, v))
        {
          continue;
        }
        const double phi = WrapTwoPi(w.Psi[v] / N);
        lines.Angle[v] = phi;
        const double k1 = std::abs(w.Curvature.MinCurvature[v]);
        const double k2 = std::abs(w.Curvature.MaxCurvature[v]);
        if (w.Align.Flat[v] || !(k1 + k2 > 0) || !std::isfinite(k1 + k2))
        {
          continue;
        }
        const double c0 = TensorMagnitude(w.Curvature, v, DirectionAt(w.Fr, v, phi));
        const double c1 = TensorMagnitude(w.Curvature, v, DirectionAt(w.Fr, v, phi + 0.5 * Pi));
        score[v] = std::clamp((c1 - c0) / (k1 + k2), -1.0, 1.0);
      }
    });
  return lines;
}

/**
 * Which line is "min" is decided on the score smoothed by the field's own energy: line 0 at
 * one end of an edge meets line (jump mod 2) at the other, so the score changes sign across
 * edges of odd jump (a Z/2 connection). LabelSweeps Jacobi sweeps of that energy (data
 * weight of the field's FieldAlignment, at least LabelAlignmentFloor) average the score over
 * a few rings, so that noisy tensors do not flip lines point by point.
 */
constexpr double LabelAlignmentFloor = 0.1;
constexpr int LabelSweeps = 8;

/** The label energy's couplings, gathered once for all sweeps: per ring entry the edge
 * weight, negated across odd jumps (w (-x) = (-w) x exactly), and per point the data term
 * and the total weight (summed in ring order, as a sweep would). */
struct LabelCouplings
{
  std::vector<double> Signed; ///< per ring entry
  std::vector<double> Data;   ///< per point: the data weight
  std::vector<double> Total;  ///< per point: Data + the ring's weights
};

LabelCouplings GatherLabelCouplings(
  const Work& w, const std::vector<int>& jump, const std::vector<double>& data)
{
  const SurfaceMesh& m = w.Mesh;
  LabelCouplings c;
  c.Signed.resize(w.Ring.HalfEdges.size());
  c.Data = data;
  c.Total.resize(m.NumberOfPoints);
  w.For(m.NumberOfPoints,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        double weight = data[v];
        for (Id r = w.Ring.Offsets[v]; r < w.Ring.Offsets[v + 1]; ++r)
        {
          const Id e = m.HalfEdgeEdge[w.Ring.HalfEdges[r]];
          c.Signed[r] = (jump[e] & 1) ? -w.Edges.Weight[e] : w.Edges.Weight[e];
          weight += w.Edges.Weight[e];
        }
        c.Total[v] = weight;
      }
    });
  return c;
}

/** One Jacobi sweep of the label energy at every point: the data term pulls the score to
 * its raw value, each edge to the neighbour's score, negated across odd jumps. */
void LabelSweep(const Work& w, const LabelCouplings& c, const std::vector<double>& raw,
  const std::vector<double>& from, std::vector<double>& to)
{
  w.For(w.Mesh.NumberOfPoints,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        double sum = c.Data[v] * raw[v];
        for (Id r = w.Ring.Offsets[v]; r < w.Ring.Offsets[v + 1]; ++r)
        {
          sum += c.Signed[r] * from[w.Ring.Targets[r]];
        }
        to[v] = c.Total[v] > 0 ? sum / c.Total[v] : raw[v];
      }
    });
}

CrossLines DecideLines(const Work& w, const std::vector<int>& jump)
{
  const SurfaceMesh& m = w.Mesh;
  std::vector<double> score;
  CrossLines lines = RawScores(w, score);
  const double factor = AlignmentFactor(std::max(w.Options.FieldAlignment, LabelAlignmentFloor));
  std::vector<double> data(m.NumberOfPoints, 0.0);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    const Id c = m.VertexComponent[v];
    data[v] = w.Ring.Size(v) > 0 && !w.Align.Flat[v] ? factor * w.Fr.Mass[v] / w.MeanMass[c] : 0.0;
  }
  const LabelCouplings couplings = GatherLabelCouplings(w, jump, data);
  std::vector<double> smooth(score), next(score.size());
  for (int sweep = 0; sweep < LabelSweeps; ++sweep)
  {
    LabelSweep(w, couplings, score, smooth, next);
    smooth.swap(next);
  }
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (w.Ring.Size(v) > 0 && std::abs(smooth[v]) > w.Options.IsotropyTolerance)
    {
      lines.Label[v] = smooth[v] > 0 ? 0 : 1;
    }
  }
  return lines;
}

/** Sign-free distance of two line angles (mod pi), in [0, pi / 2]. */
double LineDistance(double a, double b)
{
  const double d = std::fmod(std::abs(a - b), Pi);
  return std::min(d, Pi - d);
}

/** Breadth-first combing of the undecided points from the decided ones (ascending ids),
 * then from the lowest undecided id of each component that has no decided point. */
void CombUndecided(const Work& w, CrossLines& lines)
{
  const SurfaceMesh& m = w.Mesh;
  std::vector<Id> queue;
  queue.reserve(m.NumberOfPoints);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (lines.Label[v] >= 0)
    {
      queue.push_back(v);
    }
  }
  size_t head = 0;
  Id seed = 0;
  while (true)
  {
    for (; head < queue.size(); ++head)
    {
      const Id v = queue[head];
      const double minLine = lines.Angle[v] + 0.5 * Pi * lines.Label[v];
      for (const Id* h = w.Ring.Begin(v); h != w.Ring.End(v); ++h)
      {
        const Id t = m.Target(*h);
        if (lines.Label[t] < 0)
        {
          const double moved = minLine + TransportAngle(m, w.Edges, *h);
          const double d0 = LineDistance(lines.Angle[t], moved);
          const double d1 = LineDistance(lines.Angle[t] + 0.5 * Pi, moved);
          lines.Label[t] = d0 <= d1 ? 0 : 1;
          queue.push_back(t);
        }
      }
    }
    while (seed < m.NumberOfPoints && (lines.Label[seed] >= 0 || w.Ring.Size(seed) == 0))
    {
      ++seed;
    }
    if (seed == m.NumberOfPoints)
    {
      return;
    }
    lines.Label[seed] = 0; // a component without a decided point: its lowest id starts
    queue.push_back(seed);
  }
}

/** Min / max directions of every point: the chosen line of the cross, and N x min. Points
 * outside the field keep the tensor's frame. */
void WriteDirections(const Work& w, const CrossLines& lines, CrossField& out)
{
  const SurfaceMesh& m = w.Mesh;
  w.For(m.NumberOfPoints,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        if (!Usable(m, v))
        {
          continue;
        }
        const double phi = lines.Angle[v] + 0.5 * Pi * std::max(0, lines.Label[v]);
        const Vec3 d = DirectionAt(w.Fr, v, phi).normalized();
        Set3(out.MinDirection, v, d);
        Set3(out.MaxDirection, v, Get3(w.Fr.Normal, v).cross(d).normalized());
      }
    });
}

/** Per edge: the integer jump of the field's 4-angle against the transport, for the
 * half-edge EdgeHalfEdges[e][0]; its twin's jump is N minus it (so the two agree). */
std::vector<int> EdgeJumps(const Work& w)
{
  const SurfaceMesh& m = w.Mesh;
  std::vector<int> jump(m.NumberOfEdges(), 0);
  w.For(m.NumberOfEdges(),
    [&](Id begin, Id end)
    {
      for (Id e = begin; e < end; ++e)
      {
        const Id a = m.EdgeVertices[e][0], b = m.EdgeVertices[e][1];
        const Id h = m.EdgeHalfEdges[e][0];
        if (!Usable(m, a) || h == NoId)
        {
          continue;
        }
        const double x = w.Psi[b] - w.Psi[a] - N * w.Edges.Rho[e];
        jump[e] = -static_cast<int>(std::floor(x / TwoPi + 0.5));
      }
    });
  return jump;
}

/** I_f = sum_h k_h + N (C_f - deg_f + 1), in quarter turns, for every face of a usable
 * component (virtual faces included). */
void FaceIndices(const Work& w, const std::vector<int>& jump, CrossField& out)
{
  const SurfaceMesh& m = w.Mesh;
  out.FaceIndex.assign(m.NumberOfFaces(), 0);
  w.For(m.NumberOfFaces(),
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        if (!m.Components[m.FaceComponent[f]].Valid())
        {
          continue;
        }
        int index = 0;
        for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
        {
          const Id e = m.HalfEdgeEdge[h];
          index += m.EdgeHalfEdges[e][0] == h ? jump[e] : N - jump[e];
          index += FrameWraps(m, h) ? N : 0;
        }
        out.FaceIndex[f] = index - N * (m.FaceOffsets[f + 1] - m.FaceOffsets[f] - 1);
      }
    });
}

/** Per component sums, singular faces and points. */
void Summarize(const Work& w, CrossField& out)
{
  const SurfaceMesh& m = w.Mesh;
  out.SingularPoints.assign(m.NumberOfPoints, 0);
  for (Id f = 0; f < m.NumberOfFaces(); ++f)
  {
    CrossFieldComponent& c = out.Components[m.FaceComponent[f]];
    if (m.IsVirtualFace(f))
    {
      c.BoundaryIndexSum += out.FaceIndex[f];
      continue;
    }
    c.IndexSum += out.FaceIndex[f];
    if (out.FaceIndex[f] != 0)
    {
      ++c.SingularFaces;
      for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
      {
        out.SingularPoints[m.Origin(h)] = 1;
      }
    }
  }
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    const ComponentInfo& ci = m.Components[c];
    out.Components[c].ExpectedIndexSum = ci.Valid() ? N * (2 - 2 * static_cast<int>(ci.Genus)) : 0;
  }
}

/** |u| over the component's root mean square (lumped-mass weighted). */
void WriteStrength(const Work& w, CrossField& out)
{
  const SurfaceMesh& m = w.Mesh;
  std::vector<double> sum(m.Components.size(), 0.0), mass(m.Components.size(), 0.0);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (Usable(m, v))
    {
      sum[m.VertexComponent[v]] += w.Fr.Mass[v] * std::norm(w.U[v]);
      mass[m.VertexComponent[v]] += w.Fr.Mass[v];
    }
  }
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (Usable(m, v))
    {
      const Id c = m.VertexComponent[v];
      const double rms = mass[c] > 0 ? std::sqrt(sum[c] / mass[c]) : 0.0;
      out.FieldStrength[v] = rms > 0 ? std::abs(w.U[v]) / rms : 0.0;
      out.AlignmentWeight[v] = w.Align.Weight[v];
    }
  }
}

/** Counts and first ids (points: point ids; faces: input cell ids; components: ids). */
void Diagnose(const Work& w, CrossField& out)
{
  const SurfaceMesh& m = w.Mesh;
  CrossFieldDiagnostics& d = out.Diagnostics;
  for (Id f = 0; f < m.NumberOfRealFaces; ++f)
  {
    if (m.Components[m.FaceComponent[f]].Valid() && !(w.FaceArea[f] > 0))
    {
      d.ZeroAreaFaces.Add(m.FaceSource[f]);
    }
  }
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (m.VertexComponent[v] == NoId)
    {
      d.IsolatedPoints.Add(v);
    }
    else if (Usable(m, v))
    {
      if (w.Align.Flat[v])
      {
        d.FlatPoints.Add(v);
      }
      if (w.Fr.Folded[v])
      {
        d.FoldedPoints.Add(v);
      }
    }
  }
  for (size_t c = 0; c < out.Components.size(); ++c)
  {
    const CrossFieldComponent& cc = out.Components[c];
    if (cc.Mode == CrossFieldMode::Skipped)
    {
      d.SkippedComponents.Add(static_cast<Id>(c));
    }
    if (cc.Mode == CrossFieldMode::Isotropic)
    {
      d.IsotropicComponents.Add(static_cast<Id>(c));
    }
    if (!cc.Converged)
    {
      d.UnconvergedComponents.Add(static_cast<Id>(c));
    }
  }
}

/** Aligned where the option and the component's anisotropy allow it, else smoothest. */
std::vector<CrossFieldComponent> ChooseModes(const Work& w)
{
  const SurfaceMesh& m = w.Mesh;
  std::vector<CrossFieldComponent> comps(m.Components.size());
  std::vector<double> weight(m.Components.size(), 0.0);
  for (Id v = 0; v < m.NumberOfPoints; ++v)
  {
    if (Usable(m, v))
    {
      weight[m.VertexComponent[v]] += w.Fr.Mass[v] * w.Align.Weight[v];
    }
  }
  for (size_t c = 0; c < comps.size(); ++c)
  {
    comps[c].Mode = !m.Components[c].Valid() ? CrossFieldMode::Skipped
      : !(w.Options.FieldAlignment > 0)      ? CrossFieldMode::Smoothest
      : !(weight[c] > 0)                     ? CrossFieldMode::Isotropic
                                             : CrossFieldMode::Aligned;
  }
  return comps;
}

/** The tensor's own frame (or the default frame) everywhere, finite. */
void InitialiseOutput(
  const SurfaceMesh& m, const CurvatureField& curv, bool sizesOk, CrossField& out)
{
  const Id np = m.NumberOfPoints;
  out.MinDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.MaxDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.FieldStrength.assign(np, 0.0);
  out.AlignmentWeight.assign(np, 0.0);
  out.FaceIndex.assign(m.NumberOfFaces(), 0);
  out.SingularPoints.assign(np, 0);
  out.Components.assign(m.Components.size(), CrossFieldComponent());
  for (Id v = 0; v < np; ++v)
  {
    const Vec3 a = sizesOk ? Get3(curv.MinDirection, v) : Vec3(1, 0, 0);
    const Vec3 b = sizesOk ? Get3(curv.MaxDirection, v) : Vec3(0, 1, 0);
    const bool ok = IsFinite(a) && IsFinite(b) && a.norm() > 0.5 && b.norm() > 0.5;
    Set3(out.MinDirection, v, ok ? a : Vec3(1, 0, 0));
    Set3(out.MaxDirection, v, ok ? b : Vec3(0, 1, 0));
  }
}

bool SizesMatch(const SurfaceMesh& m, const CurvatureField& curv)
{
  const size_t np = static_cast<size_t>(m.NumberOfPoints);
  return curv.Normals.size() == 3 * np && curv.MinDirection.size() == 3 * np &&
    curv.MaxDirection.size() == 3 * np && curv.MinCurvature.size() == np &&
    curv.MaxCurvature.size() == np && m.VertexComponent.size() == np &&
    m.VertexHalfEdge.size() == np;
}

/** Last line of defence: a non-finite direction becomes the default frame. */
void EnforceFinite(CrossField& out)
{
  for (size_t v = 0; v < out.FieldStrength.size(); ++v)
  {
    const Id p = static_cast<Id>(v);
    if (!IsFinite(Get3(out.MinDirection, p)) || !IsFinite(Get3(out.MaxDirection, p)))
    {
      Set3(out.MinDirection, p, Vec3(1, 0, 0));
      Set3(out.MaxDirection, p, Vec3(0, 1, 0));
    }
    out.FieldStrength[v] = std::isfinite(out.FieldStrength[v]) ? out.FieldStrength[v] : 0.0;
  }
}

} // namespace

std::vector<std::string> CrossFieldDiagnostics::Describe() const
{
  std::vector<std::string> lines;
  auto add = [&](const DiagnosticCount& c, const char* what, const char* first, const char* effect)
  {
    if (c.Count > 0)
    {
      std::ostringstream s;
      s << c.Count << " " << what << " (first: " << first << " " << c.FirstId << "): " << effect;
      lines.push_back(s.str());
    }
  };
  if (!this->Problem.empty())
  {
    lines.push_back(this->Problem);
  }
  add(this->ZeroAreaFaces, "zero-area faces", "input cell",
    "no weight and no area in the field energy; the field is interpolated across them");
  add(this->IsolatedPoints, "points in no face", "point", "they keep the tensor's frame");
  add(this->FlatPoints, "flat points", "point",
    "no curvature direction there; the field is interpolated smoothly");
  add(this->IsotropicComponents, "components without anisotropy", "component",
    "no principal direction anywhere; they get the smoothest cross field, and their points "
    "are marked flat (Singular) so that direction weights make them hubs");
  add(this->SkippedComponents, "invalid components (non-manifold, non-orientable or non-finite)",
    "component", "no cross field there; they keep the tensor's frame and have no indices");
  add(this->FoldedPoints, "points whose edge ring folds over in their tangent plane", "point",
    "the normal disagrees with the faces there, so the field's transport is unreliable");
  add(this->UnconvergedComponents, "components where the smoothest field did not converge",
    "component", "raise MaxPowerIterations for a smoother field");
  if (!this->SolverConverged)
  {
    lines.push_back("the conjugate gradient stopped after " +
      std::to_string(this->SolverIterations) +
      " iterations above SolverTolerance; the field is approximate (try the Cholesky solver)");
  }
  return lines;
}

CrossFieldFrames ComputeCrossFieldFrames(
  const SurfaceMesh& m, const std::vector<double>& normals, const ParallelFor& parallel)
{
  CrossFieldFrames frames;
  frames.FrameAngle.assign(m.NumberOfHalfEdges(), 0.0);
  frames.FrameWraps.assign(m.NumberOfHalfEdges(), 0);
  if (normals.size() != 3 * static_cast<size_t>(m.NumberOfPoints))
  {
    return frames;
  }
  const ParallelFor For = parallel ? parallel : ParallelFor(SerialFor);
  const Rings rings = BuildRings(m, For);
  const Frames fr = BuildFrames(m, rings, normals, FaceAreas(m, For), For);
  For(m.NumberOfHalfEdges(),
    [&](Id begin, Id end)
    {
      for (Id h = begin; h < end; ++h)
      {
        if (rings.Size(m.Origin(h)) > 0)
        {
          frames.FrameAngle[h] = EdgeAngle(m, fr, h);
          frames.FrameWraps[h] = FrameWraps(m, h) ? 1 : 0;
        }
      }
    });
  return frames;
}

CrossField ComputeCrossField(
  const SurfaceMesh& mesh, const CurvatureField& curvature, const CrossFieldOptions& options)
{
  CrossField out;
  const bool sizesOk = SizesMatch(mesh, curvature);
  InitialiseOutput(mesh, curvature, sizesOk, out);
  if (!sizesOk)
  {
    out.Diagnostics.Problem = "the curvature field does not have one entry per mesh point: "
                              "compute it on the same points";
    return out;
  }
  Work w{ mesh, curvature, options, options.For ? options.For : ParallelFor(SerialFor), {}, {}, {},
    {}, {}, {}, {}, {} };
  StageTimes& times = out.Diagnostics.Times;
  StageClock clock;
  w.Ring = BuildRings(mesh, w.For);
  w.FaceArea = FaceAreas(mesh, w.For);
  w.Fr = BuildFrames(mesh, w.Ring, curvature.Normals, w.FaceArea, w.For);
  clock.Lap(CrossFieldStages::Geometry, times);
  w.Edges = BuildEdges(mesh, w.Fr, w.FaceArea, w.For);
  w.Align = BuildAlignment(mesh, curvature, w.Fr, options, w.For);
  w.MeanMass = MeanMassPerComponent(mesh, w.Fr);
  w.U.assign(mesh.NumberOfPoints, Complex(0.0, 0.0));
  out.Components = ChooseModes(w);
  std::vector<std::uint8_t> aligned(mesh.Components.size(), 0), smooth(aligned);
  for (size_t c = 0; c < aligned.size(); ++c)
  {
    aligned[c] = out.Components[c].Mode == CrossFieldMode::Aligned ? 1 : 0;
    smooth[c] = out.Components[c].Mode == CrossFieldMode::Smoothest ||
        out.Components[c].Mode == CrossFieldMode::Isotropic
      ? 1
      : 0;
  }
  const Group alignedGroup = MakeGroup(mesh, aligned), smoothGroup = MakeGroup(mesh, smooth);
  clock.Lap(CrossFieldStages::Connection, times);
  SolveAligned(w, alignedGroup, out.Diagnostics);
  clock.Restart();
  SolveSmoothest(w, smoothGroup, out.Components, out.Diagnostics);
  if (!smoothGroup.Points.empty())
  {
    clock.Lap(CrossFieldStages::Solve, times);
  }
  w.Psi.assign(mesh.NumberOfPoints, 0.0);
  w.For(mesh.NumberOfPoints,
    [&](Id begin, Id end)
    {
      for (Id v = begin; v < end; ++v)
      {
        w.Psi[v] = std::arg(w.U[v]);
      }
    });
  const std::vector<int> jump = EdgeJumps(w);
  CrossLines lines = DecideLines(w, jump);
  CombUndecided(w, lines);
  WriteDirections(w, lines, out);
  clock.Lap(CrossFieldStages::Labels, times);
  FaceIndices(w, jump, out);
  Summarize(w, out);
  WriteStrength(w, out);
  Diagnose(w, out);
  EnforceFinite(out);
  clock.Lap(CrossFieldStages::Indices, times);
  return out;
}

} // namespace curvaturecycles
