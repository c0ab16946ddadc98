// SPDX-License-Identifier: BSD-3-Clause
// The DESIGN.md section 5 error measures of a rendered frame against a reference, per pixel
// distances along the pixels' rays. Plain C++: the window-less caster tests, the rendering
// tests and the benchmarks share them.
#ifndef FiberDepthErrors_h
#define FiberDepthErrors_h

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

namespace fibertest
{
/**
 * DESIGN.md section 5 error measures, rendered vs reference distances (world units ->
 * voxels). One refinement of the definitions: a pixel whose rendered hit lies more than
 * WrongSurfaceVoxels (1 voxel) from the reference hit has stepped over the reference's first
 * surface and hit another one behind it (or in front of it). It counts as a missed pixel
 * (and separately in WrongSurfaceFraction), not in the depth errors, which measure how
 * exactly a found surface is located.
 */
struct DepthErrors
{
  double RmsVoxels = 0.0;
  double P99Voxels = 0.0;
  double MissedFraction = 0.0; // includes WrongSurfaceFraction
  double FalseFraction = 0.0;
  double WrongSurfaceFraction = 0.0;
  std::size_t ReferenceHits = 0;
};
constexpr double WrongSurfaceVoxels = 1.0;

inline void Report(const std::string& what, const DepthErrors& e)
{
  std::cout << what << ": rms_depth_err_vox " << e.RmsVoxels << " p99_depth_err_vox " << e.P99Voxels
            << " missed_px_frac " << e.MissedFraction << " (wrong surface "
            << e.WrongSurfaceFraction << ") false_px_frac " << e.FalseFraction << " reference_hits "
            << e.ReferenceHits << std::endl;
}

inline DepthErrors CompareDepths(
  const std::vector<double>& rendered, const std::vector<double>& reference, double voxel)
{
  DepthErrors e;
  std::vector<double> errors;
  std::size_t missed = 0, falseHits = 0, wrongSurface = 0;
  for (std::size_t i = 0; i < reference.size(); ++i)
  {
    const bool refHit = std::isfinite(reference[i]);
    const bool gotHit = std::isfinite(rendered[i]);
    e.ReferenceHits += refHit;
    missed += refHit && !gotHit;
    falseHits += gotHit && !refHit;
    if (refHit && gotHit)
    {
      const double error = std::abs(rendered[i] - reference[i]) / voxel;
      if (error > WrongSurfaceVoxels)
      {
        ++wrongSurface;
        ++missed;
      }
      else
      {
        errors.push_back(error);
      }
    }
  }
  double sum = 0.0;
  for (double x : errors)
  {
    sum += x * x;
  }
  e.RmsVoxels = errors.empty() ? 0.0 : std::sqrt(sum / errors.size());
  if (!errors.empty())
  {
    std::sort(errors.begin(), errors.end());
    e.P99Voxels = errors[static_cast<std::size_t>(0.99 * (errors.size() - 1))];
  }
  const double hits = std::max<std::size_t>(1, e.ReferenceHits);
  e.MissedFraction = missed / hits;
  e.FalseFraction = falseHits / hits;
  e.WrongSurfaceFraction = wrongSurface / hits;
  return e;
}
}

#endif
