//! The fixed-step master (FMI 2.0 CS, section 4): Jacobi by default, Gauss-Seidel or Jacobi
//! with a sequential exchange by [`Algorithm`].
//!
//! Initialization: fmi2SetupExperiment, the start values (in the Instantiated state, as fmpy
//! does; they include the t_0 value of each source-driven tunable parameter),
//! fmi2EnterInitializationMode, fmi2ExitInitializationMode. Then at every communication point
//! t_k = start + k * step (k = 0..=N, no accumulation; `--clock sum` accumulates
//! t_(k+1) = t_k + step instead, [`crate::clock`]): read every output, set every input
//! and every source-driven tunable parameter (connections, then sources evaluated at t_k),
//! record row k; for k < N call fmi2DoStep(t_k, step) on every instance. Row k therefore
//! holds the outputs after the step that ended at t_k and the inputs set at t_k.
//! Gauss-Seidel sets each instance's inputs right before its step, in order, from the latest
//! outputs. An fmi2Discard with fmi2Terminated = true (section 4.2.3) ends the run early and
//! normally ([`Ended`]).
//!
//! One batched fmi2Get*/fmi2Set* call per instance, direction and type per communication
//! point (value references precomputed once, in the plan), into buffers allocated once; one
//! link step per instance copies its inputs from the outputs and the source values
//! ([`LinksInto`], precomputed from the plan's links): the loop allocates nothing.

use std::time::Instant;

use anyhow::{Result, anyhow, bail};

use crate::description::Scalar;
use crate::plan::{Algorithm, ByType, IoSet, Kind, Plan, Side, Slot, StartValue};
use crate::recorder::Recorder;
use crate::slave::{Failure, Slave, Status};
use crate::sources::Signal;

/// The arguments of one batched fmi2Get<Type>/fmi2Set<Type> call: value references and
/// their values.
#[derive(Default)]
struct Batch<V> {
    vr: Vec<u32>,
    values: Vec<V>,
}

impl<V: Clone> Batch<V> {
    /// The value references of `io`, every value `zero`.
    fn zeros(io: &[(u32, String)], zero: V) -> Batch<V> {
        Batch {
            vr: io.iter().map(|(v, _)| *v).collect(),
            values: vec![zero; io.len()],
        }
    }

    fn push(&mut self, vr: u32, value: V) {
        self.vr.push(vr);
        self.values.push(value);
    }
}

/// The values of one side (reads or writes) of an instance, or its start values: Reals,
/// Integers and Enumerations, fmi2Booleans (0/1).
type Buffers = ByType<Batch<f64>, Batch<i32>, Batch<i32>>;

