//! The suspension as an assembly of linear spring and damper elements between attachment
//! points of the bodies (paper Fig. 1 items 1–7; Appendix A, Eqs. (A1)–(A14)).
//!
//! Every element acts along one axis of the track frame between two attachment points. Its
//! deflection is a linear function of the generalized coordinates (small-rotation kinematics)
//! plus a curve term, so its generalized forces are `Q = −(k·d + c·ḋ)·∂d/∂q`: the stiffness
//! matrix `k·Jᵀ·J` is symmetric and the damping matrix `c·Jᵀ·J` symmetric positive
//! semi-definite by construction (docs/paper-corrections.md C4, C5).
//!
//! # Kinematics
//! A point p = (p_x, p_y, p_z) of a body (relative to its centre of gravity) with the
//! displacements (y, z, φ, β, ψ) of the body moves by
//! `dx = β·p_z − ψ·p_y`, `dy = y + ψ·p_x − φ·p_z`, `dz = z + φ·p_y − β·p_x`.
//! Wheelsets have no pitch coordinate (their spin is prescribed); their roll φ_w and vertical
//! displacement z_w are coordinates here and come from the contact table in the model.
//!
//! # Curve geometry
//! Each body's coordinates are measured from the track at its own longitudinal position. An
//! element between a parent body A (a frame for the primary suspension, the car body for the
//! secondary) and a child body B centred ξ ahead of A is evaluated in A's track frame, where
//! B's track frame is displaced laterally by the versine `e_y = −∫₀^ξ (θ(s_A + u) − θ(s_A)) du`
//! (`−κξ²/2` on a circle of curvature κ), turned by `α = θ(s_A) − θ(s_B)` (`−κξ`; the paper's
//! `(−1)^i Φ_a`, `(−1)^i Φ_s` of (A2), (A6), (A14)) and rolled by the cant difference
//! `Δφ = φ_ra(s_B) − φ_ra(s_A)` (transitions only). A point p of B is then seen at
//! `dx += −α·p_y`, `dy += e_y + α·p_x − Δφ·p_z`, `dz += Δφ·p_y`. The paper omits the versine;
//! it is kept here (6.4 mm between car-body centre and bogie centres on the paper's curve).
//!
//! # Static preload
//! Displacements are measured from the static equilibrium on straight level track, where the
//! vertical springs carry the weights: each air spring `P_s = m_c·g/4`, each axle box
//! `P_p = (m_c/8 + m_t/4)·g`. The element forces computed here are the changes from that
//! state; the preloads enter only (a) the wheelset's vertical balance (the model adds
//! `−2·P_p` there) and (b) the geometric stiffness of the preloaded vertical elements: a
//! vertical force P whose attachment point moves sideways when its body rolls (or lengthwise
//! when it pitches) gives the body the moment `P·h·φ` (`P·h·β`) with h the height of the body's
//! centre of gravity above the point (the pendulum term −m·g·h of the roll and pitch
//! stiffness). It follows from the second-order vertical displacement `−p_z·(φ² + β²)/2` of
//! the point and is symmetric as well.
//!
//! # Series elements
//! The secondary lateral dampers (A13) and the yaw dampers (A14) are a spring in series with a
//! damper; the point between them has no mass and is a coordinate of its own (its
//! displacement is measured in the car body's track frame). Its velocity follows from the
//! balance of the two element forces on it ([`Suspension::series_rates`]).

use super::parameters::VehicleParameters;
use crate::track::{Track, TrackPoint, VehicleTrackPoints};

/// Number of generalized coordinates of the suspension.
pub const COORDINATE_COUNT: usize = 37;

/// Generalized coordinates (or their rates, or generalized forces) of the suspension.
pub type Coordinates = [f64; COORDINATE_COUNT];

/// Layout of the suspension coordinates: body by body.
///
/// Wheelset i (0–3): `wheelset(i) + {Y, Z, PHI, PSI}`; frame n (0, 1):
/// `frame(n) + {Y, Z, PHI, PSI, BETA}`; car body: `CARBODY + {Y, Z, PHI, PSI, BETA}`; then the
/// six series points in the order of the paper's Eq. (2).
pub mod coordinate {
    /// Offset of the lateral displacement y in a body's block.
    pub const Y: usize = 0;
    /// Offset of the vertical displacement z.
    pub const Z: usize = 1;
    /// Offset of the roll angle φ.
    pub const PHI: usize = 2;
    /// Offset of the yaw angle ψ.
    pub const PSI: usize = 3;
    /// Offset of the pitch angle β (frames and car body only).
    pub const BETA: usize = 4;
    /// First coordinate of wheelset `i` (0–3).
    pub const fn wheelset(i: usize) -> usize {
        4 * i
    }
    /// First coordinate of frame `n` (0, 1).
    pub const fn frame(n: usize) -> usize {
        16 + 5 * n
    }
    /// First coordinate of the car body.
    pub const CARBODY: usize = 26;
    /// Series point y_h of the lateral damper of frames 1, 2.
    pub const LATERAL_DAMPER: [usize; 2] = [31, 32];
    /// Series point y_sL of the left yaw damper of frames 1, 2.
    pub const YAW_DAMPER_LEFT: [usize; 2] = [33, 35];
    /// Series point y_sR of the right yaw damper of frames 1, 2.
    pub const YAW_DAMPER_RIGHT: [usize; 2] = [34, 36];
    /// First series point; the six occupy `SERIES..SERIES + 6` in the order of Eq. (2).
    pub const SERIES: usize = 31;
}

/// Number of body pairs with a curve offset: wheelset i in frame (i = 0–3), frame n in the car
/// body (4 + n).
pub const PAIR_COUNT: usize = 6;

