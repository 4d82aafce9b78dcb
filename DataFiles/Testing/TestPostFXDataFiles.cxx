// The file checks and readers of DataFiles/ called directly: each format's
// check accepts a small good file and refuses a damaged one with one line
// naming the file, and the readers read the shipped samples. The same checks
// through postfx-view, on hundreds of damaged files: TestDamagedFiles.cxx.
#include "PostFXDataFileCheck.h"
#include "PostFXLegacyFile.h"
#include "PostFXMeshReader.h"
#include "PostFXMetaImageCheck.h"
#include "PostFXNrrdCheck.h"
#include "PostFXObjCheck.h"
#include "PostFXPlyCheck.h"
#include "PostFXPlyHeader.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"
#include "PostFXStlCheck.h"
#include "PostFXVolumeReader.h"

#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace PostFXDemo;

namespace
{
const std::string Data = POSTFX_TEST_DATA_DIR;

// One folder per test, so that ctest may run the tests side by side.
class Files : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    this->Work = std::string(POSTFX_TEST_WORK_DIR) + "/" + info->name();
    fs::remove_all(this->Work);
    fs::create_directories(this->Work);
  }

  std::string Write(const std::string& name, const std::string& bytes)
  {
    const std::string path = this->Work + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  // Writes the file, then asserts that `check` refuses it in one line that
  // names the file and says `says`.
  ::testing::AssertionResult Refuses(bool (*check)(const std::string&, std::string&),
    const std::string& name, const std::string& bytes, const std::string& says = "");

  std::string Work;
};

