// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberSurfacesRender: the main program.
 *
 * Renders the fiber surfaces of two scalar fields offscreen into a PNG, ray cast by
 * vtkFiberSurfaceVolumeMapper, or with --histogram their joint histogram with the control
 * polygons drawn over it (vtkFiberHistogramChart, the polygon editor's chart, without
 * interaction). The fields come from
 *   - the user's files: --input A [--input B] (FiberInputVolume.h: VTK's image readers, two
 *     files paired on one grid, the arrays chosen as the Fiber Surface representation does),
 *   - or an analytic test volume (--preset, vtkFiberTestVolume; the default).
 * The polygons come from --polygons FILE.fsp (vtkFiberPolygonSet's text form, as Data/*.fsp)
 * or --polygon "x,y;x,y;..." (repeatable), else the preset's own, else for files the
 * representation's default box, which is printed so that it can be edited and passed back.
 *
 * With --compare BASELINE the written PNG is compared against BASELINE with vtkTesting (the
 * image comparison of VTK's regression tests); the exit status is 1 when the difference
 * exceeds --threshold, or more pixels than --changed-pixels changed. Exit status 2: a bad
 * command line or bad input (with a message).
 */

#include "FiberThreads.h"
#include "FiberCLI.h"
#include "FiberInputVolume.h"
#include "FiberTestFunctions.h"
#include "vtkFiberHistogramChart.h"
#include "vtkFiberJointHistogram.h"
#include "FiberFieldArrays.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceExtract.h"
#include "vtkFieldData.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkFiberTestVolume.h"

#include "vtkCamera.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#ifdef FIBERSURFACES_RENDER_HAVE_X11
#include <X11/Xlib.h> // last: it defines macros such as None and Status
#endif

namespace
{
/// Milliseconds as std::ostream writes a double (6 significant digits), for a message part.
std::string FormatMilliseconds(double milliseconds)
{
  std::ostringstream text;
  text << milliseconds;
  return text.str();
}

enum class Mode
{
  Surface,  // the fiber surfaces, ray cast by vtkFiberSurfaceVolumeMapper
  Histogram // the joint histogram with the control polygons drawn over it
};

struct Options
{
  Mode RenderMode = Mode::Surface;
  std::vector<std::string> Inputs;
  std::string Arrays[2]; // empty: chosen as the representation does
  std::string PolygonFile;
  std::vector<std::vector<fibersurfaces::Point2>> Polygons; // --polygon, in order
  double SegmentSize = 0.25;                                // voxels
  bool Guaranteed = false;
  bool InterpolateBetweenHits = false;
  std::string Backend = "auto"; // the mapper's backend: auto, gpu or cpu
  fibersurfaces::TestPreset Preset = fibersurfaces::TestPreset::MolecularOrbital;
  int Dimensions = 64;
  int Bins = 256;
  int Width = 800;
  int Height = 700;
  std::string Output = "fibersurface.png";
  std::string Baseline;             // --compare: empty means no comparison
  double Threshold = 10.0;          // vtkTesting's ImageError; see Programs/CMakeLists.txt
  double MaxChangedPercent = 100.0; // --changed-pixels: share of pixels allowed to change
  // --camera-position, --camera-focal-point, --camera-view-up (3 values each when given), and
  // turns and a zoom about the framing.
  std::vector<double> CameraPosition, CameraFocalPoint, CameraViewUp;
  double Azimuth = 0.0, Elevation = 0.0, Zoom = 1.0;
  std::string Extract; // --extract FILE.vtp: the meshes too (vtkFiberSurfaceExtract)
};

constexpr int MinSize = 64, MaxSize = 8192;
/// A pixel counts as changed (--changed-pixels) when a channel differs by more than this.
constexpr int ChangedPixelLevels = 8;

std::string PresetList()
{
  std::string list;
  for (int i = 0; i < fibersurfaces::NumberOfTestPresets; ++i)
  {
    list += std::string(i ? ", " : "") + '"' +
      fibersurfaces::TestPresetName(static_cast<fibersurfaces::TestPreset>(i)) + '"';
  }
  return list;
}

/// One side of --size: a whole number of pixels in MinSize..MaxSize.
bool ReadPixels(const std::string& text, int* value)
{
  int pixels = 0;
  const char* end = text.data() + text.size();
  const auto read = std::from_chars(text.data(), end, pixels);
  if (read.ec != std::errc() || read.ptr != end || pixels < MinSize || pixels > MaxSize)
  {
    return false;
  }
  *value = pixels;
  return true;
}

/// True to go on; else the program exits with *exitCode (0 after --help, 2 after a message).
bool ParseArguments(int argc, char* argv[], Options* options, int* exitCode)
{
  namespace cli = fibersurfaces::cli;
  bool histogram = false;
  std::string presetName;
  CLI::App app(
    "Renders the fiber surfaces of two scalar fields, ray cast by vtkFiberSurfaceVolumeMapper, "
    "into a PNG and prints the frame times; with --histogram, their joint histogram with the "
    "control polygons instead. The fields come from one or two image files (--input), or from "
    "an analytic test volume (--preset, the default). Polygons are in data units of the two "
    "fields.",
    "FiberSurfacesRender");
  cli::Configure(app);
  // Each --input takes one file: CLI11 would otherwise read "--input a b" as two.
  app
    .add_option("--input", options->Inputs,
      std::string("an image volume: ") + fiberinput::SupportedFormats() +
        ". Give two files for field 1 from the first and field 2 from the second, e.g. two "
        "time steps on one grid")
    ->type_name("FILE")
    ->allow_extra_args(false)
    ->group("Input files");
  std::string arrays;
  app
    .add_option("--arrays", arrays,
      "the two point arrays (with two inputs, NAME1 from the first and NAME2 from the second). "
      "Default: f1 and f2, else the first single-component point arrays")
    ->type_name("NAME1,NAME2")
    ->check(
      [options](const std::string& text) {
        const auto names = cli::Split(text, ',');
        if (names.size() != 2 || names[0].empty() || names[1].empty())
        {
          return "expected two array names NAME1,NAME2, got '" + text + "'";
        }
        options->Arrays[0] = names[0];
        options->Arrays[1] = names[1];
        return std::string();
      },
      "")
    ->group("Input files");
  app
    .add_option("--preset", presetName,
      "analytic test volume, with its own polygons (default \"Molecular Orbital\"; case, spaces "
      "and dashes are ignored): " +
        PresetList())
    ->type_name("NAME")
    ->group("Test volume (without --input)");
  app.add_option("--dims", options->Dimensions, "grid points per axis of the test volume")
    ->type_name("N")
    ->check(cli::WholeNumbers(2, 1024))
    ->group("Test volume (without --input)");
  app
    .add_option("--polygons", options->PolygonFile,
      "polygons in vtkFiberPolygonSet's text form, as the presets in Data/*.fsp. Default: the "
      "preset's polygons, or for files a box around the densest region of the joint histogram, "
      "which is printed")
    ->type_name("FILE.fsp")
    ->group("Control polygons");
  std::vector<std::string> polygonTexts;
  app
    .add_option(
      "--polygon", polygonTexts, "one closed polygon, vertices in data units (field 1, field 2)")
    ->type_name("\"x,y;x,y;...\"")
    ->allow_extra_args(false)
    ->check(
      [options](const std::string& text) {
        std::vector<fibersurfaces::Point2> vertices;
        std::string error;
        if (!fiberinput::ParsePolygon(text, &vertices, &error))
        {
          return error;
        }
        options->Polygons.push_back(vertices);
        return std::string();
      },
      "")
    ->group("Control polygons");
  app
    .add_flag("--histogram", histogram,
      "draw the joint histogram with the polygons instead of the surfaces")
    ->group("Rendering");
  app.add_option("--bins", options->Bins, "histogram bins per axis")
    ->type_name("N")
    ->check(cli::WholeNumbers(1, 4096))
    ->group("Rendering");
  app.add_option("--segment", options->SegmentSize, "march segment in voxels")
    ->type_name("S")
    ->check(cli::Numbers(1e-3, 64.0))
    ->group("Rendering");
  app
    .add_flag(
      "--guaranteed", options->Guaranteed, "guaranteed-hit marching (range-space sphere tracing)")
    ->group("Rendering");
  app
    .add_flag("--interpolate-between-hits", options->InterpolateBetweenHits,
      "CPU backend: trace every fourth pixel first and fill the pixels between traced ones that "
      "agree (one polygon, opaque, close, alike in colour) with their mean; faster where a "
      "surface fills a large image, not the exact frame")
    ->group("Rendering");
  app
    .add_option("--backend", options->Backend,
      "where the frame is ray cast: the GLSL (gpu), the C++ ray caster (cpu), or auto (the CPU "
      "on a software rasteriser such as llvmpipe)")
    ->type_name("NAME")
    ->check(cli::OneOf({ "auto", "gpu", "cpu" }))
    ->group("Rendering");
  std::string size;
  app
    .add_option("--size", size,
      "image size in pixels, each " + std::to_string(MinSize) + ".." + std::to_string(MaxSize) +
        " (default 800x700)")
    ->type_name("WxH")
    ->check(
      [options](const std::string& text) {
        const auto wh = cli::Split(text, text.find('x') != std::string::npos ? 'x' : 'X');
        if (wh.size() != 2 || !ReadPixels(wh[0], &options->Width) ||
          !ReadPixels(wh[1], &options->Height))
        {
          return "expected WxH with each in " + std::to_string(MinSize) + ".." +
            std::to_string(MaxSize) + ", got '" + text + "'";
        }
        return std::string();
      },
      "")
    ->group("Rendering");
  app.add_option("-o,--output", options->Output, "the PNG to write")
    ->type_name("FILE.png")
    ->group("Rendering");
  app
    .add_option("--extract", options->Extract,
      "also write the fiber surfaces as a mesh (VTK XML polydata: triangles with PolygonId, "
      "normals and the fields; SurfaceArea and EnclosedVolume per polygon as field data)")
    ->type_name("FILE.vtp")
    ->group("Rendering");
  const std::string camera =
    "Camera (default: from the front, right and above, framing the whole volume)";
  for (const auto& vector : { std::make_tuple("--camera-position",
                                "the camera position, world coordinates", &options->CameraPosition),
         std::make_tuple("--camera-focal-point",
           "the point looked at (default: the volume's centre)", &options->CameraFocalPoint),
         std::make_tuple(
           "--camera-view-up", "the up direction (default: +z)", &options->CameraViewUp) })
  {
    app.add_option(std::get<0>(vector), *std::get<2>(vector), std::get<1>(vector))
      ->type_name("X,Y,Z")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(cli::Numbers(-1e9, 1e9))
      ->group(camera);
  }
  app.add_option("--azimuth", options->Azimuth, "turn the camera about the view up by DEG degrees")
    ->type_name("DEG")
    ->check(cli::Numbers(-360.0, 360.0))
    ->group(camera);
  app.add_option("--elevation", options->Elevation, "then tilt it up by DEG degrees")
    ->type_name("DEG")
    ->check(cli::Numbers(-89.0, 89.0))
    ->group(camera);
  app.add_option("--zoom", options->Zoom, "then zoom by F (> 1: closer)")
    ->type_name("F")
    ->check(cli::Numbers(0.01, 100.0))
    ->group(camera);
  app
    .add_option("--compare", options->Baseline,
      "compare the written PNG with this baseline (vtkTesting); exit status 1 when the "
      "difference exceeds the threshold")
    ->type_name("BASELINE.png")
    ->group("Testing");
  app
    .add_option("--threshold", options->Threshold,
      "allowed vtkTesting image difference (its ImageError; 10 fails when a polygon vertex "
      "moves by 0.1 of the range)")
    ->type_name("T")
    ->check(cli::Numbers(0.0, std::numeric_limits<double>::max()))
    ->group("Testing");
  app
    .add_option("--changed-pixels", options->MaxChangedPercent,
      "also fail when more than P % of the pixels differ from the baseline by more than " +
        std::to_string(ChangedPixelLevels) +
        " levels in a channel, without vtkTesting's allowance for shifted and blurred pixels, "
        "which forgives a smoothly shaded surface that moves by a few pixels")
    ->type_name("P")
    ->check(cli::Numbers(0.0, 100.0))
    ->group("Testing");

  if (!cli::ParseOrReport(app, argc, argv, exitCode))
  {
    return false;
  }
  auto refuse = [&](const std::string& message) {
    std::cerr << "Error: " << message << ".\nRun FiberSurfacesRender --help for the options.\n";
    *exitCode = 2;
    return false;
  };
  options->RenderMode = histogram ? Mode::Histogram : Mode::Surface;
  for (const auto& given : { std::make_pair("--camera-position", &options->CameraPosition),
         std::make_pair("--camera-focal-point", &options->CameraFocalPoint),
         std::make_pair("--camera-view-up", &options->CameraViewUp) })
  {
    if (!given.second->empty() && given.second->size() != 3)
    {
      return refuse(std::string(given.first) + " takes three numbers X,Y,Z, got " +
        std::to_string(given.second->size()));
    }
  }
  if (options->CameraViewUp.size() == 3 &&
    std::hypot(options->CameraViewUp[0], options->CameraViewUp[1], options->CameraViewUp[2]) == 0.0)
  {
    return refuse("--camera-view-up must not be 0,0,0");
  }
  if (!presetName.empty() && !fibersurfaces::TestPresetFromName(presetName, &options->Preset))
  {
    return refuse("unknown preset '" + presetName + "'; known presets: " + PresetList());
  }
  if (options->Inputs.size() > 2)
  {
    return refuse("--input is given " + std::to_string(options->Inputs.size()) +
      " times; give one file (both fields) or two (one field each)");
  }
  if (!options->Inputs.empty() && (app.count("--preset") || app.count("--dims")))
  {
    return refuse("--preset and --dims make a test volume; they do not go with --input");
  }
  if (options->Inputs.empty() && app.count("--arrays"))
  {
    return refuse("--arrays names arrays of the --input files (the test volume has f1 and f2)");
  }
  if (app.count("--polygons") && app.count("--polygon"))
  {
    return refuse("give the polygons either as --polygons FILE or as --polygon, not both");
  }
  if ((app.count("--threshold") || app.count("--changed-pixels")) && !app.count("--compare"))
  {
    return refuse("--threshold and --changed-pixels go with --compare BASELINE.png");
  }
  return true;
}

/// Checks what can be checked before any work: the output folder and the baseline exist.
bool ValidateOptions(const Options& options)
{
  const std::string folder =
    vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(options.Output));
  if (!folder.empty() && !vtksys::SystemTools::FileIsDirectory(folder))
  {
    std::cerr << "Error: the folder of --output '" << options.Output << "' does not exist.\n";
    return false;
  }
  if (vtksys::SystemTools::FileIsDirectory(options.Output))
  {
    std::cerr << "Error: --output '" << options.Output << "' is a folder.\n";
    return false;
  }
  if (!options.Baseline.empty() && !vtksys::SystemTools::FileExists(options.Baseline, true))
  {
    // vtkTesting would silently create a missing baseline; refuse instead.
    std::cerr << "Error: baseline '" << options.Baseline << "' does not exist.\n";
    return false;
  }
  return true;
}

/// What both modes draw: two point arrays on an image, and the control polygons.
struct Scene
{
  vtkSmartPointer<vtkImageData> Image;
  std::string ArrayNames[2] = { "f1", "f2" }; // in Image
  std::string Labels[2] = { "f1", "f2" };     // for the axes
  std::string Name;                           // "Prism" or "isabel_30.vti + isabel_31.vti"
  std::string Size;                           // "32^3" or "125 x 125 x 25"
  vtkNew<vtkFiberPolygonSet> Polygons;
};

std::string ImageSize(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  return std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
    std::to_string(dims[2]);
}

/// The --polygons file, or the --polygon texts, into `polygons`; false with a message.
bool ReadGivenPolygons(const Options& options, vtkFiberPolygonSet* polygons)
{
  if (!options.PolygonFile.empty())
  {
    std::ifstream in(options.PolygonFile);
    std::stringstream text;
    text << in.rdbuf();
    if (!in)
    {
      std::cerr << "Error: cannot read the polygon file '" << options.PolygonFile << "'.\n";
      return false;
    }
    std::string error;
    if (!polygons->ReadFromString(text.str(), &error))
    {
      std::cerr << "Error: '" << options.PolygonFile << "': " << error << "\n";
      return false;
    }
    if (polygons->GetNumberOfPolygons() == 0)
    {
      std::cerr << "Error: '" << options.PolygonFile << "' holds no polygon.\n";
      return false;
    }
    int drawable = 0;
    for (int p = 0; p < polygons->GetNumberOfPolygons(); ++p)
    {
      std::string why;
      if (polygons->IsValid(p, &why))
      {
        ++drawable;
      }
      else
      {
        std::cerr << "Warning: polygon " << p + 1 << " of '" << options.PolygonFile
                  << "' is not drawn: " << why << "\n";
      }
    }
    if (drawable == 0)
    {
      std::cerr << "Error: no polygon of '" << options.PolygonFile << "' can be drawn.\n";
      return false;
    }
    return true;
  }
  for (std::size_t p = 0; p < options.Polygons.size(); ++p)
  {
    double rgba[4];
    fiberinput::DefaultColor(static_cast<int>(p), rgba);
    std::vector<double> xy;
    for (const auto& v : options.Polygons[p])
    {
      xy.insert(xy.end(), { v[0], v[1] });
    }
    const int index =
      polygons->AddPolygon(xy.data(), static_cast<int>(options.Polygons[p].size()), true, rgba);
    std::string why;
    if (!polygons->IsValid(index, &why))
    {
      std::cerr << "Error: --polygon \"" << fiberinput::FormatPolygon(options.Polygons[p])
                << "\" cannot be drawn: " << why << "\n";
      return false;
    }
  }
  return true;
}

/// A polygon whose boundary misses the fields' finite ranges (it lies outside them, or
/// encloses them) draws nothing: say so for each, and once more when none is left to draw, so
/// that a blank image does not come without a word.
void WarnAboutPolygonsOutsideTheRanges(const Scene& scene)
{
  fibersurfaces::FiberFieldRanges ranges;
  ranges.Include(scene.Image->GetPointData()->GetArray(scene.ArrayNames[0].c_str()),
    scene.Image->GetPointData()->GetArray(scene.ArrayNames[1].c_str()));
  if (!ranges.HasValues())
  {
    return; // the mapper reports fields without finite values
  }
  int drawn = 0, valid = 0;
  for (int p = 0; p < scene.Polygons->GetNumberOfPolygons(); ++p)
  {
    if (!scene.Polygons->IsValid(p))
    {
      continue; // reported where the polygons were read
    }
    ++valid;
    const std::string why = scene.Polygons->DescribeMissedRanges(
      p, ranges.Range[0], ranges.Range[1], "field 1", "field 2");
    if (why.empty())
    {
      ++drawn;
      continue;
    }
    std::cerr << "Warning: polygon " << p + 1 << " " << why << ": it draws nothing.\n";
  }
  if (valid > 0 && drawn == 0)
  {
    std::cerr
      << "Warning: no polygon meets the fields' ranges: the image shows no fiber surface.\n";
  }
}

/// Reads the input files (or makes the test volume) and sets up the polygons.
bool LoadScene(const Options& options, Scene* scene)
{
  const bool givenPolygons = !options.PolygonFile.empty() || !options.Polygons.empty();
  if (givenPolygons && !ReadGivenPolygons(options, scene->Polygons))
  {
    return false;
  }
  if (options.Inputs.empty())
  {
    vtkNew<vtkFiberTestVolume> volume;
    volume->SetPreset(static_cast<int>(options.Preset));
    volume->SetDimensions(options.Dimensions, options.Dimensions, options.Dimensions);
    volume->Update();
    scene->Image = volume->GetOutput();
    scene->Name = fibersurfaces::TestPresetName(options.Preset);
    scene->Size = std::to_string(options.Dimensions) + "^3";
    if (!givenPolygons)
    {
      volume->GetDefaultPolygons(scene->Polygons);
    }
    return true;
  }

  std::vector<vtkSmartPointer<vtkImageData>> images;
  for (const std::string& path : options.Inputs)
  {
    std::string error;
    auto image = fiberinput::ReadImage(path, &error);
    if (!image)
    {
      std::cerr << "Error: " << error << ".\n";
      return false;
    }
    images.push_back(image);
  }
  fiberinput::FieldPair pair;
  std::string error, warning;
  if (!fiberinput::MakeFieldPair(images, options.Inputs, options.Arrays, &pair, &error, &warning))
  {
    std::cerr << "Error: " << error << ".\n";
    return false;
  }
  if (!warning.empty())
  {
    std::cerr << "Warning: " << warning << "\n";
  }
  scene->Image = pair.Image;
  scene->Size = ImageSize(pair.Image);
  for (int c = 0; c < 2; ++c)
  {
    scene->ArrayNames[c] = pair.ArrayNames[c];
    scene->Labels[c] = pair.Labels[c];
  }
  for (std::size_t f = 0; f < options.Inputs.size(); ++f)
  {
    scene->Name += (f ? " + " : "") + vtksys::SystemTools::GetFilenameName(options.Inputs[f]);
  }
  const double* spacing = pair.Image->GetSpacing();
  std::cout << "Input " << scene->Name << ": " << scene->Size << " points, spacing " << spacing[0]
            << " " << spacing[1] << " " << spacing[2] << "\n";
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    pair.Image->GetPointData()->GetArray(pair.ArrayNames[c].c_str())->GetFiniteRange(range, 0);
    std::cout << "  field " << c + 1 << ": '" << pair.Labels[c] << "' from "
              << options.Inputs[options.Inputs.size() == 2 ? c : 0] << ", range [" << range[0]
              << ", " << range[1] << "]\n";
  }
  if (!givenPolygons)
  {
    const auto box = fiberinput::DefaultPolygon(pair);
    double rgba[4];
    fiberinput::DefaultColor(0, rgba);
    std::vector<double> xy;
    for (const auto& v : box)
    {
      xy.insert(xy.end(), { v[0], v[1] });
    }
    scene->Polygons->AddPolygon(xy.data(), static_cast<int>(box.size()), true, rgba);
    std::cout << "No polygon given; drawing the default box around the densest region of the "
                 "joint histogram (data units):\n  --polygon \""
              << fiberinput::FormatPolygon(box) << "\"\n";
  }
  return true;
}
/**
 * The X connection of the render window. VTK aborts (or crashes) when it cannot open a
 * display, so the program opens it itself, reports a failure cleanly, and hands the
 * connection to the window (which then does not open one of its own, nor close this one).
 * Declare it before the window so that it is closed after the window is gone.
 */
class DisplayConnection
{
public:
  DisplayConnection() = default;
  ~DisplayConnection()
  {
#ifdef FIBERSURFACES_RENDER_HAVE_X11
    if (this->Connection)
    {
      XCloseDisplay(this->Connection);
    }
#endif
  }
  DisplayConnection(const DisplayConnection&) = delete;
  DisplayConnection& operator=(const DisplayConnection&) = delete;

  /// False (with a message) when the window needs an X display and none can be opened.
  bool Attach(vtkRenderWindow* window)
  {
#ifdef FIBERSURFACES_RENDER_HAVE_X11
    if (window->IsA("vtkXOpenGLRenderWindow"))
    {
      this->Connection = XOpenDisplay(nullptr);
      if (!this->Connection)
      {
        const char* name = std::getenv("DISPLAY");
        std::cerr << "Error: cannot open the X display '" << (name ? name : "")
                  << "'. Run under a (virtual) X server, e.g.\n"
                     "  xvfb-run -a -s \"-screen 0 1280x1024x24\" FiberSurfacesRender ...\n";
        return false;
      }
      window->SetDisplayId(this->Connection);
    }
#else
    (void)window;
#endif
    return true;
  }

private:
#ifdef FIBERSURFACES_RENDER_HAVE_X11
  Display* Connection = nullptr;
#endif
};

/// Writes the window's pixels to `path`; false (with a message) when that fails.
bool WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(path, true))
  {
    std::cerr << "Error: could not write '" << path << "'.\n";
    return false;
  }
  return true;
}

