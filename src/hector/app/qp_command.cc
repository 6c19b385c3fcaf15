#include "hector/app/qp_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hector/app/exit_code.h"
#include "hector/qp/qp_dump.h"
#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"

namespace hector::app {
namespace {

struct QpSolveArgs {
  std::vector<std::string> files;
  std::string solver = "dense";
  int reps = 20;
  bool json = false;
};

struct QpSolveResult {
  std::string name;
  qp::QpStatus status = qp::QpStatus::kNotSetUp;
  double objective = 0.0;
  qp::KktResiduals kkt;
  int iterations = 0;
  double solve_time_s = 0.0;
};

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// one Setup(), then reps cold solves; the reported solve is the last one
QpSolveResult SolveFile(const std::string& file, qp::Solver* solver, int reps) {
  QpSolveResult r;
  const qp::QpProblem p = qp::ReadQpFile(file, &r.name);
  const qp::QpDims dims = p.dims();
  solver->Setup(dims, qp::QpOptions{});
  qp::QpSolution solution(dims);
  std::vector<double> times(static_cast<std::size_t>(reps));
  for (int k = 0; k < reps; ++k) {
    const auto start = std::chrono::steady_clock::now();
    r.status = solver->Solve(p, /*warm_start=*/false, &solution);
    const auto stop = std::chrono::steady_clock::now();
    times[static_cast<std::size_t>(k)] = std::chrono::duration<double>(stop - start).count();
  }
  std::sort(times.begin(), times.end());
  const std::size_t mid = times.size() / 2;
  r.solve_time_s = times.size() % 2 == 1 ? times[mid] : 0.5 * (times[mid - 1] + times[mid]);
  r.objective = qp::Objective(p, solution.x);
  r.kkt = qp::ComputeKkt(p, solution);
  r.iterations = solution.info.iterations;
  return r;
}

void PrintResult(const QpSolveResult& r, bool json) {
  if (json) {
    std::printf(
        "{\"name\": %s, \"status\": %s, \"objective\": %s, \"primal_residual\": %s, "
        "\"dual_residual\": %s, \"iterations\": %d, \"solve_time_s\": %s}\n",
        JsonString(r.name).c_str(), JsonString(std::string(qp::StatusName(r.status))).c_str(),
        JsonNumber(r.objective).c_str(), JsonNumber(r.kkt.primal).c_str(),
        JsonNumber(r.kkt.dual).c_str(), r.iterations, JsonNumber(r.solve_time_s).c_str());
  } else {
    std::printf("%-28s %-17s objective %-24.15g primal %-9.2e dual %-9.2e iterations %-6d "
                "time %.3e s\n",
                r.name.c_str(), std::string(qp::StatusName(r.status)).c_str(), r.objective,
                r.kkt.primal, r.kkt.dual, r.iterations, r.solve_time_s);
  }
  std::fflush(stdout);
}

void RunQpSolve(const QpSolveArgs& args) {
  const std::unique_ptr<qp::Solver> solver = qp::MakeSolver(args.solver);
  int failed = 0;
  for (const std::string& file : args.files) {
    const QpSolveResult r = SolveFile(file, solver.get(), args.reps);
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
      "solve", "Solve QP files (QPS or dump format, told from the content)");
  auto args = std::make_shared<QpSolveArgs>();
  std::string solver_help = "QP solver, one of:";
  for (const std::string& s : qp::SolverNames()) solver_help += " " + s;
  solve->add_option("files", args->files, "QP files (QPS or the dump format)")
      ->required()
      ->check(CLI::ExistingFile);
  solve->add_option("--solver", args->solver, solver_help)->capture_default_str();
  solve->add_option("--reps", args->reps, "Cold solves per problem; solve_time_s is their median")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  solve->add_flag("--json", args->json, "One JSON object per problem and line");
  solve->callback([args] { RunQpSolve(*args); });
}

}  // namespace hector::app