// What every refusal must be: one line that names the file.
::testing::AssertionResult OneLineNaming(const std::string& problem, const std::string& path)
{
  if (problem.find('\n') != std::string::npos)
  {
    return ::testing::AssertionFailure() << "more than one line: " << problem;
  }
  if (problem.find(path) == std::string::npos)
  {
    return ::testing::AssertionFailure() << "'" << path << "' not named in: " << problem;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult Files::Refuses(bool (*check)(const std::string&, std::string&),
  const std::string& name, const std::string& bytes, const std::string& says)
{
  const std::string path = this->Write(name, bytes);
  std::string problem;
  if (check(path, problem))
  {
    return ::testing::AssertionFailure() << name << " was accepted";
  }
  const ::testing::AssertionResult oneLine = OneLineNaming(problem, path);
  if (!oneLine)
  {
    return oneLine;
  }
  if (problem.find(says) == std::string::npos)
  {
    return ::testing::AssertionFailure() << "'" << says << "' not said in: " << problem;
  }
  return ::testing::AssertionSuccess();
}

const char* const AsciiPlyHeader = "ply\n"
                                   "format ascii 1.0\n"
                                   "element vertex 3\n"
                                   "property float x\n"
                                   "property float y\n"
                                   "property float z\n"
                                   "element face 1\n"
                                   "property list uchar int vertex_indices\n"
                                   "end_header\n";
const char* const AsciiPlyVertices = "0 0 0\n1 0 0\n0 1 0\n";

// A binary STL of one triangle whose header declares `triangles` of them.
std::string BinaryStl(const float (&corners)[9], std::uint32_t triangles)
{
  std::string bytes(84, '\0');
  std::memcpy(&bytes[80], &triangles, 4);
  const float normal[3] = { 0, 0, 1 };
  bytes.append(reinterpret_cast<const char*>(normal), sizeof(normal));
  bytes.append(reinterpret_cast<const char*>(corners), sizeof(corners));
  bytes.append(2, '\0');
  return bytes;
}

const char* const LegacyPolyData = "# vtk DataFile Version 3.0\n"
                                   "triangle\n"
                                   "ASCII\n"
                                   "DATASET POLYDATA\n"
                                   "POINTS 3 float\n"
                                   "0 0 0 1 0 0 0 1 0\n";
}

//------------------------------------------------------------------------------
TEST(ReadText, WordsNumbersAndExtensions)
{
  EXPECT_EQ(Lower("PLY Binary"), "ply binary");
  EXPECT_EQ(Trim(" \t value \r\n"), "value");
  EXPECT_EQ(Trim(" \r\n"), "");
  EXPECT_EQ(Extension("/data/Bunny.PLY"), "ply");
  EXPECT_EQ(Extension("/data.d/quarter"), "");
  EXPECT_EQ(SplitWords(" a\tb\rc "), (std::vector<std::string>{ "a", "b", "c" }));
  EXPECT_EQ(Words("a\nb  c"), (std::vector<std::string>{ "a", "b", "c" }));

  long long integer = 0;
  EXPECT_TRUE(ParseInteger("-12", integer));
  EXPECT_EQ(integer, -12);
  EXPECT_FALSE(ParseInteger("12x", integer));
  EXPECT_FALSE(ParseInteger("99999999999999999999", integer));
  double real = 0;
  EXPECT_TRUE(ParseReal("1.5e3", real));
  EXPECT_EQ(real, 1500.0);
  EXPECT_FALSE(ParseReal("", real));
  std::uint64_t count = 0;
  EXPECT_TRUE(ParseCount("3000000000", count));
  EXPECT_EQ(count, 3000000000ull);
  EXPECT_FALSE(ParseCount("-1", count));
  EXPECT_FALSE(ParseCount("12345678901234567890", count)); // 20 digits may overflow
}

//------------------------------------------------------------------------------
TEST(ReadSupport, SizesAndMessages)
{
  const std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(SaturatingProduct({ 3, 4, 5 }), 60u);
  EXPECT_EQ(SaturatingProduct({ 1ull << 40, 1ull << 40 }), most);
  EXPECT_EQ(ByteCount(812), "812 bytes");
  EXPECT_EQ(ByteCount(42000), "42.0 kB");
  EXPECT_EQ(ByteCount(42000000), "42.0 MB");
  EXPECT_NE(ByteCount(48000000000ull).find(" GB"), std::string::npos);
  EXPECT_GT(MemoryLimit(), 0u);
  EXPECT_EQ(CannotRead("a.ply", "why"), "cannot read 'a.ply': why");
  EXPECT_EQ(Folder("dir/a.mhd"), "dir");
  EXPECT_EQ(Folder("a.mhd"), ".");
  EXPECT_EQ(BesideHeader("dir/a.mhd", "a.raw"), "dir/a.raw");
  EXPECT_EQ(BesideHeader("dir/a.mhd", "/abs/a.raw"), "/abs/a.raw");
}

//------------------------------------------------------------------------------
TEST_F(Files, InputFileMustBeANonEmptyRegularFile)
{
  std::string problem;
  EXPECT_TRUE(CheckInputFile(this->Write("a.ply", "ply\n"), problem)) << problem;

  const std::string missing = this->Work + "/missing.ply";
  EXPECT_FALSE(CheckInputFile(missing, problem));
  EXPECT_TRUE(OneLineNaming(problem, missing));
  EXPECT_NE(problem.find("cannot open"), std::string::npos) << problem;

  EXPECT_FALSE(CheckInputFile(this->Work, problem));
  EXPECT_NE(problem.find("it is a directory"), std::string::npos) << problem;

  EXPECT_TRUE(this->Refuses(CheckInputFile, "empty.ply", "", "the file is empty"));
}

//------------------------------------------------------------------------------
TEST(PlyHeader, ParsedStrictlyAndLaidOutAsVTKReads)
{
  std::istringstream good(AsciiPlyHeader);
  PlyHeader header;
  size_t rowsEnd = 0;
  std::string why;
  ASSERT_TRUE(ParsePlyHeader(good, header, why)) << why;
  ASSERT_EQ(header.Elements.size(), 2u);
  EXPECT_EQ(header.Elements[0].Count, 3u);
  EXPECT_EQ(header.Elements[1].Properties[0].ValueType, PlyType::Int32);
  EXPECT_TRUE(CheckPlyLayout(header, rowsEnd, why)) << why;
  EXPECT_EQ(rowsEnd, 2u);

  // VTK's reader reads on without end_header.
  std::istringstream unended("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  PlyHeader unendedHeader;
  EXPECT_FALSE(ParsePlyHeader(unended, unendedHeader, why));
  EXPECT_EQ(why, "the file ends before end_header");

  // VTK's reader needs the vertices before the faces.
  std::istringstream facesFirst("ply\nformat ascii 1.0\n"
                                "element face 1\nproperty list uchar int vertex_indices\n"
                                "element vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nend_header\n");
  PlyHeader facesFirstHeader;
  ASSERT_TRUE(ParsePlyHeader(facesFirst, facesFirstHeader, why)) << why;
  EXPECT_FALSE(CheckPlyLayout(facesFirstHeader, rowsEnd, why));
  EXPECT_NE(why.find("its faces come before its vertices"), std::string::npos) << why;
}

//------------------------------------------------------------------------------
TEST_F(Files, PlyBodyChecked)
{
  std::string problem;
  const std::string good = this->Write(
    "good.ply", std::string(AsciiPlyHeader) + AsciiPlyVertices + "3 0 1 2\n");
  EXPECT_TRUE(CheckPlyFile(good, problem)) << problem;

  EXPECT_TRUE(this->Refuses(CheckPlyFile, "index.ply",
    std::string(AsciiPlyHeader) + AsciiPlyVertices + "3 0 1 5\n", "a face names vertex 5 of 3"));

  EXPECT_TRUE(this->Refuses(
    CheckPlyFile, "cut.ply", std::string(AsciiPlyHeader) + "0 0 0\n1 0", "bad PLY data"));

  EXPECT_TRUE(this->Refuses(CheckPlyFile, "nan.ply",
    std::string(AsciiPlyHeader) + "nan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "not finite"));
}

// A binary PLY triangle whose face lists int32 vertex `third` last.
std::string BinaryPlyTriangle(bool bigEndian, std::int32_t third)
{
  std::string ply = std::string("ply\nformat binary_") + (bigEndian ? "big" : "little") +
    "_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto append = [&](const void* value, size_t size) {
    const char* bytes = static_cast<const char*>(value);
    for (size_t i = 0; i < size; ++i)
    {
      ply += bytes[bigEndian ? size - 1 - i : i]; // this machine is little endian
    }
  };
  const float corners[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  for (const float c : corners)
  {
    append(&c, 4);
  }
  const unsigned char count = 3;
  append(&count, 1);
  for (const std::int32_t index : { 0, 1, third })
  {
    append(&index, 4);
  }
  return ply;
}

TEST_F(Files, PlyBinaryIndicesDecodedWithTheirSign)
{
  std::string problem;
  for (const bool bigEndian : { false, true })
  {
    SCOPED_TRACE(bigEndian ? "big endian" : "little endian");
    EXPECT_TRUE(CheckPlyFile(this->Write("good.ply", BinaryPlyTriangle(bigEndian, 2)), problem))
      << problem;
    EXPECT_TRUE(
      this->Refuses(CheckPlyFile, "negative.ply", BinaryPlyTriangle(bigEndian, -1), "-1"));
    EXPECT_TRUE(
      this->Refuses(CheckPlyFile, "past.ply", BinaryPlyTriangle(bigEndian, 3), "vertex 3 of 3"));
  }
}

//------------------------------------------------------------------------------
TEST_F(Files, StlSizeAndCoordinatesChecked)
{
  std::string problem;
  const float corners[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  const std::string good = this->Write("good.stl", BinaryStl(corners, 1));
  EXPECT_TRUE(CheckStlFile(good, problem)) << problem;

  // vtkSTLReader sizes its arrays from the declared count.
  EXPECT_TRUE(this->Refuses(
    CheckStlFile, "count.stl", BinaryStl(corners, 4000000), "declares 4000000 triangles"));

  const float infinite[9] = { 0, 0, 0, std::numeric_limits<float>::infinity(), 0, 0, 0, 1, 0 };
  EXPECT_TRUE(this->Refuses(CheckStlFile, "inf.stl", BinaryStl(infinite, 1), "not finite"));

  EXPECT_TRUE(this->Refuses(CheckStlFile, "ascii.stl",
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n",
    "line 5"));
}

//------------------------------------------------------------------------------
TEST_F(Files, ObjCornersNameExistingVertices)
{
  std::string problem;
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_TRUE(CheckObjFile(this->Write("good.obj", vertices + "f 1 2 3\nf -3 -2 -1\n"), problem))
    << problem;

  EXPECT_TRUE(
    this->Refuses(CheckObjFile, "past.obj", vertices + "f 1 2 4\n", "names vertex 4 of 3"));

  // vtkOBJReader indexes texture coordinates unchecked.
  EXPECT_TRUE(this->Refuses(CheckObjFile, "texture.obj", vertices + "vt 0 0\nf 1/1 2/2 3/1\n"));

  EXPECT_TRUE(
    this->Refuses(CheckObjFile, "before.obj", vertices + "f -4 2 3\n", "with only 3 before it"));
}

//------------------------------------------------------------------------------
TEST_F(Files, LegacySectionsWalked)
{
  std::string problem;
  const std::string good = this->Write(
    "good.vtk", std::string(LegacyPolyData) + "POLYGONS 1 4\n3 0 1 2\n");
  EXPECT_TRUE(CheckLegacyFile(good, problem)) << problem;

  // VTK's reader would allocate and zero-fill 36 GB for this line.
  EXPECT_TRUE(this->Refuses(
    CheckLegacyFile, "huge.vtk", std::string(LegacyPolyData) + "POLYGONS 1 3000000000\n3 0 1 2\n"));

  EXPECT_TRUE(this->Refuses(CheckLegacyFile, "outside.vtk",
    std::string(LegacyPolyData) + "POLYGONS 1 4\n3 0 1 7\n", "point 7"));

  EXPECT_TRUE(
    this->Refuses(CheckLegacyFile, "header.vtk", "# not vtk\n", "# vtk DataFile Version"));
}

//------------------------------------------------------------------------------
TEST_F(Files, MetaImageDataFileHoldsTheDeclaredBytes)
{
  std::string problem;
  const std::string header =
    "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = a.raw\n";
  this->Write("a.raw", std::string(8, '\x01'));
  const std::string good = this->Write("good.mhd", header);
  EXPECT_TRUE(CheckMetaImageFile(good, problem)) << problem;

  this->Write("short.raw", std::string(7, '\x01'));
  EXPECT_TRUE(this->Refuses(CheckMetaImageFile, "short.mhd",
    "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = short.raw\n",
    "short.raw"));

  // MetaIO only notes a missing data file, then hands on an empty image.
  EXPECT_TRUE(this->Refuses(CheckMetaImageFile, "missing.mhd",
    "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = none.raw\n",
    "none.raw"));

  // MetaIO allocates DimSize's product before it reads.
  EXPECT_TRUE(this->Refuses(CheckMetaImageFile, "huge.mhd",
    "NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\n"
    "ElementDataFile = a.raw\n",
    "of memory"));

  EXPECT_TRUE(this->Refuses(CheckMetaImageFile, "flat.mhd",
    "NDims = 2\nDimSize = 2 2\nElementType = MET_UCHAR\n", "NDims = 2"));
}

//------------------------------------------------------------------------------
TEST_F(Files, NrrdFieldsAndDataChecked)
{
  std::string problem;
  const std::string header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n";
  const std::string good = this->Write("good.nrrd", header + std::string(8, '\x01'));
  EXPECT_TRUE(CheckNrrdFile(good, problem)) << problem;

  EXPECT_TRUE(
    this->Refuses(CheckNrrdFile, "cut.nrrd", header + std::string(5, '\x01'), "declares 8 values"));

  // vtkNrrdReader indexes the sizes it was not given.
  EXPECT_TRUE(this->Refuses(CheckNrrdFile, "sizes.nrrd",
    "NRRD0004\ntype: uchar\nsizes: 2 2 2\nencoding: raw\n\n" + std::string(8, '\1')));

  // vtkNrrdReader loops forever on a pattern's step 0.
  EXPECT_TRUE(this->Refuses(CheckNrrdFile, "step.nhdr",
    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
    "data file: slice%d.raw 1 2 0\n\n",
    "a positive step"));
}

//------------------------------------------------------------------------------
TEST_F(Files, XMLDeclaredSizeAgainstTheFile)
{
  std::string problem;
  EXPECT_TRUE(this->Refuses(CheckXMLDeclaredSize, "huge.vtp",
    "<VTKFile type=\"PolyData\" version=\"1.0\">\n<PolyData>\n"
    "<Piece NumberOfPoints=\"1000000000\" NumberOfPolys=\"0\">\n</Piece>\n</PolyData>\n"
    "</VTKFile>\n"));

  EXPECT_TRUE(this->Refuses(CheckXMLDeclaredSize, "not.vtp", "solid\n", "not a VTK XML file"));

  EXPECT_TRUE(CheckXMLDeclaredSize(Data + "/meshes/horse.vtp", problem)) << problem;
}

//------------------------------------------------------------------------------
TEST_F(Files, MeshReaderReadsTheSamplesAndRefusesDamage)
{
  std::string problem;
  for (const char* name : { "bunny.ply", "cow.obj", "horse.vtp", "Human.vtp" })
  {
    vtkSmartPointer<vtkPolyData> mesh = ReadMesh(Data + "/meshes/" + name, problem);
    ASSERT_TRUE(mesh) << name << ": " << problem;
    EXPECT_GT(mesh->GetNumberOfCells(), 0) << name;
  }

  const std::string index = this->Write(
    "index.ply", std::string(AsciiPlyHeader) + AsciiPlyVertices + "3 0 1 5\n");
  EXPECT_FALSE(ReadMesh(index, problem));
  EXPECT_TRUE(OneLineNaming(problem, index));

  EXPECT_FALSE(ReadMesh(this->Write("mesh.xyz", "0 0 0\n"), problem));
  EXPECT_NE(problem.find("unsupported file type '.xyz'"), std::string::npos) << problem;

  // A legacy file of points alone holds no surface to show.
  const std::string points = this->Write("points.vtk", LegacyPolyData);
  EXPECT_FALSE(ReadMesh(points, problem));
  EXPECT_TRUE(OneLineNaming(problem, points));
}

//------------------------------------------------------------------------------
TEST_F(Files, VolumeReaderReadsTheSamplesAndRefusesDamage)
{
  EXPECT_TRUE(IsVolumePath(Data + "/volumes/hydrogen.vti"));
  EXPECT_TRUE(IsVolumePath(Data + "/volumes/HeadMRVolume.mhd"));
  EXPECT_TRUE(IsVolumePath(Data + "/volumes/carotid.vtk"));
  EXPECT_TRUE(IsVolumePath(Data + "/volumes/headsq/quarter.1"));
  EXPECT_FALSE(IsVolumePath(Data + "/meshes/bunny.ply"));

  std::string problem;
  for (const char* name :
    { "hydrogen.vti", "HeadMRVolume.mhd", "carotid.vtk", "ironProt.vtk", "headsq/quarter.1" })
  {
    vtkSmartPointer<vtkImageData> image = ReadVolume(Data + "/volumes/" + name, problem);
    ASSERT_TRUE(image) << name << ": " << problem;
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_GT(dims[2], 1) << name;
  }

  const std::string cut = this->Write(
    "cut.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n\1\1");
  EXPECT_FALSE(ReadVolume(cut, problem));
  EXPECT_TRUE(OneLineNaming(problem, cut));

  // A 2D image is not a volume.
  const std::string flat = this->Write(
    "flat.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 1\nencoding: raw\n\n\1\1\1\1");
  EXPECT_FALSE(ReadVolume(flat, problem));
  EXPECT_TRUE(OneLineNaming(problem, flat));
}
