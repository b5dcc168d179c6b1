//! The running-stability criteria of EN 14363 for a run over irregular track: the sliding rms of
//! the sum of guiding forces ΣY of a wheelset (normal method) and of the bogie-frame lateral
//! acceleration (simplified method), each band-pass filtered about the instability frequency.
//!
//! As applied here (EN 14363:2016, running stability; the values as reproduced in the
//! secondary literature, since the standard itself was not at hand — check against it before a
//! homologation use):
//!
//! - the signal is band-pass filtered to f0 ± 2 Hz, f0 the frequency of the instability
//!   (here the hunting frequency of the bifurcation analysis);
//! - its rms is taken over windows of 100 m of track, moved in steps of 10 m;
//! - ΣY: the largest sliding rms must stay below (ΣY)rms,lim = (10 + 2Q0/3)/2 kN, half the
//!   Prud'homme limit 10 + 2Q0/3 kN (2Q0 the static wheelset load in kN);
//! - bogie-frame lateral acceleration: below (12 − m⁺/5)/2 m/s², m⁺ the bogie mass in t.
//!
//! Sources, **secondary**: the criteria as listed in GENSYS's notes on EN 14363/UIC 518
//! acceptance tests (gensys.se, "UIC518 tests"; band f0 ± 2 Hz and sliding rms for ΣY) and in
//! Iwnicki (ed.), *Handbook of Railway Vehicle Dynamics*, 2nd ed., 2019, chapter on the
//! acceptance of railway vehicles (Prud'homme's limit). The standard does not fix the filter's
//! characteristic in what we could read; the fourth-order Butterworth band-pass of
//! [`BandPass`] (−3 dB at f0 ± 2 Hz) is our choice.

use std::sync::Arc;

use rayon::prelude::*;

use super::equilibrium::quasi_static_state;
use super::filter::BandPass;
use crate::simulation::{Integrator, Simulation};
use crate::vehicle::model::{Inputs, VehicleModel};
use crate::vehicle::state::{State, STATE_COUNT};

/// Most samples of one run (an hour at [`SAMPLING_INTERVAL`]), so that a run's memory is
/// bounded before it starts.
pub const MAX_RUN_SAMPLES: f64 = 1_800_000.0;

/// Length of the sliding window, m.
pub const WINDOW_LENGTH: f64 = 100.0;
/// Step of the sliding window, m.
pub const WINDOW_STEP: f64 = 10.0;
/// Half width of the pass band about f0, Hz.
pub const HALF_BANDWIDTH: f64 = 2.0;
/// Lowest lower band edge, Hz: with f0 below 2.5 Hz the band f0 − 2 Hz would reach down to the
/// quasi-static part of the signal (curving forces); the band then starts here.
pub const MIN_LOWER_EDGE: f64 = 0.5;

/// Most speeds of one assessment.
pub const MAX_SPEEDS: usize = 100;
/// The speeds, km/h, an assessment accepts.
pub const SPEED_RANGE_KMH: (f64, f64) = (10.0, 900.0);
/// The run lengths, m, an assessment accepts: at least two windows after the settling, at most
/// 100 km.
pub const LENGTH_RANGE: (f64, f64) = (200.0, 100_000.0);
/// The instability frequencies f0, Hz, a filter accepts.
pub const FREQUENCY_RANGE: (f64, f64) = (0.2, 20.0);

/// `value` (in `unit`) given as `name` must be finite and within `(low, high)`; `why` follows
/// the allowed range in the message.
fn check_within(
    name: &str,
    value: f64,
    (low, high): (f64, f64),
    unit: &str,
    why: &str,
) -> Result<(), String> {
    if value.is_finite() && (low..=high).contains(&value) {
        Ok(())
    } else {
        Err(format!(
            "{name} {value} {unit} must lie in {low}–{high} {unit}{why}"
        ))
    }
}

