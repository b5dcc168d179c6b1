//! Stability against the wheel–rail pairing: for a list of profile pairs, the equivalent
//! conicity (EN 15302:2021 Annex B) beside the linear critical speed, the Hopf speed v_h and the
//! nonlinear critical speed v_n of the path following (paper §2.4) on straight track and on the
//! paper's curve (R = 6000 m, h = 0.06 m) without aerodynamic load; the hunting frequency at v_h;
//! which body dominates the mode that loses stability first (linear, [`mode_shapes`]) and the
//! limit cycle near v_h (simulated); and the conicity limit at which v_n falls to a given speed.
//!
//! # Pairs
//! [`builtin_pairs`]: the paper's LMA on UIC60 at 1:40 with back-to-back spacing 1353 mm (the
//! default), with 1360 mm, and with the gauge changed by ±2 mm; S1002 on UIC60 at 1:40 and 1:20
//! (1360 mm); the EN 15302 Annex D wheels R-UIC519-A, B, H, I on the rail S-UIC519-A placed as
//! the standard's reference cases ([`ContactSetup::en15302_reference`]: gauge 1435.16 mm, wheel
//! diameter 920 mm, the rail file used as drawn); S1002/UIC60 with the gauge and the
//! flange-back spacing changed by ±2 mm (a cheap stand-in for wear: both move the flange
//! clearance and the contact points). A user adds pairs in a TOML file:
//!
//! ```toml
//! [[pair]]
//! name = "worn-s1002"
//! description = "measured wheel on new rail"
//! [pair.profiles]            # ProfilePair: builtin names or files relative to this file
//! wheel_left = "worn.prf"
//! wheel_right = "worn.prf"
//! rail_left = "UIC60"
//! rail_right = "UIC60"
//! [pair.wheelset_geometry]   # ContactSetup; every field optional
//! track_gauge = 1.437
//! ```
//!
//! # Conicity
//! Always on the rigid contact (EN 15302 defines it there), with the pair's own placement and
//! its nominal rolling radius (mean of the two wheel radii), at the amplitudes
//! [`CONICITY_AMPLITUDES_MM`] of the standard (1.0 to 7.5 mm); the value at 3 mm is the one
//! acceptance rules quote.
//!
//! # Dominant body
//! Kinetic-energy shares as in [`crate::analysis::modes`]: for the linear mode, of its
//! eigenvector at the linear critical speed; for the limit cycle, of the simulated motion, with
//! the RMS of each generalised velocity about its mean over [`PairingSettings::record_time`]
//! in place of the eigenvector's amplitude (the same weighting ½·m_i·v_i²).
//!
//! Every task is a deterministic function of its inputs and shares nothing mutable, so the
//! results do not depend on the number of threads.

use crate::aero::AeroModel;
use crate::analysis::cases::{check_user_entries, read_user_file, LinearSettings, StabilityCase};
use crate::analysis::equilibrium::{linear_critical_speed, quasi_static_state_along, Mode};
use crate::analysis::modes::{coordinate_inertias, energy_shares, mode_shapes, EnergyShares};
use crate::analysis::path_following::{
    follow_path, record_history, MotionCriteria, PathFollowingSettings, RunSetup, Transition, KMH,
};
use crate::configuration::{Configuration, Disturbance};
use crate::contact::conicity::{equivalent_conicity, ConicityPoint};
use crate::contact::pair::{ProfilePair, DEFAULT_RAIL};
use crate::contact::setup::ContactModel;
use crate::contact::setup::ContactSetup;
use crate::contact::table::TableRange;
use crate::track::Track;
use crate::vehicle::model::Inputs;
use crate::vehicle::state::{index, POSITION_COUNT};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// The EN 15302 amplitudes of the conicity function, mm: 1.0 to 7.5 in steps of 0.5.
pub const CONICITY_AMPLITUDES_MM: [f64; 14] = [
    1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5,
];

/// The amplitude at which the conicity of a pair is quoted, m (3 mm, EN 15302 and the
/// acceptance limits of EN 14363 / TSI).
pub const REFERENCE_AMPLITUDE: f64 = 3e-3;

/// Name of the default pair: the paper's LMA wheels on UIC60 rails inclined 1:40,
/// back-to-back spacing 1353 mm.
pub const DEFAULT_PAIR: &str = "LMA-UIC60-1in40";

