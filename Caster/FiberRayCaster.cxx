// SPDX-License-Identifier: BSD-3-Clause
#include "FiberRayCaster.h"

#include "FiberRayMarch.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "vtkMatrix4x4.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fibersurfaces
{
namespace
{
constexpr int MaxPolygons = FiberRayCaster::MaximumNumberOfPolygons;
constexpr int TileSize = 16; // traced pixels per tile edge: rays of a tile share cache lines

float Sign(float x)
{
  return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f);
}

/// GLSL's mix().
float Mix(float a, float b, float w)
{
  return a * (1.0f - w) + b * w;
}

/// The DDAs' next axis: the one whose crossing time comes first (x before y before z on ties).
int FirstCrossingAxis(float tx, float ty, float tz)
{
  return (tx <= ty && tx <= tz) ? 0 : (ty <= tz ? 1 : 2);
}

/// Four segments of a drawn polygon, by component, for the exact distance: segment i runs
/// from a_i to b_i, e_i = b_i - a_i, Len2 = |e_i|^2 (as SegmentDistanceSquared and
/// RayCrossesSegment compute them). Unused slots lie far away, horizontal, and never count.
struct alignas(16) SegmentChunk
{
  float Ax[4], Ay[4], By[4], Ex[4], Ey[4], Len2[4];
};

/// Guaranteed steps in pieces: how far below a shared plane the border between the pieces'
/// hits lies, in voxels (Frame::KeepLo; FiberSurfaceRayCast.glsl uses the same 1e-3).
constexpr float ShareOffset = 1e-3f;

/// Everything one frame reads, prepared once per Render() in the layout the loops want.
struct Frame
{
  // The field: interleaved (u1, u2) per point.
  const float* Pair = nullptr;
  int Dims[3] = { 0, 0, 0 };
  float Last[3] = { 0, 0, 0 }; // dims - 1
  /// The points this volume owns (SetOwnedBox): rays enter and leave there; samples,
  /// gradients and the B-spline read the whole grid [0, Last] (ghost points beyond).
  float OwnedLo[3] = { 0, 0, 0 };
  float OwnedHi[3] = { 0, 0, 0 };
  /// The whole volume's points (SetWholeBox) in this index space, and whether they differ
  /// from the owned box: then the fixed-step grid starts at the whole volume's entry.
  double WholeLo[3] = { 0, 0, 0 };
  double WholeHi[3] = { 0, 0, 0 };
  bool Piece = false;
  /// Where rays enter and leave: the owned box, or with guaranteed steps in a piece the owned
  /// box grown into the ghost points (up to one point, where the reconstruction there reads
  /// only ghost points) across every face shared with another piece. The hits kept are then
  /// those in the half-open owned box (OwnsPoint): each crossing is the piece's that holds
  /// its position.
  float MarchLo[3] = { 0, 0, 0 };
  float MarchHi[3] = { 0, 0, 0 };
  bool OwnHits = false;
  /// OwnsPoint's box: the owned box's faces shared with another piece, -inf / +inf elsewhere
  /// (a whole volume's face keeps every hit, as one process does).
  float KeepLo[3] = { 0, 0, 0 };
  float KeepHi[3] = { 0, 0, 0 };
  /// Whether index-space point q is this piece's: KeepLo <= q < KeepHi on every axis.
  bool OwnsPoint(const float q[3]) const
  {
    return q[0] >= this->KeepLo[0] && q[0] < this->KeepHi[0] && q[1] >= this->KeepLo[1] &&
      q[1] < this->KeepHi[1] && q[2] >= this->KeepLo[2] && q[2] < this->KeepHi[2];
  }
  int BaseLimitIndex[3] = { 0, 0, 0 }; // max(dims - 2, 0): the last cell's base point
  std::size_t Stride[3] = { 2, 0, 0 };

  // Macrocells.
  float CellSize = 1.0f;
  int Cells[3] = { 1, 1, 1 };
  const std::uint8_t* LiveMask = nullptr;
  /// Per macrocell, the max-norm distance in macrocells to the nearest live one (0: live,
  /// capped at 255): the empty-space leaps of TraverseMacrocells.
  const std::uint8_t* EmptyRadius = nullptr;
  const float* Speeds = nullptr;
  // Subcells (FiberMacrocellGrid.h SubcellGrid): finer empty-space skipping in the live
  // macrocells of fixed steps, their must-sample bits computed on first use after each edit.
  const SubcellGrid* Subcells = nullptr;
  bool SubcellSkipping = false;
  int Split = 1;
  float SubcellSize = 1.0f;
  std::uint8_t OpenPolygons = 0; // bits of the open polylines
  std::atomic<std::uint64_t>* SubcellMust = nullptr;
  std::atomic<std::uint32_t>* SubcellStamp = nullptr;
  std::uint32_t Epoch = 0;

  // Polygons (normalised range space) and their signed distance planes (RGBA per texel).
  int PolygonCount = 0;
  bool Closed[MaxPolygons] = {};
  int Start[MaxPolygons] = {};
  int Count[MaxPolygons] = {};
  float Color[MaxPolygons][4] = {};
  const RangePoint<float>* Vertices = nullptr;
  const SegmentChunk* Segments = nullptr; // per polygon, SegmentChunks[p] from SegmentStart[p]
  int SegmentStart[MaxPolygons] = {};
  int SegmentChunks[MaxPolygons] = {};
  const float* Sdf = nullptr;
  int Resolution = 2;
  float Texel = 0.5f;

  // Settings.
  // Bit p: polygon p takes exact distances near its boundary (ExactDistance, and within the
  // vertex budget); a polygon without the bit uses its SDF plane's lookup alone.
  unsigned ExactMask = 0;
  bool SkipEmpty = true;
  bool Leap = true; // Settings::LeapOverEmptySpace
  MarchPolicy<float> Policy;

  // Shading.
  float Material[4] = { 0.25f, 0.75f, 0.25f, 24.0f };
  int LightCount = 0;
  float LightDirection[4][3] = {};
  float LightColor[4][3] = {};
  double IndexToDataset[9] = {};
  float NormalToDataset[9] = {}; // transpose of dataset -> index: gradients transform with it

  // Colour by a point array (null: the polygons' colours).
  const float* ColorValues = nullptr;
  const float* ColorTable = nullptr; // RGBA entries
  int ColorTableSize = 0;
  float ColorRange[2] = { 0.0f, 1.0f };
  bool ColorLog = false;
  float ColorNan[3] = { 0.5f, 0.5f, 0.5f };

  /// The colouring array's colour at index-space point q (the shader's fiberColorByArray):
  /// trilinear with clamped indices, then the table, linearly interpolated.
  void ColorAt(const float q[3], float rgb[3]) const
  {
    int base[3];
    float w[3];
    for (int a = 0; a < 3; ++a)
    {
      const float c = std::min(std::max(q[a], 0.0f), this->Last[a]);
      base[a] = std::min(static_cast<int>(c), this->BaseLimitIndex[a]);
      w[a] = c - static_cast<float>(base[a]);
    }
    const std::size_t sx = this->Stride[1] / 2, sy = this->Stride[2] / 2; // scalar strides
    const std::size_t step[3] = { this->Dims[0] > 1 ? 1u : 0u, this->Dims[1] > 1 ? sx : 0u,
      this->Dims[2] > 1 ? sy : 0u };
    const float* v = this->ColorValues + base[0] + base[1] * sx + base[2] * sy;
    auto at = [&](int i, int j, int k) { return v[i * step[0] + j * step[1] + k * step[2]]; };
    const float y0 =
      Mix(Mix(at(0, 0, 0), at(1, 0, 0), w[0]), Mix(at(0, 1, 0), at(1, 1, 0), w[0]), w[1]);
    const float y1 =
      Mix(Mix(at(0, 0, 1), at(1, 0, 1), w[0]), Mix(at(0, 1, 1), at(1, 1, 1), w[0]), w[1]);
    float value = Mix(y0, y1, w[2]);
    if (this->ColorLog)
    {
      value = value > 0.0f ? std::log10(value) : this->ColorRange[0] - 1.0f;
    }
    if (std::isnan(value))
    {
      std::copy(this->ColorNan, this->ColorNan + 3, rgb);
      return;
    }
    const float x = std::min(
      std::max((value - this->ColorRange[0]) / (this->ColorRange[1] - this->ColorRange[0]), 0.0f),
      1.0f);
    const float position = x * static_cast<float>(this->ColorTableSize - 1);
    const int i = std::min(static_cast<int>(position), this->ColorTableSize - 2);
    const float t = position - static_cast<float>(i);
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = Mix(this->ColorTable[4 * i + c], this->ColorTable[4 * (i + 1) + c], t);
    }
  }

  // Camera.
  double ClipToIndex[16] = {};
  double IndexToClip[16] = {};

  /// Bilinear lookup of the 4 planes at u, clamped to the texel centres (GL_LINEAR,
  /// GL_CLAMP_TO_EDGE, texel (i, j) at ((i + 0.5) / R, (j + 0.5) / R)). NaN reads the corner.
  void Lookup(const float u[2], float d[MaxPolygons]) const
  {
    const int r = this->Resolution;
    auto coordinate = [r](float v, int* i0, float* w) {
      float x = v * static_cast<float>(r) - 0.5f;
      x = x > 0.0f ? x : 0.0f; // also maps NaN to 0
      x = x < static_cast<float>(r - 1) ? x : static_cast<float>(r - 1);
      *i0 = std::min(r - 2, static_cast<int>(x));
      *w = x - static_cast<float>(*i0);
    };
    int i, j;
    float wx, wy;
    coordinate(u[0], &i, &wx);
    coordinate(u[1], &j, &wy);
    const float* row0 = this->Sdf + 4 * (static_cast<std::size_t>(j) * r + i);
    const float* row1 = row0 + 4 * static_cast<std::size_t>(r);
#if defined(__SSE2__)
    auto mix = [](__m128 a, __m128 b, float w) {
      return _mm_add_ps(_mm_mul_ps(a, _mm_set1_ps(1.0f - w)), _mm_mul_ps(b, _mm_set1_ps(w)));
    };
    const __m128 bottom = mix(_mm_loadu_ps(row0), _mm_loadu_ps(row0 + 4), wx);
    const __m128 top = mix(_mm_loadu_ps(row1), _mm_loadu_ps(row1 + 4), wx);
    _mm_storeu_ps(d, mix(bottom, top, wy));
#else
    for (int c = 0; c < MaxPolygons; ++c)
    {
      d[c] = Mix(Mix(row0[c], row0[4 + c], wx), Mix(row1[c], row1[4 + c], wx), wy);
    }
#endif
  }

  /// The shader's fiberLive on a range box (min1, max1, min2, max2), per polygon: a
  /// 1-Lipschitz distance cannot reach the boundary from the box centre when it exceeds the
  /// half diagonal; the margin of two texels covers the bilinear lookup's error (and so exact
  /// distances too). Empty boxes (only NaN) never are live.
  std::uint8_t LiveBits(const float box[4]) const
  {
    const float lo[2] = { box[0], box[2] };
    const float hi[2] = { box[1], box[3] };
    if (!(lo[0] <= hi[0] && lo[1] <= hi[1]))
    {
      return 0;
    }
    const float centre[2] = { 0.5f * (lo[0] + hi[0]), 0.5f * (lo[1] + hi[1]) };
    const float clamped[2] = { std::min(std::max(centre[0], 0.0f), 1.0f),
      std::min(std::max(centre[1], 0.0f), 1.0f) };
    const float reach = 0.5f * std::hypot(hi[0] - lo[0], hi[1] - lo[1]) +
      std::hypot(centre[0] - clamped[0], centre[1] - clamped[1]) + 2.0f * this->Texel;
    float d[MaxPolygons];
    this->Lookup(clamped, d);
    std::uint8_t bits = 0;
    for (int p = 0; p < this->PolygonCount; ++p)
    {
      if (std::abs(d[p]) <= reach)
      {
        bits |= static_cast<std::uint8_t>(1u << p);
      }
    }
    return bits;
  }

  /// LiveBits for a subcell's range box, tighter where it can be: a polygon with exact
  /// distances near its boundary is tested with its exact distance at the box centre, which
  /// needs no margin for a lookup's error (a relative margin covers the float rounding of the
  /// distance and the reach). Only the march's skipping reads it, which keeps every bracket
  /// with a crossing as it is, so the frames stay the same.
  std::uint8_t SubcellLiveBits(const float box[4]) const
  {
    std::uint8_t bits = this->LiveBits(box);
    const unsigned exact = this->ExactMask & bits;
    if (exact == 0)
    {
      return bits;
    }
    const float lo[2] = { box[0], box[2] };
    const float hi[2] = { box[1], box[3] };
    const float centre[2] = { 0.5f * (lo[0] + hi[0]), 0.5f * (lo[1] + hi[1]) };
    const float reach = 0.5f * std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
    for (unsigned rest = exact; rest != 0; rest &= rest - 1)
    {
      const int p = __builtin_ctz(rest);
      const float d = std::abs(this->ExactDistance(p, centre));
      if (d > reach * (1.0f + 1e-4f) + 1e-6f)
      {
        bits = static_cast<std::uint8_t>(bits & ~(1u << p));
      }
    }
    return bits;
  }

  /// The subcells of live macrocell m whose grid samples the march must take: those a drawn
  /// polygon live in m may cross, and those with no-data points (a skipped no-data sample
  /// would join brackets that the shader keeps apart); all of them where an open polyline is
  /// live (a chord between samples in different subcells may meet it). Computed on the first
  /// visit after each edit, by whichever thread gets there first.
  std::uint64_t MustSample(std::size_t m) const
  {
    if (this->SubcellStamp[m].load(std::memory_order_acquire) == this->Epoch)
    {
      return this->SubcellMust[m].load(std::memory_order_relaxed);
    }
    const int count = this->Subcells->SubcellsPerMacrocell();
    const std::uint64_t all = count >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
    const std::uint8_t coarse = this->LiveMask[m];
    std::uint64_t bits = all;
    if ((coarse & this->OpenPolygons) == 0)
    {
      bits = this->Subcells->NoData[m];
      for (int sub = 0; sub < count; ++sub)
      {
        float box[4];
        this->Subcells->SubcellBox(m, sub, box);
        if ((this->SubcellLiveBits(box) & coarse) != 0)
        {
          bits |= std::uint64_t(1) << sub;
        }
      }
    }
    this->SubcellMust[m].store(bits, std::memory_order_relaxed);
    this->SubcellStamp[m].store(this->Epoch, std::memory_order_release);
    return bits;
  }

  /// An inside point exactly on the boundary (the even-odd rule puts a polygon's bottom edges
  /// inside) gets this distance, negative, rather than -0, which the sign tests (d < 0) would
  /// take for outside: data lying on such an edge over a region are drawn where the tracer's
  /// inside test draws them (the shader's fiberExactDistance has the same constant).
  static constexpr float InsideOnTheBoundary = 1e-30f;

  /// Exact signed distance of u to polygon p (the shader's fiberExactDistance).
  float ExactDistance(int p, const float u[2]) const
  {
    const int count = this->Count[p];
    const bool closed = this->Closed[p];
#if defined(__SSE2__)
    // Four segments at a time, each with SegmentDistanceSquared's and RayCrossesSegment's
    // float operations in their order (the same bits as the scalar loop below).
    const __m128 px = _mm_set1_ps(u[0]), py = _mm_set1_ps(u[1]);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    __m128 best = _mm_set1_ps(1e30f);
    int crossings = 0;
    const SegmentChunk* chunk = this->Segments + this->SegmentStart[p];
    for (int i = 0; i < this->SegmentChunks[p]; ++i, ++chunk)
    {
      const __m128 ax = _mm_load_ps(chunk->Ax), ay = _mm_load_ps(chunk->Ay);
      const __m128 ex = _mm_load_ps(chunk->Ex), ey = _mm_load_ps(chunk->Ey);
      const __m128 len2 = _mm_load_ps(chunk->Len2);
      const __m128 wx = _mm_sub_ps(px, ax), wy = _mm_sub_ps(py, ay);
      __m128 t = _mm_div_ps(_mm_add_ps(_mm_mul_ps(wx, ex), _mm_mul_ps(wy, ey)), len2);
      t = _mm_min_ps(_mm_max_ps(t, zero), one);
      t = _mm_and_ps(t, _mm_cmpgt_ps(len2, zero)); // a point: t = 0
      const __m128 rx = _mm_sub_ps(wx, _mm_mul_ps(t, ex)), ry = _mm_sub_ps(wy, _mm_mul_ps(t, ey));
      best = _mm_min_ps(_mm_add_ps(_mm_mul_ps(rx, rx), _mm_mul_ps(ry, ry)), best);
      if (closed)
      {
        const __m128 straddles =
          _mm_xor_ps(_mm_cmple_ps(ay, py), _mm_cmple_ps(_mm_load_ps(chunk->By), py));
        const __m128 x = _mm_add_ps(ax, _mm_div_ps(_mm_mul_ps(_mm_sub_ps(py, ay), ex), ey));
        // Bits set in a 4-bit mask (a table: without -mpopcnt the builtin is a library call).
        static const int bitsSet[16] = { 0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4 };
        crossings += bitsSet[_mm_movemask_ps(_mm_and_ps(straddles, _mm_cmpgt_ps(x, px)))];
      }
    }
    best = _mm_min_ps(best, _mm_movehl_ps(best, best));
    best = _mm_min_ss(best, _mm_shuffle_ps(best, best, 1));
    const float d = count > 0 ? std::sqrt(_mm_cvtss_f32(best)) : 2.0f;
    return (crossings & 1) ? -std::max(d, InsideOnTheBoundary) : d;
#else
    const RangePoint<float> point = { u[0], u[1] };
    const RangePoint<float>* v = this->Vertices + this->Start[p];
    const int segments = closed ? count : count - 1;
    float best = 1e30f;
    bool inside = false;
    for (int s = 0; s < segments; ++s)
    {
      const RangePoint<float>& a = v[s];
      const RangePoint<float>& b = v[s + 1 == count ? 0 : s + 1];
      best = std::min(best, SegmentDistanceSquared<float>(point, a, b));
      if (closed && RayCrossesSegment<float>(point, a, b))
      {
        inside = !inside;
      }
    }
    const float d = count > 0 ? std::sqrt(best) : 2.0f;
    return inside ? -std::max(d, InsideOnTheBoundary) : d;
#endif
  }

  /// Distance of a lookup's polygon p: the exact one within two texels of the boundary, else
  /// the lookup less 1.5 texels (within sqrt(2) texels of the exact one, so a safe bound).
  float Refined(int p, float lookup, const float u[2]) const
  {
    return std::abs(lookup) < 2.0f * this->Texel
      ? this->ExactDistance(p, u)
      : Sign(lookup) * (std::abs(lookup) - 1.5f * this->Texel);
  }

  /// Distances of u to every polygon (the shader's fiberDistance).
  void Distances(const float u[2], float d[MaxPolygons]) const
  {
    this->Lookup(u, d);
    if (this->ExactMask == 0)
    {
      return;
    }
#if defined(__SSE2__)
    // Refined() on the 4 lanes at once: the lookup less 1.5 texels with its sign (the same
    // bits as Sign(l) * (|l| - 1.5 texel)), and exact distances only in the lanes within 2
    // texels of a boundary (rare: most samples are farther).
    const __m128 l = _mm_loadu_ps(d);
    const __m128 signBit = _mm_set1_ps(-0.0f);
    const __m128 magnitude = _mm_andnot_ps(signBit, l);
    const __m128 offset = _mm_sub_ps(magnitude, _mm_set1_ps(1.5f * this->Texel));
    _mm_storeu_ps(d, _mm_or_ps(offset, _mm_and_ps(l, signBit)));
    // Polygons over the vertex budget keep their plain lookups.
    const unsigned plain = ~this->ExactMask & ((1u << this->PolygonCount) - 1u);
    if (plain != 0)
    {
      float lookups[4];
      _mm_storeu_ps(lookups, l);
      for (unsigned rest = plain; rest != 0; rest &= rest - 1)
      {
        d[__builtin_ctz(rest)] = lookups[__builtin_ctz(rest)];
      }
    }
    unsigned near = static_cast<unsigned>(
                      _mm_movemask_ps(_mm_cmplt_ps(magnitude, _mm_set1_ps(2.0f * this->Texel)))) &
      this->ExactMask;
    while (near != 0)
    {
      const int p = __builtin_ctz(near);
      near &= near - 1;
      d[p] = this->ExactDistance(p, u);
    }
#else
    for (int p = 0; p < this->PolygonCount; ++p)
    {
      d[p] = this->IsExact(p) ? this->Refined(p, d[p], u) : d[p];
    }
#endif
  }

  bool IsExact(int p) const
  {
    return ((this->ExactMask >> p) & 1u) != 0;
  }

  float Distance(int p, const float u[2]) const
  {
    float d[MaxPolygons];
    this->Lookup(u, d);
    return this->IsExact(p) ? this->Refined(p, d[p], u) : d[p];
  }

  /// Signed side of u relative to segment s of open polyline p (the shader's fiberSide).
  float Side(int p, int s, const float u[2]) const
  {
    const RangePoint<float>* v = this->Vertices + this->Start[p];
    return Orient<float>(v[s], v[s + 1], { u[0], u[1] });
  }

  /// First contact of the chord [u0, u1] with open polyline p (the shader's fiberChord).
  float Chord(int p, const float u0[2], const float u1[2], int* segment, bool* overlap) const
  {
    return FirstChordContact<float>(this->Vertices + this->Start[p], this->Count[p],
      { u0[0], u0[1] }, { u1[0], u1[1] }, segment, overlap);
  }

  /// Trilinear interpolation clamped at the border (the shader's fiberTrilinearManual), with
  /// its order of linear interpolations (x, then y, then z), so that the SSE and the scalar
  /// code give the same bits.
  void Trilinear(const float q[3], float u[2]) const
  {
    std::size_t offset = 0;
    float f[3];
    for (int a = 0; a < 3; ++a)
    {
      // Clamped to >= 0, so truncation is floor (and cheaper than std::floor without SSE4.1).
      const float c = std::min(std::max(q[a], 0.0f), this->Last[a]);
      const int base = std::min(static_cast<int>(c), this->BaseLimitIndex[a]);
      f[a] = c - static_cast<float>(base);
      offset += static_cast<std::size_t>(base) * this->Stride[a];
    }
    const float* p = this->Pair + offset;
    const std::size_t sy = this->Stride[1], sz = this->Stride[2];
#if defined(__SSE2__)
    // Each 16-byte load holds the (u1, u2) pairs of two x-neighbours.
    const __m128 r00 = _mm_loadu_ps(p);           // v000, v100
    const __m128 r10 = _mm_loadu_ps(p + sy);      // v010, v110
    const __m128 r01 = _mm_loadu_ps(p + sz);      // v001, v101
    const __m128 r11 = _mm_loadu_ps(p + sy + sz); // v011, v111
    auto mix = [](__m128 a, __m128 b, float w) {
      return _mm_add_ps(_mm_mul_ps(a, _mm_set1_ps(1.0f - w)), _mm_mul_ps(b, _mm_set1_ps(w)));
    };
    const __m128 x0 = mix(_mm_movelh_ps(r00, r10), _mm_movehl_ps(r10, r00), f[0]); // x00, x10
    const __m128 x1 = mix(_mm_movelh_ps(r01, r11), _mm_movehl_ps(r11, r01), f[0]); // x01, x11
    const __m128 y = mix(_mm_movelh_ps(x0, x1), _mm_movehl_ps(x1, x0), f[1]);      // y0, y1
    const __m128 z = mix(y, _mm_movehl_ps(y, y), f[2]);
    _mm_storel_pi(reinterpret_cast<__m64*>(u), z);
#else
    const std::size_t sx = 2;
    for (int c = 0; c < 2; ++c)
    {
      const float* v = p + c;
      const float y0 = Mix(Mix(v[0], v[sx], f[0]), Mix(v[sy], v[sy + sx], f[0]), f[1]);
      const float y1 =
        Mix(Mix(v[sz], v[sz + sx], f[0]), Mix(v[sz + sy], v[sz + sy + sx], f[0]), f[1]);
      u[c] = Mix(y0, y1, f[2]);
    }
#endif
  }

  /// Uniform cubic B-spline with clamped indices: the tensor form of the shader's 8 trilinear
  /// fetches (fiberBSpline), which clamp-to-edge makes the same function.
  void BSpline(const float q[3], float u[2]) const
  {
    float w[3][4];
    std::size_t offset[3][4];
    for (int a = 0; a < 3; ++a)
    {
      const float i = Floor(q[a]);
      const float t = q[a] - i;
      const float t2 = t * t;
      const float t3 = t2 * t;
      w[a][0] = (1.0f - 3.0f * t + 3.0f * t2 - t3) / 6.0f;
      w[a][1] = (4.0f - 6.0f * t2 + 3.0f * t3) / 6.0f;
      w[a][2] = (1.0f + 3.0f * t + 3.0f * t2 - 3.0f * t3) / 6.0f;
      w[a][3] = t3 / 6.0f;
      const int base = static_cast<int>(i) - 1;
      for (int k = 0; k < 4; ++k)
      {
        offset[a][k] =
          static_cast<std::size_t>(std::min(this->Dims[a] - 1, std::max(0, base + k))) *
          this->Stride[a];
      }
    }
    float sum0 = 0.0f, sum1 = 0.0f;
    for (int k = 0; k < 4; ++k)
    {
      for (int j = 0; j < 4; ++j)
      {
        const float* row = this->Pair + offset[2][k] + offset[1][j];
        float r0 = 0.0f, r1 = 0.0f;
        for (int i = 0; i < 4; ++i)
        {
          r0 += w[0][i] * row[offset[0][i]];
          r1 += w[0][i] * row[offset[0][i] + 1];
        }
        const float wyz = w[1][j] * w[2][k];
        sum0 += wyz * r0;
        sum1 += wyz * r1;
      }
    }
    u[0] = sum0;
    u[1] = sum1;
  }
};

