# man-pages.sh: every page renders without groff warnings, and every long
# option a tool's --help lists is documented in its man page.
. "$top_srcdir/tests/lib.sh"

for page in aj-linear.1 aj-bode.1 aj-sim.1 aj-sweep.1 aj-relax.1 aj-map.1 aj-dimless.1 libasymjoint.3 asymjoint.7; do
  f="$top_srcdir/man/$page"
  if [ -n "${GROFF:-}" ] && command -v "$GROFF" > /dev/null; then
    "$GROFF" -man -ww -z "$f" > "$TMP/groff" 2>&1
    ok $(( $? || $(wc -c < "$TMP/groff") )) "$page renders without warnings"
    sed 's/^/# /' "$TMP/groff"
  else
    skip "$page renders" "groff not found"
  fi
done

for tool in aj-linear aj-bode aj-sim aj-sweep aj-relax aj-map aj-dimless; do
  "$BIN/$tool" --help | grep -o -- '--[a-z][a-z-]*' | sort -u > "$TMP/opts"
  missing=""
  while read -r opt; do
    grep -q -- "$(echo "$opt" | sed 's/-/\\\\-/g')" "$top_srcdir/man/$tool.1" || missing="$missing $opt"
  done < "$TMP/opts"
  [ -z "$missing" ]
  ok $? "$tool.1 documents every option of --help${missing:+ (missing:$missing)}"
  # and its OPTIONS section lists no option that the tool does not have
  sed -n '/^\.SH OPTIONS/,/^\.SH EXIT/p' "$top_srcdir/man/$tool.1" | sed 's/\\-/-/g' \
    | grep -o -- '--[a-z][a-z-]*' | sort -u > "$TMP/manopts"
  extra=$(comm -13 "$TMP/opts" "$TMP/manopts" | tr '\n' ' ')
  [ -z "$extra" ]
  ok $? "$tool.1 documents only options the tool has${extra:+ (extra: $extra)}"
done

# Every function and array the library exports is documented in
# libasymjoint(3).
so=$(ls "$top_builddir"/lib/.libs/libasymjoint.so 2> /dev/null | head -n 1)
if [ -n "$so" ] && command -v nm > /dev/null; then
  missing=""
  for sym in $(nm -D --defined-only "$so" | awk '$2 ~ /^[TDRB]$/ && $3 ~ /^aj_/ { print $3 }'); do
    grep -q "$sym" "$top_srcdir/man/libasymjoint.3" || missing="$missing $sym"
  done
  [ -z "$missing" ]
  ok $? "libasymjoint.3 documents every exported symbol${missing:+ (missing:$missing)}"
else
  skip "libasymjoint.3 documents every exported symbol" "no shared library or nm"
fi
done_testing
