//VTK::Shading::Dec
// Fiber surfaces: helpers, inserted after the ray caster's own declarations. All marching
// happens in voxel index space q (point (i, j, k) at q = (i, j, k)), along a unit direction,
// so segment sizes are in voxels whatever the spacing.

vec3 g_fiberQ0;        // ray start, index space
vec3 g_fiberDir;       // unit ray direction, index space
vec3 g_fiberRayDirDs;  // ray direction, dataset space (for lighting)
float g_fiberT0;       // where the global sample grid starts
bool g_fiberHavePrev = false;
float g_fiberPrevT;
vec4 g_fiberPrevD;
vec2 g_fiberPrevU;
bool g_fiberDone = false;
float g_fiberFirstHit = -1.0;
float g_fiberOpaqueHit = -1.0;
float g_fiberDepth = 1.0;

/// Trilinear interpolation in float from the 8 surrounding texels. Hardware filtering on many
/// GPUs uses 8-bit fixed-point weights (positions quantised to 1/256 voxel); this is the
/// exact alternative, at 8 fetches instead of 1. Clamped at the border like clamp-to-edge.
vec2 fiberTrilinearManual(vec3 q)
{
  vec3 last = fiber_dims - vec3(1.0);
  vec3 c = clamp(q, vec3(0.0), last);
  vec3 base = min(floor(c), max(last - vec3(1.0), vec3(0.0)));
  vec3 f = c - base;
  ivec3 b = ivec3(base);
  vec2 v000 = texelFetch(in_volume[0], b, 0).rg;
  vec2 v100 = texelFetch(in_volume[0], b + ivec3(1, 0, 0), 0).rg;
  vec2 v010 = texelFetch(in_volume[0], b + ivec3(0, 1, 0), 0).rg;
  vec2 v110 = texelFetch(in_volume[0], b + ivec3(1, 1, 0), 0).rg;
  vec2 v001 = texelFetch(in_volume[0], b + ivec3(0, 0, 1), 0).rg;
  vec2 v101 = texelFetch(in_volume[0], b + ivec3(1, 0, 1), 0).rg;
  vec2 v011 = texelFetch(in_volume[0], b + ivec3(0, 1, 1), 0).rg;
  vec2 v111 = texelFetch(in_volume[0], b + ivec3(1, 1, 1), 0).rg;
  vec2 y0 = mix(mix(v000, v100, f.x), mix(v010, v110, f.x), f.y);
  vec2 y1 = mix(mix(v001, v101, f.x), mix(v011, v111, f.x), f.y);
  return mix(y0, y1, f.z);
}

// The reconstruction filter is chosen at compile time (FIBER_MANUAL_TRILINEAR and
// FIBER_BSPLINE are defined by the mapper): a software rasteriser such as llvmpipe executes
// both sides of a branch, and the field lookup is the hot path.
vec2 fiberTrilinear(vec3 q)
{
#if FIBER_MANUAL_TRILINEAR
  return fiberTrilinearManual(q);
#else
  return texture(in_volume[0], (q + vec3(0.5)) / fiber_dims).rg;
#endif
}

/// Uniform cubic B-spline (approximating, C2) from 8 trilinear fetches instead of 64 texel
/// reads (Sigg & Hadwiger, GPU Gems 2, ch. 20): per axis the 4 weights are folded into two
/// linear lookups at offsets inside [i-1, i] and [i+1, i+2]. Clamp-to-edge repeats the border
/// samples, as the CPU reference tracer's clamped indices do.
vec2 fiberBSpline(vec3 q)
{
  vec3 i = floor(q);
  vec3 f = q - i;
  vec3 f2 = f * f;
  vec3 f3 = f2 * f;
  vec3 w0 = (1.0 - 3.0 * f + 3.0 * f2 - f3) / 6.0;
  vec3 w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
  vec3 w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0;
  vec3 w3 = f3 / 6.0;
  vec3 g0 = w0 + w1;
  vec3 g1 = w2 + w3;
  vec3 p0 = i - 1.0 + w1 / g0; // index positions of the two linear lookups per axis
  vec3 p1 = i + 1.0 + w3 / g1;
  vec2 sum = vec2(0.0);
  for (int c = 0; c < 8; ++c)
  {
    bvec3 high = bvec3((c & 1) != 0, (c & 2) != 0, (c & 4) != 0);
    vec3 p = mix(p0, p1, vec3(high));
    vec3 g = mix(g0, g1, vec3(high));
    sum += g.x * g.y * g.z * fiberTrilinear(p);
  }
  return sum;
}

