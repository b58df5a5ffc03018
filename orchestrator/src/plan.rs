//! Validation and resolution: a [`Scenario`] checked against the model descriptions of its
//! FMUs becomes a [`Plan`], the fully resolved run (value references, element-wise
//! connections, typed start values, sources with their target slots, recorded columns).
//! Every problem found is reported at once, each naming the scenario key or line.

use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Result, bail};
use toml::Value as Toml;

use crate::check::{self, Check};
use crate::clock::MasterClock;
use crate::description::{Causality, ModelDescription, Scalar, VarType, Variability, Variable};
use crate::fmu::Fmu;
use crate::names::{VarRef, compact, parse_connection, split_elements};
use crate::scenario::{AlgorithmKind, Interpolation, Scenario, SourceSpec, Waypoint, flatten};
use crate::sources::{MinimumJerk, Signal, TableSignal};

/// The exchange buffers are grouped by FMI base type (one batched get/set call per type).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    Real,
    /// Integer and Enumeration (both are fmi2Integer).
    Int,
    Bool,
}

impl Kind {
    fn of(ty: VarType) -> Option<Kind> {
        match ty {
            VarType::Real => Some(Kind::Real),
            VarType::Integer | VarType::Enumeration => Some(Kind::Int),
            VarType::Boolean => Some(Kind::Bool),
            VarType::String => None,
        }
    }
}

/// A position in an instance's read (outputs) or write (inputs) buffers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Slot {
    pub instance: usize,
    pub kind: Kind,
    pub index: usize,
}

/// One thing per exchanged FMI base type (one batched fmi2Get/fmi2Set call each): `real`,
/// `int` (Integer and Enumeration) and `bool`. The plan's value references and names
/// ([`IoSet`]), the master's exchange buffers and its start values are `ByType`s; when the
/// three parts have one type, [`ByType::get`] picks one by [`Kind`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ByType<R, I = R, B = I> {
    pub real: R,
    pub int: I,
    pub bool: B,
}

impl<T> ByType<T> {
    pub fn get(&self, kind: Kind) -> &T {
        match kind {
            Kind::Real => &self.real,
            Kind::Int => &self.int,
            Kind::Bool => &self.bool,
        }
    }

    pub fn get_mut(&mut self, kind: Kind) -> &mut T {
        match kind {
            Kind::Real => &mut self.real,
            Kind::Int => &mut self.int,
            Kind::Bool => &mut self.bool,
        }
    }
}

/// Value references of one side (reads or writes) of an instance, by kind, with the
/// variable names (for the results header).
pub type IoSet = ByType<Vec<(u32, String)>>;

impl IoSet {
    /// The variable name at `index` of `kind`.
    pub fn name(&self, kind: Kind, index: usize) -> &str {
        &self.get(kind)[index].1
    }

    /// The index of `vr` in the list of its kind.
    pub fn position(&self, kind: Kind, vr: u32) -> Option<usize> {
        self.get(kind).iter().position(|(v, _)| *v == vr)
    }

    /// The index of `vr` in the list of its kind, adding it when new.
    fn slot(&mut self, kind: Kind, vr: u32, name: &str) -> usize {
        self.position(kind, vr).unwrap_or_else(|| {
            let list = self.get_mut(kind);
            list.push((vr, name.to_string()));
            list.len() - 1
        })
    }
}

/// A typed value as run.json writes it.
pub fn to_json(value: &Scalar) -> serde_json::Value {
    match value {
        Scalar::Real(x) => serde_json::json!(x),
        Scalar::Integer(i) => serde_json::json!(i),
        Scalar::Boolean(b) => serde_json::json!(b),
        Scalar::String(s) => serde_json::json!(s),
    }
}

#[derive(Clone, Debug)]
pub struct StartValue {
    pub name: String,
    pub vr: u32,
    pub value: Scalar,
}

#[derive(Clone, Debug)]
pub struct PlannedInstance {
    pub name: String,
    pub fmu: Arc<Fmu>,
    pub starts: Vec<StartValue>,
    /// Outputs (and other recorded non-inputs) read at every communication point.
    pub reads: IoSet,
    /// Inputs (and source-driven tunable parameters) set at every communication point.
    pub writes: IoSet,
}

/// One element-wise connection.
#[derive(Clone, Debug)]
pub struct Link {
    pub from: Slot,
    pub to: Slot,
    pub from_name: String,
    pub to_name: String,
}

#[derive(Clone, Debug)]
pub struct PlannedSource {
    pub signal: Signal,
    /// One write slot per value of the signal.
    pub targets: Vec<Slot>,
    pub target_names: Vec<String>,
    /// `relative_to`: (instance, value reference) of Real variables read once after
    /// initialization and used as the minimum-jerk offset.
    pub relative_to: Vec<(usize, u32)>,
}

/// Which buffer a recorded column comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Read,
    Write,
}

#[derive(Clone, Debug)]
pub struct Column {
    pub name: String,
    pub side: Side,
    pub slot: Slot,
}

/// How the instances step and exchange values at the communication points t_k.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// Every instance steps from t_k with the inputs of t_k; then every output is read and
    /// every input set at t_(k+1).
    Jacobi,
    /// Instance by instance in `order` (indices into `Plan::instances`): set its inputs
    /// from the latest outputs (those of the instances before it are already at t_(k+1)),
    /// step from t_k, read its outputs.
    GaussSeidel { order: Vec<usize> },
    /// Jacobi's steps, but at each communication point the inputs are set instance by
    /// instance in `order` and each instance's outputs are read again right after its
    /// inputs are set, as a sequential master does: the results equal Jacobi's unless an
    /// output depends directly on an input (direct feedthrough).
    SequentialExchange { order: Vec<usize> },
}

impl Algorithm {
    pub fn name(&self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel { .. } => "gauss-seidel",
            Algorithm::SequentialExchange { .. } => "sequential-exchange",
        }
    }
}

/// The fully resolved run.
#[derive(Clone, Debug)]
pub struct Plan {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub steps: u64,
    pub tolerance: Option<f64>,
    pub output: String,
    pub instances: Vec<PlannedInstance>,
    pub links: Vec<Link>,
    pub sources: Vec<PlannedSource>,
    pub columns: Vec<Column>,
    pub algorithm: Algorithm,
    /// How the master computes its communication points (`--clock`).
    pub clock: MasterClock,
    /// The caller's probes (name "instance.variable", read slot), read at every
    /// communication point and kept in memory (the master's `Outcome::probes`), whether or
    /// not they are recorded.
    pub probes: Vec<(String, Slot)>,
    /// The scenario's checks; their variables are probes after the caller's.
    pub checks: Vec<Check>,
    pub warnings: Vec<String>,
}

impl Plan {
    /// `t_k = start + k * step` (no accumulation): the grid, and the communication points
    /// of the default clock (an fmi2-slave FMU's own clock is the same formula).
    pub fn time(&self, k: u64) -> f64 {
        self.start + k as f64 * self.step
    }

