//! The path-following method of paper §2.4 (Fig. 2): the bifurcation diagram of the hunting
//! motion against speed, the Hopf bifurcation speed v_h and the nonlinear critical speed v_n.
//!
//! **Upward branch.** At each speed of a grid from `speed_range.0` in steps of `speed_step`,
//! while the motion found at the previous speed is stationary, the run starts from the
//! quasi-static equilibrium at the new speed ([`quasi_static_state`], Newton's method started
//! from the equilibrium at the previous grid speed, i.e. continued along speed) plus the small
//! [`Disturbance`]; these runs are independent of each other and run in parallel, in batches
//! from the next speed the branch needs up to the next one whose equilibrium is linearly
//! unstable (where the branch is expected to oscillate and go on by continuation instead), so
//! that hardly any runs where the branch does not use it. Once a speed gives an oscillation,
//! that run is continued to its limit cycle and the next speed continues from the end state of
//! the last run (the limit cycle), as §2.4 prescribes, up to the top of the range or until a
//! model failure stops the branch (for example a wheelset leaving the contact table). The
//! lowest speed at which the disturbed equilibrium does not return to rest is v_h.
//!
//! **Downward branches.** From the end state of the lowest and of the largest oscillation of
//! each oscillating stretch of the upward branch (the branch can return to rest and oscillate
//! again higher up), the speed is lowered step by step, each run continuing from the end state
//! of the last, until the motion returns to the stationary solution. These sweeps run in
//! parallel. The lowest speed at which any followed limit cycle persists is v_n.
//!
//! **Refinement.** Both transitions are refined by bisection of the bracket between the last
//! grid speed on one side and the first on the other until it is at most `tolerance` wide. For
//! v_h every bisection point starts from its own equilibrium (Newton from the stationary side)
//! plus the disturbance; for v_n every point starts from the limit-cycle state of the oscillating
//! side. The reported speed is the middle of the final bracket.
//!
//! **What counts as what** is set by [`MotionCriteria`] and judged by [`judge_motion`] from the
//! half peak-to-peak lateral displacement of the wheelsets over successive windows
//! ([`crate::analysis::oscillation::analyse`]); where a run stays undecided for its longest
//! time, the linear stability of the equilibrium at its speed
//! ([`crate::analysis::equilibrium::linear_modes`]) tells a decay to rest from the approach to a
//! small limit cycle.
//!
//! **Order of the work.** The bisection for v_h and then the sweep from the lowest point of the
//! first oscillating stretch (which that bisection decides) run beside the rest of the upward
//! branch, and the other sweeps start as soon as the grid part of the branch is complete. A
//! sweep started from a point that is not a start of the final branch (only when a bisection
//! point oscillates at least as much as every grid point of its stretch) is dropped, and a
//! start without a sweep is swept at the end. Every run is a deterministic function of its
//! start state and speed, and the parallel runs share nothing mutable, so the results depend
//! neither on the number of threads nor on the order of the runs.

use crate::analysis::equilibrium::{least_damped_oscillation, linear_modes, quasi_static_state};
use crate::analysis::oscillation::analyse;
use crate::configuration::Disturbance;
use crate::simulation::{Integrator, Simulation, SimulationFailure};
use crate::vehicle::model::{Inputs, VehicleModel};
use crate::vehicle::state::{index, State, STATE_COUNT};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

/// One kilometre per hour in m/s.
pub const KMH: f64 = 1.0 / 3.6;

/// Highest speed the analysis accepts, m/s (1000 km/h, as `railhunt simulate`).
pub const MAX_SPEED: f64 = 1000.0 * KMH;

/// How a run at one speed is judged (paper §2.4 gives no criteria; these are ours, each chosen
/// on physical grounds).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MotionCriteria {
    /// Length of one analysis window, s. Default 2 s: at least four full cycles of any
    /// oscillation above 2 Hz (the hunting modes of this vehicle are 2.0–2.4 Hz on the curve
    /// and 9.2 Hz on straight track), and [`analyse`] needs two for a period and a cycle spread.
    pub window: f64,
    /// Time before anything but rest is decided, s. Default 4 s: the other modes the
    /// disturbance excites (damping ratio ≥ 0.1 above 2 Hz) have decayed to below 1 % by then.
    pub settling_time: f64,
    /// Time from which a disturbed equilibrium is judged by the trend of its amplitude, s.
    /// Default 12 s: by then every mode but the least-damped one has decayed by a factor of
    /// 20 or more when its decay rate is at least 0.25 1/s (the second bogie-hunting mode near
    /// the critical speed is of that order), so the trend is that of the critical mode alone.
    pub trend_time: f64,
    /// Longest run at one speed, s. Default 30 s (15 windows): a limit cycle converging at 0.5 %
    /// per window or faster from within a factor of two of its amplitude has settled by then;
    /// a run still undecided at this time is judged by its last trend (and, from a limit cycle,
    /// by the linear stability of the equilibrium).
    pub max_time: f64,
    /// Half peak-to-peak below which the vehicle is at rest, m. Default 1 µm: 1 % of the
    /// default 0.1 mm disturbance, a thousandth of a typical limit cycle and far below profile
    /// tolerances.
    pub rest_amplitude: f64,
    /// Largest relative change of the half peak-to-peak between two successive windows, in two
    /// successive window pairs, for a settled limit cycle. Default 0.005: a change of 0.5 % per
    /// 2 s window is a growth rate below 2.5·10⁻³ 1/s, a time constant of seven minutes.
    pub amplitude_tolerance: f64,
    /// Largest cycle-to-cycle spread of the half peak-to-peak within a window (from
    /// [`analyse`]) for a periodic motion. Default 0.05: a limit cycle repeats itself to well
    /// under 1 % (the 1 kHz sampling alone misplaces a peak by less than 0.4 % up to 30 Hz);
    /// beating or irregular motion spreads more.
    pub cycle_spread_tolerance: f64,
    /// Sampling interval of the time histories, s. Default 1 ms: the paper's integration step
    /// and sampling (§5).
    pub sample_interval: f64,
}

