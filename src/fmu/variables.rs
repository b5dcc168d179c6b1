//! The variable table of the vehicle FMU and the map from value references to what they read
//! or write.
//!
//! [`LOCATIONS`] lists every variable by where its value lives; a variable's value reference is
//! its index in the list plus one (0 is unused). The rows of `<ModelVariables>` are then
//! grouped by their structured names, see [`variables`]. In list order:
//!
//! | variables | what | source |
//! |---|---|---|
//! | inputs | `vehicle.v`, `wind.v` | this module |
//! | outputs | `y`, `psi`, `y_dot`, `psi_dot` of wheelsets 1–4 | [`STATE_TABLE`] |
//! | locals | every other state (frames, car body, series points, distance) | [`STATE_TABLE`] |
//! | locals | N, Q, P, Q/P and unloading of each wheel | [`WheelQuantity`] |
//! | locals | ΣY and the frame's lateral acceleration of each wheelset | [`WheelsetQuantity`] |
//! | locals | aerodynamic loads on the car body | [`AeroQuantity`] |
//! | parameters | Real, enumeration, Boolean, String | [`super::parameters`] |
//! | parameters | each enumeration again as an Integer (`track.kind_number`) | [`super::parameters`] |
//! | inputs | the rails under each wheel, displacement and rate | [`RailQuantity`] |
//! | outputs | the contact force of each wheel on its rail | [`RailForce`] |
//! | parameters | Integer (`irregularity.seed`) | [`super::parameters`] |
//!
//! [`location`] maps a value reference to its [`Location`] and [`variable`] builds the table row
//! of a location, so the run-time dispatch, the FMU state and `modelDescription.xml` cannot
//! disagree; any change of the list changes the XML and therefore the GUID.

use std::f64::consts::PI;

use super::parameters::{is_tunable, RealParameter, BOOLEAN_PARAMETERS};
use super::parameters::{
    ENUMERATION_PARAMETERS, ENUMERATION_TYPES, INTEGER_PARAMETERS, REAL_PARAMETERS,
    STRING_PARAMETERS,
};
use crate::fmi::model::{
    BaseUnit, EnumerationItem, EnumerationType, StartValue, UnitDefinition, Variable,
};
use crate::fmi::structure::grouped_by_structure;
use crate::vehicle::state::{index, STATE_COUNT, STATE_TABLE};

/// Value reference of the input `vehicle.v`.
pub const SPEED: u32 = 1;
/// Value reference of the input `wind.v`.
pub const WIND: u32 = 2;
/// Value reference of the first output, `wheelset[1].y`; the outputs follow in
/// [`OUTPUT_STATES`] order.
pub const FIRST_OUTPUT: u32 = WIND + 1;
/// Start value of `vehicle.v`: 250 km/h, below the paper's critical speeds (§4).
pub const DEFAULT_SPEED: f64 = 250.0 / 3.6;
/// Smallest running speed accepted, m/s: the creepages divide by the speed.
pub const MIN_SPEED: f64 = 0.1;
/// Largest running speed accepted, m/s (540 km/h).
pub const MAX_SPEED: f64 = 150.0;
/// Largest crosswind speed magnitude accepted, m/s (the limit of the crosswind table nodes).
pub const MAX_CROSSWIND: f64 = crate::aero::MAX_TABLE_CROSSWIND_SPEED;

/// Number of output states: y, ψ and their rates for each of the four wheelsets.
pub const OUTPUT_COUNT: usize = 16;

/// The output states in table order: for wheelset 1, 2, 3, 4 its y, ψ, ẏ, ψ̇.
pub const OUTPUT_STATES: [usize; OUTPUT_COUNT] = output_states();

const fn output_states() -> [usize; OUTPUT_COUNT] {
    let mut out = [0; OUTPUT_COUNT];
    let mut wheelset = 0;
    while wheelset < 4 {
        let y = index::WHEELSET_Y[wheelset];
        let psi = index::WHEELSET_PSI[wheelset];
        out[4 * wheelset] = y;
        out[4 * wheelset + 1] = psi;
        out[4 * wheelset + 2] = index::rate(y);
        out[4 * wheelset + 3] = index::rate(psi);
        wheelset += 1;
    }
    out
}

