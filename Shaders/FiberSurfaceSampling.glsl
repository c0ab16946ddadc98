// Fiber surfaces, sampling: the reconstruction filters of the packed field pair and its
// gradient. All positions are in voxel index space q (point (i, j, k) at q = (i, j, k)).
// The filter is chosen at compile time (FIBER_MANUAL_TRILINEAR and FIBER_BSPLINE, defined by
// the mapper): a software rasteriser such as llvmpipe executes both sides of a branch, and
// the field lookup is the hot path.

/// Trilinear interpolation in float from the 8 surrounding texels. Hardware filtering on many
/// GPUs uses 8-bit fixed-point weights (positions quantised to 1/256 voxel); this is the
/// exact alternative, at 8 fetches instead of 1. Clamped at the border like clamp-to-edge.
/// Mirrors fibersurfaces::ImageSampler (Caster/FiberReferenceTracer.cxx), Linear.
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
/// samples, as the CPU reference tracer's clamped indices do. Mirrors
/// fibersurfaces::ImageSampler (Caster/FiberReferenceTracer.cxx), CubicBSpline.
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

/// Gradients of u1 and u2 at q (columns x, y, z of the 2x3 Jacobian, per voxel): central
/// differences over 2 voxels. Within a voxel of the grid's border (of the volume, or of an MPI
/// rank's piece) the stencil is cut at the border and rescaled: a clamped texture fetch there
/// would halve that axis' derivative, which showed as a dark seam between pieces.
/// (fibersurfaces::ReferenceTracer::Normal differentiates d(u(x)) as a whole instead.)
mat3x2 fiberFieldGradient(vec3 q)
{
  vec3 lo = max(q - vec3(1.0), vec3(0.0));
  vec3 hi = min(q + vec3(1.0), fiber_dims - vec3(1.0));
  vec3 scale = 2.0 / max(hi - lo, vec3(1e-6));
  vec2 gx = (fiberField(vec3(hi.x, q.yz)) - fiberField(vec3(lo.x, q.yz))) * scale.x;
  vec2 gy = (fiberField(vec3(q.x, hi.y, q.z)) - fiberField(vec3(q.x, lo.y, q.z))) * scale.y;
  vec2 gz = (fiberField(vec3(q.xy, hi.z)) - fiberField(vec3(q.xy, lo.z))) * scale.z;
  return mat3x2(gx, gy, gz);
}
