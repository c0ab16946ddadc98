// SPDX-License-Identifier: BSD-3-Clause
#include "FiberReferenceTracer.h"

#include "FiberRayMarch.h"
#include "vtkFiberPolygonSet.h"

#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fibersurfaces
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// `a` over its length; the zero vector for a vector of length 0 (vtkMath::Normalize would
/// leave a vector whose squared length underflows as it is).
Vec3 Normalized(const Vec3& a)
{
  const double n = vtkMath::Norm(a.data());
  return n > 0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : Vec3{ 0.0, 0.0, 0.0 };
}
Vec3 Along(const Vec3& o, const Vec3& d, double t)
{
  return { o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2] };
}

/// Uniform cubic B-spline weights for fraction t of the interval [1, 2] of 4 samples.
void BSplineWeights(double t, double w[4])
{
  const double t2 = t * t, t3 = t2 * t;
  w[0] = (1.0 - 3.0 * t + 3.0 * t2 - t3) / 6.0;
  w[1] = (4.0 - 6.0 * t2 + 3.0 * t3) / 6.0;
  w[2] = (1.0 + 3.0 * t + 3.0 * t2 - 3.0 * t3) / 6.0;
  w[3] = t3 / 6.0;
}
}

void TracerCamera::Ray(
  double x, double y, int width, int height, Vec3& origin, Vec3& direction) const
{
  const Vec3 forward = Normalized({ this->FocalPoint[0] - this->Position[0],
    this->FocalPoint[1] - this->Position[1], this->FocalPoint[2] - this->Position[2] });
  const double upDot = vtkMath::Dot(this->ViewUp, forward);
  const Vec3 up = Normalized({ this->ViewUp[0] - upDot * forward[0],
    this->ViewUp[1] - upDot * forward[1], this->ViewUp[2] - upDot * forward[2] });
  Vec3 right;
  vtkMath::Cross(forward.data(), up.data(), right.data());
  const double aspect = static_cast<double>(width) / height;
  const double nx = 2.0 * x / width - 1.0;
  const double ny = 2.0 * y / height - 1.0;
  if (this->Parallel)
  {
    const double sx = nx * this->ParallelScale * aspect;
    const double sy = ny * this->ParallelScale;
    for (int c = 0; c < 3; ++c)
    {
      origin[c] = this->Position[c] + sx * right[c] + sy * up[c];
    }
    direction = forward;
    return;
  }
  const double halfHeight = std::tan(this->ViewAngle * Pi / 360.0);
  origin = this->Position;
  direction =
    Normalized({ forward[0] + nx * halfHeight * aspect * right[0] + ny * halfHeight * up[0],
      forward[1] + nx * halfHeight * aspect * right[1] + ny * halfHeight * up[1],
      forward[2] + nx * halfHeight * aspect * right[2] + ny * halfHeight * up[2] });
}

TracerGrid TracerGrid::FromImage(vtkImageData* image)
{
  TracerGrid grid;
  image->GetDimensions(grid.Dims);
  int extent[6];
  image->GetExtent(extent);
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], grid.Origin.data());
  image->GetSpacing(grid.Spacing.data());
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      grid.Direction[3 * r + c] = direction->GetElement(r, c);
    }
  }
  grid.Update();
  return grid;
}

TracerGrid TracerGrid::ForTestVolume(const int dims[3])
{
  TracerGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    grid.Dims[a] = std::max(1, dims[a]);
    grid.Origin[a] = grid.Dims[a] > 1 ? -1.0 : 0.0;
    grid.Spacing[a] = grid.Dims[a] > 1 ? 2.0 / (grid.Dims[a] - 1) : 1.0;
  }
  grid.Update();
  return grid;
}

void TracerGrid::Update()
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->IndexToWorldMatrix[3 * r + c] = this->Direction[3 * r + c] * this->Spacing[c];
    }
  }
  double m[3][3], inv[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[r][c] = this->IndexToWorldMatrix[3 * r + c];
    }
  }
  vtkMatrix3x3::Invert(&m[0][0], &inv[0][0]);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->WorldToIndexMatrix[3 * r + c] = inv[r][c];
    }
  }
}

void TracerGrid::WorldToIndex(const Vec3& world, Vec3& index) const
{
  const Vec3 d = { world[0] - this->Origin[0], world[1] - this->Origin[1],
    world[2] - this->Origin[2] };
  vtkMatrix3x3::MultiplyPoint(this->WorldToIndexMatrix, d.data(), index.data());
}

void TracerGrid::WorldToIndexVector(const Vec3& world, Vec3& index) const
{
  vtkMatrix3x3::MultiplyPoint(this->WorldToIndexMatrix, world.data(), index.data());
}

