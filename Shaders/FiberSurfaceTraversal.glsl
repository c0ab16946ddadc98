// Fiber surfaces, traversal: the sample loop. It walks the macrocells with a 3D DDA and takes
// samples in the live ones, and does nothing else: each iteration steps at most one
// macrocell and takes at most one sample, and stops at the first bracket a boundary crosses.
// Locating, sorting and shading the crossing happen once per bracket, after the loop
// (FiberSurfaceShading.glsl). On a software rasteriser such as llvmpipe every statement of a
// loop body runs for the whole group of pixels, masked or not, so code that is needed once per
// hit must not sit in the loop.
//
// The samples are exactly the ones of a nested "for each macrocell: for each sample" walk:
// - fixed segments: the global grid t0 + k * segment (t0 = ray entry), so that skipping on or
//   off samples the same points;
// - guaranteed hits: steps of |d| / (slope G), G the macrocell's bound on |du/ds|, slope 1
//   with exact distances and sqrt(2) for the SDF lookup alone;
// - an entry sample where a live stretch starts without a previous sample, a closing sample
//   at the entry of a dead macrocell that ends a live stretch (after which the bracket is
//   forgotten), and a closing sample at the end of the ray.
// All marching happens in voxel index space q along a unit direction, so segment sizes are in
// voxels whatever the spacing.

// The ray.
vec3 g_fiberQ0;       // ray start, index space
vec3 g_fiberDir;      // unit ray direction, index space
vec3 g_fiberRayDirDs; // ray direction, dataset space (for lighting)
float g_fiberT0;      // where the fixed-step grid starts: the ray's entry, or a piece's whole box entry
float g_fiberTEnd;    // ray exit from the grid, or the opaque geometry in front of it

// The macrocell walk.
vec3 g_fiberCell;
vec3 g_fiberTNext;
vec3 g_fiberTDelta;
vec3 g_fiberStepDir;
float g_fiberCellIn;  // the ray's stretch [in, out] through the current macrocell
float g_fiberCellOut;
bool g_fiberCellLive;
float g_fiberCellSpeed;
bool g_fiberEntryPending; // live stretch starts here without a previous sample
bool g_fiberClosePending; // dead macrocell after a live stretch: close the bracket at its entry
float g_fiberGridK;       // fixed segments: index of the next grid sample
float g_fiberCursor;      // guaranteed hits: where the last sample in this macrocell was
float g_fiberStepFloor;   // guaranteed hits: the step floor (grows along a boundary)
int g_fiberFloorRun;      // guaranteed hits: steps in a row at the floor
bool g_fiberFinalTaken;   // the closing sample at the end of the ray was taken
bool g_fiberCloseAtEnd;   // take it: not where a piece's ray leaves into the next piece
bool g_fiberOwnHits;      // guaranteed steps in a piece: keep only the hits in g_fiberKeep*
vec3 g_fiberKeepLo;       // the half-open owned box [lo, hi) across faces shared with other
vec3 g_fiberKeepHi;       // pieces (-/+1e30 at the whole volume's faces)
int g_fiberIterations;

// The bracket: the previous and the current sample.
bool g_fiberHavePrev;
float g_fiberPrevT;
vec4 g_fiberPrevD;
vec2 g_fiberPrevU;
float g_fiberCurT;
vec4 g_fiberCurD;
vec2 g_fiberCurU;
bool g_fiberCurValid;
bool g_fiberForgetCur; // the current sample closes a live stretch

/// Starts the macrocell that contains the ray at g_fiberCellIn.
void fiberEnterCell()
{
  g_fiberCellOut = min(min(g_fiberTNext.x, g_fiberTNext.y), min(g_fiberTNext.z, g_fiberTEnd));
  ivec3 cell = ivec3(g_fiberCell);
  g_fiberCellLive = fiber_skipEmpty == 0 || fiberLive(texelFetch(fiber_macrocells, cell, 0));
  g_fiberCellSpeed = texelFetch(fiber_macrocellSpeed, cell, 0).r;
  g_fiberEntryPending = g_fiberCellLive && !g_fiberHavePrev;
  g_fiberClosePending = !g_fiberCellLive && g_fiberHavePrev;
  g_fiberGridK = floor((g_fiberCellIn - g_fiberT0) / fiber_segment) + 1.0;
  g_fiberCursor = g_fiberCellIn;
}

