//! The vehicle's parameter set: every quantity of the paper's Appendix B (read as corrected in
//! the project's errata) and the quantities that the equations (A1)–(A14) use but the paper
//! does not give, each with its symbol, unit and the source of its default.
//!
//! [`VehicleParameters::default`] is the paper's vehicle. A parameter file (TOML or JSON) needs
//! to name only the values it changes; every omitted value keeps its default, and a misspelt
//! name is an error. `docs/parameters.md` tabulates every value with its source, and
//! `resources/vehicles/paper-vehicle.toml` is the default set written out as a commented file.
//!
//! Conventions (as in the paper's equations):
//! - SI units throughout: m, kg, s, N, rad.
//! - Stiffnesses and dampings are those of ONE element: the primary suspension per axle box
//!   (two per wheelset, eight in all), the secondary suspension per air spring (two per bogie),
//!   the lateral damper per bogie (one on each bogie), the yaw damper per damper (one on each
//!   side of each bogie). The factors 2 and 4 of (A1)–(A14) count the elements.
//! - Vertical offsets between bodies and attachment points are given as positive distances
//!   in the direction their name says (`height_above_…`, `distance_below_…`). They may be
//!   negative (a point on the other side) but must be finite.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// Number of wheelsets of the vehicle.
const WHEELSETS: f64 = 4.0;
/// Number of bogie frames of the vehicle.
const BOGIES: f64 = 2.0;
/// Number of primary suspension elements (axle boxes): two per wheelset.
const AXLE_BOXES: f64 = 8.0;
/// Number of secondary suspension elements (air springs): two per bogie.
const AIR_SPRINGS: f64 = 4.0;

/// The complete parameter set of the vehicle of Appendix B: masses and inertias of the bodies,
/// the primary and secondary suspensions, the nominal wheel–rail geometry, the axle load and
/// gravity.
///
/// Contact (friction, elastic constants), profile, aerodynamic and track parameters are not
/// part of it: they belong to their own modules and sit beside this set in a run's file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParameters {
    /// W: static axle load (weight carried by one wheelset, including its own), N.
    /// Default 1.1e5 N (Appendix B, "axle weight"; consistent with the total mass over four
    /// axles, ERRATA).
    pub axle_load: f64,
    /// g: acceleration of gravity, m/s². Default 9.80665 m/s², the standard acceleration of
    /// gravity (ISO 80000-3; 3rd CGPM 1901); the paper does not state its value.
    pub gravity: f64,
    /// The wheelsets (four, identical).
    pub wheelset: Wheelset,
    /// The bogie frames (two, identical).
    pub bogie_frame: BogieFrame,
    /// The car body.
    pub car_body: CarBody,
    /// The primary suspension between each wheelset and its bogie frame.
    pub primary: PrimarySuspension,
    /// The secondary suspension between each bogie frame and the car body.
    pub secondary: SecondarySuspension,
    /// The nominal lateral geometry of the wheel–rail contact.
    pub track_gauge: TrackGauge,
}

/// One wheelset (Appendix B; (A1), (A2), Eq. (10)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Wheelset {
    /// m_w: mass, kg. Default 1780 kg (Appendix B).
    pub mass: f64,
    /// I_wx: roll moment of inertia, kg·m². Default 967 kg·m² (Appendix B).
    pub roll_inertia: f64,
    /// I_wy: spin (pitch) moment of inertia about the axle, kg·m²; it gives the gyroscopic
    /// terms of (A2) and Eq. (10). Default 118 kg·m² (Appendix B, as read by ERRATA).
    pub spin_inertia: f64,
    /// I_wz: yaw moment of inertia, kg·m². Default 967 kg·m² (Appendix B).
    pub yaw_inertia: f64,
    /// R0: nominal rolling radius, m (A1), (A2). Default 0.43 m (Appendix B, as read by ERRATA).
    pub nominal_radius: f64,
}

