// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FiberTestFunctions.h
 * @brief Analytic bivariate fields with known fiber surfaces (plain C++, no VTK types).
 *
 * Every preset is defined on the world box [-1, 1]^3 and can be evaluated anywhere, which
 * makes it the ground truth for accuracy tests (closed forms for Prism and Revolution, the
 * reference tracer on the analytic function for the others):
 *
 * | preset            | (f1, f2)                                       | fiber surface of P       |
 * |-------------------|------------------------------------------------|--------------------------|
 * | Prism             | (x, y)                                         | P extruded along z       |
 * | Revolution        | (sqrt(x^2 + y^2), z)                           | P revolved about z       |
 * | Sphere-Plane      | (x^2 + y^2 + z^2, x)                           | spherical shells x slabs |
 * | Molecular Orbital | two sums of signed Gaussians (HOMO/LUMO-like)  | smooth lobes             |
 * | Marschner-Lobb    | ML(x, y, z), ML(y, z, x) (alpha 0.25, fM 6)    | high-frequency ripples   |
 * | Turbulence        | two 5-octave fBm gradient-noise fields         | entropic, many pieces    |
 */
#ifndef FiberTestFunctions_h
#define FiberTestFunctions_h

#include "FiberSurfacesFiltersModule.h" // for export macro

#include <string>

namespace fibersurfaces
{
enum class TestPreset : int
{
  Prism = 0,
  Revolution = 1,
  SpherePlane = 2,
  MolecularOrbital = 3,
  MarschnerLobb = 4,
  Turbulence = 5
};
constexpr int NumberOfTestPresets = 6;

/// Display name ("Prism", "Revolution", "Sphere-Plane", "Molecular Orbital",
/// "Marschner-Lobb", "Turbulence").
FIBERSURFACESFILTERS_EXPORT const char* TestPresetName(TestPreset preset);
/// Accepts the display name or the enum spelling, case-insensitively; false if unknown.
FIBERSURFACESFILTERS_EXPORT bool TestPresetFromName(const std::string& name, TestPreset* preset);

/// (f1, f2) at world point p.
FIBERSURFACESFILTERS_EXPORT void EvaluateTestPreset(
  TestPreset preset, const double p[3], double f[2]);

/// The default control polygons (vtkFiberPolygonSet text form, data units), from Data/.
FIBERSURFACESFILTERS_EXPORT const char* TestPresetDefaultPolygons(TestPreset preset);
} // namespace fibersurfaces

#endif
