// A plane facing the camera has nothing around it that could occlude: every AO
// method must leave it (mean < 0.01) unoccluded, with perspective and parallel
// projection, and every value must be finite and in [0, 1].
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>

int TestAOFacingPlaneUnoccluded(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  const double origin[3] = { -4, -4, 0 }, p1[3] = { 4, -4, 0 }, p2[3] = { -4, 4, 0 };
  renderer->AddActor(PostFXTest::MakePlane(origin, p1, p2));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);

  const int size = 128;
  PostFXTest::AOView view(renderer, size, size, 0.5);
  vtkRenderWindow* window = view.Window;
  vtkPostFXSSAOPass* ao = view.AO;

  bool ok = true;
  for (int parallel : { 0, 1 })
  {
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(3.0);
    renderer->ResetCameraClippingRange();
    for (int method : PostFXTest::AOMethods())
    {
      vtkSmartPointer<vtkImageData> occlusion =
        PostFXTest::RenderOcclusion(window, ao, { method, false });
      if (!occlusion)
      {
        return 1;
      }
      // The plane covers the whole view in both projections.
      PostFXTest::Statistics stats = PostFXTest::Measure(occlusion, 0, 0, size - 1, size - 1);
      std::cout << vtkPostFXSSAOPass::GetMethodName(method)
                << (parallel ? " parallel" : " perspective") << ": mean " << stats.Mean << ", max "
                << stats.Max << "\n";
      ok &= PostFXTest::Check(stats.Count == size * size, "plane covers the view");
      ok &= PostFXTest::Check(stats.NonFinite == 0, "finite occlusion");
      ok &= PostFXTest::Check(stats.Min >= 0.0 && stats.Max <= 1.0, "occlusion in [0, 1]");
      ok &= PostFXTest::Check(stats.Mean < 0.01, "facing plane unoccluded");
    }
  }
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
