// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFiberSignedDistanceField.h"

#include "FiberRangeGeometry.h"
#include "vtkFiberPolygonSet.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <sstream>
#include <chrono>
#include <cmath>

using fibersurfaces::Point2;

namespace
{
/// A boundary segment clipped to the region where distances below the clamp can occur, in
/// float, with what the inner loop needs precomputed.
struct ClippedSegment
{
  float Ax, Ay, Dx, Dy, InvLength2;
};

/// Liang-Barsky clip of [a, b] to the box [lo, hi]^2; false when nothing is left.
bool ClipSegment(Point2& a, Point2& b, double lo, double hi)
{
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = { b[0] - a[0], b[1] - a[1] };
  for (int c = 0; c < 2; ++c)
  {
    const double p[2] = { -d[c], d[c] };
    const double q[2] = { a[c] - lo, hi - a[c] };
    for (int k = 0; k < 2; ++k)
    {
      if (p[k] == 0.0)
      {
        if (q[k] < 0.0)
        {
          return false;
        }
      }
      else
      {
        const double r = q[k] / p[k];
        if (p[k] < 0.0)
        {
          t0 = std::max(t0, r);
        }
        else
        {
          t1 = std::min(t1, r);
        }
      }
    }
  }
  if (t0 > t1)
  {
    return false;
  }
  const Point2 start = { a[0] + t0 * d[0], a[1] + t0 * d[1] };
  const Point2 end = { a[0] + t1 * d[0], a[1] + t1 * d[1] };
  a = start;
  b = end;
  return true;
}

struct PolygonPlaneBuilder
{
  std::vector<Point2> Vertices; // normalised, clean
  bool Closed = true;
  std::vector<ClippedSegment> Segments;
  int Resolution = 0;
  float MaxDistance = 2.0f;
  float* Plane = nullptr;
  // The clamp of the segment parameter t. Kept as data members rather than literals on
  // purpose: with literal 0 and 1, GCC (under the default -ftrapping-math) sinks `t * Dx` into
  // the clamp's branches, folds it to `Dx * 0.0` there and then refuses to if-convert and
  // vectorise the inner loop because that product "could trap". Loaded values cannot be folded.
  float TMin = 0.0f;
  float TMax = 1.0f;

  void Prepare()
  {
    const std::size_t n = this->Vertices.size();
    // Points of a segment farther than MaxDistance from [0,1]^2 cannot be the nearest point
    // of any texel within the clamp, so clipping to this box keeps every unclamped value exact.
    const double lo = -this->MaxDistance;
    const double hi = 1.0 + this->MaxDistance;
    for (std::size_t s = 0; s < fibersurfaces::SegmentCount(n, this->Closed); ++s)
    {
      Point2 a = this->Vertices[s];
      Point2 b = this->Vertices[(s + 1) % n];
      if (!ClipSegment(a, b, lo, hi))
      {
        continue;
      }
      ClippedSegment seg;
      seg.Ax = static_cast<float>(a[0]);
      seg.Ay = static_cast<float>(a[1]);
      seg.Dx = static_cast<float>(b[0] - a[0]);
      seg.Dy = static_cast<float>(b[1] - a[1]);
      const float len2 = seg.Dx * seg.Dx + seg.Dy * seg.Dy;
      seg.InvLength2 = len2 > 0.0f ? 1.0f / len2 : 0.0f;
      this->Segments.push_back(seg);
    }
  }

