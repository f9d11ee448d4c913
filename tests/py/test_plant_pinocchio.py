"""The host's SCARA model (host/plant, through the scara_dynamics tool) against
an independent Pinocchio model of the same arm (controls.md §5, "How to
cross-check the SCARA of paper 001"): M(q), C(q,q') and C(q,q')q', g(q) and
the inverse dynamics at random states, with and without payload, I3, rotor
inertia and link scaling. Tolerance 1e-9 absolute (controls.md §5 step 2).
"""
import math

import numpy as np
import pytest

pin = pytest.importorskip(
    "pinocchio",
    reason="Pinocchio is not importable: install the PyPI package 'pin' into the project "
           "venv (it is listed in host/python/requirements.txt; `make setup`)")

TOL = 1e-9

# Table 2 / Table 3 of the paper as decoded in controls.md §1.2.3, §1.2.7.
# Deliberately retyped here, not read from the C++ code.
MASS = [15.067, 8.994, 3.0, 1.0]
LENGTH = [0.35, 0.30]
CENTROID = [0.175, 0.15]
INERTIA = [0.1538, 0.0674, 0.045, 0.0016]
GEAR = [100.0, 80.0, 200.0, 75.0]
ROTOR = [5.0031e-5, 1.3734e-5, 0.8829e-5, 0.2256e-5]
TINY = 1e-9  # inertia about horizontal axes: does not couple (all axes vertical)


def body(mass, com_x, izz):
    return pin.Inertia(mass, np.array([com_x, 0.0, 0.0]), np.diag([TINY, TINY, izz]))


def pinocchio_scara(payload=0.0, include_i3=False, rotor=True, link_scale=1.0):
    """RZ, RZ, prismatic along −z (d3 down), RZ (q4 in the sense of q1, q2)."""
    m = [x * link_scale for x in MASS]
    inertia = [x * link_scale for x in INERTIA]
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.81]), np.zeros(3))
    eye = np.eye(3)
    j1 = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "q1")
    model.appendBodyToJoint(j1, body(m[0], CENTROID[0], inertia[0]), pin.SE3.Identity())
    j2 = model.addJoint(j1, pin.JointModelRZ(), pin.SE3(eye, np.array([LENGTH[0], 0, 0])), "q2")
    model.appendBodyToJoint(j2, body(m[1], CENTROID[1], inertia[1]), pin.SE3.Identity())
    j3 = model.addJoint(j2, pin.JointModelPrismaticUnaligned(np.array([0.0, 0.0, -1.0])),
                        pin.SE3(eye, np.array([LENGTH[1], 0, 0])), "d3")
    model.appendBodyToJoint(j3, body(m[2], 0.0, inertia[2] if include_i3 else 0.0),
                            pin.SE3.Identity())
    j4 = model.addJoint(j3, pin.JointModelRZ(), pin.SE3.Identity(), "q4")
    model.appendBodyToJoint(j4, body(m[3] + payload, 0.0, inertia[3]), pin.SE3.Identity())
    if rotor:
        model.armature = np.array([n * n * j for n, j in zip(GEAR, ROTOR)])
    return model


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    q = np.column_stack([rng.uniform(-math.pi, math.pi, n), rng.uniform(-math.pi, math.pi, n),
                         rng.uniform(0.0, 0.2, n), rng.uniform(-math.pi, math.pi, n)])
    qd = rng.uniform(-3.0, 3.0, (n, 4)) * np.array([1.0, 1.0, 0.1, 1.0])
    qdd = rng.uniform(-10.0, 10.0, (n, 4))
    return q, qd, qdd


def parse_records(text):
    """scara_dynamics output: records of 'NAME numbers...' lines, blank-line separated."""
    records = []
    for block in text.strip().split("\n\n"):
        rec = {}
        for line in block.strip().splitlines():
            name, *values = line.split()
            rec[name] = np.array([float(v) for v in values])
        records.append(rec)
    return records


def cpp_model(run_tool, q, qd, qdd=None, *flags):
    rows = [np.concatenate([a, b] + ([] if qdd is None else [qdd[k]]))
            for k, (a, b) in enumerate(zip(q, qd))]
    stdin = "".join(" ".join(repr(float(x)) for x in row) + "\n" for row in rows)
    p = run_tool("scara_dynamics", "--matrix", *flags, stdin=stdin)
    assert p.returncode == 0, p.stderr
    records = parse_records(p.stdout)
    assert len(records) == len(rows)
    return records


CONFIGS = [
    pytest.param(dict(payload=0.0), [], id="no-payload"),
    pytest.param(dict(payload=3.0), ["--payload", "3"], id="3kg"),
    pytest.param(dict(payload=5.0), ["--payload", "5"], id="5kg"),
    pytest.param(dict(payload=10.0), ["--payload", "10"], id="10kg"),
    pytest.param(dict(payload=5.0, include_i3=True), ["--payload", "5", "--include-i3"], id="5kg-i3"),
    pytest.param(dict(payload=0.0, rotor=False), ["--no-rotor"], id="no-rotor"),
    pytest.param(dict(payload=5.0, link_scale=1.1), ["--payload", "5", "--link-scale", "1.1"],
                 id="5kg-links+10%"),
]


