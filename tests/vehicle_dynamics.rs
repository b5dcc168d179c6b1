//! Time-domain physics of the full vehicle (issue 3): rest, mirror symmetry of the response,
//! and bad inputs stopping a run cleanly.

use railhunt::aero::{AeroModel, CrosswindTable};
use railhunt::configuration::{AeroSettings, Configuration};
use railhunt::contact::pair::current_directory;
use railhunt::simulation::{Integrator, Simulation, SimulationFailure};
use railhunt::track::Track;
use railhunt::vehicle::model::{Inputs, ModelFailure, VehicleModel, NORMAL_FORCE_TOLERANCE};
use railhunt::vehicle::state::{index, mirrored, State, STATE_COUNT};
use std::sync::Arc;

fn straight_model() -> Arc<VehicleModel> {
    let configuration = Configuration {
        track: Track::Straight,
        aero: AeroSettings {
            model: AeroModel::CrosswindTable(CrosswindTable::paper_table2()),
            ..AeroSettings::default()
        },
        ..Configuration::default()
    };
    Arc::new(
        configuration
            .build_model(&current_directory())
            .expect("the default vehicle builds"),
    )
}

fn inputs(speed_kmh: f64, wind: f64) -> Inputs {
    Inputs {
        speed: speed_kmh / 3.6,
        speed_rate: 0.0,
        crosswind: wind,
        rails: Default::default(),
    }
}

fn run(model: &Arc<VehicleModel>, start: State, inputs: Inputs, seconds: f64) -> State {
    let mut simulation =
        Simulation::new(Arc::clone(model), Integrator::default(), start, 0.0, inputs).unwrap();
    simulation.advance_to(seconds, |_, _| {}).unwrap();
    *simulation.state()
}

#[test]
fn the_vehicle_at_rest_on_straight_track_stays_at_rest_for_ten_seconds() {
    let model = straight_model();
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        Integrator::default(),
        [0.0; STATE_COUNT],
        0.0,
        inputs(300.0, 0.0),
    )
    .unwrap();
    let mut largest: f64 = 0.0;
    simulation
        .advance_to(10.0, |_, x| {
            for &i in index::WHEELSET_Y.iter().chain(&index::FRAME_Y) {
                largest = largest.max(x[i].abs());
            }
            largest = largest.max(x[index::CARBODY_Y].abs());
        })
        .unwrap();
    assert!(
        largest < 1e-12,
        "largest lateral displacement {largest:e} m"
    );
    assert_eq!(simulation.time(), 10.0);
}

#[test]
fn a_mirrored_disturbance_gives_the_mirrored_response_on_straight_track() {
    let model = straight_model();
    let mut start = [0.0; STATE_COUNT];
    start[index::WHEELSET_Y[0]] = 2e-3;
    start[index::WHEELSET_PSI[2]] = -1e-3;
    start[index::rate(index::CARBODY_Y)] = 0.01;
    let u = inputs(250.0, 0.0);
    let direct = run(&model, start, u, 2.0);
    let reflected = run(&model, mirrored(&start), u, 2.0);
    let image = mirrored(&direct);
    let scale = direct.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..STATE_COUNT {
        assert!(
            (image[i] - reflected[i]).abs() <= 1e-9 * scale.max(1e-6),
            "state {i}: {} vs {}",
            image[i],
            reflected[i]
        );
    }
    assert!(direct[index::WHEELSET_Y[0]].abs() > 0.0);
}

#[test]
fn a_reversed_wind_gives_the_mirrored_response() {
    let model = straight_model();
    let start = [0.0; STATE_COUNT];
    let towards = run(&model, start, inputs(250.0, 10.7), 1.0);
    let away = run(&model, start, inputs(250.0, -10.7), 1.0);
    let image = mirrored(&towards);
    assert!(
        towards[index::CARBODY_Y].abs() > 1e-5,
        "the wind moves the car body"
    );
    let scale = towards.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..STATE_COUNT {
        assert!(
            (image[i] - away[i]).abs() <= 1e-9 * scale,
            "state {i}: {} vs {}",
            image[i],
            away[i]
        );
    }
}