/// Which call failed, and how.
type CallFailure = (&'static str, Failure);

impl Buffers {
    fn new(io: &IoSet) -> Buffers {
        ByType {
            real: Batch::zeros(&io.real, 0.0),
            int: Batch::zeros(&io.int, 0),
            bool: Batch::zeros(&io.bool, 0),
        }
    }

    fn value(&self, kind: Kind, index: usize) -> f64 {
        match kind {
            Kind::Real => self.real.values[index],
            Kind::Int => f64::from(self.int.values[index]),
            Kind::Bool => f64::from(self.bool.values[index]),
        }
    }

    fn set_value(&mut self, kind: Kind, index: usize, value: f64) {
        match kind {
            Kind::Real => self.real.values[index] = value,
            Kind::Int => self.int.values[index] = value as i32,
            Kind::Bool => self.bool.values[index] = i32::from(value != 0.0),
        }
    }

    /// One fmi2Get<Type> per type into the values.
    fn read(&mut self, s: &mut dyn Slave) -> Result<(), CallFailure> {
        let Buffers { real, int, bool } = self;
        s.get_real(&real.vr, &mut real.values)
            .map_err(|f| ("fmi2GetReal", f))?;
        s.get_integer(&int.vr, &mut int.values)
            .map_err(|f| ("fmi2GetInteger", f))?;
        s.get_boolean(&bool.vr, &mut bool.values)
            .map_err(|f| ("fmi2GetBoolean", f))
    }

    /// One fmi2Set<Type> per type from the values.
    fn write(&self, s: &mut dyn Slave) -> Result<(), CallFailure> {
        s.set_real(&self.real.vr, &self.real.values)
            .map_err(|f| ("fmi2SetReal", f))?;
        s.set_integer(&self.int.vr, &self.int.values)
            .map_err(|f| ("fmi2SetInteger", f))?;
        s.set_boolean(&self.bool.vr, &self.bool.values)
            .map_err(|f| ("fmi2SetBoolean", f))
    }
}

/// The start values of an instance by type, strings apart (fmi2SetString is called only when
/// there are any).
fn start_values(starts: &[StartValue]) -> (Buffers, Batch<String>) {
    let (mut typed, mut strings) = (Buffers::default(), Batch::default());
    for s in starts {
        match &s.value {
            Scalar::Real(x) => typed.real.push(s.vr, *x),
            Scalar::Integer(x) => typed.int.push(s.vr, *x),
            Scalar::Boolean(x) => typed.bool.push(s.vr, i32::from(*x)),
            Scalar::String(x) => strings.push(s.vr, x.clone()),
        }
    }
    (typed, strings)
}

/// Values stored one after another in one exchange buffer, copied together: a recorded row
/// (or the probes) is a few such runs, e.g. `q[1..7]` of one instance.
struct Run {
    side: Side,
    slot: Slot,
    len: usize,
}

/// The runs of `slots`, in order: consecutive slots merge when they are consecutive in the
/// same buffer.
fn runs(slots: impl IntoIterator<Item = (Side, Slot)>) -> Vec<Run> {
    let mut out: Vec<Run> = Vec::new();
    for (side, slot) in slots {
        if let Some(r) = out.last_mut()
            && r.side == side
            && r.slot.instance == slot.instance
            && r.slot.kind == slot.kind
            && r.slot.index + r.len == slot.index
        {
            r.len += 1;
        } else {
            out.push(Run { side, slot, len: 1 });
        }
    }
    out
}

/// What a simulation measures of itself (`cosim bench`), besides its loop time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Profiling {
    /// Nothing: no clock read in the loop.
    #[default]
    Off,
    /// The time of each instance's fmi2DoStep: one clock read before the first step of a
    /// communication step and one after each step (n + 1 per communication step).
    Steps,
    /// [`Profiling::Steps`], and the time of each instance's batched fmi2Get*/fmi2Set* calls
    /// in the exchange: two more clock reads around each instance's read and write (4 n more
    /// per communication step), which this run's loop time includes.
    Exchange,
}

/// What a completed (or failed) simulation leaves.
pub struct Outcome {
    /// Rows written to the results.
    pub rows: u64,
    /// Probe values, row-major (`plan.probes.len()` per row).
    pub probes: Vec<f64>,
    /// Seconds spent in initialization and in the stepping loop, the loop without the time
    /// the recorder spent formatting results (when its buffer filled during the loop).
    pub init_seconds: f64,
    pub loop_seconds: f64,
    /// With profiling: seconds spent in each instance's fmi2DoStep.
    pub step_seconds: Vec<f64>,
    /// With [`Profiling::Exchange`]: seconds spent in each instance's fmi2Get*/fmi2Set* calls
    /// of the loop (the FMU answering the master's exchange); zeros otherwise.
    pub exchange_seconds: Vec<f64>,
    /// The run ended before `stop` because an FMU asked it to.
    pub ended: Option<Ended>,
}

/// An FMU ended the simulation: fmi2DoStep returned fmi2Discard with fmi2Terminated = true
/// (FMI 2.0, section 4.2.3). The rows up to the communication point before that step are
/// kept; every instance is then terminated.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Ended {
    /// The instance that asked.
    pub instance: String,
    /// The communication point the refused step started at, and the FMU's
    /// fmi2LastSuccessfulTime.
    pub at: f64,
    pub last_successful_time: f64,
    /// What the FMU logged.
    pub log: String,
}

