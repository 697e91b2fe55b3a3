/* map-merge.h: aj-map --merge. */
#ifndef AJ_MAP_MERGE_H
#define AJ_MAP_MERGE_H

#include "cli.h"

/* Check that FILES are the complete shards K/N, K = 1..N, of one run and
   write the grid they make to the tool's output (exit status; a mismatch,
   a missing or incomplete shard exits 2 with one line saying which). */
int aj_map_merge (struct aj_cli *cli, int nfiles, char **files);

#endif
