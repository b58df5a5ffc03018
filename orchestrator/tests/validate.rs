//! Validation before the first step: every kind of error, each message naming the scenario
//! key or line.

mod common;

use std::path::Path;

use common::*;
use orchestrator::{plan, scenario::Scenario};

const HEAD: &str = "stop = 1.0\nstep = 0.005\n";

/// Validates `body` (appended to a header) with instances `a` and `b` of `fmu_a` / the
/// example; returns the error text, or the warnings when it is valid.
fn check_with(dir: &Path, fmu_a: &Path, top: &str, body: &str) -> Result<Vec<String>, String> {
    let text = format!(
        "{HEAD}{top}\n[[instances]]\nname = \"a\"\nfmu = \"{}\"\n{body}\n[[instances]]\nname = \"b\"\nfmu = \"{}\"\n",
        fmu_a.display(),
        example_fmu().display()
    );
    let path = dir.join("s.toml");
    std::fs::write(&path, &text).unwrap();
    let s = Scenario::load(&path).map_err(|e| format!("{e:#}"))?;
    let fmus = plan::load_fmus(&s).map_err(|e| format!("{e:#}"))?;
    plan::build(&s, &fmus, &[], &[])
        .map(|p| p.warnings)
        .map_err(|e| format!("{e:#}"))
}

fn check(top: &str, body: &str) -> Result<Vec<String>, String> {
    let dir = tempdir();
    check_with(dir.path(), &example_fmu(), top, body)
}

fn fails(top: &str, body: &str, needles: &[&str]) {
    let e = check(top, body).expect_err("should fail validation");
    for n in needles {
        assert!(e.contains(n), "`{n}` missing in:\n{e}");
    }
}

/// The plan of `body` (as in [`check_with`], the example FMU twice) with `probes`.
fn plan_of(top: &str, body: &str, probes: &[(usize, String)]) -> Result<plan::Plan, String> {
    let dir = tempdir();
    let text = format!(
        "{HEAD}{top}\n[[instances]]\nname = \"a\"\nfmu = \"{0}\"\n{body}\n[[instances]]\nname = \"b\"\nfmu = \"{0}\"\n",
        example_fmu().display()
    );
    let path = dir.path().join("s.toml");
    std::fs::write(&path, &text).unwrap();
    let s = Scenario::load(&path).map_err(|e| format!("{e:#}"))?;
    let fmus = plan::load_fmus(&s).map_err(|e| format!("{e:#}"))?;
    plan::build(&s, &fmus, &[], probes).map_err(|e| format!("{e:#}"))
}

fn undriven_warnings(w: &[String]) -> Vec<&String> {
    w.iter()
        .filter(|w| w.contains("driven by no connection"))
        .collect()
}

/// Inputs that nothing drives and that have no start value are one warning for the whole
/// scenario, naming every instance's; `undriven` silences it for the inputs it lists.
#[test]
fn undriven_inputs_are_one_warning_per_scenario_unless_declared() {
    let w = check("", "").unwrap();
    let u = undriven_warnings(&w);
    assert_eq!(u.len(), 1, "{w:?}");
    assert!(
        u[0].contains("s.toml: ") && u[0].contains("`undriven`") && u[0].ends_with(": a.u, b.u"),
        "{w:?}"
    );
    let w = check("connections = [\"a.y -> b.u\"]", "").unwrap();
    let u = undriven_warnings(&w);
    assert!(u.len() == 1 && u[0].ends_with(": a.u"), "{w:?}");
    // A start value counts as driving an input.
    let w = check("connections = [\"a.y -> b.u\"]", "start.u = 1.0").unwrap();
    assert!(undriven_warnings(&w).is_empty(), "{w:?}");
    // Declared: silent; the rest is still named.
    let w = check("undriven = [\"a.u\"]", "").unwrap();
    let u = undriven_warnings(&w);
    assert!(u.len() == 1 && u[0].ends_with(": b.u"), "{w:?}");
    let w = check("undriven = [\"a.u\", \"b.u\"]", "").unwrap();
    assert!(undriven_warnings(&w).is_empty(), "{w:?}");
    // Also with a start value (it stays at its start value on purpose).
    let w = check("undriven = [\"a.u\", \"b.u\"]", "start.u = 1.0").unwrap();
    assert!(undriven_warnings(&w).is_empty(), "{w:?}");
}

