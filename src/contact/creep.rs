//! Creep forces at one wheel–rail contact: Kalker's linear creep coefficients (paper Eq. (4),
//! corrected), the linear creep forces (Eq. (5)) and the Shen–Hedrick–Elkins saturation
//! (Eqs. (6)–(9)).
//!
//! Two ways to evaluate:
//!
//! * **Direct**: [`creep_coefficients`] from a [`HertzShape`], the normal load, the material and a
//!   [`KalkerTable`], then [`creep_forces`]. The Kalker lookup is repeated on every call.
//! * **Precomputed**: a [`CreepShape`] holds everything that depends on geometry and material
//!   only. At run time `f11 = k11·N^{2/3}`, `f22 = k22·N^{2/3}`, `f23 = k23·N`,
//!   `f33 = k33·N^{4/3}` ([`CreepShape::coefficients`]) and [`CreepShape::forces`] gives the
//!   saturated forces: one cube root, a handful of multiplications, one square root and one
//!   division, no allocation. This is the path meant for the equations of motion; build one
//!   `CreepShape` per point of the contact-geometry table.
//!
//! Sign convention (paper Eq. (5)): the forces act on the wheel and oppose the creepages,
//! `F_x = −f11·γx`, `F_y = −f22·γy − f23·γs`, `M_z = f23·γy − f33·γs`.

use serde::{Deserialize, Serialize};

use super::hertz::{ContactEllipse, HertzShape, RelativeCurvatures};
use super::kalker::KalkerTable;
use super::material::{check_rows, ContactError, ContactMaterial};
use crate::parameter_table::{real, Range, Real};

/// Upper bound applied to the normal load inside [`CreepShape::coefficients`] and
/// [`CreepShape::forces`], N.
///
/// A numerical guard only (10⁴ times a wheel load): it keeps `N^{4/3}` and the products with the
/// creepages finite for every finite input, so that no evaluation can produce `inf` or NaN.
pub const MAX_NORMAL_LOAD_N: f64 = 1.0e9;

/// Bound applied to each creepage in [`creep_forces`] (dimensionless for γx, γy; 1/m for γs).
///
/// A numerical guard only: kinematic creepages of a rolling wheel are of order 10⁻³–1 and the
/// spin creepage is at most a few 1/m (sin δ / R), while the force is fully saturated (ε ≪ 1)
/// long before 10³. Clamping keeps the linear forces finite for any finite input.
pub const MAX_CREEPAGE: f64 = 1.0e3;

/// Largest accepted `f·MAX_CREEPAGE` at [`MAX_NORMAL_LOAD_N`] when building a [`CreepShape`].
///
/// Physical wheel–rail values are below 10¹⁴ N; the bound guarantees that squaring the linear
/// forces in Eq. (6) cannot overflow.
const MAX_LINEAR_FORCE: f64 = 1.0e150;

/// Material and friction parameters of the wheel–rail contact, as embedded in the vehicle
/// parameter file.
///
/// Default friction coefficient 0.3 (the paper's `f` in Eq. (7) is not given,
/// docs/paper-corrections.md C13): dry, clean wheel–rail contact has an adhesion coefficient of
/// about 0.3–0.5 (Iwnicki (ed.), *Handbook of Railway Vehicle Dynamics*, 2006, chapter on
/// tribology), and 0.3, the lower end of the dry range, is the value most often used together with
/// the Shen–Hedrick–Elkins model in hunting and critical-speed studies. A lower value saturates the
/// creep forces earlier; users studying wet or contaminated rails should lower it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactParameters {
    /// Elastic constants of wheel and rail.
    pub material: ContactMaterial,
    /// Coefficient of friction μ between wheel and rail (`f` in the paper's Eq. (7)).
    pub friction_coefficient: f64,
}

