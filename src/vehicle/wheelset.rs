//! One wheelset on its rails: creepages from the contact-point velocities, creep forces, the
//! normal forces and the lateral and yaw accelerations (paper (A1), (A2), Eq. (10), §2.2).
//!
//! The wheelset's roll φ_w and vertical displacement z_w are not states: they follow from the
//! lateral displacement through the contact table, φ_w = Φ(y), z_w = Z(y), so that
//! `φ̈_w = Φ'·ÿ + Φ''·ẏ²` and `z̈_w = Z'·ÿ + Z''·ẏ²`. Once the creep forces are fixed, the
//! lateral, vertical and roll equations are linear in (ÿ_w, N_L, N_R): a 3×3 system, solved
//! exactly. This is the paper's Eq. (10) with its dependence on the accelerations resolved
//! rather than iterated. The creep forces depend on N (Kalker's coefficients ∝ N^{2/3}, N,
//! N^{4/3}; saturation μN), so N is found by Newton's method on the two normal forces, starting
//! from the cube roots the caller passes in ([`NormalForceStart`]: in an integration the
//! previous evaluation's last iterates, otherwise the static wheel load), so that the
//! right-hand side is a pure function of the state and that start. The accepted result is the
//! linearised update of the last iterate, N + ΔN with the creep forces moved along their
//! derivatives, whose error is of
//! second order in ΔN; so the iteration can stop once Newton's quadratic rate puts that error
//! below the tolerance (`converges_quadratically`), one iteration before the correction itself
//! falls below it (`docs/performance.md`).
//!
//! The four wheelsets are solved together (`solve_all`): each is set up, then their Newton
//! iterations advance one step at a time in turn, so that the processor overlaps the four
//! independent chains of square roots and divisions (about 20 % faster than one wheelset after
//! the other); the arithmetic of each wheelset is the same as if it were solved alone. With
//! AVX2 the four iterations run in the lanes of one register, their arithmetic and their
//! decisions (convergence, the next iterate, its cube root) alike, so that the iteration
//! never leaves the registers until every wheelset has converged.
//!
//! Forces on the wheelset at the contact of side σ (+1 left, −1 right), in the track frame
//! (y left, z up), with δ the contact angle in the track plane (positive when the normal on
//! the wheel points towards the track centre):
//! normal N along `(−σ sin δ, cos δ)`, lateral creep force F_y along the contact tangent
//! `(cos δ, σ sin δ)`, longitudinal creep force F_x along x, spin moment M_z about the normal.
//! The contact point lies at `(0, σ·a, −r)` in wheelset axes, a the lateral distance from the
//! wheelset centre and r the rolling radius.

use super::instruction_set::InstructionSet;
#[cfg(target_arch = "x86_64")]
use super::lanes::{F64x4, Mask};
#[cfg(target_arch = "x86_64")]
use super::wheel_rail::CreepLanes;
use super::wheel_rail::{CreepAtCreepages, CreepLaw, MAX_NORMAL_LOAD_CUBE_ROOT};
use crate::contact::creep::{CreepForces, Creepages};
use crate::contact::table::ContactLookup;
use crate::track::TrackPoint;

/// Largest number of Newton iterations on the normal forces.
pub const MAX_NORMAL_FORCE_ITERATIONS: usize = 20;

/// A Newton correction smaller than this fraction of the normal force is in the range of
/// quadratic convergence, where the first-order error estimate of the iteration holds.
const ASYMPTOTIC_STEP: f64 = 1e-4;

/// Round-off of one evaluated residual `N − (b + X_L·F_yL + X_R·F_yR)`, in units of
/// `f64::EPSILON` times the sum of the magnitudes of its terms. Each term carries the rounding
/// of its own evaluation: N = c³ two roundings, the products and sums one each, and the creep
/// force F_y that of the creep law (a square root, a cube root, a division and the saturation's
/// polynomial, some 10 roundings); 32 bounds this with a margin of two.
const RESIDUAL_ROUNDOFF_ULPS: f64 = 32.0;

/// A correction that shrank by less than this factor from the previous one is no longer
/// converging at Newton's rate (which would shrink it quadratically, at least by this much
/// once it is as small as the round-off bound).
const STAGNATION_RATIO: f64 = 0.5;

/// Whether a Newton iteration has converged: its correction `size` is below the absolute
/// `tolerance`, or the iteration stagnates (the correction did not shrink by
/// [`STAGNATION_RATIO`] from `previous`) while the correction is below `roundoff`, the size
/// that rounding of the residual alone produces. Below `roundoff` the computed correction is
/// noise, so further iterations cannot improve the solution; the accepted normal forces are
/// then accurate to `max(tolerance, roundoff)` to first order. `LaneIteration::advance`
/// repeats this test in lanes; a change here must be made there too (the configuration test
/// `every_instruction_set_gives_the_same_right_hand_side_bit_for_bit` compares the two).
#[inline]
fn has_converged(size: f64, previous: f64, tolerance: f64, roundoff: f64) -> bool {
    size < tolerance || (size > STAGNATION_RATIO * previous && size <= roundoff)
}

/// Margin on the error that Newton's quadratic rate predicts for the linearised update (see
/// [`converges_quadratically`]): the rate's constant, estimated from two corrections, may be
/// off by this factor.
const QUADRATIC_MARGIN: f64 = 0.1;

/// Whether accepting the linearised update by a correction of `size` leaves an error below
/// `tolerance`, by Newton's quadratic rate: with e_{k+1} ≈ K·e_k² and K estimated from this
/// correction and the `previous` one (K ≈ size/previous²), the update's error is about the
/// next correction, size·(size/previous)²; it must be below [`QUADRATIC_MARGIN`]·`tolerance`,
/// with a previous correction to estimate from (finite) and this one in the asymptotic range
/// (below `asymptotic`, [`ASYMPTOTIC_STEP`] of the normal force). It saves the last iteration
/// of a run that converges from afar (corrections of 26 kN, 160 N, 0.3 N: the update by 0.3 N
/// leaves about 1e-7 N, where `has_converged` needs a fourth iteration).
/// `LaneIteration::advance` repeats this test in lanes.
#[inline]
fn converges_quadratically(size: f64, previous: f64, tolerance: f64, asymptotic: f64) -> bool {
    previous.is_finite()
        && size < asymptotic
        && size * size * size < QUADRATIC_MARGIN * tolerance * previous * previous
}

/// Where the four wheelsets' normal-force iterations start (Newton's method on the paper's
/// Eq. (10), see the module docs): the cube roots N^{1/3} of the left and right wheels'
/// normal forces, by wheelset.
///
/// [`VehicleModel::derivatives_from`] starts from it and leaves in it the last iterates of its
/// own iterations, the start for the next evaluation nearby in time; an integration hands it
/// from each evaluation to the next ([`crate::solve::OdeSystem::Start`]) and a simulation keeps
/// it with its state. A cube root that is zero (the default), not finite or above
/// [`NormalForceStart::MAX_CUBE_ROOT`] in magnitude starts that wheel from the static load, as
/// [`VehicleModel::derivatives`] starts every wheel; so every value is a valid start, and each
/// gives the same normal forces to within the iteration's accuracy (max(tolerance, round-off),
/// `docs/performance.md`). A lifting wheel's iterate may be negative (its unconstrained
/// solution; the lifted wheelset is then solved from the static load).
///
/// [`VehicleModel::derivatives_from`]: crate::vehicle::model::VehicleModel::derivatives_from
/// [`VehicleModel::derivatives`]: crate::vehicle::model::VehicleModel::derivatives
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalForceStart {
    /// N^{1/3} of the left and right wheel of wheelsets 1–4.
    pub cube_roots: [[f64; 2]; 4],
}

impl NormalForceStart {
    /// Largest magnitude of a cube root that is used as a start, N^{1/3}: that of the largest
    /// normal force the creep law takes, [`crate::contact::creep::MAX_NORMAL_LOAD_N`].
    pub const MAX_CUBE_ROOT: f64 = MAX_NORMAL_LOAD_CUBE_ROOT;
}

/// Constant properties of a wheelset in the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct WheelsetProperties {
    /// m_w, kg.
    pub mass: f64,
    /// I_wx, kg·m².
    pub roll_inertia: f64,
    /// I_wy, kg·m².
    pub spin_inertia: f64,
    /// I_wz, kg·m².
    pub yaw_inertia: f64,
    /// Height of the axle above the rail tops (lever arm of the cant acceleration), m.
    pub centre_height: f64,
    /// g, m/s².
    pub gravity: f64,
    /// Static force of the two primary vertical springs on the wheelset, 2·P_p, N.
    pub static_suspension_load: f64,
    /// Cube root of the normal force of one wheel in the static state, N^{1/3}: the start of
    /// the normal-force iteration.
    pub static_normal_force_cube_root: f64,
    /// Convergence tolerance of the normal forces, N.
    pub tolerance: f64,
    /// Lateral distance of the tape circles from the wheelset centre, m.
    pub tape_circle_lateral: f64,
    /// Rolling radius of the centred wheelset: spin Ω = V / this, m.
    pub spin_radius: f64,
    /// Friction coefficient μ.
    pub friction: f64,
}

