//! The master's stepping loop allocates nothing: the number of heap allocations of a run
//! does not grow with its number of steps (counted by a global allocator in this test
//! binary; the FMU's own allocations happen in its library).

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use common::*;
use orchestrator::hook::NoHook;
use orchestrator::master::Profiling;
use orchestrator::{plan, run, scenario::Scenario};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const SCENARIO: &str = r#"
stop = STOP
step = 0.001
connections = ["a.y -> b.u"]
record = ["a.y", "a.steps", "a.settled", "b.y", "b.e[1..2]"]
[[instances]]
name = "a"
fmu = "{FMU}"
[[instances]]
name = "b"
fmu = "{FMU}"
[[sources]]
type = "minimum_jerk"
position = "a.u"
waypoints = [{ t = 0.0, pose = [0.0] }, { t = 0.05, pose = [1.0] }]
"#;

fn allocations(dir: &std::path::Path, stop: &str, profiling: Profiling) -> usize {
    let text = SCENARIO.replace("STOP", stop);
    let path = write_scenario(dir, &format!("s{stop}.toml"), &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    let out = dir.join(format!("out{stop}{profiling:?}"));
    let execute = || run::execute_with(&p, run::Mode::Fmi, &out, false, profiling, &NoHook);
    // Warm up (the logger, thread-locals), then count one run.
    execute().unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let r = execute().unwrap();
    let n = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert!(r.error.is_none());
    n
}

/// Plain and profiled (by steps, by exchange: `cosim bench`'s runs) alike.
#[test]
fn the_stepping_loop_does_not_allocate() {
    let dir = tempdir();
    for profiling in [Profiling::Off, Profiling::Steps, Profiling::Exchange] {
        let short = allocations(dir.path(), "0.1", profiling);
        let long = allocations(dir.path(), "2.0", profiling);
        // 100 vs 2000 steps: metrics and files are written once per run; the difference may
        // only come from the metrics' per-run vectors, never per step.
        eprintln!("allocations ({profiling:?}): {short} (100 steps), {long} (2000 steps)");
        assert!(
            long <= short + 2,
            "{profiling:?}: {short} allocations for 100 steps, {long} for 2000"
        );
    }
}
