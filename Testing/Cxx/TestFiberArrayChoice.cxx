// SPDX-License-Identifier: BSD-3-Clause
// The arrays a fiber surface uses when none, or the same one twice, are named.
#include "FiberArrayChoice.h"

#include <gtest/gtest.h>

using fibersurfaces::ChooseFiberArrays;

TEST(ArrayChoice, EmptyNamesTakeTheFirstTwoArrays)
{
  std::string names[2];
  ChooseFiberArrays({ "a", "b", "c" }, names);
  EXPECT_EQ(names[0], "a");
  EXPECT_EQ(names[1], "b");
}

TEST(ArrayChoice, NamedArraysAreKeptAndTheSameTwiceMovesTheSecond)
{
  std::string named[2] = { "c", "a" };
  ChooseFiberArrays({ "a", "b", "c" }, named);
  EXPECT_EQ(named[0], "c");
  EXPECT_EQ(named[1], "a");

  std::string same[2] = { "b", "b" }; // ParaView's domain default for both properties
  ChooseFiberArrays({ "a", "b", "c" }, same);
  EXPECT_EQ(same[0], "b");
  EXPECT_EQ(same[1], "a");

  std::string onlySecond[2] = { "", "a" };
  ChooseFiberArrays({ "a", "b" }, onlySecond);
  EXPECT_EQ(onlySecond[0], "b");
  EXPECT_EQ(onlySecond[1], "a");
}

TEST(ArrayChoice, OneFieldIsUsedTwiceAndNoneLeavesNamesEmpty)
{
  std::string one[2] = { "only", "only" };
  ChooseFiberArrays({ "only" }, one);
  EXPECT_EQ(one[0], "only");
  EXPECT_EQ(one[1], "only");

  std::string fromNothing[2];
  ChooseFiberArrays({ "only" }, fromNothing);
  EXPECT_EQ(fromNothing[0], "only");
  EXPECT_EQ(fromNothing[1], "");

  std::string none[2];
  ChooseFiberArrays({}, none);
  EXPECT_EQ(none[0], "");
  EXPECT_EQ(none[1], "");
}
