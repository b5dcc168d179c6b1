//! The `[irregularity]` part of a parameter file: where the rails' irregularity comes from (a
//! measured file, a named spectrum with a seed, or none: the design track) and how it is laid
//! along the track.
//!
//! ```toml
//! [irregularity]
//! spectrum = "german-low"   # or: file = "measured.csv"
//! seed = 1
//! length = 3000.0           # m
//! ```

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::along_track::TrackIrregularity;
use super::{measured, Irregularity, TrackSpectrum, WavelengthBand};
use crate::parameter_table::{first_out_of_range, out_of_range_message, real, Range, Real};

/// Where the irregularity comes from and how it is laid along the track.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IrregularitySettings {
    /// A measured irregularity file (`docs/irregularities.md`), relative to the parameter
    /// file's folder; excludes `spectrum`.
    pub file: Option<PathBuf>,
    /// A named spectrum (`german-low`, `german-high`, `fra-4`, `fra-5`, `fra-6`) from which
    /// a synthetic irregularity is realised; excludes `file`.
    pub spectrum: Option<String>,
    /// Seed of the synthetic realisation: the same seed gives the same track on any machine.
    pub seed: u64,
    /// Length of the synthetic irregularity, m.
    pub length: f64,
    /// Spacing of the synthetic samples, m.
    pub spacing: f64,
    /// Shortest wavelength of the synthetic irregularity, m.
    pub shortest_wavelength: f64,
    /// Longest wavelength of the synthetic irregularity, m.
    pub longest_wavelength: f64,
    /// Length over which the irregularity fades in from the design track, m.
    pub fade_in: f64,
}

impl Default for IrregularitySettings {
    /// The design track; for a synthetic track 3 km at 0.25 m in the 2–150 m band (see
    /// [`WavelengthBand`]), faded in over 50 m (four times the longest body, so that the
    /// vehicle's start is not a kink).
    fn default() -> Self {
        let band = WavelengthBand::default();
        IrregularitySettings {
            file: None,
            spectrum: None,
            seed: 1,
            length: 3000.0,
            spacing: 0.25,
            shortest_wavelength: band.shortest,
            longest_wavelength: band.longest,
            fade_in: 50.0,
        }
    }
}

/// The numeric parameters of the irregularity.
pub const IRREGULARITY_PARAMETERS: &[Real<IrregularitySettings>] = &[
    real!(
        IrregularitySettings,
        "irregularity.length",
        Metre,
        Range::positive_up_to(
            200_000.0,
            "a stretch of track a run can cover, at most 200 km"
        ),
        "length of the synthetic irregularity",
        length
    ),
    real!(
        IrregularitySettings,
        "irregularity.spacing",
        Metre,
        Range::between(
            0.05,
            0.5,
            "at most EN 13848-2's 0.5 m recording interval, fine enough for the shortest wavelength"
        ),
        "spacing of the synthetic samples",
        spacing
    ),
    real!(
        IrregularitySettings,
        "irregularity.shortest_wavelength",
        Metre,
        Range::between(
            0.5,
            1000.0,
            "above the contact patch's length, within the longest wavelength"
        ),
        "shortest wavelength of the synthetic irregularity",
        shortest_wavelength
    ),
    real!(
        IrregularitySettings,
        "irregularity.longest_wavelength",
        Metre,
        Range::between(
            0.5,
            1000.0,
            "EN 13848-1's D3 range ends at 200 m; 1000 m bounds any vehicle's response"
        ),
        "longest wavelength of the synthetic irregularity",
        longest_wavelength
    ),
    real!(
        IrregularitySettings,
        "irregularity.fade_in",
        Metre,
        Range::between(0.0, 10_000.0, "a fade-in shorter than the irregularity"),
        "length over which the irregularity fades in from the design track",
        fade_in
    ),
];

