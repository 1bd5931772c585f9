// SPDX-License-Identifier: BSD-3-Clause
// ConnectionMultigrid (the cross field's solver, issue 12): on connection Laplacians of a
// periodic grid, with a random (curved) and a flat (gauge) connection, against Eigen's
// SimplicialLDLT as the oracle: the V-cycle is Hermitian and positive, the preconditioned
// conjugate gradient reaches the direct solution in far fewer iterations than Jacobi's,
// the result is bitwise the same on 1 and 3 threads, and the prolongation's phases carry a
// flat connection's parallel field exactly (the coarse eigenvector has zero energy).
#include "ConnectionMultigrid.h"
#include "TestChecker.h"
#include "TestThreads.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using Complex = std::complex<double>;

namespace
{
/**
 * sum_edges |u_j - exp(i theta_ij) u_i|^2 + shift sum_i |u_i|^2 on a W x H periodic grid:
 * theta = phi_j - phi_i for random phi (flat: u = exp(i phi) has zero energy), curved by a
 * random turn of up to 0.05 pi per edge (a smooth surface's holonomy: small per edge, so
 * low modes are hard for Jacobi). Rows sorted.
 */
HermitianRows GridLaplacian(int W, int H, bool flat, double shift, std::vector<double>& phi)
{
  const int n = W * H;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.14159265358979, 3.14159265358979);
  phi.assign(n, 0.0);
  for (double& p : phi)
  {
    p = angle(rng);
  }
  std::vector<std::vector<std::pair<int, Complex>>> rows(n);
  auto edge = [&](int i, int j)
  {
    const double theta = phi[j] - phi[i] + (flat ? 0.0 : 0.05 * angle(rng));
    rows[j].emplace_back(i, -std::polar(1.0, theta)); // A(j, i)
    rows[i].emplace_back(j, -std::polar(1.0, -theta));
  };
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      edge(y * W + x, y * W + (x + 1) % W);
      edge(y * W + x, ((y + 1) % H) * W + x);
    }
  }
  HermitianRows a;
  a.Offsets.push_back(0);
  for (int i = 0; i < n; ++i)
  {
    rows[i].emplace_back(i, Complex(4.0 + shift, 0.0));
    std::sort(rows[i].begin(), rows[i].end(),
      [](const auto& p, const auto& q) { return p.first < q.first; });
    for (const auto& [j, v] : rows[i])
    {
      a.Columns.push_back(j);
      a.Values.push_back(std::complex<float>(v));
    }
    a.Offsets.push_back(static_cast<int>(a.Columns.size()));
  }
  return a;
}