void TracerGrid::IndexToWorld(const Vec3& index, Vec3& world) const
{
  vtkMatrix3x3::MultiplyPoint(this->IndexToWorldMatrix, index.data(), world.data());
  for (int c = 0; c < 3; ++c)
  {
    world[c] += this->Origin[c];
  }
}

double TracerGrid::MinimumSpacing() const
{
  return std::min(
    { std::abs(this->Spacing[0]), std::abs(this->Spacing[1]), std::abs(this->Spacing[2]) });
}

bool AnalyticSampler::Evaluate(const Vec3& world, double f[2]) const
{
  EvaluateTestPreset(this->Preset, world.data(), f);
  return std::isfinite(f[0]) && std::isfinite(f[1]);
}

ImageSampler::ImageSampler(
  vtkImageData* image, vtkDataArray* field1, vtkDataArray* field2, FiberInterpolation interpolation)
  : Grid(TracerGrid::FromImage(image))
  , Mode(interpolation)
{
  vtkDataArray* fields[2] = { field1, field2 };
  for (int c = 0; c < 2; ++c)
  {
    const auto values = vtk::DataArrayValueRange<1>(fields[c]);
    this->Values[c].assign(values.begin(), values.end());
  }
}

double ImageSampler::Value(int component, int i, int j, int k) const
{
  const int* d = this->Grid.Dims;
  i = std::min(d[0] - 1, std::max(0, i));
  j = std::min(d[1] - 1, std::max(0, j));
  k = std::min(d[2] - 1, std::max(0, k));
  return this->Values[component][(static_cast<std::size_t>(k) * d[1] + j) * d[0] + i];
}

bool ImageSampler::Evaluate(const Vec3& world, double f[2]) const
{
  Vec3 c;
  this->Grid.WorldToIndex(world, c);
  const int* d = this->Grid.Dims;
  int base[3];
  double frac[3];
  for (int a = 0; a < 3; ++a)
  {
    // A tolerance of 1e-9 voxel keeps rays that start exactly on the box face inside.
    if (c[a] < -1e-9 || c[a] > d[a] - 1 + 1e-9)
    {
      return false;
    }
    const double x = std::min(static_cast<double>(d[a] - 1), std::max(0.0, c[a]));
    base[a] = std::min(std::max(0, d[a] - 2), static_cast<int>(std::floor(x)));
    frac[a] = d[a] > 1 ? x - base[a] : 0.0;
  }
  for (int comp = 0; comp < 2; ++comp)
  {
    double sum = 0.0;
    if (this->Mode == FiberInterpolation::Linear)
    {
      for (int corner = 0; corner < 8; ++corner)
      {
        const int di = corner & 1, dj = (corner >> 1) & 1, dk = (corner >> 2) & 1;
        const double w = (di ? frac[0] : 1.0 - frac[0]) * (dj ? frac[1] : 1.0 - frac[1]) *
          (dk ? frac[2] : 1.0 - frac[2]);
        if (w != 0.0)
        {
          sum += w * this->Value(comp, base[0] + di, base[1] + dj, base[2] + dk);
        }
      }
    }
    else
    {
      double w[3][4];
      for (int a = 0; a < 3; ++a)
      {
        BSplineWeights(frac[a], w[a]);
      }
      for (int k = 0; k < 4; ++k)
      {
        for (int j = 0; j < 4; ++j)
        {
          for (int i = 0; i < 4; ++i)
          {
            sum += w[0][i] * w[1][j] * w[2][k] *
              this->Value(comp, base[0] - 1 + i, base[1] - 1 + j, base[2] - 1 + k);
          }
        }
      }
    }
    f[comp] = sum;
  }
  return std::isfinite(f[0]) && std::isfinite(f[1]);
}

std::size_t TraceResult::HitCount() const
{
  return static_cast<std::size_t>(
    std::count_if(this->Polygon.begin(), this->Polygon.end(), [](int p) { return p >= 0; }));
}

void ReferenceTracer::SetPolygons(vtkFiberPolygonSet* polygons)
{
  this->Polygons.clear();
  for (int p = 0; polygons && p < polygons->GetNumberOfPolygons(); ++p)
  {
    TracerPolygon polygon;
    polygon.Closed = polygons->GetClosed(p);
    if (polygons->IsValid(p))
    {
      for (const Point2& v : polygons->GetCleanVertices(p))
      {
        polygon.Vertices.push_back(this->RangeMap.Normalise(v));
      }
      for (const Point2& u : polygon.Vertices)
      {
        if (!this->RangeMap.IsRepresentable(u))
        {
          polygon.Vertices.clear(); // as the SDF builder: too far out to be exact
          break;
        }
      }
    }
    this->Polygons.push_back(polygon);
  }
}

