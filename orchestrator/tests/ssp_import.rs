//! SSP 1.0 import (`orchestrator::ssp::import`): SSDs and SSVs written by hand from the
//! standard's text and XSDs (SSP 1.0, fmpy's copy of the schema), not by cosim's exporter,
//! over the example FMUs FirstOrder and Gain. Every accepted SSP is checked against the same
//! system written as a TOML scenario: the two results.csv must be identical byte for byte
//! (the TOML path is the reference: same plan, same master). Every refused one is checked
//! for the error text that names the file, element and line.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};

use orchestrator::hook::NoHook;
use orchestrator::scenario::Scenario;
use orchestrator::ssp::import::{self, Options, Sets};
use orchestrator::{batch, plan, run};

const NS: &str = r#"xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations""#;

const OSP_STEP: &str = r#"<ssc:Annotations><ssc:Annotation type="com.opensimulationplatform"><osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm></ssc:Annotation></ssc:Annotations>"#;

/// An SSD: `{ELEMENTS}`, `{CONNECTIONS}`, `{SYSTEM}` (more children of the System), `{EXPERIMENT}`
/// (children of DefaultExperiment) and `{ROOT}` (Units etc.) filled in.
fn ssd(elements: &str, connections: &str, system: &str, experiment: &str, root: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="lags">
  <ssd:System name="lags">
    <ssd:Elements>
{elements}
    </ssd:Elements>
    <ssd:Connections>
{connections}
    </ssd:Connections>
{system}
  </ssd:System>
{root}
  <ssd:DefaultExperiment startTime="0" stopTime="1">{experiment}</ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    )
}

/// Two FirstOrder lags, `a` feeding `b`, connected and parameterized as the TOML [`LAGS`].
fn components(a_bindings: &str, b_bindings: &str) -> String {
    format!(
        r#"      <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="resources/FirstOrder.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real unit="1"/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real unit="1"/></ssd:Connector>
          <ssd:Connector name="T" kind="parameter"><ssc:Real unit="s"/></ssd:Connector>
        </ssd:Connectors>
        {a_bindings}
      </ssd:Component>
      <ssd:Component name="b" source="resources/FirstOrder.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        {b_bindings}
      </ssd:Component>"#
    )
}

const CONNECT: &str = r#"      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>"#;

/// a's values as a file binding.
const A_FILE: &str = r#"<ssd:ParameterBindings><ssd:ParameterBinding source="resources/a.ssv"/></ssd:ParameterBindings>"#;

/// An SSV of `a`'s values (every SSV value type).
fn a_ssv(name: &str, t: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}">
  <ssv:Parameters>
    <ssv:Parameter name="u"><ssv:Real value="1.5"/></ssv:Parameter>
    <ssv:Parameter name="T"><ssv:Real value="{t}" unit="s"/></ssv:Parameter>
    <ssv:Parameter name="k"><ssv:Real value="3"/></ssv:Parameter>
    <ssv:Parameter name="substeps"><ssv:Integer value="4"/></ssv:Parameter>
    <ssv:Parameter name="active"><ssv:Boolean value="true"/></ssv:Parameter>
    <ssv:Parameter name="method"><ssv:Enumeration value="euler"/></ssv:Parameter>
    <ssv:Parameter name="label"><ssv:String value="from an SSV"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
    )
}

/// b's values inline.
const B_INLINE: &str = r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="b-values"><ssv:Parameters>
            <ssv:Parameter name="k"><ssv:Real value="0.5"/></ssv:Parameter>
            <ssv:Parameter name="y0"><ssv:Real value="0.25"/></ssv:Parameter>
          </ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#;

const UNITS: &str = r#"<ssd:Units><ssc:Unit name="s"><ssc:BaseUnit s="1"/></ssc:Unit><ssc:Unit name="1"><ssc:BaseUnit/></ssc:Unit></ssd:Units>"#;

/// The reference: the same system as a TOML scenario.
fn lags_toml(t: f64, extra: &str) -> String {
    format!(
        r#"stop = 1.0
step = 0.01
{extra}
connections = ["a.y -> b.u"]

[[instances]]
name = "a"
fmu = "{{FMU}}"
start = {{ u = 1.5, T = {t:?}, k = 3.0, substeps = 4, active = true, method = "euler", label = "from an SSV" }}

[[instances]]
name = "b"
fmu = "{{FMU}}"
start = {{ k = 0.5, y0 = 0.25 }}
"#
    )
}