/// One bogie frame (Appendix B; (A3)–(A7)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BogieFrame {
    /// m_t: mass, kg. Default 3300 kg (Appendix B).
    pub mass: f64,
    /// I_tx: roll moment of inertia, kg·m². Default 2673 kg·m² (Appendix B).
    pub roll_inertia: f64,
    /// I_ty: pitch moment of inertia, kg·m². Default 1807 kg·m² (Appendix B).
    pub pitch_inertia: f64,
    /// I_tz: yaw moment of inertia, kg·m². Default 3300 kg·m² (Appendix B).
    pub yaw_inertia: f64,
    /// Height of the frame's centre of gravity above the top-of-rail plane, m: the lever arm
    /// R0 + h_t of the cant-acceleration term of (A3). Not given by the paper. Default
    /// 0.494 m = R0 + h_tz: (A1) has no wheelset-roll term in the primary lateral deflection,
    /// so the primary acts at axle-centre height, and h_tz puts the frame's centre of gravity
    /// 0.064 m above it (published high-speed EMU data: frame centre of gravity 0.5 m above
    /// rail for the CRH6 with the same 860 mm wheels).
    pub cg_height_above_rail: f64,
}

/// The car body (Appendix B; (A8)–(A12)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CarBody {
    /// m_c: mass, kg. Default 31 374 kg (Appendix B).
    pub mass: f64,
    /// I_cx: roll moment of inertia, kg·m². Default 120 800 kg·m² (Appendix B).
    pub roll_inertia: f64,
    /// I_cy: pitch moment of inertia, kg·m². Default 1 555 000 kg·m² (Appendix B).
    pub pitch_inertia: f64,
    /// I_cz: yaw moment of inertia, kg·m². Default 1 467 400 kg·m² (Appendix B).
    pub yaw_inertia: f64,
    /// h_c: height of the car body's centre of gravity above the top-of-rail plane, m (the
    /// lever arm of the cant-acceleration term of (A8)). Not given by the paper. Default
    /// 1.504 m = frame centre of gravity (0.494 m) + h_tk + h_ck, the stack of the paper's own
    /// heights; it puts the secondary suspension's car-body side at 0.884 m above rail, the
    /// air-spring top height published for the CRH6 (whose car-body centre of gravity is at
    /// 1.712 m).
    pub cg_height_above_rail: f64,
}

/// The primary suspension, per axle box (Appendix B; (A1)–(A7); Fig. 1 items 1–3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PrimarySuspension {
    /// k_px: longitudinal stiffness per axle box, N/m, acting at the half-width d_zx in the
    /// wheelset-yaw equation (A2) and frame-yaw equation (A6). Default 1.37e7 N/m (Appendix B).
    pub longitudinal_stiffness: f64,
    /// k_px1: the longitudinal stiffness per axle box that resists frame pitch in (A7) through
    /// the term 4·h_tz²·k_px1·β_t (four axle boxes at h_tz below the frame's centre of gravity).
    /// Not given by the paper. Default 1.37e7 N/m = k_px: it is the same primary longitudinal
    /// element, seen in pitch instead of yaw.
    pub frame_pitch_longitudinal_stiffness: f64,
    /// k_py: lateral stiffness per axle box, N/m. Default 5.49e6 N/m (Appendix B).
    pub lateral_stiffness: f64,
    /// k_pz: vertical stiffness per axle box, N/m. Default 1.176e6 N/m (Appendix B).
    pub vertical_stiffness: f64,
    /// c_pz: vertical damping per axle box, N·s/m. Default 19 600 N·s/m (Appendix B, as read
    /// by ERRATA; printed "19.600").
    pub vertical_damping: f64,
    /// d_zx: half the lateral distance between the left and right axle boxes, m. Default 1.0 m
    /// (Appendix B, as read by ERRATA).
    pub half_width: f64,
    /// l_t: half the wheelbase (longitudinal distance from the frame centre to each
    /// wheelset), m. Default 0.75 m (Appendix B, "half of length of primary suspension").
    pub half_wheelbase: f64,
    /// h_tz: vertical distance of the primary suspension below the frame's centre of gravity,
    /// m ((A1), (A3), (A5), (A7)). Default 0.064 m (Appendix B).
    pub distance_below_frame_cg: f64,
}

