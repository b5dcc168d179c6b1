//! Warnings where the physics is at its edge: a wheel that stays fully unloaded (normal force
//! 0, the wheel lifted off the rail) and a derailment quotient Q/P above Nadal's limit. Each is
//! reported once per episode (when it begins, or for the unloading once it has lasted
//! [`UNLOADED_WARNING_TIME`]), not at every step; a run's summary counts the episodes.

use super::model::Diagnostics;

/// A wheel must stay fully unloaded for longer than this before it is reported, s. A lift-off
/// of a few milliseconds happens at every flange impact of a hunting limit cycle and is
/// harmless; 20 ms is 1.7 m of travel at 300 km/h, a lift-off long enough for the flange to
/// climb.
pub const UNLOADED_WARNING_TIME: f64 = 0.02;

/// Flange angle of Nadal's formula, rad: 70°, the largest flange angle of the S1002 and
/// similar wheel profiles (EN 14363 takes the same value for its Q/P limit).
pub const NADAL_FLANGE_ANGLE: f64 = 70.0 * std::f64::consts::PI / 180.0;

/// Nadal's limit of the derailment quotient, `(tan β − μ) / (1 + μ tan β)` (Nadal 1908; Iwnicki,
/// *Handbook of Railway Vehicle Dynamics*, 2006, §8.2) for the flange angle
/// [`NADAL_FLANGE_ANGLE`] and the friction coefficient μ of the run: above it, the flange can
/// climb the rail.
pub fn nadal_limit(friction_coefficient: f64) -> f64 {
    let slope = NADAL_FLANGE_ANGLE.tan();
    (slope - friction_coefficient) / (1.0 + friction_coefficient * slope)
}

const WHEELS: usize = 8;

/// The episodes of the eight wheels (wheelset 1–4 × left/right) seen so far.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeWatch {
    nadal: f64,
    unloaded_since: [Option<f64>; WHEELS],
    unloaded_reported: [bool; WHEELS],
    above_nadal: [bool; WHEELS],
    unloaded_episodes: usize,
    nadal_episodes: usize,
}

impl EdgeWatch {
    /// A watch for a run with the friction coefficient μ (for Nadal's limit).
    pub fn new(friction_coefficient: f64) -> Self {
        Self {
            nadal: nadal_limit(friction_coefficient),
            unloaded_since: [None; WHEELS],
            unloaded_reported: [false; WHEELS],
            above_nadal: [false; WHEELS],
            unloaded_episodes: 0,
            nadal_episodes: 0,
        }
    }

    /// Looks at the wheels at time `time`; returns a message for each episode reported now.
    pub fn observe(&mut self, time: f64, diagnostics: &Diagnostics) -> Vec<String> {
        let mut messages = Vec::new();
        let wheels = diagnostics
            .wheelsets
            .iter()
            .enumerate()
            .flat_map(|(w, set)| [(w, "left", &set.left), (w, "right", &set.right)]);
        for (k, (wheelset, side, wheel)) in wheels.enumerate() {
            if wheel.contact.normal_force <= 0.0 {
                let since = *self.unloaded_since[k].get_or_insert(time);
                if !self.unloaded_reported[k] && time - since > UNLOADED_WARNING_TIME {
                    self.unloaded_reported[k] = true;
                    self.unloaded_episodes += 1;
                    messages.push(format!(
                        "t = {time:.4} s: the {side} wheel of wheelset {} has been fully unloaded \
                         (normal force 0) since t = {since:.4} s, longer than {UNLOADED_WARNING_TIME} s",
                        wheelset + 1
                    ));
                }
            } else {
                self.unloaded_since[k] = None;
                self.unloaded_reported[k] = false;
            }
            let above = wheel.derailment_quotient > self.nadal;
            if above && !self.above_nadal[k] {
                self.nadal_episodes += 1;
                messages.push(format!(
                    "t = {time:.4} s: the derailment quotient Q/P = {:.3} of the {side} wheel of \
                     wheelset {} exceeds Nadal's limit {:.3} (flange angle 70°)",
                    wheel.derailment_quotient,
                    wheelset + 1,
                    self.nadal
                ));
            }
            self.above_nadal[k] = above;
        }
        messages
    }

    /// The episodes so far, for a run's summary ("none" if there were none).
    pub fn summary(&self) -> String {
        if self.unloaded_episodes == 0 && self.nadal_episodes == 0 {
            return "no wheel unloaded longer than 0.02 s and no Q/P above Nadal's limit"
                .to_string();
        }
        format!(
            "{} episode(s) of a wheel fully unloaded longer than {UNLOADED_WARNING_TIME} s, {} of \
             Q/P above Nadal's limit {:.3}",
            self.unloaded_episodes, self.nadal_episodes, self.nadal
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nadal_limit_for_70_degrees() {
        // tan 70° = 2.7475; μ = 0.3: (2.7475 − 0.3)/(1 + 0.8243) = 1.3417.
        assert!((nadal_limit(0.3) - 1.3417).abs() < 1e-3);
        assert!((nadal_limit(0.0) - NADAL_FLANGE_ANGLE.tan()).abs() < 1e-12);
    }

    #[test]
    fn each_episode_is_reported_once() {
        let mut watch = EdgeWatch::new(0.3);
        let mut diagnostics = Diagnostics::default();
        diagnostics.wheelsets[0].left.contact.normal_force = 50e3;
        diagnostics.wheelsets[0].left.derailment_quotient = 2.0;
        let mut reported = Vec::new();
        for k in 0..100 {
            let t = k as f64 * 1e-3;
            // Wheelset 2's right wheel lifts off from 10 ms to 60 ms.
            diagnostics.wheelsets[1].right.contact.normal_force =
                if (10..60).contains(&k) { 0.0 } else { 40e3 };
            for other in 0..4 {
                if other != 1 {
                    diagnostics.wheelsets[other].right.contact.normal_force = 40e3;
                }
                if other != 0 {
                    diagnostics.wheelsets[other].left.contact.normal_force = 40e3;
                }
            }
            reported.extend(watch.observe(t, &diagnostics));
        }
        assert_eq!(reported.len(), 2, "{reported:?}");
        assert!(reported
            .iter()
            .any(|m| m.contains("Nadal") && m.contains("wheelset 1")));
        assert!(reported
            .iter()
            .any(|m| m.contains("unloaded") && m.contains("right wheel of wheelset 2")));
        assert!(
            watch.summary().starts_with("1 episode(s)"),
            "{}",
            watch.summary()
        );
    }
}
