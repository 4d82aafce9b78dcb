// DepthOnly AO (the seed's other track) composited over the default scene.
#include "PostFXImageTest.h"

int TestDepthOnlyDefaultScene(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  scene.AO->SetMethodToDepthOnly();
  return PostFXTest::RunImageTest(argc, argv, scene.Renderer, scene.AO);
}
