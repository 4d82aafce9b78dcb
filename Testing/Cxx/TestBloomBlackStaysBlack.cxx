// The bloom of a black image is black: the seed adds sum^2 terms only.
#include "PostFXBloomTest.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

int TestBloomBlackStaysBlack(int, char*[])
{
  vtkNew<PostFXTest::PatternPass> pattern; // black, no bright pixel
  int errors = 0;
  vtkSmartPointer<vtkImageData> pixels = PostFXTest::BloomPattern(pattern, 64, 0.0004, errors);
  double maximum = 0.0;
  vtkDataArray* values = pixels->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      maximum = std::max(maximum, values->GetComponent(i, c));
    }
  }
  std::cout << "brightest channel after bloom: " << maximum << "\n";
  bool ok = PostFXTest::Check(maximum == 0.0, "black stays black");
  ok &= PostFXTest::Check(errors == 0, "no GL error");
  return ok ? 0 : 1;
}
