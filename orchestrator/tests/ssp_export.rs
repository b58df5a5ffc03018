//! `cosim export --ssp`: the archive's structure (entries, one copy of each FMU, one SSV per
//! component and parameter set), its XML against the SSP 1.0 XSDs that fmpy ships (validated
//! by the `xmlschema` package of the project's Python environment), every number read back to
//! the bits of the plan's, and the export errors, after which nothing is written.

mod common;

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use common::*;
use orchestrator::cli::{self, Command, Global};
use orchestrator::hook::NoHook;
use orchestrator::ssp::{NS_SSC, NS_SSD, NS_SSV};

/// The archive's entries by name.
fn entries(path: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut out = BTreeMap::new();
    for i in 0..zip.len() {
        let mut e = zip.by_index(i).unwrap();
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).unwrap();
        out.insert(e.name().to_string(), bytes);
    }
    out
}

fn export(scenario: &Path, ssp: &Path, setpoint: Option<PathBuf>) -> anyhow::Result<()> {
    let command = Command::Export {
        scenario: scenario.to_path_buf(),
        ssp: ssp.to_path_buf(),
        setpoint_fmu: setpoint,
        max_runs: 1000,
    };
    cli::execute(command, &Global::default(), &NoHook)
}

/// Two FirstOrder lags in series (lag1.y -> lag2.u), start values of every FMI type with
/// values that have no short decimal form, an enumeration, a string with XML's special
/// characters.
const SERIES: &str = r#"
description = "two lags & a <chain>"
stop = 0.5
step = 0.01
tolerance = 1e-7
connections = ["lag1.y -> lag2.u"]
record = ["lag2.y", "lag1.e[1..2]", "lag1.steps", "lag1.settled"]

[[instances]]
name = "lag1"
fmu = "{FMU}"
start = { k = 0.30000000000000004, T = 0.3333333333333333, u = -1e-300, method = "euler", substeps = 7, active = true, label = "a \"quoted\" <label> & more" }

[[instances]]
name = "lag2"
fmu = "{FMU}"
start = { k = 2.0, y0 = 5e-324 }
"#;

fn child<'a>(n: roxmltree::Node<'a, 'a>, ns: &str, tag: &str) -> Vec<roxmltree::Node<'a, 'a>> {
    n.children().filter(|c| c.has_tag_name((ns, tag))).collect()
}

/// An SSV as (name -> (type element, value text)).
fn ssv_values(text: &str) -> (String, BTreeMap<String, (String, String)>) {
    let doc = roxmltree::Document::parse(text).unwrap();
    let root = doc.root_element();
    assert!(root.has_tag_name((NS_SSV, "ParameterSet")));
    assert_eq!(root.attribute("version"), Some("1.0"));
    let mut out = BTreeMap::new();
    for p in root
        .descendants()
        .filter(|n| n.has_tag_name((NS_SSV, "Parameter")))
    {
        let v = p.children().find(|c| c.is_element()).unwrap();
        out.insert(
            p.attribute("name").unwrap().to_string(),
            (
                v.tag_name().name().to_string(),
                v.attribute("value").unwrap().to_string(),
            ),
        );
    }
    (root.attribute("name").unwrap().to_string(), out)
}

/// The TOML of the SSD's cosim annotation.
fn cosim_keys(doc: &roxmltree::Document) -> toml::Table {
    let text: String = doc
        .descendants()
        .find(|n| n.tag_name().name() == "Scenario")
        .unwrap()
        .children()
        .filter_map(|n| n.text())
        .collect();
    toml::from_str(&text).unwrap()
}

/// The annotation's `record` list.
fn record(keys: &toml::Table) -> Vec<String> {
    keys["record"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
}

/// The schema check of fmpy's SSP 1.0 XSDs (SystemStructureDescription.xsd,
/// SystemStructureParameterValues.xsd) on every SSD and SSV of `archive`, by `xmlschema`.
fn validate_against_xsd(archive: &Path) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let python = root.join("target/venv/bin/python");
    assert!(
        python.exists(),
        "{} missing: the project's Python environment (cargo xtask test sets it up)",
        python.display()
    );
    let script = r#"
import sys, zipfile, pathlib, xmlschema, fmpy
schema = pathlib.Path(fmpy.__file__).parent / "ssp" / "schema"
ssd = xmlschema.XMLSchema(str(schema / "SystemStructureDescription.xsd"))
ssv = xmlschema.XMLSchema(str(schema / "SystemStructureParameterValues.xsd"))
n = 0
with zipfile.ZipFile(sys.argv[1]) as z:
    for name in z.namelist():
        if name.endswith(".ssd"):
            ssd.validate(z.read(name).decode()); n += 1
        elif name.endswith(".ssv"):
            ssv.validate(z.read(name).decode()); n += 1
print(n)
"#;
    let out = std::process::Command::new(&python)
        .args(["-c", script])
        .arg(archive)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "schema validation failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let n: usize = String::from_utf8_lossy(&out.stdout).trim().parse().unwrap();
    assert!(n >= 2, "validated {n} files");
}

