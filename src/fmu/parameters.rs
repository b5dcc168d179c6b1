//! The parameters of the vehicle FMU: every settable value of a run, each declared once (path,
//! unit, range, description, accessor; see [`crate::parameter_table`]) beside the record that
//! holds it (the vehicle's [`VEHICLE_PARAMETERS`], the contact material's
//! [`MATERIAL_PARAMETERS`], the curve's [`CURVE_PARAMETERS`], …), listed with the way to their
//! record in [`REAL_SECTIONS`]; the few that belong to no record of their own and the choices
//! (enumerations, Booleans, Strings) are declared here.
//!
//! These declarations are the one source of the parameter rows of `modelDescription.xml` (their
//! start values are read from [`FmuParameters::default`], that is from
//! [`Configuration::default`], through the getters), of the value references at run time
//! ([`super::variables`]) and of the FMU state's serialised form. [`FmuParameters`] is a
//! flat, always-complete form of [`Configuration`]: the track, the aerodynamics and the
//! integrator keep the values of every variant (an FMU parameter exists whatever the choice of
//! the moment), and [`FmuParameters::configuration`] turns the current choice into the
//! `Configuration` the command line also runs.
//!
//! Ranges (`min`, `max`) are derived from the declared ranges so that every value inside is
//! accepted: the FMI layer refuses a value outside when it is set, and a strictly positive
//! quantity has a small positive `min` (FMI's `min` is inclusive; see
//! [`Unit::positive_floor`]). The
//! consistency between values (the geometry against the profiles, the quasi-static start) is
//! checked by [`Configuration::validate`] and the model build at initialization, with a
//! message naming the value.

use crate::aero::{
    AeroCoefficients, AeroModel, AeroParameters, CrosswindTable, MomentSignConvention,
    PaperAeroCase, AERO_COEFFICIENT_PARAMETERS, AERO_PARAMETERS,
};
use crate::configuration::{
    AeroSettings, Configuration, Disturbance, DISTURBANCE_PARAMETERS, PAPER_CURVE,
};
use crate::contact::creep::{ContactParameters, FRICTION_PARAMETERS};
use crate::contact::material::MATERIAL_PARAMETERS;
use crate::contact::pair::{ProfilePair, PROFILE_PAIR_PARAMETERS};
use crate::contact::setup::{
    ContactModel, ContactSetup, QuasiElasticParameters, MBENCH_UIC60_PROFILE_INCLINATION,
    QUASI_ELASTIC_PARAMETERS, WHEELSET_GEOMETRY_PARAMETERS,
};
use crate::contact::table::{TableRange, TABLE_RANGE_PARAMETERS};
use crate::irregularity::settings::{IrregularitySettings, IRREGULARITY_PARAMETERS};
use crate::parameter_table::{real, Declaration, Range, Real, Section, Unit, Within};
use crate::simulation::{Integrator, MIN_RK4_STEP, RK4_STEP};
use crate::solve::dopri::{Tolerances, TOLERANCE_PARAMETERS};
use crate::track::{
    CurveGeometry, CurveLayout, Track, TransitionShape, CURVE_PARAMETERS, LAYOUT_PARAMETERS, LENGTH,
};
use crate::vehicle::parameters::{VehicleParameters, VEHICLE_PARAMETERS};

/// Prefix of the parameters that are tunable (FMI 2.0.4 §2.2.7, variability `tunable`): the
/// integrator's method, step and tolerances. They do not shape the vehicle model, so a master
/// may change them between communication steps; the next fmi2DoStep integrates with the new
/// settings from the current state. Every other parameter is `fixed` (it shapes the contact
/// table, the vehicle model or the initial state).
pub const TUNABLE_PREFIX: &str = "integrator.";

/// Whether the parameter `name` is tunable (see [`TUNABLE_PREFIX`]).
pub fn is_tunable(name: &str) -> bool {
    name.starts_with(TUNABLE_PREFIX)
}

/// The default left and right wheel profile: the paper's LMA wheel, as the analytic section
/// table shipped in the FMU's resources.
pub const DEFAULT_WHEEL_PROFILE: &str = "profiles/lma_analytic_sections.txt";
/// The default left and right rail profile: the UIC60 file (canted 1:40 in the file) shipped in
/// the FMU's resources.
pub const DEFAULT_RAIL_PROFILE: &str = "profiles/MBench_UIC60_v3.prr";

/// Kind of track (enumeration `TrackKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackKind {
    /// Straight level track ([`Track::Straight`]).
    Straight,
    /// The same circular curve everywhere ([`Track::Circular`]).
    Circular,
    /// Lead-in straight, entry transition, circular curve and optionally an exit transition
    /// ([`Track::Transition`]).
    Transition,
}

/// The track with the values of every kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParameters {
    /// Which track is used.
    pub kind: TrackKind,
    /// The curve (of the kinds circular and transition) and the layout's lengths and ramp
    /// shape (of the kind transition); its own `curve_length` is not used: the curve's length
    /// is [`TrackParameters::curve_length`], which keeps its value while the curve continues.
    pub layout: CurveLayout,
    /// Whether the circular curve never ends (then `curve_length` and the exit transition are
    /// not used).
    pub curve_continues: bool,
    /// Length of the circular curve, m.
    pub curve_length: f64,
}

/// The FMU's transition layout while the configuration's track has none: a 100 m lead-in,
/// 300 m transitions and a 500 m curve (used only with [`TrackKind::Transition`]).
const DEFAULT_LAYOUT: (f64, f64, f64, f64) = (100.0, 300.0, 500.0, 300.0);

