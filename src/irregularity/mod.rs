//! Track irregularities along the track: the four components as functions of the distance,
//! from a measured file ([`measured`]) or a named spectrum and a seed ([`synthesis`]), and the
//! rail displacements that follow from them.
//!
//! The four components (alignment, level, cross level, gauge; [`Component`]) are primary: they
//! are what track recording cars measure and what the published spectra describe. The rails
//! follow from them (see [`RailDisplacements`]). Each component is interpolated between its
//! samples by a C² cubic spline ([`CubicSpline`], not-a-knot), which also gives the
//! derivative along the track from which the rail velocities follow (`V·dη/ds`). Evaluating
//! outside the samples is an error, never an extrapolation.

pub mod along_track;
pub mod measured;
pub mod settings;
pub mod spectrum;
pub mod synthesis;

pub use spectrum::{Component, FraClass, TrackSpectrum, WavelengthBand};

use crate::contact::spline::{cubic_with_derivatives, CubicSpline};

/// The rails' displacement from their design position at one distance along the track, in the
/// (canted) track frame: lateral y to the left, vertical z up, m, and their derivatives along
/// the track (m/m).
///
/// With alignment a, level v, cross level c (left rail over right) and gauge deviation g:
/// `y_L = a + g/2`, `y_R = a − g/2` (a wider gauge moves each rail outwards), `z_L = v + c/2`,
/// `z_R = v − c/2`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailDisplacements {
    /// Lateral displacement of the left rail, m.
    pub left_lateral: f64,
    /// Vertical displacement of the left rail, m.
    pub left_vertical: f64,
    /// Lateral displacement of the right rail, m.
    pub right_lateral: f64,
    /// Vertical displacement of the right rail, m.
    pub right_vertical: f64,
}

impl RailDisplacements {
    /// The rails at their design position.
    pub const ZERO: RailDisplacements = RailDisplacements {
        left_lateral: 0.0,
        left_vertical: 0.0,
        right_lateral: 0.0,
        right_vertical: 0.0,
    };

    /// The sum of two displacements (or rates), rail by rail.
    pub fn plus(&self, other: &RailDisplacements) -> RailDisplacements {
        RailDisplacements {
            left_lateral: self.left_lateral + other.left_lateral,
            left_vertical: self.left_vertical + other.left_vertical,
            right_lateral: self.right_lateral + other.right_lateral,
            right_vertical: self.right_vertical + other.right_vertical,
        }
    }

    /// The displacements `[y_L, z_L, y_R, z_R]`.
    #[inline]
    pub fn from_rails(
        [left_lateral, left_vertical, right_lateral, right_vertical]: [f64; 4],
    ) -> Self {
        RailDisplacements {
            left_lateral,
            left_vertical,
            right_lateral,
            right_vertical,
        }
    }

    /// `[y_L, z_L, y_R, z_R]`.
    #[inline]
    pub fn to_rails(&self) -> [f64; 4] {
        [
            self.left_lateral,
            self.left_vertical,
            self.right_lateral,
            self.right_vertical,
        ]
    }

    /// The rails of the four components `[alignment, level, cross level, gauge]` (each a value
    /// or a derivative, the map is linear).
    pub fn of_components([alignment, level, cross_level, gauge]: [f64; 4]) -> Self {
        RailDisplacements {
            left_lateral: alignment + 0.5 * gauge,
            right_lateral: alignment - 0.5 * gauge,
            left_vertical: level + 0.5 * cross_level,
            right_vertical: level - 0.5 * cross_level,
        }
    }
}

/// The four components at one distance, their slopes and their curvatures along the track
/// (m, m/m, 1/m), each in [`Component::ALL`] order.
pub type ComponentsAt = ([f64; 4], [f64; 4], [f64; 4]);

/// The four rails on one interval between samples: the interval's first distance and the
/// rails' cubic polynomials in the distance from it, `[y_L, z_L, y_R, z_R]`, each
/// `[c0, c1, c2, c3]` (together, so that a look-up reads one record).
#[derive(Debug, Clone, Copy)]
struct RailInterval {
    start: f64,
    polynomials: [[f64; 4]; 4],
}

