// Minimal JSON builder for metrics files (SPEC section 10: metrics are JSON). Builds objects,
// arrays, numbers, strings, bools and null into a string; strings are escaped (quotes,
// backslash, control characters as \uXXXX, invalid UTF-8 replaced by U+FFFD); NaN and +-inf
// are written as null. Misuse (a value where a key is due, unbalanced End) is a bug
// (HECTOR_DEMAND). Not for the 1 kHz path: it allocates.
//
// Usage:
//   io::JsonWriter json;
//   json.BeginObject();
//   json.Key("scenario").Value("walk");
//   json.Key("passed").Value(true);
//   json.Key("mean_speed").Value(0.597);
//   json.Key("com_xy").BeginArray().Value(0.1).Value(-0.02).EndArray();
//   json.Key("checks").BeginObject().Key("fell").Value(false).EndObject();
//   json.EndObject();
//   json.WriteFile("out/metrics.json");
#pragma once

#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hector::io {

class JsonWriter {
 public:
  /// indent: spaces per level; 0 writes everything on one line.
  explicit JsonWriter(int indent = 2) : indent_(indent) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// Next member name (only inside an object, before each value).
  JsonWriter& Key(std::string_view key);

  JsonWriter& Value(double value);  // NaN, +-inf -> null
  JsonWriter& Value(bool value);
  JsonWriter& Value(std::string_view value);
  JsonWriter& Value(const char* value) { return Value(std::string_view(value)); }
  JsonWriter& Value(const std::string& value) { return Value(std::string_view(value)); }
  template <std::integral T>
    requires(!std::same_as<T, bool>)
  JsonWriter& Value(T value) {
    return Integer(static_cast<long long>(value));
  }
  JsonWriter& Null();
  /// An array of numbers.
  JsonWriter& Value(std::span<const double> values);

  /// The document; HECTOR_DEMAND that every object and array is closed.
  const std::string& str() const;
  /// Writes str() plus a newline to path; ConfigError naming the path on failure.
  void WriteFile(const std::string& path) const;

  /// JSON string literal of text, with the quotes.
  static std::string Quote(std::string_view text);
  /// JSON text of a number ("null" for NaN and +-inf); shortest text that reads back exactly.
  static std::string FormatNumber(double value);

 private:
  struct Level {
    bool is_object = false;
    int count = 0;
    bool scalars_only = true;  // arrays of scalars stay on one line
  };
  JsonWriter& Integer(long long value);
  void BeforeValue(bool is_container);
  void NewLine(std::size_t depth);

  int indent_;
  std::string out_;
  std::vector<Level> stack_;
  bool key_pending_ = false;
  bool done_ = false;
};

}  // namespace hector::io
