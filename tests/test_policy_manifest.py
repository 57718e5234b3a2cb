"""core.policy.load_policy checks the manifest's `network` against what Policy.act runs (issue 14):
a wrong activation, input or output size, network type or an unknown key is a PolicyError naming
the file and the field. Tiny hand-made policies, no torch."""
import numpy as np
import pytest
import yaml

from etcc_agent.core.observation import OBS_LAYOUT
from etcc_agent.core.policy import PolicyError, load_policy, save_policy


def make(d, **network):
    rng = np.random.default_rng(0)
    sizes = [12, 8, 3]
    w = {}
    for i in range(len(sizes) - 1):
        w[f"W{i}"] = rng.normal(size=(sizes[i + 1], sizes[i])) * 0.1
        w[f"b{i}"] = np.zeros(sizes[i + 1])
    net = {"type": "mlp", "hidden": [8], "activation": "relu", "output_activation": "tanh",
           "inputs": 12, "outputs": 3}
    net.update(network)
    net = {k: v for k, v in net.items() if v is not None}
    save_policy(d, w, {"task": "rotation", "scheme": "ours",
                       "observation": {"layout": list(OBS_LAYOUT), "mean": [0.0] * 12,
                                       "std": [1.0] * 12, "clip": 10.0},
                       "action": {"layout": ["u_v", "u_w", "alpha"], "scale": [0.2, 2.0, 1.0]},
                       "network": net})
    return d


def test_a_good_manifest_loads(tmp_path):
    pol = load_policy(make(tmp_path / "p"))
    assert pol.act(np.zeros(12)).shape == (3,)


def test_an_older_manifest_without_inputs_and_activation_loads(tmp_path):
    load_policy(make(tmp_path / "p", inputs=None, outputs=None, activation=None,
                     output_activation=None, type=None))


@pytest.mark.parametrize("field, value, words", [
    ("activation", "tanh", ["network.activation", "'tanh'", "not supported"]),
    ("output_activation", "relu", ["network.output_activation", "'relu'"]),
    ("type", "cnn", ["network.type", "'cnn'"]),
    ("inputs", 10, ["network.inputs", "10", "observation layout", "(12)"]),
    ("inputs", "12", ["network.inputs", "expected an integer"]),
    ("outputs", 2, ["network.outputs", "2", "(3)"]),
    ("dropout", 0.1, ["network: unknown key", "dropout"]),
])
def test_a_network_that_act_does_not_run_is_refused(tmp_path, field, value, words):
    d = make(tmp_path / "p", **{field: value})
    with pytest.raises(PolicyError) as e:
        load_policy(d)
    msg = str(e.value)
    assert msg.startswith(str(d / "manifest.yaml") + ":"), msg
    for w in words:
        assert w in msg, (w, msg)


def test_the_shipped_manifests_pass():
    from pathlib import Path
    root = Path(__file__).resolve().parents[1] / "policies"
    dirs = [p.parent for p in root.glob("**/manifest.yaml")]
    assert dirs
    for d in dirs:
        man = yaml.safe_load((d / "manifest.yaml").read_text())
        # the layout's length: 12 inputs, 13 with the turn_latch memory (ego_trig_latch)
        assert man["network"]["inputs"] == len(man["observation"]["layout"]), d
        load_policy(d)