impl Default for MotionCriteria {
    fn default() -> Self {
        MotionCriteria {
            window: 2.0,
            settling_time: 4.0,
            trend_time: 12.0,
            max_time: 30.0,
            rest_amplitude: 1e-6,
            amplitude_tolerance: 0.005,
            cycle_spread_tolerance: 0.05,
            sample_interval: 1e-3,
        }
    }
}

impl MotionCriteria {
    /// Checks every criterion; the message names the field, its value and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |name: &str, value: f64, high: f64| {
            if value.is_finite() && value > 0.0 && value <= high {
                Ok(())
            } else {
                Err(format!(
                    "motion criterion {name} = {value} must be above 0 and at most {high}"
                ))
            }
        };
        positive("window", self.window, 60.0)?;
        positive("settling_time", self.settling_time, 600.0)?;
        positive("trend_time", self.trend_time, 3600.0)?;
        positive("max_time", self.max_time, 3600.0)?;
        positive("rest_amplitude", self.rest_amplitude, 1e-3)?;
        positive("amplitude_tolerance", self.amplitude_tolerance, 0.5)?;
        positive("cycle_spread_tolerance", self.cycle_spread_tolerance, 1.0)?;
        positive("sample_interval", self.sample_interval, self.window / 16.0)?;
        if self.trend_time < self.settling_time {
            return Err(format!(
                "motion criterion trend_time = {} s must be at least settling_time = {} s",
                self.trend_time, self.settling_time
            ));
        }
        if self.max_time < self.settling_time + 3.0 * self.window {
            return Err(format!(
                "motion criterion max_time = {} s must be at least settling_time + 3 windows = {} s",
                self.max_time,
                self.settling_time + 3.0 * self.window
            ));
        }
        Ok(())
    }
}

/// The settings of the path-following analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PathFollowingSettings {
    /// Lowest and highest speed of the upward branch, m/s. Default 100–900 km/h: from well
    /// below anything the paper reports to above the linear critical speeds of the built-in
    /// pairs on straight track (S1002/UIC60 1:40: ≈ 770 km/h).
    pub speed_range: (f64, f64),
    /// Speed step of both branches, m/s. Default 10 km/h: the hunting ranges of the default
    /// pair on the curve are only a few tens of km/h wide (the mode restabilises as the leading
    /// wheelset is pushed towards its flange), and a coarser grid can step over them; the
    /// transitions are then refined by four bisections.
    pub speed_step: f64,
    /// Width of the final bracket of v_h and v_n, m/s. Default 1 km/h (the requirement).
    pub tolerance: f64,
    /// The disturbance added to the equilibrium at each stationary step (the paper's "small
    /// disturbance", of unstated size). Default 0.1 mm lateral on every wheelset, no velocity:
    /// a tenth of the smallest amplitude of the EN 15302 conicity range (1 mm), where the
    /// contact geometry is close to linear, so that the upward branch tests
    /// the linear stability of the stationary solution, which defines v_h, yet a hundred times
    /// the rest amplitude.
    pub disturbance: Disturbance,
    /// Lowest frequency of a hunting mode in the linear stability check of the equilibrium
    /// (see [`RunPurpose::Continued`]), Hz. Default 0.5 Hz: below every body mode of the vehicle
    /// (the lowest, the car-body lower sway, is 0.78 Hz), above the non-oscillatory creep modes;
    /// the same as for the linear critical speed.
    pub min_frequency: f64,
    /// How a run is judged.
    pub criteria: MotionCriteria,
}

impl Default for PathFollowingSettings {
    fn default() -> Self {
        PathFollowingSettings {
            speed_range: (100.0 * KMH, 900.0 * KMH),
            speed_step: 10.0 * KMH,
            tolerance: 1.0 * KMH,
            disturbance: Disturbance {
                wheelset_lateral_displacement: 1e-4,
                ..Disturbance::default()
            },
            min_frequency: 0.5,
            criteria: MotionCriteria::default(),
        }
    }
}

impl PathFollowingSettings {
    /// Checks the settings; the message names the field, its value and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        let (low, high) = self.speed_range;
        if !(low.is_finite() && high.is_finite() && low > 0.0 && high > low && high <= MAX_SPEED) {
            return Err(format!(
                "speed range {:.1}–{:.1} km/h must be increasing, above 0 and at most {:.0} km/h",
                low / KMH,
                high / KMH,
                MAX_SPEED / KMH
            ));
        }
        if !(self.speed_step.is_finite() && self.speed_step > 0.0 && self.speed_step <= high - low)
        {
            return Err(format!(
                "speed step {} m/s must be above 0 and at most the width of the speed range",
                self.speed_step
            ));
        }
        if !(self.tolerance.is_finite()
            && self.tolerance > 0.0
            && self.tolerance <= self.speed_step)
        {
            return Err(format!(
                "tolerance {} m/s must be above 0 and at most the speed step",
                self.tolerance
            ));
        }
        self.disturbance
            .validate()
            .map_err(|e| format!("path following: {e}"))?;
        if !(self.min_frequency.is_finite()
            && self.min_frequency >= 0.0
            && self.min_frequency <= 50.0)
        {
            return Err(format!(
                "min_frequency {} Hz must be within 0 to 50 Hz",
                self.min_frequency
            ));
        }
        self.criteria.validate()
    }

    /// The speeds of the upward grid: `low, low + step, …`, the last one clipped to `high`.
    pub fn grid(&self) -> Vec<f64> {
        let (low, high) = self.speed_range;
        let steps = ((high - low) / self.speed_step - 1e-9).ceil().max(0.0) as usize;
        (0..=steps)
            .map(|k| (low + k as f64 * self.speed_step).min(high))
            .collect()
    }
}

/// What a run at one speed settled on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Motion {
    /// Returned to the stationary solution (below the rest amplitude, or decaying).
    Stationary,
    /// A settled limit cycle (periodic).
    Periodic,
    /// Still oscillating at the end of the run without settling: growing, or irregular.
    Oscillating,
    /// The run stopped on a model failure (e.g. a wheelset left the contact table).
    Failed,
}

impl Motion {
    /// True for every motion that is not a return to rest.
    pub fn is_oscillating(self) -> bool {
        !matches!(self, Motion::Stationary)
    }

    /// The name used in CSV files.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Stationary => "stationary",
            Motion::Periodic => "periodic",
            Motion::Oscillating => "oscillating",
            Motion::Failed => "failed",
        }
    }
}

