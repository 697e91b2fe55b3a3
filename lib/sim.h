/* sim.h: simulation internals shared inside lib/. */
#ifndef AJ_SIM_H
#define AJ_SIM_H
#include "asymjoint.h"

/* The model's parameters when S integrates the model, else NULL. */
const aj_params *aj__sim_params (const aj_sim *s);
/* aj_sim_reset without clearing the work counters (a restart inside one
   computation). */
int aj__sim_restart (aj_sim *s, double t0, const double y0[AJ_DIM]);
/* The relative tolerance per step. */
double aj__sim_rtol (const aj_sim *s);
/* The state at t inside SEG: the quintic Hermite interpolant, or for an
   implicit stepper a cubic in theta from the end states alone (on the
   model, whose step cap keeps it within rtol) or one step integrated there
   (aj_sim_segment_exact, another system).  On a stiff problem an implicit
   stepper's steps are long and its states off the slow manifold by its
   tolerance, so the model's derivatives at the step ends (lambda times
   that offset) are not fit to interpolate with. */
int aj__sim_value (aj_sim *s, const aj_sim_segment *seg, double t, double y[AJ_DIM]);
/* An event function of the state Y (theta first) at T: its value into *G
   and, unless DG is NULL, its time derivative along the motion into *DG. */
typedef int (*aj__sim_event_fn) (aj_sim *s, double t, const double y[AJ_DIM], void *data,
                                 double *g, double *dg);
/* A zero of an event function at T, the state there Y; DIR -1 where g
   falls through zero, +1 where it rises.  Nonzero ends the search. */
typedef int (*aj__sim_zero_fn) (double t, const double y[AJ_DIM], int dir, void *data);
/* The zeros of G inside the step SEG (an observer's) falling through zero
   (DIR < 0: g > 0 then g <= 0), rising (DIR > 0) or both (0): the sign of
   G at five points across the step (aj__sim_value, the ends exact), each
   change located to a few ulps by regula falsi (the same bracket as the
   model's state events inside the stepper) on aj__sim_value, then by
   Newton on exact states (aj_sim_segment_exact).  ZERO is called for each
   in time order, with DATA as G is; its nonzero return ends the search
   and is returned. */
int aj__sim_locate (aj_sim *s, const aj_sim_segment *seg, aj__sim_event_fn g, int dir,
                    aj__sim_zero_fn zero, void *data);
/* aj_sim_run without an observer but with the steps one would take: the
   dense-output step cap kept, so that the states reached are those an
   observed run reaches. */
int aj__sim_run_capped (aj_sim *s, double t_end);
/* The right-hand side at (t, y), y[0] being theta (counted as work). */
int aj__sim_rhs (aj_sim *s, double t, const double y[AJ_DIM], double dydt[AJ_DIM]);
/* Override the largest step (0: back to the default cap). */
void aj__sim_set_hmax (aj_sim *s, double hmax);
/* Fail with AJ_ELEAVES at the end of any step (aj_sim_run, capped or
   not, and the period map) where theta is outside [LO, HI]; -INFINITY,
   INFINITY (as allocated): never. */
void aj__sim_set_range (aj_sim *s, double lo, double hi);
/* The period map and its derivative: integrate the state and the
   variational equations (using the analytic Jacobian) from (t0, y0) over
   T, giving y(t0 + T) and the monodromy matrix M (row-major 2 x 2), and
   the range of theta at the step ends (AJ_ELEAVES outside
   aj__sim_set_range's).  The simulation's own state is not touched. */
int aj__sim_period_map (aj_sim *s, double t0, double period, const double y0[AJ_DIM],
                        double yT[AJ_DIM], double m[4], double *lo, double *hi);
/* Count N right-hand-side evaluations made outside the integrator (the
   model's torque in harmonic balance) as the simulation's own work. */
void aj__sim_count (aj_sim *s, unsigned long n);
/* The Floquet multipliers of the monodromy matrix M into OUT (steady.c). */
void aj__steady_multipliers (const double m[4], aj_steady *out);
/* aj_steady_state by harmonic balance (hb.c): the model and the accuracy
   (rtol, the half of p2p's that --accuracy asks for) from S, which is
   left on the orbit at its current time. */
