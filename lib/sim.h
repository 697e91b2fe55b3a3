/* sim.h: simulation internals shared inside lib/. */
#ifndef AJ_SIM_H
#define AJ_SIM_H
#include "asymjoint.h"

/* The model's parameters when S integrates the model, else NULL. */
const aj_params *aj__sim_params (const aj_sim *s);
#endif
