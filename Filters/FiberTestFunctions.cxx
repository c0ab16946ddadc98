// SPDX-License-Identifier: BSD-3-Clause
#include "FiberTestFunctions.h"

#include "FiberPolygonsMarschnerLobb.h"
#include "FiberPolygonsMolecularOrbital.h"
#include "FiberPolygonsPrism.h"
#include "FiberPolygonsRevolution.h"
#include "FiberPolygonsSpherePlane.h"
#include "FiberPolygonsTurbulence.h"

#include <cctype>
#include <cmath>
#include <cstdint>

namespace fibersurfaces
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Marschner & Lobb (1994) test signal, alpha = 0.25, fM = 6, mapped to [0, 1].
double MarschnerLobb(double x, double y, double z)
{
  constexpr double alpha = 0.25;
  constexpr double fM = 6.0;
  const double r = std::sqrt(x * x + y * y);
  const double rho = std::cos(2.0 * Pi * fM * std::cos(Pi * r / 2.0));
  return (1.0 - std::sin(Pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha));
}

double Gaussian(const double p[3], double cx, double cy, double cz, double sigma2)
{
  const double dx = p[0] - cx, dy = p[1] - cy, dz = p[2] - cz;
  return std::exp(-(dx * dx + dy * dy + dz * dz) / sigma2);
}

/// Integer hash -> pseudo-random unit-ish gradient; deterministic on every platform.
void LatticeGradient(int ix, int iy, int iz, int seed, double g[3])
{
  std::uint32_t h = static_cast<std::uint32_t>(ix) * 73856093u ^
    static_cast<std::uint32_t>(iy) * 19349663u ^ static_cast<std::uint32_t>(iz) * 83492791u ^
    static_cast<std::uint32_t>(seed) * 2654435761u;
  for (int k = 0; k < 3; ++k)
  {
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    g[k] = (h & 0xffffu) / 32767.5 - 1.0;
  }
}

double Fade(double t)
{
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

/// Perlin gradient noise, C2-smooth, roughly in [-1, 1].
double GradientNoise(double x, double y, double z, int seed)
{
  const int ix = static_cast<int>(std::floor(x));
  const int iy = static_cast<int>(std::floor(y));
  const int iz = static_cast<int>(std::floor(z));
  const double fx = x - ix, fy = y - iy, fz = z - iz;
  double sum = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    double g[3];
    LatticeGradient(ix + dx, iy + dy, iz + dz, seed, g);
    const double dot = g[0] * (fx - dx) + g[1] * (fy - dy) + g[2] * (fz - dz);
    const double w = (dx ? Fade(fx) : 1.0 - Fade(fx)) * (dy ? Fade(fy) : 1.0 - Fade(fy)) *
      (dz ? Fade(fz) : 1.0 - Fade(fz));
    sum += w * dot;
  }
  return sum;
}

/// Fractional Brownian motion: 5 octaves, lacunarity 2, gain 0.5.
double FractalNoise(const double p[3], int seed)
{
  double sum = 0.0, amplitude = 1.0, frequency = 2.0;
  for (int octave = 0; octave < 5; ++octave)
  {
    sum += amplitude *
      GradientNoise(
        p[0] * frequency + 17.3, p[1] * frequency + 5.1, p[2] * frequency + 9.7, seed + octave);
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return sum;
}

std::string Canonical(const std::string& name)
{
  std::string out;
  for (char c : name)
  {
    if (std::isalnum(static_cast<unsigned char>(c)))
    {
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return out;
}
}

const char* TestPresetName(TestPreset preset)
{
  switch (preset)
  {
    case TestPreset::Prism:
      return "Prism";
    case TestPreset::Revolution:
      return "Revolution";
    case TestPreset::SpherePlane:
      return "Sphere-Plane";
    case TestPreset::MolecularOrbital:
      return "Molecular Orbital";
    case TestPreset::MarschnerLobb:
      return "Marschner-Lobb";
    case TestPreset::Turbulence:
      return "Turbulence";
  }
  return "Unknown";
}

bool TestPresetFromName(const std::string& name, TestPreset* preset)
{
  const std::string wanted = Canonical(name);
  for (int i = 0; i < NumberOfTestPresets; ++i)
  {
    if (Canonical(TestPresetName(static_cast<TestPreset>(i))) == wanted)
    {
      *preset = static_cast<TestPreset>(i);
      return true;
    }
  }
  return false;
}

void EvaluateTestPreset(TestPreset preset, const double p[3], double f[2])
{
  switch (preset)
  {
    case TestPreset::Prism:
      f[0] = p[0];
      f[1] = p[1];
      return;
    case TestPreset::Revolution:
      f[0] = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      f[1] = p[2];
      return;
    case TestPreset::SpherePlane:
      f[0] = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
      f[1] = p[0];
      return;
    case TestPreset::MolecularOrbital:
      // A p_z-like orbital with a small s admixture, and a d-like orbital in the xy plane.
      f[0] = Gaussian(p, 0.0, 0.0, 0.45, 0.12) - Gaussian(p, 0.0, 0.0, -0.45, 0.12) +
        0.3 * Gaussian(p, 0.0, 0.0, 0.0, 0.25);
      f[1] = Gaussian(p, 0.45, 0.0, 0.0, 0.1) + Gaussian(p, -0.45, 0.0, 0.0, 0.1) -
        Gaussian(p, 0.0, 0.45, 0.0, 0.1) - Gaussian(p, 0.0, -0.45, 0.0, 0.1);
      return;
    case TestPreset::MarschnerLobb:
      f[0] = MarschnerLobb(p[0], p[1], p[2]);
      f[1] = MarschnerLobb(p[1], p[2], p[0]);
      return;
    case TestPreset::Turbulence:
      f[0] = FractalNoise(p, 11);
      f[1] = FractalNoise(p, 47);
      return;
  }
  f[0] = f[1] = 0.0;
}

const char* TestPresetDefaultPolygons(TestPreset preset)
{
  switch (preset)
  {
    case TestPreset::Prism:
      return FiberPolygonsPrism;
    case TestPreset::Revolution:
      return FiberPolygonsRevolution;
    case TestPreset::SpherePlane:
      return FiberPolygonsSpherePlane;
    case TestPreset::MolecularOrbital:
      return FiberPolygonsMolecularOrbital;
    case TestPreset::MarschnerLobb:
      return FiberPolygonsMarschnerLobb;
    case TestPreset::Turbulence:
      return FiberPolygonsTurbulence;
  }
  return "";
}
} // namespace fibersurfaces
