//! One FMU instance: the model, the state machine's state, time, logger and the variable
//! table with its value-reference index. All mutable state of the layer lives here (no
//! globals), so any number of instances can run in any threads.
//!
//! [`Instance`] is the FMI 2.0 Co-Simulation interface as a safe Rust API, and the one
//! implementation of it: every public method is one FMI function and runs, in this order,
//! the state check of the standard's table ([`Function::allowed`]), the debug log of the
//! call, and the function body with panics caught. A body's error is logged, the instance
//! enters `Error` and the method returns a [`CallError`]; a panic in the model enters `Fatal`.
//! The C ABI ([`crate::abi`]) only converts pointers and lengths and calls these methods, so
//! an FMU driven through its C symbols and a Rust program driving `Instance<M>` directly
//! (the orchestrator's native mode) run the same state machine and the same checks.
//!
//! ```
//! use fmi2_slave::{Experiment, Instance, Logger, Model, ModelError, State, Status, Step, StepError, Table};
//!
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! pub struct Gain { u: f64, y: f64, k: f64 }
//!
//! impl Model for Gain {
//!     const MODEL_NAME: &'static str = "Gain";
//!     const MODEL_IDENTIFIER: &'static str = "Gain";
//!     const DESCRIPTION: &'static str = "y = k u of the previous step's input";
//!     fn variables() -> Table<Self> {
//!         let mut t = Table::new();
//!         t.real(1, "u", |m: &mut Self, _| &mut m.u).input();
//!         t.real(2, "y", |m: &mut Self, _| &mut m.y).output();
//!         t.real(3, "k", |m: &mut Self, _| &mut m.k).tunable().range(-10.0, 10.0);
//!         t
//!     }
//!     fn new() -> Self { Gain { u: 0.0, y: 0.0, k: 1.0 } }
//!     fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> { Ok(()) }
//!     fn do_step(&mut self, _: &Step) -> Result<(), StepError> {
//!         self.y = self.k * self.u;
//!         Ok(())
//!     }
//! }
//!
//! let guid = fmi2_slave::guid_or_error::<Gain>().unwrap();
//! let logger = Logger::with_callback("g", false, |r| eprintln!("{}: {}", r.instance_name, r.message));
//! let mut g = Instance::<Gain>::instantiate("g", &guid, None, logger).unwrap();
//! // A step before initialization is an illegal call sequence, as through the C ABI.
//! let e = g.do_step(0.0, 0.1).unwrap_err();
//! assert_eq!(e.status, Status::Error);
//! assert_eq!(e.message, "fmi2DoStep: illegal call sequence: not allowed in state Instantiated");
//! assert_eq!(g.state(), State::Error);
//! g.reset().unwrap();
//! g.setup_experiment(None, 0.0, None).unwrap();
//! g.enter_initialization_mode().unwrap();
//! g.exit_initialization_mode().unwrap();
//! g.set_real(&[1, 3], &[2.0, 3.0]).unwrap(); // u, and the tunable k between steps
//! assert_eq!(g.do_step(0.0, 0.1), Ok(Status::Ok));
//! let mut y = [0.0];
//! g.get_real(&[2], &mut y).unwrap();
//! assert_eq!(y[0], 6.0);
//! // Outputs cannot be set; the error names the variable and the reason.
//! let e = g.set_real(&[2], &[1.0]).unwrap_err();
//! assert!(e.message.contains("`y`") && e.message.contains("cannot be set"), "{e}");
//! ```

use std::any::Any;
use std::ffi::CString;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::clock::Clock;
use crate::computed::Computed;
use crate::ffi::Status;
use crate::logging::{Logger, Num};
use crate::model::{Experiment, Model, StepError};
use crate::state::{Function, State};
use crate::twins::NameSets;
use crate::variables::{Causality, Table, Type, Value, Variable};

/// Marks a live instance (checked on every call, cleared on free).
pub(crate) const INSTANCE_MAGIC: u64 = 0x4649_4d32_534c_4156;

/// Largest value reference (keeps the dense index small).
pub const MAX_VALUE_REFERENCE: u32 = 1 << 20;

/// Tolerance of the `currentCommunicationPoint` check in `fmi2DoStep`, relative to
/// max(1 s, |FMU time|) and independent of the step size: a master's `t_k = start + k h`
/// and an accumulated `t += h` differ by a few ulps of t, a skipped or repeated
/// communication point by at least one step.
pub const TIME_TOLERANCE: f64 = 1e-9;

/// The absolute tolerance of a time comparison at `t`: [`TIME_TOLERANCE`] * max(1, |t|).
#[inline]
pub fn time_tolerance(t: f64) -> f64 {
    TIME_TOLERANCE * t.abs().max(1.0)
}

/// Why an FMI call failed: `fmi2Error` (the instance is now in state `Error`) or
/// `fmi2Fatal` (a panic in the model; the instance is now `Fatal`). The message names the
/// function and the problem, and is the one the logger received.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct CallError {
    /// The FMI function that failed.
    pub function: Function,
    /// `Status::Error` or `Status::Fatal`.
    pub status: Status,
    pub message: String,
}

