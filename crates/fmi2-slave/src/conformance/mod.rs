//! Reliability tests of a built FMU through its C ABI, reusable by every FMU crate
//! (cargo feature `conformance`; for dev-dependencies).
//!
//! An FMU crate's tests load the shipped binary ([`Fmu::built`]: `target/fmu/<Id>.fmu`, which
//! `cargo xtask fmu` writes) and run the generic checks on it. The split:
//!
//! - **generic, here** (everything the variable table of `M` determines):
//!   - [`check_state_table`]: every exported function in every reachable state of the
//!     Co-Simulation state machine against the standard's table (written here from FMI 2.0.4
//!     section 4.2.4, independently of [`crate::state`]); the arguments (value references of
//!     each type, start values to set) are picked from `fmi2_slave::table::<M>()` (with the `_code` twins). Prints the table.
//!   - [`check_fmu_state_round_trip`]: get state, step, set state, step again: identical
//!     outputs; the serialized state in a fresh instance likewise; corrupted bytes rejected.
//!   - [`check_concurrent_instances`]: 64 instances in 8 threads give exactly the outputs of
//!     a sequential run.
//!   - [`check_non_finite_inputs`]: NaN into every Real input through `fmi2SetReal` is
//!     refused with a message naming the input, the outputs stay finite and unchanged.
//!   - [`native_non_finite_inputs`]: the model's own defence behind that check, without the
//!     C layer: NaN written straight into each Real input, then `Model::do_step`.
//!   - [`check_time_points`]: `fmi2DoStep` from a communication point that is not the FMU's
//!     time is refused for any step size; a master's rounding of it is accepted.
//!   - [`check_corrupted_states`]: every single-bit flip (of the header and the layer's
//!     fields, and of the model's bytes or a seeded sample), every truncation, extensions and
//!     random blobs of a real serialized state are refused; the instance recovers.
//!   - [`check_forged_states`]: states with a valid checksum but impossible content
//!     (machine state, times, NaN or inf in each Real variable, GUID, version) are refused
//!     with their reason.
//!   - [`fuzz_call_sequences`]: seeded random call sequences with random (also bad)
//!     arguments against the standard's state table; no NaN or inf out of `fmi2GetReal`.
//!   - [`Instance`]: by-name get/set, [`Instance::expect`] (status and logged text),
//!     [`Instance::assert_outputs_finite`] for the model-specific failure tests.
//! - **model-specific, in the FMU crate's tests**: a [`Scenario`] (which parameters and
//!   input pattern drive the model), optional [`Hooks`] to reach `StepFailed` or `Fatal`
//!   when the model can, and the failure cases with their expected messages.
//!
//! The checks panic with a message that says what failed; they are meant to be called
//! from `#[test]` functions.
//!
//! ```no_run
//! use fmi2_slave::conformance::{Fmu, Hooks, Scalar, Scenario, check_state_table};
//! # #[derive(Clone, serde::Serialize, serde::Deserialize)] struct Gain { u: f64, y: f64 }
//! # impl fmi2_slave::Model for Gain {
//! #     const MODEL_NAME: &'static str = "Gain"; const MODEL_IDENTIFIER: &'static str = "Gain";
//! #     const DESCRIPTION: &'static str = "";
//! #     fn variables() -> fmi2_slave::Table<Self> { fmi2_slave::Table::new() }
//! #     fn new() -> Self { Gain { u: 0.0, y: 0.0 } }
//! #     fn exit_initialization(&mut self, _: &fmi2_slave::Experiment) -> Result<(), fmi2_slave::ModelError> { Ok(()) }
//! #     fn do_step(&mut self, _: &fmi2_slave::Step) -> Result<(), fmi2_slave::StepError> { Ok(()) }
//! # }
//! let fmu = Fmu::<Gain>::built(); // target/fmu/Gain.fmu, or a panic saying `cargo xtask fmu`
//! check_state_table(&fmu, &Hooks::default());
//! let scenario = Scenario {
//!     step: 1e-3,
//!     steps: 100,
//!     parameters: &|k| vec![("k", Scalar::Real(1.0 + k as f64))],
//!     inputs: &|k, n| vec![("u", (n as f64 * 0.01 + k as f64).sin())],
//! };
//! fmi2_slave::conformance::check_fmu_state_round_trip(&fmu, &scenario);
//! fmi2_slave::conformance::check_concurrent_instances(&fmu, &scenario, 64, 8);
//! ```

mod driver;
pub mod fmi3;
mod fuzz;
mod runs;
mod table;

use std::collections::HashMap;
use std::ffi::CStr;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

