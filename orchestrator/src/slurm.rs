//! `cosim slurm`: a sweep as a Slurm job array and a merge job that depends on it.
//!
//! `DIR/sweep.sbatch` runs shard `$SLURM_ARRAY_TASK_ID/N` of the sweep into
//! `DIR/shard-<K>/` (array 1-N, `--jobs` = the task's CPUs); `DIR/merge.sbatch` joins the
//! shards into `DIR/merged/` and, submitted with `--dependency=afterok:<array>`, runs only
//! when every task succeeded. Logs go to `DIR/logs/`. Every path in the scripts is absolute
//! and quoted for the shell, so the jobs run from any working directory.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};
use clap::ValueEnum;

use crate::run::Output;

/// What the scripts run, and with what resources.
#[derive(Clone, Debug)]
pub struct Job {
    /// The `cosim` executable (absolute).
    pub cosim: PathBuf,
    /// The scenario file (absolute).
    pub scenario: PathBuf,
    /// `--fmu-dir`, passed on (absolute).
    pub fmu_dir: Option<PathBuf>,
    pub shards: usize,
    pub cpus_per_task: usize,
    /// `--time` of every job (Slurm's format, e.g. `01:00:00`).
    pub time: String,
    /// The output folder (absolute).
    pub out: PathBuf,
    /// What each run writes (`--traces`, `--run-files` of every shard's sweep).
    pub output: Output,
}

/// The most array tasks (Slurm's default MaxArraySize is 1001).
pub const MAX_SHARDS: usize = 1000;

/// `'text'` for a POSIX shell (a `'` becomes `'\''`).
pub fn quote(text: &str) -> String {
    format!("'{}'", text.replace('\'', "'\\''"))
}

fn path(p: &Path) -> String {
    quote(&p.display().to_string())
}

/// A Slurm time limit: minutes, or [days-]hours:minutes[:seconds], digits and `:`/`-` only.
fn check_time(t: &str) -> Result<()> {
    let ok = !t.is_empty()
        && t.len() <= 16
        && t.chars()
            .all(|c| c.is_ascii_digit() || c == ':' || c == '-')
        && t.chars().next().is_some_and(|c| c.is_ascii_digit());
    if !ok {
        bail!("--time {t:?}: expected minutes or [days-]hours:minutes[:seconds], e.g. 01:00:00");
    }
    Ok(())
}

impl Job {
    fn check(&self) -> Result<()> {
        if !(1..=MAX_SHARDS).contains(&self.shards) {
            bail!("--shards {}: from 1 to {MAX_SHARDS}", self.shards);
        }
        if !(1..=crate::batch::MAX_JOBS).contains(&self.cpus_per_task) {
            bail!(
                "--cpus-per-task {}: from 1 to {}",
                self.cpus_per_task,
                crate::batch::MAX_JOBS
            );
        }
        check_time(&self.time)
    }

    /// `--traces T --run-files F`, by their command-line names.
    fn output_args(&self) -> String {
        let name = |v: Option<clap::builder::PossibleValue>| {
            v.map(|v| v.get_name().to_string()).unwrap_or_default()
        };
        format!(
            " --traces {} --run-files {}",
            name(self.output.traces.to_possible_value()),
            name(self.output.run_files.to_possible_value())
        )
    }

    fn global(&self) -> String {
        self.fmu_dir
            .as_ref()
            .map(|d| format!(" --fmu-dir {}", path(d)))
            .unwrap_or_default()
    }

    /// sweep.sbatch: the job array.
    pub fn array_script(&self) -> String {
        format!(
            "#!/bin/bash\n\
             #SBATCH --job-name=cosim-sweep\n\
             #SBATCH --array=1-{n}\n\
             #SBATCH --cpus-per-task={c}\n\
             #SBATCH --time={t}\n\
             #SBATCH --output={logs}/sweep-%A_%a.out\n\
             set -euo pipefail\n\
             exec {cosim}{g} sweep {scenario} --shard \"$SLURM_ARRAY_TASK_ID/{n}\" \\\n    \
             --jobs \"${{SLURM_CPUS_PER_TASK:-{c}}}\"{o} --out {out}/shard-\"$SLURM_ARRAY_TASK_ID\"\n",
            n = self.shards,
            c = self.cpus_per_task,
            t = self.time,
            logs = path(&self.out.join("logs")),
            cosim = path(&self.cosim),
            g = self.global(),
            scenario = path(&self.scenario),
            o = self.output_args(),
            out = path(&self.out),
        )
    }

    /// merge.sbatch: the merge of every shard into `merged/`.
    pub fn merge_script(&self) -> String {
        let shards: Vec<String> = (1..=self.shards)
            .map(|k| path(&self.out.join(format!("shard-{k}"))))
            .collect();
        format!(
            "#!/bin/bash\n\
             #SBATCH --job-name=cosim-merge\n\
             #SBATCH --cpus-per-task=1\n\
             #SBATCH --time={t}\n\
             #SBATCH --output={logs}/merge-%j.out\n\
             set -euo pipefail\n\
             exec {cosim} merge {shards} --out {merged}\n",
            t = self.time,
            logs = path(&self.out.join("logs")),
            cosim = path(&self.cosim),
            shards = shards.join(" "),
            merged = path(&self.out.join("merged")),
        )
    }

