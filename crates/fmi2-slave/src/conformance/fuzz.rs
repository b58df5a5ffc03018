//! Hostile-user checks of a built FMU through its C ABI: the `fmi2DoStep` time check,
//! corrupted and forged serialized FMU states, and random call sequences with random (also
//! bad) arguments against the standard's state table. Every check is seeded, so a failure
//! repeats; each prints what it did.

use std::ffi::c_void;

use super::{DISCARD, ERROR, FATAL, Fmu, Instance, Logged, OK, Scalar, Scenario};
use crate::clock::Clock;
use crate::ffi::fmi2FMUstate;
use crate::fmu_state::{self, HEADER_LEN, Snapshot};
use crate::instance::time_tolerance;
use crate::model::Model;
use crate::state::{Function, State};
use crate::variables::{Causality, Type, Value, Variable};

/// SplitMix64: a small deterministic generator for the seeded checks.
#[derive(Clone, Debug)]
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64 <= p
    }
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    pub fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next_u64() as u8).collect()
    }
}

/// The number of sequences of a fuzz test: the environment variable `var` if set (e.g.
/// `FMI_FUZZ_SEQUENCES=100000`), else `default`.
pub fn sequences_from_env(var: &str, default: usize) -> usize {
    std::env::var(var)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn has_error(msgs: &[Logged], status: u32, needle: &str) -> bool {
    msgs.iter()
        .any(|m| m.status == status && m.message.contains(needle))
}

/// Instance 0 of `scenario`, set up at `start`, initialized, with its parameters.
fn start_at<'f, M: Model>(fmu: &'f Fmu<M>, scenario: &Scenario, start: f64) -> Instance<'f, M> {
    let inst = fmu.instance("time");
    inst.enter_initialization(start, None);
    inst.set_all(&(scenario.parameters)(0));
    assert_eq!(inst.exit_initialization(), OK, "{:?}", inst.messages());
    inst.set_reals(&(scenario.inputs)(0, 0));
    inst
}

/// The `fmi2DoStep` time check (issue 13, item 4) against FMI 2.0.4 section 4.2.2
/// (`currentCommunicationPoint` is the FMU's time): at FMU time 1.0, a step from a
/// communication point that is not the FMU's time is refused with fmi2Error and a message
/// for any step size (0.5 with h = 1e9, one step back, one step skipped, NaN), while the
/// rounding differences of masters (1.0 +- 1e-13: `start + k h` against an accumulated
/// `t += h`) are accepted. Returns the number of calls checked.
pub fn check_time_points<M: Model>(fmu: &Fmu<M>, scenario: &Scenario) -> usize {
    let h = scenario.step;
    let rejected = [
        (0.5, 1e9),
        (0.5, h),
        (1.0 - h, h),
        (1.0 + h, h),
        (f64::NAN, h),
        (0.0, 1.0),
    ];
    for (t, step) in rejected {
        let inst = start_at(fmu, scenario, 1.0);
        let status = inst.step(t, step);
        inst.expect(
            status,
            ERROR,
            &[
                "fmi2DoStep",
                "currentCommunicationPoint",
                "differs from the FMU's time 1",
            ],
        );
    }
    let accepted = [1.0 + 1e-13, 1.0 - 1e-13, 1.0 + 5e-10, 1.0];
    for t in accepted {
        let inst = start_at(fmu, scenario, 1.0);
        let status = inst.step(t, h);
        assert_eq!(
            status,
            OK,
            "{}: fmi2DoStep({t}, {h}) at time 1.0: {:?}",
            M::MODEL_IDENTIFIER,
            inst.messages()
        );
        let status = inst.step(t + h, h);
        assert_eq!(
            status,
            OK,
            "{}: the next step from {}: {:?}",
            M::MODEL_IDENTIFIER,
            t + h,
            inst.messages()
        );
    }
    println!(
        "{}: fmi2DoStep at time 1.0: {} communication points refused, {} accepted",
        M::MODEL_IDENTIFIER,
        rejected.len(),
        accepted.len()
    );
    rejected.len() + accepted.len()
}

