#include "hector/qp/registry.h"

#include <gtest/gtest.h>

#include <set>

#include "hector/common/error.h"

namespace hector::qp {
namespace {

TEST(RegistryTest, EveryNameMakesThatSolver) {
  const std::vector<std::string> names = SolverNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const std::string& name : names) {
    const auto solver = MakeSolver(name);
    ASSERT_NE(solver, nullptr);
    EXPECT_EQ(solver->name(), name);
  }
}

TEST(RegistryTest, UnknownNameIsConfigError) {
  try {
    MakeSolver("no_such_solver");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_solver"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "solver");
  }
}

}  // namespace
}  // namespace hector::qp
