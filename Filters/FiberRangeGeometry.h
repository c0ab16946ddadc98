// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberRangeGeometry.h
 * @brief Plain C++ geometry in the 2D range space of a field pair (no VTK, no OpenGL).
 *
 * Everything that decides whether a point (f1, f2) lies inside, outside or on a control
 * polygon lives here so that the CPU reference tracer, the SDF builder, the unit tests and
 * the GLSL (which mirrors these formulas) agree on one definition:
 *
 * - **Normalised range space.** Data values are mapped per component to [0, 1] with a
 *   FiberRangeMap (min, width). A constant field gets a tiny symmetric range (see
 *   FiberRangeMap::FromDataRange) so that the map stays invertible.
 * - **Sign rule.** A point is inside a closed polygon when a ray from it towards +u1 crosses
 *   the polygon boundary an odd number of times (even-odd rule). This is what makes
 *   self-intersecting polygons well defined: overlapping lobes cancel, as in SVG's "evenodd".
 *   Orientation (clockwise or not) does not matter. The half-open crossing test
 *   (a.y <= y < b.y or b.y <= y < a.y) counts a vertex exactly on the ray once.
 * - **Distance.** Exact Euclidean distance to the closest segment. The signed distance is
 *   negative inside. It is 1-Lipschitz, which the macrocell skip and the guaranteed-hit
 *   marching rely on.
 * - **Precision.** The per-segment primitives (distance, crossing, side, chord) are templates
 *   on the scalar type: the fast CPU ray caster evaluates them in float, as the GLSL does.
 */
#ifndef FiberRangeGeometry_h
#define FiberRangeGeometry_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace fibersurfaces
{
using Point2 = std::array<double, 2>;

/// Affine map from data units of (f1, f2) to normalised range space [0,1]^2.
struct FiberRangeMap
{
  double Min[2] = { 0.0, 0.0 };
  double Max[2] = { 1.0, 1.0 }; // the data maximum itself (not Min + Width, which may round)
  double Width[2] = { 1.0, 1.0 }; // Max - Min: +inf for ranges wider than the largest double
  /// Half of the width, always finite: Normalise works on halved values, which gives the same
  /// correctly rounded result as (v - Min) / Width (halving is exact) and cannot overflow for
  /// ranges such as [-1e308, 1e308].
  double HalfWidth[2] = { 0.5, 0.5 };

  /// Builds a map from finite data ranges. A zero-width (constant) range, or one narrower
  /// than the smallest normal double, is widened symmetrically by max(|v|, 1) * 1e-6 so that
  /// the constant maps to 0.5 and polygons still map consistently; a non-finite range
  /// becomes [0, 1].
  static FiberRangeMap FromDataRange(const double range1[2], const double range2[2])
  {
    FiberRangeMap map;
    const double* ranges[2] = { range1, range2 };
    for (int c = 0; c < 2; ++c)
    {
      double lo = ranges[c][0];
      double hi = ranges[c][1];
      if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo)
      {
        lo = 0.0;
        hi = 1.0;
      }
      // Constant, or so narrow (subnormal) that halving it would lose it: widen.
      if (!(hi > lo) || !(0.5 * hi - 0.5 * lo >= std::numeric_limits<double>::min()))
      {
        const double pad = std::max(std::abs(lo), 1.0) * 1e-6;
        const double largest = std::numeric_limits<double>::max();
        hi = std::min(lo + pad, largest); // at the ends of the double range the widening
        lo = std::max(lo - pad, -largest); // becomes one-sided rather than overflow
      }
      map.Min[c] = lo;
      map.Max[c] = hi;
      map.Width[c] = hi - lo;
      map.HalfWidth[c] = 0.5 * hi - 0.5 * lo;
    }
    return map;
  }

  static bool IsConstantRange(const double range[2]) { return !(range[1] > range[0]); }

  double Normalise(int component, double value) const
  {
    return (0.5 * value - 0.5 * this->Min[component]) / this->HalfWidth[component];
  }
  Point2 Normalise(const Point2& v) const { return { this->Normalise(0, v[0]), this->Normalise(1, v[1]) }; }
  /// Normalised coordinates beyond this many range widths are refused: double arithmetic on
  /// them (crossings, distances) would lose more than 1e-7 of the range, and beyond ~1e308
  /// they are not even finite.
  static constexpr double MaximumNormalisedMagnitude = 1e9;
  bool IsRepresentable(const Point2& u) const
  {
    return std::abs(u[0]) <= MaximumNormalisedMagnitude && std::abs(u[1]) <= MaximumNormalisedMagnitude;
  }

  double Denormalise(int component, double u) const
  {
    return 2.0 * (0.5 * this->Min[component] + u * this->HalfWidth[component]);
  }
};

