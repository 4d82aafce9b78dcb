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
};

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