/// The secondary suspension, per air spring, with the lateral and yaw dampers (Appendix B;
/// (A3)–(A14); Fig. 1 items 4–7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SecondarySuspension {
    /// k_tx1: longitudinal stiffness per air spring, N/m. Default 1.597e6 N/m (Appendix B).
    pub longitudinal_stiffness: f64,
    /// k_ty1: lateral stiffness per air spring, N/m. Default 1.597e6 N/m (Appendix B).
    pub lateral_stiffness: f64,
    /// k_tz1: vertical stiffness per air spring, N/m. Default 9.9e5 N/m (Appendix B, as read
    /// by ERRATA).
    pub vertical_stiffness: f64,
    /// c_tz: vertical damping per air spring, N·s/m, acting in parallel with it (same
    /// attachment points, half-width d_kh). Fig. 1 item 5 shows it; the paper gives no value
    /// and (A4), (A5), (A9), (A10), (A12) contain no such term (set 0 to reproduce them
    /// literally). Default 1.0e4 N·s/m, the secondary vertical damping published for a
    /// Chinese high-speed car of the same lateral geometry (d0 = 0.7465 m, d_zx = 1.0 m,
    /// d_kh = 1.23 m, d_sx = 1.35 m, l_c = 8.75 m): Math. Probl. Eng. 2019, article 7163732,
    /// Table 2.
    pub vertical_damping: f64,
    /// d_kh: half the lateral distance between the left and right air springs, m. Default
    /// 1.23 m (Appendix B, as read by ERRATA).
    pub half_width: f64,
    /// h_tk: height of the secondary suspension above the frame's centre of gravity, m.
    /// Default 0.39 m (Appendix B).
    pub height_above_frame_cg: f64,
    /// h_ck: vertical distance of the secondary suspension below the car body's centre of
    /// gravity, m. Default 0.62 m (Appendix B).
    pub distance_below_car_body_cg: f64,
    /// l_c: half the longitudinal distance between the two bogie centres, m. Default 8.75 m
    /// (Appendix B, "half of length of secondary suspension").
    pub half_bogie_distance: f64,
    /// The secondary lateral damper with its series stiffness (one per bogie).
    pub lateral_damper: LateralDamper,
    /// The yaw dampers with their series stiffness (one on each side of each bogie).
    pub yaw_damper: YawDamper,
}

/// The secondary lateral damper: a spring k_ty2 from the frame to a massless series point,
/// then a damper c_ty2 to the car body ((A3), (A5), (A8), (A10), (A11), (A13); Fig. 1 item 6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LateralDamper {
    /// k_ty2: stiffness in series with the damper, N/m. Default 3.43e7 N/m (Appendix B, as
    /// read by ERRATA).
    pub series_stiffness: f64,
    /// c_ty2: damping coefficient, N·s/m. Must be > 0: the series point's equation (A13) is
    /// of first order and is solved for its velocity by dividing by c_ty2. Default 1.18e5
    /// N·s/m (Appendix B, as read by ERRATA).
    pub damping: f64,
    /// h_th: height of the damper's frame end above the frame's centre of gravity, m.
    /// Default 0.281 m (Appendix B, as read by ERRATA).
    pub height_above_frame_cg: f64,
    /// h_ch: vertical distance of the damper's car-body end below the car body's centre of
    /// gravity, m ((A10); also the lever arm in (A13), where the paper prints h_ck, ERRATA).
    /// Default 0.201 m (Appendix B, as read by ERRATA).
    pub distance_below_car_body_cg: f64,
}

