#include "hector/io/csv_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/alloc_counter.h"
#include "hector/common/error.h"

namespace hector::io {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(CsvLogTest, HeaderAndRows) {
  const std::string path = TempPath("hector_csv_basic.csv");
  {
    CsvLog log;
    const int t = log.AddColumn("t_s");
    const int x = log.AddColumn("com_x_m");
    log.AddColumns({"tau_left_knee_Nm", "flag"});
    log.Open(path, 16);
    std::span<double> row = log.AppendRow();
    row[t] = 0.001;
    row[x] = 1.0 / 3.0;
    const double values[] = {0.002, -2.5e-12, 123456789012.0, 1.0};
    log.Append(values);
    EXPECT_EQ(log.buffered_rows(), 2);
  }  // destructor flushes
  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,com_x_m,tau_left_knee_Nm,flag");
  EXPECT_EQ(lines[1], "0.001,0.333333333,nan,nan");
  EXPECT_EQ(lines[2], "0.002,-2.5e-12,1.23456789e+11,1");
  std::remove(path.c_str());
}

TEST(CsvLogTest, AppendDoesNotAllocate) {
  const std::string path = TempPath("hector_csv_alloc.csv");
  CsvLog log;
  for (int i = 0; i < 40; ++i) log.AddColumn(std::to_string(i) + "_m");
  log.Open(path, 1000);
  std::vector<double> values(40, 0.5);
  {
    hector::test::AllocCounter counter;
    for (int i = 0; i < 500; ++i) {
      values[0] = i;
      log.Append(values);
      std::span<double> row = log.AppendRow();
      row[1] = i;
    }
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_EQ(log.buffered_rows(), 1000);
  // a flush (also the automatic one when full) allocates nothing either
  {
    hector::test::AllocCounter counter;
    log.Append(values);  // full: flushes 1000 rows, then buffers this one
    EXPECT_TRUE(log.Flush());
    EXPECT_EQ(counter.count(), 0);
  }
  EXPECT_EQ(log.written_rows(), 1001);
  EXPECT_EQ(log.dropped_rows(), 0);
  log.Close();
  EXPECT_EQ(Lines(ReadFile(path)).size(), 1002u);
  std::remove(path.c_str());
}

TEST(CsvLogTest, FlushWhenFullKeepsEveryRowInOrder) {
  const std::string path = TempPath("hector_csv_full.csv");
  {
    CsvLog log;
    log.AddColumn("i");
    log.Open(path, 7);
    for (int i = 0; i < 100; ++i) {
      const double v = i;
      log.Append({&v, 1});
      if (i == 50) log.Flush();
    }
    EXPECT_EQ(log.written_rows() + log.buffered_rows(), 100);
  }
  const std::vector<std::string> lines = Lines(ReadFile(path));
  ASSERT_EQ(lines.size(), 101u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(lines[i + 1], std::to_string(i));
  std::remove(path.c_str());
}

TEST(CsvLogTest, FlushOnDestroyAfterException) {
  const std::string path = TempPath("hector_csv_throw.csv");
  try {
    CsvLog log;
    log.AddColumn("t_s");
    log.Open(path, 64);
    for (int i = 0; i < 10; ++i) {
      const double v = 0.1 * i;
      log.Append({&v, 1});
    }
    throw std::runtime_error("run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Lines(ReadFile(path)).size(), 11u);
  std::remove(path.c_str());
}

TEST(CsvLogTest, ExplicitFlushWritesNow) {
  const std::string path = TempPath("hector_csv_flush.csv");
  CsvLog log;
  log.AddColumn("t_s");
  log.Open(path, 64);
  const double v = 1.5;
  log.Append({&v, 1});
  EXPECT_EQ(Lines(ReadFile(path)).size(), 1u);  // header only, row buffered
  EXPECT_TRUE(log.Flush());
  EXPECT_EQ(Lines(ReadFile(path)).size(), 2u);
  EXPECT_EQ(log.buffered_rows(), 0);
  EXPECT_TRUE(log.Close());
  EXPECT_FALSE(log.is_open());
  EXPECT_TRUE(log.Flush());  // closed: nothing to do
  std::remove(path.c_str());
}

TEST(CsvLogTest, NonFiniteValues) {
  const std::string path = TempPath("hector_csv_nan.csv");
  {
    CsvLog log;
    log.AddColumns({"a", "b", "c"});
    log.Open(path, 4);
    const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
    log.Append(values);
  }
  EXPECT_EQ(Lines(ReadFile(path))[1], "nan,inf,-inf");
  std::remove(path.c_str());
}

TEST(CsvLogTest, OpenFailureIsConfigError) {
  CsvLog log;
  log.AddColumn("t_s");
  try {
    log.Open("/nonexistent/dir/log.csv");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/log.csv");
    EXPECT_THAT(e.reason(), ::testing::HasSubstr("cannot create CSV log"));
  }
  EXPECT_FALSE(log.is_open());
}

TEST(CsvLogTest, BadColumnNamesAreBugs) {
  CsvLog log;
  log.AddColumn("a_m");
  EXPECT_THROW(log.AddColumn("a_m"), InvariantError);
  EXPECT_THROW(log.AddColumn("b,c"), InvariantError);
  EXPECT_THROW(log.AddColumn(""), InvariantError);
}

}  // namespace
}  // namespace hector::io
