//! results.csv in the FMI cross-check convention: first column `time`, then one quoted
//! `"instance.variable"` header per recorded variable; floats with shortest round-trip
//! formatting (ryu), so values compare exactly after reading; booleans as 0/1.

use std::io::{BufWriter, Write};
use std::path::Path;

use anyhow::{Context, Result};

pub struct Recorder {
    out: BufWriter<std::fs::File>,
    fmt: ryu::Buffer,
    int: itoa::Buffer,
    line: String,
}

impl Recorder {
    pub fn create(path: &Path, columns: &[String]) -> Result<Recorder> {
        let file = std::fs::File::create(path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        let mut out = BufWriter::with_capacity(1 << 16, file);
        let mut header = String::from("\"time\"");
        for c in columns {
            header.push_str(",\"");
            header.push_str(c);
            header.push('"');
        }
        header.push('\n');
        out.write_all(header.as_bytes())?;
        Ok(Recorder {
            out,
            fmt: ryu::Buffer::new(),
            int: itoa::Buffer::new(),
            line: String::with_capacity(64 * (columns.len() + 1)),
        })
    }

    fn push(&mut self, v: f64) {
        if v.is_finite() && v == v.trunc() && v.abs() < 1e15 {
            // Whole numbers (counters, booleans, many reals) without the ".0".
            self.line.push_str(self.int.format(v as i64));
        } else {
            self.line.push_str(self.fmt.format(v));
        }
    }

    pub fn row(&mut self, t: f64, values: &[f64]) -> Result<()> {
        self.line.clear();
        self.push(t);
        for &v in values {
            self.line.push(',');
            self.push(v);
        }
        self.line.push('\n');
        self.out
            .write_all(self.line.as_bytes())
            .context("writing results")?;
        Ok(())
    }

    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().context("writing results")
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        let _ = self.out.flush();
    }
}
