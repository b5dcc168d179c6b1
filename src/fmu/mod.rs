//! The vehicle as an FMI 2.0 Co-Simulation FMU (`RailVehicle`): the physics core of
//! [`crate::vehicle`] advanced by a [`Simulation`], behind the generic layer of [`crate::fmi`].
//! The FMU adds nothing physical: the same [`Configuration`], integrator and input samples give
//! the same numbers as a native run (`railhunt simulate` with the same output interval). The
//! FMI behaviour (state machine, checks, logging, FMU states) is that of the generic layer,
//! after FMI 2.0.4 (Modelica Association, 2022), chapter 4.
//!
//! - [`parameters`]: the parameter registry (every numeric value of a [`Configuration`], the
//!   track, aerodynamic and integrator choices, the profiles, the quasi-static start);
//! - [`variables`]: the variable table (inputs `vehicle.v`, `wind.v`; outputs y, ψ and their
//!   rates of the four wheelsets; locals: the other states, per-wheel forces, Q/P, unloading,
//!   aerodynamic loads) and the value-reference map;
//! - [`mod@bench`]: the cost of the FMI layer per communication step.
//!
//! # Behaviour
//!
//! - **Instantiation** needs the FMU's `resources` directory (fmuResourceLocation): the default
//!   wheel and rail profiles are read from it ([`RESOURCE_FILES`] lists what the archive ships).
//!   A missing directory or missing default profiles make fmi2Instantiate fail with a message.
//! - **Initialization** builds the contact table and the vehicle model from the parameters
//!   (profiles relative to the resources directory; the built model is reused as long as the
//!   parameters that shape it are unchanged), then the initial state: the quasi-static curving
//!   state at the initial `vehicle.v` and `wind.v` (Newton's method,
//!   [`quasi_static_state`]) at distance 0, or the centred state, plus the disturbance.
//!   A relative tolerance the master defines in fmi2SetupExperiment (toleranceDefined) becomes
//!   `integrator.relative_tolerance`, the relative tolerance of Dormand–Prince (fmi2GetReal
//!   then shows it); outside that parameter's declared range it is an initialization error.
//!   RK4 (`integrator.method = rk4`, the default) has no tolerance and ignores it. Without a
//!   master tolerance the parameter decides; after initialization the tunable parameter may
//!   change it again. `<DefaultExperiment tolerance>` is the parameter's start value.
//! - **Tunable parameters** are the integrator's (`integrator.*`, [`parameters::is_tunable`]): set
//!   between communication steps, they apply from the next fmi2DoStep on, continuing from the
//!   current state; invalid settings are refused and the previous ones kept. All other
//!   parameters are fixed: they shape the model or the initial state.
//! - **fmi2DoStep** holds the inputs over the step (zero-order hold: V constant, dV/dt = 0,
//!   U constant) and integrates from tc to exactly tc + h with the configured integrator; RK4
//!   restarts its grid at every communication point, so a native run must advance to the same
//!   points with the same held inputs to agree bit for bit. A failure of the physics (a wheelset
//!   leaving the contact table, non-convergent normal forces, a state that is no longer finite,
//!   the adaptive step collapsing) is fmi2Discard with the model kept at its last completed
//!   integrator step (fmi2LastSuccessfulTime) and fmi2Terminated true; an RK4 step outside the
//!   stability region of the model is reported as numerical instability with a stable step. A
//!   step that needs more than [`MAX_STEPS_PER_ADVANCE`](crate::simulation::MAX_STEPS_PER_ADVANCE)
//!   integrator steps is fmi2Error. At every communication point the wheel forces are checked:
//!   a wheel fully unloaded for longer than
//!   [`UNLOADED_WARNING_TIME`](crate::vehicle::safety::UNLOADED_WARNING_TIME) or a Q/P above
//!   Nadal's limit is a warning (logStatusWarning, fmi2Warning) once per episode.
//! - **Outputs and locals** are read from the state; the wheel forces and aerodynamic loads are
//!   evaluated at the state and the current inputs when first read after a step or an input
//!   change (one right-hand-side evaluation, none if they are not read). A value that is not
//!   finite is never returned: the call fails instead.
//! - **FMU states** are clones sharing the built model (an `Arc`), so fmi2GetFMUstate copies
//!   only the parameters and the 53 states. The serialised form (after the layer's header) is a
//!   version byte, every input and parameter in the order of the variable list
//!   ([`variables::LOCATIONS`], so none can be left out), and if initialized the state,
//!   the time, the adaptive controller's memory and where the normal-force iterations start
//!   (`NormalForceStart`, so that a restored state continues bit for bit); deserialising
//!   rebuilds the model if its parameters differ from the instance's. A state whose parameters
//!   or inputs a set call would refuse (not finite, outside min/max), or whose states or
//!   normal-force start are not finite, is refused.
//! - **Profile files** that are not profiles are reported by file, line and fault; nothing of
//!   their content reaches the master's log.

pub mod bench;
pub mod parameters;
pub mod variables;

