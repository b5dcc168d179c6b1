//! The named stability cases of the paper (§4.1, §4.2 and §5) and cases a user defines in a
//! TOML file, and their analysis: the path following of
//! [`crate::analysis::path_following`] beside the linear critical speed of
//! [`crate::analysis::equilibrium::linear_critical_speed`].
//!
//! Paper cases. On the paper's curve (R = 6000 m, h = 0.06 m; [`Configuration::default`]):
//! `no-aero`; `lift-positive` and `lift-negative`, lift only with C_L = 0.11563 and −0.12441
//! (§4.1) at zero crosswind; `crosswind-centrifugal-10.7`, `crosswind-centrifugal-5.4`,
//! `crosswind-centripetal-5.4`, `crosswind-centripetal-10.7`, the coefficients of Table 2 held
//! constant over the speed sweep with the crosswind U = v_f in `v² + U²` of Eq. (11), as the
//! paper applies them. On straight track (§5, Fig. 14): `straight-no-aero` and
//! `straight-crosswind-10.7` (the 10.7 m/s row of Table 2, wind towards +y).
//!
//! A case file holds any number of `[[case]]` tables:
//!
//! ```toml
//! [[case]]
//! name = "soft-yaw-damper"
//! description = "curve, positive lift, half the yaw damping"
//! crosswind = 0.0            # m/s, + = centrifugal (towards +y)
//! # Any field of the parameter file (Configuration); every one optional, default the paper's curve.
//! [case.configuration.vehicle.secondary.yaw_damper]
//! damping = 1.445e5
//! [case.configuration.aero.model]
//! kind = "constant"
//! lift = 0.05
//! ```
//!
//! A straight-track case sets `[case.configuration.track]` with `kind = "straight"`.

use crate::aero::{
    AeroCoefficients, AeroModel, TABLE2_CENTRIFUGAL_10_7, TABLE2_CENTRIFUGAL_5_4,
    TABLE2_CENTRIPETAL_10_7, TABLE2_CENTRIPETAL_5_4,
};
use crate::analysis::equilibrium::{linear_critical_speed, Mode};
use crate::analysis::path_following::{follow_path, PathFollowing, PathFollowingSettings, KMH};
use crate::configuration::Configuration;
use crate::track::Track;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// Names of the seven cases on the paper's curve, in the order of §4.1 and §4.2.
pub const CURVE_CASES: [&str; 7] = [
    "no-aero",
    "lift-positive",
    "lift-negative",
    "crosswind-centrifugal-10.7",
    "crosswind-centrifugal-5.4",
    "crosswind-centripetal-5.4",
    "crosswind-centripetal-10.7",
];

/// Names of the two cases on straight track (§5).
pub const STRAIGHT_CASES: [&str; 2] = ["straight-no-aero", "straight-crosswind-10.7"];

/// One case: a configuration (vehicle, contact, track, aerodynamics, integrator) and a steady
/// crosswind speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StabilityCase {
    /// Name (letters, digits, `-`, `_`, `.`), used on the command line and in file names.
    pub name: String,
    /// What the case is.
    #[serde(default)]
    pub description: String,
    /// Steady crosswind speed U, m/s (positive = centrifugal = towards +y).
    #[serde(default)]
    pub crosswind: f64,
    /// Everything else; every field optional (default: the paper's vehicle on its curve).
    #[serde(default)]
    pub configuration: Configuration,
}

impl StabilityCase {
    /// Checks the name, the crosswind and the configuration.
    pub fn validate(&self) -> Result<(), String> {
        let name_ok = !self.name.is_empty()
            && self.name.len() <= 64
            && self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if !name_ok {
            return Err(format!(
                "case name '{}' must be 1 to 64 characters of letters, digits, '-', '_' and '.'",
                self.name
            ));
        }
        if self.name == "all" {
            return Err("case name 'all' is reserved for every case".to_string());
        }
        if !(self.crosswind.is_finite() && self.crosswind.abs() <= 60.0) {
            return Err(format!(
                "case '{}': crosswind {} m/s must be finite and within ±60 m/s",
                self.name, self.crosswind
            ));
        }
        self.configuration
            .validate()
            .map_err(|e| format!("case '{}': {e}", self.name))
    }

    /// True when the case runs on straight track.
    pub fn is_straight(&self) -> bool {
        self.configuration.track == Track::Straight
    }
}

fn paper_case(
    name: &str,
    description: &str,
    track: Track,
    aero: AeroModel,
    crosswind: f64,
) -> StabilityCase {
    let mut configuration = Configuration {
        track,
        ..Configuration::default()
    };
    configuration.aero.model = aero;
    StabilityCase {
        name: name.to_string(),
        description: description.to_string(),
        crosswind,
        configuration,
    }
}

