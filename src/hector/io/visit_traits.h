// Type traits shared by the config archives (YAML reader and writer, --set overrides, key
// listing): which field types the Visit convention (common/visit.h) supports and how they are
// named in messages. No yaml-cpp here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hector/common/visit.h"

namespace hector::io {
namespace detail {

/// Concatenates parts (avoids `"literal" + std::string&&`, which trips GCC 12's -Wrestrict).
inline std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  std::size_t size = 0;
  for (std::string_view p : parts) size += p.size();
  out.reserve(size);
  for (std::string_view p : parts) out.append(p);
  return out;
}

}  // namespace detail

/// A struct with `template <class Archive> void Visit(Archive*)` usable with archive A.
template <typename T, typename A>
concept VisitableBy = requires(T& t, A* a) { t.Visit(a); };

template <typename T>
struct IsStdVector : std::false_type {};
template <typename T, typename Alloc>
struct IsStdVector<std::vector<T, Alloc>> : std::true_type {};

template <typename T>
struct IsStdArray : std::false_type {};
template <typename T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};

template <typename T>
struct IsStdOptional : std::false_type {};
template <typename T>
struct IsStdOptional<std::optional<T>> : std::true_type {};

/// std::vector whose elements are structs visitable by archive A (lists of mappings).
template <typename T, typename A>
struct IsStructVector : std::false_type {};
template <typename T, typename Alloc, typename A>
  requires VisitableBy<T, A>
struct IsStructVector<std::vector<T, Alloc>, A> : std::true_type {};

/// Eigen column vectors of doubles (fixed size, or Eigen::VectorXd with any length).
template <typename T>
struct IsEigenVector : std::false_type {};
template <int Rows, int Options, int MaxRows>
struct IsEigenVector<Eigen::Matrix<double, Rows, 1, Options, MaxRows, 1>> : std::true_type {};

/// The names of a named enum, in its table's order.
template <NamedEnum E>
std::vector<std::string> EnumNameList() {
  std::vector<std::string> names;
  for (const EnumName<E>& entry : EnumNames(E{})) names.emplace_back(entry.name);
  return names;
}

/// The names a field of type T accepts (a named enum, or an optional, array or vector of one);
/// empty for every other type.
template <typename T>
std::vector<std::string> AllowedNames() {
  if constexpr (NamedEnum<T>) {
    return EnumNameList<T>();
  } else if constexpr (IsStdOptional<T>::value || IsStdArray<T>::value || IsStdVector<T>::value) {
    return AllowedNames<typename T::value_type>();
  } else {
    return {};
  }
}

/// Short human name of a field type, used in `--help`, errors and scenarios/README.md:
/// "bool", "int", "number", "string", "choice" (a named enum), "number[3]", "list of number",
/// "mapping", "number or none".
template <typename T>
std::string TypeName() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (NamedEnum<T>) {
    return "choice";
  } else if constexpr (std::is_same_v<T, int>) {
    return "int";
  } else if constexpr (std::is_same_v<T, double>) {
    return "number";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "string";
  } else if constexpr (IsEigenVector<T>::value) {
    if constexpr (T::RowsAtCompileTime == Eigen::Dynamic) {
      return "list of number";
    } else {
      return detail::Cat({"number[", std::to_string(T::RowsAtCompileTime), "]"});
    }
  } else if constexpr (IsStdArray<T>::value) {
    return detail::Cat(
        {TypeName<typename T::value_type>(), "[", std::to_string(std::tuple_size_v<T>), "]"});
  } else if constexpr (IsStdVector<T>::value) {
    return detail::Cat({"list of ", TypeName<typename T::value_type>()});
  } else if constexpr (IsStdOptional<T>::value) {
    return detail::Cat({TypeName<typename T::value_type>(), " or none"});
  } else {
    return "mapping";
  }
}

}  // namespace hector::io
