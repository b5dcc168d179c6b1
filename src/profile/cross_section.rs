//! What a profile is: a validated cross-section polyline of a wheel or a rail ([`Profile`]), its
//! kind and source frame, the limits every profile is checked against and the error of
//! reading one. A leaf of the profile layer: the readers ([`super::simpack`],
//! [`super::table`], [`super::analytic`]) and the checks ([`super::validate`]) build on it.

use std::fmt;
use std::path::Path;

use super::sections::AnalyticProfile;

/// Smallest number of points a profile must have.
pub const MIN_POINTS: usize = 10;
/// Largest number of points a profile may have (far more than any measured or designed
/// profile needs; it bounds the work of the validation).
pub const MAX_POINTS: usize = 100_000;
/// Largest allowed distance between consecutive profile points, 5 mm (in metres). The shipped
/// profiles are sampled at 1.7 mm or finer; a larger gap would leave the contact geometry
/// to guess the shape between the points.
pub const MAX_GAP_M: f64 = 0.005;
/// Smallest allowed width (`y` range) of a profile, 20 mm (in metres).
pub const MIN_WIDTH_M: f64 = 0.020;
/// Largest allowed width (`y` range) of a profile, 300 mm (in metres). A standard wheel tread
/// is 135-140 mm wide and a rail head about 72 mm; values far outside indicate a wrong unit.
pub const MAX_WIDTH_M: f64 = 0.300;
/// Largest profile file [`read_profile`](super::read_profile) accepts, 64 MiB.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Whether a profile describes a wheel or a rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileKind {
    /// Wheel profile (SIMPACK header `type = 1`, extension `.prw`).
    Wheel,
    /// Rail profile (SIMPACK header `type = 0`, extension `.prr`).
    Rail,
}

impl fmt::Display for ProfileKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileKind::Wheel => write!(f, "wheel"),
            ProfileKind::Rail => write!(f, "rail"),
        }
    }
}

/// The coordinate frame the points were given in before they were normalised to the
/// convention of [`Profile`] (metres, `z` up, `y` increasing).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourceFrame {
    /// SIMPACK profile file: `z` positive downward, lengths in the file's unit
    /// (`units.len.f` user units per metre); `z` was negated.
    SimpackZDown,
    /// Plain `y z` table in millimetres with `z` positive upward (EN 15302 Annex D files).
    TableMmZUp,
    /// Points handed to [`Profile::from_points`], already in metres with `z` upward.
    MetresZUp,
    /// Analytic section table ([`analytic`](super::analytic)) in millimetres with the radial `F` positive
    /// outward (towards a larger wheel radius); `z = −F`.
    AnalyticSectionsMm,
}

impl fmt::Display for SourceFrame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SourceFrame::SimpackZDown => {
                write!(f, "SIMPACK profile, z downward in file units (z negated)")
            }
            SourceFrame::TableMmZUp => write!(f, "y z table in mm, z upward"),
            SourceFrame::MetresZUp => write!(f, "points in metres, z upward"),
            SourceFrame::AnalyticSectionsMm => {
                write!(f, "analytic sections in mm, F outward (z = -F)")
            }
        }
    }
}

/// A validated wheel or rail cross-section profile, a polyline in the lateral-vertical plane.
///
/// Convention (see the documentation of [`crate::profile`]): points in metres, `y` strictly
/// increasing and as in the source after its own mirroring, `z` positive upward.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    pub(super) name: String,
    pub(super) kind: Option<ProfileKind>,
    pub(super) source_frame: SourceFrame,
    pub(super) y: Vec<f64>,
    pub(super) z: Vec<f64>,
    /// The arcs and lines the points were sampled from, for profiles read from a section table.
    pub(super) analytic: Option<AnalyticProfile>,
}

impl Profile {
    /// Lateral coordinates `y` of the points in metres, strictly increasing.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Vertical coordinates `z` of the points in metres, positive upward.
    pub fn z(&self) -> &[f64] {
        &self.z
    }

    /// Name of the profile: the file name for profiles read from files, the label given to
    /// [`Profile::from_points`], or the standard's name for the [`builtin`](super::builtin) profiles.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Wheel or rail, when the source says so (SIMPACK header `type`, file extension, or the
    /// builtin profile); `None` for a plain table or when not given.
    pub fn kind(&self) -> Option<ProfileKind> {
        self.kind
    }

    /// The frame the source gave the points in, before normalisation.
    pub fn source_frame(&self) -> SourceFrame {
        self.source_frame
    }

    /// The analytic sections of a profile read from a section table
    /// ([`parse_analytic_sections`](super::parse_analytic_sections)), which the points were sampled from; `None` for a
    /// profile given by points.
    pub fn analytic(&self) -> Option<&AnalyticProfile> {
        self.analytic.as_ref()
    }

