//! Physics checks of the normal contact and creep model (paper Eqs. (4)–(9)): Hertz against the
//! independently computed m, n table and the sphere limit, Kalker interpolation against its
//! table, and the limits of the Shen–Hedrick–Elkins saturation.

use railhunt::contact::creep::{
    creep_coefficients, creep_forces, linear_creep_forces, saturation_factor, ContactParameters,
    CreepCoefficients, CreepShape, Creepages,
};
use railhunt::contact::hertz::{
    HertzShape, RelativeCurvatures, CONFORMAL_CURVATURE_RATIO_LIMIT, MAX_CURVATURE_RATIO,
};
use railhunt::contact::kalker::{KalkerTable, MAX_ASPECT_RATIO, MIN_ASPECT_RATIO};
use railhunt::contact::material::{ContactError, ContactMaterial};

const HERTZ_TABLE: &str = include_str!("../resources/contact-tables/hertz_m_n_computed.csv");
const KALKER_TABLE: &str = include_str!("../resources/contact-tables/kalker_cij.csv");

/// Wheel load of the typical case, N.
const WHEEL_LOAD: f64 = 55_000.0;

fn steel() -> ContactMaterial {
    ContactMaterial {
        young_modulus_pa: 2.1e11,
        poisson_ratio: 0.3,
        shear_modulus_pa: 2.1e11 / 2.6,
    }
}

fn relative_error(value: f64, reference: f64) -> f64 {
    ((value - reference) / reference).abs()
}

/// Rows of the Hertz table: (θ in degrees, B/A, m, n).
fn hertz_rows() -> Vec<(f64, f64, f64, f64)> {
    HERTZ_TABLE
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("theta"))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            (v[0], v[1], v[3], v[4])
        })
        .collect()
}

/// Rows of the Kalker table: (a/b, [C11, C22, C23, C33] × [ν = 0, 0.25, 0.5]).
fn kalker_rows() -> Vec<(f64, [[f64; 3]; 4])> {
    KALKER_TABLE
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let g: f64 = f[1].parse().unwrap();
            let aspect = if f[0] == "a/b" { g } else { 1.0 / g };
            let mut c = [[0.0; 3]; 4];
            for (k, row) in c.iter_mut().enumerate() {
                for (j, value) in row.iter_mut().enumerate() {
                    *value = f[3 + 3 * k + j].parse().unwrap();
                }
            }
            (aspect, c)
        })
        .collect()
}

/// The typical tread contact: R_w = 0.43 m, rail head 0.3 m, wheel tread nearly flat.
fn tread_curvatures() -> RelativeCurvatures {
    RelativeCurvatures::wheel_rail(0.43, 0.0, 0.0, 1.0 / 0.3).unwrap()
}

fn tread_shape() -> CreepShape {
    let kalker = KalkerTable::for_poisson(0.3).unwrap();
    CreepShape::new(&tread_curvatures(), &steel(), &kalker).unwrap()
}

/// Hand computation of Hertz's c = [3N(1−ν²)/(2E(A+B))]^{1/3}.
fn hertz_c(load: f64, material: &ContactMaterial, curvature_sum: f64) -> f64 {
    let nu = material.poisson_ratio;
    (3.0 * load * (1.0 - nu * nu) / (2.0 * material.young_modulus_pa * curvature_sum)).cbrt()
}

#[test]
fn hertz_semi_axes_match_table_rows_at_30_and_60_degrees() {
    let material = steel();
    for (theta, ratio, m, n) in hertz_rows() {
        if theta != 30.0 && theta != 60.0 {
            continue;
        }
        // cos θ = |B − A|/(A + B) of the row.
        assert!(((ratio - 1.0) / (ratio + 1.0) - theta.to_radians().cos()).abs() < 1e-5);
        let a_curv = 0.8;
        let b_curv = a_curv * ratio;
        let c = hertz_c(WHEEL_LOAD, &material, a_curv + b_curv);
        // A < B: the larger semi-axis m·c lies along x.
        let shape = HertzShape::new(
            &RelativeCurvatures {
                longitudinal: a_curv,
                lateral: b_curv,
            },
            &material,
        )
        .unwrap();
        let ellipse = shape.ellipse(WHEEL_LOAD);
        assert!(relative_error(ellipse.a, m * c) < 2e-5, "theta {theta}");
        assert!(relative_error(ellipse.b, n * c) < 2e-5, "theta {theta}");
        // Swapping the curvatures swaps the axes.
        let swapped = HertzShape::new(
            &RelativeCurvatures {
                longitudinal: b_curv,
                lateral: a_curv,
            },
            &material,
        )
        .unwrap()
        .ellipse(WHEEL_LOAD);
        assert!(relative_error(swapped.a, n * c) < 2e-5);
        assert!(relative_error(swapped.b, m * c) < 2e-5);
    }
}

