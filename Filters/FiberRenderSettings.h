// SPDX-License-Identifier: BSD-3-Clause
/**
 * The settings of a fiber surface frame, in one plain struct: what vtkFiberSurfaceVolumeMapper
 * holds, the block mapper copies in one assignment, both backends read (the GLSL as uniforms
 * and defines, FiberRayCaster through its Settings, which extend this one), and PrintSelf
 * prints. Each limit is a constant here, once: the mapper clamps with Clamped(), the
 * ParaView XML domains carry the same numbers (Filters.RenderSettings checks them against
 * Plugin/FiberSurfaceRepresentation.xml) and the warnings quote them.
 *
 * Plain C++ (no OpenGL): the tests and the CPU backend use it without a window.
 */
#ifndef FiberRenderSettings_h
#define FiberRenderSettings_h

#include "vtkIndent.h"

#include <algorithm>
#include <ostream>

namespace fibersurfaces
{
/// The reconstruction filter of the two fields, for the mapper, both backends and the
/// reference tracer. The values are the mapper's LINEAR / CUBIC_BSPLINE and the ParaView
/// property's FiberInterpolation.
enum class FiberInterpolation : int
{
  Linear = 0,      ///< trilinear, clamped at the border
  CubicBSpline = 1 ///< uniform cubic B-spline (approximating, C2) with clamped indices
};

/// Where frames are ray cast; the values are the mapper's BACKEND_* and the property's.
enum class FiberBackend : int
{
  Auto = 0, ///< the CPU on a software rasteriser, else the GPU
  GPU = 1,  ///< the GLSL in VTK's ray caster
  CPU = 2   ///< FiberRayCaster
};

struct FiberRenderSettings
{
  ///@{
  /// Limits, in voxels where a length.
  static constexpr double MinimumSegmentSize = 1e-3;
  static constexpr double MaximumSegmentSize = 64.0;
  static constexpr int MaximumRefinementIterations = 32;
  static constexpr double SmallestMinimumStep = 1e-6;
  static constexpr double LargestMinimumStep = 1.0;
  static constexpr int MaximumMacrocellSize = 64;
  static constexpr int MaximumSubsamplingFactor = 8;
  static constexpr double MaximumInteractiveFrameTime = 10.0; // seconds
  ///@}

  ///@{
  /// Defaults that other structs share (FiberRayMarch.h's MarchPolicy).
  static constexpr double DefaultSegmentSize = 0.25;
  static constexpr int DefaultRefinementIterations = 6;
  static constexpr double DefaultMinimumStep = 1e-4;
  static constexpr double DefaultInteractiveFrameTime = 0.04; // seconds: 25 frames/s
  /// Both backends' secant refinement stops once the bracket is shorter than this (voxels):
  /// the crossing is then within 1e-4 voxel of the hit, far below a pixel at any zoom that
  /// shows voxels as more than 1e-3 of the view.
  static constexpr double RefinementTolerance = 1e-4;
  ///@}

  /// March segment (fixed steps), voxels.
  double SegmentSize = DefaultSegmentSize;
  /// Secant/bisection steps per bracket.
  int RefinementIterations = DefaultRefinementIterations;
  /// Skip macrocells no polygon boundary can cross.
  bool SkipEmptySpace = true;
  /// Range-space sphere tracing instead of fixed segments (DESIGN.md section 6).
  bool GuaranteedHits = false;
  /// The guaranteed mode's smallest step, voxels.
  double MinimumStep = DefaultMinimumStep;
  /// Exact distances from the polygon vertices (false: the SDF planes alone).
  bool ExactDistance = true;
  FiberInterpolation Interpolation = FiberInterpolation::Linear;
  /// GLSL only: trilinear from 8 texel fetches instead of the texture unit's filtering.
  bool ManualTrilinear = false;
  /// Voxels per macrocell edge.
  int MacrocellSize = 8;
  FiberBackend Backend = FiberBackend::Auto;
  /// Interactive renders at reduced resolution; factor 0: adaptive.
  bool InteractiveSubsampling = true;
  int InteractiveSubsamplingFactor = 0;
  /// The adaptive factor's longest frame, seconds (0: the allocated render time alone).
  double InteractiveFrameTime = DefaultInteractiveFrameTime;
  /// CPU backend, still frames with fixed steps: trace every fourth pixel in x and y first,
  /// and fill a pixel between traced ones that hit the same polygon opaquely, close together
  /// and alike in colour, with their mean (FiberRayCaster.cxx RenderBetweenHits). Not the same
  /// frame: 1.6-2.9x faster where a surface fills a megapixel view, with 0-0.07 % of the
  /// pixels off by more than 8 levels (BENCHMARKS.md). Off by default.
  bool InterpolateBetweenHits = false;

