/* t-hb: harmonic balance against independent derivations.  The analytic
   Jacobian against central differences of the residual; the orbit against
   shooting (a second method: time integration at rtol 1e-12 with its own
   monodromy) on the default joint at f = 0.01, 1, 10, 20, p2p, harmonics
   and Floquet multipliers; the small-amplitude limit against the linear
   prediction; the undriven joint, exact with one harmonic; Newton's steps
   from the linear start and its quadratic convergence; more accuracy,
   more harmonics, and the error within the accuracy; an unstable orbit
   flagged as shooting flags it; the automatic method taking it, or
   falling back to the search without it; the error codes; warm starts, on
   the orbit given where two coexist. */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include "asymjoint.h"
#include "tap.h"
#include "multipliers.h"

#define DEG (180 / M_PI)

static aj_hb *hb;

/* Shooting's steady state (rtol 1e-12 unless RTOL) from the linear orbit. */
static int
shoot (const aj_params *p, double rtol, aj_steady *out)
{
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = rtol, so.atol = rtol / 1000;
  aj_steady_options o;
  aj_steady_options_default (&o, p);
  o.method = AJ_STEADY_SHOOTING, o.tol = 1e-12;
  aj_point *pt = aj_point_alloc (p, &so, &o);
  aj_point_result r;
  int status = pt == NULL ? GSL_ENOMEM : aj_point_set_params (pt, p);
  if (!status)
    status = aj_point_eval (pt, p->freq, NULL, AJ_POINT_STEADY, &r);
  if (status == AJ_OK || status == AJ_EUNSTABLE)   /* an unstable orbit is compared too */
    *out = r.steady, status = AJ_OK;
  aj_point_free (pt);
  return status;
}

/* The automatic method's steady state from the linear orbit, as the
   tools take it, at --accuracy 1e-3 deg (rtol half of it in radians), with
   or without harmonic balance first (BALANCE), its Newton started from
   the harmonics FROM when not NULL; *EVALS its cost. */
static int
auto_from (const aj_params *p, int balance, const aj_harmonic *from, aj_steady *out,
           unsigned long *evals)
{
  aj_sim_options so;
  aj_sim_options_default (&so);
  so.rtol = 1e-3 / DEG / 2, so.atol = so.rtol / 1000;
  aj_steady_options o;
  aj_steady_options_default (&o, p);
  o.balance = balance;
  o.hb_start = from;
  aj_point *pt = aj_point_alloc (p, &so, &o);
  aj_point_result r;
  int status = pt == NULL ? GSL_ENOMEM : aj_point_set_params (pt, p);
  if (!status)
    status = aj_point_eval (pt, p->freq, NULL, AJ_POINT_STEADY, &r);
  *out = r.steady;
  *evals = r.cost.rhs_evals;
  aj_point_free (pt);
  return status;
}

static int
auto_at (const aj_params *p, int balance, aj_steady *out, unsigned long *evals)
{
  return auto_from (p, balance, NULL, out, evals);
}

static int
hb_at (const aj_params *p, double accuracy, aj_steady *out, aj_hb_info *info)
{
  aj_hb_options o;
  aj_steady_options so;
  aj_hb_options_default (&o);
  o.accuracy = accuracy;
  aj_steady_options_default (&so, p);
  return aj_hb_steady (hb, p, &o, &so, out, info);
}

/* The Jacobian against central differences at a series that is not the
   orbit (the linear solution's shape, scaled, so that every term acts). */
static double
jacobian_error (const aj_params *p, size_t h)
{
  size_t m = 2 * h + 1;
  double *x = calloc (m, sizeof *x), *r = malloc (m * sizeof *r), *rp = malloc (m * sizeof *rp);
  double *rm = malloc (m * sizeof *rm), *jac = malloc (m * m * sizeof *jac);
  x[0] = p->theta_rest + 0.05;
  for (size_t k = 1; k <= h; k++)
    x[2 * k - 1] = 0.3 / (double) (k * k), x[2 * k] = -0.2 / (double) (k * k * k);
  aj_hb_residual (hb, p, h, x, r, jac);
  double worst = 0, scale = 0;
  for (size_t i = 0; i < m * m; i++)
    scale = fmax (scale, fabs (jac[i]));
  for (size_t c = 0; c < m; c++)
    {
      /* central differences: error d^2 R''' / 6 ~ 1e-12 of R's scale,
         rounding eps R / d ~ 1e-10 of it */
      double d = 1e-6, keep = x[c];
      x[c] = keep + d;
      aj_hb_residual (hb, p, h, x, rp, NULL);
      x[c] = keep - d;
      aj_hb_residual (hb, p, h, x, rm, NULL);
      x[c] = keep;
      for (size_t i = 0; i < m; i++)
        worst = fmax (worst, fabs ((rp[i] - rm[i]) / (2 * d) - jac[i * m + c]));
    }
  free (x), free (r), free (rp), free (rm), free (jac);
  return worst / scale;
}

