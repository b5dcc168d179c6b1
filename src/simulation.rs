//! Running the vehicle in time: the chosen integrator applied to the equations of motion, with
//! the inputs (speed, crosswind) held over each advance, as a co-simulation master holds them
//! over a communication step. The command line's `simulate` and the FMU both advance a
//! [`Simulation`], so that they give the same numbers for the same input samples.

use crate::motion::{linearised_matrix, HeldInputs, RampedInputs};
use crate::parameter_table::{out_of_range_message, Range, Unit};
use crate::solve::dopri::{self, Controller, Tolerances};
use crate::solve::{rk4, IntegrationError};
use crate::vehicle::model::{InputRates, Inputs, ModelFailure, NormalForceStart, VehicleModel};
use crate::vehicle::state::State;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::Arc;

/// The time integrator and its setting.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Integrator {
    /// Classical fourth-order Runge–Kutta with a fixed step (the paper's method, §3).
    Rk4 {
        /// Step, s (the paper: 1 ms, also when left out of a file).
        #[serde(default = "paper_step")]
        step: f64,
    },
    /// Dormand–Prince 5(4) with error control.
    DormandPrince {
        /// Tolerances and step limits (each left out takes its default).
        #[serde(default)]
        tolerances: Tolerances,
    },
}

/// The paper's RK4 step, 1 ms (§3).
fn paper_step() -> f64 {
    1e-3
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::Rk4 { step: paper_step() }
    }
}

/// Smallest RK4 step, s: 1 µs is a thousand times below the paper's 1 ms and far below the
/// stability limit of the model's fastest mode; smaller steps only add rounding error and
/// time (a second of motion would take a million steps).
pub const MIN_RK4_STEP: f64 = 1e-6;
/// Largest RK4 step, s: beyond 0.1 s the step skips the hunting period itself (~0.1–0.5 s).
pub const MAX_RK4_STEP: f64 = 0.1;
/// The RK4 step's range (the FMU's `integrator.step`).
pub const RK4_STEP: Range = Range::between(
    MIN_RK4_STEP,
    MAX_RK4_STEP,
    "a step the RK4 method stays stable with (the paper: 0.001 s)",
);
/// Most integrator steps one advance (one communication step, one output interval) may take.
/// One RK4 step of the vehicle costs about 5 µs (four right-hand sides of 1.3 µs, `railhunt
/// bench`), a Dormand–Prince step about 9 µs: a million steps return within seconds, so a call
/// always returns; the paper's 1 ms step reaches the limit only for advances of 1000 s.
pub const MAX_STEPS_PER_ADVANCE: u64 = 1_000_000;

impl Integrator {
    /// Checks the step or the tolerances.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Integrator::Rk4 { step } => {
                if RK4_STEP.admits(*step) {
                    Ok(())
                } else {
                    Err(out_of_range_message("step", *step, Unit::Second, &RK4_STEP))
                }
            }
            Integrator::DormandPrince { tolerances } => tolerances.validate(),
        }
    }
}

/// Why a simulation stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationFailure {
    /// The equations of motion failed (e.g. a wheelset left the contact table).
    Model(ModelFailure),
    /// The state became NaN or infinite.
    NotFinite {
        /// Time, s.
        time: f64,
    },
    /// The adaptive integrator's step collapsed.
    StepSizeUnderflow {
        /// Time, s.
        time: f64,
        /// The step, s.
        step: f64,
    },
    /// The fixed-step RK4 integration went numerically unstable: at the step used, a mode of
    /// the linearised model that decays physically is amplified by the method.
    NumericallyUnstable {
        /// Time at which the state left the range of the model, s.
        time: f64,
        /// The step used, s.
        step: f64,
        /// The eigenvalue (1/s) the step amplifies most.
        eigenvalue: (f64, f64),
        /// A step at which every decaying mode stays stable, s.
        stable_step: f64,
    },
    /// The adaptive integrator used [`MAX_STEPS_PER_ADVANCE`] steps within one advance.
    TooManySteps {
        /// Time reached, s.
        time: f64,
    },
    /// A setting is invalid (step, tolerance, end time).
    Setting(String),
}

