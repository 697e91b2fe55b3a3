/* continuation.c: branches of periodic orbits.  The harmonic-balance
   equations R (x; lambda) = 0 of hb.c (x the orbit's Fourier
   coefficients, lambda a model parameter, the drive frequency by default)
   are followed by pseudo-arclength continuation in z = (x, u), u the
   parameter scaled to [0, 1] over its range (in log lambda for a range
   of a decade or more): an Euler predictor along the unit tangent, Newton
   on R = 0 in the plane through the prediction normal to the tangent,
   and step control.  Along a branch four test functions are watched,
   as AUTO-07p watches them: the tangent's u component (a fold, LP), the
   determinant of the augmented Jacobian [R_x R_u; t'] (a branch point,
   BP), and from the Floquet multipliers det (M + I) (period doubling, PD)
   and det M - 1 while they are complex (a torus, NS); a sign change is
   located by Brent's method on the arclength.  At a BP the second branch
   leaves along the null vector of [R_x R_u] orthogonal to the tangent
   (from GSL's SVD).  At a PD of a period-1 branch the orbit, written as
   a series of two drive periods (hb.c's q = 2: its harmonics the even
   ones), is a branch point of the doubled equations, and the branch of
   period-2 orbits leaves it the same way, one way (the null vector is in
   the odd harmonics; the other way is the orbit shifted by a period).
   Branches start at both ends of the range, at every seed orbit no
   branch passes through, then at the BPs and PDs. */
#include <config.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "internal.h"
#include "lu.h"
#include "sim.h"

#define ZMAX (2 * AJ_HB_MAX_HARMONICS + 2)
#define MAX_CORRECT 8           /* Newton steps of one correction */
#define MAX_CHORD 30            /* chord steps, before Newton takes over */
#define CHORD_RATE 0.8          /* the contraction they must show */
#define AA_STALL 3              /* mixed chord steps without a new least */
#define AA_GROWTH 10            /* or one this far above it: they fail */
#define FD_STEP 1e-6            /* in u, for R_u by central differences */
#define LOCATE_TOL 1e-11        /* arclength, for an event's location */
#define MAX_ANGLE 0.15          /* rad between successive tangents */
#define EVENT_MULTIPLIER_TOL 1e-3   /* a located PD's multiplier from -1: the
                                       Floquet tolerance (1e-7 on the trace)
                                       amplified near the event, with room */
#define FLOQUET_REL_TOL 1e-7        /* hb.c's Floquet tolerance on the trace */
#define COARSE_MULTIPLIER 1e6       /* beyond it a branch's multipliers are
                                       computed coarsely: the small one is
                                       noise, the large one says unstable */

const char *const aj_event_names[] = { "-", "LP", "BP", "PD", "NS", NULL };
const char *const aj_branch_start_names[] = { "the range's low end", "the range's high end",
                                              "a seed orbit", "a branch point",
                                              "a period doubling", NULL };
const char *const aj_branch_end_names[] = { "reaches the end of the range",
                                            "leaves the joint's range",
                                            "closes on itself", "joins a known branch point",
                                            "stalls (no step converges)", "reaches its point limit",
                                            "needs more harmonics than the workspace holds",
                                            NULL };

enum { TEST_LP, TEST_BP, TEST_PD, TEST_NS, NTESTS };
static const aj_event test_event[NTESTS] = { AJ_EVENT_LP, AJ_EVENT_BP, AJ_EVENT_PD, AJ_EVENT_NS };

/* A point on a branch: the series (h harmonics at n samples, x = z[0..m-1],
   u = z[m], m = 2h + 1), its unit tangent, test functions and orbit. */
typedef struct
{
  size_t h, n;
  double z[ZMAX], t[ZMAX];
  int bp_sign;                  /* the augmented Jacobian's determinant: sign */
  double bp_lndet;              /* and log modulus */
  double test[NTESTS];
  aj_steady st;
} state;

typedef struct
{
  double value;
  size_t nharm;
  double x[2 * AJ_MAX_HARMONICS + 1];
} seed;

/* Anderson's mixing of the chord steps (below): the last AA_DEPTH
   differences of iterates and of their steps. */
#define AA_DEPTH 5

typedef struct
{
  int k;                                 /* columns held (<= AA_DEPTH) */
  double dx[AA_DEPTH][ZMAX], dg[AA_DEPTH][ZMAX];
  double x[ZMAX], g[ZMAX];               /* the last iterate and its step */
} mixing;

struct aj_cont
{
  aj_hb *hb;
  size_t hmax;
  double *a, *jx, *r, *rp, *rm, *rhs, *dz;   /* (ZMAX)^2, its m x m block, ZMAX */
  gsl_permutation *perm;
  gsl_matrix *svd_v;
  gsl_vector *svd_s, *svd_w;
  aj_params p;                  /* the model at the current u */
  aj_cont_options o;
  aj_steady_options so;
  double acc, lo_theta, hi_theta;
  size_t ratio;                 /* samples per harmonic */
  int log_scale;
  int by_freq;                  /* the parameter is freq: R_u in closed form */
  aj_cont_point *pts;
  double **zs;                  /* every point's z, for the on-branch test */
  size_t *hs, npts, cap;
  aj_cont_branch *br;
  size_t nbr, brcap;
  state *bps;                   /* branch points found, whether followed, */
  int *bp_done;
  unsigned *bp_period;          /* and the period of their branch */
  size_t nbp, bpcap;
  state *pds;                   /* period doublings found on period-1 */
  int *pd_done;                 /* branches, and whether followed */
  size_t npd, pdcap;
  unsigned period;              /* drive periods in the current branch's orbit */
  size_t nbp_given, npd_given;  /* a worker's: the points it was given */
  aj_cont *worker;              /* a second branch's, in parallel (or NULL) */
  seed *seeds;
  size_t nseeds, seedcap;
  unsigned long evals;
  int coarse;                   /* the branch's last multipliers beyond resolving */
  mixing mixing;                /* the chord steps' history */
  double *keep;                 /* the last tangent's factorisation, for the */
  size_t *keep_perm, keep_w;    /* corrector's chord steps (keep_w 0: none) */
  int lu_fresh, lu_sign;        /* c->a holds the corrector's last LU, of */
  size_t lu_w;                  /* this size, with */
  double lu_normal[ZMAX];       /* this last row */
};

void
aj_cont_options_default (aj_cont_options *o)
{
  *o = (aj_cont_options) { .param = "freq", .min = 1, .max = 40, .accuracy = 1e-8,
                           .ds = 0.01, .ds_min = 1e-7, .ds_max = 0.05, .max_points = 5000,
                           .max_branches = 64, .branch_switch = 1, .spin_limit = M_PI,
                           .threads = 0 };
}

aj_cont *
aj_cont_alloc (size_t hmax)
{
  if (hmax < 1 || hmax > AJ_HB_MAX_HARMONICS)
    return NULL;
  aj_cont *c = calloc (1, sizeof *c);
  if (c == NULL)
    return NULL;
  c->hmax = hmax;
  c->hb = aj_hb_alloc (hmax);
  size_t zm = 2 * hmax + 2;
  c->a = malloc (zm * zm * sizeof *c->a);
  c->jx = malloc (zm * zm * sizeof *c->jx);
  c->keep = malloc (zm * zm * sizeof *c->keep);
  c->keep_perm = malloc (zm * sizeof *c->keep_perm);
  double **v[] = { &c->r, &c->rp, &c->rm, &c->rhs, &c->dz };
  int ok = c->hb && c->a && c->jx && c->keep && c->keep_perm;
  for (size_t i = 0; i < sizeof v / sizeof *v; i++)
    ok = ok && (*v[i] = malloc (zm * sizeof **v[i])) != NULL;
  c->perm = gsl_permutation_alloc (zm);
  c->svd_v = gsl_matrix_alloc (zm, zm);
  c->svd_s = gsl_vector_alloc (zm);
  c->svd_w = gsl_vector_alloc (zm);
  if (!ok || !c->perm || !c->svd_v || !c->svd_s || !c->svd_w)
    {
      aj_cont_free (c);
      return NULL;
    }
  return c;
}

static void
clear_points (aj_cont *c)
{
  for (size_t i = 0; i < c->npts; i++)
    free (c->zs[i]);
  c->npts = 0;
  c->nbr = 0;
  c->nbp = 0;
  c->npd = 0;
}

void
aj_cont_free (aj_cont *c)
{
  if (c == NULL)
    return;
  clear_points (c);
  aj_hb_free (c->hb);
  double *v[] = { c->a, c->jx, c->r, c->rp, c->rm, c->rhs, c->dz, c->keep };
  for (size_t i = 0; i < sizeof v / sizeof *v; i++)
    free (v[i]);
  free (c->keep_perm);
  gsl_permutation_free (c->perm);
  gsl_matrix_free (c->svd_v);
  gsl_vector_free (c->svd_s);
  gsl_vector_free (c->svd_w);
  free (c->pts);
  free (c->zs);
  free (c->hs);
  free (c->br);
  free (c->bps);
  free (c->bp_done);
  free (c->bp_period);
  free (c->pds);
  free (c->pd_done);
  aj_cont_free (c->worker);
  free (c->seeds);
  free (c);
}

