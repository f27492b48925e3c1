"""The generated UR10 URDF is the arm of `uibvs_sim.models.ur10`: pybullet's link and tool frames equal
the DH forward kinematics for random joints within the limits, the joint limits are the arm's,
and the screwdriver's tip frame is `UR10Arm`'s tool transform."""
import numpy as np
import pytest

from uibvs_sim.worlds.render import pb
from uibvs_sim.models.ur10 import (DEFAULT_JOINT_LIMITS_DEG, DEFAULT_JOINT_SPEED_LIMITS_DEG_S, DH_A_MM, DH_ALPHA_RAD,
                            DH_D_MM, UR10Arm, dh_transform, forward_kinematics)
from uibvs_sim.models.ur10_urdf import (BIT_JOINT, TOOL_LINK, UR10_JOINT_NAMES, UR10_LINK_NAMES, ScrewdriverGeometry,
                                 write_ur10_urdf)

REACH_MM = 1300.0
POS_TOL_MM = 1e-6 * REACH_MM      # pybullet reports link states in single precision
ROT_TOL = 1e-6


@pytest.fixture(scope="module")
def client():
    cid = pb.connect(pb.DIRECT)
    yield cid
    pb.disconnect(physicsClientId=cid)


def load(client, urdf):
    uid = pb.loadURDF(str(urdf.path), useFixedBase=True, globalScaling=1000.0, physicsClientId=client)  # mm
    joints, links = {}, {}
    for j in range(pb.getNumJoints(uid, physicsClientId=client)):
        info = pb.getJointInfo(uid, j, physicsClientId=client)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    return uid, joints, links


def frame(client, uid, link):
    st = pb.getLinkState(uid, link, computeForwardKinematics=True, physicsClientId=client)
    T = np.eye(4)
    T[:3, :3] = np.array(pb.getMatrixFromQuaternion(st[5])).reshape(3, 3)
    T[:3, 3] = st[4]
    return T


def rz(t):
    M = np.eye(4)
    M[:2, :2] = [[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]]
    return M


def dh_prefix(q, n):
    """Base -> DH frame n (n = 0..6) from the DH table of sim/models/ur10.py."""
    T = np.eye(4)
    for k in range(n):
        T = T @ dh_transform(DH_A_MM[k], DH_ALPHA_RAD[k], DH_D_MM[k], q[k])
    return T


def assert_same_frame(got, want, what):
    dp = np.abs(got[:3, 3] - want[:3, 3]).max()
    dr = np.abs(got[:3, :3] - want[:3, :3]).max()
    assert dp <= POS_TOL_MM and dr <= ROT_TOL, f"{what}: position off by {dp:.2e} mm, rotation by {dr:.2e}"


def test_link_and_tool_frames_equal_the_dh_forward_kinematics(client):
    sd = ScrewdriverGeometry(length_mm=250.0)
    urdf = write_ur10_urdf(sd)
    uid, joints, links = load(client, urdf)
    arm = UR10Arm(np.zeros(6), tool_length_mm=sd.length_mm)
    lim = np.deg2rad(np.asarray(DEFAULT_JOINT_LIMITS_DEG))
    rng = np.random.default_rng(7)
    for _ in range(60):
        q = rng.uniform(lim[:, 0], lim[:, 1])
        for name, value in zip(UR10_JOINT_NAMES, q):
            pb.resetJointState(uid, joints[name], value, physicsClientId=client)
        pb.resetJointState(uid, joints[BIT_JOINT], 0.0, physicsClientId=client)
        for i, link in enumerate(UR10_LINK_NAMES):
            # the link moved by joint i carries DH frame i-1 turned by q_i about joint i's axis
            assert_same_frame(frame(client, uid, links[link]), dh_prefix(q, i) @ rz(q[i]), link)
        assert_same_frame(frame(client, uid, links["flange"]), forward_kinematics(q), "flange")
        assert_same_frame(frame(client, uid, links[TOOL_LINK]), arm.tool_pose(q), "tool_tip")
        # a turning bit rotates the tool frame about the tool axis: tip and axis stay put
        bit = rng.uniform(-np.pi, np.pi)
        pb.resetJointState(uid, joints[BIT_JOINT], bit, physicsClientId=client)
        assert_same_frame(frame(client, uid, links[TOOL_LINK]), arm.tool_pose(q) @ rz(bit), "tool_tip with bit")


def test_fixed_screwdriver_and_tool_length_follow_the_geometry(client):
    sd = ScrewdriverGeometry(length_mm=180.0, holder_length_mm=40.0, band_from_tip_mm=(50.0, 90.0),
                             spinning_bit=False)
    urdf = write_ur10_urdf(sd)
    uid, joints, links = load(client, urdf)
    assert urdf.joint_names == UR10_JOINT_NAMES          # no bit joint to drive
    info = pb.getJointInfo(uid, joints[BIT_JOINT], physicsClientId=client)
    assert info[2] == pb.JOINT_FIXED
    q = np.deg2rad([170.0, -80.0, 105.0, -112.0, -96.0, -10.0])
    for name, value in zip(UR10_JOINT_NAMES, q):
        pb.resetJointState(uid, joints[name], value, physicsClientId=client)
    assert_same_frame(frame(client, uid, links[TOOL_LINK]), UR10Arm(q, tool_length_mm=180.0).tool_pose(q), "tool")


def test_joint_limits_and_speeds_are_the_arms(client):
    urdf = write_ur10_urdf()
    uid, joints, _ = load(client, urdf)
    for i, name in enumerate(UR10_JOINT_NAMES):
        info = pb.getJointInfo(uid, joints[name], physicsClientId=client)
        assert info[2] == pb.JOINT_REVOLUTE
        np.testing.assert_allclose([info[8], info[9]], np.deg2rad(DEFAULT_JOINT_LIMITS_DEG[i]), rtol=1e-12)
        np.testing.assert_allclose(info[11], np.deg2rad(DEFAULT_JOINT_SPEED_LIMITS_DEG_S[i]), rtol=1e-12)
    assert pb.getJointInfo(uid, joints[BIT_JOINT], physicsClientId=client)[2] == pb.JOINT_REVOLUTE  # continuous


def test_file_is_generated_once_per_content_and_is_self_contained(tmp_path, monkeypatch):
    monkeypatch.setenv("UIBVS_SIM_CACHE", str(tmp_path))
    a, b = write_ur10_urdf(), write_ur10_urdf()
    assert a.path == b.path and a.path.is_file() and a.path.parent.parent == tmp_path
    other = write_ur10_urdf(ScrewdriverGeometry(length_mm=300.0))
    assert other.path != a.path
    text = a.path.read_text()
    assert "package://" not in text and "http" not in text
    assert (a.path.parent / "screwdriver_tip.obj").is_file()


@pytest.mark.parametrize("bad, match", [({"band_from_tip_mm": (130.0, 120.0)}, "band_from_tip_mm"),
                                        ({"holder_length_mm": 250.0}, "holder_length_mm"),
                                        ({"shaft_radius_mm": -1.0}, "shaft_radius_mm"),
                                        ({"band_rgb": (0, 0, 300)}, "band_rgb")])
def test_bad_screwdriver_geometry_is_refused_by_name(bad, match):
    with pytest.raises(ValueError, match=match):
        ScrewdriverGeometry(**bad)
