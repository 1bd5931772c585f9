// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Alignment.h
 * @brief How well cycles follow the principal curvature lines: the route angle and the edge
 * angle of issue 12 (the measure behind the paper's title claim, Sec. 5 and Fig. 6).
 *
 * Both are length- and anisotropy-weighted means, in degrees, of the nearer angle: the
 * smaller of the angles between a segment and the min and the max direction of a frame,
 * after projecting the segment to the frame's tangent plane (N = min x max). The nearer
 * angle lies in [0, 45]; uniformly random directions score 22.5 on average. Each segment
 * weighs |segment| x anisotropy | |k2| - |k1| | / (|k1| + |k2|) of the frame it is measured
 * against, so flat and umbilic regions (no preferred direction) do not count.
 *
 * - Route angle: where a cycle goes, not the zigzag of its edges. For a closed walk
 *   v_0 .. v_{n-1} and each i, the chord v_i -> v_{i+k} (indices mod n, k = min(4, n / 2)
 *   edges further on) against the frame at the chord's middle vertex v_{i + k / 2}
 *   (k / 2 rounded down).
 * - Edge angle: the same for single edges: edge v_i -> v_{i+1} against the frame at each
 *   end, each end carrying half the edge's length.
 * Walks with fewer than 2 distinct vertices add nothing. A set with no weight at all (a
 * sphere, a plane) has no angle: Weight 0 and the angle NaN.
 */
#ifndef curvaturecycles_Alignment_h
#define curvaturecycles_Alignment_h

#include "CoreTypes.h"
#include "CurvatureFrame.h" // CurvatureField

#include <vector>

namespace curvaturecycles
{

/** Chord length of the route angle, in edges (issue 12). */
constexpr int RouteChordEdges = 4;

/** One weighted mean angle: Angle = Sum / Weight in degrees (NaN when Weight is 0). */
struct WeightedAngle
{
  double Angle = 0.0;  ///< degrees, in [0, 45]
  double Weight = 0.0; ///< sum of length x anisotropy
};

struct CycleAlignment
{
  WeightedAngle Route;
  WeightedAngle Edge;
};

/** | |k2| - |k1| | / (|k1| + |k2|) at point p of `frame` (0 where both vanish). */
double Anisotropy(const CurvatureField& frame, Id p);

/**
 * The nearer angle (radians, [0, pi/4]) between segment d and the lines of the frame at p:
 * min(theta, pi/2 - theta), theta the angle of d's tangent part to MinDirection. 0 when d
 * has no tangent part.
 */
double NearerAngle(const CurvatureField& frame, Id p, const double d[3]);

/**
 * Route and edge angle of a set of closed vertex walks (a walk may repeat its first vertex
 * at the end; it is dropped) on `points` (3 per point) against `frame` on the same points.
 * Walks whose vertex ids fall outside the points are skipped.
 */
CycleAlignment MeasureAlignment(const std::vector<double>& points, const CurvatureField& frame,
  const std::vector<std::vector<Id>>& walks);

/**
 * The weight of edge a-b in the curvature-aware metric of issue 12, before the basis metric
 * length x (WeightEpsilon + weight) (ComputeBasisMetric; WeightEpsilon 0.1 by default): the
 * mean over the two ends v of alpha_v x nearer angle + (1 - alpha_v) x pi / 8, alpha_v the
 * anisotropy. Each cycle may follow whichever principal line suits it (no min / max choice,
 * no merge); where the frame says nothing (alpha = 0) an edge costs what a random direction
 * would, so isotropic regions neither attract nor repel cycles. In [0, pi / 4]; pi / 8 for
 * an edge of zero length or with a non-finite end.
 */
double NearerEdgeWeight(const std::vector<double>& points, const CurvatureField& frame, Id a, Id b);

/**
 * The weight of edge a-b in the metric of one principal line (the min line, or the max
 * line when maxLine), on NearerEdgeWeight's scale: the mean over the two ends v of
 * alpha_v x theta + (1 - alpha_v) x pi / 4, theta in [0, pi / 2] the angle of the edge's
 * tangent part to the line (Sec. 4.2's min and max metrics, with isotropic regions at a
 * random direction's cost). In [0, pi / 2]; pi / 4 for an edge of zero length or with a
 * non-finite end.
 */
double LineEdgeWeight(
  const std::vector<double>& points, const CurvatureField& frame, Id a, Id b, bool maxLine);

/**
 * NearerEdgeWeight of every polygon side of `soup`, indexed like its Connectivity (the
 * contract of EdgeWeighting.h: entry Offsets[f] + i weights the side from point i of f to
 * point i + 1). Sides with a point out of range get pi / 8.
 */
std::vector<double> NearerSideWeights(const PolygonSoup& soup, const CurvatureField& frame);

} // namespace curvaturecycles

#endif
