//! The wheel–rail contact of the vehicle model: the tabulated contact geometry of one wheelset
//! (shared by all four wheelsets: same wheel and rail profiles), the geometry-only creep laws
//! at every table sample, and the contact constants the equations need (tape-circle position,
//! centred rolling radius and contact angle, friction coefficient).
//!
//! Hertz's ellipse shape and Kalker's coefficients depend only on the geometry at the contact
//! (paper Eq. (4)); they are computed once per sample of the contact table
//! ([`crate::contact::creep::CreepShape`]) and interpolated linearly in the lateral
//! displacement between samples, keeping the jumps of the contact point (tread to flange) as
//! jumps. At run time a creep law is a few multiplications, one square root and one division
//! ([`CreepLaw::forces_at_cube_root`]).

use std::fmt;

use crate::contact::creep::{ContactParameters, CreepForces, CreepShape, Creepages, MAX_CREEPAGE};
use crate::contact::hertz::RelativeCurvatures;
use crate::contact::kalker::KalkerTable;
use crate::contact::material::ContactError;
use crate::contact::setup::ContactSetup;
use crate::contact::solution::{GeometryError, SideContact};
use crate::contact::solver::ContactSolver;
use crate::contact::table::{ContactLookup, ContactTable, OutOfTable, TableRange, WheelsLookup};
use crate::profile::builtin::{s1002_wheel, uic60_rail_1in40};
use crate::profile::ProfileError;
#[cfg(target_arch = "x86_64")]
use crate::vehicle::lanes::F64x4;

/// Why the wheel–rail contact of the model could not be prepared.
#[derive(Debug, Clone, PartialEq)]
pub enum WheelRailError {
    /// A builtin profile could not be read.
    Profile(ProfileError),
    /// The contact geometry could not be solved or tabulated.
    Geometry(GeometryError),
    /// A material or friction parameter is out of range, or a sample's Hertz contact could not
    /// be computed.
    Contact(ContactError),
    /// The centred contact-table sample has no usable Hertz contact.
    Sample {
        /// Lateral displacement of the sample, m.
        lateral_displacement: f64,
        /// Which wheel.
        side: &'static str,
        /// The underlying error.
        error: ContactError,
    },
    /// The centred position is not part of the table.
    CentreOutsideTable(OutOfTable),
}

/// A contact-table sample without a usable Hertz contact, met at run time: the creep law
/// cannot be interpolated there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InvalidSample {
    /// Lateral displacement of the sample, m.
    pub lateral_displacement: f64,
    /// `"left"` or `"right"`.
    pub side: &'static str,
    /// Contact angle of the sample in the track plane, rad.
    pub contact_angle: f64,
}

impl fmt::Display for InvalidSample {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the {} contact of the contact-table sample at {:.4} mm has no Hertz contact \
             (contact angle {:.4} rad; it must lie within ±π/2 of the axle and the curvatures \
             must be finite)",
            self.side,
            self.lateral_displacement * 1e3,
            self.contact_angle
        )
    }
}

impl fmt::Display for WheelRailError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Profile(error) => write!(f, "wheel-rail contact: {error}"),
            Self::Geometry(error) => write!(f, "wheel-rail contact: {error}"),
            Self::Contact(error) => write!(f, "wheel-rail contact: {error}"),
            Self::Sample {
                lateral_displacement,
                side,
                error,
            } => write!(
                f,
                "wheel-rail contact: the {side} contact at lateral displacement {:.3} mm has no \
                 Hertz contact: {error}",
                lateral_displacement * 1e3
            ),
            Self::CentreOutsideTable(error) => write!(
                f,
                "wheel-rail contact: the contact table must contain the centred position y = 0: \
                 {error}"
            ),
        }
    }
}

impl std::error::Error for WheelRailError {}

/// Cube root of [`crate::contact::creep::MAX_NORMAL_LOAD_N`] (10⁹ N).
pub(crate) const MAX_NORMAL_LOAD_CUBE_ROOT: f64 = 1.0e3;

/// Geometry- and material-only factors of the creep law at one contact (see
/// [`CreepShape::load_factors`]): `f11 = k11·N^{2/3}`, `f22 = k22·N^{2/3}`, `f23 = k23·N`,
/// `f33 = k33·N^{4/3}` (paper Eq. (4), as corrected in `src/contact/creep.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepLaw {
    /// k11, N^{1/3}.
    pub k11: f64,
    /// k22, N^{1/3}.
    pub k22: f64,
    /// k23, m.
    pub k23: f64,
    /// k33, m²/N^{1/3}.
    pub k33: f64,
}