/// What the rails' irregularity adds to a wheelset's kinematics (all zero on the design track,
/// see [`crate::vehicle::wheel_rail::WheelRailContact::lookup_on_rails`]): the parts of the
/// wheelset's roll and vertical velocities and accelerations that the rails' motion imposes
/// beyond the terms in ẏ_w and ÿ_w of the contact table, and the apparent vertical rate of
/// each rail under its wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct RailKinematics {
    /// Roll rate of the wheelset not proportional to ẏ_w, rad/s.
    pub roll_rate: f64,
    /// Vertical velocity of the wheelset not proportional to ẏ_w, m/s.
    pub vertical_rate: f64,
    /// Roll acceleration of the wheelset not proportional to ÿ_w, rad/s².
    pub roll_acceleration: f64,
    /// Vertical acceleration of the wheelset not proportional to ÿ_w, m/s².
    pub vertical_acceleration: f64,
    /// Apparent vertical rate V·dz/ds of the left and right rail under the wheel, m/s: the
    /// rate at which the wheel moves along the rail's vertical slope, which is not slip.
    pub rail_vertical_rate: [f64; 2],
}

/// The motion of a wheelset and the loads on it, input to [`solve_all`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct WheelsetMotion<'a> {
    /// ẏ_w, m/s.
    pub lateral_rate: f64,
    /// ψ_w, rad.
    pub yaw: f64,
    /// ψ̇_w, rad/s.
    pub yaw_rate: f64,
    /// The contact at y_w.
    pub contact: &'a ContactLookup,
    /// The creep laws at y_w (left, right).
    pub creep_laws: &'a [CreepLaw; 2],
    /// What the rails' irregularity adds to the kinematics (zero on the design track).
    pub rails: &'a RailKinematics,
    /// Track quantities at the wheelset.
    pub track: &'a TrackPoint,
    /// Sine and cosine of the cant angle at the wheelset.
    pub cant_trig: (f64, f64),
    /// V, m/s (> 0).
    pub speed: f64,
    /// dV/dt, m/s².
    pub speed_rate: f64,
    /// Suspension generalized forces on (y, z, φ, ψ) of the wheelset, changes from the static
    /// state (N, N, N·m, N·m).
    pub suspension: [f64; 4],
    /// Where the normal-force iteration starts: N^{1/3} of the left and right wheel (see
    /// [`NormalForceIteration::start`]).
    pub start: [f64; 2],
}

/// The solved contact of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelContact {
    /// Normal force N ≥ 0, N.
    pub normal_force: f64,
    /// Creepages γx, γy, γs.
    pub creepages: Creepages,
    /// Saturated creep forces F_x, F_y and spin moment M_z on the wheel (paper Eq. (9)).
    pub creep_forces: CreepForces,
    /// Contact angle δ in the track plane, rad.
    pub contact_angle: f64,
    /// Rolling radius r, m.
    pub rolling_radius: f64,
    /// Lateral distance a of the contact point from the wheelset centre, m.
    pub contact_lateral: f64,
    /// Lateral (y) component of the contact force on the wheelset, track frame, N.
    pub lateral_force: f64,
    /// Vertical (z) component of the contact force on the wheelset, track frame, N.
    pub vertical_force: f64,
    /// The rigid contact would need a negative normal force: the wheel is treated as lifted
    /// (N = 0, no creep forces) and the wheelset's roll equation is dropped.
    pub lifted: bool,
}

/// The solved wheelset: accelerations and both contacts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetSolution {
    /// ÿ_w, m/s².
    pub lateral_acceleration: f64,
    /// ψ̈_w, rad/s².
    pub yaw_acceleration: f64,
    /// Left and right contact.
    pub wheels: [WheelContact; 2],
    /// Newton iterations used for the normal forces.
    pub iterations: usize,
    /// N^{1/3} of the left and right wheel at the last iterate of the two-wheel Newton
    /// iteration (a lifting wheel's may be negative): the start of the next evaluation's.
    pub last_iterate: [f64; 2],
}

/// Why a wheelset could not be solved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum WheelsetFailure {
    /// The normal-force iteration did not converge; the last correction, N.
    NotConverged { correction: f64 },
    /// The 3×3 system of the lateral, vertical and roll equations is singular.
    Singular,
}

/// Sides in storage order: left (σ = +1), right (σ = −1).
const SIDES: [f64; 2] = [1.0, -1.0];

/// Geometry of one contact, fixed during the normal-force iteration.
#[derive(Debug, Clone, Copy, Default)]
struct SideGeometry {
    sin_angle: f64,
    cos_angle: f64,
    lateral: f64,
    creepages: Creepages,
}

/// Sine and cosine of a cant angle, without the library call on level track (exact there).
#[inline]
pub(crate) fn cant_sin_cos(cant: f64) -> (f64, f64) {
    if cant == 0.0 {
        (0.0, 1.0)
    } else {
        cant.sin_cos()
    }
}

/// Sine and cosine of `x`: for |x| ≤ π/4 their Taylor series to x¹⁷ and x¹⁸ (truncation error
/// below 1e-19, so within about an ulp of the library functions), the library beyond. Roll
/// angles and tread contact angles lie well inside; flange contact angles use the library.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > std::f64::consts::FRAC_PI_4 {
        return x.sin_cos();
    }
    let x2 = x * x;
    let sine_series = -1.0 / 6.0
        + x2 * (1.0 / 120.0
            + x2 * (-1.0 / 5_040.0
                + x2 * (1.0 / 362_880.0
                    + x2 * (-1.0 / 39_916_800.0
                        + x2 * (1.0 / 6_227_020_800.0
                            + x2 * (-1.0 / 1_307_674_368_000.0
                                + x2 * (1.0 / 355_687_428_096_000.0)))))));
    let cosine_series = -0.5
        + x2 * (1.0 / 24.0
            + x2 * (-1.0 / 720.0
                + x2 * (1.0 / 40_320.0
                    + x2 * (-1.0 / 3_628_800.0
                        + x2 * (1.0 / 479_001_600.0
                            + x2 * (-1.0 / 87_178_291_200.0
                                + x2 * (1.0 / 20_922_789_888_000.0
                                    + x2 * (-1.0 / 6_402_373_705_728_000.0))))))));
    (x + x * x2 * sine_series, 1.0 + x2 * cosine_series)
}

/// Range of [`cube_root_of`]'s own iteration: within it y³ cannot leave the range of `f64`.
const CUBE_ROOT_RANGE: (f64, f64) = (1e-150, 1e150);

/// Halley steps of [`cube_root_of`]: with the estimate within 10 %, three leave only rounding.
const CUBE_ROOT_STEPS: usize = 3;

/// The estimate of `x`'s cube root that divides the exponent bits by three (within 10 % in
/// [`CUBE_ROOT_RANGE`]).
#[inline]
fn cube_root_estimate(x: f64) -> f64 {
    /// Bits of 2^(1023 − 1023/3) = the exponent bias times 2/3, in the exponent field.
    const EXPONENT_OFFSET: u64 = 682 << 52;
    f64::from_bits(x.to_bits() / 3 + EXPONENT_OFFSET)
}

/// Cube root of `x`: three Halley steps `y ← y + y·((|x| − y³)/(2y³ + |x|))` (cubic
/// convergence) from [`cube_root_estimate`] of |x|, with the sign of `x` restored (∛ is odd),
/// which leaves only rounding error (about an ulp of `f64::cbrt`). Negative arguments are the
/// iterates of a wheel that lifts. Where |x| is outside [`CUBE_ROOT_RANGE`] (zero,
/// non-finite, or where y³ could leave the range of `f64`) the library is used.
#[inline]
pub(crate) fn cube_root_of(x: f64) -> f64 {
    let magnitude = x.abs();
    if !(CUBE_ROOT_RANGE.0..=CUBE_ROOT_RANGE.1).contains(&magnitude) {
        return x.cbrt();
    }
    let mut y = cube_root_estimate(magnitude);
    for _ in 0..CUBE_ROOT_STEPS {
        let cube = y * y * y;
        y += y * ((magnitude - cube) / (2.0 * cube + magnitude));
    }
    if x < 0.0 {
        -y
    } else {
        y
    }
}