/// Number of series points.
pub const SERIES_COUNT: usize = 6;

/// Number of elements: 24 primary (longitudinal, lateral, vertical at eight axle boxes), 12
/// secondary (at four air springs), 4 for the lateral dampers and 8 for the yaw dampers (a
/// spring and a damper each).
pub const ELEMENT_COUNT: usize = 48;

/// The track-frame offsets of a child body's track frame in its parent's, and their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PairOffsets {
    /// Versine e_y: lateral position of the child's track origin, m.
    pub lateral: f64,
    /// Yaw α of the child's track frame, rad.
    pub yaw: f64,
    /// Roll (cant difference) Δφ of the child's track frame, rad.
    pub roll: f64,
    /// de_y/dt, m/s.
    pub lateral_rate: f64,
    /// dα/dt, rad/s.
    pub yaw_rate: f64,
    /// dΔφ/dt, rad/s.
    pub roll_rate: f64,
}

/// Offsets of all body pairs: wheelsets 1–4 in their frames, frames 1, 2 in the car body.
pub type CurveOffsets = [PairOffsets; PAIR_COUNT];

/// The curve offsets of every pair for the car body at arc length `s` (m) moving at `speed`
/// (m/s), with the track quantities `points` at the bodies (from
/// [`Track::vehicle_points`] with the same `s`, `speed`, `secondary_half_length` l_c and
/// `primary_half_length` l_t).
///
/// The versine is integrated by Simpson's rule over the heading, exact for circles and for
/// clothoids (heading quadratic in s); the yaw is the exact heading difference.
#[inline(always)]
pub fn curve_offsets(
    track: &Track,
    s: f64,
    speed: f64,
    points: &VehicleTrackPoints,
    secondary_half_length: f64,
    primary_half_length: f64,
) -> CurveOffsets {
    let pair =
        |parent_position: f64, offset: f64, yaw: f64, parent: &TrackPoint, child: &TrackPoint| {
            let heading_parent = track.heading(parent_position);
            let heading_middle = track.heading(parent_position + 0.5 * offset);
            // θ_B − θ_A = −α.
            let lateral = -offset / 6.0 * (4.0 * (heading_middle - heading_parent) - yaw);
            PairOffsets {
                lateral,
                yaw,
                roll: child.cant - parent.cant,
                lateral_rate: speed * (yaw + parent.curvature * offset),
                yaw_rate: speed * (parent.curvature - child.curvature),
                roll_rate: child.cant_rate - parent.cant_rate,
            }
        };
    let frame_positions = [s + secondary_half_length, s - secondary_half_length];
    let mut offsets = [PairOffsets::default(); PAIR_COUNT];
    for (i, offset) in offsets.iter_mut().take(4).enumerate() {
        let frame = i / 2;
        let ahead = if i % 2 == 0 {
            primary_half_length
        } else {
            -primary_half_length
        };
        *offset = pair(
            frame_positions[frame],
            ahead,
            points.wheelset_yaw_offsets[i],
            &points.frames[frame],
            &points.wheelsets[i],
        );
    }
    for frame in 0..2 {
        let ahead = if frame == 0 {
            secondary_half_length
        } else {
            -secondary_half_length
        };
        offsets[4 + frame] = pair(
            s,
            ahead,
            points.frame_yaw_offsets[frame],
            &points.car_body,
            &points.frames[frame],
        );
    }
    offsets
}

/// Axis of an element in the track frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Axis {
    Longitudinal,
    Lateral,
    Vertical,
}

/// What an element end is attached to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    Wheelset(usize),
    Frame(usize),
    CarBody,
    /// A series point: the suspension coordinate with this index.
    Series(usize),
}

/// One end of an element: a point of a body (relative to its centre of gravity), and the
/// pair whose curve offsets apply if the body is the child of the element's pair.
#[derive(Debug, Clone, Copy)]
struct End {
    body: Part,
    point: [f64; 3],
    child_of_pair: Option<usize>,
}

impl End {
    fn on(body: Part, point: [f64; 3]) -> Self {
        Self {
            body,
            point,
            child_of_pair: None,
        }
    }

    fn child(body: Part, point: [f64; 3], pair: usize) -> Self {
        Self {
            body,
            point,
            child_of_pair: Some(pair),
        }
    }

    fn series(coordinate: usize) -> Self {
        Self::on(Part::Series(coordinate), [0.0; 3])
    }
}

/// Largest number of coordinates one element depends on.
const MAX_TERMS: usize = 6;

/// A linear spring–damper element: deflection `d = Σ coefficient·q + curve·offsets(pair)`.
#[derive(Debug, Clone, PartialEq)]
struct Element {
    stiffness: f64,
    damping: f64,
    index: [usize; MAX_TERMS],
    coefficient: [f64; MAX_TERMS],
    terms: usize,
    pair: usize,
    /// Coefficients of the pair's (lateral, yaw, roll) offsets.
    curve: [f64; 3],
}

impl Element {
    fn new(stiffness: f64, damping: f64, axis: Axis, from: End, to: End) -> Self {
        let mut element = Self {
            stiffness,
            damping,
            index: [0; MAX_TERMS],
            coefficient: [0.0; MAX_TERMS],
            terms: 0,
            pair: 0,
            curve: [0.0; 3],
        };
        element.add_end(&from, -1.0, axis);
        element.add_end(&to, 1.0, axis);
        element
    }

    fn add_term(&mut self, index: usize, coefficient: f64) {
        if coefficient != 0.0 {
            self.index[self.terms] = index;
            self.coefficient[self.terms] = coefficient;
            self.terms += 1;
        }
    }

