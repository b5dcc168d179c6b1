//! The pairing analysis (issue 6): conicity of the built-in EN 15302 pairs against the
//! standard's reference, agreement of the linear and the nonlinear analysis on which body
//! loses stability first, and independence of the results from the number of threads.

use railhunt::analysis::equilibrium::linear_critical_speed;
use railhunt::analysis::modes::DominantBody;
use railhunt::analysis::pairing::{
    analyse_pairs, builtin_pairs, find_pair, pair_conicity, track_stability, PairDefinition,
    PairFile, PairingSettings, TrackKind, S1002_PAIR,
};
use railhunt::analysis::path_following::{follow_path, Transition};
use railhunt::configuration::Configuration;
use railhunt::contact::pair::current_directory;
use std::sync::Arc;

/// The reference values are given to three decimals.
const ROUNDING: f64 = 0.0005;

/// tan γe at 3.0 mm of EN 15302 Annex E case `n` (column 2 of `ben_E{n}.dat`).
fn reference_at_3mm(text: &str) -> f64 {
    text.lines()
        .map(|l| {
            l.split_whitespace()
                .map(|v| v.parse::<f64>().expect("reference file holds numbers"))
                .collect::<Vec<f64>>()
        })
        .find(|c| c.len() >= 2 && (c[0] - 3.0).abs() < 1e-9)
        .map(|c| c[1])
        .expect("the reference has a 3.0 mm row")
}

fn builtin(name: &str) -> PairDefinition {
    find_pair(name, &[]).expect("built-in pair")
}

#[test]
fn the_en15302_pairs_have_the_reference_conicity_at_3_mm() {
    let cases = [
        (
            "R-UIC519-A-on-S-UIC519-A",
            include_str!("../resources/en15302/ben_E1.dat"),
        ),
        (
            "R-UIC519-B-on-S-UIC519-A",
            include_str!("../resources/en15302/ben_E2.dat"),
        ),
        (
            "R-UIC519-H-on-S-UIC519-A",
            include_str!("../resources/en15302/ben_E3.dat"),
        ),
        (
            "R-UIC519-I-on-S-UIC519-A",
            include_str!("../resources/en15302/ben_E4.dat"),
        ),
    ];
    for (name, text) in cases {
        let reference = reference_at_3mm(text);
        let ours = pair_conicity(&builtin(name), &current_directory())
            .expect("conicity")
            .at_reference;
        let tolerance = 0.05f64.min(0.5 * reference) + ROUNDING;
        eprintln!("{name}: tan γe(3 mm) = {ours:.4}, reference {reference:.3} ± {tolerance:.4}");
        assert!(
            (ours - reference).abs() <= tolerance,
            "{name}: tan γe(3 mm) = {ours:.4}, reference {reference:.3} ± {tolerance:.4}"
        );
    }
}

#[test]
fn widening_the_gauge_or_narrowing_the_flange_back_spacing_alike_gives_the_same_conicity() {
    // +2 mm gauge moves each rail 1 mm out, −2 mm flange-back spacing each wheel 1 mm in: the
    // same relative position of wheel and rail, so the same Δr and conicity; a user pair in a
    // pair file reproduces the built-in variant.
    let user = PairFile::parse(
        "[[pair]]\nname = \"narrow-back\"\n[pair.profiles]\nwheel_left = \"S1002\"\n\
         wheel_right = \"S1002\"\n[pair.wheelset_geometry]\nflange_back_spacing = 1.358\n",
    )
    .expect("pair file");
    let base = current_directory();
    let wide = pair_conicity(&builtin("S1002-UIC60-gauge+2mm"), &base).expect("wide gauge");
    let narrow = pair_conicity(&user[0], &base).expect("narrow flange-back");
    let default = pair_conicity(&builtin(S1002_PAIR), &base).expect("default");
    for (a, b) in wide.curve.iter().zip(&narrow.curve) {
        assert!(
            (a.equivalent_conicity - b.equivalent_conicity).abs() < 2e-3,
            "at {:.1} mm: {:.4} and {:.4}",
            a.amplitude * 1e3,
            a.equivalent_conicity,
            b.equivalent_conicity
        );
    }
    // ... and it is a different geometry from S1002 at 1360 mm.
    assert!((wide.at_reference - default.at_reference).abs() > 0.01);
}