    /// t_(k+1) from t_k of the master's clock ([`MasterClock::next`]).
    #[inline]
    pub fn next_time(&self, k: u64, t: f64) -> f64 {
        self.clock.next(self.start, self.step, k, t)
    }

    /// Every communication point t_0 .. t_N of the master's clock (the time column).
    pub fn times(&self) -> impl Iterator<Item = f64> {
        self.clock.times(self.start, self.step, self.steps)
    }

    pub fn instance(&self, name: &str) -> Option<usize> {
        self.instances.iter().position(|i| i.name == name)
    }
}

/// Loads the FMUs of a scenario (each distinct path once).
pub fn load_fmus(scenario: &Scenario) -> Result<Vec<Arc<Fmu>>> {
    let mut cache: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
    let mut out = Vec::new();
    for (i, inst) in scenario.instances.iter().enumerate() {
        let path = scenario.fmu_path(inst);
        let key = std::path::absolute(&path).unwrap_or(path.clone());
        let fmu = match cache.get(&key) {
            Some(f) => f.clone(),
            None => {
                let f = Arc::new(Fmu::load(&path).map_err(|e| {
                    e.context(format!(
                        "instances[{}] (`{}`): fmu = {:?}",
                        i + 1,
                        inst.name,
                        inst.fmu
                    ))
                })?);
                cache.insert(key, f.clone());
                f
            }
        };
        out.push(fmu);
    }
    Ok(out)
}

fn find_instance(instances: &[PlannedInstance], name: &str) -> Option<usize> {
    instances.iter().position(|i| i.name == name)
}

/// Resolves a reference to (instance, variables).
fn resolve(instances: &[PlannedInstance], r: &VarRef) -> Result<(usize, Vec<Variable>), String> {
    let i = find_instance(instances, &r.instance)
        .ok_or_else(|| format!("no instance `{}`", r.instance))?;
    let md = &instances[i].fmu.description;
    let names = r
        .expand(|n| md.has(n))
        .map_err(|e| format!("{e} in instance `{}`", r.instance))?;
    Ok((
        i,
        names
            .iter()
            .map(|n| md.variable(n).expect("expanded").clone())
            .collect(),
    ))
}

/// Collects errors; `finish` fails with all of them.
#[derive(Default)]
struct Problems(Vec<String>);

impl Problems {
    fn push(&mut self, e: impl Into<String>) {
        self.0.push(e.into());
    }

    /// Fails with every problem of `scenario`, if there is any.
    fn finish(self, scenario: &Scenario) -> Result<()> {
        if self.0.is_empty() {
            return Ok(());
        }
        let n = self.0.len();
        bail!(
            "{}: {n} problem(s):\n  - {}",
            scenario.path.display(),
            self.0.join("\n  - ")
        );
    }
}

