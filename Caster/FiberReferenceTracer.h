// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberReferenceTracer.h
 * @brief CPU reference ray tracer of fiber surfaces: the oracle for accuracy work.
 *
 * For a camera, an image size, a bivariate field (analytic, or a sampled volume interpolated
 * in double precision, trilinearly or with a cubic B-spline) and control polygons, it returns
 * per pixel the distance along the ray to the first point whose (f1, f2) crosses a polygon
 * boundary, the polygon's index and the surface normal. It marches in fine steps
 * (StepVoxels, e.g. 1/1000 voxel for DESIGN.md section 5) and bisects each bracket to double
 * precision, so its error is far below the GPU's; rows are spread over vtkSMPTools threads.
 *
 * Conventions shared with the GPU measurements:
 * - pixel (i, j) is the ray through display point (i + 0.5, j + 0.5), j up, as VTK renders;
 *   the camera follows vtkCamera (vertical view angle, view up, parallel scale = half height);
 * - distances are along the unit ray direction from the camera position (perspective) or
 *   from the camera plane (parallel);
 * - a closed polygon is crossed where the sign of its exact signed distance changes (negative
 *   inside, so a sample exactly on the boundary counts as outside); an open polyline is
 *   crossed where the range-space chord between two samples meets one of its segments;
 * - samples with a non-finite value are "no data": no crossing is reported across them.
 */
#ifndef FiberReferenceTracer_h
#define FiberReferenceTracer_h

#include "FiberRangeGeometry.h"
#include "FiberRenderSettings.h"
#include "FiberSurfacesCasterModule.h" // for export macro
#include "FiberTestFunctions.h"

#include <array>
#include <memory>
#include <vector>

class vtkDataArray;
class vtkFiberPolygonSet;
class vtkImageData;

namespace fibersurfaces
{
using Vec3 = std::array<double, 3>;

struct FIBERSURFACESCASTER_EXPORT TracerCamera
{
  Vec3 Position = { 0.0, 0.0, 5.0 };
  Vec3 FocalPoint = { 0.0, 0.0, 0.0 };
  Vec3 ViewUp = { 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0; // degrees, vertical, as vtkCamera
  bool Parallel = false;
  double ParallelScale = 1.0; // half of the viewport height in world units

  /// Origin and unit direction of the ray through display point (x, y) of a w x h image.
  void Ray(double x, double y, int width, int height, Vec3& origin, Vec3& direction) const;
};

/// Grid geometry: index (i, j, k) -> world Origin + Direction * (Spacing .* ijk).
struct FIBERSURFACESCASTER_EXPORT TracerGrid
{
  int Dims[3] = { 1, 1, 1 };
  Vec3 Origin = { 0.0, 0.0, 0.0 };
  Vec3 Spacing = { 1.0, 1.0, 1.0 };
  double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

  static TracerGrid FromImage(vtkImageData* image);
  /// The grid a vtkFiberTestVolume of these dimensions samples ([-1, 1]^3).
  static TracerGrid ForTestVolume(const int dims[3]);
  /// Recomputes the index<->world matrices; call after changing the members by hand.
  void Update();
  void WorldToIndex(const Vec3& world, Vec3& index) const;
  void IndexToWorld(const Vec3& index, Vec3& world) const;
  /// World vector -> index-space vector (no translation).
  void WorldToIndexVector(const Vec3& world, Vec3& index) const;
  double MinimumSpacing() const;

  double IndexToWorldMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  double WorldToIndexMatrix[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
};

/// A bivariate field evaluated at world points (data units).
class FIBERSURFACESCASTER_EXPORT FieldSampler
{
public:
  virtual ~FieldSampler() = default;
  /// false where the field has no (finite) value.
  virtual bool Evaluate(const Vec3& world, double f[2]) const = 0;
};

class FIBERSURFACESCASTER_EXPORT AnalyticSampler : public FieldSampler
{
public:
  explicit AnalyticSampler(TestPreset preset)
    : Preset(preset)
  {}
  bool Evaluate(const Vec3& world, double f[2]) const override;

private:
  TestPreset Preset;
};

/// Samples two point arrays of an image in double precision.
class FIBERSURFACESCASTER_EXPORT ImageSampler : public FieldSampler
{
public:
  ImageSampler(vtkImageData* image, vtkDataArray* field1, vtkDataArray* field2,
    FiberInterpolation interpolation = FiberInterpolation::Linear);
  bool Evaluate(const Vec3& world, double f[2]) const override;
  const TracerGrid& GetGrid() const { return this->Grid; }

private:
  double Value(int component, int i, int j, int k) const;
  TracerGrid Grid;
  std::vector<double> Values[2];
  FiberInterpolation Mode;
};

struct FIBERSURFACESCASTER_EXPORT TracerPolygon
{
  std::vector<Point2> Vertices; // normalised range space, clean
  bool Closed = true;
};

struct FIBERSURFACESCASTER_EXPORT TraceResult
{
  int Width = 0;
  int Height = 0;
  std::vector<double> Distance; // +inf where the ray hits nothing
  std::vector<int> Polygon;     // -1 where the ray hits nothing
  std::vector<Vec3> Normal;     // unit, facing the camera; zero where nothing is hit
  std::size_t HitCount() const;
};

class FIBERSURFACESCASTER_EXPORT ReferenceTracer
{
public:
  /// Polygons beyond this many are not traced (the mapper draws 4).
  static constexpr int MaximumNumberOfPolygons = 64;

  TracerCamera Camera;
  int Width = 64;
  int Height = 64;
  /// March step in voxels of the smallest spacing (DESIGN.md: 1/1000 for the oracle).
  double StepVoxels = 0.01;
  int BisectionIterations = 64;
  FiberRangeMap RangeMap;
  std::vector<TracerPolygon> Polygons;

  /// Takes the valid polygons of a set, normalised with RangeMap (set RangeMap first).
  /// Invalid polygons keep their index but get no vertices (they are never hit).
  /// Only the first MaximumNumberOfPolygons are traced.
  void SetPolygons(vtkFiberPolygonSet* polygons);

  /// Traces every pixel. The ray is clipped to the grid's box [0, dims - 1].
  TraceResult Trace(const FieldSampler& field, const TracerGrid& grid) const;

  /// First crossing along one ray, in [tMin, tMax] (world units); false when none. The march
  /// is fibersurfaces::RayMarch (FiberRayMarch.h), the fast CPU caster's, with fixed steps of
  /// `step` from tMin and BisectionIterations bisections per bracket on the exact predicates.
  bool TraceRay(const FieldSampler& field, const Vec3& origin, const Vec3& direction, double tMin,
    double tMax, double step, double* t, int* polygon) const;

  /// Unit normal of polygon p's fiber surface at a world point (chain rule via central
  /// differences of d(u(x))), or zero if the gradient vanishes.
  Vec3 Normal(const FieldSampler& field, int polygon, const Vec3& point, double h) const;

  /// Clips a ray to the grid box; false when it misses.
  static bool ClipToGrid(
    const TracerGrid& grid, const Vec3& origin, const Vec3& direction, double* t0, double* t1);

private:
  /// The function whose sign change marks polygon p's boundary at range point u.
  double Side(int polygon, const Point2& u, std::size_t segment) const;
};
} // namespace fibersurfaces

#endif
