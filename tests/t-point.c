/* t-point: the operating-point pipeline is the pipeline it replaces: the
   linear response set up, its prediction and orbit (taken as long before
   t = 0 as the search lets a transient die first), the simulation set and
   reset there, the steady state with the linearisation's rates;
   every number the same to the bit.  An unstable orbit is AJ_EUNSTABLE
   with its multipliers; a start given is used; calls out of order fail.
   AJ_POINT_FOLLOW starts on the orbit the last one found, forgets it after
   a failure or a new model, and past a branch point follows the motion.
   The linear orbit's hint to the integrator ends with its search. */
#include <config.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

/* The pipeline by hand, as aj-sweep and aj-map wrote it. */
static int
by_hand (const aj_params *p, const aj_sim_options *so, aj_steady_options o, const double *start,
         aj_response_point *lp, aj_harmonic lin_h[], aj_steady *st)
{
  aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  aj_steady_ws *ws = aj_steady_ws_alloc (o.samples);
  aj_sim *s = aj_sim_alloc (p, so);
  double y0[AJ_DIM], t0 = 0;
  int status = aj_response_setup (r, p);
  if (!status)
    status = aj_response_eval (r, p->freq, o.nharm, lin_h, lp);
  o.freq = p->freq, o.phase = p->phase, o.reference = p->theta_rest;
  aj_steady_options_linear (&o, aj_response_linear (r));
  /* From the linear orbit, as long before t = 0 as the search lets a
     transient die first (the log of the period map's tolerance over the
     decay rate), when that is shorter than a period (not for shooting). */
  double settle = log (1 / fmax (o.tol, so->rtol / 2)) / o.decay;
  if (!start && o.method != AJ_STEADY_SHOOTING && o.decay > 0 && settle < 1 / p->freq)
    t0 = -settle;
  if (!status)
    status = aj_response_orbit_at (r, p->freq, t0, y0);
  if (start)     /* a start of the caller's: the search from it, no balance first */
    y0[0] = start[0], y0[1] = start[1], o.balance = 0;
  if (!status)
    status = aj_sim_reset (s, t0, y0);
  if (!status)
    status = aj_steady_state (s, ws, &o, st);
  aj_sim_free (s);
  aj_steady_ws_free (ws);
  aj_response_free (r);
  return status;
}

static int
same_steady (const aj_steady *a, const aj_steady *b, size_t nharm)
{
  int same = a->p2p == b->p2p && a->bias == b->bias && a->mean == b->mean && a->thd == b->thd
             && a->periods == b->periods && a->ext == b->ext && a->fl == b->fl;
  for (size_t k = 0; k <= nharm; k++)
    same = same && a->h[k].amp == b->h[k].amp && a->h[k].phase == b->h[k].phase;
  return same;
}