impl ContactParameters {
    /// Checks the material ([`ContactMaterial::validate`]) and the friction coefficient
    /// ([`FRICTION_PARAMETERS`]).
    pub fn validate(&self) -> Result<(), ContactError> {
        self.material.validate()?;
        check_rows(FRICTION_PARAMETERS, self)
    }
}

/// The declaration of the friction coefficient (the FMU's `contact.friction_coefficient`).
pub const FRICTION_PARAMETERS: &[Real<ContactParameters>] = &[real!(
    ContactParameters,
    "contact.friction_coefficient",
    One,
    Range::positive_up_to(1.0, "a friction coefficient (dry steel on steel 0.3-0.5)"),
    "f: wheel-rail friction coefficient (Eq. (7)), in (0, 1]",
    friction_coefficient
)];

impl Default for ContactParameters {
    /// Steel ([`ContactMaterial::steel`]) with μ = 0.3 (see the type's docs).
    fn default() -> Self {
        Self {
            material: ContactMaterial::steel(),
            friction_coefficient: 0.3,
        }
    }
}

/// Creepages at one contact (paper Eq. (5)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Creepages {
    /// Longitudinal creepage γx (dimensionless).
    pub longitudinal: f64,
    /// Lateral creepage γy (dimensionless).
    pub lateral: f64,
    /// Spin creepage γs, 1/m.
    pub spin: f64,
}

/// Creep forces and spin moment on the wheel at one contact, in the contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepForces {
    /// Longitudinal creep force F_x, N.
    pub longitudinal: f64,
    /// Lateral creep force F_y, N.
    pub lateral: f64,
    /// Spin creep moment M_z, N·m.
    pub spin_moment: f64,
}

/// Kalker's linear creep coefficients at one contact (paper Eq. (4), corrected).
///
/// With the contact semi-axes a (rolling direction) and b (lateral) and Kalker's
/// non-dimensional coefficients C_ij(a/b, ν) (Kalker 1967, 1990; Garg & Dukkipati 1984, ch. 5):
///
/// ```text
/// f11 = G·(ab)·C11        f22 = G·(ab)·C22
/// f23 = G·(ab)^{3/2}·C23  f33 = G·(ab)²·C33
/// ```
///
/// and with Hertz's a = m·c, b = n·c, c³ = 3N(1−ν²)/(2E(A+B)) (see [`HertzShape`]):
/// `ab = mn·[3N(1−ν²)/(2E(A+B))]^{2/3}`.
///
/// **Differences from the printed Eq. (4).** The paper prints
/// `f11 = G·mn·[3π(1−σ²)N/(2E(A+B))]^{2/3}·C11` and the same prefactor `G·mn` for f23, f33
/// with the powers 1 and 4/3 of the bracket. Two things are wrong there:
/// 1. the π inside the bracket belongs to the other normalisation of Hertz's formula,
///    `c³ = 3πN(k1+k2)/(4(A+B))` with `k = (1−ν²)/(πE)`, where it cancels against the π of k;
///    written with E directly, as in the paper, it must not appear (it would make f11, f22 too
///    large by π^{2/3} ≈ 2.1, f23 by π and f33 by π^{4/3});
/// 2. `mn` is the factor of the area `ab` only; f23 and f33 scale with `(ab)^{3/2}` and `(ab)²`,
///    so they need `(mn)^{3/2}` and `(mn)²`.
///
/// This module uses the physically correct forms above. The powers of N (2/3, 1, 4/3) agree
/// with the paper.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepCoefficients {
    /// Longitudinal creep coefficient f11, N.
    pub f11: f64,
    /// Lateral creep coefficient f22, N.
    pub f22: f64,
    /// Lateral/spin creep coefficient f23, N·m.
    pub f23: f64,
    /// Spin creep coefficient f33, N·m².
    pub f33: f64,
}

