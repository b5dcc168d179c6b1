//! Hertz normal contact of wheel and rail: principal relative curvatures, the ellipse
//! coefficients m, n and the contact ellipse (paper §2.2.2, the quantities A, B, m, n of Eq. (4)).
//!
//! The ellipse is split into a geometry-only [`HertzShape`] (curvatures and material → m, n and
//! the length scale) and the load scaling `a, b ∝ N^{1/3}` ([`HertzShape::ellipse`]), so that the
//! expensive part can be computed once per contact-table point.
//!
//! Theory (Hertz 1882; Johnson, *Contact Mechanics*, 1985, §4.2): for two bodies of the same
//! material (E, ν) with principal relative curvatures A ≤ B, the ellipse of semi-axes a ≥ b,
//! eccentricity e = √(1 − b²/a²), satisfies
//!
//! ```text
//! B/A = [E(e)·a²/b² − K(e)] / [K(e) − E(e)]
//! a = m·c,  b = n·c,  c³ = 3N(1 − ν²) / (2E(A + B))
//! m³ = 2E(e) / (π(1 − e²)),  n = m·√(1 − e²)
//! ```
//!
//! with the complete elliptic integrals K, E of modulus e. (The same c is often written
//! `c³ = 3πN(k1 + k2)/(4(A + B))` with `k = (1 − ν²)/(πE)`.) For a sphere on a plane,
//! A = B = 1/(2R) and m = n = 1 give `a = [3NR(1 − ν²)/(2E)]^{1/3}`.
//!
//! m and n are computed here directly, not from a table: K and E by the arithmetic–geometric
//! mean (Abramowitz & Stegun, *Handbook of Mathematical Functions*, §17.6), written so that
//! K − E and E·a²/b² − K are formed without cancellation, and the equation for B/A is solved
//! by Newton's method in t = ln(a/b), where ln(B/A) is smooth, increasing and convex with slope
//! between 3/2 (near the circle) and 2.
//! Two to four Newton steps from a closed-form starting value give m, n to about 1e-14.
//! The table `resources/contact-tables/hertz_m_n_computed.csv` is used only to check this in the
//! tests.

use super::material::{ContactError, ContactMaterial};

/// Largest ratio A/B of longitudinal to lateral curvature sum used for conformal contact.
///
/// It is the curvature ratio at which the Hertz ellipse has b/a = 10 (lateral semi-axis ten
/// times the longitudinal one), i.e. the end a/b = 0.1 of Kalker's creep-coefficient table.
/// When the lateral curvature sum B is smaller than A/36.54 — a wheel flange root or worn
/// hollow tread nearly conforming to the rail head, or even B ≤ 0 — B is raised to this value:
/// Hertz's theory needs B > 0, and as B → 0 the Hertz patch widens without bound while the real
/// (non-Hertzian) patch is limited by the extent of the conforming profile region; beyond this
/// point the Kalker coefficients would be clamped anyway. For a tread contact (R_w = 0.43 m,
/// N = 55 kN) the clamped patch is about 54 mm wide, the order of the widest conformal patches
/// on a 70 mm rail head. [`HertzShape::is_conformal_clamped`] reports when this happened.
pub const CONFORMAL_CURVATURE_RATIO_LIMIT: f64 = 36.536_093_522_271_31;

/// Largest accepted ratio max(A, B)/min(A, B) after the conformal clamp.
///
/// Beyond 10⁸ the ellipse is 10⁻⁵ as wide as long: the contact is a line contact outside Hertz's
/// point-contact theory (and far outside Kalker's table). Reaching it needs a contact angle
/// within a few thousandths of a radian of 90° or a degenerate rolling radius.
pub const MAX_CURVATURE_RATIO: f64 = 1.0e8;

/// Below this ln(B/A) the ellipse is taken as a circle: m − 1 ≈ ln(B/A)/3 < 4·10⁻¹³.
const CIRCLE_LOG_RATIO: f64 = 1.0e-12;

/// AGM iterations: converges quadratically; 16 suffice down to b/a = 10⁻³⁰⁰.
const AGM_MAX_ITERATIONS: usize = 16;

/// Newton iterations for ln(a/b); 2–4 are used in practice.
const NEWTON_MAX_ITERATIONS: usize = 12;

/// Principal relative curvatures at a contact point (half the sums of the two bodies'
/// curvatures in the two principal directions), 1/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeCurvatures {
    /// A: relative curvature in the rolling direction x, 1/m.
    pub longitudinal: f64,
    /// B: relative curvature in the lateral direction (along the profiles), 1/m.
    pub lateral: f64,
}

