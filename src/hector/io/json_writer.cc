#include "hector/io/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "hector/common/error.h"

namespace hector::io {

std::string JsonWriter::Quote(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if (c < 0x20 || c == 0x7f) {
            char buffer[8];
            std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
            out += buffer;
          } else {
            out += static_cast<char>(c);
          }
      }
      ++i;
      continue;
    }
    // multi-byte UTF-8: copy a well-formed sequence, replace anything else by U+FFFD
    std::size_t len = 0;
    unsigned int code = 0;
    if ((c & 0xe0) == 0xc0) {
      len = 2;
      code = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      len = 3;
      code = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      len = 4;
      code = c & 0x07;
    }
    bool valid = len > 0 && i + len <= n;
    for (std::size_t k = 1; valid && k < len; ++k) {
      valid = (s[i + k] & 0xc0) == 0x80;
      code = (code << 6) | (s[i + k] & 0x3f);
    }
    // reject overlong forms, surrogates and values past U+10FFFF
    static constexpr unsigned int kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    valid = valid && code >= kMin[len] && code <= 0x10ffff && !(code >= 0xd800 && code <= 0xdfff);
    if (valid) {
      out.append(text.data() + i, len);
      i += len;
    } else {
      out += "\xef\xbf\xbd";
      ++i;
    }
  }
  out += '"';
  return out;
}

std::string JsonWriter::FormatNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  HECTOR_DEMAND(ec == std::errc());
  return std::string(buffer, ptr);
}

void JsonWriter::NewLine(std::size_t depth) {
  if (indent_ <= 0) return;
  out_ += '\n';
  out_.append(depth * static_cast<std::size_t>(indent_), ' ');
}

void JsonWriter::BeforeValue(bool is_container) {
  HECTOR_DEMAND(!done_);  // one top-level value per document
  if (stack_.empty()) return;
  Level& level = stack_.back();
  if (level.is_object) {
    HECTOR_DEMAND(key_pending_);  // Key() before each member value
    key_pending_ = false;
    return;
  }
  // array element: scalars stay on the array's line, containers start a new line
  if (is_container) level.scalars_only = false;
  if (level.count > 0) out_ += ',';
  if (!level.scalars_only) {
    NewLine(stack_.size());
  } else if (level.count > 0 && indent_ > 0) {
    out_ += ' ';
  }
  ++level.count;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  HECTOR_DEMAND(!stack_.empty() && stack_.back().is_object && !key_pending_);
  Level& level = stack_.back();
  if (level.count > 0) out_ += ',';
  NewLine(stack_.size());
  out_ += Quote(key);
  out_ += indent_ > 0 ? ": " : ":";
  ++level.count;
  key_pending_ = true;
  return *this;
}

JsonWriter& JsonWriter::BeginObject() {
  BeforeValue(true);
  out_ += '{';
  stack_.push_back(Level{true, 0, false});
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  HECTOR_DEMAND(!stack_.empty() && stack_.back().is_object && !key_pending_);
  const bool empty = stack_.back().count == 0;
  stack_.pop_back();
  if (!empty) NewLine(stack_.size());
  out_ += '}';
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  BeforeValue(true);
  out_ += '[';
  stack_.push_back(Level{false, 0, true});
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  HECTOR_DEMAND(!stack_.empty() && !stack_.back().is_object);
  const bool multiline = !stack_.back().scalars_only && stack_.back().count > 0;
  stack_.pop_back();
  if (multiline) NewLine(stack_.size());
  out_ += ']';
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Value(double value) {
  BeforeValue(false);
  out_ += FormatNumber(value);
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Integer(long long value) {
  BeforeValue(false);
  out_ += std::to_string(value);
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Value(bool value) {
  BeforeValue(false);
  out_ += value ? "true" : "false";
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view value) {
  BeforeValue(false);
  out_ += Quote(value);
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Null() {
  BeforeValue(false);
  out_ += "null";
  if (stack_.empty()) done_ = true;
  return *this;
}

JsonWriter& JsonWriter::Value(std::span<const double> values) {
  BeginArray();
  for (double v : values) Value(v);
  return EndArray();
}

const std::string& JsonWriter::str() const {
  HECTOR_DEMAND(stack_.empty() && !key_pending_);
  return out_;
}

void JsonWriter::WriteFile(const std::string& path) const {
  const std::string& text = str();
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw ConfigError(path, 0, "", "cannot open file for writing");
  file << text << '\n';
  file.flush();
  if (!file) throw ConfigError(path, 0, "", "cannot write file");
}

}  // namespace hector::io
