/**
 * @file    vtkPostFXConstants.h
 * @brief   Internal: the tuned and inherited constants of the passes, one line each with its origin.
 *
 * Presets are (directions or slices, steps). "Nx k32" is the time budget the
 * preset search (postfx-bench --preset-search, docs/algorithms.md) gave each
 * preset, as a multiple of vtkSSAOPass with kernel size 32 on the same frame.
 * Not installed, not wrapped.
 */
#ifndef vtkPostFXConstants_h
#define vtkPostFXConstants_h

namespace vtkPostFXConstants
{
// The seed (docs/algorithms.md): 16 samples for Crytek and DepthOnly at every quality.
constexpr int SeedSamples = 16;
// The seed's tiled random-vector map: 4x4 texels, from a fixed seed (reproducible frames).
constexpr int RandomMapSize = 4;
constexpr unsigned int RandomMapSeed = 20170120u;

constexpr int HemisphereLow[2] = { 4, 2 };    // preset search, 0.85x k32
constexpr int HemisphereMedium[2] = { 4, 3 }; // preset search, 0.9x k32
constexpr int HemisphereHigh[2] = { 4, 6 };   // preset search, 0.95x k32
constexpr int HemisphereUltra[2] = { 8, 8 };  // preset search, 2x k32
constexpr int HorizonLow[2] = { 2, 2 };       // preset search, 0.85x k32
constexpr int HorizonMedium[2] = { 1, 6 };    // preset search, 0.9x k32
constexpr int HorizonHigh[2] = { 2, 6 };      // preset search, 0.95x k32
constexpr int HorizonUltra[2] = { 3, 16 };    // preset search, 2x k32

// Samples fade out over the last 20% of the radius: no halo at its edge (docs/algorithms.md).
constexpr double RadiusFalloff = 0.2;

// Temporal AO: the history's default weight, about 10 frames' worth (docs/algorithms.md, "Temporal AO").
constexpr double TemporalFeedback = 0.9;
// Temporal AO: history farther than 0.1 radius + 0.5% of the depth from the expected depth is
// another surface (camera-path bench: 0.25 R + 2% let the meshes' disocclusions through).
constexpr double TemporalDepthToleranceRadii = 0.1;
constexpr double TemporalDepthToleranceRelative = 0.005;

// Bloom's brightness test reads one pixel per 4x4 block (docs/benchmarks/profiles.md).
constexpr int BrightnessTestBlock = 4;
// The luminance bound must stay below 0.999x the knee's start: margin for the GPU's rounding.
constexpr double LuminanceBoundMargin = 0.999;
}

#endif
// VTK-HeaderTest-Exclude: vtkPostFXConstants.h
