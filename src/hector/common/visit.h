// Field-visiting convention for config structs (STYLE.md section 8, DR Serialize/Visit).
//
// Every config struct lists its fields once:
//
//   struct MpcConfig {
//     int horizon = 10;                       // prediction steps
//     double dt = 0.04;                       // s, MPC step
//     MpcSolver solver = MpcSolver::kDense;   // a choice: an enum with a name table (below)
//     Vec3 gains = Vec3::Zero();              // fixed-size Eigen vectors are YAML sequences
//     template <typename Archive>
//     void Visit(Archive* a) {
//       a->Visit("horizon", &horizon, "prediction steps", Range{1, 100});
//       a->Visit("dt", &dt, "MPC step [s]", Range{1e-3, 0.2});
//       a->Visit("solver", &solver, "QP form and solver");
//       a->Visit("gains", &gains, "swing PD gains");
//     }
//   };
//
// Archives (in io/: YAML reader, YAML writer, --set override, --help printer) implement
//   template <class T> void Visit(const char* name, T* field, const char* doc = "",
//                                 Range range = {});
// for T = bool, int, double, std::string, named enums, fixed-size Eigen vectors,
// std::array<T, N>, std::optional<T>, std::vector of any of these or of visitable structs, and
// nested visitable structs. Required keys use
//   a->VisitRequired(name, field, doc, range);   // same overloads; absent key -> ConfigError
//
// Choices are enums, never strings: a field with a fixed set of values is an `enum class`
// whose name table is found by argument-dependent lookup, declared next to the enum:
//
//   enum class MpcSolver { kDense, kRiccati };
//   inline constexpr EnumName<MpcSolver> kMpcSolverNames[] = {
//       {MpcSolver::kDense, "dense"}, {MpcSolver::kRiccati, "riccati"}};
//   constexpr std::span<const EnumName<MpcSolver>> EnumNames(MpcSolver) {
//     return kMpcSolverNames;
//   }
//
// The archives read and write the names (an unknown name is a ConfigError listing the valid
// ones), and the key listing shows them as the allowed values. Code compares the enum values;
// EnumToName() and EnumFromName() convert at the edges (logs, file names, CLI), without
// allocating.
#pragma once

#include <concepts>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

namespace hector {

/// Allowed closed interval of a numeric field (applied to each element of vectors).
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool Contains(double v) const { return v >= lo && v <= hi; }
  bool bounded() const {
    return lo != -std::numeric_limits<double>::infinity() ||
           hi != std::numeric_limits<double>::infinity();
  }
};

/// One entry of an enum's name table: a value and its name in YAML, on the command line and in
/// logs (lowercase snake_case).
template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

/// An enum with a name table: `EnumNames(E{})`, found by argument-dependent lookup in E's
/// namespace, returns every value once, in declaration order (see the file comment).
template <typename E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { EnumNames(e) } -> std::convertible_to<std::span<const EnumName<E>>>;
};

/// The name of value, or "" if the table does not list it (a value cast from an int).
template <NamedEnum E>
constexpr std::string_view EnumToName(E value) {
  for (const EnumName<E>& entry : EnumNames(E{})) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

/// The value called name, or nullopt for a name the table does not list.
template <NamedEnum E>
constexpr std::optional<E> EnumFromName(std::string_view name) {
  for (const EnumName<E>& entry : EnumNames(E{})) {
    if (entry.name == name) return entry.value;
  }
  return std::nullopt;
}

}  // namespace hector