/// Number of local states.
pub const LOCAL_STATE_COUNT: usize = STATE_COUNT - OUTPUT_COUNT;

/// The states that are not outputs, in state-vector order.
pub const LOCAL_STATES: [usize; LOCAL_STATE_COUNT] = local_states();

const fn local_states() -> [usize; LOCAL_STATE_COUNT] {
    let mut out = [0; LOCAL_STATE_COUNT];
    let mut count = 0;
    let mut state = 0;
    while state < STATE_COUNT {
        let mut is_output = false;
        let mut k = 0;
        while k < OUTPUT_COUNT {
            if OUTPUT_STATES[k] == state {
                is_output = true;
            }
            k += 1;
        }
        if !is_output {
            out[count] = state;
            count += 1;
        }
        state += 1;
    }
    out
}

/// A quantity computed per wheel by [`VehicleModel::diagnostics`](crate::vehicle::model::VehicleModel::diagnostics).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelQuantity {
    /// Normal force N of the contact.
    NormalForce,
    /// Q: lateral force of the wheel on the rail in the track plane, + outwards.
    LateralForce,
    /// P: force of the wheel on the rail normal to the track plane, + downwards.
    VerticalForce,
    /// Derailment quotient Q/P.
    DerailmentQuotient,
    /// Wheel unloading (P0 − P)/P0.
    Unloading,
}

impl WheelQuantity {
    /// All quantities, in table order.
    pub const ALL: [Self; 5] = [
        Self::NormalForce,
        Self::LateralForce,
        Self::VerticalForce,
        Self::DerailmentQuotient,
        Self::Unloading,
    ];

    /// Last part of the variable name, `wheelset[i].left.<suffix>`.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::NormalForce => "normal_force",
            Self::LateralForce => "lateral_force",
            Self::VerticalForce => "vertical_force",
            Self::DerailmentQuotient => "derailment_quotient",
            Self::Unloading => "unloading",
        }
    }

    /// Unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::NormalForce | Self::LateralForce | Self::VerticalForce => "N",
            Self::DerailmentQuotient | Self::Unloading => "1",
        }
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        match self {
            Self::NormalForce => "N: normal force of the wheel-rail contact",
            Self::LateralForce => {
                "Q: lateral force of the wheel on the rail in the track plane, + = outwards (away \
                 from the track centre)"
            }
            Self::VerticalForce => {
                "P: force of the wheel on the rail normal to the track plane, + = downwards"
            }
            Self::DerailmentQuotient => "Q/P: derailment quotient (0 for a lifted wheel)",
            Self::Unloading => {
                "(P0 - P)/P0: wheel unloading against the static wheel load P0; 1 = fully unloaded"
            }
        }
    }
}

/// A quantity computed per wheelset by [`VehicleModel::diagnostics`](crate::vehicle::model::VehicleModel::diagnostics)
/// for the running-stability criteria of EN 14363.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelsetQuantity {
    /// ΣY: the sum of the lateral forces of both wheels on the rails, track frame, + = left.
    GuidingForceSum,
    /// Lateral acceleration of the bogie frame above the wheelset.
    FrameLateralAcceleration,
}

impl WheelsetQuantity {
    /// All quantities, in table order.
    pub const ALL: [Self; 2] = [Self::GuidingForceSum, Self::FrameLateralAcceleration];

    /// Last part of the variable name, `wheelset[i].<suffix>`.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::GuidingForceSum => "sum_of_guiding_forces",
            Self::FrameLateralAcceleration => "frame_lateral_acceleration",
        }
    }

    /// Unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::GuidingForceSum => "N",
            Self::FrameLateralAcceleration => "m/s2",
        }
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        match self {
            Self::GuidingForceSum => {
                "Sum Y: lateral forces of both wheels on the rails in the track frame, + = to the \
                 left (EN 14363 sum of guiding forces)"
            }
            Self::FrameLateralAcceleration => {
                "lateral acceleration of the bogie frame above the wheelset, relative to the track \
                 frame (EN 14363 simplified method)"
            }
        }
    }
}

