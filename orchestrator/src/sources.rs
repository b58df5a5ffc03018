//! Signal sources for inputs that no FMU drives: minimum-jerk setpoints, constants, tables.
//! Every source writes `f64` values (booleans as 0/1, integers and enumerations as whole
//! numbers) into a slice; the master converts them to the target's type.

use crate::scenario::Interpolation;

/// The quintic minimum-jerk profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on [0, 1] and its
/// first two derivatives with respect to tau: s(0) = 0, s(1) = 1, s' = s'' = 0 at both ends.
pub fn quintic(tau: f64) -> (f64, f64, f64) {
    let t2 = tau * tau;
    let t3 = t2 * tau;
    (
        t3 * (10.0 - 15.0 * tau + 6.0 * t2),
        30.0 * t2 * (1.0 - 2.0 * tau + t2),
        60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2),
    )
}

/// Minimum-jerk segments between waypoints `(t_i, pose_i)`: between t_i and t_{i+1} every
/// element moves with pose_i + (pose_{i+1} - pose_i) s((t - t_i) / (t_{i+1} - t_i)); the pose
/// is held before the first and after the last waypoint. Poses are offsets from `offset`
/// (zero unless the scenario says `relative_to`).
#[derive(Clone, Debug)]
pub struct MinimumJerk {
    pub times: Vec<f64>,
    pub poses: Vec<Vec<f64>>,
    pub offset: Vec<f64>,
}

impl MinimumJerk {
    pub fn new(times: Vec<f64>, poses: Vec<Vec<f64>>) -> Result<MinimumJerk, String> {
        if times.is_empty() {
            return Err("needs at least one waypoint".into());
        }
        let n = poses[0].len();
        if let Some((i, p)) = poses.iter().enumerate().find(|(_, p)| p.len() != n) {
            return Err(format!(
                "waypoint {} has {} pose elements, waypoint 1 has {n}",
                i + 1,
                p.len()
            ));
        }
        if let Some(i) = times
            .windows(2)
            .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(format!(
                "waypoint times must increase: t = {} then t = {}",
                times[i],
                times[i + 1]
            ));
        }
        Ok(MinimumJerk {
            times,
            poses,
            offset: vec![0.0; n],
        })
    }

    pub fn dim(&self) -> usize {
        self.poses[0].len()
    }

    /// Position, velocity and acceleration of every element at `t`.
    pub fn eval(&self, t: f64, pos: &mut [f64], vel: &mut [f64], acc: &mut [f64]) {
        let n = self.dim();
        let last = self.times.len() - 1;
        let hold = |k: usize, pos: &mut [f64], vel: &mut [f64], acc: &mut [f64]| {
            for i in 0..n {
                pos[i] = self.offset[i] + self.poses[k][i];
                vel[i] = 0.0;
                acc[i] = 0.0;
            }
        };
        if t <= self.times[0] {
            return hold(0, pos, vel, acc);
        }
        if t >= self.times[last] {
            return hold(last, pos, vel, acc);
        }
        // The segment [t_k, t_{k+1}) that holds t.
        let k = self.times.partition_point(|&ti| ti <= t) - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let duration = t1 - t0;
        let (s, ds, dds) = quintic((t - t0) / duration);
        for i in 0..n {
            let (a, b) = (self.poses[k][i], self.poses[k + 1][i]);
            let d = b - a;
            pos[i] = self.offset[i] + a + d * s;
            vel[i] = d * ds / duration;
            acc[i] = d * dds / (duration * duration);
        }
    }
}

/// A table over time, one row of values per time.
#[derive(Clone, Debug)]
pub struct TableSignal {
    pub time: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
    pub interpolation: Interpolation,
}

impl TableSignal {
    pub fn eval(&self, t: f64, out: &mut [f64]) {
        let last = self.time.len() - 1;
        let row = |k: usize, out: &mut [f64]| out.copy_from_slice(&self.rows[k]);
        if t <= self.time[0] {
            return row(0, out);
        }
        if t >= self.time[last] {
            return row(last, out);
        }
        let k = self.time.partition_point(|&ti| ti <= t) - 1;
        match self.interpolation {
            Interpolation::Hold => row(k, out),
            Interpolation::Linear => {
                let w = (t - self.time[k]) / (self.time[k + 1] - self.time[k]);
                for (i, o) in out.iter_mut().enumerate() {
                    let (a, b) = (self.rows[k][i], self.rows[k + 1][i]);
                    *o = a + (b - a) * w;
                }
            }
        }
    }
}

/// A source as the master runs it.
#[derive(Clone, Debug)]
pub enum Signal {
    /// Writes position, then velocity and acceleration when they have targets.
    MinimumJerk {
        profile: MinimumJerk,
        velocity: bool,
        acceleration: bool,
    },
    Constant(Vec<f64>),
    Table(TableSignal),
}

impl Signal {
    /// How many values [`Signal::eval`] writes.
    pub fn width(&self) -> usize {
        match self {
            Signal::MinimumJerk {
                profile,
                velocity,
                acceleration,
            } => profile.dim() * (1 + usize::from(*velocity) + usize::from(*acceleration)),
            Signal::Constant(v) => v.len(),
            Signal::Table(t) => t.rows[0].len(),
        }
    }

