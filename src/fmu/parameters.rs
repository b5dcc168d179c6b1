//! The parameters of the vehicle FMU: every settable value of a run, each declared once (path,
//! unit, range, description, accessor; see [`crate::parameter_table`]): the vehicle's in
//! [`VEHICLE_PARAMETERS`], the disturbance's in [`DISTURBANCE_PARAMETERS`], the rest of a run
//! in [`RUN_PARAMETERS`], and the choices (enumerations, Booleans, Strings) here.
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
    PaperAeroCase, MAX_COEFFICIENT_MAGNITUDE,
};
use crate::configuration::{
    AeroSettings, Configuration, Disturbance, DISTURBANCE_PARAMETERS, PAPER_CURVE,
};
use crate::contact::creep::ContactParameters;
use crate::contact::pair::ProfilePair;
use crate::contact::setup::{ContactModel, QuasiElasticParameters};
use crate::contact::setup::{ContactSetup, MBENCH_UIC60_PROFILE_INCLINATION};
use crate::contact::table::{TableRange, MAX_TABLE_HALF_WIDTH, MAX_TABLE_STEP, MIN_TABLE_STEP};
use crate::irregularity::settings::{IrregularitySettings, IRREGULARITY_PARAMETERS};
use crate::parameter_table::{real, Range, Real, Unit};
use crate::simulation::{Integrator, MAX_RK4_STEP, MIN_RK4_STEP};
use crate::solve::dopri::{
    Tolerances, ABSOLUTE_TOLERANCE_RANGE, RELATIVE_TOLERANCE_RANGE, STEP_RANGE,
};
use crate::track::{CurveGeometry, CurveLayout, Track, TransitionShape, MAX_SUPERELEVATION};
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
    /// Signed curve radius R, m (+ = curve to the right).
    pub radius: f64,
    /// Superelevation h (outer rail above inner rail), m.
    pub superelevation: f64,
    /// Distance between the rail centres 2·d0 (the cant base), m.
    pub rail_centre_distance: f64,
    /// Straight before the entry transition, m.
    pub lead_in: f64,
    /// Length of the entry transition, m.
    pub entry_transition: f64,
    /// Whether the circular curve never ends (then `curve_length` and `exit_transition` are
    /// not used).
    pub curve_continues: bool,
    /// Length of the circular curve, m.
    pub curve_length: f64,
    /// Length of the exit transition, m.
    pub exit_transition: f64,
    /// Ramp shape of the transitions.
    pub shape: TransitionShape,
}

/// The FMU's transition layout while the configuration's track has none: a 100 m lead-in,
/// 300 m transitions and a 500 m curve (used only with [`TrackKind::Transition`]).
const DEFAULT_LAYOUT: (f64, f64, f64, f64) = (100.0, 300.0, 500.0, 300.0);

impl TrackParameters {
    /// The parameters of `track`, on `fallback`'s curve if it has none; the values a track
    /// kind does not have are [`DEFAULT_LAYOUT`]'s.
    pub fn of(track: &Track, fallback: CurveGeometry) -> Self {
        let (lead_in, entry_transition, curve_length, exit_transition) = DEFAULT_LAYOUT;
        let with_curve = |kind, curve: CurveGeometry| Self {
            kind,
            radius: curve.radius,
            superelevation: curve.superelevation,
            rail_centre_distance: curve.rail_centre_distance,
            lead_in,
            entry_transition,
            curve_continues: true,
            curve_length,
            exit_transition,
            shape: TransitionShape::Linear,
        };
        match *track {
            Track::Straight => with_curve(TrackKind::Straight, fallback),
            Track::Circular(curve) => with_curve(TrackKind::Circular, curve),
            Track::Transition(layout) => Self {
                lead_in: layout.lead_in,
                entry_transition: layout.entry_transition,
                curve_continues: layout.curve_length.is_none(),
                curve_length: layout.curve_length.unwrap_or(curve_length),
                exit_transition: layout.exit_transition,
                shape: layout.shape,
                ..with_curve(TrackKind::Transition, layout.curve)
            },
        }
    }

