// Horizon AO on a volume from Testing/Data (volumes/HeadMRVolume.mhd, "skin" preset): the
// ray caster's first surface (accumulated opacity 0.5) in the G-buffer.
#include "PostFXVolumeTest.h"

int TestVolumeMRHeadSkin(int argc, char* argv[])
{
  return PostFXTest::RunVolumeImageTest(argc, argv, "volumes/HeadMRVolume.mhd", "skin", 1);
}
