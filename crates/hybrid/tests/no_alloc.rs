//! No heap allocation in a tick (panda and Cartesian mode, switching with every
//! initialisation, the estimator on), checked with a global allocator that counts the
//! allocations of the test's own thread (the test harness allocates on others).

// Tests build parameter sets by mutating the defaults, which reads better than one literal.
#![allow(clippy::field_reassign_with_default)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use hybrid::{Controller, Inputs, NMode, NStiffness, Params, RobotMode, SwitchInit, Vector6};

struct Counting;

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn tick_does_not_allocate() {
    for mode in [RobotMode::Panda, RobotMode::Cartesian] {
        for init in [
            SwitchInit::Ott,
            SwitchInit::Algebraic,
            SwitchInit::Differential,
            SwitchInit::Iterative,
            SwitchInit::Exact,
        ] {
            let mut p = Params::default();
            p.robot_mode = mode;
            p.switch_init = init;
            p.n_mode = NMode::Proposed;
            p.n_stiffness = NStiffness::Estimated;
            p.delta0 = Vector6::repeat(0.01);
            p.est_k_init = Vector6::repeat(1500.0);
            let mut c = Controller::new(p).unwrap();
            let mut u = Inputs::default();
            u.mx_in = Vector6::repeat(2.0);
            let before = ALLOCS.with(|c| c.get());
            let mut sum = 0.0;
            for k in 0..200 {
                let t = k as f64 * 1e-3;
                u.x0[2] = 0.01 * t.sin();
                u.dx0[2] = 0.01 * t.cos();
                u.f_ext[2] = 5.0 + 3.0 * (10.0 * t).sin();
                u.x_in[2] = -0.001 * (10.0 * t).sin();
                sum += c.tick(&u, 1e-3).unwrap().f_ctrl[2];
                // a rejected tick does not allocate either
                let mut bad = u.clone();
                bad.f_ext[0] = f64::NAN;
                assert!(c.tick(&bad, 1e-3).is_err());
            }
            assert!(sum.is_finite());
            assert_eq!(ALLOCS.with(|c| c.get()) - before, 0, "{mode:?} {init:?}");
        }
    }
}
