//! Every exported function in every reachable state of the Co-Simulation state machine
//! (FMI 2.0.4 section 4.2.4): an allowed call succeeds, a disallowed call returns fmi2Error
//! with a log message naming the function. The expected table is written here from the
//! standard, independently of [`crate::state`].

use std::ffi::c_void;

use super::{DISCARD, ERROR, FATAL, Fmu, Instance, OK, Scalar, start_value};
use crate::ffi::{fmi2Component, fmi2FMUstate};
use crate::model::Model;
use crate::state::{Function, State};
use crate::variables::{Causality, Type, Variability, Variable};

/// A hook of [`Hooks`]: sets variables of an instance.
pub type Hook<'a, M> = &'a dyn Fn(&Instance<'_, M>);

/// How to reach the states that only the model can bring about. A state without a hook is
/// not reachable for this model and is left out of the table.
pub struct Hooks<'a, M: Model> {
    /// Called on an initialized instance (StepComplete at the start time): sets what makes
    /// the next `fmi2DoStep` return fmi2Discard (enters StepFailed).
    pub step_failed: Option<Hook<'a, M>>,
    /// Called right after instantiation: sets what makes the first `fmi2DoStep` panic, so it
    /// returns fmi2Fatal (enters Fatal).
    pub fatal: Option<Hook<'a, M>>,
}

impl<M: Model> Default for Hooks<'_, M> {
    /// Neither StepFailed nor Fatal is reachable.
    fn default() -> Self {
        Hooks {
            step_failed: None,
            fatal: None,
        }
    }
}

/// The standard's table (FMI 2.0.4, section 4.2.4): the letters of the states in which `f`
/// is allowed. I = instantiated, N = initializationMode, C = stepComplete, F = stepFailed,
/// T = terminated, E = error, X = fatal. (StepInProgress and StepCanceled need an
/// asynchronous fmi2DoStep and are not reachable.)
fn allowed_letters(f: Function) -> &'static str {
    use Function::*;
    match f {
        // No instance argument: answer in every state.
        GetTypesPlatform | GetVersion => "INCFTEX",
        SetDebugLogging => "INCFTE",
        Reset
        | FreeInstance
        | GetFMUstate
        | SetFMUstate
        | FreeFMUstate
        | SerializedFMUstateSize
        | SerializeFMUstate
        | DeSerializeFMUstate => "INCFTE",
        SetupExperiment | EnterInitializationMode => "I",
        ExitInitializationMode => "N",
        Terminate => "CF",
        GetReal | GetInteger | GetBoolean | GetString => "NCFTE",
        SetReal | SetInteger | SetBoolean | SetString => "INC",
        DoStep => "C",
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => "CFT",
        // CancelStep: only in stepInProgress. Model Exchange functions: never in CS.
        _ => "",
    }
}

fn letter(s: State) -> char {
    match s {
        State::Instantiated => 'I',
        State::InitializationMode => 'N',
        State::StepComplete => 'C',
        State::StepFailed => 'F',
        State::Terminated => 'T',
        State::Error => 'E',
        State::Fatal => 'X',
        State::StepInProgress | State::StepCanceled => '?',
    }
}

/// Whether the standard allows `f` in `s` (for the reachable states; the functions this
/// layer does not support are allowed nowhere, see [`Function::supported`]).
pub fn standard_allows(f: Function, s: State) -> bool {
    allowed_letters(f).contains(letter(s))
}

/// What [`check_state_table`] checked.
#[derive(Clone, Debug)]
pub struct StateTableReport {
    /// The states of the columns.
    pub states: Vec<State>,
    /// Functions (rows) x states (columns) checked.
    pub cells: usize,
    /// The printed table.
    pub table: String,
}

/// A fresh instance in `state`, with an FMU state and its bytes captured right after
/// instantiation (for the FMU-state functions).
struct Cell<'f, M: Model> {
    inst: Instance<'f, M>,
    snap: fmi2FMUstate,
    bytes: Vec<u8>,
}

/// The arguments of the get/set calls, picked from the variable table.
struct Args {
    /// Up to two variables per type to get (outputs first).
    get: [Vec<u32>; 4],
    /// Per state (index = `State as usize`) and type: a variable settable in that state
    /// (inputs first, then tunable, then other parameters) with its start value.
    set: Vec<[Option<(u32, Scalar)>; 4]>,
    /// What was picked, for the table's footer.
    legend: Vec<String>,
}

