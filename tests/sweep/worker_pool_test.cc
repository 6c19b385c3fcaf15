#include "hector/sweep/worker_pool.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "sweep/test_util.h"

namespace hector::sweep {
namespace {

std::vector<WorkerOutcome> RunAll(const std::vector<WorkerJob>& jobs, int parallel,
                                  double timeout_s) {
  std::vector<WorkerOutcome> outcomes(jobs.size());
  std::vector<int> calls(jobs.size(), 0);
  RunWorkerJobs(jobs, parallel, timeout_s, [&](std::size_t i, const WorkerOutcome& o) {
    outcomes[i] = o;
    ++calls[i];
  });
  for (int c : calls) EXPECT_EQ(c, 1);
  return outcomes;
}

TEST(WorkerPoolTest, ExitCodesSignalsTimeoutsAndMissingProgramsAreReported) {
  test::TempDir dir("worker_pool");
  const std::string log = (dir.path() / "hello.log").string();
  const std::vector<WorkerJob> jobs = {
      {{"/bin/sh", "-c", "echo hello; echo oops >&2; exit 0"}, log},
      {{"/bin/sh", "-c", "exit 3"}, ""},
      {{"/bin/sh", "-c", "kill -SEGV $$"}, ""},
      {{"/bin/sh", "-c", "sleep 60"}, ""},
      {{"hector-no-such-program-xyz"}, ""},
  };
  const std::vector<WorkerOutcome> o = RunAll(jobs, 2, 1.0);
  EXPECT_EQ(o[0].status, WorkerStatus::kExited);
  EXPECT_EQ(o[0].exit_code, 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "hello\noops\n");
  EXPECT_EQ(o[1].status, WorkerStatus::kExited);
  EXPECT_EQ(o[1].exit_code, 3);
  EXPECT_EQ(o[2].status, WorkerStatus::kSignaled);
  EXPECT_EQ(o[2].signal, SIGSEGV);
  EXPECT_EQ(o[3].status, WorkerStatus::kTimedOut);
  EXPECT_GE(o[3].wall_time_s, 1.0);
  EXPECT_EQ(o[4].status, WorkerStatus::kNotStarted);
  EXPECT_NE(o[4].error.find("hector-no-such-program-xyz"), std::string::npos);
}

TEST(WorkerPoolTest, NeverRunsMoreThanTheLimitAtOnce) {
  // each worker holds a lock file while it runs: a second holder at the same time fails the
  // exclusive create (noclobber) and exits 1
  test::TempDir dir("worker_pool_limit");
  const std::string lock = (dir.path() / "lock").string();
  std::vector<WorkerJob> jobs;
  for (int i = 0; i < 6; ++i) {
    jobs.push_back({{"/bin/sh", "-c",
                     "set -C; : > '" + lock + "' || exit 1; sleep 0.1; rm -f '" + lock + "'"},
                    ""});
  }
  for (const WorkerOutcome& o : RunAll(jobs, 1, 30.0)) {
    EXPECT_EQ(o.status, WorkerStatus::kExited);
    EXPECT_EQ(o.exit_code, 0);
  }
}

TEST(WorkerPoolTest, SelfExecutableAndProcessorCount) {
  EXPECT_TRUE(std::filesystem::is_regular_file(SelfExecutable()));
  EXPECT_GE(ProcessorCount(), 1);
}

}  // namespace
}  // namespace hector::sweep