impl CreepCoefficients {
    /// Kalker's coefficients for a given contact ellipse (see the type's docs for the formulas):
    /// C_ij are looked up at the ratio a/b of the ellipse.
    ///
    /// A degenerate ellipse (a or b not > 0, e.g. at zero normal load) gives all-zero
    /// coefficients.
    pub fn from_ellipse(
        ellipse: &ContactEllipse,
        shear_modulus_pa: f64,
        kalker: &KalkerTable,
    ) -> Self {
        if !(ellipse.a > 0.0 && ellipse.b > 0.0) {
            return Self::default();
        }
        let c = kalker.coefficients(ellipse.a / ellipse.b);
        let area_factor = ellipse.a * ellipse.b;
        let g_ab = shear_modulus_pa * area_factor;
        Self {
            f11: g_ab * c.c11,
            f22: g_ab * c.c22,
            f23: g_ab * area_factor.sqrt() * c.c23,
            f33: g_ab * area_factor * c.c33,
        }
    }
}

/// Kalker's creep coefficients (direct path): Hertz ellipse of `shape` under `normal_load` (N),
/// then [`CreepCoefficients::from_ellipse`] with the material's shear modulus.
///
/// `kalker` must have been prepared for `material.poisson_ratio` (not checked here, to keep this
/// function infallible; [`CreepShape::new`] checks it). A normal load ≤ 0 gives zero coefficients.
pub fn creep_coefficients(
    shape: &HertzShape,
    normal_load: f64,
    material: &ContactMaterial,
    kalker: &KalkerTable,
) -> CreepCoefficients {
    CreepCoefficients::from_ellipse(
        &shape.ellipse(normal_load),
        material.shear_modulus_pa,
        kalker,
    )
}

/// Linear creep forces, paper Eq. (5): `F_x = −f11·γx`, `F_y = −f22·γy − f23·γs`,
/// `M_z = f23·γy − f33·γs`.
#[inline]
pub fn linear_creep_forces(coefficients: &CreepCoefficients, creepages: &Creepages) -> CreepForces {
    CreepForces {
        longitudinal: -coefficients.f11 * creepages.longitudinal,
        lateral: -coefficients.f22 * creepages.lateral - coefficients.f23 * creepages.spin,
        spin_moment: coefficients.f23 * creepages.lateral - coefficients.f33 * creepages.spin,
    }
}

/// Shen–Hedrick–Elkins correction factor ε = F'/F, paper Eqs. (7)–(8), for the resultant linear
/// force `resultant` = F (N) and the friction limit `limit` = μN (N).
///
/// With u = F/(μN): `F'/(μN) = u − u²/3 + u³/27` for u ≤ 3, else 1. Dividing by u gives the form
/// used here, which needs no division by F and is exact at F = 0:
/// `ε = 1 − u/3 + u²/27` (u ≤ 3), `ε = 1/u` (u > 3). Both branches give ε = 1/3 with slope
/// −1/9 at u = 3, so ε is continuous with a continuous derivative there. ε lies in [0, 1] and
/// `ε·F ≤ μN`. A limit ≤ 0 (no normal load or no friction) gives ε = 0.
#[inline]
pub fn saturation_factor(resultant: f64, limit: f64) -> f64 {
    if limit.is_nan() || limit <= 0.0 {
        return 0.0;
    }
    let u = resultant.abs() / limit;
    if u <= 3.0 {
        1.0 + u * (u * (1.0 / 27.0) - 1.0 / 3.0)
    } else {
        1.0 / u
    }
}

