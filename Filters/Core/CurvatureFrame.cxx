// SPDX-License-Identifier: BSD-3-Clause
#include "CurvatureFrame.h"
#include "CrossField.h"
#include "SurfaceMesh.h"
#include "Vec3Arrays.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <type_traits>
#include <utility>

namespace curvaturecycles
{
namespace
{
using Mat3 = Eigen::Matrix3d;

constexpr double Pi = 3.14159265358979323846;

/** Corner after / before corner i of an n-gon (no integer division in the hot loops). */
Id NextCorner(Id i, Id n)
{
  return i + 1 < n ? i + 1 : 0;
}
Id PrevCorner(Id i, Id n)
{
  return i > 0 ? i - 1 : n - 1;
}

/** A deterministic unit tangent: the coordinate axis least aligned with n, made orthogonal. */
Vec3 AnyTangent(const Vec3& n)
{
  Vec3 a = Vec3::Zero();
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(n[i]) < std::abs(n[k]))
    {
      k = i;
    }
  }
  a[k] = 1.0;
  return (a - a.dot(n) * n).normalized();
}

/** Projects t into the plane orthogonal to n; falls back to AnyTangent when t ~ n. */
Vec3 TangentPart(const Vec3& t, const Vec3& n)
{
  Vec3 p = t - t.dot(n) * n;
  double len = p.norm();
  return (len > 1e-12 && std::isfinite(len)) ? Vec3(p / len) : AnyTangent(n);
}

/**
 * An allocator that default-initialises (leaves numbers unset) where std::allocator zeroes.
 * For the face-sized scratch arrays that a parallel loop then writes entry by entry: that
 * loop becomes the first touch of the fresh pages, so the page faults (about 15 us each in
 * the benchmark VM, most of these arrays' cost) are shared by the threads instead of paid
 * by one serial zero-fill.
 */
template<typename T>
struct FirstTouchAllocator : std::allocator<T>
{
  template<typename U>
  struct rebind
  {
    using other = FirstTouchAllocator<U>;
  };
  FirstTouchAllocator() = default;
  template<typename U>
  FirstTouchAllocator(const FirstTouchAllocator<U>&) noexcept
  {
  }
  template<typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template<typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/** A face-sized array whose every entry the filling loop writes (see FirstTouchAllocator). */
template<typename T>
using ScratchArray = std::vector<T, FirstTouchAllocator<T>>;

/** Per-face Newell normal (unit), area and usability. */
struct FaceGeometry
{
  ScratchArray<double> Normal;
  ScratchArray<double> Area;
  ScratchArray<std::uint8_t> Valid;
};

bool ComputeOneFace(const PolygonSoup& soup, Id f, Vec3& normal, double& area)
{
  const Id begin = soup.Offsets[f];
  const Id n = soup.Offsets[f + 1] - begin;
  const Id np = soup.NumberOfPoints();
  if (n < 3)
  {
    return false;
  }
  Vec3 sum = Vec3::Zero();
  double perimeter2 = 0.0;
  for (Id i = 0; i < n; ++i)
  {
    const Id a = soup.Connectivity[begin + i];
    const Id b = soup.Connectivity[begin + NextCorner(i, n)];
    if (a < 0 || a >= np || b < 0 || b >= np)
    {
      return false;
    }
    const Vec3 pa = Get3(soup.Points, a), pb = Get3(soup.Points, b);
    sum += pa.cross(pb);
    perimeter2 += (pb - pa).squaredNorm();
  }
  area = 0.5 * sum.norm();
  // Zero area relative to the face's own size: scale-free, so tiny models still work.
  if (!std::isfinite(area) || !std::isfinite(perimeter2) || area <= 1e-12 * perimeter2)
  {
    return false;
  }
  normal = sum.normalized();
  return true;
}

FaceGeometry ComputeFaceGeometry(const PolygonSoup& soup, const ParallelFor& parallel)
{
  const Id nf = soup.NumberOfFaces();
  FaceGeometry g;
  g.Normal.resize(3 * static_cast<size_t>(nf));
  g.Area.resize(nf);
  g.Valid.resize(nf);
  parallel(nf,
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        Vec3 normal;
        double area = 0.0;
        const bool valid = ComputeOneFace(soup, f, normal, area);
        Set3(g.Normal, f, valid ? normal : Vec3::Zero());
        g.Area[f] = valid ? area : 0.0;
        g.Valid[f] = valid ? 1 : 0;
      }
    });
  return g;
}

/** Position of point p in face f (first occurrence). */
Id CornerOf(const PolygonSoup& soup, Id f, Id p)
{
  for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
  {
    if (soup.Connectivity[c] == p)
    {
      return c - soup.Offsets[f];
    }
  }
  return NoId;
}

