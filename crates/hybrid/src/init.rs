//! The five initialisations of the admittance virtual state (e_d, e_d') at the
//! impedance-to-admittance switch (paper section 3.1), for one DoF.
//!
//! With `F_ADM(e_d, e_d') = -Kp (e - e_d) - Kv (ev - e_d')` (e = x - x0, ev = x' - dx0):
//! - eq. 13: `e_d = e + Kp^-1 [Kv (ev - e_d') + F_IMP]` gives F_ADM = F_IMP for any e_d';
//! - eq. 14 (corrected): `e_d' = ev + Kp^-1 [Kv (av - e_d'') + F_IMP']`, av = x'' - ddx0;
//! - eq. 15: `e_d' = [F_IMP + Kp (e - e_d) + Kv ev] / Kv` is F_ADM = F_IMP solved for e_d'.

use serde::{Deserialize, Serialize};

use crate::admittance::{f_adm_dot, virtual_accel};
use crate::params::SwitchInit;

/// Everything an initialisation needs at one tick, for one DoF.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitInputs {
    /// e = x - x0.
    pub e: f64,
    /// ev = x' - dx0.
    pub ev: f64,
    /// av = x'' - ddx0 (x'' estimated).
    pub av: f64,
    /// Setpoint velocity dx0 (Ott's method ignores it).
    pub dx0: f64,
    /// Setpoint acceleration ddx0 (Ott's method ignores it).
    pub ddx0: f64,
    /// F_IMP at this tick (the component of this DoF).
    pub f_imp: f64,
    /// Estimated F_IMP'.
    pub df_imp: f64,
    /// Measured F_env.
    pub f_env: f64,
    /// Target inertia Md.
    pub md: f64,
    /// Target damping Dd.
    pub dd: f64,
    /// Target stiffness Kd.
    pub kd: f64,
    /// Inner-loop stiffness Kp.
    pub kp: f64,
    /// Inner-loop damping Kv.
    pub kv: f64,
    /// Tick length \[s\].
    pub dt: f64,
}

/// An initialised virtual state and what it leaves at the switch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitPair {
    /// e_d (x_d = x0 + e_d).
    pub e_d: f64,
    /// e_d' (x_d' = dx0 + e_d').
    pub de_d: f64,
    /// Iterations used (Algorithm 1; 0 for the closed-form methods).
    pub iterations: u32,
}

impl InitInputs {
    /// Eq. 13 for a given e_d'.
    pub fn eq13(&self, de_d: f64) -> f64 {
        self.e + (self.kv * (self.ev - de_d) + self.f_imp) / self.kp
    }

    /// Eq. 15 for a given e_d.
    pub fn eq15(&self, e_d: f64) -> f64 {
        (self.f_imp + self.kp * (self.e - e_d) + self.kv * self.ev) / self.kv
    }

    /// F_ADM' - F_IMP' of a pair, with e_d'' from eq. 8.
    pub fn rate_mismatch(&self, e_d: f64, de_d: f64) -> f64 {
        f_adm_dot(
            self.kp, self.kv, self.md, self.dd, self.kd, self.f_env, self.ev, self.av, e_d, de_d,
        ) - self.df_imp
    }

    /// The same inputs as Ott's method sees them: dx0 = ddx0 = 0 in eqs. 13-14, so the
    /// velocity and acceleration errors become x' and x''.
    pub fn ott_view(&self) -> InitInputs {
        InitInputs {
            ev: self.ev + self.dx0,
            av: self.av + self.ddx0,
            ..*self
        }
    }

    /// Eq. 14 with e_d'' as the backward difference (cand - prev)/dt of the e_d' candidates.
    /// The explicit form (previous two candidates) is unstable for Kv/(Kp dt) > 1/2 (14 at the
    /// paper's gains and 1 kHz), so the difference includes this tick's candidate and eq. 14 is
    /// solved for it: `cand (1 + beta) = ev + [Kv av + F_IMP'] / Kp + beta prev`,
    /// beta = Kv / (Kp dt).
    pub fn eq14_candidate(&self, prev: f64) -> f64 {
        let beta = self.kv / (self.kp * self.dt);
        let c = self.ev + (self.kv * self.av + self.df_imp) / self.kp;
        (c + beta * prev) / (1.0 + beta)
    }
}

