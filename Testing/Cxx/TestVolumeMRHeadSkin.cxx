// Horizon AO on a volume from Testing/Data (volumes/HeadMRVolume.mhd, "skin" preset): the
// ray caster's first surface (accumulated opacity 0.5) in the G-buffer.
#include "PostFXVolumeTest.h"

int TestVolumeMRHeadSkin(int argc, char* argv[])
{
  PostFXTest::VolumeImageTest test;
  test.Data = "volumes/HeadMRVolume.mhd";
  test.Preset = "skin";
  test.UpSign = 1;
  return test.Run(argc, argv);
}
