#include "hector/scenario/log_reader.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace hector::scenario {
namespace {

std::string Trim(const std::string& s) {
  size_t begin = 0;
  size_t end = s.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(s[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(s[end - 1]))) --end;
  return s.substr(begin, end - begin);
}

std::vector<std::string> SplitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

void SetError(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
}

}  // namespace

std::vector<std::string> ReadCsvHeader(const std::string& csv_path, std::string* error) {
  std::ifstream in(csv_path);
  if (!in) {
    SetError(error, csv_path + ": cannot open: " + std::strerror(errno));
    return {};
  }
  std::string line;
  if (!std::getline(in, line) || Trim(line).empty()) {
    SetError(error, csv_path + ": no header line");
    return {};
  }
  return SplitComma(Trim(line));
}

std::vector<std::string> ReadCsvColumnsWithData(const std::string& csv_path, std::string* error) {
  const std::vector<std::string> header = ReadCsvHeader(csv_path, error);
  if (header.empty()) return {};
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<bool> found(header.size(), false);
  size_t num_found = 0;
  // scan rows until every column has shown a finite value (or the file ends)
  while (num_found < header.size() && std::getline(in, line)) {
    size_t column = 0;
    size_t begin = 0;
    while (column < header.size() && begin <= line.size()) {
      size_t end = line.find(',', begin);
      if (end == std::string::npos) end = line.size();
      if (!found[column] && end > begin) {
        // strtod stops at the comma
        const char* field = line.c_str() + begin;
        char* parse_end = nullptr;
        const double value = std::strtod(field, &parse_end);
        if (parse_end != field && std::isfinite(value)) {
          found[column] = true;
          ++num_found;
        }
      }
      ++column;
      begin = end + 1;
    }
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < header.size(); ++i) {
    if (found[i]) out.push_back(header[i]);
  }
  return out;
}

int CsvTable::Find(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

const std::vector<double>* CsvTable::Column(const std::string& name) const {
  const int i = Find(name);
  return i < 0 ? nullptr : &values[static_cast<size_t>(i)];
}

CsvTable ReadCsvTable(const std::string& csv_path, std::string* error) {
  CsvTable table;
  table.columns = ReadCsvHeader(csv_path, error);
  if (table.columns.empty()) return table;
  table.values.resize(table.columns.size());
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  while (std::getline(in, line)) {
    if (Trim(line).empty()) continue;
    size_t column = 0;
    size_t begin = 0;
    while (column < table.columns.size()) {
      double value = nan;
      if (begin <= line.size()) {
        size_t end = line.find(',', begin);
        if (end == std::string::npos) end = line.size();
        if (end > begin) {
          // strtod stops at the comma
          const char* field = line.c_str() + begin;
          char* parse_end = nullptr;
          const double parsed = std::strtod(field, &parse_end);
          if (parse_end != field) value = parsed;
        }
        begin = end + 1;
      }
      table.values[column].push_back(value);
      ++column;
    }
  }
  return table;
}

std::vector<std::string> ColumnsWithData(const CsvTable& table) {
  std::vector<std::string> out;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    for (double v : table.values[i]) {
      if (std::isfinite(v)) {
        out.push_back(table.columns[i]);
        break;
      }
    }
  }
  return out;
}

}  // namespace hector::scenario
