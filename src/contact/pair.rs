//! The wheel–rail pair of a wheelset: which profiles (builtin or files) and how they sit on
//! the track, turned into a contact table. One place for the rules that the command line, the
//! parameter files and the FMU share.

use super::setup::{
    ContactSetup, INCLINATION, MBENCH_UIC60_PROFILE_INCLINATION, S_UIC519_A_PROFILE_INCLINATION,
};
use super::solution::GeometryError;
use super::solver::ContactSolver;
use super::table::{ContactTable, TableRange};
use crate::parameter_table::{check_record, real, Real};
use crate::profile::builtin::{
    en15302_rail_s_uic519a, en15302_wheel, lma_wheel, s1002_wheel, uic60_rail_1in40, En15302Wheel,
};
use crate::profile::{read_profile, Profile};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Names of the profiles shipped with railhunt, accepted wherever a profile file is asked for.
pub const BUILTIN_PROFILES: &str =
    "S1002, LMA, UIC60 (UIC60 1:40), R-UIC519-A, R-UIC519-B, R-UIC519-H, R-UIC519-I, S-UIC519-A";

/// A loaded profile and, for builtin rails, the inclination already in its points.
#[derive(Debug, Clone)]
pub struct LoadedProfile {
    /// The profile.
    pub profile: Profile,
    /// For builtin rails: the inclination (as a slope) their points already have.
    pub builtin_inclination: Option<f64>,
}

/// Loads a builtin profile by name (case and spaces ignored), or `None` for another name.
fn builtin(choice: &str) -> Option<Result<LoadedProfile, String>> {
    let (profile, builtin_inclination) = match choice.to_ascii_uppercase().replace(' ', "").as_str()
    {
        "S1002" => (s1002_wheel(), None),
        "LMA" => (lma_wheel(), None),
        "UIC60" | "UIC601:40" => (uic60_rail_1in40(), Some(MBENCH_UIC60_PROFILE_INCLINATION)),
        "R-UIC519-A" => (en15302_wheel(En15302Wheel::A), None),
        "R-UIC519-B" => (en15302_wheel(En15302Wheel::B), None),
        "R-UIC519-H" => (en15302_wheel(En15302Wheel::H), None),
        "R-UIC519-I" => (en15302_wheel(En15302Wheel::I), None),
        "S-UIC519-A" => (
            en15302_rail_s_uic519a(),
            Some(S_UIC519_A_PROFILE_INCLINATION),
        ),
        _ => return None,
    };
    Some(
        profile
            .map(|profile| LoadedProfile {
                profile,
                builtin_inclination,
            })
            .map_err(|e| e.to_string()),
    )
}

/// Loads a profile from a builtin name or a file (relative paths against `base`).
pub fn load_profile(choice: &str, base: &Path) -> Result<LoadedProfile, String> {
    if let Some(loaded) = builtin(choice) {
        return loaded;
    }
    let path = base.join(choice);
    if !path.exists() {
        return Err(format!(
            "profile '{choice}' is neither an existing file nor a builtin profile ({BUILTIN_PROFILES})"
        ));
    }
    let profile = read_profile(&path).map_err(|e| e.to_string())?;
    Ok(LoadedProfile {
        profile,
        builtin_inclination: None,
    })
}

/// The four profiles of a wheelset and its track, by builtin name or file path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProfilePair {
    /// Left wheel profile (builtin name or file).
    pub wheel_left: String,
    /// Right wheel profile.
    pub wheel_right: String,
    /// Left rail profile.
    pub rail_left: String,
    /// Right rail profile.
    pub rail_right: String,
    /// Inclination (slope, 1:N → 1/N) that rail profile files already have; 0 for upright
    /// drawings. Builtin rails know their own and ignore this.
    pub rail_file_inclination: f64,
}

/// The declaration of the rail files' inclination (the FMU's
/// `profiles.rail_file_inclination`).
pub const PROFILE_PAIR_PARAMETERS: &[Real<ProfilePair>] = &[real!(
    ProfilePair,
    "profiles.rail_file_inclination",
    One,
    INCLINATION,
    "inclination (slope) that rail profile files already have; builtin rails know their own",
    rail_file_inclination
)];

/// The default wheel profile: the paper's LMA wheel (§2.2.1), built in.
pub const DEFAULT_WHEEL: &str = "LMA";

