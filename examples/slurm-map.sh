#!/bin/sh
# slurm-map.sh: the paper's Fig. 3D at 1000 x 1000 (10^6 steady states) as a
# Slurm job array of 16 shards, then one merge.  Submit with
#
#   sbatch examples/slurm-map.sh              # the array: 16 tasks
#   sbatch --dependency=afterok:JOBID --wrap 'aj-map --merge -o fig3d.dat fig3d-*.dat'
#
# Each task computes rows K, K+16, K+32, ... (--shard K/16, interleaved so
# that every task gets a share of the costly low-frequency rows) with the
# node's cores as OpenMP threads.  --resume makes a requeued or
# time-limited task continue its fig3d-K.dat.part instead of starting
# again.  The merged file equals a single run's output byte for byte.
#
# With MPI instead of an array (one manager rank plus one worker per node):
#   srun --ntasks=5 --cpus-per-task=16 aj-map ... --threads 16 -o fig3d.dat
#
#SBATCH --job-name=aj-map-fig3d
#SBATCH --array=1-16
#SBATCH --cpus-per-task=16
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=aj-map-%A-%a.log
set -eu
N=16                    # the array's size
G=${AJ_GRID:-1000}      # points per axis (the tests use a small grid)
K=${SLURM_ARRAY_TASK_ID:?run under sbatch, or set SLURM_ARRAY_TASK_ID=1..$N}
exec "${AJ_BIN:+$AJ_BIN/}aj-map" --x eta_p:1e-2:1e3:"$G" --y freq:1e-2:1e2:"$G" --metric p2p,regime,floquet \
  --accuracy 1e-3 --threads "${SLURM_CPUS_PER_TASK:-0}" --quiet \
  --shard "$K/$N" --resume -o "fig3d-$K.dat"
