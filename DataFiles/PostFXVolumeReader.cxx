#include "PostFXVolumeReader.h"

#include "PostFXDataFileCheck.h"
#include "PostFXLegacyFile.h"
#include "PostFXMetaImageCheck.h"
#include "PostFXNrrdCheck.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReader.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkStructuredPointsReader.h"
#include "vtkXMLImageDataReader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

namespace
{
using namespace PostFXDemo;

bool IsDirectory(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

//==============================================================================
// XML image data. vtkXMLImageDataReader keeps its default (0 or 1) for an
// Origin, Spacing or Direction value that does not parse ("nan", "inf"):
// a damaged geometry would show as a plausible one. Checked: each is all
// finite numbers, as many as it needs.
bool CheckXMLImageGeometry(const std::string& path, std::string& problem)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const size_t image = head.find("<ImageData");
  const std::string tag =
    image == std::string::npos ? "" : head.substr(image, head.find('>', image) - image);
  for (const auto& attribute : { std::make_pair(" Origin=\"", 3), std::make_pair(" Spacing=\"", 3),
         std::make_pair(" Direction=\"", 9) })
  {
    const size_t at = tag.find(attribute.first);
    if (at == std::string::npos)
    {
      continue;
    }
    const size_t from = at + std::strlen(attribute.first);
    const std::vector<std::string> words = Words(tag.substr(from, tag.find('"', from) - from));
    bool ok = words.size() == static_cast<size_t>(attribute.second);
    for (const std::string& word : words)
    {
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);
      ok = ok && end != word.c_str() && *end == '\0' && std::isfinite(value);
    }
    if (!ok)
    {
      problem = PostFXDemo::CannotRead(path,
        "its" + std::string(attribute.first).substr(0, std::strlen(attribute.first) - 2) +
          " is not " + std::to_string(attribute.second) + " finite numbers");
      return false;
    }
  }
  return true;
}

//==============================================================================
// The headsq CT slices: 93 files of 64 x 64 16-bit values. vtkImageReader
// reads each at the size the extent says (a short or missing slice fails
// mid-way, leaving part of the volume unread).
const int HeadsqSlices = 93;
const std::uint64_t HeadsqSliceBytes = 64 * 64 * 2;

// "<folder>/quarter.N" (N a number) or the folder holding quarter.1: the
// file prefix, else "".
std::string HeadsqPrefix(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string number = name.rfind("quarter.", 0) == 0 ? name.substr(8) : "";
  if (!number.empty() && number.find_first_not_of("0123456789") == std::string::npos)
  {
    return Folder(path) + "/quarter";
  }
  std::string folder = path;
  while (folder.size() > 1 && folder.back() == '/')
  {
    folder.pop_back();
  }
  return IsDirectory(folder) && PostFXDemo::FileSize(folder + "/quarter.1") > 0
    ? folder + "/quarter"
    : "";
}

bool CheckHeadsqSlices(const std::string& prefix, std::string& problem)
{
  for (int i = 1; i <= HeadsqSlices; ++i)
  {
    const std::string slice = prefix + "." + std::to_string(i);
    if (!PostFXDemo::CheckInputFile(slice, problem))
    {
      return false;
    }
    if (PostFXDemo::FileSize(slice) < HeadsqSliceBytes)
    {
      problem = PostFXDemo::CannotRead(slice,
        "a headsq slice needs " + PostFXDemo::ByteCount(HeadsqSliceBytes) + ", it holds " +
          PostFXDemo::ByteCount(PostFXDemo::FileSize(slice)));
      return false;
    }
  }
  return true;
}

vtkSmartPointer<vtkImageData> ReadHeadsq(const std::string& prefix, std::string& problem)
{
  if (!CheckHeadsqSlices(prefix, problem))
  {
    return nullptr;
  }
  // 64 x 64 slices of 16-bit CT, 93 of them, 3.2 x 3.2 x 1.5 mm.
  vtkNew<vtkImageReader> reader;
  reader->SetFilePrefix(prefix.c_str());
  reader->SetDataExtent(0, 63, 0, 63, 1, HeadsqSlices);
  reader->SetDataByteOrderToLittleEndian();
  reader->SetDataScalarTypeToUnsignedShort();
  reader->SetDataSpacing(3.2, 3.2, 1.5);
  reader->SetDataMask(0x7fff);
  reader->FileLowerLeftOn(); // rows bottom-up: the face looks to -y, as in VTK's Medical examples
  if (!PostFXDemo::UpdateReader(reader, prefix + ".*", problem))
  {
    return nullptr;
  }
  return reader->GetOutput();
}