bool Valid(const float u[2])
{
  return u[0] >= -1e30f && u[1] >= -1e30f; // false for NaN and -inf, as fiberValid
}

/// The range model of the fast path (see FiberRayMarch.h): the field and polygons of a Frame
/// along one index-space ray.
template <bool UseBSpline>
struct FastRange
{
  using Real = float;
  static constexpr int MaximumNumberOfPolygons = MaxPolygons;

  const Frame& F;
  float Q0[3];
  float Dir[3];

  void Field(const float q[3], float u[2]) const
  {
    if (UseBSpline)
    {
      this->F.BSpline(q, u);
    }
    else
    {
      this->F.Trilinear(q, u);
    }
  }
  void At(float t, float q[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      q[a] = this->Q0[a] + t * this->Dir[a];
    }
  }
  int NumberOfPolygons() const { return this->F.PolygonCount; }
  bool Closed(int p) const { return this->F.Closed[p]; }
  bool Sample(float t, float u[2], float d[]) const
  {
    float q[3];
    this->At(t, q);
    this->Field(q, u);
    if (!Valid(u))
    {
      return false;
    }
    this->F.Distances(u, d);
    return true;
  }
  float Chord(int p, const float u0[2], const float u1[2], int* segment, bool* overlap) const
  {
    return this->F.Chord(p, u0, u1, segment, overlap);
  }
  float Side(int p, int segment, const float u[2]) const { return this->F.Side(p, segment, u); }
  float BoundaryValue(int p, int segment, float t) const
  {
    float q[3], u[2];
    this->At(t, q);
    this->Field(q, u);
    if (!Valid(u))
    {
      return std::numeric_limits<float>::quiet_NaN();
    }
    return this->F.Closed[p] ? this->F.Distance(p, u) : this->F.Side(p, segment, u);
  }
};

