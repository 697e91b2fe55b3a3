/* t-steady: the nonlinear steady state of the model against the linear
   path.  As a -> 0 the fundamental converges to the linear prediction
   (asymjoint(7) section 5): 1% in amplitude and 0.5 degrees in phase at
   a = 0.01, and the asymmetric drive's DC and 2nd harmonic to 2%; the error
   shrinks at least in proportion to a.  Also: the worked example, every
   stepper, the automatic stepper on slow stiff orbits, and the period
   cap. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

#define DEG (180 / M_PI)

typedef struct
{
  double amp1, phase1, dc, amp2;   /* relative errors; phase in degrees */
} errors;

static aj_response *resp;
static aj_steady_ws *ws;

static int
compare (const aj_params *p, const aj_sim_options *so, errors *e)
{
  aj_harmonic lin[9];
  aj_response_point lp;
  aj_steady st;
  aj_steady_options o;
  if (aj_response_setup (resp, p) || aj_response_eval (resp, p->freq, 8, lin, &lp))
    return -1;
  aj_sim *s = aj_sim_alloc (p, so);
  double y0[2] = { aj_response_linear (resp)->theta_star, 0 };
  aj_steady_options_default (&o, p);
  o.tol = 1e-12;                /* keep the numerical floor far below O(a^2) */
  aj_sim_reset (s, 0, y0);
  int status = aj_steady_state (s, ws, &o, &st);
  aj_sim_free (s);
  if (status)
    return status;
  e->amp1 = fabs (st.h[1].amp / lin[1].amp - 1);
  e->phase1 = fabs (remainder (st.h[1].phase - lin[1].phase, 2 * M_PI)) * DEG;
  e->dc = fabs ((st.mean - y0[0]) / lin[0].cos_coef - 1);
  e->amp2 = fabs (st.h[2].amp / lin[2].amp - 1);
  return 0;
}

/* The steady state at P (started on the linear orbit, with the decay and
   fastest rates the tools pass) with stepper ST at RTOL, from the start
   state Y0 when not NULL (as given, so that the search does not know it
   is the linear orbit's); 0 on success, the evaluations into *EVALS. */
static int
steady_from (const aj_params *p, aj_stepper st, double rtol, const double y0[AJ_DIM],
             aj_steady *out, aj_stepper *used, unsigned long *evals)
{
  aj_sim_options so;
  aj_steady_options o;
  aj_point_result r;
  aj_sim_options_default (&so);
  so.stepper = st, so.rtol = rtol, so.atol = rtol / 1000;
  aj_steady_options_default (&o, p);
  o.balance = 0;        /* the integration's stepper is tested: no harmonic balance first */
  aj_point *pt = aj_point_alloc (p, &so, &o);
  if (pt == NULL || aj_point_set_params (pt, p))
    {
      aj_point_free (pt);
      return -1;
    }
  int status = aj_point_eval (pt, p->freq, y0, AJ_POINT_STEADY, &r);
  *out = r.steady;
  *used = aj_sim_stepper (aj_point_sim (pt));
  *evals = r.cost.rhs_evals;
  aj_point_free (pt);
  return status;
}

static int
steady_at (const aj_params *p, aj_stepper st, double rtol, aj_steady *out, aj_stepper *used)
{
  unsigned long evals;
  return steady_from (p, st, rtol, NULL, out, used, &evals);
}

/* A drive period much longer than the joint's fastest time scale: the
   automatic stepper takes an implicit one when the period spans more than
   300 (1e-5 / rtol)^(1/4) / max|pole| (rodas4, rtol >= 1e-10) or 5000 /
   max|pole| (bsimp, below), checked against the closed-form |pole| =
   sqrt(k/J) of an underdamped joint; and its steady state, found in one
   period, agrees with rk8pd at rtol 1e-12 to the accuracy asked for
   (1e-3 deg: rtol 8.7e-6). */
