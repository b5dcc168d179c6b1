//! Physics of the quasi-elastic contact (`src/contact/elastic.rs`, `docs/contact.md`): Hertz's
//! law for an isolated contact, the rigid limit of a vanishing load, continuity where the rigid
//! contact point jumps, equilibrium of the reference load, and the table built on it.

mod common;
use common::{conical_wheel, crowned_rail};
use railhunt::contact::conicity::equivalent_conicity;
use railhunt::contact::elastic::{hertz_approach, hertz_approach_coefficient};
use railhunt::contact::setup::ContactSetup;
use railhunt::contact::setup::{ContactModel, QuasiElasticParameters};
use railhunt::contact::solution::QuasiElasticSample;
use railhunt::contact::solver::ContactSolver;
use railhunt::contact::table::{ContactTable, TableRange};
use railhunt::profile::builtin::{
    en15302_rail_s_uic519a, en15302_wheel, s1002_wheel, uic60_rail_1in40, En15302Wheel,
};

/// The paper's static axle load (Appendix B as read in docs/paper-corrections.md C11), N.
const AXLE_LOAD: f64 = 1.1e5;

fn with_load(setup: ContactSetup, axle_load: f64) -> ContactSetup {
    ContactSetup {
        contact_model: ContactModel::QuasiElastic(QuasiElasticParameters {
            axle_load,
            ..QuasiElasticParameters::default()
        }),
        ..setup
    }
}

fn rigid(setup: ContactSetup) -> ContactSetup {
    ContactSetup {
        contact_model: ContactModel::Rigid,
        ..setup
    }
}

fn s1002_solver(setup: &ContactSetup) -> ContactSolver {
    let wheel = s1002_wheel().expect("shipped wheel");
    let rail = uic60_rail_1in40().expect("shipped rail");
    ContactSolver::new(setup, &wheel, &wheel, &rail, &rail).expect("solver")
}

/// The EN 15302 reference setup (rail S-UIC519-A) with the quasi-elastic model.
fn en15302_solver(wheel: En15302Wheel) -> ContactSolver {
    let wheel = en15302_wheel(wheel).expect("shipped wheel");
    let rail = en15302_rail_s_uic519a().expect("shipped rail");
    let setup = ContactSetup {
        contact_model: ContactModel::default(),
        ..ContactSetup::en15302_reference()
    };
    ContactSolver::new(&setup, &wheel, &wheel, &rail, &rail).expect("solver")
}

/// Upright rails, wheel radius 0.46 m.
fn upright_setup() -> ContactSetup {
    ContactSetup {
        rail_inclination: 0.0,
        rail_profile_inclination: 0.0,
        wheel_radius_left: 0.46,
        wheel_radius_right: 0.46,
        ..ContactSetup::european()
    }
}

fn cone_solver(setup: &ContactSetup, slope: f64, crown: f64) -> ContactSolver {
    let wheel = conical_wheel(slope);
    let rail = crowned_rail(crown, 25e-3);
    ContactSolver::new(setup, &wheel, &wheel, &rail, &rail).expect("solver")
}

fn delta_r(sample: &QuasiElasticSample) -> f64 {
    sample.contact.left.rolling_radius - sample.contact.right.rolling_radius
}

#[test]
fn the_approach_coefficient_matches_the_elliptic_integral_table() {
    let table = include_str!("../resources/contact-tables/hertz_m_n_computed.csv");
    let mut rows = 0;
    for line in table.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let columns: Vec<f64> = line
            .split(',')
            .map(|c| c.trim().parse().expect("number"))
            .collect();
        let (ratio, expected) = (columns[1], columns[6]);
        let r = hertz_approach_coefficient(ratio).expect("valid ratio");
        // The table has five significant digits (its last row is 2·10⁻⁴ off its own m, n).
        assert!(
            (r / expected - 1.0).abs() < 3e-4,
            "B/A = {ratio}: r = {r}, table {expected}"
        );
        rows += 1;
    }
    assert!(rows >= 20);
    assert!(hertz_approach_coefficient(0.5).is_err());
    assert!(hertz_approach_coefficient(f64::NAN).is_err());
}

