/* t-cont: continuation of periodic orbits against independent
   derivations, on the default joint at a = 1 over f in [1, 40].
   - Every stable point against shooting (time integration at rtol 1e-12,
     its own monodromy) started from the point's orbit: p2p and bias, and
     the Floquet multipliers.
   - The located events against shooting's multipliers near them: at a
     fold or a branch point a multiplier reaches +1 as sqrt of the distance
     in f (the normal forms of the saddle-node and the pitchfork), so its
     (1 - mu)^2, linear in f, extrapolated to 0 from two frequencies gives
     the event; at period doubling a multiplier passes -1 linearly.
   - The symmetry: the joint (mu_m 1, op 0) is odd about theta_rest under
     a half-period shift, so the branch pair from the BP is a mirror pair.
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

/* Shooting from Y0 (NULL: the linear orbit) at F; unstable orbits too. */
static int
shoot (double f, const double y0[2], aj_steady *out)
{
  aj_point_result r;
  int status = aj_point_eval (shooter, f, y0, AJ_POINT_STEADY, &r);
  *out = r.steady;
  return status == AJ_EUNSTABLE ? AJ_OK : status;
}

/* The real multiplier nearest TARGET (+1 or -1). */
static double
nearest (const aj_steady *st, double target)
{
  double best = NAN;
  for (int i = 0; i < 2; i++)
    {
      double re = GSL_REAL (st->floquet[i]);
      if (fabs (GSL_IMAG (st->floquet[i])) < 1e-12 && (isnan (best) || fabs (re - target) < fabs (best - target)))
        best = re;
    }
  return best;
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
  plan (28);
  aj_params_default (&p);
  aj_sim_options sim;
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
  ok (status == AJ_OK && aj_cont_branches (c) == 4,
      "a = 1, f 1..40: four branches (%s; %zu)", aj_strerror (status), aj_cont_branches (c));
  const aj_cont_branch *b1 = aj_cont_branch_get (c, 0), *b2 = aj_cont_branch_get (c, 1);
  ok (b1 && b2 && b1->start == AJ_BRANCH_FROM_MIN && b2->start == AJ_BRANCH_FROM_MAX
      && aj_cont_branch_get (c, 2)->start == AJ_BRANCH_FROM_BP
      && aj_cont_branch_get (c, 3)->start == AJ_BRANCH_FROM_BP,
      "from the low end, the high end (a branch the low one does not reach), and two from the BP");

  unsigned nlp, nbp, npd, nns;
  const aj_cont_point *lp = event_of (c, AJ_EVENT_LP, &nlp);
  const aj_cont_point *bp = event_of (c, AJ_EVENT_BP, &nbp);
  const aj_cont_point *pd = event_of (c, AJ_EVENT_PD, &npd);
  event_of (c, AJ_EVENT_NS, &nns);
  ok (nlp == 1 && nbp == 1 && npd == 2 && nns == 0 && lp->branch == 1 && bp->branch == 2,
      "one fold (branch 1), one branch point (branch 2), a PD on each branch from it, no torus "
      "(%u %u %u %u)", nlp, nbp, npd, nns);
  diag ("LP f = %.10g p2p %.8g deg; BP f = %.10g p2p %.8g deg; PD f = %.10g bias %.8g deg",
        lp->value, lp->steady.p2p * DEG, bp->value, bp->steady.p2p * DEG, pd->value,
        pd->steady.bias * DEG);

  /* Every stable point against shooting from its orbit: the continuation's
     series is within co.accuracy (1e-9 rad) of the orbit everywhere, so
     p2p within 2e-9 rad (1.2e-7 deg) and shooting's own error (rtol 1e-12)
     far below; the target is 1e-4 deg.  The multipliers: HB's Floquet
     tolerance is 1e-7 on the trace and determinant (the target 1e-6). */
  double worst_p2p = 0, worst_bias = 0, worst_mu = 0;
  size_t compared = 0;
  for (size_t i = 0; i < aj_cont_count (c); i += 2)
    {
      const aj_cont_point *q = aj_cont_get (c, i);
      if (!q->stable || q->event != AJ_EVENT_NONE)
        continue;
      aj_steady st;
      if (shoot (q->value, q->steady.y0, &st))
        {
          worst_p2p = INFINITY;
          continue;
        }
      worst_p2p = fmax (worst_p2p, fabs (st.p2p - q->steady.p2p));
      worst_bias = fmax (worst_bias, fabs (st.bias - q->steady.bias));
      worst_mu = fmax (worst_mu, multiplier_gap (st.floquet, q->steady.floquet));
      compared++;
    }
  diag ("%zu stable points: p2p within %.3g deg, bias %.3g deg, multipliers %.3g", compared,
        worst_p2p * DEG, worst_bias * DEG, worst_mu);
  ok (compared >= 30, "at least 30 stable points compared (%zu)", compared);
  is_double (worst_p2p * DEG, 0, 1.2e-7, "stable points: p2p as shooting's (deg)");
  is_double (worst_bias * DEG, 0, 1.2e-7, "stable points: bias as shooting's (deg)");
  is_double (worst_mu, 0, 1e-6, "stable points: Floquet multipliers as shooting's");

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
    if (aj_cont_get (c, i)->event == AJ_EVENT_PD && aj_cont_get (c, i) != pd)
      pd2 = aj_cont_get (c, i);
  is_double (pd2->value, pd->value, 1e-9, "the two PDs at one frequency");
  is_double (pd2->steady.bias + pd->steady.bias, 0, 1e-9, "... with opposite biases");
  is_double (pd2->steady.p2p, pd->steady.p2p, 1e-9, "... and the same p2p");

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
  int st2 = aj_cont_run (t2, &p, &co, &mo);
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
  ok (same, "two threads: the same %zu points on %zu branches, the same evaluations, as one (%s, %s)",
      aj_cont_count (t2), aj_cont_branches (t2), aj_strerror (st1), aj_strerror (st2));
  aj_cont_free (t1);
  aj_cont_free (t2);

  /* The small-amplitude limit: one branch, no event, the linear
     prediction.  The nonlinearity changes p2p by O(a) relative (the cubic
     and quadratic terms at the orbit's size): at a = 1e-3 about 1e-4 of it
     (f = 1: 0.11 % at a = 1, measured); 1e-3 relative holds it. */
  aj_params q = p;
  q.amplitude = 1e-3;
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  int rs = aj_response_setup (r, &q);
  aj_cont *c3 = aj_cont_alloc (64);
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
  aj_cont_free (c3);
  aj_response_free (r);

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