    fn add_end(&mut self, end: &End, sign: f64, axis: Axis) {
        let [px, py, pz] = end.point;
        use coordinate::{BETA, PHI, PSI, Y, Z};
        let (base, has_pitch) = match end.body {
            Part::Wheelset(i) => (coordinate::wheelset(i), false),
            Part::Frame(n) => (coordinate::frame(n), true),
            Part::CarBody => (coordinate::CARBODY, true),
            Part::Series(index) => {
                self.add_term(index, sign);
                return;
            }
        };
        match axis {
            Axis::Longitudinal => {
                if has_pitch {
                    self.add_term(base + BETA, sign * pz);
                }
                self.add_term(base + PSI, -sign * py);
            }
            Axis::Lateral => {
                self.add_term(base + Y, sign);
                self.add_term(base + PSI, sign * px);
                self.add_term(base + PHI, -sign * pz);
            }
            Axis::Vertical => {
                self.add_term(base + Z, sign);
                self.add_term(base + PHI, sign * py);
                if has_pitch {
                    self.add_term(base + BETA, -sign * px);
                }
            }
        }
        if let Some(pair) = end.child_of_pair {
            self.pair = pair;
            self.curve = match axis {
                Axis::Longitudinal => [0.0, -sign * py, 0.0],
                Axis::Lateral => [sign, sign * px, -sign * pz],
                Axis::Vertical => [0.0, 0.0, sign * py],
            };
        }
    }

    /// Deflection and its rate.
    #[inline]
    fn deflection(
        &self,
        positions: &Coordinates,
        velocities: &Coordinates,
        curve: &CurveOffsets,
    ) -> (f64, f64) {
        let offsets = &curve[self.pair];
        let mut deflection = self.curve[0] * offsets.lateral
            + self.curve[1] * offsets.yaw
            + self.curve[2] * offsets.roll;
        let mut rate = self.curve[0] * offsets.lateral_rate
            + self.curve[1] * offsets.yaw_rate
            + self.curve[2] * offsets.roll_rate;
        for term in 0..self.terms {
            let index = self.index[term];
            deflection += self.coefficient[term] * positions[index];
            rate += self.coefficient[term] * velocities[index];
        }
        (deflection, rate)
    }
}

/// Number of body coordinates (wheelsets, frames, car body): those before the series points.
const BODY_COORDINATE_COUNT: usize = coordinate::SERIES;

/// Curve-offset inputs per pair of [`MasslessSeriesMap`]: the six fields of [`PairOffsets`].
const OFFSET_FIELDS: usize = 6;

/// Inputs of [`MasslessSeriesMap`]: all positions, the body velocities, the curve offsets.
const MAP_INPUT_COUNT: usize =
    COORDINATE_COUNT + BODY_COORDINATE_COUNT + OFFSET_FIELDS * PAIR_COUNT;

/// Index of the first curve-offset input of [`MasslessSeriesMap`].
const OFFSET_START: usize = COORDINATE_COUNT + BODY_COORDINATE_COUNT;

/// Outputs of [`MasslessSeriesMap`]: the body forces, then the series rates.
const MAP_OUTPUT_COUNT: usize = BODY_COORDINATE_COUNT + SERIES_COUNT;

/// The suspension forces on the bodies and the massless series rates as one sparse linear map
/// `outputs = M · (q, q̇_bodies, curve offsets)`.
///
/// Every element force is linear in the coordinates, their rates and the curve offsets, and so
/// is the rate of a massless series point (the balance of a spring and a damper), so the whole
/// suspension is a constant matrix. It is compiled once from the elements by evaluating them
/// at unit inputs ([`Suspension::generalized_forces`] and [`Suspension::series_rates`], which
/// stay the definition), keeping the entries that are not exactly zero. Left and right
/// elements cancel in many couplings (e.g. vertical springs in z–φ), so the map has about 320
/// entries where the element-by-element evaluation needs about 600 multiplications. The map
/// differs from the element evaluation only by the order of the floating-point operations.
#[derive(Debug, Clone, PartialEq, Default)]
struct MasslessSeriesMap {
    /// Entries of output row r: `entries[row_start[r]..row_start[r + 1]]`.
    row_start: Vec<usize>,
    /// The non-zero entries, row by row.
    entries: Vec<MapEntry>,
}

/// One non-zero entry of [`MasslessSeriesMap`].
#[derive(Debug, Clone, Copy, PartialEq)]
struct MapEntry {
    value: f64,
    /// Input index, below [`MAP_INPUT_COUNT`].
    column: u8,
}

/// Length of the input vector of [`MasslessSeriesMap::apply`]: the power of two at or above
/// [`MAP_INPUT_COUNT`], so that a column taken modulo it (a bit mask) indexes the vector
/// without a bounds check; every column is below [`MAP_INPUT_COUNT`], so the modulo never
/// changes it.
const PADDED_INPUT_COUNT: usize = MAP_INPUT_COUNT.next_power_of_two();
// Every column fits a `u8`.
const _: () = assert!(MAP_INPUT_COUNT <= 1 << u8::BITS);

/// The input vector of the suspension's compiled map
/// ([`Suspension::forces_with_massless_series`]): every
/// position, the body velocities and the curve offsets, in that order. The equations of
/// motion write the coordinates straight into it (no intermediate arrays to copy).
#[derive(Debug, Clone, PartialEq)]
pub struct SuspensionInputs([f64; PADDED_INPUT_COUNT]);

impl SuspensionInputs {
    /// All inputs zero.
    #[inline]
    pub fn zero() -> Self {
        Self([0.0; PADDED_INPUT_COUNT])
    }