/// The result of one run at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchPoint {
    /// Speed, m/s.
    pub speed: f64,
    /// What the motion settled on.
    pub motion: Motion,
    /// Half peak-to-peak lateral displacement of wheelsets 1–4 over the last window, m.
    pub wheelset_amplitudes: [f64; 4],
    /// Half peak-to-peak lateral displacement of frames 1, 2 over the last window, m.
    pub frame_amplitudes: [f64; 2],
    /// Frequency of the wheelset with the largest amplitude over the last window (from its mean
    /// crossings), Hz.
    pub frequency: Option<f64>,
    /// Simulated time of the run, s.
    pub simulated_time: f64,
    /// The model failure that stopped the run, if any.
    pub failure: Option<String>,
    /// The state at the end of the run (the start of the next step of a branch).
    pub end_state: State,
}

impl BranchPoint {
    /// The largest half peak-to-peak of the four wheelsets, m.
    pub fn vehicle_amplitude(&self) -> f64 {
        self.wheelset_amplitudes.iter().fold(0.0, |a, &b| a.max(b))
    }

    /// The amplitude of the solution the run settled on: the measured half peak-to-peak of
    /// wheelsets 1–4 then frames 1–2 (m), and zeros for the stationary solution (whose
    /// measured residual is only the remainder of the decaying disturbance).
    pub fn solution_amplitudes(&self) -> [f64; 6] {
        let mut out = [0.0; 6];
        if self.motion.is_oscillating() {
            out[..4].copy_from_slice(&self.wheelset_amplitudes);
            out[4..].copy_from_slice(&self.frame_amplitudes);
        }
        out
    }
}

/// A transition speed (v_h or v_n) found by the path following.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Transition {
    /// Between `lower` (the motion returns to rest) and `upper` (it oscillates), m/s.
    Found {
        /// Fastest speed known to return to rest, m/s.
        lower: f64,
        /// Slowest speed known to oscillate, m/s.
        upper: f64,
    },
    /// No oscillation anywhere in the speed range (or, for v_n, no limit cycle to follow).
    NotInRange,
    /// Already oscillating at the lowest speed of the range.
    BelowRange,
    /// A model failure stopped the branch before the transition was reached.
    Interrupted {
        /// Speed of the failing run, m/s.
        speed: f64,
    },
}

impl Transition {
    /// The transition speed (middle of the final bracket), m/s, when found.
    pub fn speed(&self) -> Option<f64> {
        match *self {
            Transition::Found { lower, upper } => Some(0.5 * (lower + upper)),
            _ => None,
        }
    }

    /// A short description for tables and notes.
    pub fn describe(&self) -> String {
        match *self {
            Transition::Found { lower, upper } => {
                format!(
                    "{:.1} km/h (between {:.2} and {:.2})",
                    0.5 * (lower + upper) / KMH,
                    lower / KMH,
                    upper / KMH
                )
            }
            Transition::NotInRange => "none in range".to_string(),
            Transition::BelowRange => "below the speed range".to_string(),
            Transition::Interrupted { speed } => {
                format!(
                    "not reached: the branch stopped at {:.1} km/h on a model failure",
                    speed / KMH
                )
            }
        }
    }
}

/// Why a branch ended.
#[derive(Debug, Clone, PartialEq)]
pub enum BranchEnd {
    /// It reached the end of the speed range (top for the upward, bottom for the downward).
    RangeEnd,
    /// The motion returned to rest (the downward branch at v_n).
    ReturnedToRest,
    /// A run failed; the branch stops there.
    Failure {
        /// Speed of the failing run, m/s.
        speed: f64,
        /// The failure.
        message: String,
    },
}

/// One downward sweep: from the largest oscillation of one oscillating stretch of the upward
/// branch down to the return to rest.
#[derive(Debug, Clone, PartialEq)]
pub struct DownwardBranch {
    /// The points, by decreasing speed (grid and bisection points).
    pub points: Vec<BranchPoint>,
    /// Why the sweep ended.
    pub end: BranchEnd,
    /// The lowest speed at which this limit cycle persists.
    pub nonlinear_critical: Transition,
}

/// The bifurcation diagram and the transition speeds of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFollowing {
    /// The upward branch, by increasing speed (grid and bisection points).
    pub upward: Vec<BranchPoint>,
    /// Why the upward branch ended.
    pub upward_end: BranchEnd,
    /// One downward sweep for each oscillating stretch of the upward branch (from the lowest).
    pub downward: Vec<DownwardBranch>,
    /// The Hopf bifurcation speed v_h: the lowest speed at which the disturbed equilibrium
    /// does not return to rest.
    pub hopf: Transition,
    /// The nonlinear critical speed v_n: the lowest speed at which any of the followed limit
    /// cycles persists.
    pub nonlinear_critical: Transition,
    /// Speeds at which Newton's method found no equilibrium (the previous one was used), m/s.
    pub equilibrium_failures: Vec<f64>,
}

impl PathFollowing {
    /// Every point of the downward sweeps.
    pub fn downward_points(&self) -> impl Iterator<Item = &BranchPoint> {
        self.downward.iter().flat_map(|b| b.points.iter())
    }

    /// The point of either branch with the largest vehicle amplitude among the oscillating ones.
    pub fn largest_oscillation(&self) -> Option<&BranchPoint> {
        self.upward
            .iter()
            .chain(self.downward_points())
            .filter(|p| p.motion.is_oscillating() && p.failure.is_none())
            .max_by(|a, b| a.vehicle_amplitude().total_cmp(&b.vehicle_amplitude()))
    }

    /// The oscillating point of either branch whose speed is nearest to `speed` (m/s); the
    /// downward sweeps win a tie (they follow the limit cycles).
    pub fn nearest_oscillation(&self, speed: f64) -> Option<&BranchPoint> {
        self.downward_points()
            .chain(&self.upward)
            .filter(|p| p.motion.is_oscillating() && p.failure.is_none())
            .min_by(|a, b| (a.speed - speed).abs().total_cmp(&(b.speed - speed).abs()))
    }
}

/// A time history of the full state sampled at a fixed interval.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StateHistory {
    /// Sample times, s.
    pub times: Vec<f64>,
    /// The full state at each sample.
    pub states: Vec<State>,
}

