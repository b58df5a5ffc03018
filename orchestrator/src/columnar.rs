//! Traces as an Apache Arrow IPC file (`--traces arrow`: `results.arrow`), the columnar
//! counterpart of results.csv ([`crate::recorder`]): the same columns in the same order
//! (`time` first, then `instance.variable`, unquoted), each a non-nullable Float64, holding
//! the f64 the master recorded bit for bit (booleans as 0/1 and integers as whole numbers,
//! as results.csv writes them; unlike results.csv, which writes -0.0 as `0`, the sign of a
//! zero is kept). One record batch per recorder buffer, so memory stays bounded as for CSV.
//!
//! The file follows the Arrow columnar format's IPC file format (arrow.apache.org, "IPC
//! File Format"): the magic `ARROW1`, the schema, the record batches, and a footer that
//! indexes them; pandas (`pyarrow.ipc.open_file`), polars (`read_ipc`) and DuckDB read it.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, anyhow};
use arrow_array::{ArrayRef, Float64Array, RecordBatch};
use arrow_ipc::writer::FileWriter;
use arrow_schema::{DataType, Field, Schema, SchemaRef};

/// An open results.arrow: the schema is written at [`ArrowWriter::create`], each
/// [`ArrowWriter::write_rows`] appends a record batch, [`ArrowWriter::finish`] the footer.
pub struct ArrowWriter {
    path: PathBuf,
    schema: SchemaRef,
    writer: FileWriter<BufWriter<File>>,
    finished: bool,
}

/// The schema of results.arrow for the recorded `columns` (time excluded).
fn schema(columns: &[String]) -> Schema {
    let fields = std::iter::once("time")
        .chain(columns.iter().map(String::as_str))
        .map(|name| Field::new(name, DataType::Float64, false));
    Schema::new(fields.collect::<Vec<_>>())
}

impl ArrowWriter {
    /// Creates `path` and writes the magic and the schema of `columns` (time excluded).
    pub fn create(path: &Path, columns: &[String]) -> Result<ArrowWriter> {
        let file =
            File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
        let schema = Arc::new(schema(columns));
        let writer = FileWriter::try_new(BufWriter::with_capacity(1 << 16, file), &schema)
            .map_err(|e| anyhow!("cannot write {}: {e}", path.display()))?;
        Ok(ArrowWriter {
            path: path.to_path_buf(),
            schema,
            writer,
            finished: false,
        })
    }

    /// Appends `rows` (row-major, `width` values a row, time first) as one record batch;
    /// nothing for no rows.
    pub fn write_rows(&mut self, rows: &[f64], width: usize) -> Result<()> {
        if rows.is_empty() {
            return Ok(());
        }
        debug_assert_eq!(width, self.schema.fields().len());
        debug_assert_eq!(rows.len() % width, 0);
        let columns: Vec<ArrayRef> = (0..width)
            .map(|k| {
                let values = rows.chunks_exact(width).map(|row| row[k]);
                Arc::new(Float64Array::from_iter_values(values)) as ArrayRef
            })
            .collect();
        let batch = RecordBatch::try_new(self.schema.clone(), columns)
            .map_err(|e| anyhow!("writing {}: {e}", self.path.display()))?;
        self.writer
            .write(&batch)
            .map_err(|e| anyhow!("writing {}: {e}", self.path.display()))
    }

    /// Writes the footer and flushes the file; once (later calls do nothing).
    pub fn finish(&mut self) -> Result<()> {
        if self.finished {
            return Ok(());
        }
        self.finished = true;
        self.writer
            .finish()
            .map_err(|e| anyhow!("writing {}: {e}", self.path.display()))?;
        self.writer
            .get_mut()
            .flush()
            .with_context(|| format!("writing {}", self.path.display()))
    }
}

/// Bytes of Arrow's 64-byte buffer alignment (arrow-rs's default `IpcWriteOptions`).
const ALIGNMENT: u64 = 64;

/// Bytes a flatbuffer message may take besides its per-field and per-buffer entries: the
/// continuation marker and length (8), the message header and its padding.
const MESSAGE_OVERHEAD: u64 = 1024;

/// Bytes a field's entry may take in a schema message besides its name (type, nullability,
/// vtable and offsets; a Float64 field takes about 60).
const FIELD_OVERHEAD: u64 = 256;

