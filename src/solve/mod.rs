//! Solvers for the vehicle equations: fixed-step classical Runge–Kutta (the paper's method),
//! the error-controlled Dormand–Prince 5(4) pair, Newton's method for the quasi-static
//! equilibrium, and the Jacobian and its eigenvalues for linear stability.
//!
//! Everything here is generic over an [`OdeSystem`] of fixed dimension `N`; nothing knows of
//! the railway.

pub mod dopri;
pub mod linear;
pub mod newton;
pub mod rk4;

/// Test systems shared by the integrators' unit tests.
#[cfg(test)]
pub(crate) mod test_systems {
    use super::OdeSystem;

    /// The harmonic oscillator ẍ = −x as a first-order system (period 2π).
    pub(crate) struct Oscillator;

    impl OdeSystem<2> for Oscillator {
        type Error = ();
        type Start = ();
        fn derivatives(
            &self,
            _t: f64,
            x: &[f64; 2],
            _start: &mut (),
            d: &mut [f64; 2],
        ) -> Result<(), ()> {
            *d = [x[1], -x[0]];
            Ok(())
        }
    }

    /// ẋ = −x, whose start counts the evaluations that succeeded; an evaluation at
    /// t ≥ `fails_from` fails.
    pub(crate) struct CountingDecay {
        pub(crate) fails_from: f64,
    }

    impl OdeSystem<1> for CountingDecay {
        type Error = ();
        type Start = u64;
        fn derivatives(
            &self,
            t: f64,
            x: &[f64; 1],
            evaluations: &mut u64,
            d: &mut [f64; 1],
        ) -> Result<(), ()> {
            if t >= self.fails_from {
                return Err(());
            }
            *evaluations += 1;
            *d = [-x[0]];
            Ok(())
        }
    }
}

/// A first-order system `ẋ = f(t, x)` of dimension `N` whose evaluation may fail (for the
/// vehicle: a wheelset leaving the contact table).
///
/// An evaluation may solve an inner iteration (the vehicle's normal forces) whose result is
/// fixed by (t, x) to within that iteration's tolerance; its start is an explicit argument,
/// [`OdeSystem::Start`], which the integrators hand from one evaluation to the next, so that
/// the evaluation stays a pure function of its arguments and an integration a pure function
/// of its initial state and start.
pub trait OdeSystem<const N: usize> {
    /// The failure of one evaluation.
    type Error;

    /// The start of the evaluation's inner iteration, as one evaluation leaves it for the
    /// next; `Default` is the start of a system evaluated for the first time, `()` for a
    /// system without an inner iteration.
    type Start: Copy + Default;

    /// Writes `f(t, x)` into `derivative`, with the inner iteration started from `start`; on
    /// success `start` becomes the start for the next evaluation (on failure it is left as
    /// it was).
    fn derivatives(
        &self,
        t: f64,
        x: &[f64; N],
        start: &mut Self::Start,
        derivative: &mut [f64; N],
    ) -> Result<(), Self::Error>;
}

/// Why an integration stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError<E> {
    /// The system's evaluation failed at time `time`; the state of the last completed step is
    /// kept by the caller.
    System {
        /// Time of the failing evaluation, s.
        time: f64,
        /// The system's reason.
        error: E,
    },
    /// A derivative or a new state was NaN or infinite at time `time`.
    NotFinite {
        /// Time of the step that produced it, s.
        time: f64,
    },
    /// The adaptive step size fell below the smallest allowed step at time `time`.
    StepSizeUnderflow {
        /// Time at which the step size collapsed, s.
        time: f64,
        /// The rejected step size, s.
        step: f64,
    },
    /// The adaptive integrator used its whole budget of steps (accepted and rejected) before
    /// reaching the end time.
    TooManySteps {
        /// Time reached, s.
        time: f64,
        /// Steps tried.
        steps: u64,
    },
    /// A step size or tolerance is not positive and finite.
    InvalidSetting(String),
}

impl<E: std::fmt::Display> std::fmt::Display for IntegrationError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::System { time, error } => write!(f, "at t = {time:.6} s: {error}"),
            IntegrationError::NotFinite { time } => {
                write!(f, "at t = {time:.6} s: the state became NaN or infinite")
            }
            IntegrationError::StepSizeUnderflow { time, step } => write!(
                f,
                "at t = {time:.6} s: the adaptive step size fell to {step:.3e} s"
            ),
            IntegrationError::TooManySteps { time, steps } => write!(
                f,
                "at t = {time:.6} s: the adaptive integrator used its {steps} steps for one advance"
            ),
            IntegrationError::InvalidSetting(message) => f.write_str(message),
        }
    }
}

impl<E: std::fmt::Debug + std::fmt::Display> std::error::Error for IntegrationError<E> {}

/// Evaluates the system from `start` and checks that the derivative is finite.
#[inline]
pub(crate) fn evaluate<S: OdeSystem<N>, const N: usize>(
    system: &S,
    t: f64,
    x: &[f64; N],
    start: &mut S::Start,
    out: &mut [f64; N],
) -> Result<(), IntegrationError<S::Error>> {
    system
        .derivatives(t, x, start, out)
        .map_err(|error| IntegrationError::System { time: t, error })?;
    if all_finite(out) {
        Ok(())
    } else {
        Err(IntegrationError::NotFinite { time: t })
    }
}

/// Whether every value is finite. Without an early exit, so that the compiler tests the values
/// side by side in vector registers (`Iterator::all` tests one value per branch).
#[inline]
pub(crate) fn all_finite<const N: usize>(values: &[f64; N]) -> bool {
    values.iter().fold(true, |finite, v| finite & v.is_finite())
}

/// `x + h·Σ b_i·k_i` for the stages `k`.
#[inline]
pub(crate) fn combine<const N: usize>(
    x: &[f64; N],
    h: f64,
    terms: &[(f64, &[f64; N])],
) -> [f64; N] {
    let mut out = *x;
    for (weight, k) in terms {
        if *weight != 0.0 {
            let w = h * weight;
            for i in 0..N {
                out[i] += w * k[i];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every position and every kind of non-finite value is found.
    #[test]
    fn all_finite_finds_any_nan_or_infinity() {
        let finite = [
            1.0,
            -2.5e300,
            0.0,
            -0.0,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
        ];
        assert!(all_finite(&finite));
        for position in 0..finite.len() {
            for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut values = finite;
                values[position] = bad;
                assert!(!all_finite(&values), "{bad} at {position}");
            }
        }
    }
}
