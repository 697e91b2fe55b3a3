/* t-cont: continuation of periodic orbits against independent
   derivations, on the default joint at a = 1 over f in [1, 40].
   - Every stable point against shooting (time integration at rtol 1e-12,
     its own monodromy) started from the point's orbit: p2p and bias, and
     the Floquet multipliers.
   - The saddle orbits after the fold (|mu| 1e4 to 1e6): the larger
     multiplier against shooting's, the smaller against Liouville's
     determinant along the orbit over the larger.
   - The located events against shooting's multipliers near them: at a
     fold or a branch point a multiplier reaches +1 as sqrt of the distance
     in f (the normal forms of the saddle-node and the pitchfork), so its
     (1 - mu)^2, linear in f, extrapolated to 0 from two frequencies gives
     the event; at period doubling a multiplier passes -1 linearly.
   - The symmetry: the joint (mu_m 1, op 0) is odd about theta_rest under
     a half-period shift, so the branch pair from the BP is a mirror pair.
   - The period-2 branch from each period doubling: its first point is the
     PD's orbit (same f, p2p, bias; its multipliers over two periods the
     squares of the PD's), its stable points the orbits of period 2/f that
     shooting over two drive periods (Newton on the two-period map, here)
     finds from them, its own period doubling where that map's multiplier
     passes -1.
   - A smaller step finds the same events; the small-amplitude limit is the
     linear prediction, with no event; the error codes. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"
#include "multipliers.h"

#define DEG (180 / M_PI)

static aj_params p;
static aj_point *shooter;
static aj_sim_options sim;

/* An orbit of two drive periods by shooting, from Y0 (the state at t =
   0): Newton on y -> phi (2 / f, y), phi the integration at sim's rtol
   (1e-12), its Jacobian by central differences (step 1e-6 of the state's
   scale: error of order 1e-12, far below the multipliers' tolerance
   below).  Then p2p over the two periods from 4096 samples, each
   extremum refined by the parabola through it and its neighbours (error
   of order dt^3 theta''': below 1e-9 rad at f = 13.7), the mean (the
   trapezoid rule: spectrally accurate on a periodic orbit) and the
   Jacobian's eigenvalues, the multipliers. */
typedef struct
{
  double p2p, bias, y0[2];
  gsl_complex mu[2];
} orbit2;

static int
two_period_map (aj_sim *s, double f, const double y[2], double out[2])
{
  int status = aj_sim_reset (s, 0, y);
  if (!status)
    status = aj_sim_run (s, 2 / f, NULL, NULL);
  aj_sim_state (s, out);
  return status;
}

/* The two-period map's Jacobian at Y (the period-2 monodromy) by central
   differences of relative step H (theta; omega scaled by w). */
static int
map_jacobian (aj_sim *s, double f, const double y[2], double h, double jac[4])
{
  double scale[2] = { 1, 2 * M_PI * f };
  int status = AJ_OK;
  for (int j = 0; j < 2 && !status; j++)
    {
      double yp[2] = { y[0], y[1] }, ym[2] = { y[0], y[1] }, fp[2], fm[2], d = h * scale[j];
      yp[j] += d, ym[j] -= d;
      status = two_period_map (s, f, yp, fp) || two_period_map (s, f, ym, fm);
      for (int i = 0; i < 2; i++)
        jac[2 * i + j] = (fp[i] - fm[i]) / (2 * d);
    }
  return status;
}