/// A zip of `files` (name, bytes) at `path`.
fn zip(path: &Path, files: &[(&str, Vec<u8>)]) -> PathBuf {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in files {
        z.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
    path.to_path_buf()
}

fn fmu_bytes() -> Vec<u8> {
    std::fs::read(common::example_fmu()).unwrap()
}

/// An .ssp with the example FMU, the SSD and `more` files.
fn ssp(dir: &Path, name: &str, ssd: &str, more: &[(&str, String)]) -> PathBuf {
    let mut files = vec![
        ("SystemStructure.ssd", ssd.as_bytes().to_vec()),
        ("resources/FirstOrder.fmu", fmu_bytes()),
    ];
    files.extend(more.iter().map(|(n, t)| (*n, t.as_bytes().to_vec())));
    zip(&dir.join(name), &files)
}

fn opts(sets: Sets, parameter_set: Option<&str>) -> Options {
    Options {
        parameter_set: parameter_set.map(str::to_string),
        fmu_dir: None,
        sets,
    }
}

/// results.csv of a scenario run into `out`.
fn run_csv(s: &Scenario, fmus: &[std::sync::Arc<orchestrator::fmu::Fmu>], out: &Path) -> String {
    let p = plan::build(s, fmus, &[], &[]).unwrap();
    let r = run::execute(&p, run::Mode::Fmi, out, false, &NoHook).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    std::fs::read_to_string(out.join(&p.output)).unwrap()
}

fn run_ssp(path: &Path, o: &Options, out: &Path) -> String {
    let (s, fmus) = import::load(path, o).map_err(|e| format!("{e:#}")).unwrap();
    run_csv(&s, &fmus, out)
}

fn run_toml(dir: &Path, text: &str, out: &Path) -> String {
    let path = common::write_scenario(dir, "lags.toml", text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    run_csv(&s, &fmus, out)
}

/// The line (from 1) of the first line of `text` holding `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    let i = text.find(needle).expect("needle in the text");
    text[..i].matches('\n').count() + 1
}

/// An .ssp whose component `a` is bound to two parameter sets, `slow` (T = 2) and `fast`
/// (T = 0.25), and `b` to its inline set.
fn two_sets(dir: &Path) -> PathBuf {
    let two = r#"<ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/slow.ssv"/>
          <ssd:ParameterBinding source="resources/fast.ssv"/>
        </ssd:ParameterBindings>"#;
    let text = ssd(&components(two, B_INLINE), CONNECT, "", OSP_STEP, UNITS);
    ssp(
        dir,
        "sets.ssp",
        &text,
        &[
            ("resources/slow.ssv", a_ssv("slow", "2")),
            ("resources/fast.ssv", a_ssv("fast", "0.25")),
        ],
    )
}

/// The ceilings of the command-line tests (far above what they write).
fn limits() -> orchestrator::cli::LimitArgs {
    orchestrator::cli::LimitArgs {
        max_output_bytes: 1 << 30,
        max_memory_bytes: 1 << 30,
        max_runs: 10,
    }
}

/// `cosim sweep SCENARIO --out OUT --jobs 1`.
fn sweep_command(scenario: &Path, out: PathBuf) -> orchestrator::cli::Command {
    orchestrator::cli::Command::Sweep {
        scenario: scenario.to_path_buf(),
        out,
        jobs: Some(1),
        shard: None,
        runs: None,
        native: false,
        no_reuse: false,
        output: Default::default(),
        limits: limits(),
    }
}

/// The error of importing an .ssp of `ssd` with `ssv` as `resources/a.ssv` (one
/// configuration, no parameter set named).
fn refused(dir: &Path, name: &str, ssd: &str, ssv: String) -> String {
    let path = ssp(dir, name, ssd, &[("resources/a.ssv", ssv)]);
    import_error(&path, &opts(Sets::One, None))
}

fn import_error(path: &Path, o: &Options) -> String {
    match import::load(path, o) {
        Ok(_) => panic!("{} was accepted", path.display()),
        Err(e) => format!("{e:#}"),
    }
}

/// A file binding (.ssv in the archive, every value type, a unit) and an inline one, units
/// declared in ssd:Units and checked against the FMU's: the run equals the TOML scenario's
/// byte for byte, and a closed-form sample of the lag a (exact integration of T y' + y = k u
/// with k u = 4.5, T = 0.5, y(0) = 0: y(1) = 4.5 (1 - e^-2)) is in it.
#[test]
fn file_and_inline_bindings_equal_the_toml_scenario() {
    let dir = common::tempdir();
    let text = ssd(&components(A_FILE, B_INLINE), CONNECT, "", OSP_STEP, UNITS);
    let path = ssp(
        dir.path(),
        "lags.ssp",
        &text,
        &[("resources/a.ssv", a_ssv("default", "0.5"))],
    );
    let got = run_ssp(&path, &opts(Sets::One, None), &dir.path().join("ssp"));
    let want = run_toml(dir.path(), &lags_toml(0.5, ""), &dir.path().join("toml"));
    assert_eq!(got, want);
    let (header, rows) = common::read_csv(&dir.path().join("ssp/results.csv"));
    let y = header.iter().position(|h| h == "a.y").unwrap();
    let last = rows.last().unwrap();
    // Euler sub-steps (method = euler) differ from the closed form by O(h/substeps).
    let exact = 4.5 * (1.0 - (-2.0f64).exp());
    assert!(
        (last[y] - exact).abs() < 0.01 * exact,
        "{} vs {exact}",
        last[y]
    );

    // The same SSP unpacked into a folder, and as a bare .ssd next to its resources.
    let unpacked = dir.path().join("unpacked");
    std::fs::create_dir_all(unpacked.join("resources")).unwrap();
    std::fs::write(unpacked.join("SystemStructure.ssd"), &text).unwrap();
    std::fs::write(unpacked.join("resources/FirstOrder.fmu"), fmu_bytes()).unwrap();
    std::fs::write(unpacked.join("resources/a.ssv"), a_ssv("default", "0.5")).unwrap();
    assert!(import::is_ssp(&unpacked));
    let got = run_ssp(&unpacked, &opts(Sets::One, None), &dir.path().join("dir"));
    assert_eq!(got, want);
    std::fs::rename(
        unpacked.join("SystemStructure.ssd"),
        unpacked.join("lags.ssd"),
    )
    .unwrap();
    let got = run_ssp(
        &unpacked.join("lags.ssd"),
        &opts(Sets::One, None),
        &dir.path().join("bare"),
    );
    assert_eq!(got, want);
}

/// System-level bindings (SSP 1.0: names relative to the system, `prefix` prepended to every
/// name of the set): `prefix="b."` on an inline set naming `k` and `y0`, and a set naming
/// `a.u` without prefix; a connection written input-first (the standard gives start and end
/// no direction); an identity LinearTransformation. Equal to the TOML scenario.
#[test]
fn system_bindings_prefix_and_orientation() {
    let dir = common::tempdir();
    let system = r#"<ssd:ParameterBindings>
      <ssd:ParameterBinding prefix="b."><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p">
        <ssv:Parameters><ssv:Parameter name="k"><ssv:Real value="0.5"/></ssv:Parameter>
        <ssv:Parameter name="y0"><ssv:Real value="0.25"/></ssv:Parameter></ssv:Parameters>
      </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>
      <ssd:ParameterBinding source="resources/a-system.ssv"/>
    </ssd:ParameterBindings>"#;
    let a_system = a_ssv("p", "0.5")
        .replace("name=\"", "name=\"a.")
        .replace("name=\"a.p\"", "name=\"p\"");
    let reversed = r#"      <ssd:Connection startElement="b" startConnector="u" endElement="a" endConnector="y"><ssc:LinearTransformation factor="1" offset="0"/></ssd:Connection>"#;
    let text = ssd(&components("", ""), reversed, system, OSP_STEP, UNITS);
    let path = ssp(
        dir.path(),
        "sys.ssp",
        &text,
        &[("resources/a-system.ssv", a_system)],
    );
    let got = run_ssp(&path, &opts(Sets::One, None), &dir.path().join("ssp"));
    let want = run_toml(dir.path(), &lags_toml(0.5, ""), &dir.path().join("toml"));
    assert_eq!(got, want);
}

/// Without OSP's step annotation the FMUs' DefaultExperiment stepSize is the step when they
/// agree (both 0.01: equal to the TOML run); when they differ the error says what to add and
/// lists the FMUs' steps.
#[test]
fn the_step_comes_from_the_fmus_or_an_error_says_what_to_add() {
    let dir = common::tempdir();
    let text = ssd(&components(A_FILE, B_INLINE), CONNECT, "", "", UNITS);
    let path = ssp(
        dir.path(),
        "nostep.ssp",
        &text,
        &[("resources/a.ssv", a_ssv("default", "0.5"))],
    );
    let got = run_ssp(&path, &opts(Sets::One, None), &dir.path().join("ssp"));
    let want = run_toml(dir.path(), &lags_toml(0.5, ""), &dir.path().join("toml"));
    assert_eq!(got, want);

    let other = common::rewrite_fmu(&dir.path().join("Slow.fmu"), |name, bytes| {
        Some(if name == "modelDescription.xml" {
            String::from_utf8(bytes)
                .unwrap()
                .replace("stepSize=\"0.01\"", "stepSize=\"0.02\"")
                .into_bytes()
        } else {
            bytes
        })
    });
    let text = text.replace(
        r#"<ssd:Component name="b" source="resources/FirstOrder.fmu">"#,
        r#"<ssd:Component name="b" source="resources/Slow.fmu">"#,
    );
    let path = zip(
        &dir.path().join("twosteps.ssp"),
        &[
            ("SystemStructure.ssd", text.into_bytes()),
            ("resources/FirstOrder.fmu", fmu_bytes()),
            ("resources/Slow.fmu", std::fs::read(other).unwrap()),
            ("resources/a.ssv", a_ssv("default", "0.5").into_bytes()),
        ],
    );
    let e = import_error(&path, &opts(Sets::One, None));
    assert!(
        e.contains("twosteps.ssp/SystemStructure.ssd: no step size")
            && e.contains("osp:FixedStepAlgorithm baseStepSize")
            && e.contains("`a` 0.01, `b` 0.02"),
        "{e}"
    );
}

/// Units: a connector unit with another name but the same definition (`sec` = s) is
/// accepted; a connector in `m` where the FMU says `1`, and an SSV value in `ms` where the
/// FMU says `s`, are errors naming both units, the file and the line.
#[test]
fn units_are_checked_against_the_fmu() {
    let dir = common::tempdir();
    let units = UNITS.replace(
        "</ssd:Units>",
        r#"<ssc:Unit name="sec"><ssc:BaseUnit s="1"/></ssc:Unit><ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit></ssd:Units>"#,
    );
    let alias = components(A_FILE, B_INLINE)
        .replace(r#"<ssc:Real unit="s"/>"#, r#"<ssc:Real unit="sec"/>"#);
    let text = ssd(&alias, CONNECT, "", OSP_STEP, &units);
    let path = ssp(
        dir.path(),
        "alias.ssp",
        &text,
        &[("resources/a.ssv", a_ssv("default", "0.5"))],
    );
    let got = run_ssp(&path, &opts(Sets::One, None), &dir.path().join("ssp"));
    let want = run_toml(dir.path(), &lags_toml(0.5, ""), &dir.path().join("toml"));
    assert_eq!(got, want);

    let wrong = components(A_FILE, B_INLINE).replace(
        r#"<ssd:Connector name="y" kind="output"><ssc:Real unit="1"/>"#,
        r#"<ssd:Connector name="y" kind="output"><ssc:Real unit="m"/>"#,
    );
    let text = ssd(&wrong, CONNECT, "", OSP_STEP, &units);
    let line = line_of(&text, r#"<ssc:Real unit="m"/>"#);
    let e = refused(dir.path(), "m.ssp", &text, a_ssv("default", "0.5"));
    assert!(
        e.contains(&format!("m.ssp/SystemStructure.ssd:{line}: component `a`: unit mismatch: connector `y` is in `m`, the FMU's variable is in `1`")),
        "{e}"
    );

    let text = ssd(&components(A_FILE, B_INLINE), CONNECT, "", OSP_STEP, UNITS);
    let ms = a_ssv("default", "500").replace(r#"unit="s""#, r#"unit="ms""#).replace(
        "</ssv:Parameters>",
        r#"</ssv:Parameters><ssv:Units><ssc:Unit xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" name="ms"><ssc:BaseUnit s="1" factor="0.001"/></ssc:Unit></ssv:Units>"#,
    );
    let e = refused(dir.path(), "ms.ssp", &text, ms);
    assert!(
        e.contains("ms.ssp/resources/a.ssv:5: parameter `T`: unit mismatch: the value is in `ms`, the FMU's variable is in `s`"),
        "{e}"
    );
}

/// A LinearTransformation other than the identity is refused (the master copies values
/// unchanged), naming the connection and the line.
#[test]
fn a_scaling_transformation_is_refused() {
    let dir = common::tempdir();
    let scaled = r#"      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u">
        <ssc:LinearTransformation factor="2" offset="0.5"/>
      </ssd:Connection>"#;
    let text = ssd(&components(A_FILE, B_INLINE), scaled, "", OSP_STEP, UNITS);
    let line = line_of(&text, "<ssc:LinearTransformation");
    let e = refused(dir.path(), "lt.ssp", &text, a_ssv("default", "0.5"));
    assert!(
        e.contains(&format!("lt.ssp/SystemStructure.ssd:{line}: <ssc:LinearTransformation> on the connection a.y -> b.u is not supported")),
        "{e}"
    );
}

/// Corrupt packages, each refused with an error naming what is wrong: not a zip, no SSD,
/// a missing FMU, malformed XML (with its line), a connector the FMU lacks, an unknown
/// parameter, a parameter of the wrong type.
#[test]
fn corrupt_packages_are_refused_with_the_reason() {
    let dir = common::tempdir();
    let o = opts(Sets::One, None);
    let bad = dir.path().join("bad.ssp");
    std::fs::write(&bad, b"PK\x03\x04 this is not a zip").unwrap();
    let e = import_error(&bad, &o);
    assert!(
        e.contains("bad.ssp is not an SSP archive: not a readable zip file"),
        "{e}"
    );

    let path = zip(
        &dir.path().join("nossd.ssp"),
        &[("resources/FirstOrder.fmu", fmu_bytes())],
    );
    let e = import_error(&path, &o);
    assert!(
        e.contains("nossd.ssp: not an SSP: no SystemStructure.ssd")
            && e.contains("has no entry `SystemStructure.ssd`"),
        "{e}"
    );

    let good = ssd(&components(A_FILE, B_INLINE), CONNECT, "", OSP_STEP, UNITS);
    let path = zip(
        &dir.path().join("nofmu.ssp"),
        &[
            ("SystemStructure.ssd", good.clone().into_bytes()),
            ("resources/a.ssv", a_ssv("default", "0.5").into_bytes()),
        ],
    );
    let e = import_error(&path, &o);
    let line = line_of(&good, r#"<ssd:Component name="a""#);
    assert!(
        e.contains(&format!("nofmu.ssp/SystemStructure.ssd:{line}: component `a`: source=\"resources/FirstOrder.fmu\""))
            && e.contains("has no entry `resources/FirstOrder.fmu`"),
        "{e}"
    );

    let broken = good.replace("</ssd:Connections>", "</ssd:Connection>");
    let e = refused(dir.path(), "xml.ssp", &broken, a_ssv("default", "0.5"));
    let line = line_of(&broken, "</ssd:Connection>");
    assert!(
        e.contains("xml.ssp/SystemStructure.ssd: not well-formed XML")
            && e.contains(&format!("{line}:")),
        "{e}"
    );

    let unknown = good.replace(r#"endConnector="u""#, r#"endConnector="z""#);
    let e = refused(dir.path(), "conn.ssp", &unknown, a_ssv("default", "0.5"));
    let line = line_of(&unknown, r#"endConnector="z""#);
    assert!(
        e.contains(&format!("conn.ssp/SystemStructure.ssd:{line}: connection: unknown connector `z` of component `b`")),
        "{e}"
    );

    let ssv = a_ssv("default", "0.5").replace(r#"name="k""#, r#"name="gain""#);
    let e = refused(dir.path(), "param.ssp", &good, ssv);
    assert!(
        e.contains(
            "param.ssp/resources/a.ssv:6: parameter `gain`: component `a` has no variable `gain`"
        ),
        "{e}"
    );

    let ssv = a_ssv("default", "0.5").replace(
        r#"<ssv:Boolean value="true"/>"#,
        r#"<ssv:String value="yes"/>"#,
    );
    let e = refused(dir.path(), "type.ssp", &good, ssv);
    assert!(
        e.contains("type.ssp/resources/a.ssv:8: parameter `active`:") && e.contains("Boolean"),
        "{e}"
    );
}

/// Zip bombs: an archive whose entries declare more than MAX_UNPACKED_BYTES, one with more
/// than MAX_ENTRIES entries, and an SSD that inflates past MAX_XML_BYTES (64 MiB of spaces
/// deflated to a few hundred KiB) are refused before anything is unpacked.
#[test]
fn zip_bombs_are_refused_by_the_ceilings() {
    let dir = common::tempdir();
    let o = opts(Sets::One, None);
    // Two small stored entries whose central-directory sizes are patched to ~4 GiB each.
    let path = dir.path().join("declared.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for name in ["SystemStructure.ssd", "resources/x.bin"] {
        z.start_file(name, stored).unwrap();
        z.write_all(b"0123456789").unwrap();
    }
    z.finish().unwrap();
    let mut bytes = std::fs::read(&path).unwrap();
    let sig = [0x50u8, 0x4b, 0x01, 0x02];
    let heads: Vec<usize> = bytes
        .windows(4)
        .enumerate()
        .filter(|(_, w)| *w == sig)
        .map(|(i, _)| i)
        .collect();
    assert_eq!(heads.len(), 2);
    for h in heads {
        bytes[h + 24..h + 28].copy_from_slice(&0xFFFF_FFF0u32.to_le_bytes());
    }
    std::fs::write(&path, bytes).unwrap();
    let e = import_error(&path, &o);
    assert!(
        e.contains("declared.ssp: the archive unpacks to 8589934560 bytes")
            && e.contains("zip bomb"),
        "{e}"
    );

    let many: Vec<(String, Vec<u8>)> = (0..=import::MAX_ENTRIES)
        .map(|i| (format!("f{i}"), Vec::new()))
        .collect();
    let refs: Vec<(&str, Vec<u8>)> = many.iter().map(|(n, b)| (n.as_str(), b.clone())).collect();
    let path = zip(&dir.path().join("many.ssp"), &refs);
    let e = import_error(&path, &o);
    assert!(
        e.contains("many.ssp: 4097 entries, more than the 4096"),
        "{e}"
    );

    let huge = vec![b' '; import::MAX_XML_BYTES as usize + 1];
    let path = dir.path().join("inflate.ssp");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    z.start_file(
        "SystemStructure.ssd",
        zip::write::SimpleFileOptions::default(),
    )
    .unwrap();
    z.write_all(&huge).unwrap();
    z.finish().unwrap();
    assert!(std::fs::metadata(&path).unwrap().len() < 1 << 20);
    let e = import_error(&path, &o);
    assert!(
        e.contains("inflate.ssp/SystemStructure.ssd: larger than the 67108864 bytes allowed"),
        "{e}"
    );
}

/// Parameter sets: a component bound to two sets (`slow`, `fast`). Without a name a single
/// run is refused listing both; `--parameter-set fast` equals the TOML scenario with fast's
/// T; an unknown name lists the sets; the sweep runs each set as one run, in order, each
/// equal to its TOML run.
#[test]
fn parameter_sets_choose_a_run_or_become_a_sweep() {
    let dir = common::tempdir();
    let path = two_sets(dir.path());
    let e = import_error(&path, &opts(Sets::One, None));
    assert!(
        e.contains("several parameter sets: slow, fast; choose one with --parameter-set NAME"),
        "{e}"
    );
    let e = import_error(&path, &opts(Sets::One, Some("medium")));
    assert!(e.contains("--parameter-set medium: no such parameter set (the bindings carry: slow, fast, b-values)"), "{e}");

    let got = run_ssp(
        &path,
        &opts(Sets::One, Some("fast")),
        &dir.path().join("fast"),
    );
    let fast = run_toml(
        dir.path(),
        &lags_toml(0.25, ""),
        &dir.path().join("toml-fast"),
    );
    assert_eq!(got, fast);
    let slow = run_toml(
        dir.path(),
        &lags_toml(2.0, ""),
        &dir.path().join("toml-slow"),
    );
    assert_ne!(slow, fast);

    let (s, fmus) = import::load(&path, &opts(Sets::Every, None)).unwrap();
    let out = dir.path().join("sweep");
    let o = batch::SweepOptions {
        jobs: 1,
        subset: batch::Subset::All,
        mode: run::Mode::Fmi,
        traces: run::Traces::Csv,
        run_files: run::RunFiles::All,
        reuse: true,
        progress: false,
    };
    let rep = batch::sweep(&s, &fmus, &out, &o, &NoHook).unwrap();
    assert!(rep.failed.is_empty(), "{:?}", rep.failed);
    assert_eq!(rep.runs, 2);
    let mut runs: Vec<PathBuf> = std::fs::read_dir(out.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    runs.sort();
    assert_eq!(
        std::fs::read_to_string(runs[0].join("results.csv")).unwrap(),
        slow
    );
    assert_eq!(
        std::fs::read_to_string(runs[1].join("results.csv")).unwrap(),
        fast
    );
}

/// cosim's annotation (design of issue 16: a TOML fragment in CDATA with the scenario keys
/// SSP cannot say): `record` and `output` give the columns and the file name; equal to the
/// TOML scenario with the same keys. A record entry naming a missing variable is reported at
/// its own line of the SSD.
#[test]
fn the_cosim_annotation_carries_record_and_output() {
    let dir = common::tempdir();
    let note = |record: &str| {
        format!(
            r#"<ssc:Annotations><ssc:Annotation type="org.hybrid-fmi.cosim"><cosim:Scenario xmlns:cosim="https://example.invalid/hybrid-fmi/cosim"><![CDATA[
description = "two lags"
output = "lags.csv"
record = [
  "b.y",
  "{record}",
]
]]></cosim:Scenario></ssc:Annotation></ssc:Annotations>"#
        )
    };
    let text = ssd(
        &components(A_FILE, B_INLINE),
        CONNECT,
        &note("a.e[1..2]"),
        OSP_STEP,
        UNITS,
    );
    let path = ssp(
        dir.path(),
        "note.ssp",
        &text,
        &[("resources/a.ssv", a_ssv("default", "0.5"))],
    );
    let (s, fmus) = import::load(&path, &opts(Sets::One, None)).unwrap();
    assert_eq!(s.output, "lags.csv");
    let got = run_csv(&s, &fmus, &dir.path().join("ssp"));
    let want = run_toml(
        dir.path(),
        &lags_toml(
            0.5,
            "output = \"lags.csv\"\nrecord = [\"b.y\", \"a.e[1..2]\"]",
        ),
        &dir.path().join("toml"),
    );
    assert_eq!(got, want);
    assert!(
        got.starts_with("\"time\",\"b.y\",\"a.e[1]\",\"a.e[2]\"\n"),
        "{}",
        &got[..60]
    );

    let text = ssd(
        &components(A_FILE, B_INLINE),
        CONNECT,
        &note("a.nothing"),
        OSP_STEP,
        UNITS,
    );
    let line = line_of(&text, "\"a.nothing\"");
    let path = ssp(
        dir.path(),
        "bad-note.ssp",
        &text,
        &[("resources/a.ssv", a_ssv("default", "0.5"))],
    );
    let (s, fmus) = import::load(&path, &opts(Sets::One, None)).unwrap();
    let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
    assert!(
        e.contains(&format!("bad-note.ssp/SystemStructure.ssd:{line}")) && e.contains("nothing"),
        "{e}"
    );
}

/// The command line (`orchestrator::cli`, what `cosim` runs): `run X.ssp --parameter-set
/// fast` writes the results.csv of the TOML scenario with fast's values (run through the same
/// command), `run` without a set is refused naming the sets, `check` validates both sets and
/// `sweep` runs them.
#[test]
fn the_command_line_loads_ssp_files() {
    use orchestrator::cli::{Command, Global, execute};
    let dir = common::tempdir();
    let path = two_sets(dir.path());
    let run = |scenario: &Path, out: &str, set: Option<&str>| {
        let global = Global {
            parameter_set: set.map(str::to_string),
            ..Global::default()
        };
        let command = Command::Run {
            scenario: scenario.to_path_buf(),
            out: dir.path().join(out),
            native: false,
            traces: Default::default(),
            limits: limits(),
        };
        execute(command, &global, &NoHook).map_err(|e| format!("{e:#}"))
    };
    run(&path, "fast", Some("fast")).unwrap();
    let toml = common::write_scenario(dir.path(), "fast.toml", &lags_toml(0.25, ""));
    run(&toml, "toml", None).unwrap();
    let read = |d: &str| std::fs::read(dir.path().join(d).join("results.csv")).unwrap();
    assert_eq!(read("fast"), read("toml"));
    let e = run(&path, "none", None).unwrap_err();
    assert!(e.contains("several parameter sets: slow, fast"), "{e}");

    let check = Command::Check {
        scenario: path.clone(),
        independence: false,
        out: None,
        output: Default::default(),
        limits: limits(),
    };
    execute(check, &Global::default(), &NoHook).unwrap();
    let sweep = sweep_command(&path, dir.path().join("sweep"));
    execute(sweep, &Global::default(), &NoHook).unwrap();
    let summary = std::fs::read_to_string(dir.path().join("sweep/summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 3, "{summary}");
}

/// Mutated SSDs and SSVs (seeded byte flips, deletions, insertions of XML punctuation and
/// truncations of a valid pair) never panic the importer: each is imported or refused with an
/// error naming the package (the property the CLI's "nothing panics on bad input" needs).
#[test]
fn mutated_ssds_never_panic() {
    let dir = common::tempdir();
    let text = ssd(&components(A_FILE, B_INLINE), CONNECT, "", OSP_STEP, UNITS);
    let ssv = a_ssv("default", "0.5");
    let fmu = fmu_bytes();
    let mut state: u64 = 0x5eed;
    let mut next = move |n: usize| {
        // SplitMix64 (Steele, Lea and Flood 2014).
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) % n as u64) as usize
    };
    let (mut accepted, mut refused) = (0, 0);
    for i in 0..120 {
        let (mut a, mut b) = (text.as_bytes().to_vec(), ssv.as_bytes().to_vec());
        let target = if i % 3 == 2 { &mut b } else { &mut a };
        for _ in 0..1 + next(4) {
            let at = next(target.len());
            match next(4) {
                0 => target[at] = b"<>\"=/&x0 .:"[next(11)],
                1 => {
                    target.remove(at);
                }
                2 => target.insert(at, b"<>\"'/]"[next(6)]),
                _ => target.truncate(at),
            }
        }
        let path = zip(
            &dir.path().join(format!("m{i}.ssp")),
            &[
                ("SystemStructure.ssd", a),
                ("resources/FirstOrder.fmu", fmu.clone()),
                ("resources/a.ssv", b),
            ],
        );
        match import::load(&path, &opts(Sets::One, None)) {
            Ok(_) => accepted += 1,
            Err(e) => {
                let e = format!("{e:#}");
                assert!(e.contains(&format!("m{i}.ssp")), "{e}");
                refused += 1;
            }
        }
    }
    assert!(refused > 60, "{refused} refused, {accepted} accepted");
}

/// The round trip through cosim's own exporter (`cosim export`, branch sspexport): the two-lag
/// TOML scenario (every value type, an enumeration) exported and run as an .ssp writes the
/// TOML run's results.csv byte for byte; its sweep over `a.T`, exported as one parameter set
/// per run, sweeps to the TOML sweep's results run by run.
#[test]
fn the_exporters_archives_run_as_their_toml_scenarios() {
    use orchestrator::cli::{Command, Global, execute};
    let dir = common::tempdir();
    let go = |c: Command| {
        execute(c, &Global::default(), &NoHook)
            .map_err(|e| format!("{e:#}"))
            .unwrap()
    };
    let export = |scenario: &Path, name: &str| {
        let archive = dir.path().join(name);
        go(Command::Export {
            scenario: scenario.to_path_buf(),
            ssp: archive.clone(),
            setpoint_fmu: None,
            max_runs: 10,
        });
        archive
    };
    let toml = common::write_scenario(dir.path(), "lags.toml", &lags_toml(0.5, ""));
    let archive = export(&toml, "lags.ssp");
    for (scenario, out) in [(&toml, "toml"), (&archive, "ssp")] {
        go(Command::Run {
            scenario: scenario.clone(),
            out: dir.path().join(out),
            native: false,
            traces: Default::default(),
            limits: limits(),
        });
    }
    let read = |p: PathBuf| std::fs::read(p).unwrap();
    assert_eq!(
        read(dir.path().join("ssp/results.csv")),
        read(dir.path().join("toml/results.csv"))
    );

    let swept = lags_toml(0.5, "").replacen(
        "[[instances]]",
        "[sweep]\n\"a.T\" = [0.25, 2.0]\n\n[[instances]]",
        1,
    );
    let swept = common::write_scenario(dir.path(), "sweep.toml", &swept);
    let archive = export(&swept, "sweep.ssp");
    let runs = |scenario: &Path, out: &str| {
        go(sweep_command(scenario, dir.path().join(out)));
        let mut r: Vec<PathBuf> = std::fs::read_dir(dir.path().join(out).join("runs"))
            .unwrap()
            .map(|e| e.unwrap().path().join("results.csv"))
            .collect();
        r.sort();
        r.into_iter().map(read).collect::<Vec<_>>()
    };
    let (want, got) = (runs(&swept, "toml-sweep"), runs(&archive, "ssp-sweep"));
    assert_eq!(want.len(), 2);
    assert_ne!(want[0], want[1]);
    assert_eq!(got, want);
}

/// `[[checks]]` in cosim's annotation with `reference` CSVs that are files of the package
/// (unpacked with the FMUs): the reference of the TOML run of the same system passes the
/// band rule, the TOML run with another time constant (T = 2 instead of 0.5) fails it, and a
/// reference missing from the archive is an error naming it.
#[test]
fn check_references_are_read_from_the_package() {
    let dir = common::tempdir();
    let same = run_toml(dir.path(), &lags_toml(0.5, ""), &dir.path().join("same"));
    let other = run_toml(dir.path(), &lags_toml(2.0, ""), &dir.path().join("other"));
    let note = r#"<ssd:Annotations><ssc:Annotation type="org.hybrid-fmi.cosim"><cosim:Scenario xmlns:cosim="https://example.invalid/hybrid-fmi/cosim"><![CDATA[
[[checks]]
name = "same"
reference = "resources/same.csv"

[[checks]]
name = "other"
reference = "./resources/other.csv"
]]></cosim:Scenario></ssc:Annotation></ssd:Annotations>"#;
    let text = ssd(
        &components(A_FILE, B_INLINE),
        CONNECT,
        note,
        OSP_STEP,
        UNITS,
    );
    let ssv = ("resources/a.ssv", a_ssv("default", "0.5"));
    let path = ssp(
        dir.path(),
        "checks.ssp",
        &text,
        &[
            ssv.clone(),
            ("resources/same.csv", same),
            ("resources/other.csv", other),
        ],
    );
    let (s, fmus) = import::load(&path, &opts(Sets::One, None)).unwrap();
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    let out = dir.path().join("ssp");
    let r = run::execute(&p, run::Mode::Fmi, &out, false, &NoHook).unwrap();
    let verdicts: Vec<(&str, bool)> = r
        .metrics
        .checks
        .iter()
        .map(|v| (v.name.as_str(), v.passed))
        .collect();
    assert_eq!(verdicts, [("same", true), ("other", false)]);

    let path = ssp(dir.path(), "noref.ssp", &text, &[ssv]);
    let e = import_error(&path, &opts(Sets::One, None));
    assert!(
        e.contains("checks[1]: reference") && e.contains("no entry `resources/same.csv`"),
        "{e}"
    );
}