  /// Every value within its limits (NaN lengths become the defaults).
  FiberRenderSettings Clamped() const
  {
    FiberRenderSettings s = *this;
    const FiberRenderSettings defaults;
    const auto clamp = [](double v, double lo, double hi, double fallback) {
      return v == v ? std::min(hi, std::max(lo, v)) : fallback;
    };
    s.SegmentSize =
      clamp(s.SegmentSize, MinimumSegmentSize, MaximumSegmentSize, defaults.SegmentSize);
    s.RefinementIterations =
      std::min(MaximumRefinementIterations, std::max(0, s.RefinementIterations));
    s.MinimumStep =
      clamp(s.MinimumStep, SmallestMinimumStep, LargestMinimumStep, defaults.MinimumStep);
    s.Interpolation = s.Interpolation == FiberInterpolation::CubicBSpline
      ? FiberInterpolation::CubicBSpline
      : FiberInterpolation::Linear;
    s.MacrocellSize = std::min(MaximumMacrocellSize, std::max(1, s.MacrocellSize));
    const int backend = static_cast<int>(s.Backend);
    s.Backend = backend >= 0 && backend <= 2 ? s.Backend : FiberBackend::Auto;
    s.InteractiveSubsamplingFactor =
      std::min(MaximumSubsamplingFactor, std::max(0, s.InteractiveSubsamplingFactor));
    s.InteractiveFrameTime = clamp(
      s.InteractiveFrameTime, 0.0, MaximumInteractiveFrameTime, defaults.InteractiveFrameTime);
    return s;
  }

  bool operator==(const FiberRenderSettings& o) const
  {
    return this->SegmentSize == o.SegmentSize &&
      this->RefinementIterations == o.RefinementIterations &&
      this->SkipEmptySpace == o.SkipEmptySpace && this->GuaranteedHits == o.GuaranteedHits &&
      this->MinimumStep == o.MinimumStep && this->ExactDistance == o.ExactDistance &&
      this->Interpolation == o.Interpolation && this->ManualTrilinear == o.ManualTrilinear &&
      this->MacrocellSize == o.MacrocellSize && this->Backend == o.Backend &&
      this->InteractiveSubsampling == o.InteractiveSubsampling &&
      this->InteractiveSubsamplingFactor == o.InteractiveSubsamplingFactor &&
      this->InteractiveFrameTime == o.InteractiveFrameTime &&
      this->InterpolateBetweenHits == o.InterpolateBetweenHits;
  }
  bool operator!=(const FiberRenderSettings& o) const { return !(*this == o); }

  static const char* Name(FiberInterpolation i)
  {
    return i == FiberInterpolation::CubicBSpline ? "Cubic B-Spline" : "Linear";
  }
  static const char* Name(FiberBackend b)
  {
    return b == FiberBackend::GPU ? "GPU" : b == FiberBackend::CPU ? "CPU" : "Auto";
  }

  /// The lines of the mapper's PrintSelf (names as the mapper's setters).
  void Print(std::ostream& os, vtkIndent indent) const
  {
    os << indent << "SegmentSize: " << this->SegmentSize << "\n";
    os << indent << "RefinementIterations: " << this->RefinementIterations << "\n";
    os << indent << "SkipEmptySpace: " << this->SkipEmptySpace << "\n";
    os << indent << "GuaranteedHits: " << this->GuaranteedHits << "\n";
    os << indent << "ExactDistance: " << this->ExactDistance << "\n";
    os << indent << "ManualTrilinear: " << this->ManualTrilinear << "\n";
    os << indent << "Interpolation: " << Name(this->Interpolation) << "\n";
    os << indent << "MinimumStep: " << this->MinimumStep << "\n";
    os << indent << "MacrocellSize: " << this->MacrocellSize << "\n";
    os << indent << "InteractiveSubsampling: " << this->InteractiveSubsampling << " (factor ";
    if (this->InteractiveSubsamplingFactor)
    {
      os << this->InteractiveSubsamplingFactor;
    }
    else
    {
      os << "adaptive, at most " << this->InteractiveFrameTime << " s a frame";
    }
    os << ")\n";
    os << indent << "Backend: " << Name(this->Backend) << "\n";
    os << indent << "InterpolateBetweenHits: " << this->InterpolateBetweenHits << "\n";
  }
};
}

#endif
