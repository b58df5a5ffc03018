//! `fmi2_slave::Instance`, the FMI 2.0 Co-Simulation interface as a Rust API: its state
//! machine against the standard's table, its statuses and messages against the C ABI of
//! the built example FMU, and the `Model::parameters_changed` contract.

mod common;

use std::sync::{Arc, Mutex};

use common::first_order::FirstOrder;
use common::{Lib, Log, vr};
use fmi2_slave::conformance::standard_allows;
use fmi2_slave::ffi::fmi2Component;
use fmi2_slave::{
    CallError, CallResult, Experiment, Function, Instance, Logger, Model, ModelError, State,
    Status, StepError, Table, guid_or_error,
};

/// (status, category, message) of every message a Rust logger received.
type Messages = Arc<Mutex<Vec<(u32, String, String)>>>;

fn recording_logger(name: &str) -> (Logger, Messages) {
    let messages: Messages = Arc::default();
    let m = messages.clone();
    let logger = Logger::with_callback(name, false, move |r| {
        m.lock().unwrap().push((
            r.status as u32,
            r.category.to_string(),
            r.message.to_string(),
        ))
    });
    (logger, messages)
}

fn instance(name: &str) -> (Instance<FirstOrder>, Messages) {
    let (logger, messages) = recording_logger(name);
    let guid = guid_or_error::<FirstOrder>().unwrap();
    let inst = Instance::instantiate(name, &guid, Some("/tmp/resources".into()), logger).unwrap();
    (inst, messages)
}

/// A fresh instance brought into `state` through the public API.
fn in_state(state: State) -> (Instance<FirstOrder>, Messages) {
    let (mut i, m) = instance("inst");
    let init = |i: &mut Instance<FirstOrder>| {
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
    };
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            i.setup_experiment(None, 0.0, None).unwrap();
            i.enter_initialization_mode().unwrap();
        }
        State::StepComplete => init(&mut i),
        State::StepFailed => {
            init(&mut i);
            i.set_real(&[vr::U], &[2e3]).unwrap();
            assert_eq!(i.do_step(0.0, 0.1), Ok(Status::Discard));
        }
        State::Terminated => {
            init(&mut i);
            i.terminate().unwrap();
        }
        State::Error => {
            assert!(i.do_step(0.0, 0.1).is_err());
        }
        State::Fatal => {
            init(&mut i);
            i.set_string(&[vr::LABEL], &["panic!"]).unwrap();
            let e = i.do_step(0.0, 0.1).unwrap_err();
            assert_eq!(e.status, Status::Fatal, "{e}");
            assert!(e.message.contains("panic in the model"), "{e}");
        }
        s => unreachable!("{s:?} is never entered"),
    }
    assert_eq!(i.state(), state);
    m.lock().unwrap().clear();
    (i, m)
}

type Call = fn(&mut Instance<FirstOrder>) -> CallResult<()>;

fn ok<T>(r: CallResult<T>) -> CallResult<()> {
    r.map(|_| ())
}

/// Every public method, as its FMI function, with arguments valid in every state that
/// allows the function.
const CALLS: &[(Function, Call)] = &[
    (Function::SetDebugLogging, |i| {
        ok(i.set_debug_logging(false, &[]))
    }),
    (Function::SetupExperiment, |i| {
        ok(i.setup_experiment(None, 0.0, None))
    }),
    (Function::EnterInitializationMode, |i| {
        ok(i.enter_initialization_mode())
    }),
    (Function::ExitInitializationMode, |i| {
        ok(i.exit_initialization_mode())
    }),
    (Function::Terminate, |i| ok(i.terminate())),
    (Function::Reset, |i| ok(i.reset())),
    (Function::GetReal, |i| ok(i.get_real(&[vr::Y], &mut [0.0]))),
    (Function::GetInteger, |i| {
        ok(i.get_integer(&[vr::STEPS], &mut [0]))
    }),
    (Function::GetBoolean, |i| {
        ok(i.get_boolean(&[vr::SETTLED], &mut [0]))
    }),
    (Function::GetString, |i| ok(i.get_string(&[vr::LABEL]))),
    (Function::SetReal, |i| ok(i.set_real(&[vr::U], &[0.1]))),
    (Function::SetInteger, |i| {
        ok(i.set_integer(&[vr::SUBSTEPS], &[2]))
    }),
    (Function::SetBoolean, |i| {
        ok(i.set_boolean(&[vr::ACTIVE], &[1]))
    }),
    (Function::SetString, |i| {
        ok(i.set_string(&[vr::LABEL], &["x"]))
    }),
    (Function::DoStep, |i| ok(i.do_step(0.0, 0.1))),
    (Function::CancelStep, |i| ok(i.cancel_step())),
    (Function::GetStatus, |i| ok(i.do_step_status())),
    (Function::GetRealStatus, |i| ok(i.last_successful_time())),
    (Function::GetBooleanStatus, |i| ok(i.terminated())),
];

