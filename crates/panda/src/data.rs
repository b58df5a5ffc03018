//! The mutable workspace [`Data`] (Pinocchio's `Data`): results and buffers of an evaluation.

use nalgebra::{Isometry3, Matrix3, Vector3, Vector6};

use crate::spatial::{Force, Inertia, Motion};
use crate::{Matrix6x7, Matrix7, Panda, Vector7};

/// Results of the last evaluation. Which fields are current depends on the function called:
/// [`crate::compute_all_terms`] fills all of them, [`crate::compute_dynamics_terms`] all but
/// `tcp` and `pose`; [`crate::forward_kinematics`] the placements, `tcp`, `tcp_rotation`,
/// `tcp_position` and `pose`; [`crate::jacobian`] also `jacobian`; [`crate::crba`] and
/// [`crate::gravity_torques`] `rotations`, `positions`, `mass` and `gravity`;
/// [`crate::forward_dynamics`] `rotations`, `positions`, `mass`, `coriolis` and `gravity`;
/// [`crate::rnea`] and [`crate::coriolis_matrix`] only `rotations` and `positions`.
#[derive(Clone, Debug)]
pub struct Data {
    /// Orientation of DH frames 1..7 (index 0..6) and of the flange F (index 7) in the base frame.
    pub rotations: [Matrix3<f64>; 8],
    /// Origin of DH frames 1..7 (index 0..6) and of the flange F (index 7) in the base frame \[m\].
    pub positions: [Vector3<f64>; 8],
    /// Orientation of the TCP in the base frame (same as `tcp.rotation`, as a matrix).
    pub tcp_rotation: Matrix3<f64>,
    /// Position of the TCP in the base frame \[m\] (same as `tcp.translation`).
    pub tcp_position: Vector3<f64>,
    /// Base -> TCP transform (`O_T_EE`).
    pub tcp: Isometry3<f64>,
    /// TCP pose `[x, y, z, roll, pitch, yaw]`, `R = Rz(yaw) Ry(pitch) Rx(roll)`.
    pub pose: Vector6<f64>,
    /// Geometric Jacobian at the TCP, base frame, rows `[linear; angular]`.
    pub jacobian: Matrix6x7,
    /// TCP twist `J q'` = `[v; w]` (base frame).
    pub twist: Vector6<f64>,
    /// `J'(q, q') q'` at the TCP, base frame: the classical TCP acceleration `[a; w']` for `q'' = 0`.
    pub jdot_qdot: Vector6<f64>,
    /// Joint-space mass matrix `M(q)`.
    pub mass: Matrix7,
    /// Coriolis and centrifugal torques `C(q, q') q'`.
    pub coriolis: Vector7,
    /// Gravity torques `g(q)` (left-hand side: the torques that hold the arm still).
    pub gravity: Vector7,
    /// Joint axes as spatial motion vectors (base coordinates at the base origin).
    pub(crate) axes: [Motion; 7],
    /// Link spatial inertias (base coordinates at the base origin).
    pub(crate) inertias: [Inertia; 7],
    /// Composite inertias of the subtrees `i..7`.
    pub(crate) composite: [Inertia; 7],
    /// Link spatial velocities.
    pub(crate) velocities: [Motion; 7],
    /// Link spatial accelerations (of the last RNEA pass).
    pub(crate) accelerations: [Motion; 7],
    /// Link spatial forces (of the last RNEA pass, before summing the subtree).
    pub(crate) forces: [Force; 7],
}

impl Default for Data {
    fn default() -> Self {
        Data {
            rotations: [Matrix3::identity(); 8],
            positions: [Vector3::zeros(); 8],
            tcp_rotation: Matrix3::identity(),
            tcp_position: Vector3::zeros(),
            tcp: Isometry3::identity(),
            pose: Vector6::zeros(),
            jacobian: Matrix6x7::zeros(),
            twist: Vector6::zeros(),
            jdot_qdot: Vector6::zeros(),
            mass: Matrix7::zeros(),
            coriolis: Vector7::zeros(),
            gravity: Vector7::zeros(),
            axes: [Motion::default(); 7],
            inertias: [Inertia::default(); 7],
            composite: [Inertia::default(); 7],
            velocities: [Motion::default(); 7],
            accelerations: [Motion::default(); 7],
            forces: [Force::default(); 7],
        }
    }
}

impl Data {
    /// A workspace for `model` (the Panda has fixed sizes, so this equals `Data::default()`).
    pub fn new(_model: &Panda) -> Data {
        Data::default()
    }
}