const TYPES: [(Type, &str); 4] = [
    (Type::Real, "Real"),
    (Type::Integer, "Integer"),
    (Type::Boolean, "Boolean"),
    (Type::String, "String"),
];

fn same_type(v: Type, slot: Type) -> bool {
    v == slot || (slot == Type::Integer && v == Type::Enumeration)
}

fn rank<M>(v: &Variable<M>) -> u8 {
    match (v.causality, v.variability) {
        (Causality::Output, _) | (Causality::Input, _) => 0,
        (Causality::Parameter, Variability::Tunable) => 1,
        _ => 2,
    }
}

fn pick_args<M: Model>(fmu: &Fmu<M>, states: &[State]) -> Args {
    let mut vars: Vec<&Variable<M>> = fmu.table.vars.iter().collect();
    vars.sort_by_key(|v| (v.causality != Causality::Output, v.value_reference));
    let mut legend = Vec::new();
    let get = TYPES.map(|(ty, tname)| {
        let vrs: Vec<&Variable<M>> = vars
            .iter()
            .copied()
            .filter(|v| same_type(v.ty(), ty))
            .take(2)
            .collect();
        legend.push(format!(
            "fmi2Get{tname}: {}",
            if vrs.is_empty() {
                "(no variable of this type: nvr = 0)".to_string()
            } else {
                vrs.iter()
                    .map(|v| format!("`{}`", v.name))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        ));
        vrs.iter().map(|v| v.value_reference).collect()
    });
    let mut settable: Vec<&Variable<M>> = fmu.table.vars.iter().collect();
    settable.sort_by_key(|v| (rank(v), v.value_reference));
    let mut set = vec![[None, None, None, None]; State::ALL.len()];
    for (k, (ty, tname)) in TYPES.iter().enumerate() {
        let mut line = format!("fmi2Set{tname}:");
        for &s in states {
            // In a state where nothing is settable, any variable of the type (the state
            // check must refuse the call first).
            let pick = settable
                .iter()
                .find(|v| same_type(v.ty(), *ty) && v.settable_in(s).is_ok())
                .or_else(|| {
                    (!standard_allows(Function::SetReal, s))
                        .then(|| settable.iter().find(|v| same_type(v.ty(), *ty)))
                        .flatten()
                });
            if let Some(v) = pick {
                set[s as usize][k] = Some((v.value_reference, start_value(v)));
            }
            if standard_allows(Function::SetReal, s) {
                line.push_str(&format!(
                    " {}: {}",
                    s.abbrev(),
                    pick.map_or("nvr = 0".to_string(), |v| format!("`{}`", v.name))
                ));
            }
        }
        legend.push(line);
    }
    Args { get, set, legend }
}

/// The states this model can reach: the five every FMU reaches, plus StepFailed and Fatal
/// when `hooks` says how.
fn reachable<M: Model>(hooks: &Hooks<M>) -> Vec<State> {
    let mut states = vec![
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
    ];
    if hooks.step_failed.is_some() {
        states.push(State::StepFailed);
    }
    states.extend([State::Terminated, State::Error]);
    if hooks.fatal.is_some() {
        states.push(State::Fatal);
    }
    states
}

fn prepare<'f, M: Model>(fmu: &'f Fmu<M>, hooks: &Hooks<M>, state: State, h: f64) -> Cell<'f, M> {
    let inst = fmu.instance("state-table");
    let (lib, c) = (&fmu.lib, inst.c);
    let mut snap: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(lib.get_state(c, &mut snap), OK);
    let mut size = 0;
    assert_eq!(lib.state_size(c, snap, &mut size), OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(lib.serialize(c, snap, &mut bytes), OK);
    if state == State::Fatal {
        (hooks.fatal.expect("reachable"))(&inst);
    }
    if state != State::Instantiated {
        assert_eq!(lib.setup(c, 0.0, Some(10.0)), OK, "{:?}", inst.messages());
        assert_eq!(lib.enter_init(c), OK, "{:?}", inst.messages());
    }
    if !matches!(state, State::Instantiated | State::InitializationMode) {
        assert_eq!(lib.exit_init(c), OK, "{:?}", inst.messages());
    }
    match state {
        State::StepFailed => {
            (hooks.step_failed.expect("reachable"))(&inst);
            assert_eq!(lib.do_step(c, 0.0, h), DISCARD, "{:?}", inst.messages());
        }
        State::Terminated => assert_eq!(lib.terminate(c), OK),
        // The wrong communication point: an fmi2Error every model reaches.
        State::Error => assert_eq!(lib.do_step(c, 5.0, h), ERROR),
        State::Fatal => assert_eq!(lib.do_step(c, 0.0, h), FATAL),
        _ => {}
    }
    inst.messages();
    Cell { inst, snap, bytes }
}

