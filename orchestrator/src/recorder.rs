//! results.csv in the FMI cross-check convention: first column `time`, then one quoted
//! `"instance.variable"` header per recorded variable; floats with shortest round-trip
//! formatting (ryu), so values compare exactly after reading; booleans as 0/1.
//!
//! Rows are kept as f64 in a buffer allocated once and formatted when the run ends
//! ([`Recorder::finish`], also after a failed run), so that formatting stays out of the
//! stepping loop; a run longer than the buffer formats it whenever it fills. The time spent
//! formatting and writing is measured ([`Recorder::write_seconds`]).
//!
//! A recorder made by [`Recorder::discard`] (`cosim sweep --traces none`) writes no file and
//! keeps no rows: the consumer's values are the hook's probes, kept by the master. One made
//! by [`Recorder::create_arrow`] (`--traces arrow`) writes the same buffer as Arrow record
//! batches instead of CSV lines ([`crate::columnar`]).

use std::io::{BufWriter, Write};
use std::path::Path;
use std::time::Instant;

use anyhow::{Context, Result};

use crate::columnar::ArrowWriter;

/// At most this many values (32 MiB) wait in memory before they are formatted.
pub const MAX_PENDING_VALUES: u64 = 1 << 22;

/// The most bytes one value takes in results.csv with its separator (`,` or the newline): a
/// whole number below 1e15 is at most 16 characters, ryu's shortest f64 at most 24
/// (`-2.2250738585072014e-308`).
pub const MAX_CELL_BYTES: u64 = 25;

/// The most bytes results.csv can take for `rows` rows of `columns` (time excluded):
/// the header and `rows x (columns + 1) x` [`MAX_CELL_BYTES`]; `None` when that overflows u64.
pub fn max_bytes(columns: &[String], rows: u64) -> Option<u64> {
    let header = columns
        .iter()
        .try_fold(7u64, |n, c| n.checked_add(c.len() as u64 + 3))?;
    let width = columns.len() as u64 + 1;
    rows.checked_mul(width)?
        .checked_mul(MAX_CELL_BYTES)?
        .checked_add(header)
}

/// Where the formatted rows go.
enum Sink {
    /// [`Recorder::discard`]: rows are dropped.
    Discard,
    Csv(BufWriter<std::fs::File>),
    Arrow(Box<ArrowWriter>),
}

/// The file formats a [`Recorder`] writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Csv,
    Arrow,
}

/// The rows of one record batch of results.arrow for `width` values a row: as many as the
/// recorder's buffer holds ([`MAX_PENDING_VALUES`], at least one row).
pub fn batch_rows(width: u64) -> u64 {
    (MAX_PENDING_VALUES / width.max(1)).max(1)
}

pub struct Recorder {
    out: Sink,
    /// Values per row, time included.
    width: usize,
    /// Rows not yet formatted, row-major; never grows beyond its initial capacity.
    pending: Vec<f64>,
    write_seconds: f64,
    fmt: ryu::Buffer,
    int: itoa::Buffer,
    line: String,
}

impl Recorder {
    /// Creates `path` with the header, and a buffer for `rows` rows (up to 32 MiB).
    pub fn create(path: &Path, columns: &[String], rows: usize) -> Result<Recorder> {
        Self::with_limit(
            Format::Csv,
            path,
            columns,
            rows,
            MAX_PENDING_VALUES as usize,
        )
    }

    /// Creates `path` as results.arrow ([`crate::columnar`]) with the same buffer as
    /// [`Recorder::create`]: one record batch per buffer.
    pub fn create_arrow(path: &Path, columns: &[String], rows: usize) -> Result<Recorder> {
        Self::with_limit(
            Format::Arrow,
            path,
            columns,
            rows,
            MAX_PENDING_VALUES as usize,
        )
    }

