//! How the profiles sit on the track and which contact model is tabulated: the wheelset and
//! track dimensions of EN 15302 §4 ([`ContactSetup`]), the rail inclinations of the shipped
//! profiles, and the rigid or quasi-elastic model with its reference load ([`ContactModel`],
//! `docs/contact.md`). Below the geometry and the quasi-elastic contact, which both read it.

use super::material::{ContactMaterial, POISSON_RATIO};
use super::solution::GeometryError;
use crate::parameter_table::{check_record, out_of_range_message, real, Range, Real, Unit};
use serde::{Deserialize, Serialize};

/// The wheelset and track dimensions that place the profiles (EN 15302 §4 uses the same set).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactSetup {
    /// Track gauge `2·g` between the gauge faces, measured `gauge_measuring_depth` below the rail
    /// top, m. Default 1.435 m (standard gauge, EN 13848-1).
    pub track_gauge: f64,
    /// Depth below the rail top at which the gauge is measured, m. Default 0.014 m (EN 13848-1).
    pub gauge_measuring_depth: f64,
    /// Distance between the inner faces (flange backs) of the two wheels, m. Default
    /// [`LMA_FLANGE_BACK_SPACING`], 1.353 m, the back-to-back spacing of the Chinese
    /// high-speed wheelsets that carry the paper's LMA wheels ([`EUROPEAN_FLANGE_BACK_SPACING`],
    /// 1.360 m, for S1002 and the EN 15302 reference cases).
    pub flange_back_spacing: f64,
    /// Lateral distance from a wheel's flange back to its tape circle (local profile origin), m.
    /// Default 0.070 m, the S1002 and EN 15302 reference-profile convention (UIC 510-2).
    pub tape_circle_offset: f64,
    /// Radius of the left wheel at its tape circle, m. Default 0.43 m (paper, Appendix B: R0).
    pub wheel_radius_left: f64,
    /// Radius of the right wheel at its tape circle, m. Default 0.43 m.
    pub wheel_radius_right: f64,
    /// Inclination of the rails in the track as a slope (1:40 → 0.025), the head tipped towards
    /// the track centre. Default 1/40, the inclination of the paper's UIC60 track.
    pub rail_inclination: f64,
    /// Inclination the rail profiles already have in their files, as a slope: 0 for an upright
    /// head, 1/40 for the shipped Manchester-benchmark UIC60 ([`MBENCH_UIC60_PROFILE_INCLINATION`],
    /// the default), 1/20 for the EN 15302 rail S-UIC519-A ([`S_UIC519_A_PROFILE_INCLINATION`]).
    /// The profiles are rotated by `atan(rail_inclination) − atan(rail_profile_inclination)`.
    pub rail_profile_inclination: f64,
    /// The contact model of the tabulated contact functions the equations of motion use:
    /// quasi-elastic by default ([`ContactModel`]; `docs/contact.md`). The rigid contact is
    /// always solved as well ([`ContactSolver::solve`](super::solver::ContactSolver::solve)), for the jumps of issue 2 and the
    /// EN 15302 conicity.
    pub contact_model: ContactModel,
}

/// Back-to-back spacing of Chinese high-speed wheelsets with LMA wheels, m: 1353 mm. The
/// paper does not give it; it is the spacing of the usual set-up of the LMA/UIC60 pair in
/// China (see `docs/parameters.md`, "Values the paper does not give").
pub const LMA_FLANGE_BACK_SPACING: f64 = 1.353;

/// Nominal back-to-back spacing of European wheelsets (EN 13715 / UIC 510-2; the EN 15302
/// reference cases), m: 1360 mm.
pub const EUROPEAN_FLANGE_BACK_SPACING: f64 = 1.360;

/// The inclination already present in the shipped Manchester-benchmark UIC60 rail file
/// (`MBench_UIC60_v3.prr`, "UIC60 rail, canted 1:40"), as a slope.
pub const MBENCH_UIC60_PROFILE_INCLINATION: f64 = 1.0 / 40.0;

/// The inclination already present in the EN 15302 Annex D rail file S-UIC519-A, as a slope.
///
/// The file is a UIC60 (60E1, EN 13674-1: R300/R80/R13 head) inclined 1:20 in track
/// coordinates: a least-squares fit of the exact 60E1 head to its 1001 points, with rotation
/// and offset free, gives a residual of 4 µm rms at 1:20 against 280 µm at 1:40 and 560 µm
/// upright. The file is in track coordinates of the centred wheelset: its lateral origin lies
/// under the tape circle of a wheel with 1360 mm flange-back spacing, and it starts on the gauge
/// side at y = −32.5 mm, z = −14 mm, i.e. on the gauge face of a 1435 mm track. With the file
/// used as it is, the EN 15302 Annex E
/// reference Δr functions are reproduced in their central parts (Δr = 0.05·y of the 1:40
/// cones of wheels B and H to 0.001 mm, and the flange-root jump of wheel I between 1.7 and
/// 1.8 mm); inclined once more by 1:40 they are not.
pub const S_UIC519_A_PROFILE_INCLINATION: f64 = 1.0 / 20.0;

