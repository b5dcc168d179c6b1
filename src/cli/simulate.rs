//! `railhunt simulate`: a time simulation of the vehicle from a parameter file, with a speed
//! profile and a crosswind, written as CSV and PNG time histories and phase planes.
//!
//! The inputs are sampled at the start of every output interval and held over it, exactly as a
//! co-simulation master holds an FMU's inputs over a communication step: with the same output
//! interval the FMU gives the same numbers.

use super::csv::CsvWriter;
use super::output::{check_output_dir, OutputArgs};
use crate::analysis::equilibrium::quasi_static_state;
use crate::configuration::Configuration;
use crate::contact::pair::current_directory;
use crate::plot::{Figure, Panel, Series, SeriesStyle};
use crate::simulation::Simulation;
use crate::vehicle::model::{Diagnostics, Inputs, VehicleModel};
use crate::vehicle::safety::EdgeWatch;
use crate::vehicle::state::{index, State, STATE_COUNT, STATE_TABLE};
use std::path::PathBuf;
use std::sync::Arc;

/// Arguments of `railhunt simulate`.
#[derive(Debug, Clone, clap::Args)]
pub struct SimulateArgs {
    /// Parameter file (.toml or .json). Default: the paper's vehicle on its curve (R = 6000 m,
    /// h = 0.06 m) without wind, RK4 at 1 ms. Every section and field may be left out and keeps
    /// its default, except inside a variant the file names: `[track]` with kind = "circular"
    /// needs radius and superelevation (kind = "transition" its whole layout), and
    /// `[aero.model]` with kind = "constant" or "crosswind_table" needs its coefficients;
    /// `[integrator]` with method = "rk4" or "dormand-prince" may leave out step or tolerances.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Speed in km/h: a constant `300`, or a linear ramp over the run `200:400`.
    #[arg(long, default_value = "300")]
    pub speed: String,
    /// Steady crosswind, m/s (+ centrifugal, towards the outer rail).
    #[arg(long, default_value_t = 0.0)]
    pub wind: f64,
    /// A (1 − cos) gust added to the wind: `PEAK:START:LENGTH` in m/s, s, s.
    #[arg(long)]
    pub gust: Option<String>,
    /// Simulated time, s.
    #[arg(long, default_value_t = 5.0)]
    pub duration: f64,
    /// Output interval (and input sampling interval), s.
    #[arg(long, default_value_t = 0.001)]
    pub output_interval: f64,
    /// Start from the zero state instead of the quasi-static curving equilibrium.
    #[arg(long)]
    pub no_quasi_static: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// A speed profile in m/s over the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    start: f64,
    end: f64,
    duration: f64,
}

impl SpeedProfile {
    /// Parses `KMH` or `KMH0:KMH1`.
    pub fn parse(text: &str, duration: f64) -> Result<SpeedProfile, String> {
        let values: Result<Vec<f64>, _> =
            text.split(':').map(|p| p.trim().parse::<f64>()).collect();
        let values = values.map_err(|_| {
            format!("--speed '{text}' must be a speed in km/h (300) or a ramp (200:400)")
        })?;
        let (start, end) = match values.as_slice() {
            [v] => (*v, *v),
            [a, b] => (*a, *b),
            _ => {
                return Err(format!(
                    "--speed '{text}' must be one speed or two joined by ':'"
                ))
            }
        };
        for v in [start, end] {
            if !(v.is_finite() && v > 0.0 && v <= 1000.0) {
                return Err(format!(
                    "--speed {v} km/h must be above 0 and at most 1000 km/h"
                ));
            }
        }
        Ok(SpeedProfile {
            start: start / 3.6,
            end: end / 3.6,
            duration,
        })
    }

    /// Speed at time `t`, m/s.
    pub fn at(&self, t: f64) -> f64 {
        let f = if self.duration > 0.0 {
            (t / self.duration).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.start + (self.end - self.start) * f
    }
}

/// A steady wind plus an optional (1 − cos) gust.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindProfile {
    steady: f64,
    gust: Option<(f64, f64, f64)>,
}

impl WindProfile {
    /// Parses the steady wind and `PEAK:START:LENGTH`.
    pub fn parse(steady: f64, gust: Option<&str>) -> Result<WindProfile, String> {
        if !(steady.is_finite() && steady.abs() <= 60.0) {
            return Err(format!(
                "--wind {steady} m/s must be finite and within ±60 m/s"
            ));
        }
        let gust = match gust {
            None => None,
            Some(text) => {
                let v: Result<Vec<f64>, _> =
                    text.split(':').map(|p| p.trim().parse::<f64>()).collect();
                match v.as_deref() {
                    Ok([peak, start, length])
                        if peak.is_finite()
                            && peak.abs() <= 60.0
                            && start.is_finite()
                            && *start >= 0.0
                            && length.is_finite()
                            && *length > 0.0 =>
                    {
                        Some((*peak, *start, *length))
                    }
                    _ => {
                        return Err(format!(
                        "--gust '{text}' must be PEAK:START:LENGTH (m/s within ±60, s ≥ 0, s > 0)"
                    ))
                    }
                }
            }
        };
        Ok(WindProfile { steady, gust })
    }