/// A run that stopped on an FMU failure: the error, and what was recorded until then.
pub struct Stopped {
    pub error: anyhow::Error,
    pub outcome: Outcome,
}

fn fail(plan: &Plan, instance: usize, call: &str, t: f64, f: Failure) -> anyhow::Error {
    let name = &plan.instances[instance].name;
    let log = crate::fmu_log::messages(name);
    let log = if log.is_empty() {
        "(the FMU logged nothing)".to_string()
    } else {
        log
    };
    anyhow!("instance `{name}`: {call} returned {f} at t = {t}\nFMU log of `{name}`:\n{log}")
}

/// A copy of `len` consecutive values, from `from` (an instance's outputs, or a source's
/// values) at `at` into an instance's Real inputs at `to`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Span {
    from: usize,
    at: usize,
    to: usize,
    len: usize,
}

/// Appends the copy of one value, extending the last span when it continues it (`q[1..7]`
/// into `q[1..7]` is one span of 7).
fn push_span(spans: &mut Vec<Span>, from: usize, at: usize, to: usize) {
    match spans.last_mut() {
        Some(s) if s.from == from && s.at + s.len == at && s.to + s.len == to => s.len += 1,
        _ => spans.push(Span {
            from,
            at,
            to,
            len: 1,
        }),
    }
}

/// The copies of one link step into an instance's inputs, precomputed once from the plan's
/// links and sources (each input has one driver, `plan::connections`): Real values copied
/// as such, in spans of consecutive values, the other kinds through f64 (exact for i32 and
/// 0/1); the links, then the source values.
#[derive(Default)]
struct LinksInto {
    /// The Real links (`from`: the instance) and the sources' values into Real inputs
    /// (`from`: the source).
    real: Vec<Span>,
    sources: Vec<Span>,
    /// The Integer and Boolean links: (from slot, to kind, to index).
    other: Vec<(Slot, Kind, usize)>,
    /// The sources' values into Integer and Boolean inputs: (source, value, to kind, to index).
    other_sources: Vec<(usize, usize, Kind, usize)>,
}

impl LinksInto {
    /// By instance, the copies into it.
    fn of(plan: &Plan) -> Vec<LinksInto> {
        let mut into: Vec<LinksInto> = (0..plan.instances.len())
            .map(|_| LinksInto::default())
            .collect();
        for l in &plan.links {
            let to = &mut into[l.to.instance];
            match (l.from.kind, l.to.kind) {
                (Kind::Real, Kind::Real) => {
                    push_span(&mut to.real, l.from.instance, l.from.index, l.to.index)
                }
                (_, kind) => to.other.push((l.from, kind, l.to.index)),
            }
        }
        for (s, src) in plan.sources.iter().enumerate() {
            for (j, slot) in src.targets.iter().enumerate() {
                let to = &mut into[slot.instance];
                match slot.kind {
                    Kind::Real => push_span(&mut to.sources, s, j, slot.index),
                    kind => to.other_sources.push((s, j, kind, slot.index)),
                }
            }
        }
        into
    }
}

/// The profiling clock, one read per boundary: [`Laps::lap`] adds the time since the
/// previous boundary to a bucket. Without a start ([`Profiling::Off`]) it never reads the
/// clock.
#[derive(Default)]
struct Laps {
    last: Option<Instant>,
}

impl Laps {
    fn lap(&mut self, bucket: &mut f64) {
        if let Some(c) = &mut self.last {
            let now = Instant::now();
            *bucket += (now - *c).as_secs_f64();
            *c = now;
        }
    }

    /// Starts the next lap now, counting the time since the last boundary nowhere (the
    /// master's own time is the loop minus the counted laps).
    fn restart(&mut self) {
        if let Some(c) = &mut self.last {
            *c = Instant::now();
        }
    }
}

