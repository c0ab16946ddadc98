// SPDX-License-Identifier: BSD-3-Clause
// The differential fuzzer's quick seed range (CI) and the seeds that once found bugs
// (FiberCasterFuzz.h says what a seed draws and what is checked; TESTING.md has the long run).
#include "FiberCasterFuzz.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

namespace
{
void ExpectClean(std::uint32_t seed)
{
  fiberfuzz::Result result = fiberfuzz::Run(fiberfuzz::Draw(seed));
  fiberfuzz::Check(result);
  for (const std::string& violation : result.Violations)
  {
    ADD_FAILURE() << result.Scene.Describe() << ": " << violation;
  }
}
}

TEST(CasterFuzz, QuickSeedRange)
{
  // FIBERSURFACES_FUZZ_SEEDS=N runs seeds 1..N instead (the long run: the program
  // FiberCasterFuzz, which also survives crashes and hangs).
  const char* seeds = std::getenv("FIBERSURFACES_FUZZ_SEEDS");
  const std::uint32_t last =
    seeds ? static_cast<std::uint32_t>(std::strtoul(seeds, nullptr, 10)) : 100u;
  for (std::uint32_t seed = 1; seed <= last; ++seed)
  {
    ExpectClean(seed);
  }
}

TEST(CasterFuzz, SeedsThatFoundBugs)
{
  // Each of these failed on the code before the fixes of issue 20 (TESTING.md, "The
  // differential fuzzer"): a constant field scaled by 1e-30, whose polygons collapse onto the
  // data in normalised range space, made guaranteed steps crawl (69, 123, 137, 196, 211, 294:
  // 4 to 182 million samples for 32 x 32 pixels) and, for open polylines lying on the data,
  // drew nothing (110, 234, both at once); a 1000-vertex polygon beside others switched off
  // their exact distances (76: 1.6 % missed against the closed form).
  for (const std::uint32_t seed : { 69u, 76u, 110u, 123u, 137u, 196u, 211u, 234u, 294u })
  {
    ExpectClean(seed);
  }
}
