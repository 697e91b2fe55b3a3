/* asymjoint.h: the public interface of libasymjoint.
 *
 * The non-dimensional model of a hinge driven by two Hill-like muscles of
 * unequal strength (Romo-Rivera et al., Living Machines 2025), as specified
 * in asymjoint(7).  Angles are radians, time is in units of the
 * cycle period, frequencies in cycles per unit time (w = 2 pi f).
 *
 * Conventions: functions that can fail return an int status, AJ_OK (0) on
 * success, a GSL error code (GSL_EDOM, GSL_EINVAL, GSL_ENOMEM, GSL_EMAXITER,
 * ...) or one of the AJ_E* codes below; aj_strerror() names every one.  The
 * library never prints (except to a FILE * the caller passes), never exits
 * and keeps no global state.  Workspaces are opaque, made by *_alloc and
 * released by *_free, and *_free (NULL) does nothing.
 */
#ifndef ASYMJOINT_H
#define ASYMJOINT_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_odeiv2.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ status */

enum
{
  AJ_OK = 0,
  AJ_EBASE = 1000,
  AJ_ENOEQUIL,    /* no stable static equilibrium in the searched range */
  AJ_ENOTSTABLE,  /* the operating point is not a stable equilibrium */
  AJ_ESYNTAX,     /* a name or value could not be parsed */
  AJ_ENOCONVERGE, /* no periodic steady state within the period cap */
  AJ_ETIMECAP,    /* the simulated-time cap was reached */
  AJ_ESPIN,       /* no steady state: the joint spins through full turns */
  AJ_ENORELAX,    /* the joint never relaxed within the time cap */
  AJ_EUNSTABLE,   /* the periodic orbit found is unstable, not the attractor */
  AJ_EINTERRUPTED,/* stopped by the caller's cancel flag (aj_sim_options) */
  AJ_ENOBALANCE,  /* harmonic balance found no orbit within its harmonics cap */
  AJ_ELEAVES,     /* the joint left its range (aj_steady_options.spin_limit) */
  AJ_ESUBHARMONIC,/* the motion settled on an orbit of several drive periods */
  AJ_ELAST
};

/* A short message for any status this library returns (never NULL). */
const char *aj_strerror (int status);

/* The library's version, "MAJOR.MINOR.PATCH". */
const char *aj_version (void);

/* ------------------------------------------------------------- parameters */

#define AJ_DIM 2               /* state: theta, omega */
enum { AJ_FL = 0, AJ_EXT = 1 }; /* index of a muscle in two-element arrays */

typedef enum { AJ_GEOMETRY_EXCURSION, AJ_GEOMETRY_PRINTED } aj_geometry;
typedef enum { AJ_GATING_NONE, AJ_GATING_ACTIVATION } aj_gating;
typedef enum { AJ_GRAVITY_HANGING, AJ_GRAVITY_PRINTED } aj_gravity;
typedef enum { AJ_MUSCLE_SIGNED, AJ_MUSCLE_TENSION } aj_muscle_force;
typedef enum
{
  AJ_DRIVE_ALTERNATING, AJ_DRIVE_COCONTRACT, AJ_DRIVE_EXTENSOR,
  AJ_DRIVE_FLEXOR, AJ_DRIVE_NONE,
  AJ_DRIVE_STEP     /* a step at t = 0, not periodic: time series only */
} aj_drive_kind;

/* Names of the enumerations above, indexed by value, NULL-terminated:
   "excursion", "printed"; "none", "activation"; "hanging", "printed";
   "signed", "tension"; "alternating", "cocontract", "extensor", "flexor",
   "none", "step". */
extern const char *const aj_geometry_names[];
extern const char *const aj_gating_names[];
extern const char *const aj_gravity_names[];
extern const char *const aj_muscle_force_names[];
extern const char *const aj_drive_names[];

/* Index of NAME in the NULL-terminated list NAMES (exact match), or -1. */
int aj_name_lookup (const char *const names[], const char *name);

/* One experiment: the model of asymjoint(7) section 1, its drive (section 3),
   the operating point (section 4) and the regime thresholds.  A plain
   value type, filled by aj_params_default. */
typedef struct
{
  double eta_fl, eta_ext;   /* muscle stiffness-to-damping ratios, >= 0 */
  double eta_p;             /* passive joint stiffness-to-damping ratio, >= 0 */
  double mu_j;              /* active-to-passive torque ratio, >= 0 */
  double mu_m;              /* extensor-to-flexor strength ratio, > 0 */
  double gamma;             /* load, >= 0 */
  double inertia;           /* J, > 0 */
  double lmin_fl, lmin_ext; /* length at full activation / L0, in [0, 1) */
  double theta_rest;        /* rest angle, rad */
  aj_geometry geometry;
  aj_gating gating;
  aj_gravity gravity;
  aj_muscle_force muscle_force;  /* signed: Eq. 4 as printed (a muscle may
                               push); tension: F_i <- min (F_i, 0) after gating */
  double joint_lo, joint_hi; /* end stops, absolute angle, rad, lo < hi;
                               -INFINITY and INFINITY: no stop (the default) */
  double stop_stiffness;    /* k_s, > 0 (1e5) */
  double stop_damping;      /* zeta_s, >= 0 (0.5): c_s = 2 zeta_s sqrt (k_s J),
                               acting only while moving deeper into a stop */

  aj_drive_kind drive;
  double amplitude;         /* activation amplitude a, >= 0 */
  double freq;              /* drive frequency f, cycles per unit time, > 0 */
  double phase;             /* drive phase, rad: s = sin (2 pi f t + phase) */
  double op_fl, op_ext;     /* constant operating-point activations A_i* */

  double pass_db;           /* rho >= pass_db: regime I (default -3) */
  double stop_db;           /* rho <= stop_db: regime III (default -20) */
} aj_params;

/* The defaults of asymjoint(7): eta 1000, eta_p 1, mu_j 1, mu_m 1, gamma 1,
   J 0.1, L_min 0.5, theta_rest pi/2, a 1, f 1, alternating drive, signed
   muscle forces, no end stops (k_s 1e5, zeta_s 0.5 when set). */
void aj_params_default (aj_params *p);

/* AJ_OK when every field is finite and in range, else GSL_EDOM with
   *bad_field (if BAD_FIELD is not NULL) set to the field's name. */
int aj_params_check (const aj_params *p, const char **bad_field);

/* Set or read a field by its name (aj_params_info's NUMBER, BOTH and CHOICE
   entries: the field names above, "eta_a" for both eta_fl and eta_ext and
   "lmin" for both L_min; a choice as the index of its name).  Angles
   (theta_rest, phase, joint_lo, joint_hi) are in radians here; joint_lo
   and joint_hi also accept -INFINITY and INFINITY (no stop), and
   aj_params_check requires joint_lo < joint_hi.  aj_params_set returns GSL_EDOM
   for a value out of the field's range (P unchanged) and GSL_EINVAL for an
   unknown name (or eta_eff, joint_range: see aj_param_kind). */
