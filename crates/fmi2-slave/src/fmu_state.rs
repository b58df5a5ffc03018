//! FMU states (FMI 2.0.4 section 2.1.8): `fmi2GetFMUstate` clones the model and the layer's
//! state into a [`Snapshot`]; serialization writes it as bytes with a format tag, the format
//! version and the FMU's GUID, so bytes from another FMU or another layer version are
//! rejected with a message instead of being misread.
//!
//! Byte layout (little endian): `b"FMI2SLVS"`, u32 format version, u32 GUID length, GUID,
//! u8 state, u8 terminate requested, u8 last step status, f64 time, f64 start time,
//! u8 + f64 stop time, u8 + f64 tolerance, u64 model length, the model (postcard).

use crate::ffi::Status;
use crate::instance::Instance;
use crate::model::Model;
use crate::state::State;

const SNAPSHOT_MAGIC: u64 = 0x4649_4d32_534e_4150;
const FORMAT_TAG: &[u8; 8] = b"FMI2SLVS";
/// Bump when the layout changes.
pub const FORMAT_VERSION: u32 = 1;

/// A saved FMU state (what `fmi2FMUstate` points to).
#[repr(C)]
pub struct Snapshot<M: Model> {
    magic: u64,
    /// Hash of the GUID: a snapshot of another FMU in the same process is rejected.
    fmu_tag: u64,
    model: M,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    terminate_requested: bool,
    last_step: Status,
    /// Bytes computed by `fmi2SerializedFMUstateSize`, reused by `fmi2SerializeFMUstate`.
    bytes: Option<Vec<u8>>,
}

fn tag(guid: &str) -> u64 {
    crate::xml::fnv1a_128(guid.as_bytes()) as u64
}

impl<M: Model> Snapshot<M> {
    pub(crate) fn capture(inst: &Instance<M>) -> Self {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            fmu_tag: tag(&inst.guid),
            model: inst.model.clone(),
            state: inst.state,
            time: inst.time,
            start_time: inst.start_time,
            stop_time: inst.stop_time,
            tolerance: inst.tolerance,
            terminate_requested: inst.terminate_requested,
            last_step: inst.last_step,
            bytes: None,
        }
    }

    /// Whether `self` is a live snapshot of the FMU with `guid`.
    pub(crate) fn is_valid_for(&self, guid: &str) -> bool {
        self.magic == SNAPSHOT_MAGIC && self.fmu_tag == tag(guid)
    }

    pub(crate) fn restore(&self, inst: &mut Instance<M>) {
        inst.model = self.model.clone();
        inst.state = self.state;
        inst.time = self.time;
        inst.start_time = self.start_time;
        inst.stop_time = self.stop_time;
        inst.tolerance = self.tolerance;
        inst.terminate_requested = self.terminate_requested;
        inst.last_step = self.last_step;
        inst.parameters_dirty = true;
    }

    pub(crate) fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// The serialized bytes (computed once per snapshot).
    pub(crate) fn bytes(&mut self, guid: &str) -> Result<&[u8], String> {
        if self.bytes.is_none() {
            let model = postcard::to_stdvec(&self.model)
                .map_err(|e| format!("cannot serialize the model state: {e}"))?;
            let mut b = Vec::with_capacity(model.len() + 96 + guid.len());
            b.extend_from_slice(FORMAT_TAG);
            b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
            b.extend_from_slice(&(guid.len() as u32).to_le_bytes());
            b.extend_from_slice(guid.as_bytes());
            b.push(self.state as u8);
            b.push(u8::from(self.terminate_requested));
            b.push(self.last_step as u8);
            b.extend_from_slice(&self.time.to_le_bytes());
            b.extend_from_slice(&self.start_time.to_le_bytes());
            for opt in [self.stop_time, self.tolerance] {
                b.push(u8::from(opt.is_some()));
                b.extend_from_slice(&opt.unwrap_or(0.0).to_le_bytes());
            }
            b.extend_from_slice(&(model.len() as u64).to_le_bytes());
            b.extend_from_slice(&model);
            self.bytes = Some(b);
        }
        Ok(self.bytes.as_deref().expect("just computed"))
    }

    /// Parses bytes written by [`Snapshot::bytes`] of the FMU with `guid`.
    pub(crate) fn from_bytes(bytes: &[u8], guid: &str) -> Result<Self, String> {
        let mut r = Reader { bytes, pos: 0 };
        if r.take(8)? != FORMAT_TAG {
            return Err("not a serialized FMU state of an fmi2-slave FMU (bad format tag)".into());
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "serialized FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let n = r.u32()? as usize;
        let their_guid = String::from_utf8_lossy(r.take(n)?).into_owned();
        if their_guid != guid {
            return Err(format!(
                "serialized FMU state belongs to the FMU with GUID {their_guid}, this FMU is {guid}"
            ));
        }
        let state = State::from_u8(r.u8()?).ok_or("bad state byte")?;
        let terminate_requested = r.u8()? != 0;
        let last_step = Status::from_raw(r.u8()? as u32).ok_or("bad status byte")?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = r.opt_f64()?;
        let tolerance = r.opt_f64()?;
        let n = usize::try_from(r.u64()?).map_err(|_| "bad model length")?;
        let model_bytes = r.take(n)?;
        if r.pos != bytes.len() {
            return Err(format!(
                "{} unexpected bytes after the serialized FMU state",
                bytes.len() - r.pos
            ));
        }
        let model: M = postcard::from_bytes(model_bytes)
            .map_err(|e| format!("cannot deserialize the model state: {e}"))?;
        Ok(Snapshot {
            magic: SNAPSHOT_MAGIC,
            fmu_tag: tag(guid),
            model,
            state,
            time,
            start_time,
            stop_time,
            tolerance,
            terminate_requested,
            last_step,
            bytes: None,
        })
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|e| *e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "serialized FMU state truncated: {} bytes, needed {} more at offset {}",
                    self.bytes.len(),
                    n,
                    self.pos
                )
            })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let some = self.u8()? != 0;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
}
