// The examples' bounds helper (Examples/PostFXBounds.h), which the scenes,
// the benchmarks and the viewer frame meshes and volumes with.
#include "PostFXBounds.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(PostFXBounds, SizeIsTheLargestSide)
{
  const double bounds[6] = { -1.0, 2.0, 0.0, 0.5, 10.0, 14.0 };
  EXPECT_DOUBLE_EQ(PostFXDemo::BoundsSize(bounds), 4.0);
}

TEST(PostFXBounds, SizeOfAPointStaysPositive)
{
  const double bounds[6] = { 1.0, 1.0, 2.0, 2.0, 3.0, 3.0 };
  EXPECT_GT(PostFXDemo::BoundsSize(bounds), 0.0);
}

TEST(PostFXBounds, Diagonal)
{
  const double bounds[6] = { 0.0, 1.0, 0.0, 2.0, 0.0, 2.0 };
  EXPECT_DOUBLE_EQ(PostFXDemo::BoundsDiagonal(bounds), 3.0);
  // VTK's uninitialized bounds (min above max) have no diagonal.
  const double empty[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
  EXPECT_EQ(PostFXDemo::BoundsDiagonal(empty), 0.0);
}

TEST(PostFXBounds, Center)
{
  const double bounds[6] = { -1.0, 3.0, 0.0, 0.5, 10.0, 14.0 };
  double center[3];
  PostFXDemo::BoundsCenter(bounds, center);
  EXPECT_DOUBLE_EQ(center[0], 1.0);
  EXPECT_DOUBLE_EQ(center[1], 0.25);
  EXPECT_DOUBLE_EQ(center[2], 12.0);
}
