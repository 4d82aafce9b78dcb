#include "PostFXBounds.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
double PostFXDemo::BoundsSize(const double bounds[6])
{
  return std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4], 1e-30 });
}

//------------------------------------------------------------------------------
double PostFXDemo::BoundsDiagonal(const double bounds[6])
{
  if (bounds[0] > bounds[1] || bounds[2] > bounds[3] || bounds[4] > bounds[5])
  {
    return 0.0; // uninitialized (VTK's empty bounds are inverted)
  }
  return std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
}

//------------------------------------------------------------------------------
void PostFXDemo::BoundsCenter(const double bounds[6], double center[3])
{
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);
  }
}