impl TrackParameters {
    /// The parameters of `track`, on `fallback`'s curve if it has none; the values a track
    /// kind does not have are `DEFAULT_LAYOUT`'s.
    pub fn of(track: &Track, fallback: CurveGeometry) -> Self {
        let (lead_in, entry_transition, curve_length, exit_transition) = DEFAULT_LAYOUT;
        let with_curve = |kind, curve: CurveGeometry| Self {
            kind,
            layout: CurveLayout {
                curve,
                lead_in,
                entry_transition,
                curve_length: None,
                exit_transition,
                shape: TransitionShape::Linear,
            },
            curve_continues: true,
            curve_length,
        };
        match *track {
            Track::Straight => with_curve(TrackKind::Straight, fallback),
            Track::Circular(curve) => with_curve(TrackKind::Circular, curve),
            Track::Transition(layout) => Self {
                kind: TrackKind::Transition,
                layout: CurveLayout {
                    curve_length: None,
                    ..layout
                },
                curve_continues: layout.curve_length.is_none(),
                curve_length: layout.curve_length.unwrap_or(curve_length),
            },
        }
    }

    /// The track of the current kind.
    pub fn track(&self) -> Track {
        match self.kind {
            TrackKind::Straight => Track::Straight,
            TrackKind::Circular => Track::Circular(self.layout.curve),
            TrackKind::Transition => Track::Transition(CurveLayout {
                curve_length: (!self.curve_continues).then_some(self.curve_length),
                ..self.layout
            }),
        }
    }
}

/// The contact model of the tabulated contact functions (enumeration `ContactModelKind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactModelKind {
    /// Rigid contact ([`ContactModel::Rigid`]).
    Rigid,
    /// Quasi-elastic contact under a reference load ([`ContactModel::QuasiElastic`]).
    QuasiElastic,
}

/// The contact model with the values of both kinds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactModelParameters {
    /// Which model is used.
    pub kind: ContactModelKind,
    /// The reference load and elastic constants of the quasi-elastic model.
    pub quasi_elastic: QuasiElasticParameters,
}

impl ContactModelParameters {
    /// The parameters of `model` (the quasi-elastic defaults when it is rigid).
    pub fn of(model: &ContactModel) -> Self {
        match model {
            ContactModel::Rigid => Self {
                kind: ContactModelKind::Rigid,
                quasi_elastic: QuasiElasticParameters::default(),
            },
            ContactModel::QuasiElastic(parameters) => Self {
                kind: ContactModelKind::QuasiElastic,
                quasi_elastic: *parameters,
            },
        }
    }

    /// The contact model of the current kind.
    pub fn model(&self) -> ContactModel {
        match self.kind {
            ContactModelKind::Rigid => ContactModel::Rigid,
            ContactModelKind::QuasiElastic => ContactModel::QuasiElastic(self.quasi_elastic),
        }
    }
}

/// Which aerodynamic coefficients act on the car body (enumeration `AeroCase`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AeroCase {
    /// One of the paper's conditions (§4.1, Table 2), its coefficients held constant whatever
    /// the wind, as the paper applies them ([`PaperAeroCase::model`]).
    Paper(PaperAeroCase),
    /// Table 2 as a continuous function of the relative-wind yaw angle
    /// ([`CrosswindTable::paper_table2`]): the coefficients follow the input `wind.v`.
    CrosswindTable,
    /// The constant coefficients of the parameters `aero.coefficients.*`.
    Custom,
}

/// The aerodynamics with the values of every case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroParameterSet {
    /// Which coefficients are used.
    pub case: AeroCase,
    /// The coefficients of [`AeroCase::Custom`].
    pub coefficients: AeroCoefficients,
    /// Air density, reference area and length, moment sign convention (Eq. (11)).
    pub parameters: AeroParameters,
}

impl Default for AeroParameterSet {
    /// The crosswind table of Table 2 (so that the input `wind.v` acts), custom coefficients
    /// zero, the reference quantities of [`AeroParameters::default`].
    fn default() -> Self {
        Self {
            case: AeroCase::CrosswindTable,
            coefficients: AeroCoefficients::ZERO,
            parameters: AeroParameters::default(),
        }
    }
}

impl AeroParameterSet {
    /// The aerodynamic model of the current case.
    pub fn model(&self) -> AeroModel {
        match self.case {
            AeroCase::Paper(case) => case.model(),
            AeroCase::CrosswindTable => AeroModel::CrosswindTable(CrosswindTable::paper_table2()),
            AeroCase::Custom => AeroModel::Constant(self.coefficients),
        }
    }
}

/// Integration method (enumeration `IntegratorMethod`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntegratorMethod {
    /// Classical Runge–Kutta with a fixed step ([`Integrator::Rk4`]).
    Rk4,
    /// Dormand–Prince 5(4) with error control ([`Integrator::DormandPrince`]).
    DormandPrince,
}

/// The integrator with the settings of both methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorParameters {
    /// Which method is used.
    pub method: IntegratorMethod,
    /// Step of the RK4 method, s.
    pub step: f64,
    /// Tolerances and step limits of the adaptive method.
    pub tolerances: Tolerances,
}

