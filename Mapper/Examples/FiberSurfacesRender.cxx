// SPDX-License-Identifier: BSD-3-Clause
/**
 * FiberSurfacesRender: the main job program.
 *
 * Generates an analytic bivariate test volume (vtkFiberTestVolume), and renders an image of it
 * offscreen into a PNG. Modes:
 *
 *   (default) the preset's fiber surfaces, ray cast by vtkFiberSurfaceVolumeMapper;
 *   --histogram the joint histogram of (f1, f2) (vtkFiberJointHistogram) with the preset's
 *       control polygons drawn over it in data units, by the polygon editor's chart
 *       (vtkFiberHistogramChart), without interaction.
 *
 * With --compare BASELINE the written PNG is compared against BASELINE with vtkTesting (the
 * image comparison of VTK's regression tests); the exit status is non-zero when the difference
 * exceeds --threshold. This is what the ctest "Main.HistogramImage" runs.
 */

#include "FiberTestFunctions.h"
#include "vtkFiberHistogramChart.h"
#include "vtkFiberJointHistogram.h"
#include "vtkFiberPolygonSet.h"
#include "vtkFiberSurfaceVolumeMapper.h"
#include "vtkFiberTestVolume.h"

#include "vtkCamera.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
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
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifdef FIBERSURFACES_RENDER_HAVE_X11
#include <X11/Xlib.h> // last: it defines macros such as None and Status
#endif

namespace
{

enum class Mode
{
  Surface,  // the fiber surfaces, ray cast on the GPU by vtkFiberSurfaceVolumeMapper
  Histogram // the joint histogram with the control polygons drawn over it
};

struct Options
{
  Mode RenderMode = Mode::Surface;
  double SegmentSize = 0.25; // voxels
  bool Guaranteed = false;
  fibersurfaces::TestPreset Preset = fibersurfaces::TestPreset::MolecularOrbital;
  int Dimensions = 64;
  int Bins = 256;
  int Width = 800;
  int Height = 700;
  std::string Output = "fibersurface.png";
  std::string Baseline; // --compare: empty means no comparison
  double Threshold = 10.0; // vtkTesting's ImageError; see Mapper/Examples/CMakeLists.txt
};

constexpr int MinDimensions = 2, MaxDimensions = 1024;
constexpr int MinBins = 1, MaxBins = 4096;
constexpr int MinSize = 64, MaxSize = 8192;

void PrintUsage(std::ostream& os, const char* program)
{
  os << "Usage: " << program
     << " [--histogram] [--preset NAME] [--dims N] [--bins N] [--size WxH] [--output PATH]\n"
        "       [--segment S] [--guaranteed] [--compare BASELINE.png [--threshold T]]\n"
        "\n"
        "  By default renders the preset's fiber surfaces (its default control polygons) with\n"
        "  the GPU mapper, and prints the render times.\n"
        "  --histogram       render the joint histogram of (f1, f2) with the control polygons\n"
        "                    instead\n"
        "  --segment S       march segment in voxels for the surfaces (default 0.25)\n"
        "  --guaranteed      guaranteed-hit marching (range-space sphere tracing)\n"
        "  --preset NAME     test volume preset (default \"Molecular Orbital\"); one of:\n"
        "                   ";
  for (int i = 0; i < fibersurfaces::NumberOfTestPresets; ++i)
  {
    os << (i ? ", " : " ") << '"'
       << fibersurfaces::TestPresetName(static_cast<fibersurfaces::TestPreset>(i)) << '"';
  }
  os << "\n"
        "                    (case, spaces and dashes are ignored)\n"
        "  --dims N          grid points per axis, "
     << MinDimensions << ".." << MaxDimensions
     << " (default 64)\n"
        "  --bins N          histogram bins per axis, "
     << MinBins << ".." << MaxBins
     << " (default 256)\n"
        "  --size WxH        image size in pixels, each "
     << MinSize << ".." << MaxSize
     << " (default 800x700)\n"
        "  --output PATH     PNG to write (default fibersurface.png)\n"
        "  --compare PATH    compare the written PNG with this baseline (vtkTesting);\n"
        "                    exit status 1 when the difference exceeds the threshold\n"
        "  --threshold T     allowed vtkTesting image difference (its ImageError; default 10,\n"
        "                    which a polygon vertex moved by 0.1 data units exceeds)\n"
        "  --help            this text\n";
}

bool ParseInt(const std::string& text, int lo, int hi, int* value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || !end || *end != '\0' || v < lo || v > hi)
  {
    return false;
  }
  *value = static_cast<int>(v);
  return true;
}

bool ParseDouble(const std::string& text, double* value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || !end || *end != '\0' || !std::isfinite(v) || v < 0.0)
  {
    return false;
  }
  *value = v;
  return true;
}

bool ParseSize(const std::string& text, int* width, int* height)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    return false;
  }
  return ParseInt(text.substr(0, x), MinSize, MaxSize, width) &&
    ParseInt(text.substr(x + 1), MinSize, MaxSize, height);
}

