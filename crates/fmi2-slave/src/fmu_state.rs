//! FMU states (FMI 2.0.4 section 2.1.8): `fmi2GetFMUstate` clones the model and the layer's
//! state into a [`Snapshot`]; serialization writes it as bytes with a format tag, the format
//! version, the payload length and a checksum, then the FMU's GUID and the state, so bytes
//! from another FMU, another layer version or a corrupted copy are rejected with a message
//! instead of being misread.
//!
//! Byte layout (little endian), format version 3:
//!
//! ```text
//! header (28 bytes): b"FMI2SLVS", u32 format version, u64 payload length,
//!                    u64 checksum = FNV-1a 64 of the first 20 header bytes and the payload
//! payload:           u32 GUID length, GUID, u8 state, u8 terminate requested (0/1),
//!                    u8 last step status, f64 time, the clock (f64 anchor, f64 h,
//!                    u64 k), f64 start time, u8 (0/1) + f64 stop time, u8 (0/1) + f64
//!                    tolerance, u64 model length, the model (postcard)
//! ```
//!
//! FNV-1a detects every change confined to one byte (each step is a bijection of the
//! running hash), so every single-bit flip is rejected, also one in the checksum itself.
//! `fmi2DeSerializeFMUstate` then checks the content ([`Snapshot::validate`]): a machine
//! state a saved state can have, consistent status fields, finite times in order, every
//! Real variable of the model finite, and the model's own [`Model::validate_state`].
//! The clock must be one an instance can have ([`Clock::check`]: finite anchor and h, k
//! within [`crate::MAX_STEPS`], time = anchor + k h bit for bit) anchored at or after the
//! start time. Versions 1 (no length, no checksum) and 2 (no clock) are
//! refused.

use crate::clock::Clock;
use crate::ffi::Status;
use crate::instance::{Instance, time_tolerance};
use crate::logging::Num;
use crate::model::Model;
use crate::state::State;
use crate::variables::{Table, Value};

const SNAPSHOT_MAGIC: u64 = 0x4649_4d32_534e_4150;
pub(crate) const FORMAT_TAG: &[u8; 8] = b"FMI2SLVS";
/// Bump when the layout changes.
pub const FORMAT_VERSION: u32 = 3;
/// Bytes of the header: tag, version, payload length, checksum.
pub const HEADER_LEN: usize = 28;
/// Offset of the checksum in the header (it covers the bytes before it and the payload).
const CHECKSUM_AT: usize = 20;
/// Largest serialized state read (1 GiB): a size beyond it is an error, not an allocation.
pub const MAX_STATE_BYTES: usize = 1 << 30;

/// The machine states a saved state can carry: those in which the standard allows
/// `fmi2GetFMUstate` (section 4.2.4) and this layer can be in. Not `StepInProgress` or
/// `Fatal` (`fmi2GetFMUstate` is not allowed there), nor `StepCanceled` (allowed by the
/// standard, but the layer's steps are synchronous and never enter it). `Error` is kept:
/// the standard allows `fmi2GetFMUstate` in it (to inspect a failure), restoring it puts
/// the instance where the state was taken, where only the getters, `fmi2Reset`,
/// `fmi2FreeInstance` and the FMU-state functions are allowed, and `fmi2Reset` leaves it;
/// refusing it would make a state this FMU wrote unreadable.
pub const RESTORABLE_STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::StepFailed,
    State::Terminated,
    State::Error,
];