/// An `undriven` entry must name inputs that nothing drives.
#[test]
fn undriven_entries_name_inputs_that_nothing_drives() {
    fails(
        "undriven = [\"a.nope\"]",
        "",
        &["undriven[1] (", "s.toml:3", "no variable `nope`"],
    );
    fails(
        "undriven = [\"zz.u\"]",
        "",
        &["undriven[1]", "no instance `zz`"],
    );
    fails(
        "undriven = [\"a.u\", \"a.e\"]",
        "",
        &[
            "undriven[2]",
            "`a.e[1]` is an output, not an input",
            "`a.e[2]` is an output",
        ],
    );
    fails(
        "undriven = [\"a.k\"]",
        "",
        &["undriven[1]", "`a.k` is a parameter, not an input"],
    );
    fails(
        "connections = [\"a.y -> b.u\"]\nundriven = [\"b.u\"]",
        "",
        &[
            "undriven[1] (",
            "s.toml:4",
            "the input `b.u` is driven by connections[1]",
        ],
    );
    let src = "[[sources]]\ntype = \"constant\"\ntarget = \"a.u\"\nvalue = 1.0\n";
    let e = check(&format!("undriven = [\"a.u\"]\n{src}"), "").unwrap_err();
    assert!(e.contains("`a.u` is driven by sources[1]"), "{e}");
}

/// A variant inherits its base's `undriven` (and cannot set its own).
#[test]
fn variants_inherit_undriven() {
    let dir = tempdir();
    let base = format!(
        "{HEAD}undriven = [\"a.u\"]\n[[instances]]\nname = \"a\"\nfmu = \"{}\"\n",
        example_fmu().display()
    );
    std::fs::write(dir.path().join("base.toml"), base).unwrap();
    let path = write_scenario(
        dir.path(),
        "v.toml",
        "extends = \"base.toml\"\nstop = 2.0\n",
    );
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    assert!(
        undriven_warnings(&p.warnings).is_empty(),
        "{:?}",
        p.warnings
    );
    let bad = write_scenario(
        dir.path(),
        "bad.toml",
        "extends = \"base.toml\"\nundriven = []\n",
    );
    let e = format!("{:#}", Scenario::load(&bad).unwrap_err());
    assert!(e.contains("undriven"), "{e}");
}

#[test]
fn unknown_instances_and_variables() {
    fails(
        "connections = [\"nope.y -> b.u\"]",
        "",
        &["connections[1] (", "s.toml:3", "no instance `nope`"],
    );
    fails(
        "connections = [\"a.zz -> b.u\"]",
        "",
        &["connections[1]", "no variable `zz`", "instance `a`"],
    );
    fails(
        "connections = [\"a.y b.u\"]",
        "",
        &[
            "connections[1]",
            "expected `instance.output -> instance.input`",
        ],
    );
    fails(
        "record = [\"a.nothing\"]",
        "",
        &["record[1]", "no variable `nothing`"],
    );
}

#[test]
fn causality_type_and_length_mismatches() {
    fails(
        "connections = [\"a.u -> b.u\"]",
        "",
        &["connections[1]", "`a.u` is an input, not an output"],
    );
    fails(
        "connections = [\"a.y -> b.y\"]",
        "",
        &["`b.y` is an output, not an input"],
    );
    fails(
        "connections = [\"a.steps -> b.u\"]",
        "",
        &["type mismatch", "`a.steps` is Integer", "`b.u` is Real"],
    );
    fails(
        "connections = [\"a.e[1..2] -> b.u\"]",
        "",
        &["different lengths (2 and 1 elements)"],
    );
    fails(
        "connections = [\"a.e -> b.u\"]",
        "",
        &["different lengths (2 and 1 elements)"],
    );
    fails(
        "connections = [\"a.e[1..3] -> b.u\"]",
        "",
        &["no variable `e[3]`"],
    );
}

#[test]
fn inputs_driven_twice() {
    fails(
        "connections = [\"a.y -> b.u\", \"b.y -> b.u\"]",
        "",
        &[
            "connections[2]",
            "`b.u` is driven twice (also by connections[1])",
        ],
    );
    let src = "[[sources]]\ntype = \"constant\"\ntarget = \"b.u\"\nvalue = 1.0\n";
    let e = check(&format!("connections = [\"a.y -> b.u\"]\n{src}"), "").expect_err("driven twice");
    assert!(
        e.contains("sources[1] (") && e.contains("driven twice (also by connections[1])"),
        "{e}"
    );
}