/// Pixels of two PNGs that differ by more than ChangedPixelLevels in a channel, in percent;
/// negative (with a message) when they cannot be compared.
double ChangedPixelPercent(const std::string& image, const std::string& baseline)
{
  vtkNew<vtkPNGReader> readers[2];
  vtkImageData* images[2];
  for (int i = 0; i < 2; ++i)
  {
    readers[i]->SetFileName((i == 0 ? image : baseline).c_str());
    readers[i]->Update();
    images[i] = readers[i]->GetOutput();
  }
  int dims[2][3];
  images[0]->GetDimensions(dims[0]);
  images[1]->GetDimensions(dims[1]);
  vtkDataArray* pixels[2] = { images[0]->GetPointData()->GetScalars(),
    images[1]->GetPointData()->GetScalars() };
  if (!pixels[0] || !pixels[1] || !std::equal(dims[0], dims[0] + 3, dims[1]) ||
    pixels[0]->GetNumberOfTuples() == 0)
  {
    std::cerr << "Error: '" << image << "' and '" << baseline
              << "' are not PNG images of the same size.\n";
    return -1.0;
  }
  const int channels =
    std::min(3, std::min(pixels[0]->GetNumberOfComponents(), pixels[1]->GetNumberOfComponents()));
  vtkIdType changed = 0;
  for (vtkIdType p = 0; p < pixels[0]->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < channels; ++c)
    {
      if (std::abs(pixels[0]->GetComponent(p, c) - pixels[1]->GetComponent(p, c)) >
        ChangedPixelLevels)
      {
        ++changed;
        break;
      }
    }
  }
  return 100.0 * static_cast<double>(changed) / static_cast<double>(pixels[0]->GetNumberOfTuples());
}