/// Every public method of `Instance` in every reachable state, against the standard's table
/// of allowed calls (FMI 2.0.4 section 4.2.4, written in `fmi2_slave::conformance`
/// independently of the crate's `state` table): an allowed call succeeds; any other returns
/// fmi2Error with the illegal-call message, logs exactly that message through the Rust
/// logger, and leaves the instance in `Error` (or `Fatal`).
#[test]
fn every_method_in_every_state_follows_the_standards_table() {
    const STATES: [State; 7] = common::REACHABLE;
    let mut cells = 0;
    for &(f, call) in CALLS {
        for s in STATES {
            let (mut i, log) = in_state(s);
            let r = call(&mut i);
            let logged = log.lock().unwrap().clone();
            if standard_allows(f, s) {
                assert_eq!(r, Ok(()), "{} in {}: {logged:?}", f.name(), s.name());
            } else {
                let e: CallError = r.expect_err(f.name());
                let want = format!(
                    "{}: illegal call sequence: not allowed in state {}",
                    f.name(),
                    s.name()
                );
                assert_eq!(
                    (e.function, e.status, &e.message),
                    (f, Status::Error, &want)
                );
                assert_eq!(logged, [(3, "logStatusError".to_string(), want)]);
                let after = if s == State::Fatal {
                    State::Fatal
                } else {
                    State::Error
                };
                assert_eq!(i.state(), after, "{} in {}", f.name(), s.name());
            }
            cells += 1;
        }
    }
    assert_eq!(cells, CALLS.len() * STATES.len());
}