impl RelativeCurvatures {
    /// Curvatures of a wheel on a rail (paper Eq. (4): A + B = ½(1/R_w + 1/r_r + 1/r_w)).
    ///
    /// * `rolling_radius_m`: R_w, the wheel's radius at the contact point (distance from the axle).
    /// * `contact_angle_rad`: δ, the angle of the contact plane to the axle. The wheel is a body of
    ///   revolution, so its normal curvature in the rolling direction is cos δ / R_w (Meusnier's
    ///   theorem: the normal section of the circumferential direction has radius R_w / cos δ).
    ///   δ matters in flange contact (δ ≈ 60–70° halves to thirds A); δ = 0 gives the paper's
    ///   1/R_w. The rail is straight in x (track curvature radii are ≥ 10² m, negligible).
    /// * `wheel_transverse_curvature`: κ_w = 1/r_w of the wheel profile at the contact point,
    ///   positive where convex, **negative where concave** (flange root, hollow-worn tread), 0 for
    ///   a conical tread.
    /// * `rail_transverse_curvature`: κ_r = 1/r_r of the rail profile, positive for the convex
    ///   head.
    ///
    /// Gives A = cos δ/(2R_w), B = (κ_w + κ_r)/2. B may be ≤ 0 here (conformal contact);
    /// [`HertzShape::new`] clamps it. Fails unless R_w is finite and > 0, |δ| < π/2 and both
    /// curvatures are finite.
    pub fn wheel_rail(
        rolling_radius_m: f64,
        contact_angle_rad: f64,
        wheel_transverse_curvature: f64,
        rail_transverse_curvature: f64,
    ) -> Result<Self, ContactError> {
        if !(rolling_radius_m.is_finite() && rolling_radius_m > 0.0) {
            return Err(ContactError::InvalidParameter {
                name: "rolling_radius_m",
                value: rolling_radius_m,
                allowed: "must be finite and > 0 m".into(),
            });
        }
        if contact_angle_rad.is_nan() || contact_angle_rad.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(ContactError::InvalidParameter {
                name: "contact_angle_rad",
                value: contact_angle_rad,
                allowed: "must lie in (-pi/2, pi/2) rad".into(),
            });
        }
        if !wheel_transverse_curvature.is_finite() {
            return Err(ContactError::InvalidParameter {
                name: "wheel_transverse_curvature",
                value: wheel_transverse_curvature,
                allowed: "must be finite (1/m; negative for a concave profile)".into(),
            });
        }
        if !rail_transverse_curvature.is_finite() {
            return Err(ContactError::InvalidParameter {
                name: "rail_transverse_curvature",
                value: rail_transverse_curvature,
                allowed: "must be finite (1/m; positive for a convex rail head)".into(),
            });
        }
        Ok(Self {
            longitudinal: 0.5 * contact_angle_rad.cos() / rolling_radius_m,
            lateral: 0.5 * (wheel_transverse_curvature + rail_transverse_curvature),
        })
    }
}

/// Hertz contact ellipse.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactEllipse {
    /// Semi-axis in the rolling direction x, m.
    pub a: f64,
    /// Semi-axis in the lateral direction, m.
    pub b: f64,
}

/// Geometry- and material-only part of the Hertz solution at one contact point.
///
/// The semi-axes are `a = m_x·s·N^{1/3}`, `b = n_y·s·N^{1/3}` with
/// `s = [3(1 − ν²)/(2E(A + B))]^{1/3}` and (m_x, n_y) = (m, n) when A ≤ B (the larger semi-axis
/// lies along the direction of the smaller curvature sum), (n, m) otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzShape {
    curvatures: RelativeCurvatures,
    conformal_clamped: bool,
    major_factor: f64,
    minor_factor: f64,
    longitudinal_is_major: bool,
    length_scale: f64,
}

