//! Missing and corrupt FMUs give clear errors, not panics: not a zip, truncated, no
//! modelDescription.xml, changed GUID, binary removed, a symbol missing.

mod common;

use std::path::Path;

use common::*;

fn run_error(dir: &Path, fmu: &Path) -> String {
    let scenario = dir.join("s.toml");
    std::fs::write(
        &scenario,
        format!(
            "stop = 0.1\nstep = 0.01\n[[instances]]\nname = \"a\"\nfmu = \"{}\"\n",
            fmu.display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let o = cosim(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success(), "the run should fail");
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!err.contains("panicked"), "{err}");
    err
}

#[test]
fn missing_and_corrupt_fmus() {
    let dir = tempdir();
    let d = dir.path();

    let e = run_error(d, &d.join("Missing.fmu"));
    assert!(
        e.contains("instances[1] (`a`)") && e.contains("does not exist"),
        "{e}"
    );

    let not_zip = d.join("NotZip.fmu");
    std::fs::write(&not_zip, "this is not a zip archive").unwrap();
    let e = run_error(d, &not_zip);
    assert!(e.contains("not a readable zip archive"), "{e}");

    let bytes = std::fs::read(example_fmu()).unwrap();
    let truncated = d.join("Truncated.fmu");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let e = run_error(d, &truncated);
    assert!(e.contains("Truncated.fmu") && e.contains("zip"), "{e}");

    let no_md = rewrite_fmu(&d.join("NoDescription.fmu"), |n, b| {
        (n != "modelDescription.xml").then_some(b)
    });
    let e = run_error(d, &no_md);
    assert!(e.contains("no modelDescription.xml"), "{e}");

    let bad_xml = rewrite_fmu(&d.join("BadXml.fmu"), |n, b| {
        Some(if n == "modelDescription.xml" {
            b[..b.len() / 2].to_vec()
        } else {
            b
        })
    });
    let e = run_error(d, &bad_xml);
    assert!(e.contains("invalid modelDescription.xml"), "{e}");

    let no_binary = rewrite_fmu(&d.join("NoBinary.fmu"), |n, b| {
        (!n.starts_with("binaries/")).then_some(b)
    });
    let e = run_error(d, &no_binary);
    assert!(
        e.contains("has no binary binaries/linux64/FirstOrder.so"),
        "{e}"
    );

    let guid = rewrite_fmu(&d.join("Guid.fmu"), |n, b| {
        if n != "modelDescription.xml" {
            return Some(b);
        }
        let xml = String::from_utf8(b).unwrap();
        let at = xml.find("guid=\"").unwrap() + 6;
        let mut x = xml.into_bytes();
        x[at + 1] = if x[at + 1] == b'0' { b'1' } else { b'0' };
        Some(x)
    });
    let e = run_error(d, &guid);
    assert!(
        e.contains("cannot instantiate `a`") && e.contains("does not match this FMU's GUID"),
        "the FMU's log explains: {e}"
    );

    // A binary that lacks an FMI function: rename the symbol's bytes in the library.
    let no_symbol = rewrite_fmu(&d.join("NoSymbol.fmu"), |n, b| {
        if !n.starts_with("binaries/") {
            return Some(b);
        }
        let needle = b"fmi2DoStep";
        let mut b = b;
        let mut i = 0;
        while i + needle.len() <= b.len() {
            if &b[i..i + needle.len()] == needle {
                b[i + 3] = b'X';
            }
            i += 1;
        }
        Some(b)
    });
    let e = run_error(d, &no_symbol);
    assert!(
        e.contains("does not export the FMI 2.0 function(s) fmi2DoStep"),
        "{e}"
    );
}