#[test]
fn hertz_factors_match_the_whole_elliptic_integral_table() {
    let material = steel();
    for (theta, ratio, m, n) in hertz_rows() {
        let shape = HertzShape::new(
            &RelativeCurvatures {
                longitudinal: 1.0,
                lateral: ratio,
            },
            &material,
        )
        .unwrap();
        let (mm, nn) = shape.hertz_factors();
        // The table prints B/A to 6 significant digits and m, n to 5 decimals.
        assert!(relative_error(mm, m) < 2e-5, "theta {theta}: m {mm} vs {m}");
        assert!(
            (nn - n).abs() < 1e-5 + 2e-5 * n,
            "theta {theta}: n {nn} vs {n}"
        );
    }
}

#[test]
fn hertz_sphere_limit() {
    let material = steel();
    let radius = 0.45;
    let shape = HertzShape::new(
        &RelativeCurvatures {
            longitudinal: 0.5 / radius,
            lateral: 0.5 / radius,
        },
        &material,
    )
    .unwrap();
    let nu = material.poisson_ratio;
    let expected =
        (3.0 * WHEEL_LOAD * radius * (1.0 - nu * nu) / (2.0 * material.young_modulus_pa)).cbrt();
    let ellipse = shape.ellipse(WHEEL_LOAD);
    assert!(relative_error(ellipse.a, expected) < 1e-14);
    assert!(relative_error(ellipse.b, expected) < 1e-14);
    assert_eq!(shape.hertz_factors(), (1.0, 1.0));
}

#[test]
fn hertz_semi_axes_scale_with_cube_root_of_load() {
    let shape = tread_shape();
    let e1 = shape.hertz().ellipse(10_000.0);
    let e8 = shape.hertz().ellipse(80_000.0);
    assert!(relative_error(e8.a, 2.0 * e1.a) < 1e-14);
    assert!(relative_error(e8.b, 2.0 * e1.b) < 1e-14);
    let lifted = shape.hertz().ellipse(-5.0);
    assert_eq!((lifted.a, lifted.b), (0.0, 0.0));
}

#[test]
fn contact_angle_reduces_longitudinal_curvature() {
    let flange = RelativeCurvatures::wheel_rail(0.45, 60f64.to_radians(), 0.0, 1.0 / 0.3).unwrap();
    let tread = RelativeCurvatures::wheel_rail(0.45, 0.0, 0.0, 1.0 / 0.3).unwrap();
    assert!(relative_error(flange.longitudinal, 0.5 * tread.longitudinal) < 1e-14);
    assert_eq!(flange.lateral, tread.lateral);
}

#[test]
fn conformal_contact_is_clamped_without_nan() {
    let material = steel();
    let kalker = KalkerTable::for_poisson(0.3).unwrap();
    // Concave flange root (r_w = −13 mm and less) on a gauge corner of r_r = 13 mm, and a
    // hollow-worn tread (r_w = −0.3 m) on a 0.3 m rail head: B ≤ 0 or nearly 0.
    for (wheel_radius, rail_radius) in [
        (-0.013, 0.013),
        (-0.0125, 0.013),
        (-0.012_999_9, 0.013),
        (-0.3, 0.3),
        (-0.25, 0.3),
    ] {
        let curvatures =
            RelativeCurvatures::wheel_rail(0.45, 0.3, 1.0 / wheel_radius, 1.0 / rail_radius)
                .unwrap();
        let shape = CreepShape::new(&curvatures, &material, &kalker).unwrap();
        let hertz = shape.hertz();
        assert!(hertz.is_conformal_clamped());
        let used = hertz.effective_curvatures();
        assert!(
            relative_error(
                used.longitudinal / used.lateral,
                CONFORMAL_CURVATURE_RATIO_LIMIT
            ) < 1e-12
        );
        // The ellipse sits at the end a/b = 0.1 of Kalker's table.
        assert!(relative_error(hertz.aspect_ratio(), MIN_ASPECT_RATIO) < 1e-9);
        let ellipse = hertz.ellipse(WHEEL_LOAD);
        assert!(ellipse.a > 0.0 && ellipse.b > ellipse.a && ellipse.b.is_finite());
        let c = shape.coefficients(WHEEL_LOAD);
        for f in [c.f11, c.f22, c.f23, c.f33] {
            assert!(f.is_finite() && f > 0.0);
        }
    }
    // An ordinary tread contact is not clamped.
    assert!(!tread_shape().hertz().is_conformal_clamped());
}

