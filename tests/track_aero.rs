//! Tests of the track geometry (src/track.rs) and the steady aerodynamic loads (src/aero.rs)
//! against analytic relations, the paper's printed values (§4, Table 2) and symmetry.

use railhunt::aero::{
    dynamic_pressure, relative_wind_yaw, AeroCoefficients, AeroModel, AeroParameters,
    CrosswindPoint, CrosswindTable, MomentSignConvention, PaperAeroCase,
    DEFAULT_REFERENCE_TRAIN_SPEED,
};
use railhunt::track::{
    CurveGeometry, CurveLayout, Track, TrackError, TransitionShape, DEFAULT_GRAVITY,
    DEFAULT_RAIL_CENTRE_DISTANCE,
};

const PAPER_RADIUS: f64 = 6000.0;
const PAPER_SUPERELEVATION: f64 = 0.06;
/// l_c and l_t of Appendix B (m).
const SECONDARY_HALF_LENGTH: f64 = 8.75;
const PRIMARY_HALF_LENGTH: f64 = 0.75;

fn assert_close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what}: {actual} differs from {expected} by more than {tolerance}"
    );
}

fn paper_circle() -> Track {
    Track::circular(PAPER_RADIUS, PAPER_SUPERELEVATION).expect("the paper's curve is valid")
}

fn full_layout(shape: TransitionShape) -> Track {
    Track::with_layout(CurveLayout {
        curve: CurveGeometry::new(PAPER_RADIUS, PAPER_SUPERELEVATION).expect("valid curve"),
        lead_in: 50.0,
        entry_transition: 300.0,
        curve_length: Some(400.0),
        exit_transition: 200.0,
        shape,
    })
    .expect("valid layout")
}

// ---------------------------------------------------------------------------------------------
// Track

#[test]
fn straight_track_has_zero_curvature_cant_and_heading() {
    let track = Track::straight();
    for s in [-1.0e4, -10.0, 0.0, 3.5, 1.0e5] {
        let point = track.point(s, 80.0, 1.5);
        assert_eq!(point.curvature, 0.0);
        assert_eq!(point.curvature_rate, 0.0);
        assert_eq!(point.cant, 0.0);
        assert_eq!(point.cant_rate, 0.0);
        assert_eq!(point.cant_accel, 0.0);
        assert_eq!(track.heading(s), 0.0);
    }
    assert!(track.curve_geometry().is_none());
    assert!(track.validate().is_ok());
}

#[test]
fn circular_track_is_uniform_with_asin_cant() {
    let track = paper_circle();
    let expected_cant = (PAPER_SUPERELEVATION / (2.0 * 0.7465)).asin();
    for s in [-500.0, -10.25, 0.0, 7.0, 2.0e4] {
        let point = track.point(s, 83.0, -0.4);
        assert_close(point.curvature, 1.0 / PAPER_RADIUS, 1e-18, "curvature");
        assert_close(point.cant, expected_cant, 1e-15, "cant");
        assert_eq!(point.curvature_rate, 0.0);
        assert_eq!(point.cant_rate, 0.0);
        assert_eq!(point.cant_accel, 0.0);
    }
    // A left-hand curve: negative curvature, the right (outer) rail is raised.
    let left = Track::circular(-PAPER_RADIUS, PAPER_SUPERELEVATION).expect("valid");
    assert_close(
        left.curvature(3.0),
        -1.0 / PAPER_RADIUS,
        1e-18,
        "left curvature",
    );
    assert_close(left.cant(3.0), -expected_cant, 1e-15, "left cant");
}