struct Runtime<'a> {
    plan: &'a Plan,
    reads: Vec<Buffers>,
    writes: Vec<Buffers>,
    signals: Vec<Signal>,
    source_out: Vec<Vec<f64>>,
    scratch: Vec<f64>,
    row: Vec<f64>,
    /// The recorded columns and the probes as runs.
    columns: Vec<Run>,
    probes: Vec<Run>,
    /// By instance, the link step into it.
    into: Vec<LinksInto>,
    profiling: Profiling,
    laps: Laps,
    /// Profiled seconds by instance: in fmi2DoStep, in the exchange's fmi2Get*/fmi2Set*
    /// (the rest of the loop is [`Outcome::loop_seconds`] minus both).
    step_seconds: Vec<f64>,
    exchange_seconds: Vec<f64>,
}

impl Runtime<'_> {
    /// The exchange at a communication point t: every output read, every input set
    /// (Jacobi and Gauss-Seidel), or instance by instance ([`Algorithm::SequentialExchange`]).
    fn exchange(&mut self, slaves: &mut [Box<dyn Slave>], t: f64) -> Result<()> {
        for i in 0..slaves.len() {
            self.read(slaves, i, t)?;
        }
        self.eval_sources(t);
        match &self.plan.algorithm {
            Algorithm::SequentialExchange { order } => {
                // The exchange at t instance by instance in `order`: its inputs from the
                // latest outputs, set, and its outputs read again.
                for &i in order {
                    self.link(i);
                    self.write(slaves, i, t)?;
                    self.read(slaves, i, t)?;
                }
            }
            Algorithm::Jacobi | Algorithm::GaussSeidel { .. } => {
                for i in 0..slaves.len() {
                    self.link(i);
                    self.write(slaves, i, t)?;
                }
            }
        }
        Ok(())
    }

    /// Every source's values at t.
    fn eval_sources(&mut self, t: f64) {
        for (signal, out) in self.signals.iter().zip(&mut self.source_out) {
            signal.eval(t, out, &mut self.scratch);
        }
    }

    /// The link step into instance `i`: its inputs from the current outputs and source
    /// values.
    fn link(&mut self, i: usize) {
        let (reads, out, into) = (&self.reads, &self.source_out, &self.into[i]);
        let w = &mut self.writes[i];
        for s in &into.real {
            w.real.values[s.to..s.to + s.len]
                .copy_from_slice(&reads[s.from].real.values[s.at..s.at + s.len]);
        }
        for &(from, kind, b) in &into.other {
            w.set_value(kind, b, reads[from.instance].value(from.kind, from.index));
        }
        for s in &into.sources {
            w.real.values[s.to..s.to + s.len].copy_from_slice(&out[s.from][s.at..s.at + s.len]);
        }
        for &(s, j, kind, b) in &into.other_sources {
            w.set_value(kind, b, out[s][j]);
        }
    }

    /// With [`Profiling::Exchange`], a clock read ending the master's own work before
    /// instance i's fmi2Get*/fmi2Set* calls.
    fn exchange_start(&mut self) {
        if self.profiling == Profiling::Exchange {
            self.laps.restart();
        }
    }

    /// With [`Profiling::Exchange`], a clock read ending instance i's fmi2Get*/fmi2Set* calls.
    fn exchange_lap(&mut self, i: usize) {
        if self.profiling == Profiling::Exchange {
            self.laps.lap(&mut self.exchange_seconds[i]);
        }
    }

    fn write(&mut self, slaves: &mut [Box<dyn Slave>], i: usize, t: f64) -> Result<()> {
        self.exchange_start();
        let r = self.writes[i].write(slaves[i].as_mut());
        self.exchange_lap(i);
        r.map_err(|(call, f)| fail(self.plan, i, call, t, f))
    }

    fn read(&mut self, slaves: &mut [Box<dyn Slave>], i: usize, t: f64) -> Result<()> {
        self.exchange_start();
        let r = self.reads[i].read(slaves[i].as_mut());
        self.exchange_lap(i);
        r.map_err(|(call, f)| fail(self.plan, i, call, t, f))
    }

    /// fmi2DoStep(t, h) of instance `i`, timed when profiling.
    fn step(&mut self, slaves: &mut [Box<dyn Slave>], i: usize, t: f64) -> Result<(), Step> {
        let r = slaves[i].do_step(t, self.plan.step);
        self.laps.lap(&mut self.step_seconds[i]);
        r.map_err(|f| {
            let call = format!("fmi2DoStep(t = {t}, h = {})", self.plan.step);
            discarded(self.plan, i, slaves[i].as_mut(), &call, t, f)
        })
    }

    /// Fills `out` with the values of `runs` (as many as their lengths add up to).
    fn gather(reads: &[Buffers], writes: &[Buffers], runs: &[Run], out: &mut [f64]) {
        let mut k = 0;
        for r in runs {
            let b = match r.side {
                Side::Read => &reads[r.slot.instance],
                Side::Write => &writes[r.slot.instance],
            };
            let (dst, from) = (&mut out[k..k + r.len], r.slot.index);
            match r.slot.kind {
                Kind::Real => dst.copy_from_slice(&b.real.values[from..from + r.len]),
                Kind::Int => {
                    for (d, v) in dst.iter_mut().zip(&b.int.values[from..from + r.len]) {
                        *d = f64::from(*v);
                    }
                }
                Kind::Bool => {
                    for (d, v) in dst.iter_mut().zip(&b.bool.values[from..from + r.len]) {
                        *d = f64::from(*v);
                    }
                }
            }
            k += r.len;
        }
    }

    fn record(&mut self, recorder: &mut Recorder, t: f64, probes: &mut Vec<f64>) -> Result<()> {
        Self::gather(&self.reads, &self.writes, &self.columns, &mut self.row);
        recorder.row(t, &self.row)?;
        let n = probes.len();
        probes.resize(n + self.plan.probes.len(), 0.0);
        Self::gather(&self.reads, &self.writes, &self.probes, &mut probes[n..]);
        Ok(())
    }

    /// The profiled seconds into `outcome`.
    fn profile_into(&mut self, outcome: &mut Outcome) {
        outcome.step_seconds = std::mem::take(&mut self.step_seconds);
        outcome.exchange_seconds = std::mem::take(&mut self.exchange_seconds);
    }
}

