// Non-template helpers behind the YAML archives: strict number parsing, number formatting,
// file loading with ConfigError, error construction with yaml-cpp marks. Only io/ code includes
// this header (it pulls in yaml-cpp); config structs include just common/visit.h.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <vector>

#include "hector/common/visit.h"
#include "hector/io/visit_traits.h"

namespace hector::io {

/// How a YAML node is read into a struct.
struct ReadOptions {
  /// A key declared with VisitRequired() that is absent is an error ("missing required key").
  /// Turn off when layering a partial file (defaults) under a later, complete one. Elements of
  /// lists are always checked (a list in YAML replaces the whole vector with new elements).
  bool check_required = true;
  /// Report yaml-cpp line numbers in errors; off for --set values, which have no file line.
  bool report_lines = true;
};

namespace detail {

/// Where the node being read came from: the file name (or "--set") and the options.
struct ReadContext {
  std::string file;
  ReadOptions options;
};

/// 1-based line of a node, 0 when the node has no mark (absent or built in code).
int NodeLine(const YAML::Node& node);

/// Throws ConfigError(ctx.file, line of node or fallback_line, key, reason).
[[noreturn]] void Fail(const ReadContext& ctx, const YAML::Node& node, int fallback_line,
                       const std::string& key, const std::string& reason);

/// Short description of a node for "expected X, got Y" messages: "'abc'", "a sequence",
/// "a mapping", "nothing (null)".
std::string Describe(const YAML::Node& node);

/// Parses a whole string as a double (decimal, exponent, YAML .inf/.nan and inf/nan).
bool ParseDouble(std::string_view text, double* value);
/// Parses a whole string as a decimal int; *overflow is set when it does not fit.
bool ParseInt(std::string_view text, int* value, bool* overflow);
/// Parses YAML core-schema booleans: true/false, True/False, TRUE/FALSE.
bool ParseBool(std::string_view text, bool* value);

/// Checks a parsed number against a Range and the finiteness rule: NaN is never accepted;
/// +-inf only when the Range is bounded and includes it (e.g. Range{0, kInf} with a real
/// infinity as hi). Returns an empty string when fine, else the reason.
std::string CheckNumber(double value, const Range& range);
/// Reason for a name that is not one of names (an enum's name table):
/// "must be one of 'a', 'b', got 'x'", plus " (did you mean 'b'?)" when one is close.
std::string UnknownNameReason(const std::string& value, const std::vector<std::string>& names);

/// Shortest text that reads back to the same double, with a '.' before any exponent so YAML 1.1
/// readers see a float ("1.0e+06"); ".inf", "-.inf", ".nan" for non-finite.
std::string FormatDouble(double value);
/// "[lo, hi]", ">= lo", "<= hi" or "" for an unbounded range.
std::string FormatRange(const Range& range);
/// "a | b | c".
std::string FormatNames(const std::vector<std::string>& names);
/// True when a plain YAML scalar with this text would not read back as a string (numbers,
/// booleans, null words, empty, leading or trailing blanks): the writer quotes it.
bool NeedsQuotes(const std::string& text);

/// The candidate nearest to name, or "" if none is close: edit distance (insertions, deletions,
/// substitutions and adjacent transpositions) at most 1/3 of the length (at least 1), or one
/// name of 3 or more characters beginning the other ("stand" for "standing").
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace detail

/// Parses YAML text; syntax errors become ConfigError(file, line, "", "YAML syntax error: ...").
YAML::Node ParseYamlText(const std::string& text, const std::string& file);
/// Reads and parses a YAML file; a missing or unreadable file is a ConfigError naming it.
YAML::Node ParseYamlFile(const std::string& path);

}  // namespace hector::io