  void BuildRows(int rowBegin, int rowEnd) const
  {
    const int r = this->Resolution;
    const float maxD2 = this->MaxDistance * this->MaxDistance;
    const float tMin = this->TMin;
    const float tMax = this->TMax;
    std::vector<float> best(r);
    std::vector<float> xs(r);
    std::vector<double> crossings;
    for (int i = 0; i < r; ++i)
    {
      xs[i] = (i + 0.5f) / r;
    }
    const std::size_t n = this->Vertices.size();
    for (int j = rowBegin; j < rowEnd; ++j)
    {
      const float py = (j + 0.5f) / r;
      std::fill(best.begin(), best.end(), maxD2);
      for (const ClippedSegment& s : this->Segments)
      {
        // Copies in locals: `out` is a float* and could otherwise alias the segment's fields.
        const float sx = s.Ax;
        const float dx = s.Dx;
        const float dy = s.Dy;
        const float invLength2 = s.InvLength2;
        const float ay = py - s.Ay;
        const float ayDy = ay * dy;
        const float* x = xs.data();
        float* out = best.data();
        for (int i = 0; i < r; ++i)
        {
          const float ax = x[i] - sx;
          float t = (ax * dx + ayDy) * invLength2;
          // One comparison per select (no nested ternary) so that if-conversion need not
          // speculate a comparison either.
          t = t > tMin ? t : tMin;
          t = t < tMax ? t : tMax;
          const float ex = ax - t * dx;
          const float ey = ay - t * dy;
          const float d2 = ex * ex + ey * ey;
          const float o = out[i];
          out[i] = d2 < o ? d2 : o;
        }
      }
      float* row = this->Plane + static_cast<std::size_t>(j) * r;
      for (int i = 0; i < r; ++i)
      {
        row[i] = std::sqrt(best[i]);
      }
      if (!this->Closed)
      {
        continue;
      }
      // Even-odd scanline: the unclipped edges (in double) crossing this row, sorted; a texel
      // is inside when an odd number of crossings lie to its right, as in IsInside().
      crossings.clear();
      const Point2 p = { 0.0, static_cast<double>(py) };
      for (std::size_t s = 0; s < n; ++s)
      {
        const Point2& a = this->Vertices[s];
        const Point2& b = this->Vertices[(s + 1) % n];
        if ((a[1] <= p[1]) != (b[1] <= p[1]))
        {
          crossings.push_back(a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
      }
      std::sort(crossings.begin(), crossings.end());
      // Texel i is inside when the number of crossings with x > xs[i] is odd.
      std::size_t right = crossings.size();
      std::size_t next = 0; // first crossing with x > current texel
      for (int i = 0; i < r; ++i)
      {
        while (next < crossings.size() && crossings[next] <= xs[i])
        {
          ++next;
        }
        right = crossings.size() - next;
        if (right % 2 == 1)
        {
          row[i] = -row[i];
        }
      }
    }
  }
};
}

vtkStandardNewMacro(vtkFiberSignedDistanceField);

vtkFiberSignedDistanceField::vtkFiberSignedDistanceField() = default;
vtkFiberSignedDistanceField::~vtkFiberSignedDistanceField() = default;

void vtkFiberSignedDistanceField::SetPolygons(vtkFiberPolygonSet* polygons)
{
  if (this->Polygons != polygons)
  {
    this->Polygons = polygons;
    this->Modified();
  }
}

vtkFiberPolygonSet* vtkFiberSignedDistanceField::GetPolygons()
{
  return this->Polygons;
}

int vtkFiberSignedDistanceField::Update()
{
  const vtkMTimeType inputTime =
    std::max(this->GetMTime(), this->Polygons ? this->Polygons->GetMTime() : vtkMTimeType(0));
  if (this->BuildTime != 0 && inputTime <= this->BuildTime)
  {
    this->LastBuildMilliseconds = 0.0;
    return static_cast<int>(std::count(this->Valid.begin(), this->Valid.end(), true));
  }
  const auto start = std::chrono::steady_clock::now();
  const fibersurfaces::FiberRangeMap map =
    fibersurfaces::FiberRangeMap::FromDataRange(this->Range1, this->Range2);
  const int polygonCount = this->Polygons ? this->Polygons->GetNumberOfPolygons() : 0;
  const std::size_t texels = static_cast<std::size_t>(this->Resolution) * this->Resolution;
  this->Planes.resize(polygonCount);
  this->Valid.assign(polygonCount, false);
  std::vector<PolygonPlaneBuilder> builders;
  builders.reserve(polygonCount);
  for (int p = 0; p < polygonCount; ++p)
  {
    std::vector<float>& plane = this->Planes[p];
    std::string reason;
    bool valid = this->Polygons->IsValid(p, &reason);
    for (const Point2& v : valid ? this->Polygons->GetCleanVertices(p) : std::vector<Point2>())
    {
      if (!map.IsRepresentable(map.Normalise(v)))
      {
        valid = false;
        std::ostringstream text;
        text << "a vertex lies more than 1e9 range widths outside the data range (" << v[0] << ", "
             << v[1] << ")";
        reason = text.str();
        break;
      }
    }
    if (!valid)
    {
      plane.assign(texels, static_cast<float>(this->MaximumDistance));
      vtkWarningMacro(<< "Control polygon " << p << " is ignored: " << reason << ".");
      continue;
    }
    // Valid, but most likely a vertex dragged across an edge: say how its inside is decided.
    // (The pairwise test is quadratic; huge polygons skip it rather than slow every edit.)
    if (this->Polygons->GetClosed(p) && this->Polygons->GetCleanVertices(p).size() <= 2000 &&
      this->Polygons->IsSelfIntersecting(p))
    {
      vtkWarningMacro(<< "Control polygon " << p
                      << " intersects itself: its inside follows the even-odd rule (where "
                         "lobes overlap they cancel).");
    }
    // Every texel of a valid polygon's plane is written by BuildRows.
    plane.resize(texels);
    builders.emplace_back();
    PolygonPlaneBuilder& builder = builders.back();
    for (const Point2& v : this->Polygons->GetCleanVertices(p))
    {
      builder.Vertices.push_back(map.Normalise(v));
    }
    builder.Closed = this->Polygons->GetClosed(p);
    builder.Resolution = this->Resolution;
    builder.MaxDistance = static_cast<float>(this->MaximumDistance);
    builder.Plane = plane.data();
    builder.Prepare();
    this->Valid[p] = true;
  }
  const int validCount = static_cast<int>(builders.size());

  // One parallel loop over the rows of all planes: the STDThread backend of VTK 9.2 starts a
  // fresh thread pool per vtkSMPTools::For (about 0.2 ms on 2 cores), more than a small
  // plane costs. For the same reason a build of less work than that runs as one chunk, which
  // every backend executes inline on the calling thread.
  const vtkIdType r = this->Resolution;
  const vtkIdType rows = r * validCount;
  double work = 0.0; // texel x segment evaluations (+1 per texel for the root and the sign)
  for (const PolygonPlaneBuilder& builder : builders)
  {
    work += static_cast<double>(r) * r * (builder.Segments.size() + 1);
  }
  const vtkIdType grain = work < 262144.0
    ? std::max<vtkIdType>(rows, 1)
    : std::max<vtkIdType>(16, rows / (8 * std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads())));
  vtkSMPTools::For(0, rows, grain, [&builders, r](vtkIdType begin, vtkIdType end) {
    while (begin < end)
    {
      const vtkIdType b = begin / r;
      const vtkIdType rowBegin = begin % r;
      const vtkIdType rowEnd = std::min(r, rowBegin + (end - begin));
      builders[b].BuildRows(static_cast<int>(rowBegin), static_cast<int>(rowEnd));
      begin += rowEnd - rowBegin;
    }
  });
  this->BuildTime = inputTime;
  this->LastBuildMilliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return validCount;
}

int vtkFiberSignedDistanceField::GetNumberOfPlanes() const
{
  return static_cast<int>(this->Planes.size());
}

const float* vtkFiberSignedDistanceField::GetPlane(int p) const
{
  return (p >= 0 && p < this->GetNumberOfPlanes()) ? this->Planes[p].data() : nullptr;
}

bool vtkFiberSignedDistanceField::GetPolygonValid(int p) const
{
  return p >= 0 && p < static_cast<int>(this->Valid.size()) && this->Valid[p];
}

double vtkFiberSignedDistanceField::Sample(int p, double u1, double u2) const
{
  const float* plane = this->GetPlane(p);
  if (!plane)
  {
    return this->MaximumDistance;
  }
  const int r = this->Resolution;
  auto texelCoordinate = [r](double u, int* i0, double* w) {
    double x = u * r - 0.5;
    x = std::min(static_cast<double>(r - 1), std::max(0.0, x));
    *i0 = std::min(r - 2, static_cast<int>(std::floor(x)));
    *w = x - *i0;
  };
  int i, j;
  double wx, wy;
  texelCoordinate(u1, &i, &wx);
  texelCoordinate(u2, &j, &wy);
  const float* row0 = plane + static_cast<std::size_t>(j) * r;
  const float* row1 = row0 + r;
  return (1 - wy) * ((1 - wx) * row0[i] + wx * row0[i + 1]) +
    wy * ((1 - wx) * row1[i] + wx * row1[i + 1]);
}

vtkSmartPointer<vtkImageData> vtkFiberSignedDistanceField::ToImageData() const
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int r = this->Resolution;
  image->SetDimensions(r, r, 1);
  image->SetSpacing(1.0 / r, 1.0 / r, 1.0);
  image->SetOrigin(0.5 / r, 0.5 / r, 0.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("SignedDistance");
  const int planes = std::max(1, this->GetNumberOfPlanes());
  values->SetNumberOfComponents(planes);
  values->SetNumberOfTuples(static_cast<vtkIdType>(r) * r);
  for (vtkIdType t = 0; t < static_cast<vtkIdType>(r) * r; ++t)
  {
    for (int p = 0; p < planes; ++p)
    {
      values->SetTypedComponent(t, p,
        p < this->GetNumberOfPlanes() ? this->Planes[p][t]
                                      : static_cast<float>(this->MaximumDistance));
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

void vtkFiberSignedDistanceField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Range1: " << this->Range1[0] << " " << this->Range1[1] << "\n";
  os << indent << "Range2: " << this->Range2[0] << " " << this->Range2[1] << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "NumberOfPlanes: " << this->GetNumberOfPlanes() << "\n";
  os << indent << "LastBuildMilliseconds: " << this->LastBuildMilliseconds << "\n";
}
