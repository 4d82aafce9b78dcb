// One hot pixel (1000, e.g. a specular glint) must not flash a halo: the
// anti-firefly extraction limits its contribution, so no pixel further than 2
// pixels away gains more than 0.02, while a broad bright area of far less
// light (TestMipChainBloomEnergy) blooms fully. A black image stays black.
#include "PostFXBloomTest.h"

#include <algorithm>
#include <cstdlib>

int TestMipChainBloomHotPixel(int, char*[])
{
  const int size = 128, hx = 64, hy = 64;
  bool ok = true;
  int errors = 0;
  {
    vtkNew<PostFXTest::PatternPass> pattern;
    pattern->PixelX = hx;
    pattern->PixelY = hy;
    pattern->PixelValue = 1000.f;
    std::vector<float> hdr = PostFXTest::BloomPatternHDR(
      pattern, size, [](vtkPostFXBloomPass*) {}, errors);
    double halo = 0.0;
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        if (std::abs(x - hx) > 2 || std::abs(y - hy) > 2)
        {
          halo = std::max(halo, static_cast<double>(hdr[4 * (y * size + x) + 1]));
        }
      }
    }
    std::cout << "hot pixel: brightest halo pixel " << halo << "\n";
    ok &= PostFXTest::Check(halo < 0.02, "no firefly halo");
    ok &= PostFXTest::Check(errors == 0, "no GL error");
  }
  {
    vtkNew<PostFXTest::PatternPass> black;
    std::vector<float> hdr = PostFXTest::BloomPatternHDR(
      black, size, [](vtkPostFXBloomPass*) {}, errors);
    const float brightest =
      *std::max_element(hdr.begin(), hdr.end(), [](float a, float b) { return a < b; });
    // Alpha is 1; look at color only.
    double maxColor = 0.0;
    for (size_t i = 0; i < hdr.size(); i += 4)
    {
      maxColor = std::max({ maxColor, double(hdr[i]), double(hdr[i + 1]), double(hdr[i + 2]) });
    }
    std::cout << "black image: brightest color " << maxColor << " (alpha max " << brightest
              << ")\n";
    ok &= PostFXTest::Check(maxColor == 0.0, "black stays black");
    ok &= PostFXTest::Check(errors == 0, "no GL error");
  }
  return ok ? 0 : 1;
}
