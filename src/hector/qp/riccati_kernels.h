// The Riccati solver's loop kernels (riccati_solver.h): the compressed-matrix and triangular
// kernels of its iteration, and the per-stage steps of its Newton system (FactorizeStage,
// BackwardStage, ForwardStage), as templates on the stage sizes.
//
// Stage sizes. A stage step takes its sizes NU (inputs), NX (states) and NX1 (next states) as
// template arguments: a value >= 0 fixes that size at compile time, so that the short loops,
// the triangular solves and the Cholesky panel updates have compile-time trip counts; -1 reads
// it from the stage at run time (the generic kernels, compiled in riccati_solver.cc and used for
// every stage shape nobody compiled). The solver itself knows no particular sizes: a caller
// whose problems have known stage shapes (the MPC, mpc/sparse_qp.cc) compiles the kernels for
// them with RiccatiSolver::StageKernels::For<NU, NX, NX1>() in its own source file and hands
// the list to the solver's constructor (or to qp::MakeOcpSolver); SetupOcp() then gives every
// stage of a listed shape its compiled kernels. Fixed and generic kernels compute the same
// quantities; some fixed-size products sum in another order (FixedMulRect, Eigen's lazy
// product), so their iterates agree to rounding, not bit for bit (riccati_kernels_test.cc).
//
// Build rules for a source file that includes this header (the kernels are instantiated there):
// - compile it with -ffp-contract=off (set_source_files_properties in its CMakeLists.txt), as
//   riccati_solver.cc: the stage steps carry HECTOR_SIMD_CLONES (an x86-64-v3 / AVX2 clone
//   beside baseline x86-64, hector/common/simd_clones.h) and both clones must round alike;
// - the small kernels below are HECTOR_KERNEL (always inlined into each clone).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "hector/common/simd_clones.h"
#include "hector/qp/cholesky_panel.h"
#include "hector/qp/riccati_solver.h"

