/* t-lu: lib/lu.c's factorisation against matrices built from known
   factors: A = P L U with L unit lower triangular and U upper triangular
   of chosen diagonal, so det A = sign (P) prod u_ii exactly, on both
   sides of the size where LAPACK takes over (when the build has it);
   solves against the vector A was applied to; a zero pivot refused; and
   the same bytes from two threads at once as from one. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <gsl/gsl_rng.h>
#include "internal.h"
#include "lu.h"
#include "tap.h"

enum { NMAX = 260 };

/* A (N x N, row-major) = P L U, P a random permutation of parity *PARITY,
   L unit lower and U upper of diagonal D, their other entries in
   [-1, 1] / N (so that |L - I| and |U - diag D| stay below their
   diagonals' and A is well conditioned at any N: random triangular
   factors of order-1 entries are conditioned exponentially badly). */
static void
build (gsl_rng *r, size_t n, const double d[], double *a, int *parity)
{
  double *l = calloc (n * n, sizeof *l), *u = calloc (n * n, sizeof *u);
  size_t *p = malloc (n * sizeof *p);
  for (size_t i = 0; i < n; i++)
    {
      p[i] = i;
      l[i * n + i] = 1, u[i * n + i] = d[i];
      for (size_t j = 0; j < i; j++)
        l[i * n + j] = (2 * gsl_rng_uniform (r) - 1) / (double) n;
      for (size_t j = i + 1; j < n; j++)
        u[i * n + j] = (2 * gsl_rng_uniform (r) - 1) / (double) n;
    }
  *parity = 1;
  for (size_t i = n - 1; i > 0; i--)
    {
      size_t j = gsl_rng_uniform_int (r, i + 1);
      if (j != i)
        {
          size_t t = p[i];
          p[i] = p[j], p[j] = t;
          *parity = -*parity;
        }
    }
  /* row p[i] of A is row i of L U */
  for (size_t i = 0; i < n; i++)
    for (size_t j = 0; j < n; j++)
      {
        double s = 0;
        for (size_t k = 0; k <= (i < j ? i : j); k++)
          s += l[i * n + k] * u[k * n + j];
        a[p[i] * n + j] = s;
      }
  free (l);
  free (u);
  free (p);
}

static double
max_abs (const double x[], size_t n)
{
  double m = 0;
  for (size_t i = 0; i < n; i++)
    m = fmax (m, fabs (x[i]));
  return m;
}

