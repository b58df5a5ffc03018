//! Admittance control (eqs. 8-9): the virtual state (e_d, e_d') of the target impedance and the
//! inner position loop. x_d = x0 + e_d, x_d' = dx0 + e_d'.

/// Eq. 9: `F_ADM = -Kp (x - x_d) - Kv (x' - x_d')` written with e = x - x0, ev = x' - dx0:
/// `-Kp (e - e_d) - Kv (ev - e_d')`.
pub fn f_adm(kp: f64, kv: f64, e: f64, ev: f64, e_d: f64, de_d: f64) -> f64 {
    -kp * (e - e_d) - kv * (ev - de_d)
}

/// Eq. 8 solved for the virtual acceleration: `e_d'' = (F_env - Dd e_d' - Kd e_d) / Md`.
pub fn virtual_accel(md: f64, dd: f64, kd: f64, f_env: f64, e_d: f64, de_d: f64) -> f64 {
    (f_env - dd * de_d - kd * e_d) / md
}

/// Time derivative of eq. 9: `F_ADM' = -Kp (x' - x_d') - Kv (x'' - x_d'')` with
/// ev = x' - dx0, av = x'' - ddx0 and e_d'' from eq. 8.
#[allow(clippy::too_many_arguments)]
pub fn f_adm_dot(
    kp: f64,
    kv: f64,
    md: f64,
    dd: f64,
    kd: f64,
    f_env: f64,
    ev: f64,
    av: f64,
    e_d: f64,
    de_d: f64,
) -> f64 {
    let dde_d = virtual_accel(md, dd, kd, f_env, e_d, de_d);
    -kp * (ev - de_d) - kv * (av - dde_d)
}
