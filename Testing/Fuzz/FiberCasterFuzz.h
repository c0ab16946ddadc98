// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberCasterFuzz.h
 * @brief The differential fuzzer of the CPU ray caster: a seed draws a scene (grid, fields,
 * polygons, camera), the caster renders it in every mode, and each frame is compared with an
 * independent answer: the closed form where the fields are affine (the fiber of a polygon
 * under an affine map is a prism, PrismHit), else the double-precision reference tracer.
 *
 * What a seed can draw:
 * - grids: 2^3, 2 x 2 x N, 1 x 1 x N and 1 x N x N (not drawable: nothing, no crash), cubes and
 *   boxes up to 24 points an axis, anisotropic spacing (factors 0.2 to 5);
 * - fields: affine, smooth (products of sines), affine with a NaN slab, one constant field;
 *   values shifted by 1e6 or scaled by 1e-30; float or double arrays;
 * - polygons (1 to 3): convex, self-intersecting, with repeated vertices, of zero area, a
 *   1000-vertex circle, open polylines;
 * - cameras: outside, inside the volume, grazing along a face, parallel projection.
 *
 * The invariants (Check), each with a slack of two pixels: every frame ends within a bounded
 * number of samples (a hang shows as a sample count far above the fixed-step frame's); on
 * affine fields guaranteed frames miss at most 0.2 % of the closed form's pixels, and miss or
 * add at most 1 %; against the tracer (which looks again at 1/2000 voxel wherever a frame
 * disagrees with it) guaranteed frames miss at most 5 % (no bound next to NaN, README
 * "Conventions") and add at most 2 %. Fixed steps are measured, not bounded: they miss
 * slivers by design. Plain C++ on the window-less caster (CasterScene): the quick
 * seed range runs as a GoogleTest, the long run as the program FiberCasterFuzz.
 */
#ifndef FiberCasterFuzz_h
#define FiberCasterFuzz_h

#include "FiberCasterScene.h"
#include "FiberClosedForms.h"
#include "FiberDepthErrors.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fiberfuzz
{
/// A small portable generator (the same numbers with every standard library).
class Random
{
public:
  explicit Random(std::uint32_t seed)
    : State(seed * 2654435761u + 0x9e3779b9u)
  {
    for (int i = 0; i < 4; ++i)
    {
      this->Next();
    }
  }
  std::uint32_t Next()
  {
    // xorshift32
    this->State ^= this->State << 13;
    this->State ^= this->State >> 17;
    this->State ^= this->State << 5;
    return this->State;
  }
  double Uniform() { return (this->Next() >> 8) * (1.0 / 16777216.0); }
  double Uniform(double a, double b) { return a + (b - a) * this->Uniform(); }
  int Integer(int a, int b)
  {
    return a + static_cast<int>(this->Next() % static_cast<std::uint32_t>(b - a + 1));
  }
  bool Chance(double p) { return this->Uniform() < p; }

private:
  std::uint32_t State;
};

enum class FieldKind
{
  Affine,
  Smooth,
  AffineWithNaN,
  Constant
};

enum class CameraKind
{
  Outside,
  Inside,
  Grazing,
  Parallel
};

enum class PolygonKind
{
  Convex,
  SelfIntersecting,
  RepeatedVertices,
  ZeroArea,
  ThousandVertices,
  Open
};

inline const char* Name(FieldKind k)
{
  const char* names[] = { "affine", "smooth", "affine+NaN", "constant" };
  return names[static_cast<int>(k)];
}
inline const char* Name(CameraKind k)
{
  const char* names[] = { "outside", "inside", "grazing", "parallel" };
  return names[static_cast<int>(k)];
}
inline const char* Name(PolygonKind k)
{
  const char* names[] = { "convex", "self-intersecting", "repeated", "zero-area", "1000-vertex",
    "open" };
  return names[static_cast<int>(k)];
}

struct Polygon
{
  PolygonKind Kind = PolygonKind::Convex;
  std::vector<double> XY; // data units
  bool Closed = true;
};

/// One drawn scene.
struct Case
{
  std::uint32_t Seed = 0;
  int Dims[3] = { 2, 2, 2 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  FieldKind Field = FieldKind::Affine;
  bool DoubleArrays = true;
  double Offset = 0.0; // added to both fields (1e6 tests precision)
  double Scale = 1.0;  // multiplies both fields (1e-30 tests tiny ranges)
  double Jacobian[2][3] = { { 1, 0, 0 }, { 0, 1, 0 } }; // affine fields: f = J x + c
  double Constant[2] = { 0.0, 0.0 };
  CameraKind Camera = CameraKind::Outside;
  std::vector<Polygon> Polygons;
  int Width = 32;
  int Height = 32;

  /// Can the caster draw it (at least 2 points along each axis)?
  bool Drawable() const { return this->Dims[0] >= 2 && this->Dims[1] >= 2 && this->Dims[2] >= 2; }
  /// Is the closed form the reference? Affine fields without NaN, stored exactly enough:
  /// float arrays round 1e6 + x to 1/16, so those data are no longer the affine field (the
  /// tracer, which reads the stored values, is their reference).
  bool ClosedForm() const
  {
    return this->Field == FieldKind::Affine && (this->DoubleArrays || this->Offset == 0.0);
  }

  std::string Describe() const
  {
    std::ostringstream text;
    text << "seed " << this->Seed << ": " << this->Dims[0] << "x" << this->Dims[1] << "x"
         << this->Dims[2] << " spacing " << this->Spacing[0] << "," << this->Spacing[1] << ","
         << this->Spacing[2] << ", " << Name(this->Field)
         << (this->DoubleArrays ? " double" : " float") << " offset " << this->Offset << " scale "
         << this->Scale << ", camera " << Name(this->Camera) << ", polygons";
    for (const Polygon& p : this->Polygons)
    {
      text << " " << Name(p.Kind) << "(" << p.XY.size() / 2 << ")";
    }
    return text.str();
  }
};

/// The two fields at a world point, in data units before Offset and Scale (NaN: no data).
inline void Fields(const Case& c, const double x[3], double f[2])
{
  for (int k = 0; k < 2; ++k)
  {
    f[k] =
      c.Constant[k] + c.Jacobian[k][0] * x[0] + c.Jacobian[k][1] * x[1] + c.Jacobian[k][2] * x[2];
  }
  if (c.Field == FieldKind::Smooth)
  {
    f[0] = std::sin(2.1 * x[0] + 0.3) * std::cos(1.7 * x[1]) + 0.4 * x[2];
    f[1] = std::cos(1.3 * x[2] - 0.2) * std::sin(2.3 * x[0] + 1.1 * x[1]);
  }
  if (c.Field == FieldKind::AffineWithNaN && x[0] > 0.1 && x[0] < 0.4)
  {
    f[0] = std::numeric_limits<double>::quiet_NaN();
  }
  if (c.Field == FieldKind::Constant)
  {
    f[1] = c.Constant[1];
  }
}

/// The box the grid spans: centred on the origin, half-extent per axis.
inline void HalfExtent(const Case& c, double half[3])
{
  for (int a = 0; a < 3; ++a)
  {
    half[a] = 0.5 * (c.Dims[a] - 1) * c.Spacing[a];
  }
}

inline Case Draw(std::uint32_t seed)
{
  Random r(seed);
  Case c;
  c.Seed = seed;
  // Grid.
  const int grid = r.Integer(0, 9);
  if (grid == 0)
  {
    c.Dims[0] = c.Dims[1] = c.Dims[2] = 2;
  }
  else if (grid == 1)
  {
    c.Dims[0] = c.Dims[1] = 2;
    c.Dims[2] = r.Integer(3, 24);
  }
  else if (grid == 2)
  {
    c.Dims[0] = c.Dims[1] = 1;
    c.Dims[2] = r.Integer(2, 24);
  }
  else if (grid == 3)
  {
    c.Dims[0] = 1;
    c.Dims[1] = c.Dims[2] = r.Integer(2, 12);
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      c.Dims[a] = r.Integer(3, 24);
    }
  }
  const bool anisotropic = r.Chance(0.4);
  for (int a = 0; a < 3; ++a)
  {
    // The longest axis spans about 2 units whatever the counts.
    c.Spacing[a] = 2.0 / 23.0 * (anisotropic ? r.Uniform(0.2, 5.0) : 1.0);
  }
  // Fields.
  const int field = r.Integer(0, 9);
  c.Field = field < 5 ? FieldKind::Affine
    : field < 7       ? FieldKind::Smooth
    : field < 9       ? FieldKind::AffineWithNaN
                      : FieldKind::Constant;
  for (int k = 0; k < 2; ++k)
  {
    for (int a = 0; a < 3; ++a)
    {
      c.Jacobian[k][a] = r.Uniform(-1.0, 1.0);
    }
    c.Constant[k] = r.Uniform(-0.5, 0.5);
  }
  c.DoubleArrays = r.Chance(0.5);
  const int values = r.Integer(0, 5);
  c.Offset = values == 0 ? 1e6 : 0.0;
  c.Scale = values == 1 ? 1e-30 : 1.0;
  // The fields' range over the box (corners for affine fields; [-1.5, 1.5] is wide enough for
  // the smooth ones).
  double half[3];
  HalfExtent(c, half);
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double x[3] = { (corner & 1 ? 1 : -1) * half[0], (corner & 2 ? 1 : -1) * half[1],
      (corner & 4 ? 1 : -1) * half[2] };
    double f[2];
    Fields(c, x, f);
    for (int k = 0; k < 2; ++k)
    {
      if (std::isfinite(f[k]))
      {
        lo[k] = std::min(lo[k], f[k]);
        hi[k] = std::max(hi[k], f[k]);
      }
    }
  }
  if (c.Field == FieldKind::Smooth)
  {
    lo[0] = lo[1] = -1.2;
    hi[0] = hi[1] = 1.2;
  }
  for (int k = 0; k < 2; ++k)
  {
    if (!(hi[k] > lo[k]))
    {
      lo[k] = c.Constant[k] - 0.5;
      hi[k] = c.Constant[k] + 0.5;
    }
  }
  auto point = [&](double s, double t) {
    return std::vector<double>{ lo[0] + s * (hi[0] - lo[0]), lo[1] + t * (hi[1] - lo[1]) };
  };
  // Polygons.
  const int count = r.Integer(1, 3);
  for (int p = 0; p < count; ++p)
  {
    Polygon polygon;
    polygon.Kind = static_cast<PolygonKind>(r.Integer(0, 5));
    const double cx = r.Uniform(0.2, 0.8), cy = r.Uniform(0.2, 0.8), radius = r.Uniform(0.05, 0.45);
    auto add = [&](double s, double t) {
      const std::vector<double> v = point(s, t);
      polygon.XY.insert(polygon.XY.end(), v.begin(), v.end());
    };
    switch (polygon.Kind)
    {
      case PolygonKind::Convex:
      case PolygonKind::Open:
      case PolygonKind::RepeatedVertices:
      {
        const int n = r.Integer(polygon.Kind == PolygonKind::Open ? 2 : 3, 8);
        const double start = r.Uniform(0.0, 6.283);
        for (int v = 0; v < n; ++v)
        {
          const double a = start + 6.283 * v / n;
          add(cx + radius * std::cos(a), cy + radius * std::sin(a));
          if (polygon.Kind == PolygonKind::RepeatedVertices && v % 2 == 0)
          {
            add(cx + radius * std::cos(a), cy + radius * std::sin(a));
          }
        }
        polygon.Closed = polygon.Kind != PolygonKind::Open;
        break;
      }
      case PolygonKind::SelfIntersecting:
      {
        const int n = r.Integer(4, 7);
        for (int v = 0; v < n; ++v)
        {
          add(r.Uniform(0.05, 0.95), r.Uniform(0.05, 0.95));
        }
        break;
      }
      case PolygonKind::ZeroArea:
      {
        for (int v = 0; v < 3; ++v)
        {
          const double s = r.Uniform(-1.0, 1.0);
          add(cx + s * radius, cy + 0.5 * s * radius);
        }
        break;
      }
      case PolygonKind::ThousandVertices:
      {
        for (int v = 0; v < 1000; ++v)
        {
          const double a = 6.283185307179586 * v / 1000;
          add(cx + radius * std::cos(a), cy + radius * std::sin(a));
        }
        break;
      }
    }
    c.Polygons.push_back(polygon);
  }
  // Camera.
  c.Camera = static_cast<CameraKind>(r.Integer(0, 3));
  return c;
}

/// The image of a case (point arrays f1, f2).
inline vtkSmartPointer<vtkImageData> MakeImage(const Case& c)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(c.Dims);
  double half[3];
  HalfExtent(c, half);
  image->SetOrigin(-half[0], -half[1], -half[2]);
  image->SetSpacing(c.Spacing);
  vtkSmartPointer<vtkDataArray> arrays[2];
  for (int k = 0; k < 2; ++k)
  {
    arrays[k] = c.DoubleArrays
      ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkDoubleArray>::New())
      : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkFloatArray>::New());
    arrays[k]->SetName(k == 0 ? "f1" : "f2");
    arrays[k]->SetNumberOfTuples(image->GetNumberOfPoints());
  }
  vtkIdType id = 0;
  for (int k = 0; k < c.Dims[2]; ++k)
  {
    for (int j = 0; j < c.Dims[1]; ++j)
    {
      for (int i = 0; i < c.Dims[0]; ++i, ++id)
      {
        double x[3];
        const int ijk[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          x[a] = -half[a] + ijk[a] * c.Spacing[a];
        }
        double f[2];
        Fields(c, x, f);
        for (int q = 0; q < 2; ++q)
        {
          arrays[q]->SetTuple1(id, f[q] * c.Scale + c.Offset);
        }
      }
    }
  }
  image->GetPointData()->AddArray(arrays[0]);
  image->GetPointData()->AddArray(arrays[1]);
  return image;
}