impl Default for ContactSetup {
    fn default() -> Self {
        ContactSetup {
            track_gauge: 1.435,
            gauge_measuring_depth: 0.014,
            flange_back_spacing: LMA_FLANGE_BACK_SPACING,
            tape_circle_offset: 0.070,
            wheel_radius_left: 0.43,
            wheel_radius_right: 0.43,
            rail_inclination: 1.0 / 40.0,
            rail_profile_inclination: MBENCH_UIC60_PROFILE_INCLINATION,
            contact_model: ContactModel::default(),
        }
    }
}

impl ContactSetup {
    /// The setup of the EN 15302 Annex E reference cases E1–E4: wheel diameters 920 mm, track
    /// gauge 1435.16 mm (14 mm below the rail top), flange-back spacing 1360 mm, and the rail
    /// S-UIC519-A as given in its file (inclined 1:20, no further rotation), and the rigid
    /// contact model: the standard defines the conicity on the rigid Δr (EN 15302, §5 and
    /// Annex B).
    pub fn en15302_reference() -> ContactSetup {
        ContactSetup {
            track_gauge: 1.43516,
            wheel_radius_left: 0.46,
            wheel_radius_right: 0.46,
            rail_inclination: S_UIC519_A_PROFILE_INCLINATION,
            rail_profile_inclination: S_UIC519_A_PROFILE_INCLINATION,
            contact_model: ContactModel::Rigid,
            flange_back_spacing: EUROPEAN_FLANGE_BACK_SPACING,
            ..ContactSetup::default()
        }
    }

    /// The default set-up with the European back-to-back spacing of 1360 mm, the set-up of
    /// S1002 wheels on UIC60 rails.
    pub fn european() -> ContactSetup {
        ContactSetup {
            flange_back_spacing: EUROPEAN_FLANGE_BACK_SPACING,
            ..ContactSetup::default()
        }
    }

    /// Lateral distance of each wheel's tape circle from the wheelset centre, m: half the
    /// flange-back spacing plus the tape-circle offset.
    pub fn tape_circle_lateral(&self) -> f64 {
        self.flange_back_spacing / 2.0 + self.tape_circle_offset
    }

    /// The rotation applied to the rail profiles, rad (positive tips the head towards the track
    /// centre): `atan(rail_inclination) − atan(rail_profile_inclination)`.
    pub fn rail_rotation(&self) -> f64 {
        self.rail_inclination.atan() - self.rail_profile_inclination.atan()
    }

    /// Checks every dimension against its range ([`WHEELSET_GEOMETRY_PARAMETERS`], and the
    /// profile files' own inclination as the rails'), the flange backs inside the gauge and the
    /// quasi-elastic model's constants.
    pub fn validate(&self) -> Result<(), GeometryError> {
        check_rows(WHEELSET_GEOMETRY_PARAMETERS, self)?;
        if !INCLINATION.admits(self.rail_profile_inclination) {
            return Err(GeometryError::Setup(out_of_range_message(
                "rail_profile_inclination",
                self.rail_profile_inclination,
                Unit::One,
                &INCLINATION,
            )));
        }
        if self.flange_back_spacing >= self.track_gauge {
            return Err(GeometryError::Setup(format!(
                "flange_back_spacing {} m must be smaller than track_gauge {} m",
                self.flange_back_spacing, self.track_gauge
            )));
        }
        if let ContactModel::QuasiElastic(parameters) = &self.contact_model {
            parameters.validate()?;
        }
        Ok(())
    }
}

/// Checks `record` against `rows`, as a [`GeometryError::Setup`] naming the field.
fn check_rows<T>(rows: &'static [Real<T>], record: &T) -> Result<(), GeometryError> {
    check_record(rows, record).map_err(GeometryError::Setup)
}

/// A rail inclination as a slope, of the track or of a profile file.
pub const INCLINATION: Range =
    Range::between(-0.2, 0.2, "a rail inclination (1:40 = 0.025) or none");

const WHEEL_RADIUS: Range = Range::between(0.1, 1.0, "a railway wheel's radius");

/// A railway gauge, and the distance between the rail centres.
pub const GAUGE: Range = Range::between(0.5, 2.0, "a railway gauge (narrow to broad)");