impl HertzShape {
    /// Solves the geometry part of Hertz's problem.
    ///
    /// A must be finite and > 0; B must be finite. If B < A/[`CONFORMAL_CURVATURE_RATIO_LIMIT`]
    /// (including B ≤ 0) it is raised to that value (see there). Fails if the material is invalid
    /// or the curvature ratio exceeds [`MAX_CURVATURE_RATIO`].
    pub fn new(
        curvatures: &RelativeCurvatures,
        material: &ContactMaterial,
    ) -> Result<Self, ContactError> {
        material.validate()?;
        let longitudinal = curvatures.longitudinal;
        if !(longitudinal.is_finite() && longitudinal > 0.0) {
            return Err(ContactError::InvalidParameter {
                name: "longitudinal curvature A",
                value: longitudinal,
                allowed: "must be finite and > 0 1/m (A = cos(delta)/(2 R_w))".into(),
            });
        }
        if !curvatures.lateral.is_finite() {
            return Err(ContactError::InvalidParameter {
                name: "lateral curvature B",
                value: curvatures.lateral,
                allowed: "must be finite 1/m".into(),
            });
        }
        let minimum_lateral = longitudinal / CONFORMAL_CURVATURE_RATIO_LIMIT;
        let conformal_clamped = curvatures.lateral < minimum_lateral;
        let lateral = curvatures.lateral.max(minimum_lateral);
        let ratio = longitudinal.max(lateral) / longitudinal.min(lateral);
        if ratio.is_nan() || ratio > MAX_CURVATURE_RATIO {
            return Err(ContactError::InvalidParameter {
                name: "curvature ratio max(A,B)/min(A,B)",
                value: ratio,
                allowed: "must be <= 1e8 (beyond it the contact is a line contact)".into(),
            });
        }
        let (major_factor, minor_factor) = ellipse_factors(ratio);
        let sum = longitudinal + lateral;
        let nu = material.poisson_ratio;
        let length_scale = (3.0 * (1.0 - nu * nu) / (2.0 * material.young_modulus_pa * sum)).cbrt();
        if !(length_scale.is_finite() && length_scale > 0.0) {
            return Err(ContactError::InvalidParameter {
                name: "young_modulus_pa",
                value: material.young_modulus_pa,
                allowed: "together with the curvature sum A+B it gives no finite contact size: \
                          use a physical Young's modulus (steel 2.1e11 Pa)"
                    .into(),
            });
        }
        Ok(Self {
            curvatures: RelativeCurvatures {
                longitudinal,
                lateral,
            },
            conformal_clamped,
            major_factor,
            minor_factor,
            longitudinal_is_major: longitudinal <= lateral,
            length_scale,
        })
    }

    /// Contact ellipse under normal load `normal_load` (N): semi-axes ∝ N^{1/3}.
    /// N ≤ 0 (lift-off) gives a = b = 0.
    #[inline]
    pub fn ellipse(&self, normal_load: f64) -> ContactEllipse {
        let c = self.length_scale * normal_load.max(0.0).cbrt();
        ContactEllipse {
            a: self.longitudinal_factor() * c,
            b: self.lateral_factor() * c,
        }
    }

    /// Hertz's (m, n), m ≥ 1 ≥ n: major and minor semi-axis over c.
    pub fn hertz_factors(&self) -> (f64, f64) {
        (self.major_factor, self.minor_factor)
    }

    /// a/c: the factor of the semi-axis in the rolling direction (m if A ≤ B, else n).
    #[inline]
    pub fn longitudinal_factor(&self) -> f64 {
        if self.longitudinal_is_major {
            self.major_factor
        } else {
            self.minor_factor
        }
    }

    /// b/c: the factor of the lateral semi-axis (n if A ≤ B, else m).
    #[inline]
    pub fn lateral_factor(&self) -> f64 {
        if self.longitudinal_is_major {
            self.minor_factor
        } else {
            self.major_factor
        }
    }

    /// a/b, independent of the load (Kalker's table argument).
    pub fn aspect_ratio(&self) -> f64 {
        self.longitudinal_factor() / self.lateral_factor()
    }

    /// s = [3(1 − ν²)/(2E(A + B))]^{1/3}, m/N^{1/3}: c = s·N^{1/3}.
    pub fn length_scale(&self) -> f64 {
        self.length_scale
    }

    /// The curvatures actually used (after the conformal clamp).
    pub fn effective_curvatures(&self) -> RelativeCurvatures {
        self.curvatures
    }

    /// True when the lateral curvature was raised to A/[`CONFORMAL_CURVATURE_RATIO_LIMIT`].
    pub fn is_conformal_clamped(&self) -> bool {
        self.conformal_clamped
    }
}

/// Complete elliptic integrals of modulus k = √(1 − k'²), k' = e^{−t}, from the AGM.
///
/// With a₀ = 1, b₀ = k', c₀ = k and a_{n+1} = (a_n + b_n)/2, b_{n+1} = √(a_n b_n),
/// c_{n+1} = c_n²/(4a_{n+1}) (= (a_n − b_n)/2 without the cancellation):
/// K = π/(2M), E = K(1 − S) with M = lim a_n and S = k²/2 + Σ_{n≥1} 2^{n−1} c_n²
/// (Abramowitz & Stegun §17.6). `tail` is the sum over n ≥ 1.
struct EllipticAgm {
    /// M = AGM(1, k').
    mean: f64,
    /// Σ_{n≥1} 2^{n−1} c_n².
    tail: f64,
    /// k² = 1 − k'².
    modulus_squared: f64,
    /// k' = b/a.
    complementary: f64,
}

fn elliptic_agm(log_aspect: f64) -> EllipticAgm {
    let complementary = (-log_aspect).exp();
    let modulus_squared = -(-2.0 * log_aspect).exp_m1();
    let mut a = 1.0;
    let mut b = complementary;
    let mut c = modulus_squared.sqrt();
    let mut weight = 0.5;
    let mut tail = 0.0;
    for _ in 0..AGM_MAX_ITERATIONS {
        let a_next = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = a_next;
        c = c * c / (4.0 * a);
        weight *= 2.0;
        tail += weight * c * c;
        if c <= 1e-9 * a {
            break;
        }
    }
    EllipticAgm {
        mean: a,
        tail,
        modulus_squared,
        complementary,
    }
}

