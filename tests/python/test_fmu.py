"""The RailVehicle FMU in fmpy (pinned in requirements.txt): validation, the exported symbols,
simulate_fmu with input signals against `railhunt simulate`, FMU states, independence of
instances, misuse, physical failure, memory over many instantiations and the README snippet.

Simulated durations are short (at most 1 s): the suite checks the interface, the Rust tests and
the physics tests check the model.
"""

import json
import math
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2LastSuccessfulTime, fmi2Terminated
from fmpy.simulation import Input
from fmpy.validation import validate_fmu

from conftest import elf_sections

OUTPUTS = [f"wheelset[{i}].{c}" for i in range(1, 5) for c in ("y", "psi", "y_dot", "psi_dot")]
LOCALS = ["frame[1].y", "carbody.y", "carbody.s", "wheelset[1].left.derailment_quotient",
          "wheelset[1].right.vertical_force", "aero.side_force"]
STATES_FOR_BITS = OUTPUTS + ["frame[1].y", "frame[2].psi", "carbody.phi", "carbody.s",
                             "lateral_damper[1].y_h", "yaw_damper[2].left.y_s"]

DURATION = 1.0
STEP = 1e-3
#: Start without Newton's method so that the interface checks do not depend on it (the
#: quasi-static start has a test of its own).
CENTRED_START = {"start_from_quasi_static": False}


def scenario_signals(duration=DURATION):
    """A speed ramp from 250 to 330 km/h through the region of the paper's critical speeds
    (§4) and a 1 - cos crosswind gust of 15 m/s peak between 30 % and 70 % of the run."""
    time = np.linspace(0.0, duration, 101)
    speed = (250.0 + 80.0 * time / duration) / 3.6
    phase = np.clip((time / duration - 0.3) / 0.4, 0.0, 1.0)
    wind = 7.5 * (1.0 - np.cos(2.0 * np.pi * phase))
    signals = np.zeros(time.size, dtype=[("time", np.float64), ("vehicle.v", np.float64),
                                         ("wind.v", np.float64)])
    signals["time"], signals["vehicle.v"], signals["wind.v"] = time, speed, wind
    return signals


def input_at(signals, time):
    """The inputs fmpy's simulate_fmu applies at `time` (its own interpolation)."""
    table = np.stack([signals["vehicle.v"], signals["wind.v"]])
    values, _ = Input.interpolate(time=time, t=signals["time"], table=table, discrete=False,
                                  after_event=True)
    return [float(v) for v in values]


def start(slave, vrs, start_values, speed, wind):
    """setupExperiment, start values, initialization with the inputs at t = 0."""
    slave.setupExperiment(startTime=0.0)
    for name, value in start_values.items():
        if isinstance(value, bool):
            slave.setBoolean([vrs[name]], [value])
        else:
            slave.setReal([vrs[name]], [value])
    slave.enterInitializationMode()
    slave.setReal([vrs["vehicle.v"], vrs["wind.v"]], [speed, wind])
    slave.exitInitializationMode()


def test_fmpy_validate_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []
    completed = subprocess.run([sys.executable, "-m", "fmpy", "validate", fmu_path],
                               capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    assert "No problems found" in completed.stdout


#: The functions of fmi2Functions.h (FMI 2.0.4 §2.1 and §4.2): common and Co-Simulation.
FMI2_FUNCTIONS = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal", "fmi2GetInteger",
    "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean",
    "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
}