impl CreepLaw {
    fn from_factors([k11, k22, k23, k33]: [f64; 4]) -> Self {
        Self { k11, k22, k23, k33 }
    }

    fn interpolate(&self, other: &Self, weight: f64) -> Self {
        let blend = |a: f64, b: f64| a + weight * (b - a);
        Self {
            k11: blend(self.k11, other.k11),
            k22: blend(self.k22, other.k22),
            k23: blend(self.k23, other.k23),
            k33: blend(self.k33, other.k33),
        }
    }

    /// Saturated creep forces (paper Eqs. (5)–(9)) at the normal load N = `cube_root`³ with
    /// friction coefficient `friction`, and their derivatives with respect to N (dF_x/dN,
    /// dF_y/dN, dM_z/dN in N/N, N/N and m), used by the Newton iteration on the normal forces
    /// (the lateral one in its Jacobian, all three in its linearised last update): the same as
    /// `self.at(creepages).forces_at_cube_root(cube_root, friction)`.
    ///
    /// The load is given by its cube root because Kalker's coefficients scale with N^{2/3}, N
    /// and N^{4/3}: the iteration on N^{1/3} needs no cube root. The evaluation is the one of
    /// [`crate::contact::creep::CreepShape::forces`]: the same clamps (creepages to
    /// ±[`MAX_CREEPAGE`], N to [`crate::contact::creep::MAX_NORMAL_LOAD_N`]) and the same
    /// Shen–Hedrick–Elkins factor (checked against [`crate::contact::creep::creep_forces`] and
    /// [`crate::contact::creep::saturation_factor`] in the tests). A load ≤ 0 gives zero
    /// forces and zero derivatives.
    #[inline]
    pub fn forces_at_cube_root(
        &self,
        creepages: &Creepages,
        cube_root: f64,
        friction: f64,
    ) -> (CreepForces, CreepForces) {
        self.at(creepages).forces_at_cube_root(cube_root, friction)
    }

    /// The creep law at fixed creepages (clamped to ±[`MAX_CREEPAGE`]): its load-independent
    /// factors, for repeated evaluation at different loads.
    #[inline]
    pub fn at(&self, creepages: &Creepages) -> CreepAtCreepages {
        let longitudinal = creepages.longitudinal.clamp(-MAX_CREEPAGE, MAX_CREEPAGE);
        let lateral = creepages.lateral.clamp(-MAX_CREEPAGE, MAX_CREEPAGE);
        let spin = creepages.spin.clamp(-MAX_CREEPAGE, MAX_CREEPAGE);
        CreepAtCreepages {
            longitudinal: -self.k11 * longitudinal,
            lateral_tangential: -self.k22 * lateral,
            lateral_spin: -self.k23 * spin,
            spin_lateral: self.k23 * lateral,
            spin_spin: -self.k33 * spin,
        }
    }
}

/// A [`CreepLaw`] at fixed creepages γx, γy, γs: the linear forces of Eq. (5) are
/// `F_x = longitudinal·N^{2/3}`, `F_y = lateral_tangential·N^{2/3} + lateral_spin·N`,
/// `M_z = spin_lateral·N + spin_spin·N^{4/3}`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepAtCreepages {
    /// −k11·γx, N^{1/3}.
    longitudinal: f64,
    /// −k22·γy, N^{1/3}.
    lateral_tangential: f64,
    /// −k23·γs, dimensionless (γs in 1/m).
    lateral_spin: f64,
    /// k23·γy, m.
    spin_lateral: f64,
    /// −k33·γs, m/N^{1/3}.
    spin_spin: f64,
}

