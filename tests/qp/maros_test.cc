// Third-party QP sets through every registered solver (STYLE.md section 9,
// tests/data/qp/README.md): the Maros-Meszaros problems (maros/), the MPC benchmark QPs (mpc/)
// and the HECTOR sample QPs (hector/), all from the repository's own data (HECTOR_QP_DATA_DIR,
// unpacked at configure time). A missing file fails.
//
// Every (solver, problem) pair is asserted: it ends kSolved with an objective error
// |f - ref| / max(1, |ref|) <= 1e-6 (an absolute error for optima near 0, as QUADCMPC3), or it
// ends with the status kKnownFailures lists for it (an honest status, never "solved" with a
// wrong answer). The table is the record of what each solver cannot do today: "auto" may fail
// only where both "dense" and "riccati" fail (KnownFailures.AutoFailsOnlyWhereBothFail).
//
// Built twice: HECTOR_MAROS_LARGE=0 (ctest label unit) runs the Maros problems with
// n + m < kLargeSize plus the MPC and HECTOR sets; HECTOR_MAROS_LARGE=1 (label large) runs the
// Maros problems with n + m >= kLargeSize (seconds each, to keep the unit tests short). Solve
// times are bench/qp_bench.cc's and docs/benchmarks.md's, not measured here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "hector/qp/qp_dump.h"
#include "hector/qp/registry.h"
#include "qp/solver_test_util.h"

#ifndef HECTOR_MAROS_LARGE
#define HECTOR_MAROS_LARGE 0
#endif

