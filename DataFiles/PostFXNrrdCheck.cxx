#include "PostFXNrrdCheck.h"

#include "PostFXDataFileCheck.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include "vtkNrrdReader.h"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace
{
using namespace PostFXDemo;

//==============================================================================
// NRRD. vtkNrrdReader indexes its size list before checking it was given,
// formats detached file names with the header's own printf pattern and loops
// over "min max step" without checking the step (0: forever), and its
// image reader fills whatever a short data file lacks. Checked: the fields it
// reads, the data file pattern (one integer conversion, a positive step), and
// every data file (or the attached data) holding the declared bytes.
int NrrdTypeSize(const std::string& type)
{
  static const TypeName types[] = { { "signed char", 1 }, { "int8", 1 }, { "int8_t", 1 },
    { "uchar", 1 }, { "unsigned char", 1 }, { "uint8", 1 }, { "uint8_t", 1 }, { "short", 2 },
    { "short int", 2 }, { "signed short", 2 }, { "signed short int", 2 }, { "int16", 2 },
    { "int16_t", 2 }, { "ushort", 2 }, { "unsigned short", 2 }, { "unsigned short int", 2 },
    { "uint16", 2 }, { "uint16_t", 2 }, { "int", 4 }, { "signed int", 4 }, { "int32", 4 },
    { "int32_t", 4 }, { "uint", 4 }, { "unsigned int", 4 }, { "uint32", 4 }, { "uint32_t", 4 },
    { "longlong", 8 }, { "long long", 8 }, { "long long int", 8 }, { "signed long long", 8 },
    { "signed long long int", 8 }, { "int64", 8 }, { "int64_t", 8 }, { "ulonglong", 8 },
    { "unsigned long long", 8 }, { "unsigned long long int", 8 }, { "uint64", 8 },
    { "uint64_t", 8 }, { "float", 4 }, { "double", 8 } };
  return TypeSize(type, types);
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
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckNrrdFile(const std::string& path, std::string& problem)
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