    /// The values at time `t`; `scratch` holds 3 x dim values (unused by other sources).
    pub fn eval(&self, t: f64, out: &mut [f64], scratch: &mut [f64]) {
        match self {
            Signal::MinimumJerk {
                profile,
                velocity,
                acceleration,
            } => {
                let n = profile.dim();
                let (pos, rest) = scratch.split_at_mut(n);
                let (vel, acc) = rest.split_at_mut(n);
                profile.eval(t, pos, vel, &mut acc[..n]);
                out[..n].copy_from_slice(pos);
                let mut at = n;
                if *velocity {
                    out[at..at + n].copy_from_slice(vel);
                    at += n;
                }
                if *acceleration {
                    out[at..at + n].copy_from_slice(&acc[..n]);
                }
            }
            Signal::Constant(v) => out.copy_from_slice(v),
            Signal::Table(table) => table.eval(t, out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * (1.0 + b.abs())
    }

    #[test]
    fn quintic_boundary_conditions() {
        assert_eq!(quintic(0.0), (0.0, 0.0, 0.0));
        let (s, ds, dds) = quintic(1.0);
        assert!(close(s, 1.0) && close(ds, 0.0) && close(dds, 0.0));
        let (s, ds, dds) = quintic(0.5);
        assert!(close(s, 0.5) && close(ds, 1.875) && close(dds, 0.0));
    }

    #[test]
    fn minimum_jerk_hits_waypoints_with_zero_velocity_and_acceleration() {
        let mut mj = MinimumJerk::new(
            vec![0.5, 1.5, 3.5],
            vec![vec![0.0, 1.0], vec![0.2, 1.0], vec![-0.2, 3.0]],
        )
        .unwrap();
        mj.offset = vec![10.0, -1.0];
        let (mut p, mut v, mut a) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        for (k, &t) in mj.times.clone().iter().enumerate() {
            mj.eval(t, &mut p, &mut v, &mut a);
            for i in 0..2 {
                assert!(
                    close(p[i], mj.offset[i] + mj.poses[k][i]),
                    "t={t} i={i}: {p:?}"
                );
                assert!(close(v[i], 0.0) && close(a[i], 0.0), "t={t}: {v:?} {a:?}");
            }
            // Just inside the neighbouring segments the profile is continuous.
            mj.eval(t + 1e-9, &mut p, &mut v, &mut a);
            assert!((p[0] - mj.offset[0] - mj.poses[k][0]).abs() < 1e-9);
        }
        // Before the first and after the last waypoint: hold.
        mj.eval(0.0, &mut p, &mut v, &mut a);
        assert_eq!(p, [10.0, 0.0]);
        mj.eval(9.0, &mut p, &mut v, &mut a);
        assert_eq!((p, v, a), ([9.8, 2.0], [0.0; 2], [0.0; 2]));
    }

    #[test]
    fn minimum_jerk_velocity_profile_is_symmetric_with_peak_1_875_dx_over_t() {
        let (dx, duration) = (-0.05, 2.0);
        let mj = MinimumJerk::new(vec![1.0, 1.0 + duration], vec![vec![0.0], vec![dx]]).unwrap();
        let (mut p, mut v, mut a) = ([0.0], [0.0], [0.0]);
        mj.eval(1.0 + duration / 2.0, &mut p, &mut v, &mut a);
        assert!(close(v[0], 1.875 * dx / duration), "{}", v[0]);
        assert!(close(p[0], dx / 2.0) && a[0].abs() < 1e-15);
        for k in 1..100 {
            let tau = k as f64 / 200.0;
            let (mut v1, mut v2) = ([0.0], [0.0]);
            mj.eval(1.0 + tau * duration, &mut p, &mut v1, &mut a);
            mj.eval(1.0 + (1.0 - tau) * duration, &mut p, &mut v2, &mut a);
            assert!(close(v1[0], v2[0]), "tau={tau}");
            assert!(v1[0].abs() <= 1.875 * dx.abs() / duration + 1e-15);
        }
        // The closed form everywhere, and velocity/acceleration are derivatives of position.
        let h = 1e-6;
        for k in 1..20 {
            let t = 1.0 + duration * k as f64 / 20.0;
            let tau: f64 = (t - 1.0) / duration;
            mj.eval(t, &mut p, &mut v, &mut a);
            let s = 10.0 * tau.powi(3) - 15.0 * tau.powi(4) + 6.0 * tau.powi(5);
            assert!(close(p[0], dx * s));
            let (mut pp, mut pm, mut vp, mut vm) = ([0.0], [0.0], [0.0], [0.0]);
            mj.eval(t + h, &mut pp, &mut vp, &mut [0.0]);
            mj.eval(t - h, &mut pm, &mut vm, &mut [0.0]);
            assert!(((pp[0] - pm[0]) / (2.0 * h) - v[0]).abs() < 1e-8);
            assert!(((vp[0] - vm[0]) / (2.0 * h) - a[0]).abs() < 1e-6);
        }
    }

    #[test]
    fn minimum_jerk_rejects_bad_waypoints() {
        assert!(MinimumJerk::new(vec![0.0, 0.0], vec![vec![0.0], vec![1.0]]).is_err());
        assert!(MinimumJerk::new(vec![0.0, 1.0], vec![vec![0.0], vec![1.0, 2.0]]).is_err());
    }

    #[test]
    fn tables_interpolate_or_hold() {
        let mut t = TableSignal {
            time: vec![0.0, 1.0, 2.0],
            rows: vec![vec![0.0], vec![2.0], vec![1.0]],
            interpolation: Interpolation::Linear,
        };
        let mut o = [0.0];
        t.eval(0.5, &mut o);
        assert_eq!(o, [1.0]);
        t.eval(1.5, &mut o);
        assert_eq!(o, [1.5]);
        t.eval(5.0, &mut o);
        assert_eq!(o, [1.0]);
        t.interpolation = Interpolation::Hold;
        t.eval(0.99, &mut o);
        assert_eq!(o, [0.0]);
        t.eval(1.0, &mut o);
        assert_eq!(o, [2.0]);
    }
}