/// The yaw damper: a longitudinal spring k_sx from the frame to a massless series point, then
/// a damper c_sx to the car body ((A6), (A7), (A11), (A12), (A14); Fig. 1 item 7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct YawDamper {
    /// k_sx: stiffness in series with the damper, N/m. Default 8.82e6 N/m (Appendix B, as
    /// read by ERRATA).
    pub series_stiffness: f64,
    /// c_sx: damping coefficient, N·s/m. Must be > 0: the series points' equations (A14) are
    /// of first order and are solved for their velocities by dividing by c_sx. Default
    /// 2.89e5 N·s/m (Appendix B, as read by ERRATA).
    pub damping: f64,
    /// d_sx: half the lateral distance between the left and right yaw dampers, m. Default
    /// 1.35 m (Appendix B, as read by ERRATA).
    pub half_width: f64,
    /// h_ts: height of the damper's frame end above the frame's centre of gravity, m ((A7),
    /// (A12), (A14)). The printed 1.55 m would put it above the car body's centre of gravity;
    /// ERRATA treats it as unknown. Default 0.39 m = h_tk: the yaw damper is a horizontal
    /// longitudinal element between frame and car body (A14 has longitudinal terms only),
    /// taken at the height of the secondary suspension it acts beside.
    pub height_above_frame_cg: f64,
    /// h_cs: vertical distance of the damper's car-body end below the car body's centre of
    /// gravity, m ((A12), (A14)). The printed −0.05 m is treated as unknown (ERRATA). Default
    /// 0.62 m = h_ck, so that the damper is horizontal: h_ts + h_cs = h_tk + h_ck.
    pub distance_below_car_body_cg: f64,
}

/// The nominal lateral wheel–rail geometry used as a lever arm in the equations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrackGauge {
    /// d0: half the lateral distance between the nominal contact points of a wheelset (the
    /// paper's "half of track gauge"), m ((A2), (A4), (A9), Eq. (10)). Default 0.7465 m
    /// (Appendix B; 2·d0 = 1.493 m).
    pub half_contact_distance: f64,
}

impl Default for VehicleParameters {
    fn default() -> Self {
        Self {
            axle_load: 1.1e5,
            gravity: 9.80665,
            wheelset: Wheelset::default(),
            bogie_frame: BogieFrame::default(),
            car_body: CarBody::default(),
            primary: PrimarySuspension::default(),
            secondary: SecondarySuspension::default(),
            track_gauge: TrackGauge::default(),
        }
    }
}

impl Default for Wheelset {
    fn default() -> Self {
        Self {
            mass: 1780.0,
            roll_inertia: 967.0,
            spin_inertia: 118.0,
            yaw_inertia: 967.0,
            nominal_radius: 0.43,
        }
    }
}

impl Default for BogieFrame {
    fn default() -> Self {
        Self {
            mass: 3300.0,
            roll_inertia: 2673.0,
            pitch_inertia: 1807.0,
            yaw_inertia: 3300.0,
            cg_height_above_rail: 0.494,
        }
    }
}

impl Default for CarBody {
    fn default() -> Self {
        Self {
            mass: 31_374.0,
            roll_inertia: 120_800.0,
            pitch_inertia: 1_555_000.0,
            yaw_inertia: 1_467_400.0,
            cg_height_above_rail: 1.504,
        }
    }
}

impl Default for PrimarySuspension {
    fn default() -> Self {
        Self {
            longitudinal_stiffness: 1.37e7,
            frame_pitch_longitudinal_stiffness: 1.37e7,
            lateral_stiffness: 5.49e6,
            vertical_stiffness: 1.176e6,
            vertical_damping: 19_600.0,
            half_width: 1.0,
            half_wheelbase: 0.75,
            distance_below_frame_cg: 0.064,
        }
    }
}

