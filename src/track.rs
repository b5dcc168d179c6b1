//! Track geometry along the arc length: curvature, cant (superelevation angle), heading and
//! their rates, for the curved-track terms of the equations of motion (paper Appendix A,
//! Eqs. A1–A14: `1/R_wi`, `1/R_ti`, `1/R_c`, `φ_rawi`, `φ_rati`, `φ_rac`, `Φ_ai`, `Φ_si`).
//!
//! Conventions (project-wide, see `docs/track-and-aero.md`):
//!
//! * `s` is the arc length along the track centre line (m), increasing in the running direction.
//! * Track frame: x forward, y lateral positive to the LEFT, z up (right-handed).
//! * Curvature κ is positive for a curve to the RIGHT, so the outer rail of a positive-curvature
//!   curve is the left rail and the centrifugal direction is +y.
//! * The cant angle φ_ra is a right-handed rotation of the track plane about +x: positive raises
//!   the LEFT rail. Superelevation `h` is given as the height of the outer rail above the inner
//!   rail, so on a right-hand curve (κ > 0) a positive `h` gives a positive cant angle, on a
//!   left-hand curve (κ < 0) a negative one. The angle is `φ_ra = asin(h / (2 d0))`, exact for a
//!   rigid rotation of the rail-head line about its centre, with `2 d0` the distance between the
//!   rail centres (1.493 m in the paper; not the 1.435 m gauge).
//! * The heading θ(s) = ∫ κ ds is the angle through which the track tangent has turned to the
//!   right since s = 0; the yaw angle of the tangent about +z is −θ.

use crate::parameter_table::{first_out_of_range, real, Range, Real};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Distance between the rail centres `2 d0` used as the cant base (m): the paper's
/// `d0 = 0.7465 m` (Appendix B, "half of track gauge", used as the half distance between the
/// contact points) doubled.
pub const DEFAULT_RAIL_CENTRE_DISTANCE: f64 = 1.493;

/// Gravitational acceleration used by the helpers of this module when the caller has no other
/// value (m/s²). 9.81 m/s² is the value behind the EN 13803 cant-deficiency coefficient 11.8 and
/// is common in the railway-dynamics literature; standard gravity is 9.80665 m/s².
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// Smallest allowed magnitude of a curve radius (m). Below it the small-angle relations of the
/// paper (`Φ_si ≈ l_c / R` with `l_c = 8.75 m`) stop being accurate.
pub const MIN_CURVE_RADIUS: f64 = 100.0;

/// Largest allowed magnitude of the superelevation (m). Design limits of ballasted track are
/// 160–180 mm (EN 13803-1); 0.2 m leaves room for studies beyond them.
pub const MAX_SUPERELEVATION: f64 = 0.2;

/// Smallest allowed distance between the rail centres (m): below metre gauge.
pub const MIN_RAIL_CENTRE_DISTANCE: f64 = 0.5;

/// Largest allowed distance between the rail centres (m): above the widest broad gauge
/// (1.676 m + head width).
pub const MAX_RAIL_CENTRE_DISTANCE: f64 = 2.0;

/// An invalid track parameter: which field, its value and the allowed range.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackError {
    /// Name of the offending parameter, as spelled in the parameter file.
    pub field: &'static str,
    /// The rejected value.
    pub value: f64,
    /// Human-readable description of the allowed values.
    pub allowed: String,
}

impl fmt::Display for TrackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid track parameter `{}` = {}: allowed {}",
            self.field, self.value, self.allowed
        )
    }
}

impl std::error::Error for TrackError {}

fn check(
    field: &'static str,
    value: f64,
    valid: bool,
    allowed: impl FnOnce() -> String,
) -> Result<(), TrackError> {
    if valid && !value.is_nan() {
        Ok(())
    } else {
        Err(TrackError {
            field,
            value,
            allowed: allowed(),
        })
    }
}

/// Checks `record` against `rows`, as a [`TrackError`] naming the field.
fn check_rows<T>(rows: &'static [Real<T>], record: &T) -> Result<(), TrackError> {
    match first_out_of_range(rows, record) {
        None => Ok(()),
        Some((row, value)) => Err(TrackError {
            field: row.field(),
            value,
            allowed: row.allowed(),
        }),
    }
}

