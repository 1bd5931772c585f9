// SPDX-License-Identifier: BSD-3-Clause
#include "Alignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curvaturecycles
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** The closed walk without a repeated first vertex at its end. */
std::vector<Id> OpenWalk(const std::vector<Id>& walk)
{
  std::vector<Id> open(walk);
  if (open.size() > 1 && open.front() == open.back())
  {
    open.pop_back();
  }
  return open;
}

/** Adds |d| x anisotropy x nearer angle (and the weight) of segment a -> b at frame p. */
void AddSegment(const std::vector<double>& points, const CurvatureField& frame, Id a, Id b, Id p,
  double share, double& sum, double& weight)
{
  const double d[3] = { points[3 * b] - points[3 * a], points[3 * b + 1] - points[3 * a + 1],
    points[3 * b + 2] - points[3 * a + 2] };
  const double w = share * std::sqrt(Dot(d, d)) * Anisotropy(frame, p);
  if (w > 0.0 && std::isfinite(w))
  {
    sum += w * NearerAngle(frame, p, d);
    weight += w;
  }
}

WeightedAngle Finish(double sum, double weight)
{
  WeightedAngle out;
  out.Weight = weight;
  out.Angle = weight > 0.0 ? sum / weight * 180.0 / Pi : std::numeric_limits<double>::quiet_NaN();
  return out;
}
} // namespace

double Anisotropy(const CurvatureField& frame, Id p)
{
  const double a = std::abs(frame.MinCurvature[p]), b = std::abs(frame.MaxCurvature[p]);
  const double sum = a + b;
  return sum > 0.0 && std::isfinite(sum) ? std::abs(b - a) / sum : 0.0;
}

double NearerAngle(const CurvatureField& frame, Id p, const double d[3])
{
  const double* e1 = &frame.MinDirection[3 * p];
  const double* e2 = &frame.MaxDirection[3 * p];
  // The tangent part of d in the orthonormal frame (e1, e2): its components along them.
  const double x = std::abs(Dot(d, e1)), y = std::abs(Dot(d, e2));
  if (!(x + y > 0.0))
  {
    return 0.0;
  }
  const double theta = std::atan2(y, x); // [0, pi/2]
  return std::min(theta, 0.5 * Pi - theta);
}

double NearerEdgeWeight(const std::vector<double>& points, const CurvatureField& frame, Id a, Id b)
{
  const double d[3] = { points[3 * b] - points[3 * a], points[3 * b + 1] - points[3 * a + 1],
    points[3 * b + 2] - points[3 * a + 2] };
  double sum = 0.0;
  for (const Id v : { a, b })
  {
    const double alpha = Anisotropy(frame, v), nearer = NearerAngle(frame, v, d);
    const double w = alpha * nearer + (1.0 - alpha) * Pi / 8;
    sum += std::isfinite(w) && Dot(d, d) > 0.0 ? w : Pi / 8;
  }
  return 0.5 * sum;
}

double LineEdgeWeight(
  const std::vector<double>& points, const CurvatureField& frame, Id a, Id b, bool maxLine)
{
  const double d[3] = { points[3 * b] - points[3 * a], points[3 * b + 1] - points[3 * a + 1],
    points[3 * b + 2] - points[3 * a + 2] };
  double sum = 0.0;
  for (const Id v : { a, b })
  {
    const double* e1 = &frame.MinDirection[3 * v];
    const double* e2 = &frame.MaxDirection[3 * v];
    const double x = std::abs(Dot(d, e1)), y = std::abs(Dot(d, e2));
    const double theta = x + y > 0.0 ? std::atan2(maxLine ? x : y, maxLine ? y : x) : 0.0;
    const double alpha = Anisotropy(frame, v);
    const double w = alpha * theta + (1.0 - alpha) * Pi / 4;
    sum += std::isfinite(w) && Dot(d, d) > 0.0 ? w : Pi / 4;
  }
  return 0.5 * sum;
}

std::vector<double> NearerSideWeights(const PolygonSoup& soup, const CurvatureField& frame)
{
  const Id np = std::min<Id>(soup.NumberOfPoints(), static_cast<Id>(frame.MinCurvature.size()));
  std::vector<double> weights(soup.Connectivity.size(), Pi / 8);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const Id begin = soup.Offsets[f], n = soup.Offsets[f + 1] - begin;
    for (Id i = 0; i < n; ++i)
    {
      const Id a = soup.Connectivity[begin + i], b = soup.Connectivity[begin + (i + 1) % n];
      if (a >= 0 && a < np && b >= 0 && b < np)
      {
        weights[begin + i] = NearerEdgeWeight(soup.Points, frame, a, b);
      }
    }
  }
  return weights;
}

CycleAlignment MeasureAlignment(const std::vector<double>& points, const CurvatureField& frame,
  const std::vector<std::vector<Id>>& walks)
{
  const Id np = static_cast<Id>(std::min(points.size() / 3, frame.MinCurvature.size()));
  double routeSum = 0.0, routeWeight = 0.0, edgeSum = 0.0, edgeWeight = 0.0;
  for (const std::vector<Id>& walk : walks)
  {
    const std::vector<Id> v = OpenWalk(walk);
    const Id n = static_cast<Id>(v.size());
    if (n < 2 || std::any_of(v.begin(), v.end(), [np](Id p) { return p < 0 || p >= np; }))
    {
      continue;
    }
    const Id k = std::min<Id>(RouteChordEdges, n / 2);
    for (Id i = 0; i < n; ++i)
    {
      const Id a = v[i], b = v[(i + 1) % n];
      AddSegment(points, frame, a, b, a, 0.5, edgeSum, edgeWeight);
      AddSegment(points, frame, a, b, b, 0.5, edgeSum, edgeWeight);
      AddSegment(points, frame, a, v[(i + k) % n], v[(i + k / 2) % n], 1.0, routeSum, routeWeight);
    }
  }
  CycleAlignment out;
  out.Route = Finish(routeSum, routeWeight);
  out.Edge = Finish(edgeSum, edgeWeight);
  return out;
}

} // namespace curvaturecycles