impl Default for SecondarySuspension {
    fn default() -> Self {
        Self {
            longitudinal_stiffness: 1.597e6,
            lateral_stiffness: 1.597e6,
            vertical_stiffness: 9.9e5,
            vertical_damping: 1.0e4,
            half_width: 1.23,
            height_above_frame_cg: 0.39,
            distance_below_car_body_cg: 0.62,
            half_bogie_distance: 8.75,
            lateral_damper: LateralDamper::default(),
            yaw_damper: YawDamper::default(),
        }
    }
}

impl Default for LateralDamper {
    fn default() -> Self {
        Self {
            series_stiffness: 3.43e7,
            damping: 1.18e5,
            height_above_frame_cg: 0.281,
            distance_below_car_body_cg: 0.201,
        }
    }
}

impl Default for YawDamper {
    fn default() -> Self {
        Self {
            series_stiffness: 8.82e6,
            damping: 2.89e5,
            half_width: 1.35,
            height_above_frame_cg: 0.39,
            distance_below_car_body_cg: 0.62,
        }
    }
}

impl Default for TrackGauge {
    fn default() -> Self {
        Self {
            half_contact_distance: 0.7465,
        }
    }
}

/// The range a parameter must lie in. Every requirement also excludes NaN and ±∞.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Requirement {
    /// Finite and strictly greater than zero.
    Positive,
    /// Finite and greater than or equal to zero.
    NonNegative,
    /// Finite, of either sign.
    Finite,
}

impl Requirement {
    /// Whether `value` satisfies the requirement.
    pub fn admits(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Requirement::Positive => value > 0.0,
                Requirement::NonNegative => value >= 0.0,
                Requirement::Finite => true,
            }
    }
}

impl fmt::Display for Requirement {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Requirement::Positive => "finite and > 0",
            Requirement::NonNegative => "finite and >= 0",
            Requirement::Finite => "finite (either sign)",
        })
    }
}

/// The two file formats a parameter set is read from and written to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// TOML (file extension `.toml`).
    Toml,
    /// JSON (file extension `.json`).
    Json,
}

impl FileFormat {
    /// The format named by a path's extension (`.toml` or `.json`, any letter case).
    pub fn from_path(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "toml" => Some(FileFormat::Toml),
            "json" => Some(FileFormat::Json),
            _ => None,
        }
    }
}

impl fmt::Display for FileFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FileFormat::Toml => "TOML",
            FileFormat::Json => "JSON",
        })
    }
}

/// What is wrong with a parameter set or its file.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterError {
    /// A value outside its allowed range.
    OutOfRange {
        /// The field's path in the parameter file, e.g. `secondary.lateral_damper.damping`.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The field's SI unit.
        unit: &'static str,
        /// The allowed range.
        requirement: Requirement,
        /// Why the range is what it is.
        reason: &'static str,
    },
    /// The text is not a valid parameter set (syntax, a wrong type, an unknown field); the
    /// message is the parser's, which for TOML names the line and column.
    Parse {
        /// The format that was parsed.
        format: FileFormat,
        /// The parser's description of the problem.
        message: String,
    },
    /// The parameter set could not be written in the format.
    Serialize {
        /// The format that was written.
        format: FileFormat,
        /// The serializer's description of the problem.
        message: String,
    },
    /// A file's extension names neither format.
    UnknownExtension {
        /// The file.
        path: PathBuf,
    },
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// `"read"` or `"write"`.
        action: &'static str,
        /// The operating system's description of the problem.
        message: String,
    },
    /// A problem with the contents of a file.
    InFile {
        /// The file.
        path: PathBuf,
        /// The problem.
        error: Box<ParameterError>,
    },
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParameterError::OutOfRange {
                field,
                value,
                unit,
                requirement,
                reason,
            } => write!(
                f,
                "vehicle parameter `{field}` = {value} {unit} is not allowed: it must be \
                 {requirement} ({reason})"
            ),
            ParameterError::Parse { format, message } => {
                write!(f, "invalid vehicle parameters ({format}): {message}")
            }
            ParameterError::Serialize { format, message } => {
                write!(f, "cannot write vehicle parameters as {format}: {message}")
            }
            ParameterError::UnknownExtension { path } => write!(
                f,
                "vehicle parameter file `{}`: unknown format; the file name must end in \
                 `.toml` or `.json`",
                path.display()
            ),
            ParameterError::Io {
                path,
                action,
                message,
            } => write!(
                f,
                "cannot {action} vehicle parameter file `{}`: {message}",
                path.display()
            ),
            ParameterError::InFile { path, error } => {
                write!(f, "vehicle parameter file `{}`: {error}", path.display())
            }
        }
    }
}