static int
shoot2 (double f, const double y0[2], orbit2 *o)
{
  aj_params q = p;
  q.freq = f;
  aj_sim *s = aj_sim_alloc (&q, &sim);
  if (s == NULL)
    return GSL_ENOMEM;
  double y[2] = { y0[0], y0[1] }, scale[2] = { 1, 2 * M_PI * f }, jac[4], fy[2];
  int status = AJ_OK, it;
  for (it = 0; it < 20 && !status; it++)
    {
      if ((status = two_period_map (s, f, y, fy)) || (status = map_jacobian (s, f, y, 1e-6, jac)))
        break;
      /* (J - I) dy = phi (y) - y */
      double a = jac[0] - 1, b = jac[1], c = jac[2], d = jac[3] - 1, det = a * d - b * c;
      double r0 = fy[0] - y[0], r1 = fy[1] - y[1];
      double d0 = (d * r0 - b * r1) / det, d1 = (a * r1 - c * r0) / det;
      y[0] -= d0, y[1] -= d1;
      if (fabs (d0) < 1e-11 && fabs (d1) < 1e-11 * scale[1])
        break;
    }
  if (!status && it == 20)
    status = AJ_ENOCONVERGE;
  /* The monodromy at the orbit found, Richardson-extrapolated from steps
     of 3e-5 and 6e-5.  A central difference's error is its step squared
     times the map's third derivative (1.8e-6 of the multipliers at 1e-6,
     1.8e-2 at 1e-4), which the extrapolation removes to fourth order.
     The integration's error (rtol 1e-12) is not smooth in the start (the
     step sequence changes with it), so it enters as noise of about rtol
     over the step: at steps of 1e-6 the PD's location below moved by 6e-8
     between starts 1e-9 apart (measured), at 3e-5 by 1.2e-9.  Beyond,
     the truncation takes over: 1e-4 left 6.6e-8 in the multipliers
     (against continuation's), 3e-4 5.5e-6, 3e-5 2.7e-8. */
  double j1[4], j2[4];
  if (!status && !(status = map_jacobian (s, f, y, 3e-5, j1))
      && !(status = map_jacobian (s, f, y, 6e-5, j2)))
    for (int i = 0; i < 4; i++)
      jac[i] = (4 * j1[i] - j2[i]) / 3;
  enum { N = 4096 };
  static double t[N], ys[2 * N];
  for (int i = 0; i < N; i++)
    t[i] = 2 / f * i / N;
  if (!status && !(status = aj_sim_reset (s, 0, y)))
    status = aj_sim_sample (s, 2 / f, t, N, ys);
  aj_sim_free (s);
  if (status)
    return status;
  int hi = 0, lo = 0;
  double mean = 0;
  for (int i = 0; i < N; i++)
    {
      mean += ys[2 * i] / N;
      hi = ys[2 * i] > ys[2 * hi] ? i : hi;
      lo = ys[2 * i] < ys[2 * lo] ? i : lo;
    }
  double ext[2];
  for (int k = 0; k < 2; k++)
    {
      int i = k ? lo : hi;
      double a = ys[2 * ((i + N - 1) % N)], b = ys[2 * i], c = ys[2 * ((i + 1) % N)];
      ext[k] = b + (c - a) * (c - a) / (8 * (2 * b - a - c));
    }
  o->p2p = ext[0] - ext[1];
  o->bias = mean - p.theta_rest;
  o->y0[0] = y[0], o->y0[1] = y[1];
  double tr = jac[0] + jac[3], det = jac[0] * jac[3] - jac[1] * jac[2], disc = tr * tr / 4 - det;
  for (int k = 0; k < 2; k++)
    o->mu[k] = disc >= 0 ? gsl_complex_rect (tr / 2 + (k ? -1 : 1) * sqrt (disc), 0)
                         : gsl_complex_rect (tr / 2, (k ? -1 : 1) * sqrt (-disc));
  return AJ_OK;
}

/* The real multiplier of MU[2] nearest TARGET. */
static double
nearest_of (const gsl_complex mu[2], double target)
{
  double best = NAN;
  for (int i = 0; i < 2; i++)
    {
      double re = GSL_REAL (mu[i]);
      if (fabs (GSL_IMAG (mu[i])) < 1e-12 && (isnan (best) || fabs (re - target) < fabs (best - target)))
        best = re;
    }
  return best;
}

/* Shooting from Y0 (NULL: the linear orbit) at F; unstable orbits too. */
static int
shoot (double f, const double y0[2], aj_steady *out)
{
  aj_point_result r;
  int status = aj_point_eval (shooter, f, y0, AJ_POINT_STEADY, &r);
  *out = r.steady;
  return status == AJ_EUNSTABLE ? AJ_OK : status;
}

/* The monodromy's determinant of the orbit through Y0 at time T0 (f F) by
   Liouville's formula, exp of the Jacobian's trace (d omega' / d omega)
   over a period: the trapezoid rule on 8192 samples of the orbit
   integrated at rtol 1e-12 (the trace is continuous, kinked where an
   activation clips: error of order (1/8192)^2, 1e-8).  Independent of
   any monodromy, whose determinant near a saddle is a difference of
   products far larger than itself. */
