// Nothing is rebuilt per frame that did not change: over ten frames of the full
// chain (MipChain bloom over Crytek AO) no shader is rebuilt and no target is
// created or resized after the first frame; a resize only resizes; changing the
// AO method rebuilds just the AO shader.
#include "PostFXTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int TestNothingRebuiltPerFrame(int, char*[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkPostFXSSAOPass* ao = scene.AO;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(ao);
  renderer->SetPass(bloom);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);

  struct Counts
  {
    int AOBuilds, BloomBuilds, Creations, Resizes, BloomGBufferCreations;
    bool operator==(const Counts& o) const
    {
      return AOBuilds == o.AOBuilds && BloomBuilds == o.BloomBuilds && Creations == o.Creations &&
        Resizes == o.Resizes && BloomGBufferCreations == o.BloomGBufferCreations;
    }
  };
  auto counts = [&]() {
    return Counts{ ao->GetStatistics().ShaderBuilds, bloom->GetStatistics().ShaderBuilds,
      ao->GetGBuffer()->GetStatistics().TargetCreations +
        bloom->GetGBuffer()->GetStatistics().TargetCreations,
      ao->GetGBuffer()->GetStatistics().TargetResizes,
      bloom->GetGBuffer()->GetStatistics().TargetCreations };
  };
  auto print = [](const char* when, const Counts& c) {
    std::cout << when << ": AO shaders " << c.AOBuilds << ", bloom shaders " << c.BloomBuilds
              << ", targets created " << c.Creations << ", AO G-buffer resizes " << c.Resizes
              << "\n";
  };

  bool ok = true;
  window->Render();
  const Counts first = counts();
  print("after frame 1", first);
  for (int frame = 2; frame <= 10; ++frame)
  {
    renderer->GetActiveCamera()->Azimuth(3); // a moving camera: AO recomputed, nothing rebuilt
    window->Render();
  }
  const Counts tenth = counts();
  print("after frame 10", tenth);
  ok &= PostFXTest::Check(tenth == first, "no rebuild over ten frames");

  window->SetSize(200, 140);
  window->Render();
  const Counts resized = counts();
  print("after a resize", resized);
  ok &= PostFXTest::Check(resized.AOBuilds == first.AOBuilds &&
      resized.BloomBuilds == first.BloomBuilds && resized.Creations == first.Creations,
    "a resize rebuilds nothing");
  ok &= PostFXTest::Check(resized.Resizes == first.Resizes + 1, "a resize resizes once");

  ao->SetMethodToDepthOnly();
  window->Render();
  const Counts method = counts();
  print("after a method change", method);
  ok &=
    PostFXTest::Check(method.AOBuilds == first.AOBuilds + 1, "a method change rebuilds one shader");
  ok &= PostFXTest::Check(method.BloomBuilds == first.BloomBuilds, "bloom shaders untouched");

  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
