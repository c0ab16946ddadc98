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
  double Max[2] = { 1.0, 1.0 };   // the data maximum itself (not Min + Width, which may round)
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
        hi = std::min(lo + pad, largest);  // at the ends of the double range the widening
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
  Point2 Normalise(const Point2& v) const
  {
    return { this->Normalise(0, v[0]), this->Normalise(1, v[1]) };
  }
  /// Normalised coordinates beyond this many range widths are refused: double arithmetic on
  /// them (crossings, distances) would lose more than 1e-7 of the range, and beyond ~1e308
  /// they are not even finite.
  static constexpr double MaximumNormalisedMagnitude = 1e9;
  bool IsRepresentable(const Point2& u) const
  {
    return std::abs(u[0]) <= MaximumNormalisedMagnitude &&
      std::abs(u[1]) <= MaximumNormalisedMagnitude;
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
inline T SegmentDistanceSquared(
  const RangePoint<T>& p, const RangePoint<T>& a, const RangePoint<T>& b)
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
inline bool RayCrossesSegment(
  const RangePoint<T>& p, const RangePoint<T>& a, const RangePoint<T>& b)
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

/// How a range-space chord meets a segment of an open polyline.
enum class ChordContact
{
  None,
  Crossing, // the chord passes from one side of the segment to the other, within it
  Overlap   // both ends lie exactly on the segment's line and the chord overlaps it
};

/**
 * Where the chord [p, q] (a ray's bracket mapped into range space) meets the segment [a, b].
 *
 * A crossing is decided by the sides of the chord's ends, Orient(a, b, .) < 0 or not, and not
 * by the chord's own parameters: consecutive chords share their end sample, whose side is
 * computed once in the same way, so a crossing through (or rounding onto) a shared sample is
 * found by exactly one of the two chords. A parametric test with [0, 1] bounds on each chord
 * drops such a crossing when both parameters round past their ends, which guaranteed steps
 * (landing on the boundary itself) make common. A point exactly on the line belongs to the
 * non-negative side: a chord that ends on the segment is crossed by the next chord that
 * leaves to the negative side.
 *
 * Collinear chords (both sides exactly 0) that overlap the segment are an Overlap, at the
 * first touching point: the range of a region lying on the polyline itself.
 * *s is the chord parameter in [0, 1] of the contact.
 */
template <typename T>
inline ChordContact ChordMeetsSegment(const RangePoint<T>& p, const RangePoint<T>& q,
  const RangePoint<T>& a, const RangePoint<T>& b, T* s)
{
  const T ex = b[0] - a[0];
  const T ey = b[1] - a[1];
  const T length2 = ex * ex + ey * ey;
  if (!(length2 > T(0)))
  {
    return ChordContact::None; // a point, not a segment
  }
  const T sideP = Orient<T>(a, b, p);
  const T sideQ = Orient<T>(a, b, q);
  if ((sideP < T(0)) != (sideQ < T(0)))
  {
    // The line is crossed; is the crossing point within the segment? A few ulps of slack, so
    // that a crossing through the vertex two segments share is not lost to both.
    const T w = sideP / (sideP - sideQ);
    const T x = p[0] + w * (q[0] - p[0]) - a[0];
    const T y = p[1] + w * (q[1] - p[1]) - a[1];
    const T along = (x * ex + y * ey) / length2;
    const T slack = T(8) * std::numeric_limits<T>::epsilon();
    if (!(along >= -slack && along <= T(1) + slack))
    {
      return ChordContact::None;
    }
    *s = w;
    return ChordContact::Crossing;
  }
  if (sideP != T(0) || sideQ != T(0))
  {
    return ChordContact::None;
  }
  // On the segment's line: the chord's parameters of the segment's ends.
  const T rx = q[0] - p[0];
  const T ry = q[1] - p[1];
  const T rr = rx * rx + ry * ry;
  if (!(rr > T(0)))
  {
    const T along = ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / length2;
    if (along >= T(0) && along <= T(1))
    {
      *s = T(0);
      return ChordContact::Overlap;
    }
    return ChordContact::None;
  }
  const T t0 = ((a[0] - p[0]) * rx + (a[1] - p[1]) * ry) / rr;
  const T t1 = ((b[0] - p[0]) * rx + (b[1] - p[1]) * ry) / rr;
  const T lo = std::max(T(0), std::min(t0, t1));
  const T hi = std::min(T(1), std::max(t0, t1));
  if (lo > hi)
  {
    return ChordContact::None;
  }
  *s = lo;
  return ChordContact::Overlap;
}

/// Does the chord [p, q] meet the segment [a, b] (ChordMeetsSegment, double)?
inline bool ChordCrossesSegment(
  const Point2& p, const Point2& q, const Point2& a, const Point2& b, double* s)
{
  return ChordMeetsSegment<double>(p, q, a, b, s) != ChordContact::None;
}

/**
 * The first contact of the chord [p, q] with the segments of a polyline, in `vertices`
 * (RangePoint<T>, `count` of them, open: count - 1 segments): the smallest chord parameter,
 * or a negative value when there is none, with its segment and whether it is an Overlap.
 * The fast caster (float), the reference tracer (double) and the shader's fiberChord share
 * this rule.
 */
template <typename T>
inline T FirstChordContact(const RangePoint<T>* vertices, int count, const RangePoint<T>& p,
  const RangePoint<T>& q, int* segment, bool* overlap)
{
  T best = T(-1);
  *segment = 0;
  *overlap = false;
  for (int k = 0; k + 1 < count; ++k)
  {
    T s;
    const ChordContact contact = ChordMeetsSegment<T>(p, q, vertices[k], vertices[k + 1], &s);
    if (contact != ChordContact::None && (best < T(0) || s < best))
    {
      best = s;
      *segment = k;
      *overlap = contact == ChordContact::Overlap;
    }
  }
  return best;
}

/// First contact of the chord [p, q] with any segment of a polyline/polygon boundary
/// (ChordMeetsSegment). Returns the smallest chord parameter, or a negative value when there
/// is none.
inline double FirstChordCrossing(const std::vector<Point2>& verts, bool closed, const Point2& p,
  const Point2& q, std::size_t* segmentIndex = nullptr)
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
inline bool SegmentsProperlyCross(
  const Point2& a, const Point2& b, const Point2& c, const Point2& d)
{
  const double o1 = Orient(a, b, c);
  const double o2 = Orient(a, b, d);
  const double o3 = Orient(c, d, a);
  const double o4 = Orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}
} // namespace fibersurfaces

#endif
