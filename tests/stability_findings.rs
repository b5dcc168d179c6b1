//! The paper's findings (§4–§5) as far as the model reproduces them, on the S1002/UIC60 1:40
//! pair at 1360 mm: there the changes that lift and crosswind make to v_h and v_n are tens of
//! km/h and resolved by a coarse path following. With the default, the paper's LMA pair, they
//! are 0–5 km/h on the curve; `tests/lma_pair.rs` tests its findings (the wind ordering of the
//! linear critical speeds, the subcritical bifurcation on straight track). docs/stability.md
//! has the measured numbers and the findings that do not come out and why.
//!
//! To stay fast (coarse settings), each curve case is followed only in a window from 40 km/h
//! below to 30 km/h above its own linear critical speed (computed here), with the default
//! criteria and a 2 km/h bracket instead of 1 km/h; the seven cases run in parallel and are
//! shared by the tests of this file.

use railhunt::analysis::cases::{
    analyse_case, paper_cases, AnalysisSettings, CaseResult, LinearSettings, StabilityCase,
    CURVE_CASES,
};
use railhunt::analysis::equilibrium::linear_critical_speed;
use railhunt::analysis::pairing::{find_pair, S1002_PAIR};
use railhunt::analysis::path_following::{
    record_history, MotionCriteria, PathFollowingSettings, RunSetup, KMH,
};
use railhunt::analysis::spectrum::amplitude_spectrum;
use railhunt::contact::pair::current_directory;
use railhunt::vehicle::state::index;
use rayon::prelude::*;
use std::sync::{Arc, OnceLock};

/// The paper case `name` with the S1002/UIC60 1:40 pair.
fn case(name: &str) -> StabilityCase {
    let mut case = paper_cases()
        .into_iter()
        .find(|c| c.name == name)
        .expect("a paper case");
    find_pair(S1002_PAIR, &[])
        .expect("a built-in pair")
        .apply_to(&mut case);
    case
}

/// The whole speed range of the analysis, m/s.
const FULL_RANGE: (f64, f64) = (100.0 * KMH, 900.0 * KMH);

/// The analysis of one case in a window around its linear critical speed.
fn analyse(case: &StabilityCase) -> CaseResult {
    let model = case
        .configuration
        .build_model(&current_directory())
        .expect("the case builds");
    // A 5 km/h scan: the hunting ranges on the curve can be narrower than 10 km/h.
    let range = match linear_critical_speed(
        &model,
        case.crosswind,
        FULL_RANGE,
        5.0 * KMH,
        1.0 * KMH,
        0.5,
    ) {
        Ok(Some((v, _))) => (
            (v - 40.0 * KMH).max(FULL_RANGE.0),
            (v + 30.0 * KMH).min(FULL_RANGE.1),
        ),
        _ => FULL_RANGE,
    };
    analyse_in(case, range)
}

/// The analysis of one case over `range` (m/s) with a 2 km/h bracket.
fn analyse_in(case: &StabilityCase, range: (f64, f64)) -> CaseResult {
    let settings = AnalysisSettings {
        path: PathFollowingSettings {
            speed_range: range,
            tolerance: 2.0 * KMH,
            ..PathFollowingSettings::default()
        },
        linear: LinearSettings::default(),
    };
    analyse_case(case, &settings, &current_directory(), &|| {}).expect("the analysis runs")
}

fn curve_results() -> &'static [CaseResult] {
    static RESULTS: OnceLock<Vec<CaseResult>> = OnceLock::new();
    RESULTS.get_or_init(|| {
        let results: Vec<CaseResult> = CURVE_CASES
            .par_iter()
            .map(|name| analyse(&case(name)))
            .collect();
        for r in &results {
            eprintln!(
                "{}: v_h {}, v_n {}, linear {:?} km/h",
                r.case.name,
                r.path.hopf.describe(),
                r.path.nonlinear_critical.describe(),
                r.linear.as_ref().ok().and_then(|o| o.map(|(v, _)| v / KMH))
            );
        }
        results
    })
}

fn result(name: &str) -> &'static CaseResult {
    curve_results()
        .iter()
        .find(|r| r.case.name == name)
        .expect("a curve case")
}

fn hopf(name: &str) -> f64 {
    result(name).path.hopf.speed().unwrap_or_else(|| {
        panic!(
            "{name}: no Hopf point: {}",
            result(name).path.hopf.describe()
        )
    })
}