/// The declaration of the wheelset's and the track's dimensions (the FMU's
/// `wheelset_geometry.*`); the profile files' inclination is the FMU's
/// `profiles.rail_file_inclination`.
pub const WHEELSET_GEOMETRY_PARAMETERS: &[Real<ContactSetup>] = &[
    real!(
        ContactSetup,
        "wheelset_geometry.track_gauge",
        Metre,
        GAUGE,
        "track gauge between the gauge faces",
        track_gauge
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.gauge_measuring_depth",
        Metre,
        Range::between(0.0, 0.05, "below the rail top, within the rail head"),
        "depth below the rail top at which the gauge is measured",
        gauge_measuring_depth
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.flange_back_spacing",
        Metre,
        Range::between(0.4, 2.0, "a wheelset's back-to-back distance"),
        "distance between the flange backs of the two wheels",
        flange_back_spacing
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.tape_circle_offset",
        Metre,
        Range::between(0.0, 0.2, "within a wheel's width"),
        "lateral distance from a wheel's flange back to its tape circle",
        tape_circle_offset
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.wheel_radius_left",
        Metre,
        WHEEL_RADIUS,
        "radius of the left wheel at its tape circle",
        wheel_radius_left
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.wheel_radius_right",
        Metre,
        WHEEL_RADIUS,
        "radius of the right wheel at its tape circle",
        wheel_radius_right
    ),
    real!(
        ContactSetup,
        "wheelset_geometry.rail_inclination",
        One,
        INCLINATION,
        "inclination of the rails in the track as a slope (1:40 = 0.025)",
        rail_inclination
    ),
];

/// The contact model of the tabulated contact functions (a field of
/// [`ContactSetup`]).
///
/// In a parameter file: `[wheelset_geometry.contact_model]` with `kind = "quasi_elastic"`
/// (the default; the fields of [`QuasiElasticParameters`] may follow) or `kind = "rigid"`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ContactModel {
    /// Rigid contact: the highest interference point of each wheel, with jumps at two-point
    /// contact (issue 2; the EN 15302 conicity is defined on it).
    Rigid,
    /// Quasi-elastic contact under a reference load: continuous contact functions (the
    /// [module documentation](self)). The default.
    QuasiElastic(QuasiElasticParameters),
}

impl Default for ContactModel {
    fn default() -> Self {
        ContactModel::QuasiElastic(QuasiElasticParameters::default())
    }
}

/// The reference load and the elastic constants of the quasi-elastic contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct QuasiElasticParameters {
    /// Reference axle load `W` the wheelset carries in the table, N. Default 1.1·10⁵ N, the static
    /// axle load of the paper's vehicle (Appendix B as read in docs/paper-corrections.md C11:
    /// consistent with the total mass over four axles). Allowed (0, 10⁶] N; small loads approach
    /// the rigid contact.
    pub axle_load: f64,
    /// Share `s` of the reference load on the left wheel (`Q_L = s·W`, `Q_R = (1 − s)·W`,
    /// applied at the tape circles). Default 0.5; allowed [0.1, 0.9].
    pub left_load_share: f64,
    /// Young's modulus `E` of wheel and rail, Pa. Default 2.1·10¹¹ Pa (steel, as
    /// [`ContactMaterial::steel`]). Allowed [10⁹, 10¹²] Pa.
    pub young_modulus: f64,
    /// Poisson's ratio `ν` of wheel and rail. Default 0.3 (steel). Allowed [0, 0.4999].
    pub poisson_ratio: f64,
}

impl Default for QuasiElasticParameters {
    fn default() -> Self {
        let steel = ContactMaterial::steel();
        QuasiElasticParameters {
            axle_load: 1.1e5,
            left_load_share: 0.5,
            young_modulus: steel.young_modulus_pa,
            poisson_ratio: steel.poisson_ratio,
        }
    }
}

impl QuasiElasticParameters {
    /// Checks every parameter against [`QUASI_ELASTIC_PARAMETERS`].
    pub fn validate(&self) -> Result<(), GeometryError> {
        check_record(QUASI_ELASTIC_PARAMETERS, self)
            .map_err(|e| GeometryError::Setup(format!("quasi-elastic contact: {e}")))
    }
}

/// The declaration of the quasi-elastic model's constants (the FMU's
/// `wheelset_geometry.contact_model.*`).
pub const QUASI_ELASTIC_PARAMETERS: &[Real<QuasiElasticParameters>] = &[
    real!(
        QuasiElasticParameters,
        "wheelset_geometry.contact_model.axle_load",
        Newton,
        Range::positive_up_to(1e6, "a railway axle load"),
        "W: reference axle load of the quasi-elastic contact table, (0, 1e6] N",
        axle_load
    ),
    real!(
        QuasiElasticParameters,
        "wheelset_geometry.contact_model.left_load_share",
        One,
        Range::between(0.1, 0.9, "both wheels carry load"),
        "s: share of the reference load on the left wheel (quasi-elastic contact)",
        left_load_share
    ),
    real!(
        QuasiElasticParameters,
        "wheelset_geometry.contact_model.young_modulus",
        Pascal,
        Range::between(1e9, 1e12, "a metal's modulus of elasticity"),
        "E: Young's modulus of the quasi-elastic contact table",
        young_modulus
    ),
    real!(
        QuasiElasticParameters,
        "wheelset_geometry.contact_model.poisson_ratio",
        One,
        POISSON_RATIO,
        "nu: Poisson's ratio of the quasi-elastic contact table (below 0.5)",
        poisson_ratio
    ),
];