/**
 * Compares `image` with `baseline`: vtkTesting's image error (which allows pixels shifted by
 * up to two and averaged colours) at most `threshold`, and at most `maxChangedPercent` % of the
 * pixels changed (ChangedPixelPercent). 0 when both hold, else 1 (with a message).
 */
int CompareWithBaseline(
  const std::string& image, const std::string& baseline, double threshold, double maxChangedPercent)
{
  if (!vtksys::SystemTools::FileExists(baseline, true))
  {
    // vtkTesting would silently create the missing baseline; refuse instead.
    std::cerr << "Error: baseline '" << baseline << "' does not exist.\n";
    return 1;
  }
  // vtkTesting reads a relative baseline path under its data root (/VTKData): pass it whole.
  const std::string baselinePath = vtksys::SystemTools::CollapseFullPath(baseline);
  // On failure vtkTesting writes the test image into its temporary folder under the
  // BASELINE's file name, which would overwrite a baseline that sits there: then use a
  // folder of its own beside the output.
  const std::string imagePath = vtksys::SystemTools::CollapseFullPath(image);
  std::string tempDir = vtksys::SystemTools::GetFilenamePath(imagePath);
  bool ownFolder = false;
  if (vtksys::SystemTools::ComparePath(tempDir, vtksys::SystemTools::GetFilenamePath(baselinePath)))
  {
    ownFolder = true;
    tempDir = vtksys::SystemTools::GetFilenamePath(imagePath) + "/" +
      vtksys::SystemTools::GetFilenameWithoutLastExtension(imagePath) + "-comparison";
    if (!vtksys::SystemTools::MakeDirectory(tempDir))
    {
      std::cerr << "Error: cannot make the folder '" << tempDir << "' for the comparison.\n";
      return 1;
    }
  }
  // Images of different sizes cannot be compared: say so with both sizes, not with the
  // sentinel numbers vtkTesting and the pixel count give then (1e+299, -1 %).
  int sizes[2][3] = { { 0, 0, 0 }, { 0, 0, 0 } };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName((i == 0 ? imagePath : baselinePath).c_str());
    reader->Update();
    reader->GetOutput()->GetDimensions(sizes[i]);
  }
  if (sizes[0][0] != sizes[1][0] || sizes[0][1] != sizes[1][1])
  {
    std::cerr << "Image comparison FAILED: the image is " << sizes[0][0] << "x" << sizes[0][1]
              << " but the baseline '" << baseline << "' is " << sizes[1][0] << "x" << sizes[1][1]
              << " (render with --size " << sizes[1][0] << "x" << sizes[1][1] << ").\n";
    return 1;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baselinePath.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(tempDir.c_str());
  const double changed = ChangedPixelPercent(imagePath, baselinePath);
  const int result = testing->RegressionTest(image, threshold);
  const double difference = testing->GetImageDifference();
  std::cout << std::endl; // vtkTesting's <DartMeasurement> output ends without one
  std::ostringstream measured;
  measured << "difference " << difference << (result == vtkTesting::PASSED ? " <= " : " > ")
           << "threshold " << threshold << ", changed pixels " << changed << " %"
           << (changed <= maxChangedPercent ? " <= " : " > ") << maxChangedPercent << " %";
  if (result == vtkTesting::PASSED && changed >= 0.0 && changed <= maxChangedPercent)
  {
    if (ownFolder)
    {
      vtksys::SystemTools::RemoveADirectory(tempDir); // vtkTesting wrote nothing there
    }
    std::cout << "Image comparison passed: " << measured.str() << " (baseline " << baseline
              << ").\n";
    return 0;
  }
  std::cerr << "Image comparison FAILED: " << measured.str() << " (baseline " << baseline
            << "; difference images in " << tempDir << ").\n";
  return 1;
}