fn units_match(a: &ModelDescription, ua: &str, b: &ModelDescription, ub: &str) -> bool {
    if ua == ub {
        return true;
    }
    match (a.units.get(ua), b.units.get(ub)) {
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

/// Converts a TOML value to the typed value of `v`.
pub fn typed_value(md: &ModelDescription, v: &Variable, value: &Toml) -> Result<Scalar, String> {
    let got = value.type_str();
    match (v.ty, value) {
        (VarType::Real, Toml::Float(x)) => Ok(Scalar::Real(*x)),
        (VarType::Real, Toml::Integer(i)) => Ok(Scalar::Real(*i as f64)),
        (VarType::Integer, Toml::Integer(i)) => i32::try_from(*i)
            .map(Scalar::Integer)
            .map_err(|_| format!("{i} does not fit an fmi2Integer")),
        (VarType::Boolean, Toml::Boolean(b)) => Ok(Scalar::Boolean(*b)),
        (VarType::String, Toml::String(s)) => Ok(Scalar::String(s.clone())),
        (VarType::Enumeration, Toml::String(item)) => {
            let e = md
                .enum_type(v)
                .expect("checked when parsing the description");
            e.value_of(item).map(Scalar::Integer).ok_or_else(|| {
                format!(
                    "`{item}` is not an item of enumeration {} (items: {})",
                    e.name,
                    e.item_list()
                )
            })
        }
        (VarType::Enumeration, Toml::Integer(i)) => {
            let e = md
                .enum_type(v)
                .expect("checked when parsing the description");
            i32::try_from(*i)
                .ok()
                .filter(|i| e.item_of(*i).is_some())
                .map(Scalar::Integer)
                .ok_or_else(|| {
                    format!(
                        "{i} is not a value of enumeration {} (items: {})",
                        e.name,
                        e.item_list()
                    )
                })
        }
        (ty, _) => Err(format!(
            "`{}` is a {} variable, the value is a TOML {got}",
            v.name,
            ty.name()
        )),
    }
}

/// Expands a start-value key (`k`, `q`, `q[2]`, `q[1..3]`) with its value (scalar or array)
/// to (element name, scalar value) pairs.
fn expand_start(
    md: &ModelDescription,
    key: &str,
    value: &Toml,
) -> Result<Vec<(String, Toml)>, String> {
    let (base, elements) = split_elements(key)?;
    let names = crate::names::expand_name(base, elements, |n| md.has(n))?;
    match value {
        Toml::Array(items) => {
            if names.len() == 1 && names[0] == key {
                return Err(format!("`{key}` is a scalar; give one value, not an array"));
            }
            if items.len() != names.len() {
                return Err(format!(
                    "`{key}` has {} elements ({}..{}), the array has {} values",
                    names.len(),
                    names[0],
                    names[names.len() - 1],
                    items.len()
                ));
            }
            Ok(names.into_iter().zip(items.iter().cloned()).collect())
        }
        scalar if names.len() == 1 => Ok(vec![(names[0].clone(), scalar.clone())]),
        _ => Err(format!(
            "`{key}` has {} elements; give an array of {} values",
            names.len(),
            names.len()
        )),
    }
}

/// Builds the plan of `scenario` with `overrides` (`"instance.variable" = value`, from a
/// sweep) applied over the instances' start values, and `probes` (instance index in
/// `scenario.instances` = in `fmus`, variable name) read at every communication point for
/// the caller (see [`Plan::probes`]). Every step adds the problems it finds; the build fails
/// with all of them at the end.
pub fn build(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    overrides: &[(String, Toml)],
    probes: &[(usize, String)],
) -> Result<Plan> {
    let mut p = Problems::default();
    let mut warnings = Vec::new();
    let grid = time_grid(scenario, &mut p);
    if let Err(e) = output_name(scenario) {
        p.push(e);
    }
    let mut instances = instances(scenario, fmus, grid.step, &mut p, &mut warnings);
    let given_start = start_values(scenario, overrides, &mut instances, &mut p);
    let mut driven = Drivers::new();
    let links = connections(scenario, &mut instances, &mut driven, &mut p);
    let sources = sources(
        scenario,
        &mut instances,
        &mut driven,
        &given_start,
        grid.start,
        &mut p,
    );
    undriven_inputs(
        scenario,
        &instances,
        &driven,
        &given_start,
        &mut p,
        &mut warnings,
    );
    let columns = recorded_columns(scenario, &mut instances, &links, &sources, &mut p);
    let algorithm = match scenario.algorithm {
        AlgorithmKind::Jacobi => {
            if let Some((_, at)) = &scenario.order {
                warnings.push(format!(
                    "`order` ({at}): Jacobi steps every instance at once; the order is for \
                     Gauss-Seidel (`algorithm = \"gauss-seidel\"`, `check --independence`)"
                ));
            }
            Algorithm::Jacobi
        }
        AlgorithmKind::GaussSeidel => Algorithm::GaussSeidel {
            order: stepping_order(scenario, &instances, &links, &mut p),
        },
    };
    let (checks, checked) = checks(scenario, &instances, probes.len(), &grid, &mut p);
    let requested: Vec<(usize, String)> = probes.iter().cloned().chain(checked).collect();
    let probes = probe_slots(&requested, &mut instances, &mut p);
    p.finish(scenario)?;
    Ok(Plan {
        start: grid.start,
        stop: grid.stop,
        step: grid.step,
        steps: grid.steps,
        tolerance: scenario.tolerance,
        output: scenario.output.clone(),
        instances,
        links,
        sources,
        columns,
        algorithm,
        clock: scenario.clock,
        probes,
        checks,
        warnings,
    })
}

/// The inputs (and tunable parameters) driven so far, by instance and value reference, with
/// the key of what drives them (`connections[2]`, `sources[1]`).
type Drivers = HashMap<(usize, u32), String>;

/// The variables given a start value, by instance and value reference, with the key that
/// gave it (`instances[1] (`a`).start."k"`, `sweep."a.k"`).
type Given = HashMap<(usize, u32), String>;

struct Grid {
    start: f64,
    stop: f64,
    step: f64,
    steps: u64,
}

/// The most steps a run may have: up to 2^53 the step index `k` and `t_k = start + k * step`
/// are exact in f64 (beyond, the grid is not the one asked for). The output-size ceiling
/// (`run::Limits`) refuses far fewer steps than this for any run that records.
pub const MAX_STEPS: u64 = 1 << 53;

/// `start`, `stop`, `step`: finite times, a positive step and a whole number of steps, at
/// most [`MAX_STEPS`] (the conversion of (stop - start) / step to u64 is checked).
fn time_grid(scenario: &Scenario, p: &mut Problems) -> Grid {
    let file = scenario.path.display();
    let (start, stop, step) = (scenario.start, scenario.stop, scenario.step);
    let mut steps = 0;
    if !start.is_finite() || !stop.is_finite() {
        p.push(format!(
            "{file}: `start` = {start} and `stop` = {stop} must be finite numbers"
        ));
    } else if !(step > 0.0 && step.is_finite()) {
        p.push(format!("{file}: `step` = {step} must be a positive number"));
    } else if stop.partial_cmp(&start) != Some(std::cmp::Ordering::Greater) {
        p.push(format!(
            "{file}: `stop` = {stop} must be after `start` = {start}"
        ));
    } else {
        let n = ((stop - start) / step).round();
        if !(n.is_finite() && n <= MAX_STEPS as f64) {
            p.push(format!(
                "{file}: `stop` - `start` = {:e} is {n:e} steps of {step:e}, more than the \
                 {MAX_STEPS} (2^53) a run can have",
                stop - start
            ));
        } else if (start + n * step - stop).abs() > 1e-9 * step.max(stop.abs()) {
            p.push(format!(
                "{file}: `stop` - `start` = {} is not a whole number of steps of {step}",
                stop - start
            ));
        } else {
            // Finite, whole and in 0..=2^53: exact as u64.
            steps = n as u64;
        }
    }
    Grid {
        start,
        stop,
        step,
        steps,
    }
}

/// The files a run writes next to its results (`run.json`, `metrics.json`), and those a
/// sweep writes next to its runs (`summary.csv`, `sweep.json`, `runs/`): no `output` may
/// take their names.
pub const RUN_FILES: [&str; 2] = ["run.json", "metrics.json"];
pub const SWEEP_FILES: [&str; 3] = ["summary.csv", "sweep.json", "runs"];

/// `output`: a plain file name inside the output directory: not empty, no path separator
/// (`/`, `\`), no `:` (a drive on Windows), no `..`, at most 255 bytes, and none of the
/// run's own files ([`RUN_FILES`], and [`SWEEP_FILES`] when the scenario has a sweep;
/// compared ignoring case, for case-insensitive file systems). So no run writes outside
/// `--out` or over its own files.
pub fn output_name(scenario: &Scenario) -> Result<(), String> {
    let name = scenario.output.as_str();
    let at = scenario
        .output_at
        .clone()
        .unwrap_or_else(|| scenario.origin.display().to_string());
    let why = if name.is_empty() {
        Some("is empty".to_string())
    } else if name.contains(['/', '\\', ':', '\0']) {
        Some("contains a path separator (`/`, `\\`, `:` or NUL)".into())
    } else if name.contains("..") {
        Some("contains `..`".into())
    } else if name == "." {
        Some("is `.`, the output directory itself".into())
    } else if name.len() > 255 {
        Some(format!("is {} bytes long, more than 255", name.len()))
    } else {
        let own = RUN_FILES
            .iter()
            .chain(if scenario.sweep.is_some() {
                &SWEEP_FILES[..]
            } else {
                &[]
            })
            .find(|f| f.eq_ignore_ascii_case(name));
        own.map(|f| format!("is `{f}`, a file the run writes itself"))
    };
    match why {
        None => Ok(()),
        Some(why) => {
            let shown: String = name.chars().take(80).collect();
            Err(format!(
                "{at}: output = {shown:?} {why}; `output` is a file name inside --out, e.g. \"results.csv\""
            ))
        }
    }
}

/// `[[instances]]`: names (non-empty, no dot, unique), the step against each FMU's
/// DefaultExperiment, FMUs that can be instantiated only once per process.
fn instances(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    step: f64,
    p: &mut Problems,
    warnings: &mut Vec<String>,
) -> Vec<PlannedInstance> {
    let mut names = HashSet::new();
    let mut instances = Vec::new();
    for (i, (spec, fmu)) in scenario.instances.iter().zip(fmus).enumerate() {
        let key = format!("instances[{}] (`{}`)", i + 1, spec.name);
        if spec.name.is_empty() || spec.name.contains('.') {
            p.push(format!(
                "{key}: an instance name must be non-empty and contain no `.`"
            ));
        }
        if !names.insert(spec.name.clone()) {
            p.push(format!(
                "{key}: the instance name `{}` is used twice",
                spec.name
            ));
        }
        let md = &fmu.description;
        if let Some(s) = md.default_experiment.step
            && (s - step).abs() > 1e-12 * s.abs()
        {
            // DefaultExperiment's stepSize is the preferred step (FMI 2.0, section 2.2.5); an
            // FMU that cannot handle variable steps needs a constant one, which every step
            // of this master is.
            let why = if md.can_handle_variable_step {
                "it can handle variable communication step sizes"
            } else {
                "it cannot handle variable communication step sizes, and this master's step is constant"
            };
            let msg = format!(
                "{key}: `step` = {step} differs from the FMU's preferred step, DefaultExperiment \
                 stepSize = {s} ({why})"
            );
            if scenario.strict {
                p.push(format!("{msg}; an error with --strict"));
            } else {
                warnings.push(msg);
            }
        }
        instances.push(PlannedInstance {
            name: spec.name.clone(),
            fmu: fmu.clone(),
            starts: Vec::new(),
            reads: IoSet::default(),
            writes: IoSet::default(),
        });
    }
    if instances.is_empty() {
        p.push(format!("{}: no [[instances]]", scenario.path.display()));
    }
    for (i, inst) in instances.iter().enumerate() {
        let once = inst
            .fmu
            .description
            .can_be_instantiated_only_once_per_process;
        if once
            && instances[..i]
                .iter()
                .any(|o| Arc::ptr_eq(&o.fmu, &inst.fmu))
        {
            p.push(format!(
                "instances[{}] (`{}`): {} can be instantiated only once per process \
                 (canBeInstantiatedOnlyOncePerProcess), and another instance uses it",
                i + 1,
                inst.name,
                inst.fmu.path.display()
            ));
        }
    }
    instances
}

/// The start values: each instance's `start` table, then the sweep's `overrides` over them.
/// Returns the (instance, value reference) pairs that got one, with the key that gave it.
fn start_values(
    scenario: &Scenario,
    overrides: &[(String, Toml)],
    instances: &mut [PlannedInstance],
    p: &mut Problems,
) -> Given {
    let mut given = Given::new();
    for (i, spec) in scenario.instances.iter().enumerate() {
        if i >= instances.len() {
            break;
        }
        for (key, value) in flatten(&spec.start) {
            let what = format!("instances[{}] (`{}`).start.\"{key}\"", i + 1, spec.name);
            start_value(&mut instances[i], &mut given, i, &key, &value, &what, p);
        }
    }
    swept_start_values(overrides, instances, &mut given, p);
    given
}

/// The sweep's values (`"instance.variable" = value`) as start values, after the scenario's.
fn swept_start_values(
    overrides: &[(String, Toml)],
    instances: &mut [PlannedInstance],
    given: &mut Given,
    p: &mut Problems,
) {
    for (key, value) in overrides {
        let what = format!("sweep.\"{key}\"");
        match VarRef::parse(key) {
            Err(e) => p.push(format!("{what}: {e}")),
            Ok(r) => match find_instance(instances, &r.instance) {
                None => p.push(format!("{what}: no instance `{}`", r.instance)),
                Some(i) => {
                    let local = key.split_once('.').map(|x| x.1).unwrap_or_default();
                    start_value(&mut instances[i], given, i, local, value, &what, p);
                }
            },
        }
    }
}

/// The plans of a sweep's runs from the plan of one of them. A run's swept values enter its
/// plan only as start values ([`swept_start_values`]), and every other check of [`build`]
/// depends on their keys, not their values (which key gave a start value). So the plan of a
/// run with the template's keys, in the same order, is the template's with those start
/// values replaced, the same element of `starts` each, when its values are valid start
/// values. A run with other keys, or with a value [`swept_start_values`] refuses, is built
/// anew, and so is every run when the template's own run has no plan (so an error is always
/// [`build`]'s, every problem that value causes downstream included).
#[derive(Clone, Debug)]
pub struct Template<'a> {
    scenario: &'a Scenario,
    fmus: &'a [Arc<Fmu>],
    probes: &'a [(usize, String)],
    /// The template run's plan and its swept keys, when it has a plan.
    first: Option<(Plan, Vec<String>)>,
}

impl<'a> Template<'a> {
    /// The template of the run with `overrides` ([`build`]'s arguments).
    pub fn new(
        scenario: &'a Scenario,
        fmus: &'a [Arc<Fmu>],
        overrides: &[(String, Toml)],
        probes: &'a [(usize, String)],
    ) -> Template<'a> {
        let first = build(scenario, fmus, overrides, probes).ok().map(|plan| {
            let keys = overrides.iter().map(|(k, _)| k.clone()).collect();
            (plan, keys)
        });
        Template {
            scenario,
            fmus,
            probes,
            first,
        }
    }

    /// [`build`] of the run with `overrides`.
    pub fn build(&self, overrides: &[(String, Toml)]) -> Result<Plan> {
        self.replaced(overrides).map_or_else(
            || build(self.scenario, self.fmus, overrides, self.probes),
            Ok,
        )
    }

    /// The template's plan with the start values of `overrides`, when it has the template's
    /// keys and valid values.
    fn replaced(&self, overrides: &[(String, Toml)]) -> Option<Plan> {
        let (plan, keys) = self.first.as_ref()?;
        let same_keys =
            overrides.len() == keys.len() && overrides.iter().zip(keys).all(|((k, _), t)| k == t);
        if !same_keys {
            return None;
        }
        let mut plan = plan.clone();
        let mut p = Problems::default();
        swept_start_values(overrides, &mut plan.instances, &mut Given::new(), &mut p);
        p.0.is_empty().then_some(plan)
    }
}

