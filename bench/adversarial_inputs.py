#!/usr/bin/python3
"""Adversarial inputs for `jl2p` (bench/adversarial.sh writes the valid starting points first).

    /usr/bin/python3 bench/adversarial_inputs.py JL2P OUT_DIR

Reads the valid files in OUT_DIR/inputs/base (made by adversarial.sh with jl2p itself), writes
mutated copies under OUT_DIR/inputs/<kind>/ and one case per command line:

    OUT_DIR/cases.tsv          ID <TAB> KIND <TAB> EXPECT <TAB> NAME     (one line per case)
    OUT_DIR/argv/ID            the command's arguments, NUL-separated (bytes: names may be
                               deliberately non-UTF-8)

EXPECT is `reject` (exit 2, exactly one "jl2p: error: " line, no output file left) or `accept`
(a valid control: exit 0). Every case writes only under OUT_DIR/runs/ID/, its own folder. All
randomness comes from fixed seeds: the same jl2p and base files give the same cases.
"""

import json
import os
import random
import re
import shutil
import struct
import sys
import zlib

import numpy as np

JL2P = sys.argv[1]
OUT = os.path.abspath(sys.argv[2])
REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
BASE = os.path.join(OUT, "inputs", "base")
INPUTS = os.path.join(OUT, "inputs")
ROBOTS = os.path.join(REPO, "config", "robots")
HARDWARE = os.path.join(REPO, "config", "hardware")
FUZZ = os.path.join(REPO, "jl2p_core", "fuzz", "corpus")
KIT_MMM = "/work/shared/data/kit-ml/00001_mmm.xml"
MODEL = os.path.join(REPO, "models", "plan_procedural.jl2pmodel")
SIM_YAML = os.path.join(HARDWARE, "sim.yaml")
ROBOT = "upper_body_11dof"

CASES = []  # (id, kind, expect, name, argv)


def b(x):
    return x if isinstance(x, bytes) else str(x).encode()


def run_dir(case_id):
    return os.path.join(OUT, "runs", case_id)


def add(kind, expect, name, make_argv):
    """make_argv(run) -> the arguments after jl2p; run is the case's own output folder."""
    case_id = "%s-%04d" % (kind, sum(1 for c in CASES if c[1] == kind) + 1)
    argv = [JL2P] + list(make_argv(run_dir(case_id)))
    CASES.append((case_id, kind, expect, name, argv))


def write(kind, name, data):
    """Writes an input file (bytes or str) under inputs/KIND/ and returns its path."""
    folder = os.path.join(INPUTS, kind)
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, name)
    with open(path, "wb") as f:
        f.write(b(data))
    return path


def read(path):
    with open(path, "rb") as f:
        return f.read()


def sub(text, old, new, count=1):
    """Replaces the first `count` occurrences of old (which must be there)."""
    assert old in text, "%r not in the base file" % old
    return text.replace(old, new, count)


# ---------------------------------------------------------------------------------------------
# Generic corruptions of any file, and special paths given as a file.

def truncations(data, fractions=(0.25, 0.5, 0.75, 0.97)):
    return [("truncated_%d%%" % round(f * 100), data[: int(len(data) * f)]) for f in fractions]


def csv_cuts(data, fractions):
    """Cuts a CSV right after the first comma at or after each fraction of the file: the last
    row then ends in an empty cell, so the cut file is never a valid, shorter one."""
    out = []
    for f in fractions:
        i = data.index(b",", int(len(data) * f)) + 1
        out.append(("cut_after_comma_at_%d%%" % round(f * 100), data[:i]))
    return out


def digit_flips(data, count, seed, start=0, mask=0x80):
    """`count` variants, each with one digit byte (after `start`) XOR mask: 0x80 makes a
    non-UTF-8 byte, 0x40 a letter, so the number it was in can never be read as a number."""
    rng = random.Random(seed)
    digits = [i for i in range(start, len(data)) if 0x30 <= data[i] <= 0x39]
    out = []
    for k in range(count):
        i = rng.choice(digits)
        m = bytearray(data)
        m[i] ^= mask
        out.append(("digit_flip_%s_at_%d" % ("hi" if mask == 0x80 else "alpha", i), bytes(m)))
    return out


# Special paths given as a file: a device that never ends (by name, and through a link with
# the right extension), an empty device, a folder with the right extension, a missing file, a
# FIFO with no writer (a reader that opens it blocking hangs).
def special(ext):
    folder = os.path.join(INPUTS, "special")
    os.makedirs(folder, exist_ok=True)
    paths = {
        "dev_zero": "/dev/zero",
        "dev_zero_link": os.path.join(folder, "zero" + ext),
        "dev_null_link": os.path.join(folder, "null" + ext),
        "directory": os.path.join(folder, "a_folder" + ext),
        "missing": os.path.join(folder, "does_not_exist" + ext),
        "fifo": os.path.join(folder, "fifo" + ext),
    }
    if not os.path.lexists(paths["dev_zero_link"]):
        os.symlink("/dev/zero", paths["dev_zero_link"])
    if not os.path.lexists(paths["dev_null_link"]):
        os.symlink("/dev/null", paths["dev_null_link"])
    os.makedirs(paths["directory"], exist_ok=True)
    if not os.path.exists(paths["fifo"]):
        os.mkfifo(paths["fifo"])
    return paths


# ---------------------------------------------------------------------------------------------
# YAML: hardware configs, robot mappings, robot files, start poses, training configs.


def laughs_flow(depth=9, width=9):
    """One flow value holding the billion-laughs chain: &l0 [lol x9], &l1 [*l0 x9], ..."""
    parts = ["&l0 [" + ", ".join(["lol"] * width) + "]"]
    for d in range(1, depth):
        parts.append("&l%d [" % d + ", ".join(["*l%d" % (d - 1)] * width) + "]")
    return "[" + ", ".join(parts) + "]"


def laughs_block_map(depth=9, width=9):
    """Mapping-shaped laughs under an unknown key, then used by alias as a value."""
    lines = ["zz_laughs:"]
    lines.append("  m0: &m0 {" + ", ".join("k%d: lol" % i for i in range(width)) + "}")
    for d in range(1, depth):
        lines.append("  m%d: &m%d {" % (d, d) + ", ".join("k%d: *m%d" % (i, d - 1) for i in range(width)) + "}")
    return "\n".join(lines) + "\n"


def first_scalar_key(text):
    """The first top-level `key: scalar` line (to put a bad value into): (line, key)."""
    for line in text.splitlines():
        m = re.match(r"^([A-Za-z_]+):[ \t]+([^#\s][^#]*?)\s*(#.*)?$", line)
        if m:
            return line, m.group(1)
    raise AssertionError("no top-level scalar key")


def yaml_truncations(data, fractions=(0.25, 0.5, 0.75)):
    """Cuts two characters into a block-mapping key (`  rate_hz:` -> `  ra`) near each fraction
    of the file: a plain scalar where a key must be is a syntax error, so every cut is invalid
    YAML (a cut at a line end could leave a shorter, valid file)."""
    keys = [m.start(2) for m in re.finditer(rb"^( *)([A-Za-z_][A-Za-z_0-9]*):", data, re.M)]
    out = []
    for f in fractions:
        k = min(keys, key=lambda i: abs(i - len(data) * f))
        out.append(("truncated_in_key_at_%d%%" % round(f * 100), data[: k + 2]))
    return out


def yaml_generic(text):
    """Corruptions that every YAML file must survive: (name, bytes). Each changes the file."""
    data = text.encode()
    line, key = first_scalar_key(text)
    bline, bkey = line.encode(), key.encode()
    value_end = len(re.match(r"^[A-Za-z_]+:[ \t]+[^#]*?(?=\s*(#|$))", line).group(0).encode())

    def on_line(new_line):
        assert bline in data
        return data.replace(bline, new_line, 1)

    out = [
        ("empty", b""),
        ("comment_only", b"# nothing here\n"),
        ("null_document", b"~\n"),
        ("top_level_list", b"- 1\n- 2\n"),
        ("top_level_scalar", b"42\n"),
        ("cut_inside_first_key", data[: data.index(bline) + 2]),
        ("unknown_top_key", data + b"\nbogus_key_xyz: 1\n"),
        ("duplicate_key_same_value", data + b"\n" + bline + b"\n"),
        ("non_utf8_in_key", on_line(bkey[:2] + b"\xff\xfe" + bline[2:])),
        ("non_utf8_value", on_line(bkey + b": \xc3\x28\xa0\xa1")),
        ("ff_fe_prefix", b"\xff\xfe" + data),
        ("nul_byte_in_value", on_line(bline[: value_end - 1] + b"\x00" + bline[value_end - 1 :])),
        ("nul_byte_after_value", on_line(bline[:value_end] + b"\x00" + bline[value_end:])),
        ("tab_indentation", data.replace(b"\n  ", b"\n\t")),
        ("unclosed_flow", data + b"\nextra: [1, 2, {a: \n"),
        ("billion_laughs_as_value", on_line((key + ": " + laughs_flow()).encode())),
        ("billion_laughs_unknown_key", data + b"\n" + laughs_block_map().encode()),
        ("billion_laughs_alias_value", laughs_block_map().encode() + on_line((key + ": *m8").encode())),
        ("alias_inside_own_anchor_list", on_line((key + ": &self [1, *self]").encode())),
        ("alias_inside_own_anchor_map", on_line((key + ": &self {a: *self}").encode())),
        ("deep_flow_list_100k", on_line((key + ": " + "[" * 100000 + "]" * 100000).encode())),
        ("deep_flow_map_50k", on_line((key + ": " + "{a: " * 50000 + "1" + "}" * 50000).encode())),
        ("deep_block_map_1500", on_line((key + ":\n" + "".join("  " * (i + 1) + "a:\n" for i in range(1500)) + "  " * 1501 + "1").encode())),
        ("huge_key_1MB", data + b"\n" + b"k" * 1000000 + b": 1\n"),
    ]
    out += yaml_truncations(data)
    return [(n, d) for n, d in out if d != data]


# Values that no number in a config may take: not finite, not a number, out of double range,
# the wrong type, not UTF-8 ("\udcff" is the raw byte 0xff through surrogateescape).
NOT_NUMBERS = [(".nan", ".nan"), (".inf", ".inf"), ("-.inf", "-.inf"), ("1e400", "1e400"),
               ("text", "abc"), ("list", "[1, 2]"), ("map", "{a: 1}"), ("empty", "''"),
               ("nonutf8", "\udcff\udcfe")]


def enc(text):
    return text.encode("utf-8", "surrogateescape")


def numeric_variants(text, key_values, extra):
    """For `key: value` texts (key_values: list of (old text, key)): every NOT_NUMBERS value for
    the first three, two of them (rotating) for the rest; plus the explicit `extra` list of
    (old text, label, new text)."""
    out = []
    for i, (old, key) in enumerate(key_values):
        chosen = NOT_NUMBERS if i < 3 else [NOT_NUMBERS[i % len(NOT_NUMBERS)], NOT_NUMBERS[(i + 4) % len(NOT_NUMBERS)]]
        for label, value in chosen:
            out.append(("%s=%s" % (key, label), enc(sub(text, old, key + ": " + value))))
    for old, label, new in extra:
        out.append((label, enc(sub(text, old, new))))
    return out


