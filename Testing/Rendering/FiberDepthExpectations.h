// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberDepthExpectations.h
 * @brief The depth-accuracy check the rendering tests share: compare a rendered depth image
 * with a reference (DESIGN.md section 5 measures), print the measures, and expect them within
 * the test's limits. GoogleTest only (FiberRenderHelpers.h, which the benchmark uses too, has
 * no test framework in it).
 */
#ifndef FiberDepthExpectations_h
#define FiberDepthExpectations_h

#include "FiberRenderHelpers.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fibertest
{
/**
 * CompareDepths, Report and the expectations every accuracy test makes: the rms depth error
 * at most `maxRmsVoxels`, missed + false pixels at most `maxIncomplete` of the reference's
 * hits, and (when `minimumHits` > 0) more than `minimumHits` reference hits, so that a test
 * cannot pass on an empty image. Returns the measures for further checks.
 */
inline DepthErrors ExpectDepthAccuracy(const std::string& what, const std::vector<double>& rendered,
  const std::vector<double>& reference, double voxel, double maxRmsVoxels, double maxIncomplete,
  std::size_t minimumHits = 0)
{
  const DepthErrors e = CompareDepths(rendered, reference, voxel);
  Report(what, e);
  if (minimumHits > 0)
  {
    EXPECT_GT(e.ReferenceHits, minimumHits) << what;
  }
  EXPECT_LE(e.RmsVoxels, maxRmsVoxels) << what;
  EXPECT_LE(e.MissedFraction + e.FalseFraction, maxIncomplete) << what;
  return e;
}
}

#endif