/// The irregularity of a stretch of track: the four components interpolated along the distance.
#[derive(Debug, Clone)]
pub struct Irregularity {
    components: [CubicSpline; 4],
    /// The rails' polynomials on each interval, combined once from the components' (the map
    /// of [`RailDisplacements::of_components`] is linear), so that the right-hand side
    /// evaluates four polynomials per wheelset and converts nothing.
    rails: Vec<RailInterval>,
    start: f64,
    end: f64,
    /// The inverse of the sample spacing when the samples are evenly spaced (synthetic tracks
    /// and most recordings): the interval of a distance is then found by one multiplication
    /// instead of a binary search over thousands of samples, in every right-hand side.
    even_spacing_inverse: Option<f64>,
}

impl Irregularity {
    /// The irregularity through the samples `values[c][i]` of component `c` (in
    /// [`Component::ALL`] order) at the distances `distances[i]` (m, strictly increasing).
    pub fn from_samples(distances: &[f64], values: [Vec<f64>; 4]) -> Result<Self, String> {
        let mut splines = Vec::with_capacity(4);
        for (component, samples) in Component::ALL.iter().zip(&values) {
            splines.push(CubicSpline::new(distances, samples).map_err(|error| {
                format!(
                    "the {} samples do not form a curve: {error}",
                    component.name()
                )
            })?);
        }
        let components: [CubicSpline; 4] = splines
            .try_into()
            .map_err(|_| "four components expected".to_string())?;
        let (start, end) = components[0].domain();
        let intervals = distances.len() - 1;
        let spacing = (end - start) / intervals as f64;
        let even = distances
            .windows(2)
            .all(|pair| ((pair[1] - pair[0]) - spacing).abs() <= 1e-9 * spacing);
        let rails = (0..intervals)
            .map(|interval| {
                let [alignment, level, cross_level, gauge] = components
                    .each_ref()
                    .map(|spline| spline.coefficients()[interval]);
                let mut polynomials = [[0.0; 4]; 4];
                for power in 0..4 {
                    let rails = RailDisplacements::of_components([
                        alignment[power],
                        level[power],
                        cross_level[power],
                        gauge[power],
                    ])
                    .to_rails();
                    for (polynomial, value) in polynomials.iter_mut().zip(rails) {
                        polynomial[power] = value;
                    }
                }
                RailInterval {
                    start: distances[interval],
                    polynomials,
                }
            })
            .collect();
        Ok(Irregularity {
            components,
            rails,
            start,
            end,
            even_spacing_inverse: even.then_some(1.0 / spacing),
        })
    }

    /// The distances (m) between which the irregularity is defined.
    pub fn range(&self) -> (f64, f64) {
        (self.start, self.end)
    }

    /// The four components at distance `s` and their derivatives along the track, or an error
    /// when `s` lies outside [`Irregularity::range`].
    pub fn components_at(&self, s: f64) -> Result<([f64; 4], [f64; 4]), String> {
        let (values, slopes, _) = self.components_with_curvature_at(s)?;
        Ok((values, slopes))
    }

    /// The four components at distance `s` with their first and second derivatives along the
    /// track, or an error when `s` lies outside [`Irregularity::range`].
    pub fn components_with_curvature_at(&self, s: f64) -> Result<ComponentsAt, String> {
        if !self.covers(s) {
            return Err(self.outside(s));
        }
        let mut values = [0.0; 4];
        let mut slopes = [0.0; 4];
        let mut curvatures = [0.0; 4];
        let interval = self.interval(s);
        for (k, spline) in self.components.iter().enumerate() {
            [values[k], slopes[k], curvatures[k]] = spline.evaluate_in(interval, s);
        }
        Ok((values, slopes, curvatures))
    }

    /// The interval of the samples that holds `s` (in range). The four components share their
    /// knots: one search finds the interval of all.
    #[inline]
    fn interval(&self, s: f64) -> usize {
        match self.even_spacing_inverse {
            Some(inverse) => (((s - self.start) * inverse) as usize).min(self.rails.len() - 1),
            None => self.components[0].interval(s),
        }
    }