/// Everything one run needs.
#[derive(Debug, Clone, Copy)]
pub struct RunSetup<'a> {
    /// The vehicle model.
    pub model: &'a Arc<VehicleModel>,
    /// The time integrator.
    pub integrator: Integrator,
    /// Crosswind speed U (m/s, positive = centrifugal).
    pub crosswind: f64,
    /// How the run is judged.
    pub criteria: &'a MotionCriteria,
}

impl RunSetup<'_> {
    fn inputs(&self, speed: f64) -> Inputs {
        Inputs::steady(speed, self.crosswind)
    }
}

/// Lateral displacement channels: wheelsets 1–4, then frames 1, 2.
const CHANNELS: [usize; 6] = [
    index::WHEELSET_Y[0],
    index::WHEELSET_Y[1],
    index::WHEELSET_Y[2],
    index::WHEELSET_Y[3],
    index::FRAME_Y[0],
    index::FRAME_Y[1],
];

/// What one analysis window showed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindowSummary {
    /// Half peak-to-peak of wheelsets 1–4 then frames 1, 2, m.
    pub amplitudes: [f64; 6],
    /// Frequency of the wheelset with the largest amplitude, Hz.
    pub frequency: Option<f64>,
    /// Cycle spread of that wheelset (from [`analyse`]).
    pub cycle_spread: Option<f64>,
}

impl WindowSummary {
    fn vehicle_amplitude(&self) -> f64 {
        self.amplitudes[..4].iter().fold(0.0, |a, &b| a.max(b))
    }
}

/// The verdict on a run after some windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Not decided yet: run another window.
    Continue,
    /// Decided.
    Settled(Motion),
}

/// What a run starts from, which decides how it is judged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunPurpose {
    /// From the equilibrium plus the small disturbance: after `trend_time`, three successive
    /// falling windows that extrapolate to zero (an exponential decay) mean a return to rest,
    /// and three successive rising ones an unstable equilibrium; the run ends there. (An
    /// unstable grid point of the upward branch is then run on to its limit cycle as a
    /// [`RunPurpose::Continued`] run from its end state.) A decay that levels off (towards a
    /// limit cycle smaller than the disturbance, as just above a supercritical Hopf point) is
    /// left to `max_time`, where it is judged as a continued run.
    Disturbed {
        /// Whether the quasi-static equilibrium at the run's speed is linearly stable.
        equilibrium_stable: bool,
    },
    /// From a limit cycle at a nearby speed: run until the motion is at rest, periodic, or
    /// `max_time`. A motion still falling slowly at `max_time` returns to rest when the
    /// equilibrium at this speed is linearly stable, and approaches a smaller limit cycle when
    /// it is unstable (it cannot come to rest there).
    Continued {
        /// Whether the quasi-static equilibrium at the run's speed is linearly stable.
        equilibrium_stable: bool,
    },
}

/// Judges a run from the summaries of its windows so far (`elapsed` s simulated), by the
/// criteria. The vehicle is at rest as soon as the largest wheelset amplitude of a window is
/// below `rest_amplitude`. Before `settling_time` nothing else is decided. Then it is on a
/// limit cycle
/// ([`Motion::Periodic`]) when that amplitude has changed by less than `amplitude_tolerance`
/// over each of the last two window pairs, the window shows a period and its cycle spread is at
/// most `cycle_spread_tolerance`. For a [`RunPurpose::Disturbed`] run, from `trend_time` on,
/// three successive falling windows whose Aitken Δ² extrapolation is within 10 % of their last
/// value of zero are a return to rest and three rising ones an oscillation. At `max_time` a
/// falling amplitude is a return to rest when the equilibrium is linearly stable, and anything
/// else an oscillation (for both purposes).
pub fn judge_motion(
    criteria: &MotionCriteria,
    windows: &[WindowSummary],
    elapsed: f64,
    purpose: RunPurpose,
) -> Verdict {
    let Some(last) = windows.last() else {
        return Verdict::Continue;
    };
    // Below the rest amplitude the motion is at rest whenever it gets there: no mode can hide
    // under a hundredth of the disturbance and grow later within any run.
    if last.vehicle_amplitude() < criteria.rest_amplitude {
        return Verdict::Settled(Motion::Stationary);
    }
    if elapsed + 1e-9 < criteria.settling_time {
        return Verdict::Continue;
    }
    let first_judged = ((criteria.settling_time / criteria.window).round() as usize)
        .saturating_sub(1)
        .min(windows.len() - 1);
    let amplitudes: Vec<f64> = windows[first_judged..]
        .iter()
        .map(WindowSummary::vehicle_amplitude)
        .collect();
    let n = amplitudes.len();
    let at_end = elapsed + 1e-9 >= criteria.max_time;
    let falling = n >= 2 && amplitudes[n - 1] < amplitudes[n - 2];
    if n >= 3 {
        let steady = |x: f64, y: f64| (x - y).abs() <= criteria.amplitude_tolerance * x.max(y);
        let periodic = last.frequency.is_some()
            && last
                .cycle_spread
                .is_some_and(|s| s <= criteria.cycle_spread_tolerance);
        if periodic
            && steady(amplitudes[n - 1], amplitudes[n - 2])
            && steady(amplitudes[n - 2], amplitudes[n - 3])
        {
            return Verdict::Settled(Motion::Periodic);
        }
    }
    match purpose {
        RunPurpose::Disturbed { equilibrium_stable } => {
            if n >= 3 && elapsed + 1e-9 >= criteria.trend_time {
                let (a, b, c) = (amplitudes[n - 3], amplitudes[n - 2], amplitudes[n - 1]);
                // Aitken's Δ² extrapolation of the amplitude sequence: zero for an exponential
                // decay to rest, the cycle's amplitude for an approach to a limit cycle.
                let curvature = (c - b) - (b - a);
                let limit = if curvature > 0.0 {
                    c - (c - b) * (c - b) / curvature
                } else {
                    c
                };
                if a > b && b > c && limit.abs() <= 0.1 * c {
                    return Verdict::Settled(Motion::Stationary);
                }
                if a < b && b < c {
                    return Verdict::Settled(Motion::Oscillating);
                }
            }
            if at_end {
                return Verdict::Settled(if falling && equilibrium_stable {
                    Motion::Stationary
                } else {
                    Motion::Oscillating
                });
            }
            Verdict::Continue
        }
        RunPurpose::Continued { equilibrium_stable } => {
            if !at_end {
                return Verdict::Continue;
            }
            Verdict::Settled(if falling && equilibrium_stable {
                Motion::Stationary
            } else {
                Motion::Oscillating
            })
        }
    }
}

