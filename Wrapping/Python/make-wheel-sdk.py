#!/usr/bin/env python3
"""Make a VTK wheel SDK for the `vtk` wheel installed in a Python environment.

PyPI's `vtk-sdk` has no Linux wheel (9.5.0 ships for macOS/CPython 3.10 only),
so on Linux the SDK is made here from VTK's own sources at the wheel's tag:

    make-wheel-sdk.py --vtk-source VTK_SRC --sdk-dir DIR [--python PY]

It configures VTK with the wheel's options (VTK_WHEEL_BUILD) and only the modules
PostFX uses, builds the wrapping tools and the wrapping hierarchy files, and
points every module library of the build tree at the wheel's own library: code
built against DIR links the wheel's libraries, so it shares the wheel's runtime.
Pass the VTK_DIR printed last to CMake.
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys

# The modules PostFX::RenderPasses and PostFX::Filters use, and the wrapping.
MODULES = [
    "CommonCore", "CommonDataModel", "CommonMath", "CommonExecutionModel",
    "CommonTransforms", "FiltersCore", "RenderingCore", "RenderingOpenGL2",
    "RenderingVolume", "RenderingVolumeOpenGL2", "glad",
    "Python", "WrappingPythonCore",
]


def wheel_info(python):
    """Version and library folder of the vtk wheel that `python` imports."""
    code = ("import os, vtkmodules, vtkmodules.vtkCommonCore as c;"
            "print(c.vtkVersion.GetVTKVersion());"
            "print(os.path.dirname(vtkmodules.__file__))")
    out = subprocess.run([python, "-c", code], check=True, capture_output=True,
                         text=True).stdout.split("\n")
    return out[0].strip(), pathlib.Path(out[1].strip())


def source_version(src):
    text = (src / "CMake" / "vtkVersion.cmake").read_text()
    parts = [re.search(r"set\(VTK_%s_VERSION (\d+)\)" % p, text).group(1)
             for p in ("MAJOR", "MINOR", "BUILD")]
    return ".".join(parts)


def configure(src, sdk, python):
    args = [
        "cmake", "-S", str(src), "-B", str(sdk), "-G", "Ninja",
        "-DCMAKE_BUILD_TYPE=Release",
        # The options of VTK's wheel builds (.gitlab/ci/configure_wheel.cmake).
        "-DVTK_WHEEL_BUILD=ON", "-DVTK_INSTALL_SDK=ON", "-DVTK_DEBUG_LEAKS=OFF",
        "-DVTK_DISPATCH_SOA_ARRAYS=ON", "-DVTK_ENABLE_REMOTE_MODULES=OFF",
        "-DVTK_BUILD_PYI_FILES=OFF", "-DVTK_BUILD_TESTING=OFF",
        "-DVTK_BUILD_ALL_MODULES=OFF",
        "-DPython3_EXECUTABLE=" + python, "-DPython3_FIND_STRATEGY=LOCATION",
    ]
    for group in ("Imaging", "MPI", "Qt", "Rendering", "StandAlone", "Views", "Web"):
        args.append("-DVTK_GROUP_ENABLE_%s=DONT_WANT" % group)
    args += ["-DVTK_MODULE_ENABLE_VTK_%s=YES" % m for m in MODULES]
    subprocess.run(args, check=True)


def link_wheel_libraries(sdk, wheel_libs):
    """Point the build tree's imported library paths at the wheel's libraries."""
    targets = list(sdk.glob("vtk-*.data/headers/cmake/*-targets.cmake"))
    paths = set()
    for f in targets:
        paths.update(re.findall(r'IMPORTED_LOCATION_\w+ "([^"]+\.so[^"]*)"', f.read_text()))
    missing = []
    for p in sorted(paths):
        lib = wheel_libs / os.path.basename(p)
        if not lib.exists():
            missing.append(lib.name)
            continue
        p = pathlib.Path(p)
        if p.exists() and not p.is_symlink():
            continue  # built here for the wrapping tools
        p.parent.mkdir(parents=True, exist_ok=True)
        if p.is_symlink():
            p.unlink()
        p.symlink_to(lib)
    if missing:
        sys.exit("the vtk wheel has no " + ", ".join(missing))
    return len(paths)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vtk-source", required=True, type=pathlib.Path,
                        help="VTK's sources at the tag of the installed vtk wheel")
    parser.add_argument("--sdk-dir", required=True, type=pathlib.Path)
    parser.add_argument("--python", default=sys.executable,
                        help="the Python whose vtk wheel the SDK is for")
    parser.add_argument("--jobs", default="2")
    opts = parser.parse_args()
    src, sdk = opts.vtk_source.resolve(), opts.sdk_dir.resolve()

    wheel_version, wheel_libs = wheel_info(opts.python)
    if source_version(src) != wheel_version:
        sys.exit("VTK sources are %s, the vtk wheel is %s: check out tag v%s"
                 % (source_version(src), wheel_version, wheel_version))
    configure(src, sdk, opts.python)
    # Only the code generators are built; the libraries are the wheel's.
    targets = subprocess.run(["ninja", "-C", str(sdk), "-t", "targets", "all"], check=True,
                             capture_output=True, text=True).stdout
    hierarchy = re.findall(r"^(vtk\w+-hierarchy):", targets, re.M)
    subprocess.run(["cmake", "--build", str(sdk), "-j", opts.jobs, "--target",
                    "WrapHierarchy", "WrapPython", "WrapPythonInit"] + hierarchy, check=True)
    count = link_wheel_libraries(sdk, wheel_libs)
    vtk_dir = next(sdk.glob("vtk-*.data/headers/cmake"))
    print("%d libraries of the vtk %s wheel linked; VTK_DIR=%s" % (count, wheel_version, vtk_dir))


if __name__ == "__main__":
    main()