def defined_dynamic_symbols(path):
    """The defined global and weak symbols of the dynamic symbol table of an ELF64
    little-endian shared object: what `nm -D --defined-only` lists (ELF gABI, section header
    and symbol table layouts)."""
    data, sections = elf_sections(path)
    names = set()
    for _, kind, _, _, offset, size, link, _, _, symbol_size in sections:
        if kind != 11:  # SHT_DYNSYM
            continue
        strings = sections[link][4]
        for k in range(size // symbol_size):
            name, info, _, section_index, _, _ = struct.unpack_from(
                "<IBBHQQ", data, offset + k * symbol_size)
            if section_index == 0 or info >> 4 not in (1, 2) or name == 0:  # UNDEF; GLOBAL, WEAK
                continue
            start = strings + name
            names.add(data[start:data.index(b"\0", start)].decode())
    return names


def test_the_binary_exports_exactly_the_fmi2_functions(unzipped):
    library = Path(unzipped) / "binaries" / "linux64" / "RailVehicle.so"
    exported = defined_dynamic_symbols(library)
    assert exported == FMI2_FUNCTIONS, (sorted(exported - FMI2_FUNCTIONS),
                                        sorted(FMI2_FUNCTIONS - exported))
    if shutil.which("nm"):
        listed = subprocess.run(["nm", "-D", "--defined-only", str(library)], check=True,
                                capture_output=True, text=True).stdout.split()
        assert set(listed[2::3]) == FMI2_FUNCTIONS


def test_the_archive_holds_binary_resources_documentation_and_model_description(unzipped):
    root = Path(unzipped)
    for part in ["modelDescription.xml", "binaries/linux64/RailVehicle.so",
                 "documentation/index.html", "resources/profiles/MBench_S1002_v3.prw",
                 "resources/profiles/MBench_UIC60_v3.prr",
                 "resources/profiles/LICENSE-CONTACT-Apache-2.0.md"]:
        assert (root / part).is_file(), part
    html = (root / "documentation" / "index.html").read_text()
    assert "vehicle.wheelset.mass" in html and "wheelset[4].psi_dot" in html


#: Constant aerodynamic coefficients of the native comparison (the Table 2 row for a 10.7 m/s
#: centrifugal wind), given to the FMU as `aero.case = custom` and to `railhunt simulate` in its
#: parameter file, so that both sides state them.
COEFFICIENTS = {"lift": -0.02797, "side": 0.33856, "roll": 0.04379, "pitch": -0.058333,
                "yaw": -0.75349}
#: A ramp through the linear critical speed of the default vehicle on the default curve
#: (R 6000 m, h 0.06 m, the LMA/UIC60 pair: about 196 km/h with a 1.7 Hz mode, from
#: `railhunt::analysis::equilibrium::linear_critical_speed`).
RAMP_KMH = (170.0, 230.0)
#: The linear critical speed the ramp crosses, km/h (`railhunt critical-speed --case no-aero`).
CRITICAL_KMH = 196.2
GUST = (15.0, 0.3, 0.4)  # peak m/s, start s, length s


def native_signals(duration=DURATION, step=STEP):
    """The inputs of `railhunt simulate --speed 170:230 --gust 15:0.3:0.4` at every
    communication point, evaluated as the command line evaluates them (the same float
    operations), so that simulate_fmu's interpolation returns them exactly."""
    count = round(duration / step)
    signals = np.zeros(count + 1, dtype=[("time", np.float64), ("vehicle.v", np.float64),
                                         ("wind.v", np.float64)])
    start, end = RAMP_KMH[0] / 3.6, RAMP_KMH[1] / 3.6
    peak, gust_start, length = GUST
    for k in range(count + 1):
        t = k * step
        speed = start + (end - start) * min(max(t / duration, 0.0), 1.0)
        gust = 0.0
        if gust_start <= t <= gust_start + length:
            gust = 0.5 * peak * (1.0 - math.cos(2.0 * math.pi * (t - gust_start) / length))
        signals[k] = (t, speed, 0.0 + gust)
    return signals


def test_simulate_fmu_with_a_speed_ramp_through_the_critical_speed_and_a_gust_equals_railhunt_simulate(
        fmu_path, unzipped, railhunt_bin, tmp_path):
    shutil.copytree(Path(unzipped) / "resources" / "profiles", tmp_path / "profiles")
    configuration = {
        "profiles": {"wheel_left": "profiles/lma_analytic_sections.txt",
                     "wheel_right": "profiles/lma_analytic_sections.txt",
                     "rail_left": "profiles/MBench_UIC60_v3.prr",
                     "rail_right": "profiles/MBench_UIC60_v3.prr",
                     "rail_file_inclination": 1.0 / 40.0},
        "aero": {"model": dict(kind="constant", **COEFFICIENTS)},
    }
    (tmp_path / "run.json").write_text(json.dumps(configuration))
    completed = subprocess.run(
        [railhunt_bin, "simulate", "--config", str(tmp_path / "run.json"),
         "--speed", f"{RAMP_KMH[0]}:{RAMP_KMH[1]}", "--gust", ":".join(map(str, GUST)),
         "--duration", str(DURATION), "--output-interval", str(STEP),
         "--out", str(tmp_path / "native")],
        capture_output=True, text=True, timeout=600)
    assert completed.returncode == 0, completed.stderr
    csv_path = tmp_path / "native" / "simulation.csv"
    header = csv_path.read_text().splitlines()[0].split(",")
    table = np.loadtxt(csv_path, delimiter=",", skiprows=1)
    native = {name.split(" [")[0]: table[:, k] for k, name in enumerate(header)}

    start_values = {"aero.case": 9}
    start_values.update({f"aero.coefficients.{k}": v for k, v in COEFFICIENTS.items()})
    names = OUTPUTS + LOCALS
    result = simulate_fmu(fmu_path, stop_time=DURATION, step_size=STEP, output_interval=STEP,
                          start_values=start_values, input=native_signals(), output=names)

    np.testing.assert_array_equal(result["time"], native["time_s"])
    # The command line records with each sample the inputs held over the interval before it.
    np.testing.assert_array_equal(native["speed_m_per_s"][1:],
                                  native_signals()["vehicle.v"][:-1])
    compared = [name for name in names if name in native]
    compared += ["wheelset[1].left.derailment_quotient", "wheelset[1].right.vertical_force"]
    native_name = {"wheelset[1].left.derailment_quotient": "wheelset[1].left.Q_over_P",
                   "wheelset[1].right.vertical_force": "wheelset[1].right.P"}
    for name in compared:
        reference = native[native_name.get(name, name)]
        values = result[name]
        assert np.all(np.isfinite(values)), name
        scale = max(np.max(np.abs(reference)), 1e-300)
        assert np.max(np.abs(values - reference)) <= 1e-9 * scale, name
    assert len(compared) >= len(OUTPUTS) + 4
    assert np.ptp(result["wheelset[1].y"]) > 1e-5, "the gust and the disturbance move wheelset 1"
    speed_kmh = 3.6 * native["speed_m_per_s"]
    assert speed_kmh.min() < CRITICAL_KMH < speed_kmh.max(), "the ramp crosses the critical speed"


def test_states_restore_and_deserialise_to_a_bit_identical_continuation(master, vrs):
    signals = scenario_signals()
    references = [vrs[name] for name in STATES_FOR_BITS]
    slave = master.instantiate()
    start(slave, vrs, CENTRED_START, *input_at(signals, 0.0))
    time = 0.0
    for n in range(200):
        slave.setReal([vrs["vehicle.v"], vrs["wind.v"]], input_at(signals, time))
        slave.doStep(time, STEP)
        time = (n + 1) * STEP
    saved = slave.getFMUstate()
    serialized = slave.serializeFMUstate(saved)
    saved_time = time

    def continuation():
        t, rows = saved_time, []
        for n in range(200, 400):
            slave.setReal([vrs["vehicle.v"], vrs["wind.v"]], input_at(signals, t))
            slave.doStep(t, STEP)
            t = (n + 1) * STEP
            rows.append(slave.getReal(references))
        return np.array(rows)

    first = continuation()
    slave.setFMUstate(saved)
    np.testing.assert_array_equal(continuation(), first)
    slave.freeFMUstate(saved)

    restored = slave.deSerializeFMUstate(serialized)
    slave.setFMUstate(restored)
    slave.freeFMUstate(restored)
    np.testing.assert_array_equal(continuation(), first)

    other = master.instantiate("other")
    start(other, vrs, CENTRED_START, 70.0, 0.0)
    other_state = other.deSerializeFMUstate(serialized)
    other.setFMUstate(other_state)
    other.freeFMUstate(other_state)
    slave = other
    np.testing.assert_array_equal(continuation(), first)


def test_two_instances_in_one_process_are_independent(master, vrs):
    def alone(speed):
        slave = master.instantiate(f"alone {speed}")
        start(slave, vrs, CENTRED_START, speed, 0.0)
        rows = []
        for n in range(100):
            slave.doStep(n * STEP, STEP)
            rows.append(slave.getReal([vrs[name] for name in OUTPUTS]))
        slave.freeInstance()
        master.slaves.remove(slave)
        return np.array(rows)

    slow_alone, fast_alone = alone(50.0), alone(90.0)
    slow, fast = master.instantiate("slow"), master.instantiate("fast")
    start(slow, vrs, CENTRED_START, 50.0, 0.0)
    start(fast, vrs, CENTRED_START, 90.0, 0.0)
    slow_rows, fast_rows = [], []
    for n in range(100):
        fast.doStep(n * STEP, STEP)
        slow.doStep(n * STEP, STEP)
        slow_rows.append(slow.getReal([vrs[name] for name in OUTPUTS]))
        fast_rows.append(fast.getReal([vrs[name] for name in OUTPUTS]))
    np.testing.assert_array_equal(np.array(slow_rows), slow_alone)
    np.testing.assert_array_equal(np.array(fast_rows), fast_alone)
    assert not np.array_equal(slow_alone, fast_alone)


def expect_error(call, master, pattern):
    with pytest.raises(FMICallException) as raised:
        call()
    assert raised.value.status == fmi2Error
    assert re.search(pattern, master.last_message()), master.last_message()


def test_every_misuse_is_an_error_and_the_instance_goes_on(master, vrs):
    slave = master.instantiate()
    expect_error(lambda: slave.doStep(0.0, STEP), master, "fmi2DoStep called in state instantiated")
    expect_error(lambda: slave.getReal([vrs["wheelset[1].y"]]), master, "called in state instantiated")
    start(slave, vrs, CENTRED_START, 70.0, 0.0)
    expect_error(lambda: slave.getReal([999_999]), master, "value reference 999999 is not defined")
    expect_error(lambda: slave.getReal([0]), master, "value reference 0 is not defined")
    expect_error(lambda: slave.setReal([vrs["vehicle.v"]], [float("nan")]), master, "not finite")
    expect_error(lambda: slave.setReal([vrs["wind.v"]], [float("inf")]), master, "not finite")
    expect_error(lambda: slave.setReal([vrs["vehicle.v"]], [-5.0]), master, "outside the range")
    expect_error(lambda: slave.setReal([vrs["wheelset[1].y"]], [0.0]), master, "cannot be set")
    expect_error(lambda: slave.setReal([vrs["vehicle.car_body.mass"]], [1.0]), master,
                 "cannot be set in state stepComplete")
    expect_error(lambda: slave.getString([vrs["vehicle.v"]]), master, "not a String variable")
    expect_error(lambda: slave.doStep(0.0, 0.0), master, "must be > 0")
    expect_error(lambda: slave.doStep(0.0, -STEP), master, "must be > 0")
    expect_error(lambda: slave.doStep(0.25, STEP), master, "not the FMU's current time")
    expect_error(lambda: slave.doStep(0.0, float("nan")), master, "must be finite")
    expect_error(lambda: slave.deSerializeFMUstate(b"not a state at all, just bytes"), master,
                 "not a serialised state|too few|magic")
    expect_error(lambda: slave.exitInitializationMode(), master, "called in state stepComplete")
    assert slave.getReal([vrs["vehicle.v"]]) == [70.0]
    slave.doStep(0.0, STEP)
    assert all(math.isfinite(v) for v in slave.getReal([vrs[name] for name in OUTPUTS]))


def test_a_wrong_guid_or_missing_resources_refuse_instantiation(master, unzipped_copy):
    wrong = master.slave(guid="{00000000-0000-8000-8000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        wrong.instantiate(callbacks=master.callbacks)
    assert "does not match this binary's GUID" in master.last_message()
    wrong.freeLibrary()

    (Path(unzipped_copy) / "resources" / "profiles" / "lma_analytic_sections.txt").unlink()
    damaged = master.slave(unzipped=unzipped_copy)
    with pytest.raises(Exception, match="Failed to instantiate"):
        damaged.instantiate(callbacks=master.callbacks)
    assert "lacks profiles/lma_analytic_sections.txt" in master.last_message()

    (Path(unzipped_copy) / "resources" / "profiles").rename(Path(unzipped_copy) / "elsewhere")
    (Path(unzipped_copy) / "resources").rmdir()
    with pytest.raises(Exception, match="Failed to instantiate"):
        damaged.instantiate(callbacks=master.callbacks)
    assert "does not exist" in master.last_message()
    damaged.freeLibrary()


def test_a_missing_profile_file_is_an_initialization_error_naming_it(master, vrs):
    slave = master.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.setString([vrs["profiles.rail_right"]], ["profiles/no such rail.prr"])
    slave.enterInitializationMode()
    expect_error(slave.exitInitializationMode, master, "no such rail.prr")


def test_a_wheelset_leaving_the_contact_table_is_a_discard_that_ends_the_run(master, vrs):
    # Debug logging off: the reason of a discard reaches the logger all the same.
    slave = master.instantiate(logging_on=False)
    slave.setupExperiment(startTime=0.0)
    slave.setInteger([vrs["track.kind"]], [1])
    slave.setBoolean([vrs["start_from_quasi_static"]], [False])
    slave.setReal([vrs["contact_table.half_width"], vrs["disturbance.wheelset_lateral_displacement"],
                   vrs["disturbance.wheelset_lateral_velocity"]], [2e-3, 1.5e-3, 0.5])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    with pytest.raises(FMICallException) as raised:
        slave.doStep(0.0, 0.05)
    assert raised.value.status == fmi2Discard
    assert any(status == fmi2Discard and "left the contact table" in text
               for status, text in master.messages), master.messages
    reached = slave.getRealStatus(fmi2LastSuccessfulTime)
    assert 0.0 <= reached < 0.05
    assert slave.getBooleanStatus(fmi2Terminated)
    assert all(math.isfinite(v) for v in slave.getReal([vrs[name] for name in OUTPUTS]))


def resident_kib():
    status = Path("/proc/self/status").read_text()
    return int(re.search(r"VmRSS:\s+(\d+) kB", status).group(1))


def test_a_thousand_instantiate_and_free_cycles_do_not_grow_the_memory(master, vrs):
    slave = master.slave("cycles")

    def cycles(count, free=True, initialize=False):
        kept = []
        for _ in range(count):
            slave.instantiate(callbacks=master.callbacks)
            if initialize:
                slave.setupExperiment(startTime=0.0)
                slave.enterInitializationMode()
                slave.exitInitializationMode()
                slave.doStep(0.0, STEP)
            if free:
                slave.fmi2FreeInstance(slave.component)
            else:
                kept.append(slave.component)
            slave.component = None
        return kept

    cycles(100)
    before = resident_kib()
    cycles(1000)
    grown = resident_kib() - before
    # Control: the same measurement sees instances that are not freed (so a leak of one
    # instance per cycle could not hide below the threshold).
    before_leak = resident_kib()
    leaked = cycles(200, free=False)
    leaked_per_instance = (resident_kib() - before_leak) / len(leaked)
    for component in leaked:
        slave.fmi2FreeInstance(component)
    # Initialized instances (contact table, vehicle model, a step) are freed as completely.
    cycles(3, initialize=True)
    before_initialized = resident_kib()
    cycles(30, initialize=True)
    grown_initialized = resident_kib() - before_initialized
    slave.freeLibrary()
    assert leaked_per_instance * 1000 > 4 * 4096, \
        f"control: a leaked instance holds only {leaked_per_instance:.1f} KiB"
    assert grown < 4096, f"the resident set grew by {grown} KiB over 1000 cycles"
    assert grown_initialized < 4096, \
        f"the resident set grew by {grown_initialized} KiB over 30 initialized runs"


def test_the_default_experiment_starts_from_the_quasi_static_curving_state(fmu_path):
    result = simulate_fmu(fmu_path, stop_time=0.1, output_interval=STEP,
                          start_values={"disturbance.wheelset_lateral_displacement": 0.0},
                          output=OUTPUTS)
    for wheelset in range(1, 5):
        y = result[f"wheelset[{wheelset}].y"]
        assert y[0] > 0.0, "250 km/h is above the balance speed: the wheelsets sit outwards (+y)"
        assert np.max(np.abs(y - y[0])) < 1e-6, "the quasi-static state is an equilibrium"


def test_the_readme_fmpy_snippet_runs(fmu_path):
    """The `python` block of the README's FMU section, run as a user would from the root of
    the repository (with the FMU under test in place of target/fmu/RailVehicle.fmu)."""
    root = Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    section = readme[readme.index("<!-- BEGIN FMU SECTION"):readme.index("<!-- END FMU SECTION")]
    snippet = section.split("```python\n", 1)[1].split("```", 1)[0]
    assert "target/fmu/RailVehicle.fmu" in snippet
    snippet = snippet.replace("target/fmu/RailVehicle.fmu", fmu_path)
    completed = subprocess.run([sys.executable, "-c", snippet], cwd=root, capture_output=True,
                               text=True, timeout=300)
    assert completed.returncode == 0, completed.stderr
    match = re.fullmatch(r"largest y of wheelset 1: (-?\d+\.\d+) mm\n", completed.stdout)
    assert match, completed.stdout
    assert 0.0 < float(match.group(1)) < 12.0, "outwards on the curve, inside the contact table"