#[test]
fn invalid_geometry_is_rejected_with_clear_messages() {
    let material = steel();
    let err = RelativeCurvatures::wheel_rail(0.0, 0.0, 0.0, 3.0).unwrap_err();
    assert!(err.to_string().contains("rolling_radius_m"));
    let err = RelativeCurvatures::wheel_rail(0.45, 1.6, 0.0, 3.0).unwrap_err();
    assert!(err.to_string().contains("(-pi/2, pi/2)"));
    assert!(RelativeCurvatures::wheel_rail(0.45, 0.0, f64::NAN, 3.0).is_err());
    let err = HertzShape::new(
        &RelativeCurvatures {
            longitudinal: -1.0,
            lateral: 1.0,
        },
        &material,
    )
    .unwrap_err();
    assert!(err.to_string().contains("> 0"));
    let err = HertzShape::new(
        &RelativeCurvatures {
            longitudinal: 1.0,
            lateral: 10.0 * MAX_CURVATURE_RATIO,
        },
        &material,
    )
    .unwrap_err();
    assert!(err.to_string().contains("1e8"));
}

#[test]
fn kalker_interpolation_reproduces_nodes_and_stays_between_neighbours() {
    let rows = kalker_rows();
    for (column, nu) in [0.0, 0.25].into_iter().enumerate() {
        let table = KalkerTable::for_poisson(nu).unwrap();
        let at = |aspect: f64| {
            let c = table.coefficients(aspect);
            [c.c11, c.c22, c.c23, c.c33]
        };
        for (aspect, c) in &rows {
            let got = at(*aspect);
            for k in 0..4 {
                assert!(
                    relative_error(got[k], c[k][column]) < 1e-13,
                    "nu {nu} a/b {aspect} C{k}: {} vs {}",
                    got[k],
                    c[k][column]
                );
            }
        }
        for pair in rows.windows(2) {
            let (x0, c0) = &pair[0];
            let (x1, c1) = &pair[1];
            for s in [0.25, 0.5, 0.75] {
                let got = at(x0 + s * (x1 - x0));
                for k in 0..4 {
                    let lo = c0[k][column].min(c1[k][column]);
                    let hi = c0[k][column].max(c1[k][column]);
                    assert!(
                        got[k] >= lo * (1.0 - 1e-14) && got[k] <= hi * (1.0 + 1e-14),
                        "nu {nu}, between a/b {x0} and {x1}: C{k} = {} not in [{lo}, {hi}]",
                        got[k]
                    );
                }
            }
        }
    }
}

#[test]
fn poisson_interpolation_reproduces_the_three_columns() {
    let rows = kalker_rows();
    // ν = 0.5 itself is outside the accepted range [0, 0.5); approach it from below.
    for (column, nu, tolerance) in [(0, 0.0, 1e-13), (1, 0.25, 1e-13), (2, 0.5 - 1e-12, 1e-9)] {
        let table = KalkerTable::for_poisson(nu).unwrap();
        for (aspect, c) in &rows {
            let got = table.coefficients(*aspect);
            let got = [got.c11, got.c22, got.c23, got.c33];
            for k in 0..4 {
                assert!(relative_error(got[k], c[k][column]) < tolerance);
            }
        }
    }
    // Between the columns, for ν = 0.3, every coefficient lies between its ν = 0.25 and ν = 0.5
    // values wherever the three columns are monotone in ν.
    let table = KalkerTable::for_poisson(0.3).unwrap();
    for (aspect, c) in &rows {
        let got = table.coefficients(*aspect);
        let got = [got.c11, got.c22, got.c23, got.c33];
        for k in 0..4 {
            let [c0, c1, c2] = c[k];
            if (c1 - c0) * (c2 - c1) > 0.0 {
                let (lo, hi) = (c1.min(c2), c1.max(c2));
                assert!(got[k] > lo && got[k] < hi, "a/b {aspect} C{k}: {}", got[k]);
            }
        }
    }
}