fn nonlinear(name: &str) -> f64 {
    result(name)
        .path
        .nonlinear_critical
        .speed()
        .unwrap_or_else(|| {
            panic!(
                "{name}: no nonlinear critical speed: {}",
                result(name).path.nonlinear_critical.describe()
            )
        })
}

/// Two bracket widths: the resolution of a comparison of two refined speeds.
const RESOLUTION: f64 = 4.0 * KMH;

#[test]
fn a_limit_cycle_exists_wherever_the_equilibrium_has_lost_stability() {
    // The paper's v_h > v_n (subcritical) needs v_n ≤ v_h at least: the limit cycle that grows
    // out of the lost equilibrium is followed down at least to v_h.
    for name in CURVE_CASES {
        let (v_h, v_n) = (hopf(name), nonlinear(name));
        assert!(
            v_n <= v_h + RESOLUTION,
            "{name}: v_n {:.1} km/h above v_h {:.1} km/h",
            v_n / KMH,
            v_h / KMH
        );
    }
}

#[test]
fn positive_lift_lowers_and_negative_lift_raises_the_critical_speeds() {
    for speed in [hopf, nonlinear] {
        let (none, positive, negative) = (
            speed("no-aero"),
            speed("lift-positive"),
            speed("lift-negative"),
        );
        assert!(
            positive + RESOLUTION < none,
            "{:.1} vs {:.1} km/h",
            positive / KMH,
            none / KMH
        );
        assert!(
            none + RESOLUTION < negative,
            "{:.1} vs {:.1} km/h",
            none / KMH,
            negative / KMH
        );
    }
}

#[test]
fn a_centrifugal_wind_lowers_the_critical_speeds_more_at_10_7_than_at_5_4_m_per_s() {
    for speed in [hopf, nonlinear] {
        let none = speed("no-aero");
        let low = speed("crosswind-centrifugal-5.4");
        let high = speed("crosswind-centrifugal-10.7");
        assert!(
            low + RESOLUTION < none,
            "5.4 m/s: {:.1} vs {:.1} km/h",
            low / KMH,
            none / KMH
        );
        assert!(
            high + RESOLUTION < low,
            "10.7 m/s: {:.1} vs {:.1} km/h",
            high / KMH,
            low / KMH
        );
    }
}

#[test]
fn a_centripetal_wind_raises_the_critical_speeds_more_at_10_7_than_at_5_4_m_per_s() {
    for speed in [hopf, nonlinear] {
        let none = speed("no-aero");
        let low = speed("crosswind-centripetal-5.4");
        let high = speed("crosswind-centripetal-10.7");
        assert!(
            none + RESOLUTION < low,
            "5.4 m/s: {:.1} vs {:.1} km/h",
            low / KMH,
            none / KMH
        );
        assert!(
            low + RESOLUTION < high,
            "10.7 m/s: {:.1} vs {:.1} km/h",
            high / KMH,
            low / KMH
        );
    }
}

/// The lateral motion of wheelset 1 at `speed` on the settled limit cycle that starts from
/// `start`: 20 s to settle, then 2¹³ samples at 1 kHz; `None` if the motion fails on the way
/// (a flange climb: the cycle does not hold).
fn limit_cycle_signal(
    case: &StabilityCase,
    speed: f64,
    start: &railhunt::vehicle::state::State,
) -> Option<Vec<f64>> {
    let model = Arc::new(
        case.configuration
            .build_model(&current_directory())
            .expect("the case builds"),
    );
    let criteria = MotionCriteria::default();
    let setup = RunSetup {
        model: &model,
        integrator: case.configuration.integrator,
        crosswind: case.crosswind,
        criteria: &criteria,
    };
    let (warm, failure) = record_history(&setup, speed, start, 20.0).expect("valid settings");
    if let Some(failure) = failure {
        eprintln!("{:.2} km/h: {failure}", speed / KMH);
        return None;
    }
    let settled = *warm.states.last().expect("samples");
    let (history, failure) =
        record_history(&setup, speed, &settled, 8.191).expect("valid settings");
    if let Some(failure) = failure {
        eprintln!("{:.2} km/h: {failure}", speed / KMH);
        return None;
    }
    Some(
        history
            .states
            .iter()
            .map(|x| x[index::WHEELSET_Y[0]])
            .collect(),
    )
}

