// Two perpendicular planes (a floor and a wall): occlusion on the floor must be
// clearly higher next to the crease than far from it, for every AO method, and
// every value must be finite and in [0, 1].
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iostream>

int TestAOCreaseDarkerThanOpenFloor(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  PostFXTest::AddCreaseScene(renderer);

  const int size = 200;
  PostFXTest::AOView view(renderer, size, size, 1.0);
  vtkRenderWindow* window = view.Window;
  vtkPostFXSSAOPass* ao = view.AO;

  // The crease: project the floor/wall line (y = 0, z = -2) to find its row.
  double crease[4] = { 0, 0, -2, 1 };
  renderer->SetWorldPoint(crease);
  window->Render();
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const int creaseRow = static_cast<int>(display[1]);

  bool ok = true;
  for (int method : PostFXTest::AOMethods())
  {
    vtkSmartPointer<vtkImageData> occlusion =
      PostFXTest::RenderOcclusion(window, ao, { method, false });
    if (!occlusion)
    {
      return 1;
    }
    // Floor rows just below the crease versus rows near the bottom of the image.
    PostFXTest::Statistics nearCrease =
      PostFXTest::Measure(occlusion, 60, creaseRow - 8, 140, creaseRow - 2);
    PostFXTest::Statistics openFloor = PostFXTest::Measure(occlusion, 60, 5, 140, 25);
    PostFXTest::Statistics all = PostFXTest::Measure(occlusion, 0, 0, size - 1, size - 1);
    std::cout << vtkPostFXSSAOPass::GetMethodName(method) << ": crease row " << creaseRow
              << ", near crease " << nearCrease.Mean << ", open floor " << openFloor.Mean
              << ", range [" << all.Min << ", " << all.Max << "]\n";
    ok &= PostFXTest::Check(all.NonFinite == 0, "all occlusion values finite");
    ok &= PostFXTest::Check(all.Min >= 0.0 && all.Max <= 1.0, "occlusion in [0, 1]");
    ok &= PostFXTest::Check(openFloor.Mean < 0.01, "open floor nearly unoccluded");
    ok &= PostFXTest::Check(nearCrease.Mean > 0.05, "crease clearly occluded");
    ok &=
      PostFXTest::Check(nearCrease.Mean > 5.0 * openFloor.Mean + 0.02, "crease darker than floor");
  }
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
