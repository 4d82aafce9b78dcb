#!/bin/bash
# ctest's PostFX.Python.pip: a fresh venv, `pip install` of the source tree (the
# wheel vtk-postfx beside pip's vtk), then pytest on Testing/Python/pip.
#   run-pip-tests.sh SOURCE_DIR WORK_DIR
# Exits 77 (ctest: skipped) when pip cannot reach PyPI, or when this platform has
# no VTK wheel SDK and none can be made (see docs/python.md).
# POSTFX_PIP_PYTHON: the interpreter for the venv (default: python3 on PATH).
# POSTFX_VTK_SDK: the VTK_DIR of a VTK wheel SDK for the pinned vtk (docs/python.md).
set -euo pipefail
src=$(cd "$1" && pwd)
work=$2
python=${POSTFX_PIP_PYTHON:-python3}
mkdir -p "$work"

skip() { echo "SKIPPED: $*"; exit 77; }

vtk_pin=$(grep -o '"vtk==[0-9.]*"' "$src/pyproject.toml" | tr -d '"')

if [ -z "${POSTFX_VTK_SDK:-}" ]; then
  skip "no VTK wheel SDK for $vtk_pin here (PyPI's vtk-sdk ships none for Linux):" \
    "set POSTFX_VTK_SDK to the VTK_DIR of one (docs/python.md)"
fi

if ! "$python" -m pip --version > /dev/null 2>&1 || ! "$python" -m venv --help > /dev/null 2>&1; then
  skip "$python has no pip or venv module"
fi
if ! timeout 120 "$python" -m pip index versions vtk > /dev/null 2>&1; then
  skip "pip cannot reach PyPI (pip index versions vtk failed)"
fi
"$python" -m venv --clear "$work/venv"
venv_python=$work/venv/bin/python
"$venv_python" -m pip install -q "$vtk_pin" "pyvista>=0.44" pytest

CMAKE_BUILD_PARALLEL_LEVEL=${CMAKE_BUILD_PARALLEL_LEVEL:-2} \
  "$venv_python" -m pip install -q "$src"
# From WORK_DIR, so that nothing imports from the source tree.
cd "$work"
exec "$venv_python" -m pytest -v -s -p no:cacheprovider "$src/Testing/Python/pip"
