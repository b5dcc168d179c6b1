//! Steady aerodynamic loads on the car body: paper Eq. (11) with the coefficient sets of §4.1 and
//! Table 2, and a continuous crosswind model interpolated in the yaw angle of the relative wind.
//!
//! Eq. (11): `F = ½ ρ A C (v² + U²)` for the side force and the lift, `M = ½ ρ A L C (v² + U²)`
//! for the roll, pitch and yaw moments, with v the train speed (the reverse air flow) and U the
//! crosswind speed perpendicular to the track (signed: positive = centrifugal = towards +y).
//!
//! Loads are returned in the car-body frame of the project (x forward, y left, z up), about the
//! car-body centre of gravity, i.e. as the right-hand sides `F_y_wind`, `F_z_wind`, `M_x_wind`,
//! `M_y_wind`, `M_z_wind` of A8–A12. How the tabulated coefficients map onto these axes is set
//! by [`MomentSignConvention`]; the choices and their sources are in `docs/track-and-aero.md`.

use crate::parameter_table::{first_out_of_range, real, Range, Real};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Air density of the ICAO/ISO standard atmosphere at sea level, 15 °C (kg/m³).
pub const ISA_SEA_LEVEL_AIR_DENSITY: f64 = 1.225;

/// Reference area for train aerodynamic coefficients fixed by EN 14067-6 (m²).
pub const EN14067_REFERENCE_AREA: f64 = 10.0;

/// Reference length for train aerodynamic moment coefficients fixed by EN 14067-6 (m).
pub const EN14067_REFERENCE_LENGTH: f64 = 3.0;

/// Train speed assumed for the CFD of Table 2 when converting its crosswind speeds into yaw
/// angles (m/s): 300 km/h, the speed the paper quotes in §2.3 and near the critical speeds it
/// studies (its Figs. 7, 9 and 10 are at 280–290 km/h).
pub const DEFAULT_REFERENCE_TRAIN_SPEED: f64 = 300.0 / 3.6;

/// Largest allowed magnitude of an aerodynamic coefficient (dimensionless).
pub const MAX_COEFFICIENT_MAGNITUDE: f64 = 10.0;

/// Largest allowed crosswind speed of a table node (m/s), beyond hurricane force.
pub const MAX_TABLE_CROSSWIND_SPEED: f64 = 100.0;

/// An invalid aerodynamic parameter: which field, its value and the allowed range.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroError {
    /// Path of the offending parameter, as spelled in the parameter file.
    pub field: String,
    /// The rejected value.
    pub value: f64,
    /// Human-readable description of the allowed values.
    pub allowed: String,
}

impl fmt::Display for AeroError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid aerodynamic parameter `{}` = {}: allowed {}",
            self.field, self.value, self.allowed
        )
    }
}

impl std::error::Error for AeroError {}

fn check(
    field: impl FnOnce() -> String,
    value: f64,
    valid: bool,
    allowed: impl FnOnce() -> String,
) -> Result<(), AeroError> {
    if valid && !value.is_nan() {
        Ok(())
    } else {
        Err(AeroError {
            field: field(),
            value,
            allowed: allowed(),
        })
    }
}

/// Dimensionless aerodynamic coefficients of Eq. (11), in the sign convention of Table 2:
/// `side` (C_C) positive pushes the car towards +y (the outer rail of a right-hand curve),
/// `lift` (C_L) positive is upwards and unloads the wheels, `pitch` (C_My) is about +y; the
/// meaning of the `roll` (C_Mx) and `yaw` (C_Mz) signs is set by [`MomentSignConvention`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AeroCoefficients {
    /// Lift coefficient C_L.
    pub lift: f64,
    /// Lateral (side) force coefficient C_C.
    pub side: f64,
    /// Roll moment coefficient C_Mx.
    pub roll: f64,
    /// Pitch moment coefficient C_My.
    pub pitch: f64,
    /// Yaw moment coefficient C_Mz.
    pub yaw: f64,
}

