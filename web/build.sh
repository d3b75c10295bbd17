#!/usr/bin/env bash
# Builds the web viewer into a folder of static files (default
# target/web): index.html, the wasm and its JavaScript glue, the shader
# files (which `v` fetches again) and the assets the scenes use. Any
# static server serves it, e.g.
#     python3 -m http.server -d target/web 8000
# Installs the wasm32 target and the wasm-bindgen CLI when they are
# missing; the CLI must be the version of the wasm-bindgen crate in
# Cargo.lock, or the glue does not match the module. Runs binaryen's
# wasm-opt on the module when it is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-target/web}"

version=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/"/, "", $3); print $3 }' Cargo.lock)
if [ -z "$version" ]; then
    echo "build.sh: no wasm-bindgen in Cargo.lock" >&2
    exit 1
fi
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }')" != "$version" ]; then
    # --locked first; a registry without one of its locked dependencies
    # still gets the same CLI version, with newer dependencies.
    cargo install wasm-bindgen-cli --version "$version" --locked ||
        cargo install wasm-bindgen-cli --version "$version"
fi

cargo build --release --target wasm32-unknown-unknown -p lueur-web
rm -rf "$out"
mkdir -p "$out/assets"
wasm-bindgen --target web --no-typescript --out-dir "$out" \
    target/wasm32-unknown-unknown/release/lueur_web.wasm
# Binaryen's optimiser, when it is installed (CI installs it): `-O1`
# shrinks the module by a seventh. `-O` shrinks it by a fifth but made the
# page slower to start in headless Chromium (see docs/browser.md); set
# WASM_OPT_LEVEL to choose. Without wasm-opt the page is the same, larger.
# Binaryen before 116 (Debian's is 108) exports every table as table 0,
# and wasm-bindgen's module exports its second one: table_exports.py puts
# the export back (it changes nothing when there is nothing to mend).
wasm="$out/lueur_web_bg.wasm"
if command -v wasm-opt > /dev/null && command -v python3 > /dev/null; then
    before=$(stat -c %s "$wasm")
    level="${WASM_OPT_LEVEL:--O1}"
    wasm-opt "$level" "$wasm" -o "$wasm.opt"
    python3 web/table_exports.py "$wasm" "$wasm.opt"
    mv "$wasm.opt" "$wasm"
    echo "wasm-opt $level: $wasm from $before to $(stat -c %s "$wasm") bytes"
else
    echo "wasm-opt or python3 not found (Debian: apt-get install binaryen python3): $wasm is not optimised ($(stat -c %s "$wasm") bytes)"
fi
cp web/index.html "$out/"
cp -r shaders "$out/shaders"
cp -r assets/textures assets/models assets/scenes "$out/assets/"
echo "built $out; serve it with: python3 -m http.server -d $out 8000"