/// One call of the differential script below.
#[derive(Clone, Copy, Debug)]
enum Op {
    Setup(Option<f64>),
    Enter,
    Exit,
    Step(f64, f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, i32),
    SetString(u32, &'static str),
    GetReal(u32),
    GetInteger(u32),
    GetBoolean(u32),
    SetDebug(bool),
    Terminate,
    Reset,
}

/// Runs `op` through the C ABI: (status, value bits of a get).
fn c_call(lib: &Lib, c: fmi2Component, op: Op) -> (u32, u64) {
    let mut r = [0.0];
    let mut n = [0];
    match op {
        Op::Setup(stop) => (lib.setup(c, 0.0, stop), 0),
        Op::Enter => (lib.enter_init(c), 0),
        Op::Exit => (lib.exit_init(c), 0),
        Op::Step(t, h) => (lib.do_step(c, t, h), 0),
        Op::SetReal(v, x) => (lib.set_real(c, &[v], &[x]), 0),
        Op::SetInteger(v, x) => (lib.set_integer(c, &[v], &[x]), 0),
        Op::SetBoolean(v, x) => (lib.set_boolean(c, &[v], &[x]), 0),
        Op::SetString(v, x) => (lib.set_string(c, &[v], &[x]), 0),
        Op::GetReal(v) => (lib.get_real(c, &[v], &mut r), r[0].to_bits()),
        Op::GetInteger(v) => (lib.get_integer(c, &[v], &mut n), n[0] as u64),
        Op::GetBoolean(v) => (lib.get_boolean(c, &[v], &mut n), n[0] as u64),
        Op::SetDebug(on) => (lib.set_debug_logging(c, on, &[]), 0),
        Op::Terminate => (lib.terminate(c), 0),
        Op::Reset => (lib.reset(c), 0),
    }
}

/// Runs `op` through the Rust API: (status, value bits of a get).
fn rust_call(i: &mut Instance<FirstOrder>, op: Op) -> (u32, u64) {
    let mut r = [0.0];
    let mut n = [0];
    let (status, bits) = match op {
        Op::Setup(stop) => (i.setup_experiment(None, 0.0, stop), 0),
        Op::Enter => (i.enter_initialization_mode(), 0),
        Op::Exit => (i.exit_initialization_mode(), 0),
        Op::Step(t, h) => (i.do_step(t, h), 0),
        Op::SetReal(v, x) => (i.set_real(&[v], &[x]), 0),
        Op::SetInteger(v, x) => (i.set_integer(&[v], &[x]), 0),
        Op::SetBoolean(v, x) => (i.set_boolean(&[v], &[x]), 0),
        Op::SetString(v, x) => (i.set_string(&[v], &[x]), 0),
        Op::GetReal(v) => {
            let s = i.get_real(&[v], &mut r);
            (s, r[0].to_bits())
        }
        Op::GetInteger(v) => {
            let s = i.get_integer(&[v], &mut n);
            (s, n[0] as u64)
        }
        Op::GetBoolean(v) => {
            let s = i.get_boolean(&[v], &mut n);
            (s, n[0] as u64)
        }
        Op::SetDebug(on) => (i.set_debug_logging(on, &[]), 0),
        Op::Terminate => (i.terminate(), 0),
        Op::Reset => (i.reset(), 0),
    };
    let code = match status {
        Ok(s) => s as u32,
        Err(e) => {
            assert!(e.message.starts_with(e.function.name()), "{e:?}");
            e.status as u32
        }
    };
    (code, bits)
}

/// The Rust API and the C ABI of the built example library (`libfirst_order.so`, the
/// shipped binary whose behaviour `behaviour.rs` and the conformance table check against
/// the standard) run one script of calls, legal and illegal: every call gives the same
/// status, the same value bits and the same log messages (status, category, text; the
/// script has no `#`, which only the C logger syntax escapes). Covers the illegal call
/// sequence, fixed and tunable parameters, outputs, bounds, the Boolean 0/1 check, unknown
/// value references and wrong types, the doStep time checks, fmi2Discard, debug logging and
/// fmi2Reset.
#[test]
fn rust_api_and_c_abi_give_the_same_statuses_values_and_messages() {
    use Op::*;
    let init = [Setup(Some(10.0)), Enter, Exit];
    let mut script: Vec<Op> = vec![
        Step(0.0, 0.1), // before initialization
        Reset,
        SetReal(vr::Y0, 0.5), // fixed parameter before initialization
        Setup(Some(10.0)),
        Enter,
        SetReal(vr::Y0, 1.5),
        SetInteger(vr::METHOD, 2),
        GetReal(vr::Y), // initial outputs follow the sets
        Exit,
        GetReal(vr::Y),
        SetReal(vr::Y0, 2.0), // fixed parameter after initialization
        GetReal(vr::Y),       // allowed in Error
        Reset,
    ];
    let failing: &[Op] = &[
        SetBoolean(vr::ACTIVE, 2),
        SetBoolean(vr::ACTIVE, -1),
        SetReal(999, 1.0),
        GetReal(999),
        SetReal(vr::SUBSTEPS, 1.0),
        GetInteger(vr::Y),
        SetReal(vr::Y, 1.0),
        SetInteger(vr::STEPS, 1),
        SetReal(vr::K, 5e3),
        SetReal(vr::U, f64::NAN),
        SetInteger(vr::SUBSTEPS, 0),
        SetInteger(vr::METHOD, 3),
        Step(0.5, 0.1),
        Step(0.0, 20.0),
        Step(0.0, 0.0),
        Step(f64::NAN, 0.1),
        Enter,
    ];
    for &op in failing {
        script.extend(init);
        script.extend([op, Reset]);
    }
    script.extend(init);
    script.extend([
        SetDebug(true),
        SetReal(vr::U, 1.0),
        Step(0.0, 0.1),
        GetReal(vr::Y),
        SetDebug(false),
        SetReal(vr::K, 3.0), // tunable, between steps
        SetBoolean(vr::ACTIVE, 1),
        SetInteger(vr::SUBSTEPS, 3),
        Step(0.1, 0.1),
        GetReal(vr::Y),
        GetReal(vr::E1),
        GetInteger(vr::STEPS),
        GetBoolean(vr::SETTLED),
        SetReal(vr::U, 2e3),
        Step(0.2, 0.1), // discarded
        GetReal(vr::Y),
        Step(0.2, 0.1), // not allowed in StepFailed
        Reset,
    ]);
    script.extend(init);
    script.extend([
        SetString(vr::LABEL, "hello"),
        Step(0.0, 0.1),
        Terminate,
        GetReal(vr::Y),
    ]);

    let lib = common::lib();
    let clog = Log::default();
    let c = lib.instantiate(&clog, false);
    assert!(!c.is_null());
    let (mut inst, rlog) = instance("inst");
    let mut failures = 0;
    for (k, &op) in script.iter().enumerate() {
        let from_c = c_call(&lib, c, op);
        let from_rust = rust_call(&mut inst, op);
        let c_msgs: Vec<(u32, String, String)> = clog
            .take()
            .into_iter()
            .map(|m| (m.status, m.category, m.message))
            .collect();
        let rust_msgs = std::mem::take(&mut *rlog.lock().unwrap());
        assert_eq!(from_rust, from_c, "call {k}: {op:?}: {c_msgs:?}");
        assert_eq!(rust_msgs, c_msgs, "call {k}: {op:?}");
        if from_c.0 == Status::Error as u32 {
            failures += 1;
            assert!(
                !c_msgs.is_empty(),
                "call {k}: {op:?} failed without a message"
            );
        }
    }
    assert_eq!(
        failures,
        1 + 1 + failing.len() + 1,
        "every failing call failed"
    );
    lib.free(c);

    // fmi2Instantiate's checks: the same message through both.
    for (name, guid) in [("", lib.guid.clone()), ("a", "{wrong}".to_string())] {
        let c = lib.instantiate_with(&clog, name, 1, &guid, None, false);
        assert!(c.is_null());
        let c_msgs: Vec<String> = clog
            .take()
            .into_iter()
            .filter(|m| m.status == 3)
            .map(|m| m.message)
            .collect();
        let (logger, rlog) = recording_logger(if name.is_empty() { "?" } else { name });
        let e = Instance::<FirstOrder>::instantiate(name, &guid, None, logger)
            .err()
            .expect("refused");
        assert_eq!(e.function, Function::Instantiate);
        assert_eq!(c_msgs, std::slice::from_ref(&e.message));
        assert_eq!(rlog.lock().unwrap()[0].2, e.message);
    }
}

/// Rust-only arguments the C ABI cannot express: arrays of different lengths are refused
/// (a C call has one `nvr`), strings go in and out as Rust strings.
#[test]
fn lengths_are_checked_and_strings_round_trip() {
    let (mut i, _) = in_state(State::StepComplete);
    let e = i.set_real(&[vr::U, vr::K], &[1.0]).unwrap_err();
    assert_eq!(e.message, "fmi2SetReal: 2 value references but 1 values");
    assert_eq!(i.state(), State::Error);
    let (mut i, _) = in_state(State::StepComplete);
    assert!(i.get_real(&[vr::Y], &mut [0.0; 2]).is_err());
    let (mut i, _) = in_state(State::StepComplete);
    assert_eq!(
        i.get_string(&[vr::LABEL]).unwrap()[0].to_str(),
        Ok("first-order")
    );
    i.set_string(&[vr::LABEL], &[String::from("a\0b")]).unwrap();
    assert_eq!(i.get_string(&[vr::LABEL]).unwrap()[0].to_str(), Ok("a\\0b"));
    assert_eq!(i.instance_name(), "inst");
    assert_eq!(i.guid(), guid_or_error::<FirstOrder>().unwrap());
}

/// A model that counts `parameters_changed` calls, for the contract of `Model`: the call
/// comes once before the first step after tunable parameters were set between steps, not
/// for sets before or during initialization, and not for inputs.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct Tuned {
    u: f64,
    k: f64,
    y: f64,
    changes: i32,
    k_seen: f64,
}

