//! The vehicle's equations of motion as the solvers see them: an [`OdeSystem`] with the inputs
//! held over the integration ([`HeldInputs`], the paper's Eqs. (A1)–(A9) at constant speed and
//! wind), and their Jacobian at a state ([`linearised_matrix`]), the linearisation of the
//! eigenvalue analysis (paper §1). Below the simulation and the analysis, which both use it.
//! The integrations start each evaluation's normal-force iteration where the previous one
//! ended ([`NormalForceStart`]); the Jacobian starts every evaluation from the static load, so
//! that its finite differences see a function of the state alone.

use crate::solve::linear::jacobian;
use crate::solve::OdeSystem;
use crate::vehicle::model::{InputRates, Inputs, ModelFailure, NormalForceStart, VehicleModel};
use crate::vehicle::state::{State, DYNAMIC_STATE_COUNT, STATE_COUNT};
use nalgebra::DMatrix;

/// The equations of motion with inputs held constant, as an [`OdeSystem`].
pub struct HeldInputs<'a> {
    /// The model.
    pub model: &'a VehicleModel,
    /// The held inputs.
    pub inputs: Inputs,
}

impl OdeSystem<STATE_COUNT> for HeldInputs<'_> {
    type Error = ModelFailure;
    type Start = NormalForceStart;

    #[inline]
    fn derivatives(
        &self,
        t: f64,
        x: &State,
        start: &mut NormalForceStart,
        dx: &mut State,
    ) -> Result<(), ModelFailure> {
        self.model.derivatives_from(t, x, &self.inputs, start, dx)
    }
}

/// The equations of motion with inputs that change linearly from `start`, as an
/// [`OdeSystem`]: at time t the inputs are `inputs` moved by `rates` over t − `start`.
pub struct RampedInputs<'a> {
    /// The model.
    pub model: &'a VehicleModel,
    /// The inputs at `start`.
    pub inputs: Inputs,
    /// Their rates.
    pub rates: InputRates,
    /// When the inputs had their values, s.
    pub start: f64,
}

impl OdeSystem<STATE_COUNT> for RampedInputs<'_> {
    type Error = ModelFailure;
    type Start = NormalForceStart;

    #[inline]
    fn derivatives(
        &self,
        t: f64,
        x: &State,
        start: &mut NormalForceStart,
        dx: &mut State,
    ) -> Result<(), ModelFailure> {
        let inputs = self.rates.inputs_after(&self.inputs, t - self.start);
        self.model.derivatives_from(t, x, &inputs, start, dx)
    }
}

/// The Jacobian of the 52 dynamic states' derivatives at `equilibrium` (central differences),
/// with the inputs held steady.
pub fn linearised_matrix(
    model: &VehicleModel,
    inputs: &Inputs,
    equilibrium: &State,
) -> Result<DMatrix<f64>, ModelFailure> {
    let steady = Inputs {
        speed_rate: 0.0,
        ..*inputs
    };
    let distance = equilibrium[DYNAMIC_STATE_COUNT];
    let f = |x: &[f64], out: &mut [f64]| -> Result<(), ModelFailure> {
        let mut state = [0.0; STATE_COUNT];
        state[..DYNAMIC_STATE_COUNT].copy_from_slice(x);
        state[DYNAMIC_STATE_COUNT] = distance;
        let mut derivatives = [0.0; STATE_COUNT];
        model.derivatives(0.0, &state, &steady, &mut derivatives)?;
        out.copy_from_slice(&derivatives[..DYNAMIC_STATE_COUNT]);
        Ok(())
    };
    jacobian(f, &equilibrium[..DYNAMIC_STATE_COUNT], 1e-8)
}