int aj_params_set (aj_params *p, const char *name, double value);
int aj_params_get (const aj_params *p, const char *name, double *value);

/* The parameters as one table, for front ends (options, help texts):
   aj_params_info (I) for I = 0, 1, ... until NULL, in the order a help
   lists them.  A NUMBER is a double field; BOTH sets two of them (eta_a,
   lmin); a CHOICE is an enumeration named by CHOICES; EFFECTIVE is eta_eff
   (aj_params_set_eta_eff, no field); STOPS is joint_range, the fields
   joint_lo and joint_hi (NUMBER entries without VALUE_NAME and HELP: they
   have no setting of their own). */
typedef enum
{
  AJ_PARAM_NUMBER, AJ_PARAM_BOTH, AJ_PARAM_CHOICE, AJ_PARAM_EFFECTIVE, AJ_PARAM_STOPS
} aj_param_kind;
/* What a parameter belongs to: the joint, the drive's kind and amplitude,
   its frequency, its phase, the operating point, the regime thresholds. */
typedef enum
{
  AJ_PARAM_JOINT, AJ_PARAM_DRIVE, AJ_PARAM_FREQ, AJ_PARAM_PHASE, AJ_PARAM_OPPOINT,
  AJ_PARAM_REGIME
} aj_param_group;
typedef struct
{
  const char *name;           /* "eta_fl": aj_params_set's, the header's key */
  aj_param_kind kind;
  aj_param_group group;
  int angle;                  /* radians here, degrees in headers ("_deg") */
  const char *const *choices; /* a CHOICE's names, NULL-terminated */
  const char *value_name;     /* for a usage line ("X", "DEG"); a CHOICE: NULL */
  const char *help;           /* what it is, lines separated by '\n' */
} aj_param_info;
const aj_param_info *aj_params_info (size_t i);

/* The range a field accepts, in words ("a finite number > 0"), or NULL for
   an unknown name. */
const char *aj_params_expect (const char *name);

/* Fixed total capacity (asymjoint(7) section 1): eta_fl = eta_ext =
   2 eta_eff / (1 + mu_m), with p->mu_m as it is now.  GSL_EDOM when
   eta_eff is negative or not finite. */
int aj_params_set_eta_eff (aj_params *p, double eta_eff);

/* Write every field as "# name = value" lines (angles in degrees, with
   "_deg" names) so a result records how it was made; the end stops as one
   line, "# joint_range_deg = LO:HI" or "none" (an absent side as -inf or
   inf). */
void aj_params_fprint (FILE *out, const aj_params *p);
/* V in the shortest %g form that reads back as the same double. */
void aj_fprint_exact (FILE *out, double v);

/* ------------------------------------------------------ physical joints */

/* A joint in SI units (asymjoint(7) section 8).  Arrays are indexed AJ_FL,
   AJ_EXT.  The model's geometry makes a muscle's moment arm at rest equal
   to its resting length l0. */
typedef struct
{
  double mass;          /* m, kg, > 0 */
  double length;        /* l, m, > 0; the centre of mass at l/2 */
  double gravity;       /* g, m s^-2, >= 0 */
  double kappa_p;       /* passive stiffness, N m rad^-1, >= 0 */
  double beta_p;        /* passive damping, N m s rad^-1, > 0 */
  double kappa_max[2];  /* muscle stiffness per unit force, m^-1, >= 0 */
  double beta_max[2];   /* muscle damping per unit force, s m^-1, > 0 */
  double f_max[2];      /* muscle force scale, N, > 0 */
  double l0[2];         /* resting length, m, > 0 */
  double l_min[2];      /* length at full activation, m, in [0, l0) */
  double tau;           /* time scale (the cycle period), s, > 0 */
  double moment;        /* moment of inertia about the hinge, kg m^2, > 0;
                           NaN: a uniform rod about its end, m l^2 / 3 */
} aj_joint;

/* mu_j from both muscles' torque scales (the paper's and asymjoint(7)'s
   definition: sum_i beta_max F_max L0^2 / beta_p), or from the flexor's
   alone (the one for which the dimensionless torque times beta_p / tau is
   the SI torque; see aj-dimless(1)). */
typedef enum { AJ_MU_J_SUM, AJ_MU_J_FLEXOR } aj_mu_j_basis;
extern const char *const aj_mu_j_basis_names[];  /* "sum", "flexor" */

/* A knee-like joint, the defaults documented in aj-dimless(1). */
void aj_joint_default (aj_joint *j);
/* The fields by name ("mass", "kappa_max_fl", ..., "moment"), with units
   and meanings for help texts: I < aj_joint_nfields (). */
size_t aj_joint_nfields (void);
int aj_joint_field (size_t i, const char **name, const char **unit, const char **meaning);
/* Set or get one field by name: GSL_EDOM for a value outside its range,
   GSL_EINVAL for an unknown name. */
int aj_joint_set (aj_joint *j, const char *name, double value);
int aj_joint_get (const aj_joint *j, const char *name, double *value);
/* Every field in range and l_min < l0; *BAD_FIELD names the first that is
   not.  GSL_EDOM if any. */
int aj_joint_check (const aj_joint *j, const char **bad_field);
/* The moment of inertia used: MOMENT, or m l^2 / 3 when it is NaN. */
double aj_joint_moment (const aj_joint *j);
/* The dimensionless groups: eta_fl, eta_ext = kappa_max tau / beta_max;
   mu_j (by BASIS); mu_m = c_ext / c_fl with c_i = beta_max F_max l0^2 /
   beta_p; eta_p = kappa_p tau / beta_p; gamma = m g l tau / (2 beta_p);
   inertia = I / (beta_p tau); lmin_i = l_min / l0.  The other fields of P
   are left as they are. */
int aj_joint_dimless (const aj_joint *j, aj_mu_j_basis basis, aj_params *p);

/* ----------------------------------------------------------------- drive */

/* The clip sigma(y): 0 below 0, y on [0, 1], 1 above 1. */
double aj_clip (double y);

/* Activations A[AJ_FL], A[AJ_EXT] (before clipping, operating point
   included) of the drive at time t. */
void aj_drive_activation (const aj_params *p, double t, double A[2]);

/* ----------------------------------------------------------------- model */

/* Net torque T and its analytic partial derivatives at (theta, omega) for
   the clipped activations u[i] = sigma(A_i).  The model depends on the
   activations only through u, so d_u are the input gains of asymjoint(7)
   section 4.  The torque is piecewise smooth with pull-only muscles or end
   stops; at a point where a piece ends (a muscle force exactly 0, theta
   exactly on a stop, omega exactly 0 inside one) d_theta and d_omega are
   the mean of the one-sided derivatives (asymjoint(7) section 4), d_u the
   one toward more activation, KINKS says which term is non-smooth there
   and the _side fields hold both one-sided values. */