/// --extract: the polygons' fiber surfaces as one mesh, with their measures printed.
bool ExtractMeshes(const Options& options, const Scene& scene)
{
  vtkNew<vtkFiberSurfaceExtract> extract;
  extract->SetInputData(scene.Image);
  for (int c = 0; c < 2; ++c)
  {
    extract->SetInputArrayToProcess(
      c, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scene.ArrayNames[c].c_str());
  }
  extract->SetPolygons(scene.Polygons);
  extract->Update();
  vtkPolyData* mesh = extract->GetOutput();
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(options.Extract.c_str());
  writer->SetInputData(mesh);
  if (!writer->Write())
  {
    std::cerr << "Error: cannot write the mesh to '" << options.Extract << "'.\n";
    return false;
  }
  std::cout << "Wrote " << options.Extract << " (" << mesh->GetNumberOfCells() << " triangles)\n";
  vtkDataArray* areas = mesh->GetFieldData()->GetArray("SurfaceArea");
  vtkDataArray* volumes = mesh->GetFieldData()->GetArray("EnclosedVolume");
  for (vtkIdType p = 0; areas && volumes && p < areas->GetNumberOfTuples(); ++p)
  {
    std::cout << "  polygon " << p + 1 << ": area " << areas->GetComponent(p, 0);
    if (std::isfinite(volumes->GetComponent(p, 0)))
    {
      std::cout << ", enclosed volume " << volumes->GetComponent(p, 0);
    }
    std::cout << "\n";
  }
  return true;
}

