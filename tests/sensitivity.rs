//! The sensitivity study: its shared contact tables give the same speeds as models built on
//! their own, the variations are the documented ranges, and the results do not depend on the
//! number of threads.

use railhunt::analysis::cases::{select_cases, StabilityCase};
use railhunt::analysis::equilibrium::linear_critical_speed;
use railhunt::analysis::sensitivity::{
    analyse_sensitivity, unknowns, with_field, SensitivitySettings, Unknown, Variant, VariantResult,
};
use std::path::Path;

fn pick(paths: &[&str]) -> Vec<Unknown> {
    unknowns()
        .into_iter()
        .filter(|u| paths.contains(&u.path))
        .collect()
}

fn linear_only() -> SensitivitySettings {
    SensitivitySettings {
        nonlinear_cases: Vec::new(),
        ..SensitivitySettings::default()
    }
}

fn run(cases: &[StabilityCase], unknowns: &[Unknown]) -> Vec<VariantResult> {
    analyse_sensitivity(cases, unknowns, &linear_only(), Path::new("."), &|| {}).unwrap()
}

/// The linear critical speed of `case` with its configuration replaced, from a model built
/// directly (its own contact table).
fn direct(
    case: &StabilityCase,
    configuration: &railhunt::configuration::Configuration,
) -> Option<f64> {
    let settings = linear_only();
    let model = configuration.build_model(Path::new(".")).unwrap();
    linear_critical_speed(
        &model,
        case.crosswind,
        settings.path.speed_range,
        settings.linear.scan_step,
        settings.linear.tolerance,
        settings.linear.min_frequency,
    )
    .unwrap()
    .map(|(speed, _)| speed)
}

#[test]
fn shared_tables_give_the_speeds_of_models_built_on_their_own() {
    let cases = select_cases("straight-no-aero", &[]).unwrap();
    // The gauge changes the contact table, the friction only the creep law.
    let unknowns = pick(&[
        "wheelset_geometry.track_gauge",
        "contact.friction_coefficient",
    ]);
    assert_eq!(unknowns.len(), 2);
    let results = run(&cases, &unknowns);
    assert_eq!(results.len(), 5);
    let case = &cases[0];
    for result in &results {
        let configuration = match result.variant {
            Variant::Base => case.configuration.clone(),
            Variant::Low(k) => {
                with_field(&case.configuration, unknowns[k].path, unknowns[k].low).unwrap()
            }
            Variant::High(k) => {
                with_field(&case.configuration, unknowns[k].path, unknowns[k].high).unwrap()
            }
        };
        let speed = result.linear.clone().unwrap();
        assert_eq!(
            speed.map(f64::to_bits),
            direct(case, &configuration).map(f64::to_bits),
            "{:?}",
            result.variant
        );
    }
    // A gauge 4 mm wider changes the contact and so the speed (or its existence in the range).
    let low = results[1].linear.clone().unwrap();
    let high = results[2].linear.clone().unwrap();
    let apart = match (low, high) {
        (Some(a), Some(b)) => (a - b).abs() > 1.0,
        (a, b) => a.is_some() != b.is_some(),
    };
    assert!(apart, "gauge: {low:?} vs {high:?} m/s");
}

#[test]
fn the_results_do_not_depend_on_the_number_of_threads() {
    let cases = select_cases("crosswind-centrifugal-5.4", &[]).unwrap();
    let unknowns = pick(&[
        "aero.parameters.air_density",
        "contact.friction_coefficient",
    ]);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run(&cases, &unknowns));
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| run(&cases, &unknowns));
    assert_eq!(one, two);
    // Denser air means a larger wind load: the speed moves, in either direction.
    let speeds: Vec<f64> = one
        .iter()
        .map(|r| r.linear.clone().unwrap().unwrap())
        .collect();
    assert!(speeds[1] != speeds[2], "{speeds:?}");
}

#[test]
fn a_range_that_does_not_increase_is_refused_before_any_run() {
    let cases = select_cases("no-aero", &[]).unwrap();
    let mut unknowns = pick(&["contact.friction_coefficient"]);
    unknowns[0].low = 0.5;
    let error = analyse_sensitivity(&cases, &unknowns, &linear_only(), Path::new("."), &|| {
        panic!("no run may start")
    })
    .unwrap_err();
    assert!(
        error.contains("friction_coefficient") && error.contains("increasing"),
        "{error}"
    );
}

#[test]
fn the_table_of_unknowns_in_the_docs_is_the_generated_one() {
    let docs = std::fs::read_to_string("docs/sensitivity.md").unwrap();
    let begin = "<!-- BEGIN UNKNOWNS TABLE -->\n";
    let start = docs.find(begin).unwrap() + begin.len();
    let end = docs.find("<!-- END UNKNOWNS TABLE -->").unwrap();
    assert_eq!(
        &docs[start..end],
        railhunt::analysis::sensitivity::unknowns_markdown(),
        "docs/sensitivity.md is stale: paste the output of `railhunt sensitivity --list`"
    );
}