/// Inverse of a 3×3 matrix, `None` if it is singular.
fn inverse3(a: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    let c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    let c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    let determinant = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if !determinant.is_normal() {
        return None;
    }
    let d = 1.0 / determinant;
    Some([
        [
            c00 * d,
            (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * d,
            (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * d,
        ],
        [
            c01 * d,
            (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * d,
            (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * d,
        ],
        [
            c02 * d,
            (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * d,
            (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * d,
        ],
    ])
}

fn multiply3(a: &[[f64; 3]; 3], x: &[f64; 3]) -> [f64; 3] {
    a.map(|row| row[0] * x[0] + row[1] * x[1] + row[2] * x[2])
}

/// The unknowns (ÿ, N_L, N_R) as an affine function of the lateral creep forces:
/// `u = base + left·F_yL + right·F_yR`, with the normal force of a lifted wheel held at 0.
#[derive(Debug, Clone, Copy, Default)]
struct AffineSolution {
    base: [f64; 3],
    left: [f64; 3],
    right: [f64; 3],
}

impl AffineSolution {
    #[inline(always)]
    fn at(&self, lateral_forces: [f64; 2]) -> [f64; 3] {
        let [left, right] = lateral_forces;
        let (base, on_left, on_right) = (&self.base, &self.left, &self.right);
        [
            base[0] + on_left[0] * left + on_right[0] * right,
            base[1] + on_left[1] * left + on_right[1] * right,
            base[2] + on_left[2] * left + on_right[2] * right,
        ]
    }
}

/// A wheelset with its contact geometry and linear system set up, ready for the
/// normal-force iteration.
#[derive(Debug, Clone, Copy, Default)]
struct Prepared {
    sides: [SideGeometry; 2],
    /// Rows: lateral, vertical and roll equations; columns: ÿ, N_L, N_R.
    matrix: [[f64; 3]; 3],
    /// Right-hand side of the three equations without the creep forces.
    base: [f64; 3],
    /// Coefficients of the left and right lateral creep forces in the three equations.
    columns: [[f64; 3]; 2],
    /// The unknowns as an affine function of the lateral creep forces.
    full: AffineSolution,
    /// Spin Ω = V/r₀, rad/s.
    spin: f64,
    /// Absolute roll rate of the wheelset, rad/s.
    roll_rate: f64,
    /// The creep laws of the left and right wheel at their creepages.
    creep: [CreepAtCreepages; 2],
}

/// The converged normal-force iteration: the creep forces of its linearised update (the last
/// iterate's, moved along their derivatives by Newton's correction, see [`linearised`]).
#[derive(Debug, Clone, Copy, Default)]
struct Converged {
    iterations: usize,
    forces: [CreepForces; 2],
}

/// The creep forces `forces` at a load N moved to N + `correction` along their derivatives
/// `slopes`: the accepted iterate's update, whose error is of second order in the correction.
#[inline]
fn linearised(forces: &CreepForces, slopes: &CreepForces, correction: f64) -> CreepForces {
    CreepForces {
        longitudinal: forces.longitudinal + slopes.longitudinal * correction,
        lateral: forces.lateral + slopes.lateral * correction,
        spin_moment: forces.spin_moment + slopes.spin_moment * correction,
    }
}

/// Where a wheelset's normal-force iteration stands.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Status {
    Pending,
    Converged,
    Failed(WheelsetFailure),
}

/// The state of Newton's method on the two normal forces of one wheelset, iterating on their
/// cube roots (Kalker's coefficients need N^{1/3}; see `CreepLaw::forces_at_cube_root`).
#[derive(Debug, Clone, Copy)]
struct NormalForceIteration {
    cube_roots: [f64; 2],
    last_correction: f64,
}

impl NormalForceIteration {
    /// The iteration from the cube roots `start` (N^{1/3} of the left and right wheel); a
    /// wheel whose start is zero, not finite or above [`NormalForceStart::MAX_CUBE_ROOT`] in
    /// magnitude starts from the static load.
    #[inline(always)]
    fn start(properties: &WheelsetProperties, start: [f64; 2]) -> Self {
        let from = |cube_root: f64| {
            if cube_root != 0.0 && cube_root.abs() <= NormalForceStart::MAX_CUBE_ROOT {
                cube_root
            } else {
                properties.static_normal_force_cube_root
            }
        };
        Self {
            cube_roots: start.map(from),
            last_correction: f64::INFINITY,
        }
    }

    /// Takes the Newton iteration number `iteration` (from 1) whose arithmetic is `step`: on
    /// convergence writes the result to `converged`, otherwise moves to the next iterate.
    /// Converged (see [`has_converged`]) when the correction is below the absolute tolerance,
    /// when the first-order error estimate is below it in the range of quadratic convergence,
    /// when the correction stagnates at the round-off of the residual, or when Newton's rate
    /// puts the linearised update's error below the tolerance ([`converges_quadratically`]);
    /// the accepted normal forces (the linearised update, see [`linearised`]) are then
    /// accurate to `max(tolerance, roundoff)`, where `roundoff` is
    /// [`RESIDUAL_ROUNDOFF_ULPS`]·ε times the magnitudes of the residual's terms, through the
    /// inverse Jacobian.
    #[inline(always)]
    fn advance(
        &mut self,
        properties: &WheelsetProperties,
        step: &NewtonStep,
        iteration: usize,
        converged: &mut Converged,
    ) -> Status {
        let correction = step.correction;
        let size = correction[0].abs().max(correction[1].abs());
        let roundoff = match step.inverse {
            Some(inverse) => {
                step.roundoff_through_inverse[0].max(step.roundoff_through_inverse[1])
                    * inverse.abs()
            }
            None => step.roundoff_rows[0].max(step.roundoff_rows[1]),
        };
        let error = step.error_rows[0].abs().max(step.error_rows[1].abs());
        let normal = step.normal;
        let tolerance = properties.tolerance;
        let asymptotic = ASYMPTOTIC_STEP * normal[0].min(normal[1]);
        if has_converged(size, self.last_correction, tolerance, roundoff)
            || (error < tolerance && size < asymptotic)
            || converges_quadratically(size, self.last_correction, tolerance, asymptotic)
        {
            *converged = Converged {
                iterations: iteration,
                forces: [
                    linearised(&step.forces[0], &step.slopes[0], correction[0]),
                    linearised(&step.forces[1], &step.slopes[1], correction[1]),
                ],
            };
            return Status::Converged;
        }
        if !size.is_finite() {
            return Status::Failed(WheelsetFailure::NotConverged { correction: size });
        }
        self.last_correction = size;
        for k in 0..2 {
            self.cube_roots[k] = next_cube_root(self.cube_roots[k], normal[k], correction[k]);
        }
        Status::Pending
    }
}

/// The arithmetic of one Newton iteration of a wheelset's normal forces
/// ([`Prepared::newton_step`]), before the decisions of [`NormalForceIteration::advance`].
#[derive(Debug, Clone, Copy, Default)]
struct NewtonStep {
    /// Creep forces of the left and right wheel at the iterate.
    forces: [CreepForces; 2],
    /// Their derivatives with respect to the normal force.
    slopes: [CreepForces; 2],
    /// The iterate's normal forces N = c³.
    normal: [f64; 2],
    /// Newton's correction of the normal forces.
    correction: [f64; 2],
    /// 1/det of the residual's Jacobian, `None` where the determinant is not a normal number.
    inverse: Option<f64>,
    /// Round-off bound of each residual row.
    roundoff_rows: [f64; 2],
    /// The round-off bounds through the adjugate of the Jacobian (the inverse times det).
    roundoff_through_inverse: [f64; 2],
    /// (I − J)·correction, by row: the first-order error of the iterate's own solution, which
    /// the linearised update removes.
    error_rows: [f64; 2],
}

impl Prepared {
    /// Sets up the contact geometry, the creepages and the linear system of `motion`.
    #[inline(always)]
    fn prepare(
        &mut self,
        properties: &WheelsetProperties,
        motion: &WheelsetMotion<'_>,
    ) -> Result<(), WheelsetFailure> {
        let contact = &motion.contact.contact;
        let [roll_slope, roll_curvature] = motion.contact.roll_derivatives;
        let [height_slope, height_curvature] = motion.contact.height_derivatives;
        let (sin_roll, cos_roll) = sin_cos(contact.roll);
        let speed = motion.speed;
        let track = motion.track;
        let (sin_cant, cos_cant) = motion.cant_trig;
        let inverse_speed = 1.0 / speed;
        let inverse_spin_radius = 1.0 / properties.spin_radius;
        // Absolute yaw and roll rates of the wheelset, and its vertical velocity.
        let yaw_rate = motion.yaw_rate - track.curvature * speed;
        let rails = motion.rails;
        let roll_rate = roll_slope * motion.lateral_rate + track.cant_rate + rails.roll_rate;
        let vertical_rate = height_slope * motion.lateral_rate + rails.vertical_rate;
        let spin = speed * inverse_spin_radius;

        let mut sides = [SideGeometry::default(); 2];
        let mut normal_moment = [0.0; 2];
        let mut tangent_moment = [0.0; 2];
        for (k, (&sigma, side_contact)) in SIDES
            .iter()
            .zip([&contact.left, &contact.right])
            .enumerate()
        {
            let (sin_angle, cos_angle) = sin_cos(side_contact.contact_angle);
            let lateral = properties.tape_circle_lateral + side_contact.wheel_position;
            let radius = side_contact.rolling_radius;
            // Contact point relative to the wheelset centre in the track frame (rolled by φ_w).
            let point_y = sigma * lateral * cos_roll + radius * sin_roll;
            let point_z = sigma * lateral * sin_roll - radius * cos_roll;
            normal_moment[k] = point_y * cos_angle + sigma * sin_angle * point_z;
            tangent_moment[k] = sigma * point_y * sin_angle - point_z * cos_angle;
            // Slip velocity of the wheel material at the contact (the rail is at rest),
            // divided by V. On an irregular rail the wheel's vertical velocity along the rail's
            // slope is rolling, not slip; laterally, the rate along the rail's alignment and the
            // rail's yaw cancel, so the lateral slip keeps its form (`docs/model.md`).
            let lateral_slip = motion.lateral_rate - speed * motion.yaw + radius * roll_rate;
            let vertical_slip =
                vertical_rate + sigma * lateral * roll_rate - rails.rail_vertical_rate[k];
            // Angle of the contact plane to the (rolled) axle: δ − σ·φ_w.
            let axle_angle_sine = sin_angle * cos_roll - sigma * cos_angle * sin_roll;
            sides[k] = SideGeometry {
                sin_angle,
                cos_angle,
                lateral,
                creepages: Creepages {
                    longitudinal: 1.0
                        - radius * inverse_spin_radius
                        - sigma * lateral * yaw_rate * inverse_speed,
                    lateral: (lateral_slip * cos_angle + sigma * vertical_slip * sin_angle)
                        * inverse_speed,
                    spin: yaw_rate * cos_angle * inverse_speed
                        - sigma * axle_angle_sine * inverse_spin_radius,
                },
            };
        }
        let [left, right] = sides;

        let mass = properties.mass;
        let roll_inertia = properties.roll_inertia;
        let gravity = properties.gravity;
        let centripetal = speed * speed * track.curvature;
        let rate_squared = motion.lateral_rate * motion.lateral_rate;
        let [suspension_y, suspension_z, suspension_roll, _] = motion.suspension;
        let matrix = [
            [mass, left.sin_angle, -right.sin_angle],
            [mass * height_slope, -left.cos_angle, -right.cos_angle],
            [
                roll_inertia * roll_slope,
                -normal_moment[0],
                -normal_moment[1],
            ],
        ];
        let base = [
            suspension_y
                + mass
                    * (centripetal * cos_cant - gravity * sin_cant
                        + properties.centre_height * track.cant_accel),
            suspension_z
                - properties.static_suspension_load
                - mass * (gravity * cos_cant + centripetal * sin_cant)
                - mass * height_curvature * rate_squared
                - mass * rails.vertical_acceleration,
            suspension_roll
                - roll_inertia
                    * (roll_curvature * rate_squared + track.cant_accel + rails.roll_acceleration)
                + properties.spin_inertia * spin * yaw_rate,
        ];
        let columns = [
            [left.cos_angle, left.sin_angle, tangent_moment[0]],
            [right.cos_angle, -right.sin_angle, tangent_moment[1]],
        ];
        let inverse = inverse3(&matrix).ok_or(WheelsetFailure::Singular)?;
        let full = AffineSolution {
            base: multiply3(&inverse, &base),
            left: multiply3(&inverse, &columns[0]),
            right: multiply3(&inverse, &columns[1]),
        };
        // Field by field: the wheelset is prepared in place.
        self.creep = [
            motion.creep_laws[0].at(&left.creepages),
            motion.creep_laws[1].at(&right.creepages),
        ];
        self.sides = sides;
        self.matrix = matrix;
        self.base = base;
        self.columns = columns;
        self.full = full;
        self.spin = spin;
        self.roll_rate = roll_rate;
        Ok(())
    }

    /// Creep forces of wheel `k` and their derivatives with respect to N at the normal force
    /// `cube_root`³.
    #[inline]
    fn creep(
        &self,
        properties: &WheelsetProperties,
        k: usize,
        cube_root: f64,
    ) -> (CreepForces, CreepForces) {
        self.creep[k].forces_at_cube_root(cube_root, properties.friction)
    }

    /// The arithmetic of one Newton iteration on the normal forces at the iterate
    /// `cube_roots` (N^{1/3} of the left and right wheel); [`NormalForceIteration::advance`]
    /// decides what follows from it.
    #[inline(always)]
    fn newton_step(&self, properties: &WheelsetProperties, cube_roots: [f64; 2]) -> NewtonStep {
        let full = &self.full;
        let (left_forces, left_slopes) = self.creep(properties, 0, cube_roots[0]);
        let (right_forces, right_slopes) = self.creep(properties, 1, cube_roots[1]);
        let (left_slope, right_slope) = (left_slopes.lateral, right_slopes.lateral);
        let target = full.at([left_forces.lateral, right_forces.lateral]);
        let normal = cube_roots.map(|c| c * c * c);
        let residual = [normal[0] - target[1], normal[1] - target[2]];
        // Jacobian of the residual: I − X·diag(dF_y/dN).
        let j00 = 1.0 - full.left[1] * left_slope;
        let j01 = -full.right[1] * right_slope;
        let j10 = -full.left[2] * left_slope;
        let j11 = 1.0 - full.right[2] * right_slope;
        let determinant = j00 * j11 - j01 * j10;
        let inverse = determinant.is_normal().then(|| 1.0 / determinant);
        let correction = match inverse {
            Some(inverse) => [
                -(j11 * residual[0] - j01 * residual[1]) * inverse,
                -(j00 * residual[1] - j10 * residual[0]) * inverse,
            ],
            None => [-residual[0], -residual[1]],
        };
        // The part of the correction that rounding of the residual can produce: the round-off
        // of each residual row (a few ulp of the magnitudes of its terms, which in flange
        // contact are much larger than N), through the inverse Jacobian.
        let roundoff_of_row = |row: usize| {
            RESIDUAL_ROUNDOFF_ULPS
                * f64::EPSILON
                * (normal[row - 1].abs()
                    + full.base[row].abs()
                    + (full.left[row] * left_forces.lateral).abs()
                    + (full.right[row] * right_forces.lateral).abs())
        };
        let roundoff_rows = [roundoff_of_row(1), roundoff_of_row(2)];
        // The solution of the linear system for the creep forces at the current iterate,
        // `target`, has the error (I − J)·(iterate − solution) ≈ (I − J)·(−correction) to
        // first order; the accepted linearised update removes it.
        let error_rows = [1, 2].map(|row| {
            full.left[row] * left_slope * correction[0]
                + full.right[row] * right_slope * correction[1]
        });
        NewtonStep {
            forces: [left_forces, right_forces],
            slopes: [left_slopes, right_slopes],
            normal,
            correction,
            inverse,
            roundoff_rows,
            roundoff_through_inverse: [
                j11.abs() * roundoff_rows[0] + j01.abs() * roundoff_rows[1],
                j00.abs() * roundoff_rows[1] + j10.abs() * roundoff_rows[0],
            ],
            error_rows,
        }
    }

    /// The solution of `motion` from the converged iteration into `solution`: the unknowns
    /// (ÿ, N_L, N_R) solved with the creep forces of the linearised update (whose normal forces
    /// are N + ΔN), lifted wheels, contact forces and the yaw acceleration.
    #[inline(always)]
    fn finish(
        &self,
        properties: &WheelsetProperties,
        motion: &WheelsetMotion<'_>,
        converged: &Converged,
        solution: &mut WheelsetSolution,
    ) -> Result<(), WheelsetFailure> {
        let mut forces = converged.forces;
        let mut unknowns = self.full.at([forces[0].lateral, forces[1].lateral]);
        let contact = &motion.contact.contact;
        let track = motion.track;
        let mut lifted = [unknowns[1] < 0.0, unknowns[2] < 0.0];
        if lifted[0] || lifted[1] {
            (forces, unknowns) = solve_lifted(
                properties,
                &self.matrix,
                &self.base,
                [&self.columns[0], &self.columns[1]],
                lifted,
                |k, cube_root| self.creep(properties, k, cube_root),
            )?;
            lifted = [
                lifted[0] || unknowns[1] <= 0.0,
                lifted[1] || unknowns[2] <= 0.0,
            ];
        }

        let wheels = &mut solution.wheels;
        let mut yaw_moment = motion.suspension[3];
        for (k, &sigma) in SIDES.iter().enumerate() {
            let side = &self.sides[k];
            let side_contact = if k == 0 {
                &contact.left
            } else {
                &contact.right
            };
            let normal_force = unknowns[1 + k].max(0.0);
            let creep = forces[k];
            let lateral_force =
                -sigma * side.sin_angle * normal_force + side.cos_angle * creep.lateral;
            let vertical_force =
                side.cos_angle * normal_force + sigma * side.sin_angle * creep.lateral;
            // Contact point (−σ·a·ψ, σ·a) in the track plane.
            yaw_moment += -sigma * side.lateral * motion.yaw * lateral_force
                - sigma * side.lateral * creep.longitudinal
                + creep.spin_moment * side.cos_angle;
            wheels[k] = WheelContact {
                normal_force,
                creepages: side.creepages,
                creep_forces: creep,
                contact_angle: side_contact.contact_angle,
                rolling_radius: side_contact.rolling_radius,
                contact_lateral: side.lateral,
                lateral_force,
                vertical_force,
                lifted: lifted[k],
            };
        }
        let yaw_inertia = properties.yaw_inertia;
        let yaw_acceleration = yaw_moment / yaw_inertia
            - properties.spin_inertia * self.spin * self.roll_rate / yaw_inertia
            + motion.speed * track.curvature_rate
            + track.curvature * motion.speed_rate;
        solution.lateral_acceleration = unknowns[0];
        solution.yaw_acceleration = yaw_acceleration;
        solution.iterations = converged.iterations;
        Ok(())
    }
}

/// Wheelsets solved together: their normal-force iterations advance in lockstep, so that the
/// processor overlaps their independent chains of square roots and divisions, or, with AVX2,
/// runs them in the four lanes of one register.
const LOCKSTEP: usize = 4;

/// The iteration state of a group of wheelsets solved together.
struct Lockstep {
    states: [NormalForceIteration; LOCKSTEP],
    converged: [Converged; LOCKSTEP],
    status: [Status; LOCKSTEP],
}

impl Lockstep {
    /// Takes the Newton iteration number `iteration` of every pending wheelset, whose
    /// arithmetic is its entry of `steps`; whether any wheelset is still pending.
    #[inline(always)]
    fn advance_pending(
        &mut self,
        properties: &WheelsetProperties,
        iteration: usize,
        steps: &[NewtonStep; LOCKSTEP],
    ) -> bool {
        let mut pending = false;
        let lanes = self
            .states
            .iter_mut()
            .zip(&mut self.converged)
            .zip(&mut self.status);
        for (step, ((state, converged), status)) in steps.iter().zip(lanes) {
            if *status == Status::Pending {
                *status = state.advance(properties, step, iteration, converged);
                pending |= *status == Status::Pending;
            }
        }
        pending
    }

    /// Newton's iterations of the pending wheelsets of `wheelsets`, one wheelset after the
    /// other, until none is pending or the iterations run out.
    #[inline(always)]
    fn iterate_each(&mut self, properties: &WheelsetProperties, wheelsets: &[Prepared; LOCKSTEP]) {
        let mut steps = [NewtonStep::default(); LOCKSTEP];
        for iteration in 1..=MAX_NORMAL_FORCE_ITERATIONS {
            let lanes = steps.iter_mut().zip(wheelsets).zip(&self.states);
            for (((step, wheelset), state), status) in lanes.zip(&self.status) {
                if *status == Status::Pending {
                    *step = wheelset.newton_step(properties, state.cube_roots);
                }
            }
            if !self.advance_pending(properties, iteration, &steps) {
                break;
            }
        }
    }

    /// [`Lockstep::iterate_each`] in the lanes of one register, one wheelset per lane: the
    /// arithmetic ([`newton_steps_in_lanes`]) and the decisions of
    /// [`NormalForceIteration::advance`] ([`LaneIteration::advance`]). Each wheelset's iterates
    /// are those of `iterate_each` bit for bit, and each stops where it converges there.
    #[cfg(target_arch = "x86_64")]
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn iterate_in_lanes(
        &mut self,
        properties: &WheelsetProperties,
        wheelsets: &[Prepared; LOCKSTEP],
    ) {
        let system = LaneSystem::new(wheelsets);
        let mut lanes = LaneIteration::new(self);
        for iteration in 1..=MAX_NORMAL_FORCE_ITERATIONS {
            let step = newton_steps_in_lanes(&system, properties.friction, lanes.cube_roots);
            if !lanes.advance(properties, &step, iteration, self) {
                break;
            }
        }
        lanes.write_back(&mut self.states);
    }
}

/// The state of the normal-force iterations of [`LOCKSTEP`] wheelsets in lanes, one wheelset
/// per lane: the lane form of [`NormalForceIteration`].
#[cfg(target_arch = "x86_64")]
struct LaneIteration {
    /// N^{1/3} of the left and right wheels.
    cube_roots: [F64x4; 2],
    last_correction: F64x4,
    /// The wheelsets still iterating.
    pending: Mask,
}

#[cfg(target_arch = "x86_64")]
impl LaneIteration {
    /// The iterations of `lockstep`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn new(lockstep: &Lockstep) -> Self {
        let states = &lockstep.states;
        Self {
            cube_roots: [0, 1].map(|k| F64x4::new(states.each_ref().map(|s| s.cube_roots[k]))),
            last_correction: F64x4::new(states.each_ref().map(|s| s.last_correction)),
            pending: Mask::from_array(lockstep.status.map(|status| status == Status::Pending)),
        }
    }

    /// [`NormalForceIteration::advance`] of every pending lane, with the same comparisons in
    /// lanes; converged and failed wheelsets are recorded in `lockstep`. Whether any is still
    /// pending.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn advance(
        &mut self,
        properties: &WheelsetProperties,
        step: &LaneStep,
        iteration: usize,
        lockstep: &mut Lockstep,
    ) -> bool {
        let correction = step.correction;
        // Magnitudes are never −0, so `max_as_f64` is `f64::max` here.
        let size = correction[0].abs().max_as_f64(correction[1].abs());
        let roundoff = step.invertible.select(
            step.roundoff_through_inverse[0]
                .max_as_f64(step.roundoff_through_inverse[1])
                .mul(step.inverse.abs()),
            step.roundoff_rows[0].max_as_f64(step.roundoff_rows[1]),
        );
        let error = step.error_rows[0]
            .abs()
            .max_as_f64(step.error_rows[1].abs());
        let tolerance = F64x4::splat(properties.tolerance);
        let previous = self.last_correction;
        // `has_converged`, the first-order error estimate in the asymptotic range (the
        // minimum only meets a comparison, which is the same for either zero), then
        // `converges_quadratically`.
        let asymptotic =
            F64x4::splat(ASYMPTOTIC_STEP).mul(step.normal[0].min_as_f64(step.normal[1]));
        let quadratic = previous.is_finite().and(size.less(asymptotic)).and(
            size.mul(size).mul(size).less(
                F64x4::splat(QUADRATIC_MARGIN)
                    .mul(tolerance)
                    .mul(previous)
                    .mul(previous),
            ),
        );
        let converged = size
            .less(tolerance)
            .or(size
                .greater(F64x4::splat(STAGNATION_RATIO).mul(previous))
                .and(size.at_most(roundoff)))
            .or(error.less(tolerance).and(size.less(asymptotic)))
            .or(quadratic);
        let newly_converged = self.pending.and(converged);
        if newly_converged.any() {
            let forces = linearised_by_wheel(&step.forces, &step.slopes, &correction);
            for (l, _) in newly_converged
                .to_array()
                .iter()
                .enumerate()
                .filter(|(_, &c)| c)
            {
                let wheel = |values: &[[[f64; LOCKSTEP]; 3]; 2], k: usize| CreepForces {
                    longitudinal: values[k][0][l],
                    lateral: values[k][1][l],
                    spin_moment: values[k][2][l],
                };
                lockstep.converged[l] = Converged {
                    iterations: iteration,
                    forces: [wheel(&forces, 0), wheel(&forces, 1)],
                };
                lockstep.status[l] = Status::Converged;
            }
        }
        let unconverged = self.pending.and_not(converged);
        let finite = size.is_finite();
        let failed = unconverged.and_not(finite);
        if failed.any() {
            let sizes = size.to_array();
            for (l, _) in failed.to_array().iter().enumerate().filter(|(_, &f)| f) {
                lockstep.status[l] = Status::Failed(WheelsetFailure::NotConverged {
                    correction: sizes[l],
                });
            }
        }
        self.pending = unconverged.and(finite);
        if !self.pending.any() {
            return false;
        }
        self.last_correction = self.pending.select(size, self.last_correction);
        // Indexed, not zipped iterators or a closure: those cost 3.4 % more instructions per
        // right-hand side (callgrind, `profile_rhs cycle`).
        #[allow(clippy::needless_range_loop)]
        for k in 0..2 {
            self.cube_roots[k] = self.pending.select(
                next_cube_roots(
                    self.cube_roots[k],
                    step.normal[k],
                    correction[k],
                    self.pending,
                ),
                self.cube_roots[k],
            );
        }
        true
    }

    /// The iterates back into `states` (where the iterations that did not converge left them).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    fn write_back(&self, states: &mut [NormalForceIteration; LOCKSTEP]) {
        let [left, right] = self.cube_roots.map(|v| v.to_array());
        let last = self.last_correction.to_array();
        for (l, state) in states.iter_mut().enumerate() {
            *state = NormalForceIteration {
                cube_roots: [left[l], right[l]],
                last_correction: last[l],
            };
        }
    }
}

/// [`linearised`] in lanes: the left and right wheels' creep forces (F_x, F_y, M_z) moved
/// along their derivatives `slopes` by each wheel's `correction`, by wheel, quantity and lane.
/// Loops, not nested `map`s, which the compiler leaves as calls.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn linearised_by_wheel(
    forces: &[[F64x4; 3]; 2],
    slopes: &[[F64x4; 3]; 2],
    correction: &[F64x4; 2],
) -> [[[f64; LOCKSTEP]; 3]; 2] {
    let mut lanes = [[[0.0; LOCKSTEP]; 3]; 2];
    for (((wheel, forces), slopes), &correction) in
        lanes.iter_mut().zip(forces).zip(slopes).zip(correction)
    {
        for ((quantity, &force), &slope) in wheel.iter_mut().zip(forces).zip(slopes) {
            *quantity = force.add(slope.mul(correction)).to_array();
        }
    }
    lanes
}

/// [`next_cube_root`] in lanes: the first-order update where it applies, elsewhere (in the
/// lanes of `lanes`) the exact cube root.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn next_cube_roots(cube_root: F64x4, normal: F64x4, correction: F64x4, lanes: Mask) -> F64x4 {
    let small_step = cube_root
        .greater(F64x4::splat(0.0))
        .and(correction.abs().less(F64x4::splat(0.1).mul(normal)));
    let first_order =
        cube_root.add(correction.div(F64x4::splat(3.0).mul(cube_root).mul(cube_root)));
    let exact = lanes.and_not(small_step);
    if !exact.any() {
        return first_order;
    }
    exact.select(cube_roots_of(normal.add(correction), exact), first_order)
}