impl IrregularitySettings {
    /// Checks the numbers and that at most one source is named.
    pub fn validate(&self) -> Result<(), String> {
        if let Some((row, value)) = first_out_of_range(IRREGULARITY_PARAMETERS, self) {
            return Err(out_of_range_message(row.path, value, row.unit, &row.range));
        }
        if self.file.is_some() && self.spectrum.is_some() {
            return Err(
                "`irregularity.file` and `irregularity.spectrum` exclude each other: name a \
                 measured file or a spectrum, not both"
                    .to_string(),
            );
        }
        if let Some(name) = &self.spectrum {
            TrackSpectrum::from_name(name).map_err(|e| format!("`irregularity.spectrum`: {e}"))?;
            self.band().validate()?;
        }
        Ok(())
    }

    /// A synthetic track from `spectrum` with `seed`, or the measured `file` when one is
    /// given, for a run over `run_length` m: 10 m longer than the run (the wheelsets behind
    /// the first stay on it), the other settings at their defaults.
    pub fn for_run(run_length: f64, spectrum: &str, seed: u64, file: Option<PathBuf>) -> Self {
        IrregularitySettings {
            length: run_length + 10.0,
            seed,
            spectrum: file.is_none().then(|| spectrum.to_string()),
            file,
            ..IrregularitySettings::default()
        }
    }

    /// Whether the track is the design track (no source named).
    pub fn is_design_track(&self) -> bool {
        self.file.is_none() && self.spectrum.is_none()
    }

    fn band(&self) -> WavelengthBand {
        WavelengthBand {
            shortest: self.shortest_wavelength,
            longest: self.longest_wavelength,
        }
    }

    /// The irregularity laid along the track, `None` on the design track; a relative file
    /// path is taken against `base`.
    pub fn build(&self, base: &Path) -> Result<Option<TrackIrregularity>, String> {
        self.validate()?;
        let irregularity = match (&self.file, &self.spectrum) {
            (Some(file), _) => measured::read(&base.join(file))?,
            (None, Some(name)) => Irregularity::synthetic(
                TrackSpectrum::from_name(name)?,
                self.band(),
                self.seed,
                self.length,
                self.spacing,
            )?,
            (None, None) => return Ok(None),
        };
        TrackIrregularity::new(irregularity, self.fade_in)
            .map(Some)
            .map_err(|e| format!("`irregularity.fade_in`: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_design_track() {
        let settings = IrregularitySettings::default();
        assert!(settings.is_design_track());
        assert!(settings.build(Path::new(".")).unwrap().is_none());
    }

    #[test]
    fn bad_settings_are_named() {
        let both = IrregularitySettings {
            file: Some("a.csv".into()),
            spectrum: Some("german-low".into()),
            ..Default::default()
        };
        assert!(both.validate().unwrap_err().contains("exclude each other"));
        let unknown = IrregularitySettings {
            spectrum: Some("german-medium".into()),
            ..Default::default()
        };
        assert!(unknown.validate().unwrap_err().contains("german-low"));
        let coarse = IrregularitySettings {
            spectrum: Some("fra-5".into()),
            spacing: 2.0,
            ..Default::default()
        };
        assert!(coarse
            .validate()
            .unwrap_err()
            .contains("irregularity.spacing"));
        let long_fade = IrregularitySettings {
            spectrum: Some("fra-5".into()),
            length: 100.0,
            fade_in: 200.0,
            ..Default::default()
        };
        assert!(long_fade
            .build(Path::new("."))
            .unwrap_err()
            .contains("fade_in"));
    }

    #[test]
    fn a_synthetic_track_is_built_from_its_seed() {
        let settings = IrregularitySettings {
            spectrum: Some("german-high".into()),
            length: 500.0,
            ..Default::default()
        };
        let a = settings.build(Path::new(".")).unwrap().unwrap();
        let b = settings.build(Path::new(".")).unwrap().unwrap();
        let at = |t: &TrackIrregularity| t.rails_at(321.0, 80.0, 0.0).unwrap();
        assert_eq!(at(&a), at(&b));
        assert!(at(&a).position.left_lateral != 0.0);
        assert_eq!(a.irregularity().range(), (0.0, 500.0));
    }
}
