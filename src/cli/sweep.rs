//! `railhunt sweep SPEC.toml`: a stability map ([`crate::analysis::sweep`]) on the threads of
//! this machine, with a checkpoint in the output folder, or one point at a time for a
//! distributed runner (`python -m railhunt_dask`).
//!
//! Files in `--out`: `sweep-points.jsonl` (the checkpoint: one JSON row per point, appended as
//! soon as the point is known), and, once every point is known, `sweep.csv` (rows sorted by
//! point), `sweep.png` (v_n, v_h and the linear critical speed over the first axis, one panel
//! per value of the second) and `sweep.json` (the specification, the program version and the
//! time taken).

use crate::analysis::cases::{select_cases, CaseFile};
use crate::analysis::sweep::{read_checkpoint, rows_csv, PointRow, PointStatus, Sweep, SweepSpec};
use crate::configuration::Configuration;
use crate::plot::{Figure, Panel, Series, SeriesStyle};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Name of the checkpoint file in the output folder.
pub const CHECKPOINT: &str = "sweep-points.jsonl";

/// Most panels of the plot (values of the second axis); beyond it the plot shows the first
/// axis only, one marker per point.
const MAX_PANELS: usize = 12;

/// The 24-point map of the bench key `sweep_local_s` (the same file the Dask bench runs).
const BENCH_SPEC: &str = include_str!("../../examples/sweeps/bench-24.toml");

/// Arguments of `railhunt sweep`.
#[derive(Debug, Clone, clap::Args)]
#[command(
    after_help = "The specification format: docs/sweep.md. Re-running the same \
                        specification into the same --out computes only the points missing from \
                        its checkpoint sweep-points.jsonl."
)]
pub struct SweepArgs {
    /// The sweep specification (TOML).
    pub spec: PathBuf,
    /// Output folder (created if missing). Default `out`; with --point, only given explicitly.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Compute only these points (indices, comma-separated) and print each row as one JSON line
    /// on standard output; with --out also append them to the checkpoint. For distributed
    /// runners.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["plan", "collect"])]
    pub point: Vec<usize>,
    /// Check the specification and print one JSON line: the number of points, the spec hash,
    /// the fields and the points missing from --out's checkpoint. Computes nothing.
    #[arg(long, conflicts_with = "collect")]
    pub plan: bool,
    /// Write sweep.csv, sweep.png and sweep.json from the checkpoint in --out (every point must
    /// be there); computes nothing.
    #[arg(long)]
    pub collect: bool,
    /// With --collect: the wall time of the run that computed the points, s, for sweep.json.
    #[arg(long, requires = "collect")]
    pub wall_seconds: Option<f64>,
    /// With --collect: who computed the points, for sweep.json (e.g. `dask`).
    #[arg(long, requires = "collect", default_value = "railhunt")]
    pub runner: String,
}

/// The specification at `path` resolved into a sweep; also returns the folder against which
/// relative file names are taken.
pub fn load_sweep(path: &Path) -> Result<(Sweep, PathBuf), String> {
    let text = crate::text_file::read_text_file(path, "sweep specification")?;
    let spec: SweepSpec = toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let dir = std::fs::canonicalize(path)
        .ok()
        .and_then(|p| p.parent().map(Path::to_path_buf))
        .unwrap_or_else(crate::contact::pair::current_directory);
    let sweep = resolve(spec, &dir).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((sweep, dir))
}

fn resolve(spec: SweepSpec, dir: &Path) -> Result<Sweep, String> {
    let base = &spec.base;
    let user = match &base.cases {
        Some(file) => CaseFile::load(&dir.join(file))?,
        None => Vec::new(),
    };
    if base.case == "all" {
        return Err("[base] case: a sweep has one base case, not 'all'".to_string());
    }
    let mut case = select_cases(&base.case, &user)?.remove(0);
    if let Some(file) = &base.parameters {
        case.configuration = Configuration::load(&dir.join(file))?;
    }
    let pair = match &base.pair {
        Some(name) => {
            let pairs_file = base.pairs.as_ref().map(|f| dir.join(f));
            let user = super::pairing::load_user_pairs(pairs_file.as_deref())?;
            Some(crate::analysis::pairing::find_pair(name, &user)?)
        }
        None if base.pairs.is_some() => {
            return Err("[base] pairs is given without a pair to take from it".to_string())
        }
        None => None,
    };
    Sweep::new(spec, case, pair)
}

