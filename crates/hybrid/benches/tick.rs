//! One controller tick in panda mode with the full model (FK, J, J'q', M, C q', g, Mx by eq. 5,
//! torque mapping with null space and limits), against the model evaluation alone as the
//! baseline measured in the same run; plus one Cartesian-mode tick.
//!
//! `CARGO_TARGET_DIR=/work/target-hybrid cargo bench -p hybrid --bench tick`

// Tests build parameter sets by mutating the defaults, which reads better than one literal.
#![allow(clippy::field_reassign_with_default)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hybrid::{Controller, Inputs, NMode, Params, RobotMode, SwitchInit, Vector6, Vector7};

fn inputs() -> Inputs {
    let mut u = Inputs::default();
    u.q = Vector7::from_column_slice(&panda::READY_POSE) + Vector7::repeat(0.05);
    u.dq = Vector7::from_fn(|i, _| 0.02 * (i as f64 + 1.0));
    let model = panda::Panda::gaz2019();
    let mut data = panda::Data::new(&model);
    panda::compute_all_terms(&model, &mut data, &u.q, &u.dq).unwrap();
    u.x0 = data.pose;
    u.x0[2] -= 0.01;
    u.dx0[2] = -0.02;
    u.ddx0[2] = 0.1;
    u.f_ext[2] = 8.0;
    u.k_env[2] = 1500.0;
    u
}

fn bench(c: &mut Criterion) {
    let u = inputs();
    let model = panda::Panda::gaz2019();
    let mut data = panda::Data::new(&model);
    c.bench_function("baseline: panda::compute_all_terms", |b| {
        b.iter(|| {
            panda::compute_all_terms(&model, &mut data, black_box(&u.q), black_box(&u.dq)).unwrap()
        })
    });
    for (name, init) in [
        ("tick panda (iterative)", SwitchInit::Iterative),
        ("tick panda (exact)", SwitchInit::Exact),
    ] {
        let mut p = Params::default();
        p.switch_init = init;
        p.n_mode = NMode::Proposed; // z switches (K = 1500 -> n = 0.5), the others are admittance
        let mut ctl = Controller::new(p).unwrap();
        c.bench_function(name, |b| {
            b.iter(|| ctl.tick(black_box(&u), black_box(1e-3)).unwrap().tau[0])
        });
    }
    let mut p = Params::default();
    p.robot_mode = RobotMode::Cartesian;
    let mut ctl = Controller::new(p).unwrap();
    let mut uc = u.clone();
    uc.x_in = Vector6::new(0.3, 0.0, 0.49, 3.1, 0.0, 0.0);
    uc.mx_in = Vector6::new(3.0, 3.0, 3.0, 0.05, 0.05, 0.05);
    c.bench_function("tick cartesian", |b| {
        b.iter(|| ctl.tick(black_box(&uc), black_box(1e-3)).unwrap().f_ctrl[2])
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