impl CreepAtCreepages {
    /// Saturated creep forces and their derivatives with respect to N at the load
    /// N = `cube_root`³: see [`CreepLaw::forces_at_cube_root`].
    #[inline(always)]
    pub fn forces_at_cube_root(&self, cube_root: f64, friction: f64) -> (CreepForces, CreepForces) {
        let cube_root = cube_root.min(MAX_NORMAL_LOAD_CUBE_ROOT);
        if cube_root.is_nan() || cube_root <= 0.0 {
            return (CreepForces::default(), CreepForces::default());
        }
        let two_thirds = cube_root * cube_root;
        let load = two_thirds * cube_root;
        // Linear forces, Eq. (5).
        let longitudinal = self.longitudinal * two_thirds;
        let lateral_tangential = self.lateral_tangential * two_thirds;
        let lateral = lateral_tangential + self.lateral_spin * load;
        let spin_moment = (self.spin_lateral + self.spin_spin * cube_root) * load;
        // Resultant and saturation, Eqs. (6)–(8): ε = 1 − u/3 + u²/27 (u ≤ 3), 1/u (u > 3).
        let resultant = (longitudinal * longitudinal + lateral * lateral).sqrt();
        let limit = friction * load;
        if limit.is_nan() || limit <= 0.0 {
            return (CreepForces::default(), CreepForces::default());
        }
        let inverse_limit = 1.0 / limit;
        let u = resultant * inverse_limit;
        let (epsilon, epsilon_slope) = if u <= 3.0 {
            (
                1.0 + u * (u * (1.0 / 27.0) - 1.0 / 3.0),
                2.0 * u / 27.0 - 1.0 / 3.0,
            )
        } else {
            (1.0 / u, -1.0 / (u * u))
        };
        let forces = CreepForces {
            longitudinal: epsilon * longitudinal,
            lateral: epsilon * lateral,
            spin_moment: epsilon * spin_moment,
        };
        // d/dN of F = ε(u)·F_lin with F_x,lin ∝ N^{2/3}, F_y,lin = a·N^{2/3} + b·N and
        // M_z,lin = c·N + d·N^{4/3}.
        let inverse_load = inverse_limit * friction;
        let longitudinal_slope = (2.0 / 3.0) * longitudinal * inverse_load;
        let lateral_slope = (2.0 / 3.0) * lateral_tangential * inverse_load + self.lateral_spin;
        let spin_slope = self.spin_lateral + (4.0 / 3.0) * self.spin_spin * cube_root;
        if resultant == 0.0 {
            return (
                forces,
                CreepForces {
                    longitudinal: epsilon * longitudinal_slope,
                    lateral: epsilon * lateral_slope,
                    spin_moment: epsilon * spin_slope,
                },
            );
        }
        let resultant_slope =
            (longitudinal * longitudinal_slope + lateral * lateral_slope) / resultant;
        let u_slope = (resultant_slope - resultant * inverse_load) * inverse_limit;
        let saturation_slope = epsilon_slope * u_slope;
        (
            forces,
            CreepForces {
                longitudinal: saturation_slope * longitudinal + epsilon * longitudinal_slope,
                lateral: saturation_slope * lateral + epsilon * lateral_slope,
                spin_moment: saturation_slope * spin_moment + epsilon * spin_slope,
            },
        )
    }
}

/// Four creep laws at their creepages ([`CreepAtCreepages`]), field by field: one wheel of each
/// of the four wheelsets whose normal-force iterations run in the lanes of one register
/// ([`CreepLanes::forces_at_cube_roots`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct CreepLanes {
    longitudinal: [f64; 4],
    lateral_tangential: [f64; 4],
    lateral_spin: [f64; 4],
    spin_lateral: [f64; 4],
    spin_spin: [f64; 4],
}

/// The saturated creep forces and their derivatives with respect to N of
/// [`CreepLanes::forces_at_cube_roots`], by lane.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub(crate) struct CreepLaneForces {
    /// F_x, N.
    pub longitudinal: F64x4,
    /// F_y, N.
    pub lateral: F64x4,
    /// M_z, N·m.
    pub spin_moment: F64x4,
    /// dF_x/dN.
    pub longitudinal_slope: F64x4,
    /// dF_y/dN.
    pub lateral_slope: F64x4,
    /// dM_z/dN, m.
    pub spin_slope: F64x4,
}

impl CreepLanes {
    /// The laws `laws`, one per lane.
    pub(crate) fn new(laws: [&CreepAtCreepages; 4]) -> Self {
        Self {
            longitudinal: laws.map(|law| law.longitudinal),
            lateral_tangential: laws.map(|law| law.lateral_tangential),
            lateral_spin: laws.map(|law| law.lateral_spin),
            spin_lateral: laws.map(|law| law.spin_lateral),
            spin_spin: laws.map(|law| law.spin_spin),
        }
    }

