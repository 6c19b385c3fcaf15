// The named-enum convention of common/visit.h: name tables found by argument-dependent lookup,
// EnumToName / EnumFromName, and the NamedEnum concept the config archives dispatch on.
#include "hector/common/visit.h"

#include <gtest/gtest.h>

#include <span>
#include <string_view>

namespace hector {
namespace demo {

enum class Color { kRed, kGreenBlue };
inline constexpr EnumName<Color> kColorNames[] = {{Color::kRed, "red"},
                                                  {Color::kGreenBlue, "green_blue"}};
constexpr std::span<const EnumName<Color>> EnumNames(Color) { return kColorNames; }

enum class Unnamed { kA, kB };  // no name table: not a choice

}  // namespace demo
namespace {

using demo::Color;

static_assert(NamedEnum<Color>);
static_assert(!NamedEnum<demo::Unnamed>);
static_assert(!NamedEnum<int>);
// the conversions are constexpr: usable in static tables and without allocation at run time
static_assert(EnumToName(Color::kGreenBlue) == "green_blue");
static_assert(EnumFromName<Color>("red") == Color::kRed);
static_assert(!EnumFromName<Color>("Red").has_value());

TEST(VisitTest, NamesRoundTripForEveryValue) {
  for (const EnumName<Color>& entry : demo::kColorNames) {
    EXPECT_EQ(EnumToName(entry.value), entry.name);
    ASSERT_TRUE(EnumFromName<Color>(entry.name).has_value());
    EXPECT_EQ(*EnumFromName<Color>(entry.name), entry.value);
  }
}

TEST(VisitTest, UnknownNamesAndValues) {
  EXPECT_FALSE(EnumFromName<Color>("").has_value());
  EXPECT_FALSE(EnumFromName<Color>("green").has_value());
  EXPECT_FALSE(EnumFromName<Color>("red ").has_value());
  // a value outside the table (cast from an int) has no name
  EXPECT_EQ(EnumToName(static_cast<Color>(7)), std::string_view());
}

}  // namespace
}  // namespace hector