/* Grow *ARR (of *CAP elements of SIZE) to hold N. */
static int
reserve (void *arr, size_t *cap, size_t n, size_t size)
{
  if (n <= *cap)
    return AJ_OK;
  size_t want = *cap ? 2 * *cap : 16;
  while (want < n)
    want *= 2;
  void *p = realloc (*(void **) arr, want * size);
  if (p == NULL)
    AJ_FAIL (GSL_ENOMEM);
  *(void **) arr = p;
  *cap = want;
  return AJ_OK;
}

int
aj_cont_seed (aj_cont *c, double value, const aj_harmonic h[], size_t nharm)
{
  if (nharm < 1 || nharm > AJ_MAX_HARMONICS || !isfinite (value))
    AJ_FAIL (GSL_EINVAL);
  if (reserve (&c->seeds, &c->seedcap, c->nseeds + 1, sizeof *c->seeds))
    AJ_FAIL (GSL_ENOMEM);
  seed *s = &c->seeds[c->nseeds++];
  s->value = value;
  s->nharm = nharm;
  aj__hb_from_harmonics (h, nharm, 0, s->x);   /* relative to P's own phase */
  return AJ_OK;
}

size_t
aj_cont_count (const aj_cont *c)
{
  return c->npts;
}

const aj_cont_point *
aj_cont_get (const aj_cont *c, size_t i)
{
  return i < c->npts ? &c->pts[i] : NULL;
}

size_t
aj_cont_branches (const aj_cont *c)
{
  return c->nbr;
}

const aj_cont_branch *
aj_cont_branch_get (const aj_cont *c, size_t b)
{
  return b < c->nbr ? &c->br[b] : NULL;
}

unsigned long
aj_cont_evals (const aj_cont *c)
{
  return c->evals;
}

/* ------------------------------------------------------------ the system */

static double
value_of (const aj_cont *c, double u)
{
  const aj_cont_options *o = &c->o;
  return c->log_scale ? o->min * pow (o->max / o->min, u) : o->min + u * (o->max - o->min);
}

static double
u_of (const aj_cont *c, double v)
{
  const aj_cont_options *o = &c->o;
  return c->log_scale ? log (v / o->min) / log (o->max / o->min) : (v - o->min) / (o->max - o->min);
}

static int
set_u (aj_cont *c, double u)
{
  return aj_params_set (&c->p, c->o.param, value_of (c, u));
}

static int
residual (aj_cont *c, size_t h, size_t n, const double z[], double u, double r[], double *jac)
{
  int status = set_u (c, u);
  if (status)
    return status;
  aj__hb_set_periods (c->hb, c->period);
  status = aj__hb_eval (c->hb, &c->p, h, n, z, r, jac);
  c->evals += n;
  return status;
}

/* The augmented matrix [R_x R_u; NORMAL'] at Z into c->a, R into c->r. */
static int
augmented (aj_cont *c, size_t h, size_t n, const double z[], const double normal[])
{
  size_t m = 2 * h + 1, w = m + 1;
  double u = z[m];
  c->lu_fresh = 0;
  int status;
  if (c->by_freq)
    {
      /* R_u in closed form: dR/df (hb.c) times df/du */
      const aj_cont_options *o = &c->o;
      double dfdu = c->log_scale ? value_of (c, u) * log (o->max / o->min) : o->max - o->min;
      if ((status = residual (c, h, n, z, u, c->r, c->jx)))
        return status;
      aj__hb_dfreq (c->hb, z, c->rp);
      for (size_t i = 0; i < m; i++)
        c->rp[i] *= dfdu;
    }
  else
    {
      status = residual (c, h, n, z, u + FD_STEP, c->rp, NULL);
      if (!status)
        status = residual (c, h, n, z, u - FD_STEP, c->rm, NULL);
      if (!status)
        status = residual (c, h, n, z, u, c->r, c->jx);
      if (status)
        return status;
      for (size_t i = 0; i < m; i++)
        c->rp[i] = (c->rp[i] - c->rm[i]) / (2 * FD_STEP);
    }
  for (size_t i = 0; i < m; i++)
    {
      memcpy (c->a + i * w, c->jx + i * m, m * sizeof *c->a);
      c->a[i * w + m] = c->rp[i];
    }
  memcpy (c->a + m * w, normal, w * sizeof *c->a);
  return AJ_OK;
}

static int
lu_solve (aj_cont *c, size_t w, const double b[], double x[], int *sign)
{
  int s, status;
  /* (singular, a zero pivot: no unique correction) */
  if ((status = aj__lu_decomp (c->a, w, c->perm->data, &s))
      || (status = aj__lu_solve (c->a, w, c->perm->data, b, x)))
    return status;
  if (sign)
    *sign = s;
  return AJ_OK;
}

static double
dot (const double a[], const double b[], size_t w)
{
  double s = 0;
  for (size_t i = 0; i < w; i++)
    s += a[i] * b[i];
  return s;
}

static double
norm_inf (const double a[], size_t w)
{
  double s = 0;
  for (size_t i = 0; i < w; i++)
    s = fmax (s, fabs (a[i]));
  return s;
}

/* Anderson's mixing of the last AA_DEPTH chord steps (Walker and Ni,
   SIAM J. Numer. Anal. 49, 2011): the chord iteration z <- z + g(z),
   g = -K^-1 F(z) with K a nearby point's factorisation, converges only
   as fast as K^-1 J is near the identity, and near a saddle a few of its
   directions are not (the chord steps stall or grow at 1e-5 rad after
   contracting at 0.1).  Each step is instead the combination of the last
   ones whose g is least (a least-squares problem of AA_DEPTH columns):
   a secant correction of K on those directions, for a residual and a
   back-substitution a step, where the alternative is a factorisation.
   Z + G mixed with the history MX holds (W components), MX updated; the
   first step of a run (MX->k < 0) is the plain chord step. */
static void
mix (mixing *mx, double z[], const double g[], size_t w)
{
  if (mx->k >= 0)
    {
      /* the newest differences go last; the oldest falls out when full
         (at most W of them: the least squares need as many rows) */
      if (mx->k == AA_DEPTH || (size_t) mx->k == w)
        {
          memmove (mx->dx[0], mx->dx[1], (AA_DEPTH - 1) * sizeof mx->dx[0]);
          memmove (mx->dg[0], mx->dg[1], (AA_DEPTH - 1) * sizeof mx->dg[0]);
          mx->k--;
        }
      for (size_t i = 0; i < w; i++)
        {
          mx->dx[mx->k][i] = z[i] - mx->x[i];
          mx->dg[mx->k][i] = g[i] - mx->g[i];
        }
      mx->k++;
    }
  else
    mx->k = 0;
  memcpy (mx->x, z, w * sizeof *z);
  memcpy (mx->g, g, w * sizeof *g);
  double gamma[AA_DEPTH] = { 0 };
  int k = mx->k;
  if (k > 0)
    {
      /* gamma = argmin |g - dG gamma|, by GSL's Householder QR */
      double a[ZMAX * AA_DEPTH], tau[AA_DEPTH], rhs[ZMAX], res[ZMAX];
      for (size_t i = 0; i < w; i++)
        for (int j = 0; j < k; j++)
          a[i * k + j] = mx->dg[j][i];
      memcpy (rhs, g, w * sizeof *g);
      gsl_matrix_view av = gsl_matrix_view_array (a, w, k);
      gsl_vector_view tv = gsl_vector_view_array (tau, k), bv = gsl_vector_view_array (rhs, w),
                      gv = gsl_vector_view_array (gamma, k), rv = gsl_vector_view_array (res, w);
      int ok = !gsl_linalg_QR_decomp (&av.matrix, &tv.vector);
      double scale = 1e-12 * norm_inf (g, w);
      for (int j = 0; ok && j < k; j++)   /* dependent columns: start again */
        ok = fabs (a[j * k + j]) > scale;
      if (ok)
        ok = !gsl_linalg_QR_lssolve (&av.matrix, &tv.vector, &bv.vector, &gv.vector,
                                     &rv.vector);
      for (int j = 0; ok && j < k; j++)
        ok = isfinite (gamma[j]);
      if (!ok)
        {
          mx->k = 0;
          k = 0;
        }
    }
  for (size_t i = 0; i < w; i++)
    {
      double d = g[i];
      for (int j = 0; j < k; j++)
        d -= gamma[j] * (mx->dx[j][i] + mx->dg[j][i]);
      z[i] += d;
    }
}

/* Chord steps, mixed, from S->z towards the branch in the plane through
   ZP normal to NORMAL, with a factorisation LU (PERM) of the augmented
   matrix at a nearby point: residuals only, no Jacobian and no
   factorisation, each far cheaper than a factorisation (at 128 harmonics
   a hundredth of one).  0 when a step is below the tolerance TOL (with
   the CHORD_RATE contraction's margin); 1 when the first is not at most
   CHORD_RATE of LAST, or they stop falling. */
