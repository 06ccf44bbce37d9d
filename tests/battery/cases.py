"""The cases of the bad-input battery (run_battery.py), as data: each family is a small generator
function that returns Case records. A case is a command line, the files it needs (written into
the case's own directory first), whether it runs against a pre-populated output directory, and
what must come out: the exit code (2 bad input, 1 the work failed) and texts stderr must hold.

Placeholders in arguments, file names and file contents: {dir} the case's directory, {out}
{dir}/out, {fixtures} the shared inputs (the hopper robot, the base scenario), {results} the
outputs of the setup's good runs, {src} the source tree.

Most cases start from one small, valid input and break one thing: the hopper robot
(models/hopper, 3 joints, 2.75 kg) and a 5-knot scenario on it that optimizes in milliseconds.
"""
import json
import os
import re

DIRECTORY = object()  # a file entry that is a directory instead
DELETE = object()     # a mutation that removes the key


class Raw:
    """A YAML token written as is (.nan, .inf, a 309-digit number, broken syntax)."""

    def __init__(self, text):
        self.text = text


class Case:
    def __init__(self, family, id, args, files=None, expect=2, contains=(), prepopulate=False, watch=(),
                 setup=None):
        self.family = family
        self.id = family + "/" + id
        self.args = list(args)
        self.files = dict(files or {})
        self.expect = expect
        self.contains = list(contains)
        self.prepopulate = prepopulate
        self.watch = list(watch)
        self.setup = setup
        self.timeout = None  # seconds before the case counts as a hang (default: the runner's)

    def expect_codes(self):
        return self.expect if isinstance(self.expect, tuple) else (self.expect,)

    def slug(self):
        text = re.sub(r"[^A-Za-z0-9_.=-]", "_", self.id)[:80]
        return "%s_%08x" % (text, abs(hash(self.id)) & 0xFFFFFFFF)


# ---------------------------------------------------------------------------------------------
# YAML text of Python values (flow style), with Raw tokens.