def yaml_cases():
    kind = "yaml"
    sim4_csv = os.path.join(BASE, "sim4.csv")
    wave = os.path.join(BASE, "wave.csv")
    traj200 = os.path.join(BASE, "traj200.csv")

    # -- hardware configs: sim.yaml played by hw run (dry run), and checked by hw check ------
    sim = read(SIM_YAML).decode()
    sim_numbers = [("rate_hz: 200", "rate_hz"), ("tracking_tolerance: 0.2", "tracking_tolerance"),
                   ("fault_deadline_s: 0.02", "fault_deadline_s"), ("max_attempts: 3", "max_attempts"),
                   ("seed: 1", "seed"), ("noise_stddev: 0.0", "noise_stddev"), ("latency_s: 0.0", "latency_s")]
    sim_extra = [
        # out-of-range values that are finite numbers
        ("rate_hz: 200", "rate_hz=0", "rate_hz: 0"), ("rate_hz: 200", "rate_hz=-1", "rate_hz: -1"),
        ("rate_hz: 200", "rate_hz=1e300", "rate_hz: 1e300"), ("rate_hz: 200", "rate_hz=-1e300", "rate_hz: -1e300"),
        ("rate_hz: 200", "rate_hz=5", "rate_hz: 5"), ("rate_hz: 200", "rate_hz=1e-300", "rate_hz: 1e-300"),
        ("rate_hz: 200", "rate_hz=0x10_string", "rate_hz: '200'"),
        ("tracking_tolerance: 0.2", "tracking_tolerance=-1", "tracking_tolerance: -1"),
        ("tracking_tolerance: 0.2", "tracking_tolerance=-1e300", "tracking_tolerance: -1e300"),
        ("fault_deadline_s: 0.02", "fault_deadline_s=-1e300", "fault_deadline_s: -1e300"),
        ("max_attempts: 3", "max_attempts=-1", "max_attempts: -1"),
        ("max_attempts: 3", "max_attempts=0", "max_attempts: 0"),
        ("max_attempts: 3", "max_attempts=2.5", "max_attempts: 2.5"),
        ("max_attempts: 3", "max_attempts=1e300", "max_attempts: 1e300"),
        ("max_attempts: 3", "max_attempts=huge_int", "max_attempts: 99999999999999999999999"),
        ("seed: 1", "seed=-1", "seed: -1"), ("seed: 1", "seed=1e300", "seed: 1e300"),
        ("noise_stddev: 0.0", "noise_stddev=-1e300", "noise_stddev: -1e300"),
        ("latency_s: 0.0", "latency_s=-1", "latency_s: -1"),
        ("latency_s: 0.0", "latency_s=-1e300", "latency_s: -1e300"),
        ("stop_mode: hold", "stop_mode=bogus", "stop_mode: explode"),
        ("backend: sim", "backend=bogus", "backend: warp_drive"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_lower=1e300", "lower: 1e300, upper: 1.57, velocity: 2.0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_upper=-1e300", "lower: -1.57, upper: -1e300, velocity: 2.0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_lower_gt_upper", "lower: 1.57, upper: -1.57, velocity: 2.0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_velocity=-1e300", "lower: -1.57, upper: 1.57, velocity: -1e300"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_velocity=0", "lower: -1.57, upper: 1.57, velocity: 0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_velocity=.nan", "lower: -1.57, upper: 1.57, velocity: .nan"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_lower=.inf", "lower: .inf, upper: 1.57, velocity: 2.0"),
        ("acceleration: 10.0}", "limits_acceleration=-1", "acceleration: -1}"),
        ("acceleration: 10.0}", "limits_acceleration=0", "acceleration: 0}"),
        ("acceleration: 10.0}", "limits_acceleration=1e400", "acceleration: 1e400}"),
        ("time_constant_s: 0.03}", "time_constant=-1", "time_constant_s: -1}"),
        ("time_constant_s: 0.03}", "time_constant=-1e300", "time_constant_s: -1e300}"),
        ("time_constant_s: 0.03}", "time_constant=.nan", "time_constant_s: .nan}"),
        ("- name: shoulder_roll", "duplicate_joint_name", "- name: shoulder_pitch"),
        ("- name: shoulder_roll", "empty_joint_name", "- name: ''"),
        ("- name: shoulder_roll", "joint_name_list", "- name: [a, b]"),
        ("sim: {time_constant_s: 0.03}", "unknown_nested_key", "sim: {time_constant_s: 0.03, bogus: 1}"),
        ("limits: {lower: -1.57", "typo_limits_key", "limts: {lower: -1.57"),
        ("joints:\n", "joints_empty_list", "joints: []\nunused_joints:\n"),
        ("joints:\n", "joints_scalar", "joints: 7\nunused_joints:\n"),
        ("executor:\n", "executor_list", "executor: [1, 2]\nunused_executor:\n"),
    ]
    hw_variants = yaml_generic(sim) + numeric_variants(sim, sim_numbers, sim_extra)
    for name, data in hw_variants:
        path = write(kind, "hw_sim_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name), data)
        add(kind, "reject", "hw run --hardware sim.yaml: " + name,
            lambda run, p=path: ["hw", "run", "--hardware", p, "--trajectory", sim4_csv, "--dry-run", "--log", run + "/log.csv"])
    # The same broken sim configs through `jl2p run` and `jl2p retarget --hardware` (a sample).
    for i, (name, data) in enumerate(hw_variants):
        if i % 4 != 0:
            continue
        path = write(kind, "hw_sim_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name), data)
        add(kind, "reject", "run --hardware sim.yaml: " + name,
            lambda run, p=path: ["run", "a person waves", "--robot", ROBOT, "--hardware", p, "--dry-run", "--csv", run + "/plan.csv"])
        add(kind, "reject", "retarget --hardware sim.yaml: " + name,
            lambda run, p=path: ["retarget", wave, "--robot", ROBOT, "--hardware", p, "--out", run + "/out.csv"])
    for label, p in special(".yaml").items():
        add(kind, "reject", "hw run --hardware " + label,
            lambda run, p=p: ["hw", "run", "--hardware", p, "--trajectory", sim4_csv, "--dry-run"])
        if label != "fifo":  # one FIFO case is enough (a hang costs the full timeout)
            add(kind, "reject", "run --hardware " + label,
                lambda run, p=p: ["run", "a person waves", "--robot", ROBOT, "--hardware", p, "--dry-run"])
    add(kind, "accept", "control: hw run --hardware copy of sim.yaml",
        lambda run, p=write(kind, "hw_sim_copy.yaml", sim): ["hw", "run", "--hardware", p, "--trajectory", sim4_csv, "--dry-run", "--log", run + "/log.csv"])
    add(kind, "accept", "control: run --hardware copy of sim.yaml",
        lambda run, p=write(kind, "hw_sim_copy.yaml", sim): ["run", "a person waves", "--robot", ROBOT, "--hardware", p, "--dry-run"])
    add(kind, "accept", "control: retarget --hardware copy of sim.yaml",
        lambda run, p=write(kind, "hw_sim_copy.yaml", sim): ["retarget", wave, "--robot", ROBOT, "--hardware", p, "--out", run + "/out.csv"])

    # Real-backend configs: checked with hw check --dry-run (never opens a bus).
    backends = {
        "dynamixel_x": ([("baud: 1000000", "baud"), ("id: 1\n", "id")], [
            ("baud: 1000000", "baud=0", "baud: 0"), ("baud: 1000000", "baud=123", "baud: 123"),
            ("baud: 1000000", "baud=-1", "baud: -1"), ("baud: 1000000", "baud=huge", "baud: 99999999999999999999"),
            ("id: 1\n", "id=-1", "id: -1\n"), ("id: 1\n", "id=300", "id: 300\n"), ("id: 1\n", "id=1e300", "id: 1e300\n"),
            ("id: 2\n", "id_duplicate", "id: 1\n"),
            ("id: 1\n", "cpr=0", "id: 1\n    counts_per_revolution: 0\n"),
            ("id: 1\n", "cpr=-4096", "id: 1\n    counts_per_revolution: -4096\n"),
            ("id: 1\n", "cpr=1e300", "id: 1\n    counts_per_revolution: 1e300\n"),
            ("direction: -1", "direction=0", "direction: 0"), ("direction: -1", "direction=2", "direction: 2"),
            ("zero_offset: 1024", "zero_offset=1e300", "zero_offset: 1e300"),
            ("zero_offset: 1024", "zero_offset=-1e300", "zero_offset: -1e300"),
            ("id: 1\n", "range_reversed", "id: 1\n    position_range: [4095, 0]\n"),
            ("id: 1\n", "range_three", "id: 1\n    position_range: [0, 1, 2]\n"),
            ("id: 1\n", "range_1e300", "id: 1\n    position_range: [0, 1e300]\n"),
            ("reply_timeout_s: 0.01", "reply_timeout=-1", "reply_timeout_s: -1"),
            ("reply_timeout_s: 0.01", "reply_timeout=.inf", "reply_timeout_s: .inf"),
            ("reply_timeout_s: 0.01", "reply_timeout=1e300", "reply_timeout_s: 1e300"),
            ("rate_hz: 100", "rate_hz=1e300", "rate_hz: 1e300"), ("rate_hz: 100", "rate_hz=0", "rate_hz: 0"),
            ("goal_position_size: 4", "goal_position_size=3", "goal_position_size: 3"),
            ("goal_position_size: 4", "goal_position_size=-1", "goal_position_size: -1"),
            ("velocity_unit_rpm: 0.229", "velocity_unit_rpm=0", "velocity_unit_rpm: 0"),
            ("offset: 17", "gpio_offset=-1", "offset: -1"), ("offset: 17", "gpio_offset=1e300", "offset: 1e300"),
            ("lower: 0.0, upper: 2.4", "limits_beyond_range", "lower: -100.0, upper: 2.4"),
        ]),
        "so100_feetech": ([], [("series: sts", "series=bogus", "series: xyz")]),
        "modbus_tcp": ([], []),
        "sim_faults": ([], []),
    }
    for base_name, (numbers, extra) in backends.items():
        text = read(os.path.join(HARDWARE, base_name + ".yaml")).decode()
        extra = [e for e in extra if e[0] in text]
        numbers = [n for n in numbers if n[0] in text]
        robot = ["--robot", "so100_arm"] if base_name == "so100_feetech" else []
        variants = yaml_generic(text) + numeric_variants(text, numbers, extra)
        for name, data in variants:
            path = write(kind, "hw_%s_%s.yaml" % (base_name, re.sub(r"[^A-Za-z0-9_.=-]", "_", name)), data)
            add(kind, "reject", "hw check --hardware %s.yaml: %s" % (base_name, name),
                lambda run, p=path, r=robot: ["hw", "check", "--hardware", p, "--dry-run"] + r)
        add(kind, "accept", "control: hw check --hardware copy of %s.yaml" % base_name,
            lambda run, p=write(kind, "hw_%s_copy.yaml" % base_name, text), r=robot: ["hw", "check", "--hardware", p, "--dry-run"] + r)

    # -- robot mapping (--robot FILE), its robot by absolute path ------------------------------
    mapping = read(os.path.join(ROBOTS, ROBOT + "_mapping.yaml")).decode()
    mapping = sub(mapping, "robot: upper_body_11dof.yaml", "robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"))
    map_extra = [
        ("damping: 0.1", "damping=-1", "damping: -1"), ("damping: 0.1", "damping=1e300", "damping: 1e300"),
        ("damping: 0.1", "damping=-1e300", "damping: -1e300"),
        ("singular_damping: 2", "singular_damping=-1e300", "singular_damping: -1e300"),
        ("weight: 1.0", "weight=-1", "weight: -1"), ("weight: 1.0", "weight=1e300", "weight: 1e300"),
        ("weight: 1.0", "weight=-1e300", "weight: -1e300"),
        ("torso_yaw: 2,", "posture=-1e300", "torso_yaw: -1e300,"),
        ("torso_yaw: 2,", "posture_unknown_joint", "no_such_joint: 2,"),
        ("base: fixed", "base=bogus", "base: hovering"),
        ("human: LW,", "unknown_human_joint", "human: XYZ,"),
        ("human: LW,", "nonutf8_human_joint", "human: L\udcffW,"),
        ("robot: l_hand,", "unknown_robot_link", "robot: no_link,"),
        ("robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot_missing_file", "robot: /nonexistent/robot.yaml"),
        ("robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot_dev_zero", "robot: /dev/zero"),
        ("robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot_is_folder", "robot: " + ROBOTS),
        ("robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot_is_itself", "robot: SELF"),
        ("targets:\n", "targets_empty", "targets: []\nunused_targets:\n"),
    ]
    map_numbers = [("damping: 0.1", "damping"), ("singular_damping: 2", "singular_damping"), ("weight: 1.0", "weight")]
    for name, data in yaml_generic(mapping) + numeric_variants(mapping, map_numbers, map_extra):
        fname = "mapping_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name)
        data = data.replace(b"robot: SELF", b"robot: " + os.path.join(INPUTS, kind, fname).encode())
        path = write(kind, fname, data)
        add(kind, "reject", "retarget --robot mapping.yaml: " + name,
            lambda run, p=path: ["retarget", wave, "--robot", p, "--out", run + "/out.csv"])
    for label, p in special(".yaml").items():
        if label != "fifo":
            add(kind, "reject", "retarget --robot " + label,
                lambda run, p=p: ["retarget", wave, "--robot", p, "--out", run + "/out.csv"])
            add(kind, "reject", "hw check --hardware " + label, lambda run, p=p: ["hw", "check", "--hardware", p, "--dry-run"])
    add(kind, "accept", "control: retarget --robot copy of the mapping",
        lambda run, p=write(kind, "mapping_copy.yaml", mapping): ["retarget", wave, "--robot", p, "--out", run + "/out.csv"])

    # -- robot files: through a mapping that names them, hw run --robot and robot urdf ---------
    robot = read(os.path.join(ROBOTS, ROBOT + ".yaml")).decode()
    robot_extra = [
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_lower_gt_upper", "lower: 1.57, upper: -1.57, velocity: 2.0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_lower=-1e300", "lower: -1e300, upper: 1.57, velocity: 2.0"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_velocity=-1e300", "lower: -1.57, upper: 1.57, velocity: -1e300"),
        ("lower: -1.57, upper: 1.57, velocity: 2.0", "limits_velocity=0", "lower: -1.57, upper: 1.57, velocity: 0"),
        ("acceleration: 8.0}", "limits_acceleration=-1", "acceleration: -1}"),
        ("axis: [0, 0, 1]", "axis_zero", "axis: [0, 0, 0]"),
        ("axis: [0, 0, 1]", "axis_1e300", "axis: [1e300, 1e300, 0]"),
        ("axis: [0, 0, 1]", "axis_nan", "axis: [.nan, 0, 1]"),
        ("axis: [0, 0, 1]", "axis_two", "axis: [0, 1]"),
        ("origin: {xyz: [0, 0, 0.10]}", "origin_1e300", "origin: {xyz: [0, 0, 1e300]}"),
        ("origin: {xyz: [0, 0, 0.10]}", "origin_1e30", "origin: {xyz: [1e30, 0, 0]}"),
        ("origin: {xyz: [0, 0, 0.10]}", "origin_inf", "origin: {xyz: [0, .inf, 0]}"),
        ("type: revolute", "type_bogus", "type: telescopic"),
        ("parent: base_link", "parent_unknown", "parent: nowhere"),
        ("parent: base_link\n    child: torso", "parent_is_child", "parent: torso\n    child: torso"),
        ("parent: torso\n    child: neck", "cycle", "parent: head\n    child: neck"),
        ("name: head_pan", "duplicate_joint", "name: torso_yaw"),
        ("root: base_link", "root_unknown", "root: no_such_link"),
    ]
    robot_numbers = [("velocity: 2.0", "velocity")]
    robot_variants = yaml_generic(robot) + numeric_variants(robot, robot_numbers, robot_extra)
    for i, (name, data) in enumerate(robot_variants):
        rpath = write(kind, "robot_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name), data)
        mpath = write(kind, "robot_%s_mapping.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name),
                      sub(mapping, "robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot: " + rpath))
        add(kind, "reject", "retarget --robot (mapping of a bad robot file): " + name,
            lambda run, p=mpath: ["retarget", wave, "--robot", p, "--out", run + "/out.csv"])
        add(kind, "reject", "hw run --robot robot.yaml: " + name,
            lambda run, p=rpath: ["hw", "run", "--robot", p, "--trajectory", traj200, "--dry-run"])
        if i % 3 == 0:
            add(kind, "reject", "robot urdf robot.yaml: " + name,
                lambda run, p=rpath: ["robot", "urdf", p, "--out", run + "/robot.urdf"])
    rcopy = write(kind, "robot_copy.yaml", robot)
    add(kind, "accept", "control: hw run --robot copy of the robot file",
        lambda run: ["hw", "run", "--robot", rcopy, "--trajectory", traj200, "--dry-run"])
    add(kind, "accept", "control: robot urdf copy of the robot file",
        lambda run: ["robot", "urdf", rcopy, "--out", run + "/robot.urdf"])
    add(kind, "accept", "control: retarget through a mapping of a copy of the robot file",
        lambda run, p=write(kind, "robot_copy_mapping.yaml", sub(mapping, "robot: " + os.path.join(ROBOTS, ROBOT + ".yaml"), "robot: " + rcopy)):
        ["retarget", wave, "--robot", p, "--out", run + "/out.csv"])

    # -- start poses (--start-pose YAML map of joint -> value) --------------------------------
    pose = read(os.path.join(BASE, "start_pose.yaml")).decode()
    pose_extra = [
        ("torso_yaw: 0.1", "value=1e300", "torso_yaw: 1e300"), ("torso_yaw: 0.1", "value=-1e300", "torso_yaw: -1e300"),
        ("torso_yaw: 0.1", "value=5_beyond_limit", "torso_yaw: 5"),
        ("torso_yaw: 0.1", "unknown_joint", "torso_yaw: 0.1\nno_such_joint: 0.1"),
        ("torso_yaw: 0.1", "missing_joint", "# torso_yaw removed"),
        ("torso_yaw: 0.1", "escaped_unicode_joint", "torso_yaw: 0.1\n\"\\xff\\xfe\": 0.1"),
        ("torso_yaw: 0.1", "raw_nonutf8_joint", "torso_yaw: 0.1\n\udcff\udcfe: 0.1"),
        ("torso_yaw: 0.1", "raw_nonutf8_value", "torso_yaw: 0.\udcff"),
    ]
    pose_numbers = [("torso_yaw: 0.1", "torso_yaw"), ("head_pan: 0.1", "head_pan"), ("l_elbow: -0.2", "l_elbow")]
    for name, data in yaml_generic(pose) + numeric_variants(pose, pose_numbers, []) + \
            [(l, enc(sub(pose, o, n))) for o, l, n in pose_extra]:
        path = write(kind, "pose_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name), data)
        add(kind, "reject", "retarget --start-pose pose.yaml: " + name,
            lambda run, p=path: ["retarget", wave, "--robot", ROBOT, "--start-pose", p, "--out", run + "/out.csv"])
    for label, p in special(".yaml").items():
        if label != "fifo":
            add(kind, "reject", "retarget --start-pose " + label,
                lambda run, p=p: ["retarget", wave, "--robot", ROBOT, "--start-pose", p, "--out", run + "/out.csv"])
    add(kind, "accept", "control: retarget --start-pose pose.yaml",
        lambda run: ["retarget", wave, "--robot", ROBOT, "--start-pose", os.path.join(BASE, "start_pose.yaml"), "--out", run + "/out.csv"])
    # One-row CSV start poses.
    pcsv = read(os.path.join(BASE, "start_pose.csv")).decode()
    header, row = pcsv.splitlines()[:2]
    pose_csv_variants = [
        ("two_rows", pcsv + row + "\n"), ("no_rows", header + "\n"), ("nan", pcsv.replace("0.1", "nan", 1)),
        ("1e400", pcsv.replace("0.1", "1e400", 1)), ("1e300", pcsv.replace("0.1", "1e300", 1)),
        ("short_row", header + "\n" + row.rsplit(",", 1)[0] + "\n"),
        ("nonutf8_column", pcsv.replace("torso_yaw", "torso\udcff\udcfe", 1)), ("empty", ""),
        ("unknown_column", pcsv.replace("torso_yaw", "no_such_joint", 1)),
    ]
    for name, text in pose_csv_variants:
        path = write(kind, "pose_%s.csv" % name, enc(text))
        add(kind, "reject", "retarget --start-pose pose.csv: " + name,
            lambda run, p=path: ["retarget", wave, "--robot", ROBOT, "--start-pose", p, "--out", run + "/out.csv"])
    add(kind, "accept", "control: retarget --start-pose pose.csv",
        lambda run: ["retarget", wave, "--robot", ROBOT, "--start-pose", os.path.join(BASE, "start_pose.csv"), "--out", run + "/out.csv"])

    # -- training configs (train --config), tiny runs -----------------------------------------
    train = read(os.path.join(REPO, "config", "train", "jl2p_procedural.yaml")).decode()
    corpus = os.path.join(BASE, "corpus")
    tiny = ["--max-epochs", "1", "--max-samples", "8", "--hidden", "8"]
    train_numbers = [(m.group(0), m.group(1)) for m in re.finditer(r"^(learning_rate|batch_size|window|lr_decay|patience):\s*[-0-9.e]+", train, re.M)]
    train_extra = [(train_numbers[0][0], train_numbers[0][1] + "=-1e300", train_numbers[0][1] + ": -1e300")] if train_numbers else []
    train_extra += [(m.group(0), m.group(1) + "=-1", m.group(1) + ": -1") for m in re.finditer(r"^(batch_size|window):\s*[0-9]+", train, re.M)]
    for name, data in yaml_generic(train) + numeric_variants(train, train_numbers, train_extra):
        path = write(kind, "train_%s.yaml" % re.sub(r"[^A-Za-z0-9_.=-]", "_", name), data)
        add(kind, "reject", "train --config train.yaml: " + name,
            lambda run, p=path: ["train", "--data", corpus, "--config", p, "--out", run + "/m.jl2pmodel"] + tiny)
    add(kind, "accept", "control: train --config copy of jl2p_procedural.yaml (tiny)",
        lambda run, p=write(kind, "train_copy.yaml", train): ["train", "--data", corpus, "--config", p, "--out", run + "/m.jl2pmodel"] + tiny)


# ---------------------------------------------------------------------------------------------
# Human motion files: .csv, .json, .bvh, .xml (MMM), .npy.

def motion_cases():
    kind = "motion"
    variants = []  # (file name, bytes, also render/plot it)

    # jl2p motion CSV: coordinates, fps comment, time column, names, shape.
    wave_csv = read(os.path.join(BASE, "wave.csv")).decode()
    lines = wave_csv.splitlines(keepends=True)
    comment, header, rows = lines[0], lines[1], lines[2:]
    cells = rows[5].rstrip("\n").split(",")

    def with_cell(row, col, value):
        r = rows[row].rstrip("\n").split(",")
        r[col] = value
        return "".join([comment, header] + rows[:row] + [",".join(r) + "\n"] + rows[row + 1 :])

    for value in ["nan", "NaN", "inf", "-inf", "1e30", "-1e30", "1e400", "abc", "", "0x10", "1e7"]:
        variants.append(("csv_cell_%s.csv" % (value or "empty"), with_cell(5, 7, value), value in ("nan", "inf", "1e30")))
    variants.append(("csv_root_1e30.csv", with_cell(3, 2, "1e30"), False))
    variants.append(("csv_time_nan.csv", with_cell(4, 1, "nan"), False))
    for fps in ["0", "-1", "1e-30", "1e30", "nan", "inf", "abc", "0.5", "2001"]:
        variants.append(("csv_fps_%s.csv" % fps, wave_csv.replace("fps: 12.5", "fps: " + fps, 1), fps in ("0", "1e-30", "1e30")))
    variants.append(("csv_units_furlongs.csv", wave_csv.replace("units: mm", "units: furlongs", 1), False))
    # time column not increasing, duplicated, negative
    t = [r.split(",", 2) for r in rows]
    swapped = rows[:]
    swapped[3], swapped[4] = rows[4], rows[3]
    variants.append(("csv_times_swapped.csv", "".join([comment, header] + swapped), False))
    variants.append(("csv_time_repeated.csv", with_cell(4, 1, t[3][1]), False))
    variants.append(("csv_time_scaled_1e-9.csv", "".join([comment, header] + [",".join([p[0], repr(float(p[1]) * 1e-9), p[2]]) for p in t]), False))
    variants.append(("csv_header_only.csv", comment + header, True))
    variants.append(("csv_missing_column.csv", "".join([comment, header.rsplit(",", 1)[0] + "\n"] + [r.rsplit(",", 1)[0] + "\n" for r in rows]), False))
    variants.append(("csv_extra_cell.csv", "".join([comment, header] + rows[:3] + [rows[3].rstrip("\n") + ",1\n"] + rows[4:]), False))
    variants.append(("csv_short_row.csv", "".join([comment, header] + rows[:3] + [rows[3].rsplit(",", 1)[0] + "\n"] + rows[4:]), False))
    variants.append(("csv_duplicate_column.csv", wave_csv.replace("LW_x", "LE_x", 1), False))
    variants.append(("csv_unknown_column.csv", wave_csv.replace("LW_x", "QQ_x", 1), False))
    variants.append(("csv_nonutf8_column.csv", wave_csv.replace("LW_x", "L\udcff\udcfe_x", 1), True))
    for name, data in truncations(wave_csv.encode(), (0.0005,)) + csv_cuts(wave_csv.encode(), (0.3, 0.6, 0.99)) + digit_flips(wave_csv.encode(), 4, 11, len(comment) + len(header)) + \
            digit_flips(wave_csv.encode(), 3, 12, len(comment) + len(header), 0x40):
        variants.append(("csv_%s.csv" % name, data, False))

    # jl2p motion JSON
    wave_json = json.loads(read(os.path.join(BASE, "wave.json")))

    def jdump(doc):
        return json.dumps(doc, allow_nan=True)

    def jvar(name, fn, render=False):
        doc = json.loads(json.dumps(wave_json))
        fn(doc)
        variants.append(("json_%s.json" % name, jdump(doc), render))

    for fps in [0, -1, 1e-30, 1e30, "12.5", None, True, [12.5]]:
        jvar("fps_%s" % re.sub(r"\W", "_", str(fps)), lambda d, f=fps: d.__setitem__("fps", f), fps in (0, 1e30))
    variants.append(("json_fps_1e400.json", jdump(wave_json).replace('"fps": 12.5', '"fps": 1e400'), False))
    variants.append(("json_coord_1e400.json", jdump(wave_json).replace("909.1808494287186", "1e400", 1), False))
    variants.append(("json_coord_NaN.json", jdump(wave_json).replace("909.1808494287186", "NaN", 1), True))
    variants.append(("json_coord_Infinity.json", jdump(wave_json).replace("909.1808494287186", "Infinity", 1), False))
    jvar("coord_1e30", lambda d: d["frames"][3].__setitem__(4, 1e30), True)
    jvar("coord_string", lambda d: d["frames"][3].__setitem__(4, "1"))
    jvar("coord_null", lambda d: d["frames"][3].__setitem__(4, None))
    jvar("frame_short", lambda d: d["frames"][3].pop())
    jvar("frame_long", lambda d: d["frames"][3].append(0.0))
    jvar("frames_empty", lambda d: d.__setitem__("frames", []), True)
    jvar("frames_object", lambda d: d.__setitem__("frames", {"a": 1}))
    jvar("joints_0", lambda d: d.__setitem__("joints", 0))
    jvar("joints_-1", lambda d: d.__setitem__("joints", -1))
    jvar("joints_1e9", lambda d: d.__setitem__("joints", 1000000000))
    jvar("joints_1e19", lambda d: d.__setitem__("joints", 10**19))
    jvar("units_cm", lambda d: d.__setitem__("units", "cm"))
    jvar("units_furlongs", lambda d: d.__setitem__("units", "furlongs"))
    jvar("up_axis_w", lambda d: d.__setitem__("up_axis", "w"))
    jvar("version_2", lambda d: d.__setitem__("version", 2))
    jvar("version_string", lambda d: d.__setitem__("version", "1"))
    jvar("format_other", lambda d: d.__setitem__("format", "jl2p joint trajectory"))
    jvar("empty_object", lambda d: (d.clear()))
    variants.append(("json_top_array.json", "[1, 2, 3]", False))
    variants.append(("json_deep_nesting_100k.json", "[" * 100000 + "]" * 100000, False))
    variants.append(("json_deep_in_frames.json", jdump(wave_json).replace('"frames": [', '"frames": [' + "[" * 50000 + "]" * 50000 + ",", 1), False))
    variants.append(("json_trailing_garbage.json", jdump(wave_json) + "}}", False))
    variants.append(("json_nonutf8_key.json", jdump(wave_json).encode().replace(b'"up_axis"', b'"up\xff_axis"'), False))
    variants.append(("json_bom_utf16.json", b"\xff\xfe" + jdump(wave_json).encode(), False))
    for name, data in truncations(jdump(wave_json).encode(), (0.001, 0.5, 0.999)) + digit_flips(jdump(wave_json).encode(), 4, 21, 60):
        variants.append(("json_%s.json" % name, data, False))

    # BVH: frame time, frame count, offsets, channels, hierarchy depth, names.
    bvh = read(os.path.join(FUZZ, "bvh", "walk3.bvh")).decode()
    motion_at = bvh.index("MOTION")
    for ft in ["1e-30", "0", "-1", "nan", "1e30", "inf", "abc", "1e-400"]:
        variants.append(("bvh_frame_time_%s.bvh" % ft, bvh.replace("Frame Time: 0.08", "Frame Time: " + ft), ft in ("1e-30", "0")))
    for fr in ["0", "-1", "1000000000", "99999999999999999999", "2", "4", "abc"]:
        variants.append(("bvh_frames_%s.bvh" % fr, bvh.replace("Frames: 3", "Frames: " + fr), False))
    for off in ["1e30", "nan", "-1e30 1e30", "1e400"]:
        variants.append(("bvh_offset_%s.bvh" % off.replace(" ", "_"), bvh.replace("OFFSET 0 0.15011232932161087 0", "OFFSET 0 %s 0" % off.split()[0] if " " not in off else "OFFSET %s 0" % off, 1), off == "1e30"))
    variants.append(("bvh_root_offset_1e30.bvh", bvh.replace("OFFSET 0 0 0", "OFFSET 1e30 0 0", 1), False))
    for ch in ["CHANNELS 7 Zrotation Xrotation Yrotation", "CHANNELS -1 Zrotation Xrotation Yrotation",
               "CHANNELS 1000000000 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Wrotation",
               "CHANNELS 0"]:
        variants.append(("bvh_%s.bvh" % re.sub(r"\W+", "_", ch)[:40], bvh.replace("CHANNELS 3 Zrotation Xrotation Yrotation", ch, 1), False))
    data_lines = bvh[motion_at:].splitlines(keepends=True)
    head = bvh[:motion_at] + "".join(data_lines[:3])
    variants.append(("bvh_motion_nan.bvh", head + data_lines[3].replace("0.9926420832031838", "nan", 1) + "".join(data_lines[4:]), True))
    variants.append(("bvh_motion_inf.bvh", head + data_lines[3].replace("0.9926420832031838", "inf", 1) + "".join(data_lines[4:]), False))
    variants.append(("bvh_motion_1e30.bvh", head + data_lines[3].replace("0.9926420832031838", "1e30", 1) + "".join(data_lines[4:]), False))
    variants.append(("bvh_motion_short_line.bvh", head + data_lines[3].rsplit(" ", 3)[0] + "\n" + "".join(data_lines[4:]), False))
    variants.append(("bvh_motion_long_line.bvh", head + data_lines[3].rstrip("\n") + " 0 0 0\n" + "".join(data_lines[4:]), False))
    variants.append(("bvh_no_motion.bvh", bvh[:motion_at], False))
    variants.append(("bvh_no_hierarchy.bvh", bvh[motion_at:], False))
    variants.append(("bvh_nonutf8_joint.bvh", bvh.replace("JOINT BP", "JOINT B\udcffP", 1), True))
    variants.append(("bvh_duplicate_joint.bvh", bvh.replace("JOINT BT", "JOINT BP", 1), False))
    variants.append(("bvh_unbalanced_brace.bvh", bvh.replace("{", "", 2), False))
    deep = "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n" + \
        "".join("JOINT j%d\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n" % i for i in range(20000)) + \
        "End Site\n{\nOFFSET 0 1 0\n}\n" + "}\n" * 20001 + "MOTION\nFrames: 1\nFrame Time: 0.08\n" + " ".join(["0"] * (6 + 3 * 20000)) + "\n"
    variants.append(("bvh_deep_hierarchy_20000.bvh", deep, False))
    for name, data in truncations(bvh.encode(), (0.1, 0.5, 0.95)) + digit_flips(bvh.encode(), 4, 31, bvh.index("Frame Time") + 20):
        variants.append(("bvh_%s.bvh" % name, data, False))

    # KIT-ML MMM XML: timesteps (scaled, decreasing, NaN), values, model height, XML itself.
    for src_name, src in [("two", os.path.join(FUZZ, "mmm_motion", "00001_two_frames.xml")), ("kit", KIT_MMM)]:
        xml = read(src).decode()
        steps = re.findall(r"<Timestep>([^<]*)</Timestep>", xml)

        def retime(fn, xml=xml):
            it = iter(range(10**9))
            return re.sub(r"<Timestep>([^<]*)</Timestep>", lambda m: "<Timestep>%r</Timestep>" % fn(float(m.group(1)), next(it)), xml)

        variants.append(("mmm_%s_timesteps_x1e-9.xml" % src_name, retime(lambda t, i: t * 1e-9), src_name == "kit"))
        variants.append(("mmm_%s_timesteps_x1e9.xml" % src_name, retime(lambda t, i: t * 1e9), False))
        variants.append(("mmm_%s_timesteps_decreasing.xml" % src_name, retime(lambda t, i: -t), False))
        variants.append(("mmm_%s_timesteps_all_zero.xml" % src_name, retime(lambda t, i: 0.0), False))
        variants.append(("mmm_%s_timestep_nan.xml" % src_name, retime(lambda t, i: float("nan") if i == 1 else t), False))
        variants.append(("mmm_%s_timesteps_reversed_pair.xml" % src_name, retime(lambda t, i: float(steps[1]) if i == 0 else (float(steps[0]) if i == 1 else t)), False))
        variants.append(("mmm_%s_timestep_text.xml" % src_name, xml.replace("<Timestep>0.01</Timestep>", "<Timestep>soon</Timestep>", 1), False))
        if src_name == "two":
            variants.append(("mmm_two_height_0.xml", xml.replace("<Height>1.82</Height>", "<Height>0</Height>"), False))
            variants.append(("mmm_two_height_-1.xml", xml.replace("<Height>1.82</Height>", "<Height>-1</Height>"), False))
            variants.append(("mmm_two_height_1e30.xml", xml.replace("<Height>1.82</Height>", "<Height>1e30</Height>"), False))
            variants.append(("mmm_two_height_nan.xml", xml.replace("<Height>1.82</Height>", "<Height>nan</Height>"), False))
            variants.append(("mmm_two_root_1e30.xml", re.sub(r"<RootPosition>[^<]*</RootPosition>", "<RootPosition>1e30 0 0</RootPosition>", xml, 1), True))
            variants.append(("mmm_two_root_nan.xml", re.sub(r"<RootPosition>[^<]*</RootPosition>", "<RootPosition>nan 0 0</RootPosition>", xml, 1), False))
            variants.append(("mmm_two_joint_inf.xml", re.sub(r"<JointPosition>(\S+)", r"<JointPosition>inf", xml, 1), False))
            variants.append(("mmm_two_joint_values_short.xml", re.sub(r"<JointPosition>(\S+) (\S+) ", r"<JointPosition>", xml, 1), False))
            variants.append(("mmm_two_joint_order_empty.xml", re.sub(r"<JointOrder>.*?</JointOrder>", "<JointOrder></JointOrder>", xml, 1, re.S), False))
            variants.append(("mmm_two_joint_unknown.xml", xml.replace("name='BLNx_joint'", "name='XYZ_joint'", 1), False))
            variants.append(("mmm_two_joint_nonutf8.xml", xml.replace("name='BLNx_joint'", "name='BLN\udcffx_joint'", 1), False))
            variants.append(("mmm_two_joint_duplicate.xml", xml.replace("name='BLNy_joint'", "name='BLNx_joint'", 1), False))
            variants.append(("mmm_two_no_frames.xml", re.sub(r"<MotionFrames>.*</MotionFrames>", "<MotionFrames></MotionFrames>", xml, 1, re.S), False))
            variants.append(("mmm_two_unclosed.xml", xml.replace("</MMM>", ""), False))
            variants.append(("mmm_two_entity_laughs.xml", '<?xml version="1.0"?>\n<!DOCTYPE MMM [\n <!ENTITY a "lollollollollollollollollollol">\n' +
                             "".join(' <!ENTITY %s "%s">\n' % (chr(98 + i), ("&%s;" % chr(97 + i)) * 10) for i in range(8)) + "]>\n" +
                             xml.split("?>", 1)[1].replace("<Height>1.82</Height>", "<Height>&i;</Height>"), False))
            variants.append(("mmm_two_deep_nesting_around_root.xml", "<?xml version='1.0'?>" + "<a>" * 100000 + xml.split("?>", 1)[1] + "</a>" * 100000, False))
            variants.append(("mmm_two_not_mmm.xml", "<?xml version='1.0'?><html><body/></html>", False))
            joint_values = xml.index("<JointPosition>", xml.index("<MotionFrames>"))  # the first frame's values
            flips = [f for f in digit_flips(xml.encode(), 40, 41, joint_values)
                     if re.search(rb"<(JointPosition|RootPosition|RootRotation|Timestep)>[^<]*$", f[1][: int(f[0].rsplit("_", 1)[1]) + 1])][:4]
            for name, data in truncations(xml.encode(), (0.05, 0.5, 0.9)) + flips:
                variants.append(("mmm_two_%s.xml" % name, data, False))

    # HumanML3D .npy: header shapes, dtypes, magic, data.
    npy = read(os.path.join(FUZZ, "npy", "walk3_f4.npy"))
    hlen = struct.unpack("<H", npy[8:10])[0]
    header, body = npy[10 : 10 + hlen].decode("latin-1"), npy[10 + hlen :]
    shape = re.search(r"'shape': \(([^)]*)\)", header).group(1)
    frames, joints, _ = [int(x) for x in shape.split(",") if x.strip()]

    def npy_with(header_text, data=body, magic=b"\x93NUMPY\x01\x00"):
        h = header_text.rstrip("\n ")
        h = h + " " * ((64 - (10 + len(h) + 1) % 64) % 64) + "\n"
        return magic + struct.pack("<H", len(h)) + h.encode("latin-1") + data

    for label, new in [("huge", "1000000000000, %d, 3" % joints), ("huge_2", "4611686018427387904, %d, 3" % joints),
                       ("negative", "-1, %d, 3" % joints), ("negative_joints", "%d, -%d, 3" % (frames, joints)),
                       ("zero_frames", "0, %d, 3" % joints), ("more_frames_than_data", "1000, %d, 3" % joints),
                       ("fewer_frames_than_data", "1, %d, 3" % joints),
                       ("wrong_joints", "%d, %d, 3" % (frames * joints // 9, 9)), ("coords_4", "%d, %d, 4" % (frames, joints)),
                       ("2d", "%d, 3" % (frames * joints)), ("4d", "1, " + shape), ("overflow_product", "9223372036854775807, 9223372036854775807, 3"),
                       ("1e400", "1e400, %d, 3" % joints), ("text", "'a', %d, 3" % joints), ("empty_shape", "")]:
        variants.append(("npy_shape_%s.npy" % label, npy_with(header.replace("(" + shape + ")", "(" + new + ")")), False))
    for label, dt in [("complex", "<c16"), ("object", "|O"), ("int8", "|i1"), ("bogus", "<q9"), ("string", "|S8")]:
        variants.append(("npy_dtype_%s.npy" % label, npy_with(re.sub(r"'descr': '[^']*'", "'descr': '%s'" % dt, header)), False))
    variants.append(("npy_header_not_dict.npy", npy_with("[1, 2, 3]"), False))
    variants.append(("npy_header_nonutf8.npy", npy_with(header.replace("'descr'", "'de\xffscr'")), False))
    variants.append(("npy_header_len_huge.npy", npy[:8] + struct.pack("<H", 65535) + npy[10:], False))
    variants.append(("npy_bad_magic.npy", b"\x93NUMPX" + npy[6:], False))
    variants.append(("npy_version_9.npy", npy[:6] + b"\x09\x00" + npy[8:], False))
    variants.append(("npy_v2_header_len_4G.npy", b"\x93NUMPY\x02\x00" + struct.pack("<I", 0xFFFFFFF0) + npy[10:], False))
    variants.append(("npy_truncated_data.npy", npy[: 10 + hlen + len(body) // 2], False))
    variants.append(("npy_truncated_header.npy", npy[:40], False))
    arr = np.load(os.path.join(FUZZ, "npy", "walk3_f4.npy"))
    for label, value in [("nan", np.nan), ("inf", np.inf), ("1e30", 1e30)]:
        a = arr.copy()
        a[1, 5, 1] = value
        variants.append(("npy_value_%s.npy" % label, npy_with(header, a.astype(arr.dtype).tobytes()), label == "nan"))

    for fname, data, also_view in variants:
        path = write(kind, fname, data.encode("utf-8", "surrogateescape") if isinstance(data, str) else data)
        add(kind, "reject", "retarget " + fname,
            lambda run, p=path: ["retarget", p, "--robot", ROBOT, "--out", run + "/out.csv"])
        if also_view:
            add(kind, "reject", "render " + fname, lambda run, p=path: ["render", p, "--out", run + "/view.html"])
            add(kind, "reject", "plot trajectory " + fname, lambda run, p=path: ["plot", "trajectory", p, "--out", run + "/path.png"])
            add(kind, "reject", "run --motion " + fname,
                lambda run, p=path: ["run", "--motion", p, "--robot", ROBOT, "--dry-run", "--csv", run + "/plan.csv"])
    for ext in [".csv", ".json", ".bvh", ".xml", ".npy"]:
        for label, p in special(ext).items():
            if label != "fifo" and not (label == "dev_zero" and ext != ".csv"):
                add(kind, "reject", "retarget %s as %s" % (label, ext),
                    lambda run, p=p: ["retarget", p, "--robot", ROBOT, "--out", run + "/out.csv"])

    # Valid controls: every base motion retargeted, rendered and plotted.
    controls = [os.path.join(BASE, "wave.csv"), os.path.join(BASE, "wave.json"), os.path.join(BASE, "wave.bvh"),
                os.path.join(FUZZ, "bvh", "walk3.bvh"), os.path.join(FUZZ, "mmm_motion", "00001_two_frames.xml"), KIT_MMM,
                os.path.join(FUZZ, "npy", "walk3_f4.npy"), os.path.join(FUZZ, "motion_text", "walk3.csv"),
                os.path.join(FUZZ, "motion_text", "walk3.json")]
    for p in controls:
        add(kind, "accept", "control: retarget " + os.path.basename(p), lambda run, p=p: ["retarget", p, "--robot", ROBOT, "--out", run + "/out.csv"])
    for p in controls[:3]:
        add(kind, "accept", "control: render " + os.path.basename(p), lambda run, p=p: ["render", p, "--out", run + "/view.html"])
        add(kind, "accept", "control: plot trajectory " + os.path.basename(p), lambda run, p=p: ["plot", "trajectory", p, "--out", run + "/path.png"])
    add(kind, "accept", "control: run --motion wave.csv", lambda run: ["run", "--motion", controls[0], "--robot", ROBOT, "--dry-run"])
    add(kind, "accept", "control: render wave.csv --robot", lambda run: ["render", controls[0], "--robot", ROBOT, "--out", run + "/view.html"])


# ---------------------------------------------------------------------------------------------
# Robot joint trajectories: run --trajectory (upper body), hw run --hardware sim.yaml (4 joints).

def trajectory_cases():
    kind = "trajectory"
    sim4 = os.path.join(BASE, "sim4.csv")
    cases = []  # (file name, bytes, which player)

    def csv_variants(text, prefix, player, limits):
        lines = text.splitlines(keepends=True)
        ncom = sum(1 for l in lines if l.startswith("#"))
        comments, header, rows = lines[:ncom], lines[ncom], lines[ncom + 1 :]
        cols = header.rstrip("\n").split(",")
        n = (len(cols) - 1) // 3
        vel0 = 1 + n

        def rows_map(fn):
            return "".join(comments + [header] + [fn(i, r.rstrip("\n").split(",")) + "\n" for i, r in enumerate(rows)])

        def set_cells(pred, col, value):
            return rows_map(lambda i, c: ",".join(c[:col] + [value(i, c[col]) if pred(i) else c[col]] + c[col + 1 :]))

        mid = len(rows) // 2
        out = [
            # velocity columns that lie: far beyond the joint's limit, the wrong sign, 1e30
            ("lying_velocity_x20", set_cells(lambda i: 0 < i < len(rows) - 1, vel0, lambda i, v: repr(20 * limits[0] * (1 if i % 2 else -1)))),
            ("lying_velocity_1e30", set_cells(lambda i: i == mid, vel0, lambda i, v: "1e30")),
            ("lying_velocity_sign", set_cells(lambda i: True, vel0 + 1, lambda i, v: repr(-5 * float(v)) if float(v) else "3.0")),
            ("lying_acceleration_1e30", set_cells(lambda i: i == mid, 1 + 2 * n, lambda i, v: "1e30")),
            ("velocity_nan", set_cells(lambda i: i == mid, vel0, lambda i, v: "nan")),
            # units comments
            ("units_grad", text.replace("revolute joints rad,", "revolute joints grad,", 1)),
            ("units_turns", text.replace("revolute joints rad,", "revolute joints turns,", 1)),
            ("units_deg_and_rad", text.replace("revolute joints rad,", "revolute joints deg, rad,", 1)),
            ("units_nonutf8", text.replace("revolute joints rad,", "revolute joints r\udcffad,", 1)),
            ("format_version_2", text.replace("format 1", "format 2", 1)),
            ("prismatic_unknown_joint", text.replace("# units", "# prismatic joints: no_such_joint\n# units", 1)),
            ("prismatic_revolute_joint", text.replace("# units", "# prismatic joints: %s\n# units" % cols[1], 1)),
            # numbers
            ("position_nan", set_cells(lambda i: i == mid, 1, lambda i, v: "nan")),
            ("position_inf", set_cells(lambda i: i == mid, 1, lambda i, v: "inf")),
            ("position_1e400", set_cells(lambda i: i == mid, 1, lambda i, v: "1e400")),
            ("position_1e300", set_cells(lambda i: i == mid, 1, lambda i, v: "1e300")),
            ("position_beyond_limit", set_cells(lambda i: i > mid, 1, lambda i, v: "5.0")),
            ("position_text", set_cells(lambda i: i == mid, 1, lambda i, v: "abc")),
            ("position_empty", set_cells(lambda i: i == mid, 1, lambda i, v: "")),
            # times
            ("time_nan", set_cells(lambda i: i == mid, 0, lambda i, v: "nan")),
            ("time_1e400", set_cells(lambda i: i == len(rows) - 1, 0, lambda i, v: "1e400")),
            ("times_swapped", "".join(comments + [header] + rows[:mid] + [rows[mid + 1], rows[mid]] + rows[mid + 2 :])),
            ("time_repeated", set_cells(lambda i: i == mid, 0, lambda i, v: rows[mid - 1].split(",")[0])),
            ("times_decreasing", set_cells(lambda i: True, 0, lambda i, v: repr(-float(v)))),
            ("times_all_zero", set_cells(lambda i: True, 0, lambda i, v: "0")),
            ("time_starts_negative", set_cells(lambda i: True, 0, lambda i, v: repr(float(v) - 1.0))),
            ("times_x1e-9", set_cells(lambda i: True, 0, lambda i, v: repr(float(v) * 1e-9))),
            ("last_time_1e9", set_cells(lambda i: i == len(rows) - 1, 0, lambda i, v: "1e9")),
            # shape and names
            ("header_only", "".join(comments + [header])),
            ("no_time_column", rows_map(lambda i, c: ",".join(c[1:])).replace(header, header.split(",", 1)[1], 1)),
            ("first_column_frame", text.replace("time_s,", "frame,", 1)),
            ("short_row", "".join(comments + [header] + rows[:mid] + [rows[mid].rsplit(",", 1)[0] + "\n"] + rows[mid + 1 :])),
            ("long_row", "".join(comments + [header] + rows[:mid] + [rows[mid].rstrip("\n") + ",0\n"] + rows[mid + 1 :])),
            ("duplicate_joint", text.replace(cols[2], cols[1]).replace(header, header.replace(cols[2], cols[1]), 1)),
            ("unknown_joint", text.replace(cols[1], "no_such_joint")),
            ("nonutf8_joint", text.replace(cols[1], cols[1][:3] + "\udcff\udcfe" + cols[1][3:])),
            ("empty_joint_name", text.replace(cols[1] + ",", ",", 1)),
            ("empty_file", ""),
        ]
        out = [(prefix + name, d.encode("utf-8", "surrogateescape"), player) for name, d in out]
        data = text.encode()
        start = len("".join(comments + [header]).encode())
        out += [(prefix + name, d, player) for name, d in truncations(data, (0.001,)) + csv_cuts(data, (0.5, 0.99))]
        out += [(prefix + name, d, player) for name, d in digit_flips(data, 3, 51 + len(prefix), start) + digit_flips(data, 2, 61 + len(prefix), start, 0x40)]
        return [(n + ".csv", d, p) for n, d, p in out]

    def json_variants(doc, prefix, player):
        def j(fn):
            d = json.loads(json.dumps(doc))
            fn(d)
            return json.dumps(d, allow_nan=True)

        steps = len(doc["times_s"])
        mid = steps // 2
        n = len(doc["joints"])
        text = json.dumps(doc)
        first_pos = json.dumps(doc["positions"][mid][0])
        out = [
            ("type_prismatic", j(lambda d: d["joints"][0].__setitem__("type", "prismatic"))),
            ("type_fixed", j(lambda d: d["joints"][0].__setitem__("type", "fixed"))),
            ("type_continuous", j(lambda d: d["joints"][0].__setitem__("type", "continuous"))),
            ("type_empty", j(lambda d: d["joints"][0].__setitem__("type", ""))),
            ("units_grad", j(lambda d: d["units"].__setitem__("revolute", "grad"))),
            ("units_time_ms", j(lambda d: d["units"].__setitem__("time", "ms"))),
            ("units_missing", j(lambda d: d.pop("units"))),
            ("version_2", j(lambda d: d.__setitem__("version", 2))),
            ("version_1.0", j(lambda d: d.__setitem__("version", 1.0))),
            ("format_motion", j(lambda d: d.__setitem__("format", "jl2p-motion"))),
            ("position_1e400", text.replace('"positions": [', '"positions": [' + json.dumps([[1e300] * n]).replace("1e+300", "1e400") + ",", 1)),
            ("position_1e400_in_place", j(lambda d: d["positions"][mid].__setitem__(0, 123456.789)).replace("123456.789", "1e400", 1)),
            ("position_NaN", j(lambda d: d["positions"][mid].__setitem__(0, float("nan")))),
            ("position_Infinity", j(lambda d: d["positions"][mid].__setitem__(0, float("inf")))),
            ("position_null", j(lambda d: d["positions"][mid].__setitem__(0, None))),
            ("position_string", j(lambda d: d["positions"][mid].__setitem__(0, "0.1"))),
            ("position_beyond_limit", j(lambda d: [d["positions"][k].__setitem__(0, 5.0) for k in range(mid, steps)])),
            ("velocity_lying_x20", j(lambda d: [d["velocities"][k].__setitem__(0, 40.0 * (1 if k % 2 else -1)) for k in range(1, steps - 1)])),
            ("velocity_1e400", j(lambda d: d["velocities"][mid].__setitem__(0, 123456.789)).replace("123456.789", "1e400", 1)),
            ("acceleration_NaN", j(lambda d: d["accelerations"][mid].__setitem__(0, float("nan")))),
            ("time_NaN", j(lambda d: d["times_s"].__setitem__(mid, float("nan")))),
            ("time_1e400", j(lambda d: d["times_s"].__setitem__(steps - 1, 123456.789)).replace("123456.789", "1e400", 1)),
            ("times_swapped", j(lambda d: d["times_s"].__setitem__(slice(mid, mid + 2), [d["times_s"][mid + 1], d["times_s"][mid]]))),
            ("times_decreasing", j(lambda d: d.__setitem__("times_s", [-t for t in d["times_s"]]))),
            ("times_all_zero", j(lambda d: d.__setitem__("times_s", [0.0] * steps))),
            ("last_time_1e9", j(lambda d: d["times_s"].__setitem__(steps - 1, 1e9))),
            ("times_fewer_than_rows", j(lambda d: d["times_s"].pop())),
            ("positions_more_rows", j(lambda d: d["positions"].append(d["positions"][-1]))),
            ("positions_row_short", j(lambda d: d["positions"][mid].pop())),
            ("positions_row_long", j(lambda d: d["positions"][mid].append(0.0))),
            ("joints_empty", j(lambda d: d.__setitem__("joints", []))),
            ("joint_duplicate", j(lambda d: d["joints"][1].__setitem__("name", d["joints"][0]["name"]))),
            ("joint_unknown", j(lambda d: d["joints"][0].__setitem__("name", "no_such_joint"))),
            ("joint_name_number", j(lambda d: d["joints"][0].__setitem__("name", 7))),
            ("limits_nan", j(lambda d: [jt.__setitem__("limits", {"lower": -1, "upper": 1, "velocity": 1, "acceleration": 1}) for jt in d["joints"]]).replace('"velocity": 1,', '"velocity": NaN,', 1)),
            ("limits_partial", j(lambda d: [jt.pop("limits", None) for jt in d["joints"][1:]] + [d["joints"][0].__setitem__("limits", {"lower": -1, "upper": 1, "velocity": 1, "acceleration": 1})])),
            ("limits_lower_gt_upper", j(lambda d: [jt.__setitem__("limits", {"lower": 1, "upper": -1, "velocity": 1, "acceleration": 1}) for jt in d["joints"]])),
            ("steps_huge_list_of_empty_rows", j(lambda d: d.__setitem__("positions", [[]] * 2000000))),
            ("deep_nesting_100k", text.replace('"times_s": [', '"times_s": [' + "[" * 100000 + "]" * 100000 + ",", 1)),
            ("nonutf8_joint", text.encode().replace(b'"name": "', b'"name": "\xff\xfe', 1)),
            ("not_object", "[]"),
            ("empty_file", ""),
        ]
        out = [(prefix + name, d if isinstance(d, bytes) else d.encode(), player) for name, d in out]
        data = text.encode()
        out += [(prefix + name, d, player) for name, d in truncations(data, (0.001, 0.5, 0.999))]
        out += [(prefix + name, d, player) for name, d in digit_flips(data, 3, 71 + len(prefix), text.index('"positions"'))]
        return [(n + ".json", d, p) for n, d, p in out]

    # upper_body_11dof at 200 Hz (retarget --rate 200), sim.yaml's 4 joints (made below)
    cases += csv_variants(read(os.path.join(BASE, "traj200.csv")).decode(), "ub_", "run", [2.0])
    cases += json_variants(json.loads(read(os.path.join(BASE, "traj200.json"))), "ub_", "run")
    cases += csv_variants(read(sim4).decode(), "sim4_", "hw", [2.0])
    cases += json_variants(json.loads(read(os.path.join(BASE, "sim4.json"))), "sim4_", "hw")

    def argv_for(player, path, run):
        if player == "run":
            return ["run", "--trajectory", path, "--robot", ROBOT, "--dry-run", "--log", run + "/log.csv"]
        return ["hw", "run", "--hardware", SIM_YAML, "--trajectory", path, "--dry-run", "--log", run + "/log.csv"]

    for i, (fname, data, player) in enumerate(cases):
        path = write(kind, fname, data)
        add(kind, "reject", "%s %s" % ("run --trajectory" if player == "run" else "hw run", fname),
            lambda run, p=path, pl=player: argv_for(pl, p, run))
        if i % 5 == 0 and player == "run":
            add(kind, "reject", "plot joints " + fname,
                lambda run, p=path: ["plot", "joints", p, "--robot", ROBOT, "--out", run + "/joints.png"])
    for ext in [".csv", ".json"]:
        for label, p in special(ext).items():
            if label != "fifo" and not (label == "dev_zero" and ext == ".json"):
                add(kind, "reject", "hw run --trajectory %s as %s" % (label, ext),
                    lambda run, p=p: ["hw", "run", "--hardware", SIM_YAML, "--trajectory", p, "--dry-run"])
                add(kind, "reject", "run --trajectory %s as %s" % (label, ext),
                    lambda run, p=p: ["run", "--trajectory", p, "--robot", ROBOT, "--dry-run"])
    add(kind, "reject", "hw run --trajectory of the wrong extension",
        lambda run: ["hw", "run", "--hardware", SIM_YAML, "--trajectory", SIM_YAML, "--dry-run"])

    # Controls: the valid trajectories, by both players; the 12.5 Hz one with --allow-limiting;
    # a long (300000-step, 25 min) trajectory for scale.
    for name in ["traj200.csv", "traj200.json", "plan.csv", "plan.json"]:
        add(kind, "accept", "control: run --trajectory " + name,
            lambda run, n=name: argv_for("run", os.path.join(BASE, n), run))
    add(kind, "accept", "control: run --trajectory traj.csv (12.5 Hz) --allow-limiting",
        lambda run: argv_for("run", os.path.join(BASE, "traj.csv"), run) + ["--allow-limiting"])
    add(kind, "accept", "control: run --trajectory traj.json (12.5 Hz) --allow-limiting",
        lambda run: argv_for("run", os.path.join(BASE, "traj.json"), run) + ["--allow-limiting"])
    for name in ["sim4.csv", "sim4.json", "sim4_positions_only.csv", "sim4_long.json"]:
        add(kind, "accept", "control: hw run " + name, lambda run, n=name: argv_for("hw", os.path.join(BASE, n), run))
    add(kind, "accept", "control: hw run --robot traj200.csv",
        lambda run: ["hw", "run", "--robot", ROBOT, "--trajectory", os.path.join(BASE, "traj200.csv"), "--dry-run"])
    add(kind, "accept", "control: plot joints traj200.csv",
        lambda run: ["plot", "joints", os.path.join(BASE, "traj200.csv"), "--robot", ROBOT, "--out", run + "/joints.png"])


# ---------------------------------------------------------------------------------------------
# Model files (.jl2pmodel): checksummed container; corrupt it, and forge counts with a good CRC.

def model_cases():
    kind = "model"
    model = read(MODEL)
    size = len(model)
    variants = []
    # bit flips: the header fields (magic, version, size, CRC) and seeded payload positions
    rng = random.Random(81)
    for off in [0, 7, 8, 11, 12, 19, 20, 23, 24, 40, 100] + sorted(rng.sample(range(24, size), 12)) + [size - 1]:
        for bit in ([0, 7] if off < 24 else [rng.randrange(8)]):
            m = bytearray(model)
            m[off] ^= 1 << bit
            variants.append(("bitflip_%d_bit%d" % (off, bit), bytes(m)))
    for n in [0, 1, 8, 12, 20, 23, 24, 25, 1000, size // 2, size - 8, size - 1]:
        variants.append(("truncated_to_%d" % n, model[:n]))
    variants.append(("appended_byte", model + b"\x00"))
    variants.append(("appended_copy", model + model))
    variants.append(("zeros_same_size", b"\x00" * size))
    variants.append(("only_magic", model[:8]))

    # Forged headers and payloads: fields rewritten and the CRC recomputed, so only the
    # reader's own checks stand between the bytes and an allocation.
    payload = model[24:]

    def forge(p, version=None, size_field=None):
        v = struct.unpack("<I", model[8:12])[0] if version is None else version
        s = len(p) if size_field is None else size_field
        return model[:8] + struct.pack("<IQI", v, s, zlib.crc32(p) & 0xFFFFFFFF) + p

    variants.append(("forged_version_0", forge(payload, version=0)))
    variants.append(("forged_version_1", forge(payload, version=1)))
    variants.append(("forged_version_999", forge(payload, version=999)))
    variants.append(("forged_size_2^63", forge(payload, size_field=1 << 63)))
    variants.append(("forged_size_2^64-1", forge(payload, size_field=(1 << 64) - 1)))
    variants.append(("forged_size_0", forge(payload, size_field=0)))
    variants.append(("forged_empty_payload", forge(b"")))
    variants.append(("forged_payload_truncated", forge(payload[: len(payload) // 3])))
    # u64 count fields near the payload start (the model kind string's length, sizes after it)
    for off in [0, 12, 20, 28, 36]:
        for label, value in [("2^62", 1 << 62), ("2^64-1", (1 << 64) - 1), ("2^32", 1 << 32)]:
            p = bytearray(payload)
            p[off : off + 8] = struct.pack("<Q", value)
            variants.append(("forged_count_at_%d=%s" % (off, label), forge(bytes(p))))
    p = bytearray(payload)
    p[8:12] = b"nope"
    variants.append(("forged_kind_nope", forge(bytes(p))))
    p = bytearray(payload)
    p[8:12] = b"pl\xffn"
    variants.append(("forged_kind_nonutf8", forge(bytes(p))))
    variants.append(("other_magic_corpus", read(os.path.join(BASE, "corpus", "normaliser.jl2pnorm"))))
    variants.append(("other_magic_dataset", read(os.path.join(BASE, "corpus", "val.jl2pds"))))
    variants.append(("json_text", b'{"model": "plan"}'))

    for name, data in variants:
        path = write(kind, "%s.jl2pmodel" % re.sub(r"[^A-Za-z0-9_=^-]", "_", name), data)
        add(kind, "reject", "generate --model " + name,
            lambda run, p=path: ["generate", "a person waves", "--model", p, "--out", run + "/out.csv"])
    # /dev/zero, /dev/null (through links named .jl2pmodel), a folder, a missing file, a FIFO
    for label, p in special(".jl2pmodel").items():
        add(kind, "reject", "generate --model " + label,
            lambda run, p=p: ["generate", "a person waves", "--model", p, "--out", run + "/out.csv"])
    # A few of the same through the other commands that load a model.
    for name in ["bitflip_100_bit0", "truncated_to_%d" % (size // 2), "forged_count_at_0=2^62"]:
        path = os.path.join(INPUTS, kind, "%s.jl2pmodel" % re.sub(r"[^A-Za-z0-9_=^-]", "_", name))
        add(kind, "reject", "run --model " + name,
            lambda run, p=path: ["run", "a person waves", "--model", p, "--robot", ROBOT, "--dry-run", "--csv", run + "/plan.csv"])
        add(kind, "reject", "eval --model " + name,
            lambda run, p=path: ["eval", "--model", p, "--data", os.path.join(BASE, "corpus"), "--out", run + "/eval"])
        add(kind, "reject", "render --model " + name,
            lambda run, p=path: ["render", "a person waves", "--model", p, "--out", run + "/view.html"])
    # Controls: a byte-for-byte copy of the model, each output format, the other commands.
    copy = write(kind, "copy.jl2pmodel", model)
    for ext in ["csv", "json", "bvh"]:
        add(kind, "accept", "control: generate --model copy --out ." + ext,
            lambda run, e=ext: ["generate", "a person waves", "--model", copy, "--out", run + "/out." + e])
    add(kind, "accept", "control: run --model copy", lambda run: ["run", "a person waves", "--model", copy, "--robot", ROBOT, "--dry-run"])
    add(kind, "accept", "control: render --model copy", lambda run: ["render", "a person waves", "--model", copy, "--out", run + "/view.html"])


# ---------------------------------------------------------------------------------------------
# Corpus folders for jl2p eval.

def corpus_cases():
    kind = "corpus"
    base = os.path.join(BASE, "corpus")
    meta = json.loads(read(os.path.join(base, "corpus.json")))
    cases = []

    def folder(name, meta_text=None, remove=(), replace=None):
        """A copy of the corpus with corpus.json replaced, files removed or rewritten."""
        d = os.path.join(INPUTS, kind, name)
        if os.path.exists(d):
            shutil.rmtree(d)
        shutil.copytree(base, d)
        if meta_text is not None:
            with open(os.path.join(d, "corpus.json"), "wb") as f:
                f.write(b(meta_text))
        for r in remove:
            p = os.path.join(d, r)
            shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
        for r, data in (replace or {}).items():
            p = os.path.join(d, r)
            if os.path.isdir(p):
                shutil.rmtree(p)
            elif os.path.lexists(p):
                os.remove(p)
            if data == "DIR":
                os.makedirs(p)
            elif isinstance(data, tuple) and data[0] == "LINK":
                os.symlink(data[1], p)
            else:
                with open(p, "wb") as f:
                    f.write(b(data))
        return d

    def m(fn):
        d = json.loads(json.dumps(meta))
        fn(d)
        return json.dumps(d, indent=1, allow_nan=True)

    text = json.dumps(meta, indent=1)
    variants = [
        ("fps_0", m(lambda d: d.__setitem__("fps", 0))),
        ("fps_-1", m(lambda d: d.__setitem__("fps", -1))),
        ("fps_1e-300", m(lambda d: d.__setitem__("fps", 1e-300))),
        ("fps_1e300", m(lambda d: d.__setitem__("fps", 1e300))),
        ("fps_1e400", text.replace('"fps": 12.5', '"fps": 1e400')),
        ("fps_NaN", m(lambda d: d.__setitem__("fps", float("nan")))),
        ("fps_string", m(lambda d: d.__setitem__("fps", "12.5"))),
        ("fps_null", m(lambda d: d.__setitem__("fps", None))),
        ("fps_8.333_disagrees_with_files", m(lambda d: d.__setitem__("fps", 8.333))),
        ("test_shares_train_file", m(lambda d: d["splits"]["test"].__setitem__("file", "train.jl2pds"))),
        ("val_shares_test_file", m(lambda d: d["splits"]["val"].__setitem__("file", "test.jl2pds"))),
        ("test_shares_file_via_dot_path", m(lambda d: d["splits"]["test"].__setitem__("file", "./train.jl2pds"))),
        ("test_file_absolute_dev_zero", m(lambda d: d["splits"]["test"].__setitem__("file", "/dev/zero"))),
        ("test_file_empty_name", m(lambda d: d["splits"]["test"].__setitem__("file", ""))),
        ("test_file_is_folder", m(lambda d: d["splits"]["test"].__setitem__("file", "splits"))),
        ("test_file_number", m(lambda d: d["splits"]["test"].__setitem__("file", 7))),
        ("test_split_missing", m(lambda d: d["splits"].pop("test"))),
        ("splits_missing", m(lambda d: d.pop("splits"))),
        ("splits_list", m(lambda d: d.__setitem__("splits", ["test"]))),
        ("frames_1e400", text.replace('"frames": 339', '"frames": 1e400')),
        ("frames_-1", m(lambda d: d["splits"]["test"].__setitem__("frames", -1))),
        ("frames_huge", m(lambda d: d["splits"]["test"].__setitem__("frames", 10**18))),
        ("frames_2^64", m(lambda d: d["splits"]["test"].__setitem__("frames", 2**64))),
        ("motions_wrong", m(lambda d: d["splits"]["test"].__setitem__("motions", 1000))),
        ("sentences_-1", m(lambda d: d["splits"]["test"].__setitem__("sentences", -1))),
        ("vocabulary_0", m(lambda d: d.__setitem__("vocabulary_size", 0))),
        ("vocabulary_1e400", text.replace('"vocabulary_size": 83', '"vocabulary_size": 1e400')),
        ("features_other", m(lambda d: d.__setitem__("features", "jl2p-69"))),
        ("version_2", m(lambda d: d.__setitem__("version", 2))),
        ("format_other", m(lambda d: d.__setitem__("format", "jl2p-motion"))),
        ("units_cm", m(lambda d: d.__setitem__("units", "cm"))),
        ("normaliser_missing_file", m(lambda d: d.__setitem__("normaliser", "nope.jl2pnorm"))),
        ("normaliser_dev_zero", m(lambda d: d.__setitem__("normaliser", "/dev/zero"))),
        ("bad_json_trailing_comma", text.rstrip().rstrip("}") + ",}"),
        ("bad_json_truncated", text[: len(text) // 2]),
        ("bad_json_empty", ""),
        ("bad_json_nonutf8", text.encode().replace(b"jl2p procedural", b"jl2p \xff\xfe procedural")),
        ("bad_json_array", "[]"),
        ("bad_json_deep_100k", text.replace('"source"', '"deep": ' + "[" * 100000 + "]" * 100000 + ', "source"', 1)),
        ("bad_json_duplicate_fps", text.replace('"fps": 12.5', '"fps": 12.5, "fps": 0')),
    ]
    for name, t in variants:
        cases.append((name, folder(name, t)))
    # files of the corpus: missing, corrupt, swapped, special
    test_ds = read(os.path.join(base, "test.jl2pds"))
    flip = bytearray(test_ds)
    flip[len(flip) // 2] ^= 0x10
    norm = bytearray(read(os.path.join(base, "normaliser.jl2pnorm")))
    norm[40] ^= 0x01
    cases += [
        ("missing_test_file", folder("missing_test_file", remove=["test.jl2pds"])),
        ("missing_corpus_json", folder("missing_corpus_json", remove=["corpus.json"])),
        ("missing_normaliser", folder("missing_normaliser", remove=["normaliser.jl2pnorm"])),
        ("test_file_bitflip", folder("test_file_bitflip", replace={"test.jl2pds": bytes(flip)})),
        ("test_file_truncated", folder("test_file_truncated", replace={"test.jl2pds": test_ds[: len(test_ds) // 2]})),
        ("test_file_empty", folder("test_file_empty", replace={"test.jl2pds": b""})),
        ("test_file_is_train_copy", folder("test_file_is_train_copy", replace={"test.jl2pds": read(os.path.join(base, "train.jl2pds"))})),
        ("test_file_symlink_to_train", folder("test_file_symlink_to_train", replace={"test.jl2pds": ("LINK", "train.jl2pds")})),
        ("test_file_dev_zero_link", folder("test_file_dev_zero_link", replace={"test.jl2pds": ("LINK", "/dev/zero")})),
        ("test_file_folder", folder("test_file_folder", replace={"test.jl2pds": "DIR"})),
        ("corpus_json_folder", folder("corpus_json_folder", replace={"corpus.json": "DIR"})),
        ("corpus_json_dev_zero_link", folder("corpus_json_dev_zero_link", replace={"corpus.json": ("LINK", "/dev/zero")})),
        ("normaliser_bitflip", folder("normaliser_bitflip", replace={"normaliser.jl2pnorm": bytes(norm)})),
        ("normaliser_is_dataset", folder("normaliser_is_dataset", replace={"normaliser.jl2pnorm": test_ds})),
    ]
    # eval (the shipped plan model, on the test split) and data stats for every variant; a tiny
    # train for those about what training reads (frame rate, format, normaliser, train/val)
    train_reads = re.compile(r"fps|version|format|units|features|vocabulary|normaliser|bad_json|splits_|corpus_json|val_shares|test_shares_train|is_train|to_train")
    for name, d in cases:
        add(kind, "reject", "eval --data corpus: " + name,
            lambda run, d=d: ["eval", "--model", MODEL, "--data", d, "--out", run + "/eval"])
        add(kind, "reject", "data stats corpus: " + name, lambda run, d=d: ["data", "stats", d])
        if train_reads.search(name):
            add(kind, "reject", "train --data corpus: " + name,
                lambda run, d=d: ["train", "--data", d, "--out", run + "/m.jl2pmodel", "--max-epochs", "1", "--max-samples", "8", "--hidden", "8"])
    # The corpus given as something that is not a folder.
    for label, p in [("a_file", os.path.join(base, "corpus.json")), ("dev_zero", "/dev/zero"), ("missing", os.path.join(INPUTS, "special", "does_not_exist")), ("empty_folder", os.path.join(INPUTS, "special", "a_folder.yaml"))]:
        add(kind, "reject", "eval --data " + label, lambda run, p=p: ["eval", "--model", MODEL, "--data", p, "--out", run + "/eval"])
    # Split choice: the compositional split missing, val pointing at train.
    d = folder("missing_compositional", remove=["test_compositional.jl2pds"])
    add(kind, "reject", "eval --split compositional with its file missing",
        lambda run: ["eval", "--model", MODEL, "--data", d, "--split", "compositional", "--out", run + "/eval"])
    d2 = folder("val_is_train", m(lambda x: x["splits"]["val"].__setitem__("file", "train.jl2pds")))
    add(kind, "reject", "eval --split val whose file is train's",
        lambda run: ["eval", "--model", MODEL, "--data", d2, "--split", "val", "--out", run + "/eval"])
    # Controls
    good = folder("copy")
    add(kind, "accept", "control: eval a copy of the corpus", lambda run: ["eval", "--model", MODEL, "--data", good, "--out", run + "/eval"])
    add(kind, "accept", "control: eval --split val", lambda run: ["eval", "--model", MODEL, "--data", good, "--split", "val"])
    add(kind, "accept", "control: eval --split compositional", lambda run: ["eval", "--model", MODEL, "--data", good, "--split", "compositional"])
    add(kind, "accept", "control: data stats", lambda run: ["data", "stats", good])
    add(kind, "accept", "control: train on a copy of the corpus (tiny)",
        lambda run: ["train", "--data", good, "--out", run + "/m.jl2pmodel", "--max-epochs", "1", "--max-samples", "8", "--hidden", "8"])
    add(kind, "accept", "control: eval the JL2P model", lambda run: ["eval", "--model", os.path.join(REPO, "models", "jl2p_procedural.jl2pmodel"), "--data", good])


# ---------------------------------------------------------------------------------------------
# Options: out-of-range numbers for every numeric option, and 5000-character paths.

BAD_NUMBERS = [("-1", "-1"), ("nan", "nan"), ("inf", "inf"), ("-inf", "-inf"), ("1e400", "1e400"),
               ("0x10", "0x10"), ("empty", ""), ("huge_int", "99999999999999999999999999"),
               ("5000_chars", "9" * 5000), ("text", "fast"), ("comma", "1,5"), ("1e-400", "1e-400")]


def options_cases():
    kind = "options"
    wave = os.path.join(BASE, "wave.csv")
    npy = os.path.join(FUZZ, "npy", "walk3_f4.npy")
    corpus = os.path.join(BASE, "corpus")
    traj = os.path.join(BASE, "sim4.csv")
    tiny = ["--max-epochs", "1", "--max-samples", "8", "--hidden", "8"]
    # command -> (argv before the option, {option: (just below range, just above range, a valid value)})
    commands = {
        "retarget": (lambda run: ["retarget", wave, "--robot", ROBOT, "--out", run + "/out.csv"],
                     {"--rate": ("0.999", "2000.001", "200")}),
        "retarget-lafan": (lambda run: ["retarget", wave, "--robot", "humanoid_20dof", "--out", run + "/out.csv", "--lafan", run + "/lafan.csv"],
                           {"--lafan-fps": ("0.5", "2001", "30")}),
        "retarget-npy": (lambda run: ["retarget", npy, "--robot", ROBOT, "--out", run + "/out.csv"],
                         {"--npy-fps": ("0.999", "1000.5", "20")}),
        "run": (lambda run: ["run", "a person waves", "--robot", ROBOT, "--dry-run", "--csv", run + "/plan.csv"],
                {"--seconds": ("0", "600.001", "3")}),
        "run-npy": (lambda run: ["run", "--motion", npy, "--robot", ROBOT, "--dry-run", "--csv", run + "/plan.csv"],
                    {"--npy-fps": ("0", "1001", "20")}),
        "generate": (lambda run: ["generate", "a person waves", "--out", run + "/out.csv"],
                     {"--seconds": ("0", "601", "2")}),
        "data synth": (lambda run: ["data", "synth", "--out", run + "/corpus"],
                       {"--count": ("0", "10000001", "10"), "--seed": (None, "9223372036854775808", "5"),
                        "--threads": ("0", "257", "1"), "--two-clauses": ("-0.001", "1.001", "0.5"),
                        "--fps": ("0.999", "1000.1", "25"), "--facing-sigma": ("-0.001", "10.001", "0"),
                        "--variation": ("-1", "2", "canonical"), "--phrasing": ("-1", "4", "kit"),
                        "--meanings": ("-1", "2", "commands")}),
        "train": (lambda run: ["train", "--data", corpus, "--out", run + "/m.jl2pmodel"],
                  {"--threads": ("0", "257", "1"), "--max-epochs": ("0", None, "1"),
                   "--budget-seconds": ("-0.001", "2592001", "1"), "--hidden": ("0", "8193", "8"),
                   "--max-samples": (None, "10000001", "8"), "--seed": (None, "9223372036854775808", "3")}),
        "eval": (lambda run: ["eval", "--model", MODEL, "--data", corpus, "--out", run + "/eval"],
                 {"--limit": (None, "10000001", "2"), "--threads": ("0", "257", "1"), "--duration": ("-1", "2", "truth")}),
        "hw run": (lambda run: ["hw", "run", "--hardware", SIM_YAML, "--trajectory", traj, "--dry-run", "--log", run + "/log.csv"],
                   {"--rate": ("9.99", "2000.01", "100")}),
        "render": (lambda run: ["render", wave, "--out", run + "/view.html", "--sheet", run + "/sheet.png"],
                   {"--key-frames": ("0", "65", "4")}),
        "render-npy": (lambda run: ["render", npy, "--out", run + "/view.html"],
                       {"--npy-fps": ("0.5", "1000.5", "20")}),
        "render-sentence": (lambda run: ["render", "a person waves", "--out", run + "/view.html"],
                            {"--seconds": ("0", "601", "2")}),
    }
    for command, (before, options) in commands.items():
        for option, (low, high, good) in options.items():
            extra = tiny if command == "train" and option not in ("--max-epochs", "--max-samples", "--hidden") else \
                (["--max-epochs", "1", "--hidden", "8"] if command == "train" else [])
            if command == "train" and option == "--max-samples":
                extra = ["--max-epochs", "1", "--hidden", "8"]
            if command == "train" and option == "--hidden":
                extra = ["--max-epochs", "1", "--max-samples", "8"]
            if command == "train" and option == "--max-epochs":
                extra = ["--max-samples", "8", "--hidden", "8"]
            values = list(BAD_NUMBERS)
            if option in ("--two-clauses", "--facing-sigma", "--budget-seconds"):
                values.remove(("1e-400", "1e-400"))  # underflows to 0, inside these ranges
            if low is not None:
                values.append(("below_range", low))
            if high is not None:
                values.append(("above_range", high))
            for label, value in values:
                add(kind, "reject", "%s %s %s" % (command, option, label),
                    lambda run, o=option, v=value, bf=before, e=extra: bf(run) + e + [o, v])
            add(kind, "reject", "%s %s given twice (second bad)" % (command, option),
                lambda run, o=option, g=good, bf=before, e=extra: bf(run) + e + [o, g, o, "nan"])
            add(kind, "reject", "%s %s without a value" % (command, option),
                lambda run, o=option, bf=before, e=extra: bf(run) + e + [o])
            add(kind, "accept", "control: %s %s %s" % (command, option, good),
                lambda run, o=option, g=good, bf=before, e=extra: bf(run) + e + [o, g])
    add(kind, "reject", "--log-level bogus", lambda run: ["--log-level", "loud", "version"])
    add(kind, "reject", "eval --fit without --robot", lambda run: ["eval", "--model", MODEL, "--data", corpus, "--fit", "time"])

    # 5000-character paths: one name of 5000 characters, and 25 folders of 200 characters.
    long_name = "a" * 5000
    long_nested = "/".join(["b" * 199] * 25)
    for label, path_of in [("one_5000_char_name", lambda run, ext: os.path.join(run, long_name + ext)),
                           ("nested_5000_chars", lambda run, ext: os.path.join(run, long_nested + ext))]:
        for option, argv, ext in [
            ("retarget --out", lambda run, p: ["retarget", wave, "--robot", ROBOT, "--out", p], ".csv"),
            ("retarget --lafan", lambda run, p: ["retarget", wave, "--robot", "humanoid_20dof", "--out", run + "/o.csv", "--lafan", p], ".csv"),
            ("retarget --robot", lambda run, p: ["retarget", wave, "--robot", p, "--out", run + "/o.csv"], ".yaml"),
            ("retarget --hardware", lambda run, p: ["retarget", wave, "--robot", ROBOT, "--hardware", p, "--out", run + "/o.csv"], ".yaml"),
            ("retarget --start-pose", lambda run, p: ["retarget", wave, "--robot", ROBOT, "--start-pose", p, "--out", run + "/o.csv"], ".yaml"),
            ("retarget motion", lambda run, p: ["retarget", p, "--robot", ROBOT, "--out", run + "/o.csv"], ".csv"),
            ("generate --out", lambda run, p: ["generate", "a person waves", "--out", p], ".csv"),
            ("generate --model", lambda run, p: ["generate", "a person waves", "--model", p, "--out", run + "/o.csv"], ".jl2pmodel"),
            ("generate --plan", lambda run, p: ["generate", "a person waves", "--out", run + "/o.csv", "--plan", p], ".json"),
            ("run --robot", lambda run, p: ["run", "a person waves", "--robot", p, "--dry-run"], ".yaml"),
            ("run --hardware", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--hardware", p, "--dry-run"], ".yaml"),
            ("run --model", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--model", p, "--dry-run"], ".jl2pmodel"),
            ("run --csv", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--dry-run", "--csv", p], ".csv"),
            ("run --log", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--dry-run", "--log", p], ".csv"),
            ("run --render", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--dry-run", "--render", p], ".html"),
            ("run --bag", lambda run, p: ["run", "a person waves", "--robot", ROBOT, "--dry-run", "--bag", p], ".bag"),
            ("run --trajectory", lambda run, p: ["run", "--trajectory", p, "--robot", ROBOT, "--dry-run"], ".csv"),
            ("hw run --hardware", lambda run, p: ["hw", "run", "--hardware", p, "--trajectory", traj, "--dry-run"], ".yaml"),
            ("hw run --trajectory", lambda run, p: ["hw", "run", "--hardware", SIM_YAML, "--trajectory", p, "--dry-run"], ".csv"),
            ("hw run --log", lambda run, p: ["hw", "run", "--hardware", SIM_YAML, "--trajectory", traj, "--dry-run", "--log", p], ".csv"),
            ("hw run --robot", lambda run, p: ["hw", "run", "--robot", p, "--trajectory", traj, "--dry-run"], ".yaml"),
            ("hw check --hardware", lambda run, p: ["hw", "check", "--hardware", p, "--dry-run"], ".yaml"),
            ("eval --model", lambda run, p: ["eval", "--model", p, "--data", corpus], ".jl2pmodel"),
            ("eval --data", lambda run, p: ["eval", "--model", MODEL, "--data", p], ""),
            ("eval --out", lambda run, p: ["eval", "--model", MODEL, "--data", corpus, "--out", p], ""),
            ("train --out", lambda run, p: ["train", "--data", corpus, "--out", p] + tiny, ".jl2pmodel"),
            ("train --config", lambda run, p: ["train", "--data", corpus, "--config", p, "--out", run + "/m.jl2pmodel"] + tiny, ".yaml"),
            ("train --checkpoint", lambda run, p: ["train", "--data", corpus, "--out", run + "/m.jl2pmodel", "--checkpoint", p] + tiny, ".ckpt"),
            ("data synth --out", lambda run, p: ["data", "synth", "--count", "10", "--out", p], ""),
            ("render --out", lambda run, p: ["render", wave, "--out", p], ".html"),
            ("render --sheet", lambda run, p: ["render", wave, "--sheet", p], ".png"),
            ("plot trajectory --out", lambda run, p: ["plot", "trajectory", wave, "--out", p], ".png"),
            ("plot joints --out", lambda run, p: ["plot", "joints", os.path.join(BASE, "traj200.csv"), "--out", p], ".png"),
            ("robot urdf --out", lambda run, p: ["robot", "urdf", ROBOT, "--out", p], ".urdf"),
        ]:
            add(kind, "reject", "%s: %s path" % (option, label), lambda run, a=argv, pf=path_of, e=ext: a(run, pf(run, e)))
    # Other path and extension mistakes
    add(kind, "reject", "retarget --out a .txt", lambda run: ["retarget", wave, "--robot", ROBOT, "--out", run + "/out.txt"])
    add(kind, "reject", "retarget --out an existing folder",
        lambda run: ["retarget", wave, "--robot", ROBOT, "--out", os.path.join(INPUTS, "special", "a_folder.csv")])
    add(kind, "reject", "retarget --out in a missing folder",
        lambda run: ["retarget", wave, "--robot", ROBOT, "--out", run + "/missing/out.csv"])
    add(kind, "reject", "retarget --out a non-UTF-8 name in a missing folder",
        lambda run: ["retarget", wave, "--robot", ROBOT, "--out", run.encode() + b"/missing/\xff\xfe.csv"])
    add(kind, "reject", "generate an empty sentence", lambda run: ["generate", "", "--out", run + "/o.csv"])
    add(kind, "reject", "generate a 5000-character sentence of nonsense", lambda run: ["generate", "zq " * 1700, "--out", run + "/o.csv"])
    add(kind, "reject", "generate a non-UTF-8 sentence", lambda run: ["generate", b"a person \xff\xfe waves", "--out", run + "/o.csv"])
    add(kind, "reject", "generate several sentences to one --out without {n}",
        lambda run: ["generate", "a person waves", "a person walks", "--out", run + "/o.csv"])
    add(kind, "accept", "control: generate several sentences with {n}",
        lambda run: ["generate", "a person waves", "a person walks", "--out", run + "/o{n}.csv"])
    add(kind, "accept", "control: data synth --count 10", lambda run: ["data", "synth", "--count", "10", "--out", run + "/corpus"])
    add(kind, "accept", "control: train tiny", lambda run: ["train", "--data", corpus, "--out", run + "/m.jl2pmodel"] + tiny)


def write_cases():
    with open(os.path.join(OUT, "cases.tsv"), "w") as f:
        for case_id, kind, expect, name, argv in CASES:
            f.write("%s\t%s\t%s\t%s\n" % (case_id, kind, expect, name.replace("\t", " ").replace("\n", " ")))
    argv_dir = os.path.join(OUT, "argv")
    os.makedirs(argv_dir, exist_ok=True)
    for case_id, kind, expect, name, argv in CASES:
        with open(os.path.join(argv_dir, case_id), "wb") as f:
            f.write(b"".join(b(a) + b"\x00" for a in argv))


def make_sim4():
    """A smooth 4 s trajectory for sim.yaml's joints at 200 Hz from where the sim starts, well
    within its limits, in CSV
    (positions, velocities, accelerations; and positions only) and JSON, plus a 300000-step one."""
    names = ["shoulder_pitch", "shoulder_roll", "elbow", "wrist"]
    amp = np.array([0.4, 0.3, 0.5, 0.4])
    t = np.arange(0, 801) / 200.0
    w = 2 * np.pi / 4.0
    start = np.array([0.0, 0.0, 1.2, 0.0])  # where the sim's joints are (elbow: mid-range)
    w = w / 2  # half a cosine: from the start, at rest, to start + amp, at rest
    pos = start + np.outer(1 - np.cos(w * t), amp) / 2
    vel = np.outer(np.sin(w * t) * w, amp) / 2
    acc = np.outer(np.cos(w * t) * w * w, amp) / 2

    def csv(with_derivatives):
        cols = ["time_s"] + names + ([n + "_velocity" for n in names] + [n + "_acceleration" for n in names] if with_derivatives else [])
        units = "rad, rad/s, rad/s^2" if with_derivatives else "rad"
        lines = ["# jl2p joint trajectory, format 1", "# units: time s; revolute joints %s; prismatic joints %s" % (units, "m, m/s, m/s^2" if with_derivatives else "m"), ",".join(cols)]
        for k in range(len(t)):
            vals = [t[k]] + list(pos[k]) + (list(vel[k]) + list(acc[k]) if with_derivatives else [])
            lines.append(",".join(repr(float(v)) for v in vals))
        return "\n".join(lines) + "\n"

    def doc(times, p, v=None, a=None):
        d = {"format": "jl2p joint trajectory", "version": 1, "units": {"time": "s", "revolute": "rad", "prismatic": "m"},
             "joints": [{"name": n, "type": "revolute"} for n in names], "times_s": [float(x) for x in times],
             "positions": p.tolist()}
        if v is not None:
            d["velocities"] = v.tolist()
            d["accelerations"] = a.tolist()
        return d

    write("base", "sim4.csv", csv(True))
    write("base", "sim4_positions_only.csv", csv(False))
    write("base", "sim4.json", json.dumps(doc(t, pos, vel, acc), indent=1))
    n = 300000
    long_t = np.arange(n) / 200.0
    long_p = start + np.outer(1 - np.cos(2 * np.pi * long_t / 20.0), amp) / 2
    write("base", "sim4_long.json", json.dumps(doc(long_t, np.round(long_p, 6))))

    # Start poses for upper_body_11dof (within its limits)
    joints = ["torso_yaw", "head_pan", "head_tilt", "l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
              "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow"]
    value = {j: (-0.2 if "elbow" in j else (-0.1 if j == "r_shoulder_roll" else 0.1)) for j in joints}
    write("base", "start_pose.yaml", "".join("%s: %s\n" % (j, value[j]) for j in joints))
    write("base", "start_pose.csv", ",".join(joints) + "\n" + ",".join(str(value[j]) for j in joints) + "\n")


def main():
    make_sim4()
    yaml_cases()
    motion_cases()
    trajectory_cases()
    model_cases()
    corpus_cases()
    options_cases()
    write_cases()
    counts = {}
    for c in CASES:
        counts[(c[1], c[2])] = counts.get((c[1], c[2]), 0) + 1
    print("adversarial_inputs: %d cases (%s)" % (len(CASES), ", ".join("%s %s %d" % (k, e, n) for (k, e), n in sorted(counts.items()))))


if __name__ == "__main__":
    main()
