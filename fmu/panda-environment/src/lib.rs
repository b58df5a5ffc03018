//! `PandaEnvironment.fmu`: the thin FMI adapter over [`plant`]. The variable table below is
//! the FMU's whole interface (INTERFACE.md, PandaEnvironment); the behaviour is the plant's.

use fmi2_slave::{Experiment, Model, ModelError, State, Step, StepError, Table, units};
use plant::{Plant, PlantError, PlantInputs, PlantMode, PlantOutputs, PlantParams};
use serde::{Deserialize, Serialize};

fmi2_slave::fmi_enum_codec! {
    /// `robot.mode`.
    pub PlantModeItems for plant::PlantMode = "PlantMode": "what moves against the surface" {
        Panda = "panda": "the 7-DoF Panda driven by joint torques tau",
        PointMass = "point_mass": "a gravity-compensated point mass along z driven by F_ctrl[3]",
    }
}

fmi2_slave::fmi_enum_codec! {
    /// `env.axis`.
    pub ProfileAxisItems for contact::ProfileAxis = "ProfileAxis": "abscissa of the stiffness profile" {
        Time = "time": "s = t, the simulation time [s]",
        X = "x": "s = x - x0, the TCP's x position relative to its initial one [m]",
    }
}

/// The FMU's model: parameters, inputs and outputs as the variable table exposes them, and
/// the plant built from the parameters at `fmi2ExitInitializationMode`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PandaEnvironment {
    params: PlantParams,
    inputs: PlantInputs,
    outputs: PlantOutputs,
    plant: Option<Plant>,
    /// Where the `Mx` lens puts the plant's value when it is read (computed on demand).
    #[serde(skip)]
    mx: [f64; 6],
}

// Value references: inputs 1.., outputs 100.., parameters 200...
const VR_TAU: u32 = 1;
const VR_F_CTRL: u32 = 11;
const VR_Q: u32 = 101;
const VR_DQ: u32 = 111;
const VR_X: u32 = 121;
const VR_DX: u32 = 131;
const VR_MX: u32 = 141;
const VR_F_EXT: u32 = 151;
const VR_K_ENV: u32 = 161;
const VR_CONTACT: u32 = 171;
const VR_PENETRATION: u32 = 172;
const VR_Q_INIT: u32 = 211;
const VR_ENV_S: u32 = 241;
const VR_ENV_K: u32 = 261;