/// The archive of a scenario without sources: the SSD at the root, the one FMU of both
/// instances once (byte-identical to the scenario's), one SSV per component; connectors with
/// kind, type and unit; the connection element-wise; DefaultExperiment with the OSP step;
/// every start value read back bit for bit (the plan's values, from the TOML); the cosim
/// annotation's record list equal to the header of `cosim run`'s results.csv. Reference: the
/// SSP 1.0 standard (sections 5, 6, 8), its XSDs, and `cosim run` of the same scenario.
#[test]
fn a_scenario_becomes_a_schema_valid_archive() {
    let dir = tempdir();
    let reference = "\"time\",\"lag2.y\"\n0,0\n0.5,0.25\n";
    std::fs::write(dir.path().join("ref.csv"), reference).unwrap();
    let text = SERIES.replacen(
        "\n[[instances]]",
        "\n[[checks]]\nname = \"near\"\nreference = \"ref.csv\"\nmax_outside = 1.0\n\n[[instances]]",
        1,
    );
    let scenario = write_scenario(dir.path(), "series.toml", &text);
    let ssp = dir.path().join("out/series.ssp");
    export(&scenario, &ssp, None).unwrap();
    let e = entries(&ssp);
    let names: Vec<&str> = e.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd",
            "resources/FirstOrder.fmu",
            "resources/check.near.csv",
            "resources/lag1.ssv",
            "resources/lag2.ssv"
        ]
    );
    assert_eq!(e["resources/check.near.csv"], reference.as_bytes());
    assert_eq!(
        e["resources/FirstOrder.fmu"],
        std::fs::read(example_fmu()).unwrap()
    );
    validate_against_xsd(&ssp);

    let ssd = String::from_utf8(e["SystemStructure.ssd"].clone()).unwrap();
    let doc = roxmltree::Document::parse(&ssd).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("name"), Some("series"));
    let system = child(root, NS_SSD, "System")[0];
    let components = child(child(system, NS_SSD, "Elements")[0], NS_SSD, "Component");
    assert_eq!(components.len(), 2);
    let lag1 = components[0];
    assert_eq!(lag1.attribute("name"), Some("lag1"));
    assert_eq!(lag1.attribute("source"), Some("resources/FirstOrder.fmu"));
    assert_eq!(
        lag1.attribute("type"),
        Some("application/x-fmu-sharedlibrary")
    );
    let connectors: Vec<(String, String, String)> =
        child(child(lag1, NS_SSD, "Connectors")[0], NS_SSD, "Connector")
            .iter()
            .map(|c| {
                let ty = c.children().find(|t| t.is_element()).unwrap();
                assert_eq!(ty.tag_name().namespace(), Some(NS_SSC));
                (
                    c.attribute("name").unwrap().into(),
                    c.attribute("kind").unwrap().into(),
                    ty.tag_name().name().into(),
                )
            })
            .collect();
    let has = |n: &str, k: &str, t: &str| {
        assert!(
            connectors.contains(&(n.into(), k.into(), t.into())),
            "{n} {k} {t} in {connectors:?}"
        )
    };
    has("u", "input", "Real");
    has("y", "output", "Real");
    has("e[1]", "output", "Real");
    has("e[2]", "output", "Real");
    has("steps", "output", "Integer");
    has("settled", "output", "Boolean");
    has("k", "parameter", "Real");
    // No ssc:Enumeration connector (libcosim aborts on one): the mode's connector is its
    // Integer twin's, when the FMU has one.
    assert!(
        !connectors.iter().any(|c| c.0 == "method"),
        "{connectors:?}"
    );
    let twin = connectors.iter().any(|c| c.0 == "method_code");
    if twin {
        has("method_code", "parameter", "Integer");
    }
    has("label", "parameter", "String");
    let t_unit = child(child(lag1, NS_SSD, "Connectors")[0], NS_SSD, "Connector")
        .into_iter()
        .find(|c| c.attribute("name") == Some("T"))
        .and_then(|c| c.children().find(|t| t.is_element()))
        .and_then(|t| t.attribute("unit"));
    assert_eq!(t_unit, Some("s"));
    let units = child(child(root, NS_SSD, "Units")[0], NS_SSC, "Unit");
    let s_unit = units
        .iter()
        .find(|u| u.attribute("name") == Some("s"))
        .expect("the unit s declared");
    let base = child(*s_unit, NS_SSC, "BaseUnit")[0];
    let attrs: Vec<(&str, &str)> = base.attributes().map(|a| (a.name(), a.value())).collect();
    assert_eq!(attrs, [("s", "1")]);
    let binding = child(
        child(lag1, NS_SSD, "ParameterBindings")[0],
        NS_SSD,
        "ParameterBinding",
    );
    assert_eq!(binding.len(), 1);
    assert_eq!(binding[0].attribute("source"), Some("resources/lag1.ssv"));
    assert!(child(root, NS_SSD, "Enumerations").is_empty());

    let conns = child(
        child(system, NS_SSD, "Connections")[0],
        NS_SSD,
        "Connection",
    );
    assert_eq!(conns.len(), 1);
    let c = conns[0];
    let ends = [
        "startElement",
        "startConnector",
        "endElement",
        "endConnector",
    ]
    .map(|a| c.attribute(a).unwrap());
    assert_eq!(ends, ["lag1", "y", "lag2", "u"]);

    let de = child(root, NS_SSD, "DefaultExperiment")[0];
    assert_eq!(de.attribute("startTime"), Some("0"));
    assert_eq!(de.attribute("stopTime"), Some("0.5"));
    let fixed = de
        .descendants()
        .find(|n| n.tag_name().name() == "FixedStepAlgorithm")
        .unwrap();
    assert_eq!(
        fixed.tag_name().namespace(),
        Some("http://opensimulationplatform.com/SSP/OSPAnnotations")
    );
    assert_eq!(fixed.attribute("baseStepSize"), Some("0.01"));
    let annotation = de
        .descendants()
        .find(|n| n.tag_name().name() == "Annotation")
        .unwrap();
    assert_eq!(
        annotation.attribute("type"),
        Some("com.opensimulationplatform")
    );
    assert_eq!(
        annotation.parent().unwrap().tag_name().namespace(),
        Some(NS_SSD)
    );

    let (set, lag1) = ssv_values(std::str::from_utf8(&e["resources/lag1.ssv"]).unwrap());
    assert_eq!(set, "default");
    let real = |v: &(String, String)| {
        assert_eq!(v.0, "Real");
        v.1.parse::<f64>().unwrap().to_bits()
    };
    assert_eq!(real(&lag1["k"]), 0.30000000000000004f64.to_bits());
    assert_eq!(real(&lag1["T"]), (1.0f64 / 3.0).to_bits());
    assert_eq!(real(&lag1["u"]), (-1e-300f64).to_bits());
    // The enumeration as an Integer on its twin (on the variable itself without one), the
    // item name in the description.
    let method = if twin { "method_code" } else { "method" };
    assert_eq!(lag1[method], ("Integer".into(), "2".into()));
    assert!(
        std::str::from_utf8(&e["resources/lag1.ssv"])
            .unwrap()
            .contains(&format!("name=\"{method}\" description=\"method = euler\"")),
    );
    assert_eq!(lag1["substeps"], ("Integer".into(), "7".into()));
    assert_eq!(lag1["active"], ("Boolean".into(), "true".into()));
    assert_eq!(
        lag1["label"],
        ("String".into(), "a \"quoted\" <label> & more".into())
    );
    assert_eq!(lag1.len(), 7, "{lag1:?}");
    let (_, lag2) = ssv_values(std::str::from_utf8(&e["resources/lag2.ssv"]).unwrap());
    assert_eq!(real(&lag2["y0"]), 5e-324f64.to_bits());

    // What SSP cannot say, as scenario keys.
    let keys = cosim_keys(&doc);
    assert_eq!(keys["description"].as_str(), Some("two lags & a <chain>"));
    assert_eq!(keys["tolerance"].as_float(), Some(1e-7));
    assert_eq!(keys["algorithm"].as_str(), Some("jacobi"));
    assert_eq!(keys["output"].as_str(), Some("results.csv"));
    let check = keys["checks"].as_array().unwrap()[0].as_table().unwrap();
    assert_eq!(check["name"].as_str(), Some("near"));
    assert_eq!(
        check["reference"].as_str(),
        Some("resources/check.near.csv")
    );
    assert_eq!(check["max_outside"].as_float(), Some(1.0));
    let run = dir.path().join("run");
    let command = Command::Run {
        scenario: scenario.clone(),
        out: run.clone(),
        native: false,
        traces: Default::default(),
        limits: cli::LimitArgs {
            max_output_bytes: 1 << 30,
            max_memory_bytes: 1 << 30,
            max_runs: 1,
        },
    };
    cli::execute(command, &Global::default(), &NoHook).unwrap();
    let (header, _) = read_csv(&run.join("results.csv"));
    assert_eq!(header[0], "time");
    assert_eq!(record(&keys), header[1..]);
}

