#!/bin/sh
# The compiled-code cache through the vsl command: two processes filling the same entries at
# once both succeed, a warm run and a --no-cache run write byte-identical results, and
# `vsl cache clear` empties the folder. Usage: cache_cli_test.sh VSL SOURCE_DIR WORK_DIR
set -u
vsl=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
export XDG_CACHE_HOME="$work/cache"
fail() { echo "FAIL: $*"; exit 1; }
run() { "$vsl" simulate "$src/models/mariner.vsl" --study turn20_starboard --set duration=200s -o "$1" "$2" > "$1.log" 2>&1; }
run "$work/a.csv" --forces & a=$!
run "$work/b.csv" --forces & b=$!
wait $a || fail "the first of two racing processes failed: $(cat "$work/a.csv.log")"
wait $b || fail "the second of two racing processes failed: $(cat "$work/b.csv.log")"
entries=$(ls "$XDG_CACHE_HOME/vsl" | grep -c '\.o$')
[ "$entries" -ge 1 ] || fail "no cache entry after the first runs"
[ -z "$(ls -a "$XDG_CACHE_HOME/vsl" | grep '\.tmp$')" ] || fail "temporary files left in the cache"
run "$work/warm.csv" --forces || fail "the warm run failed"
"$vsl" --no-cache simulate "$src/models/mariner.vsl" --study turn20_starboard --set duration=200s -o "$work/none.csv" --forces \
  > /dev/null 2>&1 || fail "the --no-cache run failed"
for f in b warm none; do cmp -s "$work/a.csv" "$work/$f.csv" || fail "$f.csv differs from a.csv"; done
[ "$(ls "$XDG_CACHE_HOME/vsl" | grep -c '\.o$')" = "$entries" ] || fail "the runs added entries for the same code"
out=$("$vsl" cache clear) || fail "vsl cache clear failed"
[ "$out" = "removed $entries entries from $XDG_CACHE_HOME/vsl" ] || fail "vsl cache clear said: $out"
[ "$(ls "$XDG_CACHE_HOME/vsl" | grep -c '\.o$')" = 0 ] || fail "entries left after vsl cache clear"
echo "ok: $entries entries, racing, warm and uncached runs identical"