/// Checks a speed `value` (km/h) given as `name`.
pub fn check_speed_kmh(name: &str, value: f64) -> Result<(), String> {
    check_within(&format!("{name}:"), value, SPEED_RANGE_KMH, "km/h", "")
}

/// Checks a run length `value` (m) given as `name`.
pub fn check_length(name: &str, value: f64) -> Result<(), String> {
    check_within(
        name,
        value,
        LENGTH_RANGE,
        "m",
        " (two windows of 100 m after the settling)",
    )
}

/// Checks an instability frequency `value` (Hz) given as `name`.
pub fn check_frequency(name: &str, value: f64) -> Result<(), String> {
    check_within(name, value, FREQUENCY_RANGE, "Hz", "")
}

/// (ΣY)rms,lim in N for the static wheelset load `wheelset_load` (2Q0) in N.
pub fn guiding_force_limit(wheelset_load: f64) -> f64 {
    let kilonewtons = wheelset_load * 1e-3;
    (10.0 + kilonewtons / 3.0) / 2.0 * 1e3
}

/// The limit of the bogie-frame lateral acceleration's sliding rms, m/s², for the bogie mass
/// `bogie_mass` in kg (frame and wheelsets).
pub fn frame_acceleration_limit(bogie_mass: f64) -> f64 {
    (12.0 - bogie_mass * 1e-3 / 5.0) / 2.0
}

/// The sliding rms of `signal` sampled every `interval` s at the constant speed `speed` m/s:
/// windows of [`WINDOW_LENGTH`] moved by [`WINDOW_STEP`]. Returns (distance of the window's
/// end from the start of the signal in m, rms) for every complete window.
pub fn sliding_rms(signal: &[f64], interval: f64, speed: f64) -> Result<Vec<(f64, f64)>, String> {
    let spacing = speed * interval;
    if !(spacing.is_finite() && spacing > 0.0) {
        return Err(format!(
            "speed {speed} m/s and sampling interval {interval} s: both must be positive"
        ));
    }
    let window = (WINDOW_LENGTH / spacing).round() as usize;
    let step = ((WINDOW_STEP / spacing).round() as usize).max(1);
    if window < 2 || window > signal.len() {
        return Err(format!(
            "{} samples cover {:.1} m; the sliding rms needs at least one window of {WINDOW_LENGTH} m with 2 samples or more",
            signal.len(),
            signal.len() as f64 * spacing
        ));
    }
    // Running sum of squares: each window costs O(1).
    let mut prefix = Vec::with_capacity(signal.len() + 1);
    prefix.push(0.0);
    let mut sum = 0.0;
    for x in signal {
        sum += x * x;
        prefix.push(sum);
    }
    let mut out = Vec::new();
    let mut start = 0;
    while start + window <= signal.len() {
        let energy = (prefix[start + window] - prefix[start]).max(0.0);
        out.push((
            (start + window) as f64 * spacing,
            (energy / window as f64).sqrt(),
        ));
        start += step;
    }
    Ok(out)
}

/// The assessment of one signal against one limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Assessment {
    /// The instability frequency f0 used, Hz.
    pub frequency: f64,
    /// The largest sliding rms of the filtered signal (the signal's unit).
    pub max_rms: f64,
    /// The limit (same unit).
    pub limit: f64,
}

impl Assessment {
    /// max_rms / limit.
    pub fn ratio(&self) -> f64 {
        self.max_rms / self.limit
    }

    /// Whether the criterion holds (the largest sliding rms stays below the limit).
    pub fn passes(&self) -> bool {
        self.max_rms < self.limit
    }
}

