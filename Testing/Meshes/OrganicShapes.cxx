// SPDX-License-Identifier: BSD-3-Clause
// Organic shapes of the catalog: smooth unions of spheres, ellipsoids and capsules, the kind
// of blobby surface scans and sculpted models give.
#include "ShapeLibrary.h"

#include <cmath>
#include <memory>

namespace curvaturecycles
{
namespace testing
{
namespace
{

const double Pi = std::acos(-1.0);

/** One blob of a smooth union: a sphere, an ellipsoid or a capsule. */
struct Blob
{
  enum Kind
  {
    Sphere,
    Ellipsoid,
    Capsule
  } Type = Sphere;
  Point3 A = Point3::Zero(), B = Point3::Zero(); ///< centre (and capsule end)
  Point3 Axes = Point3::Ones();                  ///< ellipsoid half axes
  double Radius = 1;

  double Value(const Point3& p) const
  {
    switch (this->Type)
    {
      case Ellipsoid:
        // Scaled by the smallest axis: a 1-Lipschitz bound of the distance.
        return this->Axes.minCoeff() * ((p - this->A).cwiseQuotient(this->Axes).norm() - 1.0);
      case Capsule:
        return SegmentDistance(p, this->A, this->B) - this->Radius;
      default:
        return SdSphere(p, this->A, this->Radius);
    }
  }
  Point3 Lower() const
  {
    const Point3 e = this->Type == Ellipsoid ? this->Axes : Point3::Constant(this->Radius);
    return this->A.cwiseMin(this->Type == Capsule ? this->B : this->A) - e;
  }
  Point3 Upper() const
  {
    const Point3 e = this->Type == Ellipsoid ? this->Axes : Point3::Constant(this->Radius);
    return this->A.cwiseMax(this->Type == Capsule ? this->B : this->A) + e;
  }
};

Blob SphereBlob(const Point3& c, double r)
{
  Blob b;
  b.A = c;
  b.Radius = r;
  return b;
}

Blob CapsuleBlob(const Point3& a, const Point3& c, double r)
{
  Blob b;
  b.Type = Blob::Capsule;
  b.A = a;
  b.B = c;
  b.Radius = r;
  return b;
}

Blob EllipsoidBlob(const Point3& c, const Point3& axes)
{
  Blob b;
  b.Type = Blob::Ellipsoid;
  b.A = c;
  b.Axes = axes;
  return b;
}

/** Smooth union (blend width k) of blobs, in order. */
ImplicitShape BlobUnion(
  const std::vector<Blob>& blobs, double k, std::vector<int> genus, double featureSize)
{
  ImplicitShape shape;
  shape.Surface.Value = [blobs, k](const Point3& p)
  {
    double f = blobs[0].Value(p);
    for (size_t i = 1; i < blobs.size(); ++i)
    {
      f = SmoothMin(f, blobs[i].Value(p), k);
    }
    return f;
  };
  Point3 lo = Point3::Constant(1e300), hi = Point3::Constant(-1e300);
  for (const Blob& b : blobs)
  {
    lo = lo.cwiseMin(b.Lower());
    hi = hi.cwiseMax(b.Upper());
  }
  shape.Surface.Lower = lo;
  shape.Surface.Upper = hi;
  shape.Surface.Margin = 0.25 * k; // SmoothMin lowers f by at most k / 4
  shape.Genus = std::move(genus);
  shape.Surface.FeatureSize = featureSize;
  return shape;
}

} // namespace

/** Genus 1: 36 spheres of varying radius along an irregular closed curve, and a head. */
ImplicitShape Animal()
{
  std::vector<Blob> blobs;
  const int n = 36;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * Pi * i / n;
    const Point3 c(2.0 * std::cos(t) + 0.35 * std::cos(2 * t),
      1.2 * std::sin(t) + 0.25 * std::sin(2 * t), 0.3 * std::sin(3 * t));
    blobs.push_back(SphereBlob(c, 0.5 + 0.12 * std::sin(3 * t + 0.5) + 0.06 * std::cos(5 * t)));
  }
  blobs.push_back(SphereBlob(Point3(2.75, 0.1, 0.35), 0.62));
  return BlobUnion(blobs, 0.35, { 1 }, 0.3);
}

/** Genus 2: spheres along a figure-eight (lemniscate of Gerono); the strands meet at the
 * crossing, at z = 0. */
ImplicitShape Eight()
{
  std::vector<Blob> blobs;
  const int n = 48;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2 * Pi * i / n;
    const Point3 c(2.2 * std::cos(t), 1.4 * std::sin(2 * t), 0.25 * std::sin(2 * t));
    blobs.push_back(SphereBlob(c, 0.45 + 0.08 * std::cos(4 * t)));
  }
  return BlobUnion(blobs, 0.3, { 2 }, 0.35);
}

/** Genus 1: an elephant-like blob whose trunk reaches down to a front leg. */
ImplicitShape Elephant()
{
  std::vector<Blob> b;
  b.push_back(EllipsoidBlob(Point3(0, 0, 1.3), Point3(1.6, 0.9, 0.8)));
  for (double x : { -0.95, 0.95 })
  {
    for (double y : { -0.5, 0.5 })
    {
      b.push_back(CapsuleBlob(Point3(x, y, 1.0), Point3(x, y, 0.0), 0.3));
    }
  }
  b.push_back(SphereBlob(Point3(1.9, 0, 1.7), 0.62));
  b.push_back(EllipsoidBlob(Point3(1.65, 0.62, 1.8), Point3(0.16, 0.5, 0.45)));
  b.push_back(EllipsoidBlob(Point3(1.65, -0.62, 1.8), Point3(0.16, 0.5, 0.45)));
  // The trunk: from the head forward and down, then back to the front-left leg.
  const Point3 trunk[] = { Point3(2.35, 0, 1.45), Point3(2.75, 0.05, 0.85), Point3(2.6, 0.3, 0.35),
    Point3(1.95, 0.45, 0.25), Point3(1.05, 0.5, 0.3) };
  for (int i = 0; i + 1 < 5; ++i)
  {
    b.push_back(CapsuleBlob(trunk[i], trunk[i + 1], 0.2 - 0.015 * i));
  }
  b.push_back(CapsuleBlob(Point3(-1.5, 0, 1.4), Point3(-1.95, 0, 0.7), 0.14));
  return BlobUnion(b, 0.2, { 1 }, 0.14);
}

} // namespace testing
} // namespace curvaturecycles
