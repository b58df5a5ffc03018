//! Pose errors. Translation: x - x0. Orientation: the rotation vector (log map) of R R0^T,
//! expressed in the base frame (R, R0 from `[roll, pitch, yaw]` with R = Rz Ry Rx). Angular
//! velocities are base-frame w, so the rotational error rate is taken as w - w0 (exact to first
//! order in the error). Relative orientations between two rotation-vector errors (x - x_d,
//! x - x_ref) are their difference in this chart centred at R0; x_d and x_ref orientations are
//! exp(e) R0.

use nalgebra::{Rotation3, UnitQuaternion, Vector3, Vector6};

/// R = Rz(yaw) Ry(pitch) Rx(roll).
pub fn rotation_from_rpy(roll: f64, pitch: f64, yaw: f64) -> Rotation3<f64> {
    Rotation3::from_euler_angles(roll, pitch, yaw)
}

/// [`rotation_from_rpy`] of the last angles asked for, recomputed only when they change
/// (compared bit for bit, so the result is always that of `rotation_from_rpy`).
#[derive(Clone, Copy, Debug)]
pub struct RpyRotation {
    angles: [u64; 3],
    r: Rotation3<f64>,
}

impl Default for RpyRotation {
    fn default() -> Self {
        RpyRotation {
            angles: [0.0f64.to_bits(); 3],
            r: rotation_from_rpy(0.0, 0.0, 0.0),
        }
    }
}

impl RpyRotation {
    /// `rotation_from_rpy(roll, pitch, yaw)`.
    #[inline]
    pub fn of(&mut self, roll: f64, pitch: f64, yaw: f64) -> Rotation3<f64> {
        let angles = [roll.to_bits(), pitch.to_bits(), yaw.to_bits()];
        if angles != self.angles {
            self.r = rotation_from_rpy(roll, pitch, yaw);
            self.angles = angles;
        }
        self.r
    }
}

/// `[roll, pitch, yaw]` of R (inverse of [`rotation_from_rpy`]).
pub fn rpy(r: &Rotation3<f64>) -> Vector3<f64> {
    let (roll, pitch, yaw) = r.euler_angles();
    Vector3::new(roll, pitch, yaw)
}

/// Rotation vector of R R0^T (base frame), the log map. Computed from the unit quaternion
/// (w, v) of R R0^T as `v 2 atan2(|v|, w) / |v|` (w >= 0), which is accurate for small angles;
/// nalgebra's `scaled_axis` goes through `acos` of the trace and loses half the digits there
/// (errors of ~1e-8 rad for a 1e-16 perturbation).
pub fn rotation_error(r: &Rotation3<f64>, r0: &Rotation3<f64>) -> Vector3<f64> {
    let q = UnitQuaternion::from_rotation_matrix(&(r * r0.transpose()));
    let (mut w, mut v) = (q.w, q.imag());
    if w < 0.0 {
        w = -w;
        v = -v;
    }
    let n = v.norm();
    if n < 1e-8 {
        // 2 atan2(n, w)/n = (2/w)(1 - n^2/(3 w^2) + ...), n^4 below rounding
        v * (2.0 / w) * (1.0 - n * n / (3.0 * w * w))
    } else {
        v * (2.0 * n.atan2(w) / n)
    }
}

/// Pose error e = x - x0 (translation difference; rotation vector of R R0^T).
pub fn pose_error(p: &Vector3<f64>, r: &Rotation3<f64>, x0: &Vector6<f64>) -> Vector6<f64> {
    let r0 = rotation_from_rpy(x0[3], x0[4], x0[5]);
    pose_error_r0(p, r, x0, &r0)
}

/// [`pose_error`] with R0 already computed from x0.
pub fn pose_error_r0(
    p: &Vector3<f64>,
    r: &Rotation3<f64>,
    x0: &Vector6<f64>,
    r0: &Rotation3<f64>,
) -> Vector6<f64> {
    let rot = rotation_error(r, r0);
    Vector6::new(
        p[0] - x0[0],
        p[1] - x0[1],
        p[2] - x0[2],
        rot[0],
        rot[1],
        rot[2],
    )
}