/// Amplitudes of the harmonics 1–4 relative to the fundamental.
fn relative_harmonics(signal: &[f64]) -> Vec<f64> {
    let spectrum = amplitude_spectrum(signal, 1000.0).expect("a spectrum");
    let harmonics = spectrum.harmonics(0.5, 4).expect("a fundamental");
    harmonics
        .iter()
        .map(|h| h.amplitude / harmonics[0].amplitude)
        .collect()
}

/// The even harmonics are "absent" below this fraction of the fundamental and "present" above
/// it. 1 %: a tenth of what the asymmetry of the curve gives (docs/stability.md), far above the
/// Hann leakage of the fundamental into 2f (below 10⁻⁶ for 60 cycles in the record).
const EVEN_HARMONIC_THRESHOLD: f64 = 0.01;

#[test]
fn even_harmonics_are_absent_on_straight_track_and_present_on_the_curve_and_with_crosswind() {
    let straight = case("straight-no-aero");
    let windy = case("straight-crosswind-10.7");
    // The windy case over the whole range: in the window around its linear critical speed
    // the step after the first small cycle (823.75 → 833.75 km/h) ends in flange climb, so
    // only the whole range's grid reaches the finite-amplitude cycles above 830 km/h.
    let (straight_result, windy_result) =
        rayon::join(|| analyse(&straight), || analyse_in(&windy, FULL_RANGE));
    let cycle = straight_result
        .path
        .largest_oscillation()
        .expect("a limit cycle on straight track");
    let relative = relative_harmonics(
        &limit_cycle_signal(&straight, cycle.speed, &cycle.end_state)
            .expect("the straight track's cycle holds"),
    );
    eprintln!(
        "straight, {:.0} km/h: harmonics relative to f0 {relative:?}",
        cycle.speed / KMH
    );
    assert!(relative[1] < EVEN_HARMONIC_THRESHOLD && relative[3] < EVEN_HARMONIC_THRESHOLD);

    let curve = result("no-aero");
    let cycle = curve
        .path
        .largest_oscillation()
        .expect("a limit cycle on the curve");
    let relative = relative_harmonics(
        &limit_cycle_signal(&curve.case, cycle.speed, &cycle.end_state)
            .expect("the curve's cycle holds"),
    );
    eprintln!(
        "curve, {:.0} km/h: harmonics relative to f0 {relative:?}",
        cycle.speed / KMH
    );
    assert!(relative[1] > EVEN_HARMONIC_THRESHOLD);

    // Straight track with the 10.7 m/s centrifugal wind: the side force makes the motion
    // asymmetric, as the cant deficiency does on the curve.
    // Its finite cycles (830–880 km/h, 1.7–1.9 mm) are flange-contact motions at the edge of
    // flange climb, the states on which the normal-force iteration once stalled above its
    // tolerance (issue 18; this path now reaches them). Which of them hold is decided at
    // round-off (docs/stability.md): in session 13 the path's cycles held up to 890 km/h; with
    // the normal-force start handed on alone the path climbed the flange at 840 km/h and its
    // 830 km/h cycle within the 28 s of the record. So the record is taken on the cycle nearest
    // 850 km/h (the middle of the stretch, as `railhunt spectrum --speed 850` takes) that holds.
    let mut cycles: Vec<_> = windy_result
        .path
        .upward
        .iter()
        .chain(windy_result.path.downward_points())
        .filter(|p| p.motion.is_oscillating() && p.failure.is_none())
        .collect();
    cycles.sort_by(|a, b| {
        (a.speed - 850.0 * KMH)
            .abs()
            .total_cmp(&(b.speed - 850.0 * KMH).abs())
    });
    let (cycle, signal) = cycles
        .iter()
        .find_map(|p| limit_cycle_signal(&windy, p.speed, &p.end_state).map(|s| (p, s)))
        .expect("a limit cycle on straight track with crosswind that holds");
    let relative = relative_harmonics(&signal);
    eprintln!(
        "straight with crosswind, {:.0} km/h: harmonics relative to f0 {relative:?}",
        cycle.speed / KMH
    );
    assert!(relative[1] > EVEN_HARMONIC_THRESHOLD);
}