inline void PlaceCamera(const Case& c, fibersurfaces::TracerCamera& camera)
{
  Random r(c.Seed ^ 0x5bd1e995u);
  double half[3];
  HalfExtent(c, half);
  const double radius = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  camera.Parallel = c.Camera == CameraKind::Parallel;
  camera.ViewAngle = 30.0;
  camera.ParallelScale = 1.1 * radius;
  camera.FocalPoint = { r.Uniform(-0.2, 0.2) * half[0], r.Uniform(-0.2, 0.2) * half[1],
    r.Uniform(-0.2, 0.2) * half[2] };
  double dir[3];
  double norm = 0.0;
  for (double& d : dir)
  {
    d = r.Uniform(-1.0, 1.0);
    norm += d * d;
  }
  norm = std::sqrt(std::max(norm, 1e-6));
  for (double& d : dir)
  {
    d /= norm;
  }
  const double distance = c.Camera == CameraKind::Inside ? 0.3 : (3.0 + 2.0 * r.Uniform());
  for (int a = 0; a < 3; ++a)
  {
    const double centre = c.Camera == CameraKind::Inside ? 0.0 : camera.FocalPoint[a];
    camera.Position[a] = centre + distance * radius * dir[a];
  }
  if (c.Camera == CameraKind::Inside)
  {
    camera.FocalPoint = { camera.Position[0] - dir[0], camera.Position[1] - dir[1],
      camera.Position[2] - dir[2] };
  }
  if (c.Camera == CameraKind::Grazing)
  {
    // In the plane of the face z = +half, looking across it.
    const double a = 6.283185307179586 * r.Uniform();
    camera.Position = { 3.0 * radius * std::cos(a), 3.0 * radius * std::sin(a), half[2] };
    camera.FocalPoint = { 0.0, 0.0, half[2] };
  }
  const bool upAlongView = std::abs(camera.Position[2] - camera.FocalPoint[2]) > 0.95 *
      std::sqrt(std::pow(camera.Position[0] - camera.FocalPoint[0], 2) +
        std::pow(camera.Position[1] - camera.FocalPoint[1], 2) +
        std::pow(camera.Position[2] - camera.FocalPoint[2], 2));
  camera.ViewUp =
    upAlongView ? fibersurfaces::Vec3{ 0.0, 1.0, 0.0 } : fibersurfaces::Vec3{ 0.0, 0.0, 1.0 };
}