impl std::error::Error for ParameterError {}

/// One validation rule: a field, its value and its allowed range.
struct Check {
    field: &'static str,
    value: f64,
    unit: &'static str,
    requirement: Requirement,
    reason: &'static str,
}

const KG: &str = "kg";
const KG_M2: &str = "kg·m²";
const N_PER_M: &str = "N/m";
const N_S_PER_M: &str = "N·s/m";
const M: &str = "m";

const MASS: &str = "a mass";
const INERTIA: &str = "a moment of inertia";
const STIFFNESS: &str = "a stiffness";
const DAMPING: &str = "a damping coefficient; 0 removes the damper";
const HALF_DISTANCE: &str = "a half-width or half-length between attachment points";
const OFFSET: &str = "a vertical offset between a centre of gravity and an attachment point";
const CG_HEIGHT: &str = "a centre of gravity lies above the rail plane";

impl VehicleParameters {
    /// Every validated field with its rule, in file order.
    fn checks(&self) -> Vec<Check> {
        let check = |field, value, unit, requirement, reason| Check {
            field,
            value,
            unit,
            requirement,
            reason,
        };
        use Requirement::{Finite, NonNegative, Positive};
        let w = &self.wheelset;
        let t = &self.bogie_frame;
        let c = &self.car_body;
        let p = &self.primary;
        let s = &self.secondary;
        let h = &s.lateral_damper;
        let y = &s.yaw_damper;
        vec![
            check("axle_load", self.axle_load, "N", Positive, "a weight"),
            check(
                "gravity",
                self.gravity,
                "m/s²",
                Positive,
                "the acceleration of gravity points down",
            ),
            check("wheelset.mass", w.mass, KG, Positive, MASS),
            check(
                "wheelset.roll_inertia",
                w.roll_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "wheelset.spin_inertia",
                w.spin_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "wheelset.yaw_inertia",
                w.yaw_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "wheelset.nominal_radius",
                w.nominal_radius,
                M,
                Positive,
                "a wheel radius",
            ),
            check("bogie_frame.mass", t.mass, KG, Positive, MASS),
            check(
                "bogie_frame.roll_inertia",
                t.roll_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "bogie_frame.pitch_inertia",
                t.pitch_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "bogie_frame.yaw_inertia",
                t.yaw_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "bogie_frame.cg_height_above_rail",
                t.cg_height_above_rail,
                M,
                Positive,
                CG_HEIGHT,
            ),
            check("car_body.mass", c.mass, KG, Positive, MASS),
            check(
                "car_body.roll_inertia",
                c.roll_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "car_body.pitch_inertia",
                c.pitch_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "car_body.yaw_inertia",
                c.yaw_inertia,
                KG_M2,
                Positive,
                INERTIA,
            ),
            check(
                "car_body.cg_height_above_rail",
                c.cg_height_above_rail,
                M,
                Positive,
                CG_HEIGHT,
            ),
            check(
                "primary.longitudinal_stiffness",
                p.longitudinal_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "primary.frame_pitch_longitudinal_stiffness",
                p.frame_pitch_longitudinal_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "primary.lateral_stiffness",
                p.lateral_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "primary.vertical_stiffness",
                p.vertical_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "primary.vertical_damping",
                p.vertical_damping,
                N_S_PER_M,
                NonNegative,
                DAMPING,
            ),
            check(
                "primary.half_width",
                p.half_width,
                M,
                Positive,
                HALF_DISTANCE,
            ),
            check(
                "primary.half_wheelbase",
                p.half_wheelbase,
                M,
                Positive,
                HALF_DISTANCE,
            ),
            check(
                "primary.distance_below_frame_cg",
                p.distance_below_frame_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.longitudinal_stiffness",
                s.longitudinal_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "secondary.lateral_stiffness",
                s.lateral_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "secondary.vertical_stiffness",
                s.vertical_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "secondary.vertical_damping",
                s.vertical_damping,
                N_S_PER_M,
                NonNegative,
                DAMPING,
            ),
            check(
                "secondary.half_width",
                s.half_width,
                M,
                Positive,
                HALF_DISTANCE,
            ),
            check(
                "secondary.height_above_frame_cg",
                s.height_above_frame_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.distance_below_car_body_cg",
                s.distance_below_car_body_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.half_bogie_distance",
                s.half_bogie_distance,
                M,
                Positive,
                HALF_DISTANCE,
            ),
            check(
                "secondary.lateral_damper.series_stiffness",
                h.series_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "secondary.lateral_damper.damping",
                h.damping,
                N_S_PER_M,
                Positive,
                "the series point's equation (A13) is solved for its velocity by dividing \
                 by this damping",
            ),
            check(
                "secondary.lateral_damper.height_above_frame_cg",
                h.height_above_frame_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.lateral_damper.distance_below_car_body_cg",
                h.distance_below_car_body_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.yaw_damper.series_stiffness",
                y.series_stiffness,
                N_PER_M,
                Positive,
                STIFFNESS,
            ),
            check(
                "secondary.yaw_damper.damping",
                y.damping,
                N_S_PER_M,
                Positive,
                "the series points' equations (A14) are solved for their velocities by \
                 dividing by this damping",
            ),
            check(
                "secondary.yaw_damper.half_width",
                y.half_width,
                M,
                Positive,
                HALF_DISTANCE,
            ),
            check(
                "secondary.yaw_damper.height_above_frame_cg",
                y.height_above_frame_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "secondary.yaw_damper.distance_below_car_body_cg",
                y.distance_below_car_body_cg,
                M,
                Finite,
                OFFSET,
            ),
            check(
                "track_gauge.half_contact_distance",
                self.track_gauge.half_contact_distance,
                M,
                Positive,
                HALF_DISTANCE,
            ),
        ]
    }

