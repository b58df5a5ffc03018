//! Cost of one 1 ms communication step of the plant, by sub-step count, and of its parts.

use criterion::{Criterion, criterion_group, criterion_main};
use panda::{Data, Panda, Vector7};
use plant::{ArmState, Plant, PlantInputs, PlantParams, arm_acceleration, arm_terms};
use std::hint::black_box;

fn step(c: &mut Criterion) {
    let mut group = c.benchmark_group("plant");
    for substeps in [1i32, 10] {
        let params = PlantParams {
            substeps,
            add_gravity: true,
            ..PlantParams::default()
        };
        let mut plant = Plant::new(params, 0.0).unwrap();
        let inputs = PlantInputs::default();
        let start = plant.state().clone();
        let mut k = 0;
        group.bench_function(format!("step_1ms_{substeps}_substeps"), |b| {
            b.iter(|| {
                k += 1;
                if k % 1000 == 0 {
                    plant.set_state(start.clone());
                }
                black_box(plant.step(1e-3, black_box(&inputs)).unwrap());
            })
        });
    }
    let model = Panda::gaz2019();
    let mut data = Data::new(&model);
    let state = ArmState {
        q: Vector7::from(panda::READY_POSE),
        dq: Vector7::repeat(0.1),
    };
    let mut factor = panda::MassFactor::identity();
    group.bench_function("arm_terms", |b| {
        b.iter(|| {
            arm_terms(
                &model,
                &mut data,
                &mut factor,
                black_box(&state.q),
                black_box(&state.dq),
            )
            .unwrap()
        })
    });
    let tau = Vector7::zeros();
    let f = panda::Vector6::zeros();
    group.bench_function("arm_acceleration", |b| {
        b.iter(|| arm_acceleration(&model, &data, &factor, black_box(&state.dq), &tau, &f, true))
    });
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
