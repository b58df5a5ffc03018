//! Issue 17, items 1 to 3, on a real single-node Slurm cluster (Debian's slurm-wlm and munge,
//! which `.ci/run` installs): the test starts munged, slurmctld and slurmd itself, with every
//! file under a temporary folder and free ports, and stops them by pid when it ends, also
//! when it fails (`Cluster`'s Drop).
//!
//! The reference of every comparison is the unsharded sweep run by `cosim sweep` on this
//! machine: the job array's merged summary.csv must equal it byte for byte.
//!
//! It runs when `COSIM_SLURM_TEST=1` (`cargo xtask test` sets it); then a missing Slurm is a
//! failure that says what to install.

mod common;

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::*;

/// The daemons of a one-node cluster, stopped by pid on drop.
struct Cluster {
    dir: tempfile::TempDir,
    daemons: Vec<(&'static str, Child)>,
}

impl Drop for Cluster {
    fn drop(&mut self) {
        // Jobs first (slurmd kills their processes), then the daemons, newest first.
        let _ = self.command("scancel").arg("--user=root").status();
        for (name, child) in self.daemons.iter_mut().rev() {
            if child.kill().is_err() {
                eprintln!("slurm test: {name} (pid {}) had already exited", child.id());
            }
            let _ = child.wait();
        }
    }
}

fn free_port() -> u16 {
    TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn tool(name: &str) -> PathBuf {
    for dir in ["/usr/sbin", "/usr/bin", "/usr/local/sbin", "/usr/local/bin"] {
        let p = Path::new(dir).join(name);
        if p.exists() {
            return p;
        }
    }
    panic!("`{name}` not found: install Debian's slurm-wlm and munge (`.ci/run` does)");
}

impl Cluster {
    fn conf(&self) -> PathBuf {
        self.dir.path().join("slurm.conf")
    }

    /// A Slurm client command against this cluster.
    fn command(&self, name: &str) -> Command {
        let mut c = Command::new(tool(name));
        c.env("SLURM_CONF", self.conf());
        c
    }

    fn spawn(&mut self, name: &'static str, args: &[&str]) {
        let log = std::fs::File::create(self.dir.path().join(format!("{name}.out"))).unwrap();
        let child = Command::new(tool(name))
            .args(args)
            .stdout(log.try_clone().unwrap())
            .stderr(log)
            .stdin(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {name}: {e}"));
        self.daemons.push((name, child));
    }

    fn start() -> Cluster {
        let dir = tempfile::Builder::new()
            .prefix("cosim-slurm-")
            .tempdir()
            .unwrap();
        let mut c = Cluster {
            dir,
            daemons: Vec::new(),
        };
        let d = c.dir.path().to_path_buf();
        for sub in ["munge", "state", "spool", "log"] {
            std::fs::create_dir_all(d.join(sub)).unwrap();
        }
        let key: Vec<u8> = (0..1024u32)
            .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
            .collect();
        let key_path = d.join("munge/munge.key");
        std::fs::write(&key_path, key).unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&key_path, std::fs::Permissions::from_mode(0o400)).unwrap();
        let socket = d.join("munge/munge.sock");
        let s = |p: &Path| p.display().to_string();
        c.spawn(
            "munged",
            &[
                "--foreground",
                "--force",
                &format!("--key-file={}", s(&key_path)),
                &format!("--socket={}", s(&socket)),
                &format!("--pid-file={}", s(&d.join("munge/munged.pid"))),
                &format!("--log-file={}", s(&d.join("munge/munged.log"))),
                &format!("--seed-file={}", s(&d.join("munge/seed"))),
            ],
        );
        wait_for(|| socket.exists(), "munged's socket");
        let host = String::from_utf8(Command::new("hostname").arg("-s").output().unwrap().stdout)
            .unwrap()
            .trim()
            .to_string();
        let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
        let conf = format!(
            "ClusterName=cosimtest\nSlurmctldHost={host}\nSlurmUser=root\n\
             SlurmctldPort={}\nSlurmdPort={}\nAuthType=auth/munge\nAuthInfo=socket={}\n\
             ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n\
             SelectTypeParameters=CR_Core\nSchedulerType=sched/backfill\nMpiDefault=none\n\
             JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n\
             ReturnToService=2\nStateSaveLocation={}\nSlurmdSpoolDir={}\nSlurmctldPidFile={}\n\
             SlurmdPidFile={}\nSlurmctldLogFile={}\nSlurmdLogFile={}\n\
             NodeName={host} CPUs={cpus} State=UNKNOWN\n\
             PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n",
            free_port(),
            free_port(),
            s(&socket),
            s(&d.join("state")),
            s(&d.join("spool")),
            s(&d.join("slurmctld.pid")),
            s(&d.join("slurmd.pid")),
            s(&d.join("log/slurmctld.log")),
            s(&d.join("log/slurmd.log")),
        );
        std::fs::write(c.conf(), conf).unwrap();
        let conf = s(&c.conf());
        c.spawn("slurmctld", &["-D", "-f", &conf]);
        c.spawn("slurmd", &["-D", "-f", &conf]);
        wait_for(
            || {
                c.command("sinfo")
                    .args(["-h", "-o", "%T"])
                    .output()
                    .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "idle")
            },
            "the node to be idle",
        );
        c
    }

    /// `JobState` of a job (or array task `id_k`), from scontrol.
    fn state(&self, id: &str) -> String {
        let o = self
            .command("scontrol")
            .args(["show", "job", id])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&o.stdout);
        text.split_whitespace()
            .find_map(|w| w.strip_prefix("JobState="))
            .unwrap_or("UNKNOWN")
            .to_string()
    }