/// Name of the European pair: S1002 wheels on UIC60 rails inclined 1:40, back-to-back spacing
/// 1360 mm (the project's default before the LMA profile was built in).
pub const S1002_PAIR: &str = "S1002-UIC60-1in40";

/// One wheel–rail pair: the four profiles and how they sit on the track.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairDefinition {
    /// Name (letters, digits, `-`, `_`, `.`, `+`), used on the command line.
    pub name: String,
    /// What the pair is.
    #[serde(default)]
    pub description: String,
    /// The profiles (builtin names or files).
    #[serde(default)]
    pub profiles: ProfilePair,
    /// Gauge, flange-back spacing, wheel radii, rail inclination and the contact model of the
    /// dynamics (the conicity always uses the rigid contact).
    #[serde(default)]
    pub wheelset_geometry: ContactSetup,
}

impl PairDefinition {
    /// Checks the name and the geometry.
    pub fn validate(&self) -> Result<(), String> {
        let name_ok = !self.name.is_empty()
            && self.name.len() <= 64
            && self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | '+'));
        if !name_ok {
            return Err(format!(
                "pair name '{}' must be 1 to 64 characters of letters, digits and - _ . +",
                self.name
            ));
        }
        self.wheelset_geometry
            .validate()
            .map_err(|e| format!("pair '{}': {e}", self.name))
    }

    /// The configuration of the paper's vehicle with this pair on `track`, no aerodynamic load.
    pub fn configuration(&self, track: Track) -> Configuration {
        let mut configuration = Configuration {
            profiles: self.profiles.clone(),
            wheelset_geometry: self.wheelset_geometry,
            track,
            ..Configuration::default()
        };
        configuration.aero.model = AeroModel::None;
        configuration
    }

    /// Puts this pair into a stability case (profiles and wheelset geometry; everything else of
    /// the case is kept).
    pub fn apply_to(&self, case: &mut StabilityCase) {
        case.configuration.profiles = self.profiles.clone();
        case.configuration.wheelset_geometry = self.wheelset_geometry;
        case.description = format!("{}; pair {}", case.description, self.name);
    }
}

fn pair(
    name: &str,
    description: &str,
    profiles: ProfilePair,
    geometry: ContactSetup,
) -> PairDefinition {
    PairDefinition {
        name: name.to_string(),
        description: description.to_string(),
        profiles,
        wheelset_geometry: geometry,
    }
}

/// Two pairs of `profiles` with one dimension of `setup` changed by ∓2 mm: `{prefix}-{label}-2mm`
/// and `{prefix}-{label}+2mm`, described as `{what}, {description} N mm`. `dimension` reads the
/// dimension from a set-up and `changed` sets it.
fn dimension_variants(
    (prefix, label, what, description): (&str, &str, &str, &str),
    profiles: &ProfilePair,
    setup: ContactSetup,
    dimension: fn(&ContactSetup) -> f64,
    changed: fn(ContactSetup, f64) -> ContactSetup,
) -> Vec<PairDefinition> {
    [("-", -2e-3), ("+", 2e-3)]
        .map(|(sign, delta)| {
            let value = dimension(&setup) + delta;
            pair(
                &format!("{prefix}-{label}{sign}2mm"),
                &format!("{what}, {description} {:.0} mm", value * 1e3),
                profiles.clone(),
                changed(setup, value),
            )
        })
        .into()
}

/// [`dimension_variants`] of the track gauge.
fn gauge_variants(
    prefix: &str,
    what: &str,
    profiles: &ProfilePair,
    setup: ContactSetup,
) -> Vec<PairDefinition> {
    dimension_variants(
        (prefix, "gauge", what, "track gauge"),
        profiles,
        setup,
        |s| s.track_gauge,
        |s, track_gauge| ContactSetup { track_gauge, ..s },
    )
}

/// [`dimension_variants`] of the flange-back spacing.
fn flange_back_variants(
    prefix: &str,
    what: &str,
    profiles: &ProfilePair,
    setup: ContactSetup,
) -> Vec<PairDefinition> {
    dimension_variants(
        (prefix, "flange-back", what, "flange-back spacing"),
        profiles,
        setup,
        |s| s.flange_back_spacing,
        |s, flange_back_spacing| ContactSetup {
            flange_back_spacing,
            ..s
        },
    )
}