/// FNV-1a 64 of the byte slices in order.
pub fn fnv1a_64(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in *part {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// A saved FMU state (what `fmi2FMUstate` points to).
#[repr(C)]
pub struct Snapshot<M: Model> {
    magic: u64,
    /// Hash of the GUID: a snapshot of another FMU in the same process is rejected.
    fmu_tag: u64,
    pub(crate) model: M,
    pub(crate) state: State,
    /// The instance's time as stored (redundant with `clock`: checked against it).
    pub(crate) time: f64,
    pub(crate) clock: Clock,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) tolerance: Option<f64>,
    pub(crate) terminate_requested: bool,
    pub(crate) last_step: Status,
    /// Bytes computed by `fmi2SerializedFMUstateSize`, reused by `fmi2SerializeFMUstate`.
    bytes: Option<Vec<u8>>,
}

fn tag(guid: &str) -> u64 {
    crate::xml::fnv1a_128(guid.as_bytes()) as u64
}

/// Writes the checksum of `bytes` (a whole serialized state) into its header.
pub(crate) fn seal(bytes: &mut [u8]) {
    let sum = fnv1a_64(&[&bytes[..CHECKSUM_AT], &bytes[HEADER_LEN..]]);
    bytes[CHECKSUM_AT..HEADER_LEN].copy_from_slice(&sum.to_le_bytes());
}

/// Checks the header of a serialized state: tag, version, length, checksum; returns the
/// payload.
pub(crate) fn payload(bytes: &[u8]) -> Result<&[u8], String> {
    if bytes.len() > MAX_STATE_BYTES {
        return Err(format!(
            "serialized FMU state of {} bytes is larger than the {MAX_STATE_BYTES} bytes this FMU reads",
            bytes.len()
        ));
    }
    if bytes.len() < FORMAT_TAG.len() || &bytes[..8] != FORMAT_TAG {
        return Err("not a serialized FMU state of an fmi2-slave FMU (bad format tag)".into());
    }
    let mut r = Reader { bytes, pos: 8 };
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let declared = r.u64()?;
    let stored = r.u64()?;
    let actual = bytes.len() - HEADER_LEN;
    if u64::try_from(actual).ok() != Some(declared) {
        return Err(format!(
            "serialized FMU state has {actual} payload bytes, its header says {declared} (truncated, extended or corrupted)"
        ));
    }
    let sum = fnv1a_64(&[&bytes[..CHECKSUM_AT], &bytes[HEADER_LEN..]]);
    if sum != stored {
        return Err(format!(
            "serialized FMU state is corrupted: checksum {sum:016x}, its header says {stored:016x}"
        ));
    }
    Ok(&bytes[HEADER_LEN..])
}

impl<M: Model> Snapshot<M> {
    pub(crate) fn capture(inst: &Instance<M>) -> Self {
        Snapshot {
            magic: SNAPSHOT_MAGIC,
            fmu_tag: tag(&inst.guid),
            model: inst.model.clone(),
            state: inst.state,
            time: inst.clock.time(),
            clock: inst.clock,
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
        inst.clock = self.clock;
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
            self.bytes = Some(self.encode(guid)?);
        }
        Ok(self.bytes.as_deref().expect("just computed"))
    }

    /// The layout of the module documentation, sealed.
    pub(crate) fn encode(&self, guid: &str) -> Result<Vec<u8>, String> {
        let model = postcard::to_stdvec(&self.model)
            .map_err(|e| format!("cannot serialize the model state: {e}"))?;
        let too_large = || "the FMU state is too large to serialize".to_string();
        let guid_len = u32::try_from(guid.len()).map_err(|_| too_large())?;
        let model_len = u64::try_from(model.len()).map_err(|_| too_large())?;
        let payload_len = model
            .len()
            .checked_add(guid.len())
            .and_then(|n| n.checked_add(4 + 3 + 8 + 24 + 8 + 9 + 9 + 8))
            .ok_or_else(too_large)?;
        let total = payload_len.checked_add(HEADER_LEN).ok_or_else(too_large)?;
        if total > MAX_STATE_BYTES {
            return Err(too_large());
        }
        let mut b = Vec::with_capacity(total);
        b.extend_from_slice(FORMAT_TAG);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(payload_len as u64).to_le_bytes());
        b.extend_from_slice(&0u64.to_le_bytes()); // the checksum, sealed below
        b.extend_from_slice(&guid_len.to_le_bytes());
        b.extend_from_slice(guid.as_bytes());
        b.push(self.state as u8);
        b.push(u8::from(self.terminate_requested));
        b.push(self.last_step as u8);
        b.extend_from_slice(&self.time.to_le_bytes());
        b.extend_from_slice(&self.clock.anchor.to_le_bytes());
        b.extend_from_slice(&self.clock.h.to_le_bytes());
        b.extend_from_slice(&self.clock.k.to_le_bytes());
        b.extend_from_slice(&self.start_time.to_le_bytes());
        for opt in [self.stop_time, self.tolerance] {
            b.push(u8::from(opt.is_some()));
            b.extend_from_slice(&opt.unwrap_or(0.0).to_le_bytes());
        }
        b.extend_from_slice(&model_len.to_le_bytes());
        b.extend_from_slice(&model);
        debug_assert_eq!(b.len(), total);
        seal(&mut b);
        Ok(b)
    }

    /// Parses and validates bytes written by [`Snapshot::bytes`] of the FMU with `guid`
    /// and the variable table `table`: the header ([`payload`]), the structure, then the
    /// content ([`Snapshot::validate`]).
    pub(crate) fn from_bytes(bytes: &[u8], guid: &str, table: &Table<M>) -> Result<Self, String> {
        let mut snap = Self::parse(payload(bytes)?, guid)?;
        snap.validate(table)?;
        Ok(snap)
    }

    /// The structure of a payload (no content checks).
    pub(crate) fn parse(payload: &[u8], guid: &str) -> Result<Self, String> {
        let mut r = Reader {
            bytes: payload,
            pos: 0,
        };
        let n = r.u32()? as usize;
        let their_guid = String::from_utf8_lossy(r.take(n)?).into_owned();
        if their_guid != guid {
            return Err(format!(
                "serialized FMU state belongs to the FMU with GUID {their_guid}, this FMU is {guid}"
            ));
        }
        let state_byte = r.u8()?;
        let state = State::from_u8(state_byte)
            .ok_or_else(|| format!("bad machine state byte {state_byte}"))?;
        let terminate_requested = r.flag("terminate requested")?;
        let status_byte = r.u8()?;
        let last_step = Status::from_raw(u32::from(status_byte))
            .ok_or_else(|| format!("bad last step status byte {status_byte}"))?;
        let time = r.f64()?;
        let clock = Clock {
            anchor: r.f64()?,
            h: r.f64()?,
            k: r.u64()?,
        };
        let start_time = r.f64()?;
        let stop_time = r.opt_f64("stop time")?;
        let tolerance = r.opt_f64("tolerance")?;
        let n = usize::try_from(r.u64()?).map_err(|_| "bad model length")?;
        let model_bytes = r.take(n)?;
        if r.pos != payload.len() {
            return Err(format!(
                "{} unexpected bytes after the serialized FMU state",
                payload.len() - r.pos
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
            clock,
            start_time,
            stop_time,
            tolerance,
            terminate_requested,
            last_step,
            bytes: None,
        })
    }

    /// The content of a deserialized state: a machine state of [`RESTORABLE_STATES`];
    /// the last step status fmi2OK or fmi2Discard, fmi2Discard in StepFailed and with
    /// "terminate requested"; finite times with start <= time <= stop (within
    /// [`time_tolerance`]), a consistent clock ([`Clock::check`]) anchored at or after the
    /// start time, a finite tolerance; every Real variable of the model finite
    /// (the layer lets no non-finite value in through fmi2SetReal and none out of a step);
    /// then [`Model::validate_state`].
    pub(crate) fn validate(&mut self, table: &Table<M>) -> Result<(), String> {
        let s = self.state;
        if !RESTORABLE_STATES.contains(&s) {
            return Err(format!(
                "machine state {}: no state this FMU saves is in it (fmi2GetFMUstate is not allowed there, or this FMU never enters it)",
                s.name()
            ));
        }
        if !matches!(self.last_step, Status::Ok | Status::Discard) {
            return Err(format!(
                "last step status {:?} is not one fmi2DoStep leaves (fmi2OK or fmi2Discard)",
                self.last_step
            ));
        }
        if s == State::StepFailed && self.last_step != Status::Discard {
            return Err("machine state StepFailed without a discarded step".into());
        }
        if self.terminate_requested && self.last_step != Status::Discard {
            return Err("terminate requested without a discarded step".into());
        }
        for (name, x) in [("time", self.time), ("start time", self.start_time)]
            .into_iter()
            .chain(self.stop_time.map(|x| ("stop time", x)))
            .chain(self.tolerance.map(|x| ("tolerance", x)))
        {
            if !x.is_finite() {
                return Err(format!("{name} = {} is not finite", Num(x)));
            }
        }
        if self.time < self.start_time - time_tolerance(self.start_time) {
            return Err(format!(
                "time = {} is before the start time {}",
                Num(self.time),
                Num(self.start_time)
            ));
        }
        self.clock.check(self.time)?;
        // (anchor <= time follows: time = anchor + k h with h >= 0.)
        if self.clock.anchor < self.start_time - time_tolerance(self.start_time) {
            return Err(format!(
                "clock anchor = {} is before the start time {}",
                Num(self.clock.anchor),
                Num(self.start_time)
            ));
        }
        if let Some(stop) = self.stop_time {
            if stop < self.start_time {
                return Err(format!(
                    "stop time = {} is before the start time {}",
                    Num(stop),
                    Num(self.start_time)
                ));
            }
            if self.time > stop + time_tolerance(stop) {
                return Err(format!(
                    "time = {} is after the stop time {}",
                    Num(self.time),
                    Num(stop)
                ));
            }
        }
        for v in table.held_reals() {
            if let Value::Real { lens, .. } = &v.value {
                let x = *lens(&mut self.model, v.index);
                if !x.is_finite() {
                    return Err(format!(
                        "`{}` (value reference {}) = {} is not finite",
                        v.name,
                        v.value_reference,
                        Num(x)
                    ));
                }
            }
        }
        self.model
            .validate_state(s)
            .map_err(|e| format!("the model refused the state: {e}"))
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
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("bad {what} flag byte {b}")),
        }
    }
    fn opt_f64(&mut self, what: &str) -> Result<Option<f64>, String> {
        let some = self.flag(what)?;
        let v = self.f64()?;
        if !some && v.to_bits() != 0 {
            return Err(format!("{what} is undefined but has a value"));
        }
        Ok(some.then_some(v))
    }
}