/** Max 1999 corner weight sin(angle) / (|a| |b|): exact normals on spheres. */
double MaxCornerWeight(const PolygonSoup& soup, Id f, Id corner)
{
  const Id begin = soup.Offsets[f];
  const Id n = soup.Offsets[f + 1] - begin;
  const Vec3 p = Get3(soup.Points, soup.Connectivity[begin + corner]);
  const Vec3 a = Get3(soup.Points, soup.Connectivity[begin + NextCorner(corner, n)]) - p;
  const Vec3 b = Get3(soup.Points, soup.Connectivity[begin + PrevCorner(corner, n)]) - p;
  const double la2 = a.squaredNorm(), lb2 = b.squaredNorm();
  if (la2 <= 0.0 || lb2 <= 0.0)
  {
    return 0.0;
  }
  return a.cross(b).norm() / (la2 * lb2);
}

/** Unit eigenvector of the largest eigenvalue of Q (sign-free mean normal). */
Vec3 DominantEigenvector(const Mat3& q)
{
  Eigen::SelfAdjointEigenSolver<Mat3> eig(q);
  return eig.eigenvectors().col(2).normalized();
}

/** Area-weighted covariance of the valid face normals around p (the last-resort normal). */
Mat3 RingNormalCovariance(const VertexFaces& vf, const FaceGeometry& g, Id p)
{
  Mat3 q = Mat3::Zero();
  for (Id k = vf.Offsets[p]; k < vf.Offsets[p + 1]; ++k)
  {
    const Id f = vf.Faces[k];
    if (g.Valid[f])
    {
      const Vec3 nf = Get3(g.Normal, f);
      q += g.Area[f] * nf * nf.transpose();
    }
  }
  return q;
}

/** Vertex normal from Max-weighted corner normals, falling back to area weights and then to
 * the normal covariance; false when the point has no usable face. */
bool ComputeOneNormal(
  const PolygonSoup& soup, const VertexFaces& vf, const FaceGeometry& g, Id p, Vec3& normal)
{
  Vec3 byMax = Vec3::Zero(), byArea = Vec3::Zero();
  bool any = false;
  for (Id k = vf.Offsets[p]; k < vf.Offsets[p + 1]; ++k)
  {
    const Id f = vf.Faces[k];
    if (!g.Valid[f])
    {
      continue;
    }
    any = true;
    const Vec3 nf = Get3(g.Normal, f);
    byMax += MaxCornerWeight(soup, f, CornerOf(soup, f, p)) * nf;
    byArea += g.Area[f] * nf;
  }
  if (!any)
  {
    return false;
  }
  // Max weights can cancel on folded corners; area weights and then Q's dominant axis are
  // the fallbacks, so sharp features still get a finite normal.
  if (IsFinite(byMax) && byMax.norm() > 1e-9 * byMax.lpNorm<1>() && byMax.norm() > 0)
  {
    normal = byMax.normalized();
  }
  else if (byArea.norm() > 1e-9 * byArea.lpNorm<1>() && byArea.norm() > 0)
  {
    normal = byArea.normalized();
  }
  else
  {
    // Rare (folded or cancelling corners): the covariance is only built here.
    normal = DominantEigenvector(RingNormalCovariance(vf, g, p));
  }
  return IsFinite(normal);
}

/** The tangent frame (u, v = n x u) of a point with unit normal n. Recomputed where needed
 * instead of stored: two 3-vectors per point of fresh memory cost more than the few flops. */
void VertexFrame(const Vec3& n, Vec3& u, Vec3& v)
{
  u = AnyTangent(n);
  v = n.cross(u);
}

/** Per-face tensor: frame vector T (B = N x T) and components (ku, kuv, kv). T is stored
 * (unlike the vertex frame): recomputing it per corner costs a normalisation each, measured
 * slower than the extra face-sized array even where fresh pages are expensive. */
struct FaceTensors
{
  ScratchArray<double> T;
  ScratchArray<double> K;
  ScratchArray<std::uint8_t> Valid;
};

/**
 * Rusinkiewicz 2004, per face: the symmetric II minimising sum_i |II e_i - dn_i|^2 over the
 * polygon sides e_i, where dn_i is the change of the vertex normal along the side.
 */
bool FitFaceTensor(const PolygonSoup& soup, const std::vector<double>& normals, const Vec3& nf,
  Id f, Vec3& t, Vec3& k)
{
  const Id begin = soup.Offsets[f];
  const Id n = soup.Offsets[f + 1] - begin;
  const Vec3 p0 = Get3(soup.Points, soup.Connectivity[begin]);
  t = TangentPart(Get3(soup.Points, soup.Connectivity[begin + 1]) - p0, nf);
  const Vec3 b = nf.cross(t);
  Mat3 w = Mat3::Zero();
  Vec3 m = Vec3::Zero();
  for (Id i = 0; i < n; ++i)
  {
    const Id a = soup.Connectivity[begin + i], c = soup.Connectivity[begin + NextCorner(i, n)];
    const Vec3 e = Get3(soup.Points, c) - Get3(soup.Points, a);
    const Vec3 dn = Get3(normals, c) - Get3(normals, a);
    const double u = e.dot(t), v = e.dot(b), dnu = dn.dot(t), dnv = dn.dot(b);
    w(0, 0) += u * u;
    w(0, 1) += u * v;
    w(2, 2) += v * v;
    m += Vec3(dnu * u, dnu * v + dnv * u, dnv * v);
  }
  w(1, 1) = w(0, 0) + w(2, 2);
  w(1, 2) = w(0, 1);
  w(1, 0) = w(0, 1);
  w(2, 1) = w(1, 2);
  Eigen::LDLT<Mat3> ldlt(w);
  if (ldlt.info() != Eigen::Success)
  {
    return false;
  }
  k = ldlt.solve(m);
  return IsFinite(k);
}