/// Filters `signal` (sampled every `interval` s at `speed` m/s) to f0 ± 2 Hz and compares its
/// largest sliding rms with `limit`. The first window starts after `settle` m of the signal, so
/// that the filter's start from rest does not enter the assessment.
pub fn assess(
    signal: &[f64],
    interval: f64,
    speed: f64,
    frequency: f64,
    limit: f64,
    settle: f64,
) -> Result<Assessment, String> {
    if !(frequency.is_finite() && frequency > 0.0) {
        return Err(format!(
            "instability frequency {frequency} Hz: it must be positive"
        ));
    }
    let low = (frequency - HALF_BANDWIDTH).max(MIN_LOWER_EDGE);
    let filter = BandPass::new(low, frequency + HALF_BANDWIDTH, interval)?;
    let filtered = filter.apply(signal);
    let skip = ((settle / (speed * interval)).round() as usize).min(filtered.len());
    let windows = sliding_rms(&filtered[skip..], interval, speed)?;
    let max_rms = windows.iter().map(|w| w.1).fold(0.0, f64::max);
    Ok(Assessment {
        frequency,
        max_rms,
        limit,
    })
}

/// Sampling interval of the signals of a run, s: 500 Hz, a hundred times the top of the pass
/// band of any hunting frequency below 3 Hz, and every second step of the paper's 1 ms RK4.
pub const SAMPLING_INTERVAL: f64 = 2e-3;

/// Track before the first assessed window, beyond the irregularity's fade-in, m: the
/// band-pass filter's start from rest has decayed within it (its slowest pole, at the 0.5 Hz
/// lower edge, decays by e in 0.6 s, under 50 m below 300 km/h).
pub const FILTER_SETTLING: f64 = 50.0;

/// What a run over irregular track measures: ΣY of each wheelset and the lateral acceleration
/// of the bogie frame above each wheelset, sampled every [`SAMPLING_INTERVAL`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunSignals {
    /// ΣY of wheelsets 1–4, N.
    pub guiding_force_sums: [Vec<f64>; 4],
    /// Frame lateral acceleration above wheelsets 1–4, m/s².
    pub frame_accelerations: [Vec<f64>; 4],
}

/// The assessment at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedAssessment {
    /// Running speed, m/s.
    pub speed: f64,
    /// ΣY, the worst wheelset.
    pub guiding_force: Assessment,
    /// Bogie-frame lateral acceleration, the worst position.
    pub frame_acceleration: Assessment,
}

/// Runs `model` (whose track carries the irregularity) at the constant `speed` over
/// `length` metres from the quasi-static state of the design track at that speed
/// (`start`), and records the signals.
pub fn run_over_track(
    model: &Arc<VehicleModel>,
    integrator: Integrator,
    start: State,
    speed: f64,
    crosswind: f64,
    length: f64,
) -> Result<RunSignals, String> {
    if !(length.is_finite() && length > 0.0 && speed.is_finite() && speed > 0.0) {
        return Err(format!(
            "a run over {length} m at {speed} m/s: both must be positive"
        ));
    }
    let duration = length / speed;
    let samples = (duration / SAMPLING_INTERVAL).ceil();
    if samples > MAX_RUN_SAMPLES {
        return Err(format!(
            "{length} m at {:.1} km/h takes {duration:.0} s, {samples} samples; at most \
             {MAX_RUN_SAMPLES} are allowed (an hour at {SAMPLING_INTERVAL} s)",
            speed * 3.6
        ));
    }
    let samples = samples as usize;
    let inputs = Inputs::steady(speed, crosswind);
    let mut simulation = Simulation::new(Arc::clone(model), integrator, start, 0.0, inputs)
        .map_err(|e| e.to_string())?;
    let mut signals = RunSignals::default();
    for series in signals
        .guiding_force_sums
        .iter_mut()
        .chain(&mut signals.frame_accelerations)
    {
        series.reserve(samples);
    }
    for k in 1..=samples {
        let time = k as f64 * SAMPLING_INTERVAL;
        simulation
            .advance_to(time, |_, _| {})
            .map_err(|e| e.to_string())?;
        let diagnostics = model
            .diagnostics(time, simulation.state(), &inputs)
            .map_err(|e| e.to_string())?;
        for (i, wheelset) in diagnostics.wheelsets.iter().enumerate() {
            signals.guiding_force_sums[i].push(wheelset.guiding_force_sum);
            signals.frame_accelerations[i].push(wheelset.frame_lateral_acceleration);
        }
    }
    Ok(signals)
}