/// The serialized FMU state of instance 0 of `scenario` after `scenario.steps` steps, and
/// the instance (to continue from).
fn real_state<'f, M: Model>(fmu: &'f Fmu<M>, scenario: &Scenario) -> (Instance<'f, M>, Vec<u8>) {
    let inst = fmu.instance("corrupt-source");
    inst.initialize(&(scenario.parameters)(0));
    for n in 0..scenario.steps {
        inst.set_reals(&(scenario.inputs)(0, n));
        let t = n as f64 * scenario.step;
        assert_eq!(inst.step(t, scenario.step), OK, "{:?}", inst.messages());
    }
    let lib = &fmu.lib;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(lib.get_state(inst.c, &mut s), OK);
    let mut size = 0;
    assert_eq!(lib.state_size(inst.c, s, &mut size), OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(lib.serialize(inst.c, s, &mut bytes), OK);
    assert_eq!(lib.free_state(inst.c, &mut s), OK);
    (inst, bytes)
}

/// What [`check_corrupted_states`] tried.
#[derive(Clone, Debug, Default)]
pub struct CorruptionReport {
    pub state_bytes: usize,
    pub bit_flips: usize,
    pub truncations: usize,
    pub extensions: usize,
    pub random: usize,
    pub multi_byte: usize,
    /// Corrupted blobs accepted (must stay 0).
    pub accepted: usize,
}

/// Corrupted serialized FMU states (issue 13, item 3) against FMI 2.0.4 section 2.1.8 (a
/// state must be restorable or refused, never misread): a real state (instance 0 of
/// `scenario` after its steps) with every single-bit flip of the header and the layer's
/// fields, every single-bit flip of the model's bytes when they are at most 64 KiB (else
/// 4096 sampled from `seed`), every truncation, extensions by 1..=64 bytes, 500 random
/// blobs (half with a valid tag and version) and 500 blobs with 2..8 random bytes changed.
/// Each must be refused by `fmi2DeSerializeFMUstate` with fmi2Error, a logged message and
/// no state handle (a byte-identical copy is the only acceptable one); the instance is in
/// Error, as the standard says, and after `fmi2Reset` restores the real state and repeats
/// the source's next step bit for bit. Prints the counts.
pub fn check_corrupted_states<M: Model>(
    fmu: &Fmu<M>,
    scenario: &Scenario,
    seed: u64,
) -> CorruptionReport {
    let (source, good) = real_state(fmu, scenario);
    let lib = &fmu.lib;
    let target = fmu.instance("corrupt-target");
    let mut rng = Rng(seed);
    let mut report = CorruptionReport {
        state_bytes: good.len(),
        ..Default::default()
    };
    let attempt = |bad: &[u8], what: &str, report: &mut CorruptionReport| {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let status = lib.deserialize(target.c, bad, &mut s);
        let msgs = target.messages();
        if status == OK {
            assert_eq!(
                bad,
                &good[..],
                "{}: corrupted state accepted ({what})",
                M::MODEL_IDENTIFIER
            );
            report.accepted += usize::from(bad != good);
            assert_eq!(lib.free_state(target.c, &mut s), OK);
        } else {
            assert_eq!(status, ERROR, "{what}: {msgs:?}");
            assert!(
                has_error(&msgs, ERROR, "fmi2DeSerializeFMUstate: "),
                "{}: {what}: no error message: {msgs:?}",
                M::MODEL_IDENTIFIER
            );
            assert!(s.is_null(), "{what}: a refused state returned a handle");
        }
    };
    // The layer's own fields: header, GUID, machine state, times; then the model.
    let guid_len = fmu.lib.guid.len();
    let layer = (HEADER_LEN + 4 + guid_len + 3 + 8 + 24 + 8 + 9 + 9 + 8).min(good.len());
    let model_bits = (good.len() - layer) * 8;
    let mut flips: Vec<usize> = (0..layer * 8).collect();
    if model_bits <= 64 * 1024 * 8 {
        flips.extend(layer * 8..good.len() * 8);
    } else {
        flips.extend((0..4096).map(|_| layer * 8 + rng.below(model_bits)));
    }
    for bit in flips {
        let mut bad = good.clone();
        bad[bit / 8] ^= 1 << (bit % 8);
        attempt(&bad, &format!("bit {bit} flipped"), &mut report);
        report.bit_flips += 1;
    }
    for n in 0..good.len() {
        attempt(&good[..n], &format!("truncated to {n} bytes"), &mut report);
        report.truncations += 1;
    }
    for n in 1..=64 {
        let mut bad = good.clone();
        bad.extend(rng.bytes(n));
        attempt(&bad, &format!("extended by {n} bytes"), &mut report);
        report.extensions += 1;
    }
    for k in 0..500 {
        let n = rng.below(2 * good.len() + 1);
        let mut bad = rng.bytes(n);
        if k % 2 == 0 && n >= 12 {
            bad[..12].copy_from_slice(&good[..12]);
        }
        attempt(&bad, &format!("random blob {k} of {n} bytes"), &mut report);
        report.random += 1;
    }
    for k in 0..500 {
        let mut bad = good.clone();
        for _ in 0..2 + rng.below(7) {
            let i = rng.below(bad.len());
            bad[i] = bad[i].wrapping_add(1 + rng.below(255) as u8);
        }
        attempt(&bad, &format!("multi-byte corruption {k}"), &mut report);
        report.multi_byte += 1;
    }
    // The instance is in Error (as after any fmi2Error); fmi2Reset leaves it, and the real
    // state restores and continues exactly like the source.
    let status = lib.do_step(target.c, 0.0, scenario.step);
    target.expect(status, ERROR, &["not allowed in state Error"]);
    assert_eq!(lib.reset(target.c), OK, "{:?}", target.messages());
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        lib.deserialize(target.c, &good, &mut s),
        OK,
        "{:?}",
        target.messages()
    );
    assert_eq!(lib.set_state(target.c, s), OK, "{:?}", target.messages());
    assert_eq!(lib.free_state(target.c, &mut s), OK);
    let n = scenario.steps;
    let t = n as f64 * scenario.step;
    for inst in [&source, &target] {
        inst.set_reals(&(scenario.inputs)(0, n));
        assert_eq!(inst.step(t, scenario.step), OK, "{:?}", inst.messages());
    }
    assert!(
        source.sample() == target.sample(),
        "{}: the restored state does not continue like the source",
        M::MODEL_IDENTIFIER
    );
    assert_eq!(report.accepted, 0);
    println!(
        "{}: corrupted FMU states ({} bytes, seed {seed}): {} single-bit flips, {} truncations, {} extensions, \
         {} random blobs, {} multi-byte corruptions: all {} refused with fmi2Error and a message",
        M::MODEL_IDENTIFIER,
        report.state_bytes,
        report.bit_flips,
        report.truncations,
        report.extensions,
        report.random,
        report.multi_byte,
        report.bit_flips
            + report.truncations
            + report.extensions
            + report.random
            + report.multi_byte
    );
    report
}