/// Shades each hit and composites it front to back (the shader's fiberComposite).
template <bool UseBSpline>
struct FastCompositor
{
  const FastRange<UseBSpline>& Range;
  const double* RayDirection; // unit, index space, in double (the view vector is made from it)
  float View[3] = { 0.0f, 0.0f, 0.0f }; // towards the camera, dataset space: at the first hit
  float Color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  float FirstHit = -1.0f;
  float OpaqueHit = -1.0f;
  int FirstPolygon = -1;

  bool Composite(const MarchHit<float>& hit)
  {
    const Frame& f = this->Range.F;
    if (f.OwnHits)
    {
      // Guaranteed steps in a piece march into the ghost points: a crossing there is the
      // neighbour's, and this ray goes on.
      float at[3];
      this->Range.At(hit.T, at);
      if (!f.OwnsPoint(at))
      {
        return false;
      }
    }
    if (this->FirstHit < 0.0f)
    {
      // Most rays hit nothing: the view vector is made for those that do.
      const double* dir = this->RayDirection;
      double viewDs[3];
      for (int r = 0; r < 3; ++r)
      {
        viewDs[r] = -(f.IndexToDataset[3 * r] * dir[0] + f.IndexToDataset[3 * r + 1] * dir[1] +
          f.IndexToDataset[3 * r + 2] * dir[2]);
      }
      const double viewLength =
        std::sqrt(viewDs[0] * viewDs[0] + viewDs[1] * viewDs[1] + viewDs[2] * viewDs[2]);
      for (int k = 0; k < 3; ++k)
      {
        this->View[k] = static_cast<float>(viewDs[k] / viewLength);
      }
    }
    const int p = hit.Polygon;
    float q[3], u[2];
    this->Range.At(hit.T, q);
    this->Range.Field(q, u);
    // dd/du: central differences of the distance for closed polygons, the crossed segment's
    // normal for open polylines (their unsigned distance has no gradient on the curve).
    float dd[2];
    if (f.Closed[p])
    {
      const float e = f.IsExact(p) ? 1e-3f : f.Texel;
      const float xp[2] = { u[0] + e, u[1] }, xm[2] = { u[0] - e, u[1] };
      const float yp[2] = { u[0], u[1] + e }, ym[2] = { u[0], u[1] - e };
      dd[0] = f.Distance(p, xp) - f.Distance(p, xm);
      dd[1] = f.Distance(p, yp) - f.Distance(p, ym);
    }
    else
    {
      const RangePoint<float>* v = f.Vertices + f.Start[p];
      const float ex = v[hit.Segment + 1][0] - v[hit.Segment][0];
      const float ey = v[hit.Segment + 1][1] - v[hit.Segment][1];
      dd[0] = -ey;
      dd[1] = ex;
    }
    // Chain rule with field gradients by central differences over 2 voxels, cut at the grid's
    // (the piece's) border and rescaled, so that no clamped fetch halves a derivative.
    float gradient[3][2];
    for (int a = 0; a < 3; ++a)
    {
      float lo[3] = { q[0], q[1], q[2] };
      float hi[3] = { q[0], q[1], q[2] };
      lo[a] = std::max(q[a] - 1.0f, 0.0f);
      hi[a] = std::min(q[a] + 1.0f, f.Last[a]);
      const float scale = 2.0f / std::max(hi[a] - lo[a], 1e-6f);
      float uh[2], ul[2];
      this->Range.Field(hi, uh);
      this->Range.Field(lo, ul);
      gradient[a][0] = (uh[0] - ul[0]) * scale;
      gradient[a][1] = (uh[1] - ul[1]) * scale;
    }
    float normalIndex[3];
    for (int a = 0; a < 3; ++a)
    {
      normalIndex[a] = dd[0] * gradient[a][0] + dd[1] * gradient[a][1];
    }
    float normal[3];
    for (int r = 0; r < 3; ++r)
    {
      normal[r] = f.NormalToDataset[3 * r] * normalIndex[0] +
        f.NormalToDataset[3 * r + 1] * normalIndex[1] +
        f.NormalToDataset[3 * r + 2] * normalIndex[2];
    }
    const float* view = this->View;
    const float length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    for (int c = 0; c < 3; ++c)
    {
      normal[c] = length > 0.0f ? normal[c] / length : view[c];
    }
    if (normal[0] * view[0] + normal[1] * view[1] + normal[2] * view[2] < 0.0f)
    {
      for (float& c : normal)
      {
        c = -c; // two-sided
      }
    }
    // Blinn-Phong with the renderer's lights; a headlight when none is on.
    float base[4] = { f.Color[p][0], f.Color[p][1], f.Color[p][2], f.Color[p][3] };
    if (f.ColorValues)
    {
      f.ColorAt(q, base);
    }
    float color[3];
    for (int c = 0; c < 3; ++c)
    {
      color[c] = base[c] * f.Material[0];
    }
    const int lights = f.LightCount;
    for (int i = 0; i < std::max(lights, 1); ++i)
    {
      const float* light = lights > 0 ? f.LightDirection[i] : view;
      static const float white[3] = { 1.0f, 1.0f, 1.0f };
      const float* lightColor = lights > 0 ? f.LightColor[i] : white;
      float halfway[3] = { light[0] + view[0], light[1] + view[1], light[2] + view[2] };
      const float hl =
        std::sqrt(halfway[0] * halfway[0] + halfway[1] * halfway[1] + halfway[2] * halfway[2]);
      for (float& c : halfway)
      {
        c = hl > 0.0f ? c / hl : 0.0f;
      }
      const float diffuse =
        std::max(normal[0] * light[0] + normal[1] * light[1] + normal[2] * light[2], 0.0f);
      const float specular = f.Material[2] *
        std::pow(
          std::max(normal[0] * halfway[0] + normal[1] * halfway[1] + normal[2] * halfway[2], 0.0f),
          f.Material[3]);
      for (int c = 0; c < 3; ++c)
      {
        color[c] += lightColor[c] * (base[c] * f.Material[1] * diffuse + specular);
      }
    }
    const float alpha = base[3];
    for (int c = 0; c < 3; ++c)
    {
      this->Color[c] += (1.0f - this->Color[3]) * alpha * color[c];
    }
    this->Color[3] += (1.0f - this->Color[3]) * alpha;
    if (this->FirstHit < 0.0f)
    {
      this->FirstHit = hit.T;
      this->FirstPolygon = p;
    }
    if (alpha >= 0.999f || this->Color[3] >= 0.999f)
    {
      this->OpaqueHit = hit.T;
      return true;
    }
    return false;
  }
};

/**
 * Fixed steps in live macrocell m (cell index `cell`) over [tIn, tOut]: the grid samples the
 * plain march takes there (RayMarch::March), less those whose brackets stay in subcells no
 * polygon can cross. A bracket touches a must-sample subcell only if both its ends lie within
 * a segment of it along the ray, so the samples within a segment (and a rounding margin) of
 * the must-sample subcells are kept: a claim. Claims reach into the neighbouring macrocells:
 * `pending` is where the previous live macrocell's last claim ends (for the next one), and
 * the last grid sample of a macrocell, when it was not taken, is deferred (`deferred`: its
 * index, and `deferredEnd` the macrocell's end) until the first claim of the next live
 * macrocell says whether it reaches back to it (a dead macrocell in between drops it: the
 * shader closes the bracket at its entry, where no crossing can be). Every
 * bracket in which a boundary can be crossed is then the plain march's, with the same
 * samples at its ends; those skipped lie in brackets with no sign change (every subcell
 * they cross is farther from each boundary than the live test's reach).
 */
struct SubcellCarry
{
  float Pending = -std::numeric_limits<float>::infinity(); // end of the last claim
  float Deferred = -1.0f;   // grid index of the last sample of the previous macrocell, or < 0
  float DeferredEnd = 0.0f; // that macrocell's end
  float DeferredSpeed = 0.0f;
};