//==============================================================================
// True when a legacy .vtk file holds structured points (not a mesh): the
// DATASET line follows the version, title and format lines (blank lines allowed).
bool IsLegacyStructuredPoints(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string line;
  for (int i = 0; i < 8 && std::getline(file, line); ++i)
  {
    if (line.find("STRUCTURED_POINTS") != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

template <typename Reader>
vtkSmartPointer<vtkImageData> RunReader(const std::string& path, std::string& problem)
{
  return ReadWith<Reader, vtkImageData>(path, "image", problem);
}

// What the renderer needs of the image read: 3D, a scalar tuple per point,
// finite non-zero spacing, finite origin and scalar range.
bool CheckVolumeData(vtkImageData* image, const std::string& path, std::string& problem)
{
  int dims[3] = { 0, 0, 0 };
  double spacing[3] = { 0, 0, 0 }, origin[3] = { 0, 0, 0 }, range[2] = { 0, 0 };
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  std::string why;
  if (image)
  {
    image->GetDimensions(dims);
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
  }
  if (!image || dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    why = "it is not a 3D volume (dimensions " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ")";
  }
  else if (!scalars || scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    why = "it holds " + std::to_string(scalars ? scalars->GetNumberOfTuples() : 0) +
      " scalar values for " + std::to_string(image->GetNumberOfPoints()) + " points";
  }
  else if (!std::all_of(
             spacing, spacing + 3, [](double s) { return std::isfinite(s) && s != 0.0; }) ||
    !std::all_of(origin, origin + 3, [](double o) { return std::isfinite(o); }))
  {
    why = "its spacing or origin is not finite (or a spacing is 0)";
  }
  else
  {
    scalars->GetRange(range, -1);
    if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || range[0] > range[1])
    {
      why = "its scalar range is not finite";
    }
  }
  if (!why.empty())
  {
    problem = PostFXDemo::CannotRead(path, why);
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::IsVolumePath(const std::string& path)
{
  const std::string ext = Extension(path);
  return ext == "vti" || ext == "mhd" || ext == "mha" || ext == "nrrd" || ext == "nhdr" ||
    (ext == "vtk" && IsLegacyStructuredPoints(path)) || !HeadsqPrefix(path).empty();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> PostFXDemo::ReadVolume(const std::string& path, std::string& problem)
{
  vtkSmartPointer<vtkImageData> image;
  const std::string ext = Extension(path);
  const std::string headsq = HeadsqPrefix(path);
  if (!headsq.empty())
  {
    image = ReadHeadsq(headsq, problem);
  }
  else if (!CheckInputFile(path, problem))
  {
    return nullptr;
  }
  else if (ext == "vti")
  {
    image = CheckXMLDeclaredSize(path, problem) && CheckXMLImageGeometry(path, problem)
      ? RunReader<vtkXMLImageDataReader>(path, problem)
      : nullptr;
  }
  else if (ext == "mhd" || ext == "mha")
  {
    image =
      CheckMetaImageFile(path, problem) ? RunReader<vtkMetaImageReader>(path, problem) : nullptr;
  }
  else if (ext == "nrrd" || ext == "nhdr")
  {
    image = CheckNrrdFile(path, problem) ? RunReader<vtkNrrdReader>(path, problem) : nullptr;
  }
  else if (ext == "vtk")
  {
    image = CheckLegacyFile(path, problem) ? RunReader<vtkStructuredPointsReader>(path, problem)
                                           : nullptr;
  }
  else
  {
    problem =
      "unsupported volume type '." + ext + "' (vti, mhd, mha, nrrd, nhdr, vtk or headsq slices)";
    return nullptr;
  }
  if (!image || !CheckVolumeData(image, headsq.empty() ? path : headsq + ".*", problem))
  {
    return nullptr;
  }
  return image;
}
