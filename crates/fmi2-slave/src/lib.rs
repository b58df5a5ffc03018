//! Generic FMI 2.0 Co-Simulation slave (exporter) layer.
//!
//! A model implements [`Model`] (plain data + `exit_initialization` + `do_step`) and
//! describes its interface once in a [`Table`] of [`Variable`]s; [`export_fmu!`] then
//! exports every FMI 2.0 function. From the same table come the get/set dispatch,
//! modelDescription.xml ([`model_description`]) and documentation/index.html
//! ([`documentation`]). The state machine of the standard is the table in [`state`].
//!
//! [`Instance`] is one FMU instance as a safe Rust API (one method per FMI function, with
//! the state machine and every check); the C ABI ([`abi`]) is a thin layer over it, so a
//! Rust program that links a model and drives `Instance<M>` runs exactly what the FMU runs.
//!
//! Time: every instance keeps its own [`Clock`], `anchor + k h` (anchor = fmi2SetupExperiment's
//! startTime, k the steps of size h since; another h re-anchors at the current time), and the
//! model's `do_step` gets the [`Step`] `t = anchor + k h` to `end = anchor + (k + 1) h` from
//! it. The master's `currentCommunicationPoint` is only checked against the clock (within
//! [`time_tolerance`]), so a master that accumulates `t += h` and one that computes `t0 + k h`
//! drive a time-driven model through the same times bit for bit. FMU states carry the clock.
//!
//! ```
//! use fmi2_slave::{Experiment, Model, ModelError, Step, StepError, Table, units};
//!
//! #[derive(Clone, serde::Serialize, serde::Deserialize)]
//! pub struct Gain { u: f64, y: f64, k: f64 }
//!
//! impl Model for Gain {
//!     const MODEL_NAME: &'static str = "Gain";
//!     const MODEL_IDENTIFIER: &'static str = "Gain";
//!     const DESCRIPTION: &'static str = "y = k u of the previous step's input";
//!     fn variables() -> Table<Self> {
//!         let mut t = Table::new();
//!         t.real(1, "u", |m: &mut Self, _| &mut m.u).input().unit(&units::N);
//!         t.real(2, "y", |m: &mut Self, _| &mut m.y).output().unit(&units::N);
//!         t.real(3, "k", |m: &mut Self, _| &mut m.k).tunable().range(-10.0, 10.0).desc("gain");
//!         t
//!     }
//!     fn new() -> Self { Gain { u: 0.0, y: 0.0, k: 1.0 } }
//!     fn exit_initialization(&mut self, _: &Experiment) -> Result<(), ModelError> { Ok(()) }
//!     fn do_step(&mut self, _: &Step) -> Result<(), StepError> {
//!         self.y = self.k * self.u;
//!         Ok(())
//!     }
//! }
//!
//! // In the FMU's cdylib crate: fmi2_slave::export_fmu!(Gain);
//! let xml = fmi2_slave::model_description::<Gain>().unwrap();
//! assert!(xml.contains(r#"<Unknown index="2" dependencies=""/>"#));
//! ```
//!
//! # Adding an FMU crate
//!
//! 1. A `cdylib` crate (`[lib] crate-type = ["cdylib", "rlib"]` if other crates use the
//!    model natively) whose library is named after `MODEL_IDENTIFIER`, with the model, its
//!    table and `fmi2_slave::export_fmu!(Model);` (behind a cargo feature if the rlib must not
//!    carry the C symbols).
//! 2. One line in `FMUS` of `xtask/src/fmu.rs`; `cargo xtask fmu --bless` writes
//!    `modelDescription/<Id>.xml`, `cargo xtask fmu` then fails whenever it is out of date.
//! 3. One test in the crate, so `cargo test` catches the drift too:
//!    `fmi2_slave::golden::assert_model_description::<Model>(concat!(env!("CARGO_MANIFEST_DIR"), "/../../modelDescription/<Id>.xml"));`
//! 4. The reliability tests of the shipped binary: with the dev-dependency
//!    `fmi2-slave = { features = ["conformance"] }`, call the checks of `fmi2_slave::conformance` on
//!    `conformance::Fmu::<Model>::built()` (state table, FMU state round trip, concurrent
//!    instances, non-finite inputs, time points, corrupted and forged FMU states, random
//!    call sequences) and write the model's failure cases with
//!    `conformance::Instance::expect`; see `fmu/*/tests/`.
//!
//! Vectors: `t.reals(vr0, "q", 7, |m: &mut M, i| &mut m.q[i])` declares `q[1]`..`q[7]` with
//! value references `vr0..vr0+7`; enumerations: [`fmi_enum!`] for an enum declared here,
//! [`fmi_enum_codec!`] + `Table::enumeration_via` for an enum of an FMI-free library.

pub mod abi;
mod clock;
mod codec;
mod computed;
#[cfg(feature = "conformance")]
pub mod conformance;
mod export;
pub mod ffi;
pub mod fmi3;
mod fmu_state;
pub mod golden;
mod html;
mod instance;
pub mod logging;
mod model;
#[cfg(feature = "pack")]
pub mod pack;
mod scalar;
pub mod state;
mod twins;
mod variables;
mod xml;

pub use abi::guid_or_error;
pub use clock::{Clock, MAX_STEPS, SAME_STEP, Step};
pub use codec::EnumCodec;
pub use ffi::Status;
pub use html::documentation;
pub use instance::{
    CallError, CallResult, Instance, MAX_VALUE_REFERENCE, TIME_TOLERANCE, time_tolerance,
};
pub use logging::{Logger, Num, Record};
pub use model::{
    DefaultExperiment, Experiment, Model, ModelError, StepError, built_exactly_after_initialization,
};
pub use scalar::Scalar;
pub use state::{Function, State};
pub use twins::{CODE_SUFFIX, CODE_VR_OFFSET, code_name, table};
pub use variables::{
    Causality, EnumType, FmiEnum, Initial, Table, Type, Unit, Value, Variability, Variable, Vars,
    units,
};
pub use xml::{fnv1a_128, guid_of, model_description, validate};

#[doc(hidden)]
pub mod __private {
    pub use crate::abi;
    pub use crate::fmi3::abi as abi3;
    pub use crate::fmi3::state::Function3;
    pub use crate::state::Function;
    #[cfg(feature = "export")]
    pub use fmi_sys::fmi2 as sys;
    #[cfg(feature = "export")]
    pub use fmi_sys::fmi3 as sys3;
    pub use serde;
}