/**
 * The camera: --camera-position/--camera-focal-point/--camera-view-up where given; else from
 * the front, right and above, the whole volume framed (its box's corners fill 90 % of the
 * image's smaller side). Then --azimuth, --elevation and --zoom about that.
 */
void PlaceCamera(const Options& options, vtkImageData* image, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double bounds[6];
  image->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const bool placed = options.CameraPosition.size() == 3;
  const double* focal =
    options.CameraFocalPoint.size() == 3 ? options.CameraFocalPoint.data() : centre;
  camera->SetFocalPoint(focal[0], focal[1], focal[2]);
  if (placed)
  {
    camera->SetPosition(options.CameraPosition.data());
  }
  else
  {
    camera->SetPosition(focal[0] + 3.2, focal[1] - 4.0, focal[2] + 2.6);
  }
  if (options.CameraViewUp.size() == 3)
  {
    camera->SetViewUp(options.CameraViewUp.data());
  }
  else
  {
    camera->SetViewUp(0.0, 0.0, 1.0);
  }
  camera->OrthogonalizeViewUp();
  if (!placed)
  {
    // ResetCamera fits the box's bounding sphere, with room to spare for a flat volume; zoom
    // in until the box's projected corners fill 90 % of the image (never cut it).
    renderer->ResetCamera(bounds);
    double reach = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      renderer->SetWorldPoint(
        bounds[corner & 1 ? 1 : 0], bounds[corner & 2 ? 3 : 2], bounds[corner & 4 ? 5 : 4], 1.0);
      renderer->WorldToView();
      const double* view = renderer->GetViewPoint();
      reach = std::max({ reach, std::abs(view[0]), std::abs(view[1]) });
    }
    if (reach > 0.0)
    {
      camera->Zoom(0.9 / reach);
    }
  }
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(options.Zoom);
  renderer->ResetCameraClippingRange(bounds);
}

