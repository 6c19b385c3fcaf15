// Reading a run's CSV log back (scenario/log_reader.h): the header, the columns that hold
// data, and the errors for a missing or empty file.
#include "hector/scenario/log_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace hector::scenario {
namespace {

namespace fs = std::filesystem;

fs::path WriteFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(::testing::TempDir()) /
                        ("hector_log_reader_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(LogReaderTest, ReadsTheHeaderInOrderTrimmed) {
  const fs::path csv = WriteFile("header.csv", " t_s , com_x_m,mpc_solve_us \n0,1,2\n");
  std::string error;
  EXPECT_EQ(ReadCsvHeader(csv.string(), &error),
            (std::vector<std::string>{"t_s", "com_x_m", "mpc_solve_us"}));
  EXPECT_TRUE(error.empty()) << error;
  fs::remove(csv);
}

TEST(LogReaderTest, ColumnsWithDataSkipNanAndEmptyColumns) {
  // b is NaN everywhere, c only on the first rows, d empty, e infinite: b, d and e have no
  // finite value and are left out; the order of the header is kept
  const fs::path csv = WriteFile("data.csv",
                                 "a,b,c,d,e\n"
                                 "0,nan,nan,,inf\n"
                                 "1,nan,nan,,-inf\n"
                                 "2,nan,3.5,,inf\n");
  std::string error;
  EXPECT_EQ(ReadCsvColumnsWithData(csv.string(), &error),
            (std::vector<std::string>{"a", "c"}));
  EXPECT_TRUE(error.empty()) << error;
  fs::remove(csv);
}

TEST(LogReaderTest, AShortRowCountsForTheColumnsItHas) {
  const fs::path csv = WriteFile("short.csv", "a,b,c\n1\n,2\n");
  std::string error;
  EXPECT_EQ(ReadCsvColumnsWithData(csv.string(), &error),
            (std::vector<std::string>{"a", "b"}));
  fs::remove(csv);
}

TEST(LogReaderTest, MissingOrEmptyFileIsAnErrorNamingIt) {
  std::string error;
  EXPECT_TRUE(ReadCsvHeader("/nonexistent/hector/missing.csv", &error).empty());
  EXPECT_NE(error.find("missing.csv"), std::string::npos) << error;
  const fs::path empty = WriteFile("empty.csv", "\n");
  error.clear();
  EXPECT_TRUE(ReadCsvColumnsWithData(empty.string(), &error).empty());
  EXPECT_NE(error.find("no header"), std::string::npos) << error;
  EXPECT_TRUE(ReadCsvHeader(empty.string(), nullptr).empty());  // error may be null
  fs::remove(empty);
}

}  // namespace
}  // namespace hector::scenario
