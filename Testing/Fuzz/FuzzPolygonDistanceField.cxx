// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes -> control polygons (as triplets, flags and colours, and
// as the text form) -> validation and signed distance fields. Checks what must hold for any
// input: no crash, no NaN in a plane, |d| <= MaximumDistance, invalid polygons flat at
// +MaximumDistance, and for valid closed polygons the sign of each texel equals the
// even-odd inside test at the texel centre (away from the boundary, where float rounding of
// the scanline may legitimately differ).
#include "FiberRangeGeometry.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSignedDistanceField.h"

#include "vtkNew.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size < 2)
  {
    return 0;
  }
  vtkNew<vtkFiberPolygonSet> polygons;
  const bool asText = data[0] & 1;
  if (asText)
  {
    polygons->ReadFromString(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  }
  else
  {
    // Doubles from the bytes; the first of each triplet is the polygon index.
    std::vector<double> triplets((size - 1) / sizeof(double));
    std::memcpy(triplets.data(), data + 1, triplets.size() * sizeof(double));
    triplets.resize(triplets.size() - triplets.size() % 3);
    for (std::size_t i = 0; i < triplets.size(); i += 3)
    {
      triplets[i] = std::abs(std::fmod(std::floor(triplets[i]), 6.0)); // small indices (or NaN)
    }
    polygons->SetFromTriplets(triplets.data(), static_cast<int>(triplets.size()));
    for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
    {
      polygons->SetClosed(p, (data[0] >> (1 + p % 7)) & 1);
    }
  }
  if (polygons->GetNumberOfPolygons() > 8)
  {
    return 0;
  }
  vtkNew<vtkFiberSignedDistanceField> field;
  field->SetPolygons(polygons);
  field->SetResolution(24);
  field->SetRange1(-2.0, 3.0);
  field->SetRange2(1e-3, 1e-3 + 1e-9);
  field->GlobalWarningDisplayOff();
  field->Update();
  const float maxD = static_cast<float>(field->GetMaximumDistance());
  const auto map =
    fibersurfaces::FiberRangeMap::FromDataRange(field->GetRange1(), field->GetRange2());
  for (int p = 0; p < field->GetNumberOfPlanes(); ++p)
  {
    const float* plane = field->GetPlane(p);
    const bool valid = field->GetPolygonValid(p);
    std::vector<fibersurfaces::Point2> verts;
    for (const auto& v : polygons->GetCleanVertices(p))
    {
      verts.push_back(map.Normalise(v));
    }
    for (int j = 0; j < 24; ++j)
    {
      for (int i = 0; i < 24; ++i)
      {
        const float d = plane[j * 24 + i];
        if (!(std::abs(d) <= maxD))
        {
          std::abort(); // NaN or out of the clamp
        }
        if (!valid)
        {
          if (d != maxD)
          {
            std::abort();
          }
          continue;
        }
        if (polygons->GetClosed(p) && std::abs(d) > 1e-3f)
        {
          const fibersurfaces::Point2 u = { (i + 0.5f) / 24, (j + 0.5f) / 24 };
          if ((d < 0) != fibersurfaces::IsInside(verts, u))
          {
            std::abort();
          }
        }
      }
    }
  }
  return 0;
}
