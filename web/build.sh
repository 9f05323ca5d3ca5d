#!/bin/sh
# Builds the playground into web/dist/ (or the folder given as $1): the sdfc compiler as
# WebAssembly (crates/sdfc-web through wasm-bindgen), then the page bundled by esbuild.
# Needs: rustup's wasm32-unknown-unknown target, wasm-bindgen-cli of the version Cargo.lock
# pins for wasm-bindgen, and node/npm (the page's packages come from web/package-lock.json).
set -eu
web=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$web")
out=${1:-$web/dist}
target=${CARGO_TARGET_DIR:-$root/target}
cd "$root"

# wasm-bindgen's CLI must be the crate's exact version, or the glue it writes won't match.
want=$(sed -n '/^name = "wasm-bindgen"$/{n;s/^version = "\(.*\)"$/\1/p;}' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | sed 's/^wasm-bindgen //') || true
if [ "$have" != "$want" ]; then
    echo "error: web/build.sh needs wasm-bindgen-cli $want (found: ${have:-none}):" >&2
    echo "  cargo install wasm-bindgen-cli --version =$want --locked" >&2
    exit 1
fi

# Size over speed, for the download: a fifth smaller gzipped than the workspace's release
# profile (docs/performance.md, "Browser"). Only this wasm build sees these settings.
CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 CARGO_PROFILE_RELEASE_OPT_LEVEL=s \
    "${CARGO:-cargo}" build -p sdfc-web --target wasm32-unknown-unknown --release --locked
pkg="$target/sdfc-web-pkg"
wasm-bindgen --target web --no-typescript --out-dir "$pkg" \
    "$target/wasm32-unknown-unknown/release/sdfc_web.wasm"

# npm ci only when the installed packages are not the lockfile's.
if ! cmp -s "$web/package-lock.json" "$web/node_modules/.sdfc-lock" 2>/dev/null; then
    (cd "$web" && npm ci --no-audit --no-fund) >&2
    cp "$web/package-lock.json" "$web/node_modules/.sdfc-lock"
fi

rm -rf "$out"
mkdir -p "$out"
"$web/node_modules/.bin/esbuild" "$web/src/main.js" \
    --bundle --format=esm --minify --sourcemap --target=es2022 \
    --loader:.ron=text --alias:sdfc-web-pkg="$pkg/sdfc_web.js" \
    --outfile="$out/main.js" --log-level=warning
cp "$web/index.html" "$web/style.css" "$out/"
cp "$pkg/sdfc_web_bg.wasm" "$out/"
echo "built $out: $(gzip -9c "$out/sdfc_web_bg.wasm" | wc -c) bytes of gzipped wasm" >&2