/// Assesses `signals` of a run at `speed` by both criteria about the frequency `frequency`
/// (Hz), skipping the first `settle` metres: the largest sliding rms over the wheelsets (ΣY)
/// and over the frame positions (acceleration), against the limits of `model`'s vehicle.
pub fn assess_run(
    model: &VehicleModel,
    signals: &RunSignals,
    speed: f64,
    frequency: f64,
    settle: f64,
) -> Result<SpeedAssessment, String> {
    let parameters = model.parameters();
    let wheelset_load = 2.0 * model.static_wheel_load();
    let bogie_mass = parameters.bogie_frame.mass + 2.0 * parameters.wheelset.mass;
    let worst = |series: &[Vec<f64>; 4], limit: f64| -> Result<Assessment, String> {
        let mut worst: Option<Assessment> = None;
        for signal in series {
            let result = assess(signal, SAMPLING_INTERVAL, speed, frequency, limit, settle)?;
            if worst.is_none_or(|w| result.max_rms > w.max_rms) {
                worst = Some(result);
            }
        }
        worst.ok_or_else(|| "no signal to assess".to_string())
    };
    Ok(SpeedAssessment {
        speed,
        guiding_force: worst(
            &signals.guiding_force_sums,
            guiding_force_limit(wheelset_load),
        )?,
        frame_acceleration: worst(
            &signals.frame_accelerations,
            frame_acceleration_limit(bogie_mass),
        )?,
    })
}

/// One vehicle run over one irregular track at a series of speeds ([`SpeedSeries::assess`]).
#[derive(Debug, Clone)]
pub struct SpeedSeries<'a> {
    /// The vehicle on the design track, whose quasi-static state at each speed is the start.
    pub design: &'a VehicleModel,
    /// The same vehicle on the irregular track.
    pub irregular: &'a Arc<VehicleModel>,
    /// The integrator of the runs.
    pub integrator: Integrator,
    /// Crosswind, m/s.
    pub crosswind: f64,
    /// Length run at each speed, m.
    pub length: f64,
    /// The instability frequency f0 of the filter, Hz.
    pub frequency: f64,
}

impl SpeedSeries<'_> {
    /// Each speed (m/s) run from the design track's quasi-static state over the track and
    /// assessed by both criteria, the first [`FILTER_SETTLING`] metres after the
    /// irregularity's fade-in not assessed; in parallel over the speeds (the results in the
    /// order of `speeds`, the same on any number of threads). `done` is called after each.
    pub fn assess(
        &self,
        speeds: &[f64],
        done: &(dyn Fn() + Sync),
    ) -> Vec<Result<SpeedAssessment, String>> {
        let fade_in = self.irregular.irregularity().map_or(0.0, |t| t.fade_in());
        let settle = fade_in + FILTER_SETTLING;
        speeds
            .par_iter()
            .map(|&speed| {
                let outcome = (|| {
                    let start = quasi_static_state(
                        self.design,
                        &Inputs::steady(speed, self.crosswind),
                        0.0,
                        &[0.0; STATE_COUNT],
                    )
                    .map_err(|e| e.to_string())?;
                    let signals = run_over_track(
                        self.irregular,
                        self.integrator,
                        start,
                        speed,
                        self.crosswind,
                        self.length,
                    )?;
                    assess_run(self.irregular, &signals, speed, self.frequency, settle)
                })();
                done();
                outcome
            })
            .collect()
    }
}

