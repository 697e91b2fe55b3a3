# fuzz-replay.sh: every fuzz target on its committed seed corpus and on the
# inputs that once broke it (fuzz/regressions/): no crash, no broken
# invariant (the targets abort on one), under the sanitizers in the
# sanitizer build.
. "$top_srcdir/tests/lib.sh"
for t in options axis params; do
  files=$(find "$top_srcdir/fuzz/corpus/$t" "$top_srcdir/fuzz/regressions/$t" -type f ! -name '.*' | sort)
  n=$(echo "$files" | grep -c .)
  "$top_builddir/fuzz/fuzz-$t" $files > "$TMP/out" 2> "$TMP/err"
  st=$?
  [ $st = 0 ] && [ "$(grep -c '^ok ' "$TMP/out")" = "$n" ]
  ok $? "fuzz-$t: $n inputs replayed without a crash or a broken invariant"
  [ $st = 0 ] || sed 's/^/# /' "$TMP/err" | tail -n 20
done
done_testing
