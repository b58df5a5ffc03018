//! The controller: inputs, outputs, state and the tick (DESIGN.md section 3).
//!
//! Order of one tick at time t (inputs read at t, outputs are this tick's command), one private
//! step function each, called in this order by [`Controller::tick`]:
//! 1. `check_tick`: dt and the inputs used by the robot mode;
//! 2. `robot_terms`: panda mode evaluates the model (pose, J, J'q', M, C q', g, Mx); Cartesian
//!    mode takes x_in, dx_in, Mx_in;
//! 3. `gains_in_force`: the gains approach the tuned parameters (`gain_filter_tau`);
//! 4. `impedance`: e = x - x0 (log-map orientation error), ev = x' - dx0, Dd (eq. 23), F_IMP
//!    (eq. 4) for all DoFs; backward differences x'' and F_IMP' (optional low-pass);
//! 5. `stiffness_and_clocks`: per DoF the stiffness for the n law (input or estimator), the
//!    clock advances (eqs. 11, 17, 22);
//! 6. `laws`: per DoF, impedance phase -> F_IMP,i (and the initialisation helpers are
//!    maintained); switch to admittance -> initialise (e_d, e_d') by `switch.init`, F_ADM,i;
//!    admittance phase -> F_ADM,i (eq. 9); the outputs x_d, x_ref and p;
//! 7. `advance_virtual_states`: the virtual states (admittance, x_ref, differential helper)
//!    advance to t + dt by the exact ZOH discretisation with F_env held;
//! 8. `torque`: panda mode tau (eq. 3) + null space, rate limit, saturation;
//! 9. `check_results`: the outputs and the state are finite.
//!
//! Steps 3-9 advance the state in place and the outputs are committed only after step 9; a
//! rejected tick restores the state copied before step 3, so it changes nothing. Steps 7 and
//! 8 are independent (8 reads F_CTRL and the robot terms, 7 the errors and F_env).

use nalgebra::{Matrix3, Matrix6, Rotation3, Vector3, Vector6};
use panda::{Data, Matrix6x7, Panda, PandaError};
use serde::{Deserialize, Serialize};

use crate::Vector7;
use crate::admittance;
use crate::estimator::{EstimatorSettings, StiffnessEstimator};
use crate::impedance;
use crate::init::{self, InitInputs};
use crate::orientation::{RpyRotation, pose_error_r0, pose_plus_r0, rotation_from_rpy};
use crate::params::{CartesianInertia, NStiffness, ParamError, Params, RobotMode, SwitchInit};
use crate::switching::{Clock, Event, Laws, Phase};
use crate::torque;
use crate::zoh::{Zoh2, flush, lowpass_alpha};

/// Inputs of one tick (INTERFACE.md HybridController inputs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// `q[1..7]` \[rad\] (panda mode).
    pub q: Vector7,
    /// `dq[1..7]` \[rad/s\] (panda mode).
    pub dq: Vector7,
    /// `F_ext[1..6]`: wrench the environment exerts on the robot, at the TCP, base frame.
    pub f_ext: Vector6<f64>,
    /// `x0[1..6]`: setpoint pose `[x, y, z, roll, pitch, yaw]`.
    pub x0: Vector6<f64>,
    /// `dx0[1..6]`: setpoint twist `[v; w]`.
    pub dx0: Vector6<f64>,
    /// `ddx0[1..6]`: setpoint acceleration.
    pub ddx0: Vector6<f64>,
    /// `K_env[1..6]`: environment stiffness (n.stiffness = input).
    pub k_env: Vector6<f64>,
    /// `x_in[1..6]`: measured pose (cartesian mode).
    pub x_in: Vector6<f64>,
    /// `dx_in[1..6]`: measured twist (cartesian mode).
    pub dx_in: Vector6<f64>,
    /// `Mx_in[1..6]`: Cartesian inertia diagonal, > 0 (cartesian mode).
    pub mx_in: Vector6<f64>,
}

impl Default for Inputs {
    /// Zeros, except q = the ready pose and Mx_in = 1.
    fn default() -> Self {
        Inputs {
            q: Vector7::from_column_slice(&panda::READY_POSE),
            dq: Vector7::zeros(),
            f_ext: Vector6::zeros(),
            x0: Vector6::zeros(),
            dx0: Vector6::zeros(),
            ddx0: Vector6::zeros(),
            k_env: Vector6::zeros(),
            x_in: Vector6::zeros(),
            dx_in: Vector6::zeros(),
            mx_in: Vector6::repeat(1.0),
        }
    }
}