#[test]
fn the_sphere_on_a_plane_gives_the_classical_approach() {
    // Johnson (1985) §4.2: δ = (9N²/(16 R E*²))^{1/3}, E* = E/(2(1 − ν²)), for equal spheres
    // of relative radius R (A = B = 1/(2R)).
    let (e, nu, radius, load): (f64, f64, f64, f64) = (2.1e11, 0.3, 0.5, 5e4);
    let e_star = e / (2.0 * (1.0 - nu * nu));
    let expected = (9.0 * load * load / (16.0 * radius * e_star * e_star)).cbrt();
    let curvature = 0.5 / radius;
    let delta = hertz_approach(load, curvature, curvature, e, nu).expect("valid");
    assert!(
        (delta / expected - 1.0).abs() < 1e-12,
        "{delta} vs {expected}"
    );
}

#[test]
fn an_isolated_contact_carries_the_load_with_the_hertz_approach() {
    // A cone of slope γ on a circular crown of radius R: one contact per wheel with the
    // relative curvatures A = cos γ/(2 r), B = 1/(2R). Each wheel carries W/2 vertically, so
    // the normal load is W/(2 cos γ) and the wheelset sinks by the vertical approach δ/cos γ.
    // (The contact lies 7.5 mm from the crown's centre and the patch, 13 mm wide at the axle
    // load, stays on the 25 mm half-width crown.)
    let (slope, crown) = (0.025, 0.3);
    let setup = upright_setup();
    let rigid_solver = cone_solver(&rigid(setup), slope, crown);
    let centred = rigid_solver.solve(0.0, 0.0).expect("rigid contact");
    let angle = slope.atan();
    let longitudinal = angle.cos() / (2.0 * centred.left.rolling_radius);
    let lateral = 0.5 / crown;
    let parameters = QuasiElasticParameters::default();
    for load in [1e3, AXLE_LOAD] {
        let solver = cone_solver(&with_load(setup, load), slope, crown);
        let sample = solver.solve_quasi_elastic(0.0, 0.0).expect("quasi-elastic");
        let normal = 0.5 * load / angle.cos();
        let hertz = hertz_approach(
            normal,
            longitudinal,
            lateral,
            parameters.young_modulus,
            parameters.poisson_ratio,
        )
        .expect("Hertz")
            / angle.cos();
        let sunk = centred.axle_height - sample.contact.axle_height;
        assert!(
            (sunk / hertz - 1.0).abs() < 1e-3,
            "W = {load} N: the wheelset sinks {sunk:.4e} m, Hertz {hertz:.4e} m"
        );
        assert!((sample.left.approach / hertz - 1.0).abs() < 1e-3);
        for wheel in [sample.left, sample.right] {
            assert!((wheel.vertical_load / (0.5 * load) - 1.0).abs() < 1e-8);
            assert!((wheel.normal_load / normal - 1.0).abs() < 1e-3);
            assert_eq!(wheel.patches, 1);
        }
        // The symmetric patch of a straight cone has its centre at the rigid contact point.
        assert!((sample.contact.left.contact_angle - angle).abs() < 1e-4);
        assert!(
            (sample.contact.left.wheel_position - centred.left.wheel_position).abs() < 2e-5,
            "equivalent contact {} vs rigid {}",
            sample.contact.left.wheel_position,
            centred.left.wheel_position
        );
    }
}

