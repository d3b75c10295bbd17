#!/usr/bin/env bash
# Builds the web viewer into a folder of static files (default
# target/web): index.html, the wasm and its JavaScript glue, the shader
# files (which `v` fetches again) and the assets the scenes use. Any
# static server serves it, e.g.
#     python3 -m http.server -d target/web 8000
# Installs the wasm32 target and the wasm-bindgen CLI when they are
# missing; the CLI must be the version of the wasm-bindgen crate in
# Cargo.lock, or the glue does not match the module.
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
cp web/index.html "$out/"
cp -r shaders "$out/shaders"
cp -r assets/textures assets/models assets/scenes "$out/assets/"
echo "built $out; serve it with: python3 -m http.server -d $out 8000"