impl fmt::Display for SimulationFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationFailure::Model(failure) => write!(f, "{failure}"),
            SimulationFailure::NotFinite { time } => {
                write!(f, "at t = {time:.6} s the state became NaN or infinite")
            }
            SimulationFailure::StepSizeUnderflow { time, step } => write!(
                f,
                "at t = {time:.6} s the adaptive step fell to {step:.3e} s"
            ),
            SimulationFailure::NumericallyUnstable {
                time,
                step,
                eigenvalue,
                stable_step,
            } => write!(
                f,
                "at t = {time:.6} s the RK4 integration went numerically unstable: the step \
                 {step} s amplifies the decaying mode λ = {:.4} {:+.4}i 1/s of the linearised \
                 vehicle (|R(hλ)| > 1); a step of at most {stable_step:.3e} s would be stable",
                eigenvalue.0, eigenvalue.1
            ),
            SimulationFailure::TooManySteps { time } => write!(
                f,
                "at t = {time:.6} s the adaptive integrator had used its {MAX_STEPS_PER_ADVANCE} \
                 steps for one advance (tolerances too tight or min_step too small for the motion)"
            ),
            SimulationFailure::Setting(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for SimulationFailure {}

impl From<IntegrationError<ModelFailure>> for SimulationFailure {
    fn from(error: IntegrationError<ModelFailure>) -> Self {
        match error {
            IntegrationError::System { error, .. } => SimulationFailure::Model(error),
            IntegrationError::NotFinite { time } => SimulationFailure::NotFinite { time },
            IntegrationError::StepSizeUnderflow { time, step } => {
                SimulationFailure::StepSizeUnderflow { time, step }
            }
            IntegrationError::TooManySteps { time, .. } => SimulationFailure::TooManySteps { time },
            IntegrationError::InvalidSetting(message) => SimulationFailure::Setting(message),
        }
    }
}

/// A vehicle simulation: the model, the integrator and everything that evolves.
#[derive(Debug, Clone)]
pub struct Simulation {
    model: Arc<VehicleModel>,
    integrator: Integrator,
    state: State,
    time: f64,
    controller: Controller,
    /// Where the next evaluation's normal-force iterations start: the last accepted
    /// evaluation's iterates.
    normal_force_start: NormalForceStart,
    inputs: Inputs,
    /// How the inputs change over the next advance (zero: held).
    rates: InputRates,
    /// The state the simulation was created with: the linearisation point of the stability
    /// check after a failed RK4 advance.
    reference: State,
}

impl Simulation {
    /// A simulation of `model` from `state` at `time` with `inputs`.
    pub fn new(
        model: Arc<VehicleModel>,
        integrator: Integrator,
        state: State,
        time: f64,
        inputs: Inputs,
    ) -> Result<Simulation, SimulationFailure> {
        integrator.validate().map_err(SimulationFailure::Setting)?;
        Ok(Simulation {
            model,
            integrator,
            state,
            time,
            controller: Controller::default(),
            normal_force_start: NormalForceStart::default(),
            inputs,
            rates: InputRates::default(),
            reference: state,
        })
    }

    /// The model.
    pub fn model(&self) -> &VehicleModel {
        &self.model
    }

    /// The current state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The inputs held over the next advance.
    pub fn inputs(&self) -> Inputs {
        self.inputs
    }

    /// Sets the inputs for the next advance.
    pub fn set_inputs(&mut self, inputs: Inputs) {
        self.inputs = inputs;
    }

    /// Sets how the inputs change over the next advance: from the inputs at its start, at
    /// these rates (zero, the default: held).
    pub fn set_input_rates(&mut self, rates: InputRates) {
        self.rates = rates;
    }

    /// The rates of the inputs over the next advance.
    pub fn input_rates(&self) -> InputRates {
        self.rates
    }

    /// The adaptive controller's memory (part of the state for exact continuation).
    pub fn controller(&self) -> Controller {
        self.controller
    }

    /// Where the next evaluation's normal-force iterations start (part of the state for exact
    /// continuation; at creation, the static load).
    pub fn normal_force_start(&self) -> NormalForceStart {
        self.normal_force_start
    }

    /// Replaces the evolving part: state, time, controller memory and the start of the
    /// normal-force iterations (restoring a saved state).
    pub fn restore(
        &mut self,
        state: State,
        time: f64,
        controller: Controller,
        normal_force_start: NormalForceStart,
    ) {
        self.state = state;
        self.time = time;
        self.controller = controller;
        self.normal_force_start = normal_force_start;
    }

    /// Integrates to exactly `end` with the inputs held, or moving at their rates from the
    /// start of this advance ([`Simulation::set_input_rates`]), calling `observe(t, x)` after
    /// every integrator step. On failure the simulation keeps the last completed step.
    pub fn advance_to(
        &mut self,
        end: f64,
        observe: impl FnMut(f64, &State),
    ) -> Result<(), SimulationFailure> {
        self.check_step_count(end)?;
        let model = Arc::clone(&self.model);
        if self.rates.is_zero() {
            let system = HeldInputs {
                model: &model,
                inputs: self.inputs,
            };
            self.integrate(&system, end, observe)
        } else {
            let system = RampedInputs {
                model: &model,
                inputs: self.inputs,
                rates: self.rates,
                start: self.time,
            };
            self.integrate(&system, end, observe)
        }
    }

    /// The integration of [`Simulation::advance_to`] for either form of the inputs.
    fn integrate(
        &mut self,
        system: &impl crate::solve::OdeSystem<
            { crate::vehicle::state::STATE_COUNT },
            Error = ModelFailure,
            Start = NormalForceStart,
        >,
        end: f64,
        observe: impl FnMut(f64, &State),
    ) -> Result<(), SimulationFailure> {
        let mut state = self.state;
        let mut start = self.normal_force_start;
        let mut last_time = self.time;
        let mut observe = observe;
        let mut track = |t: f64, x: &State| {
            last_time = t;
            observe(t, x);
        };
        let result = match self.integrator {
            Integrator::Rk4 { step } => rk4::integrate(
                system, self.time, &mut state, end, step, &mut start, &mut track,
            ),
            Integrator::DormandPrince { tolerances } => dopri::integrate(
                system,
                &tolerances,
                &mut self.controller,
                &mut start,
                &mut state,
                self.time..end,
                MAX_STEPS_PER_ADVANCE,
                &mut track,
            )
            .map(|_| ()),
        };
        self.state = state;
        self.normal_force_start = start;
        self.time = last_time;
        result.map_err(|error| self.diagnose(SimulationFailure::from(error)))
    }

    /// Refuses an advance to `end` that needs more than [`MAX_STEPS_PER_ADVANCE`] steps (RK4:
    /// span / step; Dormand–Prince at least span / max_step), or whose count is not a number.
    fn check_step_count(&self, end: f64) -> Result<(), SimulationFailure> {
        let span = end - self.time;
        let (steps, parameter, step) = match self.integrator {
            Integrator::Rk4 { step } => ((span / step - 1e-9).ceil(), "RK4 step", step),
            Integrator::DormandPrince { tolerances } => (
                (span / tolerances.max_step - 1e-9).ceil(),
                "adaptive max_step",
                tolerances.max_step,
            ),
        };
        if steps.is_nan() || steps > MAX_STEPS_PER_ADVANCE as f64 {
            return Err(SimulationFailure::Setting(format!(
                "the advance from t = {} s to {end} s with the {parameter} {step} s needs {steps:e} \
                 integrator steps; the limit per advance (communication step) is \
                 {MAX_STEPS_PER_ADVANCE}: use shorter advances or a larger step",
                self.time
            )));
        }
        Ok(())
    }

    /// A failure of an RK4 advance (the state left the contact table, the normal forces or the
    /// state stopped being finite) is numerical instability, not physics, when the step lies
    /// outside the RK4 stability region for a decaying mode of the model linearised at the
    /// reference state: then it is reported as such, with a step that would be stable.
    fn diagnose(&self, failure: SimulationFailure) -> SimulationFailure {
        let Integrator::Rk4 { step } = self.integrator else {
            return failure;
        };
        let time = match &failure {
            SimulationFailure::Model(_) | SimulationFailure::NotFinite { .. } => self.time,
            _ => return failure,
        };
        match crate::solve::rk4::instability(&self.linearised_eigenvalues(), step) {
            Some(instability) => SimulationFailure::NumericallyUnstable {
                time,
                step,
                eigenvalue: (instability.eigenvalue.re, instability.eigenvalue.im),
                stable_step: instability.stable_step,
            },
            None => failure,
        }
    }

    /// The eigenvalues of the model linearised at the reference state with the current inputs
    /// (none if the linearisation fails).
    fn linearised_eigenvalues(&self) -> Vec<nalgebra::Complex<f64>> {
        linearised_matrix(&self.model, &self.inputs, &self.reference)
            .map(|matrix| crate::solve::linear::eigenvalues(&matrix))
            .unwrap_or_default()
    }
}
