//! Parameter sweeps (stability maps): the critical speeds of one base case at every point of a
//! design over any fields a case or pair file can set.
//!
//! A specification (TOML, `docs/sweep.md`) names a base — a case (a paper case or one of a case
//! file), optionally a parameter file that replaces the case's configuration, and optionally a
//! wheel–rail pair — and the axes. Each axis names a field and gives its values as a list or as
//! a range with a step; the points are every combination of the axes (the first axis varies
//! slowest). A Latin hypercube adds `n` random points over ranges of other fields, combined
//! with every grid point.
//!
//! A field is `crosswind` (m/s), `curvature` (signed 1/R of a circular track, 1/m; 0 is straight
//! track, the superelevation of the base curve is kept), `configuration.<path>` (any numeric
//! field of the parameter file, e.g. `configuration.track.radius`) or `pair.<path>` (any numeric
//! field of a `[[pair]]` table, e.g. `pair.wheelset_geometry.flange_back_spacing`). Every point
//! is built and validated when the sweep is created, so a bad field or value is reported before
//! anything runs, in the words of the parameter's own validation.
//!
//! At each point the linear critical speed with the frequency and the dominant body of its mode
//! ([`crate::analysis::pairing::linear_critical`]) and the path following of
//! [`crate::analysis::path_following`] (v_h, v_n and the hunting frequency at v_h) are computed,
//! as the specification asks, and, when asked, the running-stability assessment of EN 14363
//! over irregular track at a list of speeds ([`crate::analysis::running_stability`]), about the
//! point's own hunting frequency. A point's result is a [`PointRow`], a deterministic function of
//! the specification and the point's index, so the rows do not depend on where, in what order
//! or on how many threads they are computed.
//!
//! Latin hypercube: McKay, Beckman & Conover, "A comparison of three methods for selecting
//! values of input variables in the analysis of output from a computer code", Technometrics 21
//! (1979): each range is cut into `n` equal strata, each stratum holds exactly one point, the
//! strata are paired between the fields by independent random permutations. The random numbers
//! come from SplitMix64 ([`crate::random::SplitMix64`]), so a seed gives the same design on every machine.

use crate::analysis::cases::{LinearSettings, StabilityCase};
use crate::analysis::pairing::{linear_critical, PairDefinition, PairingSettings};
use crate::analysis::path_following::{follow_path, PathFollowingSettings, Transition, KMH};
use crate::analysis::running_stability::{
    check_frequency, check_length, check_speed_kmh, first_exceeded, SpeedSeries, MAX_SPEEDS,
};
use crate::analysis::sensitivity::{with_field, with_number};
use crate::irregularity::settings::IrregularitySettings;
use crate::irregularity::TrackSpectrum;
use crate::random::SplitMix64;
use crate::track::{CurveGeometry, Track};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Largest number of points of a sweep (checked before any point is built).
pub const MAX_POINTS: usize = 100_000;

/// Largest number of axes (grid axes and Latin-hypercube ranges together).
pub const MAX_AXES: usize = 16;

/// A sweep specification as written in its TOML file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// What every point starts from.
    #[serde(default)]
    pub base: BaseSpec,
    /// What is computed at each point.
    #[serde(default)]
    pub compute: ComputeSpec,
    /// Speed range and resolution of the critical speeds.
    #[serde(default)]
    pub settings: SettingsSpec,
    /// The running-stability assessment's speeds and track (`[compute] running_stability`).
    #[serde(default)]
    pub running_stability: RunningStabilitySpec,
    /// The grid axes, `[[axis]]` tables.
    #[serde(default, rename = "axis")]
    pub axes: Vec<AxisSpec>,
    /// A random design over further fields.
    #[serde(default)]
    pub latin_hypercube: Option<LatinHypercubeSpec>,
}

/// The base of a sweep; file names are relative to the specification's folder.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseSpec {
    /// A paper case or a case of `cases`. Default `no-aero`.
    #[serde(default = "default_case")]
    pub case: String,
    /// A case file (`[[case]]` tables).
    #[serde(default)]
    pub cases: Option<String>,
    /// A parameter file whose configuration replaces the case's (the crosswind stays).
    #[serde(default)]
    pub parameters: Option<String>,
    /// A built-in pair or a pair of `pairs`, put into the case.
    #[serde(default)]
    pub pair: Option<String>,
    /// A pair file (`[[pair]]` tables).
    #[serde(default)]
    pub pairs: Option<String>,
}

fn default_case() -> String {
    "no-aero".to_string()
}

impl Default for BaseSpec {
    fn default() -> Self {
        BaseSpec {
            case: default_case(),
            cases: None,
            parameters: None,
            pair: None,
            pairs: None,
        }
    }
}