/// Slope d(F_ADM' - F_IMP')/d e_d along the F-continuous line e_d' = eq15(e_d):
/// `-Kp^2/Kv + (Dd Kp - Kv Kd)/Md`.
pub fn continuity_slope(i: &InitInputs) -> f64 {
    -i.kp * i.kp / i.kv + (i.dd * i.kp - i.kv * i.kd) / i.md
}

/// Eqs. 13-14: the algebraic pair from the eq. 14 candidate of this tick.
pub fn algebraic(i: &InitInputs, cand: f64) -> InitPair {
    InitPair {
        e_d: i.eq13(cand),
        de_d: cand,
        iterations: 0,
    }
}

/// Eqs. 15-16: e_d integrated from eq. 15 during the impedance phase, e_d' from eq. 15.
pub fn differential(i: &InitInputs, e_d_integrated: f64) -> InitPair {
    InitPair {
        e_d: e_d_integrated,
        de_d: i.eq15(e_d_integrated),
        iterations: 0,
    }
}

/// Algorithm 1, from the algebraic pair: step e_d by `step` in the direction that reduces
/// |F_ADM' - F_IMP'|, halve the step and reverse whenever the sign of the mismatch flips,
/// e_d' from eq. 15 (F stays continuous), stop when |mismatch| < tol or after `max` iterations.
pub fn iterative(i: &InitInputs, start: InitPair, tol: f64, step: f64, max: u32) -> InitPair {
    let slope = continuity_slope(i);
    let mut e_d = start.e_d;
    let mut de_d = i.eq15(e_d);
    let mut g = i.rate_mismatch(e_d, de_d);
    let mut step = step;
    let mut it = 0;
    if slope == 0.0 || !slope.is_finite() {
        return InitPair {
            e_d,
            de_d,
            iterations: 0,
        };
    }
    let mut dir = -g.signum() * slope.signum();
    while it < max && g.abs() >= tol {
        e_d += dir * step;
        de_d = i.eq15(e_d);
        let g_new = i.rate_mismatch(e_d, de_d);
        if g_new.signum() != g.signum() {
            step *= 0.5;
            dir = -dir;
        }
        g = g_new;
        it += 1;
    }
    InitPair {
        e_d,
        de_d,
        iterations: it,
    }
}

/// Ours: F_ADM = F_IMP and F_ADM' = F_IMP' (e_d'' from eq. 8), two linear equations
/// `Kp e_d + Kv e_d' = F_IMP + Kp e + Kv ev`,
/// `-(Kv Kd/Md) e_d + (Kp - Kv Dd/Md) e_d' = F_IMP' + Kp ev + Kv av - Kv F_env/Md`,
/// solved by Cramer's rule. `None` when the determinant vanishes (then fall back).
pub fn exact(i: &InitInputs) -> Option<InitPair> {
    let a11 = i.kp;
    let a12 = i.kv;
    let a21 = -i.kv * i.kd / i.md;
    let a22 = i.kp - i.kv * i.dd / i.md;
    let r1 = i.f_imp + i.kp * i.e + i.kv * i.ev;
    let r2 = i.df_imp + i.kp * i.ev + i.kv * i.av - i.kv * i.f_env / i.md;
    let det = a11 * a22 - a12 * a21;
    let scale = (a11 * a22).abs() + (a12 * a21).abs();
    if det.abs() <= 1e-12 * scale || !det.is_finite() {
        return None;
    }
    let de_d = (a11 * r2 - a21 * r1) / det;
    // e_d from eq. 13 (the first equation) keeps F_ADM = F_IMP to rounding.
    Some(InitPair {
        e_d: i.eq13(de_d),
        de_d,
        iterations: 0,
    })
}

/// The pair for `method` at the switch tick. `cand` is this tick's eq. 14 candidate (computed
/// from `i` for algebraic/iterative/exact, from `i.ott_view()` for ott); `e_d_integrated` the
/// differential state.
#[allow(clippy::too_many_arguments)]
pub fn initialise(
    method: SwitchInit,
    i: &InitInputs,
    cand: f64,
    e_d_integrated: f64,
    tol: f64,
    step: f64,
    max: u32,
) -> InitPair {
    match method {
        SwitchInit::Ott => algebraic(&i.ott_view(), cand),
        SwitchInit::Algebraic => algebraic(i, cand),
        SwitchInit::Differential => differential(i, e_d_integrated),
        SwitchInit::Iterative => iterative(i, algebraic(i, cand), tol, step, max),
        SwitchInit::Exact => exact(i).unwrap_or_else(|| algebraic(i, cand)),
    }
}

