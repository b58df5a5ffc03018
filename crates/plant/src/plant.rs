//! [`Plant`]: the cell's state, advanced one communication step at a time.

use contact::{Contact, ForceSensor, Surface};
use nalgebra::Vector1;
use panda::{Data, MassFactor, Panda, Vector3, Vector6, Vector7};
use serde::{Deserialize, Serialize};

use crate::{
    ArmState, PlantError, PlantMode, PlantParams, arm_acceleration, arm_terms, midpoint_step,
};

/// Inputs held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantInputs {
    /// `tau[1..7]` [N m]: joint torque command (panda mode).
    pub tau: Vector7,
    /// `F_ctrl[1..6]` [N, N m]: force on the point mass; only z acts (point_mass mode).
    pub f_ctrl: Vector6<f64>,
}

/// Outputs after a step (INTERFACE.md, PandaEnvironment), all but `Mx`, which
/// [`Plant::cartesian_inertia_diagonal`] computes when asked.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantOutputs {
    pub q: Vector7,
    pub dq: Vector7,
    /// TCP pose `[x, y, z, roll, pitch, yaw]`.
    pub x: Vector6<f64>,
    /// TCP twist `[v; w]`.
    pub dx: Vector6<f64>,
    /// Contact wrench as the sensor measures it.
    pub f_ext: Vector6<f64>,
    /// True environment stiffness per DoF.
    pub k_env: Vector6<f64>,
    pub contact: bool,
    pub penetration: f64,
}

/// Bound on |q'_j| beyond which the integration counts as diverged: fifty times the Panda's
/// velocity limit (about 110 to 130 rad/s). Even the unactuated arm collapsing under gravity
/// from the ready pose stays below 30 rad/s in its first second.
const DIVERGENCE_FACTOR: f64 = 50.0;

/// The whole mutable state of the plant; [`Plant`] adds what is derived from the parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlantState {
    time: f64,
    arm: ArmState,
    /// Point mass: height and vertical velocity.
    z: f64,
    vz: f64,
    sensor: ForceSensor,
    outputs: PlantOutputs,
    /// g(q) at the previous communication point (at q_init before the first step): what
    /// `add_gravity` adds during the current step.
    gravity_held: Vector7,
}

/// The simulated cell. Build it with [`Plant::new`], then call [`Plant::step`] once per
/// communication step; a step that fails leaves the plant as it was. It serializes as its
/// parameters and state; the robot model and the surface are rebuilt from the parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "Snapshot", into = "Snapshot")]
pub struct Plant {
    params: PlantParams,
    model: Panda,
    data: Data,
    surface: Surface,
    state: PlantState,
    /// The Cholesky factor of `data.mass`.
    mass_factor: MassFactor,
    /// `data` and `mass_factor` hold the arm's terms at the current state (set by the output
    /// evaluation, reused by the next step's first stage).
    terms_current: bool,
    /// [`Plant::cartesian_inertia_diagonal`] at the current state, once asked.
    mx: Option<Vector6<f64>>,
}

/// What a [`Plant`] serializes to.
#[derive(Serialize, Deserialize)]
struct Snapshot {
    params: PlantParams,
    state: PlantState,
}

impl From<Plant> for Snapshot {
    fn from(p: Plant) -> Self {
        Snapshot {
            params: p.params,
            state: p.state,
        }
    }
}

impl TryFrom<Snapshot> for Plant {
    type Error = PlantError;
    fn try_from(s: Snapshot) -> Result<Self, PlantError> {
        let mut plant = Plant::new(s.params, s.state.time)?;
        plant.set_state(s.state);
        Ok(plant)
    }
}