Complex Dot(const std::vector<Complex>& a, const std::vector<Complex>& b)
{
  Complex s(0.0, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
  {
    s += std::conj(a[i]) * b[i];
  }
  return s;
}

std::vector<Complex> Random(size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Complex> v(n);
  for (Complex& z : v)
  {
    z = Complex(g(rng), g(rng));
  }
  return v;
}

/** The oracle: Eigen's LDLT on the same (single precision) matrix, in double. */
std::vector<Complex> DirectSolve(const HermitianRows& a, const std::vector<Complex>& b)
{
  using M = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;
  std::vector<Eigen::Triplet<Complex>> t;
  for (Id i = 0; i < a.Size(); ++i)
  {
    for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
    {
      t.emplace_back(static_cast<int>(i), a.Columns[k], Complex(a.Values[k]));
    }
  }
  M m(a.Size(), a.Size());
  m.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<M, Eigen::Lower> ldlt(m);
  const Eigen::VectorXcd x =
    ldlt.solve(Eigen::Map<const Eigen::VectorXcd>(b.data(), static_cast<Eigen::Index>(b.size())));
  return std::vector<Complex>(x.data(), x.data() + x.size());
}

double RelativeDifference(const std::vector<Complex>& x, const std::vector<Complex>& y)
{
  double d = 0.0, s = 0.0;
  for (size_t i = 0; i < x.size(); ++i)
  {
    d += std::norm(x[i] - y[i]);
    s += std::norm(y[i]);
  }
  return std::sqrt(d / s);
}

void TestCurved(Checker& check)
{
  std::vector<double> phi;
  const HermitianRows a = GridLaplacian(150, 120, false, 1e-3, phi);
  MultigridOptions o;
  const ConnectionMultigrid mg(a, o);
  check(mg.NumberOfLevels() >= 3 && mg.CoarsestFactored(), "curved: 3 or more levels, factored",
    mg.NumberOfLevels());
  bool shrinking = true;
  for (int l = 1; l < mg.NumberOfLevels(); ++l)
  {
    shrinking = shrinking && mg.LevelSize(l) * 2 < mg.LevelSize(l - 1);
  }
  check(shrinking && mg.LevelSize(mg.NumberOfLevels() - 1) <= o.CoarsestSize,
    "curved: each level less than half the previous, the coarsest at most CoarsestSize");
  // The V-cycle as a matrix: Hermitian and positive definite (what CG needs).
  const std::vector<Complex> r1 = Random(a.Size(), 1), r2 = Random(a.Size(), 2);
  std::vector<Complex> z1(a.Size()), z2(a.Size());
  mg.Apply(r1.data(), z1.data());
  mg.Apply(r2.data(), z2.data());
  const Complex left = Dot(z1, r2), right = Dot(r1, z2);
  check(std::abs(left - right) <= 1e-6 * std::abs(left), "curved: <M r1, r2> = <r1, M r2>",
    std::abs(left - right) / std::abs(left));
  check(Dot(r1, z1).real() > 0 && Dot(r2, z2).real() > 0, "curved: <r, M r> > 0");
  // Against the direct solve, and against the Jacobi-preconditioned iteration count.
  const std::vector<Complex> b = Random(a.Size(), 3), exact = DirectSolve(a, b);
  std::vector<Complex> x(a.Size(), Complex(0.0, 0.0)), jx = x;
  const KrylovReport m = SolveHermitianCG(a, &mg, b, x, 1e-10, 1000, ParallelFor());
  const KrylovReport j = SolveHermitianCG(a, nullptr, b, jx, 1e-10, 100000, ParallelFor());
  std::printf("curved grid %d points: multigrid %d iterations, Jacobi %d; levels", int(a.Size()),
    m.Iterations, j.Iterations);
  for (int l = 0; l < mg.NumberOfLevels(); ++l)
  {
    std::printf(" %d", int(mg.LevelSize(l)));
  }
  std::printf("\n");
  check(m.Converged && RelativeDifference(x, exact) < 1e-7,
    "curved: multigrid CG equals the direct solve", RelativeDifference(x, exact));
  check(j.Converged && RelativeDifference(jx, exact) < 1e-7,
    "curved: Jacobi CG equals the direct solve", RelativeDifference(jx, exact));
  check(4 * m.Iterations < j.Iterations, "curved: multigrid needs < 1/4 of Jacobi's iterations");
  // Bitwise the same on 1 and 3 threads.
  MultigridOptions t = o;
  t.For = ThreadedFor(3);
  const ConnectionMultigrid mg3(a, t);
  std::vector<Complex> x3(a.Size(), Complex(0.0, 0.0));
  SolveHermitianCG(a, &mg3, b, x3, 1e-10, 1000, ThreadedFor(3));
  check(x3 == x, "curved: the same solution on 3 threads");
}

void TestFlat(Checker& check)
{
  std::vector<double> phi;
  const HermitianRows a = GridLaplacian(100, 90, true, 1e-9, phi);
  const ConnectionMultigrid mg(a, MultigridOptions());
  // The coarse eigenvector interpolated by the phases: the parallel field, zero energy.
  const std::vector<double> mass(a.Size(), 1.0);
  const std::vector<int> label(a.Size(), 0);
  std::vector<Complex> x = Random(a.Size(), 4), ax(a.Size());
  mg.CoarseEigenvector(mass, label, 50, x);
  MultiplyHermitian(a, x.data(), ax.data(), ParallelFor());
  const double rayleigh = Dot(x, ax).real() / Dot(x, x).real();
  check(rayleigh < 1e-5, "flat: the interpolated coarse eigenvector has ~zero energy", rayleigh);
  // It is exp(i phi) up to one global phase.
  Complex ratio(0.0, 0.0);
  double worst = 0.0;
  for (Id i = 0; i < a.Size(); ++i)
  {
    const Complex z = x[i] / std::polar(1.0, phi[i]);
    ratio = i == 0 ? z : ratio;
    worst = std::max(worst, std::abs(z - ratio) / std::abs(ratio));
  }
  check(worst < 1e-4, "flat: the parallel field exp(i phi) up to one rotation", worst);
}
} // namespace

/**
 * A mesh of at most CoarsestSize points is one level, solved by the direct factorization of
 * the matrix as given. The cross field assembles its rows unsorted (the smoother does not
 * care), Eigen's factorization needs them sorted: the same rows in any order must give the
 * same (bitwise) V-cycle, and it must be the direct solve.
 */
void TestUnsortedRows(Checker& check)
{
  std::vector<double> phi;
  const HermitianRows sorted = GridLaplacian(30, 20, false, 1e-2, phi);
  HermitianRows shuffled = sorted;
  std::mt19937 rng(11);
  for (Id i = 0; i < shuffled.Size(); ++i)
  {
    std::vector<std::pair<int, std::complex<float>>> row;
    for (int k = shuffled.Offsets[i]; k < shuffled.Offsets[i + 1]; ++k)
    {
      row.emplace_back(shuffled.Columns[k], shuffled.Values[k]);
    }
    std::shuffle(row.begin(), row.end(), rng);
    for (size_t t = 0; t < row.size(); ++t)
    {
      shuffled.Columns[shuffled.Offsets[i] + t] = row[t].first;
      shuffled.Values[shuffled.Offsets[i] + t] = row[t].second;
    }
  }
  check(shuffled.Columns != sorted.Columns, "unsorted: the shuffled rows differ in order");
  const ConnectionMultigrid a(sorted, MultigridOptions()), b(shuffled, MultigridOptions());
  check(a.NumberOfLevels() == 1 && b.NumberOfLevels() == 1 && b.CoarsestFactored(),
    "unsorted: one level, factored", b.NumberOfLevels());
  const std::vector<Complex> r = Random(sorted.Size(), 5);
  std::vector<Complex> za(sorted.Size()), zb(sorted.Size());
  a.Apply(r.data(), za.data());
  b.Apply(r.data(), zb.data());
  check(za == zb, "unsorted: the same V-cycle as with sorted rows", RelativeDifference(zb, za));
  check(RelativeDifference(zb, DirectSolve(sorted, r)) < 1e-6,
    "unsorted: the one-level V-cycle is the direct solve",
    RelativeDifference(zb, DirectSolve(sorted, r)));
}

int main()
{
  Checker check;
  TestCurved(check);
  TestFlat(check);
  TestUnsortedRows(check);
  return check.Result("TestConnectionMultigrid");
}
