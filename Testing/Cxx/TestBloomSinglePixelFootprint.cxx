// One HDR pixel on black, tap spacing = one texel: the seed's 8 x 6 kernel
// (rows i = -4..3, columns j = -3..2) lights exactly the 48 pixels p with
// p + (j, i) = the bright pixel, i.e. x in [bx-2, bx+3], y in [by-3, by+4].
#include "PostFXBloomTest.h"

int TestBloomSinglePixelFootprint(int, char*[])
{
  const int size = 64, bx = 30, by = 25;
  vtkNew<PostFXTest::PatternPass> pattern;
  pattern->PixelX = bx;
  pattern->PixelY = by;
  pattern->PixelValue = 16.f; // sum = 0.25 * 16 = 4 -> 0.012 * 16 = 0.192 on black
  int errors = 0;
  vtkSmartPointer<vtkImageData> pixels =
    PostFXTest::BloomPattern(pattern, size, 1.0 / size, errors);

  bool ok = true;
  int lit = 0, litOutside = 0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const double value = PostFXTest::Pixel(pixels, x, y, 1);
      const bool inside = x >= bx - 2 && x <= bx + 3 && y >= by - 3 && y <= by + 4;
      if (value > 0.0)
      {
        ++lit;
        litOutside += inside ? 0 : 1;
      }
      else if (inside)
      {
        std::cerr << "pixel " << x << "," << y << " inside the footprint is dark\n";
        ok = false;
      }
      // Neighbours (not the bright pixel) get exactly 0.012 * 4^2.
      if (inside && !(x == bx && y == by) && std::abs(value - 0.192) > 1.5 / 255)
      {
        std::cerr << "pixel " << x << "," << y << " = " << value << ", expected 0.192\n";
        ok = false;
      }
    }
  }
  std::cout << "lit pixels: " << lit << " (" << litOutside << " outside the footprint)\n";
  ok &= PostFXTest::Check(lit == 48 && litOutside == 0, "exactly the 8 x 6 footprint is lit");
  ok &= PostFXTest::Check(errors == 0, "no GL error");
  return ok ? 0 : 1;
}
