// Horizon AO on a volume from Testing/Data (volumes/headsq/quarter.1, "bone" preset): the
// ray caster's first surface (accumulated opacity 0.5) in the G-buffer.
#include "PostFXVolumeTest.h"

int TestVolumeCTHeadBone(int argc, char* argv[])
{
  return PostFXTest::RunVolumeImageTest(argc, argv, "volumes/headsq/quarter.1", "bone", -1);
}
