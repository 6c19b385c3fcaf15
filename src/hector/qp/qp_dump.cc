#include "hector/qp/qp_dump.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <vector>

#include "hector/common/error.h"
#include "hector/qp/qps_reader.h"

namespace hector::qp {
namespace {

void WriteValue(double v, std::ostream& out) {
  char buf[32];
  const int len = std::snprintf(buf, sizeof(buf), "%.17g", v);
  out.write(buf, len);
}

void WriteRow(const double* begin, std::ptrdiff_t count, std::ptrdiff_t stride, bool bound,
              std::ostream& out) {
  for (std::ptrdiff_t k = 0; k < count; ++k) {
    if (k > 0) out.put(' ');
    double v = begin[k * stride];
    if (bound) v = std::clamp(v, -kInf, kInf);
    WriteValue(v, out);
  }
  out.put('\n');
}

void WriteMatrix(const Eigen::MatrixXd& M, std::ostream& out) {
  // row-major: row i is M(i, 0..cols-1), stride = rows in column-major storage
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    WriteRow(M.data() + i, M.cols(), M.rows(), false, out);
  }
}

void WriteVector(const Eigen::VectorXd& v, bool bound, std::ostream& out) {
  WriteRow(v.data(), v.size(), 1, bound, out);
}

// whitespace-separated tokens with their line numbers
class TokenReader {
 public:
  TokenReader(std::string text, const std::string& source)
      : text_(std::move(text)), source_(source) {}

  bool Next(std::string_view* token) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    *token = std::string_view(text_).substr(start, pos_ - start);
    token_line_ = line_;
    return true;
  }

  double Number(const std::string& what, bool bound) {
    std::string_view t;
    if (!Next(&t)) {
      throw ConfigError(source_, token_line_, "",
                        std::string("missing value of ") + what + " (file ends early)");
    }
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
      throw ConfigError(source_, line_, "", std::string("bad value of ") + what + " '" +
                                                std::string(t) + "'");
    }
    if (std::isnan(v) || (!bound && std::isinf(v))) {
      throw ConfigError(source_, line_, "", std::string("non-finite value of ") + what);
    }
    return bound ? std::clamp(v, -kInf, kInf) : v;
  }

  // a non-negative integer; hint is appended to the error
  int Size(const std::string& what, std::string_view hint = "") {
    std::string_view t;
    if (!Next(&t)) throw ConfigError(source_, token_line_, "", std::string("missing ") + what);
    int v = -1;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || v < 0) {
      throw ConfigError(source_, line_, "", std::string("bad ") + what + " '" + std::string(t) +
                                                "'" + std::string(hint));
    }
    return v;
  }

  // the next token must be `label` (an OCP dump block label); what names it in the error
  void Expect(std::string_view label, const std::string& what) {
    std::string_view t;
    if (!Next(&t)) {
      throw ConfigError(source_, token_line_, "",
                        "missing " + what + " (file ends early; expected '" + std::string(label) +
                            "')");
    }
    if (t != label) {
      throw ConfigError(source_, token_line_, "",
                        "expected '" + std::string(label) + "' (" + what + "), got '" +
                            std::string(t) + "'");
    }
  }

  int line() const { return line_; }

 private:
  std::string text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;        // line of the read position
  int token_line_ = 1;  // line of the last token read
};

void ReadMatrix(TokenReader* r, Eigen::MatrixXd* M, const std::string& what) {
  for (Eigen::Index i = 0; i < M->rows(); ++i) {
    for (Eigen::Index j = 0; j < M->cols(); ++j) (*M)(i, j) = r->Number(what, false);
  }
}

void ReadVector(TokenReader* r, Eigen::VectorXd* v, const std::string& what, bool bound) {
  for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = r->Number(what, bound);
}

std::string ReadAll(std::istream& in) {
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// one labelled OCP block: the label on its own line, then the matrix rows (or the vector)
void WriteBlock(std::string_view label, const Eigen::MatrixXd& M, std::ostream& out) {
  out << label << '\n';
  if (M.size() > 0) WriteMatrix(M, out);
}

void WriteBlock(std::string_view label, const Eigen::VectorXd& v, bool bound, std::ostream& out) {
  out << label << '\n';
  if (v.size() > 0) WriteVector(v, bound, out);
}

void WriteSizes(std::string_view label, const std::vector<int>& sizes, std::ostream& out) {
  out << label;
  for (const int s : sizes) out << ' ' << s;
  out << '\n';
}

}  // namespace

