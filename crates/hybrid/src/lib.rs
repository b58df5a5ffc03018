//! Hybrid impedance/admittance switching control law (Formenti, Bucca, Shahid, Piga, Roveda
//! 2022, after Ott, Mukherjee, Nakamura 2015), as a plain library: no FMI, no allocation in a
//! tick, no global state, deterministic.
//!
//! Conventions (INTERFACE.md): Cartesian DoFs `[x, y, z, roll, pitch, yaw]` in the robot base
//! frame, poses with R = Rz(yaw) Ry(pitch) Rx(roll), twists `[v; w]` (base frame), wrenches at
//! the TCP in the base frame, F_ext = the wrench the environment exerts on the robot. n is the
//! IMPEDANCE share of each switching period (DESIGN.md section 3).
//!
//! Modules, one job each: [`params`] (parameters, validation), [`zoh`] (exact discretisation
//! of eq. 1), [`impedance`] (eq. 4), [`admittance`] (eqs. 8-9), [`init`] (the five
//! initialisations), [`switching`] (eq. 11 clock, eq. 17, eq. 22), [`estimator`] (RLS
//! stiffness), [`orientation`] (log-map pose error), [`torque`] (eq. 3, null space, limits),
//! [`controller`] (the tick).

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod admittance;
pub mod controller;
pub mod estimator;
pub mod impedance;
pub mod init;
pub mod orientation;
pub mod params;
pub mod switching;
pub mod torque;
pub mod zoh;

pub use controller::{Controller, Inputs, Outputs, TickError};
pub use params::{
    CartesianInertia, DeltaMode, NMode, NStiffness, ParamError, Params, RobotMode, SwitchInit,
};

/// Joint-space vector (the same type as `panda::Vector7`).
pub type Vector7 = panda::Vector7;
pub use nalgebra::{Matrix6, Vector6};