/// Saturated creep forces, paper Eqs. (5)–(9): the linear forces of Eq. (5), their resultant
/// F = √(F_x² + F_y²) (Eq. (6)), the Shen–Hedrick–Elkins factor ε ([`saturation_factor`],
/// Eqs. (7)–(8)) and `ε·(F_x, F_y, M_z)` (Eq. (9)).
///
/// `normal_load` is N (N), `friction_coefficient` is μ. N ≤ 0 (wheel lift-off) or μ ≤ 0 gives
/// zero forces. Each creepage is clamped to ±[`MAX_CREEPAGE`] (a numerical guard, see there).
/// For coefficients from this module the result is finite for all finite inputs.
#[inline]
pub fn creep_forces(
    coefficients: &CreepCoefficients,
    creepages: &Creepages,
    normal_load: f64,
    friction_coefficient: f64,
) -> CreepForces {
    let limit = friction_coefficient * normal_load;
    if limit.is_nan() || limit <= 0.0 {
        return CreepForces::default();
    }
    let clamped = Creepages {
        longitudinal: creepages.longitudinal.clamp(-MAX_CREEPAGE, MAX_CREEPAGE),
        lateral: creepages.lateral.clamp(-MAX_CREEPAGE, MAX_CREEPAGE),
        spin: creepages.spin.clamp(-MAX_CREEPAGE, MAX_CREEPAGE),
    };
    let linear = linear_creep_forces(coefficients, &clamped);
    let resultant =
        (linear.longitudinal * linear.longitudinal + linear.lateral * linear.lateral).sqrt();
    let epsilon = saturation_factor(resultant, limit);
    CreepForces {
        longitudinal: epsilon * linear.longitudinal,
        lateral: epsilon * linear.lateral,
        spin_moment: epsilon * linear.spin_moment,
    }
}

/// Geometry- and material-only part of the creep law at one contact point (precomputed path).
///
/// Holds `k11 = G·mn·s²·C11`, `k22 = G·mn·s²·C22`, `k23 = G·(mn)^{3/2}·s³·C23`,
/// `k33 = G·(mn)²·s⁴·C33` with `s = [3(1−ν²)/(2E(A+B))]^{1/3}` (the Hertz length scale, m/N^{1/3})
/// and C_ij at the load-independent ratio a/b of the Hertz ellipse, so that
/// `f11 = k11·N^{2/3}`, `f22 = k22·N^{2/3}`, `f23 = k23·N`, `f33 = k33·N^{4/3}`
/// (the corrected Eq. (4), see [`CreepCoefficients`]).
///
/// Building one costs one Hertz solve (a few Newton steps on complete elliptic integrals) and one
/// Kalker lookup; evaluating it costs one cube root. The vehicle model should build one per point
/// of its contact-geometry table (the k's may also be interpolated between table points).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepShape {
    hertz: HertzShape,
    k11: f64,
    k22: f64,
    k23: f64,
    k33: f64,
}

impl CreepShape {
    /// Precomputes the creep law for the principal relative curvatures `curvatures`.
    ///
    /// Fails if the material is invalid ([`ContactMaterial::validate`]), if the curvatures are
    /// rejected by [`HertzShape::new`], if `kalker` was prepared for another Poisson's ratio, or
    /// if the coefficients would overflow (only for material constants far outside any physical
    /// range).
    pub fn new(
        curvatures: &RelativeCurvatures,
        material: &ContactMaterial,
        kalker: &KalkerTable,
    ) -> Result<Self, ContactError> {
        material.validate()?;
        if (kalker.poisson_ratio() - material.poisson_ratio).abs() > 1e-12 {
            return Err(ContactError::PoissonRatioMismatch {
                material: material.poisson_ratio,
                table: kalker.poisson_ratio(),
            });
        }
        let hertz = HertzShape::new(curvatures, material)?;
        let c = kalker.coefficients(hertz.aspect_ratio());
        let mn = hertz.longitudinal_factor() * hertz.lateral_factor();
        let s = hertz.length_scale();
        let g = material.shear_modulus_pa;
        let area_scale = g * mn * s * s;
        let shape = Self {
            hertz,
            k11: area_scale * c.c11,
            k22: area_scale * c.c22,
            k23: area_scale * mn.sqrt() * s * c.c23,
            k33: area_scale * mn * s * s * c.c33,
        };
        let at_max = shape.coefficients(MAX_NORMAL_LOAD_N);
        let largest = at_max.f11.max(at_max.f22).max(at_max.f23).max(at_max.f33) * MAX_CREEPAGE;
        if largest.is_nan() || largest > MAX_LINEAR_FORCE {
            return Err(ContactError::InvalidParameter {
                name: "young_modulus_pa",
                value: material.young_modulus_pa,
                allowed: "together with shear_modulus_pa and the curvatures it gives creep \
                          coefficients beyond 1e147 N: use physical material constants \
                          (steel E = 2.1e11 Pa, G = 8.08e10 Pa)"
                    .into(),
            });
        }
        Ok(shape)
    }

