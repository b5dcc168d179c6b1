//! The complete description of a run, as one parameter file (TOML or JSON): the vehicle, the
//! wheel–rail pair and contact, the track, the aerodynamics, the integrator and the initial
//! disturbance. Every field has a default (the paper's vehicle on its curve without wind), so a
//! file only states what differs. The command line and the FMU build their model from it.

use crate::aero::{AeroModel, AeroParameters};
use crate::contact::creep::ContactParameters;
use crate::contact::pair::ProfilePair;
use crate::contact::setup::ContactSetup;
use crate::contact::table::{ContactTable, TableRange};
use crate::irregularity::settings::IrregularitySettings;
use crate::parameter_table::{first_out_of_range, out_of_range_message, real, Range, Real};
use crate::simulation::Integrator;
use crate::text_file::read_text_file;
use crate::track::{CurveGeometry, Track, DEFAULT_RAIL_CENTRE_DISTANCE};
use crate::vehicle::model::VehicleModel;
use crate::vehicle::parameters::VehicleParameters;
use crate::vehicle::state::{index, State};
use crate::vehicle::wheel_rail::WheelRailContact;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The aerodynamic model and its reference quantities (paper Eq. (11)).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AeroSettings {
    /// Coefficients: none, a constant set, or the crosswind table.
    pub model: AeroModel,
    /// Air density, reference area and length.
    pub parameters: AeroParameters,
}

/// The disturbance added to the quasi-static state at the start of a run (the paper's "small
/// disturbance" of the path-following method, §2.4, whose size it does not give).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Disturbance {
    /// Lateral displacement added to every wheelset, m. Default 1 mm: small against the flange
    /// clearance (about 7 mm for LMA/UIC60 at 1353 mm) yet large enough to start a limit cycle above the
    /// critical speed within seconds.
    pub wheelset_lateral_displacement: f64,
    /// Lateral velocity added to every wheelset, m/s. Default 0.
    pub wheelset_lateral_velocity: f64,
    /// Yaw angle added to every wheelset, rad. Default 0: the paper's disturbance is read as
    /// lateral (§2.4 does not say); a yaw start excites the same kinematic mode from its other
    /// coordinate, which tells a limit cycle that depends on how it was started.
    pub wheelset_yaw_angle: f64,
}

impl Default for Disturbance {
    fn default() -> Self {
        Disturbance {
            wheelset_lateral_displacement: 1e-3,
            wheelset_lateral_velocity: 0.0,
            wheelset_yaw_angle: 0.0,
        }
    }
}

impl Disturbance {
    /// Checks every value against [`DISTURBANCE_PARAMETERS`]; the message names the path.
    pub fn validate(&self) -> Result<(), String> {
        match first_out_of_range(DISTURBANCE_PARAMETERS, self) {
            None => Ok(()),
            Some((row, value)) => Err(out_of_range_message(row.path, value, row.unit, &row.range)),
        }
    }

    /// Adds the disturbance to `state`.
    pub fn apply(&self, state: &mut State) {
        for i in index::WHEELSET_Y {
            state[i] += self.wheelset_lateral_displacement;
            state[index::rate(i)] += self.wheelset_lateral_velocity;
        }
        for i in index::WHEELSET_PSI {
            state[i] += self.wheelset_yaw_angle;
        }
    }
}

/// The disturbance's parameters: ±1 cm and ±1 m/s bound a "small" disturbance (the flange
/// clearance is about 7 mm; a lateral wheelset velocity of 1 m/s is that of a violent
/// flange impact).
pub const DISTURBANCE_PARAMETERS: &[Real<Disturbance>] = &[
    real!(
        Disturbance,
        "disturbance.wheelset_lateral_displacement",
        Metre,
        Range::between(
            -0.01,
            0.01,
            "a small disturbance, within the flange clearance"
        ),
        "lateral displacement added to every wheelset at the start",
        wheelset_lateral_displacement
    ),
    real!(
        Disturbance,
        "disturbance.wheelset_lateral_velocity",
        MetrePerSecond,
        Range::between(
            -1.0,
            1.0,
            "a small disturbance, below a flange impact's velocity"
        ),
        "lateral velocity added to every wheelset at the start",
        wheelset_lateral_velocity
    ),
    real!(
        Disturbance,
        "disturbance.wheelset_yaw_angle",
        Radian,
        Range::between(
            -0.01,
            0.01,
            "a small disturbance: a hunting wheelset yaws a few mrad"
        ),
        "yaw angle added to every wheelset at the start",
        wheelset_yaw_angle
    ),
];