    /// The inputs of the positions `positions`, the velocities `velocities` (their series
    /// entries are not inputs) and the curve offsets `curve`.
    pub fn of(positions: &Coordinates, velocities: &Coordinates, curve: &CurveOffsets) -> Self {
        let mut inputs = Self::zero();
        inputs.positions_mut().copy_from_slice(positions);
        inputs
            .body_velocities_mut()
            .copy_from_slice(&velocities[..BODY_COORDINATE_COUNT]);
        inputs.set_curve(curve);
        inputs
    }

    /// The generalised coordinates q (the suspension's order, [`coordinate`]).
    #[inline]
    pub fn positions_mut(&mut self) -> &mut [f64] {
        &mut self.0[..COORDINATE_COUNT]
    }

    /// The rates q̇ of the body coordinates (those before [`coordinate::SERIES`]).
    #[inline]
    pub fn body_velocities_mut(&mut self) -> &mut [f64] {
        &mut self.0[COORDINATE_COUNT..COORDINATE_COUNT + BODY_COORDINATE_COUNT]
    }

    /// The curve offsets of the connected pairs.
    #[inline]
    pub fn set_curve(&mut self, curve: &CurveOffsets) {
        let offsets = &mut self.0[OFFSET_START..MAP_INPUT_COUNT];
        for (fields, pair) in offsets.chunks_exact_mut(OFFSET_FIELDS).zip(curve) {
            fields.copy_from_slice(&[
                pair.lateral,
                pair.yaw,
                pair.roll,
                pair.lateral_rate,
                pair.yaw_rate,
                pair.roll_rate,
            ]);
        }
    }
}

impl MasslessSeriesMap {
    /// The curve offsets of the unit input `column` (counted from the first offset input).
    fn unit_offsets(column: usize) -> CurveOffsets {
        let mut curve = [PairOffsets::default(); PAIR_COUNT];
        let pair = &mut curve[column / OFFSET_FIELDS];
        let field = match column % OFFSET_FIELDS {
            0 => &mut pair.lateral,
            1 => &mut pair.yaw,
            2 => &mut pair.roll,
            3 => &mut pair.lateral_rate,
            4 => &mut pair.yaw_rate,
            _ => &mut pair.roll_rate,
        };
        *field = 1.0;
        curve
    }

    /// Compiles the map of `suspension` column by column from unit inputs.
    fn compile(suspension: &Suspension) -> Self {
        let zero = [0.0; COORDINATE_COUNT];
        let no_curve = [PairOffsets::default(); PAIR_COUNT];
        let unit = |index: usize| {
            let mut q = zero;
            q[index] = 1.0;
            q
        };
        let mut matrix = vec![[0.0; MAP_INPUT_COUNT]; MAP_OUTPUT_COUNT];
        for column in 0..MAP_INPUT_COUNT {
            let response = if column < COORDINATE_COUNT {
                suspension.massless_response(&unit(column), &zero, &no_curve)
            } else if column < COORDINATE_COUNT + BODY_COORDINATE_COUNT {
                suspension.massless_response(&zero, &unit(column - COORDINATE_COUNT), &no_curve)
            } else {
                let offset = column - COORDINATE_COUNT - BODY_COORDINATE_COUNT;
                suspension.massless_response(&zero, &zero, &Self::unit_offsets(offset))
            };
            for (row, value) in matrix.iter_mut().zip(response) {
                row[column] = value;
            }
        }
        let mut map = Self {
            row_start: vec![0],
            ..Self::default()
        };
        for row in &matrix {
            for (column, &value) in (0..=u8::MAX).zip(row) {
                if value != 0.0 {
                    map.entries.push(MapEntry { value, column });
                }
            }
            map.row_start.push(map.entries.len());
        }
        map
    }

    /// The map with the curve-offset columns folded into one: the response to the constant
    /// offsets `curve` becomes the column of input [`OFFSET_START`] (held at 1); the other
    /// offset inputs are no longer read.
    fn fold_curve(&self, curve: &CurveOffsets) -> Self {
        let mut offsets = SuspensionInputs::zero();
        offsets.set_curve(curve);
        let mut folded = Self {
            row_start: vec![0],
            ..Self::default()
        };
        for range in self.row_start.windows(2) {
            let mut bias = 0.0;
            for entry in &self.entries[range[0]..range[1]] {
                let column = usize::from(entry.column);
                if column < OFFSET_START {
                    folded.entries.push(*entry);
                } else {
                    bias += entry.value * offsets.0[column];
                }
            }
            if bias != 0.0 {
                folded.entries.push(MapEntry {
                    value: bias,
                    column: OFFSET_START as u8,
                });
            }
            folded.row_start.push(folded.entries.len());
        }
        folded
    }

    /// The outputs at `inputs`.
    #[inline(always)]
    fn apply(&self, inputs: &[f64; PADDED_INPUT_COUNT]) -> [f64; MAP_OUTPUT_COUNT] {
        let mut outputs = [0.0; MAP_OUTPUT_COUNT];
        let term =
            |entry: &MapEntry| entry.value * inputs[usize::from(entry.column) % PADDED_INPUT_COUNT];
        for (output, range) in outputs.iter_mut().zip(self.row_start.windows(2)) {
            // Two partial sums: half the loop overhead and two independent addition chains.
            let entries = self.entries[range[0]..range[1]].chunks_exact(2);
            let last = entries.remainder().first().map_or(0.0, term);
            let (even, odd) = entries.fold((0.0, 0.0), |(even, odd), pair| {
                (even + term(&pair[0]), odd + term(&pair[1]))
            });
            *output = (even + odd) + last;
        }
        outputs
    }
}