/// The lowest speed of `results` (at `speeds`, m/s) at which the criterion `criterion`
/// fails, and the largest ratio of its rms to its limit over the speeds that were assessed.
pub fn first_exceeded(
    speeds: &[f64],
    results: &[Result<SpeedAssessment, String>],
    criterion: impl Fn(&SpeedAssessment) -> &Assessment,
) -> (Option<f64>, Option<f64>) {
    let mut first: Option<f64> = None;
    let mut largest: Option<f64> = None;
    for (&speed, result) in speeds.iter().zip(results) {
        if let Ok(assessment) = result {
            let assessment = criterion(assessment);
            largest = Some(largest.map_or(assessment.ratio(), |r| r.max(assessment.ratio())));
            if !assessment.passes() && first.is_none_or(|v| speed < v) {
                first = Some(speed);
            }
        }
    }
    (first, largest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn the_limits_of_the_paper_vehicle() {
        // 2Q0 = 110 kN: (10 + 110/3)/2 = 23.33 kN.
        assert!((guiding_force_limit(110e3) - 23_333.333).abs() < 1e-2);
        // Bogie 3300 kg frame + 2 × 1780 kg wheelsets = 6.86 t: (12 − 1.372)/2 = 5.314 m/s².
        assert!((frame_acceleration_limit(6860.0) - 5.314).abs() < 1e-9);
    }

    #[test]
    fn the_sliding_rms_of_a_sine_is_its_amplitude_over_root_two() {
        // 80 m/s, 1 ms: 100 m windows of 1250 samples; a 5 Hz sine has 6.25 periods in one.
        let (speed, dt) = (80.0, 1e-3);
        let signal: Vec<f64> = (0..25_000)
            .map(|i| 3.0 * (2.0 * PI * 4.0 * i as f64 * dt).sin())
            .collect();
        let windows = sliding_rms(&signal, dt, speed).unwrap();
        // (2000 m − 100 m)/10 m + 1 windows.
        assert_eq!(windows.len(), 191);
        for (_, rms) in &windows {
            // Whole periods per window (4 Hz: 5 periods in 1.25 s): exact up to rounding.
            assert!((rms - 3.0 / 2f64.sqrt()).abs() < 1e-9, "{rms}");
        }
    }

    #[test]
    fn a_hunting_signal_is_judged_inside_the_band_and_curving_forces_are_not() {
        let (speed, dt) = (80.0, 1e-3);
        let f0 = 2.9;
        // A steady curving force of 30 kN plus a hunting oscillation of 10 kN amplitude.
        let signal: Vec<f64> = (0..40_000)
            .map(|i| 30e3 + 10e3 * (2.0 * PI * f0 * i as f64 * dt).sin())
            .collect();
        let result = assess(&signal, dt, speed, f0, guiding_force_limit(110e3), 200.0).unwrap();
        let expected = 10e3 / 2f64.sqrt();
        // Within the filter's gain at f0 (≥ 0.97 of the centre gain for this band).
        assert!(
            (result.max_rms / expected - 1.0).abs() < 0.05,
            "{}",
            result.max_rms
        );
        assert!(result.passes() && result.ratio() < 0.4);
        // The same oscillation at 15 Hz, outside the band, keeps only the filter's gain there:
        // |H|² = 1/(1 + ((f² − f_c²)/(B·f))⁴) with f_c² = 0.9·4.9 Hz², B = 4 Hz: |H| = 0.0739.
        let fast: Vec<f64> = (0..40_000)
            .map(|i| 10e3 * (2.0 * PI * 15.0 * i as f64 * dt).sin())
            .collect();
        let outside = assess(&fast, dt, speed, f0, 1.0, 200.0).unwrap();
        let gain = 1.0 / (1.0 + ((225.0f64 - 0.9 * 4.9) / (4.0 * 15.0)).powi(4)).sqrt();
        assert!(
            (outside.max_rms / (gain * expected) - 1.0).abs() < 0.05,
            "{} against {}",
            outside.max_rms,
            gain * expected
        );
    }

    #[test]
    fn a_short_signal_and_a_bad_frequency_are_errors() {
        assert!(sliding_rms(&[1.0; 100], 1e-3, 80.0)
            .unwrap_err()
            .contains("100 m"));
        assert!(assess(&[1.0; 5000], 1e-3, 80.0, f64::NAN, 1.0, 0.0).is_err());
    }
}
