#include "hector/qp/qp_dump.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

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

  double Number(const char* what, bool bound) {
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

  int Size(const char* what) {
    std::string_view t;
    if (!Next(&t)) throw ConfigError(source_, token_line_, "", std::string("missing ") + what);
    int v = -1;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || v < 0) {
      throw ConfigError(source_, line_, "", std::string("bad ") + what + " '" + std::string(t) +
                                                "' (first line must be 'n m')");
    }
    return v;
  }

  int line() const { return line_; }

 private:
  std::string text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;        // line of the read position
  int token_line_ = 1;  // line of the last token read
};

void ReadMatrix(TokenReader* r, Eigen::MatrixXd* M, const char* what) {
  for (Eigen::Index i = 0; i < M->rows(); ++i) {
    for (Eigen::Index j = 0; j < M->cols(); ++j) (*M)(i, j) = r->Number(what, false);
  }
}

void ReadVector(TokenReader* r, Eigen::VectorXd* v, const char* what, bool bound) {
  for (Eigen::Index i = 0; i < v->size(); ++i) (*v)(i) = r->Number(what, bound);
}

std::string ReadAll(std::istream& in) {
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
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
  const int n = r.Size("n");
  const int m = r.Size("m");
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

QpProblem ReadQpFile(const std::filesystem::path& path, std::string* name) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open QP file");
  // sniff the first 4 KiB
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  if (name) *name = path.stem().string();
  switch (DetectQpFileFormat(head)) {
    case QpFileFormat::kDump: return ParseDump(in, path.string());
    case QpFileFormat::kQps: return ParseQps(in, path.string());
    case QpFileFormat::kUnknown: break;
  }
  throw ConfigError(path.string(), 1, "",
                    "unknown QP file format (expected a QPS file or a dump starting with 'n m')");
}

}  // namespace hector::qp