impl Plant {
    /// The cell at rest at `q_init` (or the point mass at z = 0) at time `start`, with the
    /// surface placed relative to that initial TCP position.
    pub fn new(params: PlantParams, start: f64) -> Result<Self, PlantError> {
        params.validate()?;
        let model = if params.hand {
            Panda::gaz2019()
        } else {
            Panda::gaz2019_without_hand()
        };
        let mut data = Data::new(&model);
        let arm = ArmState {
            q: Vector7::from(params.q_init),
            dq: Vector7::zeros(),
        };
        let (origin, gravity) = match params.robot_mode {
            PlantMode::Panda => {
                panda::compute_dynamics_terms(&model, &mut data, &arm.q, &arm.dq)?;
                (data.tcp_position, data.gravity)
            }
            PlantMode::PointMass => (Vector3::zeros(), Vector7::zeros()),
        };
        let surface = Surface::new(
            origin,
            params.env_offset,
            params.env_d,
            params.env_mu,
            params.env_axis,
            params.profile()?,
        )?;
        let sensor = ForceSensor::new(
            params.sensor_noise,
            params.sensor_seed as u64,
            params.sensor_cutoff,
        )?;
        let state = PlantState {
            time: start,
            arm,
            z: 0.0,
            vz: 0.0,
            sensor,
            outputs: PlantOutputs::default(),
            gravity_held: gravity,
        };
        let mut plant = Plant {
            mass_factor: MassFactor::identity(),
            terms_current: false,
            mx: None,
            params,
            model,
            data,
            surface,
            state,
        };
        plant.state.outputs = plant.measure(0.0)?;
        Ok(plant)
    }

    pub fn params(&self) -> &PlantParams {
        &self.params
    }