int aj__steady_hb (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out);
/* Harmonic balance at a size of the caller's choosing (continuation.c):
   the residual and Jacobian of the series X of H harmonics at N samples
   (a power of two >= 4 H) for P; X adopted as the orbit found (then
   aj_hb_floquet, aj_hb_state, aj_hb_harmonics see it); the orbit's
   measurement as aj_hb_steady makes it (*EVALS: Floquet's evaluations;
   COARSE: the monodromy in one pass at the series' resolution, not
   refined, for an orbit whose multipliers cannot be resolved anyway). */
int aj__hb_eval (aj_hb *hb, const aj_params *p, size_t h, size_t n, const double x[],
                 double r[], double *jac);
int aj__hb_adopt (aj_hb *hb, const aj_params *p, size_t h, size_t n, const double x[]);
/* dR/df at the series X of the last aj__hb_eval, in closed form (R depends
   on f only through w: the inertia's J w^2 k^2 and omega = w dtheta/dtau
   in the torque), into DR (2 H + 1). */
void aj__hb_dfreq (aj_hb *hb, const double x[], double dr[]);
int aj__hb_measure (aj_hb *hb, const aj_steady_options *so, int coarse, aj_steady *out,
                    unsigned long *evals);
/* The series X (aj_hb_residual's layout) of an orbit's harmonics 0..NHARM
   relative to sin (n (w t + phase0)), for a series in tau = w t + phase,
   SHIFT = phase - phase0. */
void aj__hb_from_harmonics (const aj_harmonic h[], size_t nharm, double shift, double x[]);
/* Series of Q drive periods from here on (continuation's period-doubled
   branches; 1 as allocated): the series is in tau = (w t + phase) / Q, the
   drive at Q tau, the Floquet multipliers those of the Q T orbit, and
   aj__hb_measure's harmonics the drive's (the series' Q n) with the
   extrema and mean over Q T.  A change forgets the series. */
void aj__hb_set_periods (aj_hb *hb, unsigned q);
/* The series last solved for or adopted (NULL if none), and its size. */
const double *aj__hb_series (const aj_hb *hb, size_t *h, size_t *n);
/* The samples for H harmonics at RATIO samples a harmonic (a power of two). */
size_t aj__hb_samples_for (size_t h, size_t ratio);
/* The automatic method's trial of it: AJ_ENOBALANCE at once for a model
   with kinks in the state (activation gating, pull-only muscles) or
   without passive stiffness, and as soon as the orbit is seen to need
   more than a few dozen harmonics; AJ_EUNSTABLE for an unstable orbit,
   AJ_ELEAVES for one outside theta in [LO, HI].  S is left untouched
   unless it succeeds (its evaluation count aside). */
int aj__steady_hb_auto (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out,
                        double lo, double hi);
/* How long aj_steady_state from the state S is in lets a transient die
   before its first period (a transient that dies well within a period,
   the linear decay rate known; 0: none, and always for shooting, which
   starts where it is).  A caller that can start the search that long
   before a period boundary (aj_point, from the linear orbit) makes the
   periods start on one, where the drive crosses zero: on a slow stiff
   orbit the clip's kinks ring there, and a period started after them
   crosses three pairs of kinks instead of two. */
double aj__steady_settle (const aj_sim *s, const aj_steady_options *o);
/* The Rosenbrock stepper of rosenbrock.c (AJ_STEPPER_RODAS4), and its
   error control: errors measured as angles, omega's divided by RATE
   (aj__control_angle_rate; 1 until set). */
extern const gsl_odeiv2_step_type *const aj__step_rodas4;
gsl_odeiv2_control *aj__control_angle_new (double atol, double rtol);
void aj__control_angle_rate (gsl_odeiv2_control *c, double rate);
/* Forget the motion seen (its floor on the state's size): a new run,
   expected to reach |theta - theta_rest| = MOTION (0: nothing known). */
void aj__control_angle_reset (gsl_odeiv2_control *c, double motion);
/* The motion S's runs are expected to reach, |theta - theta_rest| at the
   most, rad: Rodas4's error control takes its floor on the state's size
   from it before a run has reached it (at a run's start the motion seen
   is nothing, and a start at a zero crossing of the drive held the clip's
   ringing there to the absolute tolerance).  Reset to 0 by
   aj_sim_set_params and at the end of the aj_point_eval that set it. */
void aj__sim_expect_motion (aj_sim *s, double motion);
#endif