impl IntegratorParameters {
    /// The parameters of `integrator`; the settings of the other method are its defaults
    /// (RK4 at the paper's 1 ms, [`Tolerances::default`]).
    pub fn of(integrator: &Integrator) -> Self {
        let rk4_step = match Integrator::default() {
            Integrator::Rk4 { step } => step,
            Integrator::DormandPrince { .. } => MIN_RK4_STEP,
        };
        match *integrator {
            Integrator::Rk4 { step } => Self {
                method: IntegratorMethod::Rk4,
                step,
                tolerances: Tolerances::default(),
            },
            Integrator::DormandPrince { tolerances } => Self {
                method: IntegratorMethod::DormandPrince,
                step: rk4_step,
                tolerances,
            },
        }
    }

    /// The integrator of the current method.
    pub fn integrator(&self) -> Integrator {
        match self.method {
            IntegratorMethod::Rk4 => Integrator::Rk4 { step: self.step },
            IntegratorMethod::DormandPrince => Integrator::DormandPrince {
                tolerances: self.tolerances,
            },
        }
    }
}

/// Every parameter of the FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuParameters {
    /// The vehicle (Appendix B and the documented unknowns).
    pub vehicle: VehicleParameters,
    /// Contact material and friction.
    pub contact: ContactParameters,
    /// The wheel and rail profiles: builtin names or files relative to the resources directory.
    pub profiles: ProfilePair,
    /// Gauge, flange-back spacing, wheel radii and rail inclination; its `contact_model` is
    /// replaced by [`FmuParameters::contact_model`] in [`FmuParameters::configuration`].
    pub wheelset_geometry: ContactSetup,
    /// The contact model of the tabulated contact functions.
    pub contact_model: ContactModelParameters,
    /// Range and step of the contact table.
    pub contact_table: TableRange,
    /// The track.
    pub track: TrackParameters,
    /// The aerodynamics.
    pub aero: AeroParameterSet,
    /// The integrator.
    pub integrator: IntegratorParameters,
    /// The disturbance added to the initial state.
    pub disturbance: Disturbance,
    /// Whether the run starts from the quasi-static curving state at the initial inputs
    /// (otherwise from the centred state); the disturbance is added in both cases.
    pub start_from_quasi_static: bool,
    /// The rails' own irregularity (the design track by default), to which the track inputs
    /// add; a measured file is relative to the resources directory.
    pub irregularity: IrregularitySettings,
}

impl Default for FmuParameters {
    /// [`Configuration::default`] (the paper's vehicle on the paper's curve, RK4 at 1 ms), with
    /// the profiles read from the shipped files, the crosswind table of Table 2 and the start
    /// from the quasi-static state.
    fn default() -> Self {
        let configuration = Configuration::default();
        Self {
            vehicle: configuration.vehicle,
            contact: configuration.contact,
            profiles: ProfilePair {
                wheel_left: DEFAULT_WHEEL_PROFILE.to_string(),
                wheel_right: DEFAULT_WHEEL_PROFILE.to_string(),
                rail_left: DEFAULT_RAIL_PROFILE.to_string(),
                rail_right: DEFAULT_RAIL_PROFILE.to_string(),
                rail_file_inclination: MBENCH_UIC60_PROFILE_INCLINATION,
            },
            wheelset_geometry: configuration.wheelset_geometry,
            contact_model: ContactModelParameters::of(
                &configuration.wheelset_geometry.contact_model,
            ),
            contact_table: configuration.contact_table,
            track: TrackParameters::of(&configuration.track, PAPER_CURVE),
            aero: AeroParameterSet::default(),
            integrator: IntegratorParameters::of(&configuration.integrator),
            disturbance: configuration.disturbance,
            start_from_quasi_static: true,
            irregularity: configuration.irregularity,
        }
    }
}

impl FmuParameters {
    /// The run's [`Configuration`] for the current choices (not yet validated).
    pub fn configuration(&self) -> Configuration {
        Configuration {
            vehicle: self.vehicle.clone(),
            contact: self.contact,
            profiles: self.profiles.clone(),
            wheelset_geometry: ContactSetup {
                contact_model: self.contact_model.model(),
                ..self.wheelset_geometry
            },
            contact_table: self.contact_table,
            track: self.track.track(),
            irregularity: self.irregularity.clone(),
            aero: AeroSettings {
                model: self.aero.model(),
                parameters: self.aero.parameters,
            },
            integrator: self.integrator.integrator(),
            disturbance: self.disturbance,
        }
    }
}

/// A Real parameter of the FMU: row `row` of [`REAL_SECTIONS`]`[section]`, declared beside
/// the record that holds its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RealParameter {
    /// Index in [`REAL_SECTIONS`].
    pub section: usize,
    /// Row in the section.
    pub row: usize,
}

impl RealParameter {
    fn declared(self) -> Declaration {
        REAL_SECTIONS[self.section].rows.row(self.row)
    }

    /// Structured name, e.g. `vehicle.wheelset.mass` (see [`Real::path`]).
    pub fn name(self) -> &'static str {
        self.declared().path
    }

    /// Unit.
    pub fn unit(self) -> Unit {
        self.declared().unit
    }

    /// Allowed values.
    pub fn range(self) -> Range {
        self.declared().range
    }

    /// Symbol and meaning.
    pub fn description(self) -> &'static str {
        self.declared().description
    }

    /// Smallest value the FMU accepts when it is set.
    pub fn min(self) -> Option<f64> {
        let declared = self.declared();
        declared.range.fmi_min(declared.unit)
    }

    /// Largest value the FMU accepts when it is set.
    pub fn max(self) -> Option<f64> {
        let declared = self.declared();
        declared.range.fmi_max(declared.unit)
    }

    /// Reads the value.
    pub fn get(self, parameters: &FmuParameters) -> f64 {
        REAL_SECTIONS[self.section].rows.get(self.row, parameters)
    }

    /// Writes the value.
    pub fn set(self, parameters: &mut FmuParameters, value: f64) {
        REAL_SECTIONS[self.section]
            .rows
            .set(self.row, parameters, value)
    }
}