#[test]
fn a_vanishing_load_recovers_the_rigid_contact() {
    let setup = ContactSetup::european();
    let rigid_solver = s1002_solver(&rigid(setup));
    let rigid_table = ContactTable::build(&rigid_solver, TableRange::default()).expect("table");
    let near_jump = |y: f64| {
        rigid_table
            .jumps()
            .iter()
            .any(|j| (j.lateral_displacement - y).abs() < 0.1e-3)
    };
    let worst = |load: f64, tread_only: bool| -> [f64; 3] {
        let solver = s1002_solver(&with_load(setup, load));
        let mut worst = [0.0f64; 3];
        for k in -230..=230 {
            let y = k as f64 * 0.05e-3 + 0.0123e-3;
            if near_jump(y) || (tread_only && y.abs() > 4e-3) {
                continue;
            }
            let exact = rigid_table.rigid_lookup(y).expect("in range").contact;
            let rigid_contact = rigid_solver.solve(y, exact.roll).expect("rigid");
            let sample = solver
                .solve_quasi_elastic(y, rigid_contact.roll)
                .expect("quasi-elastic");
            let rigid_delta_r =
                rigid_contact.left.rolling_radius - rigid_contact.right.rolling_radius;
            let errors = [
                (delta_r(&sample) - rigid_delta_r).abs(),
                (sample.contact.roll - rigid_contact.roll).abs() * 0.43,
                (sample.contact.left.contact_angle - rigid_contact.left.contact_angle).abs(),
            ];
            for (w, e) in worst.iter_mut().zip(errors) {
                *w = w.max(e);
            }
        }
        worst
    };
    // Everywhere away from the jumps, including the steep flange, within a few micrometres
    // (what remains at 1 N is the interpolation between the wheel's 0.2 mm grid nodes on the
    // flange).
    let everywhere = worst(1.0, false);
    eprintln!(
        "rigid limit at 1 N: Δr {:.3e} m, r0·φ {:.3e} m, δ {:.3e} rad",
        everywhere[0], everywhere[1], everywhere[2]
    );
    assert!(
        everywhere[0] < 5e-6,
        "Δr differs by {:.3e} m",
        everywhere[0]
    );
    assert!(
        everywhere[1] < 1e-6,
        "r0·φ differs by {:.3e} m",
        everywhere[1]
    );
    assert!(
        everywhere[2] < 5e-3,
        "contact angle differs by {:.3e} rad",
        everywhere[2]
    );
    // On the tread the difference vanishes with the load like the approach (∝ W^{2/3}).
    let tread_small = worst(1.0, true);
    let tread_large = worst(1e3, true);
    assert!(
        tread_small[0] < 0.1e-6,
        "tread Δr at 1 N: {:.3e} m",
        tread_small[0]
    );
    assert!(
        tread_small[0] < 0.1 * tread_large[0],
        "tread Δr differences: 1 N {:.3e} m, 1 kN {:.3e} m",
        tread_small[0],
        tread_large[0]
    );
}

#[test]
fn the_rolling_radius_slopes_of_the_rigid_limit_agree() {
    let setup = ContactSetup::european();
    let rigid_solver = s1002_solver(&rigid(setup));
    let solver = s1002_solver(&with_load(setup, 1.0));
    let h = 20e-6;
    for y in [-3.5e-3, -2e-3, -1e-3, 1.5e-3, 2.5e-3, 3.5e-3] {
        let rigid_at = |y: f64| {
            let c = rigid_solver.solve(y, 0.0).expect("rigid");
            c.left.rolling_radius - c.right.rolling_radius
        };
        let elastic_at = |y: f64| delta_r(&solver.solve_quasi_elastic(y, 0.0).expect("elastic"));
        let rigid_slope = (rigid_at(y + h) - rigid_at(y - h)) / (2.0 * h);
        let elastic_slope = (elastic_at(y + h) - elastic_at(y - h)) / (2.0 * h);
        assert!(
            (elastic_slope / rigid_slope - 1.0).abs() < 0.01,
            "y = {y}: dΔr/dy {elastic_slope} vs rigid {rigid_slope}"
        );
    }
}