static double
liouville_det (double f, double t0, const double y0[2])
{
  enum { N = 8192 };
  aj_params q = p;
  q.freq = f;
  aj_sim *s = aj_sim_alloc (&q, &sim);
  double *t = malloc ((N + 1) * sizeof *t), *y = malloc ((N + 1) * 2 * sizeof *y);
  double sum = NAN;
  if (s && t && y && aj_sim_reset (s, t0, y0) == AJ_OK)
    {
      for (int i = 0; i <= N; i++)
        t[i] = t0 + (double) i / (N * f);
      if (aj_sim_sample (s, t[N], t, N + 1, y) == AJ_OK)
        {
          sum = 0;
          for (int i = 0; i <= N; i++)
            {
              double dfdy[4], dfdt[2];
              aj_model_jacobian (t[i], &y[2 * i], dfdy, dfdt, &q);
              sum += (i == 0 || i == N ? 0.5 : 1) * dfdy[3];
            }
          sum /= N * f;
        }
    }
  free (t);
  free (y);
  aj_sim_free (s);
  return exp (sum);
}

/* The real multiplier nearest TARGET (+1 or -1). */
static double
nearest (const aj_steady *st, double target)
{
  return nearest_of (st->floquet, target);
}

/* The stable points (not events) of the branches of PERIOD among points
   FIRST .. LAST - 1, every STEP-th, against shooting (over PERIOD drive
   periods) from their orbits: the largest gaps in p2p, bias and the
   multipliers into W; the points compared. */
static size_t
against_shooting (const aj_cont *c, unsigned period, size_t first, size_t last, size_t step,
                  double w[3])
{
  size_t n = 0;
  w[0] = w[1] = w[2] = 0;
  for (size_t i = first; i < last; i += step)
    {
      const aj_cont_point *q = aj_cont_get (c, i);
      if (!q->stable || q->event != AJ_EVENT_NONE
          || aj_cont_branch_get (c, q->branch - 1)->period != period)
        continue;
      orbit2 o;
      aj_steady st;
      int status = period == 2 ? shoot2 (q->value, q->steady.y0, &o)
                               : shoot (q->value, q->steady.y0, &st);
      if (status)
        {
          w[0] = INFINITY;
          continue;
        }
      if (period != 2)
        o = (orbit2) { .p2p = st.p2p, .bias = st.bias, .mu = { st.floquet[0], st.floquet[1] } };
      w[0] = fmax (w[0], fabs (o.p2p - q->steady.p2p));
      w[1] = fmax (w[1], fabs (o.bias - q->steady.bias));
      w[2] = fmax (w[2], multiplier_gap (o.mu, q->steady.floquet));
      n++;
    }
  return n;
}

/* The stable points of PERIOD among FIRST..LAST (every STEP-th) against
   shooting, as four checks: at least LEAST compared; p2p and bias within
   2e-9 rad (1.2e-7 deg: the series' accuracy in the callers' runs, 1e-9
   rad, twice); the multipliers within 1e-6 (the bar).  WHAT
   names them, OVER qualifies p2p. */
static void
check_shooting (const aj_cont *c, unsigned period, size_t first, size_t last, size_t step,
                size_t least, const char *what, const char *over)
{
  double w[3];
  size_t n = against_shooting (c, period, first, last, step, w);
  diag ("%s: %zu compared: p2p within %.3g deg, bias %.3g deg, multipliers %.3g", what, n,
        w[0] * DEG, w[1] * DEG, w[2]);
  ok (n >= least, "%s: at least %zu compared (%zu)", what, least, n);
  is_double (w[0] * DEG, 0, 1.2e-7, "%s: p2p as shooting's%s (deg)", what, over);
  is_double (w[1] * DEG, 0, 1.2e-7, "%s: bias as shooting's (deg)", what);
  is_double (w[2], 0, 1e-6, "%s: Floquet multipliers as shooting's", what);
}