    /// [`CreepAtCreepages::forces_at_cube_root`] of each lane at its entry of `cube_roots`,
    /// bit for bit: the same operations in the same order, with both sides of each branch
    /// evaluated and the side the scalar code takes selected (its early returns for no load
    /// and no friction limit give zero, as there).
    #[cfg(target_arch = "x86_64")]
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn forces_at_cube_roots(&self, cube_roots: F64x4, friction: f64) -> CreepLaneForces {
        let (zero, one) = (F64x4::splat(0.0), F64x4::splat(1.0));
        let friction = F64x4::splat(friction);
        let cube_root = cube_roots.min_with(MAX_NORMAL_LOAD_CUBE_ROOT);
        let two_thirds = cube_root.mul(cube_root);
        let load = two_thirds.mul(cube_root);
        // Linear forces, Eq. (5).
        let longitudinal = F64x4::new(self.longitudinal).mul(two_thirds);
        let lateral_tangential = F64x4::new(self.lateral_tangential).mul(two_thirds);
        let lateral_spin = F64x4::new(self.lateral_spin);
        let lateral = lateral_tangential.add(lateral_spin.mul(load));
        let spin_moment = F64x4::new(self.spin_lateral)
            .add(F64x4::new(self.spin_spin).mul(cube_root))
            .mul(load);
        // Resultant and saturation, Eqs. (6)–(8).
        let resultant = longitudinal
            .mul(longitudinal)
            .add(lateral.mul(lateral))
            .sqrt();
        let limit = friction.mul(load);
        let loaded = cube_root.greater(zero).and(limit.greater(zero));
        let inverse_limit = one.div(limit);
        let u = resultant.mul(inverse_limit);
        let small = u.at_most(F64x4::splat(3.0));
        let epsilon = small.select(
            one.add(u.mul(u.mul(F64x4::splat(1.0 / 27.0)).sub(F64x4::splat(1.0 / 3.0)))),
            one.div(u),
        );
        let epsilon_slope = small.select(
            F64x4::splat(2.0)
                .mul(u)
                .div(F64x4::splat(27.0))
                .sub(F64x4::splat(1.0 / 3.0)),
            F64x4::splat(-1.0).div(u.mul(u)),
        );
        // d/dN of F_y = ε(u)·F_y,lin.
        let inverse_load = inverse_limit.mul(friction);
        let two_thirds_constant = F64x4::splat(2.0 / 3.0);
        let longitudinal_slope = two_thirds_constant.mul(longitudinal).mul(inverse_load);
        let lateral_slope = two_thirds_constant
            .mul(lateral_tangential)
            .mul(inverse_load)
            .add(lateral_spin);
        let spin_slope = F64x4::new(self.spin_lateral).add(
            F64x4::splat(4.0 / 3.0)
                .mul(F64x4::new(self.spin_spin))
                .mul(cube_root),
        );
        let resultant_slope = longitudinal
            .mul(longitudinal_slope)
            .add(lateral.mul(lateral_slope))
            .div(resultant);
        let u_slope = resultant_slope
            .sub(resultant.mul(inverse_load))
            .mul(inverse_limit);
        let saturation_slope = epsilon_slope.mul(u_slope);
        let no_resultant = resultant.equal(zero);
        let slope = |force: F64x4, linear_slope: F64x4| {
            loaded.select(
                no_resultant.select(
                    epsilon.mul(linear_slope),
                    saturation_slope.mul(force).add(epsilon.mul(linear_slope)),
                ),
                zero,
            )
        };
        CreepLaneForces {
            longitudinal: loaded.select(epsilon.mul(longitudinal), zero),
            lateral: loaded.select(epsilon.mul(lateral), zero),
            spin_moment: loaded.select(epsilon.mul(spin_moment), zero),
            longitudinal_slope: slope(longitudinal, longitudinal_slope),
            lateral_slope: slope(lateral, lateral_slope),
            spin_slope: slope(spin_moment, spin_slope),
        }
    }
}

/// Cells per sample of [`SampleIndex`]: with four, a cell holds at most a few samples even
/// where the table grid is refined.
const CELLS_PER_SAMPLE: usize = 4;

/// Constant-time replacement of the binary search `positions.partition_point(|&p| p <= y)`
/// over ascending sample positions: the range is cut into uniform cells, each remembering the
/// partition point at its left edge, from which a short scan finds the exact one.
#[derive(Debug, Clone)]
struct SampleIndex {
    /// Left edge of the first cell, m.
    origin: f64,
    /// 1 / cell width, 1/m.
    inverse_width: f64,
    /// For each cell, the number of positions at or below its left edge.
    counts: Vec<usize>,
}

