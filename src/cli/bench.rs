//! `railhunt bench`: measures the cost of the model's building blocks (a benchmark, not a test:
//! the figures depend on the machine and are reported, never asserted). Run it in a release
//! build.

use crate::analysis::cases::{analyse_cases, paper_cases, AnalysisSettings, CURVE_CASES};
use crate::analysis::equilibrium::quasi_static_state_along;
use crate::analysis::oscillation::analyse;
use crate::configuration::Configuration;
use crate::contact::creep::{CreepShape, Creepages};
use crate::contact::hertz::RelativeCurvatures;
use crate::contact::kalker::KalkerTable;
use crate::contact::material::ContactMaterial;
use crate::contact::pair::{current_directory, ProfilePair};
use crate::contact::setup::ContactSetup;
use crate::contact::solver::ContactSolver;
use crate::contact::table::{ContactTable, TableRange};
use crate::fmu::bench::{measure_step_overhead, OverheadSettings, StepOverhead};
use crate::irregularity::along_track::TrackIrregularity;
use crate::irregularity::Irregularity;
use crate::simulation::{Integrator, Simulation};
use crate::solve::dopri::Tolerances;
use crate::vehicle::model::{Inputs, VehicleModel};
use crate::vehicle::state::{index, State, STATE_COUNT};
use std::hint::black_box;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Arguments of `railhunt bench`.
#[derive(Debug, Clone, clap::Args)]
pub struct BenchArgs {
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Measure only the time integration of the full model (`rhs_ns`, `realtime_rk4_1ms`,
    /// `realtime_adaptive` and the limit cycle they run on); skips the contact table, the
    /// creep law, the FMI layer and the critical-speed runs.
    #[arg(long)]
    pub dynamics_only: bool,
    /// Measure only `sweep_local_s`: the 24-point map of examples/sweeps/bench-24.toml (linear
    /// critical speed and v_h) as `railhunt sweep` runs it on this machine's threads.
    #[arg(long, conflicts_with = "dynamics_only")]
    pub sweep_only: bool,
    /// Measure only the FMI layer's cost per step (`fmu_step_overhead_pct`, the master's full
    /// step, and `fmu_track_step_overhead_pct` with the track inputs moving every step).
    #[arg(long, conflicts_with_all = ["dynamics_only", "sweep_only"])]
    pub fmu_only: bool,
}

/// Runs `work` repeatedly for at least `budget` and returns the mean time per call in ns.
fn time_per_call(budget: Duration, mut work: impl FnMut(u64)) -> f64 {
    // Warm-up, then batches of doubling size until the budget is used.
    work(0);
    let mut calls: u64 = 0;
    let mut batch: u64 = 1;
    let start = Instant::now();
    while start.elapsed() < budget {
        for i in 0..batch {
            work(calls + i);
        }
        calls += batch;
        batch = (batch * 2).min(1 << 20);
    }
    start.elapsed().as_nanos() as f64 / calls as f64
}

/// The default pair (the paper's LMA on UIC60 1:40) with the paper's wheel radius.
fn default_solver() -> Result<ContactSolver, String> {
    ProfilePair::default()
        .load(&current_directory())?
        .solver(&ContactSetup::default())
        .map_err(|e| e.to_string())
}

/// The bench keys of the FMI layer's cost.
fn fmu_json(fmu: &StepOverhead) -> serde_json::Value {
    let range = |(low, high): (f64, f64)| [round(low, 2), round(high, 2)];
    serde_json::json!({
        "fmu_step_overhead_pct": round(fmu.overhead_pct, 2),
        "fmu_step_overhead_pct_range": range(fmu.overhead_pct_range),
        "fmu_native_step_ns": round(fmu.native_ns, 0),
        "fmu_master_step_overhead_pct": round(fmu.master_overhead_pct, 2),
        "fmu_track_step_overhead_pct": round(fmu.track_overhead_pct, 2),
        "fmu_track_step_overhead_pct_range": range(fmu.track_overhead_pct_range),
        "fmu_track_native_step_ns": round(fmu.track_native_ns, 0),
        "fmu_track_master_step_overhead_pct": round(fmu.track_master_overhead_pct, 2),
        "fmu_track_master_step_overhead_pct_range": range(fmu.track_master_overhead_pct_range),
    })
}

fn print_fmu(fmu: &StepOverhead) {
    println!(
        "FMI layer per doStep at h = 1 ms: {:.2} % (batches {:.2} to {:.2} %) of the model's own {:.0} ns",
        fmu.overhead_pct, fmu.overhead_pct_range.0, fmu.overhead_pct_range.1, fmu.native_ns
    );
    println!(
        "the same with the track inputs moving every step: {:.2} % (batches {:.2} to {:.2} %) of the native step's {:.0} ns",
        fmu.track_overhead_pct,
        fmu.track_overhead_pct_range.0,
        fmu.track_overhead_pct_range.1,
        fmu.track_native_ns
    );
    println!(
        "a master's whole coupled step (34 inputs and 32 derivatives set, doStep, 44 outputs read): {:.2} % (batches {:.2} to {:.2} %) of the native step with the forces, {:.0} ns",
        fmu.track_master_overhead_pct,
        fmu.track_master_overhead_pct_range.0,
        fmu.track_master_overhead_pct_range.1,
        fmu.track_native_full_ns
    );
}

/// `railhunt bench`.
pub fn run(args: &BenchArgs) -> Result<(), String> {
    if args.dynamics_only {
        return report_dynamics(args.json);
    }
    if args.fmu_only {
        let fmu = measure_step_overhead(&OverheadSettings::default())?;
        if args.json {
            println!("{}", serde_json::Value::Object(keys(fmu_json(&fmu))));
        } else {
            print_fmu(&fmu);
        }
        return Ok(());
    }
    if args.sweep_only {
        let sweep_local_s = super::sweep::bench_sweep_local()?;
        if args.json {
            println!(
                "{}",
                serde_json::json!({ "sweep_local_s": round(sweep_local_s, 2) })
            );
        } else {
            print_sweep(sweep_local_s);
        }
        return Ok(());
    }
    let solver = default_solver()?;
    let mut table_ms = f64::INFINITY;
    let mut table = None;
    for _ in 0..5 {
        let start = Instant::now();
        let built =
            ContactTable::build(&solver, TableRange::default()).map_err(|e| e.to_string())?;
        table_ms = table_ms.min(start.elapsed().as_secs_f64() * 1e3);
        table = Some(built);
    }
    let table = table.ok_or("the contact table was not built")?;

    let (low, high) = table.range();
    let lookup_ns = time_per_call(Duration::from_millis(300), |i| {
        // A pseudo-random walk over the table, as a hunting wheelset visits it.
        let fraction = ((i.wrapping_mul(2_654_435_761) % 10_007) as f64) / 10_007.0;
        let y = low + (high - low) * fraction;
        let _ = black_box(table.lookup(black_box(y)));
    });

    let material = ContactMaterial::default();
    let kalker = KalkerTable::for_poisson(material.poisson_ratio).map_err(|e| e.to_string())?;
    let curvatures =
        RelativeCurvatures::wheel_rail(0.43, 0.025, 0.0, 1.0 / 0.3).map_err(|e| e.to_string())?;
    let shape = CreepShape::new(&curvatures, &material, &kalker).map_err(|e| e.to_string())?;
    let creep_ns = time_per_call(Duration::from_millis(300), |i| {
        let s = (i % 1000) as f64 * 1e-5;
        let creepages = Creepages {
            longitudinal: 1e-3 - s,
            lateral: s,
            spin: 0.05 * s,
        };
        black_box(shape.forces(black_box(&creepages), black_box(55e3), black_box(0.3)));
    });

    let dynamics = bench_dynamics()?;
    let critical_speeds_all_s = bench_critical_speeds()?;
    let critical_speeds_pairs_s = super::pairing::bench_critical_speeds_pairs()?;
    let sensitivity_linear_s = super::sensitivity::bench_sensitivity_linear()?;
    let sweep_local_s = super::sweep::bench_sweep_local()?;
    let running_stability_s = super::running_stability::bench_running_stability()?;
    let fmu = measure_step_overhead(&OverheadSettings::default())?;

    if args.json {
        let mut object = dynamics_json(&dynamics);
        object.extend(keys(fmu_json(&fmu)));
        object.extend(keys(serde_json::json!({
            "contact_lookup_ns": round(lookup_ns, 1),
            "creep_ns": round(creep_ns, 1),
            "contact_table_ms": round(table_ms, 2),
            "critical_speeds_all_s": round(critical_speeds_all_s, 2),
            "critical_speeds_pairs_s": round(critical_speeds_pairs_s, 2),
            "sensitivity_linear_s": round(sensitivity_linear_s, 2),
            "sweep_local_s": round(sweep_local_s, 2),
            "running_stability_s": round(running_stability_s, 2),
        })));
        println!("{}", serde_json::Value::Object(object));
    } else {
        println!("contact look-up (all quantities of a wheelset): {lookup_ns:8.1} ns");
        println!("creep-force evaluation (Kalker + Shen–Hedrick–Elkins): {creep_ns:8.1} ns");
        println!("contact table LMA/UIC60 1:40, ±12 mm at 0.1 mm: {table_ms:8.2} ms");
        print_dynamics(&dynamics);
        print_fmu(&fmu);
        println!(
            "critical-speed --case all, the seven curve cases ({} threads): {critical_speeds_all_s:8.2} s",
            rayon::current_num_threads()
        );
        println!(
            "pairing, all built-in pairs, straight and curve: {critical_speeds_pairs_s:8.2} s"
        );
        println!(
            "sensitivity --linear-only, nine cases × every unknown: {sensitivity_linear_s:8.2} s"
        );
        print_sweep(sweep_local_s);
        println!(
            "running-stability, straight track, 10 speeds × 2 km of German low-disturbance track: {running_stability_s:8.2} s"
        );
    }
    Ok(())
}

fn print_sweep(sweep_local_s: f64) {
    println!(
        "sweep examples/sweeps/bench-24.toml, 24 points, linear and v_h ({} threads): {sweep_local_s:8.2} s",
        rayon::current_num_threads()
    );
}

/// `railhunt bench --dynamics-only`: the figures of the time integration alone.
fn report_dynamics(json: bool) -> Result<(), String> {
    let dynamics = bench_dynamics()?;
    if json {
        println!("{}", serde_json::Value::Object(dynamics_json(&dynamics)));
    } else {
        print_dynamics(&dynamics);
    }
    Ok(())
}

/// The JSON keys of the time-integration figures.
fn dynamics_json(dynamics: &DynamicsFigures) -> serde_json::Map<String, serde_json::Value> {
    keys(serde_json::json!({
        "instruction_set": dynamics.instruction_set,
        "rhs_ns": round(dynamics.rhs_ns, 1),
        "rhs_irregular_ns": round(dynamics.rhs_irregular_ns, 1),
        "rhs_design_same_state_ns": round(dynamics.rhs_design_same_state_ns, 1),
        "irregularity_rhs_overhead_pct": round(
            100.0 * (dynamics.rhs_irregular_ns / dynamics.rhs_design_same_state_ns - 1.0),
            1
        ),
        "realtime_rk4_1ms": round(dynamics.realtime_rk4, 1),
        "realtime_adaptive": finite_or_null(round(dynamics.realtime_adaptive, 1)),
        "adaptive_relative_tolerance": finite_or_null(dynamics.adaptive_tolerance),
        "realtime_adaptive_rtol_1e-6": finite_or_null(round(dynamics.realtime_adaptive_default, 1)),
        "limit_cycle_speed_kmh": LIMIT_CYCLE_SPEED_KMH,
        "limit_cycle_amplitude_mm": round(dynamics.amplitude * 1e3, 4),
    }))
}

/// The keys and values of a JSON object literal (`json!({...})`; anything else has none).
fn keys(object: serde_json::Value) -> serde_json::Map<String, serde_json::Value> {
    match object {
        serde_json::Value::Object(map) => map,
        _ => serde_json::Map::new(),
    }
}

/// The table lines of the time-integration figures.
fn print_dynamics(dynamics: &DynamicsFigures) {
    println!(
        "right-hand side of the vehicle equations: {:8.1} ns ({} instructions)",
        dynamics.rhs_ns, dynamics.instruction_set
    );
    println!(
        "the same on rails moved by the irregularity: {:8.1} ns ({:+.1} % against the design track at the same state, {:.1} ns)",
        dynamics.rhs_irregular_ns,
        100.0 * (dynamics.rhs_irregular_ns / dynamics.rhs_design_same_state_ns - 1.0),
        dynamics.rhs_design_same_state_ns
    );
    println!(
        "RK4 at 1 ms, limit cycle at {LIMIT_CYCLE_SPEED_KMH} km/h on the paper's curve: {:8.1} × real time (wheelset 1 half peak-to-peak {:.3} mm)",
        dynamics.realtime_rk4,
        dynamics.amplitude * 1e3
    );
    println!(
        "Dormand–Prince 5(4) at relative tolerance {:e}: {:8.1} × real time",
        dynamics.adaptive_tolerance, dynamics.realtime_adaptive
    );
    println!(
        "Dormand–Prince 5(4) at its default relative tolerance 1e-6: {:8.1} × real time",
        dynamics.realtime_adaptive_default
    );
}

/// Speed of the limit cycle the dynamics figures are measured on, km/h: 300 km/h, the speed of
/// the paper's comparisons; with the default (LMA) pair the paper's curve without aerodynamic
/// load hunts from its Hopf speed (196 km/h) to about 520 km/h (`docs/stability.md`).
const LIMIT_CYCLE_SPEED_KMH: f64 = 300.0;

/// Wall time of the path following and linear critical speed of the seven curve cases, as
/// `railhunt critical-speed --case all` runs them (on the threads of the global pool).
fn bench_critical_speeds() -> Result<f64, String> {
    let cases: Vec<_> = paper_cases()
        .into_iter()
        .filter(|c| CURVE_CASES.contains(&c.name.as_str()))
        .collect();
    let clock = Instant::now();
    analyse_cases(
        &cases,
        &AnalysisSettings::default(),
        &current_directory(),
        &|| {},
    )?;
    Ok(clock.elapsed().as_secs_f64())
}

/// Figures of the time integration of the full model.
struct DynamicsFigures {
    /// The instructions the right-hand side ran with (`InstructionSet::name`).
    instruction_set: &'static str,
    rhs_ns: f64,
    rhs_irregular_ns: f64,
    rhs_design_same_state_ns: f64,
    realtime_rk4: f64,
    realtime_adaptive: f64,
    adaptive_tolerance: f64,
    /// At the default tolerances (relative 1e-6, absolute 1e-9).
    realtime_adaptive_default: f64,
    amplitude: f64,
}

/// Half peak-to-peak lateral displacement of wheelset 1 over `seconds` from `start`, and the
/// wall time it took.
fn run_for(
    model: &Arc<VehicleModel>,
    integrator: Integrator,
    start: &State,
    inputs: Inputs,
    seconds: f64,
) -> Result<(f64, f64), String> {
    let mut simulation = Simulation::new(Arc::clone(model), integrator, *start, 0.0, inputs)
        .map_err(|e| e.to_string())?;
    let mut times = Vec::new();
    let mut values = Vec::new();
    let clock = Instant::now();
    let mut next = 0.0;
    simulation
        .advance_to(seconds, |t, x| {
            if t >= next {
                times.push(t);
                values.push(x[index::WHEELSET_Y[0]]);
                next += 1e-3;
            }
        })
        .map_err(|e| e.to_string())?;
    let wall = clock.elapsed().as_secs_f64();
    Ok((analyse(&times, &values).half_peak_to_peak, wall))
}

/// The default model and the steady inputs of [`limit_cycle`].
pub fn limit_cycle_model() -> Result<(Arc<VehicleModel>, Inputs), String> {
    let model = Arc::new(Configuration::default().build_model(&current_directory())?);
    Ok((model, Inputs::steady(LIMIT_CYCLE_SPEED_KMH / 3.6, 0.0)))
}

/// `model` on rails that move by micrometres: all four components, every wheelset on its own
/// rails, the two wheels of a wheelset at different positions, so that every step of the
/// irregular track's right-hand side runs; sampled every 0.25 m over the 3.5 km in which
/// [`limit_cycle`]'s distance lies, so that the contact is that of the limit cycle to within
/// micrometres. What the bench and the profiling harness measure the irregularity's cost on.
pub fn micrometre_rails(model: &VehicleModel) -> Result<VehicleModel, String> {
    let distances: Vec<f64> = (0..=14_000).map(|k| k as f64 * 0.25).collect();
    let wave = |wavelength: f64| -> Vec<f64> {
        distances
            .iter()
            .map(|s| 1e-6 * (std::f64::consts::TAU * s / wavelength).sin())
            .collect()
    };
    let rails =
        Irregularity::from_samples(&distances, [wave(37.0), wave(23.0), wave(41.0), wave(17.0)])?;
    let irregularity = TrackIrregularity::new(rails, 0.0)?;
    Ok(model.clone().with_irregularity(irregularity))
}

/// The state on which the dynamics are measured: the default model at
/// `LIMIT_CYCLE_SPEED_KMH` on the paper's curve, after the disturbance has grown into the motion
/// the vehicle settles on (a limit cycle above the critical speed). Also the state of the
/// profiling harness (`examples/profile_rhs.rs`).
pub fn limit_cycle() -> Result<(Arc<VehicleModel>, Inputs, State), String> {
    let (model, inputs) = limit_cycle_model()?;
    // The quasi-static state, continued along the speed from 300 km/h (Newton's method needs a
    // nearby start this far above the balance speed), plus the path following's disturbance;
    // 30 s take the motion onto its limit cycle.
    let mut state = quasi_static_state_along(&model, 0.0, 300.0 / 3.6, inputs.speed, 40.0 / 3.6)
        .map_err(|e| e.to_string())?;
    for i in index::WHEELSET_Y {
        state[i] += 1e-4;
    }
    let mut warm = Simulation::new(
        Arc::clone(&model),
        Integrator::default(),
        state,
        0.0,
        inputs,
    )
    .map_err(|e| e.to_string())?;
    warm.advance_to(30.0, |_, _| {})
        .map_err(|e| e.to_string())?;
    Ok((model, inputs, *warm.state()))
}

/// The dynamics figures on [`limit_cycle`].
fn bench_dynamics() -> Result<DynamicsFigures, String> {
    let (model, inputs, cycle) = limit_cycle()?;
    let mut derivative = [0.0; STATE_COUNT];
    let rhs_ns = time_per_call(Duration::from_millis(300), |i| {
        let mut x = cycle;
        x[0] += (i % 7) as f64 * 1e-9;
        let _ = black_box(model.derivatives(0.0, black_box(&x), &inputs, &mut derivative));
    });

    // What the irregularity machinery costs at the same state.
    let irregular = micrometre_rails(&model)?;
    let irregular_state = cycle;
    irregular
        .derivatives(0.0, &irregular_state, &inputs, &mut derivative)
        .map_err(|e| format!("the right-hand side on irregular track: {e}"))?;
    // Timed alternately with the design track's model (the shared machine drifts between
    // separate timings), the best of five each.
    let (mut rhs_irregular_ns, mut rhs_design_same_state_ns) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..5 {
        for (which, best) in [
            (&irregular, &mut rhs_irregular_ns),
            (&*model, &mut rhs_design_same_state_ns),
        ] {
            let ns = time_per_call(Duration::from_millis(100), |i| {
                let mut x = irregular_state;
                x[0] += (i % 7) as f64 * 1e-9;
                let _ = black_box(which.derivatives(0.0, black_box(&x), &inputs, &mut derivative));
            });
            *best = best.min(ns);
        }
    }

    let seconds = 5.0;
    let (amplitude, wall) = run_for(&model, Integrator::default(), &cycle, inputs, seconds)?;
    let realtime_rk4 = seconds / wall;

    let adaptive = |relative: f64| Integrator::DormandPrince {
        tolerances: Tolerances {
            relative,
            absolute: relative * 1e-3,
            ..Tolerances::default()
        },
    };
    // The loosest tolerance whose limit-cycle amplitude is within 1 % of a tight reference,
    // from 1e-2 (looser ones gain nothing here: from about 1e-2 on the step is set by the
    // stability of the method, not by its error estimate) down to 1e-8.
    let mut chosen = (f64::NAN, f64::NAN);
    if let Ok((reference, _)) = run_for(&model, adaptive(1e-9), &cycle, inputs, seconds) {
        for relative in [1e-2, 3e-3, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8] {
            if let Ok((a, wall)) = run_for(&model, adaptive(relative), &cycle, inputs, seconds) {
                if (a - reference).abs() <= 0.01 * reference.abs().max(1e-9) {
                    chosen = (relative, seconds / wall);
                    break;
                }
            }
        }
    }
    let realtime_adaptive_default = run_for(&model, adaptive(1e-6), &cycle, inputs, seconds)
        .map_or(f64::NAN, |(_, wall)| seconds / wall);
    Ok(DynamicsFigures {
        instruction_set: model.instruction_set().name(),
        rhs_ns,
        rhs_irregular_ns,
        rhs_design_same_state_ns,
        realtime_rk4,
        realtime_adaptive: chosen.1,
        adaptive_tolerance: chosen.0,
        realtime_adaptive_default,
        amplitude,
    })
}

/// A number, or JSON null where the measurement could not be made (e.g. the adaptive
/// integrator failed at every tolerance).
fn finite_or_null(value: f64) -> serde_json::Value {
    if value.is_finite() {
        serde_json::json!(value)
    } else {
        serde_json::Value::Null
    }
}

fn round(value: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    (value * scale).round() / scale
}
