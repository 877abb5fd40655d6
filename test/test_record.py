"""scripts/record.py on a live graph: a real rosbag2 bag that rosbags' AnyReader reads
back, message counts matching what a test subscriber received, closed on SIGINT and
SIGTERM, partly recoverable after SIGKILL (mcap), and an existing folder refused."""
import pathlib
import signal
import sys
import time

import pytest
from geometry_msgs.msg import PoseArray
from rosbags.highlevel import AnyReader
from sensor_msgs.msg import Image

from needle_model.common_node import SENSOR
from rosgraph import ros_graph  # noqa: F401  (fixture)

pytestmark = pytest.mark.filterwarnings('ignore:module .sre_:DeprecationWarning')
ROOT = pathlib.Path(__file__).resolve().parents[1]
RECORD = [sys.executable, str(ROOT / 'scripts' / 'record.py')]


def bag_counts(path):
    counts = {}
    with AnyReader([path]) as r:
        for con, _, raw in r.messages():
            counts[con.topic] = counts.get(con.topic, 0) + 1
            if con.topic == '/phantom/needle_truth' and counts[con.topic] == 1:
                assert r.deserialize(raw, con.msgtype).poses
    return counts


@pytest.mark.parametrize('storage, stop_signal', [('mcap', signal.SIGINT), ('sqlite3', signal.SIGTERM)])
def test_recorded_bag_reads_back_with_the_received_counts(ros_graph, tmp_path, storage, stop_signal):
    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node')
    probe = ros_graph.probe()
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    images = probe.subscribe('/stereo/left/image_raw', Image, SENSOR)
    probe.wait_for(truth, timeout=25.0)
    bag = tmp_path / 'bag'
    rec = ros_graph.start('recorder', [*RECORD, str(bag), '--storage', storage,
                                       '--topics', '/phantom/needle_truth', '/stereo/left/image_raw',
                                       '/needle/target'])
    # the recorder is on once it subscribes to both streams (start-up under load varies)
    probe.wait_until(lambda: probe.node.count_subscribers('/phantom/needle_truth') >= 2
                     and probe.node.count_subscribers('/stereo/left/image_raw') >= 2, 30.0,
                     'the recorder subscriptions')
    probe.spin_for(0.5)
    n_probe = len(truth)
    n_img = len(images)
    probe.spin_for(2.0)
    rec._signal(stop_signal)
    assert rec.wait(15.0) == 0, rec.log()
    got_truth = len(truth) - n_probe
    got_img = len(images) - n_img
    assert (bag / 'metadata.yaml').is_file()
    counts = bag_counts(bag)
    # the recorder saw everything the probe saw in the last 2 s (plus its start-up part)
    assert counts['/phantom/needle_truth'] >= 0.95 * got_truth
    assert counts['/stereo/left/image_raw'] >= 0.9 * got_img
    assert counts.get('/needle/target', 0) >= 1               # latched, recorded late
    assert phantom.stop() == 0


def test_an_existing_bag_folder_is_refused_and_untouched(tmp_path):
    import subprocess
    bag = tmp_path / 'bag'
    bag.mkdir()
    (bag / 'keep.txt').write_text('precious')
    run = subprocess.run([*RECORD, str(bag)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert 'exists' in run.stderr
    assert (bag / 'keep.txt').read_text() == 'precious'


def test_a_killed_mcap_recorder_leaves_its_flushed_chunks_readable(ros_graph, tmp_path):
    """SIGKILL: no metadata.yaml, but the mcap file holds every chunk written before
    (the recorder writes its pending chunk every --flush s): the mcap package's stream
    reader recovers the messages (README, 'Recovering a bag')."""
    mcap = pytest.importorskip('mcap.stream_reader')
    phantom = ros_graph.start_module('sim_phantom', 'sim_phantom.phantom_node')
    probe = ros_graph.probe()
    truth = probe.subscribe('/phantom/needle_truth', PoseArray, 100)
    probe.wait_for(truth, timeout=25.0)
    bag = tmp_path / 'bag'
    rec = ros_graph.start('recorder', [*RECORD, str(bag), '--topics', '/phantom/needle_truth',
                                       '--flush', '0.5'])
    probe.wait_until(lambda: probe.node.count_subscribers('/phantom/needle_truth') >= 2, 30.0,
                     'the recorder subscription')
    probe.spin_for(4.0)
    rec._signal(signal.SIGKILL)
    rec.wait(10.0)
    assert not (bag / 'metadata.yaml').exists()
    files = list(bag.glob('*.mcap'))
    assert files
    n = 0
    with open(files[0], 'rb') as f:
        try:
            for record in mcap.StreamReader(f, skip_magic=False).records:
                if type(record).__name__ == 'Message':
                    n += 1
        except Exception:          # the torn end of the file
            pass
    assert n >= 30                 # about 3 s at 30 Hz were flushed before the kill
    assert phantom.stop() == 0
