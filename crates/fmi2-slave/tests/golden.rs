//! The checked-in modelDescription.xml of the example (`tests/golden/FirstOrder.xml`) must
//! equal what the code generates: the same mechanism guards `modelDescription/<Id>.xml` of the
//! product FMUs (`cargo xtask fmu` checks every FMU of its list; `--bless` rewrites).

mod common;

use std::path::Path;

#[test]
fn example_model_description_is_current() {
    let d = fmi2_slave::pack::describe(&common::example_library()).expect("describe the example");
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/FirstOrder.xml");
    let bless = std::env::var_os(fmi2_slave::golden::BLESS_VAR).is_some_and(|v| v == "1");
    if let Err(e) = fmi2_slave::golden::check(&d.model_description, &golden, bless) {
        panic!("{e}");
    }
}

#[test]
fn a_changed_interface_is_detected() {
    let d = fmi2_slave::pack::describe(&common::example_library()).unwrap();
    let dir = std::env::temp_dir().join(format!("fmi2-slave-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let golden = dir.join("FirstOrder.xml");
    std::fs::write(
        &golden,
        d.model_description
            .replace("time constant", "time-constant"),
    )
    .unwrap();
    let e = fmi2_slave::golden::check(&d.model_description, &golden, false).unwrap_err();
    assert!(
        e.contains("out of date") && e.contains("time constant") && e.contains("--bless"),
        "{e}"
    );
    fmi2_slave::golden::check(&d.model_description, &golden, true).unwrap();
    fmi2_slave::golden::check(&d.model_description, &golden, false).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn guid_follows_the_interface() {
    let d = fmi2_slave::pack::describe(&common::example_library()).unwrap();
    let guid = d
        .model_description
        .split("guid=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    assert_eq!(guid.len(), 38);
    assert!(guid.starts_with('{') && guid.ends_with('}'));
    // Deterministic: the hash of the description with the GUID left out.
    let without = d.model_description.replace(guid, "@GUID@");
    let h = fmi2_slave::fnv1a_128(without.as_bytes());
    let changed = fmi2_slave::fnv1a_128(without.replace("time constant", "tau").as_bytes());
    assert_ne!(h, changed);
    assert_eq!(&format!("{h:032x}")[..8], &guid[1..9]);
}