template <typename March>
void MarchSubcells(const Frame& f, March& march, std::size_t m, const float cell[3],
  const float q0[3], const float dir[3], const float inv[3], float tIn, float tOut, float speed,
  SubcellCarry& carry)
{
  const float margin = f.Policy.Segment + 1e-3f;
  // The deferred sample comes before everything in this macrocell, the entry sample included
  // (which it makes unnecessary where the shader has it too).
  auto takeDeferred = [&](float from) {
    if (carry.Deferred >= 0.0f && march.GridTime(carry.Deferred) >= from)
    {
      march.MarchGrid(carry.Deferred, carry.DeferredEnd, carry.DeferredSpeed);
    }
    carry.Deferred = -1.0f;
  };
  const float pending = carry.Pending;
  const std::uint64_t must = f.MustSample(m);
  const int split = f.Split;
  const int count = split * split * split;
  const std::uint64_t all = count >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
  float k = march.FirstGridIndexAfter(tIn);
  if (must == all)
  {
    takeDeferred(tIn - margin);
    march.Enter(tIn);
    march.MarchGrid(k, tOut, speed);
    carry.Pending = tOut + margin;
    return;
  }
  bool entered = false;
  auto enter = [&](float from) {
    if (!entered)
    {
      takeDeferred(from);
      march.Enter(tIn);
      entered = true;
    }
  };
  if (pending > tIn)
  {
    enter(std::numeric_limits<float>::infinity()); // the previous claim took that sample
    k = march.MarchGrid(k, std::min(pending, tOut), speed);
  }
  float claimEnd = -std::numeric_limits<float>::infinity();
  auto claim = [&](float x, float y) {
    claimEnd = y + margin;
    enter(x - margin);
    k = march.MarchGrid(
      std::max(k, march.FirstGridIndexAfter(x - margin)), std::min(claimEnd, tOut), speed);
  };
  if (must != 0)
  {
    // The subcell DDA inside the macrocell.
    const float n = f.SubcellSize;
    int sub[3], first[3], step[3];
    float tNext[3], tDelta[3];
    for (int a = 0; a < 3; ++a)
    {
      first[a] = static_cast<int>(cell[a]) * split;
      const float x = (q0[a] + tIn * dir[a]) / n;
      const int s = x > 0.0f ? static_cast<int>(x) : 0; // floor, clamped below at 0
      sub[a] = std::min(std::max(s, first[a]), first[a] + split - 1);
      step[a] = dir[a] > 0.0f ? 1 : -1;
      tNext[a] = (static_cast<float>(sub[a] + (dir[a] > 0.0f ? 1 : 0)) * n - q0[a]) * inv[a];
      tDelta[a] = n * std::abs(inv[a]);
    }
    float t = tIn;
    float runStart = -1.0f, runEnd = -1.0f;
    for (int i = 0; i < 3 * split + 3; ++i)
    {
      const float exit = std::min(std::min(tNext[0], tNext[1]), std::min(tNext[2], tOut));
      const int bit =
        ((sub[2] - first[2]) * split + (sub[1] - first[1])) * split + (sub[0] - first[0]);
      if ((must >> bit) & 1u)
      {
        runStart = runStart < 0.0f ? t : runStart;
        runEnd = exit;
      }
      else if (runStart >= 0.0f)
      {
        claim(runStart, runEnd);
        runStart = -1.0f;
      }
      if (exit >= tOut)
      {
        break;
      }
      const int axis = FirstCrossingAxis(tNext[0], tNext[1], tNext[2]);
      sub[axis] += step[axis];
      tNext[axis] += tDelta[axis];
      t = exit;
      if (sub[axis] < first[axis] || sub[axis] >= first[axis] + split)
      {
        // Rounding left the macrocell before tOut: the rest of it is must-sample.
        runStart = runStart < 0.0f ? t : runStart;
        runEnd = tOut;
        break;
      }
    }
    if (runStart >= 0.0f)
    {
      claim(runStart, runEnd);
    }
  }
  enter(std::numeric_limits<float>::infinity());
  // The last grid sample at or before tOut, deferred for a claim of the next macrocell.
  carry.Deferred = std::max(k, march.FirstGridIndexAfter(tOut) - 1.0f);
  carry.DeferredEnd = tOut;
  carry.DeferredSpeed = speed;
  carry.Pending = claimEnd;
}

/// The 3D DDA over the macrocells between tStart and tEnd (the shader's fiberTraverse). Each
/// crossing time is computed from the cell index (not accumulated), so that a ray can leap:
/// in a dead macrocell whose empty radius is r (every macrocell within r - 1 of it, in the
/// max norm, is dead too), the ray goes on from where it leaves that cube of dead macrocells.
/// Only the first dead macrocell of a run does anything (it closes the open bracket), so the
/// march sees the same calls with or without leaps.
template <typename March>
void TraverseMacrocells(const Frame& f, March& march, const float q0[3], const float dir[3],
  float tStart, float tEnd, bool closeAtEnd = true)
{
  const float n = f.CellSize;
  float inv[3], cell[3], face[3];
  int index[3], step[3];
  std::ptrdiff_t stride[3];
  stride[0] = 1;
  stride[1] = f.Cells[0];
  stride[2] = static_cast<std::ptrdiff_t>(f.Cells[0]) * f.Cells[1];
  for (int a = 0; a < 3; ++a)
  {
    const float safe = std::abs(dir[a]) > 1e-12f ? dir[a] : 1e-12f;
    inv[a] = 1.0f / safe;
    step[a] = safe > 0.0f ? 1 : -1;
    face[a] = safe > 0.0f ? 1.0f : 0.0f; // the exit face of a cell: its index plus this
    index[a] = static_cast<int>(std::min(
      std::max(Floor((q0[a] + tStart * dir[a]) / n), 0.0f), static_cast<float>(f.Cells[a] - 1)));
  }
  auto exitTime = [&](int a, int at) {
    return ((static_cast<float>(at) + face[a]) * n - q0[a]) * inv[a];
  };
  std::ptrdiff_t m = index[0] + stride[1] * index[1] + stride[2] * index[2];
  float tIn = tStart;
  SubcellCarry carry;
  // The exit times of the current macrocell; a step changes only its axis's.
  float exits[3] = { exitTime(0, index[0]), exitTime(1, index[1]), exitTime(2, index[2]) };
  for (int i = 0; i < 100000; ++i)
  {
    const float tx = exits[0], ty = exits[1], tz = exits[2];
    const float tOut = std::min(std::min(tx, ty), std::min(tz, tEnd));
    if (!f.SkipEmpty || f.LiveMask[m] != 0)
    {
      for (int a = 0; a < 3; ++a)
      {
        cell[a] = static_cast<float>(index[a]);
      }
      // Fixed steps skip samples by distance (RayMarch::MarchGrid) only where all have data.
      const bool noData = f.Subcells->NoData[m] != 0;
      const float speed =
        !f.Policy.Guaranteed && noData ? std::numeric_limits<float>::infinity() : f.Speeds[m];
      if (f.SubcellSkipping)
      {
        MarchSubcells(
          f, march, static_cast<std::size_t>(m), cell, q0, dir, inv, tIn, tOut, speed, carry);
      }
      else
      {
        march.March(tIn, tOut, speed);
      }
    }
    else
    {
      march.Interrupt(tIn);
      carry = SubcellCarry();
      const int radius =
        f.Leap ? f.EmptyRadius[m] - 1 : 0; // the dead cube's half edge, in macrocells
      if (radius >= 1)
      {
        // Leave the dead cube: through the face where the ray leaves it first, into the
        // macrocell beyond; across the other axes, where the ray is then, kept in the cube
        // (rounding at an edge can only put it into a neighbour that the next step corrects).
        int far[3];
        float tFar[3];
        for (int a = 0; a < 3; ++a)
        {
          far[a] = index[a] + step[a] * radius;
          tFar[a] = exitTime(a, far[a]);
        }
        const int axis = FirstCrossingAxis(tFar[0], tFar[1], tFar[2]);
        const float tLeave = tFar[axis];
        if (tLeave >= tEnd)
        {
          break;
        }
        for (int a = 0; a < 3; ++a)
        {
          if (a == axis)
          {
            index[a] = far[a] + step[a];
            continue;
          }
          const float x = Floor((q0[a] + tLeave * dir[a]) / n);
          const int lo = std::min(index[a], far[a]), hi = std::max(index[a], far[a]);
          index[a] =
            std::min(std::max(static_cast<int>(std::min(std::max(x, -1.0f), 1e9f)), lo), hi);
        }
        if (index[axis] < 0 || index[axis] >= f.Cells[axis])
        {
          break;
        }
        m = index[0] + stride[1] * index[1] + stride[2] * index[2];
        tIn = std::max(tIn, tLeave);
        for (int a = 0; a < 3; ++a)
        {
          exits[a] = exitTime(a, index[a]);
        }
        continue;
      }
    }
    if (march.Done() || tOut >= tEnd)
    {
      break;
    }
    const int axis = FirstCrossingAxis(tx, ty, tz);
    index[axis] += step[axis];
    m += step[axis] * stride[axis];
    tIn = tOut;
    if (index[axis] < 0 || index[axis] >= f.Cells[axis])
    {
      break;
    }
    exits[axis] = exitTime(axis, index[axis]);
  }
  if (closeAtEnd)
  {
    march.Finish(tEnd);
  }
}

/// The index-space point of clip point h (before the perspective division); false when not
/// finite.
bool Dehomogenise(const double h[4], double q[3])
{
  const double w = 1.0 / h[3];
  for (int a = 0; a < 3; ++a)
  {
    q[a] = h[a] * w;
  }
  return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
}

/// One pixel's ray: index-space origin (its entry into [0, dims - 1]) and unit direction,
/// its stretch [TStart, TEnd] and the direction towards the camera in dataset space.
struct PixelRay
{
  float Q0[3];
  float Dir[3];
  float TStart;
  float TEnd;
  float GridOrigin; // t0 of the fixed-step grid: TStart, or the whole volume's entry (pieces)
  bool CloseAtEnd;  // a closing sample at TEnd: not where a piece's ray leaves into the next piece
  double Direction[3]; // Dir in double, for the view vector of the shading
};

/// The axis of the owned box's face that the ray crosses at t (entering, or leaving) when that
/// face is inside the whole volume, a face shared with the next piece; -1 when it is not.
int InteriorFace(const Frame& f, const PixelRay& ray, float t, bool entering)
{
  for (int a = 0; a < 3; ++a)
  {
    if (ray.Dir[a] == 0.0f)
    {
      continue;
    }
    const bool lowFace = (ray.Dir[a] > 0.0f) == entering;
    const float plane = lowFace ? f.OwnedLo[a] : f.OwnedHi[a];
    const float whole = static_cast<float>(lowFace ? f.WholeLo[a] : f.WholeHi[a]);
    const float tFace = (plane - ray.Q0[a]) / ray.Dir[a];
    if (std::abs(tFace - t) <= 1e-5f * std::max(1.0f, std::abs(t)) && plane != whole)
    {
      return a;
    }
  }
  return -1;
}

/// Fixed steps in a piece of a split volume: the brackets of the whole volume's grid are
/// shared out by their end sample, so that the pieces march exactly the brackets one process
/// marches, and none is searched twice or split at the shared plane (which would find thin
/// pairs of crossings that one process steps over). A ray entering through a face shared with
/// the previous piece starts at the last grid sample before it (in the ghost points), and
/// one leaving through a face shared with the next piece takes no closing sample there: the
/// bracket that straddles the face is the next piece's. Where the ghost points do not reach
/// that grid sample (no ghosts, or segments longer than the ghost layers), the plane stays
/// the border on both sides: a closing sample there, and an entry sample.
void OwnGridBrackets(const Frame& f, PixelRay& ray, bool leavesThroughFace)
{
  const float s = f.Policy.Segment;
  const int exitAxis = leavesThroughFace ? InteriorFace(f, ray, ray.TEnd, false) : -1;
  if (exitAxis >= 0)
  {
    // The next piece starts at the last grid sample before the face if its ghost points (as
    // many as this piece has beyond the face) reach back to it.
    const int a = exitAxis;
    const float ghosts = ray.Dir[a] > 0.0f ? f.Last[a] - f.OwnedHi[a] : f.OwnedLo[a];
    const float plane = ray.Dir[a] > 0.0f ? f.OwnedHi[a] : f.OwnedLo[a];
    const float t = ray.GridOrigin + std::floor((ray.TEnd - ray.GridOrigin) / s) * s;
    ray.CloseAtEnd = !(ghosts > 0.0f && std::abs(ray.Q0[a] + t * ray.Dir[a] - plane) <= ghosts);
  }
  if (InteriorFace(f, ray, ray.TStart, true) >= 0)
  {
    const float k = std::floor((ray.TStart - ray.GridOrigin) / s);
    const float t = ray.GridOrigin + k * s;
    bool inside = t <= ray.TStart;
    for (int a = 0; a < 3 && inside; ++a)
    {
      const float q = ray.Q0[a] + t * ray.Dir[a];
      inside = q >= 0.0f && q <= f.Last[a];
    }
    if (inside && t < ray.TStart)
    {
      // Rebase the ray there, so that every t along it stays positive (a negative t is the
      // march's "no hit"): the same points, t shifted by the start.
      for (int a = 0; a < 3; ++a)
      {
        ray.Q0[a] = static_cast<float>(ray.Q0[a] + static_cast<double>(t) * ray.Direction[a]);
      }
      ray.TEnd -= t;
      ray.GridOrigin -= t;
      ray.TStart = 0.0f;
    }
  }
}

