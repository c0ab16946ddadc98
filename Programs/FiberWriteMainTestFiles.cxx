// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberWriteMainTestFiles FOLDER: writes the input files of the main program's tests
 * (Programs/CMakeLists.txt) into FOLDER, all from one Molecular Orbital test volume of
 * 33^3 points on [-1, 1]^3 (spacing 1/16 and origin -1 are exact in decimal text, so every
 * format stores the same grid):
 *
 *   volume.vti                 f1, f2 (VTK XML)
 *   volume.vtk                 f1, f2 (legacy structured points, binary)
 *   f1.mha, f2.mhd + f2.raw    one field each (MetaImage; both arrays read as "MetaImage")
 *   f1.nrrd, f2.nhdr + f2.nraw one field each (NRRD attached / detached; both "ImageFile")
 *   pairA.vti, pairB.vti       arrays f1 and f2 in both, but only pairA's f1 and pairB's f2
 *                              are the volume's; the others are decoys (0.5 f + 0.3 of the
 *                              other field), so any other pairing draws another image
 *   grid-dims.vti, grid-spacing.vti, grid-origin.vti, grid-direction.vti
 *                              f1, f2 on a grid that differs from volume.vti in one way
 *   cells.vti                  f1, f2 as cell arrays only
 *   vectors.vti                f1 with 3 components, f2
 *   sphere.vtp, sphere.vtk     poly data (XML and legacy)
 *   garbage.vti, garbage.vtk, garbage.mha, garbage.nrrd   text that is no such file
 *   truncated.vti              the first half of volume.vti
 */
#include "vtkFiberTestVolume.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageWriter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStructuredPointsWriter.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
std::string Folder;

std::string Path(const std::string& name)
{
  return Folder + "/" + name;
}

bool WriteXML(vtkImageData* image, const std::string& name)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(Path(name).c_str());
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

/// An image with the structure of `grid` and the given point arrays (shallow, renamed).
vtkSmartPointer<vtkImageData> WithArrays(
  vtkImageData* grid, vtkDataArray* a1, const char* n1, vtkDataArray* a2, const char* n2)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(grid);
  vtkDataArray* arrays[2] = { a1, a2 };
  const char* names[2] = { n1, n2 };
  for (int c = 0; c < 2; ++c)
  {
    auto copy = vtkSmartPointer<vtkDataArray>::Take(arrays[c]->NewInstance());
    copy->DeepCopy(arrays[c]);
    copy->SetName(names[c]);
    image->GetPointData()->AddArray(copy);
  }
  return image;
}

/// One float field as NRRD: attached (header and data in `name`) or detached (`name` is the
/// header, `dataName` the raw data).
bool WriteNrrd(vtkImageData* image, vtkDataArray* field, const std::string& name,
  const std::string& dataName = std::string())
{
  int dims[3];
  image->GetDimensions(dims);
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  std::ofstream header(Path(name), std::ios::binary);
  header << "NRRD0004\n# FiberSurfaces main program test file\ntype: float\ndimension: 3\n"
         << "space: right-anterior-superior\nsizes: " << dims[0] << " " << dims[1] << " " << dims[2]
         << "\nspace directions: (" << s[0] << ",0,0) (0," << s[1] << ",0) (0,0," << s[2] << ")\n"
         << "space origin: (" << o[0] << "," << o[1] << "," << o[2] << ")\n"
         << "endian: little\nencoding: raw\n";
  std::ofstream detached;
  if (!dataName.empty())
  {
    header << "data file: " << dataName << "\n";
    detached.open(Path(dataName), std::ios::binary);
  }
  header << "\n";
  std::ostream& data = dataName.empty() ? static_cast<std::ostream&>(header) : detached;
  for (vtkIdType i = 0; i < field->GetNumberOfTuples(); ++i)
  {
    const float value = static_cast<float>(field->GetTuple1(i));
    data.write(reinterpret_cast<const char*>(&value), sizeof(value));
  }
  return static_cast<bool>(data) && static_cast<bool>(header);
}