    /// Crosswind at time `t`, m/s.
    pub fn at(&self, t: f64) -> f64 {
        let gust = match self.gust {
            Some((peak, start, length)) if t >= start && t <= start + length => {
                0.5 * peak * (1.0 - (2.0 * std::f64::consts::PI * (t - start) / length).cos())
            }
            _ => 0.0,
        };
        self.steady + gust
    }
}

/// Most samples one run writes (duration / output interval, plus the start): an hour at the
/// paper's 1 ms. A CSV row is about 2 kB, so this bounds simulation.csv to about 7 GB.
pub const MAX_RUN_SAMPLES: f64 = 3_600_001.0;

/// Most samples kept in memory for the figures: a longer run is thinned to every 2nd, 4th, …
/// sample for them (the CSV has every sample), so memory does not grow with the duration.
const MAX_PLOT_SAMPLES: usize = 10_000;

/// The CSV header: time, inputs, every state, then per wheel N, Q, P, Q/P, unloading, then per
/// wheelset ΣY, the frame's lateral acceleration above it and the rails under it.
fn header() -> Vec<String> {
    let mut h = vec![
        "time_s".to_string(),
        "speed_m_per_s".to_string(),
        "crosswind_m_per_s".to_string(),
    ];
    h.extend(
        STATE_TABLE
            .iter()
            .map(|s| format!("{} [{}]", s.name, s.unit)),
    );
    for i in 1..=4 {
        for side in ["left", "right"] {
            for (q, unit) in [
                ("N", "N"),
                ("Q", "N"),
                ("P", "N"),
                ("Q_over_P", "1"),
                ("unloading", "1"),
            ] {
                h.push(format!("wheelset[{i}].{side}.{q} [{unit}]"));
            }
        }
    }
    for i in 1..=4 {
        h.push(format!("wheelset[{i}].sum_Y [N]"));
        h.push(format!("wheelset[{i}].frame_lateral_acceleration [m/s2]"));
        for rail in ["left.y", "left.z", "right.y", "right.z"] {
            h.push(format!("wheelset[{i}].rail.{rail} [m]"));
        }
    }
    h
}

fn row(time: f64, inputs: &Inputs, state: &State, diagnostics: &Diagnostics) -> Vec<f64> {
    let mut r = vec![time, inputs.speed, inputs.crosswind];
    r.extend_from_slice(state);
    for w in &diagnostics.wheelsets {
        for wheel in [&w.left, &w.right] {
            r.extend_from_slice(&[
                wheel.contact.normal_force,
                wheel.lateral_force_on_rail,
                wheel.vertical_force_on_rail,
                wheel.derailment_quotient,
                wheel.unloading_ratio,
            ]);
        }
    }
    for w in &diagnostics.wheelsets {
        let rails = &w.rails.position;
        r.extend_from_slice(&[
            w.guiding_force_sum,
            w.frame_lateral_acceleration,
            rails.left_lateral,
            rails.left_vertical,
            rails.right_lateral,
            rails.right_vertical,
        ]);
    }
    r
}

/// A sample kept for the figures: time, state, ΣY and the frame lateral acceleration above
/// each wheelset.
type PlotSample = (f64, State, [f64; 4], [f64; 4]);

/// The samples kept for the figures: every `stride`-th, at most [`MAX_PLOT_SAMPLES`].
struct PlotHistory {
    stride: u64,
    samples: Vec<PlotSample>,
}

impl PlotHistory {
    fn new() -> Self {
        PlotHistory {
            stride: 1,
            samples: Vec::new(),
        }
    }

    /// Offers sample number `index` (from 0).
    fn offer(&mut self, index: u64, time: f64, state: &State, diagnostics: &Diagnostics) {
        if !index.is_multiple_of(self.stride) {
            return;
        }
        if self.samples.len() == MAX_PLOT_SAMPLES {
            let kept: Vec<PlotSample> = self.samples.iter().step_by(2).copied().collect();
            self.samples = kept;
            self.stride *= 2;
            if !index.is_multiple_of(self.stride) {
                return;
            }
        }
        let wheelsets = &diagnostics.wheelsets;
        self.samples.push((
            time,
            *state,
            wheelsets.map(|w| w.guiding_force_sum),
            wheelsets.map(|w| w.frame_lateral_acceleration),
        ));
    }
}