/// Sets up the walk of the ray q0 + t dir, t in [tStart, tEnd], with the fixed-step grid
/// tGrid + k * segment (tGrid <= tStart).
void fiberBeginRay(float tStart, float tEnd, float tGrid)
{
  g_fiberT0 = tGrid;
  g_fiberTEnd = tEnd;
  g_fiberHavePrev = false;
  g_fiberOverlapMask = 0;
  g_fiberStepFloor = fiber_minimumStep;
  g_fiberFloorRun = 0;
  g_fiberFinalTaken = false;
  g_fiberIterations = 0;
  float n = fiber_macrocellSize;
  vec3 safeDir = vec3(abs(g_fiberDir.x) > 1e-12 ? g_fiberDir.x : 1e-12,
    abs(g_fiberDir.y) > 1e-12 ? g_fiberDir.y : 1e-12, abs(g_fiberDir.z) > 1e-12 ? g_fiberDir.z : 1e-12);
  vec3 inv = 1.0 / safeDir;
  g_fiberStepDir = sign(safeDir);
  g_fiberCell = clamp(floor((g_fiberQ0 + tStart * g_fiberDir) / n), vec3(0.0), fiber_macrocellCount - vec3(1.0));
  g_fiberTNext = ((g_fiberCell + max(g_fiberStepDir, vec3(0.0))) * n - g_fiberQ0) * inv;
  g_fiberTDelta = n * abs(inv);
  g_fiberCellIn = tStart;
  fiberEnterCell();
}

/// Has the current macrocell a sample left to take?
bool fiberCellHasSample()
{
  if (!g_fiberCellLive)
  {
    return g_fiberClosePending;
  }
  if (g_fiberEntryPending)
  {
    return true;
  }
  return fiber_guaranteed == 1 ? g_fiberCursor < g_fiberCellOut
                               : g_fiberT0 + g_fiberGridK * fiber_segment <= g_fiberCellOut;
}

/// Takes the next sample of the current macrocell (fiberCellHasSample() must be true): its
/// position, and whether it closes a live stretch.
float fiberTakeSampleInCell(out bool forget)
{
  forget = !g_fiberCellLive;
  g_fiberClosePending = false;
  if (!g_fiberCellLive || g_fiberEntryPending)
  {
    g_fiberEntryPending = false;
    return g_fiberCellIn;
  }
  if (fiber_guaranteed == 1)
  {
    // Range-space sphere tracing: no step of |d| / (slope speed) can jump over a sign
    // change. The bilinear SDF lookup changes by at most sqrt(2) per unit of range distance;
    // exact mode's distances are lower bounds on the distance to the boundary (exact near it,
    // the lookup less 1.5 texels elsewhere), so slope 1 holds there (as the C++ caster).
    float step = fiber_segment;
    if (g_fiberHavePrev)
    {
      vec4 d = mix(vec4(1e30), abs(g_fiberPrevD), vec4(g_fiberDrawn));
      float nearest = min(min(d.x, d.y), min(d.z, d.w));
      // One slope for all polygons: sqrt(2) as soon as one of them is on its lookup alone.
      float slope = fiber_exact == (1 << fiber_polygonCount) - 1 ? 1.0 : 1.41421356;
      float reach = nearest / (slope * g_fiberCellSpeed);
      // A run of more than FIBER_FLOOR_RUN_LIMIT steps at the floor is a ray along a boundary
      // (data lying on an edge or a polyline): the floor doubles up to the segment, and falls
      // back once a step is longer (fibersurfaces::RayMarch::FloorRunLimit).
      bool atFloor = !(reach > g_fiberStepFloor);
      g_fiberFloorRun = atFloor ? g_fiberFloorRun + 1 : 0;
      g_fiberStepFloor = !atFloor ? fiber_minimumStep
        : (g_fiberFloorRun > FIBER_FLOOR_RUN_LIMIT ? min(2.0 * g_fiberStepFloor, max(fiber_segment, fiber_minimumStep))
                                                   : g_fiberStepFloor);
      // Never below 2-4 float ulps of the cursor either, so that it always moves on.
      step = g_fiberCellSpeed > 0.0
        ? max(max(reach, g_fiberStepFloor), 2.4e-7 * g_fiberCursor)
        : (g_fiberCellOut - g_fiberCursor);
    }
    g_fiberCursor = min(g_fiberCursor + step, g_fiberCellOut);
    return g_fiberCursor;
  }
  float t = g_fiberT0 + g_fiberGridK * fiber_segment;
  g_fiberGridK += 1.0;
  return t;
}