/// Samples `duration` s of the motion from `start` at `speed` (m/s) every
/// `criteria.sample_interval` (the start state included). On a model failure the samples so
/// far are returned with the failure; only an invalid setting is an error.
pub fn record_history(
    setup: &RunSetup<'_>,
    speed: f64,
    start: &State,
    duration: f64,
) -> Result<(StateHistory, Option<SimulationFailure>), SimulationFailure> {
    let mut simulation = Simulation::new(
        Arc::clone(setup.model),
        setup.integrator,
        *start,
        0.0,
        setup.inputs(speed),
    )?;
    let dt = setup.criteria.sample_interval;
    let samples = (duration / dt).round() as usize;
    let mut history = StateHistory {
        times: Vec::with_capacity(samples + 1),
        states: Vec::with_capacity(samples + 1),
    };
    history.times.push(0.0);
    history.states.push(*start);
    for k in 1..=samples {
        let t = k as f64 * dt;
        if let Err(failure) = simulation.advance_to(t, |_, _| {}) {
            return Ok((history, Some(failure)));
        }
        history.times.push(t);
        history.states.push(*simulation.state());
    }
    Ok((history, None))
}

/// Summarises a window of samples.
fn summarise(times: &[f64], channels: &[Vec<f64>; 6]) -> WindowSummary {
    let mut amplitudes = [0.0; 6];
    let mut dominant = (0.0, None, None);
    for (k, values) in channels.iter().enumerate() {
        let o = analyse(times, values);
        amplitudes[k] = o.half_peak_to_peak;
        if k < 4 && o.half_peak_to_peak > dominant.0 {
            dominant = (
                o.half_peak_to_peak,
                o.period.map(|p| 1.0 / p),
                o.cycle_spread,
            );
        }
    }
    WindowSummary {
        amplitudes,
        frequency: dominant.1,
        cycle_spread: dominant.2,
    }
}

/// One run at `speed` (m/s) from `start`, window by window until [`judge_motion`] decides.
/// A model failure gives a [`Motion::Failed`] point (never an error); only an invalid setting
/// is an error.
pub fn run_point(
    setup: &RunSetup<'_>,
    speed: f64,
    start: &State,
    purpose: RunPurpose,
) -> Result<BranchPoint, String> {
    let criteria = setup.criteria;
    let mut simulation = Simulation::new(
        Arc::clone(setup.model),
        setup.integrator,
        *start,
        0.0,
        setup.inputs(speed),
    )
    .map_err(|e| e.to_string())?;
    let dt = criteria.sample_interval;
    let per_window = (criteria.window / dt).round().max(16.0) as usize;
    let mut windows: Vec<WindowSummary> = Vec::new();
    let mut sample = 0usize;
    let mut times = Vec::with_capacity(per_window);
    let mut channels: [Vec<f64>; 6] = Default::default();
    loop {
        times.clear();
        channels.iter_mut().for_each(Vec::clear);
        for _ in 0..per_window {
            sample += 1;
            let t = sample as f64 * dt;
            if let Err(failure) = simulation.advance_to(t, |_, _| {}) {
                let last = windows.last().copied();
                return Ok(BranchPoint {
                    speed,
                    motion: Motion::Failed,
                    wheelset_amplitudes: last.map_or([0.0; 4], |w| {
                        [
                            w.amplitudes[0],
                            w.amplitudes[1],
                            w.amplitudes[2],
                            w.amplitudes[3],
                        ]
                    }),
                    frame_amplitudes: last.map_or([0.0; 2], |w| [w.amplitudes[4], w.amplitudes[5]]),
                    frequency: None,
                    simulated_time: simulation.time(),
                    failure: Some(failure.to_string()),
                    end_state: *simulation.state(),
                });
            }
            let state = simulation.state();
            times.push(t);
            for (channel, &i) in channels.iter_mut().zip(&CHANNELS) {
                channel.push(state[i]);
            }
        }
        windows.push(summarise(&times, &channels));
        let elapsed = sample as f64 * dt;
        if let Verdict::Settled(motion) = judge_motion(criteria, &windows, elapsed, purpose) {
            let last = windows[windows.len() - 1];
            let a = last.amplitudes;
            return Ok(BranchPoint {
                speed,
                motion,
                wheelset_amplitudes: [a[0], a[1], a[2], a[3]],
                frame_amplitudes: [a[4], a[5]],
                frequency: last.frequency,
                simulated_time: elapsed,
                failure: None,
                end_state: *simulation.state(),
            });
        }
    }
}

/// The equilibrium at `speed` from Newton's method started at `guess`, or `guess` itself when
/// Newton fails (second value false).
fn equilibrium_or_guess(setup: &RunSetup<'_>, speed: f64, guess: &State) -> (State, bool) {
    match quasi_static_state(
        setup.model,
        &setup.inputs(speed),
        guess[index::DISTANCE],
        guess,
    ) {
        Ok(state) => (state, true),
        Err(_) => (*guess, false),
    }
}

/// Whether the equilibrium at `speed` (Newton from `guess`) is linearly stable: its least-damped
/// oscillatory mode above `min_frequency` has a negative real part. When the equilibrium or its
/// modes cannot be computed the answer is "stable", which leaves the decision to the run's own
/// trend (a falling amplitude is then a return to rest).
fn equilibrium_stable(setup: &RunSetup<'_>, speed: f64, guess: &State, min_frequency: f64) -> bool {
    let inputs = setup.inputs(speed);
    quasi_static_state(setup.model, &inputs, guess[index::DISTANCE], guess)
        .map_or(true, |equilibrium| {
            linearly_stable(setup, speed, &equilibrium, min_frequency)
        })
}

