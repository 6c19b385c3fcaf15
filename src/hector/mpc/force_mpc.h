// Force-and-moment MPC (SPEC sections 4-6, P section Force-and-moment-based MPC).
//
// One object per controller. Setup() validates the config, looks the configured solver up in
// qp/registry.h and allocates everything for the configured horizon; Update() linearizes the
// SRBD along the reference, builds the QP in the form the solver takes and solves it:
//   a solver of the stage-wise form ("riccati"): stage-wise OcpQp (BuildOcpQp), solved with
//     the Riccati stage kernels compiled for the MPC's stage shapes (sparse_qp.h);
//   a solver of dense QPs only ("dense"): condensed QP (CondensedQpBuilder);
// and returns the first input as world wrenches [F1; F2; M1; M2], the predicted states and a
// status. It never hands out an unsolved QP iterate: when a solve fails (any status but
// kSolved, including the iteration limit) it returns the previous plan shifted one step and
// counts the failure.
//
// Memory: the QP size follows the contact schedule (5 inputs per stance foot and step). Each
// distinct QP shape (n, m) for "dense", or per-stage pattern for "riccati", gets its own
// problem, solver and warm start in a small LRU cache (dense_shape_cache / sparse_shape_cache
// entries). The first tick that meets a new shape allocates it; afterwards Update() does not
// touch the heap (standing has one shape, a periodic gait a fixed set of shapes).
//
// Warm start (config warm_start; the qp::Solver protocol, qp_types.h): the condensed form
// warm-starts each shape's solver from that shape's last solution. The stage-wise form seeds
// every solve with the last successful solution: when the
// stance legs of every step are those of that solve (and the same cached solver solved it),
// the solver's own iterate; otherwise that solution stored foot-indexed and mapped onto the new
// layout (OcpWarmStart, sparse_qp.h), so a stance boundary moving inside the horizon does not
// restart from a stale iterate of a gait period ago (or, when the sizes did not change, with
// the feet swapped). When the stance set of step 0 changed (touchdown or liftoff) the solve
// starts cold, which is faster there. A failed warm solve is repeated cold (RiccatiSolver).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hector/mpc/condensed_qp.h"
#include "hector/mpc/mpc_config.h"
#include "hector/mpc/mpc_horizon.h"
#include "hector/mpc/sparse_qp.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"

namespace hector::mpc {

/// Outcome of ForceMpc::Update().
enum class MpcStatus {
  kSolved = 0,        // the QP was solved; plan() is this tick's optimum
  kFailedHoldPlan,    // the QP failed; plan() is the previous plan shifted one step
  kFailedNoPlan,      // the QP failed and there is no previous plan (plan().valid == false)
  kNotSetUp,
};

/// Wall time of the parts of one Update() [s].
struct MpcTimings {
  double build_s = 0.0;     // reference, linearization, layout
  double condense_s = 0.0;  // QP matrices (condensed H, g, A or the OcpQp stages)
  double solve_s = 0.0;     // QP solver
  double total_s = 0.0;     // whole Update()
};

/// Files written by ForceMpc::DumpQp().
struct MpcDumpFiles {
  std::filesystem::path condensed;  // folder/qp_<tick>.txt (dense dump, SPEC section 6)
  std::filesystem::path ocp;        // folder/ocp/qp_<tick>.txt (OCP dump), or empty
};

/// The MPC's current plan.
struct MpcPlan {
  bool valid = false;          // false until a first successful solve
  int horizon = 0;             // h
  WrenchVector wrench_W = WrenchVector::Zero();  // first input [F1; F2; M1; M2], world frame
  Eigen::MatrixXd states;      // 13 x (h + 1): predicted x[0..h] (column 0 = x0 of the solve)
  Eigen::MatrixXd wrenches_W;  // 12 x h: planned [F1; F2; M1; M2] per step (world)
  double objective = 0.0;      // MPC cost of the plan (condensed objective incl. constant)
};

class ForceMpc {
 public:
  ForceMpc() = default;
  ForceMpc(const ForceMpc&) = delete;
  ForceMpc& operator=(const ForceMpc&) = delete;

