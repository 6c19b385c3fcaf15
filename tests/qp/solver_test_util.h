// Helpers shared by the solver suite and the Maros-Meszaros tests: run a registered solver and
// check that a "solved" status is backed by its residuals.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>
#include <memory>
#include <string>

#include "hector/qp/qp_types.h"
#include "hector/qp/registry.h"

namespace hector::qp::test {

/// Rows of a problems.tsv ('#' comments, one header line), as column -> value.
inline std::vector<std::map<std::string, std::string>> ReadTable(
    const std::filesystem::path& path) {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(path);
  std::vector<std::string> header;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, '\t');) cells.push_back(cell);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

/// Owns one registered solver; sets it up again whenever the problem size changes.
class SolverHarness {
 public:
  explicit SolverHarness(const std::string& name, const QpOptions& options = QpOptions{})
      : solver_(MakeSolver(name)), options_(options) {}

  Solver& solver() { return *solver_; }
  const QpOptions& options() const { return options_; }

  /// Setup() for p's size unless already done for it.
  void Prepare(const QpProblem& p) {
    if (!set_up_ || !(p.dims() == dims_)) {
      solver_->Setup(p.dims(), options_);
      dims_ = p.dims();
      set_up_ = true;
    }
  }

  /// Solves p (sizing *s) and checks the result is honest: no NaN, info.status agrees, and
  /// "solved" only with ComputeKkt residuals within the solver's tolerances.
  QpStatus Solve(const QpProblem& p, bool warm_start, QpSolution* s) {
    Prepare(p);
    if (!(s->x.size() == p.g.size() && s->y_constraint.size() == p.A.rows())) s->Resize(p.dims());
    const QpStatus status = solver_->Solve(p, warm_start, s);
    CheckHonest(p, *s, status);
    return status;
  }

  void CheckHonest(const QpProblem& p, const QpSolution& s, QpStatus status) const {
    EXPECT_EQ(status, s.info.status) << "Solve() return value and info.status differ";
    EXPECT_TRUE(s.x.allFinite() && s.y_bound.allFinite() && s.y_constraint.allFinite())
        << "solution holds NaN or Inf (status " << StatusName(status) << ")";
    if (status != QpStatus::kSolved) return;
    const KktResiduals k = ComputeKkt(p, s);
    // tiny slack for the order of floating-point sums
    const double slack = 1.0 + 1e-6;
    EXPECT_LE(k.primal, options_.primal_tolerance * slack) << "reported solved, primal residual";
    EXPECT_LE(k.dual, options_.dual_tolerance * slack) << "reported solved, dual residual";
    EXPECT_LE(k.complementarity, options_.complementarity_tolerance * slack)
        << "reported solved, complementarity";
  }

 private:
  std::unique_ptr<Solver> solver_;
  QpOptions options_;
  QpDims dims_;
  bool set_up_ = false;
};

/// gtest parameter name from a solver name (alphanumerics only).
inline std::string ParamName(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

}  // namespace hector::qp::test
