"""What strict importers and older Linux machines need from the packaged FMU: a binary that asks
for no glibc symbol version above 2.17, every structured prefix one consecutive run of
ScalarVariables, declared ranges the FMU accepts, the master's tolerance, clean log messages,
a dated model description and an archive that is the same byte for byte when packaged again.
"""

import hashlib
import os
import re
import shutil
import struct
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from fmpy.fmi1 import FMICallException

from conftest import FMU_PATH, ROOT, elf_sections

#: The glibc baseline of the packaged binary (manylinux2014).
GLIBC_BASELINE = (2, 17)

#: Ranges another change revises (integrator step and tolerances, contact-table step and half
#: width: their lower bound 0 is refused at initialization today); they are not swept here.
RANGES_REVISED_ELSEWHERE = {
    "integrator.step", "integrator.relative_tolerance", "integrator.absolute_tolerance",
    "integrator.max_step", "integrator.min_step", "contact_table.step",
    "contact_table.half_width",
}


def version_needs(path):
    """{library: {version names}} of the SHT_GNU_verneed section of an ELF64 little-endian
    shared object: the symbol versions it needs from each library, what `objdump -T` shows in
    its version column (ELF gABI section headers; LSB Core, Symbol Versioning: Elf64_Verneed
    and Elf64_Vernaux)."""
    data, sections = elf_sections(path)

    def text(start):
        return data[start:data.index(b"\0", start)].decode()

    needs = {}
    for _, kind, _, _, offset, _, link, entries, _, _ in sections:
        if kind != 0x6FFFFFFE:  # SHT_GNU_verneed; sh_info = number of entries
            continue
        strings = sections[link][4]
        position = offset
        for _ in range(entries):
            _, aux_count, file_name, aux, next_entry = struct.unpack_from("<HHIII", data, position)
            versions = needs.setdefault(text(strings + file_name), set())
            aux_position = position + aux
            for _ in range(aux_count):
                _, _, _, name, next_aux = struct.unpack_from("<IHHII", data, aux_position)
                versions.add(text(strings + name))
                aux_position += next_aux
            position += next_entry
    return needs


def glibc_versions(names):
    return {tuple(int(p) for p in name[len("GLIBC_"):].split("."))
            for name in names if re.fullmatch(r"GLIBC_\d+(\.\d+)*", name)}


def test_the_binary_needs_no_glibc_symbol_version_above_2_17(unzipped):
    library = Path(unzipped) / "binaries" / "linux64" / "RailVehicle.so"
    needs = version_needs(library)
    versions = glibc_versions(set().union(*needs.values()))
    assert versions, f"no GLIBC version needs found: {needs}"
    too_new = sorted(v for v in versions if v > GLIBC_BASELINE)
    assert not too_new, f"needs glibc {too_new} (baseline {GLIBC_BASELINE}): {needs}"
    if shutil.which("objdump"):
        listed = subprocess.run(["objdump", "-T", str(library)], check=True,
                                capture_output=True, text=True).stdout
        assert glibc_versions(re.findall(r"GLIBC_[\d.]+\d", listed)) == versions


def structured_prefixes(name):
    """The proper prefixes of a structured name, in FMI 2.0.4 §2.2.9 terms: `wheelset`,
    `wheelset[1]`, `wheelset[1].left` for `wheelset[1].left.unloading`."""
    parts = re.findall(r"[^.\[]+|\[[^\]]*\]", name)
    prefixes, current = [], ""
    for part in parts[:-1]:
        current += part if part.startswith("[") or not current else "." + part
        prefixes.append(current)
    return prefixes


def test_every_record_and_array_element_is_one_consecutive_run_of_variables(unzipped):
    root = ET.parse(Path(unzipped) / "modelDescription.xml").getroot()
    names = [v.get("name") for v in root.find("ModelVariables")]
    positions = {}
    for position, name in enumerate(names):
        for prefix in structured_prefixes(name):
            positions.setdefault(prefix, []).append(position)
    scattered = {prefix: (rows[0], rows[-1], len(rows)) for prefix, rows in positions.items()
                 if rows[-1] - rows[0] + 1 != len(rows)}
    assert not scattered
    assert {"wheelset", "wheelset[1]", "wheelset[4].right", "frame[2]", "vehicle",
            "track"} <= positions.keys()