/// The contact table of a configuration's wheel–rail pair and the inclination its rail
/// profiles already have (see [`Configuration::contact_table`]).
#[derive(Debug, Clone)]
pub struct PairTable {
    /// The table.
    pub table: ContactTable,
    /// Inclination (slope) of the rail profiles as loaded.
    pub rail_profile_inclination: f64,
}

/// The two formats of a parameter file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileFormat {
    /// TOML (file extension `.toml`).
    Toml,
    /// JSON (file extension `.json`).
    Json,
}

impl FileFormat {
    /// The format named by a path's extension (`.toml` or `.json`, any letter case).
    pub fn of(path: &Path) -> Option<Self> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "toml" => Some(FileFormat::Toml),
            "json" => Some(FileFormat::Json),
            _ => None,
        }
    }
}

/// The paper's curve (§4): R = 6000 m, h = 0.06 m over the standard 1.493 m between rail
/// centres.
pub const PAPER_CURVE: CurveGeometry = CurveGeometry {
    radius: 6000.0,
    superelevation: 0.06,
    rail_centre_distance: DEFAULT_RAIL_CENTRE_DISTANCE,
};

/// Everything a run needs besides its inputs (speed and crosswind).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Configuration {
    /// The vehicle (Appendix B and the documented unknowns).
    pub vehicle: VehicleParameters,
    /// Contact material and friction.
    pub contact: ContactParameters,
    /// The wheel and rail profiles.
    pub profiles: ProfilePair,
    /// Gauge, flange-back spacing, wheel radii and rail inclination.
    pub wheelset_geometry: ContactSetup,
    /// Range and step of the contact table.
    pub contact_table: TableRange,
    /// The track.
    pub track: Track,
    /// The rails' irregularity (none: the design track).
    pub irregularity: IrregularitySettings,
    /// The aerodynamics.
    pub aero: AeroSettings,
    /// The time integrator.
    pub integrator: Integrator,
    /// The initial disturbance.
    pub disturbance: Disturbance,
}

impl Default for Configuration {
    /// The paper's vehicle on the paper's curve (R = 6000 m, h = 0.06 m), no aerodynamic load,
    /// RK4 at 1 ms, the paper's LMA/UIC60 1:40 pair at 1353 mm back-to-back.
    fn default() -> Self {
        Configuration {
            vehicle: VehicleParameters::default(),
            contact: ContactParameters::default(),
            profiles: ProfilePair::default(),
            wheelset_geometry: ContactSetup::default(),
            contact_table: TableRange::default(),
            track: Track::Circular(PAPER_CURVE),
            irregularity: IrregularitySettings::default(),
            aero: AeroSettings::default(),
            integrator: Integrator::default(),
            disturbance: Disturbance::default(),
        }
    }
}

impl Configuration {
    /// Reads a configuration from a `.toml` or `.json` file (the extension, in any letter
    /// case, names the format) and validates it; every error names the file.
    pub fn load(path: &Path) -> Result<Configuration, String> {
        let in_file = |e: String| format!("{}: {e}", path.display());
        // What the path is comes first (a FIFO or a device is refused before it is opened),
        // then what its name says.
        let text = read_text_file(path, "configuration")?;
        let format = FileFormat::of(path)
            .ok_or_else(|| in_file("the file name must end in .toml or .json".to_string()))?;
        Configuration::from_text(&text, format).map_err(in_file)
    }

    /// Reads a configuration from TOML or JSON text and validates it. Omitted values keep
    /// their defaults; an unknown name, a wrong type or a syntax error is reported with its
    /// line (TOML) or line and column (JSON).
    pub fn from_text(text: &str, format: FileFormat) -> Result<Configuration, String> {
        let configuration: Configuration = match format {
            FileFormat::Json => serde_json::from_str(text).map_err(|e| e.to_string())?,
            FileFormat::Toml => toml::from_str(text).map_err(|e| e.to_string())?,
        };
        configuration.validate()?;
        Ok(configuration)
    }

