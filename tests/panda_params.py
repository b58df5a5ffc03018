"""Franka Emika Panda numbers for the Pinocchio cross-check, restated independently of the Rust
crate (crates/panda/src/params.rs) from the same sources.

Dynamics: C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, "Dynamic Identification
of the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based
Optimization", IEEE RA-L 4(4):4147-4154, 2019, doi:10.1109/LRA.2019.2931248, supplementary
material Tables VIII/IX (column p-hat) and Table I (friction); repository
github.com/marcocognetti/FrankaEmikaPandaDynModel (DynPars2VREP.m, get_FrictionTorque.m).
Kinematics, limits: Franka docs (DH table, "Limits for Panda"); Franka Hand: libfranka F_T_EE,
m_ee, F_x_Cee, I_ee and franka_ros franka_description/robots/common/inertial.yaml.

Conventions: modified DH (Craig), T_{i-1,i} = RotX(alpha) TransX(a) RotZ(q) TransZ(d); link i
parameters in DH frame i, inertia about the CoM (barycentric); link 7 in frame 7, flange at
z7 = 0.107; the hand's CoM and inertia in the flange frame.
"""

import math

# (a_{i-1}, d_i, alpha_{i-1}) for joints 1..7, Franka docs DH table
DH = [
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -math.pi / 2),
    (0.0, 0.316, math.pi / 2),
    (0.0825, 0.0, math.pi / 2),
    (-0.0825, 0.384, -math.pi / 2),
    (0.0, 0.0, math.pi / 2),
    (0.088, 0.0, math.pi / 2),
]
FLANGE_D = 0.107  # frame 7 -> flange F: TransZ(0.107)

# Gaz et al. 2019 Table VIII / IX, column p-hat: mass [kg], CoM in frame i [m],
# barycentric inertia (xx, xy, xz, yy, yz, zz) [kg m^2]. Link 1 c_z is "*" in the paper: 0.0.
MASS = [4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522]
COM = [
    (0.003875, 0.002081, 0.0),
    (-0.003141, -0.02872, 0.003495),
    (0.027518, 0.039252, -0.066502),
    (-0.05317, 0.104419, 0.027454),
    (-0.011953, 0.041065, -0.038437),
    (0.060149, -0.014117, -0.010517),
    (0.010517, -0.004252, 0.061597),
]
INERTIA = [
    (0.70337, -0.000139, 0.006772, 0.70661, 0.019169, 0.009117),
    (0.007962, -0.003925, 0.010254, 0.02811, 0.000704, 0.025995),
    (0.037242, -0.004761, -0.011396, 0.036155, -0.012805, 0.01083),
    (0.025853, 0.007796, -0.001332, 0.019552, 0.008641, 0.028323),
    (0.035549, -0.002117, -0.004037, 0.029474, 0.000229, 0.008627),
    (0.001964, 0.000109, -0.001158, 0.004354, 0.000341, 0.005433),
    (0.012516, -0.000428, -0.001196, 0.010027, -0.000741, 0.004815),
]

# Gaz et al. 2019 Table I: tau_f = phi1/(1+exp(-phi2(dq+phi3))) - phi1/(1+exp(-phi2 phi3))
PHI1 = [0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489]
PHI2 = [5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336]
PHI3 = [0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526]

# Franka Hand (libfranka m_ee, F_x_Cee, I_ee; F_T_EE = RotZ(-pi/4) TransZ(0.1034))
HAND_MASS = 0.73
HAND_COM = (-0.01, 0.0, 0.03)
HAND_INERTIA = (0.001, 0.0, 0.0, 0.0025, 0.0, 0.0017)
TCP_ROT_Z = -math.pi / 4
TCP_Z = 0.1034

# Franka docs "Limits for Panda"
Q_MIN = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
Q_MAX = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
DQ_MAX = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
DDQ_MAX = [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
TAU_MAX = [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]

GRAVITY = (0.0, 0.0, -9.81)