FaceTensors ComputeFaceTensors(const PolygonSoup& soup, const FaceGeometry& g,
  const std::vector<double>& normals, const ParallelFor& parallel)
{
  const Id nf = soup.NumberOfFaces();
  FaceTensors ft;
  ft.T.resize(3 * static_cast<size_t>(nf));
  ft.K.resize(3 * static_cast<size_t>(nf));
  ft.Valid.resize(nf);
  parallel(nf,
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        Vec3 t, k;
        const bool valid = g.Valid[f] && FitFaceTensor(soup, normals, Get3(g.Normal, f), f, t, k);
        Set3(ft.T, f, valid ? t : Vec3::Zero());
        Set3(ft.K, f, valid ? k : Vec3::Zero());
        ft.Valid[f] = valid ? 1 : 0;
      }
    });
  return ft;
}

/** Rusinkiewicz's rot_coord_sys: rotates the frame (u, v) so its normal oldNormal = u x v
 * (passed in: the same for all faces of a vertex) becomes newNormal. */
void RotateFrame(Vec3& u, Vec3& v, const Vec3& oldNormal, const Vec3& newNormal)
{
  const double ndot = oldNormal.dot(newNormal);
  if (ndot <= -1.0 + 1e-12)
  {
    u = -u;
    v = -v;
    return;
  }
  const Vec3 perpOld = newNormal - ndot * oldNormal;
  const Vec3 dperp = (oldNormal + newNormal) / (1.0 + ndot);
  u -= dperp * u.dot(perpOld);
  v -= dperp * v.dot(perpOld);
}

/** Components of the face tensor (frame t, b) in the vertex frame (u, v) (proj_curv). */
Vec3 ProjectTensor(const Vec3& t, const Vec3& b, const Vec3& k, Vec3 u, Vec3 v, const Vec3& uCrossV)
{
  RotateFrame(u, v, uCrossV, t.cross(b));
  const double u1 = u.dot(t), v1 = u.dot(b), u2 = v.dot(t), v2 = v.dot(b);
  return Vec3(k[0] * u1 * u1 + k[1] * 2.0 * u1 * v1 + k[2] * v1 * v1,
    k[0] * u1 * u2 + k[1] * (u1 * v2 + u2 * v1) + k[2] * v1 * v2,
    k[0] * u2 * u2 + k[1] * 2.0 * u2 * v2 + k[2] * v2 * v2);
}

/** Corner-area weighted mean of the face tensors around p, in p's frame. */
Vec3 GatherVertexTensor(const PolygonSoup& soup, const VertexFaces& vf, const FaceGeometry& g,
  const FaceTensors& ft, Id p, const Vec3& u, const Vec3& v)
{
  Vec3 sum = Vec3::Zero();
  double weight = 0.0;
  const Vec3 uCrossV = u.cross(v); // the frame's own normal, the same for every face
  for (Id k = vf.Offsets[p]; k < vf.Offsets[p + 1]; ++k)
  {
    const Id f = vf.Faces[k];
    if (!ft.Valid[f])
    {
      continue;
    }
    const Vec3 t = Get3(ft.T, f), nf = Get3(g.Normal, f);
    const double w = g.Area[f] / (soup.Offsets[f + 1] - soup.Offsets[f]);
    sum += w * ProjectTensor(t, nf.cross(t), Get3(ft.K, f), u, v, uCrossV);
    weight += w;
  }
  return weight > 0 ? Vec3(sum / weight) : Vec3::Zero();
}