    pub fn outputs(&self) -> &PlantOutputs {
        &self.state.outputs
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// The complete mutable state (for FMU state save and restore).
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// Restores a state taken with [`Plant::state`] from a plant with the same parameters.
    pub fn set_state(&mut self, state: PlantState) {
        self.state = state;
        self.terms_current = false;
        self.mx = None;
    }

    /// `Mx`: the diagonal of the Cartesian inertia at the TCP in the current state, the
    /// dynamically consistent (J M^-1 J^T)^-1 (Khatib), the inertia the surface really feels
    /// (the mass on every DoF in point_mass mode). Computed when first asked after a step (it
    /// costs about an eighth of a step, and a joint-torque loop does not read it), from the
    /// terms the step's output evaluation left; an error where it is undefined (a singular
    /// Jacobian) or not finite.
    pub fn cartesian_inertia_diagonal(&mut self) -> Result<Vector6<f64>, PlantError> {
        if let Some(mx) = self.mx {
            return Ok(mx);
        }
        let mx = match self.params.robot_mode {
            PlantMode::Panda => {
                if !self.terms_current {
                    let arm = &self.state.arm;
                    arm_terms(
                        &self.model,
                        &mut self.data,
                        &mut self.mass_factor,
                        &arm.q,
                        &arm.dq,
                    )?;
                    self.terms_current = true;
                }
                let l = self.mass_factor.l();
                panda::dynamically_consistent_diagonal(&self.data.jacobian, l)?
            }
            PlantMode::PointMass => Vector6::repeat(self.params.mass),
        };
        check_output(self.state.time, "Mx", mx.as_slice())?;
        self.mx = Some(mx);
        Ok(mx)
    }

    /// Advances from the current time by `h` with `inputs` held, in `solver.substeps` equal
    /// sub-steps, then samples the sensor at the current time + h (the plant as its own
    /// clock: a sum of steps; an FMU steps on its instance's clock with [`Plant::step_over`]).
    pub fn step(&mut self, h: f64, inputs: &PlantInputs) -> Result<&PlantOutputs, PlantError> {
        let t = self.state.time;
        self.step_over(t, h, t + h, inputs)
    }

    /// Advances over the communication step from `t` to `end` of size `h` (an FMU
    /// instance's clock: t = t0 + k h, end = t0 + (k + 1) h, so a time-driven stiffness
    /// profile sees the same times whatever the master's arithmetic): `solver.substeps`
    /// equal sub-steps `t + i h / n` with `inputs` held, then the outputs (the profile and
    /// the contact) at `end`. A failed step leaves the plant as it was.
    pub fn step_over(
        &mut self,
        t: f64,
        h: f64,
        end: f64,
        inputs: &PlantInputs,
    ) -> Result<&PlantOutputs, PlantError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(PlantError::BadStep(h));
        }
        check_finite("tau", inputs.tau.as_slice())?;
        check_finite("F_ctrl", inputs.f_ctrl.as_slice())?;
        let before = self.state.clone();
        self.state.time = t;
        self.mx = None;
        let result = self.advance(h, end, inputs);
        if result.is_err() {
            self.state = before;
            self.terms_current = false;
        }
        result.map(|()| &self.state.outputs)
    }

    fn advance(&mut self, h: f64, end: f64, inputs: &PlantInputs) -> Result<(), PlantError> {
        let n = self.params.substeps;
        let dt = h / f64::from(n);
        let t0 = self.state.time;
        let Plant {
            params,
            model,
            data,
            surface,
            state,
            mass_factor,
            terms_current,
            mx: _,
        } = self;
        let mut gravity_now = state.gravity_held;
        match params.robot_mode {
            PlantMode::Panda => {
                // The first stage's terms: those of the last output evaluation when current.
                if !*terms_current {
                    arm_terms(model, data, mass_factor, &state.arm.q, &state.arm.dq)?;
                }
                *terms_current = false;
                gravity_now = data.gravity;
                // A Franka-like interface adds g(q) of the previous communication point,
                // held over the step: the state the controller's command (one step of
                // transport delay) was computed from. So gravity added here or by the
                // controller is the same closed loop.
                let mut tau = inputs.tau;
                if params.add_gravity {
                    tau += state.gravity_held;
                }
                let mut reuse = true;
                for k in 0..n {
                    let t = t0 + f64::from(k) * dt;
                    let arm = &mut state.arm;
                    midpoint_step(&mut arm.q, &mut arm.dq, t, dt, |t, q, dq| {
                        if !std::mem::take(&mut reuse) {
                            arm_terms(model, data, mass_factor, q, dq)?;
                        }
                        let f_env = tcp_contact(surface, t, data).wrench;
                        Ok::<_, PlantError>(arm_acceleration(
                            model,
                            data,
                            mass_factor,
                            dq,
                            &tau,
                            &f_env,
                            params.friction,
                        ))
                    })?;
                    check_bounds(params, model, state, t + dt)?;
                }
            }
            PlantMode::PointMass => {
                let m = params.mass;
                for k in 0..n {
                    let t = t0 + f64::from(k) * dt;
                    let (mut z, mut vz) = (Vector1::new(state.z), Vector1::new(state.vz));
                    midpoint_step(&mut z, &mut vz, t, dt, |t, z, vz| {
                        let c = surface.contact(
                            t,
                            &Vector3::new(0.0, 0.0, z[0]),
                            &Vector3::new(0.0, 0.0, vz[0]),
                        );
                        Ok::<_, PlantError>(Vector1::new((inputs.f_ctrl[2] + c.wrench[2]) / m))
                    })?;
                    (state.z, state.vz) = (z[0], vz[0]);
                    check_bounds(params, model, state, t + dt)?;
                }
            }
        }
        self.state.time = end;
        self.state.gravity_held = gravity_now;
        self.state.outputs = self.measure(h)?;
        Ok(())
    }

    /// Outputs at the current state; the sensor sees the contact after `dt` since its last
    /// sample.
    fn measure(&mut self, dt: f64) -> Result<PlantOutputs, PlantError> {
        let t = self.state.time;
        let (q, dq, x, dx, contact) = match self.params.robot_mode {
            PlantMode::Panda => {
                let arm = self.state.arm;
                let (data, factor) = (&mut self.data, &mut self.mass_factor);
                arm_terms(&self.model, data, factor, &arm.q, &arm.dq)?;
                self.terms_current = true;
                let contact = tcp_contact(&self.surface, t, &self.data);
                let d = &self.data;
                let x = panda::pose_from_rotation_translation(&d.tcp_rotation, &d.tcp_position);
                (arm.q, arm.dq, x, d.twist, contact)
            }
            PlantMode::PointMass => {
                let (z, vz) = (self.state.z, self.state.vz);
                let contact = self.surface.contact(
                    t,
                    &Vector3::new(0.0, 0.0, z),
                    &Vector3::new(0.0, 0.0, vz),
                );
                let x = Vector6::new(0.0, 0.0, z, 0.0, 0.0, 0.0);
                let dx = Vector6::new(0.0, 0.0, vz, 0.0, 0.0, 0.0);
                (
                    Vector7::from(self.params.q_init),
                    Vector7::zeros(),
                    x,
                    dx,
                    contact,
                )
            }
        };
        let outputs = PlantOutputs {
            q,
            dq,
            x,
            dx,
            f_ext: self.state.sensor.sample(&contact.wrench, dt),
            k_env: if self.params.env_k_always {
                contact.k_env_profile()
            } else {
                contact.k_env()
            },
            contact: contact.in_contact,
            penetration: contact.penetration,
        };
        check_outputs(t, &outputs)?;
        Ok(outputs)
    }
}