/// Whether `equilibrium` (at `speed`) is linearly stable, as [`equilibrium_stable`].
fn linearly_stable(
    setup: &RunSetup<'_>,
    speed: f64,
    equilibrium: &State,
    min_frequency: f64,
) -> bool {
    linear_modes(setup.model, &setup.inputs(speed), equilibrium)
        .ok()
        .and_then(|modes| least_damped_oscillation(&modes, min_frequency))
        .is_none_or(|mode| mode.eigenvalue.re < 0.0)
}

fn disturbed(state: &State, disturbance: &Disturbance) -> State {
    let mut start = *state;
    disturbance.apply(&mut start);
    start
}

/// Disturbed runs of grid points above the climb, computed ahead, by grid index.
type RunAhead = BTreeMap<usize, Result<BranchPoint, PathFollowingError>>;

/// The grid part of the upward branch while it is climbed.
struct Climb {
    /// The grid points so far, by increasing speed.
    points: Vec<BranchPoint>,
    /// Why the climb ended ([`BranchEnd::RangeEnd`] while it goes on).
    end: BranchEnd,
    /// Disturbed runs computed ahead.
    run_ahead: RunAhead,
}

/// Why a path following could not be run at all.
#[derive(Debug, Clone, PartialEq)]
pub struct PathFollowingError(pub String);

impl fmt::Display for PathFollowingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "path following: {}", self.0)
    }
}

impl std::error::Error for PathFollowingError {}

/// Runs the path-following method (see the module documentation) for the model with a steady
/// crosswind `crosswind` (m/s). `progress` is called once after every run (from any thread).
pub fn follow_path(
    model: &Arc<VehicleModel>,
    integrator: Integrator,
    crosswind: f64,
    settings: &PathFollowingSettings,
    progress: &(dyn Fn() + Sync),
) -> Result<PathFollowing, PathFollowingError> {
    settings.validate().map_err(PathFollowingError)?;
    integrator.validate().map_err(PathFollowingError)?;
    if !crosswind.is_finite() || crosswind.abs() > 60.0 {
        return Err(PathFollowingError(format!(
            "crosswind {crosswind} m/s must be finite and within ±60 m/s"
        )));
    }
    let setup = RunSetup {
        model,
        integrator,
        crosswind,
        criteria: &settings.criteria,
    };
    let (follower, mut equilibrium_failures) = PathFollower::new(&setup, settings, progress);

    // The upward branch: the climb to its first oscillation, then two sequences side by side
    // (see the module documentation). One is the rest of the climb, then the downward sweeps
    // from the starts that the grid points alone give, but the first oscillating one, below
    // which the bisection can extend its stretch. The other is the bisection for v_h, which
    // needs only the grid step below that point, then the sweep from the lowest point of its
    // stretch. Each sweep is kept with its start.
    let mut climb = Climb {
        points: Vec::with_capacity(follower.grid.len()),
        end: BranchEnd::RangeEnd,
        run_ahead: RunAhead::new(),
    };
    follower.climb(&mut climb, true)?;
    let bisect_below = first_oscillation_to_bisect(&climb);
    let bisected_point = bisect_below.as_ref().ok().map(|(_, point)| point.clone());
    let (climbed, refinement) = rayon::join(
        || {
            follower.climb(&mut climb, false)?;
            stretch_starts(&climb.points)
                .par_iter()
                .filter(|start| bisected_point.as_ref() != Some(*start))
                .map(|start| follower.sweep(start))
                .collect::<Result<Vec<_>, _>>()
        },
        || match bisect_below {
            Ok((k, first_oscillating)) => {
                let (hopf, points, failures) = follower.hopf_bisection(k)?;
                let lowest_sweep =
                    follower.sweep(lowest_of_stretch(&first_oscillating, &points))?;
                Ok((hopf, points, failures, Some(lowest_sweep)))
            }
            Err(hopf) => Ok((hopf, Vec::new(), Vec::new(), None)),
        },
    );
    let mut early_sweeps = climbed?;
    let (hopf, bisection_points, bisection_failures, lowest_sweep) = refinement?;
    early_sweeps.extend(lowest_sweep);
    equilibrium_failures.extend(bisection_failures);
    let upward_end = climb.end;
    let mut upward = climb.points;
    upward.extend(bisection_points);
    upward.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    let downward = follower.downward_sweeps(&upward, &early_sweeps)?;
    let nonlinear_critical = lowest_persistence(&downward);
    Ok(PathFollowing {
        upward,
        upward_end,
        downward,
        hopf,
        nonlinear_critical,
        equilibrium_failures,
    })
}

/// v_h found without bisection, or the first oscillating grid point of the climb (its index
/// and the point) to bisect below.
fn first_oscillation_to_bisect(climb: &Climb) -> Result<(usize, BranchPoint), Transition> {
    match climb.points.iter().position(|p| p.motion.is_oscillating()) {
        None => Err(match &climb.end {
            BranchEnd::Failure { speed, .. } => Transition::Interrupted { speed: *speed },
            _ => Transition::NotInRange,
        }),
        Some(0) => Err(Transition::BelowRange),
        Some(k) if climb.points[k].motion == Motion::Failed => Err(Transition::Interrupted {
            speed: climb.points[k].speed,
        }),
        Some(k) => Ok((k, climb.points[k].clone())),
    }
}

/// What every stage of one path following shares: the run setup, the settings, the speed
/// grid with the quasi-static equilibrium and its linear stability at each grid speed, and the
/// progress callback. Its methods are the stages: the climb up the grid, the disturbed runs,
/// the bisection of the Hopf point and the downward sweeps.
struct PathFollower<'a> {
    setup: &'a RunSetup<'a>,
    settings: &'a PathFollowingSettings,
    progress: &'a (dyn Fn() + Sync),
    grid: Vec<f64>,
    /// The quasi-static state at each grid speed (Newton continued along speed).
    equilibria: Vec<State>,
    /// Whether the equilibrium at each grid speed is linearly stable: it judges the disturbed
    /// runs and foretells which of them grow.
    stable: Vec<bool>,
}

