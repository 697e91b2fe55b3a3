/* spectrum.h: spectrum internals shared inside lib/. */
#ifndef AJ_SPECTRUM_H
#define AJ_SPECTRUM_H
#include "asymjoint.h"

/* Harmonic n from X_n, the coefficient of x(tau) = Re sum X_n e^{i n tau}. */
void aj__harmonic_from_complex (gsl_complex x, int n, aj_harmonic *h);
#endif
