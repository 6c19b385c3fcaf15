// Reading a run's CSV log back (scenario/log_reader.h): the header, the columns that hold
// data, and the errors for a missing or empty file.
#include "hector/scenario/log_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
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

TEST(LogReaderTest, TableHoldsEveryRowWithNanForMissingFields) {
  // c is NaN in the file, d empty, the last row short; a blank line is not a row
  const fs::path csv = WriteFile("table.csv",
                                 "a,b,c,d\n"
                                 "0,1.5,nan,\n"
                                 "\n"
                                 "1,-2e3,nan,\n"
                                 "2\n");
  std::string error;
  const CsvTable table = ReadCsvTable(csv.string(), &error);
  EXPECT_TRUE(error.empty()) << error;
  ASSERT_EQ(table.columns, (std::vector<std::string>{"a", "b", "c", "d"}));
  ASSERT_EQ(table.num_rows(), 3);
  EXPECT_EQ(*table.Column("a"), (std::vector<double>{0.0, 1.0, 2.0}));
  const std::vector<double>& b = *table.Column("b");
  EXPECT_EQ(b[0], 1.5);
  EXPECT_EQ(b[1], -2000.0);
  EXPECT_TRUE(std::isnan(b[2]));
  for (const char* name : {"c", "d"}) {
    for (double v : *table.Column(name)) EXPECT_TRUE(std::isnan(v)) << name;
  }
  EXPECT_EQ(table.Column("e"), nullptr);
  EXPECT_EQ(table.Find("c"), 2);
  EXPECT_EQ(ColumnsWithData(table), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(ColumnsWithData(table), ReadCsvColumnsWithData(csv.string(), nullptr));
  fs::remove(csv);
  error.clear();
  EXPECT_TRUE(ReadCsvTable("/nonexistent/hector/missing.csv", &error).columns.empty());
  EXPECT_NE(error.find("missing.csv"), std::string::npos) << error;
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