/// Calls `f` with valid arguments; returns the status.
fn invoke<M: Model>(
    fmu: &Fmu<M>,
    args: &Args,
    f: Function,
    cell: &mut Cell<M>,
    state: State,
    h: f64,
) -> u32 {
    use Function::*;
    let lib = &fmu.lib;
    let c = cell.inst.c;
    let mut r = [0.0f64; 2];
    let mut i = [0i32; 2];
    let mut s = [std::ptr::null(); 2];
    let p = &mut r as *mut _ as *mut c_void;
    let set = &args.set[state as usize];
    match f {
        GetTypesPlatform | GetVersion => {
            // SAFETY: both return a static C string.
            let g: libloading::Symbol<unsafe extern "C" fn() -> *const std::ffi::c_char> =
                unsafe { lib.lib.get(f.name().as_bytes()) }
                    .unwrap_or_else(|e| panic!("{}: {e}", f.name()));
            let v = unsafe { std::ffi::CStr::from_ptr(g()) }
                .to_string_lossy()
                .into_owned();
            assert_eq!(v, if f == GetVersion { "2.0" } else { "default" });
            OK
        }
        SetDebugLogging => lib.set_debug_logging(c, true, &["logStatusError", "logCalls"]),
        SetupExperiment => lib.setup(c, 0.0, None),
        EnterInitializationMode => lib.enter_init(c),
        ExitInitializationMode => lib.exit_init(c),
        Terminate => lib.terminate(c),
        Reset => lib.reset(c),
        GetReal => lib.get_real(c, &args.get[0], &mut r),
        GetInteger => lib.get_integer(c, &args.get[1], &mut i),
        GetBoolean => lib.get_boolean(c, &args.get[2], &mut i),
        GetString => lib.get_string(c, &args.get[3], &mut s),
        SetReal => match &set[0] {
            Some((vr, Scalar::Real(x))) => lib.set_real(c, &[*vr], &[*x]),
            _ => lib.set_real(c, &[], &[]),
        },
        SetInteger => match &set[1] {
            Some((vr, Scalar::Integer(x))) => lib.set_integer(c, &[*vr], &[*x]),
            _ => lib.set_integer(c, &[], &[]),
        },
        SetBoolean => match &set[2] {
            Some((vr, Scalar::Boolean(x))) => lib.set_boolean(c, &[*vr], &[i32::from(*x)]),
            _ => lib.set_boolean(c, &[], &[]),
        },
        SetString => match &set[3] {
            Some((vr, Scalar::String(x))) => lib.set_string(c, &[*vr], &[x]),
            _ => lib.set_string(c, &[], &[]),
        },
        GetFMUstate => {
            let mut s2: fmi2FMUstate = std::ptr::null_mut();
            let st = lib.get_state(c, &mut s2);
            if st == OK {
                assert_eq!(lib.free_state(c, &mut s2), OK);
            }
            st
        }
        SetFMUstate => lib.set_state(c, cell.snap),
        FreeFMUstate => lib.free_state(c, &mut cell.snap),
        SerializedFMUstateSize => {
            let mut n = 0;
            lib.state_size(c, cell.snap, &mut n)
        }
        SerializeFMUstate => {
            let mut buf = vec![0u8; cell.bytes.len()];
            let st = lib.serialize(c, cell.snap, &mut buf);
            if st == OK {
                assert_eq!(buf, cell.bytes);
            }
            st
        }
        DeSerializeFMUstate => {
            let mut s2: fmi2FMUstate = std::ptr::null_mut();
            let bytes = cell.bytes.clone();
            let st = lib.deserialize(c, &bytes, &mut s2);
            if st == OK {
                assert_eq!(lib.free_state(c, &mut s2), OK);
            }
            st
        }
        DoStep => lib.do_step(c, 0.0, h),
        GetStatus => lib.status(f.name(), c, 0, i.as_mut_ptr() as *mut c_void),
        GetRealStatus => lib.status(f.name(), c, 2, p),
        GetIntegerStatus => lib.status(f.name(), c, 0, i.as_mut_ptr() as *mut c_void),
        GetBooleanStatus => lib.status(f.name(), c, 3, i.as_mut_ptr() as *mut c_void),
        GetStringStatus => lib.status(f.name(), c, 1, s.as_mut_ptr() as *mut c_void),
        // Every other function takes the instance and arguments it never reads.
        _ => {
            // SAFETY: the unsupported functions return before reading their arguments.
            let g: libloading::Symbol<
                unsafe extern "C" fn(fmi2Component, usize, usize, usize, usize, usize) -> u32,
            > = unsafe { lib.lib.get(f.name().as_bytes()) }
                .unwrap_or_else(|e| panic!("{}: {e}", f.name()));
            unsafe { g(c, 0, 0, 0, 0, 0) }
        }
    }
}