/// Outputs of the last tick (INTERFACE.md HybridController outputs, plus diagnostics).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// `tau[1..7]` \[N m\]: joint torque command (zero in cartesian mode).
    pub tau: Vector7,
    /// `F_ctrl[1..6]`: the Cartesian control wrench F_CTRL.
    pub f_ctrl: Vector6<f64>,
    /// `adm[1..6]`: DoF in its admittance phase.
    pub adm: [bool; 6],
    /// `n[1..6]`: duty cycle (impedance share) in force.
    pub n: Vector6<f64>,
    /// `delta[1..6]` \[s\]: switching period in force.
    pub delta: Vector6<f64>,
    /// What [`Outputs::x`] converts: the measured pose used.
    measured: MeasuredPose,
    /// What [`Outputs::x_d`] converts (`None` before the first tick: x_d = 0).
    desired: Option<DesiredPose>,
    /// `x_ref[1..6]`: ideal impedance reference (eq. 20).
    pub x_ref: Vector6<f64>,
    /// `p[1..6]`: x - x_ref.
    pub p: Vector6<f64>,
    /// `Mx[1..6]`: diagonal of the Cartesian inertia in use.
    pub mx: Vector6<f64>,
    /// `K_hat[1..6]`: stiffness the n law used.
    pub k_hat: Vector6<f64>,
    // ---- diagnostics beyond INTERFACE.md ----
    /// `F_imp[1..6]`: eq. 4 at this tick (computed for every DoF, whatever its phase).
    pub f_imp: Vector6<f64>,
    /// `switched[1..6]`: an impedance-to-admittance switch happened at this tick.
    pub switched: [bool; 6],
    /// `F_jump[1..6]`: F_ADM - F_IMP at the last impedance-to-admittance switch.
    pub f_jump: Vector6<f64>,
    /// `dF_jump[1..6]`: F_ADM' - F_IMP' at the last switch (e_d'' by eq. 8, F_IMP' estimated).
    pub df_jump: Vector6<f64>,
    /// `contact[1..6]`: estimator's contact detection.
    pub contact: [bool; 6],
    /// `tau_rate_limited`: joint-ticks limited by tau.rate_max so far.
    pub tau_rate_limited: u64,
    /// `tau_saturated`: joint-ticks saturated at tau.max so far.
    pub tau_saturated: u64,
    /// Time of this tick \[s\] (0 at the first tick).
    pub time: f64,
}

/// The measured pose of a tick, kept as the tick has it: its conversion to roll, pitch and
/// yaw is left to [`Outputs::x`], for the masters that read `x`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum MeasuredPose {
    /// Cartesian mode's input `x_in` (and the pose of the initial outputs).
    Pose(Vector6<f64>),
    /// Panda mode: the model's TCP orientation and position.
    Tcp {
        rotation: Matrix3<f64>,
        position: Vector3<f64>,
    },
}

impl Default for MeasuredPose {
    fn default() -> Self {
        MeasuredPose::Pose(Vector6::zeros())
    }
}

/// x_d = x0 + e_d of a tick (eq. 20's chart at R0), kept unconverted for [`Outputs::x_d`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct DesiredPose {
    x0: Vector6<f64>,
    e_d: Vector6<f64>,
    r0: Rotation3<f64>,
}

impl Outputs {
    /// `x[1..6]`: the measured pose used `[position; roll, pitch, yaw]` (converted when asked:
    /// it is a diagnostic most loops do not read).
    pub fn x(&self) -> Vector6<f64> {
        match &self.measured {
            MeasuredPose::Pose(x) => *x,
            MeasuredPose::Tcp { rotation, position } => {
                panda::pose_from_rotation_translation(rotation, position)
            }
        }
    }

    /// `x_d[1..6]`: admittance reference x0 + e_d (during the impedance phase: the candidate
    /// of the selected method, eq. 13 with the eq. 14 candidate, or the differential state);
    /// converted when asked, 0 before the first tick.
    pub fn x_d(&self) -> Vector6<f64> {
        self.desired
            .as_ref()
            .map_or_else(Vector6::zeros, |d| pose_plus_r0(&d.x0, &d.e_d, &d.r0))
    }
}