/// An enumeration parameter of the registry.
#[derive(Debug, Clone, Copy)]
pub struct EnumerationParameter {
    /// Structured name, e.g. `track.kind`.
    pub name: &'static str,
    /// The enumeration type (see [`ENUMERATION_TYPES`]).
    pub type_name: &'static str,
    /// What the choice selects.
    pub description: &'static str,
    /// Reads the item value.
    pub get: fn(&FmuParameters) -> i32,
    /// Writes the item value; an error names the value and the allowed items.
    pub set: fn(&mut FmuParameters, i32) -> Result<(), String>,
}

/// A Boolean parameter of the registry.
#[derive(Debug, Clone, Copy)]
pub struct BooleanParameter {
    /// Structured name.
    pub name: &'static str,
    /// What it switches.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&FmuParameters) -> bool,
    /// Writes the value.
    pub set: fn(&mut FmuParameters, bool),
}

/// A String parameter of the registry.
#[derive(Debug, Clone, Copy)]
pub struct StringParameter {
    /// Structured name.
    pub name: &'static str,
    /// What it names.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&FmuParameters) -> &str,
    /// Writes the value.
    pub set: fn(&mut FmuParameters, &str),
}

/// An Integer parameter of the registry (a count or a seed, not a choice).
#[derive(Debug, Clone, Copy)]
pub struct IntegerParameter {
    /// Structured name.
    pub name: &'static str,
    /// What it counts or seeds.
    pub description: &'static str,
    /// Smallest and largest value accepted.
    pub range: (i32, i32),
    /// Reads the value.
    pub get: fn(&FmuParameters) -> i32,
    /// Writes the value (in range).
    pub set: fn(&mut FmuParameters, i32),
}

impl IntegerParameter {
    /// `value` if it lies in the range, else what is allowed.
    pub fn check(&self, value: i32) -> Result<i32, String> {
        let (low, high) = self.range;
        if (low..=high).contains(&value) {
            Ok(value)
        } else {
            Err(format!(
                "{} = {value} is not allowed: values from {low} to {high}",
                self.name
            ))
        }
    }
}

/// One item of an enumeration type: value, name, description.
pub type EnumerationItemInfo = (i32, &'static str, &'static str);

/// An enumeration type used by the parameters.
#[derive(Debug, Clone, Copy)]
pub struct EnumerationTypeInfo {
    /// Type name.
    pub name: &'static str,
    /// Description.
    pub description: &'static str,
    /// Items.
    pub items: &'static [EnumerationItemInfo],
}

/// Items of `TrackKind`.
const TRACK_KINDS: [(TrackKind, EnumerationItemInfo); 3] = [
    (TrackKind::Straight, (1, "straight", "straight level track")),
    (
        TrackKind::Circular,
        (
            2,
            "circular",
            "the circular curve track.radius, track.superelevation everywhere",
        ),
    ),
    (
        TrackKind::Transition,
        (
            3,
            "transition",
            "lead-in straight, entry transition, circular curve, optional exit transition",
        ),
    ),
];

/// Items of `ContactModelKind`.
const CONTACT_MODEL_KINDS: [(ContactModelKind, EnumerationItemInfo); 2] = [
    (
        ContactModelKind::Rigid,
        (
            1,
            "rigid",
            "rigid contact: the highest interference point, with jumps at two-point contact",
        ),
    ),
    (
        ContactModelKind::QuasiElastic,
        (
            2,
            "quasi_elastic",
            "quasi-elastic contact under the reference load: continuous contact functions",
        ),
    ),
];

/// Items of `TransitionShape`.
const TRANSITION_SHAPES: [(TransitionShape, EnumerationItemInfo); 2] = [
    (
        TransitionShape::Linear,
        (
            1,
            "linear",
            "clothoid: curvature and superelevation linear in the arc length",
        ),
    ),
    (
        TransitionShape::Bloss,
        (
            2,
            "bloss",
            "Bloss curve: fraction 3x^2 - 2x^3 of the full curve",
        ),
    ),
];

