#include "PostFXImageWriter.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <vector>

bool PostFXDemo::WriteWindowImage(
  vtkRenderWindow* window, const std::string& path, std::string& error)
{
  const int* size = window->GetSize();
  const int width = size[0], height = size[1];
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, width - 1, height - 1, /*front*/ 0, pixels);

  std::string extension = path.substr(path.find_last_of('.') + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool floatFormat =
    extension == "exr" || extension == "hdr" || extension == "tif" || extension == "tiff";

  // OpenGL rows go bottom-up; image files top-down.
  std::vector<float> rgb(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y)
  {
    const float* src = pixels->GetPointer(static_cast<vtkIdType>(height - 1 - y) * width * 4);
    float* dst = rgb.data() + static_cast<size_t>(y) * width * 3;
    for (int x = 0; x < width; ++x)
    {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }

  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    error = "cannot write '" + path + "': " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(
    width, height, 3, floatFormat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) ||
    !out->close())
  {
    error = "cannot write '" + path + "': " + out->geterror();
    return false;
  }
  return true;
}

bool PostFXDemo::WriteGrayImage(const float* values, int width, int height, bool invert,
  const std::string& path, std::string& error)
{
  std::vector<float> gray(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const float v = values[static_cast<size_t>(height - 1 - y) * width + x];
      gray[static_cast<size_t>(y) * width + x] = invert ? 1.f - v : v;
    }
  }
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out)
  {
    error = "cannot write '" + path + "': " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, gray.data()) ||
    !out->close())
  {
    error = "cannot write '" + path + "': " + out->geterror();
    return false;
  }
  return true;
}
