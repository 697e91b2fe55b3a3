# asymjoint: analysis of antagonistically actuated viscoelastic joints.
AC_PREREQ([2.69])
AC_INIT([asymjoint], [0.1.0], [], [asymjoint])
AC_CONFIG_SRCDIR([lib/asymjoint.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_CONFIG_HEADERS([config.h])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AM_INIT_AUTOMAKE([foreign subdir-objects -Wall -Werror])

AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AM_PROG_AR
LT_INIT([disable-static])
AC_PROG_AWK
PKG_PROG_PKG_CONFIG
PKG_INSTALLDIR

# C11 and clean warnings on gcc and clang; other compilers get their defaults.
AS_IF([test "x$GCC" = xyes],
      [AJ_CFLAGS="-std=c11 -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes"])
AC_SUBST([AJ_CFLAGS])

# AddressSanitizer and UndefinedBehaviorSanitizer for the library, tools and
# tests (run make check with UBSAN_OPTIONS=halt_on_error=1 so that undefined
# behaviour fails a test).
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with -fsanitize=address,undefined])],
  [], [enable_sanitizers=no])
AC_SUBST([enable_sanitizers])
AS_IF([test "x$enable_sanitizers" = xyes],
  [AJ_CFLAGS="$AJ_CFLAGS -fsanitize=address,undefined -fno-omit-frame-pointer"
   LDFLAGS="$LDFLAGS -fsanitize=address,undefined"])

# libFuzzer harnesses (fuzz/): with clang, everything is built with
# coverage, ASan and UBSan, and the fuzz targets link with libFuzzer;
# make fuzz-smoke runs each for FUZZ_SECONDS.  Without it, make check
# replays the committed corpus through the same targets.
AC_ARG_ENABLE([fuzzing],
  [AS_HELP_STRING([--enable-fuzzing], [build the libFuzzer harnesses (needs clang)])],
  [], [enable_fuzzing=no])
AS_IF([test "x$enable_fuzzing" = xyes],
  [save_CFLAGS=$CFLAGS
   CFLAGS="$CFLAGS -fsanitize=fuzzer"
   AC_MSG_CHECKING([whether $CC links libFuzzer])
   AC_LINK_IFELSE([AC_LANG_SOURCE([[
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput (const uint8_t *d, size_t n);
int LLVMFuzzerTestOneInput (const uint8_t *d, size_t n) { (void) d; (void) n; return 0; }]])],
     [AC_MSG_RESULT([yes])],
     [AC_MSG_RESULT([no])
      AC_MSG_ERROR([--enable-fuzzing needs clang with libFuzzer: on Debian, apt-get install clang libclang-rt-14-dev, then ./configure CC=clang --enable-fuzzing])])
   CFLAGS=$save_CFLAGS
   AJ_CFLAGS="$AJ_CFLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"
   LDFLAGS="$LDFLAGS -fsanitize=address,undefined"])
AM_CONDITIONAL([FUZZING], [test "x$enable_fuzzing" = xyes])

PKG_CHECK_MODULES([GSL], [gsl >= 2.5], [],
  [AC_MSG_ERROR([GSL >= 2.5 not found: on Debian, apt-get install libgsl-dev])])
# LAPACK (through LAPACKE) for the continuation's large LU factorisations
# (lib/lu.c: from 40 rows on; GSL's LU below and without it).  Its speed
# is the system's BLAS under it: on Debian, OpenBLAS's OpenMP build.  The
# library loads it (dlopen, by its soname) at the first factorisation
# that needs it, so the header and the soname are what is needed here.
AC_ARG_WITH([lapack],
  [AS_HELP_STRING([--with-lapack], [LAPACK (LAPACKE) for large LU factorisations (default: when found)])],
  [], [with_lapack=check])
lapacke_soname=
AS_IF([test "x$with_lapack" != xno],
  [AC_CHECK_HEADER([lapacke.h],
     [AC_CHECK_LIB([lapacke], [LAPACKE_dgetrf_work],
        [AC_MSG_CHECKING([for LAPACKE's soname])
         lapacke_so=`$CC -print-file-name=liblapacke.so`
         lapacke_soname=`objdump -p "$lapacke_so" 2> /dev/null | awk '$1 == "SONAME" { print $2 }'`
         AC_MSG_RESULT([${lapacke_soname:-not found}])])])
   AS_IF([test -n "$lapacke_soname"],
     [AC_SEARCH_LIBS([dlopen], [dl])
      AC_DEFINE([HAVE_LAPACKE], [1], [LAPACK's LU through LAPACKE, loaded when first needed])
      AC_DEFINE_UNQUOTED([AJ_LAPACKE_SONAME], ["$lapacke_soname"], [LAPACKE's shared library])],
     [AS_IF([test "x$with_lapack" = xyes],
        [AC_MSG_ERROR([--with-lapack: LAPACKE not found: on Debian, apt-get install liblapacke-dev libopenblas-openmp-dev])])])])

PKG_CHECK_MODULES([FFTW3], [fftw3 >= 3.3], [],
  [AC_MSG_ERROR([FFTW 3 not found: on Debian, apt-get install libfftw3-dev])])

# Threads for parameter grids (used by aj-map); the build works without them.
AC_OPENMP

# MPI for aj-map across machines (mpirun -np N aj-map ...): used when found,
# required with --with-mpi, skipped with --without-mpi.
AC_ARG_WITH([mpi],
  [AS_HELP_STRING([--with-mpi], [build aj-map with MPI (default: when found)])],
  [], [with_mpi=check])
have_mpi=no
AS_IF([test "x$with_mpi" != xno],
  [PKG_CHECK_MODULES([MPI], [ompi-c], [have_mpi=yes],
     [PKG_CHECK_MODULES([MPI], [mpich], [have_mpi=yes], [have_mpi=no])])])
AS_IF([test "x$with_mpi" = xyes && test "x$have_mpi" = xno],
  [AC_MSG_ERROR([--with-mpi: MPI not found: on Debian, apt-get install libopenmpi-dev openmpi-bin])])
AS_IF([test "x$have_mpi" = xyes], [AC_DEFINE([HAVE_MPI], [1], [aj-map runs under MPI])])
AM_CONDITIONAL([HAVE_MPI], [test "x$have_mpi" = xyes])
AC_CHECK_PROGS([MPIRUN], [mpirun mpiexec], [])

# Optional tools used by the tests and examples; their absence skips those tests.
AC_CHECK_PROGS([GNUPLOT], [gnuplot], [])
AC_CHECK_PROGS([GROFF], [groff], [])

AC_CONFIG_FILES([Makefile asymjoint.pc])
AC_OUTPUT