impl Model for Tuned {
    const MODEL_NAME: &'static str = "Tuned";
    const MODEL_IDENTIFIER: &'static str = "Tuned";
    const DESCRIPTION: &'static str = "y = k_seen u; k_seen follows k at parameters_changed";
    fn variables() -> Table<Self> {
        let mut t = Table::new();
        t.real(1, "u", |m: &mut Self, _| &mut m.u).input();
        t.real(2, "y", |m: &mut Self, _| &mut m.y).output();
        t.integer(3, "changes", |m: &mut Self, _| &mut m.changes)
            .output();
        t.real(4, "k", |m: &mut Self, _| &mut m.k).tunable();
        t
    }
    fn new() -> Self {
        Tuned {
            u: 0.0,
            k: 1.0,
            y: 0.0,
            changes: 0,
            k_seen: 0.0,
        }
    }
    fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> {
        self.k_seen = self.k;
        Ok(())
    }
    fn parameters_changed(&mut self) -> Result<(), ModelError> {
        if self.k == 13.0 {
            return Err(ModelError::new("k = 13 is unlucky"));
        }
        self.changes += 1;
        self.k_seen = self.k;
        Ok(())
    }
    fn do_step(&mut self, _: &fmi2_slave::Step) -> Result<(), StepError> {
        self.y = self.k_seen * self.u;
        Ok(())
    }
}

