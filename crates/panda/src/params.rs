//! The numbers of the Franka Emika Panda (FER), copied from their sources.
//!
//! **Dynamics** (link masses, centres of mass, inertias, friction): C. Gaz, M. Cognetti, A. Oliva,
//! P. Robuffo Giordano, A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot With
//! Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4):4147-4154,
//! 2019, doi:10.1109/LRA.2019.2931248; supplementary material (revised October 15th, 2019),
//! Table VIII (mass, CoM), Table IX (inertia), **column p-hat** (the paper's physically feasible
//! estimate, not the LMI-SDP column), Table I (friction). The same numbers are in the authors'
//! repository github.com/marcocognetti/FrankaEmikaPandaDynModel (`DynPars2VREP.m`,
//! `get_FrictionTorque.m`, `franka_model.h`).
//!
//! **Kinematics and limits**: Franka Control Interface documentation (github.com/frankaemika/docs,
//! "Denavit-Hartenberg parameters", "Limits for Panda", `control-parameters-joint.csv`), libfranka
//! (`rate_limiting.h`, `robot_state.h`), franka_ros (`franka_description/robots/common/inertial.yaml`).
//!
//! Conventions:
//! - modified DH (Craig): `T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)`,
//!   `theta_i = q_i + theta_offset_i`; row `i` holds `(a_{i-1}, d_i, alpha_{i-1})` as in Franka's
//!   table; the 8th row is the fixed flange frame F.
//! - link `i`'s parameters are expressed in DH frame `i`; inertias are **barycentric** (about the
//!   CoM, axes parallel to frame `i`), tensor convention `[[xx,xy,xz],[xy,yy,yz],[xz,yz,zz]]`.
//!   Link 7 is expressed in frame 7 (the flange is 0.107 m further along z7).
//! - equation `M(q) q'' + C(q,q') q' + g(q) + tau_f(q') = tau` (g and friction on the left side).

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

/// Modified-DH `a_{i-1}` \[m\] for joints 1..7 and the flange (Franka docs, DH table).
pub const DH_A: [f64; 8] = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088, 0.0];
/// Modified-DH `d_i` \[m\] for joints 1..7 and the flange (Franka docs, DH table).
pub const DH_D: [f64; 8] = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0, 0.107];
/// Modified-DH `alpha_{i-1}` \[rad\] for joints 1..7 and the flange (Franka docs, DH table).
pub const DH_ALPHA: [f64; 8] = [
    0.0, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, 0.0,
];
/// Modified-DH joint offsets `theta_offset_i` \[rad\] (all zero for the Panda).
pub const DH_THETA_OFFSET: [f64; 8] = [0.0; 8];

/// Link masses \[kg\], Gaz et al. 2019, supplementary Table VIII, column p-hat (arm only, no hand).
pub const LINK_MASS: [f64; 7] = [
    4.970684,
    0.646926,
    3.228604,
    3.587895,
    1.225946,
    1.666555,
    7.35522e-01,
];

/// Link centres of mass \[m\] in DH frame `i`, Gaz et al. 2019, Table VIII, column p-hat.
///
/// Link 1's `c_z` is "*" (does not affect the dynamics: joint 1's axis is fixed); we use 0.0 as
/// `DynPars2VREP.m` does (franka_ros uses -0.04762; either gives the same M, C, g).
/// Link 7's CoM is in frame 7, not in the flange frame.
pub const LINK_COM: [[f64; 3]; 7] = [
    [3.875e-03, 2.081e-03, 0.0],
    [-3.141e-03, -2.872e-02, 3.495e-03],
    [2.7518e-02, 3.9252e-02, -6.6502e-02],
    [-5.317e-02, 1.04419e-01, 2.7454e-02],
    [-1.1953e-02, 4.1065e-02, -3.8437e-02],
    [6.0149e-02, -1.4117e-02, -1.0517e-02],
    [1.0517e-02, -4.252e-03, 6.1597e-02],
];