impl SampleIndex {
    fn new(positions: &[f64]) -> Self {
        let (first, last) = match (positions.first(), positions.last()) {
            (Some(&first), Some(&last)) if last > first => (first, last),
            _ => {
                return Self {
                    origin: 0.0,
                    inverse_width: 0.0,
                    counts: vec![0],
                }
            }
        };
        let cells = CELLS_PER_SAMPLE * positions.len();
        let width = (last - first) / cells as f64;
        let counts = (0..cells)
            .map(|cell| {
                let edge = first + cell as f64 * width;
                positions.partition_point(|&p| p <= edge)
            })
            .collect();
        Self {
            origin: first,
            inverse_width: 1.0 / width,
            counts,
        }
    }

    /// The number of `positions` at or below `y` (0 for NaN), exactly as
    /// `positions.partition_point(|&p| p <= y)`; `positions` are those given to [`Self::new`].
    #[inline]
    fn count_at_or_below(&self, positions: &[f64], y: f64) -> usize {
        if y.is_nan() {
            return 0;
        }
        let cell = ((y - self.origin) * self.inverse_width).max(0.0) as usize;
        let mut count = self.counts[cell.min(self.counts.len() - 1)];
        while count < positions.len() && positions[count] <= y {
            count += 1;
        }
        while count > 0 && positions[count - 1] > y {
            count -= 1;
        }
        count
    }
}

/// The wheel–rail contact used by all four wheelsets of the model.
#[derive(Debug, Clone)]
pub struct WheelRailContact {
    table: ContactTable,
    /// Lateral displacement of each creep-law sample, ascending (a jump appears twice).
    sample_positions: Vec<f64>,
    /// Creep laws at each sample, left and right wheel; `None` where the sample has no Hertz
    /// contact (a contact angle beyond ±90° to the axle or a degenerate curvature).
    creep_laws: Vec<[Option<CreepLaw>; 2]>,
    /// Constant-time location of a displacement among `sample_positions`.
    sample_index: SampleIndex,
    tape_circle_lateral: f64,
    inverse_tape_circle_span: f64,
    friction: f64,
    centred: SideContact,
}

impl WheelRailContact {
    /// Prepares the contact of the model from a contact table built for `setup`, with the
    /// material and friction of `contact`.
    ///
    /// Every sample of the table gets its Hertz ellipse shape and Kalker coefficients; the
    /// contact angle used for the wheel's rolling-direction curvature (Meusnier) is the angle
    /// of the contact plane to the axle, `δ − φ_w` on the left and `δ + φ_w` on the right.
    pub fn new(
        table: ContactTable,
        setup: &ContactSetup,
        contact: &ContactParameters,
    ) -> Result<Self, WheelRailError> {
        setup.validate().map_err(WheelRailError::Geometry)?;
        contact.validate().map_err(WheelRailError::Contact)?;
        let material = &contact.material;
        let kalker =
            KalkerTable::for_poisson(material.poisson_ratio).map_err(WheelRailError::Contact)?;
        let law = |side: &SideContact, axle_angle: f64| {
            let curvatures = RelativeCurvatures::wheel_rail(
                side.rolling_radius,
                axle_angle,
                side.wheel_curvature,
                side.rail_curvature,
            )?;
            let shape = CreepShape::new(&curvatures, material, &kalker)?;
            Ok(CreepLaw::from_factors(shape.load_factors()))
        };
        let mut sample_positions = Vec::with_capacity(table.samples().len());
        let mut creep_laws: Vec<[Result<CreepLaw, ContactError>; 2]> =
            Vec::with_capacity(table.samples().len());
        for sample in table.samples() {
            sample_positions.push(sample.lateral_displacement);
            creep_laws.push([
                law(&sample.left, sample.left.contact_angle - sample.roll),
                law(&sample.right, sample.right.contact_angle + sample.roll),
            ]);
        }
        let centre = table
            .lookup(0.0)
            .map_err(WheelRailError::CentreOutsideTable)?;
        // The centred contact must be usable (it is the static state).
        let centre_sample = sample_positions.partition_point(|&p| p < 0.0);
        for (side, name) in creep_laws[centre_sample].iter().zip(["left", "right"]) {
            if let Err(error) = side {
                return Err(WheelRailError::Sample {
                    lateral_displacement: sample_positions[centre_sample],
                    side: name,
                    error: error.clone(),
                });
            }
        }
        let creep_laws = creep_laws
            .into_iter()
            .map(|[left, right]| [left.ok(), right.ok()])
            .collect();
        let tape_circle_lateral = 0.5 * setup.flange_back_spacing + setup.tape_circle_offset;
        Ok(Self {
            table,
            sample_index: SampleIndex::new(&sample_positions),
            sample_positions,
            creep_laws,
            tape_circle_lateral,
            inverse_tape_circle_span: 0.5 / tape_circle_lateral,
            friction: contact.friction_coefficient,
            centred: centre.contact.left,
        })
    }