/// Fixed steps in a piece of a split volume: a ray that lies in a plane shared with another
/// piece (within ShareOffset of it where its line crosses the whole volume's slabs along the
/// other two axes, the same in every piece, and nearly parallel to it) neither enters nor leaves
/// either piece through that plane, so OwnGridBrackets does not split it, and both pieces' boxes
/// hold it. It is moved into the plane and drawn by the piece above it, whose half-open owned box
/// [lo, hi) holds the plane. Returns false when that is the next piece (this one leaves the ray).
/// The band is far wider than the rounding by which the pieces' rays differ (the GPU's, from VTK's
/// per-piece entry points), so both pieces decide alike; FiberSurfaceRayCast.glsl has the same
/// rule.
bool TakeRayInSharedPlane(const Frame& f, PixelRay& ray)
{
  bool mine = true;
  for (int a = 0; a < 3; ++a)
  {
    float t0 = -1e30f, t1 = 1e30f;
    for (int b = 0; b < 3; ++b)
    {
      if (b != a && std::abs(ray.Dir[b]) > 1e-12f)
      {
        const float tb0 = (static_cast<float>(f.WholeLo[b]) - ray.Q0[b]) / ray.Dir[b];
        const float tb1 = (static_cast<float>(f.WholeHi[b]) - ray.Q0[b]) / ray.Dir[b];
        t0 = std::max(t0, std::min(tb0, tb1));
        t1 = std::min(t1, std::max(tb0, tb1));
      }
    }
    const float q0 = ray.Q0[a] + t0 * ray.Dir[a];
    const float q1 = ray.Q0[a] + t1 * ray.Dir[a];
    const float lo = f.OwnedLo[a], hi = f.OwnedHi[a];
    const bool inLow = static_cast<double>(lo) != f.WholeLo[a] &&
      std::abs(q0 - lo) <= ShareOffset && std::abs(q1 - lo) <= ShareOffset;
    const bool inHigh = static_cast<double>(hi) != f.WholeHi[a] &&
      std::abs(q0 - hi) <= ShareOffset && std::abs(q1 - hi) <= ShareOffset;
    if ((inLow || inHigh) && std::abs(ray.Dir[a]) <= 1e-3f)
    {
      ray.Q0[a] = inLow ? lo : hi;
      ray.Dir[a] = 0.0f;
      ray.Direction[a] = 0.0;
      const double length = std::sqrt(ray.Direction[0] * ray.Direction[0] +
        ray.Direction[1] * ray.Direction[1] + ray.Direction[2] * ray.Direction[2]);
      for (int c = 0; c < 3; ++c)
      {
        ray.Direction[c] /= length;
        ray.Dir[c] = static_cast<float>(ray.Direction[c]);
      }
      mine = mine && inLow;
    }
  }
  return mine;
}

/// The ray through normalised device point (x, y), from the near plane to the far plane or
/// the opaque geometry's depth; false when it misses the grid. Unprojection is affine in x
/// and y before the perspective division: per frame, ClipToIndex's columns give the near
/// and far points' homogeneous coordinates with two products per component; reciprocals
/// replace divisions in double (29 bits more than the float results need).
bool SetupRay(const Frame& f, double x, double y, float opaqueDepth, PixelRay& ray)
{
  const double* c = f.ClipToIndex;
  double hNear[4], hFar[4];
  for (int r = 0; r < 4; ++r)
  {
    const double xy = c[4 * r] * x + c[4 * r + 1] * y;
    hNear[r] = xy + (c[4 * r + 3] - c[4 * r + 2]);
    hFar[r] = xy + (c[4 * r + 3] + c[4 * r + 2]);
  }
  double nearPoint[3], farPoint[3], termPoint[3];
  if (!Dehomogenise(hNear, nearPoint) || !Dehomogenise(hFar, farPoint))
  {
    return false;
  }
  if (opaqueDepth == 1.0f) // nothing opaque: the far point
  {
    std::copy(farPoint, farPoint + 3, termPoint);
  }
  else
  {
    const double z = 2.0 * opaqueDepth - 1.0;
    double h[4];
    for (int r = 0; r < 4; ++r)
    {
      h[r] = c[4 * r] * x + c[4 * r + 1] * y + (c[4 * r + 2] * z + c[4 * r + 3]);
    }
    if (!Dehomogenise(h, termPoint))
    {
      return false;
    }
  }
  double dir[3] = { farPoint[0] - nearPoint[0], farPoint[1] - nearPoint[1],
    farPoint[2] - nearPoint[2] };
  const double length = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  if (!(length > 0.0))
  {
    return false;
  }
  // Entry into the owned box (all of [0, dims - 1] unless SetOwnedBox said less; with
  // guaranteed steps in a piece, the march box around it, Frame::MarchLo) in double:
  // the ray starts there, as the GPU's starts on the
  // volume's bounding box (or at the near plane inside it), so that float positions along it
  // keep their precision however far the camera is.
  const double inverseLength = 1.0 / length;
  double lo = 0.0, hi = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    dir[a] *= inverseLength;
    if (dir[a] == 0.0)
    {
      if (nearPoint[a] < f.MarchLo[a] || nearPoint[a] > f.MarchHi[a])
      {
        return false;
      }
      continue;
    }
    const double inverse = 1.0 / dir[a];
    double ta = (f.MarchLo[a] - nearPoint[a]) * inverse;
    double tb = (f.MarchHi[a] - nearPoint[a]) * inverse;
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    lo = std::max(lo, ta);
    hi = std::min(hi, tb);
  }
  if (!(lo <= hi))
  {
    return false;
  }
  double q0d[3];
  double term = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    q0d[a] = nearPoint[a] + lo * dir[a];
  }
  for (int a = 0; a < 3; ++a)
  {
    term += (termPoint[a] - q0d[a]) * dir[a];
  }
  for (int a = 0; a < 3; ++a)
  {
    ray.Q0[a] = static_cast<float>(q0d[a]);
    ray.Dir[a] = static_cast<float>(dir[a]);
  }
  std::copy(dir, dir + 3, ray.Direction);
  if (f.Piece && !f.Policy.Guaranteed && !TakeRayInSharedPlane(f, ray))
  {
    return false;
  }
  // Clip to the grid and the opaque geometry in float, as the shader does.
  float tStart = 0.0f, tExit = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const float safe = std::abs(ray.Dir[a]) > 1e-12f ? ray.Dir[a] : 1e-12f;
    const float ta = (f.MarchLo[a] - ray.Q0[a]) / safe;
    const float tb = (f.MarchHi[a] - ray.Q0[a]) / safe;
    tStart = std::max(tStart, std::min(ta, tb));
    tExit = std::min(tExit, std::max(ta, tb));
  }
  ray.TStart = tStart;
  ray.TEnd = std::min(tExit, static_cast<float>(term));
  ray.GridOrigin = tStart;
  ray.CloseAtEnd = true;
  if (f.Piece)
  {
    // A piece of a split volume: its grid is the whole volume's, t0 + k * segment from
    // where the ray enters the whole box (or the near plane inside it), as the whole volume
    // is marched in one process; so pieces take the same samples as one process does.
    double whole = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      if (dir[a] != 0.0)
      {
        const double ta = (f.WholeLo[a] - nearPoint[a]) / dir[a];
        const double tb = (f.WholeHi[a] - nearPoint[a]) / dir[a];
        whole = std::max(whole, std::min(ta, tb));
      }
    }
    ray.GridOrigin = std::min(tStart, static_cast<float>(whole - lo));
    if (!f.Policy.Guaranteed)
    {
      OwnGridBrackets(f, ray, tExit < static_cast<float>(term));
    }
  }
  return ray.TEnd > ray.TStart && f.PolygonCount > 0;
}

void Transform(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

struct PixelResult
{
  float Color[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
  float Depth = 1.0f;
  float Hit[3] = { std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::quiet_NaN(),
    std::numeric_limits<float>::quiet_NaN() };
  bool AlongBoundary = false; // RayMarch::RanAlongBoundary
  /// The polygon of the first hit when that hit is opaque (it alone makes the pixel), else -1:
  /// what Settings::InterpolateBetweenHits compares.
  int OpaquePolygon = -1;
};

/// One pixel's ray, from the near plane to the far plane or the opaque geometry; returns
/// the number of march samples.
template <bool UseBSpline>
std::uint64_t TracePixel(const Frame& f, const PixelRay& ray, PixelResult& out)
{
  FastRange<UseBSpline> range{ f, { ray.Q0[0], ray.Q0[1], ray.Q0[2] },
    { ray.Dir[0], ray.Dir[1], ray.Dir[2] } };
  FastCompositor<UseBSpline> compositor{ range, ray.Direction };
  RayMarch<FastRange<UseBSpline>, FastCompositor<UseBSpline>> march(
    range, compositor, f.Policy, ray.GridOrigin);
  TraverseMacrocells(f, march, range.Q0, range.Dir, ray.TStart, ray.TEnd, ray.CloseAtEnd);
  out.AlongBoundary = march.RanAlongBoundary();
  if (compositor.FirstHit < 0.0f)
  {
    return march.NumberOfSamples();
  }
  // Depth: the first opaque hit, else the first translucent one.
  const float tDepth = compositor.OpaqueHit >= 0.0f ? compositor.OpaqueHit : compositor.FirstHit;
  float hit[3];
  range.At(tDepth, hit);
  const double point[4] = { hit[0], hit[1], hit[2], 1.0 };
  double clip[4];
  Transform(f.IndexToClip, point, clip);
  out.Depth = static_cast<float>(0.5 * (clip[2] / clip[3]) + 0.5);
  out.OpaquePolygon = compositor.OpaqueHit == compositor.FirstHit ? compositor.FirstPolygon : -1;
  std::copy(compositor.Color, compositor.Color + 4, out.Color);
  std::copy(hit, hit + 3, out.Hit);
  return march.NumberOfSamples();
}

/// Per macrocell, the max-norm distance (in macrocells, capped at 255) to the nearest live
/// one: a forward and a backward raster pass over a grid padded with one dead layer, each
/// taking the minimum over the 13 neighbours already visited plus one, which is exact for the
/// max norm (the 3x3x3 neighbourhood is its unit ball). Per row, the 12 neighbours in the
/// previous row and plane are reduced first (a loop the compiler vectorises), then the row's
/// own recurrence runs. O(macrocells); 1/512 of the voxels at the default macrocell size.
void ComputeEmptyRadius(
  const std::vector<std::uint8_t>& live, const int cells[3], std::vector<std::uint8_t>& radius)
{
  const int nx = cells[0], ny = cells[1], nz = cells[2];
  const std::size_t px = static_cast<std::size_t>(nx) + 2, py = static_cast<std::size_t>(ny) + 2;
  const std::size_t pz = static_cast<std::size_t>(nz) + 2;
  std::vector<std::uint8_t> grid(px * py * pz, 255);
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      const std::uint8_t* in = &live[(static_cast<std::size_t>(z) * ny + y) * nx];
      std::uint8_t* out = &grid[((z + 1) * py + (y + 1)) * px + 1];
      for (int x = 0; x < nx; ++x)
      {
        out[x] = in[x] != 0 ? 0 : 255;
      }
    }
  }
  std::vector<std::uint8_t> before(px);
  auto plus1 = [](std::uint8_t v) { return static_cast<std::uint8_t>(v == 255 ? 255 : v + 1); };
  auto min3 = [](const std::uint8_t* r, std::size_t x) {
    return std::min(std::min(r[x - 1], r[x]), r[x + 1]);
  };
  for (int sign : { 1, -1 })
  {
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(px) * sign;
    const std::ptrdiff_t plane = static_cast<std::ptrdiff_t>(px * py) * sign;
    for (int zi = 1; zi <= nz; ++zi)
    {
      const std::size_t z = sign > 0 ? zi : nz + 1 - zi;
      for (int yi = 1; yi <= ny; ++yi)
      {
        const std::size_t y = sign > 0 ? yi : ny + 1 - yi;
        std::uint8_t* r = &grid[(z * py + y) * px];
        const std::uint8_t* a = r - row;   // the previous row of this plane
        const std::uint8_t* b = r - plane; // the previous plane: rows y - 1, y, y + 1
        for (std::size_t x = 1; x <= static_cast<std::size_t>(nx); ++x)
        {
          const std::uint8_t m =
            std::min(std::min(min3(a, x), min3(b - px, x)), std::min(min3(b, x), min3(b + px, x)));
          before[x] = plus1(m);
        }
        if (sign > 0)
        {
          for (std::size_t x = 1; x <= static_cast<std::size_t>(nx); ++x)
          {
            r[x] = std::min(std::min(r[x], before[x]), plus1(r[x - 1]));
          }
        }
        else
        {
          for (std::size_t x = nx; x >= 1; --x)
          {
            r[x] = std::min(std::min(r[x], before[x]), plus1(r[x + 1]));
          }
        }
      }
    }
  }
  radius.resize(live.size());
  for (int z = 0; z < nz; ++z)
  {
    for (int y = 0; y < ny; ++y)
    {
      const std::uint8_t* in = &grid[((z + 1) * py + (y + 1)) * px + 1];
      std::copy(in, in + nx, &radius[(static_cast<std::size_t>(z) * ny + y) * nx]);
    }
  }
}
/// Grows the frame's hit rectangle (x0, y0, x1, y1, exclusive) by a thread's own, if it has one.
void MergeHitRegion(const int local[4], std::mutex& regionMutex, int region[4])
{
  if (local[2] > local[0])
  {
    const std::lock_guard<std::mutex> lock(regionMutex);
    region[0] = std::min(region[0], local[0]);
    region[1] = std::min(region[1], local[1]);
    region[2] = std::max(region[2], local[2]);
    region[3] = std::max(region[3], local[3]);
  }
}