/// What is computed at each point; v_h and v_n come from the same path following.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComputeSpec {
    /// The linear critical speed, its frequency and dominant body. Default true.
    #[serde(default = "yes")]
    pub linear: bool,
    /// The Hopf speed v_h and the hunting frequency there. Default true.
    #[serde(default = "yes")]
    pub hopf: bool,
    /// The nonlinear critical speed v_n. Default true.
    #[serde(default = "yes")]
    pub nonlinear: bool,
    /// The running-stability assessment over irregular track (`[running_stability]`).
    /// Default false.
    #[serde(default)]
    pub running_stability: bool,
}

fn yes() -> bool {
    true
}

impl Default for ComputeSpec {
    fn default() -> Self {
        ComputeSpec {
            linear: true,
            hopf: true,
            nonlinear: true,
            running_stability: false,
        }
    }
}

impl ComputeSpec {
    /// True when the path following runs.
    pub fn path_following(&self) -> bool {
        self.hopf || self.nonlinear
    }
}

/// The running-stability assessment at each point, as `railhunt running-stability` makes it:
/// the point's vehicle from the quasi-static state of the design track over irregular track at
/// each speed, ΣY and the bogie-frame acceleration against their limits. The track is the
/// point's own `[irregularity]` when its parameter file has one, else the spectrum (or file)
/// named here; the filter's f0 is `frequency_hz`, else the point's hunting frequency at v_h,
/// else the frequency of its linear critical mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunningStabilitySpec {
    /// Speeds, km/h. Default 200, 220, …, 380.
    #[serde(default = "default_assessment_speeds")]
    pub speeds_kmh: Vec<f64>,
    /// Length of track run at each speed, m. Default 2000.
    #[serde(default = "default_assessment_length")]
    pub length_m: f64,
    /// Named spectrum of the synthetic track. Default `german-low`.
    #[serde(default = "default_spectrum")]
    pub spectrum: String,
    /// Seed of the synthetic track. Default 1.
    #[serde(default = "default_seed")]
    pub seed: u64,
    /// A measured irregularity file instead of the spectrum (relative to the specification).
    #[serde(default)]
    pub file: Option<String>,
    /// The filter's f0, Hz (default: the point's hunting frequency).
    #[serde(default)]
    pub frequency_hz: Option<f64>,
}

fn default_assessment_speeds() -> Vec<f64> {
    (0..10).map(|k| 200.0 + 20.0 * k as f64).collect()
}

fn default_assessment_length() -> f64 {
    2000.0
}

fn default_spectrum() -> String {
    "german-low".to_string()
}

fn default_seed() -> u64 {
    1
}

impl Default for RunningStabilitySpec {
    fn default() -> Self {
        RunningStabilitySpec {
            speeds_kmh: default_assessment_speeds(),
            length_m: default_assessment_length(),
            spectrum: default_spectrum(),
            seed: default_seed(),
            file: None,
            frequency_hz: None,
        }
    }
}

impl RunningStabilitySpec {
    /// Checks the speeds, the length, the frequency and the spectrum's name.
    fn validate(&self, compute: &ComputeSpec) -> Result<(), String> {
        let table = "[running_stability]";
        if self.speeds_kmh.is_empty() || self.speeds_kmh.len() > MAX_SPEEDS {
            return Err(format!(
                "{table}: speeds_kmh has {} speeds; give 1 to {MAX_SPEEDS}",
                self.speeds_kmh.len()
            ));
        }
        for &speed in &self.speeds_kmh {
            check_speed_kmh(&format!("{table}: speed"), speed)?;
        }
        check_length(&format!("{table}: length_m"), self.length_m)?;
        if let Some(f) = self.frequency_hz {
            check_frequency(&format!("{table}: frequency_hz"), f)?;
        } else if !(compute.hopf || compute.linear) {
            return Err(format!(
                "{table}: the filter needs f0: set frequency_hz, or compute hopf or linear \
                 (whose frequency is then used)"
            ));
        }
        TrackSpectrum::from_name(&self.spectrum).map_err(|e| format!("{table}: spectrum: {e}"))?;
        Ok(())
    }

    /// The irregularity of a point whose own parameter file names none.
    fn track(&self) -> IrregularitySettings {
        IrregularitySettings::for_run(
            self.length_m,
            &self.spectrum,
            self.seed,
            self.file.as_ref().map(Into::into),
        )
    }
}

/// Speed range and resolution; every field optional, default the coarse settings of
/// `railhunt pairing` ([`PairingSettings::default`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettingsSpec {
    /// Lowest and highest speed, km/h.
    pub speed_range_kmh: Option<[f64; 2]>,
    /// Step of the path following's speed grid, km/h.
    pub speed_step_kmh: Option<f64>,
    /// Width to which v_h and v_n are bracketed, km/h.
    pub tolerance_kmh: Option<f64>,
    /// Scan step of the linear critical speed, km/h.
    pub linear_scan_step_kmh: Option<f64>,
    /// Bisection tolerance of the linear critical speed, km/h.
    pub linear_tolerance_kmh: Option<f64>,
    /// Longest simulated time of one run of the path following, s.
    pub max_run_time_s: Option<f64>,
}