    /// The Hertz shape (ellipse factors, effective curvatures) this creep law was built from.
    pub fn hertz(&self) -> &HertzShape {
        &self.hertz
    }

    /// The geometry factors (k11 (N^{1/3}), k22 (N^{1/3}), k23 (m), k33 (m²/N^{1/3})) such that
    /// `f11 = k11·N^{2/3}`, `f22 = k22·N^{2/3}`, `f23 = k23·N`, `f33 = k33·N^{4/3}`.
    pub fn load_factors(&self) -> [f64; 4] {
        [self.k11, self.k22, self.k23, self.k33]
    }

    /// Kalker's coefficients at normal load `normal_load` (N), corrected Eq. (4).
    ///
    /// The load is clamped to [0, [`MAX_NORMAL_LOAD_N`]]; N ≤ 0 gives zero coefficients.
    #[inline]
    pub fn coefficients(&self, normal_load: f64) -> CreepCoefficients {
        let load = normal_load.clamp(0.0, MAX_NORMAL_LOAD_N);
        let cube_root = load.cbrt();
        let two_thirds = cube_root * cube_root;
        CreepCoefficients {
            f11: self.k11 * two_thirds,
            f22: self.k22 * two_thirds,
            f23: self.k23 * load,
            f33: self.k33 * load * cube_root,
        }
    }

    /// One complete creep-force evaluation (the benchmark's unit of work): coefficients at
    /// `normal_load` ([`CreepShape::coefficients`]), linear forces (Eq. (5)) and the
    /// Shen–Hedrick–Elkins saturation (Eqs. (6)–(9)) with friction coefficient
    /// `friction_coefficient` ([`creep_forces`]).
    #[inline]
    pub fn forces(
        &self,
        creepages: &Creepages,
        normal_load: f64,
        friction_coefficient: f64,
    ) -> CreepForces {
        let load = normal_load.min(MAX_NORMAL_LOAD_N);
        creep_forces(
            &self.coefficients(load),
            creepages,
            load,
            friction_coefficient,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_polynomial_equals_one_minus_cube() {
        // F'/(μN) = 1 − (1 − u/3)³ for u ≤ 3 (the paper's polynomial, factored).
        for i in 1..=300 {
            let u = f64::from(i) * 0.01;
            let epsilon = saturation_factor(u, 1.0);
            let expected = (1.0 - (1.0 - u / 3.0).powi(3)) / u;
            assert!((epsilon - expected).abs() <= 1e-13, "u = {u}");
        }
    }

    #[test]
    fn saturation_factor_limits() {
        assert_eq!(saturation_factor(0.0, 1.0), 1.0);
        assert_eq!(saturation_factor(5.0, 0.0), 0.0);
        assert_eq!(saturation_factor(5.0, -1.0), 0.0);
        assert_eq!(saturation_factor(f64::INFINITY, 1.0), 0.0);
        assert!((saturation_factor(30.0, 1.0) - 1.0 / 30.0).abs() < 1e-15);
    }

    #[test]
    fn default_material_is_isotropic_steel() {
        let m = ContactMaterial::default();
        assert!(m.validate().is_ok());
        let isotropic = m.young_modulus_pa / (2.0 * (1.0 + m.poisson_ratio));
        assert!((m.shear_modulus_pa / isotropic - 1.0).abs() < 1e-15);
        assert!(ContactParameters::default().validate().is_ok());
    }
}
