//! A master's exchange with one instance, through `Instance` (the FMU's FMI layer without the
//! C ABI): fmi2GetReal of 49 outputs and fmi2SetReal of 44 inputs in `Table::reals_slice`
//! vectors, the shape of HybridController's exchange in the paper task. Each call is timed
//! with the same array every time (what a master does, served from the resolved array) and
//! with two arrays in turn (every call resolves its array afresh: the cost without it),
//! in the same run.
//!
//! `cargo bench -p fmi2-slave --bench exchange`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use fmi2_slave::{
    Experiment, Instance, Logger, Model, ModelError, Step, StepError, Table, guid_or_error,
};
use serde::{Deserialize, Serialize};

/// Input vectors of 7, 7, 6, 6, 6, 6, 6 and output vectors of 7 and 7 x 6 values; a step
/// copies each input sum to every output.
#[derive(Clone, Serialize, Deserialize)]
struct Exchange {
    inputs: Vec<Vec<f64>>,
    outputs: Vec<Vec<f64>>,
}

const INPUTS: [usize; 7] = [7, 7, 6, 6, 6, 6, 6];
const OUTPUTS: [usize; 8] = [7, 6, 6, 6, 6, 6, 6, 6];

impl Model for Exchange {
    const MODEL_NAME: &'static str = "Exchange";
    const MODEL_IDENTIFIER: &'static str = "Exchange";
    const DESCRIPTION: &'static str = "the exchange of a 33-connection controller";

    fn variables() -> Table<Self> {
        let mut t = Table::new();
        for (j, n) in INPUTS.into_iter().enumerate() {
            let name: &'static str = ["q", "dq", "F_ext", "K_env", "x0", "dx0", "ddx0"][j];
            t.reals_slice(1 + 10 * j as u32, name, n, move |m: &mut Self| {
                m.inputs[j].as_mut_slice()
            })
            .input()
            .range(-1e6, 1e6);
        }
        for (j, n) in OUTPUTS.into_iter().enumerate() {
            let name: &'static str =
                ["tau", "F_ctrl", "n", "delta", "x_ref", "p", "Mx", "K_hat"][j];
            t.reals_slice(101 + 10 * j as u32, name, n, move |m: &mut Self| {
                m.outputs[j].as_mut_slice()
            })
            .output();
        }
        t
    }

    fn new() -> Self {
        Exchange {
            inputs: INPUTS.iter().map(|&n| vec![0.0; n]).collect(),
            outputs: OUTPUTS.iter().map(|&n| vec![0.0; n]).collect(),
        }
    }

    fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, _: &Step) -> Result<(), StepError> {
        let sum: f64 = self.inputs.iter().flatten().sum();
        for y in self.outputs.iter_mut().flatten() {
            *y = sum;
        }
        Ok(())
    }
}

/// Every element of the vectors starting at `firsts` with lengths `lens`.
fn array(firsts: impl Iterator<Item = u32>, lens: &[usize]) -> Vec<u32> {
    firsts
        .zip(lens)
        .flat_map(|(f, &n)| f..f + n as u32)
        .collect()
}

fn bench(c: &mut Criterion) {
    let guid = guid_or_error::<Exchange>().unwrap();
    let mut i = Instance::<Exchange>::instantiate("x", &guid, None, Logger::silent("x")).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let gets = array((0..8).map(|j| 101 + 10 * j), &OUTPUTS);
    let sets = array((0..7).map(|j| 1 + 10 * j), &INPUTS);
    // The same variables, the last vector first: another array.
    let rotate = |a: &[u32], n: usize| [&a[a.len() - n..], &a[..a.len() - n]].concat();
    let (gets2, sets2) = (rotate(&gets, 6), rotate(&sets, 6));
    let (mut out, values) = (vec![0.0; gets.len()], vec![0.5; sets.len()]);
    i.do_step(0.0, 1e-3).unwrap();
    c.bench_function("fmi2GetReal, 49 outputs, the same array", |b| {
        b.iter(|| i.get_real(black_box(&gets), &mut out).unwrap())
    });
    c.bench_function("fmi2GetReal, 49 outputs, two arrays in turn", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k += 1;
            let vrs = if k % 2 == 0 { &gets } else { &gets2 };
            i.get_real(black_box(vrs), &mut out).unwrap()
        })
    });
    c.bench_function("fmi2SetReal, 44 inputs, the same array", |b| {
        b.iter(|| i.set_real(black_box(&sets), black_box(&values)).unwrap())
    });
    c.bench_function("fmi2SetReal, 44 inputs, two arrays in turn", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k += 1;
            let vrs = if k % 2 == 0 { &sets } else { &sets2 };
            i.set_real(black_box(vrs), black_box(&values)).unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