/// [`cube_root_of`] of each lane of `x` in `lanes` (the other lanes are left undefined): the
/// Halley steps on |x| in lanes with the sign restored, the library for the lanes whose |x| is
/// outside its range.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn cube_roots_of(x: F64x4, lanes: Mask) -> F64x4 {
    let values = x.to_array();
    let magnitude = x.abs();
    let magnitudes = magnitude.to_array();
    let in_range = magnitudes.map(|m| (CUBE_ROOT_RANGE.0..=CUBE_ROOT_RANGE.1).contains(&m));
    let mut y = F64x4::new(magnitudes.map(cube_root_estimate));
    for _ in 0..CUBE_ROOT_STEPS {
        y = halley_step(y, magnitude);
    }
    let y = x.less(F64x4::splat(0.0)).select(y.neg(), y);
    let library = lanes.and_not(Mask::from_array(in_range));
    if !library.any() {
        return y;
    }
    let mut roots = y.to_array();
    for (l, _) in library.to_array().iter().enumerate().filter(|(_, &b)| b) {
        roots[l] = values[l].cbrt();
    }
    F64x4::new(roots)
}

/// One Halley step of [`cube_root_of`] in lanes: `y + y·((x − y³)/(2y³ + x))`.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn halley_step(y: F64x4, x: F64x4) -> F64x4 {
    let cube = y.mul(y).mul(y);
    y.add(y.mul(x.sub(cube).div(F64x4::splat(2.0).mul(cube).add(x))))
}