/// RenderBetweenHits: how far apart (voxels, index space) the hits of the traced pixels around
/// a pixel may lie, and how much their colours (each channel, premultiplied) may differ, for
/// the pixel to take their mean. Two pixels apart within half a voxel is a view where a voxel
/// covers four or more pixels; a colour step of 2 levels keeps creases, highlights' edges and
/// colour-by bands traced.
constexpr float InterpolationGap = 0.5f;
/// The first pass traces every InterpolationLattice-th pixel in x and y (a power of 2); each
/// finer level halves the spacing, filling or tracing the pixels midway between the last
/// level's. 4 traced 1/16 of the rays of a filled view first: faster than 2 (1/4) by a fifth in
/// issue 22's Revolution view, while 8 was no faster (BENCHMARKS.md).
constexpr int InterpolationLattice = 4;
constexpr float InterpolationColourStep = 2.0f / 255.0f;

/**
 * Still frames with FiberRenderSettings::InterpolateBetweenHits: the rays of every fourth pixel
 * in x and y (InterpolationLattice) first; then, level by level, each pixel midway between the
 * last level's takes the mean colour, depth and hit point of those around it (left and right,
 * below and above, or the four diagonal ones) where they all hit the same polygon opaquely at
 * points within InterpolationGap of each other, alike in colour (InterpolationColourStep) and in
 * front of the pixel's opaque geometry; where they all hit nothing and nothing opaque is in the
 * way, it stays empty. Any other pixel traces its own ray. Where a voxel covers many pixels, the
 * surface between pixels a few apart is flat to far below a pixel, so the mean is the traced
 * colour to within a level; what it can miss is a feature a few pixels thin that the pixels
 * around it see past (measured in BENCHMARKS.md).
 */
void RenderBetweenHits(const Frame& f, const FiberRayCaster::View& view, bool bspline,
  FiberRayCaster::Image& image, std::atomic<std::uint64_t>& samples, std::mutex& regionMutex,
  int region[4])
{
  const int width = image.Width, height = image.Height;
  // Per pixel, the polygon of a traced opaque first hit, Miss for a traced ray that hit
  // nothing with no opaque geometry in its way, else -1.
  constexpr std::int8_t Miss = -2;
  std::vector<std::int8_t> opaque(static_cast<std::size_t>(width) * height, -1);
  auto unoccluded = [&](std::size_t pixel) {
    return !view.OpaqueDepth || view.OpaqueDepth[pixel] >= 1.0f;
  };
  const int tilesX = (width + TileSize - 1) / TileSize;
  const int tilesY = (height + TileSize - 1) / TileSize;
  const vtkIdType tiles = static_cast<vtkIdType>(tilesX) * tilesY;
  auto forTiles = [&](auto&& pixel) {
    vtkSMPTools::For(0, tiles, 1, [&](vtkIdType begin, vtkIdType end) {
      std::uint64_t local = 0;
      int localRegion[4] = { width, height, 0, 0 };
      for (vtkIdType tile = begin; tile < end; ++tile)
      {
        const int tx = static_cast<int>(tile % tilesX);
        const int ty = static_cast<int>(tile / tilesX);
        for (int y = ty * TileSize; y < std::min(height, (ty + 1) * TileSize); ++y)
        {
          for (int x = tx * TileSize; x < std::min(width, (tx + 1) * TileSize); ++x)
          {
            if (pixel(x, y, local))
            {
              localRegion[0] = std::min(localRegion[0], x);
              localRegion[1] = std::min(localRegion[1], y);
              localRegion[2] = std::max(localRegion[2], x + 1);
              localRegion[3] = std::max(localRegion[3], y + 1);
            }
          }
        }
      }
      samples += local;
      MergeHitRegion(localRegion, regionMutex, region);
    });
  };
  // Traces pixel (x, y) into the image; whether it hit.
  auto trace = [&](int x, int y, std::uint64_t& local) {
    const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
    const double nx = 2.0 * (x + 0.5) / width - 1.0;
    const double ny = 2.0 * (y + 0.5) / height - 1.0;
    PixelRay ray;
    PixelResult result;
    if (SetupRay(f, nx, ny, view.OpaqueDepth ? view.OpaqueDepth[pixel] : 1.0f, ray))
    {
      local += bspline ? TracePixel<true>(f, ray, result) : TracePixel<false>(f, ray, result);
    }
    if (std::isnan(result.Hit[0]))
    {
      opaque[pixel] = unoccluded(pixel) ? Miss : -1;
      return false;
    }
    std::copy(result.Color, result.Color + 4, &image.Color[4 * pixel]);
    image.Depth[pixel] = result.Depth;
    std::copy(result.Hit, result.Hit + 3, &image.HitPoint[3 * pixel]);
    opaque[pixel] = static_cast<std::int8_t>(result.OpaquePolygon);
    return true;
  };
  forTiles([&](int x, int y, std::uint64_t& local) {
    return (x % InterpolationLattice == 0 && y % InterpolationLattice == 0) ? trace(x, y, local)
                                                                            : false;
  });
  const float gap2 = InterpolationGap * InterpolationGap;
  for (int s = InterpolationLattice / 2; s >= 1; s /= 2)
  {
    forTiles([&](int x, int y, std::uint64_t& local) {
      if (x % s != 0 || y % s != 0)
      {
        return false; // a finer level's
      }
      if (x % (2 * s) == 0 && y % (2 * s) == 0)
      {
        return !std::isnan(image.HitPoint[3 * (static_cast<std::size_t>(y) * width + x)]);
      }
      // The pixels of the coarser levels around (x, y): along the axis where it lies between
      // them, or the four diagonal ones.
      int around[4][2];
      int count = 0;
      const int dx = x % (2 * s) != 0 ? s : 0, dy = y % (2 * s) != 0 ? s : 0;
      for (int j = -dy; j <= dy; j += std::max(2 * dy, 1))
      {
        for (int i = -dx; i <= dx; i += std::max(2 * dx, 1))
        {
          around[count][0] = x + i;
          around[count][1] = y + j;
          ++count;
        }
      }
      bool fill = true;
      std::size_t index[4];
      for (int k = 0; k < count && fill; ++k)
      {
        fill = around[k][0] < width && around[k][1] < height;
        index[k] = fill ? static_cast<std::size_t>(around[k][1]) * width + around[k][0] : 0;
        fill = fill && opaque[index[k]] != -1 && opaque[index[k]] == opaque[index[0]];
      }
      // A crease, a highlight's edge or a colour-by band between them: the pixel's own ray.
      for (int c = 0; c < 4 && fill; ++c)
      {
        float lo = image.Color[4 * index[0] + c], hi = lo;
        for (int k = 1; k < count; ++k)
        {
          lo = std::min(lo, image.Color[4 * index[k] + c]);
          hi = std::max(hi, image.Color[4 * index[k] + c]);
        }
        fill = hi - lo <= InterpolationColourStep;
      }
      const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
      if (fill && opaque[index[0]] == Miss)
      {
        // Rays that hit nothing all around, and nothing opaque here either: nothing here.
        if (unoccluded(pixel))
        {
          opaque[pixel] = Miss;
          return false;
        }
        return trace(x, y, local);
      }
      for (int a = 0; a < count && fill; ++a)
      {
        for (int b = a + 1; b < count && fill; ++b)
        {
          const float* p = &image.HitPoint[3 * index[a]];
          const float* q = &image.HitPoint[3 * index[b]];
          const float d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
            (p[2] - q[2]) * (p[2] - q[2]);
          fill = d2 <= gap2;
        }
      }
      float depth = 0.0f;
      for (int k = 0; k < count && fill; ++k)
      {
        depth += image.Depth[index[k]];
      }
      depth /= static_cast<float>(count);
      // Opaque geometry in front of the surface there (an occluder's edge): the pixel's own ray.
      fill = fill && (!view.OpaqueDepth || depth < view.OpaqueDepth[pixel] - 1e-6f);
      if (!fill)
      {
        return trace(x, y, local);
      }
      const float w = 1.0f / static_cast<float>(count);
      for (int c = 0; c < 4; ++c)
      {
        float sum = 0.0f;
        for (int k = 0; k < count; ++k)
        {
          sum += image.Color[4 * index[k] + c];
        }
        image.Color[4 * pixel + c] = sum * w;
      }
      for (int c = 0; c < 3; ++c)
      {
        float sum = 0.0f;
        for (int k = 0; k < count; ++k)
        {
          sum += image.HitPoint[3 * index[k] + c];
        }
        image.HitPoint[3 * pixel + c] = sum * w;
      }
      image.Depth[pixel] = depth;
      opaque[pixel] = opaque[index[0]];
      return true;
    });
  }
}
} // namespace

struct FiberRayCaster::Internals
{
  const float* Pair = nullptr;
  int Dims[3] = { 0, 0, 0 };
  int OwnedLo[3] = { 0, 0, 0 };
  int OwnedHi[3] = { -1, -1, -1 }; // empty: the whole grid
  int WholeLo[3] = { 0, 0, 0 };
  int WholeHi[3] = { -1, -1, -1 }; // empty: the grid
  std::vector<float> Ranges;
  std::vector<float> Speeds;
  std::vector<std::uint8_t> LiveMask;
  std::vector<std::uint8_t> EmptyRadius; // see Frame::EmptyRadius
  bool LiveDirty = true;
  bool EmptyRadiusDirty = true;
  SubcellGrid Subcells; // from the volume, once per data change
  bool SubcellsDirty = true;
  // Per macrocell, the subcells' must-sample bits and the epoch they were computed in.
  std::unique_ptr<std::atomic<std::uint64_t>[]> SubcellMust;
  std::unique_ptr<std::atomic<std::uint32_t>[]> SubcellStamp;
  std::uint32_t Epoch = 0;
  double LiveFraction = 0.0;

  std::vector<Polygon> Polygons;
  std::vector<RangePoint<float>> Vertices; // all drawn polygons' vertices, in order
  int Start[MaxPolygons] = {};
  int Count[MaxPolygons] = {};
  std::vector<SegmentChunk> Segments; // all drawn polygons' segments, four by four
  int SegmentStart[MaxPolygons] = {};
  int SegmentChunks[MaxPolygons] = {};