    /// Why this profile cannot serve as the `role` of a wheelset's `position` (e.g. "left
    /// wheel"), or `None`: its source declares the other kind, or its shape is the other's. With
    /// `z` up a rail head is highest inside its width and falls off at both ends, while a wheel
    /// is lowest inside (the flange tip, ~28 mm below the tread) and rises towards both ends; a
    /// profile upside down (`z` downward) has the other's shape. Shapes without an inner
    /// extreme (a cone, a flat) fit either role. [`SHAPE_TOLERANCE_M`] keeps measuring noise
    /// from counting as an extreme.
    pub fn role_problem(&self, role: ProfileKind, position: &str) -> Option<String> {
        if let Some(kind) = self.kind.filter(|kind| *kind != role) {
            return Some(format!(
                "the {position} profile {} is a {kind} profile (its file declares it so); give it as a {kind}",
                self.name
            ));
        }
        let (first, last) = (self.z[0], self.z[self.z.len() - 1]);
        let highest = self.z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let lowest = self.z.iter().copied().fold(f64::INFINITY, f64::min);
        let crest = highest > first.max(last) + SHAPE_TOLERANCE_M;
        let trough = lowest < first.min(last) - SHAPE_TOLERANCE_M;
        let looks_like = match (crest, trough) {
            (true, false) => ProfileKind::Rail,
            (false, true) => ProfileKind::Wheel,
            _ => return None,
        };
        (looks_like != role).then(|| {
            let shape = match looks_like {
                ProfileKind::Rail => "highest inside and lower at both ends, as a rail head",
                ProfileKind::Wheel => "lowest inside and higher at both ends, as a wheel flange",
            };
            format!(
                "the {position} profile {} is shaped {shape}: a {looks_like} profile given as a {role}, \
                 or a {role} profile upside down (z downward where z upward is expected)",
                self.name
            )
        })
    }
}

/// Height above its ends an inner extreme of a profile must reach to count as a crest or a
/// trough in [`Profile::role_problem`], m: 1 mm is far above measuring noise (µm) and far below
/// a rail crown's fall to its sides or a flange's depth (over 10 mm).
pub const SHAPE_TOLERANCE_M: f64 = 1e-3;

/// Error while reading or validating a profile.
///
/// Carries the file or source name, the 1-based line number where one applies, and a message
/// saying what is wrong and what is allowed. Displayed as `source:line: message`, or
/// `source: message` without a line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProfileError {
    source_name: String,
    line: Option<usize>,
    message: String,
}

impl ProfileError {
    pub(super) fn new(source_name: &str, line: Option<usize>, message: String) -> ProfileError {
        ProfileError {
            source_name: source_name.to_string(),
            line,
            message,
        }
    }

    /// The file path or source label the error refers to.
    pub fn source_name(&self) -> &str {
        &self.source_name
    }

    /// The 1-based line number in the source, when the error is tied to a line.
    pub fn line(&self) -> Option<usize> {
        self.line
    }

    /// The error as `source:line: fault` with nothing of the file's content: every quoted
    /// excerpt of the message (`'…'`, in which excerpts escape any quote) is replaced by
    /// `'…'`. For logs that must not repeat a file's bytes (the FMU's, whose profile files are
    /// named by a master's string parameter).
    pub fn without_content(&self) -> String {
        let mut fault = String::with_capacity(self.message.len());
        let mut chars = self.message.chars();
        while let Some(c) = chars.next() {
            fault.push(c);
            if c == '\'' {
                fault.push_str("…'");
                // Skip to the closing quote, over escapes; an unclosed quote hides the rest.
                while let Some(inner) = chars.next() {
                    match inner {
                        '\\' => {
                            chars.next();
                        }
                        '\'' => break,
                        _ => {}
                    }
                }
            }
        }
        match self.line {
            Some(line) => format!(
                "{}:{line}: {fault} (file content not shown)",
                self.source_name
            ),
            None => format!("{}: {fault}", self.source_name),
        }
    }

    /// What is wrong and what is allowed, without the source and line prefix.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{}: {}", self.source_name, line, self.message),
            None => write!(f, "{}: {}", self.source_name, self.message),
        }
    }
}

impl std::error::Error for ProfileError {}

/// The name a profile read from `source` gets: the file-name part of the path.
pub(super) fn name_from_source(source: &str) -> &str {
    Path::new(source)
        .file_name()
        .and_then(|name| name.to_str())
        .unwrap_or(source)
}

/// A short, printable excerpt of user text for error messages (at most 40 characters,
/// control characters escaped).
pub(super) fn excerpt(text: &str) -> String {
    const MAX_CHARS: usize = 40;
    let mut shown: String = text
        .chars()
        .take(MAX_CHARS)
        .flat_map(char::escape_debug)
        .collect();
    if text.chars().count() > MAX_CHARS {
        shown.push_str("...");
    }
    shown
}
