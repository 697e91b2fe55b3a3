/* point.c: one operating point's pipeline, shared by aj-sweep, aj-map and
   aj-sim --steady: linearise once per model, then per frequency the linear
   prediction and the steady state started on the linear orbit (or, in a
   slow sweep, on the orbit found at the frequency before). */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "internal.h"
#include "sim.h"

struct aj_point
{
  aj_params p;                  /* the set model */
  int ready;                    /* aj_point_set_params succeeded */
  aj_steady_options steady;     /* the caller's, rates from the linearisation */
  aj_response *resp;
  aj_sim *sim;
  aj_steady_ws *ws;
  int followed;                 /* the last AJ_POINT_FOLLOW evaluation found an orbit: */
  double orbit_y0[AJ_DIM];      /* its state at drive phase 0 */
  aj_harmonic orbit_h[AJ_MAX_HARMONICS + 1];  /* its harmonics 0..steady.nharm */
};

aj_point *
aj_point_alloc (const aj_params *p, const aj_sim_options *sim, const aj_steady_options *steady)
{
  aj_point *pt = calloc (1, sizeof *pt);
  if (pt == NULL)
    return NULL;
  pt->p = *p;
  pt->steady = *steady;
  /* FFTW's planner is not thread-safe: callers that make points in
     parallel (aj_map_run) serialise this part. */
#pragma omp critical (aj_fftw_planner)
  {
    pt->resp = aj_response_alloc (AJ_RESPONSE_SAMPLES);
    pt->ws = aj_steady_ws_alloc (steady->samples);
  }
  pt->sim = aj_sim_alloc (p, sim);
  if (pt->resp && pt->ws && pt->sim)
    return pt;
  aj_point_free (pt);
  return NULL;
}

void
aj_point_free (aj_point *pt)
{
  if (pt == NULL)
    return;
#pragma omp critical (aj_fftw_planner)
  {
    aj_response_free (pt->resp);
    aj_steady_ws_free (pt->ws);
  }
  aj_sim_free (pt->sim);
  free (pt);
}

int
aj_point_set_params (aj_point *pt, const aj_params *p)
{
  pt->ready = 0;
  pt->followed = 0;
  int status = aj_response_setup (pt->resp, p);
  if (status)
    return status;
  pt->p = *p;
  pt->steady.phase = p->phase;
  pt->steady.reference = p->theta_rest;
  aj_steady_options_linear (&pt->steady, aj_response_linear (pt->resp));
  pt->ready = 1;
  return AJ_OK;
}

/* Keep the orbit ST just found at FREQ as the next AJ_POINT_FOLLOW start:
   its harmonics, and its state at drive phase 0, which is ST's y0 when its
   t0 is a period boundary (shooting from the start, harmonic balance) and
   otherwise (a transient let die first shifts the periods) the state the
   orbit reaches at the next boundary, integrated on from y0. */
static int
remember_orbit (aj_point *pt, double freq, const aj_steady *st)
{
  double cycles = st->t0 * freq, boundary = ceil (cycles);
  if (fabs (cycles - round (cycles)) <= 1e-9 * fmax (1, cycles))
    pt->orbit_y0[0] = st->y0[0], pt->orbit_y0[1] = st->y0[1];
  else
    {
      int status;
      if ((status = aj_sim_reset (pt->sim, st->t0, st->y0))
          || (status = aj_sim_run (pt->sim, boundary / freq, NULL, NULL)))
        return status;
      aj_sim_state (pt->sim, pt->orbit_y0);
    }
  for (size_t k = 0; k <= pt->steady.nharm; k++)
    pt->orbit_h[k] = st->h[k];
  pt->followed = 1;
  return AJ_OK;
}

