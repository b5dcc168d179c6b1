//! `railhunt running-stability`: a case over irregular track at a list of speeds, each speed
//! assessed by the running-stability criteria of EN 14363 (`analysis::running_stability`),
//! beside the case's v_h and v_n on the design track.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use super::csv::TextCsv;
use super::output::check_output_dir;
use super::pairing::PairOption;
use super::stability::{analyse_with_progress, CaseArgs};
use crate::analysis::cases::CaseResult;
use crate::analysis::path_following::KMH;
use crate::analysis::running_stability::{
    check_frequency, check_length, check_speed_kmh, SpeedAssessment, SpeedSeries, MAX_SPEEDS,
};
use crate::irregularity::settings::IrregularitySettings;
use crate::plot::{Figure, MarkerLine, Panel, Series, SeriesStyle};

/// Arguments of `railhunt running-stability`.
#[derive(Debug, Clone, clap::Args)]
#[command(
    after_help = "Writes running-stability.csv (one row per speed: the largest sliding rms of \
                  ΣY and of the bogie-frame lateral acceleration, their limits, ratios and \
                  pass/fail, the f0 used) and running-stability.png (the ratios against the \
                  speed with v_h and v_n of the design track) in --out, and prints the table. \
                  The irregularity is the case's [irregularity] if it has one, else the \
                  spectrum or the measured file given here."
)]
pub struct RunningStabilityArgs {
    /// The case (one of the nine paper cases or of --cases).
    #[arg(long, default_value = "straight-no-aero")]
    pub case: String,
    /// A TOML file of more cases.
    #[arg(long)]
    pub cases: Option<PathBuf>,
    /// The wheel–rail pair.
    #[command(flatten)]
    pub pair: PairOption,
    /// Speeds, km/h, comma-separated.
    #[arg(long, default_value = "200,220,240,260,280,300,320,340,360,380")]
    pub speeds: String,
    /// Named spectrum of the synthetic irregularity: german-low, german-high, fra-4, fra-5,
    /// fra-6.
    #[arg(long, default_value = "german-low")]
    pub spectrum: String,
    /// A measured irregularity file (CSV, docs/irregularities.md) instead of the spectrum.
    #[arg(long)]
    pub irregularity: Option<PathBuf>,
    /// Seed of the synthetic irregularity.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Length of track run at every speed, m (the first fade-in and filter settling, 100 m,
    /// are not assessed).
    #[arg(long, default_value_t = 2000.0)]
    pub length: f64,
    /// The instability frequency f0 of the band-pass filter, Hz; default: the hunting
    /// frequency at v_h of the design track (or of the linear critical mode).
    #[arg(long)]
    pub frequency: Option<f64>,
    /// Output folder.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
}

/// The speeds of `--speeds`, m/s.
fn parse_speeds(text: &str) -> Result<Vec<f64>, String> {
    let speeds: Vec<f64> = text
        .split(',')
        .map(|field| {
            let value: f64 = field.trim().parse().map_err(|_| {
                format!(
                    "--speeds: `{}` is not a number (km/h, comma-separated)",
                    field.trim()
                )
            })?;
            check_speed_kmh("--speeds", value)?;
            Ok(value * KMH)
        })
        .collect::<Result<_, String>>()?;
    if speeds.is_empty() || speeds.len() > MAX_SPEEDS {
        return Err(format!(
            "--speeds: give 1 to {MAX_SPEEDS} speeds, not {}",
            speeds.len()
        ));
    }
    Ok(speeds)
}

/// The hunting frequency at v_h: the first oscillating point of the upward branch, else the
/// linear critical mode's frequency.
fn hunting_frequency(result: &CaseResult) -> Option<f64> {
    result
        .path
        .upward
        .iter()
        .find(|p| p.motion.is_oscillating() && p.failure.is_none())
        .and_then(|p| p.frequency)
        .or_else(|| {
            result
                .linear
                .as_ref()
                .ok()
                .and_then(|found| found.as_ref().map(|(_, mode)| mode.frequency()))
        })
}

/// What `railhunt running-stability` computes.
struct Report {
    case: String,
    track: String,
    design: CaseResult,
    frequency: f64,
    speeds: Vec<f64>,
    results: Vec<Result<SpeedAssessment, String>>,
}