static int
chord (aj_cont *c, state *s, const double zp[], const double normal[], double tol,
       double *lu, size_t *perm_data, double last)
{
  size_t m = 2 * s->h + 1, w = m + 1;
  mixing *mx = &c->mixing;
  mx->k = -1;
  double best = INFINITY;
  int since_best = 0;
  for (int it = 0; it < MAX_CHORD; it++)
    {
      if (residual (c, s->h, s->n, s->z, s->z[m], c->rhs, NULL))
        return 1;
      double off = 0;
      for (size_t i = 0; i < w; i++)
        off += normal[i] * (s->z[i] - zp[i]);
      c->rhs[m] = off;
      if (aj__lu_solve (lu, w, perm_data, c->rhs, c->dz))
        return 1;
      double step = norm_inf (c->dz, w);
      if (!isfinite (step) || (it == 0 && step > CHORD_RATE * last))
        return 1;
      /* the chord step from here below tol by the margin a contraction of
         CHORD_RATE would leave for the rest: an estimate (measured, the
         true Newton correction at the accepted points: above tol at 1 of
         652 in the default diagram, 2.8 tol, and at 9 of 2943 in t-cont,
         at most 32 tol; before the mixing 1 and 7, 1.2 and 3.8e3 tol) */
      if (step <= tol * (1 - CHORD_RATE))
        {
          for (size_t i = 0; i < w; i++)
            s->z[i] -= c->dz[i];
          return 0;
        }
      if (step < best)
        best = step, since_best = 0;
      else if (++since_best >= AA_STALL || step > AA_GROWTH * best)
        return 1;
      for (size_t i = 0; i < w; i++)
        c->dz[i] = -c->dz[i];
      mix (mx, s->z, c->dz, w);
    }
  return 1;
}

/* Newton from the prediction ZP in the plane through it normal to NORMAL:
   S->z on the branch (S->h, S->n set).  First chord steps with the last
   tangent's factorisation (the Jacobian of a point a step away); where
   they do not contract (near a saddle, the Jacobian changes fast between
   points), Newton, each of whose factorisations then serves chord steps
   before the next is made (simplified Newton: one factorisation fewer a
   correction, the costliest part at many harmonics). */
static int
correct_n (aj_cont *c, state *s, const double zp[], const double normal[], int maxit)
{
  size_t m = 2 * s->h + 1, w = m + 1;
  double tol = 1e-2 * c->acc, last = INFINITY, z1[ZMAX];
  int strict = maxit <= MAX_CORRECT;
  if (s->z != zp)
    memcpy (s->z, zp, w * sizeof *zp);
  c->lu_fresh = 0;
  if (c->keep_w == w && chord (c, s, zp, normal, tol, c->keep, c->keep_perm, INFINITY) == 0)
    return AJ_OK;
  memcpy (s->z, zp, w * sizeof *zp);
  for (int it = 0; it < maxit; it++)
    {
      int status = augmented (c, s->h, s->n, s->z, normal);
      if (status)
        return status;
      memcpy (c->rhs, c->r, m * sizeof *c->rhs);
      double off = 0;
      for (size_t i = 0; i < w; i++)
        off += normal[i] * (s->z[i] - zp[i]);
      c->rhs[m] = off;
      if ((status = lu_solve (c, w, c->rhs, c->dz, &c->lu_sign)))
        return status;
      for (size_t i = 0; i < w; i++)
        s->z[i] -= c->dz[i];
      double step = norm_inf (c->dz, w);
      if (!isfinite (step) || (strict && it >= 2 && step > 0.5 * last))
        AJ_FAIL (AJ_ENOBALANCE);   /* not converging quadratically: smaller steps */
      if (step <= tol)
        {
          /* the factorisation, a step of at most tol away, serves the tangent */
          c->lu_fresh = 1;
          c->lu_w = w;
          memcpy (c->lu_normal, normal, w * sizeof *normal);
          return AJ_OK;
        }
      memcpy (z1, s->z, w * sizeof *z1);
      if (chord (c, s, zp, normal, tol, c->a, c->perm->data, step) == 0)
        return AJ_OK;
      memcpy (s->z, z1, w * sizeof *z1);
      last = step;
    }
  AJ_FAIL (AJ_ENOBALANCE);
}

static int
correct (aj_cont *c, state *s, const double zp[], const double normal[])
{
  return correct_n (c, s, zp, normal, MAX_CORRECT);
}

/* The unit tangent at S (oriented along PREV), the BP test's determinant. */
static int
tangent (aj_cont *c, state *s, const double prev[])
{
  size_t m = 2 * s->h + 1, w = m + 1;
  memset (c->rhs, 0, w * sizeof *c->rhs);
  c->rhs[m] = 1;
  int sign, status;
  if (c->lu_fresh && c->lu_w == w && memcmp (c->lu_normal, prev, w * sizeof *prev) == 0)
    {
      if ((status = aj__lu_solve (c->a, w, c->perm->data, c->rhs, s->t)))
        return status;
      sign = c->lu_sign;
    }
  else if ((status = augmented (c, s->h, s->n, s->z, prev))
           || (status = lu_solve (c, w, c->rhs, s->t, &sign)))
    return status;
  double len = sqrt (dot (s->t, s->t, w));
  for (size_t i = 0; i < w; i++)
    s->t[i] /= len;
  /* det [R_x R_u; t'] has the sign of det [R_x R_u; prev'] (both are the
     cofactor vector, parallel to t, dotted with a vector along t) */
  s->bp_sign = aj__lu_sgndet (c->a, w, sign);
  s->bp_lndet = aj__lu_lndet (c->a, w);
  memcpy (c->keep, c->a, w * w * sizeof *c->a);
  memcpy (c->keep_perm, c->perm->data, w * sizeof *c->keep_perm);
  c->keep_w = w;
  s->test[TEST_LP] = s->t[m];
  return AJ_OK;
}

/* The orbit of S measured, its Floquet tests; in one coarse pass when the
   last point's multipliers were beyond resolving (c->coarse). */
static int
measure (aj_cont *c, state *s)
{
  int status = set_u (c, s->z[2 * s->h + 1]);
  aj__hb_set_periods (c->hb, c->period);
  if (!status)
    status = aj__hb_adopt (c->hb, &c->p, s->h, s->n, s->z);
  unsigned long ev = 0;
  if (!status)
    status = aj__hb_measure (c->hb, &c->so, c->coarse, &s->st, &ev);
  c->evals += ev;
  if (status)
    return status;
  gsl_complex tr = gsl_complex_add (s->st.floquet[0], s->st.floquet[1]);
  gsl_complex det = gsl_complex_mul (s->st.floquet[0], s->st.floquet[1]);
  double trr = GSL_REAL (tr), detr = GSL_REAL (det);
  s->test[TEST_PD] = 1 + trr + detr;
  s->test[TEST_NS] = trr * trr < 4 * detr ? detr - 1 : NAN;
  return AJ_OK;
}

static int
leaves (const aj_cont *c, const state *s)
{
  return !(s->st.max <= c->hi_theta && s->st.min >= c->lo_theta);
}

/* The sum of the top two harmonics' amplitudes. */
static double
top2 (const double x[], size_t h)
{
  double top = hypot (x[2 * h - 1], x[2 * h]);
  return h >= 2 ? top + hypot (x[2 * h - 3], x[2 * h - 2]) : top;
}

/* S and its tangent at H harmonics (more, zero-padded; u moves up). */
static void
resize (state *s, size_t h)
{
  size_t m = 2 * s->h + 1, m2 = 2 * h + 1;
  if (h == s->h)
    return;
  double u = s->z[m], tu = s->t[m];
  for (size_t i = m; i < m2; i++)
    s->z[i] = 0, s->t[i] = 0;
  s->z[m2] = u, s->t[m2] = tu;
  s->h = h;
}

static size_t
samples (const aj_cont *c, size_t h)
{
  return aj__hb_samples_for (h, c->ratio);
}

/* ----------------------------------------------------------- the output */

/* Room for N points (pts, and zs and hs, which follow its capacity). */
static int
reserve_points (aj_cont *c, size_t n)
{
  if (reserve (&c->pts, &c->cap, n, sizeof *c->pts))
    AJ_FAIL (GSL_ENOMEM);
  double **zs = realloc (c->zs, c->cap * sizeof *zs);
  if (zs == NULL)
    AJ_FAIL (GSL_ENOMEM);
  c->zs = zs;
  size_t *hs = realloc (c->hs, c->cap * sizeof *hs);
  if (hs == NULL)
    AJ_FAIL (GSL_ENOMEM);
  c->hs = hs;
  return AJ_OK;
}

static int
store (aj_cont *c, const state *s, unsigned branch, aj_event ev)
{
  size_t w = 2 * s->h + 2;
  int status = reserve_points (c, c->npts + 1);
  if (status)
    return status;
  if ((c->zs[c->npts] = malloc (w * sizeof (double))) == NULL)
    AJ_FAIL (GSL_ENOMEM);
  memcpy (c->zs[c->npts], s->z, w * sizeof (double));
  c->hs[c->npts] = s->h;
  aj_cont_point *pt = &c->pts[c->npts++];
  pt->branch = branch;
  pt->value = value_of (c, s->z[w - 1]);
  pt->event = ev;
  pt->stable = s->st.floquet_max < 1;
  pt->nharm = s->h;
  pt->steady = s->st;
  return AJ_OK;
}

/* ------------------------------------------------------------ locating */

/* The value of TEST at S (the BP test relative to REF's determinant;
   TEST < 0: u - BOUND). */