static void
stiff_for_the_drive (void)
{
  aj_params p;
  aj_linear lin;
  aj_steady st, ref;
  aj_stepper used;
  aj_params_default (&p);
  aj_linear_at (&p, &lin);
  double rate = sqrt (lin.k / lin.inertia);
  ok (lin.zeta < 1 && fabs (aj_linear_fastest (&lin) - rate) < 1e-12 * rate,
      "fastest rate of the default joint: sqrt(k/J) = %.6g", rate);
  const double rtols[] = { 1e-6, 1e-11 };
  const aj_stepper stiff[] = { AJ_STEPPER_RODAS4, AJ_STEPPER_BSIMP };
  for (int i = 0; i < 2; i++)
    {
      double cycles = rtols[i] >= 1e-10 ? 300 * pow (1e-5 / rtols[i], 0.25) : 5000;
      p.freq = rate / cycles * 1.01;
      steady_at (&p, AJ_STEPPER_AUTO, rtols[i], &st, &used);
      ok (used == AJ_STEPPER_RK8PD, "auto at rtol %g: rk8pd at f = 1.01 max|pole| / %.0f",
          rtols[i], cycles);
      p.freq = rate / cycles / 1.01;
      steady_at (&p, AJ_STEPPER_AUTO, rtols[i], &st, &used);
      ok (used == stiff[i], "auto at rtol %g: %s at f = max|pole| / %.0f / 1.01", rtols[i],
          aj_stepper_names[stiff[i]], cycles);
    }
  const double freqs[] = { 0.01, 0.02 };
  for (int i = 0; i < 2; i++)
    {
      p.freq = freqs[i];
      int s1 = steady_at (&p, AJ_STEPPER_RK8PD, 1e-12, &ref, &used);
      int s2 = steady_at (&p, AJ_STEPPER_AUTO, 1e-3 / DEG / 2, &st, &used);
      double d = fabs (st.p2p - ref.p2p) * DEG;
      ok (s1 == 0 && s2 == 0 && used == AJ_STEPPER_RODAS4 && d < 1e-3 && st.periods == 1,
          "f = %g: auto (rodas4) p2p within 1e-3 deg of rk8pd's (%.2g deg), in %lu period(s)",
          freqs[i], d, st.periods);
      d = fabs (st.h[1].amp - ref.h[1].amp) * DEG;
      ok (d < 1e-3, "f = %g: and amp1 within 1e-3 deg (%.2g)", freqs[i], d);
    }

  /* A slow stiff orbit of Fig. 4A (mu_m 0.1, eta_eff 1000), unevenly
     clipped: each kink of the clip rings the fast mode where the motion
     crosses zero, the period's start among them.  From the linear orbit
     rodas4 holds the state's size there to 10 % of the motion that orbit
     reaches; from the orbit's state at t = 0 given as a bare start, to
     10 % of the motion reached so far (nothing at the start).  Both agree with rk8pd
     at rtol 1e-12 to the accuracy, and the first takes fewer evaluations. */
  aj_params_default (&p);
  p.mu_m = 0.1;
  aj_params_set_eta_eff (&p, 1000);
  const double slow[] = { 0.01, 0.1 };
  aj_response *rs = aj_response_alloc (1024);
  for (int i = 0; i < 2 && rs != NULL; i++)
    {
      double y0[AJ_DIM];
      unsigned long e_hint, e_bare, e_ref;
      aj_steady bare;
      p.freq = slow[i];
      int s0 = aj_response_setup (rs, &p) || aj_response_orbit_start (rs, p.freq, y0);
      int s1 = steady_from (&p, AJ_STEPPER_RK8PD, 1e-12, NULL, &ref, &used, &e_ref);
      int s2 = steady_from (&p, AJ_STEPPER_AUTO, 1e-3 / DEG / 2, NULL, &st, &used, &e_hint);
      int s3 = steady_from (&p, AJ_STEPPER_AUTO, 1e-3 / DEG / 2, y0, &bare, &used, &e_bare);
      double d1 = fabs (st.p2p - ref.p2p) * DEG, d2 = fabs (bare.p2p - ref.p2p) * DEG;
      ok (!s0 && !s1 && !s2 && !s3 && used == AJ_STEPPER_RODAS4 && d1 < 1e-3 && d2 < 1e-3,
          "mu_m 0.1, eta_eff 1000, f = %g: rodas4 from the linear orbit and from a bare start "
          "within 1e-3 deg of rk8pd's (%.2g, %.2g deg)", slow[i], d1, d2);
      ok (e_hint < e_bare, "and from the linear orbit in fewer evaluations (%lu against %lu)",
          e_hint, e_bare);
    }
  aj_response_free (rs);
}

