// SPDX-License-Identifier: BSD-3-Clause
#include "CurvatureFrame.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace curvaturecycles
{
namespace
{
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double Pi = 3.14159265358979323846;

Vec3 Get3(const std::vector<double>& a, Id i)
{
  return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

void Set3(std::vector<double>& a, Id i, const Vec3& v)
{
  a[3 * i] = v[0];
  a[3 * i + 1] = v[1];
  a[3 * i + 2] = v[2];
}

bool IsFinite(const Vec3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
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

/** Per-face Newell normal (unit), area and usability. */
struct FaceGeometry
{
  std::vector<double> Normal;
  std::vector<double> Area;
  std::vector<std::uint8_t> Valid;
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
    const Id b = soup.Connectivity[begin + (i + 1) % n];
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
  g.Normal.assign(3 * static_cast<size_t>(nf), 0.0);
  g.Area.assign(nf, 0.0);
  g.Valid.assign(nf, 0);
  parallel(nf,
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        Vec3 normal;
        double area = 0.0;
        if (ComputeOneFace(soup, f, normal, area))
        {
          Set3(g.Normal, f, normal);
          g.Area[f] = area;
          g.Valid[f] = 1;
        }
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
  const Vec3 a = Get3(soup.Points, soup.Connectivity[begin + (corner + 1) % n]) - p;
  const Vec3 b = Get3(soup.Points, soup.Connectivity[begin + (corner + n - 1) % n]) - p;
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

/** Vertex normal from Max-weighted corner normals, falling back to area weights and then to
 * the normal covariance; false when the point has no usable face. */
bool ComputeOneNormal(
  const PolygonSoup& soup, const VertexFaces& vf, const FaceGeometry& g, Id p, Vec3& normal)
{
  Vec3 byMax = Vec3::Zero(), byArea = Vec3::Zero();
  Mat3 q = Mat3::Zero();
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
    q += g.Area[f] * nf * nf.transpose();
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
    normal = DominantEigenvector(q);
  }
  return IsFinite(normal);
}

/** Per-point frame and second fundamental form (in that frame) of the tensor estimator. */
struct VertexTensors
{
  std::vector<double> U;   // 3 per point, unit tangent
  std::vector<double> V;   // 3 per point, N x U
  std::vector<double> Kuu; // tensor components in (U, V)
  std::vector<double> Kuv;
  std::vector<double> Kvv;
  std::vector<double> Scale; // mean incident side length h
};

/** Per-face tensor: frame vector T (B = N x T) and components (ku, kuv, kv). */
struct FaceTensors
{
  std::vector<double> T;
  std::vector<double> K;
  std::vector<std::uint8_t> Valid;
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
    const Id a = soup.Connectivity[begin + i], c = soup.Connectivity[begin + (i + 1) % n];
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
  ft.T.assign(3 * static_cast<size_t>(nf), 0.0);
  ft.K.assign(3 * static_cast<size_t>(nf), 0.0);
  ft.Valid.assign(nf, 0);
  parallel(nf,
    [&](Id begin, Id end)
    {
      for (Id f = begin; f < end; ++f)
      {
        Vec3 t, k;
        if (g.Valid[f] && FitFaceTensor(soup, normals, Get3(g.Normal, f), f, t, k))
        {
          Set3(ft.T, f, t);
          Set3(ft.K, f, k);
          ft.Valid[f] = 1;
        }
      }
    });
  return ft;
}

/** Rusinkiewicz's rot_coord_sys: rotates the frame (u, v) so its normal becomes newNormal. */
void RotateFrame(Vec3& u, Vec3& v, const Vec3& newNormal)
{
  const Vec3 oldNormal = u.cross(v);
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
Vec3 ProjectTensor(const Vec3& t, const Vec3& b, const Vec3& k, Vec3 u, Vec3 v)
{
  RotateFrame(u, v, t.cross(b));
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
  for (Id k = vf.Offsets[p]; k < vf.Offsets[p + 1]; ++k)
  {
    const Id f = vf.Faces[k];
    if (!ft.Valid[f])
    {
      continue;
    }
    const Vec3 t = Get3(ft.T, f), nf = Get3(g.Normal, f);
    const double w = g.Area[f] / (soup.Offsets[f + 1] - soup.Offsets[f]);
    sum += w * ProjectTensor(t, nf.cross(t), Get3(ft.K, f), u, v);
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
  VertexTensors Tensors;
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

void ComputeVertexTensors(Work& w, const CurvatureField& out)
{
  const Id np = w.Soup.NumberOfPoints();
  const FaceTensors ft = ComputeFaceTensors(w.Soup, w.Faces, out.Normals, w.For);
  VertexTensors& vt = w.Tensors;
  vt.U.assign(3 * static_cast<size_t>(np), 0.0);
  vt.V.assign(3 * static_cast<size_t>(np), 0.0);
  vt.Kuu.assign(np, 0.0);
  vt.Kuv.assign(np, 0.0);
  vt.Kvv.assign(np, 0.0);
  vt.Scale.assign(np, 0.0);
  w.For(np,
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        const Vec3 n = Get3(out.Normals, p), u = AnyTangent(n), v = n.cross(u);
        Set3(vt.U, p, u);
        Set3(vt.V, p, v);
        const Vec3 k =
          w.PointValid[p] ? GatherVertexTensor(w.Soup, w.VF, w.Faces, ft, p, u, v) : Vec3::Zero();
        vt.Kuu[p] = k[0];
        vt.Kuv[p] = k[1];
        vt.Kvv[p] = k[2];
        vt.Scale[p] = MeanSideLength(w.Soup, w.VN, p);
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

/** Tensor estimator: the eigenvector of smaller |k| is the minimum direction. */
void TensorDirections(Work& w, CurvatureField& out)
{
  const VertexTensors& vt = w.Tensors;
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        double l0, l1, angle;
        SymmetricEigen2(vt.Kuu[p], vt.Kuv[p], vt.Kvv[p], l0, l1, angle);
        const bool firstIsMin = std::abs(l0) <= std::abs(l1);
        const double theta = firstIsMin ? angle : angle + 0.5 * Pi;
        const Vec3 n = Get3(out.Normals, p);
        const Vec3 d = std::cos(theta) * Get3(vt.U, p) + std::sin(theta) * Get3(vt.V, p);
        Set3(out.MinDirection, p, TangentPart(d, n));
        const double h = vt.Scale[p];
        const double kMin = firstIsMin ? l0 : l1, kMax = firstIsMin ? l1 : l0;
        w.Flat[p] = IsFlatOrUmbilic(std::abs(kMin) * h, std::abs(kMax) * h, w.Options);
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

void CompleteMaxDirections(Work& w, CurvatureField& out)
{
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        const Vec3 n = Get3(out.Normals, p);
        Set3(out.MaxDirection, p, n.cross(Get3(out.MinDirection, p)).normalized());
      }
    });
}

/** Jacobi passes: read the previous field, write a new one, so the result is deterministic
 * and the loop is safe to partition. */
void SmoothField(Work& w, CurvatureField& out)
{
  std::vector<double> next(out.MinDirection.size());
  for (int it = 0; it < w.Options.SmoothingIterations; ++it)
  {
    w.For(w.Soup.NumberOfPoints(),
      [&](Id begin, Id end)
      {
        for (Id p = begin; p < end; ++p)
        {
          Set3(next, p, SmoothedDirection(w, out, p));
        }
      });
    out.MinDirection.swap(next);
    CompleteMaxDirections(w, out);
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

/** Signed normal curvature of the vertex tensor along unit tangent d. */
double NormalCurvature(const VertexTensors& vt, Id p, const Vec3& d)
{
  const double a = d.dot(Get3(vt.U, p)), b = d.dot(Get3(vt.V, p));
  return vt.Kuu[p] * a * a + 2.0 * vt.Kuv[p] * a * b + vt.Kvv[p] * b * b;
}

void ComputeTurbulenceAndValues(Work& w, CurvatureField& out)
{
  w.For(w.Soup.NumberOfPoints(),
    [&](Id begin, Id end)
    {
      for (Id p = begin; p < end; ++p)
      {
        out.Turbulence[p] = TurbulenceAt(w, out, p);
        out.MinCurvature[p] = NormalCurvature(w.Tensors, p, Get3(out.MinDirection, p));
        out.MaxCurvature[p] = NormalCurvature(w.Tensors, p, Get3(out.MaxDirection, p));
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
void EnforceFinite(CurvatureField& out)
{
  for (Id p = 0; p < static_cast<Id>(out.Turbulence.size()); ++p)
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
}

void AllocateField(CurvatureField& out, Id np)
{
  out.MinDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.MaxDirection.assign(3 * static_cast<size_t>(np), 0.0);
  out.MinCurvature.assign(np, 0.0);
  out.MaxCurvature.assign(np, 0.0);
  out.Turbulence.assign(np, 0.0);
}
} // namespace

void SerialFor(Id n, const std::function<void(Id, Id)>& body)
{
  if (n > 0)
  {
    body(0, n);
  }
}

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
  const Id np = soup.NumberOfPoints();
  // Both directions of every polygon side bucketed by their first point, then each short
  // row sorted and made unique: the same ascending rows as one global sort of the pairs, in
  // linear passes (the global sort was the largest serial part of the frame on 500k faces).
  auto forEachSide = [&](auto&& visit) {
    for (Id f = 0; f < soup.NumberOfFaces(); ++f)
    {
      const Id begin = soup.Offsets[f], n = soup.Offsets[f + 1] - begin;
      for (Id i = 0; i < n; ++i)
      {
        const Id a = soup.Connectivity[begin + i], b = soup.Connectivity[begin + (i + 1) % n];
        if (a != b && a >= 0 && a < np && b >= 0 && b < np)
        {
          visit(a, b);
        }
      }
    }
  };
  std::vector<Id> start(np + 1, 0);
  forEachSide([&](Id a, Id b) {
    ++start[a + 1];
    ++start[b + 1];
  });
  for (Id p = 0; p < np; ++p)
  {
    start[p + 1] += start[p];
  }
  std::vector<Id> all(start[np]);
  std::vector<Id> fill(start.begin(), start.end() - 1);
  forEachSide([&](Id a, Id b) {
    all[fill[a]++] = b;
    all[fill[b]++] = a;
  });
  VertexNeighbors vn;
  vn.Offsets.assign(np + 1, 0);
  vn.Neighbors.reserve(all.size() / 2 + np);
  for (Id p = 0; p < np; ++p)
  {
    const auto first = all.begin() + start[p], last = all.begin() + start[p + 1];
    std::sort(first, last);
    vn.Neighbors.insert(vn.Neighbors.end(), first, std::unique(first, last));
    vn.Offsets[p + 1] = static_cast<Id>(vn.Neighbors.size());
  }
  return vn;
}

CurvatureField ComputeCurvatureFrame(const PolygonSoup& soup, const CurvatureFrameOptions& options)
{
  Work w{ soup, options, options.For ? options.For : ParallelFor(SerialFor), {}, {}, {}, {}, {},
    {} };
  const Id np = soup.NumberOfPoints();
  CurvatureField out;
  AllocateField(out, np);
  w.VF = BuildVertexFaces(soup);
  w.VN = BuildVertexNeighbors(soup);
  w.Faces = ComputeFaceGeometry(soup, w.For);
  w.Flat.assign(np, 0);
  ComputeNormals(w, out);
  // The tensor is always built: it gives MinCurvature / MaxCurvature for both estimators.
  ComputeVertexTensors(w, out);
  if (options.Method == CurvatureFrameOptions::Estimator::NormalCovariance)
  {
    NormalCovarianceDirections(w, out);
  }
  else
  {
    TensorDirections(w, out);
  }
  CompleteMaxDirections(w, out);
  SmoothField(w, out);
  ComputeTurbulenceAndValues(w, out);
  MarkAndCount(w, out);
  EnforceFinite(out);
  return out;
}

} // namespace curvaturecycles
