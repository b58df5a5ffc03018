//! Importing a .fmu: open the archive (the `fmi` crate unpacks it), read its model
//! description, and check what can be checked before instantiation, with errors that say
//! what is wrong with which file.

use std::io::Read;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

use crate::description::ModelDescription;

/// An imported FMU: the unpacked archive and its model description. `Send + Sync`: every
/// worker thread instantiates its own instances from it.
pub struct Fmu {
    /// Absolute path of the .fmu.
    pub path: PathBuf,
    pub import: Fmi2Import,
    pub description: ModelDescription,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Fmu({})", self.path.display())
    }
}

/// Reads modelDescription.xml out of the archive ourselves first: the `fmi` crate's errors
/// for a file that is not a zip or lacks the description are terse.
fn read_description_xml(path: &Path) -> Result<String> {
    let file =
        std::fs::File::open(path).with_context(|| format!("cannot open FMU {}", path.display()))?;
    let mut zip = zip::ZipArchive::new(file).with_context(|| {
        format!(
            "{} is not an FMU: not a readable zip archive",
            path.display()
        )
    })?;
    let mut entry = zip.by_name("modelDescription.xml").with_context(|| {
        format!(
            "{}: the archive has no modelDescription.xml",
            path.display()
        )
    })?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .with_context(|| format!("{}: cannot read modelDescription.xml", path.display()))?;
    Ok(xml)
}

/// The functions of FMI 2.0 Co-Simulation (and the common ones) a binary must export.
pub const CS_FUNCTIONS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Loads the binary and checks that it exports every FMI 2.0 CS function (the `fmi` crate
/// would panic on the first call of a missing one).
fn check_symbols(binary: &Path) -> Result<()> {
    // SAFETY: loading the FMU's library runs its initializers, as instantiation would.
    let lib = unsafe { libloading::Library::new(binary) }
        .map_err(|e| anyhow::anyhow!("cannot load {}: {e}", binary.display()))?;
    let missing: Vec<&str> = CS_FUNCTIONS
        .iter()
        .copied()
        .filter(|name| {
            // SAFETY: only the symbol's presence is checked; it is never called here.
            unsafe { lib.get::<unsafe extern "C" fn()>(name.as_bytes()) }.is_err()
        })
        .collect();
    if !missing.is_empty() {
        bail!(
            "{} does not export the FMI 2.0 function(s) {}",
            binary.display(),
            missing.join(", ")
        );
    }
    Ok(())
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu> {
        let path = std::path::absolute(path)
            .with_context(|| format!("bad FMU path {}", path.display()))?;
        if !path.is_file() {
            bail!("FMU {} does not exist", path.display());
        }
        let xml = read_description_xml(&path)?;
        let description = ModelDescription::parse(&xml)
            .with_context(|| format!("{}: invalid modelDescription.xml", path.display()))?;
        let import: Fmi2Import = fmi::import::from_path(&path)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(|| format!("cannot import FMU {}", path.display()))?;
        let binary = import.archive_path().join(
            import
                .shared_lib_path(&description.model_identifier)
                .map_err(|e| anyhow::anyhow!("{e}"))?,
        );
        if !binary.is_file() {
            let rel = binary
                .strip_prefix(import.archive_path())
                .unwrap_or(&binary)
                .display()
                .to_string();
            bail!(
                "{}: the archive has no binary {rel} for this platform (modelIdentifier `{}`)",
                path.display(),
                description.model_identifier
            );
        }
        check_symbols(&binary).with_context(|| format!("{}: unusable binary", path.display()))?;
        Ok(Fmu {
            path,
            import,
            description,
        })
    }

    /// Where the archive was unpacked (its `resources/` folder is below).
    pub fn unpacked(&self) -> &Path {
        self.import.archive_path()
    }
}
