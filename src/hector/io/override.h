// Command-line overrides (`--set key=value`, STYLE.md section 8): any key of a visitable struct
// can be set by its dotted path. The value is parsed as YAML, so scalars and flow collections
// both work:
//   --set mpc.horizon=50            --set command.gains=[1,2,3]
//   --set commands[1].vx=0.3        --set commands.1.vx=0.3      (list elements by index;
//                                                                 index == size appends)
//   --set pass.max_com_drift=null   (optional fields: null or ~ clears)
// The same validation as files applies (types, Range, enum names, lengths); errors are ConfigError
// with the source ("--set") as the file, line 0 and the key as written.
//
// Usage:
//   io::ApplyOverride("mpc.horizon=50", &root);
//   io::ApplyOverrides(cli_set_values, &root);
#pragma once

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hector/common/error.h"
#include "hector/common/visit.h"
#include "hector/io/visit_traits.h"
#include "hector/io/yaml_reader.h"
#include "hector/io/yaml_util.h"

namespace hector::io {
namespace detail {

/// One step of an override path: a field name or a list index.
struct PathStep {
  std::string name;  // empty for an index step
  std::size_t index = 0;
  bool is_index() const { return name.empty(); }
};

/// Splits "a.b[2].c" or "a.b.2.c" into steps; returns false on malformed paths.
bool ParseOverridePath(std::string_view path, std::vector<PathStep>* steps);

/// Text of steps [0, n) in the dotted form used in messages ("a.b[2]").
std::string PathText(const std::vector<PathStep>& steps, std::size_t n);

/// Shared state of one override walk.
struct OverrideState {
  std::vector<PathStep> steps;
  YAML::Node value;
  std::string raw_value;  // the text after '=', used verbatim for string fields
  std::string full_key;   // as written by the user
  ReadContext ctx;
};

template <typename T>
void ApplyAt(T* field, std::size_t depth, const Range& range, const OverrideState& state);

/// Archive matching one path step against the fields a struct visits.
class OverrideArchive {
 public:
  OverrideArchive(std::size_t depth, const OverrideState* state) : depth_(depth), state_(state) {}

  template <typename T>
  void Visit(const char* name, T* field, const char* doc = "", Range range = {}) {
    Match(name, field, range);
  }
  template <typename T>
  void VisitRequired(const char* name, T* field, const char* doc = "", Range range = {}) {
    Match(name, field, range);
  }

  bool matched() const { return matched_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  template <typename T>
  void Match(const char* name, T* field, const Range& range) {
    names_.emplace_back(name);
    if (matched_ || state_->steps[depth_].name != name) return;
    matched_ = true;
    ApplyAt(field, depth_ + 1, range, *state_);
  }

  std::size_t depth_;
  const OverrideState* state_;
  bool matched_ = false;
  std::vector<std::string> names_;
};

[[noreturn]] inline void FailOverride(const OverrideState& state, const std::string& reason) {
  throw ConfigError(state.ctx.file, 0, state.full_key, reason);
}

template <typename T>
void ApplyAt(T* field, std::size_t depth, const Range& range, const OverrideState& state) {
  const std::string here = PathText(state.steps, depth);
  if (depth == state.steps.size()) {
    // leaf: strings take the raw text unless it is a plain or quoted YAML scalar
    if constexpr (std::is_same_v<T, std::string>) {
      if (!state.value.IsScalar()) {
        ReadValue(YAML::Node(state.raw_value), field, here, range, state.ctx);
        return;
      }
    }
    ReadValue(state.value, field, here, range, state.ctx);
    return;
  }
  const PathStep& step = state.steps[depth];
  if constexpr (IsStdOptional<T>::value) {
    if (!field->has_value()) field->emplace();
    ApplyAt(&**field, depth, range, state);
  } else if constexpr (VisitableBy<T, OverrideArchive>) {
    if (step.is_index()) FailOverride(state, "'" + here + "' is a mapping, not a list");
    OverrideArchive archive(depth, &state);
    field->Visit(&archive);
    if (!archive.matched()) {
      std::string reason = "unknown key '" + step.name + "' in '" + here + "'";
      if (here.empty()) reason = "unknown key";
      const std::string hint = ClosestName(step.name, archive.names());
      if (!hint.empty()) reason += " (did you mean '" + hint + "'?)";
      FailOverride(state, reason);
    }
  } else if constexpr (IsStdVector<T>::value) {
    if (!step.is_index()) FailOverride(state, "'" + here + "' is a list, use an index");
    if (step.index > field->size()) {
      FailOverride(state, Cat({"index ", std::to_string(step.index), " out of range: '", here,
                               "' has ", std::to_string(field->size()), " elements"}));
    }
    // validate on a copy so a bad value leaves the list unchanged
    T updated = *field;
    if (step.index == updated.size()) updated.emplace_back();
    ApplyAt(&updated[step.index], depth + 1, range, state);
    *field = std::move(updated);
  } else if constexpr (IsStdArray<T>::value || IsEigenVector<T>::value) {
    const std::size_t size = static_cast<std::size_t>(field->size());
    if (!step.is_index()) FailOverride(state, "'" + here + "' is a list, use an index");
    if (step.index >= size) {
      FailOverride(state, Cat({"index ", std::to_string(step.index), " out of range: '", here,
                               "' has ", std::to_string(size), " elements"}));
    }
    ApplyAt(&(*field)[step.index], depth + 1, range, state);
  } else {
    FailOverride(state, Cat({"'", here, "' is a ", TypeName<T>(), ", it has no sub-keys"}));
  }
}

/// Splits "key=value"; false when there is no '=' or the key is empty.
bool SplitAssignment(std::string_view assignment, std::string* key, std::string* value);

}  // namespace detail

/// Applies one "dotted.key=value" override to *root. source names the origin in errors
/// (the CLI flag, "--set", or a file:line of an overrides list).
template <typename T>
void ApplyOverride(std::string_view assignment, T* root, std::string_view source = "--set") {
  detail::OverrideState state;
  state.ctx.file = std::string(source);
  state.ctx.options.report_lines = false;
  state.ctx.options.check_required = false;
  std::string key;
  if (!detail::SplitAssignment(assignment, &key, &state.raw_value)) {
    throw ConfigError(std::string(source), 0, std::string(assignment),
                      "expected key=value, e.g. mpc.horizon=50");
  }
  state.full_key = key;
  if (!detail::ParseOverridePath(key, &state.steps)) {
    throw ConfigError(std::string(source), 0, key, "malformed key path");
  }
  try {
    state.value = state.raw_value.empty() ? YAML::Node(std::string()) : YAML::Load(state.raw_value);
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string(source), 0, key,
                      detail::Cat({"cannot parse value '", state.raw_value, "': ", e.msg}));
  }
  detail::ApplyAt(root, 0, Range{}, state);
}

/// Applies overrides in order (later ones win).
template <typename T>
void ApplyOverrides(const std::vector<std::string>& assignments, T* root,
                    std::string_view source = "--set") {
  for (const std::string& a : assignments) ApplyOverride(a, root, source);
}

}  // namespace hector::io