/// Forged serialized FMU states with a valid checksum (issue 13, item 3: content, not only
/// structure), against FMI 2.0.4 section 4.2.4 (the states in which `fmi2GetFMUstate` can
/// save a state) and the layer's invariants: the real state of instance 0 of `scenario`,
/// decoded, changed and re-encoded with the layer's own encoder, must be refused with a
/// message saying why: machine state StepInProgress, StepCanceled or Fatal; non-finite or
/// disordered times; a clock that is not `time = anchor + k h` (non-finite anchor or h, k
/// beyond its bound, a stored time off the clock, an anchor before the start time); a last
/// step status fmi2DoStep never leaves; another format version or
/// GUID; NaN in each Real variable of the model in turn (the message names it; not in an
/// output computed on demand, which the state does not hold). The
/// unchanged re-encoding is the original bytes and is accepted. Returns the number of
/// forged states.
pub fn check_forged_states<M: Model>(fmu: &Fmu<M>, scenario: &Scenario) -> usize {
    let (_source, good) = real_state(fmu, scenario);
    let lib = &fmu.lib;
    let guid = fmu.lib.guid.clone();
    let decode = || {
        Snapshot::<M>::parse(fmu_state::payload(&good).expect("a valid state"), &guid)
            .expect("parses")
    };
    assert_eq!(
        decode().encode(&guid).unwrap(),
        good,
        "encoding is deterministic"
    );
    let target = fmu.instance("forged");
    let refuse = |bytes: &[u8], needles: &[&str]| {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let status = lib.deserialize(target.c, bytes, &mut s);
        let mut all = vec!["fmi2DeSerializeFMUstate"];
        all.extend_from_slice(needles);
        target.expect(status, ERROR, &all);
        assert!(s.is_null());
    };
    let mut forged = 0;
    let mut with = |f: &dyn Fn(&mut Snapshot<M>), needles: &[&str]| {
        let mut snap = decode();
        f(&mut snap);
        refuse(&snap.encode(&guid).unwrap(), needles);
        forged += 1;
    };
    for s in [State::StepInProgress, State::StepCanceled, State::Fatal] {
        with(&|snap| snap.state = s, &["machine state", s.name()]);
    }
    with(
        &|snap| snap.time = f64::INFINITY,
        &["time = inf is not finite"],
    );
    with(&|snap| snap.time = f64::NAN, &["time = NaN is not finite"]);
    with(
        &|snap| snap.start_time = f64::NEG_INFINITY,
        &["start time = -inf"],
    );
    with(
        &|snap| snap.stop_time = Some(f64::NAN),
        &["stop time = NaN"],
    );
    with(
        &|snap| snap.tolerance = Some(f64::INFINITY),
        &["tolerance = inf"],
    );
    with(
        &|snap| snap.time = snap.start_time - 1.0,
        &["before the start time"],
    );
    with(
        &|snap| snap.stop_time = Some(snap.time - 1.0),
        &["stop time"],
    );
    with(
        &|snap| snap.clock.anchor = f64::NAN,
        &["clock anchor = NaN is not finite"],
    );
    with(
        &|snap| snap.clock.h = f64::INFINITY,
        &["clock step size = inf"],
    );
    with(
        &|snap| snap.clock.k = crate::MAX_STEPS + 1,
        &["beyond the bound"],
    );
    with(
        &|snap| snap.time = f64::from_bits(snap.time.to_bits() + 1),
        &["is not the clock's anchor + k h"],
    );
    with(
        &|snap| {
            snap.clock = Clock {
                anchor: snap.start_time - 1.0,
                h: 0.5,
                k: 2,
            };
            snap.time = snap.clock.time();
            snap.start_time = snap.time;
        },
        &["clock anchor", "before the start time"],
    );
    with(
        &|snap| snap.last_step = crate::ffi::Status::Fatal,
        &["last step status"],
    );
    with(
        &|snap| snap.last_step = crate::ffi::Status::Pending,
        &["last step status"],
    );
    with(
        &|snap| snap.state = State::StepFailed,
        &["StepFailed without a discarded step"],
    );
    with(
        &|snap| snap.terminate_requested = true,
        &["terminate requested"],
    );
    // Another GUID, another version (both sealed, so the checksum is right).
    refuse(
        &decode()
            .encode("{00000000-0000-0000-0000-000000000000}")
            .unwrap(),
        &["belongs to the FMU with GUID"],
    );
    let mut other_version = good.clone();
    other_version[8..12].copy_from_slice(&1u32.to_le_bytes());
    fmu_state::seal(&mut other_version);
    refuse(
        &other_version,
        &[
            "format version 1",
            &format!("reads version {}", fmu_state::FORMAT_VERSION),
        ],
    );
    forged += 2;
    let table = crate::twins::table::<M>();
    for v in table.held_reals() {
        let Value::Real { lens, .. } = &v.value else {
            continue;
        };
        for x in [f64::NAN, f64::INFINITY] {
            let mut snap = decode();
            *lens(&mut snap.model, v.index) = x;
            refuse(
                &snap.encode(&guid).unwrap(),
                &[&format!("`{}`", v.name), "is not finite"],
            );
            forged += 1;
        }
    }
    // The genuine state is still accepted.
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        lib.deserialize(target.c, &good, &mut s),
        OK,
        "{:?}",
        target.messages()
    );
    assert_eq!(lib.free_state(target.c, &mut s), OK);
    println!(
        "{}: {forged} forged FMU states with a valid checksum refused, each with its reason",
        M::MODEL_IDENTIFIER
    );
    forged
}