/// Scans the quasi-elastic solution over ±12 mm with continuation and checks that it has no
/// jump: the largest changes between neighbouring displacements shrink in proportion when the
/// step is refined a hundredfold around them (a jump keeps its size).
fn assert_continuous(name: &str, solver: &ContactSolver) {
    let step = 4e-6;
    let quantities = |s: &QuasiElasticSample| {
        let c = &s.contact;
        [
            c.left.rolling_radius,
            c.right.rolling_radius,
            c.roll * 0.45,
            c.axle_height,
            c.left.wheel_position,
            c.right.wheel_position,
            c.left.contact_angle * 0.01,
            c.right.contact_angle * 0.01,
        ]
    };
    let mut largest: Vec<(f64, f64)> = Vec::new();
    for direction in [1.0, -1.0] {
        let mut previous = solver.solve_quasi_elastic(0.0, 0.0).expect("centre");
        for k in 1..=3000 {
            let y = direction * k as f64 * step;
            let current = solver
                .solve_quasi_elastic(y, previous.contact.roll)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            let change = quantities(&current)
                .iter()
                .zip(quantities(&previous))
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // Steep stretches (the contact point sliding up to about a hundred times as fast
            // as the wheelset next to a two-point contact) are continuous if they shrink
            // with the step below; nothing may move by a millimetre in one step.
            assert!(
                change < 1e-3,
                "{name}: change {change:.3e} m between {:.4} and {:.4} mm",
                (y - direction * step) * 1e3,
                y * 1e3
            );
            largest.push((change, y - 0.5 * direction * step));
            previous = current;
        }
    }
    largest.sort_by(|a, b| b.0.total_cmp(&a.0));
    for &(change, centre) in largest.iter().take(6) {
        let fine = step / 100.0;
        let start = centre - 0.5 * step;
        let mut previous = solver
            .solve_quasi_elastic(start, 0.0)
            .expect("start of the zoom");
        let mut finest: f64 = 0.0;
        for k in 1..=100 {
            let current = solver
                .solve_quasi_elastic(start + k as f64 * fine, previous.contact.roll)
                .expect("zoom");
            let c = quantities(&current)
                .iter()
                .zip(quantities(&previous))
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            finest = finest.max(c);
            previous = current;
        }
        assert!(
            finest < 0.1 * change,
            "{name}: around {:.4} mm the change per {fine:.1e} m is {finest:.3e}, per {step:.1e} m {change:.3e}",
            centre * 1e3
        );
    }
}

#[test]
fn the_quasi_elastic_contact_of_s1002_on_uic60_is_continuous() {
    let solver = s1002_solver(&ContactSetup::european());
    assert_continuous("S1002/UIC60 1:40", &solver);
}

#[test]
fn the_quasi_elastic_contact_of_the_en15302_pairs_is_continuous() {
    for wheel in En15302Wheel::ALL {
        assert_continuous(wheel.label(), &en15302_solver(wheel));
    }
}