#[test]
fn sources_drive_inputs_of_the_right_type() {
    let src = |target: &str, value: &str| {
        format!("[[sources]]\ntype = \"constant\"\ntarget = \"{target}\"\nvalue = {value}\n")
    };
    fails(
        &src("a.y", "1.0"),
        "",
        &[
            "sources[1] (",
            "s.toml:3",
            "`a.y` is an output; a source drives inputs",
        ],
    );
    fails(
        &src("a.u", "\"x\""),
        "",
        &[
            "sources[1]",
            "`u` is a Real variable, the value is a TOML string",
        ],
    );
    let mj = "[[sources]]\ntype = \"minimum_jerk\"\nposition = \"a.u\"\nrelative_to = \"b.e[1..2]\"\nwaypoints = [{ t = 0, pose = [0] }, { t = 1, pose = [1] }]\n";
    fails(
        mj,
        "",
        &[
            "sources[1]",
            "relative_to = \"b.e[1..2]\" has 2 elements, position has 1",
        ],
    );
    let mj = "[[sources]]\ntype = \"minimum_jerk\"\nposition = \"a.u\"\nwaypoints = [{ t = 0, pose = [0, 1] }]\n";
    fails(mj, "", &["waypoints have 2 pose elements, position has 1"]);
    let table = "[[sources]]\ntype = \"table\"\ntarget = \"a.u\"\ntime = [0, 1]\nvalues = [1]\n";
    fails(
        table,
        "",
        &["sources[1]", "`time` and `values` need the same"],
    );
}

/// Probes are read slots named `instance.variable`; an instance index out of range, an
/// unknown variable and a String are problems naming the probe.
#[test]
fn probes_are_validated_like_the_scenario() {
    let probes = |list: &[(usize, &str)]| -> Vec<(usize, String)> {
        list.iter().map(|(i, n)| (*i, n.to_string())).collect()
    };
    let p = plan_of(
        "",
        "",
        &probes(&[(0, "y"), (1, "steps"), (1, "k"), (0, "y")]),
    )
    .unwrap();
    let names: Vec<&str> = p.probes.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["a.y", "b.steps", "b.k", "a.y"]);
    assert_eq!(p.probes[0].1, p.probes[3].1, "one read slot per variable");
    assert_eq!(p.probes[1].1.kind, plan::Kind::Int);
    let e = plan_of("", "", &probes(&[(2, "y"), (0, "nope"), (1, "label")])).unwrap_err();
    for needle in [
        "3 problem(s)",
        "probes[1] (instance 2, `y`): no instance 2; the scenario has 2",
        "probes[2] (instance 0, `nope`): no variable `nope` in instance `a`",
        "probes[3] (instance 1, `label`): `b.label` is a String",
    ] {
        assert!(e.contains(needle), "`{needle}` missing in:\n{e}");
    }
}

/// Sources drive tunable parameters (their value at t_0 becoming the start value), not fixed
/// ones; a driven parameter takes no start value and no `relative_to`.
#[test]
fn sources_drive_tunable_parameters() {
    let table = |target: &str| {
        format!(
            "[[sources]]\ntype = \"table\"\ntarget = \"{target}\"\ntime = [0.0, 0.5]\nvalues = [1.5, 3.0]\ninterpolation = \"hold\"\n"
        )
    };
    let p = plan_of(&table("a.k"), "", &[]).unwrap();
    let a = &p.instances[0];
    let k = a
        .starts
        .iter()
        .find(|s| s.name == "k")
        .expect("k's start value");
    assert_eq!(k.value, fmi2_slave::Scalar::Real(1.5));
    assert!(p.columns.iter().any(|c| c.name == "a.k"));
    assert_eq!(p.sources[0].target_names, ["a.k"]);
    // Integer and Boolean tunable parameters through a constant.
    let constant = "[[sources]]\ntype = \"constant\"\ntarget = \"b.substeps\"\nvalue = 3\n\
                    [[sources]]\ntype = \"constant\"\ntarget = \"b.active\"\nvalue = false\n";
    let p = plan_of(constant, "", &[]).unwrap();
    let b = &p.instances[1].starts;
    assert!(
        b.iter()
            .any(|s| s.name == "substeps" && s.value == fmi2_slave::Scalar::Integer(3))
            && b.iter()
                .any(|s| s.name == "active" && s.value == fmi2_slave::Scalar::Boolean(false)),
        "{b:?}"
    );

    fails(
        &table("a.y0"),
        "",
        &[
            "sources[1] (",
            "s.toml:3",
            "`a.y0` is a fixed parameter, settable only before initialization; a source drives inputs and tunable parameters",
        ],
    );
    fails(
        &table("a.e[1]"),
        "",
        &["`a.e[1]` is an output; a source drives inputs and tunable parameters"],
    );
    fails(
        &table("a.k"),
        "start.k = 2.0",
        &[
            "sources[1]",
            "the tunable parameter `a.k` also has a start value (instances[1] (`a`).start.\"k\")",
        ],
    );
    let mj = "[[sources]]\ntype = \"minimum_jerk\"\nposition = \"a.k\"\nrelative_to = \"b.y\"\nwaypoints = [{ t = 0, pose = [0] }, { t = 1, pose = [1] }]\n";
    fails(
        mj,
        "",
        &["sources[1]", "relative_to = \"b.y\": `a.k` is a parameter"],
    );
    let twice = format!("{}{}", table("a.k"), table("a.k"));
    fails(
        &twice,
        "",
        &[
            "sources[2]",
            "the parameter `a.k` is driven twice (also by sources[1])",
        ],
    );
}

