// Shared loop kernel of the solvers' right-looking Cholesky factorizations (RiccatiSolver's
// stage factorization, DenseSolver::Factorize): after a panel of columns [jb, je) of the
// column-major matrix a (leading dimension ld, n rows and columns) is factorized, its trailing
// columns c >= je get the panel's update on their lower triangle (rows i >= c):
//   a(i, c) -= sum_{t in [jb, je)} a(i, t) a(c, t).
// Panels of 4 and 2 columns are fused (one pass per trailing column); other widths go column by
// column and skip zero factors. N > 0 fixes n at compile time. Plain loops: each solver's
// AVX2 clone (hector/common/simd_clones.h) vectorizes them.
#pragma once

#include <cstddef>

#include "hector/common/simd_clones.h"

namespace hector::qp::internal {

template <int N = -1>
HECTOR_KERNEL void CholeskyPanelUpdate(double* __restrict a, std::ptrdiff_t ld, int n_rt, int jb,
                                       int je) {
  const int n = N > 0 ? N : n_rt;
  if (je - jb == 4) {
    const double* __restrict l0 = a + jb * ld;
    const double* __restrict l1 = l0 + ld;
    const double* __restrict l2 = l1 + ld;
    const double* __restrict l3 = l2 + ld;
    for (int c = je; c < n; ++c) {
      const double f0 = l0[c], f1 = l1[c], f2 = l2[c], f3 = l3[c];
      double* __restrict cc = a + c * ld;
      for (int i = c; i < n; ++i) cc[i] -= l0[i] * f0 + l1[i] * f1 + l2[i] * f2 + l3[i] * f3;
    }
  } else if (je - jb == 2) {
    const double* __restrict l0 = a + jb * ld;
    const double* __restrict l1 = l0 + ld;
    for (int c = je; c < n; ++c) {
      const double f0 = l0[c], f1 = l1[c];
      double* __restrict cc = a + c * ld;
      for (int i = c; i < n; ++i) cc[i] -= l0[i] * f0 + l1[i] * f1;
    }
  } else {
    for (int c = je; c < n; ++c) {
      double* __restrict cc = a + c * ld;
      for (int t = jb; t < je; ++t) {
        const double* __restrict lt = a + t * ld;
        const double f = lt[c];
        if (f == 0.0) continue;
        for (int i = c; i < n; ++i) cc[i] -= lt[i] * f;
      }
    }
  }
}

}  // namespace hector::qp::internal
