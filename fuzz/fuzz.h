/* fuzz.h: what the fuzz targets share.  Each defines LLVMFuzzerTestOneInput;
   built with --enable-fuzzing it is linked with libFuzzer, otherwise with
   replay.c, which runs it on the files named (make check replays the
   committed corpus and every crash input kept as a regression). */
#ifndef AJ_FUZZ_H
#define AJ_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <gsl/gsl_errno.h>

int LLVMFuzzerTestOneInput (const uint8_t *data, size_t size);

/* A broken invariant: say which and abort, so the fuzzer keeps the input. */
#define fuzz_fail(...) \
  (fprintf (stderr, "fuzz: " __VA_ARGS__), fputc ('\n', stderr), abort ())

#endif
