// SPDX-License-Identifier: BSD-3-Clause
#include "FiberInputVolume.h"

#include "FiberFieldArrays.h"
#include "FiberCLI.h"
#include "FiberDefaultPolygon.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkLogger.h"
#include "vtkMatrix3x3.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <sstream>

namespace fiberinput
{
namespace
{
/// The representation's default polygon colours (vtkFiberSurfaceRepresentation.cxx), the
/// first being the colour of its default box.
const double DefaultColors[4][4] = { { 0.25, 0.55, 0.90, 1.0 }, { 0.90, 0.45, 0.20, 1.0 },
  { 0.35, 0.75, 0.35, 1.0 }, { 0.80, 0.30, 0.70, 1.0 } };

/// VTK's message text "ERROR: In file, line N\nvtkClass (0x...): message\n\n" to "message".
std::string MessageOnly(std::string text)
{
  const std::size_t colon = text.find("): ");
  if (colon != std::string::npos)
  {
    text = text.substr(colon + 3);
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '.'))
  {
    text.pop_back();
  }
  return text;
}

/// While it exists, VTK's errors and warnings (of the reader and of what it uses inside: the
/// XML parser, the executive) are collected instead of printed, so that a bad file gets one
/// message naming it rather than a trace of library lines.
class MessageCapture
{
public:
  MessageCapture()
  {
    this->Previous = vtkOutputWindow::GetInstance();
    this->Cutoff = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkOutputWindow::SetInstance(this->Sink);
  }
  ~MessageCapture()
  {
    vtkOutputWindow::SetInstance(this->Previous);
    vtkLogger::SetStderrVerbosity(this->Cutoff);
  }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  /// The errors seen so far, joined with "; ".
  const std::string& Errors() const { return this->Sink->Errors; }

private:
  class CollectingWindow : public vtkOutputWindow
  {
  public:
    static CollectingWindow* New() { return new CollectingWindow; }
    void DisplayErrorText(const char* text) override { Add(this->Errors, text); }
    void DisplayWarningText(const char* text) override { Add(this->Warnings, text); }
    void DisplayGenericWarningText(const char* text) override { Add(this->Warnings, text); }
    void DisplayText(const char*) override {}
    void DisplayDebugText(const char*) override {}
    static void Add(std::string& list, const char* text)
    {
      const std::string message = MessageOnly(text ? text : "");
      // The executive's "returned failure for request" repeats what the reader said.
      if (!message.empty() && message.find("returned failure for request") == std::string::npos &&
        list.find(message) == std::string::npos)
      {
        list += (list.empty() ? "" : "; ") + message;
      }
    }
    std::string Errors, Warnings;
  };
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkNew<CollectingWindow> Sink;
  vtkLogger::Verbosity Cutoff;
};

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// Runs `reader` (its messages collected by `capture`); its output as image data, or null
/// with `error` set.
vtkSmartPointer<vtkImageData> Run(vtkAlgorithm* reader, const MessageCapture& capture,
  const std::string& path, const char* format, std::string* error)
{
  const int updated = reader->GetExecutive()->Update();
  vtkDataObject* output = reader->GetOutputDataObject(0);
  vtkImageData* image = vtkImageData::SafeDownCast(output);
  const std::string messages = capture.Errors();
  if (!updated || !messages.empty() || !output)
  {
    *error = "cannot read '" + path + "' as " + format +
      (messages.empty() ? std::string() : ": " + messages);
    return nullptr;
  }
  if (!image)
  {
    *error = "'" + path + "' holds a " + output->GetClassName() +
      ", not image data (fiber surfaces need two point fields on a regular grid, vtkImageData)";
    return nullptr;
  }
  if (image->GetNumberOfPoints() == 0)
  {
    *error = "'" + path + "' holds an image without points";
    return nullptr;
  }
  return image;
}

/// Run for one of VTK's image readers, after it recognised the file as its `format`.
vtkSmartPointer<vtkImageData> RunImageReader(vtkImageReader2* reader, const MessageCapture& capture,
  const std::string& path, const char* format, std::string* error)
{
  if (!reader->CanReadFile(path.c_str()))
  {
    *error = "'" + path + "' is not a " + format + " file";
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  return Run(reader, capture, path, format, error);
}

/// Numeric single-component point arrays of `image`, in order (the candidates of
/// fibersurfaces::ChooseFiberArrays, as the representation lists them).
std::vector<std::string> FieldArrays(vtkImageData* image)
{
  std::vector<std::string> names;
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = pd->GetArray(i);
    if (array && array->GetName() && *array->GetName() && array->GetNumberOfComponents() == 1)
    {
      names.emplace_back(array->GetName());
    }
  }
  return names;
}

std::string ArrayList(vtkImageData* image)
{
  std::string list;
  vtkPointData* pd = image->GetPointData();
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(i);
    const char* name = array->GetName();
    list += std::string(list.empty() ? "" : ", ") + "'" + (name ? name : "") + "'";
    if (array->GetNumberOfComponents() != 1)
    {
      list += " (" + std::to_string(array->GetNumberOfComponents()) + " components)";
    }
    else if (!vtkDataArray::SafeDownCast(array))
    {
      list += " (not numeric)";
    }
  }
  return list.empty() ? "none" : list;
}

