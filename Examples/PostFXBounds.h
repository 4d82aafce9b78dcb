/**
 * The examples' one bounds helper: the size and centre of an axis-aligned
 * box given as VTK bounds (xmin, xmax, ymin, ymax, zmin, zmax), as the scenes
 * frame a mesh or volume with them. Shared by the scenes, the benchmarks, the
 * viewer and the tests.
 */
#ifndef PostFXBounds_h
#define PostFXBounds_h

namespace PostFXDemo
{
/**
 * The largest side of `bounds`, at least 1e-30 (so that a point or an empty
 * box still gives a positive scale to divide by).
 */
double BoundsSize(const double bounds[6]);

/** The length of the diagonal of `bounds` (0 for a point; 0 for uninitialized bounds). */
double BoundsDiagonal(const double bounds[6]);

/** The centre of `bounds`. */
void BoundsCenter(const double bounds[6], double center[3]);
}

#endif
