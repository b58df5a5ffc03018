//! Franka Emika Panda rigid-body model with the parameters identified by Gaz et al.
//! (IEEE RA-L 2019, p-hat column), the Franka Hand as default end-effector load, and the
//! Gaz sigmoid joint friction.
//!
//! Pinocchio-style split: an immutable model [`Panda`], a mutable workspace [`Data`], and
//! algorithms as free functions of (model, workspace, state): [`forward_kinematics`],
//! [`jacobian`], [`compute_all_terms`], [`rnea`], [`crba`], [`coriolis_matrix`],
//! [`forward_dynamics`], [`friction`], [`cartesian_inertia`] (and
//! [`dynamically_consistent_diagonal`] from a Cholesky factor of M) and
//! [`inverse_kinematics`] (damped least squares). All evaluations use fixed-size
//! nalgebra types and never allocate.
//!
//! Conventions: base frame O with z up, gravity `(0, 0, -9.81)`; pose vectors
//! `[x, y, z, roll, pitch, yaw]` with `R = Rz(yaw) Ry(pitch) Rx(roll)`; twists and Jacobian rows
//! `[linear; angular]` at the TCP in the base frame;
//! `M(q) q'' + C(q, q') q' + g(q) + tau_f(q') = tau`.
//!
//! ```
//! use panda::{CartesianInertia, Data, Panda, Vector7, cartesian_inertia, compute_all_terms};
//!
//! let model = Panda::gaz2019(); // with the Franka Hand
//! let mut data = Data::new(&model);
//! let q = Vector7::from(panda::READY_POSE);
//! let dq = Vector7::repeat(0.1);
//! compute_all_terms(&model, &mut data, &q, &dq)?;
//! let mx = cartesian_inertia(&data, CartesianInertia::Pseudoinverse)?; // paper eq. 5
//! assert!(data.pose[2] > 0.4 && mx[(2, 2)] > 0.0);
//! # Ok::<(), panda::PandaError>(())
//! ```

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cartesian;
mod data;
mod dynamics;
mod error;
mod friction;
mod ik;
mod kinematics;
mod linalg;
mod model;
pub mod params;
mod spatial;

pub use nalgebra::{Isometry3, Matrix3, Matrix6, Vector3, Vector6};

/// Joint-space vector.
pub type Vector7 = nalgebra::SVector<f64, 7>;
/// Joint-space matrix.
pub type Matrix7 = nalgebra::SMatrix<f64, 7, 7>;
/// TCP Jacobian shape (rows `[linear; angular]`).
pub type Matrix6x7 = nalgebra::SMatrix<f64, 6, 7>;

pub use cartesian::{
    CartesianInertia, cartesian_inertia, dynamically_consistent_diagonal,
    jacobian_transpose_pseudoinverse, pseudoinverse_inertia,
};
pub use data::Data;
pub use dynamics::{
    compute_all_terms, compute_dynamics_terms, coriolis_matrix, crba, forward_dynamics,
    gravity_torques, rnea,
};
pub use error::PandaError;
pub use friction::{friction, friction_derivative};
pub use ik::{IkOptions, IkSolution, inverse_kinematics};
pub use kinematics::{
    forward_kinematics, isometry_from_pose, jacobian, pose_from_isometry,
    pose_from_rotation_translation,
};
pub use linalg::{LltFactor, MassFactor};
pub use model::{DhRow, Friction, Limits, Link, Load, Panda, inertia_from_array};
pub use params::READY_POSE;