/// Items of `AeroCase`: the paper's cases in [`PaperAeroCase::ALL`] order, then the table and
/// the custom coefficients.
const AERO_CASES: [(AeroCase, EnumerationItemInfo); 9] = [
    (
        AeroCase::Paper(PaperAeroCase::NoAero),
        (1, "no_aero", "aerodynamic effects not considered"),
    ),
    (
        AeroCase::Paper(PaperAeroCase::PositiveLift),
        (
            2,
            "positive_lift",
            "lift only, C_L = 0.11563 (paper 4.1), held constant",
        ),
    ),
    (
        AeroCase::Paper(PaperAeroCase::NegativeLift),
        (
            3,
            "negative_lift",
            "lift only, C_L = -0.12441 (paper 4.1), held constant",
        ),
    ),
    (
        AeroCase::Paper(PaperAeroCase::CentrifugalHigh),
        (
            4,
            "centrifugal_10_7",
            "Table 2, centrifugal crosswind 10.7 m/s, coefficients held constant",
        ),
    ),
    (
        AeroCase::Paper(PaperAeroCase::CentrifugalLow),
        (
            5,
            "centrifugal_5_4",
            "Table 2, centrifugal crosswind 5.4 m/s, coefficients held constant",
        ),
    ),
    (
        AeroCase::Paper(PaperAeroCase::CentripetalLow),
        (
            6,
            "centripetal_5_4",
            "Table 2, centripetal crosswind -5.4 m/s, coefficients held constant",
        ),
    ),
    (
        AeroCase::Paper(PaperAeroCase::CentripetalHigh),
        (
            7,
            "centripetal_10_7",
            "Table 2, centripetal crosswind -10.7 m/s, coefficients held constant",
        ),
    ),
    (
        AeroCase::CrosswindTable,
        (
            8,
            "crosswind_table",
            "Table 2 interpolated in the relative-wind yaw angle atan(wind.v/vehicle.v)",
        ),
    ),
    (
        AeroCase::Custom,
        (9, "custom", "the constant coefficients aero.coefficients.*"),
    ),
];

/// Items of `MomentSigns`.
const MOMENT_SIGNS: [(MomentSignConvention, EnumerationItemInfo); 2] = [
    (
        MomentSignConvention::Table2,
        (
            1,
            "table2",
            "Table 2 read physically: M_x = -q A L C_Mx, M_z = -q A L C_Mz",
        ),
    ),
    (
        MomentSignConvention::BodyAxes,
        (
            2,
            "body_axes",
            "coefficients as right-handed body-axis components: M = +q A L C",
        ),
    ),
];

/// Items of `IntegratorMethod`.
const INTEGRATOR_METHODS: [(IntegratorMethod, EnumerationItemInfo); 2] = [
    (
        IntegratorMethod::Rk4,
        (
            1,
            "rk4",
            "classical Runge-Kutta, fixed step integrator.step",
        ),
    ),
    (
        IntegratorMethod::DormandPrince,
        (
            2,
            "dormand_prince",
            "Dormand-Prince 5(4) with error control (integrator.*_tolerance, *_step)",
        ),
    ),
];

const fn items<T, const N: usize>(
    table: &'static [(T, EnumerationItemInfo); N],
) -> [EnumerationItemInfo; N] {
    let mut out = [(0, "", ""); N];
    let mut index = 0;
    while index < N {
        out[index] = table[index].1;
        index += 1;
    }
    out
}

const TRACK_KIND_ITEMS: [EnumerationItemInfo; 3] = items(&TRACK_KINDS);
const CONTACT_MODEL_KIND_ITEMS: [EnumerationItemInfo; 2] = items(&CONTACT_MODEL_KINDS);
const TRANSITION_SHAPE_ITEMS: [EnumerationItemInfo; 2] = items(&TRANSITION_SHAPES);
const AERO_CASE_ITEMS: [EnumerationItemInfo; 9] = items(&AERO_CASES);
const MOMENT_SIGN_ITEMS: [EnumerationItemInfo; 2] = items(&MOMENT_SIGNS);
const INTEGRATOR_METHOD_ITEMS: [EnumerationItemInfo; 2] = items(&INTEGRATOR_METHODS);

/// The enumeration types of the parameters.
pub const ENUMERATION_TYPES: [EnumerationTypeInfo; 6] = [
    EnumerationTypeInfo {
        name: "ContactModelKind",
        description: "contact model of the tabulated wheel-rail contact functions",
        items: &CONTACT_MODEL_KIND_ITEMS,
    },
    EnumerationTypeInfo {
        name: "TrackKind",
        description: "kind of track",
        items: &TRACK_KIND_ITEMS,
    },
    EnumerationTypeInfo {
        name: "TransitionShape",
        description: "ramp shape of curvature and superelevation along a transition",
        items: &TRANSITION_SHAPE_ITEMS,
    },
    EnumerationTypeInfo {
        name: "AeroCase",
        description: "aerodynamic coefficients on the car body (paper Eq. (11))",
        items: &AERO_CASE_ITEMS,
    },
    EnumerationTypeInfo {
        name: "MomentSigns",
        description: "how the roll and yaw moment coefficients map onto the body axes",
        items: &MOMENT_SIGN_ITEMS,
    },
    EnumerationTypeInfo {
        name: "IntegratorMethod",
        description: "time integration method",
        items: &INTEGRATOR_METHOD_ITEMS,
    },
];

/// The item value of `choice` in `table`.
fn value_of<T: PartialEq + Copy>(table: &[(T, EnumerationItemInfo)], choice: T) -> i32 {
    table
        .iter()
        .find(|(item, _)| *item == choice)
        .map_or(0, |(_, (value, _, _))| *value)
}

/// The choice of item value `value` in `table`, or an error listing the items.
fn choice_of<T: Copy>(
    table: &[(T, EnumerationItemInfo)],
    name: &str,
    value: i32,
) -> Result<T, String> {
    table
        .iter()
        .find(|(_, (item_value, _, _))| *item_value == value)
        .map(|(item, _)| *item)
        .ok_or_else(|| {
            let allowed: Vec<String> = table
                .iter()
                .map(|(_, (item_value, item_name, _))| format!("{item_value} ({item_name})"))
                .collect();
            format!(
                "{name} = {value} is not an item; allowed: {}",
                allowed.join(", ")
            )
        })
}

