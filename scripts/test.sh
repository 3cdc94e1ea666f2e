#!/usr/bin/env bash
# Set up, build and run every test (GoogleTest through CTest).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The browser test of the replay viewer: Debian's Chromium, driven by playwright-core from npm.
browser_packages=()
command -v chromium >/dev/null || browser_packages+=(chromium)
command -v node >/dev/null || browser_packages+=(nodejs)
command -v npm >/dev/null || browser_packages+=(npm)
if ((${#browser_packages[@]})); then
  bash scripts/install_packages.sh test "${browser_packages[@]}"
fi
if [[ ! -d tests/browser/node_modules/playwright-core ]]; then
  npm ci --prefix tests/browser --no-audit --no-fund >/dev/null
fi
# The MAVLink cross-check against node-mavlink, an independent implementation, from npm.
if [[ ! -d tests/mavlink/node_modules/node-mavlink ]]; then
  npm ci --prefix tests/mavlink --no-audit --no-fund >/dev/null
fi
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
