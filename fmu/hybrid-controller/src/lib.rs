//! `HybridController.fmu`: the thin FMI adapter over [`hybrid`]. The variable table below is
//! the FMU's whole interface (INTERFACE.md, HybridController); the behaviour is the library's.
//!
//! Sampled-data semantics: `fmi2DoStep(t, h)` reads the inputs set before it, runs one tick
//! of length h, and the outputs after the step are that tick's command. No direct
//! feedthrough.

use fmi2_slave::{Experiment, Model, ModelError, State, Step, StepError, Table, units};
use hybrid::{Controller, Inputs, Outputs, Params, Vector6};
use serde::{Deserialize, Serialize};

fmi2_slave::fmi_enum_codec! {
    /// `switch.init`.
    pub SwitchInitItems for hybrid::SwitchInit = "SwitchInit": "initialisation of the admittance state at the impedance-to-admittance switch (paper section 3.1)" {
        Ott = "ott": "Ott et al.: eqs. 13-14 with dx0 = ddx0 = 0; the force jumps by Kv dx0",
        Algebraic = "algebraic": "eqs. 13-14 (eq. 14 corrected), e_d'' by backward difference",
        Differential = "differential": "eqs. 15-16: e_d integrated from eq. 15 during the impedance phase",
        Iterative = "iterative": "Algorithm 1: e_d adjusted until |F_ADM' - F_IMP'| < iter.tol",
        Exact = "exact": "closed-form solution of F_ADM = F_IMP and F_ADM' = F_IMP' (beyond the paper)",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `delta.mode`.
    pub DeltaModeItems for hybrid::DeltaMode = "DeltaMode": "switching-period law" {
        Fixed = "fixed": "delta = delta0",
        Inertia = "inertia": "eq. 17: delta = delta0 (Mx / m0)^a, clamped to [delta.min, delta.max], at every switch",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `n.mode`.
    pub NModeItems for hybrid::NMode = "NMode": "duty-cycle law (n = impedance share of a period)" {
        Fixed = "fixed": "n = n.fixed",
        Ott = "ott": "our reading of Ott's law: linear in K between K_soft and K_stiff, once per period",
        Proposed = "proposed": "eq. 22, continuous form: (K - K_min)/(K_max - K_min) clamped, at every switch",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `n.stiffness`.
    pub NStiffnessItems for hybrid::NStiffness = "NStiffness": "stiffness used by the n law" {
        Input = "input": "the K_env input",
        Estimated = "estimated": "on-line recursive least-squares estimate with contact detection",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `robot.mode`.
    pub RobotModeItems for hybrid::RobotMode = "RobotMode": "robot the controller drives" {
        Panda = "panda": "joint-space Panda: inputs q, dq; output tau (and F_ctrl)",
        Cartesian = "cartesian": "Cartesian point: inputs x_in, dx_in, Mx_in; output F_ctrl",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `cartesian.inertia`.
    pub CartesianInertiaItems for hybrid::CartesianInertia = "CartesianInertia": "Cartesian inertia of the robot" {
        Pseudoinverse = "pseudoinverse": "paper eq. 5: (J^T)^+ M J^+",
        DynamicallyConsistent = "dynamically_consistent": "(J M^-1 J^T)^-1",
    }
}

/// The FMU's model: parameters, inputs and outputs as the variable table exposes them, and
/// the controller built from the parameters at `fmi2ExitInitializationMode`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HybridController {
    params: Params,
    /// `iter.max` as an FMI Integer (the library's is unsigned).
    iter_max: i32,
    inputs: Inputs,
    outputs: Outputs,
    /// `tau.rate_limited`, `tau.saturated` as FMI Integers (saturating).
    rate_limited: i32,
    saturated: i32,
    controller: Option<Controller>,
    /// Where the lens of an output computed on demand (`x`, `x_d`) puts its value when read;
    /// the layer copies it out before the next lens call.
    #[serde(skip)]
    on_demand: [f64; 6],
}

use units::six_dof::*;
use units::*;

impl Model for HybridController {
    const MODEL_NAME: &'static str = "HybridController";
    const MODEL_IDENTIFIER: &'static str = "HybridController";
    const DESCRIPTION: &'static str = "Hybrid impedance/admittance switching controller with force continuity, inertia-adaptive period and stiffness-adaptive duty cycle (Formenti, Bucca, Shahid, Piga, Roveda 2022, after Ott et al. 2015)";
    const AUTHOR: &'static str = "hybrid-fmi contributors";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const DEFAULT_EXPERIMENT: fmi2_slave::DefaultExperiment = fmi2_slave::DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(5.0),
        tolerance: None,
        step_size: Some(0.001),
    };

    fn variables() -> Table<Self> {
        let mut t = Table::new();
        inputs(&mut t);
        outputs(&mut t);
        parameters(&mut t);
        t
    }

    fn new() -> Self {
        let params = Params::default();
        HybridController {
            iter_max: i32::try_from(params.iter_max).unwrap_or(i32::MAX),
            params,
            inputs: Inputs::default(),
            outputs: Outputs::default(),
            rate_limited: 0,
            saturated: 0,
            controller: None,
            on_demand: [0.0; 6],
        }
    }

    /// A restored FMU state has the controller exactly after initialization.
    fn validate_state(&self, state: State) -> Result<(), String> {
        fmi2_slave::built_exactly_after_initialization(
            "the controller",
            self.controller.is_some(),
            state,
        )
    }

    /// Builds the controller; the outputs at the start time are its hold command for the
    /// inputs known now (their start values, or what the master set in initialization mode):
    /// tau = g(q) with output.gravity, so the arm does not sag during the first step.
    fn exit_initialization(&mut self, _experiment: &Experiment) -> Result<(), ModelError> {
        let mut controller =
            Controller::new(self.params()).map_err(|e| ModelError::new(e.to_string()))?;
        let initial = controller
            .initial_outputs(&self.inputs)
            .map_err(|e| ModelError::new(e.to_string()))?;
        self.outputs = *initial;
        self.controller = Some(controller);
        Ok(())
    }

    fn parameters_changed(&mut self) -> Result<(), ModelError> {
        let params = self.params();
        match self.controller.as_mut() {
            Some(c) => c
                .set_params(params)
                .map_err(|e| ModelError::new(e.to_string())),
            None => Ok(()),
        }
    }

    /// One tick of the sampled controller over `step.h` (it keeps no time of its own).
    fn do_step(&mut self, step: &Step) -> Result<(), StepError> {
        let c = self
            .controller
            .as_mut()
            .ok_or_else(|| StepError::Error("the controller is not initialized".into()))?;
        let out = c
            .tick(&self.inputs, step.h)
            .map_err(|e| StepError::Error(e.to_string()))?;
        self.outputs = *out;
        self.rate_limited = i32::try_from(out.tau_rate_limited).unwrap_or(i32::MAX);
        self.saturated = i32::try_from(out.tau_saturated).unwrap_or(i32::MAX);
        Ok(())
    }
}

impl HybridController {
    /// The parameters the table holds, as the library takes them.
    fn params(&self) -> Params {
        Params {
            iter_max: u32::try_from(self.iter_max).unwrap_or(0),
            ..self.params.clone()
        }
    }

    /// An output computed on demand from the last tick's outputs, as its lens returns it.
    fn on_demand(&mut self, value: fn(&Outputs) -> Vector6<f64>) -> &mut [f64] {
        self.on_demand = value(&self.outputs).into();
        &mut self.on_demand
    }

    /// The controller (after initialization), for the orchestrator's native mode and tests.
    pub fn controller(&self) -> Option<&Controller> {
        self.controller.as_ref()
    }
}

fn inputs(t: &mut Table<HybridController>) {
    type C = HybridController;
    t.reals_slice(1, "q", 7, |m: &mut C| m.inputs.q.as_mut_slice())
        .input()
        .unit(&RAD)
        .desc("joint positions (robot.mode = panda)");
    t.reals_slice(11, "dq", 7, |m: &mut C| m.inputs.dq.as_mut_slice())
        .input()
        .unit(&RAD_PER_S)
        .desc("joint velocities (robot.mode = panda)");
    t.reals_slice(21, "F_ext", 6, |m: &mut C| m.inputs.f_ext.as_mut_slice())
        .input()
        .units(&WRENCH)
        .desc("measured wrench the environment exerts on the robot at the TCP, base frame");
    t.reals_slice(31, "x0", 6, |m: &mut C| m.inputs.x0.as_mut_slice())
        .input()
        .units(&POSE)
        .desc("setpoint pose [x, y, z, roll, pitch, yaw], R = Rz(yaw) Ry(pitch) Rx(roll)");
    t.reals_slice(41, "dx0", 6, |m: &mut C| m.inputs.dx0.as_mut_slice())
        .input()
        .units(&TWIST)
        .desc("setpoint twist [v; w]");
    t.reals_slice(51, "ddx0", 6, |m: &mut C| m.inputs.ddx0.as_mut_slice())
        .input()
        .units(&ACCEL)
        .desc("setpoint acceleration");
    t.reals_slice(61, "K_env", 6, |m: &mut C| m.inputs.k_env.as_mut_slice())
        .input()
        .units(&STIFFNESS)
        .desc("environment stiffness per DoF, used when n.stiffness = input");
    t.reals_slice(71, "x_in", 6, |m: &mut C| m.inputs.x_in.as_mut_slice())
        .input()
        .units(&POSE)
        .desc("measured pose (robot.mode = cartesian)");
    t.reals_slice(81, "dx_in", 6, |m: &mut C| m.inputs.dx_in.as_mut_slice())
        .input()
        .units(&TWIST)
        .desc("measured twist (robot.mode = cartesian)");
    t.reals_slice(91, "Mx_in", 6, |m: &mut C| m.inputs.mx_in.as_mut_slice())
        .input()
        .units(&INERTIA)
        .desc("diagonal of the Cartesian inertia, > 0 (robot.mode = cartesian)");
}

fn outputs(t: &mut Table<HybridController>) {
    type C = HybridController;
    t.reals_slice(101, "tau", 7, |m: &mut C| m.outputs.tau.as_mut_slice())
        .output()
        .unit(&N_M)
        .desc("joint torque command, eq. 3 (robot.mode = panda; 0 in cartesian mode)");
    t.reals_slice(111, "F_ctrl", 6, |m: &mut C| {
        m.outputs.f_ctrl.as_mut_slice()
    })
    .output()
    .units(&WRENCH)
    .desc("Cartesian control wrench F_CTRL (F_IMP or F_ADM per DoF)");
    t.booleans(121, "adm", 6, |m: &mut C, i| &mut m.outputs.adm[i])
        .output()
        .desc("DoF i is in its admittance phase");
    t.reals_slice(131, "n", 6, |m: &mut C| m.outputs.n.as_mut_slice())
        .output()
        .unit(&ONE)
        .desc("duty cycle in force (impedance share of the switching period)");
    t.reals_slice(141, "delta", 6, |m: &mut C| m.outputs.delta.as_mut_slice())
        .output()
        .unit(&S)
        .desc("switching period in force");
    t.reals_slice(151, "x", 6, |m: &mut C| m.on_demand(Outputs::x))
        .output()
        .on_demand()
        .units(&POSE)
        .desc("measured pose the controller used");
    t.reals_slice(161, "x_d", 6, |m: &mut C| m.on_demand(Outputs::x_d))
        .output()
        .on_demand()
        .units(&POSE)
        .desc("admittance reference x0 + e_d");
    t.reals_slice(171, "x_ref", 6, |m: &mut C| m.outputs.x_ref.as_mut_slice())
        .output()
        .units(&POSE)
        .desc("ideal impedance reference: eq. 1 driven by F_ext (eq. 20)");
    t.reals_slice(181, "p", 6, |m: &mut C| m.outputs.p.as_mut_slice())
        .output()
        .units(&POSE)
        .desc("p = x - x_ref, the performance index of eq. 20");
    t.reals_slice(191, "Mx", 6, |m: &mut C| m.outputs.mx.as_mut_slice())
        .output()
        .units(&INERTIA)
        .desc("diagonal of the Cartesian inertia in use");
    t.reals_slice(201, "K_hat", 6, |m: &mut C| m.outputs.k_hat.as_mut_slice())
        .output()
        .units(&STIFFNESS)
        .desc("stiffness the n law used (input or estimate)");
    t.reals_slice(211, "F_imp", 6, |m: &mut C| m.outputs.f_imp.as_mut_slice())
        .output()
        .units(&WRENCH)
        .desc("impedance wrench of eq. 4 at this tick, whatever the phase");
    t.booleans(221, "switched", 6, |m: &mut C, i| {
        &mut m.outputs.switched[i]
    })
    .output()
    .desc("an impedance-to-admittance switch happened at this tick");
    t.reals_slice(231, "F_jump", 6, |m: &mut C| {
        m.outputs.f_jump.as_mut_slice()
    })
    .output()
    .units(&WRENCH)
    .desc("F_ADM - F_IMP at the last impedance-to-admittance switch");
    t.reals_slice(241, "dF_jump", 6, |m: &mut C| {
        m.outputs.df_jump.as_mut_slice()
    })
    .output()
    .units(&WRENCH_RATE)
    .desc("F_ADM' - F_IMP' at the last impedance-to-admittance switch");
    t.booleans(251, "contact", 6, |m: &mut C, i| &mut m.outputs.contact[i])
        .output()
        .desc("contact detected by the stiffness estimator");
    t.integer(261, "tau.rate_limited", |m: &mut C, _| &mut m.rate_limited)
        .output()
        .desc("joint-ticks limited by tau.rate_max so far");
    t.integer(262, "tau.saturated", |m: &mut C, _| &mut m.saturated)
        .output()
        .desc("joint-ticks saturated at tau.max so far");
}

fn parameters(t: &mut Table<HybridController>) {
    type C = HybridController;
    // Target impedance and inner position loop (paper section 4.2).
    t.reals(301, "Md", 6, |m: &mut C, i| &mut m.params.md[i])
        .tunable()
        .units(&INERTIA)
        .min(1e-9)
        .desc("target inertia, eq. 1");
    t.reals(311, "Kd", 6, |m: &mut C, i| &mut m.params.kd[i])
        .tunable()
        .units(&STIFFNESS)
        .min(1e-9)
        .desc("target stiffness, eq. 1");
    t.reals(321, "hd", 6, |m: &mut C, i| &mut m.params.hd[i])
        .tunable()
        .unit(&ONE)
        .min(1e-9)
        .desc("target damping ratio: Dd = 2 hd sqrt(Kd Md), eq. 23");
    t.reals(331, "Kp", 6, |m: &mut C, i| &mut m.params.kp[i])
        .tunable()
        .units(&STIFFNESS)
        .min(1e-9)
        .desc("admittance inner-loop stiffness, eq. 9");
    t.reals(341, "Kv", 6, |m: &mut C, i| &mut m.params.kv[i])
        .tunable()
        .units(&DAMPING)
        .min(1e-9)
        .desc("admittance inner-loop damping, eq. 9 (default eq. 24 as printed: 2 Hd sqrt(Kd Md), Hd = 1)");
    // Switching.
    t.enumeration_via::<SwitchInitItems, _>(351, "switch.init", |m: &mut C, _| {
        &mut m.params.switch_init
    })
    .tunable()
    .desc("initialisation at the impedance-to-admittance switch");
    t.real(352, "iter.tol", |m: &mut C, _| &mut m.params.iter_tol)
        .tunable()
        .unit(&N_PER_S)
        .min(1e-300)
        .desc("Algorithm 1 stops when |F_ADM' - F_IMP'| < iter.tol");
    t.real(353, "iter.step", |m: &mut C, _| &mut m.params.iter_step)
        .tunable()
        .unit(&M)
        .min(1e-300)
        .desc("initial step on e_d of Algorithm 1");
    t.integer(354, "iter.max", |m: &mut C, _| &mut m.iter_max)
        .tunable()
        .min(1.0)
        .desc("iterations of Algorithm 1 at most");
    t.enumeration_via::<DeltaModeItems, _>(361, "delta.mode", |m: &mut C, _| {
        &mut m.params.delta_mode
    })
    .tunable()
    .desc("switching-period law");
    t.reals(371, "delta0", 6, |m: &mut C, i| &mut m.params.delta0[i])
        .tunable()
        .unit(&S)
        .min(1e-9)
        .desc("switching period (fixed) or eq. 17 reference period");
    t.reals(381, "m0", 6, |m: &mut C, i| &mut m.params.m0[i])
        .tunable()
        .units(&INERTIA)
        .min(1e-9)
        .desc("eq. 17 reference inertia");
    t.reals(391, "a", 6, |m: &mut C, i| &mut m.params.a[i])
        .tunable()
        .unit(&ONE)
        .desc("eq. 17 exponent (paper: 0.68)");
    t.real(401, "delta.min", |m: &mut C, _| &mut m.params.delta_min)
        .tunable()
        .unit(&S)
        .min(1e-9)
        .desc("lower clamp of eq. 17");
    t.real(402, "delta.max", |m: &mut C, _| &mut m.params.delta_max)
        .tunable()
        .unit(&S)
        .min(1e-9)
        .desc("upper clamp of eq. 17");
    t.enumeration_via::<NModeItems, _>(411, "n.mode", |m: &mut C, _| &mut m.params.n_mode)
        .tunable()
        .desc("duty-cycle law");
    t.reals(421, "n.fixed", 6, |m: &mut C, i| &mut m.params.n_fixed[i])
        .tunable()
        .unit(&ONE)
        .range(0.0, 1.0)
        .desc("impedance share when n.mode = fixed (1: pure impedance, 0: pure admittance)");
    t.reals(431, "K_min", 6, |m: &mut C, i| &mut m.params.k_min[i])
        .tunable()
        .units(&STIFFNESS)
        .desc("eq. 22: n = 0 at and below");
    t.reals(441, "K_max", 6, |m: &mut C, i| &mut m.params.k_max[i])
        .tunable()
        .units(&STIFFNESS)
        .desc("eq. 22: n = 1 at and above");
    t.reals(451, "K_soft", 6, |m: &mut C, i| &mut m.params.k_soft[i])
        .tunable()
        .units(&STIFFNESS)
        .desc("ott law: n = 0 at and below");
    t.reals(461, "K_stiff", 6, |m: &mut C, i| &mut m.params.k_stiff[i])
        .tunable()
        .units(&STIFFNESS)
        .desc("ott law: n = 1 at and above");
    t.booleans(475, "switch.dofs", 6, |m: &mut C, i| &mut m.params.switch_dofs[i])
        .tunable()
        .desc("DoFs that switch; the others stay in impedance (default: the translations; the rotations with the paper's gains are unstable in admittance)");
    t.enumeration_via::<NStiffnessItems, _>(471, "n.stiffness", |m: &mut C, _| {
        &mut m.params.n_stiffness
    })
    .tunable()
    .desc("stiffness used by the n law");
    // Robot and torque interface.
    t.enumeration_via::<RobotModeItems, _>(481, "robot.mode", |m: &mut C, _| {
        &mut m.params.robot_mode
    })
    .parameter()
    .desc("joint-space Panda or Cartesian point");
    t.boolean(482, "output.gravity", |m: &mut C, _| {
        &mut m.params.output_gravity
    })
    .tunable()
    .desc("tau includes g(q) (eq. 3); false for a Franka-like plant that adds it");
    t.reals(491, "tau.max", 7, |m: &mut C, i| &mut m.params.tau_max[i])
        .tunable()
        .unit(&N_M)
        .min(1e-9)
        .desc("torque saturation (Panda: 87, 87, 87, 87, 12, 12, 12)");
    t.real(498, "tau.rate_max", |m: &mut C, _| {
        &mut m.params.tau_rate_max
    })
    .tunable()
    .unit(&N_M_PER_S)
    .min(1e-9)
    .desc("torque-rate limit against the previous command (Panda: 1000)");
    t.reals(501, "q_ns", 7, |m: &mut C, i| &mut m.params.q_ns[i])
        .tunable()
        .unit(&RAD)
        .desc("null-space posture (default: the Franka ready pose)");
    t.real(511, "nullspace.K", |m: &mut C, _| &mut m.params.nullspace_k)
        .tunable()
        .unit(&N_M_PER_RAD)
        .min(0.0)
        .desc("null-space posture stiffness");
    t.real(512, "nullspace.D", |m: &mut C, _| &mut m.params.nullspace_d)
        .tunable()
        .unit(&N_M_S_PER_RAD)
        .min(0.0)
        .desc("null-space posture damping");
    t.enumeration_via::<CartesianInertiaItems, _>(521, "cartesian.inertia", |m: &mut C, _| {
        &mut m.params.cartesian_inertia
    })
    .parameter()
    .desc("Cartesian inertia Mx: eq. 5 or dynamically consistent");
    t.boolean(522, "jdot.compensation", |m: &mut C, _| {
        &mut m.params.jdot_compensation
    })
    .tunable()
    .desc("subtract Mx J' q' in eq. 4 for the exact target dynamics (panda mode)");
    t.real(523, "deriv.cutoff", |m: &mut C, _| {
        &mut m.params.deriv_cutoff
    })
    .tunable()
    .unit(&HZ)
    .min(0.0)
    .desc("first-order low-pass on the backward differences x'' and F_IMP' (0 = off)");
    t.real(524, "gain.filter_tau", |m: &mut C, _| {
        &mut m.params.gain_filter_tau
    })
    .tunable()
    .unit(&S)
    .min(0.0)
    .desc("time constant with which tuned gains take effect, for bump-free tuning (0 = at once)");
    // Stiffness estimator (n.stiffness = estimated).
    t.real(531, "est.lambda", |m: &mut C, _| &mut m.params.est_lambda)
        .tunable()
        .unit(&ONE)
        .range(1e-9, 1.0)
        .desc("RLS forgetting factor");
    t.reals(541, "est.f_on", 6, |m: &mut C, i| &mut m.params.est_f_on[i])
        .tunable()
        .units(&WRENCH)
        .min(1e-9)
        .desc("|F_ext| above which a DoF is in contact");
    t.reals(551, "est.f_off", 6, |m: &mut C, i| {
        &mut m.params.est_f_off[i]
    })
    .tunable()
    .units(&WRENCH)
    .min(0.0)
    .desc("|F_ext| below which a DoF leaves contact (<= est.f_on)");
    t.reals(561, "est.k_init", 6, |m: &mut C, i| {
        &mut m.params.est_k_init[i]
    })
    .tunable()
    .units(&STIFFNESS)
    .desc("estimate before the first contact");
    t.real(571, "est.k_lo", |m: &mut C, _| &mut m.params.est_k_lo)
        .tunable()
        .unit(&N_PER_M)
        .desc("lower bound of the estimate");
    t.real(572, "est.k_hi", |m: &mut C, _| &mut m.params.est_k_hi)
        .tunable()
        .unit(&N_PER_M)
        .desc("upper bound of the estimate");
    t.reals(581, "est.p0", 3, |m: &mut C, i| &mut m.params.est_p0[i])
        .tunable()
        .min(1e-300)
        .desc("initial and largest RLS covariance diagonal for (K, K (x_s - x_c), D)");
    // Switching phase (eq. 11's t0).
    t.reals(591, "switch.phase", 6, |m: &mut C, i| {
        &mut m.params.switch_phase[i]
    })
    .parameter()
    .unit(&ONE)
    .range(0.0, 1.0)
    .desc("switching phase of eq. 11 (t0): fraction of the first period elapsed at the first tick, in [0, 1); 0 starts with a full impedance phase");
}

#[cfg(feature = "export")]
fmi2_slave::export_fmu!(HybridController);