/// The arithmetic of one Newton iteration of [`LOCKSTEP`] wheelsets in lanes
/// ([`newton_steps_in_lanes`]): [`NewtonStep`] with each field a register of four lanes.
#[cfg(target_arch = "x86_64")]
struct LaneStep {
    /// F_x, F_y, M_z of the left and of the right wheels.
    forces: [[F64x4; 3]; 2],
    /// dF_x/dN, dF_y/dN, dM_z/dN of the left and of the right wheels.
    slopes: [[F64x4; 3]; 2],
    normal: [F64x4; 2],
    correction: [F64x4; 2],
    /// Where the determinant is a normal number (`NewtonStep::inverse` is `Some`).
    invertible: Mask,
    inverse: F64x4,
    roundoff_rows: [F64x4; 2],
    roundoff_through_inverse: [F64x4; 2],
    error_rows: [F64x4; 2],
}

/// What the normal-force iteration reads of [`LOCKSTEP`] prepared wheelsets, by lane: the
/// creep laws of the left and right wheels and the affine solution (rows ÿ, N_L, N_R).
#[cfg(target_arch = "x86_64")]
struct LaneSystem {
    creep: [CreepLanes; 2],
    base: [[f64; LOCKSTEP]; 3],
    left: [[f64; LOCKSTEP]; 3],
    right: [[f64; LOCKSTEP]; 3],
}

