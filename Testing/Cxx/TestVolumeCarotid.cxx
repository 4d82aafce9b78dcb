// Horizon AO on a volume from Testing/Data (volumes/carotid.vtk, "bone" preset): the
// ray caster's first surface (accumulated opacity 0.5) in the G-buffer.
#include "PostFXVolumeTest.h"

int TestVolumeCarotid(int argc, char* argv[])
{
  return PostFXTest::RunVolumeImageTest(argc, argv, "volumes/carotid.vtk", "bone", 1);
}
