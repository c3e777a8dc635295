#!/usr/bin/env bash
# Builds examples/hello against the engine one of the two ways a host can, and runs it:
#   cmake_routes.sh SRC BUILD find_package      cmake --install of the built tree into a temporary
#                                               prefix, then find_package(dem): reuses the library
#                                               the main build made (a few seconds)
#   cmake_routes.sh SRC BUILD add_subdirectory  add_subdirectory of the source tree: the host's own
#                                               build compiles the engine (core and kernels only,
#                                               EXCLUDE_FROM_ALL; ~30 s on 2 cores, labelled slow)
# Each route's result line must equal the main build's hello_dem (BUILD/examples/hello/hello_dem).
set -euo pipefail
src=$1; build=$2; route=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED ($route route): $*"; for f in "$tmp"/*.log; do echo "--- $f"; tail -30 "$f"; done; exit 1; }
case $route in
  find_package)
    cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || fail "cmake --install"
    # this route's host sets no C++ standard (no CMAKE_CXX_STANDARD, no compile feature): the
    # installed dem::dem target must bring C++20, or ids.hpp's operator<=> fails under g++'s default
    cmake -S "$src/examples/hello" -B "$tmp/host" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
      -DDEM_HELLO_OWN_STANDARD=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$tmp/configure.log" || fail "configure"
    if grep -q "CMAKE_CXX_STANDARD" "$tmp/host/CMakeCache.txt"; then fail "the host route set a standard"; fi
    cmake --build "$tmp/host" -j2 > "$tmp/build.log" || fail "build"
    grep -q -- "-std=gnu++20\|-std=c++20" "$tmp/host/compile_commands.json" || fail "no C++20 from dem::dem's interface"
    ;;
  add_subdirectory)
    cmake -S "$src/examples/hello" -B "$tmp/host" -DDEM_SOURCE_DIR="$src" -DCMAKE_BUILD_TYPE=Release \
      > "$tmp/configure.log" || fail "configure"
    cmake --build "$tmp/host" -j2 --target hello_dem > "$tmp/build.log" || fail "build"
    ;;
  *) echo "unknown route '$route' (find_package or add_subdirectory)"; exit 2 ;;
esac
"$tmp/host/hello_dem" > "$tmp/host.out" || fail "hello_dem exited $?"
cat "$tmp/host.out"
"$build/examples/hello/hello_dem" > "$tmp/main.out"
# the same code on the same machine: the same result line as the main build's hello
diff <(head -1 "$tmp/main.out") <(head -1 "$tmp/host.out") || fail "result line differs from the main build's"
grep -q "200 particles, .* 0 lost" "$tmp/host.out" || fail "expected 200 particles and 0 lost"