impl SettingsSpec {
    /// The path-following and linear settings, validated.
    pub fn resolve(&self) -> Result<(PathFollowingSettings, LinearSettings), String> {
        let defaults = PairingSettings::default();
        let mut path = defaults.path;
        let mut linear = defaults.linear;
        if let Some([low, high]) = self.speed_range_kmh {
            path.speed_range = (low * KMH, high * KMH);
        }
        if let Some(step) = self.speed_step_kmh {
            path.speed_step = step * KMH;
        }
        if let Some(tolerance) = self.tolerance_kmh {
            path.tolerance = tolerance * KMH;
        }
        if let Some(time) = self.max_run_time_s {
            path.criteria.max_time = time;
        }
        if let Some(step) = self.linear_scan_step_kmh {
            linear.scan_step = step * KMH;
        }
        if let Some(tolerance) = self.linear_tolerance_kmh {
            linear.tolerance = tolerance * KMH;
        }
        path.validate().map_err(|e| format!("[settings]: {e}"))?;
        let (low, high) = path.speed_range;
        let span = high - low;
        let positive_below = |x: f64| x.is_finite() && x > 0.0 && x <= span;
        if !(positive_below(linear.scan_step) && positive_below(linear.tolerance)) {
            return Err(format!(
                "[settings]: linear_scan_step_kmh {} and linear_tolerance_kmh {} must be above 0 \
                 and at most the speed range ({} km/h)",
                linear.scan_step / KMH,
                linear.tolerance / KMH,
                span / KMH
            ));
        }
        Ok((path, linear))
    }
}

/// One grid axis: a field and its values, as a list or as a range with a step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisSpec {
    /// The field (see the module documentation).
    pub field: String,
    /// The values.
    #[serde(default)]
    pub values: Option<Vec<f64>>,
    /// First value of a range.
    #[serde(default)]
    pub from: Option<f64>,
    /// Last value of a range (included when a whole number of steps away).
    #[serde(default)]
    pub to: Option<f64>,
    /// Step of a range (negative for a decreasing range).
    #[serde(default)]
    pub step: Option<f64>,
}

impl AxisSpec {
    /// The values of the axis, checked: finite, at least one, at most [`MAX_POINTS`].
    pub fn values(&self) -> Result<Vec<f64>, String> {
        let name = &self.field;
        match (&self.values, self.from, self.to, self.step) {
            (Some(values), None, None, None) => {
                if values.is_empty() {
                    return Err(format!("axis '{name}': the list of values is empty"));
                }
                if values.len() > MAX_POINTS {
                    return Err(format!(
                        "axis '{name}': {} values, at most {MAX_POINTS} allowed",
                        values.len()
                    ));
                }
                if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
                    return Err(format!("axis '{name}': value {bad} is not finite"));
                }
                Ok(values.clone())
            }
            (None, Some(from), Some(to), Some(step)) => range_values(name, from, to, step),
            _ => Err(format!(
                "axis '{name}': give either `values = [...]` or all of `from`, `to` and `step`"
            )),
        }
    }
}

/// `from, from + step, …` up to `to`, each rounded to 12 significant digits (so that
/// 0.1-steps print as 0.3, not 0.30000000000000004; Latin-hypercube values are rounded alike).
fn range_values(name: &str, from: f64, to: f64, step: f64) -> Result<Vec<f64>, String> {
    if !(from.is_finite() && to.is_finite() && step.is_finite()) {
        return Err(format!(
            "axis '{name}': from {from}, to {to} and step {step} must be finite"
        ));
    }
    if step == 0.0 {
        return Err(format!("axis '{name}': the step must not be 0"));
    }
    let steps = (to - from) / step;
    if steps < -1e-9 {
        return Err(format!(
            "axis '{name}': the range from {from} to {to} with step {step} is empty (the step \
             must point from `from` towards `to`)"
        ));
    }
    let count = (steps + 1e-9).floor() + 1.0;
    if count > MAX_POINTS as f64 {
        return Err(format!(
            "axis '{name}': {count} values, at most {MAX_POINTS} allowed"
        ));
    }
    Ok((0..count as usize)
        .map(|k| round_significant(from + k as f64 * step))
        .collect())
}

fn round_significant(x: f64) -> f64 {
    format!("{x:.11e}").parse().unwrap_or(x)
}