static double
test_value (const state *s, int test, double bound, const state *ref)
{
  if (test < 0)
    return s->z[2 * s->h + 1] - bound;
  if (test == TEST_BP)
    return s->bp_sign * exp (fmin (s->bp_lndet - ref->bp_lndet, 700));
  return s->test[test];
}

/* A probe DS along FROM's tangent: corrected (near a BP Newton converges
   only linearly, the plane meeting both branches there: more steps, no
   rate demanded), its tangent, and measured when TEST needs it (or
   ALWAYS). */
static int
probe (aj_cont *c, const state *from, double ds, int test, int always, state *s)
{
  size_t w = 2 * from->h + 2;
  double zp[ZMAX];
  for (size_t i = 0; i < w; i++)
    zp[i] = from->z[i] + ds * from->t[i];
  s->h = from->h, s->n = from->n;
  int status = correct_n (c, s, zp, from->t, 4 * MAX_CORRECT + 1);
  if (!status)
    status = tangent (c, s, from->t);
  if (!status && (always || test == TEST_PD || test == TEST_NS))
    status = measure (c, s);
  return status;
}

/* E: Newton at u = BOUND from the point a fraction Q of the way from LO
   to HI (the same size), and its tangent (oriented along PREV). */
static int
newton_at_bound (aj_cont *c, const state *lo, const state *hi, double q, double bound,
                 const double prev[], state *e)
{
  size_t w = 2 * lo->h + 2;
  double zp[ZMAX], en[ZMAX] = { 0 };
  for (size_t i = 0; i < w; i++)
    zp[i] = lo->z[i] + q * (hi->z[i] - lo->z[i]);
  zp[w - 1] = bound, en[w - 1] = 1;
  *e = *lo;
  int status = correct_n (c, e, zp, en, 4 * MAX_CORRECT + 1);
  return status ? status : tangent (c, e, prev);
}

/* Where TEST (or u - BOUND) changes sign between A (arclength 0) and B
   (DS): S there, measured; *AT its arclength from A.  Regula falsi with
   the Illinois rule on a bracket [lo, hi] whose ends are points on the
   branch; each probe is stepped from the bracket's lower end along its
   own tangent.  (Not a root finder on a fixed function of the arclength
   from A: near a branch point the plane through a far prediction meets
   the other branch too, and the corrector may land on it.) */
static int
locate (aj_cont *c, const state *a, const state *b, double ds, int test, double bound,
        state *s, double *at)
{
  state *lo = malloc (sizeof *lo), *hi = malloc (sizeof *hi);
  if (lo == NULL || hi == NULL)
    {
      free (lo);
      free (hi);
      AJ_FAIL (GSL_ENOMEM);
    }
  *lo = *a, *hi = *b;
  double s_lo = 0, s_hi = ds;
  double f_lo = test_value (lo, test, bound, a), f_hi = test_value (hi, test, bound, a);
  int side = 0, status = AJ_OK, past = 0;
  for (int it = 0; it < 200 && s_hi - s_lo > LOCATE_TOL; it++)
    {
      double wdt = s_hi - s_lo, x = (s_lo * f_hi - s_hi * f_lo) / (f_hi - f_lo);
      /* An estimate within 1% of an end is probed as far again from that
         end (past the root, if the estimate is good: the bracket then
         closes on it from the other side); bisecting there instead, as
         before, took the bracket from 0.05 to 1e-11 in 33 probes, the
         estimates all within 0.3% of the end (traced).  After such a
         probe that stayed on the end's side, one bisection. */
      int near = past == 0 && x >= s_lo && x <= s_hi
                 && (x < s_lo + 0.01 * wdt || x > s_hi - 0.01 * wdt);
      int toward_hi = near && x > s_lo + 0.5 * wdt;
      if (near)
        x = toward_hi ? s_hi - fmax (2 * (s_hi - x), 0.5 * LOCATE_TOL)
                      : s_lo + fmax (2 * (x - s_lo), 0.5 * LOCATE_TOL);
      else if (!(x >= s_lo + 0.01 * wdt && x <= s_hi - 0.01 * wdt))
        x = s_lo + 0.5 * wdt;
      past = 0;
      status = probe (c, lo, x - s_lo, test, 0, s);
      if (status)
        {
          x = s_lo + 0.5 * wdt;
          if ((status = probe (c, lo, x - s_lo, test, 0, s)))
            break;
        }
      double fx = test_value (s, test, bound, a);
      int to_lo = (fx < 0) == (f_lo < 0);
      if (near)
        past = to_lo != toward_hi;   /* it stayed on the end's side */
      if (to_lo)
        {
          *lo = *s, s_lo = x, f_lo = fx;
          if (side == -1)
            f_hi /= 2;
          side = -1;
        }
      else
        {
          *hi = *s, s_hi = x, f_hi = fx;
          if (side == 1)
            f_lo /= 2;
          side = 1;
        }
    }
  /* The root by a last false position on the raw values at the bracket's
     ends (the ends are 1e-11 apart, or as close as the corrector gets to
     a BP, where Newton fails: about 1e-6 at rtol 1e-9), the point there
     corrected, or interpolated between the ends where the corrector
     cannot reach it (a BP: between two points 1e-6 apart the
     interpolation is off by 1e-12).  The BP's direction is the chord from
     A to B, the branch's secant across it: at the BP itself the tangent
     solve is singular. */
  f_lo = test_value (lo, test, bound, a), f_hi = test_value (hi, test, bound, a);
  double q = f_hi != f_lo ? f_lo / (f_lo - f_hi) : 0.5;
  q = q < 0 ? 0 : q > 1 ? 1 : q;
  *at = s_lo + q * (s_hi - s_lo);
  size_t w = 2 * lo->h + 2;
  if (test < 0)
    {
      /* the range's end exactly */
      if ((status = newton_at_bound (c, lo, hi, q, bound, a->t, s)))
        *s = *lo, s_hi = INFINITY;   /* fails below */
    }
  else if (test == TEST_BP || probe (c, lo, *at - s_lo, test, 0, s) != AJ_OK)
    {
      *s = *lo;
      for (size_t i = 0; i < w; i++)
        s->z[i] = lo->z[i] + q * (hi->z[i] - lo->z[i]);
    }
  if (test == TEST_BP)
    {
      double len = 0;
      for (size_t i = 0; i < w; i++)
        s->t[i] = b->z[i] - a->z[i], len += s->t[i] * s->t[i];
      for (size_t i = 0; i < w; i++)
        s->t[i] /= sqrt (len);
    }
  free (lo);
  free (hi);
  if (status && s_hi - s_lo > 1e-4 * ds)
    return status;              /* no bracket to speak of */
  return measure (c, s);
}

/* ----------------------------------------------------------- following */

static int
same_point (const double za[], size_t ha, const double zb[], size_t hb, double tol)
{
  size_t h = ha > hb ? ha : hb;
  for (size_t i = 0; i < 2 * h + 1; i++)
    {
      double va = i < 2 * ha + 1 ? za[i] : 0, vb = i < 2 * hb + 1 ? zb[i] : 0;
      if (fabs (va - vb) > tol)
        return 0;
    }
  return fabs (za[2 * ha + 1] - zb[2 * hb + 1]) <= tol;
}

/* The known branch point on a branch of PERIOD that S coincides with, or -1. */
static long
known_bp_of (const aj_cont *c, const state *s, unsigned period)
{
  for (size_t i = 0; i < c->nbp; i++)
    if (c->bp_period[i] == period && same_point (c->bps[i].z, c->bps[i].h, s->z, s->h, 1e-5))
      return (long) i;
  return -1;
}

static long
known_bp (const aj_cont *c, const state *s)
{
  return known_bp_of (c, s, c->period);
}

/* Branch point S, on a branch of PERIOD, followed (DONE) or not. */
static int
add_bp (aj_cont *c, const state *s, int done, unsigned period)
{
  if (reserve (&c->bps, &c->bpcap, c->nbp + 1, sizeof *c->bps))
    AJ_FAIL (GSL_ENOMEM);
  int *d = realloc (c->bp_done, c->bpcap * sizeof *d);
  if (d == NULL)
    AJ_FAIL (GSL_ENOMEM);
  c->bp_done = d;
  unsigned *q = realloc (c->bp_period, c->bpcap * sizeof *q);
  if (q == NULL)
    AJ_FAIL (GSL_ENOMEM);
  c->bp_period = q;
  c->bps[c->nbp] = *s;
  c->bp_period[c->nbp] = period;
  c->bp_done[c->nbp++] = done;
  return AJ_OK;
}

static int
add_pd (aj_cont *c, const state *s, int done)
{
  if (reserve (&c->pds, &c->pdcap, c->npd + 1, sizeof *c->pds))
    AJ_FAIL (GSL_ENOMEM);
  int *d = realloc (c->pd_done, c->pdcap * sizeof *d);
  if (d == NULL)
    AJ_FAIL (GSL_ENOMEM);
  c->pd_done = d;
  c->pds[c->npd] = *s;
  c->pd_done[c->npd++] = done;
  return AJ_OK;
}

/* ------------------------------------------------------------ parallel */

/* Whether a second branch can be followed at the same time (threads
   allowing, NEED more branches within the cap), on the worker, prepared
   here: the run's settings and the branch points known so far.  Its
   allocation (FFTW's planner) stays on this thread. */
