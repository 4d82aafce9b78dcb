// A MIP volume under SSAO: documented behaviour is no AO at all (a maximum
// along the ray has no surface) and one warning, with the volume drawn as
// without PostFX. The image shows it; the test also checks the warning count
// and that the occlusion read back is zero everywhere.
#include "PostFXVolumeTest.h"

#include "vtkCommand.h"
#include "vtkRenderWindow.h"

namespace
{
struct WarningCounter : public vtkCommand
{
  static WarningCounter* New() { return new WarningCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};
}

int TestVolumeMIPWithAO(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> image =
    PostFXTest::ReadDataVolume(argc, argv, "volumes/headsq/quarter.1");
  if (!image)
  {
    return 1;
  }
  std::string problem;
  vtkSmartPointer<vtkVolume> volume =
    PostFXDemo::MakeVolume(image, "bone", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND, problem);
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethod(vtkPostFXSSAOPass::Horizon);
  ao->SetRadius(PostFXDemo::BuildVolumeScene(renderer, volume, nullptr, 2, -1));
  ao->SetDelegatePass(steps);
  vtkNew<WarningCounter> warnings;
  ao->AddObserver(vtkCommand::WarningEvent, warnings);

  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 400, 300);
  renderer->SetPass(ao);
  window->Render();
  window->Render(); // a second frame must not warn again
  vtkNew<vtkImageData> occlusion;
  bool ok = PostFXTest::Check(ao->ReadOcclusion(occlusion), "occlusion read back");
  const PostFXTest::Statistics s = PostFXTest::Measure(occlusion, 0, 0, 399, 299);
  ok &= PostFXTest::Check(s.Max == 0.0 && s.NonFinite == 0, "no occlusion for a MIP volume");
  ok &= PostFXTest::Check(warnings->Count == 1, "exactly one warning");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  ok &= vtkRegressionTestImageThreshold(window, 0.05) == vtkTesting::PASSED;
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