/// The Real parameters of a run that belong to no record of their own: the curve's length
/// (optional in a layout, a value beside `track.curve_continues` here) and the RK4 step (of the
/// RK4 integrator, beside the adaptive method's settings here).
const RUN_PARAMETERS: &[Real<FmuParameters>] = &[
    real!(
        FmuParameters,
        "track.curve_length",
        Metre,
        LENGTH,
        "length of the circular curve (kind transition, track.curve_continues false)",
        track.curve_length
    ),
    real!(
        FmuParameters,
        "integrator.step",
        Second,
        RK4_STEP,
        "step of the RK4 method (the paper: 1 ms); a communication step that is not a multiple ends with a shorter step",
        integrator.step
    ),
];

/// `rows`, declared on the record `$part` of [`FmuParameters`] reaches.
macro_rules! section {
    ($rows:expr, $($part:ident).+) => {
        Section::new(&Within {
            rows: $rows,
            part: |parameters: &FmuParameters| &parameters.$($part).+,
            part_mut: |parameters: &mut FmuParameters| &mut parameters.$($part).+,
        })
    };
}

/// Every table of Real parameters, each declared beside its record, in `<ModelVariables>`
/// order. Their consistency (the geometry against the profiles, the radius against the kind
/// of track) is checked by [`Configuration::validate`] and the model build.
pub const REAL_SECTIONS: [Section<FmuParameters>; 15] = [
    section!(VEHICLE_PARAMETERS, vehicle),
    section!(MATERIAL_PARAMETERS, contact.material),
    section!(FRICTION_PARAMETERS, contact),
    section!(PROFILE_PAIR_PARAMETERS, profiles),
    section!(WHEELSET_GEOMETRY_PARAMETERS, wheelset_geometry),
    section!(QUASI_ELASTIC_PARAMETERS, contact_model.quasi_elastic),
    section!(TABLE_RANGE_PARAMETERS, contact_table),
    section!(CURVE_PARAMETERS, track.layout.curve),
    section!(LAYOUT_PARAMETERS, track.layout),
    Section::new(&Within {
        rows: RUN_PARAMETERS,
        part: |parameters| parameters,
        part_mut: |parameters| parameters,
    }),
    section!(AERO_COEFFICIENT_PARAMETERS, aero.coefficients),
    section!(AERO_PARAMETERS, aero.parameters),
    section!(TOLERANCE_PARAMETERS, integrator.tolerances),
    section!(DISTURBANCE_PARAMETERS, disturbance),
    section!(IRREGULARITY_PARAMETERS, irregularity),
];

/// Number of Real parameters.
pub const REAL_PARAMETER_COUNT: usize = real_parameter_count();

const fn real_parameter_count() -> usize {
    let mut count = 0;
    let mut section = 0;
    while section < REAL_SECTIONS.len() {
        count += REAL_SECTIONS[section].len;
        section += 1;
    }
    count
}

/// The Real parameters, in `<ModelVariables>` order: section by section, row by row.
pub const REAL_PARAMETERS: [RealParameter; REAL_PARAMETER_COUNT] = real_parameters();

const fn real_parameters() -> [RealParameter; REAL_PARAMETER_COUNT] {
    let mut out = [RealParameter { section: 0, row: 0 }; REAL_PARAMETER_COUNT];
    let mut n = 0;
    let mut section = 0;
    while section < REAL_SECTIONS.len() {
        let mut row = 0;
        while row < REAL_SECTIONS[section].len {
            out[n] = RealParameter { section, row };
            n += 1;
            row += 1;
        }
        section += 1;
    }
    out
}

/// The enumeration parameters.
pub const ENUMERATION_PARAMETERS: [EnumerationParameter; 6] = [
    EnumerationParameter {
        name: "wheelset_geometry.contact_model.kind",
        type_name: "ContactModelKind",
        description: "contact model of the tabulated contact functions",
        get: |parameters| value_of(&CONTACT_MODEL_KINDS, parameters.contact_model.kind),
        set: |parameters, value| {
            parameters.contact_model.kind = choice_of(
                &CONTACT_MODEL_KINDS,
                "wheelset_geometry.contact_model.kind",
                value,
            )?;
            Ok(())
        },
    },
    EnumerationParameter {
        name: "track.kind",
        type_name: "TrackKind",
        description: "kind of track",
        get: |parameters| value_of(&TRACK_KINDS, parameters.track.kind),
        set: |parameters, value| {
            parameters.track.kind = choice_of(&TRACK_KINDS, "track.kind", value)?;
            Ok(())
        },
    },
    EnumerationParameter {
        name: "track.transition_shape",
        type_name: "TransitionShape",
        description: "ramp shape of the transitions (kind transition)",
        get: |parameters| value_of(&TRANSITION_SHAPES, parameters.track.layout.shape),
        set: |parameters, value| {
            parameters.track.layout.shape =
                choice_of(&TRANSITION_SHAPES, "track.transition_shape", value)?;
            Ok(())
        },
    },
    EnumerationParameter {
        name: "aero.case",
        type_name: "AeroCase",
        description: "aerodynamic coefficients on the car body (paper 4.1, Table 2, Eq. (11))",
        get: |parameters| value_of(&AERO_CASES, parameters.aero.case),
        set: |parameters, value| {
            parameters.aero.case = choice_of(&AERO_CASES, "aero.case", value)?;
            Ok(())
        },
    },
    EnumerationParameter {
        name: "aero.moment_signs",
        type_name: "MomentSigns",
        description: "sign convention of the roll and yaw moment coefficients",
        get: |parameters| value_of(&MOMENT_SIGNS, parameters.aero.parameters.moment_signs),
        set: |parameters, value| {
            parameters.aero.parameters.moment_signs =
                choice_of(&MOMENT_SIGNS, "aero.moment_signs", value)?;
            Ok(())
        },
    },
    EnumerationParameter {
        name: "integrator.method",
        type_name: "IntegratorMethod",
        description: "time integration method inside each communication step",
        get: |parameters| value_of(&INTEGRATOR_METHODS, parameters.integrator.method),
        set: |parameters, value| {
            parameters.integrator.method =
                choice_of(&INTEGRATOR_METHODS, "integrator.method", value)?;
            Ok(())
        },
    },
];

