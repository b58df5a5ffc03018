//! A run's results.csv read back by column (the recorder's format: a `time` column, then
//! quoted `instance.variable` names).

use std::path::Path;

use anyhow::{Context, Result, bail};

/// The columns of one results.csv.
pub struct Trace {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Trace {
    pub fn read(path: &Path) -> Result<Trace> {
        let mut reader = csv::Reader::from_path(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let names: Vec<String> = reader
            .headers()
            .with_context(|| format!("{}: no header", path.display()))?
            .iter()
            .map(str::to_string)
            .collect();
        let mut columns = vec![Vec::new(); names.len()];
        for (row, record) in reader.records().enumerate() {
            let record = record.with_context(|| format!("{}: row {}", path.display(), row + 1))?;
            if record.len() != names.len() {
                bail!(
                    "{}: row {} has {} fields, the header {}",
                    path.display(),
                    row + 1,
                    record.len(),
                    names.len()
                );
            }
            for (c, field) in record.iter().enumerate() {
                let v: f64 = field.parse().with_context(|| {
                    format!(
                        "{}: row {}, column `{}`: `{field}` is not a number",
                        path.display(),
                        row + 1,
                        names[c]
                    )
                })?;
                columns[c].push(v);
            }
        }
        Ok(Trace { names, columns })
    }

    /// The column named `name` (e.g. `time`, `controller.n[3]`).
    pub fn col(&self, name: &str) -> Result<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
            .with_context(|| format!("no recorded column `{name}` (record it in the scenario)"))
    }

    /// The trace without its first `n` rows.
    pub fn skip_rows(mut self, n: usize) -> Trace {
        for c in &mut self.columns {
            c.drain(..n.min(c.len()));
        }
        self
    }

    pub fn time(&self) -> Result<&[f64]> {
        self.col("time")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reads the recorder's own format back (quoted header, integers without ".0").
    #[test]
    fn reads_columns_and_names_missing_ones() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("r.csv");
        std::fs::write(&p, "\"time\",\"a.x[3]\",\"a.on\"\n0,1.5,0\n0.001,-2e-7,1\n").unwrap();
        let t = Trace::read(&p).unwrap();
        assert_eq!(t.time().unwrap(), [0.0, 0.001]);
        assert_eq!(t.col("a.x[3]").unwrap(), [1.5, -2e-7]);
        assert_eq!(t.col("a.on").unwrap(), [0.0, 1.0]);
        let later = Trace::read(&p).unwrap().skip_rows(1);
        assert_eq!(later.time().unwrap(), [0.001]);
        assert_eq!(later.col("a.x[3]").unwrap(), [-2e-7]);
        let e = t.col("a.y").unwrap_err().to_string();
        assert!(e.contains("`a.y`"), "{e}");
        std::fs::write(&p, "\"time\",\"a\"\n0,x\n").unwrap();
        let e = format!("{:#}", Trace::read(&p).err().unwrap());
        assert!(e.contains("row 1") && e.contains("`a`"), "{e}");
    }
}
