//! The classical fourth-order Runge–Kutta method with a fixed step (the paper's integrator,
//! §3; Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 1993, §II.1).

use super::{all_finite, combine, evaluate, IntegrationError, OdeSystem};
use nalgebra::Complex;

/// One classical Runge–Kutta step of size `h` from `(t, x)`, the system's inner iteration
/// started from `start` and handed from stage to stage; `start` is updated only if the step
/// succeeds.
#[inline]
pub fn step<S: OdeSystem<N>, const N: usize>(
    system: &S,
    t: f64,
    x: &[f64; N],
    h: f64,
    start: &mut S::Start,
) -> Result<[f64; N], IntegrationError<S::Error>> {
    let mut k1 = [0.0; N];
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let mut carried = *start;
    evaluate(system, t, x, &mut carried, &mut k1)?;
    evaluate(
        system,
        t + 0.5 * h,
        &combine(x, 0.5 * h, &[(1.0, &k1)]),
        &mut carried,
        &mut k2,
    )?;
    evaluate(
        system,
        t + 0.5 * h,
        &combine(x, 0.5 * h, &[(1.0, &k2)]),
        &mut carried,
        &mut k3,
    )?;
    evaluate(
        system,
        t + h,
        &combine(x, h, &[(1.0, &k3)]),
        &mut carried,
        &mut k4,
    )?;
    let next = combine(
        x,
        h / 6.0,
        &[(1.0, &k1), (2.0, &k2), (2.0, &k3), (1.0, &k4)],
    );
    if all_finite(&next) {
        *start = carried;
        Ok(next)
    } else {
        Err(IntegrationError::NotFinite { time: t + h })
    }
}

/// Integrates from `t0` to exactly `t1` with steps of `h`; the last step is shortened so that
/// it lands on `t1` (steps within 1e-9·h of a whole number of steps are not split). The
/// system's inner iteration starts from `start`, which each evaluation hands to the next.
/// Calls `observe(t, x)` after every step. On failure `x` holds the last completed step and
/// `start` the start that step left.
pub fn integrate<S: OdeSystem<N>, const N: usize>(
    system: &S,
    t0: f64,
    x: &mut [f64; N],
    t1: f64,
    h: f64,
    start: &mut S::Start,
    mut observe: impl FnMut(f64, &[f64; N]),
) -> Result<(), IntegrationError<S::Error>> {
    if !(h.is_finite() && h > 0.0) {
        return Err(IntegrationError::InvalidSetting(format!(
            "the Runge–Kutta step must be positive and finite, got {h} s"
        )));
    }
    if t1.is_nan() || t0.is_nan() || t1 < t0 {
        return Err(IntegrationError::InvalidSetting(format!(
            "the end time {t1} s lies before the start time {t0} s"
        )));
    }
    let steps = ((t1 - t0) / h - 1e-9).ceil().max(0.0) as u64;
    let mut t = t0;
    for k in 1..=steps {
        let target = if k == steps { t1 } else { t0 + k as f64 * h };
        *x = step(system, t, x, target - t, start)?;
        t = target;
        observe(t, x);
    }
    Ok(())
}

/// The RK4 amplification factor `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24` of the linear test
/// equation x' = λx at z = hλ (Hairer & Wanner, *Solving ODEs II*, 1996, §IV.2).
fn amplification(z: Complex<f64>) -> f64 {
    (1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))).norm()
}

/// A step outside the RK4 stability region for a decaying mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instability {
    /// The decaying eigenvalue (Re λ < 0) amplified most by the step, 1/s.
    pub eigenvalue: Complex<f64>,
    /// The largest step at which every decaying eigenvalue has |R(hλ)| ≤ 1, times 0.9, s.
    pub stable_step: f64,
}