double MeanSideLength(const PolygonSoup& soup, const VertexNeighbors& vn, Id p)
{
  double sum = 0.0;
  Id count = 0;
  const Vec3 x = Get3(soup.Points, p);
  for (Id k = vn.Offsets[p]; k < vn.Offsets[p + 1]; ++k)
  {
    const double len = (Get3(soup.Points, vn.Neighbors[k]) - x).norm();
    if (std::isfinite(len))
    {
      sum += len;
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

/** Working state shared by the stages of ComputeCurvatureFrame. */
struct Work
{
  const PolygonSoup& Soup;
  const CurvatureFrameOptions& Options;
  ParallelFor For;
  VertexFaces VF;
  VertexNeighbors VN;
  FaceGeometry Faces;
  std::vector<std::uint8_t> PointValid;
  std::vector<std::uint8_t> Flat; // flat or umbilic
};

void ComputeNormals(Work& w, CurvatureField& out)
{
  const Id np = w.Soup.NumberOfPoints();
  out.Normals.assign(3 * static_cast<size_t>(np), 0.0);
  w.PointValid.assign(np, 0);
  w.For(np,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        Vec3 n(0, 0, 1);
        if (ComputeOneNormal(w.Soup, w.VF, w.Faces, p, n))
        {
          w.PointValid[p] = 1;
        }
        else
        {
          n = Vec3(0, 0, 1);
        }
        Set3(out.Normals, p, n);
      }
    });
}

/** Flat / umbilic test on the two principal magnitudes (already scaled to radians). */
bool IsFlatOrUmbilic(double sMin, double sMax, const CurvatureFrameOptions& o)
{
  return !(sMax >= o.FlatTolerance) || (sMax - sMin) <= o.UmbilicTolerance * sMax;
}

/** Eigenpairs of the symmetric [a b; b c] in closed form: returns the two eigenvalues and
 * the angle of the first one's eigenvector. */
void SymmetricEigen2(double a, double b, double c, double& l0, double& l1, double& angle)
{
  const double mean = 0.5 * (a + c), half = 0.5 * (a - c);
  const double radius = std::hypot(half, b);
  l0 = mean + radius;
  l1 = mean - radius;
  angle = 0.5 * std::atan2(b, half);
}

/** Tensor estimator at p: the eigenvector of smaller |k| of the vertex tensor k (in the
 * frame u, v) is the minimum direction; flat / umbilic on the curvatures times the mean
 * side length h. */
void TensorDirectionAt(Work& w, CurvatureField& out, Id p, const Vec3& n, const Vec3& u,
  const Vec3& v, const Vec3& k, double h)
{
  double l0, l1, angle;
  SymmetricEigen2(k[0], k[1], k[2], l0, l1, angle);
  const bool firstIsMin = std::abs(l0) <= std::abs(l1);
  const double theta = firstIsMin ? angle : angle + 0.5 * Pi;
  const Vec3 d = std::cos(theta) * u + std::sin(theta) * v;
  Set3(out.MinDirection, p, TangentPart(d, n));
  const double kMin = firstIsMin ? l0 : l1, kMax = firstIsMin ? l1 : l0;
  w.Flat[p] = IsFlatOrUmbilic(std::abs(kMin) * h, std::abs(kMax) * h, w.Options);
}

/**
 * Vertex tensors (Rusinkiewicz 2004) and, for the tensor estimator, the raw min direction
 * and the flat flag in the same pass. The tensor of p, components (Kuu, Kuv, Kvv) in the
 * frame VertexFrame(N_p), is parked in out.MinCurvature[p], out.MaxCurvature[p] and
 * out.Turbulence[p] until ComputeTurbulenceAndValues replaces it by the final values at p:
 * three point-sized arrays of fresh memory fewer (first touches are expensive).
 */
void ComputeVertexTensors(Work& w, CurvatureField& out)
{
  const FaceTensors ft = ComputeFaceTensors(w.Soup, w.Faces, out.Normals, w.For);
  const bool tensorDirections =
    w.Options.Method == CurvatureFrameOptions::Estimator::CurvatureTensor;
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        const Vec3 n = Get3(out.Normals, p);
        Vec3 u, v;
        VertexFrame(n, u, v);
        const Vec3 k =
          w.PointValid[p] ? GatherVertexTensor(w.Soup, w.VF, w.Faces, ft, p, u, v) : Vec3::Zero();
        out.MinCurvature[p] = k[0];
        out.MaxCurvature[p] = k[1];
        out.Turbulence[p] = k[2];
        if (tensorDirections)
        {
          TensorDirectionAt(w, out, p, n, u, v, k, MeanSideLength(w.Soup, w.VN, p));
        }
      }
    });
}

/** Faces whose normals enter the covariance of p: its ring, or the rings of its ring. */
void CollectCovarianceFaces(const Work& w, Id p, std::vector<Id>& faces)
{
  faces.clear();
  faces.insert(
    faces.end(), w.VF.Faces.begin() + w.VF.Offsets[p], w.VF.Faces.begin() + w.VF.Offsets[p + 1]);
  if (w.Options.NeighborhoodRings >= 2)
  {
    for (Id k = w.VN.Offsets[p]; k < w.VN.Offsets[p + 1]; ++k)
    {
      const Id q = w.VN.Neighbors[k];
      faces.insert(faces.end(), w.VF.Faces.begin() + w.VF.Offsets[q],
        w.VF.Faces.begin() + w.VF.Offsets[q + 1]);
    }
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

/** Sec. 5 (Garland-Heckbert 97): eigenvectors of Q = sum N N^T by ascending eigenvalue are
 * the minimum direction, the maximum direction and the normal. */
void NormalCovarianceDirections(Work& w, CurvatureField& out)
{
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      std::vector<Id> faces;
      for (Id p = begin; p < end; ++p)
      {
        CollectCovarianceFaces(w, p, faces);
        Mat3 q = Mat3::Zero();
        for (Id f : faces)
        {
          if (w.Faces.Valid[f])
          {
            const Vec3 nf = Get3(w.Faces.Normal, f);
            q += (w.Options.AreaWeighted ? w.Faces.Area[f] : 1.0) * nf * nf.transpose();
          }
        }
        Eigen::SelfAdjointEigenSolver<Mat3> eig(q);
        const Vec3 lambda = eig.eigenvalues().cwiseMax(0.0);
        const Vec3 n = Get3(out.Normals, p);
        Set3(out.MinDirection, p, TangentPart(eig.eigenvectors().col(0), n));
        const double top = lambda[2] > 0 ? lambda[2] : 1.0;
        w.Flat[p] =
          IsFlatOrUmbilic(std::sqrt(lambda[0] / top), std::sqrt(lambda[1] / top), w.Options);
      }
    });
}