  int Resolution = 0;
  std::vector<float> Sdf; // RGBA per texel, as the mapper's texture

  FiberRayCaster::ColorBy Coloring;
};

FiberRayCaster::FiberRayCaster()
  : Internal(new Internals)
{}

FiberRayCaster::~FiberRayCaster()
{
  delete this->Internal;
}

bool FiberRayCaster::SetVolume(const float* pair, const int dims[3])
{
  Internals& in = *this->Internal;
  const bool ok = pair && dims[0] >= 2 && dims[1] >= 2 && dims[2] >= 2;
  in.Pair = ok ? pair : nullptr;
  for (int a = 0; a < 3; ++a)
  {
    in.Dims[a] = ok ? dims[a] : 0;
  }
  in.SubcellsDirty = true;
  return ok;
}

void FiberRayCaster::SetOwnedBox(const int lo[3], const int hi[3])
{
  Internals& in = *this->Internal;
  std::copy(lo, lo + 3, in.OwnedLo);
  std::copy(hi, hi + 3, in.OwnedHi);
}

void FiberRayCaster::SetWholeBox(const int lo[3], const int hi[3])
{
  Internals& in = *this->Internal;
  std::copy(lo, lo + 3, in.WholeLo);
  std::copy(hi, hi + 3, in.WholeHi);
}

void FiberRayCaster::SetMacrocells(
  const MacrocellLayout& layout, const float* ranges, const float* speeds)
{
  Internals& in = *this->Internal;
  this->Layout = layout;
  const std::size_t cells = layout.NumberOfMacrocells();
  in.Ranges.assign(ranges, ranges + 4 * cells);
  in.Speeds.assign(speeds, speeds + cells);
  in.LiveDirty = true;
  in.SubcellsDirty = true;
}

void FiberRayCaster::BuildMacrocells(int cellSize, int halo)
{
  Internals& in = *this->Internal;
  if (!in.Pair)
  {
    return;
  }
  this->Layout = MacrocellLayout::Make(in.Dims, cellSize, halo);
  in.Ranges.resize(4 * this->Layout.NumberOfMacrocells());
  in.Speeds.resize(this->Layout.NumberOfMacrocells());
  ComputeMacrocellRanges(in.Pair, this->Layout, in.Ranges.data());
  ComputeMacrocellSpeedBounds(in.Pair, this->Layout, in.Speeds.data());
  in.LiveDirty = true;
  in.SubcellsDirty = true;
}

void FiberRayCaster::SetPolygons(const std::vector<Polygon>& polygons)
{
  Internals& in = *this->Internal;
  in.Polygons.assign(polygons.begin(),
    polygons.begin() + std::min<std::size_t>(polygons.size(), MaximumNumberOfPolygons));
  in.Vertices.clear();
  for (std::size_t p = 0; p < in.Polygons.size(); ++p)
  {
    in.Start[p] = static_cast<int>(in.Vertices.size());
    in.Count[p] = static_cast<int>(in.Polygons[p].Vertices.size());
    in.Vertices.insert(
      in.Vertices.end(), in.Polygons[p].Vertices.begin(), in.Polygons[p].Vertices.end());
  }
  in.Segments.clear();
  for (std::size_t p = 0; p < in.Polygons.size(); ++p)
  {
    const std::vector<RangePoint<float>>& v = in.Polygons[p].Vertices;
    const int count = static_cast<int>(v.size());
    const int segments = count == 0 ? 0 : (in.Polygons[p].Closed ? count : count - 1);
    in.SegmentStart[p] = static_cast<int>(in.Segments.size());
    in.SegmentChunks[p] = (segments + 3) / 4;
    for (int c = 0; c < in.SegmentChunks[p]; ++c)
    {
      SegmentChunk chunk;
      for (int i = 0; i < 4; ++i)
      {
        const int s = 4 * c + i;
        if (s >= segments)
        {
          // Far away (no nearer than any real segment, squares still finite), horizontal.
          chunk.Ax[i] = chunk.Ay[i] = chunk.By[i] = 1e18f;
          chunk.Ex[i] = chunk.Ey[i] = chunk.Len2[i] = 0.0f;
          continue;
        }
        const RangePoint<float>& a = v[s];
        const RangePoint<float>& b = v[s + 1 == count ? 0 : s + 1];
        chunk.Ax[i] = a[0];
        chunk.Ay[i] = a[1];
        chunk.By[i] = b[1];
        chunk.Ex[i] = b[0] - a[0];
        chunk.Ey[i] = b[1] - a[1];
        chunk.Len2[i] = chunk.Ex[i] * chunk.Ex[i] + chunk.Ey[i] * chunk.Ey[i];
      }
      in.Segments.push_back(chunk);
    }
  }
  in.LiveDirty = true;
}

void FiberRayCaster::SetDistanceField(
  int resolution, const std::vector<const float*>& planes, float fill)
{
  Internals& in = *this->Internal;
  in.Resolution = resolution >= 2 ? resolution : 0;
  const std::size_t texels = static_cast<std::size_t>(in.Resolution) * in.Resolution;
  in.Sdf.assign(4 * texels, fill);
  for (std::size_t p = 0; p < planes.size() && p < static_cast<std::size_t>(MaxPolygons); ++p)
  {
    if (!planes[p])
    {
      continue;
    }
    for (std::size_t t = 0; t < texels; ++t)
    {
      in.Sdf[4 * t + p] = planes[p][t];
    }
  }
  in.LiveDirty = true;
}

std::vector<FiberRayCaster::Polygon> FiberRayCaster::DrawnPolygons(vtkFiberPolygonSet* polygons,
  vtkFiberSignedDistanceField* distance, const FiberRangeMap& map, int maximumExactVertices,
  bool* fits, std::vector<int>* dropped)
{
  std::vector<Polygon> drawn;
  const int count = polygons ? std::min(polygons->GetNumberOfPolygons(), MaxPolygons) : 0;
  int used = 0;
  bool allFit = true;
  for (int p = 0; p < count; ++p)
  {
    Polygon polygon;
    double rgba[4];
    polygons->GetColor(p, rgba);
    for (int c = 0; c < 4; ++c)
    {
      polygon.Color[c] = static_cast<float>(std::min(1.0, std::max(0.0, rgba[c])));
    }
    polygon.Closed = polygons->GetClosed(p);
    const std::vector<Point2> vertices =
      distance->GetPolygonValid(p) ? polygons->GetCleanVertices(p) : std::vector<Point2>();
    if (used + static_cast<int>(vertices.size()) <= maximumExactVertices)
    {
      for (const Point2& v : vertices)
      {
        const Point2 u = map.Normalise(v);
        polygon.Vertices.push_back({ static_cast<float>(u[0]), static_cast<float>(u[1]) });
      }
      used += static_cast<int>(vertices.size());
    }
    else
    {
      allFit = false;
      polygon.Exact = false;
      if (dropped)
      {
        dropped->push_back(p);
      }
    }
    drawn.push_back(polygon);
  }
  if (fits)
  {
    *fits = allFit;
  }
  return drawn;
}

bool FiberRayCaster::SetPolygons(vtkFiberPolygonSet* polygons,
  vtkFiberSignedDistanceField* distance, const FiberRangeMap& map, int maximumExactVertices)
{
  bool fits = true;
  this->SetPolygons(DrawnPolygons(polygons, distance, map, maximumExactVertices, &fits));
  std::vector<const float*> planes;
  const int count = polygons ? std::min(polygons->GetNumberOfPolygons(), MaxPolygons) : 0;
  for (int p = 0; p < count; ++p)
  {
    planes.push_back(distance->GetPlane(p));
  }
  this->SetDistanceField(
    distance->GetResolution(), planes, static_cast<float>(distance->GetMaximumDistance()));
  return fits;
}

void FiberRayCaster::SetColorBy(const ColorBy& colorBy)
{
  this->Internal->Coloring = colorBy;
}