static int
parallel (aj_cont *c, unsigned need)
{
#ifdef _OPENMP
  int threads = c->o.threads > 0 ? c->o.threads : omp_get_max_threads ();
#else
  int threads = 1;
#endif
  if (threads < 2 || c->nbr + need > c->o.max_branches)
    return 0;
  if (c->worker == NULL && (c->worker = aj_cont_alloc (c->hmax)) == NULL)
    return 0;                   /* then one after the other */
  aj_cont *w = c->worker;
  clear_points (w);
  w->p = c->p, w->o = c->o, w->so = c->so;
  w->o.threads = 1;
  w->acc = c->acc, w->ratio = c->ratio, w->log_scale = c->log_scale, w->by_freq = c->by_freq;
  w->lo_theta = c->lo_theta, w->hi_theta = c->hi_theta;
  w->evals = 0, w->keep_w = 0, w->coarse = 0;
  for (size_t i = 0; i < c->nbp; i++)
    if (add_bp (w, &c->bps[i], c->bp_done[i], c->bp_period[i]))
      return 0;
  for (size_t i = 0; i < c->npd; i++)
    if (add_pd (w, &c->pds[i], c->pd_done[i]))
      return 0;
  w->nbp_given = c->nbp, w->npd_given = c->npd;
  w->period = c->period;
  return 1;
}

/* The worker's branches appended to C's as if C had followed them after
   its own: numbered after *BRANCH, their branch points and period
   doublings after C's.  Unless they meet a branch point C found meanwhile
   (of their period, other than FROM_BP, where they start): following
   them after C's would have ended them there, and the flags they set and
   the evaluations they spent beyond it would differ, so nothing is merged
   and *REDO says to follow them on C instead (rare: two sides or two
   period-2 branches meeting at a new branch point). */
static int
merge (aj_cont *c, aj_cont *w, long from_bp, unsigned *branch, int *redo)
{
  *redo = 0;
  for (size_t j = w->nbp_given; j < w->nbp; j++)
    {
      long k = known_bp_of (c, &w->bps[j], w->bp_period[j]);
      if (k >= 0 && k != from_bp)
        {
          *redo = 1;
          return AJ_OK;
        }
    }
  for (size_t i = 0; i < w->nbp_given; i++)
    c->bp_done[i] |= w->bp_done[i];
  for (size_t i = 0; i < w->npd_given; i++)
    c->pd_done[i] |= w->pd_done[i];
  if (c->ratio == 0)
    c->ratio = w->ratio;
  c->evals += w->evals;
  size_t base = c->npts, rows = w->npts;
  int status = rows > 0 ? reserve_points (c, base + rows) : AJ_OK;
  if (status)
    return status;
  for (size_t i = 0; i < rows; i++)
    {
      c->pts[base + i] = w->pts[i];
      c->pts[base + i].branch += *branch;
      c->zs[base + i] = w->zs[i], w->zs[i] = NULL;   /* moved */
      c->hs[base + i] = w->hs[i];
    }
  c->npts = base + rows;
  for (size_t b = 0; b < w->nbr; b++)
    {
      if (reserve (&c->br, &c->brcap, c->nbr + 1, sizeof *c->br))
        AJ_FAIL (GSL_ENOMEM);
      aj_cont_branch br = w->br[b];
      br.first += base;
      c->br[c->nbr++] = br;
      ++*branch;
    }
  for (size_t j = w->nbp_given; j < w->nbp && status == AJ_OK; j++)
    status = add_bp (c, &w->bps[j], w->bp_done[j], w->bp_period[j]);
  for (size_t j = w->npd_given; j < w->npd && status == AJ_OK; j++)
    status = add_pd (c, &w->pds[j], w->pd_done[j]);
  return status;
}

/* S (a period-1 orbit, its tangent too) as a series of two drive periods
   into D: harmonic k is the doubled series' 2k, at twice the samples (the
   same instants a period), the odd harmonics 0.  GSL_EINVAL beyond HMAX. */
static int
doubled (const aj_cont *c, const state *s, state *d)
{
  size_t h = s->h, m = 2 * h + 1;
  if (2 * h > c->hmax)
    AJ_FAIL (GSL_EINVAL);
  *d = *s;
  d->h = 2 * h, d->n = 2 * s->n;
  memset (d->z, 0, sizeof d->z);
  memset (d->t, 0, sizeof d->t);
  d->z[0] = s->z[0], d->t[0] = s->t[0];
  for (size_t k = 1; k <= h; k++)
    for (int j = 0; j < 2; j++)
      d->z[4 * k - 1 + j] = s->z[2 * k - 1 + j], d->t[4 * k - 1 + j] = s->t[2 * k - 1 + j];
  d->z[4 * h + 1] = s->z[m], d->t[4 * h + 1] = s->t[m];
  return AJ_OK;
}

/* The size of the odd harmonics of a period-2 series: 0 on an orbit of
   one period. */
static double
odd_part (const state *s)
{
  double r = 0;
  for (size_t k = 1; k <= s->h; k += 2)
    r = fmax (r, hypot (s->z[2 * k - 1], s->z[2 * k]));
  return r;
}

/* B's top harmonics are above the accuracy. */
static int
beyond_accuracy (const aj_cont *c, const state *b)
{
  return top2 (b->z, b->h) > c->acc / 2;
}

/* A step from A of DS into B: corrected, and its tangent if it is within
   the accuracy (else grow computes it at the size it grows to, or, at
   the workspace's size, the branch ends there: a factorisation fewer). */
static int
step (aj_cont *c, const state *a, double ds, state *b)
{
  size_t w = 2 * a->h + 2;
  double zp[ZMAX];
  for (size_t i = 0; i < w; i++)
    zp[i] = a->z[i] + ds * a->t[i];
  b->h = a->h, b->n = a->n;
  int status = correct (c, b, zp, a->t);
  if (!status && !beyond_accuracy (c, b))
    status = tangent (c, b, a->t);
  return status;
}

/* The step from A to B turns by at most MAX_ANGLE. */
static int
turn_ok (const state *a, const state *b)
{
  return acos (fmin (1, dot (a->t, b->t, 2 * a->h + 2))) <= MAX_ANGLE;
}

/* B's top harmonics are above the accuracy, and the workspace has more. */
static int
needs_harmonics (const aj_cont *c, const state *b)
{
  return beyond_accuracy (c, b) && b->h < c->hmax;
}

/* The point ST with more harmonics, if its top ones need them; A (the
   previous point) grown alike; *GREW 1 when they grew, and ST's tangent
   is still to compute. */
static int
grow (aj_cont *c, state *a, state *st, int *grew)
{
  *grew = 0;
  while (needs_harmonics (c, st))
    {
      size_t h = st->h + (st->h / 2 > 2 ? st->h / 2 : 2);
      h = h > c->hmax ? c->hmax : h;
      /* A, on the branch already (the new harmonics are below the
         accuracy), needs only its tangent and BP test at the new size
         (it keeps its measurement); ST is corrected in the plane normal
         to it, as the step was, with its factorisation's chord steps */
      double zp[ZMAX], t[ZMAX];
      resize (a, h);
      a->n = samples (c, h);
      memcpy (t, a->t, (2 * h + 2) * sizeof *t);
      int status = tangent (c, a, t);
      resize (st, h);
      st->n = a->n;
      memcpy (zp, st->z, (2 * h + 2) * sizeof *zp);
      if (!status)
        status = correct (c, st, zp, a->t);
      if (status)
        return status;
      *grew = 1;
    }
  return AJ_OK;
}

/* A sign change of the PD or NS test is a bifurcation only if a
   multiplier is on the unit circle there (at -1, or a complex pair of
   modulus 1): a real multiplier passing through infinity (an orbit near a
   saddle, its monodromy beyond what the Floquet integration resolves)
   changes the sign too. */
static int
genuine (const state *s, int test)
{
  const gsl_complex *mu = s->st.floquet;
  /* The second multiplier is det M / the first: beyond this the first's
     error (the Floquet tolerance times its size) swamps it. */
  if (test == TEST_PD && !(s->st.floquet_max <= EVENT_MULTIPLIER_TOL / FLOQUET_REL_TOL))
    return 0;
  if (test == TEST_PD)
    return fmin (gsl_complex_abs (gsl_complex_add_real (mu[0], 1)),
                 gsl_complex_abs (gsl_complex_add_real (mu[1], 1))) <= EVENT_MULTIPLIER_TOL;
  if (test == TEST_NS)
    return fabs (gsl_complex_abs (mu[0]) - 1) <= EVENT_MULTIPLIER_TOL;
  return 1;
}

struct event
{
  double at;
  int test;
  state s;
};

static int
by_arclength (const void *a, const void *b)
{
  double x = ((const struct event *) a)->at, y = ((const struct event *) b)->at;
  return x < y ? -1 : x > y;
}

/* A step from A into B, DS halved until one converges: B corrected, its
   harmonics grown, measured; *END, when not -1, the reason the branch
   ends instead (no step converges, or too many harmonics). */
