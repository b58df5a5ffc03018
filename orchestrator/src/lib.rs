//! A fixed-step Jacobi co-simulation master for FMI 2.0 and 3.0 Co-Simulation FMUs, generic: it
//! knows FMI variables, not what they mean. The layer above (a study, a product's command
//! line) plugs in through [`hook::Hook`] (extra probes, typed per-run metrics), the native
//! models it links ([`native::register`]) and the subcommands it adds to [`cli`].
//!
//! Data flow: [`scenario`] (TOML) + [`fmu`] (import, [`description`]) -> [`plan`]
//! (validation and resolution) -> [`master`] (the stepping loop over [`slave::Slave`]s, FMI
//! or [`native`]) -> [`recorder`] (results.csv, or [`columnar`]'s results.arrow) and the [`hook`]'s metrics; [`run`] ties one
//! run together, [`batch`] runs sweeps, shards and merges. See README.md for the file formats.

pub mod batch;
pub mod check;
pub mod cli;
pub mod clock;
pub mod columnar;
pub mod compat;
pub mod description;
pub mod description3;
pub mod design;
pub mod fmu;
pub mod fmu_log;
pub mod hook;
pub mod independence;
pub mod info;
pub mod master;
pub mod names;
pub mod native;
pub mod plan;
pub mod recorder;
pub mod run;
pub mod scenario;
pub mod slave;
pub mod slave3;
pub mod slurm;
pub mod sources;
pub mod ssp;
pub mod verify;
