#!/usr/bin/env bash
# Installs the built tree into a scratch prefix and builds a consumer against it.
set -euo pipefail
build_dir=$1
source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
# The consumer is compiled as the tree was, with its compiler and flags: the libraries of a
# sanitizer build (the asan preset) need the sanitizers' runtimes where they are linked.
cached() { sed -n "s/^$1:[A-Z]*=//p" "$build_dir/CMakeCache.txt"; }
cmake -S "$source_dir/tests/package/consumer" -B "$scratch/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_CXX_COMPILER="$(cached CMAKE_CXX_COMPILER)" \
  -DCMAKE_CXX_FLAGS="$(cached CMAKE_CXX_FLAGS)" >/dev/null
cmake --build "$scratch/build" >/dev/null
"$scratch/build/consumer"
