#include "hector/qp/qps_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hector/common/error.h"

namespace hector::qp {
namespace {

// a parse failure at one line of the input (turned into a ConfigError at the top level)
struct ParseFailure {
  int line = 0;
  std::string reason;
};

[[noreturn]] void Fail(int line, std::string reason) {
  throw ParseFailure{line, std::move(reason)};
}

enum class Section { kNone, kName, kObjSense, kRows, kColumns, kRhs, kRanges, kBounds, kQuadObj,
                     kQMatrix, kEnd };
enum class RowType { kE, kL, kG };

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> SplitWhitespace(std::string_view s) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    tokens.push_back(s.substr(i, j - i));
    i = j;
  }
  return tokens;
}

// 1-based inclusive column range [first, last] of a fixed-format line, trimmed
std::string_view FixedField(std::string_view line, std::size_t first, std::size_t last) {
  if (line.size() < first) return {};
  const std::size_t begin = first - 1;
  const std::size_t len = std::min(last, line.size()) - begin;
  return Trim(line.substr(begin, len));
}

std::optional<double> ParseNumber(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

double ClampInf(double v) { return std::clamp(v, -kInf, kInf); }

// One parse of the whole file, in free or fixed-column format.
class QpsParser {
 public:
  explicit QpsParser(bool fixed) : fixed_(fixed) {}

  void Parse(const std::vector<std::string>& lines) {
    for (std::size_t k = 0; k < lines.size(); ++k) {
      line_no_ = static_cast<int>(k) + 1;
      const std::string_view line = lines[k];
      if (Trim(line).empty() || line.front() == '*') continue;
      if (line.front() != ' ' && line.front() != '\t') {
        Header(line);
        if (section_ == Section::kEnd) return;
      } else {
        Data(line);
      }
    }
    Fail(static_cast<int>(lines.size()), "missing ENDATA (truncated file?)");
  }

  QpProblem Build() const {
    const int n = static_cast<int>(col_names_.size());
    const int m = static_cast<int>(row_types_.size());
    QpProblem p(QpDims{n, m});
    for (const auto& [row, col, v] : a_entries_) p.A(row, col) += v;
    for (int j = 0; j < n; ++j) {
      p.g(j) = obj_[j];
      p.lb(j) = ClampInf(lb_[j]);
      p.ub(j) = ClampInf(ub_[j]);
    }
    for (const auto& [i, j, v] : q_entries_) {
      p.H(i, j) = v;
      if (quad_mirror_) p.H(j, i) = v;
    }
    if (quad_mirror_ == false) {
      // QMATRIX: the full matrix is listed; symmetrize round-off
      p.H = 0.5 * (p.H + p.H.transpose()).eval();
    }
    for (int r = 0; r < m; ++r) {
      const double b = rhs_[r];
      double lo = -kInf, hi = kInf;
      switch (row_types_[r]) {
        case RowType::kE: lo = hi = b; break;
        case RowType::kL: hi = b; break;
        case RowType::kG: lo = b; break;
      }
      if (has_range_[r]) {
        const double range = range_[r];
        switch (row_types_[r]) {
          case RowType::kE:
            if (range > 0) hi = b + range;
            else lo = b + range;
            break;
          case RowType::kL: lo = b - std::abs(range); break;
          case RowType::kG: hi = b + std::abs(range); break;
        }
      }
      p.lbA(r) = ClampInf(lo);
      p.ubA(r) = ClampInf(hi);
    }
    p.objective_constant = -obj_rhs_;
    if (maximize_) {
      p.H = -p.H;
      p.g = -p.g;
      p.objective_constant = -p.objective_constant;
    }
    return p;
  }

  const std::string& name() const { return name_; }

 private:
  void Header(std::string_view line) {
    const auto tokens = SplitWhitespace(line);
    const std::string key = Upper(tokens.front());
    if (key == "NAME") {
      section_ = Section::kName;
      name_ = std::string(Trim(line.substr(4)));
    } else if (key == "OBJSENSE") {
      section_ = Section::kObjSense;
      if (tokens.size() > 1) ObjSense(tokens[1]);
    } else if (key == "ROWS") {
      section_ = Section::kRows;
      seen_rows_ = true;
    } else if (key == "COLUMNS") {
      section_ = Section::kColumns;
    } else if (key == "RHS") {
      section_ = Section::kRhs;
    } else if (key == "RANGES") {
      section_ = Section::kRanges;
    } else if (key == "BOUNDS") {
      section_ = Section::kBounds;
    } else if (key == "QUADOBJ" || key == "QSECTION") {
      section_ = Section::kQuadObj;
      quad_mirror_ = true;
    } else if (key == "QMATRIX") {
      section_ = Section::kQMatrix;
      quad_mirror_ = false;
    } else if (key == "ENDATA") {
      if (!seen_rows_) Fail(line_no_, "no ROWS section");
      section_ = Section::kEnd;
    } else {
      Fail(line_no_, "unknown section '" + std::string(tokens.front()) + "'");
    }
  }

  void ObjSense(std::string_view word) {
    const std::string w = Upper(word);
    if (w == "MAX" || w == "MAXIMIZE") maximize_ = true;
    else if (w == "MIN" || w == "MINIMIZE") maximize_ = false;
    else Fail(line_no_, "unknown OBJSENSE '" + std::string(word) + "'");
  }

  void Data(std::string_view line) {
    switch (section_) {
      case Section::kNone:
      case Section::kName:
      case Section::kEnd:
        Fail(line_no_, "data line outside of a section");
      case Section::kObjSense: {
        const auto t = SplitWhitespace(line);
        if (t.size() != 1) Fail(line_no_, "OBJSENSE expects one word");
        ObjSense(t[0]);
        return;
      }
      case Section::kRows: return RowLine(line);
      case Section::kColumns: return ColumnLine(line);
      case Section::kRhs:
      case Section::kRanges: return RhsLine(line);
      case Section::kBounds: return BoundLine(line);
      case Section::kQuadObj:
      case Section::kQMatrix: return QuadLine(line);
    }
  }

  void RowLine(std::string_view line) {
    std::string_view type, name;
    if (fixed_) {
      type = FixedField(line, 2, 3);
      name = FixedField(line, 5, 12);
    } else {
      const auto t = SplitWhitespace(line);
      if (t.size() != 2) Fail(line_no_, "ROWS line needs a type and a name");
      type = t[0];
      name = t[1];
    }
    if (name.empty()) Fail(line_no_, "ROWS line without a row name");
    const std::string key(name);
    if (row_index_.count(key) || key == obj_name_ || free_rows_.count(key)) {
      Fail(line_no_, "duplicate row '" + key + "'");
    }
    const std::string t = Upper(type);
    if (t == "N") {
      if (obj_name_.empty()) obj_name_ = key;
      else free_rows_.emplace(key, 0);  // further free rows are dropped
      return;
    }
    RowType rt;
    if (t == "E") rt = RowType::kE;
    else if (t == "L") rt = RowType::kL;
    else if (t == "G") rt = RowType::kG;
    else Fail(line_no_, "unknown row type '" + std::string(type) + "'");
    row_index_.emplace(key, static_cast<int>(row_types_.size()));
    row_types_.push_back(rt);
    rhs_.push_back(0.0);
    range_.push_back(0.0);
    has_range_.push_back(false);
  }

  double Number(std::string_view s, const char* what) const {
    const auto v = ParseNumber(s);
    if (!v) Fail(line_no_, std::string("bad ") + what + " '" + std::string(s) + "'");
    return *v;
  }

  // row index (>= 0), -1 for the objective, -2 for a dropped free row
  int RowOf(std::string_view name) const {
    const std::string key(name);
    if (key == obj_name_) return -1;
    const auto it = row_index_.find(key);
    if (it != row_index_.end()) return it->second;
    if (free_rows_.count(key)) return -2;
    Fail(line_no_, "unknown row '" + key + "'");
  }

  int ColumnOf(std::string_view name) const {
    const auto it = col_index_.find(std::string(name));
    if (it == col_index_.end()) Fail(line_no_, "unknown column '" + std::string(name) + "'");
    return it->second;
  }

  void ColumnLine(std::string_view line) {
    std::string_view col;
    std::vector<std::pair<std::string_view, std::string_view>> pairs;
    if (fixed_) {
      col = FixedField(line, 5, 12);
      if (FixedField(line, 15, 22).find("MARKER") != std::string_view::npos) return;
      pairs.emplace_back(FixedField(line, 15, 22), FixedField(line, 25, 36));
      if (!FixedField(line, 40, 47).empty()) {
        pairs.emplace_back(FixedField(line, 40, 47), FixedField(line, 50, 61));
      }
    } else {
      const auto t = SplitWhitespace(line);
      if (t.size() >= 2 && Upper(t[1]).find("MARKER") != std::string::npos) return;
      if (t.size() != 3 && t.size() != 5) {
        Fail(line_no_, "COLUMNS line needs a column and one or two (row, value) pairs");
      }
      col = t[0];
      pairs.emplace_back(t[1], t[2]);
      if (t.size() == 5) pairs.emplace_back(t[3], t[4]);
    }
    if (col.empty()) Fail(line_no_, "COLUMNS line without a column name");
    const std::string key(col);
    auto it = col_index_.find(key);
    if (it == col_index_.end()) {
      it = col_index_.emplace(key, static_cast<int>(col_names_.size())).first;
      col_names_.push_back(key);
      obj_.push_back(0.0);
      lb_.push_back(0.0);
      ub_.push_back(std::numeric_limits<double>::infinity());
      lb_given_.push_back(false);
    }
    const int j = it->second;
    for (const auto& [row, value] : pairs) {
      if (row.empty()) Fail(line_no_, "missing row name");
      const int r = RowOf(row);
      const double v = Number(value, "coefficient");
      if (r == -1) obj_[j] += v;
      else if (r >= 0 && v != 0.0) a_entries_.push_back({r, j, v});
    }
  }

  void RhsLine(std::string_view line) {
    std::vector<std::pair<std::string_view, std::string_view>> pairs;
    if (fixed_) {
      pairs.emplace_back(FixedField(line, 15, 22), FixedField(line, 25, 36));
      if (!FixedField(line, 40, 47).empty()) {
        pairs.emplace_back(FixedField(line, 40, 47), FixedField(line, 50, 61));
      }
    } else {
      const auto t = SplitWhitespace(line);
      // with a set name: odd token count; without: even
      const std::size_t first = t.size() % 2;
      if (t.size() < 2 || t.size() > 5) {
        Fail(line_no_, "RHS/RANGES line needs one or two (row, value) pairs");
      }
      for (std::size_t k = first; k + 1 < t.size(); k += 2) pairs.emplace_back(t[k], t[k + 1]);
    }
    const bool ranges = section_ == Section::kRanges;
    for (const auto& [row, value] : pairs) {
      if (row.empty()) Fail(line_no_, "missing row name");
      const int r = RowOf(row);
      const double v = Number(value, ranges ? "range" : "right-hand side");
      if (r == -1) {
        if (ranges) Fail(line_no_, "RANGES entry on the objective row");
        obj_rhs_ = v;
      } else if (r >= 0) {
        if (ranges) {
          range_[r] = v;
          has_range_[r] = true;
        } else {
          rhs_[r] = v;
        }
      }
    }
  }

  void BoundLine(std::string_view line) {
    std::string_view type, col, value;
    if (fixed_) {
      type = FixedField(line, 2, 3);
      col = FixedField(line, 15, 22);
      value = FixedField(line, 25, 36);
    } else {
      const auto t = SplitWhitespace(line);
      if (t.empty()) return;
      type = t[0];
      const std::string ut = Upper(type);
      const bool needs_value = ut == "UP" || ut == "LO" || ut == "FX" || ut == "LI" || ut == "UI";
      if (needs_value) {
        if (t.size() == 4) { col = t[2]; value = t[3]; }
        else if (t.size() == 3) { col = t[1]; value = t[2]; }
        else Fail(line_no_, "bound " + ut + " needs a column and a value");
      } else {
        if (t.size() == 3 || t.size() == 4) col = t[2];
        else if (t.size() == 2) col = t[1];
        else Fail(line_no_, "bound " + ut + " needs a column");
      }
    }
    if (col.empty()) Fail(line_no_, "BOUNDS line without a column name");
    const int j = ColumnOf(col);
    const std::string ut = Upper(type);
    auto number = [&] { return Number(value, "bound"); };
    if (ut == "UP" || ut == "UI") {
      const double v = number();
      ub_[j] = v;
      if (v < 0 && !lb_given_[j] && lb_[j] == 0.0) lb_[j] = -kInf;
    } else if (ut == "LO" || ut == "LI") {
      lb_[j] = number();
      lb_given_[j] = true;
    } else if (ut == "FX") {
      lb_[j] = ub_[j] = number();
      lb_given_[j] = true;
    } else if (ut == "FR") {
      lb_[j] = -kInf;
      ub_[j] = kInf;
      lb_given_[j] = true;
    } else if (ut == "MI") {
      lb_[j] = -kInf;
      lb_given_[j] = true;
    } else if (ut == "PL") {
      ub_[j] = kInf;
    } else if (ut == "BV") {
      lb_[j] = 0.0;
      ub_[j] = 1.0;
      lb_given_[j] = true;
    } else {
      Fail(line_no_, "unsupported bound type '" + std::string(type) + "'");
    }
  }

  void QuadLine(std::string_view line) {
    std::string_view c1, c2, value;
    if (fixed_) {
      c1 = FixedField(line, 5, 12);
      c2 = FixedField(line, 15, 22);
      value = FixedField(line, 25, 36);
    } else {
      const auto t = SplitWhitespace(line);
      if (t.size() != 3) Fail(line_no_, "QUADOBJ line needs two columns and a value");
      c1 = t[0];
      c2 = t[1];
      value = t[2];
    }
    const int i = ColumnOf(c1);
    const int j = ColumnOf(c2);
    q_entries_.push_back({i, j, Number(value, "quadratic coefficient")});
  }

  struct Entry {
    int row;
    int col;
    double value;
  };

  bool fixed_;
  int line_no_ = 0;
  Section section_ = Section::kNone;
  bool seen_rows_ = false;
  bool maximize_ = false;
  bool quad_mirror_ = true;
  std::string name_;
  std::string obj_name_;
  std::unordered_map<std::string, int> row_index_;
  std::unordered_map<std::string, int> free_rows_;
  std::vector<RowType> row_types_;
  std::vector<double> rhs_;
  std::vector<double> range_;
  std::vector<bool> has_range_;
  std::unordered_map<std::string, int> col_index_;
  std::vector<std::string> col_names_;
  std::vector<double> obj_;
  std::vector<double> lb_;
  std::vector<double> ub_;
  std::vector<bool> lb_given_;
  std::vector<Entry> a_entries_;
  std::vector<Entry> q_entries_;
  double obj_rhs_ = 0.0;
};

}  // namespace

QpProblem ParseQps(std::istream& in, const std::string& source, std::string* name) {
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (lines.empty()) throw ConfigError(source, 0, "", "empty QPS file");
  // free format first, then fixed columns (names with blanks)
  try {
    QpsParser parser(/*fixed=*/false);
    parser.Parse(lines);
    if (name) *name = parser.name();
    return parser.Build();
  } catch (const ParseFailure& free_failure) {
    try {
      QpsParser parser(/*fixed=*/true);
      parser.Parse(lines);
      if (name) *name = parser.name();
      return parser.Build();
    } catch (const ParseFailure&) {
      throw ConfigError(source, free_failure.line, "", free_failure.reason);
    }
  }
}

QpProblem ReadQpsFile(const std::filesystem::path& path, std::string* name) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open QPS file");
  return ParseQps(in, path.string(), name);
}

}  // namespace hector::qp