    /// Waits until the job leaves the queue's pending and running states.
    fn wait_done(&self, id: &str) -> String {
        let mut state = String::new();
        wait_for(
            || {
                state = self.state(id);
                !matches!(
                    state.as_str(),
                    "PENDING" | "RUNNING" | "CONFIGURING" | "COMPLETING"
                )
            },
            &format!("job {id} to end"),
        );
        state
    }
}

fn wait_for(mut ready: impl FnMut() -> bool, what: &str) {
    let start = Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < Duration::from_secs(180),
            "timed out waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn run_ok(mut c: Command) -> String {
    let o = c.output().unwrap();
    let (out, err) = text(&o);
    assert!(o.status.success(), "{c:?}\nstdout: {out}\nstderr: {err}");
    out
}

fn cosim_cmd(cluster: &Cluster, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cosim"));
    c.args(args).env("SLURM_CONF", cluster.conf());
    c
}

/// 12 runs of FirstOrder; `stop` and `substeps` set the work per run (5000 s of 1000
/// sub-steps a step: about 1.3 s a run of a release build, so that a kill lands mid-run).
fn sweep_scenario(dir: &Path, name: &str, stop: f64, substeps: u32) -> PathBuf {
    let text = lag("")
        .replace("stop = 2.0", &format!("stop = {stop}"))
        .replace(
            "start = { k = 2.0, T = 0.5 }",
            &format!("start = {{ k = 2.0, T = 0.5, substeps = {substeps} }}"),
        )
        + "\n[sweep]\n\"lag.k\" = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]\n\"lag.T\" = [0.25, 0.5]\n";
    write_scenario(dir, name, &text)
}

/// `cosim slurm SCENARIO --shards 4 --out OUT --submit [extra]`: the array's and the merge's
/// job ids.
fn submit(cluster: &Cluster, scenario: &str, out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args = vec![
        "slurm",
        scenario,
        "--shards",
        "4",
        "--out",
        out.to_str().unwrap(),
        "--submit",
    ];
    args.extend_from_slice(extra);
    let ids: Vec<String> = run_ok(cosim_cmd(cluster, &args))
        .split_whitespace()
        .map(str::to_string)
        .collect();
    assert_eq!(ids.len(), 2, "{ids:?}");
    ids
}