/// Whether the step `h` amplifies a decaying mode (Re λ < 0, |R(hλ)| > 1) among `eigenvalues`;
/// growing modes (Re λ ≥ 0) are physical and never counted. The stable step is found per
/// eigenvalue by bisection along the ray hλ from 0 (inside the region) to |hλ| = 3 (outside:
/// the region lies within |z| < 2.9).
pub fn instability(eigenvalues: &[Complex<f64>], h: f64) -> Option<Instability> {
    let decaying = eigenvalues.iter().filter(|l| l.re < 0.0 && l.norm() > 0.0);
    let worst = decaying
        .clone()
        .map(|&l| (l, amplification(l * h)))
        .filter(|(_, r)| *r > 1.0 + 1e-12)
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    let limit = |l: Complex<f64>| {
        let (mut inside, mut outside) = (0.0, 3.0 / l.norm());
        for _ in 0..60 {
            let mid = 0.5 * (inside + outside);
            if amplification(l * mid) <= 1.0 {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        inside
    };
    let stable = decaying.map(|&l| limit(l)).fold(f64::INFINITY, f64::min);
    Some(Instability {
        eigenvalue: worst.0,
        stable_step: 0.9 * stable,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::test_systems::{CountingDecay, Oscillator};

    fn error_at_one_period(h: f64) -> f64 {
        let mut x = [1.0, 0.0];
        let period = 2.0 * std::f64::consts::PI;
        integrate(&Oscillator, 0.0, &mut x, period, h, &mut (), |_, _| {}).unwrap();
        ((x[0] - 1.0).powi(2) + x[1].powi(2)).sqrt()
    }

    #[test]
    fn converges_at_fourth_order() {
        let ratio = error_at_one_period(0.02) / error_at_one_period(0.01);
        assert!((ratio - 16.0).abs() < 1.0, "error ratio {ratio}");
    }

    #[test]
    fn lands_exactly_on_the_end_time() {
        let mut times = Vec::new();
        let mut x = [1.0, 0.0];
        integrate(&Oscillator, 0.0, &mut x, 0.0105, 0.001, &mut (), |t, _| {
            times.push(t)
        })
        .unwrap();
        assert_eq!(times.len(), 11);
        assert_eq!(*times.last().unwrap(), 0.0105);
        let mut x = [1.0, 0.0];
        let mut count = 0;
        integrate(&Oscillator, 0.0, &mut x, 0.01, 0.001, &mut (), |_, _| {
            count += 1
        })
        .unwrap();
        assert_eq!(
            count, 10,
            "a whole number of steps is not split by round-off"
        );
    }

    #[test]
    fn rejects_bad_settings() {
        let mut x = [1.0, 0.0];
        assert!(integrate(&Oscillator, 0.0, &mut x, 1.0, 0.0, &mut (), |_, _| {}).is_err());
        assert!(integrate(&Oscillator, 1.0, &mut x, 0.0, 0.1, &mut (), |_, _| {}).is_err());
        assert!(integrate(&Oscillator, 0.0, &mut x, 1.0, f64::NAN, &mut (), |_, _| {}).is_err());
    }

    #[test]
    fn instability_is_found_for_decaying_modes_only() {
        // On the real axis RK4 is stable for hλ ∈ [-2.785, 0] (Hairer & Wanner II, Fig. IV.2.1).
        let fast = [Complex::new(-100.0, 0.0), Complex::new(3.0, 20.0)];
        let found = instability(&fast, 0.05).expect("hλ = -5 lies outside the region");
        assert_eq!(found.eigenvalue, fast[0]);
        assert!(
            (found.stable_step / 0.9 - 0.027853).abs() < 1e-5,
            "{}",
            found.stable_step
        );
        assert!(instability(&fast, 0.02).is_none(), "hλ = -2 lies inside");
        assert!(
            instability(&[Complex::new(50.0, 0.0)], 1.0).is_none(),
            "a growing mode is physics, not numerics"
        );
    }

    /// Each stage hands the start to the next, and a failed step leaves the start of the last
    /// completed one: four evaluations a step.
    #[test]
    fn the_start_passes_through_every_stage_and_stays_with_the_last_completed_step() {
        let mut x = [1.0];
        let mut evaluations = 0;
        let system = CountingDecay {
            fails_from: f64::INFINITY,
        };
        integrate(&system, 0.0, &mut x, 1.0, 0.1, &mut evaluations, |_, _| {}).unwrap();
        assert_eq!(evaluations, 40);
        // The fifth step's last stage, at t = 0.5, fails: four steps completed.
        let (mut x, mut evaluations) = ([1.0], 0);
        let system = CountingDecay { fails_from: 0.5 };
        let result = integrate(&system, 0.0, &mut x, 1.0, 0.1, &mut evaluations, |_, _| {});
        assert!(
            matches!(result, Err(IntegrationError::System { .. })),
            "{result:?}"
        );
        assert_eq!(evaluations, 16);
    }

    /// A system whose derivative becomes NaN at t ≥ 0.5.
    struct BreaksDown;

    impl OdeSystem<2> for BreaksDown {
        type Error = ();
        type Start = ();
        fn derivatives(
            &self,
            t: f64,
            _x: &[f64; 2],
            _start: &mut (),
            d: &mut [f64; 2],
        ) -> Result<(), ()> {
            *d = [1.0, if t >= 0.5 { f64::NAN } else { 0.0 }];
            Ok(())
        }
    }

    /// A non-finite derivative stops the integration at the stage that produced it, and the
    /// state of the last completed step is kept.
    #[test]
    fn a_non_finite_derivative_stops_the_integration() {
        let mut x = [0.0, 0.0];
        let result = integrate(&BreaksDown, 0.0, &mut x, 1.0, 0.1, &mut (), |_, _| {});
        let Err(IntegrationError::NotFinite { time }) = result else {
            panic!("{result:?}");
        };
        assert!((0.45..=0.55).contains(&time), "stopped at {time}");
        assert!(x.iter().all(|v| v.is_finite()), "{x:?}");
    }
}