int
main (void)
{
  gsl_set_error_handler_off ();
  plan (49);
  hb = aj_hb_alloc (AJ_HB_MAX_HARMONICS);
  ok (hb != NULL, "workspace for %d harmonics", AJ_HB_MAX_HARMONICS);
  aj_params p;
  aj_steady st, sh;
  aj_hb_info info;

  /* The Jacobian: the default joint, and a gated asymmetric one whose
     drive clips (every branch of the torque's derivatives). */
  aj_params_default (&p);
  p.freq = 3.7;
  double e1 = jacobian_error (&p, 9);
  p.gating = AJ_GATING_ACTIVATION, p.mu_m = 3.1, p.op_fl = 0.23, p.op_ext = 0.41, p.amplitude = 0.7;
  p.geometry = AJ_GEOMETRY_PRINTED, p.gravity = AJ_GRAVITY_PRINTED;
  double e2 = jacobian_error (&p, 9);
  /* 1e-7 of the largest entry: ten times the rounding of the differences */
  ok (e1 < 1e-7 && e2 < 1e-7, "analytic Jacobian = central differences (%.2g, %.2g of its scale)", e1, e2);

  /* Against shooting on the default joint at accuracy 1e-8 rad: HB's p2p
     within 2 accuracy (theta within it everywhere), shooting's own error
     at rtol 1e-12 ~1e-11 rad; multipliers within 1e-6 (the bar;
     both are far closer). */
  const double freqs[] = { 0.01, 1, 10, 20 };
  double acc = 1e-8;
  for (int i = 0; i < 4; i++)
    {
      aj_params_default (&p);
      p.freq = freqs[i];
      int s1 = hb_at (&p, acc, &st, &info), s2 = shoot (&p, 1e-12, &sh);
      ok (s1 == AJ_OK && s2 == AJ_OK && !st.unstable && !sh.unstable,
          "f = %g: HB (H %zu, N %zu, %u Newton steps, %lu torque evaluations) and shooting find a stable orbit",
          freqs[i], info.nharm, info.samples, info.newton, info.evals);
      double dp = fabs (st.p2p - sh.p2p), dh = fabs (st.h[1].amp - sh.h[1].amp)
                  + fabs (st.h[1].amp * remainder (st.h[1].phase - sh.h[1].phase, 2 * M_PI))
                  + fabs (st.h[3].amp - sh.h[3].amp) + fabs (st.bias - sh.bias);
      ok (dp <= 2 * acc + 1e-10 && dh <= 2 * acc + 1e-10,
          "f = %g: p2p %.10f deg within %.1g deg of shooting's; amp1, phase1, amp3, bias too (%.1g rad)",
          freqs[i], st.p2p * DEG, dp * DEG, dh);
      double gap = multiplier_gap (st.floquet, sh.floquet);
      ok (gap < 1e-6, "f = %g: Floquet multipliers (|mu| %.6g) within %.1g of shooting's monodromy",
          freqs[i], st.floquet_max, gap);
      if (i != 1)
        continue;
      /* The multipliers of a solved orbit reuse the torque's derivatives
         its last evaluations left at the samples (the aliasing check's
         2 N): at f = 1 the two passes that settle them need no new torque,
         and their trace is shooting's (within the 1e-6 above). */
      aj_hb_options ho;
      aj_hb_options_default (&ho);
      ho.accuracy = acc;
      double mono[4];
      unsigned long fev = 1;
      int fs = aj_hb_solve (hb, &p, &ho, &info);
      if (fs == AJ_OK)
        fs = aj_hb_floquet (hb, mono, &fev);
      double tr = GSL_REAL (sh.floquet[0]) + GSL_REAL (sh.floquet[1]);
      ok (fs == AJ_OK && fev == 0 && fabs (mono[0] + mono[3] - tr) < 1e-6,
          "f = 1: the multipliers of a solved orbit take %lu new torque evaluations (0), trace %.6g as shooting's %.6g",
          fev, mono[0] + mono[3], tr);
    }

  /* A drive that clips unevenly (mu_m 3.1): kinks, harmonics that decay
     as a power, and aliasing at 4 samples a harmonic (which left p2p off
     by 3 accuracies before the samples were checked): within 2 accuracy. */
  aj_params_default (&p);
  p.freq = 5, p.mu_m = 3.1;
  aj_params_set_eta_eff (&p, 1000);
  {
    acc = 1.7e-5;               /* --accuracy 1e-3 deg */
    int s1 = hb_at (&p, acc, &st, &info), s2 = shoot (&p, 1e-12, &sh);
    ok (s1 == AJ_OK && s2 == AJ_OK && fabs (st.p2p - sh.p2p) <= 2 * acc,
        "mu_m 3.1, f = 5: p2p within %.2g of shooting's (H %zu, N %zu; 2 accuracy allowed)",
        fabs (st.p2p - sh.p2p) / acc, info.nharm, info.samples);
  }

  /* Through aj_steady_state: the same orbit, the simulation left on it. */
  aj_params_default (&p);
  p.freq = 1;
  {
    aj_sim_options so;
    aj_sim_options_default (&so);
    so.rtol = 1e-9;
    aj_sim *s = aj_sim_alloc (&p, &so);
    aj_steady_ws *w = aj_steady_ws_alloc (256);
    aj_steady_options o;
    aj_steady_options_default (&o, &p);
    o.method = AJ_STEADY_HB;
    double y0[2] = { p.theta_rest, 0 }, y1[2], y2[2];
    aj_sim_reset (s, 0, y0);
    aj_sim_run (s, 0.3, NULL, NULL);     /* anywhere: HB starts from the linear solution */
    aj_sim_reset (s, 0.3, y0);
    int status = aj_steady_state (s, w, &o, &st);
    aj_sim_state (s, y1);
    aj_sim_stats cost;
    aj_sim_stats_get (s, &cost);
    ok (status == AJ_OK && st.t0 == 0.3 && y1[0] == st.y0[0] && y1[1] == st.y0[1]
        && st.periods == 0 && cost.rhs_evals > 0,
        "aj_steady_state with method hb: the simulation is on the orbit at its time (%lu evaluations counted)",
        cost.rhs_evals);
    /* One period integrated from there closes on itself to the accuracy. */
    aj_sim_run (s, 1.3, NULL, NULL);
    aj_sim_state (s, y2);
    ok (fabs (y2[0] - y1[0]) < 1e-7 && fabs (y2[1] - y1[1]) < 1e-7 * 2 * M_PI * 30,
        "integrating one period from the HB state returns to it (%.1g rad)", fabs (y2[0] - y1[0]));
    double ref = st.p2p;
    hb_at (&p, 2e-9, &sh, NULL);
    /* rtol 1e-9 asks theta within 1e-9: p2p within 2e-9, plus the other's 4e-9 */
    ok (fabs (ref - sh.p2p) < 6e-9, "its accuracy is the simulation's rtol (p2p off by %.1g rad)",
        fabs (ref - sh.p2p));
    aj_steady_ws_free (w);
    aj_sim_free (s);
  }

  /* Small amplitude: the fundamental tends to the linear prediction, the
     error at least halving with a (O(a) at worst; the quadratic terms of
     the asymmetric joint reach the fundamental only at second order, so
     both joints show O(a^2), which the symmetric one is checked for). */
  {
    aj_response *r = aj_response_alloc (AJ_RESPONSE_SAMPLES);
    double err[3][2];
    for (int sym = 0; sym < 2; sym++)
      for (int i = 0; i < 3; i++)
        {
          aj_harmonic lin[4];
          aj_response_point lp;
          aj_params_default (&p);
          p.freq = 2.3, p.mu_m = sym ? 1 : 3.1, p.amplitude = 0.02 / (1 << i);
          aj_response_setup (r, &p);
          aj_response_eval (r, p.freq, 3, lin, &lp);
          /* theta within 1e-4 a (the asymmetric drive's kinks need many
             harmonics for more); the fundamental is far closer */
          if (hb_at (&p, 1e-4 * p.amplitude, &st, NULL))
            st.h[1].amp = st.h[1].phase = NAN;
          err[i][sym] = gsl_complex_abs (gsl_complex_sub (
                          gsl_complex_polar (st.h[1].amp, st.h[1].phase),
                          gsl_complex_polar (lin[1].amp, lin[1].phase))) / lin[1].amp;
        }
    ok (err[2][0] < 0.6 * err[1][0] && err[1][0] < 0.6 * err[0][0] && err[2][0] < 0.01,
        "asymmetric joint: fundamental -> linear as a -> 0, at least as a (%.2g, %.2g, %.2g at a = 0.02, 0.01, 0.005)",
        err[0][0], err[1][0], err[2][0]);
    ok (err[2][1] < 0.3 * err[1][1] && err[1][1] < 0.3 * err[0][1],
        "symmetric joint: O(a^2) (%.2g, %.2g, %.2g)", err[0][1], err[1][1], err[2][1]);
    aj_response_free (r);
  }

  /* The model has no driven linear case (every drive acts through the
     muscles' geometry); with the muscles off (mu_j 0) the orbit is the
     rest angle, T = 0 there exactly: one harmonic, no motion. */
  aj_params_default (&p);
  p.mu_j = 0;
  {
    aj_hb_options o;
    aj_steady_options so;
    aj_hb_options_default (&o);
    aj_steady_options_default (&so, &p);
    int status = aj_hb_steady (hb, &p, &o, &so, &st, &info);
    ok (status == AJ_OK && info.nharm == 1 && info.newton <= 1,
        "mu_j 0: one harmonic (H %zu), %u Newton step", info.nharm, info.newton);
    ok (fabs (st.mean - p.theta_rest) < 1e-15 && st.p2p < 1e-15 && st.h[1].amp < 1e-15,
        "and the orbit is theta_rest exactly (mean off by %.1g, p2p %.1g)", st.mean - p.theta_rest, st.p2p);
  }

  /* Newton from the linear start: few steps, and quadratic (on the
     residual norms of its own iteration at a fixed 12 harmonics). */
  {
    unsigned worst = 0;
    for (int i = 0; i < 4; i++)
      {
        aj_params_default (&p);
        p.freq = freqs[i];
        hb_at (&p, 1.7e-5, &st, &info);   /* --accuracy 1e-3 deg */
        diag ("accuracy 1.7e-5 rad, f = %g: H %zu, N %zu, %u levels, %u Newton steps, %lu torque evaluations",
              freqs[i], info.nharm, info.samples, info.levels, info.newton, info.evals);
        if (freqs[i] <= 10 && info.newton > worst)
          worst = info.newton;
      }
    ok (worst <= 6, "up to f = 10, at most %u Newton steps from the linear start (6 allowed)", worst);

    aj_params_default (&p);
    p.freq = 1.3, p.mu_m = 2.2;
    size_t h = 12, m = 2 * h + 1;
    double x[25], r[25], jac[625], norms[6];
    aj_harmonic lin[13];
    aj_response *resp = aj_response_alloc (AJ_RESPONSE_SAMPLES);
    aj_response_point lp;
    aj_response_setup (resp, &p);
    aj_response_eval (resp, p.freq, h, lin, &lp);
    x[0] = aj_response_linear (resp)->theta_star + lin[0].cos_coef;
    for (size_t k = 1; k <= h; k++)
      x[2 * k - 1] = lin[k].cos_coef, x[2 * k] = lin[k].sin_coef;
    aj_response_free (resp);
    gsl_permutation *perm = gsl_permutation_alloc (m);
    gsl_vector *dx = gsl_vector_alloc (m);
    for (int it = 0; it < 6; it++)
      {
        int sign;
        aj_hb_residual (hb, &p, h, x, r, jac);
        double n2 = 0;
        for (size_t i = 0; i < m; i++)
          n2 += r[i] * r[i];
        norms[it] = sqrt (n2);
        gsl_matrix_view a = gsl_matrix_view_array (jac, m, m);
        gsl_vector_view rv = gsl_vector_view_array (r, m);
        gsl_linalg_LU_decomp (&a.matrix, perm, &sign);
        gsl_linalg_LU_solve (&a.matrix, perm, &rv.vector, dx);
        for (size_t i = 0; i < m; i++)
          x[i] -= gsl_vector_get (dx, i);
      }
    gsl_permutation_free (perm);
    gsl_vector_free (dx);
    /* quadratic: e_{k+1} <= C e_k^2 with one C for the steps before the
       rounding floor (~1e-12 of the residual's scale) */
    double c1 = norms[1] / (norms[0] * norms[0]), c2 = norms[2] / (norms[1] * norms[1]);
    ok (norms[2] < 1e-3 * norms[1] && c2 < 10 * c1 && norms[3] < 1e-12 * norms[0],
        "Newton is quadratic: residual %.2g, %.2g, %.2g, then %.2g at the rounding floor "
        "(e1/e0^2 %.2g, e2/e1^2 %.2g)", norms[0], norms[1], norms[2], norms[3], c1, c2);
  }

  /* More accuracy, more harmonics; each result within its accuracy of
     the finest (2 accuracy on p2p: theta within it everywhere). */
  aj_params_default (&p);
  p.freq = 20;
  {
    const double accs[] = { 1e-3, 1e-5, 1e-7, 1e-9, 1e-11 };
    size_t harm[5];
    double p2p[5], worst = 0;
    aj_steady fine;
    hb_at (&p, 1e-13, &fine, NULL);
    int monotone = 1;
    for (int i = 0; i < 5; i++)
      {
        hb_at (&p, accs[i], &st, &info);
        harm[i] = info.nharm, p2p[i] = st.p2p;
        monotone &= i == 0 || harm[i] >= harm[i - 1];
        worst = fmax (worst, fabs (p2p[i] - fine.p2p) / (2 * accs[i]));
      }
    ok (monotone && harm[4] > harm[0], "f = 20: harmonics %zu, %zu, %zu, %zu, %zu at accuracy 1e-3 .. 1e-11",
        harm[0], harm[1], harm[2], harm[3], harm[4]);
    ok (worst <= 1, "and p2p within 2 accuracy of accuracy 1e-13's (worst %.2g of it)", worst);
  }

  /* An unstable orbit (the gated joint at f = 14, parametric resonance):
     HB finds one from the linear start and flags it; shooting started on
     HB's state converges to the same orbit with the same multipliers. */
  aj_params_default (&p);
  p.gating = AJ_GATING_ACTIVATION, p.freq = 14;
  {
    int s1 = hb_at (&p, 1e-6, &st, &info);
    aj_sim_options so;
    aj_sim_options_default (&so);
    so.rtol = 1e-11, so.atol = 1e-14;
    aj_sim *s = aj_sim_alloc (&p, &so);
    aj_steady_ws *w = aj_steady_ws_alloc (256);
    aj_steady_options o;
    aj_steady_options_default (&o, &p);
    o.method = AJ_STEADY_SHOOTING, o.tol = 1e-12;
    aj_sim_reset (s, 0, st.y0);
    int s2 = aj_steady_state (s, w, &o, &sh);
    aj_steady_ws_free (w);
    aj_sim_free (s);
    ok (s1 == AJ_OK && s2 == AJ_OK && st.unstable && sh.unstable && sh.newton <= 3,
        "gated joint at f = 14: HB's orbit (H %zu) is unstable, |mu| %.6g; shooting from it: %.6g in %u steps",
        info.nharm, st.floquet_max, sh.floquet_max, sh.newton);
    /* theta within 1e-6 rad: p2p within 2e-6; the multipliers move with
       the orbit by about |d mu / d theta| 1e-6, of order |mu| 1e-6 x 100 */
    double gap = multiplier_gap (st.floquet, sh.floquet);
    ok (fabs (st.p2p - sh.p2p) < 2e-6 && gap < 1e-3 * st.floquet_max,
        "the same orbit (p2p off by %.1g rad), the same multipliers (%.1g)", fabs (st.p2p - sh.p2p), gap);
  }

  /* The automatic method: harmonic balance where it is taken (nothing
     integrated), the search without it where it falls back, bit for bit,
     and within the accuracy of shooting at rtol 1e-12 of the same
     attractor either way.  The default joint at f = 0.01, 1, 10 is
     smooth; mu_m = 3 clips unevenly (the linear solution's tail alone
     needs more harmonics than the trial allows), activation gating puts
     kinks in the state (never tried); at mu_m 0.0705, eta_eff 1000, f =
     22.57 (Fig. 4A's resonance) harmonic balance finds a stable orbit far
     from the linear one that the integration from the linear orbit never
     reaches (it leaves the joint's range): auto reports what integration
     does. */
  {
    static const struct { double mu_m, eta_eff, freq; int gated, taken; } cases[] = {
      { 1, 0, 0.01, 0, 1 }, { 1, 0, 1, 0, 1 }, { 1, 0, 10, 0, 1 },
      { 3, 0, 1, 0, 0 }, { 3, 0, 10, 0, 0 }, { 3, 0, 1, 1, 0 },
      { 0.070548, 1000, 22.5702, 0, 0 },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
      {
        aj_params q;
        aj_params_default (&q);
        q.mu_m = cases[i].mu_m, q.freq = cases[i].freq;
        if (cases[i].eta_eff > 0)
          aj_params_set_eta_eff (&q, cases[i].eta_eff);
        if (cases[i].gated)
          q.gating = AJ_GATING_ACTIVATION;
        aj_steady a, b, ref;
        unsigned long ea, eb;
        int sa = auto_at (&q, 1, &a, &ea), sb = auto_at (&q, 0, &b, &eb);
        char what[80];
        snprintf (what, sizeof what, "mu_m %g%s f %g", q.mu_m, cases[i].gated ? " gated" : "", q.freq);
        if (cases[i].taken)
          {
            int sr = shoot (&q, 1e-12, &ref);
            double d = fabs (a.p2p - ref.p2p) * DEG, db = fabs (a.bias - ref.bias) * DEG;
            ok (sa == AJ_OK && sr == AJ_OK && a.periods == 0 && !a.unstable && d < 1e-3 && db < 1e-3
                && ea < eb,
                "auto, %s: harmonic balance (0 periods, %lu evaluations, fewer than the %lu without it), "
                "p2p %.3g and bias %.3g deg off shooting's", what, ea, eb, d, db);
          }
        else
          {
            /* the fallback is the search without the trial: the same
               result to the bit, or the same failure */
            int same = sa == sb && (sa != AJ_OK || (a.p2p == b.p2p && a.bias == b.bias
                                                    && a.periods == b.periods && a.periods > 0));
            if (sa == AJ_OK)
              {
                int sr = shoot (&q, 1e-12, &ref);
                double d = fabs (a.p2p - ref.p2p) * DEG;
                /* the trial's budget: 1,500 evaluations, and the Newton
                   step under way when it ran out (12 trial points of at
                   most 128 samples) */
                ok (same && sr == AJ_OK && d < 1e-3 && ea - eb <= 1500 + 12 * 128,
                    "auto, %s: falls back (%lu periods, %lu evaluations of which %lu the trial's), "
                    "p2p %.3g deg off shooting's", what, a.periods, ea, ea - eb, d);
              }
            else
              {
                aj_steady h;
                int s_hb = hb_at (&q, 1e-3 / DEG / 2, &h, &info);
                ok (same && s_hb == AJ_OK && !h.unstable && sa == AJ_ELEAVES,
                    "auto, %s: harmonic balance's stable orbit (p2p %.4g deg) is not taken; "
                    "the integration leaves the range, as without the trial", what, h.p2p * DEG);
              }
          }
      }
  }

  /* The trial finding an unstable orbit: Newton started on the middle,
     unstable orbit of the fold (f = 15.5, between the branch point and
     the fold, where two stable orbits coexist; from the continuation)
     stays on it; auto falls back to the search from the linear orbit, to
     the bit the search without the trial, and reports its stable
     attractor. */
  {
    aj_params q;
    aj_params_default (&q);
    aj_cont_options co;
    aj_cont_options_default (&co);
    co.min = 15.4, co.max = 16.5, co.accuracy = 1e-3 / DEG / 2, co.branch_switch = 0;
    aj_steady_options mo;
    aj_steady_options_default (&mo, &q);
    aj_cont *c = aj_cont_alloc (16);
    int sc = c == NULL ? GSL_ENOMEM : aj_cont_run (c, &q, &co, &mo);
    const aj_cont_point *mid = NULL;
    for (size_t i = 0; sc == AJ_OK && i < aj_cont_count (c) && mid == NULL; i++)
      {
        const aj_cont_point *cp = aj_cont_get (c, i);
        if (!cp->stable && cp->event == AJ_EVENT_NONE && fabs (cp->value - 15.5) < 0.1)
          mid = cp;
      }
    aj_steady a = { 0 }, b = { 0 }, h = { 0 };
    unsigned long ea = 0, eb = 0;
    int sh_ = GSL_FAILURE, sa = GSL_FAILURE, sb = GSL_FAILURE;
    if (mid != NULL)
      {
        q.freq = mid->value;
        aj_hb_options ho;
        aj_hb_options_default (&ho);
        ho.accuracy = 1e-3 / DEG / 2;
        aj_steady_options ms = mo;
        ms.hb_start = mid->steady.h;
        sh_ = aj_hb_steady (hb, &q, &ho, &ms, &h, &info);
        sa = auto_from (&q, 1, mid->steady.h, &a, &ea);
        sb = auto_from (&q, 0, mid->steady.h, &b, &eb);
      }
    ok (mid != NULL && sh_ == AJ_OK && h.unstable && fabs (h.p2p - mid->steady.p2p) * DEG < 1e-3
        && sa == AJ_OK && sb == AJ_OK && !a.unstable && a.p2p == b.p2p && a.bias == b.bias
        && a.periods == b.periods && a.periods > 0 && ea > eb && fabs (a.p2p - h.p2p) * DEG > 1,
        "f = %.4g: from the unstable orbit (p2p %.4g deg) harmonic balance stays on it; auto falls back "
        "to the search without the trial, to the bit (p2p %.4g deg, %lu periods, %lu evaluations of "
        "which %lu the trial's)", q.freq, h.p2p * DEG, a.p2p * DEG, a.periods, ea, ea - eb);
    aj_cont_free (c);
  }

  /* Errors. */
  aj_params_default (&p);
  {
    aj_hb_options o;
    aj_hb_options_default (&o);
    o.accuracy = 1e-12, o.hmax = 3;
    ok (aj_hb_solve (hb, &p, &o, &info) == AJ_ENOBALANCE && info.nharm == 3,
        "AJ_ENOBALANCE when the accuracy needs more than hmax harmonics");
    double y[2];
    ok (aj_hb_state (hb, 0, y) == GSL_EINVAL, "no state after a failed solve");
    o.accuracy = 0;
    ok (aj_hb_solve (hb, &p, &o, NULL) == GSL_EINVAL, "accuracy 0 is GSL_EINVAL");
    aj_hb_options_default (&o);
    o.hmin = 5, o.hmax = 4;
    ok (aj_hb_solve (hb, &p, &o, NULL) == GSL_EINVAL, "hmin above hmax is GSL_EINVAL");
    aj_hb_options_default (&o);
    p.inertia = -1;
    ok (aj_hb_solve (hb, &p, &o, NULL) == GSL_EDOM, "bad parameters are GSL_EDOM");
    p.inertia = 0.1;
    double x[3] = { 0 }, r[3];
    ok (aj_hb_residual (hb, &p, 0, x, r, NULL) == GSL_EINVAL
        && aj_hb_residual (hb, &p, AJ_HB_MAX_HARMONICS + 1, x, r, NULL) == GSL_EINVAL,
        "residual: 0 or too many harmonics are GSL_EINVAL");
    ok (aj_hb_alloc (0) == NULL, "no workspace for 0 harmonics");
    aj_hb_free (NULL);
  }
  /* HB needs the model: a foreign system is GSL_EINVAL. */
  {
    gsl_odeiv2_system sys = { aj_model_rhs, aj_model_jacobian, 2, &p };
    aj_sim_options so;
    aj_sim_options_default (&so);
    aj_sim *s = aj_sim_alloc_system (&sys, &so);
    aj_steady_ws *w = aj_steady_ws_alloc (256);
    aj_steady_options o;
    aj_steady_options_default (&o, &p);
    o.method = AJ_STEADY_HB;
    ok (aj_steady_state (s, w, &o, &st) == GSL_EINVAL, "method hb on a foreign system is GSL_EINVAL");
    aj_steady_ws_free (w);
    aj_sim_free (s);
  }
  /* Warm starts.  From its own orbit's series Newton takes one step, at
     the orbit's harmonic count, and stays on it (the step is below a
     hundredth of the accuracy).  On the band where two stable orbits
     coexist (the default joint at a = 1, f = 15, drive phase 0.4 rad), the
     linear start finds the small orbit and the large one's harmonics
     (shooting's, followed down from f = 20 on the large branch, rtol
     1e-10, 8 harmonics) start Newton on the large one: shooting's p2p and
     multipliers to the accuracies of both (1e-9 rad asked of HB, 1e-10
     rtol of shooting: p2p within 2e-9 rad; multipliers within 1e-6, the
     issue's HB-shooting target). */
  {
    aj_params q;
    aj_params_default (&q);
    q.amplitude = 1, q.freq = 15, q.phase = 0.4;
    aj_hb_options o;
    aj_hb_options_default (&o);
    o.accuracy = 1e-9;
    aj_hb_info i1, i2;
    int s1 = aj_hb_solve (hb, &q, &o, &i1);
    size_t h = i1.nharm;
    double x[2 * AJ_HB_MAX_HARMONICS + 1], y[2 * AJ_HB_MAX_HARMONICS + 1];
    aj_harmonic hh[AJ_HB_MAX_HARMONICS + 1];
    aj_hb_harmonics (hb, h, hh);
    x[0] = hh[0].cos_coef;
    for (size_t k = 1; k <= h; k++)
      x[2 * k - 1] = hh[k].cos_coef, x[2 * k] = hh[k].sin_coef;
    o.start = x, o.start_nharm = h;
    int s2 = aj_hb_solve (hb, &q, &o, &i2);
    aj_hb_harmonics (hb, h, hh);
    double moved = 0;
    for (size_t k = 0; k <= h; k++)
      moved = fmax (moved, fmax (fabs (hh[k].cos_coef - x[k ? 2 * k - 1 : 0]),
                                 k ? fabs (hh[k].sin_coef - x[2 * k]) : 0));
    ok (s1 == 0 && s2 == 0 && i2.newton == 1 && i2.levels == 1 && i2.nharm == h
        && moved <= 1e-2 * o.accuracy,
        "started from its own orbit (H %zu): %u Newton step, the series moved by %.1e rad", h,
        i2.newton, moved);
    o.start_nharm = 0;
    int s3 = aj_hb_solve (hb, &q, &o, NULL);
    o.start_nharm = h;
    y[0] = NAN;
    o.start = y;
    ok (s3 == GSL_EINVAL && aj_hb_solve (hb, &q, &o, NULL) == GSL_EINVAL,
        "a start of 0 harmonics, or not finite, is GSL_EINVAL");

    aj_sim_options sim;
    aj_sim_options_default (&sim);
    sim.rtol = 1e-10, sim.atol = 1e-13;
    aj_steady_options so;
    aj_steady_options_default (&so, &q);
    so.method = AJ_STEADY_SHOOTING, so.tol = 1e-11;
    aj_point *pt = aj_point_alloc (&q, &sim, &so);
    aj_point_result r;
    static const double down[] = { 20, 18, 16.5, 15 };
    int sd = pt == NULL ? GSL_ENOMEM : aj_point_set_params (pt, &q);
    for (size_t i = 0; i < 4 && !sd; i++)
      sd = aj_point_eval (pt, down[i], NULL, AJ_POINT_STEADY | AJ_POINT_FOLLOW, &r);
    aj_steady cold, warm;
    aj_hb_options_default (&o);
    o.accuracy = 1e-9;
    so.freq = q.freq;
    int sc = aj_hb_steady (hb, &q, &o, &so, &cold, NULL);
    so.hb_start = r.steady.h;
    int sw = aj_hb_steady (hb, &q, &o, &so, &warm, &i2);
    ok (sd == 0 && sc == 0 && sw == 0 && cold.p2p * DEG < 100 && r.steady.p2p * DEG > 100
        && fabs (warm.p2p - r.steady.p2p) <= 2e-9
        && multiplier_gap (warm.floquet, r.steady.floquet) <= 1e-6 && warm.floquet_max < 1,
        "f 15: from the linear start p2p %.6g deg, from the large orbit's harmonics %.10g deg "
        "(%u Newton steps; shooting %.10g deg), |mu| %.6g", cold.p2p * DEG, warm.p2p * DEG,
        i2.newton, r.steady.p2p * DEG, warm.floquet_max);
    unsigned steps = i2.newton;
    /* The drive at phase 0 moves the same orbit in time by 0.4/w: its
       harmonics relative to sin (n w t) are those above, and relative to
       sin (n (w t + 0.4)) (a reference other than the drive's phase) they
       lag by 0.4 n, since amp sin (n w t + ph) = amp sin (n (w t + 0.4) +
       ph - 0.4 n).  Given so, Newton starts on the large orbit again: the
       same start moved in time, so the same Newton problem (the residual
       commutes with the shift) and its steps, one more allowed for
       rounding (a start lagging by 0.4 n the wrong way takes 10). */
    aj_params q0 = q;
    q0.phase = 0;
    aj_harmonic lag[AJ_MAX_HARMONICS + 1];
    for (size_t k = 0; k <= so.nharm; k++)
      {
        lag[k] = r.steady.h[k];
        if (k > 0)
          lag[k].phase -= 0.4 * (double) k;
      }
    so.hb_start = lag, so.phase = 0.4;
    sw = aj_hb_steady (hb, &q0, &o, &so, &warm, &i2);
    ok (sd == 0 && sw == 0 && fabs (warm.p2p - r.steady.p2p) <= 2e-9 && i2.newton <= steps + 1,
        "drive phase 0, harmonics relative to phase 0.4: the large orbit again (p2p %.10g deg, %u Newton steps)",
        warm.p2p * DEG, i2.newton);
    aj_point_free (pt);
  }
  aj_hb_free (hb);
  return exit_status ();
}