pub use driver::{Lib, Log, Logged};
pub use fuzz::{
    CorruptionReport, FuzzReport, Rng, check_corrupted_states, check_forged_states,
    check_time_points, fuzz_call_sequences, sequences_from_env,
};
pub use runs::{
    NonFinite, Sample, Scenario, check_built_exactly_after_initialization,
    check_concurrent_instances, check_fmu_state_round_trip, check_non_finite_inputs,
    native_non_finite_inputs,
};
pub use table::{Hook, Hooks, StateTableReport, check_state_table, standard_allows};

use crate::ffi::fmi2Component;
use crate::model::Model;
use crate::variables::{Causality, Table, Type, Value, Variable};

pub const OK: u32 = 0;
pub const WARNING: u32 = 1;
pub const DISCARD: u32 = 2;
pub const ERROR: u32 = 3;
pub const FATAL: u32 = 4;

/// The cargo target directory of the running test: `CARGO_TARGET_DIR` when set to an
/// absolute path; else (unset, or relative to wherever cargo was started, which a test
/// cannot know) the ancestor of the test executable that holds cargo's `CACHEDIR.TAG`
/// (`target/` also with `--target <triple>`), else `target/<profile>/deps/..`.
pub fn target_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from)
        && dir.is_absolute()
    {
        return dir;
    }
    let exe = std::env::current_exe().expect("test executable path");
    if let Some(dir) = exe
        .ancestors()
        .skip(1)
        .find(|d| d.join("CACHEDIR.TAG").is_file())
    {
        return dir.to_path_buf();
    }
    exe.ancestors()
        .nth(3)
        .expect("the test executable lives in target/<profile>/deps/")
        .to_path_buf()
}

/// `<target dir>/fmu/<model_identifier>.fmu`, as `cargo xtask fmu` writes it. Panics with
/// the command to run when it is missing (the tests of a shipped FMU never skip).
pub fn built_fmu(model_identifier: &str) -> PathBuf {
    let path = target_dir()
        .join("fmu")
        .join(format!("{model_identifier}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: run `cargo xtask fmu` first (`cargo xtask test` does it before `cargo test`)",
        path.display()
    );
    path
}

/// A value to set, by type (the crate's [`Scalar`](crate::Scalar)).
pub use crate::Scalar;

/// A built FMU of model `M`, loaded through its C ABI, with `M`'s variable table to pick
/// value references from.
pub struct Fmu<M: Model> {
    pub lib: Lib,
    pub table: Table<M>,
    by_name: HashMap<String, usize>,
}

static EXTRACTED: AtomicUsize = AtomicUsize::new(0);

impl<M: Model> Fmu<M> {
    /// [`built_fmu`] of `M::MODEL_IDENTIFIER`, loaded.
    pub fn built() -> Self {
        Self::load(&built_fmu(M::MODEL_IDENTIFIER))
    }

    /// Loads an `.fmu` archive (its binary for this platform is extracted to a temporary
    /// folder, loaded and deleted again) or a built library. Panics when the FMU's
    /// modelDescription.xml is not the one `M` generates: the binary is stale.
    pub fn load(path: &Path) -> Self {
        let is_archive = path.extension().is_some_and(|e| e == "fmu");
        let (library, tmp) = if is_archive {
            let dir = std::env::temp_dir().join(format!(
                "fmi2-slave-conformance-{}-{}",
                std::process::id(),
                EXTRACTED.fetch_add(1, Ordering::Relaxed)
            ));
            (extract_binary::<M>(path, &dir), Some(dir))
        } else {
            (path.to_path_buf(), None)
        };
        let lib = Lib::load(&library).unwrap_or_else(|e| panic!("{e}"));
        if let Some(dir) = tmp {
            // The loaded library stays mapped; nothing is left behind in /tmp.
            let _ = std::fs::remove_dir_all(dir);
        }
        let fmu_guid = &lib.guid;
        let guid = crate::guid_of::<M>(&crate::twins::table::<M>());
        assert!(
            *fmu_guid == guid,
            "{} is stale: its GUID {fmu_guid} is not {guid}, the one the code generates \
             (its modelDescription.xml differs from `{}`'s variable table): run `cargo xtask fmu`",
            path.display(),
            std::any::type_name::<M>()
        );
        let table = crate::twins::table::<M>();
        let by_name = table
            .vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Fmu {
            lib,
            table,
            by_name,
        }
    }

    /// The variable `name` (panics naming it when there is none).
    pub fn var(&self, name: &str) -> &Variable<M> {
        match self.by_name.get(name) {
            Some(&i) => &self.table.vars[i],
            None => panic!("{} has no variable `{name}`", M::MODEL_IDENTIFIER),
        }
    }

    /// The value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.var(name).value_reference
    }

    /// Every variable with causality output.
    pub fn outputs(&self) -> impl Iterator<Item = &Variable<M>> {
        self.table
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// A new instance (Co-Simulation, this FMU's GUID, `loggingOn` = false) that records its
    /// log messages.
    pub fn instance(&self, name: &str) -> Instance<'_, M> {
        let log = Box::<Log>::default();
        let c = self.lib.instantiate_with(
            &log,
            name,
            1,
            &self.lib.guid,
            Some("file:///tmp/resources"),
            false,
        );
        assert!(
            !c.is_null(),
            "fmi2Instantiate of {} returned NULL: {:?}",
            M::MODEL_IDENTIFIER,
            log.take()
        );
        Instance { fmu: self, c, log }
    }
}