/// `Model::parameters_changed` (its documented contract in `model.rs`), through the Rust
/// API: after `k` is set between steps the next step sees it (and only then), one call per
/// batch of sets; its error fails that fmi2DoStep with the model's message.
#[test]
fn tunable_parameters_reach_the_model_before_the_next_step() {
    let guid = guid_or_error::<Tuned>().unwrap();
    let (logger, log) = recording_logger("t");
    let mut i = Instance::<Tuned>::instantiate("t", &guid, None, logger).unwrap();
    i.set_real(&[4], &[2.0]).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.set_real(&[4], &[3.0]).unwrap();
    i.exit_initialization_mode().unwrap();
    let mut y = [0.0];
    let mut n = [0];
    let mut step = |i: &mut Instance<Tuned>, t: f64| {
        assert_eq!(i.do_step(t, 1.0), Ok(Status::Ok));
        i.get_real(&[2], &mut y).unwrap();
        i.get_integer(&[3], &mut n).unwrap();
        (y[0], n[0])
    };
    i.set_real(&[1], &[1.0]).unwrap();
    assert_eq!(
        step(&mut i, 0.0),
        (3.0, 0),
        "sets before the first step are initial"
    );
    i.set_real(&[4], &[5.0]).unwrap();
    i.set_real(&[4], &[7.0]).unwrap();
    assert_eq!(step(&mut i, 1.0), (7.0, 1), "one call for the batch");
    i.set_real(&[1], &[2.0]).unwrap();
    assert_eq!(step(&mut i, 2.0), (14.0, 1), "an input is not a parameter");
    i.set_real(&[4], &[13.0]).unwrap();
    let e = i.do_step(3.0, 1.0).unwrap_err();
    assert_eq!(e.message, "fmi2DoStep: k = 13 is unlucky");
    assert_eq!(i.state(), State::Error);
    assert_eq!(log.lock().unwrap().last().unwrap().2, e.message);
}

/// A model with an output computed on demand: `root` = sqrt(u), evaluated by its lens
/// (which counts its evaluations), undefined (NaN) for u < 0.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct OnDemand {
    u: f64,
    y: f64,
    root: f64,
    evaluations: i32,
}

impl OnDemand {
    fn root(&mut self) -> &mut f64 {
        self.evaluations += 1;
        self.root = self.u.sqrt();
        &mut self.root
    }
}

impl Model for OnDemand {
    const MODEL_NAME: &'static str = "OnDemand";
    const MODEL_IDENTIFIER: &'static str = "OnDemand";
    const DESCRIPTION: &'static str = "y = u; root = sqrt(u) computed when read";
    fn variables() -> Table<Self> {
        let mut t = Table::new();
        t.real(1, "u", |m: &mut Self, _| &mut m.u).input();
        t.real(2, "y", |m: &mut Self, _| &mut m.y).output();
        t.real(3, "root", |m: &mut Self, _| m.root())
            .output()
            .on_demand();
        t.integer(4, "evaluations", |m: &mut Self, _| &mut m.evaluations)
            .output();
        t
    }
    fn new() -> Self {
        OnDemand {
            u: 0.0,
            y: 0.0,
            root: 0.0,
            evaluations: 0,
        }
    }
    fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &fmi2_slave::Step) -> Result<(), StepError> {
        self.y = self.u;
        Ok(())
    }
}

/// `Vars::on_demand`: the layer's check after initialization and after each step does not
/// evaluate the output (its lens runs only when the output is read), so a step whose
/// on-demand output is undefined succeeds; reading it then fails, naming the variable and
/// why, and returns nothing non-finite.
#[test]
fn an_on_demand_output_is_computed_when_read_and_checked_then() {
    let guid = guid_or_error::<OnDemand>().unwrap();
    let (logger, _log) = recording_logger("d");
    let mut i = Instance::<OnDemand>::instantiate("d", &guid, None, logger).unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let evaluations = |i: &mut Instance<OnDemand>| {
        let mut n = [0];
        i.get_integer(&[4], &mut n).unwrap();
        n[0]
    };
    i.set_real(&[1], &[4.0]).unwrap();
    assert_eq!(i.do_step(0.0, 1.0), Ok(Status::Ok));
    assert_eq!(
        evaluations(&mut i),
        0,
        "neither initialization nor the step read it"
    );
    let mut out = [0.0; 2];
    i.get_real(&[2, 3], &mut out).unwrap();
    assert_eq!(out, [4.0, 2.0]);
    assert_eq!(evaluations(&mut i), 1);
    i.set_real(&[1], &[-1.0]).unwrap();
    assert_eq!(
        i.do_step(1.0, 1.0),
        Ok(Status::Ok),
        "an unread undefined output"
    );
    let mut y = [0.0];
    i.get_real(&[2], &mut y).unwrap();
    assert_eq!(y, [-1.0]);
    let e = i.get_real(&[3], &mut y).unwrap_err();
    assert!(
        e.message.contains("`root` = NaN (value reference 3)")
            && e.message
                .contains("computed when read, undefined at the current state"),
        "{}",
        e.message
    );
}
