// Damaged input files get an error, not a crash (docs/user-guide.md).
//
// Generates damaged copies of every format postfx-view reads, from the good
// samples in Testing/Data and small samples made here (ASCII and big-endian
// PLY, STL, legacy meshes, NRRD, MetaImage, ASCII XML): truncations at many
// offsets (some inside the header), flipped bytes, random bytes, bad indices,
// NaN and Inf coordinates, empty files, directories, an unreadable file,
// headers declaring huge counts and headers naming missing data files. Runs
// postfx-view on each (fork + exec, a time limit each) and checks:
//   refused:  exit code not 0, not killed by a signal, within the time limit,
//             and exactly one line of output, naming the file;
//   either:   (flipped bytes, an OBJ cut between faces: may still be valid)
//             no signal, in time, and when refused, refused as above;
//   rendered: the good samples made here render (exit 0).
//
//   postfx-damaged-files --viewer PATH --data Testing/Data --work DIR [--jobs N] [--timeout S]
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkSphereSource.h"

#include <fcntl.h>
#include <linux/capability.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace
{
enum class Expect
{
  Refused,
  Either,
  Rendered
};

struct Case
{
  std::string Name;  // also the log's name
  std::string Input; // what --input gets
  Expect Outcome = Expect::Refused;
  std::string Named;     // must appear in the message (default: Input)
  bool WithoutFileOverride = false; // root's power to read any file dropped (the unreadable-file case)
};

struct Settings
{
  std::string Viewer, Data, Work;
  int Jobs = 2;
  double Timeout = 20.0;
};

std::string Read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary)
    .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  if (at == std::string::npos)
  {
    std::cerr << "generator: '" << from << "' not found\n";
    std::exit(2);
  }
  return text.replace(at, from.size(), to);
}

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Extension(const std::string& path)
{
  return Lower(fs::path(path).extension().string().substr(1));
}

// The cases and the files they read, written under the work folder.
class Generator
{
public:
  Generator(const Settings& s)
    : S(s)
    , Random(20261215)
  {}

  std::vector<Case> Cases;

  std::string Path(const std::string& name) const { return this->S.Work + "/" + name; }

  void Add(const std::string& name, const std::string& input, Expect outcome,
    const std::string& named = "")
  {
    this->Cases.push_back(Case{ name, input, outcome, named.empty() ? input : named, false });
  }

  // A file of `bytes` named `name`, refused (or as `outcome` says).
  void File(const std::string& name, const std::string& bytes, Expect outcome = Expect::Refused)
  {
    Write(this->Path(name), bytes);
    this->Add(name, this->Path(name), outcome);
  }

  // `count` truncations of `good` (saved as stem-cut-OFFSET.ext): a few inside
  // the first `header` bytes, the rest spread up to 95% of the file.
  void Truncations(const std::string& stem, const std::string& ext, const std::string& good,
    size_t header, int count, Expect outcome = Expect::Refused,
    size_t eitherFrom = std::string::npos)
  {
    std::vector<size_t> cuts;
    const size_t last = good.size() * 95 / 100;
    header = std::min(header, last);
    // A file that is all header (.mhd, .nhdr) is cut only there.
    const int inHeader = header == last ? count : header > 3 ? std::min(3, count / 4 + 1) : 0;
    for (int i = 1; i <= inHeader; ++i)
    {
      cuts.push_back(header * i / (inHeader + (header == last ? 0 : 1)));
    }
    const int inBody = count - inHeader;
    for (int i = 0; i < inBody; ++i)
    {
      cuts.push_back(header + (last - header) * i / std::max(1, inBody - 1));
    }
    for (size_t cut : cuts)
    {
      cut = std::max<size_t>(cut, 1);
      this->File(stem + "-cut-" + std::to_string(cut) + "." + ext, good.substr(0, cut),
        cut >= eitherFrom ? Expect::Either : outcome);
    }
  }

  // Six bytes flipped at random places after the first `header` bytes (and,
  // `inHeaderToo`, before them). Valid or not, never a crash.
  void Flips(const std::string& stem, const std::string& ext, const std::string& good,
    size_t header, bool inHeaderToo = false)
  {
    for (int round = inHeaderToo ? 0 : 1; round < 2; ++round)
    {
      const bool head = round == 0;
      const size_t from = head || header >= good.size() ? 0 : header,
                   to = head ? header : good.size();
      if (to < from + 8)
      {
        continue;
      }
      std::string bytes = good;
      for (int k = 0; k < 6; ++k)
      {
        const size_t at = from + this->Random() % (to - from);
        bytes[at] = static_cast<char>(bytes[at] ^ (1 + this->Random() % 255));
      }
      this->File(stem + (head ? "-flip-header." : "-flip-body.") + ext, bytes, Expect::Either);
    }
  }

  std::string RandomBytes(size_t size)
  {
    std::string bytes(size, '\0');
    for (char& c : bytes)
    {
      c = static_cast<char>(this->Random() & 0xff);
    }
    return bytes;
  }

  const Settings& S;
  std::mt19937 Random;
};

size_t After(const std::string& text, const std::string& marker)
{
  const size_t at = text.find(marker);
  return at == std::string::npos ? 0 : at + marker.size();
}

