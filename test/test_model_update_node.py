"""The model_update node in a real process: tracked frames in, springs and K_T out."""

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Pose, PoseArray, PoseStamped
from std_msgs.msg import Float64
from visualization_msgs.msg import MarkerArray

from needle_model.common_node import LATCHED
from needle_model.edge import fill_pose
from sim_phantom.physics import TruthPhysics, start_base_pose
from sim_phantom.scene import load_scene

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')
SCENE = load_scene('config/scenes/default.yaml')


def test_model_update_node_grows_springs_from_tracking(ros_graph):
    # max_frame_age 10 s: this test is about growing springs, not stale frames (those are
    # test_fuzz's); the default 1 s would refuse a frame delivered late on a loaded
    # machine, the likely cause of one timeout seen here while other jobs ran
    node = ros_graph.start_module(
        'model_update', 'needle_model.model_update_node', params={'max_frame_age': 10.0}
    )
    probe = ros_graph.probe()
    springs = probe.subscribe('/needle/model/springs', PoseArray, LATCHED)
    stiff = probe.subscribe('/needle/model/stiffness', Float64, LATCHED)
    markers = probe.subscribe('/needle/model/markers', MarkerArray, 10)
    diags = probe.subscribe('/diagnostics', DiagnosticArray, 50)
    base_pub = probe.publisher('/viper/needle_base_pose', PoseStamped, 1, wait_for_subscribers=1)
    tip_pub = probe.publisher('/needle/tracked/tip', PoseStamped, 1, wait_for_subscribers=1)
    shape_pub = probe.publisher('/needle/tracked/shape', PoseArray, 1, wait_for_subscribers=1)
    assert probe.wait_for(stiff, timeout=20.0).data == pytest.approx(1e4)

    ph = TruthPhysics(SCENE)
    p, R = start_base_pose(SCENE)
    # the base pose first, until the node shows it has one (it publishes its model on a
    # base pose while no frame is tracked): the first sample of a new publisher can be
    # lost while the node's side of the match is still being discovered (seen on CI:
    # frame 1 skipped with 'no base pose yet', and nothing published for it)
    n0 = len(stiff)
    for _ in range(100):
        base = PoseStamped()
        base.header.stamp, base.header.frame_id = probe.stamp(), 'world'
        fill_pose(base.pose, ph.model.p_base, ph.model.R_base)
        base_pub.publish(base)
        probe.spin_for(0.1)
        if len(stiff) > n0:
            break
    assert len(stiff) > n0, 'the node never published its state on a base pose'
    for k in range(1, 13):  # 12 mm in 1 mm frames
        ph.step(p + R[:, 2] * 1e-3 * k, R)
        pts = ph.inserted_points(2e-3)
        stamp = probe.stamp()
        base = PoseStamped()
        base.header.stamp, base.header.frame_id = stamp, 'world'
        fill_pose(base.pose, ph.model.p_base, ph.model.R_base)
        base_pub.publish(base)
        probe.spin_for(0.02)
        tip = PoseStamped()
        tip.header.stamp, tip.header.frame_id = stamp, 'world'
        fill_pose(tip.pose, *ph.tip_pose())
        shape = PoseArray()
        shape.header = tip.header
        for q in pts:
            pose = Pose()
            pose.position.x, pose.position.y, pose.position.z = (float(v) for v in q)
            pose.orientation.w = 1.0
            shape.poses.append(pose)
        n = len(stiff)
        tip_pub.publish(tip)
        shape_pub.publish(shape)
        # each frame is processed before the next (the node publishes its state per frame);
        # 30 s: a loaded 2-core CI machine, and a first solve that may load (or, after an
        # edit of kernels.py, compile) the numba kernels
        try:
            probe.wait_for(stiff, after=n, timeout=30.0)
        except AssertionError as e:
            seen = list(
                dict.fromkeys(s.message for _, m in diags.items for s in m.status if s.name == 'model_update')
            )
            raise AssertionError(
                f'frame {k}: {e}; model_update diagnostics seen: {seen}; node log:\n{node.log()[-3000:]}'
            ) from None
    msg = probe.wait_for(springs, lambda m: len(m.poses) >= 4, timeout=5.0)
    assert len(msg.poses) == int((ph.depth - 1.25e-3) // 2.5e-3) + 1
    assert probe.wait_for(markers, timeout=5.0).markers

    # a NaN tip: refused with a diagnostic, the node lives on
    bad = PoseStamped()
    bad.header.stamp, bad.header.frame_id = probe.stamp(), 'world'
    bad.pose.position.x = float('nan')
    n = len(diags)
    tip_pub.publish(bad)
    d = probe.wait_for(
        diags,
        lambda m: any(s.name == 'model_update' and 'not finite' in s.message for s in m.status),
        after=n,
        timeout=5.0,
    )
    assert d is not None and node.poll() is None
    assert node.stop() == 0, node.log()
    assert 'Traceback' not in node.log()
