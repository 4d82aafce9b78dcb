#include "PostFXVolumeReader.h"

#include "PostFXLegacyFile.h"
#include "PostFXReadSupport.h"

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
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
  {
    return "";
  }
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

std::string Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  return Lower(path.substr(dot + 1));
}

std::string Folder(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// A data file named in a header: relative to the header's folder.
std::string BesideHeader(const std::string& header, const std::string& name)
{
  return !name.empty() && name[0] == '/' ? name : Folder(header) + "/" + name;
}

bool IsDirectory(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

bool ParseCount(const std::string& word, std::uint64_t& value)
{
  if (word.empty() || word.size() > 19 || word.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  value = std::strtoull(word.c_str(), nullptr, 10);
  return true;
}

std::vector<std::string> Words(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}

// A data file a header names must exist and be readable: the problem names
// both files (MetaIO and vtkNrrdReader only say they cannot open "a" file).
bool CheckDataFile(const std::string& header, const std::string& data, std::string& problem)
{
  std::string why;
  if (!PostFXDemo::CheckInputFile(data, why))
  {
    problem = PostFXDemo::CannotRead(header, "its data file: " + why);
    return false;
  }
  return true;
}

// `available` bytes must hold `values` values of `size` bytes (raw) or their
// text (at least two characters a value but the last).
bool CheckDataBytes(const std::string& header, const std::string& data, std::uint64_t values,
  int size, bool text, std::uint64_t available, std::string& problem)
{
  const std::uint64_t needed = text
    ? (values ? PostFXDemo::SaturatingProduct({ values, 2 }) - 1 : 0)
    : PostFXDemo::SaturatingProduct({ values, static_cast<std::uint64_t>(size) });
  if (needed > available)
  {
    problem = PostFXDemo::CannotRead(header,
      "it declares " + std::to_string(values) + " values (" + PostFXDemo::ByteCount(needed) +
        ") but '" + data + "' holds " + PostFXDemo::ByteCount(available) + " of data");
    return false;
  }
  return true;
}

bool CheckMemory(const std::string& header, std::uint64_t bytes, std::string& problem)
{
  if (bytes > PostFXDemo::MemoryLimit())
  {
    problem = PostFXDemo::CannotRead(header,
      "it declares " + PostFXDemo::ByteCount(bytes) + " of voxels, more than this machine's " +
        PostFXDemo::ByteCount(PostFXDemo::MemoryLimit()) + " of memory");
    return false;
  }
  return true;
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
// MetaImage. VTK's MetaIO allocates DimSize's product before it reads (a huge
// DimSize throws std::bad_alloc out of the reader: abort), only prints (to
// std::cerr) that a data file is missing or short and the reader then hands
// on an empty or partial image. Checked: the header's keys, the data file (or
// LOCAL data) holding DimSize x channels x ElementType bytes, and memory.
int MetaTypeSize(const std::string& type)
{
  static const struct
  {
    const char* Name;
    int Size;
  } types[] = { { "MET_CHAR", 1 }, { "MET_UCHAR", 1 }, { "MET_SHORT", 2 }, { "MET_USHORT", 2 },
    { "MET_INT", 4 }, { "MET_UINT", 4 }, { "MET_LONG", 4 }, { "MET_ULONG", 4 }, { "MET_FLOAT", 4 },
    { "MET_DOUBLE", 8 } };
  for (const auto& entry : types)
  {
    if (type == entry.Name)
    {
      return entry.Size;
    }
  }
  return 0;
}

bool CheckMetaImageFile(const std::string& path, std::string& problem)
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

//==============================================================================
// NRRD. vtkNrrdReader indexes its size list before checking it was given,
// formats detached file names with the header's own printf pattern and loops
// over "min max step" without checking the step (0: forever), and its
// image reader fills whatever a short data file lacks. Checked: the fields it
// reads, the data file pattern (one integer conversion, a positive step), and
// every data file (or the attached data) holding the declared bytes.
int NrrdTypeSize(const std::string& type)
{
  static const struct
  {
    const char* Name;
    int Size;
  } types[] = { { "signed char", 1 }, { "int8", 1 }, { "int8_t", 1 }, { "uchar", 1 },
    { "unsigned char", 1 }, { "uint8", 1 }, { "uint8_t", 1 }, { "short", 2 }, { "short int", 2 },
    { "signed short", 2 }, { "signed short int", 2 }, { "int16", 2 }, { "int16_t", 2 },
    { "ushort", 2 }, { "unsigned short", 2 }, { "unsigned short int", 2 }, { "uint16", 2 },
    { "uint16_t", 2 }, { "int", 4 }, { "signed int", 4 }, { "int32", 4 }, { "int32_t", 4 },
    { "uint", 4 }, { "unsigned int", 4 }, { "uint32", 4 }, { "uint32_t", 4 }, { "longlong", 8 },
    { "long long", 8 }, { "long long int", 8 }, { "signed long long", 8 },
    { "signed long long int", 8 }, { "int64", 8 }, { "int64_t", 8 }, { "ulonglong", 8 },
    { "unsigned long long", 8 }, { "unsigned long long int", 8 }, { "uint64", 8 },
    { "uint64_t", 8 }, { "float", 4 }, { "double", 8 } };
  for (const auto& entry : types)
  {
    if (type == entry.Name)
    {
      return entry.Size;
    }
  }
  return 0;
}

// A detached-data pattern VTK hands to snprintf: one %d-like conversion
// ("%d", "%03d", "%i", "%u") and no other '%'.
bool IsSafeNumberPattern(const std::string& format)
{
  int conversions = 0;
  for (size_t i = 0; i < format.size(); ++i)
  {
    if (format[i] != '%')
    {
      continue;
    }
    size_t j = i + 1;
    while (j < format.size() && std::isdigit(static_cast<unsigned char>(format[j])) && j - i < 4)
    {
      ++j;
    }
    if (j >= format.size() || (format[j] != 'd' && format[j] != 'i' && format[j] != 'u'))
    {
      return false;
    }
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

struct NrrdHeader
{
  std::vector<std::uint64_t> Sizes;
  int TypeSize = 0;
  std::string Encoding = "raw";
  std::vector<std::string> DataFiles; // empty: attached
  std::uint64_t HeaderBytes = 0;
};

// The header as vtkNrrdReader finds it: the first 4 MB up to a blank line.
bool ParseNrrdHeader(const std::string& path, NrrdHeader& header, std::string& why)
{
  std::ifstream in(path, std::ios::binary);
  std::string buffer(0x400000 - 1, '\0');
  in.read(&buffer[0], static_cast<std::streamsize>(buffer.size()));
  buffer.resize(static_cast<size_t>(in.gcount()));
  buffer = buffer.substr(0, buffer.find('\0')); // VTK searches it as a C string
  header.HeaderBytes = buffer.size();
  for (size_t s = buffer.find('\n', 1); s != std::string::npos; s = buffer.find('\n', s + 1))
  {
    if (s + 1 < buffer.size() && buffer[s + 1] == '\n')
    {
      header.HeaderBytes = s + 2;
      break;
    }
    if (s + 2 < buffer.size() && buffer[s + 1] == '\r' && buffer[s + 2] == '\n')
    {
      header.HeaderBytes = s + 3;
      break;
    }
  }
  std::istringstream lines(buffer.substr(0, header.HeaderBytes));
  std::string line;
  if (!std::getline(lines, line) || line.rfind("NRRD", 0) != 0)
  {
    why = "it does not start with NRRD";
    return false;
  }
  int dimension = 0;
  bool sizes = false;
  while (std::getline(lines, line) && !line.empty() && line != "\r")
  {
    const size_t colon = line.find(": ");
    if (line[0] == '#' || colon == std::string::npos)
    {
      continue;
    }
    const std::string field = line.substr(0, colon);
    const std::string value = Trim(line.substr(colon + 2));
    const std::vector<std::string> words = Words(value);
    if (field == "dimension" || field == "space dimension")
    {
      dimension = std::atoi(value.c_str());
    }
    else if (field == "space")
    {
      dimension = 3; // as vtkNrrdReader
    }
    else if (field == "sizes")
    {
      bool ok = dimension >= 1 && dimension <= 4 && words.size() == static_cast<size_t>(dimension);
      header.Sizes.assign(words.size(), 0);
      for (size_t i = 0; ok && i < words.size(); ++i)
      {
        ok = ParseCount(words[i], header.Sizes[i]) && header.Sizes[i] > 0 &&
          header.Sizes[i] <= static_cast<std::uint64_t>(std::numeric_limits<int>::max());
      }
      if (!ok)
      {
        why = "sizes '" + value.substr(0, 60) + "' are not " + std::to_string(dimension) +
          " positive sizes after its dimension";
        return false;
      }
      sizes = true;
    }
    else if (field == "type")
    {
      header.TypeSize = NrrdTypeSize(value);
    }
    else if (field == "encoding")
    {
      header.Encoding = Lower(value);
    }
    else if ((field == "line skip" || field == "lineskip" || field == "byte skip" ||
               field == "byteskip") &&
      std::atoi(value.c_str()) != 0)
    {
      why = field + " is not supported by VTK's reader";
      return false;
    }
    else if (field == "data file" || field == "datafile")
    {
      if (words.empty())
      {
        why = "'data file' names no file";
        return false;
      }
      if (words[0] == "LIST")
      {
        while (std::getline(lines, line) && !Trim(line).empty())
        {
          header.DataFiles.push_back(BesideHeader(path, Trim(line)));
        }
        break;
      }
      if (words.size() >= 4)
      {
        long long first = 0, last = 0, step = 0;
        char* end[3] = { nullptr, nullptr, nullptr };
        first = std::strtoll(words[1].c_str(), &end[0], 10);
        last = std::strtoll(words[2].c_str(), &end[1], 10);
        step = std::strtoll(words[3].c_str(), &end[2], 10);
        if (!IsSafeNumberPattern(words[0]) || *end[0] || *end[1] || *end[2] || step <= 0 ||
          last < first || (last - first) / step >= 100000)
        {
          why = "data file pattern '" + value.substr(0, 60) +
            "' needs one %d, first <= last and a positive step";
          return false;
        }
        for (long long i = first; i <= last; i += step)
        {
          char name[4096];
          std::snprintf(name, sizeof(name), words[0].c_str(), static_cast<int>(i));
          header.DataFiles.push_back(BesideHeader(path, name));
        }
      }
      else
      {
        header.DataFiles.push_back(BesideHeader(path, value));
      }
    }
  }
  if (!sizes || header.TypeSize == 0)
  {
    why = "its header lacks a dimension and sizes, or a known type";
    return false;
  }
  const std::string& e = header.Encoding;
  if (e != "raw" && e != "ascii" && e != "txt" && e != "text" && e != "gzip" && e != "gz")
  {
    why = "encoding '" + e + "' is not read by VTK (raw, ascii or gzip)";
    return false;
  }
  return true;
}

bool CheckNrrdFile(const std::string& path, std::string& problem)
{
  NrrdHeader header;
  std::string why;
  if (!ParseNrrdHeader(path, header, why))
  {
    problem = PostFXDemo::CannotRead(path, why);
    return false;
  }
  std::uint64_t values = 1;
  for (std::uint64_t size : header.Sizes)
  {
    values = PostFXDemo::SaturatingProduct({ values, size });
  }
  if (!CheckMemory(path,
        PostFXDemo::SaturatingProduct({ values, static_cast<std::uint64_t>(header.TypeSize) }),
        problem))
  {
    return false;
  }
  const bool text =
    header.Encoding == "ascii" || header.Encoding == "txt" || header.Encoding == "text";
  const bool gzip = header.Encoding == "gzip" || header.Encoding == "gz";
  if (header.DataFiles.empty())
  {
    const std::uint64_t size = PostFXDemo::FileSize(path);
    const std::uint64_t available = size > header.HeaderBytes ? size - header.HeaderBytes : 0;
    if (gzip && available == 0)
    {
      problem = PostFXDemo::CannotRead(path, "no data after its header");
      return false;
    }
    return gzip || CheckDataBytes(path, path, values, header.TypeSize, text, available, problem);
  }
  // Several files: one slice (the last axis) each, as vtkNrrdReader requires.
  const size_t files = header.DataFiles.size();
  if (files > 1 && (header.Sizes.size() < 3 || files != header.Sizes.back()))
  {
    problem = PostFXDemo::CannotRead(path,
      "it names " + std::to_string(files) + " data files; they must be its last axis's " +
        std::to_string(header.Sizes.back()) + " slices");
    return false;
  }
  const std::uint64_t perFile = values / files;
  for (const std::string& data : header.DataFiles)
  {
    if (!CheckDataFile(path, data, problem) ||
      (!gzip &&
        !CheckDataBytes(
          path, data, perFile, header.TypeSize, text, PostFXDemo::FileSize(data), problem)))
    {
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
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  if (!PostFXDemo::UpdateReader(reader, path, problem))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkImageData> image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!image)
  {
    problem = PostFXDemo::CannotRead(path, "it holds no image");
  }
  return image;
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
