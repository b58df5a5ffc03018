//! Drives every exported function of the example FMU in every reachable state of the
//! Co-Simulation state machine (FMI 2.0.4 section 4.2.4) and checks: an allowed call
//! succeeds, a disallowed call returns fmi2Error with a log message. The expected table is
//! written here from the standard, independently of the crate's own table. Prints the
//! (function x state) table it checked.

mod common;

use std::ffi::c_void;

use common::{Lib, Log, vr};
use fmi2_slave::ffi::{fmi2Component, fmi2FMUstate};
use fmi2_slave::state::{Function, State};

const OK: u32 = 0;
const DISCARD: u32 = 2;
const ERROR: u32 = 3;

/// The reachable states (StepInProgress/StepCanceled need an asynchronous fmi2DoStep).
const STATES: [State; 7] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
    State::Fatal,
];

/// The standard's table (FMI 2.0.4, section 4.2.4) for the reachable states: I = Instantiated,
/// N = initializationMode, C = stepComplete, F = stepFailed, T = terminated, E = error.
fn expected_allowed(f: Function) -> &'static str {
    use Function::*;
    match f {
        // No instance argument: answer in every state (X = Fatal too).
        GetTypesPlatform | GetVersion => "INCFTEX",
        SetDebugLogging => "INCFTE",
        Reset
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
        // CancelStep: only in stepInProgress. Unsupported functions: never.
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
        _ => '?',
    }
}

/// A fresh instance in `state`, with an FMU state and its bytes captured right after
/// instantiation (for the FMU-state functions).
struct Cell {
    c: fmi2Component,
    snap: fmi2FMUstate,
    bytes: Vec<u8>,
}

