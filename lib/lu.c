/* lu.c: LU factorisation of dense square matrices, by GSL or, for the
   large ones, LAPACK.

   The continuation's bordered Jacobians reach 258 rows, and their
   factorisations were half its time on GSL's own CBLAS, an unblocked
   reference.  Linking an optimised CBLAS under GSL would help them but
   slows the small systems that maps solve by the thousand (its call
   overhead dominates below about 60 rows: measured, BLIS and OpenBLAS
   both made Figs. 3B and 3D 10 to 15% slower).  So GSL keeps its CBLAS,
   and sizes from AJ__LU_LAPACK_MIN on go to LAPACK's dgetrf/dgetrs
   (through LAPACKE), whose BLAS is the system's.

   The matrix is row-major; LAPACK, column-major, sees its transpose:
   dgetrf factors A' = P L U, det A = det A', and A x = b is A'' x = b,
   dgetrs with TRANS 'T'.  The factors' diagonal (U's) lies where GSL's
   does, so the determinant is read the same way from either.

   LAPACK is used only where it gives the same bytes on any number of the
   library's threads and is safe to call from two at once: OpenBLAS held
   to one thread a call (its own threads would split a factorisation
   made outside the library's parallel sections, and round differently:
   measured), its pthreads build by its setter, its OpenMP build, which
   takes the caller's OpenMP thread count at every call, by setting that
   to 1 around the call; or a LAPACK that is not OpenBLAS (the reference
   one is sequential).  OpenBLAS's serial build takes no locks (measured:
   different results from run to run when two threads call it): with it,
   GSL factorises every size.  LAPACKE is loaded at the first call that
   needs it (below). */
#include <config.h>

#include <math.h>
#include <threads.h>
#include <gsl/gsl_linalg.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "internal.h"
#include "lu.h"

#ifdef HAVE_LAPACKE
#include <dlfcn.h>
#include <lapacke.h>

/* LAPACKE is loaded at the first factorisation that needs it, not with
   the library: LAPACK on OpenBLAS (36 MB, and libgfortran) loaded with
   every tool cost 7 ms and 3.4 MB a run (measured: aj-linear 10.5 ->
   17.4 ms), where only continuation and long series use it. */
typedef lapack_int (*getrf_fn) (int, lapack_int, lapack_int, double *, lapack_int,
                                lapack_int *);
typedef lapack_int (*getrs_fn) (int, char, lapack_int, lapack_int, const double *,
                                lapack_int, const lapack_int *, double *, lapack_int);
static getrf_fn lapack_getrf;
static getrs_fn lapack_getrs;
static int lapack_usable;
static once_flag lapack_once = ONCE_FLAG_INIT;