enum
{
  AJ_KINK_TENSION_FL = 1,   /* the flexor's force is 0 (muscle_force tension) */
  AJ_KINK_TENSION_EXT = 2,  /* the extensor's */
  AJ_KINK_STOP = 4,         /* theta is on a stop (lo or hi) */
  AJ_KINK_STOP_DAMPING = 8  /* omega is 0 inside a stop (one-way damping) */
};
typedef struct
{
  double torque;   /* T */
  double d_theta;  /* dT/dtheta */
  double d_omega;  /* dT/domega */
  double d_u[2];   /* dT/du_fl, dT/du_ext */
  unsigned kinks;  /* AJ_KINK_* flags, 0 where T is smooth */
  double d_theta_side[2];  /* one-sided dT/dtheta: [0] theta decreasing, [1] increasing */
  double d_omega_side[2];  /* one-sided dT/domega: [0] omega decreasing, [1] increasing */
} aj_torque;

void aj_model_torque (const aj_params *p, double theta, double omega,
                      const double u[2], aj_torque *out);

/* The equations of motion in gsl_odeiv2_system form (PARAMS is a
   const aj_params *): y = (theta, omega), dydt = (omega, T / J); the
   Jacobian is analytic, and dfdt includes the drive's rate (zero where an
   activation is clipped).  Both return GSL_SUCCESS. */
int aj_model_rhs (double t, const double y[], double dydt[], void *params);
int aj_model_jacobian (double t, const double y[], double *dfdy,
                       double dfdt[], void *params);

/* ----------------------------------------------- equilibrium, linearisation */

/* The static equilibrium theta* (rad) at the operating point (op_fl, op_ext):
   T(theta*, 0) = 0 with dT/dtheta < 0, the stable one nearest theta_rest
   within theta_rest +/- 2 pi, found by a scan and a bracketed Brent solve.
   AJ_ENOEQUIL when there is none; GSL_EDOM for bad parameters. */
int aj_equilibrium_find (const aj_params *p, double *theta_star);

/* The linear model of asymjoint(7) section 4 about the operating point. */
typedef struct
{
  double theta_star;     /* rad */
  double k, c;           /* -dT/dtheta, -dT/domega */
  double b[2];           /* dT/du_fl, dT/du_ext */
  double inertia;        /* J */
  gsl_complex pole[2];   /* roots of J s^2 + c s + k; pole[0] has the larger
                            imaginary part, or the larger real part when
                            both are real */
  double wn;             /* sqrt (k / J), rad per unit time */
  double zeta;           /* c / (2 sqrt (k J)) */
  unsigned kinks;        /* AJ_KINK_* flags: the operating point is a
                            non-smooth point of those terms, and k, c are
                            the means of the one-sided values below */
  double k_side[2];      /* -dT/dtheta for theta below, above theta* */
  double c_side[2];      /* -dT/domega for omega < 0, > 0 */
} aj_linear;

/* Equilibrium and linearisation at P's operating point. */
int aj_linear_at (const aj_params *p, aj_linear *lin);

/* H_i(j w) = b_i / (J (j w)^2 + c j w + k) at FREQ (cycles per unit time),
   for input AJ_FL or AJ_EXT; the phase of the result is relative to the
   input's sine. */
gsl_complex aj_linear_h (const aj_linear *lin, int input, double freq);

/* The slowest decay rate of free motion, -max Re(pole), 1/time. */
double aj_linear_decay (const aj_linear *lin);
/* The fastest rate of free motion, max |pole|, 1/time. */
double aj_linear_fastest (const aj_linear *lin);

/* The linear step response (a unit step of one input at t = 0 from the
   operating point), normalised by its final value b/k so that it holds for
   every input: python-control's step_info conventions. */
typedef struct
{
  double final;          /* final value per unit input gain b: 1/k */
  double overshoot;      /* percent above the final value; 0 when monotonic */
  double peak_time;      /* time of the first peak; NaN when monotonic */
  double rise_time;      /* from 10 % to 90 % of the final value */
  double settling_time;  /* last time outside +/- 2 % of the final value */
} aj_step_info;

/* The step characteristics of LIN in closed form (roots by Brent's
   method on the exact response).  GSL_EDOM unless k, c, J > 0. */
int aj_linear_step_info (const aj_linear *lin, aj_step_info *info);

/* Filter regime from rho in dB: 1 (I) when rho >= pass_db, 3 (III) when
   rho <= stop_db, 2 (II) between, 0 when rho is not a number. */
int aj_regime_classify (double rho_db, double pass_db, double stop_db);

/* Continuous phase: the value of PHASE (rad) plus a multiple of 2 pi that
   lies within pi of PREVIOUS. */
double aj_phase_unwrap (double phase, double previous);

/* -------------------------------------------------------------- spectrum */

/* One harmonic n of a periodic signal x(tau), tau = w t + phase:
   x = sum_n cos_coef cos (n tau) + sin_coef sin (n tau), and for n >= 1
   the same term as amp sin (n tau + ph) with amp >= 0 and ph in (-pi, pi].
   For n = 0, cos_coef is the mean, amp its absolute value, ph 0. */
typedef struct
{
  double cos_coef, sin_coef;
  double amp, phase;
} aj_harmonic;

typedef struct aj_spectrum aj_spectrum;

/* A workspace for signals of N samples over one period (N >= 4; a power
   of two is fastest).  The FFTW plan is made here, once. */
aj_spectrum *aj_spectrum_alloc (size_t n);
void aj_spectrum_free (aj_spectrum *sp);
size_t aj_spectrum_size (const aj_spectrum *sp);

/* Harmonics 0..NHARM of X[0..N-1], sampled at tau_j = 2 pi j / N.
   GSL_EINVAL when NHARM >= N / 2. */
int aj_spectrum_harmonics (aj_spectrum *sp, const double x[], size_t nharm,
                           aj_harmonic h[]);

/* THD = sqrt (sum_{n=2..NHARM} amp_n^2) / amp_1 of H[0..NHARM]. */
double aj_spectrum_thd (const aj_harmonic h[], size_t nharm);

/* ------------------------------------------------- linear drive response */

/* The linear prediction of theta(t) under P's drive (asymjoint(7) section 4):
   the Fourier coefficients U_i[n] of the clipped inputs
   u_i(t) = sigma(A_i(t)) - sigma(A_i*) are taken once with FFTW, and at
   each frequency theta_n = sum_i H_i(j n w) U_i[n]. */
typedef struct aj_response aj_response;

/* A workspace sampling one period at N points (N >= 64, a power of two is
   fastest).  The DFT of a clipped (kinked) drive aliases by about 2/N^2:
   AJ_RESPONSE_SAMPLES, what the tools and grids use, gives 5e-7 relative. */
#define AJ_RESPONSE_SAMPLES 2048
aj_response *aj_response_alloc (size_t n);
void aj_response_free (aj_response *r);

