#include "PostFXDataRoot.h"

#include <filesystem>
#include <system_error>

std::string PostFXDemo::DefaultDataRoot()
{
  namespace fs = std::filesystem;
  std::error_code error;
  // Linux: /proc/self/exe names the executable even when it was started
  // through a symbolic link or from PATH.
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error)
  {
    const fs::path installed = executable.parent_path() / POSTFX_INSTALLED_DATA_FROM_BIN;
    if (fs::is_directory(installed / "meshes", error))
    {
      return fs::weakly_canonical(installed, error).string();
    }
  }
  const fs::path source = POSTFX_SOURCE_DATA_DIR;
  if (fs::is_directory(source / "meshes", error))
  {
    return source.string();
  }
  return std::string();
}