    /// Whether `s` (m) lies in [`Irregularity::range`].
    #[inline]
    pub fn covers(&self, s: f64) -> bool {
        s >= self.start && s <= self.end
    }

    /// The rails at distance `s` with their first and second derivatives along the track
    /// (`[position, slope, curvature]`: m, m/m, 1/m), or `None` outside
    /// [`Irregularity::range`].
    pub fn rails_with_derivatives_at(&self, s: f64) -> Option<[RailDisplacements; 3]> {
        self.covers(s).then(|| {
            self.rails_with_derivatives_within(s)
                .map(RailDisplacements::from_rails)
        })
    }

    /// As [`Irregularity::rails_with_derivatives_at`] for a distance that the caller has
    /// checked to lie in the range (outside it the end polynomials would extend), each as
    /// `[y_L, z_L, y_R, z_R]`: what the right-hand side evaluates at each wheelset, without
    /// moving the result through an `Option`.
    #[inline(always)]
    pub(crate) fn rails_with_derivatives_within(&self, s: f64) -> [[f64; 4]; 3] {
        let interval = &self.rails[self.interval(s)];
        let t = s - interval.start;
        let mut rails = [[0.0; 4]; 3];
        for (rail, &polynomial) in interval.polynomials.iter().enumerate() {
            [rails[0][rail], rails[1][rail], rails[2][rail]] =
                cubic_with_derivatives(polynomial, t);
        }
        rails
    }

    /// The rail displacements at distance `s` and their derivatives along the track.
    pub fn rails_at(&self, s: f64) -> Result<(RailDisplacements, RailDisplacements), String> {
        let [positions, slopes, _] = self
            .rails_with_derivatives_at(s)
            .ok_or_else(|| self.outside(s))?;
        Ok((positions, slopes))
    }

    /// The error for a distance `s` outside the irregularity.
    fn outside(&self, s: f64) -> String {
        format!(
            "distance {s} m lies outside the irregularity, which covers {} to {} m",
            self.start, self.end
        )
    }

    /// A synthetic irregularity of `length` m from `spectrum` with `seed`, sampled every
    /// `step` m, every component an independent realisation in `band`.
    pub fn synthetic(
        spectrum: TrackSpectrum,
        band: WavelengthBand,
        seed: u64,
        length: f64,
        step: f64,
    ) -> Result<Self, String> {
        if !(length.is_finite() && length > 0.0 && step.is_finite() && step > 0.0) {
            return Err(format!(
                "a synthetic irregularity needs a positive length and spacing, not {length} m and {step} m"
            ));
        }
        let samples = (length / step).ceil() + 1.0;
        if samples > synthesis::MAX_SAMPLES as f64 {
            return Err(format!(
                "{length} m at {step} m spacing needs {samples} samples; at most {} are allowed",
                synthesis::MAX_SAMPLES
            ));
        }
        let samples = samples as usize;
        let distances: Vec<f64> = (0..samples).map(|i| i as f64 * step).collect();
        let mut values: [Vec<f64>; 4] = Default::default();
        for (k, component) in Component::ALL.into_iter().enumerate() {
            values[k] = synthesis::realise(spectrum, component, band, seed, step, samples)?;
        }
        Self::from_samples(&distances, values)
    }

