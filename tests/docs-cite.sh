# docs-cite.sh: the release stands alone.  No shipped file cites a document
# that is not in the release tarball: not the specification pages the
# project was written from, and no doc/, examples/, man/, tests/ or bench/
# path that does not exist here.
. "$top_srcdir/tests/lib.sh"

build=$(cd "$top_builddir" && pwd)
cd "$top_srcdir" || exit 1
# What a release ships, as in Makefile.am's distribution (not build products).
files=$(find lib bin man tests examples fuzz/*.c fuzz/*.h bench doc README.md quickstart \
          configure.ac Makefile.am asymjoint.pc.in -type f \
          ! -name '*.o' ! -name '*.lo' ! -name '*.la' ! -name '*.a' ! -name '*.log' \
          ! -name '*.trs' ! -name '*.png' ! -name '*.so*' ! -path '*/.libs/*' \
          ! -path '*/.deps/*' 2> /dev/null | while read -r f; do
            case $f in *.c|*.h|*.sh|*.gp|*.md|*.txt|*.am|*.ac|*.in|*.[1-8]|quickstart) echo "$f" ;; esac
          done)
# The pattern is assembled, so that this file does not match itself.
spec="MODEL""\\.md|CLI""\\.md|STYLE""\\.md|\\.\\./sha""red"
hits=$(grep -nE "$spec" $files 2> /dev/null | head -n 20)
[ -z "$hits" ]
ok $? "no shipped file cites the specification pages outside the release"
[ -z "$hits" ] || echo "$hits" | sed 's/^/# /'

# Every path of the tree a shipped file names exists (the build files'
# paths make itself checks).
missing=""
for f in $files; do
  case $f in Makefile.am|configure.ac) continue ;; esac
  for path in $(grep -oE '(^|[^A-Za-z0-9_./-])(doc|examples|man|tests|bench)/[A-Za-z0-9_./-]*[A-Za-z0-9_]' "$f" 2> /dev/null \
                | sed 's/^[^a-z]*//' | sed 's/\\-/-/g'); do
    case $path in *'*'*|*XXXX*) continue ;; esac
    # a path may name a build product (examples/minimal), in the build tree
    [ -e "$path" ] || [ -e "${path%.}" ] || [ -e "$build/$path" ] || missing="$missing $f:$path"
  done
done
[ -z "$missing" ]
ok $? "every doc/, examples/, man/, tests/, bench/ path a shipped file names exists${missing:+ (missing:$missing)}"

done_testing
