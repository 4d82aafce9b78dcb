/**
 * Where the examples find the sample data (the meshes and volumes of VTK's data
 * collection that ship with PostFX, under Testing/Data in the source tree).
 */
#ifndef PostFXDataRoot_h
#define PostFXDataRoot_h

#include <string>

namespace PostFXDemo
{
/**
 * The sample data folder: `share/PostFX/data` beside the running executable's
 * `bin/` when PostFX is installed, else the source tree's Testing/Data (a build
 * tree). Empty when neither exists; callers then ask for `--data DIR`.
 */
std::string DefaultDataRoot();
}

#endif
