// The MipChain spread is a fraction of the image: the light the bloom adds to
// the default scene at 400x300, averaged down 2x2, matches the light it adds
// at 200x150 (RMSE below 0.02 of display white, about 5 of 255 levels).
#include "PostFXDemoScene.h"
#include "PostFXTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <vector>

namespace
{
// Green channel of (bloomed - plain) at one size.
std::vector<double> AddedLight(int width, int height)
{
  vtkNew<vtkRenderer> renderer;
  PostFXDemo::BuildDefaultScene(renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(steps);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, width, height);
  vtkSmartPointer<vtkImageData> plain = PostFXTest::RenderWith(renderer, window, steps);
  vtkSmartPointer<vtkImageData> bloomed = PostFXTest::RenderWith(renderer, window, bloom);
  std::vector<double> added(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < added.size(); ++i)
  {
    added[i] = bloomed->GetPointData()->GetScalars()->GetComponent(i, 1) -
      plain->GetPointData()->GetScalars()->GetComponent(i, 1);
  }
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return added;
}
}

int TestMipChainBloomSameLookAtTwoSizes(int, char*[])
{
  const std::vector<double> small = AddedLight(200, 150);
  const std::vector<double> large = AddedLight(400, 300);
  double sumSquared = 0.0, maxSmall = 0.0;
  for (int y = 0; y < 150; ++y)
  {
    for (int x = 0; x < 200; ++x)
    {
      double averaged = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        averaged += 0.25 * large[(2 * y + k / 2) * 400 + 2 * x + k % 2];
      }
      const double d = averaged - small[y * 200 + x];
      sumSquared += d * d;
      maxSmall = std::max(maxSmall, small[y * 200 + x]);
    }
  }
  const double rmse = std::sqrt(sumSquared / (200 * 150));
  std::cout << "added light: RMSE between sizes " << rmse << ", brightest addition " << maxSmall
            << "\n";
  bool ok = PostFXTest::Check(maxSmall > 0.1, "the bloom adds visible light");
  ok &= PostFXTest::Check(rmse < 0.02, "same look at both sizes");
  return ok ? 0 : 1;
}
