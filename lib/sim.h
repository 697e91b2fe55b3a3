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
/* The automatic method's trial of it: AJ_ENOBALANCE at once for a model
   with kinks in the state (activation gating, pull-only muscles) or
   without passive stiffness, and as soon as the orbit is seen to need
   more than a few dozen harmonics; AJ_EUNSTABLE for an unstable orbit,
   AJ_ELEAVES for one outside theta in [LO, HI].  S is left untouched
   unless it succeeds (its evaluation count aside). */
int aj__steady_hb_auto (aj_sim *s, aj_hb *hb, const aj_steady_options *o, aj_steady *out,
                        double lo, double hi);
#endif
