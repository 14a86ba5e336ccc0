#!/bin/sh
# Runs a test that needs an X server (VTK's and ParaView's render windows). Without one it exits
# 77, which ctest reports as skipped (SKIP_RETURN_CODE), saying why. ./slic test runs the suite
# under xvfb-run -a -s -noreset, so there every test runs.
if [ -z "${DISPLAY:-}" ]; then
  echo "skipped: this test renders and needs an X server, but DISPLAY is not set;" \
    "run ctest under xvfb-run -a -s -noreset (as ./slic test does)"
  exit 77
fi
exec "$@"
