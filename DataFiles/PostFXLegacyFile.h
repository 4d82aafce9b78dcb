/**
 * A check of legacy VTK files (.vtk) before vtkDataReader sees them, for the
 * mesh and volume readers. VTK 9.1's legacy readers allocate what a count
 * declares before reading (std::vector zero-fills it: a "POLYGONS 1
 * 3000000000" line takes 36 GB), read a missing allocation through a null
 * pointer, only warn on a short binary block (and show the partial data), and
 * follow the per-cell point counts of the pre-5.0 cell layout past the end of
 * their buffer.
 */
#ifndef PostFXLegacyFile_h
#define PostFXLegacyFile_h

#include <string>

namespace PostFXDemo
{
/**
 * Walk the file's sections (header, DATASET, points, cells, attributes,
 * field data) and check that every declared block is present in full, that
 * the counts agree (POINT_DATA with the points or dimensions, CELL_DATA with
 * the cells) and that pre-5.0 cell lists add up to their declared size with
 * point ids in range. String arrays are refused (their size is not declared).
 * False with `problem` (naming `path`) at the first fault.
 */
bool CheckLegacyFile(const std::string& path, std::string& problem);
}

#endif