/// Is `name` a usable field of `image`? Else a message naming `path` and what is there.
bool CheckFieldArray(vtkImageData* image, const std::string& path, const std::string& name,
  int field, std::string* error)
{
  const std::string which =
    "field " + std::to_string(field + 1) + " ('" + name + "' in '" + path + "')";
  vtkAbstractArray* array = image->GetPointData()->GetAbstractArray(name.c_str());
  if (!array)
  {
    if (image->GetCellData()->GetAbstractArray(name.c_str()))
    {
      *error = which + ": '" + name +
        "' is a cell array; fiber surfaces need point arrays (convert it with ParaView's Cell "
        "Data to Point Data, or vtkCellDataToPointData)";
    }
    else
    {
      *error =
        which + ": there is no point array '" + name + "'; its point arrays: " + ArrayList(image);
    }
    return false;
  }
  if (!vtkDataArray::SafeDownCast(array))
  {
    *error = which + ": the point array is not numeric (" + array->GetClassName() + ")";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    *error = which + ": the point array has " + std::to_string(array->GetNumberOfComponents()) +
      " components; fiber surfaces need single-component fields";
    return false;
  }
  if (array->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    *error = which + ": the point array holds " + std::to_string(array->GetNumberOfTuples()) +
      " values but the image has " + std::to_string(image->GetNumberOfPoints()) +
      " points; the file is inconsistent";
    return false;
  }
  return true;
}

std::string Vector(const double* v, int n)
{
  std::ostringstream text;
  text << "(";
  for (int i = 0; i < n; ++i)
  {
    text << (i ? ", " : "") << v[i];
  }
  text << ")";
  return text.str();
}

std::string FileName(const std::string& path)
{
  return vtksys::SystemTools::GetFilenameName(path);
}

/// Reads one number of a polygon vertex; false when `text` is not exactly a finite number.
bool ReadNumber(std::string text, double* value)
{
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  text.erase(text.begin(), std::find_if(text.begin(), text.end(), notSpace));
  text.erase(std::find_if(text.rbegin(), text.rend(), notSpace).base(), text.end());
  const double big = std::numeric_limits<double>::max();
  return fibersurfaces::cli::ReadNumber(text, -big, big, value);
}
} // namespace