/// One start-value key (`k`, `q[1..3]`, ...) of instance `i`: settable, well typed; a later
/// value for the same variable replaces an earlier one.
fn start_value(
    instance: &mut PlannedInstance,
    given: &mut Given,
    i: usize,
    key: &str,
    value: &Toml,
    what: &str,
    p: &mut Problems,
) {
    let md = &instance.fmu.description;
    let pairs = match expand_start(md, key, value) {
        Ok(x) => x,
        Err(e) => return p.push(format!("{what}: {e}")),
    };
    for (name, v) in pairs {
        let var = md.variable(&name).expect("expanded names exist");
        if let Err(why) = ModelDescription::settable_start(var) {
            p.push(format!(
                "{what}: `{name}` cannot be given a start value: {why}"
            ));
            continue;
        }
        match typed_value(md, var, &v) {
            Ok(value) => {
                given.insert((i, var.vr), what.to_string());
                let starts = &mut instance.starts;
                match starts.iter_mut().find(|s| s.vr == var.vr) {
                    Some(s) => s.value = value,
                    None => starts.push(StartValue {
                        name,
                        vr: var.vr,
                        value,
                    }),
                }
            }
            Err(e) => p.push(format!("{what}: {e}")),
        }
    }
}

/// `connections`: output -> input, element by element, with matching types, enumeration
/// items and units, each input driven once.
fn connections(
    scenario: &Scenario,
    instances: &mut [PlannedInstance],
    driven: &mut Drivers,
    p: &mut Problems,
) -> Vec<Link> {
    let mut links = Vec::new();
    for (c, conn) in scenario.connections.iter().enumerate() {
        let what = format!(
            "connections[{}] ({}) `{}`",
            c + 1,
            scenario.at(conn),
            conn.get_ref().trim()
        );
        let (from, to) = match parse_connection(conn.get_ref()) {
            Ok(x) => x,
            Err(e) => {
                p.push(format!("{what}: {e}"));
                continue;
            }
        };
        let (a, b) = match (resolve(instances, &from), resolve(instances, &to)) {
            (Ok(a), Ok(b)) => (a, b),
            (ra, rb) => {
                for e in [ra.err(), rb.err()].into_iter().flatten() {
                    p.push(format!("{what}: {e}"));
                }
                continue;
            }
        };
        let ((ia, va), (ib, vb)) = (a, b);
        if va.len() != vb.len() {
            p.push(format!(
                "{what}: the two sides have different lengths ({} and {} elements)",
                va.len(),
                vb.len()
            ));
            continue;
        }
        let (fa, fb) = (instances[ia].fmu.clone(), instances[ib].fmu.clone());
        let (mda, mdb) = (&fa.description, &fb.description);
        for (x, y) in va.iter().zip(&vb) {
            let (xn, yn) = (
                format!("{}.{}", from.instance, x.name),
                format!("{}.{}", to.instance, y.name),
            );
            if x.causality != Causality::Output {
                p.push(format!(
                    "{what}: `{xn}` is an {}, not an output (a connection goes output -> input)",
                    x.causality.name()
                ));
                continue;
            }
            if y.causality != Causality::Input {
                p.push(format!(
                    "{what}: `{yn}` is an {}, not an input (a connection goes output -> input)",
                    y.causality.name()
                ));
                continue;
            }
            if x.ty != y.ty {
                p.push(format!(
                    "{what}: type mismatch: `{xn}` is {}, `{yn}` is {}",
                    x.ty.name(),
                    y.ty.name()
                ));
                continue;
            }
            let Some(kind) = Kind::of(x.ty) else {
                p.push(format!(
                    "{what}: String variables cannot be connected (`{xn}`)"
                ));
                continue;
            };
            if x.ty == VarType::Enumeration {
                let (ea, eb) = (mda.enum_type(x).unwrap(), mdb.enum_type(y).unwrap());
                if ea.items != eb.items {
                    p.push(format!(
                        "{what}: enumeration mismatch: `{xn}` is {} ({}), `{yn}` is {} ({})",
                        ea.name,
                        ea.item_list(),
                        eb.name,
                        eb.item_list()
                    ));
                    continue;
                }
            }
            if let (Some(ua), Some(ub)) = (&x.unit, &y.unit)
                && !units_match(mda, ua, mdb, ub)
            {
                p.push(format!(
                    "{what}: unit mismatch: `{xn}` is in {ua}, `{yn}` is in {ub}"
                ));
                continue;
            }
            if let Some(prev) = driven.get(&(ib, y.vr)) {
                p.push(format!(
                    "{what}: the input `{yn}` is driven twice (also by {prev})"
                ));
                continue;
            }
            driven.insert((ib, y.vr), format!("connections[{}]", c + 1));
            let fi = instances[ia].reads.slot(kind, x.vr, &x.name);
            let ti = instances[ib].writes.slot(kind, y.vr, &y.name);
            links.push(Link {
                from: Slot {
                    instance: ia,
                    kind,
                    index: fi,
                },
                to: Slot {
                    instance: ib,
                    kind,
                    index: ti,
                },
                from_name: xn,
                to_name: yn,
            });
        }
    }
    links
}