/// One caster mode.
struct Mode
{
  const char* Name;
  bool Guaranteed;
  bool Exact;
  bool BSpline;
};
inline const std::vector<Mode>& Modes()
{
  static const std::vector<Mode> modes = { { "fixed", false, true, false },
    { "guaranteed", true, true, false }, { "fixed-sdf", false, false, false },
    { "guaranteed-sdf", true, false, false }, { "bspline", false, true, true } };
  return modes;
}

struct ModeResult
{
  fibertest::DepthErrors Errors;
  std::uint64_t Samples = 0;
  double Milliseconds = 0.0;
  bool Compared = false; // against a reference (not for undrawable grids, B-spline on affine)
};

struct Result
{
  Case Scene;
  std::vector<ModeResult> Modes;
  std::size_t ReferenceHits = 0;
  /// A zero-area polygon that the 1e6 offset's rounding made a valid sliver: its fiber is far
  /// thinner than the guaranteed minimum step (1e-4 voxel), outside what the guarantee covers.
  bool SubStepSliver = false;
  std::vector<std::string> Violations;
};

/// Renders a case in every mode and compares each frame with the reference.
inline Result Run(const Case& c)
{
  Result result;
  result.Scene = c;
  auto image = MakeImage(c);
  fibertest::CasterScene scene(image, c.Width, c.Height);
  PlaceCamera(c, scene.Camera);
  scene.Polygons->RemoveAllPolygons();
  for (std::size_t p = 0; p < c.Polygons.size(); ++p)
  {
    std::vector<double> xy = c.Polygons[p].XY;
    for (double& v : xy)
    {
      v = v * c.Scale + c.Offset;
    }
    scene.Polygons->AddPolygon(xy.data(), static_cast<int>(xy.size() / 2), c.Polygons[p].Closed);
    scene.Polygons->SetColor(static_cast<int>(p), 0.2 + 0.3 * p, 0.7, 0.4, 1.0);
  }
  scene.Prepare();
  for (std::size_t p = 0; p < c.Polygons.size() && p < 4; ++p)
  {
    result.SubStepSliver = result.SubStepSliver ||
      (c.Polygons[p].Kind == PolygonKind::ZeroArea &&
        scene.Distance->GetPolygonValid(static_cast<int>(p)));
  }

  // One tracer for both interpolants, at 1/100 voxel. That step still steps over slivers that
  // guaranteed steps find: where a frame disagrees with it, the tracer looks again at 1/2000
  // voxel (refineReference below).
  const fibersurfaces::ImageSampler linearField(
    image, image->GetPointData()->GetArray("f1"), image->GetPointData()->GetArray("f2"));
  const fibersurfaces::ImageSampler bsplineField(image, image->GetPointData()->GetArray("f1"),
    image->GetPointData()->GetArray("f2"), fibersurfaces::FiberInterpolation::CubicBSpline);
  fibersurfaces::ReferenceTracer tracer;
  tracer.Camera = scene.Camera;
  tracer.Width = c.Width;
  tracer.Height = c.Height;
  tracer.StepVoxels = 0.01;
  tracer.RangeMap = scene.RangeMap();
  tracer.SetPolygons(scene.Polygons);

  // The references: the closed form (affine fields; the polygons as the set cleaned them,
  // in data units before Offset and Scale), else the tracer.
  std::vector<double> reference;
  std::vector<double> bsplineReference;
  if (c.Drawable())
  {
    if (c.ClosedForm())
    {
      std::vector<std::vector<fibersurfaces::Point2>> polygons;
      for (int p = 0; p < scene.Polygons->GetNumberOfPolygons(); ++p)
      {
        std::vector<fibersurfaces::Point2> v = scene.Polygons->GetCleanVertices(p);
        for (auto& q : v)
        {
          q = { (q[0] - c.Offset) / c.Scale, (q[1] - c.Offset) / c.Scale };
        }
        polygons.push_back(v);
      }
      const fibersurfaces::TracerGrid grid = fibersurfaces::TracerGrid::FromImage(image);
      reference.assign(
        static_cast<std::size_t>(c.Width) * c.Height, std::numeric_limits<double>::infinity());
      for (int j = 0; j < c.Height; ++j)
      {
        for (int i = 0; i < c.Width; ++i)
        {
          fibersurfaces::Vec3 o, d;
          scene.Camera.Ray(i + 0.5, j + 0.5, c.Width, c.Height, o, d);
          double t0, t1;
          if (!fibersurfaces::ReferenceTracer::ClipToGrid(grid, o, d, &t0, &t1))
          {
            continue;
          }
          // The ray in range space: f(o) + t J d.
          double fo[2];
          const double x[3] = { o[0], o[1], o[2] };
          Fields(c, x, fo);
          const fibersurfaces::Vec3 ro = { fo[0], fo[1], 0.0 };
          const fibersurfaces::Vec3 rd = { c.Jacobian[0][0] * d[0] + c.Jacobian[0][1] * d[1] +
              c.Jacobian[0][2] * d[2],
            c.Jacobian[1][0] * d[0] + c.Jacobian[1][1] * d[1] + c.Jacobian[1][2] * d[2], 0.0 };
          double best = std::numeric_limits<double>::infinity();
          for (int p = 0; p < static_cast<int>(polygons.size()) &&
               p < fibersurfaces::FiberRayCaster::MaximumNumberOfPolygons;
               ++p)
          {
            const bool valid = scene.Distance->GetPolygonValid(p);
            if (valid)
            {
              best = std::min(
                best, fibertest::PrismHit(polygons[p], c.Polygons[p].Closed, ro, rd, t0, t1).T);
            }
          }
          reference[static_cast<std::size_t>(j) * c.Width + i] = best;
        }
      }
    }
    else
    {
      reference = tracer.Trace(linearField, linearField.GetGrid()).Distance;
    }
    bsplineReference = tracer.Trace(bsplineField, bsplineField.GetGrid()).Distance;
  }
  std::vector<bool> refined(static_cast<std::size_t>(c.Width) * c.Height, false),
    refinedBSpline(refined);
  const double voxelSize = fibersurfaces::TracerGrid::FromImage(image).MinimumSpacing();
  auto refineReference = [&](const std::vector<double>& rendered, bool bspline) {
    std::vector<double>& ref = bspline ? bsplineReference : reference;
    std::vector<bool>& done = bspline ? refinedBSpline : refined;
    const fibersurfaces::ImageSampler& field = bspline ? bsplineField : linearField;
    const fibersurfaces::TracerGrid& grid = field.GetGrid();
    for (std::size_t i = 0; i < ref.size(); ++i)
    {
      const bool differ = std::isfinite(ref[i]) != std::isfinite(rendered[i]) ||
        (std::isfinite(ref[i]) &&
          std::abs(ref[i] - rendered[i]) > fibertest::WrongSurfaceVoxels * voxelSize);
      if (!differ || done[i])
      {
        continue;
      }
      done[i] = true;
      fibersurfaces::Vec3 o, d;
      scene.Camera.Ray(static_cast<double>(i % c.Width) + 0.5,
        static_cast<double>(i / c.Width) + 0.5, c.Width, c.Height, o, d);
      double t0, t1, t;
      int polygon;
      ref[i] = fibersurfaces::ReferenceTracer::ClipToGrid(grid, o, d, &t0, &t1) &&
          tracer.TraceRay(field, o, d, t0, t1, 5e-4 * voxelSize, &t, &polygon)
        ? t
        : std::numeric_limits<double>::infinity();
    }
  };
  const double voxel = scene.Grid.MinimumSpacing();
  std::vector<std::vector<double>> frames;
  for (const Mode& mode : Modes())
  {
    scene.Settings.GuaranteedHits = mode.Guaranteed;
    scene.Settings.ExactDistance = mode.Exact;
    const auto filter = mode.BSpline ? fibersurfaces::FiberInterpolation::CubicBSpline
                                     : fibersurfaces::FiberInterpolation::Linear;
    if (scene.Settings.Interpolation != filter)
    {
      scene.Settings.Interpolation = filter;
      scene.Prepare();
    }
    const auto start = std::chrono::steady_clock::now();
    const auto frame = scene.Render();
    ModeResult m;
    m.Milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    m.Samples = frame.Samples;
    if (c.Drawable())
    {
      frames.push_back(scene.Distances(frame));
      if (!c.ClosedForm() || mode.BSpline)
      {
        refineReference(frames.back(), mode.BSpline);
      }
      m.Compared = true;
    }
    else
    {
      for (float z : frame.Depth)
      {
        if (z < 1.0f)
        {
          result.Violations.push_back(std::string(mode.Name) + ": an undrawable grid drew a pixel");
          break;
        }
      }
    }
    result.Modes.push_back(m);
  }
  // Compared once every reference pixel that any frame questioned has been looked at again.
  for (std::size_t m = 0; m < frames.size(); ++m)
  {
    result.Modes[m].Errors =
      fibertest::CompareDepths(frames[m], Modes()[m].BSpline ? bsplineReference : reference, voxel);
  }
  for (double d : reference)
  {
    result.ReferenceHits += std::isfinite(d) ? 1 : 0;
  }
  scene.Settings = fibertest::CasterScene::RayCaster::Settings();
  return result;
}

