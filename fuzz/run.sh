#!/usr/bin/env bash
# Builds and runs every fuzz target for a bounded time with the recorded
# server traffic (testdata/simspark/, one message per line) as seed corpus.
# usage: fuzz/run.sh SECONDS     exit 0: no crash; non-zero: a crash (the
# reproducer is left in fuzz/build/crashes/)
set -euo pipefail
secs="${1:-30}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
out="$here/build"
bin="$("$here/build.sh" "$out" | tail -1)"
# seed corpus: every fixture line a file (the first 400 of each transcript)
corpus="$out/corpus"
rm -rf "$corpus"
mkdir -p "$corpus" "$out/crashes"
for f in "$root"/testdata/simspark/*.txt; do
  base="$(basename "$f" .txt)"
  head -n 400 "$f" | cut -f2- | awk -v d="$corpus" -v b="$base" '{ fn = sprintf("%s/%s_%04d", d, b, NR); printf "%s", $0 > fn; close(fn) }'
done
# the time is split between the targets; a crash makes libFuzzer exit non-zero
"$bin" -max_total_time="$secs" -max_len=20000 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$out/crashes/" -print_final_stats=1 "$corpus"
