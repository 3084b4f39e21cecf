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
# matches, the script only refreshes the link. One build takes about 14 minutes on two cores with
# Ninja (Simbody twice and a hydroleg to train it, below; docs/performance.md).
# Usage: build-simbody.sh [PREFIX]   (default: the cache above, linked from <checkout>/.deps/simbody;
#                                      HYDROLEG_CACHE_DIR overrides the cache's folder)
# Position-independent (-fPIC -fno-semantic-interposition): one Simbody for the CLI, the tests and
# the Python module, which is a shared object (docs/performance.md measures the CLI no slower).
# Profile-guided (GCC's -fprofile-use): Simbody is built once instrumented, a hydroleg of this
# checkout is built against it and runs a few shipped trials (PGO_TRAINING below), and Simbody is
# built again from those counts. The same IEEE operations in the same order (no -march, no
# fast-math), only the code's layout, inlining and branches change: every trial byte-identical,
# side to side 0.92 of the time, in the air 0.87, the walk 0.93 (docs/performance.md). About 9
# more minutes, once per cache.
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
VERSION=3.7
TARBALL="simbody_${VERSION}+dfsg.orig.tar.xz"
PACKAGE_VERSION=3.7+dfsg-3  # Debian bookworm's simbody source package, which holds TARBALL
SHA256=c2e2a3e7def05ba4fda4b216d04d41bdc6477c0cfcec20bfce98c1005532dfb6
JOBS="${JOBS:-$(nproc)}"
# Static libraries only: no dynamic symbol lookups at start-up and no PLT calls into Simbody
# (the in-air run 12 % faster than against the same Simbody as shared libraries).
# -O3 instead of the -O2 that Simbody's Release type forces (its CMakeLists sets the Release
# flags with FORCE, so the build type is None and the flags are ours): the in-air run 21 % fewer
# instructions and 22 % less wall time, trajectories byte-identical (no -march, no fast-math:
# the same IEEE operations in the same order; docs/performance.md).
# No interposition: calls inside the library stay direct and inlinable, as in an executable.
FLAGS="-O3 -DNDEBUG -fPIC -fno-semantic-interposition"
# HYDROLEG_LTO=1 (`make build LTO=1`): link-time optimisation. Each object carries GCC's
# intermediate code beside its machine code (fat), so the CLI and the Python module, linked with
# -flto (CMakeLists.txt's HYDROLEG_LTO), inline across Simbody and hydroleg, and the tests link the
# machine code. The same IEEE operations in the same order: every trial byte-identical; 10-11 %
# fewer instructions (docs/performance.md). Its own cache (the flags are in the key); it takes
# about 25 minutes instead of 14, which is why it is not the default (CI's 30 minutes).
if [ "${HYDROLEG_LTO:-0}" = 1 ]; then FLAGS="$FLAGS -flto=auto -ffat-lto-objects"; fi
LINK_NAME=simbody
PGO_GENERATE="-fprofile-generate -fprofile-update=prefer-atomic"
PGO_USE="-fprofile-use -fprofile-partial-training -Wno-missing-profile"
# the trials the instrumented build runs: the three that `make bench` times, the adaptive walk,
# up and down, and one with the realistic sensors (about 25 s instrumented)
PGO_TRAINING="side_to_side_switching in_air_walking walking_ground walking_adaptive up_down realistic/side_to_side_switching"
# SimTK::lapackInverse() (the floating base's 6x6 articulated inertia, twice a step) goes through
# hydroleg's copy of reference LAPACK's unblocked DGETRF + DGETRI (the same operations in the same
# order, so the same bits, without the library's calls: include/hydroleg/util/small_lu_inverse.h,
# held to the library bit for bit by tests/util/test_small_lu_inverse.cpp). Its text is in the key.
LU_HEADER="$ROOT/include/hydroleg/util/small_lu_inverse.h"
CMAKE_ARGS=(-DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=$FLAGS" "-DCMAKE_C_FLAGS=$FLAGS"
            -DBUILD_TESTING=OFF -DBUILD_EXAMPLES=OFF
            -DBUILD_VISUALIZER=OFF -DINSTALL_DOCS=OFF -DBUILD_STATIC_LIBRARIES=ON
            -DBUILD_DYNAMIC_LIBRARIES=OFF -DCMAKE_INSTALL_LIBDIR=lib)
STAMP_TEXT="$SHA256 ${CMAKE_ARGS[*]} $(c++ --version | head -1) $(cc --version | head -1) lu:$(sha256sum < "$LU_HEADER" | cut -c1-16) pgo:$PGO_USE:$PGO_TRAINING"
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

if [ -z "${FETCH_ONLY:-}" ] && [ -f "$PREFIX/.stamp" ] && [ "$(cat "$PREFIX/.stamp")" = "$STAMP_TEXT" ]; then
  link_checkout
  exit 0
fi

