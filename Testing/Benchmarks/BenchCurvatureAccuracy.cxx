// SPDX-License-Identifier: BSD-3-Clause
// Accuracy of the two CurvatureFrame estimators (paper Sec. 5) on analytic surfaces: median
// and 90th-percentile angle error (degrees) of the minimum-curvature direction against the
// exact one, away from umbilics (exact anisotropy (|k_max| - |k_min|) / |k_max| >= 0.2),
// raw (SmoothingIterations 0) and with the default smoothing. VTK-free, core only.
//
// Usage: BenchCurvatureAccuracy [smoothing-iterations (default: the option's default)]
// Prints a Markdown table and whether the goal holds: tensor < 3 degrees median on
// the ~20k-face torus and better than the normal covariance there. Exit code 1 if not.
#include "CurvatureFrame.h"
#include "CurvatureTestMeshes.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using Estimator = CurvatureFrameOptions::Estimator;

namespace
{
struct Row
{
  double RawMedian, RawP90, Median, P90, Milliseconds;
  size_t Measured;
};

Row Measure(const AnalyticSurface& s, Estimator method, int iterations)
{
  Row row{};
  for (int pass = 0; pass < 2; ++pass)
  {
    CurvatureFrameOptions options;
    options.Method = method;
    options.SmoothingIterations = pass == 0 ? 0 : iterations;
    const auto start = std::chrono::steady_clock::now();
    const CurvatureField f = ComputeCurvatureFrame(s.Soup, options);
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    std::vector<double> errors;
    for (Id p = 0; p < s.Soup.NumberOfPoints(); ++p)
    {
      if (s.Anisotropy[p] >= 0.2)
      {
        errors.push_back(LineAngle(&f.MinDirection[3 * p], &s.MinDirection[3 * p]) * 180 / TestPi);
      }
    }
    (pass == 0 ? row.RawMedian : row.Median) = Quantile(errors, 0.5);
    (pass == 0 ? row.RawP90 : row.P90) = Quantile(errors, 0.9);
    row.Measured = errors.size();
    row.Milliseconds = took.count();
  }
  return row;
}

const char* Name(Estimator method)
{
  return method == Estimator::CurvatureTensor ? "CurvatureTensor" : "NormalCovariance";
}
} // namespace

int main(int argc, char* argv[])
{
  const int iterations =
    argc > 1 ? std::atoi(argv[1]) : CurvatureFrameOptions().SmoothingIterations;
  struct Case
  {
    std::string Label;
    AnalyticSurface Surface;
  };
  std::vector<Case> cases;
  const int torusSizes[3][2] = { { 42, 15 }, { 85, 30 }, { 170, 60 } };
  for (const auto& nm : torusSizes)
  {
    cases.push_back({ "torus R=2 r=0.7, grid", MakeTorus(2.0, 0.7, nm[0], nm[1]) });
  }
  for (const auto& nm : torusSizes)
  {
    cases.push_back(
      { "torus R=2 r=0.7, jittered 0.3", MakeTorus(2.0, 0.7, nm[0], nm[1], 0.3, true) });
  }
  for (int level = 3; level <= 5; ++level)
  {
    cases.push_back({ "ellipsoid 2 x 1.4 x 1, icosphere", MakeIcoEllipsoid(2.0, 1.4, 1.0, level) });
  }
  // Latitude-longitude rings: slivers near the poles, anisotropic rings everywhere.
  cases.push_back(
    { "ellipsoid 2 x 1.4 x 1, lat-long 140 x 70", MakeEllipsoid(2.0, 1.4, 1.0, 140, 70) });
  std::printf("Minimum-direction angle error in degrees, points with anisotropy >= 0.2;\n"
              "raw = SmoothingIterations 0, smoothed = SmoothingIterations %d.\n\n",
    iterations);
  std::printf("| surface | faces | points measured | estimator | raw median | raw p90 | "
              "smoothed median | smoothed p90 | ms (smoothed) |\n");
  std::printf("|---|---:|---:|---|---:|---:|---:|---:|---:|\n");
  double goalTensor = -1, goalCovariance = -1;
  for (const Case& c : cases)
  {
    for (Estimator method : { Estimator::NormalCovariance, Estimator::CurvatureTensor })
    {
      const Row r = Measure(c.Surface, method, iterations);
      std::printf("| %s | %d | %zu | %s | %.3f | %.3f | %.3f | %.3f | %.1f |\n", c.Label.c_str(),
        c.Surface.Soup.NumberOfFaces(), r.Measured, Name(method), r.RawMedian, r.RawP90, r.Median,
        r.P90, r.Milliseconds);
      if (&c == &cases[2])
      {
        (method == Estimator::CurvatureTensor ? goalTensor : goalCovariance) = r.Median;
      }
    }
  }
  const bool goal = goalTensor >= 0 && goalTensor < 3.0 && goalTensor < goalCovariance;
  std::printf("\nGoal (20400-face torus, smoothed): tensor median %.3f < 3 deg and < normal "
              "covariance %.3f: %s\n",
    goalTensor, goalCovariance, goal ? "met" : "NOT met");
  return goal ? 0 : 1;
}
