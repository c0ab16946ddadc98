// Fiber surfaces, range-space distance: where a normalised value pair u = (u1, u2) lies with
// respect to the polygons. Every function here mirrors one of Filters/FiberRangeGeometry.h
// (the definitions the SDF builder, the CPU reference tracer and the unit tests share).
// Distances of all polygons travel together in one vec4 (one component per polygon).
//
// llvmpipe runs every loop body at least once per sample, masked or not (its loops test
// for active pixels at the end), so the sample path has as few loops as it can: the closed
// polygons' sign test is one vector comparison, and the open polylines' chord test is only
// compiled in when some drawn polygon is open (FIBER_OPEN_POLYLINES, set by the mapper).

/// Which of the 4 vec4 components are drawn polygons, closed polygons and open polylines
/// (set once per ray by fiberPolygonMasks()).
bvec4 g_fiberDrawn;
bvec4 g_fiberClosedDrawn;
bvec4 g_fiberOpenDrawn;

/// Bit p: the last chord of open polyline p was a collinear overlap (the range of a region on
/// the polyline itself), which is a hit only where it starts (fibersurfaces::RayMarch's
/// OverlapMask): as after fiberBracketCrosses, and as before the bracket it tested. Cleared
/// at the start of a ray and whenever the bracket chain breaks (fiberAcceptSample).
int g_fiberOverlapMask;
int g_fiberOverlapBefore;

void fiberPolygonMasks()
{
  g_fiberDrawn = lessThan(vec4(0.0, 1.0, 2.0, 3.0), vec4(float(fiber_polygonCount)));
  bvec4 closed = greaterThan(fiber_closed, vec4(0.5));
  g_fiberClosedDrawn = bvec4(vec4(g_fiberDrawn) * vec4(closed));
  g_fiberOpenDrawn = bvec4(vec4(g_fiberDrawn) * (vec4(1.0) - vec4(closed)));
}

float fiberCross(vec2 a, vec2 b)
{
  return a.x * b.y - a.y * b.x;
}

/// Exact signed distance of u to polygon `poly` (negative inside, even-odd rule with the
/// same half-open crossing test); unsigned for open polylines. Mirrors
/// fibersurfaces::SignedDistance (BoundaryDistance, IsInside).
float fiberExactDistance(int poly, vec2 u)
{
  int start = fiber_vertexStart[poly];
  int count = fiber_vertexCount[poly];
  bool closed = fiber_closed[poly] > 0.5;
  int segments = closed ? count : count - 1;
  float best = 1e30;
  bool inside = false;
  for (int s = 0; s < segments; ++s)
  {
    vec2 a = fiber_vertices[start + s];
    vec2 b = fiber_vertices[start + (s + 1 == count ? 0 : s + 1)];
    vec2 e = b - a;
    vec2 w = u - a;
    float len2 = dot(e, e);
    float t = len2 > 0.0 ? clamp(dot(w, e) / len2, 0.0, 1.0) : 0.0;
    vec2 r = w - t * e;
    best = min(best, dot(r, r));
    if (closed && ((a.y <= u.y) != (b.y <= u.y)))
    {
      float x = a.x + (u.y - a.y) * e.x / e.y;
      if (x > u.x)
      {
        inside = !inside;
      }
    }
  }
  float d = count > 0 ? sqrt(best) : 2.0;
  // Inside and exactly on the boundary: negative, not -0 (FiberRayCaster's InsideOnTheBoundary).
  return inside ? -max(d, 1e-30) : d;
}

/// Distances of u to every polygon. The SDF texture lookup is within sqrt(2) texels of the
/// exact distance, so where it says a polygon is more than two texels away its sign is
/// right, and |d| minus 1.5 texels is a safe (smaller) distance for sphere tracing; only
/// nearer than that does the exact mode evaluate the polygon's segments.
vec4 fiberDistance(vec2 u)
{
  vec4 d = texture(fiber_sdf, u);
  if (fiber_exact == 0)
  {
    return d;
  }
  float texel = 1.0 / fiber_sdfResolution;
  for (int poly = 0; poly < fiber_polygonCount; ++poly)
  {
    float lookup = d[poly];
    if (((fiber_exact >> poly) & 1) == 1)
    {
      d[poly] = abs(lookup) < 2.0 * texel ? fiberExactDistance(poly, u)
                                          : sign(lookup) * (abs(lookup) - 1.5 * texel);
    }
  }
  return d;
}