/// Initializes the instances and runs the plan, writing rows to `recorder`, measuring what
/// `profiling` asks for (clock reads only in the stepping loop, none with
/// [`Profiling::Off`]).
pub fn simulate(
    plan: &Plan,
    slaves: &mut [Box<dyn Slave>],
    recorder: &mut Recorder,
    profiling: Profiling,
) -> std::result::Result<Outcome, Box<Stopped>> {
    let t_init = Instant::now();
    let n = plan.instances.len();
    let mut outcome = Outcome {
        rows: 0,
        probes: Vec::new(),
        init_seconds: 0.0,
        loop_seconds: 0.0,
        step_seconds: vec![0.0; n],
        exchange_seconds: vec![0.0; n],
        ended: None,
    };
    let mut rt = Runtime {
        plan,
        reads: plan
            .instances
            .iter()
            .map(|i| Buffers::new(&i.reads))
            .collect(),
        writes: plan
            .instances
            .iter()
            .map(|i| Buffers::new(&i.writes))
            .collect(),
        signals: plan.sources.iter().map(|s| s.signal.clone()).collect(),
        source_out: plan
            .sources
            .iter()
            .map(|s| vec![0.0; s.signal.width()])
            .collect(),
        scratch: Vec::new(),
        row: vec![0.0; plan.columns.len()],
        columns: runs(plan.columns.iter().map(|c| (c.side, c.slot))),
        probes: runs(plan.probes.iter().map(|(_, slot)| (Side::Read, *slot))),
        into: LinksInto::of(plan),
        profiling,
        laps: Laps::default(),
        step_seconds: vec![0.0; n],
        exchange_seconds: vec![0.0; n],
    };
    let dims = plan
        .sources
        .iter()
        .map(|s| s.signal.width())
        .max()
        .unwrap_or(0);
    rt.scratch = vec![0.0; 3 * dims];
    // Touched once here, like the recorder's buffer, so that its page faults are not taken
    // in the stepping loop.
    let rows = usize::try_from(plan.steps).map_or(usize::MAX, |s| s.saturating_add(1));
    let capacity = plan.probes.len().saturating_mul(rows);
    outcome.probes.resize(capacity, 0.0);
    outcome.probes.clear();

    let stop = |error: anyhow::Error, outcome: Outcome| Box::new(Stopped { error, outcome });
    if let Err(e) = initialize(plan, slaves, &mut rt.signals) {
        return Err(stop(e, outcome));
    }
    let t0 = plan.start;
    let mut step0 = || -> Result<()> {
        rt.exchange(slaves, t0)?;
        rt.record(recorder, t0, &mut outcome.probes)?;
        Ok(())
    };
    if let Err(e) = step0() {
        return Err(stop(e, outcome));
    }
    outcome.rows = 1;
    outcome.init_seconds = t_init.elapsed().as_secs_f64();

    let t_loop = Instant::now();
    let written_before = recorder.write_seconds();
    let loop_seconds =
        |r: &Recorder| t_loop.elapsed().as_secs_f64() - (r.write_seconds() - written_before);
    if profiling != Profiling::Off {
        rt.laps.last = Some(t_loop);
    }
    let mut next = t0;
    for k in 0..plan.steps {
        let t = next;
        next = plan.next_time(k, t);
        let mut advance = || -> std::result::Result<(), Step> {
            // With profiling, one clock read per step boundary (n + 1 per communication step).
            rt.laps.restart();
            match &plan.algorithm {
                Algorithm::GaussSeidel { order } => {
                    rt.eval_sources(t);
                    for &i in order {
                        rt.link(i);
                        rt.write(slaves, i, t)?;
                        rt.step(slaves, i, t)?;
                        rt.read(slaves, i, next)?;
                    }
                    // The values at t_(k+1) for the row; each instance's inputs are set
                    // right before its next step.
                    rt.eval_sources(next);
                    for i in 0..plan.instances.len() {
                        rt.link(i);
                    }
                }
                Algorithm::Jacobi | Algorithm::SequentialExchange { .. } => {
                    for i in 0..slaves.len() {
                        rt.step(slaves, i, t)?;
                    }
                    rt.exchange(slaves, next)?;
                }
            }
            rt.record(recorder, next, &mut outcome.probes)?;
            Ok(())
        };
        match advance() {
            Ok(()) => outcome.rows += 1,
            Err(Step::Ended(ended)) => {
                outcome.ended = Some(ended);
                break;
            }
            Err(Step::Failed(e)) => {
                outcome.loop_seconds = loop_seconds(recorder);
                rt.profile_into(&mut outcome);
                return Err(stop(e, outcome));
            }
        }
    }
    outcome.loop_seconds = loop_seconds(recorder);
    rt.profile_into(&mut outcome);
    for (i, s) in slaves.iter_mut().enumerate() {
        if let Err(f) = s.terminate() {
            return Err(stop(fail(plan, i, "fmi2Terminate", plan.stop, f), outcome));
        }
    }
    Ok(outcome)
}

