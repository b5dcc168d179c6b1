//! The path-following method (paper §2.4) against independent physics: the linear stability of
//! the equilibrium, the independence of the thread count, the zero branch below the nonlinear
//! critical speed, and a clean stop when a wheelset leaves the contact table.
//!
//! The runs use narrow speed ranges around the linear critical speed (computed here, not
//! copied from a run) so that the file finishes in seconds, and the S1002/UIC60 1:40 pair at
//! 1360 mm, for which these ranges were chosen.

use railhunt::analysis::cases::{paper_cases, StabilityCase};
use railhunt::analysis::equilibrium::linear_critical_speed;
use railhunt::analysis::pairing::{find_pair, S1002_PAIR};
use railhunt::analysis::path_following::{
    follow_path, judge_motion, BranchEnd, Motion, MotionCriteria, PathFollowing,
    PathFollowingSettings, RunPurpose, Transition, Verdict, WindowSummary, KMH,
};
use railhunt::contact::pair::current_directory;
use railhunt::vehicle::model::VehicleModel;
use std::sync::Arc;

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

fn model(case: &StabilityCase) -> Arc<VehicleModel> {
    Arc::new(
        case.configuration
            .build_model(&current_directory())
            .expect("the paper case builds"),
    )
}

/// The linear critical speed over 100–900 km/h (coarse scan, fine bisection), m/s.
fn linear(model: &VehicleModel, crosswind: f64) -> f64 {
    linear_critical_speed(
        model,
        crosswind,
        (100.0 * KMH, 900.0 * KMH),
        20.0 * KMH,
        0.1 * KMH,
        0.5,
    )
    .expect("the eigenvalue analysis runs")
    .expect("the default pair has a linear critical speed below 900 km/h")
    .0
}

/// Path-following settings over `below`..`above` km/h around `centre` (m/s).
fn around(centre: f64, below: f64, above: f64) -> PathFollowingSettings {
    PathFollowingSettings {
        speed_range: (centre - below * KMH, centre + above * KMH),
        ..PathFollowingSettings::default()
    }
}

fn follow(
    case: &StabilityCase,
    model: &Arc<VehicleModel>,
    settings: &PathFollowingSettings,
) -> PathFollowing {
    follow_path(
        model,
        case.configuration.integrator,
        case.crosswind,
        settings,
        &|| {},
    )
    .expect("the path following runs")
}

#[test]
fn on_straight_track_the_hopf_speed_is_within_one_step_of_the_linear_critical_speed() {
    let case = case("straight-no-aero");
    let model = model(&case);
    let v_linear = linear(&model, 0.0);
    let settings = around(v_linear, 40.0, 30.0);
    let path = follow(&case, &model, &settings);
    let v_h = path.hopf.speed().expect("a Hopf point in the range");
    assert!(
        (v_h - v_linear).abs() <= settings.speed_step,
        "v_h {:.1} km/h, linear {:.1} km/h",
        v_h / KMH,
        v_linear / KMH
    );
    // The bracket is refined to the tolerance.
    if let Transition::Found { lower, upper } = path.hopf {
        assert!(upper - lower <= settings.tolerance + 1e-12);
    }
    // The downward sweep follows a limit cycle and ends at the stationary solution.
    assert!(path
        .downward
        .iter()
        .any(|b| b.end == BranchEnd::ReturnedToRest));
    let v_n = path.nonlinear_critical.speed().expect("v_n in the range");
    assert!((v_n - v_linear).abs() <= settings.speed_step);
}

#[test]
fn results_do_not_depend_on_the_number_of_threads_and_the_branch_is_zero_below_v_n() {
    let case = case("no-aero");
    let model = model(&case);
    let v_linear = linear(&model, 0.0);
    let settings = PathFollowingSettings {
        tolerance: 2.5 * KMH,
        ..around(v_linear, 30.0, 20.0)
    };
    let in_pool = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool")
            .install(|| follow(&case, &model, &settings))
    };
    let one = in_pool(1);
    let two = in_pool(2);
    assert_eq!(one, two, "results differ between 1 and 2 threads");

    let v_n = match one.nonlinear_critical {
        Transition::Found { lower, .. } => lower,
        other => panic!("no nonlinear critical speed: {other:?}"),
    };
    let largest = one
        .largest_oscillation()
        .expect("a limit cycle above the critical speed")
        .vehicle_amplitude();
    for point in one.upward.iter().chain(one.downward_points()) {
        if point.speed <= v_n {
            assert_eq!(
                point.motion,
                Motion::Stationary,
                "at {:.1} km/h",
                point.speed / KMH
            );
            assert_eq!(point.solution_amplitudes(), [0.0; 6]);
            // What is left of the disturbance or of the cycle is far below the cycle itself.
            assert!(
                point.vehicle_amplitude() < 0.5 * largest,
                "at {:.1} km/h: {:.4} mm against a limit cycle of {:.4} mm",
                point.speed / KMH,
                point.vehicle_amplitude() * 1e3,
                largest * 1e3
            );
        }
    }
    // Just above v_n the downward branch carries a limit cycle of finite amplitude.
    let above = one
        .downward_points()
        .filter(|p| p.speed > v_n && p.motion.is_oscillating())
        .min_by(|a, b| a.speed.total_cmp(&b.speed))
        .expect("an oscillating point above v_n");
    assert!(above.vehicle_amplitude() > MotionCriteria::default().rest_amplitude);
}