/* Linearise at P's operating point, sample the clipped inputs and their
   harmonics, and the rigid reference P_rigid.  Must succeed before
   aj_response_eval.  With amplitude 0 the small-amplitude limit is used for
   magnitudes and rho (the response is exactly linear in a near 0). */
int aj_response_setup (aj_response *r, const aj_params *p);

/* The linearisation found by the last successful setup. */
const aj_linear *aj_response_linear (const aj_response *r);

/* Input harmonics 0..NHARM of u_i (i = AJ_FL, AJ_EXT), per unit amplitude
   (divided by a, or the small-amplitude limit when a = 0). */
int aj_response_input (const aj_response *r, int input, size_t nharm,
                       aj_harmonic h[]);

/* The linear prediction at one frequency. */
typedef struct
{
  double freq;        /* cycles per unit time */
  double mag;         /* |theta_1| / a, rad per unit activation */
  double phase;       /* of theta_1 relative to sin (w t + phase), rad, (-pi, pi] */
  double p2p;         /* peak-to-peak of theta(t), all harmonics, rad */
  double mean;        /* DC of theta(t) - theta*, rad */
  double rho_db;      /* 20 log10 (p2p / P_rigid); NaN when P_rigid = 0 */
  int regime;         /* aj_regime_classify (rho_db, pass_db, stop_db) */
} aj_response_point;

/* Evaluate at FREQ; fills H[0..NHARM] (theta's harmonics about theta*, rad)
   when H is not NULL (NHARM < N / 2).  GSL_EDOM for a bad frequency. */
int aj_response_eval (aj_response *r, double freq, size_t nharm,
                      aj_harmonic h[], aj_response_point *pt);

/* The state (theta, omega) at t = 0 on the linear prediction's periodic
   orbit at FREQ (its first 128 harmonics): a start for the nonlinear
   steady state from which only the nonlinear part of the transient must
   decay. */
int aj_response_orbit_start (aj_response *r, double freq, double y0[AJ_DIM]);
/* The same at time T (drive phase 2 pi FREQ T + phase). */
int aj_response_orbit_at (aj_response *r, double freq, double t, double y0[AJ_DIM]);

/* P_rigid (rad): the linear p2p of the rigid reference (eta_p = gamma = 0,
   its own equilibrium, w -> 0).  0 when that reference has no gain.
   Computed on first use after a setup (a nonlinear map needs only the
   orbit start); NaN before any successful setup. */
double aj_response_rigid_p2p (aj_response *r);

/* Operating-point summary of asymjoint(7) section 4. */
typedef struct
{
  aj_linear lin;
  double dc_gain;          /* drive magnitude as f -> 0, rad per unit activation */
  double bandwidth;        /* first f where the drive magnitude is DC / sqrt 2; NaN if none */
  double resonance_freq;   /* f of the magnitude peak when zeta < 1/sqrt 2, else NaN */
  double resonance_peak;   /* the magnitude there, else NaN */
  double p_rigid;          /* rad */
  double b_drive;          /* the drive's effective input gain: the in-phase
                              part of sum_i b_i U_i[1] / a (the clipped
                              drive's fundamental), so that the drive's
                              fundamental response is b_drive / D(j w) */
  double b_drive_quad;     /* its quadrature part: 0 for every drive shape
                              (their clipped fundamentals are in phase) */
  aj_response_point at;    /* the response at p->freq */
} aj_summary;

int aj_response_summary (aj_response *r, const aj_params *p, aj_summary *s);

/* ------------------------------------------------------------ simulation */

/* GSL's odeiv2 steppers by name, indexed by aj_stepper. */
typedef enum
{
  AJ_STEPPER_RK8PD, AJ_STEPPER_RKF45, AJ_STEPPER_RKCK, AJ_STEPPER_RK4,
  AJ_STEPPER_RK2, AJ_STEPPER_RK4IMP, AJ_STEPPER_RK2IMP, AJ_STEPPER_RK1IMP,
  AJ_STEPPER_BSIMP, AJ_STEPPER_MSADAMS, AJ_STEPPER_MSBDF, AJ_STEPPER_RODAS4,
  AJ_STEPPER_AUTO   /* rk8pd, or for a drive period longer than
                       300 (1e-5/rtol)^(1/4) / max|pole| of the linearisation
                       (stiff) rodas4; below rtol 1e-10 bsimp, past
                       5000 / max|pole| */
} aj_stepper;
/* "rk8pd", "rkf45", "rkck", "rk4", "rk2", "rk4imp", "rk2imp", "rk1imp",
   "bsimp", "msadams", "msbdf", "rodas4", "auto", NULL. */
extern const char *const aj_stepper_names[];
/* 1 for the implicit steppers (they use the analytic Jacobian). */
int aj_stepper_is_implicit (aj_stepper st);

typedef struct
{
  aj_stepper stepper;       /* default AJ_STEPPER_AUTO */
  double rtol, atol;        /* GSL's eps_rel, eps_abs (1e-10, 1e-12) */
  double h0;                /* first step, 0: a hundredth of hmax or 1e-3 */
  double hmax;              /* largest step, 0: what keeps dense output
                               within rtol/16 of the motion at the drive
                               frequency (at most an 8th of the period) */
  unsigned long max_steps;  /* steps allowed after each reset (5e6) */
  double max_time;          /* simulated time allowed after each reset (1e7) */
  const volatile sig_atomic_t *cancel;
                            /* NULL (default), or a flag read before every
                               step (a signal handler's, say): once it is
                               non-zero, whatever is integrating returns
                               AJ_EINTERRUPTED (a steady state, a
                               relaxation, a map point) */
} aj_sim_options;

void aj_sim_options_default (aj_sim_options *o);

typedef struct aj_sim aj_sim;

/* A workspace integrating P's model (copied) with the stepper of O.
   NULL when out of memory or when P or O is invalid (check them first:
   aj_params_check, aj_sim_options_check). */
aj_sim *aj_sim_alloc (const aj_params *p, const aj_sim_options *o);
/* The same around any 2-dimensional system (its function, Jacobian and
   params are used as given); hmax = 0 there means no cap. */
aj_sim *aj_sim_alloc_system (const gsl_odeiv2_system *sys, const aj_sim_options *o);
void aj_sim_free (aj_sim *s);
int aj_sim_options_check (const aj_sim_options *o, const char **bad_field);

/* Replace the model's parameters (same stepper; the caller resets after). */
int aj_sim_set_params (aj_sim *s, const aj_params *p);
/* Start at time T0 from Y0, with fresh step-size history and counters. */
int aj_sim_reset (aj_sim *s, double t0, const double y0[AJ_DIM]);
/* The current time and state. */
double aj_sim_time (const aj_sim *s);
void aj_sim_state (const aj_sim *s, double y[AJ_DIM]);

/* One accepted step, with what a quintic Hermite interpolant needs: the
   state, its first and second time derivatives at both ends. */