/// The default rail profile: UIC60 inclined 1:40, built in.
pub const DEFAULT_RAIL: &str = "UIC60";

impl Default for ProfilePair {
    /// The paper's pair: LMA wheels on UIC60 rails inclined 1:40 ([`DEFAULT_WHEEL`],
    /// [`DEFAULT_RAIL`]).
    fn default() -> Self {
        ProfilePair::same(DEFAULT_WHEEL, DEFAULT_RAIL)
    }
}

/// The four loaded profiles and the inclination their rails already have.
#[derive(Debug, Clone)]
pub struct LoadedPair {
    /// Left wheel.
    pub wheel_left: Profile,
    /// Right wheel.
    pub wheel_right: Profile,
    /// Left rail.
    pub rail_left: Profile,
    /// Right rail.
    pub rail_right: Profile,
    /// Inclination (slope) of both rail profiles as loaded.
    pub rail_profile_inclination: f64,
}

impl ProfilePair {
    /// The same `wheel` on both sides and the same `rail` on both sides (builtin names or
    /// files), rail files drawn upright.
    pub fn same(wheel: &str, rail: &str) -> ProfilePair {
        ProfilePair {
            wheel_left: wheel.into(),
            wheel_right: wheel.into(),
            rail_left: rail.into(),
            rail_right: rail.into(),
            rail_file_inclination: 0.0,
        }
    }

    /// Checks the rail files' inclination ([`PROFILE_PAIR_PARAMETERS`]); what the names and
    /// files hold is checked when they are loaded.
    pub fn validate(&self) -> Result<(), String> {
        check_record(PROFILE_PAIR_PARAMETERS, self).map_err(|e| format!("profiles: {e}"))
    }

    /// Loads the four profiles; relative file paths are taken against `base`.
    pub fn load(&self, base: &Path) -> Result<LoadedPair, String> {
        let rail_left = load_profile(&self.rail_left, base)?;
        let rail_right = load_profile(&self.rail_right, base)?;
        let inclination = |rail: &LoadedProfile| {
            rail.builtin_inclination
                .unwrap_or(self.rail_file_inclination)
        };
        let rail_profile_inclination = inclination(&rail_left);
        if inclination(&rail_right) != rail_profile_inclination {
            return Err(format!(
                "the rails {} and {} carry different inclinations in their profiles; use rails drawn alike",
                rail_left.profile.name(),
                rail_right.profile.name()
            ));
        }
        Ok(LoadedPair {
            wheel_left: load_profile(&self.wheel_left, base)?.profile,
            wheel_right: load_profile(&self.wheel_right, base)?.profile,
            rail_left: rail_left.profile,
            rail_right: rail_right.profile,
            rail_profile_inclination,
        })
    }
}

impl ProfilePair {
    /// Reads every profile file of the pair (builtin names are skipped) and reports the first
    /// that is not a valid profile by its file, line and fault, quoting nothing of its content
    /// ([`ProfileError::without_content`](crate::profile::ProfileError::without_content)): for
    /// the FMU, whose log goes to a master that named the file.
    pub fn check_files_without_content(&self, base: &Path) -> Result<(), String> {
        for choice in [
            &self.wheel_left,
            &self.wheel_right,
            &self.rail_left,
            &self.rail_right,
        ] {
            let path = base.join(choice);
            if builtin(choice).is_none() && path.exists() {
                read_profile(&path).map_err(|error| error.without_content())?;
            }
        }
        Ok(())
    }
}

impl LoadedPair {
    /// The contact solver for `setup` (whose `rail_profile_inclination` is replaced by the
    /// loaded rails' own).
    pub fn solver(&self, setup: &ContactSetup) -> Result<ContactSolver, GeometryError> {
        let setup = ContactSetup {
            rail_profile_inclination: self.rail_profile_inclination,
            ..*setup
        };
        ContactSolver::new(
            &setup,
            &self.wheel_left,
            &self.wheel_right,
            &self.rail_left,
            &self.rail_right,
        )
    }

    /// The contact table of this pair over `range`.
    pub fn table(&self, setup: &ContactSetup, range: TableRange) -> Result<ContactTable, String> {
        let solver = self.solver(setup).map_err(|e| e.to_string())?;
        ContactTable::build(&solver, range).map_err(|e| e.to_string())
    }
}

/// The directory relative profile paths are taken against: the current directory.
pub fn current_directory() -> PathBuf {
    std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."))
}