#[test]
fn linear_entry_transition_is_linear_and_continuous_at_both_ends() {
    let (lead_in, length) = (100.0, 300.0);
    let track =
        Track::with_entry(lead_in, length, PAPER_RADIUS, PAPER_SUPERELEVATION).expect("valid");
    let full_curvature = 1.0 / PAPER_RADIUS;
    let full_sine = PAPER_SUPERELEVATION / DEFAULT_RAIL_CENTRE_DISTANCE;
    for step in 0..=30 {
        let s = lead_in + length * f64::from(step) / 30.0;
        let fraction = (s - lead_in) / length;
        assert_close(
            track.curvature(s),
            full_curvature * fraction,
            1e-15,
            "linear curvature",
        );
        // The superelevation height, h = 2 d0 sin(φ), is the linear quantity.
        assert_close(
            track.cant(s).sin(),
            full_sine * fraction,
            1e-15,
            "linear cant",
        );
    }
    let epsilon = 1e-7;
    for boundary in [lead_in, lead_in + length] {
        let before = track.point(boundary - epsilon, 80.0, 0.0);
        let after = track.point(boundary + epsilon, 80.0, 0.0);
        assert_close(before.curvature, after.curvature, 1e-12, "curvature jump");
        assert_close(before.cant, after.cant, 1e-10, "cant jump");
        assert_close(
            track.heading(boundary - epsilon),
            track.heading(boundary + epsilon),
            1e-10,
            "heading jump",
        );
    }
    assert_eq!(track.curvature(lead_in - 1.0), 0.0);
    assert_eq!(track.cant(-20.0), 0.0);
    assert_close(track.curvature(1.0e4), full_curvature, 1e-18, "full curve");
}

#[test]
fn transition_derivatives_match_finite_differences() {
    // Interior points of every segment: lead-in, entry, circle, exit, straight after.
    let positions = [20.0, 60.0, 200.0, 349.0, 500.0, 760.0, 900.0, 949.0, 1200.0];
    let speed = 85.0;
    let acceleration = 0.7;
    let step = 1e-3;
    for shape in [TransitionShape::Linear, TransitionShape::Bloss] {
        let track = full_layout(shape);
        for &s in &positions {
            let point = track.point(s, speed, acceleration);
            let ahead = track.point(s + step, speed, acceleration);
            let behind = track.point(s - step, speed, acceleration);
            let d_curvature = (ahead.curvature - behind.curvature) / (2.0 * step);
            let d_cant = (ahead.cant - behind.cant) / (2.0 * step);
            let d2_cant = (ahead.cant - 2.0 * point.cant + behind.cant) / (step * step);
            let d_heading = (track.heading(s + step) - track.heading(s - step)) / (2.0 * step);
            let label = format!("{shape:?} at s = {s}");
            assert_close(
                point.curvature_rate,
                speed * d_curvature,
                1e-12,
                &format!("curvature rate, {label}"),
            );
            assert_close(
                point.cant_rate,
                speed * d_cant,
                1e-9,
                &format!("cant rate, {label}"),
            );
            assert_close(
                point.cant_accel,
                acceleration * d_cant + speed * speed * d2_cant,
                1e-5,
                &format!("cant acceleration, {label}"),
            );
            assert_close(
                d_heading,
                point.curvature,
                1e-12,
                &format!("heading slope, {label}"),
            );
        }
    }
}

#[test]
fn bloss_transition_has_continuous_slopes_and_linear_has_a_kink() {
    let bloss = full_layout(TransitionShape::Bloss);
    let linear = full_layout(TransitionShape::Linear);
    let epsilon = 1e-6;
    for boundary in [50.0, 350.0, 750.0, 950.0] {
        let before = bloss.point(boundary - epsilon, 80.0, 0.0);
        let after = bloss.point(boundary + epsilon, 80.0, 0.0);
        assert_close(
            before.curvature_rate,
            after.curvature_rate,
            1e-9,
            "Bloss κ'",
        );
        assert_close(before.cant_rate, after.cant_rate, 1e-7, "Bloss φ'");
    }
    let before = linear.point(50.0 - epsilon, 80.0, 0.0);
    let after = linear.point(50.0 + epsilon, 80.0, 0.0);
    assert_close(
        after.curvature_rate - before.curvature_rate,
        80.0 / (PAPER_RADIUS * 300.0),
        1e-12,
        "linear ramp slope jump",
    );
}

#[test]
fn exit_transition_returns_to_straight_and_heading_is_analytic() {
    for shape in [TransitionShape::Linear, TransitionShape::Bloss] {
        let track = full_layout(shape);
        let after = track.point(2000.0, 80.0, 0.0);
        assert_eq!(after.curvature, 0.0);
        assert_eq!(after.cant, 0.0);
        // Either ramp shape turns the track by half the full curve's rate over its length.
        let expected = (0.5 * 300.0 + 400.0 + 0.5 * 200.0) / PAPER_RADIUS;
        assert_close(track.heading(2000.0), expected, 1e-14, "total heading");
        assert_close(track.heading(10.0), 0.0, 0.0, "heading on the lead-in");
    }
}

