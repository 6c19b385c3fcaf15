#include "hector/mpc/force_mpc.h"

#include <chrono>
#include <string>

#include "hector/common/error.h"
#include "hector/mpc/sparse_qp.h"
#include "hector/qp/qp_dump.h"

namespace hector::mpc {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

const char* MpcStatusName(MpcStatus status) {
  switch (status) {
    case MpcStatus::kSolved: return "solved";
    case MpcStatus::kFailedHoldPlan: return "failed_hold_plan";
    case MpcStatus::kFailedNoPlan: return "failed_no_plan";
    case MpcStatus::kNotSetUp: return "not_set_up";
  }
  return "unknown";
}

void ForceMpc::Setup(const MpcConfig& config, const SrbdParams& model_params) {
  ValidateMpcConfig(config);
  config_ = config;
  warnings_ = ResolveSrbdParams(model_params, config, &params_);
  // the solver by name, once (throws ConfigError naming the known ones)
  solver_ = &qp::FindSolver(EnumToName(config.solver));
  ocp_form_ = solver_->make_ocp != nullptr;
  qp_options_ = qp::QpOptions{};
  // the stage-wise (riccati) solver may run at its own tolerance (config/mpc.yaml:
  // riccati_tolerance)
  const double tolerance = ocp_form_ && config.riccati_tolerance > 0.0
                               ? config.riccati_tolerance
                               : config.qp_tolerance;
  qp_options_.primal_tolerance = tolerance;
  qp_options_.dual_tolerance = tolerance;
  qp_options_.complementarity_tolerance = tolerance;
  qp_options_.max_iterations = config.qp_max_iterations;
  const int h = config.horizon;
  horizon_.Allocate(h);
  condenser_.Allocate(h);
  dense_slots_.clear();
  sparse_slots_.clear();
  dense_slots_.reserve(config.dense_shape_cache);
  sparse_slots_.reserve(config.sparse_shape_cache);
  sparse_warm_.Allocate(h);
  last_sparse_ = nullptr;
  ocp_dims_.N = h;
  ocp_dims_.nx.assign(h + 1, 0);
  ocp_dims_.nu.assign(h + 1, 0);
  ocp_dims_.ng.assign(h + 1, 0);
  inputs_ = Eigen::VectorXd::Zero(kNumLegs * kFootInputs * h);
  plan_ = MpcPlan{};
  plan_.horizon = h;
  plan_.states = Eigen::MatrixXd::Zero(kStateSize, h + 1);
  plan_.wrenches_W = Eigen::MatrixXd::Zero(kPaperInputs, h);
  failures_ = 0;
  consecutive_failures_ = 0;
  shape_allocations_ = 0;
  use_counter_ = 0;
  status_ = MpcStatus::kNotSetUp;
  setup_ = true;
}

ForceMpc::DenseSlot* ForceMpc::FindDenseSlot() {
  const qp::QpDims dims{horizon_.num_inputs, horizon_.num_rows};
  DenseSlot* oldest = nullptr;
  for (DenseSlot& s : dense_slots_) {
    if (s.dims == dims) return &s;
    if (oldest == nullptr || s.last_used < oldest->last_used) oldest = &s;
  }
  // a new shape: allocate it once (evicting the least recently used one when full)
  DenseSlot* slot = oldest;
  if (static_cast<int>(dense_slots_.size()) < config_.dense_shape_cache) {
    dense_slots_.emplace_back();
    slot = &dense_slots_.back();
    slot->solver = solver_->make();
  }
  slot->dims = dims;
  slot->problem = qp::QpProblem(dims);
  slot->solution = qp::QpSolution(dims);
  slot->solver->Setup(dims, qp_options_);
  slot->has_solution = false;
  ++shape_allocations_;
  return slot;
}

ForceMpc::SparseSlot* ForceMpc::FindSparseSlot() {
  SparseSlot* oldest = nullptr;
  for (SparseSlot& s : sparse_slots_) {
    if (s.dims == ocp_dims_) return &s;
    if (oldest == nullptr || s.last_used < oldest->last_used) oldest = &s;
  }
  SparseSlot* slot = oldest;
  if (static_cast<int>(sparse_slots_.size()) < config_.sparse_shape_cache) {
    sparse_slots_.emplace_back();
    slot = &sparse_slots_.back();
    // with the Riccati stage kernels compiled for the MPC's stage shapes (sparse_qp.h)
    slot->solver = solver_->make_ocp(OcpStageKernels());
  }
  slot->dims = ocp_dims_;
  slot->problem = std::make_unique<qp::OcpQp>(ocp_dims_);
  slot->solution = std::make_unique<qp::OcpSolution>(ocp_dims_);
  slot->solver->SetupOcp(ocp_dims_, qp_options_);
  slot->has_solution = false;
  if (slot == last_sparse_) last_sparse_ = nullptr;
  ++shape_allocations_;
  return slot;
}

qp::QpStatus ForceMpc::SolveDense(double* condense_s, double* solve_s) {
  const Clock::time_point t0 = Clock::now();
  DenseSlot* slot = FindDenseSlot();
  slot->last_used = ++use_counter_;
  condenser_.BuildConstraints(horizon_, &slot->problem);
  condenser_.BuildCost(horizon_, &slot->problem);
  const Clock::time_point t1 = Clock::now();
  const bool warm = config_.warm_start && slot->has_solution;
  const qp::QpStatus status = slot->solver->Solve(slot->problem, warm, &slot->solution);
  const Clock::time_point t2 = Clock::now();
  *condense_s = Seconds(t0, t1);
  *solve_s = Seconds(t1, t2);
  qp_iterations_ = slot->solution.info.iterations;
  if (status == qp::QpStatus::kSolved) {
    slot->has_solution = true;
    inputs_.head(horizon_.num_inputs) = slot->solution.x;
    plan_.objective = slot->solution.info.objective;
  }
  return status;
}

qp::QpStatus ForceMpc::SolveSparse(double* condense_s, double* solve_s) {
  const Clock::time_point t0 = Clock::now();
  FillOcpDims(horizon_, &ocp_dims_);
  SparseSlot* slot = FindSparseSlot();
  slot->last_used = ++use_counter_;
  BuildOcpQp(horizon_, slot->problem.get());
  const Clock::time_point t1 = Clock::now();
  bool warm = config_.warm_start && slot->has_solution;
  if (config_.warm_start && sparse_warm_.valid) {
    if (!SameFirstStance(horizon_, sparse_warm_)) {
      // a touchdown or liftoff at step 0: the foot plan of the whole horizon moves with it and
      // a cold start converges faster than any warm start (h = 50 walking: 12-16 iterations
      // against 17-22 from the mapped or the stale iterate)
      warm = false;
    } else if (slot != last_sparse_ || !SameStanceLayout(horizon_, sparse_warm_)) {
      // the stance legs changed since last tick (another pattern, or the same sizes with other
      // legs): the last solution mapped foot by foot onto this layout is a better start than
      // this solver's own iterate (from a gait period ago, or with the feet swapped)
      MapWarmStart(horizon_, sparse_warm_, slot->solution.get());
      slot->solver->SetOcpWarmStart(*slot->solution);
      warm = true;
    }
  }
  const qp::QpStatus status = slot->solver->SolveOcp(*slot->problem, warm, slot->solution.get());
  const Clock::time_point t2 = Clock::now();
  *condense_s = Seconds(t0, t1);
  *solve_s = Seconds(t1, t2);
  qp_iterations_ = slot->solution->info.iterations;
  if (status == qp::QpStatus::kSolved) {
    slot->has_solution = true;
    last_sparse_ = slot;
    if (config_.warm_start) StoreWarmStart(horizon_, *slot->solution, &sparse_warm_);
    for (int k = 0; k < horizon_.horizon; ++k)
      inputs_.segment(horizon_.input_offset[k], slot->solution->u[k].size()) =
          slot->solution->u[k];
    plan_.objective = HorizonCost(horizon_, inputs_);
  } else {
    last_sparse_ = nullptr;
  }
  return status;
}

void ForceMpc::AcceptSolution() {
  const int h = horizon_.horizon;
  WrenchVector w;
  for (int k = 0; k < h; ++k) {
    StepWrench(horizon_, inputs_, k, &w);
    plan_.wrenches_W.col(k) = w;
  }
  RolloutHorizon(horizon_, inputs_, &plan_.states);
  plan_.wrench_W = plan_.wrenches_W.col(0);
  plan_.valid = true;
}

void ForceMpc::HoldPreviousPlan() {
  // shift the previous plan one step; the last step repeats
  const int h = plan_.horizon;
  for (int k = 0; k + 1 < h; ++k) plan_.wrenches_W.col(k) = plan_.wrenches_W.col(k + 1);
  for (int k = 0; k < h; ++k) plan_.states.col(k) = plan_.states.col(k + 1);
  plan_.wrench_W = plan_.wrenches_W.col(0);
}

MpcStatus ForceMpc::Update(const MpcInput& input) {
  if (!setup_) return status_ = MpcStatus::kNotSetUp;
  const Clock::time_point t0 = Clock::now();
  BuildHorizon(params_, config_, input, &horizon_);
  const Clock::time_point t1 = Clock::now();
  double condense_s = 0.0, solve_s = 0.0;
  if (horizon_.num_inputs == 0) {
    // no stance foot over the whole horizon: nothing to optimize
    inputs_.setZero();
    qp_status_ = qp::QpStatus::kSolved;
    qp_iterations_ = 0;
    plan_.objective = HorizonCost(horizon_, inputs_);
  } else {
    qp_status_ = ocp_form_ ? SolveSparse(&condense_s, &solve_s)
                           : SolveDense(&condense_s, &solve_s);
  }
  if (qp_status_ == qp::QpStatus::kSolved) {
    AcceptSolution();
    consecutive_failures_ = 0;
    status_ = MpcStatus::kSolved;
  } else {
    ++failures_;
    ++consecutive_failures_;
    if (plan_.valid) {
      HoldPreviousPlan();
      status_ = MpcStatus::kFailedHoldPlan;
    } else {
      plan_.wrench_W.setZero();
      status_ = MpcStatus::kFailedNoPlan;
    }
  }
  const Clock::time_point t2 = Clock::now();
  timings_.build_s = Seconds(t0, t1);
  timings_.condense_s = condense_s;
  timings_.solve_s = solve_s;
  timings_.total_s = Seconds(t0, t2);
  return status_;
}

MpcDumpFiles ForceMpc::DumpQp(const std::filesystem::path& folder, std::int64_t tick) {
  HECTOR_DEMAND(setup_);
  const std::string file = "qp_" + std::to_string(tick) + ".txt";
  MpcDumpFiles files;
  qp::QpProblem qp(qp::QpDims{horizon_.num_inputs, horizon_.num_rows});
  condenser_.BuildConstraints(horizon_, &qp);
  condenser_.BuildCost(horizon_, &qp);
  files.condensed = folder / file;
  qp::WriteDumpFile(qp, files.condensed);
  if (ocp_form_) {
    qp::OcpDims dims;
    dims.nx.assign(horizon_.horizon + 1, 0);
    dims.nu.assign(horizon_.horizon + 1, 0);
    dims.ng.assign(horizon_.horizon + 1, 0);
    FillOcpDims(horizon_, &dims);
    qp::OcpQp ocp(dims);
    BuildOcpQp(horizon_, &ocp);
    // the condensed objective is the horizon cost minus that of zero inputs; the OCP's lacks
    // the constant reference terms: this constant makes the two objectives equal
    ocp.objective_constant = OcpCostOffset(ocp);
    const std::filesystem::path dir = folder / "ocp";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw ConfigError(dir.string(), 0, "", "cannot create OCP dump folder: " + ec.message());
    files.ocp = dir / file;
    qp::WriteOcpDumpFile(ocp, files.ocp);
  }
  return files;
}

}  // namespace hector::mpc