/// `railhunt sweep`.
pub fn run(args: &SweepArgs) -> Result<(), String> {
    let (sweep, dir) = load_sweep(&args.spec)?;
    if !args.point.is_empty() {
        return run_points(&sweep, &dir, &args.point, args.out.as_deref());
    }
    if args.plan && args.out.is_none() {
        let plan = serde_json::json!({
            "points": sweep.points().len(),
            "spec": sweep.hash(),
            "fields": sweep.fields(),
            "missing": (0..sweep.points().len()).collect::<Vec<_>>(),
        });
        println!("{plan}");
        return Ok(());
    }
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("out"));
    let known = known_rows(&sweep, &out)?;
    let missing: Vec<usize> = (0..known.len()).filter(|&k| known[k].is_none()).collect();
    if args.plan {
        let plan = serde_json::json!({
            "points": sweep.points().len(),
            "spec": sweep.hash(),
            "fields": sweep.fields(),
            "missing": missing,
        });
        println!("{plan}");
        return Ok(());
    }
    if args.collect {
        if !missing.is_empty() {
            return Err(format!(
                "{} of {} points are not in {}: {} (run the sweep to compute them)",
                missing.len(),
                known.len(),
                out.join(CHECKPOINT).display(),
                list_points(&missing)
            ));
        }
        let rows: Vec<PointRow> = known.into_iter().flatten().collect();
        return write_results(
            &sweep,
            args,
            &out,
            &rows,
            args.wall_seconds,
            0,
            &args.runner,
        );
    }
    super::output::check_output_dir(&out)?;
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let checkpoint = open_checkpoint(&out)?;
    let clock = Instant::now();
    let computed = compute_missing(&sweep, &dir, &missing, &checkpoint)?;
    let wall = clock.elapsed().as_secs_f64();
    let failed = computed
        .iter()
        .filter(|r| r.status == PointStatus::Failed)
        .count();
    eprintln!(
        "railhunt sweep: {} points computed in {wall:.1} s ({} threads, {failed} failed), {} \
         from the checkpoint",
        computed.len(),
        rayon::current_num_threads(),
        known.len() - missing.len()
    );
    let mut rows: Vec<PointRow> = known.into_iter().flatten().collect();
    rows.extend(computed);
    let runner = format!("railhunt (rayon, {} threads)", rayon::current_num_threads());
    write_results(
        &sweep,
        args,
        &out,
        &rows,
        Some(wall),
        missing.len(),
        &runner,
    )
}

fn list_points(points: &[usize]) -> String {
    let shown: Vec<String> = points.iter().take(20).map(usize::to_string).collect();
    let more = if points.len() > 20 { ", …" } else { "" };
    format!("{}{more}", shown.join(", "))
}

/// The rows of `out`'s checkpoint (none when there is no checkpoint).
fn known_rows(sweep: &Sweep, out: &Path) -> Result<Vec<Option<PointRow>>, String> {
    let path = out.join(CHECKPOINT);
    if !path.exists() {
        return Ok(vec![None; sweep.points().len()]);
    }
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    read_checkpoint(sweep, &text).map_err(|e| format!("{}: {e}", path.display()))
}

fn open_checkpoint(out: &Path) -> Result<Mutex<std::fs::File>, String> {
    let path = out.join(CHECKPOINT);
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&path)
        .map_err(|e| format!("cannot open {}: {e}", path.display()))?;
    // A last line cut off by an interruption is removed, so the next row starts a line.
    let text = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if text.last().is_some_and(|&b| b != b'\n') {
        let complete = text.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
        file.set_len(complete as u64)
            .map_err(|e| format!("cannot truncate {}: {e}", path.display()))?;
    }
    Ok(Mutex::new(file))
}

fn append_row(checkpoint: &Mutex<std::fs::File>, row: &PointRow) -> Result<(), String> {
    let mut line = row.to_json_line();
    line.push('\n');
    let mut file = checkpoint
        .lock()
        .map_err(|_| "the checkpoint file is unusable after a failed write".to_string())?;
    file.write_all(line.as_bytes())
        .map_err(|e| format!("cannot append to the checkpoint: {e}"))
}