/// What [`fuzz_call_sequences`] did.
#[derive(Clone, Debug, Default)]
pub struct FuzzReport {
    pub sequences: usize,
    pub calls: usize,
    /// Calls by returned status (fmi2OK .. fmi2Fatal).
    pub by_status: [usize; 5],
    /// Calls the state table forbids (each returned fmi2Error with a message).
    pub illegal: usize,
    /// Calls with an argument the FMU must refuse (each returned fmi2Error).
    pub bad_arguments: usize,
    /// fmi2GetReal values checked finite.
    pub reals_read: usize,
    /// Calls made in each state (index = `State as usize`).
    pub in_state: [usize; 9],
}

/// The caller's model of the instance: the state machine of FMI 2.0.4 section 4.2.4 and
/// the time, driven only by the statuses the FMU returns.
#[derive(Clone, Copy, Debug)]
struct Shadow {
    state: State,
    /// The instance's clock: its time is `anchor + k h` whatever t the master passes.
    clock: Clock,
    stop: Option<f64>,
}

/// What a call's arguments let the caller expect when the state table allows it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    /// fmi2OK.
    Ok,
    /// fmi2OK or fmi2Discard (the status inquiries).
    OkOrDiscard,
    /// fmi2Error with a message: an argument is bad.
    Error,
    /// Whatever the model makes of it (fmi2OK, fmi2Discard, fmi2Error, fmi2Fatal).
    Any,
}

/// What an accepted call does to the caller's model.
enum Effect {
    None,
    Setup {
        start: f64,
        stop: Option<f64>,
    },
    To(State),
    Reset,
    /// fmi2DoStep with this h (the shadow clock advances by it; the master's t only
    /// passed the time check).
    Step {
        h: f64,
    },
    /// A state saved (new handle) or a handle overwritten.
    Saved(fmi2FMUstate, Shadow),
    Restored(Shadow),
    Freed(fmi2FMUstate),
    Serialized(Vec<u8>, Shadow),
    RealsRead(Vec<f64>),
    LastSuccessfulTime(f64),
}

struct Fuzz<'f, 'i, 's, M: Model> {
    fmu: &'f Fmu<M>,
    inst: &'i Instance<'f, M>,
    scenario: &'i Scenario<'s>,
    /// A foreign, readable, never-live FMU state (zeros).
    foreign: Vec<u64>,
    rng: Rng,
    sh: Shadow,
    snaps: Vec<(fmi2FMUstate, Shadow)>,
    blobs: Vec<(Vec<u8>, Shadow)>,
    /// Indices into the table by getter/setter type (Real, Integer + Enumeration, Boolean,
    /// String): every variable, and the inputs and parameters only.
    vars: [Vec<usize>; 4],
    settable: [Vec<usize>; 4],
}

const GET: [Function; 4] = [
    Function::GetReal,
    Function::GetInteger,
    Function::GetBoolean,
    Function::GetString,
];
const SET: [Function; 4] = [
    Function::SetReal,
    Function::SetInteger,
    Function::SetBoolean,
    Function::SetString,
];

