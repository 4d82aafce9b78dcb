// A uniform image of red r gets color + k (12 c)^2 where the 48 taps of 0.25
// sum to 12 c and k is the seed's coefficient for r's band: 0.012 below 0.3,
// 0.009 below 0.5, 0.0075 above.
#include "PostFXBloomTest.h"

int TestBloomBandCoefficients(int, char*[])
{
  struct Band
  {
    float Gray;
    double Coefficient;
  };
  const Band bands[] = { { 0.2f, 0.012 }, { 0.4f, 0.009 }, { 0.6f, 0.0075 } };
  bool ok = true;
  for (const Band& band : bands)
  {
    vtkNew<PostFXTest::PatternPass> pattern;
    pattern->Background[0] = pattern->Background[1] = pattern->Background[2] = band.Gray;
    int errors = 0;
    vtkSmartPointer<vtkImageData> pixels = PostFXTest::BloomPattern(pattern, 32, 0.0004, errors);
    const double sum = 12.0 * band.Gray;
    const double expected = band.Gray + band.Coefficient * sum * sum;
    const double measured = PostFXTest::Pixel(pixels, 16, 16, 0);
    std::cout << "gray " << band.Gray << ": expected " << expected << ", measured " << measured
              << "\n";
    // 8-bit window: half a step of quantisation plus one of rounding.
    ok &= PostFXTest::Check(std::abs(measured - expected) <= 1.5 / 255, "band coefficient");
    ok &= PostFXTest::Check(errors == 0, "no GL error");
  }
  return ok ? 0 : 1;
}