/// A Latin-hypercube design: `n` points over the ranges, from `seed`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LatinHypercubeSpec {
    /// Seed of the random numbers.
    pub seed: u64,
    /// Number of points.
    pub n: usize,
    /// The fields and their ranges, `[[latin_hypercube.range]]` tables.
    #[serde(rename = "range")]
    pub ranges: Vec<RangeSpec>,
}

/// The range of one field of a Latin hypercube.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeSpec {
    /// The field.
    pub field: String,
    /// Lower end.
    pub low: f64,
    /// Upper end (above `low`).
    pub high: f64,
}

/// A Latin hypercube of `n` points in the unit cube of `dimensions` dimensions: in every
/// dimension each of the `n` strata `[k/n, (k+1)/n)` holds exactly one point, at a uniform
/// random place inside it; the strata are shuffled per dimension (Fisher–Yates).
pub fn latin_hypercube(n: usize, dimensions: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut random = SplitMix64::new(seed);
    let mut points = vec![vec![0.0; dimensions]; n];
    for d in 0..dimensions {
        let mut strata: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            strata.swap(i, random.below(i + 1));
        }
        for (point, stratum) in points.iter_mut().zip(strata) {
            point[d] = (stratum as f64 + random.next_f64()) / n as f64;
        }
    }
    points
}

/// What an axis changes.
#[derive(Debug, Clone, PartialEq)]
enum Field {
    Crosswind,
    Curvature,
    Configuration(String),
    Pair(String),
}

impl Field {
    fn parse(name: &str) -> Result<Field, String> {
        match name {
            "crosswind" => Ok(Field::Crosswind),
            "curvature" => Ok(Field::Curvature),
            _ => {
                if let Some(path) = name.strip_prefix("configuration.") {
                    Ok(Field::Configuration(path.to_string()))
                } else if let Some(path) = name.strip_prefix("pair.") {
                    Ok(Field::Pair(path.to_string()))
                } else {
                    Err(format!(
                        "unknown field '{name}': an axis names `crosswind`, `curvature`, \
                         `configuration.<field of the parameter file>` (e.g. \
                         configuration.track.radius) or `pair.<field of a [[pair]] table>` \
                         (e.g. pair.wheelset_geometry.flange_back_spacing)"
                    ))
                }
            }
        }
    }
}

/// The track of signed curvature `kappa` (1/m): straight for 0, else a circular curve with the
/// superelevation and cant base of the base track's curve (none on straight track).
fn track_with_curvature(base: &Track, kappa: f64) -> Result<Track, String> {
    if kappa == 0.0 {
        return Ok(Track::Straight);
    }
    let (superelevation, rail_centre_distance) = match base {
        Track::Straight => (0.0, crate::track::DEFAULT_RAIL_CENTRE_DISTANCE),
        Track::Circular(c) => (c.superelevation, c.rail_centre_distance),
        Track::Transition(l) => (l.curve.superelevation, l.curve.rail_centre_distance),
    };
    let curve = CurveGeometry {
        radius: 1.0 / kappa,
        superelevation,
        rail_centre_distance,
    };
    curve
        .validate()
        .map_err(|e| format!("curvature {kappa} 1/m: {e}"))?;
    Ok(Track::Circular(curve))
}

/// A sweep ready to run: the specification, the base and every point, all validated.
#[derive(Debug, Clone)]
pub struct Sweep {
    spec: SweepSpec,
    base_case: StabilityCase,
    base_pair: Option<PairDefinition>,
    fields: Vec<String>,
    parsed: Vec<Field>,
    points: Vec<Vec<f64>>,
    path: PathFollowingSettings,
    linear: LinearSettings,
    hash: String,
}

