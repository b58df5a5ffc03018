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
    let file = std::fs::File::open(path).with_context(|| format!("cannot open FMU {}", path.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .with_context(|| format!("{} is not an FMU: not a readable zip archive", path.display()))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .with_context(|| format!("{}: the archive has no modelDescription.xml", path.display()))?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .with_context(|| format!("{}: cannot read modelDescription.xml", path.display()))?;
    Ok(xml)
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu> {
        let path = std::path::absolute(path).with_context(|| format!("bad FMU path {}", path.display()))?;
        if !path.is_file() {
            bail!("FMU {} does not exist", path.display());
        }
        let xml = read_description_xml(&path)?;
        let description = ModelDescription::parse(&xml)
            .with_context(|| format!("{}: invalid modelDescription.xml", path.display()))?;
        let import: Fmi2Import = fmi::import::from_path(&path)
            .map_err(|e| anyhow::anyhow!("{e}"))
            .with_context(|| format!("cannot import FMU {}", path.display()))?;
        let binary = import
            .archive_path()
            .join(import.shared_lib_path(&description.model_identifier).map_err(|e| anyhow::anyhow!("{e}"))?);
        if !binary.is_file() {
            let rel = binary.strip_prefix(import.archive_path()).unwrap_or(&binary).display().to_string();
            bail!(
                "{}: the archive has no binary {rel} for this platform (modelIdentifier `{}`)",
                path.display(),
                description.model_identifier
            );
        }
        Ok(Fmu { path, import, description })
    }

    /// Where the archive was unpacked (its `resources/` folder is below).
    pub fn unpacked(&self) -> &Path {
        self.import.archive_path()
    }
}