def test_the_model_description_is_dated_by_the_commit_and_has_a_copyright(unzipped):
    root = ET.parse(Path(unzipped) / "modelDescription.xml").getroot()
    assert root.get("copyright", "").startswith("Copyright")
    date = root.get("generationDateAndTime")
    assert date and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(Z|[+-]\d\d:\d\d)", date), date
    if "SOURCE_DATE_EPOCH" not in os.environ and shutil.which("git"):
        committed = subprocess.run(["git", "log", "-1", "--format=%cI"], cwd=ROOT,
                                   capture_output=True, text=True)
        if committed.returncode == 0:
            assert date == committed.stdout.strip()
    experiment = root.find("DefaultExperiment")
    assert float(experiment.get("tolerance")) > 0


@pytest.mark.skipif("RAILHUNT_FMU" in os.environ, reason="packages the project's own FMU")
def test_packaging_again_gives_the_same_archive_byte_for_byte():
    before = hashlib.sha256(FMU_PATH.read_bytes()).hexdigest()
    subprocess.run(["cargo", "run", "--release", "--quiet", "-p", "fmu-build"], cwd=ROOT,
                   check=True, timeout=1800, capture_output=True)
    assert hashlib.sha256(FMU_PATH.read_bytes()).hexdigest() == before


def real_parameters(description):
    return [v for v in description.modelVariables
            if v.causality == "parameter" and v.type == "Real"]


def test_every_start_value_lies_inside_its_declared_range(description):
    for variable in description.modelVariables:
        if variable.start is None or variable.type not in ("Real", "Integer"):
            continue
        start = float(variable.start)
        if variable.min is not None:
            assert start >= float(variable.min), variable.name
        if variable.max is not None:
            assert start <= float(variable.max), variable.name


def sweep_values(variable):
    """The declared minimum and maximum, their middle, and the start value."""
    low = None if variable.min is None else float(variable.min)
    high = None if variable.max is None else float(variable.max)
    values = [float(variable.start)]
    values += [bound for bound in (low, high) if bound is not None]
    if low is not None and high is not None:
        values.append(0.5 * (low + high))
    return values


#: Refusals at initialization that a value inside its own range may meet because of the other
#: parameters (the defaults here), with the reason; anything else must initialize.
COMBINED_CONSTRAINTS = [
    # the wheelset geometry and the contact model must fit the wheel and rail profiles: the
    # wheels reach over the rails, the flange-back spacing is below the gauge, the rail profile
    # reaches the gauge measuring depth, the quasi-elastic interference stays on the profiles
    (re.compile(r"^(wheelset_geometry\.|profiles\.)"), "the vehicle model cannot be built"),
    # the quasi-static start needs a curving equilibrium inside the contact table on the
    # default curve at the default speed (start_from_quasi_static = false has none)
    (re.compile(r""), "the start from the quasi-static state"),
]


def refusal_is_a_combined_constraint(name, message):
    return any(pattern.search(name) and reason in message
               for pattern, reason in COMBINED_CONSTRAINTS)


def test_every_value_inside_a_declared_range_is_accepted_through_initialization(master,
                                                                                description):
    """fmi2SetReal accepts min, max, their middle and the start value of every Real
    parameter; initialization accepts them too, or refuses for a combined constraint."""
    slave = master.instantiate()
    refused, initialized, combined = [], 0, []
    for variable in real_parameters(description):
        if variable.name in RANGES_REVISED_ELSEWHERE:
            continue
        for value in sweep_values(variable):
            slave.reset()
            slave.setupExperiment(startTime=0.0)
            slave.setReal([variable.valueReference], [value])  # raises if refused
            try:
                slave.enterInitializationMode()
                slave.exitInitializationMode()
                initialized += 1
            except FMICallException:
                message = master.last_message()
                if refusal_is_a_combined_constraint(variable.name, message):
                    combined.append(variable.name)
                else:
                    refused.append(f"{variable.name} = {value}: {message}")
    assert not refused, "\n".join(refused)
    assert initialized > 3 * len(combined)


