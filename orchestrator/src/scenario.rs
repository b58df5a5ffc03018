//! The scenario file (TOML): what to co-simulate. The schema is documented in the crate's
//! README.md ("Scenario files"); this module only reads it (serde) and keeps the source text
//! so that errors can name lines. A variant file (`extends = "base.toml"`, [`Variant`])
//! starts from another scenario and changes its times, start values, record list or sweep.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Deserialize;
use toml::Spanned;

use crate::check::CheckSpec;

/// A scenario as written (names not yet resolved against the FMUs).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Free text, copied nowhere; for the reader of the file.
    #[serde(default)]
    pub description: String,
    /// Start time (s).
    #[serde(default)]
    pub start: f64,
    /// Stop time (s); (stop - start) must be a whole number of steps.
    pub stop: f64,
    /// Fixed communication step (s).
    pub step: f64,
    /// `tolerance` of fmi2SetupExperiment (omitted when absent).
    #[serde(default)]
    pub tolerance: Option<f64>,
    /// The co-simulation algorithm (`cosim --algorithm` overrides it).
    #[serde(default)]
    pub algorithm: AlgorithmKind,
    /// `order` as read from this file; [`Scenario::order`] holds it with its line.
    #[serde(default, rename = "order")]
    written_order: Option<Spanned<Vec<String>>>,
    /// Gauss-Seidel: the instances in the order they step (default: derived from the
    /// connections, see [`crate::plan::Algorithm`]), and where it was given (`file:line`,
    /// or `--order`).
    #[serde(skip)]
    pub order: Option<(Vec<String>, String)>,
    /// File name of the results inside the output directory.
    #[serde(default = "default_output")]
    pub output: String,
    pub instances: Vec<InstanceSpec>,
    #[serde(default)]
    pub connections: Vec<Spanned<String>>,
    #[serde(default)]
    pub sources: Vec<Spanned<SourceSpec>>,
    /// Recorded variables (default: every connected variable and every source-driven variable).
    /// Source-driven inputs are always recorded.
    #[serde(default)]
    pub record: Option<Vec<Spanned<String>>>,
    /// Inputs left at their start values on purpose (`instance.variable[range]`), so that
    /// validation does not warn about them; each must be an input that nothing drives.
    #[serde(default)]
    pub undriven: Vec<Spanned<String>>,
    /// `"instance.variable" = [v1, v2, ...]`: the Cartesian product is the batch.
    #[serde(default)]
    pub sweep: Option<toml::Table>,
    /// `[[checks]]` as read from this file; [`Scenario::checks`] holds them with their lines.
    #[serde(default, rename = "checks")]
    written_checks: Vec<Spanned<CheckSpec>>,
    /// What must hold after the run ([`crate::check`]), each with the `file:line` it was
    /// written at (a variant's checks follow the base's).
    #[serde(skip)]
    pub checks: Vec<(CheckSpec, String)>,
    /// Where the file with the instances, connections and sources was read from, and its
    /// text (for line numbers; FMU paths are relative to it).
    #[serde(skip)]
    pub path: PathBuf,
    #[serde(skip)]
    pub text: String,
    /// The file the user named: `path` itself, or a variant that extends it.
    #[serde(skip)]
    pub origin: PathBuf,
    /// `cosim --fmu-dir`: load each FMU from this folder by its file name instead of from its
    /// path relative to the scenario.
    #[serde(skip)]
    pub fmu_dir: Option<PathBuf>,
    /// `cosim --strict`: a step other than an FMU's DefaultExperiment stepSize is an error,
    /// not a warning.
    #[serde(skip)]
    pub strict: bool,
    /// `cosim --clock`: how the master computes its communication points.
    #[serde(skip)]
    pub clock: crate::clock::MasterClock,
    /// `file:line` of the `output` key that set [`Scenario::output`] (the variant's, when a
    /// variant sets it); `None` when it is the default.
    #[serde(skip)]
    pub output_at: Option<String>,
    /// An imported archive's unpacked files (its FMUs, reference CSVs), kept while the
    /// scenario lives and removed with its last clone ([`crate::ssp::import`]).
    #[serde(skip)]
    pub resources: Option<std::sync::Arc<tempfile::TempDir>>,
}

/// Only the `output` key of a file, with its span (for [`Scenario::output_at`]).
#[derive(Deserialize)]
struct OutputKey {
    #[serde(default)]
    output: Option<Spanned<String>>,
}

/// `file:line` of the `output` key of `text`, if it has one.
fn output_at(text: &str, path: &Path) -> Option<String> {
    let key: OutputKey = toml::from_str(text).ok()?;
    let start = key.output?.span().start;
    Some(format!("{}:{}", path.display(), line_of(text, start)))
}

