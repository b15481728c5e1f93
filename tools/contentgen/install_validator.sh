#!/usr/bin/env bash
# Installs the Khronos glTF validator (npm package gltf-validator) into
# <repo>/build/node, or into the prefix given as $1. Idempotent: does nothing
# (and needs no network) when the pinned version is already there.
# Needs node and npm (Debian 12: apt-get install nodejs npm).
set -euo pipefail
version="2.0.0-dev.3.10"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prefix="${1:-$root/build/node}"
pkg="$prefix/node_modules/gltf-validator/package.json"
if [ -f "$pkg" ] && grep -q "\"version\": *\"$version\"" "$pkg"; then
  exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
  echo "install_validator.sh: npm not found (Debian 12: apt-get install nodejs npm)" >&2
  exit 1
fi
mkdir -p "$prefix"
npm install --prefix "$prefix" --no-audit --no-fund --loglevel=error "gltf-validator@$version"
echo "install_validator.sh: gltf-validator $version installed in $prefix"
