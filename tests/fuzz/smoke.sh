#!/bin/sh
# smoke.sh FUZZER WORK SEEDS [libFuzzer flags...]
# Fuzzes from the seed corpus SEEDS, writing new inputs and any crash to a
# fresh folder WORK, so that every run of the test starts from the seeds.
# libFuzzer exits non-zero on a crash, a leak, a timeout or too much memory.
set -eu
bin=$1 work=$2 seeds=$3
shift 3
rm -rf "$work"
mkdir -p "$work/corpus"
exec "$bin" -artifact_prefix="$work/" "$@" "$work/corpus" "$seeds"