const char* SupportedFormats()
{
  return ".vti, .pvti (VTK XML image data), .vtk (legacy VTK structured points), .mha, .mhd "
         "(MetaImage), .nrrd, .nhdr (NRRD)";
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path, std::string* error)
{
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    *error = "'" + path + "' is a folder, not a file";
    return nullptr;
  }
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    *error = "there is no file '" + path + "'";
    return nullptr;
  }
  const std::string extension = Lower(vtksys::SystemTools::GetFilenameLastExtension(path));
  MessageCapture capture;
  if (extension == ".vti" || extension == ".pvti" || extension == ".vtp" || extension == ".vtu" ||
    extension == ".vts" || extension == ".vtr" || extension == ".vtm" || extension == ".vthb")
  {
    // The generic reader reads every XML type, so a poly data file gets a message that says
    // what it holds rather than a parse error.
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    bool parallel = false;
    if (reader->ReadOutputType(path.c_str(), parallel) < 0)
    {
      *error = "'" + path + "' is not a VTK XML data file";
      return nullptr;
    }
    reader->SetFileName(path.c_str());
    return Run(reader, capture, path, "VTK XML data", error);
  }
  if (extension == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    return Run(reader, capture, path, "a legacy VTK file", error);
  }
  if (extension == ".mha" || extension == ".mhd")
  {
    vtkNew<vtkMetaImageReader> reader;
    return RunImageReader(reader, capture, path, "MetaImage", error);
  }
  if (extension == ".nrrd" || extension == ".nhdr")
  {
    vtkNew<vtkNrrdReader> reader;
    return RunImageReader(reader, capture, path, "NRRD", error);
  }
  *error = "'" + path + "': unknown file type '" + extension +
    "'; readable image formats: " + SupportedFormats();
  return nullptr;
}

bool SameGrid(vtkImageData* a, vtkImageData* b, std::string* difference)
{
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  if (!std::equal(ea, ea + 6, eb))
  {
    int da[3], db[3];
    a->GetDimensions(da);
    b->GetDimensions(db);
    std::ostringstream text;
    if (!std::equal(da, da + 3, db))
    {
      text << "dimensions " << da[0] << " x " << da[1] << " x " << da[2] << " and " << db[0]
           << " x " << db[1] << " x " << db[2];
    }
    else
    {
      text << "extents " << ea[0] << ".." << ea[1] << ", " << ea[2] << ".." << ea[3] << ", "
           << ea[4] << ".." << ea[5] << " and " << eb[0] << ".." << eb[1] << ", " << eb[2] << ".."
           << eb[3] << ", " << eb[4] << ".." << eb[5];
    }
    *difference = text.str();
    return false;
  }
  const double* sa = a->GetSpacing();
  const double* sb = b->GetSpacing();
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::abs(sa[i] - sb[i]) <= 1e-5 * std::max(std::abs(sa[i]), std::abs(sb[i]))))
    {
      *difference = "spacings " + Vector(sa, 3) + " and " + Vector(sb, 3);
      return false;
    }
  }
  const double* oa = a->GetOrigin();
  const double* ob = b->GetOrigin();
  for (int i = 0; i < 3; ++i)
  {
    if (!(std::abs(oa[i] - ob[i]) <= 1e-4 * std::abs(sa[i])))
    {
      *difference = "origins " + Vector(oa, 3) + " and " + Vector(ob, 3);
      return false;
    }
  }
  const double* ma = a->GetDirectionMatrix()->GetData();
  const double* mb = b->GetDirectionMatrix()->GetData();
  for (int i = 0; i < 9; ++i)
  {
    if (!(std::abs(ma[i] - mb[i]) <= 1e-5))
    {
      *difference = "direction matrices " + Vector(ma, 9) + " and " + Vector(mb, 9) +
        " (legacy .vtk, MetaImage and NRRD files are read without a direction)";
      return false;
    }
  }
  return true;
}