/// A rejected tick; the controller's state and outputs are unchanged.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum TickError {
    /// dt must be finite and > 0.
    #[error("dt = {0} must be finite and > 0")]
    BadDt(f64),
    /// A non-finite input; `name[index]` with the INTERFACE.md name and 1-based index.
    #[error("input {name}[{index}] = {value} is not finite")]
    NonFinite {
        /// INTERFACE.md name (`q`, `F_ext`, `Mx_in`, ...).
        name: &'static str,
        /// 1-based element index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// `Mx_in[index]` must be > 0.
    #[error("input {name}[{index}] = {value} must be > 0")]
    NonPositive {
        /// INTERFACE.md name.
        name: &'static str,
        /// 1-based element index.
        index: usize,
        /// The value.
        value: f64,
    },
    /// The robot model could not be evaluated (e.g. singular Jacobian).
    #[error("robot model: {0}")]
    Model(#[from] PandaError),
    /// The law produced a non-finite value from finite inputs (extreme magnitudes).
    #[error("non-finite result in {0}")]
    NonFiniteResult(&'static str),
}

fn check<const N: usize>(
    name: &'static str,
    v: &nalgebra::SVector<f64, N>,
) -> Result<(), TickError> {
    for (i, &value) in v.iter().enumerate() {
        if !value.is_finite() {
            return Err(TickError::NonFinite {
                name,
                index: i + 1,
                value,
            });
        }
    }
    Ok(())
}

/// Gains in force (they approach the tuned parameters, see `Params::gain_filter_tau`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Gains {
    md: Vector6<f64>,
    kd: Vector6<f64>,
    hd: Vector6<f64>,
    kp: Vector6<f64>,
    kv: Vector6<f64>,
    ns_k: f64,
    ns_d: f64,
}

impl Gains {
    fn of(p: &Params) -> Gains {
        Gains {
            md: p.md,
            kd: p.kd,
            hd: p.hd,
            kp: p.kp,
            kv: p.kv,
            ns_k: p.nullspace_k,
            ns_d: p.nullspace_d,
        }
    }

    fn approach(&mut self, p: &Params, alpha: f64) {
        fn go(x: &mut f64, target: f64, alpha: f64) {
            let d = target - *x;
            if d.abs() <= 1e-12 * target.abs() || alpha >= 1.0 {
                *x = target;
            } else {
                *x += alpha * d;
            }
        }
        for i in 0..6 {
            go(&mut self.md[i], p.md[i], alpha);
            go(&mut self.kd[i], p.kd[i], alpha);
            go(&mut self.hd[i], p.hd[i], alpha);
            go(&mut self.kp[i], p.kp[i], alpha);
            go(&mut self.kv[i], p.kv[i], alpha);
        }
        go(&mut self.ns_k, p.nullspace_k, alpha);
        go(&mut self.ns_d, p.nullspace_d, alpha);
    }

    fn dd(&self) -> Vector6<f64> {
        Vector6::from_fn(|i, _| 2.0 * self.hd[i] * (self.kd[i] * self.md[i]).sqrt())
    }
}

/// State of one Cartesian DoF.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Dof {
    clock: Clock,
    /// Admittance virtual state (valid in the admittance phase).
    e_d: f64,
    de_d: f64,
    /// Eq. 14 candidate e_d' of the last impedance tick.
    cand: f64,
    /// Differential-method state (eq. 15), integrated during the impedance phase.
    e_d_diff: f64,
    /// Ideal reference e_ref = x_ref - x0 and its rate.
    e_ref: f64,
    de_ref: f64,
    zoh: Zoh2,
    f_jump: f64,
    df_jump: f64,
}

impl Default for Dof {
    fn default() -> Self {
        Dof {
            clock: Clock::default(),
            e_d: 0.0,
            de_d: 0.0,
            cand: 0.0,
            e_d_diff: 0.0,
            e_ref: 0.0,
            de_ref: 0.0,
            zoh: Zoh2::default(),
            f_jump: 0.0,
            df_jump: 0.0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    started: bool,
    time: f64,
    gains: Gains,
    dof: [Dof; 6],
    prev_dx: Vector6<f64>,
    acc: Vector6<f64>,
    prev_f_imp: Vector6<f64>,
    df_imp: Vector6<f64>,
    /// The previous command without gravity (zero before the first tick: the hold command).
    prev_tau: Vector7,
    est: [StiffnessEstimator; 6],
    rate_count: u64,
    sat_count: u64,
}

impl State {
    fn new(p: &Params) -> State {
        State {
            started: false,
            time: 0.0,
            gains: Gains::of(p),
            dof: Default::default(),
            prev_dx: Vector6::zeros(),
            acc: Vector6::zeros(),
            prev_f_imp: Vector6::zeros(),
            df_imp: Vector6::zeros(),
            prev_tau: Vector7::zeros(),
            est: std::array::from_fn(|i| StiffnessEstimator::new(p.est_k_init[i])),
            rate_count: 0,
            sat_count: 0,
        }
    }
}

/// The hybrid impedance/admittance controller. Clone it or serialize it (serde) to save and
/// restore its state; the Panda model and its workspace are not serialized (the model is rebuilt
/// as `Panda::gaz2019()`; use [`Controller::set_model`] after deserializing a custom one).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Controller {
    params: Params,
    state: State,
    outputs: Outputs,
    #[serde(skip, default = "Panda::gaz2019")]
    model: Panda,
    #[serde(skip)]
    data: Data,
    /// R0 of the last setpoint orientation (the setpoint's orientation rarely changes).
    #[serde(skip)]
    r0: RpyRotation,
    /// The gains in force were found at the tuned parameters (step 3 has nothing to do until
    /// the parameters or the state change; false after deserializing, so the next tick
    /// compares again).
    #[serde(skip)]
    gains_settled: bool,
}

impl PartialEq for Controller {
    /// Equal parameters, state and outputs (the model workspace is scratch).
    fn eq(&self, o: &Controller) -> bool {
        self.params == o.params
            && self.state == o.state
            && self.outputs == o.outputs
            && self.model == o.model
    }
}

impl Controller {
    /// A controller with the Panda model of Gaz et al. with the Franka Hand.
    pub fn new(params: Params) -> Result<Self, ParamError> {
        Self::with_model(params, Panda::gaz2019())
    }

