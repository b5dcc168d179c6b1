//! The equations of motion of the whole vehicle (paper Appendix A, (A1)–(A14)) as a first-order
//! system `ẋ = f(t, x, u)` over the [`State`] of [`super::state`]: four wheelsets with the
//! contact of [`super::wheelset`], two bogie frames and the car body on the suspension of
//! [`super::suspension`], on the track of [`crate::track`] under the aerodynamic loads of
//! [`crate::aero`].
//!
//! Every body's coordinates are measured in the canted track frame at its own position along
//! the track, which moves with the speed V, turns with the curvature and rolls with the cant.
//! The d'Alembert terms of that frame (exact in the cant angle φ_ra):
//! - lateral: `m·(V²κ·cos φ_ra − g·sin φ_ra + h·φ̈_ra)` with h the height of the body's
//!   centre of gravity above the rails ((A1), (A3), (A8));
//! - vertical: `−m·(g·cos φ_ra + V²κ·sin φ_ra)`, of which the static `−m·g` is carried by the
//!   suspension preloads (so `−m·(g·(cos φ_ra − 1) + V²κ·sin φ_ra)` acts on frames and body);
//! - roll: the track roll acceleration, `I_x·(φ̈ + φ̈_ra) = M_x` ((A5), (A10));
//! - yaw: the track turns at −κV, so `I_z·ψ̈ = M_z + I_z·(V·dκ/dt + κ·dV/dt)` ((A2), (A6),
//!   (A11): the paper's `I_z·v·d(1/R)/dt` plus the speed-change term).
//!
//! The state carries the distance travelled s (53rd state, rate V) after the paper's 52.
//!
//! Evaluation cost (`railhunt bench`, `rhs_ns`): the track quantities of a straight or circular
//! track are computed once in [`VehicleModel::new`]; the suspension is one sparse linear map
//! compiled from its elements ([`Suspension::forces_with_massless_series`]); the four
//! wheelsets are solved together so that their normal-force iterations overlap
//! ([`super::wheelset`]). Nothing is cached between calls and nothing is allocated.

use std::fmt;

#[cfg(target_arch = "x86_64")]
use super::instruction_set::Avx2FmaPresent;
use super::instruction_set::InstructionSet;
use super::parameters::{ParameterError, VehicleParameters};
use super::rails::{self, ContactOnRails};
use super::state::{index, State, STATE_COUNT, STATE_TABLE};
use super::suspension::{
    coordinate, curve_offsets, uniform_curve_offsets, Coordinates, Suspension, SuspensionInputs,
    UniformCurveMap, COORDINATE_COUNT, SERIES_COUNT,
};
use super::wheel_rail::{InvalidSample, WheelRailContact};
pub use super::wheelset::NormalForceStart;
use super::wheelset::{
    self, WheelContact, WheelsetFailure, WheelsetMotion, WheelsetProperties, WheelsetSolution,
};
use crate::aero::{AeroError, AeroLoads, AeroModel, AeroParameters};
use crate::irregularity::along_track::{RailMotion, TrackIrregularity};
use crate::irregularity::RailDisplacements;
use crate::track::{Track, TrackError, TrackPoint, VehicleTrackPoints};

/// Relative tolerance of the normal-force iteration, as a fraction of the static axle load.
pub const NORMAL_FORCE_TOLERANCE: f64 = 1e-9;

/// The inputs of the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Running speed V, m/s; must be finite and > 0.
    pub speed: f64,
    /// dV/dt, m/s²; must be finite.
    pub speed_rate: f64,
    /// Crosswind speed U, m/s, positive = centrifugal = towards +y; must be finite.
    pub crosswind: f64,
    /// The rails under wheelsets 1–4 as a track model gives them (the FMU's track inputs), in
    /// addition to the model's own irregularity; `None`: the design track (and nothing to
    /// check or add in the right-hand side). Must be finite.
    pub rails: Option<[RailMotion; 4]>,
}

impl Inputs {
    /// Constant speed `speed` (m/s) and crosswind `crosswind` (m/s): dV/dt = 0.
    pub const fn steady(speed: f64, crosswind: f64) -> Inputs {
        Inputs {
            speed,
            speed_rate: 0.0,
            crosswind,
            rails: None,
        }
    }
}

/// How fast the inputs change over an advance: the inputs at time t are those set at the
/// start t₀ of the advance plus these rates times (t − t₀) (first-order interpolation, FMI's
/// `fmi2SetRealInputDerivatives`). All zero: the inputs are held.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputRates {
    /// dV/dt, m/s² (also the `speed_rate` the equations see).
    pub speed: f64,
    /// dU/dt, m/s².
    pub crosswind: f64,
    /// Per wheelset: the rate of the rails' displacements (`position`, m/s) and of their rates
    /// (`velocity`, m/s², which is then also the rails' acceleration); `acceleration` unused.
    /// `None`: the rails do not move.
    pub rails: Option<[RailMotion; 4]>,
}

impl InputRates {
    /// Whether every rate is zero (the inputs are held).
    pub fn is_zero(&self) -> bool {
        *self == InputRates::default()
    }

    /// The inputs `elapsed` seconds after `inputs` were set.
    pub fn inputs_after(&self, inputs: &Inputs, elapsed: f64) -> Inputs {
        let mut moved = Inputs {
            speed: inputs.speed + self.speed * elapsed,
            speed_rate: self.speed,
            crosswind: inputs.crosswind + self.crosswind * elapsed,
            rails: inputs.rails,
        };
        let Some(rates) = &self.rails else {
            return moved;
        };
        let rails = moved.rails.get_or_insert([RailMotion::ZERO; 4]);
        for (rails, rates) in rails.iter_mut().zip(rates) {
            let step = |value: &mut RailDisplacements, rate: &RailDisplacements| {
                *value = value.plus(&RailDisplacements {
                    left_lateral: rate.left_lateral * elapsed,
                    left_vertical: rate.left_vertical * elapsed,
                    right_lateral: rate.right_lateral * elapsed,
                    right_vertical: rate.right_vertical * elapsed,
                });
            };
            step(&mut rails.position, &rates.position);
            step(&mut rails.velocity, &rates.velocity);
            rails.acceleration = rails.acceleration.plus(&rates.velocity);
        }
        moved
    }
}