/// `binaries/<platform>/<Id>.<so>` of the archive `fmu`, written into `dir`.
fn extract_binary<M: Model>(fmu: &Path, dir: &Path) -> PathBuf {
    extract_binary_of::<M>(fmu, dir, crate::pack::platform())
}

/// `binaries/<platform>/<Id>.<so>` of the archive `fmu` for the given platform folder.
pub(crate) fn extract_binary_of<M: Model>(fmu: &Path, dir: &Path, platform: &str) -> PathBuf {
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let mut zip = zip::ZipArchive::new(file)
        .unwrap_or_else(|e| panic!("{} is not a zip archive: {e}", fmu.display()));
    let file_name = format!("{}{}", M::MODEL_IDENTIFIER, std::env::consts::DLL_SUFFIX);
    let entry = format!("binaries/{platform}/{file_name}");
    let mut bytes = Vec::new();
    zip.by_name(&entry)
        .unwrap_or_else(|e| panic!("{} has no {entry}: {e}", fmu.display()))
        .read_to_end(&mut bytes)
        .unwrap_or_else(|e| panic!("{}: reading {entry}: {e}", fmu.display()));
    std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let path = dir.join(file_name);
    std::fs::write(&path, bytes).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    path
}

/// One instance of an [`Fmu`] with its own log; freed on drop.
pub struct Instance<'a, M: Model> {
    pub fmu: &'a Fmu<M>,
    pub c: fmi2Component,
    log: Box<Log>,
}

// SAFETY: an instance is used by one thread at a time (FMI 2.0 section 2.1.5), which `&mut`
// and the missing `Sync` ensure; the layer's instances hold no thread-bound data.
unsafe impl<M: Model> Send for Instance<'_, M> {}

impl<M: Model> Drop for Instance<'_, M> {
    fn drop(&mut self) {
        self.fmu.lib.free(self.c);
    }
}