/// The suspension's compiled map on a track that is the same everywhere (straight or
/// circular), with its constant curve offsets folded into a bias (see
/// [`Suspension::fold_uniform_curve`]).
#[derive(Debug, Clone, PartialEq)]
pub struct UniformCurveMap(MasslessSeriesMap);

/// The curve offsets on a track that is the same everywhere (straight or circular), from those
/// `evaluated` at any arc length and speed: their rates set to zero. On a circle of curvature
/// κ the yaw α of a pair l apart is −κ·l, so the versine's rate V·(α + κ·l) vanishes, and so
/// do the yaw rate V·(κ_parent − κ_child) and the cant rates; what `curve_offsets` computes
/// for them is the round-off of those differences (about 1e-19 at unit speed).
pub fn uniform_curve_offsets(evaluated: &CurveOffsets) -> CurveOffsets {
    evaluated.map(|pair| PairOffsets {
        lateral_rate: 0.0,
        yaw_rate: 0.0,
        roll_rate: 0.0,
        ..pair
    })
}

/// The assembled suspension of the vehicle (primary, secondary, lateral and yaw dampers).
#[derive(Debug, Clone, PartialEq)]
pub struct Suspension {
    elements: Vec<Element>,
    /// For each series point, the two elements attached to it and the point's coefficient in
    /// their deflections.
    series: [[(usize, f64); 2]; SERIES_COUNT],
    /// Geometric stiffness of the vertical preloads, a diagonal: `Q_j += geometric_j·q_j`.
    geometric: Coordinates,
    primary_static_load: f64,
    secondary_static_load: f64,
    /// The forces with massless series points as a compiled linear map.
    massless: MasslessSeriesMap,
}

impl Suspension {
    /// Assembles the elements of Fig. 1 from the parameters (which the caller has validated:
    /// the series dampings must be > 0).
    ///
    /// Attachment points (x forward, y left, z up, from the body's centre of gravity):
    /// - primary (per axle box, sides σ = ±1): wheelset (0, σ·d_zx, 0) at axle height, frame
    ///   (±l_t, σ·d_zx, −h_tz); longitudinal k_px, lateral k_py, vertical k_pz ∥ c_pz;
    /// - secondary (per air spring): frame (0, σ·d_kh, h_tk), car body (±l_c, σ·d_kh, −h_ck);
    ///   longitudinal k_tx1, lateral k_ty1, vertical k_tz1 ∥ c_tz;
    /// - lateral damper (per bogie): frame (0, 0, h_th) –k_ty2– series point –c_ty2– car body
    ///   (±l_c, 0, −h_ch);
    /// - yaw damper (per side of each bogie, longitudinal): frame (0, σ·d_sx, h_ts) –k_sx–
    ///   series point –c_sx– car body (±l_c, σ·d_sx, −h_cs).
    pub fn new(parameters: &VehicleParameters) -> Self {
        let primary = &parameters.primary;
        let secondary = &parameters.secondary;
        let lateral_damper = &secondary.lateral_damper;
        let yaw_damper = &secondary.yaw_damper;
        let gravity = parameters.gravity;
        let car_body_weight = parameters.car_body.mass * gravity;
        let frame_weight = parameters.bogie_frame.mass * gravity;
        let secondary_static_load = car_body_weight / 4.0;
        let primary_static_load = (frame_weight + 2.0 * secondary_static_load) / 4.0;

        let mut elements = Vec::new();
        let mut geometric = [0.0; COORDINATE_COUNT];
        // A vertical preload P between a lower and an upper attachment (see the module docs).
        let mut preload = |lower: &End, upper: &End, load: f64| {
            for (end, sign) in [(lower, 1.0), (upper, -1.0)] {
                let base = match end.body {
                    Part::Frame(n) => coordinate::frame(n),
                    Part::CarBody => coordinate::CARBODY,
                    Part::Wheelset(_) | Part::Series(_) => continue,
                };
                let stiffness = sign * load * end.point[2];
                geometric[base + coordinate::PHI] += stiffness;
                geometric[base + coordinate::BETA] += stiffness;
            }
        };
        let sides = [1.0, -1.0];
        for wheelset in 0..4 {
            let frame = Part::Frame(wheelset / 2);
            let ahead = if wheelset % 2 == 0 {
                primary.half_wheelbase
            } else {
                -primary.half_wheelbase
            };
            for side in sides {
                let lateral = side * primary.half_width;
                let on_wheelset =
                    End::child(Part::Wheelset(wheelset), [0.0, lateral, 0.0], wheelset);
                let on_frame = End::on(frame, [ahead, lateral, -primary.distance_below_frame_cg]);
                for (axis, stiffness, damping) in [
                    (Axis::Longitudinal, primary.longitudinal_stiffness, 0.0),
                    (Axis::Lateral, primary.lateral_stiffness, 0.0),
                    (
                        Axis::Vertical,
                        primary.vertical_stiffness,
                        primary.vertical_damping,
                    ),
                ] {
                    elements.push(Element::new(
                        stiffness,
                        damping,
                        axis,
                        on_frame,
                        on_wheelset,
                    ));
                }
                preload(&on_wheelset, &on_frame, primary_static_load);
            }
        }
        let mut series = [[(0, 0.0); 2]; SERIES_COUNT];
        for frame in 0..2 {
            let pair = 4 + frame;
            let ahead = if frame == 0 {
                secondary.half_bogie_distance
            } else {
                -secondary.half_bogie_distance
            };
            for side in sides {
                let lateral = side * secondary.half_width;
                let on_frame = End::child(
                    Part::Frame(frame),
                    [0.0, lateral, secondary.height_above_frame_cg],
                    pair,
                );
                let on_body = End::on(
                    Part::CarBody,
                    [ahead, lateral, -secondary.distance_below_car_body_cg],
                );
                for (axis, stiffness, damping) in [
                    (Axis::Longitudinal, secondary.longitudinal_stiffness, 0.0),
                    (
                        Axis::Lateral,
                        secondary.lateral_stiffness,
                        secondary.lateral_damping,
                    ),
                    (
                        Axis::Vertical,
                        secondary.vertical_stiffness,
                        secondary.vertical_damping,
                    ),
                ] {
                    elements.push(Element::new(stiffness, damping, axis, on_body, on_frame));
                }
                preload(&on_frame, &on_body, secondary_static_load);
            }
            let mut series_pair = |point: usize, axis, k, c, frame_point, body_point| {
                let slot = point - coordinate::SERIES;
                series[slot][0] = (elements.len(), 1.0);
                elements.push(Element::new(
                    k,
                    0.0,
                    axis,
                    End::child(Part::Frame(frame), frame_point, pair),
                    End::series(point),
                ));
                series[slot][1] = (elements.len(), -1.0);
                elements.push(Element::new(
                    0.0,
                    c,
                    axis,
                    End::series(point),
                    End::on(Part::CarBody, body_point),
                ));
            };
            series_pair(
                coordinate::LATERAL_DAMPER[frame],
                Axis::Lateral,
                lateral_damper.series_stiffness,
                lateral_damper.damping,
                [0.0, 0.0, lateral_damper.height_above_frame_cg],
                [ahead, 0.0, -lateral_damper.distance_below_car_body_cg],
            );
            for (point, side) in [
                (coordinate::YAW_DAMPER_LEFT[frame], 1.0),
                (coordinate::YAW_DAMPER_RIGHT[frame], -1.0),
            ] {
                let lateral = side * yaw_damper.half_width;
                series_pair(
                    point,
                    Axis::Longitudinal,
                    yaw_damper.series_stiffness,
                    yaw_damper.damping,
                    [0.0, lateral, yaw_damper.height_above_frame_cg],
                    [ahead, lateral, -yaw_damper.distance_below_car_body_cg],
                );
            }
        }
        let mut suspension = Self {
            elements,
            series,
            geometric,
            primary_static_load,
            secondary_static_load,
            massless: MasslessSeriesMap::default(),
        };
        suspension.massless = MasslessSeriesMap::compile(&suspension);
        suspension
    }