/// The pose x0 + e: translation x0 + e, orientation exp(e_rot) R0, as `[x, y, z, r, p, y]`.
pub fn pose_plus(x0: &Vector6<f64>, e: &Vector6<f64>) -> Vector6<f64> {
    let r0 = rotation_from_rpy(x0[3], x0[4], x0[5]);
    pose_plus_r0(x0, e, &r0)
}

/// [`pose_plus`] with R0 already computed from x0.
pub fn pose_plus_r0(x0: &Vector6<f64>, e: &Vector6<f64>, r0: &Rotation3<f64>) -> Vector6<f64> {
    let r = Rotation3::from_scaled_axis(Vector3::new(e[3], e[4], e[5])) * r0;
    let a = rpy(&r);
    Vector6::new(x0[0] + e[0], x0[1] + e[1], x0[2] + e[2], a[0], a[1], a[2])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Small angles keep their digits (reference: the angle-axis construction).
    #[test]
    fn log_map_small_angles() {
        let r0 = rotation_from_rpy(3.1, 0.2, -0.4);
        let u = Vector3::new(0.3, -0.5, 0.8).normalize();
        for a in [1e-12, 1e-9, 1e-6, 1e-3, 0.5, 3.0] {
            let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(u), a) * r0;
            let e = rotation_error(&r, &r0);
            // absolute floor 1e-15: the rounding of R itself (the acos route gives ~1e-8)
            assert!(
                (e - a * u).norm() <= 1e-15 + 1e-14 * a,
                "{a}: {}",
                (e - a * u).norm()
            );
        }
    }

    /// R = Rz Ry Rx by explicit matrix products (INTERFACE.md convention).
    #[test]
    fn rpy_convention() {
        let (r, p, y) = (0.3, -0.4, 1.1);
        let want = Rotation3::from_axis_angle(&Vector3::z_axis(), y)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), p)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), r);
        assert!((rotation_from_rpy(r, p, y).matrix() - want.matrix()).norm() < 1e-15);
        let back = rpy(&want);
        assert!((back - Vector3::new(r, p, y)).norm() < 1e-14);
    }

    /// Reference: `rotation_from_rpy` itself, bit for bit, whatever the sequence of angles
    /// (repeated, changed, signed zeros).
    #[test]
    fn rpy_rotation_cache_is_rotation_from_rpy() {
        let mut cache = RpyRotation::default();
        for (r, p, y) in [
            (0.0, 0.0, 0.0),
            (-0.0, 0.0, 0.0),
            (3.1, 0.2, -0.4),
            (3.1, 0.2, -0.4),
            (3.1, 0.2, -0.41),
            (0.0, 0.0, 0.0),
            (-0.0, 0.0, 0.0),
        ] {
            let want = rotation_from_rpy(r, p, y);
            let got = cache.of(r, p, y);
            let bits = |m: &Rotation3<f64>| m.matrix().map(f64::to_bits);
            assert_eq!(bits(&got), bits(&want), "({r}, {p}, {y})");
        }
    }

    /// A rotation of angle a about a base-frame axis u applied to R0 gives the error a u, and
    /// pose_plus inverts pose_error.
    #[test]
    fn log_map_error() {
        let x0 = Vector6::new(0.3, 0.0, 0.5, std::f64::consts::PI, 0.1, -0.2);
        let r0 = rotation_from_rpy(x0[3], x0[4], x0[5]);
        let u = Vector3::new(1.0, -2.0, 0.5).normalize();
        let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(u), 0.2) * r0;
        let e = pose_error(&Vector3::new(0.31, 0.0, 0.45), &r, &x0);
        assert!((Vector3::new(e[3], e[4], e[5]) - 0.2 * u).norm() < 1e-14);
        let x = pose_plus(&x0, &e);
        let back = pose_error(
            &Vector3::new(x[0], x[1], x[2]),
            &rotation_from_rpy(x[3], x[4], x[5]),
            &x0,
        );
        assert!((back - e).norm() < 1e-13);
    }
}
