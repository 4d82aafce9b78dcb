// Hemisphere AO (Medium) composited on the Stanford bunny from ../shared/data.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

#include <string>

int TestHemisphereBunny(int argc, char* argv[])
{
  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  const std::string path = std::string(testing->GetDataRoot()) + "/meshes/bunny.ply";
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
  {
    std::cerr << "cannot read " << path << "\n";
    return 1;
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildMeshScene(renderer, reader->GetOutput()));
  ao->SetMethodToHemisphere();
  ao->SetQuality(vtkPostFXSSAOPass::Medium);
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