/// A length along the track.
pub const LENGTH: Range = Range::non_negative("a length along the track");

/// The declaration of the circular curve (the FMU's `track.radius`, `track.superelevation`,
/// `track.rail_centre_distance`).
pub const CURVE_PARAMETERS: &[Real<CurveGeometry>] = &[
    real!(
        CurveGeometry,
        "track.radius",
        Metre,
        Range::finite("either sign; |R| >= 100 m is checked with the kind of track"),
        "R: signed curve radius, + = curve to the right, |R| >= 100 m (kinds circular, transition)",
        radius
    ),
    real!(
        CurveGeometry,
        "track.superelevation",
        Metre,
        Range::between(
            -MAX_SUPERELEVATION,
            MAX_SUPERELEVATION,
            "a railway's superelevation"
        ),
        "h: height of the outer rail above the inner rail",
        superelevation
    ),
    real!(
        CurveGeometry,
        "track.rail_centre_distance",
        Metre,
        Range::between(
            MIN_RAIL_CENTRE_DISTANCE,
            MAX_RAIL_CENTRE_DISTANCE,
            "the rail centres of a railway gauge (narrow to broad)"
        ),
        "2 d0: distance between the rail centres over which the superelevation is measured",
        rail_centre_distance
    ),
];

/// The declaration of the lengths of a curve's layout (the FMU's `track.lead_in`,
/// `track.entry_transition`, `track.exit_transition`; the curve's own length, optional in a
/// layout, is the FMU's `track.curve_length`).
pub const LAYOUT_PARAMETERS: &[Real<CurveLayout>] = &[
    real!(
        CurveLayout,
        "track.lead_in",
        Metre,
        LENGTH,
        "straight from s = 0 to the entry transition (kind transition)",
        lead_in
    ),
    real!(
        CurveLayout,
        "track.entry_transition",
        Metre,
        LENGTH,
        "length of the entry transition (kind transition)",
        entry_transition
    ),
    real!(
        CurveLayout,
        "track.exit_transition",
        Metre,
        LENGTH,
        "length of the exit transition (kind transition, track.curve_continues false)",
        exit_transition
    ),
];

fn default_rail_centre_distance() -> f64 {
    DEFAULT_RAIL_CENTRE_DISTANCE
}

/// The full circular curve: signed radius, superelevation and cant base.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveGeometry {
    /// Signed radius R of the circular curve (m): positive = curve to the right.
    pub radius: f64,
    /// Superelevation h: height of the outer rail above the inner rail (m). The paper uses
    /// R = 6000 m, h = 0.06 m (§4).
    pub superelevation: f64,
    /// Distance between the rail centres `2 d0` over which the superelevation is measured (m).
    #[serde(default = "default_rail_centre_distance")]
    pub rail_centre_distance: f64,
}

impl CurveGeometry {
    /// A validated curve with the default cant base [`DEFAULT_RAIL_CENTRE_DISTANCE`].
    pub fn new(radius: f64, superelevation: f64) -> Result<Self, TrackError> {
        let curve = Self {
            radius,
            superelevation,
            rail_centre_distance: DEFAULT_RAIL_CENTRE_DISTANCE,
        };
        curve.validate()?;
        Ok(curve)
    }

    /// Checks `|radius| ≥` [`MIN_CURVE_RADIUS`] and the ranges of [`CURVE_PARAMETERS`].
    pub fn validate(&self) -> Result<(), TrackError> {
        check(
            "radius",
            self.radius,
            self.radius.is_finite() && self.radius.abs() >= MIN_CURVE_RADIUS,
            || {
                format!(
                    "a finite radius with |radius| ≥ {MIN_CURVE_RADIUS} m (positive = curve to the \
                     right, negative = to the left); use a straight track for zero curvature"
                )
            },
        )?;
        check_rows(CURVE_PARAMETERS, self)
    }

    /// Signed curvature 1/R of the circular curve (1/m).
    pub fn curvature(&self) -> f64 {
        1.0 / self.radius
    }