/// A point of the range plane in the precision of the caller: double for the polygon model,
/// the SDF builder and the reference tracer, float for the fast CPU ray caster (which must
/// compute what the GLSL computes). The primitives below are templates on it, so that every
/// path evaluates the same formulas; the Point2 overloads keep braced arguments working.
template <typename T>
using RangePoint = std::array<T, 2>;

/// Squared distance from p to the segment [a, b] (a degenerate segment is a point), as
/// w - t e with w = p - a, e = b - a and t clamped to [0, 1] (the shader's formula).
template <typename T>
inline T SegmentDistanceSquared(const RangePoint<T>& p, const RangePoint<T>& a, const RangePoint<T>& b)
{
  const T ex = b[0] - a[0];
  const T ey = b[1] - a[1];
  const T wx = p[0] - a[0];
  const T wy = p[1] - a[1];
  const T len2 = ex * ex + ey * ey;
  T t = T(0);
  if (len2 > T(0))
  {
    t = (wx * ex + wy * ey) / len2;
    t = std::min(T(1), std::max(T(0), t));
  }
  const T rx = wx - t * ex;
  const T ry = wy - t * ey;
  return rx * rx + ry * ry;
}
inline double SegmentDistanceSquared(const Point2& p, const Point2& a, const Point2& b)
{
  return SegmentDistanceSquared<double>(p, a, b);
}

/// The point of the segment [a, b] closest to p (a degenerate segment is a point).
inline Point2 ClosestPointOnSegment(const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b[0] - a[0];
  const double dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double t = 0.0;
  if (len2 > 0.0)
  {
    t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2;
    t = std::min(1.0, std::max(0.0, t));
  }
  return { a[0] + t * dx, a[1] + t * dy };
}

/// Does the horizontal ray from p towards +x cross the segment [a, b]? Half-open in y so that
/// a vertex on the ray is counted once, and horizontal edges never count.
template <typename T>
inline bool RayCrossesSegment(const RangePoint<T>& p, const RangePoint<T>& a, const RangePoint<T>& b)
{
  if ((a[1] <= p[1]) == (b[1] <= p[1]))
  {
    return false;
  }
  const T x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
  return x > p[0];
}
inline bool RayCrossesSegment(const Point2& p, const Point2& a, const Point2& b)
{
  return RayCrossesSegment<double>(p, a, b);
}

/// Number of vertices' segments: a closed polygon of n vertices has n, an open one n - 1.
inline std::size_t SegmentCount(std::size_t vertexCount, bool closed)
{
  if (vertexCount < 2)
  {
    return 0;
  }
  return closed ? vertexCount : vertexCount - 1;
}

/// Unsigned distance from p to the polyline or polygon boundary.
inline double BoundaryDistance(const std::vector<Point2>& verts, bool closed, const Point2& p)
{
  if (verts.empty())
  {
    return HUGE_VAL;
  }
  if (verts.size() == 1)
  {
    return std::sqrt(SegmentDistanceSquared(p, verts[0], verts[0]));
  }
  double best = HUGE_VAL;
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < SegmentCount(n, closed); ++s)
  {
    best = std::min(best, SegmentDistanceSquared(p, verts[s], verts[(s + 1) % n]));
  }
  return std::sqrt(best);
}

/// Even-odd inside test for a closed polygon.
inline bool IsInside(const std::vector<Point2>& verts, const Point2& p)
{
  bool inside = false;
  const std::size_t n = verts.size();
  for (std::size_t s = 0; s < n; ++s)
  {
    if (RayCrossesSegment(p, verts[s], verts[(s + 1) % n]))
    {
      inside = !inside;
    }
  }
  return inside;
}

/// Exact signed distance: negative inside a closed polygon; open polylines are unsigned.
inline double SignedDistance(const std::vector<Point2>& verts, bool closed, const Point2& p)
{
  const double d = BoundaryDistance(verts, closed, p);
  return (closed && IsInside(verts, p)) ? -d : d;
}

/// Twice the signed area (shoelace); positive for counter-clockwise vertex order.
inline double TwiceSignedArea(const std::vector<Point2>& verts)
{
  double sum = 0.0;
  const std::size_t n = verts.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2& a = verts[i];
    const Point2& b = verts[(i + 1) % n];
    sum += a[0] * b[1] - b[0] * a[1];
  }
  return sum;
}

