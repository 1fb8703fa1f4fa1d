#!/usr/bin/env bash
# Rebuild cellplan/render/viewer/three.bundle.js, the three.js the cycle viewer (cellplan/render/html.py) inlines in
# every page: three.js's core, GLTFLoader and OrbitControls from the npm registry (versions pinned below), bundled
# and minified by esbuild into one IIFE that sets `window.CELLPLAN3 = {THREE, GLTFLoader, OrbitControls}`.
# The page must name no URL (it opens offline): the few namespace strings three.js writes ("http://www.w3.org/...")
# are written with an escaped slash ("http:\/\/..."), the same string in JavaScript. Run from anywhere:
#   tools/build_viewer.sh            # writes the bundle, its LICENSE and ORIGIN (versions, sha256 of the tarball)
set -euo pipefail
THREE_VERSION=0.182.0
ESBUILD_VERSION=0.25.12
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
OUT="$ROOT/cellplan/render/viewer"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
npm init -y >/dev/null
npm install --no-audit --no-fund --silent "three@$THREE_VERSION" "esbuild@$ESBUILD_VERSION" >/dev/null
cat > entry.js <<'JS'
import * as THREE from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
window.CELLPLAN3 = { THREE, GLTFLoader, OrbitControls };
JS
npx esbuild entry.js --bundle --minify --format=iife --legal-comments=none --target=es2020 --outfile=bundle.js \
  --log-level=warning
python3 - bundle.js "$OUT/three.bundle.js" <<'PY'
import re, sys
src = open(sys.argv[1], encoding="utf-8").read()
out = src.replace("http://", "http:\\/\\/").replace("https://", "https:\\/\\/")
assert not re.search(r"https?://", out)
open(sys.argv[2], "w", encoding="utf-8").write("/* three.js (MIT licence: LICENSE.three), bundled by tools/build_viewer.sh */\n" + out + "\n")
PY
cp node_modules/three/LICENSE "$OUT/LICENSE.three"
TARBALL_SHA="$(npm view "three@$THREE_VERSION" dist.integrity)"
{
  echo "three.bundle.js: three@$THREE_VERSION from the npm registry (dist.integrity $TARBALL_SHA),"
  echo "bundled by esbuild@$ESBUILD_VERSION with tools/build_viewer.sh (three core, GLTFLoader, OrbitControls)."
  echo "sha256 of three.bundle.js: $(sha256sum "$OUT/three.bundle.js" | cut -d' ' -f1)"
} > "$OUT/ORIGIN"
echo "wrote $OUT/three.bundle.js ($(wc -c < "$OUT/three.bundle.js") bytes)"