impl Sweep {
    /// Builds the design of `spec` on `base_case` (with `base_pair` put into it, when given) and
    /// checks every point: a bad field, an empty range or a value outside a parameter's range
    /// is an error here, before anything runs.
    pub fn new(
        spec: SweepSpec,
        base_case: StabilityCase,
        base_pair: Option<PairDefinition>,
    ) -> Result<Sweep, String> {
        let (path, linear) = spec.settings.resolve()?;
        if !(spec.compute.linear || spec.compute.path_following() || spec.compute.running_stability)
        {
            return Err(
                "[compute]: nothing to compute; set linear, hopf, nonlinear or running_stability"
                    .to_string(),
            );
        }
        if spec.compute.running_stability {
            spec.running_stability.validate(&spec.compute)?;
        }
        let mut fields: Vec<String> = spec.axes.iter().map(|a| a.field.clone()).collect();
        if let Some(lhs) = &spec.latin_hypercube {
            fields.extend(lhs.ranges.iter().map(|r| r.field.clone()));
        }
        if fields.is_empty() {
            return Err("the sweep has no axis: add [[axis]] tables or a [latin_hypercube]".into());
        }
        if fields.len() > MAX_AXES {
            return Err(format!("{} axes, at most {MAX_AXES} allowed", fields.len()));
        }
        for (k, field) in fields.iter().enumerate() {
            if fields[..k].contains(field) {
                return Err(format!("field '{field}' is swept twice"));
            }
        }
        let parsed = fields
            .iter()
            .map(|f| Field::parse(f))
            .collect::<Result<Vec<_>, _>>()?;
        let points = design_points(&spec)?;
        let base_pair = match base_pair {
            Some(pair) => Some(pair),
            None if parsed.iter().any(|f| matches!(f, Field::Pair(_))) => Some(PairDefinition {
                name: "base".to_string(),
                description: "the profiles and wheelset geometry of the base case".to_string(),
                profiles: base_case.configuration.profiles.clone(),
                wheelset_geometry: base_case.configuration.wheelset_geometry,
            }),
            None => None,
        };
        base_case.validate()?;
        if let Some(pair) = &base_pair {
            pair.validate()?;
        }
        let identity = serde_json::json!([spec, base_case, base_pair]).to_string();
        let hash = format!("{:016x}", crate::fmi::hash::fnv1a_64(identity.as_bytes()));
        let sweep = Sweep {
            spec,
            base_case,
            base_pair,
            fields,
            parsed,
            points,
            path,
            linear,
            hash,
        };
        for k in 0..sweep.points.len() {
            sweep
                .case(k)
                .map_err(|e| format!("point {k} ({}): {e}", sweep.describe(k)))?;
        }
        Ok(sweep)
    }

    /// The specification.
    pub fn spec(&self) -> &SweepSpec {
        &self.spec
    }

    /// The swept fields, grid axes first, in the order of the values of a point.
    pub fn fields(&self) -> &[String] {
        &self.fields
    }

    /// The values of every point.
    pub fn points(&self) -> &[Vec<f64>] {
        &self.points
    }

    /// Number of grid axes (the first fields); the rest are Latin-hypercube fields.
    pub fn grid_axes(&self) -> usize {
        self.spec.axes.len()
    }

    /// Identity of the specification and its base (FNV-1a 64 of their canonical JSON, hex):
    /// the rows of a checkpoint carry it, so that rows of another sweep are never mixed in.
    pub fn hash(&self) -> &str {
        &self.hash
    }

