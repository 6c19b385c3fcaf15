#include "hector/qp/riccati_solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "hector/common/error.h"
#include "hector/common/simd_clones.h"
#include "hector/qp/riccati_kernels.h"

// The iteration's member functions carry HECTOR_SIMD_CLONES (an AVX2 clone beside baseline
// x86-64, simd_clones.h); its loop kernels are HECTOR_KERNEL (inlined into each clone). The
// stage steps and the loop kernels are in riccati_kernels.h; this file compiles the generic
// (runtime-size) stage steps.

namespace hector::qp {

namespace {

using internal::Compress;
using internal::LowerSolve;
using internal::LowerTransposeSolve;
using internal::RowDotAxpy;
using internal::SpGather;
using internal::SpScatter;

bool Finite(double b) { return std::abs(b) < kInf; }

// interior-point constants
constexpr double kTau = 0.995;         // fraction to the boundary
constexpr double kSlack0 = 1.0;        // minimum initial slack
constexpr double kRegRel = 1e-11;      // proximal regularization relative to the Hessian scale
constexpr double kConvexRel = 1e-9;    // convexity check shift relative to the diagonal
constexpr int kDefaultMaxIterations = 200;
constexpr double kSigmaEqRel = 1e6;    // 1 / (proximal dual term) of equality rows, relative
constexpr double kMinStart = 1e-4;     // floor of starting slacks and multipliers
// stages with at least this many variables and a denser G use Eigen's blocked rank update
constexpr int kDenseMinSize = 32;
constexpr double kDenseFraction = 0.3;
constexpr double kGapFactor = 10.0;   // duality gap tolerance / complementarity tolerance
// floor of the per-side complementarity tolerance: per side lam s is about mu, which the
// Newton steps cannot push far below 1e-10 without losing the dual residual
constexpr double kSideFloor = 1e-7;
// iterations without a better merit (worst measure / tolerance) before the solve gives up with
// kNumericalError: near mu = 0 the Newton steps lose accuracy and the iterate only drifts
constexpr int kStallIterations = 10;
constexpr double kRefineMerit = 10.0;  // merit below which Newton steps get one refinement
// ... when the dual or complementarity tolerance is below this (the Newton steps' rounding,
// about 1e-10 relative, only limits tighter tolerances; the MPC's 1e-5 solves take the same
// iterations without refinement, mpc_bench)
constexpr double kRefineTolerance = 1e-7;
// warm start: floor of slacks and multipliers, and of their product (MPC sequences: the
// previous multipliers kept with these floors need about 25 % fewer iterations than
// re-centring every side at lam s = 1, tests/qp/riccati_solver_test.cc and mpc_bench)
constexpr double kWarmFloor = 1e-2;
constexpr double kWarmMinProduct = 1e-1;

// warm start of one side at distance dist from its bound with the previous multiplier *lam
// (0 when the side was not finite before): slack and multiplier at least kWarmFloor, their
// product at least kWarmMinProduct (both scaled up by the same factor)
HECTOR_KERNEL
void WarmSide(double dist, double* s, double* lam) {
  double sv = std::max(dist, kWarmFloor), lv = std::max(*lam, kWarmFloor);
  const double prod = sv * lv;
  if (prod < kWarmMinProduct) {
    const double f = std::sqrt(kWarmMinProduct / prod);
    sv *= f;
    lv *= f;
  }
  *s = sv;
  *lam = lv;
}

HECTOR_KERNEL
double InfNorm(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return v.size() > 0 ? v.lpNorm<Eigen::Infinity>() : 0.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// setup

RiccatiSolver::RiccatiSolver(std::span<const StageKernels> fixed_stages)
    : fixed_stages_(fixed_stages.begin(), fixed_stages.end()) {}

int RiccatiSolver::fixed_stage_count() const {
  const StageKernels generic = StageKernels::For<-1, -1, -1>();
  int count = 0;
  for (const StageKernels& k : stage_kernels_) count += k.factorize_ != generic.factorize_;
  return count;
}

std::string_view RiccatiSolver::SimdPath() {
#if HECTOR_HAS_SIMD_CLONES
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3 (AVX2)" : "x86-64 baseline";
#else
  return "build flags";
#endif
}

void RiccatiSolver::SetupOcp(const OcpDims& d, const QpOptions& options) {
  HECTOR_DEMAND(d.N >= 0);
  HECTOR_DEMAND(static_cast<int>(d.nx.size()) == d.N + 1);
  HECTOR_DEMAND(static_cast<int>(d.nu.size()) == d.N + 1);
  HECTOR_DEMAND(static_cast<int>(d.ng.size()) == d.N + 1);
  dims_ = d;
  options_ = options;
  st_.assign(d.N + 1, Stage{});
  nz_ = nc_ = npi_ = nxs_ = 0;
  int max_nv = 1, max_nx = 1;
  for (int k = 0; k <= d.N; ++k) {
    Stage& s = st_[k];
    s.nx = d.nx[k];
    s.nu = d.nu[k];
    s.ng = d.ng[k];
    HECTOR_DEMAND(s.nx >= 0 && s.nu >= 0 && s.ng >= 0);
    s.nx1 = k < d.N ? d.nx[k + 1] : 0;
    s.nv = s.nu + s.nx;
    s.nc = s.nv + s.ng;
    s.oz = nz_;
    s.oc = nc_;
    s.op = npi_;
    s.ox = nxs_;
    nz_ += s.nv;
    nc_ += s.nc;
    npi_ += s.nx1;
    nxs_ += s.nx;
    s.M.setZero(s.nv, s.nv);
    s.inv_l.setZero(s.nv);
    if (s.nv >= kDenseMinSize && s.ng > 0) s.W.setZero(s.ng, s.nv);
    s.ba.ptr.assign(s.nv + 1, 0);
    s.ba.idx.assign(static_cast<std::size_t>(s.nx1) * s.nv, 0);
    s.ba.val.assign(static_cast<std::size_t>(s.nx1) * s.nv, 0.0);
    s.g.ptr.assign(s.ng + 1, 0);
    s.g.idx.assign(static_cast<std::size_t>(s.ng) * s.nv, 0);
    s.g.val.assign(static_cast<std::size_t>(s.ng) * s.nv, 0.0);
    s.h.ptr.assign(s.nv + 1, 0);
    s.h.idx.assign(static_cast<std::size_t>(s.nv) * s.nv, 0);
    s.h.val.assign(static_cast<std::size_t>(s.nv) * s.nv, 0.0);
    max_nv = std::max(max_nv, s.nv);
    max_nx = std::max(max_nx, std::max(s.nx, s.nx1));
  }
  for (Eigen::VectorXd* v : {&z_, &dz_, &dz_aff_, &lu_, &gt_, &hz_, &aty_, &ref_e_, &sv_dz_}) {
    v->setZero(nz_);
  }
  for (Eigen::VectorXd* v : {&pi_, &pi_new_, &rd_, &zero_pi_, &sv_pi_, &prd_}) v->setZero(npi_);
  for (Eigen::VectorXd* v :
       {&lam_l_, &lam_u_, &s_l_, &s_u_, &lb_, &ub_, &mask_l_, &mask_u_, &v_, &rl_, &ru_, &sigma_,
        &rho_, &dv_, &ds_l_, &ds_u_, &dlam_l_, &dlam_u_, &ds_l_aff_, &ds_u_aff_, &dlam_l_aff_,
        &dlam_u_aff_, &rcl_, &rcu_, &y_, &mask_e_, &y_eq_, &dy_eq_, &inv_sl_, &inv_su_,
        &inv_bl_, &inv_bu_, &zero_nc_, &sv_dv_, &sv_dsl_, &sv_dsu_, &sv_dll_, &sv_dlu_, &sv_dye_}) {
    v->setZero(nc_);
  }
  pvec_.setZero(nxs_);
  side_l_.setZero(nc_);
  side_u_.setZero(nc_);
  side_e_.setZero(nc_);
  side_any_.setZero(nc_);
  // every stage's kernels, once: the first listed ones of its shape (a size of -1 matches
  // any), else the generic ones
  stage_kernels_.assign(d.N + 1, StageKernels::For<-1, -1, -1>());
  auto fits = [](int fixed, int size) { return fixed < 0 || fixed == size; };
  for (int k = 0; k <= d.N; ++k) {
    const Stage& s = st_[k];
    for (const StageKernels& f : fixed_stages_) {
      if (fits(f.nu_, s.nu) && fits(f.nx_, s.nx) && fits(f.nx1_, s.nx1)) {
        stage_kernels_[k] = f;
        break;
      }
    }
  }
  hvec_.setZero(max_nv);
  diag_.setZero(max_nv);
  wvec_.setZero(max_nx);
  tvec_.setZero(max_nx);
  hcheck_.setZero(max_nv, max_nv);
  ytmp_.setZero(max_nv, max_nx);
  yvec_.setZero(max_nx);
  is_setup_ = true;
  have_previous_ = false;
}

void RiccatiSolver::Setup(const QpDims& dims, const QpOptions& options) {
  HECTOR_DEMAND(dims.n >= 0 && dims.m >= 0);
  qp_dims_ = dims;
  OcpDims d;
  d.N = 0;
  d.nx = {0};
  d.nu = {dims.n};
  d.ng = {dims.m};
  dense_qp_ = OcpQp(d);
  dense_sol_ = OcpSolution(d);
  SetupOcp(d, options);
}

// ---------------------------------------------------------------------------------------------
// dense adapter

QpStatus RiccatiSolver::Solve(const QpProblem& p, bool warm_start, QpSolution* solution) {
  HECTOR_DEMAND(solution != nullptr);
  if (!is_setup_ || !(p.dims() == qp_dims_) || dims_.N != 0) {
    solution->info = SolveInfo{};
    solution->info.status = QpStatus::kNotSetUp;
    solution->info.solver = name();
    return QpStatus::kNotSetUp;
  }
  OcpStage& s = dense_qp_.stages[0];
  s.R = p.H;
  s.r = p.g;
  s.D = p.A;
  s.lbu = p.lb;
  s.ubu = p.ub;
  s.lg = p.lbA;
  s.ug = p.ubA;
  const QpStatus status = SolveOcp(dense_qp_, warm_start, &dense_sol_);
  solution->x = dense_sol_.u[0];
  solution->y_bound = dense_sol_.y_u[0];
  solution->y_constraint = dense_sol_.y_g[0];
  solution->info = dense_sol_.info;
  solution->info.objective += p.objective_constant;
  return status;
}

// ---------------------------------------------------------------------------------------------
// stage data: compressed blocks and the convexity check

HECTOR_SIMD_CLONES
void RiccatiSolver::PrepareStages(const OcpQp& qp) {
  // stage Hessians and compressed [B A], G = [D C], H (the zero pattern may change per solve);
  // every block is read once, column by column (contiguous in the column-major stage data)
  for (int k = 0; k <= dims_.N; ++k) {
    Stage& s = st_[k];
    const OcpStage& d = qp.stages[k];
    const int nu = s.nu, nx = s.nx, nv = s.nv;
    // H = [R S; S' Q] by columns: column j < nu is [R(:, j); S'(:, j)] = [R(:, j); S(j, :)'],
    // column nu + c is [S(:, c); Q(:, c)]
    {
      int* __restrict ptr = s.h.ptr.data();
      int* __restrict idx = s.h.idx.data();
      double* __restrict val = s.h.val.data();
      int n = 0;
      ptr[0] = 0;
      auto put = [&](int i, double v) {
        if (v != 0.0) {
          idx[n] = i;
          val[n] = v;
          ++n;
        }
      };
      for (int j = 0; j < nu; ++j) {
        const double* __restrict rj = d.R.data() + static_cast<std::ptrdiff_t>(j) * nu;
        for (int i = 0; i < nu; ++i) put(i, rj[i]);
        for (int c = 0; c < nx; ++c) put(nu + c, d.S(j, c));
        ptr[j + 1] = n;
      }
      for (int c = 0; c < nx; ++c) {
        const double* __restrict sc = d.S.data() + static_cast<std::ptrdiff_t>(c) * nu;
        const double* __restrict qc = d.Q.data() + static_cast<std::ptrdiff_t>(c) * nx;
        for (int i = 0; i < nu; ++i) put(i, sc[i]);
        for (int i = 0; i < nx; ++i) put(nu + i, qc[i]);
        ptr[nu + c + 1] = n;
      }
    }
    if (k < dims_.N) {
      // [B A] by columns
      const int nx1 = s.nx1;
      int* __restrict ptr = s.ba.ptr.data();
      int* __restrict idx = s.ba.idx.data();
      double* __restrict val = s.ba.val.data();
      int n = 0;
      ptr[0] = 0;
      for (int j = 0; j < nv; ++j) {
        const double* __restrict col =
            j < nu ? d.B.data() + static_cast<std::ptrdiff_t>(j) * nx1
                   : d.A.data() + static_cast<std::ptrdiff_t>(j - nu) * nx1;
        for (int i = 0; i < nx1; ++i) {
          const double v = col[i];
          if (v != 0.0) {
            idx[n] = i;
            val[n] = v;
            ++n;
          }
        }
        ptr[j + 1] = n;
      }
    }
    Compress(s.ng, s.nv, [&](int r, int j) { return j < nu ? d.D(r, j) : d.C(r, j - nu); },
             s.g.ptr.data(), s.g.idx.data(), s.g.val.data());
    s.dense_g = s.W.size() > 0 && s.g.nnz() > kDenseFraction * s.ng * s.nv;
  }
}

HECTOR_SIMD_CLONES
bool RiccatiSolver::CheckConvexity(const OcpQp& qp) {
  // SPEC 6: the Hessian is block diagonal over stages; each [R S; S' Q] must be PSD
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    if (s.nv == 0) continue;
    // diagonal stage Hessian (typical MPC weights): PSD iff no negative diagonal entry
    bool diagonal = true;
    for (int j = 0; j < s.nv && diagonal; ++j) {
      for (int p = s.h.ptr[j]; p < s.h.ptr[j + 1]; ++p) diagonal = diagonal && s.h.idx[p] == j;
    }
    if (diagonal) {  // same shifted test as the Cholesky below
      double dscale = 1.0;
      for (int p = 0; p < s.h.nnz(); ++p) dscale = std::max(dscale, std::abs(s.h.val[p]));
      for (int p = 0; p < s.h.nnz(); ++p) {
        if (!std::isfinite(s.h.val[p]) || !(s.h.val[p] + kConvexRel * dscale > 0.0)) return false;
      }
      continue;
    }
    auto h = hcheck_.topLeftCorner(s.nv, s.nv);
    h.setZero();
    for (int j = 0; j < s.nv; ++j) {
      for (int p = s.h.ptr[j]; p < s.h.ptr[j + 1]; ++p) h(s.h.idx[p], j) = s.h.val[p];
    }
    double scale = 1.0;
    for (int i = 0; i < s.nv; ++i) scale = std::max(scale, std::abs(h(i, i)));
    if (!h.allFinite()) return false;
    // asymmetric Hessian blocks: compare against the symmetric part (only lower is used)
    const double shift = kConvexRel * scale;
    for (int i = 0; i < s.nv; ++i) h(i, i) += shift;
    // plain Cholesky without regularization
    for (int j = 0; j < s.nv; ++j) {
      double dj = h(j, j);
      for (int c = 0; c < j; ++c) dj -= h(j, c) * h(j, c);
      if (!(dj > 0.0)) return false;
      const double ljj = std::sqrt(dj);
      h(j, j) = ljj;
      for (int i = j + 1; i < s.nv; ++i) {
        double a = h(i, j);
        for (int c = 0; c < j; ++c) a -= h(i, c) * h(j, c);
        h(i, j) = a / ljj;
      }
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// iterate initialization and residuals

HECTOR_SIMD_CLONES
void RiccatiSolver::InitIterate(const OcpQp& qp, bool warm) {
  double hscale = 1.0;
  bscale_ = 1.0;
  n_sides_ = 0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    const OcpStage& d = qp.stages[k];
    lb_.segment(s.oc, s.nu) = d.lbu;
    ub_.segment(s.oc, s.nu) = d.ubu;
    lb_.segment(s.oc + s.nu, s.nx) = d.lbx;
    ub_.segment(s.oc + s.nu, s.nx) = d.ubx;
    lb_.segment(s.oc + s.nv, s.ng) = d.lg;
    ub_.segment(s.oc + s.nv, s.ng) = d.ug;
    for (int i = 0; i < s.nu; ++i) hscale = std::max(hscale, std::abs(d.R(i, i)));
    for (int i = 0; i < s.nx; ++i) hscale = std::max(hscale, std::abs(d.Q(i, i)));
    if (s.nx1 > 0) bscale_ = std::max(bscale_, InfNorm(d.b));
  }
  for (int i = 0; i < nc_; ++i) {
    const bool fl = Finite(lb_(i)), fu = Finite(ub_(i));
    // equality rows (lb == ub) get a free multiplier and a proximal dual term instead of two
    // tight slacks, whose multipliers would cancel and stall the dual residual
    const bool eq = fl && fu && lb_(i) == ub_(i);
    mask_e_(i) = eq ? 1.0 : 0.0;
    mask_l_(i) = fl && !eq ? 1.0 : 0.0;
    mask_u_(i) = fu && !eq ? 1.0 : 0.0;
    if (fl) bscale_ = std::max(bscale_, std::abs(lb_(i)));
    else lb_(i) = 0.0;
    if (fu) bscale_ = std::max(bscale_, std::abs(ub_(i)));
    else ub_(i) = 0.0;
    inv_bl_(i) = 1.0 / std::max(1.0, std::abs(lb_(i)));
    inv_bu_(i) = 1.0 / std::max(1.0, std::abs(ub_(i)));
    n_sides_ += static_cast<int>(mask_l_(i) + mask_u_(i));
  }
  // compact lists of the finite sides (the Newton step loops run over these only); the step
  // entries of infinite sides stay zero
  n_l_ = n_u_ = n_e_ = n_any_ = 0;
  for (int k = 0; k <= dims_.N; ++k) {
    Stage& s = st_[k];
    s.any_begin = n_any_;
    for (int i = s.oc; i < s.oc + s.nc; ++i) {
      if (mask_l_(i) > 0.0) side_l_[n_l_++] = i;
      if (mask_u_(i) > 0.0) side_u_[n_u_++] = i;
      if (mask_e_(i) > 0.0) side_e_[n_e_++] = i;
      if (mask_l_(i) + mask_u_(i) + mask_e_(i) > 0.0) side_any_[n_any_++] = i;
    }
    s.any_end = n_any_;
  }
  for (Eigen::VectorXd* v : {&ds_l_, &ds_u_, &dlam_l_, &dlam_u_, &dy_eq_, &rho_, &sigma_}) {
    v->setZero();
  }
  reg_ = kRegRel * hscale;
  sigma_eq_ = kSigmaEqRel * hscale;

  if (!warm) {
    z_.setZero();
    pi_.setZero();
    y_eq_.setZero();
  }
  // row values of the starting point
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    v_.segment(s.oc, s.nv) = z_.segment(s.oz, s.nv);
    v_.segment(s.oc + s.nv, s.ng).setZero();
    SpGather(s.ng, s.g.ptr.data(), s.g.idx.data(), s.g.val.data(), z_.data() + s.oz,
             v_.data() + s.oc + s.nv);
  }
  if (warm) {
    // warm start: slacks from the new row values and the previous multipliers, both kept
    // away from zero and with every product lam s at least kWarmMinProduct, so that sides
    // active in the previous solution keep their multiplier estimate (re-centring them at
    // lam s = 1 throws that information away and costs iterations after a shift)
    for (int i = 0; i < nc_; ++i) {
      if (mask_e_(i) == 0.0) y_eq_(i) = 0.0;
      if (mask_l_(i) > 0.0) {
        WarmSide(v_(i) - lb_(i), &s_l_(i), &lam_l_(i));
      } else {
        s_l_(i) = 1.0;
        lam_l_(i) = 0.0;
      }
      if (mask_u_(i) > 0.0) {
        WarmSide(ub_(i) - v_(i), &s_u_(i), &lam_u_(i));
      } else {
        s_u_(i) = 1.0;
        lam_u_(i) = 0.0;
      }
    }
    return;
  }
  // centred slacks and multipliers: lam s = 1 on every finite side
  for (int i = 0; i < nc_; ++i) {
    if (mask_l_(i) > 0.0) {
      s_l_(i) = std::max(v_(i) - lb_(i), kSlack0);
      lam_l_(i) = 1.0 / s_l_(i);
    } else {
      s_l_(i) = 1.0;
      lam_l_(i) = 0.0;
    }
    if (mask_u_(i) > 0.0) {
      s_u_(i) = std::max(ub_(i) - v_(i), kSlack0);
      lam_u_(i) = 1.0 / s_u_(i);
    } else {
      s_u_(i) = 1.0;
      lam_u_(i) = 0.0;
    }
  }
}

HECTOR_SIMD_CLONES
void RiccatiSolver::ComputeResiduals(const OcpQp& qp) {
  // one pass over the stages; the sums (gap, duality gap, objective) keep the order of the
  // plain row-by-row evaluation (rows without a finite side add exact zeros and are skipped),
  // so the iterates do not depend on the skipping
  y_ = lam_u_ - lam_l_ + y_eq_;
  double dyn_viol = 0.0, compl_dyn = 0.0, hz_n = 0.0, g_n = 0.0, aty_n = 0.0, stat_n = 0.0;
  double viol = 0.0, compl_rows = 0.0, ax_n = 0.0, ybox_n = 0.0, gap = 0.0;
  // duality gap f_primal - f_dual, with f_dual = -1/2 z'Hz + pi'b + lam_l'lb - lam_u'ub - y_eq'lb
  // (exact at a stationary point), the magnitude of its terms for a round-off floor, the worst
  // per-side complementarity and the primal objective
  double dgap = 0.0, dgap_mag = 0.0, side = 0.0, pobj = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    const OcpStage& d = qp.stages[k];
    const int nu = s.nu, nv = s.nv, ng = s.ng;
    const double* __restrict zk = z_.data() + s.oz;
    const double* __restrict yk = y_.data() + s.oc;
    double* __restrict vk = v_.data() + s.oc;
    double* __restrict aty = aty_.data() + s.oz;
    double* __restrict hzk = hz_.data() + s.oz;
    double* __restrict gt = gt_.data() + s.oz;
    // row values (boxes: z itself; general rows: G z) and G' y_g
    for (int i = 0; i < nv; ++i) {
      vk[i] = zk[i];
      aty[i] = 0.0;
      hzk[i] = 0.0;
      ybox_n = std::max(ybox_n, std::abs(yk[i]));
    }
    if (ng > 0) {
      // one pass over G's rows: v_g = G z and G' y_g
      double* __restrict vg = vk + nv;
      const double* __restrict yg = yk + nv;
      const int* __restrict ptr = s.g.ptr.data();
      const int* __restrict idx = s.g.idx.data();
      const double* __restrict val = s.g.val.data();
      for (int r = 0; r < ng; ++r) {
        const int p0 = ptr[r], e = ptr[r + 1];
        const double yr = yg[r];
        double acc = 0.0;
        switch (e - p0) {
          case 2: acc = RowDotAxpy<2>(idx + p0, val + p0, zk, yr, aty); break;
          case 3: acc = RowDotAxpy<3>(idx + p0, val + p0, zk, yr, aty); break;
          case 4: acc = RowDotAxpy<4>(idx + p0, val + p0, zk, yr, aty); break;
          case 5: acc = RowDotAxpy<5>(idx + p0, val + p0, zk, yr, aty); break;
          default:
            for (int p = p0; p < e; ++p) {
              acc += val[p] * zk[idx[p]];
              if (yr != 0.0) aty[idx[p]] += val[p] * yr;
            }
        }
        vg[r] = acc;
        ax_n = std::max(ax_n, std::abs(acc));
      }
    }
    // H z and the gradient without the dynamics term: H z + g + G' y
    SpScatter(nv, s.h.ptr.data(), s.h.idx.data(), s.h.val.data(), zk, hzk);
    for (int i = 0; i < nv; ++i) {
      const double gi = i < nu ? d.r[i] : d.q[i - nu];
      gt[i] = hzk[i] + aty[i] + yk[i] + gi;
      g_n = std::max(g_n, std::abs(gi));
      hz_n = std::max(hz_n, std::abs(hzk[i]));
    }
    const double zhz = z_.segment(s.oz, nv).dot(hz_.segment(s.oz, nv));
    const double ru = d.r.dot(z_.segment(s.oz, nu));
    const double qx = d.q.dot(z_.segment(s.oz + nu, s.nx));
    pobj += 0.5 * zhz + ru + qx;
    const double gz = ru + qx;
    dgap += zhz + gz;
    dgap_mag += std::abs(zhz) + std::abs(gz);
    // dynamics: residual and multiplier terms
    if (k < dims_.N && s.nx1 > 0) {
      const double* __restrict pik = pi_.data() + s.op;
      double* __restrict rd = rd_.data() + s.op;
      const double* __restrict x1 = z_.data() + st_[k + 1].oz + st_[k + 1].nu;
      const double* __restrict b = d.b.data();
      for (int i = 0; i < s.nx1; ++i) rd[i] = b[i] - x1[i];
      // one pass over [B A]'s columns: rd += [B A] z and aty += [B A]' pi
      const int* __restrict ptr = s.ba.ptr.data();
      const int* __restrict idx = s.ba.idx.data();
      const double* __restrict val = s.ba.val.data();
      for (int o = 0; o < nv; ++o) {
        const double zo = zk[o];
        double acc = 0.0;
        for (int p = ptr[o]; p < ptr[o + 1]; ++p) {
          if (zo != 0.0) rd[idx[p]] += val[p] * zo;
          acc += val[p] * pik[idx[p]];
        }
        aty[o] += acc;
      }
      for (int i = 0; i < s.nx1; ++i) {
        dyn_viol = std::max(dyn_viol, std::abs(rd[i]));
        compl_dyn = std::max(compl_dyn, std::abs(pik[i]) * std::abs(rd[i]));
      }
      const double pb = pi_.segment(s.op, s.nx1).dot(d.b);
      dgap -= pb;
      dgap_mag += std::abs(pb);
    }
    if (k > 0) {
      const double* __restrict pim = pi_.data() + st_[k - 1].op;
      for (int i = 0; i < s.nx; ++i) aty[nu + i] -= pim[i];
    }
    // full stationarity: gt + dynamics terms (aty now holds G' y_g + dynamics' pi)
    for (int i = 0; i < nv; ++i) {
      aty_n = std::max(aty_n, std::abs(aty[i]));
      const double gi = i < nu ? d.r[i] : d.q[i - nu];
      stat_n = std::max(stat_n, std::abs(hzk[i] + aty[i] + yk[i] + gi));
    }
    // this stage's rows with a finite side or an equality
    for (int t = s.any_begin; t < s.any_end; ++t) {
      const int i = side_any_[t];
      const double v = v_[i], y = y_[i];
      if (mask_l_[i] > 0.0) {
        const double lb = lb_[i], lam = lam_l_[i];
        viol = std::max(viol, lb - v);
        const double tl = lam * lb;
        dgap -= tl;
        dgap_mag += std::abs(tl);
        // lam / max(1, lam) = min(lam, 1)
        side = std::max(side, std::min(lam, 1.0) * std::abs(v - lb) * inv_bl_[i]);
      }
      if (mask_u_[i] > 0.0) {
        const double ub = ub_[i], lam = lam_u_[i];
        viol = std::max(viol, v - ub);
        const double tu = lam * ub;
        dgap += tu;
        dgap_mag += std::abs(tu);
        side = std::max(side, std::min(lam, 1.0) * std::abs(ub - v) * inv_bu_[i]);
      }
      if (mask_e_[i] > 0.0) {
        viol = std::max(viol, std::abs(v - lb_[i]));
        const double te = y_eq_[i] * lb_[i];
        dgap += te;
        dgap_mag += std::abs(te);
      }
      if (y < 0.0) compl_rows = std::max(compl_rows, -y * std::abs(v - lb_[i]));
      else if (y > 0.0) compl_rows = std::max(compl_rows, y * std::abs(ub_[i] - v));
      gap += lam_l_[i] * s_l_[i] + lam_u_[i] * s_u_[i];
    }
  }
  viol = std::max(viol, dyn_viol);
  // slack residuals (0 on infinite sides)
  rl_ = mask_l_.cwiseProduct(v_ - lb_ - s_l_);
  ru_ = mask_u_.cwiseProduct(ub_ - v_ - s_u_);
  mu_ = n_sides_ > 0 ? gap / n_sides_ : 0.0;
  const double pscale = std::max({bscale_, ax_n, InfNorm(z_)});
  const double dscale = std::max({1.0, hz_n, g_n, aty_n, ybox_n});
  res_primal_ = viol / pscale;
  res_dual_ = stat_n / dscale;
  res_compl_ = std::max(compl_rows, compl_dyn) / (pscale * dscale);
  // below the round-off of its terms the gap carries no information
  const double floor = 1e-14 * dgap_mag;
  res_gap_ = std::max(0.0, std::abs(dgap) - floor) / std::max(1.0, std::abs(pobj));
  res_side_ = side;
  dscale_ = dscale;
  hz_norm_ = hz_n;
  g_norm_ = g_n;
}

// ---------------------------------------------------------------------------------------------
// Newton system: square-root Riccati recursion

HECTOR_SIMD_CLONES
bool RiccatiSolver::Factorize(const OcpQp& qp) {
  prd_valid_ = false;  // P_{k+1} changes (and the residuals were recomputed before)
  // slack reciprocals, reused by both Newton sweeps of this iteration
  {
    const double* __restrict sl = s_l_.data();
    const double* __restrict su = s_u_.data();
    const double* __restrict ll = lam_l_.data();
    const double* __restrict lu = lam_u_.data();
    double* __restrict isl = inv_sl_.data();
    double* __restrict isu = inv_su_.data();
    double* __restrict sg = sigma_.data();
    const double* __restrict ml = mask_l_.data();
    // over the finite sides only (sigma stays 0 on rows without one)
    for (int t = 0; t < n_l_; ++t) {
      const int i = side_l_[t];
      const double il = 1.0 / sl[i];
      isl[i] = il;
      sg[i] = ll[i] * il;
    }
    for (int t = 0; t < n_u_; ++t) {
      const int i = side_u_[t];
      const double iu = 1.0 / su[i];
      isu[i] = iu;
      sg[i] = ml[i] * sg[i] + lu[i] * iu;
    }
    for (int t = 0; t < n_e_; ++t) sg[side_e_[t]] = sigma_eq_;
  }
  int regularized = 0;
  for (int k = dims_.N; k >= 0; --k) {
    // the stage's kernels: compiled for its sizes when the caller supplied them, else generic
    regularized += (this->*stage_kernels_[k].factorize_)(qp, k);
  }
  (void)regularized;
  return true;
}

HECTOR_SIMD_CLONES
void RiccatiSolver::SolveNewton(const OcpQp& qp, const Eigen::VectorXd& rcl,
                                const Eigen::VectorXd& rcu, bool homogeneous, bool need_pi) {
  (void)qp;
  const Eigen::VectorXd& grad = homogeneous ? ref_e_ : gt_;
  const Eigen::VectorXd& rdv = homogeneous ? zero_pi_ : rd_;
  const Eigen::VectorXd& rl = homogeneous ? zero_nc_ : rl_;
  const Eigen::VectorXd& ru = homogeneous ? zero_nc_ : ru_;
  const double eq_res = homogeneous ? 0.0 : 1.0;
  // rho: dlam_u - dlam_l = Sigma G dz + rho
  // (over the finite sides only; rho stays 0 on rows without one)
  {
    double* __restrict rho = rho_.data();
    const double* __restrict ml = mask_l_.data();
    for (int t = 0; t < n_l_; ++t) {
      const int i = side_l_[t];
      rho[i] = (rcl[i] + lam_l_[i] * rl[i]) * inv_sl_[i];
    }
    for (int t = 0; t < n_u_; ++t) {
      const int i = side_u_[t];
      rho[i] = ml[i] * rho[i] + (-rcu[i] - lam_u_[i] * ru[i]) * inv_su_[i];
    }
    for (int t = 0; t < n_e_; ++t) {
      const int i = side_e_[t];
      rho[i] = eq_res * sigma_eq_ * (v_[i] - lb_[i]);
    }
  }
  // backward sweep: gradients p_k of the cost-to-go (P_{k+1} rd_k once per factorization)
  const PrdMode prd = homogeneous ? kPrdZero : prd_valid_ ? kPrdReuse : kPrdStore;
  for (int k = dims_.N; k >= 0; --k) {
    (this->*stage_kernels_[k].backward_)(k, grad.data(), rdv.data(), prd);
  }
  if (prd == kPrdStore) prd_valid_ = true;
  // forward sweep
  double check = 0.0;  // sum of the step's entries: finite iff every entry is
  {
    const Stage& s = st_[0];
    double* dx = dz_.data() + s.oz + s.nu;
    for (int i = 0; i < s.nx; ++i) dx[i] = -pvec_(s.ox + i);
    const double* Lxx = s.M.data() + static_cast<std::ptrdiff_t>(s.nu) * s.nv + s.nu;
    LowerSolve(s.nx, Lxx, s.nv, s.inv_l.data() + s.nu, dx);
    LowerTransposeSolve(s.nx, Lxx, s.nv, s.inv_l.data() + s.nu, dx);
  }
  for (int k = 0; k <= dims_.N; ++k) {
    (this->*stage_kernels_[k].forward_)(k, rdv.data(), &check, need_pi);
  }
  // slack, multiplier and equality-multiplier steps in one pass, with the largest step that
  // keeps slacks and multipliers nonnegative and a finiteness check (NaN and inf propagate
  // into the sum)
  {
    const double* __restrict dv = dv_.data();
    const double* __restrict rlp = rl.data();
    const double* __restrict rup = ru.data();
    const double* __restrict rclp = rcl.data();
    const double* __restrict rcup = rcu.data();
    const double* __restrict ll = lam_l_.data();
    const double* __restrict lu = lam_u_.data();
    const double* __restrict sl = s_l_.data();
    const double* __restrict su = s_u_.data();
    const double* __restrict isl = inv_sl_.data();
    const double* __restrict isu = inv_su_.data();
    const double* __restrict v = v_.data();
    const double* __restrict lb = lb_.data();
    double* __restrict dsl = ds_l_.data();
    double* __restrict dsu = ds_u_.data();
    double* __restrict dll = dlam_l_.data();
    double* __restrict dlu = dlam_u_.data();
    double* __restrict dye = dy_eq_.data();
    double amax = kInf;
    double sum = check + dz_.sum();  // the primal step too (rows without sides are skipped)
    // over the finite sides only (the entries of infinite sides stay 0)
    for (int t = 0; t < n_l_; ++t) {
      const int i = side_l_[t];
      const double a = dv[i] + rlp[i];
      const double c = (-rclp[i] - ll[i] * a) * isl[i];
      dsl[i] = a;
      dll[i] = c;
      sum += a + c;
      if (a < 0.0) amax = std::min(amax, -sl[i] / a);
      if (c < 0.0) amax = std::min(amax, -ll[i] / c);
    }
    for (int t = 0; t < n_u_; ++t) {
      const int i = side_u_[t];
      const double b = rup[i] - dv[i];
      const double d = (-rcup[i] - lu[i] * b) * isu[i];
      dsu[i] = b;
      dlu[i] = d;
      sum += b + d;
      if (b < 0.0) amax = std::min(amax, -su[i] / b);
      if (d < 0.0) amax = std::min(amax, -lu[i] / d);
    }
    // equality rows: a' dz - dy / sigma_eq = -(v - lb)
    for (int t = 0; t < n_e_; ++t) {
      const int i = side_e_[t];
      const double e = sigma_eq_ * (dv[i] + eq_res * (v[i] - lb[i]));
      dye[i] = e;
      sum += e;
    }
    const bool bad = !(sum - sum == 0.0);
    step_max_ = amax;
    step_finite_ = !bad;
  }
}

HECTOR_SIMD_CLONES
void RiccatiSolver::RefineNewton(const OcpQp& qp) {
  // residual of the stationarity row of the Newton system at the computed step,
  //   e = H dz + G'(dlam_u - dlam_l + dy_eq) + E'pi_new + (H z + g + G'y),
  // (the other rows hold by construction) and the correction solves the same system with
  // gradient e and no other residuals
  y_ = dlam_u_ - dlam_l_ + dy_eq_;  // scratch: y_ is recomputed by ComputeResiduals
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    auto e = ref_e_.segment(s.oz, s.nv);
    e = gt_.segment(s.oz, s.nv) + y_.segment(s.oc, s.nv);
    SpScatter(s.nv, s.h.ptr.data(), s.h.idx.data(), s.h.val.data(), dz_.data() + s.oz,
              e.data());
    if (s.ng > 0) {
      SpScatter(s.ng, s.g.ptr.data(), s.g.idx.data(), s.g.val.data(),
                y_.data() + s.oc + s.nv, e.data());
    }
    if (k < dims_.N && s.nx1 > 0) {
      SpGather(s.nv, s.ba.ptr.data(), s.ba.idx.data(), s.ba.val.data(),
               pi_new_.data() + s.op, e.data());
    }
    if (k > 0) e.tail(s.nx) -= pi_new_.segment(st_[k - 1].op, s.nx);
  }
  y_ = lam_u_ - lam_l_ + y_eq_;
  sv_dz_ = dz_;
  sv_pi_ = pi_new_;
  sv_dv_ = dv_;
  sv_dsl_ = ds_l_;
  sv_dsu_ = ds_u_;
  sv_dll_ = dlam_l_;
  sv_dlu_ = dlam_u_;
  sv_dye_ = dy_eq_;
  const bool finite = step_finite_;
  SolveNewton(qp, zero_nc_, zero_nc_, true);
  dz_ += sv_dz_;
  pi_new_ += sv_pi_;
  dv_ += sv_dv_;
  ds_l_ += sv_dsl_;
  ds_u_ += sv_dsu_;
  dlam_l_ += sv_dll_;
  dlam_u_ += sv_dlu_;
  dy_eq_ += sv_dye_;
  step_finite_ = step_finite_ && finite;
  step_max_ = StepBound();
}

HECTOR_SIMD_CLONES
double RiccatiSolver::StepBound() const {
  double alpha = kInf;
  for (int t = 0; t < n_l_; ++t) {
    const int i = side_l_[t];
    if (ds_l_[i] < 0.0) alpha = std::min(alpha, -s_l_[i] / ds_l_[i]);
    if (dlam_l_[i] < 0.0) alpha = std::min(alpha, -lam_l_[i] / dlam_l_[i]);
  }
  for (int t = 0; t < n_u_; ++t) {
    const int i = side_u_[t];
    if (ds_u_[i] < 0.0) alpha = std::min(alpha, -s_u_[i] / ds_u_[i]);
    if (dlam_u_[i] < 0.0) alpha = std::min(alpha, -lam_u_[i] / dlam_u_[i]);
  }
  return alpha;
}

HECTOR_SIMD_CLONES
void RiccatiSolver::MehrotraStart(const OcpQp& qp) {
  // Mehrotra's starting point: a full affine step from s = lam = 1 gives primal values and
  // multiplier estimates; slacks and multipliers are then shifted to be positive and balanced
  for (int i = 0; i < nc_; ++i) {
    s_l_(i) = 1.0;
    s_u_(i) = 1.0;
    lam_l_(i) = mask_l_(i);
    lam_u_(i) = mask_u_(i);
  }
  ComputeResiduals(qp);
  Factorize(qp);
  rcl_ = lam_l_.cwiseProduct(s_l_);
  rcu_ = lam_u_.cwiseProduct(s_u_);
  SolveNewton(qp, rcl_, rcu_);
  if (!step_finite_) {
    return;  // keep s = lam = 1
  }
  z_ += dz_;
  pi_ = pi_new_;
  y_eq_ += dy_eq_;
  double min_s = kInf, min_l = kInf;
  for (int i = 0; i < nc_; ++i) {
    if (mask_l_(i) > 0.0) {
      s_l_(i) += ds_l_(i);
      lam_l_(i) += dlam_l_(i);
      min_s = std::min(min_s, s_l_(i));
      min_l = std::min(min_l, lam_l_(i));
    }
    if (mask_u_(i) > 0.0) {
      s_u_(i) += ds_u_(i);
      lam_u_(i) += dlam_u_(i);
      min_s = std::min(min_s, s_u_(i));
      min_l = std::min(min_l, lam_u_(i));
    }
  }
  const double shift_s = std::max(0.0, -1.5 * min_s), shift_l = std::max(0.0, -1.5 * min_l);
  double sl = 0.0, sum_s = 0.0, sum_l = 0.0;
  for (int i = 0; i < nc_; ++i) {
    if (mask_l_(i) > 0.0) {
      s_l_(i) += shift_s;
      lam_l_(i) += shift_l;
      sl += s_l_(i) * lam_l_(i);
      sum_s += s_l_(i);
      sum_l += lam_l_(i);
    }
    if (mask_u_(i) > 0.0) {
      s_u_(i) += shift_s;
      lam_u_(i) += shift_l;
      sl += s_u_(i) * lam_u_(i);
      sum_s += s_u_(i);
      sum_l += lam_u_(i);
    }
  }
  const double add_s = sum_l > 0.0 ? 0.5 * sl / sum_l : 0.0;
  const double add_l = sum_s > 0.0 ? 0.5 * sl / sum_s : 0.0;
  for (int i = 0; i < nc_; ++i) {
    if (mask_l_(i) > 0.0) {
      s_l_(i) = std::max(s_l_(i) + add_s, kMinStart);
      lam_l_(i) = std::max(lam_l_(i) + add_l, kMinStart);
    }
    if (mask_u_(i) > 0.0) {
      s_u_(i) = std::max(s_u_(i) + add_s, kMinStart);
      lam_u_(i) = std::max(lam_u_(i) + add_l, kMinStart);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// infeasibility certificates

bool RiccatiSolver::CheckPrimalInfeasible(const OcpQp& qp) {
  // Farkas: G'y + E'pi = 0 and support(y) - b'pi < 0 (E z = -b are the dynamics)
  // a (nearly) feasible iterate rules out a certificate: large multipliers on a feasible
  // problem with a large objective scale are no evidence of infeasibility
  if (!(res_primal_ > options_.primal_tolerance)) return false;
  const double ny = std::max(InfNorm(y_), InfNorm(pi_));
  if (!(ny > 1e6 * std::max({1.0, hz_norm_, g_norm_}))) return false;
  double atyf = 0.0, support = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    for (int i = 0; i < s.nv; ++i) {
      atyf = std::max(atyf, std::abs(aty_(s.oz + i) + y_(s.oc + i)));
    }
    if (k < dims_.N) support -= qp.stages[k].b.dot(pi_.segment(s.op, s.nx1));
  }
  for (int i = 0; i < nc_; ++i) {
    const double y = y_(i);
    support += y > 0.0 ? y * ub_(i) : y * lb_(i);
  }
  return atyf <= 1e-6 * ny && support < -1e-6 * ny;
}

bool RiccatiSolver::CheckDualInfeasible(const OcpQp& qp) {
  // the Newton step (once it dwarfs the iterate) and the iterate itself (once it is huge
  // compared with the data) are candidate recession directions
  // a dual feasible iterate rules out unboundedness
  if (!(res_dual_ > options_.dual_tolerance)) return false;
  const double nz = InfNorm(z_);
  if (InfNorm(dz_) > 1e3 * std::max(1.0, nz) && IsRecessionDirection(qp, dz_, dv_)) return true;
  return nz > 1e6 * std::max(bscale_, g_norm_) && IsRecessionDirection(qp, z_, v_);
}

bool RiccatiSolver::IsRecessionDirection(const OcpQp& qp, const Eigen::VectorXd& dir,
                                         const Eigen::VectorXd& dir_rows) {
  // direction d with H d = 0, g'd < 0, E d = 0 (dynamics), G d in the recession cone of the
  // bounds: a certificate of unboundedness once the problem is feasible
  const double nd = InfNorm(dir);
  if (!(nd > 0.0) || !std::isfinite(nd)) return false;
  double gd = 0.0, hd = 0.0, gn = 0.0, ed = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    const OcpStage& d = qp.stages[k];
    const auto du = dir.segment(s.oz, s.nu);
    const auto dx = dir.segment(s.oz + s.nu, s.nx);
    gd += d.r.dot(du) + d.q.dot(dx);
    gn = std::max({gn, InfNorm(d.r), InfNorm(d.q)});
    auto h = hvec_.head(s.nv);
    h.setZero();
    SpScatter(s.nv, s.h.ptr.data(), s.h.idx.data(), s.h.val.data(), dir.data() + s.oz,
              h.data());
    hd = std::max(hd, InfNorm(h));
    if (k < dims_.N && s.nx1 > 0) {
      auto w = wvec_.head(s.nx1);
      w = -dir.segment(st_[k + 1].oz + st_[k + 1].nu, s.nx1);
      SpScatter(s.nv, s.ba.ptr.data(), s.ba.idx.data(), s.ba.val.data(), dir.data() + s.oz,
                w.data());
      ed = std::max(ed, InfNorm(w));
    }
  }
  gd /= nd;
  hd /= nd;
  if (!(gd < -1e-9 * std::max(1.0, gn)) || hd > 1e-6 * std::max(1.0, -gd)) return false;
  if (ed / nd > 1e-6) return false;
  for (int i = 0; i < nc_; ++i) {
    const double dv = dir_rows(i) / nd;
    if (mask_l_(i) > 0.0 && dv < -1e-6) return false;
    if (mask_u_(i) > 0.0 && dv > 1e-6) return false;
    if (mask_e_(i) > 0.0 && std::abs(dv) > 1e-6) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// solution output

void RiccatiSolver::WriteSolution(QpStatus status, int iterations, OcpSolution* sol) {
  const bool finite = z_.allFinite() && pi_.allFinite() && y_.allFinite();
  double obj = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    HECTOR_ASSERT(sol->u[k].size() == s.nu && sol->x[k].size() == s.nx);
    if (finite) {
      sol->u[k] = z_.segment(s.oz, s.nu);
      sol->x[k] = z_.segment(s.oz + s.nu, s.nx);
      sol->y_u[k] = y_.segment(s.oc, s.nu);
      sol->y_x[k] = y_.segment(s.oc + s.nu, s.nx);
      sol->y_g[k] = y_.segment(s.oc + s.nv, s.ng);
      if (k < dims_.N) sol->pi[k] = pi_.segment(s.op, s.nx1);
    } else {
      sol->u[k].setZero();
      sol->x[k].setZero();
      sol->y_u[k].setZero();
      sol->y_x[k].setZero();
      sol->y_g[k].setZero();
      if (k < dims_.N) sol->pi[k].setZero();
    }
  }
  if (finite) obj = 0.5 * z_.dot(hz_) + objective_lin_;
  sol->info.status = finite ? status : QpStatus::kNumericalError;
  sol->info.solver = name();
  sol->info.iterations = iterations;
  sol->info.primal_residual = std::isfinite(res_primal_) ? res_primal_ : 0.0;
  sol->info.dual_residual = std::isfinite(res_dual_) ? res_dual_ : 0.0;
  sol->info.complementarity = std::isfinite(res_compl_) ? res_compl_ : 0.0;
  sol->info.objective = std::isfinite(obj) ? obj : 0.0;
}

// ---------------------------------------------------------------------------------------------
// main loop

bool RiccatiSolver::Converged() const {
  // the shared ComputeKkt scaling alone is loose on problems with large bounds (complementarity
  // divided by bound scale times dual scale), so the gap and per-side tests are required too
  return Merit() <= 1.0;
}

double RiccatiSolver::Merit() const {
  // worst ratio of a convergence measure to its tolerance; the relative duality gap is allowed
  // kGapFactor times the complementarity tolerance (without iterative refinement the Newton
  // steps near mu = 0 limit its accuracy to about 1e-9 relative)
  const double ct = std::max(options_.complementarity_tolerance, 1e-300);
  return std::max({res_primal_ / std::max(options_.primal_tolerance, 1e-300),
                   res_dual_ / std::max(options_.dual_tolerance, 1e-300), res_compl_ / ct,
                   res_gap_ / (kGapFactor * ct),
                   res_side_ / std::max(kGapFactor * ct, kSideFloor)});
}

void RiccatiSolver::SetWarmStart(const QpSolution& guess) {
  HECTOR_DEMAND(is_setup_ && dims_.N == 0);
  HECTOR_DEMAND(guess.x.size() == qp_dims_.n && guess.y_bound.size() == qp_dims_.n &&
                guess.y_constraint.size() == qp_dims_.m);
  dense_sol_.u[0] = guess.x;
  dense_sol_.y_u[0] = guess.y_bound;
  dense_sol_.y_g[0] = guess.y_constraint;
  SetOcpWarmStart(dense_sol_);
}

void RiccatiSolver::SetOcpWarmStart(const OcpSolution& guess) {
  HECTOR_DEMAND(is_setup_);
  HECTOR_DEMAND(static_cast<int>(guess.u.size()) == dims_.N + 1 &&
                static_cast<int>(guess.x.size()) == dims_.N + 1);
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    HECTOR_DEMAND(guess.u[k].size() == s.nu && guess.x[k].size() == s.nx &&
                  guess.y_u[k].size() == s.nu && guess.y_x[k].size() == s.nx &&
                  guess.y_g[k].size() == s.ng);
    z_.segment(s.oz, s.nu) = guess.u[k];
    z_.segment(s.oz + s.nu, s.nx) = guess.x[k];
    if (k < dims_.N) {
      HECTOR_DEMAND(guess.pi[k].size() == s.nx1);
      pi_.segment(s.op, s.nx1) = guess.pi[k];
    }
    y_.segment(s.oc, s.nu) = guess.y_u[k];
    y_.segment(s.oc + s.nu, s.nx) = guess.y_x[k];
    y_.segment(s.oc + s.nv, s.ng) = guess.y_g[k];
  }
  // split the signed multipliers into the two sides; equality rows (known only once the
  // bounds are read) keep the signed value in y_eq_ (InitIterate clears it elsewhere)
  for (int i = 0; i < nc_; ++i) {
    const double y = std::isfinite(y_(i)) ? y_(i) : 0.0;
    lam_u_(i) = std::max(y, 0.0);
    lam_l_(i) = std::max(-y, 0.0);
    y_eq_(i) = y;
  }
  if (!z_.allFinite()) z_.setZero();
  if (!pi_.allFinite()) pi_.setZero();
  have_previous_ = true;
}

QpStatus RiccatiSolver::SolveOcp(const OcpQp& qp, bool warm_start, OcpSolution* sol) {
  const auto t0 = std::chrono::steady_clock::now();
  HECTOR_DEMAND(sol != nullptr);
  const bool warm = warm_start && have_previous_;
  QpStatus status = SolveOcpOnce(qp, sol, warm);
  if (warm && status != QpStatus::kSolved && status != QpStatus::kNotSetUp &&
      status != QpStatus::kNonConvex) {
    // a warm start that did not converge falls back to a cold start
    const int warm_iterations = sol->info.iterations;
    status = SolveOcpOnce(qp, sol, false);
    sol->info.iterations += warm_iterations;
  }
  sol->info.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return status;
}

HECTOR_SIMD_CLONES
QpStatus RiccatiSolver::SolveOcpOnce(const OcpQp& qp, OcpSolution* sol, bool warm) {
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](QpStatus status, int iterations) {
    WriteSolution(status, iterations, sol);
    sol->info.objective += qp.objective_constant;
    sol->info.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sol->info.status;
  };
  if (!is_setup_ || !(qp.dims == dims_)) {
    sol->info = SolveInfo{};
    sol->info.status = QpStatus::kNotSetUp;
    sol->info.solver = name();
    have_previous_ = false;
    return QpStatus::kNotSetUp;
  }
  have_previous_ = false;
  PrepareStages(qp);
  if (!CheckConvexity(qp)) {
    z_.setZero();
    pi_.setZero();
    y_.setZero();
    hz_.setZero();
    objective_lin_ = 0.0;
    res_primal_ = res_dual_ = res_compl_ = 0.0;
    return finish(QpStatus::kNonConvex, 0);
  }
  InitIterate(qp, warm);
  // crossed bounds: trivially infeasible
  for (int i = 0; i < nc_; ++i) {
    if (mask_l_(i) > 0.0 && mask_u_(i) > 0.0 && lb_(i) > ub_(i)) {
      ComputeResiduals(qp);
      objective_lin_ = 0.0;
      return finish(QpStatus::kPrimalInfeasible, 0);
    }
  }
  if (!warm && n_sides_ > 0) MehrotraStart(qp);
  const int max_it =
      options_.max_iterations > 0 ? options_.max_iterations : kDefaultMaxIterations;
  QpStatus status = QpStatus::kMaxIterations;
  int it = 0;
  double best_merit = kInf;
  int best_it = 0;
  for (;; ++it) {
    ComputeResiduals(qp);
    if (!std::isfinite(res_primal_ + res_dual_ + res_compl_ + res_gap_ + res_side_)) {
      status = QpStatus::kNumericalError;
      break;
    }
    if (Converged()) {
      status = QpStatus::kSolved;
      break;
    }
    const double merit = Merit();
    if (merit < 0.5 * best_merit) {
      best_merit = merit;
      best_it = it;
    } else if ((it - best_it >= kStallIterations &&
                mu_ < 1e-3 * options_.complementarity_tolerance) ||
               it - best_it >= 5 * kStallIterations) {
      status = QpStatus::kNumericalError;  // accuracy limit reached short of the tolerances
      break;
    }
    if (CheckPrimalInfeasible(qp)) {
      status = QpStatus::kPrimalInfeasible;
      break;
    }
    if (it >= max_it) {
      status = QpStatus::kMaxIterations;
      break;
    }
    Factorize(qp);
    // predictor (affine scaling) step; its costate step is only needed when no corrector
    // follows
    const bool corrector = n_sides_ > 0 && mu_ > 0.0;
    rcl_ = lam_l_.cwiseProduct(s_l_);
    rcu_ = lam_u_.cwiseProduct(s_u_);
    SolveNewton(qp, rcl_, rcu_, false, !corrector);
    // breakdown of the factorization (near-singular Newton system close to mu = 0): retry
    // with a stronger proximal regularization
    for (int retry = 0; retry < 3 && !step_finite_; ++retry) {
      reg_ *= 1e3;
      Factorize(qp);
      SolveNewton(qp, rcl_, rcu_, false, !corrector);
    }
    if (CheckDualInfeasible(qp)) {
      status = QpStatus::kDualInfeasible;
      break;
    }
    const double alpha_aff = MaxStep(1.0);
    double sigma = 0.0;
    if (corrector) {
      // (rows without a finite side add exact zeros: s = 1, lam = 0 and zero steps there)
      double gap = 0.0;
      for (int t = 0; t < n_any_; ++t) {
        const int i = side_any_[t];
        gap += (s_l_[i] + alpha_aff * ds_l_[i]) * (lam_l_[i] + alpha_aff * dlam_l_[i]) +
               (s_u_[i] + alpha_aff * ds_u_[i]) * (lam_u_[i] + alpha_aff * dlam_u_[i]);
      }
      const double mu_aff = std::max(0.0, gap / n_sides_);
      sigma = std::min(1.0, std::pow(mu_aff / mu_, 3));
      // corrector: second-order term and centring
      const double smu = sigma * mu_;
      // (finite sides only: SolveNewton reads rcl_, rcu_ there only)
      for (int t = 0; t < n_l_; ++t) {
        const int i = side_l_[t];
        rcl_[i] = rcl_[i] + ds_l_[i] * dlam_l_[i] - smu;
      }
      for (int t = 0; t < n_u_; ++t) {
        const int i = side_u_[t];
        rcu_[i] = rcu_[i] + ds_u_[i] * dlam_u_[i] - smu;
      }
      SolveNewton(qp, rcl_, rcu_);
    }
    // near convergence the Newton step's rounding limits the attainable dual accuracy
    if (merit < kRefineMerit &&
        std::min(options_.dual_tolerance, options_.complementarity_tolerance) < kRefineTolerance) {
      RefineNewton(qp);
    }
    const double alpha = MaxStep(kTau);
    if (options_.verbose) {
      std::printf("riccati it %2d  mu %.2e  res p %.2e d %.2e c %.2e gap %.2e side %.2e a_aff %.3f  sigma %.2e  a %.3f\n",
                  it, mu_, res_primal_, res_dual_, res_compl_, res_gap_, res_side_, alpha_aff, sigma, alpha);
    }
    if (!step_finite_) {
      status = QpStatus::kNumericalError;
      break;
    }
    z_ += alpha * dz_;
    pi_ += alpha * (pi_new_ - pi_);
    // finite sides only (the steps of infinite sides are 0: s = 1, lam = 0 stay)
    for (int t = 0; t < n_l_; ++t) {
      const int i = side_l_[t];
      s_l_[i] = std::max(s_l_[i] + alpha * ds_l_[i], 1e-300);
      lam_l_[i] += alpha * dlam_l_[i];
    }
    for (int t = 0; t < n_u_; ++t) {
      const int i = side_u_[t];
      s_u_[i] = std::max(s_u_[i] + alpha * ds_u_[i], 1e-300);
      lam_u_[i] += alpha * dlam_u_[i];
    }
    for (int t = 0; t < n_e_; ++t) {
      const int i = side_e_[t];
      y_eq_[i] += alpha * dy_eq_[i];
    }
  }
  objective_lin_ = 0.0;
  for (int k = 0; k <= dims_.N; ++k) {
    const Stage& s = st_[k];
    objective_lin_ += qp.stages[k].r.dot(z_.segment(s.oz, s.nu)) +
                      qp.stages[k].q.dot(z_.segment(s.oz + s.nu, s.nx));
  }
  have_previous_ = status == QpStatus::kSolved;
  return finish(status, it);
}

}  // namespace hector::qp