namespace hector::qp::test {
namespace {

namespace fs = std::filesystem;

constexpr double kObjectiveTolerance = 1e-6;
constexpr int kLargeSize = 1000;  // n + m at which a Maros problem counts as large

fs::path DataDir() { return fs::path(HECTOR_QP_DATA_DIR); }

// The statuses the solvers end with where they do not solve a Maros problem (measured at the
// default QpOptions: tolerances 1e-9, 1000 iterations). Everything not listed must be solved
// within kObjectiveTolerance.
//   dense: the proximal loop of the dual active set reaches its iteration limit on three large
//     linear programs with a small quadratic part;
//   riccati: the interior point stalls short of the 1e-9 tolerances (numerical_error) on seven
//     problems, among them QPCBOEI2 (dual residual 1: the only positive definite one) and
//     ZECEVIC2 (n = 2); VALUES has a slightly negative eigenvalue (-1.3e-5), which its
//     convexity check reports (the dense solver's proximal shift absorbs it and solves);
//   auto: QFFFFF80, where both fail (riccati first, then dense; the smaller residual is kept);
//     with the solvers' own iteration budgets it solves it (MarosAuto below).
const std::map<std::string, std::map<std::string, QpStatus>>& KnownFailures() {
  static const std::map<std::string, std::map<std::string, QpStatus>> table = {
      {"dense",
       {{"QFFFFF80", QpStatus::kMaxIterations},
        {"QGFRDXPN", QpStatus::kMaxIterations},
        {"QSCRS8", QpStatus::kMaxIterations}}},
      {"riccati",
       {{"QBEACONF", QpStatus::kNumericalError},
        {"QCAPRI", QpStatus::kNumericalError},
        {"QETAMACR", QpStatus::kNumericalError},
        {"QFFFFF80", QpStatus::kNumericalError},
        {"QPCBOEI2", QpStatus::kNumericalError},
        {"QSHARE1B", QpStatus::kNumericalError},
        {"VALUES", QpStatus::kNonConvex},
        {"ZECEVIC2", QpStatus::kNumericalError}}},
      {"auto", {{"QFFFFF80", QpStatus::kNumericalError}}},
  };
  return table;
}

// the status (solver, problem) is known to end with, or kSolved
QpStatus Expected(const std::string& solver, const std::string& problem) {
  const auto& table = KnownFailures();
  const auto s = table.find(solver);
  if (s == table.end()) return QpStatus::kSolved;
  const auto p = s->second.find(problem);
  return p == s->second.end() ? QpStatus::kSolved : p->second;
}

struct Reference {
  std::string name;
  fs::path file;
  double ref = 0.0;
  std::string hessian;  // "pd", "psd" or "-" (not in the table)
  int size = 0;         // n + m
};

// the rows of <set>/problems.tsv; a missing table gives no rows, which fails
// QpDataSets.AllPresent and leaves the parameterized suites uninstantiated (a gtest failure)
std::vector<Reference> LoadSet(const std::string& set, const std::string& ref_column,
                               const std::string& file_suffix) {
  const fs::path dir = DataDir() / set;
  const fs::path table = dir / "problems.tsv";
  std::vector<Reference> out;
  for (auto& row : ReadTable(table)) {
    Reference r;
    r.name = row["name"];
    r.file = set == "hector" ? dir / (r.name + file_suffix) : dir / "qps" / (r.name + file_suffix);
    r.ref = std::stod(row[ref_column]);
    r.hessian = row.count("hessian") ? (row["hessian"] == "pd" ? "pd" : "psd") : "-";
    const int n = std::stoi(row["n"]);
    const int m = row.count("m") ? std::stoi(row["m"])
                                 : std::stoi(row["m_eq"]) + std::stoi(row["m_ineq"]);
    r.size = n + m;
    out.push_back(r);
  }
  return out;
}

const std::vector<Reference>& Maros() {
  static const auto set = LoadSet("maros", "ref_opt_bpmpd", ".QPS");
  return set;
}
[[maybe_unused]] const std::vector<Reference>& MpcSet() {
  static const auto set = LoadSet("mpc", "ref_opt_cvxopt", ".QPS");
  return set;
}
[[maybe_unused]] const std::vector<Reference>& HectorSet() {
  static const auto set = LoadSet("hector", "ref_obj_qpoases", ".txt");
  return set;
}

struct Outcome {
  QpStatus status = QpStatus::kNotSetUp;
  std::string_view solver;  // the one that produced the result ("auto" picks one)
  double objective = 0.0;
  double error = 0.0;
  int iterations = 0;
};

Outcome SolveReference(const std::string& solver, const Reference& r,
                       const QpOptions& options = QpOptions{}) {
  EXPECT_TRUE(fs::exists(r.file)) << "QP data file missing: " << r.file;
  const QpProblem p = ReadQpFile(r.file);
  SolverHarness h(solver, options);
  QpSolution s;
  Outcome o;
  o.status = h.Solve(p, false, &s);  // the harness checks that "solved" is backed by the KKT
  o.solver = s.info.solver;
  o.objective = Objective(p, s.x);
  o.error = std::abs(o.objective - r.ref) / std::max(1.0, std::abs(r.ref));
  o.iterations = s.info.iterations;
  return o;
}

void Print(const std::string& solver, const Reference& r, const Outcome& o) {
  std::printf("%-8s %-24s %-4s %-17s by %-8s f %-+.10e ref %-+.10e err %.1e it %5d\n",
              solver.c_str(), r.name.c_str(), r.hessian.c_str(),
              std::string(StatusName(o.status)).c_str(), std::string(o.solver).c_str(),
              o.objective, r.ref, o.error, o.iterations);
  std::fflush(stdout);
}

// solved within tolerance, or the known failure status
void ExpectOutcome(const std::string& solver, const Reference& r, const Outcome& o) {
  const QpStatus expected = Expected(solver, r.name);
  if (expected == QpStatus::kSolved) {
    EXPECT_EQ(o.status, QpStatus::kSolved) << StatusName(o.status);
    EXPECT_LE(o.error, kObjectiveTolerance) << "f " << o.objective << " ref " << r.ref;
  } else {
    EXPECT_EQ(o.status, expected) << "known failure changed: now " << StatusName(o.status)
                                  << " (update KnownFailures)";
  }
}

// (solver, problem name) parameters
using Param = std::tuple<std::string, std::string>;

std::vector<Param> Params(const std::vector<Reference>& set, bool (*keep)(const Reference&)) {
  std::vector<Param> out;
  for (const std::string& solver : SolverNames()) {
    for (const Reference& r : set) {
      if (keep(r)) out.emplace_back(solver, r.name);
    }
  }
  return out;
}

const Reference& Find(const std::vector<Reference>& set, const std::string& name) {
  for (const Reference& r : set) {
    if (r.name == name) return r;
  }
  ADD_FAILURE() << "no problem " << name;
  static const Reference none;
  return none;
}

std::string Name(const ::testing::TestParamInfo<Param>& info) {
  return ParamName(std::get<0>(info.param) + "_" + std::get<1>(info.param));
}

[[maybe_unused]] bool IsSmall(const Reference& r) { return r.size < kLargeSize; }
[[maybe_unused]] bool IsLarge(const Reference& r) { return r.size >= kLargeSize; }
[[maybe_unused]] bool Any(const Reference&) { return true; }

// one Maros-Meszaros problem
class MarosTest : public ::testing::TestWithParam<Param> {};

TEST_P(MarosTest, Solve) {
  const auto& [solver, name] = GetParam();
  const Reference& r = Find(Maros(), name);
  const Outcome o = SolveReference(solver, r);
  Print(solver, r, o);
  ExpectOutcome(solver, r, o);
}

#if HECTOR_MAROS_LARGE

INSTANTIATE_TEST_SUITE_P(Large, MarosTest, ::testing::ValuesIn(Params(Maros(), IsLarge)), Name);

// where "auto" fails at the default QpOptions (1000 iterations), it solves with each solver's
// own iteration budget (max_iterations = 0: dense max(1000, 10 (n + m)), riccati 200), the
// default of `hector qp solve`: QFFFFF80 (riccati numerical_error, then dense in 1340
// iterations), so auto solves all 56 problems there
TEST(MarosAuto, SolvesItsKnownFailuresWithTheSolversOwnBudgets) {
  QpOptions own_budgets;
  own_budgets.max_iterations = 0;
  ASSERT_FALSE(KnownFailures().at("auto").empty());
  for (const auto& [name, status] : KnownFailures().at("auto")) {
    const Reference& r = Find(Maros(), name);
    const Outcome o = SolveReference("auto", r, own_budgets);
    Print("auto", r, o);
    EXPECT_EQ(o.status, QpStatus::kSolved) << name << ": " << StatusName(o.status);
    EXPECT_LE(o.error, kObjectiveTolerance) << name;
  }
}

#else

INSTANTIATE_TEST_SUITE_P(Small, MarosTest, ::testing::ValuesIn(Params(Maros(), IsSmall)), Name);

// the repository's data sets are all there (tests/data/qp/README.md)
TEST(QpDataSets, AllPresent) {
  EXPECT_EQ(Maros().size(), 56u) << DataDir() / "maros" / "problems.tsv";
  EXPECT_EQ(MpcSet().size(), 41u) << DataDir() / "mpc" / "problems.tsv";
  EXPECT_EQ(HectorSet().size(), 24u) << DataDir() / "hector" / "problems.tsv";
  for (const auto* set : {&Maros(), &MpcSet(), &HectorSet()}) {
    for (const Reference& r : *set) EXPECT_TRUE(fs::exists(r.file)) << r.file;
  }
}

// the data set and the failure table: all 56 problems there, every known failure names a
// problem of the set, at most 15 % of the set per solver, and "auto" fails exactly where both
// other solvers fail
TEST(KnownFailures, AutoFailsOnlyWhereBothFail) {
  EXPECT_EQ(Maros().size(), 56u);
  std::set<std::string> names;
  for (const Reference& r : Maros()) names.insert(r.name);
  for (const auto& [solver, failures] : KnownFailures()) {
    EXPECT_LE(failures.size(), 0.15 * Maros().size()) << solver;
    for (const auto& [problem, status] : failures) {
      EXPECT_TRUE(names.count(problem)) << solver << " " << problem;
      EXPECT_NE(status, QpStatus::kSolved) << solver << " " << problem;
    }
  }
  for (const std::string& problem : names) {
    const bool both = Expected("dense", problem) != QpStatus::kSolved &&
                      Expected("riccati", problem) != QpStatus::kSolved;
    EXPECT_EQ(Expected("auto", problem) != QpStatus::kSolved, both) << problem;
  }
}

// the MPC benchmark QPs: every one must be solved within tolerance (LIPMWALK's all-zero rows
// with h ~ -1e-17 included)
class MpcSetTest : public ::testing::TestWithParam<Param> {};

TEST_P(MpcSetTest, Solve) {
  const auto& [solver, name] = GetParam();
  const Reference& r = Find(MpcSet(), name);
  const Outcome o = SolveReference(solver, r);
  Print(solver, r, o);
  EXPECT_EQ(o.status, QpStatus::kSolved) << StatusName(o.status);
  EXPECT_LE(o.error, kObjectiveTolerance) << "f " << o.objective << " ref " << r.ref;
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, MpcSetTest, ::testing::ValuesIn(Params(MpcSet(), Any)),
                         Name);

// the HECTOR sample QPs against qpOASES' objective
class HectorSampleTest : public ::testing::TestWithParam<Param> {};

TEST_P(HectorSampleTest, Solve) {
  const auto& [solver, name] = GetParam();
  const Reference& r = Find(HectorSet(), name);
  const Outcome o = SolveReference(solver, r);
  Print(solver, r, o);
  EXPECT_EQ(o.status, QpStatus::kSolved) << StatusName(o.status);
  EXPECT_LE(o.error, kObjectiveTolerance) << "f " << o.objective << " ref " << r.ref;
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, HectorSampleTest,
                         ::testing::ValuesIn(Params(HectorSet(), Any)), Name);
#endif

}  // namespace
}  // namespace hector::qp::test
