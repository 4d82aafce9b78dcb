#include "PostFXReadText.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <sstream>

std::string PostFXDemo::Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string PostFXDemo::Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  return Lower(path.substr(dot + 1));
}

std::vector<std::string> PostFXDemo::SplitWords(const std::string& line)
{
  std::vector<std::string> words;
  size_t at = 0;
  while (true)
  {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string::npos)
    {
      return words;
    }
    const size_t end = line.find_first_of(" \t\r", at);
    words.push_back(line.substr(at, end - at));
    at = end;
  }
}

bool PostFXDemo::ParseInteger(const std::string& word, long long& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(word.c_str(), &end, 10);
  return end != word.c_str() && *end == '\0' && errno == 0;
}

bool PostFXDemo::ParseReal(const std::string& word, double& value)
{
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0';
}

std::string PostFXDemo::Trim(const std::string& text)
{
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
  {
    return "";
  }
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

bool PostFXDemo::ParseCount(const std::string& word, std::uint64_t& value)
{
  if (word.empty() || word.size() > 19 || word.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  value = std::strtoull(word.c_str(), nullptr, 10);
  return true;
}

std::vector<std::string> PostFXDemo::Words(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;)
  {
    words.push_back(word);
  }
  return words;
}