fn prepare(lib: &Lib, log: &Log, state: State) -> Cell {
    let c = lib.instantiate(log, false);
    assert!(!c.is_null());
    let mut snap: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(lib.get_state(c, &mut snap), OK);
    let mut size = 0;
    assert_eq!(lib.state_size(c, snap, &mut size), OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(lib.serialize(c, snap, &mut bytes), OK);
    if state == State::Fatal {
        assert_eq!(lib.set_string(c, &[vr::LABEL], &["panic!"]), OK);
    }
    if state != State::Instantiated {
        assert_eq!(lib.setup(c, 0.0, Some(10.0)), OK);
        assert_eq!(lib.enter_init(c), OK);
    }
    if !matches!(state, State::Instantiated | State::InitializationMode) {
        assert_eq!(lib.exit_init(c), OK);
    }
    match state {
        State::StepFailed => {
            assert_eq!(lib.set_real(c, &[vr::U], &[2e3]), OK);
            assert_eq!(lib.do_step(c, 0.0, 0.1), DISCARD);
        }
        State::Terminated => assert_eq!(lib.terminate(c), OK),
        State::Error => assert_eq!(lib.do_step(c, 5.0, 0.1), ERROR),
        State::Fatal => assert_eq!(lib.do_step(c, 0.0, 0.1), 4),
        _ => {}
    }
    log.take();
    Cell { c, snap, bytes }
}

/// Calls `f` with valid arguments; returns the status.
fn invoke(lib: &Lib, f: Function, cell: &mut Cell) -> u32 {
    use Function::*;
    let c = cell.c;
    let mut r = [0.0f64; 2];
    let mut i = [0i32; 2];
    let mut s = [std::ptr::null(); 1];
    let p = &mut r as *mut _ as *mut c_void;
    match f {
        GetTypesPlatform | GetVersion => {
            let g: libloading::Symbol<unsafe extern "C" fn() -> *const std::ffi::c_char> =
                unsafe { lib.lib.get(f.name().as_bytes()) }.unwrap();
            let v = unsafe { std::ffi::CStr::from_ptr(g()) }
                .to_str()
                .unwrap()
                .to_string();
            assert_eq!(v, if f == GetVersion { "2.0" } else { "default" });
            OK
        }
        SetDebugLogging => lib.set_debug_logging(c, true, &["logStatusError", "logCalls"]),
        SetupExperiment => lib.setup(c, 0.0, None),
        EnterInitializationMode => lib.enter_init(c),
        ExitInitializationMode => lib.exit_init(c),
        Terminate => lib.terminate(c),
        Reset => lib.reset(c),
        GetReal => lib.get_real(c, &[vr::Y, vr::E1], &mut r),
        GetInteger => lib.get_integer(c, &[vr::STEPS, vr::METHOD], &mut i),
        GetBoolean => lib.get_boolean(c, &[vr::SETTLED], &mut i[..1]),
        GetString => lib.get_string(c, &[vr::LABEL], &mut s),
        SetReal => lib.set_real(c, &[vr::U], &[0.5]),
        SetInteger => lib.set_integer(c, &[vr::SUBSTEPS], &[2]),
        SetBoolean => lib.set_boolean(c, &[vr::ACTIVE], &[1]),
        SetString => lib.set_string(c, &[vr::LABEL], &["x"]),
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
        DoStep => lib.do_step(c, 0.0, 0.1),
        GetStatus => lib.status(f.name(), c, 0, i.as_mut_ptr() as *mut c_void),
        GetRealStatus => lib.status(f.name(), c, 2, p),
        GetIntegerStatus => lib.status(f.name(), c, 0, i.as_mut_ptr() as *mut c_void),
        GetBooleanStatus => lib.status(f.name(), c, 3, i.as_mut_ptr() as *mut c_void),
        GetStringStatus => lib.status(f.name(), c, 1, s.as_mut_ptr() as *mut c_void),
        // Every other function takes the instance and arguments it never reads.
        _ => {
            let g: libloading::Symbol<
                unsafe extern "C" fn(fmi2Component, usize, usize, usize, usize, usize) -> u32,
            > = unsafe { lib.lib.get(f.name().as_bytes()) }.unwrap();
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

#[test]
fn every_function_in_every_state() {
    let lib = Lib::load();
    for f in Function::ALL {
        assert!(lib.has(f.name()), "{} is not exported", f.name());
    }
    let mut table = format!("{:<34}", "function \\ state");
    for s in STATES {
        table.push_str(&format!(" {:>9}", &s.name()[..s.name().len().min(9)]));
    }
    table.push('\n');
    let mut checked = 0;
    let mut failures = Vec::new();
    for &f in Function::ALL {
        if matches!(f, Function::Instantiate | Function::FreeInstance) {
            continue; // no instance argument / no status: tested in `behaviour.rs`
        }
        table.push_str(&format!("{:<34}", f.name()));
        for s in STATES {
            let log = Log::default();
            let mut cell = prepare(&lib, &log, s);
            let allowed = expected_allowed(f).contains(letter(s)) && f.supported();
            let got = invoke(&lib, f, &mut cell);
            let messages = log.take();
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
            checked += 1;
            if !cell.snap.is_null() && s != State::Fatal && f != Function::FreeFMUstate {
                lib.free_state(cell.c, &mut cell.snap);
            }
            lib.free(cell.c);
        }
        table.push('\n');
    }
    println!("{table}");
    println!("checked {checked} (function x state) cells");
    println!("the crate's table:\n{}", fmi2_slave::state::table());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The crate's own table agrees with the standard's, for the reachable states.
#[test]
fn crate_table_matches_standard() {
    for &f in Function::ALL {
        if f == Function::Instantiate || f == Function::FreeInstance {
            continue;
        }
        if matches!(f, Function::GetTypesPlatform | Function::GetVersion) {
            continue;
        }
        for s in STATES {
            let standard = expected_allowed(f).contains(letter(s));
            assert_eq!(
                f.supported() && f.allowed().contains(s),
                standard && f.supported(),
                "{} in {}",
                f.name(),
                s.name()
            );
        }
    }
}