    /// Static load of one primary vertical spring (axle box), P_p = (m_c/8 + m_t/4)·g, N.
    pub fn primary_static_load(&self) -> f64 {
        self.primary_static_load
    }

    /// Static load of one secondary vertical spring (air spring), P_s = m_c·g/4, N.
    pub fn secondary_static_load(&self) -> f64 {
        self.secondary_static_load
    }

    /// Generalized forces of all elements on every coordinate (the changes from the static
    /// preloads plus the geometric stiffness of the preloads), for the coordinates
    /// `positions`, their rates `velocities` (series points included, as independent rates)
    /// and the curve offsets `curve`. On a series point the result is the net force on it,
    /// zero when its rate is the one of [`Suspension::series_rates`].
    pub fn generalized_forces(
        &self,
        positions: &Coordinates,
        velocities: &Coordinates,
        curve: &CurveOffsets,
        forces: &mut Coordinates,
    ) {
        for ((force, &stiffness), &position) in
            forces.iter_mut().zip(&self.geometric).zip(positions)
        {
            *force = stiffness * position;
        }
        for element in &self.elements {
            let (deflection, rate) = element.deflection(positions, velocities, curve);
            let force = element.stiffness * deflection + element.damping * rate;
            for term in 0..element.terms {
                forces[element.index[term]] -= force * element.coefficient[term];
            }
        }
    }

    /// Generalized forces with the series points moving at their massless rates (the rates of
    /// [`Suspension::series_rates`], written to `series_rates`) at the coordinates, body
    /// velocities and curve offsets `inputs`: the equations of motion's suspension forces.
    /// The series entries of `forces` are set to zero (the net force on a massless point).
    ///
    /// Evaluated as one sparse linear map compiled from the elements at construction (see
    /// `MasslessSeriesMap`): about 320 multiplications instead of about 600 in a pass over
    /// every element.
    #[inline(always)]
    pub fn forces_with_massless_series(
        &self,
        inputs: &SuspensionInputs,
        forces: &mut Coordinates,
        series_rates: &mut [f64; SERIES_COUNT],
    ) {
        Self::write_outputs(&self.massless.apply(&inputs.0), forces, series_rates);
    }

    /// The map of [`Suspension::forces_with_massless_series`] on a track that is the same
    /// everywhere, whose curve offsets are the constant `curve` (see [`uniform_curve_offsets`]):
    /// their response is folded into one bias term, so that the offsets need not be evaluated
    /// or multiplied at every right-hand side (issue 18).
    pub fn fold_uniform_curve(&self, curve: &CurveOffsets) -> UniformCurveMap {
        UniformCurveMap(self.massless.fold_curve(curve))
    }

    /// [`Suspension::forces_with_massless_series`] with the constant curve offsets folded into
    /// `map`; the offset inputs of `inputs` are overwritten. The same forces as with the
    /// offsets set, but for the order of the floating-point operations.
    #[inline(always)]
    pub fn forces_on_uniform_curve(
        map: &UniformCurveMap,
        inputs: &mut SuspensionInputs,
        forces: &mut Coordinates,
        series_rates: &mut [f64; SERIES_COUNT],
    ) {
        inputs.0[OFFSET_START] = 1.0;
        Self::write_outputs(&map.0.apply(&inputs.0), forces, series_rates);
    }

