//! Rigid two-dimensional wheel–rail contact geometry of a wheelset on its two rails (paper §2.2.1,
//! §3), and the placement and node evaluation that the quasi-elastic contact
//! ([`super::elastic`], [`ContactSolver::solve_quasi_elastic`](super::solver::ContactSolver::solve_quasi_elastic)) builds on (`docs/contact.md`).
//!
//! For each lateral displacement `y` of the wheelset relative to the track, the wheelset roll `φ`
//! and the height of its axle are solved so that both wheels touch their rails, and for each side
//! the contact point, rolling radius, contact angle and the transverse curvatures of wheel and
//! rail there are reported. The wheelset yaw is neglected in the geometry, as is usual for
//! tabulated contact (Iwnicki, *Handbook of Railway Vehicle Dynamics*, 2006, ch. 4): the yaw
//! angles of a hunting wheelset stay below a few milliradians, and their effect on the contact
//! point position is of second order.
//!
//! # Frames
//! Track frame: `x` forward, `y` to the left, `z` up, rail tops at `z = 0`. Each profile lives in
//! its own local frame with the lateral coordinate positive towards the *field side* (outwards)
//! and `z` up ([`crate::profile::Profile`]); the wheel's local origin is the tape circle (where its
//! radius is the nominal radius) and the rail's local origin is placed at the gauge measuring
//! point. On the left side local lateral coordinates add to the track `y`, on the right they
//! subtract. Contact angles are measured in the track plane and are positive when the contact
//! normal on the wheel points towards the track centre (flange contact has a large positive
//! angle on either side), so the lateral component of the normal force on the wheelset is
//! `−N_L·sin δ_L + N_R·sin δ_R` (paper Eq. 12, A1).
//!
//! # Rail inclination
//! A rail profile file may give the head upright (its own vertical axis along `z`) or already
//! inclined, i.e. in track coordinates. [`ContactSetup::rail_profile_inclination`] says which
//! inclination the file already has, [`ContactSetup::rail_inclination`] which inclination the
//! rail has in the track; the profile is rotated by the difference `atan(n_track) − atan(n_file)`
//! towards the track centre, so an inclined file is never inclined twice. The shipped rails
//! are both inclined in their files: the Manchester-benchmark UIC60 by 1:40
//! ([`MBENCH_UIC60_PROFILE_INCLINATION`](super::setup::MBENCH_UIC60_PROFILE_INCLINATION)), the EN 15302 Annex D rail S-UIC519-A by 1:20
//! ([`S_UIC519_A_PROFILE_INCLINATION`](super::setup::S_UIC519_A_PROFILE_INCLINATION)). The gauge measuring point is then found on the placed
//! rail, `gauge_measuring_depth` below its highest point (EN 13848-1).
//!
//! # Method
//! Both profiles are interpolated by cubic splines through their points, without smoothing. (The
//! EN 15302 Annex D files were evidently generated from splines with knots about 1 mm apart:
//! their curvature ripples by ±30–40 % with that period, while the heights stay within 0.1 µm
//! of a smooth curve. Where wheel and rail are nearly conformal, as the worn tread of wheel A on
//! the rail crown, this makes the contact point hop along the tread in small jumps, which are
//! kept like every other jump; the equivalent conicity is not affected beyond the standard's
//! tolerance.) A wheel profile defined by arcs and lines ([`crate::profile::analytic`], the
//! builtin LMA) is not interpolated: its heights, slopes and curvatures (`±1/R` on the arcs,
//! 0 on the lines) are evaluated exactly from the sections, and its outer ends are mounted only
//! where they are no steeper than 80° (as the rail flanks; the vertical tangent of the
//! flange back faces away from the rail). For a trial roll `φ`, each side's wheel profile is moved rigidly with
//! the axle and the axle height at which the wheel just touches its rail is the largest vertical
//! interference over the wheel coordinate. For rigid bodies approaching each other vertically
//! this is exact: the first point to touch is where the vertical gap is smallest, and there the
//! two profiles are tangent, so the same point is found as by a minimum-normal-distance search.
//! Local maxima on a 0.2 mm grid of the wheel coordinate are refined by safeguarded Newton steps
//! on the derivative; the roll is found by Newton's method with a bisection bracket so that both
//! sides give the same height (the wheelset is a rigid body touching both rails).