static void
lapack_setup (void)
{
  void *lib = dlopen (AJ_LAPACKE_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (lib == NULL)
    return;                     /* GSL at every size */
  lapack_getrf = (getrf_fn) dlsym (lib, "LAPACKE_dgetrf_work");
  lapack_getrs = (getrs_fn) dlsym (lib, "LAPACKE_dgetrs_work");
  /* OpenBLAS's controls, when it is the LAPACK (found among LAPACKE's
     dependencies) */
  void (*set_threads) (int) = (void (*) (int)) dlsym (lib, "openblas_set_num_threads");
  int (*parallel) (void) = (int (*) (void)) dlsym (lib, "openblas_get_parallel");
  if (lapack_getrf == NULL || lapack_getrs == NULL)
    return;
  if (set_threads == NULL || parallel == NULL)
    lapack_usable = 1;          /* not OpenBLAS */
  else if (parallel () != 0)
    {
      /* pthreads or OpenMP: safe from two threads.  One thread a call:
         the pthreads build from here on; the OpenMP build takes the
         calling thread's OpenMP count at every call (one inside a
         parallel region), which one_thread sets around the call.  Its
         setter also sets the caller's OpenMP count: put back. */
#ifdef _OPENMP
      int threads = omp_get_max_threads ();
#endif
      set_threads (1);
#ifdef _OPENMP
      omp_set_num_threads (threads);
#endif
      lapack_usable = 1;
    }
  /* (the library stays loaded: the factorisations go on using it) */
}

int
aj__lu_lapack (void)
{
  call_once (&lapack_once, lapack_setup);
  return lapack_usable;
}

/* Around a LAPACK call: the calling thread's OpenMP count 1 (and back),
   for a LAPACK built with OpenMP; *SAVED the count to put back, 0 for
   none (in a parallel region it runs on one thread already). */
static void
one_thread (int *saved)
{
  *saved = 0;
#ifdef _OPENMP
  if (!omp_in_parallel () && (*saved = omp_get_max_threads ()) != 1)
    omp_set_num_threads (1);
  else
    *saved = 0;
#endif
}

static void
threads_back (int saved)
{
#ifdef _OPENMP
  if (saved)
    omp_set_num_threads (saved);
#else
  (void) saved;
#endif
}

static int
by_lapack (size_t n)
{
  return n >= AJ__LU_LAPACK_MIN && n <= AJ__LU_MAX && aj__lu_lapack ();
}
#else
int
aj__lu_lapack (void)
{
  return 0;
}
#endif

int
aj__lu_decomp (double *a, size_t n, size_t piv[], int *signum)
{
#ifdef HAVE_LAPACKE
  if (by_lapack (n))
    {
      lapack_int ip[AJ__LU_MAX], ln = (lapack_int) n;
      int saved;
      one_thread (&saved);
      lapack_int info = lapack_getrf (LAPACK_COL_MAJOR, ln, ln, a, ln, ip);
      threads_back (saved);
      if (info < 0)
        AJ_FAIL (GSL_EINVAL);
      int s = 1;
      for (size_t i = 0; i < n; i++)
        {
          piv[i] = (size_t) ip[i];
          if (ip[i] != (lapack_int) (i + 1))
            s = -s;
        }
      *signum = s;
      if (info > 0)
        AJ_FAIL (AJ_ENOBALANCE);   /* an exactly zero pivot */
      return AJ_OK;
    }
#endif
  gsl_matrix_view m = gsl_matrix_view_array (a, n, n);
  gsl_permutation p = { n, piv };
  if (gsl_linalg_LU_decomp (&m.matrix, &p, signum))
    AJ_FAIL (AJ_ENOBALANCE);
  for (size_t i = 0; i < n; i++)
    if (a[i * n + i] == 0)
      AJ_FAIL (AJ_ENOBALANCE);
  return AJ_OK;
}

int
aj__lu_solve (const double *lu, size_t n, const size_t piv[], const double b[], double x[])
{
#ifdef HAVE_LAPACKE
  if (by_lapack (n))
    {
      lapack_int ip[AJ__LU_MAX], ln = (lapack_int) n;
      for (size_t i = 0; i < n; i++)
        ip[i] = (lapack_int) piv[i];
      if (x != b)
        for (size_t i = 0; i < n; i++)
          x[i] = b[i];
      int saved;
      one_thread (&saved);
      lapack_int info = lapack_getrs (LAPACK_COL_MAJOR, 'T', ln, 1, lu, ln, ip, x, ln);
      threads_back (saved);
      if (info)
        AJ_FAIL (GSL_EINVAL);
      return AJ_OK;
    }
#endif
  gsl_matrix_const_view m = gsl_matrix_const_view_array (lu, n, n);
  gsl_permutation p = { n, (size_t *) piv };
  gsl_vector_view xv = gsl_vector_view_array (x, n);
  int status;
  if (x == b)
    status = gsl_linalg_LU_svx (&m.matrix, &p, &xv.vector);
  else
    {
      gsl_vector_const_view bv = gsl_vector_const_view_array (b, n);
      status = gsl_linalg_LU_solve (&m.matrix, &p, &bv.vector, &xv.vector);
    }
  if (status)
    AJ_FAIL (AJ_ENOBALANCE);
  return AJ_OK;
}

int
aj__lu_sgndet (const double *lu, size_t n, int signum)
{
  int s = signum;
  for (size_t i = 0; i < n; i++)
    {
      double u = lu[i * n + i];
      if (u < 0)
        s = -s;
      else if (u == 0)
        return 0;
    }
  return s;
}

double
aj__lu_lndet (const double *lu, size_t n)
{
  double l = 0;
  for (size_t i = 0; i < n; i++)
    l += log (fabs (lu[i * n + i]));
  return l;
}