/// The built-in pairs (see the module documentation), the default pair first.
pub fn builtin_pairs() -> Vec<PairDefinition> {
    let default = ContactSetup::default();
    let lma = ProfilePair::default();
    let european = ContactSetup::european();
    let s1002 = ProfilePair::same("S1002", DEFAULT_RAIL);
    let mut pairs = vec![pair(
        DEFAULT_PAIR,
        "LMA on UIC60, rail inclination 1:40, back-to-back 1353 mm (the paper's pair, default)",
        lma.clone(),
        default,
    )];
    pairs.push(pair(
        "LMA-UIC60-back-to-back-1360",
        "LMA on UIC60, rail inclination 1:40, the European back-to-back spacing 1360 mm",
        lma.clone(),
        european,
    ));
    pairs.extend(gauge_variants("LMA-UIC60", "default pair", &lma, default));
    pairs.push(pair(
        S1002_PAIR,
        "S1002 on UIC60, rail inclination 1:40, back-to-back 1360 mm",
        s1002.clone(),
        european,
    ));
    pairs.push(pair(
        "S1002-UIC60-1in20",
        "S1002 on UIC60, rail inclination 1:20",
        s1002.clone(),
        ContactSetup {
            rail_inclination: 1.0 / 20.0,
            ..european
        },
    ));
    for wheel in ["A", "B", "H", "I"] {
        let name = format!("R-UIC519-{wheel}");
        pairs.push(pair(
            &format!("{name}-on-S-UIC519-A"),
            &format!("EN 15302 Annex D wheel {name} on rail S-UIC519-A, reference placement"),
            ProfilePair::same(&name, "S-UIC519-A"),
            ContactSetup {
                contact_model: ContactModel::default(),
                ..ContactSetup::en15302_reference()
            },
        ));
    }
    let what = "S1002 on UIC60 1:40";
    pairs.extend(gauge_variants("S1002-UIC60", what, &s1002, european));
    pairs.extend(flange_back_variants("S1002-UIC60", what, &s1002, european));
    pairs
}

/// The `[[pair]]` tables of a pair file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairFile {
    /// The pairs.
    #[serde(default, rename = "pair")]
    pub pairs: Vec<PairDefinition>,
}

impl PairFile {
    /// Parses and validates a pair file's text; names must not repeat or shadow a built-in pair.
    pub fn parse(text: &str) -> Result<Vec<PairDefinition>, String> {
        let file: PairFile = toml::from_str(text).map_err(|e| e.to_string())?;
        let builtin: Vec<String> = builtin_pairs().into_iter().map(|p| p.name).collect();
        check_user_entries(
            &file.pairs,
            PairDefinition::validate,
            |pair| &pair.name,
            &builtin,
            "pair",
            "a built-in pair",
        )?;
        Ok(file.pairs)
    }

    /// Reads and validates a pair file (TOML).
    pub fn load(path: &Path) -> Result<Vec<PairDefinition>, String> {
        read_user_file(path, Self::parse)
    }
}