use super::setup::ContactSetup;
use super::solution::{GeometryError, SideContact, WheelsetContact};
use super::spline::CubicSpline;
use crate::profile::{AnalyticProfile, Profile};

/// Spacing of the wheel-coordinate grid on which interference maxima are first located, m.
const SEARCH_STEP: f64 = 0.2e-3;
/// The quasi-elastic integration halves the grid spacing where the wheel profile is steeper
/// than this slope (about 8.5°) ...
const REFINED_WHEEL_SLOPE: f64 = 0.15;
/// ... or more sharply curved than this, 1/m (radius 50 mm): the flange root and flange, where
/// the interference bends within a few grid intervals.
const REFINED_WHEEL_CURVATURE: f64 = 20.0;
/// Tolerance of the roll solution: heights of both sides agree to this, m.
const HEIGHT_TOLERANCE: f64 = 1e-12;
/// The quasi-elastic contact continues a rail profile beyond each end by its end tangent for
/// this lateral distance, m, so that an interference region that grows past the end of a
/// profile given only down to the gauge point (EN 15302's S-UIC519-A) stays continuous.
const RAIL_EXTENSION: f64 = 5e-3;

/// The curve of a mounted wheel profile: the spline through its points, or the exact arcs and
/// lines of an analytic profile on the part of its range that is mounted.
enum WheelCurve {
    Spline(CubicSpline),
    Analytic {
        sections: AnalyticProfile,
        domain: (f64, f64),
    },
}

impl WheelCurve {
    /// The wheel coordinates the curve is evaluated on, m.
    fn domain(&self) -> (f64, f64) {
        match self {
            WheelCurve::Spline(spline) => spline.domain(),
            WheelCurve::Analytic { domain, .. } => *domain,
        }
    }

    /// Height, slope and second derivative at `u`.
    fn evaluate(&self, u: f64) -> [f64; 3] {
        match self {
            WheelCurve::Spline(spline) => spline.evaluate(u),
            WheelCurve::Analytic { sections, .. } => sections.evaluate(u),
        }
    }

    /// Transverse curvature at `u` (convex positive), 1/m, from the slope `dz` and second
    /// derivative `ddz` there for a spline, exactly (`±1/R`, 0) for analytic sections.
    fn curvature(&self, u: f64, dz: f64, ddz: f64) -> f64 {
        match self {
            WheelCurve::Spline(_) => ddz / (1.0 + dz * dz).powf(1.5),
            WheelCurve::Analytic { sections, .. } => sections.curvature(u),
        }
    }
}

/// A wheel profile mounted on the wheelset.
struct MountedWheel {
    profile: WheelCurve,
    /// Wheel coordinate grid for the first search, with the profile height at each node.
    grid: Vec<(f64, f64)>,
    /// The grid refined once (node `2i` is grid node `i`) for the quasi-elastic integration:
    /// wheel coordinate, height, slope and transverse curvature at each node.
    fine_grid: Vec<[f64; 4]>,
    /// For each grid interval: whether the quasi-elastic integration uses its refined node
    /// (where the wheel profile is steep or sharply curved: flange root and flange).
    refined: Vec<bool>,
    tape_circle_radius: f64,
    /// Lateral distance of the tape circle from the wheelset centre, m.
    tape_circle_lateral: f64,
}

/// A rail profile, inclined and placed in its side's local frame (origin at the gauge point).
struct PlacedRail {
    profile: CubicSpline,
    /// Lateral distance of the gauge measuring point from the track centre line, m.
    gauge_point_lateral: f64,
}

/// One side (wheel on rail) of the wheelset, with `side` = +1 for left, −1 for right.
pub(super) struct WheelOnRail {
    wheel: MountedWheel,
    rail: PlacedRail,
    side: f64,
}