/// Why a model could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelBuildError {
    /// A vehicle parameter is out of range.
    Parameters(ParameterError),
    /// A track parameter is out of range.
    Track(TrackError),
    /// An aerodynamic parameter is out of range.
    Aero(AeroError),
}

impl fmt::Display for ModelBuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Parameters(error) => write!(f, "vehicle parameters: {error}"),
            Self::Track(error) => write!(f, "track: {error}"),
            Self::Aero(error) => write!(f, "aerodynamics: {error}"),
        }
    }
}

impl std::error::Error for ModelBuildError {}

/// Why the right-hand side could not be evaluated. Wheelsets are numbered 1–4 as in the paper.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelFailure {
    /// An input is NaN, infinite or out of range.
    InvalidInput {
        /// Time, s.
        time: f64,
        /// Name of the input.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A state is NaN or infinite.
    NonFiniteState {
        /// Time, s.
        time: f64,
        /// Index into the state vector (its name is `STATE_TABLE[index].name`).
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A wheelset has moved beyond the tabulated contact (flange climbing beyond the table).
    OutsideContactTable {
        /// Time, s.
        time: f64,
        /// Wheelset 1–4.
        wheelset: usize,
        /// Its lateral displacement, m.
        lateral_displacement: f64,
        /// The tabulated range, m.
        range: (f64, f64),
    },
    /// The Newton iteration on a wheelset's normal forces did not converge.
    NormalForcesNotConverged {
        /// Time, s.
        time: f64,
        /// Wheelset 1–4.
        wheelset: usize,
        /// Size of the last correction, N.
        correction: f64,
    },
    /// A wheelset reached a contact-table sample without a usable Hertz contact.
    InvalidContact {
        /// Time, s.
        time: f64,
        /// Wheelset 1–4.
        wheelset: usize,
        /// The sample.
        sample: InvalidSample,
    },
    /// A wheelset's lateral, vertical and roll equations are singular in (ÿ, N_L, N_R).
    SingularContact {
        /// Time, s.
        time: f64,
        /// Wheelset 1–4.
        wheelset: usize,
    },
    /// A wheelset has run beyond the track irregularity (which is never extrapolated).
    OutsideIrregularity {
        /// Time, s.
        time: f64,
        /// Wheelset 1–4.
        wheelset: usize,
        /// Its distance along the irregularity, m.
        distance: f64,
        /// The distances the irregularity covers, m.
        range: (f64, f64),
    },
}

impl fmt::Display for ModelFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput {
                time,
                name,
                value,
                allowed,
            } => write!(
                f,
                "t = {time} s: input {name} = {value} is invalid: {allowed}"
            ),
            Self::NonFiniteState { time, index, value } => write!(
                f,
                "t = {time} s: state {} = {value} is not finite",
                STATE_TABLE[*index].name
            ),
            Self::OutsideContactTable {
                time,
                wheelset,
                lateral_displacement,
                range,
            } => write!(
                f,
                "t = {time} s: wheelset {wheelset} left the contact table: lateral displacement \
                 {:.3} mm outside [{:.3}, {:.3}] mm (flange climb or derailment)",
                lateral_displacement * 1e3,
                range.0 * 1e3,
                range.1 * 1e3
            ),
            Self::NormalForcesNotConverged {
                time,
                wheelset,
                correction,
            } => write!(
                f,
                "t = {time} s: the normal forces of wheelset {wheelset} did not converge (last \
                 correction {correction:e} N)"
            ),
            Self::InvalidContact {
                time,
                wheelset,
                sample,
            } => write!(f, "t = {time} s: wheelset {wheelset}: {sample}"),
            Self::SingularContact { time, wheelset } => write!(
                f,
                "t = {time} s: the contact equations of wheelset {wheelset} are singular"
            ),
            Self::OutsideIrregularity {
                time,
                wheelset,
                distance,
                range,
            } => write!(
                f,
                "t = {time} s: wheelset {wheelset} reached {distance:.3} m, beyond the track \
                 irregularity, which covers {:.3} to {:.3} m (make the irregularity longer or \
                 the run shorter)",
                range.0, range.1
            ),
        }
    }
}

impl std::error::Error for ModelFailure {}

/// One wheel's contact for output, with the safety quotients.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelDiagnostics {
    /// Normal force, creepages, creep forces and contact geometry.
    pub contact: WheelContact,
    /// Q: lateral force of the wheel on the rail in the track plane, positive outwards (away
    /// from the track centre: +y for the left rail, −y for the right), N.
    pub lateral_force_on_rail: f64,
    /// P: force of the wheel on the rail normal to the track plane, positive downwards, N.
    pub vertical_force_on_rail: f64,
    /// Derailment quotient Q/P (0 for a lifted wheel).
    pub derailment_quotient: f64,
    /// Wheel unloading (P0 − P)/P0 with P0 the static wheel load; 1 = fully unloaded.
    pub unloading_ratio: f64,
}

