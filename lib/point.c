/* point.c: one operating point's pipeline, shared by aj-sweep, aj-map and
   aj-sim --steady: linearise once per model, then per frequency the linear
   prediction and the steady state started on the linear orbit. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include "internal.h"

struct aj_point
{
  aj_params p;                  /* the set model */
  int ready;                    /* aj_point_set_params succeeded */
  aj_steady_options steady;     /* the caller's, rates from the linearisation */
  aj_response *resp;
  aj_sim *sim;
  aj_steady_ws *ws;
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

int
aj_point_eval (aj_point *pt, double freq, const double y0[AJ_DIM], unsigned what,
               aj_point_result *out)
{
  if (!pt->ready)
    AJ_FAIL (GSL_EINVAL);
  int status;
  size_t nharm = pt->steady.nharm;
  if ((what & AJ_POINT_LINEAR)
      && (status = aj_response_eval (pt->resp, freq, nharm, out->lin_h, &out->lin)))
    return status;
  if (!(what & AJ_POINT_STEADY))
    return AJ_OK;
  aj_params q = pt->p;
  aj_steady_options so = pt->steady;
  double start[AJ_DIM];
  q.freq = so.freq = freq;
  if (y0 != NULL)
    start[0] = y0[0], start[1] = y0[1], so.balance = 0;
  else if ((status = aj_response_orbit_start (pt->resp, freq, start)))
    return status;
  if ((status = aj_sim_set_params (pt->sim, &q)) || (status = aj_sim_reset (pt->sim, 0, start)))
    return status;
  status = aj_steady_state (pt->sim, pt->ws, &so, &out->steady);
  aj_sim_stats_get (pt->sim, &out->cost);
  if (status)
    return status;
  /* Not the attractor: a motion no joint shows for long. */
  if (out->steady.unstable)
    AJ_FAIL (AJ_EUNSTABLE);
  return AJ_OK;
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