#[test]
fn kalker_outside_table_is_clamped_to_end_values() {
    let table = KalkerTable::for_poisson(0.3).unwrap();
    assert_eq!(
        table.coefficients(0.01),
        table.coefficients(MIN_ASPECT_RATIO)
    );
    assert_eq!(
        table.coefficients(0.0),
        table.coefficients(MIN_ASPECT_RATIO)
    );
    assert_eq!(
        table.coefficients(f64::NAN),
        table.coefficients(MIN_ASPECT_RATIO)
    );
    assert_eq!(
        table.coefficients(1e6),
        table.coefficients(MAX_ASPECT_RATIO)
    );
}

#[test]
fn invalid_poisson_ratio_is_rejected() {
    for nu in [-0.01, 0.5, 0.7, f64::NAN] {
        let err = KalkerTable::for_poisson(nu).unwrap_err();
        assert!(err.to_string().contains("[0, 0.5)"), "{err}");
    }
    let kalker = KalkerTable::for_poisson(0.25).unwrap();
    let err = CreepShape::new(&tread_curvatures(), &steel(), &kalker).unwrap_err();
    assert!(matches!(err, ContactError::PoissonRatioMismatch { .. }));
}

#[test]
fn material_and_friction_validation() {
    let mut p = ContactParameters::default();
    assert!(p.validate().is_ok());
    p.friction_coefficient = 0.0;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("> 0 and <= 1"));
    p.friction_coefficient = 1.2;
    assert!(p.validate().is_err());
    p = ContactParameters::default();
    p.material.young_modulus_pa = -2.1e11;
    assert!(p.validate().unwrap_err().to_string().contains("> 0"));
    p = ContactParameters::default();
    p.material.poisson_ratio = 0.5;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains(">= 0 and <= 0.4999"));
    p = ContactParameters::default();
    p.material.shear_modulus_pa = 0.0;
    assert!(p
        .validate()
        .unwrap_err()
        .to_string()
        .contains("shear_modulus"));
}

#[test]
fn parameters_round_trip_through_toml() {
    let p = ContactParameters::default();
    let text = toml::to_string(&p).unwrap();
    let back: ContactParameters = toml::from_str(&text).unwrap();
    assert_eq!(p, back);
    let typo = text.replace("friction_coefficient", "friction");
    assert!(toml::from_str::<ContactParameters>(&typo).is_err());
}

#[test]
fn typical_wheel_rail_contact_has_plausible_size_and_stiffness() {
    let shape = tread_shape();
    let ellipse = shape.hertz().ellipse(WHEEL_LOAD);
    // A new wheel on a new rail at ~55 kN: semi-axes of a few millimetres, the longer one
    // along the rolling direction (A = 1/(2·0.43) < B = 1/(2·0.3)).
    for semi_axis in [ellipse.a, ellipse.b] {
        assert!((3.0e-3..9.0e-3).contains(&semi_axis), "{semi_axis}");
    }
    assert!(ellipse.a > ellipse.b);
    let area = std::f64::consts::PI * ellipse.a * ellipse.b;
    let mean_pressure = WHEEL_LOAD / area;
    assert!((3.0e8..1.5e9).contains(&mean_pressure), "{mean_pressure}");
    let c = shape.coefficients(WHEEL_LOAD);
    assert!((3.0e6..3.0e7).contains(&c.f11), "f11 {}", c.f11);
    assert!((3.0e6..3.0e7).contains(&c.f22), "f22 {}", c.f22);
    // Spin coefficients are a patch size times smaller: f23 ~ f22·√(ab), f33 ~ f22·ab.
    let size = (ellipse.a * ellipse.b).sqrt();
    assert!((0.05..1.0).contains(&(c.f23 / (c.f22 * size))));
    assert!((0.05..1.0).contains(&(c.f33 / (c.f22 * size * size))));
}