    /// The track of the current kind.
    pub fn track(&self) -> Track {
        let curve = CurveGeometry {
            radius: self.radius,
            superelevation: self.superelevation,
            rail_centre_distance: self.rail_centre_distance,
        };
        match self.kind {
            TrackKind::Straight => Track::Straight,
            TrackKind::Circular => Track::Circular(curve),
            TrackKind::Transition => Track::Transition(CurveLayout {
                curve,
                lead_in: self.lead_in,
                entry_transition: self.entry_transition,
                curve_length: (!self.curve_continues).then_some(self.curve_length),
                exit_transition: self.exit_transition,
                shape: self.shape,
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

/// A Real parameter of the FMU: the row that declares it, in the table of the record that holds
/// its value (the vehicle's [`VEHICLE_PARAMETERS`], the disturbance's
/// [`DISTURBANCE_PARAMETERS`], the irregularity's [`IRREGULARITY_PARAMETERS`], or
/// [`RUN_PARAMETERS`] for the other parts of a run).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RealParameter {
    /// [`VEHICLE_PARAMETERS`]`[k]`, a field of [`FmuParameters::vehicle`].
    Vehicle(usize),
    /// [`RUN_PARAMETERS`]`[k]`, a field of [`FmuParameters`].
    Run(usize),
    /// [`DISTURBANCE_PARAMETERS`]`[k]`, a field of [`FmuParameters::disturbance`].
    Disturbance(usize),
    /// [`IRREGULARITY_PARAMETERS`]`[k]`, a field of [`FmuParameters::irregularity`].
    Irregularity(usize),
}

/// The declaration fields that do not depend on the record.
struct Declared {
    path: &'static str,
    unit: Unit,
    range: Range,
    description: &'static str,
}

impl RealParameter {
    fn declared(self) -> Declared {
        fn of<T>(row: &Real<T>) -> Declared {
            Declared {
                path: row.path,
                unit: row.unit,
                range: row.range,
                description: row.description,
            }
        }
        match self {
            RealParameter::Vehicle(k) => of(&VEHICLE_PARAMETERS[k]),
            RealParameter::Run(k) => of(&RUN_PARAMETERS[k]),
            RealParameter::Disturbance(k) => of(&DISTURBANCE_PARAMETERS[k]),
            RealParameter::Irregularity(k) => of(&IRREGULARITY_PARAMETERS[k]),
        }
    }

    /// Structured name, the path in the parameter file, e.g. `vehicle.wheelset.mass`.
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
        match self {
            RealParameter::Vehicle(k) => (VEHICLE_PARAMETERS[k].get)(&parameters.vehicle),
            RealParameter::Run(k) => (RUN_PARAMETERS[k].get)(parameters),
            RealParameter::Disturbance(k) => {
                (DISTURBANCE_PARAMETERS[k].get)(&parameters.disturbance)
            }
            RealParameter::Irregularity(k) => {
                (IRREGULARITY_PARAMETERS[k].get)(&parameters.irregularity)
            }
        }
    }

    /// Writes the value.
    pub fn set(self, parameters: &mut FmuParameters, value: f64) {
        match self {
            RealParameter::Vehicle(k) => {
                (VEHICLE_PARAMETERS[k].set)(&mut parameters.vehicle, value)
            }
            RealParameter::Run(k) => (RUN_PARAMETERS[k].set)(parameters, value),
            RealParameter::Disturbance(k) => {
                (DISTURBANCE_PARAMETERS[k].set)(&mut parameters.disturbance, value)
            }
            RealParameter::Irregularity(k) => {
                (IRREGULARITY_PARAMETERS[k].set)(&mut parameters.irregularity, value)
            }
        }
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

const MODULUS: Range = Range::positive("a modulus of elasticity");
const POISSON: Range = Range::between(
    0.0,
    0.4999,
    "below 0.5, the incompressible limit, where Kalker's coefficients and G = E/(2(1 + ν)) are \
     no longer those of an elastic solid (steel 0.3)",
);
const INCLINATION: Range = Range::between(-0.2, 0.2, "a rail inclination (1:40 = 0.025) or none");
const WHEEL_RADIUS: Range = Range::between(0.1, 1.0, "a railway wheel's radius");
const GAUGE: Range = Range::between(0.5, 2.0, "a railway gauge (narrow to broad)");
const LENGTH: Range = Range::non_negative("a length along the track");
const COEFFICIENT: Range = Range::between(
    -MAX_COEFFICIENT_MAGNITUDE,
    MAX_COEFFICIENT_MAGNITUDE,
    "an aerodynamic coefficient of a railway vehicle",
);
const STEP: Range = Range::between(STEP_RANGE.0, STEP_RANGE.1, "a step of the adaptive method");

/// The Real parameters of a run that are not the vehicle's or the disturbance's, in
/// `<ModelVariables>` order. Their consistency (the geometry against the profiles, the radius
/// against the kind of track) is checked by [`Configuration::validate`] and the model build.
pub const RUN_PARAMETERS: &[Real<FmuParameters>] = &[
    real!(
        FmuParameters,
        "contact.material.young_modulus",
        Pascal,
        MODULUS,
        "E: Young's modulus of wheel and rail",
        contact.material.young_modulus_pa
    ),
    real!(
        FmuParameters,
        "contact.material.poisson_ratio",
        One,
        POISSON,
        "nu: Poisson's ratio of wheel and rail (below 0.5)",
        contact.material.poisson_ratio
    ),
    real!(
        FmuParameters,
        "contact.material.shear_modulus",
        Pascal,
        MODULUS,
        "G: shear modulus of wheel and rail (Eq. (4))",
        contact.material.shear_modulus_pa
    ),
    real!(
        FmuParameters,
        "contact.friction_coefficient",
        One,
        Range::positive_up_to(1.0, "a friction coefficient (dry steel on steel 0.3-0.5)"),
        "f: wheel-rail friction coefficient (Eq. (7)), in (0, 1]",
        contact.friction_coefficient
    ),
    real!(
        FmuParameters,
        "profiles.rail_file_inclination",
        One,
        INCLINATION,
        "inclination (slope) that rail profile files already have; builtin rails know their own",
        profiles.rail_file_inclination
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.track_gauge",
        Metre,
        GAUGE,
        "track gauge between the gauge faces",
        wheelset_geometry.track_gauge
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.gauge_measuring_depth",
        Metre,
        Range::between(0.0, 0.05, "below the rail top, within the rail head"),
        "depth below the rail top at which the gauge is measured",
        wheelset_geometry.gauge_measuring_depth
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.flange_back_spacing",
        Metre,
        Range::between(0.4, 2.0, "a wheelset's back-to-back distance"),
        "distance between the flange backs of the two wheels",
        wheelset_geometry.flange_back_spacing
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.tape_circle_offset",
        Metre,
        Range::between(0.0, 0.2, "within a wheel's width"),
        "lateral distance from a wheel's flange back to its tape circle",
        wheelset_geometry.tape_circle_offset
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.wheel_radius_left",
        Metre,
        WHEEL_RADIUS,
        "radius of the left wheel at its tape circle",
        wheelset_geometry.wheel_radius_left
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.wheel_radius_right",
        Metre,
        WHEEL_RADIUS,
        "radius of the right wheel at its tape circle",
        wheelset_geometry.wheel_radius_right
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.rail_inclination",
        One,
        INCLINATION,
        "inclination of the rails in the track as a slope (1:40 = 0.025)",
        wheelset_geometry.rail_inclination
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.contact_model.axle_load",
        Newton,
        Range::positive_up_to(1e6, "a railway axle load"),
        "W: reference axle load of the quasi-elastic contact table, (0, 1e6] N",
        contact_model.quasi_elastic.axle_load
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.contact_model.left_load_share",
        One,
        Range::between(0.1, 0.9, "both wheels carry load"),
        "s: share of the reference load on the left wheel (quasi-elastic contact)",
        contact_model.quasi_elastic.left_load_share
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.contact_model.young_modulus",
        Pascal,
        Range::between(1e9, 1e12, "a metal's modulus of elasticity"),
        "E: Young's modulus of the quasi-elastic contact table",
        contact_model.quasi_elastic.young_modulus
    ),
    real!(
        FmuParameters,
        "wheelset_geometry.contact_model.poisson_ratio",
        One,
        POISSON,
        "nu: Poisson's ratio of the quasi-elastic contact table (below 0.5)",
        contact_model.quasi_elastic.poisson_ratio
    ),
    real!(
        FmuParameters,
        "contact_table.half_width",
        Metre,
        Range::between(
            10.0 * MIN_TABLE_STEP,
            MAX_TABLE_HALF_WIDTH,
            "at least ten table steps, at most the flange's reach"
        ),
        "largest lateral wheelset displacement tabulated on either side; beyond it a step is discarded",
        contact_table.half_width
    ),
    real!(
        FmuParameters,
        "contact_table.step",
        Metre,
        Range::between(
            MIN_TABLE_STEP,
            MAX_TABLE_STEP,
            "fine enough for the contact jumps, coarse enough to bound the table"
        ),
        "grid step of the contact table",
        contact_table.step
    ),
    real!(
        FmuParameters,
        "track.radius",
        Metre,
        Range::finite("either sign; |R| >= 100 m is checked with the kind of track"),
        "R: signed curve radius, + = curve to the right, |R| >= 100 m (kinds circular, transition)",
        track.radius
    ),
    real!(
        FmuParameters,
        "track.superelevation",
        Metre,
        Range::between(
            -MAX_SUPERELEVATION,
            MAX_SUPERELEVATION,
            "a railway's superelevation"
        ),
        "h: height of the outer rail above the inner rail",
        track.superelevation
    ),
    real!(
        FmuParameters,
        "track.rail_centre_distance",
        Metre,
        GAUGE,
        "2 d0: distance between the rail centres over which the superelevation is measured",
        track.rail_centre_distance
    ),
    real!(
        FmuParameters,
        "track.lead_in",
        Metre,
        LENGTH,
        "straight from s = 0 to the entry transition (kind transition)",
        track.lead_in
    ),
    real!(
        FmuParameters,
        "track.entry_transition",
        Metre,
        LENGTH,
        "length of the entry transition (kind transition)",
        track.entry_transition
    ),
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
        "track.exit_transition",
        Metre,
        LENGTH,
        "length of the exit transition (kind transition, track.curve_continues false)",
        track.exit_transition
    ),
    real!(
        FmuParameters,
        "aero.coefficients.lift",
        One,
        COEFFICIENT,
        "C_L: lift coefficient, + = upwards (aero.case custom)",
        aero.coefficients.lift
    ),
    real!(
        FmuParameters,
        "aero.coefficients.side",
        One,
        COEFFICIENT,
        "C_C: side force coefficient, + = towards +y (aero.case custom)",
        aero.coefficients.side
    ),
    real!(
        FmuParameters,
        "aero.coefficients.roll",
        One,
        COEFFICIENT,
        "C_Mx: roll moment coefficient (aero.case custom; sign per aero.moment_signs)",
        aero.coefficients.roll
    ),
    real!(
        FmuParameters,
        "aero.coefficients.pitch",
        One,
        COEFFICIENT,
        "C_My: pitch moment coefficient (aero.case custom)",
        aero.coefficients.pitch
    ),
    real!(
        FmuParameters,
        "aero.coefficients.yaw",
        One,
        COEFFICIENT,
        "C_Mz: yaw moment coefficient (aero.case custom; sign per aero.moment_signs)",
        aero.coefficients.yaw
    ),
    real!(
        FmuParameters,
        "aero.air_density",
        KilogramPerCubicMetre,
        Range::between(0.1, 2.0, "air from high altitude to cold sea level"),
        "rho: air density (Eq. (11))",
        aero.parameters.air_density
    ),
    real!(
        FmuParameters,
        "aero.reference_area",
        SquareMetre,
        Range::positive_up_to(100.0, "Eq. (11) needs A > 0; a car body's cross-section"),
        "A: reference area of the coefficients (Eq. (11))",
        aero.parameters.reference_area
    ),
    real!(
        FmuParameters,
        "aero.reference_length",
        Metre,
        Range::between(0.01, 100.0, "Eq. (11) needs L > 0; a car body's length"),
        "L: reference length of the moment coefficients (Eq. (11))",
        aero.parameters.reference_length
    ),
    real!(
        FmuParameters,
        "integrator.step",
        Second,
        Range::between(MIN_RK4_STEP, MAX_RK4_STEP, "a step the RK4 method stays stable with"),
        "step of the RK4 method (the paper: 1 ms); a communication step that is not a multiple ends with a shorter step",
        integrator.step
    ),
    real!(
        FmuParameters,
        "integrator.relative_tolerance",
        One,
        Range::between(
            RELATIVE_TOLERANCE_RANGE.0,
            RELATIVE_TOLERANCE_RANGE.1,
            "above rounding, below a meaningless error"
        ),
        "relative tolerance per state of the adaptive method",
        integrator.tolerances.relative
    ),
    real!(
        FmuParameters,
        "integrator.absolute_tolerance",
        One,
        Range::between(
            ABSOLUTE_TOLERANCE_RANGE.0,
            ABSOLUTE_TOLERANCE_RANGE.1,
            "above rounding, below a meaningless error"
        ),
        "absolute tolerance per state of the adaptive method, a number applied in each state's \
         SI unit (m, rad, m/s, rad/s): unit 1 because one value serves states of four units",
        integrator.tolerances.absolute
    ),
    real!(
        FmuParameters,
        "integrator.max_step",
        Second,
        STEP,
        "largest step of the adaptive method",
        integrator.tolerances.max_step
    ),
    real!(
        FmuParameters,
        "integrator.min_step",
        Second,
        STEP,
        "smallest step of the adaptive method before a step is discarded",
        integrator.tolerances.min_step
    ),
];

/// Number of Real parameters.
pub const REAL_PARAMETER_COUNT: usize = VEHICLE_PARAMETERS.len()
    + RUN_PARAMETERS.len()
    + DISTURBANCE_PARAMETERS.len()
    + IRREGULARITY_PARAMETERS.len();

/// The Real parameters, in `<ModelVariables>` order: the vehicle's, the other parts of the run,
/// the disturbance, the irregularity.
pub const REAL_PARAMETERS: [RealParameter; REAL_PARAMETER_COUNT] = real_parameters();

const fn real_parameters() -> [RealParameter; REAL_PARAMETER_COUNT] {
    let mut out = [RealParameter::Run(0); REAL_PARAMETER_COUNT];
    let mut n = 0;
    let mut k = 0;
    while k < VEHICLE_PARAMETERS.len() {
        out[n] = RealParameter::Vehicle(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < RUN_PARAMETERS.len() {
        out[n] = RealParameter::Run(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < DISTURBANCE_PARAMETERS.len() {
        out[n] = RealParameter::Disturbance(k);
        n += 1;
        k += 1;
    }
    k = 0;
    while k < IRREGULARITY_PARAMETERS.len() {
        out[n] = RealParameter::Irregularity(k);
        n += 1;
        k += 1;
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
        get: |parameters| value_of(&TRANSITION_SHAPES, parameters.track.shape),
        set: |parameters, value| {
            parameters.track.shape =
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