/// The pair called `name` among the built-in ones and `user`.
pub fn find_pair(name: &str, user: &[PairDefinition]) -> Result<PairDefinition, String> {
    let mut every = builtin_pairs();
    every.extend(user.iter().cloned());
    match every.iter().find(|p| p.name == name) {
        Some(pair) => Ok(pair.clone()),
        None => Err(format!(
            "unknown pair '{name}'; the pairs are: {}",
            every
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// The two tracks of the pairing analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackKind {
    /// Straight level track.
    Straight,
    /// The paper's curve, R = 6000 m, h = 0.06 m ([`Configuration::default`]).
    Curve,
}

impl TrackKind {
    /// Both, straight first.
    pub const ALL: [TrackKind; 2] = [TrackKind::Straight, TrackKind::Curve];

    /// `straight` or `curve`.
    pub fn name(self) -> &'static str {
        match self {
            TrackKind::Straight => "straight",
            TrackKind::Curve => "curve",
        }
    }

    /// The track.
    pub fn track(self) -> Track {
        match self {
            TrackKind::Straight => Track::straight(),
            TrackKind::Curve => Configuration::default().track,
        }
    }
}

/// Settings of the pairing analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairingSettings {
    /// The path following. Default: coarser than the single-case default so that all
    /// built-in pairs on both tracks fit the issue's 60 s on two cores — 100–900 km/h in 20 km/h
    /// steps, v_h and v_n refined to 5 km/h, windows of 2 s, settling 4 s, trend from 8 s, at
    /// most 16 s per run; disturbance 0.1 mm as the default.
    pub path: PathFollowingSettings,
    /// The linear critical speed (over the path following's speed range). Default 20 km/h scan,
    /// 0.5 km/h tolerance, 0.5 Hz lowest frequency.
    pub linear: LinearSettings,
    /// Time over which the kinetic energy of the limit cycle near v_h is averaged, s. Default
    /// 2 s: four or more cycles of any hunting motion of this vehicle (≥ 2 Hz).
    pub record_time: f64,
}

impl Default for PairingSettings {
    fn default() -> Self {
        PairingSettings {
            path: PathFollowingSettings {
                speed_range: (100.0 * KMH, 900.0 * KMH),
                speed_step: 20.0 * KMH,
                tolerance: 5.0 * KMH,
                disturbance: Disturbance {
                    wheelset_lateral_displacement: 1e-4,
                    ..Disturbance::default()
                },
                min_frequency: 0.5,
                criteria: MotionCriteria {
                    window: 2.0,
                    settling_time: 4.0,
                    trend_time: 8.0,
                    max_time: 16.0,
                    ..MotionCriteria::default()
                },
            },
            linear: LinearSettings {
                scan_step: 20.0 * KMH,
                tolerance: 0.5 * KMH,
                min_frequency: 0.5,
            },
            record_time: 2.0,
        }
    }
}

impl PairingSettings {
    /// Checks the settings.
    pub fn validate(&self) -> Result<(), String> {
        self.path.validate()?;
        let l = self.linear;
        if !(l.scan_step.is_finite()
            && l.scan_step > 0.0
            && l.tolerance.is_finite()
            && l.tolerance > 0.0)
        {
            return Err(format!(
                "linear scan step {} m/s and tolerance {} m/s must be positive",
                l.scan_step, l.tolerance
            ));
        }
        if !(self.record_time.is_finite() && self.record_time > 0.0 && self.record_time <= 60.0) {
            return Err(format!(
                "record time {} s must be above 0 and at most 60 s",
                self.record_time
            ));
        }
        Ok(())
    }
}

/// The equivalent conicity of a pair.
#[derive(Debug, Clone, PartialEq)]
pub struct PairConicity {
    /// tan γe at [`REFERENCE_AMPLITUDE`].
    pub at_reference: f64,
    /// tan γe at each of [`CONICITY_AMPLITUDES_MM`].
    pub curve: Vec<ConicityPoint>,
}

/// The mode that loses stability first, at the linear critical speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearCritical {
    /// The linear critical speed, m/s.
    pub speed: f64,
    /// The mode (eigenvalue, frequency).
    pub mode: Mode,
    /// Its kinetic-energy shares, when its eigenvector was found.
    pub shares: Option<EnergyShares>,
}

/// The limit cycle nearest to v_h and where its kinetic energy sits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitCycleEnergy {
    /// Speed of the limit cycle, m/s.
    pub speed: f64,
    /// Frequency of its lateral wheelset motion, Hz.
    pub frequency: Option<f64>,
    /// Half peak-to-peak lateral displacement of the largest wheelset, m.
    pub amplitude: f64,
    /// Kinetic-energy shares of the simulated motion.
    pub shares: EnergyShares,
}

/// The stability of a pair on one track.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackStability {
    /// Which track.
    pub track: TrackKind,
    /// The linear critical speed and its mode; `Ok(None)` when linearly stable over the range.
    pub linear: Result<Option<LinearCritical>, String>,
    /// The Hopf speed v_h.
    pub hopf: Transition,
    /// The nonlinear critical speed v_n.
    pub nonlinear_critical: Transition,
    /// The limit cycle near v_h (none when v_h was not found or no oscillation was followed).
    pub limit_cycle: Option<LimitCycleEnergy>,
}

/// Everything the pairing analysis found for one pair.
#[derive(Debug, Clone, PartialEq)]
pub struct PairResult {
    /// The pair.
    pub pair: PairDefinition,
    /// Its conicity, or why the rigid contact table could not be built.
    pub conicity: Result<PairConicity, String>,
    /// Straight track, or why the model could not be built or analysed.
    pub straight: Result<TrackStability, String>,
    /// The paper's curve, likewise.
    pub curve: Result<TrackStability, String>,
}

