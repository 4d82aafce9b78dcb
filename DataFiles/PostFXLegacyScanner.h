/**
 * The legacy .vtk file reader of the file check (PostFXLegacyFile): words and
 * binary blocks read the way vtkDataReader reads them, never past the file's
 * end, and the size of a binary value of a legacy type name.
 */
#ifndef PostFXLegacyScanner_h
#define PostFXLegacyScanner_h

#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace PostFXDemo
{
// The bytes a binary value of a legacy type name takes; vtkDataReader matches
// names by prefix in this order. 0: no fixed size (strings) or unknown.
int LegacyTypeSize(const std::string& typeName);

// Reads a legacy file the way vtkDataReader does: words separated by white
// space, binary blocks starting after the line that announces them.
class LegacyScanner
{
public:
  explicit LegacyScanner(const std::string& path)
    : File(path, std::ios::binary)
    , Size(PostFXDemo::FileSize(path))
    , Binary(false)
  {}

  bool Line(std::string& line)
  {
    if (!std::getline(this->File, line))
    {
      return false;
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    return true;
  }

  bool Word(std::string& word) { return static_cast<bool>(this->File >> word); }

  bool Count(std::uint64_t& count)
  {
    std::string word;
    if (!this->Word(word) || word.empty() || word.size() > 19 ||
      word.find_first_not_of("0123456789") != std::string::npos)
    {
      return false;
    }
    count = std::strtoull(word.c_str(), nullptr, 10);
    return true;
  }

  bool Number()
  {
    std::string word;
    char* end = nullptr;
    if (!this->Word(word))
    {
      return false;
    }
    std::strtod(word.c_str(), &end);
    return end != word.c_str() && *end == '\0';
  }

  std::uint64_t Remaining()
  {
    const std::streamoff at = this->File.tellg();
    return at < 0 || static_cast<std::uint64_t>(at) > this->Size
      ? 0
      : this->Size - static_cast<std::uint64_t>(at);
  }

  // A block of `values` values of `typeName`: skipped over (binary) or read
  // word by word (ASCII). With `integers`, the values are returned too.
  bool Block(std::uint64_t values, const std::string& typeName, std::string& why,
    std::vector<std::int64_t>* integers = nullptr)
  {
    const int size = LegacyTypeSize(typeName);
    if (size == 0)
    {
      why = "its data type '" + typeName + "' is not one postfx-view reads (strings, or unknown)";
      return false;
    }
    if (this->Binary)
    {
      std::string rest;
      std::getline(this->File, rest); // vtkDataReader skips the rest of the line
      const std::uint64_t bytes = size < 0
        ? (values + 7) / 8
        : PostFXDemo::SaturatingProduct({ values, static_cast<std::uint64_t>(size) });
      if (bytes > this->Remaining())
      {
        why = "it declares " + std::to_string(values) + " " + typeName + " values (" +
          PostFXDemo::ByteCount(bytes) + ") but only " + PostFXDemo::ByteCount(this->Remaining()) +
          " follow";
        return false;
      }
      if (integers)
      {
        return this->BigEndianIntegers(values, size, *integers, why);
      }
      this->File.seekg(static_cast<std::streamoff>(bytes), std::ios::cur);
      return true;
    }
    // ASCII: every value but the last needs a separator.
    if (values > 0 && PostFXDemo::SaturatingProduct({ values, 2 }) - 1 > this->Remaining())
    {
      why = "it declares " + std::to_string(values) + " values but only " +
        PostFXDemo::ByteCount(this->Remaining()) + " follow";
      return false;
    }
    if (integers)
    {
      integers->clear();
      integers->reserve(static_cast<size_t>(values));
    }
    std::string word;
    for (std::uint64_t i = 0; i < values; ++i)
    {
      char* end = nullptr;
      if (!this->Word(word))
      {
        why = "the file ends after " + std::to_string(i) + " of " + std::to_string(values) +
          " declared values";
        return false;
      }
      if (integers)
      {
        const long long value = std::strtoll(word.c_str(), &end, 10);
        if (end == word.c_str() || *end != '\0')
        {
          why = "'" + word.substr(0, 20) + "' is not an integer";
          return false;
        }
        integers->push_back(value);
      }
      else
      {
        std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
        {
          why = "'" + word.substr(0, 20) + "' is not a number";
          return false;
        }
      }
    }
    return true;
  }

  std::ifstream File;
  std::uint64_t Size;
  bool Binary;

private:
  bool BigEndianIntegers(
    std::uint64_t values, int size, std::vector<std::int64_t>& out, std::string& why)
  {
    if (size != 4 && size != 8)
    {
      why = "cell lists must hold 32- or 64-bit integers";
      return false;
    }
    std::vector<unsigned char> bytes(static_cast<size_t>(values) * static_cast<size_t>(size));
    this->File.read(
      reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.resize(static_cast<size_t>(values));
    for (size_t i = 0; i < out.size(); ++i)
    {
      std::uint64_t v = 0;
      for (int b = 0; b < size; ++b)
      {
        v = (v << 8) | bytes[i * size + b];
      }
      out[i] = size == 4 ? static_cast<std::int32_t>(v) : static_cast<std::int64_t>(v);
    }
    return true;
  }
};
}

#endif