#[test]
fn the_limit_cycle_near_v_h_is_dominated_by_the_body_of_the_first_unstable_linear_mode() {
    // S1002/UIC60 1:40 on straight track loses stability in bogie hunting (9 Hz); wheel B on
    // S-UIC519-A (tan γe 0.025 at small amplitude) in a car-body mode (1.5 Hz).
    let base = current_directory();
    let settings = PairingSettings::default();
    let mut seen = Vec::new();
    for name in [S1002_PAIR, "R-UIC519-B-on-S-UIC519-A"] {
        let result = track_stability(&builtin(name), TrackKind::Straight, &settings, &base)
            .expect("analysis");
        let linear = result
            .linear
            .expect("linear analysis")
            .expect("a linear critical speed in range");
        let linear_body = linear.shares.expect("mode shape").dominant();
        let cycle = result.limit_cycle.expect("a limit cycle near v_h");
        eprintln!(
            "{name}: linear {:.1} km/h {:.2} Hz {:?}; limit cycle {:.1} km/h {:?} Hz {:?} (car body {:.3})",
            linear.speed * 3.6,
            linear.mode.frequency(),
            linear_body,
            cycle.speed * 3.6,
            cycle.frequency,
            cycle.shares.dominant(),
            cycle.shares.car_body
        );
        assert_eq!(cycle.shares.dominant(), linear_body, "{name}");
        // At the Hopf point the oscillation has the frequency of the critical eigenvalue.
        let frequency = cycle.frequency.expect("a period");
        assert!(
            (frequency - linear.mode.frequency()).abs() <= 0.1 * linear.mode.frequency(),
            "{name}: limit cycle {frequency:.2} Hz, critical mode {:.2} Hz",
            linear.mode.frequency()
        );
        seen.push(linear_body);
    }
    // The test covers both kinds of mode.
    assert_eq!(seen, [DominantBody::Bogies, DominantBody::CarBody]);
}

#[test]
fn the_results_do_not_depend_on_the_number_of_threads() {
    let pairs: Vec<PairDefinition> = builtin_pairs()
        .into_iter()
        .filter(|p| p.name == S1002_PAIR || p.name == "S1002-UIC60-1in20")
        .collect();
    assert_eq!(pairs.len(), 2);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool")
            .install(|| analyse_pairs(&pairs, &PairingSettings::default(), &current_directory()))
            .expect("analysis")
    };
    let one = run(1);
    let two = run(2);
    assert!(one[0].straight.is_ok() && one[0].curve.is_ok());
    assert_eq!(one, two);
}

#[test]
fn the_nonlinear_critical_speed_never_exceeds_the_hopf_speed() {
    // R-UIC519-B on the paper's curve, pairing settings (20 km/h grid): small bogie cycles
    // from v_h ≈ 277 km/h on and, without a stationary grid point between them, larger cycles
    // from 420 km/h whose own family ends at 407.5 km/h. A limit cycle exists at the upper end
    // of the v_h bracket, so v_n cannot lie above it, whichever family the sweeps follow.
    let pair = builtin("R-UIC519-B-on-S-UIC519-A");
    let configuration = pair.configuration(Configuration::default().track);
    let model = Arc::new(
        configuration
            .build_model(&current_directory())
            .expect("the pair builds"),
    );
    let settings = PairingSettings::default();
    let path = follow_path(
        &model,
        configuration.integrator,
        0.0,
        &settings.path,
        &|| {},
    )
    .expect("the path following runs");
    let (
        Transition::Found { upper: hopf, .. },
        Transition::Found {
            lower: nonlinear, ..
        },
    ) = (path.hopf, path.nonlinear_critical)
    else {
        panic!(
            "both speeds in range: {:?}, {:?}",
            path.hopf, path.nonlinear_critical
        );
    };
    assert!(
        nonlinear <= hopf,
        "v_n {:.1} km/h above the v_h bracket's upper end {:.1} km/h",
        nonlinear * 3.6,
        hopf * 3.6
    );
}

#[test]
fn the_linear_critical_speed_is_found_where_newton_fails_from_rest() {
    // R-UIC519-I on the paper's curve: Newton's method does not reach the quasi-static state
    // at 100 km/h from the zero state; the scan starts from the settled motion instead and
    // must find the 12 Hz bogie hunting the path following finds near 232 km/h.
    let pair = builtin("R-UIC519-I-on-S-UIC519-A");
    let configuration = pair.configuration(Configuration::default().track);
    let model = configuration
        .build_model(&current_directory())
        .expect("the pair builds");
    let kmh = 1.0 / 3.6;
    let (speed, mode) = linear_critical_speed(
        &model,
        0.0,
        (100.0 * kmh, 400.0 * kmh),
        20.0 * kmh,
        0.5 * kmh,
        0.5,
    )
    .expect("the quasi-static states are found")
    .expect("a critical speed below 400 km/h");
    assert!(
        (200.0..260.0).contains(&(speed / kmh)) && mode.frequency() > 8.0,
        "{:.1} km/h, {:.2} Hz",
        speed / kmh,
        mode.frequency()
    );
}