#[test]
fn coefficients_scale_with_powers_of_load() {
    let shape = tread_shape();
    let low = shape.coefficients(20_000.0);
    let high = shape.coefficients(160_000.0);
    // Load ×8: ×4 for N^{2/3}, ×8 for N, ×16 for N^{4/3}.
    assert!(relative_error(high.f11, 4.0 * low.f11) < 1e-13);
    assert!(relative_error(high.f22, 4.0 * low.f22) < 1e-13);
    assert!(relative_error(high.f23, 8.0 * low.f23) < 1e-13);
    assert!(relative_error(high.f33, 16.0 * low.f33) < 1e-13);
}

#[test]
fn precomputed_and_direct_paths_agree() {
    let material = steel();
    let kalker = KalkerTable::for_poisson(0.3).unwrap();
    let cases = [
        RelativeCurvatures::wheel_rail(0.43, 0.0, 0.0, 1.0 / 0.3).unwrap(),
        RelativeCurvatures::wheel_rail(0.43, 0.02496, -1.0 / 0.5, 1.0 / 0.3).unwrap(),
        RelativeCurvatures::wheel_rail(0.45, 1.1, 1.0 / 0.02, 1.0 / 0.013).unwrap(),
        RelativeCurvatures::wheel_rail(0.45, 0.4, -1.0 / 0.1, 1.0 / 0.08).unwrap(),
    ];
    for curvatures in &cases {
        let shape = CreepShape::new(curvatures, &material, &kalker).unwrap();
        for load in [1.0e3, 3.0e4, 5.5e4, 1.2e5] {
            let fast = shape.coefficients(load);
            let direct = creep_coefficients(shape.hertz(), load, &material, &kalker);
            for (x, y) in [
                (fast.f11, direct.f11),
                (fast.f22, direct.f22),
                (fast.f23, direct.f23),
                (fast.f33, direct.f33),
            ] {
                assert!(relative_error(x, y) < 1e-12, "{x} vs {y}");
            }
        }
    }
}

#[test]
fn small_creepage_gives_f11_and_f22_per_unit_creepage() {
    let shape = tread_shape();
    let c = shape.coefficients(WHEEL_LOAD);
    let gamma = 1e-7;
    let fx = shape.forces(
        &Creepages {
            longitudinal: gamma,
            ..Creepages::default()
        },
        WHEEL_LOAD,
        0.3,
    );
    assert!(relative_error(-fx.longitudinal / gamma, c.f11) < 1e-3);
    assert_eq!(fx.lateral, 0.0);
    let fy = shape.forces(
        &Creepages {
            lateral: gamma,
            ..Creepages::default()
        },
        WHEEL_LOAD,
        0.3,
    );
    assert!(relative_error(-fy.lateral / gamma, c.f22) < 1e-3);
    assert!(relative_error(fy.spin_moment / gamma, c.f23) < 1e-3);
}

#[test]
fn large_creepage_saturates_at_friction_limit_and_never_exceeds_it() {
    let shape = tread_shape();
    let mu = 0.3;
    let limit = mu * WHEEL_LOAD;
    for i in 0..400 {
        let gamma = 1e-6 * 1.05_f64.powi(i);
        let angle = 0.37 * f64::from(i);
        let creepages = Creepages {
            longitudinal: gamma * angle.cos(),
            lateral: gamma * angle.sin(),
            spin: 0.5 * gamma,
        };
        let f = shape.forces(&creepages, WHEEL_LOAD, mu);
        let resultant = f.longitudinal.hypot(f.lateral);
        assert!(
            resultant <= limit * (1.0 + 1e-12),
            "gamma {gamma}: {resultant}"
        );
    }
    let f = shape.forces(
        &Creepages {
            longitudinal: 0.5,
            lateral: 0.3,
            spin: 0.0,
        },
        WHEEL_LOAD,
        mu,
    );
    let resultant = f.longitudinal.hypot(f.lateral);
    assert!(relative_error(resultant, limit) < 1e-9);
    // Saturation keeps the direction of the linear force.
    let linear = linear_creep_forces(
        &shape.coefficients(WHEEL_LOAD),
        &Creepages {
            longitudinal: 0.5,
            lateral: 0.3,
            spin: 0.0,
        },
    );
    assert!(
        (f.longitudinal / f.lateral - linear.longitudinal / linear.lateral).abs()
            < 1e-12 * (linear.longitudinal / linear.lateral).abs()
    );
}

