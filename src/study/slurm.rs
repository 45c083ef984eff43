//! `--emit-slurm`: a Slurm job-array script for a study, so a user with a
//! cluster runs it with the scheduler they already have — one array task per
//! shard, then `injury-sim study merge` on the shard folders.

use std::path::Path;

/// The script: `tasks` array tasks, task `k` running shard `k+1/tasks` of
/// `study` into `out/shard_k` with `cpus` threads. Paths are written as
/// given (make them absolute for a cluster's shared file system).
pub fn script(
    study: &Path,
    out: &Path,
    data_root: &Path,
    tasks: usize,
    cpus: usize,
    runs: usize,
) -> String {
    let q = |p: &Path| format!("'{}'", p.display().to_string().replace('\'', r"'\''"));
    let log = out.join("slurm_%A_%a.log").display().to_string();
    let (study, out, root) = (q(study), q(out), q(data_root));
    format!(
        "#!/bin/bash
# Slurm job array for the injury-sim study {study} ({runs} runs in {tasks} shards).
# Submit with:   sbatch study.slurm
# When every task has finished, join the shards (plots and summary included):
#   injury-sim study merge {out}/shard_* --out {out}
# or submit that as a dependent job:
#   sbatch --dependency=afterok:JOBID --wrap \"injury-sim study merge {out}/shard_* --out {out}\"
#SBATCH --job-name=injury-sim-study
#SBATCH --array=0-{last}
#SBATCH --cpus-per-task={cpus}
#SBATCH --output={log}

set -euo pipefail
export INJURY_SIM_DATA={root}
INJURY_SIM=${{INJURY_SIM:-injury-sim}}
mkdir -p {out}
# --resume: a requeued task goes on with the runs it had not finished.
\"$INJURY_SIM\" study {study} --shard $((SLURM_ARRAY_TASK_ID + 1))/{tasks} \\
    --jobs \"${{SLURM_CPUS_PER_TASK:-{cpus}}}\" --resume --out {out}/shard_$SLURM_ARRAY_TASK_ID
",
        last = tasks - 1,
    )
}
