/**
 * Text helpers of the file checks (PostFXMeshReader, PostFXVolumeReader,
 * PostFXLegacyFile and the per-format checks): words, numbers and extensions
 * parsed as VTK's readers parse them.
 */
#ifndef PostFXReadText_h
#define PostFXReadText_h

#include <cstdint>
#include <string>
#include <vector>

namespace PostFXDemo
{
/** `text` in lower case (ASCII). */
std::string Lower(std::string text);

/** `text` without leading and trailing spaces, tabs, CR and LF. */
std::string Trim(const std::string& text);

/** The extension of the file `path` names, lower case, without the dot ("" if none). */
std::string Extension(const std::string& path);

/** Words separated by spaces, tabs or carriage returns (as vtkPLY splits lines). */
std::vector<std::string> SplitWords(const std::string& line);

/** Words separated by any white space. */
std::vector<std::string> Words(const std::string& text);

/** A whole word as a decimal integer (strtoll), false if it is not one. */
bool ParseInteger(const std::string& word, long long& value);

/** A whole word as a real number (strtod), false if it is not one. */
bool ParseReal(const std::string& word, double& value);

/** A word of at most 19 decimal digits as a count, false if it is not one. */
bool ParseCount(const std::string& word, std::uint64_t& value);
}

#endif