/// Orientation of the triangle (a, b, c): > 0 counter-clockwise, < 0 clockwise, 0 collinear.
/// For an open polyline's segment [a, b] this is the signed side of c.
template <typename T>
inline T Orient(const RangePoint<T>& a, const RangePoint<T>& b, const RangePoint<T>& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
inline double Orient(const Point2& a, const Point2& b, const Point2& c)
{
  return Orient<double>(a, b, c);
}

/// The transversal case of a chord/segment intersection: the chord [p, q] and the segment
/// [a, b] are not parallel and cross (or touch) at chord parameter *s in [0, 1]. Parallel
/// pairs return false here; ChordCrossesSegment adds their collinear overlaps, while the
/// GPU's chord test (and the fast CPU caster that mirrors it) leaves them to the next bracket.
template <typename T>
inline bool ChordCrossesSegmentTransversally(const RangePoint<T>& p, const RangePoint<T>& q,
  const RangePoint<T>& a, const RangePoint<T>& b, T* s)
{
  const T rx = q[0] - p[0];
  const T ry = q[1] - p[1];
  const T ex = b[0] - a[0];
  const T ey = b[1] - a[1];
  const T denom = rx * ey - ry * ex;
  if (denom == T(0))
  {
    return false;
  }
  const T wx = a[0] - p[0];
  const T wy = a[1] - p[1];
  const T t = (wx * ey - wy * ex) / denom; // along the chord
  const T u = (wx * ry - wy * rx) / denom; // along the segment
  if (!(t >= T(0) && t <= T(1) && u >= T(0) && u <= T(1)))
  {
    return false;
  }
  *s = t;
  return true;
}

/**
 * Intersection of the chord [p, q] (a ray segment mapped into range space) with the segment
 * [a, b]. Returns true and the chord parameter s in [0, 1] of the crossing when they properly
 * cross or touch; collinear overlaps report the first touching point. This is the test that
 * open polylines need, since they have no inside whose sign could change.
 */
inline bool ChordCrossesSegment(const Point2& p, const Point2& q, const Point2& a, const Point2& b, double* s)
{
  const double rx = q[0] - p[0];
  const double ry = q[1] - p[1];
  if (rx * (b[1] - a[1]) - ry * (b[0] - a[0]) != 0.0)
  {
    return ChordCrossesSegmentTransversally<double>(p, q, a, b, s);
  }
  // Parallel: only a collinear overlap can touch.
  const double wx = a[0] - p[0];
  const double wy = a[1] - p[1];
  if (wx * ry - wy * rx != 0.0)
  {
    return false;
  }
  const double rr = rx * rx + ry * ry;
  if (rr == 0.0)
  {
    // The chord is a point: touching if it lies on the segment.
    if (SegmentDistanceSquared(p, a, b) == 0.0)
    {
      *s = 0.0;
      return true;
    }
    return false;
  }
  const double t0 = (wx * rx + wy * ry) / rr;
  const double t1 = ((b[0] - p[0]) * rx + (b[1] - p[1]) * ry) / rr;
  const double lo = std::max(0.0, std::min(t0, t1));
  const double hi = std::min(1.0, std::max(t0, t1));
  if (lo > hi)
  {
    return false;
  }
  *s = lo;
  return true;
}

/// First crossing of the chord [p, q] with any segment of a polyline/polygon boundary.
/// Returns the smallest chord parameter, or a negative value when there is none.
inline double FirstChordCrossing(const std::vector<Point2>& verts, bool closed, const Point2& p, const Point2& q, std::size_t* segmentIndex = nullptr)
{
  double best = -1.0;
  const std::size_t n = verts.size();
  for (std::size_t seg = 0; seg < SegmentCount(n, closed); ++seg)
  {
    double s;
    if (ChordCrossesSegment(p, q, verts[seg], verts[(seg + 1) % n], &s) && (best < 0.0 || s < best))
    {
      best = s;
      if (segmentIndex)
      {
        *segmentIndex = seg;
      }
    }
  }
  return best;
}

/// Do the segments [a, b] and [c, d] properly cross (interiors intersect at one point)?
inline bool SegmentsProperlyCross(const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const double o1 = Orient(a, b, c);
  const double o2 = Orient(a, b, d);
  const double o3 = Orient(c, d, a);
  const double o4 = Orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}
} // namespace fibersurfaces

#endif
