// The regression-image tests share one set-up: a scene, a pass chain, a
// window, one render, then vtkRegressionTestImageThreshold against
// Testing/Data/Baseline/<TestName>.png.
#ifndef PostFXImageTest_h
#define PostFXImageTest_h

#include "PostFXTestUtilities.h"

#include "PostFXDemoScene.h"

#include "vtkPolyData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"

#include <functional>

namespace PostFXTest
{
/**
 * Render `renderer` with `top` as its pass in a width x height window, compare
 * with the baseline named on the command line (-V), check for GL errors and
 * release the chain's resources. Returns a ctest exit code.
 */
inline int RunImageTest(int argc, char* argv[], vtkRenderer* renderer, vtkRenderPass* top,
  int width = 400, int height = 300, double threshold = 0.05)
{
  vtkSmartPointer<vtkRenderWindow> window = MakeWindow(renderer, width, height);
  renderer->SetPass(top);
  window->Render();
  const int errors = CountGLErrors(window, "after rendering");
  const int result = vtkRegressionTestImageThreshold(window, threshold);
  renderer->SetPass(nullptr);
  top->ReleaseGraphicsResources(window);
  return (result == vtkTesting::PASSED && errors == 0) ? 0 : 1;
}

/**
 * The AO-only view (white = open) of the default scene for one AO method and
 * quality preset (the preset matters for Hemisphere and Horizon only), at
 * full or half resolution.
 */
inline int RunDefaultSceneAOImageTest(
  int argc, char* argv[], int method, int quality, bool halfResolution = false)
{
  DefaultSceneWithAO scene;
  scene.AO->SetMethod(method);
  scene.AO->SetQuality(quality);
  scene.AO->SetHalfResolution(halfResolution);
  scene.AO->SetOutputModeToOcclusionOnly();
  return RunImageTest(argc, argv, scene.Renderer, scene.AO);
}

/**
 * The Stanford bunny from the data root (-D), AO composited, for one AO
 * method and quality preset.
 */
inline int RunBunnyAOImageTest(int argc, char* argv[], int method, int quality)
{
  vtkSmartPointer<vtkPolyData> bunny = ReadDataMesh(argc, argv, "meshes/bunny.ply");
  if (!bunny)
  {
    return 1;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildMeshScene(renderer, bunny));
  ao->SetMethod(method);
  ao->SetQuality(quality);
  ao->SetDelegatePass(steps);
  return RunImageTest(argc, argv, renderer, ao);
}
}

#endif