//------------------------------------------------------------------------------
// Small samples.
const char* const TetraAsciiPly =
  "ply\nformat ascii 1.0\ncomment a tetrahedron\n"
  "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
  "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string TetraBigEndianPly()
{
  std::string bytes = "ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 4\n"
                      "property list uchar int vertex_indices\nend_header\n";
  const float points[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  const int faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  auto put32 = [&bytes](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
      bytes += static_cast<char>((v >> s) & 0xff);
  };
  for (const auto& p : points)
    for (float c : p)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &c, 4);
      put32(bits);
    }
  for (const auto& f : faces)
  {
    bytes += '\3';
    for (int i : f)
      put32(static_cast<std::uint32_t>(i));
  }
  return bytes;
}

const char* const TetraGridVtk =
  "# vtk DataFile Version 4.2\na tetrahedron\nASCII\nDATASET UNSTRUCTURED_GRID\n"
  "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
  "CELL_TYPES 1\n10\n";

const char* const TetraAsciiVtp =
  "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
  "byte_order=\"LittleEndian\">\n"
  "<PolyData><Piece NumberOfPoints=\"4\" NumberOfPolys=\"4\">\n"
  "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
  "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
  "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 2 1 0 1 3 0 3 2 1 2 "
  "3</DataArray>\n"
  "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3 6 9 12</DataArray></Polys>\n"
  "</Piece></PolyData></VTKFile>\n";

// A 3 x 3 x 3 image of floats, ASCII.
const char* const CubeAsciiVti =
  "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
  "byte_order=\"LittleEndian\">\n"
  "<ImageData WholeExtent=\"0 2 0 2 0 2\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
  "<Piece Extent=\"0 2 0 2 0 2\"><PointData Scalars=\"s\">\n"
  "<DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">0 1 0 1 2 1 0 1 0 1 2 1 2 4 2 1 2 1 0 1 "
  "0 1 2 1 0 1 0</DataArray>\n"
  "</PointData></Piece></ImageData></VTKFile>\n";

const char* const TriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";

// A 24 x 20 x 16 unsigned short volume, little endian: a soft ball.
std::string SmallVolume()
{
  std::string bytes;
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 24; ++x)
      {
        const double r =
          std::sqrt((x - 11.5) * (x - 11.5) + (y - 9.5) * (y - 9.5) + (z - 7.5) * (z - 7.5));
        const int v = std::max(0, static_cast<int>(1000 - 120 * r));
        bytes += static_cast<char>(v & 0xff);
        bytes += static_cast<char>(v >> 8);
      }
  return bytes;
}

const char* const SmallNrrdHeader =
  "NRRD0004\n# a soft ball\ntype: ushort\ndimension: 3\nsizes: 24 20 16\n"
  "spacings: 1 1 1.5\nencoding: raw\nendian: little\n";
const char* const SmallMhaHeader =
  "ObjectType = Image\nNDims = 3\nDimSize = 24 20 16\nElementSpacing = 1 1 1.5\n"
  "ElementType = MET_USHORT\nElementByteOrderMSB = False\nElementDataFile = LOCAL\n";