impl PairResult {
    /// The result on `track`.
    pub fn on(&self, track: TrackKind) -> &Result<TrackStability, String> {
        match track {
            TrackKind::Straight => &self.straight,
            TrackKind::Curve => &self.curve,
        }
    }
}

/// The EN 15302 conicity of `pair` on the rigid contact.
pub fn pair_conicity(pair: &PairDefinition, base: &Path) -> Result<PairConicity, String> {
    pair.validate()?;
    let loaded = pair.profiles.load(base)?;
    let setup = ContactSetup {
        contact_model: ContactModel::Rigid,
        ..pair.wheelset_geometry
    };
    let table = loaded.table(&setup, TableRange::default())?;
    let radius = 0.5 * (setup.wheel_radius_left + setup.wheel_radius_right);
    let mut amplitudes: Vec<f64> = CONICITY_AMPLITUDES_MM.iter().map(|a| a * 1e-3).collect();
    amplitudes.push(REFERENCE_AMPLITUDE);
    let mut points = equivalent_conicity(&table, &amplitudes, radius).map_err(|e| e.0)?;
    let at_reference = points
        .pop()
        .map(|p| p.equivalent_conicity)
        .ok_or("no conicity was computed")?;
    Ok(PairConicity {
        at_reference,
        curve: points,
    })
}

/// The linear critical speed of `model` under the steady `crosswind` (m/s) over `range` (m/s)
/// and the energy shares of its mode.
pub fn linear_critical(
    model: &crate::vehicle::model::VehicleModel,
    crosswind: f64,
    range: (f64, f64),
    linear: &LinearSettings,
) -> Result<Option<LinearCritical>, String> {
    let found = linear_critical_speed(
        model,
        crosswind,
        range,
        linear.scan_step,
        linear.tolerance,
        linear.min_frequency,
    )
    .map_err(|e| e.to_string())?;
    let Some((speed, mode)) = found else {
        return Ok(None);
    };
    // The equilibrium at the critical speed, Newton continued along speed as in the scan.
    let inputs = |v: f64| Inputs::steady(v, crosswind);
    let equilibrium = quasi_static_state_along(model, crosswind, range.0, speed, linear.scan_step)
        .map_err(|e| e.to_string())?;
    let shapes = mode_shapes(model, &inputs(speed), &equilibrium, linear.min_frequency)
        .map_err(|e| e.to_string())?;
    // mode_shapes keeps the member of each conjugate pair with a positive imaginary part.
    let target = nalgebra::Complex::new(mode.eigenvalue.re, mode.eigenvalue.im.abs());
    let shares = shapes
        .iter()
        .min_by(|a, b| {
            (a.mode.eigenvalue - target)
                .norm()
                .total_cmp(&(b.mode.eigenvalue - target).norm())
        })
        .map(|shape| shape.shares);
    Ok(Some(LinearCritical {
        speed,
        mode,
        shares,
    }))
}

/// Kinetic-energy shares of a simulated motion: ½·m_i times the mean square of each
/// generalised velocity about its mean, summed per body group.
pub fn motion_energy_shares(
    inertias: &[f64; POSITION_COUNT],
    states: &[crate::vehicle::state::State],
) -> EnergyShares {
    let count = states.len().max(1) as f64;
    let rms = |i: usize| {
        let rate = index::rate(i);
        let mean = states.iter().map(|s| s[rate]).sum::<f64>() / count;
        (states.iter().map(|s| (s[rate] - mean).powi(2)).sum::<f64>() / count).sqrt()
    };
    let amplitudes: Vec<f64> = (0..POSITION_COUNT).map(rms).collect();
    energy_shares(inertias, |i| amplitudes[i])
}

