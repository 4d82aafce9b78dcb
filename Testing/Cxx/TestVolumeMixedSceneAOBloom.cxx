// A mixed scene: the CT head's bone as an isosurface mesh inside its soft
// tissue as a faint volume ("soft" preset), with Horizon AO and mip-chain
// bloom. The mesh occludes the volume behind it and the AO darkens both.
#include "PostFXVolumeTest.h"

int TestVolumeMixedSceneAOBloom(int argc, char* argv[])
{
  PostFXTest::VolumeImageTest test;
  test.Data = "volumes/headsq/quarter.1";
  test.Preset = "soft";
  test.UpSign = -1;
  test.Iso = true;
  test.IsoValue = 1150;
  test.Bloom = true;
  return test.Run(argc, argv);
}
