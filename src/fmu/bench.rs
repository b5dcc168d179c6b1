//! The cost of the FMI layer per communication step: the vehicle FMU driven through its
//! exported C functions in this process, against the same [`Simulation`] advanced directly.
//! A benchmark, not a test: the figures depend on the machine and are reported, never asserted.
//!
//! All loops start from the same initial state (the FMU's own initialization) and hold the
//! same inputs, so they do the same arithmetic. The layer costs well under 1 % of a step, less
//! than the drift of a shared machine between two separate timings, so the loops are
//! interleaved step by step: every communication step is taken once by each loop, in an order
//! that rotates from step to step, and each step is timed on its own. The overhead is the
//! median of the paired differences (FMI step − native step of the same communication step)
//! over the median native step; a step disturbed by other load (preemption, an interrupt) is
//! an outlier that moves the median by at most one rank. The spread reported is the range of
//! the same estimate over consecutive batches of steps.
//!
//! A second pair of loops measures the coupling with a track model: the rails under every
//! wheel move each step (a 0.1 mm, 3 Hz motion of every rail input, with its derivatives set
//! through fmi2SetRealInputDerivatives), the master sets the 34 inputs and 32 derivatives, steps
//! and reads the 16 outputs, the 24 rail forces and the four ΣY; the native loop sets the same
//! rails and rates on the simulation, advances it and computes the same forces
//! ([`VehicleModel::diagnostics`](crate::vehicle::model::VehicleModel::diagnostics)). Two
//! figures come from them: fmi2DoStep alone against the native advance (the layer's cost per
//! step, `fmu_track_step_overhead_pct`), and the master's whole step against the native step
//! with the forces (the cost of some 110 values through the C interface as well).
//!
//! [`Simulation`]: crate::simulation::Simulation

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use super::variables::{
    value_reference_of, Location, RailForce, RailQuantity, WheelsetQuantity, FIRST_OUTPUT,
    OUTPUT_COUNT, SPEED, WIND,
};
use super::{rail_inputs, VehicleFmu};
use crate::fmi::abi::{Fmi2Component, Fmi2Status, FMI2_CO_SIMULATION, FMI2_FALSE};
use crate::fmi::master::{file_uri, MasterLog};
use crate::fmi::model::CoSimModel;
use crate::fmi::model_description::guid;
use crate::vehicle::model::{InputRates, Inputs};

/// What [`measure_step_overhead`] measures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OverheadSettings {
    /// Communication step h, s.
    pub step_size: f64,
    /// Communication steps per batch (one spread sample per batch).
    pub steps_per_round: usize,
    /// Batches.
    pub rounds: usize,
}

impl Default for OverheadSettings {
    /// h = 1 ms, 15 batches of 400 steps (6 s simulated per loop).
    fn default() -> Self {
        Self {
            step_size: 1e-3,
            steps_per_round: 400,
            rounds: 15,
        }
    }
}

/// The measured costs per communication step (medians over all steps).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOverhead {
    /// Communication step h, s.
    pub step_size: f64,
    /// Timed steps of each loop.
    pub steps: usize,
    /// The model's own cost: `Simulation::set_inputs` + `advance_to(t + h)`, ns.
    pub native_ns: f64,
    /// fmi2DoStep through the C interface, ns.
    pub do_step_ns: f64,
    /// A master's full step: fmi2SetReal of both inputs, fmi2DoStep, fmi2GetReal of the 16
    /// outputs, ns.
    pub master_step_ns: f64,
    /// `fmu_step_overhead_pct`: median of (fmi2DoStep − native step) over the median native
    /// step · 100.
    pub overhead_pct: f64,
    /// Smallest and largest value of the same estimate over the batches, %.
    pub overhead_pct_range: (f64, f64),
    /// The same as `overhead_pct` for the master's full step.
    pub master_overhead_pct: f64,
    /// Smallest and largest batch value of `master_overhead_pct`, %.
    pub master_overhead_pct_range: (f64, f64),
    /// The native step with the rails moving (inputs, rates, advance), ns.
    pub track_native_ns: f64,
    /// `fmu_track_step_overhead_pct`: as `overhead_pct`, fmi2DoStep with the rail inputs and
    /// their derivatives changed before every step against the native step with the same.
    pub track_overhead_pct: f64,
    /// Smallest and largest batch value of `track_overhead_pct`, %.
    pub track_overhead_pct_range: (f64, f64),
    /// The native coupled step with the rail forces computed, ns.
    pub track_native_full_ns: f64,
    /// The master's full coupled step (see the module documentation) against the native one
    /// with the forces, %.
    pub track_master_overhead_pct: f64,
    /// Smallest and largest batch value of `track_master_overhead_pct`, %.
    pub track_master_overhead_pct_range: (f64, f64),
}