@pytest.mark.parametrize("config,flags", CONFIGS)
def test_matches_pinocchio_at_random_states(run_tool, config, flags):
    model = pinocchio_scara(**config)
    data = model.createData()
    q, qd, qdd = random_states(200, seed=len(flags) + int(10 * config["payload"]))
    records = cpp_model(run_tool, q, qd, qdd, "--no-friction", *flags)
    worst = {"M": 0.0, "C": 0.0, "Cqd": 0.0, "g": 0.0, "tau": 0.0}
    for k, rec in enumerate(records):
        M = pin.crba(model, data, q[k])
        M = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
        C = pin.computeCoriolisMatrix(model, data, q[k], qd[k])
        g = pin.computeGeneralizedGravity(model, data, q[k])
        nle = pin.nonLinearEffects(model, data, q[k], qd[k])  # C q' + g
        tau = pin.rnea(model, data, q[k], qd[k], qdd[k])
        worst["M"] = max(worst["M"], np.abs(rec["M"].reshape(4, 4) - M).max())
        worst["C"] = max(worst["C"], np.abs(rec["C"].reshape(4, 4) - C).max())
        worst["Cqd"] = max(worst["Cqd"], np.abs(rec["Cqd"] - (nle - g)).max())
        worst["g"] = max(worst["g"], np.abs(rec["g"] - g).max())
        worst["tau"] = max(worst["tau"], np.abs(rec["tau"] - tau).max())
    assert max(worst.values()) < TOL, worst


def test_unit_vector_of_controls_md(run_tool):
    """§1.2.3: q = (0.3, −1.2, 0.05, 0.7), q' = (1, −0.5, 0.2, 2), 5 kg."""
    p = run_tool("scara_dynamics", "--payload", "5", "--q", 0.3, -1.2, 0.05, 0.7,
                 "--qd", 1.0, -0.5, 0.2, 2.0)
    assert p.returncode == 0, p.stderr
    (rec,) = parse_records(p.stdout)
    np.testing.assert_allclose(rec["Cqd"], [-0.990654, -1.320872, 0, 0], rtol=1e-6, atol=5e-7)
    np.testing.assert_allclose(rec["g"], [0, 0, -88.29, 0], atol=1e-12)
    model = pinocchio_scara(payload=5.0)
    data = model.createData()
    q, qd = np.array([0.3, -1.2, 0.05, 0.7]), np.array([1.0, -0.5, 0.2, 2.0])
    cqd = pin.nonLinearEffects(model, data, q, qd) - pin.computeGeneralizedGravity(model, data, q)
    np.testing.assert_allclose(cqd, rec["Cqd"], atol=TOL)


def test_friction_enters_tau_only(run_tool):
    q, qd, qdd = random_states(5, seed=99)
    with_f = cpp_model(run_tool, q, qd, qdd)
    without = cpp_model(run_tool, q, qd, qdd, "--no-friction")
    f, k = np.array([1.0, 0.5, 5.0, 0.05]), np.array([0.5, 0.3, 2.0, 0.02])
    for j in range(5):
        expect = f * qd[j] + k * np.tanh(qd[j] / 1e-3)
        np.testing.assert_allclose(with_f[j]["tau"] - without[j]["tau"], expect, atol=1e-9)
        for name in ("M", "C", "Cqd", "g"):
            assert np.array_equal(with_f[j][name], without[j][name])


def test_help_and_bad_input(run_tool):
    p = run_tool("scara_dynamics", "--help")
    assert p.returncode == 0
    for word in ("--payload", "--include-i3", "--no-rotor", "--matrix", "Cqd", "row-major"):
        assert word in p.stdout
    p = run_tool("scara_dynamics", stdin="1 2 3\n")
    assert p.returncode == 2
    assert p.stderr.startswith("scara_dynamics: error: line 1")
    p = run_tool("scara_dynamics", stdin="0 0 0 0 0 0 0 x\n")
    assert p.returncode == 2
    p = run_tool("scara_dynamics", "--q", 0, 0, 0, 0)
    assert p.returncode == 2
    assert "--qd" in p.stderr
    p = run_tool("scara_dynamics", "--payload", "-1", "--q", 0, 0, 0, 0, "--qd", 0, 0, 0, 0)
    assert p.returncode == 2
    # the range c30lab allows, stated in figures a reader can use (not DBL_MAX's 309 digits)
    assert "--payload: Value -1 not in range 0.000000 to 50.000000" in p.stderr and len(p.stderr) < 120
    p = run_tool("scara_dynamics", "--link-scale", "3", "--q", 0, 0, 0, 0, "--qd", 0, 0, 0, 0)
    assert p.returncode == 2 and "0.500000 to 2.000000" in p.stderr
    p = run_tool("scara_dynamics", stdin="# comment\n\n0 0 0 0 0 0 0 0\n")
    assert p.returncode == 0
    assert len(parse_records(p.stdout)) == 1