/// The joint histogram with the polygons over it, drawn by the polygon editor's chart.
int RenderHistogram(const Options& options, Scene& scene)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputData(scene.Image);
  for (int c = 0; c < 2; ++c)
  {
    histogram->SetInputArrayToProcess(
      c, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scene.ArrayNames[c].c_str());
  }
  histogram->SetNumberOfBins(options.Bins, options.Bins);
  histogram->Update();
  vtkImageData* bins = histogram->GetOutput();
  if (!bins || !bins->GetPointData()->GetArray("Count"))
  {
    std::cerr << "Error: the joint histogram could not be computed (see the messages above).\n";
    return 1;
  }

  DisplayConnection display; // before the view: outlives its window
  vtkNew<vtkContextView> view;
  // No X event handling is wanted, and vtkXRenderWindowInteractor::Initialize (run by the
  // first Render) crashes in XSync when its X connection failed, which happened
  // intermittently here under concurrent xvfb-run -a. A generic interactor makes no X calls.
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  view->SetInteractor(interactor);
  vtkRenderWindow* window = view->GetRenderWindow();
  if (!display.Attach(window))
  {
    return 1;
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->SetWindowName("FiberSurfacesRender");
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  // The editor's chart, shown and never interacted with: it fits the view to the binned
  // ranges and every polygon.
  vtkNew<vtkFiberHistogramChart> chart;
  chart->SetPolygons(scene.Polygons);
  chart->SetFieldNames(scene.Labels[0], scene.Labels[1]);
  chart->SetHistogram(bins);
  // Files: the axes name the arrays and files, and the size was printed; keep the title short.
  std::ostringstream title;
  title << scene.Name << " (" << (options.Inputs.empty() ? scene.Size + " samples, " : "")
        << options.Bins << "x" << options.Bins << " bins)";
  chart->SetTitle(title.str());
  chart->GetTitleProperties()->SetFontSize(options.Width < 600 ? 14 : 18);
  view->GetScene()->AddItem(chart);
  view->Render();
  if (!WritePNG(window, options.Output))
  {
    return 1;
  }

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << options.Output << " (" << options.Width << "x" << options.Height << ", "
            << scene.Name << ", " << scene.Size << ", " << options.Bins << " bins, "
            << scene.Polygons->GetNumberOfPolygons() << " polygons, max count "
            << histogram->GetMaximumCount() << ") in " << seconds << " s\n";
  if (!options.Baseline.empty())
  {
    return CompareWithBaseline(
      options.Output, options.Baseline, options.Threshold, options.MaxChangedPercent);
  }
  return 0;
}