    /// Superelevation with the sign of the cant angle: height of the LEFT rail above the right
    /// rail (m).
    pub fn signed_superelevation(&self) -> f64 {
        if self.radius < 0.0 {
            -self.superelevation
        } else {
            self.superelevation
        }
    }

    /// Signed cant angle of the circular curve, `φ_ra = asin(h / (2 d0))` with the sign of the
    /// curvature (rad; positive raises the left rail).
    pub fn cant_angle(&self) -> f64 {
        (self.signed_superelevation() / self.rail_centre_distance).asin()
    }

    /// Balance (equilibrium) speed of the curve (m/s): the speed at which the resultant of
    /// gravity and the centrifugal acceleration is normal to the canted track plane,
    /// `v²/R · cos φ = g · sin φ`, i.e. `v = sqrt(g |R| tan φ)` with `φ = asin(h/(2 d0))`.
    /// The common engineering form `sqrt(g |R| h/(2 d0))` (sin instead of tan) differs by less
    /// than 0.5 % for `|h| ≤ 0.2 m` (0.02 % for the paper's curve, both ≈ 175 km/h).
    /// Returns `None` when the superelevation is negative (no speed balances the curve).
    pub fn balance_speed(&self, gravity: f64) -> Option<f64> {
        if self.superelevation < 0.0 {
            return None;
        }
        let cant = (self.superelevation / self.rail_centre_distance).asin();
        Some((gravity * self.radius.abs() * cant.tan()).sqrt())
    }

    /// Cant deficiency at `speed` (m): the additional superelevation that would balance the
    /// curve, `I = 2 d0 · v² / (g |R|) − h` (EN 13803-1 definition, with the cant base `2 d0`
    /// instead of its nominal 1.500 m). Positive = cant deficiency (under-balance), negative =
    /// cant excess.
    pub fn cant_deficiency(&self, speed: f64, gravity: f64) -> f64 {
        self.rail_centre_distance * speed * speed / (gravity * self.radius.abs())
            - self.superelevation
    }

    /// Uncompensated lateral acceleration in the canted track plane at `speed` (m/s²),
    /// `a_q = v²/|R| · cos φ − g · sin φ` with `φ = asin(h/(2 d0))`; positive = towards the
    /// outside of the curve. Zero at [`CurveGeometry::balance_speed`].
    pub fn uncompensated_lateral_acceleration(&self, speed: f64, gravity: f64) -> f64 {
        let cant = (self.superelevation / self.rail_centre_distance).asin();
        speed * speed / self.radius.abs() * cant.cos() - gravity * cant.sin()
    }
}

/// Shape of the curvature and cant ramp along a transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TransitionShape {
    /// Clothoid with a linear cant ramp: curvature and superelevation change linearly with s.
    /// Their slopes jump at both ends; the resulting impulses of `d²φ_ra/ds²` (and of `dκ/ds`)
    /// at the ends are not represented (the second derivative is the smooth part only).
    #[default]
    Linear,
    /// Bloss transition: fraction `3ξ² − 2ξ³` of the full curvature and cant at `ξ = (s − s0)/L`.
    /// Slopes are continuous (zero at both ends), so `d²φ_ra/ds²` only has finite jumps.
    Bloss,
}

impl TransitionShape {
    /// Fraction of the full curve reached at `xi` ∈ [0, 1], its first and second derivatives
    /// with respect to `xi`, and its integral from 0 to `xi`.
    fn sample(self, xi: f64) -> (f64, f64, f64, f64) {
        match self {
            Self::Linear => (xi, 1.0, 0.0, 0.5 * xi * xi),
            Self::Bloss => {
                let xi2 = xi * xi;
                (
                    xi2 * (3.0 - 2.0 * xi),
                    6.0 * xi * (1.0 - xi),
                    6.0 - 12.0 * xi,
                    xi2 * xi * (1.0 - 0.5 * xi),
                )
            }
        }
    }
}