/// Normalised (f1, f2) at index-space point q, with the chosen reconstruction filter.
vec2 fiberField(vec3 q)
{
#if FIBER_BSPLINE
  return fiberBSpline(q);
#else
  return fiberTrilinear(q);
#endif
}

/// NaN/inf values were packed as NaN ("no data"), and filtering spreads NaN to every sample
/// whose stencil touches one; a comparison with NaN is false.
bool fiberValid(vec2 u)
{
  return u.x >= -1e30 && u.y >= -1e30;
}

float fiberCross(vec2 a, vec2 b)
{
  return a.x * b.y - a.y * b.x;
}

/// Exact signed distance of u to polygon `poly` (negative inside, even-odd rule with the
/// same half-open crossing test as FiberRangeGeometry.h); unsigned for open polylines.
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
  return inside ? -d : d;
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
    d[poly] = abs(lookup) < 2.0 * texel ? fiberExactDistance(poly, u)
                                        : sign(lookup) * (abs(lookup) - 1.5 * texel);
  }
  return d;
}

/// First crossing of the range-space chord [p, q] with open polyline `poly`: the chord
/// parameter in [0, 1], or -1. `segment` receives the crossed segment.
float fiberChord(int poly, vec2 p, vec2 q, out int segment)
{
  float best = -1.0;
  segment = 0;
  vec2 r = q - p;
  int start = fiber_vertexStart[poly];
  for (int s = 0; s + 1 < fiber_vertexCount[poly]; ++s)
  {
    vec2 a = fiber_vertices[start + s];
    vec2 e = fiber_vertices[start + s + 1] - a;
    float denom = fiberCross(r, e);
    if (denom == 0.0)
    {
      continue; // parallel: a grazing chord, left to the next bracket
    }
    vec2 w = a - p;
    float t = fiberCross(w, e) / denom;
    float v = fiberCross(w, r) / denom;
    if (t >= 0.0 && t <= 1.0 && v >= 0.0 && v <= 1.0 && (best < 0.0 || t < best))
    {
      best = t;
      segment = s;
    }
  }
  return best;
}

/// Signed side of u relative to segment `segment` of open polyline `poly`.
float fiberSide(int poly, int segment, vec2 u)
{
  int start = fiber_vertexStart[poly];
  vec2 a = fiber_vertices[start + segment];
  vec2 b = fiber_vertices[start + segment + 1];
  return fiberCross(b - a, u - a);
}

/// The boundary function of polygon `poly` at parameter t: signed distance for closed
/// polygons, side of the crossed segment for open ones.
float fiberBoundaryValue(int poly, int segment, float t)
{
  vec2 u = fiberField(g_fiberQ0 + t * g_fiberDir);
  if (fiber_closed[poly] > 0.5)
  {
    return fiberDistance(u)[poly];
  }
  return fiberSide(poly, segment, u);
}