/// What an FMI call returns: `Ok` with `fmi2OK` or a non-failing status (`fmi2Discard` from
/// [`Instance::do_step`] and the status inquiries), or the failure.
pub type CallResult<T = Status> = Result<T, CallError>;

fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}

/// How many elements of the [`Table::reals_slice`] vector of variable `i` follow it in the
/// table (0 for other variables).
fn slice_rest<M>(table: &Table<M>, i: usize) -> u32 {
    let same = |a: &Variable<M>, b: &Variable<M>| match (&a.value, &b.value) {
        (Value::Real { slice: Some(x), .. }, Value::Real { slice: Some(y), .. }) => {
            std::sync::Arc::ptr_eq(x, y)
        }
        _ => false,
    };
    let v = &table.vars[i];
    table.vars[i + 1..]
        .iter()
        .enumerate()
        .take_while(|(d, w)| {
            same(v, w)
                && w.index == v.index + d + 1
                && w.value_reference == v.value_reference + *d as u32 + 1
        })
        .count() as u32
}

/// One FMI 2.0 Co-Simulation instance of the model `M` (see the module documentation).
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) state: State,
    pub(crate) logger: Logger,
    pub(crate) guid: String,
    pub(crate) table: Table<M>,
    /// `by_vr[vr]` = (index into `table.vars`, or `u32::MAX`; the variable's type; how many
    /// elements of its [`Table::reals_slice`] vector follow it, at value references
    /// `vr + 1..`): the per-value type check of get/set reads this compact array, not the
    /// variable, and a run of a vector's elements is read or written with one lens call.
    by_vr: Vec<(u32, Type, u32)>,
    pub(crate) model: M,
    /// The Real variables the model computes (outputs, locals, calculated parameters): the
    /// shared non-finite check after `exit_initialization` and every `do_step` reads them.
    computed: Computed<M>,
    pub(crate) resources: Option<PathBuf>,
    /// The instance's time, `anchor + k h` ([`Clock`]).
    pub(crate) clock: Clock,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) tolerance: Option<f64>,
    /// The model asked to end the simulation (`fmi2Terminated`).
    pub(crate) terminate_requested: bool,
    /// Status of the last `fmi2DoStep` (`fmi2DoStepStatus`).
    pub(crate) last_step: Status,
    /// Tunable parameters were set since the last step.
    pub(crate) parameters_dirty: bool,
    /// Values were set in initialization mode since the initial outputs were last computed.
    initial_dirty: bool,
    /// Direct feedthrough: inputs were set since the outputs were computed.
    feedthrough_dirty: bool,
    /// Keeps the strings returned by `fmi2GetString` alive until the next call.
    strings: Vec<CString>,
    /// The enumeration/`_code` twin contradiction rule ([`crate::twins`]).
    twin_sets: NameSets,
    /// The C name of the function being called when it is not the FMI 2.0 one: set by the
    /// FMI 3.0 front ([`crate::fmi3`]) for the duration of each call, so that messages name
    /// the function the environment called (`fmi3SetFloat64`, not `fmi2SetReal`).
    pub(crate) alias: Option<&'static str>,
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate` of a Co-Simulation instance: `guid` must be the FMU's GUID
    /// ([`guid_or_error`](crate::guid_or_error) of `M`, the `guid` of its modelDescription.xml),
    /// `resources` is the unpacked `resources/` folder, if any. A failure is logged (with
    /// status Error) and returned.
    pub fn instantiate(
        instance_name: &str,
        guid: &str,
        resources: Option<PathBuf>,
        logger: Logger,
    ) -> CallResult<Self> {
        Self::instantiate_with(
            &crate::abi::guid_or_error::<M>(),
            instance_name,
            Some(guid),
            resources,
            logger,
        )
    }

    /// [`Instance::instantiate`] with the FMU's own GUID computed beforehand (the C ABI
    /// computes it once per process); `guid` is `None` when the environment passed NULL.
    pub(crate) fn instantiate_with(
        own_guid: &Result<String, String>,
        instance_name: &str,
        guid: Option<&str>,
        resources: Option<PathBuf>,
        logger: Logger,
    ) -> CallResult<Self> {
        let fail = |logger: Logger, msg: String| {
            let message = format!("fmi2Instantiate: {msg}");
            logger.log(Status::Error, &message);
            Err(CallError {
                function: Function::Instantiate,
                status: Status::Error,
                message,
            })
        };
        if instance_name.trim().is_empty() {
            return fail(logger, "instanceName must be a non-empty string".into());
        }
        let own_guid = match own_guid {
            Ok(g) => g,
            Err(e) => return fail(logger, format!("invalid variable table: {e}")),
        };
        match guid {
            Some(g) if g == own_guid => {}
            Some(g) => {
                return fail(
                    logger,
                    format!(
                        "fmuGUID {g} does not match this FMU's GUID {own_guid}: the modelDescription.xml belongs to another build"
                    ),
                );
            }
            None => return fail(logger, "fmuGUID is NULL".into()),
        }
        let table = crate::twins::table::<M>();
        let twin_sets = NameSets::of::<M>(&table);
        let mut by_vr = Vec::new();
        for (i, v) in table.vars.iter().enumerate() {
            let vr = v.value_reference as usize;
            if by_vr.len() <= vr {
                by_vr.resize(vr + 1, (u32::MAX, Type::Real, 0));
            }
            by_vr[vr] = (i as u32, v.ty(), slice_rest(&table, i));
        }
        let computed = Computed::of(&table);
        let mut model = M::new();
        let instantiated = catch_unwind(AssertUnwindSafe(|| {
            model.instantiated(resources.as_deref())
        }));
        match instantiated {
            Ok(Ok(())) => {}
            Ok(Err(e)) => return fail(logger, e.0),
            Err(payload) => {
                return fail(
                    logger,
                    format!("panic in the model: {}", panic_message(payload.as_ref())),
                );
            }
        }
        logger.debug(|| {
            format!(
                "fmi2Instantiate: {} instance `{instance_name}`",
                M::MODEL_IDENTIFIER
            )
        });
        Ok(Instance {
            magic: INSTANCE_MAGIC,
            state: State::Instantiated,
            logger,
            guid: own_guid.clone(),
            table,
            by_vr,
            model,
            computed,
            resources,
            clock: Clock::at(0.0),
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            terminate_requested: false,
            last_step: Status::Ok,
            parameters_dirty: false,
            initial_dirty: false,
            feedthrough_dirty: false,
            strings: Vec::new(),
            twin_sets,
            alias: None,
        })
    }

    /// The state of the Co-Simulation state machine.
    pub fn state(&self) -> State {
        self.state
    }

    pub fn instance_name(&self) -> &str {
        self.logger.instance_name()
    }

    /// The FMU's GUID.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The variable table.
    pub fn variables(&self) -> &Table<M> {
        &self.table
    }

    /// The model, read-only (changes go through the setters and their checks).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The C name of `f` in this call: the FMI 3.0 front's alias, else the FMI 2.0 name.
    #[inline]
    pub(crate) fn fname(&self, f: Function) -> &'static str {
        self.alias.unwrap_or(f.name())
    }

    /// Runs the FMI function `f`: the state check, the debug log of the call, then `body`
    /// with panics caught. An `Err(message)` of the body is logged (prefixed with the
    /// function's name unless it names one) and enters `Error`; a panic enters `Fatal`.
    #[inline]
    pub(crate) fn call<T>(
        &mut self,
        f: Function,
        body: impl FnOnce(&mut Self) -> Result<T, String>,
    ) -> CallResult<T> {
        let name = self.fname(f);
        if !f.supported() {
            return Err(self.fail(
                f,
                format!(
                    "{}: not supported by this FMU (FMI 2.0 Co-Simulation only; see the capability flags in modelDescription.xml)",
                    name
                ),
            ));
        }
        if !f.allowed().contains(self.state) {
            return Err(self.fail(
                f,
                format!(
                    "{}: illegal call sequence: not allowed in state {}",
                    name,
                    self.state.name()
                ),
            ));
        }
        self.logger
            .debug(|| format!("{} in state {}", name, self.state.name()));
        match catch_unwind(AssertUnwindSafe(|| body(self))) {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(msg)) => Err(self.fail(f, msg)),
            Err(payload) => Err(self.fatal(
                f,
                format!(
                    "{}: panic in the model: {}",
                    name,
                    panic_message(payload.as_ref())
                ),
            )),
        }
    }

    /// The state check of `f`, then the failure `message` (an argument the C ABI could not
    /// convert): the same log, state and result as a failing body.
    #[cold]
    pub(crate) fn reject(&mut self, f: Function, message: String) -> CallResult {
        self.call(f, |_| Err(message))
    }

    /// Logs `msg` as an error and enters `Error` (unless already `Fatal`).
    #[cold]
    pub(crate) fn fail(&mut self, f: Function, msg: String) -> CallError {
        let message = if msg.starts_with("fmi2") || msg.starts_with("fmi3") {
            msg
        } else {
            format!("{}: {msg}", self.fname(f))
        };
        self.logger.log(Status::Error, &message);
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        CallError {
            function: f,
            status: Status::Error,
            message,
        }
    }

    /// Enters `Fatal` and logs `message` (a panic; a panicking logger is ignored).
    #[cold]
    pub(crate) fn fatal(&mut self, f: Function, message: String) -> CallError {
        self.state = State::Fatal;
        let logger = &self.logger;
        let _ = catch_unwind(AssertUnwindSafe(|| logger.log(Status::Fatal, &message)));
        CallError {
            function: f,
            status: Status::Fatal,
            message,
        }
    }

    #[inline]
    fn var(&self, function: &str, vr: u32, types: &[Type]) -> Result<usize, String> {
        match self.by_vr.get(vr as usize) {
            Some(&(i, ty, _)) if i != u32::MAX && types.contains(&ty) => Ok(i as usize),
            _ => Err(self.var_error(function, vr)),
        }
    }

    /// Why [`Instance::var`] refused `vr`.
    #[cold]
    fn var_error(&self, function: &str, vr: u32) -> String {
        let i = self.by_vr.get(vr as usize).map_or(u32::MAX, |e| e.0);
        match self.table.vars.get(i as usize) {
            None => format!("{function}: unknown value reference {vr}"),
            Some(v) => format!(
                "{function}: value reference {vr} is `{}`, a {} variable",
                v.name,
                v.ty().name()
            ),
        }
    }

    /// The value and value-reference arrays of a get or set have the same length (always
    /// so through the C ABI, which has one `nvr`).
    #[inline]
    fn same_length(function: &str, vrs: usize, values: usize) -> Result<(), String> {
        if vrs == values {
            Ok(())
        } else {
            Err(format!(
                "{function}: {vrs} value references but {values} values"
            ))
        }
    }

    #[inline]
    fn check_settable(&self, function: &str, v: &Variable<M>) -> Result<(), String> {
        v.settable_in(self.state).map_err(|why| {
            format!(
                "{function}: `{}` (value reference {}, causality {}, variability {}) cannot be set in state {}: {why}",
                v.name,
                v.value_reference,
                v.causality.name(),
                v.variability.name(),
                self.state.name()
            )
        })
    }

    fn after_set(&mut self, i: usize) {
        if self.state == State::InitializationMode {
            self.initial_dirty = true;
        }
        if M::DIRECT_FEEDTHROUGH
            && self.state == State::StepComplete
            && self.table.vars[i].causality == Causality::Input
        {
            self.feedthrough_dirty = true;
        }
        if self.state == State::StepComplete && self.table.vars[i].causality == Causality::Parameter
        {
            self.parameters_dirty = true;
        }
    }

    /// The outputs follow the values set so far: in initialization mode (section 4.2.4:
    /// initial unknowns can be inquired in initialization mode), and between steps for a
    /// model with direct feedthrough ([`Model::inputs_changed`]); they must be finite.
    fn refresh_outputs(&mut self, function: &str) -> Result<(), String> {
        if M::DIRECT_FEEDTHROUGH && self.feedthrough_dirty && self.state == State::StepComplete {
            self.model
                .inputs_changed()
                .map_err(|e| format!("{function}: {e}"))?;
            self.check_computed(function)?;
            self.feedthrough_dirty = false;
        }
        if self.state == State::InitializationMode && self.initial_dirty {
            let experiment = Experiment {
                start_time: self.start_time,
                stop_time: self.stop_time,
                tolerance: self.tolerance,
            };
            self.model
                .initial_outputs(&experiment)
                .map_err(|e| format!("{function}: {e}"))?;
            self.check_computed(function)?;
            self.initial_dirty = false;
        }
        Ok(())
    }

    /// `fmi2SetDebugLogging`: `categories` empty = all (see [`crate::logging`]).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult {
        self.call(Function::SetDebugLogging, |i| {
            i.logger.set_debug_logging(on, categories)?;
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetReal`.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.call(Function::GetReal, |i| i.get_real_body(vrs, out))
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables).
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.call(Function::GetInteger, |i| i.get_integer_body(vrs, out))
    }

    /// `fmi2GetBoolean`: fmi2Boolean values (0 or 1).
    #[inline]
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.call(Function::GetBoolean, |i| i.get_boolean_body(vrs, out))
    }

    /// The strings of the last successful `get_string`.
    pub(crate) fn strings(&self) -> &[CString] {
        &self.strings
    }

    /// `fmi2GetString`: the strings (NUL characters shown as `\0`), valid until the next
    /// `get_string`.
    pub fn get_string(&mut self, vrs: &[u32]) -> CallResult<&[CString]> {
        self.call(Function::GetString, |i| i.get_string_body(vrs))?;
        Ok(&self.strings)
    }

    /// `fmi2SetReal`: finite values within the variables' bounds, of variables settable in
    /// the current state.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.call(Function::SetReal, |i| i.set_real_body(vrs, values))
    }

    /// `fmi2SetInteger` (Integer and Enumeration variables).
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.call(Function::SetInteger, |i| i.set_integer_body(vrs, values))
    }

    /// `fmi2SetBoolean`: fmi2Boolean values, fmi2True (1) or fmi2False (0); anything else is
    /// rejected.
    #[inline]
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.call(Function::SetBoolean, |i| i.set_boolean_body(vrs, values))
    }

    /// `fmi2SetString`.
    pub fn set_string<S: AsRef<str>>(&mut self, vrs: &[u32], values: &[S]) -> CallResult {
        self.set_string_by(vrs, values.len(), |k| Some(values[k].as_ref()))
    }

    /// `fmi2SetString` with value `k` given by `value(k)`: `None` for a NULL or non-UTF-8
    /// C string (refused when its variable is reached).
    pub(crate) fn set_string_by<'s>(
        &mut self,
        vrs: &[u32],
        n: usize,
        value: impl Fn(usize) -> Option<&'s str>,
    ) -> CallResult {
        self.call(Function::SetString, |i| i.set_string_body(vrs, n, value))
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> CallResult {
        self.call(Function::SetupExperiment, |i| {
            i.setup_experiment_body(tolerance, start_time, stop_time)
        })
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.call(Function::EnterInitializationMode, |i| {
            i.initial_dirty = true;
            i.state = State::InitializationMode;
            Ok(Status::Ok)
        })
    }

    /// `fmi2ExitInitializationMode`: the model validates its parameters and computes its
    /// outputs at the start time, which must be finite (else fmi2Error naming them).
    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.call(Function::ExitInitializationMode, |i| {
            let experiment = Experiment {
                start_time: i.start_time,
                stop_time: i.stop_time,
                tolerance: i.tolerance,
            };
            i.model
                .exit_initialization(&experiment)
                .map_err(|e| format!("{}: {e}", i.fname(Function::ExitInitializationMode)))?;
            i.check_computed(i.fname(Function::ExitInitializationMode))?;
            i.clock = Clock::at(i.start_time);
            i.parameters_dirty = false;
            i.feedthrough_dirty = false;
            i.state = State::StepComplete;
            Ok(Status::Ok)
        })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult {
        self.call(Function::Terminate, |i| {
            i.model.terminate();
            i.state = State::Terminated;
            Ok(Status::Ok)
        })
    }

    /// `fmi2Reset`: a fresh model, back in state `Instantiated`.
    pub fn reset(&mut self) -> CallResult {
        self.call(Function::Reset, |i| {
            let mut model = M::new();
            model
                .instantiated(i.resources.as_deref())
                .map_err(|e| format!("{}: {e}", i.fname(Function::Reset)))?;
            i.model = model;
            i.state = State::Instantiated;
            i.clock = Clock::at(0.0);
            i.start_time = 0.0;
            i.stop_time = None;
            i.tolerance = None;
            i.terminate_requested = false;
            i.last_step = Status::Ok;
            i.parameters_dirty = false;
            i.feedthrough_dirty = false;
            i.twin_sets.clear();
            Ok(Status::Ok)
        })
    }

    /// `fmi2DoStep(t, h)` (section 4.2.2): `t` must be the instance's time within
    /// [`time_tolerance`] of it (not of h: a backward or skipped communication point is an
    /// error for any step size), `h > 0`, the step must end by the stop time. The model
    /// steps on the instance's [`Clock`], not on `t`: it gets the [`Step`](crate::Step)
    /// `anchor + k h` to `anchor + (k + 1) h`, so a master that accumulates `t += h` and one
    /// that computes `t0 + k h` drive it through the same times bit for bit; tunable
    /// parameters set since the last step reach the model (`Model::parameters_changed`)
    /// first. After the model's step every Real variable it computes must be finite, else
    /// fmi2Error naming them. `Ok(Status::Discard)`: the model discarded the step (state
    /// `StepFailed`).
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.call(Function::DoStep, |i| i.do_step_body(t, h))
    }

    /// `fmi2CancelStep`: only allowed in `StepInProgress`, which is never entered (the steps
    /// are synchronous), so always the illegal-call error.
    pub fn cancel_step(&mut self) -> CallResult {
        self.call(Function::CancelStep, |_| Ok(Status::Ok))
    }

    /// `fmi2GetStatus(fmi2DoStepStatus)`: the status of the last `fmi2DoStep`.
    pub fn do_step_status(&mut self) -> CallResult<Status> {
        self.call(Function::GetStatus, |i| Ok(i.last_step))
    }

    /// The instance's time ([`Clock::time`]): the start time, then the end of the last
    /// completed step.
    pub fn time(&self) -> f64 {
        self.clock.time()
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`: the end of the last completed step.
    pub fn last_successful_time(&mut self) -> CallResult<f64> {
        self.call(Function::GetRealStatus, |i| Ok(i.clock.time()))
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: whether the model asked to end the simulation.
    pub fn terminated(&mut self) -> CallResult<bool> {
        self.call(Function::GetBooleanStatus, |i| Ok(i.terminate_requested))
    }

    /// A status inquiry `f` for a kind it does not answer: `fmi2Discard` with `message`
    /// logged (section 4.2.3).
    pub(crate) fn status_unavailable(&mut self, f: Function, message: String) -> CallResult {
        self.call(f, |i| {
            i.logger.log(Status::Discard, &message);
            Ok(Status::Discard)
        })
    }

    /// A function this FMU does not support: logged, `fmi2Error`.
    pub(crate) fn unsupported(&mut self, f: Function) -> CallResult {
        debug_assert!(!f.supported());
        self.call(f, |_| Ok(Status::Error))
    }

    #[inline]
    fn get_real_body(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Status, String> {
        let fname = self.fname(Function::GetReal);
        Self::same_length(fname, vrs.len(), out.len())?;
        self.refresh_outputs(fname)?;
        let mut k = 0;
        while k < vrs.len() {
            let i = self.var(fname, vrs[k], &[Type::Real])?;
            let n = self.run(vrs, k);
            let v = &self.table.vars[i];
            if let Value::Real { lens, slice, .. } = &v.value {
                // The next n - 1 value references are the vector's next elements.
                let read = slice.as_ref().is_some_and(|slice| {
                    let from = slice(&mut self.model).get(v.index..v.index + n);
                    from.map(|from| out[k..k + n].copy_from_slice(from))
                        .is_some()
                });
                if !read {
                    for (d, o) in out[k..k + n].iter_mut().enumerate() {
                        *o = *lens(&mut self.model, v.index + d);
                    }
                }
            }
            k += n;
        }
        // Branch-free; one test after the loop.
        if !out.iter().fold(true, |ok, x| ok & x.is_finite()) {
            return Err(self.non_finite_read(vrs, out));
        }
        Ok(Status::Ok)
    }

    /// How many of `vrs[k..]` (at least 1) are consecutive elements of the vector of
    /// `vrs[k]` (a [`Table::reals_slice`] vector: its elements have consecutive value
    /// references), so that one lens call reads or writes them all.
    #[inline]
    fn run(&self, vrs: &[u32], k: usize) -> usize {
        let rest = self.by_vr.get(vrs[k] as usize).map_or(0, |e| e.2) as usize;
        let mut n = 1;
        while n <= rest && k + n < vrs.len() && vrs[k + n] == vrs[k] + n as u32 {
            n += 1;
        }
        n
    }

    #[inline]
    fn get_integer_body(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, String> {
        let fname = self.fname(Function::GetInteger);
        Self::same_length(fname, vrs.len(), out.len())?;
        self.refresh_outputs(fname)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let i = self.var(fname, *vr, &[Type::Integer, Type::Enumeration])?;
            let v = &self.table.vars[i];
            match &v.value {
                Value::Integer { get, .. } | Value::Enumeration { get, .. } => {
                    *o = get(&mut self.model, v.index)
                }
                _ => {}
            }
        }
        Ok(Status::Ok)
    }

    #[inline]
    fn get_boolean_body(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Status, String> {
        let fname = self.fname(Function::GetBoolean);
        Self::same_length(fname, vrs.len(), out.len())?;
        self.refresh_outputs(fname)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let i = self.var(fname, *vr, &[Type::Boolean])?;
            let v = &self.table.vars[i];
            if let Value::Boolean { lens } = &v.value {
                *o = i32::from(*lens(&mut self.model, v.index));
            }
        }
        Ok(Status::Ok)
    }

    /// Fills `self.strings`; they stay valid until the next `fmi2GetString`.
    fn get_string_body(&mut self, vrs: &[u32]) -> Result<(), String> {
        let fname = self.fname(Function::GetString);
        self.refresh_outputs(fname)?;
        let mut strings = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let i = self.var(fname, *vr, &[Type::String])?;
            let v = &self.table.vars[i];
            if let Value::String { lens } = &v.value {
                let s = lens(&mut self.model, v.index);
                strings.push(CString::new(s.replace('\0', "\\0")).expect("NUL replaced"));
            }
        }
        self.strings = strings;
        Ok(())
    }

    #[inline]
    fn set_real_body(&mut self, vrs: &[u32], values: &[f64]) -> Result<Status, String> {
        let fname = self.fname(Function::SetReal);
        Self::same_length(fname, vrs.len(), values.len())?;
        let mut k = 0;
        while k < vrs.len() {
            let i = self.var(fname, vrs[k], &[Type::Real])?;
            // The elements of one vector share causality, variability and bounds.
            let n = self.run(vrs, k);
            let v = &self.table.vars[i];
            self.check_settable(fname, v)?;
            let xs = &values[k..k + n];
            if let Value::Real {
                lens,
                slice,
                min,
                max,
                ..
            } = &v.value
            {
                // The absent bounds as infinite ones: one branch-free test per value.
                let (lo, hi) = (
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY),
                );
                let ok = |x: &f64| x.is_finite() & (*x >= lo) & (*x <= hi);
                if !xs.iter().fold(true, |all, x| all & ok(x)) {
                    let d = xs.iter().position(|x| !ok(x)).unwrap_or(0);
                    return Err(self.rejected_real(fname, i + d, xs[d]));
                }
                let written = slice.as_ref().is_some_and(|slice| {
                    let to = slice(&mut self.model).get_mut(v.index..v.index + n);
                    to.map(|to| to.copy_from_slice(xs)).is_some()
                });
                if !written {
                    for (d, &x) in xs.iter().enumerate() {
                        *lens(&mut self.model, v.index + d) = x;
                    }
                }
            }
            self.after_set(i);
            k += n;
        }
        Ok(Status::Ok)
    }

    /// Why `fmi2SetReal` refused `x` for the Real variable `i`: not finite, or out of its
    /// bounds.
    #[cold]
    fn rejected_real(&self, fname: &str, i: usize, x: f64) -> String {
        let v = &self.table.vars[i];
        let (min, max) = match &v.value {
            Value::Real { min, max, .. } => (*min, *max),
            _ => (None, None),
        };
        if !x.is_finite() {
            format!(
                "{fname}: `{}` = {} rejected: not a finite number",
                v.name,
                Num(x)
            )
        } else if let Some(min) = min.filter(|m| x < *m) {
            format!(
                "{fname}: `{}` = {} rejected: below its minimum {}",
                v.name,
                Num(x),
                Num(min)
            )
        } else {
            format!(
                "{fname}: `{}` = {} rejected: above its maximum {}",
                v.name,
                Num(x),
                Num(max.unwrap_or(f64::INFINITY))
            )
        }
    }

    #[inline]
    fn set_integer_body(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, String> {
        let fname = self.fname(Function::SetInteger);
        Self::same_length(fname, vrs.len(), values.len())?;
        for (vr, &x) in vrs.iter().zip(values) {
            let i = self.var(fname, *vr, &[Type::Integer, Type::Enumeration])?;
            let v = &self.table.vars[i];
            self.check_settable(fname, v)?;
            let set = match &v.value {
                Value::Integer { set, min, max, .. } => {
                    if let Some(min) = min.filter(|m| x < *m) {
                        return Err(format!(
                            "{fname}: `{}` = {x} rejected: below its minimum {min}",
                            v.name
                        ));
                    }
                    if let Some(max) = max.filter(|m| x > *m) {
                        return Err(format!(
                            "{fname}: `{}` = {x} rejected: above its maximum {max}",
                            v.name
                        ));
                    }
                    set
                }
                Value::Enumeration { ty, set, .. } => {
                    if ty.item(x).is_none() {
                        return Err(format!(
                            "{fname}: `{}` = {x} rejected: not an item of enumeration {} ({})",
                            v.name,
                            ty.name,
                            ty.listing("=")
                        ));
                    }
                    set
                }
                _ => return Err(self.var_error(fname, *vr)),
            };
            if let Some(pair) = v.twin {
                let code = v.ty() == Type::Integer;
                self.twin_sets.check(fname, pair, code, x)?;
                self.twin_sets.record(pair, code, x);
            }
            set(&mut self.model, v.index, x);
            self.after_set(i);
        }
        Ok(Status::Ok)
    }

    #[inline]
    fn set_boolean_body(&mut self, vrs: &[u32], values: &[i32]) -> Result<Status, String> {
        let fname = self.fname(Function::SetBoolean);
        Self::same_length(fname, vrs.len(), values.len())?;
        for (vr, &x) in vrs.iter().zip(values) {
            let i = self.var(fname, *vr, &[Type::Boolean])?;
            let v = &self.table.vars[i];
            self.check_settable(fname, v)?;
            if x != 0 && x != 1 {
                return Err(format!(
                    "{fname}: `{}` = {x} rejected: {}",
                    v.name,
                    if fname.starts_with("fmi3") {
                        "an fmi3Boolean is true (1) or false (0)"
                    } else {
                        "an fmi2Boolean is fmi2True (1) or fmi2False (0)"
                    }
                ));
            }
            if let Value::Boolean { lens } = &v.value {
                *lens(&mut self.model, v.index) = x == 1;
            }
            self.after_set(i);
        }
        Ok(Status::Ok)
    }

    fn set_string_body<'s>(
        &mut self,
        vrs: &[u32],
        n: usize,
        value: impl Fn(usize) -> Option<&'s str>,
    ) -> Result<Status, String> {
        let fname = self.fname(Function::SetString);
        Self::same_length(fname, vrs.len(), n)?;
        for (k, vr) in vrs.iter().enumerate() {
            let i = self.var(fname, *vr, &[Type::String])?;
            let v = &self.table.vars[i];
            self.check_settable(fname, v)?;
            let Some(x) = value(k) else {
                return Err(format!(
                    "{fname}: `{}`: the value is NULL or not UTF-8",
                    v.name
                ));
            };
            if let Value::String { lens } = &v.value {
                *lens(&mut self.model, v.index) = x.to_string();
            }
            self.after_set(i);
        }
        Ok(Status::Ok)
    }

    fn setup_experiment_body(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<Status, String> {
        let fname = self.fname(Function::SetupExperiment);
        if !start_time.is_finite() {
            return Err(format!(
                "{fname}: startTime = {} is not finite",
                Num(start_time)
            ));
        }
        if let Some(stop) =
            stop_time.filter(|s| s.partial_cmp(&start_time).is_none_or(|o| o.is_lt()))
        {
            return Err(format!(
                "{fname}: stopTime = {} is before startTime = {}",
                Num(stop),
                Num(start_time)
            ));
        }
        if let Some(stop) = stop_time.filter(|s| !s.is_finite()) {
            return Err(format!(
                "{fname}: stopTime = {} is not finite (leave it undefined instead)",
                Num(stop)
            ));
        }
        if let Some(tol) = tolerance.filter(|t| !t.is_finite()) {
            return Err(format!("{fname}: tolerance = {} is not finite", Num(tol)));
        }
        self.tolerance = tolerance;
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.clock = Clock::at(start_time);
        Ok(Status::Ok)
    }

    #[inline]
    fn do_step_body(&mut self, t: f64, h: f64) -> Result<Status, String> {
        let fname = self.fname(Function::DoStep);
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!(
                "{fname}: communicationStepSize = {} must be finite and > 0",
                Num(h)
            ));
        }
        let time = self.clock.time();
        let tol = time_tolerance(time);
        let offset = (t - time).abs();
        if offset.is_nan() || offset > tol {
            return Err(format!(
                "{fname}: currentCommunicationPoint = {} differs from the FMU's time {} (tolerance {tol:e}); \
                 going back in time needs fmi2SetFMUstate",
                Num(t),
                Num(time)
            ));
        }
        let (step, next) = self.clock.step(h);
        if !step.end.is_finite() {
            return Err(format!(
                "{fname}: the step from {} by {} ends at {}",
                Num(step.t),
                Num(h),
                Num(step.end)
            ));
        }
        if let Some(stop) = self.stop_time
            && step.end > stop + time_tolerance(stop)
        {
            return Err(format!(
                "{fname}: the step to {} goes beyond stopTime = {}",
                Num(step.end),
                Num(stop)
            ));
        }
        if self.parameters_dirty {
            self.model
                .parameters_changed()
                .map_err(|e| format!("{fname}: {e}"))?;
            self.parameters_dirty = false;
        }
        match self.model.do_step(&step) {
            Ok(()) => {
                if let Err(e) = self.check_computed("") {
                    return Err(format!("{fname}({}, {}): {e}", Num(t), Num(h)));
                }
                self.clock = next;
                self.last_step = Status::Ok;
                Ok(Status::Ok)
            }
            Err(StepError::Discard(msg)) => {
                self.discard(t, h, &msg, false);
                Ok(Status::Discard)
            }
            Err(StepError::Terminate(msg)) => {
                self.discard(t, h, &msg, true);
                Ok(Status::Discard)
            }
            Err(StepError::Error(msg)) => Err(format!("{fname}({}, {}): {msg}", Num(t), Num(h))),
        }
    }

    /// A discarded step: the clock stays at the step's start (fmi2LastSuccessfulTime).
    fn discard(&mut self, t: f64, h: f64, msg: &str, terminate: bool) {
        self.last_step = Status::Discard;
        self.terminate_requested = terminate;
        self.state = State::StepFailed;
        self.logger.log(
            Status::Discard,
            &format!(
                "{}({}, {}): {msg}",
                self.fname(Function::DoStep),
                Num(t),
                Num(h)
            ),
        );
    }

    /// The shared non-finite check of what the model computed (after
    /// `exit_initialization` and every `do_step`): every Real output, local and calculated
    /// parameter must be finite ([`Computed`]: one pass, no allocation); the message (naming
    /// the variables) only on failure. `function` prefixes the message.
    #[inline]
    fn check_computed(&mut self, function: &str) -> Result<(), String> {
        if self.computed.all_finite(&mut self.model) {
            Ok(())
        } else {
            Err(self.non_finite_computed(function))
        }
    }

    #[cold]
    fn non_finite_computed(&mut self, function: &str) -> String {
        let bad = self.computed.non_finite(&self.table, &mut self.model);
        let prefix = if function.is_empty() {
            String::new()
        } else {
            format!("{function}: ")
        };
        format!(
            "{prefix}the model computed non-finite values from finite inputs: {}",
            self.name_values(&bad)
        )
    }

    /// Why `fmi2GetReal` refused to return the values `out` of `vrs`.
    #[cold]
    fn non_finite_read(&self, vrs: &[u32], out: &[f64]) -> String {
        let bad: Vec<(usize, f64)> = vrs
            .iter()
            .zip(out)
            .filter(|(_, x)| !x.is_finite())
            .filter_map(|(vr, x)| {
                let i = self.by_vr.get(*vr as usize)?.0;
                Some((i as usize, *x))
            })
            .collect();
        let why = if bad.iter().all(|&(i, _)| self.table.vars[i].on_demand) {
            "outputs computed when read, undefined at the current state"
        } else {
            "an earlier failure left them"
        };
        format!(
            "{}: not returning non-finite values: {} ({why})",
            self.fname(Function::GetReal),
            self.name_values(&bad)
        )
    }

    /// "`y` = NaN (value reference 2), ..." for up to five `(variable index, value)`.
    fn name_values(&self, bad: &[(usize, f64)]) -> String {
        let mut parts: Vec<String> = bad
            .iter()
            .take(5)
            .map(|&(i, x)| {
                let v = &self.table.vars[i];
                format!(
                    "`{}` = {} (value reference {})",
                    v.name,
                    Num(x),
                    v.value_reference
                )
            })
            .collect();
        if bad.len() > 5 {
            parts.push(format!("and {} more", bad.len() - 5));
        }
        parts.join(", ")
    }
}