/// A candidate contact on one side: the interference maximum and where it lies.
#[derive(Clone, Copy)]
struct Interference {
    height: f64,
    wheel_position: f64,
    /// d(height)/d(roll) at fixed wheel position (envelope theorem).
    height_roll_derivative: f64,
}

/// The state of one wheel-grid node against its rail at a wheelset position (the quantities
/// the quasi-elastic contact integrates over the interference region, see
/// [`super::elastic`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct NodeState {
    /// The axle height at which this wheel point touches the rail, `H(u)`, m.
    pub height: f64,
    /// dH/du at fixed wheelset position.
    pub height_slope: f64,
    /// ∂H/∂φ at fixed wheel coordinate, m/rad.
    pub height_roll_rate: f64,
    /// Lateral offset of the wheel point from the axle centre in the track frame, m.
    pub lateral_offset: f64,
    /// Rail coordinate under the wheel point, m.
    pub rail_position: f64,
    /// dv/du: rail coordinate per wheel coordinate (the transverse-plane length element).
    pub rail_stretch: f64,
    /// Slope of the placed rail profile at `rail_position` (the tangent of the contact angle).
    pub rail_slope: f64,
    /// Rolling radius of the wheel point, m.
    pub rolling_radius: f64,
    /// d(rolling radius)/du.
    pub rolling_radius_slope: f64,
    /// Transverse curvature of the wheel profile, 1/m (convex positive).
    pub wheel_curvature: f64,
    /// Transverse curvature of the rail profile, 1/m (convex positive).
    pub rail_curvature: f64,
}

/// The height of one wheel-grid node against its rail and its roll derivatives (a full pass
/// of the quasi-elastic solver).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct NodeHeight {
    /// `H(u)`, m.
    pub height: f64,
    /// ∂H/∂φ, m/rad.
    pub roll_rate: f64,
    /// ∂²H/∂φ², m/rad².
    pub roll_curvature: f64,
}

/// The rigid contact at lateral displacement `y` (m) of the wheelset whose wheels are
/// `left_wheel` and `right_wheel`, starting the roll search at `roll_guess` (rad): the roll at which
/// both wheels touch at the same axle height, by Newton's method on the height difference
/// in a bisection bracket (module documentation).
pub(super) fn solve_rigid(
    left_wheel: &WheelOnRail,
    right_wheel: &WheelOnRail,
    y: f64,
    roll_guess: f64,
) -> Result<WheelsetContact, GeometryError> {
    let no_contact = |reason: String| GeometryError::NoContact {
        lateral_displacement: y,
        reason,
    };
    let residual = |roll: f64| -> Result<(f64, f64, Interference, Interference), GeometryError> {
        let left = left_wheel
            .interference(y, roll)
            .ok_or_else(|| no_contact("the left wheel does not reach over its rail".to_string()))?;
        let right = right_wheel.interference(y, roll).ok_or_else(|| {
            no_contact("the right wheel does not reach over its rail".to_string())
        })?;
        Ok((
            left.height - right.height,
            left.height_roll_derivative - right.height_roll_derivative,
            left,
            right,
        ))
    };
    // The residual decreases with roll (a positive roll lifts the left wheel); bracket it.
    let mut low = roll_guess - 1e-3;
    let mut high = roll_guess + 1e-3;
    let mut expansions = 0;
    while residual(low)?.0 < 0.0 || residual(high)?.0 > 0.0 {
        low -= 4e-3 * 2f64.powi(expansions);
        high += 4e-3 * 2f64.powi(expansions);
        expansions += 1;
        if expansions > 6 || high - low > 0.6 {
            return Err(no_contact(
                "no wheelset roll within ±0.3 rad lets both wheels touch".to_string(),
            ));
        }
    }
    let mut roll = roll_guess.clamp(low, high);
    for _ in 0..100 {
        let (value, slope, left, right) = residual(roll)?;
        if value.abs() < HEIGHT_TOLERANCE || high - low < 1e-15 {
            return Ok(WheelsetContact {
                lateral_displacement: y,
                roll,
                axle_height: 0.5 * (left.height + right.height),
                left: left_wheel.contact(y, roll, left.wheel_position),
                right: right_wheel.contact(y, roll, right.wheel_position),
            });
        }
        if value > 0.0 {
            low = roll;
        } else {
            high = roll;
        }
        let newton = roll - value / slope;
        roll = if slope < 0.0 && newton > low && newton < high {
            newton
        } else {
            0.5 * (low + high)
        };
    }
    Err(no_contact(
        "the roll iteration did not converge".to_string(),
    ))
}

