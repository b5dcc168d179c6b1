//! The Dormand–Prince 5(4) embedded Runge–Kutta pair with step-size control (Dormand & Prince,
//! J. Comput. Appl. Math. 6 (1980) 19–26; controller and error norm after Hairer, Nørsett &
//! Wanner, *Solving Ordinary Differential Equations I*, 1993, §II.4, with the PI step
//! stabilisation of §IV.2).

use super::{combine, evaluate, IntegrationError, OdeSystem};
use crate::parameter_table::{check_record, real, Range, Real};
use serde::{Deserialize, Serialize};

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [0.2];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A6: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
/// Fifth-order weights (also the last stage's coefficients: first same as last).
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// Difference between the fifth- and fourth-order weights (seven stages).
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Tolerances and limits of the adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Tolerances {
    /// Relative tolerance per component (`relative_tolerance`, the FMU's name, is read too).
    #[serde(alias = "relative_tolerance")]
    pub relative: f64,
    /// Absolute tolerance per component (in the state's units: m, rad, m/s, rad/s;
    /// `absolute_tolerance`, the FMU's name, is read too).
    #[serde(alias = "absolute_tolerance")]
    pub absolute: f64,
    /// Largest step, s.
    pub max_step: f64,
    /// Smallest step before the integration gives up, s.
    pub min_step: f64,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            relative: 1e-6,
            absolute: 1e-9,
            max_step: 0.01,
            min_step: 1e-9,
        }
    }
}

/// Range of the relative tolerance: below 1e-12 the error estimate is dominated by the
/// rounding of f64 arithmetic (unit round-off 1.1e-16 times the sums of a step) and the step
/// collapses; above 0.1 the error control no longer controls anything.
pub const RELATIVE_TOLERANCE_RANGE: (f64, f64) = (1e-12, 0.1);
/// Range of the absolute tolerance, in the states' SI units (m, rad, m/s, rad/s): 1e-15 is far
/// below any motion the model resolves; above 0.1 (100 mm, 0.1 rad) nothing is controlled.
pub const ABSOLUTE_TOLERANCE_RANGE: (f64, f64) = (1e-15, 0.1);
/// Range of the smallest and largest step, s: 1e-12 s is a million times below the period of the
/// fastest mode of the vehicle (~1e-4 s at 1 kHz), and a step beyond 1 s skips every mode.
pub const STEP_RANGE: (f64, f64) = (1e-12, 1.0);

impl Tolerances {
    /// Checks that every setting is within its range ([`TOLERANCE_PARAMETERS`]) and that the
    /// smallest step is below the largest; the message names the setting.
    pub fn validate(&self) -> Result<(), String> {
        check_record(TOLERANCE_PARAMETERS, self)
            .map_err(|e| format!("adaptive integrator: {e}"))?;
        if self.min_step >= self.max_step {
            return Err(format!(
                "adaptive integrator min_step {} s must be smaller than max_step {} s",
                self.min_step, self.max_step
            ));
        }
        Ok(())
    }
}

const STEP: Range = Range::between(STEP_RANGE.0, STEP_RANGE.1, "a step of the adaptive method");

/// The declaration of the adaptive method's settings (the FMU's `integrator.*`; in a
/// parameter file `integrator.tolerances.*`, where the FMU's names are read too).
pub const TOLERANCE_PARAMETERS: &[Real<Tolerances>] = &[
    real!(
        Tolerances,
        "integrator.relative_tolerance",
        One,
        Range::between(
            RELATIVE_TOLERANCE_RANGE.0,
            RELATIVE_TOLERANCE_RANGE.1,
            "above rounding, below a meaningless error"
        ),
        "relative tolerance per state of the adaptive method",
        relative
    ),
    real!(
        Tolerances,
        "integrator.absolute_tolerance",
        One,
        Range::between(
            ABSOLUTE_TOLERANCE_RANGE.0,
            ABSOLUTE_TOLERANCE_RANGE.1,
            "above rounding, below a meaningless error"
        ),
        "absolute tolerance per state of the adaptive method, a number applied in each state's \
         SI unit (m, rad, m/s, rad/s): unit 1 because one value serves states of four units",
        absolute
    ),
    real!(
        Tolerances,
        "integrator.max_step",
        Second,
        STEP,
        "largest step of the adaptive method",
        max_step
    ),
    real!(
        Tolerances,
        "integrator.min_step",
        Second,
        STEP,
        "smallest step of the adaptive method before a step is discarded",
        min_step
    ),
];

/// The adaptive integrator's memory between calls: the step size it will try next and the
/// previous error for the PI controller. It is part of a simulation's state (saving and
/// restoring it reproduces a continuation exactly).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// Step size to try next, s (0: choose one at the first step).
    pub next_step: f64,
    /// Error norm of the last accepted step.
    pub previous_error: f64,
}

impl Default for Controller {
    fn default() -> Self {
        Controller {
            next_step: 0.0,
            previous_error: 1e-4,
        }
    }
}

/// Statistics of an integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Statistics {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
}