/// One wheelset for output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetDiagnostics {
    /// Roll φ_w relative to the track plane from the contact table, rad.
    pub roll: f64,
    /// Vertical displacement z_w from the centred position, m.
    pub vertical_displacement: f64,
    /// ÿ_w, m/s².
    pub lateral_acceleration: f64,
    /// ψ̈_w, rad/s².
    pub yaw_acceleration: f64,
    /// Newton iterations used for the normal forces.
    pub iterations: usize,
    /// ΣY: the sum of the lateral forces of both wheels on the rails, in the track frame,
    /// positive to the left (+y), N (EN 14363's sum of guiding forces).
    pub guiding_force_sum: f64,
    /// Lateral acceleration of the bogie frame above the wheelset, `ÿ_t ± l_p·ψ̈_t` (relative
    /// to the track frame, without the steady curving terms of that frame), m/s².
    pub frame_lateral_acceleration: f64,
    /// The rails under the wheelset (zero on the design track).
    pub rails: RailMotion,
    /// Left wheel.
    pub left: WheelDiagnostics,
    /// Right wheel.
    pub right: WheelDiagnostics,
}

/// Everything the right-hand side computes besides the derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Diagnostics {
    /// Wheelsets 1–4 (index 0–3).
    pub wheelsets: [WheelsetDiagnostics; 4],
    /// Aerodynamic loads on the car body.
    pub aero: AeroLoads,
    /// Number of wheels whose rigid contact would have needed a negative normal force.
    pub lifted_wheels: usize,
}

/// Mass properties of a frame or the car body.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RigidBody {
    mass: f64,
    roll_inertia: f64,
    pitch_inertia: f64,
    yaw_inertia: f64,
    cg_height: f64,
}

impl RigidBody {
    /// Accelerations (ÿ, z̈, φ̈, ψ̈, β̈) from the generalized forces `forces` (y, z, φ, ψ, β),
    /// with the track-frame terms at `track` (whose cant has the sine and cosine `cant_trig`).
    #[inline]
    fn accelerations(
        &self,
        forces: &[f64],
        track: &TrackPoint,
        (sin_cant, cos_cant): (f64, f64),
        speed: f64,
        speed_rate: f64,
        gravity: f64,
    ) -> [f64; 5] {
        let centripetal = speed * speed * track.curvature;
        let lateral = self.mass
            * (centripetal * cos_cant - gravity * sin_cant + self.cg_height * track.cant_accel);
        let vertical = -self.mass * (gravity * (cos_cant - 1.0) + centripetal * sin_cant);
        [
            (forces[coordinate::Y] + lateral) / self.mass,
            (forces[coordinate::Z] + vertical) / self.mass,
            forces[coordinate::PHI] / self.roll_inertia - track.cant_accel,
            forces[coordinate::PSI] / self.yaw_inertia
                + speed * track.curvature_rate
                + track.curvature * speed_rate,
            forces[coordinate::BETA] / self.pitch_inertia,
        ]
    }
}

/// What a track that is the same everywhere (straight or circular) gives every evaluation,
/// prepared once: the track quantities at the bodies with the sine and cosine of the cant, and
/// the suspension's map with the constant curve offsets folded in.
#[derive(Debug, Clone)]
struct UniformTrack {
    points: VehicleTrackPoints,
    trig: (f64, f64),
    curve_map: UniformCurveMap,
}

/// The vehicle model: parameters, suspension, contact, track and aerodynamics, prepared once.
#[derive(Debug, Clone)]
pub struct VehicleModel {
    parameters: VehicleParameters,
    suspension: Suspension,
    contact: WheelRailContact,
    track: Track,
    aero: AeroModel,
    aero_parameters: AeroParameters,
    wheelset: WheelsetProperties,
    frame: RigidBody,
    car_body: RigidBody,
    static_wheel_load: f64,
    /// The track on a track that is the same everywhere (straight or circular); `None` on a
    /// transition.
    uniform_track: Option<UniformTrack>,
    /// The rails' irregularity, `None` on the design track.
    irregularity: Option<TrackIrregularity>,
    /// The instructions the right-hand side runs with on this processor.
    instruction_set: InstructionSet,
}

/// Where and when the right-hand side is evaluated: the time, the state, the inputs and the
/// track under each body there, shared by the stages of [`VehicleModel::evaluate`].
struct EvaluationPoint<'a> {
    /// The instructions the evaluation runs with.
    instruction_set: InstructionSet,
    time: f64,
    state: &'a State,
    inputs: &'a Inputs,
    track: &'a BodyTrack,
    /// The rails under the wheelsets, `None` on the design track.
    rails: Option<&'a [RailMotion; 4]>,
    /// Where the normal-force iterations start.
    start: &'a NormalForceStart,
}

/// The track quantities at the bodies, with the sine and cosine of the cant at each.
struct BodyTrack {
    points: VehicleTrackPoints,
    car_body: (f64, f64),
    frames: [(f64, f64); 2],
    wheelsets: [(f64, f64); 4],
}