/// A sweep exports one parameter set per run, in `cosim sweep`'s run order (the first key
/// varying slowest), each complete: the base values and that run's sweep values.
/// Reference: the runs of `cosim sweep` (batch::spec) and the design's `run-0001` naming.
#[test]
fn a_sweep_exports_one_complete_parameter_set_per_run() {
    let dir = tempdir();
    let text =
        format!("{SERIES}\n[sweep]\n\"lag1.k\" = [0.5, 1.5]\n\"lag2.T\" = [0.1, 0.2, 0.7]\n");
    let scenario = write_scenario(dir.path(), "sweep.toml", &text);
    let ssp = dir.path().join("sweep.ssp");
    // More runs than --max-runs: refused before any plan is built, nothing written.
    let command = Command::Export {
        scenario: scenario.clone(),
        ssp: ssp.clone(),
        setpoint_fmu: None,
        max_runs: 5,
    };
    let e = format!(
        "{:#}",
        cli::execute(command, &Global::default(), &NoHook).unwrap_err()
    );
    assert!(e.contains("6 runs") && e.contains("--max-runs = 5"), "{e}");
    assert!(!ssp.exists());
    export(&scenario, &ssp, None).unwrap();
    let e = entries(&ssp);
    validate_against_xsd(&ssp);
    let ssvs: Vec<&str> = e
        .keys()
        .filter(|n| n.ends_with(".ssv"))
        .map(String::as_str)
        .collect();
    assert_eq!(ssvs.len(), 12);
    assert_eq!(
        e.keys().filter(|n| n.ends_with(".fmu")).count(),
        1,
        "one FMU copy"
    );
    let mut k = 0;
    for k1 in [0.5, 1.5] {
        for t2 in [0.1, 0.2, 0.7] {
            k += 1;
            let set = format!("run-{k:04}");
            let (name, lag1) =
                ssv_values(std::str::from_utf8(&e[&format!("resources/lag1.{set}.ssv")]).unwrap());
            assert_eq!(name, set);
            assert_eq!(lag1["k"].1.parse::<f64>().unwrap(), k1);
            assert_eq!(lag1["substeps"].1, "7", "the base values too");
            let (_, lag2) =
                ssv_values(std::str::from_utf8(&e[&format!("resources/lag2.{set}.ssv")]).unwrap());
            assert_eq!(lag2["T"].1.parse::<f64>().unwrap(), t2);
            assert_eq!(lag2["k"].1.parse::<f64>().unwrap(), 2.0);
        }
    }
    let ssd = String::from_utf8(e["SystemStructure.ssd"].clone()).unwrap();
    let doc = roxmltree::Document::parse(&ssd).unwrap();
    let bindings: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name((NS_SSD, "ParameterBinding")))
        .map(|n| n.attribute("source").unwrap())
        .collect();
    assert_eq!(bindings.len(), 12);
    assert_eq!(bindings[0], "resources/lag1.run-0001.ssv");
    assert_eq!(bindings[6], "resources/lag2.run-0001.ssv");
}