/// Integrates `x` over `span` (from its start to exactly its end) in at most `max_steps` steps
/// (accepted and rejected), calling `observe(t, x)` after every accepted step. The system's
/// inner iteration starts from `start`, which each evaluation hands to the next; a rejected
/// step's evaluations are discarded with it. On failure `x` holds the state of the last
/// accepted step and `start` the start that step left.
// The system and its settings, the two memories a continuation carries (the controller's and
// the system's start), the state, the span, the budget and the observer: each is needed.
#[allow(clippy::too_many_arguments)]
pub fn integrate<S: OdeSystem<N>, const N: usize>(
    system: &S,
    tolerances: &Tolerances,
    controller: &mut Controller,
    start: &mut S::Start,
    x: &mut [f64; N],
    span: std::ops::Range<f64>,
    max_steps: u64,
    mut observe: impl FnMut(f64, &[f64; N]),
) -> Result<Statistics, IntegrationError<S::Error>> {
    let (t0, t1) = (span.start, span.end);
    tolerances
        .validate()
        .map_err(IntegrationError::InvalidSetting)?;
    if t1.is_nan() || t0.is_nan() || t1 < t0 {
        return Err(IntegrationError::InvalidSetting(format!(
            "the end time {t1} s lies before the start time {t0} s"
        )));
    }
    let mut stats = Statistics::default();
    let mut t = t0;
    // The stage derivatives, kept over the steps: k[0] is the derivative at (t, x), carried
    // over from the last stage of the previous accepted step (first same as last).
    let mut k = [[0.0; N]; 7];
    evaluate(system, t, x, start, &mut k[0])?;
    let mut h = if controller.next_step > 0.0 {
        controller.next_step
    } else {
        initial_step(tolerances, x, &k[0])
    };
    while t < t1 {
        let attempts = stats.accepted + stats.rejected;
        if attempts >= max_steps {
            return Err(IntegrationError::TooManySteps {
                time: t,
                steps: attempts,
            });
        }
        h = h.clamp(tolerances.min_step, tolerances.max_step);
        let last = t + h >= t1 - 1e-12 * t1.abs().max(1.0);
        let step = if last { t1 - t } else { h };
        let mut carried = *start;
        evaluate(
            system,
            t + C[1] * step,
            &combine(x, step, &[(A2[0], &k[0])]),
            &mut carried,
            &mut k[1],
        )?;
        let stage = |k: &[[f64; N]; 7], a: &[f64]| {
            let mut out = *x;
            for (weight, stage) in a.iter().zip(k.iter()) {
                if *weight != 0.0 {
                    for i in 0..N {
                        out[i] += step * weight * stage[i];
                    }
                }
            }
            out
        };
        let s3 = stage(&k, &A3);
        evaluate(system, t + C[2] * step, &s3, &mut carried, &mut k[2])?;
        let s4 = stage(&k, &A4);
        evaluate(system, t + C[3] * step, &s4, &mut carried, &mut k[3])?;
        let s5 = stage(&k, &A5);
        evaluate(system, t + C[4] * step, &s5, &mut carried, &mut k[4])?;
        let s6 = stage(&k, &A6);
        evaluate(system, t + C[5] * step, &s6, &mut carried, &mut k[5])?;
        let next = stage(&k, &B);
        evaluate(system, t + step, &next, &mut carried, &mut k[6])?;
        let mut sum = 0.0;
        for i in 0..N {
            let mut e = 0.0;
            for (j, w) in E.iter().enumerate() {
                e += w * k[j][i];
            }
            let scale = tolerances.absolute + tolerances.relative * x[i].abs().max(next[i].abs());
            sum += (step * e / scale).powi(2);
        }
        let error = (sum / N as f64).sqrt();
        if error <= 1.0 {
            // PI controller (Hairer & Wanner §IV.2: exponents 0.7/5 and 0.4/5).
            let factor = if error == 0.0 {
                5.0
            } else {
                (0.9 * error.powf(-0.14) * controller.previous_error.powf(0.08)).clamp(0.2, 5.0)
            };
            controller.previous_error = error.max(1e-4);
            t = if last { t1 } else { t + step };
            *x = next;
            *start = carried;
            k[0] = k[6];
            stats.accepted += 1;
            observe(t, x);
            if !last || step >= h {
                h = step * factor;
            }
        } else {
            stats.rejected += 1;
            h = step * (0.9 * error.powf(-0.2)).max(0.2);
            if h < tolerances.min_step {
                return Err(IntegrationError::StepSizeUnderflow { time: t, step: h });
            }
        }
    }
    controller.next_step = h.clamp(tolerances.min_step, tolerances.max_step);
    Ok(stats)
}

