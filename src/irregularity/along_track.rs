//! The irregularity as the vehicle meets it: the rails under each wheelset at its own distance
//! along the track, with the rates and accelerations that a wheelset running at speed V sees.
//!
//! The track is rigid and at rest: its rails follow the irregularity η(σ) along the distance
//! σ. A wheelset passing at speed V meets `η(σ)`, `dη/dt = V·η'(σ)` and
//! `d²η/dt² = V²·η''(σ) + V̇·η'(σ)`. These are the apparent motions of the rail under the
//! wheel, not motions of the rail material (which stays at rest).
//!
//! A fade-in over the first [`TrackIrregularity::fade_in`] metres (η multiplied by
//! `w(σ) = ½·(1 − cos(π·σ/L))`, continuous with its first derivative) lets the vehicle start on
//! the design track at the quasi-static state of the perfect track, as a real vehicle enters a
//! measured section from the track before it. With a fade-in the track before the
//! irregularity's first distance is the design track (the wheelsets behind the leading one
//! start there); without one, and beyond the last distance in any case, a wheelset outside the
//! irregularity is an error, never an extrapolation.

use super::{Irregularity, RailDisplacements};

/// The rails under one wheelset and their apparent motion, in the canted track frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailMotion {
    /// Displacements from the design position, m.
    pub position: RailDisplacements,
    /// Their rates V·η', m/s.
    pub velocity: RailDisplacements,
    /// Their accelerations V²·η'' + V̇·η', m/s².
    pub acceleration: RailDisplacements,
}

impl RailMotion {
    /// The design track.
    pub const ZERO: RailMotion = RailMotion {
        position: RailDisplacements::ZERO,
        velocity: RailDisplacements::ZERO,
        acceleration: RailDisplacements::ZERO,
    };

    /// The sum of two rail motions (an irregularity and a track model's input).
    pub fn plus(&self, other: &RailMotion) -> RailMotion {
        RailMotion {
            position: self.position.plus(&other.position),
            velocity: self.velocity.plus(&other.velocity),
            acceleration: self.acceleration.plus(&other.acceleration),
        }
    }

    /// Whether every value is finite.
    pub fn is_finite(&self) -> bool {
        [&self.position, &self.velocity, &self.acceleration]
            .iter()
            .all(|d| {
                [
                    d.left_lateral,
                    d.left_vertical,
                    d.right_lateral,
                    d.right_vertical,
                ]
                .iter()
                .all(|x| x.is_finite())
            })
    }

    /// Whether every displacement, rate and acceleration is exactly zero (the design track).
    pub fn is_zero(&self) -> bool {
        *self == RailMotion::default()
    }
}

/// An irregularity laid along the track.
#[derive(Debug, Clone)]
pub struct TrackIrregularity {
    irregularity: Irregularity,
    fade_in: f64,
}

impl TrackIrregularity {
    /// `irregularity` with a fade-in over its first `fade_in` metres (0: none); the fade-in
    /// must be finite, non-negative and shorter than the irregularity.
    pub fn new(irregularity: Irregularity, fade_in: f64) -> Result<Self, String> {
        let (start, end) = irregularity.range();
        if !(fade_in.is_finite() && fade_in >= 0.0 && fade_in < end - start) {
            return Err(format!(
                "the fade-in of the irregularity must be at least 0 m and shorter than the \
                 irregularity ({} m), not {fade_in} m",
                end - start
            ));
        }
        Ok(TrackIrregularity {
            irregularity,
            fade_in,
        })
    }

    /// The irregularity without its fade-in.
    pub fn irregularity(&self) -> &Irregularity {
        &self.irregularity
    }

    /// Length of the fade-in, m.
    pub fn fade_in(&self) -> f64 {
        self.fade_in
    }

    /// Whether the rails are defined at `distance` (m): inside the irregularity, or before it
    /// when it fades in (the design track there).
    #[inline]
    pub fn covers(&self, distance: f64) -> bool {
        self.irregularity.covers(distance)
            || (self.fade_in > 0.0 && distance < self.irregularity.range().0)
    }

    /// The rails at distance `distance` (m) for a wheelset passing at `speed` (m/s) with the
    /// acceleration `speed_rate` (m/s²); the design track before a faded-in irregularity,
    /// `None` outside it otherwise.
    pub fn rails_at(&self, distance: f64, speed: f64, speed_rate: f64) -> Option<RailMotion> {
        self.covers(distance)
            .then(|| self.rails_within(distance, speed, speed_rate))
    }