    /// Checks every part; the message names the part, the value and what is allowed.
    pub fn validate(&self) -> Result<(), String> {
        self.vehicle.validate().map_err(|e| e.to_string())?;
        self.contact.validate().map_err(|e| e.to_string())?;
        self.profiles.validate()?;
        self.wheelset_geometry
            .validate()
            .map_err(|e| e.to_string())?;
        self.contact_table.validate()?;
        self.track.validate().map_err(|e| e.to_string())?;
        self.irregularity.validate()?;
        self.aero.model.validate().map_err(|e| e.to_string())?;
        self.aero.parameters.validate().map_err(|e| e.to_string())?;
        self.integrator.validate()?;
        self.disturbance.validate()
    }

    /// Builds the contact (profiles → table → creep laws) and the vehicle model on its track
    /// with its irregularity; relative profile and irregularity paths are taken against
    /// `base`.
    pub fn build_model(&self, base: &Path) -> Result<VehicleModel, String> {
        self.build_model_with_table(self.contact_table(base)?, base)
    }

    /// The contact table of the profiles, the wheelset geometry and the table range (relative
    /// profile paths against `base`). It depends on nothing else of the configuration, so one
    /// table serves every configuration that shares these three parts.
    pub fn contact_table(&self, base: &Path) -> Result<PairTable, String> {
        self.validate()?;
        let pair = self.profiles.load(base)?;
        Ok(PairTable {
            table: pair.table(&self.wheelset_geometry, self.contact_table)?,
            rail_profile_inclination: pair.rail_profile_inclination,
        })
    }

