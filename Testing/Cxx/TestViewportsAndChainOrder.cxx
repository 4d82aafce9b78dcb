// Two renderers side by side: the left one runs bloom under SSAO (the other
// chain order) in the AO-only view, the right one only clears to green. The
// AO must land inside the left viewport only; the right one stays green.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>

int TestViewportsAndChainOrder(int, char*[])
{
  vtkNew<vtkRenderer> left, right;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(0.0, 1.0, 0.0);
  PostFXTest::AddCreaseScene(left);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(steps);
  bloom->SetStrength(0.0); // pass-through: the test looks at the AO
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(bloom);
  ao->SetRadius(1.0);
  ao->SetOutputModeToOcclusionOnly();
  left->SetPass(ao);

  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(left, 320, 160);
  window->AddRenderer(right);
  window->Render();
  vtkSmartPointer<vtkImageData> pixels = PostFXTest::ReadWindow(window);

  bool ok = true;
  // Right half: green everywhere, up to its first column.
  const double g = std::min(pixels->GetScalarComponentAsDouble(240, 80, 0, 1),
    pixels->GetScalarComponentAsDouble(160, 80, 0, 1));
  const double r = std::max(pixels->GetScalarComponentAsDouble(240, 80, 0, 0),
    pixels->GetScalarComponentAsDouble(160, 80, 0, 0));
  std::cout << "right viewport: r " << r << " g " << g << "\n";
  ok &= PostFXTest::Check(g > 0.99 && r < 0.01, "right viewport untouched (green background)");
  // Left half: AO-only gray; darker at the crease than on the open floor.
  vtkNew<vtkImageData> occlusion;
  ok &= PostFXTest::Check(ao->ReadOcclusion(occlusion), "occlusion read back");
  int dims[3];
  occlusion->GetDimensions(dims);
  ok &= PostFXTest::Check(dims[0] == 160 && dims[1] == 160, "AO buffer is the viewport's size");
  double minGray = 1.0;
  for (int y = 0; y < 160; ++y)
  {
    minGray = std::min(minGray, pixels->GetScalarComponentAsDouble(80, y, 0, 0));
  }
  const double openFloor = pixels->GetScalarComponentAsDouble(80, 5, 0, 0);
  std::cout << "left viewport: darkest " << minGray << ", open floor " << openFloor << "\n";
  ok &= PostFXTest::Check(openFloor > 0.98, "open floor white in the AO view");
  // Same bound as TestAOCreaseDarkerThanOpenFloor: the crease occludes > 0.05.
  ok &= PostFXTest::Check(minGray < openFloor - 0.05, "crease visible in the left viewport");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  left->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
