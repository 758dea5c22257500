// Options a module owns, carried through FrameOptions by type (engine/module_options.hpp).
#include "engine/module_options.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

struct FirstOptions {
  bool enabled = true;
  int level = 3;
};
struct SecondOptions {
  float scale = 1.5f;
};

TEST(ModuleOptions, UnsetTypesReadAsTheirDefaults) {
  const ModuleOptions options;
  EXPECT_TRUE(options.get<FirstOptions>().enabled);
  EXPECT_EQ(options.get<FirstOptions>().level, 3);
  EXPECT_FLOAT_EQ(options.get<SecondOptions>().scale, 1.5f);
}

TEST(ModuleOptions, EachTypeKeepsItsOwnValueAndSetReplaces) {
  ModuleOptions options;
  options.set(FirstOptions{false, 7});
  options.set(SecondOptions{2.0f});
  EXPECT_FALSE(options.get<FirstOptions>().enabled);
  EXPECT_EQ(options.get<FirstOptions>().level, 7);
  EXPECT_FLOAT_EQ(options.get<SecondOptions>().scale, 2.0f);
  options.set(FirstOptions{true, 1});
  EXPECT_EQ(options.get<FirstOptions>().level, 1);
  EXPECT_FLOAT_EQ(options.get<SecondOptions>().scale, 2.0f);
}

TEST(ModuleOptions, CopiesAreIndependentAfterASet) {
  ModuleOptions a;
  a.set(FirstOptions{false, 2});
  ModuleOptions b = a;
  b.set(FirstOptions{true, 9});
  EXPECT_EQ(a.get<FirstOptions>().level, 2);
  EXPECT_EQ(b.get<FirstOptions>().level, 9);
}

}  // namespace
}  // namespace polis
