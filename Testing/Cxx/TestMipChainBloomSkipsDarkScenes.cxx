// With nothing above the threshold the GPU skips the blur chain (occlusion
// query + conditional rendering), and the skip is observable; with one bright
// area it is not skipped. The image is the same as without bloom when skipped.
#include "PostFXBloomTest.h"

int TestMipChainBloomSkipsDarkScenes(int, char*[])
{
  const int size = 96;
  bool ok = true;
  int errors = 0;
  {
    vtkNew<PostFXTest::PatternPass> dim;
    dim->Background[0] = dim->Background[1] = dim->Background[2] = 0.8f; // below 1 - knee
    vtkNew<vtkPostFXBloomPass> bloom;
    std::vector<float> hdr = PostFXTest::BloomPatternHDR(
      dim, size, [](vtkPostFXBloomPass* b) { b->SetKnee(0.1); }, errors, bloom);
    std::cout << "dim scene: " << bloom->GetNumberOfSkippedChains() << " of "
              << bloom->GetNumberOfCountedChains() << " chains skipped, pixel " << hdr[1] << "\n";
    ok &= PostFXTest::Check(bloom->GetNumberOfCountedChains() == 1, "one frame counted");
    ok &= PostFXTest::Check(bloom->GetNumberOfSkippedChains() == 1, "dim frame skipped the chain");
    ok &=
      PostFXTest::Check(std::abs(hdr[1] - 0.8f) < 1e-3, "skipped frame shows the scene unchanged");
  }
  {
    vtkNew<PostFXTest::PatternPass> bright;
    bright->PixelX = 10;
    bright->PixelY = 10;
    bright->PixelValue = 5.f;
    vtkNew<vtkPostFXBloomPass> bloom;
    PostFXTest::BloomPatternHDR(
      bright, size, [](vtkPostFXBloomPass*) {}, errors, bloom);
    std::cout << "bright pixel: " << bloom->GetNumberOfSkippedChains() << " of "
              << bloom->GetNumberOfCountedChains() << " chains skipped\n";
    ok &= PostFXTest::Check(bloom->GetNumberOfSkippedChains() == 0, "bright frame ran the chain");
  }
  ok &= PostFXTest::Check(errors == 0, "no GL error");
  return ok ? 0 : 1;
}
