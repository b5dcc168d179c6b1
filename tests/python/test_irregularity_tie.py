"""The FMU's two ways to put an irregularity under the wheels are one mechanism: the same
irregularity once as the FMU's own parameter (`irregularity.file`, a measured file) and once fed
by the master as the rail inputs of every wheel, with their derivatives (fmi2SetRealInputDerivatives,
first order), gives the same wheelset motion.

The irregularity is analytic (sums of sines of 17-61 m wavelength, all four components, faded
in over 10-60 m so that both runs start on the design track). The FMU's parameter route reads
it sampled every 0.25 m and interpolated by its cubic spline (relative interpolation error about
(2*pi*h/lambda)^4/384 < 1e-6 here); the input route evaluates it exactly at each communication
point and moves linearly inside the step (the rates as derivatives of the displacements, the
rails' accelerations V^2*eta'' as derivatives of the rates), an error of 1/2*eta_ddot*h^2 per
step: about 1e-7 m at 200 km/h and h = 1 ms on displacements of millimetres. Either error is
below 1e-4 of the irregularity; the tolerance on each wheelset output is 1e-3 of its largest
value, ten times that, which leaves room for the response's amplification of such differences
over 4 s (at 200 km/h, below the critical speeds, the vehicle's own motion is damped; measured:
6e-5).
"""

import math
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

SPEED = 200.0 / 3.6
DURATION = 4.0
STEP = 1e-3
SIDES = ("left", "right")
# (amplitude m, wavelength m, phase) of alignment, level, cross level, gauge.
WAVES = [
    [(1.5e-3, 41.0, 0.3), (0.8e-3, 23.0, 1.1)],
    [(2.0e-3, 61.0, 0.7), (0.6e-3, 17.0, 2.0)],
    [(0.8e-3, 37.0, 1.9), (0.3e-3, 19.0, 0.4)],
    [(0.5e-3, 29.0, 2.5), (0.2e-3, 53.0, 1.3)],
]
FADE = (10.0, 60.0)


def window(s):
    """0 before 10 m, 1 after 60 m, a smooth (C2) ramp between: its value, slope, curvature."""
    start, end = FADE
    if s <= start:
        return 0.0, 0.0, 0.0
    if s >= end:
        return 1.0, 0.0, 0.0
    length = end - start
    x = (s - start) / length
    value = x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)
    slope = 30.0 * x * x * (1.0 - x) ** 2 / length
    curvature = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / length ** 2
    return value, slope, curvature


def components(s):
    """The four components at distance s with their first two derivatives along the track."""
    w, w1, w2 = window(s)
    out = []
    for waves in WAVES:
        f = f1 = f2 = 0.0
        for amplitude, wavelength, phase in waves:
            k = 2.0 * math.pi / wavelength
            f += amplitude * math.sin(k * s + phase)
            f1 += amplitude * k * math.cos(k * s + phase)
            f2 -= amplitude * k * k * math.sin(k * s + phase)
        out.append((w * f, w1 * f + w * f1, w2 * f + 2.0 * w1 * f1 + w * f2))
    return out


def rails(s):
    """(y, z) of the left and right rail and their first two derivatives, [side][0 y, 1 z]."""
    (a, v, c, g) = components(s)
    left = [[a[n] + 0.5 * g[n] for n in range(3)], [v[n] + 0.5 * c[n] for n in range(3)]]
    right = [[a[n] - 0.5 * g[n] for n in range(3)], [v[n] - 0.5 * c[n] for n in range(3)]]
    return left, right


def write_file(path):
    distances = np.arange(-40.0, 400.0 + 1e-9, 0.25)
    with open(path, "w") as file:
        file.write("distance_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n")
        for s in distances:
            values = [component[0] * 1e3 for component in components(s)]
            file.write(f"{s:.2f}," + ",".join(f"{x:.12e}" for x in values) + "\n")


def run(fmu_path, irregularity_file):
    description = read_model_description(fmu_path)
    vr = {variable.name: variable.valueReference for variable in description.modelVariables}
    unzipped = extract(fmu_path)
    watched = [vr[f"wheelset[{i}].{q}"] for i in range(1, 5) for q in ("y", "psi")]
    inputs = {(i, side): [vr[f"track.wheelset[{i}].{side}.{q}"]
                          for q in ("y", "z", "y_dot", "z_dot")]
              for i in range(1, 5) for side in SIDES}
    fmu = FMU2Slave(guid=description.guid, unzipDirectory=unzipped,
                    modelIdentifier=description.coSimulation.modelIdentifier,
                    instanceName="tie")
    rows = []
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=DURATION)
        fmu.setInteger([vr["track.kind"]], [1])  # straight track
        if irregularity_file is not None:
            fmu.setString([vr["irregularity.file"]], [irregularity_file])
            fmu.setReal([vr["irregularity.fade_in"]], [0.0])
        fmu.enterInitializationMode()
        fmu.setReal([vr["vehicle.v"]], [SPEED])
        fmu.exitInitializationMode()
        half_wheelbase, half_bogies = fmu.getReal(
            [vr["vehicle.primary.half_wheelbase"], vr["vehicle.secondary.half_bogie_distance"]])
        offsets = [0.0, 2 * half_wheelbase, 2 * half_bogies, 2 * half_bogies + 2 * half_wheelbase]
        time, n = 0.0, 0
        while time < DURATION - 0.5 * STEP:
            if irregularity_file is None:
                references, values, rates = [], [], []
                for (i, side), refs in inputs.items():
                    rail = rails(SPEED * time - offsets[i - 1])[SIDES.index(side)]
                    (y, y1, y2), (z, z1, z2) = rail
                    references += refs
                    values += [y, z, SPEED * y1, SPEED * z1]
                    rates += [SPEED * y1, SPEED * z1, SPEED ** 2 * y2, SPEED ** 2 * z2]
                fmu.setReal(references, values)
                fmu.setRealInputDerivatives(references, [1] * len(references), rates)
            fmu.doStep(currentCommunicationPoint=time, communicationStepSize=STEP)
            n += 1
            time = n * STEP
            rows.append(fmu.getReal(watched))
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
    return np.array(rows)


def test_the_parameters_irregularity_and_the_same_as_inputs_give_the_same_motion(
        fmu_path, tmp_path):
    path = tmp_path / "analytic track.csv"
    write_file(path)
    from_parameters = run(fmu_path, str(path))
    from_inputs = run(fmu_path, None)
    lateral = from_parameters[:, 0::2]
    # The irregularity moves the wheelsets by millimetres.
    assert np.max(np.abs(lateral)) > 5e-4, np.max(np.abs(lateral))
    span = np.max(lateral) - np.min(lateral)
    difference = np.max(np.abs(from_parameters - from_inputs), axis=0)
    scale = np.max(np.abs(from_parameters), axis=0)
    assert np.all(difference <= 1e-3 * np.maximum(scale, 1e-12)), (difference, scale, span)
    # The agreement is far closer than the motion the irregularity causes.
    assert np.max(np.abs(lateral)) > 10 * np.max(difference[0::2]), (difference, span)
