#include "PostFXReadSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <vector>

namespace
{
// VTK's messages read "ERROR: In FILE, line N\nCLASS (0x...): TEXT\n\n"; the
// user needs TEXT, on one line.
std::string OneLine(const std::string& message)
{
  std::istringstream lines(message);
  std::string line, text;
  while (std::getline(lines, line))
  {
    if (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0 ||
      line.rfind("Generic Warning: In ", 0) == 0)
    {
      continue;
    }
    const size_t object = line.find(" (0x");
    const size_t colon = line.find("): ");
    if (object != std::string::npos && colon != std::string::npos && object < colon)
    {
      line = line.substr(colon + 3);
    }
    text += (text.empty() ? "" : " ") + line;
  }
  std::string squeezed;
  for (char c : text)
  {
    const bool space = c == ' ' || c == '\t' || c == '\r';
    if (!(space && (squeezed.empty() || squeezed.back() == ' ')))
    {
      squeezed += space ? ' ' : c;
    }
  }
  while (!squeezed.empty() && squeezed.back() == ' ')
  {
    squeezed.pop_back();
  }
  return squeezed.size() > 200 ? squeezed.substr(0, 197) + "..." : squeezed;
}

// Everything a VTK reader says while it runs, kept instead of printed: the
// output window's errors and warnings (which also go to vtkLogger's stderr
// sink) and what MetaIO writes straight to std::cerr. Restores all on exit.
class ReaderMessages
{
public:
  ReaderMessages()
  {
    this->Window = vtkOutputWindow::GetInstance();
    this->SavedDisplayMode = this->Window->GetDisplayMode();
    this->Window->SetDisplayModeToNever();
    // vtkLogger has no getter for its stderr level; with no log files or
    // callbacks (the examples add none) the cutoff is that level.
    this->SavedVerbosity = vtkLogger::GetCurrentVerbosityCutoff();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    this->Observer->SetCallback(&ReaderMessages::Record);
    this->Observer->SetClientData(this);
    this->ErrorTag = this->Window->AddObserver(vtkCommand::ErrorEvent, this->Observer);
    this->WarningTag = this->Window->AddObserver(vtkCommand::WarningEvent, this->Observer);
    this->SavedCerr = std::cerr.rdbuf(this->Cerr.rdbuf());
  }

  ~ReaderMessages()
  {
    std::cerr.rdbuf(this->SavedCerr);
    this->Window->RemoveObserver(this->ErrorTag);
    this->Window->RemoveObserver(this->WarningTag);
    vtkLogger::SetStderrVerbosity(this->SavedVerbosity);
    this->Window->SetDisplayMode(this->SavedDisplayMode);
  }

  ReaderMessages(const ReaderMessages&) = delete;
  ReaderMessages& operator=(const ReaderMessages&) = delete;

  // The first message that says what went wrong: the executive's "Algorithm
  // ... returned failure" only repeats that something did.
  std::string First() const
  {
    std::vector<std::string> all = this->Messages;
    if (!this->Cerr.str().empty())
    {
      all.push_back(this->Cerr.str());
    }
    std::string fallback;
    for (const std::string& message : all)
    {
      const std::string line = OneLine(message);
      if (line.rfind("Algorithm ", 0) == 0)
      {
        fallback = "the reader failed";
        continue;
      }
      if (!line.empty())
      {
        return line;
      }
    }
    return fallback;
  }

private:
  static void Record(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ReaderMessages*>(clientData);
    self->Messages.emplace_back(callData ? static_cast<const char*>(callData) : "");
  }

