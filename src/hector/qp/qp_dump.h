// QP dump formats, to compare solvers outside the project, and reading any QP file by its
// content (docs/qp_formats.md describes both formats with examples).
//
// Dense dump (SPEC section 6): a text file, first line `n m`, then H (n*n, row-major), g (n),
// A (m*n, row-major), lb (n), ub (n), lbA (m), ubA (m), whitespace separated, printed with
// %.17g, with +-1e20 for infinite bounds. The format has no objective constant (it is read as
// 0).
//
// OCP dump (the stage-wise QP of ocp_qp.h, as HPIPM's OCP QP): a text file of labelled blocks,
// whitespace separated, numbers printed with %.17g and +-1e20 for infinite bounds:
//   ocp_qp N
//   nx  nx_0 ... nx_N
//   nu  nu_0 ... nu_N
//   ng  ng_0 ... ng_N
//   objective_constant c0
// then for k = 0..N the line `stage k` and the blocks (a label, then its values; matrices
// row-major, one row per line; A, B, b are empty at k = N):
//   A (nx[k+1] x nx[k])  B (nx[k+1] x nu[k])  b (nx[k+1])
//   Q (nx x nx)  S (nu x nx)  R (nu x nu)  q (nx)  r (nu)
//   lbx (nx)  ubx (nx)  lbu (nu)  ubu (nu)
//   C (ng x nx)  D (ng x nu)  lg (ng)  ug (ng)
// in that order, for the problem
//   min sum_k 1/2 [x; u]' [Q S'; S R] [x; u] + q'x + r'u + c0
//   s.t. x_{k+1} = A x_k + B u_k + b_k,  lbx <= x_k <= ubx,  lbu <= u_k <= ubu,
//        lg <= C x_k + D u_k <= ug.
// The first line tells it from the dense dump (two integers) and from QPS (NAME / ROWS).
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

#include "hector/qp/ocp_qp.h"
#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Writes p in the dump format (%.17g; bounds beyond +-1e20 are written as +-1e20).
void WriteDump(const QpProblem& p, std::ostream& out);
/// Writes p to `path`; throws hector::ConfigError if the file cannot be written.
void WriteDumpFile(const QpProblem& p, const std::filesystem::path& path);

/// Parses the dump format; values at or beyond +-1e20 become +-kInf. `source` names the input in
/// errors. Throws hector::ConfigError("<source>:<line>: ...") on a bad size line, a missing or
/// non-numeric value, or trailing data.
QpProblem ParseDump(std::istream& in, const std::string& source);
/// Reads a dump file; throws hector::ConfigError if it cannot be opened or parsed.
QpProblem ReadDumpFile(const std::filesystem::path& path);

/// Writes ocp in the OCP dump format (file comment).
void WriteOcpDump(const OcpQp& ocp, std::ostream& out);
/// Writes ocp to `path`; throws hector::ConfigError if the file cannot be written.
void WriteOcpDumpFile(const OcpQp& ocp, const std::filesystem::path& path);

/// Parses the OCP dump format; values at or beyond +-1e20 become +-kInf. Throws
/// hector::ConfigError("<source>:<line>: ...") naming the stage and block of a missing, bad or
/// misplaced value, or trailing data.
OcpQp ParseOcpDump(std::istream& in, const std::string& source);

/// File formats `hector qp solve` accepts.
enum class QpFileFormat { kUnknown, kDump, kQps, kOcpDump };

/// Tells the format from the first bytes of a file (never from the extension): a first line of
/// two non-negative integers is a dense dump; `ocp_qp N` an OCP dump; a first record NAME, ROWS
/// (or '*' comments before it) is QPS; anything else is kUnknown.
QpFileFormat DetectQpFileFormat(std::string_view head);

/// A QP file's content: a dense QP (dense dump or QPS) or a stage-wise OCP QP (OCP dump).
struct QpFileContent {
  QpFileFormat format = QpFileFormat::kUnknown;
  std::string name;  // the file's stem
  QpProblem dense;   // kDump, kQps: the problem; kOcpDump: the OCP's dense form (OcpToQp)
  OcpQp ocp;         // kOcpDump only
};

/// Reads a QP file of any format, detected from its content. Throws hector::ConfigError for
/// unreadable or unrecognized files.
QpFileContent ReadAnyQpFile(const std::filesystem::path& path);

/// Reads a QP file of any format as a dense QP (an OCP dump as its dense form, ocp_qp.h). If
/// `name` is non-null it receives the file's stem. Throws hector::ConfigError for unreadable or
/// unrecognized files.
QpProblem ReadQpFile(const std::filesystem::path& path, std::string* name = nullptr);

}  // namespace hector::qp