/// A curve entered from a straight: lead-in straight, entry transition, circular curve and,
/// optionally, an exit transition back to straight track. Positions are measured from s = 0 at
/// the start of the lead-in; the track is straight for all s < 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveLayout {
    /// The full circular curve.
    pub curve: CurveGeometry,
    /// Length of the straight between s = 0 and the start of the entry transition (m).
    #[serde(default)]
    pub lead_in: f64,
    /// Length of the entry transition L_t (m); 0 gives an abrupt change of curvature and cant.
    pub entry_transition: f64,
    /// Length of the circular curve (m); `None` = the curve continues indefinitely.
    #[serde(default)]
    pub curve_length: Option<f64>,
    /// Length of the exit transition (m), used only when `curve_length` is given; the track is
    /// straight after it.
    #[serde(default)]
    pub exit_transition: f64,
    /// Ramp shape of both transitions.
    #[serde(default)]
    pub shape: TransitionShape,
}

/// Fraction of the full curve at a position: value, first and second derivative with respect
/// to s, and integral from s = −∞.
#[derive(Debug, Clone, Copy)]
struct RampSample {
    fraction: f64,
    slope: f64,
    bend: f64,
    integral: f64,
}

impl CurveLayout {
    /// Checks the curve, the lengths of [`LAYOUT_PARAMETERS`] and the curve's length against
    /// [`LENGTH`].
    pub fn validate(&self) -> Result<(), TrackError> {
        self.curve.validate()?;
        check_rows(LAYOUT_PARAMETERS, self)?;
        match self.curve_length {
            Some(length) => check("curve_length", length, LENGTH.admits(length), || {
                format!("{LENGTH} m ({})", LENGTH.reason)
            }),
            None => Ok(()),
        }
    }

    fn ramp(&self, s: f64) -> RampSample {
        let entry_start = self.lead_in;
        let entry_length = self.entry_transition;
        let curve_start = entry_start + entry_length;
        if s < entry_start {
            return RampSample {
                fraction: 0.0,
                slope: 0.0,
                bend: 0.0,
                integral: 0.0,
            };
        }
        if s < curve_start {
            let xi = (s - entry_start) / entry_length;
            let (f, df, d2f, int_f) = self.shape.sample(xi);
            return RampSample {
                fraction: f,
                slope: df / entry_length,
                bend: d2f / (entry_length * entry_length),
                integral: entry_length * int_f,
            };
        }
        // Both shapes reach half the full curve's heading change over a transition.
        let integral_at_curve_start = 0.5 * entry_length;
        let exit_start = match self.curve_length {
            Some(length) => curve_start + length,
            None => f64::INFINITY,
        };
        if s < exit_start {
            return RampSample {
                fraction: 1.0,
                slope: 0.0,
                bend: 0.0,
                integral: integral_at_curve_start + (s - curve_start),
            };
        }
        let integral_at_exit_start = integral_at_curve_start + (exit_start - curve_start);
        let exit_length = self.exit_transition;
        if s < exit_start + exit_length {
            let eta = (s - exit_start) / exit_length;
            let (f, df, d2f, int_f) = self.shape.sample(eta);
            return RampSample {
                fraction: 1.0 - f,
                slope: -df / exit_length,
                bend: -d2f / (exit_length * exit_length),
                integral: integral_at_exit_start + exit_length * (eta - int_f),
            };
        }
        RampSample {
            fraction: 0.0,
            slope: 0.0,
            bend: 0.0,
            integral: integral_at_exit_start + 0.5 * exit_length,
        }
    }
}

/// Track geometry along the arc length.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Track {
    /// Straight, level track everywhere.
    #[default]
    Straight,
    /// The same circular curve everywhere (steady curving analysis, paper §4).
    Circular(CurveGeometry),
    /// Lead-in straight, transitions and a circular curve (curve negotiation).
    Transition(CurveLayout),
}

/// Track quantities at one body's longitudinal position, with time rates at the running speed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrackPoint {
    /// Signed curvature 1/R (1/m), positive = curve to the right.
    pub curvature: f64,
    /// Time rate of the curvature `d(1/R)/dt = v · dκ/ds` (1/(m·s)), as in the
    /// `I v d/dt(1/R)` terms of A2, A6 and A11.
    pub curvature_rate: f64,
    /// Cant angle φ_ra (rad), positive raises the left rail.
    pub cant: f64,
    /// `dφ_ra/dt = v · dφ_ra/ds` (rad/s).
    pub cant_rate: f64,
    /// `d²φ_ra/dt² = v' · dφ_ra/ds + v² · d²φ_ra/ds²` (rad/s²), as in the `m R0 φ̈_ra` terms.
    pub cant_accel: f64,
}