/// Computes `missing` in parallel, appending each row to the checkpoint when it is known.
fn compute_missing(
    sweep: &Sweep,
    dir: &Path,
    missing: &[usize],
    checkpoint: &Mutex<std::fs::File>,
) -> Result<Vec<PointRow>, String> {
    let bar = ProgressBar::new(missing.len() as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "[{elapsed_precise}] {bar:30} {pos}/{len} points, about {eta} left  {msg}",
    ) {
        bar.set_style(style);
    }
    let failed = std::sync::atomic::AtomicUsize::new(0);
    bar.set_message("0 failed");
    let rows: Result<Vec<PointRow>, String> = missing
        .par_iter()
        .map(|&k| {
            let row = sweep.compute(k, dir);
            append_row(checkpoint, &row)?;
            if row.status == PointStatus::Failed {
                let count = failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                bar.set_message(format!("{count} failed"));
            }
            bar.inc(1);
            Ok(row)
        })
        .collect();
    bar.finish_and_clear();
    rows
}

/// `--point`: computes the points and prints their rows; appends them to `out`'s checkpoint
/// when given.
fn run_points(
    sweep: &Sweep,
    dir: &Path,
    points: &[usize],
    out: Option<&Path>,
) -> Result<(), String> {
    for &k in points {
        sweep.case(k)?;
    }
    let checkpoint = match out {
        Some(out) => {
            super::output::check_output_dir(out)?;
            std::fs::create_dir_all(out)
                .map_err(|e| format!("cannot create {}: {e}", out.display()))?;
            Some(open_checkpoint(out)?)
        }
        None => None,
    };
    for &k in points {
        let row = sweep.compute(k, dir);
        if let Some(checkpoint) = &checkpoint {
            append_row(checkpoint, &row)?;
        }
        println!("{}", row.to_json_line());
    }
    Ok(())
}

/// Writes sweep.csv, sweep.png and sweep.json.
fn write_results(
    sweep: &Sweep,
    args: &SweepArgs,
    out: &Path,
    rows: &[PointRow],
    wall_seconds: Option<f64>,
    computed: usize,
    runner: &str,
) -> Result<(), String> {
    let csv_path = out.join("sweep.csv");
    std::fs::write(
        &csv_path,
        rows_csv(sweep.fields(), sweep.spec().compute.running_stability, rows),
    )
    .map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
    sweep_figure(sweep, rows)
        .save_png(&out.join("sweep.png"))
        .map_err(|e| e.to_string())?;
    let failed = rows
        .iter()
        .filter(|r| r.status == PointStatus::Failed)
        .count();
    let record = serde_json::json!({
        "program": "railhunt",
        "version": env!("CARGO_PKG_VERSION"),
        "spec_file": args.spec.display().to_string(),
        "spec_hash": sweep.hash(),
        "spec": sweep.spec(),
        "fields": sweep.fields(),
        "points": rows.len(),
        "failed": failed,
        "computed_by_last_run": computed,
        "runner": runner,
        "wall_seconds_of_last_run": wall_seconds.map(|s| (s * 1000.0).round() / 1000.0),
        "point_seconds_total": (rows.iter().map(|r| r.seconds).sum::<f64>() * 1000.0).round() / 1000.0,
    });
    let json_path = out.join("sweep.json");
    let text = serde_json::to_string_pretty(&record).map_err(|e| e.to_string())?;
    std::fs::write(&json_path, text + "\n")
        .map_err(|e| format!("cannot write {}: {e}", json_path.display()))?;
    eprintln!(
        "railhunt sweep: {} points ({failed} failed): wrote sweep.csv, sweep.png and sweep.json in {}",
        rows.len(),
        out.display()
    );
    Ok(())
}