impl<'f, M: Model> Fuzz<'f, '_, '_, M> {
    fn var(&mut self, k: usize) -> Option<&'f Variable<M>> {
        self.var_of(k, false)
    }

    /// A variable of type `k`: an input or parameter if `settable` (and there is one).
    fn var_of(&mut self, k: usize, settable: bool) -> Option<&'f Variable<M>> {
        let fmu: &'f Fmu<M> = self.fmu;
        let list = if settable && !self.settable[k].is_empty() {
            &self.settable[k]
        } else {
            &self.vars[k]
        };
        if list.is_empty() {
            None
        } else {
            let i = list[self.rng.below(list.len())];
            Some(&fmu.table.vars[i])
        }
    }

    fn foreign(&mut self) -> fmi2FMUstate {
        self.foreign.as_mut_ptr() as fmi2FMUstate
    }

    /// A function to call next: three times in four one that moves the simulation along
    /// from the current state, else any exported function.
    fn pick(&mut self) -> Function {
        use Function::*;
        if self.rng.chance(0.75) {
            let natural: &[Function] = match self.sh.state {
                State::Instantiated => &[
                    SetupExperiment,
                    EnterInitializationMode,
                    SetReal,
                    SetInteger,
                    SetBoolean,
                ],
                State::InitializationMode => &[
                    SetReal,
                    GetReal,
                    ExitInitializationMode,
                    ExitInitializationMode,
                ],
                State::StepComplete => &[
                    DoStep,
                    DoStep,
                    DoStep,
                    SetReal,
                    GetReal,
                    GetFMUstate,
                    SetFMUstate,
                    SerializeFMUstate,
                    DeSerializeFMUstate,
                ],
                State::StepFailed => &[Terminate, SetFMUstate, Reset, GetStatus],
                State::Terminated => &[Reset, GetReal, GetFMUstate],
                State::Error | State::Fatal => &[Reset, Reset, Reset, GetReal, DeSerializeFMUstate],
                _ => &[Reset],
            };
            *self.rng.pick(natural)
        } else {
            loop {
                let f = *self.rng.pick(Function::ALL);
                if f != Instantiate && f != FreeInstance {
                    return f;
                }
            }
        }
    }

    fn snapshot(&mut self, valid: bool) -> (fmi2FMUstate, Option<Shadow>) {
        if valid && !self.snaps.is_empty() {
            let (s, sh) = self.snaps[self.rng.below(self.snaps.len())];
            (s, Some(sh))
        } else if self.rng.chance(0.5) {
            (std::ptr::null_mut(), None)
        } else {
            (self.foreign(), None)
        }
    }

    /// A Real value for `v`: its start value or one of the scenario's inputs, or a value
    /// the FMU must refuse (`Err`).
    fn real_value(&mut self, v: &Variable<M>, bad: bool) -> (f64, bool) {
        let Value::Real { min, max, .. } = &v.value else {
            return (0.0, true);
        };
        if bad {
            let mut options = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            if let Some(m) = min {
                options.push(m - 1.0 - m.abs());
            }
            if let Some(m) = max {
                options.push(m + 1.0 + m.abs());
            }
            return (*self.rng.pick(&options), true);
        }
        let start = match super::start_value(v) {
            Scalar::Real(x) => x,
            _ => 0.0,
        };
        let input = (self.scenario.inputs)(0, self.rng.below(100))
            .into_iter()
            .find(|(n, _)| *n == v.name)
            .map(|(_, x)| x);
        let x = match input {
            // Now and then a large input (the example discards a step with |u| > u_max).
            Some(x) if self.rng.chance(0.05) => x + 1e4,
            Some(x) if self.rng.chance(0.7) => x,
            _ if self.rng.chance(0.5) => start,
            _ => start * (1.0 + 0.01 * (self.rng.below(21) as f64 - 10.0)),
        };
        let x = min.map_or(x, |m| x.max(m));
        (max.map_or(x, |m| x.min(m)), false)
    }

    /// Calls `f` with arguments chosen here; the status, what the arguments let the caller
    /// expect, whether an argument was bad, and the effect on success.
    fn call(&mut self, f: Function) -> (u32, Expect, Effect) {
        use Function::*;
        let lib = &self.fmu.lib;
        let c = self.inst.c;
        let bad = self.rng.chance(0.1);
        let e = |bad: bool, good: Expect| if bad { Expect::Error } else { good };
        match f {
            GetTypesPlatform | GetVersion => {
                // SAFETY: both return a static C string.
                let g: libloading::Symbol<unsafe extern "C" fn() -> *const std::ffi::c_char> =
                    unsafe { lib.lib.get(f.name().as_bytes()) }.expect("exported");
                let v = unsafe { std::ffi::CStr::from_ptr(g()) }
                    .to_string_lossy()
                    .into_owned();
                assert_eq!(v, if f == GetVersion { "2.0" } else { "default" });
                (OK, Expect::Ok, Effect::None)
            }
            SetDebugLogging => {
                let cats: &[&str] = if bad {
                    &["logNothing"]
                } else {
                    &["logStatusError"]
                };
                // The debug messages of logCalls would flood the log: error categories only.
                (
                    lib.set_debug_logging(c, self.rng.chance(0.5), cats),
                    e(bad, Expect::Ok),
                    Effect::None,
                )
            }
            SetupExperiment => {
                let start = *self.rng.pick(&[0.0, 1.0, 0.25, 100.0]);
                let stop = self.rng.chance(0.5).then_some(start + 1e3);
                let (s, st, tol) = if bad {
                    match self.rng.below(4) {
                        0 => (f64::NAN, stop, None),
                        1 => (f64::INFINITY, None, None),
                        2 => (start, Some(start - 1.0), None),
                        _ => (start, stop, Some(f64::NAN)),
                    }
                } else {
                    (start, stop, None)
                };
                let status = lib.setup_with(c, tol, s, st);
                (
                    status,
                    e(bad, Expect::Ok),
                    Effect::Setup { start: s, stop: st },
                )
            }
            EnterInitializationMode => (
                lib.enter_init(c),
                Expect::Ok,
                Effect::To(State::InitializationMode),
            ),
            ExitInitializationMode => (
                lib.exit_init(c),
                Expect::Any,
                Effect::To(State::StepComplete),
            ),
            Terminate => (lib.terminate(c), Expect::Ok, Effect::To(State::Terminated)),
            Reset => (lib.reset(c), Expect::Ok, Effect::Reset),
            GetReal | GetInteger | GetBoolean | GetString => {
                let k = GET.iter().position(|g| *g == f).expect("a getter");
                let n = 1 + self.rng.below(4);
                let mut vrs: Vec<u32> = (0..n)
                    .filter_map(|_| self.var(k).map(|v| v.value_reference))
                    .collect();
                let mut null = false;
                if bad {
                    match self.rng.below(3) {
                        0 => vrs.push(999_999),
                        1 => vrs.push(self.wrong_type(k)),
                        _ => {
                            // A NULL array of n > 0 values.
                            if vrs.is_empty() {
                                vrs.push(1);
                            }
                            null = true;
                        }
                    }
                }
                // Getters compute nothing outside initialization mode and Error; there
                // they may fail for the model's reasons.
                let sure = !matches!(self.sh.state, State::InitializationMode | State::Error);
                let good = if sure { Expect::Ok } else { Expect::Any };
                let n = vrs.len();
                match k {
                    0 => {
                        let mut out = vec![0.0; n];
                        let status = if null {
                            lib.get_raw(f.name(), c, vrs.as_ptr(), n, std::ptr::null_mut())
                        } else {
                            lib.get_real(c, &vrs, &mut out)
                        };
                        (status, e(bad, good), Effect::RealsRead(out))
                    }
                    1 | 2 => {
                        let mut out = vec![0i32; n];
                        let status = if null {
                            let out = out.as_mut_ptr() as *mut c_void;
                            lib.get_raw(f.name(), c, std::ptr::null(), n, out)
                        } else if k == 1 {
                            lib.get_integer(c, &vrs, &mut out)
                        } else {
                            lib.get_boolean(c, &vrs, &mut out)
                        };
                        if k == 2 && status == OK {
                            assert!(
                                out.iter().all(|b| *b == 0 || *b == 1),
                                "fmi2GetBoolean gave {out:?}"
                            );
                        }
                        (status, e(bad, good), Effect::None)
                    }
                    _ => {
                        let mut out = vec![std::ptr::null(); n];
                        let status = if null {
                            lib.get_raw(f.name(), c, vrs.as_ptr(), n, std::ptr::null_mut())
                        } else {
                            lib.get_string(c, &vrs, &mut out)
                        };
                        (status, e(bad, good), Effect::None)
                    }
                }
            }
            SetReal | SetInteger | SetBoolean | SetString => {
                let k = SET.iter().position(|g| *g == f).expect("a setter");
                let any = self.rng.chance(0.1);
                let Some(v) = self.var_of(k, !any) else {
                    // No variable of the type: the call with no values (the state check).
                    let status = lib.set_raw(f.name(), c, std::ptr::null(), 0, std::ptr::null());
                    return (status, Expect::Any, Effect::None);
                };
                let vr = v.value_reference;
                let status = match k {
                    0 => {
                        let roll = self.rng.below(10);
                        if bad && roll == 0 {
                            lib.set_raw(f.name(), c, &vr, 1, std::ptr::null())
                        } else if bad && roll == 1 {
                            let wrong = self.wrong_type(0);
                            lib.set_real(c, &[wrong], &[1.0])
                        } else {
                            let (x, _) = self.real_value(v, bad);
                            lib.set_real(c, &[vr], &[x])
                        }
                    }
                    1 => {
                        let x = if bad {
                            *self.rng.pick(&[i32::MIN, i32::MAX, -7, 0])
                        } else {
                            match super::start_value(v) {
                                Scalar::Integer(x) => x,
                                _ => 1,
                            }
                        };
                        lib.set_integer(c, &[vr], &[x])
                    }
                    2 => {
                        let x = if bad {
                            *self.rng.pick(&[2, -1, 255])
                        } else {
                            i32::from(self.rng.chance(0.5))
                        };
                        lib.set_boolean(c, &[vr], &[x])
                    }
                    _ => {
                        let s =
                            *self
                                .rng
                                .pick(&["", "fuzz", "a # b %s %d", "first-order", "panic!"]);
                        lib.set_string(c, &[vr], &[s])
                    }
                };
                // Integers and strings may be valid for the variable or not; Booleans
                // other than 0 and 1 never are.
                let expect = match k {
                    2 if bad => Expect::Error,
                    0 if bad => Expect::Error,
                    _ => Expect::Any,
                };
                (status, expect, Effect::None)
            }
            GetFMUstate => {
                let reuse = !self.snaps.is_empty() && self.rng.chance(0.3);
                let (mut s, _) = if reuse {
                    self.snapshot(true)
                } else {
                    (std::ptr::null_mut(), None)
                };
                if bad {
                    s = self.foreign();
                }
                let status = lib.get_state(c, &mut s);
                (status, e(bad, Expect::Ok), Effect::Saved(s, self.sh))
            }
            SetFMUstate => {
                let (s, sh) = self.snapshot(!bad);
                let status = lib.set_state(c, s);
                match sh {
                    Some(sh) => (status, Expect::Ok, Effect::Restored(sh)),
                    None => (status, Expect::Error, Effect::None),
                }
            }
            FreeFMUstate => {
                let (mut s, sh) = self.snapshot(!bad);
                let was = s;
                let status = lib.free_state(c, &mut s);
                if status == OK {
                    assert!(s.is_null(), "fmi2FreeFMUstate leaves the handle");
                }
                match sh {
                    Some(_) => (status, Expect::Ok, Effect::Freed(was)),
                    // Freeing NULL is a no-op (fmi2OK); a foreign state is refused.
                    None if was.is_null() => (status, Expect::Ok, Effect::None),
                    None => (status, Expect::Error, Effect::None),
                }
            }
            SerializedFMUstateSize | SerializeFMUstate => {
                let (s, sh) = self.snapshot(!bad);
                if f == SerializeFMUstate && !standard_allows_now(f, self.sh.state) {
                    let mut buf = [0u8; 16];
                    return (lib.serialize(c, s, &mut buf), Expect::Error, Effect::None);
                }
                let mut size = 0usize;
                let status = lib.state_size(c, s, &mut size);
                if f == SerializedFMUstateSize || status != OK {
                    let expect = if sh.is_some() {
                        Expect::Ok
                    } else {
                        Expect::Error
                    };
                    return (status, expect, Effect::None);
                }
                let wrong = self.rng.chance(0.1);
                let mut buf = vec![0u8; if wrong { size + 1 } else { size }];
                let status = lib.serialize(c, s, &mut buf);
                (
                    status,
                    e(wrong, Expect::Ok),
                    Effect::Serialized(buf, sh.expect("valid")),
                )
            }
            DeSerializeFMUstate => {
                let (bytes, sh) = if !bad && !self.blobs.is_empty() {
                    let (b, sh) = &self.blobs[self.rng.below(self.blobs.len())];
                    (b.clone(), Some(*sh))
                } else if let Some((b, _)) = self.blobs.first() {
                    let mut b = b.clone();
                    let bit = self.rng.below(b.len() * 8);
                    b[bit / 8] ^= 1 << (bit % 8);
                    (b, None)
                } else {
                    (self.rng.bytes(64), None)
                };
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                let status = lib.deserialize(c, &bytes, &mut s);
                match sh {
                    // A state saved in Error may hold the non-finite values of the failure.
                    Some(sh) if sh.state != State::Error => {
                        (status, Expect::Ok, Effect::Saved(s, sh))
                    }
                    Some(sh) => (status, Expect::Any, Effect::Saved(s, sh)),
                    None => (status, Expect::Error, Effect::None),
                }
            }
            DoStep => {
                let h0 = self.scenario.step;
                let time = self.sh.clock.time();
                let (t, h) = if bad {
                    match self.rng.below(6) {
                        0 => (time - 0.5, 1e9),
                        1 => (time - h0, h0),
                        2 => (time + h0, h0),
                        3 => (f64::NAN, h0),
                        4 => (time, -h0),
                        _ => (time, *self.rng.pick(&[0.0, f64::NAN, f64::INFINITY])),
                    }
                } else {
                    let t = time + *self.rng.pick(&[0.0, 0.0, 1e-13, -1e-13]) * time.abs().max(1.0);
                    (t, h0 * *self.rng.pick(&[1.0, 1.0, 0.5, 2.0]))
                };
                if !bad && self.sh.state == State::StepComplete && self.rng.chance(0.5) {
                    self.inst
                        .set_reals(&(self.scenario.inputs)(0, self.rng.below(100)));
                }
                let end = self.sh.clock.step(h).0.end;
                let beyond = self.sh.stop.is_some_and(|s| end > s + time_tolerance(s));
                let status = lib.do_step(c, t, h);
                (status, e(bad || beyond, Expect::Any), Effect::Step { h })
            }
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                let kind = self.rng.below(5) as u32;
                let mut r = 0.0f64;
                let mut i = [0i32; 2];
                let mut s = [std::ptr::null::<std::ffi::c_char>(); 2];
                let out: *mut c_void = match f {
                    GetRealStatus => &mut r as *mut f64 as *mut c_void,
                    GetStringStatus => s.as_mut_ptr() as *mut c_void,
                    _ => i.as_mut_ptr() as *mut c_void,
                };
                let status = lib.status(f.name(), c, kind, out);
                let effect = if f == GetRealStatus && kind == 2 && status == OK {
                    Effect::LastSuccessfulTime(r)
                } else {
                    Effect::None
                };
                (status, Expect::OkOrDiscard, effect)
            }
            // Every other function is unsupported or (CancelStep) never allowed.
            _ => {
                // SAFETY: these return before reading their arguments.
                let g: libloading::Symbol<
                    unsafe extern "C" fn(
                        crate::ffi::fmi2Component,
                        usize,
                        usize,
                        usize,
                        usize,
                        usize,
                    ) -> u32,
                > = unsafe { lib.lib.get(f.name().as_bytes()) }.expect("exported");
                (unsafe { g(c, 0, 0, 0, 0, 0) }, Expect::Error, Effect::None)
            }
        }
    }

    /// A value reference of a variable whose type is not getter/setter `k`'s.
    fn wrong_type(&mut self, k: usize) -> u32 {
        for j in [1, 2, 3, 0] {
            let j = (k + j) % 4;
            if j != k
                && let Some(v) = self.var(j)
            {
                return v.value_reference;
            }
        }
        999_998
    }
}