bool MakeFieldPair(const std::vector<vtkSmartPointer<vtkImageData>>& images,
  const std::vector<std::string>& paths, const std::string requested[2], FieldPair* pair,
  std::string* error, std::string* warning)
{
  warning->clear();
  if (images.empty() || images.size() > 2 || paths.size() != images.size())
  {
    *error = "give one or two input files";
    return false;
  }
  const bool twoFiles = images.size() == 2;
  vtkImageData* source[2] = { images[0], images[twoFiles ? 1 : 0] };
  const std::string path[2] = { paths[0], paths[twoFiles ? 1 : 0] };
  std::string names[2] = { requested[0], requested[1] };

  if (twoFiles)
  {
    std::string difference;
    if (!SameGrid(source[0], source[1], &difference))
    {
      *error = "'" + path[0] + "' and '" + path[1] + "' are on different grids (" + difference +
        "); two inputs must be two fields on the same points, such as two time steps of one "
        "simulation";
      return false;
    }
    // Each file gives one field: its f1 (first file) or f2 (second file) if it has one, else
    // its first single-component point array.
    const char* preferred[2] = { "f1", "f2" };
    for (int c = 0; c < 2; ++c)
    {
      if (!names[c].empty())
      {
        continue;
      }
      const std::vector<std::string> candidates = FieldArrays(source[c]);
      std::string chosen[2];
      if (std::find(candidates.begin(), candidates.end(), preferred[c]) != candidates.end())
      {
        chosen[0] = preferred[c];
      }
      fibersurfaces::ChooseFiberArrays(candidates, chosen);
      names[c] = chosen[0];
    }
  }
  else
  {
    // ParaView's array properties default to f1 and f2 when the data has them; the rule
    // then fills in the rest.
    const std::vector<std::string> candidates = FieldArrays(source[0]);
    const char* preferred[2] = { "f1", "f2" };
    for (int c = 0; c < 2; ++c)
    {
      if (requested[0].empty() && requested[1].empty() &&
        std::find(candidates.begin(), candidates.end(), preferred[c]) != candidates.end())
      {
        names[c] = preferred[c];
      }
    }
    if (requested[0].empty() || requested[1].empty())
    {
      fibersurfaces::ChooseFiberArrays(candidates, names);
      // One field only: the representation then draws it against itself (ParaView's array
      // domain hands both properties that name); do the same, with the warning below.
      if (names[1].empty())
      {
        names[1] = names[0];
      }
    }
  }
  for (int c = 0; c < 2; ++c)
  {
    if (names[c].empty())
    {
      *error = "'" + path[c] + "' has no single-component numeric point array for field " +
        std::to_string(c + 1) + "; its point arrays: " + ArrayList(source[c]);
      if (source[c]->GetCellData()->GetNumberOfArrays() > 0)
      {
        *error += " (it has cell arrays; fiber surfaces need point arrays: convert them with "
                  "ParaView's Cell Data to Point Data, or vtkCellDataToPointData)";
      }
      return false;
    }
    if (!CheckFieldArray(source[c], path[c], names[c], c, error))
    {
      return false;
    }
  }

  if (!twoFiles)
  {
    pair->Image = source[0];
    for (int c = 0; c < 2; ++c)
    {
      pair->ArrayNames[c] = names[c];
      pair->Labels[c] = names[c];
    }
    if (names[0] == names[1])
    {
      *warning = "both fields are '" + names[0] + "' (" +
        (requested[0].empty() || requested[1].empty()
            ? "'" + path[0] + "' has no other single-component point array"
            : std::string("as asked")) +
        "): the fiber surfaces of a field against itself are its isosurfaces. Give a second "
        "file or --arrays NAME1,NAME2 to pair two fields.";
    }
    return true;
  }

  // Two files: one image with both arrays (shallow copies), renamed when the names clash
  // (two time steps usually share the array name).
  std::string unique[2] = { names[0], names[1] };
  std::string labels[2] = { names[0], names[1] };
  if (names[0] == names[1])
  {
    for (int c = 0; c < 2; ++c)
    {
      labels[c] = names[c] + " (" + FileName(path[c]) + ")";
    }
    if (labels[0] == labels[1])
    {
      labels[0] += " [1]";
      labels[1] += " [2]";
    }
    unique[0] = labels[0];
    unique[1] = labels[1];
  }
  auto combined = vtkSmartPointer<vtkImageData>::New();
  combined->CopyStructure(source[0]);
  for (int c = 0; c < 2; ++c)
  {
    vtkDataArray* original = source[c]->GetPointData()->GetArray(names[c].c_str());
    auto copy = vtkSmartPointer<vtkDataArray>::Take(original->NewInstance());
    copy->ShallowCopy(original);
    copy->SetName(unique[c].c_str());
    combined->GetPointData()->AddArray(copy);
    pair->ArrayNames[c] = unique[c];
    pair->Labels[c] = labels[c];
  }
  pair->Image = combined;
  return true;
}

