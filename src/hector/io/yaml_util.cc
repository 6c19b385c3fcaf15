#include "hector/io/yaml_util.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "hector/common/error.h"

namespace hector::io {
namespace detail {

int NodeLine(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

void Fail(const ReadContext& ctx, const YAML::Node& node, int fallback_line,
          const std::string& key, const std::string& reason) {
  int line = 0;
  if (ctx.options.report_lines) {
    line = NodeLine(node);
    if (line == 0) line = fallback_line;
  }
  throw ConfigError(ctx.file, line, key, reason);
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  return Cat({"'", node.Scalar(), "'"});
}

bool ParseDouble(std::string_view text, double* value) {
  if (text.empty()) return false;
  // YAML spellings of the special values
  static constexpr std::string_view kPosInf[] = {".inf", ".Inf", ".INF", "+.inf", "+.Inf",
                                                 "+.INF"};
  static constexpr std::string_view kNegInf[] = {"-.inf", "-.Inf", "-.INF"};
  static constexpr std::string_view kNan[] = {".nan", ".NaN", ".NAN"};
  for (std::string_view s : kPosInf) {
    if (text == s) {
      *value = std::numeric_limits<double>::infinity();
      return true;
    }
  }
  for (std::string_view s : kNegInf) {
    if (text == s) {
      *value = -std::numeric_limits<double>::infinity();
      return true;
    }
  }
  for (std::string_view s : kNan) {
    if (text == s) {
      *value = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
  }
  // from_chars rejects a leading '+', YAML allows it
  if (text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  }
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // overflow to +-inf or underflow to 0: let the range check decide on the inf
    errno = 0;
    *value = std::strtod(std::string(text).c_str(), nullptr);
    return ptr == end;
  }
  return ec == std::errc() && ptr == end;
}

bool ParseInt(std::string_view text, int* value, bool* overflow) {
  *overflow = false;
  if (text.empty()) return false;
  if (text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '-' || text.front() == '+') return false;
  }
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value, 10);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    *overflow = true;
    return false;
  }
  return ec == std::errc() && ptr == end;
}

bool ParseBool(std::string_view text, bool* value) {
  if (text == "true" || text == "True" || text == "TRUE") {
    *value = true;
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    *value = false;
    return true;
  }
  return false;
}

std::string CheckNumber(double value, const Range& range) {
  if (std::isnan(value)) return "must be a number, got NaN";
  if (std::isinf(value) && !(range.bounded() && range.Contains(value))) {
    return Cat({"must be finite, got ", FormatDouble(value)});
  }
  if (!range.Contains(value)) {
    return Cat({"must be in [", FormatDouble(range.lo), ", ", FormatDouble(range.hi), "], got ",
                FormatDouble(value)});
  }
  return "";
}

std::string UnknownNameReason(const std::string& value, const std::vector<std::string>& names) {
  std::string reason = "must be one of ";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) reason += ", ";
    reason += Cat({"'", names[i], "'"});
  }
  reason += Cat({", got '", value, "'"});
  const std::string hint = ClosestName(value, names);
  if (!hint.empty()) reason += Cat({" (did you mean '", hint, "'?)"});
  return reason;
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  HECTOR_DEMAND(ec == std::errc());
  std::string text(buffer, ptr);
  // YAML 1.1 readers (PyYAML) need a '.' in the mantissa of an exponent form: 1e+06 -> 1.0e+06
  const std::size_t e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

std::string FormatRange(const Range& range) {
  const bool has_lo = range.lo != -std::numeric_limits<double>::infinity();
  const bool has_hi = range.hi != std::numeric_limits<double>::infinity();
  if (has_lo && has_hi) return Cat({"[", FormatDouble(range.lo), ", ", FormatDouble(range.hi), "]"});
  if (has_lo) return Cat({">= ", FormatDouble(range.lo)});
  if (has_hi) return Cat({"<= ", FormatDouble(range.hi)});
  return "";
}

std::string FormatNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) {
    if (!text.empty()) text += " | ";
    text += n;
  }
  return text;
}

bool NeedsQuotes(const std::string& text) {
  if (text.empty()) return true;
  if (std::isspace(static_cast<unsigned char>(text.front())) ||
      std::isspace(static_cast<unsigned char>(text.back()))) {
    return true;
  }
  double d = 0.0;
  bool b = false;
  if (ParseDouble(text, &d) || ParseBool(text, &b)) return true;
  static constexpr std::string_view kWords[] = {"~",   "null", "Null", "NULL", "yes", "no",
                                                "Yes", "No",   "YES",  "NO",   "on",  "off",
                                                "On",  "Off",  "ON",   "OFF",  "y",   "n"};
  return std::find(std::begin(kWords), std::end(kWords), text) != std::end(kWords);
}

std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates) {
  // optimal string alignment distance: Levenshtein plus adjacent transpositions ("nmae")
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::vector<int>> d(a.size() + 1, std::vector<int>(b.size() + 1, 0));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = static_cast<int>(i);
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const int sub = d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
        d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, sub});
        if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
          d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
      }
    }
    return d[a.size()][b.size()];
  };
  // a name of 3 or more characters that begins the other ("stand" for "standing") is close
  auto prefix = [](const std::string& a, const std::string& b) {
    const std::string& shorter = a.size() <= b.size() ? a : b;
    const std::string& longer = a.size() <= b.size() ? b : a;
    return shorter.size() >= 3 && longer.compare(0, shorter.size(), shorter) == 0;
  };
  std::string best;
  int best_distance = std::max<int>(1, static_cast<int>(name.size()) / 3) + 1;
  for (const std::string& c : candidates) {
    int d = distance(name, c);
    if (prefix(name, c)) d = std::min(d, 1);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace detail

YAML::Node ParseYamlText(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // e.mark.line is 0-based; e.msg is the bare reason without yaml-cpp's position prefix
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    throw ConfigError(file, line, "", detail::Cat({"YAML syntax error: ", e.msg}));
  }
}

YAML::Node ParseYamlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError(path, 0, "", std::string("cannot open file: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw ConfigError(path, 0, "", std::string("cannot read file: ") + std::strerror(errno));
  }
  return ParseYamlText(text.str(), path);
}

}  // namespace hector::io