impl Model for PandaEnvironment {
    const MODEL_NAME: &'static str = "PandaEnvironment";
    const MODEL_IDENTIFIER: &'static str = "PandaEnvironment";
    const DESCRIPTION: &'static str = "Franka Emika Panda (Gaz et al. 2019 dynamics and friction, Franka Hand) or a point mass, against a variable-stiffness surface with a force sensor";
    const AUTHOR: &'static str = "hybrid-fmi contributors";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const DEFAULT_EXPERIMENT: fmi2_slave::DefaultExperiment = fmi2_slave::DefaultExperiment {
        start_time: Some(0.0),
        stop_time: Some(5.0),
        tolerance: None,
        step_size: Some(0.001),
    };

    fn variables() -> Table<Self> {
        use units::six_dof::*;
        use units::*;
        let mut t = Table::new();
        t.reals_slice(VR_TAU, "tau", 7, |m: &mut Self| m.inputs.tau.as_mut_slice())
            .input()
            .unit(&N_M)
            .desc(
                "joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity",
            );
        t.reals_slice(VR_F_CTRL, "F_ctrl", 6, |m: &mut Self| {
            m.inputs.f_ctrl.as_mut_slice()
        })
        .input()
        .units(&WRENCH)
        .desc("force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)");

        t.reals_slice(VR_Q, "q", 7, |m: &mut Self| m.outputs.q.as_mut_slice())
            .output()
            .unit(&RAD)
            .desc("joint positions");
        t.reals_slice(VR_DQ, "dq", 7, |m: &mut Self| m.outputs.dq.as_mut_slice())
            .output()
            .unit(&RAD_PER_S)
            .desc("joint velocities");
        t.reals_slice(VR_X, "x", 6, |m: &mut Self| m.outputs.x.as_mut_slice())
            .output()
            .units(&POSE)
            .desc(
                "TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)",
            );
        t.reals_slice(VR_DX, "dx", 6, |m: &mut Self| m.outputs.dx.as_mut_slice())
            .output()
            .units(&TWIST)
            .desc("TCP twist [vx, vy, vz, wx, wy, wz], base frame");
        t.reals_slice(VR_MX, "Mx", 6, |m: &mut Self| m.cartesian_inertia())
            .output()
            .on_demand()
            .units(&INERTIA)
            .desc("diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode");
        t.reals_slice(VR_F_EXT, "F_ext", 6, |m: &mut Self| m.outputs.f_ext.as_mut_slice())
            .output()
            .units(&WRENCH)
            .desc("contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor");
        t.reals_slice(VR_K_ENV, "K_env", 6, |m: &mut Self| m.outputs.k_env.as_mut_slice())
            .output()
            .units(&STIFFNESS)
            .desc("true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs");
        t.boolean(VR_CONTACT, "contact", |m: &mut Self, _| {
            &mut m.outputs.contact
        })
        .output()
        .desc("the TCP touches the surface and the surface pushes");
        t.real(VR_PENETRATION, "penetration", |m: &mut Self, _| {
            &mut m.outputs.penetration
        })
        .output()
        .unit(&M)
        .desc("depth of the TCP below the surface (0 when free)");

        t.enumeration_via::<PlantModeItems, _>(201, "robot.mode", |m: &mut Self, _| {
            &mut m.params.robot_mode
        })
        .parameter()
        .desc(
            "panda: the 7-DoF arm; point_mass: the 1-DoF tuning study of the paper (section 3.2.1)",
        );
        t.real(202, "mass", |m: &mut Self, _| &mut m.params.mass)
            .parameter()
            .unit(&KG)
            .min(1e-9)
            .desc("point mass (robot.mode = point_mass)");
        t.reals(VR_Q_INIT, "q_init", 7, |m: &mut Self, i| {
            &mut m.params.q_init[i]
        })
        .parameter()
        .unit(&RAD)
        .desc("initial joint positions, at rest (default: the Franka ready pose)");
        t.boolean(221, "hand", |m: &mut Self, _| &mut m.params.hand)
            .parameter()
            .desc("Franka Hand mounted: its load and its TCP 0.1034 m beyond the flange");
        t.boolean(222, "add_gravity", |m: &mut Self, _| {
            &mut m.params.add_gravity
        })
        .parameter()
        .desc("the plant adds g(q) of the communication point to tau, like a real Franka");
        t.boolean(223, "friction", |m: &mut Self, _| &mut m.params.friction)
            .parameter()
            .desc("joint friction of Gaz et al. 2019 on");
        t.real(231, "env.offset", |m: &mut Self, _| {
            &mut m.params.env_offset
        })
        .parameter()
        .unit(&M)
        .desc("surface height relative to the initial TCP height (negative: below)");
        t.real(232, "env.D", |m: &mut Self, _| &mut m.params.env_d)
            .parameter()
            .unit(&N_S_PER_M)
            .min(0.0)
            .desc("contact damping");
        t.real(233, "env.mu", |m: &mut Self, _| &mut m.params.env_mu)
            .parameter()
            .unit(&ONE)
            .min(0.0)
            .desc("Coulomb friction coefficient in the plane");
        t.enumeration_via::<ProfileAxisItems, _>(234, "env.axis", |m: &mut Self, _| {
            &mut m.params.env_axis
        })
        .parameter()
        .desc("abscissa of the piecewise-linear stiffness profile");
        t.integer(235, "env.points", |m: &mut Self, _| {
            &mut m.params.env_points
        })
        .parameter()
        .range(1.0, contact::MAX_POINTS as f64)
        .desc("breakpoints of the stiffness profile in use");
        t.reals(VR_ENV_S, "env.s", contact::MAX_POINTS, |m: &mut Self, i| {
            &mut m.params.env_s[i]
        })
        .parameter()
        .desc("profile abscissas, non-decreasing (two equal make a step) [s or m]");
        t.reals(VR_ENV_K, "env.K", contact::MAX_POINTS, |m: &mut Self, i| {
            &mut m.params.env_k[i]
        })
        .parameter()
        .unit(&N_PER_M)
        .min(0.0)
        .desc("profile stiffnesses");
        t.boolean(236, "env.K_always", |m: &mut Self, _| {
            &mut m.params.env_k_always
        })
        .parameter()
        .desc("K_env reports the profile's stiffness also in free space (the paper's Fig. 16b), not only in contact");
        t.real(281, "sensor.noise", |m: &mut Self, _| {
            &mut m.params.sensor_noise
        })
        .parameter()
        .unit(&N)
        .min(0.0)
        .desc("standard deviation of the sensor's white noise on each axis (0 = off)");
        t.integer(282, "sensor.seed", |m: &mut Self, _| {
            &mut m.params.sensor_seed
        })
        .parameter()
        .desc("seed of the sensor noise");
        t.real(283, "sensor.cutoff", |m: &mut Self, _| {
            &mut m.params.sensor_cutoff
        })
        .parameter()
        .unit(&HZ)
        .min(0.0)
        .desc("cut-off of the sensor's first-order low-pass (0 = off)");
        t.integer(291, "solver.substeps", |m: &mut Self, _| {
            &mut m.params.substeps
        })
        .parameter()
        .range(1.0, 10_000.0)
        .desc(
            "integration sub-steps per communication step (explicit midpoint rule, two model evaluations each)",
        );
        t
    }

    fn new() -> Self {
        let params = PlantParams::default();
        let outputs = PlantOutputs {
            q: params.q_init.into(),
            ..PlantOutputs::default()
        };
        PandaEnvironment {
            params,
            inputs: PlantInputs::default(),
            outputs,
            plant: None,
            mx: [0.0; 6],
        }
    }

    /// A restored FMU state has the plant exactly after initialization.
    fn validate_state(&self, state: State) -> Result<(), String> {
        fmi2_slave::built_exactly_after_initialization("the plant", self.plant.is_some(), state)
    }

    fn exit_initialization(&mut self, experiment: &Experiment) -> Result<(), ModelError> {
        let plant = Plant::new(self.params.clone(), experiment.start_time).map_err(model_error)?;
        self.outputs = *plant.outputs();
        self.plant = Some(plant);
        Ok(())
    }

    /// One communication step on the instance's clock (t = t0 + k h to end = t0 + (k + 1) h,
    /// whatever the master's arithmetic), which replaces the plant's own: the time-driven
    /// stiffness profile and the contact of the outputs are evaluated at `end`.
    fn do_step(&mut self, step: &Step) -> Result<(), StepError> {
        let plant = self
            .plant
            .as_mut()
            .ok_or_else(|| StepError::Error("the plant is not initialized".into()))?;
        match plant.step_over(step.t, step.h, step.end, &self.inputs) {
            Ok(outputs) => {
                self.outputs = *outputs;
                Ok(())
            }
            Err(e) => Err(StepError::Error(e.to_string())),
        }
    }
}

fn model_error(e: PlantError) -> ModelError {
    ModelError::new(e.to_string())
}

impl PandaEnvironment {
    /// The plant (after initialization), for the orchestrator's native mode and tests.
    pub fn plant(&self) -> Option<&Plant> {
        self.plant.as_ref()
    }

    /// `Mx[1..6]` as the lens reads it: the plant's [`Plant::cartesian_inertia_diagonal`]
    /// (0 before initialization); NaN where it is undefined, which `fmi2GetReal` refuses
    /// with a message naming `Mx`.
    fn cartesian_inertia(&mut self) -> &mut [f64] {
        if let Some(plant) = &mut self.plant {
            self.mx = plant
                .cartesian_inertia_diagonal()
                .map_or([f64::NAN; 6], Into::into);
        }
        &mut self.mx
    }

    /// Whether the model runs the Panda or the point mass.
    pub fn mode(&self) -> PlantMode {
        self.params.robot_mode
    }
}

#[cfg(feature = "export")]
fmi2_slave::export_fmu!(PandaEnvironment);
