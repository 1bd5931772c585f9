// SPDX-License-Identifier: BSD-3-Clause
#include "ConnectionMultigrid.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace curvaturecycles
{
namespace
{
using Complex = std::complex<double>;
using FloatComplex = std::complex<float>;
using ComplexVector = std::vector<Complex>;

/** Rows per block of the reductions: fixed, so that sums are added in the same order
 * whatever the thread partition (determinism across thread counts). */
constexpr Id ReductionBlock = 2048;

/** Re(conj(a) b). */
double RealDot(const Complex& a, const Complex& b)
{
  return a.real() * b.real() + a.imag() * b.imag();
}

/** Runs body(first, last) over the fixed blocks of [0, n) and adds the results in order. */
template<typename Body>
double BlockSum(Id n, const ParallelFor& parallel, std::vector<double>& partial, const Body& body)
{
  const Id blocks = (n + ReductionBlock - 1) / ReductionBlock;
  partial.assign(blocks, 0.0);
  parallel(blocks,
    [&](Id b0, Id b1)
    {
      for (Id b = b0; b < b1; ++b)
      {
        partial[b] = body(b * ReductionBlock, std::min(n, (b + 1) * ReductionBlock));
      }
    });
  double sum = 0.0;
  for (double x : partial)
  {
    sum += x;
  }
  return sum;
}

/** (A x)_i of one row. */
inline Complex RowProduct(const HermitianRows& a, Id i, const Complex* x)
{
  Complex sum(0.0, 0.0);
  for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
  {
    const FloatComplex v = a.Values[k];
    sum += Complex(v.real(), v.imag()) * x[a.Columns[k]];
  }
  return sum;
}

/** The real diagonal of each row (1 where it is not positive). */
std::vector<double> InverseDiagonal(const HermitianRows& a, const ParallelFor& parallel)
{
  std::vector<double> inv(a.Size(), 1.0);
  parallel(a.Size(),
    [&](Id first, Id last)
    {
      for (Id i = first; i < last; ++i)
      {
        for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
        {
          const double d = a.Values[k].real();
          inv[i] = a.Columns[k] == i && d > 0 ? 1.0 / d : inv[i];
        }
      }
    });
  return inv;
}

/** One grid level: its matrix, and how its points aggregate into the next level's. */
struct Level
{
  HermitianRows Owned; ///< coarse levels own their matrix
  const HermitianRows* A = nullptr;
  std::vector<double> InvDiagonal;
  std::vector<int> Aggregate;      ///< per point: the next level's point
  std::vector<FloatComplex> Phase; ///< per point: P(i, Aggregate[i])
  mutable ComplexVector X, B, R;   ///< work vectors of the V-cycle
};

/**
 * Plain aggregation along strong couplings (points in id order): roots take their untaken
 * strong neighbours; the others join the aggregate of their strongest taken neighbour
 * (first such neighbour on ties); isolated points are aggregates of their own. Phases
 * transport the root's value along the tree of the aggregate. Returns the aggregate count.
 */
int Aggregate(const HermitianRows& a, double threshold, Level& level)
{
  const Id n = a.Size();
  std::vector<double> diagonal(n, 0.0);
  for (Id i = 0; i < n; ++i)
  {
    diagonal[i] = level.InvDiagonal[i] > 0 ? 1.0 / level.InvDiagonal[i] : 0.0;
  }
  auto strong = [&](Id i, int k)
  {
    const Id j = a.Columns[k];
    return j != i &&
      std::abs(Complex(a.Values[k])) >= threshold * std::sqrt(diagonal[i] * diagonal[j]) &&
      std::abs(Complex(a.Values[k])) > 0;
  };
  level.Aggregate.assign(n, -1);
  level.Phase.assign(n, FloatComplex(1.0f, 0.0f));
  int count = 0;
  for (Id i = 0; i < n; ++i)
  {
    bool free = level.Aggregate[i] < 0;
    for (int k = a.Offsets[i]; free && k < a.Offsets[i + 1]; ++k)
    {
      free = !strong(i, k) || level.Aggregate[a.Columns[k]] < 0;
    }
    if (!free)
    {
      continue;
    }
    level.Aggregate[i] = count;
    for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
    {
      if (strong(i, k))
      {
        const Complex v(a.Values[k]);
        level.Aggregate[a.Columns[k]] = count;
        level.Phase[a.Columns[k]] = FloatComplex(-std::conj(v) / std::abs(v));
      }
    }
    ++count;
  }
  for (Id i = 0; i < n; ++i)
  {
    if (level.Aggregate[i] >= 0)
    {
      continue;
    }
    int best = -1;
    for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
    {
      const Id j = a.Columns[k];
      if (j != i && level.Aggregate[j] >= 0 && std::abs(Complex(a.Values[k])) > 0 &&
        (best < 0 || std::abs(Complex(a.Values[k])) > std::abs(Complex(a.Values[best]))))
      {
        best = k;
      }
    }
    if (best < 0)
    {
      level.Aggregate[i] = count++;
      continue;
    }
    const Complex v(a.Values[best]);
    const Id j = a.Columns[best];
    level.Aggregate[i] = level.Aggregate[j];
    level.Phase[i] = FloatComplex(Complex(level.Phase[j]) * (-v / std::abs(v)));
  }
  return count;
}

/** P^H A P for the one-entry-per-row prolongation of `level`, rows sorted. */
HermitianRows Galerkin(const HermitianRows& a, const Level& level, int nc)
{
  const Id n = a.Size();
  std::vector<int> memberStart(nc + 1, 0), members(n);
  for (Id i = 0; i < n; ++i)
  {
    ++memberStart[level.Aggregate[i] + 1];
  }
  std::partial_sum(memberStart.begin(), memberStart.end(), memberStart.begin());
  std::vector<int> fill(memberStart.begin(), memberStart.end() - 1);
  for (Id i = 0; i < n; ++i)
  {
    members[fill[level.Aggregate[i]]++] = static_cast<int>(i);
  }
  HermitianRows c;
  c.Offsets.assign(nc + 1, 0);
  std::vector<int> slot(nc, -1), row;
  std::vector<Complex> sums;
  std::vector<std::pair<int, FloatComplex>> sorted;
  for (int I = 0; I < nc; ++I)
  {
    row.clear();
    sums.clear();
    for (int m = memberStart[I]; m < memberStart[I + 1]; ++m)
    {
      const Id i = members[m];
      const Complex pi = std::conj(Complex(level.Phase[i]));
      for (int k = a.Offsets[i]; k < a.Offsets[i + 1]; ++k)
      {
        const Id j = a.Columns[k];
        const int J = level.Aggregate[j];
        const Complex v = pi * Complex(a.Values[k]) * Complex(level.Phase[j]);
        if (slot[J] < 0)
        {
          slot[J] = static_cast<int>(row.size());
          row.push_back(J);
          sums.push_back(v);
        }
        else
        {
          sums[slot[J]] += v;
        }
      }
    }
    sorted.clear();
    for (size_t t = 0; t < row.size(); ++t)
    {
      slot[row[t]] = -1;
      const Complex v = row[t] == I ? Complex(sums[t].real(), 0.0) : sums[t];
      sorted.emplace_back(row[t], FloatComplex(v));
    }
    std::sort(
      sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [col, value] : sorted)
    {
      c.Columns.push_back(col);
      c.Values.push_back(value);
    }
    c.Offsets[I + 1] = static_cast<int>(c.Columns.size());
  }
  return c;
}

using CoarseMatrix = Eigen::SparseMatrix<Complex, Eigen::ColMajor, int>;

/**
 * The coarsest matrix for Eigen: column j of a Hermitian matrix is row j conjugated. Eigen's
 * compressed storage requires each column's row indices in increasing order (its ordering and
 * factorization assume it); Galerkin rows are sorted, but the finest level's may not be (the
 * field assembles them unsorted for the smoother), and it is the coarsest level of a small
 * mesh.
 */
CoarseMatrix ToEigen(const HermitianRows& a)
{
  CoarseMatrix m(a.Size(), a.Size());
  m.resizeNonZeros(static_cast<Eigen::Index>(a.Columns.size()));
  std::copy(a.Offsets.begin(), a.Offsets.end(), m.outerIndexPtr());
  std::vector<std::pair<int, FloatComplex>> column;
  for (Id j = 0; j < a.Size(); ++j)
  {
    column.clear();
    for (int k = a.Offsets[j]; k < a.Offsets[j + 1]; ++k)
    {
      column.emplace_back(a.Columns[k], a.Values[k]);
    }
    std::sort(
      column.begin(), column.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (size_t t = 0; t < column.size(); ++t)
    {
      m.innerIndexPtr()[a.Offsets[j] + t] = column[t].first;
      m.valuePtr()[a.Offsets[j] + t] = std::conj(Complex(column[t].second));
    }
  }
  return m;
}
} // namespace

struct ConnectionMultigrid::Impl
{
  MultigridOptions Options;
  std::vector<Level> Levels;
  Eigen::SimplicialLDLT<CoarseMatrix, Eigen::Lower> Coarsest;
  bool Factored = false;

  void Smooth(const Level& l, bool fromZero) const;
  void Cycle(size_t depth) const;
};

/** x <- x + w D^-1 (b - A x) (x = w D^-1 b from zero), Sweeps times. */
void ConnectionMultigrid::Impl::Smooth(const Level& l, bool fromZero) const
{
  const Id n = l.A->Size();
  const double w = this->Options.SmootherWeight;
  for (int s = 0; s < std::max(1, this->Options.Sweeps); ++s)
  {
    if (fromZero && s == 0)
    {
      this->Options.For(n,
        [&](Id first, Id last)
        {
          for (Id i = first; i < last; ++i)
          {
            l.X[i] = w * l.InvDiagonal[i] * l.B[i];
          }
        });
      continue;
    }
    this->Options.For(n,
      [&](Id first, Id last)
      {
        for (Id i = first; i < last; ++i)
        {
          l.R[i] = l.B[i] - RowProduct(*l.A, i, l.X.data());
        }
      });
    this->Options.For(n,
      [&](Id first, Id last)
      {
        for (Id i = first; i < last; ++i)
        {
          l.X[i] += w * l.InvDiagonal[i] * l.R[i];
        }
      });
  }
}

/** One V-cycle on level `depth`: solves A X ~ B there. */
void ConnectionMultigrid::Impl::Cycle(size_t depth) const
{
  const Level& l = this->Levels[depth];
  const Id n = l.A->Size();
  if (depth + 1 == this->Levels.size())
  {
    if (this->Factored)
    {
      Eigen::Map<const Eigen::VectorXcd> b(l.B.data(), n);
      Eigen::Map<Eigen::VectorXcd>(l.X.data(), n) = this->Coarsest.solve(b);
      return;
    }
    this->Smooth(l, true);
    return;
  }
  this->Smooth(l, true);
  this->Options.For(n,
    [&](Id first, Id last)
    {
      for (Id i = first; i < last; ++i)
      {
        l.R[i] = l.B[i] - RowProduct(*l.A, i, l.X.data());
      }
    });
  const Level& c = this->Levels[depth + 1];
  std::fill(c.B.begin(), c.B.end(), Complex(0.0, 0.0));
  for (Id i = 0; i < n; ++i) // serial: the coarse sums in point order
  {
    c.B[l.Aggregate[i]] += std::conj(Complex(l.Phase[i])) * l.R[i];
  }
  this->Cycle(depth + 1);
  this->Options.For(n,
    [&](Id first, Id last)
    {
      for (Id i = first; i < last; ++i)
      {
        l.X[i] += Complex(l.Phase[i]) * c.X[l.Aggregate[i]];
      }
    });
  this->Smooth(l, false);
}

ConnectionMultigrid::ConnectionMultigrid(const HermitianRows& a, const MultigridOptions& options)
  : P(new Impl)
{
  this->P->Options = options;
  if (!this->P->Options.For)
  {
    this->P->Options.For = SerialFor;
  }
  const ParallelFor& For = this->P->Options.For;
  std::vector<Level>& levels = this->P->Levels;
  levels.reserve(std::max(1, options.MaxLevels) + 1);
  levels.emplace_back();
  levels.back().A = &a;
  while (true)
  {
    Level& l = levels.back();
    const Id n = l.A->Size();
    l.InvDiagonal = InverseDiagonal(*l.A, For);
    l.X.assign(n, Complex(0.0, 0.0));
    l.B = l.X;
    l.R = l.X;
    if (n <= options.CoarsestSize || static_cast<int>(levels.size()) >= options.MaxLevels)
    {
      break;
    }
    const int nc = Aggregate(*l.A, options.StrengthThreshold, l);
    if (nc >= n || nc == 0 || static_cast<double>(nc) > 0.9 * static_cast<double>(n))
    {
      break; // no useful coarsening left: direct solve on this level
    }
    HermitianRows coarse = Galerkin(*l.A, l, nc);
    levels.emplace_back();
    levels.back().Owned = std::move(coarse);
    levels.back().A = &levels.back().Owned;
  }
  // The vector of levels no longer grows: fix the pointers of the owned matrices.
  for (size_t d = 1; d < levels.size(); ++d)
  {
    levels[d].A = &levels[d].Owned;
  }
  this->P->Coarsest.compute(ToEigen(*levels.back().A));
  this->P->Factored = this->P->Coarsest.info() == Eigen::Success;
}

ConnectionMultigrid::~ConnectionMultigrid() = default;

int ConnectionMultigrid::NumberOfLevels() const
{
  return static_cast<int>(this->P->Levels.size());
}

Id ConnectionMultigrid::LevelSize(int level) const
{
  return this->P->Levels[level].A->Size();
}

bool ConnectionMultigrid::CoarsestFactored() const
{
  return this->P->Factored;
}

void ConnectionMultigrid::Apply(const Complex* r, Complex* z) const
{
  const Level& top = this->P->Levels.front();
  const Id n = top.A->Size();
  std::copy(r, r + n, top.B.begin());
  this->P->Cycle(0);
  std::copy(top.X.begin(), top.X.end(), z);
}

void MultiplyHermitian(
  const HermitianRows& a, const Complex* x, Complex* y, const ParallelFor& parallel)
{
  (parallel ? parallel : ParallelFor(SerialFor))(a.Size(),
    [&](Id first, Id last)
    {
      for (Id i = first; i < last; ++i)
      {
        y[i] = RowProduct(a, i, x);
      }
    });
}

void ConnectionMultigrid::CoarseEigenvector(const std::vector<double>& mass,
  const std::vector<int>& label, int iterations, std::vector<Complex>& x) const
{
  const std::vector<Level>& levels = this->P->Levels;
  std::vector<std::vector<double>> m(levels.size());
  std::vector<std::vector<int>> lab(levels.size());
  std::vector<ComplexVector> v(levels.size());
  m[0] = mass;
  lab[0] = label;
  v[0] = x;
  int labels = 0;
  for (int l : label)
  {
    labels = std::max(labels, l + 1);
  }
  for (size_t d = 0; d + 1 < levels.size(); ++d) // restrict masses, labels, the start
  {
    const Id nc = levels[d + 1].A->Size();
    m[d + 1].assign(nc, 0.0);
    lab[d + 1].assign(nc, 0);
    v[d + 1].assign(nc, Complex(0.0, 0.0));
    for (size_t i = 0; i < m[d].size(); ++i)
    {
      const int I = levels[d].Aggregate[i];
      m[d + 1][I] += m[d][i];
      lab[d + 1][I] = lab[d][i];
      v[d + 1][I] += std::conj(Complex(levels[d].Phase[i])) * v[d][i];
    }
  }
  ComplexVector& c = v.back();
  const Id nc = static_cast<Id>(c.size());
  auto normalise = [&](ComplexVector& y)
  {
    std::vector<double> norm2(labels, 0.0);
    for (Id i = 0; i < nc; ++i)
    {
      norm2[lab.back()[i]] += m.back()[i] * std::norm(y[i]);
    }
    for (Id i = 0; i < nc; ++i)
    {
      const double s = norm2[lab.back()[i]];
      y[i] = s > 0 ? y[i] / std::sqrt(s) : y[i];
    }
  };
  normalise(c);
  for (int it = 0; this->P->Factored && it < iterations; ++it)
  {
    Eigen::VectorXcd b(nc);
    for (Id i = 0; i < nc; ++i)
    {
      b[i] = m.back()[i] * c[i];
    }
    const Eigen::VectorXcd y = this->P->Coarsest.solve(b);
    std::copy(y.data(), y.data() + nc, c.begin());
    normalise(c);
  }
  for (size_t d = levels.size() - 1; d > 0; --d) // interpolate back to the finest level
  {
    for (size_t i = 0; i < v[d - 1].size(); ++i)
    {
      v[d - 1][i] = Complex(levels[d - 1].Phase[i]) * v[d][levels[d - 1].Aggregate[i]];
    }
  }
  x = v[0];
}

KrylovReport SolveHermitianCG(const HermitianRows& a, const ConnectionMultigrid* multigrid,
  const ComplexVector& b, ComplexVector& x, double tol, int maxIterations,
  const ParallelFor& parallelIn)
{
  const ParallelFor parallel = parallelIn ? parallelIn : ParallelFor(SerialFor);
  const Id n = a.Size();
  KrylovReport report;
  std::vector<double> partial;
  const std::vector<double> invDiag = InverseDiagonal(a, parallel);
  ComplexVector r(n), z(n), p(n), q(n);
  auto precondition = [&]()
  {
    if (multigrid)
    {
      multigrid->Apply(r.data(), z.data());
      return;
    }
    parallel(n,
      [&](Id f, Id l)
      {
        for (Id i = f; i < l; ++i)
        {
          z[i] = invDiag[i] * r[i];
        }
      });
  };
  const double bb = BlockSum(n, parallel, partial,
    [&](Id f, Id l)
    {
      double s = 0.0;
      for (Id i = f; i < l; ++i)
      {
        s += std::norm(b[i]);
        r[i] = b[i] - RowProduct(a, i, x.data());
      }
      return s;
    });
  if (!(bb > 0))
  {
    std::fill(x.begin(), x.end(), Complex(0.0, 0.0));
    report.Converged = true;
    return report;
  }
  auto residualNorm = [&]()
  {
    return BlockSum(n, parallel, partial,
      [&](Id f, Id l)
      {
        double s = 0.0;
        for (Id i = f; i < l; ++i)
        {
          s += std::norm(r[i]);
        }
        return s;
      });
  };
  double rr = residualNorm();
  precondition();
  p = z;
  double rz = BlockSum(n, parallel, partial,
    [&](Id f, Id l)
    {
      double s = 0.0;
      for (Id i = f; i < l; ++i)
      {
        s += RealDot(r[i], z[i]);
      }
      return s;
    });
  int it = 0;
  for (; it < maxIterations && rr > tol * tol * bb; ++it)
  {
    const double pq = BlockSum(n, parallel, partial,
      [&](Id f, Id l)
      {
        double s = 0.0;
        for (Id i = f; i < l; ++i)
        {
          q[i] = RowProduct(a, i, p.data());
          s += RealDot(p[i], q[i]);
        }
        return s;
      });
    if (!(pq > 0) || !(rz > 0))
    {
      break;
    }
    const double alpha = rz / pq;
    rr = BlockSum(n, parallel, partial,
      [&](Id f, Id l)
      {
        double s = 0.0;
        for (Id i = f; i < l; ++i)
        {
          x[i] += alpha * p[i];
          r[i] -= alpha * q[i];
          s += std::norm(r[i]);
        }
        return s;
      });
    if (rr <= tol * tol * bb)
    {
      ++it;
      break;
    }
    precondition();
    const double rzNew = BlockSum(n, parallel, partial,
      [&](Id f, Id l)
      {
        double s = 0.0;
        for (Id i = f; i < l; ++i)
        {
          s += RealDot(r[i], z[i]);
        }
        return s;
      });
    const double beta = rzNew / rz;
    rz = rzNew;
    parallel(n,
      [&](Id f, Id l)
      {
        for (Id i = f; i < l; ++i)
        {
          p[i] = z[i] + beta * p[i];
        }
      });
  }
  report.Iterations = it;
  report.RelativeResidual = std::sqrt(rr / bb);
  report.Converged = rr <= tol * tol * bb;
  return report;
}

} // namespace curvaturecycles