/// First contact of the range-space chord [p, q] with open polyline `poly`: the chord
/// parameter in [0, 1], or -1. `segment` receives the segment met, `overlap` whether the
/// contact is a collinear overlap. Mirrors fibersurfaces::FirstChordContact
/// (ChordMeetsSegment): a crossing is decided by the sides of p and q (fiberSide's sign),
/// which consecutive chords share, so a crossing through a sample is found exactly once.
float fiberChord(int poly, vec2 p, vec2 q, out int segment, out bool overlap)
{
  float best = -1.0;
  segment = 0;
  overlap = false;
  int start = fiber_vertexStart[poly];
  for (int s = 0; s + 1 < fiber_vertexCount[poly]; ++s)
  {
    vec2 a = fiber_vertices[start + s];
    vec2 b = fiber_vertices[start + s + 1];
    vec2 e = b - a;
    float length2 = dot(e, e);
    float sideP = fiberCross(e, p - a);
    float sideQ = fiberCross(e, q - a);
    float w = -1.0;
    bool collinear = false;
    if (!(length2 > 0.0))
    {
      // a point, not a segment
    }
    else if ((sideP < 0.0) != (sideQ < 0.0))
    {
      float c = sideP / (sideP - sideQ);
      float along = dot(p + c * (q - p) - a, e) / length2;
      w = (along >= -1e-6 && along <= 1.0 + 1e-6) ? c : -1.0;
    }
    else if (sideP == 0.0 && sideQ == 0.0)
    {
      vec2 r = q - p;
      float rr = dot(r, r);
      if (rr > 0.0)
      {
        float t0 = dot(a - p, r) / rr;
        float t1 = dot(b - p, r) / rr;
        float lo = max(0.0, min(t0, t1));
        float hi = min(1.0, max(t0, t1));
        w = lo <= hi ? lo : -1.0;
      }
      else
      {
        float along = dot(p - a, e) / length2;
        w = (along >= 0.0 && along <= 1.0) ? 0.0 : -1.0;
      }
      collinear = true;
    }
    if (w >= 0.0 && (best < 0.0 || w < best))
    {
      best = w;
      segment = s;
      overlap = collinear;
    }
  }
  return best;
}

/// Signed side of u relative to segment `segment` of open polyline `poly`. Mirrors
/// fibersurfaces::Orient.
float fiberSide(int poly, int segment, vec2 u)
{
  int start = fiber_vertexStart[poly];
  vec2 a = fiber_vertices[start + segment];
  vec2 b = fiber_vertices[start + segment + 1];
  return fiberCross(b - a, u - a);
}

/// Does some polygon boundary lie between the samples (u0, d0) and (u1, d1)? A closed
/// polygon's distance changes sign, or the chord crosses an open polyline. Detection only:
/// the crossing is located later, once, by fiberResolveBracket.
bool fiberBracketCrosses(vec2 u0, vec4 d0, vec2 u1, vec4 d1)
{
  bvec4 signChange = notEqual(lessThan(d0, vec4(0.0)), lessThan(d1, vec4(0.0)));
  bool crosses = any(bvec4(vec4(signChange) * vec4(g_fiberClosedDrawn)));
#if FIBER_OPEN_POLYLINES
  g_fiberOverlapBefore = g_fiberOverlapMask;
  for (int poly = 0; poly < fiber_polygonCount; ++poly)
  {
    if (g_fiberOpenDrawn[poly])
    {
      int segment;
      bool overlap;
      float s = fiberChord(poly, u0, u1, segment, overlap);
      int bit = 1 << poly;
      bool overlapGoesOn = overlap && (g_fiberOverlapBefore & bit) != 0;
      g_fiberOverlapMask = (s >= 0.0 && overlap) ? (g_fiberOverlapMask | bit) : (g_fiberOverlapMask & ~bit);
      crosses = crosses || (s >= 0.0 && !overlapGoesOn);
    }
  }
#endif
  return crosses;
}

/// Could some polygon boundary cross the range box (min1, max1, min2, max2)? The SDF is
/// 1-Lipschitz, so no when |d(centre)| exceeds the half diagonal, plus two texels: the
/// bilinear lookup is within sqrt(2) texels of the exact distance, so the test is
/// conservative for exact distances too. Empty boxes (no finite value: +inf/-inf) never are.
/// The CPU twin of the interval bounds is fibersurfaces::ComputeMacrocellRanges
/// (Filters/FiberMacrocellGrid.h), which builds the boxes.
bool fiberLive(vec4 box)
{
  vec2 lo = box.xz;
  vec2 hi = box.yw;
  if (!(lo.x <= hi.x && lo.y <= hi.y))
  {
    return false;
  }
  vec2 centre = 0.5 * (lo + hi);
  vec2 clamped = clamp(centre, vec2(0.0), vec2(1.0));
  float reach = 0.5 * length(hi - lo) + length(centre - clamped) + 2.0 / fiber_sdfResolution;
  vec4 d = abs(texture(fiber_sdf, clamped));
  return any(bvec4(vec4(lessThanEqual(d, vec4(reach))) * vec4(g_fiberDrawn)));
}
