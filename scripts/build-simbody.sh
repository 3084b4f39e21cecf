#!/usr/bin/env bash
# Builds Simbody 3.7 from Debian's own source tarball with NDEBUG, as static libraries, into a
# cache outside the checkout (${XDG_CACHE_HOME:-~/.cache}/hydroleg/simbody-KEY, KEY a hash of the
# tarball's checksum, the flags and the compiler), and points .deps/simbody/ inside the checkout
# at it, as ccache would: a second clone, or a `make clean` and rebuild, reuses it. Debian's libsimbody is built without NDEBUG: every handle
# downcast in it is a dynamic_cast and every index is range-checked, which made the whole run
# 1.7x slower (docs/performance.md). Same version, same source, so results are unchanged: the
# side-to-side trajectory.csv is byte-identical with either library.
#
# Idempotent: a stamp file records the tarball's checksum, the flags and the compiler; when it
# matches, the script only refreshes the link. One build takes about 8 minutes on two cores
# (docs/performance.md).
# Usage: build-simbody.sh [PREFIX]   (default: the cache above, linked from <checkout>/.deps/simbody;
#                                      HYDROLEG_CACHE_DIR overrides the cache's folder)
# PIC=1 build-simbody.sh: the same, position-independent (-fPIC -fno-semantic-interposition), for
# the Python module, which is a shared object (make python); linked from .deps/simbody-pic.
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
VERSION=3.7
TARBALL="simbody_${VERSION}+dfsg.orig.tar.xz"
URL="http://deb.debian.org/debian/pool/main/s/simbody/${TARBALL}"
SHA256=c2e2a3e7def05ba4fda4b216d04d41bdc6477c0cfcec20bfce98c1005532dfb6
JOBS="${JOBS:-$(nproc)}"
# Static libraries only: no dynamic symbol lookups at start-up and no PLT calls into Simbody
# (the in-air run 12 % faster than against the same Simbody as shared libraries).
# -O3 instead of the -O2 that Simbody's Release type forces (its CMakeLists sets the Release
# flags with FORCE, so the build type is None and the flags are ours): the in-air run 21 % fewer
# instructions and 22 % less wall time, trajectories byte-identical (no -march, no fast-math:
# the same IEEE operations in the same order; docs/performance.md).
FLAGS="-O3 -DNDEBUG"
LINK_NAME=simbody
if [ "${PIC:-0}" = 1 ]; then
  # no interposition: calls inside the library stay direct and inlinable, as in the static build
  FLAGS="$FLAGS -fPIC -fno-semantic-interposition"
  LINK_NAME=simbody-pic
fi
CMAKE_ARGS=(-DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=$FLAGS" "-DCMAKE_C_FLAGS=$FLAGS"
            -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF
            -DBUILD_VISUALIZER=OFF -DINSTALL_DOCS=OFF -DBUILD_STATIC_LIBRARIES=ON
            -DBUILD_DYNAMIC_LIBRARIES=OFF -DCMAKE_INSTALL_LIBDIR=lib)
STAMP_TEXT="$SHA256 ${CMAKE_ARGS[*]} $(c++ --version | head -1) $(cc --version | head -1)"
KEY="$(printf '%s' "$STAMP_TEXT" | sha256sum | cut -c1-16)"
LINK="$ROOT/.deps/$LINK_NAME"
if [ $# -ge 1 ]; then
  PREFIX="$1"; LINK=""
else
  CACHE="${HYDROLEG_CACHE_DIR:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/hydroleg}"
  PREFIX="$CACHE/simbody-$KEY"
fi

link_checkout() {
  [ -n "$LINK" ] || return 0
  mkdir -p "$(dirname "$LINK")"
  if [ -L "$LINK" ] || [ ! -e "$LINK" ]; then
    ln -sfn "$PREFIX" "$LINK"
  else  # an install of an older script in the checkout itself
    rm -rf "$LINK" && ln -sfn "$PREFIX" "$LINK"
  fi
}

if [ -f "$PREFIX/.stamp" ] && [ "$(cat "$PREFIX/.stamp")" = "$STAMP_TEXT" ]; then
  link_checkout
  exit 0
fi

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
echo "build-simbody: Simbody $VERSION from $URL into $PREFIX (about 8 minutes on 2 cores)" >&2
start=$(date +%s)
curl -sSf -o "$WORK/$TARBALL" "$URL"
echo "$SHA256  $WORK/$TARBALL" | sha256sum -c --quiet -
tar -xf "$WORK/$TARBALL" -C "$WORK"
SRC="$(find "$WORK" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*')"
rm -rf "$PREFIX"
mkdir -p "$(dirname "$PREFIX")"
cmake -S "$SRC" -B "$WORK/build" -DCMAKE_INSTALL_PREFIX="$PREFIX" "${CMAKE_ARGS[@]}" > "$WORK/cmake.log" 2>&1 \
  || { cat "$WORK/cmake.log" >&2; exit 1; }
cmake --build "$WORK/build" -j "$JOBS" > "$WORK/build.log" 2>&1 || { tail -50 "$WORK/build.log" >&2; exit 1; }
cmake --install "$WORK/build" > /dev/null
echo "$STAMP_TEXT" > "$PREFIX/.stamp"
link_checkout
echo "build-simbody: done in $(( $(date +%s) - start )) s" >&2
