// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ConnectionMultigrid.h
 * @brief Aggregation multigrid for Hermitian connection Laplacians, and the (multigrid or
 * Jacobi) preconditioned conjugate gradient of the cross field (CrossField.h, issue 12).
 *
 * The cross field's energy is a connection Laplacian: A(j, i) = -w_ij exp(i theta_ij), so a
 * smooth field satisfies u_j ~ exp(i theta_ij) u_i. On meshes with large flat or isotropic
 * regions (CAD parts, spheres) the alignment term vanishes there and a Jacobi-preconditioned
 * conjugate gradient needs hundreds of iterations to carry the field across them (the
 * 486k-face bracket: 413 at 1e-5). Eigen has no multigrid, and its sparse Cholesky takes
 * seconds on 500k faces (Testing/Benchmarks/README.md, "Cross field"), so this unit is
 * hand-written:
 *
 * - Aggregation (Vanek, Mandel, Brezina 1996, "plain" aggregation; deterministic: points in
 *   id order, ties by id): a point none of whose strong neighbours is taken becomes the
 *   root of an aggregate with those neighbours; the rest join their strongest aggregated
 *   neighbour. Strong: |a_ij| >= StrengthThreshold sqrt(a_ii a_jj).
 * - Prolongation: one entry per fine point, the unit phase that transports the root's value
 *   to the point along the aggregate's tree (u_j = -conj(a_ij) / |a_ij| u_i), so a smooth
 *   field is represented exactly on every level (the connection-aware version of the
 *   constant prolongation; with a trivial connection it is plain aggregation).
 * - Coarse operators P^H A P (Galerkin) until CoarsestSize points, solved there by Eigen's
 *   SimplicialLDLT. Smoother: damped Jacobi, the same sweeps before and after, so the
 *   V-cycle is a symmetric positive definite preconditioner for the conjugate gradient.
 *
 * Every loop over rows goes through the ParallelFor; dot products add fixed blocks in order:
 * the result is the same on any number of threads.
 */
#ifndef curvaturecycles_ConnectionMultigrid_h
#define curvaturecycles_ConnectionMultigrid_h

#include "CoreTypes.h"
#include "ParallelFor.h"

#include <complex>
#include <memory>
#include <vector>

namespace curvaturecycles
{

/** A Hermitian sparse matrix by rows, both triangles stored, single precision values
 * (half the memory the solver streams per iteration; vectors and sums stay double). */
struct HermitianRows
{
  std::vector<int> Offsets; ///< Size() + 1 row starts
  std::vector<int> Columns;
  std::vector<std::complex<float>> Values;
  Id Size() const { return this->Offsets.empty() ? 0 : static_cast<Id>(this->Offsets.size()) - 1; }
};

struct MultigridOptions
{
  /** Levels are added until a level has at most this many points (direct solve there). */
  Id CoarsestSize = 2000;
  int MaxLevels = 20;
  /** Strong coupling: |a_ij| >= this * sqrt(a_ii a_jj). */
  double StrengthThreshold = 0.08;
  /** Damped Jacobi weight and sweeps before (and after) each coarse correction. */
  double SmootherWeight = 0.6;
  int Sweeps = 1;
  ParallelFor For;
};

class ConnectionMultigrid
{
public:
  /** Builds the hierarchy of `a` (kept by reference: it must outlive this object). */
  ConnectionMultigrid(const HermitianRows& a, const MultigridOptions& options);
  ~ConnectionMultigrid();
  ConnectionMultigrid(const ConnectionMultigrid&) = delete;
  ConnectionMultigrid& operator=(const ConnectionMultigrid&) = delete;

  /** Levels including the finest; sizes per level. */
  int NumberOfLevels() const;
  Id LevelSize(int level) const;
  /** False when the coarsest factor failed (then the coarsest level is smoothed only). */
  bool CoarsestFactored() const;
  /** z = one V-cycle on r: a fixed symmetric positive definite approximation of A^-1 r. */
  void Apply(const std::complex<double>* r, std::complex<double>* z) const;
  /**
   * A start for the smallest eigenvector of A x = lambda M x (M = diag(mass)): the coarsest
   * level's own (P^H M P is diagonal, the sum of the masses of an aggregate), by inverse
   * iteration on its factor normalised per label (labels: the components; aggregates never
   * span two), interpolated to the finest level by the prolongations. `x` holds a start per
   * finest point on entry (used on the coarsest level) and the interpolated vector on exit.
   */
  void CoarseEigenvector(const std::vector<double>& mass, const std::vector<int>& label,
    int iterations, std::vector<std::complex<double>>& x) const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};

/** y = A x (rows in parallel). */
void MultiplyHermitian(const HermitianRows& a, const std::complex<double>* x,
  std::complex<double>* y, const ParallelFor& parallel);

struct KrylovReport
{
  int Iterations = 0;
  /** |b - A x| / |b| at the end (0 when b = 0). */
  double RelativeResidual = 0.0;
  bool Converged = false;
};

/**
 * Conjugate gradient on A x = b (A Hermitian positive definite), started at x, until
 * |r| <= tol |b| or maxIterations; preconditioned by one V-cycle of `multigrid` per
 * iteration, or by the diagonal when it is null.
 */
KrylovReport SolveHermitianCG(const HermitianRows& a, const ConnectionMultigrid* multigrid,
  const std::vector<std::complex<double>>& b, std::vector<std::complex<double>>& x, double tol,
  int maxIterations, const ParallelFor& parallel);

} // namespace curvaturecycles

#endif