#[test]
fn sharded_sweeps_on_slurm_merge_to_the_unsharded_summary_and_resume() {
    if std::env::var_os("COSIM_SLURM_TEST").is_none_or(|v| v != "1") {
        eprintln!("slurm test not run: set COSIM_SLURM_TEST=1 (cargo xtask test does)");
        return;
    }
    let cluster = Cluster::start();
    let work = tempdir();
    let w = work.path();

    // 1. `cosim slurm --submit`: a 4-task array and its dependent merge, against the
    //    unsharded sweep; the tasks write no per-run files (`--traces none --run-files
    //    none`, passed on to every task's sweep), which the merge does not need.
    let fast = sweep_scenario(w, "fast.toml", 2.0, 1);
    let f = fast.to_str().unwrap();
    run_ok(cosim_cmd(
        &cluster,
        &[
            "sweep",
            f,
            "--out",
            w.join("whole").to_str().unwrap(),
            "--jobs",
            "2",
        ],
    ));
    let out = w.join("array");
    let bare = ["--traces", "none", "--run-files", "none"];
    let ids = submit(&cluster, f, &out, &bare);
    assert_eq!(cluster.wait_done(&ids[1]), "COMPLETED", "the merge job");
    assert_eq!(
        std::fs::read(out.join("merged/summary.csv")).unwrap(),
        std::fs::read(w.join("whole/summary.csv")).unwrap(),
        "the array's merged summary differs from the unsharded sweep's"
    );
    for k in 1..=4 {
        assert!(out.join(format!("shard-{k}/summary.csv")).exists());
        assert!(
            !out.join(format!("shard-{k}/runs")).exists(),
            "shard {k} wrote runs/"
        );
    }

    // 2. A task killed mid-run: the merge never runs, `merge --missing` names the task's
    //    runs, and rerunning only those completes the sweep.
    let slow = sweep_scenario(w, "slow.toml", 5000.0, 1000);
    let s = slow.to_str().unwrap();
    let out = w.join("killed");
    let ids = submit(&cluster, s, &out, &bare);
    let task2 = format!("{}_2", ids[0]);
    wait_for(|| cluster.state(&task2) == "RUNNING", "task 2 to run");
    run_ok({
        let mut c = cluster.command("scancel");
        c.args(["--signal=KILL", &task2]);
        c
    });
    let state = cluster.wait_done(&task2);
    assert_ne!(state, "COMPLETED", "task 2 finished before it was killed");
    for k in [1, 3, 4] {
        assert_eq!(cluster.wait_done(&format!("{}_{k}", ids[0])), "COMPLETED");
    }
    // afterok can no longer be satisfied: the merge stays pending; cancel it.
    assert_eq!(cluster.state(&ids[1]), "PENDING");
    run_ok({
        let mut c = cluster.command("scancel");
        c.arg(&ids[1]);
        c
    });
    let shards: Vec<String> = (1..=4)
        .map(|k| out.join(format!("shard-{k}")).display().to_string())
        .collect();
    let mut args = vec!["merge", "--missing"];
    args.extend(shards.iter().map(String::as_str));
    // Shard 2 is runs 1, 5 and 9 (i % 4 == 1).
    assert_eq!(run_ok(cosim_cmd(&cluster, &args)).trim(), "1,5,9");
    let mut args = vec!["merge"];
    args.extend(shards.iter().map(String::as_str));
    args.extend(["--out", "unused"]);
    let o = cosim_cmd(&cluster, &args).output().unwrap();
    assert!(
        !o.status.success() && text(&o).1.contains("shard-2/summary.csv"),
        "{}",
        text(&o).1
    );

    let rerun = w.join("rerun");
    run_ok(cosim_cmd(
        &cluster,
        &[
            &[
                "sweep",
                s,
                "--runs",
                "1,5,9",
                "--out",
                rerun.to_str().unwrap(),
                "--jobs",
                "2",
            ][..],
            &bare,
        ]
        .concat(),
    ));
    let merged = w.join("resumed");
    let mut args = vec!["merge"];
    args.extend([&shards[0], &shards[2], &shards[3]].map(String::as_str));
    args.extend([rerun.to_str().unwrap(), "--out", merged.to_str().unwrap()]);
    run_ok(cosim_cmd(&cluster, &args));
    run_ok(cosim_cmd(
        &cluster,
        &[
            &[
                "sweep",
                s,
                "--out",
                w.join("slow-whole").to_str().unwrap(),
                "--jobs",
                "2",
            ][..],
            &bare,
        ]
        .concat(),
    ));
    assert_eq!(
        std::fs::read(merged.join("summary.csv")).unwrap(),
        std::fs::read(w.join("slow-whole/summary.csv")).unwrap(),
        "the resumed sweep's summary differs from the unsharded sweep's"
    );
}