/// The stability of `pair` on `track`: linear critical speed and path following in parallel,
/// then the limit cycle nearest v_h.
pub fn track_stability(
    pair: &PairDefinition,
    track: TrackKind,
    settings: &PairingSettings,
    base: &Path,
) -> Result<TrackStability, String> {
    settings.validate()?;
    pair.validate()?;
    let configuration = pair.configuration(track.track());
    let model = Arc::new(configuration.build_model(base)?);
    let (path, linear) = rayon::join(
        || {
            follow_path(
                &model,
                configuration.integrator,
                0.0,
                &settings.path,
                &|| {},
            )
        },
        || linear_critical(&model, 0.0, settings.path.speed_range, &settings.linear),
    );
    let path = path.map_err(|e| e.to_string())?;
    let limit_cycle = match path.hopf.speed().and_then(|v| path.nearest_oscillation(v)) {
        None => None,
        Some(point) => {
            let setup = RunSetup {
                model: &model,
                integrator: configuration.integrator,
                crosswind: 0.0,
                criteria: &settings.path.criteria,
            };
            let (history, failure) =
                record_history(&setup, point.speed, &point.end_state, settings.record_time)
                    .map_err(|e| e.to_string())?;
            if let Some(failure) = failure {
                return Err(format!(
                    "the limit cycle at {:.1} km/h failed: {failure}",
                    point.speed / KMH
                ));
            }
            let inertias = coordinate_inertias(model.parameters());
            Some(LimitCycleEnergy {
                speed: point.speed,
                frequency: point.frequency,
                amplitude: point.vehicle_amplitude(),
                shares: motion_energy_shares(&inertias, &history.states),
            })
        }
    };
    Ok(TrackStability {
        track,
        linear,
        hopf: path.hopf,
        nonlinear_critical: path.nonlinear_critical,
        limit_cycle,
    })
}

/// Analyses every pair on both tracks, all tasks in parallel; the results are in the order of
/// `pairs` and do not depend on the number of threads. A pair whose contact or model cannot be
/// built keeps its place with the error.
pub fn analyse_pairs(
    pairs: &[PairDefinition],
    settings: &PairingSettings,
    base: &Path,
) -> Result<Vec<PairResult>, String> {
    settings.validate()?;
    let tasks: Vec<(usize, TrackKind)> = (0..pairs.len())
        .flat_map(|k| TrackKind::ALL.into_iter().map(move |t| (k, t)))
        .collect();
    let (conicities, stabilities): (Vec<_>, Vec<_>) = rayon::join(
        || pairs.par_iter().map(|p| pair_conicity(p, base)).collect(),
        || {
            tasks
                .par_iter()
                .map(|&(k, track)| track_stability(&pairs[k], track, settings, base))
                .collect::<Vec<_>>()
        },
    );
    let mut stabilities = stabilities.into_iter();
    let mut results = Vec::with_capacity(pairs.len());
    for (pair, conicity) in pairs.iter().zip(conicities) {
        let (Some(straight), Some(curve)) = (stabilities.next(), stabilities.next()) else {
            return Err("internal: a track result is missing".to_string());
        };
        results.push(PairResult {
            pair: pair.clone(),
            conicity,
            straight,
            curve,
        });
    }
    Ok(results)
}

/// One point of the conicity–v_n relation.
#[derive(Debug, Clone, PartialEq)]
pub struct ConicityPointOfPair {
    /// The pair.
    pub pair: String,
    /// tan γe at 3 mm.
    pub conicity: f64,
    /// v_n, m/s.
    pub nonlinear_critical: f64,
}

/// The conicity at which v_n falls to a speed, and the two pairs it is interpolated between.
#[derive(Debug, Clone, PartialEq)]
pub struct ConicityLimit {
    /// The speed, m/s.
    pub speed: f64,
    /// tan γe at 3 mm where v_n reaches `speed`.
    pub conicity: f64,
    /// The pair of lower conicity (v_n at or above `speed`).
    pub below: ConicityPointOfPair,
    /// The pair of higher conicity (v_n below `speed`).
    pub above: ConicityPointOfPair,
}

/// The pairs with both a conicity and a v_n on `track`, by increasing conicity (ties by name).
pub fn conicity_points(results: &[PairResult], track: TrackKind) -> Vec<ConicityPointOfPair> {
    let mut points: Vec<ConicityPointOfPair> = results
        .iter()
        .filter_map(|r| {
            let conicity = r.conicity.as_ref().ok()?.at_reference;
            let v_n = r.on(track).as_ref().ok()?.nonlinear_critical.speed()?;
            Some(ConicityPointOfPair {
                pair: r.pair.name.clone(),
                conicity,
                nonlinear_critical: v_n,
            })
        })
        .collect();
    points.sort_by(|a, b| {
        a.conicity
            .total_cmp(&b.conicity)
            .then_with(|| a.pair.cmp(&b.pair))
    });
    points
}