/// v_n, v_h and the linear critical speed against the first field, one panel per value of the
/// second grid axis (at the first value of any further axis); a random design or too many
/// panels: markers against the first field.
fn sweep_figure(sweep: &Sweep, rows: &[PointRow]) -> Figure {
    let fields = sweep.fields();
    let mut sorted: Vec<&PointRow> = rows.iter().collect();
    sorted.sort_by_key(|r| r.point);
    let grid = sweep.grid_axes();
    let second: Vec<f64> = if grid >= 2 && fields.len() == grid {
        let mut values: Vec<f64> = sorted.iter().map(|r| r.values[1]).collect();
        values.dedup();
        values.sort_by(f64::total_cmp);
        values.dedup();
        values
    } else {
        Vec::new()
    };
    let style = if grid >= 1 && fields.len() == grid {
        SeriesStyle::LineAndMarkers
    } else {
        SeriesStyle::Markers
    };
    let further_at_first =
        |r: &PointRow| (2..r.values.len()).all(|i| r.values[i] == sorted[0].values[i]);
    let mut panels = Vec::new();
    if !second.is_empty() && second.len() <= MAX_PANELS {
        for &value in &second {
            let chosen: Vec<&PointRow> = sorted
                .iter()
                .copied()
                .filter(|r| r.values[1] == value && further_at_first(r))
                .collect();
            panels.push(speed_panel(
                &format!("{} = {value}", fields[1]),
                &fields[0],
                &chosen,
                style,
            ));
        }
    } else {
        panels.push(speed_panel("", &fields[0], &sorted, SeriesStyle::Markers));
    }
    // One speed scale for every panel, so that the panels compare at a glance.
    let speeds = rows
        .iter()
        .flat_map(|r| {
            [
                r.linear_kmh,
                r.hopf_kmh,
                r.nonlinear_kmh,
                r.sum_y_exceeded_kmh,
                r.frame_exceeded_kmh,
            ]
        })
        .flatten();
    let (low, high) = speeds.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if low < high {
        let margin = 0.1 * (high - low);
        for panel in &mut panels {
            panel.y_range = Some((low - margin, high + margin));
        }
    }
    let columns = panels.len().clamp(1, 3);
    Figure {
        title: format!("railhunt sweep: critical speeds ({} points)", rows.len()),
        panels,
        columns,
        panel_size: (640, 420),
    }
}

fn speed_panel(title: &str, x_field: &str, rows: &[&PointRow], style: SeriesStyle) -> Panel {
    let mut panel = Panel::new(title, x_field, "speed (km/h)");
    let series = |pick: fn(&PointRow) -> Option<f64>| -> Vec<(f64, f64)> {
        rows.iter()
            .filter_map(|r| pick(r).map(|v| (r.values[0], v)))
            .collect()
    };
    let mut add = |label: &str, points: Vec<(f64, f64)>, style: SeriesStyle| {
        if !points.is_empty() {
            panel.series.push(Series::new(label, points, style));
        }
    };
    if style == SeriesStyle::LineAndMarkers {
        let hopf = series(|r| r.hopf_kmh);
        if hopf.is_empty() {
            add(
                "above linear critical: equilibrium unstable",
                series(|r| r.linear_kmh),
                SeriesStyle::ShadeAbove,
            );
        } else {
            add(
                "v_n to v_h: hunts after a large disturbance",
                series(|r| r.nonlinear_kmh),
                SeriesStyle::ShadeAbove,
            );
            add("above v_h: unstable", hopf, SeriesStyle::ShadeAbove);
        }
    }
    add(
        "v_n (nonlinear critical)",
        series(|r| r.nonlinear_kmh),
        style,
    );
    add("v_h (Hopf)", series(|r| r.hopf_kmh), style);
    add("linear critical", series(|r| r.linear_kmh), style);
    add(
        "ΣY limit first reached on irregular track (EN 14363)",
        series(|r| r.sum_y_exceeded_kmh),
        style,
    );
    add(
        "frame acceleration limit first reached",
        series(|r| r.frame_exceeded_kmh),
        style,
    );
    panel
}

/// `sweep_local_s` of `railhunt bench`: the map of `examples/sweeps/bench-24.toml` run as
/// `railhunt sweep` runs it (every thread, checkpoint, CSV, plot and JSON), into a temporary
/// folder removed afterwards; wall time in s.
pub fn bench_sweep_local() -> Result<f64, String> {
    let dir = std::env::temp_dir().join(format!("railhunt-bench-sweep-{}", std::process::id()));
    let spec = dir.join("bench-24.toml");
    std::fs::create_dir_all(&dir)
        .and_then(|()| std::fs::write(&spec, BENCH_SPEC))
        .map_err(|e| format!("cannot write {}: {e}", spec.display()))?;
    let args = SweepArgs {
        spec,
        out: Some(dir.join("out")),
        point: Vec::new(),
        plan: false,
        collect: false,
        wall_seconds: None,
        runner: "railhunt".to_string(),
    };
    let clock = Instant::now();
    let result = run(&args);
    let seconds = clock.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    result.map(|()| seconds)
}