/// e_d'' from eq. 8 for a pair (exposed for diagnostics).
pub fn pair_accel(i: &InitInputs, p: &InitPair) -> f64 {
    virtual_accel(i.md, i.dd, i.kd, i.f_env, p.e_d, p.de_d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::admittance::f_adm;

    fn sample() -> InitInputs {
        let (md, kd, kp): (f64, f64, f64) = (10.0, 500.0, 10000.0);
        let kv = 2.0 * (kd * md).sqrt();
        InitInputs {
            e: -0.004,
            ev: 0.012,
            av: -0.3,
            dx0: 0.05,
            ddx0: 0.2,
            f_imp: 3.5,
            df_imp: -40.0,
            f_env: 6.0,
            md,
            dd: 2.0 * (kd * md).sqrt(),
            kd,
            kp,
            kv,
            dt: 1e-3,
        }
    }

    /// Eq. 13 and 15 give F_ADM = F_IMP (the definition of F continuity).
    #[test]
    fn eq13_eq15_continuity() {
        let i = sample();
        for v in [-1.0, 0.0, 0.3] {
            let f = f_adm(i.kp, i.kv, i.e, i.ev, i.eq13(v), v);
            assert!((f - i.f_imp).abs() < 1e-12);
        }
        for e_d in [-0.1, 0.0, 0.02] {
            let f = f_adm(i.kp, i.kv, i.e, i.ev, e_d, i.eq15(e_d));
            assert!((f - i.f_imp).abs() < 1e-11);
        }
    }

    /// Exact: both residuals vanish (F and F' continuity, the two equations it solves).
    #[test]
    fn exact_solves_both() {
        let i = sample();
        let p = exact(&i).unwrap();
        let f = f_adm(i.kp, i.kv, i.e, i.ev, p.e_d, p.de_d);
        assert!((f - i.f_imp).abs() < 1e-11);
        assert!(i.rate_mismatch(p.e_d, p.de_d).abs() < 1e-8);
    }

    /// Algorithm 1 approaches the exact fixed point as tol shrinks, and stops on tol.
    #[test]
    fn iterative_converges_to_exact() {
        let i = sample();
        let ex = exact(&i).unwrap();
        let start = algebraic(&i, i.eq14_candidate(i.ev));
        let mut last = f64::INFINITY;
        for tol in [1e-1, 1e-3, 1e-6] {
            let p = iterative(&i, start, tol, 1e-4, 200);
            assert!(i.rate_mismatch(p.e_d, p.de_d).abs() < tol);
            let err = (p.e_d - ex.e_d).abs();
            assert!(err < last, "tol {tol}: {err} !< {last}");
            last = err;
        }
    }

    /// Issue 15, item 8: Algorithm 1's initial step, ours (1e-4 m) against the paper's
    /// (0.02 m, section 4.2), at the default tol (1e-3 N/s) and iter.max (100). Both reach
    /// tol and the exact fixed point (independent: the two linear equations of `exact`); from
    /// the algebraic start, 0.29 mm away here, ours takes 24 iterations and the paper's 32:
    /// its first step overshoots 70-fold and log2(0.02 / 1e-4) = 7.6 halvings follow.
    #[test]
    fn iterative_step_ours_and_the_papers() {
        let i = sample();
        let ex = exact(&i).unwrap();
        let start = algebraic(&i, i.eq14_candidate(i.ev));
        let run = |step: f64| {
            let p = iterative(&i, start, 1e-3, step, 100);
            assert!(
                i.rate_mismatch(p.e_d, p.de_d).abs() < 1e-3,
                "step {step}: {p:?}"
            );
            assert!((p.e_d - ex.e_d).abs() < 1e-8, "step {step}: {p:?}");
            p.iterations
        };
        assert_eq!((run(1e-4), run(0.02)), (24, 32));
    }

    /// Ott's pair: F_ADM - F_IMP = Kv dx0 (the jump the paper removes).
    #[test]
    fn ott_jump() {
        let i = sample();
        let cand = i.ott_view().eq14_candidate(i.ev + i.dx0);
        let p = algebraic(&i.ott_view(), cand);
        let f = f_adm(i.kp, i.kv, i.e, i.ev, p.e_d, p.de_d);
        assert!(((f - i.f_imp) - i.kv * i.dx0).abs() < 1e-9 * (i.kv * i.dx0).abs());
    }
}