/// Returns 0 on success, -1 for --help (exit 0), else 1 with a message on stderr.
int ParseArguments(int argc, char* argv[], Options* options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc)
      {
        std::cerr << "Error: option " << arg << " needs a value.\n";
        return false;
      }
      *out = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h")
    {
      return -1;
    }
    else if (arg == "--histogram")
    {
      options->RenderMode = Mode::Histogram;
    }
    else if (arg == "--guaranteed")
    {
      options->Guaranteed = true;
    }
    else if (arg == "--segment")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!ParseDouble(v, &options->SegmentSize) || !(options->SegmentSize >= 1e-3) ||
        !(options->SegmentSize <= 64.0))
      {
        std::cerr << "Error: --segment needs a number of voxels in [0.001, 64], not '" << v << "'.\n";
        return 1;
      }
    }
    else if (arg == "--preset")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!fibersurfaces::TestPresetFromName(v, &options->Preset))
      {
        std::cerr << "Error: unknown preset '" << v << "'. Known presets:";
        for (int p = 0; p < fibersurfaces::NumberOfTestPresets; ++p)
        {
          std::cerr << (p ? ", " : " ") << '"'
                    << fibersurfaces::TestPresetName(static_cast<fibersurfaces::TestPreset>(p))
                    << '"';
        }
        std::cerr << ".\n";
        return 1;
      }
    }
    else if (arg == "--dims")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!ParseInt(v, MinDimensions, MaxDimensions, &options->Dimensions))
      {
        std::cerr << "Error: --dims wants an integer in " << MinDimensions << ".."
                  << MaxDimensions << ", got '" << v << "'.\n";
        return 1;
      }
    }
    else if (arg == "--bins")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!ParseInt(v, MinBins, MaxBins, &options->Bins))
      {
        std::cerr << "Error: --bins wants an integer in " << MinBins << ".." << MaxBins
                  << ", got '" << v << "'.\n";
        return 1;
      }
    }
    else if (arg == "--size")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!ParseSize(v, &options->Width, &options->Height))
      {
        std::cerr << "Error: --size wants WxH with each in " << MinSize << ".." << MaxSize
                  << ", got '" << v << "'.\n";
        return 1;
      }
    }
    else if (arg == "--output" || arg == "-o")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (v.empty())
      {
        std::cerr << "Error: --output wants a file name.\n";
        return 1;
      }
      options->Output = v;
    }
    else if (arg == "--compare")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (v.empty())
      {
        std::cerr << "Error: --compare wants a baseline PNG.\n";
        return 1;
      }
      options->Baseline = v;
    }
    else if (arg == "--threshold")
    {
      if (!value(&v))
      {
        return 1;
      }
      if (!ParseDouble(v, &options->Threshold))
      {
        std::cerr << "Error: --threshold wants a non-negative number, got '" << v << "'.\n";
        return 1;
      }
    }
    else
    {
      std::cerr << "Error: unknown argument '" << arg << "'.\n";
      return 1;
    }
  }
  return 0;
}