impl VehicleModel {
    /// Builds the model; validates the parameters, the track and the aerodynamics.
    ///
    /// The static loads follow from the masses (not from Appendix B's axle load W, which
    /// agrees with them within 0.5 %): so that the zero state is an exact equilibrium on
    /// straight level track.
    pub fn new(
        parameters: VehicleParameters,
        contact: WheelRailContact,
        track: Track,
        aero: AeroModel,
        aero_parameters: AeroParameters,
    ) -> Result<Self, ModelBuildError> {
        parameters.validate().map_err(ModelBuildError::Parameters)?;
        track.validate().map_err(ModelBuildError::Track)?;
        aero.validate().map_err(ModelBuildError::Aero)?;
        aero_parameters.validate().map_err(ModelBuildError::Aero)?;
        let suspension = Suspension::new(&parameters);
        let gravity = parameters.gravity;
        let w = &parameters.wheelset;
        let static_suspension_load = 2.0 * suspension.primary_static_load();
        let static_wheel_load = 0.5 * (w.mass * gravity + static_suspension_load);
        let wheelset = WheelsetProperties {
            mass: w.mass,
            roll_inertia: w.roll_inertia,
            spin_inertia: w.spin_inertia,
            yaw_inertia: w.yaw_inertia,
            centre_height: contact.centred_axle_height(),
            gravity,
            static_suspension_load,
            static_normal_force_cube_root: (static_wheel_load
                / contact.centred_contact_angle().cos())
            .cbrt(),
            tolerance: NORMAL_FORCE_TOLERANCE * 2.0 * static_wheel_load,
            tape_circle_lateral: contact.tape_circle_lateral(),
            spin_radius: contact.centred_rolling_radius(),
            friction: contact.friction_coefficient(),
        };
        let t = &parameters.bogie_frame;
        let frame = RigidBody {
            mass: t.mass,
            roll_inertia: t.roll_inertia,
            pitch_inertia: t.pitch_inertia,
            yaw_inertia: t.yaw_inertia,
            cg_height: t.cg_height_above_rail,
        };
        let c = &parameters.car_body;
        let car_body = RigidBody {
            mass: c.mass,
            roll_inertia: c.roll_inertia,
            pitch_inertia: c.pitch_inertia,
            yaw_inertia: c.yaw_inertia,
            cg_height: c.cg_height_above_rail,
        };
        let uniform_track = match track {
            Track::Straight | Track::Circular(_) => {
                // Every body sees the same point and the same curve offsets at any s and speed.
                let (secondary_half_length, primary_half_length) = (
                    parameters.secondary.half_bogie_distance,
                    parameters.primary.half_wheelbase,
                );
                let points =
                    track.vehicle_points(0.0, 1.0, 0.0, secondary_half_length, primary_half_length);
                let at_unit_speed = curve_offsets(
                    &track,
                    0.0,
                    1.0,
                    &points,
                    secondary_half_length,
                    primary_half_length,
                );
                Some(UniformTrack {
                    points,
                    trig: wheelset::cant_sin_cos(points.car_body.cant),
                    curve_map: suspension
                        .fold_uniform_curve(&uniform_curve_offsets(&at_unit_speed)),
                })
            }
            Track::Transition(_) => None,
        };
        Ok(Self {
            uniform_track,
            irregularity: None,
            instruction_set: InstructionSet::detect(),
            parameters,
            suspension,
            contact,
            track,
            aero,
            aero_parameters,
            wheelset,
            frame,
            car_body,
            static_wheel_load,
        })
    }

    /// The normal-force iteration's tolerance, N ([`NORMAL_FORCE_TOLERANCE`] of the static
    /// axle load).
    #[cfg(test)]
    pub(crate) fn normal_force_tolerance(&self) -> f64 {
        self.wheelset.tolerance
    }

    /// The model with the curve offsets evaluated at every right-hand side also on a straight
    /// or circular track, as on a transition: the reference of the folded offsets' test.
    #[cfg(test)]
    pub(crate) fn with_curve_offsets_per_evaluation(mut self) -> Self {
        self.uniform_track = None;
        self
    }

    /// The model with the normal-force iteration's tolerance `tolerance`, N: the tests'
    /// reference solutions, iterated to round-off.
    #[cfg(test)]
    pub(crate) fn with_normal_force_tolerance(mut self, tolerance: f64) -> Self {
        self.wheelset.tolerance = tolerance;
        self
    }

    /// The same model on a track whose rails follow `irregularity`. The irregularity's
    /// distance is that of the leading wheelset: at the state's distance s wheelset 1 meets
    /// the irregularity at s, the others at s less their distance behind it
    /// ([`VehicleModel::irregularity_distances`]).
    pub fn with_irregularity(mut self, irregularity: TrackIrregularity) -> Self {
        self.irregularity = Some(irregularity);
        self
    }

    /// The track irregularity, if any.
    pub fn irregularity(&self) -> Option<&TrackIrregularity> {
        self.irregularity.as_ref()
    }

    /// Where wheelsets 1–4 meet the irregularity when the vehicle has travelled `distance`
    /// (the state's s), m: wheelset 1 at s, wheelset 2 one wheelbase 2·l_p behind, wheelset 3
    /// the bogie distance 2·l_s behind and wheelset 4 both behind.
    pub fn irregularity_distances(&self, distance: f64) -> [f64; 4] {
        let bogies = 2.0 * self.parameters.secondary.half_bogie_distance;
        let wheelbase = 2.0 * self.parameters.primary.half_wheelbase;
        [
            distance,
            distance - wheelbase,
            distance - bogies,
            distance - bogies - wheelbase,
        ]
    }

    /// Whether the rails can leave their design position (an irregularity or track inputs):
    /// only then is [`VehicleModel::rails_at`] evaluated, so the design track's right-hand side
    /// neither computes nor moves any rail values.
    #[inline]
    fn has_rails(&self, inputs: &Inputs) -> bool {
        self.irregularity.is_some() || inputs.rails.is_some()
    }

    /// The rails under the four wheelsets at the state's distance `distance`: the
    /// irregularity's plus the inputs', written into `rails` (in place: the right-hand side
    /// moves no more than it must).
    #[inline(always)]
    fn rails_at(
        &self,
        time: f64,
        distance: f64,
        inputs: &Inputs,
        rails: &mut [RailMotion; 4],
    ) -> Result<(), ModelFailure> {
        let Some(irregularity) = &self.irregularity else {
            *rails = inputs.rails.unwrap_or([RailMotion::ZERO; 4]);
            return Ok(());
        };
        let distances = self.irregularity_distances(distance);
        for (i, (rail, &at)) in rails.iter_mut().zip(&distances).enumerate() {
            if !irregularity.covers(at) {
                return Err(ModelFailure::OutsideIrregularity {
                    time,
                    wheelset: i + 1,
                    distance: at,
                    range: irregularity.irregularity().range(),
                });
            }
            let track = irregularity.rails_within(at, inputs.speed, inputs.speed_rate);
            *rail = match &inputs.rails {
                Some(inputs) => track.plus(&inputs[i]),
                None => track,
            };
        }
        Ok(())
    }