/// Steps to the next macrocell; false when the walk is over (the ray's end was reached, or
/// the ray left the grid).
bool fiberStepCell()
{
  if (g_fiberCellOut >= g_fiberTEnd)
  {
    return false;
  }
  if (g_fiberTNext.x <= g_fiberTNext.y && g_fiberTNext.x <= g_fiberTNext.z)
  {
    g_fiberCell.x += g_fiberStepDir.x;
    g_fiberTNext.x += g_fiberTDelta.x;
  }
  else if (g_fiberTNext.y <= g_fiberTNext.z)
  {
    g_fiberCell.y += g_fiberStepDir.y;
    g_fiberTNext.y += g_fiberTDelta.y;
  }
  else
  {
    g_fiberCell.z += g_fiberStepDir.z;
    g_fiberTNext.z += g_fiberTDelta.z;
  }
  g_fiberCellIn = g_fiberCellOut;
  if (any(lessThan(g_fiberCell, vec3(0.0))) || any(greaterThanEqual(g_fiberCell, fiber_macrocellCount)))
  {
    return false;
  }
  fiberEnterCell();
  return true;
}

#define FIBER_NO_SAMPLE 0
#define FIBER_SAMPLE 1
#define FIBER_RAY_OVER 2

/// Where this iteration samples: in the current macrocell, or after stepping one macrocell
/// (which may have no sample to take, e.g. a dead one), or at the end of the ray.
int fiberNextSample(out float t, out bool forget)
{
  forget = false;
  t = g_fiberTEnd;
  if (!fiberCellHasSample() && (g_fiberFinalTaken || !fiberStepCell()))
  {
    // The walk is over: close the last bracket at the end of the ray, once.
    bool close = !g_fiberFinalTaken && g_fiberHavePrev && g_fiberCloseAtEnd;
    g_fiberFinalTaken = true;
    return close ? FIBER_SAMPLE : FIBER_RAY_OVER;
  }
  if (!fiberCellHasSample())
  {
    return FIBER_NO_SAMPLE; // a macrocell with nothing to sample (dead, or between grid points)
  }
  t = fiberTakeSampleInCell(forget);
  return FIBER_SAMPLE;
}

/// The current sample becomes the previous one (the bracket moves on).
void fiberAcceptSample()
{
  g_fiberHavePrev = g_fiberCurValid && !g_fiberForgetCur;
  g_fiberOverlapMask = g_fiberHavePrev ? g_fiberOverlapMask : 0;
  g_fiberPrevT = g_fiberCurT;
  g_fiberPrevD = g_fiberCurD;
  g_fiberPrevU = g_fiberCurU;
}

/// Marches to the next bracket that a polygon boundary crosses: true with the bracket in
/// g_fiberPrev* .. g_fiberCur* (call fiberAcceptSample() once it is resolved), false when the
/// ray is over.
bool fiberFindCrossing()
{
  for (; g_fiberIterations < FIBER_MAX_MARCH_ITERATIONS; ++g_fiberIterations)
  {
    float t;
    bool forget;
    int next = fiberNextSample(t, forget);
    if (next == FIBER_RAY_OVER)
    {
      return false;
    }
    if (next == FIBER_SAMPLE)
    {
      vec2 u = fiberField(g_fiberQ0 + t * g_fiberDir);
      bool valid = fiberValid(u);
      g_fiberCurT = t;
      g_fiberCurU = u;
      g_fiberCurD = valid ? fiberDistance(u) : vec4(2.0);
      g_fiberCurValid = valid;
      g_fiberForgetCur = forget;
      if (g_fiberHavePrev && valid && fiberBracketCrosses(g_fiberPrevU, g_fiberPrevD, u, g_fiberCurD))
      {
        ++g_fiberIterations;
        return true;
      }
      fiberAcceptSample();
    }
  }
  return false;
}