#[test]
fn the_default_table_is_quasi_elastic_and_keeps_the_rigid_jumps() {
    let solver = s1002_solver(&ContactSetup::european());
    let table = ContactTable::build(&solver, TableRange::default()).expect("table");
    assert!(matches!(table.model(), ContactModel::QuasiElastic(_)));
    // The rigid jumps of issue 2 are still reported, and they are real jumps of the rigid
    // contact point.
    assert!(!table.jumps().is_empty());
    for jump in table.jumps() {
        let moved = (jump.after.wheel_position - jump.before.wheel_position).abs();
        assert!(moved > 0.2e-3, "rigid jump of {moved} m");
    }
    // The functions of the equations of motion are the quasi-elastic ones: every sample
    // carries the reference load, and they pass the rigid jumps without one.
    assert_eq!(table.samples().len(), table.quasi_elastic_samples().len());
    for sample in table.quasi_elastic_samples() {
        let vertical = sample.left.vertical_load + sample.right.vertical_load;
        assert!((vertical / AXLE_LOAD - 1.0).abs() < 1e-8);
    }
    assert!(table.equations_only().jumps().is_empty());
    for jump in table.jumps() {
        let y = jump.lateral_displacement;
        let below = table.lookup(y - 1e-7).expect("in range").contact;
        let above = table.lookup(y + 1e-7).expect("in range").contact;
        let side = |c: &railhunt::contact::solution::WheelsetContact| match jump.side {
            railhunt::contact::table::Side::Left => c.left,
            railhunt::contact::table::Side::Right => c.right,
        };
        assert!((side(&above).wheel_position - side(&below).wheel_position).abs() < 1e-5);
        let rigid_below = table.rigid_lookup(y - 1e-7).expect("in range").contact;
        let rigid_above = table.rigid_lookup(y + 1e-7).expect("in range").contact;
        assert!(
            (side(&rigid_above).wheel_position - side(&rigid_below).wheel_position).abs() > 0.2e-3
        );
    }
}

#[test]
fn the_quasi_elastic_table_interpolates_the_solver_and_is_mirrored() {
    // Rolling radius and contact angle are the solver's, interpolated. Roll and axle height
    // are integrated from the contact angles (the workless constraint, tested below), so they
    // differ from the solver's equilibrium by the angles' inconsistency: measured 1.1e-5 rad
    // and 14 µm within ±5 mm, 5.4e-4 rad and 0.40 mm at the flange.
    let solver = s1002_solver(&ContactSetup::european());
    let table = ContactTable::build(&solver, TableRange::default()).expect("table");
    let mut worst = [0.0f64; 6];
    for k in -115..115 {
        let y = k as f64 * 0.1e-3 + 0.0417e-3;
        let interpolated = table.lookup(y).expect("in range").contact;
        let exact = solver
            .solve_quasi_elastic(y, interpolated.roll)
            .expect("solved")
            .contact;
        let on_tread = usize::from(y.abs() > 5e-3);
        let errors = [
            (exact.left.rolling_radius - interpolated.left.rolling_radius).abs(),
            (exact.left.contact_angle - interpolated.left.contact_angle).abs(),
        ];
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
        let roll = (exact.roll - interpolated.roll).abs();
        let height = (exact.axle_height - interpolated.axle_height).abs();
        worst[2 + 2 * on_tread] = worst[2 + 2 * on_tread].max(roll);
        worst[3 + 2 * on_tread] = worst[3 + 2 * on_tread].max(height);
        let mirrored = table.lookup(-y).expect("in range").contact;
        assert!((interpolated.left.rolling_radius - mirrored.right.rolling_radius).abs() < 1e-9);
        assert!((interpolated.roll + mirrored.roll).abs() < 1e-9);
        assert!((interpolated.axle_height - mirrored.axle_height).abs() < 1e-12);
    }
    assert!(
        worst[0] < 5e-6,
        "rolling radius within 5 µm: {:.2e}",
        worst[0]
    );
    assert!(
        worst[1] < 0.01,
        "contact angle within 0.01 rad: {:.2e}",
        worst[1]
    );
    assert!(
        worst[2] < 3e-5 && worst[3] < 3e-5,
        "within ±5 mm roll within 3e-5 rad, height within 30 µm: {:.2e}, {:.2e}",
        worst[2],
        worst[3]
    );
    assert!(
        worst[4] < 1e-3 && worst[5] < 1e-3,
        "beyond 5 mm roll within 1e-3 rad, height within 1 mm: {:.2e}, {:.2e}",
        worst[4],
        worst[5]
    );
}

