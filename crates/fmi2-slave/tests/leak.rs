//! No memory leak over 10,000 instantiate / setup / step / FMU-state / free cycles of the
//! example FMU: glibc's heap statistics (`mallinfo2`) before and after must agree within a
//! few KiB. (One test in its own binary, so no other test thread allocates meanwhile.)
//! `FMI2_LEAK_CYCLES` overrides the count (for example under valgrind).

mod common;

use common::{Lib, Log, vr};
use fmi2_slave::ffi::fmi2FMUstate;

#[repr(C)]
struct MallInfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

unsafe extern "C" {
    fn mallinfo2() -> MallInfo2;
}

/// Bytes in use on the heap (small blocks + mmapped blocks).
fn in_use() -> usize {
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

fn cycle(lib: &Lib, log: &Log, i: usize) {
    let c = lib.instantiate(log, false);
    assert!(!c.is_null());
    assert_eq!(
        lib.set_real(c, &[vr::T, vr::K], &[0.5, 1.0 + i as f64 * 1e-4]),
        0
    );
    assert_eq!(lib.set_string(c, &[vr::LABEL], &["cycle"]), 0);
    assert_eq!(lib.setup(c, 0.0, None), 0);
    assert_eq!(lib.enter_init(c), 0);
    assert_eq!(lib.exit_init(c), 0);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(lib.get_state(c, &mut s), 0);
    for n in 0..10 {
        assert_eq!(lib.set_real(c, &[vr::U], &[1.0]), 0);
        assert_eq!(lib.do_step(c, n as f64 * 0.01, 0.01), 0);
    }
    let mut y = [0.0];
    assert_eq!(lib.get_real(c, &[vr::Y], &mut y), 0);
    let mut strings = [std::ptr::null(); 1];
    assert_eq!(lib.get_string(c, &[vr::LABEL], &mut strings), 0);
    let mut n = 0;
    assert_eq!(lib.state_size(c, s, &mut n), 0);
    let mut bytes = vec![0u8; n];
    assert_eq!(lib.serialize(c, s, &mut bytes), 0);
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(lib.deserialize(c, &bytes, &mut s2), 0);
    assert_eq!(lib.set_state(c, s2), 0);
    assert_eq!(lib.free_state(c, &mut s), 0);
    assert_eq!(lib.free_state(c, &mut s2), 0);
    // An error path too: rejected value, then Error state.
    assert_eq!(lib.set_real(c, &[vr::T], &[-1.0]), 3);
    assert_eq!(lib.terminate(c), 3);
    lib.free(c);
}

#[test]
fn no_leak_over_10000_cycles() {
    let cycles: usize = std::env::var("FMI2_LEAK_CYCLES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    let lib = common::lib();
    let log = Log::default();
    for i in 0..100 {
        cycle(&lib, &log, i);
    }
    log.take();
    let before = in_use();
    for i in 0..cycles {
        cycle(&lib, &log, i);
        // The test's own log (two error messages a cycle) is emptied every cycle so that
        // its growth does not blur the measurement.
        log.take();
    }
    log.take();
    let after = in_use();
    let growth = after as i64 - before as i64;
    println!("heap in use before {before} B, after {cycles} cycles {after} B: growth {growth} B");
    assert!(
        growth < 16 * 1024,
        "heap grew by {growth} bytes over {cycles} cycles"
    );
}
