#!/usr/bin/env bash
# cgvk-convert's GLSL presets in the real host: converts each .cgp given
# with `cgvk-convert --glsl` into a temporary folder and compares RetroArch's
# screenshot of the result with cgvk-preset's picture of the .cgp
# (scripts/retroarch-compare.sh, whose options come first: --frames N ...).
#   tests/retroarch/converted.sh [compare options] -- CGP...
# Environment: CGVK_CONVERT (the converter) and what retroarch-compare.sh reads.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
options=()
while [[ $# -gt 0 && $1 != -- ]]; do options+=("$1"); shift; done
[[ ${1:-} == -- ]] && shift
[[ $# -gt 0 ]] || { echo "usage: $0 [compare options] -- CGP..." >&2; exit 2; }
convert=${CGVK_CONVERT:-${BUILD_DIR:-$here/../../build}/bin/cgvk-convert}
out=$(mktemp -d "${TMPDIR:-/tmp}/cgvk-converted.XXXXXX")
trap 'rm -rf "$out"' EXIT
pairs=()
for cgp in "$@"; do
  name=$(basename "$cgp" .cgp)
  "$convert" "$cgp" --glsl -o "$out" --quiet
  pairs+=("$cgp" "$out/$name.glslp")
done
bash "$here/../../scripts/retroarch-compare.sh" "${options[@]}" "${pairs[@]}"