#[test]
fn the_quasi_elastic_constraint_is_workless() {
    // A frictionless constraint does no work when each wheel's normal force N·(−σ sin δ, cos δ)
    // at the contact point (p_y, p_z) from the axle centre is orthogonal to the constrained
    // motion (1, Z′, Φ′):
    // cos δ·Z′ + (p_y cos δ + σ p_z sin δ)·Φ′ = σ sin δ. Checked between the table's nodes.
    let solver = s1002_solver(&ContactSetup::european());
    let table = ContactTable::build(&solver, TableRange::default()).expect("table");
    let tape_lateral = solver.tape_circle_lateral();
    // Largest residual within ±5 mm (tread) and beyond (flange root and flank).
    let mut worst = [0.0f64; 2];
    for k in -115..115 {
        let y = k as f64 * 0.1e-3 + 0.0417e-3;
        let region = usize::from(y.abs() > 5e-3);
        let look = table.lookup(y).expect("in range");
        let (c, roll_slope, height_slope) = (
            look.contact,
            look.roll_derivatives[0],
            look.height_derivatives[0],
        );
        let (sin_roll, cos_roll) = c.roll.sin_cos();
        for (sigma, side) in [(1.0, c.left), (-1.0, c.right)] {
            let a = tape_lateral + side.wheel_position;
            let r = side.rolling_radius;
            let point_y = sigma * a * cos_roll + r * sin_roll;
            let point_z = sigma * a * sin_roll - r * cos_roll;
            let (sin_angle, cos_angle) = side.contact_angle.sin_cos();
            // Power of the unit normal force per unit lateral speed (m/s per m/s).
            let residual = cos_angle * height_slope
                + (point_y * cos_angle + sigma * point_z * sin_angle) * roll_slope
                - sigma * sin_angle;
            worst[region] = worst[region].max(residual.abs());
        }
    }
    // Measured with the solver's roll and height: 3.1e-2 on the tread, 0.52 at the flange.
    // The integrated constraint meets the condition to the interpolation error of the
    // separately splined channels: 5.9e-5 on the tread, 6.4e-3 on the flange flank, where δ
    // rises from 0.4 to 1.2 rad within 0.7 mm.
    assert!(
        worst[0] < 5e-4,
        "workless residual on the tread {:e}",
        worst[0]
    );
    assert!(
        worst[1] < 2e-2,
        "workless residual at the flange {:e}",
        worst[1]
    );
}

#[test]
fn the_en15302_conicity_stays_rigid_and_the_quasi_elastic_one_is_available() {
    let amplitudes = [1e-3, 3e-3, 5e-3];
    let setup = ContactSetup::european();
    let elastic = ContactTable::build(&s1002_solver(&setup), TableRange::default()).expect("qe");
    let rigid_table =
        ContactTable::build(&s1002_solver(&rigid(setup)), TableRange::default()).expect("rigid");
    let from_elastic = equivalent_conicity(&elastic, &amplitudes, 0.43).expect("conicity");
    let from_rigid = equivalent_conicity(&rigid_table, &amplitudes, 0.43).expect("conicity");
    for (a, b) in from_elastic.iter().zip(&from_rigid) {
        assert!((a.equivalent_conicity - b.equivalent_conicity).abs() < 1e-12);
    }
    // For cones on a crown (one smooth contact, no jumps) the quasi-elastic conicity is the
    // rigid one: the elastic approach shifts both wheels alike.
    let (slope, crown) = (0.05, 0.06);
    let cone = |setup: &ContactSetup| {
        let wheel = conical_wheel(slope);
        let rail = crowned_rail(crown, 10e-3);
        let solver = ContactSolver::new(setup, &wheel, &wheel, &rail, &rail).expect("solver");
        ContactTable::build(
            &solver,
            TableRange {
                half_width: 4e-3,
                step: 0.1e-3,
            },
        )
        .expect("table")
    };
    let table = cone(&upright_setup());
    let quasi_elastic =
        equivalent_conicity(&table.equations_only(), &[1e-3, 2e-3], 0.46).expect("conicity");
    let rigid_conicity = equivalent_conicity(&table, &[1e-3, 2e-3], 0.46).expect("conicity");
    for (q, r) in quasi_elastic.iter().zip(&rigid_conicity) {
        assert!(
            (q.equivalent_conicity / r.equivalent_conicity - 1.0).abs() < 0.01,
            "amplitude {}: quasi-elastic {} rigid {}",
            q.amplitude,
            q.equivalent_conicity,
            r.equivalent_conicity
        );
    }
}