#[cfg(target_arch = "x86_64")]
impl LaneSystem {
    #[inline(always)]
    fn new(wheelsets: &[Prepared; LOCKSTEP]) -> Self {
        // Loops, not nested `map`s, which the compiler leaves as calls.
        let rows = |part: fn(&AffineSolution) -> &[f64; 3]| {
            let mut rows = [[0.0; LOCKSTEP]; 3];
            for (lane, wheelset) in wheelsets.iter().enumerate() {
                for (row, value) in rows.iter_mut().zip(part(&wheelset.full)) {
                    row[lane] = *value;
                }
            }
            rows
        };
        Self {
            creep: [0, 1].map(|side| {
                CreepLanes::new(wheelsets.each_ref().map(|wheelset| &wheelset.creep[side]))
            }),
            base: rows(|full| &full.base),
            left: rows(|full| &full.left),
            right: rows(|full| &full.right),
        }
    }
}

/// [`Prepared::newton_step`] of the four wheelsets of `system` at their iterates `cube_roots`
/// (left wheels, right wheels; one wheelset per lane), computed in the lanes of one register:
/// the same operations in the same order as the scalar step, each branch as a selection.
#[cfg(target_arch = "x86_64")]
#[inline]
#[target_feature(enable = "avx2,fma")]
fn newton_steps_in_lanes(system: &LaneSystem, friction: f64, cube_root: [F64x4; 2]) -> LaneStep {
    let one = F64x4::splat(1.0);
    // Written out: as a `map` over the three the compiler leaves a call.
    let (base, left, right) = (&system.base, &system.left, &system.right);
    let base = [
        F64x4::new(base[0]),
        F64x4::new(base[1]),
        F64x4::new(base[2]),
    ];
    let left = [
        F64x4::new(left[0]),
        F64x4::new(left[1]),
        F64x4::new(left[2]),
    ];
    let right = [
        F64x4::new(right[0]),
        F64x4::new(right[1]),
        F64x4::new(right[2]),
    ];
    let left_creep = system.creep[0].forces_at_cube_roots(cube_root[0], friction);
    let right_creep = system.creep[1].forces_at_cube_roots(cube_root[1], friction);
    let (left_force, right_force) = (left_creep.lateral, right_creep.lateral);
    let (left_slope, right_slope) = (left_creep.lateral_slope, right_creep.lateral_slope);
    let target_row = |k: usize| {
        base[k]
            .add(left[k].mul(left_force))
            .add(right[k].mul(right_force))
    };
    let target = [target_row(0), target_row(1), target_row(2)];
    let normal = [
        cube_root[0].mul(cube_root[0]).mul(cube_root[0]),
        cube_root[1].mul(cube_root[1]).mul(cube_root[1]),
    ];
    let residual = [normal[0].sub(target[1]), normal[1].sub(target[2])];
    let j00 = one.sub(left[1].mul(left_slope));
    let j01 = right[1].neg().mul(right_slope);
    let j10 = left[2].neg().mul(left_slope);
    let j11 = one.sub(right[2].mul(right_slope));
    let determinant = j00.mul(j11).sub(j01.mul(j10));
    let invertible = determinant.is_normal();
    let inverse = one.div(determinant);
    let correction = [
        invertible.select(
            j11.mul(residual[0])
                .sub(j01.mul(residual[1]))
                .neg()
                .mul(inverse),
            residual[0].neg(),
        ),
        invertible.select(
            j00.mul(residual[1])
                .sub(j10.mul(residual[0]))
                .neg()
                .mul(inverse),
            residual[1].neg(),
        ),
    ];
    let roundoff_row = |row: usize| {
        F64x4::splat(RESIDUAL_ROUNDOFF_ULPS * f64::EPSILON).mul(
            normal[row - 1]
                .abs()
                .add(base[row].abs())
                .add(left[row].mul(left_force).abs())
                .add(right[row].mul(right_force).abs()),
        )
    };
    let roundoff_rows = [roundoff_row(1), roundoff_row(2)];
    let through_inverse = [
        j11.abs()
            .mul(roundoff_rows[0])
            .add(j01.abs().mul(roundoff_rows[1])),
        j00.abs()
            .mul(roundoff_rows[1])
            .add(j10.abs().mul(roundoff_rows[0])),
    ];
    let error_row = |row: usize| {
        left[row]
            .mul(left_slope)
            .mul(correction[0])
            .add(right[row].mul(right_slope).mul(correction[1]))
    };
    LaneStep {
        forces: [
            [
                left_creep.longitudinal,
                left_creep.lateral,
                left_creep.spin_moment,
            ],
            [
                right_creep.longitudinal,
                right_creep.lateral,
                right_creep.spin_moment,
            ],
        ],
        slopes: [
            [
                left_creep.longitudinal_slope,
                left_creep.lateral_slope,
                left_creep.spin_slope,
            ],
            [
                right_creep.longitudinal_slope,
                right_creep.lateral_slope,
                right_creep.spin_slope,
            ],
        ],
        normal,
        correction,
        invertible,
        inverse,
        roundoff_rows,
        roundoff_through_inverse: through_inverse,
        error_rows: [error_row(1), error_row(2)],
    }
}