#[test]
fn start_values_must_be_settable_and_well_typed() {
    fails(
        "",
        "start.y = 1.0",
        &[
            "instances[1] (`a`).start.\"y\"",
            "cannot be given a start value",
            "initial = calculated",
        ],
    );
    fails(
        "",
        "start.method = \"rk4\"",
        &[
            "start.\"method\"",
            "`rk4` is not an item of enumeration Method",
            "exact (1), euler (2)",
        ],
    );
    fails(
        "",
        "start.method = 7",
        &["7 is not a value of enumeration Method"],
    );
    fails(
        "",
        "start.substeps = 1.5",
        &[
            "start.\"substeps\"",
            "`substeps` is a Integer variable, the value is a TOML float",
        ],
    );
    fails("", "start.active = 1", &["`active` is a Boolean variable"]);
    fails(
        "",
        "start.e = [1.0]",
        &["`e` has 2 elements (e[1]..e[2]), the array has 1 values"],
    );
    fails(
        "",
        "start.k = [1.0, 2.0]",
        &["`k` is a scalar; give one value, not an array"],
    );
    fails(
        "",
        "start.nope = 1.0",
        &["start.\"nope\"", "no variable `nope`"],
    );
    // Valid: an array filling a vector's elements is not possible for outputs, but a string,
    // an enumeration by item name, an integer, a boolean are.
    check(
        "",
        "start = { label = \"x\", method = \"euler\", substeps = 3, active = false, y0 = 2 }",
    )
    .unwrap();
}

#[test]
fn time_grid_and_step_size() {
    let dir = tempdir();
    let e = std::fs::write(
        dir.path().join("s.toml"),
        "stop = 1.0\nstep = 0.3\ninstances = []\n",
    );
    e.unwrap();
    let s = Scenario::load(&dir.path().join("s.toml")).unwrap();
    let err = format!("{:#}", plan::build(&s, &[], &[], &[]).unwrap_err());
    assert!(
        err.contains("not a whole number of steps") && err.contains("no [[instances]]"),
        "{err}"
    );

    // An FMU that cannot handle variable step sizes needs a constant step, not its
    // preferred one (FMI 2.0, section 2.2.5: stepSize is the preferred step): a warning,
    // an error with --strict.
    let fixed = rewrite_fmu(&dir.path().join("Fixed.fmu"), |name, bytes| {
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).unwrap();
            assert!(xml.contains("canHandleVariableCommunicationStepSize=\"true\""));
            Some(
                xml.replace(
                    "canHandleVariableCommunicationStepSize=\"true\"",
                    "canHandleVariableCommunicationStepSize=\"false\"",
                )
                .into_bytes(),
            )
        } else {
            Some(bytes)
        }
    });
    let w = check_with(dir.path(), &fixed, "", "").unwrap();
    assert!(
        w.iter().any(|w| w.contains("instances[1] (`a`)")
            && w.contains("DefaultExperiment stepSize = 0.01")
            && w.contains("cannot handle variable communication step sizes")),
        "{w:?}"
    );
    let mut strict = Scenario::load(&dir.path().join("s.toml")).unwrap();
    strict.strict = true;
    let fmus = plan::load_fmus(&strict).unwrap();
    let e = format!("{:#}", plan::build(&strict, &fmus, &[], &[]).unwrap_err());
    assert!(
        e.contains("instances[1] (`a`)")
            && e.contains("DefaultExperiment stepSize = 0.01")
            && e.contains("an error with --strict"),
        "{e}"
    );
    // With a variable-step FMU the difference is only a warning.
    let w = check("", "").unwrap();
    assert!(w.iter().any(|w| w.contains("stepSize = 0.01")), "{w:?}");
}

