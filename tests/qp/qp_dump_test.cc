#include "hector/qp/qp_dump.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>

#include "hector/common/error.h"

namespace hector::qp {
namespace {

namespace fs = std::filesystem;

QpProblem RandomProblem(int n, int m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  QpProblem p(QpDims{n, m});
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) p.H(i, j) = normal(rng) / 3.0;
    p.g(i) = normal(rng) * 1e-7;
    p.lb(i) = i % 3 == 0 ? -kInf : -std::abs(normal(rng));
    p.ub(i) = i % 4 == 0 ? kInf : std::abs(normal(rng)) * 1e5;
  }
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j) p.A(r, j) = normal(rng);
    p.lbA(r) = r % 2 == 0 ? -kInf : normal(rng);
    p.ubA(r) = r % 5 == 0 ? p.lbA(r) : kInf;
  }
  return p;
}

void ExpectSame(const QpProblem& a, const QpProblem& b) {
  EXPECT_EQ(a.H, b.H);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.lb, b.lb);
  EXPECT_EQ(a.ub, b.ub);
  EXPECT_EQ(a.lbA, b.lbA);
  EXPECT_EQ(a.ubA, b.ubA);
}

TEST(QpDumpTest, RoundTripIsExact) {
  const QpProblem p = RandomProblem(7, 5, 3);
  std::stringstream ss;
  WriteDump(p, ss);
  ExpectSame(ParseDump(ss, "mem"), p);
}

TEST(QpDumpTest, LayoutIsRowMajorWithInfiniteBoundsAs1e20) {
  QpProblem p(QpDims{2, 1});
  p.H << 1, 2, 3, 4;  // not symmetric, to see the order
  p.g << 0.1, -5;
  p.A << 7, 8;
  p.lb << -kInf, 0;
  p.ub << 1e30, 2;  // beyond 1e20: written as 1e20
  p.lbA << -1;
  std::stringstream ss;
  WriteDump(p, ss);
  EXPECT_EQ(ss.str(),
            "2 1\n1 2\n3 4\n0.10000000000000001 -5\n7 8\n-1e+20 0\n1e+20 2\n-1\n1e+20\n");
}

TEST(QpDumpTest, ReadsAnyWhitespaceAndClampsInfiniteBounds) {
  std::istringstream in("1 1\n 2.0\t-1\n\n3 -1e30 inf 0 1e21");
  const QpProblem p = ParseDump(in, "mem");
  EXPECT_EQ(p.H(0, 0), 2.0);
  EXPECT_EQ(p.g(0), -1.0);
  EXPECT_EQ(p.A(0, 0), 3.0);
  EXPECT_EQ(p.lb(0), -kInf);
  EXPECT_EQ(p.ub(0), kInf);
  EXPECT_EQ(p.lbA(0), 0.0);
  EXPECT_EQ(p.ubA(0), kInf);
}

void ExpectError(const std::string& text, int line, const std::string& what) {
  std::istringstream in(text);
  try {
    ParseDump(in, "dump.txt");
    FAIL() << "expected ConfigError containing '" << what << "'";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "dump.txt");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(QpDumpTest, BadFilesAreConfigErrors) {
  ExpectError("", 1, "missing n");
  ExpectError("x 1\n", 1, "bad n 'x'");
  ExpectError("1 -1\n", 1, "bad m '-1'");
  ExpectError("1\n1\n", 2, "first line must be 'n m'");
  ExpectError("1 0\n2\n3\n0\n", 4, "missing value of ub");
  ExpectError("1 0\n2\n3\n0 1 5\n", 4, "trailing data '5'");
  ExpectError("1 0\nabc\n", 2, "bad value of H 'abc'");
  ExpectError("1 0\n2\nnan\n0 1\n", 3, "non-finite value of g");
  ExpectError("1 0\ninf\n", 2, "non-finite value of H");
}

TEST(QpDumpTest, FormatIsToldFromTheContent) {
  EXPECT_EQ(DetectQpFileFormat("100 200\n0.5 1"), QpFileFormat::kDump);
  EXPECT_EQ(DetectQpFileFormat("\n  3 0\r\n"), QpFileFormat::kDump);
  EXPECT_EQ(DetectQpFileFormat("NAME          HS51\nROWS\n"), QpFileFormat::kQps);
  EXPECT_EQ(DetectQpFileFormat("* comment\n*\nNAME x\n"), QpFileFormat::kQps);
  EXPECT_EQ(DetectQpFileFormat("ROWS\n N obj\n"), QpFileFormat::kQps);
  EXPECT_EQ(DetectQpFileFormat("3 4 5\n"), QpFileFormat::kUnknown);
  EXPECT_EQ(DetectQpFileFormat("1.5 2\n"), QpFileFormat::kUnknown);
  EXPECT_EQ(DetectQpFileFormat("hello"), QpFileFormat::kUnknown);
  EXPECT_EQ(DetectQpFileFormat(""), QpFileFormat::kUnknown);
}

TEST(QpDumpTest, ReadQpFileDispatchesOnContentNotExtension) {
  const fs::path dir =
      fs::temp_directory_path() / ("hector_qp_dump_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const QpProblem p = RandomProblem(3, 2, 9);
  WriteDumpFile(p, dir / "looks_like.qps");
  std::string name;
  ExpectSame(ReadQpFile(dir / "looks_like.qps", &name), p);
  EXPECT_EQ(name, "looks_like");
  {
    std::ofstream out(dir / "qp_17.txt");
    out << "NAME T\nROWS\n N obj\n G r\nCOLUMNS\n x obj 1 r 1\nRHS\n rhs obj -2 r 1\nENDATA\n";
  }
  const QpProblem q = ReadQpFile(dir / "qp_17.txt");
  EXPECT_EQ(q.dims(), (QpDims{1, 1}));
  EXPECT_EQ(q.objective_constant, 2.0);
  {
    std::ofstream out(dir / "junk.txt");
    out << "this is not a QP\n";
  }
  EXPECT_THROW(ReadQpFile(dir / "junk.txt"), ConfigError);
  EXPECT_THROW(ReadQpFile(dir / "missing.txt"), ConfigError);
  fs::remove_all(dir);
}

TEST(QpDumpTest, HectorSamplesRead) {
  const fs::path dir = fs::path(HECTOR_QP_DATA_DIR) / "hector";
  if (!fs::exists(dir / "problems.tsv")) GTEST_SKIP() << "QP data folder missing: " << dir;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".txt") continue;
    const QpProblem p = ReadQpFile(entry.path());
    SCOPED_TRACE(entry.path().string());
    EXPECT_GT(p.dims().n, 0);
    // symmetric up to the generator's round-off
    EXPECT_LE((p.H - p.H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * p.H.cwiseAbs().maxCoeff());
    EXPECT_TRUE((p.lb.array() <= p.ub.array()).all());
    // write and read back unchanged
    std::stringstream ss;
    WriteDump(p, ss);
    ExpectSame(ParseDump(ss, "mem"), p);
    ++files;
  }
  EXPECT_EQ(files, 24);
}

}  // namespace
}  // namespace hector::qp