/// The status an allowed call must return.
fn success(f: Function) -> u32 {
    match f {
        // No status kind these two answer: fmi2Discard with a message (section 4.2.3).
        Function::GetIntegerStatus | Function::GetStringStatus => DISCARD,
        _ => OK,
    }
}

/// Checks every exported function (but fmi2Instantiate and fmi2FreeInstance, which have no
/// instance to put in a state) in every state `M` can reach, on a fresh instance per cell:
/// an allowed call returns fmi2OK (fmi2Discard for the two status kinds no function
/// answers), a disallowed one fmi2Error with a logged message naming the function. Every
/// exported symbol must exist. Prints the table and what the get/set calls used; panics
/// listing every failed cell.
pub fn check_state_table<M: Model>(fmu: &Fmu<M>, hooks: &Hooks<M>) -> StateTableReport {
    for f in Function::ALL {
        assert!(fmu.lib.has(f.name()), "{} is not exported", f.name());
    }
    let h = M::DEFAULT_EXPERIMENT.step_size.unwrap_or(0.1);
    let states = reachable(hooks);
    let args = pick_args(fmu, &states);
    let mut table = format!(
        "{} (step {h} s): function \\ state\n{:<34}",
        M::MODEL_IDENTIFIER,
        ""
    );
    for s in &states {
        table.push_str(&format!(" {:>9}", &s.name()[..s.name().len().min(9)]));
    }
    table.push('\n');
    let mut cells = 0;
    let mut failures = Vec::new();
    for &f in Function::ALL {
        if matches!(f, Function::Instantiate | Function::FreeInstance) {
            continue;
        }
        table.push_str(&format!("{:<34}", f.name()));
        for &s in &states {
            let mut cell = prepare(fmu, hooks, s, h);
            let allowed = standard_allows(f, s) && f.supported();
            let got = invoke(fmu, &args, f, &mut cell, s, h);
            let messages = cell.inst.messages();
            let want = if allowed { success(f) } else { ERROR };
            let logged = messages
                .iter()
                .any(|m| m.status == ERROR && m.message.contains(f.name()));
            let cell_ok = got == want && (allowed || logged);
            if !cell_ok {
                failures.push(format!(
                    "{} in {}: got status {got}, want {want}; log {messages:?}",
                    f.name(),
                    s.name()
                ));
            }
            table.push_str(&format!(
                " {:>9}",
                match (allowed, cell_ok) {
                    (true, true) => "ok",
                    (false, true) => "Error+log",
                    (_, false) => "FAIL",
                }
            ));
            cells += 1;
            if !cell.snap.is_null() && s != State::Fatal && f != Function::FreeFMUstate {
                fmu.lib.free_state(cell.inst.c, &mut cell.snap);
            }
        }
        table.push('\n');
    }
    let rows = cells / states.len();
    table.push_str(&format!(
        "checked {cells} cells: {rows} functions x {} reachable states\n",
        states.len()
    ));
    for line in &args.legend {
        table.push_str(&format!("  {line}\n"));
    }
    println!("{table}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    StateTableReport {
        states,
        cells,
        table,
    }
}
