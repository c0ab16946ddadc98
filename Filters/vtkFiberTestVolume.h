// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkFiberTestVolume
 * @brief Source of analytic bivariate volumes with known fiber surfaces ("Fiber Test Volume").
 *
 * Samples a preset of FiberTestFunctions.h on a Dimensions grid spanning the world box
 * [-1, 1]^3 (an axis of one point sits at 0), into point arrays "f1" and "f2" of
 * OutputScalarType (float by default, double on request). Honours the requested update
 * extent, so each MPI rank generates only its piece. GetDefaultPolygons() fills a polygon
 * set with the preset's defaults from Data/.
 */
#ifndef vtkFiberTestVolume_h
#define vtkFiberTestVolume_h

#include "FiberSurfacesFiltersModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkFiberPolygonSet;

class FIBERSURFACESFILTERS_EXPORT vtkFiberTestVolume : public vtkImageAlgorithm
{
public:
  static vtkFiberTestVolume* New();
  vtkTypeMacro(vtkFiberTestVolume, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Presets
  {
    PRISM = 0,
    REVOLUTION,
    SPHERE_PLANE,
    MOLECULAR_ORBITAL,
    MARSCHNER_LOBB,
    TURBULENCE
  };

  ///@{
  /// Which analytic pair to sample (default MOLECULAR_ORBITAL).
  vtkSetClampMacro(Preset, int, PRISM, TURBULENCE);
  vtkGetMacro(Preset, int);
  void SetPresetToPrism() { this->SetPreset(PRISM); }
  void SetPresetToRevolution() { this->SetPreset(REVOLUTION); }
  void SetPresetToSpherePlane() { this->SetPreset(SPHERE_PLANE); }
  void SetPresetToMolecularOrbital() { this->SetPreset(MOLECULAR_ORBITAL); }
  void SetPresetToMarschnerLobb() { this->SetPreset(MARSCHNER_LOBB); }
  void SetPresetToTurbulence() { this->SetPreset(TURBULENCE); }
  /// Sets the preset by display name ("Sphere-Plane", ...); false if unknown.
  bool SetPresetByName(const char* name);
  const char* GetPresetName();
  ///@}

  ///@{
  /// Grid points per axis (default 64^3; each at least 1).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// VTK_FLOAT (default) or VTK_DOUBLE.
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  ///@}

  /// Replaces the contents of `polygons` with this preset's default polygon set.
  void GetDefaultPolygons(vtkFiberPolygonSet* polygons);

protected:
  vtkFiberTestVolume();
  ~vtkFiberTestVolume() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, on the preferred vtkSMPTools backend (FiberThreads.h).
  int RequestDataOnPreferredBackend(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector);

private:
  vtkFiberTestVolume(const vtkFiberTestVolume&) = delete;
  void operator=(const vtkFiberTestVolume&) = delete;

  void GetGeometry(double origin[3], double spacing[3]) const;

  int Preset = MOLECULAR_ORBITAL;
  int Dimensions[3] = { 64, 64, 64 };
  int OutputScalarType;
};

#endif