static int
advance (aj_cont *c, state *a, state *b, double *ds, int *grew, int *end)
{
  *end = -1;
  int grown = 0;                /* in any attempt: A has the new size */
  for (;;)
    {
      int status = step (c, a, *ds, b);
      if (!status)
        status = grow (c, a, b, grew);
      grown |= *grew;
      if (!status && beyond_accuracy (c, b))
        {
          /* at the workspace's size: no tangent, no turn to check */
          *end = AJ_BRANCH_HARMONICS;
          *grew = grown;
          return AJ_OK;
        }
      if (!status && *grew)
        status = tangent (c, b, a->t);
      if (!status && !turn_ok (a, b))
        status = AJ_ENOBALANCE;   /* too sharp a turn */
      /* a smaller step, from A as it is (grown or not) */
      if (status == AJ_ENOBALANCE || status == GSL_EDOM)
        {
          if ((*ds /= 2) < c->o.ds_min)
            {
              *end = AJ_BRANCH_STALLS;
              *grew = grown;
              return AJ_OK;
            }
          continue;
        }
      *grew = grown;
      if (status)
        return status;
      c->coarse = !(a->st.floquet_max <= COARSE_MULTIPLIER);
      status = measure (c, b);
      c->coarse = 0;
      return status;
    }
}

/* The events between A and B (DS apart), located, in order: *NEV in EV. */
static int
events_between (aj_cont *c, const state *a, const state *b, double ds, struct event ev[],
                size_t *nev)
{
  *nev = 0;
  for (int k = 0; k < NTESTS; k++)
    {
      int change = k == TEST_BP ? a->bp_sign != b->bp_sign
                                : (a->test[k] < 0) != (b->test[k] < 0)
                                  && !isnan (a->test[k]) && !isnan (b->test[k]);
      /* a PD or NS only where the multipliers are resolved at an end */
      if (!change || (k >= TEST_PD && !(fmin (a->st.floquet_max, b->st.floquet_max)
                                        <= EVENT_MULTIPLIER_TOL / FLOQUET_REL_TOL)))
        continue;
      ev[*nev].test = k;
      int status = locate (c, a, b, ds, k, 0, &ev[*nev].s, &ev[*nev].at);
      if (status)
        return status;
      if (genuine (&ev[*nev].s, k))
        ++*nev;
    }
  qsort (ev, *nev, sizeof *ev, by_arclength);
  return AJ_OK;
}

/* The point where the branch from A to B (the same size; u crosses BOUND
   between them) meets u = BOUND: Newton at u = BOUND from the
   interpolation between them by u, its tangent and orbit; *Q its
   fraction of the step.  The range's end needs no bracket: u is the
   unknown that Newton fixes (bracketing it to LOCATE_TOL, as the events,
   took 33 factorisations at up to 128 harmonics, measured). */
static int
at_bound (aj_cont *c, const state *a, const state *b, double bound, state *e, double *q)
{
  size_t w = 2 * a->h + 2;
  double ua = a->z[w - 1], ub = b->z[w - 1];
  if (b->h != a->h || !(ua != ub))
    AJ_FAIL (AJ_ENOBALANCE);
  *q = fmin (1, fmax (0, (bound - ua) / (ub - ua)));
  int status = newton_at_bound (c, a, b, *q, bound, a->t, e);
  if (!status)
    status = measure (c, e);
  return status;
}

/* B at the range's end when the step from A (DS) crossed it: *AT its
   arclength (INFINITY when it did not). */
static int
range_end (aj_cont *c, const state *a, state *b, double ds, double *at)
{
  double u = b->z[2 * b->h + 1], bound = u > 1 ? 1 : u < 0 ? 0 : NAN;
  *at = INFINITY;
  if (isnan (bound))
    return AJ_OK;
  state *e = malloc (sizeof *e);
  if (e == NULL)
    AJ_FAIL (GSL_ENOMEM);
  double q = NAN;
  int status = at_bound (c, a, b, bound, e, &q);
  if (status == AJ_OK)
    *at = q * ds;
  else
    status = locate (c, a, b, ds, -1, bound, e, at);
  if (status == AJ_OK)
    *b = *e;
  free (e);
  return status;
}

/* The events before END_AT as BRANCH's rows (BR counts them); a BP found
   before, other than FROM_BP, ends the branch: *JOINED. */
static int
store_events (aj_cont *c, const struct event ev[], size_t nev, double end_at, unsigned branch,
              aj_cont_branch *br, long from_bp, int *joined)
{
  *joined = 0;
  for (size_t i = 0; i < nev && ev[i].at <= end_at && !leaves (c, &ev[i].s); i++)
    {
      int status = store (c, &ev[i].s, branch, test_event[ev[i].test]);
      if (status)
        return status;
      br->events++;
      if (ev[i].test == TEST_PD && c->period == 1 && (status = add_pd (c, &ev[i].s, 0)))
        return status;
      if (ev[i].test != TEST_BP)
        continue;
      if (c->period == 2 && odd_part (&ev[i].s) <= 1e-5)
        {
          /* back on a period-1 orbit: at a period doubling of it (if it is
             one found, the branch from it is this one) */
          *joined = 1;
          for (size_t j = 0; j < c->npd; j++)
            {
              state d;
              if (doubled (c, &c->pds[j], &d) == AJ_OK
                  && same_point (d.z, d.h, ev[i].s.z, ev[i].s.h, 1e-5))
                c->pd_done[j] = 1;
            }
          return AJ_OK;
        }
      long k = known_bp (c, &ev[i].s);
      if (k >= 0 && k != from_bp)
        {
          *joined = 1;
          c->bp_done[k] = 1;
          return AJ_OK;
        }
      if (k < 0 && (status = add_bp (c, &ev[i].s, 0, c->period)))
        return status;
    }
  return AJ_OK;
}

/* Follow the branch from START (its tangent the direction) as branch
   number BRANCH, storing START and every point after it. */
static int
follow (aj_cont *c, state *start, unsigned branch, aj_branch_start from, long from_bp)
{
  if (reserve (&c->br, &c->brcap, c->nbr + 1, sizeof *c->br))
    AJ_FAIL (GSL_ENOMEM);
  aj_cont_branch *br = &c->br[c->nbr++];
  *br = (aj_cont_branch) { .start = from, .first = c->npts, .end = AJ_BRANCH_POINTS,
                           .value = value_of (c, start->z[2 * start->h + 1]),
                           .period = c->period };
  state *a = malloc (sizeof *a), *b = malloc (sizeof *b);
  struct event *ev = malloc (NTESTS * sizeof *ev);
  int status = a && b && ev ? AJ_OK : aj__fail (GSL_ENOMEM);
  if (status)
    goto done;
  *a = *start;
  if ((status = store (c, a, branch, AJ_EVENT_NONE)))
    goto done;
  double ds = c->o.ds;
  for (size_t count = 1; count < c->o.max_points; count++)
    {
      int grew, end, joined;
      size_t nev;
      double end_at;
      if ((status = advance (c, a, b, &ds, &grew, &end)) || end >= 0)
        {
          if (end >= 0)
            br->end = (aj_branch_end) end;
          break;
        }
      status = events_between (c, a, b, ds, ev, &nev);
      if (status && status != GSL_ENOMEM)
        {
          /* an event that could not be located: a smaller step */
          status = AJ_OK;
          count--;
          if ((ds /= 2) < c->o.ds_min)
            {
              br->end = AJ_BRANCH_STALLS;
              break;
            }
          continue;
        }
      if (status || (status = range_end (c, a, b, ds, &end_at))
          || (status = store_events (c, ev, nev, end_at, branch, br, from_bp, &joined)))
        break;
      if (joined || leaves (c, b))
        {
          br->end = joined ? AJ_BRANCH_JOINS : AJ_BRANCH_LEAVES;
          break;
        }
      if ((status = store (c, b, branch, AJ_EVENT_NONE)))
        break;
      if (isfinite (end_at) || (count >= 10 && same_point (b->z, b->h, start->z, start->h, ds)))
        {
          br->end = isfinite (end_at) ? AJ_BRANCH_RANGE : AJ_BRANCH_CLOSED;
          break;
        }
      /* Step control: grow while the harmonics hold. */
      ds = fmin (ds * (grew ? 1 : 1.4), c->o.ds_max);
      state *t = a;
      a = b, b = t;
    }
done:
  br->count = c->npts - br->first;
  br->value_end = c->npts > 0 ? c->pts[c->npts - 1].value : NAN;
  free (a);
  free (b);
  free (ev);
  return status;
}

/* ---------------------------------------------------------- the starts */

/* Newton at fixed u from S->z (its harmonics grown as needed), and its
   tangent oriented along +u; not measured. */
static int
natural (aj_cont *c, state *s)
{
  double e[ZMAX];
  c->keep_w = 0;                /* no other orbit's factorisation: the same on any thread */
  for (;;)
    {
      size_t w = 2 * s->h + 2;
      memset (e, 0, sizeof e);
      e[w - 1] = 1;
      double zp[ZMAX];
      memcpy (zp, s->z, w * sizeof *zp);
      int status = correct_n (c, s, zp, e, 40);
      if (!status)
        status = tangent (c, s, e);
      if (status)
        return status;
      if (!beyond_accuracy (c, s))
        return AJ_OK;
      if (s->h >= c->hmax)
        AJ_FAIL (AJ_ENOBALANCE);   /* not within the accuracy */
      size_t h = s->h + (s->h / 2 > 2 ? s->h / 2 : 2);
      resize (s, h > c->hmax ? c->hmax : h);
      s->n = samples (c, s->h);
    }
}

