/* map-mpi.h: aj-map across MPI ranks (built when configure finds MPI). */
#ifndef AJ_MAP_MPI_H
#define AJ_MAP_MPI_H

#include "asymjoint.h"

/* Join MPI when started by an MPI launcher (mpirun, srun): 1, with RANK and
   SIZE set; 0 for a plain run (rank 0 of 1, MPI untouched); -1 when
   MPI_Init fails. */
int aj_map_mpi_init (int *argc, char ***argv, int *rank, int *size);
/* Leave MPI, if it was joined. */
void aj_map_mpi_finalize (void);
/* End every rank at once (after a fatal error on one). */
void aj_map_mpi_abort (int code) __attribute__ ((noreturn));

/* Rank 0: hand the rows M selects to the other ranks as they ask, and pass
   the results to FN in grid order, as aj_map_run does; FN's non-zero stops
   the run and is returned. */
int aj_map_mpi_manage (const aj_map_spec *m, const aj_params *base, aj_map_row_fn fn,
                       void *data);
/* Any other rank: compute the rows rank 0 hands out until it says done. */
int aj_map_mpi_work (const aj_map_spec *m, const aj_params *base);

#endif
