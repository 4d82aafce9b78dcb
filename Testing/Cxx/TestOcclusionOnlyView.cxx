// The AO-only debug view (white = unoccluded) of the default scene, Crytek.
#include "PostFXImageTest.h"

int TestOcclusionOnlyView(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  scene.AO->SetOutputModeToOcclusionOnly();
  return PostFXTest::RunImageTest(argc, argv, scene.Renderer, scene.AO);
}