    /// The same track seen from the other side: lateral alignment and cross level change
    /// sign, level and gauge stay (the mirror image in the track's vertical centre plane).
    pub fn mirrored(&self) -> Result<Self, String> {
        let distances = self.components[0].knots().to_vec();
        let mut values: [Vec<f64>; 4] = Default::default();
        for (k, component) in Component::ALL.into_iter().enumerate() {
            let sign = match component {
                Component::Alignment | Component::CrossLevel => -1.0,
                Component::Level | Component::Gauge => 1.0,
            };
            values[k] = distances
                .iter()
                .map(|&s| sign * self.components[k].value(s))
                .collect();
        }
        Self::from_samples(&distances, values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rails_follow_the_components() {
        let rails = RailDisplacements::of_components([1.0, 2.0, 0.4, 0.2]);
        assert_eq!(rails.left_lateral, 1.1);
        assert_eq!(rails.right_lateral, 0.9);
        assert_eq!(rails.left_vertical, 2.2);
        assert_eq!(rails.right_vertical, 1.8);
    }

    #[test]
    fn evenly_spaced_samples_are_found_without_a_search_and_give_the_same_values() {
        let distances: Vec<f64> = (0..=400).map(|k| 10.0 + k as f64 * 0.25).collect();
        let wave: Vec<f64> = distances.iter().map(|s| (0.37 * s).sin() * 1e-3).collect();
        let values: [Vec<f64>; 4] = std::array::from_fn(|_| wave.clone());
        let even = Irregularity::from_samples(&distances, values.clone()).unwrap();
        assert_eq!(even.even_spacing_inverse, Some(4.0));
        let mut uneven_distances = distances.clone();
        uneven_distances[200] += 0.01;
        let uneven = Irregularity::from_samples(&uneven_distances, values).unwrap();
        assert_eq!(uneven.even_spacing_inverse, None);
        for k in 0..=1000 {
            let s = 10.0 + 100.0 * k as f64 / 1000.0;
            let (values, slopes, curvatures) = even.components_with_curvature_at(s).unwrap();
            let [value, slope, curvature] = even.components[0].evaluate(s);
            assert!((values[0] - value).abs() <= 1e-15, "{s}");
            assert!((slopes[0] - slope).abs() <= 1e-13, "{s}");
            assert!((curvatures[0] - curvature).abs() <= 1e-11, "{s}");
        }
    }

    #[test]
    fn the_rails_polynomials_are_the_components_combined() {
        let distances: Vec<f64> = (0..=300).map(|k| 5.0 + k as f64 * 0.5).collect();
        let wave =
            |rate: f64| -> Vec<f64> { distances.iter().map(|s| (rate * s).sin() * 1e-3).collect() };
        let values = [wave(0.31), wave(0.17), wave(0.53), wave(0.07)];
        let even = Irregularity::from_samples(&distances, values.clone()).unwrap();
        let mut uneven_distances = distances.clone();
        uneven_distances[100] += 0.05;
        let uneven = Irregularity::from_samples(&uneven_distances, values).unwrap();
        for track in [&even, &uneven] {
            for k in 0..=997 {
                let s = 5.0 + 150.0 * k as f64 / 997.0;
                let (values, slopes, curvatures) = track.components_with_curvature_at(s).unwrap();
                let rails = track.rails_with_derivatives_at(s).unwrap();
                for (derivative, (components, scale)) in
                    [(values, 1e-3), (slopes, 1e-3), (curvatures, 1e-3)]
                        .into_iter()
                        .enumerate()
                {
                    let expected = RailDisplacements::of_components(components);
                    let got = rails[derivative];
                    for (a, b) in [
                        (got.left_lateral, expected.left_lateral),
                        (got.left_vertical, expected.left_vertical),
                        (got.right_lateral, expected.right_lateral),
                        (got.right_vertical, expected.right_vertical),
                    ] {
                        assert!(
                            (a - b).abs() <= 1e-12 * scale,
                            "{s} m, {derivative}: {a} {b}"
                        );
                    }
                }
            }
            assert!(track.rails_with_derivatives_at(4.99).is_none());
            assert!(track.rails_with_derivatives_at(155.01).is_none());
            assert!(track.rails_with_derivatives_at(f64::NAN).is_none());
        }
    }

    #[test]
    fn outside_the_samples_is_an_error_not_an_extrapolation() {
        let distances = [0.0, 1.0, 2.0, 3.0];
        let values: [Vec<f64>; 4] = std::array::from_fn(|_| vec![0.0, 1e-3, 0.0, -1e-3]);
        let track = Irregularity::from_samples(&distances, values).unwrap();
        assert!(track.components_at(3.0).is_ok());
        let error = track.components_at(3.01).unwrap_err();
        assert!(
            error.contains("outside") && error.contains("3 m"),
            "{error}"
        );
        assert!(track.components_at(f64::NAN).is_err());
    }
}
