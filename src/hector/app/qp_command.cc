#include "hector/app/qp_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/io/json_writer.h"
#include "hector/mpc/sparse_qp.h"
#include "hector/qp/auto_solver.h"
#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_dump.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"

namespace hector::app {
namespace {

struct QpSolveArgs {
  std::vector<std::string> files;
  std::string solver = "auto";
  int reps = 20;
  int max_iterations = 0;  // 0: each solver's own default
  bool json = false;
};

struct QpSolveResult {
  std::string name;
  std::string format;
  std::string solver;   // the solver that produced the answer
  std::string attempts;  // "auto": what ran before it, e.g. "dense max_iterations"
  qp::QpStatus status = qp::QpStatus::kNotSetUp;
  double objective = 0.0;
  qp::KktResiduals kkt;
  int iterations = 0;
  double solve_time_s = 0.0;
};

const char* FormatName(qp::QpFileFormat format) {
  switch (format) {
    case qp::QpFileFormat::kDump: return "dump";
    case qp::QpFileFormat::kQps: return "qps";
    case qp::QpFileFormat::kOcpDump: return "ocp";
    case qp::QpFileFormat::kUnknown: break;
  }
  return "unknown";
}

// median of the per-solve times
double Median(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  const std::size_t mid = times.size() / 2;
  return times.size() % 2 == 1 ? times[mid] : 0.5 * (times[mid - 1] + times[mid]);
}

// reps cold solves, timed one by one; the reported solve is the last one
template <class SolveOnce>
std::vector<double> TimeSolves(int reps, SolveOnce&& solve_once) {
  std::vector<double> times(static_cast<std::size_t>(reps));
  for (double& t : times) {
    const auto start = std::chrono::steady_clock::now();
    solve_once();
    t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return times;
}

// the sub-solver runs that came before the answer of an "auto" solve
std::string EarlierAttempts(const qp::Solver& solver) {
  std::string out;
  if (const auto* a = dynamic_cast<const qp::AutoSolver*>(&solver)) {
    const auto attempts = a->attempts();
    for (std::size_t k = 0; k + 1 < attempts.size(); ++k) {
      out += (out.empty() ? "" : ", ") + std::string(attempts[k].solver) + " " +
             std::string(qp::StatusName(attempts[k].status));
    }
  }
  return out;
}

QpSolveResult SolveFile(const std::string& file, const qp::SolverEntry& entry, int reps,
                        const qp::QpOptions& options) {
  const qp::QpFileContent content = qp::ReadAnyQpFile(file);
  QpSolveResult r;
  r.name = content.name;
  r.format = FormatName(content.format);
  const qp::QpProblem& p = content.dense;
  qp::QpSolution solution(p.dims());
  std::vector<double> times;
  if (content.format == qp::QpFileFormat::kOcpDump && entry.make_ocp != nullptr) {
    // the stage-wise form as it is, with the MPC's compiled stage kernels where shapes fit
    const std::unique_ptr<qp::OcpSolver> solver = entry.make_ocp(mpc::OcpStageKernels());
    solver->SetupOcp(content.ocp.dims, options);
    qp::OcpSolution ocp_solution(content.ocp.dims);
    times = TimeSolves(reps, [&] { solver->SolveOcp(content.ocp, false, &ocp_solution); });
    qp::OcpSolutionToQp(ocp_solution, &solution);
    r.attempts = EarlierAttempts(*solver);
  } else {
    const std::unique_ptr<qp::Solver> solver = entry.make();
    solver->Setup(p.dims(), options);
    times = TimeSolves(reps, [&] { solver->Solve(p, false, &solution); });
    r.attempts = EarlierAttempts(*solver);
  }
  r.status = solution.info.status;
  r.solver = std::string(solution.info.solver);
  r.solve_time_s = Median(std::move(times));
  r.objective = qp::Objective(p, solution.x);
  r.kkt = qp::ComputeKkt(p, solution);
  r.iterations = solution.info.iterations;
  return r;
}

void PrintResult(const QpSolveResult& r, bool json) {
  if (json) {
    io::JsonWriter w(0);
    w.BeginObject();
    w.Key("name").Value(r.name);
    w.Key("format").Value(r.format);
    w.Key("solver").Value(r.solver);
    w.Key("status").Value(qp::StatusName(r.status));
    w.Key("objective").Value(r.objective);
    w.Key("primal_residual").Value(r.kkt.primal);
    w.Key("dual_residual").Value(r.kkt.dual);
    w.Key("iterations").Value(r.iterations);
    w.Key("solve_time_s").Value(r.solve_time_s);
    w.EndObject();
    std::printf("%s\n", w.str().c_str());
  } else {
    const std::string after = r.attempts.empty() ? "" : " (after " + r.attempts + ")";
    std::printf("%-28s %-17s solver %-8s objective %-24.15g primal %-9.2e dual %-9.2e "
                "iterations %-6d time %.3e s%s\n",
                r.name.c_str(), std::string(qp::StatusName(r.status)).c_str(),
                r.solver.c_str(), r.objective, r.kkt.primal, r.kkt.dual, r.iterations,
                r.solve_time_s, after.c_str());
  }
  std::fflush(stdout);
}

void RunQpSolve(const QpSolveArgs& args) {
  const qp::SolverEntry& entry = qp::FindSolver(args.solver);
  qp::QpOptions options;  // tolerances 1e-9
  options.max_iterations = args.max_iterations;
  int failed = 0;
  for (const std::string& file : args.files) {
    const QpSolveResult r = SolveFile(file, entry, args.reps, options);
    PrintResult(r, args.json);
    if (r.status != qp::QpStatus::kSolved) ++failed;
  }
  if (failed > 0) {
    if (!args.json) {
      std::fprintf(stderr, "%d of %zu QP solves failed\n", failed, args.files.size());
    }
    SetExitCode(1);
  }
}

}  // namespace

void AddQpCommand(CLI::App* app) {
  CLI::App* qp_cmd = app->add_subcommand("qp", "QP solver tools (SPEC section 6)");
  qp_cmd->require_subcommand(1);
  CLI::App* solve = qp_cmd->add_subcommand(
      "solve", "Solve QP files (QPS, dense dump or OCP dump, told from the content)");
  auto args = std::make_shared<QpSolveArgs>();
  std::string solver_help = "QP solver:";
  for (const qp::SolverEntry& e : qp::Solvers()) {
    solver_help += "\n  " + std::string(e.name) + ": " + std::string(e.summary);
  }
  solve->add_option("files", args->files, "QP files (QPS, the dense dump or the OCP dump)")
      ->required()
      ->check(CLI::ExistingFile);
  solve->add_option("--solver", args->solver, solver_help)->capture_default_str();
  solve->add_option("--reps", args->reps, "Cold solves per problem; solve_time_s is their median")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  solve->add_option("--max-iterations", args->max_iterations,
                    "Iteration limit per solve; 0: each solver's own (dense max(1000, 10 (n + m)), "
                    "riccati 200)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  solve->add_flag("--json", args->json, "One JSON object per problem and line");
  solve->callback([args] { RunQpSolve(*args); });
}

}  // namespace hector::app