/// Amplitude (m) and angular frequency (rad/s) of the rails' motion of the coupled loops.
const RAIL_MOTION: (f64, f64) = (1e-4, std::f64::consts::TAU * 3.0);

/// The rail inputs of every wheel at `time` (`[y, z, y_dot, z_dot]`, wheels in the FMU's
/// order) and their time derivatives: each wheel's rails on their own phase.
fn moving_rails(time: f64) -> ([[f64; 4]; 8], [[f64; 4]; 8]) {
    let (amplitude, omega) = RAIL_MOTION;
    let mut values = [[0.0; 4]; 8];
    let mut rates = [[0.0; 4]; 8];
    for (wheel, (value, rate)) in values.iter_mut().zip(&mut rates).enumerate() {
        let phase = omega * time + 0.7 * wheel as f64;
        let (sin_y, cos_y) = phase.sin_cos();
        let (sin_z, cos_z) = (phase + 1.0).sin_cos();
        *value = [
            amplitude * sin_y,
            amplitude * sin_z,
            amplitude * omega * cos_y,
            amplitude * omega * cos_z,
        ];
        *rate = [
            amplitude * omega * cos_y,
            amplitude * omega * cos_z,
            -amplitude * omega * omega * sin_y,
            -amplitude * omega * omega * sin_z,
        ];
    }
    (values, rates)
}

/// Median of samples (the mean of the two middle ones for an even count); NaN if empty.
fn median(samples: &[f64]) -> f64 {
    let mut sorted = samples.to_vec();
    sorted.sort_by(f64::total_cmp);
    let middle = sorted.len() / 2;
    match sorted.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => sorted[middle],
        _ => 0.5 * (sorted[middle - 1] + sorted[middle]),
    }
}

/// Overhead in % of paired step costs: median of (cost − native) over the median native cost.
fn overhead_percent(costs: &[f64], native: &[f64]) -> f64 {
    let differences: Vec<f64> = costs.iter().zip(native).map(|(a, b)| a - b).collect();
    median(&differences) / median(native) * 100.0
}

/// A temporary resources directory with the FMU's [`RESOURCE_FILES`](super::RESOURCE_FILES),
/// removed on drop.
struct TemporaryResources {
    root: PathBuf,
}

impl TemporaryResources {
    fn new() -> Result<Self, String> {
        let stamp = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |elapsed| elapsed.as_nanos());
        let root =
            std::env::temp_dir().join(format!("railhunt-fmu-bench-{}-{stamp}", std::process::id()));
        let created = Self { root };
        for (name, bytes) in super::RESOURCE_FILES {
            let path = created.resources().join(name);
            if let Some(parent) = path.parent() {
                std::fs::create_dir_all(parent)
                    .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
            }
            std::fs::write(&path, bytes)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        Ok(created)
    }

    fn resources(&self) -> PathBuf {
        self.root.join("resources")
    }
}

impl Drop for TemporaryResources {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.root);
    }
}

/// An instance created through the C interface, freed on drop.
struct FmiRun {
    component: Fmi2Component,
    log: Box<MasterLog>,
}