#[test]
fn heading_on_a_circle_grows_as_s_over_r() {
    let track = paper_circle();
    for s in [-300.0, 0.0, 12.5, 4000.0] {
        assert_close(track.heading(s), s / PAPER_RADIUS, 1e-15, "heading");
        for l in [PRIMARY_HALF_LENGTH, SECONDARY_HALF_LENGTH, 17.5] {
            assert_close(
                track.heading_change(s - l, s),
                l / PAPER_RADIUS,
                1e-15,
                "heading change over l",
            );
        }
    }
}

#[test]
fn relative_tangent_yaw_follows_the_papers_alternating_sign() {
    let track = paper_circle();
    let points = track.vehicle_points(100.0, 80.0, 0.0, SECONDARY_HALF_LENGTH, PRIMARY_HALF_LENGTH);
    // (−1)^i Φ with Φ_ai = l_t/R, Φ_si = l_c/R: minus for the front (odd i), plus for the rear.
    let phi_a = PRIMARY_HALF_LENGTH / PAPER_RADIUS;
    let phi_s = SECONDARY_HALF_LENGTH / PAPER_RADIUS;
    let expected_wheelsets = [-phi_a, phi_a, -phi_a, phi_a];
    for (actual, expected) in points.wheelset_yaw_offsets.iter().zip(expected_wheelsets) {
        assert_close(*actual, expected, 1e-15, "wheelset yaw offset");
    }
    assert_close(points.frame_yaw_offsets[0], -phi_s, 1e-15, "front frame");
    assert_close(points.frame_yaw_offsets[1], phi_s, 1e-15, "rear frame");
    assert_close(
        track.relative_tangent_yaw(100.0 + SECONDARY_HALF_LENGTH, 100.0),
        -phi_s,
        1e-15,
        "relative tangent yaw of a body ahead",
    );
}

#[test]
fn vehicle_points_sit_at_the_body_positions() {
    // Entry transition starting under the vehicle: every body sees its own curvature.
    let track = Track::with_entry(95.0, 200.0, PAPER_RADIUS, PAPER_SUPERELEVATION).expect("ok");
    let s = 100.0;
    let points = track.vehicle_points(s, 70.0, 0.2, SECONDARY_HALF_LENGTH, PRIMARY_HALF_LENGTH);
    let wheelset_positions = [
        s + SECONDARY_HALF_LENGTH + PRIMARY_HALF_LENGTH,
        s + SECONDARY_HALF_LENGTH - PRIMARY_HALF_LENGTH,
        s - SECONDARY_HALF_LENGTH + PRIMARY_HALF_LENGTH,
        s - SECONDARY_HALF_LENGTH - PRIMARY_HALF_LENGTH,
    ];
    for (point, position) in points.wheelsets.iter().zip(wheelset_positions) {
        assert_eq!(*point, track.point(position, 70.0, 0.2));
    }
    assert_eq!(
        points.frames[0],
        track.point(s + SECONDARY_HALF_LENGTH, 70.0, 0.2)
    );
    assert_eq!(
        points.frames[1],
        track.point(s - SECONDARY_HALF_LENGTH, 70.0, 0.2)
    );
    assert_eq!(points.car_body, track.point(s, 70.0, 0.2));
    // The rear bogie is still on the straight, the front one already in the transition.
    assert_eq!(points.wheelsets[2].curvature, 0.0);
    assert_eq!(points.wheelsets[3].curvature, 0.0);
    assert!(points.wheelsets[0].curvature > points.wheelsets[1].curvature);
    assert!(points.wheelsets[1].curvature > 0.0);
}

#[test]
fn balance_speed_of_the_papers_curve_is_about_175_kmh() {
    let curve = *paper_circle().curve_geometry().expect("a curve");
    let balance = curve
        .balance_speed(DEFAULT_GRAVITY)
        .expect("positive superelevation");
    let kmh = balance * 3.6;
    assert!((170.0..180.0).contains(&kmh), "balance speed {kmh} km/h");
    // The engineering form with h/(2 d0) in place of tan φ.
    let engineering = (DEFAULT_GRAVITY * PAPER_RADIUS * PAPER_SUPERELEVATION
        / DEFAULT_RAIL_CENTRE_DISTANCE)
        .sqrt();
    assert!((balance / engineering - 1.0).abs() < 1e-3);
    assert_close(
        curve.uncompensated_lateral_acceleration(balance, DEFAULT_GRAVITY),
        0.0,
        1e-12,
        "no lateral acceleration at balance",
    );
    assert!(curve.uncompensated_lateral_acceleration(1.2 * balance, DEFAULT_GRAVITY) > 0.0);
    assert!(curve.uncompensated_lateral_acceleration(0.8 * balance, DEFAULT_GRAVITY) < 0.0);
    assert!(curve.cant_deficiency(balance, DEFAULT_GRAVITY).abs() < 1e-4);
    assert!(curve.cant_deficiency(300.0 / 3.6, DEFAULT_GRAVITY) > 0.0);
    let negative = CurveGeometry::new(PAPER_RADIUS, -0.02).expect("valid");
    assert!(negative.balance_speed(DEFAULT_GRAVITY).is_none());
}

