//! Quasi-static curving: the steady state of the vehicle running at constant speed on a
//! circular curve (or straight track) with a steady wind — the equilibrium of the equations of
//! motion in track coordinates, found by Newton's method — and the linear stability about it:
//! the eigenvalues of the Jacobian and the linear critical speed (paper §1 and refs. [22–25]:
//! the eigenvalue analysis that the nonlinear analysis extends).

use crate::motion::{linearised_matrix, HeldInputs};
use crate::solve::linear::eigenvalues;
use crate::solve::newton::{self, NewtonSettings};
use crate::solve::rk4;
use crate::vehicle::model::{Inputs, ModelFailure, NormalForceStart, VehicleModel};
use crate::vehicle::state::{State, DYNAMIC_STATE_COUNT, POSITION_COUNT, STATE_COUNT};
use nalgebra::Complex;
use std::fmt;

/// Number of unknowns of the equilibrium: the 23 positions and the 6 series points.
const UNKNOWNS: usize = POSITION_COUNT + (DYNAMIC_STATE_COUNT - 2 * POSITION_COUNT);

/// Why an equilibrium or an eigenvalue analysis failed.
#[derive(Debug, Clone, PartialEq)]
pub enum EquilibriumError {
    /// The equations could not be evaluated near the equilibrium.
    Model(ModelFailure),
    /// Newton's method failed.
    Newton(String),
}

impl fmt::Display for EquilibriumError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EquilibriumError::Model(failure) => write!(f, "quasi-static equilibrium: {failure}"),
            EquilibriumError::Newton(message) => write!(f, "quasi-static equilibrium: {message}"),
        }
    }
}

impl std::error::Error for EquilibriumError {}

/// Builds the full state from the equilibrium unknowns (rates zero).
fn state_from_unknowns(unknowns: &[f64], distance: f64) -> State {
    let mut state = [0.0; STATE_COUNT];
    state[..POSITION_COUNT].copy_from_slice(&unknowns[..POSITION_COUNT]);
    state[2 * POSITION_COUNT..DYNAMIC_STATE_COUNT].copy_from_slice(&unknowns[POSITION_COUNT..]);
    state[DYNAMIC_STATE_COUNT] = distance;
    state
}

/// The quasi-static equilibrium state at `inputs` (steady speed, no speed change), with the
/// vehicle at track position `distance` (m; irrelevant on a uniform curve). Starts Newton's
/// method from `guess` (e.g. the zero state or the equilibrium at a nearby speed).
pub fn quasi_static_state(
    model: &VehicleModel,
    inputs: &Inputs,
    distance: f64,
    guess: &State,
) -> Result<State, EquilibriumError> {
    let steady = Inputs {
        speed_rate: 0.0,
        ..*inputs
    };
    let residual = |unknowns: &[f64], out: &mut [f64]| -> Result<(), ModelFailure> {
        let state = state_from_unknowns(unknowns, distance);
        let mut derivatives = [0.0; STATE_COUNT];
        model.derivatives(0.0, &state, &steady, &mut derivatives)?;
        out[..POSITION_COUNT].copy_from_slice(&derivatives[POSITION_COUNT..2 * POSITION_COUNT]);
        out[POSITION_COUNT..]
            .copy_from_slice(&derivatives[2 * POSITION_COUNT..DYNAMIC_STATE_COUNT]);
        Ok(())
    };
    let mut start = [0.0; UNKNOWNS];
    start[..POSITION_COUNT].copy_from_slice(&guess[..POSITION_COUNT]);
    start[POSITION_COUNT..].copy_from_slice(&guess[2 * POSITION_COUNT..DYNAMIC_STATE_COUNT]);
    let settings = NewtonSettings {
        perturbation: 1e-8,
        ..NewtonSettings::default()
    };
    let solution = newton::solve(residual, &start, &settings).map_err(|e| match e {
        newton::NewtonError::Residual(failure) => EquilibriumError::Model(failure),
        other => EquilibriumError::Newton(other.to_string()),
    })?;
    Ok(state_from_unknowns(&solution.unknowns, distance))
}

/// A mode of the linearised motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// The eigenvalue λ = σ + iω, 1/s.
    pub eigenvalue: Complex<f64>,
}

impl Mode {
    /// Damped natural frequency |ω|/(2π), Hz.
    pub fn frequency(&self) -> f64 {
        self.eigenvalue.im.abs() / (2.0 * std::f64::consts::PI)
    }

    /// Damping ratio −σ/|λ| (negative: unstable).
    pub fn damping_ratio(&self) -> f64 {
        -self.eigenvalue.re / self.eigenvalue.norm()
    }
}

/// The eigenvalues of the 52 dynamic states linearised about `equilibrium` (central
/// differences), sorted by decreasing real part.
pub fn linear_modes(
    model: &VehicleModel,
    inputs: &Inputs,
    equilibrium: &State,
) -> Result<Vec<Mode>, EquilibriumError> {
    let matrix = linearised_matrix(model, inputs, equilibrium).map_err(EquilibriumError::Model)?;
    Ok(eigenvalues(&matrix)
        .into_iter()
        .map(|eigenvalue| Mode { eigenvalue })
        .collect())
}

/// The least-damped oscillatory mode (frequency above `min_frequency` Hz), the candidate
/// hunting mode.
pub fn least_damped_oscillation(modes: &[Mode], min_frequency: f64) -> Option<Mode> {
    modes
        .iter()
        .filter(|m| m.frequency() > min_frequency)
        .max_by(|a, b| a.eigenvalue.re.total_cmp(&b.eigenvalue.re))
        .copied()
}