/// The most bytes results.arrow can take for `rows` rows of `columns` (time excluded),
/// written in batches of at most `batch_rows` rows: the magic and padding, the schema twice
/// (its message and the footer's copy), per batch its message (a field node and two buffer
/// entries of 16 bytes per column) and its body (per column a validity bitmap of
/// ceil(rows / 8) bytes, which arrow-rs writes even for columns without nulls, and
/// 8 bytes per value, each buffer padded to [`ALIGNMENT`]), and the footer's block entries
/// (24 bytes per batch). `None` when that overflows u64.
pub fn max_bytes(columns: &[String], rows: u64, batch_rows: u64) -> Option<u64> {
    let width = columns.len() as u64 + 1;
    let batches = rows.div_ceil(batch_rows.max(1));
    let schema = columns
        .iter()
        .try_fold(MESSAGE_OVERHEAD + 4 + FIELD_OVERHEAD, |n, c| {
            n.checked_add(c.len() as u64)?.checked_add(FIELD_OVERHEAD)
        })?;
    let batch_message = width.checked_mul(48)?.checked_add(MESSAGE_OVERHEAD)?;
    let padding = batches.checked_mul(width)?.checked_mul(2 * ALIGNMENT)?;
    let body = rows
        .checked_mul(8)?
        .checked_add(rows.div_ceil(8))?
        .checked_mul(width)?
        .checked_add(padding)?;
    let blocks = batches.checked_mul(24 + batch_message)?;
    schema
        .checked_mul(2)?
        .checked_add(blocks)?
        .checked_add(body)?
        .checked_add(MESSAGE_OVERHEAD)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The file read back with arrow-ipc's own reader (an implementation of the format's
    /// reading side, independent of this writer's batching): the schema's names and types,
    /// and every value bit for bit, across several batches; its size within [`max_bytes`].
    #[test]
    fn batches_read_back_bit_for_bit_within_the_bound() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.arrow");
        let columns = vec!["a.x".to_string(), "b.flag".to_string()];
        let rows: Vec<[f64; 3]> = (0..1000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                [t, (t * 7.0).sin() * 1e-300, f64::from(i % 2 == 0)]
            })
            .chain([[1.0, -0.0, f64::MIN_POSITIVE], [1.001, f64::MAX, 1e20]])
            .collect();
        let flat: Vec<f64> = rows.iter().flatten().copied().collect();
        let mut w = ArrowWriter::create(&path, &columns).unwrap();
        for chunk in flat.chunks(3 * 300) {
            w.write_rows(chunk, 3).unwrap();
        }
        w.write_rows(&[], 3).unwrap();
        w.finish().unwrap();
        w.finish().unwrap();
        drop(w);

        let file = File::open(&path).unwrap();
        let reader = arrow_ipc::reader::FileReader::try_new(file, None).unwrap();
        let s = reader.schema();
        let names: Vec<&str> = s.fields().iter().map(|f| f.name().as_str()).collect();
        assert_eq!(names, ["time", "a.x", "b.flag"]);
        assert!(
            s.fields()
                .iter()
                .all(|f| *f.data_type() == DataType::Float64 && !f.is_nullable())
        );
        let mut back: Vec<u64> = Vec::new();
        let mut batches = 0;
        for batch in reader {
            let batch = batch.unwrap();
            batches += 1;
            let cols: Vec<&Float64Array> = batch
                .columns()
                .iter()
                .map(|c| c.as_any().downcast_ref::<Float64Array>().unwrap())
                .collect();
            for r in 0..batch.num_rows() {
                back.extend(cols.iter().map(|c| c.value(r).to_bits()));
            }
        }
        assert_eq!(batches, 4);
        let bits: Vec<u64> = flat.iter().map(|v| v.to_bits()).collect();
        assert_eq!(back, bits);
        let size = std::fs::metadata(&path).unwrap().len();
        let bound = max_bytes(&columns, rows.len() as u64, 300).unwrap();
        assert!(size <= bound, "{size} > {bound}");
        // The values themselves are 8 bytes each: the bound is not loose by a factor.
        assert!(bound < 2 * (rows.len() as u64 * 3 * 8) + 16_384, "{bound}");
    }

    /// A file without rows (a run that failed at once) is a valid file with the schema.
    #[test]
    fn no_rows_is_a_valid_empty_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("e.arrow");
        let mut w = ArrowWriter::create(&path, &["a.x".to_string()]).unwrap();
        w.finish().unwrap();
        let reader =
            arrow_ipc::reader::FileReader::try_new(File::open(&path).unwrap(), None).unwrap();
        assert_eq!(reader.schema().fields().len(), 2);
        assert_eq!(reader.count(), 0);
        assert!(std::fs::metadata(&path).unwrap().len() <= max_bytes(&[], 0, 1).unwrap());
    }

    /// Sizes that overflow u64 are `None`, never a wrap.
    #[test]
    fn overflowing_sizes_are_none() {
        assert_eq!(max_bytes(&["a".into()], u64::MAX / 4, 1 << 20), None);
        assert_eq!(max_bytes(&["a".into()], u64::MAX, 1), None);
    }
}
