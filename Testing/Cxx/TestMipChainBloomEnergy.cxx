// MipChain bloom conserves energy: a 16x16 block of luminance 4 on black, with
// threshold 1 and a hard knee, passes 3 per pixel and channel through the
// threshold; the light the bloom adds over the whole image must equal
// Strength times that, within 3% (texel rounding at level edges; the block is
// aligned to the 2x2 extraction grid so the anti-firefly weights are exact).
#include "PostFXBloomTest.h"

#include <cmath>

int TestMipChainBloomEnergy(int, char*[])
{
  const int size = 128;
  vtkNew<PostFXTest::PatternPass> pattern;
  pattern->RectX = 56;
  pattern->RectY = 56;
  pattern->RectWidth = 16;
  pattern->RectHeight = 16;
  pattern->RectValue = 4.f;
  bool ok = true;
  for (double strength : { 1.0, 0.25 })
  {
    int errors = 0;
    std::vector<float> hdr = PostFXTest::BloomPatternHDR(
      pattern, size,
      [strength](vtkPostFXBloomPass* bloom) {
        bloom->SetThreshold(1.0);
        bloom->SetKnee(0.0);
        bloom->SetStrength(strength);
      },
      errors);
    double added = 0.0;
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        const bool inBlock = x >= 56 && x < 72 && y >= 56 && y < 72;
        added += hdr[4 * (y * size + x) + 1] - (inBlock ? 4.0 : 0.0);
      }
    }
    const double passed = 16 * 16 * 3.0;
    const double ratio = added / (strength * passed);
    std::cout << "strength " << strength << ": added " << added << ", expected "
              << strength * passed << " (ratio " << ratio << ")\n";
    ok &= PostFXTest::Check(std::abs(ratio - 1.0) < 0.03, "bloom adds Strength x passed light");
    ok &= PostFXTest::Check(errors == 0, "no GL error");
  }
  return ok ? 0 : 1;
}