use std::cell::OnceCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::analysis::equilibrium::quasi_static_state;
use crate::configuration::{Configuration, Disturbance};
use crate::fmi::bytes::{ByteReader, ByteWriter};
use crate::fmi::model::{
    Causality, CoSimModel, DefaultExperiment, Discard, EnumerationType, Experiment, LogCategory,
    ModelError, ModelLog, StepOutcome, UnitDefinition, Variable,
};
use crate::irregularity::along_track::RailMotion;
use crate::irregularity::RailDisplacements;
use crate::simulation::{Integrator, Simulation, SimulationFailure};
use crate::solve::dopri::Controller;
use crate::text_file::with_generated_section;
use crate::vehicle::model::{
    Diagnostics, InputRates, Inputs, NormalForceStart, VehicleModel, WheelDiagnostics,
};
use crate::vehicle::safety::EdgeWatch;
use crate::vehicle::state::{State, STATE_COUNT, STATE_TABLE};

use parameters::{
    is_tunable, FmuParameters, BOOLEAN_PARAMETERS, DEFAULT_RAIL_PROFILE, DEFAULT_WHEEL_PROFILE,
    ENUMERATION_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS, STRING_PARAMETERS,
};
use variables::{
    AeroQuantity, Location, RailForce, WheelQuantity, WheelsetQuantity, DEFAULT_SPEED, LOCATIONS,
};

/// The files of the FMU's `resources/` directory (path inside it, contents): the default wheel
/// (LMA) and rail profiles, the S1002 wheel, their licence, provenance and description,
/// embedded from `resources/profiles/`.
pub const RESOURCE_FILES: &[(&str, &[u8])] = &[
    (
        DEFAULT_WHEEL_PROFILE,
        include_bytes!("../../resources/profiles/lma_analytic_sections.txt"),
    ),
    (
        "profiles/LMA-SOURCE.md",
        include_bytes!("../../resources/profiles/LMA-SOURCE.md"),
    ),
    (
        "profiles/MBench_S1002_v3.prw",
        include_bytes!("../../resources/profiles/MBench_S1002_v3.prw"),
    ),
    (
        DEFAULT_RAIL_PROFILE,
        include_bytes!("../../resources/profiles/MBench_UIC60_v3.prr"),
    ),
    (
        "profiles/LICENSE-CONTACT-Apache-2.0.md",
        include_bytes!("../../resources/profiles/LICENSE-CONTACT-Apache-2.0.md"),
    ),
    (
        "profiles/README.md",
        include_bytes!("../../resources/profiles/README.md"),
    ),
];

/// Where the generated variables table is kept in the repository.
pub const VARIABLES_DOCUMENT_PATH: &str = "docs/fmu-variables.md";

/// Where the reviewed copy of `modelDescription.xml` is kept in the repository.
pub const MODEL_DESCRIPTION_PATH: &str = "modelDescription/modelDescription.xml";

/// `docs/fmu-variables.md`: every variable of the FMU with causality, variability, unit, start
/// value and description, generated from the variable table (as `modelDescription.xml`).
pub fn variables_document() -> Result<String, String> {
    let table = crate::fmi::documentation::variables_markdown::<VehicleFmu>()?;
    Ok(format!(
        "# Variables of the RailVehicle FMU\n\n\
         Generated from the variable table in `src/fmu/` by `cargo run --release -p fmu-build -- \
         --update-model-description` (a test fails when this file is stale). Rows are grouped \
         by their structured names (every `wheelset[i].…`, `frame[i].…`, `vehicle.…` one \
         consecutive run, FMI 2.0.4 §2.2.9), so the value references are not in row order; \
         units are SI, with the display units of \
         `modelDescription.xml` (km/h, mm, mrad, deg, kN). Enumeration start values are item \
         values: see `<TypeDefinitions>` in `modelDescription/modelDescription.xml`.\n\n{table}"
    ))
}

/// The README, whose FMU section holds the generated table of the inputs and outputs.
pub const README_PATH: &str = "README.md";

/// Line before the generated table of inputs and outputs in the README.
pub const README_TABLE_BEGIN: &str =
    "<!-- BEGIN GENERATED FMU INTERFACE TABLE (cargo run --release -p fmu-build -- --update-model-description) -->";

/// Line after the generated table of inputs and outputs in the README.
pub const README_TABLE_END: &str = "<!-- END GENERATED FMU INTERFACE TABLE -->";

/// The inputs and outputs of the FMU as a Markdown table, generated from the variable table
/// (the README shows it; `docs/fmu-variables.md` has every variable).
pub fn interface_table() -> Result<String, String> {
    crate::fmi::documentation::variables_markdown_of::<VehicleFmu>(|variable| {
        matches!(variable.causality, Causality::Input | Causality::Output)
    })
}

/// `readme` with the text between [`README_TABLE_BEGIN`] and [`README_TABLE_END`] replaced by
/// [`interface_table`]; an error if the markers are missing or out of order.
pub fn with_interface_table(readme: &str) -> Result<String, String> {
    with_generated_section(
        readme,
        README_PATH,
        README_TABLE_BEGIN,
        README_TABLE_END,
        &interface_table()?,
    )
}

/// Format version of the model part of a serialised FMU state: 5 since the start of the
/// normal-force iterations follows the controller's memory (4 ended with the controller); 3
/// since the track inputs are part of [`LOCATIONS`] and every input is written with its
/// derivative; 2 wrote the inputs and parameters in the order of the list without
/// them (version 1 wrote the parameters, then the inputs).
const STATE_VERSION: u8 = 5;

