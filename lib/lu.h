/* lu.h: the LU factorisation of a dense square matrix (row-major), the
   library's one: continuation's bordered Jacobians, harmonic balance's
   Newton, rodas4's variational system.  Internal to lib/. */
#ifndef AJ_LU_H
#define AJ_LU_H

#include <stddef.h>

/* From this size on, LAPACK's blocked dgetrf, when the build has LAPACKE
   and its LAPACK is usable from two threads at once (lu.c); GSL's LU (on
   GSL's own CBLAS) below.  Measured on the project's 2-core machine,
   OpenBLAS 0.3.21 under LAPACK, one thread: factorisation at 16 rows
   GSL 1.8 us, LAPACK 2.1; at 33 rows 10.7 and 9.7; at 48, 28 and 14; at
   64, 63 and 26; at 258, 2.17 ms and 0.41 (the solves: 0.37 and 0.40 us
   at 16 rows, 41 and 12 at 258).  Harmonic balance's series in maps
   (at most 16 harmonics, 33 rows) stay on GSL. */
#define AJ__LU_LAPACK_MIN 40
#define AJ__LU_MAX 1024         /* LAPACK's pivots are kept on the stack */

/* Whether sizes from AJ__LU_LAPACK_MIN on are factorised by LAPACK (it
   is set up at the first call: one thread a call). */
int aj__lu_lapack (void);

/* A (N x N) into its LU factors, in place; PIV (N) its pivots, *SIGNUM
   the permutation's sign.  AJ_ENOBALANCE when a pivot is exactly 0. */
int aj__lu_decomp (double *a, size_t n, size_t piv[], int *signum);

/* X = A^-1 B from A's factors (B and X may be the same). */
int aj__lu_solve (const double *lu, size_t n, const size_t piv[], const double b[],
                  double x[]);

/* The sign and the log of the modulus of A's determinant. */
int aj__lu_sgndet (const double *lu, size_t n, int signum);
double aj__lu_lndet (const double *lu, size_t n);

#endif