    /// Checks every value against its range: masses, inertias, stiffnesses, half-widths,
    /// half-lengths, the wheel radius, the centre-of-gravity heights, the axle load and
    /// gravity must be > 0; the primary and secondary vertical dampings ≥ 0; the lateral and
    /// yaw damper dampings > 0 (the series-point equations (A13), (A14) divide by them); the
    /// vertical offsets of attachment points may have either sign. NaN and ±∞ are rejected
    /// everywhere. The first violation is returned, naming the field's path in the file.
    pub fn validate(&self) -> Result<(), ParameterError> {
        match self
            .checks()
            .into_iter()
            .find(|check| !check.requirement.admits(check.value))
        {
            None => Ok(()),
            Some(check) => Err(ParameterError::OutOfRange {
                field: check.field,
                value: check.value,
                unit: check.unit,
                requirement: check.requirement,
                reason: check.reason,
            }),
        }
    }

    /// Reads a parameter set from TOML text and validates it. Omitted values keep their
    /// defaults; an unknown name, a wrong type or a syntax error is reported with its line.
    pub fn from_toml_str(text: &str) -> Result<Self, ParameterError> {
        let parameters: Self = toml::from_str(text).map_err(|error| ParameterError::Parse {
            format: FileFormat::Toml,
            message: error.to_string(),
        })?;
        parameters.validate()?;
        Ok(parameters)
    }