bool ParsePolygon(
  const std::string& text, std::vector<fibersurfaces::Point2>* vertices, std::string* error)
{
  vertices->clear();
  if (text.find_first_not_of(" \t") == std::string::npos)
  {
    *error = "the polygon is empty; write it \"x,y;x,y;x,y\" in data units";
    return false;
  }
  std::vector<std::string> pieces = fibersurfaces::cli::Split(text, ';');
  // A trailing ';' is harmless.
  if (pieces.size() > 1 && pieces.back().find_first_not_of(" \t") == std::string::npos)
  {
    pieces.pop_back();
  }
  for (std::size_t v = 0; v < pieces.size(); ++v)
  {
    const std::vector<std::string> xy = fibersurfaces::cli::Split(pieces[v], ',');
    fibersurfaces::Point2 point;
    if (xy.size() != 2 || !ReadNumber(xy[0], &point[0]) || !ReadNumber(xy[1], &point[1]))
    {
      *error = "vertex " + std::to_string(v + 1) + " '" + pieces[v] +
        "' is not 'value1,value2' with two finite numbers (the polygon is written "
        "\"x,y;x,y;x,y\")";
      return false;
    }
    vertices->push_back(point);
  }
  if (vertices->size() < 3)
  {
    *error = "a polygon needs at least 3 vertices \"x,y;x,y;x,y\", this has " +
      std::to_string(vertices->size());
    return false;
  }
  return true;
}

std::string FormatPolygon(const std::vector<fibersurfaces::Point2>& vertices)
{
  std::string text;
  for (std::size_t v = 0; v < vertices.size(); ++v)
  {
    for (int c = 0; c < 2; ++c)
    {
      char buffer[64];
      // The shortest text that reads back as the same double.
      const auto end = std::to_chars(buffer, buffer + sizeof(buffer), vertices[v][c]).ptr;
      text += (c ? "," : (v ? ";" : "")) + std::string(buffer, end);
    }
  }
  return text;
}

std::vector<fibersurfaces::Point2> DefaultPolygon(const FieldPair& pair)
{
  // The representation's rule and passes (FiberDefaultPolygon.h, FiberFieldArrays.h): the
  // finite ranges, then one threaded pass for the joint counts and the ranges' corners.
  vtkDataArray* a1 = pair.Image->GetPointData()->GetArray(pair.ArrayNames[0].c_str());
  vtkDataArray* a2 = pair.Image->GetPointData()->GetArray(pair.ArrayNames[1].c_str());
  fibersurfaces::FiberFieldRanges ranges;
  std::vector<double> counts(
    fibersurfaces::DefaultPolygonBins * fibersurfaces::DefaultPolygonBins, 0.0);
  fibersurfaces::RangeCornerCounts corners;
  if (a1 && a2)
  {
    ranges.Include(a1, a2);
  }
  if (ranges.HasValues())
  {
    int extent[6];
    pair.Image->GetExtent(extent);
    fibersurfaces::AddToJointCounts(a1, a2, extent, extent, ranges.Range[0], ranges.Range[1],
      fibersurfaces::DefaultPolygonBins, counts.data(), corners.Count);
  }
  const bool known = ranges.HasValues();
  const double unit[2] = { 0.0, 1.0 };
  const auto box = fibersurfaces::DensestRegionBox(known ? counts.data() : nullptr,
    known ? fibersurfaces::DefaultPolygonBins : 0, known ? fibersurfaces::DefaultPolygonBins : 0,
    known ? ranges.Range[0] : unit, known ? ranges.Range[1] : unit,
    fibersurfaces::DefaultPolygonHalfWidthBins, corners.Count);
  return std::vector<fibersurfaces::Point2>(box.begin(), box.end());
}

void DefaultColor(int index, double rgba[4])
{
  const double* color = DefaultColors[((index % 4) + 4) % 4];
  std::copy(color, color + 4, rgba);
}
}