/// A first step from the size of the derivative (Hairer, Nørsett & Wanner §II.4, simplified).
fn initial_step<const N: usize>(tolerances: &Tolerances, x: &[f64; N], dx: &[f64; N]) -> f64 {
    let mut d0 = 0.0;
    let mut d1 = 0.0;
    for i in 0..N {
        let scale = tolerances.absolute + tolerances.relative * x[i].abs();
        d0 += (x[i] / scale).powi(2);
        d1 += (dx[i] / scale).powi(2);
    }
    let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
    let h = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h.clamp(tolerances.min_step, tolerances.max_step)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::test_systems::{CountingDecay, Oscillator};

    fn solve(tolerance: f64) -> (f64, Statistics) {
        let tolerances = Tolerances {
            relative: tolerance,
            absolute: tolerance,
            max_step: 1.0,
            ..Tolerances::default()
        };
        let mut x = [1.0, 0.0];
        let mut controller = Controller::default();
        let end = 10.0;
        let stats = integrate(
            &Oscillator,
            &tolerances,
            &mut controller,
            &mut (),
            &mut x,
            0.0..end,
            u64::MAX,
            |_, _| {},
        )
        .unwrap();
        (
            ((x[0] - end.cos()).powi(2) + (x[1] + end.sin()).powi(2)).sqrt(),
            stats,
        )
    }

    #[test]
    fn the_error_follows_the_tolerance() {
        let (loose, a) = solve(1e-5);
        let (tight, b) = solve(1e-9);
        assert!(loose < 1e-3 && tight < 1e-7, "errors {loose} {tight}");
        assert!(tight < loose / 100.0);
        assert!(b.accepted > a.accepted);
    }

    #[test]
    fn stops_exactly_at_the_end_and_resumes_identically() {
        let tolerances = Tolerances::default();
        let mut one = [1.0, 0.0];
        let mut c1 = Controller::default();
        integrate(
            &Oscillator,
            &tolerances,
            &mut c1,
            &mut (),
            &mut one,
            0.0..2.0,
            u64::MAX,
            |_, _| {},
        )
        .unwrap();
        let mut c2 = c1;
        let mut two = one;
        let mut last = 0.0;
        integrate(
            &Oscillator,
            &tolerances,
            &mut c1,
            &mut (),
            &mut one,
            2.0..3.0,
            u64::MAX,
            |t, _| last = t,
        )
        .unwrap();
        assert_eq!(last, 3.0);
        integrate(
            &Oscillator,
            &tolerances,
            &mut c2,
            &mut (),
            &mut two,
            2.0..3.0,
            u64::MAX,
            |_, _| {},
        )
        .unwrap();
        assert_eq!(
            one, two,
            "same state and controller give the same continuation"
        );
    }

    /// Every evaluation of an accepted step hands the start on (seven for the first step, six
    /// for each further one, the seventh reused); a rejected step's evaluations are discarded,
    /// and so are those of the step that fails.
    #[test]
    fn the_start_passes_through_the_accepted_steps_only() {
        let tolerances = Tolerances {
            relative: 1e-8,
            absolute: 1e-8,
            max_step: 1.0,
            ..Tolerances::default()
        };
        // A first step of 1 s is far too long for the tolerance: rejected.
        let too_long = Controller {
            next_step: 1.0,
            ..Controller::default()
        };
        let (mut x, mut evaluations, mut controller) = ([1.0], 0, too_long);
        let system = CountingDecay {
            fails_from: f64::INFINITY,
        };
        let stats = integrate(
            &system,
            &tolerances,
            &mut controller,
            &mut evaluations,
            &mut x,
            0.0..5.0,
            u64::MAX,
            |_, _| {},
        )
        .unwrap();
        assert!(stats.rejected > 0, "{stats:?}");
        assert_eq!(evaluations, 1 + 6 * stats.accepted);
        let (mut x, mut evaluations, mut controller) = ([1.0], 0, too_long);
        let mut accepted = 0;
        let result = integrate(
            &CountingDecay { fails_from: 2.5 },
            &tolerances,
            &mut controller,
            &mut evaluations,
            &mut x,
            0.0..5.0,
            u64::MAX,
            |_, _| accepted += 1,
        );
        assert!(
            matches!(result, Err(IntegrationError::System { .. })),
            "{result:?}"
        );
        assert_eq!(evaluations, 1 + 6 * accepted);
    }

    #[test]
    fn rejects_bad_tolerances() {
        let bad = Tolerances {
            relative: -1.0,
            ..Tolerances::default()
        };
        let mut x = [1.0, 0.0];
        let mut c = Controller::default();
        assert!(integrate(
            &Oscillator,
            &bad,
            &mut c,
            &mut (),
            &mut x,
            0.0..1.0,
            u64::MAX,
            |_, _| {}
        )
        .is_err());
    }

    #[test]
    fn stops_when_the_step_budget_is_used() {
        let mut x = [1.0, 0.0];
        let mut c = Controller::default();
        let tolerances = Tolerances::default();
        let error = integrate(
            &Oscillator,
            &tolerances,
            &mut c,
            &mut (),
            &mut x,
            0.0..100.0,
            10,
            |_, _| {},
        )
        .unwrap_err();
        assert!(
            matches!(error, IntegrationError::TooManySteps { steps: 10, time } if time > 0.0 && time < 100.0),
            "{error:?}"
        );
    }
}