bool ReferenceTracer::ClipToGrid(
  const TracerGrid& grid, const Vec3& origin, const Vec3& direction, double* t0, double* t1)
{
  Vec3 o, d;
  grid.WorldToIndex(origin, o);
  grid.WorldToIndexVector(direction, d);
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const double upper = grid.Dims[a] - 1;
    if (d[a] == 0.0)
    {
      if (o[a] < 0.0 || o[a] > upper)
      {
        return false;
      }
      continue;
    }
    double ta = (0.0 - o[a]) / d[a];
    double tb = (upper - o[a]) / d[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  }
  lo = std::max(lo, 0.0);
  if (!(lo <= hi))
  {
    return false;
  }
  *t0 = lo;
  *t1 = hi;
  return true;
}

double ReferenceTracer::Side(int polygon, const Point2& u, std::size_t segment) const
{
  const TracerPolygon& p = this->Polygons[polygon];
  if (p.Closed)
  {
    return SignedDistance(p.Vertices, true, u);
  }
  const Point2& a = p.Vertices[segment];
  const Point2& b = p.Vertices[segment + 1];
  const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
  return length > 0.0 ? Orient(a, b, u) / length : 0.0;
}

namespace
{
/// The reference tracer's range model for the shared march (FiberRayMarch.h), in double
/// along a world-space ray: the field from a FieldSampler, closed polygons by the exact
/// even-odd predicate (boundary value -1 inside, +1 outside: bisection needs only the
/// side), open polylines by FiberRangeGeometry's chord test, collinear overlaps included.
class ExactRange
{
public:
  using Real = double;
  static constexpr int MaximumNumberOfPolygons = ReferenceTracer::MaximumNumberOfPolygons;

  ExactRange(const ReferenceTracer& tracer, const FieldSampler& field, const Vec3& origin,
    const Vec3& direction)
    : Tracer(tracer)
    , Field(field)
    , Origin(origin)
    , Direction(direction)
  {}

  int NumberOfPolygons() const
  {
    return std::min(static_cast<int>(this->Tracer.Polygons.size()), MaximumNumberOfPolygons);
  }
  bool Closed(int p) const { return this->Tracer.Polygons[p].Closed; }

  bool RangePoint(double t, double u[2]) const
  {
    double f[2];
    if (!this->Field.Evaluate(Along(this->Origin, this->Direction, t), f))
    {
      return false;
    }
    u[0] = this->Tracer.RangeMap.Normalise(0, f[0]);
    u[1] = this->Tracer.RangeMap.Normalise(1, f[1]);
    return true;
  }

  double InsideValue(int p, const double u[2]) const
  {
    return IsInside(this->Tracer.Polygons[p].Vertices, { u[0], u[1] }) ? -1.0 : 1.0;
  }

  bool Sample(double t, double u[2], double d[]) const
  {
    if (!this->RangePoint(t, u))
    {
      return false;
    }
    for (int p = 0; p < this->NumberOfPolygons(); ++p)
    {
      d[p] = this->Closed(p) ? this->InsideValue(p, u) : 0.0;
    }
    return true;
  }

  double Chord(int p, const double u0[2], const double u1[2], int* segment, bool* overlap) const
  {
    const std::vector<Point2>& v = this->Tracer.Polygons[p].Vertices;
    return FirstChordContact<double>(
      v.data(), static_cast<int>(v.size()), { u0[0], u0[1] }, { u1[0], u1[1] }, segment, overlap);
  }

  double Side(int p, int segment, const double u[2]) const
  {
    const std::vector<Point2>& v = this->Tracer.Polygons[p].Vertices;
    const Point2& a = v[segment];
    const Point2& b = v[segment + 1];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    return length > 0.0 ? Orient(a, b, { u[0], u[1] }) / length : 0.0;
  }

  double BoundaryValue(int p, int segment, double t) const
  {
    double u[2];
    if (!this->RangePoint(t, u))
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return this->Closed(p) ? this->InsideValue(p, u) : this->Side(p, segment, u);
  }

private:
  const ReferenceTracer& Tracer;
  const FieldSampler& Field;
  Vec3 Origin;
  Vec3 Direction;
};

/// The oracle's compositor: the first crossing along the ray ends it, whatever its opacity.
struct FirstHit
{
  double T = std::numeric_limits<double>::infinity();
  int Polygon = -1;
  bool Composite(const MarchHit<double>& hit)
  {
    this->T = hit.T;
    this->Polygon = hit.Polygon;
    return true;
  }
};
}

