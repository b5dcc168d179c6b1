"""Shared fixtures of the fmpy suite: the packaged FMU, its unzipped copy and model description,
and a master that records the FMU's log messages.

The FMU is `target/fmu/RailVehicle.fmu` (written by `cargo run --release -p fmu-build`, which
`tests/run_all.sh` runs first), or the file named by the environment variable `RAILHUNT_FMU`.
"""

import os
import shutil
import struct
import subprocess
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = Path(os.environ.get("RAILHUNT_FMU", ROOT / "target" / "fmu" / "RailVehicle.fmu"))


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU_PATH.is_file():
        pytest.fail(f"{FMU_PATH} does not exist: run `cargo run --release -p fmu-build` first")
    return str(FMU_PATH)


@pytest.fixture(scope="session")
def railhunt_bin():
    """The native command line `railhunt`, built in release mode (a no-op when current), or
    the program named by `RAILHUNT_BIN`."""
    if "RAILHUNT_BIN" in os.environ:
        return os.environ["RAILHUNT_BIN"]
    subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "railhunt"], cwd=ROOT,
                   check=True, timeout=1800)
    target = Path(os.environ.get("CARGO_TARGET_DIR", "target"))
    return str((target if target.is_absolute() else ROOT / target) / "release" / "railhunt")


@pytest.fixture(scope="session")
def unzipped(fmu_path, tmp_path_factory):
    """The FMU extracted once, into a directory whose name contains a space (the resource
    location must arrive percent-encoded and decoded)."""
    directory = tmp_path_factory.mktemp("rail vehicle")
    return extract(fmu_path, unzipdir=str(directory))


@pytest.fixture(scope="session")
def description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def vrs(description):
    """Value reference of every variable, by name."""
    return {variable.name: variable.valueReference for variable in description.modelVariables}


class Master:
    """FMU2Slave instances with a logger that keeps every message, for one test."""

    def __init__(self, description, unzipped):
        self.description = description
        self.unzipped = unzipped
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.slaves = []

    def _log(self, component, instance_name, status, category, message):
        # The FMU passes a printf format without arguments, every '%' doubled. (fmpy's
        # addLoggerProxy is not used: it keeps the last logger in one process-wide slot, which
        # would outlive this master.)
        self.messages.append((status, message.decode("utf-8").replace("%%", "%")))

    def slave(self, name="vehicle", guid=None, unzipped=None):
        """A new, not yet instantiated FMU2Slave."""
        slave = FMU2Slave(
            guid=guid or self.description.guid,
            unzipDirectory=unzipped or self.unzipped,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        return slave

    def instantiate(self, name="vehicle", logging_on=False):
        slave = self.slave(name)
        slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.slaves.append(slave)
        return slave

    def last_message(self):
        return self.messages[-1][1] if self.messages else ""

    def close(self):
        for slave in self.slaves:
            if slave.component is not None:
                slave.freeInstance()


@pytest.fixture
def master(description, unzipped):
    m = Master(description, unzipped)
    yield m
    m.close()


@pytest.fixture
def unzipped_copy(unzipped, tmp_path):
    """A private copy of the unzipped FMU that a test may damage."""
    copy = tmp_path / "copy"
    shutil.copytree(unzipped, copy)
    return str(copy)


def elf_sections(path):
    """The bytes of an ELF64 little-endian file and its section headers, each as the tuple
    (sh_name, sh_type, sh_flags, sh_addr, sh_offset, sh_size, sh_link, sh_info, sh_addralign,
    sh_entsize) of the ELF gABI section header."""
    data = Path(path).read_bytes()
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not ELF64 little-endian"
    (section_offset,) = struct.unpack_from("<Q", data, 0x28)
    entry_size, count = struct.unpack_from("<HH", data, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", data, section_offset + k * entry_size)
                for k in range(count)]
    return data, sections