/// The Boolean parameters.
pub const BOOLEAN_PARAMETERS: [BooleanParameter; 2] = [
    BooleanParameter {
        name: "track.curve_continues",
        description: "the circular curve never ends (kind transition); false: curve_length, then the exit transition, then straight track",
        get: |parameters| parameters.track.curve_continues,
        set: |parameters, value| parameters.track.curve_continues = value,
    },
    BooleanParameter {
        name: "start_from_quasi_static",
        description: "start from the quasi-static curving state at the initial vehicle.v and wind.v (Newton's method); false: from the centred state. The disturbance is added in both cases",
        get: |parameters| parameters.start_from_quasi_static,
        set: |parameters, value| parameters.start_from_quasi_static = value,
    },
];

/// The Integer parameters.
pub const INTEGER_PARAMETERS: [IntegerParameter; 1] = [IntegerParameter {
    name: "irregularity.seed",
    description: "seed of the synthetic irregularity (irregularity.spectrum): the same seed gives the same track on any machine",
    range: (0, i32::MAX),
    // The FMU's range keeps the seed within i32.
    get: |parameters| i32::try_from(parameters.irregularity.seed).unwrap_or(i32::MAX),
    set: |parameters, value| parameters.irregularity.seed = value.unsigned_abs().into(),
}];