/// A track input: the rail under one wheel, in the canted track frame, added to the
/// irregularity of the parameters (`docs/model.md` §6a: the rails' geometry under the wheel,
/// whose rate is the rate at which the wheel meets it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RailQuantity {
    /// Lateral displacement, + = to the left (+y), m.
    Lateral,
    /// Vertical displacement, + = up, m.
    Vertical,
    /// Rate of the lateral displacement, m/s.
    LateralRate,
    /// Rate of the vertical displacement, m/s.
    VerticalRate,
}

impl RailQuantity {
    /// All quantities, in table order.
    pub const ALL: [Self; 4] = [
        Self::Lateral,
        Self::Vertical,
        Self::LateralRate,
        Self::VerticalRate,
    ];

    /// Last part of the variable name, `track.wheelset[i].left.<suffix>`.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Lateral => "y",
            Self::Vertical => "z",
            Self::LateralRate => "y_dot",
            Self::VerticalRate => "z_dot",
        }
    }

    /// Unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Lateral | Self::Vertical => "m",
            Self::LateralRate | Self::VerticalRate => "m/s",
        }
    }

    /// Largest magnitude accepted (the range of the contact table is checked in the step).
    pub fn limit(self) -> f64 {
        match self {
            Self::Lateral | Self::Vertical => MAX_RAIL_DISPLACEMENT,
            Self::LateralRate | Self::VerticalRate => MAX_RAIL_RATE,
        }
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        match self {
            Self::Lateral => "lateral displacement of the rail under the wheel, + = to the left",
            Self::Vertical => "vertical displacement of the rail under the wheel, + = up",
            Self::LateralRate => "rate of the rail's lateral displacement under the wheel",
            Self::VerticalRate => "rate of the rail's vertical displacement under the wheel",
        }
    }
}

/// Largest rail displacement a track input may give, m: beyond the contact table (±12 mm by
/// default) for the lateral, far beyond any track deflection for the vertical.
pub const MAX_RAIL_DISPLACEMENT: f64 = 0.05;
/// Largest rail rate a track input may give, m/s: a 50 mm step met within 10 ms.
pub const MAX_RAIL_RATE: f64 = 5.0;

/// A component of the contact force of a wheel on its rail, in the canted track frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RailForce {
    /// Along the track, + = forwards.
    Longitudinal,
    /// Lateral, + = to the left.
    Lateral,
    /// Vertical, + = up (a wheel pressing on its rail gives a negative value).
    Vertical,
}

impl RailForce {
    /// All components, in table order.
    pub const ALL: [Self; 3] = [Self::Longitudinal, Self::Lateral, Self::Vertical];

    /// Last part of the variable name, `track.wheelset[i].left.<suffix>`.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Longitudinal => "force_x",
            Self::Lateral => "force_y",
            Self::Vertical => "force_z",
        }
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        match self {
            Self::Longitudinal => "longitudinal force of the wheel on its rail, + = forwards",
            Self::Lateral => "lateral force of the wheel on its rail, + = to the left",
            Self::Vertical => {
                "vertical force of the wheel on its rail, + = up (negative while the wheel presses \
                 on the rail)"
            }
        }
    }
}

/// A component of the aerodynamic loads on the car body (paper Eq. (11), A8–A12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroQuantity {
    /// Side force along +y.
    SideForce,
    /// Lift along +z.
    LiftForce,
    /// Roll moment about +x.
    RollMoment,
    /// Pitch moment about +y.
    PitchMoment,
    /// Yaw moment about +z.
    YawMoment,
}

impl AeroQuantity {
    /// All components, in table order.
    pub const ALL: [Self; 5] = [
        Self::SideForce,
        Self::LiftForce,
        Self::RollMoment,
        Self::PitchMoment,
        Self::YawMoment,
    ];

