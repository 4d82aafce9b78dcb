#include "PostFXLegacyScanner.h"

#include "PostFXReadText.h"

//------------------------------------------------------------------------------
int PostFXDemo::LegacyTypeSize(const std::string& typeName)
{
  const std::string type = Lower(typeName);
  auto starts = [&type](const char* prefix) { return type.rfind(prefix, 0) == 0; };
  if (starts("bit"))
    return -1; // eight values a byte
  if (type == "char" || type == "signed_char" || starts("unsigned_char"))
    return 1;
  if (starts("short") || starts("unsigned_short"))
    return 2;
  if (starts("vtkidtype")) // written as 32-bit int
    return 4;
  if (starts("int") || starts("unsigned_int"))
    return 4;
  if (starts("long") || starts("unsigned_long") || starts("vtktypeint64") ||
    starts("vtktypeuint64"))
    return 8;
  if (starts("float"))
    return 4;
  if (starts("double"))
    return 8;
  return 0;
}
