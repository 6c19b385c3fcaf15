// Reader for QPS files (free-format MPS plus a QUADOBJ section), the format of the
// Maros-Meszaros convex QP test set (data/qp/README.md). The objective of a QPS file is
//   c0 + c'x + 1/2 x'Qx   s.t. the rows (E, L, G, with RANGES) and the bounds of each variable,
// which maps onto QpProblem as H = Q, g = c, objective_constant = c0 and one row of A per
// constraint row (free N rows other than the objective are dropped).
//
// Conventions (data/qp/README.md):
// - free format first; if the file does not parse that way (names with blanks, as in
//   QFORPLAN), it is read again in fixed-column MPS (fields at columns 2-3, 5-12, 15-22, 25-36,
//   40-47, 50-61).
// - QUADOBJ / QSECTION lists each off-diagonal pair once, in either triangle: it is mirrored and
//   the diagonal is not doubled. QMATRIX lists the full matrix and is taken as is.
// - c0 is minus the RHS entry of the objective row.
// - RANGES R: E row R > 0 gives [b, b+R], R < 0 gives [b+R, b]; L row [b-|R|, b]; G row
//   [b, b+|R|].
// - bounds default to [0, +inf). FR: (-inf, inf); MI: lower -inf (upper kept); PL: upper +inf;
//   UP v: upper v, and when v < 0 and no lower bound was given the lower becomes -inf (the
//   CPLEX/GLPK convention); LO v; FX v; BV: [0, 1]; LI/UI as LO/UP (integrality ignored).
// - OBJSENSE MAX negates the objective so that the problem is a minimization.
#pragma once

#include <filesystem>
#include <istream>
#include <string>

#include "hector/qp/qp_types.h"

namespace hector::qp {

/// Parses QPS text from `in`. `source` names the input in error messages (usually the path).
/// If `name` is non-null it receives the NAME record (empty if absent).
/// Throws hector::ConfigError("<source>:<line>: <problem>") on malformed input.
QpProblem ParseQps(std::istream& in, const std::string& source, std::string* name = nullptr);

/// Reads the QPS file at `path`; throws hector::ConfigError if it cannot be opened or parsed.
QpProblem ReadQpsFile(const std::filesystem::path& path, std::string* name = nullptr);

}  // namespace hector::qp