/// What a source resolves to: the signal, its targets in the order of its values, and the
/// `relative_to` variables of a minimum-jerk source.
struct Resolved {
    signal: Signal,
    targets: Vec<(usize, Variable)>,
    relative_to: Vec<(usize, u32)>,
}

/// `sources`: each kind checked and resolved, its targets given write slots. A tunable
/// parameter driven by a source also gets the source's value at `t0` as its start value, so
/// that the FMU sees it during initialization as it sees an input's start value.
fn sources(
    scenario: &Scenario,
    instances: &mut [PlannedInstance],
    driven: &mut Drivers,
    given_start: &Given,
    t0: f64,
    p: &mut Problems,
) -> Vec<PlannedSource> {
    let mut sources = Vec::new();
    for (s, spec) in scenario.sources.iter().enumerate() {
        let cx = SourceCx {
            what: format!("sources[{}] ({})", s + 1, scenario.at(spec)),
            key: format!("sources[{}]", s + 1),
            instances,
            given_start,
        };
        let resolved = match spec.get_ref() {
            SourceSpec::MinimumJerk {
                position,
                velocity,
                acceleration,
                relative_to,
                waypoints,
            } => minimum_jerk_source(
                &cx,
                position,
                velocity.as_deref(),
                acceleration.as_deref(),
                relative_to.as_deref(),
                waypoints,
                driven,
                p,
            ),
            SourceSpec::Constant { target, value } => {
                constant_source(&cx, target, value, driven, p)
            }
            SourceSpec::Table {
                target,
                time,
                values,
                interpolation,
            } => table_source(&cx, target, time, values, *interpolation, driven, p),
        };
        let Some(r) = resolved else { continue };
        parameter_start_values(&r, instances, t0);
        let mut slots = Vec::new();
        let mut target_names = Vec::new();
        for (i, v) in &r.targets {
            let kind = Kind::of(v.ty).expect("strings rejected");
            let index = instances[*i].writes.slot(kind, v.vr, &v.name);
            slots.push(Slot {
                instance: *i,
                kind,
                index,
            });
            target_names.push(format!("{}.{}", instances[*i].name, v.name));
        }
        sources.push(PlannedSource {
            signal: r.signal,
            targets: slots,
            target_names,
            relative_to: r.relative_to,
        });
    }
    sources
}

/// The context of one source: its key for messages and the instances.
struct SourceCx<'a> {
    /// `sources[k] (file:line)`, prefixing messages.
    what: String,
    /// `sources[k]`, naming the driver of an input.
    key: String,
    instances: &'a [PlannedInstance],
    given_start: &'a Given,
}

/// `a` or `an` before `word`.
fn article(word: &str) -> &'static str {
    if word.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    }
}