/// Checks what can be checked before any work: the output folder and the baseline exist.
bool ValidateOptions(const Options& options)
{
  const std::string folder = vtksys::SystemTools::GetFilenamePath(
    vtksys::SystemTools::CollapseFullPath(options.Output));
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

/// Compares `image` with `baseline` with vtkTesting; 0 when within `threshold`.
int CompareWithBaseline(const std::string& image, const std::string& baseline, double threshold)
{
  if (!vtksys::SystemTools::FileExists(baseline, true))
  {
    // vtkTesting would silently create the missing baseline; refuse instead.
    std::cerr << "Error: baseline '" << baseline << "' does not exist.\n";
    return 1;
  }
  std::string tempDir = vtksys::SystemTools::GetFilenamePath(
    vtksys::SystemTools::CollapseFullPath(image));
  // vtkTesting reads a relative baseline path under its data root (/VTKData): pass it whole.
  const std::string baselinePath = vtksys::SystemTools::CollapseFullPath(baseline);
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baselinePath.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(tempDir.c_str());
  const int result = testing->RegressionTest(image, threshold);
  const double difference = testing->GetImageDifference();
  std::cout << std::endl; // vtkTesting's <DartMeasurement> output ends without one
  if (result == vtkTesting::PASSED)
  {
    std::cout << "Image comparison passed: difference " << difference << " <= threshold "
              << threshold << " (baseline " << baseline << ").\n";
    return 0;
  }
  std::cerr << "Image comparison FAILED: difference " << difference << " > threshold "
            << threshold << " (baseline " << baseline << "; difference images in " << tempDir
            << ").\n";
  return 1;
}

/// The joint histogram with the preset's polygons over it, drawn by the polygon editor's chart.
int RenderHistogram(const Options& options)
{
  const auto start = std::chrono::steady_clock::now();

  vtkNew<vtkFiberTestVolume> volume;
  volume->SetPreset(static_cast<int>(options.Preset));
  volume->SetDimensions(options.Dimensions, options.Dimensions, options.Dimensions);

  vtkNew<vtkFiberJointHistogram> histogram;
  histogram->SetInputConnection(volume->GetOutputPort());
  histogram->SetNumberOfBins(options.Bins, options.Bins);
  histogram->Update();
  vtkImageData* bins = histogram->GetOutput();
  if (!bins || !bins->GetPointData()->GetArray("Count"))
  {
    std::cerr << "Error: the joint histogram could not be computed.\n";
    return 1;
  }

  vtkNew<vtkFiberPolygonSet> polygons;
  volume->GetDefaultPolygons(polygons);

  DisplayConnection display; // before the view: outlives its window
  vtkNew<vtkContextView> contextView;
  // No X event handling is wanted, and vtkXRenderWindowInteractor::Initialize (run by the
  // first Render) crashes in XSync when its X connection failed, which happened
  // intermittently here under concurrent xvfb-run -a. A generic interactor makes no X calls.
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  contextView->SetInteractor(interactor);
  vtkRenderWindow* window = contextView->GetRenderWindow();
  if (!display.Attach(window))
  {
    return 1;
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->SetWindowName("FiberSurfacesRender");
  contextView->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  // The editor's chart, shown and never interacted with: it fits the view to the binned
  // ranges and every polygon.
  vtkNew<vtkFiberHistogramChart> chart;
  chart->SetPolygons(polygons);
  chart->SetFieldNames("f1", "f2");
  chart->SetHistogram(bins);
  std::ostringstream title;
  title << fibersurfaces::TestPresetName(options.Preset) << " (" << options.Dimensions
        << "^3 samples, " << options.Bins << "x" << options.Bins << " bins)";
  chart->SetTitle(title.str());
  chart->GetTitleProperties()->SetFontSize(options.Width < 600 ? 14 : 18);
  contextView->GetScene()->AddItem(chart);
  contextView->Render();
  if (!WritePNG(window, options.Output))
  {
    return 1;
  }

  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << options.Output << " (" << options.Width << "x" << options.Height
            << ", preset " << fibersurfaces::TestPresetName(options.Preset) << ", "
            << options.Dimensions << "^3, " << options.Bins << " bins, "
            << polygons->GetNumberOfPolygons() << " polygons, max count "
            << histogram->GetMaximumCount() << ") in " << seconds << " s\n";

  if (!options.Baseline.empty())
  {
    return CompareWithBaseline(options.Output, options.Baseline, options.Threshold);
  }
  return 0;
}
/// The main job: the preset's fiber surfaces, ray cast by vtkFiberSurfaceVolumeMapper.
int RenderSurface(const Options& options)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkFiberTestVolume> volume;
  volume->SetPreset(static_cast<int>(options.Preset));
  volume->SetDimensions(options.Dimensions, options.Dimensions, options.Dimensions);
  volume->Update();
  vtkNew<vtkFiberPolygonSet> polygons;
  volume->GetDefaultPolygons(polygons);

  vtkNew<vtkFiberSurfaceVolumeMapper> mapper;
  mapper->SetInputConnection(volume->GetOutputPort());
  mapper->SetPolygons(polygons);
  mapper->SetSegmentSize(options.SegmentSize);
  mapper->SetGuaranteedHits(options.Guaranteed);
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
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3.2, -4.0, 2.6);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);

  const auto firstStart = std::chrono::steady_clock::now();
  window->Render();
  const double first =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - firstStart).count();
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
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - secondStart).count();
  camera->Azimuth(-1.0);
  window->Render();
  if (!WritePNG(window, options.Output))
  {
    return 1;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "Wrote " << options.Output << " (" << options.Width << "x" << options.Height
            << ", preset " << fibersurfaces::TestPresetName(options.Preset) << ", "
            << options.Dimensions << "^3, " << polygons->GetNumberOfPolygons()
            << " polygons, segment " << options.SegmentSize << " voxel"
            << (options.Guaranteed ? ", guaranteed hits" : "") << ")\n"
            << "  first frame " << first << " ms (shader compile, texture upload), next frame "
            << second << " ms; SDF build " << mapper->GetLastDistanceFieldMilliseconds()
            << " ms, macrocells " << mapper->GetLastMacrocellMilliseconds() << " ms; total "
            << seconds << " s\n";
  if (!options.Baseline.empty())
  {
    return CompareWithBaseline(options.Output, options.Baseline, options.Threshold);
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  // Debian's VTK defaults to the Sequential vtkSMPTools backend; use threads unless told
  // otherwise (VTK_SMP_BACKEND_IN_USE).
  const char* backend = std::getenv("VTK_SMP_BACKEND_IN_USE");
  vtkSMPTools::SetBackend(backend && *backend ? backend : "STDThread");
  Options options;
  const int parsed = ParseArguments(argc, argv, &options);
  if (parsed < 0)
  {
    PrintUsage(std::cout, argv[0]);
    return 0;
  }
  if (parsed > 0)
  {
    std::cerr << "Run " << argv[0] << " --help for the options.\n";
    return 2;
  }
  if (!ValidateOptions(options))
  {
    return 2;
  }
  switch (options.RenderMode)
  {
    case Mode::Histogram:
      return RenderHistogram(options);
    case Mode::Surface:
      return RenderSurface(options);
  }
  return 1;
}
