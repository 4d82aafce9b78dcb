// The volume regression images share one set-up: a volume from Testing/Data
// with a transfer-function preset, framed by PostFXDemo::BuildVolumeScene,
// under Horizon AO (and optionally bloom), compared with its baseline.
#ifndef PostFXVolumeTest_h
#define PostFXVolumeTest_h

#include "PostFXImageTest.h"
#include "PostFXVolumeScene.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

namespace PostFXTest
{
struct VolumeImageTest
{
  std::string Data;            // relative to the data root
  std::string Preset = "bone"; // PostFXDemo::ApplyTransferFunction
  int BlendMode = vtkVolumeMapper::COMPOSITE_BLEND;
  int Up = 2, UpSign = 1; // PostFXDemo::BuildVolumeScene
  bool Iso = false;       // add the isosurface at IsoValue as a mesh
  double IsoValue = 0.0;
  bool Bloom = false;

  int Run(int argc, char* argv[]) const
  {
    vtkSmartPointer<vtkImageData> image = ReadDataVolume(argc, argv, this->Data);
    if (!image)
    {
      return 1;
    }
    std::string problem;
    vtkSmartPointer<vtkVolume> volume =
      PostFXDemo::MakeVolume(image, this->Preset, this->BlendMode, problem);
    if (!volume)
    {
      std::cerr << problem << "\n";
      return 1;
    }
    vtkSmartPointer<vtkPolyData> mesh =
      this->Iso ? PostFXDemo::Isosurface(image, this->IsoValue) : nullptr;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPostFXSSAOPass> ao;
    ao->SetMethod(vtkPostFXSSAOPass::Horizon);
    ao->SetRadius(PostFXDemo::BuildVolumeScene(renderer, volume, mesh, this->Up, this->UpSign));
    ao->SetDelegatePass(steps);
    vtkNew<vtkPostFXBloomPass> bloom;
    bloom->SetDelegatePass(ao);
    vtkRenderPass* top = this->Bloom ? static_cast<vtkRenderPass*>(bloom) : ao;
    return RunImageTest(argc, argv, renderer, top);
  }
};

// Most volume images set only the data, the preset and which way is up.
inline int RunVolumeImageTest(
  int argc, char* argv[], const std::string& data, const std::string& preset, int upSign)
{
  VolumeImageTest test;
  test.Data = data;
  test.Preset = preset;
  test.UpSign = upSign;
  return test.Run(argc, argv);
}
}

#endif