/// Why a source cannot drive `v`, if it cannot: only inputs and tunable parameters can be
/// set at every communication point (FMI 2.0 section 4.2.4).
fn not_drivable(v: &Variable) -> Option<String> {
    match (v.causality, v.variability) {
        (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => None,
        (Causality::Parameter, var) => Some(format!(
            "{} {} parameter, settable only before initialization",
            article(var.name()),
            var.name()
        )),
        (c, _) => Some(format!("{} {}", article(c.name()), c.name())),
    }
}

/// The source's value at `t0` as the start value of each tunable parameter it drives.
fn parameter_start_values(r: &Resolved, instances: &mut [PlannedInstance], t0: f64) {
    let parameter = |v: &Variable| v.causality == Causality::Parameter;
    // A non-finite start time is a problem reported with the time grid.
    if !t0.is_finite() || !r.targets.iter().any(|(_, v)| parameter(v)) {
        return;
    }
    let width = r.signal.width();
    let (mut out, mut scratch) = (vec![0.0; width], vec![0.0; 3 * width]);
    r.signal.eval(t0, &mut out, &mut scratch);
    for ((i, v), x) in r.targets.iter().zip(out) {
        let value = match Kind::of(v.ty) {
            Some(_) if !parameter(v) => continue,
            Some(Kind::Real) => Scalar::Real(x),
            Some(Kind::Int) => Scalar::Integer(x as i32),
            Some(Kind::Bool) => Scalar::Boolean(x != 0.0),
            None => continue,
        };
        instances[*i].starts.push(StartValue {
            name: v.name.clone(),
            vr: v.vr,
            value,
        });
    }
}

/// Resolves the reference `text` of `field` to the targets of a source: inputs or tunable
/// parameters not yet driven, of a type the source produces (Real only with `real_only`;
/// never String); a driven parameter takes no start value (the source gives it one).
fn source_targets(
    cx: &SourceCx,
    field: &str,
    text: &str,
    real_only: bool,
    driven: &mut Drivers,
    p: &mut Problems,
) -> Option<Vec<(usize, Variable)>> {
    let what = &cx.what;
    let r = VarRef::parse(text)
        .map_err(|e| p.push(format!("{what}: {field}: {e}")))
        .ok()?;
    let (i, vars) = resolve(cx.instances, &r)
        .map_err(|e| p.push(format!("{what}: {field} = \"{text}\": {e}")))
        .ok()?;
    let mut ok = true;
    for v in &vars {
        let n = format!("{}.{}", r.instance, v.name);
        if let Some(why) = not_drivable(v) {
            p.push(format!(
                "{what}: {field}: `{n}` is {why}; a source drives inputs and tunable parameters"
            ));
            ok = false;
        } else if real_only && v.ty != VarType::Real {
            p.push(format!(
                "{what}: {field}: `{n}` is {}; this source produces Real values",
                v.ty.name()
            ));
            ok = false;
        } else if v.ty == VarType::String {
            p.push(format!(
                "{what}: {field}: `{n}` is a String; sources cannot drive strings"
            ));
            ok = false;
        } else if let Some(prev) = driven.get(&(i, v.vr)) {
            p.push(format!(
                "{what}: {field}: the {} `{n}` is driven twice (also by {prev})",
                v.causality.name()
            ));
            ok = false;
        } else if let Some(key) = cx.given_start.get(&(i, v.vr))
            && v.causality == Causality::Parameter
        {
            p.push(format!(
                "{what}: {field}: the tunable parameter `{n}` also has a start value ({key}); \
                 the source sets it from t_0 on, during initialization too: give one of the two"
            ));
            ok = false;
        } else {
            driven.insert((i, v.vr), cx.key.clone());
        }
    }
    ok.then(|| vars.into_iter().map(|v| (i, v)).collect())
}

/// `type = "minimum_jerk"`: position (and optional velocity and acceleration) targets of the
/// same length as the waypoints' poses, an optional `relative_to` of Reals of that length.
#[allow(clippy::too_many_arguments)]
fn minimum_jerk_source(
    cx: &SourceCx,
    position: &str,
    velocity: Option<&str>,
    acceleration: Option<&str>,
    relative_to: Option<&str>,
    waypoints: &[Waypoint],
    driven: &mut Drivers,
    p: &mut Problems,
) -> Option<Resolved> {
    let what = &cx.what;
    let pos = source_targets(cx, "position", position, true, driven, p);
    let vel = velocity.map(|v| source_targets(cx, "velocity", v, true, driven, p));
    let acc = acceleration.map(|v| source_targets(cx, "acceleration", v, true, driven, p));
    let pos = pos?;
    let n = pos.len();
    let mut bad = false;
    if let Some(rel) = relative_to {
        let all = pos.iter().chain(vel.iter().chain(&acc).flatten().flatten());
        for (i, v) in all.filter(|(_, v)| v.causality == Causality::Parameter) {
            p.push(format!(
                "{what}: relative_to = \"{rel}\": `{}.{}` is a parameter, whose value at t_0 is \
                 set before initialization, before the outputs it would be relative to exist",
                cx.instances[*i].name, v.name
            ));
            bad = true;
        }
    }
    for (field, t) in [("velocity", &vel), ("acceleration", &acc)] {
        match t {
            Some(None) => bad = true,
            Some(Some(t)) if t.len() != n => {
                p.push(format!(
                    "{what}: {field} has {} elements, position has {n}",
                    t.len()
                ));
                bad = true;
            }
            _ => {}
        }
    }
    let profile = MinimumJerk::new(
        waypoints.iter().map(|w| w.t).collect(),
        waypoints.iter().map(|w| w.pose.clone()).collect(),
    );
    let profile = match profile {
        Ok(pr) if pr.dim() != n => {
            p.push(format!(
                "{what}: waypoints have {} pose elements, position has {n}",
                pr.dim()
            ));
            return None;
        }
        Ok(pr) => pr,
        Err(e) => {
            p.push(format!("{what}: waypoints: {e}"));
            return None;
        }
    };
    let mut offsets = Vec::new();
    if let Some(rel) = relative_to {
        match VarRef::parse(rel).and_then(|r| resolve(cx.instances, &r)) {
            Err(e) => p.push(format!("{what}: relative_to = \"{rel}\": {e}")),
            Ok((_, vars)) if vars.len() != n => p.push(format!(
                "{what}: relative_to = \"{rel}\" has {} elements, position has {n}",
                vars.len()
            )),
            Ok((i, vars)) => {
                for v in vars {
                    if v.ty != VarType::Real {
                        p.push(format!("{what}: relative_to: `{}` is not a Real", v.name));
                    }
                    offsets.push((i, v.vr));
                }
            }
        }
    }
    if bad {
        return None;
    }
    let (velocity, acceleration) = (matches!(vel, Some(Some(_))), matches!(acc, Some(Some(_))));
    let mut targets = pos;
    targets.extend(vel.flatten().into_iter().flatten());
    targets.extend(acc.flatten().into_iter().flatten());
    Some(Resolved {
        signal: Signal::MinimumJerk {
            profile,
            velocity,
            acceleration,
        },
        targets,
        relative_to: offsets,
    })
}

/// `type = "constant"`: one value for every target element, or one per element, each of the
/// element's type.
fn constant_source(
    cx: &SourceCx,
    target: &str,
    value: &Toml,
    driven: &mut Drivers,
    p: &mut Problems,
) -> Option<Resolved> {
    let what = &cx.what;
    let t = source_targets(cx, "target", target, false, driven, p)?;
    let items: Vec<Toml> = match value {
        Toml::Array(a) if a.len() == t.len() => a.clone(),
        Toml::Array(a) => {
            p.push(format!(
                "{what}: value has {} elements, target has {}",
                a.len(),
                t.len()
            ));
            return None;
        }
        v => vec![v.clone(); t.len()],
    };
    let mut values = Vec::new();
    for ((i, v), item) in t.iter().zip(&items) {
        match typed_value(&cx.instances[*i].fmu.description, v, item) {
            Ok(Scalar::Real(x)) => values.push(x),
            Ok(Scalar::Integer(k)) => values.push(f64::from(k)),
            Ok(Scalar::Boolean(b)) => values.push(if b { 1.0 } else { 0.0 }),
            Ok(Scalar::String(_)) => unreachable!("strings rejected above"),
            Err(e) => p.push(format!("{what}: value: {e}")),
        }
    }
    Some(Resolved {
        signal: Signal::Constant(values),
        targets: t,
        relative_to: Vec::new(),
    })
}

/// `type = "table"`: increasing times, one number (or one array of target width) per time.
fn table_source(
    cx: &SourceCx,
    target: &str,
    time: &[f64],
    values: &[Toml],
    interpolation: Interpolation,
    driven: &mut Drivers,
    p: &mut Problems,
) -> Option<Resolved> {
    let what = &cx.what;
    let t = source_targets(cx, "target", target, true, driven, p)?;
    if time.is_empty() || time.len() != values.len() {
        p.push(format!(
            "{what}: `time` and `values` need the same, non-zero number of entries ({} and {})",
            time.len(),
            values.len()
        ));
        return None;
    }
    if let Some(k) = signals::first_not_increasing(time) {
        p.push(format!(
            "{what}: `time` must increase ({} then {})",
            time[k],
            time[k + 1]
        ));
        return None;
    }
    let mut rows = Vec::new();
    for (k, v) in values.iter().enumerate() {
        let row: Option<Vec<f64>> = match v {
            Toml::Array(a) => a
                .iter()
                .map(|x| x.as_float().or(x.as_integer().map(|i| i as f64)))
                .collect(),
            x => x
                .as_float()
                .or(x.as_integer().map(|i| i as f64))
                .map(|x| vec![x]),
        };
        match row {
            Some(r) if r.len() == t.len() => rows.push(r),
            Some(r) => p.push(format!(
                "{what}: values[{}] has {} numbers, target has {} elements",
                k + 1,
                r.len(),
                t.len()
            )),
            None => p.push(format!(
                "{what}: values[{}] is not a number or an array of numbers",
                k + 1
            )),
        }
    }
    if rows.len() != values.len() {
        return None;
    }
    match TableSignal::new(time.to_vec(), rows, interpolation) {
        Ok(table) => Some(Resolved {
            signal: Signal::Table(table),
            targets: t,
            relative_to: Vec::new(),
        }),
        Err(e) => {
            p.push(format!("{what}: {e}"));
            None
        }
    }
}

/// `undriven`: inputs the scenario leaves at their start values on purpose (each an input
/// that nothing drives). Any other input that no connection or source drives and that has no
/// start value is in one warning for the scenario: it keeps the FMU's start value.
fn undriven_inputs(
    scenario: &Scenario,
    instances: &[PlannedInstance],
    driven: &Drivers,
    given_start: &Given,
    p: &mut Problems,
    warnings: &mut Vec<String>,
) {
    let mut declared = HashSet::new();
    for (k, item) in scenario.undriven.iter().enumerate() {
        let what = format!(
            "undriven[{}] ({}) `{}`",
            k + 1,
            scenario.at(item),
            item.get_ref()
        );
        let (i, vars) = match VarRef::parse(item.get_ref()).and_then(|r| resolve(instances, &r)) {
            Ok(x) => x,
            Err(e) => {
                p.push(format!("{what}: {e}"));
                continue;
            }
        };
        for v in vars {
            let n = format!("{}.{}", instances[i].name, v.name);
            if v.causality != Causality::Input {
                let c = v.causality.name();
                p.push(format!(
                    "{what}: `{n}` is {} {c}, not an input (`undriven` lists inputs left at their start values)",
                    article(c)
                ));
            } else if let Some(by) = driven.get(&(i, v.vr)) {
                p.push(format!(
                    "{what}: the input `{n}` is driven by {by}; `undriven` lists inputs that no connection or source drives"
                ));
            } else {
                declared.insert((i, v.vr));
            }
        }
    }
    let mut free = Vec::new();
    for (i, inst) in instances.iter().enumerate() {
        let names: Vec<&str> = inst
            .fmu
            .description
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| (v, (i, v.vr)))
            .filter(|(_, key)| {
                !driven.contains_key(key)
                    && !given_start.contains_key(key)
                    && !declared.contains(key)
            })
            .map(|(v, _)| v.name.as_str())
            .collect();
        free.extend(
            compact(&names)
                .into_iter()
                .map(|n| format!("{}.{n}", inst.name)),
        );
    }
    if !free.is_empty() {
        warnings.push(format!(
            "{}: inputs driven by no connection or source, given no start value and not listed in \
             `undriven` keep the FMU's start value: {}",
            scenario.path.display(),
            free.join(", ")
        ));
    }
}