    /// Builds the vehicle model on `table`, which must be [`Configuration::contact_table`] of
    /// this configuration (or of one with the same profiles, wheelset geometry and range); a
    /// relative irregularity path is taken against `base`.
    pub fn build_model_with_table(
        &self,
        table: PairTable,
        base: &Path,
    ) -> Result<VehicleModel, String> {
        self.validate()?;
        let setup = ContactSetup {
            rail_profile_inclination: table.rail_profile_inclination,
            ..self.wheelset_geometry
        };
        let table = table.table;
        let contact =
            WheelRailContact::new(table, &setup, &self.contact).map_err(|e| e.to_string())?;
        let model = VehicleModel::new(
            self.vehicle.clone(),
            contact,
            self.track,
            self.aero.model.clone(),
            self.aero.parameters,
        )
        .map_err(|e| e.to_string())?;
        Ok(match self.irregularity.build(base)? {
            Some(irregularity) => model.with_irregularity(irregularity),
            None => model,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::SplitMix64;
    use crate::vehicle::instruction_set::InstructionSet;
    use crate::vehicle::model::{Diagnostics, Inputs, NormalForceStart};
    use crate::vehicle::state::index;
    use crate::vehicle::state::STATE_COUNT;

    #[test]
    fn a_partial_section_keeps_the_defaults_of_the_fields_it_leaves_out() {
        let text =
            "[contact]\nfriction_coefficient = 0.4\n[contact.material]\npoisson_ratio = 0.28\n\
                    [aero.parameters]\nair_density = 1.2\n";
        let configuration = Configuration::from_text(text, FileFormat::Toml).unwrap();
        let defaults = Configuration::default();
        assert_eq!(configuration.contact.friction_coefficient, 0.4);
        assert_eq!(configuration.contact.material.poisson_ratio, 0.28);
        assert_eq!(
            configuration.contact.material.young_modulus_pa,
            defaults.contact.material.young_modulus_pa
        );
        assert_eq!(configuration.aero.parameters.air_density, 1.2);
        assert_eq!(
            configuration.aero.parameters.reference_area,
            defaults.aero.parameters.reference_area
        );
    }

    #[test]
    fn a_dimensionless_value_out_of_range_is_reported_without_a_unit() {
        let text = "[integrator]\nmethod = \"dormand-prince\"\n[integrator.tolerances]\nrelative = 1e-20\n";
        let message = Configuration::from_text(text, FileFormat::Toml).unwrap_err();
        assert!(
            message.contains("`relative_tolerance` = 1e-20 is not allowed"),
            "{message}"
        );
    }

    #[test]
    fn the_disturbance_moves_only_the_wheelsets_coordinates_it_names() {
        let disturbance = Disturbance {
            wheelset_lateral_displacement: 1e-3,
            wheelset_lateral_velocity: 0.02,
            wheelset_yaw_angle: 2e-3,
        };
        let mut state = [0.0; STATE_COUNT];
        disturbance.apply(&mut state);
        let mut expected = [0.0; STATE_COUNT];
        for i in index::WHEELSET_Y {
            expected[i] = 1e-3;
            expected[index::rate(i)] = 0.02;
        }
        for i in index::WHEELSET_PSI {
            expected[i] = 2e-3;
        }
        assert_eq!(state, expected);
    }

    /// The default model (LMA on UIC60 1:40 on the paper's curve).
    fn default_model() -> VehicleModel {
        Configuration::default()
            .build_model(std::path::Path::new("."))
            .unwrap()
    }

    /// The states' check of the tests below: `compared` states of which `lifted` wheels
    /// lifted, both enough to say something (more than 300 states, at least one lifted wheel).
    fn assert_enough_states(compared: usize, lifted: usize) {
        assert!(compared > 300, "{compared} states compared");
        assert!(lifted > 0, "no wheel lifted");
    }

    /// 400 states of the wheelsets (lateral displacements growing from the centre to the
    /// flange in nine steps, lateral and yaw rates, yaw angles at random), each at a speed of
    /// 50–150 m/s and a crosswind within ±20 m/s, from the seed `seed`: from rest to flange
    /// contact and lifted wheels on the paper's curve.
    fn wheelset_states(seed: u64) -> impl Iterator<Item = (State, Inputs)> {
        let mut random = SplitMix64::new(seed);
        (0..400).map(move |case| {
            let mut uniform = |half_width: f64| half_width * (2.0 * random.next_f64() - 1.0);
            let mut state = [0.0; STATE_COUNT];
            let amplitude = 1.2e-3 * (case % 9) as f64;
            for i in 0..4 {
                state[index::WHEELSET_Y[i]] = uniform(amplitude);
                state[index::rate(index::WHEELSET_Y[i])] = uniform(1.5);
                state[index::WHEELSET_PSI[i]] = uniform(5e-3);
                state[index::rate(index::WHEELSET_PSI[i])] = uniform(0.1);
            }
            state[index::DISTANCE] = uniform(500.0).abs();
            let inputs = Inputs::steady(50.0 + uniform(40.0).abs() * 2.5, uniform(20.0));
            (state, inputs)
        })
    }

    /// The right-hand side and the start it leaves are the same bit for bit whichever
    /// instructions run it, from the static load and from a warm start: the processor's best
    /// set (AVX2 and FMA on the machines the project is tested on) against the baseline, on
    /// states from rest to flange contact and lifted wheels on the paper's
    /// curve, at speeds and crosswinds over the analyses' range.
    #[test]
    fn every_instruction_set_gives_the_same_right_hand_side_bit_for_bit() {
        let model = default_model();
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            assert!(matches!(
                model.instruction_set(),
                InstructionSet::Avx2Fma(_)
            ));
        }
        let (mut evaluated, mut lifted, mut changed) = (0, 0, 0);
        for (case, (state, inputs)) in wheelset_states(18).enumerate() {
            // From the static load, then from the iterates that start leaves moved by 1 %
            // (a warm start as an integration hands it on).
            let mut cold = NormalForceStart::default();
            let mut outcomes = Vec::new();
            for warm in [false, true] {
                let start = NormalForceStart {
                    cube_roots: cold.cube_roots.map(|wheels| wheels.map(|c| 1.01 * c)),
                };
                let mut each = [(start, [0.0; STATE_COUNT]); 2];
                let first = model.derivatives_with(
                    InstructionSet::Baseline,
                    0.0,
                    &state,
                    &inputs,
                    &mut each[0].0,
                    &mut each[0].1,
                );
                let second =
                    model.derivatives_from(0.0, &state, &inputs, &mut each[1].0, &mut each[1].1);
                assert_eq!(first.is_ok(), second.is_ok(), "state {case}, warm {warm}");
                if first.is_err() {
                    break;
                }
                let bits = |(start, derivatives): (NormalForceStart, State)| {
                    (
                        start.cube_roots.map(|wheels| wheels.map(f64::to_bits)),
                        derivatives.map(f64::to_bits),
                    )
                };
                assert_eq!(bits(each[0]), bits(each[1]), "state {case}, warm {warm}");
                cold = each[0].0;
                outcomes.push(each[0].1);
            }
            if let [from_static, warm] = &outcomes[..] {
                evaluated += 1;
                changed += usize::from(from_static != warm);
                lifted += model
                    .diagnostics(0.0, &state, &inputs)
                    .unwrap()
                    .lifted_wheels;
            }
        }
        // The states reach the flange and lift wheels, not only the tread.
        assert_enough_states(evaluated, lifted);
        // The warm start changed most results (else the comparison shows little).
        assert!(2 * changed > evaluated, "{changed} of {evaluated} changed");
    }

    /// The normal forces the iteration accepts (by any of its criteria, the linearised update by
    /// Newton's quadratic rate among them) are within the stated accuracy, the tolerance, of
    /// the forces iterated to round-off (a tolerance 10⁶ times smaller), on states from rest
    /// to flange contact and lifted wheels on the paper's curve; so are the creep forces and
    /// the wheelsets' accelerations, to the same tolerance through their sensitivities.
    #[test]
    fn the_accepted_normal_forces_are_within_the_tolerance_of_the_converged_ones() {
        let model = default_model();
        let tolerance = model.normal_force_tolerance();
        let converged = model.clone().with_normal_force_tolerance(1e-6 * tolerance);
        let (mut compared, mut lifted) = (0, 0);
        for (case, (state, inputs)) in wheelset_states(7).enumerate() {
            let (Ok(accepted), Ok(reference)) = (
                model.diagnostics(0.0, &state, &inputs),
                converged.diagnostics(0.0, &state, &inputs),
            ) else {
                continue;
            };
            compared += 1;
            lifted += assert_within_tolerance(case, &accepted, &reference, tolerance);
        }
        assert_enough_states(compared, lifted);
    }

    /// From any start the accepted normal forces are within the tolerance of the converged
    /// ones: from the iterates an evaluation half an RK4 step earlier along the motion leaves
    /// (the start an integration hands on), from starts scattered from a third to three times
    /// those cube roots, of either sign, and from far starts (N of 10⁻³⁰⁰ N and ±10⁹ N), on
    /// the states of the test above (what the start saves is measured along a motion, in
    /// `tests/vehicle_dynamics.rs`).
    #[test]
    fn every_start_gives_the_normal_forces_to_the_tolerance() {
        let model = default_model();
        let tolerance = model.normal_force_tolerance();
        let converged = model.clone().with_normal_force_tolerance(1e-6 * tolerance);
        let mut random = SplitMix64::new(3);
        let (mut compared, mut lifted) = (0, 0);
        for (case, (state, inputs)) in wheelset_states(7).enumerate() {
            let (Ok(cold), Ok(reference)) = (
                model.diagnostics(0.0, &state, &inputs),
                converged.diagnostics(0.0, &state, &inputs),
            ) else {
                continue;
            };
            let mut rate = [0.0; STATE_COUNT];
            model.derivatives(0.0, &state, &inputs, &mut rate).unwrap();
            let earlier: State = std::array::from_fn(|k| state[k] - 0.5e-3 * rate[k]);
            let mut nearby = NormalForceStart::default();
            if model
                .derivatives_from(0.0, &earlier, &inputs, &mut nearby, &mut rate)
                .is_err()
            {
                continue;
            }
            let scattered = NormalForceStart {
                cube_roots: nearby.cube_roots.map(|wheels| {
                    wheels.map(|c| {
                        let factor = 1.0 / 3.0 + (3.0 - 1.0 / 3.0) * random.next_f64();
                        let sign = if random.next_f64() < 0.2 { -1.0 } else { 1.0 };
                        sign * factor * c
                    })
                }),
            };
            // Far starts: N of 10⁻³⁰⁰ N, of 10⁹ N, and a lifting wheel's 10⁹ N below zero.
            let far = |cube_root: f64| NormalForceStart {
                cube_roots: [[cube_root, -cube_root]; 4],
            };
            compared += 1;
            lifted += assert_within_tolerance(case, &cold, &reference, tolerance);
            for start in [nearby, scattered, far(1e-100), far(1e3), far(-1e3)] {
                let accepted = model
                    .diagnostics_from(0.0, &state, &inputs, &start)
                    .unwrap_or_else(|failure| panic!("state {case} from {start:?}: {failure}"));
                assert_within_tolerance(case, &accepted, &reference, tolerance);
            }
        }
        assert_enough_states(compared, lifted);
    }

    /// On the paper's curve, the right-hand side with the constant curve offsets folded into
    /// the suspension's map is that with the offsets evaluated at every right-hand side (the
    /// transition's path) to the accuracy of the normal forces, on the 400 states above (the
    /// folding changes the suspension forces at round-off, the iteration accepts within its
    /// tolerance): wheel forces within twice the tolerance, every derivative within 10⁻⁶ of
    /// its size.
    #[test]
    fn the_folded_curve_offsets_give_the_right_hand_side_of_the_evaluated_ones() {
        let model = default_model();
        let tolerance = model.normal_force_tolerance();
        let evaluated = model.clone().with_curve_offsets_per_evaluation();
        let (mut compared, mut lifted) = (0, 0);
        for (case, (state, inputs)) in wheelset_states(7).enumerate() {
            let (mut folded_rates, mut evaluated_rates) = ([0.0; STATE_COUNT], [0.0; STATE_COUNT]);
            let (Ok(folded), Ok(reference), Ok(()), Ok(())) = (
                model.diagnostics(0.0, &state, &inputs),
                evaluated.diagnostics(0.0, &state, &inputs),
                model.derivatives(0.0, &state, &inputs, &mut folded_rates),
                evaluated.derivatives(0.0, &state, &inputs, &mut evaluated_rates),
            ) else {
                continue;
            };
            compared += 1;
            lifted += assert_within_tolerance(case, &folded, &reference, 2.0 * tolerance);
            for (k, (a, b)) in folded_rates.iter().zip(&evaluated_rates).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-6 * (b.abs() + 1.0),
                    "state {case}, derivative {k}: {a} against {b}"
                );
            }
        }
        assert_enough_states(compared, lifted);
    }

