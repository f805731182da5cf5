#!/usr/bin/env bash
# The converter and the checkers on a sample of presets: each .cgp given is
# converted to slang and to GLSL; each .slangp goes through cgvk-slang-check
# (glslang as RetroArch runs it and the slang specification's interface
# rules) and each .glsl stage through glslangValidator, as RetroArch's GL
# driver defines it. Fails on the first preset that does not convert or check.
#   tests/convert/convert-samples.sh CGVK_CONVERT CGVK_SLANG_CHECK CGP...
set -euo pipefail
convert=$1 checker=$2
shift 2
out=$(mktemp -d "${TMPDIR:-/tmp}/cgvk-convert-samples.XXXXXX")
trap 'rm -rf "$out"' EXIT
n=0
for cgp in "$@"; do
  name=$(basename "$cgp" .cgp)
  dir="$out/$n"
  "$convert" "$cgp" --slang -o "$dir/slang" --quiet
  "$checker" --quiet "$dir/slang/$name.slangp"
  "$convert" "$cgp" --glsl -o "$dir/glsl" --quiet
  for f in "$dir/glsl/$name"/*.glsl; do
    glslangValidator -l -S vert -DVERTEX -DPARAMETER_UNIFORM "$f" > "$dir/log" || { cat "$dir/log"; exit 1; }
    glslangValidator -l -S frag -DFRAGMENT -DPARAMETER_UNIFORM "$f" > "$dir/log" || { cat "$dir/log"; exit 1; }
  done
  echo "$cgp: slang checked, GLSL compiled"
  n=$((n + 1))
done
echo "$n presets converted and checked"