int
main (void)
{
  const size_t sizes[] = { 5, 33, AJ__LU_LAPACK_MIN - 1, AJ__LU_LAPACK_MIN, 129, 258 };
  const size_t nsizes = sizeof sizes / sizeof *sizes;
  plan ((int) (4 * nsizes + 4));
  diag ("LAPACK from %d rows: %s", AJ__LU_LAPACK_MIN, aj__lu_lapack () ? "yes" : "no (GSL at every size)");
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  double *a = malloc (NMAX * NMAX * sizeof *a), *a0 = malloc (NMAX * NMAX * sizeof *a0);
  double d[NMAX], x[NMAX], b[NMAX], y[NMAX];
  size_t piv[NMAX];
  for (size_t k = 0; k < nsizes; k++)
    {
      size_t n = sizes[k];
      /* diagonal of modulus 0.5 to 2, a third of it negative */
      double lndet = 0;
      int dsign = 1;
      for (size_t i = 0; i < n; i++)
        {
          d[i] = exp (log (0.5) + gsl_rng_uniform (r) * log (4));
          if (gsl_rng_uniform (r) < 1.0 / 3)
            d[i] = -d[i], dsign = -dsign;
          lndet += log (fabs (d[i]));
        }
      int parity;
      build (r, n, d, a0, &parity);
      for (size_t i = 0; i < n; i++)
        x[i] = gsl_rng_uniform (r) - 0.5;
      for (size_t i = 0; i < n; i++)
        {
          b[i] = 0;
          for (size_t j = 0; j < n; j++)
            b[i] += a0[i * n + j] * x[j];
        }
      memcpy (a, a0, n * n * sizeof *a);
      int signum, status = aj__lu_decomp (a, n, piv, &signum);
      ok (status == AJ_OK, "n = %zu: factorised", n);
      int sgn = aj__lu_sgndet (a, n, signum);
      /* and with two rows swapped, the other sign */
      double *sw = malloc (n * n * sizeof *sw);
      memcpy (sw, a0, n * n * sizeof *sw);
      memcpy (sw, a0 + n, n * sizeof *sw);
      memcpy (sw + n, a0, n * sizeof *sw);
      size_t piv2[NMAX];
      int signum2, sgn2 = aj__lu_decomp (sw, n, piv2, &signum2) ? 0 : aj__lu_sgndet (sw, n, signum2);
      free (sw);
      ok (sgn == parity * dsign && sgn2 == -sgn,
          "n = %zu: the determinant's sign, %+d (rows 0 and 1 swapped: %+d)", n, sgn, sgn2);
      /* the factors' diagonal is a pivoted one, not D: its product is
         det A to rounding, n terms of relative error ~ n eps each */
      is_double (aj__lu_lndet (a, n), lndet, 1e-14 * (double) n * (double) n,
                 "n = %zu: log |det A| = sum log |d_i| (%.6f)", n, lndet);
      /* backward stable: the error is the condition number (of order 10
         here) times n eps */
      aj__lu_solve (a, n, piv, b, y);
      double err = 0;
      for (size_t i = 0; i < n; i++)
        err = fmax (err, fabs (y[i] - x[i]));
      ok (err <= 1e-12 * max_abs (x, n), "n = %zu: A^-1 (A x) = x (%.1e)", n, err);
    }

  /* b and x the same array (A0, B, X are the last size's) */
  size_t n = sizes[nsizes - 1];
  memcpy (a, a0, n * n * sizeof *a);
  int signum;
  aj__lu_decomp (a, n, piv, &signum);
  for (size_t i = 0; i < n; i++)
    y[i] = b[i];
  aj__lu_solve (a, n, piv, y, y);
  double err = 0;
  for (size_t i = 0; i < n; i++)
    err = fmax (err, fabs (y[i] - x[i]));
  ok (err <= 1e-12 * max_abs (x, n), "in place (B = X): the same solution (%.1e)", err);

  /* a zero column: an exactly zero pivot, at both kinds of size */
  int refused = 1;
  for (size_t k = 0; k < 2; k++)
    {
      size_t m = k ? 100 : 20;
      for (size_t i = 0; i < m * m; i++)
        a[i] = gsl_rng_uniform (r);
      for (size_t i = 0; i < m; i++)
        a[i * m + m / 2] = 0;
      refused &= aj__lu_decomp (a, m, piv, &signum) == AJ_ENOBALANCE;
    }
  ok (refused, "a singular matrix (a zero column) is AJ_ENOBALANCE, at 20 and 100 rows");

  /* two threads at once, many times: the bytes of one */
  double *ref = malloc (n * n * sizeof *ref);
  memcpy (ref, a0, n * n * sizeof *ref);
  size_t refpiv[NMAX];
  aj__lu_decomp (ref, n, refpiv, &signum);
  int same = 1, calls = 0;
#pragma omp parallel num_threads (2) reduction (&& : same) reduction (+ : calls)
  {
    double *w = malloc (n * n * sizeof *w);
    size_t wp[NMAX];
    for (int it = 0; it < 40; it++)
      {
        memcpy (w, a0, n * n * sizeof *w);
        int s;
        same = same && aj__lu_decomp (w, n, wp, &s) == AJ_OK
               && memcmp (w, ref, n * n * sizeof *w) == 0
               && memcmp (wp, refpiv, n * sizeof *wp) == 0;
        calls++;
      }
    free (w);
  }
  ok (same, "two threads at once, %d factorisations at %zu rows: each the bytes of one thread's",
      calls, n);
  /* the library's OpenMP thread count is the caller's after its calls */
#ifdef _OPENMP
  omp_set_num_threads (3);
  memcpy (a, a0, n * n * sizeof *a);
  aj__lu_decomp (a, n, piv, &signum);
  aj__lu_solve (a, n, piv, b, y);
  ok (omp_get_max_threads () == 3, "the caller's OpenMP thread count is left as it was (%d)",
      omp_get_max_threads ());
#else
  ok (1, "the caller's OpenMP thread count is left as it was # SKIP no OpenMP");
#endif
  free (ref);
  free (a);
  free (a0);
  gsl_rng_free (r);
  return exit_status ();
}