    /// Writes both scripts (and `logs/`) into `out`; returns their paths.
    pub fn write(&self) -> Result<(PathBuf, PathBuf)> {
        self.check()?;
        let logs = self.out.join("logs");
        std::fs::create_dir_all(&logs)
            .with_context(|| format!("cannot create {}", logs.display()))?;
        let array = self.out.join("sweep.sbatch");
        let merge = self.out.join("merge.sbatch");
        for (p, text) in [(&array, self.array_script()), (&merge, self.merge_script())] {
            std::fs::write(p, text).with_context(|| format!("cannot write {}", p.display()))?;
        }
        Ok((array, merge))
    }
}

/// `sbatch --parsable [args] script`: the job id.
fn sbatch(args: &[String], script: &Path) -> Result<String> {
    let o = Command::new("sbatch")
        .arg("--parsable")
        .args(args)
        .arg(script)
        .output()
        .context("cannot run sbatch (is Slurm installed and on PATH?)")?;
    if !o.status.success() {
        bail!(
            "sbatch {} failed: {}",
            script.display(),
            String::from_utf8_lossy(&o.stderr).trim()
        );
    }
    let text = String::from_utf8_lossy(&o.stdout);
    // --parsable prints `id` or `id;cluster`.
    let id = text.trim().split(';').next().unwrap_or("").to_string();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        bail!("sbatch {}: unexpected output {text:?}", script.display());
    }
    Ok(id)
}

/// Submits the array, then the merge with `--dependency=afterok:<array>`: the two job ids.
pub fn submit(array: &Path, merge: &Path) -> Result<(String, String)> {
    let a = sbatch(&[], array)?;
    let m = sbatch(&[format!("--dependency=afterok:{a}")], merge)?;
    Ok((a, m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn job() -> Job {
        Job {
            cosim: "/opt/cosim/bin/cosim".into(),
            scenario: "/data/it's here/tuning.toml".into(),
            fmu_dir: Some("/data/fmu".into()),
            shards: 8,
            cpus_per_task: 4,
            time: "01:00:00".into(),
            out: "/scratch/out".into(),
            output: Output {
                traces: crate::run::Traces::None,
                run_files: crate::run::RunFiles::None,
            },
        }
    }

    /// The scripts, checked line by line against what Slurm and bash need: the array range,
    /// the shard of each task, quoted paths (a `'` in a path survives the shell).
    #[test]
    fn scripts_run_each_shard_and_merge_them() {
        let j = job();
        let a = j.array_script();
        assert!(
            a.starts_with("#!/bin/bash\n#SBATCH --job-name=cosim-sweep\n#SBATCH --array=1-8\n"),
            "{a}"
        );
        assert!(
            a.contains("#SBATCH --cpus-per-task=4\n#SBATCH --time=01:00:00\n"),
            "{a}"
        );
        assert!(
            a.contains("#SBATCH --output='/scratch/out/logs'/sweep-%A_%a.out\n"),
            "{a}"
        );
        assert!(
            a.contains("exec '/opt/cosim/bin/cosim' --fmu-dir '/data/fmu' sweep '/data/it'\\''s here/tuning.toml' --shard \"$SLURM_ARRAY_TASK_ID/8\""),
            "{a}"
        );
        assert!(
            a.contains(
                "--jobs \"${SLURM_CPUS_PER_TASK:-4}\" --traces none --run-files none --out '/scratch/out'/shard-\"$SLURM_ARRAY_TASK_ID\"\n"
            ),
            "{a}"
        );
        let m = j.merge_script();
        assert!(
            m.contains(
                "exec '/opt/cosim/bin/cosim' merge '/scratch/out/shard-1' '/scratch/out/shard-2'"
            ),
            "{m}"
        );
        assert!(
            m.contains("'/scratch/out/shard-8' --out '/scratch/out/merged'\n"),
            "{m}"
        );
    }

    #[test]
    fn bad_resources_are_refused() {
        for (f, needle) in [
            (
                Box::new(|j: &mut Job| j.shards = 0) as Box<dyn Fn(&mut Job)>,
                "--shards 0",
            ),
            (Box::new(|j: &mut Job| j.shards = 5000), "--shards 5000"),
            (
                Box::new(|j: &mut Job| j.cpus_per_task = 0),
                "--cpus-per-task 0",
            ),
            (
                Box::new(|j: &mut Job| j.time = "1h; rm -rf /".into()),
                "--time",
            ),
            (Box::new(|j: &mut Job| j.time = String::new()), "--time"),
        ] {
            let mut j = job();
            f(&mut j);
            let e = format!("{:#}", j.check().unwrap_err());
            assert!(e.contains(needle), "{e}");
        }
        assert!(check_time("2-12:00:00").is_ok() && check_time("90").is_ok());
    }
}