typedef struct
{
  double t0, t1;
  double y0[AJ_DIM], dy0[AJ_DIM], ddy0[AJ_DIM];
  double y1[AJ_DIM], dy1[AJ_DIM], ddy1[AJ_DIM];
} aj_sim_segment;

/* Dense output: the interpolated state at t in [seg->t0, seg->t1]. */
void aj_sim_segment_eval (const aj_sim_segment *seg, double t, double y[AJ_DIM]);
/* The state at t in [seg->t0, seg->t1] to the integrator's own accuracy:
   one step of an auxiliary stepper from the segment's start. */
int aj_sim_segment_exact (aj_sim *s, const aj_sim_segment *seg, double t,
                          double y[AJ_DIM]);

/* Called after every accepted step; a non-zero return stops the run and is
   returned by aj_sim_run. */
typedef int (*aj_sim_observer) (aj_sim *s, const aj_sim_segment *seg, void *data);

/* Integrate to T_END with the integrator's own steps (hitting T_END
   exactly), calling OBS (may be NULL) after each.  GSL_EMAXITER past
   max_steps, AJ_ETIMECAP past max_time, a GSL code when a step fails. */
int aj_sim_run (aj_sim *s, double t_end, aj_sim_observer obs, void *data);

/* Integrate to T_END, filling Y (N x AJ_DIM) at the sorted times TIMES
   (each in [current time, T_END]) by dense output; with an implicit
   stepper on the model that is a cubic in theta from the step-end states
   alone, steps capped to keep it within rtol (the model's derivatives at
   the ends of a long stiff step are unfit to interpolate with), and on
   another system each sample is integrated to from its step's start. */
int aj_sim_sample (aj_sim *s, double t_end, const double times[], size_t n,
                   double y[]);

/* Work done since the last reset. */
typedef struct
{
  unsigned long steps, rhs_evals, jac_evals;
} aj_sim_stats;
void aj_sim_stats_get (const aj_sim *s, aj_sim_stats *st);
/* The stepper in use (what AJ_STEPPER_AUTO chose for the parameters). */
aj_stepper aj_sim_stepper (const aj_sim *s);

/* ---------------------------------------------------- periodic steady state */

#define AJ_MAX_HARMONICS 64

/* How the periodic orbit is found: by integrating period after period, by
   shooting (Newton on the period map P(y0) = y0 with the monodromy matrix
   from the variational equations; a damped step, and plain integration
   when Newton fails), or automatically: integrate two periods and shoot
   when the contraction they show would need more. */
typedef enum { AJ_STEADY_AUTO, AJ_STEADY_INTEGRATE, AJ_STEADY_SHOOTING, AJ_STEADY_HB } aj_steady_method;
/* "auto", "integrate", "shooting", "hb"; hb is harmonic balance (below):
   the simulation gives only the model and the accuracy (rtol), and is
   left on the orbit at its current time. */
extern const char *const aj_steady_method_names[];

typedef struct
{
  double freq;              /* drive frequency, cycles per unit time */
  double phase;             /* drive phase, rad: harmonics are relative to
                               sin (n (w t + phase)) */
  double reference;         /* angle that ext, fl and bias are measured from */
  double tol;               /* period-map convergence, relative to the motion's
                               peak-to-peak (1e-9; never tighter than rtol/2) */
  double atol;              /* and an absolute floor, rad (1e-15) */
  unsigned long max_periods;/* periods integrated before giving up (20000) */
  size_t samples;           /* samples per measured period for FFTW (256) */
  size_t nharm;             /* harmonics 1..nharm measured (8) */
  aj_steady_method method;  /* AJ_STEADY_AUTO */
  int floquet;              /* compute the Floquet multipliers even when
                               integrating (shooting always has them) */
  double decay;             /* the slowest linear decay rate (1/time); 0: unknown */
  double fastest;           /* the fastest linear rate max |pole| (1/time); 0: unknown */
  double spin_limit;        /* give up once |theta - theta_rest| exceeds it, rad
                               (pi; > 0, INFINITY: never) */
  const aj_harmonic *hb_start;  /* harmonic balance starts from this orbit's
                               harmonics 0..nharm (an aj_steady's h, relative to
                               sin (n (w t + phase))) instead of the linear
                               solution; NULL (default) */
  int balance;              /* AJ_STEADY_AUTO tries harmonic balance first (1;
                               aj_point_eval clears it for a start of the
                               caller's: the search then runs from it) */
} aj_steady_options;

/* Defaults, with freq, phase and reference (theta_rest) from P. */
void aj_steady_options_default (aj_steady_options *o, const aj_params *p);
/* decay and fastest from the linearisation LIN (what the tools pass). */
void aj_steady_options_linear (aj_steady_options *o, const aj_linear *lin);

typedef struct
{
  unsigned long periods;    /* periods integrated to reach the steady state */
  double p2p;               /* max - min of theta over one period, rad */
  double max, min;          /* extrema, rad, located where omega = 0 */
  double ext, fl;           /* max - reference, reference - min */
  double mean, bias;        /* mean of theta, and mean - reference */
  double thd;
  size_t nharm;
  aj_harmonic h[AJ_MAX_HARMONICS + 1];   /* theta's harmonics 0..nharm */
  double turns;             /* full turns per period of a spinning state, else 0 */
  int spins;                /* 1 when the orbit spins (p2p >= 2 pi or drifts by turns) */
  double y0[AJ_DIM];        /* state at the start of the measured period */
  double t0;                /* its time */
  int shot;                 /* 1 when shooting found the orbit */
  unsigned newton;          /* Newton iterations taken */
  gsl_complex floquet[2];   /* Floquet multipliers (eigenvalues of the
                               monodromy matrix), when computed */
  double floquet_max;       /* the largest modulus, NaN when not computed */
  int unstable;             /* floquet_max > 1: the orbit is not the attractor */
  unsigned subharmonic;     /* with AJ_ESUBHARMONIC, the attractor's period in
                               drive periods (2..AJ_SUBHARMONIC_MAX), else 0 */
} aj_steady;

/* The longest subharmonic period (in drive periods) integration recognises. */
#define AJ_SUBHARMONIC_MAX 8

typedef struct aj_steady_ws aj_steady_ws;
/* Buffers and the FFTW plan for O->samples points, made once. */
aj_steady_ws *aj_steady_ws_alloc (size_t samples);
void aj_steady_ws_free (aj_steady_ws *w);

/* From S's current state, integrate period by period until two successive
   period-boundary states agree (O->tol), then measure one period.
   AJ_ENOCONVERGE when O->max_periods pass first, AJ_ESPIN when in that
   time the joint also turned through 2 pi or more (out->spins is then 1);
   AJ_ELEAVES as soon as |theta - theta_rest| exceeds O->spin_limit
   (checked at every step; out->periods then counts the periods integrated,
   the one left in included); AJ_ESUBHARMONIC as soon as the period-boundary
   states repeat every k = 2..AJ_SUBHARMONIC_MAX periods, to O->tol, while
   successive ones stay apart (a period-doubled or other subharmonic
   attractor: out->subharmonic is k, out->periods the periods integrated);
   the integration's own errors pass through.
   A periodic orbit that spins (advancing by whole turns, possible when
   eta_p = 0, or with p2p >= 2 pi) is measured and flagged. */