    /// Reads a parameter set from JSON text and validates it. Omitted values keep their
    /// defaults; an unknown name, a wrong type or a syntax error is reported with its line.
    pub fn from_json_str(text: &str) -> Result<Self, ParameterError> {
        let parameters: Self =
            serde_json::from_str(text).map_err(|error| ParameterError::Parse {
                format: FileFormat::Json,
                message: error.to_string(),
            })?;
        parameters.validate()?;
        Ok(parameters)
    }

    /// Writes the complete parameter set as TOML (one table per group).
    pub fn to_toml_string(&self) -> Result<String, ParameterError> {
        toml::to_string(self).map_err(|error| ParameterError::Serialize {
            format: FileFormat::Toml,
            message: error.to_string(),
        })
    }

    /// Writes the complete parameter set as pretty-printed JSON. JSON has no NaN or ∞: such a
    /// value is written as `null`, which reading rejects.
    pub fn to_json_string(&self) -> Result<String, ParameterError> {
        serde_json::to_string_pretty(self).map_err(|error| ParameterError::Serialize {
            format: FileFormat::Json,
            message: error.to_string(),
        })
    }

    /// Reads and validates a parameter file; the format follows the extension (`.toml` or
    /// `.json`). Every error names the file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ParameterError> {
        let path = path.as_ref();
        let format =
            FileFormat::from_path(path).ok_or_else(|| ParameterError::UnknownExtension {
                path: path.to_path_buf(),
            })?;
        let text = crate::text_file::read_text_file(path, "parameter file").map_err(|message| {
            ParameterError::Io {
                path: path.to_path_buf(),
                action: "read",
                message,
            }
        })?;
        let parsed = match format {
            FileFormat::Toml => Self::from_toml_str(&text),
            FileFormat::Json => Self::from_json_str(&text),
        };
        parsed.map_err(|error| ParameterError::InFile {
            path: path.to_path_buf(),
            error: Box::new(error),
        })
    }

    /// Writes the complete parameter set to a file; the format follows the extension
    /// (`.toml` or `.json`).
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), ParameterError> {
        let path = path.as_ref();
        let text = match FileFormat::from_path(path) {
            Some(FileFormat::Toml) => self.to_toml_string()?,
            Some(FileFormat::Json) => self.to_json_string()?,
            None => {
                return Err(ParameterError::UnknownExtension {
                    path: path.to_path_buf(),
                })
            }
        };
        std::fs::write(path, text).map_err(|error| ParameterError::Io {
            path: path.to_path_buf(),
            action: "write",
            message: error.to_string(),
        })
    }

    /// Total mass of the vehicle, m_c + 2·m_t + 4·m_w, kg.
    pub fn total_mass(&self) -> f64 {
        self.car_body.mass + BOGIES * self.bogie_frame.mass + WHEELSETS * self.wheelset.mass
    }

    /// Static load of one wheel on the rail, W/2, N (the static part of Eq. (10) is
    /// W/(2·cos λ) normal to the contact plane).
    pub fn static_wheel_load(&self) -> f64 {
        0.5 * self.axle_load
    }

    /// Static deflection of the primary suspension under the weight of the car body and the
    /// frames shared by the eight axle boxes, (m_c + 2·m_t)·g / (8·k_pz), m.
    pub fn primary_static_deflection(&self) -> f64 {
        (self.car_body.mass + BOGIES * self.bogie_frame.mass) * self.gravity
            / (AXLE_BOXES * self.primary.vertical_stiffness)
    }

    /// Static deflection of the secondary suspension under the weight of the car body shared
    /// by the four air springs, m_c·g / (4·k_tz1), m (for air springs the equivalent
    /// deflection g/ω² of the car body's bounce on them, not a geometric travel).
    pub fn secondary_static_deflection(&self) -> f64 {
        self.car_body.mass * self.gravity / (AIR_SPRINGS * self.secondary.vertical_stiffness)
    }
}
