//! Forward kinematics (modified DH, Craig 2005 sec. 3.4), the geometric TCP Jacobian and the
//! pose-vector convention of INTERFACE.md.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};

use crate::error::check_finite;
use crate::spatial::{Inertia, Motion};
use crate::{Data, Matrix6x7, Panda, PandaError, Vector7};

/// Placements of frames 1..7 and the flange (no input check).
pub(crate) fn placements(model: &Panda, data: &mut Data, q: &Vector7) {
    let mut r = Matrix3::identity();
    let mut p = Vector3::zeros();
    for i in 0..7 {
        let (sa, ca) = model.sin_cos_alpha[i];
        let (st, ct) = (q[i] + model.dh()[i].theta_offset).sin_cos();
        // T_{i-1,i} = RotX(alpha) TransX(a) RotZ(theta) TransZ(d) = [RotX(alpha) RotZ(theta) | RotX(alpha)(a, 0, d)]
        p += r * model.joint_offset[i];
        #[rustfmt::skip]
        let local = Matrix3::new(
            ct,      -st,      0.0,
            ca * st, ca * ct,  -sa,
            sa * st, sa * ct,  ca,
        );
        r *= local;
        data.rotations[i] = r;
        data.positions[i] = p;
    }
    let p_f = p + r * model.flange_translation;
    let r_f = r * model.flange_rotation;
    data.rotations[7] = r_f;
    data.positions[7] = p_f;
}

/// TCP orientation matrix and position from the flange placement (requires [`placements`]).
pub(crate) fn tcp_frame(model: &Panda, data: &mut Data) {
    let (r_f, p_f) = (data.rotations[7], data.positions[7]);
    data.tcp_rotation = r_f * model.tcp_rotation;
    data.tcp_position = p_f + r_f * model.tcp().translation.vector;
}

/// The TCP transform `tcp` and the pose vector `pose` from [`tcp_frame`]'s matrix and
/// position.
pub(crate) fn tcp_pose(data: &mut Data) {
    let (r_tcp, p_tcp) = (data.tcp_rotation, data.tcp_position);
    data.tcp = Isometry3::from_parts(
        Translation3::from(p_tcp),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r_tcp)),
    );
    data.pose = pose_from_rotation_translation(&r_tcp, &p_tcp);
}

/// Joint axes `S_i = (z_i, p_i x z_i)` and link spatial inertias in base coordinates at the base
/// origin (requires [`placements`]).
pub(crate) fn body_terms(model: &Panda, data: &mut Data) {
    for (i, body) in model.bodies().iter().enumerate() {
        let r = &data.rotations[i];
        let p = &data.positions[i];
        let z = r.column(2).into_owned();
        data.axes[i] = Motion {
            w: z,
            v: p.cross(&z),
        };
        let c = p + r * body.com;
        let i_c = r * body.inertia * r.transpose();
        data.inertias[i] = Inertia::from_barycentric(body.mass, &c, &i_c);
    }
}

/// Geometric Jacobian at the TCP from the joint placements: column `i` is
/// `[z_i x (p_tcp - p_i); z_i]` (Siciliano et al. 2009, eq. 3.30).
pub(crate) fn fill_jacobian(data: &mut Data) {
    let p_tcp = data.tcp_position;
    for i in 0..7 {
        let z = data.rotations[i].column(2).into_owned();
        let lin = z.cross(&(p_tcp - data.positions[i]));
        let mut col = data.jacobian.column_mut(i);
        col.fixed_rows_mut::<3>(0).copy_from(&lin);
        col.fixed_rows_mut::<3>(3).copy_from(&z);
    }
}

/// Forward kinematics: fills `data.rotations`, `data.positions` (frames 1..7 and flange),
/// `data.tcp`, `data.tcp_rotation`, `data.tcp_position` and `data.pose`.
pub fn forward_kinematics(model: &Panda, data: &mut Data, q: &Vector7) -> Result<(), PandaError> {
    check_finite("q", q)?;
    placements(model, data, q);
    tcp_frame(model, data);
    tcp_pose(data);
    Ok(())
}

/// Forward kinematics and the geometric TCP Jacobian (base frame, `[linear; angular]`).
pub fn jacobian<'a>(
    model: &Panda,
    data: &'a mut Data,
    q: &Vector7,
) -> Result<&'a Matrix6x7, PandaError> {
    forward_kinematics(model, data, q)?;
    fill_jacobian(data);
    Ok(&data.jacobian)
}

/// `[x, y, z, roll, pitch, yaw]` of a rotation matrix and translation,
/// `R = Rz(yaw) Ry(pitch) Rx(roll)` (pitch in `[-pi/2, pi/2]`; at `|pitch| = pi/2` roll takes
/// the whole rotation about the vertical).
pub fn pose_from_rotation_translation(r: &Matrix3<f64>, p: &Vector3<f64>) -> Vector6<f64> {
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let pitch = (-r[(2, 0)]).atan2(r[(0, 0)].hypot(r[(1, 0)]));
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    Vector6::new(p.x, p.y, p.z, roll, pitch, yaw)
}

/// The INTERFACE.md pose vector `[x, y, z, roll, pitch, yaw]` (`R = Rz(yaw) Ry(pitch) Rx(roll)`)
/// of a transform.
pub fn pose_from_isometry(iso: &Isometry3<f64>) -> Vector6<f64> {
    pose_from_rotation_translation(
        &iso.rotation.to_rotation_matrix().into_inner(),
        &iso.translation.vector,
    )
}

/// Inverse of [`pose_from_isometry`].
pub fn isometry_from_pose(pose: &Vector6<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(pose[0], pose[1], pose[2]),
        UnitQuaternion::from_euler_angles(pose[3], pose[4], pose[5]),
    )
}