int aj_steady_state (aj_sim *s, aj_steady_ws *w, const aj_steady_options *o,
                     aj_steady *out);

/* ------------------------------------------------------ one operating point */

/* The pipeline every nonlinear measurement shares: the model linearised
   once per parameter set, then at each drive frequency the linear
   prediction and the steady state from the linear orbit (only the
   nonlinear transient is left), with the rates the search needs taken
   from the linearisation.  The point owns its linear response, simulation
   and steady-state workspaces. */
typedef struct aj_point aj_point;

enum
{
  AJ_POINT_LINEAR = 1,          /* the linear prediction at the frequency */
  AJ_POINT_STEADY = 2,          /* the nonlinear steady state */
  AJ_POINT_FOLLOW = 4           /* with AJ_POINT_STEADY: start from the orbit the
                                   point's last AJ_POINT_FOLLOW evaluation found
                                   (a slow sweep), see aj_point_eval */
};

typedef struct
{
  aj_response_point lin;        /* with AJ_POINT_LINEAR */
  aj_harmonic lin_h[AJ_MAX_HARMONICS + 1];  /* its harmonics 0..nharm */
  aj_steady steady;             /* with AJ_POINT_STEADY, filled whenever the
                                   search ran, failed or not */
  aj_sim_stats cost;            /* the simulation's counters after it */
} aj_point_result;

/* A point for models like P, integrated with SIM, searched with STEADY
   (its freq, phase, reference, decay and fastest are the point's to set);
   NULL when a setting is invalid or memory runs out. */
aj_point *aj_point_alloc (const aj_params *p, const aj_sim_options *sim,
                          const aj_steady_options *steady);
void aj_point_free (aj_point *pt);
/* Linearise P's model (its freq is only the default of aj_point_summary). */
int aj_point_set_params (aj_point *pt, const aj_params *p);
/* At drive frequency FREQ, what WHAT asks for (AJ_POINT_* or-ed), the
   search starting from Y0, or from the linear orbit when Y0 is NULL.  With
   AJ_POINT_FOLLOW the start is instead the orbit of the last evaluation
   that asked for AJ_POINT_FOLLOW, if it found a stable one and no model was
   set since: its state at drive phase 0 (integrated on to a period boundary
   of its frequency when its t0 is none), and for harmonic balance its
   harmonics; else Y0 or the linear orbit as without it.  An
   unstable orbit is AJ_EUNSTABLE (out->steady.floquet_max says how).
   The search's own failures pass through. */
int aj_point_eval (aj_point *pt, double freq, const double y0[AJ_DIM], unsigned what,
                   aj_point_result *out);
/* The linear summary (aj_response_summary) of the set model, at its freq. */
int aj_point_summary (aj_point *pt, aj_summary *s);
/* The set model's linearisation; the point's simulation (for other runs
   of the same model, and to continue from a steady state). */
const aj_linear *aj_point_linear (const aj_point *pt);
aj_sim *aj_point_sim (aj_point *pt);
/* ------------------------------------------------------- harmonic balance */

/* The periodic orbit as a truncated Fourier series in tau = w t + phase,
   theta(tau) = x[0] + sum_{k=1..H} x[2k-1] cos (k tau) + x[2k] sin (k tau)
   (2H + 1 coefficients), solved for by Newton on the residual of
   J theta'' = T (alternating frequency-time: the model's torque and its
   derivatives at N >= 4H samples, N a power of two) with the analytic
   Jacobian, from the linear solution; H grows until the tail its top
   harmonics predict and the residual at the samples (as an angle) are
   each below half the accuracy, and N (4, then 8 samples a harmonic)
   until the residual at twice the samples moves the series by less. */
#define AJ_HB_MAX_HARMONICS 128

typedef struct
{
  double accuracy;          /* wanted on theta(t) at every t, rad (1e-8) */
  size_t hmin, hmax;        /* harmonics tried: from the linear solution's
                               count but at least hmin (1), at most hmax
                               (AJ_HB_MAX_HARMONICS, and the workspace's) */
  unsigned max_newton;      /* Newton steps per harmonic count (40) */
  const double *start;      /* a series to start Newton from (layout of
                               aj_hb_residual, 2 start_nharm + 1 values:
                               e.g. a neighbouring frequency's orbit)
                               instead of the linear solution; NULL (default) */
  size_t start_nharm;       /* its harmonics (>= 1; used as H from hmin to hmax) */
} aj_hb_options;

typedef struct
{
  size_t nharm;             /* H of the series found */
  size_t samples;           /* N, its samples per period */
  unsigned newton;          /* Newton steps, every harmonic count included */
  unsigned levels;          /* harmonic counts tried */
  unsigned long evals;      /* torque evaluations (aj_hb_steady: Floquet's too) */
  double top;               /* the top two harmonics' amplitudes, rad */
  double residual;          /* the residual at the samples as an angle, rad */
  double aliasing;          /* the change twice the samples would make, rad */
} aj_hb_info;

void aj_hb_options_default (aj_hb_options *o);

typedef struct aj_hb aj_hb;
/* A workspace for up to HMAX harmonics; its FFTW plans (every power of two
   up to 4 HMAX samples) are made here, once. */
aj_hb *aj_hb_alloc (size_t hmax);
void aj_hb_free (aj_hb *hb);

/* Find P's orbit.  AJ_ENOBALANCE when Newton fails or the accuracy needs
   more than hmax harmonics; AJ_ENOEQUIL, GSL_EDOM from the linearisation.
   INFO (may be NULL) is filled either way. */
int aj_hb_solve (aj_hb *hb, const aj_params *p, const aj_hb_options *o, aj_hb_info *info);
/* The state on the orbit found at time t, and its harmonics 0..NHARM (as
   aj_spectrum_harmonics gives them, relative to sin (n (w t + phase)),
   zero above H).  GSL_EINVAL before a successful solve. */
int aj_hb_state (const aj_hb *hb, double t, double y[AJ_DIM]);
int aj_hb_harmonics (const aj_hb *hb, size_t nharm, aj_harmonic h[]);
/* The monodromy matrix (row-major, over one period) of the orbit found:
   the variational equation along the series by a fourth-order Magnus
   method, steps doubled until its trace (relative to its size above 1)
   and determinant (relative to half the trace's size above 2: the smaller
   multiplier, det / mu1, to the same) settle to 1e-7, Richardson-
   extrapolated; above a trace of 2 the determinant is the exponential of
   the steps' traces (Liouville's formula, free of the cancellation of
   M's entries near a saddle); *EVALS (may be NULL) the torque
   evaluations it took. */