  vtkOutputWindow* Window = nullptr;
  int SavedDisplayMode = vtkOutputWindow::DEFAULT;
  vtkLogger::Verbosity SavedVerbosity = vtkLogger::VERBOSITY_INFO;
  vtkNew<vtkCallbackCommand> Observer;
  unsigned long ErrorTag = 0;
  unsigned long WarningTag = 0;
  std::streambuf* SavedCerr = nullptr;
  std::ostringstream Cerr;
  std::vector<std::string> Messages;
};

// The unsigned decimal number of an attribute `name="..."` inside `tag`;
// false when the attribute is absent, `bad` when it is not a count.
bool AttributeCount(const std::string& tag, const char* name, std::uint64_t& value, bool& bad)
{
  const std::string key = std::string(" ") + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos)
  {
    return false;
  }
  const char* text = tag.c_str() + at + key.size();
  while (*text == ' ')
  {
    ++text;
  }
  value = 0;
  bool digits = false;
  for (; *text >= '0' && *text <= '9'; ++text)
  {
    digits = true;
    value = value > (std::numeric_limits<std::uint64_t>::max() - 9) / 10
      ? std::numeric_limits<std::uint64_t>::max()
      : value * 10 + static_cast<std::uint64_t>(*text - '0');
  }
  while (*text == ' ')
  {
    ++text;
  }
  bad = bad || !digits || *text != '"';
  return true;
}

// The number of points of an extent attribute "x0 x1 y0 y1 z0 z1".
bool AttributeExtentPoints(
  const std::string& tag, const char* name, std::uint64_t& points, bool& bad)
{
  const std::string key = std::string(" ") + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos)
  {
    return false;
  }
  std::istringstream values(
    tag.substr(at + key.size(), tag.find('"', at + key.size()) - at - key.size()));
  long long extent[6];
  for (long long& e : extent)
  {
    if (!(values >> e))
    {
      bad = true;
      return true;
    }
  }
  points = 1;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (extent[2 * axis + 1] < extent[2 * axis])
    {
      bad = true;
      return true;
    }
    points = PostFXDemo::SaturatingProduct(
      { points, static_cast<std::uint64_t>(extent[2 * axis + 1] - extent[2 * axis]) + 1 });
  }
  return true;
}
}

//------------------------------------------------------------------------------
std::string PostFXDemo::CannotRead(const std::string& path, const std::string& reason)
{
  return "cannot read '" + path + "': " + reason;
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckInputFile(const std::string& path, std::string& problem)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    problem = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  if (S_ISDIR(info.st_mode))
  {
    problem = CannotRead(path, "it is a directory, not a file");
    return false;
  }
  if (!S_ISREG(info.st_mode))
  {
    problem = CannotRead(path, "it is not a regular file");
    return false;
  }
  // Opening is the real test of permission (root opens a mode-000 file).
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0)
  {
    problem = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  ::close(fd);
  if (info.st_size == 0)
  {
    problem = CannotRead(path, "the file is empty");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::uint64_t PostFXDemo::FileSize(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode)
    ? static_cast<std::uint64_t>(info.st_size)
    : 0;
}

//------------------------------------------------------------------------------
std::uint64_t PostFXDemo::MemoryLimit()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0)
  {
    return std::uint64_t(1) << 34; // 16 GB when the system does not say
  }
  return SaturatingProduct(
    { static_cast<std::uint64_t>(pages), static_cast<std::uint64_t>(pageSize) });
}

//------------------------------------------------------------------------------
std::uint64_t PostFXDemo::SaturatingProduct(std::initializer_list<std::uint64_t> factors)
{
  std::uint64_t product = 1;
  for (std::uint64_t factor : factors)
  {
    if (__builtin_mul_overflow(product, factor, &product))
    {
      return std::numeric_limits<std::uint64_t>::max();
    }
  }
  return product;
}