/** Doubled-angle vector of line d in the frame (e1, e2) of a tangent plane: sign-free. */
Eigen::Vector2d DoubledAngle(const Vec3& d, const Vec3& e1, const Vec3& e2)
{
  const double x = d.dot(e1), y = d.dot(e2), r2 = x * x + y * y;
  if (!(r2 > 1e-24))
  {
    return Eigen::Vector2d::Zero();
  }
  return Eigen::Vector2d((x * x - y * y) / r2, 2.0 * x * y / r2);
}

/**
 * One Laplacian pass at p (Sec. 5): the neighbours' min lines, projected to p's tangent
 * plane, averaged as doubled angles so that d and -d agree. Flat points only receive. The
 * max field is not averaged separately but rebuilt as N x min after the pass, which
 * re-imposes orthogonality; averaging projected max lines as well was measured to bias the
 * result where the triangulation is not symmetric (e.g. 0.2 -> 1.1 degrees on the coarse
 * torus grid of BenchCurvatureAccuracy), because the max field's projection turns with the
 * normal along diagonal neighbours.
 */
Vec3 SmoothedDirection(const Work& w, const CurvatureField& in, Id p)
{
  const Vec3 n = Get3(in.Normals, p), e1 = Get3(in.MinDirection, p), e2 = n.cross(e1);
  Eigen::Vector2d acc = Eigen::Vector2d::Zero();
  if (!w.Flat[p])
  {
    acc[0] += w.Options.SmoothingSelfWeight;
  }
  for (Id k = w.VN.Offsets[p]; k < w.VN.Offsets[p + 1]; ++k)
  {
    const Id q = w.VN.Neighbors[k];
    if (w.Flat[q] || !w.PointValid[q])
    {
      continue;
    }
    acc += DoubledAngle(Get3(in.MinDirection, q), e1, e2);
  }
  if (!(acc.norm() > 1e-12))
  {
    return e1;
  }
  const double theta = 0.5 * std::atan2(acc[1], acc[0]);
  return TangentPart(std::cos(theta) * e1 + std::sin(theta) * e2, n);
}

/**
 * Jacobi passes: read the previous field, write a new one, so the result is deterministic
 * and the loop is safe to partition. The new field goes to the MaxDirection buffer (the
 * passes read only MinDirection, and the max field is rebuilt from the final min field in
 * ComputeTurbulenceAndValues), so no extra buffer is allocated.
 */
void SmoothField(Work& w, CurvatureField& out)
{
  for (int it = 0; it < w.Options.SmoothingIterations; ++it)
  {
    w.For(w.Soup.NumberOfPoints(),
      [&](Id begin, Id end)
      {
        for (Id p = begin; p < end; ++p)
        {
          Set3(out.MaxDirection, p, SmoothedDirection(w, out, p));
        }
      });
    out.MinDirection.swap(out.MaxDirection);
  }
}

/** Sec. 5 twirls: mean sign-free angle between p's min line and its neighbours'. */
double TurbulenceAt(const Work& w, const CurvatureField& out, Id p)
{
  const Vec3 n = Get3(out.Normals, p), d = Get3(out.MinDirection, p);
  double sum = 0.0;
  Id count = 0;
  for (Id k = w.VN.Offsets[p]; k < w.VN.Offsets[p + 1]; ++k)
  {
    const Id q = w.VN.Neighbors[k];
    if (!w.PointValid[q])
    {
      continue;
    }
    const Vec3 dq = TangentPart(Get3(out.MinDirection, q), n);
    sum += std::acos(std::min(1.0, std::abs(d.dot(dq))));
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

/** Signed normal curvature of the vertex tensor k (in the frame u, v) along unit tangent d. */
double NormalCurvature(const Vec3& k, const Vec3& u, const Vec3& v, const Vec3& d)
{
  const double a = d.dot(u), b = d.dot(v);
  return k[0] * a * a + 2.0 * k[1] * a * b + k[2] * b * b;
}

/** The max field (N x min: orthogonal by construction), the turbulence and the signed
 * curvature values, in one pass over the final min field. */
void ComputeTurbulenceAndValues(Work& w, CurvatureField& out)
{
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        const Vec3 n = Get3(out.Normals, p), dMin = Get3(out.MinDirection, p);
        const Vec3 dMax = n.cross(dMin).normalized();
        Set3(out.MaxDirection, p, dMax);
        Vec3 u, v;
        VertexFrame(n, u, v);
        // The vertex tensor parked here by ComputeVertexTensors; only p's own entries are
        // read and replaced, so the partitioned loop stays race-free.
        const Vec3 k(out.MinCurvature[p], out.MaxCurvature[p], out.Turbulence[p]);
        out.Turbulence[p] = TurbulenceAt(w, out, p);
        out.MinCurvature[p] = NormalCurvature(k, u, v, dMin);
        out.MaxCurvature[p] = NormalCurvature(k, u, v, dMax);
      }
    });
}