namespace hector::qp {
namespace internal {

// pivots below this times the diagonal are regularized (CholeskyKernel)
inline constexpr double kPivotRel = 1e-13;

// Compressed-matrix kernels. "outer" is the compressed direction (columns of a CSC matrix or
// rows of a CSR matrix); nonzero p of outer index o sits at inner index idx[p].
//   SpScatter: y[idx[p]] += val[p] x[o]   (CSC: y += S x,  CSR: y += S' x)
//   SpGather:  y[o] += sum val[p] x[idx[p]] (CSC: y += S' x, CSR: y += S x)
// NO >= 0 fixes nouter at compile time (a fixed stage size), -1 reads it from nouter_rt.
template <int NO = -1>
HECTOR_KERNEL
void SpScatter(int nouter_rt, const int* __restrict ptr, const int* __restrict idx,
               const double* __restrict val, const double* __restrict x,
               double* __restrict y) {
  const int nouter = NO >= 0 ? NO : nouter_rt;
  for (int o = 0; o < nouter; ++o) {
    const double xo = x[o];
    if (xo == 0.0) continue;
    for (int p = ptr[o]; p < ptr[o + 1]; ++p) y[idx[p]] += val[p] * xo;
  }
}

template <int NO = -1>
HECTOR_KERNEL
void SpGather(int nouter_rt, const int* __restrict ptr, const int* __restrict idx,
              const double* __restrict val, const double* __restrict x,
              double* __restrict y) {
  const int nouter = NO >= 0 ? NO : nouter_rt;
  for (int o = 0; o < nouter; ++o) {
    double acc = 0.0;
    for (int p = ptr[o]; p < ptr[o + 1]; ++p) acc += val[p] * x[idx[p]];
    y[o] += acc;
  }
}

// Compresses the nouter x ninner entries at(o, i) (exact zeros dropped).
template <class At>
HECTOR_KERNEL
void Compress(int nouter, int ninner, const At& at, int* __restrict ptr, int* __restrict idx,
              double* __restrict val) {
  int n = 0;
  ptr[0] = 0;
  for (int o = 0; o < nouter; ++o) {
    for (int i = 0; i < ninner; ++i) {
      const double v = at(o, i);
      if (v != 0.0) {
        idx[n] = i;
        val[n] = v;
        ++n;
      }
    }
    ptr[o + 1] = n;
  }
}

// y += P x for a full column-major n x n matrix with leading dimension ld (runtime n; fixed
// sizes use FixedMulRect)
HECTOR_KERNEL
void DenseMulAdd(int n, const double* __restrict P, int ld, const double* __restrict x,
                 double* __restrict y) {
  for (int l = 0; l < n; ++l) {
    const double xl = x[l];
    const double* col = P + static_cast<std::ptrdiff_t>(l) * ld;
    for (int r = 0; r < n; ++r) y[r] += col[r] * xl;
  }
}

// y = P x for a compile-time R x C column-major P with leading dimension ld, by columns
// (y = P(:, 0) x_0, then y += P(:, l) x_l: the order of Eigen's lazy fixed-size product)
template <int R, int C>
HECTOR_KERNEL
void FixedMulRect(const double* __restrict P, int ld, const double* __restrict x,
                  double* __restrict y) {
  {
    const double x0 = x[0];
    for (int r = 0; r < R; ++r) y[r] = P[r] * x0;
  }
  for (int l = 1; l < C; ++l) {
    const double xl = x[l];
    const double* __restrict col = P + static_cast<std::ptrdiff_t>(l) * ld;
    for (int r = 0; r < R; ++r) y[r] += col[r] * xl;
  }
}

// Y' = S' P (nv x n, column-major, leading dimension nv) for S (n x nv) compressed by
// columns and P (n x n, symmetric, leading dimension ldp); y is an n-vector scratch
template <int N>
HECTOR_KERNEL
void SparseTransposeTimesDense(int nv, int n_rt, const int* __restrict ptr,
                               const int* __restrict idx, const double* __restrict val,
                               const double* __restrict P, int ldp, double* __restrict y,
                               double* __restrict yt) {
  const int n = N > 0 ? N : n_rt;
  for (int i = 0; i < nv; ++i) {
    for (int r = 0; r < n; ++r) y[r] = 0.0;
    for (int p = ptr[i]; p < ptr[i + 1]; ++p) {
      const double v = val[p];
      const double* __restrict pl = P + static_cast<std::ptrdiff_t>(idx[p]) * ldp;
      for (int r = 0; r < n; ++r) y[r] += v * pl[r];
    }
    for (int r = 0; r < n; ++r) yt[static_cast<std::ptrdiff_t>(r) * nv + i] = y[r];
  }
}

// a' b over n entries with four partial sums (short dot products are otherwise bound by the
// latency of one chain of additions)
// (N >= 0 fixes n at compile time, -1 reads n_rt)
template <int N = -1>
HECTOR_KERNEL
double Dot(int n_rt, const double* __restrict a, const double* __restrict b) {
  const int n = N >= 0 ? N : n_rt;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

// x <- L^-1 x and x <- L^-T x for the lower n x n factor L at L (leading dimension ld) with
// the reciprocals of its diagonal in inv (no division on the critical path); N >= 0 fixes n
template <int N = -1>
HECTOR_KERNEL
void LowerSolve(int n_rt, const double* __restrict L, int ld,
                const double* __restrict inv, double* __restrict x) {
  const int n = N >= 0 ? N : n_rt;
  for (int j = 0; j < n; ++j) {
    const double* col = L + static_cast<std::ptrdiff_t>(j) * ld;
    const double xj = x[j] * inv[j];
    x[j] = xj;
    for (int i = j + 1; i < n; ++i) x[i] -= col[i] * xj;
  }
}

template <int N = -1>
HECTOR_KERNEL
void LowerTransposeSolve(int n_rt, const double* __restrict L, int ld,
                         const double* __restrict inv, double* __restrict x) {
  const int n = N >= 0 ? N : n_rt;
  for (int j = n - 1; j >= 0; --j) {
    const double* col = L + static_cast<std::ptrdiff_t>(j) * ld;
    x[j] = (x[j] - Dot(n - j - 1, col + j + 1, x + j + 1)) * inv[j];
  }
}

// g' x for one sparse row g of K nonzeros (indices idx, values val), summed in index order
// from 0 (the order of the runtime-length loop)
template <int K>
HECTOR_KERNEL
double RowDot(const int* __restrict idx, const double* __restrict val,
              const double* __restrict x) {
  double acc = 0.0;
  for (int p = 0; p < K; ++p) acc += val[p] * x[idx[p]];
  return acc;
}

// y += a g for one sparse row g of K nonzeros
template <int K>
HECTOR_KERNEL
void RowAxpy(const int* __restrict idx, const double* __restrict val, double a,
             double* __restrict y) {
  for (int p = 0; p < K; ++p) y[idx[p]] += val[p] * a;
}

// g' x for one sparse row g of K nonzeros, and y += a g (skipped for a = 0)
template <int K>
HECTOR_KERNEL
double RowDotAxpy(const int* __restrict idx, const double* __restrict val,
                  const double* __restrict x, double a, double* __restrict y) {
  if (a != 0.0) RowAxpy<K>(idx, val, a, y);
  return RowDot<K>(idx, val, x);
}

// y += G' x for G compressed by rows (SpScatter with rows of 2 to 5 nonzeros unrolled)
HECTOR_KERNEL
void SpScatterRows(int nrows, const int* __restrict ptr, const int* __restrict idx,
                   const double* __restrict val, const double* __restrict x,
                   double* __restrict y) {
  for (int r = 0; r < nrows; ++r) {
    const double xr = x[r];
    if (xr == 0.0) continue;
    const int p0 = ptr[r], e = ptr[r + 1];
    switch (e - p0) {
      case 2: RowAxpy<2>(idx + p0, val + p0, xr, y); continue;
      case 3: RowAxpy<3>(idx + p0, val + p0, xr, y); continue;
      case 4: RowAxpy<4>(idx + p0, val + p0, xr, y); continue;
      case 5: RowAxpy<5>(idx + p0, val + p0, xr, y); continue;
      default: break;
    }
    for (int p = p0; p < e; ++p) y[idx[p]] += val[p] * xr;
  }
}

// M += sigma g g' on the lower triangle for one sparse row g of K nonzeros (ascending indices
// idx, values val) of a column-major M with leading dimension ld
template <int K>
HECTOR_KERNEL
void RowPairUpdate(const int* __restrict idx, const double* __restrict val, double sigma,
                   double* __restrict m, int ld) {
  for (int a = 0; a < K; ++a) {
    const double va = sigma * val[a];
    double* col = m + static_cast<std::ptrdiff_t>(idx[a]) * ld;
    for (int b = a; b < K; ++b) col[idx[b]] += va * val[b];
  }
}

// In-place right-looking lower Cholesky of the leading columns of the n x n column-major
// matrix a (leading dimension n), blocked by panels of 4 columns: each panel is factorized
// column by column, then the trailing columns get one rank-4 update. Only the first ncols
// columns are eliminated, so the trailing block becomes their Schur complement (lower
// triangle). Pivots below kPivotRel times the original diagonal are raised to
// max(that floor, reg). inv_diag receives the ncols reciprocal pivots, diag is an n-vector
// scratch. N, NC > 0 fix n and ncols at compile time (fixed stage sizes). Returns the number of
// regularized pivots.
template <int N, int NC>
HECTOR_KERNEL
int CholeskyKernel(double* __restrict a, int n_rt, int ncols_rt, double* __restrict diag,
                   double* __restrict inv_diag, double reg) {
  const int n = N > 0 ? N : n_rt;
  const int ncols = NC >= 0 ? NC : ncols_rt;
  const std::ptrdiff_t ld = n;
  int regularized = 0;
  for (int j = 0; j < n; ++j) diag[j] = a[j * ld + j];
  for (int jb = 0; jb < ncols; jb += 4) {
    const int je = std::min(jb + 4, ncols);
    for (int j = jb; j < je; ++j) {
      double* __restrict cj = a + j * ld;
      double d = cj[j];
      const double floor = kPivotRel * std::max(diag[j], 1e-300);
      if (!(d > floor)) {  // zero, negative or NaN pivot: regularize
        d = std::max(floor, reg);
        ++regularized;
      }
      const double ljj = std::sqrt(d);
      cj[j] = ljj;
      const double inv = 1.0 / ljj;
      inv_diag[j] = inv;
      for (int i = j + 1; i < n; ++i) cj[i] *= inv;
      for (int c = j + 1; c < je; ++c) {
        const double f = cj[c];
        double* __restrict cc = a + c * ld;
        for (int i = c; i < n; ++i) cc[i] -= cj[i] * f;
      }
    }
    if (je >= n) break;  // no trailing columns (full factorization)
    internal::CholeskyPanelUpdate<N>(a, ld, n, jb, je);
  }
  return regularized;
}

}  // namespace internal

// ---------------------------------------------------------------------------------------------
// stage steps of the Newton system (square-root Riccati recursion)

template <int NU, int NX, int NX1>
HECTOR_SIMD_CLONES
int RiccatiSolver::FactorizeStage(const OcpQp& qp, int k) {
  // stage Riccati step: M = H + Sigma + G' Sigma G + [B A]' P_{k+1} [B A], then the inputs
  // are eliminated (Cholesky of the nu leading columns); the Schur complement is P_k
  Stage& s = st_[k];
  const OcpStage& d = qp.stages[k];
  auto& M = s.M;
  // compile-time sizes where given (negative: runtime)
  const int nu = NU >= 0 ? NU : s.nu;
  const int nx = NX >= 0 ? NX : s.nx;
  const int nx1_c = NX1 >= 0 ? NX1 : s.nx1;
  const int nv = nu + nx;
  const int ng = s.ng;
  int regularized = 0;
  constexpr int kNv = NU >= 0 && NX >= 0 ? NU + NX : -1;
  {
    // cost-to-go of the next stage first: M = [B A]' P_{k+1} [B A] with Y = P_{k+1} [B A],
    // written as whole columns (the product is symmetric; only the lower triangle is read
    // later, and full columns of compile-time length vectorize), else M = 0
    if (k < dims_.N && nx1_c > 0) {
      const Stage& n = st_[k + 1];
      const int nx1 = nx1_c;
      const double* P1 = n.M.data() + static_cast<std::ptrdiff_t>(n.nu) * n.nv + n.nu;
      const int* ptr = s.ba.ptr.data();
      const int* idx = s.ba.idx.data();
      const double* val = s.ba.val.data();
      // Y' = [B A]' P_{k+1} (nv x nx1, column-major): row i of Y' is column i of Y
      double* __restrict yt = ytmp_.data();
      internal::SparseTransposeTimesDense<(NX1 > 0 ? NX1 : 0)>(nv, nx1, ptr, idx, val, P1, n.nv,
                                                      yvec_.data(), yt);
      // column j of [B A]' Y: sum over the nonzeros (l, j) of [B A] of [B A](l, j) Y'(:, l)
      const int len = kNv >= 0 ? kNv : nv;
      for (int j = 0; j < nv; ++j) {
        double* __restrict mj = M.data() + static_cast<std::ptrdiff_t>(j) * nv;
        int p = ptr[j];
        const int e = ptr[j + 1];
        if (p == e) {
          for (int i = 0; i < len; ++i) mj[i] = 0.0;
          continue;
        }
        if (p + 1 < e) {
          const double v0 = val[p], v1 = val[p + 1];
          const double* __restrict y0 = yt + static_cast<std::ptrdiff_t>(idx[p]) * nv;
          const double* __restrict y1 = yt + static_cast<std::ptrdiff_t>(idx[p + 1]) * nv;
          for (int i = 0; i < len; ++i) mj[i] = v0 * y0[i] + v1 * y1[i];
          p += 2;
        } else {
          const double v = val[p];
          const double* __restrict yl = yt + static_cast<std::ptrdiff_t>(idx[p]) * nv;
          for (int i = 0; i < len; ++i) mj[i] = v * yl[i];
          ++p;
        }
        for (; p + 1 < e; p += 2) {
          const double v0 = val[p], v1 = val[p + 1];
          const double* __restrict y0 = yt + static_cast<std::ptrdiff_t>(idx[p]) * nv;
          const double* __restrict y1 = yt + static_cast<std::ptrdiff_t>(idx[p + 1]) * nv;
          for (int i = 0; i < len; ++i) mj[i] += v0 * y0[i] + v1 * y1[i];
        }
        if (p < e) {
          const double v = val[p];
          const double* __restrict yl = yt + static_cast<std::ptrdiff_t>(idx[p]) * nv;
          for (int i = 0; i < len; ++i) mj[i] += v * yl[i];
        }
      }
    } else {
      for (int j = 0; j < nv; ++j) {
        double* __restrict mj = M.data() + static_cast<std::ptrdiff_t>(j) * nv;
        for (int i = j; i < nv; ++i) mj[i] = 0.0;
      }
    }
    // + stage Hessian + box barrier + proximal term (lower triangle; the Hessian comes from
    // its compressed form, so the dense stage data is not re-read)
    for (int j = 0; j < nv; ++j) {
      double* __restrict mj = M.data() + static_cast<std::ptrdiff_t>(j) * nv;
      for (int p = s.h.ptr[j]; p < s.h.ptr[j + 1]; ++p) {
        if (s.h.idx[p] >= j) mj[s.h.idx[p]] += s.h.val[p];
      }
      mj[j] += sigma_(s.oc + j) + reg_;
    }
    // general rows: G' Sigma G
    if (ng > 0 && s.dense_g) {
      const auto sg = sigma_.segment(s.oc + s.nv, s.ng).cwiseSqrt();
      s.W.leftCols(s.nu).noalias() = sg.asDiagonal() * d.D;
      if (s.nx > 0) s.W.rightCols(s.nx).noalias() = sg.asDiagonal() * d.C;
      M.selfadjointView<Eigen::Lower>().rankUpdate(s.W.transpose());
    } else if (ng > 0) {
      const int* ptr = s.g.ptr.data();
      const int* idx = s.g.idx.data();
      const double* val = s.g.val.data();
      const double* sg = sigma_.data() + s.oc + s.nv;
      double* __restrict m = M.data();
      // rows of 2 to 6 nonzeros (short rows such as a contact's friction and moment rows)
      // with compile-time counts (every pair of nonzeros updates another entry, so the order within
      // a row does not matter; the rows keep their order)
      for (int r = 0; r < ng; ++r) {
        const int p0 = ptr[r], e = ptr[r + 1];
        const double sr = sg[r];
        switch (e - p0) {
          case 2: internal::RowPairUpdate<2>(idx + p0, val + p0, sr, m, nv); continue;
          case 3: internal::RowPairUpdate<3>(idx + p0, val + p0, sr, m, nv); continue;
          case 4: internal::RowPairUpdate<4>(idx + p0, val + p0, sr, m, nv); continue;
          case 5: internal::RowPairUpdate<5>(idx + p0, val + p0, sr, m, nv); continue;
          case 6: internal::RowPairUpdate<6>(idx + p0, val + p0, sr, m, nv); continue;
          default: break;
        }
        for (int a = p0; a < e; ++a) {
          const double va = sr * val[a];
          double* col = m + static_cast<std::ptrdiff_t>(idx[a]) * nv;
          for (int b = a; b < e; ++b) col[idx[b]] += va * val[b];
        }
      }
    }
    if (k > 0 || nx == 0) {
      // eliminate the inputs; the Schur complement is P_k: store it full (symmetric)
      regularized += internal::CholeskyKernel<(NU >= 0 && NX >= 0 ? NU + NX : -1), NU>(
          M.data(), nv, nu, diag_.data(), s.inv_l.data(), reg_);
      for (int j = nu; j < nv; ++j) {
        for (int i = j + 1; i < nv; ++i) M(j, i) = M(i, j);
      }
    } else {
      // P_0 factor for the initial state
      regularized += internal::CholeskyKernel<(NU >= 0 && NX >= 0 ? NU + NX : -1),
                                    (NU >= 0 && NX >= 0 ? NU + NX : -1)>(
          M.data(), nv, nv, diag_.data(), s.inv_l.data(), reg_);
    }
  }
  return regularized;
}

template <int NU, int NX, int NX1>
HECTOR_SIMD_CLONES
void RiccatiSolver::BackwardStage(int k, const double* grad, const double* rdv, PrdMode prd) {
  const Stage& s = st_[k];
  const int nu = NU >= 0 ? NU : s.nu;
  const int nx = NX >= 0 ? NX : s.nx;
  const int nx1 = NX1 >= 0 ? NX1 : s.nx1;
  constexpr int kNv = NU >= 0 && NX >= 0 ? NU + NX : -1;
  const int nv = nu + nx;
  double* __restrict h = hvec_.data();
  {
    const double* __restrict gk = grad + s.oz;
    const double* __restrict rk = rho_.data() + s.oc;
    for (int i = 0; i < nv; ++i) h[i] = gk[i] + rk[i];
  }
  if (s.ng > 0) {
    internal::SpScatterRows(s.ng, s.g.ptr.data(), s.g.idx.data(), s.g.val.data(), rho_.data() + s.oc + nv,
                  h);
  }
  if (k < dims_.N && nx1 > 0) {
    const Stage& n = st_[k + 1];
    const double* P1 = n.M.data() + static_cast<std::ptrdiff_t>(n.nu) * n.nv + n.nu;
    double* __restrict w = wvec_.data();
    const double* __restrict pn = pvec_.data() + n.ox;
    // w = p_{k+1} + P_{k+1} rd_k
    double* __restrict q = prd_.data() + s.op;
    if (prd == kPrdZero) {
      for (int i = 0; i < nx1; ++i) w[i] = pn[i];
    } else if (prd == kPrdReuse) {
      for (int i = 0; i < nx1; ++i) w[i] = pn[i] + q[i];
    } else {
      if constexpr (NX1 > 0) {
        internal::FixedMulRect<NX1, NX1>(P1, n.nv, rdv + s.op, q);
      } else {
        for (int i = 0; i < nx1; ++i) q[i] = 0.0;
        internal::DenseMulAdd(nx1, P1, n.nv, rdv + s.op, q);
      }
      for (int i = 0; i < nx1; ++i) w[i] = pn[i] + q[i];
    }
    internal::SpGather<kNv>(nv, s.ba.ptr.data(), s.ba.idx.data(), s.ba.val.data(), w, h);
  }
  double* __restrict lu = lu_.data() + s.oz;
  for (int i = 0; i < nu; ++i) lu[i] = h[i];
  internal::LowerSolve<NU>(nu, s.M.data(), nv, s.inv_l.data(), lu);
  double* __restrict p = pvec_.data() + s.ox;
  if constexpr (NU > 0 && NX > 0) {
    // p = h_x - L_xu l_u, the product by columns first (the order of Eigen's lazy product; a
    // plain loop vectorizes in each clone, Eigen's packets are fixed by the file's flags)
    double* __restrict t = tvec_.data();
    internal::FixedMulRect<NX, NU>(s.M.data() + nu, nv, lu, t);
    for (int i = 0; i < NX; ++i) p[i] = h[nu + i] - t[i];
  } else {
    for (int i = 0; i < nx; ++i) p[i] = h[nu + i];
    for (int j = 0; j < nu; ++j) {
      const double* __restrict col = s.M.data() + static_cast<std::ptrdiff_t>(j) * nv + nu;
      const double lj = lu[j];
      for (int i = 0; i < nx; ++i) p[i] -= col[i] * lj;
    }
  }
}

template <int NU, int NX, int NX1>
HECTOR_SIMD_CLONES
void RiccatiSolver::ForwardStage(int k, const double* rdv, double* check, bool need_pi) {
  const Stage& s = st_[k];
  const int nu = NU >= 0 ? NU : s.nu;
  const int nx = NX >= 0 ? NX : s.nx;
  const int nx1 = NX1 >= 0 ? NX1 : s.nx1;
  constexpr int kNv = NU >= 0 && NX >= 0 ? NU + NX : -1;
  const int nv = nu + nx;
  double* __restrict du = dz_.data() + s.oz;
  const double* __restrict dx = du + nu;
  const double* __restrict lu = lu_.data() + s.oz;
  if constexpr (NU > 0 && NX > 0) {
    // du = -l_u - L_xu' dx
    Eigen::Map<Eigen::Matrix<double, NU, 1>> du_m(du);
    du_m =
        -Eigen::Map<const Eigen::Matrix<double, NU, 1>>(lu) -
        Eigen::Map<const Eigen::Matrix<double, NX, NU>, 0, Eigen::OuterStride<>>(
            s.M.data() + nu, Eigen::OuterStride<>(nv))
            .transpose()
            .lazyProduct(Eigen::Map<const Eigen::Matrix<double, NX, 1>>(dx));
  } else {
    for (int j = 0; j < nu; ++j) {
      const double* __restrict col = s.M.data() + static_cast<std::ptrdiff_t>(j) * nv + nu;
      du[j] = -lu[j] - internal::Dot<NX>(nx, col, dx);
    }
  }
  internal::LowerTransposeSolve<NU>(nu, s.M.data(), nv, s.inv_l.data(), du);
  if (k < dims_.N) {
    const Stage& n = st_[k + 1];
    double* __restrict dx1 = dz_.data() + n.oz + n.nu;
    for (int i = 0; i < nx1; ++i) dx1[i] = rdv[s.op + i];
    internal::SpScatter<kNv>(nv, s.ba.ptr.data(), s.ba.idx.data(), s.ba.val.data(), du, dx1);
  }
  if (k < dims_.N && need_pi) {
    const Stage& n = st_[k + 1];
    const double* __restrict dx1 = dz_.data() + n.oz + n.nu;
    // pi_k = P_{k+1} dx_{k+1} + p_{k+1}
    const double* P1 = n.M.data() + static_cast<std::ptrdiff_t>(n.nu) * n.nv + n.nu;
    double* __restrict pik = pi_new_.data() + s.op;
    const double* __restrict pn = pvec_.data() + n.ox;
    if constexpr (NX1 > 0) {
      internal::FixedMulRect<NX1, NX1>(P1, n.nv, dx1, pik);
      for (int i = 0; i < NX1; ++i) pik[i] += pn[i];
    } else {
      for (int i = 0; i < nx1; ++i) pik[i] = pn[i];
      internal::DenseMulAdd(nx1, P1, n.nv, dx1, pik);
    }
    double c = *check;
    for (int i = 0; i < nx1; ++i) c += pik[i];
    *check = c;
  }
  // row steps
  double* __restrict dv = dv_.data() + s.oc;
  for (int i = 0; i < nv; ++i) dv[i] = du[i];
  if (s.ng > 0) {
    // dv_g = G dz (assigned row by row)
    double* __restrict dvg = dv + nv;
    const int* __restrict ptr = s.g.ptr.data();
    const int* __restrict idx = s.g.idx.data();
    const double* __restrict val = s.g.val.data();
    for (int r = 0; r < s.ng; ++r) {
      const int p0 = ptr[r], e = ptr[r + 1];
      switch (e - p0) {
        case 2: dvg[r] = internal::RowDot<2>(idx + p0, val + p0, du); continue;
        case 3: dvg[r] = internal::RowDot<3>(idx + p0, val + p0, du); continue;
        case 4: dvg[r] = internal::RowDot<4>(idx + p0, val + p0, du); continue;
        case 5: dvg[r] = internal::RowDot<5>(idx + p0, val + p0, du); continue;
        default: break;
      }
      double acc = 0.0;
      for (int p = p0; p < e; ++p) acc += val[p] * du[idx[p]];
      dvg[r] = acc;
    }
  }
}

template <int NU, int NX, int NX1>
RiccatiSolver::StageKernels RiccatiSolver::StageKernels::For() {
  StageKernels k;
  k.nu_ = NU;
  k.nx_ = NX;
  k.nx1_ = NX1;
  k.factorize_ = &RiccatiSolver::FactorizeStage<NU, NX, NX1>;
  k.backward_ = &RiccatiSolver::BackwardStage<NU, NX, NX1>;
  k.forward_ = &RiccatiSolver::ForwardStage<NU, NX, NX1>;
  return k;
}

}  // namespace hector::qp