impl FmiRun {
    fn new(resources: &Path) -> Result<Self, String> {
        let log = MasterLog::new();
        let functions = log.callbacks();
        let text = |value: &str| CString::new(value).map_err(|e| e.to_string());
        let name = text("bench")?;
        let guid = text(&guid::<VehicleFmu>()?)?;
        let location = text(&file_uri(resources)?)?;
        // SAFETY: valid NUL-terminated strings and callbacks; the FMU copies what it keeps.
        let component = unsafe {
            super::fmi2Instantiate(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                location.as_ptr(),
                &functions,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        let run = Self { component, log };
        if component.is_null() {
            return Err(format!("fmi2Instantiate failed: {}", run.last_message()));
        }
        // SAFETY: a live component.
        unsafe {
            run.check(super::fmi2SetupExperiment(
                component, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0,
            ))?;
            run.check(super::fmi2EnterInitializationMode(component))?;
            run.check(super::fmi2ExitInitializationMode(component))?;
        }
        Ok(run)
    }

    fn last_message(&self) -> String {
        self.log.last_message()
    }

    fn check(&self, status: Fmi2Status) -> Result<(), String> {
        if matches!(status, Fmi2Status::Ok | Fmi2Status::Warning) {
            Ok(())
        } else {
            Err(format!(
                "the FMU returned {status:?}: {}",
                self.last_message()
            ))
        }
    }
}

impl Drop for FmiRun {
    fn drop(&mut self) {
        // SAFETY: the component is live until here.
        unsafe { super::fmi2FreeInstance(self.component) };
    }
}

/// Nanoseconds taken by one call of `step`.
fn timed(step: impl FnOnce() -> Result<(), String>) -> Result<f64, String> {
    let start = Instant::now();
    step()?;
    Ok(start.elapsed().as_nanos() as f64)
}

/// Measures the cost of the FMI layer per fmi2DoStep of the default vehicle FMU (the paper's
/// vehicle on its curve at 250 km/h, RK4 at 1 ms) against the simulation advanced directly.
/// Writes the FMU's resources to a temporary directory and removes it afterwards.
pub fn measure_step_overhead(settings: &OverheadSettings) -> Result<StepOverhead, String> {
    let h = settings.step_size;
    if !(h.is_finite() && h > 0.0) || settings.steps_per_round == 0 || settings.rounds == 0 {
        return Err(format!(
            "the step size must be positive and finite and the counts at least 1, got {settings:?}"
        ));
    }
    let resources = TemporaryResources::new()?;
    let mut native_model = VehicleFmu::new(Some(&resources.resources()))?;
    native_model.start(0.0).map_err(|e| e.to_string())?;
    let inputs = native_model.inputs();
    let mut native = native_model
        .simulation()
        .cloned()
        .ok_or("the FMU model did not initialize")?;
    let mut native_track = native.clone();
    let fmi = FmiRun::new(&resources.resources())?;
    let master = FmiRun::new(&resources.resources())?;
    let track_master = FmiRun::new(&resources.resources())?;
    // The track inputs (wheel by wheel, in RailQuantity::ALL order), and what a track model
    // reads: the outputs, the rail forces and ΣY.
    let mut rail_references = Vec::new();
    let mut track_outputs: Vec<u32> = (FIRST_OUTPUT..FIRST_OUTPUT + OUTPUT_COUNT as u32).collect();
    for wheelset in 0..4 {
        for side in 0..2 {
            for quantity in RailQuantity::ALL {
                rail_references.push(value_reference_of(Location::Rail {
                    wheelset,
                    side,
                    quantity,
                }));
            }
            for component in RailForce::ALL {
                track_outputs.push(value_reference_of(Location::RailForce {
                    wheelset,
                    side,
                    component,
                }));
            }
        }
        track_outputs.push(value_reference_of(Location::Wheelset {
            wheelset,
            quantity: WheelsetQuantity::GuidingForceSum,
        }));
    }
    let mut track_inputs = vec![SPEED, WIND];
    track_inputs.extend(&rail_references);
    let first_order = vec![1; rail_references.len()];
    let mut track_values = vec![0.0; track_outputs.len()];

    let input_references = [SPEED, WIND];
    let input_values = [inputs.speed, inputs.crosswind];
    let output_references: Vec<u32> = (FIRST_OUTPUT..FIRST_OUTPUT + OUTPUT_COUNT as u32).collect();
    let mut outputs = vec![0.0; OUTPUT_COUNT];

    let steps = settings.rounds * settings.steps_per_round;
    let mut costs: [Vec<f64>; 5] = std::array::from_fn(|_| Vec::with_capacity(steps));
    // The coupled loops' full steps (native with the forces; the master's 34 sets, 32
    // derivatives, doStep and 44 gets); `costs` holds their steps alone.
    let mut track_full: [Vec<f64>; 2] = std::array::from_fn(|_| Vec::with_capacity(steps));
    let mut time = 0.0_f64;
    for step in 0..steps {
        let end = time + h;
        let (rails, rates) = moving_rails(time);
        let flat_rails: Vec<f64> = [inputs.speed, inputs.crosswind]
            .into_iter()
            .chain(rails.iter().flatten().copied())
            .collect();
        let flat_rates: Vec<f64> = rates.iter().flatten().copied().collect();
        for offset in 0..5 {
            let which = (step + offset) % 5;
            let cost = match which {
                0 => timed(|| {
                    native.set_inputs(inputs);
                    native.advance_to(end, |_, _| {}).map_err(|e| e.to_string())
                })?,
                // SAFETY: a live component.
                1 => timed(|| {
                    fmi.check(unsafe { super::fmi2DoStep(fmi.component, time, h, FMI2_FALSE) })
                })?,
                3 => {
                    let clock = Instant::now();
                    native_track.set_inputs(Inputs {
                        rails: rail_inputs(&rails),
                        ..inputs
                    });
                    native_track.set_input_rates(InputRates {
                        rails: rail_inputs(&rates),
                        ..InputRates::default()
                    });
                    native_track
                        .advance_to(end, |_, _| {})
                        .map_err(|e| e.to_string())?;
                    let stepped = clock.elapsed().as_nanos() as f64;
                    let forces = native_track
                        .model()
                        .diagnostics(end, native_track.state(), &native_track.inputs())
                        .map_err(|e| e.to_string())?;
                    std::hint::black_box(&forces);
                    track_full[0].push(clock.elapsed().as_nanos() as f64);
                    stepped
                }
                // SAFETY: a live component; arrays of the stated lengths.
                4 => unsafe {
                    let clock = Instant::now();
                    track_master.check(super::fmi2SetReal(
                        track_master.component,
                        track_inputs.as_ptr(),
                        track_inputs.len(),
                        flat_rails.as_ptr(),
                    ))?;
                    track_master.check(super::fmi2SetRealInputDerivatives(
                        track_master.component,
                        rail_references.as_ptr(),
                        rail_references.len(),
                        first_order.as_ptr(),
                        flat_rates.as_ptr(),
                    ))?;
                    let stepped = timed(|| {
                        track_master.check(super::fmi2DoStep(
                            track_master.component,
                            time,
                            h,
                            FMI2_FALSE,
                        ))
                    })?;
                    track_master.check(super::fmi2GetReal(
                        track_master.component,
                        track_outputs.as_ptr(),
                        track_outputs.len(),
                        track_values.as_mut_ptr(),
                    ))?;
                    track_full[1].push(clock.elapsed().as_nanos() as f64);
                    stepped
                },
                // SAFETY: a live component; arrays of the stated lengths.
                _ => timed(|| unsafe {
                    master.check(super::fmi2SetReal(
                        master.component,
                        input_references.as_ptr(),
                        input_references.len(),
                        input_values.as_ptr(),
                    ))?;
                    master.check(super::fmi2DoStep(master.component, time, h, FMI2_FALSE))?;
                    master.check(super::fmi2GetReal(
                        master.component,
                        output_references.as_ptr(),
                        output_references.len(),
                        outputs.as_mut_ptr(),
                    ))
                })?,
            };
            costs[which].push(cost);
        }
        time = end;
    }
    let [native_costs, do_step_costs, master_costs, track_native_costs, track_master_costs] =
        &costs;
    let range = |series: &[f64], native_costs: &[f64]| {
        series
            .chunks(settings.steps_per_round)
            .zip(native_costs.chunks(settings.steps_per_round))
            .map(|(batch, native_batch)| overhead_percent(batch, native_batch))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), value| {
                (low.min(value), high.max(value))
            })
    };
    Ok(StepOverhead {
        step_size: h,
        steps,
        native_ns: median(native_costs),
        do_step_ns: median(do_step_costs),
        master_step_ns: median(master_costs),
        overhead_pct: overhead_percent(do_step_costs, native_costs),
        overhead_pct_range: range(do_step_costs, native_costs),
        master_overhead_pct: overhead_percent(master_costs, native_costs),
        master_overhead_pct_range: range(master_costs, native_costs),
        track_native_ns: median(track_native_costs),
        track_overhead_pct: overhead_percent(track_master_costs, track_native_costs),
        track_overhead_pct_range: range(track_master_costs, track_native_costs),
        track_native_full_ns: median(&track_full[0]),
        track_master_overhead_pct: overhead_percent(&track_full[1], &track_full[0]),
        track_master_overhead_pct_range: range(&track_full[1], &track_full[0]),
    })
}

#[cfg(test)]
mod tests {
    use super::{median, overhead_percent};

    #[test]
    fn the_median_ignores_the_order_and_one_outlier() {
        assert_eq!(median(&[5.0, 1.0, 4.0, 2.0, 3.0]), 3.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&[-1.0, 1e9, 0.5]), 0.5);
        assert!(median(&[]).is_nan());
    }

    #[test]
    fn the_overhead_is_the_median_paired_difference_over_the_median_native_cost() {
        let native = [100.0, 200.0, 100.0, 100.0, 5000.0];
        let with_layer = [101.0, 201.0, 101.0, 9000.0, 5001.0];
        assert_eq!(overhead_percent(&with_layer, &native), 1.0);
    }
}