/// Table 2, centrifugal crosswind, v_f = +10.7 m/s.
pub const TABLE2_CENTRIFUGAL_10_7: AeroCoefficients = AeroCoefficients {
    lift: -0.02797,
    side: 0.33856,
    roll: 0.04379,
    pitch: -0.058333,
    yaw: -0.75349,
};

/// Table 2, centrifugal crosswind, v_f = +5.4 m/s.
pub const TABLE2_CENTRIFUGAL_5_4: AeroCoefficients = AeroCoefficients {
    lift: -0.10082,
    side: 0.1358,
    roll: 0.01717,
    pitch: -0.24503,
    yaw: -0.74366,
};

/// Table 2, centripetal crosswind, v_f = −5.4 m/s.
pub const TABLE2_CENTRIPETAL_5_4: AeroCoefficients = AeroCoefficients {
    lift: -0.10082,
    side: -0.1358,
    roll: -0.01717,
    pitch: -0.24503,
    yaw: 0.74366,
};

/// Table 2, centripetal crosswind, v_f = −10.7 m/s.
pub const TABLE2_CENTRIPETAL_10_7: AeroCoefficients = AeroCoefficients {
    lift: -0.02797,
    side: -0.33856,
    roll: -0.04379,
    pitch: -0.058333,
    yaw: 0.75349,
};

impl AeroCoefficients {
    /// All coefficients zero.
    pub const ZERO: Self = Self {
        lift: 0.0,
        side: 0.0,
        roll: 0.0,
        pitch: 0.0,
        yaw: 0.0,
    };

    /// Only a lift coefficient (the §4.1 cases).
    pub const fn lift_only(lift: f64) -> Self {
        Self { lift, ..Self::ZERO }
    }

    /// The coefficients for the mirror-image wind (U → −U): side, roll and yaw change sign,
    /// lift and pitch do not (the relation of the centrifugal and centripetal rows of Table 2).
    pub fn mirrored(&self) -> Self {
        Self {
            lift: self.lift,
            side: -self.side,
            roll: -self.roll,
            pitch: self.pitch,
            yaw: -self.yaw,
        }
    }

    /// Checks that every coefficient is finite with magnitude ≤ [`MAX_COEFFICIENT_MAGNITUDE`].
    pub fn validate(&self) -> Result<(), AeroError> {
        self.validate_in("")
    }

    fn validate_in(&self, prefix: &str) -> Result<(), AeroError> {
        for row in AERO_COEFFICIENT_PARAMETERS {
            check_coefficient(|| format!("{prefix}{}", row.field()), (row.get)(self))?;
        }
        Ok(())
    }

    fn to_array(self) -> [f64; 5] {
        [self.lift, self.side, self.roll, self.pitch, self.yaw]
    }

    fn from_array(values: [f64; 5]) -> Self {
        let [lift, side, roll, pitch, yaw] = values;
        Self {
            lift,
            side,
            roll,
            pitch,
            yaw,
        }
    }
}

fn check_coefficient(field: impl FnOnce() -> String, value: f64) -> Result<(), AeroError> {
    check(field, value, COEFFICIENT.admits(value), || {
        format!("{COEFFICIENT} ({})", COEFFICIENT.reason)
    })
}

/// An aerodynamic coefficient.
const COEFFICIENT: Range = Range::between(
    -MAX_COEFFICIENT_MAGNITUDE,
    MAX_COEFFICIENT_MAGNITUDE,
    "an aerodynamic coefficient of a railway vehicle",
);