    /// The builtin S1002 wheel on UIC60 rail (both sides) with the European set-up
    /// ([`ContactSetup::european`]) and the default [`TableRange`], and the material and
    /// friction of `contact`.
    pub fn s1002_uic60(contact: &ContactParameters) -> Result<Self, WheelRailError> {
        let wheel = s1002_wheel().map_err(WheelRailError::Profile)?;
        let rail = uic60_rail_1in40().map_err(WheelRailError::Profile)?;
        let setup = ContactSetup::european();
        let solver = ContactSolver::new(&setup, &wheel, &wheel, &rail, &rail)
            .map_err(WheelRailError::Geometry)?;
        let table = ContactTable::build(&solver, TableRange::default())
            .map_err(WheelRailError::Geometry)?;
        Self::new(table, &setup, contact)
    }

    /// The contact table.
    pub fn table(&self) -> &ContactTable {
        &self.table
    }

    /// The contact at lateral displacement `y` (m); outside the table an error.
    #[inline]
    pub fn lookup(&self, y: f64) -> Result<ContactLookup, OutOfTable> {
        self.table.lookup(y)
    }

    /// The left and right wheel each at its own lateral displacement (m) with the heights of
    /// the axle ends at the tape circles ([`ContactTable::lookup_wheels`]); outside the table
    /// an error.
    #[inline]
    pub fn lookup_wheels(&self, displacements: [f64; 2]) -> Result<WheelsLookup, OutOfTable> {
        self.table
            .lookup_wheels(displacements, self.tape_circle_lateral)
    }

    /// The creep laws of the left and right contact at lateral displacement `y` (m), linear
    /// between the table samples (clamped to the end samples outside the table). Fails if a
    /// sample the interpolation needs has no Hertz contact.
    #[inline(always)]
    pub fn creep_laws(&self, y: f64) -> Result<[CreepLaw; 2], InvalidSample> {
        let bracket = self.bracket(y);
        Ok([self.side_law(bracket, 0)?, self.side_law(bracket, 1)?])
    }

    /// The creep law of wheel `side` (0 left, 1 right) at lateral displacement `y` (m), as
    /// [`WheelRailContact::creep_laws`].
    #[inline]
    pub fn creep_law(&self, y: f64, side: usize) -> Result<CreepLaw, InvalidSample> {
        self.side_law(self.bracket(y), side)
    }

    /// The samples below and above `y` and the interpolation weight between them.
    #[inline(always)]
    fn bracket(&self, y: f64) -> (usize, usize, f64) {
        let positions = &self.sample_positions;
        let last = positions.len() - 1;
        let upper = self
            .sample_index
            .count_at_or_below(positions, y)
            .clamp(1, last);
        let lower = upper - 1;
        let width = positions[upper] - positions[lower];
        let weight = if width > 0.0 {
            ((y - positions[lower]) / width).clamp(0.0, 1.0)
        } else {
            1.0
        };
        (lower, upper, weight)
    }

    /// The creep law of wheel `side` between the samples of `bracket`.
    #[inline(always)]
    fn side_law(
        &self,
        (lower, upper, weight): (usize, usize, f64),
        side: usize,
    ) -> Result<CreepLaw, InvalidSample> {
        let low = self.creep_laws[lower][side];
        let high = self.creep_laws[upper][side];
        match (low, high) {
            (Some(low), Some(high)) => Ok(low.interpolate(&high, weight)),
            _ => {
                let sample = if low.is_none() { lower } else { upper };
                let contact = &self.table.samples()[sample];
                let (name, side_contact) = if side == 0 {
                    ("left", &contact.left)
                } else {
                    ("right", &contact.right)
                };
                Err(InvalidSample {
                    lateral_displacement: self.sample_positions[sample],
                    side: name,
                    contact_angle: side_contact.contact_angle,
                })
            }
        }
    }

    /// Lateral distance from the wheelset centre to a wheel's tape circle, m: half the
    /// flange-back spacing plus the tape-circle offset of the [`ContactSetup`]. The contact
    /// point lies at this plus the table's `wheel_position` from the centre.
    pub fn tape_circle_lateral(&self) -> f64 {
        self.tape_circle_lateral
    }