    /// `field = value, …` of point `k`.
    pub fn describe(&self, k: usize) -> String {
        self.fields
            .iter()
            .zip(&self.points[k])
            .map(|(f, v)| format!("{f} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The case of point `k`: the base with the pair fields put into the pair, the pair into
    /// the case, then the crosswind, the curvature and the configuration fields; validated.
    pub fn case(&self, k: usize) -> Result<StabilityCase, String> {
        let values = self.points.get(k).ok_or_else(|| {
            format!(
                "point {k} does not exist: the sweep has points 0 to {}",
                self.points.len().saturating_sub(1)
            )
        })?;
        let mut case = self.base_case.clone();
        if let Some(base_pair) = &self.base_pair {
            let mut pair = base_pair.clone();
            for (field, &value) in self.parsed.iter().zip(values) {
                if let Field::Pair(path) = field {
                    pair = with_number(&pair, path, value).map_err(|e| format!("pair: {e}"))?;
                }
            }
            pair.validate()
                .map_err(|e| format!("pair fields {}: {e}", self.describe(k)))?;
            pair.apply_to(&mut case);
        }
        for (field, &value) in self.parsed.iter().zip(values) {
            match field {
                Field::Crosswind => case.crosswind = value,
                Field::Curvature => {
                    case.configuration.track =
                        track_with_curvature(&case.configuration.track, value)?
                }
                _ => {}
            }
        }
        for (field, &value) in self.parsed.iter().zip(values) {
            if let Field::Configuration(path) = field {
                case.configuration = with_field(&case.configuration, path, value)?;
            }
        }
        case.validate()?;
        Ok(case)
    }

    /// Computes point `k` (relative profile files against `base`); a failure is a row with
    /// status `failed` and its message, never an error.
    pub fn compute(&self, k: usize, base: &Path) -> PointRow {
        let clock = std::time::Instant::now();
        let mut row = PointRow::blank(
            self.hash.clone(),
            k,
            self.points.get(k).cloned().unwrap_or_default(),
        );
        if let Err(e) = self.compute_into(k, base, &mut row) {
            row.status = PointStatus::Failed;
            row.error = e;
        }
        row.seconds = round_to(clock.elapsed().as_secs_f64(), 3);
        row
    }

    fn compute_into(&self, k: usize, base: &Path, row: &mut PointRow) -> Result<(), String> {
        let case = self.case(k)?;
        // The critical speeds are those of the design track; a point's own irregularity is
        // the track of its running-stability assessment.
        let mut design = case.configuration.clone();
        design.irregularity = IrregularitySettings::default();
        let table = design.contact_table(base)?;
        let model = Arc::new(design.build_model_with_table(table.clone(), base)?);
        let compute = self.spec.compute;
        let (linear, path) = rayon::join(
            || {
                compute.linear.then(|| {
                    linear_critical(&model, case.crosswind, self.path.speed_range, &self.linear)
                })
            },
            || {
                compute.path_following().then(|| {
                    follow_path(
                        &model,
                        case.configuration.integrator,
                        case.crosswind,
                        &self.path,
                        &|| {},
                    )
                    .map_err(|e| e.to_string())
                })
            },
        );
        let mut notes = Vec::new();
        let mut errors = Vec::new();
        match linear {
            Some(Ok(Some(found))) => {
                row.linear_kmh = Some(round_to(found.speed / KMH, 2));
                row.linear_hz = Some(round_to(found.mode.frequency(), 3));
                row.linear_body = found.shares.map(|s| s.dominant().name().to_string());
            }
            Some(Ok(None)) => notes.push("linear: stable over the speed range".to_string()),
            Some(Err(e)) => errors.push(format!("linear: {e}")),
            None => {}
        }
        match path {
            Some(Ok(path)) => {
                if compute.hopf {
                    row.hopf_kmh = transition_kmh(&path.hopf, "v_h", &mut notes);
                    row.hunting_hz = path
                        .hopf
                        .speed()
                        .and_then(|v| path.nearest_oscillation(v))
                        .and_then(|p| p.frequency)
                        .map(|f| round_to(f, 3));
                }
                if compute.nonlinear {
                    row.nonlinear_kmh = transition_kmh(&path.nonlinear_critical, "v_n", &mut notes);
                }
            }
            Some(Err(e)) => errors.push(format!("path following: {e}")),
            None => {}
        }
        if compute.running_stability {
            let spec = &self.spec.running_stability;
            match spec.frequency_hz.or(row.hunting_hz).or(row.linear_hz) {
                None => errors.push(
                    "running stability: no hunting frequency for the filter's f0 (no v_h and no linear critical speed in the range); set [running_stability] frequency_hz"
                        .to_string(),
                ),
                Some(frequency) => {
                    let mut irregular = case.configuration.clone();
                    if irregular.irregularity.is_design_track() {
                        irregular.irregularity = spec.track();
                    }
                    let irregular_model =
                        Arc::new(irregular.build_model_with_table(table, base)?);
                    let speeds: Vec<f64> = spec.speeds_kmh.iter().map(|v| v * KMH).collect();
                    let series = SpeedSeries {
                        design: &model,
                        irregular: &irregular_model,
                        integrator: irregular.integrator,
                        crosswind: case.crosswind,
                        length: spec.length_m,
                        frequency,
                    };
                    let results = series.assess(&speeds, &|| {});
                    let kmh = |v: Option<f64>| v.map(|v| round_to(v / KMH, 2));
                    let (sum_y, sum_y_ratio) =
                        first_exceeded(&speeds, &results, |a| &a.guiding_force);
                    let (frame, frame_ratio) =
                        first_exceeded(&speeds, &results, |a| &a.frame_acceleration);
                    row.running_f0_hz = Some(round_to(frequency, 3));
                    row.sum_y_exceeded_kmh = kmh(sum_y);
                    row.sum_y_max_ratio = sum_y_ratio.map(|r| round_to(r, 4));
                    row.frame_exceeded_kmh = kmh(frame);
                    row.frame_max_ratio = frame_ratio.map(|r| round_to(r, 4));
                    let failed: Vec<String> = speeds
                        .iter()
                        .zip(&results)
                        .filter_map(|(v, r)| {
                            r.as_ref()
                                .err()
                                .map(|e| format!("{:.1} km/h: {e}", v / KMH))
                        })
                        .collect();
                    if failed.len() == speeds.len() {
                        errors.push(format!("running stability: {}", failed.join("; ")));
                    } else if !failed.is_empty() {
                        notes.push(format!("running stability not assessed at {}", failed.join("; ")));
                    }
                    if sum_y.is_none() && frame.is_none() && failed.is_empty() {
                        notes.push("running stability: both criteria hold at every speed".to_string());
                    }
                }
            }
        }
        row.note = notes.join("; ");
        if errors.is_empty() {
            Ok(())
        } else {
            Err(errors.join("; "))
        }
    }
}

fn transition_kmh(transition: &Transition, name: &str, notes: &mut Vec<String>) -> Option<f64> {
    let speed = transition.speed().map(|v| round_to(v / KMH, 2));
    if speed.is_none() {
        notes.push(format!("{name}: {}", transition.describe()));
    }
    speed
}

fn round_to(x: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    (x * scale).round() / scale
}

/// Every point of the design: the product of the grid axes (first axis slowest), each combined
/// with every Latin-hypercube point.
fn design_points(spec: &SweepSpec) -> Result<Vec<Vec<f64>>, String> {
    let mut axes: Vec<Vec<Vec<f64>>> = Vec::new();
    for axis in &spec.axes {
        axes.push(axis.values()?.into_iter().map(|v| vec![v]).collect());
    }
    if let Some(lhs) = &spec.latin_hypercube {
        if lhs.n == 0 || lhs.n > MAX_POINTS {
            return Err(format!(
                "[latin_hypercube]: n = {} points; allowed 1 to {MAX_POINTS}",
                lhs.n
            ));
        }
        if lhs.ranges.is_empty() {
            return Err("[latin_hypercube]: no [[latin_hypercube.range]]".to_string());
        }
        for r in &lhs.ranges {
            if !(r.low.is_finite() && r.high.is_finite() && r.low < r.high) {
                return Err(format!(
                    "[latin_hypercube] range '{}': low {} and high {} must be finite with low \
                     below high",
                    r.field, r.low, r.high
                ));
            }
        }
        let unit = latin_hypercube(lhs.n, lhs.ranges.len(), lhs.seed);
        axes.push(
            unit.into_iter()
                .map(|u| {
                    u.iter()
                        .zip(&lhs.ranges)
                        .map(|(x, r)| round_significant(r.low + x * (r.high - r.low)))
                        .collect()
                })
                .collect(),
        );
    }
    let mut count: usize = 1;
    for axis in &axes {
        count = count
            .checked_mul(axis.len())
            .filter(|&c| c <= MAX_POINTS)
            .ok_or_else(|| format!("the sweep has more than {MAX_POINTS} points"))?;
    }
    let mut points = vec![Vec::new()];
    for axis in &axes {
        points = points
            .iter()
            .flat_map(|head| {
                axis.iter().map(move |tail| {
                    let mut point = head.clone();
                    point.extend_from_slice(tail);
                    point
                })
            })
            .collect();
    }
    Ok(points)
}

/// Whether a point's computation succeeded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointStatus {
    /// Everything asked for was computed (a speed may still be absent: see the note).
    Ok,
    /// The model could not be built or an analysis failed (see the error).
    Failed,
}

/// The result of one point: one line of the checkpoint (JSON) and one row of the CSV.
/// Speeds in km/h rounded to 0.01, frequencies in Hz to 0.001.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointRow {
    /// [`Sweep::hash`] of the sweep the row belongs to.
    pub spec: String,
    /// Index of the point.
    pub point: usize,
    /// The values of the swept fields.
    pub values: Vec<f64>,
    /// Whether it worked.
    pub status: PointStatus,
    /// Linear critical speed.
    pub linear_kmh: Option<f64>,
    /// Frequency of the mode that loses stability at the linear critical speed.
    pub linear_hz: Option<f64>,
    /// The body that carries most of that mode's kinetic energy (`bogies`, `car-body`).
    pub linear_body: Option<String>,
    /// Hopf speed v_h.
    pub hopf_kmh: Option<f64>,
    /// Hunting frequency of the limit cycle nearest v_h.
    pub hunting_hz: Option<f64>,
    /// Nonlinear critical speed v_n.
    pub nonlinear_kmh: Option<f64>,
    /// The f0 of the running-stability assessment, Hz.
    #[serde(default)]
    pub running_f0_hz: Option<f64>,
    /// The lowest assessed speed at which the ΣY criterion fails.
    #[serde(default)]
    pub sum_y_exceeded_kmh: Option<f64>,
    /// The largest ratio of ΣY's sliding rms to its limit over the assessed speeds.
    #[serde(default)]
    pub sum_y_max_ratio: Option<f64>,
    /// The lowest assessed speed at which the bogie-frame acceleration criterion fails.
    #[serde(default)]
    pub frame_exceeded_kmh: Option<f64>,
    /// The largest ratio of the frame acceleration's sliding rms to its limit.
    #[serde(default)]
    pub frame_max_ratio: Option<f64>,
    /// Why a speed that was asked for is absent (none in range, below the range, …).
    pub note: String,
    /// What failed.
    pub error: String,
    /// Wall time of the point, s (in the checkpoint and the JSON record, not in the CSV).
    pub seconds: f64,
}

impl PointRow {
    /// The row of point `point` of the sweep with hash `spec` at `values`, before anything is
    /// computed: status ok, no results, no note, no error.
    pub fn blank(spec: String, point: usize, values: Vec<f64>) -> Self {
        PointRow {
            spec,
            point,
            values,
            status: PointStatus::Ok,
            linear_kmh: None,
            linear_hz: None,
            linear_body: None,
            hopf_kmh: None,
            hunting_hz: None,
            nonlinear_kmh: None,
            running_f0_hz: None,
            sum_y_exceeded_kmh: None,
            sum_y_max_ratio: None,
            frame_exceeded_kmh: None,
            frame_max_ratio: None,
            note: String::new(),
            error: String::new(),
            seconds: 0.0,
        }
    }