bool WriteText(const std::string& name, const std::string& text)
{
  std::ofstream out(Path(name), std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "Usage: " << argv[0] << " FOLDER\n";
    return 2;
  }
  Folder = argv[1];
  if (!vtksys::SystemTools::MakeDirectory(Folder))
  {
    std::cerr << "Error: cannot make the folder '" << Folder << "'.\n";
    return 1;
  }

  vtkNew<vtkFiberTestVolume> source;
  source->SetPresetByName("Molecular Orbital");
  source->SetDimensions(33, 33, 33);
  source->Update();
  vtkImageData* volume = source->GetOutput();
  vtkDataArray* f1 = volume->GetPointData()->GetArray("f1");
  vtkDataArray* f2 = volume->GetPointData()->GetArray("f2");
  const double* spacing = volume->GetSpacing();
  if (!f1 || !f2 || spacing[0] != 0.0625 || volume->GetOrigin()[0] != -1.0)
  {
    std::cerr << "Error: the test volume is not the 33^3 grid on [-1, 1]^3 this program expects.\n";
    return 1;
  }
  bool ok = WriteXML(volume, "volume.vti");

  {
    vtkNew<vtkStructuredPointsWriter> writer;
    writer->SetInputData(volume);
    writer->SetFileName(Path("volume.vtk").c_str());
    writer->SetFileTypeToBinary();
    ok = ok && writer->Write() == 1;
  }

  // MetaImage holds one array per file.
  for (int c = 0; c < 2; ++c)
  {
    vtkNew<vtkImageData> one;
    one->CopyStructure(volume);
    one->GetPointData()->SetScalars(c == 0 ? f1 : f2);
    vtkNew<vtkMetaImageWriter> writer;
    writer->SetInputData(one);
    writer->SetCompression(false);
    if (c == 0)
    {
      writer->SetFileName(Path("f1.mha").c_str());
    }
    else
    {
      writer->SetFileName(Path("f2.mhd").c_str());
      writer->SetRAWFileName(Path("f2.raw").c_str());
    }
    writer->Write();
    ok = ok && writer->GetErrorCode() == 0;
  }

  ok = ok && WriteNrrd(volume, f1, "f1.nrrd") && WriteNrrd(volume, f2, "f2.nhdr", "f2.nraw");

  {
    // Decoys: the other field, scaled and shifted, under the name the other file provides.
    vtkSmartPointer<vtkDataArray> decoy[2];
    for (int c = 0; c < 2; ++c)
    {
      vtkDataArray* field = c == 0 ? f2 : f1;
      decoy[c] = vtkSmartPointer<vtkDataArray>::Take(field->NewInstance());
      decoy[c]->DeepCopy(field);
      for (vtkIdType i = 0; i < field->GetNumberOfTuples(); ++i)
      {
        decoy[c]->SetTuple1(i, 0.5 * field->GetTuple1(i) + 0.3);
      }
    }
    ok = ok && WriteXML(WithArrays(volume, f1, "f1", decoy[0], "f2"), "pairA.vti") &&
      WriteXML(WithArrays(volume, decoy[1], "f1", f2, "f2"), "pairB.vti");
  }

  {
    vtkNew<vtkFiberTestVolume> small;
    small->SetPresetByName("Molecular Orbital");
    small->SetDimensions(17, 17, 17);
    small->Update();
    ok = ok && WriteXML(small->GetOutput(), "grid-dims.vti");
  }
  {
    auto image = WithArrays(volume, f1, "f1", f2, "f2");
    image->SetSpacing(spacing[0], spacing[1], 1.5 * spacing[2]);
    ok = ok && WriteXML(image, "grid-spacing.vti");
    image->SetSpacing(spacing);
    image->SetOrigin(-1.0 + 0.5 * spacing[0], -1.0, -1.0);
    ok = ok && WriteXML(image, "grid-origin.vti");
    image->SetOrigin(volume->GetOrigin());
    const double c = std::cos(0.5), s = std::sin(0.5);
    image->SetDirectionMatrix(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    ok = ok && WriteXML(image, "grid-direction.vti");
  }
  {
    vtkNew<vtkImageData> cells;
    cells->CopyStructure(volume);
    for (const char* name : { "f1", "f2" })
    {
      vtkNew<vtkFloatArray> values;
      values->SetName(name);
      values->SetNumberOfTuples(cells->GetNumberOfCells());
      values->Fill(0.5);
      cells->GetCellData()->AddArray(values);
    }
    ok = ok && WriteXML(cells, "cells.vti");
  }
  {
    vtkNew<vtkImageData> image;
    image->CopyStructure(volume);
    vtkNew<vtkFloatArray> vectors;
    vectors->SetName("f1");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(image->GetNumberOfPoints());
    vectors->Fill(1.0);
    image->GetPointData()->AddArray(vectors);
    image->GetPointData()->AddArray(f2);
    ok = ok && WriteXML(image, "vectors.vti");
  }
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    vtkNew<vtkXMLPolyDataWriter> xml;
    xml->SetInputConnection(sphere->GetOutputPort());
    xml->SetFileName(Path("sphere.vtp").c_str());
    ok = ok && xml->Write() == 1;
    vtkNew<vtkPolyDataWriter> legacy;
    legacy->SetInputConnection(sphere->GetOutputPort());
    legacy->SetFileName(Path("sphere.vtk").c_str());
    ok = ok && legacy->Write() == 1;
  }
  const std::string garbage = "this is not an image volume\n\x01\x02\x03 nor a header\n";
  ok = ok && WriteText("garbage.vti", garbage) && WriteText("garbage.vtk", garbage) &&
    WriteText("garbage.mha", garbage) && WriteText("garbage.nrrd", garbage);
  {
    std::ifstream in(Path("volume.vti"), std::ios::binary);
    const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ok = ok && WriteText("truncated.vti", whole.substr(0, whole.size() / 2));
  }
  if (!ok)
  {
    std::cerr << "Error: could not write the test files into '" << Folder << "'.\n";
    return 1;
  }
  std::cout << "Wrote the main program's test files into " << Folder << "\n";
  return 0;
}
