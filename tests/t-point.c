/* t-point: the operating-point pipeline is the pipeline it replaces: the
   linear response set up, its prediction and orbit start, the simulation
   set and reset there, the steady state with the linearisation's rates;
   every number the same to the bit.  An unstable orbit is AJ_EUNSTABLE
   with its multipliers; a start given is used; calls out of order fail. */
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
  double y0[AJ_DIM];
  int status = aj_response_setup (r, p);
  if (!status)
    status = aj_response_eval (r, p->freq, o.nharm, lin_h, lp);
  if (!status)
    status = aj_response_orbit_start (r, p->freq, y0);
  if (start)     /* a start of the caller's: the search from it, no balance first */
    y0[0] = start[0], y0[1] = start[1], o.balance = 0;
  o.freq = p->freq, o.phase = p->phase, o.reference = p->theta_rest;
  aj_steady_options_linear (&o, aj_response_linear (r));
  if (!status)
    status = aj_sim_reset (s, 0, y0);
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
  plan (15);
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
  aj_point_free (pt);
  aj_point_free (NULL);
  ok (1, "aj_point_free (NULL) is a no-op");
  return exit_status ();
}
