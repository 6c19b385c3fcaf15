#include "hector/qp/qps_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "hector/common/error.h"

#include "qp/solver_test_util.h"

namespace hector::qp {
namespace {

QpProblem Parse(const std::string& text, std::string* name = nullptr) {
  std::istringstream in(text);
  return ParseQps(in, "test.qps", name);
}

// expects a ConfigError whose message starts with "test.qps:<line>:" and contains `what`
void ExpectError(const std::string& text, int line, const std::string& what) {
  try {
    Parse(text);
    FAIL() << "expected ConfigError containing '" << what << "'";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "test.qps");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

// HS51 as in the Maros-Meszaros set: c0 = 6, lower-triangle QUADOBJ, all variables free
constexpr char kHs51[] = R"(NAME          HS51
ROWS
  N OBJ.FUNC
  E R------1
  E R------2
  E R------3
COLUMNS
    C------1  R------1  0.100000e+01
    C------2  OBJ.FUNC  -.400000e+01   R------1  0.300000e+01
    C------2  R------3  0.100000e+01
    C------3  OBJ.FUNC  -.400000e+01   R------2  0.100000e+01
    C------4  OBJ.FUNC  -.200000e+01   R------2  0.100000e+01
    C------5  OBJ.FUNC  -.200000e+01   R------2  -.200000e+01
    C------5  R------3  -.100000e+01
RHS
    RHS       OBJ.FUNC  -.600000e+01
    RHS       R------1  0.400000e+01
RANGES
BOUNDS
 FR BOUNDS    C------1
 FR BOUNDS    C------2
 FR BOUNDS    C------3
 FR BOUNDS    C------4
 FR BOUNDS    C------5
QUADOBJ
    C------1  C------1  0.200000e+01
    C------1  C------2  -.200000e+01
    C------2  C------2  0.400000e+01
    C------2  C------3  0.200000e+01
    C------3  C------3  0.200000e+01
    C------4  C------4  0.200000e+01
    C------5  C------5  0.200000e+01
ENDATA
)";

TEST(QpsReaderTest, Hs51) {
  std::string name;
  const QpProblem p = Parse(kHs51, &name);
  EXPECT_EQ(name, "HS51");
  ASSERT_EQ(p.dims(), (QpDims{5, 3}));
  EXPECT_DOUBLE_EQ(p.objective_constant, 6.0);
  // mirrored once, diagonal not doubled
  EXPECT_DOUBLE_EQ(p.H(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(p.H(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(p.H(1, 0), -2.0);
  EXPECT_DOUBLE_EQ(p.H(1, 1), 4.0);
  EXPECT_DOUBLE_EQ(p.H(2, 1), 2.0);
  EXPECT_DOUBLE_EQ(p.H(0, 2), 0.0);
  EXPECT_EQ(p.g, (Eigen::VectorXd(5) << 0, -4, -4, -2, -2).finished());
  Eigen::MatrixXd A(3, 5);
  A << 1, 3, 0, 0, 0, 0, 0, 1, 1, -2, 0, 1, 0, 0, -1;
  EXPECT_EQ(p.A, A);
  EXPECT_EQ(p.lbA, (Eigen::VectorXd(3) << 4, 0, 0).finished());
  EXPECT_EQ(p.ubA, p.lbA);
  EXPECT_TRUE((p.lb.array() == -kInf).all());
  EXPECT_TRUE((p.ub.array() == kInf).all());
  // the known optimum x = 1 has f = 0 (ref 8.88e-16)
  EXPECT_NEAR(Objective(p, Eigen::VectorXd::Ones(5)), 0.0, 1e-14);
}

TEST(QpsReaderTest, UpperTriangleQuadobjGivesTheSameHessian) {
  std::string upper = kHs51;
  const std::string from = "    C------1  C------2  -.200000e+01";
  upper.replace(upper.find(from), from.size(), "    C------2  C------1  -.200000e+01");
  const std::string from2 = "    C------2  C------3  0.200000e+01";
  upper.replace(upper.find(from2), from2.size(), "    C------3  C------2  0.200000e+01");
  EXPECT_EQ(Parse(upper).H, Parse(kHs51).H);
}

TEST(QpsReaderTest, RangesPerRowType) {
  const QpProblem p = Parse(R"(NAME RANGES
ROWS
 N obj
 E e_pos
 E e_neg
 E e_zero
 L l_row
 G g_row
 L l_norange
COLUMNS
 x obj 1 e_pos 1
 x e_neg 1 e_zero 1
 x l_row 1 g_row 1
 x l_norange 1
RHS
 rhs e_pos 2 e_neg 2
 rhs e_zero 2 l_row 2
 rhs g_row 2 l_norange 2
RANGES
 rng e_pos 3 e_neg -3
 rng e_zero 0 l_row -3
 rng g_row -3
ENDATA
)");
  ASSERT_EQ(p.dims(), (QpDims{1, 6}));
  EXPECT_EQ(p.lbA, (Eigen::VectorXd(6) << 2, -1, 2, -1, 2, -kInf).finished());
  EXPECT_EQ(p.ubA, (Eigen::VectorXd(6) << 5, 2, 2, 2, 5, 2).finished());
}

TEST(QpsReaderTest, BoundTypes) {
  const QpProblem p = Parse(R"(NAME BOUNDS
ROWS
 N obj
 L r
COLUMNS
 x0 r 1
 x1 r 1
 x2 r 1
 x3 r 1
 x4 r 1
 x5 r 1
 x6 r 1
 x7 r 1
 x8 r 1
 x9 r 1
 x10 r 1
RHS
 rhs r 1
BOUNDS
 FR bnd x1
 MI bnd x2
 UP bnd x3 -2
 LO bnd x4 -1
 UP bnd x4 -0.5
 UP bnd x5 0
 LO bnd x6 3
 FX bnd x7 1.5
 BV bnd x8
 MI bnd x9
 PL bnd x9
 UP bnd x10 4
ENDATA
)");
  ASSERT_EQ(p.dims(), (QpDims{11, 1}));
  const Eigen::VectorXd lb =
      (Eigen::VectorXd(11) << 0, -kInf, -kInf, -kInf, -1, 0, 3, 1.5, 0, -kInf, 0).finished();
  const Eigen::VectorXd ub =
      (Eigen::VectorXd(11) << kInf, kInf, kInf, -2, -0.5, 0, kInf, 1.5, 1, kInf, 4).finished();
  EXPECT_EQ(p.lb, lb);
  EXPECT_EQ(p.ub, ub);
  EXPECT_EQ(p.lbA(0), -kInf);
  EXPECT_EQ(p.ubA(0), 1.0);
}

TEST(QpsReaderTest, FreeFormatWithoutSetNamesAndMaximize) {
  const QpProblem p = Parse(R"(NAME
OBJSENSE
    MAX
ROWS
 N obj
 N free_row
 G c
COLUMNS
 x obj 2 c 1
 x free_row 5
 y obj +1.5e+00 c 1
RHS
 obj 3 c 1
BOUNDS
 UP x 1
QUADOBJ
 x x -1
ENDATA
)");
  ASSERT_EQ(p.dims(), (QpDims{2, 1}));  // the second N row is dropped
  // maximize 2x + 1.5y - 1/2 x^2 - 3 becomes minimize its negative
  EXPECT_EQ(p.g, (Eigen::VectorXd(2) << -2, -1.5).finished());
  EXPECT_DOUBLE_EQ(p.H(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(p.objective_constant, 3.0);
  EXPECT_EQ(p.lbA(0), 1.0);
  EXPECT_EQ(p.ub(0), 1.0);
}

// a line in fixed-column MPS: fields at columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61
std::string Fixed(const std::vector<std::string>& fields) {
  static const int kStart[] = {2, 5, 15, 25, 40, 50};
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    line.resize(static_cast<std::size_t>(kStart[k] - 1), ' ');
    line += fields[k];
  }
  return line + "\n";
}

TEST(QpsReaderTest, FixedColumnsWithBlanksInNames) {
  const std::string text = "NAME          FIXED\nROWS\n" + Fixed({"N", "COST"}) +
                           Fixed({"L", "LIM 1"}) + Fixed({"E", "BAL 2"}) + "COLUMNS\n" +
                           Fixed({"", "X 1", "COST", "1.0", "LIM 1", "2.0"}) +
                           Fixed({"", "X 1", "BAL 2", "1.0"}) +
                           Fixed({"", "Y 2", "LIM 1", "1.0", "BAL 2", "-1.0"}) + "RHS\n" +
                           Fixed({"", "RHS 1", "LIM 1", "4.0", "BAL 2", "0.5"}) + "BOUNDS\n" +
                           Fixed({"UP", "BND 1", "X 1", "3.0"}) + "QUADOBJ\n" +
                           Fixed({"", "X 1", "Y 2", "0.5"}) + Fixed({"", "Y 2", "Y 2", "2.0"}) +
                           "ENDATA\n";
  const QpProblem p = Parse(text);
  ASSERT_EQ(p.dims(), (QpDims{2, 2}));
  Eigen::MatrixXd A(2, 2);
  A << 2, 1, 1, -1;
  EXPECT_EQ(p.A, A);
  EXPECT_EQ(p.g, (Eigen::VectorXd(2) << 1, 0).finished());
  EXPECT_EQ(p.ubA, (Eigen::VectorXd(2) << 4, 0.5).finished());
  EXPECT_EQ(p.lbA, (Eigen::VectorXd(2) << -kInf, 0.5).finished());
  EXPECT_EQ(p.ub(0), 3.0);
  EXPECT_DOUBLE_EQ(p.H(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(p.H(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(p.H(1, 1), 2.0);
}

TEST(QpsReaderTest, ErrorsNameFileLineAndProblem) {
  const std::string head = "NAME T\nROWS\n N obj\n L r\nCOLUMNS\n";
  ExpectError(head + " x nope 1\nENDATA\n", 6, "unknown row 'nope'");
  ExpectError(head + " x r abc\nENDATA\n", 6, "bad coefficient 'abc'");
  ExpectError(head + " x r 1\nFOO\nENDATA\n", 7, "unknown section 'FOO'");
  ExpectError(head + " x r 1\n", 6, "missing ENDATA");
  ExpectError(head + " x r 1\nBOUNDS\n XX bnd x 1\nENDATA\n", 8, "unsupported bound type 'XX'");
  ExpectError(head + " x r 1\nBOUNDS\n UP bnd y 1\nENDATA\n", 8, "unknown column 'y'");
  ExpectError(head + " x r 1\nRANGES\n rng obj 1\nENDATA\n", 8, "RANGES entry on the objective");
  ExpectError(head + " x r 1\nQUADOBJ\n x z 1\nENDATA\n", 8, "unknown column 'z'");
  ExpectError("NAME T\nROWS\n N obj\n Q r\nENDATA\n", 4, "unknown row type 'Q'");
  ExpectError("NAME T\nROWS\n N obj\n L r\n L r\nENDATA\n", 5, "duplicate row 'r'");
  ExpectError("NAME T\n x\nENDATA\n", 2, "outside of a section");
}

TEST(QpsReaderTest, MissingFileIsConfigError) {
  EXPECT_THROW(ReadQpsFile("/nonexistent/file.qps"), ConfigError);
}

// every file of data/qp/maros and data/qp/mpc against the sizes, nonzeros and c0 in its
// problems.tsv
using test::ReadTable;

int CountNonzeros(const Eigen::MatrixXd& M) { return static_cast<int>((M.array() != 0).count()); }

TEST(QpsReaderTest, MarosFilesMatchTheirTable) {
  const std::filesystem::path dir = std::filesystem::path(HECTOR_QP_DATA_DIR) / "maros";
  ASSERT_TRUE(std::filesystem::exists(dir / "problems.tsv"))
      << "QP data folder missing: " << dir.string();
  const auto table = ReadTable(dir / "problems.tsv");
  EXPECT_EQ(table.size(), 56u);
  for (auto row : table) {
    SCOPED_TRACE(row["name"]);
    const QpProblem p = ReadQpsFile(dir / "qps" / (row["name"] + ".QPS"));
    EXPECT_EQ(p.dims().n, std::stoi(row["n"]));
    EXPECT_EQ(p.dims().m, std::stoi(row["m"]));
    EXPECT_EQ(CountNonzeros(p.A), std::stoi(row["nnz_A"]));
    const Eigen::MatrixXd lower = p.H.triangularView<Eigen::Lower>();
    EXPECT_EQ(CountNonzeros(lower), std::stoi(row["nnz_Q_lower"]));
    EXPECT_EQ(p.H, p.H.transpose());
    EXPECT_NEAR(p.objective_constant, std::stod(row["c0"]), 1e-9);
    const int eq = static_cast<int>((p.lbA.array() == p.ubA.array()).count());
    EXPECT_EQ(eq, std::stoi(row["n_eq_rows"]));
    EXPECT_TRUE((p.lb.array() <= p.ub.array()).all());
  }
}

TEST(QpsReaderTest, MpcFilesMatchTheirTable) {
  const std::filesystem::path dir = std::filesystem::path(HECTOR_QP_DATA_DIR) / "mpc";
  ASSERT_TRUE(std::filesystem::exists(dir / "problems.tsv"))
      << "QP data folder missing: " << dir.string();
  const auto table = ReadTable(dir / "problems.tsv");
  EXPECT_EQ(table.size(), 41u);
  for (auto row : table) {
    SCOPED_TRACE(row["name"]);
    const QpProblem p = ReadQpsFile(dir / "qps" / (row["name"] + ".QPS"));
    EXPECT_EQ(p.dims().n, std::stoi(row["n"]));
    EXPECT_EQ(p.dims().m, std::stoi(row["m_eq"]) + std::stoi(row["m_ineq"]));
    const Eigen::MatrixXd lower = p.H.triangularView<Eigen::Lower>();
    EXPECT_EQ(CountNonzeros(lower), std::stoi(row["nnz_P_lower"]));
  }
}

}  // namespace
}  // namespace hector::qp
