// Hemisphere AO (Medium) composited on the Stanford bunny from ../shared/data.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestHemisphereBunny(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> bunny = PostFXTest::ReadDataMesh(argc, argv, "meshes/bunny.ply");
  if (!bunny)
  {
    return 1;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildMeshScene(renderer, bunny));
  ao->SetMethodToHemisphere();
  ao->SetQuality(vtkPostFXSSAOPass::Medium);
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