    /// As [`TrackIrregularity::rails_at`] at a distance that the caller has checked with
    /// [`TrackIrregularity::covers`] (the right-hand side's path, which moves no `Option`).
    #[inline(always)]
    pub(crate) fn rails_within(&self, distance: f64, speed: f64, speed_rate: f64) -> RailMotion {
        if distance < self.irregularity.range().0 {
            return RailMotion::ZERO;
        }
        let [mut position, mut slope, mut curvature] =
            self.irregularity.rails_with_derivatives_within(distance);
        if let Some((weight, weight_slope, weight_curvature)) = self.fade_weight(distance) {
            for k in 0..4 {
                curvature[k] = weight * curvature[k]
                    + 2.0 * weight_slope * slope[k]
                    + weight_curvature * position[k];
                slope[k] = weight * slope[k] + weight_slope * position[k];
                position[k] *= weight;
            }
        }
        let squared = speed * speed;
        RailMotion {
            position: RailDisplacements::from_rails(position),
            velocity: RailDisplacements::from_rails(slope.map(|slope| speed * slope)),
            acceleration: RailDisplacements::from_rails(std::array::from_fn(|k| {
                squared * curvature[k] + speed_rate * slope[k]
            })),
        }
    }

    /// The fade-in weight w and its first two derivatives along the track at `distance`;
    /// `None` where the irregularity is at its full size (w = 1).
    #[inline]
    fn fade_weight(&self, distance: f64) -> Option<(f64, f64, f64)> {
        let into = distance - self.irregularity.range().0;
        if self.fade_in == 0.0 || into >= self.fade_in {
            return None;
        }
        let rate = std::f64::consts::PI / self.fade_in;
        let (sin, cos) = (rate * into).sin_cos();
        Some((0.5 * (1.0 - cos), 0.5 * rate * sin, 0.5 * rate * rate * cos))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine_track(wavelength: f64, amplitude: f64, length: f64) -> Irregularity {
        let step = 0.25;
        let count = (length / step) as usize + 1;
        let distances: Vec<f64> = (0..count).map(|i| i as f64 * step).collect();
        let wave: Vec<f64> = distances
            .iter()
            .map(|&s| amplitude * (2.0 * std::f64::consts::PI * s / wavelength).sin())
            .collect();
        Irregularity::from_samples(
            &distances,
            [
                wave.clone(),
                vec![0.0; count],
                vec![0.0; count],
                vec![0.0; count],
            ],
        )
        .unwrap()
    }

    #[test]
    fn rates_are_the_speed_times_the_slopes_of_the_displacements() {
        let track = TrackIrregularity::new(sine_track(40.0, 2e-3, 400.0), 30.0).unwrap();
        let (speed, speed_rate, h) = (70.0, 0.5, 1e-4);
        for distance in [5.0, 20.0, 29.9, 100.0, 250.0] {
            let at = |s: f64| track.rails_at(s, speed, speed_rate).unwrap();
            let rails = at(distance);
            let slope = (at(distance + h).position.left_lateral
                - at(distance - h).position.left_lateral)
                / (2.0 * h);
            let velocity_slope = (at(distance + h).velocity.left_lateral
                - at(distance - h).velocity.left_lateral)
                / (2.0 * h);
            assert!((rails.velocity.left_lateral - speed * slope).abs() < 1e-8 * speed);
            // d²y/dt² = V·d(V·y')/ds + V̇·y'.
            let expected = speed * velocity_slope + speed_rate * slope;
            assert!(
                (rails.acceleration.left_lateral - expected).abs() < 1e-6 * expected.abs().max(1.0),
                "at {distance} m: {} against {expected}",
                rails.acceleration.left_lateral
            );
        }
    }

    #[test]
    fn the_fade_in_starts_from_the_design_track_and_ends_on_the_irregularity() {
        let raw = sine_track(40.0, 2e-3, 400.0);
        let track = TrackIrregularity::new(raw.clone(), 30.0).unwrap();
        let start = track.rails_at(0.0, 70.0, 0.0).unwrap();
        assert!(start.is_zero(), "{start:?}");
        assert!(track.rails_at(-12.0, 70.0, 0.0).unwrap().is_zero());
        let abrupt = TrackIrregularity::new(raw.clone(), 0.0).unwrap();
        assert!(abrupt.rails_at(-12.0, 70.0, 0.0).is_none());
        let after = track.rails_at(35.0, 70.0, 0.0).unwrap();
        let (values, _) = raw.components_at(35.0).unwrap();
        assert_eq!(after.position.left_lateral, values[0]);
        assert!(TrackIrregularity::new(raw.clone(), 400.0).is_err());
        assert!(TrackIrregularity::new(raw, f64::NAN).is_err());
    }
}
