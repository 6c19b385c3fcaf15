// Field-visiting convention for config structs (STYLE.md section 8, DR Serialize/Visit).
//
// Every config struct lists its fields once:
//
//   struct MpcConfig {
//     int horizon = 10;          // prediction steps
//     double dt = 0.04;          // s, MPC step
//     Vec3 gains = Vec3::Zero(); // fixed-size Eigen vectors are YAML sequences
//     template <typename Archive>
//     void Visit(Archive* a) {
//       a->Visit("horizon", &horizon, "prediction steps", Range{1, 100});
//       a->Visit("dt", &dt, "MPC step [s]", Range{1e-3, 0.2});
//       a->Visit("gains", &gains, "swing PD gains");
//     }
//   };
//
// Archives (in io/: YAML reader, YAML writer, --set override, --help printer) implement
//   template <class T> void Visit(const char* name, T* field, const char* doc = "",
//                                 Range range = {});
// for T = bool, int, double, std::string, fixed-size Eigen vectors, std::array<double, N>,
// std::vector of any of these or of visitable structs, and nested visitable structs.
// A field with Choices accepts only the listed strings: pass Choices{{"a", "b"}} (double
// braces: the member is an initializer_list). Required keys use
//   a->VisitRequired(name, field, doc, range);   // same overloads; absent key -> ConfigError
#pragma once

#include <initializer_list>
#include <limits>
#include <string_view>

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

/// Allowed values of a string field (pass as the range argument: Choices{{"a", "b"}}).
struct Choices {
  std::initializer_list<std::string_view> values;
};

}  // namespace hector