/// Refines a sign change of the boundary function in [ta, tb] on real samples: secant steps
/// (kept inside the bracket) alternating with bisection, then a final secant.
float fiberRefine(int poly, int segment, float ta, float va, float tb, float vb)
{
  for (int i = 0; i < fiber_refineSteps; ++i)
  {
    float w = (i % 2 == 0) ? clamp(va / (va - vb), 0.05, 0.95) : 0.5;
    float tm = mix(ta, tb, w);
    float vm = fiberBoundaryValue(poly, segment, tm);
    if ((vm < 0.0) == (va < 0.0))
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
  float denom = va - vb;
  return denom != 0.0 ? mix(ta, tb, clamp(va / denom, 0.0, 1.0)) : 0.5 * (ta + tb);
}

/// Window depth of index-space point q, through the mapper's own matrices (including the
/// point-data texture offset that in_cellToPoint encodes).
float fiberWindowDepth(vec3 q)
{
  vec4 tex = vec4((q + vec3(0.5)) / fiber_dims, 1.0);
  vec4 dataset = in_textureDatasetMatrix[0] * inverse(in_cellToPoint[0]) * tex;
  vec4 clip = in_projectionMatrix * in_modelViewMatrix * in_volumeMatrix[0] * dataset;
  float ndcZ = clip.z / clip.w;
  return (ndcZ * gl_DepthRange.diff + gl_DepthRange.near + gl_DepthRange.far) * 0.5;
}

/// Shades the hit of polygon `poly` at t and composites it front to back.
void fiberComposite(int poly, int segment, float t)
{
  vec3 q = g_fiberQ0 + t * g_fiberDir;
  vec2 u = fiberField(q);
  // dd/du: central differences on the SDF for closed polygons; the crossed segment's normal
  // for open polylines (their unsigned distance has no gradient on the curve).
  vec2 dd;
  if (fiber_closed[poly] > 0.5)
  {
    float e = fiber_exact == 1 ? 1e-3 : 1.0 / fiber_sdfResolution;
    dd.x = fiberDistance(u + vec2(e, 0.0))[poly] - fiberDistance(u - vec2(e, 0.0))[poly];
    dd.y = fiberDistance(u + vec2(0.0, e))[poly] - fiberDistance(u - vec2(0.0, e))[poly];
  }
  else
  {
    int start = fiber_vertexStart[poly];
    vec2 edge = fiber_vertices[start + segment + 1] - fiber_vertices[start + segment];
    dd = vec2(-edge.y, edge.x);
  }
  // Chain rule: n = dd/du1 grad u1 + dd/du2 grad u2, gradients by central differences over
  // 2 voxels. Within a voxel of the grid's border (of the volume, or of an MPI rank's piece)
  // the stencil is cut at the border and rescaled: a clamped texture fetch there would halve
  // that axis' derivative, which showed as a dark seam between pieces.
  vec3 lo = max(q - vec3(1.0), vec3(0.0));
  vec3 hi = min(q + vec3(1.0), fiber_dims - vec3(1.0));
  vec3 scale = 2.0 / max(hi - lo, vec3(1e-6));
  vec2 gx = (fiberField(vec3(hi.x, q.yz)) - fiberField(vec3(lo.x, q.yz))) * scale.x;
  vec2 gy = (fiberField(vec3(q.x, hi.y, q.z)) - fiberField(vec3(q.x, lo.y, q.z))) * scale.y;
  vec2 gz = (fiberField(vec3(q.xy, hi.z)) - fiberField(vec3(q.xy, lo.z))) * scale.z;
  vec3 normalIndex = dd.x * vec3(gx.x, gy.x, gz.x) + dd.y * vec3(gx.y, gy.y, gz.y);
  // Gradients transform with the transpose of d(index)/d(dataset).
  vec3 normal = transpose(mat3(ip_inverseTextureDataAdjusted)) * (normalIndex * fiber_dims);
  vec3 view = -normalize(g_fiberRayDirDs);
  float len = length(normal);
  normal = len > 0.0 ? normal / len : view;
  if (dot(normal, view) < 0.0)
  {
    normal = -normal; // two-sided
  }
  // Blinn-Phong with the renderer's lights (directional, as VTK's default headlight is);
  // with none switched on, a headlight at the camera.
  vec3 base = fiber_colors[poly].rgb;
  vec3 color = base * fiber_material.x;
  int lights = fiber_lightCount;
  for (int i = 0; i < max(lights, 1); ++i)
  {
    vec3 light = lights > 0 ? fiber_lightDirection[i] : view;
    vec3 lightColor = lights > 0 ? fiber_lightColor[i] : vec3(1.0);
    vec3 halfway = normalize(light + view);
    color += lightColor * (base * fiber_material.y * max(dot(normal, light), 0.0) +
      vec3(fiber_material.z * pow(max(dot(normal, halfway), 0.0), fiber_material.w)));
  }
  float alpha = fiber_colors[poly].a;
  g_fragColor.rgb += (1.0 - g_fragColor.a) * alpha * color;
  g_fragColor.a += (1.0 - g_fragColor.a) * alpha;
  if (g_fiberFirstHit < 0.0)
  {
    g_fiberFirstHit = t;
  }
  if (alpha >= 0.999 || g_fragColor.a >= 0.999)
  {
    g_fiberOpaqueHit = t;
    g_fiberDone = true;
  }
}

/// Tests the bracket from the previous sample to (t1, d1, u1) for boundary crossings of every
/// polygon, composites them in order along the ray and makes the new sample the previous one.
void fiberBracket(float t1, vec4 d1, vec2 u1, bool valid1)
{
  if (g_fiberHavePrev && valid1)
  {
    float hitT[4];
    int hitPoly[4];
    int hitSeg[4];
    int hits = 0;
    for (int poly = 0; poly < fiber_polygonCount; ++poly)
    {
      if (fiber_closed[poly] > 0.5)
      {
        float d0 = g_fiberPrevD[poly];
        if ((d0 < 0.0) != (d1[poly] < 0.0))
        {
          hitT[hits] = fiberRefine(poly, 0, g_fiberPrevT, d0, t1, d1[poly]);
          hitPoly[hits] = poly;
          hitSeg[hits] = 0;
          ++hits;
        }
      }
      else
      {
        int segment;
        float s = fiberChord(poly, g_fiberPrevU, u1, segment);
        if (s >= 0.0)
        {
          float v0 = fiberSide(poly, segment, g_fiberPrevU);
          float v1 = fiberSide(poly, segment, u1);
          hitT[hits] = ((v0 < 0.0) != (v1 < 0.0))
            ? fiberRefine(poly, segment, g_fiberPrevT, v0, t1, v1)
            : mix(g_fiberPrevT, t1, s);
          hitPoly[hits] = poly;
          hitSeg[hits] = segment;
          ++hits;
        }
      }
    }
    // Insertion sort: at most 4 hits.
    for (int i = 1; i < hits; ++i)
    {
      for (int j = i; j > 0 && hitT[j] < hitT[j - 1]; --j)
      {
        float t = hitT[j];
        hitT[j] = hitT[j - 1];
        hitT[j - 1] = t;
        int p = hitPoly[j];
        hitPoly[j] = hitPoly[j - 1];
        hitPoly[j - 1] = p;
        int s = hitSeg[j];
        hitSeg[j] = hitSeg[j - 1];
        hitSeg[j - 1] = s;
      }
    }
    for (int i = 0; i < hits && !g_fiberDone; ++i)
    {
      fiberComposite(hitPoly[i], hitSeg[i], hitT[i]);
    }
  }
  g_fiberHavePrev = valid1;
  g_fiberPrevT = t1;
  g_fiberPrevD = d1;
  g_fiberPrevU = u1;
}

void fiberSample(float t)
{
  vec2 u = fiberField(g_fiberQ0 + t * g_fiberDir);
  bool valid = fiberValid(u);
  fiberBracket(t, valid ? fiberDistance(u) : vec4(2.0), u, valid);
}

/// Samples a live stretch [a, b] of the ray. Fixed mode: the global grid t0 + k * segment,
/// so that skipping on or off samples the same points. Guaranteed mode: range-space sphere
/// tracing; `speed` bounds |du/ds| in this macrocell, and the bilinear SDF lookup is at most
/// sqrt(2)-Lipschitz, so no step of |d| / (sqrt(2) speed) can jump over a sign change.
void fiberMarch(float a, float b, float speed)
{
  if (!g_fiberHavePrev)
  {
    fiberSample(a);
  }
  if (fiber_guaranteed == 1)
  {
    float t = a;
    for (int i = 0; i < 1000000 && !g_fiberDone && t < b; ++i)
    {
      float step = fiber_segment;
      if (g_fiberHavePrev)
      {
        vec4 d = abs(g_fiberPrevD);
        float nearest = d.x;
        for (int poly = 1; poly < fiber_polygonCount; ++poly)
        {
          nearest = min(nearest, d[poly]);
        }
        step = speed > 0.0 ? max(nearest / (1.41421356 * speed), fiber_minimumStep) : (b - t);
      }
      t = min(t + step, b);
      fiberSample(t);
    }
    return;
  }
  float k = floor((a - g_fiberT0) / fiber_segment) + 1.0;
  for (int i = 0; i < 1000000 && !g_fiberDone; ++i)
  {
    float t = g_fiberT0 + k * fiber_segment;
    if (t > b)
    {
      break;
    }
    fiberSample(t);
    k += 1.0;
  }
}

/// Could some polygon boundary cross the range box (min1, max1, min2, max2)? The SDF is
/// 1-Lipschitz, so no when |d(centre)| exceeds the half diagonal, plus two texels: the
/// bilinear lookup is within sqrt(2) texels of the exact distance, so the test is
/// conservative for exact distances too. Empty boxes (no finite value: +inf/-inf) never are.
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
  for (int poly = 0; poly < fiber_polygonCount; ++poly)
  {
    if (d[poly] <= reach)
    {
      return true;
    }
  }
  return false;
}