    /// A recorder writing `format` with at most `limit` values (at least one row) kept in
    /// memory.
    fn with_limit(
        format: Format,
        path: &Path,
        columns: &[String],
        rows: usize,
        limit: usize,
    ) -> Result<Recorder> {
        let started = Instant::now();
        let out = match format {
            Format::Csv => {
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
                Sink::Csv(out)
            }
            Format::Arrow => Sink::Arrow(Box::new(ArrowWriter::create(path, columns)?)),
        };
        let width = columns.len() + 1;
        let capacity = rows.max(1).saturating_mul(width).min(limit.max(width));
        // Touched once here, so that its page faults are not taken in the stepping loop.
        let mut pending = Vec::with_capacity(capacity);
        pending.resize(capacity, 0.0);
        pending.clear();
        Ok(Recorder {
            out,
            width,
            pending,
            write_seconds: started.elapsed().as_secs_f64(),
            fmt: ryu::Buffer::new(),
            int: itoa::Buffer::new(),
            line: String::with_capacity(64 * width),
        })
    }

    /// A recorder of `columns` that writes no file and keeps no rows (its buffer holds one
    /// row, cleared whenever it fills): for a run whose consumer needs only its probes.
    pub fn discard(columns: &[String]) -> Recorder {
        let width = columns.len() + 1;
        Recorder {
            out: Sink::Discard,
            width,
            pending: Vec::with_capacity(width),
            write_seconds: 0.0,
            fmt: ryu::Buffer::new(),
            int: itoa::Buffer::new(),
            line: String::new(),
        }
    }

    /// Keeps the row (t, values); formats the buffer first when it is full.
    pub fn row(&mut self, t: f64, values: &[f64]) -> Result<()> {
        debug_assert_eq!(values.len() + 1, self.width);
        if self.pending.len() + self.width > self.pending.capacity() {
            self.format_pending()?;
        }
        self.pending.push(t);
        self.pending.extend_from_slice(values);
        Ok(())
    }

    /// Formats and writes every kept row, and flushes the file (an Arrow file gets its
    /// footer).
    pub fn finish(&mut self) -> Result<()> {
        self.format_pending()?;
        let started = Instant::now();
        let r = match &mut self.out {
            Sink::Discard => return Ok(()),
            Sink::Csv(out) => out.flush().context("writing results"),
            Sink::Arrow(out) => out.finish(),
        };
        self.write_seconds += started.elapsed().as_secs_f64();
        r
    }

    /// Seconds spent creating, formatting and writing the file so far.
    pub fn write_seconds(&self) -> f64 {
        self.write_seconds
    }

    fn format_pending(&mut self) -> Result<()> {
        let out = match &mut self.out {
            Sink::Discard => {
                self.pending.clear();
                return Ok(());
            }
            Sink::Arrow(out) => {
                let started = Instant::now();
                let r = out.write_rows(&self.pending, self.width);
                self.pending.clear();
                self.write_seconds += started.elapsed().as_secs_f64();
                return r;
            }
            Sink::Csv(out) => out,
        };
        let started = Instant::now();
        let mut result = Ok(());
        for row in self.pending.chunks_exact(self.width) {
            self.line.clear();
            for (k, &v) in row.iter().enumerate() {
                if k > 0 {
                    self.line.push(',');
                }
                push_value(&mut self.line, v, &mut self.int, &mut self.fmt);
            }
            self.line.push('\n');
            result = out.write_all(self.line.as_bytes());
            if result.is_err() {
                break;
            }
        }
        self.pending.clear();
        self.write_seconds += started.elapsed().as_secs_f64();
        result.context("writing results")
    }
}

/// Appends `v` as results.csv writes it: whole numbers (counters, booleans, many reals)
/// without the ".0"; below 1e15 the i64 cast truncates exactly (NaN and infinities fail the
/// range test); other values as ryu's shortest round trip.
pub fn push_value(line: &mut String, v: f64, int: &mut itoa::Buffer, fmt: &mut ryu::Buffer) {
    if v.abs() < 1e15 && (v as i64) as f64 == v {
        line.push_str(int.format(v as i64));
    } else {
        line.push_str(fmt.format(v));
    }
}

impl Drop for Recorder {
    /// Rows kept but not finished (an early return) still reach the file.
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROWS: [[f64; 3]; 4] = [
        [0.0, 0.1, 3.0],
        [0.001, -2.5e-7, 1e20],
        [0.002, f64::NAN, -0.0],
        [0.003, 123456.789, f64::INFINITY],
    ];