//------------------------------------------------------------------------------
// Cases per format.
void MeshCases(Generator& g)
{
  const std::string& data = g.S.Data;
  // PLY: the ASCII bunny, a binary bunny, small ASCII and big-endian files.
  const std::string bunny = Read(data + "/meshes/bunny.ply");
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName((data + "/meshes/bunny.ply").c_str());
    reader->Update();
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileTypeToBinary();
    writer->SetDataByteOrderToLittleEndian();
    writer->SetFileName(g.Path("bunny-binary.ply").c_str());
    writer->Write();
  }
  const std::string bunnyBinary = Read(g.Path("bunny-binary.ply"));
  g.Add("bunny-binary.ply", g.Path("bunny-binary.ply"), Expect::Rendered);
  g.File("tetra-ascii.ply", TetraAsciiPly, Expect::Rendered);
  g.File("tetra-be.ply", TetraBigEndianPly(), Expect::Rendered);
  g.Truncations("bunny", "ply", bunny, After(bunny, "end_header\n"), 20);
  g.Truncations("bunny-binary", "ply", bunnyBinary, After(bunnyBinary, "end_header\n"), 6);
  g.Truncations("tetra-ascii", "ply", TetraAsciiPly, After(TetraAsciiPly, "end_header\n"), 3);
  g.Truncations(
    "tetra-be", "ply", TetraBigEndianPly(), After(TetraBigEndianPly(), "end_header\n"), 3);
  g.Flips("bunny", "ply", bunny, After(bunny, "end_header\n"), true);
  g.Flips("bunny-binary", "ply", bunnyBinary, After(bunnyBinary, "end_header\n"), true);
  const std::string triangle =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
    "end_header\n0 0 0\n1 0 0\n0 1 0\n";
  g.File("ply-face-names-vertex-7-of-3.ply", triangle + "3 0 1 7\n");
  g.File("ply-negative-index.ply", triangle + "3 0 -1 2\n");
  g.File("ply-short-face-row.ply", triangle + "3 0 1\n");
  g.File("ply-missing-last-line-end.ply", triangle + "3 0 1 2");
  g.File("ply-blank-body-line.ply", Replace(triangle, "1 0 0\n", "\n1 0 0\n") + "3 0 1 2\n");
  g.File("ply-nan-coordinate.ply", Replace(triangle, "1 0 0\n", "nan 0 0\n") + "3 0 1 2\n");
  g.File("ply-inf-coordinate.ply", Replace(triangle, "1 0 0\n", "1 inf 0\n") + "3 0 1 2\n");
  g.File("ply-not-a-number.ply", Replace(triangle, "1 0 0\n", "1 zero 0\n") + "3 0 1 2\n");
  g.File("ply-vertex-4000000000.ply",
    Replace(bunny, "element vertex 35947", "element vertex 4000000000"));
  g.File("ply-vertex-2000000000.ply",
    Replace(bunny, "element vertex 35947", "element vertex 2000000000"));
  g.File("ply-vertex-negative.ply",
    Replace(triangle, "element vertex 3", "element vertex -5") + "3 0 1 2\n");
  g.File("ply-binary-vertex-4000000000.ply",
    Replace(bunnyBinary, "element vertex 35947", "element vertex 4000000000"));
  g.File("ply-binary-face-2000000000.ply",
    Replace(bunnyBinary, "element face 69451", "element face 2000000000"));
  g.File("ply-face-before-vertex.ply",
    "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex "
    "3\n"
    "property float x\nproperty float y\nproperty float z\nend_header\n3 0 1 2\n0 0 0\n1 0 0\n0 1 "
    "0\n");
  g.File("ply-no-x.ply", Replace(triangle, "property float x", "property float q") + "3 0 1 2\n");
  g.File("ply-x-is-a-list.ply",
    Replace(triangle, "property float x", "property list uchar float x") + "3 0 1 2\n");
  g.File(
    "ply-bad-type.ply", Replace(triangle, "property float y", "property float128 y") + "3 0 1 2\n");
  g.File("ply-no-end-header.ply", Replace(triangle, "end_header\n", "") + "3 0 1 2\n");
  {
    // Binary: the first face's first index (after its count byte), then the
    // first vertex's x, patched.
    const size_t body = After(bunnyBinary, "end_header\n");
    std::string index = bunnyBinary;
    const size_t face = body + 35947 * 12 + 1;
    index[face] = index[face + 1] = index[face + 2] = '\x7f';
    g.File("ply-binary-index-out-of-range.ply", index);
    std::string nan = bunnyBinary;
    const std::uint32_t bits = 0x7fc00000u;
    std::memcpy(&nan[body], &bits, 4);
    g.File("ply-binary-nan-coordinate.ply", nan);
    std::string be = TetraBigEndianPly();
    be[be.size() - 1] = '\x09'; // the last face's last index: 9 of 4
    g.File("ply-binary-be-index-out-of-range.ply", be);
  }

  // XML polydata: compressed (horse) and raw appended (Human) samples.
  const std::string horse = Read(data + "/meshes/horse.vtp");
  const std::string human = Read(data + "/meshes/Human.vtp");
  g.Add("human.vtp", data + "/meshes/Human.vtp", Expect::Rendered);
  g.File("tetra-ascii.vtp", TetraAsciiVtp, Expect::Rendered);
  g.Truncations("horse", "vtp", horse, After(horse, "<AppendedData"), 3);
  g.Truncations("human", "vtp", human, After(human, "<AppendedData"), 3);
  g.Flips("horse", "vtp", horse, After(horse, "<AppendedData"), true);
  g.File("vtp-points-4000000000-compressed.vtp",
    Replace(horse, "NumberOfPoints=\"33936\"", "NumberOfPoints=\"4000000000\""));
  g.File("vtp-points-900000000-raw.vtp",
    Replace(human, "NumberOfPoints=\"17665\"", "NumberOfPoints=\"900000000\""));
  g.File("vtp-index-out-of-range.vtp",
    Replace(TetraAsciiVtp, "1 2 3</DataArray>", "1 2 30</DataArray>"));
  g.File("vtp-negative-index.vtp", Replace(TetraAsciiVtp, "0 2 1 0", "0 -2 1 0"));
  g.File("vtp-offsets-out-of-order.vtp", Replace(TetraAsciiVtp, "3 6 9 12", "3 9 6 12"));
  g.File("vtp-offsets-past-end.vtp", Replace(TetraAsciiVtp, "3 6 9 12", "3 6 9 40"));
  g.File("vtp-nan-point.vtp", Replace(TetraAsciiVtp, "0 0 0 1 0 0", "0 0 0 nan 0 0"));

  // OBJ: cut among the faces it is a smaller valid mesh (either).
  const std::string cow = Read(data + "/meshes/cow.obj");
  const size_t firstFace = cow.find("\nf ") + 1;
  g.Truncations("cow", "obj", cow, cow.find("\nv ") + 1, 4, Expect::Refused, firstFace + 1);
  g.Flips("cow", "obj", cow, cow.find("\nv ") + 1);
  g.File("obj-face-index-out-of-range.obj", cow + "f 1 2 99999\n");
  g.File("obj-relative-index-out-of-range.obj", cow + "f -1 -2 -99999\n");
  g.File("obj-zero-index.obj", cow + "f 0 1 2\n");
  // Vertex 251 is the first face's first corner (an unused vertex is dropped).
  size_t v251 = 0;
  for (int i = 0; i < 251; ++i)
  {
    v251 = cow.find("\nv ", v251) + 1;
  }
  const std::string cowHead = cow.substr(0, v251), cowTail = cow.substr(cow.find('\n', v251));
  g.File("obj-nan-vertex.obj", cowHead + "v nan 2.3 0.5" + cowTail);
  g.File("obj-inf-vertex.obj", cowHead + "v 3.7 -inf 0.5" + cowTail);
  g.File("obj-texcoord-out-of-range.obj", std::string(TriangleObj) + "f 1/5 2/5 3/5\n");
  g.File("obj-normal-out-of-range.obj", std::string(TriangleObj) + "f 1//9 2//9 3//9\n");
  g.File("obj-bad-corner.obj", std::string(TriangleObj) + "f 1/x 2 3\n");
  g.File("obj-no-faces.obj", TriangleObj);

  // STL: ASCII and binary spheres.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  for (const bool ascii : { true, false })
  {
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputConnection(sphere->GetOutputPort());
    ascii ? writer->SetFileTypeToASCII() : writer->SetFileTypeToBinary();
    writer->SetFileName(g.Path(ascii ? "sphere-ascii.stl" : "sphere-binary.stl").c_str());
    writer->Write();
  }
  const std::string stlAscii = Read(g.Path("sphere-ascii.stl"));
  const std::string stlBinary = Read(g.Path("sphere-binary.stl"));
  g.Add("sphere-ascii.stl", g.Path("sphere-ascii.stl"), Expect::Rendered);
  g.Add("sphere-binary.stl", g.Path("sphere-binary.stl"), Expect::Rendered);
  g.Truncations("sphere-ascii", "stl", stlAscii, stlAscii.find("facet"), 3);
  g.Truncations("sphere-binary", "stl", stlBinary, 84, 3);
  g.Flips("sphere-binary", "stl", stlBinary, 84);
  {
    auto withCount = [&stlBinary](std::uint32_t count) {
      std::string bytes = stlBinary;
      std::memcpy(&bytes[80], &count, 4);
      return bytes;
    };
    g.File("stl-binary-count-1000000.stl", withCount(1000000));
    g.File("stl-binary-count-4000000000.stl", withCount(4000000000u));
    g.File("stl-binary-extra-bytes.stl", stlBinary + std::string(25, '\0'));
    std::string nan = stlBinary;
    const std::uint32_t bits = 0x7fc00000u;
    std::memcpy(&nan[84 + 12], &bits, 4);
    g.File("stl-binary-nan-vertex.stl", nan);
    const size_t vertex = stlAscii.find("vertex ") + 7;
    g.File(
      "stl-ascii-nan-vertex.stl", stlAscii.substr(0, vertex) + "nan " + stlAscii.substr(vertex));
  }

  // Legacy .vtk meshes: 5.1 ASCII and binary, 4.2 ASCII, an unstructured grid.
  for (const int version : { 51, 42 })
  {
    for (const bool ascii : { true, false })
    {
      if (version == 42 && !ascii)
        continue;
      vtkNew<vtkPolyDataWriter> writer;
      writer->SetInputConnection(sphere->GetOutputPort());
      writer->SetFileVersion(version);
      ascii ? writer->SetFileTypeToASCII() : writer->SetFileTypeToBinary();
      const std::string name = version == 42 ? "sphere-v42.vtk"
        : ascii                              ? "sphere-ascii.vtk"
                                             : "sphere-binary.vtk";
      writer->SetFileName(g.Path(name).c_str());
      writer->Write();
      g.Add(name, g.Path(name), Expect::Rendered);
    }
  }
  const std::string legacyAscii = Read(g.Path("sphere-ascii.vtk"));
  const std::string legacyBinary = Read(g.Path("sphere-binary.vtk"));
  const std::string legacy42 = Read(g.Path("sphere-v42.vtk"));
  g.File("tetra-grid.vtk", TetraGridVtk, Expect::Rendered);
  g.Truncations("sphere-ascii", "vtk", legacyAscii, After(legacyAscii, "POLYDATA\n"), 3);
  g.Truncations("sphere-binary", "vtk", legacyBinary, After(legacyBinary, "POLYDATA\n"), 3);
  g.Truncations("sphere-v42", "vtk", legacy42, After(legacy42, "POLYDATA\n"), 3);
  g.Truncations("tetra-grid", "vtk", TetraGridVtk, After(TetraGridVtk, "GRID\n"), 3);
  g.Flips("sphere-binary", "vtk", legacyBinary, After(legacyBinary, "POLYDATA\n"), true);
  const std::string poly42 =
    "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
    "0 0 0 1 0 0 0 1 0\n";
  g.File("vtk-v42-point-id-out-of-range.vtk", poly42 + "POLYGONS 1 4\n3 0 1 99\n");
  g.File("vtk-v42-negative-point-id.vtk", poly42 + "POLYGONS 1 4\n3 0 -1 2\n");
  g.File("vtk-v42-cell-size-past-list.vtk", poly42 + "POLYGONS 1 4\n9 0 1 2\n");
  g.File("vtk-v42-polygons-3000000000.vtk", poly42 + "POLYGONS 1 3000000000\n3 0 1 2\n");
  g.File("vtk-v42-cell-data-mismatch.vtk",
    poly42 + "POLYGONS 1 4\n3 0 1 2\nCELL_DATA 7\nSCALARS s float\nLOOKUP_TABLE default\n1\n");
  g.File("vtk-v51-point-id-out-of-range.vtk",
    "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 99\n");
  g.File("vtk-v51-offsets-past-end.vtk",
    "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 30\nCONNECTIVITY vtktypeint64\n0 1 2\n");
  g.File("vtk-nan-point.vtk",
    Replace(poly42, "1 0 0 0 1 0", "nan 0 0 0 1 0") + "POLYGONS 1 4\n3 0 1 2\n");
  g.File("vtk-points-4000000000.vtk",
    Replace(poly42, "POINTS 3 float", "POINTS 4000000000 float") + "POLYGONS 1 4\n3 0 1 2\n");
  g.File("vtk-binary-points-400000000.vtk",
    Replace(legacyBinary, "POINTS " + std::to_string(sphere->GetOutput()->GetNumberOfPoints()),
      "POINTS 400000000"));
  g.File("vtk-grid-point-id-out-of-range.vtk", Replace(TetraGridVtk, "4 0 1 2 3", "4 0 1 2 33"));
  g.File(
    "vtk-grid-bad-cell-type.vtk", Replace(TetraGridVtk, "CELL_TYPES 1\n10", "CELL_TYPES 1\n200"));
  g.File("vtk-grid-hexahedron-of-4-points.vtk",
    Replace(TetraGridVtk, "CELL_TYPES 1\n10", "CELL_TYPES 1\n12"));
  g.File("vtk-unknown-keyword.vtk", poly42 + "POLYGONZ 1 4\n3 0 1 2\n");
  g.File("vtk-not-a-dataset.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nFIELD f 0\n");
}

