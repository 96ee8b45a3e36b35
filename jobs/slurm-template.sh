#!/usr/bin/env bash
# SLURM form of the figure jobs: sbatch [--ntasks N] jobs/slurm-template.sh JOB [job options]
# e.g. sbatch --ntasks 64 jobs/slurm-template.sh fig5-multiple -m 100
# The job's mpiexec gets the allocation's task count; everything else is as for a plain run.
#SBATCH --job-name=spherofiber
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
#SBATCH --output=spherofiber-%j.log
set -euo pipefail
job=${1:?usage: sbatch jobs/slurm-template.sh JOB [options]}
shift
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"
exec bash "jobs/$job.sh" -n "${SLURM_NTASKS:-1}" "$@"