int
main (void)
{
  static const double freqs[] = { 0.1, 0.3, 1, 3, 10, 30, 100 };
  enum { NF = sizeof freqs / sizeof freqs[0] };
  aj_sim_options so;
  aj_params p;
  plan (38);
  resp = aj_response_alloc (4096);
  ws = aj_steady_ws_alloc (256);
  aj_sim_options_default (&so);
  so.rtol = 1e-12, so.atol = 1e-16;

  for (int set = 0; set < 4; set++)
    {
      const char *names[] = { "default", "eta_a 10, eta_p 100", "J 1", "mu_m 10, eta_eff 1000" };
      double worst_amp = 0, worst_phase = 0, worst_dc = 0, worst_amp2 = 0, worst_halved = 0;
      int failures = 0;
      for (int i = 0; i < NF; i++)
        {
          aj_params_default (&p);
          if (set == 1)
            p.eta_fl = p.eta_ext = 10, p.eta_p = 100;
          if (set == 2)
            p.inertia = 1;
          if (set == 3)
            {
              p.mu_m = 10;
              aj_params_set_eta_eff (&p, 1000);
            }
          p.freq = freqs[i];
          p.amplitude = 0.01;
          errors e, eh;
          failures += compare (&p, &so, &e) != 0;
          p.amplitude = 0.005;
          failures += compare (&p, &so, &eh) != 0;
          worst_amp = fmax (worst_amp, e.amp1);
          worst_phase = fmax (worst_phase, e.phase1);
          worst_dc = fmax (worst_dc, e.dc);
          worst_amp2 = fmax (worst_amp2, e.amp2);
          worst_halved = fmax (worst_halved, eh.amp1);
        }
      ok (failures == 0, "%s: every steady state found", names[set]);
      ok (worst_amp < 0.01, "%s: amp1 within 1%% of linear, f 0.1..100 (worst %.3g)", names[set], worst_amp);
      ok (worst_phase < 0.5, "%s: phase1 within 0.5 deg (worst %.3g deg)", names[set], worst_phase);
      /* Halving a at least halves the worst error (it is O(a^2) for these
         sets, so about a quarter). */
      ok (worst_halved <= 0.6 * worst_amp, "%s: error shrinks with a (a/2 gives %.3g of it)",
          names[set], worst_halved / worst_amp);
      if (set == 3)
        {
          ok (worst_dc < 0.02, "%s: DC within 2%% of the multi-harmonic prediction (worst %.3g)",
              names[set], worst_dc);
          ok (worst_amp2 < 0.02, "%s: 2nd harmonic within 2%% (worst %.3g)", names[set], worst_amp2);
        }
    }

  /* asymjoint(7) section 9: the nonlinear response at the defaults. */
  aj_params_default (&p);
  aj_steady_options o;
  aj_steady st;
  aj_steady_options_default (&o, &p);
  aj_sim *s = aj_sim_alloc (&p, &so);
  double y0[2] = { p.theta_rest, 0 };
  aj_sim_reset (s, 0, y0);
  aj_steady_state (s, ws, &o, &st);
  is_double (st.p2p * DEG, 28.9853, 5e-5, "worked example: p2p 28.9853 deg");
  is_double (st.h[1].amp * DEG, 14.4527, 5e-5, "worked example: amp1 14.4527 deg");
  is_double (st.h[1].phase * DEG, -0.5435, 5e-5, "worked example: phase1 -0.5435 deg");
  is_double (st.thd, 0.00274, 5e-6, "worked example: THD 0.00274");
  aj_sim_free (s);

  /* Every stepper, at tight tolerance, gives the same p2p. */
  const aj_stepper steppers[] = { AJ_STEPPER_RKF45, AJ_STEPPER_RKCK, AJ_STEPPER_RK4IMP, AJ_STEPPER_MSBDF };
  double ref = st.p2p * DEG, worst = 0;
  for (int i = 0; i < 4; i++)
    {
      aj_sim_options si = so;
      si.stepper = steppers[i], si.rtol = 1e-12, si.atol = 1e-14;
      s = aj_sim_alloc (&p, &si);
      aj_sim_reset (s, 0, y0);
      int status = aj_steady_state (s, ws, &o, &st);
      aj_sim_free (s);
      double d = status ? INFINITY : fabs (st.p2p * DEG - ref);
      worst = fmax (worst, d);
      if (d > 1e-6)
        diag ("%s: p2p %.12g vs %.12g", aj_stepper_names[steppers[i]], st.p2p * DEG, ref);
    }
  ok (worst < 1e-6, "rkf45, rkck, rk4imp, msbdf agree with rk8pd on p2p to 1e-6 deg (worst %g)", worst);

  /* A run capped below the transient reports non-convergence. */
  p.freq = 100;
  o.freq = 100;
  o.max_periods = 5;
  o.method = AJ_STEADY_INTEGRATE;
  s = aj_sim_alloc (&p, &so);
  aj_sim_reset (s, 0, y0);
  ok (aj_steady_state (s, ws, &o, &st) == AJ_ENOCONVERGE, "capped at 5 periods at f = 100: AJ_ENOCONVERGE");
  o.max_periods = 20000;
  aj_sim_reset (s, 0, y0);
  int status = aj_steady_state (s, ws, &o, &st);
  ok (status == AJ_OK && st.periods > 5, "uncapped it converges (after %lu periods)", st.periods);
  aj_sim_free (s);

  stiff_for_the_drive ();
  aj_response_free (resp);
  aj_steady_ws_free (ws);
  return exit_status ();
}