void VolumeCases(Generator& g)
{
  const std::string& data = g.S.Data;
  // XML image data (compressed) and a small ASCII one.
  const std::string hydrogen = Read(data + "/volumes/hydrogen.vti");
  g.File("cube-ascii.vti", CubeAsciiVti, Expect::Rendered);
  g.Truncations("hydrogen", "vti", hydrogen, After(hydrogen, "<DataArray"), 3);
  g.Flips("hydrogen", "vti", hydrogen, After(hydrogen, "<DataArray"), true);
  g.File("vti-extent-huge.vti",
    Replace(Replace(hydrogen, "WholeExtent=\"0 63 0 63 0 63\"",
              "WholeExtent=\"0 99999 0 99999 0 99999\""),
      "Extent=\"0 63 0 63 0 63\"", "Extent=\"0 99999 0 99999 0 99999\""));
  g.File("vti-nan-spacing.vti", Replace(CubeAsciiVti, "Spacing=\"1 1 1\"", "Spacing=\"nan 1 1\""));
  g.File("vti-inf-origin.vti", Replace(CubeAsciiVti, "Origin=\"0 0 0\"", "Origin=\"0 inf 0\""));
  g.File("vti-too-few-values.vti", Replace(CubeAsciiVti, "0 1 0</DataArray>", "</DataArray>"));
  g.File("vti-inf-scalars.vti", Replace(CubeAsciiVti, "2 4 2", "2 inf 2"));
  g.File("vti-flat.vti",
    Replace(Replace(CubeAsciiVti, "WholeExtent=\"0 2 0 2 0 2\"", "WholeExtent=\"0 2 0 2 0 0\""),
      "Extent=\"0 2 0 2 0 2\"", "Extent=\"0 2 0 2 0 0\""));

  // MetaImage: the MR head (.mhd + .raw) and a small .mha (LOCAL data).
  const std::string mhd = Read(data + "/volumes/HeadMRVolume.mhd");
  const std::string raw = Read(data + "/volumes/HeadMRVolume.raw");
  const std::string rawPath = fs::absolute(data + "/volumes/HeadMRVolume.raw").string();
  const std::string absoluteMhd =
    Replace(mhd, "ElementDataFile = HeadMRVolume.raw", "ElementDataFile = " + rawPath);
  g.Truncations("head-mr", "mhd", absoluteMhd, absoluteMhd.size(), 3);
  // A detached data file cut at 1/8 and 5/8 of its size, named by an intact header.
  const auto dataFileCuts = [&](const std::string& prefix, const std::string& header,
                              const std::string& dataName, const std::string& data,
                              const std::string& extension) {
    for (const size_t cut : { data.size() / 8, data.size() * 5 / 8 })
    {
      const std::string name = prefix + "-raw-cut-" + std::to_string(cut);
      Write(g.Path(name + ".raw"), data.substr(0, cut));
      g.File(name + extension, Replace(header, dataName, name + ".raw"));
    }
  };
  dataFileCuts("head-mr", mhd, "HeadMRVolume.raw", raw, ".mhd");
  g.Flips("head-mr", "mhd", absoluteMhd, absoluteMhd.size());
  g.File("mhd-missing-data-file.mhd", Replace(mhd, "HeadMRVolume.raw", "missing.raw"));
  g.File("mhd-dimsize-huge.mhd",
    Replace(absoluteMhd, "DimSize = 48 62 42", "DimSize = 100000 100000 100000"));
  g.File(
    "mhd-dimsize-two-values.mhd", Replace(absoluteMhd, "DimSize = 48 62 42", "DimSize = 48 62"));
  g.File("mhd-nan-spacing.mhd",
    Replace(absoluteMhd, "ElementSpacing = 4.000000e+000", "ElementSpacing = nan"));
  g.File("mhd-bad-element-type.mhd", Replace(absoluteMhd, "MET_UCHAR", "MET_BOGUS"));
  g.File("mhd-data-file-pattern.mhd",
    Replace(absoluteMhd, "ElementDataFile = " + rawPath, "ElementDataFile = slice%03d.raw 1 10 0"));
  g.File("mhd-data-file-is-a-directory.mhd", Replace(mhd, "HeadMRVolume.raw", "."));
  const std::string volume = SmallVolume();
  const std::string mha = std::string(SmallMhaHeader) + volume;
  g.File("small.mha", mha, Expect::Rendered);
  g.Truncations("small", "mha", mha, std::strlen(SmallMhaHeader), 3);
  g.Flips("small", "mha", mha, std::strlen(SmallMhaHeader));
  g.File("mha-dimsize-huge.mha", Replace(mha, "DimSize = 24 20 16", "DimSize = 24000 20000 16000"));

  // NRRD: attached (.nrrd) and detached (.nhdr + .raw) data.
  const std::string nrrd = std::string(SmallNrrdHeader) + "\n" + volume;
  const std::string nhdr = std::string(SmallNrrdHeader) + "data file: small-nhdr.raw\n";
  Write(g.Path("small-nhdr.raw"), volume);
  g.File("small.nrrd", nrrd, Expect::Rendered);
  g.File("small.nhdr", nhdr, Expect::Rendered);
  g.Add("headsq-quarter.nhdr", data + "/volumes/headsq/quarter.nhdr", Expect::Rendered);
  g.Truncations("small", "nrrd", nrrd, std::strlen(SmallNrrdHeader) + 1, 3);
  g.Truncations("small", "nhdr", nhdr, nhdr.size(), 3);
  dataFileCuts("small-nhdr", nhdr, "small-nhdr.raw", volume, ".nhdr");
  g.Flips("small", "nrrd", nrrd, std::strlen(SmallNrrdHeader) + 1);
  g.File("nrrd-sizes-huge.nrrd", Replace(nrrd, "sizes: 24 20 16", "sizes: 100000 100000 100000"));
  g.File("nrrd-two-sizes.nrrd", Replace(nrrd, "sizes: 24 20 16", "sizes: 24 20"));
  g.File("nrrd-sizes-before-dimension.nrrd",
    Replace(
      Replace(nrrd, "dimension: 3\n", ""), "spacings: 1 1 1.5", "spacings: 0 1 1.5\ndimension: 3"));
  g.File("nrrd-nan-spacing.nrrd", Replace(nrrd, "spacings: 1 1 1.5", "spacings: 1 nan 1.5"));
  g.File("nrrd-bad-type.nrrd", Replace(nrrd, "type: ushort", "type: quaternion"));
  g.File("nrrd-gzip-garbage.nrrd",
    Replace(std::string(SmallNrrdHeader), "encoding: raw", "encoding: gzip") + "\n" +
      g.RandomBytes(3000));
  g.File("nrrd-ascii-too-few-values.nrrd",
    Replace(std::string(SmallNrrdHeader), "encoding: raw", "encoding: ascii") + "\n1 2 3 4 5\n");
  g.File("nhdr-missing-data-file.nhdr", Replace(nhdr, "small-nhdr.raw", "missing.raw"));
  g.File("nhdr-data-file-empty.nhdr", Replace(nhdr, "data file: small-nhdr.raw", "data file: "));
  g.File("nhdr-pattern-step-0.nhdr",
    Replace(nhdr, "data file: small-nhdr.raw", "data file: slice%d.raw 1 16 0"));
  g.File("nhdr-pattern-format-attack.nhdr",
    Replace(nhdr, "data file: small-nhdr.raw", "data file: %s%s%s%s%n 1 16 1"));
  g.File("nhdr-pattern-missing-slices.nhdr",
    Replace(nhdr, "data file: small-nhdr.raw", "data file: slice%d.raw 1 16 1"));
  g.File("nhdr-list-missing-file.nhdr",
    Replace(nhdr, "data file: small-nhdr.raw", "data file: LIST\nmissing.raw\n"));

  // Legacy structured points: carotid (float, binary) and ironProt (bytes).
  for (const char* name : { "carotid", "ironProt" })
  {
    const std::string good = Read(data + "/volumes/" + name + ".vtk");
    const size_t header = After(good, "LOOKUP_TABLE default\n");
    g.Truncations(name, "vtk", good, header, 3);
    g.Flips(name, "vtk", good, header);
  }
  const std::string carotid = Read(data + "/volumes/carotid.vtk");
  const std::string iron = Read(data + "/volumes/ironProt.vtk");
  g.File("vtk-dimensions-huge.vtk",
    Replace(carotid, "DIMENSIONS 76 49 45", "DIMENSIONS 100000 100000 100000"));
  g.File("vtk-point-data-huge.vtk",
    Replace(Replace(carotid, "DIMENSIONS 76 49 45", "DIMENSIONS 2000 2000 1000"),
      "POINT_DATA 167580", "POINT_DATA 4000000000"));
  g.File("vtk-point-data-mismatch.vtk", Replace(iron, "POINT_DATA 314432", "POINT_DATA 1000"));
  g.File("vtk-nan-aspect-ratio.vtk",
    Replace(iron, "ASPECT_RATIO 1.0 1.0 1.0", "ASPECT_RATIO nan 1.0 1.0"));

  // The headsq slices: links to the good ones, one slice damaged.
  const std::string headsq = fs::absolute(data + "/volumes/headsq").string();
  auto slices = [&](
                  const std::string& name, int damaged, const std::string* bytes, bool directory) {
    const std::string folder = g.Path(name);
    fs::create_directories(folder);
    for (int i = 1; i <= 93; ++i)
    {
      const std::string slice = folder + "/quarter." + std::to_string(i);
      if (i != damaged)
        fs::create_symlink(headsq + "/quarter." + std::to_string(i), slice);
      else if (bytes)
        Write(slice, *bytes);
      else if (directory)
        fs::create_directory(slice);
    }
    const std::string named = folder + "/quarter." + std::to_string(damaged);
    g.Add(
      name, folder + "/quarter." + std::to_string(damaged == 1 ? 2 : 1), Expect::Refused, named);
  };
  const std::string slice40 = Read(headsq + "/quarter.40");
  const int damagedSlices[] = { 1, 40, 93 };
  for (int i = 0; i < 3; ++i)
  {
    const size_t cut = slice40.size() * (3 * i) / 8;
    const std::string bytes = slice40.substr(0, cut);
    slices("headsq-slice" + std::to_string(damagedSlices[i]) + "-cut-" + std::to_string(cut),
      damagedSlices[i], &bytes, false);
  }
  slices("headsq-slice50-missing", 50, nullptr, false);
  slices("headsq-slice7-directory", 7, nullptr, true);
}

