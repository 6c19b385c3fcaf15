#include "hector/io/override.h"

namespace hector::io::detail {

bool ParseOverridePath(std::string_view path, std::vector<PathStep>* steps) {
  steps->clear();
  std::size_t i = 0;
  bool expect_name = true;  // at the start and after '.'
  while (i < path.size()) {
    if (path[i] == '[') {
      // "[N]" index after a name or another index
      if (expect_name) return false;
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos || close == i + 1) return false;
      std::size_t index = 0;
      for (std::size_t j = i + 1; j < close; ++j) {
        if (!std::isdigit(static_cast<unsigned char>(path[j]))) return false;
        index = index * 10 + static_cast<std::size_t>(path[j] - '0');
      }
      steps->push_back(PathStep{"", index});
      i = close + 1;
      continue;
    }
    if (path[i] == '.') {
      if (expect_name) return false;
      expect_name = true;
      ++i;
      continue;
    }
    if (!expect_name) return false;
    std::size_t end = i;
    while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
    const std::string_view token = path.substr(i, end - i);
    bool digits = true;
    for (char c : token) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (digits) {
      // "list.2" is the same as "list[2]"
      if (steps->empty()) return false;
      std::size_t index = 0;
      for (char c : token) index = index * 10 + static_cast<std::size_t>(c - '0');
      steps->push_back(PathStep{"", index});
    } else {
      for (char c : token) {
        if (std::isspace(static_cast<unsigned char>(c))) return false;
      }
      steps->push_back(PathStep{std::string(token), 0});
    }
    expect_name = false;
    i = end;
  }
  return !steps->empty() && !expect_name;
}

std::string PathText(const std::vector<PathStep>& steps, std::size_t n) {
  std::string text;
  for (std::size_t i = 0; i < n && i < steps.size(); ++i) {
    if (steps[i].is_index()) {
      text += Cat({"[", std::to_string(steps[i].index), "]"});
    } else {
      if (!text.empty()) text += ".";
      text += steps[i].name;
    }
  }
  return text;
}

bool SplitAssignment(std::string_view assignment, std::string* key, std::string* value) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos) return false;
  std::string_view k = assignment.substr(0, eq);
  std::string_view v = assignment.substr(eq + 1);
  // tolerate blanks around the key and value ("a.b = 3")
  while (!k.empty() && std::isspace(static_cast<unsigned char>(k.back()))) k.remove_suffix(1);
  while (!k.empty() && std::isspace(static_cast<unsigned char>(k.front()))) k.remove_prefix(1);
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
  while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
  if (k.empty()) return false;
  *key = std::string(k);
  *value = std::string(v);
  return true;
}

}  // namespace hector::io::detail