/// Why a communication step did not complete.
enum Step {
    /// An FMU asked to end the simulation.
    Ended(Ended),
    Failed(anyhow::Error),
}

impl From<anyhow::Error> for Step {
    fn from(e: anyhow::Error) -> Step {
        Step::Failed(e)
    }
}

/// A failed fmi2DoStep of instance `i`: with fmi2Discard, asks the FMU whether it wants the
/// simulation to end (section 4.2.3); otherwise the failure, with what the FMU reported.
fn discarded(plan: &Plan, i: usize, s: &mut dyn Slave, call: &str, t: f64, f: Failure) -> Step {
    if f != Failure::Discard {
        return Step::Failed(fail(plan, i, call, t, f));
    }
    match s.terminated() {
        Ok((true, last_successful_time)) => Step::Ended(Ended {
            instance: plan.instances[i].name.clone(),
            at: t,
            last_successful_time,
            log: crate::fmu_log::messages(&plan.instances[i].name),
        }),
        Ok((false, _)) => Step::Failed(fail(plan, i, call, t, f).context(
            "the FMU discarded the step without asking to end the simulation \
                 (fmi2Terminated = false); this fixed-step master does not retry a step",
        )),
        Err(g) => Step::Failed(fail(plan, i, call, t, f).context(format!(
            "and fmi2GetBooleanStatus(fmi2Terminated) returned {g}"
        ))),
    }
}