    /// Variable name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SideForce => "aero.side_force",
            Self::LiftForce => "aero.lift_force",
            Self::RollMoment => "aero.roll_moment",
            Self::PitchMoment => "aero.pitch_moment",
            Self::YawMoment => "aero.yaw_moment",
        }
    }

    /// Unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::SideForce | Self::LiftForce => "N",
            Self::RollMoment | Self::PitchMoment | Self::YawMoment => "N.m",
        }
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        match self {
            Self::SideForce => "F_y_wind: aerodynamic side force on the car body along +y (A8)",
            Self::LiftForce => "F_z_wind: aerodynamic lift on the car body, + = upwards (A9)",
            Self::RollMoment => {
                "M_x_wind: aerodynamic roll moment about +x, + = left side up (A10)"
            }
            Self::PitchMoment => "M_y_wind: aerodynamic pitch moment about +y, + = nose down (A12)",
            Self::YawMoment => {
                "M_z_wind: aerodynamic yaw moment about +z, + = nose to the left (A11)"
            }
        }
    }
}

/// Left (0) or right (1) wheel, as in the names `wheelset[i].left.*`.
const SIDES: [&str; 2] = ["left", "right"];

const WHEEL_VARIABLE_COUNT: usize = 4 * SIDES.len() * WheelQuantity::ALL.len();

const WHEELSET_VARIABLE_COUNT: usize = 4 * WheelsetQuantity::ALL.len();

const RAIL_INPUT_COUNT: usize = 4 * SIDES.len() * RailQuantity::ALL.len();

const RAIL_FORCE_COUNT: usize = 4 * SIDES.len() * RailForce::ALL.len();

/// What a value reference stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Location {
    /// The input `vehicle.v`.
    Speed,
    /// The input `wind.v`.
    Wind,
    /// A state: index into the state vector, and whether it is an output.
    State {
        /// Index into [`STATE_TABLE`].
        index: usize,
        /// Output (wheelset y, ψ and rates) or local.
        output: bool,
    },
    /// A per-wheel diagnostic.
    Wheel {
        /// Wheelset 0–3.
        wheelset: usize,
        /// 0 left, 1 right.
        side: usize,
        /// The quantity.
        quantity: WheelQuantity,
    },
    /// A per-wheelset diagnostic.
    Wheelset {
        /// Wheelset 0–3.
        wheelset: usize,
        /// The quantity.
        quantity: WheelsetQuantity,
    },
    /// An aerodynamic load.
    Aero(AeroQuantity),
    /// [`REAL_PARAMETERS`]`[k]`.
    Real(usize),
    /// [`ENUMERATION_PARAMETERS`]`[k]`.
    Enumeration(usize),
    /// [`BOOLEAN_PARAMETERS`]`[k]`.
    Boolean(usize),
    /// [`STRING_PARAMETERS`]`[k]`.
    String(usize),
    /// [`INTEGER_PARAMETERS`]`[k]`.
    Integer(usize),
    /// [`ENUMERATION_PARAMETERS`]`[k]` as an Integer: its item value, for importers that skip
    /// Enumeration variables (libcosim of the Open Simulation Platform).
    EnumerationNumber(usize),
    /// A track input.
    Rail {
        /// Wheelset 0–3.
        wheelset: usize,
        /// 0 left, 1 right.
        side: usize,
        /// The quantity.
        quantity: RailQuantity,
    },
    /// A contact force on a rail (output).
    RailForce {
        /// Wheelset 0–3.
        wheelset: usize,
        /// 0 left, 1 right.
        side: usize,
        /// The component.
        component: RailForce,
    },
}

/// Suffix of the Integer twin of an enumeration parameter: `track.kind` → `track.kind_number`.
pub const ENUMERATION_NUMBER_SUFFIX: &str = "_number";

/// Number of variables (the largest value reference).
pub const VARIABLE_COUNT: usize = 2
    + STATE_COUNT
    + WHEEL_VARIABLE_COUNT
    + WHEELSET_VARIABLE_COUNT
    + AeroQuantity::ALL.len()
    + REAL_PARAMETERS.len()
    + 2 * ENUMERATION_PARAMETERS.len()
    + BOOLEAN_PARAMETERS.len()
    + STRING_PARAMETERS.len()
    + RAIL_INPUT_COUNT
    + RAIL_FORCE_COUNT
    + INTEGER_PARAMETERS.len();