/// The results columns: `record` (or by default both ends of every connection), then every
/// source target; each variable once.
fn recorded_columns(
    scenario: &Scenario,
    instances: &mut [PlannedInstance],
    links: &[Link],
    sources: &[PlannedSource],
    p: &mut Problems,
) -> Vec<Column> {
    let mut columns: Vec<Column> = Vec::new();
    let mut seen = HashSet::new();
    let mut add = |columns: &mut Vec<Column>, name: String, side: Side, slot: Slot| {
        if seen.insert(name.clone()) {
            columns.push(Column { name, side, slot });
        }
    };
    match &scenario.record {
        None => {
            for l in links {
                add(&mut columns, l.from_name.clone(), Side::Read, l.from);
                add(&mut columns, l.to_name.clone(), Side::Write, l.to);
            }
        }
        Some(list) => {
            for (k, item) in list.iter().enumerate() {
                let what = format!(
                    "record[{}] ({}) `{}`",
                    k + 1,
                    scenario.at(item),
                    item.get_ref()
                );
                let (i, vars) =
                    match VarRef::parse(item.get_ref()).and_then(|r| resolve(instances, &r)) {
                        Ok(x) => x,
                        Err(e) => {
                            p.push(format!("{what}: {e}"));
                            continue;
                        }
                    };
                for v in vars {
                    let Some(kind) = Kind::of(v.ty) else {
                        p.push(format!(
                            "{what}: String variables cannot be recorded (`{}`)",
                            v.name
                        ));
                        continue;
                    };
                    let name = format!("{}.{}", instances[i].name, v.name);
                    let (side, index) = match instances[i].writes.position(kind, v.vr) {
                        Some(index) => (Side::Write, index),
                        None => (Side::Read, instances[i].reads.slot(kind, v.vr, &v.name)),
                    };
                    let slot = Slot {
                        instance: i,
                        kind,
                        index,
                    };
                    add(&mut columns, name, side, slot);
                }
            }
        }
    }
    for s in sources {
        for (name, slot) in s.target_names.iter().zip(&s.targets) {
            add(&mut columns, name.clone(), Side::Write, *slot);
        }
    }
    columns
}

