"""Path following of the hunting motion (paper §2.4) through the RailVehicle FMU in fmpy.

The same method and criteria as the native analysis (`railhunt critical-speed`,
src/analysis/path_following.rs, docs/stability.md), written against the FMU's co-simulation
interface so that it can be copied to any FMI 2.0 tool with FMU states:

1. Upward branch: at each grid speed the FMU is (re)initialized at that speed, which puts it on
   the quasi-static curving equilibrium (Newton's method) plus the small disturbance (+0.1 mm on
   every wheelset). The first speed whose motion does not return to rest is the coarse v_h; from
   there every speed step continues from the end state of the previous run (fmi2GetFMUstate /
   fmi2SetFMUstate), i.e. from the limit cycle, as long as the vehicle oscillates.
2. Downward branch: from the largest oscillation of the stretch the speed is lowered step by
   step, each run continuing from the end state of the last, until the motion returns to rest.
3. Refinement: the bracket is bisected to <= 1 km/h, every point continued from the saved
   state of the oscillating side. v_n is the middle of the final bracket.

A run at one speed is judged window by window (2 s windows of the half peak-to-peak lateral
displacement of the four wheelsets, outputs `wheelset[k].y`, sampled every 1 ms = one
fmi2DoStep) with the criteria of docs/stability.md. One criterion needs the linear stability
of the equilibrium (for a run still undecided at its longest time). The FMU gives no Jacobian,
so here it is measured instead: the equilibrium at that speed plus a 10 µm disturbance (the
motion is linear at that size) is run for `LINEAR_CHECK_TIME`, and the equilibrium is stable
when the amplitude of the last windows decays (fitted exponential rate < 0).

Usage (after `cargo run --release -p fmu-build`, in the environment of examples/requirements.txt):

    python examples/fmu_path_following.py [--fmu target/fmu/RailVehicle.fmu] [--range 180 220]

It prints every run and, last, a CSV line `case,nonlinear_critical_kmh,hopf_kmh`.
"""

import argparse
import math
import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard

ROOT = Path(__file__).resolve().parents[1]
KMH = 1.0 / 3.6  # one km/h in m/s

# The native no-aero case: the paper's curve (R 6000 m, h 60 mm, the FMU's defaults), no
# aerodynamic loads (the FMU's default is the crosswind table of Table 2), the path-following
# disturbance of 0.1 mm on every wheelset (the FMU's default start disturbance is 1 mm).
NO_AERO = {"aero.case": 1, "track.kind": 2, "track.radius": 6000.0,
           "track.superelevation": 0.06, "integrator.method": 1, "integrator.step": 1e-3,
           "disturbance.wheelset_lateral_displacement": 1e-4,
           "disturbance.wheelset_lateral_velocity": 0.0}

# Linear stability check: size of the disturbance and length of the run; the decay rate is
# fitted to the windows after the first half (by then the other modes have died out).
LINEAR_CHECK_DISTURBANCE = 1e-5
LINEAR_CHECK_TIME = 40.0


@dataclass
class Criteria:
    """How a run is judged: the defaults of `MotionCriteria` (docs/stability.md)."""
    window: float = 2.0  # s, length of one analysis window
    settling_time: float = 4.0  # s, nothing but rest is decided before
    trend_time: float = 12.0  # s, a disturbed equilibrium is judged by its trend from here
    max_time: float = 30.0  # s, longest run at one speed
    rest_amplitude: float = 1e-6  # m, half peak-to-peak below which the vehicle is at rest
    amplitude_tolerance: float = 0.005  # relative change per window of a settled limit cycle
    cycle_spread_tolerance: float = 0.05  # cycle-to-cycle spread of a periodic motion
    sample_interval: float = 1e-3  # s, one fmi2DoStep per sample


@dataclass
class Window:
    """What one window showed: half peak-to-peak of wheelsets 1-4 (m), and the frequency (Hz)
    and cycle spread of the wheelset with the largest one (None: fewer than two cycles)."""
    amplitudes: list
    frequency: float = None
    cycle_spread: float = None

    @property
    def amplitude(self):
        return max(self.amplitudes)


@dataclass
class Point:
    """The result of one run: speed (m/s), motion ('stationary', 'periodic', 'oscillating',
    'failed'), the last window and the FMU state at the end of the run."""
    speed: float
    motion: str
    window: Window
    simulated_time: float
    state: object = field(repr=False, default=None)

    @property
    def oscillating(self):
        return self.motion != "stationary"