/// Solves the wheelsets `motions` (see the module docs) into `solutions` (the first
/// `motions.len()` entries) with the instructions `instruction_set`. Each wheelset is solved
/// on its own, exactly as if alone, bit for bit the same with either instruction set; on
/// failure returns the index of the first wheelset that failed and why.
#[inline(always)]
pub(crate) fn solve_all(
    properties: &WheelsetProperties,
    motions: &[WheelsetMotion<'_>],
    solutions: &mut [WheelsetSolution],
    instruction_set: InstructionSet,
) -> Result<(), (usize, WheelsetFailure)> {
    for (chunk, (motions, solutions)) in motions
        .chunks(LOCKSTEP)
        .zip(solutions.chunks_mut(LOCKSTEP))
        .enumerate()
    {
        let mut wheelsets = [Prepared::default(); LOCKSTEP];
        // Lanes beyond the chunk's wheelsets take no part.
        let mut status = [Status::Converged; LOCKSTEP];
        for ((wheelset, status), motion) in wheelsets.iter_mut().zip(&mut status).zip(motions) {
            *status = match wheelset.prepare(properties, motion) {
                Ok(()) => Status::Pending,
                Err(failure) => Status::Failed(failure),
            };
        }
        // Lanes beyond the chunk's wheelsets start from the static load.
        let mut states = [NormalForceIteration::start(properties, [0.0; 2]); LOCKSTEP];
        for (state, motion) in states.iter_mut().zip(motions) {
            *state = NormalForceIteration::start(properties, motion.start);
        }
        let mut lockstep = Lockstep {
            states,
            converged: [Converged::default(); LOCKSTEP],
            status,
        };
        match instruction_set {
            InstructionSet::Baseline => lockstep.iterate_each(properties, &wheelsets),
            // SAFETY: an `Avx2Fma` carries the proof that the processor has both.
            #[cfg(target_arch = "x86_64")]
            InstructionSet::Avx2Fma(_) => unsafe {
                lockstep.iterate_in_lanes(properties, &wheelsets)
            },
        }
        let Lockstep {
            states,
            converged,
            status,
        } = &lockstep;
        for (k, (motion, solution)) in motions.iter().zip(solutions).enumerate() {
            let failure = match status[k] {
                Status::Converged => {
                    solution.last_iterate = states[k].cube_roots;
                    wheelsets[k]
                        .finish(properties, motion, &converged[k], solution)
                        .err()
                }
                Status::Pending => Some(WheelsetFailure::NotConverged {
                    correction: states[k].last_correction,
                }),
                Status::Failed(failure) => Some(failure),
            };
            if let Some(failure) = failure {
                return Err((chunk * LOCKSTEP + k, failure));
            }
        }
    }
    Ok(())
}

/// The cube root of `normal + correction` from the cube root `cube_root` of `normal`: the
/// Newton step in N^{1/3} (the first-order update, which keeps Newton's quadratic convergence)
/// when the step is small, the exact cube root otherwise. `next_cube_roots` is the same in
/// lanes.
#[inline]
fn next_cube_root(cube_root: f64, normal: f64, correction: f64) -> f64 {
    if cube_root > 0.0 && correction.abs() < 0.1 * normal {
        cube_root + correction / (3.0 * cube_root * cube_root)
    } else {
        cube_root_of(normal + correction)
    }
}

/// The lateral and vertical equations with the normal force of each lifted wheel held at zero
/// (the roll equation is dropped: a lifted wheelset leaves the rigid contact constraint).
/// `creep(k, c)` gives the creep forces of wheel k and their derivatives with respect to N at
/// N = c³. Newton's iteration on the carrying wheel's load converges as the two-wheel one
/// does (below the tolerance, or by its quadratic rate, see [`converges_quadratically`]) and
/// returns the linearised update of its last iterate. Returns the creep forces and
/// (ÿ, N_L, N_R).
fn solve_lifted(
    properties: &WheelsetProperties,
    matrix: &[[f64; 3]; 3],
    base: &[f64; 3],
    columns: [&[f64; 3]; 2],
    lifted: [bool; 2],
    creep: impl Fn(usize, f64) -> (CreepForces, CreepForces),
) -> Result<([CreepForces; 2], [f64; 3]), WheelsetFailure> {
    let mut forces = [CreepForces::default(); 2];
    let Some(carrying) = (0..2).find(|&k| !lifted[k]) else {
        return Ok((forces, [base[0] / matrix[0][0], 0.0, 0.0]));
    };
    // Unknowns (ÿ, N_carrying) from the lateral and vertical rows.
    let (a, b, c, d) = (
        matrix[0][0],
        matrix[0][1 + carrying],
        matrix[1][0],
        matrix[1][1 + carrying],
    );
    let determinant = a * d - b * c;
    if !determinant.is_normal() {
        return Err(WheelsetFailure::Singular);
    }
    let solve2 = |r: [f64; 2]| {
        [
            (d * r[0] - b * r[1]) / determinant,
            (a * r[1] - c * r[0]) / determinant,
        ]
    };
    let column = columns[carrying];
    let base_solution = solve2([base[0], base[1]]);
    let force_solution = solve2([column[0], column[1]]);
    let mut cube_root = properties.static_normal_force_cube_root;
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_NORMAL_FORCE_ITERATIONS {
        let (creep_forces, slopes) = creep(carrying, cube_root);
        let target = base_solution[1] + force_solution[1] * creep_forces.lateral;
        let normal = cube_root * cube_root * cube_root;
        let residual = normal - target;
        let derivative = 1.0 - force_solution[1] * slopes.lateral;
        let correction = if derivative.is_normal() {
            -residual / derivative
        } else {
            -residual
        };
        let size = correction.abs();
        let tolerance = properties.tolerance;
        if size < tolerance
            || converges_quadratically(size, previous, tolerance, ASYMPTOTIC_STEP * normal)
        {
            let carried = linearised(&creep_forces, &slopes, correction);
            forces[carrying] = carried;
            let mut unknowns = [
                base_solution[0] + force_solution[0] * carried.lateral,
                0.0,
                0.0,
            ];
            unknowns[1 + carrying] = base_solution[1] + force_solution[1] * carried.lateral;
            return Ok((forces, unknowns));
        }
        previous = size;
        cube_root = next_cube_root(cube_root, normal, correction);
    }
    Err(WheelsetFailure::NotConverged {
        correction: f64::INFINITY,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn a_correction_counts_as_converged_below_the_tolerance_or_stagnating_at_round_off() {
        let (tolerance, roundoff) = (1e-4, 1e-3);
        // Quadratic convergence: accepted only once below the tolerance.
        let mut previous = f64::INFINITY;
        for size in [2.6e4, 160.0, 0.3, 5e-4] {
            assert!(
                !has_converged(size, previous, tolerance, roundoff),
                "{size}"
            );
            previous = size;
        }
        assert!(has_converged(2e-8, previous, tolerance, roundoff));
        // Stagnation below the round-off bound is convergence; the first correction is not
        // stagnating (nothing before it).
        assert!(!has_converged(4e-4, f64::INFINITY, tolerance, roundoff));
        assert!(has_converged(4e-4, 5e-4, tolerance, roundoff));
        assert!(has_converged(4e-4, 3e-4, tolerance, roundoff));
        // Still shrinking at Newton's rate, or stagnating above round-off: not converged.
        assert!(!has_converged(4e-4, 1e-3, tolerance, roundoff));
        assert!(!has_converged(2e-3, 2.1e-3, tolerance, roundoff));
    }

    /// The linearised update is accepted where Newton's rate puts the next correction below a
    /// tenth of the tolerance, and only then: not on the first iteration, not outside the
    /// asymptotic range, not where the corrections shrink too slowly.
    #[test]
    fn the_linearised_update_is_accepted_where_newtons_rate_leaves_less_than_the_tolerance() {
        let (tolerance, asymptotic) = (1.1e-4, 5.5);
        // A run from the static load: 26 kN, 160 N, 0.3 N; the update by 0.3 N leaves about
        // 0.3·(0.3/160)² ≈ 1e-6 N.
        assert!(!converges_quadratically(
            2.6e4,
            f64::INFINITY,
            tolerance,
            asymptotic
        ));
        assert!(!converges_quadratically(
            160.0, 2.6e4, tolerance, asymptotic
        ));
        assert!(converges_quadratically(0.3, 160.0, tolerance, asymptotic));
        // The prediction against the margin: 1e-2·(1e-2/3)² ≈ 1.1e-7 against 1.1e-5 accepts,
        // 1e-2·(1e-2/1e-1)² = 1e-4 does not.
        assert!(converges_quadratically(1e-2, 3.0, tolerance, asymptotic));
        assert!(!converges_quadratically(1e-2, 1e-1, tolerance, asymptotic));
        // Outside the asymptotic range the rate is not trusted, however small the prediction.
        assert!(!converges_quadratically(6.0, 1e6, tolerance, asymptotic));
        // No previous correction to estimate the rate from.
        assert!(!converges_quadratically(
            1e-3,
            f64::INFINITY,
            tolerance,
            asymptotic
        ));
    }

    /// The linearised update of the creep forces is their first-order Taylor step.
    #[test]
    fn the_linearised_forces_move_along_their_derivatives() {
        let forces = CreepForces {
            longitudinal: 100.0,
            lateral: -2_000.0,
            spin_moment: 3.0,
        };
        let slopes = CreepForces {
            longitudinal: 0.01,
            lateral: -0.03,
            spin_moment: 1e-4,
        };
        let moved = linearised(&forces, &slopes, 2.0);
        assert_eq!(
            [moved.longitudinal, moved.lateral, moved.spin_moment],
            [100.02, -2_000.06, 3.0002]
        );
        assert_eq!(linearised(&forces, &slopes, 0.0), forces);
    }

    /// Newton's method on `N = T(N)` with `T(N) = c·N^{2/3}`, with `T` evaluated as a
    /// difference of two terms of size `offset` ≫ N (as in flange contact, where the creep-force
    /// terms are much larger than N): its round-off is a few ulp of `offset`.
    fn stagnating_newton(offset: f64, roundoff_aware: bool) -> Result<(usize, f64), f64> {
        let (c, tolerance) = (50.0, 1e-9 * 1e5);
        let mut normal = 5e4;
        let mut previous = f64::INFINITY;
        for iteration in 1..=MAX_NORMAL_FORCE_ITERATIONS {
            let target = (offset + c * cube_root_of(normal * normal)) - offset;
            let residual = normal - target;
            let slope = 1.0 - 2.0 / 3.0 * target / normal;
            let size = (residual / slope).abs();
            let roundoff = if roundoff_aware {
                RESIDUAL_ROUNDOFF_ULPS * f64::EPSILON * (normal + 2.0 * offset + target)
                    / slope.abs()
            } else {
                0.0
            };
            if has_converged(size, previous, tolerance, roundoff) {
                return Ok((iteration, normal));
            }
            previous = size;
            normal -= residual / slope;
        }
        Err(previous)
    }

    #[test]
    fn newton_stagnating_at_round_off_converges_to_round_off_accuracy() {
        let exact = 50.0f64.powi(3);
        // Without large terms the absolute tolerance is reached as before.
        let (iterations, normal) = stagnating_newton(0.0, true).unwrap();
        assert!(iterations <= 8 && (normal - exact).abs() < 1e-4, "{normal}");
        // Terms of 1e13 N: rounding of the residual is about 2e-3 N, above the tolerance of
        // 1e-4 N, and the absolute criterion alone is not met in the iterations allowed.
        let offset = 1e13;
        let correction = stagnating_newton(offset, false).unwrap_err();
        assert!(correction > 1e-4, "{correction}");
        let (iterations, normal) = stagnating_newton(offset, true).unwrap();
        let bound = RESIDUAL_ROUNDOFF_ULPS * f64::EPSILON * 2.0 * offset * 3.0;
        assert!(iterations < MAX_NORMAL_FORCE_ITERATIONS);
        assert!(
            (normal - exact).abs() <= bound,
            "{normal} vs {exact}, bound {bound}"
        );
    }

    #[test]
    fn sine_and_cosine_are_those_of_the_library() {
        let mut worst = 0;
        for k in -100_000..=100_000 {
            let x = f64::from(k) * (std::f64::consts::FRAC_PI_4 / 100_000.0);
            let (sine, cosine) = sin_cos(x);
            let (expected_sine, expected_cosine) = x.sin_cos();
            worst = worst.max(ulps(sine, expected_sine).max(ulps(cosine, expected_cosine)));
            assert!((sine - expected_sine).abs() <= 2.0 * f64::EPSILON * expected_sine.abs());
            assert!((cosine - expected_cosine).abs() <= 2.0 * f64::EPSILON * expected_cosine);
        }
        assert!(worst <= 2, "{worst} ulp");
        for x in [1.0, -1.2, 3.0, 100.0] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        let (sine, cosine) = sin_cos(f64::NAN);
        assert!(sine.is_nan() && cosine.is_nan());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn cube_root_is_that_of_the_library() {
        let mut x = 1e-160;
        while x < 1e160 {
            for y in [x, x * 1.37, x * 2.9, x * 5.1, -x, -x * 2.9] {
                let root = cube_root_of(y);
                assert!(
                    ulps(root, y.cbrt()) <= 1,
                    "cbrt {y}: {root} vs {}",
                    y.cbrt()
                );
            }
            x *= 7.3;
        }
        for load in [1.0, 1e3, 2.2e4, 5.5e4, 6.1e4, 1.5e5, 1e9] {
            assert!(ulps(cube_root_of(load), load.cbrt()) <= 1);
        }
        for load in [-1.0, -2.2e4, -5.5e4, -1.5e5] {
            assert_eq!(cube_root_of(load), -cube_root_of(-load));
        }
        assert_eq!(cube_root_of(0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(cube_root_of(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(cube_root_of(-8.0), -2.0);
        assert_eq!(cube_root_of(f64::NEG_INFINITY), f64::NEG_INFINITY);
        assert!(cube_root_of(f64::NAN).is_nan());
        assert_eq!(cube_root_of(f64::INFINITY), f64::INFINITY);
        assert_eq!(cube_root_of(f64::MAX), f64::MAX.cbrt());
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn check_lane_cube_roots(values: &[f64]) {
        for chunk in values.chunks_exact(4) {
            let x = [chunk[0], chunk[1], chunk[2], chunk[3]];
            let all = Mask::from_array([true; 4]);
            let roots = cube_roots_of(F64x4::new(x), all).to_array();
            for (root, value) in roots.iter().zip(x) {
                assert_eq!(
                    root.to_bits(),
                    cube_root_of(value).to_bits(),
                    "cbrt {value}"
                );
            }
        }
    }

    /// The cube root in lanes is the scalar one bit for bit, inside its range and outside
    /// (zero, negative, subnormal, huge, infinite, NaN), whatever its neighbours in the lanes.
    #[test]
    fn the_cube_root_in_lanes_is_the_scalar_one_bit_for_bit() {
        let mut values = vec![
            0.0,
            -0.0,
            -8.0,
            1e-310,
            1e-150,
            1e150,
            2e150,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -6.4e4,
            -1e-310,
            -1e-150,
            -1e150,
            -2e150,
        ];
        let mut x = 1e-160;
        while x < 1e160 {
            values.extend([x, x * 1.37, -x * 2.9, x * 5.1]);
            x *= 7.3;
        }
        values.truncate(values.len() / 4 * 4);
        if let InstructionSet::Avx2Fma(_) = InstructionSet::detect() {
            // SAFETY: the processor has AVX2 and FMA (the proof above).
            unsafe { check_lane_cube_roots(&values) }
        }
    }
}
