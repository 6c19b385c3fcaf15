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

// a random OCP with every block filled, infinite bounds on some sides and nx[0] = 0
OcpQp RandomOcp(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  OcpDims d{3, {0, 2, 3, 2}, {2, 1, 2, 0}, {1, 2, 0, 1}};
  OcpQp ocp(d);
  auto fill = [&](Eigen::MatrixXd* m) {
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = normal(rng) * 1e-3;
  };
  auto fill_v = [&](Eigen::VectorXd* v, bool bound, double sign) {
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      (*v)(i) = bound && i % 2 == 0 ? sign * kInf : normal(rng);
    }
  };
  for (OcpStage& s : ocp.stages) {
    for (Eigen::MatrixXd* m : {&s.A, &s.B, &s.Q, &s.S, &s.R, &s.C, &s.D}) fill(m);
    for (Eigen::VectorXd* v : {&s.b, &s.q, &s.r}) fill_v(v, false, 0.0);
    for (Eigen::VectorXd* v : {&s.lbx, &s.lbu, &s.lg}) fill_v(v, true, -1.0);
    for (Eigen::VectorXd* v : {&s.ubx, &s.ubu, &s.ug}) fill_v(v, true, 1.0);
  }
  ocp.objective_constant = -12.5;
  return ocp;
}

void ExpectSameOcp(const OcpQp& a, const OcpQp& b) {
  ASSERT_EQ(a.dims, b.dims);
  EXPECT_EQ(a.objective_constant, b.objective_constant);
  for (int k = 0; k <= a.dims.N; ++k) {
    SCOPED_TRACE("stage " + std::to_string(k));
    const OcpStage &s = a.stages[k], &t = b.stages[k];
    EXPECT_EQ(s.A, t.A);
    EXPECT_EQ(s.B, t.B);
    EXPECT_EQ(s.b, t.b);
    EXPECT_EQ(s.Q, t.Q);
    EXPECT_EQ(s.S, t.S);
    EXPECT_EQ(s.R, t.R);
    EXPECT_EQ(s.q, t.q);
    EXPECT_EQ(s.r, t.r);
    EXPECT_EQ(s.lbx, t.lbx);
    EXPECT_EQ(s.ubx, t.ubx);
    EXPECT_EQ(s.lbu, t.lbu);
    EXPECT_EQ(s.ubu, t.ubu);
    EXPECT_EQ(s.C, t.C);
    EXPECT_EQ(s.D, t.D);
    EXPECT_EQ(s.lg, t.lg);
    EXPECT_EQ(s.ug, t.ug);
  }
}

TEST(OcpDumpTest, RoundTripIsExact) {
  const OcpQp ocp = RandomOcp(5);
  std::stringstream ss;
  WriteOcpDump(ocp, ss);
  ExpectSameOcp(ParseOcpDump(ss, "mem"), ocp);
}

// the documented layout (qp_dump.h, docs/qp_formats.md), on a one-step problem
TEST(OcpDumpTest, LayoutIsLabelledBlocksRowMajor) {
  OcpQp ocp(OcpDims{1, {0, 2}, {1, 0}, {1, 0}});
  ocp.stages[0].B << 1.0, 2.0;
  ocp.stages[0].b << 0.5, -0.5;
  ocp.stages[0].R << 3.0;
  ocp.stages[0].lbu << 0.0;
  ocp.stages[0].D << 4.0;
  ocp.stages[0].ug << 1.0;
  ocp.stages[1].Q << 1.0, 0.25, 0.25, 2.0;
  ocp.stages[1].q << -1.0, 1.0;
  std::stringstream ss;
  WriteOcpDump(ocp, ss);
  EXPECT_EQ(ss.str(),
            "ocp_qp 1\nnx 0 2\nnu 1 0\nng 1 0\nobjective_constant 0\n"
            "stage 0\nA\nB\n1\n2\nb\n0.5 -0.5\nQ\nS\nR\n3\nq\nr\n0\n"
            "lbx\nubx\nlbu\n0\nubu\n1e+20\nC\nD\n4\nlg\n-1e+20\nug\n1\n"
            "stage 1\nA\nB\nb\nQ\n1 0.25\n0.25 2\nS\nR\nq\n-1 1\nr\n"
            "lbx\n-1e+20 -1e+20\nubx\n1e+20 1e+20\nlbu\nubu\nC\nD\nlg\nug\n");
}

TEST(OcpDumpTest, BadFilesNameStageAndBlock) {
  std::stringstream good;
  WriteOcpDump(RandomOcp(6), good);
  const std::string text = good.str();
  auto error_of = [](const std::string& t) -> std::string {
    std::istringstream in(t);
    try {
      ParseOcpDump(in, "bad.txt");
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  // a block label replaced: the error names the expected label and the stage
  std::string wrong = text;
  wrong.replace(wrong.find("stage 2\nA"), 10, "stage 2\nX");
  EXPECT_NE(error_of(wrong).find("expected 'A' (A of stage 2)"), std::string::npos)
      << error_of(wrong);
  // a value that is not a number
  std::string nan_text = text;
  nan_text.replace(nan_text.find("objective_constant -12.5"), 24, "objective_constant abc");
  EXPECT_NE(error_of(nan_text).find("bad value of objective_constant"), std::string::npos);
  // cut short and with trailing data
  EXPECT_NE(error_of(text.substr(0, text.size() / 2)), "");
  EXPECT_NE(error_of(text + "1\n").find("trailing data"), std::string::npos);
  // not an OCP dump at all
  EXPECT_NE(error_of("3 2\n").find("expected 'ocp_qp'"), std::string::npos);
}

// an OCP dump is told from the content, read as itself by ReadAnyQpFile and as its dense form
// by ReadQpFile
TEST(OcpDumpTest, ReadByContent) {
  EXPECT_EQ(DetectQpFileFormat("ocp_qp 3\nnx 0 1 1 1\n"), QpFileFormat::kOcpDump);
  EXPECT_EQ(DetectQpFileFormat("ocp_qpx 3\n"), QpFileFormat::kUnknown);
  const fs::path dir = fs::temp_directory_path() / ("hector_ocp_dump_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const OcpQp ocp = RandomOcp(7);
  WriteOcpDumpFile(ocp, dir / "qp_3.txt");
  const QpFileContent content = ReadAnyQpFile(dir / "qp_3.txt");
  EXPECT_EQ(content.format, QpFileFormat::kOcpDump);
  EXPECT_EQ(content.name, "qp_3");
  ExpectSameOcp(content.ocp, ocp);
  const QpProblem dense = ReadQpFile(dir / "qp_3.txt");
  ExpectSame(dense, OcpToQp(ocp));
  EXPECT_EQ(dense.objective_constant, -12.5);
  fs::remove_all(dir);
}

TEST(QpDumpTest, HectorSamplesRead) {
  const fs::path dir = fs::path(HECTOR_QP_DATA_DIR) / "hector";
  ASSERT_TRUE(fs::exists(dir / "problems.tsv")) << "QP data folder missing: " << dir;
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