  /// Validates config (throws hector::ConfigError), resolves the SRBD parameters (model values
  /// with config overrides; see warnings()) and allocates all buffers.
  void Setup(const MpcConfig& config, const SrbdParams& model_params);

  /// Builds and solves the MPC for this tick. No heap allocation once the QP shape has been
  /// seen (see the file comment).
  MpcStatus Update(const MpcInput& input);

  const MpcPlan& plan() const { return plan_; }
  MpcStatus status() const { return status_; }
  /// Status of the last QP solve.
  qp::QpStatus qp_status() const { return qp_status_; }
  int qp_iterations() const { return qp_iterations_; }
  /// Failed solves since Setup(), and in a row.
  std::int64_t failures() const { return failures_; }
  int consecutive_failures() const { return consecutive_failures_; }
  /// Number of QP shapes allocated since Setup() (cache misses).
  int shape_allocations() const { return shape_allocations_; }
  const MpcTimings& timings() const { return timings_; }
  const MpcConfig& config() const { return config_; }
  const SrbdParams& params() const { return params_; }
  /// Warnings of Setup() (config overrides of the model's SRBD parameters).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The linearized problem of the last Update().
  const MpcHorizon& horizon() const { return horizon_; }

  /// Writes the QP of the last Update(): the condensed QP to folder/qp_<tick>.txt in the SPEC
  /// section 6 dump format (whichever solver is configured) and, when the MPC solves the
  /// stage-wise form, that OcpQp to folder/ocp/qp_<tick>.txt in the OCP dump format
  /// (qp/qp_dump.h, docs/qp_formats.md; folder/ocp is created). Both have the same minimizer
  /// and the same optimal objective: the OCP dump's objective constant makes the two
  /// objectives equal. Allocates; not for the loop. Throws hector::ConfigError if a file
  /// cannot be written.
  MpcDumpFiles DumpQp(const std::filesystem::path& folder, std::int64_t tick);

 private:
  struct DenseSlot {
    qp::QpDims dims;
    qp::QpProblem problem;
    qp::QpSolution solution;
    std::unique_ptr<qp::Solver> solver;
    bool has_solution = false;
    std::int64_t last_used = 0;
  };
  struct SparseSlot {
    qp::OcpDims dims;
    std::unique_ptr<qp::OcpQp> problem;
    std::unique_ptr<qp::OcpSolution> solution;
    std::unique_ptr<qp::OcpSolver> solver;
    bool has_solution = false;
    std::int64_t last_used = 0;
  };
  DenseSlot* FindDenseSlot();
  SparseSlot* FindSparseSlot();
  qp::QpStatus SolveDense(double* condense_s, double* solve_s);
  qp::QpStatus SolveSparse(double* condense_s, double* solve_s);
  void AcceptSolution();
  void HoldPreviousPlan();

  bool setup_ = false;
  MpcConfig config_;
  SrbdParams params_;
  std::vector<std::string> warnings_;
  qp::QpOptions qp_options_;
  const qp::SolverEntry* solver_ = nullptr;  // the configured solver (qp/registry.h)
  bool ocp_form_ = false;  // the solver takes the stage-wise form (SolverEntry::make_ocp)
  MpcHorizon horizon_;
  CondensedQpBuilder condenser_;
  std::vector<DenseSlot> dense_slots_;
  std::vector<SparseSlot> sparse_slots_;
  OcpWarmStart sparse_warm_;             // last riccati solution, foot-indexed
  const SparseSlot* last_sparse_ = nullptr;  // slot of the last successful riccati solve
  qp::OcpDims ocp_dims_;       // shape of the current tick (sized at setup)
  Eigen::VectorXd inputs_;     // U of the current solve (5-input layout, max size)
  MpcPlan plan_;
  MpcTimings timings_;
  MpcStatus status_ = MpcStatus::kNotSetUp;
  qp::QpStatus qp_status_ = qp::QpStatus::kNotSetUp;
  int qp_iterations_ = 0;
  std::int64_t failures_ = 0;
  int consecutive_failures_ = 0;
  int shape_allocations_ = 0;
  std::int64_t use_counter_ = 0;
};

/// snake_case name of an MpcStatus ("solved", "failed_hold_plan", ...).
const char* MpcStatusName(MpcStatus status);

}  // namespace hector::mpc