/// The line (from 1) of a byte offset of `text`.
fn line_of(text: &str, offset: usize) -> usize {
    // Bytes, not chars: a newline byte is always a newline (UTF-8), and the byte count
    // vectorizes (every plan of a sweep names the lines of its connections and sources).
    let before = &text.as_bytes()[..offset.min(text.len())];
    before.iter().filter(|&&b| b == b'\n').count() + 1
}

/// Each check with the `file:line` of its span in `text`.
fn located(checks: &[Spanned<CheckSpec>], text: &str, path: &Path) -> Vec<(CheckSpec, String)> {
    checks
        .iter()
        .map(|c| {
            let line = line_of(text, c.span().start);
            (c.get_ref().clone(), format!("{}:{line}", path.display()))
        })
        .collect()
}

/// A variant of a scenario: `extends` names the base file (relative to the variant); every
/// other key, when present, replaces or amends the base's (connections, sources, the record
/// list and `undriven` are the base's; `checks` are added to the base's).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Variant {
    #[serde(default)]
    pub extends: String,
    #[serde(default)]
    pub description: Option<String>,
    #[serde(default)]
    pub start: Option<f64>,
    #[serde(default)]
    pub stop: Option<f64>,
    #[serde(default)]
    pub step: Option<f64>,
    #[serde(default)]
    pub output: Option<String>,
    /// `[set.<instance>]`: start values merged over that instance's (same key syntax).
    #[serde(default)]
    pub set: toml::Table,
    /// Replaces the base's sweep (an empty table removes it).
    #[serde(default)]
    pub sweep: Option<toml::Table>,
    /// Checks added to the base's (their lines are the variant's).
    #[serde(default)]
    pub checks: Vec<Spanned<CheckSpec>>,
}

/// How the instances step and exchange values ([`crate::plan::Algorithm`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum AlgorithmKind {
    #[default]
    Jacobi,
    GaussSeidel,
}

fn default_output() -> String {
    "results.csv".into()
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InstanceSpec {
    pub name: String,
    /// Path of the .fmu, relative to the scenario file.
    pub fmu: String,
    /// Start values by variable name (nested tables are flattened with dots, so
    /// `solver.method = "exact"` and `"solver.method" = "exact"` are the same).
    #[serde(default)]
    pub start: toml::Table,
}

/// A signal source for inputs that no FMU drives.
#[derive(Clone, Debug, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SourceSpec {
    /// Quintic minimum-jerk segments between waypoints (zero velocity and acceleration at each
    /// waypoint), producing position and optionally velocity and acceleration.
    MinimumJerk {
        position: String,
        #[serde(default)]
        velocity: Option<String>,
        #[serde(default)]
        acceleration: Option<String>,
        /// Waypoints are offsets from the value of this output read right after
        /// initialization (the t0 exchange); absent: absolute.
        #[serde(default)]
        relative_to: Option<String>,
        waypoints: Vec<Waypoint>,
    },
    /// A constant value (scalar for every element, or one value per element).
    Constant { target: String, value: toml::Value },
    /// Piecewise-linear (`linear`) or zero-order-hold (`hold`) table over time; held
    /// constant before the first and after the last time.
    Table {
        target: String,
        time: Vec<f64>,
        /// One value per time: a number (one target element) or an array (one per element).
        values: Vec<toml::Value>,
        #[serde(default)]
        interpolation: Interpolation,
    },
}

/// `interpolation = "linear" | "hold"` of a table source (the `signals` crate's type).
pub use signals::Interpolation;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Waypoint {
    pub t: f64,
    pub pose: Vec<f64>,
}

/// How many `extends` a chain may have (a cycle is an error, not a hang).
const MAX_EXTENDS: usize = 8;

impl Scenario {
    /// Parses a scenario (a variant's base is read from disk, relative to `path`).
    pub fn from_str(text: &str, path: &Path) -> Result<Scenario> {
        Scenario::parse(text, path, 0)
    }

