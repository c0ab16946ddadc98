# The main program: FiberSurfacesRender (build/bin). It renders the fiber surfaces of the
# user's image files (--input) or of a test volume (--preset) into a PNG, or with --histogram
# the joint histogram with the control polygons, drawn by the editor's vtkFiberHistogramChart.

set(_fibersurfaces_render_vtk_modules
  CommonCore
  CommonDataModel
  CommonExecutionModel
  ChartsCore
  IOImage
  IOLegacy
  IOXML
  ImagingCore
  InteractionStyle
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  RenderingUI
  TestingRendering
  RenderingVolumeOpenGL2
  ViewsContext2D)

# VTK (with these modules) is found once, in the top-level CMakeLists.txt.
set(_fibersurfaces_render_vtk_targets)
foreach (_module IN LISTS _fibersurfaces_render_vtk_modules)
  list(APPEND _fibersurfaces_render_vtk_targets "VTK::${_module}")
endforeach ()

add_executable(FiberSurfacesRender
  FiberInputVolume.cxx
  FiberInputVolume.h
  FiberSurfacesRender.cxx)
target_link_libraries(FiberSurfacesRender PRIVATE
  FiberSurfaces::Editor
  FiberSurfaces::Filters
  FiberSurfaces::Mapper
  ${_fibersurfaces_render_vtk_targets})
# With Xlib the program checks that an X display is reachable before VTK (which would
# crash) tries to open one.
find_package(X11 QUIET)
if (X11_FOUND)
  target_link_libraries(FiberSurfacesRender PRIVATE X11::X11)
  target_compile_definitions(FiberSurfacesRender PRIVATE FIBERSURFACES_RENDER_HAVE_X11)
endif ()
# Registers the object factory overrides (OpenGL render window, context device, FreeType
# text renderer, interactor style) that a plain executable would otherwise lack.
vtk_module_autoinit(
  TARGETS FiberSurfacesRender
  MODULES ${_fibersurfaces_render_vtk_targets})

