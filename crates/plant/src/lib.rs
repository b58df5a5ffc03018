//! The simulated robot cell behind the `PandaEnvironment` FMU: the Franka Emika Panda (or, for
//! the paper's 1-DoF tuning study, a point mass along z) against the variable-stiffness surface
//! of [`contact`], measured by its force sensor, integrated over each communication step with
//! `solver.substeps` steps of the explicit midpoint rule.
//!
//! Plain library: the FMU adapter and the orchestrator's native mode both drive [`Plant`],
//! so both give the same numbers bit for bit.

#![forbid(unsafe_code)]

mod error;
mod integrator;
mod params;
mod plant;

pub use error::PlantError;
pub use integrator::{ArmState, arm_acceleration, arm_terms, midpoint_step};
pub use params::{PlantMode, PlantParams};
pub use plant::{Plant, PlantInputs, PlantOutputs, PlantState};