/** Singular bits and the counts the filters report (serial: ids ascend). */
void MarkAndCount(Work& w, CurvatureField& out)
{
  const Id np = w.Soup.NumberOfPoints();
  out.Singular.assign(np, 0);
  for (Id p = 0; p < np; ++p)
  {
    std::uint8_t s = 0;
    if (!w.PointValid[p])
    {
      s |= SingularInvalid;
      out.InvalidPoints.Add(p);
      if (w.VF.Offsets[p] == w.VF.Offsets[p + 1])
      {
        out.Isolated.Add(p);
      }
    }
    else if (w.Flat[p])
    {
      out.FlatOrUmbilic.Add(p);
      s |= w.Options.MarkFlatAsSingular ? SingularFlat : 0;
    }
    if (w.PointValid[p] && out.Turbulence[p] > w.Options.TurbulenceThreshold)
    {
      out.Twirls.Add(p);
      s |= SingularTwirl;
    }
    if (!IsFinite(Get3(w.Soup.Points, p)))
    {
      out.NonFinitePoints.Add(p);
    }
    out.Singular[p] = s;
  }
  for (Id f = 0; f < w.Soup.NumberOfFaces(); ++f)
  {
    if (!w.Faces.Valid[f])
    {
      out.DegenerateFaces.Add(f);
    }
  }
}

/** Last line of defence: any non-finite value left becomes the documented default frame. */
void EnforceFinite(Work& w, CurvatureField& out)
{
  w.For(static_cast<Id>(out.Turbulence.size()),
    [&](Id first, Id last)
    {
      for (Id p = first; p < last; ++p)
      {
        const Vec3 n = Get3(out.Normals, p), a = Get3(out.MinDirection, p);
        const Vec3 b = Get3(out.MaxDirection, p);
        if (!IsFinite(n) || !IsFinite(a) || !IsFinite(b))
        {
          Set3(out.Normals, p, Vec3(0, 0, 1));
          Set3(out.MinDirection, p, Vec3(1, 0, 0));
          Set3(out.MaxDirection, p, Vec3(0, 1, 0));
        }
        for (double* v : { &out.MinCurvature[p], &out.MaxCurvature[p], &out.Turbulence[p] })
        {
          *v = std::isfinite(*v) ? *v : 0.0;
        }
      }
    });
}

/**
 * The sorted unique neighbours of p, gathered from its faces (the points before and after
 * each of its corners) into ring, which has room for two per corner; returns their count.
 * The same row as bucketing every polygon side, but independent per point, so the rows are
 * built in parallel. Short rings (the common case: about six points, each met twice) stay
 * unique by a linear scan and are insertion-sorted; long ones go through std::sort.
 */
Id GatherRing(const PolygonSoup& soup, const VertexFaces& vf, Id p, Id* ring)
{
  constexpr Id ShortRing = 16;
  const Id np = soup.NumberOfPoints();
  Id count = 0;
  for (Id k = vf.Offsets[p]; k < vf.Offsets[p + 1]; ++k)
  {
    const Id f = vf.Faces[k];
    if (k > vf.Offsets[p] && vf.Faces[k - 1] == f)
    {
      continue; // a face listing p twice: all its corners were visited already
    }
    const Id begin = soup.Offsets[f], n = soup.Offsets[f + 1] - begin;
    for (Id i = 0; i < n; ++i)
    {
      if (soup.Connectivity[begin + i] != p)
      {
        continue;
      }
      const Id next = soup.Connectivity[begin + NextCorner(i, n)];
      const Id prev = soup.Connectivity[begin + PrevCorner(i, n)];
      for (const Id q : { next, prev })
      {
        if (q != p && q >= 0 && q < np &&
          (count > ShortRing || std::find(ring, ring + count, q) == ring + count))
        {
          ring[count++] = q;
        }
      }
    }
  }
  if (count > ShortRing)
  {
    std::sort(ring, ring + count);
    return static_cast<Id>(std::unique(ring, ring + count) - ring);
  }
  for (Id i = 1; i < count; ++i)
  {
    const Id x = ring[i];
    Id j = i;
    for (; j > 0 && ring[j - 1] > x; --j)
    {
      ring[j] = ring[j - 1];
    }
    ring[j] = x;
  }
  return count;
}

/** Vertex neighbours in one parallel pass: each row is gathered in place at twice its
 * corner offset (room for two per corner), then the rows are packed to the front. */
