// SPDX-License-Identifier: BSD-3-Clause
// Sampled volumes that the window-less caster tests (Testing/Cxx) and the rendering tests
// (Testing/Rendering) both draw, so that the two backends are tested on the same data.
#ifndef FiberTestVolumes_h
#define FiberTestVolumes_h

#include "FiberTestFunctions.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>

namespace fibertest
{
/// An image on the test volumes' box [-1, 1]^3 with point arrays f1 = g1(x, y, z) and
/// f2 = g2(x, y, z), in double.
template <typename F1, typename F2>
vtkSmartPointer<vtkImageData> SampledBox(int dims, F1 g1, F2 g2)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims, dims, dims);
  const double h = 2.0 / (dims - 1);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> a1, a2;
  a1->SetName("f1");
  a2->SetName("f2");
  for (int k = 0; k < dims; ++k)
  {
    for (int j = 0; j < dims; ++j)
    {
      for (int i = 0; i < dims; ++i)
      {
        const double x = -1 + i * h, y = -1 + j * h, z = -1 + k * h;
        a1->InsertNextValue(g1(x, y, z));
        a2->InsertNextValue(g2(x, y, z));
      }
    }
  }
  image->GetPointData()->AddArray(a1);
  image->GetPointData()->AddArray(a2);
  return image;
}

/// Molecular Orbital sampled on an arbitrary grid: origin (1, 2, 3), anisotropic spacing
/// (0.05, 0.04, 0.065) and a direction matrix rotating the index axes 30 degrees about z. The
/// fields are the preset at the point's position in [-1, 1]^3 index-normalised coordinates, so
/// the same shapes appear, sheared and rotated in world space.
inline vtkSmartPointer<vtkImageData> OrientedMolecularOrbital(const int dims[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetOrigin(1.0, 2.0, 3.0);
  image->SetSpacing(0.05, 0.04, 0.065);
  const double pi = 3.14159265358979323846;
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  image->SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
  vtkNew<vtkDoubleArray> f1, f2;
  f1->SetName("f1");
  f2->SetName("f2");
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double p[3] = { -1.0 + 2.0 * i / (dims[0] - 1), -1.0 + 2.0 * j / (dims[1] - 1),
          -1.0 + 2.0 * k / (dims[2] - 1) };
        double f[2];
        fibersurfaces::EvaluateTestPreset(fibersurfaces::TestPreset::MolecularOrbital, p, f);
        f1->InsertNextValue(f[0]);
        f2->InsertNextValue(f[1]);
      }
    }
  }
  image->GetPointData()->AddArray(f1);
  image->GetPointData()->AddArray(f2);
  return image;
}
}

#endif