    /// The vehicle parameters.
    pub fn parameters(&self) -> &VehicleParameters {
        &self.parameters
    }

    /// The assembled suspension.
    pub fn suspension(&self) -> &Suspension {
        &self.suspension
    }

    /// The wheel–rail contact.
    pub fn contact(&self) -> &WheelRailContact {
        &self.contact
    }

    /// The track.
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// The aerodynamic model and its parameters.
    pub fn aero(&self) -> (&AeroModel, &AeroParameters) {
        (&self.aero, &self.aero_parameters)
    }

    /// Static vertical wheel load P0 = (m_w·g + 2·P_p)/2, N: the total weight over eight.
    pub fn static_wheel_load(&self) -> f64 {
        self.static_wheel_load
    }

    /// Total weight of the vehicle (m_c + 2·m_t + 4·m_w)·g, N.
    pub fn total_weight(&self) -> f64 {
        self.parameters.total_mass() * self.parameters.gravity
    }

    /// The right-hand side: writes `ẋ = f(t, x, u)` into `derivatives`, with every wheel's
    /// normal-force iteration started from the static load. A pure function of its arguments
    /// (bit for bit reproducible, and the same on every processor whichever instructions it
    /// runs with: see `InstructionSet`); allocates nothing. The linearisations use it, so that
    /// their finite differences see a function of the state alone.
    pub fn derivatives(
        &self,
        time: f64,
        state: &State,
        inputs: &Inputs,
        derivatives: &mut State,
    ) -> Result<(), ModelFailure> {
        let mut start = NormalForceStart::default();
        self.derivatives_with(
            self.instruction_set,
            time,
            state,
            inputs,
            &mut start,
            derivatives,
        )
    }

    /// [`VehicleModel::derivatives`] with the normal-force iterations started from `start`
    /// (see [`NormalForceStart`]), which on success becomes this evaluation's last iterates,
    /// the start for the next evaluation (on failure it is left as it was). Started from the
    /// previous evaluation of an integration, the iteration takes about two Newton steps
    /// instead of three (`docs/performance.md`). The derivatives differ from those of any
    /// other start by no more than the accuracy of the normal forces through the equations
    /// of motion; a pure function of its arguments like [`VehicleModel::derivatives`].
    pub fn derivatives_from(
        &self,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &mut NormalForceStart,
        derivatives: &mut State,
    ) -> Result<(), ModelFailure> {
        self.derivatives_with(
            self.instruction_set,
            time,
            state,
            inputs,
            start,
            derivatives,
        )
    }

    /// The instructions [`VehicleModel::derivatives`] runs with on this processor.
    pub(crate) fn instruction_set(&self) -> InstructionSet {
        self.instruction_set
    }

    /// [`VehicleModel::derivatives_from`] with the instructions `instruction_set`.
    #[inline(always)]
    pub(crate) fn derivatives_with(
        &self,
        instruction_set: InstructionSet,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &mut NormalForceStart,
        derivatives: &mut State,
    ) -> Result<(), ModelFailure> {
        match instruction_set {
            InstructionSet::Baseline => self.derivatives_inline(
                InstructionSet::Baseline,
                time,
                state,
                inputs,
                start,
                derivatives,
            ),
            #[cfg(target_arch = "x86_64")]
            // SAFETY: the proof `present` exists only where the processor has both.
            InstructionSet::Avx2Fma(present) => unsafe {
                self.derivatives_avx2_fma(present, time, state, inputs, start, derivatives)
            },
        }
    }