/// Log category of the initialization report.
const LOG_INITIALIZATION: &str = "logInitialization";

/// A built vehicle model and the configuration it was built from (integrator and disturbance
/// normalised: they do not shape the model).
#[derive(Debug)]
struct BuiltModel {
    key: Configuration,
    model: Arc<VehicleModel>,
}

/// The part of a configuration that shapes the vehicle model.
fn model_key(configuration: &Configuration) -> Configuration {
    Configuration {
        integrator: Integrator::default(),
        disturbance: Disturbance::default(),
        ..configuration.clone()
    }
}

/// An initialized run.
#[derive(Debug, Clone)]
struct Run {
    simulation: Simulation,
    /// Diagnostics at the current state and inputs, computed when first read.
    diagnostics: OnceCell<Result<Diagnostics, String>>,
    /// The wheels' unloading and Nadal episodes, checked at every communication point whose
    /// wheel forces the master reads, and otherwise every [`EDGE_WATCH_INTERVAL`].
    watch: EdgeWatch,
    /// Simulated time of the last check of `watch`, s.
    watched_at: f64,
}

/// Longest simulated time between two checks of the wheels' unloading and Nadal episodes, s,
/// when the master does not read the wheel forces itself: 10 ms. A check costs one evaluation
/// of the wheel forces, a quarter of an RK4 step; checking every 10 ms keeps it below 3 % of
/// the run at the default 1 ms step, and 10 ms is half the unloading time that is reported
/// ([`crate::vehicle::safety::UNLOADED_WARNING_TIME`]). A Q/P excursion above Nadal's limit
/// shorter than 10 ms between two checks is not reported; a master that reads the forces at
/// every step has every communication point checked, at no extra cost.
pub const EDGE_WATCH_INTERVAL: f64 = 0.01;

/// The RailVehicle FMU: parameters, inputs, and after initialization the running simulation.
#[derive(Debug, Clone)]
pub struct VehicleFmu {
    resources: PathBuf,
    parameters: FmuParameters,
    speed: f64,
    crosswind: f64,
    /// The track inputs: for wheelset i and side k (0 left) at `2·i + k`, the
    /// [`RailQuantity::ALL`] values.
    rails: [[f64; 4]; 8],
    /// The first time derivatives of the inputs (`fmi2SetRealInputDerivatives`), used over the
    /// next steps until the input is set again: speed, crosswind, then the rails as `rails`.
    derivatives: InputDerivatives,
    built: Option<Arc<BuiltModel>>,
    run: Option<Run>,
}

impl VehicleFmu {
    /// The parameters as currently set.
    pub fn parameters(&self) -> &FmuParameters {
        &self.parameters
    }

    /// The simulation after initialization.
    pub fn simulation(&self) -> Option<&Simulation> {
        self.run.as_ref().map(|run| &run.simulation)
    }

    /// The inputs of the equations of motion for the current input values, with dV/dt the
    /// speed's derivative if one was set (else zero: the inputs are held over a step).
    pub fn inputs(&self) -> Inputs {
        let mut inputs = Inputs::steady(self.speed, self.crosswind);
        inputs.speed_rate = self.derivatives.speed;
        inputs.rails = rail_inputs(&self.rails);
        inputs
    }

    /// How the inputs change over the next step: their derivatives as set (zero: held).
    pub fn input_rates(&self) -> InputRates {
        InputRates {
            speed: self.derivatives.speed,
            crosswind: self.derivatives.crosswind,
            rails: rail_inputs(&self.derivatives.rails),
        }
    }

    /// The model for `configuration`: the cached one if it was built from the same values.
    fn model_for(&mut self, configuration: &Configuration) -> Result<Arc<VehicleModel>, String> {
        let key = model_key(configuration);
        if let Some(built) = &self.built {
            if built.key == key {
                return Ok(Arc::clone(&built.model));
            }
        }
        configuration
            .profiles
            .check_files_without_content(&self.resources)?;
        let model = Arc::new(configuration.build_model(&self.resources)?);
        self.built = Some(Arc::new(BuiltModel {
            key,
            model: Arc::clone(&model),
        }));
        Ok(model)
    }

    /// Initialization at `start_time`: builds the model (or reuses it), computes the initial
    /// state and creates the simulation; returns a description of the initial state for the log.
    pub fn start(&mut self, start_time: f64) -> Result<String, ModelError> {
        self.run = None;
        let configuration = self.parameters.configuration();
        let model = self.model_for(&configuration).map_err(|message| {
            ModelError::new(format!("the vehicle model cannot be built: {message}"))
        })?;
        let inputs = self.inputs();
        let mut state: State = if self.parameters.start_from_quasi_static {
            quasi_static_state(&model, &inputs, 0.0, &[0.0; STATE_COUNT]).map_err(|error| {
                ModelError::new(format!(
                    "the start from the quasi-static state at vehicle.v = {} m/s, wind.v = {} m/s \
                     failed: {error}; set start_from_quasi_static = false to start from the \
                     centred state",
                    inputs.speed, inputs.crosswind
                ))
            })?
        } else {
            [0.0; STATE_COUNT]
        };
        configuration.disturbance.apply(&mut state);
        let offsets: Vec<String> = variables::OUTPUT_STATES
            .iter()
            .step_by(4)
            .map(|&index| format!("{:.4} mm", 1e3 * state[index]))
            .collect();
        let report = format!(
            "initial state at t = {start_time} s ({}, disturbance included): wheelset lateral \
             displacements {}",
            if self.parameters.start_from_quasi_static {
                "quasi-static curving state"
            } else {
                "centred state"
            },
            offsets.join(", ")
        );
        let simulation =
            Simulation::new(model, configuration.integrator, state, start_time, inputs)
                .map_err(|failure| ModelError::new(failure.to_string()))?;
        self.run = Some(Run {
            simulation,
            diagnostics: OnceCell::new(),
            watch: EdgeWatch::new(configuration.contact.friction_coefficient),
            watched_at: f64::NEG_INFINITY,
        });
        Ok(report)
    }

