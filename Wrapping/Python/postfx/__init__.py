"""PostFX: screen-space ambient occlusion and bloom render passes for VTK.

    import vtkmodules.vtkRenderingOpenGL2  # the OpenGL backend, as for any VTK render
    from postfx import vtkPostFXSSAOPass, vtkPostFXBloomPass
"""
# VTK's modules that the wrapped classes derive from must be loaded first.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .PostFXRenderPasses import *  # noqa: F401,F403
from .PostFXFilters import *  # noqa: F401,F403