def analyse(values, dt):
    """Half peak-to-peak, frequency and cycle spread of one sampled signal (as
    `analysis::oscillation::analyse`: cycles between upward crossings of the mean)."""
    half_peak_to_peak = 0.5 * (values.max() - values.min())
    mean = values.mean()
    upward = np.nonzero((values[:-1] < mean) & (values[1:] >= mean))[0] + 1
    if len(upward) < 3:
        return half_peak_to_peak, None, None
    fraction = (mean - values[upward - 1]) / (values[upward] - values[upward - 1])
    crossing_times = (upward - 1 + fraction) * dt
    period = (crossing_times[-1] - crossing_times[0]) / (len(upward) - 1)
    cycles = [0.5 * (np.ptp(values[a:b])) for a, b in zip(upward[:-1], upward[1:])]
    spread = (max(cycles) - min(cycles)) / max(cycles) if max(cycles) > 0.0 else 0.0
    return half_peak_to_peak, 1.0 / period, spread


def judge(criteria, windows, elapsed, disturbed, equilibrium_stable):
    """The verdict after the windows so far, as `judge_motion`: None (run on) or a motion.
    `disturbed`: the run started from the disturbed equilibrium (else from a limit cycle);
    `equilibrium_stable()` is called only when a run is undecided at its longest time."""
    last = windows[-1]
    if last.amplitude < criteria.rest_amplitude:
        return "stationary"
    if elapsed + 1e-9 < criteria.settling_time:
        return None
    first = min(max(round(criteria.settling_time / criteria.window) - 1, 0), len(windows) - 1)
    a = [w.amplitude for w in windows[first:]]
    at_end = elapsed + 1e-9 >= criteria.max_time
    falling = len(a) >= 2 and a[-1] < a[-2]

    def steady(x, y):
        return abs(x - y) <= criteria.amplitude_tolerance * max(x, y)

    periodic = (last.frequency is not None and last.cycle_spread is not None
                and last.cycle_spread <= criteria.cycle_spread_tolerance)
    if len(a) >= 3 and periodic and steady(a[-1], a[-2]) and steady(a[-2], a[-3]):
        return "periodic"
    if disturbed and len(a) >= 3 and elapsed + 1e-9 >= criteria.trend_time:
        x, y, z = a[-3:]
        # Aitken's delta-squared extrapolation: 0 for an exponential decay to rest, the cycle's
        # amplitude for a decay that levels off onto a small limit cycle.
        curvature = (z - y) - (y - x)
        limit = z - (z - y) ** 2 / curvature if curvature > 0.0 else z
        if x > y > z and abs(limit) <= 0.1 * z:
            return "stationary"
        if x < y < z:
            return "oscillating"
    if at_end:
        return "stationary" if falling and equilibrium_stable() else "oscillating"
    return None