VertexNeighbors NeighborsFromFaces(
  const PolygonSoup& soup, const VertexFaces& vf, const ParallelFor& parallel)
{
  const Id np = soup.NumberOfPoints();
  VertexNeighbors vn;
  vn.Offsets.assign(np + 1, 0);
  vn.Neighbors.resize(2 * vf.Faces.size());
  parallel(np,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        vn.Offsets[p + 1] =
          GatherRing(soup, vf, p, vn.Neighbors.data() + 2 * static_cast<size_t>(vf.Offsets[p]));
      }
    });
  // Serial but only a copy: row p moves from 2 * vf.Offsets[p] down to its packed offset.
  for (Id p = 0; p < np; ++p)
  {
    const auto from = vn.Neighbors.begin() + 2 * static_cast<size_t>(vf.Offsets[p]);
    std::copy(from, from + vn.Offsets[p + 1], vn.Neighbors.begin() + vn.Offsets[p]);
    vn.Offsets[p + 1] += vn.Offsets[p];
  }
  vn.Neighbors.resize(vn.Offsets[np]);
  return vn;
}

void AllocateField(CurvatureField& out, Id np)
{
  out.MinDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.MaxDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.MinCurvature.assign(np, 0.0);
  out.MaxCurvature.assign(np, 0.0);
  out.Turbulence.assign(np, 0.0);
}
CrossFieldSummary SummarizeCrossField(const CrossField& x, const CrossFieldOptions& o)
{
  CrossFieldSummary s;
  s.Computed = true;
  s.Solver = o.Solver == CrossFieldOptions::SolverType::Cholesky   ? "cholesky"
    : o.Solver == CrossFieldOptions::SolverType::ConjugateGradient ? "jacobi"
                                                                   : "multigrid";
  s.SolverIterations = x.Diagnostics.SolverIterations;
  s.SolverResidual = x.Diagnostics.SolverResidual;
  s.SolverConverged = x.Diagnostics.SolverConverged;
  s.SolverLevels = x.Diagnostics.SolverLevels;
  const char* modes[] = { "aligned", "smoothest", "isotropic", "skipped" };
  for (const CrossFieldComponent& c : x.Components)
  {
    s.Components.push_back({ modes[static_cast<int>(c.Mode)], c.IndexSum, c.BoundaryIndexSum,
      c.ExpectedIndexSum, c.SingularFaces, c.PowerIterations, c.Converged });
  }
  return s;
}

/** Whether `mesh` can stand for BuildSurfaceMesh(soup): the same points, and real faces of
 * the soup (a cheap check against a caller's mix-up, not a proof). */
bool MeshOfSoup(const SurfaceMesh* mesh, const PolygonSoup& soup)
{
  // Bitwise, so that a non-finite coordinate (NaN != NaN) does not fail the check.
  if (mesh == nullptr || mesh->NumberOfPoints != soup.NumberOfPoints() ||
    mesh->Points.size() != soup.Points.size() ||
    (!soup.Points.empty() &&
      std::memcmp(mesh->Points.data(), soup.Points.data(), sizeof(double) * soup.Points.size()) !=
        0) ||
    mesh->NumberOfRealFaces > soup.NumberOfFaces())
  {
    return false;
  }
  for (Id f = 0; f < mesh->NumberOfRealFaces; ++f)
  {
    const Id source = mesh->FaceSource[f];
    if (source < 0 || source >= soup.NumberOfFaces() ||
      mesh->FaceOffsets[f + 1] - mesh->FaceOffsets[f] !=
        soup.Offsets[source + 1] - soup.Offsets[source])
    {
      return false;
    }
  }
  return true;
}

/**
 * GloballyOptimal: replaces the raw directions of `out` by the cross field of CrossField.h
 * solved on the raw tensor, with the signed curvatures along the new directions (from the
 * raw principal pair: II(t) = k_min (t.e_min)^2 + k_max (t.e_max)^2), their turbulence, and
 * Singular = the corners of the faces of non-zero index (plus the invalid points).
 */
