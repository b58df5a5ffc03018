//! The immutable robot model [`Panda`]: kinematic table, inertial parameters, end-effector load,
//! TCP, friction coefficients and limits.

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use crate::Vector7;
use crate::error::PandaError;
use crate::params;

/// One modified-DH row (Craig): `T_{i-1,i} = RotX(alpha) TransX(a) RotZ(q + theta_offset) TransZ(d)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhRow {
    /// `a_{i-1}` \[m\].
    pub a: f64,
    /// `d_i` \[m\].
    pub d: f64,
    /// `alpha_{i-1}` \[rad\].
    pub alpha: f64,
    /// `theta_offset_i` \[rad\].
    pub theta_offset: f64,
}

impl DhRow {
    /// The transform `T_{i-1,i}` for joint angle `q`.
    pub fn transform(&self, q: f64) -> Isometry3<f64> {
        let (sa, ca) = self.alpha.sin_cos();
        Isometry3::from_parts(
            Translation3::new(self.a, -sa * self.d, ca * self.d),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), self.alpha)
                * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), q + self.theta_offset),
        )
    }
}

/// Inertial parameters of one rigid body in its own frame: mass, centre of mass and the
/// barycentric inertia tensor (about the CoM, axes parallel to the frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass \[m\] in the body frame.
    pub com: Vector3<f64>,
    /// Inertia about the CoM \[kg m^2\], axes of the body frame.
    pub inertia: Matrix3<f64>,
}

impl Link {
    /// The same body described in a frame `A`, given `a_t_b`: the pose of this body's frame `B`
    /// in `A`.
    pub fn transformed(&self, a_t_b: &Isometry3<f64>) -> Link {
        let r = a_t_b.rotation.to_rotation_matrix().into_inner();
        Link {
            mass: self.mass,
            com: a_t_b
                .transform_point(&nalgebra::Point3::from(self.com))
                .coords,
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// The composite body of `self` and `other` (both in the same frame): masses add, the CoM is
    /// the mass-weighted mean, inertias are moved to the common CoM by the parallel-axis theorem
    /// (Steiner: `I_c = I_i + m_i (|d_i|^2 1 - d_i d_i^T)`, `d_i = c_i - c`).
    pub fn merged(&self, other: &Link) -> Link {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return *self;
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let steiner =
            |m: f64, d: Vector3<f64>| (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * m;
        let inertia = self.inertia
            + other.inertia
            + steiner(self.mass, self.com - com)
            + steiner(other.mass, other.com - com);
        Link { mass, com, inertia }
    }
}

/// Builds a symmetric inertia tensor from `[xx, xy, xz, yy, yz, zz]` (tensor sign convention).
pub fn inertia_from_array(v: [f64; 6]) -> Matrix3<f64> {
    Matrix3::new(v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5])
}

/// A rigid end-effector load mounted on the flange (libfranka's `m_ee`, `F_x_Cee`, `I_ee`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Load {
    /// Mass \[kg\].
    pub mass: f64,
    /// Centre of mass \[m\] in the flange frame F.
    pub com: Vector3<f64>,
    /// Inertia about the CoM \[kg m^2\], flange axes.
    pub inertia: Matrix3<f64>,
}

impl Load {
    /// The Franka Hand as configured in Desk (Franka docs, franka_ros `inertial.yaml`).
    pub fn franka_hand() -> Load {
        Load {
            mass: params::HAND_MASS,
            com: Vector3::from(params::HAND_COM),
            inertia: inertia_from_array(params::HAND_INERTIA),
        }
    }

    /// The Franka Hand TCP in the flange frame (libfranka `F_T_EE`: RotZ(-pi/4), 0.1034 m along z).
    pub fn franka_hand_tcp() -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(Vector3::from(params::HAND_TCP_TRANSLATION)),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), params::HAND_TCP_ROT_Z),
        )
    }
}

/// Gaz et al. sigmoid friction coefficients per joint,
/// `tau_f = phi1 / (1 + exp(-phi2 (dq + phi3))) - phi1 / (1 + exp(-phi2 phi3))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Friction {
    /// Amplitude \[N m\].
    pub phi1: Vector7,
    /// Steepness \[s/rad\].
    pub phi2: Vector7,
    /// Velocity offset \[rad/s\].
    pub phi3: Vector7,
}

/// Joint limits (Franka docs "Limits for Panda"). Velocity, torque and torque-rate limits are
/// symmetric: `|dq| <= dq_max`, `|tau| <= tau_max`, `|dtau| <= dtau_max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Lower position limits \[rad\].
    pub q_min: Vector7,
    /// Upper position limits \[rad\].
    pub q_max: Vector7,
    /// Velocity limits \[rad/s\].
    pub dq_max: Vector7,
    /// Acceleration limits \[rad/s^2\].
    pub ddq_max: Vector7,
    /// Jerk limits \[rad/s^3\].
    pub dddq_max: Vector7,
    /// Torque limits \[N m\].
    pub tau_max: Vector7,
    /// Torque-rate limits \[N m/s\].
    pub dtau_max: Vector7,
}