    /// A controller with a given robot model (panda mode).
    pub fn with_model(params: Params, model: Panda) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Controller {
            state: State::new(&params),
            params,
            outputs: Outputs::default(),
            data: Data::new(&model),
            model,
            r0: RpyRotation::default(),
            gains_settled: false,
        })
    }

    /// Replaces the robot model (keeps the state).
    pub fn set_model(&mut self, model: Panda) {
        self.data = Data::new(&model);
        self.model = model;
    }

    /// The robot model.
    pub fn model(&self) -> &Panda {
        &self.model
    }

    /// Parameters in force (the tuned targets; gains approach them by `gain_filter_tau`).
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// New parameters: validated; after the first tick, changing a non-tunable parameter
    /// (`robot.mode`, `cartesian.inertia`) is rejected. See [`Params`] for how each takes effect.
    pub fn set_params(&mut self, params: Params) -> Result<(), ParamError> {
        params.validate()?;
        if self.state.started {
            self.params.tunable_diff(&params)?;
        } else {
            self.state.gains = Gains::of(&params);
            self.state.est = std::array::from_fn(|i| StiffnessEstimator::new(params.est_k_init[i]));
        }
        self.params = params;
        self.gains_settled = false;
        Ok(())
    }

    /// Back to the state after [`Controller::new`] (parameters kept).
    pub fn reset(&mut self) {
        self.state = State::new(&self.params);
        self.outputs = Outputs::default();
        self.gains_settled = false;
    }

    /// Outputs of the last successful tick.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Whether the first tick has run.
    pub fn started(&self) -> bool {
        self.state.started
    }

    /// Time of the next tick \[s\].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    fn check_inputs(&self, u: &Inputs) -> Result<(), TickError> {
        check("F_ext", &u.f_ext)?;
        check("x0", &u.x0)?;
        check("dx0", &u.dx0)?;
        check("ddx0", &u.ddx0)?;
        if self.params.n_stiffness == NStiffness::Input {
            check("K_env", &u.k_env)?;
        }
        match self.params.robot_mode {
            RobotMode::Panda => {
                check("q", &u.q)?;
                check("dq", &u.dq)?;
            }
            RobotMode::Cartesian => {
                check("x_in", &u.x_in)?;
                check("dx_in", &u.dx_in)?;
                check("Mx_in", &u.mx_in)?;
                for (i, &m) in u.mx_in.iter().enumerate() {
                    if m <= 0.0 {
                        return Err(TickError::NonPositive {
                            name: "Mx_in",
                            index: i + 1,
                            value: m,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// The outputs before the first tick, from the inputs known at initialization: the
    /// command that holds the arm where it is (tau = g(q) when `output.gravity`, else 0; no
    /// Cartesian wrench), and the measured pose and Cartesian inertia; the switching outputs
    /// (n, delta, adm) stay 0 until the first tick starts the clocks. The first tick's
    /// torque-rate limit starts from this hold command. Errors as [`Controller::tick`];
    /// after the first tick it only returns the current outputs.
    pub fn initial_outputs(&mut self, u: &Inputs) -> Result<&Outputs, TickError> {
        if self.state.started {
            return Ok(&self.outputs);
        }
        self.check_inputs(u)?;
        let p = &self.params;
        let mut out = Outputs::default();
        match p.robot_mode {
            RobotMode::Panda => {
                panda::compute_all_terms(&self.model, &mut self.data, &u.q, &u.dq)?;
                let mx = panda::cartesian_inertia(&self.data, p.cartesian_inertia)?;
                out.measured = MeasuredPose::Pose(self.data.pose);
                out.mx = mx.diagonal();
                if p.output_gravity {
                    out.tau = self.data.gravity;
                }
            }
            RobotMode::Cartesian => {
                out.measured = MeasuredPose::Pose(u.x_in);
                out.mx = u.mx_in;
            }
        }
        self.outputs = out;
        Ok(&self.outputs)
    }

    /// One control tick of length `dt` with the inputs at its start. On error nothing changes.
    pub fn tick(&mut self, u: &Inputs, dt: f64) -> Result<&Outputs, TickError> {
        self.check_tick(u, dt)?;
        let robot = self.robot_terms(u)?;
        let r0 = self.r0.of(u.x0[3], u.x0[4], u.x0[5]);
        // Steps 3-9 advance the state in place; a rejected tick restores this copy (one copy
        // of the state per tick instead of a working copy in and out).
        let before = self.state;
        match self.advance(u, &robot, r0, dt) {
            Ok(out) => {
                self.outputs = out;
                Ok(&self.outputs)
            }
            Err(e) => {
                self.state = before;
                Err(e)
            }
        }
    }

    /// Steps 3-9 on `self.state`, the outputs of the tick when they and the state are finite
    /// (the state may then be half advanced: [`Controller::tick`] restores it).
    fn advance(
        &mut self,
        u: &Inputs,
        robot: &Robot,
        r0: Rotation3<f64>,
        dt: f64,
    ) -> Result<Outputs, TickError> {
        let (p, next) = (&self.params, &mut self.state);
        if !self.gains_settled {
            self.gains_settled = next.gains_in_force(p, dt);
        }
        let imp = next.impedance(p, u, robot, r0, dt);
        let mut out = Outputs {
            measured: robot.measured,
            mx: robot.mx.diagonal(),
            f_imp: imp.f_imp,
            time: next.time,
            ..Outputs::default()
        };
        let events = next.stiffness_and_clocks(p, u, robot, &imp.e, dt, &mut out);
        next.laws(p, u, &imp, &events, dt, &mut out);
        next.advance_virtual_states(u, &imp, dt);
        next.torque(p, &self.data, robot.jt_pinv.as_ref(), u, dt, &mut out);
        check_results(&out, next)?;
        next.time += dt;
        next.started = true;
        Ok(out)
    }

    /// Step 1: dt finite and > 0, the inputs the robot mode uses finite (Mx_in > 0).
    fn check_tick(&self, u: &Inputs, dt: f64) -> Result<(), TickError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(TickError::BadDt(dt));
        }
        self.check_inputs(u)
    }

    /// Step 2: the robot terms. Panda mode evaluates the model at (q, q'); Cartesian mode
    /// takes x_in, dx_in and Mx = diag(Mx_in).
    fn robot_terms(&mut self, u: &Inputs) -> Result<Robot, TickError> {
        let p = &self.params;
        Ok(match p.robot_mode {
            RobotMode::Panda => {
                // All terms but the TCP transform's quaternion, which the law does not read.
                panda::compute_dynamics_terms(&self.model, &mut self.data, &u.q, &u.dq)?;
                let d = &self.data;
                // Eq. 5's (J^T)^+ serves the null-space projector of the torque too.
                let (mx, jt_pinv) = match p.cartesian_inertia {
                    CartesianInertia::Pseudoinverse => {
                        let x = panda::jacobian_transpose_pseudoinverse(&d.jacobian)?;
                        (panda::pseudoinverse_inertia(&x, &d.mass), Some(x))
                    }
                    kind => (panda::cartesian_inertia(d, kind)?, None),
                };
                let jdot_qdot = if p.jdot_compensation {
                    d.jdot_qdot
                } else {
                    Vector6::zeros()
                };
                Robot {
                    position: d.tcp_position,
                    rotation: Rotation3::from_matrix_unchecked(d.tcp_rotation),
                    measured: MeasuredPose::Tcp {
                        rotation: d.tcp_rotation,
                        position: d.tcp_position,
                    },
                    dx: d.twist,
                    mx,
                    jdot_qdot,
                    jt_pinv,
                }
            }
            RobotMode::Cartesian => Robot {
                position: Vector3::new(u.x_in[0], u.x_in[1], u.x_in[2]),
                rotation: rotation_from_rpy(u.x_in[3], u.x_in[4], u.x_in[5]),
                measured: MeasuredPose::Pose(u.x_in),
                dx: u.dx_in,
                mx: Matrix6::from_diagonal(&u.mx_in),
                jdot_qdot: Vector6::zeros(),
                jt_pinv: None,
            },
        })
    }
}

/// The robot terms of one tick (step 2).
struct Robot {
    /// TCP position (base frame).
    position: Vector3<f64>,
    /// TCP orientation R.
    rotation: Rotation3<f64>,
    /// Measured pose x (its source, converted when asked).
    measured: MeasuredPose,
    /// Measured twist x'.
    dx: Vector6<f64>,
    /// Cartesian inertia Mx (eq. 5, or the dynamically consistent one).
    mx: Matrix6<f64>,
    /// J'q' of eq. 4 (zero in Cartesian mode or with `jdot.compensation` off).
    jdot_qdot: Vector6<f64>,
    /// (J^T)^+ of eq. 5 (panda mode with `cartesian.inertia` = pseudoinverse).
    jt_pinv: Option<Matrix6x7>,
}

/// The target impedance terms of one tick (step 4).
struct Impedance {
    /// Setpoint orientation R0.
    r0: Rotation3<f64>,
    /// e = x - x0 (log-map orientation error).
    e: Vector6<f64>,
    /// ev = x' - dx0.
    ev: Vector6<f64>,
    /// Dd = 2 hd sqrt(Kd Md) of the gains in force (eq. 23).
    dd: Vector6<f64>,
    /// F_IMP (eq. 4).
    f_imp: Vector6<f64>,
}

impl State {
    /// Step 3: the gains in force approach the tuned parameters with time constant
    /// `gain_filter_tau` (they start at them at the first tick). Returns whether they were
    /// at them already (or start there).
    fn gains_in_force(&mut self, p: &Params, dt: f64) -> bool {
        let target = Gains::of(p);
        if !self.started {
            self.gains = target;
            return true;
        }
        if self.gains == target {
            return true;
        }
        let alpha = if p.gain_filter_tau > 0.0 {
            1.0 - (-dt / p.gain_filter_tau).exp()
        } else {
            1.0
        };
        self.gains.approach(p, alpha);
        false
    }

    /// Step 4: e, ev, Dd (eq. 23) and F_IMP (eq. 4) for all DoFs; the estimates of x'' and
    /// F_IMP' advance by backward differences (low-pass with `deriv_cutoff`).
    fn impedance(
        &mut self,
        p: &Params,
        u: &Inputs,
        robot: &Robot,
        r0: Rotation3<f64>,
        dt: f64,
    ) -> Impedance {
        let g = &self.gains;
        let dd = g.dd();
        let e = pose_error_r0(&robot.position, &robot.rotation, &u.x0, &r0);
        let ev = robot.dx - u.dx0;
        let (mx, jdq) = (&robot.mx, &robot.jdot_qdot);
        let f_imp = impedance::f_imp(mx, &g.md, &g.kd, &dd, &e, &ev, &u.ddx0, &u.f_ext, jdq);
        if self.started {
            let alpha = lowpass_alpha(p.deriv_cutoff, dt);
            let ddx = (robot.dx - self.prev_dx) / dt;
            let df_imp = (f_imp - self.prev_f_imp) / dt;
            self.acc += (ddx - self.acc) * alpha;
            self.df_imp += (df_imp - self.df_imp) * alpha;
            self.acc.apply(|v| *v = flush(*v));
            self.df_imp.apply(|v| *v = flush(*v));
        }
        self.prev_dx = robot.dx;
        self.prev_f_imp = f_imp;
        Impedance {
            r0,
            e,
            ev,
            dd,
            f_imp,
        }
    }

    /// Step 5: per DoF, the stiffness K_hat for the n law (`n.stiffness`: the input K_env or
    /// the estimator, updated here) and the clock's advance (eqs. 11, 17, 22).
    fn stiffness_and_clocks(
        &mut self,
        p: &Params,
        u: &Inputs,
        robot: &Robot,
        e: &Vector6<f64>,
        dt: f64,
        out: &mut Outputs,
    ) -> [Event; 6] {
        let mut events = [Event::None; 6];
        for (i, event) in events.iter_mut().enumerate() {
            let settings = EstimatorSettings {
                lambda: p.est_lambda,
                f_on: p.est_f_on[i],
                f_off: p.est_f_off[i],
                p0: p.est_p0,
                k_lo: p.est_k_lo,
                k_hi: p.est_k_hi,
            };
            // The estimator's coordinate: the position, or the orientation error.
            let x = if i < 3 { robot.position[i] } else { e[i] };
            self.est[i].update(x, robot.dx[i], u.f_ext[i], &settings);
            let k_hat = match p.n_stiffness {
                NStiffness::Input => u.k_env[i],
                NStiffness::Estimated => self.est[i].k_hat(),
            };
            out.k_hat[i] = k_hat;
            out.contact[i] = self.est[i].in_contact();
            let laws = Laws {
                n_mode: p.n_mode,
                n_fixed: p.n_fixed[i],
                switching: p.switch_dofs[i],
                k_min: p.k_min[i],
                k_max: p.k_max[i],
                k_soft: p.k_soft[i],
                k_stiff: p.k_stiff[i],
                delta_mode: p.delta_mode,
                delta0: p.delta0[i],
                m0: p.m0[i],
                a: p.a[i],
                delta_min: p.delta_min,
                delta_max: p.delta_max,
                k: k_hat,
                m: robot.mx[(i, i)],
                phase: p.switch_phase[i],
            };
            *event = self.dof[i].clock.advance(self.time, dt, &laws);
        }
        events
    }

    /// Step 6: per DoF, the law of its phase ([`Dof::law`]) gives F_CTRL,i; the outputs
    /// x_d = x0 + e_d, x_ref = x0 + e_ref (eq. 20) and p = x - x_ref, before step 7 advances
    /// the virtual states.
    fn laws(
        &mut self,
        p: &Params,
        u: &Inputs,
        imp: &Impedance,
        events: &[Event; 6],
        dt: f64,
        out: &mut Outputs,
    ) {
        let mut e_d = Vector6::zeros();
        let mut e_ref = Vector6::zeros();
        for (i, &event) in events.iter().enumerate() {
            let init_in = self.init_inputs(i, u, imp, dt);
            let eq14_in = if p.switch_init == SwitchInit::Ott {
                init_in.ott_view()
            } else {
                init_in
            };
            let dof = &mut self.dof[i];
            let (f_ctrl, e_d_i, switched) = dof.law(event, &init_in, &eq14_in, p);
            out.f_ctrl[i] = f_ctrl;
            out.adm[i] = dof.clock.phase == Phase::Admittance;
            out.switched[i] = switched;
            out.n[i] = dof.clock.n;
            out.delta[i] = dof.clock.delta;
            out.f_jump[i] = dof.f_jump;
            out.df_jump[i] = dof.df_jump;
            e_d[i] = e_d_i;
            e_ref[i] = dof.e_ref;
        }
        out.desired = Some(DesiredPose {
            x0: u.x0,
            e_d,
            r0: imp.r0,
        });
        out.x_ref = pose_plus_r0(&u.x0, &e_ref, &imp.r0);
        out.p = imp.e - e_ref;
    }

    /// What the initialisations of DoF `i` see at this tick (section 3.1).
    fn init_inputs(&self, i: usize, u: &Inputs, imp: &Impedance, dt: f64) -> InitInputs {
        let g = &self.gains;
        InitInputs {
            e: imp.e[i],
            ev: imp.ev[i],
            av: self.acc[i] - u.ddx0[i],
            dx0: u.dx0[i],
            ddx0: u.ddx0[i],
            f_imp: imp.f_imp[i],
            df_imp: self.df_imp[i],
            f_env: u.f_ext[i],
            md: g.md[i],
            dd: imp.dd[i],
            kd: g.kd[i],
            kp: g.kp[i],
            kv: g.kv[i],
            dt,
        }
    }

    /// Step 7: the virtual states advance to t + dt by the exact ZOH discretisation with
    /// F_env held: (e_d, e_d') by eq. 8 in the admittance phase, the differential state e_d by
    /// eq. 15 in the impedance phase, and e_ref = x_ref - x0 by eq. 1 (eq. 20) always.
    fn advance_virtual_states(&mut self, u: &Inputs, imp: &Impedance, dt: f64) {
        let g = &self.gains;
        for (i, dof) in self.dof.iter_mut().enumerate() {
            let (md, kd, kp, kv) = (g.md[i], g.kd[i], g.kp[i], g.kv[i]);
            dof.zoh.update(md, imp.dd[i], kd, dt);
            if dof.clock.phase == Phase::Admittance {
                (dof.e_d, dof.de_d) = dof.zoh.step(dof.e_d, dof.de_d, u.f_ext[i]);
            } else {
                // Eq. 15 as e_d' = forcing - (Kp / Kv) e_d.
                let forcing = (imp.f_imp[i] + kp * imp.e[i] + kv * imp.ev[i]) / kv;
                dof.e_d_diff = dof.zoh.first_order(dof.e_d_diff, forcing, kp / kv, dt);
            }
            (dof.e_ref, dof.de_ref) = dof.zoh.step(dof.e_ref, dof.de_ref, u.f_ext[i]);
        }
    }

    /// Step 8 (panda mode): tau = J^T F_CTRL + C q' + null-space posture torque (eq. 3), rate
    /// limited and saturated; + g(q) with `output.gravity`. Cartesian mode: tau stays 0.
    fn torque(
        &mut self,
        p: &Params,
        data: &Data,
        jt_pinv: Option<&Matrix6x7>,
        u: &Inputs,
        dt: f64,
        out: &mut Outputs,
    ) {
        if p.robot_mode == RobotMode::Panda {
            // Limits act on the command without gravity, as franka_ros limits the torque it
            // sends (libfranka's torque command excludes gravity): so a controller that adds
            // g(q) and a Franka-like plant that adds it give the same torque bit for bit.
            let (j, k, d) = (&data.jacobian, self.gains.ns_k, self.gains.ns_d);
            let tau_ns = torque::nullspace_torque(j, jt_pinv, &u.q, &u.dq, &p.q_ns, k, d);
            let mut tau = j.transpose() * out.f_ctrl + data.coriolis + tau_ns;
            let (rate_limited, saturated) = torque::limit(
                &mut tau,
                Some(&self.prev_tau),
                p.tau_rate_max,
                dt,
                &p.tau_max,
            );
            self.rate_count += rate_limited as u64;
            self.sat_count += saturated as u64;
            self.prev_tau = tau;
            if p.output_gravity {
                tau += data.gravity;
            }
            out.tau = tau;
        }
        out.tau_rate_limited = self.rate_count;
        out.tau_saturated = self.sat_count;
    }
}

impl Dof {
    /// Step 6 for one DoF. At the first period's start the virtual states start at (e, ev);
    /// back in impedance the eq. 14 candidate and the differential state restart from
    /// (e_d, e_d'). Impedance phase: F_CTRL,i = F_IMP,i, the eq. 14 candidate e_d' advances
    /// and the shown e_d is eq. 13 (or the differential state). Switch to admittance: (e_d, e_d')
    /// by `switch.init`, F_jump and dF_jump. Admittance phase: F_CTRL,i = F_ADM,i (eq. 9).
    /// `init_in` is what the initialisations see, `eq14_in` its eqs. 13-14 view (Ott's for
    /// `ott`). Returns (F_CTRL,i, e_d shown, switched at this tick).
    fn law(
        &mut self,
        event: Event,
        init_in: &InitInputs,
        eq14_in: &InitInputs,
        p: &Params,
    ) -> (f64, f64, bool) {
        match event {
            Event::Start => {
                self.e_d = init_in.e;
                self.de_d = init_in.ev;
                self.cand = eq14_in.ev;
                self.e_d_diff = init_in.e;
                self.e_ref = init_in.e;
                self.de_ref = init_in.ev;
            }
            Event::ToImpedance => {
                self.cand = self.de_d;
                self.e_d_diff = self.e_d;
            }
            _ => {}
        }
        let (kp, kv, e, ev) = (init_in.kp, init_in.kv, init_in.e, init_in.ev);
        match self.clock.phase {
            Phase::Impedance => {
                self.cand = eq14_in.eq14_candidate(self.cand);
                let e_d = if p.switch_init == SwitchInit::Differential {
                    self.e_d_diff
                } else {
                    eq14_in.eq13(self.cand)
                };
                (init_in.f_imp, e_d, false)
            }
            Phase::Admittance if event == Event::ToAdmittance => {
                self.cand = eq14_in.eq14_candidate(self.cand);
                let pair = init::initialise(
                    p.switch_init,
                    init_in,
                    self.cand,
                    self.e_d_diff,
                    p.iter_tol,
                    p.iter_step,
                    p.iter_max,
                );
                self.e_d = pair.e_d;
                self.de_d = pair.de_d;
                let f_adm = admittance::f_adm(kp, kv, e, ev, self.e_d, self.de_d);
                self.f_jump = f_adm - init_in.f_imp;
                self.df_jump = init_in.rate_mismatch(self.e_d, self.de_d);
                (f_adm, self.e_d, true)
            }
            Phase::Admittance => (
                admittance::f_adm(kp, kv, e, ev, self.e_d, self.de_d),
                self.e_d,
                false,
            ),
        }
    }
}

/// Whether every value is finite, without branches (the compiler vectorises it).
#[inline]
fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(true, |ok, x| ok & x.is_finite())
}

/// Step 9: F_CTRL, tau, the other outputs and the state are finite (else the tick is
/// rejected and nothing is committed).
fn check_results(out: &Outputs, next: &State) -> Result<(), TickError> {
    if !all_finite(out.f_ctrl.as_slice()) {
        return Err(TickError::NonFiniteResult("F_ctrl"));
    }
    if !all_finite(out.tau.as_slice()) {
        return Err(TickError::NonFiniteResult("tau"));
    }
    // Branch-free: one `&` per value, no early exit and no chain of floating-point adds
    // (a sum of x * 0 costs an add's latency per value).
    let mut finite = true;
    for v in [
        &out.x_ref,
        &out.p,
        &out.mx,
        &out.k_hat,
        &out.delta,
        &out.f_jump,
        &out.df_jump,
        &out.f_imp,
        &out.n,
        &next.acc,
        &next.df_imp,
    ] {
        finite &= all_finite(v.as_slice());
    }
    for d in &next.dof {
        finite &= all_finite(&[d.e_d, d.de_d, d.cand, d.e_d_diff, d.e_ref, d.de_ref]);
    }
    // x and x_d are converted when asked, from finite parts: the TCP transform of finite
    // joints or the finite x_in, and x0 + e_d, finite exactly when its position sums and
    // e_d are (x0 is a finite input; the rotation of a finite e_d is finite).
    if let Some(d) = &out.desired {
        finite &= all_finite((d.x0 + d.e_d).as_slice());
    }
    if !finite {
        return Err(TickError::NonFiniteResult("outputs or state"));
    }
    Ok(())
}