/// The invariants; fills result.Violations.
inline void Check(Result& result)
{
  const Case& c = result.Scene;
  const double pixels = static_cast<double>(c.Width) * c.Height;
  const double slack = 2.0 / std::max<double>(1.0, static_cast<double>(result.ReferenceHits));
  const std::vector<Mode>& modes = Modes();
  const ModeResult& fixed = result.Modes[0];
  for (std::size_t m = 0; m < modes.size(); ++m)
  {
    const ModeResult& r = result.Modes[m];
    // Bounded cost: a few hundred samples a pixel at most beyond the fixed-step frame.
    const double bound = 16.0 * static_cast<double>(fixed.Samples) + 2000.0 * pixels;
    if (static_cast<double>(r.Samples) > bound)
    {
      result.Violations.push_back(std::string(modes[m].Name) + ": " + std::to_string(r.Samples) +
        " samples, more than " + std::to_string(static_cast<long long>(bound)));
    }
  }
  if (!c.Drawable())
  {
    return;
  }
  const ModeResult& guaranteed = result.Modes[1];
  const double missed = guaranteed.Errors.MissedFraction;
  if (result.SubStepSliver)
  {
    return; // measured, not bounded (Result::SubStepSliver)
  }
  if (c.ClosedForm())
  {
    if (missed > 0.002 + slack)
    {
      result.Violations.push_back("guaranteed misses " + std::to_string(missed) +
        " against the closed form (fixed steps " + std::to_string(fixed.Errors.MissedFraction) +
        ")");
    }
    if (missed + guaranteed.Errors.FalseFraction > 0.01 + slack)
    {
      result.Violations.push_back("guaranteed misses + false hits " +
        std::to_string(missed + guaranteed.Errors.FalseFraction) + " against the closed form");
    }
    return;
  }
  // Against the tracer. Next to no-data regions the last bracket is not searched (README,
  // "Conventions"), so NaN scenes have no bound on misses.
  if (c.Field != FieldKind::AffineWithNaN && missed > 0.05 + slack)
  {
    result.Violations.push_back(
      "guaranteed misses " + std::to_string(missed) + " against the tracer");
  }
  if (guaranteed.Errors.FalseFraction > 0.02 + slack)
  {
    result.Violations.push_back("guaranteed false hits " +
      std::to_string(guaranteed.Errors.FalseFraction) + " against the tracer");
  }
}
} // namespace fiberfuzz

#endif