    /// The map's `outputs` into the body forces (the series entries set to zero, the net force
    /// on a massless point) and the series rates.
    #[inline(always)]
    fn write_outputs(
        outputs: &[f64; MAP_OUTPUT_COUNT],
        forces: &mut Coordinates,
        series_rates: &mut [f64; SERIES_COUNT],
    ) {
        forces[..BODY_COORDINATE_COUNT].copy_from_slice(&outputs[..BODY_COORDINATE_COUNT]);
        forces[BODY_COORDINATE_COUNT..].fill(0.0);
        series_rates.copy_from_slice(&outputs[BODY_COORDINATE_COUNT..]);
    }

    /// The body forces and series rates of [`Suspension::forces_with_massless_series`]
    /// evaluated element by element (the definition the compiled map is built from).
    fn massless_response(
        &self,
        positions: &Coordinates,
        velocities: &Coordinates,
        curve: &CurveOffsets,
    ) -> [f64; MAP_OUTPUT_COUNT] {
        let mut rates = [0.0; SERIES_COUNT];
        self.series_rates(positions, velocities, curve, &mut rates);
        let mut full_velocities = *velocities;
        full_velocities[coordinate::SERIES..].copy_from_slice(&rates);
        let mut forces = [0.0; COORDINATE_COUNT];
        self.generalized_forces(positions, &full_velocities, curve, &mut forces);
        let mut outputs = [0.0; MAP_OUTPUT_COUNT];
        outputs[..BODY_COORDINATE_COUNT].copy_from_slice(&forces[..BODY_COORDINATE_COUNT]);
        outputs[BODY_COORDINATE_COUNT..].copy_from_slice(&rates);
        outputs
    }

