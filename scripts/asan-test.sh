#!/usr/bin/env bash
# AddressSanitizer run of the rendering and unit tests (not part of CI's time
# budget: it rebuilds everything). Memory errors fail the run; leak reports are
# failed only when a leaked block was allocated from VTK or PostFX code, because
# Mesa's llvmpipe leaks a few blocks from JIT modules it has already unloaded.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
build=build-asan
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOSTFX_ENABLE_ASAN=ON -DPOSTFX_WRAP_PYTHON=OFF
cmake --build "$build" --parallel "$(nproc)"
xvfb="bash $(cd "$(dirname "$0")" && pwd)/with-xvfb.sh"
(cd "$build" && ASAN_OPTIONS=detect_leaks=0 eval "$xvfb" ctest -L "'render|unit'" --output-on-failure)
failed=0
for test in $("$build/bin/PostFXCxxTests" 2>&1 | grep -oE 'Test[A-Za-z]+'); do
  log=$(ASAN_OPTIONS=detect_leaks=1 eval "$xvfb" "$build/bin/PostFXCxxTests" "$test" \
    -D Testing/Data -T "$build" -V "Testing/Data/Baseline/$test.png" 2>&1 || true)
  # A frame of ours or VTK's is a symbolized function ("#3 0x... in vtkFoo::Bar").
  # Not a bare "(module+offset)": llvmpipe's leaked JIT blocks were allocated
  # from code since unloaded, and the symbolizer names whatever is mapped at that
  # address now (seen: the test binary itself, libopenvdb).
  if grep -qE '^\s+#[0-9]+ 0x[0-9a-f]+ in [^ ]*(vtk|PostFX)' <<<"$(grep -A30 'leak of' <<<"$log")"; then
    echo "LEAK in $test:"; grep -A30 'leak of' <<<"$log" | head -40
    failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "asan: no memory errors, no leaks from VTK or PostFX code"
exit "$failed"