/// Barycentric link inertias \[kg m^2\] as `[xx, xy, xz, yy, yz, zz]`, axes of DH frame `i`,
/// Gaz et al. 2019, supplementary Table IX, column p-hat (tensor sign convention for products).
pub const LINK_INERTIA: [[f64; 6]; 7] = [
    [
        7.0337e-01,
        -1.3900e-04,
        6.7720e-03,
        7.0661e-01,
        1.9169e-02,
        9.1170e-03,
    ],
    [
        7.9620e-03,
        -3.9250e-03,
        1.0254e-02,
        2.8110e-02,
        7.0400e-04,
        2.5995e-02,
    ],
    [
        3.7242e-02,
        -4.7610e-03,
        -1.1396e-02,
        3.6155e-02,
        -1.2805e-02,
        1.0830e-02,
    ],
    [
        2.5853e-02,
        7.7960e-03,
        -1.3320e-03,
        1.9552e-02,
        8.6410e-03,
        2.8323e-02,
    ],
    [
        3.5549e-02,
        -2.1170e-03,
        -4.0370e-03,
        2.9474e-02,
        2.2900e-04,
        8.6270e-03,
    ],
    [
        1.9640e-03,
        1.0900e-04,
        -1.1580e-03,
        4.3540e-03,
        3.4100e-04,
        5.4330e-03,
    ],
    [
        1.2516e-02,
        -4.2800e-04,
        -1.1960e-03,
        1.0027e-02,
        -7.4100e-04,
        4.8150e-03,
    ],
];

/// Friction `phi1` \[N m\], Gaz et al. 2019, supplementary Table I (`get_FrictionTorque.m`).
pub const FRICTION_PHI1: [f64; 7] = [
    5.4615e-01, 0.87224, 6.4068e-01, 1.2794e+00, 8.3904e-01, 3.0301e-01, 5.6489e-01,
];
/// Friction `phi2` \[s/rad\], Gaz et al. 2019, supplementary Table I.
pub const FRICTION_PHI2: [f64; 7] = [
    5.1181e+00, 9.0657e+00, 1.0136e+01, 5.5903e+00, 8.3469e+00, 1.7133e+01, 1.0336e+01,
];
/// Friction `phi3` \[rad/s\], Gaz et al. 2019, supplementary Table I.
pub const FRICTION_PHI3: [f64; 7] = [
    3.9533e-02,
    2.5882e-02,
    -4.6070e-02,
    3.6194e-02,
    2.6226e-02,
    -2.1047e-02,
    3.5526e-03,
];

/// Franka Hand mass \[kg\] (libfranka `m_ee` as configured in Desk; Franka docs getting_started,
/// franka_ros `inertial.yaml`). Not part of Gaz et al.'s link 7.
pub const HAND_MASS: f64 = 0.73;
/// Franka Hand centre of mass \[m\] in the flange frame F (libfranka `F_x_Cee`).
pub const HAND_COM: [f64; 3] = [-0.01, 0.0, 0.03];
/// Franka Hand inertia about its CoM \[kg m^2\], `[xx, xy, xz, yy, yz, zz]`, flange axes
/// (libfranka `I_ee`, franka_ros `inertial.yaml`).
pub const HAND_INERTIA: [f64; 6] = [0.001, 0.0, 0.0, 0.0025, 0.0, 0.0017];
/// Franka Hand TCP translation \[m\] in the flange frame (libfranka `F_T_EE`).
pub const HAND_TCP_TRANSLATION: [f64; 3] = [0.0, 0.0, 0.1034];
/// Franka Hand TCP rotation about the flange z axis \[rad\] (libfranka `F_T_EE` = RotZ(-pi/4)).
pub const HAND_TCP_ROT_Z: f64 = -FRAC_PI_4;

/// Lower joint position limits \[rad\] (Franka docs "Limits for Panda").
pub const Q_MIN: [f64; 7] = [
    -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973,
];
/// Upper joint position limits \[rad\] (Franka docs "Limits for Panda").
pub const Q_MAX: [f64; 7] = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
/// Joint velocity limits \[rad/s\] (Franka docs).
pub const DQ_MAX: [f64; 7] = [2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100];
/// Joint acceleration limits \[rad/s^2\] (Franka docs).
pub const DDQ_MAX: [f64; 7] = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0];
/// Joint jerk limits \[rad/s^3\] (Franka docs).
pub const DDDQ_MAX: [f64; 7] = [7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0];
/// Joint torque limits \[N m\] (Franka docs).
pub const TAU_MAX: [f64; 7] = [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0];
/// Joint torque-rate limits \[N m/s\] (Franka docs; libfranka `kMaxTorqueRate`).
pub const DTAU_MAX: [f64; 7] = [1000.0; 7];

/// Gravity in the base frame \[m/s^2\] (libfranka `Model::gravity` default `gravity_earth`).
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// The "ready" configuration `{0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4}` \[rad\] of the libfranka
/// examples and franka_ros `start_pose.yaml`.
pub const READY_POSE: [f64; 7] = [
    0.0,
    -FRAC_PI_4,
    0.0,
    -3.0 * FRAC_PI_4,
    0.0,
    FRAC_PI_2,
    FRAC_PI_4,
];