/// `railhunt running-stability`.
pub fn run(args: &RunningStabilityArgs) -> Result<(), String> {
    check_output_dir(&args.out)?;
    let clock = Instant::now();
    let report = compute(args)?;
    let (speeds, results, frequency, design) = (
        &report.speeds,
        &report.results,
        report.frequency,
        &report.design,
    );
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let csv = speeds_csv(speeds, results, frequency);
    let path = args.out.join("running-stability.csv");
    std::fs::write(&path, &csv).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    figure(&report.case, &report.track, speeds, results, design)
        .save_png(&args.out.join("running-stability.png"))
        .map_err(|e| e.to_string())?;
    print!("{csv}");
    eprintln!(
        "railhunt running-stability: {} speeds over {} m in {:.1} s (f0 {frequency:.2} Hz, v_h {}, v_n {} km/h); wrote running-stability.csv and running-stability.png in {}",
        speeds.len(),
        args.length,
        clock.elapsed().as_secs_f64(),
        kmh_text(design.path.hopf.speed()),
        kmh_text(design.path.nonlinear_critical.speed()),
        args.out.display()
    );
    Ok(())
}

/// `running_stability_s` of `railhunt bench`: the wall time of the default command (the
/// straight-track case, 10 speeds × 2 km of German low-disturbance track, path following
/// included), without writing its files.
pub fn bench_running_stability() -> Result<f64, String> {
    use clap::Parser;
    #[derive(Parser)]
    struct Wrapper {
        #[command(flatten)]
        args: RunningStabilityArgs,
    }
    let args = Wrapper::try_parse_from(["running-stability"])
        .map_err(|e| e.to_string())?
        .args;
    let clock = Instant::now();
    compute(&args)?;
    Ok(clock.elapsed().as_secs_f64())
}

/// The path following on the design track and the assessment at every speed.
fn compute(args: &RunningStabilityArgs) -> Result<Report, String> {
    let speeds = parse_speeds(&args.speeds)?;
    check_length("--length", args.length)?;
    if let Some(f) = args.frequency {
        check_frequency("--frequency", f)?;
    }
    let case_args = CaseArgs {
        case: args.case.clone(),
        cases: args.cases.clone(),
        pair: args.pair.clone(),
    };
    let (cases, base) = case_args.select()?;
    let [case] = cases.as_slice() else {
        return Err(format!(
            "--case {} names {} cases; running-stability runs one",
            args.case,
            cases.len()
        ));
    };
    let mut design_case = case.clone();
    let from_command_line = case.configuration.irregularity.is_design_track();
    let irregularity = if from_command_line {
        IrregularitySettings::for_run(
            args.length,
            &args.spectrum,
            args.seed,
            args.irregularity.clone(),
        )
    } else {
        case.configuration.irregularity.clone()
    };
    design_case.configuration.irregularity = IrregularitySettings::default();
    let mut irregular = case.configuration.clone();
    irregular.irregularity = irregularity;
    let working_dir = crate::contact::pair::current_directory();
    // A file named on the command line is relative to the working directory, one named in
    // a case file to the case file's folder.
    let irregularity_base = if from_command_line && args.irregularity.is_some() {
        &working_dir
    } else {
        &base
    };
    let table = design_case.configuration.contact_table(&base)?;
    let design_model = Arc::new(
        design_case
            .configuration
            .build_model_with_table(table.clone(), &base)?,
    );
    let model = Arc::new(irregular.build_model_with_table(table, irregularity_base)?);
    let design = analyse_with_progress(std::slice::from_ref(&design_case), &base)?
        .pop()
        .ok_or("the path following returned no result")?;
    let frequency = match args.frequency.or_else(|| hunting_frequency(&design)) {
        Some(f) => f,
        None => {
            return Err(format!(
                "case {}: no hunting in 100–900 km/h on the design track, so no f0 for the \
                 filter: give --frequency",
                case.name
            ))
        }
    };
    let bar = ProgressBar::new(speeds.len() as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "[{elapsed_precise}] {bar:30} {pos}/{len} speeds, about {eta} left  {msg}",
    ) {
        bar.set_style(style);
    }
    bar.set_message(format!("{} over {} m", case.name, args.length));
    let series = SpeedSeries {
        design: &design_model,
        irregular: &model,
        integrator: irregular.integrator,
        crosswind: case.crosswind,
        length: args.length,
        frequency,
    };
    let results = series.assess(&speeds, &|| bar.inc(1));
    bar.finish_and_clear();
    let settings = &irregular.irregularity;
    let track = match (&settings.file, &settings.spectrum) {
        (Some(file), _) => file.display().to_string(),
        (None, Some(spectrum)) => format!("{spectrum}, seed {}", settings.seed),
        (None, None) => "design track".to_string(),
    };
    Ok(Report {
        case: case.name.clone(),
        track,
        design,
        frequency,
        speeds,
        results,
    })
}