void GenericCases(Generator& g)
{
  for (const char* ext : { "ply", "vtp", "stl", "obj", "vtk", "vti", "mhd", "nrrd" })
  {
    g.File(std::string("empty.") + ext, "");
  }
  for (const char* ext : { "ply", "vtp", "stl", "vtk", "nrrd" })
  {
    g.File(std::string("random.") + ext, g.RandomBytes(5000));
  }
  for (const char* ext : { "ply", "vti", "vtk" })
  {
    const std::string name = std::string("directory.") + ext;
    fs::create_directories(g.Path(name));
    g.Add(name, g.Path(name), Expect::Refused);
  }
  // Unreadable: mode 000. Root opens it anyway, so postfx-view runs without
  // the capabilities that let it (skipped, and said so, when they cannot be
  // dropped). Switching to another user instead fails in a private checkout.
  Write(g.Path("unreadable.ply"), TetraAsciiPly);
  ::chmod(g.Path("unreadable.ply").c_str(), 0);
  g.Add("unreadable.ply", g.Path("unreadable.ply"), Expect::Refused);
  g.Cases.back().WithoutFileOverride = true;
}

//------------------------------------------------------------------------------
// Running postfx-view.
struct Result
{
  bool TimedOut = false;
  int Status = 0;
  double Seconds = 0.0;
  std::string Output;
};