/// What a run wrote.
struct RunOutcome {
    samples: u64,
    last_time: f64,
    failure: Option<String>,
    plot: PlotHistory,
    warnings: EdgeWatch,
}

/// Runs the simulation, writing every sample to `csv` as it is computed (the memory does not
/// depend on the duration) and each warning to standard error once per episode.
fn run_samples(
    model: Arc<VehicleModel>,
    configuration: &Configuration,
    args: &SimulateArgs,
    speed: SpeedProfile,
    wind: WindProfile,
    csv: &mut CsvWriter,
) -> Result<RunOutcome, String> {
    let inputs_at = |t: f64| Inputs {
        speed: speed.at(t),
        speed_rate: 0.0,
        crosswind: wind.at(t),
        rails: Default::default(),
    };
    let mut state = [0.0; STATE_COUNT];
    if !args.no_quasi_static {
        state =
            quasi_static_state(&model, &inputs_at(0.0), 0.0, &state).map_err(|e| e.to_string())?;
    }
    configuration.disturbance.apply(&mut state);
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        configuration.integrator,
        state,
        0.0,
        inputs_at(0.0),
    )
    .map_err(|e| e.to_string())?;
    let mut outcome = RunOutcome {
        samples: 0,
        last_time: 0.0,
        failure: None,
        plot: PlotHistory::new(),
        warnings: EdgeWatch::new(configuration.contact.friction_coefficient),
    };
    let mut record = |outcome: &mut RunOutcome,
                      time: f64,
                      inputs: &Inputs,
                      state: &State|
     -> Result<bool, String> {
        let diagnostics = match model.diagnostics(time, state, inputs) {
            Ok(diagnostics) => diagnostics,
            Err(failure) => {
                outcome.failure = Some(failure.to_string());
                return Ok(false);
            }
        };
        csv.push(&row(time, inputs, state, &diagnostics))?;
        for warning in outcome.warnings.observe(time, &diagnostics) {
            eprintln!("railhunt simulate: warning: {warning}");
        }
        outcome
            .plot
            .offer(outcome.samples, time, state, &diagnostics);
        outcome.samples += 1;
        outcome.last_time = time;
        Ok(true)
    };
    if !record(&mut outcome, 0.0, &inputs_at(0.0), &state)? {
        return Ok(outcome);
    }
    let intervals = (args.duration / args.output_interval - 1e-9).ceil() as u64;
    for k in 0..intervals {
        let start = k as f64 * args.output_interval;
        let end = if k + 1 == intervals {
            args.duration
        } else {
            (k + 1) as f64 * args.output_interval
        };
        let held = inputs_at(start);
        simulation.set_inputs(held);
        if let Err(failure) = simulation.advance_to(end, |_, _| {}) {
            outcome.failure = Some(failure.to_string());
            return Ok(outcome);
        }
        let state = *simulation.state();
        if !record(&mut outcome, end, &held, &state)? {
            return Ok(outcome);
        }
    }
    Ok(outcome)
}

/// `railhunt simulate`.
pub fn run(args: &SimulateArgs) -> Result<(), String> {
    if !(args.duration.is_finite() && args.duration > 0.0 && args.duration <= 3600.0) {
        return Err(format!(
            "--duration {} s must be above 0 and at most 3600 s",
            args.duration
        ));
    }
    if !(args.output_interval.is_finite()
        && args.output_interval >= 1e-5
        && args.output_interval <= args.duration)
    {
        return Err(format!(
            "--output-interval {} s must be at least 1e-5 s and at most the duration",
            args.output_interval
        ));
    }
    let samples = (args.duration / args.output_interval - 1e-9).ceil() + 1.0;
    if samples > MAX_RUN_SAMPLES {
        return Err(format!(
            "--duration {} s with --output-interval {} s needs {samples} samples; the limit is \
             {MAX_RUN_SAMPLES} (an hour at 1 ms): choose a longer interval or a shorter run",
            args.duration, args.output_interval
        ));
    }
    let speed = SpeedProfile::parse(&args.speed, args.duration)?;
    let wind = WindProfile::parse(args.wind, args.gust.as_deref())?;
    let dir = &args.output.out;
    check_output_dir(dir)?;
    let (configuration, base) = match &args.config {
        Some(path) => (
            Configuration::load(path)?,
            path.parent()
                .map(PathBuf::from)
                .unwrap_or_else(current_directory),
        ),
        None => (Configuration::default(), current_directory()),
    };
    let model = Arc::new(configuration.build_model(&base)?);
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let csv_path = dir.join("simulation.csv");
    let mut csv = CsvWriter::create(&csv_path, &header())?;
    let outcome = run_samples(model, &configuration, args, speed, wind, &mut csv)?;
    csv.finish()?;
    figures(&outcome.plot.samples, dir)?;
    let (count, last) = (outcome.samples, outcome.last_time);
    let warnings = outcome.warnings.summary();
    match outcome.failure {
        None => {
            eprintln!(
                "railhunt simulate: {count} samples to t = {last:.3} s; {warnings}; wrote simulation.csv, time_histories.png, phase_planes.png, guiding_forces.png in {}",
                dir.display()
            );
            Ok(())
        }
        Some(reason) => Err(format!(
            "the simulation stopped: {reason}; the {count} samples up to t = {last:.3} s are in {} ({warnings})",
            csv_path.display()
        )),
    }
}