/// The conicity limit on `track`: going up in conicity through the pairs with a v_n, the first
/// two neighbours with v_n ≥ `speed` then v_n < `speed`, interpolated linearly in conicity.
/// `None` when v_n does not cross `speed` between two such pairs.
pub fn conicity_limit(
    results: &[PairResult],
    track: TrackKind,
    speed: f64,
) -> Option<ConicityLimit> {
    let points = conicity_points(results, track);
    points.windows(2).find_map(|w| {
        let (a, b) = (&w[0], &w[1]);
        if a.nonlinear_critical >= speed && b.nonlinear_critical < speed {
            let t = (a.nonlinear_critical - speed) / (a.nonlinear_critical - b.nonlinear_critical);
            Some(ConicityLimit {
                speed,
                conicity: a.conicity + t * (b.conicity - a.conicity),
                below: a.clone(),
                above: b.clone(),
            })
        } else {
            None
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_pairs_are_valid_and_named_uniquely() {
        let pairs = builtin_pairs();
        assert_eq!(pairs.len(), 14);
        assert_eq!(pairs[0].name, DEFAULT_PAIR);
        assert_eq!(pairs[0].wheelset_geometry, ContactSetup::default());
        for (k, p) in pairs.iter().enumerate() {
            p.validate().unwrap();
            assert!(pairs[..k].iter().all(|q| q.name != p.name));
        }
    }

    #[test]
    fn a_pair_file_defines_pairs_and_rejects_bad_ones() {
        let text = r#"
            [[pair]]
            name = "wide"
            [pair.wheelset_geometry]
            track_gauge = 1.440
        "#;
        let pairs = PairFile::parse(text).unwrap();
        assert_eq!(pairs[0].wheelset_geometry.track_gauge, 1.440);
        assert_eq!(pairs[0].profiles, ProfilePair::default());
        assert_eq!(find_pair("wide", &pairs).unwrap().name, "wide");
        assert!(find_pair("narrow", &pairs)
            .unwrap_err()
            .contains(DEFAULT_PAIR));
        assert!(PairFile::parse(&format!("[[pair]]\nname = \"{DEFAULT_PAIR}\"\n")).is_err());
        assert!(PairFile::parse("[[pair]]\nname = \"a b\"\n").is_err());
        assert!(PairFile::parse("[[pair]]\nname = \"x\"\nwheel = 1\n").is_err());
        assert!(PairFile::parse("[[pair]]\nname = \"x\"\n[[pair]]\nname = \"x\"\n").is_err());
        assert!(PairFile::parse(
            "[[pair]]\nname = \"x\"\n[pair.wheelset_geometry]\ntrack_gauge = 9.0\n"
        )
        .is_err());
    }

    fn result(name: &str, conicity: f64, v_n: Option<f64>) -> PairResult {
        let stability = TrackStability {
            track: TrackKind::Curve,
            linear: Ok(None),
            hopf: Transition::NotInRange,
            nonlinear_critical: v_n.map_or(Transition::NotInRange, |v| Transition::Found {
                lower: v - 1.0,
                upper: v + 1.0,
            }),
            limit_cycle: None,
        };
        PairResult {
            pair: pair(name, "", ProfilePair::default(), ContactSetup::default()),
            conicity: Ok(PairConicity {
                at_reference: conicity,
                curve: Vec::new(),
            }),
            straight: Err("not run".to_string()),
            curve: Ok(stability),
        }
    }

    #[test]
    fn the_conicity_limit_interpolates_between_the_bracketing_pairs() {
        let results = vec![
            result("c", 0.30, Some(80.0)),
            result("a", 0.10, Some(120.0)),
            result("none", 0.20, None),
            result("b", 0.20, Some(100.0)),
        ];
        let limit = conicity_limit(&results, TrackKind::Curve, 90.0).unwrap();
        assert_eq!(
            (limit.below.pair.as_str(), limit.above.pair.as_str()),
            ("b", "c")
        );
        assert!((limit.conicity - 0.25).abs() < 1e-12);
        assert!(conicity_limit(&results, TrackKind::Curve, 130.0).is_none());
        assert!(conicity_limit(&results, TrackKind::Straight, 90.0).is_none());
    }
}
