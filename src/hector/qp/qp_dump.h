// QP dump format (SPEC section 6), to compare solvers outside the project, and reading any QP
// file by its content.
//
// Dump format: a text file, first line `n m`, then H (n*n, row-major), g (n), A (m*n,
// row-major), lb (n), ub (n), lbA (m), ubA (m), whitespace separated, printed with %.17g, with
// +-1e20 for infinite bounds. The format has no objective constant (it is read as 0).
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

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

/// File formats `hector qp solve` accepts.
enum class QpFileFormat { kUnknown, kDump, kQps };

/// Tells the format from the first bytes of a file (never from the extension): a first line of
/// two non-negative integers is a dump; a first record NAME, ROWS (or '*' comments before it) is
/// QPS; anything else is kUnknown.
QpFileFormat DetectQpFileFormat(std::string_view head);

/// Reads a QP file of either format, detected from its content. If `name` is non-null it receives
/// the file's stem. Throws hector::ConfigError for unreadable or unrecognized files.
QpProblem ReadQpFile(const std::filesystem::path& path, std::string* name = nullptr);

}  // namespace hector::qp
