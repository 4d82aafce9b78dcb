/**
 * postfx-bench: AO error against the ray-traced reference (vtkPostFXReferenceAO),
 * on occlusion over the pixels the reference covers and the plain render lights.
 */
#ifndef PostFXBenchAccuracy_h
#define PostFXBenchAccuracy_h

#include "PostFXBenchScenes.h"
#include "PostFXBenchSettings.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPostFXImageError.h"
#include "vtkSmartPointer.h"

#include <vector>

class vtkDataArray;
class vtkRenderPass;
class vtkRenderWindow;

namespace PostFXBench
{
/** RGB(A) of the window as floats. */
vtkSmartPointer<vtkFloatArray> ReadColor(vtkRenderWindow* window);

/** A width x height image with `values` as its point scalars. */
vtkSmartPointer<vtkImageData> ScalarImage(int width, int height, vtkDataArray* values);

/** vtkSSAOPass has no AO output: occlusion = 1 - composite / plain on lit pixels. */
vtkSmartPointer<vtkFloatArray> OcclusionFromRatio(vtkFloatArray* composite, vtkFloatArray* plain);

// What a scene's AO is compared with: the ray-traced reference at the error
// size, the pixels compared, and the plain render (for vtkSSAOPass's ratio).
struct Comparison
{
  vtkSmartPointer<vtkImageData> Reference; // occlusion as scalars
  vtkSmartPointer<vtkImageData> Mask;
  vtkSmartPointer<vtkFloatArray> Plain;
  // Where the reference is smooth (noise_rms is measured there): every pixel of
  // the 7x7 window is compared, and the reference blurred by the 7x7 Gaussian
  // varies by at most SmoothRange over the window (docs/benchmarks/ao-accuracy.md).
  std::vector<unsigned char> Smooth;
  int Width = 0, Height = 0;
};

/** The largest range of the blurred reference over a 7x7 window that counts as smooth. */
constexpr double SmoothRange = 0.05;

/**
 * `image` (first component, width x height) blurred by the normalized 7x7
 * Gaussian of sigma 1.5 pixels; pixels nearer than 3 to the border keep their value.
 */
std::vector<double> Gaussian7x7(const std::vector<double>& image, int width, int height);

/**
 * noise_rms: the RMS of (AO minus its own 7x7 Gaussian blur) over the pixels
 * where the reference is smooth (Comparison::Smooth); NaN where none is.
 */
double NoiseRMS(vtkImageData* occlusion, const Comparison& c);

/**
 * The screen-space limit of the scene at the error size: the AO that
 * vtkPostFXScreenSpaceReferenceAO integrates, with `rays` rays, over the
 * G-buffer of a PostFX AO pass (view depth and normals) rendered from the
 * scene's camera, each patch solid `thickness` AO radii behind it (0: a
 * shell; with `layers` 2, solid back to the G-buffer's second depth layer,
 * `thickness` where nothing lies behind); the window must hold the scene's
 * renderer at the error size.
 */
vtkSmartPointer<vtkImageData> ScreenSpaceLimit(
  vtkRenderWindow* window, Scene& scene, vtkRenderPass* steps, int rays, double thickness,
  int layers = 1);

/**
 * Renders the scene plainly through `steps` (the window must hold the
 * scene's renderer, at the error size) and traces the reference with `rays`
 * rays per pixel.
 */
Comparison Compare(
  vtkRenderWindow* window, Scene& scene, vtkRenderPass* steps, const Settings& settings, int rays);

/** RMSE and SSIM of `occlusion` against the comparison's reference. */
vtkSmartPointer<vtkPostFXImageError> ErrorOf(vtkImageData* occlusion, const Comparison& c);
}

#endif