    fn parse(text: &str, path: &Path, depth: usize) -> Result<Scenario> {
        let invalid = || format!("{}: not a valid scenario", path.display());
        let table: toml::Table = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(invalid)?;
        if table.contains_key("extends") {
            let variant: Variant = toml::from_str(text)
                .map_err(|e| anyhow::anyhow!("{e}"))
                .with_context(invalid)?;
            if depth >= MAX_EXTENDS {
                anyhow::bail!(
                    "{}: more than {MAX_EXTENDS} nested `extends` (a cycle?)",
                    path.display()
                );
            }
            let base_path = path
                .parent()
                .unwrap_or(Path::new(""))
                .join(&variant.extends);
            let base_text = std::fs::read_to_string(&base_path).with_context(|| {
                format!(
                    "{}: `extends`: cannot read {}",
                    path.display(),
                    base_path.display()
                )
            })?;
            let mut s = Scenario::parse(&base_text, &base_path, depth + 1)
                .with_context(|| format!("{}: in the scenario it extends", path.display()))?;
            s.apply(&variant)
                .with_context(|| format!("{}: `set`", path.display()))?;
            s.checks.extend(located(&variant.checks, text, path));
            if variant.output.is_some() {
                s.output_at = output_at(text, path);
            }
            s.origin = path.to_path_buf();
            return Ok(s);
        }
        let mut s: Scenario = toml::from_str(text)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(invalid)?;
        s.path = path.to_path_buf();
        s.origin = path.to_path_buf();
        s.text = text.to_string();
        s.output_at = output_at(text, path);
        s.checks = located(&s.written_checks, text, path);
        s.order = s.written_order.as_ref().map(|o| {
            let at = format!("{}:{}", path.display(), line_of(text, o.span().start));
            (o.get_ref().clone(), at)
        });
        Ok(s)
    }

    /// A scenario that an importer of another format fills in ([`crate::ssp::import`]):
    /// every key at its default, no instances, `path` and `text` the file whose lines errors
    /// name, `origin` the file the user named.
    pub fn imported(path: PathBuf, text: String, origin: PathBuf) -> Result<Scenario> {
        let mut s: Scenario = toml::from_str("stop = 0.0\nstep = 0.0\ninstances = []\n")
            .map_err(|e| anyhow::anyhow!("{e}"))
            .context("the empty scenario")?;
        s.path = path;
        s.text = text;
        s.origin = origin;
        Ok(s)
    }

    pub fn load(path: &Path) -> Result<Scenario> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read scenario {}", path.display()))?;
        Scenario::from_str(&text, path)
    }

    /// Applies a variant's changes (its `extends` is ignored here).
    pub fn apply(&mut self, v: &Variant) -> Result<()> {
        if let Some(d) = &v.description {
            self.description.clone_from(d);
        }
        self.start = v.start.unwrap_or(self.start);
        self.stop = v.stop.unwrap_or(self.stop);
        self.step = v.step.unwrap_or(self.step);
        if let Some(o) = &v.output {
            self.output.clone_from(o);
        }
        for (name, values) in &v.set {
            let Some(inst) = self.instances.iter_mut().find(|i| &i.name == name) else {
                anyhow::bail!("set.{name}: no instance `{name}`");
            };
            let toml::Value::Table(values) = values else {
                anyhow::bail!("set.{name} must be a table of start values");
            };
            for (key, value) in flatten(values) {
                // Replace any spelling of the same key (nested or dotted) in the base.
                let base = std::mem::take(&mut inst.start);
                inst.start = flatten(&base)
                    .into_iter()
                    .filter(|(k, _)| *k != key)
                    .collect();
                inst.start.insert(key, value);
            }
        }
        if let Some(sw) = &v.sweep {
            self.sweep = (!sw.is_empty()).then(|| sw.clone());
        }
        Ok(())
    }

    /// Where the FMU of an instance is read from: its `fmu` path relative to the scenario, or
    /// its file name in `fmu_dir`.
    pub fn fmu_path(&self, inst: &InstanceSpec) -> PathBuf {
        match &self.fmu_dir {
            Some(dir) => dir.join(Path::new(&inst.fmu).file_name().unwrap_or_default()),
            None => self.base_dir().join(&inst.fmu),
        }
    }

    /// The directory FMU paths are relative to.
    pub fn base_dir(&self) -> PathBuf {
        self.path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default()
    }

    /// `line N` of a byte offset.
    pub fn line(&self, offset: usize) -> usize {
        line_of(&self.text, offset)
    }

    /// `file:line` of a span, for error messages.
    pub fn at<T>(&self, s: &Spanned<T>) -> String {
        format!("{}:{}", self.path.display(), self.line(s.span().start))
    }
}