void WriteDump(const QpProblem& p, std::ostream& out) {
  const QpDims d = p.dims();
  out << d.n << ' ' << d.m << '\n';
  WriteMatrix(p.H, out);
  WriteVector(p.g, false, out);
  WriteMatrix(p.A, out);
  WriteVector(p.lb, true, out);
  WriteVector(p.ub, true, out);
  WriteVector(p.lbA, true, out);
  WriteVector(p.ubA, true, out);
}

void WriteDumpFile(const QpProblem& p, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError(path.string(), 0, "", "cannot open QP dump file for writing");
  WriteDump(p, out);
  out.flush();
  if (!out) throw ConfigError(path.string(), 0, "", "error writing QP dump file");
}

QpProblem ParseDump(std::istream& in, const std::string& source) {
  TokenReader r(ReadAll(in), source);
  const int n = r.Size("n", " (first line must be 'n m')");
  const int m = r.Size("m", " (first line must be 'n m')");
  if (r.line() != 1) throw ConfigError(source, r.line(), "", "first line must be 'n m'");
  QpProblem p(QpDims{n, m});
  ReadMatrix(&r, &p.H, "H");
  ReadVector(&r, &p.g, "g", false);
  ReadMatrix(&r, &p.A, "A");
  ReadVector(&r, &p.lb, "lb", true);
  ReadVector(&r, &p.ub, "ub", true);
  ReadVector(&r, &p.lbA, "lbA", true);
  ReadVector(&r, &p.ubA, "ubA", true);
  std::string_view extra;
  if (r.Next(&extra)) {
    throw ConfigError(source, r.line(), "",
                      "trailing data '" + std::string(extra) + "' after ubA (wrong n or m?)");
  }
  return p;
}

QpProblem ReadDumpFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open QP dump file");
  return ParseDump(in, path.string());
}

void WriteOcpDump(const OcpQp& ocp, std::ostream& out) {
  const OcpDims& d = ocp.dims;
  out << "ocp_qp " << d.N << '\n';
  WriteSizes("nx", d.nx, out);
  WriteSizes("nu", d.nu, out);
  WriteSizes("ng", d.ng, out);
  out << "objective_constant ";
  WriteValue(ocp.objective_constant, out);
  out << '\n';
  for (int k = 0; k <= d.N; ++k) {
    const OcpStage& s = ocp.stages[k];
    out << "stage " << k << '\n';
    WriteBlock("A", s.A, out);
    WriteBlock("B", s.B, out);
    WriteBlock("b", s.b, false, out);
    WriteBlock("Q", s.Q, out);
    WriteBlock("S", s.S, out);
    WriteBlock("R", s.R, out);
    WriteBlock("q", s.q, false, out);
    WriteBlock("r", s.r, false, out);
    WriteBlock("lbx", s.lbx, true, out);
    WriteBlock("ubx", s.ubx, true, out);
    WriteBlock("lbu", s.lbu, true, out);
    WriteBlock("ubu", s.ubu, true, out);
    WriteBlock("C", s.C, out);
    WriteBlock("D", s.D, out);
    WriteBlock("lg", s.lg, true, out);
    WriteBlock("ug", s.ug, true, out);
  }
}

void WriteOcpDumpFile(const OcpQp& ocp, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError(path.string(), 0, "", "cannot open OCP dump file for writing");
  WriteOcpDump(ocp, out);
  out.flush();
  if (!out) throw ConfigError(path.string(), 0, "", "error writing OCP dump file");
}