    /// The row as one line of JSON (no newline).
    pub fn to_json_line(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

/// The rows of a checkpoint file's text that belong to `sweep`, by point (first row of a point
/// kept). A last line without its newline (cut off by an interruption) is ignored; any other
/// line that is not a row of this sweep is an error.
pub fn read_checkpoint(sweep: &Sweep, text: &str) -> Result<Vec<Option<PointRow>>, String> {
    let mut rows: Vec<Option<PointRow>> = vec![None; sweep.points.len()];
    let complete = text.rfind('\n').map_or("", |end| &text[..end]);
    for (number, line) in complete.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let row: PointRow = serde_json::from_str(line)
            .map_err(|e| format!("line {}: not a sweep row ({e})", number + 1))?;
        if row.spec != sweep.hash {
            return Err(format!(
                "line {}: a row of another sweep (spec {}, this one {}); use another output \
                 folder for a changed specification",
                number + 1,
                row.spec,
                sweep.hash
            ));
        }
        match sweep.points.get(row.point) {
            Some(values) if same_values(values, &row.values) => {}
            _ => {
                return Err(format!(
                    "line {}: point {} with values {:?} is not a point of this sweep",
                    number + 1,
                    row.point,
                    row.values
                ))
            }
        }
        let slot = &mut rows[row.point];
        if slot.is_none() {
            *slot = Some(row);
        }
    }
    Ok(rows)
}

/// Whether the values read back from a checkpoint are the point's: equal to 1e-12 relative
/// (the JSON text of a number need not parse back to the last bit).
fn same_values(point: &[f64], read: &[f64]) -> bool {
    point.len() == read.len()
        && point
            .iter()
            .zip(read)
            .all(|(a, b)| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()))
}

/// The CSV of the rows (sorted by point): `point`, the fields, `status`, `linear_kmh`,
/// `linear_hz`, `linear_body`, `hopf_kmh`, `hunting_hz`, `nonlinear_kmh`, with
/// `running_stability` also `running_f0_hz`, `sum_y_exceeded_kmh`, `sum_y_max_ratio`,
/// `frame_exceeded_kmh`, `frame_max_ratio`, then `note`, `error`; an empty field is a value
/// not asked for or not found (the note says which).
pub fn rows_csv(fields: &[String], running_stability: bool, rows: &[PointRow]) -> String {
    let mut header = vec!["point".to_string()];
    header.extend(fields.iter().cloned());
    header.extend(
        [
            "status",
            "linear_kmh",
            "linear_hz",
            "linear_body",
            "hopf_kmh",
            "hunting_hz",
            "nonlinear_kmh",
        ]
        .map(String::from),
    );
    if running_stability {
        header.extend(
            [
                "running_f0_hz",
                "sum_y_exceeded_kmh",
                "sum_y_max_ratio",
                "frame_exceeded_kmh",
                "frame_max_ratio",
            ]
            .map(String::from),
        );
    }
    header.extend(["note", "error"].map(String::from));
    let mut text = header.join(",");
    text.push('\n');
    let number = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
    let mut sorted: Vec<&PointRow> = rows.iter().collect();
    sorted.sort_by_key(|r| r.point);
    for row in sorted {
        let mut line = vec![row.point.to_string()];
        line.extend(row.values.iter().map(|v| format!("{v}")));
        line.push(
            match row.status {
                PointStatus::Ok => "ok",
                PointStatus::Failed => "failed",
            }
            .to_string(),
        );
        line.push(number(row.linear_kmh));
        line.push(number(row.linear_hz));
        line.push(row.linear_body.clone().unwrap_or_default());
        line.push(number(row.hopf_kmh));
        line.push(number(row.hunting_hz));
        line.push(number(row.nonlinear_kmh));
        if running_stability {
            line.push(number(row.running_f0_hz));
            line.push(number(row.sum_y_exceeded_kmh));
            line.push(number(row.sum_y_max_ratio));
            line.push(number(row.frame_exceeded_kmh));
            line.push(number(row.frame_max_ratio));
        }
        line.push(csv_text(&row.note));
        line.push(csv_text(&row.error));
        text.push_str(&line.join(","));
        text.push('\n');
    }
    text
}

/// A text field of a CSV row: quoted (RFC 4180) when it holds a comma, a quote or a line break.
fn csv_text(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
