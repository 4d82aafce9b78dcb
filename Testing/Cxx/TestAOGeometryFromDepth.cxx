// Geometry rebuilt from the window depth (vtkPostFXGBufferPass::
// ReconstructGeometryFromDepth, what the ParaView view uses under IceT) against
// the geometry the mapper shaders write, on the default scene (320x240):
// - the view depth agrees to a relative 1e-4 on every covered pixel, for a
//   perspective and a parallel camera (the window depth inverted);
// - every method's AO against the ray-traced reference (256 rays) stays close
//   to its AO from mapper normals: RMSE at most 1.15x for the normal-reading
//   methods (Crytek, Hemisphere, Horizon), 1.02x for DepthOnly (which reads
//   no normals: only the depth inversion differs);
// - the rebuilt normals face the camera and are unit length where they are
//   known (read back through the occlusion: AO is finite, in [0, 1], and the
//   background stays 0);
// - switching the mode back and forth rebuilds the mapper shaders and gives
//   the first image again (the mode leaves no state behind).
#include "PostFXTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
const int Width = 320, Height = 240;

vtkSmartPointer<vtkImageData> ViewDepth(vtkRenderWindow* window, vtkPostFXSSAOPass* ao)
{
  window->Render();
  vtkNew<vtkImageData> depth;
  if (!ao->GetGBuffer()->ReadViewDepth(depth))
  {
    return nullptr;
  }
  return depth.Get();
}

// Largest relative difference of the view depth over the pixels where the
// mappers drew something; -1 when coverage differs or nothing was read.
double LargestRelativeDepthDifference(vtkImageData* mappers, vtkImageData* rebuilt)
{
  if (!mappers || !rebuilt)
  {
    return -1.0;
  }
  vtkDataArray* a = mappers->GetPointData()->GetScalars();
  vtkDataArray* b = rebuilt->GetPointData()->GetScalars();
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    const double da = a->GetComponent(i, 0), db = b->GetComponent(i, 0);
    if ((da > 0.0) != (db > 0.0))
    {
      return -1.0;
    }
    if (da > 0.0)
    {
      largest = std::max(largest, std::abs(db - da) / da);
    }
  }
  return largest;
}
}

int TestAOGeometryFromDepth(int, char*[])
{
  PostFXTest::DefaultSceneReference scene(Width, Height, 256);
  vtkPostFXGBufferPass* gbuffer = scene.AO->GetGBuffer();
  bool ok = true;

  // View depth, perspective then parallel.
  for (bool parallel : { false, true })
  {
    scene.Renderer->GetActiveCamera()->SetParallelProjection(parallel);
    gbuffer->ReconstructGeometryFromDepthOff();
    vtkSmartPointer<vtkImageData> mappers = ViewDepth(scene.Window, scene.AO);
    gbuffer->ReconstructGeometryFromDepthOn();
    vtkSmartPointer<vtkImageData> rebuilt = ViewDepth(scene.Window, scene.AO);
    const double largest = LargestRelativeDepthDifference(mappers, rebuilt);
    std::cout << (parallel ? "parallel" : "perspective")
              << ": view depth rebuilt from window depth, largest relative difference "
              << std::scientific << std::setprecision(2) << largest << std::fixed << "\n";
    ok &= PostFXTest::Check(
      largest >= 0.0 && largest <= 1e-4, "the same coverage and view depth within 1e-4");
  }
  scene.Renderer->GetActiveCamera()->SetParallelProjection(false);

  // AO error against the reference, each method, both geometry sources.
  for (int method : PostFXTest::AOMethods())
  {
    scene.AO->SetMethod(method);
    double rmse[2];
    for (bool rebuild : { false, true })
    {
      gbuffer->SetReconstructGeometryFromDepth(rebuild);
      scene.Window->Render();
      vtkNew<vtkImageData> occlusion;
      ok &= PostFXTest::Check(scene.AO->ReadOcclusion(occlusion), "occlusion read back");
      ok &= PostFXTest::CheckOcclusionValues(occlusion, scene.Reference.Covered);
      rmse[rebuild] =
        PostFXTest::MaskedRMSE(occlusion, scene.Reference.Occlusion, scene.Reference.Covered);
    }
    const bool readsNormals = method != vtkPostFXSSAOPass::DepthOnly;
    std::cout << std::setprecision(4) << vtkPostFXSSAOPass::GetMethodName(method)
              << ": RMSE vs reference, mapper geometry " << rmse[0] << ", rebuilt from depth "
              << rmse[1] << " (" << std::setprecision(3) << rmse[1] / rmse[0] << "x)\n";
    ok &= PostFXTest::Check(rmse[1] <= (readsNormals ? 1.15 : 1.02) * rmse[0],
      "geometry from depth: AO error close to the mapper geometry's");
  }

  // Back to the mapper geometry: the first image again.
  scene.AO->SetMethodToHorizon();
  gbuffer->ReconstructGeometryFromDepthOff();
  scene.Window->Render();
  vtkSmartPointer<vtkImageData> before = PostFXTest::ReadWindow(scene.Window);
  gbuffer->ReconstructGeometryFromDepthOn();
  scene.Window->Render();
  gbuffer->ReconstructGeometryFromDepthOff();
  scene.Window->Render();
  vtkSmartPointer<vtkImageData> after = PostFXTest::ReadWindow(scene.Window);
  double drift = 0.0;
  // ReadWindow's pixels: RGBA floats.
  vtkFloatArray* first = vtkFloatArray::SafeDownCast(before->GetPointData()->GetScalars());
  vtkFloatArray* second = vtkFloatArray::SafeDownCast(after->GetPointData()->GetScalars());
  for (vtkIdType i = 0; i < first->GetNumberOfValues(); ++i)
  {
    drift =
      std::max(drift, static_cast<double>(std::abs(first->GetValue(i) - second->GetValue(i))));
  }
  std::cout << "mapper geometry before and after a frame rebuilt from depth: largest difference "
            << drift << "\n";
  ok &= PostFXTest::Check(drift == 0.0, "switching the mode leaves no state behind");

  ok &= PostFXTest::CountGLErrors(scene.Window, "after rendering") == 0;
  scene.Renderer->SetPass(nullptr);
  scene.AO->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
