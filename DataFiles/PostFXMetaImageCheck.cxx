#include "PostFXMetaImageCheck.h"

#include "PostFXDataFileCheck.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace
{
using namespace PostFXDemo;

//==============================================================================
// MetaImage. VTK's MetaIO allocates DimSize's product before it reads (a huge
// DimSize throws std::bad_alloc out of the reader: abort), only prints (to
// std::cerr) that a data file is missing or short and the reader then hands
// on an empty or partial image. Checked: the header's keys, the data file (or
// LOCAL data) holding DimSize x channels x ElementType bytes, and memory.
int MetaTypeSize(const std::string& type)
{
  static const TypeName types[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 }, { "MET_SHORT", 2 },
    { "MET_USHORT", 2 }, { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 }, { "MET_ULONG", 4 },
    { "MET_FLOAT", 4 }, { "MET_DOUBLE", 8 } };
  return TypeSize(type, types);
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckMetaImageFile(const std::string& path, std::string& problem)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uint64_t dims[3] = { 0, 0, 0 }, channels = 1, compressedSize = 0;
  int ndims = -1, typeSize = 0;
  long long headerSize = 0;
  bool compressed = false, binary = true;
  std::string dataFile, why;
  // ElementDataFile is the last key; a header is small.
  while (dataFile.empty() && in.tellg() < (1 << 20) && std::getline(in, line))
  {
    const size_t equals = line.find('=');
    if (Trim(line).empty())
    {
      continue;
    }
    if (equals == std::string::npos)
    {
      why = "a header line without '=': '" + Trim(line).substr(0, 40) + "'";
      break;
    }
    const std::string key = Trim(line.substr(0, equals));
    const std::string value = Trim(line.substr(equals + 1));
    const std::vector<std::string> words = Words(value);
    if (key == "NDims")
    {
      std::uint64_t n = 0;
      ndims = ParseCount(value, n) && n == 3 ? 3 : 0;
      why = ndims ? "" : "NDims = " + value + ": postfx-view shows 3D volumes";
    }
    else if (key == "DimSize")
    {
      bool ok = ndims == 3 && words.size() == 3;
      for (size_t i = 0; ok && i < 3; ++i)
      {
        ok = ParseCount(words[i], dims[i]) && dims[i] > 0;
      }
      why = ok ? "" : "DimSize = " + value + " is not three positive sizes after NDims = 3";
    }
    else if (key == "ElementType")
    {
      typeSize = MetaTypeSize(value);
      why = typeSize ? "" : "unknown ElementType '" + value.substr(0, 30) + "'";
    }
    else if (key == "ElementNumberOfChannels")
    {
      why = ParseCount(value, channels) && channels >= 1 && channels <= 4
        ? ""
        : "ElementNumberOfChannels = " + value + " (1 to 4)";
    }
    else if (key == "HeaderSize")
    {
      char* end = nullptr;
      headerSize = std::strtoll(value.c_str(), &end, 10);
      why =
        end != value.c_str() && *end == '\0' && headerSize >= -1 ? "" : "bad HeaderSize " + value;
    }
    else if (key == "CompressedData")
    {
      compressed = Lower(value) == "true";
    }
    else if (key == "CompressedDataSize")
    {
      why = ParseCount(value, compressedSize) ? "" : "bad CompressedDataSize " + value;
    }
    else if (key == "BinaryData")
    {
      binary = Lower(value) != "false";
    }
    else if (key == "ElementDataFile")
    {
      dataFile = value.empty() ? "?" : value;
      why = value.empty() ? "ElementDataFile names no file" : "";
    }
    if (!why.empty())
    {
      break;
    }
  }
  if (why.empty() && dataFile.empty())
  {
    why = "its header has no ElementDataFile";
  }
  if (why.empty() && (ndims != 3 || typeSize == 0 || dims[0] == 0))
  {
    why = "its header lacks NDims = 3, DimSize or ElementType before ElementDataFile";
  }
  if (why.empty() &&
    (dataFile.rfind("LIST", 0) == 0 || dataFile.find('%') != std::string::npos ||
      Words(dataFile).size() > 1))
  {
    why = "ElementDataFile = " + dataFile.substr(0, 40) +
      ": lists and patterns of data files are not read by postfx-view";
  }
  if (!why.empty())
  {
    problem = PostFXDemo::CannotRead(path, why);
    return false;
  }
  const std::uint64_t values =
    PostFXDemo::SaturatingProduct({ dims[0], dims[1], dims[2], channels });
  if (!CheckMemory(path,
        PostFXDemo::SaturatingProduct({ values, static_cast<std::uint64_t>(typeSize) }), problem))
  {
    return false;
  }
  // LOCAL: the data follows the header line; else a file beside the header.
  const bool local = dataFile == "LOCAL";
  const std::string data = local ? path : BesideHeader(path, dataFile);
  if (!local && !CheckDataFile(path, data, problem))
  {
    return false;
  }
  const std::uint64_t size = PostFXDemo::FileSize(data);
  const std::uint64_t start = local ? static_cast<std::uint64_t>(in.tellg())
    : headerSize > 0                ? static_cast<std::uint64_t>(headerSize)
                                    : 0;
  const std::uint64_t available = size > start ? size - start : 0;
  if (compressed)
  {
    if (available == 0 || compressedSize > available)
    {
      problem = PostFXDemo::CannotRead(path,
        "its compressed data in '" + data + "' is " + PostFXDemo::ByteCount(available) +
          ", not the " + PostFXDemo::ByteCount(compressedSize) + " it declares");
      return false;
    }
    return true;
  }
  return CheckDataBytes(path, data, values, typeSize, !binary, available, problem);
}