/// Flattens nested tables with dotted keys: `{solver = {method = "x"}}` -> `"solver.method" = "x"`.
pub fn flatten(table: &toml::Table) -> Vec<(String, toml::Value)> {
    let mut out = Vec::new();
    fn walk(prefix: &str, t: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
        for (k, v) in t {
            let key = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                toml::Value::Table(inner) => walk(&key, inner, out),
                other => out.push((key, other.clone())),
            }
        }
    }
    walk("", table, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"
start = 0
stop = 1.0
step = 0.001
connections = []

[[instances]]
name = "a"
fmu = "A.fmu"
start = { k = 2, mode = "euler", solver.method = "exact", "q[2]" = 1.5, v = [1, 2, 3] }

[[instances]]
name = "b"
fmu = "../B.fmu"

[[sources]]
type = "minimum_jerk"
position = "a.r[1..6]"
relative_to = "b.x[1..6]"
waypoints = [ { t = 0, pose = [0, 0, 0, 0, 0, 0] }, { t = 1, pose = [0, 0, -0.1, 0, 0, 0] } ]

[[sources]]
type = "table"
target = "a.u"
time = [0, 1]
values = [0, 1]
interpolation = "hold"

[sweep]
"a.k" = [1, 2]
"#;

    #[test]
    fn parses_and_flattens() {
        let s = Scenario::from_str(TEXT, Path::new("/x/s.toml")).unwrap();
        assert_eq!(s.instances.len(), 2);
        assert_eq!(s.output, "results.csv");
        let keys: Vec<String> = flatten(&s.instances[0].start)
            .into_iter()
            .map(|(k, _)| k)
            .collect();
        assert_eq!(keys, ["k", "mode", "solver.method", "q[2]", "v"]);
        assert!(matches!(
            s.sources[0].get_ref(),
            SourceSpec::MinimumJerk { .. }
        ));
        assert_eq!(s.line(s.sources[1].span().start), 22);
        assert_eq!(s.base_dir(), PathBuf::from("/x"));
    }

    #[test]
    fn toml_errors_name_the_line() {
        let e = Scenario::from_str("stop = 1\nstep = 0.1\nstart = [\n", Path::new("s.toml"))
            .unwrap_err();
        let msg = format!("{e:#}");
        assert!(msg.contains("line 3") || msg.contains("3 |"), "{msg}");
        let e = Scenario::from_str(
            "stop = 1\nstep = 0.1\nbogus = 1\ninstances = []\n",
            Path::new("s.toml"),
        )
        .unwrap_err();
        let msg = format!("{e:#}");
        assert!(msg.contains("bogus") && msg.contains("line 3"), "{msg}");
    }

    /// A variant takes the base's instances, connections and sources (line numbers stay the
    /// base's), merges its start values over the base's whatever the key spelling, and
    /// replaces times and sweep; a missing base, an unknown instance and a cycle are errors
    /// naming the file.
    #[test]
    fn variants_extend_a_base_scenario() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("base.toml"), TEXT).unwrap();
        let variant = r#"
extends = "base.toml"
stop = 2.0
[set.a]
solver = { method = "rk4" }
"k" = 5
[sweep]
"a.mode" = ["x", "y"]
"#;
        let path = dir.path().join("v.toml");
        std::fs::write(&path, variant).unwrap();
        let s = Scenario::load(&path).unwrap();
        assert_eq!((s.stop, s.step), (2.0, 0.001));
        assert_eq!(s.origin, path);
        assert_eq!(s.path, dir.path().join("base.toml"));
        assert_eq!(s.line(s.sources[1].span().start), 22);
        let start = flatten(&s.instances[0].start);
        let get = |k: &str| {
            start
                .iter()
                .find(|(key, _)| key == k)
                .map(|(_, v)| v.clone())
        };
        assert_eq!(get("solver.method"), Some(toml::Value::from("rk4")));
        assert_eq!(get("k"), Some(toml::Value::from(5)));
        assert_eq!(get("mode"), Some(toml::Value::from("euler")));
        assert_eq!(
            start.iter().filter(|(k, _)| k == "solver.method").count(),
            1
        );
        let sweep = flatten(s.sweep.as_ref().unwrap());
        assert_eq!(sweep.len(), 1);
        assert_eq!(sweep[0].0, "a.mode");

        let bad = |text: &str| {
            let p = dir.path().join("bad.toml");
            std::fs::write(&p, text).unwrap();
            format!("{:#}", Scenario::load(&p).unwrap_err())
        };
        let e = bad("extends = \"nope.toml\"\n");
        assert!(e.contains("bad.toml") && e.contains("nope.toml"), "{e}");
        let e = bad("extends = \"base.toml\"\n[set.zz]\nk = 1\n");
        assert!(e.contains("no instance `zz`"), "{e}");
        let e = bad("extends = \"bad.toml\"\n");
        assert!(e.contains("nested `extends`"), "{e}");
        let e = bad("extends = \"base.toml\"\nconnections = []\n");
        assert!(e.contains("connections"), "{e}");
    }
}
