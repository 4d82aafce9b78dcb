// Passes after PostFX depth-test against the scene: the window's depth buffer
// after SSAO (and after bloom over SSAO) equals the depth of the plain render.
#include "PostFXTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>

namespace
{
vtkSmartPointer<vtkFloatArray> Depth(vtkRenderWindow* window)
{
  vtkNew<vtkFloatArray> depth;
  const int* size = window->GetSize();
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, depth);
  return depth;
}
}

int TestSSAOKeepsDepth(int, char*[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkPostFXSSAOPass* ao = scene.AO;
  vtkRenderStepsPass* steps = scene.Steps;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(ao);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);

  renderer->SetPass(steps);
  window->Render();
  vtkSmartPointer<vtkFloatArray> plain = Depth(window);

  bool ok = true;
  for (vtkRenderPass* top : { static_cast<vtkRenderPass*>(ao), static_cast<vtkRenderPass*>(bloom) })
  {
    renderer->SetPass(top);
    window->Render();
    vtkSmartPointer<vtkFloatArray> after = Depth(window);
    double worst = 0.0;
    int covered = 0;
    for (vtkIdType i = 0; i < plain->GetNumberOfTuples(); ++i)
    {
      worst = std::max(worst, std::abs(double(plain->GetValue(i)) - after->GetValue(i)));
      covered += plain->GetValue(i) < 1.f ? 1 : 0;
    }
    std::cout << top->GetClassName() << ": largest depth difference " << worst << " over "
              << covered << " covered pixels\n";
    ok &= PostFXTest::Check(covered > 1000, "the scene covers the view");
    ok &= PostFXTest::Check(worst < 1e-6, "depth kept");
  }
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