#[test]
fn unit_mismatch() {
    let dir = tempdir();
    // y declared in seconds: connecting it to an input in "1" is a unit error.
    let seconds = rewrite_fmu(&dir.path().join("Seconds.fmu"), |name, bytes| {
        if name != "modelDescription.xml" {
            return Some(bytes);
        }
        let xml = String::from_utf8(bytes).unwrap();
        let start = xml.find("name=\"y\"").expect("variable y");
        let (head, tail) = xml.split_at(start);
        Some(format!("{head}{}", tail.replacen("unit=\"1\"", "unit=\"s\"", 1)).into_bytes())
    });
    let e = check_with(dir.path(), &seconds, "connections = [\"a.y -> b.u\"]", "").unwrap_err();
    assert!(
        e.contains("connections[1]") && e.contains("unit mismatch: `a.y` is in s, `b.u` is in 1"),
        "{e}"
    );
}

#[test]
fn toml_errors_name_the_line_and_unknown_keys() {
    let dir = tempdir();
    let p = write_scenario(
        dir.path(),
        "bad.toml",
        "stop = 1.0\nstep = 0.01\n[[instances]]\nname = \"a\"\nfmu = \"{FMU}\"\nstrat = { k = 1 }\n",
    );
    let e = format!("{:#}", Scenario::load(&p).unwrap_err());
    assert!(
        e.contains("line 6") && e.contains("unknown field `strat`"),
        "{e}"
    );
    let p = write_scenario(dir.path(), "bad2.toml", "stop = 1.0\nstep = = 0.01\n");
    let e = format!("{:#}", Scenario::load(&p).unwrap_err());
    assert!(e.contains("line 2"), "{e}");
}

#[test]
fn an_fmu_instantiable_once_per_process_cannot_have_two_instances() {
    let dir = tempdir();
    let once = rewrite_fmu(&dir.path().join("Once.fmu"), |name, bytes| {
        if name != "modelDescription.xml" {
            return Some(bytes);
        }
        let xml = String::from_utf8(bytes).unwrap();
        Some(
            xml.replace(
                "canBeInstantiatedOnlyOncePerProcess=\"false\"",
                "canBeInstantiatedOnlyOncePerProcess=\"true\"",
            )
            .into_bytes(),
        )
    });
    let text = format!(
        "{HEAD}[[instances]]\nname = \"a\"\nfmu = \"{0}\"\n[[instances]]\nname = \"b\"\nfmu = \"{0}\"\n",
        once.display()
    );
    let path = dir.path().join("once.toml");
    std::fs::write(&path, text).unwrap();
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
    assert!(
        e.contains("instances[2] (`b`)") && e.contains("only once per process"),
        "{e}"
    );
}

/// A sweep's plans from a template ([`plan::Template`]) against [`plan::build`] of each run,
/// the independent reference: the same plan (its Debug form, every field) for valid values
/// of the template's keys and for other keys; the same error for a value of the wrong type
/// and for an unknown variable.
#[test]
fn template_plans_are_the_plans_build_gives() {
    let dir = tempdir();
    let text = LAG
        .replace("{EXTRA}", "")
        .replace("{FMU}", &example_fmu().display().to_string());
    let path = write_scenario(dir.path(), "s.toml", &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let probes = [(0, "y".to_string())];
    let run =
        |k: toml::Value, t: toml::Value| vec![("lag.k".to_string(), k), ("lag.T".to_string(), t)];
    let template = plan::Template::new(&s, &fmus, &run(3.0.into(), 0.25.into()), &probes);
    let both = |values: &[(String, toml::Value)]| {
        let direct = plan::build(&s, &fmus, values, &probes).map(|p| format!("{p:?}"));
        let templated = template.build(values).map(|p| format!("{p:?}"));
        (
            direct.map_err(|e| format!("{e:#}")),
            templated.map_err(|e| format!("{e:#}")),
        )
    };
    for values in [
        run(5.0.into(), 0.75.into()),
        run(3.0.into(), 0.25.into()),
        run(7.into(), 1.5.into()),
        vec![("lag.k".to_string(), 4.0.into())],
    ] {
        let (direct, templated) = both(&values);
        assert_eq!(templated.unwrap(), direct.unwrap(), "{values:?}");
    }
    // The template's plan is not the one of other values: the comparison can fail.
    assert_ne!(
        both(&run(5.0.into(), 0.75.into())).0.unwrap(),
        format!(
            "{:?}",
            plan::build(&s, &fmus, &run(3.0.into(), 0.25.into()), &probes).unwrap()
        )
    );
    for values in [
        run("fast".into(), 0.75.into()),
        vec![
            ("lag.nope".to_string(), 4.0.into()),
            ("lag.T".to_string(), 0.5.into()),
        ],
    ] {
        let (direct, templated) = both(&values);
        let e = direct.expect_err("a refused run");
        assert_eq!(templated.expect_err("refused too"), e, "{values:?}");
    }
}