/* Is S on a branch already found?  Newton at S's u from the nearer end of
   every stored segment that brackets it. */
static int
on_branch (aj_cont *c, const state *s)
{
  size_t w = 2 * s->h + 2;
  double u = s->z[w - 1];
  state *t = malloc (sizeof *t);
  if (t == NULL)
    return 0;
  int found = 0;
  for (size_t i = 0; i + 1 < c->npts && !found; i++)
    {
      if (c->pts[i].branch != c->pts[i + 1].branch)
        continue;
      double ua = c->zs[i][2 * c->hs[i] + 1], ub = c->zs[i + 1][2 * c->hs[i + 1] + 1];
      if (!(fmin (ua, ub) <= u && u <= fmax (ua, ub)))
        continue;
      size_t j = fabs (ua - u) <= fabs (ub - u) ? i : i + 1;
      t->h = c->hs[j];
      memcpy (t->z, c->zs[j], (2 * t->h + 2) * sizeof *t->z);
      resize (t, t->h > s->h ? t->h : s->h);
      t->n = samples (c, t->h);
      t->z[2 * t->h + 1] = u;
      if (natural (c, t) == AJ_OK)
        found = same_point (t->z, t->h, s->z, s->h, fmax (100 * c->acc, 1e-6));
    }
  free (t);
  return found;
}

/* A start's tangent (natural's, along +u) turned to point along +u
   (DIR 1) or -u (-1). */
static void
start_direction (state *s, int dir)
{
  size_t w = 2 * s->h + 2;
  if (dir * s->t[w - 1] < 0)
    {
      for (size_t i = 0; i < w; i++)
        s->t[i] = -s->t[i];
      s->bp_sign = -s->bp_sign;   /* det [R_x R_u; t'] is linear in t */
    }
  s->test[TEST_LP] = s->t[w - 1];
}

/* The orbit at an end of the range by harmonic balance from the linear
   solution. */
static int
solve_end (aj_cont *c, double u, state *s)
{
  aj__hb_set_periods (c->hb, 1);   /* (a worker's last job may have been period 2) */
  int status = set_u (c, u);
  if (status)
    return status;
  aj_hb_options ho;
  aj_hb_options_default (&ho);
  ho.accuracy = c->acc;
  ho.hmax = c->hmax;
  aj_hb_info info;
  status = aj_hb_solve (c->hb, &c->p, &ho, &info);
  c->evals += info.evals;
  if (status)
    return status;
  size_t h, n;
  const double *x = aj__hb_series (c->hb, &h, &n);
  s->h = h, s->n = n;
  if (c->ratio == 0)
    c->ratio = n / h;
  memcpy (s->z, x, (2 * h + 1) * sizeof *x);
  s->z[2 * h + 1] = u;
  status = natural (c, s);
  return status ? status : measure (c, s);
}

/* The branch leaving branch point K (BP) along SGN DIR, if there is one:
   corrected a little way out, followed as branch ++*BRANCH. */
static int
side (aj_cont *c, size_t k, const state *bp, const double dir[], int sgn, unsigned *branch)
{
  size_t w = 2 * bp->h + 2;
  double eps = fmax (c->o.ds, 10 * c->o.ds_min), zp[ZMAX], nrm[ZMAX];
  for (size_t i = 0; i < w; i++)
    zp[i] = bp->z[i] + sgn * eps * dir[i], nrm[i] = sgn * dir[i];
  state *s = malloc (sizeof *s);
  if (s == NULL)
    AJ_FAIL (GSL_ENOMEM);
  s->h = bp->h, s->n = bp->n;
  c->keep_w = 0;
  int status = AJ_OK;
  if (!(correct (c, s, zp, nrm) || tangent (c, s, nrm) || measure (c, s) || leaves (c, s))
      && c->nbr < c->o.max_branches)
    /* (the BP itself, where [R_x R_u; t'] is singular, is the first
       branch's row) */
    status = follow (c, s, ++*branch, AJ_BRANCH_FROM_BP, (long) k);
  free (s);
  return status;
}

/* The period-2 branch leaving the period doubling's orbit PD (a series
   of two periods) along DIR, as branch ++*BRANCH, the PD's orbit its
   first row (measured over two periods), if there is one. */
static int
pd_branch (aj_cont *c, const state *pd, const double dir[], unsigned *branch)
{
  size_t w = 2 * pd->h + 2;
  double eps = fmax (c->o.ds, 10 * c->o.ds_min), zp[ZMAX];
  for (size_t i = 0; i < w; i++)
    zp[i] = pd->z[i] + eps * dir[i];
  state *s = malloc (sizeof *s), *o = malloc (sizeof *o);
  int status = s && o ? AJ_OK : aj__fail (GSL_ENOMEM);
  c->keep_w = 0;
  if (status == AJ_OK)
    {
      s->h = pd->h, s->n = pd->n;
      if (correct (c, s, zp, dir) || tangent (c, s, dir) || measure (c, s) || leaves (c, s)
          || c->nbr >= c->o.max_branches)
        goto done;              /* no branch this way */
      *o = *pd;
      if ((status = measure (c, o)) || (status = store (c, o, *branch + 1, AJ_EVENT_NONE)))
        goto done;
      size_t nbr = c->nbr;
      status = follow (c, s, ++*branch, AJ_BRANCH_FROM_PD, -1);
      if (c->nbr > nbr)
        {
          /* the branch begins at the PD's orbit, stored just before it */
          aj_cont_branch *br = &c->br[c->nbr - 1];
          br->first--, br->count++;
          br->value = c->pts[br->first].value;
        }
    }
done:
  free (s);
  free (o);
  return status;
}

/* Both branches leaving the branch point BP along the null vector of
   [R_x R_u] orthogonal to its tangent; with PD (BP a period doubling's
   orbit as a series of two periods, c->period 2) the one branch of
   period-2 orbits, the PD's orbit its first point (the other way along
   the null vector, in the odd harmonics, is the same orbit shifted by a
   period). */
static int
switch_from (aj_cont *c, size_t k, const state *bp, int pd, unsigned *branch)
{
  size_t m = 2 * bp->h + 1, w = m + 1;
  int status = augmented (c, bp->h, bp->n, bp->z, bp->t);
  if (status)
    return status;
  memset (c->a + m * w, 0, w * sizeof *c->a);   /* [A; 0]: square */
  gsl_matrix_view a = gsl_matrix_view_array (c->a, w, w);
  gsl_matrix_view v = gsl_matrix_submatrix (c->svd_v, 0, 0, w, w);
  gsl_vector_view sv = gsl_vector_subvector (c->svd_s, 0, w);
  gsl_vector_view wv = gsl_vector_subvector (c->svd_w, 0, w);
  if (gsl_linalg_SV_decomp (&a.matrix, &v.matrix, &sv.vector, &wv.vector))
    AJ_FAIL (AJ_ENOBALANCE);
  /* The two smallest singular values' vectors span the null space. */
  double p1[ZMAX], p2[ZMAX], dir[ZMAX];
  for (size_t i = 0; i < w; i++)
    p1[i] = gsl_matrix_get (&v.matrix, i, w - 2), p2[i] = gsl_matrix_get (&v.matrix, i, w - 1);
  double d1 = dot (p1, bp->t, w), d2 = dot (p2, bp->t, w);
  for (size_t i = 0; i < w; i++)
    dir[i] = d2 * p1[i] - d1 * p2[i];
  double len = sqrt (dot (dir, dir, w));
  if (!(len > 0))
    AJ_FAIL (AJ_ENOBALANCE);
  for (size_t i = 0; i < w; i++)
    dir[i] /= len;
  if (pd)
    return pd_branch (c, bp, dir, branch);
  aj_cont *wk = parallel (c, 2) ? c->worker : NULL;
  if (wk == NULL)
    {
      for (int sgn = 1; sgn >= -1 && status == AJ_OK; sgn -= 2)
        status = side (c, k, bp, dir, sgn, branch);
      return status;
    }
  /* The second side on the worker, at once: merged as if it had followed
     the first */
  int s1 = AJ_OK, s2 = AJ_OK;
  unsigned b2 = 0;
#pragma omp parallel sections num_threads (2)
  {
#pragma omp section
    s1 = side (c, k, bp, dir, 1, branch);
#pragma omp section
    s2 = side (wk, k, bp, dir, -1, &b2);
  }
  status = s1 ? s1 : s2;
  int redo = 0;
  if (status == AJ_OK)
    status = merge (c, wk, (long) k, branch, &redo);
  return status == AJ_OK && redo ? side (c, k, bp, dir, -1, branch) : status;
}

/* Both branches leaving branch point K along the null vector of
   [R_x R_u] orthogonal to its tangent. */
static int
switch_at (aj_cont *c, size_t k, unsigned *branch)
{
  /* a copy: following may find branch points (and move c->bps) */
  state *bp = malloc (sizeof *bp);
  if (bp == NULL)
    AJ_FAIL (GSL_ENOMEM);
  *bp = c->bps[k];
  c->period = c->bp_period[k];
  int status = switch_from (c, k, bp, 0, branch);
  free (bp);
  return status;
}

