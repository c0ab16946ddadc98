// SPDX-License-Identifier: BSD-3-Clause
// Closed-form fiber surfaces of the Prism and Revolution test volumes, shared by the tracer
// tests and the rendering accuracy tests.
#ifndef FiberClosedForms_h
#define FiberClosedForms_h

#include "FiberRangeGeometry.h"
#include "FiberReferenceTracer.h"

#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace fibertest
{
constexpr double Inf = std::numeric_limits<double>::infinity();
using fibersurfaces::Point2;
using fibersurfaces::Vec3;

struct ClosedFormHit
{
  double T = Inf;
  Vec3 Normal = { 0, 0, 0 };
};

/// Prism: the polygon's segments extruded over z in [-1, 1], first hit in [t0, t1].
inline ClosedFormHit PrismHit(
  const std::vector<Point2>& verts, bool closed, const Vec3& o, const Vec3& d, double t0, double t1)
{
  ClosedFormHit hit;
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < fibersurfaces::SegmentCount(n, closed); ++s)
  {
    const Point2& a = verts[s];
    const Point2& b = verts[(s + 1) % n];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double denom = d[0] * ey - d[1] * ex;
    if (denom == 0.0)
    {
      continue;
    }
    const double wx = a[0] - o[0], wy = a[1] - o[1];
    const double t = (wx * ey - wy * ex) / denom;
    const double u = (wx * d[1] - wy * d[0]) / denom;
    if (u >= 0 && u <= 1 && t >= t0 && t <= t1 && t < hit.T)
    {
      hit.T = t;
      const double len = std::hypot(ex, ey);
      hit.Normal = { ey / len, -ex / len, 0.0 };
    }
  }
  return hit;
}

/// Revolution: each segment (r0, z0)-(r1, z1) revolved about z is a cone, cylinder or disk.
inline double RevolutionHit(
  const std::vector<Point2>& verts, const Vec3& o, const Vec3& d, double t0, double t1)
{
  double best = Inf;
  auto consider = [&](double t) {
    if (t >= t0 && t <= t1 && t < best)
    {
      best = t;
    }
  };
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < n; ++s)
  {
    const double r0 = verts[s][0], z0 = verts[s][1];
    const double r1 = verts[(s + 1) % n][0], z1 = verts[(s + 1) % n][1];
    if (z0 == z1)
    {
      if (d[2] == 0.0)
        continue;
      const double t = (z0 - o[2]) / d[2];
      const double r = std::hypot(o[0] + t * d[0], o[1] + t * d[1]);
      if (r >= std::min(r0, r1) && r <= std::max(r0, r1))
        consider(t);
      continue;
    }
    const double k = (r1 - r0) / (z1 - z0);
    const double A = r0 + (o[2] - z0) * k;
    const double B = d[2] * k;
    const double qa = d[0] * d[0] + d[1] * d[1] - B * B;
    const double qb = 2.0 * (o[0] * d[0] + o[1] * d[1] - A * B);
    const double qc = o[0] * o[0] + o[1] * o[1] - A * A;
    std::vector<double> roots;
    if (std::abs(qa) < 1e-14)
    {
      if (qb != 0.0)
        roots.push_back(-qc / qb);
    }
    else
    {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc >= 0)
      {
        roots.push_back((-qb - std::sqrt(disc)) / (2 * qa));
        roots.push_back((-qb + std::sqrt(disc)) / (2 * qa));
      }
    }
    for (double t : roots)
    {
      const double z = o[2] + t * d[2];
      if (z >= std::min(z0, z1) && z <= std::max(z0, z1) && A + B * t >= 0)
        consider(t);
    }
  }
  return best;
}

/// Pappus: the area of a closed (r, z) polygon's boundary revolved about z, and the volume
/// of its inside revolved.
inline void RevolvedMeasures(const std::vector<Point2>& verts, double* area, double* volume)
{
  *area = 0.0;
  double moment = 0.0; // integral of r over the polygon
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < n; ++s)
  {
    const double r0 = verts[s][0], z0 = verts[s][1];
    const double r1 = verts[(s + 1) % n][0], z1 = verts[(s + 1) % n][1];
    *area += 3.14159265358979323846 * (r0 + r1) * std::hypot(r1 - r0, z1 - z0);
    moment += (r0 * z1 - r1 * z0) * (r0 + r1) / 6.0;
  }
  *volume = 2.0 * 3.14159265358979323846 * std::abs(moment);
}

/// rms and largest distance, in voxels, of points (x, y, z) to the surface of revolution of a
/// closed (r, z) polygon's boundary, measured in (r, z) = (hypot(x, y), z): a mesh of the
/// Revolution test volume against its closed form.
inline std::pair<double, double> RevolutionVertexDistances(
  vtkPoints* points, const std::vector<Point2>& verts, double voxel)
{
  double sum = 0.0, worst = 0.0;
  const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    const double d =
      fibersurfaces::BoundaryDistance(verts, true, { std::hypot(x[0], x[1]), x[2] }) / voxel;
    sum += d * d;
    worst = std::max(worst, d);
  }
  return { std::sqrt(sum / std::max<vtkIdType>(1, n)), worst };
}
}

#endif
