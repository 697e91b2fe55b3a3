/* t-response: the linear drive response (all harmonics) against closed
   forms: the half-wave rectified sine, the pure fundamental of the
   symmetric drive, P_rigid = a (1 - L_min), quasi-static p2p, regimes,
   the summary's DC gain, bandwidth and resonance, and asymjoint(7)'s worked
   example. */
#include <config.h>
#include <math.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include "asymjoint.h"
#include "tap.h"

#define N 4096
/* Aliasing of a kinked (clipped) waveform in an N-point DFT: coefficients
   fall as 2/(pi n^2), so the error is about (4/pi)(pi^2/6)/N^2 = 1.3e-7. */
#define ALIAS 5e-7

static double
drive_mag (const aj_linear *lin, gsl_complex b, double f)
{
  double w = 2 * M_PI * f;
  return gsl_complex_abs (b) / hypot (lin->k - lin->inertia * w * w, lin->c * w);
}

int
main (void)
{
  aj_params p;
  aj_harmonic h[9], u[9];
  aj_response_point pt;
  aj_summary s;
  plan (48);
  aj_response *r = aj_response_alloc (N);
  ok (isnan (aj_response_rigid_p2p (r)), "P_rigid before any set-up: NaN");
  ok (r != NULL, "workspace allocated");

  /* Asymmetric: u_ext is a half-wave rectified sine a max(s, 0). */
  aj_params_default (&p);
  p.mu_m = 10, p.amplitude = 0.8;
  aj_params_set_eta_eff (&p, 1000);
  ok (aj_response_setup (r, &p) == AJ_OK, "mu_m = 10 set up");
  aj_response_input (r, AJ_EXT, 8, u);
  is_double (u[0].cos_coef, 1 / M_PI, ALIAS, "half-wave DC 1/pi");
  is_double (u[1].sin_coef, 0.5, ALIAS, "half-wave fundamental 1/2 sin");
  is_double (u[1].cos_coef, 0, ALIAS, "no cosine fundamental");
  double e_even = 0, e_odd = 0;
  for (int k = 1; k <= 4; k++)
    {
      e_even = fmax (e_even, fabs (u[2 * k].cos_coef + 2 / (M_PI * (4 * k * k - 1))));
      e_even = fmax (e_even, fabs (u[2 * k].sin_coef));
      if (2 * k + 1 <= 8)
        e_odd = fmax (e_odd, u[2 * k + 1].amp);
    }
  ok (e_even < ALIAS, "even harmonics -2/(pi (4k^2 - 1)) cos (worst %g)", e_even);
  ok (e_odd < ALIAS, "no odd harmonics above the first (worst %g)", e_odd);

  /* theta's DC and 2nd harmonic: H_i(0) U_i[0] and H_i(2jw) U_i[2]. */
  const aj_linear *lin = aj_response_linear (r);
  double f = 1.7, a = 0.8;
  ok (aj_response_eval (r, f, 8, h, &pt) == AJ_OK, "evaluated at f = 1.7");
  double dc = a * (lin->b[AJ_EXT] + lin->b[AJ_FL]) / (M_PI * lin->k);
  is_rel (h[0].cos_coef, dc, 1e-6, "theta DC = a (b_ext + b_fl) / (pi k)");
  is_rel (pt.mean, dc, 1e-6, "mean is the DC");
  gsl_complex x2 = gsl_complex_mul_real (
      gsl_complex_add (aj_linear_h (lin, AJ_FL, 2 * f), aj_linear_h (lin, AJ_EXT, 2 * f)),
      -2 * a / (3 * M_PI));
  is_rel (h[2].cos_coef, GSL_REAL (x2), 1e-6, "2nd harmonic, cos part");
  is_rel (h[2].sin_coef, -GSL_IMAG (x2), 1e-6, "2nd harmonic, sin part");
  ok (h[3].amp < 1e-9 * h[1].amp, "no 3rd harmonic");

  /* Quasi-static p2p of the asymmetric drive: a (b_ext - b_fl) / k. */
  aj_response_eval (r, 1e-4, 0, NULL, &pt);
  is_rel (pt.p2p, a * (lin->b[AJ_EXT] - lin->b[AJ_FL]) / lin->k, 1e-6,
          "quasi-static p2p = a (b_ext - b_fl) / k");

  /* Symmetric: a pure fundamental, magnitude (b_ext - b_fl) / (2 |D|). */
  aj_params_default (&p);
  p.amplitude = 0.63, p.eta_p = 7.1, p.inertia = 0.043;
  p.lmin_fl = p.lmin_ext = 0.37;
  ok (aj_response_setup (r, &p) == AJ_OK, "symmetric set up");
  lin = aj_response_linear (r);
  double worst_mag = 0, worst_phase = 0, worst_p2p = 0, worst_harm = 0;
  for (double fq = 0.01; fq <= 1000; fq *= 1.19)
    {
      aj_response_eval (r, fq, 8, h, &pt);
      double w = 2 * M_PI * fq;
      double want = (lin->b[AJ_EXT] - lin->b[AJ_FL]) / 2 / hypot (lin->k - lin->inertia * w * w, lin->c * w);
      double phase = -atan2 (lin->c * w, lin->k - lin->inertia * w * w);
      worst_mag = fmax (worst_mag, fabs (pt.mag - want) / want);
      worst_phase = fmax (worst_phase, fabs (remainder (pt.phase - phase, 2 * M_PI)));
      worst_p2p = fmax (worst_p2p, fabs (pt.p2p - 2 * 0.63 * want) / (2 * 0.63 * want));
      for (int n = 0; n <= 8; n++)
        if (n != 1)
          worst_harm = fmax (worst_harm, h[n].amp / h[1].amp);
    }
  ok (worst_mag < 1e-6, "symmetric |theta_1|/a = (b_ext - b_fl) / 2|D|, 0.01..1000 (worst %g)", worst_mag);
  ok (worst_phase < 1e-6, "phase = -arg D(jw) (worst %g rad)", worst_phase);
  ok (worst_p2p < 1e-6, "p2p = 2 a |theta_1| (worst %g)", worst_p2p);
  ok (worst_harm < 1e-9, "symmetric drive: a pure fundamental (worst %g)", worst_harm);
  is_double (aj_response_rigid_p2p (r), 0.63 * (1 - 0.37), 1e-12, "P_rigid = a (1 - L_min)");

  aj_params_default (&p);
  p.mu_m = 3.7, p.eta_fl = 120, p.eta_ext = 2900, p.mu_j = 0.3, p.amplitude = 0.45;
  aj_response_setup (r, &p);
  is_double (aj_response_rigid_p2p (r), 0.45 * 0.5, 1e-12,
             "P_rigid = a (1 - L_min) whatever the muscle parameters");

  /* Regimes. */
  aj_params_default (&p);
  aj_response_setup (r, &p);
  aj_response_eval (r, 1, 0, NULL, &pt);
  ok (pt.regime == 1, "default point at f = 1 is regime I (rho %g dB)", pt.rho_db);
  p.eta_p = 1e5;
  aj_response_setup (r, &p);
  aj_response_eval (r, 1, 0, NULL, &pt);
  ok (pt.regime == 3, "eta_p = 1e5 is regime III (rho %g dB)", pt.rho_db);
  is_double (pt.rho_db, 20 * log10 (1000 / hypot (1e5 + 2001 - 0.1 * 4 * M_PI * M_PI, 3 * 2 * M_PI) / 0.5),
             1e-6, "rho = 20 log10 (P_lin / P_rigid)");
  p.eta_p = 3000;
  aj_response_setup (r, &p);
  aj_response_eval (r, 1, 0, NULL, &pt);
  ok (pt.regime == 2, "eta_p = 3000 is regime II (rho %g dB)", pt.rho_db);
  p.pass_db = -9;
  aj_response_setup (r, &p);
  aj_response_eval (r, 1, 0, NULL, &pt);
  ok (pt.regime == 1, "with pass_db -9 the same point is regime I");

  aj_params_default (&p);
  p.gating = AJ_GATING_ACTIVATION;
  aj_response_setup (r, &p);
  aj_response_eval (r, 1, 0, NULL, &pt);
  ok (aj_response_rigid_p2p (r) == 0 && isnan (pt.rho_db) && pt.regime == 0,
      "gated at rest: P_rigid 0, rho nan, regime 0");

  /* Amplitude 0: the small-amplitude limit for mag, nothing moves. */
  aj_params_default (&p);
  p.mu_m = 2.2;
  aj_response_setup (r, &p);
  aj_response_eval (r, 3.1, 0, NULL, &pt);
  double mag_a1 = pt.mag;
  p.amplitude = 0;
  aj_response_setup (r, &p);
  aj_response_eval (r, 3.1, 0, NULL, &pt);
  ok (fabs (pt.mag - mag_a1) < 1e-9 * mag_a1 && pt.p2p == 0,
      "a = 0: mag is the a -> 0 limit (exactly linear below a = 1), p2p 0");
  ok (aj_response_eval (r, -1, 0, NULL, &pt) == GSL_EDOM, "negative frequency: EDOM");

  /* Summary: DC gain, half-power bandwidth, resonance, checked numerically. */
  aj_params_default (&p);
  p.mu_m = 1.9, p.eta_p = 5.3, p.inertia = 0.31;
  ok (aj_response_summary (r, &p, &s) == AJ_OK, "summary evaluated");
  gsl_complex b = gsl_complex_rect (0, -(s.lin.b[AJ_EXT] - s.lin.b[AJ_FL]) / 2);
  is_rel (s.dc_gain, (s.lin.b[AJ_EXT] - s.lin.b[AJ_FL]) / (2 * s.lin.k), 1e-6,
          "dc_gain = (b_ext - b_fl) / (2k)");
  is_rel (drive_mag (&s.lin, b, s.bandwidth), s.dc_gain / sqrt (2), 1e-6,
          "the magnitude at the bandwidth is DC / sqrt 2");
  int below = 1;
  for (double fq = s.bandwidth * 1e-3; fq < s.bandwidth * 0.999; fq *= 1.01)
    below &= drive_mag (&s.lin, b, fq) > s.dc_gain / sqrt (2);
  ok (below, "and it is the first such frequency");
  /* Golden-section maximum of |H| as an independent resonance. */
  double lo = s.lin.wn / (2 * M_PI) * 0.5, hi = s.lin.wn / (2 * M_PI) * 1.5;
  for (int i = 0; i < 200; i++)
    {
      double m1 = hi - (hi - lo) * 0.618034, m2 = lo + (hi - lo) * 0.618034;
      if (drive_mag (&s.lin, b, m1) < drive_mag (&s.lin, b, m2))
        lo = m1;
      else
        hi = m2;
    }
  is_rel (s.resonance_freq, 0.5 * (lo + hi), 1e-6, "resonance frequency at the maximum of |H|");
  is_rel (s.resonance_peak, drive_mag (&s.lin, b, 0.5 * (lo + hi)), 1e-9, "resonance peak");
  p.inertia = 1e-4;
  aj_response_summary (r, &p, &s);
  ok (isnan (s.resonance_freq) && isnan (s.resonance_peak) && s.lin.zeta > 1 / sqrt (2),
      "no resonance when zeta > 1/sqrt 2");

  /* asymjoint(7) section 9, an independent implementation's numbers, to the
     digits printed there. */
  aj_params_default (&p);
  aj_response_summary (r, &p, &s);
  is_double (s.dc_gain, 0.249750, 5e-7, "worked example: dc_gain");
  is_double (s.bandwidth, 34.71, 5e-3, "worked example: bandwidth");
  is_double (s.resonance_freq, 22.265, 5e-4, "worked example: resonance frequency");
  is_double (s.resonance_peak, 1.1846, 5e-5, "worked example: resonance magnitude");
  is_double (s.at.rho_db, 0.008, 5e-4, "worked example: rho at f = 1");
  is_double (s.at.p2p * 180 / M_PI, 28.6745, 5e-5, "worked example: linear p2p, deg");
  is_double (s.at.phase * 180 / M_PI, -0.5405, 5e-5, "worked example: linear phase1, deg");

  /* The linear orbit at a time: a quarter period on is the start with the
     drive phase a quarter turn on, a whole period (either way) the start
     itself, and omega is theta's rate (central difference, h = 1e-5 of
     the period: error ~ (w h)^2 / 6 of the motion). */
  double y0[AJ_DIM], yq[AJ_DIM], yp[AJ_DIM], ym[AJ_DIM], ya[AJ_DIM], yb[AJ_DIM];
  const double fq = 0.7, T = 1 / fq, dt = 1e-5 * T;
  aj_params_default (&p);
  p.mu_m = 10;
  aj_params_set_eta_eff (&p, 1000);
  aj_params q = p;
  q.phase = p.phase + M_PI / 2;
  aj_response_setup (r, &q);
  aj_response_orbit_start (r, fq, yq);
  aj_response_setup (r, &p);
  aj_response_orbit_start (r, fq, y0);
  ok (aj_response_orbit_at (r, fq, T / 4, ya) == AJ_OK && fabs (ya[0] - yq[0]) < 1e-12
      && fabs (ya[1] - yq[1]) < 1e-10, "orbit at T/4: the start a quarter turn of phase on");
  aj_response_orbit_at (r, fq, T, yp);
  aj_response_orbit_at (r, fq, -T, ym);
  ok (fabs (yp[0] - y0[0]) < 1e-12 && fabs (ym[0] - y0[0]) < 1e-12 && fabs (yp[1] - y0[1]) < 1e-10
      && fabs (ym[1] - y0[1]) < 1e-10, "orbit at T and -T: the start");
  aj_response_orbit_at (r, fq, 0.3 * T + dt, ya);
  aj_response_orbit_at (r, fq, 0.3 * T - dt, yb);
  aj_response_orbit_at (r, fq, 0.3 * T, yp);
  is_double ((ya[0] - yb[0]) / (2 * dt), yp[1], 1e-7, "orbit at 0.3 T: omega is theta's rate");
  ok (aj_response_orbit_at (r, fq, NAN, ya) == GSL_EDOM, "orbit at a NaN time: GSL_EDOM");
  aj_response_free (r);
  aj_response_free (NULL);
  return exit_status ();
}