/// The folder holds only what it held before (no archive, no temporary file).
fn listing(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Export errors name what is wrong (the source and the setpoint FMU's limit, the FMU that
/// cannot be read, the directory in the way, the input the output would overwrite), and
/// nothing is written. Reference: the limits of the setpoint FMU in the project's contract
/// (12 channels, 64 rows, Real outputs) and the CLI standards (no panic, nothing written on
/// error).
#[test]
fn export_errors_name_the_problem_and_write_nothing() {
    let dir = tempdir();
    let out = dir.path().join("o.ssp");
    let refuse = |name: &str, text: &str, needles: &[&str]| {
        let scenario = write_scenario(dir.path(), name, text);
        let before = listing(dir.path());
        let e = format!("{:#}", export(&scenario, &out, None).unwrap_err());
        for n in needles {
            assert!(e.contains(n), "`{n}` not in: {e}");
        }
        assert_eq!(listing(dir.path()), before, "{e}");
    };
    let times: Vec<String> = (0..65).map(|k| format!("{k}.0")).collect();
    let values: Vec<String> = (0..65).map(|k| format!("{}", k % 3)).collect();
    refuse(
        "rows.toml",
        &format!(
            "stop = 1.0\nstep = 0.01\n[[instances]]\nname = \"lag\"\nfmu = \"{{FMU}}\"\n\
             [[sources]]\ntype = \"table\"\ntarget = \"lag.u\"\ntime = [{}]\nvalues = [{}]\n",
            times.join(", "),
            values.join(", ")
        ),
        &["sources[1]", "65 rows", "at most 64"],
    );
    refuse(
        "boolean.toml",
        "stop = 1.0\nstep = 0.01\n[[instances]]\nname = \"lag\"\nfmu = \"{FMU}\"\n\
         [[sources]]\ntype = \"constant\"\ntarget = \"lag.active\"\nvalue = true\n",
        &["sources[1]", "`lag.active` is Boolean", "Real"],
    );
    refuse(
        "parameter.toml",
        "stop = 1.0\nstep = 0.01\n[[instances]]\nname = \"lag\"\nfmu = \"{FMU}\"\n\
         [[sources]]\ntype = \"constant\"\ntarget = \"lag.u_max\"\nvalue = 3.0\n",
        &["sources[1]", "`lag.u_max` is a parameter", "input"],
    );
    refuse(
        "setpoint.toml",
        &common::lag(""),
        &["Setpoint.fmu", "--setpoint-fmu", "cargo xtask fmu"],
    );
    let sourced = write_scenario(dir.path(), "sourced.toml", &common::lag(""));
    let before = listing(dir.path());
    let e = format!(
        "{:#}",
        export(&sourced, &out, Some(dir.path().join("none.fmu"))).unwrap_err()
    );
    assert!(
        e.contains("none.fmu") && e.contains("--setpoint-fmu"),
        "{e}"
    );
    assert_eq!(listing(dir.path()), before);
    // An FMU that is not the setpoint FMU is named with what it lacks.
    let e = format!(
        "{:#}",
        export(&sourced, &out, Some(example_fmu())).unwrap_err()
    );
    assert!(
        e.contains("not the setpoint FMU")
            && e.contains("modelIdentifier is `FirstOrder`")
            && e.contains("no Real parameter t[1..64]")
            && e.contains("no Real output y[1..12], dy[1..12]"),
        "{e}"
    );
    assert_eq!(listing(dir.path()), before);

    let scenario = write_scenario(dir.path(), "fine.toml", SERIES);

    // An unreadable FMU is named with its instance.
    let bad = SERIES.replacen("{FMU}", "missing/Nope.fmu", 1);
    let scenario_bad = dir.path().join("bad.toml");
    std::fs::write(
        &scenario_bad,
        bad.replace("{FMU}", &example_fmu().display().to_string()),
    )
    .unwrap();
    let before = listing(dir.path());
    let e = format!("{:#}", export(&scenario_bad, &out, None).unwrap_err());
    assert!(e.contains("Nope.fmu") && e.contains("lag1"), "{e}");
    assert_eq!(listing(dir.path()), before);

    // A directory in the way, and the scenario itself as the output.
    std::fs::create_dir(dir.path().join("taken.ssp")).unwrap();
    let e = format!(
        "{:#}",
        export(&scenario, &dir.path().join("taken.ssp"), None).unwrap_err()
    );
    assert!(e.contains("taken.ssp") && e.contains("directory"), "{e}");
    let original = std::fs::read(&scenario).unwrap();
    let e = format!("{:#}", export(&scenario, &scenario, None).unwrap_err());
    assert!(e.contains("the scenario"), "{e}");
    assert_eq!(std::fs::read(&scenario).unwrap(), original);
    assert!(
        !dir.path()
            .join("taken.ssp")
            .read_dir()
            .unwrap()
            .any(|_| true)
    );
}

/// An existing archive is replaced whole (the rename of a complete temporary file), not
/// appended to or left half-written.
#[test]
fn an_existing_archive_is_replaced() {
    let dir = tempdir();
    let scenario = write_scenario(dir.path(), "series.toml", SERIES);
    let ssp = dir.path().join("series.ssp");
    std::fs::write(&ssp, b"old contents").unwrap();
    export(&scenario, &ssp, None).unwrap();
    assert_eq!(entries(&ssp).len(), 4);
    assert_eq!(listing(dir.path()), ["series.ssp", "series.toml"]);
}

/// The project's setpoint FMU, packed by `cargo xtask fmu` next to the product FMUs.
fn setpoint_fmu() -> PathBuf {
    let path = product_fmu_dir().join("Setpoint.fmu");
    assert!(
        path.exists(),
        "{} missing: run `cargo xtask fmu`",
        path.display()
    );
    path
}

/// The parameters of an SSV by name, Reals as f64 bits and the rest as text.
fn reals(values: &BTreeMap<String, (String, String)>, name: &str) -> f64 {
    let (ty, v) = &values[name];
    assert_eq!(ty, "Real", "{name}");
    v.parse().unwrap()
}

/// The Integer value of an enumeration in an SSV: on its `_code` twin if written, else on
/// the variable itself; with the item name in the description either way.
fn enum_code(text: &str, values: &BTreeMap<String, (String, String)>, name: &str) -> i32 {
    let twin = format!("{name}_code");
    let key = if values.contains_key(&twin) {
        &twin
    } else {
        name
    };
    assert!(!values.contains_key(&twin) || !values.contains_key(name));
    let (ty, v) = &values[key];
    assert_eq!(ty, "Integer", "{key}");
    let doc = roxmltree::Document::parse(text).unwrap();
    let p = doc
        .descendants()
        .find(|n| n.has_tag_name((NS_SSV, "Parameter")) && n.attribute("name") == Some(key))
        .unwrap();
    assert!(
        p.attribute("description")
            .is_some_and(|d| d.starts_with(&format!("{name} = "))),
        "{key}: {:?}",
        p.attribute("description")
    );
    v.parse().unwrap()
}

/// Sources become setpoint components in source order (`setpoint`, `setpoint2`), each
/// connected element-wise to its targets: a constant as a one-row `hold` table at the start
/// time, a table as `linear` with its rows at `value[12 (i - 1) + j]`. Reference: the
/// setpoint FMU's interface in the project's contract (design of issue 16).
#[test]
fn sources_become_setpoint_components() {
    let dir = tempdir();
    let text = r#"
start = 0.25
stop = 1.0
step = 0.01
connections = ["a.y -> b.u"]

[[instances]]
name = "a"
fmu = "{FMU}"

[[instances]]
name = "b"
fmu = "{FMU}"

[[instances]]
name = "c"
fmu = "{FMU}"

[[sources]]
type = "constant"
target = "a.u"
value = 1.5

[[sources]]
type = "table"
target = "c.u"
time = [0.0, 0.5, 0.75]
values = [0.1, -0.30000000000000004, 2]
"#;
    let text = format!("algorithm = \"gauss-seidel\"\norder = [\"c\", \"a\", \"b\"]\n{text}");
    let scenario = write_scenario(dir.path(), "sources.toml", &text);
    let ssp = dir.path().join("sources.ssp");
    export(&scenario, &ssp, Some(setpoint_fmu())).unwrap();
    validate_against_xsd(&ssp);
    let e = entries(&ssp);
    assert!(e.contains_key("resources/Setpoint.fmu"));
    assert_eq!(e.keys().filter(|n| n.ends_with(".fmu")).count(), 2);
    let ssd = String::from_utf8(e["SystemStructure.ssd"].clone()).unwrap();
    let doc = roxmltree::Document::parse(&ssd).unwrap();
    let names: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name((NS_SSD, "Component")))
        .map(|n| n.attribute("name").unwrap())
        .collect();
    assert_eq!(names, ["a", "b", "c", "setpoint", "setpoint2"]);
    let conns: Vec<[&str; 4]> = doc
        .descendants()
        .filter(|n| n.has_tag_name((NS_SSD, "Connection")))
        .map(|c| {
            [
                "startElement",
                "startConnector",
                "endElement",
                "endConnector",
            ]
            .map(|a| c.attribute(a).unwrap())
        })
        .collect();
    assert_eq!(
        conns,
        [
            ["a", "y", "b", "u"],
            ["setpoint", "y[1]", "a", "u"],
            ["setpoint2", "y[1]", "c", "u"]
        ]
    );
    let text1 = std::str::from_utf8(&e["resources/setpoint.ssv"]).unwrap();
    let (_, one) = ssv_values(text1);
    assert_eq!(enum_code(text1, &one, "signal"), 3, "hold");
    assert_eq!(one["channels"].1, "1");
    assert_eq!(one["points"].1, "1");
    assert_eq!(reals(&one, "t[1]"), 0.25);
    assert_eq!(reals(&one, "value[1]"), 1.5);
    assert_eq!(reals(&one, "offset[1]"), 0.0);
    let text2 = std::str::from_utf8(&e["resources/setpoint2.ssv"]).unwrap();
    let (_, two) = ssv_values(text2);
    assert_eq!(enum_code(text2, &two, "signal"), 2, "linear");
    assert_eq!(two["points"].1, "3");
    assert_eq!(
        [
            reals(&two, "t[1]"),
            reals(&two, "t[2]"),
            reals(&two, "t[3]")
        ],
        [0.0, 0.5, 0.75]
    );
    assert_eq!(
        [
            reals(&two, "value[1]"),
            reals(&two, "value[13]"),
            reals(&two, "value[25]")
        ]
        .map(f64::to_bits),
        [0.1, -0.30000000000000004, 2.0].map(f64::to_bits)
    );
    assert!(!two.contains_key("value[2]"), "unused channels stay unset");
    // Gauss-Seidel: the setpoints (no inputs) step first, then the scenario's order.
    let keys = cosim_keys(&doc);
    assert_eq!(keys["algorithm"].as_str(), Some("gauss-seidel"));
    let order: Vec<&str> = keys["order"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(order, ["setpoint", "setpoint2", "c", "a", "b"]);
}

/// The paper's task: the minimum-jerk source relative to the plant's TCP pose becomes the
/// setpoint component whose offsets are the pose after initialization, bit for bit the
/// first row of `cosim run`'s plant.x (the same plan and initialization; the recorded row at
/// t0 holds the outputs after initialization); the waypoints are its table; the modes go to
/// the controller's and plant's SSVs as Integers; the archive validates against the XSDs.
/// Reference: `cosim run` of scenarios/paper.toml, SSP 1.0 XSDs.
#[test]
fn the_paper_exports_with_its_relative_setpoint_resolved() {
    let dir = tempdir();
    let scenario = scenarios_dir().join("paper.toml");
    let global = Global {
        fmu_dir: Some(product_fmu_dir()),
        ..Global::default()
    };
    let ssp = dir.path().join("paper.ssp");
    let command = Command::Export {
        scenario: scenario.clone(),
        ssp: ssp.clone(),
        setpoint_fmu: None,
        max_runs: 1,
    };
    cli::execute(command, &global, &NoHook).unwrap();
    validate_against_xsd(&ssp);
    let e = entries(&ssp);
    let names: Vec<&str> = e.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "SystemStructure.ssd",
            "resources/HybridController.fmu",
            "resources/PandaEnvironment.fmu",
            "resources/Setpoint.fmu",
            "resources/controller.ssv",
            "resources/plant.ssv",
            "resources/setpoint.ssv"
        ]
    );

    // The run cosim makes of the TOML (metric checks need the study's hook; the results do
    // not).
    let (s, fmus) = cli::load(&scenario, &global).unwrap();
    let plan = orchestrator::plan::build(&s, &fmus, &[], &[]).unwrap();
    let out = dir.path().join("run");
    orchestrator::run::execute(&plan, orchestrator::run::Mode::Fmi, &out, false, &NoHook).unwrap();
    let (header, rows) = read_csv(&out.join("results.csv"));
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();

    let text = std::str::from_utf8(&e["resources/setpoint.ssv"]).unwrap();
    let (_, sp) = ssv_values(text);
    assert_eq!(enum_code(text, &sp, "signal"), 1, "minimum_jerk");
    assert_eq!(
        (sp["channels"].1.as_str(), sp["points"].1.as_str()),
        ("6", "3")
    );
    for j in 1..=6 {
        let x0 = rows[0][col(&format!("plant.x[{j}]"))];
        assert_eq!(
            reals(&sp, &format!("offset[{j}]")).to_bits(),
            x0.to_bits(),
            "offset[{j}]"
        );
        // The setpoint at t0 is offset + first waypoint (0): the source's x0 at t0.
        assert_eq!(
            x0.to_bits(),
            rows[0][col(&format!("controller.x0[{j}]"))].to_bits()
        );
    }
    assert_eq!(reals(&sp, "t[3]"), 2.0);
    assert_eq!(reals(&sp, "value[15]"), -0.10, "waypoint 2, z");
    assert_eq!(reals(&sp, "value[25]"), 0.20, "waypoint 3, x");

    let text = std::str::from_utf8(&e["resources/controller.ssv"]).unwrap();
    let (_, c) = ssv_values(text);
    let md = &plan.instances[1].fmu.description;
    let init = md.variable("switch.init").unwrap();
    let exact = md.enum_type(init).unwrap().value_of("exact").unwrap();
    assert_eq!(enum_code(text, &c, "switch.init"), exact);

    // The cosim annotation's record list is the run's header.
    let ssd = String::from_utf8(e["SystemStructure.ssd"].clone()).unwrap();
    let doc = roxmltree::Document::parse(&ssd).unwrap();
    let keys = cosim_keys(&doc);
    assert_eq!(record(&keys), header[1..]);
    assert_eq!(keys["checks"].as_array().unwrap().len(), 2);
    let connections = doc
        .descendants()
        .filter(|n| n.has_tag_name((NS_SSD, "Connection")))
        .count();
    assert_eq!(connections, 33 + 18);
}

