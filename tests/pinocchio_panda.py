"""The Panda built in Pinocchio from the numbers of panda_params.py, independently of the Rust
crate: modified DH as fixed joint placements followed by revolute-z joints, Gaz et al. p-hat
link inertias, the Franka Hand as a separate body fixed at the flange, operational frames at
the flange and the TCP. Shared by the cross-tool tests.
"""

import numpy as np
import pinocchio as pin

import panda_params as P


def inertia_matrix(v):
    xx, xy, xz, yy, yz, zz = v
    return np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])


def build_model(hand=True, c1z=0.0):
    """The Panda in Pinocchio: joint i placed at RotX(alpha) TransX(a) TransZ(d) in joint i-1."""
    model = pin.Model()
    parent = 0
    for i, (a, d, alpha) in enumerate(P.DH):
        rot = pin.utils.rotate("x", alpha)
        placement = pin.SE3(rot, rot @ np.array([a, 0.0, d]))
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"panda_joint{i + 1}")
        com = np.array(P.COM[i])
        if i == 0:
            com[2] = c1z
        model.appendBodyToJoint(jid, pin.Inertia(P.MASS[i], com, inertia_matrix(P.INERTIA[i])), pin.SE3.Identity())
        parent = jid
    flange = pin.SE3(np.eye(3), np.array([0.0, 0.0, P.FLANGE_D]))
    model.addFrame(pin.Frame("flange", parent, flange, pin.FrameType.OP_FRAME))
    if hand:
        hand_inertia = pin.Inertia(P.HAND_MASS, np.array(P.HAND_COM), inertia_matrix(P.HAND_INERTIA))
        model.appendBodyToJoint(parent, hand_inertia, flange)
        tcp = flange * pin.SE3(pin.utils.rotate("z", P.TCP_ROT_Z), np.zeros(3)) * pin.SE3(
            np.eye(3), np.array([0.0, 0.0, P.TCP_Z])
        )
    else:
        tcp = flange
    model.addFrame(pin.Frame("tcp", parent, tcp, pin.FrameType.OP_FRAME))
    model.gravity = pin.Motion(np.array(P.GRAVITY), np.zeros(3))
    return model


def rpy_matrix(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll), the INTERFACE.md pose convention."""
    return pin.utils.rotate("z", yaw) @ pin.utils.rotate("y", pitch) @ pin.utils.rotate("x", roll)


def rpy_of(rotation):
    """[roll, pitch, yaw] of R = Rz(yaw) Ry(pitch) Rx(roll) (pitch in [-pi/2, pi/2])."""
    r = np.asarray(rotation)
    pitch = np.arcsin(-np.clip(r[2, 0], -1.0, 1.0))
    return np.array([np.arctan2(r[2, 1], r[2, 2]), pitch, np.arctan2(r[1, 0], r[0, 0])])
