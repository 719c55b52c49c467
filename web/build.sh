#!/usr/bin/env bash
# Builds eulerlab's web page into target/web/ (index.html, the .wasm and its JavaScript glue),
# from the same library as the native program. Serve that folder with any static server:
#   python3 -m http.server --directory target/web 8000
# The wasm32 compiler is rustup's where its wasm32-unknown-unknown target is installed;
# else Debian's rustc-web (its standard library built for wasm32 with -Zbuild-std, linked by
# lld). The native build stays on rustup's toolchain.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/target/web
build=$root/target/web-build
target=wasm32-unknown-unknown
export CARGO_TARGET_DIR=$build
cd "$root/web"
if rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    route="rustup's $target target"
    cargo build --release --target "$target"
elif [ -x /usr/bin/rustc ] && [ -d /usr/lib/rustlib/src/rust/library ] && command -v wasm-ld-19 >/dev/null; then
    route="Debian's rustc-web $(/usr/bin/rustc --version | cut -d' ' -f2), std built for $target (-Zbuild-std), linked by wasm-ld-19"
    RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 RUSTFLAGS="-C linker=wasm-ld-19" \
        /usr/bin/cargo build --release --target "$target" -Zbuild-std=std,panic_abort
else
    echo "web/build.sh: no compiler for $target: rustup target add $target, or apt-get install rustc-web cargo-web rust-web-src lld-19" >&2
    exit 1
fi
want=$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' Cargo.toml)
if ! command -v wasm-bindgen >/dev/null || [ "$(wasm-bindgen --version | cut -d' ' -f2)" != "$want" ]; then
    echo "web/build.sh: wasm-bindgen $want is needed (the crate's version): cargo install wasm-bindgen-cli --version =$want" >&2
    exit 1
fi
rm -rf "$out"
mkdir -p "$out"
built=$build/$target/release/eulerlab_web.wasm
raw=$(stat -c %s "$built")
# wasm-opt runs before wasm-bindgen: Debian's binaryen (108) breaks the reference-types table
# that wasm-bindgen's output sets up, and leaves rustc's own output working.
if command -v wasm-opt >/dev/null; then
    mkdir -p "$build/optimised"
    wasm-opt -Os "$built" -o "$build/optimised/eulerlab_web.wasm"
    built=$build/optimised/eulerlab_web.wasm
    optimised="wasm-opt -Os, then wasm-bindgen"
else
    optimised="wasm-bindgen (no wasm-opt: apt-get install binaryen makes it smaller)"
fi
wasm-bindgen --target web --no-typescript --out-dir "$out" "$built"
wasm=$out/eulerlab_web_bg.wasm
cp index.html "$out/"
size=$(stat -c %s "$wasm")
gzipped=$(gzip -9 -c "$wasm" | wc -c)
echo "web/build.sh: wrote target/web/ with $route; the .wasm: $raw bytes from cargo, $size after $optimised, $gzipped gzipped"