impl<'a> PathFollower<'a> {
    /// The grid, its equilibria and their linear stability, with the grid speeds where
    /// Newton's method failed.
    fn new(
        setup: &'a RunSetup<'a>,
        settings: &'a PathFollowingSettings,
        progress: &'a (dyn Fn() + Sync),
    ) -> (Self, Vec<f64>) {
        let grid = settings.grid();
        let mut equilibrium_failures = Vec::new();
        let mut guess = [0.0; STATE_COUNT];
        let mut equilibria = Vec::with_capacity(grid.len());
        for &speed in &grid {
            let (state, found) = equilibrium_or_guess(setup, speed, &guess);
            if !found {
                equilibrium_failures.push(speed);
            }
            guess = state;
            equilibria.push(state);
        }
        let stable: Vec<bool> = grid
            .par_iter()
            .zip(equilibria.par_iter())
            .map(|(&speed, equilibrium)| {
                linearly_stable(setup, speed, equilibrium, settings.min_frequency)
            })
            .collect();
        let follower = PathFollower {
            setup,
            settings,
            progress,
            grid,
            equilibria,
            stable,
        };
        (follower, equilibrium_failures)
    }

    /// One run ([`run_point`]), reported to the progress callback.
    fn run(
        &self,
        speed: f64,
        start: &State,
        purpose: RunPurpose,
    ) -> Result<BranchPoint, PathFollowingError> {
        let point = run_point(self.setup, speed, start, purpose).map_err(PathFollowingError);
        (self.progress)();
        point
    }

    /// A run continued from a limit cycle, with the linear stability of the equilibrium at
    /// the nearest grid speed.
    fn continued(&self, speed: f64, start: &State) -> Result<BranchPoint, PathFollowingError> {
        let k = self
            .grid
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - speed).abs().total_cmp(&(b.1 - speed).abs()))
            .map_or(0, |(k, _)| k);
        let equilibrium_stable = equilibrium_stable(
            self.setup,
            speed,
            &self.equilibria[k],
            self.settings.min_frequency,
        );
        self.run(speed, start, RunPurpose::Continued { equilibrium_stable })
    }

    /// The disturbed equilibrium at grid speed `k`.
    fn disturbed_run(&self, k: usize) -> Result<BranchPoint, PathFollowingError> {
        self.run(
            self.grid[k],
            &disturbed(&self.equilibria[k], &self.settings.disturbance),
            RunPurpose::Disturbed {
                equilibrium_stable: self.stable[k],
            },
        )
    }

    /// The disturbed run at grid speed `k`: one run ahead, or the first of a new batch. The
    /// disturbed runs are independent of each other and run in parallel, in batches from the
    /// speed the climb needs next up to the next speed whose equilibrium is linearly unstable
    /// (where the climb is expected to oscillate and go on by continuation); those the climb
    /// has not reached yet wait in `run_ahead`.
    fn disturbed_at(
        &self,
        run_ahead: &mut RunAhead,
        k: usize,
    ) -> Result<BranchPoint, PathFollowingError> {
        if let Some(point) = run_ahead.remove(&k) {
            return point;
        }
        let last = (k..self.grid.len())
            .find(|&j| !self.stable[j])
            .unwrap_or(self.grid.len() - 1);
        let (point, later) = rayon::join(
            || self.disturbed_run(k),
            || {
                (k + 1..=last)
                    .into_par_iter()
                    .map(|j| (j, self.disturbed_run(j)))
                    .collect::<Vec<_>>()
            },
        );
        run_ahead.extend(later);
        point
    }

    /// Climbs the upward grid from the grid point after the last one of `climb`: the
    /// disturbed equilibrium after a stationary step, continuation after an oscillating one,
    /// until a failure or the top of the range, or with `to_first_oscillation` until the first
    /// point that does not return to rest.
    fn climb(
        &self,
        climb: &mut Climb,
        to_first_oscillation: bool,
    ) -> Result<(), PathFollowingError> {
        if matches!(climb.end, BranchEnd::Failure { .. }) {
            return Ok(());
        }
        for (k, &speed) in self.grid.iter().enumerate().skip(climb.points.len()) {
            let point = match climb.points.last() {
                Some(previous) if previous.motion.is_oscillating() => {
                    self.continued(speed, &previous.end_state)?
                }
                _ => {
                    let point = self.disturbed_at(&mut climb.run_ahead, k)?;
                    if point.motion.is_oscillating() && point.motion != Motion::Failed {
                        // Unstable: run the grown motion on to its limit cycle.
                        self.continued(speed, &point.end_state)?
                    } else {
                        point
                    }
                }
            };
            let failed = point.motion == Motion::Failed;
            let stop = failed || (to_first_oscillation && point.motion.is_oscillating());
            if failed {
                climb.end = BranchEnd::Failure {
                    speed: point.speed,
                    message: point.failure.clone().unwrap_or_default(),
                };
            }
            climb.points.push(point);
            if stop {
                break;
            }
        }
        Ok(())
    }

    /// v_h: bisection of the grid step below the first oscillation `k`, each point from its
    /// own equilibrium plus the disturbance; the bisection points and the speeds where Newton
    /// failed.
    fn hopf_bisection(
        &self,
        k: usize,
    ) -> Result<(Transition, Vec<BranchPoint>, Vec<f64>), PathFollowingError> {
        let (mut lower, mut upper) = (self.grid[k - 1], self.grid[k]);
        let mut lower_equilibrium = self.equilibria[k - 1];
        let mut points = Vec::new();
        let mut failures = Vec::new();
        while upper - lower > self.settings.tolerance {
            let middle = 0.5 * (lower + upper);
            let (equilibrium, found) = equilibrium_or_guess(self.setup, middle, &lower_equilibrium);
            if !found {
                failures.push(middle);
            }
            let equilibrium_stable = linearly_stable(
                self.setup,
                middle,
                &equilibrium,
                self.settings.min_frequency,
            );
            let point = self.run(
                middle,
                &disturbed(&equilibrium, &self.settings.disturbance),
                RunPurpose::Disturbed { equilibrium_stable },
            )?;
            if point.motion.is_oscillating() {
                upper = middle;
            } else {
                lower = middle;
                lower_equilibrium = equilibrium;
            }
            points.push(point);
        }
        Ok((Transition::Found { lower, upper }, points, failures))
    }

    /// The downward sweep from `start`, kept with its start.
    fn sweep(
        &self,
        start: &BranchPoint,
    ) -> Result<(BranchPoint, DownwardBranch), PathFollowingError> {
        let continued = |speed: f64, state: &State| self.continued(speed, state);
        follow_downward(start, self.settings, &continued).map(|branch| (start.clone(), branch))
    }

    /// Downward sweeps from the lowest and the largest oscillation of each oscillating
    /// stretch of `upward`: those in `early_sweeps` were run early from the right start, the
    /// others (if any) run now, in parallel.
    fn downward_sweeps(
        &self,
        upward: &[BranchPoint],
        early_sweeps: &[(BranchPoint, DownwardBranch)],
    ) -> Result<Vec<DownwardBranch>, PathFollowingError> {
        stretch_starts(upward)
            .par_iter()
            .map(
                |start| match early_sweeps.iter().find(|(early, _)| early == start) {
                    Some((_, branch)) => Ok(branch.clone()),
                    None => self.sweep(start).map(|(_, branch)| branch),
                },
            )
            .collect()
    }
}

