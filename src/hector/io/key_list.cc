#include "hector/io/key_list.h"

#include <algorithm>
#include <sstream>

namespace hector::io {
namespace {

std::string Allowed(const KeyInfo& k) {
  if (k.required) return k.allowed.empty() ? "required" : detail::Cat({"required, ", k.allowed});
  return k.allowed;
}

std::string Default(const KeyInfo& k) {
  if (k.section && k.type == "mapping") return "";
  return k.default_text;
}

// markdown cells must not contain '|' (choices), raw '<' (read as HTML) or newlines
std::string Cell(const std::string& text, bool in_code = false) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '<' && !in_code) {
      out += "&lt;";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string FormatKeyTable(const std::vector<KeyInfo>& keys) {
  std::size_t key_width = 3, type_width = 4, default_width = 7;
  for (const KeyInfo& k : keys) {
    key_width = std::max(key_width, k.key.size());
    type_width = std::max(type_width, k.type.size());
    default_width = std::max(default_width, Default(k).size());
  }
  key_width = std::min<std::size_t>(key_width, 48);
  default_width = std::min<std::size_t>(default_width, 24);
  auto pad = [](const std::string& s, std::size_t w) {
    return s.size() >= w ? s + " " : s + std::string(w - s.size() + 1, ' ');
  };
  std::ostringstream os;
  os << pad("key", key_width) << pad("type", type_width) << pad("default", default_width)
     << "allowed / doc\n";
  for (const KeyInfo& k : keys) {
    os << pad(k.key, key_width) << pad(k.type, type_width) << pad(Default(k), default_width);
    const std::string allowed = Allowed(k);
    if (!allowed.empty()) os << "{" << allowed << "} ";
    os << k.doc << "\n";
  }
  return os.str();
}

std::string FormatKeyMarkdown(const std::vector<KeyInfo>& keys) {
  std::ostringstream os;
  os << "| key | type | default | allowed | description |\n";
  os << "|---|---|---|---|---|\n";
  for (const KeyInfo& k : keys) {
    const std::string key = detail::Cat({k.section ? "**`" : "`", k.key, k.section ? "`**" : "`"});
    const std::string def = Default(k).empty() ? "" : detail::Cat({"`", Cell(Default(k), true), "`"});
    os << "| " << key << " | " << Cell(k.type) << " | " << def << " | " << Cell(Allowed(k))
       << " | " << Cell(k.doc) << " |\n";
  }
  return os.str();
}

}  // namespace hector::io