/// The declaration of the constant coefficients (the FMU's `aero.coefficients.*`); every
/// coefficient of the crosswind table is checked against the same range.
pub const AERO_COEFFICIENT_PARAMETERS: &[Real<AeroCoefficients>] = &[
    real!(
        AeroCoefficients,
        "aero.coefficients.lift",
        One,
        COEFFICIENT,
        "C_L: lift coefficient, + = upwards (aero.case custom)",
        lift
    ),
    real!(
        AeroCoefficients,
        "aero.coefficients.side",
        One,
        COEFFICIENT,
        "C_C: side force coefficient, + = towards +y (aero.case custom)",
        side
    ),
    real!(
        AeroCoefficients,
        "aero.coefficients.roll",
        One,
        COEFFICIENT,
        "C_Mx: roll moment coefficient (aero.case custom; sign per aero.moment_signs)",
        roll
    ),
    real!(
        AeroCoefficients,
        "aero.coefficients.pitch",
        One,
        COEFFICIENT,
        "C_My: pitch moment coefficient (aero.case custom)",
        pitch
    ),
    real!(
        AeroCoefficients,
        "aero.coefficients.yaw",
        One,
        COEFFICIENT,
        "C_Mz: yaw moment coefficient (aero.case custom; sign per aero.moment_signs)",
        yaw
    ),
];

/// The declaration of the reference quantities of Eq. (11) (the FMU's `aero.air_density`,
/// `aero.reference_area`, `aero.reference_length`; `aero.parameters.*` in a parameter file).
pub const AERO_PARAMETERS: &[Real<AeroParameters>] = &[
    real!(
        AeroParameters,
        "aero.air_density",
        KilogramPerCubicMetre,
        Range::between(0.1, 2.0, "air from high altitude to cold sea level"),
        "rho: air density (Eq. (11))",
        air_density
    ),
    real!(
        AeroParameters,
        "aero.reference_area",
        SquareMetre,
        Range::positive_up_to(100.0, "Eq. (11) needs A > 0; a car body's cross-section"),
        "A: reference area of the coefficients (Eq. (11))",
        reference_area
    ),
    real!(
        AeroParameters,
        "aero.reference_length",
        Metre,
        Range::positive_up_to(100.0, "Eq. (11) needs L > 0; a car body's length"),
        "L: reference length of the moment coefficients (Eq. (11))",
        reference_length
    ),
];

/// How the roll and yaw moment coefficients map onto the body axes (x forward, y left, z up).
/// Side force, lift and pitch moment map the same way under both conventions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MomentSignConvention {
    /// Table 2 read physically: a positive C_Mx rolls the car towards +y (the moment of a side
    /// force acting above the centre of gravity, which has the sign of C_C in Table 2), so
    /// `M_x = −½ρAL·C_Mx·(v²+U²)`; a positive C_Mz turns the nose towards −y, so that the
    /// tabulated C_Mz (opposite in sign to C_C) turns the nose of the leading car downwind,
    /// `M_z = −½ρAL·C_Mz·(v²+U²)`. This is a right-handed flow frame with x downstream, y to the
    /// left and z down.
    #[default]
    Table2,
    /// The coefficients are right-handed body-axis components: `M = +½ρAL·C·(v²+U²)` for all
    /// three moments (the literal insertion into A10–A12).
    BodyAxes,
}

/// Air density and the reference area and length of Eq. (11), which the paper does not give.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AeroParameters {
    /// Air density ρ (kg/m³); default [`ISA_SEA_LEVEL_AIR_DENSITY`].
    pub air_density: f64,
    /// Reference area A (m²); default [`EN14067_REFERENCE_AREA`].
    pub reference_area: f64,
    /// Reference length L of the moment coefficients (m); default [`EN14067_REFERENCE_LENGTH`].
    pub reference_length: f64,
    /// Sign convention of the roll and yaw moment coefficients.
    #[serde(default)]
    pub moment_signs: MomentSignConvention,
}

impl Default for AeroParameters {
    fn default() -> Self {
        Self {
            air_density: ISA_SEA_LEVEL_AIR_DENSITY,
            reference_area: EN14067_REFERENCE_AREA,
            reference_length: EN14067_REFERENCE_LENGTH,
            moment_signs: MomentSignConvention::Table2,
        }
    }
}

impl AeroParameters {
    /// Checks ρ, A and L against [`AERO_PARAMETERS`].
    pub fn validate(&self) -> Result<(), AeroError> {
        match first_out_of_range(AERO_PARAMETERS, self) {
            None => Ok(()),
            Some((row, value)) => Err(AeroError {
                field: row.field().to_string(),
                value,
                allowed: row.allowed(),
            }),
        }
    }