#[test]
fn a_wheelset_leaving_the_contact_table_stops_the_branch_without_an_error() {
    // 800–900 km/h on the R = 6000 m, h = 0.06 m curve: an uncompensated lateral acceleration
    // near 1 g, far beyond flange climbing; the run must fail cleanly and be recorded.
    let case = case("no-aero");
    let model = model(&case);
    let settings = PathFollowingSettings {
        speed_range: (800.0 * KMH, 900.0 * KMH),
        speed_step: 50.0 * KMH,
        tolerance: 10.0 * KMH,
        ..PathFollowingSettings::default()
    };
    let path = follow(&case, &model, &settings);
    let BranchEnd::Failure { speed, message } = &path.upward_end else {
        panic!(
            "the branch did not stop on a failure: {:?}",
            path.upward_end
        );
    };
    assert!(!message.is_empty());
    let last = path.upward.last().expect("the failing point is recorded");
    assert_eq!(last.motion, Motion::Failed);
    assert_eq!(last.speed, *speed);
    assert!(path.hopf.speed().is_none());
}

fn window(amplitude: f64) -> WindowSummary {
    WindowSummary {
        amplitudes: [
            amplitude,
            0.5 * amplitude,
            0.5 * amplitude,
            0.5 * amplitude,
            0.0,
            0.0,
        ],
        frequency: Some(2.3),
        cycle_spread: Some(0.001),
    }
}

fn verdict(amplitudes: &[f64], purpose: RunPurpose) -> Verdict {
    let criteria = MotionCriteria::default();
    let windows: Vec<WindowSummary> = amplitudes.iter().map(|&a| window(a)).collect();
    judge_motion(
        &criteria,
        &windows,
        amplitudes.len() as f64 * criteria.window,
        purpose,
    )
}

#[test]
fn the_motion_criteria_tell_rest_growth_and_limit_cycles_apart() {
    let criteria = MotionCriteria::default();
    let n = (criteria.max_time / criteria.window).round() as usize;
    let geometric = |start: f64, ratio: f64, count: usize| -> Vec<f64> {
        (0..count).map(|k| start * ratio.powi(k as i32)).collect()
    };
    // A linear decay from a disturbance: rest once the trend is clear.
    let trend_windows = (criteria.trend_time / criteria.window).ceil() as usize;
    assert_eq!(
        verdict(
            &geometric(1e-4, 0.9, trend_windows),
            RunPurpose::Disturbed {
                equilibrium_stable: true
            }
        ),
        Verdict::Settled(Motion::Stationary)
    );
    // Growth: an unstable equilibrium.
    assert_eq!(
        verdict(
            &geometric(1e-5, 1.1, trend_windows),
            RunPurpose::Disturbed {
                equilibrium_stable: true
            }
        ),
        Verdict::Settled(Motion::Oscillating)
    );
    // A decay that levels off towards a cycle smaller than the disturbance is no return to rest
    // by its trend; at the longest run it is an oscillation where the equilibrium is unstable.
    let levelling: Vec<f64> = (0..n)
        .map(|k| 3e-5 + 7e-5 * 0.8f64.powi(k as i32))
        .collect();
    assert_eq!(
        verdict(
            &levelling[..trend_windows],
            RunPurpose::Disturbed {
                equilibrium_stable: false
            }
        ),
        Verdict::Continue
    );
    assert_eq!(
        verdict(
            &levelling,
            RunPurpose::Disturbed {
                equilibrium_stable: false
            }
        ),
        Verdict::Settled(Motion::Oscillating)
    );
    // Nothing is decided before the settling time, except rest.
    assert_eq!(
        verdict(
            &[1e-4],
            RunPurpose::Disturbed {
                equilibrium_stable: true
            }
        ),
        Verdict::Continue
    );
    assert_eq!(
        verdict(
            &[1e-4, 1e-7],
            RunPurpose::Disturbed {
                equilibrium_stable: true
            }
        ),
        Verdict::Settled(Motion::Stationary)
    );
    // A steady amplitude with a period: a limit cycle.
    assert_eq!(
        verdict(
            &[1.2e-3, 1.1e-3, 1.0e-3, 1.0e-3, 1.0e-3],
            RunPurpose::Continued {
                equilibrium_stable: true
            }
        ),
        Verdict::Settled(Motion::Periodic)
    );
    // A slow decay from a cycle at the longest run: rest only where the equilibrium is stable.
    let slow = geometric(1e-3, 0.98, n);
    assert_eq!(
        verdict(
            &slow,
            RunPurpose::Continued {
                equilibrium_stable: true
            }
        ),
        Verdict::Settled(Motion::Stationary)
    );
    assert_eq!(
        verdict(
            &slow,
            RunPurpose::Continued {
                equilibrium_stable: false
            }
        ),
        Verdict::Settled(Motion::Oscillating)
    );
}

#[test]
fn settings_are_validated_with_clear_messages() {
    let bad_range = PathFollowingSettings {
        speed_range: (500.0 * KMH, 400.0 * KMH),
        ..PathFollowingSettings::default()
    };
    assert!(bad_range.validate().unwrap_err().contains("speed range"));
    let bad_step = PathFollowingSettings {
        tolerance: 50.0 * KMH,
        ..PathFollowingSettings::default()
    };
    assert!(bad_step.validate().unwrap_err().contains("tolerance"));
    let mut bad_criteria = PathFollowingSettings::default();
    bad_criteria.criteria.max_time = 1.0;
    assert!(bad_criteria.validate().unwrap_err().contains("max_time"));
    PathFollowingSettings::default().validate().unwrap();
    let grid = PathFollowingSettings::default().grid();
    assert_eq!(grid.first().copied(), Some(100.0 * KMH));
    assert!((grid.last().copied().unwrap_or(0.0) - 900.0 * KMH).abs() < 1e-9);
}