/* The point before event E on its branch (the side the branch came from). */
static const aj_cont_point *
before (const aj_cont *c, const aj_cont_point *e)
{
  const aj_cont_point *q = e;
  while (q > aj_cont_get (c, 0) && (q - 1)->branch == e->branch)
    if ((--q)->event == AJ_EVENT_NONE)
      return q;
  return NULL;
}

/* Where shooting's multiplier reaches TARGET, from orbits at f1, f2 on
   one side of the event, each started from START's orbit: a square-root
   law (fold, BP: (mu - 1)^2 linear in f) or a linear one (PD). */
static double
extrapolate (const aj_cont_point *start, double f1, double f2, double target, int sqrt_law)
{
  aj_steady s1, s2;
  if (shoot (f1, start->steady.y0, &s1) || shoot (f2, s1.y0, &s2))
    return NAN;
  double g1 = nearest (&s1, target) - target, g2 = nearest (&s2, target) - target;
  if (sqrt_law)
    g1 *= g1, g2 *= g2;
  return f1 - g1 * (f2 - f1) / (g2 - g1);
}

static const aj_cont_point *
event_of (const aj_cont *c, aj_event ev, unsigned *count)
{
  const aj_cont_point *first = NULL;
  *count = 0;
  for (size_t i = 0; i < aj_cont_count (c); i++)
    if (aj_cont_get (c, i)->event == ev)
      {
        if (first == NULL)
          first = aj_cont_get (c, i);
        ++*count;
      }
  return first;
}