    fn record(dir: &Path, name: &str, limit: usize) -> String {
        let path = dir.join(name);
        let columns = ["a.x".to_string(), "a.n".to_string()];
        let mut r = Recorder::with_limit(Format::Csv, &path, &columns, ROWS.len(), limit).unwrap();
        for row in &ROWS {
            r.row(row[0], &row[1..]).unwrap();
        }
        // A buffer of fewer than 4 rows was formatted during the run: the file has rows.
        let Sink::Csv(out) = &mut r.out else {
            unreachable!("a CSV recorder")
        };
        out.flush().unwrap();
        let lines = std::fs::read_to_string(&path).unwrap().lines().count();
        assert_eq!(lines > 1, limit < 4 * 3, "{lines} lines with limit {limit}");
        r.finish().unwrap();
        assert!(r.write_seconds() > 0.0);
        std::fs::read_to_string(path).unwrap()
    }

    /// The format fmpy's read_csv reads (quoted header, ryu's shortest round trip, whole
    /// numbers without ".0"), written out by hand.
    #[test]
    fn rows_in_the_cross_check_format() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(
            record(dir.path(), "r.csv", usize::MAX),
            "\"time\",\"a.x\",\"a.n\"\n0,0.1,3\n0.001,-2.5e-7,1e20\n0.002,NaN,0\n\
             0.003,123456.789,inf\n"
        );
    }

    /// A buffer smaller than the run (formatted whenever it fills) writes the same bytes.
    #[test]
    fn a_full_buffer_is_formatted_during_the_run() {
        let dir = tempfile::tempdir().unwrap();
        let whole = record(dir.path(), "whole.csv", usize::MAX);
        for limit in [1, 3, 6, 7] {
            assert_eq!(
                record(dir.path(), "part.csv", limit),
                whole,
                "limit {limit}"
            );
        }
    }

    /// A discarding recorder takes every row (more than its one-row buffer) and writes nothing.
    #[test]
    fn a_discarding_recorder_writes_nothing() {
        let mut r = Recorder::discard(&["a.x".to_string(), "a.n".to_string()]);
        for row in &ROWS {
            r.row(row[0], &row[1..]).unwrap();
        }
        assert!(r.pending.capacity() < 2 * 3);
        r.finish().unwrap();
        assert_eq!(r.write_seconds(), 0.0);
    }

    /// An Arrow recorder writes the rows it was given, bit for bit (NaN, -0.0 and infinities
    /// too), whatever its buffer (one batch per buffer), read back with arrow-ipc's reader;
    /// dropped without `finish` (an early return) it still writes its rows and footer.
    #[test]
    fn an_arrow_recorder_keeps_every_value() {
        let dir = tempfile::tempdir().unwrap();
        let columns = ["a.x".to_string(), "a.n".to_string()];
        let want: Vec<u64> = ROWS.iter().flatten().map(|v| v.to_bits()).collect();
        for (limit, batches) in [(usize::MAX, 1), (3, 4), (7, 2)] {
            let path = dir.path().join(format!("r{limit}.arrow"));
            let mut r =
                Recorder::with_limit(Format::Arrow, &path, &columns, ROWS.len(), limit).unwrap();
            for row in &ROWS {
                r.row(row[0], &row[1..]).unwrap();
            }
            drop(r);
            let file = std::fs::File::open(&path).unwrap();
            let reader = arrow_ipc::reader::FileReader::try_new(file, None).unwrap();
            let mut got = Vec::new();
            let mut n = 0;
            for batch in reader {
                let batch = batch.unwrap();
                n += 1;
                for i in 0..batch.num_rows() {
                    for c in batch.columns() {
                        let c = c
                            .as_any()
                            .downcast_ref::<arrow_array::Float64Array>()
                            .unwrap();
                        got.push(c.value(i).to_bits());
                    }
                }
            }
            assert_eq!(got, want, "limit {limit}");
            assert_eq!(n, batches, "limit {limit}");
        }
    }

    /// A recorder dropped without `finish` (an early return) still writes its rows.
    #[test]
    fn dropping_writes_the_rows_kept() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("d.csv");
        let mut r = Recorder::create(&path, &["a.x".to_string()], 10).unwrap();
        r.row(0.5, &[2.0]).unwrap();
        drop(r);
        assert_eq!(
            std::fs::read_to_string(path).unwrap(),
            "\"time\",\"a.x\"\n0.5,2\n"
        );
    }
}