impl<M: Model> Instance<'_, M> {
    pub fn lib(&self) -> &Lib {
        &self.fmu.lib
    }

    /// The messages logged since the last call.
    pub fn messages(&self) -> Vec<Logged> {
        self.log.take()
    }

    /// `fmi2SetupExperiment(start, stop)` and `fmi2EnterInitializationMode`, asserting fmi2OK.
    pub fn enter_initialization(&self, start: f64, stop: Option<f64>) {
        let lib = self.lib();
        assert_eq!(lib.setup(self.c, start, stop), OK, "{:?}", self.log.take());
        assert_eq!(lib.enter_init(self.c), OK, "{:?}", self.log.take());
    }

    /// `fmi2ExitInitializationMode`; the status.
    pub fn exit_initialization(&self) -> u32 {
        self.lib().exit_init(self.c)
    }

    /// Setup from 0 without stop time, the `settings` in initialization mode, exit; asserts
    /// that every call returns fmi2OK.
    pub fn initialize(&self, settings: &[(&str, Scalar)]) {
        self.enter_initialization(0.0, None);
        self.set_all(settings);
        assert_eq!(
            self.exit_initialization(),
            OK,
            "fmi2ExitInitializationMode: {:?}",
            self.log.take()
        );
    }

    /// Sets every value, asserting fmi2OK.
    pub fn set_all(&self, settings: &[(&str, Scalar)]) {
        for (name, value) in settings {
            assert_eq!(
                self.set(name, value.clone()),
                OK,
                "setting `{name}` = {value:?}: {:?}",
                self.log.take()
            );
        }
    }

    /// `fmi2Set<Type>` of the variable `name`; the status. The type of `value` chooses the
    /// function (so a wrong type tests the layer's type check).
    pub fn set(&self, name: &str, value: impl Into<Scalar>) -> u32 {
        let vr = [self.fmu.vr(name)];
        let (lib, c) = (self.lib(), self.c);
        match value.into() {
            Scalar::Real(x) => lib.set_real(c, &vr, &[x]),
            Scalar::Integer(x) => lib.set_integer(c, &vr, &[x]),
            Scalar::Boolean(x) => lib.set_boolean(c, &vr, &[i32::from(x)]),
            Scalar::String(x) => lib.set_string(c, &vr, &[&x]),
        }
    }

    /// Sets Real inputs (or tunable parameters) by name, asserting fmi2OK.
    pub fn set_reals(&self, values: &[(&str, f64)]) {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| self.fmu.vr(n)).collect();
        let xs: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
        let status = self.lib().set_real(self.c, &vrs, &xs);
        assert_eq!(status, OK, "fmi2SetReal {values:?}: {:?}", self.log.take());
    }

    /// The Real variable `name` (asserting fmi2OK).
    pub fn real(&self, name: &str) -> f64 {
        let mut v = [0.0];
        let status = self.lib().get_real(self.c, &[self.fmu.vr(name)], &mut v);
        assert_eq!(status, OK, "fmi2GetReal `{name}`: {:?}", self.log.take());
        v[0]
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`; the status.
    pub fn step(&self, t: f64, h: f64) -> u32 {
        self.lib().do_step(self.c, t, h)
    }

    /// Every output (Real, Integer and Enumeration, Boolean) in table order.
    pub fn sample(&self) -> Sample {
        let mut reals = Vec::new();
        let mut ints = Vec::new();
        let mut bools = Vec::new();
        for v in self.fmu.outputs() {
            match v.ty() {
                Type::Real => reals.push(v.value_reference),
                Type::Integer | Type::Enumeration => ints.push(v.value_reference),
                Type::Boolean => bools.push(v.value_reference),
                Type::String => {}
            }
        }
        let mut s = Sample {
            reals: vec![0.0; reals.len()],
            integers: vec![0; ints.len()],
            booleans: vec![0; bools.len()],
        };
        let (lib, c) = (self.lib(), self.c);
        let statuses = [
            lib.get_real(c, &reals, &mut s.reals),
            lib.get_integer(c, &ints, &mut s.integers),
            lib.get_boolean(c, &bools, &mut s.booleans),
        ];
        assert_eq!(
            statuses,
            [OK; 3],
            "getting the outputs: {:?}",
            self.log.take()
        );
        s
    }

    /// Asserts that every Real output is finite (names the first that is not).
    pub fn assert_outputs_finite(&self) {
        let s = self.sample();
        let names = self
            .fmu
            .outputs()
            .filter(|v| v.ty() == Type::Real)
            .map(|v| &v.name);
        for (name, x) in names.zip(&s.reals) {
            assert!(
                x.is_finite(),
                "{}: output `{name}` = {x} is not finite",
                M::MODEL_IDENTIFIER
            );
        }
    }

    /// Asserts that `status` is `want` and that a message logged with status `want` since
    /// the last call contains every string of `needles`; returns that message.
    #[track_caller]
    pub fn expect(&self, status: u32, want: u32, needles: &[&str]) -> String {
        let msgs = self.log.take();
        assert_eq!(status, want, "status {status}, want {want}; log {msgs:?}");
        match msgs
            .iter()
            .find(|m| m.status == want && needles.iter().all(|n| m.message.contains(n)))
        {
            Some(m) => m.message.clone(),
            None => panic!("no message with status {want} containing all of {needles:?}: {msgs:?}"),
        }
    }

    /// `fmi2GetString` of `name`.
    pub fn string(&self, name: &str) -> String {
        let mut s = [std::ptr::null(); 1];
        let status = self.lib().get_string(self.c, &[self.fmu.vr(name)], &mut s);
        assert_eq!(status, OK, "fmi2GetString `{name}`: {:?}", self.log.take());
        // SAFETY: valid until the next fmi2GetString of this instance.
        unsafe { CStr::from_ptr(s[0]) }
            .to_string_lossy()
            .into_owned()
    }
}

/// The start value of `v` (from `M::new()`), as the scalar to set.
pub(crate) fn start_value<M: Model>(v: &Variable<M>) -> Scalar {
    let mut m = M::new();
    match &v.value {
        Value::Real { lens, .. } => Scalar::Real(*lens(&mut m, v.index)),
        Value::Integer { get, .. } => Scalar::Integer(get(&mut m, v.index)),
        Value::Boolean { lens } => Scalar::Boolean(*lens(&mut m, v.index)),
        Value::String { lens } => Scalar::String(lens(&mut m, v.index).clone()),
        Value::Enumeration { get, .. } => Scalar::Integer(get(&mut m, v.index)),
    }
}

/// The basic reliability checks of an FMU crate's tests on its built .fmu: defines `fmu()`
/// (the crate's [`Fmu`], loaded once) and tests every function in every reachable state (five
/// states: the model never discards a step and has no panic hook), the FMU state round trip
/// over `$round_trip` steps, and 64 instances in 8 threads over `$concurrent` steps against a
/// sequential run. References: the FMI 2.0.4 state table and the FMU itself (restored or
/// sequential runs repeat its outputs bit for bit).
#[macro_export]
macro_rules! conformance_tests {
    ($model:ty, $scenario:path, round_trip = $round_trip:expr, concurrent = $concurrent:expr) => {
        fn fmu() -> &'static $crate::conformance::Fmu<$model> {
            static FMU: ::std::sync::OnceLock<$crate::conformance::Fmu<$model>> =
                ::std::sync::OnceLock::new();
            FMU.get_or_init($crate::conformance::Fmu::built)
        }

        #[test]
        fn every_function_in_every_reachable_state() {
            let report = $crate::conformance::check_state_table(
                fmu(),
                &$crate::conformance::Hooks::default(),
            );
            assert_eq!(report.states.len(), 5);
            assert_eq!(report.cells, 5 * ($crate::state::Function::ALL.len() - 2));
        }

        #[test]
        fn fmu_state_round_trip() {
            $crate::conformance::check_fmu_state_round_trip(fmu(), &$scenario($round_trip));
        }

        #[test]
        fn sixty_four_instances_in_eight_threads_match_sequential() {
            $crate::conformance::check_concurrent_instances(fmu(), &$scenario($concurrent), 64, 8);
        }
    };
}

/// The hostile-master checks of an FMU crate's tests (`fmu()` must return its
/// [`Fmu`], `$scenario(steps)` a conformance scenario, `$what` names the model's library
/// object, "the controller"): the fmi2DoStep time check, corrupted and forged FMU states,
/// random call sequences against the state table (`FMI_FUZZ_SEQUENCES` for more), and the
/// model's own check of a restored state.
#[macro_export]
macro_rules! hostile_conformance_tests {
    ($model:ty, $scenario:path, $what:expr) => {
        /// The `fmi2DoStep` time check: at FMU time 1.0 a wrong communication point is
        /// refused for any step size (0.5 with h = 1e9 too), a master's rounding
        /// (1.0 +- 1e-13) accepted.
        #[test]
        fn do_step_time_check_does_not_scale_with_the_step() {
            assert_eq!(
                $crate::conformance::check_time_points(fmu(), &$scenario(1)),
                10
            );
        }

        /// A real serialized state after 20 steps: every single-bit flip of the header and
        /// the layer's fields, every (or a seeded sample of the) model bits, every
        /// truncation, extensions and random blobs are refused with a message; the instance
        /// recovers.
        #[test]
        fn corrupted_fmu_states_are_refused() {
            let r = $crate::conformance::check_corrupted_states(fmu(), &$scenario(20), 0x5eed);
            assert_eq!(r.accepted, 0);
            assert!(r.bit_flips >= 28 * 8);
        }

        /// Forged states with a valid checksum (machine state, times, NaN or inf in each
        /// Real variable the state holds, GUID, version) are refused for their content, each
        /// with its reason.
        #[test]
        fn forged_fmu_states_are_refused_for_their_content() {
            let reals = fmu().table.held_reals().count();
            assert_eq!(
                $crate::conformance::check_forged_states(fmu(), &$scenario(20)),
                21 + 2 * reals
            );
        }

        /// Random call sequences from a fixed seed against the state table
        /// (`FMI_FUZZ_SEQUENCES=100000` for more; 3000 by default).
        #[test]
        fn random_call_sequences_follow_the_state_table() {
            let n = $crate::conformance::sequences_from_env("FMI_FUZZ_SEQUENCES", 3000);
            let r = $crate::conformance::fuzz_call_sequences(fmu(), &$scenario(1), 0xf1f0, n, 60);
            assert_eq!(r.sequences, n);
            for s in [0, 1, 2, 6, 7] {
                assert!(
                    r.in_state[s] > 0,
                    "state {s} never reached: {:?}",
                    r.in_state
                );
            }
        }

        /// The model's own check of a restored FMU state (`Model::validate_state`): its
        /// library object exists exactly in the states after initialization.
        #[test]
        fn a_restored_state_has_its_model_exactly_after_initialization() {
            $crate::conformance::check_built_exactly_after_initialization::<$model>($what);
        }
    };
}