/// The String parameters: the four profiles and the irregularity's source.
pub const STRING_PARAMETERS: [StringParameter; 6] = [
    StringParameter {
        name: "profiles.wheel_left",
        description: "left wheel profile: a file relative to the resources directory (or absolute), or a builtin name (LMA, S1002, R-UIC519-A/B/H/I)",
        get: |parameters| &parameters.profiles.wheel_left,
        set: |parameters, value| parameters.profiles.wheel_left = value.to_string(),
    },
    StringParameter {
        name: "profiles.wheel_right",
        description: "right wheel profile (as profiles.wheel_left)",
        get: |parameters| &parameters.profiles.wheel_right,
        set: |parameters, value| parameters.profiles.wheel_right = value.to_string(),
    },
    StringParameter {
        name: "profiles.rail_left",
        description: "left rail profile: a file relative to the resources directory (or absolute), or a builtin name (UIC60, S-UIC519-A)",
        get: |parameters| &parameters.profiles.rail_left,
        set: |parameters, value| parameters.profiles.rail_left = value.to_string(),
    },
    StringParameter {
        name: "profiles.rail_right",
        description: "right rail profile (as profiles.rail_left)",
        get: |parameters| &parameters.profiles.rail_right,
        set: |parameters, value| parameters.profiles.rail_right = value.to_string(),
    },
    StringParameter {
        name: "irregularity.spectrum",
        description: "the rails' own irregularity, synthetic from a named spectrum (german-low, german-high, fra-4, fra-5, fra-6) with irregularity.seed; empty: none (the design track, to which the track inputs add); excludes irregularity.file",
        get: |parameters| parameters.irregularity.spectrum.as_deref().unwrap_or(""),
        set: |parameters, value| {
            parameters.irregularity.spectrum = (!value.is_empty()).then(|| value.to_string())
        },
    },
    StringParameter {
        name: "irregularity.file",
        description: "the rails' own irregularity from a measured file (CSV, docs/irregularities.md), relative to the resources directory or absolute; empty: none; excludes irregularity.spectrum",
        get: |parameters| {
            parameters
                .irregularity
                .file
                .as_deref()
                .and_then(|file| file.to_str())
                .unwrap_or("")
        },
        set: |parameters, value| {
            parameters.irregularity.file = (!value.is_empty()).then(|| value.into())
        },
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parameter_table::Bound;

    #[test]
    fn every_real_parameter_reads_and_writes_its_own_field() {
        for (index, entry) in REAL_PARAMETERS.iter().enumerate() {
            let mut parameters = FmuParameters::default();
            let marker = 1234.5 + index as f64;
            entry.set(&mut parameters, marker);
            assert_eq!(entry.get(&parameters), marker, "{}", entry.name());
            for other in &REAL_PARAMETERS {
                if other != entry {
                    assert_ne!(
                        other.get(&parameters),
                        marker,
                        "{} and {} share a field",
                        entry.name(),
                        other.name()
                    );
                }
            }
        }
    }

    /// The parameters with every variant's values in use: a transition that ends, the custom
    /// aerodynamic coefficients, and the given integrator method.
    fn every_variant_in_use(method: IntegratorMethod) -> FmuParameters {
        let mut parameters = FmuParameters::default();
        parameters.track.kind = TrackKind::Transition;
        parameters.track.curve_continues = false;
        parameters.aero.case = AeroCase::Custom;
        parameters.integrator.method = method;
        parameters
    }

    #[test]
    fn the_configuration_refuses_what_the_fmu_declares_outside_and_accepts_its_limits() {
        for entry in REAL_PARAMETERS {
            let method =
                if entry.name().starts_with("integrator.") && entry.name() != "integrator.step" {
                    IntegratorMethod::DormandPrince
                } else {
                    IntegratorMethod::Rk4
                };
            let range = entry.range();
            let outside = [
                match range.lower {
                    Bound::Inclusive(low) => Some(low - low.abs().max(1.0) * 1e-9),
                    Bound::Exclusive(low) => Some(low),
                    Bound::Unbounded => None,
                },
                match range.upper {
                    Bound::Inclusive(high) => Some(high + high.abs().max(1.0) * 1e-9),
                    Bound::Exclusive(high) => Some(high),
                    Bound::Unbounded => None,
                },
                Some(f64::NAN),
            ];
            for value in outside.into_iter().flatten() {
                let mut parameters = every_variant_in_use(method);
                entry.set(&mut parameters, value);
                let field = entry.name().rsplit('.').next().unwrap();
                match parameters.configuration().validate() {
                    Ok(()) => panic!(
                        "{} = {value} passes the configuration's check",
                        entry.name()
                    ),
                    Err(message) => assert!(
                        message.contains(field),
                        "{} = {value}: the message does not name `{field}`: {message}",
                        entry.name()
                    ),
                }
            }
            for limit in [entry.min(), entry.max()].into_iter().flatten() {
                let mut parameters = every_variant_in_use(method);
                entry.set(&mut parameters, limit);
                if let Err(message) = parameters.configuration().validate() {
                    // Only a consistency check between two values may refuse a declared limit.
                    assert!(
                        message.contains("must be smaller than")
                            || message.contains("at least ten steps")
                            || message.contains("|radius|"),
                        "{} = {limit}, declared admissible: {message}",
                        entry.name()
                    );
                }
            }
        }
    }

    #[test]
    fn enumerations_round_trip_and_refuse_unknown_items() {
        for entry in &ENUMERATION_PARAMETERS {
            let info = ENUMERATION_TYPES
                .iter()
                .find(|t| t.name == entry.type_name)
                .unwrap();
            let mut parameters = FmuParameters::default();
            for (value, _, _) in info.items {
                (entry.set)(&mut parameters, *value).unwrap();
                assert_eq!((entry.get)(&parameters), *value, "{}", entry.name);
            }
            let error = (entry.set)(&mut parameters, 99).unwrap_err();
            assert!(
                error.contains(entry.name) && error.contains("allowed"),
                "{error}"
            );
        }
    }

    #[test]
    fn the_configuration_follows_the_choices() {
        let mut parameters = FmuParameters::default();
        assert!(matches!(
            parameters.configuration().track,
            Track::Circular(curve) if curve.radius == 6000.0 && curve.superelevation == 0.06
        ));
        parameters.track.kind = TrackKind::Transition;
        parameters.track.curve_continues = false;
        match parameters.configuration().track {
            Track::Transition(layout) => {
                assert_eq!(layout.curve_length, Some(500.0));
                assert_eq!(layout.entry_transition, 300.0);
            }
            other => panic!("expected a transition, got {other:?}"),
        }
        parameters.aero.case = AeroCase::Paper(PaperAeroCase::NegativeLift);
        assert_eq!(
            parameters.configuration().aero.model,
            AeroModel::Constant(AeroCoefficients::lift_only(-0.12441))
        );
        parameters.integrator.method = IntegratorMethod::DormandPrince;
        assert!(matches!(
            parameters.configuration().integrator,
            Integrator::DormandPrince { .. }
        ));
        let default = Configuration::default();
        let configuration = FmuParameters::default().configuration();
        assert_eq!(configuration.vehicle, default.vehicle);
        assert_eq!(configuration.track, default.track);
        assert_eq!(configuration.integrator, default.integrator);
        assert_eq!(configuration.disturbance, default.disturbance);
    }

    #[test]
    fn the_irregularity_parameters_reach_the_configuration() {
        let mut parameters = FmuParameters::default();
        assert!(parameters.configuration().irregularity.is_design_track());
        let by_name = |name: &str| {
            STRING_PARAMETERS
                .iter()
                .find(|entry| entry.name == name)
                .unwrap()
        };
        (by_name("irregularity.spectrum").set)(&mut parameters, "fra-5");
        let [seed] = INTEGER_PARAMETERS;
        (seed.set)(&mut parameters, 42);
        let length = REAL_PARAMETERS
            .iter()
            .find(|entry| entry.name() == "irregularity.length")
            .unwrap();
        length.set(&mut parameters, 1200.0);
        let irregularity = parameters.configuration().irregularity;
        assert_eq!(irregularity.spectrum.as_deref(), Some("fra-5"));
        assert_eq!((irregularity.seed, irregularity.length), (42, 1200.0));
        assert_eq!((seed.get)(&parameters), 42);
        assert_eq!(seed.range, (0, i32::MAX));
        // Empty strings name no source: the design track again.
        (by_name("irregularity.spectrum").set)(&mut parameters, "");
        assert_eq!((by_name("irregularity.spectrum").get)(&parameters), "");
        (by_name("irregularity.file").set)(&mut parameters, "track.csv");
        assert_eq!((by_name("irregularity.file").get)(&parameters), "track.csv");
        (by_name("irregularity.file").set)(&mut parameters, "");
        assert!(parameters.configuration().irregularity.is_design_track());
    }
}