class Vehicle:
    """One RailVehicle FMU instance driven step by step, with its FMU states."""

    def __init__(self, fmu_path, parameters, criteria):
        self.description = read_model_description(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        self.types = {v.name: v.type for v in self.description.modelVariables}
        self.unzipped = extract(fmu_path)
        self.parameters = parameters
        self.criteria = criteria
        self.outputs = [self.vr[f"wheelset[{k}].y"] for k in range(1, 5)]
        self.fmu = FMU2Slave(guid=self.description.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=self.description.coSimulation.modelIdentifier,
                             instanceName="path-following")
        self.fmu.instantiate()
        self.initialized = False
        self.time = 0.0
        self.stability = {}  # speed -> whether the equilibrium there is linearly stable
        self.simulated = 0.0  # total simulated time, s

    def close(self):
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)

    def start_from_equilibrium(self, speed, disturbance):
        """Reinitialize at `speed`: the quasi-static equilibrium plus `disturbance` (m)."""
        if self.initialized:
            self.fmu.reset()
        self.fmu.setupExperiment(startTime=0.0)
        values = dict(self.parameters, **{"disturbance.wheelset_lateral_displacement": disturbance,
                                          "start_from_quasi_static": True})
        for name, value in values.items():
            reference = [self.vr[name]]
            kind = self.types[name]
            if kind == "Real":
                self.fmu.setReal(reference, [value])
            elif kind in ("Integer", "Enumeration"):
                self.fmu.setInteger(reference, [value])
            else:
                self.fmu.setBoolean(reference, [value])
        self.fmu.enterInitializationMode()
        self.fmu.setReal([self.vr["vehicle.v"]], [speed])
        self.fmu.exitInitializationMode()
        self.initialized = True
        self.time = 0.0

    def save(self):
        """The current FMU state and time (to continue from later)."""
        return self.fmu.getFMUstate(), self.time

    def restore(self, saved):
        state, self.time = saved
        self.fmu.setFMUstate(state)

    def record_window(self, speed):
        """One window at `speed`: a Window, or None on a model failure (fmi2Discard)."""
        criteria = self.criteria
        samples = round(criteria.window / criteria.sample_interval)
        y = np.empty((samples, 4))
        self.fmu.setReal([self.vr["vehicle.v"]], [speed])
        for k in range(samples):
            try:
                self.fmu.doStep(self.time, criteria.sample_interval)
            except FMICallException as error:
                if error.status == fmi2Discard:  # e.g. a wheelset left the contact table
                    return None
                raise
            self.time += criteria.sample_interval
            y[k] = self.fmu.getReal(self.outputs)
        self.simulated += criteria.window
        summaries = [analyse(y[:, k], criteria.sample_interval) for k in range(4)]
        dominant = max(summaries, key=lambda s: s[0])
        return Window([s[0] for s in summaries], dominant[1], dominant[2])

    def run(self, speed, disturbed):
        """Runs on from the current state at `speed` until the criteria decide."""
        windows, elapsed = [], 0.0
        while True:
            window = self.record_window(speed)
            if window is None:
                return Point(speed, "failed", windows[-1] if windows else Window([0.0] * 4),
                             elapsed)
            windows.append(window)
            elapsed += self.criteria.window
            motion = judge(self.criteria, windows, elapsed, disturbed,
                           lambda: self.equilibrium_stable(speed))
            if motion is not None:
                return Point(speed, motion, window, elapsed, self.save())

    def equilibrium_stable(self, speed):
        """Whether the equilibrium at `speed` is linearly stable: a 10 µm disturbance decays
        over the second half of a `LINEAR_CHECK_TIME` run. The current run is saved and
        restored around the check."""
        if speed not in self.stability:
            saved = self.save()
            self.start_from_equilibrium(speed, LINEAR_CHECK_DISTURBANCE)
            amplitudes = []
            for _ in range(round(LINEAR_CHECK_TIME / self.criteria.window)):
                window = self.record_window(speed)
                if window is None:
                    break
                amplitudes.append(window.amplitude)
            late = np.log(amplitudes[len(amplitudes) // 2:])
            if len(late) >= 2:
                rate = np.polyfit(np.arange(len(late)) * self.criteria.window, late, 1)[0]
                self.stability[speed] = bool(rate < 0.0)
            else:
                # No answer (a model failure): "stable", as the native check, which leaves the
                # decision to the run's own trend.
                self.stability[speed] = True
            self.restore(saved)
            self.fmu.freeFMUstate(saved[0])
        return self.stability[speed]


def report(point, label):
    a = point.window.amplitudes
    frequency = f"{point.window.frequency:.2f} Hz" if point.window.frequency else "-"
    print(f"{label:9s} {point.speed / KMH:7.2f} km/h  {point.motion:11s} "
          f"y amplitudes [{', '.join(f'{1e3 * x:.3f}' for x in a)}] mm  {frequency}  "
          f"{point.simulated_time:.0f} s", flush=True)


def follow_path(vehicle, speeds, step, tolerance, disturbance):
    """The path following over the grid `speeds` (m/s): (v_n bracket, v_h grid bracket), each
    (lower, upper) in m/s or None. The upward branch stops at its first return to rest above
    the first oscillating stretch (the native one goes on to the top of its range and sweeps
    down from every stretch; v_n is the lowest of them, here the first)."""
    # Upward branch.
    upward = []
    for speed in speeds:
        if upward and upward[-1].oscillating:
            vehicle.restore(upward[-1].state)
            point = vehicle.run(speed, disturbed=False)
        else:
            try:
                vehicle.start_from_equilibrium(speed, disturbance)
            except FMICallException:  # Newton found no equilibrium (the FMU logs why)
                print(f"upward    {speed / KMH:7.2f} km/h  no equilibrium: the branch stops")
                break
            point = vehicle.run(speed, disturbed=True)
            if point.motion == "oscillating":
                report(point, "unstable")
                point = vehicle.run(speed, disturbed=False)  # on to its limit cycle
        report(point, "upward")
        upward.append(point)
        if point.motion == "failed":
            break
        if upward[0].oscillating:
            return None, None  # oscillating at the lowest speed: below the range
        if not point.oscillating and any(p.oscillating for p in upward):
            break  # back at rest above the first oscillating stretch
    stretch = [p for p in upward if p.oscillating and p.motion != "failed"]
    if not stretch:
        return None, None
    first = upward.index(stretch[0])
    hopf = (upward[first - 1].speed, upward[first].speed)

    # Downward branch from the largest oscillation of the stretch.
    previous = max(stretch, key=lambda p: p.window.amplitude)
    while True:
        speed = previous.speed - step
        if speed < speeds[0] - 1e-9:
            return None, hopf  # still oscillating at the bottom of the range
        vehicle.restore(previous.state)
        point = vehicle.run(speed, disturbed=False)
        report(point, "downward")
        if point.motion == "failed":
            return None, hopf
        if not point.oscillating:
            break
        previous = point

    # Bisection, every point continued from the limit cycle of the oscillating side.
    lower, upper, upper_state = point.speed, previous.speed, previous.state
    while upper - lower > tolerance:
        middle = 0.5 * (lower + upper)
        vehicle.restore(upper_state)
        point = vehicle.run(middle, disturbed=False)
        report(point, "bisection")
        if point.motion == "stationary":
            lower = middle
        else:
            upper = middle
            if point.motion != "failed":
                upper_state = point.state
    return (lower, upper), hopf


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "RailVehicle.fmu"))
    parser.add_argument("--range", nargs=2, type=float, default=[180.0, 220.0],
                        metavar=("LOW", "HIGH"),
                        help="speed range of the upward branch, km/h (the native analysis: "
                             "100 900; both on its grid of multiples of the step)")
    parser.add_argument("--step", type=float, default=10.0, help="speed step, km/h")
    parser.add_argument("--tolerance", type=float, default=1.0, help="final bracket, km/h")
    parser.add_argument("--disturbance", type=float, default=0.1,
                        help="lateral disturbance of every wheelset, mm")
    parser.add_argument("--max-time", type=float, default=Criteria.max_time,
                        help="longest run at one speed, s")
    arguments = parser.parse_args(argv)
    low, high = arguments.range
    if not (0.0 < low < high <= 1000.0 and 0.0 < arguments.tolerance <= arguments.step):
        parser.error("need 0 < LOW < HIGH <= 1000 km/h and 0 < tolerance <= step")
    count = math.ceil((high - low) / arguments.step - 1e-9)
    speeds = [min(low + k * arguments.step, high) * KMH for k in range(count + 1)]
    criteria = Criteria(max_time=arguments.max_time)
    vehicle = Vehicle(arguments.fmu, NO_AERO, criteria)
    try:
        nonlinear, hopf = follow_path(vehicle, speeds, arguments.step * KMH,
                                      arguments.tolerance * KMH, 1e-3 * arguments.disturbance)
    finally:
        vehicle.close()
    print(f"simulated {vehicle.simulated:.0f} s in the FMU")
    if hopf:
        print(f"v_h between the grid speeds {hopf[0] / KMH:.1f} and {hopf[1] / KMH:.1f} km/h")
    if nonlinear:
        print(f"v_n = {0.5 * (nonlinear[0] + nonlinear[1]) / KMH:.2f} km/h "
              f"(between {nonlinear[0] / KMH:.2f} and {nonlinear[1] / KMH:.2f})")
    print("case,nonlinear_critical_kmh,hopf_grid_kmh")
    v_n = f"{0.5 * (nonlinear[0] + nonlinear[1]) / KMH:.2f}" if nonlinear else ""
    v_h = f"{hopf[1] / KMH:.1f}" if hopf else ""
    print(f"no-aero,{v_n},{v_h}")
    return 0 if nonlinear else 1


if __name__ == "__main__":
    sys.exit(main())