impl WheelOnRail {
    /// Mounts `wheel` (nominal radius `wheel_radius`, tape circle `tape_lateral` from the
    /// wheelset centre) and places `rail` by `setup` on the side `side` (+1 left, −1 right).
    pub(super) fn mount(
        wheel: &Profile,
        wheel_radius: f64,
        tape_lateral: f64,
        rail: &Profile,
        setup: &ContactSetup,
        side: f64,
    ) -> Result<Self, GeometryError> {
        Ok(WheelOnRail {
            wheel: mount_wheel(wheel, wheel_radius, tape_lateral)?,
            rail: place_rail(rail, setup)?,
            side,
        })
    }

    /// Lateral distance of the wheel's tape circle from the wheelset centre, m.
    pub(super) fn tape_circle_lateral(&self) -> f64 {
        self.wheel.tape_circle_lateral
    }

    /// Position of a wheel point (local coordinate `u`, profile height `z`) relative to the axle
    /// centre, in the track frame, for roll `roll` (sine `s`, cosine `c`).
    fn wheel_point(&self, u: f64, z: f64, s: f64, c: f64) -> (f64, f64) {
        let lateral = self.side * (self.wheel.tape_circle_lateral + u);
        let vertical = z - self.wheel.tape_circle_radius;
        (lateral * c - vertical * s, lateral * s + vertical * c)
    }

    /// Rail local coordinate under the track lateral position `y_track`.
    fn rail_coordinate(&self, y_track: f64) -> f64 {
        self.side * y_track - self.rail.gauge_point_lateral
    }

    /// +1 for the left side, −1 for the right.
    pub(super) fn sign(&self) -> f64 {
        self.side
    }

    /// Wheel coordinate of grid node `index`, m.
    pub(super) fn node_position(&self, index: usize) -> f64 {
        self.wheel.grid[index].0
    }

    /// Whether the quasi-elastic integration refines the grid interval from node `index` to
    /// `index + 1` (a fixed property of the wheel profile, so that the integration does not
    /// change with the wheelset position).
    pub(super) fn refined_interval(&self, index: usize) -> bool {
        self.wheel.refined[index]
    }

    /// Wheel coordinate of node `index` of the refined grid (node `2i` is grid node `i`), m.
    pub(super) fn fine_position(&self, index: usize) -> f64 {
        self.wheel.fine_grid[index][0]
    }

    /// `H(u)` of every grid node at wheelset displacement `y` and roll with sine `s`, cosine
    /// `c`, with its roll derivatives (`None` where the wheel point is not over the rail),
    /// written to `out`.
    pub(super) fn node_heights(&self, y: f64, s: f64, c: f64, out: &mut Vec<Option<NodeHeight>>) {
        let mut hint = 0;
        out.clear();
        out.extend(self.wheel.grid.iter().map(|&(u, z)| {
            let (dy, dz) = self.wheel_point(u, z, s, c);
            let v = self.rail_coordinate(y + dy);
            let [rail, slope, second] = self.extended_rail(v, &mut hint)?;
            let (lateral, vertical) = (
                self.side * (self.wheel.tape_circle_lateral + u),
                z - self.wheel.tape_circle_radius,
            );
            let dy_droll = -lateral * s - vertical * c;
            let dz_droll = lateral * c - vertical * s;
            // ∂²H/∂φ² = r''·(∂v/∂φ)² + r'·σ·∂²(dy)/∂φ² − ∂²(dz)/∂φ², with ∂²(dy, dz)/∂φ² = −(dy, dz).
            let curvature = second * dy_droll * dy_droll - slope * self.side * dy + dz;
            Some(NodeHeight {
                height: rail - dz,
                roll_rate: slope * self.side * dy_droll - dz_droll,
                roll_curvature: curvature,
            })
        }));
    }