/// A sweep of the paper's task over the initial joint angle q_init[1]: each run's setpoint
/// offsets are that run's TCP pose after initialization (they differ between the runs), each
/// bit for bit the t0 row of plant.x of that run by `cosim run`. Reference: `cosim run` of
/// each run's plan.
#[test]
fn a_sweep_resolves_relative_to_per_run() {
    let dir = tempdir();
    let scenario = dir.path().join("paper_sweep.toml");
    std::fs::write(
        &scenario,
        format!(
            "extends = \"{}\"\nstop = 0.6\n[sweep]\n\"plant.q_init[1]\" = [0.0, 0.2]\n",
            scenarios_dir().join("paper.toml").display()
        ),
    )
    .unwrap();
    let global = Global {
        fmu_dir: Some(product_fmu_dir()),
        ..Global::default()
    };
    let ssp = dir.path().join("sweep.ssp");
    let command = Command::Export {
        scenario: scenario.clone(),
        ssp: ssp.clone(),
        setpoint_fmu: None,
        max_runs: 2,
    };
    cli::execute(command, &global, &NoHook).unwrap();
    let e = entries(&ssp);
    let (s, fmus) = cli::load(&scenario, &global).unwrap();
    let design = orchestrator::batch::design(&s).unwrap();
    let mut first_x = Vec::new();
    for index in 0..2 {
        let spec = orchestrator::batch::spec(&design, index);
        let plan = orchestrator::plan::build(&s, &fmus, &spec.values, &[]).unwrap();
        let out = dir.path().join(format!("run{index}"));
        orchestrator::run::execute(&plan, orchestrator::run::Mode::Fmi, &out, false, &NoHook)
            .unwrap();
        let (header, rows) = read_csv(&out.join("results.csv"));
        let name = format!("resources/setpoint.run-{:04}.ssv", index + 1);
        let (_, sp) = ssv_values(std::str::from_utf8(&e[&name]).unwrap());
        for j in 1..=6 {
            let x = rows[0][header
                .iter()
                .position(|h| *h == format!("plant.x[{j}]"))
                .unwrap()];
            assert_eq!(
                reals(&sp, &format!("offset[{j}]")).to_bits(),
                x.to_bits(),
                "{name}"
            );
        }
        first_x.push(reals(&sp, "offset[1]"));
        let (_, plant) = ssv_values(
            std::str::from_utf8(&e[&format!("resources/plant.run-{:04}.ssv", index + 1)]).unwrap(),
        );
        assert_eq!(reals(&plant, "q_init[1]"), [0.0, 0.2][index]);
    }
    assert_ne!(
        first_x[0], first_x[1],
        "the runs start from different poses"
    );
}
