// With nothing above the threshold the GPU skips the blur chain (occlusion
// query + conditional rendering), and the skip is observable; with one bright
// area it is not skipped. The image is the same as without bloom when skipped.
// A bright pixel that appears near the corner of an odd-sized window, after a
// frame with nothing bright, is found and blooms. (Over a delegate that is not
// a PostFX effect every frame is extracted; the test alone, which runs over an
// effect after a dark frame, is checked by TestBloomFusedIntoAO and
// TestMipChainBloomSkipsCapture, which fail if it finds nothing.)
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
    std::cout << "dim scene: " << bloom->GetStatistics().SkippedChains << " of "
              << bloom->GetStatistics().CountedChains << " chains skipped, pixel " << hdr[1] << "\n";
    ok &= PostFXTest::Check(bloom->GetStatistics().CountedChains == 1, "one frame counted");
    ok &= PostFXTest::Check(bloom->GetStatistics().SkippedChains == 1, "dim frame skipped the chain");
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
    std::cout << "bright pixel: " << bloom->GetStatistics().SkippedChains << " of "
              << bloom->GetStatistics().CountedChains << " chains skipped\n";
    ok &= PostFXTest::Check(bloom->GetStatistics().SkippedChains == 0, "bright frame ran the chain");
  }
  {
    const int odd = 97;
    vtkNew<PostFXTest::PatternPass> pattern;
    pattern->Background[0] = pattern->Background[1] = pattern->Background[2] = 0.2f;
    vtkNew<vtkRenderer> renderer;
    vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, odd, odd);
    vtkNew<vtkPostFXBloomPass> bloom;
    bloom->SetDelegatePass(pattern);
    renderer->SetPass(bloom);
    window->Render(); // nothing bright, found by the extraction
    bloom->CollectStatistics();
    vtkSmartPointer<vtkImageData> before = PostFXTest::ReadWindow(window);
    pattern->PixelX = pattern->PixelY = odd - 2; // the last 2x2 block the chain covers
    pattern->PixelValue = 50.f;
    window->Render(); // the extraction finds the pixel
    bloom->CollectStatistics();
    const int skippedAfterTest = bloom->GetStatistics().SkippedChains;
    window->Render(); // blooms
    bloom->CollectStatistics();
    vtkSmartPointer<vtkImageData> after = PostFXTest::ReadWindow(window);
    // A pixel a few texels from the bright one, unchanged by the pattern itself.
    const double glowBefore = PostFXTest::Pixel(before, odd - 6, odd - 6, 1);
    const double glowAfter = PostFXTest::Pixel(after, odd - 6, odd - 6, 1);
    std::cout << "corner pixel after a dark frame: skipped " << skippedAfterTest << " of 2, glow "
              << glowBefore << " -> " << glowAfter << "\n";
    ok &= PostFXTest::Check(skippedAfterTest == 1, "the bright pixel was found");
    ok &= PostFXTest::Check(glowAfter >= glowBefore + 1.0 / 255, "and the next frame blooms around it");
    errors += PostFXTest::CountGLErrors(window, "after the brightness test");
    renderer->SetPass(nullptr);
    bloom->ReleaseGraphicsResources(window);
  }
  ok &= PostFXTest::Check(errors == 0, "no GL error");
  return ok ? 0 : 1;
}
