#!/bin/bash
# One shard of a study, as one task of a Slurm array (scripts/slurm/submit_study.sh
# submits it): the experiment tool with --shard TASK/COUNT, appending to its
# own CSV, so that a task that is requeued or run again resumes.
#SBATCH --job-name=gic_study
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
set -euo pipefail
: "${GIC_EXPERIMENT:?the experiment binary (submit_study.sh sets it)}"
: "${GIC_STUDY_DIR:?the folder of the study (submit_study.sh sets it)}"
task=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task}
count=${SLURM_ARRAY_TASK_COUNT:?run as a Slurm array task}
exec "$GIC_EXPERIMENT" "$@" --threads 1 --shard "$task/$count" --out "$GIC_STUDY_DIR/shard_$task.csv"
