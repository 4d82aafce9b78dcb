/**
 * The volume reader of the examples, benchmarks and tests: .vti, .mhd/.mha
 * (with a .raw data file), .nrrd/.nhdr (attached or detached data), legacy
 * .vtk structured points and VTK's headsq CT slices (quarter.1 .. quarter.93).
 *
 * A damaged file gives an error, not a crash: each header is checked against
 * the data it names before VTK's reader allocates what the header declares
 * (sizes against the file or memory, data files present and long enough),
 * VTK's messages are captured during the read (one line reaches the user),
 * and the image read is checked (3D, one scalar tuple a point, finite
 * spacing, origin and scalar range). See docs/user-guide.md.
 */
#ifndef PostFXVolumeReader_h
#define PostFXVolumeReader_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;

namespace PostFXDemo
{
/**
 * True for files read as volumes: .vti, .mhd/.mha, .nrrd/.nhdr, legacy .vtk
 * holding structured points, and the headsq slices ("quarter.N", N a
 * number, or the folder holding quarter.1).
 */
bool IsVolumePath(const std::string& path);

/**
 * Read a volume (see IsVolumePath). nullptr and `problem` (one line naming
 * the file) when it cannot be read, is damaged or is not a 3D volume.
 */
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string& problem);
}

#endif