#[test]
fn cant_deficiency_matches_the_en13803_rule_of_thumb() {
    // I [mm] = 11.8 V² / R − D with V in km/h, R in m, D in mm for a 1500 mm cant base.
    let curve = CurveGeometry {
        radius: 3000.0,
        superelevation: 0.11,
        rail_centre_distance: 1.5,
    };
    let speed_kmh: f64 = 250.0;
    let rule_mm = 11.8 * speed_kmh * speed_kmh / 3000.0 - 110.0;
    let computed_mm = 1000.0 * curve.cant_deficiency(speed_kmh / 3.6, 9.81);
    assert_close(computed_mm, rule_mm, 0.3, "cant deficiency (mm)");
}

fn expect_error(result: Result<Track, TrackError>, field: &str, allowed: &str) {
    match result {
        Ok(track) => panic!("{track:?} was accepted, expected an error on `{field}`"),
        Err(error) => {
            assert_eq!(error.field, field);
            let message = error.to_string();
            assert!(
                message.contains(field),
                "message `{message}` lacks the field"
            );
            assert!(
                message.contains(allowed),
                "message `{message}` lacks `{allowed}`"
            );
        }
    }
}

#[test]
fn validation_names_the_field_and_the_allowed_range() {
    expect_error(Track::circular(50.0, 0.06), "radius", "100 m");
    expect_error(Track::circular(-99.0, 0.0), "radius", "100 m");
    expect_error(Track::circular(f64::NAN, 0.06), "radius", "100 m");
    expect_error(Track::circular(f64::INFINITY, 0.0), "radius", "straight");
    expect_error(Track::circular(6000.0, 0.25), "superelevation", "0.2 m");
    expect_error(Track::circular(6000.0, f64::NAN), "superelevation", "0.2 m");
    expect_error(
        Track::with_entry(-1.0, 100.0, 6000.0, 0.06),
        "lead_in",
        ">= 0 m",
    );
    expect_error(
        Track::with_entry(0.0, f64::NAN, 6000.0, 0.06),
        "entry_transition",
        ">= 0 m",
    );
    let mut layout = CurveLayout {
        curve: CurveGeometry::new(6000.0, 0.06).expect("valid"),
        lead_in: 0.0,
        entry_transition: 100.0,
        curve_length: Some(f64::INFINITY),
        exit_transition: 50.0,
        shape: TransitionShape::Linear,
    };
    expect_error(Track::with_layout(layout), "curve_length", "finite");
    layout.curve_length = Some(10.0);
    layout.exit_transition = -3.0;
    expect_error(Track::with_layout(layout), "exit_transition", ">= 0 m");
    layout.exit_transition = 3.0;
    layout.curve.rail_centre_distance = 0.1;
    expect_error(
        Track::with_layout(layout),
        "rail_centre_distance",
        ">= 0.5 and <= 2 m",
    );
    layout.curve.rail_centre_distance = DEFAULT_RAIL_CENTRE_DISTANCE;
    assert!(Track::with_layout(layout).is_ok());
    // Abrupt (zero-length) transitions are allowed.
    assert!(Track::with_entry(0.0, 0.0, 6000.0, 0.06).is_ok());
}