/// 3D DDA over the macrocells between tStart and tEnd.
void fiberTraverse(float tStart, float tEnd)
{
  float n = fiber_macrocellSize;
  vec3 safeDir = vec3(abs(g_fiberDir.x) > 1e-12 ? g_fiberDir.x : 1e-12,
    abs(g_fiberDir.y) > 1e-12 ? g_fiberDir.y : 1e-12, abs(g_fiberDir.z) > 1e-12 ? g_fiberDir.z : 1e-12);
  vec3 inv = 1.0 / safeDir;
  vec3 stepDir = sign(safeDir);
  vec3 cell = clamp(floor((g_fiberQ0 + tStart * g_fiberDir) / n), vec3(0.0), fiber_macrocellCount - vec3(1.0));
  vec3 tNext = ((cell + max(stepDir, vec3(0.0))) * n - g_fiberQ0) * inv;
  vec3 tDelta = n * abs(inv);
  float tIn = tStart;
  for (int i = 0; i < 100000; ++i)
  {
    float tOut = min(min(tNext.x, tNext.y), min(tNext.z, tEnd));
    bool live = fiber_skipEmpty == 0 || fiberLive(texelFetch(fiber_macrocells, ivec3(cell), 0));
    if (live)
    {
      fiberMarch(tIn, tOut, texelFetch(fiber_macrocellSpeed, ivec3(cell), 0).r);
    }
    else if (g_fiberHavePrev)
    {
      // Close the bracket at the border of the live stretch, then forget it.
      fiberSample(tIn);
      g_fiberHavePrev = false;
    }
    if (g_fiberDone || tOut >= tEnd)
    {
      break;
    }
    if (tNext.x <= tNext.y && tNext.x <= tNext.z)
    {
      cell.x += stepDir.x;
      tNext.x += tDelta.x;
    }
    else if (tNext.y <= tNext.z)
    {
      cell.y += stepDir.y;
      tNext.y += tDelta.y;
    }
    else
    {
      cell.z += stepDir.z;
      tNext.z += tDelta.z;
    }
    tIn = tOut;
    if (any(lessThan(cell, vec3(0.0))) || any(greaterThanEqual(cell, fiber_macrocellCount)))
    {
      break;
    }
  }
  if (!g_fiberDone && g_fiberHavePrev)
  {
    fiberSample(tEnd); // close the last bracket at the end of the ray
  }
}