# The source tarball through apt, from whatever archive this machine's apt is configured with: a
# deb-src entry for each of its own entries, in a private apt state (nothing of the system's is
# changed), then `apt-get source --download-only` of the pinned version. No host is named here.
fetch_source() {
  local apt="$WORK/apt" f
  mkdir -p "$apt/parts" "$apt/lists/partial" "$apt/archives/partial" "$apt/src"
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] && sed -E 's/^Types:.*/Types: deb-src/' "$f" > "$apt/parts/$(basename "$f")"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] && sed -nE 's/^deb[[:space:]]+(.*)$/deb-src \1/p' "$f"
  done > "$apt/parts/from-lists.list"
  local opts=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt/parts" -o Dir::State::Lists="$apt/lists"
              -o Dir::Cache::Archives="$apt/archives" -o Debug::NoLocking=1)
  if [ "$(id -u)" -eq 0 ]; then opts+=(-o APT::Sandbox::User=root); fi  # the private folders are root's
  apt-get "${opts[@]}" -qq update
  (cd "$apt/src" && apt-get "${opts[@]}" -qq source --download-only "simbody=$PACKAGE_VERSION" > /dev/null)
  mv "$apt/src/$TARBALL" "$WORK/$TARBALL"
}

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
echo "build-simbody: Simbody $VERSION (Debian's source package simbody $PACKAGE_VERSION, through apt) into $PREFIX (about 14 minutes on 2 cores with Ninja, 25 with HYDROLEG_LTO=1: twice, and a hydroleg to train it)" >&2
start=$(date +%s)
fetch_source
echo "$SHA256  $WORK/$TARBALL" | sha256sum -c --quiet -
if [ -n "${FETCH_ONLY:-}" ]; then  # FETCH_ONLY=1: the download checked, nothing built
  echo "build-simbody: $TARBALL fetched through apt, its checksum matches" >&2
  exit 0
fi
tar -xf "$WORK/$TARBALL" -C "$WORK"
SRC="$(find "$WORK" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*')"
# the lapackInverse hook (see LU_HEADER above): the header beside Simbody's own, one call before
# LAPACK's, which still answers for a singular matrix (its error unchanged) and other sizes
internal="$SRC/SimTKcommon/SmallMatrix/include/SimTKcommon/internal"
cp "$LU_HEADER" "$internal/hydroleg_small_lu_inverse.h"
sed -i -e '2a #include "SimTKcommon/internal/hydroleg_small_lu_inverse.h"' \
       -e 's|^    int ipiv\[M\], info;$|&\n    if (hydroleg_small_lu::tryInvertLikeLapack<M>(rawData)) return inv;|' "$internal/SmallMatrixMixed.h"
[ "$(grep -c hydroleg_small_lu "$internal/SmallMatrixMixed.h")" -eq 2 ] \
  || { echo "build-simbody: SmallMatrixMixed.h is not as expected; the lapackInverse hook did not apply" >&2; exit 1; }
GENERATOR=()
command -v ninja > /dev/null && GENERATOR=(-G Ninja)
# build_simbody EXTRA_FLAGS INSTALL_PREFIX: Simbody in $WORK/build (the same folder both times, so
# the second build finds the first's counts beside its objects). The flags given last win over
# CMAKE_ARGS's own.
build_simbody() {
  cmake -S "$SRC" -B "$WORK/build" "${GENERATOR[@]}" -DCMAKE_INSTALL_PREFIX="$2" "${CMAKE_ARGS[@]}" \
    "-DCMAKE_CXX_FLAGS=$FLAGS $1" "-DCMAKE_C_FLAGS=$FLAGS $1" > "$WORK/cmake.log" 2>&1 \
    || { cat "$WORK/cmake.log" >&2; exit 1; }
  cmake --build "$WORK/build" -j "$JOBS" > "$WORK/build.log" 2>&1 || { tail -50 "$WORK/build.log" >&2; exit 1; }
  cmake --install "$WORK/build" > /dev/null
}
echo "build-simbody: 1/3 Simbody instrumented" >&2
build_simbody "$PGO_GENERATE" "$WORK/instrumented"
echo "build-simbody: 2/3 a hydroleg against it, running $PGO_TRAINING" >&2
cmake -S "$ROOT" -B "$WORK/trainer" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release -DHYDROLEG_SIMBODY_PREFIX="$WORK/instrumented" -DHYDROLEG_LTO=OFF \
  "-DCMAKE_EXE_LINKER_FLAGS=-fprofile-generate" > "$WORK/trainer.log" 2>&1 || { cat "$WORK/trainer.log" >&2; exit 1; }
cmake --build "$WORK/trainer" -j "$JOBS" --target hydroleg >> "$WORK/trainer.log" 2>&1 || { tail -50 "$WORK/trainer.log" >&2; exit 1; }
for trial in $PGO_TRAINING; do
  (cd "$ROOT" && "$WORK/trainer/hydroleg" run "scenarios/$trial.yaml" --no-render --quiet --out "$WORK/train/$trial" > /dev/null) \
    || { echo "build-simbody: the training run of scenarios/$trial.yaml failed" >&2; exit 1; }
done
[ -n "$(find "$WORK/build" -name '*.gcda' -print -quit)" ] || { echo "build-simbody: the training left no profile" >&2; exit 1; }
echo "build-simbody: 3/3 Simbody from the training's profile" >&2
rm -rf "$PREFIX"
mkdir -p "$(dirname "$PREFIX")"
build_simbody "$PGO_USE" "$PREFIX"
echo "$STAMP_TEXT" > "$PREFIX/.stamp"
link_checkout
echo "build-simbody: done in $(( $(date +%s) - start )) s" >&2