fn standard_allows_now(f: Function, s: State) -> bool {
    f.supported() && super::standard_allows(f, s)
}

/// Random FMI call sequences (issue 13, part 6) against FMI 2.0.4 section 4.2.4 (the state
/// table) and the layer's argument checks: `sequences` instances of `fmu`, each driven by up
/// to `max_calls` random calls (half of them ones that move the simulation along, half any
/// exported function; one in ten with a bad argument: unknown or wrongly typed value references,
/// NULL arrays, NaN/inf/out-of-range values, non-0/1 Booleans, wrong communication points
/// and step sizes, bad experiment times, NULL/foreign/corrupted FMU states, wrong buffer
/// sizes), from `seed`. The caller tracks the state machine from the returned statuses
/// alone. Asserts: nothing unwinds or crashes; a call the table forbids returns fmi2Error
/// with a message naming the function; a bad argument in an allowed state gives fmi2Error;
/// calls whose arguments are valid and do not reach the model succeed; every fmi2Error and
/// fmi2Fatal comes with a logged message; fmi2GetReal never returns NaN or inf with fmi2OK;
/// fmi2LastSuccessfulTime is the tracked time. Prints the counts.
pub fn fuzz_call_sequences<M: Model>(
    fmu: &Fmu<M>,
    scenario: &Scenario,
    seed: u64,
    sequences: usize,
    max_calls: usize,
) -> FuzzReport {
    let started = std::time::Instant::now();
    let mut report = FuzzReport::default();
    let mut vars: [Vec<usize>; 4] = Default::default();
    let mut settable: [Vec<usize>; 4] = Default::default();
    for (i, v) in fmu.table.vars.iter().enumerate() {
        let k = match v.ty() {
            Type::Real => 0,
            Type::Integer | Type::Enumeration => 1,
            Type::Boolean => 2,
            Type::String => 3,
        };
        vars[k].push(i);
        if matches!(v.causality, Causality::Input | Causality::Parameter) {
            settable[k].push(i);
        }
    }
    let mut rng = Rng(seed);
    for k in 0..sequences {
        let inst = fmu.instance(&format!("fuzz-{k}"));
        let mut fz = Fuzz {
            fmu,
            inst: &inst,
            scenario,
            rng: Rng(rng.next_u64()),
            sh: Shadow {
                state: State::Instantiated,
                clock: Clock::at(0.0),
                stop: None,
            },
            foreign: vec![0; 512],
            snaps: Vec::new(),
            blobs: Vec::new(),
            vars: vars.clone(),
            settable: settable.clone(),
        };
        // A NULL instance is refused without a log (there is nothing to log to).
        if fz.rng.chance(0.05) {
            assert_eq!(fmu.lib.do_step(std::ptr::null_mut(), 0.0, 0.1), ERROR);
            assert_eq!(fmu.lib.reset(std::ptr::null_mut()), ERROR);
        }
        let calls = 1 + fz.rng.below(max_calls);
        for _ in 0..calls {
            let f = fz.pick();
            let before = fz.sh;
            let (status, expect, effect) = fz.call(f);
            let msgs = inst.messages();
            report.calls += 1;
            report.in_state[before.state as usize] += 1;
            report.by_status[(status as usize).min(4)] += 1;
            let ctx = || {
                format!(
                    "{} sequence {k} (seed {seed}): {} in state {} ({before:?}), {expect:?}: status {status}, log {msgs:?}",
                    M::MODEL_IDENTIFIER,
                    f.name(),
                    before.state.name()
                )
            };
            assert!(status <= FATAL, "{}", ctx());
            let always = matches!(f, Function::GetTypesPlatform | Function::GetVersion);
            if !always && !standard_allows_now(f, before.state) {
                assert!(
                    status == ERROR && has_error(&msgs, ERROR, f.name()),
                    "illegal call not refused: {}",
                    ctx()
                );
                report.illegal += 1;
                if fz.sh.state != State::Fatal {
                    fz.sh.state = State::Error;
                }
                continue;
            }
            match expect {
                Expect::Ok => assert_eq!(status, OK, "{}", ctx()),
                Expect::OkOrDiscard => assert!(status == OK || status == DISCARD, "{}", ctx()),
                Expect::Error => {
                    assert_eq!(status, ERROR, "a bad argument accepted: {}", ctx());
                    report.bad_arguments += 1;
                }
                Expect::Any => {}
            }
            match status {
                ERROR => {
                    assert!(
                        has_error(&msgs, ERROR, "fmi2"),
                        "fmi2Error without a message: {}",
                        ctx()
                    );
                    fz.sh.state = State::Error;
                }
                FATAL => {
                    assert!(
                        has_error(&msgs, FATAL, "fmi2"),
                        "fmi2Fatal without a message: {}",
                        ctx()
                    );
                    fz.sh.state = State::Fatal;
                }
                _ => match effect {
                    Effect::None => {}
                    Effect::Setup { start, stop } => {
                        fz.sh.clock = Clock::at(start);
                        fz.sh.stop = stop;
                    }
                    Effect::To(s) => {
                        fz.sh.state = s;
                        if s == State::StepComplete {
                            // fmi2ExitInitializationMode: the time is the start time,
                            // which setup already tracked.
                        }
                    }
                    Effect::Reset => {
                        fz.sh = Shadow {
                            state: State::Instantiated,
                            clock: Clock::at(0.0),
                            stop: None,
                        };
                    }
                    Effect::Step { h } => {
                        if status == OK {
                            fz.sh.state = State::StepComplete;
                            fz.sh.clock = fz.sh.clock.step(h).1;
                        } else {
                            // Discarded: the clock stays at the step's start.
                            fz.sh.state = State::StepFailed;
                        }
                    }
                    Effect::Saved(s, sh) => {
                        assert!(!s.is_null(), "{}", ctx());
                        fz.snaps.retain(|(p, _)| *p != s);
                        fz.snaps.push((s, sh));
                    }
                    Effect::Restored(sh) => fz.sh = sh,
                    Effect::Freed(s) => fz.snaps.retain(|(p, _)| *p != s),
                    Effect::Serialized(bytes, sh) => {
                        if fz.blobs.len() < 8 {
                            fz.blobs.push((bytes, sh));
                        }
                    }
                    Effect::RealsRead(values) => {
                        for x in &values {
                            assert!(
                                x.is_finite(),
                                "fmi2GetReal returned {x} with fmi2OK: {}",
                                ctx()
                            );
                        }
                        report.reals_read += values.len();
                    }
                    Effect::LastSuccessfulTime(t) => {
                        assert_eq!(
                            t.to_bits(),
                            fz.sh.clock.time().to_bits(),
                            "fmi2LastSuccessfulTime: {}",
                            ctx()
                        );
                    }
                },
            }
        }
        // Free the saved states where the table allows it (not in Fatal), then the instance.
        for (mut s, _) in std::mem::take(&mut fz.snaps) {
            if fz.sh.state != State::Fatal {
                assert_eq!(
                    fmu.lib.free_state(inst.c, &mut s),
                    OK,
                    "{:?}",
                    inst.messages()
                );
            }
        }
        report.sequences += 1;
    }
    println!(
        "{}: {} random call sequences (seed {seed}, up to {max_calls} calls each): {} calls in {:.2} s; \
         statuses OK/Warning/Discard/Error/Fatal {:?}; {} illegal calls and {} bad arguments refused; \
         {} fmi2GetReal values finite; calls per state {:?}",
        M::MODEL_IDENTIFIER,
        report.sequences,
        report.calls,
        started.elapsed().as_secs_f64(),
        report.by_status,
        report.illegal,
        report.bad_arguments,
        report.reals_read,
        State::ALL
            .iter()
            .zip(report.in_state)
            .map(|(s, n)| format!("{} {n}", s.abbrev()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    report
}