fn kmh_text(speed: Option<f64>) -> String {
    speed.map_or("none".to_string(), |v| format!("{:.1}", v / KMH))
}

/// One row per speed: the two criteria, or the error that stopped the run.
fn speeds_csv(
    speeds: &[f64],
    results: &[Result<SpeedAssessment, String>],
    frequency: f64,
) -> String {
    let mut csv = TextCsv::new(&[
        "speed_kmh",
        "f0_hz",
        "sum_y_max_rms_kn",
        "sum_y_limit_kn",
        "sum_y_ratio",
        "sum_y_pass",
        "frame_acc_max_rms_m_s2",
        "frame_acc_limit_m_s2",
        "frame_acc_ratio",
        "frame_acc_pass",
        "error",
    ]);
    for (speed, result) in speeds.iter().zip(results) {
        let kmh = format!("{:.1}", speed / KMH);
        match result {
            Ok(a) => {
                let (y, acc) = (&a.guiding_force, &a.frame_acceleration);
                csv.push(&[
                    kmh,
                    format!("{frequency:.3}"),
                    format!("{:.3}", y.max_rms * 1e-3),
                    format!("{:.3}", y.limit * 1e-3),
                    format!("{:.4}", y.ratio()),
                    y.passes().to_string(),
                    format!("{:.4}", acc.max_rms),
                    format!("{:.4}", acc.limit),
                    format!("{:.4}", acc.ratio()),
                    acc.passes().to_string(),
                    String::new(),
                ]);
            }
            Err(error) => {
                let mut fields = vec![kmh, format!("{frequency:.3}")];
                fields.extend(std::iter::repeat_n(String::new(), 8));
                fields.push(error.clone());
                csv.push(&fields);
            }
        }
    }
    csv.into_text()
}

/// The ratios against the speed, the limit at 1, v_h and v_n marked.
fn figure(
    case: &str,
    track: &str,
    speeds: &[f64],
    results: &[Result<SpeedAssessment, String>],
    design: &CaseResult,
) -> Figure {
    let points = |ratio: &dyn Fn(&SpeedAssessment) -> f64| {
        speeds
            .iter()
            .zip(results)
            .filter_map(|(v, r)| r.as_ref().ok().map(|a| (v / KMH, ratio(a))))
            .collect::<Vec<_>>()
    };
    let mut panel = Panel::new(
        format!("{case} on {track}"),
        "speed v [km/h]",
        "largest sliding rms / limit [1]",
    );
    panel.series.push(Series::new(
        "ΣY (normal method)",
        points(&|a| a.guiding_force.ratio()),
        SeriesStyle::LineAndMarkers,
    ));
    panel.series.push(Series::new(
        "bogie-frame acceleration (simplified)",
        points(&|a| a.frame_acceleration.ratio()),
        SeriesStyle::LineAndMarkers,
    ));
    let (low, high) = speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v / KMH), h.max(v / KMH))
        });
    panel.series.push(Series::new(
        "limit",
        vec![(low, 1.0), (high, 1.0)],
        SeriesStyle::Line,
    ));
    let top = panel
        .series
        .iter()
        .flat_map(|series| series.points.iter().map(|p| p.1))
        .filter(|ratio| ratio.is_finite())
        .fold(1.0, f64::max);
    panel.y_range = Some((0.0, 1.15 * top));
    for (speed, name) in [
        (design.path.hopf.speed(), "v_h"),
        (design.path.nonlinear_critical.speed(), "v_n"),
    ] {
        if let Some(v) = speed {
            panel.markers.push(MarkerLine {
                x: v / KMH,
                label: format!("{name} {:.0}", v / KMH),
            });
        }
    }
    Figure {
        title: "EN 14363 running stability on irregular track".to_string(),
        panels: vec![panel],
        ..Figure::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_are_read_in_kmh_and_bad_ones_named() {
        let speeds = parse_speeds("200, 250").unwrap();
        assert_eq!(speeds, vec![200.0 * KMH, 250.0 * KMH]);
        assert!(parse_speeds("200,fast").unwrap_err().contains("`fast`"));
        assert!(parse_speeds("5000").unwrap_err().contains("10–900"));
        assert!(parse_speeds("").is_err());
    }
}