    /// `H(u)` of grid node `index` alone (see [`WheelOnRail::node_heights`]).
    pub(super) fn node_height(&self, y: f64, s: f64, c: f64, index: usize) -> Option<f64> {
        let (u, z) = self.wheel.grid[index];
        let (dy, dz) = self.wheel_point(u, z, s, c);
        let v = self.rail_coordinate(y + dy);
        let mut hint = self.rail.profile.interval(v);
        self.extended_rail(v, &mut hint)
            .map(|[rail, _, _]| rail - dz)
    }

    /// The placed rail profile at `v` (height, slope, second derivative), continued beyond
    /// an end by its end tangent for [`RAIL_EXTENSION`] where that tangent falls away
    /// outwards, else `None`. `hint` is the spline
    /// interval of a nearby call (updated).
    fn extended_rail(&self, v: f64, hint: &mut usize) -> Option<[f64; 3]> {
        let spline = &self.rail.profile;
        let (low, high) = spline.domain();
        if v >= low && v <= high {
            *hint = spline.interval_near(*hint, v);
            return Some(spline.evaluate_in(*hint, v));
        }
        let (end, outward) = if v < low {
            (v >= low - RAIL_EXTENSION).then_some((low, -1.0))?
        } else {
            (v <= high + RAIL_EXTENSION).then_some((high, 1.0))?
        };
        let [height, slope, _] = spline.evaluate(end);
        // Only a flank that falls away outwards is continued (not an undercut).
        (slope * outward < 0.0).then_some([height + slope * (v - end), slope, 0.0])
    }

    /// The full state of node `index` of the refined grid (node `2i` is grid node `i`) at
    /// wheelset displacement `y` and roll with sine `s`, cosine `c`, or `None` where the wheel
    /// point is not over the rail. `hint` is the rail spline interval of the previous call
    /// (updated).
    pub(super) fn node_state(
        &self,
        y: f64,
        s: f64,
        c: f64,
        index: usize,
        hint: &mut usize,
    ) -> Option<NodeState> {
        let [u, z, dz, wheel_curvature] = self.wheel.fine_grid[index];
        let (dy, dzt) = self.wheel_point(u, z, s, c);
        let v = self.rail_coordinate(y + dy);
        let [rail, rail_slope, rail_second] = self.extended_rail(v, hint)?;
        let dv = c - self.side * dz * s;
        let dzt_du = self.side * s + dz * c;
        let (lateral, vertical) = (
            self.side * (self.wheel.tape_circle_lateral + u),
            z - self.wheel.tape_circle_radius,
        );
        let dy_droll = -lateral * s - vertical * c;
        let dz_droll = lateral * c - vertical * s;
        let stretch = 1.0 + rail_slope * rail_slope;
        Some(NodeState {
            height: rail - dzt,
            height_slope: rail_slope * dv - dzt_du,
            height_roll_rate: rail_slope * self.side * dy_droll - dz_droll,
            lateral_offset: dy,
            rail_position: v,
            rail_stretch: dv,
            rail_slope,
            rolling_radius: self.wheel.tape_circle_radius - z,
            rolling_radius_slope: -dz,
            wheel_curvature,
            rail_curvature: -rail_second / (stretch * stretch.sqrt()),
        })
    }