/// The nine cases of the paper: the seven on its curve ([`CURVE_CASES`]) then the two on
/// straight track ([`STRAIGHT_CASES`]).
pub fn paper_cases() -> Vec<StabilityCase> {
    let curve = Configuration::default().track;
    let constant = AeroModel::Constant;
    vec![
        paper_case(
            CURVE_CASES[0],
            "curve R 6000 m, h 0.06 m, no aerodynamic load (§4.1)",
            curve,
            AeroModel::None,
            0.0,
        ),
        paper_case(
            CURVE_CASES[1],
            "curve, lift only C_L = 0.11563 (§4.1)",
            curve,
            constant(AeroCoefficients::lift_only(0.11563)),
            0.0,
        ),
        paper_case(
            CURVE_CASES[2],
            "curve, lift only C_L = −0.12441 (§4.1)",
            curve,
            constant(AeroCoefficients::lift_only(-0.12441)),
            0.0,
        ),
        paper_case(
            CURVE_CASES[3],
            "curve, centrifugal crosswind v_f = +10.7 m/s, Table 2 (§4.2)",
            curve,
            constant(TABLE2_CENTRIFUGAL_10_7),
            10.7,
        ),
        paper_case(
            CURVE_CASES[4],
            "curve, centrifugal crosswind v_f = +5.4 m/s, Table 2 (§4.2)",
            curve,
            constant(TABLE2_CENTRIFUGAL_5_4),
            5.4,
        ),
        paper_case(
            CURVE_CASES[5],
            "curve, centripetal crosswind v_f = −5.4 m/s, Table 2 (§4.2)",
            curve,
            constant(TABLE2_CENTRIPETAL_5_4),
            -5.4,
        ),
        paper_case(
            CURVE_CASES[6],
            "curve, centripetal crosswind v_f = −10.7 m/s, Table 2 (§4.2)",
            curve,
            constant(TABLE2_CENTRIPETAL_10_7),
            -10.7,
        ),
        paper_case(
            STRAIGHT_CASES[0],
            "straight track, no aerodynamic load (§5, Fig. 14)",
            Track::straight(),
            AeroModel::None,
            0.0,
        ),
        paper_case(
            STRAIGHT_CASES[1],
            "straight track, crosswind 10.7 m/s towards +y, Table 2 (§5, Fig. 14)",
            Track::straight(),
            constant(TABLE2_CENTRIFUGAL_10_7),
            10.7,
        ),
    ]
}

/// The `[[case]]` tables of a case file.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// The cases.
    #[serde(default, rename = "case")]
    pub cases: Vec<StabilityCase>,
}

impl CaseFile {
    /// Parses and validates a case file's text; names must not repeat or shadow a paper case.
    pub fn parse(text: &str) -> Result<Vec<StabilityCase>, String> {
        let file: CaseFile = toml::from_str(text).map_err(|e| e.to_string())?;
        let paper: Vec<String> = paper_cases().into_iter().map(|c| c.name).collect();
        check_user_entries(
            &file.cases,
            StabilityCase::validate,
            |case| &case.name,
            &paper,
            "case",
            "a paper case",
        )?;
        Ok(file.cases)
    }

    /// Reads and validates a case file (TOML).
    pub fn load(path: &Path) -> Result<Vec<StabilityCase>, String> {
        read_user_file(path, Self::parse)
    }
}

/// Checks the entries of a user's file (cases, pairs): each on its own (`validate`), then
/// their names (`name`): each appears once and none is taken by a built-in entry (`builtin`,
/// described as `builtin_kind`).
pub(crate) fn check_user_entries<T>(
    entries: &[T],
    validate: impl Fn(&T) -> Result<(), String>,
    name: impl Fn(&T) -> &str,
    builtin: &[String],
    kind: &str,
    builtin_kind: &str,
) -> Result<(), String> {
    for entry in entries {
        validate(entry)?;
    }
    let mut seen: Vec<&str> = Vec::new();
    for name in entries.iter().map(name) {
        if builtin.iter().any(|b| b == name) {
            return Err(format!(
                "{kind} name '{name}' is {builtin_kind}; choose another name"
            ));
        }
        if seen.contains(&name) {
            return Err(format!("{kind} name '{name}' appears twice"));
        }
        seen.push(name);
    }
    Ok(())
}