impl Limits {
    /// The Panda's limits (Franka docs).
    pub fn panda() -> Limits {
        Limits {
            q_min: Vector7::from(params::Q_MIN),
            q_max: Vector7::from(params::Q_MAX),
            dq_max: Vector7::from(params::DQ_MAX),
            ddq_max: Vector7::from(params::DDQ_MAX),
            dddq_max: Vector7::from(params::DDDQ_MAX),
            tau_max: Vector7::from(params::TAU_MAX),
            dtau_max: Vector7::from(params::DTAU_MAX),
        }
    }

    fn check(
        quantity: &'static str,
        v: &Vector7,
        min: &Vector7,
        max: &Vector7,
    ) -> Result<(), PandaError> {
        crate::error::check_finite(quantity, v)?;
        for j in 0..7 {
            if v[j] < min[j] || v[j] > max[j] {
                return Err(PandaError::LimitViolated {
                    quantity,
                    joint: j,
                    value: v[j],
                    min: min[j],
                    max: max[j],
                });
            }
        }
        Ok(())
    }

    /// Checks `q_min <= q <= q_max` (and finiteness).
    pub fn check_position(&self, q: &Vector7) -> Result<(), PandaError> {
        Self::check("q", q, &self.q_min, &self.q_max)
    }

    /// Checks `|dq| <= dq_max` (and finiteness).
    pub fn check_velocity(&self, dq: &Vector7) -> Result<(), PandaError> {
        Self::check("dq", dq, &-self.dq_max, &self.dq_max)
    }

    /// Checks `|tau| <= tau_max` (and finiteness).
    pub fn check_torque(&self, tau: &Vector7) -> Result<(), PandaError> {
        Self::check("tau", tau, &-self.tau_max, &self.tau_max)
    }

    /// Clamps `q` into `[q_min, q_max]`.
    pub fn clamp_position(&self, q: &Vector7) -> Vector7 {
        q.zip_zip_map(&self.q_min, &self.q_max, |x, lo, hi| x.clamp(lo, hi))
    }

    /// Clamps `tau` into `[-tau_max, tau_max]`.
    pub fn clamp_torque(&self, tau: &Vector7) -> Vector7 {
        tau.zip_map(&self.tau_max, |x, m| x.clamp(-m, m))
    }
}

/// The immutable Panda model (Pinocchio's `Model`): evaluate it with the free functions of this
/// crate and a [`crate::Data`] workspace.
///
/// The kinematic table, flange, link parameters, load, TCP and friction coefficients are
/// private (with getters) because the model caches derived quantities (link 7 with the load
/// merged, the constant parts of the DH transforms, the TCP's rotation matrix, the friction's
/// value at rest); change them through the `with_*` builders. Limits and gravity are plain
/// public fields.
#[derive(Clone, Debug, PartialEq)]
pub struct Panda {
    dh: [DhRow; 7],
    flange: Isometry3<f64>,
    links: [Link; 7],
    load: Option<Load>,
    /// Flange -> TCP transform (`F_T_EE`).
    tcp: Isometry3<f64>,
    /// Joint friction coefficients (used only by [`crate::friction`]).
    friction: Friction,
    /// Joint limits (used only by the check helpers; evaluations do not clamp).
    pub limits: Limits,
    /// Gravity acceleration in the base frame \[m/s^2\].
    pub gravity: Vector3<f64>,
    // ---- cache derived from the fields above ----
    /// Links with the load merged into link 7 (what the dynamics use).
    pub(crate) bodies: [Link; 7],
    /// `(sin alpha, cos alpha)` of each DH row.
    pub(crate) sin_cos_alpha: [(f64, f64); 7],
    /// Constant translation `RotX(alpha) (a, 0, d)` of each DH row.
    pub(crate) joint_offset: [Vector3<f64>; 7],
    /// Frame 7 -> flange, as rotation matrix and translation.
    pub(crate) flange_rotation: Matrix3<f64>,
    pub(crate) flange_translation: Vector3<f64>,
    /// The rotation of `tcp` as a matrix.
    pub(crate) tcp_rotation: Matrix3<f64>,
    /// `1 / (1 + exp(-phi2 phi3))` per joint: the sigmoid at rest that [`crate::friction`]
    /// subtracts (so `tau_f(0) = 0`), which depends on the coefficients only.
    pub(crate) friction_sigmoid_at_rest: Vector7,
}

impl Default for Panda {
    /// [`Panda::gaz2019`]: the arm with the Franka Hand.
    fn default() -> Self {
        Self::gaz2019()
    }
}

impl Panda {
    /// The Panda with Gaz et al. 2019 p-hat parameters, friction, Franka limits, and the Franka
    /// Hand as end-effector load and TCP.
    pub fn gaz2019() -> Panda {
        Self::gaz2019_without_hand().with_load(Some(Load::franka_hand()), Load::franka_hand_tcp())
    }