    /// `1/(2b)`, b the [`WheelRailContact::tape_circle_lateral`] (1/m): the roll of the axle
    /// per unit difference of its ends' heights.
    #[inline]
    pub fn inverse_tape_circle_span(&self) -> f64 {
        self.inverse_tape_circle_span
    }

    /// Coefficient of friction μ of the Shen–Hedrick–Elkins saturation (paper Eq. (7)).
    pub fn friction_coefficient(&self) -> f64 {
        self.friction
    }

    /// Rolling radius at the centred position, m. The wheelset spins at Ω = V/r with this
    /// radius, so that a centred wheelset rolls without longitudinal creepage.
    pub fn centred_rolling_radius(&self) -> f64 {
        self.centred.rolling_radius
    }

    /// Contact angle at the centred position (track plane), rad.
    pub fn centred_contact_angle(&self) -> f64 {
        self.centred.contact_angle
    }

    /// Height of the axle above the rail tops at the centred position, m.
    pub fn centred_axle_height(&self) -> f64 {
        self.table.centred_axle_height()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::creep::{
        creep_forces, saturation_factor, CreepCoefficients, MAX_NORMAL_LOAD_N,
    };

    const LAW: CreepLaw = CreepLaw {
        k11: 1.1e4,
        k22: 9.7e3,
        k23: 1.0e-1,
        k33: 2.0e-3,
    };

    const CREEPAGES: [Creepages; 3] = [
        Creepages {
            longitudinal: 1e-4,
            lateral: -2e-4,
            spin: 0.05,
        },
        Creepages {
            longitudinal: 3e-3,
            lateral: 4e-3,
            spin: -1.0,
        },
        Creepages {
            longitudinal: 0.0,
            lateral: 0.0,
            spin: 0.0,
        },
    ];

    #[test]
    fn forces_are_those_of_the_creep_module() {
        assert_eq!(MAX_NORMAL_LOAD_CUBE_ROOT.powi(3), MAX_NORMAL_LOAD_N);
        for creepages in &CREEPAGES {
            for load in [1e3, 2e4, 5.5e4, 1.2e5] {
                let cube_root = f64::cbrt(load);
                let n = cube_root * cube_root * cube_root;
                let coefficients = CreepCoefficients {
                    f11: LAW.k11 * cube_root * cube_root,
                    f22: LAW.k22 * cube_root * cube_root,
                    f23: LAW.k23 * n,
                    f33: LAW.k33 * n * cube_root,
                };
                let expected = creep_forces(&coefficients, creepages, n, 0.3);
                let (forces, _) = LAW.forces_at_cube_root(creepages, cube_root, 0.3);
                for (a, b) in [
                    (forces.longitudinal, expected.longitudinal),
                    (forces.lateral, expected.lateral),
                    (forces.spin_moment, expected.spin_moment),
                ] {
                    assert!((a - b).abs() <= 1e-12 * (b.abs() + 1.0), "{a} vs {b}");
                }
            }
        }
        for i in 0..=600 {
            let u = f64::from(i) * 0.01;
            let creepages = Creepages {
                longitudinal: 0.0,
                lateral: 1.0,
                spin: 0.0,
            };
            // F_y,lin = −k22·N^{2/3}; choose μ so that u = F/(μN).
            let load: f64 = 1e4;
            let linear = LAW.k22 * load.powf(2.0 / 3.0);
            if u == 0.0 {
                continue;
            }
            let friction = linear / (u * load);
            let (forces, _) = LAW.forces_at_cube_root(&creepages, load.cbrt(), friction);
            let epsilon = -forces.lateral / linear;
            let expected = saturation_factor(linear, friction * load);
            assert!((epsilon - expected).abs() < 1e-12, "u = {u}");
        }
        let (none, slopes) = LAW.forces_at_cube_root(&CREEPAGES[1], -1.0, 0.3);
        assert_eq!(
            (none, slopes),
            (CreepForces::default(), CreepForces::default())
        );
    }

    #[test]
    fn sample_index_finds_the_partition_point() {
        // Ascending with a repeated position (a jump) and a refined cluster.
        let positions = [
            -2.0, -1.0, -0.5, -0.49, -0.48, -0.47, 0.0, 0.3, 0.3, 0.31, 1.0, 2.0,
        ];
        let index = SampleIndex::new(&positions);
        for k in -300..=300 {
            let y = f64::from(k) * 0.01;
            for y in [y, y.next_down(), y.next_up()] {
                assert_eq!(
                    index.count_at_or_below(&positions, y),
                    positions.partition_point(|&p| p <= y),
                    "y = {y}"
                );
            }
        }
        for &p in &positions {
            assert_eq!(
                index.count_at_or_below(&positions, p),
                positions.partition_point(|&q| q <= p)
            );
        }
        assert_eq!(index.count_at_or_below(&positions, f64::NAN), 0);
        assert_eq!(index.count_at_or_below(&positions, f64::INFINITY), 12);
        assert_eq!(index.count_at_or_below(&positions, f64::NEG_INFINITY), 0);
    }

    /// The derivatives of all three creep forces with respect to N against central
    /// differences, saturated and not (small and large creepages, friction 0.3 and 0.05) and
    /// without creepage.
    #[test]
    fn creep_slopes_match_finite_differences() {
        let component =
            |forces: CreepForces| [forces.longitudinal, forces.lateral, forces.spin_moment];
        for creepages in &CREEPAGES {
            for friction in [0.3, 0.05] {
                for load in [2e4, 5.5e4, 1.2e5] {
                    let at = |n: f64| LAW.forces_at_cube_root(creepages, n.cbrt(), friction);
                    let slopes = component(at(load).1);
                    let h = load * 1e-6;
                    let (above, below) = (component(at(load + h).0), component(at(load - h).0));
                    for k in 0..3 {
                        let numeric = (above[k] - below[k]) / (2.0 * h);
                        assert!(
                            (slopes[k] - numeric).abs() <= 1e-6 * (numeric.abs() + 1e-3),
                            "component {k} at {load} N, μ {friction}: {} vs {numeric}",
                            slopes[k]
                        );
                    }
                }
            }
        }
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn check_lanes_against_scalar() {
        let mut random = crate::random::SplitMix64::new(11);
        let mut uniform = |half_width: f64| half_width * (2.0 * random.next_f64() - 1.0);
        // Loads from none (and negative) through the saturated range to the clamp, with
        // creepages from zero (no resultant) to beyond their clamp.
        let cube_roots = [-5.0, 0.0, 1.0, 12.0, 28.0, 38.0, 45.0, 2.0e3, f64::NAN];
        let bits = |forces: CreepForces, slopes: CreepForces| {
            [
                forces.longitudinal,
                forces.lateral,
                forces.spin_moment,
                slopes.longitudinal,
                slopes.lateral,
                slopes.spin_moment,
            ]
            .map(f64::to_bits)
        };
        for case in 0..2000 {
            let scale = [0.0, 1e-5, 1e-3, 5e-2, 2.0][case % 5];
            let laws = [0, 1, 2, 3].map(|_| {
                LAW.at(&Creepages {
                    longitudinal: uniform(scale),
                    lateral: uniform(scale),
                    spin: uniform(10.0 * scale),
                })
            });
            let roots = [0, 1, 2, 3].map(|l| cube_roots[(case + 3 * l) % cube_roots.len()]);
            let friction = [0.3, 0.0, 0.45][case % 3];
            let lanes =
                CreepLanes::new(laws.each_ref()).forces_at_cube_roots(F64x4::new(roots), friction);
            let lane_forces =
                [lanes.longitudinal, lanes.lateral, lanes.spin_moment].map(|v| v.to_array());
            let lane_slopes = [
                lanes.longitudinal_slope,
                lanes.lateral_slope,
                lanes.spin_slope,
            ]
            .map(|v| v.to_array());
            let at_lane = |values: &[[f64; 4]; 3], l: usize| CreepForces {
                longitudinal: values[0][l],
                lateral: values[1][l],
                spin_moment: values[2][l],
            };
            for l in 0..4 {
                let (forces, slopes) = laws[l].forces_at_cube_root(roots[l], friction);
                let lane = at_lane(&lane_forces, l);
                assert_eq!(
                    bits(lane, at_lane(&lane_slopes, l)),
                    bits(forces, slopes),
                    "case {case}, lane {l}: {lane:?} vs {forces:?}"
                );
            }
        }
    }

    /// The creep law of four wheels in the lanes of one register is the scalar law bit for bit:
    /// without load, saturated and not, without creepage, without friction and at a NaN load.
    #[test]
    #[cfg(target_arch = "x86_64")]
    fn the_creep_law_in_lanes_is_the_scalar_law_bit_for_bit() {
        use crate::vehicle::instruction_set::InstructionSet;
        if let InstructionSet::Avx2Fma(_) = InstructionSet::detect() {
            // SAFETY: the processor has AVX2 and FMA (the proof above).
            unsafe { check_lanes_against_scalar() }
        }
    }
}