    /// The relative tolerance of fmi2SetupExperiment (toleranceDefined) becomes the relative
    /// tolerance of the adaptive method, [`MASTER_TOLERANCE_PARAMETER`], if it lies in that
    /// parameter's declared range; RK4 does not use it.
    fn use_master_tolerance(&mut self, tolerance: f64) -> Result<(), ModelError> {
        let entry = REAL_PARAMETERS
            .into_iter()
            .find(|entry| entry.name() == MASTER_TOLERANCE_PARAMETER)
            .ok_or_else(|| ModelError::new("the FMU has no relative tolerance parameter"))?;
        let inside = tolerance.is_finite()
            && entry.min().is_none_or(|min| tolerance >= min)
            && entry.max().is_none_or(|max| tolerance <= max);
        if !inside {
            return Err(ModelError::new(format!(
                "the tolerance {tolerance} of fmi2SetupExperiment cannot be the relative tolerance \
                 of the adaptive method: {MASTER_TOLERANCE_PARAMETER} allows {}",
                range_text(entry.min(), entry.max())
            )));
        }
        entry.set(&mut self.parameters, tolerance);
        Ok(())
    }

    fn run(&self) -> Result<&Run, ModelError> {
        self.run.as_ref().ok_or_else(|| {
            ModelError::new("the FMU is not initialized: its states are computed at initialization")
        })
    }

    fn diagnostics(&self) -> Result<&Diagnostics, ModelError> {
        let run = self.run()?;
        let simulation = &run.simulation;
        run.diagnostics
            .get_or_init(|| {
                simulation
                    .model()
                    .diagnostics(simulation.time(), simulation.state(), &self.inputs())
                    .map_err(|failure| failure.to_string())
            })
            .as_ref()
            .map_err(|message| {
                ModelError::new(format!("the wheel forces cannot be evaluated: {message}"))
            })
    }

    /// The value of input `location` and its derivative, `None` for a variable that is not an
    /// input: the one place that knows where an input lives.
    fn input_values(&self, location: Location) -> Option<(f64, f64)> {
        let derivatives = &self.derivatives;
        match location {
            Location::Speed => Some((self.speed, derivatives.speed)),
            Location::Wind => Some((self.crosswind, derivatives.crosswind)),
            Location::Rail {
                wheelset,
                side,
                quantity,
            } => {
                let (wheel, k) = (2 * wheelset + side, quantity as usize);
                Some((self.rails[wheel][k], derivatives.rails[wheel][k]))
            }
            _ => None,
        }
    }

    /// The value of input `location` and its derivative, to be written.
    fn input_slots(&mut self, location: Location) -> Option<(&mut f64, &mut f64)> {
        let derivatives = &mut self.derivatives;
        match location {
            Location::Speed => Some((&mut self.speed, &mut derivatives.speed)),
            Location::Wind => Some((&mut self.crosswind, &mut derivatives.crosswind)),
            Location::Rail {
                wheelset,
                side,
                quantity,
            } => {
                let (wheel, k) = (2 * wheelset + side, quantity as usize);
                Some((&mut self.rails[wheel][k], &mut derivatives.rails[wheel][k]))
            }
            _ => None,
        }
    }

    fn inputs_changed(&mut self) {
        if let Some(run) = &mut self.run {
            // `take`, not a new cell: an empty cell stays as it is (a master sets dozens of
            // inputs each step), a filled one gives up its diagnostics once.
            run.diagnostics.take();
        }
    }

    /// After a tunable (integrator) parameter changed: the running simulation continues from
    /// its state, time and controller memory with the integrator of the current parameters.
    /// An error if the settings are invalid (the simulation is then unchanged).
    fn retune_integrator(&mut self) -> Result<(), String> {
        let (Some(run), Some(built)) = (self.run.as_mut(), self.built.as_ref()) else {
            return Ok(());
        };
        let current = &run.simulation;
        let (state, time, controller, start) = (
            *current.state(),
            current.time(),
            current.controller(),
            current.normal_force_start(),
        );
        let mut retuned = Simulation::new(
            Arc::clone(&built.model),
            self.parameters.integrator.integrator(),
            state,
            time,
            current.inputs(),
        )
        .map_err(|failure| failure.to_string())?;
        retuned.restore(state, time, controller, start);
        run.simulation = retuned;
        Ok(())
    }