/// The Gauss-Seidel order: the scenario's `order` (every instance once), or derived from the
/// connections: an instance steps after the instances it takes inputs from, and where
/// connections form a cycle (a controller and its plant) the first remaining instance of
/// the scenario goes first.
fn stepping_order(
    scenario: &Scenario,
    instances: &[PlannedInstance],
    links: &[Link],
    p: &mut Problems,
) -> Vec<usize> {
    let n = instances.len();
    if let Some((given, at)) = &scenario.order {
        let what = format!("`order` ({at})");
        let mut order = Vec::new();
        for name in given {
            match find_instance(instances, name) {
                Some(i) if order.contains(&i) => p.push(format!("{what}: `{name}` twice")),
                Some(i) => order.push(i),
                None => p.push(format!("{what}: no instance `{name}`")),
            }
        }
        let missing: Vec<&str> = (0..n)
            .filter(|i| !order.contains(i))
            .map(|i| instances[i].name.as_str())
            .collect();
        if !missing.is_empty() {
            p.push(format!(
                "{what}: every instance must be named once; missing: {}",
                missing.join(", ")
            ));
        }
        return order;
    }
    // Kahn's algorithm over "from -> to" instance edges, breaking cycles by scenario order.
    let mut inputs_from: Vec<HashSet<usize>> = vec![HashSet::new(); n];
    for l in links {
        if l.from.instance != l.to.instance {
            inputs_from[l.to.instance].insert(l.from.instance);
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut done = vec![false; n];
    while order.len() < n {
        let ready = (0..n).find(|&i| !done[i] && inputs_from[i].iter().all(|&j| done[j]));
        let next = ready.unwrap_or_else(|| (0..n).find(|&i| !done[i]).expect("one remains"));
        done[next] = true;
        order.push(next);
    }
    order
}

/// The scenario's checks, resolved: each variable check's variables become probes, numbered
/// from `first_probe`, returned as (instance, variable) for [`probe_slots`].
fn checks(
    scenario: &Scenario,
    instances: &[PlannedInstance],
    first_probe: usize,
    grid: &Grid,
    p: &mut Problems,
) -> (Vec<Check>, Vec<(usize, String)>) {
    let (mut out, mut probes) = (Vec::new(), Vec::new());
    if scenario.checks.len() > check::MAX_CHECKS {
        p.push(format!(
            "{} checks; at most {} are allowed",
            scenario.checks.len(),
            check::MAX_CHECKS
        ));
        return (out, probes);
    }
    let mut names = HashSet::new();
    for (k, (spec, at)) in scenario.checks.iter().enumerate() {
        let what = format!("checks[{}] ({at}) `{}`", k + 1, spec.name);
        let (condition, after, before, target) = match check::parse(spec) {
            Ok(x) => x,
            Err(e) => {
                p.push(format!("{what}: {e}"));
                continue;
            }
        };
        if !names.insert(spec.name.as_str()) {
            p.push(format!("{what}: `name`: another check has this name"));
            continue;
        }
        if after > grid.stop {
            p.push(format!(
                "{what}: `after` = {after} is past stop = {}",
                grid.stop
            ));
            continue;
        }
        let target = match (target, &spec.variable, &spec.reference) {
            (Some(metric), _, _) => metric,
            (None, _, Some(path)) => {
                // Relative to the file the check is written in (`at` is `file:line`).
                let file = at.rsplit_once(':').map_or(at.as_str(), |(f, _)| f);
                let dir = Path::new(file).parent().unwrap_or(Path::new(""));
                let reference = match check::read_reference(dir, path) {
                    Ok(r) => r,
                    Err(e) => {
                        p.push(format!("{what}: {e}"));
                        continue;
                    }
                };
                let mut variables = Vec::new();
                let mut bad = Vec::new();
                for column in &reference.names {
                    match VarRef::parse(column).and_then(|r| resolve(instances, &r)) {
                        Ok((i, vars)) if vars.len() == 1 => {
                            variables.push((column.clone(), first_probe + probes.len()));
                            probes.push((i, vars[0].name.clone()));
                        }
                        Ok(_) => bad.push(format!("`{column}` names several variables")),
                        Err(e) => bad.push(e),
                    }
                }
                if !bad.is_empty() {
                    p.push(format!(
                        "{what}: `reference` {path}: its columns must be `instance.variable` of this scenario: {}",
                        bad.join("; ")
                    ));
                    continue;
                }
                check::Target::Reference {
                    path: path.clone(),
                    reference: Arc::new(reference),
                    variables,
                }
            }
            (None, Some(variable), None) => {
                let resolved = VarRef::parse(variable).and_then(|r| resolve(instances, &r));
                let (i, vars) = match resolved {
                    Ok(x) => x,
                    Err(e) => {
                        p.push(format!("{what}: `variable`: {e}"));
                        continue;
                    }
                };
                let mut targets = Vec::new();
                for v in vars {
                    targets.push((
                        format!("{}.{}", instances[i].name, v.name),
                        first_probe + probes.len(),
                    ));
                    probes.push((i, v.name));
                }
                check::Target::Variables(targets)
            }
            (None, None, None) => {
                unreachable!("check::parse requires a variable, a metric or a reference")
            }
        };
        out.push(Check {
            name: spec.name.clone(),
            at: at.clone(),
            target,
            condition,
            after,
            before,
        });
    }
    (out, probes)
}

/// The probes as read slots named `instance.variable`: existing, non-String variables of
/// existing instances.
fn probe_slots(
    requested: &[(usize, String)],
    instances: &mut [PlannedInstance],
    p: &mut Problems,
) -> Vec<(String, Slot)> {
    let mut probes = Vec::new();
    for (k, (i, name)) in requested.iter().enumerate() {
        let what = format!("probes[{}] (instance {i}, `{name}`)", k + 1);
        let n = instances.len();
        let Some(inst) = instances.get_mut(*i) else {
            p.push(format!(
                "{what}: no instance {i}; the scenario has {n} (a probe names an instance by its index from 0)"
            ));
            continue;
        };
        let fmu = inst.fmu.clone();
        let Some(v) = fmu.description.variable(name) else {
            p.push(format!(
                "{what}: no variable `{name}` in instance `{}`",
                inst.name
            ));
            continue;
        };
        let Some(kind) = Kind::of(v.ty) else {
            p.push(format!(
                "{what}: `{}.{name}` is a String; probes read Real, Integer, Enumeration and Boolean variables",
                inst.name
            ));
            continue;
        };
        let index = inst.reads.slot(kind, v.vr, &v.name);
        probes.push((
            format!("{}.{name}", inst.name),
            Slot {
                instance: *i,
                kind,
                index,
            },
        ));
    }
    probes
}
