#include <gtest/gtest.h>
TEST(RuntimePlaceholder, Builds) { EXPECT_EQ(1 + 1, 2); }