    /// Sets a parameter with `apply`; for a tunable one, retunes the running simulation, and if
    /// that fails restores the parameters and reports why.
    fn set_parameter(
        &mut self,
        name: &str,
        apply: impl FnOnce(&mut FmuParameters) -> Result<(), String>,
    ) -> Result<(), ModelError> {
        let before = self.parameters.clone();
        apply(&mut self.parameters).map_err(ModelError::new)?;
        if is_tunable(name) {
            if let Err(problem) = self.retune_integrator() {
                self.parameters = before;
                return Err(ModelError::new(format!(
                    "{name}: the integrator settings are invalid ({problem}); the previous settings are kept"
                )));
            }
        }
        Ok(())
    }
}

/// The parameter that the tolerance of fmi2SetupExperiment sets when the master defines one.
pub const MASTER_TOLERANCE_PARAMETER: &str = "integrator.relative_tolerance";

/// A declared range in words, e.g. `values from 1e-12 to 0.1`.
fn range_text(min: Option<f64>, max: Option<f64>) -> String {
    match (min, max) {
        (Some(min), Some(max)) => format!("values from {min} to {max}"),
        (Some(min), None) => format!("values from {min} up"),
        (None, Some(max)) => format!("values up to {max}"),
        (None, None) => "any finite value".to_string(),
    }
}

fn finite(name: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::new(format!(
            "{name} = {value} is not finite; the FMU returns no such value"
        )))
    }
}

/// Wheel `side` (0 left, 1 right) of wheelset `wheelset` (0–3).
fn wheel_of(diagnostics: &Diagnostics, wheelset: usize, side: usize) -> &WheelDiagnostics {
    let wheelset = &diagnostics.wheelsets[wheelset];
    if side == 0 {
        &wheelset.left
    } else {
        &wheelset.right
    }
}

fn wheel_value(
    diagnostics: &Diagnostics,
    wheelset: usize,
    side: usize,
    quantity: WheelQuantity,
) -> f64 {
    let wheel = wheel_of(diagnostics, wheelset, side);
    match quantity {
        WheelQuantity::NormalForce => wheel.contact.normal_force,
        WheelQuantity::LateralForce => wheel.lateral_force_on_rail,
        WheelQuantity::VerticalForce => wheel.vertical_force_on_rail,
        WheelQuantity::DerailmentQuotient => wheel.derailment_quotient,
        WheelQuantity::Unloading => wheel.unloading_ratio,
    }
}

fn wheelset_value(diagnostics: &Diagnostics, wheelset: usize, quantity: WheelsetQuantity) -> f64 {
    let wheelset = &diagnostics.wheelsets[wheelset];
    match quantity {
        WheelsetQuantity::GuidingForceSum => wheelset.guiding_force_sum,
        WheelsetQuantity::FrameLateralAcceleration => wheelset.frame_lateral_acceleration,
    }
}

/// The force of a wheel on its rail: the opposite of the rail's contact force on the wheel.
fn rail_force(
    diagnostics: &Diagnostics,
    wheelset: usize,
    side: usize,
    component: RailForce,
) -> f64 {
    let wheel = &wheel_of(diagnostics, wheelset, side).contact;
    match component {
        RailForce::Longitudinal => -wheel.creep_forces.longitudinal,
        RailForce::Lateral => -wheel.lateral_force,
        RailForce::Vertical => -wheel.vertical_force,
    }
}

/// The first time derivatives of the FMU's inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct InputDerivatives {
    speed: f64,
    crosswind: f64,
    rails: [[f64; 4]; 8],
}

/// The rails of every wheelset from the per-wheel values `values`, `None` when all are zero
/// (the design track: nothing for the right-hand side to add).
fn rail_inputs(values: &[[f64; 4]; 8]) -> Option<[RailMotion; 4]> {
    let moved = values.iter().flatten().any(|&value| value != 0.0);
    moved.then(|| std::array::from_fn(|wheelset| rail_motion(values, wheelset)))
}

/// The rails of wheelset `wheelset` from the per-wheel values `values` (displacements or their
/// derivatives) in [`RailQuantity::ALL`] order: displacements as `position`, rates as
/// `velocity`.
fn rail_motion(values: &[[f64; 4]; 8], wheelset: usize) -> RailMotion {
    let [left, right] = [&values[2 * wheelset], &values[2 * wheelset + 1]];
    RailMotion {
        position: RailDisplacements {
            left_lateral: left[0],
            left_vertical: left[1],
            right_lateral: right[0],
            right_vertical: right[1],
        },
        velocity: RailDisplacements {
            left_lateral: left[2],
            left_vertical: left[3],
            right_lateral: right[2],
            right_vertical: right[3],
        },
        acceleration: RailDisplacements::ZERO,
    }
}

fn aero_value(diagnostics: &Diagnostics, quantity: AeroQuantity) -> f64 {
    let loads = &diagnostics.aero;
    match quantity {
        AeroQuantity::SideForce => loads.side_force,
        AeroQuantity::LiftForce => loads.lift_force,
        AeroQuantity::RollMoment => loads.roll_moment,
        AeroQuantity::PitchMoment => loads.pitch_moment,
        AeroQuantity::YawMoment => loads.yaw_moment,
    }
}

fn not_of_type(value_reference: u32, type_name: &str) -> ModelError {
    ModelError::new(format!(
        "value reference {value_reference} is not a {type_name} variable of this FMU"
    ))
}