int aj_hb_floquet (aj_hb *hb, double mono[4], unsigned long *evals);
/* Solve, then measure as aj_steady_state does: extrema by Newton on the
   series, harmonics 0..so->nharm relative to sin (n (w t + so->phase)),
   THD, mean and bias from so->reference, the Floquet multipliers; t0 = 0,
   periods 0, newton the Newton steps.  The drive is P's.  With
   SO->hb_start, Newton starts from those harmonics (in place of O->start). */
int aj_hb_steady (aj_hb *hb, const aj_params *p, const aj_hb_options *o,
                  const aj_steady_options *so, aj_steady *out, aj_hb_info *info);
/* The discrete residual R (2 NHARM + 1 rows: the harmonics of
   J theta'' - T, layout as X) at X and, when JAC is not NULL, its analytic
   Jacobian dR/dX (row-major), for NHARM <= the workspace's harmonics.
   The workspace forgets the orbit the last solve found. */
int aj_hb_residual (aj_hb *hb, const aj_params *p, size_t nharm, const double x[],
                    double r[], double *jac);

/* ---------------------------------------------------------- continuation */

/* Branches of periodic orbits: the harmonic-balance equations followed
   by pseudo-arclength continuation over one parameter, with the
   stability of every point (its Floquet multipliers) and the located
   bifurcations: folds (LP), branch points (BP, where a second branch
   crosses, as at a symmetry-breaking pitchfork), period doubling (PD),
   tori (NS).  libasymjoint(3) describes the algorithm. */
typedef enum { AJ_EVENT_NONE, AJ_EVENT_LP, AJ_EVENT_BP, AJ_EVENT_PD, AJ_EVENT_NS } aj_event;
extern const char *const aj_event_names[];        /* "-", "LP", "BP", "PD", "NS" */

typedef enum
{
  AJ_BRANCH_FROM_MIN, AJ_BRANCH_FROM_MAX, AJ_BRANCH_FROM_SEED, AJ_BRANCH_FROM_BP,
  AJ_BRANCH_FROM_PD             /* the period-2 orbits from a period doubling */
} aj_branch_start;
typedef enum
{
  AJ_BRANCH_RANGE,              /* reached an end of the parameter's range */
  AJ_BRANCH_LEAVES,             /* its orbit leaves the joint's range */
  AJ_BRANCH_CLOSED,             /* came back to its first point */
  AJ_BRANCH_JOINS,              /* reached a branch point already known */
  AJ_BRANCH_STALLS,             /* no step converged, down to ds_min */
  AJ_BRANCH_POINTS,             /* max_points reached */
  AJ_BRANCH_HARMONICS           /* its orbit needs more harmonics than hmax */
} aj_branch_end;
extern const char *const aj_branch_start_names[], *const aj_branch_end_names[];

typedef struct
{
  const char *param;        /* the parameter continued: a name aj_params_set
                               takes ("freq") */
  double min, max;          /* its range (1, 40); steps in log (param) when
                               min > 0 and max >= 10 min */
  double accuracy;          /* on theta (t), rad (1e-8) */
  double ds, ds_min, ds_max;/* first, least and largest step in the
                               arclength of (theta's coefficients in rad,
                               the parameter scaled to 0..1) (0.01, 1e-7, 0.05) */
  size_t max_points;        /* per branch (5000) */
  unsigned max_branches;    /* (64) */
  int branch_switch;        /* follow the second branch at every BP, and the
                               period-2 branch at every PD of a period-1
                               branch (1) */
  double spin_limit;        /* a branch ends where its orbit leaves
                               |theta - theta_rest| <= spin_limit, rad (pi) */
  int threads;              /* two branches at a time when 2 or more, or 0
                               and OpenMP offers them (0); the rows are the
                               same either way */
} aj_cont_options;

void aj_cont_options_default (aj_cont_options *o);

typedef struct
{
  unsigned branch;          /* 1, 2, ... in the order found */
  double value;             /* the parameter */
  aj_event event;           /* at an event's located value, else NONE */
  int stable;               /* every Floquet multiplier inside the unit circle */
  size_t nharm;             /* harmonics of its series */
  aj_steady steady;         /* the orbit measured as aj_hb_steady measures it */
} aj_cont_point;

typedef struct
{
  aj_branch_start start;
  aj_branch_end end;        /* at its last point */
  aj_branch_end start_end;  /* from a seed (followed both ways): at its first */
  size_t first, count;      /* its points, aj_cont_get (first .. first + count - 1) */
  size_t events;
  double value, value_end;  /* the parameter at its first and last points */
  unsigned period;          /* drive periods in its orbits' period: 1, or 2
                               on a branch from a period doubling */
} aj_cont_branch;

typedef struct aj_cont aj_cont;
/* A workspace for series of up to HMAX harmonics (<= AJ_HB_MAX_HARMONICS). */
aj_cont *aj_cont_alloc (size_t hmax);
void aj_cont_free (aj_cont *c);
/* An orbit found by other means (a sweep's) at parameter VALUE, theta's
   harmonics 0..NHARM relative to sin (n (w t + phase)) for P's phase: the
   next run follows a branch through it unless one found already does. */
int aj_cont_seed (aj_cont *c, double value, const aj_harmonic h[], size_t nharm);
/* Follow every branch: from both ends of the range (harmonic balance from
   the linear solution), from each seed no branch passes through (both
   ways), from every BP found and then every PD of a period-1 branch (with
   O->branch_switch: the branch of period-2 orbits born there), in that
   order.
   Points are measured with SO (nharm, phase, reference).  Branches in
   branch order; GSL_EINVAL for bad options, memory's and the model's
   errors pass through (a branch that cannot go on ends; see its end). */
int aj_cont_run (aj_cont *c, const aj_params *p, const aj_cont_options *o,
                 const aj_steady_options *so);
size_t aj_cont_count (const aj_cont *c);
const aj_cont_point *aj_cont_get (const aj_cont *c, size_t i);
size_t aj_cont_branches (const aj_cont *c);
const aj_cont_branch *aj_cont_branch_get (const aj_cont *c, size_t b);
/* Torque evaluations the last run took. */
unsigned long aj_cont_evals (const aj_cont *c);

/* ------------------------------------------------------------ relaxation */

/* Passive release (asymjoint(7) section 5, paper Fig. 2). */
typedef enum { AJ_RELAX_FIRST, AJ_RELAX_SETTLE } aj_relax_criterion;
extern const char *const aj_relax_criterion_names[];   /* "first", "settle" */
typedef enum { AJ_DAMPING_OVER, AJ_DAMPING_CRITICAL, AJ_DAMPING_UNDER } aj_damping;
extern const char *const aj_damping_names[];           /* "over", "critical", "under" */

typedef struct
{
  double theta_dev;             /* initial deviation from theta*, rad (30 deg) */
  aj_relax_criterion criterion; /* first (default) or settle */
  double max_time;              /* give up after this time (1e5) */
} aj_relax_options;

void aj_relax_options_default (aj_relax_options *o);