    /// Eq. (11) for the given coefficients at train speed `train_speed` and crosswind speed
    /// `crosswind_speed` (m/s), mapped onto the body axes by [`AeroParameters::moment_signs`].
    pub fn loads(
        &self,
        coefficients: &AeroCoefficients,
        train_speed: f64,
        crosswind_speed: f64,
    ) -> AeroLoads {
        let force_scale =
            dynamic_pressure(self.air_density, train_speed, crosswind_speed) * self.reference_area;
        let moment_scale = force_scale * self.reference_length;
        let flipped_moment_sign = match self.moment_signs {
            MomentSignConvention::Table2 => -1.0,
            MomentSignConvention::BodyAxes => 1.0,
        };
        AeroLoads {
            side_force: force_scale * coefficients.side,
            lift_force: force_scale * coefficients.lift,
            roll_moment: flipped_moment_sign * moment_scale * coefficients.roll,
            pitch_moment: moment_scale * coefficients.pitch,
            yaw_moment: flipped_moment_sign * moment_scale * coefficients.yaw,
        }
    }
}

/// Dynamic pressure of the relative wind `½ ρ (v² + U²)` (Pa), Eq. (11), for a crosswind
/// perpendicular to the track.
pub fn dynamic_pressure(air_density: f64, train_speed: f64, crosswind_speed: f64) -> f64 {
    0.5 * air_density * (train_speed * train_speed + crosswind_speed * crosswind_speed)
}

/// Yaw angle of the relative wind `β = atan(U / |v|)` (rad), in (−π/2, π/2]; positive for a
/// centrifugal wind, ±π/2 at standstill in a crosswind, 0 in still air.
pub fn relative_wind_yaw(train_speed: f64, crosswind_speed: f64) -> f64 {
    crosswind_speed.atan2(train_speed.abs())
}

/// Aerodynamic loads on the car body in the body frame (x forward, y left, z up), about its
/// centre of gravity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroLoads {
    /// Lateral force along +y, `F_y_wind` of A8 (N).
    pub side_force: f64,
    /// Vertical force along +z (upwards), `F_z_wind` of A9 (N).
    pub lift_force: f64,
    /// Moment about +x (positive raises the left side), `M_x_wind` of A10 (N·m).
    pub roll_moment: f64,
    /// Moment about +y (positive lowers the nose), `M_y_wind` of A12 (N·m).
    pub pitch_moment: f64,
    /// Moment about +z (positive turns the nose to the left), `M_z_wind` of A11 (N·m).
    pub yaw_moment: f64,
}

/// One node of a crosswind table: the coefficients at a centrifugal crosswind speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrosswindPoint {
    /// Crosswind speed U > 0 of the node (m/s), at the table's reference train speed.
    pub crosswind_speed: f64,
    /// Coefficients at this node.
    pub coefficients: AeroCoefficients,
}

/// Coefficients as a continuous function of the relative-wind yaw angle β = atan(U/|v|).
///
/// Nodes: β = 0 with the still-air lift and pitch (side, roll and yaw are zero there by the
/// mirror symmetry of the car), the given centrifugal points at `β_k = atan(U_k / v_ref)`, and
/// their mirror images at `−β_k` (side, roll, yaw odd in β; lift, pitch even). Between nodes:
/// monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980, with the
/// Fritsch & Butland 1984 node slopes), zero slope at the outermost nodes, and constant values
/// beyond them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrosswindTable {
    /// Train speed v_ref at which the tabulated coefficients were obtained (m/s).
    pub reference_train_speed: f64,
    /// Lift coefficient in still air (β = 0).
    pub still_air_lift: f64,
    /// Pitch moment coefficient in still air (β = 0).
    pub still_air_pitch: f64,
    /// Centrifugal nodes in strictly increasing crosswind speed (at least one).
    pub points: Vec<CrosswindPoint>,
}