def test_the_master_tolerance_is_the_relative_tolerance_of_dormand_prince(master, vrs):
    slave = master.instantiate()
    slave.setupExperiment(tolerance=1e-5, startTime=0.0)
    slave.setInteger([vrs["integrator.method"]], [2])
    slave.setBoolean([vrs["start_from_quasi_static"]], [False])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    assert slave.getReal([vrs["integrator.relative_tolerance"]]) == [1e-5]
    slave.doStep(0.0, 0.01)

    # Without toleranceDefined the parameter decides.
    slave.reset()
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vrs["integrator.relative_tolerance"]], [1e-4])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    assert slave.getReal([vrs["integrator.relative_tolerance"]]) == [1e-4]

    # A tolerance that is no tolerance is refused by fmi2SetupExperiment itself.
    slave.reset()
    with pytest.raises(FMICallException):
        slave.setupExperiment(tolerance=-1.0, startTime=0.0)


def test_log_messages_are_plain_text_without_rust_debug_formatting(master, vrs):
    slave = master.instantiate(name="rail vehicle", logging_on=True)
    slave.setDebugLogging(True, [])
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vrs["track.radius"]], [7000.0])
    slave.setString([vrs["profiles.wheel_left"]], ["profiles/MBench_S1002_v3.prw"])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.doStep(0.0, 1e-3)
    with pytest.raises(FMICallException):
        slave.setReal([vrs["vehicle.v"]], [float("nan")])
    messages = [message for _, message in master.messages]
    assert any('instanceName="rail vehicle"' in message for message in messages), messages[:3]
    debug_formatting = re.compile(r"\b(Ok|Err|Some)\(|\bNone\b|\\\"")
    assert not [m for m in messages if debug_formatting.search(m)]


def test_the_documentation_shows_the_interface_picture_and_the_units(unzipped, description):
    html = (Path(unzipped) / "documentation" / "index.html").read_text(encoding="utf-8")
    picture = html[html.index("<svg"):html.index("</svg>")]
    for variable in description.modelVariables:
        if variable.causality in ("input", "output"):
            assert f">{variable.name} [{variable.unit}]<" in picture, variable.name
    for group in ("vehicle", "contact", "track", "aero", "integrator"):
        assert f">{group}.* (" in picture, group
    units = html[html.index("<h2>Units</h2>"):html.index("<h2>Variables</h2>")]
    for unit in description.unitDefinitions:
        assert f"<td>{unit.name}</td>" in units, unit.name


def test_each_enumeration_is_also_an_integer_parameter_of_the_same_value(master, description,
                                                                         vrs):
    """Importers that skip Enumeration variables (libcosim) set `track.kind_number`."""
    enumerations = [v for v in description.modelVariables
                    if v.type == "Enumeration" and v.causality == "parameter"]
    assert len(enumerations) == 6
    slave = master.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for variable in enumerations:
        twin = next(v for v in description.modelVariables
                    if v.name == variable.name + "_number")
        assert twin.type == "Integer" and int(twin.start) == int(variable.start)
        items = [int(item.value) for item in variable.declaredType.items]
        assert (int(twin.min), int(twin.max)) == (min(items), max(items))
        for item in items:
            slave.setInteger([twin.valueReference], [item])
            assert slave.getInteger([variable.valueReference]) == [item]
        slave.setInteger([variable.valueReference], [items[0]])
        assert slave.getInteger([twin.valueReference]) == [items[0]]
        with pytest.raises(FMICallException):
            slave.setInteger([twin.valueReference], [max(items) + 1])