void ApplyCrossField(Work& w, CurvatureField& out, const SurfaceMesh* given)
{
  SurfaceMesh built;
  if (!MeshOfSoup(given, w.Soup))
  {
    built = BuildSurfaceMesh(w.Soup);
  }
  const SurfaceMesh& mesh = MeshOfSoup(given, w.Soup) ? *given : built;
  CrossFieldOptions cross = w.Options.CrossField;
  cross.FlatTolerance = w.Options.FlatTolerance;
  cross.For = w.For;
  const CrossField x = ComputeCrossField(mesh, out, cross);
  const Id np = w.Soup.NumberOfPoints();
  if (!x.Diagnostics.Problem.empty() || static_cast<Id>(x.MinDirection.size()) != 3 * np)
  {
    out.FieldNotes.push_back("cross field not computed: " + x.Diagnostics.Problem);
    return;
  }
  w.For(np,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        const Vec3 n = Get3(out.Normals, p), eMin = Get3(out.MinDirection, p);
        const Vec3 eMax = Get3(out.MaxDirection, p);
        const Vec3 dMin = Get3(x.MinDirection, p), dMax = Get3(x.MaxDirection, p);
        if (!IsFinite(dMin) || !IsFinite(dMax) || !(std::abs(dMin.norm() - 1.0) < 1e-6))
        {
          continue; // keep the raw frame
        }
        const double kMin = out.MinCurvature[p], kMax = out.MaxCurvature[p];
        const double a = dMin.dot(eMin), b = dMin.dot(eMax);
        const double c = dMax.dot(eMin), d = dMax.dot(eMax);
        // The new pair is tangent to the same normal: rewrite the values, keep the sums.
        out.MinCurvature[p] = kMin * a * a + kMax * b * b;
        out.MaxCurvature[p] = kMin * c * c + kMax * d * d;
        Set3(out.MinDirection, p, TangentPart(dMin, n).normalized());
        Set3(out.MaxDirection, p, n.cross(Get3(out.MinDirection, p)).normalized());
      }
    });
  w.For(np,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        out.Turbulence[p] = TurbulenceAt(w, out, p);
      }
    });
  out.Twirls = DiagnosticCount();
  for (Id p = 0; p < np; ++p)
  {
    out.Singular[p] &= SingularInvalid;
    // A component without anisotropy anywhere has no preferred direction: its points stay
    // flat, so direction weights make them hubs (all sides alike) instead of following the
    // smoothest field's arbitrary rotation.
    const Id c = p < mesh.NumberOfPoints ? mesh.VertexComponent[p] : NoId;
    if (c != NoId && x.Components[c].Mode == CrossFieldMode::Isotropic)
    {
      out.Singular[p] |= SingularFlat;
    }
    if (x.SingularPoints[p])
    {
      out.Singular[p] |= SingularIndex;
      out.IndexSingular.Add(p);
    }
  }
  out.SingularityIndex.assign(w.Soup.NumberOfFaces(), 0);
  for (Id f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const Id source = mesh.FaceSource[f];
    if (mesh.IsVirtualFace(f))
    {
      out.BoundaryIndexSum += x.FaceIndex[f];
    }
    else if (source >= 0 && source < w.Soup.NumberOfFaces())
    {
      out.SingularityIndex[source] = x.FaceIndex[f];
      out.IndexSum += x.FaceIndex[f];
    }
  }
  out.FieldNotes = x.Diagnostics.Describe();
  out.FieldSummary = SummarizeCrossField(x, cross);
}

} // namespace

VertexFaces BuildVertexFaces(const PolygonSoup& soup)
{
  const Id np = soup.NumberOfPoints();
  VertexFaces vf;
  vf.Offsets.assign(np + 1, 0);
  for (Id id : soup.Connectivity)
  {
    if (id >= 0 && id < np)
    {
      ++vf.Offsets[id + 1];
    }
  }
  for (Id p = 0; p < np; ++p)
  {
    vf.Offsets[p + 1] += vf.Offsets[p];
  }
  vf.Faces.assign(vf.Offsets[np], NoId);
  std::vector<Id> fill(vf.Offsets.begin(), vf.Offsets.end() - 1);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      const Id id = soup.Connectivity[c];
      if (id >= 0 && id < np)
      {
        vf.Faces[fill[id]++] = f;
      }
    }
  }
  return vf;
}

VertexNeighbors BuildVertexNeighbors(const PolygonSoup& soup)
{
  return NeighborsFromFaces(soup, BuildVertexFaces(soup), ParallelFor(SerialFor));
}

CurvatureField ComputeCurvatureFrame(
  const PolygonSoup& soup, const CurvatureFrameOptions& options, const SurfaceMesh* mesh)
{
  Work w{ soup, options, options.For ? options.For : ParallelFor(SerialFor), {}, {}, {}, {}, {} };
  StageClock clock;
  const Id np = soup.NumberOfPoints();
  CurvatureField out;
  AllocateField(out, np);
  w.VF = BuildVertexFaces(soup);
  w.VN = NeighborsFromFaces(soup, w.VF, w.For);
  w.Faces = ComputeFaceGeometry(soup, w.For);
  w.Flat.assign(np, 0);
  ComputeNormals(w, out);
  // The tensor is always built: it gives MinCurvature / MaxCurvature for both estimators
  // (and the raw directions of the tensor estimator).
  ComputeVertexTensors(w, out);
  if (options.Method == CurvatureFrameOptions::Estimator::NormalCovariance)
  {
    NormalCovarianceDirections(w, out);
  }
  clock.Lap(StageNames::Frame, out.Times);
  const bool optimal = options.FieldSmoothing == CurvatureFrameOptions::Smoothing::GloballyOptimal;
  if (!optimal)
  {
    SmoothField(w, out);
    clock.Lap(StageNames::Smoothing, out.Times);
  }
  ComputeTurbulenceAndValues(w, out);
  MarkAndCount(w, out);
  EnforceFinite(w, out);
  // The turbulence, values and marks are the frame's too: one Frame stage, one Smoothing.
  clock.AddTo(out.Times.front());
  if (optimal)
  {
    ApplyCrossField(w, out, mesh);
    clock.Lap(StageNames::Smoothing, out.Times);
  }
  return out;
}

} // namespace curvaturecycles
