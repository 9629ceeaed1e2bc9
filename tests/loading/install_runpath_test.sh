#!/usr/bin/env bash
# Installs gig into a temporary prefix and checks the RUNPATH of every ELF
# file installed (check_runpath.sh).
# Usage: install_runpath_test.sh <gig build dir> <check_runpath.sh>
set -euo pipefail
build=$1 check=$2
prefix=$build/tests/loading/install-prefix
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
bash "$check" --expect libgig.so --expect gig --expect gig-plugin-index \
  --expect libgig-csdp.so --expect libgig-csdp-engine.so --expect libgig-mas.so --expect libgig-finite.so --expect libgig-markets-family.so "$prefix"
rm -rf "$prefix"