#[test]
fn creep_forces_are_odd_in_the_creepages() {
    let shape = tread_shape();
    for scale in [1e-5, 1e-3, 3e-3, 1e-2, 0.2] {
        let plus = Creepages {
            longitudinal: 0.7 * scale,
            lateral: -0.4 * scale,
            spin: 3.0 * scale,
        };
        let minus = Creepages {
            longitudinal: -plus.longitudinal,
            lateral: -plus.lateral,
            spin: -plus.spin,
        };
        let fp = shape.forces(&plus, WHEEL_LOAD, 0.3);
        let fm = shape.forces(&minus, WHEEL_LOAD, 0.3);
        assert_eq!(fp.longitudinal, -fm.longitudinal);
        assert_eq!(fp.lateral, -fm.lateral);
        assert_eq!(fp.spin_moment, -fm.spin_moment);
    }
}

#[test]
fn saturation_is_continuous_at_three_mu_n() {
    let limit = 0.3 * WHEEL_LOAD;
    let at = 3.0 * limit;
    let below = at * (1.0 - 1e-12);
    let above = at * (1.0 + 1e-12);
    let f_below = saturation_factor(below, limit) * below;
    let f_above = saturation_factor(above, limit) * above;
    assert!(relative_error(f_below, f_above) < 1e-9);
    assert!(relative_error(f_above, limit) < 1e-9);
    // Also through the full evaluation, with a pure longitudinal creepage tuned to F = 3μN.
    let coefficients = CreepCoefficients {
        f11: 1.0e7,
        f22: 1.0e7,
        f23: 1.0e4,
        f33: 50.0,
    };
    let gamma = at / coefficients.f11;
    let left = creep_forces(
        &coefficients,
        &Creepages {
            longitudinal: gamma * (1.0 - 1e-12),
            ..Creepages::default()
        },
        WHEEL_LOAD,
        0.3,
    );
    let right = creep_forces(
        &coefficients,
        &Creepages {
            longitudinal: gamma * (1.0 + 1e-12),
            ..Creepages::default()
        },
        WHEEL_LOAD,
        0.3,
    );
    assert!(relative_error(left.longitudinal, right.longitudinal) < 1e-9);
}

#[test]
fn zero_creepage_gives_exactly_zero_force() {
    let f = tread_shape().forces(&Creepages::default(), WHEEL_LOAD, 0.3);
    assert_eq!(f.longitudinal, 0.0);
    assert_eq!(f.lateral, 0.0);
    assert_eq!(f.spin_moment, 0.0);
}

#[test]
fn lift_off_gives_zero_force_and_no_nan() {
    let shape = tread_shape();
    let creepages = Creepages {
        longitudinal: 0.01,
        lateral: -0.02,
        spin: 0.5,
    };
    for load in [0.0, -1.0, -1e6, -0.0] {
        let f = shape.forces(&creepages, load, 0.3);
        assert_eq!((f.longitudinal, f.lateral, f.spin_moment), (0.0, 0.0, 0.0));
        let c = shape.coefficients(load);
        assert_eq!((c.f11, c.f22, c.f23, c.f33), (0.0, 0.0, 0.0, 0.0));
    }
    let zero = creep_coefficients(
        shape.hertz(),
        0.0,
        &steel(),
        &KalkerTable::for_poisson(0.3).unwrap(),
    );
    assert_eq!(zero, CreepCoefficients::default());
}

#[test]
fn extreme_finite_inputs_never_give_nan() {
    let shape = tread_shape();
    let values = [0.0, 1e-300, 1e-3, 1.0, 1e3, 1e300, f64::MAX];
    for &load in &[1e-300, 1.0, WHEEL_LOAD, 1e12, f64::MAX] {
        for &mu in &[1e-300, 0.3, 1.0, 1e300] {
            for &x in &values {
                for &s in &values {
                    let creepages = Creepages {
                        longitudinal: x,
                        lateral: -s,
                        spin: s,
                    };
                    let f = shape.forces(&creepages, load, mu);
                    assert!(
                        f.longitudinal.is_finite()
                            && f.lateral.is_finite()
                            && f.spin_moment.is_finite(),
                        "N {load}, mu {mu}, gamma {x}, {s}: {f:?}"
                    );
                }
            }
        }
    }
}