    /// The axle height at which the wheel touches its rail, at wheelset displacement `y` and roll
    /// `roll`, or `None` when no wheel point lies over the rail.
    fn interference(&self, y: f64, roll: f64) -> Option<Interference> {
        let (s, c) = roll.sin_cos();
        let (rail_low, rail_high) = self.rail.profile.domain();
        let grid = &self.wheel.grid;
        // The rail coordinate increases along the wheel grid: walk the rail's intervals.
        let mut hint = 0;
        let heights: Vec<Option<f64>> = grid
            .iter()
            .map(|&(u, z)| {
                let (dy, dz) = self.wheel_point(u, z, s, c);
                let v = self.rail_coordinate(y + dy);
                if !(v >= rail_low && v <= rail_high) {
                    return None;
                }
                hint = self.rail.profile.interval_near(hint, v);
                Some(self.rail.profile.value_in(hint, v) - dz)
            })
            .collect();
        let best_on_grid = heights
            .iter()
            .flatten()
            .fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        if !best_on_grid.is_finite() {
            return None;
        }
        let mut best: Option<Interference> = None;
        for i in 0..grid.len() {
            let Some(h) = heights[i] else { continue };
            let left_ok = i == 0 || heights[i - 1].is_none_or(|p| p <= h);
            let right_ok = i + 1 == grid.len() || heights[i + 1].is_none_or(|n| n < h);
            // Only maxima that could beat the best grid value after refinement (a parabola
            // between grid nodes gains at most a small fraction of the node spacing).
            if !(left_ok && right_ok) || h < best_on_grid - 1e-4 {
                continue;
            }
            let low = grid[i.saturating_sub(1)].0;
            let high = grid[(i + 1).min(grid.len() - 1)].0;
            if let Some(candidate) = self.refine_maximum(y, s, c, grid[i].0, low, high) {
                if best.is_none_or(|b| candidate.height > b.height) {
                    best = Some(candidate);
                }
            }
        }
        best
    }

    /// Safeguarded Newton iteration on the derivative of the interference height in the wheel
    /// coordinate, within `[low, high]`.
    fn refine_maximum(
        &self,
        y: f64,
        s: f64,
        c: f64,
        start: f64,
        mut low: f64,
        mut high: f64,
    ) -> Option<Interference> {
        let (rail_low, rail_high) = self.rail.profile.domain();
        let (wheel_low, wheel_high) = self.wheel.profile.domain();
        low = low.max(wheel_low);
        high = high.min(wheel_high);
        let mut u = start;
        let mut result = None;
        for _ in 0..60 {
            let [z, dz, ddz] = self.wheel.profile.evaluate(u);
            let (dy, dzt) = self.wheel_point(u, z, s, c);
            let v = self.rail_coordinate(y + dy);
            if v < rail_low || v > rail_high {
                return result;
            }
            let [rail, rail_slope, rail_curv] = self.rail.profile.evaluate(v);
            // d(v)/du and d²v/du², d(dz_track)/du and its second derivative.
            let dv = c - self.side * dz * s;
            let ddv = -self.side * ddz * s;
            let dzt_du = self.side * s + dz * c;
            let ddzt_du = ddz * c;
            let first = rail_slope * dv - dzt_du;
            let second = rail_curv * dv * dv + rail_slope * ddv - ddzt_du;
            let (lateral, vertical) = (
                self.side * (self.wheel.tape_circle_lateral + u),
                z - self.wheel.tape_circle_radius,
            );
            // ∂/∂roll of the track position of the wheel point: (−lat·s − vert·c, lat·c − vert·s).
            let dy_droll = -lateral * s - vertical * c;
            let dz_droll = lateral * c - vertical * s;
            result = Some(Interference {
                height: rail - dzt,
                wheel_position: u,
                height_roll_derivative: rail_slope * self.side * dy_droll - dz_droll,
            });
            if first > 0.0 {
                low = u;
            } else {
                high = u;
            }
            let step = if second < 0.0 {
                -first / second
            } else {
                f64::NAN
            };
            let next = u + step;
            let next = if next.is_finite() && next > low && next < high {
                next
            } else {
                0.5 * (low + high)
            };
            if (next - u).abs() < 1e-13 || high - low < 1e-13 {
                return result;
            }
            u = next;
        }
        result
    }

    /// The full contact description at a converged solution.
    fn contact(&self, y: f64, roll: f64, u: f64) -> SideContact {
        let (s, c) = roll.sin_cos();
        let [z, dz, ddz] = self.wheel.profile.evaluate(u);
        let (dy, _) = self.wheel_point(u, z, s, c);
        let v = self.rail_coordinate(y + dy);
        let [_, rail_slope, rail_curv] = self.rail.profile.evaluate(v);
        SideContact {
            rolling_radius: self.wheel.tape_circle_radius - z,
            contact_angle: rail_slope.atan(),
            wheel_position: u,
            rail_position: v,
            wheel_curvature: self.wheel.profile.curvature(u, dz, ddz),
            rail_curvature: -rail_curv / (1.0 + rail_slope * rail_slope).powf(1.5),
        }
    }
}