    /// Rates of the six massless series points (paper (A13), (A14)) that make the net force on
    /// each vanish: the force of the series spring equals the force of the damper. The series
    /// entries of `velocities` are ignored.
    pub fn series_rates(
        &self,
        positions: &Coordinates,
        velocities: &Coordinates,
        curve: &CurveOffsets,
        rates: &mut [f64; SERIES_COUNT],
    ) {
        for (slot, rate) in rates.iter_mut().enumerate() {
            let point = coordinate::SERIES + slot;
            let mut force = 0.0;
            let mut damping = 0.0;
            for &(element_index, coefficient) in &self.series[slot] {
                let element = &self.elements[element_index];
                let (deflection, deflection_rate) =
                    element.deflection(positions, velocities, curve);
                let own_rate = coefficient * velocities[point];
                force -= (element.stiffness * deflection
                    + element.damping * (deflection_rate - own_rate))
                    * coefficient;
                damping += element.damping * coefficient * coefficient;
            }
            *rate = force / damping;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(index: usize) -> Coordinates {
        let mut q = [0.0; COORDINATE_COUNT];
        q[index] = 1.0;
        q
    }

    /// Stiffness matrix K = −∂Q/∂q (exact: the forces are linear).
    fn stiffness(suspension: &Suspension) -> Vec<Coordinates> {
        let zero = [0.0; COORDINATE_COUNT];
        let curve = [PairOffsets::default(); PAIR_COUNT];
        (0..COORDINATE_COUNT)
            .map(|j| {
                let mut q = [0.0; COORDINATE_COUNT];
                suspension.generalized_forces(&unit(j), &zero, &curve, &mut q);
                q.map(|value| -value)
            })
            .collect()
    }

    #[test]
    fn frame_lateral_and_roll_stiffness_match_the_paper_where_it_is_right() {
        let parameters = VehicleParameters::default();
        let suspension = Suspension::new(&parameters);
        let k = stiffness(&suspension);
        let p = &parameters.primary;
        let s = &parameters.secondary;
        let frame = coordinate::frame(0);
        let y = frame + coordinate::Y;
        let phi = frame + coordinate::PHI;
        // (A3): 4 k_py + 2 k_ty1 + k_ty2 on y_t.
        let expected_yy = 4.0 * p.lateral_stiffness
            + 2.0 * s.lateral_stiffness
            + s.lateral_damper.series_stiffness;
        assert!((k[y][y] - expected_yy).abs() < 1e-6 * expected_yy);
        // (A3): y_t–φ_t coupling 4 k_py h_tz − 2 k_ty1 h_tk − k_ty2 h_th.
        let expected_yphi = 4.0 * p.lateral_stiffness * p.distance_below_frame_cg
            - 2.0 * s.lateral_stiffness * s.height_above_frame_cg
            - s.lateral_damper.series_stiffness * s.lateral_damper.height_above_frame_cg;
        assert!((k[y][phi] - expected_yphi).abs() < 1e-6 * expected_yy);
        assert_eq!(k[y][phi], k[phi][y]);
        // Roll: positive lateral-spring terms (paper-corrections C4: (A5) printed −4 k_py h_tz²),
        // minus the geometric terms of the vertical preloads.
        let h_tz = p.distance_below_frame_cg;
        let h_tk = s.height_above_frame_cg;
        let h_th = s.lateral_damper.height_above_frame_cg;
        let springs = 4.0 * p.lateral_stiffness * h_tz * h_tz
            + 4.0 * p.vertical_stiffness * p.half_width * p.half_width
            + 2.0 * s.lateral_stiffness * h_tk * h_tk
            + 2.0 * s.vertical_stiffness * s.half_width * s.half_width
            + s.lateral_damper.series_stiffness * h_th * h_th;
        let geometric = 4.0 * suspension.primary_static_load() * h_tz
            + 2.0 * suspension.secondary_static_load() * h_tk;
        assert!((k[phi][phi] - (springs - geometric)).abs() < 1e-6 * springs);
    }

    #[test]
    fn series_rates_balance_the_series_points() {
        let parameters = VehicleParameters::default();
        let suspension = Suspension::new(&parameters);
        let mut positions = [0.0; COORDINATE_COUNT];
        let mut velocities = [0.0; COORDINATE_COUNT];
        for j in 0..COORDINATE_COUNT {
            positions[j] = 1e-3 * ((j * 7 % 11) as f64 - 5.0);
            velocities[j] = 1e-2 * ((j * 5 % 13) as f64 - 6.0);
        }
        let curve = [PairOffsets {
            lateral: -6e-3,
            yaw: 1e-3,
            roll: 1e-4,
            lateral_rate: 0.0,
            yaw_rate: 1e-3,
            roll_rate: 1e-4,
        }; PAIR_COUNT];
        let mut rates = [0.0; SERIES_COUNT];
        suspension.series_rates(&positions, &velocities, &curve, &mut rates);
        velocities[coordinate::SERIES..].copy_from_slice(&rates);
        let mut forces = [0.0; COORDINATE_COUNT];
        suspension.generalized_forces(&positions, &velocities, &curve, &mut forces);
        for force in &forces[coordinate::SERIES..] {
            assert!(force.abs() < 1e-6, "{force}");
        }
        let mut fused = [0.0; COORDINATE_COUNT];
        let mut fused_rates = [0.0; SERIES_COUNT];
        suspension.forces_with_massless_series(
            &SuspensionInputs::of(&positions, &velocities, &curve),
            &mut fused,
            &mut fused_rates,
        );
        for (a, b) in fused_rates.iter().zip(&rates) {
            assert!((a - b).abs() <= 1e-12 * (b.abs() + 1.0), "{a} vs {b}");
        }
        for (a, b) in fused.iter().zip(&forces) {
            assert!((a - b).abs() <= 1e-9 * (b.abs() + 1.0), "{a} vs {b}");
        }
        assert_eq!(suspension.elements.len(), ELEMENT_COUNT);
    }

    /// On a circular curve (the paper's, R = 6000 m, h = 0.06 m) the curve offsets are the same
    /// at every arc length and speed, their rates zero to round-off, and the map with them
    /// folded in gives the forces and series rates of the map with the offsets set, to
    /// round-off, at speeds from 0 to 120 m/s and arc lengths up to 10 km.
    #[test]
    fn the_folded_uniform_curve_gives_the_forces_of_its_offsets() {
        let parameters = VehicleParameters::default();
        let suspension = Suspension::new(&parameters);
        let track = Track::Circular(crate::track::CurveGeometry::new(6000.0, 0.06).unwrap());
        let (lc, lt) = (
            parameters.secondary.half_bogie_distance,
            parameters.primary.half_wheelbase,
        );
        let offsets = |s: f64, speed: f64| {
            let points = track.vehicle_points(s, speed, 0.0, lc, lt);
            curve_offsets(&track, s, speed, &points, lc, lt)
        };
        let constant = uniform_curve_offsets(&offsets(0.0, 1.0));
        // The paper's curve: versines of about 0.05 and 6 mm.
        assert!(constant[0].lateral.abs() > 1e-5 && constant[4].lateral.abs() > 1e-3);
        let map = suspension.fold_uniform_curve(&constant);
        let mut positions = [0.0; COORDINATE_COUNT];
        let mut velocities = [0.0; COORDINATE_COUNT];
        for j in 0..COORDINATE_COUNT {
            positions[j] = 1e-3 * ((j * 7 % 11) as f64 - 5.0);
            velocities[j] = 1e-2 * ((j * 5 % 13) as f64 - 6.0);
        }
        for (s, speed) in [(0.0, 0.0), (123.4, 37.5), (10_000.0, 120.0)] {
            let curve = offsets(s, speed);
            for (pair, fixed) in curve.iter().zip(&constant) {
                let values = [
                    (pair.lateral, fixed.lateral),
                    (pair.yaw, fixed.yaw),
                    (pair.roll, fixed.roll),
                    (pair.lateral_rate, 0.0),
                    (pair.yaw_rate, 0.0),
                    (pair.roll_rate, 0.0),
                ];
                // The evaluation's round-off grows with the heading s·κ (1.8e-14 m/s at 10 km
                // and 120 m/s); the folded offsets do not depend on s.
                for (value, folded) in values {
                    assert!(
                        (value - folded).abs() <= 1e-13,
                        "{value} vs {folded} at s = {s}"
                    );
                }
            }
            let mut inputs = SuspensionInputs::of(&positions, &velocities, &curve);
            let (mut forces, mut rates) = ([0.0; COORDINATE_COUNT], [0.0; SERIES_COUNT]);
            suspension.forces_with_massless_series(&inputs, &mut forces, &mut rates);
            let (mut folded, mut folded_rates) = ([0.0; COORDINATE_COUNT], [0.0; SERIES_COUNT]);
            Suspension::forces_on_uniform_curve(&map, &mut inputs, &mut folded, &mut folded_rates);
            for (a, b) in folded.iter().zip(&forces) {
                assert!(
                    (a - b).abs() <= 1e-9 * (b.abs() + 1.0),
                    "{a} vs {b} at {speed} m/s"
                );
            }
            for (a, b) in folded_rates.iter().zip(&rates) {
                assert!(
                    (a - b).abs() <= 1e-12 * (b.abs() + 1.0),
                    "{a} vs {b} at {speed} m/s"
                );
            }
        }
    }
}