int
main (void)
{
  plan (41);
  aj_params_default (&p);
  aj_sim_options_default (&sim);
  sim.rtol = 1e-12, sim.atol = 1e-15;
  aj_steady_options so;
  aj_steady_options_default (&so, &p);
  so.method = AJ_STEADY_SHOOTING, so.tol = 1e-12, so.floquet = 1;
  shooter = aj_point_alloc (&p, &sim, &so);
  aj_point_set_params (shooter, &p);

  aj_cont_options co;
  aj_cont_options_default (&co);
  co.accuracy = 1e-9;
  aj_steady_options mo;
  aj_steady_options_default (&mo, &p);
  aj_cont *c = aj_cont_alloc (64);
  int status = aj_cont_run (c, &p, &co, &mo);
  ok (status == AJ_OK && aj_cont_branches (c) == 6,
      "a = 1, f 1..40: six branches (%s; %zu)", aj_strerror (status), aj_cont_branches (c));
  const aj_cont_branch *b1 = aj_cont_branch_get (c, 0), *b2 = aj_cont_branch_get (c, 1);
  ok (b1 && b2 && b1->start == AJ_BRANCH_FROM_MIN && b2->start == AJ_BRANCH_FROM_MAX
      && aj_cont_branch_get (c, 2)->start == AJ_BRANCH_FROM_BP
      && aj_cont_branch_get (c, 3)->start == AJ_BRANCH_FROM_BP
      && aj_cont_branch_get (c, 4)->start == AJ_BRANCH_FROM_PD
      && aj_cont_branch_get (c, 5)->start == AJ_BRANCH_FROM_PD,
      "from the low end, the high end (a branch the low one does not reach), two from the BP, "
      "one from each PD");
  int periods_ok = 1;
  for (size_t b = 0; b < aj_cont_branches (c); b++)
    periods_ok &= aj_cont_branch_get (c, b)->period == (b < 4 ? 1u : 2u);
  ok (periods_ok, "the branches from the PDs are of period 2, the others of period 1");

  unsigned nlp, nbp, npd, nns;
  const aj_cont_point *lp = event_of (c, AJ_EVENT_LP, &nlp);
  const aj_cont_point *bp = event_of (c, AJ_EVENT_BP, &nbp);
  const aj_cont_point *pd = event_of (c, AJ_EVENT_PD, &npd);
  event_of (c, AJ_EVENT_NS, &nns);
  ok (nlp == 1 && nbp == 1 && npd == 4 && nns == 0 && lp->branch == 1 && bp->branch == 2,
      "one fold (branch 1), one branch point (branch 2), a PD on each branch from it and on each "
      "period-2 branch, no torus (%u %u %u %u)", nlp, nbp, npd, nns);
  diag ("LP f = %.10g p2p %.8g deg; BP f = %.10g p2p %.8g deg; PD f = %.10g bias %.8g deg",
        lp->value, lp->steady.p2p * DEG, bp->value, bp->steady.p2p * DEG, pd->value,
        pd->steady.bias * DEG);

  /* Every stable point against shooting from its orbit: the continuation's
     series is within co.accuracy (1e-9 rad) of the orbit everywhere, so
     p2p within 2e-9 rad (1.2e-7 deg) and shooting's own error (rtol 1e-12)
     far below; the target is 1e-4 deg.  The multipliers: HB's Floquet
     tolerance is 1e-7 on the trace and determinant (the target 1e-6). */
  check_shooting (c, 1, 0, aj_cont_count (c), 2, 30, "stable points", "");

  /* Near a saddle (the unstable branch after the fold, |mu| 1e4 to 1e6)
     the monodromy's determinant is a difference of products 1e8 to 1e12
     times its size, so HB's tolerance on it is relative to the larger
     multiplier.  The larger one against shooting's, relative to its size,
     within 1e-7 (HB's tolerance) plus 1e-11 |mu|: shooting leaves its
     orbit within 1e-12, and along a saddle that start's error grows by
     up to |mu| over the period it measures the monodromy on (the worst
     point, 1.35e-6 off at |mu| 4.8e5, has a twin at the same f on the
     other branch from the fold, where shooting agrees with HB to 1e-10).
     The smaller one (|mu2| 1.7e-7 to 1.4e-5) against det / mu1 with det
     from Liouville's formula along HB's orbit, within HB's 1e-7
     (shooting's own smaller multiplier is as ill-conditioned as the
     determinant). */
  size_t nsaddle = 0, lost = 0;
  double big_gap = 0, small_gap = 0, mu_top = 0;
  for (size_t i = 0; i < aj_cont_count (c); i++)
    {
      const aj_cont_point *q = aj_cont_get (c, i);
      aj_steady st;
      double mu = q->steady.floquet_max;
      if (q->stable || q->event != AJ_EVENT_NONE || !(mu > 1e4 && mu < 1e6)
          || aj_cont_branch_get (c, q->branch - 1)->period != 1)
        continue;
      int ss = shoot (q->value, q->steady.y0, &st);
      if (ss == AJ_ELEAVES)
        {
          lost++;               /* shooting's Newton, not HB, left the range */
          continue;
        }
      if (ss)
        {
          big_gap = INFINITY;
          continue;
        }
      const gsl_complex *a = q->steady.floquet;
      int ia = gsl_complex_abs (a[0]) < gsl_complex_abs (a[1]);
      double top = st.floquet_max, det = liouville_det (q->value, q->steady.t0, q->steady.y0);
      double gb = fabs (gsl_complex_abs (a[ia]) - top) / (top * (1e-7 + 1e-11 * top));
      double gs = gsl_complex_abs (gsl_complex_sub_real (a[!ia], det / GSL_REAL (a[ia])));
      /* (fmax drops a NaN: a failed reference counts as a miss) */
      big_gap = fmax (big_gap, isfinite (gb) ? gb : INFINITY);
      small_gap = fmax (small_gap, isfinite (gs) ? gs : INFINITY);
      mu_top = fmax (mu_top, top);
      nsaddle++;
    }
  diag ("saddles: %zu compared (|mu| up to %.3g; %zu where shooting's iterates left the joint's "
        "range): larger multiplier within %.3g of its bound, smaller %.3g",
        nsaddle, mu_top, lost, big_gap, small_gap);
  ok (nsaddle >= 20 && big_gap <= 1 && small_gap <= 1e-7,
      "saddle orbits (|mu| 1e4 to 1e6): multipliers as shooting's and Liouville's (%zu compared)",
      nsaddle);

  /* The fold: shooting on the lower branch 2.5e-4 and 1e-3 below it.
     With (1 - mu)^2 = A d + B d^2 (d the distance in f) the two-point
     extrapolation is off by B d1 d2 / A: from 0.002 and 0.008 it is off by
     1.6e-4, so B / A is about 10, and from these 2.5e-6. */
  const aj_cont_point *below = before (c, lp);
  double f_lp = extrapolate (below, lp->value - 2.5e-4, lp->value - 1e-3, 1, 1);
  is_double (f_lp, lp->value, 1e-5, "LP: where shooting's multiplier reaches +1");
  ok (below && below->stable && below->steady.floquet_max < 1, "LP: the branch below it is stable");
  /* After the fold the branch is unstable (a multiplier above 1). */
  size_t ilp = (size_t) (lp - aj_cont_get (c, 0));
  const aj_cont_point *after = aj_cont_get (c, ilp + 2);
  ok (after && after->branch == 1 && !after->stable && after->value < lp->value,
      "LP: the branch turns back, unstable");

  /* The branch point: shooting on the upper symmetric branch above it.
     At a pitchfork the symmetric branch is regular: its multiplier passes
     +1 linearly, as at a PD below (from 5e-4 and 1e-3 away the
     extrapolation's error is about 1e-6, measured by halving them). */
  const aj_cont_point *above = before (c, bp);
  ok (above && above->value > bp->value && above->stable, "BP: the branch above it is stable");
  double f_bp = extrapolate (above, bp->value + 5e-4, bp->value + 1e-3, 1, 0);
  is_double (f_bp, bp->value, 1e-5, "BP: where shooting's multiplier reaches +1");
  is_double (bp->steady.bias * DEG, 0, 1e-6, "BP: on the symmetric branch (bias 0)");

  /* Period doubling on the asymmetric branch: the stable side is above it. */
  const aj_cont_point *pabove = before (c, pd);
  double f_pd = extrapolate (pabove, pd->value + 5e-4, pd->value + 1e-3, -1, 0);
  is_double (f_pd, pd->value, 1e-5, "PD: where shooting's multiplier passes -1 (linear: 1e-5)");
  aj_steady pst;
  shoot (pd->value - 0.01, pd->steady.y0, &pst);
  ok (nearest (&pst, -1) < -1, "PD: below it the orbit is unstable, its multiplier below -1 (%g)",
      nearest (&pst, -1));

  /* The mirror pair: same f, opposite bias, same p2p. */
  const aj_cont_point *pd2 = NULL;
  for (size_t i = 0; i < aj_cont_count (c); i++)
    if (aj_cont_get (c, i)->event == AJ_EVENT_PD && aj_cont_get (c, i)->branch == 4)
      pd2 = aj_cont_get (c, i);
  is_double (pd2->value, pd->value, 1e-9, "the two PDs at one frequency");
  is_double (pd2->steady.bias + pd->steady.bias, 0, 1e-9, "... with opposite biases");
  is_double (pd2->steady.p2p, pd->steady.p2p, 1e-9, "... and the same p2p");

  /* The period-2 branch from the PD of branch 3 (branch 5).  Its first
     point is the PD's orbit as a series of two periods: the same f and
     orbit (p2p and bias from the same coefficients, measured at the same
     instants: to rounding), its multipliers over two periods the squares
     of the PD's (a second Magnus integration, over 2T: HB's Floquet
     tolerance, 1e-7 on the trace, with room). */
  const aj_cont_branch *b5 = aj_cont_branch_get (c, 4);
  const aj_cont_point *o5 = aj_cont_get (c, b5->first);
  is_double (o5->value, pd->value, 1e-12, "period 2: the branch starts at the PD's f");
  is_double (o5->steady.p2p * DEG, pd->steady.p2p * DEG, 1e-9, "... on its orbit (p2p, deg)");
  is_double (o5->steady.bias * DEG, pd->steady.bias * DEG, 1e-9, "... (bias, deg)");
  gsl_complex sq[2] = { gsl_complex_mul (pd->steady.floquet[0], pd->steady.floquet[0]),
                        gsl_complex_mul (pd->steady.floquet[1], pd->steady.floquet[1]) };
  is_double (multiplier_gap (sq, o5->steady.floquet), 0, 1e-6,
             "... its multipliers over two periods the squares of the PD's");
  /* Its stable points (after the first) against shooting over two drive
     periods from their orbits: as for period 1, p2p and bias within
     2e-9 rad (1.2e-7 deg), the multipliers within 1e-6. */
  check_shooting (c, 2, b5->first + 1, b5->first + b5->count, 1, 3, "period 2",
                  " over two periods");
  /* Its period doubling (the cascade's second): where the two-period
     map's multiplier passes -1, extrapolated linearly from 2e-5 and 4e-5
     above it.  The extrapolation's error goes as the product of the two
     distances: 1.6e-6 from 5e-4 and 1e-3 (measured), so 2.6e-9 from
     these; the multipliers' (3e-8, above) over the slope of mu in f
     (about 45: from +1 to -1 between the two PDs) adds 1e-9, and the
     reference's own noise (above) 1.2e-9; 2e-8 holds them all.
     (AUTO-07p's location, 13.64214978, is 7e-8 below: see
     peer-auto.sh.) */
  const aj_cont_point *pd5 = NULL;
  for (size_t i = b5->first; i < b5->first + b5->count; i++)
    if (aj_cont_get (c, i)->event == AJ_EVENT_PD)
      pd5 = aj_cont_get (c, i);
  ok (pd5 && pd5->value < pd->value && pd5->value > pd->value - 0.1,
      "period 2: a PD of its own just below the first (%.10g)", pd5 ? pd5->value : NAN);
  const aj_cont_point *above5 = pd5 ? before (c, pd5) : NULL;
  orbit2 s1, s2;
  double f_pd5 = NAN;
  if (above5 && !shoot2 (pd5->value + 2e-5, above5->steady.y0, &s1)
      && !shoot2 (pd5->value + 4e-5, s1.y0, &s2))
    {
      double g1 = nearest_of (s1.mu, -1) + 1, g2 = nearest_of (s2.mu, -1) + 1;
      f_pd5 = pd5->value + 2e-5 - g1 * 2e-5 / (g2 - g1);
    }
  diag ("period 2: PD at f = %.12g, shooting's -1 at %.12g", pd5 ? pd5->value : NAN, f_pd5);
  is_double (f_pd5, pd5 ? pd5->value : NAN, 2e-8,
             "period 2: its PD where the two-period map's multiplier passes -1");

  /* A quarter of the largest step finds the same events (each located to
     1e-11 in arclength: their values agree to far better than 1e-7). */
  aj_cont *c2 = aj_cont_alloc (64);
  co.ds_max = 0.0125;
  co.branch_switch = 0;
  status = aj_cont_run (c2, &p, &co, &mo);
  unsigned n2;
  const aj_cont_point *lp2 = event_of (c2, AJ_EVENT_LP, &n2);
  const aj_cont_point *bp2 = event_of (c2, AJ_EVENT_BP, &n2);
  ok (status == AJ_OK && lp2 && bp2 && aj_cont_branches (c2) == 2,
      "--max-step 0.0125 without branch switching: two branches");
  is_double (lp2->value, lp->value, 1e-7, "... the same fold");
  is_double (bp2->value, bp->value, 1e-7, "... the same branch point");
  ok (aj_cont_count (c2) > 2 * (size_t) (b1->count + b2->count), "... on more than twice the points");
  aj_cont_free (c2);

  /* Two branches at a time (the ends', then each BP's two sides, the
     second on another workspace and merged as if followed after the
     first) give the points one after the other gives, exactly. */
  co.ds_max = 0.05, co.branch_switch = 1, co.accuracy = 1e-6;
  aj_cont *t1 = aj_cont_alloc (128), *t2 = aj_cont_alloc (128);
  co.threads = 1;
  int st1 = aj_cont_run (t1, &p, &co, &mo);
  co.threads = 2;
  /* (twice on the one workspace: the second run's worker starts where the
     first left it, on a period-2 branch) */
  int st2 = aj_cont_run (t2, &p, &co, &mo);
  if (st2 == AJ_OK)
    st2 = aj_cont_run (t2, &p, &co, &mo);
  int same = st1 == AJ_OK && st2 == AJ_OK && aj_cont_count (t1) == aj_cont_count (t2)
             && aj_cont_branches (t1) == aj_cont_branches (t2) && aj_cont_evals (t1) == aj_cont_evals (t2);
  for (size_t i = 0; same && i < aj_cont_count (t1); i++)
    {
      const aj_cont_point *x = aj_cont_get (t1, i), *y = aj_cont_get (t2, i);
      same = x->branch == y->branch && x->value == y->value && x->event == y->event
             && x->stable == y->stable && x->nharm == y->nharm && x->steady.p2p == y->steady.p2p
             && x->steady.bias == y->steady.bias && x->steady.floquet_max == y->steady.floquet_max
             && GSL_REAL (x->steady.floquet[0]) == GSL_REAL (y->steady.floquet[0])
             && GSL_IMAG (x->steady.floquet[1]) == GSL_IMAG (y->steady.floquet[1]);
    }
  for (size_t b = 0; same && b < aj_cont_branches (t1); b++)
    {
      const aj_cont_branch *x = aj_cont_branch_get (t1, b), *y = aj_cont_branch_get (t2, b);
      same = x->start == y->start && x->end == y->end && x->first == y->first
             && x->count == y->count && x->events == y->events && x->value_end == y->value_end;
    }
  ok (same, "two threads, a second run on the workspace: the same %zu points on %zu branches, the same evaluations, as one thread on a fresh one (%s, %s)",
      aj_cont_count (t2), aj_cont_branches (t2), aj_strerror (st1), aj_strerror (st2));
  aj_cont_free (t1);
  aj_cont_free (t2);

  /* The small-amplitude limit: one branch, no event, the linear
     prediction.  The nonlinearity changes p2p by O(a) relative (the cubic
     and quadratic terms at the orbit's size): at a = 1e-3 about 1e-4 of it
     (f = 1: 0.11 % at a = 1, measured); 1e-3 relative holds it.  On the
     first run's workspace, which ended on a period-2 branch: the next run's
     orbits are of one period again. */
  aj_params q = p;
  q.amplitude = 1e-3;
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  int rs = aj_response_setup (r, &q);
  aj_cont *c3 = c;
  co = (aj_cont_options) { 0 };
  aj_cont_options_default (&co);
  status = aj_cont_run (c3, &q, &co, &mo);
  unsigned nev = 0, k;
  for (aj_event e = AJ_EVENT_LP; e <= AJ_EVENT_NS; e++)
    nev += event_of (c3, e, &k) ? k : 0;
  ok (status == AJ_OK && aj_cont_branches (c3) == 1 && nev == 0,
      "a = 1e-3: one branch, no event (%zu, %u)", aj_cont_branches (c3), nev);
  double worst = 0;
  for (size_t i = 0; i < aj_cont_count (c3); i++)
    {
      const aj_cont_point *cp = aj_cont_get (c3, i);
      aj_response_point rp;
      if (rs || aj_response_eval (r, cp->value, 0, NULL, &rp))
        worst = INFINITY;
      else
        worst = fmax (worst, fabs (cp->steady.p2p / rp.p2p - 1));
    }
  is_double (worst, 0, 1e-3, "a = 1e-3: p2p the linear prediction's (relative)");
  aj_response_free (r);
  /* ... and the same run on a new workspace gives the same points. */
  aj_cont *c4 = aj_cont_alloc (64);
  same = aj_cont_run (c4, &q, &co, &mo) == AJ_OK && aj_cont_count (c4) == aj_cont_count (c3);
  for (size_t i = 0; same && i < aj_cont_count (c3); i++)
    same = aj_cont_get (c3, i)->value == aj_cont_get (c4, i)->value
           && aj_cont_get (c3, i)->nharm == aj_cont_get (c4, i)->nharm
           && aj_cont_get (c3, i)->steady.p2p == aj_cont_get (c4, i)->steady.p2p;
  ok (same, "a = 1e-3 after a run that ended on period 2: the points of a fresh workspace");
  aj_cont_free (c4);

  /* Errors. */
  co.min = 2, co.max = 1;
  ok (aj_cont_run (c, &p, &co, &mo) == GSL_EINVAL, "min above max is GSL_EINVAL");
  aj_cont_options_default (&co);
  co.param = "no_such";
  ok (aj_cont_run (c, &p, &co, &mo) == GSL_EINVAL, "an unknown parameter is GSL_EINVAL");
  ok (aj_cont_alloc (0) == NULL && aj_cont_alloc (AJ_HB_MAX_HARMONICS + 1) == NULL,
      "no workspace for 0 or too many harmonics");
  aj_cont_free (c);
  aj_point_free (shooter);
  return exit_status ();
}