/// Reads a user's file and parses it with `parse`; errors name the file.
pub(crate) fn read_user_file<T>(
    path: &Path,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Result<T, String> {
    let text = crate::text_file::read_text_file(path, "case or pair file")?;
    parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The cases selected by `name`: `all` is every paper case then every user case; otherwise
/// the one case of that name.
pub fn select_cases(name: &str, user: &[StabilityCase]) -> Result<Vec<StabilityCase>, String> {
    let mut every = paper_cases();
    every.extend(user.iter().cloned());
    if name == "all" {
        return Ok(every);
    }
    match every.iter().find(|c| c.name == name) {
        Some(case) => Ok(vec![case.clone()]),
        None => Err(format!(
            "unknown case '{name}'; the cases are: all, {}",
            every
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// Settings of the linear critical speed beside the path following.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSettings {
    /// Scan step, m/s. Default 10 km/h.
    pub scan_step: f64,
    /// Bisection tolerance, m/s. Default 0.1 km/h.
    pub tolerance: f64,
    /// Lowest frequency of a hunting mode, Hz. Default 0.5 Hz: below every body mode of the
    /// vehicle (the lowest, the car-body lower sway, is 0.78 Hz), above the non-oscillatory
    /// creep modes.
    pub min_frequency: f64,
}

impl Default for LinearSettings {
    fn default() -> Self {
        LinearSettings {
            scan_step: 10.0 * KMH,
            tolerance: 0.1 * KMH,
            min_frequency: 0.5,
        }
    }
}

/// Settings of [`analyse_case`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AnalysisSettings {
    /// Path following (its own small disturbance; the configuration's `disturbance`, meant for
    /// `railhunt simulate`, is not used).
    pub path: PathFollowingSettings,
    /// The linear critical speed (over the same speed range).
    pub linear: LinearSettings,
}

/// The analysis of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case.
    pub case: StabilityCase,
    /// The bifurcation diagram and v_h, v_n.
    pub path: PathFollowing,
    /// The linear critical speed (m/s) and the mode that loses stability; `Ok(None)` when every
    /// speed of the range is linearly stable, `Err` when the eigenvalue analysis failed.
    pub linear: Result<Option<(f64, Mode)>, String>,
}

/// Analyses one case: path following and linear critical speed (in parallel with each other).
/// `progress` is called after every run of the path following.
pub fn analyse_case(
    case: &StabilityCase,
    settings: &AnalysisSettings,
    base: &Path,
    progress: &(dyn Fn() + Sync),
) -> Result<CaseResult, String> {
    case.validate()?;
    let model = Arc::new(
        case.configuration
            .build_model(base)
            .map_err(|e| format!("case '{}': {e}", case.name))?,
    );
    let path_settings = settings.path;
    let linear_settings = settings.linear;
    let (path, linear) = rayon::join(
        || {
            follow_path(
                &model,
                case.configuration.integrator,
                case.crosswind,
                &path_settings,
                progress,
            )
        },
        || {
            linear_critical_speed(
                &model,
                case.crosswind,
                path_settings.speed_range,
                linear_settings.scan_step,
                linear_settings.tolerance,
                linear_settings.min_frequency,
            )
            .map_err(|e| e.to_string())
        },
    );
    let path = path.map_err(|e| format!("case '{}': {e}", case.name))?;
    Ok(CaseResult {
        case: case.clone(),
        path,
        linear,
    })
}

/// Analyses every case, in parallel; the results are in the order of `cases` and do not depend
/// on the number of threads.
pub fn analyse_cases(
    cases: &[StabilityCase],
    settings: &AnalysisSettings,
    base: &Path,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<CaseResult>, String> {
    cases
        .par_iter()
        .map(|case| analyse_case(case, settings, base, progress))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nine_paper_cases_have_the_issue_names_and_valid_configurations() {
        let cases = paper_cases();
        let names: Vec<&str> = cases.iter().map(|c| c.name.as_str()).collect();
        let expected: Vec<&str> = CURVE_CASES.iter().chain(&STRAIGHT_CASES).copied().collect();
        assert_eq!(names, expected);
        for case in &cases {
            case.validate().unwrap();
        }
        assert_eq!(cases.iter().filter(|c| c.is_straight()).count(), 2);
        assert_eq!(cases[6].crosswind, -10.7);
        assert_eq!(
            cases[1].configuration.aero.model,
            AeroModel::Constant(AeroCoefficients::lift_only(0.11563))
        );
    }

    #[test]
    fn the_documented_example_parses() {
        let doc = include_str!("cases.rs");
        let start = doc.find("//! ```toml").unwrap() + "//! ```toml".len();
        let end = start + doc[start..].find("//! ```").unwrap();
        let text: String = doc[start..end]
            .lines()
            .map(|l| l.trim_start_matches("//!").trim_start())
            .collect::<Vec<_>>()
            .join("\n");
        let cases = CaseFile::parse(&text).unwrap();
        assert_eq!(
            cases[0].configuration.vehicle.secondary.yaw_damper.damping,
            1.445e5
        );
        assert_eq!(
            cases[0].configuration.aero.model,
            AeroModel::Constant(AeroCoefficients::lift_only(0.05))
        );
    }

    #[test]
    fn a_case_file_defines_cases_and_rejects_bad_ones() {
        let text = r#"
            [[case]]
            name = "windy-straight"
            crosswind = -5.4
            [case.configuration.track]
            kind = "straight"
        "#;
        let cases = CaseFile::parse(text).unwrap();
        assert_eq!(cases.len(), 1);
        assert!(cases[0].is_straight());
        assert_eq!(select_cases("windy-straight", &cases).unwrap().len(), 1);
        assert_eq!(select_cases("all", &cases).unwrap().len(), 10);
        assert!(select_cases("nothing", &cases)
            .unwrap_err()
            .contains("no-aero"));
        assert!(CaseFile::parse("[[case]]\nname = \"no-aero\"\n").is_err());
        assert!(CaseFile::parse("[[case]]\nname = \"a b\"\n").is_err());
        assert!(CaseFile::parse("[[case]]\nname = \"x\"\ncrosswind = 99.0\n").is_err());
        assert!(CaseFile::parse("[[case]]\nname = \"x\"\nwind = 1.0\n").is_err());
    }
}
