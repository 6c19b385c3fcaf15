// io::RunProcess and io::ProcessPipe with /bin/sh as the child: exit codes, captured output,
// working folder, signals, a missing program, a child that stops reading.
#include "hector/io/subprocess.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hector/common/error.h"

namespace hector::io {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("hector_subprocess_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SubprocessTest, CapturesStdoutAndStderrAndTheExitCode) {
  const ProcessResult r = RunProcess({"sh", "-c", "echo to-out; echo to-err >&2; exit 3"});
  EXPECT_TRUE(r.started());
  EXPECT_EQ(r.exit_status, 3);
  EXPECT_NE(r.output.find("to-out"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("to-err"), std::string::npos) << r.output;
  EXPECT_EQ(RunProcess({"true"}).exit_status, 0);
}

TEST(SubprocessTest, RunsInTheWorkingFolderWithStdinClosed) {
  const fs::path dir = FreshDir("cwd");
  // `cat` reads /dev/null: it ends at once instead of waiting for the test's stdin
  const ProcessResult r = RunProcess({"sh", "-c", "cat; pwd; echo made > file.txt"}, dir.string());
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_EQ(fs::canonical(r.output.substr(0, r.output.find('\n'))), fs::canonical(dir));
  EXPECT_TRUE(fs::exists(dir / "file.txt"));
  fs::remove_all(dir);
}

TEST(SubprocessTest, AMissingProgramOrFolderIsReportedNotThrown) {
  const ProcessResult missing = RunProcess({"hector-no-such-program-xyz"});
  EXPECT_FALSE(missing.started());
  EXPECT_NE(missing.output.find("No such file"), std::string::npos) << missing.output;
  const ProcessResult no_dir = RunProcess({"true"}, "/nonexistent/hector/folder");
  EXPECT_FALSE(no_dir.started());
}

TEST(SubprocessTest, ASignalIsReportedAs128PlusItsNumber) {
  const ProcessResult r = RunProcess({"sh", "-c", "kill -TERM $$"});
  EXPECT_EQ(r.exit_status, 128 + SIGTERM);
}

TEST(SubprocessTest, PipeFeedsTheChildsStdin) {
  const fs::path dir = FreshDir("pipe");
  const fs::path file = dir / "copy.bin";
  std::string data;
  for (int i = 0; i < 300000; ++i) data += static_cast<char>(i % 251);  // beyond a pipe buffer
  {
    ProcessPipe pipe({"sh", "-c", "cat > '" + file.string() + "'"});
    EXPECT_EQ(pipe.program(), "sh");
    ASSERT_TRUE(pipe.Write(data.data(), data.size())) << pipe.error();
    EXPECT_TRUE(pipe.Close()) << pipe.error();
    EXPECT_TRUE(pipe.Close());  // idempotent
    EXPECT_FALSE(pipe.Write("x", 1));
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream copy;
  copy << in.rdbuf();
  EXPECT_EQ(copy.str(), data);
  fs::remove_all(dir);
}

TEST(SubprocessTest, PipeReportsAFailingChild) {
  ProcessPipe pipe({"sh", "-c", "exit 4"});
  EXPECT_FALSE(pipe.Close());
  EXPECT_NE(pipe.error().find("exited with status 4"), std::string::npos) << pipe.error();
}

TEST(SubprocessTest, PipeToAChildThatStopsReadingFailsWithoutSigpipe) {
  // the child exits without reading: the write fails with EPIPE instead of killing the test
  ProcessPipe pipe({"true"});
  const std::vector<char> block(1 << 20, 'x');
  bool written = true;
  for (int i = 0; i < 16 && written; ++i) written = pipe.Write(block.data(), block.size());
  EXPECT_FALSE(written);
  EXPECT_NE(pipe.error().find("stopped reading"), std::string::npos) << pipe.error();
  EXPECT_FALSE(pipe.Close());
}

TEST(SubprocessTest, PipeToAMissingProgramIsAConfigError) {
  EXPECT_THROW(ProcessPipe({"hector-no-such-program-xyz"}), ConfigError);
}

}  // namespace
}  // namespace hector::io
