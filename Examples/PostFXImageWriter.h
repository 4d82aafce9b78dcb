/**
 * Writing what a render window shows to an image file with OpenImageIO
 * (PNG as 8-bit RGB; EXR and other float formats as 32-bit float RGB).
 */
#ifndef PostFXImageWriter_h
#define PostFXImageWriter_h

#include <string>

class vtkRenderWindow;

namespace PostFXDemo
{
/** Returns false and fills `error` when the file cannot be written. */
bool WriteWindowImage(vtkRenderWindow* window, const std::string& path, std::string& error);

/**
 * Write the first component of `values` (width x height, row 0 at the bottom)
 * as a gray image: `1 - value` when `invert` (so occlusion shows white = open).
 */
bool WriteGrayImage(const float* values, int width, int height, bool invert,
  const std::string& path, std::string& error);
}

#endif