/// ln(B/A) as a function of t = ln(a/b), and its derivative.
///
/// With u = k²/2 and T the AGM tail: K − E = K·S, E/k'² − K = K(u − T)/k'², so
/// ln(B/A) = 2t + ln(1 − 2T/S), S = u + T, and
/// d ln(B/A)/dt = (u² + 2T(1 − u) − 3T²)/((u − T)(u + T)); neither has a cancellation as t → 0.
fn log_ratio_and_slope(log_aspect: f64) -> (f64, f64) {
    let agm = elliptic_agm(log_aspect);
    let u = 0.5 * agm.modulus_squared;
    let tail = agm.tail;
    let s = u + tail;
    let value = 2.0 * log_aspect + (-2.0 * tail / s).ln_1p();
    let slope = (u * u + 2.0 * tail * (1.0 - u) - 3.0 * tail * tail) / ((u - tail) * s);
    (value, slope)
}

/// Starting value for t = ln(a/b) given L = ln(B/A): L/1.5 near the circle (slope 3/2), else two
/// fixed-point steps on the asymptotic relation L ≈ 2t − ln(t + ln 4 − 1) (K ≈ ln(4/k'), E ≈ 1).
fn initial_log_aspect(log_ratio: f64) -> f64 {
    if log_ratio < 2.0 {
        return log_ratio / 1.5;
    }
    let offset = 4.0_f64.ln() - 1.0;
    let mut t = log_ratio / 1.7;
    for _ in 0..2 {
        t = 0.5 * (log_ratio + (t + offset).ln());
    }
    t
}

/// Hertz's (m, n) for the curvature ratio `ratio` = max(A,B)/min(A,B) ≥ 1.
fn ellipse_factors(ratio: f64) -> (f64, f64) {
    let log_ratio = ratio.ln();
    if log_ratio <= CIRCLE_LOG_RATIO {
        return (1.0, 1.0);
    }
    let mut t = initial_log_aspect(log_ratio);
    for _ in 0..NEWTON_MAX_ITERATIONS {
        let (value, slope) = log_ratio_and_slope(t);
        let step = (value - log_ratio) / slope;
        t -= step;
        if step.abs() <= 1e-9 * t {
            break;
        }
    }
    let agm = elliptic_agm(t);
    let k_prime = agm.complementary;
    let s = 0.5 * agm.modulus_squared + agm.tail;
    let major = ((1.0 - s) / (agm.mean * k_prime * k_prime)).cbrt();
    (major, major * k_prime)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agm_reproduces_tabulated_elliptic_integrals() {
        // K(k) and E(k) at k² = 1/2 (standard values, e.g. the tables of Abramowitz & Stegun,
        // ch. 17): K = 1.854074677301372, E = 1.350643881047675.
        let t = -(0.5_f64.sqrt()).ln();
        let agm = elliptic_agm(t);
        let k = std::f64::consts::PI / (2.0 * agm.mean);
        let e = k * (1.0 - 0.5 * agm.modulus_squared - agm.tail);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-14);
        assert!((e - 1.350_643_881_047_675).abs() < 1e-14);
    }

    #[test]
    fn newton_solution_satisfies_hertz_relation() {
        for &ratio in &[
            1.0 + 1e-9,
            1.001,
            1.5,
            3.0,
            10.0,
            36.0,
            500.0,
            1e4,
            1e6,
            1e8,
        ] {
            let (m, n) = ellipse_factors(ratio);
            let t = (m / n).ln();
            let (log_ratio, _) = log_ratio_and_slope(t);
            assert!(
                (log_ratio - ratio.ln()).abs() <= 1e-12 * ratio.ln().max(1.0),
                "ratio {ratio}: ln(B/A) {log_ratio} vs {}",
                ratio.ln()
            );
            assert!(m >= 1.0 && n <= 1.0);
        }
    }

    #[test]
    fn conformal_limit_constant_matches_aspect_ratio_one_tenth() {
        let (value, _) = log_ratio_and_slope(10.0_f64.ln());
        assert!((value.exp() / CONFORMAL_CURVATURE_RATIO_LIMIT - 1.0).abs() < 1e-13);
    }

    #[test]
    fn slope_lies_between_three_halves_and_two() {
        let mut previous = 1.5;
        for i in 1..200 {
            let t = 0.05 * f64::from(i);
            let (_, slope) = log_ratio_and_slope(t);
            assert!(slope >= previous - 1e-12 && slope < 2.0, "t = {t}: {slope}");
            previous = slope;
        }
    }
}