fn figures(samples: &[PlotSample], dir: &std::path::Path) -> Result<(), String> {
    let series = |label: String, f: &dyn Fn(&PlotSample) -> (f64, f64)| {
        Series::new(label, samples.iter().map(f).collect(), SeriesStyle::Line)
    };
    let over_time = |title: &str, y_label: &str, indices: &[usize], scale: f64, name: &str| {
        let mut panel = Panel::new(title, "time t [s]", y_label);
        for (k, &i) in indices.iter().enumerate() {
            panel.series.push(series(format!("{name} {}", k + 1), &|s| {
                (s.0, s.1[i] * scale)
            }));
        }
        panel
    };
    let history = Figure {
        title: "Time histories".to_string(),
        panels: vec![
            over_time(
                "Wheelset lateral displacement",
                "y_w [mm]",
                &index::WHEELSET_Y,
                1e3,
                "wheelset",
            ),
            over_time(
                "Wheelset yaw",
                "ψ_w [mrad]",
                &index::WHEELSET_PSI,
                1e3,
                "wheelset",
            ),
            over_time(
                "Frame lateral displacement",
                "y_t [mm]",
                &index::FRAME_Y,
                1e3,
                "frame",
            ),
            over_time("Frame yaw", "ψ_t [mrad]", &index::FRAME_PSI, 1e3, "frame"),
        ],
        columns: 2,
        ..Figure::default()
    };
    history
        .save_png(&dir.join("time_histories.png"))
        .map_err(|e| e.to_string())?;
    let phase = |title: &str, x_label: &str, y_label: &str, indices: &[usize], name: &str| {
        let mut panel = Panel::new(title, x_label, y_label);
        for (k, &i) in indices.iter().enumerate() {
            panel.series.push(series(format!("{name} {}", k + 1), &|s| {
                (s.1[i] * 1e3, s.1[index::rate(i)] * 1e3)
            }));
        }
        panel
    };
    let planes = Figure {
        title: "Phase planes".to_string(),
        panels: vec![
            phase(
                "Wheelsets: lateral",
                "y_w [mm]",
                "dy_w/dt [mm/s]",
                &index::WHEELSET_Y,
                "wheelset",
            ),
            phase(
                "Wheelsets: yaw",
                "ψ_w [mrad]",
                "dψ_w/dt [mrad/s]",
                &index::WHEELSET_PSI,
                "wheelset",
            ),
            phase(
                "Frames: lateral",
                "y_t [mm]",
                "dy_t/dt [mm/s]",
                &index::FRAME_Y,
                "frame",
            ),
            phase(
                "Frames: yaw",
                "ψ_t [mrad]",
                "dψ_t/dt [mrad/s]",
                &index::FRAME_PSI,
                "frame",
            ),
        ],
        columns: 2,
        ..Figure::default()
    };
    planes
        .save_png(&dir.join("phase_planes.png"))
        .map_err(|e| e.to_string())?;
    let per_wheelset = |title: &str, y_label: &str, pick: &dyn Fn(&PlotSample, usize) -> f64| {
        let mut panel = Panel::new(title, "time t [s]", y_label);
        for i in 0..4 {
            panel
                .series
                .push(series(format!("wheelset {}", i + 1), &|s| {
                    (s.0, pick(s, i))
                }));
        }
        panel
    };
    let assessment = Figure {
        title: "What EN 14363 assesses".to_string(),
        panels: vec![
            per_wheelset("Sum of guiding forces", "ΣY [kN]", &|s, i| s.2[i] * 1e-3),
            per_wheelset(
                "Bogie-frame lateral acceleration above the wheelset",
                "ÿ⁺ [m/s²]",
                &|s, i| s.3[i],
            ),
        ],
        columns: 1,
        ..Figure::default()
    };
    assessment
        .save_png(&dir.join("guiding_forces.png"))
        .map_err(|e| e.to_string())
}
