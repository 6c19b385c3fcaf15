// Small visitable config structs shared by the io tests.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hector/common/types.h"
#include "hector/common/visit.h"

namespace hector::io::test {

/// A choice field: an enum with a name table (common/visit.h).
enum class Solver { kDense, kRiccati };
inline constexpr EnumName<Solver> kSolverNames[] = {{Solver::kDense, "dense"},
                                                    {Solver::kRiccati, "riccati"}};
constexpr std::span<const EnumName<Solver>> EnumNames(Solver) { return kSolverNames; }

/// A choice with a name that YAML 1.1 reads as a bool ("off"): the writer quotes it.
enum class Gait { kStand, kWalk, kOff };
inline constexpr EnumName<Gait> kGaitNames[] = {
    {Gait::kStand, "stand"}, {Gait::kWalk, "walk"}, {Gait::kOff, "off"}};
constexpr std::span<const EnumName<Gait>> EnumNames(Gait) { return kGaitNames; }

struct Weights {
  Vec3 q = Vec3(1.0, 2.0, 3.0);
  double r = 1e-4;
  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("q", &q, "state weights", Range{0.0, 1e6});
    a->Visit("r", &r, "input weight", Range{0.0, 1.0});
  }
};

struct Mpc {
  int horizon = 10;
  double dt = 0.04;
  Solver solver = Solver::kRiccati;
  Weights weights;
  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("horizon", &horizon, "prediction steps", Range{1, 100});
    a->Visit("dt", &dt, "MPC step [s]", Range{1e-3, 0.2});
    a->Visit("solver", &solver, "QP solver");
    a->Visit("weights", &weights, "cost weights");
  }
};

struct Step {
  double t = 0.0;
  double vx = 0.0;
  std::optional<Gait> gait;  // none: keep
  template <typename Archive>
  void Visit(Archive* a) {
    a->VisitRequired("t", &t, "start time [s]", Range{0.0, 1e6});
    a->Visit("vx", &vx, "forward speed [m/s]");
    a->Visit("gait", &gait, "gait name");
  }
};

struct Root {
  bool verbose = false;
  std::string name = "demo";
  double duration_s = 1.0;
  std::array<double, 2> window = {0.0, 1.0};
  std::vector<double> gains = {1.0, 2.0};
  std::vector<Vec3> points;
  std::optional<double> limit;
  Eigen::VectorXd free = Eigen::VectorXd::Zero(2);
  Mpc mpc;
  std::vector<Solver> fallbacks = {Solver::kRiccati};
  std::vector<Step> steps;
  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("verbose", &verbose, "print more");
    a->Visit("name", &name, "run name");
    a->VisitRequired("duration_s", &duration_s, "run length [s]", Range{0.0, 100.0});
    a->Visit("window", &window, "time window [s]");
    a->Visit("gains", &gains, "gain list", Range{-10.0, 10.0});
    a->Visit("points", &points, "points [m]");
    a->Visit("limit", &limit, "optional limit", Range{0.0, std::numeric_limits<double>::infinity()});
    a->Visit("free", &free, "free-length vector");
    a->Visit("mpc", &mpc, "MPC options");
    a->Visit("fallbacks", &fallbacks, "solvers to try next");
    a->Visit("steps", &steps, "command steps");
  }
};

/// Root without required keys (for override tests that start from defaults).
struct Plain {
  Mpc mpc;
  std::vector<Step> steps;
  std::string text = "a";
  template <typename Archive>
  void Visit(Archive* a) {
    a->Visit("mpc", &mpc, "MPC options");
    a->Visit("steps", &steps, "command steps");
    a->Visit("text", &text, "free text");
  }
};

}  // namespace hector::io::test