#[test]
fn track_round_trips_through_toml_and_json() {
    let text = r#"
        kind = "transition"
        lead_in = 100.0
        entry_transition = 300.0
        shape = "bloss"
        [curve]
        radius = 6000.0
        superelevation = 0.06
    "#;
    let track: Track = toml::from_str(text).expect("parses");
    assert!(track.validate().is_ok());
    match track {
        Track::Transition(layout) => {
            assert_eq!(
                layout.curve.rail_centre_distance,
                DEFAULT_RAIL_CENTRE_DISTANCE
            );
            assert_eq!(layout.curve_length, None);
            assert_eq!(layout.shape, TransitionShape::Bloss);
        }
        other => panic!("parsed as {other:?}"),
    }
    for original in [track, paper_circle(), Track::straight()] {
        let json = serde_json::to_string(&original).expect("serialises");
        let back: Track = serde_json::from_str(&json).expect("deserialises");
        assert_eq!(back, original);
        let toml_text = toml::to_string(&original).expect("serialises");
        let back: Track = toml::from_str(&toml_text).expect("deserialises");
        assert_eq!(back, original);
    }
    let typo = r#"{"kind":"circular","radius":6000.0,"superelevation":0.06,"cant":0.1}"#;
    assert!(serde_json::from_str::<Track>(typo).is_err());
}

// ---------------------------------------------------------------------------------------------
// Aerodynamics

/// Table 2 as printed: (v_f, C_L, C_C, C_Mx, C_My, C_Mz).
const TABLE2: [(f64, f64, f64, f64, f64, f64); 4] = [
    (10.7, -0.02797, 0.33856, 0.04379, -0.058333, -0.75349),
    (5.4, -0.10082, 0.1358, 0.01717, -0.24503, -0.74366),
    (-5.4, -0.10082, -0.1358, -0.01717, -0.24503, 0.74366),
    (-10.7, -0.02797, -0.33856, -0.04379, -0.058333, 0.75349),
];

fn printed(row: (f64, f64, f64, f64, f64, f64)) -> AeroCoefficients {
    AeroCoefficients {
        lift: row.1,
        side: row.2,
        roll: row.3,
        pitch: row.4,
        yaw: row.5,
    }
}

#[test]
fn named_cases_reproduce_table2_and_section_4_1() {
    let wind_cases = [
        PaperAeroCase::CentrifugalHigh,
        PaperAeroCase::CentrifugalLow,
        PaperAeroCase::CentripetalLow,
        PaperAeroCase::CentripetalHigh,
    ];
    for (case, row) in wind_cases.into_iter().zip(TABLE2) {
        assert_eq!(case.crosswind_speed(), row.0);
        assert_eq!(case.coefficients(), printed(row));
        // The paper holds each condition's coefficients over its whole speed sweep.
        for train_speed in [50.0, 80.0, 110.0] {
            assert_eq!(case.model().coefficients(train_speed, row.0), printed(row));
        }
    }
    assert_eq!(
        PaperAeroCase::PositiveLift.coefficients(),
        AeroCoefficients::lift_only(0.11563)
    );
    assert_eq!(
        PaperAeroCase::NegativeLift.coefficients(),
        AeroCoefficients::lift_only(-0.12441)
    );
    assert_eq!(PaperAeroCase::NoAero.model(), AeroModel::None);
    for case in PaperAeroCase::ALL {
        assert!(case.model().validate().is_ok());
    }
}

#[test]
fn crosswind_table_reproduces_table2_exactly_at_its_nodes() {
    let table = CrosswindTable::paper_table2();
    assert!(table.validate().is_ok());
    for row in TABLE2 {
        assert_eq!(
            table.coefficients(DEFAULT_REFERENCE_TRAIN_SPEED, row.0),
            printed(row),
            "v_f = {}",
            row.0
        );
    }
    // The same yaw angle at another train speed gives the same coefficients.
    let doubled = table.coefficients(2.0 * DEFAULT_REFERENCE_TRAIN_SPEED, 2.0 * 5.4);
    let reference = printed(TABLE2[1]);
    for (a, b) in [
        (doubled.lift, reference.lift),
        (doubled.side, reference.side),
        (doubled.roll, reference.roll),
        (doubled.pitch, reference.pitch),
        (doubled.yaw, reference.yaw),
    ] {
        assert_close(a, b, 1e-12, "same yaw angle");
    }
}