impl CrosswindTable {
    /// Table 2 as a continuous model: nodes at U = 5.4 and 10.7 m/s at
    /// [`DEFAULT_REFERENCE_TRAIN_SPEED`] (their centripetal rows are the mirror images), with the
    /// still-air lift and pitch held at their 5.4 m/s values (no extrapolation of the CFD data).
    pub fn paper_table2() -> Self {
        Self {
            reference_train_speed: DEFAULT_REFERENCE_TRAIN_SPEED,
            still_air_lift: TABLE2_CENTRIFUGAL_5_4.lift,
            still_air_pitch: TABLE2_CENTRIFUGAL_5_4.pitch,
            points: vec![
                CrosswindPoint {
                    crosswind_speed: 5.4,
                    coefficients: TABLE2_CENTRIFUGAL_5_4,
                },
                CrosswindPoint {
                    crosswind_speed: 10.7,
                    coefficients: TABLE2_CENTRIFUGAL_10_7,
                },
            ],
        }
    }

    /// Checks v_ref ∈ [1, 150] m/s, the still-air coefficients, at least one node, node speeds
    /// in (0, [`MAX_TABLE_CROSSWIND_SPEED`]] m/s strictly increasing, node coefficients.
    pub fn validate(&self) -> Result<(), AeroError> {
        check(
            || "reference_train_speed".to_string(),
            self.reference_train_speed,
            (1.0..=150.0).contains(&self.reference_train_speed),
            || "a reference train speed in [1, 150] m/s".to_string(),
        )?;
        check_coefficient(|| "still_air_lift".to_string(), self.still_air_lift)?;
        check_coefficient(|| "still_air_pitch".to_string(), self.still_air_pitch)?;
        check(
            || "points".to_string(),
            self.points.len() as f64,
            !self.points.is_empty(),
            || "at least one crosswind point".to_string(),
        )?;
        let mut previous_speed = 0.0;
        for (index, point) in self.points.iter().enumerate() {
            let speed = point.crosswind_speed;
            check(
                || format!("points[{index}].crosswind_speed"),
                speed,
                speed > previous_speed && speed <= MAX_TABLE_CROSSWIND_SPEED,
                || {
                    format!(
                        "a crosswind speed in ({previous_speed}, {MAX_TABLE_CROSSWIND_SPEED}] m/s \
                         (positive = centrifugal, strictly increasing along the table)"
                    )
                },
            )?;
            point
                .coefficients
                .validate_in(&format!("points[{index}].coefficients."))?;
            previous_speed = speed;
        }
        Ok(())
    }

    /// Interpolated coefficients at train speed `train_speed` and crosswind speed
    /// `crosswind_speed` (m/s). At `train_speed = reference_train_speed` and a node's crosswind
    /// speed (or its negative) the node's (mirrored) coefficients are returned exactly.
    pub fn coefficients(&self, train_speed: f64, crosswind_speed: f64) -> AeroCoefficients {
        let yaw = relative_wind_yaw(train_speed, crosswind_speed);
        let magnitude = self.coefficients_at_yaw_magnitude(yaw.abs());
        if yaw < 0.0 {
            magnitude.mirrored()
        } else {
            magnitude
        }
    }

    /// Node j of the half-table on β ≥ 0: j = 0 is still air, j ≥ 1 the j-th point.
    fn node(&self, j: usize) -> (f64, AeroCoefficients) {
        match j.checked_sub(1).and_then(|index| self.points.get(index)) {
            Some(point) => (
                relative_wind_yaw(self.reference_train_speed, point.crosswind_speed),
                point.coefficients,
            ),
            None => (
                0.0,
                AeroCoefficients {
                    lift: self.still_air_lift,
                    pitch: self.still_air_pitch,
                    ..AeroCoefficients::ZERO
                },
            ),
        }
    }

