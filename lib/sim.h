/* sim.h: simulation internals shared inside lib/. */
#ifndef AJ_SIM_H
#define AJ_SIM_H
#include "asymjoint.h"

/* The model's parameters when S integrates the model, else NULL. */
const aj_params *aj__sim_params (const aj_sim *s);
/* Override the largest step (0: back to the default cap). */
void aj__sim_set_hmax (aj_sim *s, double hmax);
#endif
