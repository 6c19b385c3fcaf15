// YAML reader archive (STYLE.md section 8): fills any visitable config struct from a YAML
// mapping. Reading is partial: keys absent from the YAML keep the struct's current values, so
// defaults live in the C++ struct and files can be layered. Every problem is a ConfigError with
// file, 1-based line, the full dotted key ("mpc.weights.q", "commands[2].vx") and the reason:
//   - unknown or duplicate keys (with a "did you mean" hint),
//   - wrong types ("expected a number, got 'abc'"), wrong sequence lengths,
//   - values outside the field's Range, names that are not a value of the field's enum
//     (listing the valid names, with a "did you mean" hint),
//   - NaN anywhere and +-inf unless the Range is bounded and includes it,
//   - keys declared with VisitRequired() that are absent ("missing required key"); an
//     unknown key of the same mapping is reported first (a typo of a required key names the
//     typo and the key it resembles, not only the missing key).
//
// Usage:
//   MpcConfig mpc;
//   io::LoadYamlFile("config/mpc.yaml", &mpc);
//
// Supported field types: bool, int, double, std::string, named enums (common/visit.h; read
// from their names), Eigen double column vectors (fixed size: exact length; VectorXd: any
// length), std::array<T, N>, std::vector<T>,
// std::optional<T> (YAML null / ~ = none), and nested visitable structs, all recursively.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hector/common/error.h"
#include "hector/common/visit.h"
#include "hector/io/visit_traits.h"
#include "hector/io/yaml_util.h"

namespace hector::io {

class YamlReader;

namespace detail {

/// Reads node into *value (a field at dotted path key), checking numbers against range.
template <typename T>
void ReadValue(const YAML::Node& node, T* value, const std::string& key, const Range& range,
               const ReadContext& ctx);

/// A field is absent: fails if it is required, and looks inside absent nested structs for
/// required keys. line is the line of the enclosing mapping (0 if none).
template <typename T>
void CheckAbsent(T* value, const std::string& key, bool required, int line,
                 const ReadContext& ctx);

inline std::string JoinKey(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "." + name;
}

}  // namespace detail

/// Archive reading one YAML mapping into the fields a struct visits. Construct it on a
/// mapping node (or a null/undefined node = all keys absent), call obj.Visit(&reader), then
/// Finish() to reject the keys nobody visited and then report the first missing required key.
/// Most code calls ReadYaml() instead.
class YamlReader {
 public:
  /// node: the mapping; prefix: dotted path of the mapping ("" at the root).
  YamlReader(const YAML::Node& node, std::string prefix, const detail::ReadContext* ctx)
      : prefix_(std::move(prefix)), ctx_(ctx), line_(detail::NodeLine(node)) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      detail::Fail(*ctx_, node, 0, prefix_,
                   detail::Cat({"expected a mapping (key: value), got ", detail::Describe(node)}));
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) {
        detail::Fail(*ctx_, it->first, line_, prefix_, "mapping keys must be plain names");
      }
      const std::string& name = it->first.Scalar();
      for (const Entry& e : entries_) {
        if (e.name == name) {
          detail::Fail(*ctx_, it->first, line_, detail::JoinKey(prefix_, name.c_str()),
                       detail::Cat({"duplicate key (first at line ",
                                    std::to_string(detail::NodeLine(e.key_node)), ")"}));
        }
      }
      entries_.push_back(Entry{name, it->first, it->second, false});
    }
  }

  template <typename T>
  void Visit(const char* name, T* field, const char* doc = "", Range range = {}) {
    Read(name, field, range, false);
  }
  /// A key that must be present in the YAML (when ReadOptions::check_required).
  template <typename T>
  void VisitRequired(const char* name, T* field, const char* doc = "", Range range = {}) {
    Read(name, field, range, true);
  }

  /// Rejects keys of the mapping that no Visit() call consumed, then reports the first
  /// missing required key (an unknown key is often a typo of the missing one).
  void Finish() const {
    for (const Entry& e : entries_) {
      if (e.used) continue;
      std::string reason = "unknown key";
      const std::string hint = detail::ClosestName(e.name, known_);
      if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
      detail::Fail(*ctx_, e.key_node, line_, detail::JoinKey(prefix_, e.name.c_str()), reason);
    }
    if (missing_) throw *missing_;
  }

 private:
  struct Entry {
    std::string name;
    YAML::Node key_node;
    YAML::Node value;
    bool used = false;
  };

  template <typename T>
  void Read(const char* name, T* field, const Range& range, bool required) {
    known_.emplace_back(name);
    const std::string key = detail::JoinKey(prefix_, name);
    for (Entry& e : entries_) {
      if (e.name == name) {
        e.used = true;
        detail::ReadValue(e.value, field, key, range, *ctx_);
        return;
      }
    }
    // an absent required key is reported by Finish(), after the unknown keys
    if (missing_) return;
    try {
      detail::CheckAbsent(field, key, required, line_, *ctx_);
    } catch (const ConfigError& e) {
      missing_ = e;
    }
  }

  std::string prefix_;
  const detail::ReadContext* ctx_;
  int line_ = 0;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
  std::optional<ConfigError> missing_;  // first missing required key, thrown by Finish()
};

