// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberRayMarch.h
 * @brief The march along one ray that brackets and refines fiber-surface crossings, shared by
 * the fast CPU ray caster (float) and the CPU reference tracer (double). No VTK, no OpenGL.
 *
 * A ray is a parameter t; a *range model* says what the bivariate field and the polygons are
 * at t; the march decides where to sample, finds the brackets in which a polygon boundary is
 * crossed, refines each crossing, sorts the crossings of one bracket along the ray and hands
 * them, front to back, to a *compositor* that says when the ray is done. This is the loop of
 * the shader (FiberSurfaceTraversal.glsl: fiberFindCrossing; FiberSurfaceShading.glsl:
 * fiberResolveBracket, fiberRefine):
 *
 * - a bracket is the stretch between the previous sample and the current one; both must hold
 *   data (a sample without data ends the bracket chain, so no crossing is reported across a
 *   no-data gap);
 * - a closed polygon is crossed where the sign of its boundary value (negative inside)
 *   changes; an open polyline where the range-space chord of the bracket meets one of its
 *   segments (ChordMeetsSegment: decided by the sides of the samples, so a crossing through
 *   a sample is found once), refined on the side function of the crossed segment;
 * - a chord that lies on a segment's line and overlaps it (the range of a region lying on the
 *   polyline itself) is a hit at its first touching point, once per overlap: the chords
 *   after it that overlap too are not hits again;
 * - fixed steps sample the global grid t0 + k * segment, so that skipping empty space on or
 *   off samples the same points; guaranteed steps are |d| / (slope G), never below the
 *   minimum step, with G the speed bound of the stretch (range units per unit of t) and slope
 *   the policy's DistanceSlope;
 * - the cost of a guaranteed ray is bounded: where the ray runs along a boundary (more than
 *   FloorRunLimit steps in a row at the floor, e.g. data lying on a polyline or on a polygon
 *   edge over a region), the floor doubles at each further step up to the fixed segment, and
 *   falls back to the minimum step once a step is longer than the floor again. Such a
 *   stretch is sampled as fixed steps would; RanAlongBoundary() says that it happened;
 * - refinement runs on real samples: secant steps kept inside the bracket alternating with
 *   bisection, until the bracket is shorter than RefinementTolerance or the iterations are
 *   spent, then a final secant (Secant); or plain bisection returning the first point past
 *   the crossing (the reference tracer's oracle).
 *
 * The caller drives the stretches: March() for a stretch where crossings may happen,
 * Interrupt() where one starts that none can reach (it closes the open bracket and forgets
 * it), Finish() at the end of the ray. The fast caster drives them from the macrocell DDA, the
 * reference tracer with one stretch over the whole ray.
 *
 * Range model (Real is float or double):
 * @code
 *   using Real = ...;
 *   static constexpr int MaximumNumberOfPolygons = ...;
 *   int NumberOfPolygons() const;
 *   bool Closed(int polygon) const;
 *   // u(t) and the boundary value of every closed polygon (any value for open ones); false,
 *   // with u and d left unspecified, where there is no data.
 *   bool Sample(Real t, Real u[2], Real d[]) const;
 *   // First chord parameter in [0, 1] where [u0, u1] meets open polyline p, or < 0; the
 *   // crossed segment, and whether that contact is a collinear overlap (FirstChordContact).
 *   Real Chord(int polygon, const Real u0[2], const Real u1[2], int* segment, bool* overlap) const;
 *   // Signed side of u relative to segment `segment` of open polyline p.
 *   Real Side(int polygon, int segment, const Real u[2]) const;
 *   // The function whose sign change marks p's boundary, at t: d for closed polygons, Side for
 *   // open ones; NaN where there is no data.
 *   Real BoundaryValue(int polygon, int segment, Real t) const;
 * @endcode
 * Compositor: `bool Composite(const MarchHit<Real>& hit)`, called front to back, returns true
 * when the ray is done (an opaque hit, or saturated opacity).
 */
#ifndef FiberRayMarch_h
#define FiberRayMarch_h

#include "FiberRenderSettings.h" // for the defaults of MarchPolicy

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fibersurfaces
{
/// One refined crossing: where along the ray, which polygon, and (open polylines) which segment.
template <typename Real>
struct MarchHit
{
  Real T;
  int Polygon;
  int Segment;
};

/// Where to sample and how to refine.
template <typename Real>
struct MarchPolicy
{
  // fixed step, and the first guaranteed step without a sample
  Real Segment = Real(FiberRenderSettings::DefaultSegmentSize);
  bool Guaranteed = false; // range-space sphere tracing instead of fixed steps
  // the floor of a guaranteed step
  Real MinimumStep = Real(FiberRenderSettings::DefaultMinimumStep);
  int RefinementIterations = FiberRenderSettings::DefaultRefinementIterations;
  bool Secant = true; // secant/bisection + final secant; false: bisection, first point past
  /// Secant refinement stops early once the bracket is this short (units of t): the final
  /// secant lies inside it, so the crossing is then within this of the result. 0: always
  /// RefinementIterations steps.
  Real RefinementTolerance = Real(0);
  /// Fixed steps: leave out the grid samples that no crossing can be near (RayMarch::March).
  /// Needs a model whose d[] are, for every polygon, lower bounds on the distance to its
  /// boundary (signed for closed polygons, unsigned for open ones) that change sign only on
  /// the boundary.
  bool SkipByDistance = false;
  /// How much d[] can change per unit of range-space distance, for the distance jumps of
  /// SkipByDistance and the guaranteed steps: sqrt(2) for a bilinear distance-field lookup, 1
  /// where every d[] is a lower bound on the distance to its boundary (of its sign, changing
  /// sign only there).
  Real DistanceSlope = Real(1.41421356);
  /// Consecutive guaranteed steps at the floor after which the floor starts to grow. An
  /// approach to a crossing reaches the floor for a step or two; a silhouette that grazes a
  /// surface (radius 10 voxels, within a minimum step of it) for some hundreds; data lying on
  /// a boundary over a region for the whole stretch (160 s for a 64 x 64 frame before the
  /// floor could grow). 256 steps of 1e-4 voxel: 0.026 voxel along the boundary.
  static constexpr int FloorRunLimit = 256;
};

/// std::floor, without the library call that baseline x86-64 (no SSE4.1 round) makes of it
/// for float: the truncation, less 1 where it rounded up; the same value for every float
/// (zero's sign aside), std::floor itself beyond 2^23 (already integral) and for NaN.
template <typename Real>
inline Real Floor(Real x)
{
  if constexpr (std::is_same<Real, float>::value)
  {
    if (std::abs(x) < 8388608.0f)
    {
      const float truncated = static_cast<float>(static_cast<int>(x));
      return truncated > x ? truncated - 1.0f : truncated;
    }
  }
  return std::floor(x);
}

template <typename Model, typename Compositor>
class RayMarch
{
public:
  using Real = typename Model::Real;
  static constexpr int Capacity = Model::MaximumNumberOfPolygons;

  /// `gridOrigin` is t0 of the fixed-step grid t0 + k * segment (the ray's entry).
  RayMarch(
    const Model& model, Compositor& compositor, const MarchPolicy<Real>& policy, Real gridOrigin)
    : Range(model)
    , Sink(compositor)
    , Policy(policy)
    , GridOrigin(gridOrigin)
    , Polygons(std::min(model.NumberOfPolygons(), Capacity))
  {
    for (int p = 0; p < this->Polygons; ++p)
    {
      this->HasOpen = this->HasOpen || !model.Closed(p);
    }
  }

  bool Done() const { return this->Finished; }
  bool HasPreviousSample() const { return this->HavePrevious; }
  /// Whether a guaranteed stretch of this ray ran along a boundary (its floor grew).
  bool RanAlongBoundary() const { return this->FloorGrew; }
  /// Samples taken by the march (refinement and shading evaluations not included).
  std::uint64_t NumberOfSamples() const { return this->Samples; }

  /// Samples the stretch [a, b] in which crossings may happen; `speed` bounds |du/dt| there
  /// (0: no variation; guaranteed steps then take one step to b).
  void March(Real a, Real b, Real speed)
  {
    this->Enter(a);
    if (this->Policy.Guaranteed)
    {
      // No step of |d| / (slope speed) can jump over a sign change: d changes by at most
      // DistanceSlope per unit of range-space distance (sqrt(2) for a bilinear distance-field
      // lookup, 1 for lower bounds on the distance), and u by at most speed per unit of t.
      // The step per unit of distance, once per stretch: each step waits for the sample before
      // it, so a multiplication there instead of a division shortens the whole chain. Finite
      // even for a vanishing speed, so that a zero distance still steps by the minimum.
      const Real perDistance = speed > Real(0)
        ? std::min(Real(1) / (this->Policy.DistanceSlope * speed), std::numeric_limits<Real>::max())
        : Real(0);
      Real t = a;
      for (int i = 0; i < 1000000 && !this->Finished && t < b; ++i)
      {
        Real step = this->Policy.Segment;
        if (this->HavePrevious)
        {
          step = b - t;
          if (speed > Real(0))
          {
            const Real reach = this->Nearest() * perDistance;
            if (!(reach > this->StepFloor))
            {
              // At the floor: a run of them is a ray along a boundary, not an approach.
              if (++this->FloorRun > MarchPolicy<Real>::FloorRunLimit)
              {
                this->StepFloor = std::min(Real(2) * this->StepFloor,
                  std::max(this->Policy.Segment, this->Policy.MinimumStep));
                this->FloorGrew = true;
              }
            }
            else
            {
              this->FloorRun = 0;
              this->StepFloor = this->Policy.MinimumStep;
            }
            // Never below 2-4 float ulps of t either (as the shader), so that t always moves on.
            step = std::max(std::max(reach, this->StepFloor), Real(2.4e-7) * std::abs(t));
          }
        }
        t = std::min(t + step, b);
        this->Sample(t);
      }
      return;
    }
    this->MarchGrid(this->FirstGridIndexAfter(a), b, speed);
  }

  /// The start of a live stretch at a: its first sample when no bracket is open.
  void Enter(Real a)
  {
    if (!this->HavePrevious)
    {
      this->Sample(a);
    }
  }

  /// Fixed steps: the index k of the first grid sample t0 + k * segment after a, as March
  /// computes it for the stretch that starts at a.
  Real FirstGridIndexAfter(Real a) const
  {
    return Floor((a - this->GridOrigin) / this->Policy.Segment) + Real(1);
  }

  /// Fixed steps: where grid sample k is.
  Real GridTime(Real k) const { return this->GridOrigin + k * this->Policy.Segment; }

  /// Fixed steps: the grid samples k = first, first + 1, ... while t0 + k * segment <= b;
  /// returns the index after the last one considered. March() of a stretch [a, b] is Enter(a)
  /// and MarchGrid(FirstGridIndexAfter(a), b, speed); a caller that knows more about where
  /// crossings can be may cover a stretch's grid samples with several calls.
  ///
  /// With SkipByDistance some samples are left out without changing any bracket in which a
  /// boundary is crossed: after a sample whose smallest distance is r, no boundary is within
  /// r / (slope speed) along the ray (DistanceSlope: sqrt(2), the guaranteed steps' bound, for a
  /// bilinear distance lookup; 1 for lower bounds on the distance), so every grid sample
  /// before the last one within that reach (and at most b) has that sample's signs, and no
  /// bracket between them is crossed; those samples are skipped. The last grid sample at or
  /// before b is always taken, so the bracket that reaches beyond b is the plain march's.
  /// `speed` must bound |du/dt| from above and be +inf where a sample may have no data
  /// (skipping one would join brackets that the plain march keeps apart).
  Real MarchGrid(Real first, Real b, Real speed)
  {
    const Real segment = this->Policy.Segment;
    // 1 / (slope speed), less a relative margin for the float error of the bound.
    Real reachPerDistance = Real(0);
    if (this->Policy.SkipByDistance && speed < std::numeric_limits<Real>::infinity())
    {
      reachPerDistance = speed > Real(0) ? Real(0.999) / (this->Policy.DistanceSlope * speed)
                                         : std::numeric_limits<Real>::infinity();
    }
    Real k = first;
    for (int i = 0; i < 100000000 && !this->Finished; ++i)
    {
      const Real t = this->GridOrigin + k * segment;
      if (t > b)
      {
        break;
      }
      this->Sample(t);
      k += Real(1);
      if (reachPerDistance > Real(0) && this->HavePrevious)
      {
        const Real nearest = this->Nearest();
        if (!(nearest > Real(0)))
        {
          continue;
        }
        const Real limit = std::min(t + nearest * reachPerDistance, b);
        if (this->GridOrigin + (k + Real(1)) * segment <= limit)
        {
          // The last grid sample at or before the limit, tested with the loop's own
          // expression so that rounding never skips the last grid sample at or before b.
          Real last = Floor((limit - this->GridOrigin) / segment);
          while (last > k && this->GridOrigin + last * segment > limit)
          {
            last -= Real(1);
          }
          k = std::max(k, last);
        }
      }
    }
    return k;
  }

  /// A stretch that no crossing can reach starts at t: close the open bracket there, then
  /// forget it (the next live stretch starts a new chain).
  void Interrupt(Real t)
  {
    if (this->HavePrevious)
    {
      if (this->PreviousT < t)
      {
        this->Sample(t);
      }
      this->HavePrevious = false;
      this->OverlapMask = 0;
    }
  }

  /// Closes the last bracket at the end of the ray.
  void Finish(Real tEnd)
  {
    if (!this->Finished && this->HavePrevious && this->PreviousT < tEnd)
    {
      this->Sample(tEnd);
    }
  }

  /// One march sample at t: tests the bracket from the previous sample, makes t the previous.
  void Sample(Real t)
  {
    ++this->Samples;
    Real u[2];
    Real d[Capacity]; // the model writes every polygon's (the fast one all of them)
    const bool valid = this->Range.Sample(t, u, d);
    if (this->HavePrevious && valid && this->MayCross(d))
    {
      this->Bracket(t, u, d);
    }
    if (!valid)
    {
      this->OverlapMask = 0; // a no-data gap ends an overlap
    }
    this->HavePrevious = valid;
    this->PreviousT = t;
    if (valid)
    {
      this->PreviousU[0] = u[0];
      this->PreviousU[1] = u[1];
      // A fixed-size copy when the capacity is small (no memcpy call per sample).
      if (Capacity <= 8)
      {
        std::copy(d, d + Capacity, this->PreviousD);
      }
      else
      {
        std::copy(d, d + this->Polygons, this->PreviousD);
      }
    }
  }

private:
  static Real Mix(Real a, Real b, Real w) { return a * (Real(1) - w) + b * w; }

  /// Float and 4 polygons: MayCross tests the first Polygons lanes at once.
  static constexpr bool FourFloatLanes = std::is_same<Real, float>::value && Capacity == 4;

  /// The smallest |d| of the previous sample.
  Real Nearest() const
  {
    Real nearest = std::abs(this->PreviousD[0]);
    for (int p = 1; p < this->Polygons; ++p)
    {
      nearest = std::min(nearest, std::abs(this->PreviousD[p]));
    }
    return nearest;
  }

  /// Whether the bracket ending at d1 may be crossed: some closed polygon changes sign, or
  /// there is an open polyline (its chord test is Bracket's).
  bool MayCross(const Real* d1) const
  {
    if (this->HasOpen)
    {
      return true;
    }
#if defined(__SSE2__)
    if constexpr (FourFloatLanes)
    {
      // The lanes' d < 0 (not their sign bits: -0 is not negative) in one compare each.
      const __m128 zero = _mm_setzero_ps();
      const int before = _mm_movemask_ps(_mm_cmplt_ps(_mm_loadu_ps(this->PreviousD), zero));
      const int after = _mm_movemask_ps(_mm_cmplt_ps(_mm_loadu_ps(d1), zero));
      return ((before ^ after) & ((1 << this->Polygons) - 1)) != 0;
    }
#endif
    bool change = false;
    for (int p = 0; p < this->Polygons; ++p)
    {
      change |= (this->PreviousD[p] < Real(0)) != (d1[p] < Real(0));
    }
    return change;
  }

  void Bracket(Real t1, const Real u1[2], const Real* d1)
  {
    MarchHit<Real> hits[Capacity];
    int count = 0;
    for (int p = 0; p < this->Polygons; ++p)
    {
      if (this->Range.Closed(p))
      {
        const Real d0 = this->PreviousD[p];
        if ((d0 < Real(0)) != (d1[p] < Real(0)))
        {
          hits[count++] = { this->Refine(p, 0, this->PreviousT, d0, t1, d1[p]), p, 0 };
        }
        continue;
      }
      int segment = 0;
      bool overlap = false;
      const Real s = this->Range.Chord(p, this->PreviousU, u1, &segment, &overlap);
      const unsigned bit = 1u << p;
      const bool overlapGoesOn = overlap && (this->OverlapMask & bit) != 0;
      this->OverlapMask =
        (s >= Real(0) && overlap) ? (this->OverlapMask | bit) : (this->OverlapMask & ~bit);
      if (s >= Real(0) && !overlapGoesOn)
      {
        const Real v0 = this->Range.Side(p, segment, this->PreviousU);
        const Real v1 = this->Range.Side(p, segment, u1);
        const Real t = ((v0 < Real(0)) != (v1 < Real(0)))
          ? this->Refine(p, segment, this->PreviousT, v0, t1, v1)
          : Mix(this->PreviousT, t1, s);
        hits[count++] = { t, p, segment };
      }
    }
    // Insertion sort along the ray (a handful of hits at most).
    for (int i = 1; i < count; ++i)
    {
      for (int j = i; j > 0 && hits[j].T < hits[j - 1].T; --j)
      {
        std::swap(hits[j], hits[j - 1]);
      }
    }
    for (int i = 0; i < count && !this->Finished; ++i)
    {
      this->Finished = this->Sink.Composite(hits[i]);
    }
  }

  /// A sign change of the boundary function in [ta, tb] (va and vb on opposite sides),
  /// refined on real samples. A sample without data counts as a's side: the crossing is then
  /// looked for between it and b.
  Real Refine(int polygon, int segment, Real ta, Real va, Real tb, Real vb) const
  {
    const Real tolerance = this->Policy.Secant ? this->Policy.RefinementTolerance : Real(0);
    for (int i = 0; i < this->Policy.RefinementIterations && !(tb - ta <= tolerance); ++i)
    {
      const Real w = (this->Policy.Secant && i % 2 == 0)
        ? std::min(Real(0.95), std::max(Real(0.05), va / (va - vb)))
        : Real(0.5);
      const Real tm = Mix(ta, tb, w);
      const Real vm = this->Range.BoundaryValue(polygon, segment, tm);
      if (!(vm == vm)) // no data
      {
        ta = tm;
      }
      else if ((vm < Real(0)) == (va < Real(0)))
      {
        ta = tm;
        va = vm;
      }
      else
      {
        tb = tm;
        vb = vm;
      }
    }
    if (!this->Policy.Secant)
    {
      return tb;
    }
    const Real denom = va - vb;
    return denom != Real(0) ? Mix(ta, tb, std::min(Real(1), std::max(Real(0), va / denom)))
                            : Real(0.5) * (ta + tb);
  }

  const Model& Range;
  Compositor& Sink;
  MarchPolicy<Real> Policy;
  Real GridOrigin;
  int Polygons;
  bool HasOpen = false;
  bool HavePrevious = false;
  unsigned OverlapMask = 0; // bit p: the last chord of open polyline p was a collinear overlap
  Real StepFloor = Policy.MinimumStep; // guaranteed steps' floor (grows along a boundary)
  int FloorRun = 0;                    // guaranteed steps in a row at the floor
  bool FloorGrew = false;
  bool Finished = false;
  Real PreviousT = Real(0);
  Real PreviousU[2] = { Real(0), Real(0) };
  Real PreviousD[Capacity] = {};
  std::uint64_t Samples = 0;
};
} // namespace fibersurfaces

#endif