typedef struct
{
  double tau_relax;     /* the model's relaxation time */
  double tau_lin;       /* the linear model's, in closed form */
  aj_damping damping;   /* of the linear model's eigenvalues */
  double theta_star;    /* the equilibrium released toward, rad */
  double k, c;          /* the linearisation there */
} aj_relax_result;

/* Release P's joint (drive off: no activation beyond the operating point)
   from theta* + theta_dev at rest, and find tau_relax: the first time
   (criterion first) or the last time (settle) |theta - theta*| crosses
   |theta_dev| / e, located by event detection and refined to the
   integrator's accuracy.  theta* is theta_rest with the default gravity.
   S must be a simulation of the model (its parameters are replaced).
   AJ_ENORELAX when max_time passes first. */
int aj_relax_run (aj_sim *s, const aj_params *p, const aj_relax_options *o,
                  aj_relax_result *out);

/* tau for J x'' + c x' + k x = 0, x(0) = x0, x'(0) = 0: the first or last
   time |x| = |x0| / e, from the closed-form solution (overdamped, critical
   or underdamped); J, c, k > 0. */
int aj_relax_linear (double J, double c, double k, aj_relax_criterion criterion,
                     double *tau, aj_damping *damping);

/* ------------------------------------------------------- parameter grids */

typedef enum
{
  AJ_METRIC_P2P, AJ_METRIC_BIAS, AJ_METRIC_AMP1, AJ_METRIC_PHASE1, AJ_METRIC_THD,
  AJ_METRIC_EXT, AJ_METRIC_FL, AJ_METRIC_NL_RATIO, AJ_METRIC_RELAX,
  AJ_METRIC_LIN_P2P, AJ_METRIC_RHO, AJ_METRIC_REGIME, AJ_METRIC_FLOQUET,
  AJ_METRIC_PERIODS, AJ_METRIC_EVALS,
  AJ_METRIC_WN, AJ_METRIC_ZETA, AJ_METRIC_DC_GAIN, AJ_METRIC_BANDWIDTH,
  AJ_METRIC_RESONANCE_FREQ, AJ_METRIC_RESONANCE_PEAK, AJ_METRIC_OVERSHOOT,
  AJ_METRIC_SETTLING_TIME,     /* the linear summary (aj-linear's keys) */
  AJ_NMETRICS
} aj_metric;
/* "p2p", "bias", "amp1", "phase1", "thd", "ext", "fl", "nl_ratio", "relax",
   "lin_p2p", "rho", "regime", "floquet", "periods", "evals", NULL; and the
   output column names with units ("p2p_deg", ..., "rho_db", "regime",
   "floquet", "periods", "evals").  periods and evals are the cost of the
   point's steady state: drive periods integrated (Newton iterations
   included) and right-hand-side evaluations.  floquet is
   the largest Floquet multiplier modulus of the orbit; a point whose orbit
   is unstable (floquet > 1) has every other steady-state metric NaN and
   the status AJ_EUNSTABLE; one that leaves the joint's range has only
   periods and evals (what finding that out cost) and the status
   AJ_ELEAVES.  Angle metrics are in radians in the library and degrees in
   the columns: aj_metric_is_angle. */
extern const char *const aj_metric_names[];
extern const char *const aj_metric_columns[];
int aj_metric_is_angle (aj_metric m);

/* Parameters an axis can sweep, NULL-terminated: eta_a eta_fl eta_ext
   eta_eff eta_p mu_j mu_m gamma inertia lmin freq amplitude. */
extern const char *const aj_axis_names[];

typedef struct
{
  int param;            /* index in aj_axis_names */
  double min, max;
  size_t n;             /* points, >= 1 */
  int log;              /* 1: log-spaced (min > 0), 0: linear */
} aj_axis;

/* Parse "NAME:MIN:MAX:N[:log|lin]" (log by default).  AJ_ESYNTAX for a
   malformed spec, GSL_EDOM for values out of range (MIN > MAX, a log axis
   with MIN <= 0, an end outside the parameter's range); *WHY (if not NULL)
   says which, in words. */
int aj_axis_parse (const char *spec, aj_axis *axis, const char **why);
/* The i-th value; the ends are MIN and MAX exactly. */
double aj_axis_value (const aj_axis *axis, size_t i);

typedef struct
{
  aj_axis x, y;
  aj_metric metrics[AJ_NMETRICS];
  size_t nmetrics;
  double eta_eff;                /* NaN, or re-applied at every point */
  int relax_passive;             /* relax with mu_j = 0 (as aj-relax does) */
  int start_at_rest;             /* start the steady state at (theta*, 0)
                                    instead of on the linear orbit */
  aj_relax_options relax;
  aj_sim_options sim;
  aj_steady_options steady;      /* freq, phase and reference are taken
                                    from each point's parameters */
  int threads;                   /* 0: as many as OpenMP offers; either way
                                    at most AJ_MAP_THREADS_MAX, and at most
                                    one per point */
  size_t row_first, row_step;    /* the rows (y indices) to compute: row_first,
                                    row_first + row_step, ... (0 and 1: all) */
  size_t row_count;              /* at most this many of them (0: no limit) */
} aj_map_spec;

/* The most threads aj_map_run starts, whatever aj_map_spec.threads or
   OMP_NUM_THREADS ask for. */
#define AJ_MAP_THREADS_MAX 4096

/* Defaults for every field but the axes and metrics. */
void aj_map_spec_default (aj_map_spec *m);

/* The parameters at grid point (ix, iy): BASE with the axes applied, then
   eta_eff re-applied when set (or when an axis is eta_eff). */
int aj_map_params (const aj_map_spec *m, const aj_params *base, size_t ix,
                   size_t iy, aj_params *p);

/* How many rows the spec selects. */
size_t aj_map_rows (const aj_map_spec *m);

/* Called once per row of the grid (fixed y, x varying), in grid order, one
   call at a time (from whichever thread completed the row): X[ix], Y, VALUES[ix * nmetrics + k] and STATUS[ix] (AJ_OK, or
   why that point failed: its values are NaN).  A non-zero return stops the
   map and is returned. */
typedef int (*aj_map_row_fn) (size_t iy, const double x[], double y,
                              const double values[], const int status[], void *data);

/* Evaluate every point, in parallel with OpenMP threads taking points one
   at a time (their costs differ by orders of magnitude), each thread with
   its own workspaces; rows are handed to FN in order as soon as they are
   complete, and at most a few rows are held in memory.  Only the rows the
   spec selects are computed (shards, resumed runs, MPI workers); FN gets
   their grid index IY.  With m->sim.cancel set, a point interrupted by it
   is not handed to FN (neither is its row nor any row after it) and the
   map returns AJ_EINTERRUPTED. */
int aj_map_run (const aj_map_spec *m, const aj_params *base, aj_map_row_fn fn, void *data);

#ifdef __cplusplus
}
#endif
#endif /* ASYMJOINT_H */