/// Seconds the vehicle is run from the zero state when Newton's method does not reach the
/// quasi-static state from there (the dampers settle every mode of the default vehicle to
/// below 1e-3 within 10 s).
const SETTLING_TIME: f64 = 10.0;

/// A start for Newton's method at `speed`: the quasi-static state itself if Newton converges
/// from the zero state, else the state the vehicle settles to after [`SETTLING_TIME`] s at that speed from rest (RK4 at
/// 1 ms); the zero state again if that run fails, so that Newton's own error is reported.
fn starting_guess(model: &VehicleModel, crosswind: f64, speed: f64) -> State {
    let inputs = Inputs::steady(speed, crosswind);
    let zero = [0.0; STATE_COUNT];
    if let Ok(equilibrium) = quasi_static_state(model, &inputs, 0.0, &zero) {
        return equilibrium;
    }
    let system = HeldInputs { model, inputs };
    let mut settled = zero;
    let mut start = NormalForceStart::default();
    match rk4::integrate(
        &system,
        0.0,
        &mut settled,
        SETTLING_TIME,
        1e-3,
        &mut start,
        |_, _| {},
    ) {
        Ok(()) => {
            settled[DYNAMIC_STATE_COUNT] = 0.0;
            settled
        }
        Err(_) => zero,
    }
}

/// How often [`continued_quasi_static_state`] may halve a speed step whose Newton solve fails.
const CONTINUATION_HALVINGS: u32 = 4;

/// The quasi-static state at speed `to` (m/s, steady, with `crosswind`), continued from the
/// state `from.1` at speed `from.0`: Newton's method from that state, and where it fails, the
/// step is halved (up to `halvings` times) and continued through the intermediate speed
/// (natural-parameter continuation; Allgower & Georg, *Introduction to Numerical Continuation
/// Methods*, 2003, ch. 2).
pub fn continued_quasi_static_state(
    model: &VehicleModel,
    crosswind: f64,
    from: (f64, &State),
    to: f64,
    halvings: u32,
) -> Result<State, EquilibriumError> {
    let inputs = Inputs::steady(to, crosswind);
    match quasi_static_state(model, &inputs, 0.0, from.1) {
        Err(EquilibriumError::Newton(_)) if halvings > 0 && (to - from.0).abs() > 1e-3 => {
            let middle = 0.5 * (from.0 + to);
            let halfway =
                continued_quasi_static_state(model, crosswind, from, middle, halvings - 1)?;
            continued_quasi_static_state(model, crosswind, (middle, &halfway), to, halvings - 1)
        }
        result => result,
    }
}

/// The quasi-static state at `speed` (m/s), continued along the speed from `start` (m/s) in
/// steps of at most `step` as the linear critical speed's scan does (starting guess, then
/// [`continued_quasi_static_state`]).
pub fn quasi_static_state_along(
    model: &VehicleModel,
    crosswind: f64,
    start: f64,
    speed: f64,
    step: f64,
) -> Result<State, EquilibriumError> {
    let mut current = (start, starting_guess(model, crosswind, start));
    loop {
        let next = if speed > current.0 {
            (current.0 + step).min(speed)
        } else {
            speed
        };
        let state = continued_quasi_static_state(
            model,
            crosswind,
            (current.0, &current.1),
            next,
            CONTINUATION_HALVINGS,
        )?;
        if next == speed {
            return Ok(state);
        }
        current = (next, state);
    }
}

/// The linear critical speed: the lowest speed in `[low, high]` (m/s) at which the
/// least-damped oscillatory mode (frequency above `min_frequency` Hz) of the motion linearised
/// about the quasi-static state reaches zero damping, found by a scan in steps of `scan_step`
/// and bisection to `tolerance` (m/s). `None` when every speed in the range is stable.
pub fn linear_critical_speed(
    model: &VehicleModel,
    crosswind: f64,
    (low, high): (f64, f64),
    scan_step: f64,
    tolerance: f64,
    min_frequency: f64,
) -> Result<Option<(f64, Mode)>, EquilibriumError> {
    let mut guess = (low, starting_guess(model, crosswind, low));
    let growth = |speed: f64, guess: &mut (f64, State)| -> Result<(f64, Mode), EquilibriumError> {
        let inputs = Inputs::steady(speed, crosswind);
        let equilibrium = continued_quasi_static_state(
            model,
            crosswind,
            (guess.0, &guess.1),
            speed,
            CONTINUATION_HALVINGS,
        )?;
        *guess = (speed, equilibrium);
        let modes = linear_modes(model, &inputs, &equilibrium)?;
        let mode = least_damped_oscillation(&modes, min_frequency).ok_or_else(|| {
            EquilibriumError::Newton(format!(
                "no oscillatory mode above {min_frequency} Hz at {:.1} km/h",
                speed * 3.6
            ))
        })?;
        Ok((mode.eigenvalue.re, mode))
    };
    let (mut below, first) = (low, growth(low, &mut guess)?);
    if first.0 >= 0.0 {
        return Ok(Some((low, first.1)));
    }
    let mut speed = low;
    while speed < high {
        let next = (speed + scan_step).min(high);
        let (re, mode) = growth(next, &mut guess)?;
        if re >= 0.0 {
            let (mut a, mut b, mut at_b) = (below, next, mode);
            let mut guess_a = guess;
            while b - a > tolerance {
                let m = 0.5 * (a + b);
                let (re_m, mode_m) = growth(m, &mut guess_a)?;
                if re_m >= 0.0 {
                    b = m;
                    at_b = mode_m;
                } else {
                    a = m;
                }
            }
            return Ok(Some((b, at_b)));
        }
        below = next;
        speed = next;
    }
    Ok(None)
}