/// Track quantities at all bodies of the two-bogie vehicle (car body at s, frames at s ± l_c,
/// wheelsets at s ± l_c ± l_t, index 0 = front), with the curve-induced relative yaw angles.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleTrackPoints {
    /// At the car-body centre s (`1/R_c`, `φ_rac`).
    pub car_body: TrackPoint,
    /// At the frame centres s + l_c (front, frame 1) and s − l_c (rear, frame 2).
    pub frames: [TrackPoint; 2],
    /// At the wheelsets s + l_c + l_t, s + l_c − l_t, s − l_c + l_t, s − l_c − l_t (1 … 4).
    pub wheelsets: [TrackPoint; 4],
    /// `(−1)^i Φ_ai` of A2 (rad): yaw of the track tangent at wheelset i minus that at its frame.
    pub wheelset_yaw_offsets: [f64; 4],
    /// `(−1)^i Φ_si` of A6 and A14 (rad): yaw of the track tangent at frame i minus that at the
    /// car body.
    pub frame_yaw_offsets: [f64; 2],
}

impl Track {
    /// Straight, level track.
    pub fn straight() -> Self {
        Self::Straight
    }

    /// The circular curve of signed radius `radius` (m, positive = right) and superelevation
    /// `superelevation` (m, outer above inner rail) everywhere.
    pub fn circular(radius: f64, superelevation: f64) -> Result<Self, TrackError> {
        Ok(Self::Circular(CurveGeometry::new(radius, superelevation)?))
    }

    /// A straight of length `lead_in` from s = 0, then a linear (clothoid) entry transition of
    /// length `entry_transition` into the circular curve, which continues indefinitely.
    pub fn with_entry(
        lead_in: f64,
        entry_transition: f64,
        radius: f64,
        superelevation: f64,
    ) -> Result<Self, TrackError> {
        let layout = CurveLayout {
            curve: CurveGeometry::new(radius, superelevation)?,
            lead_in,
            entry_transition,
            curve_length: None,
            exit_transition: 0.0,
            shape: TransitionShape::Linear,
        };
        layout.validate()?;
        Ok(Self::Transition(layout))
    }

    /// A validated general layout.
    pub fn with_layout(layout: CurveLayout) -> Result<Self, TrackError> {
        layout.validate()?;
        Ok(Self::Transition(layout))
    }

    /// Checks all parameters (see [`CurveGeometry::validate`], [`CurveLayout::validate`]).
    pub fn validate(&self) -> Result<(), TrackError> {
        match self {
            Self::Straight => Ok(()),
            Self::Circular(curve) => curve.validate(),
            Self::Transition(layout) => layout.validate(),
        }
    }

    /// The full circular curve, `None` for straight track.
    pub fn curve_geometry(&self) -> Option<&CurveGeometry> {
        match self {
            Self::Straight => None,
            Self::Circular(curve) => Some(curve),
            Self::Transition(layout) => Some(&layout.curve),
        }
    }

    /// Signed curvature κ(s) (1/m).
    pub fn curvature(&self, s: f64) -> f64 {
        self.point(s, 0.0, 0.0).curvature
    }

    /// Cant angle φ_ra(s) (rad).
    pub fn cant(&self, s: f64) -> f64 {
        self.point(s, 0.0, 0.0).cant
    }

    /// Heading θ(s) = ∫₀ˢ κ ds (rad): the angle through which the track tangent has turned to
    /// the right since s = 0. On a circle of radius R it is s/R.
    #[inline(always)]
    pub fn heading(&self, s: f64) -> f64 {
        match self {
            Self::Straight => 0.0,
            Self::Circular(curve) => s * curve.curvature(),
            Self::Transition(layout) => layout.ramp(s).integral * layout.curve.curvature(),
        }
    }