#[test]
fn odd_coefficients_flip_with_the_wind_and_even_ones_do_not() {
    // Table 2 itself is mirror-symmetric.
    assert_eq!(printed(TABLE2[0]).mirrored(), printed(TABLE2[3]));
    assert_eq!(printed(TABLE2[1]).mirrored(), printed(TABLE2[2]));
    let table = CrosswindTable::paper_table2();
    for train_speed in [30.0, 70.0, 83.0, 120.0] {
        for step in 0..=80 {
            let wind = 0.25 * f64::from(step);
            let centrifugal = table.coefficients(train_speed, wind);
            let centripetal = table.coefficients(train_speed, -wind);
            assert_eq!(centripetal.side, -centrifugal.side);
            assert_eq!(centripetal.roll, -centrifugal.roll);
            assert_eq!(centripetal.yaw, -centrifugal.yaw);
            assert_eq!(centripetal.lift, centrifugal.lift);
            assert_eq!(centripetal.pitch, centrifugal.pitch);
        }
    }
    let still = table.coefficients(80.0, 0.0);
    assert_eq!(still.side, 0.0);
    assert_eq!(still.roll, 0.0);
    assert_eq!(still.yaw, 0.0);
    assert_eq!(still.lift, table.still_air_lift);
    assert_eq!(still.pitch, table.still_air_pitch);
}

#[test]
fn loads_follow_equation_11() {
    let params = AeroParameters::default();
    let coefficients = printed(TABLE2[0]);
    let (v, u) = (80.0, 10.7);
    let loads = params.loads(&coefficients, v, u);
    let q = 0.5 * 1.225 * (v * v + u * u);
    assert_close(loads.side_force, q * 10.0 * 0.33856, 1e-9, "F_y");
    assert_close(loads.lift_force, q * 10.0 * -0.02797, 1e-9, "F_z");
    assert_close(loads.pitch_moment, q * 30.0 * -0.058333, 1e-9, "M_y");
    // Table-2 convention: roll and yaw coefficients map with a sign change (see the docs).
    assert_close(loads.roll_moment, -q * 30.0 * 0.04379, 1e-9, "M_x");
    assert_close(loads.yaw_moment, q * 30.0 * 0.75349, 1e-9, "M_z");
    assert_close(dynamic_pressure(1.225, v, u), q, 1e-12, "dynamic pressure");

    let body_axes = AeroParameters {
        moment_signs: MomentSignConvention::BodyAxes,
        ..params
    };
    let literal = body_axes.loads(&coefficients, v, u);
    assert_eq!(literal.side_force, loads.side_force);
    assert_eq!(literal.lift_force, loads.lift_force);
    assert_eq!(literal.pitch_moment, loads.pitch_moment);
    assert_eq!(literal.roll_moment, -loads.roll_moment);
    assert_eq!(literal.yaw_moment, -loads.yaw_moment);
}

#[test]
fn loads_scale_with_relative_wind_density_area_and_length() {
    let model = PaperAeroCase::CentrifugalHigh.model();
    let base_params = AeroParameters::default();
    let base = model.loads(&base_params, 60.0, 10.7);
    let as_array = |l: railhunt::aero::AeroLoads| {
        [
            l.side_force,
            l.lift_force,
            l.roll_moment,
            l.pitch_moment,
            l.yaw_moment,
        ]
    };
    let base_values = as_array(base);
    // v² + U² doubled: 60² + 10.7² → sqrt(2 (60² + 10.7²)) at the same U.
    let faster = (2.0 * (60.0_f64.powi(2) + 10.7_f64.powi(2)) - 10.7_f64.powi(2)).sqrt();
    for (scaled, reference) in as_array(model.loads(&base_params, faster, 10.7))
        .iter()
        .zip(base_values)
    {
        assert_close(*scaled, 2.0 * reference, 1e-9 * reference.abs(), "v² + U²");
    }
    let denser = AeroParameters {
        air_density: 2.0 * base_params.air_density,
        ..base_params
    };
    let larger = AeroParameters {
        reference_area: 3.0 * base_params.reference_area,
        ..base_params
    };
    let longer = AeroParameters {
        reference_length: 0.5 * base_params.reference_length,
        ..base_params
    };
    let checks = [
        (denser, [2.0; 5]),
        (larger, [3.0; 5]),
        (longer, [1.0, 1.0, 0.5, 0.5, 0.5]),
    ];
    for (params, factors) in checks {
        let values = as_array(model.loads(&params, 60.0, 10.7));
        for ((value, reference), factor) in values.iter().zip(base_values).zip(factors) {
            assert_close(
                *value,
                factor * reference,
                1e-12 * reference.abs(),
                "parameter scaling",
            );
        }
    }
}

