//! The pinned Python environment of the cross-tool tests (`target/venv`).
//!
//! Created on first use from `tests/requirements.txt` and rebuilt whenever that file changes,
//! so a fresh machine with only Rust, a C compiler and Python 3 sets itself up.

use std::path::PathBuf;
use std::process::Command;

use anyhow::{Context, Result, bail};

use crate::{root, run_checked, target_dir};

/// A ready virtual environment.
pub struct Venv {
    pub dir: PathBuf,
}

impl Venv {
    pub fn python(&self) -> PathBuf {
        self.dir.join("bin").join("python")
    }

    /// The directory of libclang for bindgen: a system copy when there is one (bindgen finds
    /// it itself), else the one the pinned PyPI `libclang` wheel ships.
    pub fn libclang_path(&self) -> Option<PathBuf> {
        if std::env::var_os("LIBCLANG_PATH").is_some() || system_libclang() {
            return None;
        }
        let lib = self.dir.join("lib");
        std::fs::read_dir(&lib)
            .ok()?
            .flatten()
            .map(|e| e.path().join("site-packages/clang/native"))
            .find(|p| p.join("libclang.so").exists())
    }
}

fn system_libclang() -> bool {
    let roots = [
        "/usr/lib",
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib64",
        "/usr/local/lib",
    ];
    let has_lib = |dir: &std::path::Path| {
        std::fs::read_dir(dir).is_ok_and(|rd| {
            rd.flatten().any(|e| {
                let name = e.file_name().to_string_lossy().into_owned();
                // libclang.so, libclang.so.14, libclang-14.so.1; not libclang-cpp.
                name.starts_with("libclang.so")
                    || name
                        .strip_prefix("libclang-")
                        .is_some_and(|v| v.starts_with(|c: char| c.is_ascii_digit()))
            })
        })
    };
    roots.iter().any(|r| has_lib(r.as_ref()))
        || std::fs::read_dir("/usr/lib").is_ok_and(|rd| {
            rd.flatten().any(|e| {
                e.file_name().to_string_lossy().starts_with("llvm-")
                    && has_lib(&e.path().join("lib"))
            })
        })
}

/// Creates or reuses `target/venv` with exactly the pinned requirements.
pub fn ensure() -> Result<Venv> {
    let requirements = root().join("tests/requirements.txt");
    let wanted = std::fs::read_to_string(&requirements)
        .with_context(|| format!("cannot read {}", requirements.display()))?;
    let venv = Venv {
        dir: target_dir().join("venv"),
    };
    let stamp = venv.dir.join("requirements.installed");
    if std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted) && venv.python().exists() {
        return Ok(venv);
    }

    let python = std::env::var_os("PYTHON").unwrap_or_else(|| "python3".into());
    let python_shown = PathBuf::from(&python).display().to_string();
    eprintln!(
        "xtask: setting up the pinned Python environment in {}",
        venv.dir.display()
    );
    if venv.dir.exists() {
        std::fs::remove_dir_all(&venv.dir)?;
    }
    let created = Command::new(&python)
        .args(["-m", "venv"])
        .arg(&venv.dir)
        .status();
    match created {
        Ok(s) if s.success() => {}
        Ok(_) => bail!(
            "`{python_shown} -m venv` failed: the venv module is missing. Install it with\n    \
             apt-get install -y python3-venv\n(or set PYTHON to a Python 3.10+ that has it)"
        ),
        Err(e) => bail!(
            "cannot run `{python_shown}` ({e}): the cross-tool tests need Python 3. Install it with\n    \
             apt-get install -y python3 python3-venv\n(or set PYTHON to its path)"
        ),
    }
    run_checked(
        Command::new(venv.python())
            .args([
                "-m",
                "pip",
                "install",
                "--disable-pip-version-check",
                "-q",
                "-r",
            ])
            .arg(&requirements),
    )
    .context("installing the pinned Python test dependencies (needs PyPI)")?;
    std::fs::write(&stamp, wanted)?;
    Ok(venv)
}