// The exit code of a child that could not drop its file-override capabilities.
const int SkippedCode = 125;

pid_t Launch(const Settings& s, const Case& c, const std::string& log)
{
  const std::string output = s.Work + "/out/" + c.Name + ".png";
  std::vector<std::string> args = { s.Viewer, "--size", "64x48", "--output", output, "--input",
    c.Input };
  const pid_t pid = ::fork();
  if (pid != 0)
  {
    return pid;
  }
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  // Out of the bounding set, root's capabilities to bypass file permissions
  // are not given back by execv; the uid stays, so the build folder stays reachable.
  if (c.WithoutFileOverride && ::geteuid() == 0 &&
    (::prctl(PR_CAPBSET_DROP, CAP_DAC_OVERRIDE, 0, 0, 0) != 0 ||
      ::prctl(PR_CAPBSET_DROP, CAP_DAC_READ_SEARCH, 0, 0, 0) != 0))
  {
    ::_exit(SkippedCode);
  }
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

std::vector<Result> RunAll(const Settings& s, const std::vector<Case>& cases)
{
  using Clock = std::chrono::steady_clock;
  std::vector<Result> results(cases.size());
  std::map<pid_t, std::pair<size_t, Clock::time_point>> running;
  size_t next = 0;
  while (next < cases.size() || !running.empty())
  {
    while (next < cases.size() && running.size() < static_cast<size_t>(s.Jobs))
    {
      const pid_t pid = Launch(s, cases[next], s.Work + "/logs/" + cases[next].Name + ".log");
      running[pid] = { next++, Clock::now() };
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done > 0 && running.count(done))
    {
      const auto [index, start] = running[done];
      running.erase(done);
      Result& r = results[index];
      r.Status = status;
      r.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
      r.Output = Read(s.Work + "/logs/" + cases[index].Name + ".log");
      continue;
    }
    for (auto& [pid, entry] : running)
    {
      if (std::chrono::duration<double>(Clock::now() - entry.second).count() > s.Timeout &&
        !results[entry.first].TimedOut)
      {
        results[entry.first].TimedOut = true;
        ::kill(pid, SIGKILL);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return results;
}

std::vector<std::string> NonEmptyLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      lines.push_back(line);
    }
  }
  return lines;
}

// "" when the result is what the case expects, else why not.
std::string Judge(const Case& c, const Result& r)
{
  if (r.TimedOut)
  {
    return "no answer within the time limit (killed)";
  }
  if (WIFSIGNALED(r.Status))
  {
    return std::string("killed by signal ") + std::to_string(WTERMSIG(r.Status)) + " (" +
      strsignal(WTERMSIG(r.Status)) + ")";
  }
  const int code = WIFEXITED(r.Status) ? WEXITSTATUS(r.Status) : -1;
  if (c.WithoutFileOverride && code == SkippedCode)
  {
    std::cout << "SKIP " << c.Name
              << ": running as root and cannot drop CAP_DAC_OVERRIDE, so a mode-000 file is "
                 "readable\n";
    return "";
  }
  if (code == SkippedCode || code == 127)
  {
    return "could not start postfx-view (exit " + std::to_string(code) + ")";
  }
  if (c.Outcome == Expect::Rendered)
  {
    return code == 0 ? "" : "a good file was refused (exit " + std::to_string(code) + ")";
  }
  if (code == 0)
  {
    return c.Outcome == Expect::Either ? "" : "a damaged file was accepted (exit 0)";
  }
  const std::vector<std::string> lines = NonEmptyLines(r.Output);
  if (lines.size() != 1)
  {
    return "refused with " + std::to_string(lines.size()) + " lines of output, not one";
  }
  if (lines[0].find(c.Named) == std::string::npos)
  {
    return "the message does not name " + c.Named;
  }
  return "";
}
}

