#!/usr/bin/env bash
# Rebuild nt_toolbox/static/view3d.js from src/view3d.js and the pinned three.js
# (package-lock.json): npm ci && npm run build. The bundle is committed, so a user
# needs neither npm nor a network; rebuild it after changing src/ or the pins.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