    /// The bare arm (Gaz et al. 2019 p-hat parameters): no load, TCP = flange.
    pub fn gaz2019_without_hand() -> Panda {
        let dh = core::array::from_fn(|i| DhRow {
            a: params::DH_A[i],
            d: params::DH_D[i],
            alpha: params::DH_ALPHA[i],
            theta_offset: params::DH_THETA_OFFSET[i],
        });
        let flange_row = DhRow {
            a: params::DH_A[7],
            d: params::DH_D[7],
            alpha: params::DH_ALPHA[7],
            theta_offset: 0.0,
        };
        let links = core::array::from_fn(|i| Link {
            mass: params::LINK_MASS[i],
            com: Vector3::from(params::LINK_COM[i]),
            inertia: inertia_from_array(params::LINK_INERTIA[i]),
        });
        let mut p = Panda {
            dh,
            flange: flange_row.transform(params::DH_THETA_OFFSET[7]),
            links,
            load: None,
            tcp: Isometry3::identity(),
            friction: Friction {
                phi1: Vector7::from(params::FRICTION_PHI1),
                phi2: Vector7::from(params::FRICTION_PHI2),
                phi3: Vector7::from(params::FRICTION_PHI3),
            },
            limits: Limits::panda(),
            gravity: Vector3::from(params::GRAVITY),
            bodies: links,
            sin_cos_alpha: [(0.0, 1.0); 7],
            joint_offset: [Vector3::zeros(); 7],
            flange_rotation: Matrix3::identity(),
            flange_translation: Vector3::zeros(),
            tcp_rotation: Matrix3::identity(),
            friction_sigmoid_at_rest: Vector7::zeros(),
        };
        p.update_cache();
        p
    }

    /// Replaces the end-effector load (`None`: bare flange) and the flange -> TCP transform.
    pub fn with_load(mut self, load: Option<Load>, tcp: Isometry3<f64>) -> Panda {
        self.load = load;
        self.tcp = tcp;
        self.update_cache();
        self
    }

    /// Replaces the joint friction coefficients.
    pub fn with_friction(mut self, friction: Friction) -> Panda {
        self.friction = friction;
        self.update_cache();
        self
    }

    /// Replaces the link inertial parameters (each in its DH frame, arm only, without load).
    pub fn with_links(mut self, links: [Link; 7]) -> Panda {
        self.links = links;
        self.update_cache();
        self
    }

    /// Replaces the modified-DH table and the frame 7 -> flange transform.
    pub fn with_kinematics(mut self, dh: [DhRow; 7], flange: Isometry3<f64>) -> Panda {
        self.dh = dh;
        self.flange = flange;
        self.update_cache();
        self
    }

    /// The modified-DH table (joints 1..7).
    pub fn dh(&self) -> &[DhRow; 7] {
        &self.dh
    }
    /// Frame 7 -> flange transform (Trans(0, 0, 0.107) for the Panda).
    pub fn flange(&self) -> &Isometry3<f64> {
        &self.flange
    }
    /// Flange -> TCP transform (`F_T_EE`).
    pub fn tcp(&self) -> &Isometry3<f64> {
        &self.tcp
    }
    /// Joint friction coefficients (Gaz et al. 2019).
    pub fn friction(&self) -> &Friction {
        &self.friction
    }
    /// Arm link parameters as identified (without the load).
    pub fn links(&self) -> &[Link; 7] {
        &self.links
    }
    /// The end-effector load, if any.
    pub fn load(&self) -> Option<&Load> {
        self.load.as_ref()
    }
    /// The link parameters the dynamics use: `links` with the load merged into link 7.
    pub fn bodies(&self) -> &[Link; 7] {
        &self.bodies
    }
    /// Total moving mass \[kg\] (arm and load).
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    fn update_cache(&mut self) {
        for (i, row) in self.dh.iter().enumerate() {
            let (s, c) = row.alpha.sin_cos();
            self.sin_cos_alpha[i] = (s, c);
            self.joint_offset[i] = Vector3::new(row.a, -s * row.d, c * row.d);
        }
        self.bodies = self.links;
        if let Some(load) = &self.load {
            // The load is given in the flange frame; express it in frame 7 and merge (Steiner).
            let in_flange = Link {
                mass: load.mass,
                com: load.com,
                inertia: load.inertia,
            };
            self.bodies[6] = self.links[6].merged(&in_flange.transformed(&self.flange));
        }
        let f = &self.friction;
        self.friction_sigmoid_at_rest =
            Vector7::from_fn(|j, _| crate::friction::sigmoid(f.phi2[j] * f.phi3[j]));
        self.flange_rotation = self.flange.rotation.to_rotation_matrix().into_inner();
        self.flange_translation = self.flange.translation.vector;
        self.tcp_rotation = self.tcp.rotation.to_rotation_matrix().into_inner();
    }
}
