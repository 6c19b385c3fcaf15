// YAML writer archive: dumps the effective config (after files and --set overrides) in the
// same layout the reader accepts, for logs and `hector config --dump`. Numbers are written
// with the shortest text that reads back to the same double, so write -> read is exact.
//
// Usage:
//   std::string text = io::WriteYaml(root);               // plain
//   io::SaveYamlFile("out/config.yaml", root, {.comments = true});
#pragma once

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <string>

#include "hector/common/error.h"
#include "hector/common/visit.h"
#include "hector/io/visit_traits.h"
#include "hector/io/yaml_util.h"

namespace hector::io {

struct WriteOptions {
  /// Append each field's doc string as a "# ..." comment after scalar and list values.
  bool comments = false;
};

/// Archive emitting the visited fields as one YAML mapping into a yaml-cpp emitter.
class YamlWriter {
 public:
  YamlWriter(YAML::Emitter* out, const WriteOptions& options) : out_(out), options_(options) {}

  template <typename T>
  void Visit(const char* name, T* field, const char* doc = "", Range range = {}) {
    Write(name, *field, doc);
  }
  template <typename T>
  void VisitRequired(const char* name, T* field, const char* doc = "", Range range = {}) {
    Write(name, *field, doc);
  }

  /// Emits one value (scalar, sequence or nested mapping).
  template <typename T>
  void WriteValue(const T& value) {
    if constexpr (IsStdOptional<T>::value) {
      if (value.has_value()) {
        WriteValue(*value);
      } else {
        *out_ << YAML::Null;
      }
    } else if constexpr (VisitableBy<T, YamlWriter>) {
      *out_ << YAML::BeginMap;
      // Visit() takes non-const pointers (one list for read and write); writing never mutates
      const_cast<T&>(value).Visit(this);
      *out_ << YAML::EndMap;
    } else if constexpr (std::is_same_v<T, bool>) {
      *out_ << (value ? "true" : "false");
    } else if constexpr (std::is_same_v<T, int>) {
      *out_ << std::to_string(value);
    } else if constexpr (std::is_same_v<T, double>) {
      *out_ << detail::FormatDouble(value);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (detail::NeedsQuotes(value)) *out_ << YAML::DoubleQuoted;
      *out_ << value;
    } else if constexpr (NamedEnum<T>) {
      // a choice is written as its name ("off" quoted: YAML 1.1 readers take it for false)
      const std::string name(EnumToName(value));
      HECTOR_DEMAND(!name.empty());
      if (detail::NeedsQuotes(name)) *out_ << YAML::DoubleQuoted;
      *out_ << name;
    } else if constexpr (IsEigenVector<T>::value) {
      *out_ << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < value.size(); ++i) WriteValue(value[i]);
      *out_ << YAML::EndSeq;
    } else if constexpr (IsStdArray<T>::value || IsStdVector<T>::value) {
      using Element = typename T::value_type;
      constexpr bool kFlow = !VisitableBy<Element, YamlWriter>;
      if (kFlow || value.empty()) *out_ << YAML::Flow;
      *out_ << YAML::BeginSeq;
      for (const Element& e : value) WriteValue(e);
      *out_ << YAML::EndSeq;
    } else {
      static_assert(VisitableBy<T, YamlWriter>, "field type not supported by the config archives");
    }
  }

 private:
  template <typename T>
  void Write(const char* name, const T& value, const char* doc) {
    *out_ << YAML::Key << name << YAML::Value;
    WriteValue(value);
    if (options_.comments && doc != nullptr && doc[0] != '\0' && !VisitableBy<T, YamlWriter>) {
      *out_ << YAML::Comment(doc);
    }
  }

  YAML::Emitter* out_;
  WriteOptions options_;
};

/// YAML text of a visitable struct (a mapping, ends with a newline).
template <typename T>
std::string WriteYaml(const T& root, const WriteOptions& options = {}) {
  YAML::Emitter out;
  out.SetIndent(2);
  YamlWriter writer(&out, options);
  writer.WriteValue(root);
  HECTOR_DEMAND(out.good());
  return std::string(out.c_str()) + "\n";
}

/// Writes WriteYaml(root) to path; failures are ConfigError naming the path.
template <typename T>
void SaveYamlFile(const std::string& path, const T& root, const WriteOptions& options = {}) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw ConfigError(path, 0, "", "cannot open file for writing");
  file << WriteYaml(root, options);
  file.flush();
  if (!file) throw ConfigError(path, 0, "", "cannot write file");
}

}  // namespace hector::io