fn mount_wheel(
    profile: &Profile,
    tape_circle_radius: f64,
    tape_circle_lateral: f64,
) -> Result<MountedWheel, GeometryError> {
    let curve = match profile.analytic() {
        Some(sections) => WheelCurve::Analytic {
            sections: sections.clone(),
            domain: sections
                .range_no_steeper_than(MAX_WHEEL_FLANK_SLOPE)
                .ok_or_else(|| {
                    GeometryError::Profile(format!(
                        "wheel {}: no part of the profile is flatter than 80°",
                        profile.name()
                    ))
                })?,
        },
        None => WheelCurve::Spline(
            CubicSpline::new(profile.y(), profile.z())
                .map_err(|e| GeometryError::Profile(format!("wheel {}: {e}", profile.name())))?,
        ),
    };
    let (low, high) = curve.domain();
    let nodes = ((high - low) / SEARCH_STEP).ceil() as usize;
    let fine_grid: Vec<[f64; 4]> = (0..=2 * nodes)
        .map(|i| {
            let u = low + (high - low) * i as f64 / (2 * nodes) as f64;
            let [z, dz, ddz] = curve.evaluate(u);
            [u, z, dz, curve.curvature(u, dz, ddz)]
        })
        .collect();
    let grid = fine_grid.iter().step_by(2).map(|n| (n[0], n[1])).collect();
    let refined = fine_grid
        .windows(3)
        .step_by(2)
        .map(|w| {
            w.iter()
                .any(|n| n[2].abs() > REFINED_WHEEL_SLOPE || n[3].abs() > REFINED_WHEEL_CURVATURE)
        })
        .collect();
    Ok(MountedWheel {
        profile: curve,
        grid,
        fine_grid,
        refined,
        tape_circle_radius,
        tape_circle_lateral,
    })
}

/// Slope |dz/dy| beyond which a rail flank is trimmed off the placed profile: tan 80°, above
/// the steepest wheel flank that can carry contact (S1002: 70°, EN 13715).
const MAX_RAIL_FLANK_SLOPE: f64 = 5.671_281_819_617_709;

/// An analytic wheel profile is mounted only where its outer ends are no steeper than this
/// slope (tan 80°, as the rail flanks): beyond it lies the flange back, facing away from the
/// rail, whose vertical tangent has no finite slope.
const MAX_WHEEL_FLANK_SLOPE: f64 = MAX_RAIL_FLANK_SLOPE;

/// Trimming keeps the rail at least this much below the gauge measuring depth, m.
const RAIL_TRIM_MARGIN: f64 = 1e-3;