    fn coefficients_at_yaw_magnitude(&self, yaw: f64) -> AeroCoefficients {
        let last = self.points.len();
        let (last_yaw, last_values) = self.node(last);
        if last == 0 || yaw >= last_yaw {
            return last_values;
        }
        // Interval [β_j, β_{j+1}) containing the yaw angle; j + 1 ≤ last since yaw < β_last.
        let mut j = 0;
        let (mut left_yaw, mut left_values) = self.node(0);
        let (mut right_yaw, mut right_values) = self.node(1);
        while yaw >= right_yaw && j + 1 < last {
            j += 1;
            (left_yaw, left_values) = (right_yaw, right_values);
            (right_yaw, right_values) = self.node(j + 1);
        }
        // Left neighbour of node j: below still air it is the mirror image of node 1.
        let (before_yaw, before_values) = if j == 0 {
            (-right_yaw, right_values.mirrored())
        } else {
            self.node(j - 1)
        };
        let after = (j + 1 < last).then(|| self.node(j + 2));

        let width = right_yaw - left_yaw;
        let t = (yaw - left_yaw) / width;
        let left = left_values.to_array();
        let right = right_values.to_array();
        let before = before_values.to_array();
        let after_values = after.map(|(after_yaw, values)| (after_yaw, values.to_array()));
        let mut result = [0.0; 5];
        for (component, value) in result.iter_mut().enumerate() {
            let secant = (right[component] - left[component]) / width;
            let secant_before = (left[component] - before[component]) / (left_yaw - before_yaw);
            let left_slope =
                monotone_node_slope(left_yaw - before_yaw, secant_before, width, secant);
            let right_slope = match after_values {
                Some((after_yaw, after_node)) => monotone_node_slope(
                    width,
                    secant,
                    after_yaw - right_yaw,
                    (after_node[component] - right[component]) / (after_yaw - right_yaw),
                ),
                None => 0.0,
            };
            *value = cubic_hermite(
                t,
                width,
                left[component],
                left_slope,
                right[component],
                right_slope,
            );
        }
        AeroCoefficients::from_array(result)
    }
}

/// Slope at an interior node from the secants of its two intervals (widths `width_before`,
/// `width_after`): zero at a local extremum, else the weighted harmonic mean of
/// Fritsch & Butland (1984), which satisfies the Fritsch–Carlson monotonicity condition.
fn monotone_node_slope(
    width_before: f64,
    secant_before: f64,
    width_after: f64,
    secant_after: f64,
) -> f64 {
    if secant_before * secant_after <= 0.0 {
        return 0.0;
    }
    let weight_before = 2.0 * width_after + width_before;
    let weight_after = width_after + 2.0 * width_before;
    (weight_before + weight_after) / (weight_before / secant_before + weight_after / secant_after)
}

/// Cubic Hermite polynomial on an interval of width `width` at the fraction `t` ∈ [0, 1].
fn cubic_hermite(
    t: f64,
    width: f64,
    left_value: f64,
    left_slope: f64,
    right_value: f64,
    right_slope: f64,
) -> f64 {
    let one_minus_t = 1.0 - t;
    let left_weight = (1.0 + 2.0 * t) * one_minus_t * one_minus_t;
    let left_slope_weight = t * one_minus_t * one_minus_t;
    let right_weight = t * t * (3.0 - 2.0 * t);
    let right_slope_weight = -t * t * one_minus_t;
    left_weight * left_value
        + width * (left_slope_weight * left_slope + right_slope_weight * right_slope)
        + right_weight * right_value
}

/// The aerodynamic model of a run.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum AeroModel {
    /// No aerodynamic loads (paper case "aerodynamic effects not considered").
    #[default]
    None,
    /// Fixed coefficients whatever the wind; U only enters `v² + U²`. This is how the paper
    /// applies each aerodynamic condition over a whole speed sweep.
    Constant(AeroCoefficients),
    /// Coefficients interpolated in the relative-wind yaw angle.
    CrosswindTable(CrosswindTable),
}

impl AeroModel {
    /// Checks the model's coefficients or table.
    pub fn validate(&self) -> Result<(), AeroError> {
        match self {
            Self::None => Ok(()),
            Self::Constant(coefficients) => coefficients.validate(),
            Self::CrosswindTable(table) => table.validate(),
        }
    }