#[test]
fn the_reference_load_share_tilts_the_wheelset() {
    let share = 0.6;
    let setup = ContactSetup {
        contact_model: ContactModel::QuasiElastic(QuasiElasticParameters {
            left_load_share: share,
            ..QuasiElasticParameters::default()
        }),
        ..ContactSetup::european()
    };
    let sample = s1002_solver(&setup)
        .solve_quasi_elastic(0.0, 0.0)
        .expect("solved");
    let total = sample.left.vertical_load + sample.right.vertical_load;
    assert!((total / AXLE_LOAD - 1.0).abs() < 1e-8);
    // The wheel loads act near the tape circles, so the left wheel carries about 60 %.
    assert!(
        (sample.left.vertical_load / AXLE_LOAD - share).abs() < 0.01,
        "left share {}",
        sample.left.vertical_load / AXLE_LOAD
    );
    // The more heavily loaded left wheel sinks further: the wheelset rolls to the left.
    assert!(sample.contact.roll < 0.0);
    assert!(sample.left.approach > sample.right.approach);
}

#[test]
fn the_contact_model_is_configured_with_defaults_and_checked() {
    let setup = ContactSetup::european();
    let text = toml::to_string(&setup).expect("serialise");
    let back: ContactSetup = toml::from_str(&text).expect("parse");
    assert_eq!(back, setup);
    let rigid_setup: ContactSetup =
        toml::from_str("[contact_model]\nkind = \"rigid\"\n").expect("rigid");
    assert_eq!(rigid_setup.contact_model, ContactModel::Rigid);
    let light: ContactSetup =
        toml::from_str("[contact_model]\nkind = \"quasi_elastic\"\naxle_load = 5e4\n")
            .expect("quasi-elastic");
    assert_eq!(
        light.contact_model,
        ContactModel::QuasiElastic(QuasiElasticParameters {
            axle_load: 5e4,
            ..QuasiElasticParameters::default()
        })
    );
    // A file without the field gets the quasi-elastic default.
    let old: ContactSetup = toml::from_str("track_gauge = 1.435\n").expect("old file");
    assert_eq!(old.contact_model, ContactModel::default());
    assert!(toml::from_str::<ContactSetup>(
        "[contact_model]\nkind = \"quasi_elastic\"\naxle_lod = 5e4\n"
    )
    .is_err());
    for bad in [
        QuasiElasticParameters {
            axle_load: 0.0,
            ..QuasiElasticParameters::default()
        },
        QuasiElasticParameters {
            left_load_share: 0.95,
            ..QuasiElasticParameters::default()
        },
        QuasiElasticParameters {
            poisson_ratio: 0.5,
            ..QuasiElasticParameters::default()
        },
        QuasiElasticParameters {
            young_modulus: f64::NAN,
            ..QuasiElasticParameters::default()
        },
    ] {
        let setup = ContactSetup {
            contact_model: ContactModel::QuasiElastic(bad),
            ..ContactSetup::european()
        };
        let message = setup.validate().expect_err("invalid").to_string();
        assert!(message.contains("is not allowed: it must be"), "{message}");
    }
    // A rigid solver has no quasi-elastic solution, and says so.
    let solver = s1002_solver(&rigid(ContactSetup::european()));
    assert!(solver.solve_quasi_elastic(0.0, 0.0).is_err());
    let table = ContactTable::build(&solver, TableRange::default()).expect("rigid table");
    assert!(table.quasi_elastic_samples().is_empty());
    assert_eq!(table.samples(), table.rigid_samples());
}