#[test]
fn a_wheelset_leaving_the_contact_table_stops_the_run_with_a_report() {
    let model = straight_model();
    let mut start = [0.0; STATE_COUNT];
    start[index::rate(index::WHEELSET_Y[1])] = 3.0;
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        Integrator::default(),
        start,
        0.0,
        inputs(200.0, 0.0),
    )
    .unwrap();
    let mut last = 0.0;
    let failure = simulation
        .advance_to(1.0, |t, _| last = t)
        .expect_err("a 3 m/s lateral kick throws the wheelset out of the table");
    match failure {
        SimulationFailure::Model(ModelFailure::OutsideContactTable { wheelset, .. }) => {
            assert_eq!(wheelset, 2)
        }
        other => panic!("unexpected failure {other}"),
    }
    assert_eq!(
        simulation.time(),
        last,
        "the state of the last completed step is kept"
    );
    assert!(simulation.state().iter().all(|v| v.is_finite()));
}

#[test]
fn invalid_speed_is_refused_before_anything_runs() {
    let model = straight_model();
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        Integrator::default(),
        [0.0; STATE_COUNT],
        0.0,
        inputs(-10.0, 0.0),
    )
    .unwrap();
    let failure = simulation.advance_to(0.1, |_, _| {}).unwrap_err();
    assert!(failure.to_string().contains("speed"), "{failure}");
    assert_eq!(simulation.time(), 0.0);
    assert!(Simulation::new(
        model,
        Integrator::Rk4 { step: 0.0 },
        [0.0; STATE_COUNT],
        0.0,
        inputs(100.0, 0.0)
    )
    .is_err());
}

#[test]
fn an_rk4_step_outside_the_stability_region_is_diagnosed_as_numerical_instability() {
    let configuration = Configuration::default();
    let model = Arc::new(
        configuration
            .build_model(&current_directory())
            .expect("the default vehicle builds"),
    );
    let mut start = [0.0; STATE_COUNT];
    configuration.disturbance.apply(&mut start);
    let step = 0.05;
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        Integrator::Rk4 { step },
        start,
        0.0,
        inputs(300.0, 0.0),
    )
    .unwrap();
    let failure = simulation.advance_to(5.0, |_, _| {}).unwrap_err();
    let SimulationFailure::NumericallyUnstable { stable_step, .. } = failure else {
        panic!("diagnosed as {failure}");
    };
    assert!(stable_step < step, "{failure}");
    assert!(!failure.to_string().contains("contact table"), "{failure}");
    // The step it names is stable: the same run with it reaches the end.
    let mut stable = Simulation::new(
        model,
        Integrator::Rk4 { step: stable_step },
        start,
        0.0,
        inputs(300.0, 0.0),
    )
    .unwrap();
    stable
        .advance_to(5.0, |_, _| {})
        .expect("stable at the named step");
    assert!(stable.state().iter().all(|v| v.is_finite()));
}

/// Along a motion, the normal-force start that the integration hands on saves Newton
/// iterations and changes nothing beyond the iteration's tolerance: at each of 500 RK4 steps
/// on the bench's limit cycle (flange contact on the paper's curve), the wheel forces
/// evaluated from the simulation's start take fewer than three quarters of the iterations
/// they take from the static load, and agree with them to twice the tolerance (each is within
/// it of the converged forces).
#[test]
fn the_start_handed_on_saves_iterations_along_the_limit_cycle() {
    let (model, inputs, cycle) = railhunt::cli::limit_cycle().expect("the bench's limit cycle");
    let tolerance = NORMAL_FORCE_TOLERANCE * 2.0 * model.static_wheel_load();
    let mut simulation = Simulation::new(
        Arc::clone(&model),
        Integrator::default(),
        cycle,
        0.0,
        inputs,
    )
    .unwrap();
    let (mut from_static, mut handed_on, mut largest) = (0, 0, 0.0f64);
    let mut flange = false;
    for step in 1..=500 {
        let time = step as f64 * 1e-3;
        simulation.advance_to(time, |_, _| {}).unwrap();
        let state = simulation.state();
        let cold = model.diagnostics(time, state, &inputs).unwrap();
        let warm = model
            .diagnostics_from(time, state, &inputs, &simulation.normal_force_start())
            .unwrap();
        for (cold, warm) in cold.wheelsets.iter().zip(&warm.wheelsets) {
            from_static += cold.iterations;
            handed_on += warm.iterations;
            for (cold, warm) in [(&cold.left, &warm.left), (&cold.right, &warm.right)] {
                largest =
                    largest.max((cold.contact.normal_force - warm.contact.normal_force).abs());
                flange |= cold.contact.contact_angle.abs() > 0.5;
            }
        }
    }
    assert!(flange, "the cycle never reached the flange");
    assert!(
        largest <= 2.0 * tolerance,
        "normal forces differ by {largest:e} N (tolerance {tolerance:e} N)"
    );
    assert!(
        4 * handed_on < 3 * from_static,
        "{handed_on} iterations from the start handed on, {from_static} from the static load"
    );
}