int
main (void)
{
  plan (24);
  gsl_set_error_handler_off ();
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = 1e-8, so.atol = 1e-11;

  /* A sweep's points, one model at three frequencies, and a map's: other
     models on one point; both methods. */
  static const struct { double mu_m, eta_p, freq; aj_steady_method method; } cases[] = {
    { 1, 1, 0.3, AJ_STEADY_AUTO }, { 1, 1, 5, AJ_STEADY_AUTO }, { 1, 1, 22, AJ_STEADY_SHOOTING },
    { 10, 0.5, 2, AJ_STEADY_INTEGRATE }, { 0.2, 20, 9, AJ_STEADY_AUTO },
  };
  aj_params p;
  aj_params_default (&p);
  aj_steady_options o;
  aj_steady_options_default (&o, &p);
  o.floquet = 1;
  aj_point *pt = aj_point_alloc (&p, &so, &o);
  aj_point_result r;
  ok (pt != NULL, "a point");
  ok (aj_point_eval (pt, 1, NULL, AJ_POINT_STEADY, &r) == GSL_EINVAL, "no evaluation before a model is set");
  aj_summary sm;
  ok (aj_point_summary (pt, &sm) == GSL_EINVAL, "no summary before a model is set");
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
      aj_params q = p;
      q.mu_m = cases[i].mu_m, q.eta_p = cases[i].eta_p, q.freq = cases[i].freq;
      aj_steady_options oi = o;
      oi.method = cases[i].method;
      aj_point *pi = aj_point_alloc (&q, &so, &oi);
      aj_response_point lp;
      aj_harmonic lin_h[AJ_MAX_HARMONICS + 1];
      aj_steady st;
      int s1 = by_hand (&q, &so, oi, NULL, &lp, lin_h, &st);
      int s2 = aj_point_set_params (pi, &q) || aj_point_eval (pi, q.freq, NULL, AJ_POINT_LINEAR | AJ_POINT_STEADY, &r);
      int same_lin = lp.p2p == r.lin.p2p && lp.phase == r.lin.phase && lp.rho_db == r.lin.rho_db
                     && lin_h[2].amp == r.lin_h[2].amp;
      ok (s1 == 0 && s2 == 0 && same_lin && same_steady (&st, &r.steady, o.nharm),
          "mu_m %g eta_p %g f %g: the point is the pipeline to the bit (p2p %.12g deg)",
          q.mu_m, q.eta_p, q.freq, r.steady.p2p * 180 / M_PI);
      aj_point_free (pi);
    }

  /* A start given: the search runs from it (from rest at theta*, as
     aj-map --start rest). */
  aj_params q = p;
  q.freq = 3;
  aj_response_point lp;
  aj_harmonic lin_h[AJ_MAX_HARMONICS + 1];
  aj_steady st;
  double rest[AJ_DIM] = { q.theta_rest, 0 };
  int s1 = by_hand (&q, &so, o, rest, &lp, lin_h, &st);
  int s2 = aj_point_set_params (pt, &q) || aj_point_eval (pt, q.freq, rest, AJ_POINT_STEADY, &r);
  ok (s1 == 0 && s2 == 0 && same_steady (&st, &r.steady, o.nharm) && r.steady.periods > 1,
      "from rest: the same search (%lu periods)", r.steady.periods);
  ok (r.cost.rhs_evals > 0, "its cost is the simulation's (%lu evaluations)", r.cost.rhs_evals);

  /* The summary of the set model is aj_response_summary's. */
  aj_summary ref;
  aj_response *resp = aj_response_alloc (AJ_RESPONSE_SAMPLES);
  aj_response_summary (resp, &q, &ref);
  aj_response_free (resp);
  ok (aj_point_summary (pt, &sm) == AJ_OK && sm.dc_gain == ref.dc_gain && sm.at.p2p == ref.at.p2p
      && sm.bandwidth == ref.bandwidth, "the summary is aj_response_summary's");

  /* Linear only: no integration. */
  aj_sim_stats before;
  aj_sim_stats_get (aj_point_sim (pt), &before);
  ok (aj_point_eval (pt, 7, NULL, AJ_POINT_LINEAR, &r) == AJ_OK && r.lin.freq == 7,
      "linear only: the prediction at f = 7");
  aj_sim_stats after;
  aj_sim_stats_get (aj_point_sim (pt), &after);
  ok (after.rhs_evals == before.rhs_evals, "... without integrating");

  /* An unstable orbit (the gated joint at parametric resonance, found by
     shooting; t-shooting shows it): AJ_EUNSTABLE, its multiplier kept. */
  q = p;
  q.gating = AJ_GATING_ACTIVATION, q.freq = 14;
  aj_steady_options os = o;
  os.method = AJ_STEADY_SHOOTING;
  aj_point *pu = aj_point_alloc (&q, &so, &os);
  double from[AJ_DIM] = { q.theta_rest, 0 };
  int su = aj_point_set_params (pu, &q) ? -1 : aj_point_eval (pu, q.freq, from, AJ_POINT_STEADY, &r);
  ok (su == AJ_EUNSTABLE && r.steady.floquet_max > 1,
      "an unstable orbit is AJ_EUNSTABLE (|mu| %g)", r.steady.floquet_max);
  aj_point_free (pu);

  /* AJ_POINT_FOLLOW (a slow sweep) on the default joint at a = 1. */
  q = p;
  q.amplitude = 1;
  aj_point_result rf, rl;
  unsigned follow = AJ_POINT_STEADY | AJ_POINT_FOLLOW;
  /* With nothing to follow, the linear start, to the bit. */
  aj_point *pf = aj_point_alloc (&q, &so, &o), *pl = aj_point_alloc (&q, &so, &o);
  int sf = aj_point_set_params (pf, &q) || aj_point_set_params (pl, &q)
           || aj_point_eval (pf, 5, NULL, follow, &rf) || aj_point_eval (pl, 5, NULL, AJ_POINT_STEADY, &rl);
  ok (!sf && same_steady (&rf.steady, &rl.steady, o.nharm),
      "follow, nothing followed yet: the linear start's search to the bit");
  /* The same frequency again starts on the orbit just found (its state at
     drive phase 0): integration settles in the first periods it may (two
     at f = 5, where the first shows no contraction yet; the linear start
     took more), on the same orbit to the period map's tolerance.  At
     f = 0.3 the first search let a transient die before its periods, so
     its t0 is no period boundary and the state there is integrated on;
     there any start settles in one period (the transient is let die
     again), so only the orbit is checked. */
  static const double fs[] = { 5, 0.3 };
  for (size_t i = 0; i < 2; i++)
    {
      aj_steady_options oi = o;
      oi.method = AJ_STEADY_INTEGRATE;
      aj_point *pi = aj_point_alloc (&q, &so, &oi);
      aj_point_result r1, r2;
      int si = aj_point_set_params (pi, &q) || aj_point_eval (pi, fs[i], NULL, follow, &r1)
               || aj_point_eval (pi, fs[i], NULL, follow, &r2);
      double tol = 1e-9 * r1.steady.p2p + 1e-8;   /* steady_tol, and rtol of the state */
      ok (!si && r2.steady.periods <= 2 && r2.steady.periods < r1.steady.periods + (i == 1)
          && fabs (r2.steady.p2p - r1.steady.p2p) <= tol && fabs (r2.steady.mean - r1.steady.mean) <= tol,
          "follow at f %g again: on the orbit (%lu periods, the linear start %lu; p2p off by %.1e rad)",
          fs[i], r2.steady.periods, r1.steady.periods, fabs (r2.steady.p2p - r1.steady.p2p));
      aj_point_free (pi);
    }
  /* Harmonic balance from the orbit's 8 measured harmonics: fewer Newton
     steps than from the linear start, at most 3 (one at 8 harmonics, where
     the start is the orbit but for its tail, and one for each count the
     series grows through to reach the accuracy), the same orbit to the
     accuracy (rtol 1e-8: theta within it everywhere, p2p within 2e-8). */
  {
    aj_steady_options oh = o;
    oh.method = AJ_STEADY_HB;
    aj_point *ph = aj_point_alloc (&q, &so, &oh);
    aj_point_result r1, r2;
    int sh = aj_point_set_params (ph, &q) || aj_point_eval (ph, 10, NULL, follow, &r1)
             || aj_point_eval (ph, 10, NULL, follow, &r2);
    ok (!sh && r2.steady.newton <= 3 && r1.steady.newton > r2.steady.newton
        && fabs (r2.steady.p2p - r1.steady.p2p) <= 2e-8,
        "hb, follow at f 10 again: %u Newton steps (linear start %u), p2p off by %.1e rad",
        r2.steady.newton, r1.steady.newton, fabs (r2.steady.p2p - r1.steady.p2p));
    aj_point_free (ph);
  }
  /* A failed point (f 16.47 leaves the range from the small orbit below the
     fold, aj-sweep's grid) is forgotten: the next starts on the linear
     orbit, to the bit; so does one after a new model is set. */
  sf = aj_point_eval (pf, 15, NULL, follow, &rf) || aj_point_eval (pf, 16.4723068488, NULL, follow, &rf) != AJ_ELEAVES
       || aj_point_eval (pf, 18.0847664505, NULL, follow, &rf) || aj_point_eval (pl, 18.0847664505, NULL, AJ_POINT_STEADY, &rl);
  ok (!sf && same_steady (&rf.steady, &rl.steady, o.nharm), "after a failed point, the linear start again");
  sf = aj_point_eval (pf, 20, NULL, follow, &rf) || aj_point_set_params (pf, &q)
       || aj_point_eval (pf, 15, NULL, follow, &rf) || aj_point_eval (pl, 15, NULL, AJ_POINT_STEADY, &rl);
  ok (!sf && same_steady (&rf.steady, &rl.steady, o.nharm), "after aj_point_set_params, the linear start again");
  /* An evaluation that does not follow leaves the orbit followed alone:
     from the large orbit at f 16.5 (above the fold only it is there), f 15
     is the small orbit from the linear start and the large one after it. */
  sf = aj_point_eval (pf, 20, NULL, follow, &rf) || aj_point_eval (pf, 16.5, NULL, follow, &rf)
       || aj_point_eval (pf, 15, NULL, AJ_POINT_STEADY, &rl) || aj_point_eval (pf, 15, NULL, follow, &rf);
  ok (!sf && rl.steady.p2p * 180 / M_PI < 100 && rf.steady.p2p * 180 / M_PI > 100,
      "an evaluation between that does not follow: f 15 small (%.5g deg) from the linear start, "
      "large (%.5g deg) following", rl.steady.p2p * 180 / M_PI, rf.steady.p2p * 180 / M_PI);
  /* Down from f 20 by shooting: the large symmetric orbit to 14.2, then
     past its branch point (near 14.02, aj-sweep --sweep down at 400
     points) shooting from it finds it again, unstable; integration from
     the same start follows the motion onto one of the asymmetric pair
     (the symmetric drive of a symmetric joint has bias 0 on a symmetric
     orbit: this one's is degrees), stable, still the large orbit. */
  aj_steady_options osh = o;
  osh.method = AJ_STEADY_SHOOTING;
  aj_point *pd = aj_point_alloc (&q, &so, &osh);
  static const double down[] = { 20, 18, 16.5, 15, 14.2, 13.9 };
  int sd = aj_point_set_params (pd, &q);
  for (size_t i = 0; i < sizeof down / sizeof *down && !sd; i++)
    sd = aj_point_eval (pd, down[i], NULL, follow, &rf);
  double deg = 180 / M_PI;
  ok (!sd && fabs (rf.steady.bias) * deg > 1 && rf.steady.p2p * deg > 100 && rf.steady.floquet_max < 1,
      "down past the branch point: an asymmetric orbit, bias %.3g deg, p2p %.5g deg, |mu| %.3g",
      rf.steady.bias * deg, rf.steady.p2p * deg, rf.steady.floquet_max);
  aj_point_free (pd);

  /* The linear orbit's motion guides the search's integrator (its error
     floor at the zero crossings) and nothing after it: a run from rest
     of aj_point_sim after a search is a fresh simulation's, to the bit
     (a slow stiff Fig. 4A point, where the floor changes the steps). */
  q = p;
  q.mu_m = 0.1, q.freq = 0.01;
  aj_params_set_eta_eff (&q, 1000);
  aj_steady_options om = o;
  om.method = AJ_STEADY_INTEGRATE;
  aj_point *ph = aj_point_alloc (&q, &so, &om);
  aj_sim *fresh = aj_sim_alloc (&q, &so);
  double rest0[AJ_DIM] = { q.theta_rest, 0 }, ya[AJ_DIM], yb[AJ_DIM];
  aj_sim_stats ca, cb;
  int sh = !ph || !fresh || aj_point_set_params (ph, &q) || aj_point_eval (ph, q.freq, NULL, AJ_POINT_STEADY, &r);
  sh = sh || aj_sim_reset (aj_point_sim (ph), 0, rest0) || aj_sim_run (aj_point_sim (ph), 30, NULL, NULL)
    || aj_sim_reset (fresh, 0, rest0) || aj_sim_run (fresh, 30, NULL, NULL);
  if (!sh)
    {
      aj_sim_state (aj_point_sim (ph), ya), aj_sim_state (fresh, yb);
      aj_sim_stats_get (aj_point_sim (ph), &ca), aj_sim_stats_get (fresh, &cb);
    }
  ok (!sh && ya[0] == yb[0] && ya[1] == yb[1] && ca.rhs_evals == cb.rhs_evals,
      "after a search from the linear orbit, a run from rest is a fresh one's (%lu evaluations)",
      sh ? 0 : ca.rhs_evals);
  aj_sim_free (fresh);
  aj_point_free (ph);
  aj_point_free (pf);
  aj_point_free (pl);
  aj_point_free (pt);
  aj_point_free (NULL);
  ok (1, "aj_point_free (NULL) is a no-op");
  return exit_status ();
}
