// Crytek AO composited over the default procedural scene.
#include "PostFXImageTest.h"

int TestCrytekDefaultScene(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  return PostFXTest::RunImageTest(argc, argv, scene.Renderer, scene.AO);
}