namespace detail {

/// Archive used for absent structs: only checks VisitRequired keys.
class AbsentChecker {
 public:
  AbsentChecker(std::string prefix, int line, const ReadContext* ctx)
      : prefix_(std::move(prefix)), line_(line), ctx_(ctx) {}
  template <typename T>
  void Visit(const char* name, T* field, const char* doc = "", Range range = {}) {
    CheckAbsent(field, JoinKey(prefix_, name), false, line_, *ctx_);
  }
  template <typename T>
  void VisitRequired(const char* name, T* field, const char* doc = "", Range range = {}) {
    CheckAbsent(field, JoinKey(prefix_, name), true, line_, *ctx_);
  }

 private:
  std::string prefix_;
  int line_;
  const ReadContext* ctx_;
};

template <typename T>
void CheckAbsent(T* value, const std::string& key, bool required, int line,
                 const ReadContext& ctx) {
  if (!ctx.options.check_required) return;
  if (required) Fail(ctx, YAML::Node(), line, key, "missing required key");
  if constexpr (VisitableBy<T, AbsentChecker>) {
    AbsentChecker checker(key, line, &ctx);
    value->Visit(&checker);
  }
}

inline void RequireScalar(const YAML::Node& node, const std::string& key, const char* what,
                          const ReadContext& ctx) {
  if (!node.IsScalar()) {
    Fail(ctx, node, 0, key, Cat({"expected ", what, ", got ", Describe(node)}));
  }
}

inline void ReadSequence(const YAML::Node& node, int fixed_size, const std::string& key,
                         const ReadContext& ctx) {
  if (!node.IsSequence()) {
    const std::string what =
        fixed_size >= 0 ? Cat({"a sequence of ", std::to_string(fixed_size), " elements"})
                        : std::string("a sequence");
    Fail(ctx, node, 0, key, Cat({"expected ", what, ", got ", Describe(node)}));
  }
  if (fixed_size >= 0 && static_cast<int>(node.size()) != fixed_size) {
    Fail(ctx, node, 0, key,
         Cat({"expected a sequence of ", std::to_string(fixed_size), " elements, got ",
              std::to_string(node.size())}));
  }
}

template <typename T>
void ReadValue(const YAML::Node& node, T* value, const std::string& key, const Range& range,
               const ReadContext& ctx) {
  if constexpr (IsStdOptional<T>::value) {
    // none: null or ~; else the contained type, starting from its default
    if (!node.IsDefined() || node.IsNull()) {
      value->reset();
      return;
    }
    typename T::value_type inner = value->has_value() ? **value : typename T::value_type{};
    ReadValue(node, &inner, key, range, ctx);
    *value = std::move(inner);
  } else if constexpr (VisitableBy<T, YamlReader>) {
    // nested struct: a null value (key with nothing after it) is an empty mapping
    YamlReader reader(node, key, &ctx);
    value->Visit(&reader);
    reader.Finish();
  } else if constexpr (std::is_same_v<T, bool>) {
    RequireScalar(node, key, "a bool (true or false)", ctx);
    if (!ParseBool(node.Scalar(), value)) {
      Fail(ctx, node, 0, key, Cat({"expected a bool (true or false), got ", Describe(node)}));
    }
  } else if constexpr (std::is_same_v<T, int>) {
    RequireScalar(node, key, "an integer", ctx);
    bool overflow = false;
    int parsed = 0;
    if (!ParseInt(node.Scalar(), &parsed, &overflow)) {
      Fail(ctx, node, 0, key,
           Cat({overflow ? "integer out of range, got " : "expected an integer, got ",
                Describe(node)}));
    }
    const std::string reason = CheckNumber(parsed, range);
    if (!reason.empty()) Fail(ctx, node, 0, key, reason);
    *value = parsed;
  } else if constexpr (std::is_same_v<T, double>) {
    RequireScalar(node, key, "a number", ctx);
    double parsed = 0.0;
    if (!ParseDouble(node.Scalar(), &parsed)) {
      Fail(ctx, node, 0, key, Cat({"expected a number, got ", Describe(node)}));
    }
    const std::string reason = CheckNumber(parsed, range);
    if (!reason.empty()) Fail(ctx, node, 0, key, reason);
    *value = parsed;
  } else if constexpr (std::is_same_v<T, std::string>) {
    RequireScalar(node, key, "a string", ctx);
    *value = node.Scalar();
  } else if constexpr (NamedEnum<T>) {
    // a choice: one of the enum's names
    RequireScalar(node, key, "a name", ctx);
    const std::optional<T> parsed = EnumFromName<T>(node.Scalar());
    if (!parsed) Fail(ctx, node, 0, key, UnknownNameReason(node.Scalar(), EnumNameList<T>()));
    *value = *parsed;
  } else if constexpr (IsEigenVector<T>::value) {
    constexpr int kRows = T::RowsAtCompileTime;
    ReadSequence(node, kRows == Eigen::Dynamic ? -1 : kRows, key, ctx);
    T parsed(static_cast<Eigen::Index>(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i) {
      ReadValue(node[i], &parsed[static_cast<Eigen::Index>(i)],
                Cat({key, "[", std::to_string(i), "]"}), range, ctx);
    }
    *value = parsed;
  } else if constexpr (IsStdArray<T>::value) {
    ReadSequence(node, static_cast<int>(std::tuple_size_v<T>), key, ctx);
    T parsed = *value;
    for (std::size_t i = 0; i < parsed.size(); ++i) {
      ReadValue(node[i], &parsed[i], Cat({key, "[", std::to_string(i), "]"}), range, ctx);
    }
    *value = std::move(parsed);
  } else if constexpr (IsStdVector<T>::value) {
    static_assert(!std::is_same_v<typename T::value_type, bool>, "use std::vector<int>");
    ReadSequence(node, -1, key, ctx);
    // elements start from their defaults: a list replaces the whole vector, so new elements
    // need their required keys even when the enclosing read is a partial layer
    ReadContext element_ctx = ctx;
    element_ctx.options.check_required = true;
    T parsed(node.size());
    for (std::size_t i = 0; i < node.size(); ++i) {
      ReadValue(node[i], &parsed[i], Cat({key, "[", std::to_string(i), "]"}), range,
                element_ctx);
    }
    *value = std::move(parsed);
  } else {
    static_assert(VisitableBy<T, YamlReader>, "field type not supported by the config archives");
  }
}

}  // namespace detail

/// Reads a parsed YAML mapping into *root. file names the source in errors.
template <typename T>
void ReadYaml(const YAML::Node& node, T* root, const std::string& file,
              const ReadOptions& options = {}) {
  const detail::ReadContext ctx{file, options};
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    detail::Fail(ctx, node, 0, "", "expected a mapping (key: value) at the top level, got " +
                                       detail::Describe(node));
  }
  YamlReader reader(node, "", &ctx);
  root->Visit(&reader);
  reader.Finish();
}

/// Loads a YAML file into *root (partial: absent keys keep their values). Missing files,
/// syntax errors and every bad key or value are ConfigError naming path and line.
template <typename T>
void LoadYamlFile(const std::string& path, T* root, const ReadOptions& options = {}) {
  ReadYaml(ParseYamlFile(path), root, path, options);
}

/// Same for YAML text; name is used as the file name in errors.
template <typename T>
void LoadYamlString(const std::string& text, T* root, const std::string& name = "<string>",
                    const ReadOptions& options = {}) {
  ReadYaml(ParseYamlText(text, name), root, name, options);
}

}  // namespace hector::io