#[test]
fn no_aero_gives_exactly_zero_and_lift_cases_only_lift() {
    let params = AeroParameters::default();
    for (v, u) in [(0.0, 0.0), (83.0, 0.0), (83.0, 10.7)] {
        let loads = AeroModel::None.loads(&params, v, u);
        assert_eq!(loads, railhunt::aero::AeroLoads::default());
        assert_eq!(loads.side_force, 0.0);
    }
    for (case, upward) in [
        (PaperAeroCase::PositiveLift, true),
        (PaperAeroCase::NegativeLift, false),
    ] {
        let loads = case.model().loads(&params, 80.0, case.crosswind_speed());
        assert_eq!(loads.side_force, 0.0);
        assert_eq!(loads.roll_moment, 0.0);
        assert_eq!(loads.pitch_moment, 0.0);
        assert_eq!(loads.yaw_moment, 0.0);
        // Positive lift acts upwards (+z) and so unloads the wheels.
        assert_eq!(loads.lift_force > 0.0, upward);
    }
}

#[test]
fn centrifugal_wind_pushes_outwards_and_acts_above_and_ahead_of_the_centre() {
    let params = AeroParameters::default();
    // Centre of pressure of the side force relative to the car-body centre of gravity:
    // M_x = −z_cp F_y, M_z = x_cp F_y.
    let centre_of_pressure = |case: PaperAeroCase| {
        let loads = case.model().loads(&params, 80.0, case.crosswind_speed());
        assert!(loads.side_force > 0.0, "towards the outer rail (+y)");
        (
            -loads.roll_moment / loads.side_force,
            loads.yaw_moment / loads.side_force,
        )
    };
    let (height_high, ahead_high) = centre_of_pressure(PaperAeroCase::CentrifugalHigh);
    let (height_low, ahead_low) = centre_of_pressure(PaperAeroCase::CentrifugalLow);
    // Above the centre of gravity and inside a car body (about 3.7 m high, 25 m long) at the
    // strongest wind; the 5.4 m/s row has a yaw coefficient as large as the 10.7 m/s one with
    // less than half the side force, so only its sign is checked.
    assert!(
        height_high > 0.0 && height_high < 2.0,
        "height {height_high} m"
    );
    assert!(
        ahead_high > 0.0 && ahead_high < 12.5,
        "{ahead_high} m ahead"
    );
    assert!(
        height_low > 0.0 && height_low < 2.0,
        "height {height_low} m"
    );
    assert!(ahead_low > 0.0, "{ahead_low} m ahead");
    let centripetal = PaperAeroCase::CentripetalHigh
        .model()
        .loads(&params, 80.0, -10.7);
    assert!(centripetal.side_force < 0.0);
    assert!(centripetal.roll_moment > 0.0, "rolled towards −y (leeward)");
    assert!(centripetal.yaw_moment < 0.0, "nose turned downwind (−y)");
}

#[test]
fn interpolation_is_continuous_and_monotone_between_nodes() {
    let table = CrosswindTable::paper_table2();
    let v = DEFAULT_REFERENCE_TRAIN_SPEED;
    let components = |c: AeroCoefficients| [c.lift, c.side, c.roll, c.pitch, c.yaw];
    // Continuity: no jump between neighbouring wind speeds, across every node and U = 0.
    let step = 1e-3;
    let mut previous = components(table.coefficients(v, -20.0));
    let mut wind = -20.0;
    while wind < 20.0 {
        wind += step;
        let current = components(table.coefficients(v, wind));
        for (a, b) in current.iter().zip(previous) {
            assert!((a - b).abs() < 1e-3, "jump {} at U = {wind}", a - b);
        }
        previous = current;
    }
    // Monotone between nodes, without overshoot, on both sides of still air.
    let nodes = [-10.7, -5.4, 0.0, 5.4, 10.7];
    for pair in nodes.windows(2) {
        let (start, end) = (pair[0], pair[1]);
        let start_values = components(table.coefficients(v, start));
        let end_values = components(table.coefficients(v, end));
        let mut last = start_values;
        for k in 1..=200 {
            let u = start + (end - start) * f64::from(k) / 200.0;
            let values = components(table.coefficients(v, u));
            for i in 0..5 {
                let rising = end_values[i] >= start_values[i];
                let ok = if rising {
                    values[i] >= last[i] - 1e-15
                } else {
                    values[i] <= last[i] + 1e-15
                };
                assert!(ok, "component {i} not monotone at U = {u}");
                let low = start_values[i].min(end_values[i]) - 1e-15;
                let high = start_values[i].max(end_values[i]) + 1e-15;
                assert!((low..=high).contains(&values[i]), "overshoot at U = {u}");
            }
            last = values;
        }
    }
}