/// The sources of `plan` as `cosim run` has them after initializing `slaves` (the
/// `relative_to` offsets read from the initialized instances), for `cosim export`.
pub fn initialized_signals(plan: &Plan, slaves: &mut [Box<dyn Slave>]) -> Result<Vec<Signal>> {
    let mut signals: Vec<Signal> = plan.sources.iter().map(|s| s.signal.clone()).collect();
    initialize(plan, slaves, &mut signals)?;
    Ok(signals)
}

fn initialize(plan: &Plan, slaves: &mut [Box<dyn Slave>], signals: &mut [Signal]) -> Result<()> {
    if slaves.len() != plan.instances.len() {
        bail!(
            "{} slaves for {} instances",
            slaves.len(),
            plan.instances.len()
        );
    }
    let t = plan.start;
    for (i, (inst, s)) in plan.instances.iter().zip(slaves.iter_mut()).enumerate() {
        let check = |r: Status, call: &str| r.map_err(|f| fail(plan, i, call, t, f));
        check(
            s.setup_experiment(plan.tolerance, plan.start, Some(plan.stop)),
            "fmi2SetupExperiment",
        )?;
        let (typed, strings) = start_values(&inst.starts);
        typed
            .write(s.as_mut())
            .map_err(|(call, f)| fail(plan, i, &format!("{call} (start values)"), t, f))?;
        if !strings.vr.is_empty() {
            check(
                s.set_string(&strings.vr, &strings.values),
                "fmi2SetString (start values)",
            )?;
        }
        check(s.enter_initialization_mode(), "fmi2EnterInitializationMode")?;
        check(s.exit_initialization_mode(), "fmi2ExitInitializationMode")?;
    }
    // Offsets of relative minimum-jerk sources: read once after initialization.
    for (src, signal) in plan.sources.iter().zip(signals.iter_mut()) {
        if let Signal::MinimumJerk { profile, .. } = signal {
            for (k, (i, vr)) in src.relative_to.iter().enumerate() {
                let mut v = [0.0];
                slaves[*i]
                    .get_real(&[*vr], &mut v)
                    .map_err(|f| fail(plan, *i, "fmi2GetReal (relative_to)", t, f))?;
                profile.offset[k] = v[0];
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Consecutive copies merge into one span; a gap on either side, or another origin,
    /// starts a new one (the spans copy exactly the values the element-wise links name).
    #[test]
    fn consecutive_copies_merge_into_spans() {
        let mut spans = Vec::new();
        for (from, at, to) in [
            (0, 0, 3),
            (0, 1, 4),
            (0, 2, 5),
            (0, 4, 6),
            (1, 5, 7),
            (1, 6, 9),
        ] {
            push_span(&mut spans, from, at, to);
        }
        let span = |from, at, to, len| Span { from, at, to, len };
        assert_eq!(
            spans,
            [
                span(0, 0, 3, 3),
                span(0, 4, 6, 1),
                span(1, 5, 7, 1),
                span(1, 6, 9, 1)
            ]
        );
    }
}