def y(v):
    if isinstance(v, Raw):
        return v.text
    if v is True:
        return "true"
    if v is False:
        return "false"
    if v is None:
        return "null"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(y(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(key_text(k) + ": " + y(x) for k, x in v.items()) + "}"
    raise TypeError(v)


def key_text(k):
    return k if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", str(k)) else json.dumps(str(k))


def document(d):
    """A top-level mapping, one key per line."""
    return "".join(key_text(k) + ": " + y(v) + "\n" for k, v in d.items())


def mutated(base, path, value):
    """A deep copy of `base` with the dotted `path` set to `value` (or removed: DELETE)."""
    d = json.loads(json.dumps(base))
    parts = path.split(".")
    node = d
    for p in parts[:-1]:
        if isinstance(node, list):
            node = node[int(p)]
        else:
            node = node.setdefault(p, {})
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    elif value is DELETE:
        node.pop(last, None)
    else:
        node[last] = value
    return d


# ---------------------------------------------------------------------------------------------
# The valid inputs the cases break.

HOPPER_JOINTS = {"HAA": (-0.6, 0.6), "HFE": (-1.6, 1.6), "KFE": (-2.6, 0.1)}

SCENARIO = {
    "name": "battery",
    "robot": "{fixtures}/robot/hopper.yaml",
    "horizon": 0.05,
    "dt": 0.01,
    "mu": 0.7,
    "costs": {
        "regularization": {"base_position": [0, 0, 10], "base_orientation": [10, 10, 10], "joint_position": 1,
                           "base_linear_velocity": [0.1, 0.1, 0.1], "base_angular_velocity": [0.1, 0.1, 0.1],
                           "joint_velocity": 0.01},
        "input": 0.001,
        "goal": {"base_displacement": [0.01, 0, 0], "weights": {"base_position": [100, 100, 100]}},
    },
    "solver": {"max_iterations": 1, "threads": 1},
    "mpc": {"update_period": 0.01, "plant_rate": 100, "duration": 0.05},
}

ROBOT = {
    "name": "hopper",
    "urdf": "{fixtures}/robot/hopper.urdf",
    "base": "base",
    "feet": [{"name": "foot", "link": "foot", "radius": 0.02}],
    "nominal": {"base_position": [0, 0, 0.451033024756], "joints": {"HAA": 0.0, "HFE": 0.5, "KFE": -1.0}},
    "effort_limit": {"HAA": 10, "HFE": 15, "KFE": 15},
    "velocity_limit": 20,
}


def source_text(ctx, rel):
    with open(os.path.join(ctx.source, rel), encoding="utf-8") as fh:
        return fh.read()


def fixture_files(ctx):
    return {
        "robot/hopper.yaml": document(ROBOT).replace("{fixtures}", ctx.fixtures),
        "robot/hopper.urdf": source_text(ctx, "models/hopper/hopper.urdf"),
        "scenario.yaml": document(SCENARIO).replace("{fixtures}", ctx.fixtures),
    }


def setup_commands(ctx):
    scenario = os.path.join(ctx.fixtures, "scenario.yaml")
    r = ctx.results
    return [
        ("opt", ["optimize", scenario, "--out", os.path.join(r, "opt"), "--quiet"]),
        ("track", ["track", os.path.join(r, "opt", "plan.json"), "--engine", "internal", "--out", os.path.join(r, "track"),
                   "--quiet"]),
        ("mpc", ["mpc", scenario, "--engine", "internal", "--out", os.path.join(r, "mpc"), "--quiet"]),
    ]


def result_json(ctx, run, name):
    with open(os.path.join(ctx.results, run, name), encoding="utf-8") as fh:
        return json.load(fh)


def urdf_edit(*pairs):
    """The hopper URDF with each (old, new) replaced once (old must be in it)."""
    def make(ctx):
        text = source_text(ctx, "models/hopper/hopper.urdf")
        for old, new in pairs:
            if old not in text:
                raise ValueError("not in hopper.urdf: " + old)
            text = text.replace(old, new, 1)
        return text
    return make


NINES_309 = "9" * 309          # past every integer type and past the largest double
TWO_TO_64 = "18446744073709551616"


# ---------------------------------------------------------------------------------------------
# Scenario keys (glissade optimize): one bad value per key, wrong types, missing keys.

def scenario_case(family, id, path, value, key, quiet=False, extra=(), contains=(), command="optimize", expect=2):
    text = document(mutated(SCENARIO, path, value)) if path else value
    args = [command, "{dir}/s.yaml", "--out", "{out}"] + list(extra)
    if command == "mpc":
        args += ["--engine", "internal"]
    if quiet:
        args.append("--quiet")
    return Case(family, id, args, {"s.yaml": text}, expect=expect,
                contains=["s.yaml: " + key + ":"] + list(contains) if key is not None else list(contains),
                prepopulate=True)


def scenario_key_cases():
    f = "scenario"
    c = []
    n = [0]

    def add(id, path, value, key, **kw):
        n[0] += 1
        c.append(scenario_case(f, id, path, value, key, quiet=n[0] % 2 == 0, **kw))

    # top level
    add("unknown-key", "speed", 3, "speed", contains=["unknown key"])
    add("unknown-key-typo", "horizn", 1.0, "horizn")
    add("name-list", "name", [], "name", contains=["a name"])
    add("name-mapping", "name", {"a": 1}, "name")
    add("robot-missing", "robot", DELETE, "robot", contains=["required key"])
    add("robot-list", "robot", ["a.yaml"], "robot")
    add("robot-mapping", "robot", {"file": "a.yaml"}, "robot")
    add("robot-null", "robot", None, "robot")
    for id, v in [("missing", DELETE), ("negative", -1), ("zero", 0), ("text", "long"), ("list", [1]),
                  ("nan", Raw(".nan")), ("inf", Raw(".inf")), ("minus-inf", Raw("-.inf")), ("1e308", 1e308),
                  ("1e9", 1e9), ("tiny", 1e-9), ("null", None), ("bool", True), ("309-digits", Raw(NINES_309)),
                  ("int-wrap", 42949673.96), ("mapping", {"s": 1})]:
        add("horizon-" + id, "horizon", v, "horizon")
    for id, v in [("zero", 0), ("negative", -0.01), ("big", 2), ("tiny", 1e-7), ("text", "fast"), ("nan", Raw(".nan")),
                  ("list", [0.01]), ("1e308", 1e308)]:
        add("dt-" + id, "dt", v, "dt")
    for id, v in [("zero", 0), ("negative", -1), ("big", 11), ("1e308", 1e308), ("nan", Raw(".nan")), ("text", "high"),
                  ("mapping", {"a": 1}), ("inf", Raw(".inf"))]:
        add("mu-" + id, "mu", v, "mu")
    # contact
    add("contact-list", "contact", [], "contact", contains=["a mapping"])
    add("contact-scalar", "contact", "stiff", "contact")
    add("contact-unknown", "contact.c4", 1, "contact.c4")
    for k, cases in {
        "c1": [("text", "x"), ("inf", Raw(".inf")), ("nan", Raw(".nan")), ("list", [8])],
        "c2": [("negative", -1), ("text", "sharp"), ("inf", Raw(".inf"))],
        "c3": [("zero", 0), ("negative", -5), ("nan", Raw(".nan"))],
        "drift_compensation": [("text", "maybe"), ("number", 2), ("list", [True])],
        "ground_height": [("nan", Raw(".nan")), ("text", "low"), ("list", [0, 0])],
        "friction": [("unknown", "exact"), ("case", "Coulomb"), ("list", ["coulomb"]), ("empty", "")],
    }.items():
        for id, v in cases:
            add("contact-%s-%s" % (k, id), "contact." + k, v, "contact." + k)
    add("contact-solver-list", "contact.solver", [], "contact.solver")
    add("contact-solver-unknown", "contact.solver.gap", 1, "contact.solver.gap")
    for id, v in [("zero", 0), ("big", 1), ("text", "x"), ("nan", Raw(".nan"))]:
        add("contact-solver-tolerance-" + id, "contact.solver.tolerance", v, "contact.solver.tolerance")
    for id, v in [("zero", 0), ("big", 1001), ("fraction", 1.5), ("2^64", Raw(TWO_TO_64)), ("negative", -3)]:
        add("contact-solver-iterations-" + id, "contact.solver.max_iterations", v, "contact.solver.max_iterations")
    for id, v in [("text", "yes please"), ("number", 3), ("list", [True])]:
        add("input-saturation-" + id, "input_saturation", v, "input_saturation")
    # initial state
    add("initial-state-scalar", "initial_state", "standing", "initial_state")
    add("initial-state-unknown", "initial_state.pose", 1, "initial_state.pose")
    add("initial-base-position-short", "initial_state.base_position", [1, 2], "initial_state.base_position")
    add("initial-base-position-long", "initial_state.base_position", [1, 2, 3, 4], "initial_state.base_position")
    add("initial-base-position-text", "initial_state.base_position", ["a", 0, 0], "initial_state.base_position[0]")
    add("initial-base-position-nan", "initial_state.base_position", [0, 0, Raw(".nan")], "initial_state.base_position[2]")
    add("initial-base-yaw-text", "initial_state.base_yaw", "north", "initial_state.base_yaw")
    add("initial-base-yaw-inf", "initial_state.base_yaw", Raw(".inf"), "initial_state.base_yaw")
    add("initial-base-pitch-text", "initial_state.base_pitch", "up", "initial_state.base_pitch")
    add("initial-base-pitch-nan", "initial_state.base_pitch", Raw(".nan"), "initial_state.base_pitch")
    add("initial-base-pitch-1e308", "initial_state.base_pitch", 1e308, "initial_state.base_pitch")
    add("initial-base-pitch-past-vertical", "initial_state.base_pitch", 91, "initial_state.base_pitch",
        contains=["[-90, 90]"])
    add("initial-joints-list", "initial_state.joints", [0, 0, 0], "initial_state.joints")
    add("initial-joints-unknown", "initial_state.joints", {"ELBOW": 0}, "initial_state.joints.ELBOW")
    add("initial-joints-fixed", "initial_state.joints", {"shank_to_foot": 0}, "initial_state.joints.shank_to_foot")
    add("initial-joints-nan", "initial_state.joints", {"HFE": Raw(".nan")}, "initial_state.joints.HFE")
    add("initial-joints-text", "initial_state.joints", {"HFE": "bent"}, "initial_state.joints.HFE")
    add("initial-linear-velocity-short", "initial_state.base_linear_velocity", [1], "initial_state.base_linear_velocity")
    add("initial-angular-velocity-text", "initial_state.base_angular_velocity", [0, "x", 0],
        "initial_state.base_angular_velocity[1]")
    add("initial-joint-velocities-unknown", "initial_state.joint_velocities", {"NOPE": 1},
        "initial_state.joint_velocities.NOPE")
    add("initial-joint-velocities-scalar", "initial_state.joint_velocities", 1, "initial_state.joint_velocities")
    for id, v in [("unknown", "random"), ("number", 5), ("list", ["zero"])]:
        add("initial-guess-" + id, "initial_guess", v, "initial_guess")
    for id, v in [("unknown", "ft"), ("number", 1), ("list", ["m"]), ("empty", "")]:
        add("length-unit-" + id, "length_unit", v, "length_unit")
    for id, v in [("unknown", "kg"), ("number", 1), ("list", ["robot"]), ("empty", "")]:
        add("weight-unit-" + id, "weight_unit", v, "weight_unit")
    # solver
    add("solver-list", "solver", [1], "solver")
    add("solver-unknown", "solver.step", 1, "solver.step")
    for k, cases in {
        "max_iterations": [("zero", 0), ("big", 100001), ("text", "many"), ("fraction", 1.5), ("309-digits", Raw(NINES_309))],
        "threads": [("negative", -1), ("big", 1025), ("10000", 10000), ("2^64", Raw(TWO_TO_64))],
        "cost_tolerance": [("negative", -1), ("big", 2), ("nan", Raw(".nan"))],
        "expected_decrease_tolerance": [("big", 2), ("text", "x")],
        "regularization_initial": [("negative", -1), ("inf", Raw(".inf"))],
        "regularization_min": [("zero", 0), ("negative", -1e-9)],
        "regularization_max": [("negative", -1), ("zero", 0)],
        "line_search_trials": [("zero", 0), ("big", 61)],
        "stationary_window": [("zero", 0), ("big", 100001), ("fraction", 2.5)],
        "stationary_tolerance": [("negative", -1e-7), ("big", 2), ("nan", Raw(".nan"))],
        "control_step_tolerance": [("negative", -1), ("inf", Raw(".inf")), ("text", "small")],
        "policy_regularization": [("negative", -1), ("huge", 1e7), ("text", "soft")],
    }.items():
        for id, v in cases:
            add("solver-%s-%s" % (k.replace("_", "-"), id), "solver." + k, v, "solver." + k)
    return c


def cost_cases():
    f = "costs"
    c = []
    n = [0]

    def add(id, path, value, key, **kw):
        n[0] += 1
        c.append(scenario_case(f, id, path, value, key, quiet=n[0] % 2 == 1, **kw))

    add("missing", "costs", DELETE, "costs", contains=["required key"])
    add("list", "costs", [], "costs")
    add("scalar", "costs", "cheap", "costs")
    add("unknown-term", "costs.speed", {"weight": 1}, "costs.speed", contains=["a registered cost term"])
    r = "costs.regularization"
    add("regularization-short", r + ".base_position", [1, 2], r + ".base_position")
    add("regularization-negative", r + ".base_position", [-1, 0, 0], r + ".base_position")
    add("regularization-nan", r + ".base_orientation", [Raw(".nan"), 0, 0], r + ".base_orientation[0]")
    add("regularization-unknown", r + ".base_height", 1, r + ".base_height")
    add("regularization-joint-negative", r + ".joint_position", -1, r + ".joint_position")
    add("regularization-joint-pattern", r + ".joint_position", {"XX_*": 1}, r + ".joint_position.XX_*")
    add("regularization-joint-star-negative", r + ".joint_position", {"*": -1}, r + ".joint_position.*")
    add("regularization-joint-list", r + ".joint_velocity", [1, 2, 3], r + ".joint_velocity")
    add("regularization-scalar", r, 5, r)
    add("input-negative", "costs.input", -1, "costs.input")
    add("input-text", "costs.input", "cheap", "costs.input")
    add("input-unknown-joint", "costs.input", {"NOPE": 1}, "costs.input.NOPE")
    add("input-inf", "costs.input", Raw(".inf"), "costs.input")
    g = "costs.goal"
    add("goal-displacement-short", g + ".base_displacement", [1], g + ".base_displacement")
    add("goal-yaw-text", g + ".base_yaw", "left", g + ".base_yaw")
    add("goal-unknown", g + ".speed", 1, g + ".speed")
    add("goal-weights-unknown", g + ".weights.height", [1], g + ".weights.height")
    add("goal-list", g, [1, 2], g)
    ref = {"windows": [[0, 0.02]], "joints": {"HFE": 0.6}, "weight": 1}
    rk = "costs.references"
    add("references-mapping", rk, ref, rk)
    add("references-window-order", rk, [dict(ref, windows=[[0.03, 0.01]])], rk + "[0].windows[0]", contains=["start < end"])
    add("references-windows-empty", rk, [dict(ref, windows=[])], rk + "[0].windows")
    add("references-window-short", rk, [dict(ref, windows=[[0]])], rk + "[0].windows[0]")
    add("references-window-nan", rk, [dict(ref, windows=[[Raw(".nan"), 1]])], rk + "[0].windows[0][0]")
    add("references-joint-unknown", rk, [dict(ref, joints={"KNEE": 1})], rk + "[0].joints.KNEE")
    add("references-weight-negative", rk, [dict(ref, weight=-1)], rk + "[0].weight")
    add("references-weight-missing", rk, [{"windows": [[0, 0.02]], "joints": {"HFE": 0.6}}], rk + "[0].weight")
    add("references-weight-without-joints", rk, [{"windows": [[0, 0.02]], "weight": 1}], rk + "[0].weight")
    add("references-no-weight", rk, [{"windows": [[0, 0.02]]}], rk + "[0]")
    add("references-windows-missing", rk, [{"joints": {"HFE": 0.6}, "weight": 1}], rk + "[0].windows")
    add("references-duplicate-name", rk, [dict(ref, name="a"), dict(ref, name="a")], rk + "[1]",
        contains=["a cost term name used once"])
    add("references-unknown-key", rk, [dict(ref, speed=1)], rk + "[0].speed")
    add("references-empty-list", rk, [], rk)
    fh = {"contact": "foot", "height": 0.05, "weight": 1, "windows": [[0, 0.02]]}
    fk = "costs.foot_heights"
    add("foot-heights-mapping", fk, fh, fk)
    add("foot-heights-unknown-contact", fk, [dict(fh, contact="XF")], fk + "[0].contact", contains=["no contact point 'XF'"])
    add("foot-heights-both-names", fk, [dict(fh, foot="foot")], fk + "[0].contact")
    add("foot-heights-height-missing", fk, [{"contact": "foot", "weight": 1}], fk + "[0].height")
    add("foot-heights-weight-negative", fk, [dict(fh, weight=-1)], fk + "[0].weight")
    add("foot-heights-height-text", fk, [dict(fh, height="high")], fk + "[0].height")
    jl = "costs.joint_limits"
    add("joint-limits-weight-negative", jl, {"weight": -1}, jl + ".weight")
    add("joint-limits-margin-negative", jl, {"weight": 1, "margin": -0.1}, jl + ".margin")
    add("joint-limits-weight-missing", jl, {"margin": 0.1}, jl + ".weight")
    add("joint-limits-unknown", jl, {"weight": 1, "soft": True}, jl + ".soft")
    tl = "costs.torque_limits"
    add("torque-limits-fraction-zero", tl, {"weight": 1, "fraction": 0}, tl + ".fraction")
    add("torque-limits-fraction-big", tl, {"weight": 1, "fraction": 2}, tl + ".fraction")
    add("torque-limits-weight-text", tl, {"weight": "x"}, tl + ".weight")
    bv = {"linear": [0.1, 0, 0], "weights": {"linear": [1, 1, 1]}}
    bk = "costs.base_velocity"
    add("base-velocity-linear-short", bk, [dict(bv, linear=[1, 0])], bk + "[0].linear")
    add("base-velocity-weights-missing", bk, [{"linear": [0.1, 0, 0]}], bk + "[0].weights")
    add("base-velocity-weights-zero", bk, [dict(bv, weights={"linear": [0, 0, 0]})], bk + "[0].weights")
    add("base-velocity-weights-negative", bk, [dict(bv, weights={"angular": [0, 0, -1]})], bk + "[0].weights")
    add("base-velocity-window-order", bk, [dict(bv, windows=[[1, 0]])], bk + "[0].windows[0]")
    fc = {"clearance": 0.05, "weight": 1, "contacts": ["foot"]}
    ck = "costs.foot_clearance"
    add("foot-clearance-zero", ck, dict(fc, clearance=0), ck + ".clearance")
    add("foot-clearance-unknown-contact", ck, dict(fc, contacts=["foot", "XF"]), ck + ".contacts[1]")
    add("foot-clearance-contacts-empty", ck, dict(fc, contacts=[]), ck + ".contacts")
    add("foot-clearance-weight-negative", ck, dict(fc, weight=-1), ck + ".weight")
    fp = "costs.friction_power"
    add("friction-power-weight-missing", fp, {"contacts": ["foot"]}, fp + ".weight")
    add("friction-power-weight-negative", fp, {"weight": -1}, fp + ".weight")
    add("friction-power-unknown-contact", fp, {"weight": 1, "contacts": ["XF"]}, fp + ".contacts[0]")
    add("friction-power-unknown-key", fp, {"weight": 1, "clearance": 0.05}, fp + ".clearance")
    return c


def mpc_key_cases():
    f = "mpc"
    c = []
    n = [0]

    def add(id, path, value, key, **kw):
        n[0] += 1
        c.append(scenario_case(f, id, path, value, key, quiet=n[0] % 2 == 0, command="mpc", **kw))

    add("section-list", "mpc", [1], "mpc")
    add("unknown", "mpc.horizon", 1, "mpc.horizon")
    for id, v, key in [("zero", 0, "mpc.update_period"), ("negative", -1, "mpc.update_period"),
                       ("1e10", 1e10, "mpc.update_period"), ("not-dt-multiple", 0.015, "mpc.update_period"),
                       ("not-plant-multiple", 0.003, "mpc.update_period"), ("text", "often", "mpc.update_period")]:
        add("update-period-" + id, "mpc.update_period", v, key)
    for id, v in [("zero", 0), ("1e6", 1e6), ("nan", Raw(".nan")), ("negative", -100)]:
        add("plant-rate-" + id, "mpc.plant_rate", v, "mpc.plant_rate")
    for id, v in [("zero", 0), ("101", 101), ("fraction", 1.5), ("text", "twice")]:
        add("iterations-per-update-" + id, "mpc.iterations_per_update", v, "mpc.iterations_per_update")
    for id, v in [("negative", -0.01), ("11", 11), ("text", "late"), ("nan", Raw(".nan"))]:
        add("delay-" + id, "mpc.delay", v, "mpc.delay")
    for id, v in [("zero", 0), ("1e7", 1e7), ("hour-plus", 4000), ("text", "long"), ("inf", Raw(".inf"))]:
        add("duration-" + id, "mpc.duration", v, "mpc.duration")
    add("ticks", "mpc", {"update_period": 0.01, "plant_rate": 100000, "duration": 1000}, "mpc.duration",
        contains=["control ticks"])
    d = {"force": [0, 10, 0], "start": 0.01, "duration": 0.02}
    dk = "mpc.disturbances"
    add("disturbances-mapping", dk, d, dk)
    add("disturbance-force-short", dk, [dict(d, force=[1, 2])], dk + "[0].force")
    add("disturbance-force-missing", dk, [{"start": 0, "duration": 1}], dk + "[0].force")
    add("disturbance-force-nan", dk, [dict(d, force=[0, Raw(".nan"), 0])], dk + "[0].force[1]")
    add("disturbance-start-negative", dk, [dict(d, start=-1)], dk + "[0].start")
    add("disturbance-duration-zero", dk, [dict(d, duration=0)], dk + "[0].duration")
    add("disturbance-unknown", dk, [dict(d, torque=[0, 0, 1])], dk + "[0].torque")
    add("disturbance-scalar-entry", dk, [5], dk + "[0]")
    return c


# ---------------------------------------------------------------------------------------------
# Values that pass a type check but are absurd: the parser must still refuse them, naming the key.

def absurd_cases():
    f = "absurd"
    c = []
    n = [0]

    def scen(id, path, value, key, command="optimize", **kw):
        n[0] += 1
        c.append(scenario_case(f, id, path, value, key, quiet=n[0] % 2 == 0, command=command, **kw))

    scen("regularization-min-above-max", "solver", {"regularization_min": 10, "regularization_max": 1},
         "solver.regularization_max")
    scen("regularization-min-above-default-max", "solver.regularization_min", 1e10, "solver.regularization_min")
    scen("regularization-initial-above-max", "solver.regularization_initial", 1e12, "solver.regularization_initial")
    scen("regularization-initial-above-given-max", "solver", {"regularization_initial": 10, "regularization_max": 1},
         "solver.regularization_initial")
    scen("regularization-max-1e308", "solver.regularization_max", 1e308, "solver.regularization_max")
    scen("initial-base-yaw-1e308", "initial_state.base_yaw", 1e308, "initial_state.base_yaw")
    scen("initial-base-yaw-1e6", "initial_state.base_yaw", 1e6, "initial_state.base_yaw")
    scen("initial-base-position-1e308", "initial_state.base_position", [1e308, 0, 0.45], "initial_state.base_position[0]")
    scen("initial-base-height-minus-1e9", "initial_state.base_position", [0, 0, -1e9], "initial_state.base_position[2]")
    scen("initial-joint-1e308", "initial_state.joints", {"HFE": 1e308}, "initial_state.joints.HFE")
    scen("initial-joint-outside", "initial_state.joints", {"HFE": 5.0}, "initial_state.joints.HFE",
         contains=["joint limits"])
    scen("initial-joint-just-outside", "initial_state.joints", {"KFE": 0.11}, "initial_state.joints.KFE",
         contains=["joint limits"])
    scen("initial-joint-below", "initial_state.joints", {"HAA": -3.0}, "initial_state.joints.HAA")
    scen("initial-joint-velocity-1e308", "initial_state.joint_velocities", {"KFE": 1e308},
         "initial_state.joint_velocities.KFE")
    scen("initial-joint-velocity-past-limit", "initial_state.joint_velocities", {"KFE": 1000},
         "initial_state.joint_velocities.KFE")
    scen("initial-linear-velocity-1e308", "initial_state.base_linear_velocity", [1e308, 0, 0],
         "initial_state.base_linear_velocity[0]")
    scen("initial-angular-velocity-1e300", "initial_state.base_angular_velocity", [0, 0, 1e300],
         "initial_state.base_angular_velocity[2]")
    scen("contact-c1-1e308", "contact.c1", 1e308, "contact.c1")
    scen("contact-c1-minus-1e308", "contact.c1", -1e308, "contact.c1")
    scen("contact-c1-1000", "contact.c1", 1000, "contact.c1")
    scen("contact-c2-1e308", "contact.c2", 1e308, "contact.c2")
    scen("contact-c3-1e308", "contact.c3", 1e308, "contact.c3")
    scen("contact-c3-1e-300", "contact.c3", 1e-300, "contact.c3")
    scen("ground-height-1e308", "contact.ground_height", 1e308, "contact.ground_height")
    scen("ground-height-minus-1e300", "contact.ground_height", -1e300, "contact.ground_height")
    scen("goal-base-yaw-1e308", "costs.goal.base_yaw", 1e308, "costs.goal.base_yaw")
    scen("goal-displacement-1e308", "costs.goal.base_displacement", [1e308, 0, 0], "costs.goal.base_displacement[0]")
    scen("goal-weight-1e308", "costs.goal.weights.base_position", [1e308, 1, 1], "costs.goal.weights.base_position[0]")
    scen("input-weight-1e308", "costs.input", 1e308, "costs.input")
    scen("regularization-weight-1e300", "costs.regularization.joint_position", 1e300, "costs.regularization.joint_position")
    scen("reference-joint-1e308", "costs.references", [{"windows": [[0, 0.02]], "joints": {"HFE": 1e308}, "weight": 1}],
         "costs.references[0].joints.HFE")
    scen("foot-height-1e308", "costs.foot_heights", [{"contact": "foot", "height": 1e308, "weight": 1}],
         "costs.foot_heights[0].height")
    scen("window-1e308", "costs.references", [{"windows": [[0, 1e308]], "joints": {"HFE": 0.5}, "weight": 1}],
         "costs.references[0].windows[0][1]")
    scen("name-1MB", "name", "x" * 1000000, "name")
    scen("name-control-characters", "name", "a\u0007b\u001bc", "name")
    # mpc pushes: a 1e30 N push, a push longer than any run, starting after any run's end
    d = {"start": 0.01, "duration": 0.02}
    scen("push-1e30", "mpc.disturbances", [dict(d, force=[1e30, 0, 0])], "mpc.disturbances[0].force[0]", command="mpc")
    scen("push-1e308", "mpc.disturbances", [dict(d, force=[0, 0, -1e308])], "mpc.disturbances[0].force[2]", command="mpc")
    scen("push-1e5", "mpc.disturbances", [dict(d, force=[0, 1e5, 0])], "mpc.disturbances[0].force", command="mpc",
         contains=["weight"])
    scen("push-start-1e308", "mpc.disturbances", [{"force": [0, 10, 0], "start": 1e308, "duration": 1}],
         "mpc.disturbances[0].start", command="mpc")
    scen("push-duration-1e308", "mpc.disturbances", [{"force": [0, 10, 0], "start": 0, "duration": 1e308}],
         "mpc.disturbances[0].duration", command="mpc")
    # robot files that parse but describe no usable robot (check-model loads them)
    for id, robot, key in [
        ("every-joint-locked", dict(mutated(ROBOT, "locked_joints", {"HAA": 0, "HFE": 0.5, "KFE": -1.0}),
                                    nominal={"base_position": [0, 0, 0.45], "joints": {}}), "locked_joints"),
        ("foot-radius-1e300", mutated(ROBOT, "feet.0.radius", 1e300), "feet[0].radius"),
        ("foot-radius-100m", mutated(ROBOT, "feet.0.radius", 100.0), "feet[0].radius"),
        ("foot-offset-1e308", mutated(ROBOT, "feet.0.offset", [0, 0, 1e308]), "feet[0].offset[2]"),
        ("nominal-base-1e308", mutated(ROBOT, "nominal.base_position", [0, 0, 1e308]), "nominal.base_position[2]"),
        ("effort-limit-1e308", mutated(ROBOT, "effort_limit", 1e308), "effort_limit"),
        ("velocity-limit-1e300", mutated(ROBOT, "velocity_limit", {"HAA": 20, "HFE": 20, "KFE": 1e300}), "velocity_limit.KFE"),
    ]:
        c.append(Case(f, id, ["check-model", "{dir}/r.yaml", "--samples", "1"], {"r.yaml": document(robot)},
                      contains=["r.yaml: " + key + ":"]))
    robot_urdf = document(mutated(ROBOT, "urdf", "u.urdf"))
    for id, edit, element in [
        ("link-mass-1e308", urdf_edit(('<mass value="0.4"/>', '<mass value="1e308"/>')), "link 'thigh'"),
        ("base-mass-1e300", urdf_edit(('<mass value="2.0"/>', '<mass value="1e300"/>')), "link 'base'"),
        ("link-mass-1e-300", urdf_edit(('<mass value="0.15"/>', '<mass value="1e-300"/>')), "link 'shank'"),
        ("inertia-1e308", urdf_edit(('ixx="0.00137333"', 'ixx="1e308"')), "link 'thigh'"),
        ("joint-origin-1e308", urdf_edit(('<origin xyz="0 0 -0.2" rpy="0 0 0"/>\n    <axis', '<origin xyz="0 0 -1e308" rpy="0 0 0"/>\n    <axis')),
         "joint 'KFE'"),
        ("inertial-origin-1e300", urdf_edit(('<origin xyz="0 0 -0.08" rpy="0 0 0"/>', '<origin xyz="1e300 0 -0.08" rpy="0 0 0"/>')),
         "link 'thigh'"),
    ]:
        c.append(Case(f, id, ["check-model", "{dir}/r.yaml", "--samples", "1"], {"r.yaml": robot_urdf, "u.urdf": edit},
                      contains=["u.urdf: " + element + ":"]))
    # a plan whose time step is absurd
    c.append(plan_case(f, "plan-dt-1e308", lambda p: p.update(dt=1e308), "dt"))
    # gains that overflow any torque
    c.append(gains_case(f, "gains-kp-1e308", "kp: 1e308\n", "kp"))
    return c


# ---------------------------------------------------------------------------------------------
# Broken YAML syntax and structure, in scenarios, robot files and gains files.

def yaml_texts():
    laughs = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 25):
        laughs.append("a%d: &a%d [%s]" % (i, i, ", ".join(["*a%d" % (i - 1)] * 10)))
    return [
        ("unclosed-bracket", "horizon: [1\n", ""),
        ("unclosed-brace", "costs: {input: 1\n", ""),
        ("unclosed-quote", "name: \"battery\nhorizon: 1\n", ""),
        ("tab-indent", "costs:\n\tinput: 1\n", ""),
        ("bad-indent", "costs:\n  input: 1\n bad: 2\n", ""),
        ("colon-soup", ": : :\n", ""),
        ("undefined-alias", "horizon: *nowhere\n", ""),
        ("top-level-list", "- horizon\n- 1\n", "top level"),
        ("top-level-scalar", "just text\n", "top level"),
        ("empty-file", "", "top level"),
        ("only-comments", "# nothing here\n", "top level"),
        ("nul-bytes", b"horizon: 1\x00\x00\x00\n", ""),
        ("binary-garbage", bytes(range(256)) * 4, ""),
        ("invalid-utf8", b"name: \xff\xfe\xfa\nhorizon: 1\n", ""),
        ("deep-lists", "horizon: " + "[" * 100000 + "]" * 100000 + "\n", ""),
        ("deep-maps", "horizon: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n", ""),
        ("deep-block", "".join("  " * i + "k%d:\n" % i for i in range(3000)), ""),
        ("billion-laughs", "\n".join(laughs) + "\nhorizon: *a24\n", ""),
        ("self-alias", "horizon: &x [*x]\n", ""),
        ("complex-key", "? [horizon]\n: 1\n", ""),
        ("duplicate-key", "horizon: 1\nhorizon: 2\n", "duplicate key"),
        ("huge-list", "horizon: [" + ", ".join(["1"] * 200000) + "]\n", ""),
        ("long-line", "name: " + "x" * 3000000 + "\nhorizon: [\n", ""),
        ("directive-junk", "%YAML 9.9\n%TAG ! !\n--- {horizon: 1\n", ""),
    ]


def yaml_syntax_cases():
    f = "yaml-syntax"
    c = []
    for i, (id, text, contains) in enumerate(yaml_texts()):
        extra = ["--quiet"] if i % 2 else []
        c.append(Case(f, "scenario-" + id, ["optimize", "{dir}/s.yaml", "--out", "{out}"] + extra, {"s.yaml": text},
                      contains=["s.yaml"] + ([contains] if contains else []), prepopulate=True))
    for id, text, contains in yaml_texts()[:12]:
        c.append(Case(f, "robot-" + id, ["check-model", "{dir}/r.yaml", "--samples", "1"], {"r.yaml": text},
                      contains=["r.yaml"]))
    for id, text, contains in yaml_texts()[:8] + yaml_texts()[14:16]:
        c.append(gains_case(f, "gains-" + id, text, None, contains=["g.yaml"]))
    return c


# ---------------------------------------------------------------------------------------------
# Robot YAML keys (check-model, which loads the robot first).

def robot_case(family, id, robot, key, contains=(), command=None):
    args = command or ["check-model", "{dir}/r.yaml", "--samples", "1"]
    text = robot if isinstance(robot, (str, bytes)) else document(robot)
    return Case(family, id, args, {"r.yaml": text}, contains=(["r.yaml: " + key + ":"] if key is not None else []) + list(contains))


def robot_key_cases():
    f = "robot"
    c = []

    def add(id, path, value, key, **kw):
        c.append(robot_case(f, id, mutated(ROBOT, path, value), key, **kw))

    for k in ["name", "urdf", "base", "nominal", "effort_limit", "velocity_limit"]:
        add("missing-" + k.replace("_", "-"), k, DELETE, k, contains=["required key"])
    add("missing-feet-and-contacts", "feet", DELETE, "feet")
    add("unknown-key", "mass", 30, "mass")
    add("name-list", "name", ["hopper"], "name")
    add("name-too-long", "name", "h" * 100000, "name")
    add("urdf-missing-file", "urdf", "nowhere.urdf", "urdf", contains=["cannot read"])
    add("urdf-directory", "urdf", "{dir}", "urdf")
    add("urdf-list", "urdf", ["a.urdf"], "urdf")
    add("urdf-empty", "urdf", "", "urdf")
    add("base-unknown", "base", "torso", "base", contains=["no link named 'torso'"])
    add("base-not-root", "base", "thigh", "base", contains=["the root link"])
    add("base-list", "base", ["base"], "base")
    add("feet-mapping", "feet", {"name": "foot"}, "feet")
    add("feet-empty", "feet", [], "feet")
    add("feet-scalar-entry", "feet", [5], "feet[0]")
    foot = ROBOT["feet"][0]
    add("foot-name-missing", "feet", [{"link": "foot", "radius": 0.02}], "feet[0].name")
    add("foot-link-missing", "feet", [{"name": "foot", "radius": 0.02}], "feet[0].link")
    add("foot-radius-missing", "feet", [{"name": "foot", "link": "foot"}], "feet[0].radius")
    add("foot-unknown-key", "feet", [dict(foot, friction=1)], "feet[0].friction")
    add("foot-duplicate-name", "feet", [foot, dict(foot, link="shank")], "feet[1].name", contains=["used twice"])
    add("foot-link-unknown", "feet", [dict(foot, link="claw")], "feet[0].link", contains=["no link named 'claw'"])
    add("foot-radius-negative", "feet", [dict(foot, radius=-0.01)], "feet[0].radius")
    add("foot-radius-text", "feet", [dict(foot, radius="big")], "feet[0].radius")
    add("foot-radius-nan", "feet", [dict(foot, radius=Raw(".nan"))], "feet[0].radius")
    add("foot-offset-short", "feet", [dict(foot, offset=[0, 0])], "feet[0].offset")
    add("foot-offset-text", "feet", [dict(foot, offset="below")], "feet[0].offset")
    add("contacts-duplicate-of-foot", "contacts", [dict(foot, link="shank")], "contacts[0].name")
    add("contacts-empty", "contacts", [], "contacts")
    add("contacts-radius-inf", "contacts", [{"name": "knee", "link": "shank", "radius": Raw(".inf")}], "contacts[0].radius")
    add("nominal-list", "nominal", [0, 0, 0.45], "nominal")
    add("nominal-unknown", "nominal.height", 0.45, "nominal.height")
    add("nominal-base-position-short", "nominal.base_position", [0, 0], "nominal.base_position")
    add("nominal-base-position-missing", "nominal.base_position", DELETE, "nominal.base_position")
    add("nominal-orientation-long", "nominal.base_orientation", [0, 0, 0, 2], "nominal.base_orientation",
        contains=["a unit quaternion"])
    add("nominal-orientation-zero", "nominal.base_orientation", [0, 0, 0, 0], "nominal.base_orientation")
    add("nominal-orientation-nan", "nominal.base_orientation", [Raw(".nan"), 0, 0, 1], "nominal.base_orientation[0]")
    add("nominal-joints-missing-one", "nominal.joints", {"HAA": 0, "HFE": 0.5}, "nominal.joints.KFE", contains=["missing"])
    add("nominal-joints-unknown", "nominal.joints", {"HAA": 0, "HFE": 0.5, "KFE": -1, "ELBOW": 0}, "nominal.joints.ELBOW")
    add("nominal-joints-fixed", "nominal.joints", {"HAA": 0, "HFE": 0.5, "KFE": -1, "shank_to_foot": 0},
        "nominal.joints.shank_to_foot", contains=["fixed joint"])
    add("nominal-joint-outside", "nominal.joints", {"HAA": 0, "HFE": 5, "KFE": -1}, "nominal.joints.HFE",
        contains=["joint limits"])
    add("nominal-joint-1e308", "nominal.joints", {"HAA": 0, "HFE": 0.5, "KFE": 1e308}, "nominal.joints.KFE")
    add("nominal-joint-nan", "nominal.joints", {"HAA": Raw(".nan"), "HFE": 0.5, "KFE": -1}, "nominal.joints.HAA")
    add("nominal-joints-list", "nominal.joints", [0, 0.5, -1], "nominal.joints")
    for id, v, key in [("zero", 0, "effort_limit"), ("negative", -1, "effort_limit"), ("text", "strong", "effort_limit"),
                       ("list", [10, 15, 15], "effort_limit"), ("missing-joint", {"HAA": 1, "HFE": 1}, "effort_limit.KFE"),
                       ("unknown-joint", {"HAA": 1, "HFE": 1, "KFE": 1, "NOPE": 1}, "effort_limit.NOPE"),
                       ("inf", Raw(".inf"), "effort_limit")]:
        add("effort-limit-" + id, "effort_limit", v, key)
    for id, v, key in [("zero", 0, "velocity_limit"), ("negative-joint", {"HAA": 1, "HFE": 1, "KFE": -1}, "velocity_limit.KFE"),
                       ("null", None, "velocity_limit")]:
        add("velocity-limit-" + id, "velocity_limit", v, key)
    add("locked-unknown", "locked_joints", {"ELBOW": 0}, "locked_joints.ELBOW")
    add("locked-fixed", "locked_joints", {"shank_to_foot": 0}, "locked_joints.shank_to_foot")
    add("locked-outside", "locked_joints", {"HAA": 2}, "locked_joints.HAA", contains=["joint limits"])
    add("locked-list", "locked_joints", ["HAA"], "locked_joints")
    add("locked-text", "locked_joints", {"HAA": "tight"}, "locked_joints.HAA")
    add("locked-but-in-nominal", "locked_joints", {"HAA": 0}, "nominal.joints.HAA", contains=["is locked"])
    c.append(robot_case(f, "duplicate-key", document(ROBOT) + "name: again\n", "name", contains=["duplicate key"]))
    # the robot through the other commands that load one
    c.append(robot_case(f, "via-optimize", mutated(ROBOT, "feet.0.radius", -1), "feet[0].radius",
                        command=["optimize", "{dir}/s.yaml", "--out", "{out}", "--quiet"]))
    c[-1].files["s.yaml"] = document(mutated(SCENARIO, "robot", "r.yaml"))
    c[-1].prepopulate = True
    c.append(robot_case(f, "via-bench", mutated(ROBOT, "base", "torso"), "base",
                        command=["bench", "--robot", "{dir}/r.yaml", "--horizons", "0.01", "--threads", "1", "--iterations", "1"]))
    c.append(robot_case(f, "via-track", mutated(ROBOT, "velocity_limit", -1), "velocity_limit",
                        command=["track", "{results}/opt/plan.json", "--engine", "internal", "--robot", "{dir}/r.yaml",
                                 "--out", "{out}"]))
    c[-1].prepopulate = True
    c.append(robot_case(f, "via-mpc", mutated(ROBOT, "nominal.joints.HFE", 9), "nominal.joints.HFE",
                        command=["mpc", "{dir}/s.yaml", "--engine", "internal", "--out", "{out}", "--quiet"]))
    c[-1].files["s.yaml"] = document(mutated(SCENARIO, "robot", "r.yaml"))
    c[-1].prepopulate = True
    return c


# ---------------------------------------------------------------------------------------------
# URDF documents: syntax, semantics and graphs that are not a tree.

def link(name, mass=1.0):
    return ('<link name="%s"><inertial><mass value="%g"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" '
            'izz="0.01"/></inertial></link>\n' % (name, mass))


def joint(name, parent, child, type="revolute"):
    return ('<joint name="%s" type="%s"><parent link="%s"/><child link="%s"/><axis xyz="0 1 0"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n' % (name, type, parent, child))


def urdf_cases():
    f = "urdf"
    c = []
    robot_yaml = document(mutated(ROBOT, "urdf", "u.urdf"))
    # a robot of two links (base, arm) for the graph cases
    arm_yaml = document({"name": "arm", "urdf": "u.urdf", "base": "base",
                         "feet": [{"name": "tip", "link": "arm", "radius": 0.01}],
                         "nominal": {"base_position": [0, 0, 1], "joints": {"j": 0.0}},
                         "effort_limit": 1, "velocity_limit": 1})

    def add(id, urdf, element, contains=(), yaml=robot_yaml):
        c.append(Case(f, id, ["check-model", "{dir}/r.yaml", "--samples", "1"], {"r.yaml": yaml, "u.urdf": urdf},
                      contains=["u.urdf: " + (element + ": " if element else "")] + list(contains)))

    def robot(body):
        return '<?xml version="1.0"?>\n<robot name="arm">\n' + body + "</robot>\n"

    # XML syntax
    for id, text in [
        ("empty", ""), ("no-root", "<?xml version=\"1.0\"?>\n<!-- nothing -->\n"), ("unclosed-root", "<robot name=\"x\">"),
        ("mismatched-tag", "<robot name=\"x\"><link name=\"a\"></joint></robot>"),
        ("two-roots", "<robot name=\"x\"></robot><robot name=\"y\"></robot>"),
        ("text-after-root", "<robot name=\"x\"></robot>trailing"),
        ("unquoted-attribute", "<robot name=x></robot>"),
        ("duplicate-attribute", "<robot name=\"x\" name=\"y\"></robot>"),
        ("unknown-entity", "<robot name=\"&nope;\"></robot>"),
        ("huge-char-reference", "<robot name=\"&#x110000;\"></robot>"),
        ("unterminated-comment", "<robot name=\"x\"><!-- never ends</robot>"),
        ("doctype-subset", "<!DOCTYPE r [<!ENTITY a \"aaaa\"><!ENTITY b \"&a;&a;&a;\">]><robot name=\"&b;\"></robot>"),
        ("deep-nesting", "<robot name=\"x\">" + "<a>" * 100000 + "</a>" * 100000 + "</robot>"),
        ("binary", bytes(range(256))),
        ("lt-in-attribute", "<robot name=\"a<b\"></robot>"),
    ]:
        add("xml-" + id, text, "", contains=["well-formed XML"] if id not in ("no-root",) else [])
    add("root-not-robot", "<?xml version=\"1.0\"?><model name=\"x\"/>", "", contains=["<robot>"])
    # elements and numbers
    hop = urdf_edit
    add("link-no-name", hop(('<link name="hip">', '<link>')), "")
    add("link-duplicate", hop(('<link name="hip">', '<link name="base">')), "link 'base'", contains=["unique link name"])
    add("mass-missing", hop(('<mass value="0.2"/>', '')), "link 'hip'")
    add("mass-text", hop(('<mass value="0.2"/>', '<mass value="heavy"/>')), "link 'hip'")
    add("mass-negative", hop(('<mass value="0.2"/>', '<mass value="-0.2"/>')), "link 'hip'")
    add("mass-nan", hop(('<mass value="0.2"/>', '<mass value="nan"/>')), "link 'hip'")
    add("mass-zero-moving-body", hop(('<mass value="0.15"/>', '<mass value="0"/>'),
                                     ('ixx="0.000508438" ixy="0" ixz="0" iyy="0.000508438" iyz="0" izz="0.000016875"',
                                      'ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"')), "link 'shank'")
    add("inertia-attribute-missing", hop(('ixx="0.000105" ', '')), "link 'hip'")
    add("inertia-indefinite", hop(('ixx="0.000105"', 'ixx="-1"')), "link 'hip'")
    add("inertia-text", hop(('iyy="0.00009"', 'iyy="big"')), "link 'hip'")
    add("origin-two-numbers", hop(('<origin xyz="0 0 -0.015" rpy="0 0 0"/>', '<origin xyz="0 -0.015" rpy="0 0 0"/>')), "link 'hip'")
    add("origin-four-numbers", hop(('<origin xyz="0 0 -0.015" rpy="0 0 0"/>', '<origin xyz="0 0 -0.015 1" rpy="0 0 0"/>')), "link 'hip'")
    add("rpy-nan", hop(('<origin xyz="0 0 -0.015" rpy="0 0 0"/>', '<origin xyz="0 0 -0.015" rpy="nan 0 0"/>')), "link 'hip'")
    add("joint-no-name", hop(('<joint name="HAA" type="revolute">', '<joint type="revolute">')), "")
    add("joint-no-type", hop(('<joint name="HAA" type="revolute">', '<joint name="HAA">')), "joint 'HAA'")
    add("joint-type-ball", hop(('<joint name="HAA" type="revolute">', '<joint name="HAA" type="ball">')), "joint 'HAA'",
        contains=["got 'ball'"])
    add("joint-floating", hop(('<joint name="HAA" type="revolute">', '<joint name="HAA" type="floating">')), "joint 'HAA'")
    add("joint-planar", hop(('<joint name="HAA" type="revolute">', '<joint name="HAA" type="planar">')), "joint 'HAA'")
    add("joint-no-parent", hop(('<parent link="base"/>', '')), "joint 'HAA'")
    add("joint-parent-unknown", hop(('<parent link="base"/>', '<parent link="nowhere"/>')), "joint 'HAA'",
        contains=["no link named 'nowhere'"])
    add("joint-child-unknown", hop(('<child link="hip"/>', '<child link="nowhere"/>')), "joint 'HAA'")
    add("joint-self-loop", hop(('<child link="hip"/>', '<child link="base"/>')), "joint 'HAA'")
    add("joint-duplicate-name", hop(('<joint name="HFE" type="revolute">', '<joint name="HAA" type="revolute">')), "joint 'HAA'")
    add("axis-zero", hop(('<axis xyz="1 0 0"/>', '<axis xyz="0 0 0"/>')), "joint 'HAA'")
    add("axis-nan", hop(('<axis xyz="1 0 0"/>', '<axis xyz="nan 0 0"/>')), "joint 'HAA'")
    add("axis-short", hop(('<axis xyz="1 0 0"/>', '<axis xyz="1 0"/>')), "joint 'HAA'")
    add("limit-order", hop(('lower="-0.6" upper="0.6"', 'lower="0.6" upper="-0.6"')), "joint 'HAA'")
    add("limit-missing", hop(('<limit lower="-0.6" upper="0.6" effort="10" velocity="20"/>', '')), "joint 'HAA'")
    add("limit-nan", hop(('lower="-0.6"', 'lower="nan"')), "joint 'HAA'")
    add("mimic", hop(('<axis xyz="0 1 0"/>\n    <limit lower="-2.6"', '<axis xyz="0 1 0"/><mimic joint="HFE"/>\n    <limit lower="-2.6"')),
        "joint 'KFE'")
    add("origin-text", hop(('<origin xyz="0 0 -0.05" rpy="0 0 0"/>', '<origin xyz="a b c" rpy="0 0 0"/>')), "joint 'HAA'")
    # graphs that are not one tree
    add("two-parents", robot(link("base") + link("arm") + link("other") + joint("j", "base", "arm") + joint("k", "other", "arm")),
        "link 'arm'", yaml=arm_yaml, contains=["one parent joint"])
    add("two-roots", robot(link("base") + link("arm") + link("loose") + joint("j", "base", "arm")), "", yaml=arm_yaml,
        contains=["one root"])
    add("cycle", robot(link("base") + link("arm") + joint("j", "base", "arm") + joint("k", "arm", "base")), "",
        yaml=arm_yaml, contains=["cycle"])
    add("detached-cycle", robot(link("base") + link("arm") + link("p") + link("q") + joint("j", "base", "arm") +
                                joint("a", "p", "q") + joint("b", "q", "p")), "link 'p'", yaml=arm_yaml)
    add("no-links", robot(""), "", yaml=arm_yaml, contains=["at least one <link>"])
    # nothing to move: the foot on the base, no joints in the nominal pose
    still_yaml = document({"name": "still", "urdf": "u.urdf", "base": "base",
                           "feet": [{"name": "tip", "link": "base", "radius": 0.01}],
                           "nominal": {"base_position": [0, 0, 1], "joints": {}}, "effort_limit": 1, "velocity_limit": 1})
    add("single-link-no-joint", robot(link("base")), "", yaml=still_yaml, contains=["at least one"])
    add("all-joints-fixed", robot(link("base") + link("arm") + joint("j", "base", "arm", type="fixed")), "",
        yaml=still_yaml, contains=["at least one"])
    add("base-mass-only-in-child", robot('<link name="base"/>' + link("arm") + joint("j", "base", "arm")), "link 'base'",
        yaml=arm_yaml, contains=["positive mass"])
    return c


# ---------------------------------------------------------------------------------------------
# Command-line flags of every subcommand.

def flag_cases():
    f = "flags"
    c = []
    scen = "{fixtures}/scenario.yaml"
    plan = "{results}/opt/plan.json"

    def add(id, args, contains, expect=2, prepopulate=False):
        c.append(Case(f, id, args, contains=contains, expect=expect, prepopulate=prepopulate))

    opt = ["optimize", scen, "--out", "{out}"]
    for id, v in [("zero", "0"), ("negative", "-1"), ("text", "abc"), ("1e9", "1000000000"), ("309-digits", NINES_309),
                  ("fraction", "1.5"), ("empty", ""), ("big", "100001")]:
        add("optimize-max-iterations-" + id, opt + ["--max-iterations", v], ["--max-iterations"], prepopulate=True)
    for id, v in [("negative", "-1"), ("10000", "10000"), ("text", "all"), ("309-digits", NINES_309), ("2^64", TWO_TO_64)]:
        add("optimize-threads-" + id, opt + ["--threads", v, "--quiet"], ["--threads"], prepopulate=True)
    add("optimize-no-scenario", ["optimize", "--out", "{out}"], ["scenario"])
    add("optimize-no-out", ["optimize", scen], ["--out"])
    add("optimize-unknown-flag", opt + ["--fast"], ["--fast"], prepopulate=True)
    add("optimize-extra-argument", opt + ["extra.yaml"], ["extra.yaml"], prepopulate=True)
    add("optimize-set-no-equals", opt + ["--set", "mu"], ["--set mu"], prepopulate=True)
    add("optimize-set-no-key", opt + ["--set", "=0.5"], ["--set =0.5"], prepopulate=True)
    add("no-subcommand", [], ["subcommand"])
    add("unknown-subcommand", ["fly"], ["fly"])

    mpc = ["mpc", scen, "--engine", "internal", "--out", "{out}"]
    for id, v in [("zero", "0"), ("negative", "-1"), ("text", "long"), ("1e9", "1e9"), ("309-digits", NINES_309),
                  ("nan", "nan"), ("inf", "inf")]:
        add("mpc-duration-" + id, mpc + ["--duration", v], ["--duration"], prepopulate=True)
    add("mpc-threads-10000", mpc + ["--threads", "10000"], ["--threads"], prepopulate=True)
    add("mpc-threads-309-digits", mpc + ["--threads", NINES_309], ["--threads"], prepopulate=True)
    for id, v in [("zero", "0"), ("negative", "-5"), ("text", "often"), ("309-digits", NINES_309)]:
        add("mpc-every-" + id, mpc + ["--every", v, "--quiet"], ["--every"], prepopulate=True)
    add("mpc-engine-unknown", ["mpc", scen, "--engine", "bullet", "--out", "{out}"], ["--engine"], prepopulate=True)
    add("mpc-set-bad-value", mpc + ["--set", "mpc.duration=[1"], ["mpc.duration"], prepopulate=True)

    trk = ["track", plan, "--out", "{out}"]
    for id, v in [("zero", "0"), ("negative", "-400"), ("1e9", "1e9"), ("text", "fast"), ("309-digits", NINES_309),
                  ("nan", "nan"), ("not-knot-multiple", "150")]:
        add("track-rate-" + id, trk + ["--rate", v, "--quiet"], ["--rate"], prepopulate=True)
    add("track-rate-with-internal", trk + ["--engine", "internal", "--rate", "400"], ["--rate"], prepopulate=True)
    for id, v in [("zero", "0"), ("big", "1001"), ("text", "twice"), ("1e9", "1000000000"), ("negative", "-1"),
                  ("309-digits", NINES_309)]:
        add("track-loops-" + id, trk + ["--loops", v], ["--loops"], prepopulate=True)
    add("track-engine-unknown", trk + ["--engine", "ode"], ["--engine"], prepopulate=True)
    add("track-feedback-unknown", trk + ["--feedback", "lqr"], ["--feedback"], prepopulate=True)
    add("track-feedback-policy-with-gains", trk + ["--engine", "internal", "--feedback", "policy", "--gains",
                                                   "{dir}/nowhere.yaml"], ["--gains"], prepopulate=True)
    add("track-feedback-policy-of-an-execution", ["track", "{results}/track/trajectory.json", "--engine", "internal",
                                                  "--feedback", "policy", "--out", "{out}"],
        ["trajectory.json: feedback:"], prepopulate=True)
    add("track-metric-unknown", trk + ["--metric", "speed"], ["--metric"], prepopulate=True)
    add("track-gains-missing", trk + ["--engine", "internal", "--gains", "{dir}/nowhere.yaml"], ["nowhere.yaml"],
        prepopulate=True)
    add("track-robot-missing", trk + ["--engine", "internal", "--robot", "{dir}/nowhere.yaml"], ["nowhere.yaml"],
        prepopulate=True)
    add("track-robot-mismatch", trk + ["--engine", "internal", "--robot", "{src}/models/anymal/anymal.yaml"],
        ["plan.json: q[0]:"], prepopulate=True)

    swp = ["sweep", scen]
    add("sweep-no-set", swp + ["--out", "{out}"], ["--set"])
    add("sweep-set-no-equals", swp + ["--set", "mu", "--out", "{out}"], ["--set mu"], prepopulate=True)
    add("sweep-set-no-values", swp + ["--set", "mu=", "--out", "{out}"], ["--set mu="], prepopulate=True)
    add("sweep-set-no-key", swp + ["--set", "=0.5", "--out", "{out}"], ["--set =0.5"], prepopulate=True)
    add("sweep-set-empty-value", swp + ["--set", "mu=0.3,,0.5", "--out", "{out}"], ["--set mu=0.3,,0.5"], prepopulate=True)
    add("sweep-no-out", swp + ["--set", "mu=0.5"], ["--out"])
    for id, v in [("negative", "-1"), ("text", "many"), ("309-digits", NINES_309)]:
        add("sweep-jobs-" + id, swp + ["--set", "mu=0.5", "--jobs", v, "--out", "{out}"], ["--jobs"], prepopulate=True)
    add("sweep-out-and-dataset", swp + ["--set", "mu=0.5", "--out", "{out}", "--dataset", "{dir}/d.zarr"], ["--dataset"])
    add("sweep-scheduler-without-dataset", swp + ["--set", "mu=0.5", "--scheduler", "tcp://x:1", "--out", "{out}"],
        ["--scheduler"])
    add("sweep-every-run-bad", swp + ["--set", "mu=-1,abc", "--out", "{out}"], ["mu"], prepopulate=True)
    # a million runs: refused at once, or a hang. Every run is bad input (mu -1), so that a sweep
    # that starts them writes no run directories while the battery waits for it.
    add("sweep-huge-product", swp + ["--set", "mu=" + ",".join(["-1"] * 1000), "--set",
                                     "dt=" + ",".join(["0.01"] * 1000), "--out", "{out}"], ["--set"], prepopulate=True)
    c[-1].timeout = 15.0

    chk = ["check-model", "{fixtures}/robot/hopper.yaml"]
    for id, v in [("zero", "0"), ("negative", "-3"), ("text", "many"), ("1e999", "1e999"), ("nan", "nan"),
                  ("309-digits", NINES_309), ("1e12", "1e12")]:
        add("check-model-samples-" + id, chk + ["--samples", v], ["--samples"])
    for id, v in [("negative", "-1"), ("text", "loose"), ("nan", "nan")]:
        add("check-model-tol-" + id, chk + ["--samples", "1", "--tol", v], ["--tol"])
    for id, v in [("negative", "-1"), ("text", "lucky"), ("2^64", TWO_TO_64)]:
        add("check-model-seed-" + id, chk + ["--samples", "1", "--seed", v], ["--seed"])
    add("check-model-no-robot", ["check-model"], ["robot"])

    bench = ["bench", "--robot", "{fixtures}/robot/hopper.yaml"]
    for id, v in [("zero", "0"), ("negative", "-1"), ("1e9", "1e9"), ("text", "long"), ("nan", "nan"), ("empty", ""),
                  ("309-digits", NINES_309)]:
        add("bench-horizons-" + id, bench + ["--horizons", v, "--threads", "1"], ["--horizons"])
    for id, v in [("zero", "0"), ("10000", "10000"), ("text", "all"), ("negative", "-2")]:
        add("bench-threads-" + id, bench + ["--horizons", "0.01", "--threads", v], ["--threads"])
    for id, v in [("zero", "0"), ("1e9", "1000000000"), ("text", "ten")]:
        add("bench-iterations-" + id, bench + ["--iterations", v], ["--iterations"])
    add("bench-too-many-runs", bench + ["--horizons", ",".join(["0.01"] * 65), "--threads", "1"], ["--horizons"])
    add("bench-robot-missing", ["bench", "--robot", "{dir}/nowhere.yaml", "--horizons", "0.01", "--threads", "1"],
        ["nowhere.yaml"])

    rep = ["report"]
    add("report-no-directory", rep, ["directory"])
    add("report-directory-missing", rep + ["{dir}/nowhere"], ["nowhere"])
    add("report-extra-argument", rep + ["{results}/opt", "{results}/track"], ["track"])
    return c


# ---------------------------------------------------------------------------------------------
# --set overrides: bad keys, indices and values.

def override_cases():
    f = "overrides"
    c = []
    with_refs = mutated(SCENARIO, "costs.references", [{"windows": [[0, 0.02]], "joints": {"HFE": 0.6}, "weight": 1}])

    def add(id, sets, key, contains=(), base=SCENARIO, command="optimize"):
        args = [command, "{dir}/s.yaml", "--out", "{out}", "--quiet"]
        if command == "mpc":
            args += ["--engine", "internal"]
        for s in sets:
            args += ["--set", s]
        c.append(Case(f, id, args, {"s.yaml": document(base)}, prepopulate=True,
                      contains=([key] if key else []) + list(contains)))

    add("empty-part", ["costs..input=1"], "costs..input")
    add("leading-dot", [".mu=0.5"], ".mu")
    add("trailing-dot", ["mu.=0.5"], "mu.")
    add("unknown-key", ["speed=3"], "speed", contains=["unknown key"])
    add("unknown-nested", ["contact.c9=3"], "contact.c9")
    add("parent-scalar", ["dt.value=1"], "dt.value")
    add("index-past-end", ["costs.references.5.weight=1"], "costs.references.5.weight", base=with_refs,
        contains=["an index below 1"])
    add("index-2^64", ["costs.references." + TWO_TO_64 + ".weight=1"], TWO_TO_64, base=with_refs)
    add("index-309-digits", ["costs.references." + NINES_309 + ".weight=1"], "costs.references", base=with_refs)
    add("index-negative", ["costs.references.-1.weight=1"], "costs.references.-1.weight", base=with_refs)
    add("index-text", ["costs.references.first.weight=1"], "costs.references.first.weight", base=with_refs)
    add("index-into-missing-list", ["costs.references.0.weight=1"], "costs.references")
    add("value-broken-yaml", ["mu=[0.5"], "mu", contains=["a YAML value"])
    add("value-colon-soup", ["mu=: : :"], "mu")
    add("value-list", ["mu=[0.5]"], "mu")
    add("value-309-digits", ["horizon=" + NINES_309], "horizon")
    add("value-horizon-1e9", ["horizon=1e9"], "horizon")
    add("value-threads-10000", ["solver.threads=10000"], "solver.threads")
    add("value-threads-2^64", ["solver.threads=" + TWO_TO_64], "solver.threads")
    add("value-iterations-negative", ["solver.max_iterations=-5"], "solver.max_iterations")
    add("value-costs-scalar", ["costs=5"], "costs")
    add("value-robot-nowhere", ["robot=nowhere.yaml"], "nowhere.yaml")
    add("value-deep-nesting", ["mu=" + "[" * 60000 + "]" * 60000], "mu")  # below the 128 KiB of one argument
    add("value-undefined-alias", ["mu=*a"], "mu")
    add("value-c1-1e308", ["contact.c1=1e308"], "contact.c1")
    add("value-name-huge", ["name=" + "n" * 120000], "name")
    add("key-deep", [".".join(["a"] * 5000) + "=1"], "a")
    add("key-huge", ["k" * 100000 + "=1"], "kkkk")
    add("second-bad-of-two", ["mu=0.5", "dt=-1"], "dt")
    add("mpc-push-1e30", ["mpc.disturbances=[{force: [1e30, 0, 0], start: 0, duration: 0.01}]"],
        "mpc.disturbances[0].force", command="mpc")
    add("mpc-duration-text", ["mpc.duration=soon"], "mpc.duration", command="mpc")
    add("sweep-bad-key", [], None)
    c[-1].args = ["sweep", "{dir}/s.yaml", "--set", "contact.c9=1,2", "--out", "{out}"]
    c[-1].contains = ["contact.c9"]
    return c


# ---------------------------------------------------------------------------------------------
# Input and output paths: missing, unreadable, directories, too long, unwritable.

def path_cases():
    f = "paths"
    c = []
    scen = "{fixtures}/scenario.yaml"
    long_name = "x" * 300
    long_path = "/".join(["d" * 200] * 25)  # past PATH_MAX

    def fifo(ctx, d):
        os.mkfifo(os.path.join(d, "fifo.yaml"))

    def dangling(ctx, d):
        os.symlink(os.path.join(d, "gone.yaml"), os.path.join(d, "link.yaml"))

    def loop(ctx, d):
        os.symlink(os.path.join(d, "loop.yaml"), os.path.join(d, "loop.yaml"))

    inputs = [
        ("missing", "{dir}/nowhere.yaml", None, "nowhere.yaml"),
        ("directory", "{dir}/adir", None, "adir"),
        ("dev-null", "/dev/null", None, "/dev/null"),
        ("proc-mem-unreadable", "/proc/self/mem", None, "/proc/self/mem"),
        ("fifo", "{dir}/fifo.yaml", fifo, "fifo.yaml"),
        ("dangling-symlink", "{dir}/link.yaml", dangling, "link.yaml"),
        ("symlink-loop", "{dir}/loop.yaml", loop, "loop.yaml"),
        ("name-too-long", "{dir}/" + long_name + ".yaml", None, long_name[:50]),
        ("path-too-long", "{dir}/" + long_path, None, "dddd"),
        ("empty-path", "", None, None),
    ]
    for id, path, setup, shown in inputs:
        files = {"adir/keep": "x"}
        contains = [shown] if shown else []
        c.append(Case(f, "optimize-scenario-" + id, ["optimize", path, "--out", "{out}"], files, contains=contains,
                      prepopulate=True, setup=setup))
        c.append(Case(f, "check-model-robot-" + id, ["check-model", path], files,
                      contains=contains, setup=setup))
        if id in ("missing", "directory", "proc-mem-unreadable", "fifo"):
            c.append(Case(f, "track-plan-" + id, ["track", path.replace(".yaml", ".json"), "--out", "{out}"], files,
                          contains=[shown.replace(".yaml", ".json")] if shown else [], prepopulate=True,
                          setup=(lambda ctx, d: os.mkfifo(os.path.join(d, "fifo.json"))) if id == "fifo" else None))
            c.append(Case(f, "mpc-scenario-" + id, ["mpc", path, "--out", "{out}"], files, contains=contains,
                          prepopulate=True, setup=setup))
            c.append(Case(f, "gains-" + id, ["track", "{results}/opt/plan.json", "--engine", "internal", "--gains", path,
                                             "--out", "{out}"], files, contains=contains, prepopulate=True, setup=setup))
    # a robot file the scenario names, which cannot be read
    c.append(Case(f, "scenario-robot-directory", ["optimize", "{dir}/s.yaml", "--out", "{out}"],
                  {"s.yaml": document(mutated(SCENARIO, "robot", "adir")), "adir/keep": "x"}, contains=["adir"],
                  prepopulate=True))
    c.append(Case(f, "scenario-robot-proc-mem", ["optimize", "{dir}/s.yaml", "--out", "{out}"],
                  {"s.yaml": document(mutated(SCENARIO, "robot", "/proc/self/mem"))}, contains=["/proc/self/mem"],
                  prepopulate=True))
    c.append(Case(f, "robot-urdf-proc-mem", ["check-model", "{dir}/r.yaml"],
                  {"r.yaml": document(mutated(ROBOT, "urdf", "/proc/self/mem"))}, contains=["r.yaml: urdf:"]))
    c.append(Case(f, "plan-robot-file-missing", ["track", "{dir}/plan.json", "--engine", "internal", "--out", "{out}"],
                  {"plan.json": plan_edit(lambda p: p["robot"].update(file="nowhere/robot.yaml"))},
                  contains=["nowhere/robot.yaml"], prepopulate=True))

    # outputs
    def outs(command, flag="--out"):
        return [
            ("existing-file", "{dir}/afile", 2, [flag]),
            ("empty", "", 2, [flag]),
            ("dev-null", "/dev/null", 2, [flag]),
            ("under-a-file", "{dir}/afile/sub", 1, ["afile/sub", "Not a directory"]),
            ("name-too-long", "{dir}/" + long_name, 1, ["File name too long"]),
            ("path-too-long", "{dir}/" + long_path, 1, ["File name too long"]),
            ("unwritable-proc", "/proc/glissade_battery/out", 1, ["/proc/glissade_battery"]),
        ]
    commands = {
        "optimize": ["optimize", scen, "--quiet"],
        "mpc": ["mpc", scen, "--engine", "internal", "--quiet"],
        "track": ["track", "{results}/opt/plan.json", "--engine", "internal", "--quiet"],
        "sweep": ["sweep", scen, "--set", "mu=0.5"],
    }
    for name, args in commands.items():
        for id, out, code, contains in outs(name):
            c.append(Case(f, "%s-out-%s" % (name, id), args + ["--out", out], {"afile": "keep me\n"}, expect=code,
                          contains=contains, watch=["{dir}/afile"]))
    # FILE outputs (report --out, check-model --json, bench --json); never /dev/null, which an
    # atomic write would replace
    file_outs = [
        ("empty", "", 2, None),
        ("directory", "{dir}/adir", (1, 2), ["adir"]),
        ("under-a-file", "{dir}/afile/sub.json", (1, 2), ["Not a directory"]),
        ("name-too-long", "{dir}/" + long_name + ".json", (1, 2), ["File name too long"]),
        ("path-too-long", "{dir}/" + long_path + ".json", (1, 2), ["File name too long"]),
        ("unwritable-proc", "/proc/glissade_battery/r.json", (1, 2), ["/proc/glissade_battery"]),
    ]
    for id, out, code, contains in file_outs:
        files = {"afile": "keep me\n", "adir/keep": "x",
                 "res/plan.json": lambda ctx: json.dumps(result_json(ctx, "opt", "plan.json"))}
        c.append(Case(f, "report-out-" + id, ["report", "{dir}/res", "--out", out], files, expect=code,
                      contains=contains or ["--out"], watch=["{dir}/afile", "{dir}/adir", "{dir}/res"]))
        c.append(Case(f, "check-model-json-" + id, ["check-model", "{fixtures}/robot/hopper.yaml", "--samples", "1",
                                                    "--json", out], files, expect=code, contains=contains or ["--json"],
                      watch=["{dir}/afile", "{dir}/adir"]))
        if id in ("empty", "directory", "under-a-file"):
            c.append(Case(f, "bench-json-" + id, ["bench", "--robot", "{fixtures}/robot/hopper.yaml", "--horizons", "0.01",
                                                  "--threads", "1", "--iterations", "1", "--json", out], files,
                          expect=code, contains=contains or ["--json"], watch=["{dir}/afile", "{dir}/adir"]))
    # an output directory whose plan.json is a directory: the write fails, the rest stays
    c.append(Case(f, "optimize-out-plan-is-directory", ["optimize", scen, "--out", "{out}", "--quiet"],
                  {"out/plan.json/inside": "x", "out/summary.json": "{}", "out/notes.txt": "mine\n"}, expect=1,
                  contains=["plan.json"], watch=["{dir}/out"]))
    c.append(Case(f, "track-out-trajectory-is-directory", ["track", "{results}/opt/plan.json", "--engine", "internal",
                                                            "--out", "{out}"],
                  {"out/trajectory.json/inside": "x", "out/tracking.json": "{}"}, expect=1, contains=["trajectory.json"],
                  watch=["{dir}/out"]))
    c.append(Case(f, "mpc-out-mpc-json-is-directory", ["mpc", scen, "--engine", "internal", "--out", "{out}", "--quiet"],
                  {"out/mpc.json/inside": "x", "out/plan.json": "{}"}, expect=1, contains=["mpc.json"],
                  watch=["{dir}/out"]))
    return c


# ---------------------------------------------------------------------------------------------
# Result files read back: plan.json for track and report, summary/trajectory/mpc.json for report.

def plan_edit(change):
    """plan.json of the setup's optimization with `change(plan)` applied (it edits in place, or
    returns text to write instead)."""
    def make(ctx):
        plan = result_json(ctx, "opt", "plan.json")
        text = change(plan)
        return text if isinstance(text, (str, bytes)) else json.dumps(plan)
    return make


def plan_case(family, id, change, key, contains=(), expect=2):
    return Case(family, id, ["track", "{dir}/plan.json", "--engine", "internal", "--out", "{out}"],
                {"plan.json": plan_edit(change)}, expect=expect,
                contains=["plan.json" + (": " + key + ":" if key else "")] + list(contains), prepopulate=True)


def set_path(d, path, value):
    parts = path.split(".")
    for p in parts[:-1]:
        d = d[int(p)] if isinstance(d, list) else d[p]
    last = parts[-1]
    if isinstance(d, list):
        d[int(last)] = value
    elif value is DELETE:
        del d[last]
    else:
        d[last] = value


def plan_json_cases():
    f = "plan-json"
    c = []

    def edit(id, path, value, key, **kw):
        def change(p):
            set_path(p, path, value)
        c.append(plan_case(f, id, change, key, **kw))

    def text(id, make, key="", **kw):
        c.append(plan_case(f, id, lambda p: make(p), key, **kw))

    text("not-json", lambda p: "this is not json", contains=["valid JSON"])
    text("empty", lambda p: "")
    text("truncated", lambda p: json.dumps(p)[:5000])
    text("nan-token", lambda p: json.dumps(p).replace('"dt": 0.01', '"dt": NaN'))
    text("deep-nesting", lambda p: "[" * 100000 + "]" * 100000, contains=["nested at most"])
    text("top-level-array", lambda p: "[1, 2, 3]", key="format")
    text("top-level-string", lambda p: '"plan"', key="format")
    text("binary", lambda p: bytes(range(256)))
    # past the largest double: the parser cannot name the key, it names the line
    text("huge-number-1e400", lambda p: json.dumps(p).replace('"dt": 0.01', '"dt": 1e400'), contains=["finite numbers", "line 1"])
    text("q-1e400", lambda p: re.sub(r'"q": \[\[[^,\]]*', '"q": [[-1e400', json.dumps(p), count=1), contains=["line 1"])
    edit("format-missing", "format", DELETE, "format")
    edit("format-unknown", "format", "glissade-plan-9", "format")
    edit("format-number", "format", 2, "format")
    edit("scenario-missing", "scenario", DELETE, "scenario")
    edit("scenario-number", "scenario", 5, "scenario")
    edit("robot-file-missing", "robot.file", DELETE, "robot.file")
    edit("robot-file-number", "robot.file", 7, "robot.file")
    edit("robot-file-empty", "robot.file", "", "robot.file")
    edit("dt-missing", "dt", DELETE, "dt")
    edit("dt-zero", "dt", 0, "dt")
    edit("dt-negative", "dt", -0.01, "dt")
    edit("dt-text", "dt", "fast", "dt")
    edit("mu-zero", "mu", 0, "mu")
    edit("mu-text", "mu", "slippery", "mu")
    edit("knots-zero", "knots", 0, "knots")
    edit("knots-negative", "knots", -1, "knots")
    edit("knots-fraction", "knots", 4.5, "knots")
    edit("knots-text", "knots", "five", "knots")
    edit("knots-1e9", "knots", 1000000000, "knots")
    edit("knots-2^64", "knots", 18446744073709551615, "knots")
    edit("knots-more-than-rows", "knots", 6, "q")
    edit("q-missing", "q", DELETE, "q")
    edit("q-row-short", "q.0", [0, 0, 0.45], "q[0]")
    edit("q-row-text", "q.1", ["a"] * 10, "q[1]")
    edit("q-row-null", "q.2", [None] * 10, "q[2]")
    edit("q-row-scalar", "q.0", 5, "q[0]")
    edit("q-quaternion-zero", "q.0", [0, 0, 0.45, 0, 0, 0, 0, 0, 0.5, -1], "q[0]")
    edit("q-absurd-1e300", "q.3", [1e300] * 10, "q[3]")
    edit("v-missing", "v", DELETE, "v")
    edit("v-row-long", "v.0", [0] * 20, "v[0]")
    edit("u-missing", "u", DELETE, "u")
    edit("u-row-nulls", "u.0", [None, None, None], "u[0]")
    edit("control-count", "control", [[0, 0, 0]], "control")
    edit("contact-positions-not-vectors", "contact_positions.0", [[1, 2]], "contact_positions[0]")
    edit("contact-positions-text", "contact_positions.0", [["a", "b", "c"]], "contact_positions[0][0]")
    edit("contact-positions-scalar-row", "contact_positions.0", 3, "contact_positions[0]")
    edit("contact-forces-missing", "contact_forces", DELETE, "contact_forces")
    edit("contact-forces-null", "contact_forces.0", [[None, 0, 0]], "contact_forces[0][0]")
    edit("contact-forces-two-contacts", "contact_forces.0", [[0, 0, 1], [0, 0, 1]], "contact_forces[0]")
    edit("contact-normals-missing", "contact_normals", DELETE, "contact_normals")
    edit("contact-velocities-text", "contact_velocities.1", "fast", "contact_velocities[1]")
    edit("gaps-short", "gaps.0", [], "gaps[0]")
    edit("gaps-text", "gaps.0", ["deep"], "gaps[0]")
    text("friction-zero", lambda p: json.dumps({**p, "friction": [[0.0] * len(r) for r in p["friction"]]}), key="friction[0]")
    edit("friction-text", "friction.0", "slippery", "friction[0]")

    def patch_without_friction(p):
        del p["friction"]
        p["ground"]["type"] = "terrain"
        p["ground"]["patches"] = [{"min": [0, -1], "max": [1, 1], "mu": 0.1}]
        return json.dumps(p)
    text("friction-missing-on-a-patch", patch_without_friction, key="friction", contains=["friction patches"])
    edit("contact-modes-unknown", "contact.0", ["flying"], "contact[0]")
    edit("contact-modes-number", "contact.0", [1], "contact[0]")
    edit("contact-modes-missing", "contact", DELETE, "contact")
    edit("contact-modes-short", "contact", [["open"]], "contact")
    edit("feedback-count", "feedback", [[[0] * 18] * 3], "feedback")
    edit("feedback-row-short", "feedback.0.1", [0, 0], "feedback[0][1]")
    edit("feedback-rows-missing", "feedback.2", [], "feedback[2]")
    edit("feedback-text", "feedback.1.0", ["stiff"] * 18, "feedback[1][0]")
    edit("feedback-scalar", "feedback", 5, "feedback")
    edit("contact-model-c1-text", "contact_model.c1", "x", "contact_model.c1")
    edit("contact-model-c3-zero", "contact_model.c3", 0, "contact_model")
    edit("contact-model-friction-unknown", "contact_model.friction", "exact", "contact_model.friction")
    edit("contact-model-drift-number", "contact_model.drift_compensation", 3, "contact_model.drift_compensation")
    edit("ground-type-unknown", "ground.type", "dome", "ground.type")
    edit("ground-planes-empty", "ground.planes", [], "ground.planes")
    edit("ground-missing", "ground", DELETE, "ground")
    edit("ground-point-text", "ground.planes.0.point", ["a", "b", "c"], "ground.planes[0].point[2]")
    # a terrain MuJoCo cannot represent (a friction patch on a slope): bad input for --engine mujoco
    c.append(Case(f, "ground-patch-on-a-slope-in-mujoco", ["track", "{dir}/plan.json", "--engine", "mujoco", "--out", "{out}"],
                  {"plan.json": plan_edit(lambda p: p.update(ground={
                      "type": "terrain", "planes": [{"point": [0, 0, 0], "normal": [0.6, 0, 0.8]}],
                      "patches": [{"min": [0, 0], "max": [1, 1], "mu": 0.3}]}))},
                  contains=["plan.json: ground:", "ground.planes[0] is not horizontal"], prepopulate=True))
    # report reads plan.json too: the same corruption, through `glissade report DIR`
    for id, change, key in [("not-json", lambda p: "{", ""), ("knots-text", lambda p: p.update(knots="five"), "knots"),
                            ("q-row-short", lambda p: p["q"].__setitem__(0, [0]), "q[0]"),
                            ("format-unknown", lambda p: p.update(format="x"), "format"),
                            ("deep-nesting", lambda p: "[" * 100000, ""),
                            ("contact-forces-null", lambda p: p["contact_forces"].__setitem__(0, [[None, 0, 0]]), "contact_forces[0]["),
                            ("robot-joints-missing", lambda p: p["robot"].pop("joints"), "robot.joints"),
                            ("time-text", lambda p: p.update(time="now"), "time"),
                            ("ground-box-half-extent-negative", lambda p: p["ground"].update(
                                boxes=[{"centre": [0, 0, 0], "half_extents": [0.1, -1, 0.1], "yaw": 0}]),
                             "ground.boxes[0].half_extents[1]"),
                            ("ground-box-yaw-missing", lambda p: p["ground"].update(
                                boxes=[{"centre": [0, 0, 0], "half_extents": [0.1, 0.1, 0.1]}]), "ground.boxes[0].yaw"),
                            ("ground-heightfield-heights-short", lambda p: p["ground"].update(heightfields=[
                                {"origin": [0, 0], "size": [1, 1], "rows": 2, "cols": 2, "heights": [0, 0, 0], "base": -1}]),
                             "ground.heightfields[0].heights"),
                            ("ground-heightfield-base-above", lambda p: p["ground"].update(heightfields=[
                                {"origin": [0, 0], "size": [1, 1], "rows": 2, "cols": 2, "heights": [0, 0, 0, 0], "base": 1}]),
                             "ground.heightfields[0].base"),
                            ("ground-heightfield-rows-one", lambda p: p["ground"].update(heightfields=[
                                {"origin": [0, 0], "size": [1, 1], "rows": 1, "cols": 2, "heights": [0, 0], "base": -1}]),
                             "ground.heightfields[0].rows"),
                            ("ground-patches-scalar", lambda p: p["ground"].update(patches=5), "ground.patches"),
                            ("ground-patch-mu-text", lambda p: p["ground"].update(
                                patches=[{"min": [0, 0], "max": [1, 1], "mu": "icy"}]), "ground.patches[0].mu"),
                            ("ground-patch-max-below-min", lambda p: p["ground"].update(
                                patches=[{"min": [0, 0], "max": [1, -1], "mu": 0.5}]), "ground.patches[0].max")]:
        c.append(report_case(f, "report-plan-" + id, {"plan.json": plan_edit(change)},
                             ["plan.json" + (": " + key + ("" if key.endswith("[") else ":") if key else "")]))
    return c


def report_case(family, id, replaced, contains, expect=2):
    """`glissade report DIR` on a result directory (plan, summary, tracking, MPC files of the setup)
    with some files replaced; DIR must stay as it was."""
    files = {"res/plan.json": lambda ctx: json.dumps(result_json(ctx, "opt", "plan.json")),
             "res/summary.json": lambda ctx: json.dumps(result_json(ctx, "opt", "summary.json")),
             "res/trajectory.json": lambda ctx: json.dumps(result_json(ctx, "track", "trajectory.json")),
             "res/report.html": "<html>an earlier report</html>\n"}
    for name, content in replaced.items():
        if content is DELETE:
            files.pop("res/" + name, None)
        else:
            files["res/" + name] = content
    return Case(family, id, ["report", "{dir}/res"], files, expect=expect, contains=contains, watch=["{dir}/res"])


def result_edit(run, name, change):
    def make(ctx):
        data = result_json(ctx, run, name)
        text = change(data)
        return text if isinstance(text, (str, bytes)) else json.dumps(data)
    return make


def report_cases():
    f = "report"
    c = []

    def add(id, replaced, contains):
        c.append(report_case(f, id, replaced, contains))

    add("plan-missing", {"plan.json": DELETE}, ["plan.json"])
    add("plan-directory", {"plan.json": DIRECTORY}, ["plan.json"])
    c.append(Case(f, "directory-is-file", ["report", "{dir}/afile"], {"afile": "x"}, contains=["afile"], watch=["{dir}/afile"]))
    for id, change, key in [
        ("not-json", lambda s: "{\"scenario\": ", ""), ("empty", lambda s: "", ""), ("array", lambda s: "[]", ""),
        ("deep", lambda s: "{\"a\":" * 100000, ""), ("final-cost-text", lambda s: s.update(final_cost="low"), "final_cost"),
        ("history-scalar", lambda s: s.update(history=5), "history"),
        ("history-normalized-cost-text", lambda s: s["history"][0].update(normalized_cost="x"), "history[0].normalized_cost"),
        ("history-iteration-negative", lambda s: s["history"][0].update(iteration=-1), "history[0].iteration"),
        ("history-missing", lambda s: s.pop("history"), "history"),
        ("status-number", lambda s: s.update(status=3), "status"),
        ("converged-text", lambda s: s.update(converged="yes"), "converged"),
        ("metrics-scalar", lambda s: s.update(metrics=5), "metrics"),
        ("nan-token", lambda s: json.dumps(s).replace('"final_cost": ', '"final_cost": NaN, "x": '), ""),
    ]:
        add("summary-" + id, {"summary.json": result_edit("opt", "summary.json", change)},
            ["summary.json" + (": " + key if key else "")])
    for id, change, key in [
        ("not-json", lambda t: "nope", ""), ("format-unknown", lambda t: t.update(format="x"), "format"),
        ("knots-text", lambda t: t.update(knots="x"), "knots"), ("q-row-short", lambda t: t["q"].__setitem__(0, [1]), "q[0]"),
        ("deep", lambda t: "[" * 70, ""), ("contact-forces-null", lambda t: t["contact_forces"].__setitem__(0, [[None, 1, 2]]),
                                            "contact_forces[0]"),
        ("other-robot-size", lambda t: [row.extend([0, 0]) for row in t["q"]] and None, "q[0]"),
        ("time-missing", lambda t: t.pop("time"), "time"),
    ]:
        add("trajectory-" + id, {"trajectory.json": result_edit("track", "trajectory.json", change)},
            ["trajectory.json" + (": " + key if key else "")])
    for id, change, key in [
        ("not-json", lambda m: "{]", ""), ("knots-negative", lambda m: m.update(knots=-3), "knots"),
        ("robot-joints-other-count", lambda m: m["robot"]["joints"].append("extra"), "robot.joints"),
        ("dt-text", lambda m: m.update(dt="fast"), "dt"),
        ("q-rows-missing", lambda m: m.update(q=[]), "q"),
        ("per-update-scalar", lambda m: m.update(mpc=5), "mpc"),
        ("compute-short", lambda m: m["mpc"]["compute_ms"].pop(), "mpc.compute_ms"),
        ("twist-short", lambda m: m["mpc"]["base_twist"][0].pop(), "mpc.base_twist[0]"),
        ("command-text", lambda m: m["mpc"]["commanded_twist"].__setitem__(0, "fast"), "mpc.commanded_twist[0]"),
        ("period-zero", lambda m: m["mpc"].update(update_period=0), "mpc.update_period"),
    ]:
        add("mpc-" + id, {"mpc.json": result_edit("mpc", "mpc.json", change)}, ["mpc.json" + (": " + key if key else "")])
    return c


# ---------------------------------------------------------------------------------------------
# Tracking gains files (track --gains).

def gains_case(family, id, text, key, contains=()):
    """`key` ends in ':' unless it is the start of a longer key."""
    key = key if key is None or key.endswith(("***", "*H*H", "HHH", ".")) else key + ":"
    return Case(family, id, ["track", "{results}/opt/plan.json", "--engine", "internal", "--gains", "{dir}/g.yaml",
                             "--out", "{out}", "--quiet"], {"g.yaml": text},
                contains=(["g.yaml: " + key] if key else []) + list(contains), prepopulate=True)


def gains_cases():
    f = "gains"
    c = []
    for id, text, key in [
        ("unknown-key", "ki: 1\n", "ki"), ("kp-negative", "kp: -1\n", "kp"), ("kp-text", "kp: stiff\n", "kp"),
        ("kp-nan", "kp: .nan\n", "kp"), ("kp-inf", "kp: .inf\n", "kp"), ("kd-list", "kd: [1, 2, 3]\n", "kd"),
        ("kp-unknown-joint", "kp: {ELBOW: 1}\n", "kp.ELBOW"), ("kp-star-negative", "kp: {'*': -1}\n", "kp.*"),
        ("kd-pattern-no-match", "kd: {'X*': 1}\n", "kd.X*"), ("kp-empty-pattern", "kp: {'': 1}\n", "kp."),
        ("kp-question-mark", "kp: {'H?E': 1}\n", "kp.H?E"), ("kp-brackets", "kp: {'[HK]FE': 1}\n", "kp.[HK]FE"),
        # keys past 1024 characters need the explicit "? key" form of YAML
        ("glob-100k-stars-no-match", "kp:\n  ? '" + "*" * 100000 + "Z'\n  : 1\n", "kp.***"),
        ("glob-alternating-no-match", "kp:\n  ? '" + "*H" * 20000 + "*Q'\n  : 1\n", "kp.*H*H"),
        ("glob-1MB-literal", "kp:\n  ? '" + "H" * 1000000 + "'\n  : 1\n", "kp.HHH"),
        ("glob-many-patterns", "kp: {" + ", ".join("'P%d*': 1" % i for i in range(20000)) + "}\n", "kp.P0*"),
        ("duplicate-pattern", "kp: {HFE: 1, HFE: 2}\n", "kp.HFE"),
        ("kp-mapping-value-list", "kp: {HFE: [1]}\n", "kp.HFE"),
        ("kd-1e308", "kd: 1e308\n", "kd"),
        ("top-level-list", "- kp\n", None),
    ]:
        c.append(gains_case(f, id, text, key, contains=["g.yaml"]))
    return c


# ---------------------------------------------------------------------------------------------
# Runs that are valid input but whose work fails: exit 1, nothing of the earlier run replaced.

def work_failure_cases():
    f = "work-fails"
    c = []
    # the ground 10 m above the robot: the first rollout of the optimization diverges; the run
    # says where and why, and its summary.json (checked for non-finite numbers like every JSON a
    # case writes) replaces the earlier result
    buried = document(mutated(SCENARIO, "contact.ground_height", 10.0))
    why = ["s.yaml", "failed (initial rollout): ", " at t = ", "inside the ground", "summary.json (no plan)"]
    c.append(Case(f, "optimize-buried-robot", ["optimize", "{dir}/s.yaml", "--out", "{out}", "--quiet"], {"s.yaml": buried},
                  expect=1, contains=why))
    c.append(Case(f, "optimize-buried-robot-loud", ["optimize", "{dir}/s.yaml", "--out", "{out}"], {"s.yaml": buried},
                  expect=1, contains=why))
    c.append(Case(f, "sweep-buried-robot", ["sweep", "{dir}/s.yaml", "--set", "contact.ground_height=10,20", "--out", "{out}"],
                  {"s.yaml": document(SCENARIO)}, expect=1, contains=["ground_height"], prepopulate=True))
    # the strongest push the parser allows knocks the hopper over
    strong = mutated(SCENARIO, "mpc.disturbances", [{"force": [2000, 0, 0], "start": 0.0, "duration": 0.05}])
    c.append(Case(f, "mpc-knocked-over", ["mpc", "{dir}/s.yaml", "--engine", "internal", "--out", "{out}", "--quiet"],
                  {"s.yaml": document(mutated(strong, "mpc.duration", 0.3))}, expect=1, contains=["s.yaml"], prepopulate=True))
    # a plan of joint targets the hopper cannot hold: it falls while tracking
    def fallen(p):
        for row in p["q"]:
            row[7:10] = [0.0, 1.5, -2.5]
        for row in p["u"]:
            row[:] = [0.0, 0.0, 0.0]
    c.append(Case(f, "track-falls", ["track", "{dir}/plan.json", "--engine", "internal", "--loops", "60", "--out", "{out}",
                                     "--quiet"], {"plan.json": plan_edit(fallen)}, expect=1, contains=["plan.json"],
                  prepopulate=True))
    return c


def terrain_cases():
    """The terrain section (io/terrain_reader.hpp): bad primitives name their key; bad heightfield
    files name the file and, for text grids, the line."""
    f = "terrain"
    c = []
    floor = {"planes": [{"point": [0, 0, 0], "normal": [0, 0, 1]}]}

    def add(id, terrain, key, files=None, contains=()):
        text = document(mutated(SCENARIO, "terrain", terrain))
        c.append(Case(f, id, ["optimize", "{dir}/s.yaml", "--out", "{out}", "--quiet"], dict({"s.yaml": text}, **(files or {})),
                      contains=(["s.yaml: " + key + ":"] if key else []) + list(contains), prepopulate=True))

    def field(file, **kw):
        return {"heightfields": [dict({"file": file, "origin": [-1, -1], "size": [2, 2]}, **kw)]}

    add("list", [], "terrain", contains=["a mapping"])
    add("empty", {}, "terrain", contains=["at least one plane, box or heightfield"])
    add("unknown", {"stairs": []}, "terrain.stairs")
    add("planes-mapping", {"planes": {"point": [0, 0, 0]}}, "terrain.planes", contains=["a list"])
    add("normal-zero", {"planes": [{"point": [0, 0, 0], "normal": [0, 0, 0]}]}, "terrain.planes[0].normal")
    add("normal-nan", {"planes": [{"point": [0, 0, 0], "normal": [0, Raw(".nan"), 1]}]}, "terrain.planes[0].normal[1]")
    add("incline-text", {"planes": [{"point": [0, 0, 0], "incline": "steep"}]}, "terrain.planes[0].incline")
    add("incline-and-normal", {"planes": [{"point": [0, 0, 0], "incline": 5, "normal": [0, 0, 1]}]}, "terrain.planes[0]")
    add("point-far", {"planes": [{"point": [0, 0, 1e12], "incline": 0}]}, "terrain.planes[0].point[2]")
    add("box-size-negative", dict(floor, boxes=[{"centre": [0, 0, 0], "size": [1, -1, 1]}]), "terrain.boxes[0].size[1]")
    add("box-centre-inf", dict(floor, boxes=[{"centre": [Raw(".inf"), 0, 0], "size": [1, 1, 1]}]), "terrain.boxes[0].centre[0]")
    add("box-yaw-text", dict(floor, boxes=[{"centre": [0, 0, 0], "size": [1, 1, 1], "yaw": "left"}]), "terrain.boxes[0].yaw")
    add("box-no-size", dict(floor, boxes=[{"centre": [0, 0, 0]}]), "terrain.boxes[0].size")
    add("patch-mu-zero", dict(floor, patches=[{"min": [0, 0], "max": [1, 1], "mu": 0}]), "terrain.patches[0].mu")
    add("patch-inverted", dict(floor, patches=[{"min": [1, 0], "max": [0, 1], "mu": 0.1}]), "terrain.patches[0].max")
    add("field-size-zero", field("h.csv", size=[0, 2]), "terrain.heightfields[0].size[0]", {"h.csv": "0 0\n0 0\n"})
    add("field-missing-file", field("none.csv"), None, contains=["none.csv", "that exists"])
    add("field-directory", field("d.csv"), None, {"d.csv": DIRECTORY}, contains=["d.csv"])
    add("field-ragged", field("h.csv"), None, {"h.csv": "0 0 0\n0 0\n"}, contains=["h.csv: line 2:", "rows of equal length"])
    add("field-nan", field("h.csv"), None, {"h.csv": "0 0\n0 nan\n"}, contains=["h.csv: line 2:", "finite heights"])
    add("field-word", field("h.csv"), None, {"h.csv": "0 0\n0 high\n"}, contains=["h.csv: line 2:"])
    add("field-one-row", field("h.csv"), None, {"h.csv": "0 0 0\n"}, contains=["h.csv", "at least 2 x 2"])
    add("field-empty", field("h.csv"), None, {"h.csv": ""}, contains=["h.csv", "at least 2 x 2"])
    add("field-far-heights", field("h.csv"), None, {"h.csv": "0 0\n0 1e9\n"}, contains=["h.csv: row 2, column 2:"])
    add("field-png-not-png", field("h.png", height_range=[0, 1]), None, {"h.png": "text"}, contains=["h.png", "PNG signature"])
    add("field-png-no-range", field("h.png"), "terrain.heightfields[0].height_range", {"h.png": "text"})
    add("field-range-for-text", field("h.csv", height_range=[0, 1]), "terrain.heightfields[0].height_range",
        {"h.csv": "0 0\n0 0\n"})
    add("field-base-above", field("h.csv", base=0.5), "terrain.heightfields[0].base", {"h.csv": "0 0\n0 0.1\n"})
    # a terrain MuJoCo cannot represent (a friction patch on a slope): bad input for mpc --engine mujoco
    slope_patch = {"planes": [{"point": [0, 0, 0], "normal": [0.6, 0, 0.8]}],
                   "patches": [{"min": [0, 0], "max": [1, 1], "mu": 0.3}]}
    c.append(Case(f, "patch-on-a-slope-in-mujoco-mpc", ["mpc", "{dir}/s.yaml", "--out", "{out}", "--engine", "mujoco",
                                                        "--quiet"],
                  {"s.yaml": document(mutated(SCENARIO, "terrain", slope_patch))},
                  contains=["s.yaml: terrain:", "ground.planes[0] is not horizontal"], prepopulate=True))
    return c


def all_cases():
    out = []
    for family in (scenario_key_cases, cost_cases, mpc_key_cases, absurd_cases, yaml_syntax_cases, robot_key_cases,
                   urdf_cases, flag_cases, override_cases, path_cases, plan_json_cases, report_cases, gains_cases,
                   work_failure_cases, terrain_cases):
        out.extend(family())
    return out
