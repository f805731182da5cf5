#!/usr/bin/env bash
# Compiles every .cg file under DIR with two cgc binaries and reports every
# difference in what they do: exit status, messages, and the module written.
# Each file is compiled for each function it defines (up to 12) as the entry,
# as a vertex (spirvv) and a fragment (spirvf) program, with PARAMETER_UNIFORM
# defined as libretro's hosts define it. For refactorings that must not change
# behaviour: run it on the Cg Toolkit's examples and libretro's common-shaders
# (docs/testing.md, "Corpora") with the binary before and after.
# Usage: scripts/compare-cgc.sh OLD_CGC NEW_CGC DIR [OUTDIR]
set -uo pipefail
old=${1:?usage: $0 OLD_CGC NEW_CGC DIR [OUTDIR]}
new=${2:?usage: $0 OLD_CGC NEW_CGC DIR [OUTDIR]}
src=${3:?usage: $0 OLD_CGC NEW_CGC DIR [OUTDIR]}
out=${4:-$(mktemp -d)}
mkdir -p "$out"
runs=0; same=0; ok=0
: > "$out/differences.txt"
run() {  # cgc file entry profile tag -> "status md5-of-output md5-of-messages"
  local o="$out/$5.spv" e="$out/$5.err"
  rm -f "$o"
  "$1" -quiet -DPARAMETER_UNIFORM -profile "$4" -entry "$3" -I"$(dirname "$2")" "$2" -o "$o" 2> "$e"
  local rc=$?
  # Messages name the file by path; the two runs use the same path.
  local written=none
  [ -f "$o" ] && written=$(md5sum < "$o" | cut -c1-32)
  echo "$rc $written $(md5sum < "$e" | cut -c1-32)"
}
while IFS= read -r f; do
  entries=$(grep -oE '^[[:space:]]*[A-Za-z_][A-Za-z0-9_<>]*[[:space:]]+([A-Za-z_][A-Za-z0-9_]*)[[:space:]]*\(' "$f" |
            sed -E 's/.*[[:space:]]([A-Za-z_][A-Za-z0-9_]*)[[:space:]]*\($/\1/' |
            grep -vE '^(if|for|while|return|else|do|switch)$' | sort -u | head -12)
  for entry in $entries; do
    for profile in spirvv spirvf; do
      runs=$((runs + 1))
      a=$(run "$old" "$f" "$entry" "$profile" old)
      b=$(run "$new" "$f" "$entry" "$profile" new)
      [ "${a%% *}" = 0 ] && ok=$((ok + 1))
      if [ "$a" = "$b" ]; then
        same=$((same + 1))
      else
        echo "${f#$src/} -entry $entry -profile $profile: old ($a) new ($b)" >> "$out/differences.txt"
        diff "$out/old.err" "$out/new.err" | head -5 >> "$out/differences.txt"
      fi
    done
  done
done < <(find "$src" -name '*.cg' | sort)
echo "$src: $runs compiles, $ok succeed with the old cgc, $same alike, $((runs - same)) differ"
cat "$out/differences.txt"
