//! The environment of the paper's task: a horizontal plane whose stiffness varies along a
//! piecewise-linear profile (over time or over the TCP's x position), touched by the robot's
//! TCP, and the force sensor that measures the contact wrench.
//!
//! Plain library: no FMI, no files, no threads, no allocation in an evaluation.

#![forbid(unsafe_code)]

mod error;
mod profile;
mod rng;
mod sensor;
mod surface;

pub use error::ContactError;
pub use profile::{MAX_POINTS, StiffnessProfile};
pub use rng::Rng;
pub use sensor::ForceSensor;
pub use surface::{Contact, ProfileAxis, Surface};

pub use nalgebra::{Vector3, Vector6};