//------------------------------------------------------------------------------
std::string PostFXDemo::ByteCount(std::uint64_t bytes)
{
  char text[64];
  if (bytes < 10000)
  {
    std::snprintf(text, sizeof(text), "%llu bytes", static_cast<unsigned long long>(bytes));
  }
  else if (bytes < 10000000)
  {
    std::snprintf(text, sizeof(text), "%.1f kB", bytes / 1e3);
  }
  else if (bytes < 10000000000ull)
  {
    std::snprintf(text, sizeof(text), "%.1f MB", bytes / 1e6);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.3g GB", bytes / 1e9);
  }
  return text;
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckXMLDeclaredSize(const std::string& path, std::string& problem)
{
  // The declarations precede the data; appended data never holds any.
  std::ifstream file(path, std::ios::binary);
  std::string head(1 << 20, '\0');
  file.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(file.gcount()));
  head = head.substr(0, head.find("<AppendedData"));

  const size_t root = head.find("<VTKFile");
  if (root == std::string::npos)
  {
    problem = CannotRead(path, "no <VTKFile> element in its first 1 MB: not a VTK XML file");
    return false;
  }
  const std::string rootTag = head.substr(root, head.find('>', root) - root);
  const bool compressed = rootTag.find(" compressor=\"") != std::string::npos;

  // Lower bounds: a point needs 3 values, a cell at least an offset and an id,
  // an image point one value; a value needs at least a byte in the file
  // (uncompressed) and its type's size in memory (float points, 32-bit ids).
  std::uint64_t values = 0, bytes = 0;
  auto add = [](std::uint64_t& sum, std::uint64_t more) {
    if (__builtin_add_overflow(sum, more, &sum))
    {
      sum = std::numeric_limits<std::uint64_t>::max();
    }
  };
  bool bad = false;
  for (size_t at = head.find("<Piece"); at != std::string::npos; at = head.find("<Piece", at + 1))
  {
    const std::string tag = head.substr(at, head.find('>', at) - at) + " ";
    std::uint64_t count = 0;
    if (AttributeCount(tag, "NumberOfPoints", count, bad))
    {
      add(values, SaturatingProduct({ count, 3 }));
      add(bytes, SaturatingProduct({ count, 12 }));
    }
    for (const char* cells :
      { "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys", "NumberOfCells" })
    {
      if (AttributeCount(tag, cells, count, bad))
      {
        add(values, SaturatingProduct({ count, 2 }));
        add(bytes, SaturatingProduct({ count, 8 }));
      }
    }
    if (AttributeExtentPoints(tag, "Extent", count, bad))
    {
      add(values, count);
      add(bytes, count);
    }
  }
  // The reader allocates an image's whole extent, whatever its pieces hold.
  const size_t image = head.find("<ImageData");
  std::uint64_t whole = 0;
  if (image != std::string::npos &&
    AttributeExtentPoints(
      head.substr(image, head.find('>', image) - image) + " ", "WholeExtent", whole, bad))
  {
    bytes = std::max(bytes, whole);
  }
  if (bad)
  {
    problem = CannotRead(path, "a point or cell count or an extent in its header is not a number");
    return false;
  }
  if (bytes > MemoryLimit())
  {
    problem = CannotRead(path,
      "its header declares at least " + ByteCount(bytes) + " of data, more than this machine's " +
        ByteCount(MemoryLimit()) + " of memory");
    return false;
  }
  if (!compressed && values > FileSize(path))
  {
    problem = CannotRead(path,
      "its header declares " + std::to_string(values) + " values, more than its " +
        ByteCount(FileSize(path)) + " can hold");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool PostFXDemo::UpdateReader(vtkAlgorithm* reader, const std::string& path, std::string& problem)
{
  ReaderMessages messages;
  int updated = 0;
  try
  {
    updated = reader->GetExecutive()->Update();
  }
  catch (const std::bad_alloc&)
  {
    problem = CannotRead(path, "not enough memory for the data it declares");
    return false;
  }
  catch (const std::exception& e)
  {
    problem = CannotRead(path, e.what());
    return false;
  }
  std::string reason = messages.First();
  if (reason.empty() && reader->GetErrorCode() != vtkErrorCode::NoError)
  {
    reason = vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode());
  }
  if (reason.empty() && !updated)
  {
    reason = "the reader failed";
  }
  if (!reason.empty())
  {
    problem = CannotRead(path, reason);
    return false;
  }
  return true;
}
