#include "hector/io/key_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/test_configs.h"

namespace hector::io {
namespace {

using ::testing::HasSubstr;

const KeyInfo* Find(const std::vector<KeyInfo>& keys, const std::string& key) {
  for (const KeyInfo& k : keys) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

TEST(KeyListTest, ListsEveryKeyWithTypeDefaultRangeAndDoc) {
  const std::vector<KeyInfo> keys = ListKeys(test::Root{});
  const KeyInfo* horizon = Find(keys, "mpc.horizon");
  ASSERT_NE(horizon, nullptr);
  EXPECT_EQ(horizon->type, "int");
  EXPECT_EQ(horizon->default_text, "10");
  EXPECT_EQ(horizon->allowed, "[1, 100]");
  EXPECT_EQ(horizon->doc, "prediction steps");

  // a choice: its enum's names are the allowed values, the default is a name
  const KeyInfo* solver = Find(keys, "mpc.solver");
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(solver->type, "choice");
  EXPECT_EQ(solver->default_text, "riccati");
  EXPECT_EQ(solver->allowed, "dense | riccati");
  const KeyInfo* fallbacks = Find(keys, "fallbacks");
  ASSERT_NE(fallbacks, nullptr);
  EXPECT_EQ(fallbacks->type, "list of choice");
  EXPECT_EQ(fallbacks->default_text, "[riccati]");
  EXPECT_EQ(fallbacks->allowed, "dense | riccati");

  const KeyInfo* q = Find(keys, "mpc.weights.q");
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(q->type, "number[3]");
  EXPECT_EQ(q->default_text, "[1, 2, 3]");
  EXPECT_EQ(q->allowed, "[0, 1.0e+06]");

  const KeyInfo* mpc = Find(keys, "mpc");
  ASSERT_NE(mpc, nullptr);
  EXPECT_TRUE(mpc->section);
  EXPECT_EQ(mpc->type, "mapping");

  const KeyInfo* steps = Find(keys, "steps");
  ASSERT_NE(steps, nullptr);
  EXPECT_EQ(steps->type, "list of mapping");
  const KeyInfo* step_t = Find(keys, "steps[].t");
  ASSERT_NE(step_t, nullptr);
  EXPECT_TRUE(step_t->required);
  const KeyInfo* gait = Find(keys, "steps[].gait");
  ASSERT_NE(gait, nullptr);
  EXPECT_EQ(gait->type, "choice or none");
  EXPECT_EQ(gait->default_text, "none");
  EXPECT_EQ(gait->allowed, "stand | walk | off");

  const KeyInfo* limit = Find(keys, "limit");
  ASSERT_NE(limit, nullptr);
  EXPECT_EQ(limit->type, "number or none");
  EXPECT_EQ(limit->default_text, "none");
  EXPECT_EQ(limit->allowed, ">= 0");

  EXPECT_TRUE(Find(keys, "duration_s")->required);
  EXPECT_EQ(Find(keys, "points")->type, "list of number[3]");
  EXPECT_EQ(Find(keys, "window")->type, "number[2]");
  EXPECT_EQ(Find(keys, "free")->type, "list of number");
}

TEST(KeyListTest, PrefixAndFormatting) {
  const std::vector<KeyInfo> keys = ListKeys(test::Mpc{}, "mpc");
  EXPECT_EQ(keys.front().key, "mpc.horizon");
  const std::string table = FormatKeyTable(keys);
  EXPECT_THAT(table, HasSubstr("mpc.horizon"));
  EXPECT_THAT(table, HasSubstr("{[1, 100]} prediction steps"));
  const std::string markdown = FormatKeyMarkdown(keys);
  EXPECT_THAT(markdown, HasSubstr("| `mpc.horizon` | int | `10` | [1, 100] | prediction steps |"));
  EXPECT_THAT(markdown, HasSubstr("| `mpc.solver` | choice | `riccati` | dense \\| riccati | QP solver |"));
  EXPECT_THAT(table, HasSubstr("{dense | riccati} QP solver"));
}

}  // namespace
}  // namespace hector::io