    /// Asserts that the normal and creep forces of `accepted` are within `tolerance` of those of
    /// `reference`, and the wheelsets' lateral accelerations within ten times that through the
    /// wheelset mass; returns the number of lifted wheels.
    fn assert_within_tolerance(
        case: usize,
        accepted: &Diagnostics,
        reference: &Diagnostics,
        tolerance: f64,
    ) -> usize {
        let mut lifted = 0;
        for (wheelset, exact) in accepted.wheelsets.iter().zip(&reference.wheelsets) {
            for (wheel, exact_wheel) in [
                (&wheelset.left, &exact.left),
                (&wheelset.right, &exact.right),
            ] {
                let (contact, exact_contact) = (&wheel.contact, &exact_wheel.contact);
                lifted += usize::from(contact.lifted);
                let error = (contact.normal_force - exact_contact.normal_force).abs();
                assert!(
                    error <= tolerance,
                    "state {case}: N {} against {} (tolerance {tolerance} N)",
                    contact.normal_force,
                    exact_contact.normal_force
                );
                let (forces, exact_forces) = (&contact.creep_forces, &exact_contact.creep_forces);
                for (force, exact_force) in [
                    (forces.longitudinal, exact_forces.longitudinal),
                    (forces.lateral, exact_forces.lateral),
                ] {
                    assert!(
                        (force - exact_force).abs() <= tolerance,
                        "state {case}: creep force {force} against {exact_force}"
                    );
                }
            }
            let mass = Configuration::default().vehicle.wheelset.mass;
            assert!(
                (wheelset.lateral_acceleration - exact.lateral_acceleration).abs() * mass
                    <= 10.0 * tolerance,
                "state {case}: ÿ {} against {}",
                wheelset.lateral_acceleration,
                exact.lateral_acceleration
            );
        }
        lifted
    }
}
