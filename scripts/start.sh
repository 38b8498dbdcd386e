#!/usr/bin/env bash
# Installs what is missing, builds, and starts dualcrane-studio on the built-in simulated drives.
# Extra arguments go to the studio (e.g. a config file). Without a display (no $DISPLAY and no
# $WAYLAND_DISPLAY) it runs under Xvfb when available, otherwise it prints the paper comparison.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset dev
# Only what the window needs (the studio, and the CLI for the fallback below): tests and
# benchmarks are scripts/test.sh's business, and building them first kept the window away for
# about ten minutes on a 2-core machine.
cmake --build --preset dev -j "$(nproc)" --target dualcrane-studio dualcrane
studio=build/dev/app/studio/dualcrane-studio
if [ ! -x "$studio" ]; then
  exec build/dev/app/cli/dualcrane reproduce-paper
fi
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  if command -v xvfb-run >/dev/null; then
    echo "start: no display found; running under Xvfb (set DISPLAY to see the window)" >&2
    exec xvfb-run -a "$studio" "$@"
  fi
fi
exec "$studio" "$@"