/// The fiber surfaces, ray cast by vtkFiberSurfaceVolumeMapper.
int RenderSurface(const Options& options, Scene& scene)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkFiberSurfaceVolumeMapper> mapper;
  mapper->SetInputData(scene.Image);
  mapper->SetFiberArray1(scene.ArrayNames[0].c_str());
  mapper->SetFiberArray2(scene.ArrayNames[1].c_str());
  mapper->SetPolygons(scene.Polygons);
  mapper->SetSegmentSize(options.SegmentSize);
  mapper->SetGuaranteedHits(options.Guaranteed);
  mapper->SetInterpolateBetweenHits(options.InterpolateBetweenHits);
  mapper->SetBackend(options.Backend == "gpu" ? vtkFiberSurfaceVolumeMapper::BACKEND_GPU
      : options.Backend == "cpu"              ? vtkFiberSurfaceVolumeMapper::BACKEND_CPU
                                              : vtkFiberSurfaceVolumeMapper::BACKEND_AUTO);
  vtkNew<vtkVolumeProperty> property;
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.3);
  property->SetSpecularPower(24.0);
  vtkNew<vtkVolume> actor;
  actor->SetMapper(mapper);
  actor->SetProperty(property);

  DisplayConnection display; // before the window: outlives it
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor; // no X event handling wanted
  interactor->SetRenderWindow(window);
  if (!display.Attach(window))
  {
    return 1;
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->SetBackground2(0.3, 0.3, 0.38);
  renderer->GradientBackgroundOn();
  renderer->AddVolume(actor);
  window->AddRenderer(renderer);
  PlaceCamera(options, scene.Image, renderer);
  vtkCamera* camera = renderer->GetActiveCamera();

  const auto firstStart = std::chrono::steady_clock::now();
  window->Render();
  const double first =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - firstStart)
      .count();
  if (!mapper->GetLastInputValid())
  {
    std::cerr << "Error: the mapper refused its input (see the messages above).\n";
    return 1;
  }
  // A second frame from another angle: what an interactive frame costs once the shader and
  // the textures exist.
  camera->Azimuth(1.0);
  const auto secondStart = std::chrono::steady_clock::now();
  window->Render();
  const double second =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - secondStart)
      .count();
  const double secondRays = mapper->GetLastCasterMilliseconds(); // CPU backend; 0 on the GPU
  camera->Azimuth(-1.0);
  window->Render();
  if (!WritePNG(window, options.Output))
  {
    return 1;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << options.Output << " (" << options.Width << "x" << options.Height << ", "
            << scene.Name << ", " << scene.Size << ", " << scene.Polygons->GetNumberOfPolygons()
            << (scene.Polygons->GetNumberOfPolygons() == 1 ? " polygon" : " polygons")
            << ", segment " << options.SegmentSize << " voxel"
            << (options.Guaranteed ? ", guaranteed hits" : "")
            << (options.InterpolateBetweenHits ? ", interpolated between hits" : "") << ")\n"
            << "  first frame " << first
            << " ms (set-up: macrocells, SDF, shader or caster), next frame " << second << " ms"
            << (secondRays > 0.0 ? " (of it the rays " + FormatMilliseconds(secondRays) + " ms)"
                                 : "")
            << ", "
            << (mapper->GetLastBackend() == vtkFiberSurfaceVolumeMapper::BACKEND_CPU
                   ? "CPU backend"
                   : "GPU backend")
            << " on " << mapper->GetOpenGLRenderer() << "; SDF build "
            << mapper->GetLastDistanceFieldMilliseconds() << " ms, macrocells "
            << mapper->GetLastMacrocellMilliseconds() << " ms; total " << seconds << " s\n";
  if (!options.Baseline.empty())
  {
    return CompareWithBaseline(
      options.Output, options.Baseline, options.Threshold, options.MaxChangedPercent);
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  // A program chooses its process's vtkSMPTools backend (FiberThreads.h: threads unless
  // VTK_SMP_BACKEND_IN_USE says otherwise).
  fibersurfaces::SetProcessSMPBackend();
  Options options;
  int exitCode = 0;
  if (!ParseArguments(argc, argv, &options, &exitCode))
  {
    return exitCode;
  }
  if (!ValidateOptions(options))
  {
    return 2;
  }
  Scene scene;
  if (!LoadScene(options, &scene))
  {
    return 2;
  }
  WarnAboutPolygonsOutsideTheRanges(scene);
  if (!options.Extract.empty() && !ExtractMeshes(options, scene))
  {
    return 1;
  }
  switch (options.RenderMode)
  {
    case Mode::Histogram:
      return RenderHistogram(options, scene);
    case Mode::Surface:
      return RenderSurface(options, scene);
  }
  return 1;
}