static int
eval (aj_point *pt, double freq, const double y0[AJ_DIM], unsigned what,
      aj_point_result *out)
{
  if (!pt->ready)
    AJ_FAIL (GSL_EINVAL);
  int status;
  size_t nharm = pt->steady.nharm;
  /* A following search starts from the last one's orbit, and is the next
     one's only if it succeeds. */
  int follow = (what & AJ_POINT_FOLLOW) && (what & AJ_POINT_STEADY), seeded = follow && pt->followed;
  if (follow)
    pt->followed = 0;
  if ((what & AJ_POINT_LINEAR)
      && (status = aj_response_eval (pt->resp, freq, nharm, out->lin_h, &out->lin)))
    return status;
  if (!(what & AJ_POINT_STEADY))
    return AJ_OK;
  aj_params q = pt->p;
  aj_steady_options so = pt->steady;
  double start[AJ_DIM], reach = 0, t0 = 0;
  q.freq = so.freq = freq;
  if ((status = aj_sim_set_params (pt->sim, &q)))
    return status;
  if (seeded)
    {
      start[0] = pt->orbit_y0[0], start[1] = pt->orbit_y0[1];
      so.hb_start = pt->orbit_h;
      so.balance = 0;         /* the search runs from the orbit followed */
    }
  else if (y0 != NULL)
    start[0] = y0[0], start[1] = y0[1], so.balance = 0;
  else
    {
      /* On the linear orbit as long before t = 0 as the search lets a
         transient die first, so that its periods start at a boundary
         (aj__steady_settle) */
      t0 = -aj__steady_settle (pt->sim, &so);
      if ((status = aj__response_orbit (pt->resp, freq, t0, start, &reach)))
        return status;
    }
  /* From the linear orbit, the motion it reaches (Rodas4's tolerance where
     the motion crosses zero, the start included). */
  aj__sim_expect_motion (pt->sim, reach);
  if ((status = aj_sim_reset (pt->sim, t0, start)))
    return status;
  status = aj_steady_state (pt->sim, pt->ws, &so, &out->steady);
  aj_sim_stats_get (pt->sim, &out->cost);
  if (status == AJ_OK && out->steady.unstable && seeded && so.method != AJ_STEADY_INTEGRATE)
    {
      /* Newton went from the orbit followed to an unstable one beside it
         (past a branch point: the symmetric orbit the asymmetric pair
         leaves): a slow sweep shows the motion, integrated from there. */
      aj_sim_stats first = out->cost;
      unsigned long periods = out->steady.periods;
      so.method = AJ_STEADY_INTEGRATE;
      if ((status = aj_sim_reset (pt->sim, t0, start)))
        return status;
      status = aj_steady_state (pt->sim, pt->ws, &so, &out->steady);
      aj_sim_stats_get (pt->sim, &out->cost);
      out->cost.steps += first.steps;
      out->cost.rhs_evals += first.rhs_evals;
      out->cost.jac_evals += first.jac_evals;
      out->steady.periods += periods;
    }
  if (status)
    return status;
  /* Not the attractor: a motion no joint shows for long. */
  if (out->steady.unstable)
    AJ_FAIL (AJ_EUNSTABLE);
  if (follow && (status = remember_orbit (pt, freq, &out->steady)))
    return status;
  return AJ_OK;
}

int
aj_point_eval (aj_point *pt, double freq, const double y0[AJ_DIM], unsigned what,
               aj_point_result *out)
{
  int status = eval (pt, freq, y0, what, out);
  /* The motion the linear orbit reaches was this search's hint alone: a
     later run of aj_point_sim (from rest, say) starts from nothing seen. */
  if (pt->ready)
    aj__sim_expect_motion (pt->sim, 0);
  return status;
}

int
aj_point_summary (aj_point *pt, aj_summary *s)
{
  if (!pt->ready)
    AJ_FAIL (GSL_EINVAL);
  return aj__summary_of (pt->resp, pt->p.freq, s);
}

const aj_linear *
aj_point_linear (const aj_point *pt)
{
  return aj_response_linear (pt->resp);
}

aj_sim *
aj_point_sim (aj_point *pt)
{
  return pt->sim;
}