if (FIBERSURFACES_BUILD_TESTING)
  # Writes the tests' input files (one volume in every format, and bad files) at test time.
  add_executable(FiberWriteMainTestFiles FiberWriteMainTestFiles.cxx)
  target_link_libraries(FiberWriteMainTestFiles PRIVATE
    FiberSurfaces::Filters
    VTK::FiltersSources
    VTK::IOImage
    VTK::IOLegacy
    VTK::IOXML)

  # Regression image of the histogram mode: Prism, f = (x, y), 32^3 samples in 32 bins (one
  # sample column per bin: a uniform square over [-1, 1]^2) with its arrow head polygon. The
  # program itself compares the PNG with the baseline (vtkTesting / vtkImageDifference, which
  # forgives 2-pixel shifts) and exits non-zero above the threshold. Run under a display
  # (xvfb-run -a ctest ...).
  #
  # The chart is the polygon editor's vtkFiberHistogramChart (filled polygons, square vertex
  # markers). Threshold 10 (vtkTesting's "ImageError"), measured with Xvfb + llvmpipe at
  # 400x400: reruns 0; one polygon vertex moved by 0.05 data units 1.8-19, by 0.1 (four
  # vertices, either axis) 22-36; the program's former hand-built chart (outline only, round
  # markers, fonts 1 pt larger) 4.8. Earlier, with that chart: legend font size +-1 pt
  # 1.8-3.5; histogram drawn half a bin off (the bin-centre/corner mix-up) 740.
  set(_fibersurfaces_histogram_image_threshold 10)
  add_test(NAME Main.HistogramImage
    COMMAND FiberSurfacesRender
      --histogram
      --preset Prism
      --dims 32
      --bins 32
      --size 400x400
      --output "${CMAKE_CURRENT_BINARY_DIR}/MainHistogramPrism.png"
      --compare "${PROJECT_SOURCE_DIR}/Testing/Baselines/MainHistogramPrism.png"
      --threshold ${_fibersurfaces_histogram_image_threshold})
  set_tests_properties(Main.HistogramImage PROPERTIES
    TIMEOUT 120
    LABELS "main;rendering")

  # The main job's default (surface) mode, small: it must run, refuse nothing, and draw
  # what the inspected baseline shows (the mapper's own regression images are in
  # Testing/Rendering; this checks the program's scene set-up and exit status).
  add_test(NAME Main.SurfaceImage
    COMMAND FiberSurfacesRender
      --preset Sphere-Plane
      --dims 32
      --size 240x240
      --output "${CMAKE_CURRENT_BINARY_DIR}/MainSurfaceSpherePlane.png"
      --compare "${PROJECT_SOURCE_DIR}/Testing/Baselines/MainSurfaceSpherePlane.png"
      --threshold 15 --changed-pixels 0.5)
  set_tests_properties(Main.SurfaceImage PROPERTIES
    TIMEOUT 120
    LABELS "main;rendering")

  # ---- The user's files (--input) ---------------------------------------------------------
  # Every case runs through main_program_test.py, which checks the exit status (a crash always
  # fails) and the messages. Main.WriteTestFiles writes the inputs into the build folder (one
  # Molecular Orbital volume, 33^3, in every format, and bad files; FiberWriteMainTestFiles.cxx).
  set(_main_files "${CMAKE_CURRENT_BINARY_DIR}/MainTestFiles")
  set(_main_out "${CMAKE_CURRENT_BINARY_DIR}/MainTestImages")
  set(_main_baselines "${PROJECT_SOURCE_DIR}/Testing/Baselines")
  set(_main_data "${PROJECT_SOURCE_DIR}/Data")
  # The real data sets, read in place, never committed (README of ../shared/data).
  set(_main_shared "${PROJECT_SOURCE_DIR}/../shared/data")
  set(_main_driver "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/main_program_test.py"
    --program "$<TARGET_FILE:FiberSurfacesRender>")
  file(MAKE_DIRECTORY "${_main_out}")

  add_test(NAME Main.WriteTestFiles COMMAND FiberWriteMainTestFiles "${_main_files}")
  set_tests_properties(Main.WriteTestFiles PROPERTIES
    FIXTURES_SETUP MainTestFiles
    TIMEOUT 60
    LABELS "main")

  # name: the test; fixtures: what it needs; the rest: the driver's checks, then -- and the
  # program's arguments.
  function (_fibersurfaces_main_test name fixtures)
    add_test(NAME Main.${name} COMMAND ${_main_driver} ${ARGN})
    set_tests_properties(Main.${name} PROPERTIES
      FIXTURES_REQUIRED "${fixtures}"
      SKIP_REGULAR_EXPRESSION "SKIPPED:"
      TIMEOUT 180
      LABELS "main;rendering")
  endfunction ()

  # A refusal: exit status 2 and the given message, before any rendering.
  function (_fibersurfaces_main_refusal name message)
    _fibersurfaces_main_test(${name} MainTestFiles --expect-exit 2 "--expect-text=${message}"
      -- ${ARGN} --output "${_main_out}/${name}.png")
    set_tests_properties(Main.${name} PROPERTIES LABELS "main" TIMEOUT 60)
  endfunction ()

  # Surface images of files are compared with two measures: vtkTesting's error (threshold 15,
  # as the other surface images), which allows 2-pixel shifts and so forgives a smoothly
  # shaded sphere that grows by a few pixels, and the share of pixels that changed by more
  # than 8 levels (--changed-pixels 0.5 %). Measured at 240x240 with Xvfb + llvmpipe: reruns
  # 0 % and 0; a Molecular Orbital polygon vertex moved by 0.05 data units (2.5 % of the
  # range) 1.2-2.4 % of the pixels changed (three of four vertices tried), by 0.1 2.6-3.7 %,
  # while vtkTesting scored those 0-0.9.
  set(_main_surface_compare --threshold 15 --changed-pixels 0.5)

  # The volume as VTK XML: the inspected baseline.
  _fibersurfaces_main_test(InputVti MainTestFiles
    "--expect-text=field 1: 'f1' from"
    "--expect-text=first frame"
    -- --input "${_main_files}/volume.vti" --polygons "${_main_data}/MolecularOrbital.fsp"
       --size 240x240 --output "${_main_out}/InputVti.png"
       --compare "${_main_baselines}/MainInputMolecularOrbital.png" ${_main_surface_compare})
  set_tests_properties(Main.InputVti PROPERTIES FIXTURES_SETUP MainVtiImage)

  # The same volume in the other formats, and the XML file's arrays read from two files,
  # must draw exactly the image of the XML file (no changed pixel).
  set(_main_same_image --compare "${_main_out}/InputVti.png" --threshold 0 --changed-pixels 0)
  foreach (_case IN ITEMS
      "InputLegacyVtk|volume.vtk"
      "InputMetaImage|f1.mha|f2.mhd"
      "InputNrrd|f1.nrrd|f2.nhdr"
      "InputTwoFilePairing|pairA.vti|pairB.vti")
    string(REPLACE "|" ";" _case "${_case}")
    list(POP_FRONT _case _name)
    set(_inputs)
    foreach (_file IN LISTS _case)
      list(APPEND _inputs --input "${_main_files}/${_file}")
    endforeach ()
    set(_arrays)
    if (_name STREQUAL "InputTwoFilePairing")
      # f1 from pairA and f2 from pairB; both files hold decoys under the other name.
      set(_arrays --arrays f1,f2)
    endif ()
    _fibersurfaces_main_test(${_name} "MainTestFiles;MainVtiImage"
      -- ${_inputs} ${_arrays} --polygons "${_main_data}/MolecularOrbital.fsp"
         --size 240x240 --output "${_main_out}/${_name}.png" ${_main_same_image})
  endforeach ()
  # Two files without --arrays: the first file's f1 and the second file's f2.
  _fibersurfaces_main_test(InputTwoFileDefaultArrays "MainTestFiles;MainVtiImage"
    "--expect-text=field 1: 'f1' from ${_main_files}/pairA.vti"
    "--expect-text=field 2: 'f2' from ${_main_files}/pairB.vti"
    -- --input "${_main_files}/pairA.vti" --input "${_main_files}/pairB.vti"
       --polygons "${_main_data}/MolecularOrbital.fsp"
       --size 240x240 --output "${_main_out}/InputTwoFileDefaultArrays.png" ${_main_same_image})
  # Polygons that miss the fields' ranges: a warning for each and one for the blank image
  # (the program used to exit 0 with a blank image and no word).
  _fibersurfaces_main_test(PolygonsOutsideTheRanges MainTestFiles
    "--expect-text=Warning: polygon 1 lies entirely outside the fields' ranges (field 1 in"
    "--expect-text=Warning: no polygon meets the fields' ranges: the image shows no fiber surface."
    -- --input "${_main_files}/volume.vti" --polygon "50,50%3B60,50%3B60,60"
       --size 64x64 --output "${_main_out}/PolygonsOutsideTheRanges.png")
  # The camera options take effect: a turned camera no longer matches the default view's
  # baseline, an explicit camera gives an image, and a malformed vector is refused.
  _fibersurfaces_main_test(CameraTurnedFailsTheBaseline "MainTestFiles;MainVtiImage" --expect-exit 1
    "--expect-text=Image comparison FAILED"
    -- --input "${_main_files}/volume.vti" --polygons "${_main_data}/MolecularOrbital.fsp"
       --size 240x240 --azimuth 30 --elevation 10 --zoom 1.2
       --output "${_main_out}/CameraTurned.png" --compare "${_main_out}/InputVti.png" ${_main_surface_compare})
  _fibersurfaces_main_test(CameraPlaced MainTestFiles "--expect-text=Wrote"
    -- --input "${_main_files}/volume.vti" --polygons "${_main_data}/MolecularOrbital.fsp"
       --size 240x240 --camera-position 0,-5,0 --camera-focal-point 0,0,0 --camera-view-up 0,0,1
       --output "${_main_out}/CameraPlaced.png")
  _fibersurfaces_main_refusal(CameraVector "--camera-position takes three numbers X,Y,Z, got 2"
    --input "${_main_files}/volume.vti" --camera-position 1,2)
  # --extract writes the meshes and prints the measures: the Revolution vase at 48^3, whose
  # closed forms are area 9.917 and volume 1.4954 (Filters.SurfaceExtract.* has the accuracy).
  _fibersurfaces_main_test(ExtractMesh "" "--expect-text=triangles)"
    "--expect-text=polygon 1: area 9.74" "--expect-text=enclosed volume 1.49"
    -- --preset Revolution --dims 48 --size 64x64 --output "${_main_out}/ExtractMesh.png"
       --extract "${_main_out}/ExtractMesh.vtp")
  # A baseline of another size: both sizes named (it used to print 'difference 1e+299 ...
  # changed pixels -1 %').
  _fibersurfaces_main_test(CompareOtherSize "MainTestFiles;MainVtiImage" --expect-exit 1
    "--expect-text=the image is 64x64 but the baseline"
    "--expect-text=is 240x240 (render with --size 240x240)"
    -- --input "${_main_files}/volume.vti" --polygons "${_main_data}/MolecularOrbital.fsp"
       --size 64x64 --output "${_main_out}/CompareOtherSize.png" --compare "${_main_out}/InputVti.png")
  # A file with one field: it is used for both, with a warning (as the representation does).
  _fibersurfaces_main_test(InputOneField MainTestFiles
    "--expect-text=Warning: both fields are 'MetaImage' ('${_main_files}/f1.mha' has no other"
    "--expect-text=field 2: 'MetaImage' from"
    -- --input "${_main_files}/f1.mha" --histogram --bins 32 --size 300x300
       --output "${_main_out}/InputOneField.png")
  # The tolerance catches a real change: a vertex of the orange polygon moved by 0.05.
  _fibersurfaces_main_test(InputMovedVertexFails MainTestFiles
    --move-vertex "${_main_data}/MolecularOrbital.fsp" "${_main_out}/MolecularOrbitalMoved.fsp"
      "0.35 -0.25" "0.4 -0.25"
    --expect-exit 1 "--expect-text=Image comparison FAILED"
    -- --input "${_main_files}/volume.vti" --polygons "${_main_out}/MolecularOrbitalMoved.fsp"
       --size 240x240 --output "${_main_out}/InputMovedVertex.png"
       --compare "${_main_baselines}/MainInputMolecularOrbital.png" ${_main_surface_compare})
  # Without polygons the default box is printed in --polygon syntax; passed back, it draws the
  # same image.
  _fibersurfaces_main_test(DefaultPolygonRoundTrip MainTestFiles
    --round-trip "--expect-text=No polygon given"
    -- --input "${_main_files}/volume.vti" --size 160x160
       --output "${_main_out}/DefaultPolygon.png")

  # Refusals, each with a message that names the problem (and no crash).
  foreach (_case IN ITEMS
      "dims|dimensions 33 x 33 x 33 and 17 x 17 x 17"
      "spacing|spacings (0.0625, 0.0625, 0.0625) and (0.0625, 0.0625, 0.09375)"
      "origin|origins (-1, -1, -1) and (-0.96875, -1, -1)"
      "direction|direction matrices (1, 0, 0, 0, 1, 0, 0, 0, 1) and (0.877583")
    string(REPLACE "|" ";" _case "${_case}")
    list(GET _case 0 _what)
    list(GET _case 1 _message)
    _fibersurfaces_main_refusal(RefuseDifferentGrid-${_what} "are on different grids (${_message}"
      --input "${_main_files}/volume.vti" --input "${_main_files}/grid-${_what}.vti")
  endforeach ()
  _fibersurfaces_main_refusal(RefuseMissingArray
    "field 2 ('nope' in '${_main_files}/volume.vti'): there is no point array 'nope'%3B its point arrays: 'f1', 'f2'"
    --input "${_main_files}/volume.vti" --arrays f1,nope)
  _fibersurfaces_main_refusal(RefuseMissingArraySecondFile
    "field 2 ('f1x' in '${_main_files}/pairB.vti'): there is no point array 'f1x'"
    --input "${_main_files}/pairA.vti" --input "${_main_files}/pairB.vti" --arrays f1,f1x)
  _fibersurfaces_main_refusal(RefuseCellArray "'f1' is a cell array%3B fiber surfaces need point arrays"
    --input "${_main_files}/cells.vti" --arrays f1,f2)
  _fibersurfaces_main_refusal(RefuseOnlyCellArrays "has no single-component numeric point array for field 1%3B its point arrays: none (it has cell arrays"
    --input "${_main_files}/cells.vti")
  _fibersurfaces_main_refusal(RefuseVectorArray "the point array has 3 components"
    --input "${_main_files}/vectors.vti" --arrays f1,f2)
  _fibersurfaces_main_refusal(RefusePolyDataXML "holds a vtkPolyData, not image data"
    --input "${_main_files}/sphere.vtp")
  _fibersurfaces_main_refusal(RefusePolyDataLegacy "holds a vtkPolyData, not image data"
    --input "${_main_files}/sphere.vtk")
  _fibersurfaces_main_refusal(RefuseGarbageXML "is not a VTK XML data file"
    --input "${_main_files}/garbage.vti")
  _fibersurfaces_main_refusal(RefuseGarbageLegacy "cannot read '${_main_files}/garbage.vtk' as a legacy VTK file"
    --input "${_main_files}/garbage.vtk")
  _fibersurfaces_main_refusal(RefuseGarbageMetaImage "is not a MetaImage file"
    --input "${_main_files}/garbage.mha")
  _fibersurfaces_main_refusal(RefuseGarbageNrrd "is not a NRRD file"
    --input "${_main_files}/garbage.nrrd")
  _fibersurfaces_main_refusal(RefuseTruncatedXML "cannot read '${_main_files}/truncated.vti' as VTK XML data: Error parsing XML"
    --input "${_main_files}/truncated.vti")
  _fibersurfaces_main_refusal(RefuseMissingFile "there is no file '${_main_files}/absent.vti'"
    --input "${_main_files}/absent.vti")
  _fibersurfaces_main_refusal(RefuseUnknownFormat "unknown file type '.png'%3B readable image formats: .vti"
    --input "${_main_baselines}/MainHistogramPrism.png")
  _fibersurfaces_main_refusal(RefuseThreeInputs "--input is given 3 times"
    --input "${_main_files}/volume.vti" --input "${_main_files}/volume.vti"
    --input "${_main_files}/volume.vti")

  # --polygon: each malformed polygon gets its own message (%3B is ';', which CMake would split
  # at; the driver puts it back).
  foreach (_case IN ITEMS
      "MissingValue|1,2%3B3|vertex 2 '3' is not 'value1,value2' with two finite numbers"
      "NotANumber|a,b%3B1,2%3B3,4|vertex 1 'a,b' is not 'value1,value2'"
      "NotFinite|nan,1%3B0,0%3B1,0|vertex 1 'nan,1' is not 'value1,value2' with two finite numbers"
      "ThreeValues|1,2,3%3B4,5%3B6,7|vertex 1 '1,2,3' is not 'value1,value2'"
      "TwoVertices|0,0%3B1,1|a polygon needs at least 3 vertices \"x,y%3Bx,y%3Bx,y\", this has 2"
      "Empty| |the polygon is empty"
      "Repeated|1,2%3B1,2%3B1,2|cannot be drawn: a closed polygon needs at least 3 distinct vertices"
      "ZeroArea|0,0%3B1,1%3B2,2|cannot be drawn: a closed polygon has zero area")
    string(REPLACE "|" ";" _case "${_case}")
    list(GET _case 0 _what)
    list(GET _case 1 _polygon)
    list(GET _case 2 _message)
    _fibersurfaces_main_refusal(PolygonError-${_what} "${_message}"
      --input "${_main_files}/volume.vti" --polygon "${_polygon}")
  endforeach ()
  _fibersurfaces_main_refusal(PolygonsAndPolygon "either as --polygons FILE or as --polygon, not both"
    --input "${_main_files}/volume.vti" --polygons "${_main_data}/Prism.fsp" --polygon "0,0%3B1,0%3B1,1")
  _fibersurfaces_main_refusal(UnknownOption "unknown option '--inptu' (did you mean --input?)"
    --inptu "${_main_files}/volume.vti")

  # The Isabel pair (wind speed at time steps 30 and 31) with the benchmark's polygons.
  set(_main_isabel --input "${_main_shared}/isabel_30.vti" --input "${_main_shared}/isabel_31.vti")
  set(_main_skip_isabel --skip-unless "${_main_shared}/isabel_30.vti"
    --skip-unless "${_main_shared}/isabel_31.vti")
  # Measured at 240x200: reruns 0 %; the vertex (6, 10) moved by 2 m/s (2.5 % of the range)
  # 2.4 % of the pixels changed; vertices in the sparse high-speed corner (50, 54), (70, 45)
  # moved by 4 m/s 0.02-0.03 % (they bound few points).
  _fibersurfaces_main_test(Isabel ""
    ${_main_skip_isabel}
    "--expect-text=field 1: 'velocityMag (isabel_30.vti)'"
    "--expect-text=field 2: 'velocityMag (isabel_31.vti)'"
    -- ${_main_isabel} --polygons "${_main_data}/IsabelSpeedChange.fsp" --size 240x200
       --output "${_main_out}/Isabel.png"
       --compare "${_main_baselines}/MainIsabelSpeedChange.png" ${_main_surface_compare})
  _fibersurfaces_main_test(IsabelMovedVertexFails ""
    ${_main_skip_isabel}
    --move-vertex "${_main_data}/IsabelSpeedChange.fsp" "${_main_out}/IsabelMoved.fsp" "6 10" "6 12"
    --expect-exit 1 "--expect-text=Image comparison FAILED"
    -- ${_main_isabel} --polygons "${_main_out}/IsabelMoved.fsp" --size 240x200
       --output "${_main_out}/IsabelMoved.png"
       --compare "${_main_baselines}/MainIsabelSpeedChange.png" ${_main_surface_compare})
  # The default box on the real pair (the representation draws the same box: checked by
  # rendering both in pvpython, 0 pixels apart), printed so that it can be passed back.
  _fibersurfaces_main_test(IsabelDefaultPolygon ""
    ${_main_skip_isabel}
    --round-trip
    "--expect-text=--polygon \"2.458106539427841,2.3926666899517017%3B17.206745775994886,2.3926666899517017%3B17.206745775994886,16.74866682966191%3B2.458106539427841,16.74866682966191\""
    -- ${_main_isabel} --size 160x128 --output "${_main_out}/IsabelDefault.png")
  # The histogram of the pair with the polygons, axes titled with the arrays and files.
  _fibersurfaces_main_test(IsabelHistogram ""
    ${_main_skip_isabel}
    -- ${_main_isabel} --histogram --bins 128 --polygons "${_main_data}/IsabelSpeedChange.fsp"
       --size 600x450 --output "${_main_out}/IsabelHistogram.png"
       --compare "${_main_baselines}/MainIsabelHistogram.png"
       --threshold ${_fibersurfaces_histogram_image_threshold})
  # The histogram tolerance fails when a polygon vertex moves by 0.1 data units.
  _fibersurfaces_main_test(HistogramMovedVertexFails ""
    --move-vertex "${_main_data}/Prism.fsp" "${_main_out}/PrismMoved.fsp" "0.2 0.0" "0.3 0.0"
    --expect-exit 1 "--expect-text=Image comparison FAILED"
    -- --histogram --preset Prism --dims 32 --bins 32 --size 400x400
       --polygons "${_main_out}/PrismMoved.fsp"
       --output "${_main_out}/HistogramMovedVertex.png"
       --compare "${_main_baselines}/MainHistogramPrism.png"
       --threshold ${_fibersurfaces_histogram_image_threshold})
