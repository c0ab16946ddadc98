// Fiber surfaces, hits: locate the crossings of a bracket that the sample loop found
// (secant/bisection on real samples), sort them along the ray, shade them with the
// chain-rule normal and composite them front to back. This runs once per bracket with a
// crossing, never per sample.

bool g_fiberDone = false;      // an opaque hit (or full opacity) ended the ray
float g_fiberFirstHit = -1.0;  // first composited hit
float g_fiberOpaqueHit = -1.0; // the hit that ended the ray
float g_fiberDepth = 1.0;      // window depth written by FiberSurfaceExit.glsl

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
/// (kept inside the bracket) alternating with bisection until the bracket is shorter than
/// fiber_refineTolerance, then a final secant (FiberRayMarch.h RayMarch::Refine).
float fiberRefine(int poly, int segment, float ta, float va, float tb, float vb)
{
  for (int i = 0; i < fiber_refineSteps && !(tb - ta <= fiber_refineTolerance); ++i)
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

/// Where the ray q0 + t dir (index space) crosses the camera's near plane: the t at which
/// clip z + clip w, affine along the ray, is 0 (negative: behind q0).
float fiberNearPlaneT(vec3 q0, vec3 dir)
{
  mat4 indexToClip = in_projectionMatrix * in_modelViewMatrix * in_volumeMatrix[0] *
    in_textureDatasetMatrix[0] * inverse(in_cellToPoint[0]);
  vec4 c0 = indexToClip * vec4((q0 + vec3(0.5)) / fiber_dims, 1.0);
  vec4 c1 = indexToClip * vec4((q0 + dir + vec3(0.5)) / fiber_dims, 1.0);
  float f0 = c0.z + c0.w;
  float f1 = c1.z + c1.w;
  return f1 != f0 ? -f0 / (f1 - f0) : -1e30;
}

#if FIBER_COLOR_BY
/// The colouring array's colour at index-space point q, through the lookup table.
vec3 fiberColorByArray(vec3 q)
{
  float value = texture(fiber_colorField, (q + vec3(0.5)) / fiber_dims).r;
  if (fiber_colorLog == 1)
  {
    // Zero and negative values lie below any log-scale range.
    value = value > 0.0 ? log(value) / log(10.0) : fiber_colorRange.x - 1.0;
  }
  if (!(value == value))
  {
    return fiber_colorNan.rgb;
  }
  float size = float(textureSize(fiber_colorTable, 0).x);
  float x = clamp((value - fiber_colorRange.x) / (fiber_colorRange.y - fiber_colorRange.x), 0.0, 1.0);
  return texture(fiber_colorTable, vec2((x * (size - 1.0) + 0.5) / size, 0.5)).rgb;
}
#endif

/// Shades the hit of polygon `poly` at t and composites it front to back.
void fiberComposite(int poly, int segment, float t)
{
  vec3 q = g_fiberQ0 + t * g_fiberDir;
  vec2 u = fiberField(q);
  // dd/du: central differences on the distance for closed polygons; the crossed segment's
  // normal for open polylines (their unsigned distance has no gradient on the curve).
  vec2 dd;
  if (fiber_closed[poly] > 0.5)
  {
    float e = ((fiber_exact >> poly) & 1) == 1 ? 1e-3 : 1.0 / fiber_sdfResolution;
    dd.x = fiberDistance(u + vec2(e, 0.0))[poly] - fiberDistance(u - vec2(e, 0.0))[poly];
    dd.y = fiberDistance(u + vec2(0.0, e))[poly] - fiberDistance(u - vec2(0.0, e))[poly];
  }
  else
  {
    int start = fiber_vertexStart[poly];
    vec2 edge = fiber_vertices[start + segment + 1] - fiber_vertices[start + segment];
    dd = vec2(-edge.y, edge.x);
  }
  // Chain rule: n = dd/du1 grad u1 + dd/du2 grad u2.
  mat3x2 grad = fiberFieldGradient(q);
  vec3 normalIndex = dd.x * vec3(grad[0].x, grad[1].x, grad[2].x) + dd.y * vec3(grad[0].y, grad[1].y, grad[2].y);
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
#if FIBER_COLOR_BY
  vec3 base = fiberColorByArray(q);
#else
  vec3 base = fiber_colors[poly].rgb;
#endif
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

/// Locates every crossing of the bracket g_fiberPrev* .. g_fiberCur* (each polygon at most
/// once), and composites them in order along the ray.
void fiberResolveBracket()
{
  float hitT[FIBER_MAX_POLYGONS];
  int hitPoly[FIBER_MAX_POLYGONS];
  int hitSeg[FIBER_MAX_POLYGONS];
  int hits = 0;
  for (int poly = 0; poly < fiber_polygonCount; ++poly)
  {
    if (g_fiberClosedDrawn[poly])
    {
      float d0 = g_fiberPrevD[poly];
      float d1 = g_fiberCurD[poly];
      if ((d0 < 0.0) != (d1 < 0.0))
      {
        hitT[hits] = fiberRefine(poly, 0, g_fiberPrevT, d0, g_fiberCurT, d1);
        hitPoly[hits] = poly;
        hitSeg[hits] = 0;
        ++hits;
      }
    }
#if FIBER_OPEN_POLYLINES
    else
    {
      int segment;
      bool overlap;
      float s = fiberChord(poly, g_fiberPrevU, g_fiberCurU, segment, overlap);
      if (s >= 0.0 && !(overlap && (g_fiberOverlapBefore & (1 << poly)) != 0))
      {
        float v0 = fiberSide(poly, segment, g_fiberPrevU);
        float v1 = fiberSide(poly, segment, g_fiberCurU);
        hitT[hits] = ((v0 < 0.0) != (v1 < 0.0))
          ? fiberRefine(poly, segment, g_fiberPrevT, v0, g_fiberCurT, v1)
          : mix(g_fiberPrevT, g_fiberCurT, s);
        hitPoly[hits] = poly;
        hitSeg[hits] = segment;
        ++hits;
      }
    }
#endif
  }
  // Insertion sort: at most FIBER_MAX_POLYGONS hits.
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
    // Guaranteed steps in a piece march into the ghost points: a crossing there is the
    // neighbour's (FiberRayCaster's Frame::OwnsPoint).
    vec3 q = g_fiberQ0 + hitT[i] * g_fiberDir;
    if (!g_fiberOwnHits || (all(greaterThanEqual(q, g_fiberKeepLo)) && all(lessThan(q, g_fiberKeepHi))))
    {
      fiberComposite(hitPoly[i], hitSeg[i], hitT[i]);
    }
  }
}