    /// Coefficients at train speed `train_speed` and crosswind speed `crosswind_speed` (m/s).
    pub fn coefficients(&self, train_speed: f64, crosswind_speed: f64) -> AeroCoefficients {
        match self {
            Self::None => AeroCoefficients::ZERO,
            Self::Constant(coefficients) => *coefficients,
            Self::CrosswindTable(table) => table.coefficients(train_speed, crosswind_speed),
        }
    }

    /// Loads of Eq. (11) on the car body at train speed `train_speed` and crosswind speed
    /// `crosswind_speed` (m/s, positive = centrifugal = towards +y). Exactly zero for
    /// [`AeroModel::None`]. Does not allocate.
    pub fn loads(
        &self,
        params: &AeroParameters,
        train_speed: f64,
        crosswind_speed: f64,
    ) -> AeroLoads {
        match self {
            Self::None => AeroLoads::default(),
            _ => params.loads(
                &self.coefficients(train_speed, crosswind_speed),
                train_speed,
                crosswind_speed,
            ),
        }
    }
}

/// The aerodynamic conditions of the paper (§4.1 and §4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PaperAeroCase {
    /// Aerodynamic effects not considered (v_f = 0).
    NoAero,
    /// Lift only, C_L = 0.11563 (§4.1).
    PositiveLift,
    /// Lift only, C_L = −0.12441 (§4.1).
    NegativeLift,
    /// Centrifugal crosswind, v_f = +10.7 m/s (Table 2).
    #[serde(rename = "centrifugal_10_7")]
    CentrifugalHigh,
    /// Centrifugal crosswind, v_f = +5.4 m/s (Table 2).
    #[serde(rename = "centrifugal_5_4")]
    CentrifugalLow,
    /// Centripetal crosswind, v_f = −5.4 m/s (Table 2).
    #[serde(rename = "centripetal_5_4")]
    CentripetalLow,
    /// Centripetal crosswind, v_f = −10.7 m/s (Table 2).
    #[serde(rename = "centripetal_10_7")]
    CentripetalHigh,
}

impl PaperAeroCase {
    /// All cases, in the order of §4.1 and the list of §4.2.
    pub const ALL: [Self; 7] = [
        Self::NoAero,
        Self::PositiveLift,
        Self::NegativeLift,
        Self::CentrifugalHigh,
        Self::CentrifugalLow,
        Self::CentripetalLow,
        Self::CentripetalHigh,
    ];

    /// The crosswind speed v_f of the case (m/s, positive = centrifugal); 0 without wind.
    pub fn crosswind_speed(self) -> f64 {
        match self {
            Self::NoAero | Self::PositiveLift | Self::NegativeLift => 0.0,
            Self::CentrifugalHigh => 10.7,
            Self::CentrifugalLow => 5.4,
            Self::CentripetalLow => -5.4,
            Self::CentripetalHigh => -10.7,
        }
    }

    /// The coefficients of the case as printed in §4.1 and Table 2.
    pub fn coefficients(self) -> AeroCoefficients {
        match self {
            Self::NoAero => AeroCoefficients::ZERO,
            Self::PositiveLift => AeroCoefficients::lift_only(0.11563),
            Self::NegativeLift => AeroCoefficients::lift_only(-0.12441),
            Self::CentrifugalHigh => TABLE2_CENTRIFUGAL_10_7,
            Self::CentrifugalLow => TABLE2_CENTRIFUGAL_5_4,
            Self::CentripetalLow => TABLE2_CENTRIPETAL_5_4,
            Self::CentripetalHigh => TABLE2_CENTRIPETAL_10_7,
        }
    }

    /// The model the paper uses for the case: none, or the case's coefficients held constant.
    pub fn model(self) -> AeroModel {
        match self {
            Self::NoAero => AeroModel::None,
            _ => AeroModel::Constant(self.coefficients()),
        }
    }
}