/// The lowest and the largest oscillation of each stretch of successive oscillating (not
/// failed) points of the upward branch: the starts of the downward sweeps.
///
/// A stretch of the grid can hold more than one family of limit cycles (for example small
/// bogie cycles from v_h on and, further up, larger ones with flange contact, with no
/// stationary grid point between them). A sweep down from the largest cycle follows only its
/// own family, which may end above v_h; the sweep from the stretch's lowest point follows the
/// family born at its lower end, so that v_n ≤ v_h holds by construction.
fn stretch_starts(upward: &[BranchPoint]) -> Vec<BranchPoint> {
    let mut starts: Vec<BranchPoint> = Vec::new();
    let mut stretch: Option<(&BranchPoint, &BranchPoint)> = None;
    let close = |stretch: Option<(&BranchPoint, &BranchPoint)>, starts: &mut Vec<BranchPoint>| {
        if let Some((lowest, largest)) = stretch {
            starts.push(lowest.clone());
            if largest.speed != lowest.speed {
                starts.push(largest.clone());
            }
        }
    };
    for point in upward {
        if point.motion.is_oscillating() && point.motion != Motion::Failed {
            stretch = match stretch {
                None => Some((point, point)),
                Some((lowest, largest))
                    if point.vehicle_amplitude() > largest.vehicle_amplitude() =>
                {
                    Some((lowest, point))
                }
                kept => kept,
            };
        } else {
            close(stretch.take(), &mut starts);
        }
    }
    close(stretch, &mut starts);
    starts
}

/// The lowest point of the oscillating stretch of the upward branch that holds
/// `first_oscillating`, the first oscillating grid point, when below it there are only the
/// `bisection` points and stationary grid points: the point itself, or the lowest of the
/// bisection points that, with all between them and it, oscillate (and have not failed).
fn lowest_of_stretch<'a>(
    first_oscillating: &'a BranchPoint,
    bisection: &'a [BranchPoint],
) -> &'a BranchPoint {
    let mut below: Vec<&BranchPoint> = bisection.iter().collect();
    below.sort_by(|a, b| b.speed.total_cmp(&a.speed));
    below
        .into_iter()
        .take_while(|p| p.motion.is_oscillating() && p.motion != Motion::Failed)
        .last()
        .unwrap_or(first_oscillating)
}

/// v_n over all sweeps: the lowest found persistence; below the range if any sweep reached the
/// bottom still oscillating; interrupted if a failure stopped every sweep before its end.
fn lowest_persistence(downward: &[DownwardBranch]) -> Transition {
    if downward
        .iter()
        .any(|b| b.nonlinear_critical == Transition::BelowRange)
    {
        return Transition::BelowRange;
    }
    let found = downward
        .iter()
        .filter_map(|b| match b.nonlinear_critical {
            Transition::Found { lower, upper } => Some((lower, upper)),
            _ => None,
        })
        .min_by(|a, b| a.0.total_cmp(&b.0));
    match found {
        Some((lower, upper)) => Transition::Found { lower, upper },
        None => downward
            .iter()
            .find_map(|b| match b.nonlinear_critical {
                Transition::Interrupted { speed } => Some(Transition::Interrupted { speed }),
                _ => None,
            })
            .unwrap_or(Transition::NotInRange),
    }
}

fn follow_downward(
    start: &BranchPoint,
    settings: &PathFollowingSettings,
    continued: &(dyn Fn(f64, &State) -> Result<BranchPoint, PathFollowingError> + Sync),
) -> Result<DownwardBranch, PathFollowingError> {
    let finish = |points: Vec<BranchPoint>, end: BranchEnd, nonlinear_critical: Transition| {
        Ok(DownwardBranch {
            points,
            end,
            nonlinear_critical,
        })
    };
    let low = settings.speed_range.0;
    let mut downward = vec![start.clone()];
    let mut speed = start.speed;
    loop {
        if speed <= low + 1e-9 {
            return finish(downward, BranchEnd::RangeEnd, Transition::BelowRange);
        }
        speed = (speed - settings.speed_step).max(low);
        let previous = &downward[downward.len() - 1];
        let point = continued(speed, &previous.end_state)?;
        match point.motion {
            Motion::Failed => {
                let end = BranchEnd::Failure {
                    speed,
                    message: point.failure.clone().unwrap_or_default(),
                };
                downward.push(point);
                return finish(downward, end, Transition::Interrupted { speed });
            }
            Motion::Stationary => {
                let (mut lower, mut upper) = (speed, previous.speed);
                let mut upper_state = previous.end_state;
                downward.push(point);
                let mut extra = Vec::new();
                while upper - lower > settings.tolerance {
                    let middle = 0.5 * (lower + upper);
                    let point = continued(middle, &upper_state)?;
                    // A failure is not a return to rest, but its state cannot be continued.
                    match point.motion {
                        Motion::Stationary => lower = middle,
                        Motion::Failed => upper = middle,
                        Motion::Periodic | Motion::Oscillating => {
                            upper = middle;
                            upper_state = point.end_state;
                        }
                    }
                    extra.push(point);
                }
                downward.extend(extra);
                downward.sort_by(|a, b| b.speed.total_cmp(&a.speed));
                return finish(
                    downward,
                    BranchEnd::ReturnedToRest,
                    Transition::Found { lower, upper },
                );
            }
            Motion::Periodic | Motion::Oscillating => downward.push(point),
        }
    }
}