endif ()
# FiberPolygonEditorDemo: the polygon editor beside the fiber surfaces of a Fiber Test
# Volume, to try by hand (build/bin/FiberPolygonEditorDemo). CI builds it and runs its
# offscreen --smoke mode once (Editor.DemoSmoke).
set(_fibersurfaces_editor_demo_modules
  VTK::ChartsCore
  VTK::CommonCore
  VTK::IOImage
  VTK::InteractionStyle
  VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::RenderingUI
  VTK::RenderingVolumeOpenGL2
  VTK::ViewsContext2D)
add_executable(FiberPolygonEditorDemo FiberPolygonEditorDemo.cxx)
target_link_libraries(FiberPolygonEditorDemo PRIVATE
  FiberSurfaces::Editor
  FiberSurfaces::Filters
  FiberSurfaces::Mapper
  ${_fibersurfaces_editor_demo_modules})
vtk_module_autoinit(TARGETS FiberPolygonEditorDemo
  MODULES ${_fibersurfaces_editor_demo_modules})

if (FIBERSURFACES_BUILD_TESTING)
  add_test(NAME Editor.DemoSmoke
    COMMAND FiberPolygonEditorDemo --preset Revolution --dims 24 --bins 64
      --smoke "${CMAKE_CURRENT_BINARY_DIR}/EditorDemo")
  set_tests_properties(Editor.DemoSmoke PROPERTIES
    TIMEOUT 120
    RUN_SERIAL TRUE
    LABELS "editor;rendering")
endif ()
