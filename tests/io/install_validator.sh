#!/usr/bin/env bash
# Installs the pinned Khronos glTF validator (tests/io/validator/package-lock.json) into a folder
# of the build tree with `npm ci`, once: a second run finds it installed and does nothing.
# Exit 77 (ctest: skipped) when node or npm is missing.
# usage: install_validator.sh PREFIX
set -euo pipefail
prefix=${1:?usage: install_validator.sh PREFIX}
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "install_validator: node and npm are needed for the glTF validator test (apt-get install nodejs npm)"
  exit 77
fi
mkdir -p "$prefix"
want=$(node -p "require('$here/validator/package-lock.json').packages['node_modules/gltf-validator'].version")
have=$(node -p "try { require('$prefix/node_modules/gltf-validator/package.json').version } catch (e) { '' }")
if [[ "$have" == "$want" ]] && cmp -s "$here/validator/package-lock.json" "$prefix/package-lock.json"; then
  echo "install_validator: gltf-validator $have already installed in $prefix"
  exit 0
fi
cp "$here/validator/package.json" "$here/validator/package-lock.json" "$prefix/"
npm ci --prefix "$prefix" --no-audit --no-fund --loglevel=error
echo "install_validator: installed gltf-validator $want in $prefix"