OcpQp ParseOcpDump(std::istream& in, const std::string& source) {
  TokenReader r(ReadAll(in), source);
  r.Expect("ocp_qp", "format name on the first line");
  OcpDims d;
  d.N = r.Size("N");
  auto sizes = [&](std::string_view label, std::vector<int>* v) {
    r.Expect(label, std::string(label) + " sizes");
    v->resize(static_cast<std::size_t>(d.N) + 1);
    for (int& s : *v) s = r.Size(std::string(label));
  };
  sizes("nx", &d.nx);
  sizes("nu", &d.nu);
  sizes("ng", &d.ng);
  OcpQp ocp(d);
  r.Expect("objective_constant", "objective constant");
  ocp.objective_constant = r.Number("objective_constant", false);
  for (int k = 0; k <= d.N; ++k) {
    OcpStage& s = ocp.stages[k];
    const std::string stage = "stage " + std::to_string(k);
    r.Expect("stage", stage);
    if (r.Size("stage index") != k) {
      throw ConfigError(source, r.line(), "", "expected '" + stage + "'");
    }
    auto matrix = [&](std::string_view label, Eigen::MatrixXd* M) {
      const std::string what = std::string(label) + " of " + stage;
      r.Expect(label, what);
      ReadMatrix(&r, M, what);
    };
    auto vector = [&](std::string_view label, Eigen::VectorXd* v, bool bound) {
      const std::string what = std::string(label) + " of " + stage;
      r.Expect(label, what);
      ReadVector(&r, v, what, bound);
    };
    matrix("A", &s.A);
    matrix("B", &s.B);
    vector("b", &s.b, false);
    matrix("Q", &s.Q);
    matrix("S", &s.S);
    matrix("R", &s.R);
    vector("q", &s.q, false);
    vector("r", &s.r, false);
    vector("lbx", &s.lbx, true);
    vector("ubx", &s.ubx, true);
    vector("lbu", &s.lbu, true);
    vector("ubu", &s.ubu, true);
    matrix("C", &s.C);
    matrix("D", &s.D);
    vector("lg", &s.lg, true);
    vector("ug", &s.ug, true);
  }
  std::string_view extra;
  if (r.Next(&extra)) {
    throw ConfigError(source, r.line(), "",
                      "trailing data '" + std::string(extra) + "' after stage " +
                          std::to_string(d.N) + " (wrong sizes?)");
  }
  return ocp;
}

QpFileFormat DetectQpFileFormat(std::string_view head) {
  std::size_t pos = 0;
  // skip blank lines and QPS '*' comment lines
  while (pos < head.size()) {
    const std::size_t end = std::min(head.find('\n', pos), head.size());
    std::string_view line = head.substr(pos, end - pos);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '*') {
      pos = end + 1;
      continue;
    }
    line = line.substr(first);
    if (line.starts_with("NAME") || line.starts_with("ROWS")) return QpFileFormat::kQps;
    if (line.starts_with("ocp_qp ") || line.starts_with("ocp_qp\t")) return QpFileFormat::kOcpDump;
    // dump: exactly two non-negative integers on the first line
    std::istringstream is{std::string(line)};
    long long n = -1, m = -1;
    std::string rest;
    for (char c : line) {
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == ' ' || c == '\t' || c == '\r')) {
        return QpFileFormat::kUnknown;
      }
    }
    if ((is >> n >> m) && !(is >> rest) && n >= 0 && m >= 0) return QpFileFormat::kDump;
    return QpFileFormat::kUnknown;
  }
  return QpFileFormat::kUnknown;
}

QpFileContent ReadAnyQpFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open QP file");
  // sniff the first 4 KiB
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  QpFileContent content;
  content.name = path.stem().string();
  content.format = DetectQpFileFormat(head);
  switch (content.format) {
    case QpFileFormat::kDump: content.dense = ParseDump(in, path.string()); return content;
    case QpFileFormat::kQps: content.dense = ParseQps(in, path.string()); return content;
    case QpFileFormat::kOcpDump:
      content.ocp = ParseOcpDump(in, path.string());
      content.dense = OcpToQp(content.ocp);
      return content;
    case QpFileFormat::kUnknown: break;
  }
  throw ConfigError(path.string(), 1, "",
                    "unknown QP file format (expected a QPS file, a dump starting with 'n m' or "
                    "an OCP dump starting with 'ocp_qp N')");
}

QpProblem ReadQpFile(const std::filesystem::path& path, std::string* name) {
  QpFileContent content = ReadAnyQpFile(path);
  if (name) *name = content.name;
  return std::move(content.dense);
}

}  // namespace hector::qp