bool ReferenceTracer::TraceRay(const FieldSampler& field, const Vec3& origin, const Vec3& direction,
  double tMin, double tMax, double step, double* tHit, int* polygonHit) const
{
  // Fine fixed steps from tMin over the whole ray, pure bisection on the exact predicates:
  // the same march as the fast caster's, with the oracle's policy.
  const ExactRange range(*this, field, origin, direction);
  FirstHit first;
  MarchPolicy<double> policy;
  policy.Segment = step;
  policy.Guaranteed = false;
  policy.RefinementIterations = this->BisectionIterations;
  policy.Secant = false;
  RayMarch<ExactRange, FirstHit> march(range, first, policy, tMin);
  march.March(tMin, tMax, 0.0);
  march.Finish(tMax);
  if (first.Polygon < 0)
  {
    return false;
  }
  *tHit = first.T;
  *polygonHit = first.Polygon;
  return true;
}

Vec3 ReferenceTracer::Normal(
  const FieldSampler& field, int polygon, const Vec3& point, double h) const
{
  const TracerPolygon& p = this->Polygons[polygon];
  auto rangePoint = [&](const Vec3& x, Point2& u) {
    double f[2];
    if (!field.Evaluate(x, f))
    {
      return false;
    }
    u = { this->RangeMap.Normalise(0, f[0]), this->RangeMap.Normalise(1, f[1]) };
    return true;
  };
  std::size_t segment = 0;
  if (!p.Closed)
  {
    Point2 u;
    if (!rangePoint(point, u))
    {
      return { 0.0, 0.0, 0.0 };
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s + 1 < p.Vertices.size(); ++s)
    {
      const double d = SegmentDistanceSquared(u, p.Vertices[s], p.Vertices[s + 1]);
      if (d < best)
      {
        best = d;
        segment = s;
      }
    }
  }
  Vec3 gradient = { 0.0, 0.0, 0.0 };
  for (int a = 0; a < 3; ++a)
  {
    Vec3 plus = point, minus = point;
    plus[a] += h;
    minus[a] -= h;
    Point2 up, um;
    const bool okPlus = rangePoint(plus, up);
    const bool okMinus = rangePoint(minus, um);
    if (!okPlus || !okMinus)
    {
      // One-sided difference at the border of the data.
      Point2 u0;
      if (!rangePoint(point, u0))
      {
        return { 0.0, 0.0, 0.0 };
      }
      gradient[a] = okPlus
        ? (this->Side(polygon, up, segment) - this->Side(polygon, u0, segment)) / h
        : okMinus ? (this->Side(polygon, u0, segment) - this->Side(polygon, um, segment)) / h
                  : 0.0;
      continue;
    }
    gradient[a] = (this->Side(polygon, up, segment) - this->Side(polygon, um, segment)) / (2.0 * h);
  }
  return Normalized(gradient);
}

TraceResult ReferenceTracer::Trace(const FieldSampler& field, const TracerGrid& grid) const
{
  TraceResult result;
  result.Width = this->Width;
  result.Height = this->Height;
  const std::size_t pixels = static_cast<std::size_t>(this->Width) * this->Height;
  result.Distance.assign(pixels, std::numeric_limits<double>::infinity());
  result.Polygon.assign(pixels, -1);
  result.Normal.assign(pixels, Vec3{ 0.0, 0.0, 0.0 });
  const double step = this->StepVoxels * grid.MinimumSpacing();
  const double h = 1e-4 * grid.MinimumSpacing();
  vtkSMPTools::For(0, this->Height, [&](vtkIdType rowBegin, vtkIdType rowEnd) {
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      for (int i = 0; i < this->Width; ++i)
      {
        Vec3 origin, direction;
        this->Camera.Ray(i + 0.5, j + 0.5, this->Width, this->Height, origin, direction);
        double t0, t1;
        if (!ClipToGrid(grid, origin, direction, &t0, &t1))
        {
          continue;
        }
        double t;
        int polygon;
        if (!this->TraceRay(field, origin, direction, t0, t1, step, &t, &polygon))
        {
          continue;
        }
        const std::size_t pixel = static_cast<std::size_t>(j) * this->Width + i;
        result.Distance[pixel] = t;
        result.Polygon[pixel] = polygon;
        Vec3 n = this->Normal(field, polygon, Along(origin, direction, t), h);
        if (vtkMath::Dot(n, direction) > 0.0)
        {
          n = { -n[0], -n[1], -n[2] };
        }
        result.Normal[pixel] = n;
      }
    }
  });
  return result;
}
} // namespace fibersurfaces
