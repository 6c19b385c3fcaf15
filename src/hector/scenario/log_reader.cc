#include "hector/scenario/log_reader.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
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

}  // namespace hector::scenario