/* The period-2 branch from period doubling K. */
static int
switch_pd (aj_cont *c, size_t k, unsigned *branch)
{
  state *pd = malloc (sizeof *pd);
  if (pd == NULL)
    AJ_FAIL (GSL_ENOMEM);
  int status = AJ_OK;
  c->period = 2;
  if (doubled (c, &c->pds[k], pd) == AJ_OK)
    status = switch_from (c, k, pd, 1, branch);
  free (pd);
  /* no null vector to leave along, or a size beyond the workspace: no
     period-2 branch here, the run goes on */
  return status == AJ_ENOBALANCE || status == GSL_EINVAL ? AJ_OK : status;
}

/* The period-2 branches of period doubling J and of the next one not
   followed (if any), the second only if the first's did not end on its
   orbit; with a second thread the second at the same time, on the
   worker, merged as if followed after the first (or dropped). */
static int
switch_pds (aj_cont *c, size_t j, unsigned *branch)
{
  size_t j2 = j + 1;
  while (j2 < c->npd && c->pd_done[j2])
    j2++;
  c->pd_done[j] = 1;
  aj_cont *wk = j2 < c->npd && parallel (c, 2) ? c->worker : NULL;
  if (wk == NULL)
    {
      int status = switch_pd (c, j, branch);
      if (status || j2 >= c->npd || c->pd_done[j2])
        return status;
      c->pd_done[j2] = 1;
      return switch_pd (c, j2, branch);
    }
  wk->pd_done[j] = wk->pd_done[j2] = 1;
  int s1 = AJ_OK, s2 = AJ_OK;
  unsigned b2 = 0;
#pragma omp parallel sections num_threads (2)
  {
#pragma omp section
    s1 = switch_pd (c, j, branch);
#pragma omp section
    s2 = switch_pd (wk, j2, &b2);
  }
  int status = s1 ? s1 : s2;
  if (status || c->pd_done[j2])
    return status;              /* the first branch ended on the second's orbit */
  c->pd_done[j2] = 1;
  int redo = 0;
  status = merge (c, wk, -1, branch, &redo);
  return status == AJ_OK && redo ? switch_pd (c, j2, branch) : status;
}

/* Follow from a start S in direction DIR (both ways when DIR is 0: the
   branch's first half, -u, reversed, then the second). */
static int
follow_start (aj_cont *c, state *s, int dir, aj_branch_start from, unsigned *branch)
{
  if (c->nbr >= c->o.max_branches)
    return AJ_OK;
  c->keep_w = 0;                /* (on_branch may have factorised another orbit since) */
  start_direction (s, dir ? dir : -1);
  size_t first = c->npts;
  int status = follow (c, s, ++*branch, from, -1);
  if (status || dir)
    return status;
  /* reverse the first half in place; then go on from the seed along +u */
  size_t last = c->npts - 1;
  for (size_t i = first, j = last; i < j; i++, j--)
    {
      aj_cont_point tp = c->pts[i];
      c->pts[i] = c->pts[j], c->pts[j] = tp;
      double *tz = c->zs[i];
      c->zs[i] = c->zs[j], c->zs[j] = tz;
      size_t th = c->hs[i];
      c->hs[i] = c->hs[j], c->hs[j] = th;
    }
  aj_cont_branch back = c->br[--c->nbr];
  /* the seed (now last) is the second half's first point: drop one copy */
  free (c->zs[--c->npts]);
  state *t = malloc (sizeof *t);
  if (t == NULL)
    AJ_FAIL (GSL_ENOMEM);
  *t = *s;
  start_direction (t, 1);
  status = follow (c, t, *branch, from, -1);
  free (t);
  aj_cont_branch *br = &c->br[c->nbr - 1];
  br->first = back.first;
  br->count = c->npts - back.first;
  br->events += back.events;
  br->value = c->pts[back.first].value;
  br->start_end = back.end;
  return status;
}

/* The branches from both ends of the range: the high end's only if it
   is not on the low end's.  With a second thread the high end's is
   followed at the same time, on the worker, and dropped afterwards if it
   starts on the low end's branch. */
static int
follow_ends (aj_cont *c, state *s, unsigned *branch)
{
  int status = AJ_OK, low = solve_end (c, 0, s) == AJ_OK && !leaves (c, s);
  aj_cont *wk = parallel (c, 2) ? c->worker : NULL;
  if (wk == NULL)
    {
      if (low)
        status = follow_start (c, s, 1, AJ_BRANCH_FROM_MIN, branch);
      if (status || solve_end (c, 1, s) != AJ_OK || leaves (c, s) || on_branch (c, s))
        return status;
      return follow_start (c, s, -1, AJ_BRANCH_FROM_MAX, branch);
    }
  state *hi = malloc (sizeof *hi);
  if (hi == NULL)
    AJ_FAIL (GSL_ENOMEM);
  int s1 = AJ_OK, s2 = AJ_OK, high = 0;
  unsigned b2 = 0;
  unsigned long end_evals = 0;
#pragma omp parallel sections num_threads (2)
  {
#pragma omp section
    if (low)
      s1 = follow_start (c, s, 1, AJ_BRANCH_FROM_MIN, branch);
#pragma omp section
    {
      high = solve_end (wk, 1, hi) == AJ_OK && !leaves (wk, hi);
      end_evals = wk->evals;
      if (high)
        s2 = follow_start (wk, hi, -1, AJ_BRANCH_FROM_MAX, &b2);
    }
  }
  status = s1 ? s1 : s2;
  if (c->ratio == 0)
    c->ratio = wk->ratio;       /* set by the high end's solve, as one after the other */
  int redo = 1;                 /* (not merged) */
  if (status == AJ_OK && high && !on_branch (c, hi))
    status = merge (c, wk, -1, branch, &redo);
  else
    high = 0;
  if (redo)
    c->evals += end_evals;      /* the high end was solved, as one after the other */
  if (status == AJ_OK && high && redo)
    status = follow_start (c, hi, -1, AJ_BRANCH_FROM_MAX, branch);
  free (hi);
  return status;
}

/* The branches from the seeds no branch found so far passes through
   (each followed both ways). */
static int
follow_seeds (aj_cont *c, state *s, unsigned *branch)
{
  int status = AJ_OK;
  for (size_t i = 0; i < c->nseeds && status == AJ_OK; i++)
    {
      const seed *sd = &c->seeds[i];
      double u = u_of (c, sd->value);
      if (!(u >= 0 && u <= 1))
        continue;
      if (c->ratio == 0)
        c->ratio = 8;
      s->h = sd->nharm;
      s->n = samples (c, s->h);
      memcpy (s->z, sd->x, (2 * s->h + 1) * sizeof *s->z);
      s->z[2 * s->h + 1] = u;
      /* (on a branch found: no multipliers to compute) */
      if (natural (c, s) != AJ_OK || on_branch (c, s) || measure (c, s) != AJ_OK || leaves (c, s))
        continue;
      status = follow_start (c, s, 0, AJ_BRANCH_FROM_SEED, branch);
    }
  return status;
}

/* Branch switching, until no branch point is left unfollowed; then
   the period-2 branches at the period doublings of period-1 branches,
   two at a time (and the branch points found on those). */
static int
switch_all (aj_cont *c, unsigned *branch)
{
  int status = AJ_OK;
  while (status == AJ_OK)
    {
      size_t k = 0, j = 0;
      while (k < c->nbp && c->bp_done[k])
        k++;
      while (j < c->npd && c->pd_done[j])
        j++;
      if (k < c->nbp)
        c->bp_done[k] = 1, status = switch_at (c, k, branch);
      else if (j < c->npd)
        status = switch_pds (c, j, branch);
      else
        break;
    }
  return status;
}

int
aj_cont_run (aj_cont *c, const aj_params *p, const aj_cont_options *o,
             const aj_steady_options *so)
{
  aj_params probe = *p;
  if (o->param == NULL || aj_params_set (&probe, o->param, o->min) == GSL_EINVAL || !(o->min < o->max) || !isfinite (o->min)
      || !isfinite (o->max) || !(o->accuracy > 0) || !(o->ds_min > 0 && o->ds_min <= o->ds
                                                      && o->ds <= o->ds_max)
      || o->max_points < 2 || !(o->spin_limit > 0) || so->nharm < 1
      || so->nharm > AJ_MAX_HARMONICS)
    AJ_FAIL (GSL_EINVAL);
  int status = aj_params_check (p, NULL);
  if (status)
    return status;
  clear_points (c);
  c->p = *p;
  c->o = *o;
  c->so = *so;
  c->acc = o->accuracy;
  c->ratio = 0;
  c->evals = 0;
  c->keep_w = 0;
  c->period = 1;                /* (solve_end puts the workspace on one period) */
  c->log_scale = o->min > 0 && o->max / o->min >= 10;
  c->by_freq = strcmp (o->param, "freq") == 0;
  c->lo_theta = p->theta_rest - o->spin_limit;
  c->hi_theta = p->theta_rest + o->spin_limit;
  unsigned branch = 0;
  state *s = malloc (sizeof *s);
  if (s == NULL)
    AJ_FAIL (GSL_ENOMEM);
  /* Both ends, then every seed no branch passes through. */
  status = follow_ends (c, s, &branch);
  if (status == AJ_OK)
    status = follow_seeds (c, s, &branch);
  if (status == AJ_OK && o->branch_switch)
    status = switch_all (c, &branch);
  free (s);
  c->nseeds = 0;
  return status;
}
