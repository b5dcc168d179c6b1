"""Hostile input through ctypes (issue 13): each scenario runs in its own Python process with a
time limit, so that an abort or a hang of the FMU fails the test instead of the test runner.

The child drives the FMU with fmpy's FMU2Slave and prints one JSON line: the statuses it saw
and the FMU's last log message.
"""

import json
import subprocess
import sys
import textwrap

import pytest

#: Seconds a scenario may take; each needs well under one.
TIME_LIMIT = 120

CHILD_PRELUDE = textwrap.dedent(
    """
    import json, struct, sys, zlib
    from fmpy import read_model_description, calloc, free
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import (FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE,
                           fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE)

    unzipped = sys.argv[1]
    description = read_model_description(unzipped)
    vrs = {v.name: v.valueReference for v in description.modelVariables}
    messages = []

    def log(component, name, status, category, message):
        messages.append(message.decode("utf-8").replace("%%", "%"))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    slave = FMU2Slave(guid=description.guid, unzipDirectory=unzipped,
                      modelIdentifier=description.coSimulation.modelIdentifier,
                      instanceName="hostile")
    slave.instantiate(callbacks=callbacks)

    def status(call, *args):
        try:
            call(*args)
            return 0
        except FMICallException as error:
            return int(error.status)

    def initialize(reals=None):
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.setBoolean([vrs["start_from_quasi_static"]], [False])
        for name, value in (reals or {}).items():
            slave.setReal([vrs[name]], [value])
        return status(slave.exitInitializationMode)

    def report(**values):
        values["last"] = messages[-1] if messages else ""
        print(json.dumps(values))
    """
)

ERROR, DISCARD = 3, 2


def run_child(unzipped, body):
    completed = subprocess.run(
        [sys.executable, "-c", CHILD_PRELUDE + textwrap.dedent(body), unzipped],
        capture_output=True, text=True, timeout=TIME_LIMIT)
    assert completed.returncode == 0, completed.stdout + completed.stderr
    return json.loads(completed.stdout.strip().splitlines()[-1])


def test_a_contact_table_beyond_its_limits_is_refused_without_aborting(unzipped):
    result = run_child(unzipped, """
        ranged = [status(slave.setReal, [vrs[name]], [value]) for name, value in
                  (("contact_table.step", 1e-12), ("contact_table.half_width", 1e6))]
        slave.setReal([vrs["contact_table.step"]], [1e-6])
        slave.setReal([vrs["contact_table.half_width"]], [0.05])
        report(ranged=ranged, initialized=initialize())
    """)
    assert result["ranged"] == [ERROR, ERROR]
    assert result["initialized"] == ERROR
    assert "limit is 20000" in result["last"], result["last"]


def test_a_huge_communication_step_is_refused_and_returns(unzipped):
    result = run_child(unzipped, """
        initialize()
        report(step=status(slave.doStep, 0.0, 1e300))
    """)
    assert result["step"] == ERROR
    assert "limit per advance" in result["last"], result["last"]


def test_a_tiny_integrator_step_is_refused(unzipped):
    result = run_child(unzipped, """
        report(step=status(slave.setReal, [vrs["integrator.step"]], [1e-12]))
    """)
    assert result["step"] == ERROR
    assert "integrator.step" in result["last"], result["last"]


def test_an_unstable_rk4_step_is_diagnosed_as_numerical_instability(unzipped):
    result = run_child(unzipped, """
        initialize({"integrator.step": 0.05})
        report(step=status(slave.doStep, 0.0, 5.0))
    """)
    assert result["step"] == DISCARD
    assert "numerically unstable" in result["last"], result["last"]
    assert "contact table" not in result["last"], result["last"]


def test_a_crafted_state_with_a_nan_speed_is_refused(unzipped):
    result = run_child(unzipped, """
        initialize()
        speed = 77.1234567890123
        slave.setReal([vrs["vehicle.v"]], [speed])
        slave.doStep(0.0, 1e-3)
        state = slave.getFMUstate()
        data = bytearray(slave.serializeFMUstate(state))
        slave.freeFMUstate(state)
        # Header: magic (8), version (4), GUID hash (8), payload length (8), CRC-32 (4).
        offset = data.index(struct.pack("<d", speed), 32)
        data[offset:offset + 8] = struct.pack("<d", float("nan"))
        data[28:32] = struct.pack("<I", zlib.crc32(bytes(data[32:])))
        refused = status(slave.deSerializeFMUstate, bytes(data))
        message = messages[-1] if messages else ""
        after = status(slave.doStep, 1e-3, 1e-3)
        report(refused=refused, message=message, after=after)
    """)
    assert result["refused"] == ERROR
    assert "vehicle.v" in result["message"] and "not finite" in result["message"], result
    assert result["after"] == 0


def test_a_file_that_is_not_a_profile_is_named_but_not_quoted(unzipped, tmp_path):
    profile = tmp_path / "secret.prw"
    profile.write_text("header.begin\n  version = 1\n  type = 1\nheader.end\nspline.begin\n"
                       "  point.begin\n    0.0 CONFIDENTIAL-TOKEN-4711\n")
    result = run_child(unzipped, f"""
        slave.setString([vrs["profiles.wheel_left"]], [{str(profile)!r}])
        report(initialized=initialize())
    """)
    assert result["initialized"] == ERROR
    assert "secret.prw:7" in result["last"], result["last"]
    assert "CONFIDENTIAL" not in result["last"], result["last"]