/// No output is ever non-finite: the first that is fails the step, named as the FMU calls it.
fn check_outputs(t: f64, o: &PlantOutputs) -> Result<(), PlantError> {
    let vectors: [(&str, &[f64]); 6] = [
        ("q", o.q.as_slice()),
        ("dq", o.dq.as_slice()),
        ("x", o.x.as_slice()),
        ("dx", o.dx.as_slice()),
        ("F_ext", o.f_ext.as_slice()),
        ("K_env", o.k_env.as_slice()),
    ];
    for (name, values) in vectors {
        check_output(t, name, values)?;
    }
    if !o.penetration.is_finite() {
        return Err(PlantError::NonFiniteOutput {
            t,
            name: "penetration".into(),
            value: o.penetration,
        });
    }
    Ok(())
}

/// The first non-finite element of the output vector `name`, named as the FMU calls it.
fn check_output(t: f64, name: &str, values: &[f64]) -> Result<(), PlantError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(PlantError::NonFiniteOutput {
            t,
            name: format!("{name}[{}]", i + 1),
            value: values[i],
        }),
        None => Ok(()),
    }
}

/// Stops a diverging integration: |q'_j| beyond [`DIVERGENCE_FACTOR`] times the velocity
/// limit, or any non-finite state.
fn check_bounds(
    params: &PlantParams,
    model: &Panda,
    state: &PlantState,
    t: f64,
) -> Result<(), PlantError> {
    let diverged = |name: String, value: f64| Err(PlantError::Diverged { t, name, value });
    match params.robot_mode {
        PlantMode::Panda => {
            let arm = &state.arm;
            // The joint furthest beyond its bound: a huge torque on one joint drags the
            // others along through M^-1 within one step, and the message should name it.
            let excess = |j: usize| {
                let ratio = arm.dq[j].abs() / (DIVERGENCE_FACTOR * model.limits.dq_max[j]);
                if arm.dq[j].is_nan() {
                    f64::INFINITY
                } else {
                    ratio
                }
            };
            if let Some(j) = (0..7)
                .filter(|&j| excess(j) > 1.0)
                .max_by(|&a, &b| excess(a).total_cmp(&excess(b)))
            {
                return diverged(format!("dq[{}]", j + 1), arm.dq[j]);
            }
            if let Some(j) = (0..7).find(|&j| !arm.q[j].is_finite()) {
                return diverged(format!("q[{}]", j + 1), arm.q[j]);
            }
        }
        PlantMode::PointMass => {
            let s = state;
            if s.z.is_nan() || s.vz.is_nan() || s.vz.abs() > 1e3 || s.z.abs() > 1e3 {
                return diverged("x[3]".into(), s.z);
            }
        }
    }
    Ok(())
}

/// The contact at the TCP whose kinematics `data` holds.
fn tcp_contact(surface: &Surface, t: f64, data: &Data) -> Contact {
    let p = data.tcp_position;
    let v = data.twist.fixed_rows::<3>(0).into_owned();
    surface.contact(t, &p, &v)
}

fn check_finite(name: &str, values: &[f64]) -> Result<(), PlantError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(PlantError::NonFiniteInput {
            name: format!("{name}[{}]", i + 1),
            value: values[i],
        }),
        None => Ok(()),
    }
}