/// Every variable of the FMU by where its value lives; the value reference of `LOCATIONS[k]`
/// is `k + 1` (value reference 0 is not used, so that a zero-initialised reference of a master
/// names no variable). The order: the inputs, the output states, the local states, the wheel
/// quantities (wheelset by wheelset, left then right), the wheelset quantities, the
/// aerodynamic loads, the Real,
/// enumeration, Boolean and String parameters, the Integer twin of each enumeration, the rail
/// inputs and forces of each wheel, then the Integer parameters.
/// [`FmuState`](super::VehicleFmu) serialisation walks the same list.
pub const LOCATIONS: [Location; VARIABLE_COUNT] = locations();

const fn locations() -> [Location; VARIABLE_COUNT] {
    let mut out = [Location::Speed; VARIABLE_COUNT];
    out[1] = Location::Wind;
    let mut n = 2;
    let mut k = 0;
    while k < OUTPUT_COUNT {
        out[n] = Location::State {
            index: OUTPUT_STATES[k],
            output: true,
        };
        n += 1;
        k += 1;
    }
    k = 0;
    while k < LOCAL_STATE_COUNT {
        out[n] = Location::State {
            index: LOCAL_STATES[k],
            output: false,
        };
        n += 1;
        k += 1;
    }
    let mut wheelset = 0;
    while wheelset < 4 {
        let mut side = 0;
        while side < SIDES.len() {
            k = 0;
            while k < WheelQuantity::ALL.len() {
                out[n] = Location::Wheel {
                    wheelset,
                    side,
                    quantity: WheelQuantity::ALL[k],
                };
                n += 1;
                k += 1;
            }
            side += 1;
        }
        wheelset += 1;
    }
    wheelset = 0;
    while wheelset < 4 {
        k = 0;
        while k < WheelsetQuantity::ALL.len() {
            out[n] = Location::Wheelset {
                wheelset,
                quantity: WheelsetQuantity::ALL[k],
            };
            n += 1;
            k += 1;
        }
        wheelset += 1;
    }
    k = 0;
    while k < AeroQuantity::ALL.len() {
        out[n] = Location::Aero(AeroQuantity::ALL[k]);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < REAL_PARAMETERS.len() {
        out[n] = Location::Real(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < ENUMERATION_PARAMETERS.len() {
        out[n] = Location::Enumeration(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < BOOLEAN_PARAMETERS.len() {
        out[n] = Location::Boolean(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < STRING_PARAMETERS.len() {
        out[n] = Location::String(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < ENUMERATION_PARAMETERS.len() {
        out[n] = Location::EnumerationNumber(k);
        n += 1;
        k += 1;
    }
    let mut wheelset = 0;
    while wheelset < 4 {
        let mut side = 0;
        while side < SIDES.len() {
            k = 0;
            while k < RailQuantity::ALL.len() {
                out[n] = Location::Rail {
                    wheelset,
                    side,
                    quantity: RailQuantity::ALL[k],
                };
                n += 1;
                k += 1;
            }
            k = 0;
            while k < RailForce::ALL.len() {
                out[n] = Location::RailForce {
                    wheelset,
                    side,
                    component: RailForce::ALL[k],
                };
                n += 1;
                k += 1;
            }
            side += 1;
        }
        wheelset += 1;
    }
    k = 0;
    while k < INTEGER_PARAMETERS.len() {
        out[n] = Location::Integer(k);
        n += 1;
        k += 1;
    }
    assert!(n == VARIABLE_COUNT, "every variable has one location");
    out
}

/// Where the value of `value_reference` lives, `None` for one the FMU does not define.
pub fn location(value_reference: u32) -> Option<Location> {
    let index = usize::try_from(value_reference).ok()?.checked_sub(1)?;
    LOCATIONS.get(index).copied()
}

/// The value reference of `location`.
pub(super) fn value_reference_of(location: Location) -> u32 {
    let index = LOCATIONS
        .iter()
        .position(|known| *known == location)
        .expect("every location is in the list");
    u32::try_from(index + 1).expect("fewer than 2³² variables")
}

/// What the contact forces of wheelset `wheelset` depend on directly: the speed (in the
/// creepages) and the rails under both its wheels (in the contact geometry).
fn contact_force_dependencies(wheelset: usize) -> Vec<u32> {
    let mut known = vec![SPEED];
    for side in 0..SIDES.len() {
        for quantity in RailQuantity::ALL {
            known.push(value_reference_of(Location::Rail {
                wheelset,
                side,
                quantity,
            }));
        }
    }
    known
}

fn real_parameter_row(entry: RealParameter, value_reference: u32, start: f64) -> Variable {
    let mut row = Variable::real(entry.name(), value_reference)
        .parameter()
        .start(start)
        .unit(entry.unit().fmi())
        .description(entry.description());
    if is_tunable(entry.name()) {
        row = row.tunable();
    }
    if let Some(min) = entry.min() {
        row = row.min(min);
    }
    if let Some(max) = entry.max() {
        row = row.max(max);
    }
    row
}

/// The table row of `slot` with value reference `value_reference`; parameter start values are
/// those of `defaults`.
pub fn variable(
    location: Location,
    value_reference: u32,
    defaults: &super::parameters::FmuParameters,
) -> Variable {
    match location {
        Location::Speed => Variable::real("vehicle.v", value_reference)
            .input()
            .start(DEFAULT_SPEED)
            .unit("m/s")
            .display_unit("km/h")
            .min(MIN_SPEED)
            .max(MAX_SPEED)
            .nominal(DEFAULT_SPEED)
            .description(
                "V: running speed, held over each communication step, or moving at its derivative \
                 if one is set (fmi2SetRealInputDerivatives, first order; then also dV/dt)",
            ),
        Location::Wind => Variable::real("wind.v", value_reference)
            .input()
            .start(0.0)
            .unit("m/s")
            .min(-MAX_CROSSWIND)
            .max(MAX_CROSSWIND)
            .description(
                "U: crosswind speed perpendicular to the track, + = centrifugal = towards +y \
                 (the outer rail of a right-hand curve), held over each communication step or \
                 moving at its derivative",
            ),
        Location::State { index, output } => {
            let info = &STATE_TABLE[index];
            let row = Variable::real(info.name, value_reference)
                .unit(info.unit)
                .description(info.description);
            if output {
                row.output().depends_on([])
            } else {
                row.local()
            }
        }
        Location::Wheel {
            wheelset,
            side,
            quantity,
        } => Variable::real(
            format!(
                "wheelset[{}].{}.{}",
                wheelset + 1,
                SIDES[side],
                quantity.suffix()
            ),
            value_reference,
        )
        .local()
        .unit(quantity.unit())
        .description(format!(
            "{}; {} wheel of wheelset {}",
            quantity.description(),
            SIDES[side],
            wheelset + 1
        )),
        Location::Wheelset { wheelset, quantity } => {
            let row = Variable::real(
                format!("wheelset[{}].{}", wheelset + 1, quantity.suffix()),
                value_reference,
            )
            .unit(quantity.unit())
            .description(format!(
                "{}; wheelset {}",
                quantity.description(),
                wheelset + 1
            ));
            match quantity {
                WheelsetQuantity::GuidingForceSum => row
                    .output()
                    .depends_on(contact_force_dependencies(wheelset)),
                WheelsetQuantity::FrameLateralAcceleration => row.local(),
            }
        }
        Location::Rail {
            wheelset,
            side,
            quantity,
        } => Variable::real(
            format!(
                "track.wheelset[{}].{}.{}",
                wheelset + 1,
                SIDES[side],
                quantity.suffix()
            ),
            value_reference,
        )
        .input()
        .start(0.0)
        .unit(quantity.unit())
        .min(-quantity.limit())
        .max(quantity.limit())
        .description(format!(
            "{} of wheelset {} ({} wheel), track frame, added to the irregularity; held over \
             each communication step or moving at its derivative",
            quantity.description(),
            wheelset + 1,
            SIDES[side]
        )),
        Location::RailForce {
            wheelset,
            side,
            component,
        } => Variable::real(
            format!(
                "track.wheelset[{}].{}.{}",
                wheelset + 1,
                SIDES[side],
                component.suffix()
            ),
            value_reference,
        )
        .output()
        .depends_on(contact_force_dependencies(wheelset))
        .unit("N")
        .description(format!(
            "{}; {} wheel of wheelset {}, canted track frame",
            component.description(),
            SIDES[side],
            wheelset + 1
        )),
        Location::Aero(quantity) => Variable::real(quantity.name(), value_reference)
            .local()
            .unit(quantity.unit())
            .description(quantity.description()),
        Location::Real(k) => {
            let entry = REAL_PARAMETERS[k];
            real_parameter_row(entry, value_reference, entry.get(defaults))
        }
        Location::Enumeration(k) => {
            let entry = &ENUMERATION_PARAMETERS[k];
            let row = Variable::enumeration(entry.name, value_reference, entry.type_name)
                .parameter()
                .start(StartValue::Integer((entry.get)(defaults)))
                .description(entry.description);
            if is_tunable(entry.name) {
                row.tunable()
            } else {
                row
            }
        }
        Location::EnumerationNumber(k) => {
            let entry = &ENUMERATION_PARAMETERS[k];
            let values = ENUMERATION_TYPES
                .iter()
                .find(|info| info.name == entry.type_name)
                .map(|info| info.items.iter().map(|&(value, _, _)| value));
            let low = values.clone().and_then(Iterator::min).unwrap_or(0);
            let high = values.and_then(Iterator::max).unwrap_or(0);
            let row = Variable::integer(
                format!("{}{ENUMERATION_NUMBER_SUFFIX}", entry.name),
                value_reference,
            )
            .parameter()
            .start(StartValue::Integer((entry.get)(defaults)))
            .min(f64::from(low))
            .max(f64::from(high))
            .description(format!(
                "{} as the Integer item value of {} ({}); the same parameter as {}: setting \
                 either sets both (for importers that skip Enumeration variables, e.g. libcosim)",
                entry.description, entry.type_name, entry.name, entry.name
            ));
            if is_tunable(entry.name) {
                row.tunable()
            } else {
                row
            }
        }
        Location::Boolean(k) => {
            let entry = &BOOLEAN_PARAMETERS[k];
            Variable::boolean(entry.name, value_reference)
                .parameter()
                .start((entry.get)(defaults))
                .description(entry.description)
        }
        Location::String(k) => {
            let entry = &STRING_PARAMETERS[k];
            Variable::string(entry.name, value_reference)
                .parameter()
                .start((entry.get)(defaults).to_string())
                .description(entry.description)
        }
        Location::Integer(k) => {
            let entry = &INTEGER_PARAMETERS[k];
            let (low, high) = entry.range;
            Variable::integer(entry.name, value_reference)
                .parameter()
                .start(StartValue::Integer((entry.get)(defaults)))
                .min(f64::from(low))
                .max(f64::from(high))
                .description(entry.description)
        }
    }
}

/// The whole table, value references 1 … [`VARIABLE_COUNT`], in the order of
/// [`grouped_by_structure`]: every record and array element (`vehicle.…`, `wheelset[2].…`,
/// `wheelset[2].left.…`) is one consecutive run of rows, in the order of its first row in
/// value-reference order.
pub fn variables() -> Vec<Variable> {
    let defaults = super::parameters::FmuParameters::default();
    grouped_by_structure(
        (1..)
            .zip(LOCATIONS)
            .map(|(value_reference, location)| variable(location, value_reference, &defaults))
            .collect(),
    )
}

/// The enumeration types of the parameters.
pub fn enumeration_types() -> Vec<EnumerationType> {
    ENUMERATION_TYPES
        .iter()
        .map(|info| EnumerationType {
            name: info.name.into(),
            description: info.description.into(),
            items: info
                .items
                .iter()
                .map(|&(value, name, description)| EnumerationItem {
                    name: name.into(),
                    value,
                    description: description.into(),
                })
                .collect(),
        })
        .collect()
}

/// Every unit the table uses, with its SI base units and display units.
pub fn units() -> Vec<UnitDefinition> {
    let base = BaseUnit::default();
    let unit = |name: &'static str, base_unit: BaseUnit| UnitDefinition::new(name, base_unit);
    vec![
        unit("1", base),
        unit("m", BaseUnit { m: 1, ..base }).display("mm", 1e3, 0.0),
        unit("rad", BaseUnit { rad: 1, ..base })
            .display("mrad", 1e3, 0.0)
            .display("deg", 180.0 / PI, 0.0),
        unit("s", BaseUnit { s: 1, ..base }).display("ms", 1e3, 0.0),
        unit(
            "m/s",
            BaseUnit {
                m: 1,
                s: -1,
                ..base
            },
        )
        .display("km/h", 3.6, 0.0),
        unit(
            "rad/s",
            BaseUnit {
                rad: 1,
                s: -1,
                ..base
            },
        )
        .display("deg/s", 180.0 / PI, 0.0),
        unit(
            "m/s2",
            BaseUnit {
                m: 1,
                s: -2,
                ..base
            },
        ),
        unit("kg", BaseUnit { kg: 1, ..base }),
        unit(
            "kg.m2",
            BaseUnit {
                kg: 1,
                m: 2,
                ..base
            },
        ),
        unit(
            "kg/m3",
            BaseUnit {
                kg: 1,
                m: -3,
                ..base
            },
        ),
        unit("m2", BaseUnit { m: 2, ..base }),
        unit(
            "N",
            BaseUnit {
                kg: 1,
                m: 1,
                s: -2,
                ..base
            },
        )
        .display("kN", 1e-3, 0.0),
        unit(
            "N.m",
            BaseUnit {
                kg: 1,
                m: 2,
                s: -2,
                ..base
            },
        )
        .display("kN.m", 1e-3, 0.0),
        unit(
            "N/m",
            BaseUnit {
                kg: 1,
                s: -2,
                ..base
            },
        ),
        unit(
            "N.s/m",
            BaseUnit {
                kg: 1,
                s: -1,
                ..base
            },
        ),
        unit(
            "Pa",
            BaseUnit {
                kg: 1,
                m: -1,
                s: -2,
                ..base
            },
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_state_appears_once_and_outputs_are_the_wheelset_coordinates() {
        let mut seen = [0; STATE_COUNT];
        for &state in OUTPUT_STATES.iter().chain(&LOCAL_STATES) {
            seen[state] += 1;
        }
        assert!(seen.iter().all(|&count| count == 1), "{seen:?}");
        for &state in &OUTPUT_STATES {
            let name = STATE_TABLE[state].name;
            assert!(name.starts_with("wheelset["), "{name}");
        }
    }

    #[test]
    fn value_references_are_one_to_the_count_and_nothing_else() {
        assert_eq!(location(0), None);
        assert_eq!(location(VARIABLE_COUNT as u32 + 1), None);
        assert_eq!(location(u32::MAX), None);
        assert_eq!(location(SPEED), Some(Location::Speed));
        assert_eq!(location(WIND), Some(Location::Wind));
        assert_eq!(
            location(FIRST_OUTPUT),
            Some(Location::State {
                index: index::WHEELSET_Y[0],
                output: true
            })
        );
        let table = variables();
        assert_eq!(table.len(), VARIABLE_COUNT);
        let mut references: Vec<u32> = table.iter().map(|row| row.value_reference).collect();
        references.sort_unstable();
        assert!(references.iter().copied().eq(1..=VARIABLE_COUNT as u32));
        let wheel = table
            .iter()
            .find(|row| row.name == "wheelset[3].right.derailment_quotient")
            .map(|row| location(row.value_reference));
        assert_eq!(
            wheel,
            Some(Some(Location::Wheel {
                wheelset: 2,
                side: 1,
                quantity: WheelQuantity::DerailmentQuotient
            }))
        );
    }
}