/// Rotates a rail profile from the inclination of its file to that of the track (towards the
/// track centre), puts its top at `z = 0` and its gauge point at the local origin, keeping the
/// part that stays a function of the lateral coordinate around the top (the head; a vertical
/// web would fold over when rotated), without the nearly vertical flank next to a fold.
fn place_rail(profile: &Profile, setup: &ContactSetup) -> Result<PlacedRail, GeometryError> {
    let name = profile.name();
    let (s, c) = setup.rail_rotation().sin_cos();
    // Rotating by +angle tips the rail's vertical axis towards −y (the gauge side).
    let rotated: Vec<(f64, f64)> = profile
        .y()
        .iter()
        .zip(profile.z())
        .map(|(&y, &z)| (y * c - z * s, y * s + z * c))
        .collect();
    let top = rotated
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |best, (i, p)| {
            if p.1 > best.1 {
                (i, p.1)
            } else {
                best
            }
        })
        .0;
    let mut first = top;
    while first > 0 && rotated[first - 1].0 < rotated[first].0 {
        first -= 1;
    }
    let mut last = top;
    while last + 1 < rotated.len() && rotated[last + 1].0 > rotated[last].0 {
        last += 1;
    }
    // Where the rotation folds a flank over (the walk above stopped before the profile's
    // end), the flank next to the fold is nearly vertical: steeper than any wheel–rail contact
    // angle (the S1002 flange is 70°), and a spline z(y) through its nearly equal y values
    // overshoots. Trim it back to where it is no steeper than `MAX_RAIL_FLANK_SLOPE`, keeping
    // the rail `RAIL_TRIM_MARGIN` below the gauge measuring depth.
    let trim_below = rotated[top].1 - setup.gauge_measuring_depth - RAIL_TRIM_MARGIN;
    let too_steep =
        |a: (f64, f64), b: (f64, f64)| (b.1 - a.1).abs() > MAX_RAIL_FLANK_SLOPE * (b.0 - a.0).abs();
    if first > 0 {
        while first + 1 < top
            && rotated[first + 1].1 < trim_below
            && too_steep(rotated[first], rotated[first + 1])
        {
            first += 1;
        }
    }
    if last + 1 < rotated.len() {
        while last > top + 1
            && rotated[last - 1].1 < trim_below
            && too_steep(rotated[last - 1], rotated[last])
        {
            last -= 1;
        }
    }
    let head = &rotated[first..=last];
    let head_y: Vec<f64> = head.iter().map(|p| p.0).collect();
    let head_z: Vec<f64> = head.iter().map(|p| p.1).collect();
    let head_spline = CubicSpline::new(&head_y, &head_z)
        .map_err(|e| GeometryError::Profile(format!("rail {name}: {e}")))?;
    // The top: the highest point of the interpolated head, near the highest profile point.
    let top_in_head = top - first;
    let top_lateral = spline_maximum(
        &head_spline,
        head_y[top_in_head.saturating_sub(1)],
        head_y[(top_in_head + 1).min(head_y.len() - 1)],
    );
    let top_height = head_spline.value(top_lateral).max(rotated[top].1);
    let gauge_height = top_height - setup.gauge_measuring_depth;
    // The gauge point: walking from the top towards the gauge side, the first crossing of the
    // measuring depth, bracketed between profile points and refined on the spline.
    let gauge_lateral = (1..=top_in_head)
        .rev()
        .find(|&i| head_z[i - 1] <= gauge_height && head_z[i] >= gauge_height)
        .map(|i| spline_crossing(&head_spline, gauge_height, head_y[i - 1], head_y[i]))
        .ok_or_else(|| {
            GeometryError::Profile(format!(
                "rail {name}: the gauge side does not reach {:.1} mm below the rail top after rotating the profile by {:.5} rad (file inclination {:.5}, track inclination {:.5}); the profile must extend below the gauge measuring depth on the gauge side",
                setup.gauge_measuring_depth * 1e3,
                setup.rail_rotation(),
                setup.rail_profile_inclination,
                setup.rail_inclination
            ))
        })?;
    let y: Vec<f64> = head_y.iter().map(|v| v - gauge_lateral).collect();
    let z: Vec<f64> = head_z.iter().map(|v| v - top_height).collect();
    let spline = CubicSpline::new(&y, &z)
        .map_err(|e| GeometryError::Profile(format!("rail {name}: {e}")))?;
    Ok(PlacedRail {
        profile: spline,
        gauge_point_lateral: setup.track_gauge / 2.0,
    })
}

/// The abscissa of the largest value of `spline` on `[low, high]` (golden-section search; the
/// spline is unimodal there, between the neighbours of the highest profile point).
fn spline_maximum(spline: &CubicSpline, mut low: f64, mut high: f64) -> f64 {
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let a = high - ratio * (high - low);
        let b = low + ratio * (high - low);
        if spline.value(a) < spline.value(b) {
            low = a;
        } else {
            high = b;
        }
    }
    0.5 * (low + high)
}

/// The abscissa in `[low, high]` where `spline` crosses `level`, with `spline(low) <= level <=
/// spline(high)` (bisection).
fn spline_crossing(spline: &CubicSpline, level: f64, mut low: f64, mut high: f64) -> f64 {
    for _ in 0..60 {
        let middle = 0.5 * (low + high);
        if spline.value(middle) < level {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}
