// Help printer archive: lists every key of a visitable struct with its type, default, allowed
// values and doc, for `hector config --list`, `--help` and scenarios/README.md. Elements of
// lists of structs appear as "commands[].t" with the element struct's defaults.
//
// Usage:
//   std::cout << io::FormatKeyTable(io::ListKeys(root));
//   std::cout << io::FormatKeyMarkdown(io::ListKeys(ScenarioConfig{}));
#pragma once

#include <string>
#include <vector>

#include "hector/common/visit.h"
#include "hector/io/visit_traits.h"
#include "hector/io/yaml_util.h"

namespace hector::io {

/// One documented key.
struct KeyInfo {
  std::string key;           // dotted path, "terrain.slope.angle_deg", "commands[].vx"
  std::string type;          // TypeName(): "number", "choice", "number[3]", "mapping", ...
  std::string default_text;  // YAML text of the default ("0.6", "[0, 0, 0]", "none")
  std::string allowed;       // "[1, 100]", ">= 0", "flat | slope" (an enum's names), or ""
  std::string doc;           // the Visit doc string
  bool required = false;     // declared with VisitRequired()
  bool section = false;      // a mapping or a list of mappings (its fields follow)
};

namespace detail {

/// Default of a field as compact one-line YAML-like text.
template <typename T>
std::string DefaultText(const T& value);

}  // namespace detail

/// Archive collecting KeyInfo rows.
class KeyLister {
 public:
  KeyLister(std::string prefix, std::vector<KeyInfo>* out) : prefix_(std::move(prefix)), out_(out) {}

  template <typename T>
  void Visit(const char* name, T* field, const char* doc = "", Range range = {}) {
    Add(name, *field, doc, range, false);
  }
  template <typename T>
  void VisitRequired(const char* name, T* field, const char* doc = "", Range range = {}) {
    Add(name, *field, doc, range, true);
  }

 private:
  template <typename T>
  void Add(const char* name, const T& value, const char* doc, const Range& range, bool required) {
    const std::string key = prefix_.empty() ? std::string(name) : prefix_ + "." + name;
    KeyInfo info;
    info.key = key;
    info.type = TypeName<T>();
    // a choice lists its enum's names, a number its range
    const std::vector<std::string> names = AllowedNames<T>();
    info.allowed = names.empty() ? detail::FormatRange(range) : detail::FormatNames(names);
    info.doc = doc != nullptr ? doc : "";
    info.required = required;
    if constexpr (VisitableBy<T, KeyLister>) {
      info.section = true;
      out_->push_back(std::move(info));
      KeyLister nested(key, out_);
      const_cast<T&>(value).Visit(&nested);
    } else if constexpr (IsStructVector<T, KeyLister>::value) {
      info.section = true;
      info.default_text = detail::DefaultText(value);
      out_->push_back(std::move(info));
      typename T::value_type element{};
      KeyLister nested(key + "[]", out_);
      element.Visit(&nested);
    } else {
      info.default_text = detail::DefaultText(value);
      out_->push_back(std::move(info));
    }
  }

  std::string prefix_;
  std::vector<KeyInfo>* out_;
};

/// Every key of root, depth first in Visit order. prefix is prepended ("mpc" -> "mpc.horizon").
template <typename T>
std::vector<KeyInfo> ListKeys(const T& root, const std::string& prefix = "") {
  std::vector<KeyInfo> keys;
  KeyLister lister(prefix, &keys);
  const_cast<T&>(root).Visit(&lister);
  return keys;
}

/// Plain-text table: key, type, default, allowed, doc; sections as their own rows.
std::string FormatKeyTable(const std::vector<KeyInfo>& keys);
/// Markdown table with the same columns (scenarios/README.md).
std::string FormatKeyMarkdown(const std::vector<KeyInfo>& keys);

namespace detail {

template <typename T>
std::string DefaultText(const T& value) {
  if constexpr (IsStdOptional<T>::value) {
    return value.has_value() ? DefaultText(*value) : std::string("none");
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, int>) {
    return std::to_string(value);
  } else if constexpr (std::is_same_v<T, double>) {
    return FormatDouble(value);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return NeedsQuotes(value) ? Cat({"\"", value, "\""}) : value;
  } else if constexpr (NamedEnum<T>) {
    return std::string(EnumToName(value));
  } else if constexpr (IsEigenVector<T>::value || IsStdArray<T>::value || IsStdVector<T>::value) {
    if constexpr (IsStructVector<T, KeyLister>::value) {
      return value.empty() ? "[]" : Cat({"[", std::to_string(value.size()), " entries]"});
    } else {
      std::string text = "[";
      for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(value.size()); ++i) {
        if (i > 0) text += ", ";
        text += DefaultText(value[i]);
      }
      return text + "]";
    }
  } else {
    return "";
  }
}

}  // namespace detail
}  // namespace hector::io
