#!/usr/bin/env bash
# Builds examples/hello against the engine both ways a host can: find_package(dem) after
# cmake --install into a temporary prefix, and add_subdirectory of the source tree; runs both.
set -euo pipefail
src=$1; build=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
# this route's host sets no C++ standard (no CMAKE_CXX_STANDARD, no compile feature): the
# installed dem::dem target must bring C++20, or ids.hpp's operator<=> fails under g++'s default
cmake -S "$src/examples/hello" -B "$tmp/pkg" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DDEM_HELLO_OWN_STANDARD=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$tmp/pkg.log"
if grep -q "CMAKE_CXX_STANDARD" "$tmp/pkg/CMakeCache.txt"; then echo "the host route set a standard"; exit 1; fi
cmake --build "$tmp/pkg" -j2 > "$tmp/pkg-build.log"
grep -q -- "-std=gnu++20\|-std=c++20" "$tmp/pkg/compile_commands.json"  # from dem::dem's interface
"$tmp/pkg/hello_dem" | tee "$tmp/pkg.out"
cmake -S "$src/examples/hello" -B "$tmp/sub" -DDEM_SOURCE_DIR="$src" -DCMAKE_BUILD_TYPE=Release > "$tmp/sub.log"
cmake --build "$tmp/sub" -j2 > "$tmp/sub-build.log"
"$tmp/sub/hello_dem" | tee "$tmp/sub.out"
# both routes build the same code: the same result line
diff <(head -1 "$tmp/pkg.out") <(head -1 "$tmp/sub.out")
grep -q "0 lost" "$tmp/pkg.out"
