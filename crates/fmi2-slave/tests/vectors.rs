//! `Table::reals_slice` vectors through `Instance`: a run of consecutive value references
//! is read and written with one lens call. The reference is the same data behind an
//! element-wise `Table::reals` vector and single-value calls: every order, partial run and
//! repetition gives the same values, a bad value in a run is refused naming that element
//! (the standard's fmi2SetReal contract and the layer's messages), and a non-finite
//! computed element fails the step naming it.

use fmi2_slave::{
    CallError, Experiment, Instance, Logger, Model, ModelError, Status, Step, StepError, Table,
    guid_or_error,
};
use serde::{Deserialize, Serialize};

/// y = a .* b (a over a slice, b element-wise), z = a + b element-wise.
#[derive(Clone, Serialize, Deserialize)]
struct Vectors {
    a: [f64; 4],
    b: [f64; 4],
    y: [f64; 4],
    z: [f64; 4],
}

impl Model for Vectors {
    const MODEL_NAME: &'static str = "Vectors";
    const MODEL_IDENTIFIER: &'static str = "Vectors";
    const DESCRIPTION: &'static str = "y = a .* b";

    fn variables() -> Table<Self> {
        let mut t = Table::new();
        t.reals_slice(1, "a", 4, |m: &mut Self| m.a.as_mut_slice())
            .input()
            .range(-2.0, 1e308);
        t.reals(11, "b", 4, |m: &mut Self, i| &mut m.b[i])
            .input()
            .range(-2.0, 1e308);
        t.reals_slice(21, "y", 4, |m: &mut Self| m.y.as_mut_slice())
            .output();
        t.reals(31, "z", 4, |m: &mut Self, i| &mut m.z[i]).output();
        t
    }

    fn new() -> Self {
        Vectors {
            a: [0.0; 4],
            b: [0.0; 4],
            y: [0.0; 4],
            z: [0.0; 4],
        }
    }

    fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, _: &Step) -> Result<(), StepError> {
        for i in 0..4 {
            self.y[i] = self.a[i] * self.b[i];
            self.z[i] = self.a[i] + self.b[i];
        }
        Ok(())
    }
}

fn stepping() -> Instance<Vectors> {
    let guid = guid_or_error::<Vectors>().unwrap();
    let mut i = Instance::instantiate("v", &guid, None, Logger::silent("v")).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn get(i: &mut Instance<Vectors>, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![f64::NAN; vrs.len()];
    i.get_real(vrs, &mut out).unwrap();
    out
}

/// The slice vector `a` (vr 1..4) and the element-wise `b` (vr 11..14) set and read in
/// runs, partial runs, reversed and repeated: always what single-value calls give.
#[test]
fn runs_equal_single_values() {
    let mut i = stepping();
    let values = [0.5, -1.5, 2.5, 1e300];
    i.set_real(&[1, 2, 3, 4], &values).unwrap();
    i.set_real(
        &[14, 13, 12, 11],
        &[values[3], values[2], values[1], values[0]],
    )
    .unwrap();
    for (vr, x) in (1..=4).zip(values) {
        assert_eq!(get(&mut i, &[vr]), [x]);
        assert_eq!(get(&mut i, &[vr + 10]), [x]);
    }
    // A run that starts inside the vector, one that crosses into the next vector's value
    // references (vr 5 is not a variable: refused), repetitions.
    i.set_real(&[2, 3], &[7.0, 8.0]).unwrap();
    assert_eq!(get(&mut i, &[1, 2, 3, 4]), [0.5, 7.0, 8.0, 1e300]);
    assert!(i.set_real(&[4, 5], &[1.0, 1.0]).is_err());
    let mut i = stepping();
    i.set_real(
        &[1, 2, 3, 4, 11, 12, 13, 14],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0],
    )
    .unwrap();
    i.do_step(0.0, 0.1).unwrap();
    let (y, z) = (
        get(&mut i, &[21, 22, 23, 24]),
        get(&mut i, &[31, 32, 33, 34]),
    );
    assert_eq!(y, [5.0, 12.0, 21.0, 32.0]);
    assert_eq!(z, [6.0, 8.0, 10.0, 12.0]);
    assert_eq!(get(&mut i, &[24, 23, 22, 21]), [32.0, 21.0, 12.0, 5.0]);
    assert_eq!(
        get(&mut i, &[22, 23, 22, 23, 31]),
        [12.0, 21.0, 12.0, 21.0, 6.0]
    );
    assert_eq!(get(&mut i, &[23, 24, 31, 32]), [21.0, 32.0, 6.0, 8.0]);
}

/// A value out of bounds or not finite in the middle of a run is refused with fmi2Error
/// naming that element, for the slice vector as for the element-wise one.
#[test]
fn a_bad_value_in_a_run_names_its_element() {
    for (vrs, name) in [([1, 2, 3, 4], "a[3]"), ([11, 12, 13, 14], "b[3]")] {
        for (bad, why) in [
            (-3.0, "= -3 rejected: below its minimum -2"),
            (f64::INFINITY, "= inf rejected: not a finite number"),
            (f64::NAN, "= NaN rejected: not a finite number"),
        ] {
            let mut i = stepping();
            let err: CallError = i.set_real(&vrs, &[0.0, 1.0, bad, 2.0]).unwrap_err();
            assert_eq!(err.status, Status::Error);
            assert_eq!(err.message, format!("fmi2SetReal: `{name}` {why}"));
        }
    }
    let mut i = stepping();
    let err = i.set_real(&[1, 2], &[0.0, f64::MAX]).unwrap_err();
    assert_eq!(
        err.message,
        "fmi2SetReal: `a[2]` = 1.7976931348623157e308 rejected: above its maximum 1e308"
    );
}

/// An output element of a slice vector that becomes infinite fails the step, naming it.
#[test]
fn a_non_finite_slice_output_fails_the_step() {
    let mut i = stepping();
    i.set_real(&[1, 2, 3, 4], &[1.0, 1.0, 1e300, 1.0]).unwrap();
    i.set_real(&[11, 12, 13, 14], &[1.0, 1.0, 1e300, 1.0])
        .unwrap();
    let err = i.do_step(0.0, 0.1).unwrap_err();
    assert!(
        err.message
            .contains("the model computed non-finite values from finite inputs: `y[3]` = inf (value reference 23)"),
        "{}",
        err.message
    );
}
