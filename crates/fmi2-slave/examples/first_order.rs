//! FirstOrder: the example FMU of `fmi2-slave` and its tests.
//!
//! A first-order lag `T y' + y = k u` with input `u` and output `y`, integrated exactly over
//! each step (`y(t+h) = k u + (y(t) - k u) exp(-h/T)`), so a test can compare the outputs
//! with the closed form. It exercises every variable type: Real, Integer, Boolean, String,
//! Enumeration and a vector.
//!
//! Hidden test hooks: `label = "panic!"` makes the next step panic (to test that a panic
//! becomes fmi2Fatal); `|u| > u_max` makes a step return fmi2Discard; `stop_after = n > 0`
//! makes step n + 1 end the simulation (fmi2Discard with fmi2Terminated = true, as an FMU
//! that reaches the end of its validity does).
//!
//! The model itself does not check its results for overflow (with u_max raised, u = 1e308
//! makes k u = inf): the layer's shared check after every step and after initialization
//! does, and fails the step with fmi2Error naming the non-finite outputs, so a model copied
//! from this example cannot hand NaN or inf to the master with fmi2OK.

use fmi2_slave::{Experiment, Model, ModelError, Step, StepError, Table, units};
use serde::{Deserialize, Serialize};

fmi2_slave::fmi_enum! {
    /// How a step is integrated.
    pub enum Method = "Method": "integration method of a step" {
        Exact = "exact": "closed-form solution",
        Euler = "euler": "explicit Euler on the sub-steps",
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FirstOrder {
    u: f64,
    y: f64,
    /// e[1] = k u - y, e[2] = y' = (k u - y) / T.
    e: [f64; 2],
    t_const: f64,
    k: f64,
    y0: f64,
    u_max: f64,
    substeps: i32,
    stop_after: i32,
    steps: i32,
    active: bool,
    settled: bool,
    method: Method,
    label: String,
}

const T: u32 = 10;

impl Model for FirstOrder {
    const MODEL_NAME: &'static str = "FirstOrder";
    const MODEL_IDENTIFIER: &'static str = "FirstOrder";
    const DESCRIPTION: &'static str =
        "First-order lag T y' + y = k u, integrated exactly (example of fmi2-slave)";
    const DEFAULT_EXPERIMENT: fmi2_slave::DefaultExperiment = fmi2_slave::DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(5.0),
        tolerance: None,
        step_size: Some(0.01),
    };

    fn variables() -> Table<Self> {
        let mut t = Table::new();
        t.real(1, "u", |m: &mut Self, _| &mut m.u)
            .input()
            .unit(&units::ONE)
            .desc("input");
        t.real(2, "y", |m: &mut Self, _| &mut m.y)
            .output()
            .unit(&units::ONE)
            .desc("output");
        t.reals_slice(3, "e", 2, |m: &mut Self| m.e.as_mut_slice())
            .output()
            .desc("e[1] = k u - y (error), e[2] = dy/dt");
        t.integer(5, "steps", |m: &mut Self, _| &mut m.steps)
            .output()
            .desc("number of completed steps");
        t.boolean(6, "settled", |m: &mut Self, _| &mut m.settled)
            .output()
            .desc("|k u - y| < 1e-3");
        t.real(T, "T", |m: &mut Self, _| &mut m.t_const)
            .tunable()
            .unit(&units::S)
            .min(1e-6)
            .desc("time constant");
        t.real(11, "k", |m: &mut Self, _| &mut m.k)
            .tunable()
            .range(-1e3, 1e3)
            .unit(&units::ONE)
            .desc("gain");
        t.real(12, "y0", |m: &mut Self, _| &mut m.y0)
            .parameter()
            .unit(&units::ONE)
            .desc("initial output");
        t.real(13, "u_max", |m: &mut Self, _| &mut m.u_max)
            .tunable()
            .min(0.0)
            .unit(&units::ONE)
            .desc("a step with |u| > u_max is discarded");
        t.integer(14, "substeps", |m: &mut Self, _| &mut m.substeps)
            .tunable()
            .range(1.0, 1000.0)
            .desc("sub-steps per communication step");
        t.integer(18, "stop_after", |m: &mut Self, _| &mut m.stop_after)
            .tunable()
            .min(0.0)
            .desc("after this many steps the model ends the simulation (0: never)");
        t.boolean(15, "active", |m: &mut Self, _| &mut m.active)
            .tunable()
            .desc("false: the output holds");
        t.enumeration(16, "method", |m: &mut Self, _| &mut m.method)
            .parameter()
            .desc("integration method");
        t.string(17, "label", |m: &mut Self, _| &mut m.label)
            .tunable()
            .desc("free text");
        t
    }

    fn new() -> Self {
        FirstOrder {
            u: 0.0,
            y: 0.0,
            e: [0.0; 2],
            t_const: 1.0,
            k: 2.0,
            y0: 0.0,
            u_max: 1e3,
            substeps: 1,
            stop_after: 0,
            steps: 0,
            active: true,
            settled: false,
            method: Method::Exact,
            label: "first-order".into(),
        }
    }

    fn initial_outputs(&mut self, _experiment: &Experiment) -> Result<(), ModelError> {
        self.y = self.y0;
        self.steps = 0;
        self.outputs();
        Ok(())
    }

    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), ModelError> {
        self.initial_outputs(experiment)
    }

    fn do_step(&mut self, step: &Step) -> Result<(), StepError> {
        let h = step.h;
        if self.label == "panic!" {
            panic!("the label asked for a panic");
        }
        if self.u.abs() > self.u_max {
            return Err(StepError::Discard(format!(
                "|u| = {} exceeds u_max = {}",
                fmi2_slave::Num(self.u.abs()),
                fmi2_slave::Num(self.u_max)
            )));
        }
        if self.stop_after > 0 && self.steps >= self.stop_after {
            return Err(StepError::Terminate(format!(
                "stop_after = {} steps reached: the model ends the simulation",
                self.stop_after
            )));
        }
        if self.active {
            let n = self.substeps.max(1);
            let dt = h / f64::from(n);
            let target = self.k * self.u;
            for _ in 0..n {
                self.y = match self.method {
                    Method::Exact => target + (self.y - target) * (-dt / self.t_const).exp(),
                    Method::Euler => self.y + dt * (target - self.y) / self.t_const,
                };
            }
        }
        self.steps += 1;
        self.outputs();
        Ok(())
    }
}

impl FirstOrder {
    fn outputs(&mut self) {
        let err = self.k * self.u - self.y;
        self.e = [err, err / self.t_const];
        self.settled = err.abs() < 1e-3;
    }
}

// Not when a test includes this file as a module (for the model type of
// `fmi2_slave::conformance`): only the example's cdylib exports the C functions.
#[cfg(not(test))]
fmi2_slave::export_fmu!(FirstOrder);