impl CoSimModel for VehicleFmu {
    const MODEL_IDENTIFIER: &'static str = "RailVehicle";
    const MODEL_NAME: &'static str = "RailVehicle";
    const DESCRIPTION: &'static str =
        "Nonlinear lateral dynamics (hunting) of a high-speed railway vehicle with two bogies \
         and four wheelsets on a curved track under aerodynamic load (Wu, Zeng, Lai & Yu, \
         Vehicle System Dynamics 2019; Appendix A): inputs running speed and crosswind, outputs \
         the wheelsets' lateral displacements and yaw angles";
    const AUTHOR: &'static str = "railhunt contributors";
    const VERSION: &'static str = env!("CARGO_PKG_VERSION");
    const COPYRIGHT: &'static str = "Copyright (c) 2026 The railhunt authors";
    const LICENSE: &'static str = "MIT (profiles: Apache-2.0, see resources/profiles)";
    const CAN_INTERPOLATE_INPUTS: bool = true;

    fn variables() -> Vec<Variable> {
        variables::variables()
    }

    fn units() -> Vec<UnitDefinition> {
        variables::units()
    }

    fn enumeration_types() -> Vec<EnumerationType> {
        variables::enumeration_types()
    }

    fn log_categories() -> &'static [LogCategory] {
        &[LogCategory {
            name: LOG_INITIALIZATION,
            description: "the initial state: model build, quasi-static start, disturbance",
        }]
    }

    fn default_experiment() -> DefaultExperiment {
        DefaultExperiment {
            start_time: Some(0.0),
            stop_time: Some(2.0),
            tolerance: Some(FmuParameters::default().integrator.tolerances.relative),
            step_size: Some(1e-3),
        }
    }

    fn new(resource_dir: Option<&Path>) -> Result<Self, String> {
        let Some(resources) = resource_dir else {
            return Err(
                "no fmuResourceLocation was given; the FMU reads its wheel and rail profiles from its resources directory"
                    .to_string(),
            );
        };
        if !resources.is_dir() {
            return Err(format!(
                "the resources directory {} does not exist",
                resources.display()
            ));
        }
        for profile in [DEFAULT_WHEEL_PROFILE, DEFAULT_RAIL_PROFILE] {
            if !resources.join(profile).is_file() {
                return Err(format!(
                    "the resources directory {} lacks {profile}, the default profile shipped in the FMU archive",
                    resources.display()
                ));
            }
        }
        Ok(Self {
            resources: resources.to_path_buf(),
            parameters: FmuParameters::default(),
            speed: DEFAULT_SPEED,
            crosswind: 0.0,
            rails: [[0.0; 4]; 8],
            derivatives: InputDerivatives::default(),
            built: None,
            run: None,
        })
    }

    fn get_real(&self, value_reference: u32) -> Result<f64, ModelError> {
        match variables::location(value_reference) {
            Some(location @ (Location::Speed | Location::Wind | Location::Rail { .. })) => self
                .input_values(location)
                .map(|(value, _)| value)
                .ok_or_else(|| not_of_type(value_reference, "Real")),
            Some(Location::State { index, .. }) => finite(
                STATE_TABLE[index].name,
                self.run()?.simulation.state()[index],
            ),
            Some(Location::Wheel {
                wheelset,
                side,
                quantity,
            }) => finite(
                quantity.suffix(),
                wheel_value(self.diagnostics()?, wheelset, side, quantity),
            ),
            Some(Location::Wheelset { wheelset, quantity }) => finite(
                quantity.suffix(),
                wheelset_value(self.diagnostics()?, wheelset, quantity),
            ),
            Some(Location::Aero(quantity)) => {
                finite(quantity.name(), aero_value(self.diagnostics()?, quantity))
            }
            Some(Location::RailForce {
                wheelset,
                side,
                component,
            }) => finite(
                component.suffix(),
                rail_force(self.diagnostics()?, wheelset, side, component),
            ),
            Some(Location::Real(k)) => Ok(REAL_PARAMETERS[k].get(&self.parameters)),
            _ => Err(not_of_type(value_reference, "Real")),
        }
    }

    fn set_real_input_derivative(
        &mut self,
        value_reference: u32,
        value: f64,
    ) -> Result<(), ModelError> {
        let slot = variables::location(value_reference)
            .and_then(|location| self.input_slots(location))
            .map(|(_, derivative)| derivative);
        let Some(slot) = slot else {
            return Err(ModelError::new(format!(
                "value reference {value_reference} is not an input"
            )));
        };
        *slot = value;
        self.inputs_changed();
        Ok(())
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Result<(), ModelError> {
        match variables::location(value_reference) {
            // Setting an input resets its derivative: held unless set again with it. The range
            // (declared min/max) is checked by the FMI layer before this call.
            Some(location @ (Location::Speed | Location::Wind | Location::Rail { .. })) => {
                if let Some((slot, derivative)) = self.input_slots(location) {
                    *slot = value;
                    *derivative = 0.0;
                }
                self.inputs_changed();
            }
            Some(Location::Real(k)) => {
                let entry = REAL_PARAMETERS[k];
                self.set_parameter(entry.name(), |parameters| {
                    entry.set(parameters, value);
                    Ok(())
                })?;
            }
            _ => {
                return Err(ModelError::new(format!(
                    "value reference {value_reference} is not a settable Real variable"
                )))
            }
        }
        Ok(())
    }

    fn get_integer(&self, value_reference: u32) -> Result<i32, ModelError> {
        match variables::location(value_reference) {
            Some(Location::Enumeration(k) | Location::EnumerationNumber(k)) => {
                Ok((ENUMERATION_PARAMETERS[k].get)(&self.parameters))
            }
            Some(Location::Integer(k)) => Ok((INTEGER_PARAMETERS[k].get)(&self.parameters)),
            _ => Err(not_of_type(value_reference, "Integer or Enumeration")),
        }
    }

    fn set_integer(&mut self, value_reference: u32, value: i32) -> Result<(), ModelError> {
        match variables::location(value_reference) {
            Some(Location::Enumeration(k) | Location::EnumerationNumber(k)) => {
                let entry = &ENUMERATION_PARAMETERS[k];
                self.set_parameter(entry.name, |parameters| (entry.set)(parameters, value))
            }
            Some(Location::Integer(k)) => {
                let entry = &INTEGER_PARAMETERS[k];
                (entry.set)(
                    &mut self.parameters,
                    entry.check(value).map_err(ModelError::new)?,
                );
                Ok(())
            }
            _ => Err(not_of_type(value_reference, "Integer or Enumeration")),
        }
    }

    fn get_boolean(&self, value_reference: u32) -> Result<bool, ModelError> {
        match variables::location(value_reference) {
            Some(Location::Boolean(k)) => Ok((BOOLEAN_PARAMETERS[k].get)(&self.parameters)),
            _ => Err(not_of_type(value_reference, "Boolean")),
        }
    }

    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Result<(), ModelError> {
        match variables::location(value_reference) {
            Some(Location::Boolean(k)) => {
                (BOOLEAN_PARAMETERS[k].set)(&mut self.parameters, value);
                Ok(())
            }
            _ => Err(not_of_type(value_reference, "Boolean")),
        }
    }

    fn get_string(&self, value_reference: u32) -> Result<String, ModelError> {
        match variables::location(value_reference) {
            Some(Location::String(k)) => {
                Ok((STRING_PARAMETERS[k].get)(&self.parameters).to_string())
            }
            _ => Err(not_of_type(value_reference, "String")),
        }
    }

    fn set_string(&mut self, value_reference: u32, value: &str) -> Result<(), ModelError> {
        match variables::location(value_reference) {
            Some(Location::String(k)) => {
                (STRING_PARAMETERS[k].set)(&mut self.parameters, value);
                Ok(())
            }
            _ => Err(not_of_type(value_reference, "String")),
        }
    }

    fn initialize(
        &mut self,
        experiment: &Experiment,
        log: &mut ModelLog<'_>,
    ) -> Result<(), ModelError> {
        if let Some(tolerance) = experiment.tolerance {
            self.use_master_tolerance(tolerance)?;
        }
        let report = self.start(experiment.start_time)?;
        log.info(LOG_INITIALIZATION, report);
        Ok(())
    }

    fn do_step(
        &mut self,
        current_time: f64,
        step_size: f64,
        log: &mut ModelLog<'_>,
    ) -> StepOutcome {
        let inputs = self.inputs();
        let rates = self.input_rates();
        let Some(run) = self.run.as_mut() else {
            return StepOutcome::Error("the FMU is not initialized".to_string());
        };
        let simulation = &mut run.simulation;
        simulation.set_inputs(inputs);
        simulation.set_input_rates(rates);
        if simulation.time() != current_time {
            let (state, controller, start) = (
                *simulation.state(),
                simulation.controller(),
                simulation.normal_force_start(),
            );
            simulation.restore(state, current_time, controller, start);
        }
        let before = simulation.time();
        if let Some(Ok(diagnostics)) = run.diagnostics.get() {
            // The master read the forces at this point: they are checked at no cost.
            if before > run.watched_at {
                for warning in run.watch.observe(before, diagnostics) {
                    log.warning(warning);
                }
                run.watched_at = before;
            }
        }
        run.diagnostics = OnceCell::new();
        match simulation.advance_to(current_time + step_size, |_, _| {}) {
            Ok(()) => {
                let now = simulation.time();
                if now - run.watched_at >= EDGE_WATCH_INTERVAL {
                    // The wheel forces at the new communication point, kept for the getters.
                    let forces = run.diagnostics.get_or_init(|| {
                        simulation
                            .model()
                            .diagnostics(now, simulation.state(), &inputs)
                            .map_err(|failure| failure.to_string())
                    });
                    if let Ok(diagnostics) = forces {
                        for warning in run.watch.observe(now, diagnostics) {
                            log.warning(warning);
                        }
                    }
                    run.watched_at = now;
                }
                StepOutcome::Ok
            }
            Err(SimulationFailure::Setting(message)) => StepOutcome::Error(message),
            Err(failure) => StepOutcome::Discard(Discard {
                reason: failure.to_string(),
                reached_time: simulation.time(),
                terminate_simulation: true,
            }),
        }
    }

    fn serialize_state(&self, out: &mut ByteWriter) {
        out.put_u8(STATE_VERSION);
        for location in LOCATIONS {
            match location {
                // An input and its derivative.
                Location::Speed | Location::Wind | Location::Rail { .. } => {
                    if let Some((value, derivative)) = self.input_values(location) {
                        out.put_f64(value);
                        out.put_f64(derivative);
                    }
                }
                Location::Real(k) => out.put_f64(REAL_PARAMETERS[k].get(&self.parameters)),
                Location::Enumeration(k) => {
                    out.put_i32((ENUMERATION_PARAMETERS[k].get)(&self.parameters));
                }
                Location::Boolean(k) => out.put_bool((BOOLEAN_PARAMETERS[k].get)(&self.parameters)),
                Location::String(k) => out.put_str((STRING_PARAMETERS[k].get)(&self.parameters)),
                Location::Integer(k) => out.put_i32((INTEGER_PARAMETERS[k].get)(&self.parameters)),
                // Computed from the state below, or the value of an enumeration above.
                Location::State { .. }
                | Location::Wheel { .. }
                | Location::Wheelset { .. }
                | Location::RailForce { .. }
                | Location::Aero(_)
                | Location::EnumerationNumber(_) => {}
            }
        }
        match &self.run {
            None => out.put_bool(false),
            Some(run) => {
                let simulation = &run.simulation;
                out.put_bool(true);
                out.put_f64_slice(simulation.state());
                out.put_f64(simulation.time());
                let controller = simulation.controller();
                out.put_f64(controller.next_step);
                out.put_f64(controller.previous_error);
                let start = simulation.normal_force_start().cube_roots;
                out.put_f64_slice(start.as_flattened());
            }
        }
    }

    fn deserialize_state(&mut self, input: &mut ByteReader<'_>) -> Result<(), ModelError> {
        let version = input.get_u8()?;
        if version != STATE_VERSION {
            return Err(ModelError::new(format!(
                "the vehicle part of the serialised state has version {version}; this FMU reads version {STATE_VERSION}"
            )));
        }
        for location in LOCATIONS {
            match location {
                Location::Speed | Location::Wind | Location::Rail { .. } => {
                    let (value, rate) = (input.get_f64()?, input.get_f64()?);
                    if let Some((slot, derivative)) = self.input_slots(location) {
                        (*slot, *derivative) = (value, rate);
                    }
                }
                Location::Real(k) => REAL_PARAMETERS[k].set(&mut self.parameters, input.get_f64()?),
                Location::Enumeration(k) => {
                    (ENUMERATION_PARAMETERS[k].set)(&mut self.parameters, input.get_i32()?)
                        .map_err(ModelError::new)?;
                }
                Location::Boolean(k) => {
                    (BOOLEAN_PARAMETERS[k].set)(&mut self.parameters, input.get_bool()?);
                }
                Location::String(k) => {
                    (STRING_PARAMETERS[k].set)(&mut self.parameters, &input.get_string()?);
                }
                Location::Integer(k) => {
                    let entry = &INTEGER_PARAMETERS[k];
                    let value = entry.check(input.get_i32()?).map_err(|problem| {
                        ModelError::new(format!("the serialised state holds {problem}"))
                    })?;
                    (entry.set)(&mut self.parameters, value);
                }
                Location::State { .. }
                | Location::Wheel { .. }
                | Location::Wheelset { .. }
                | Location::RailForce { .. }
                | Location::Aero(_)
                | Location::EnumerationNumber(_) => {}
            }
        }
        self.run = None;
        if !input.get_bool()? {
            return Ok(());
        }
        let values = input.get_f64_array(STATE_COUNT)?;
        let mut state = [0.0; STATE_COUNT];
        state.copy_from_slice(&values);
        let time = input.get_f64()?;
        let controller = Controller {
            next_step: input.get_f64()?,
            previous_error: input.get_f64()?,
        };
        let mut start = NormalForceStart::default();
        start
            .cube_roots
            .as_flattened_mut()
            .copy_from_slice(&input.get_f64_array(8)?);
        if let Some(value) = start.cube_roots.iter().flatten().find(|v| !v.is_finite()) {
            return Err(ModelError::new(format!(
                "serialised state refused: a start of the normal-force iterations is {value}; \
                 it must be finite (N^(1/3))"
            )));
        }
        if let Some(k) = state.iter().position(|value| !value.is_finite()) {
            return Err(ModelError::new(format!(
                "serialised state refused: the state {} = {} is not finite",
                STATE_TABLE[k].name, state[k]
            )));
        }
        if !(time.is_finite()
            && controller.next_step.is_finite()
            && controller.next_step >= 0.0
            && controller.previous_error.is_finite()
            && controller.previous_error > 0.0)
        {
            return Err(ModelError::new(format!(
                "serialised state refused: time {time} s, adaptive step {} s and error {} must be \
                 finite (the step non-negative, the error positive)",
                controller.next_step, controller.previous_error
            )));
        }
        let configuration = self.parameters.configuration();
        let model = self.model_for(&configuration).map_err(|message| {
            ModelError::new(format!(
                "the vehicle model of the serialised state cannot be built: {message}"
            ))
        })?;
        let mut simulation =
            Simulation::new(model, configuration.integrator, state, time, self.inputs())
                .map_err(|failure| ModelError::new(failure.to_string()))?;
        simulation.restore(state, time, controller, start);
        self.run = Some(Run {
            simulation,
            diagnostics: OnceCell::new(),
            watch: EdgeWatch::new(configuration.contact.friction_coefficient),
            watched_at: f64::NEG_INFINITY,
        });
        Ok(())
    }
}

crate::export_fmi2!(VehicleFmu);
