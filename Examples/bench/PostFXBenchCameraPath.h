/**
 * postfx-bench --camera-path orbit|dolly|pan [--frames N]: AO in motion. The
 * camera moves along the path, one step a frame, over every bench scene and
 * over the default scene with a moving ball ("default-moving"); each frame is
 * compared with its own ray-traced reference. Writes DIR/temporal.csv (one row
 * per configuration and frame: scene,config,frame,rmse,flicker,changing_rmse,ms)
 * and DIR/temporal-<scene>-<path>.png (error against frame).
 *
 * - rmse: the frame's masked RMSE against its reference;
 * - flicker: the RMS of (AO_t - AO_t-1) - (Ref_t - Ref_t-1) over the pixels
 *   whose reference changed by at most 0.1 (the change the truth did not make);
 * - changing_rmse: the RMSE over the pixels whose reference changed by more
 *   (disocclusions, moving shadows: where a ghost would show);
 * - ms: the AO time of the frame (the fenced frame with AO minus the plain one).
 * Frames before the 6th warm the history up: the summary leaves them out.
 */
#ifndef PostFXBenchCameraPath_h
#define PostFXBenchCameraPath_h

#include "PostFXBenchSettings.h"

class vtkRenderWindow;

namespace PostFXBench
{
int RunCameraPath(vtkRenderWindow* window, const Settings& settings);
}

#endif