double FiberRayCaster::UpdateLiveCells()
{
  Internals& in = *this->Internal;
  if (!in.LiveDirty)
  {
    return 0.0;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::size_t cells = this->Layout.NumberOfMacrocells();
  in.LiveMask.assign(cells, 0);
  const int polygons = static_cast<int>(in.Polygons.size());
  if (in.Ranges.size() == 4 * cells && in.Resolution >= 2 && polygons > 0)
  {
    Frame f;
    f.Sdf = in.Sdf.data();
    f.Resolution = in.Resolution;
    f.Texel = 1.0f / static_cast<float>(in.Resolution);
    f.PolygonCount = polygons;
    const float* ranges = in.Ranges.data();
    std::uint8_t* mask = in.LiveMask.data();
    vtkSMPTools::For(0, static_cast<vtkIdType>(cells), [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType m = begin; m < end; ++m)
      {
        mask[m] = f.LiveBits(ranges + 4 * m);
      }
    });
  }
  in.EmptyRadiusDirty = true; // the next frame computes it (not the edit: O(macrocells), serial)
  ++in.Epoch;                 // the subcells' must-sample bits are computed again on first use
  std::size_t live = 0;
  for (std::uint8_t bits : in.LiveMask)
  {
    live += bits != 0;
  }
  in.LiveFraction = cells > 0 ? static_cast<double>(live) / cells : 0.0;
  in.LiveDirty = false;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

double FiberRayCaster::GetLiveFraction() const
{
  return this->Internal->LiveFraction;
}

void FiberRayCaster::Render(
  const View& view, const Settings& settings, const Material& material, Image& image)
{
  const auto start = std::chrono::steady_clock::now();
  Internals& in = *this->Internal;
  const int width = std::max(0, view.Width);
  const int height = std::max(0, view.Height);
  const int stride = std::min(64, std::max(1, settings.PixelStride));
  const int tracedWidth = (width + stride - 1) / stride;
  const int tracedHeight = (height + stride - 1) / stride;
  const bool replicate = settings.ReplicateStride || stride == 1;
  image.Width = replicate ? width : tracedWidth;
  image.Height = replicate ? height : tracedHeight;
  const std::size_t pixels = static_cast<std::size_t>(image.Width) * image.Height;
  image.Color.assign(4 * pixels, 0.0f);
  image.Depth.assign(pixels, 1.0f);
  image.HitPoint.assign(3 * pixels, std::numeric_limits<float>::quiet_NaN());
  image.Samples = 0;
  image.RaysAlongBoundaries = 0;
  const std::size_t cells = this->Layout.NumberOfMacrocells();
  const bool ready = in.Pair && in.Resolution >= 2 && !in.Polygons.empty() && pixels > 0 &&
    in.Ranges.size() == 4 * cells && in.Speeds.size() == cells &&
    std::equal(in.Dims, in.Dims + 3, this->Layout.PointDims);
  if (!ready)
  {
    image.Milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return;
  }
  this->UpdateLiveCells();
  if (in.SubcellsDirty)
  {
    // Once per data change (O(volume)), like the macrocell ranges.
    ComputeSubcellGrid(
      in.Pair, this->Layout, SubcellGrid::DefaultSplit(this->Layout.CellSize), in.Subcells);
    in.SubcellMust.reset(new std::atomic<std::uint64_t>[cells]);
    in.SubcellStamp.reset(new std::atomic<std::uint32_t>[cells]);
    for (std::size_t m = 0; m < cells; ++m)
    {
      in.SubcellMust[m].store(0, std::memory_order_relaxed);
      in.SubcellStamp[m].store(0, std::memory_order_relaxed);
    }
    in.SubcellsDirty = false;
    ++in.Epoch;
  }
  if (in.EmptyRadiusDirty)
  {
    ComputeEmptyRadius(in.LiveMask, this->Layout.Cells, in.EmptyRadius);
    in.EmptyRadiusDirty = false;
  }

  Frame f;
  f.Pair = in.Pair;
  for (int a = 0; a < 3; ++a)
  {
    f.Dims[a] = in.Dims[a];
    f.Last[a] = static_cast<float>(in.Dims[a] - 1);
    // An owned box that is empty or not inside the grid means the whole grid.
    const bool owned =
      in.OwnedLo[a] >= 0 && in.OwnedLo[a] < in.OwnedHi[a] && in.OwnedHi[a] <= in.Dims[a] - 1;
    f.OwnedLo[a] = owned ? static_cast<float>(in.OwnedLo[a]) : 0.0f;
    f.OwnedHi[a] = owned ? static_cast<float>(in.OwnedHi[a]) : f.Last[a];
    const bool whole = in.WholeLo[a] <= 0 && in.WholeHi[a] >= in.Dims[a] - 1;
    f.WholeLo[a] = whole ? in.WholeLo[a] : 0.0;
    f.WholeHi[a] = whole ? in.WholeHi[a] : f.Last[a];
    f.Piece = f.Piece || f.WholeLo[a] != f.OwnedLo[a] || f.WholeHi[a] != f.OwnedHi[a];
    f.BaseLimitIndex[a] = std::max(in.Dims[a] - 2, 0);
    f.Cells[a] = this->Layout.Cells[a];
  }
  f.Stride[0] = 2;
  f.Stride[1] = 2 * static_cast<std::size_t>(in.Dims[0]);
  f.Stride[2] = f.Stride[1] * static_cast<std::size_t>(in.Dims[1]);
  f.CellSize = static_cast<float>(this->Layout.CellSize);
  f.LiveMask = in.LiveMask.data();
  f.EmptyRadius = in.EmptyRadius.data();
  f.Speeds = in.Speeds.data();
  f.Subcells = &in.Subcells;
  f.Split = in.Subcells.Split;
  f.SubcellSize = static_cast<float>(in.Subcells.SubcellSize());
  f.SubcellMust = in.SubcellMust.get();
  f.SubcellStamp = in.SubcellStamp.get();
  f.Epoch = in.Epoch;
  f.PolygonCount = static_cast<int>(in.Polygons.size());
  for (int p = 0; p < f.PolygonCount; ++p)
  {
    f.Closed[p] = in.Polygons[p].Closed;
    f.OpenPolygons |= static_cast<std::uint8_t>(f.Closed[p] ? 0u : 1u << p);
    f.Start[p] = in.Start[p];
    f.Count[p] = in.Count[p];
    std::copy(in.Polygons[p].Color, in.Polygons[p].Color + 4, f.Color[p]);
  }
  f.Vertices = in.Vertices.data();
  f.Segments = in.Segments.data();
  std::copy(in.SegmentStart, in.SegmentStart + MaxPolygons, f.SegmentStart);
  std::copy(in.SegmentChunks, in.SegmentChunks + MaxPolygons, f.SegmentChunks);
  f.Sdf = in.Sdf.data();
  f.Resolution = in.Resolution;
  f.Texel = 1.0f / static_cast<float>(in.Resolution);
  f.ExactMask = 0;
  for (int p = 0; p < f.PolygonCount && settings.ExactDistance; ++p)
  {
    f.ExactMask |= in.Polygons[p].Exact ? 1u << p : 0u;
  }
  f.SkipEmpty = settings.SkipEmptySpace;
  f.Leap = settings.LeapOverEmptySpace;
  const FiberRenderSettings limited = settings.Clamped();
  f.Policy.Segment = static_cast<float>(limited.SegmentSize);
  f.Policy.Guaranteed = limited.GuaranteedHits;
  f.Policy.MinimumStep = static_cast<float>(limited.MinimumStep);
  f.Policy.RefinementIterations = limited.RefinementIterations;
  f.Policy.Secant = true;
  f.Policy.RefinementTolerance = static_cast<float>(FiberRenderSettings::RefinementTolerance);
  // Fixed steps leave out samples that no crossing can be near (same brackets, same frame).
  f.Policy.SkipByDistance = !f.Policy.Guaranteed && settings.SkipWithinMacrocells;
  // With exact distances every d is a lower bound on the distance to the boundary: the
  // exact one within two texels of it, elsewhere the lookup less 1.5 texels (the bilinear
  // lookup of exact texel distances is within sqrt(2) texels of the distance, and u stays in
  // [0, 1]^2, where the clamped lookup keeps that bound). The lookup alone changes by up to
  // sqrt(2) per unit of distance.
  // One slope for all polygons: sqrt(2) as soon as one of them is on its lookup alone.
  f.Policy.DistanceSlope = f.ExactMask == (1u << f.PolygonCount) - 1u ? 1.0f : 1.41421356f;
  f.SubcellSkipping = f.Policy.SkipByDistance && f.SkipEmpty && f.Split > 1;
  // Guaranteed steps in a piece: each crossing is the piece's whose half-open owned box holds
  // it (Frame::OwnsPoint), and the march reaches up to one point into the ghost points
  // across a shared face, so that the steps around a crossing next to the face are a
  // continuous march as in one process (none stops or starts at the plane). The reach stays
  // where the field reads ghost points only: the cubic B-spline reads 1 point below and 2
  // above a sample.
  f.OwnHits = f.Piece && f.Policy.Guaranteed;
  const bool bspline = settings.Interpolation == FiberInterpolation::CubicBSpline;
  const float stencilBelow = bspline ? 1.0f : 0.0f, stencilAbove = bspline ? 2.0f : 0.0f;
  constexpr float infinity = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a)
  {
    const bool lowShared = f.OwnHits && static_cast<double>(f.OwnedLo[a]) != f.WholeLo[a];
    const bool highShared = f.OwnHits && static_cast<double>(f.OwnedHi[a]) != f.WholeHi[a];
    const float below = std::min(std::max(f.OwnedLo[a] - stencilBelow, 0.0f), 1.0f);
    const float above = std::min(std::max(f.Last[a] - f.OwnedHi[a] - stencilAbove, 0.0f), 1.0f);
    f.MarchLo[a] = lowShared ? f.OwnedLo[a] - below : f.OwnedLo[a];
    f.MarchHi[a] = highShared ? f.OwnedHi[a] + above : f.OwnedHi[a];
    // The border between two pieces' hits lies ShareOffset below the shared plane when the
    // march reaches across it: off the lattice plane, where an axis-aligned camera puts whole
    // rows of rays, so that pieces whose rays differ by rounding (the GPU's) decide such a ray
    // alike.
    f.KeepLo[a] = lowShared ? f.OwnedLo[a] - (below > 0.0f ? ShareOffset : 0.0f) : -infinity;
    f.KeepHi[a] = highShared ? f.OwnedHi[a] - (above > 0.0f ? ShareOffset : 0.0f) : infinity;
  }
  f.Material[0] = material.Ambient;
  f.Material[1] = material.Diffuse;
  f.Material[2] = material.Specular;
  f.Material[3] = std::max(1.0f, material.SpecularPower);
  f.LightCount = std::min(std::max(material.NumberOfLights, 0), MaximumNumberOfLights);
  for (int i = 0; i < f.LightCount; ++i)
  {
    std::copy(material.LightDirection[i], material.LightDirection[i] + 3, f.LightDirection[i]);
    std::copy(material.LightColor[i], material.LightColor[i] + 3, f.LightColor[i]);
  }
  const ColorBy& coloring = in.Coloring;
  if (coloring.Values && coloring.Table.size() >= 8)
  {
    f.ColorValues = coloring.Values;
    f.ColorTable = coloring.Table.data();
    f.ColorTableSize = static_cast<int>(coloring.Table.size() / 4);
    std::copy(coloring.Range, coloring.Range + 2, f.ColorRange);
    f.ColorLog = coloring.Log;
    std::copy(coloring.NanColor, coloring.NanColor + 3, f.ColorNan);
  }
  std::copy(view.IndexToDataset, view.IndexToDataset + 9, f.IndexToDataset);
  {
    // Gradients transform with the transpose of d(index)/d(dataset).
    double m[16] = { view.IndexToDataset[0], view.IndexToDataset[1], view.IndexToDataset[2], 0,
      view.IndexToDataset[3], view.IndexToDataset[4], view.IndexToDataset[5], 0,
      view.IndexToDataset[6], view.IndexToDataset[7], view.IndexToDataset[8], 0, 0, 0, 0, 1 };
    double inverse[16];
    vtkMatrix4x4::Invert(m, inverse);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        f.NormalToDataset[3 * r + c] = static_cast<float>(inverse[4 * c + r]);
      }
    }
  }
  std::copy(view.IndexToClip, view.IndexToClip + 16, f.IndexToClip);
  vtkMatrix4x4::Invert(view.IndexToClip, f.ClipToIndex);

  const int tilesX = (tracedWidth + TileSize - 1) / TileSize;
  const int tilesY = (tracedHeight + TileSize - 1) / TileSize;
  std::atomic<std::uint64_t> samples(0);
  std::atomic<std::uint64_t> alongBoundaries(0);
  std::mutex regionMutex;
  int region[4] = { width, height, 0, 0 }; // x0, y0, x1, y1 (exclusive)
  if (stride == 1 && !f.Policy.Guaranteed && settings.InterpolateBetweenHits)
  {
    RenderBetweenHits(f, view, bspline, image, samples, regionMutex, region);
  }
  else
  {
    vtkSMPTools::For(
      0, static_cast<vtkIdType>(tilesX) * tilesY, 1, [&](vtkIdType begin, vtkIdType end) {
        std::uint64_t local = 0, localAlong = 0;
        int localRegion[4] = { width, height, 0, 0 };
        for (vtkIdType tile = begin; tile < end; ++tile)
        {
          const int tx = static_cast<int>(tile % tilesX);
          const int ty = static_cast<int>(tile / tilesX);
          const int x0 = tx * TileSize, x1 = std::min(tracedWidth, (tx + 1) * TileSize);
          for (int by = ty * TileSize; by < std::min(tracedHeight, (ty + 1) * TileSize); ++by)
          {
            // A row's rays first: their set-ups are independent, so they overlap in the core.
            PixelRay rays[TileSize];
            bool valid[TileSize];
            const int py = by * stride;
            const double y = 2.0 * (py + 0.5) / height - 1.0;
            for (int bx = x0; bx < x1; ++bx)
            {
              const int px = bx * stride;
              const double x = 2.0 * (px + 0.5) / width - 1.0;
              const float opaque = view.OpaqueDepth
                ? view.OpaqueDepth[static_cast<std::size_t>(py) * width + px]
                : 1.0f;
              valid[bx - x0] = SetupRay(f, x, y, opaque, rays[bx - x0]);
            }
            for (int bx = x0; bx < x1; ++bx)
            {
              const int px = bx * stride;
              PixelResult result;
              if (valid[bx - x0])
              {
                local += bspline ? TracePixel<true>(f, rays[bx - x0], result)
                                 : TracePixel<false>(f, rays[bx - x0], result);
                localAlong += result.AlongBoundary ? 1 : 0;
              }
              if (std::isnan(result.Hit[0]))
              {
                continue; // no hit: the frame starts so
              }
              localRegion[0] = std::min(localRegion[0], px);
              localRegion[1] = std::min(localRegion[1], py);
              localRegion[2] = std::max(localRegion[2], std::min(width, px + stride));
              localRegion[3] = std::max(localRegion[3], std::min(height, py + stride));
              // The image's pixels this ray stands for: its block, or itself alone.
              const int fromX = replicate ? px : bx, fromY = replicate ? py : by;
              const int toX = replicate ? std::min(width, px + stride) : bx + 1;
              const int toY = replicate ? std::min(height, py + stride) : by + 1;
              for (int yy = fromY; yy < toY; ++yy)
              {
                for (int xx = fromX; xx < toX; ++xx)
                {
                  const std::size_t pixel = static_cast<std::size_t>(yy) * image.Width + xx;
                  std::copy(result.Color, result.Color + 4, &image.Color[4 * pixel]);
                  image.Depth[pixel] = result.Depth;
                  std::copy(result.Hit, result.Hit + 3, &image.HitPoint[3 * pixel]);
                }
              }
            }
          }
        }
        samples += local;
        alongBoundaries += localAlong;
        MergeHitRegion(localRegion, regionMutex, region);
      });
  }
  image.Samples = samples.load();
  image.RaysAlongBoundaries = alongBoundaries.load();
  if (region[2] > region[0])
  {
    image.HitRegion[0] = region[0];
    image.HitRegion[1] = region[1];
    image.HitRegion[2] = region[2] - region[0];
    image.HitRegion[3] = region[3] - region[1];
  }
  image.Milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace fibersurfaces