    /// Change of heading from `s_from` to `s_to`, `θ(s_to) − θ(s_from)` (rad); l/R on a circle
    /// for `s_to − s_from = l`.
    pub fn heading_change(&self, s_from: f64, s_to: f64) -> f64 {
        self.heading(s_to) - self.heading(s_from)
    }

    /// Yaw angle (about +z) of the track tangent at `s_body` minus that at `s_reference` (rad),
    /// `θ(s_reference) − θ(s_body)`. This is the paper's `(−1)^i Φ` of A2, A6 and A14: with the
    /// body ahead of its reference (odd i) on a right-hand circle it is `−l/R`, behind (even i)
    /// `+l/R`, so `Φ_ai = l_t/R` and `Φ_si = l_c/R`. Adding it to `ψ_body − ψ_reference` (both
    /// measured from the local track tangent) gives the yaw deflection of the connecting
    /// suspension.
    pub fn relative_tangent_yaw(&self, s_body: f64, s_reference: f64) -> f64 {
        self.heading(s_reference) - self.heading(s_body)
    }

    /// Curvature, cant and their time rates at `s` for a body moving at `speed` (m/s) with
    /// acceleration `acceleration` (m/s²). Curvature and cant are evaluated on half-open
    /// segments, so at a segment boundary the derivatives are those of the segment ahead.
    pub fn point(&self, s: f64, speed: f64, acceleration: f64) -> TrackPoint {
        match self {
            Self::Straight => TrackPoint::default(),
            Self::Circular(curve) => TrackPoint {
                curvature: curve.curvature(),
                cant: curve.cant_angle(),
                ..TrackPoint::default()
            },
            Self::Transition(layout) => {
                let ramp = layout.ramp(s);
                let curve = &layout.curve;
                let full_curvature = curve.curvature();
                // Sine of the cant angle, x = h(s) / (2 d0), and its derivatives in s.
                let sine_full = curve.signed_superelevation() / curve.rail_centre_distance;
                let x = sine_full * ramp.fraction;
                let dx = sine_full * ramp.slope;
                let d2x = sine_full * ramp.bend;
                let cos_cant = (1.0 - x * x).sqrt();
                let dcant = dx / cos_cant;
                let d2cant = d2x / cos_cant + dx * dx * x / (cos_cant * cos_cant * cos_cant);
                TrackPoint {
                    curvature: full_curvature * ramp.fraction,
                    curvature_rate: speed * full_curvature * ramp.slope,
                    cant: x.asin(),
                    cant_rate: speed * dcant,
                    cant_accel: acceleration * dcant + speed * speed * d2cant,
                }
            }
        }
    }

    /// [`Track::point`] at every body of the vehicle with its car-body centre at `s`, and the
    /// relative tangent yaw angles `(−1)^i Φ_ai`, `(−1)^i Φ_si` (see
    /// [`Track::relative_tangent_yaw`]). `secondary_half_length` is l_c (8.75 m in the paper),
    /// `primary_half_length` is l_t (0.75 m).
    pub fn vehicle_points(
        &self,
        s: f64,
        speed: f64,
        acceleration: f64,
        secondary_half_length: f64,
        primary_half_length: f64,
    ) -> VehicleTrackPoints {
        let frame_positions = [s + secondary_half_length, s - secondary_half_length];
        let wheelset_positions = [
            frame_positions[0] + primary_half_length,
            frame_positions[0] - primary_half_length,
            frame_positions[1] + primary_half_length,
            frame_positions[1] - primary_half_length,
        ];
        let at = |position: f64| self.point(position, speed, acceleration);
        VehicleTrackPoints {
            car_body: at(s),
            frames: frame_positions.map(at),
            wheelsets: wheelset_positions.map(at),
            wheelset_yaw_offsets: [
                self.relative_tangent_yaw(wheelset_positions[0], frame_positions[0]),
                self.relative_tangent_yaw(wheelset_positions[1], frame_positions[0]),
                self.relative_tangent_yaw(wheelset_positions[2], frame_positions[1]),
                self.relative_tangent_yaw(wheelset_positions[3], frame_positions[1]),
            ],
            frame_yaw_offsets: frame_positions.map(|frame| self.relative_tangent_yaw(frame, s)),
        }
    }
}