#[test]
fn coefficients_are_held_beyond_the_last_node() {
    let table = CrosswindTable::paper_table2();
    let last = printed(TABLE2[0]);
    for wind in [10.7, 12.0, 25.0] {
        assert_eq!(
            table.coefficients(DEFAULT_REFERENCE_TRAIN_SPEED, wind),
            last
        );
        assert_eq!(
            table.coefficients(DEFAULT_REFERENCE_TRAIN_SPEED, -wind),
            last.mirrored()
        );
    }
    // At standstill any crosswind is at 90° yaw: beyond the table.
    assert_eq!(table.coefficients(0.0, 3.0), last);
    assert_close(
        relative_wind_yaw(0.0, 3.0),
        std::f64::consts::FRAC_PI_2,
        0.0,
        "yaw",
    );
    assert_eq!(relative_wind_yaw(80.0, 0.0), 0.0);
}

#[test]
fn aero_validation_names_the_field_and_the_allowed_range() {
    let bad_density = AeroParameters {
        air_density: 0.0,
        ..AeroParameters::default()
    };
    let error = bad_density.validate().expect_err("rejected");
    assert_eq!(error.field, "air_density");
    assert!(error.to_string().contains(">= 0.1 and <= 2 kg/m³"));
    let bad_area = AeroParameters {
        reference_area: f64::NAN,
        ..AeroParameters::default()
    };
    assert_eq!(
        bad_area.validate().expect_err("rejected").field,
        "reference_area"
    );
    let bad_length = AeroParameters {
        reference_length: -3.0,
        ..AeroParameters::default()
    };
    assert!(bad_length
        .validate()
        .expect_err("rejected")
        .to_string()
        .contains("> 0 and <= 100 m"));
    assert!(AeroParameters::default().validate().is_ok());

    let mut table = CrosswindTable::paper_table2();
    table.points.swap(0, 1);
    let error = table.validate().expect_err("unsorted");
    assert_eq!(error.field, "points[1].crosswind_speed");
    assert!(error.to_string().contains("strictly increasing"));
    let mut table = CrosswindTable::paper_table2();
    table.points[0].coefficients.side = f64::NAN;
    assert_eq!(
        table.validate().expect_err("NaN").field,
        "points[0].coefficients.side"
    );
    table.points.clear();
    assert_eq!(table.validate().expect_err("empty").field, "points");
    let constant = AeroModel::Constant(AeroCoefficients::lift_only(f64::INFINITY));
    assert_eq!(constant.validate().expect_err("infinite").field, "lift");
}

#[test]
fn aero_configuration_round_trips_through_toml() {
    let text = r#"
        kind = "crosswind_table"
        reference_train_speed = 83.0
        still_air_lift = -0.1
        still_air_pitch = -0.2
        [[points]]
        crosswind_speed = 5.0
        coefficients = { side = 0.1, yaw = -0.5 }
    "#;
    let model: AeroModel = toml::from_str(text).expect("parses");
    assert!(model.validate().is_ok());
    let expected = AeroModel::CrosswindTable(CrosswindTable {
        reference_train_speed: 83.0,
        still_air_lift: -0.1,
        still_air_pitch: -0.2,
        points: vec![CrosswindPoint {
            crosswind_speed: 5.0,
            coefficients: AeroCoefficients {
                side: 0.1,
                yaw: -0.5,
                ..AeroCoefficients::ZERO
            },
        }],
    });
    assert_eq!(model, expected);
    for original in [
        expected,
        AeroModel::None,
        PaperAeroCase::CentripetalLow.model(),
        AeroModel::CrosswindTable(CrosswindTable::paper_table2()),
    ] {
        let text = toml::to_string(&original).expect("serialises");
        let back: AeroModel = toml::from_str(&text).expect("deserialises");
        assert_eq!(back, original);
    }
    let params: AeroParameters =
        toml::from_str("air_density = 1.2\nreference_area = 11.0\nreference_length = 3.5")
            .expect("parses");
    assert_eq!(params.moment_signs, MomentSignConvention::Table2);
    let case: PaperAeroCase = serde_json::from_str("\"centrifugal_10_7\"").expect("parses");
    assert_eq!(case, PaperAeroCase::CentrifugalHigh);
}
