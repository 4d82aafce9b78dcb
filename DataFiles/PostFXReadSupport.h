/**
 * What the sample-data readers (PostFXMeshReader.h, PostFXVolumeReader.h)
 * share: refusing paths that are not readable files, bounds for what a file's
 * header may declare, and running a VTK reader with its messages captured, so
 * that a damaged file gives one line naming it (not a flood of VTK errors).
 */
#ifndef PostFXReadSupport_h
#define PostFXReadSupport_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <initializer_list>
#include <string>

class vtkAlgorithm;

namespace PostFXDemo
{
/** "cannot read 'PATH': REASON", the form of every read problem. */
std::string CannotRead(const std::string& path, const std::string& reason);

/**
 * True when `path` is a regular file that this process can open and that is
 * not empty; else false and `problem` names the file and says why.
 */
bool CheckInputFile(const std::string& path, std::string& problem);

/** The size of the file at `path` in bytes (0 when there is none). */
std::uint64_t FileSize(const std::string& path);

/** The machine's physical memory in bytes: no file may declare more data. */
std::uint64_t MemoryLimit();

/** The product of `factors`, or UINT64_MAX when it overflows. */
std::uint64_t SaturatingProduct(std::initializer_list<std::uint64_t> factors);

/** A byte count for messages: "812 bytes", "4.2 MB", "48.0 GB". */
std::string ByteCount(std::uint64_t bytes);

/**
 * False (with `problem`) when an XML VTK file (.vtp, .vti) declares more
 * points or cells than its bytes can hold (uncompressed) or than memory
 * allows (compressed), checked on its Piece and ImageData attributes before
 * VTK's reader allocates them.
 */
bool CheckXMLDeclaredSize(const std::string& path, std::string& problem);

/**
 * Update `reader` with VTK's messages captured (not printed). False, with
 * `problem` naming `path` and giving the first message, when the reader
 * reports an error or a warning, fails, sets an error code or runs out of
 * memory (std::bad_alloc is caught).
 */
bool UpdateReader(vtkAlgorithm* reader, const std::string& path, std::string& problem);

/**
 * Read `path` with a new `Reader` (through UpdateReader) and return its
 * output as a `Data`: null, with `problem` set, when the reader fails or its
 * output is not one ("it holds no <what>").
 */
template <typename Reader, typename Data>
vtkSmartPointer<Data> ReadWith(const std::string& path, const char* what, std::string& problem)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  if (!UpdateReader(reader, path, problem))
  {
    return nullptr;
  }
  vtkSmartPointer<Data> data = Data::SafeDownCast(reader->GetOutputDataObject(0));
  if (!data)
  {
    problem = CannotRead(path, std::string("it holds no ") + what);
  }
  return data;
}
}

#endif