int main(int argc, char* argv[])
{
  Settings s;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--viewer")
      s.Viewer = value;
    else if (flag == "--data")
      s.Data = value;
    else if (flag == "--work")
      s.Work = value;
    else if (flag == "--jobs")
      s.Jobs = std::max(1, std::atoi(value.c_str()));
    else if (flag == "--timeout")
      s.Timeout = std::atof(value.c_str());
  }
  if (s.Viewer.empty() || s.Data.empty() || s.Work.empty())
  {
    std::cerr << "usage: postfx-damaged-files --viewer PATH --data DIR --work DIR [--jobs N] "
                 "[--timeout S]\n";
    return 2;
  }
  s.Work = fs::absolute(s.Work).string();
  std::error_code ignored;
  fs::permissions(s.Work, fs::perms::all, ignored);
  fs::remove_all(s.Work, ignored);
  fs::create_directories(s.Work + "/logs");
  fs::create_directories(s.Work + "/out");
  // The unprivileged run must reach the work folder.
  fs::permissions(s.Work,
    fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
      fs::perms::others_exec);

  const auto start = std::chrono::steady_clock::now();
  Generator g(s);
  MeshCases(g);
  VolumeCases(g);
  GenericCases(g);
  const double generated =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<Result> results = RunAll(s, g.Cases);
  int failures = 0;
  std::map<Expect, int> counts;
  std::map<std::string, int> perFormat;
  for (size_t i = 0; i < g.Cases.size(); ++i)
  {
    const Case& c = g.Cases[i];
    ++counts[c.Outcome];
    ++perFormat[c.Name.rfind("headsq", 0) == 0 ? "headsq" : Extension(c.Input)];
    const std::string why = Judge(c, results[i]);
    if (!why.empty())
    {
      ++failures;
      const std::vector<std::string> lines = NonEmptyLines(results[i].Output);
      std::cout << "FAIL " << c.Name << ": " << why << "\n";
      for (size_t k = 0; k < lines.size() && k < 3; ++k)
      {
        std::cout << "    | " << lines[k].substr(0, 200) << "\n";
      }
    }
  }
  double slowest = 0.0;
  std::string slowestName;
  for (size_t i = 0; i < results.size(); ++i)
  {
    if (results[i].Seconds > slowest)
    {
      slowest = results[i].Seconds;
      slowestName = g.Cases[i].Name;
    }
  }
  const double total =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << g.Cases.size() << " cases (" << counts[Expect::Refused] << " must be refused, "
            << counts[Expect::Either] << " may be refused, " << counts[Expect::Rendered]
            << " must render), by input type:";
  for (const auto& [ext, n] : perFormat)
  {
    std::cout << " " << ext << " " << n;
  }
  std::cout << "\n"
            << failures << " failed; generated in " << generated << " s, all in " << total
            << " s; slowest " << slowestName << " " << slowest << " s\n";
  return failures == 0 ? 0 : 1;
}