    /// [`VehicleModel::derivatives_from`] compiled with AVX2 and FMA.
    ///
    /// # Safety
    /// The processor must have AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn derivatives_avx2_fma(
        &self,
        present: Avx2FmaPresent,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &mut NormalForceStart,
        derivatives: &mut State,
    ) -> Result<(), ModelFailure> {
        let instruction_set = InstructionSet::Avx2Fma(present);
        self.derivatives_inline(instruction_set, time, state, inputs, start, derivatives)
    }

    /// The body of [`VehicleModel::derivatives_from`], inlined (with what it calls) into each
    /// instruction set's entry point, so that all of it is compiled for that set.
    #[inline(always)]
    fn derivatives_inline(
        &self,
        instruction_set: InstructionSet,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &mut NormalForceStart,
        derivatives: &mut State,
    ) -> Result<(), ModelFailure> {
        let mut lookups = [ContactOnRails::default(); 4];
        let mut wheelsets = [WheelsetSolution::default(); 4];
        self.evaluate(
            instruction_set,
            time,
            state,
            inputs,
            start,
            derivatives,
            &mut lookups,
            &mut wheelsets,
        )?;
        for (cube_roots, solution) in start.cube_roots.iter_mut().zip(&wheelsets) {
            *cube_roots = solution.last_iterate;
        }
        Ok(())
    }

    /// Normal forces, creepages, creep forces, Q/P and wheel unloading of every wheel, and the
    /// aerodynamic loads, at the state `state`, with the normal-force iterations started from
    /// the static load (as [`VehicleModel::derivatives`]).
    pub fn diagnostics(
        &self,
        time: f64,
        state: &State,
        inputs: &Inputs,
    ) -> Result<Diagnostics, ModelFailure> {
        self.diagnostics_from(time, state, inputs, &NormalForceStart::default())
    }

    /// [`VehicleModel::diagnostics`] with the normal-force iterations started from `start`
    /// (as [`VehicleModel::derivatives_from`]; the start it would leave is not kept).
    pub fn diagnostics_from(
        &self,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &NormalForceStart,
    ) -> Result<Diagnostics, ModelFailure> {
        let mut derivatives = [0.0; STATE_COUNT];
        let mut lookups = [ContactOnRails::default(); 4];
        let mut wheelsets = [WheelsetSolution::default(); 4];
        let aero = self.evaluate(
            self.instruction_set,
            time,
            state,
            inputs,
            start,
            &mut derivatives,
            &mut lookups,
            &mut wheelsets,
        )?;
        let p0 = self.static_wheel_load;
        let wheel = |contact: &WheelContact, sigma: f64| {
            let q = -sigma * contact.lateral_force;
            let p = contact.vertical_force;
            WheelDiagnostics {
                contact: *contact,
                lateral_force_on_rail: q,
                vertical_force_on_rail: p,
                derailment_quotient: if p > 0.0 { q / p } else { 0.0 },
                unloading_ratio: (p0 - p) / p0,
            }
        };
        let mut diagnostics = Diagnostics {
            aero,
            ..Diagnostics::default()
        };
        let rails = if self.has_rails(inputs) {
            let mut rails = [RailMotion::ZERO; 4];
            self.rails_at(time, state[index::DISTANCE], inputs, &mut rails)?;
            Some(rails)
        } else {
            None
        };
        let half_wheelbase = self.parameters.primary.half_wheelbase;
        for (i, (solution, on_rails)) in wheelsets.iter().zip(&lookups).enumerate() {
            diagnostics.lifted_wheels += solution.wheels.iter().filter(|w| w.lifted).count();
            let lookup = &on_rails.lookup;
            let frame = i / 2;
            let ahead = if i % 2 == 0 {
                half_wheelbase
            } else {
                -half_wheelbase
            };
            let left = wheel(&solution.wheels[0], 1.0);
            let right = wheel(&solution.wheels[1], -1.0);
            diagnostics.wheelsets[i] = WheelsetDiagnostics {
                roll: lookup.contact.roll,
                vertical_displacement: lookup.contact.axle_height
                    - self.contact.centred_axle_height(),
                lateral_acceleration: solution.lateral_acceleration,
                yaw_acceleration: solution.yaw_acceleration,
                iterations: solution.iterations,
                // Outwards is +y on the left rail and −y on the right.
                guiding_force_sum: left.lateral_force_on_rail - right.lateral_force_on_rail,
                frame_lateral_acceleration: derivatives[index::rate(index::FRAME_Y[frame])]
                    + ahead * derivatives[index::rate(index::FRAME_PSI[frame])],
                rails: rails.map_or_else(RailMotion::default, |rails| rails[i]),
                left,
                right,
            };
        }
        Ok(diagnostics)
    }

    #[inline(always)]
    fn check_inputs(time: f64, state: &State, inputs: &Inputs) -> Result<(), ModelFailure> {
        let invalid = |name, value, allowed| ModelFailure::InvalidInput {
            time,
            name,
            value,
            allowed,
        };
        if !(inputs.speed.is_finite() && inputs.speed > 0.0) {
            return Err(invalid(
                "speed",
                inputs.speed,
                "the running speed must be finite and > 0 m/s",
            ));
        }
        if !inputs.speed_rate.is_finite() {
            return Err(invalid(
                "speed_rate",
                inputs.speed_rate,
                "the acceleration must be finite (m/s²)",
            ));
        }
        if !inputs.crosswind.is_finite() {
            return Err(invalid(
                "crosswind",
                inputs.crosswind,
                "the crosswind speed must be finite (m/s, + = centrifugal)",
            ));
        }
        if !time.is_finite() {
            return Err(invalid("time", time, "the time must be finite (s)"));
        }
        if let Some(rails) = inputs
            .rails
            .iter()
            .flatten()
            .find(|rails| !rails.is_finite())
        {
            let value = [rails.position, rails.velocity, rails.acceleration]
                .iter()
                .flat_map(|d| {
                    [
                        d.left_lateral,
                        d.left_vertical,
                        d.right_lateral,
                        d.right_vertical,
                    ]
                })
                .find(|x| !x.is_finite())
                .unwrap_or(f64::NAN);
            return Err(invalid(
                "rails",
                value,
                "the rails' displacements and rates must be finite (m, m/s)",
            ));
        }
        match state.iter().position(|value| !value.is_finite()) {
            Some(index) => Err(ModelFailure::NonFiniteState {
                time,
                index,
                value: state[index],
            }),
            None => Ok(()),
        }
    }

    /// The track quantities at the bodies for the car body at `s` (as
    /// [`Track::vehicle_points`]), with the sine and cosine of the cant at each body. On a
    /// straight or circular track they do not depend on `s`: every body sees the same point,
    /// and the relative tangent yaw angles are those of the circle, all computed once in
    /// [`VehicleModel::new`].
    #[inline(always)]
    fn body_track(&self, s: f64, speed: f64, speed_rate: f64) -> BodyTrack {
        let secondary_half_length = self.parameters.secondary.half_bogie_distance;
        let primary_half_length = self.parameters.primary.half_wheelbase;
        match &self.uniform_track {
            Some(uniform) => BodyTrack {
                points: uniform.points,
                car_body: uniform.trig,
                frames: [uniform.trig; 2],
                wheelsets: [uniform.trig; 4],
            },
            None => {
                let points = self.track.vehicle_points(
                    s,
                    speed,
                    speed_rate,
                    secondary_half_length,
                    primary_half_length,
                );
                let trig = |point: &TrackPoint| wheelset::cant_sin_cos(point.cant);
                BodyTrack {
                    car_body: trig(&points.car_body),
                    frames: [trig(&points.frames[0]), trig(&points.frames[1])],
                    wheelsets: [0, 1, 2, 3].map(|i| trig(&points.wheelsets[i])),
                    points,
                }
            }
        }
    }

    /// Writes the derivatives into `out`, the contacts and the solved wheelsets into `lookups`
    /// and `wheelsets`, with the normal-force iterations started from `start`; returns the
    /// aerodynamic loads. Three stages: the coordinates of
    /// every body ([`VehicleModel::gather_coordinates`]), the suspension and aerodynamic
    /// forces and the accelerations of the frames and the car body they give
    /// ([`VehicleModel::body_accelerations`], Eqs. (A3)–(A9)), and the wheelsets with their
    /// contact forces ([`VehicleModel::solve_wheelsets`], Eqs. (A1), (A2)).
    #[inline(always)]
    // The instruction set, the point, the start and three outputs written in place (no
    // copies of the contact records between the stages).
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        instruction_set: InstructionSet,
        time: f64,
        state: &State,
        inputs: &Inputs,
        start: &NormalForceStart,
        out: &mut State,
        lookups: &mut [ContactOnRails; 4],
        wheelsets: &mut [WheelsetSolution; 4],
    ) -> Result<AeroLoads, ModelFailure> {
        Self::check_inputs(time, state, inputs)?;
        let track = self.body_track(state[index::DISTANCE], inputs.speed, inputs.speed_rate);
        // Filled only off the design track, so that the design track's path writes no rails.
        let mut rails_on_track = None;
        if self.has_rails(inputs) {
            let rails = rails_on_track.insert([RailMotion::ZERO; 4]);
            self.rails_at(time, state[index::DISTANCE], inputs, rails)?;
        }
        let rails = rails_on_track.as_ref();
        let at = EvaluationPoint {
            instruction_set,
            time,
            state,
            inputs,
            track: &track,
            rails,
            start,
        };
        let mut suspension_inputs = SuspensionInputs::zero();
        self.gather_coordinates(&at, lookups, &mut suspension_inputs)?;
        let mut forces: Coordinates = [0.0; COORDINATE_COUNT];
        let aero = self.body_accelerations(&at, &mut suspension_inputs, &mut forces, out);
        self.solve_wheelsets(&at, lookups, &forces, wheelsets, out)?;
        Ok(aero)
    }

    /// The generalised coordinates and velocities of every body (the suspension's order,
    /// [`coordinate`]), written straight into the suspension's `inputs`: each wheelset's
    /// lateral displacement and yaw from the state, its vertical displacement and roll from the
    /// contact table at that displacement, relative to the rails on an irregular track
    /// ([`rails::lookup_on_rails`]; written to `lookups`, which come in at their default: zero
    /// rail kinematics), the five coordinates of the frames and the car body, and the series
    /// points.
    #[inline(always)]
    fn gather_coordinates(
        &self,
        at: &EvaluationPoint<'_>,
        lookups: &mut [ContactOnRails; 4],
        inputs: &mut SuspensionInputs,
    ) -> Result<(), ModelFailure> {
        let (time, state) = (at.time, at.state);
        let centred_height = self.contact.centred_axle_height();
        for (i, on_rails) in lookups.iter_mut().enumerate() {
            let y = state[index::WHEELSET_Y[i]];
            let y_rate = state[index::rate(index::WHEELSET_Y[i])];
            let outside =
                |error: crate::contact::table::OutOfTable| ModelFailure::OutsideContactTable {
                    time,
                    wheelset: i + 1,
                    lateral_displacement: error.lateral_displacement,
                    range: error.range,
                };
            // Rails exactly at their design position take the design track's path, so that
            // a zero irregularity gives the design track's results bit for bit.
            match at.rails.map(|rails| &rails[i]) {
                Some(rails) if !rails.is_zero() => {
                    rails::lookup_on_rails(&self.contact, y, y_rate, rails, on_rails)
                        .map_err(outside)?;
                }
                // Field by field: the design track's path moves no more than the lookup (the
                // kinematics are already zero).
                _ => {
                    on_rails.lookup = self.contact.lookup(y).map_err(outside)?;
                    on_rails.relative = [y, y];
                }
            }
            let (lookup, kinematics) = (&on_rails.lookup, &on_rails.kinematics);
            let base = coordinate::wheelset(i);
            let positions = inputs.positions_mut();
            positions[base + coordinate::Y] = y;
            positions[base + coordinate::Z] = lookup.contact.axle_height - centred_height;
            positions[base + coordinate::PHI] = lookup.contact.roll;
            positions[base + coordinate::PSI] = state[index::WHEELSET_PSI[i]];
            let velocities = inputs.body_velocities_mut();
            velocities[base + coordinate::Y] = y_rate;
            velocities[base + coordinate::Z] =
                lookup.height_derivatives[0] * y_rate + kinematics.vertical_rate;
            velocities[base + coordinate::PHI] =
                lookup.roll_derivatives[0] * y_rate + kinematics.roll_rate;
            velocities[base + coordinate::PSI] = state[index::rate(index::WHEELSET_PSI[i])];
        }
        // Frames and car body: five coordinates each, in the same order in both vectors.
        let bodies = [
            (coordinate::frame(0), index::FRAME_Y[0]),
            (coordinate::frame(1), index::FRAME_Y[1]),
            (coordinate::CARBODY, index::CARBODY_Y),
        ];
        for (base, first) in bodies {
            inputs.positions_mut()[base..base + 5].copy_from_slice(&state[first..first + 5]);
            inputs.body_velocities_mut()[base..base + 5]
                .copy_from_slice(&state[index::rate(first)..index::rate(first) + 5]);
        }
        let series = index::LATERAL_DAMPER[0];
        inputs.positions_mut()[coordinate::SERIES..].copy_from_slice(&state[series..series + 6]);
        Ok(())
    }

    /// The suspension forces on every body with the aerodynamic loads on the car body (into
    /// `forces`, returned loads), and from them the derivatives of the positions, the
    /// accelerations of the frames and the car body, the rates of the series points and the
    /// distance travelled (into `out`). On a straight or circular track the curve offsets are
    /// constant and folded into the suspension's map (`UniformTrack`); on a transition they
    /// are evaluated at the car body's arc length.
    #[inline(always)]
    fn body_accelerations(
        &self,
        at: &EvaluationPoint<'_>,
        suspension_inputs: &mut SuspensionInputs,
        forces: &mut Coordinates,
        out: &mut State,
    ) -> AeroLoads {
        let (state, inputs, body_track) = (at.state, at.inputs, at.track);
        let speed = inputs.speed;
        let speed_rate = inputs.speed_rate;
        let gravity = self.parameters.gravity;
        let points = &body_track.points;
        let mut series_rates = [0.0; SERIES_COUNT];
        match &self.uniform_track {
            Some(uniform) => Suspension::forces_on_uniform_curve(
                &uniform.curve_map,
                suspension_inputs,
                forces,
                &mut series_rates,
            ),
            None => {
                let curve = curve_offsets(
                    &self.track,
                    state[index::DISTANCE],
                    speed,
                    points,
                    self.parameters.secondary.half_bogie_distance,
                    self.parameters.primary.half_wheelbase,
                );
                suspension_inputs.set_curve(&curve);
                self.suspension.forces_with_massless_series(
                    suspension_inputs,
                    forces,
                    &mut series_rates,
                );
            }
        }

        let aero = self
            .aero
            .loads(&self.aero_parameters, speed, inputs.crosswind);
        let body = coordinate::CARBODY;
        forces[body + coordinate::Y] += aero.side_force;
        forces[body + coordinate::Z] += aero.lift_force;
        forces[body + coordinate::PHI] += aero.roll_moment;
        forces[body + coordinate::PSI] += aero.yaw_moment;
        forces[body + coordinate::BETA] += aero.pitch_moment;

        let rate = index::rate;
        out[..index::rate(0)].copy_from_slice(&state[rate(0)..rate(0) + rate(0)]);
        for (n, frame_track) in points.frames.iter().enumerate() {
            let base = coordinate::frame(n);
            let accelerations = self.frame.accelerations(
                &forces[base..base + 5],
                frame_track,
                body_track.frames[n],
                speed,
                speed_rate,
                gravity,
            );
            let first = rate(index::FRAME_Y[n]);
            out[first..first + 5].copy_from_slice(&accelerations);
        }
        let accelerations = self.car_body.accelerations(
            &forces[body..body + 5],
            &points.car_body,
            body_track.car_body,
            speed,
            speed_rate,
            gravity,
        );
        let first = rate(index::CARBODY_Y);
        out[first..first + 5].copy_from_slice(&accelerations);
        let series = index::LATERAL_DAMPER[0];
        out[series..series + 6].copy_from_slice(&series_rates);
        out[index::DISTANCE] = speed;
        aero
    }

    /// The wheelsets: the creep laws at each lateral displacement, the normal and creep
    /// forces and the lateral and yaw accelerations under the suspension `forces` (into
    /// `wheelsets` and `out`). The wheelsets before the first without a creep law are solved,
    /// and a failure among them is reported first (wheelsets in order).
    #[inline(always)]
    fn solve_wheelsets(
        &self,
        at: &EvaluationPoint<'_>,
        lookups: &[ContactOnRails; 4],
        forces: &Coordinates,
        wheelsets: &mut [WheelsetSolution; 4],
        out: &mut State,
    ) -> Result<(), ModelFailure> {
        let (time, state, inputs, body_track) = (at.time, at.state, at.inputs, at.track);
        let rate = index::rate;
        let mut creep_laws = [[Default::default(); 2]; 4];
        let mut invalid = None;
        for (i, laws) in creep_laws.iter_mut().enumerate() {
            // The design track's wheels sit at y_w: both laws from one bracket, inlined.
            let found = match at.rails {
                None => self.contact.creep_laws(state[index::WHEELSET_Y[i]]),
                Some(_) => rails::creep_laws_on_rails(&self.contact, lookups[i].relative),
            };
            match found {
                Ok(found) => *laws = found,
                Err(sample) => {
                    invalid = Some((i, sample));
                    break;
                }
            }
        }
        let motion = |i: usize| {
            let base = coordinate::wheelset(i);
            WheelsetMotion {
                lateral_rate: state[rate(index::WHEELSET_Y[i])],
                yaw: state[index::WHEELSET_PSI[i]],
                yaw_rate: state[rate(index::WHEELSET_PSI[i])],
                contact: &lookups[i].lookup,
                creep_laws: &creep_laws[i],
                rails: &lookups[i].kinematics,
                track: &body_track.points.wheelsets[i],
                cant_trig: body_track.wheelsets[i],
                speed: inputs.speed,
                speed_rate: inputs.speed_rate,
                suspension: [
                    forces[base + coordinate::Y],
                    forces[base + coordinate::Z],
                    forces[base + coordinate::PHI],
                    forces[base + coordinate::PSI],
                ],
                start: at.start.cube_roots[i],
            }
        };
        // Written out, not `from_fn`: the closure then stays inlined.
        let motions = [motion(0), motion(1), motion(2), motion(3)];
        let solved = invalid.map_or(4, |(i, _)| i);
        wheelset::solve_all(
            &self.wheelset,
            &motions[..solved],
            &mut wheelsets[..solved],
            at.instruction_set,
        )
        .map_err(|(i, failure)| match failure {
            WheelsetFailure::NotConverged { correction } => {
                ModelFailure::NormalForcesNotConverged {
                    time,
                    wheelset: i + 1,
                    correction,
                }
            }
            WheelsetFailure::Singular => ModelFailure::SingularContact {
                time,
                wheelset: i + 1,
            },
        })?;
        if let Some((i, sample)) = invalid {
            return Err(ModelFailure::InvalidContact {
                time,
                wheelset: i + 1,
                sample,
            });
        }
        for (i, solution) in wheelsets.iter().enumerate() {
            out[rate(index::WHEELSET_Y[i])] = solution.lateral_acceleration;
            out[rate(index::WHEELSET_PSI[i])] = solution.yaw_acceleration;
        }
        Ok(())
    }
}
