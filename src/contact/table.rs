//! The contact functions of a wheelset, tabulated once against the lateral displacement and
//! interpolated with cubic splines for the equations of motion (paper §3).
//!
//! A table holds the rigid contact functions and, for the default quasi-elastic
//! [`ContactModel`], the quasi-elastic ones, which are those of [`ContactTable::lookup`] and
//! [`ContactTable::samples`] (see [`ContactTable`] and `docs/contact.md`). The quasi-elastic
//! functions are continuous and tabulated as one spline segment, refined like the rigid ones
//! below; the rest of this section is about the rigid functions.
//!
//! Jumps of the contact point (the global interference maximum switching from one part of the
//! profile to another, e.g. tread to flange: two-point contact at the switching displacement)
//! are located by bisection and kept as discontinuities: the table is a set of smooth spline
//! segments joined at the jump displacements, each segment interpolating its own one-sided
//! values there. Nothing is smoothed across a jump.
//!
//! The grid (default 0.1 mm) is refined where the contact functions bend faster than it
//! resolves: every interval whose spline misses the solved contact at its midpoint by more than
//! 0.5 µm (rolling radii, axle height, `r0·φ`) or 1 mrad (contact angles) is halved, up to five
//! times. Without this, the splines overshoot next to flange contact (on the EN 15302 wheel I
//! the interpolated roll ran backwards just before a flange jump). The refinement also uncovers
//! jumps that share one grid interval (S1002 on UIC60 has three within 1 µm near 6.27 mm).
//!
//! The table follows the solution continued from the centre outwards. Beyond contact angles of
//! about `atan(e/r0)` ≈ 60° the rigid-contact constraint can fold (two rolls satisfy it at one
//! displacement); the branch reached by moving outwards is the one kept.

use super::elastic::SolveGuess;
use super::setup::ContactModel;
use super::solution::QuasiElasticSample;
use super::solution::{GeometryError, SideContact, WheelsetContact};
use super::solver::ContactSolver;
use super::spline::{cubic, cubic_with_derivatives, CubicSpline};
use crate::parameter_table::{check_record, real, Range, Real};
use std::fmt;

/// Channels of the tabulated contact functions, in storage order.
const ROLL: usize = 0;
const AXLE_HEIGHT: usize = 1;
const LEFT: usize = 2;
const RIGHT: usize = 8;
/// Offsets of the per-side channels from [`LEFT`] or [`RIGHT`].
const RADIUS: usize = 0;
const ANGLE: usize = 1;
const WHEEL_POSITION: usize = 2;
const RAIL_POSITION: usize = 3;
const WHEEL_CURVATURE: usize = 4;
const RAIL_CURVATURE: usize = 5;
/// Number of tabulated channels.
pub const CHANNELS: usize = 14;

/// Bisection steps that locate a jump (the bracket shrinks from the grid step by 2^-32, to
/// below 1e-13 m).
const JUMP_BISECTIONS: u32 = 32;
/// A change of the contact position on the wheel larger than this between neighbouring grid
/// points is examined as a possible jump, m.
const JUMP_SUSPICION: f64 = 1.0e-3;
/// A change that survives bisection and is larger than this is a jump, m.
const JUMP_MINIMUM: f64 = 0.2e-3;
/// Grid nodes closer than this fraction of the step to a jump are dropped from the spline, so
/// that no spline interval is degenerate.
const JUMP_NODE_CLEARANCE: f64 = 0.25;
/// Largest interpolation error allowed at an interval midpoint for the length-like channels
/// (rolling radii, axle height, roll times the rolling radius), m.
const LENGTH_TOLERANCE: f64 = 0.5e-6;
/// Largest interpolation error allowed at an interval midpoint for the contact angles, rad.
const ANGLE_TOLERANCE: f64 = 1e-3;
/// Intervals are halved at most this many times (0.1 mm / 2^5 ≈ 3 µm).
const MAX_REFINEMENTS: u32 = 5;

/// How to scan the lateral displacement when building a table.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TableRange {
    /// Largest lateral displacement tabulated on either side, m (default 12 mm).
    pub half_width: f64,
    /// Grid step, m (default 0.1 mm).
    pub step: f64,
}

/// Smallest table step, m: 1 µm is the accuracy of measured profiles (points given to about
/// 1 µm) and twice the table's 0.5 µm interpolation tolerance; a finer grid tabulates noise.
pub const MIN_TABLE_STEP: f64 = 1e-6;
/// Largest table step, m: the contact jumps of a worn pair lie a few tenths of a millimetre
/// apart; a coarser grid would have to be refined everywhere.
pub const MAX_TABLE_STEP: f64 = 1e-3;
/// Largest half width, m: beyond 50 mm of lateral displacement the wheel has left the head of
/// any standard rail (head widths up to 75 mm), so no table needs to go further.
pub const MAX_TABLE_HALF_WIDTH: f64 = 0.05;
/// Largest number of grid samples on one side of the centre (half width / step). Each sample is
/// a contact solution (tens of microseconds, a few hundred bytes); 20 000 keeps a table build
/// within seconds and a few tens of MB, and allows 20 mm at 1 µm or the full 50 mm at 2.5 µm.
pub const MAX_TABLE_SAMPLES_PER_SIDE: f64 = 20_000.0;

impl TableRange {
    /// Checks the step and the half width ([`TABLE_RANGE_PARAMETERS`]), the half width against
    /// ten steps and the number of samples they need, before anything is allocated; the
    /// message names the parameter, the size it would need and the limit.
    pub fn validate(&self) -> Result<(), String> {
        check_record(TABLE_RANGE_PARAMETERS, self).map_err(|e| format!("contact table: {e}"))?;
        if self.half_width < 10.0 * self.step {
            return Err(format!(
                "contact table half width {} m must be at least ten steps ({} m)",
                self.half_width,
                10.0 * self.step
            ));
        }
        let samples = (self.half_width / self.step).round();
        if samples > MAX_TABLE_SAMPLES_PER_SIDE {
            return Err(format!(
                "contact table half width {} m with step {} m needs {samples} samples per side; \
                 the limit is {MAX_TABLE_SAMPLES_PER_SIDE} (choose a larger step or a smaller half width)",
                self.half_width, self.step
            ));
        }
        Ok(())
    }
}

/// The declaration of the table's range (the FMU's `contact_table.*`).
pub const TABLE_RANGE_PARAMETERS: &[Real<TableRange>] = &[
    real!(
        TableRange,
        "contact_table.half_width",
        Metre,
        Range::between(
            10.0 * MIN_TABLE_STEP,
            MAX_TABLE_HALF_WIDTH,
            "at least ten table steps, at most the flange's reach"
        ),
        "largest lateral wheelset displacement tabulated on either side; beyond it a step is discarded",
        half_width
    ),
    real!(
        TableRange,
        "contact_table.step",
        Metre,
        Range::between(
            MIN_TABLE_STEP,
            MAX_TABLE_STEP,
            "fine enough for the contact jumps, coarse enough to bound the table"
        ),
        "grid step of the contact table",
        step
    ),
];

impl Default for TableRange {
    fn default() -> Self {
        TableRange {
            half_width: 12e-3,
            step: 0.1e-3,
        }
    }
}

/// A discontinuity of the contact point: at `lateral_displacement` the contact on `side` moves
/// from `before` to `after` (two-point contact at exactly that displacement).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactJump {
    /// The displacement of the jump, m.
    pub lateral_displacement: f64,
    /// Which wheel's contact point jumps.
    pub side: Side,
    /// The contact just below the jump displacement.
    pub before: SideContact,
    /// The contact just above the jump displacement.
    pub after: SideContact,
}

/// A side of the wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The left wheel (positive `y`).
    Left,
    /// The right wheel.
    Right,
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
        })
    }
}

/// A look-up outside the tabulated range: the wheelset has moved further than the table (for a
/// vehicle in motion, flange climbing beyond the tabulated range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutOfTable {
    /// The requested lateral displacement, m.
    pub lateral_displacement: f64,
    /// The tabulated range, m.
    pub range: (f64, f64),
}

impl fmt::Display for OutOfTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "lateral displacement {:.3} mm is outside the contact table [{:.3}, {:.3}] mm",
            self.lateral_displacement * 1e3,
            self.range.0 * 1e3,
            self.range.1 * 1e3
        )
    }
}

impl std::error::Error for OutOfTable {}

/// The interpolated contact state at one lateral displacement, with the derivatives of the
/// wheelset roll and axle height that the equations of motion need (`φ̇_w = φ'·ẏ_w`, ...).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactLookup {
    /// The interpolated contact state.
    pub contact: WheelsetContact,
    /// dφ_w/dy_w and d²φ_w/dy_w², rad/m and rad/m².
    pub roll_derivatives: [f64; 2],
    /// d(axle height)/dy_w and its second derivative, 1 and 1/m.
    pub height_derivatives: [f64; 2],
}

/// The two wheels' contacts when each meets its rail at its own lateral displacement, with the
/// height of each axle end there ([`ContactTable::lookup_wheels`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsLookup {
    /// The left and the right wheel's contact, each at its own displacement.
    pub sides: [SideContact; 2],
    /// The height of the left and the right axle end, `e_σ = H + σ·a·φ_w` (H the axle height,
    /// φ_w the roll, a the end's lateral arm, σ = +1 left, −1 right), each at its own wheel's
    /// displacement, with its first and second derivatives in that displacement: m, 1, 1/m.
    pub ends: [[f64; 3]; 2],
}

/// The tabulated, spline-interpolated contact functions of one wheelset.
///
/// A table holds the functions of the equations of motion — those of the solver's
/// [`ContactModel`], quasi-elastic by default — and, for a quasi-elastic table, the rigid
/// functions beside them:
///
/// | what | quasi-elastic table | rigid table |
/// |---|---|---|
/// | [`lookup`](Self::lookup), [`samples`](Self::samples), [`centred_axle_height`](Self::centred_axle_height), [`rolling_radius_difference`](Self::rolling_radius_difference) | quasi-elastic | rigid |
/// | [`jumps`](Self::jumps), [`rigid_lookup`](Self::rigid_lookup), [`rigid_samples`](Self::rigid_samples) | rigid | rigid |
/// | [`rolling_radius_difference_pieces`](Self::rolling_radius_difference_pieces), [`roll_pieces`](Self::roll_pieces) (EN 15302 conicity) | rigid | rigid |
///
/// The EN 15302 equivalent conicity is defined on the rigid Δr, so
/// [`super::conicity::equivalent_conicity`] sees the rigid pieces of any table;
/// [`ContactTable::equations_only`] gives a table whose pieces are the quasi-elastic ones.
#[derive(Debug, Clone)]
pub struct ContactTable {
    model: ContactModel,
    /// The functions of the equations of motion.
    equations: Functions,
    /// The rigid functions, when `equations` are quasi-elastic.
    rigid: Option<Functions>,
    /// The jumps of the rigid contact.
    jumps: Vec<ContactJump>,
    /// The quasi-elastic samples with their loads (empty for a rigid table).
    quasi_elastic: Vec<QuasiElasticSample>,
}

/// One set of contact functions: smooth cubic-spline segments joined at jumps.
#[derive(Debug, Clone)]
struct Functions {
    samples: Vec<WheelsetContact>,
    knots: Vec<f64>,
    coefficients: Vec<[[f64; 4]; CHANNELS]>,
    /// For each uniform cell of width `cell_width` from `knots[0]`, the first interval in it.
    cell_start: Vec<u32>,
    cell_width: f64,
    centred_axle_height: f64,
}

impl ContactTable {
    /// Solves the contact over `range`, locates the jumps of the rigid contact, refines the
    /// grid where needed (see the [module documentation](self)) and builds the splines; for a
    /// solver with the quasi-elastic [`ContactModel`] (the default) the quasi-elastic functions
    /// are tabulated as well and become those of [`ContactTable::lookup`].
    pub fn build(solver: &ContactSolver, range: TableRange) -> Result<ContactTable, GeometryError> {
        range.validate().map_err(GeometryError::Setup)?;
        let model = solver.model();
        match model {
            ContactModel::Rigid => {
                let (rigid, jumps) = build_rigid(solver, range)?;
                Ok(ContactTable {
                    model,
                    equations: rigid,
                    rigid: None,
                    jumps,
                    quasi_elastic: Vec::new(),
                })
            }
            ContactModel::QuasiElastic(_) => {
                // The rigid and the quasi-elastic functions do not depend on each other: the
                // rigid ones are built on a scoped helper thread beside this one. The table is
                // also built inside fmi2Instantiate; the helper is joined before this returns,
                // so no thread outlives the call (an FMU leaves no thread running in its
                // host's process), a panic in it resumes here (and is caught at the C
                // boundary like any other), and where no thread can be started the rigid
                // functions are built on this thread afterwards. Same results either way.
                let (rigid, quasi) = std::thread::scope(|scope| {
                    let helper = std::thread::Builder::new()
                        .name("railhunt-contact-table".to_string())
                        .spawn_scoped(scope, || build_rigid(solver, range));
                    let quasi = build_quasi_elastic(solver, range);
                    let rigid = match helper {
                        Ok(handle) => handle
                            .join()
                            .unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
                        Err(_) => build_rigid(solver, range),
                    };
                    (rigid, quasi)
                });
                let (rigid, jumps) = rigid?;
                let (equations, quasi_elastic) = quasi?;
                Ok(ContactTable {
                    model,
                    equations,
                    rigid: Some(rigid),
                    jumps,
                    quasi_elastic,
                })
            }
        }
    }

    /// The contact model of the functions of the equations of motion.
    pub fn model(&self) -> ContactModel {
        self.model
    }

    /// The solved samples of the functions of the equations of motion (grid points; for the
    /// rigid model also both one-sided limits at every jump).
    pub fn samples(&self) -> &[WheelsetContact] {
        &self.equations.samples
    }

    /// The quasi-elastic samples with the loads of each wheel, in the order of
    /// [`ContactTable::samples`]; empty for a rigid table.
    pub fn quasi_elastic_samples(&self) -> &[QuasiElasticSample] {
        &self.quasi_elastic
    }

    /// The solved samples of the rigid contact (grid points and both one-sided limits at every
    /// jump).
    pub fn rigid_samples(&self) -> &[WheelsetContact] {
        &self.rigid_functions().samples
    }

    /// Every jump of the rigid contact point found in the range (the quasi-elastic functions
    /// pass them continuously).
    pub fn jumps(&self) -> &[ContactJump] {
        &self.jumps
    }

    /// The tabulated range of lateral displacement, m.
    pub fn range(&self) -> (f64, f64) {
        self.equations.range()
    }

    /// Axle height above the rail tops with the wheelset centred, m; the wheelset's vertical
    /// displacement `z_w` is the axle height minus this (both of the functions of the
    /// equations of motion).
    pub fn centred_axle_height(&self) -> f64 {
        self.equations.centred_axle_height
    }

    /// Interpolated contact state at lateral displacement `y` (m) of the functions of the
    /// equations of motion; outside the table an error.
    #[inline(always)]
    pub fn lookup(&self, y: f64) -> Result<ContactLookup, OutOfTable> {
        self.equations.lookup(y)
    }

    /// The left wheel's contact at lateral displacement `displacements[0]` and the right
    /// wheel's at `displacements[1]` (m), with the heights of the axle ends at the arm `arm`
    /// (m) from the centre, of the functions of the equations of motion: for a wheelset whose
    /// wheels meet their rails at different relative positions. Outside the table an error for
    /// the first wheel outside it.
    #[inline(always)]
    pub fn lookup_wheels(
        &self,
        displacements: [f64; 2],
        arm: f64,
    ) -> Result<WheelsLookup, OutOfTable> {
        self.equations.lookup_wheels(displacements, arm)
    }

    /// Interpolated rigid contact state at lateral displacement `y` (m); outside the table an
    /// error.
    pub fn rigid_lookup(&self, y: f64) -> Result<ContactLookup, OutOfTable> {
        self.rigid_functions().lookup(y)
    }

    /// The rolling-radius difference `Δr = r_L − r_R` at `y` (m) of the functions of the
    /// equations of motion.
    pub fn rolling_radius_difference(&self, y: f64) -> Result<f64, OutOfTable> {
        let c = self.lookup(y)?.contact;
        Ok(c.left.rolling_radius - c.right.rolling_radius)
    }

    /// The spline pieces of the rigid `Δr(y)` (the EN 15302 definition): for each interval
    /// its start and end and the cubic coefficients in `t = y − start` (used to integrate `Δr`
    /// exactly for the equivalent conicity).
    pub fn rolling_radius_difference_pieces(
        &self,
    ) -> impl Iterator<Item = (f64, f64, [f64; 4])> + '_ {
        let f = self.rigid_functions();
        f.coefficients.iter().enumerate().map(|(i, row)| {
            let (l, r) = (row[LEFT + RADIUS], row[RIGHT + RADIUS]);
            (
                f.knots[i],
                f.knots[i + 1],
                [l[0] - r[0], l[1] - r[1], l[2] - r[2], l[3] - r[3]],
            )
        })
    }

    /// The spline pieces of the rigid wheelset roll `φ_w(y)`, interval by interval as
    /// [`ContactTable::rolling_radius_difference_pieces`].
    pub fn roll_pieces(&self) -> impl Iterator<Item = (f64, f64, [f64; 4])> + '_ {
        let f = self.rigid_functions();
        f.coefficients
            .iter()
            .enumerate()
            .map(|(i, row)| (f.knots[i], f.knots[i + 1], row[ROLL]))
    }

    /// This table without its rigid part: every function, including the pieces the EN 15302
    /// conicity integrates, is then that of the equations of motion, and there are no jumps
    /// for a quasi-elastic table. `equivalent_conicity(&table.equations_only(), …)` gives the
    /// quasi-elastic equivalent conicity. A rigid table is returned unchanged.
    pub fn equations_only(&self) -> ContactTable {
        match self.rigid {
            None => self.clone(),
            Some(_) => ContactTable {
                model: self.model,
                equations: self.equations.clone(),
                rigid: None,
                jumps: Vec::new(),
                quasi_elastic: self.quasi_elastic.clone(),
            },
        }
    }

    fn rigid_functions(&self) -> &Functions {
        self.rigid.as_ref().unwrap_or(&self.equations)
    }
}

/// The rigid functions over `range` (validated) and their jumps.
fn build_rigid(
    solver: &ContactSolver,
    range: TableRange,
) -> Result<(Functions, Vec<ContactJump>), GeometryError> {
    let nodes = (range.half_width / range.step).round() as i64;
    let mut grid: Vec<WheelsetContact> = Vec::with_capacity(2 * nodes as usize + 1);
    // Continue from the centre outwards on both sides, each solution seeding the next.
    let centre = solver.solve(0.0, 0.0)?;
    let mut upper = vec![centre];
    for k in 1..=nodes {
        let previous = upper[upper.len() - 1].roll;
        upper.push(solver.solve(k as f64 * range.step, previous)?);
    }
    let mut lower = Vec::new();
    let mut previous = centre.roll;
    for k in 1..=nodes {
        let c = solver.solve(-(k as f64) * range.step, previous)?;
        previous = c.roll;
        lower.push(c);
    }
    grid.extend(lower.into_iter().rev());
    grid.extend(upper);

    // Smooth segments of samples, split at every jump found between grid points; each is
    // then refined, which also uncovers jumps the grid did not see (e.g. two jumps within
    // one step).
    let mut jumps = Vec::new();
    let mut coarse: Vec<Vec<WheelsetContact>> = Vec::new();
    let mut current = vec![grid[0]];
    for pair in grid.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if moved(&a, &b) < JUMP_SUSPICION {
            current.push(b);
            continue;
        }
        let (before, after) = bisect_jump(solver, a, b)?;
        if moved(&before, &after) <= JUMP_MINIMUM {
            current.push(b);
            continue;
        }
        let (ended, next) = split_at_jump(current, &before, &after, &mut jumps);
        coarse.push(ended);
        current = next;
        if b.lateral_displacement - current[0].lateral_displacement
            >= JUMP_NODE_CLEARANCE * range.step
        {
            current.push(b);
        }
    }
    coarse.push(current);
    let mut segments = Vec::with_capacity(coarse.len());
    for segment in coarse {
        let unchecked = vec![true; segment.len().saturating_sub(1)];
        refine_and_split(
            solver,
            segment,
            unchecked,
            range.step,
            &mut segments,
            &mut jumps,
        )?;
    }
    jumps.sort_by(|p, q| p.lateral_displacement.total_cmp(&q.lateral_displacement));
    let functions = Functions::new(&segments, range.step, centre.axle_height)?;
    Ok((functions, jumps))
}

/// The quasi-elastic functions over `range` (validated), continued from the centre outwards
/// and refined like the rigid ones; there are no jumps to split at.
fn build_quasi_elastic(
    solver: &ContactSolver,
    range: TableRange,
) -> Result<(Functions, Vec<QuasiElasticSample>), GeometryError> {
    let nodes = (range.half_width / range.step).round() as i64;
    let guess_from = |s: &QuasiElasticSample| SolveGuess {
        roll: s.contact.roll,
        approach: Some(s.approach()),
    };
    let centre = solver.solve_quasi_elastic_from(
        0.0,
        SolveGuess {
            roll: 0.0,
            approach: None,
        },
    )?;
    // Continue outwards on both sides, extrapolating the roll linearly from the last two.
    let mut halves = [vec![centre], vec![centre]];
    for (half, direction) in halves.iter_mut().zip([1.0, -1.0]) {
        for k in 1..=nodes {
            let mut guess = guess_from(&half[half.len() - 1]);
            if let [.., before, last] = half.as_slice() {
                guess.roll = 2.0 * last.contact.roll - before.contact.roll;
            }
            half.push(solver.solve_quasi_elastic_from(direction * k as f64 * range.step, guess)?);
        }
    }
    let [upper, lower] = halves;
    let mut samples: Vec<QuasiElasticSample> = lower.into_iter().skip(1).rev().collect();
    samples.extend(upper);
    let unchecked = vec![true; samples.len() - 1];
    refine_segment(
        &mut samples,
        unchecked,
        |s| &s.contact,
        |y, a, b| {
            solver.solve_quasi_elastic_from(
                y,
                SolveGuess {
                    roll: 0.5 * (a.contact.roll + b.contact.roll),
                    approach: Some(a.approach().max(b.approach())),
                },
            )
        },
    )?;
    let mut contacts: Vec<WheelsetContact> = samples.iter().map(|s| s.contact).collect();
    integrate_workless_roll_and_height(&mut contacts, solver.tape_circle_lateral())?;
    let functions = Functions::new(&[contacts], range.step, centre.contact.axle_height)?;
    Ok((functions, samples))
}

/// RK4 sub-steps per table interval of [`integrate_workless_roll_and_height`].
const WORKLESS_SUBSTEPS: usize = 8;

/// Replaces the roll Φ(y) and axle height Z(y) of the quasi-elastic `contacts` by those that
/// make the tabulated contact angles δ_L, δ_R a workless constraint.
///
/// The solver's Φ and Z carry the reference load in equilibrium, but its angles are the
/// load-weighted normals of the strips, which do not follow from those Φ and Z: used as they
/// are, the normal forces would feed the motion about 1.7e-4 of its energy per 1 ms step with
/// creep off (docs/model.md §10). Deriving Φ and Z from the angles instead keeps the angles
/// (and so the lateral gravitational stiffness) and makes the constraint conservative; Φ, Z
/// then differ from the solver's by at most about 1e-5 rad and 14 µm within ±5 mm of the
/// centre and 5e-4 rad and 0.4 mm across the flange flank.
///
/// Each wheel's normal force `N·(−σ sin δ, cos δ)` at `(p_y, p_z)` must be orthogonal to the
/// constrained motion `(1, Z′, Φ′)`:
///
/// ```text
/// cos δ·Z′ + (p_y cos δ + σ p_z sin δ)·Φ′ = σ sin δ,
/// ```
///
/// with `p_y = σ a cos Φ + r sin Φ`, `p_z = σ a sin Φ − r cos Φ` (`a` the tape-circle lateral
/// plus the wheel position, `r` the rolling radius). The two wheels give a 2×2 linear system
/// for (Z′, Φ′) at each y, integrated by RK4 from the solver's Φ(0), Z(0) outwards, with δ, a,
/// r spline-interpolated between the samples.
fn integrate_workless_roll_and_height(
    contacts: &mut [WheelsetContact],
    tape_circle_lateral: f64,
) -> Result<(), GeometryError> {
    let x: Vec<f64> = contacts.iter().map(|c| c.lateral_displacement).collect();
    let channels = [
        LEFT + ANGLE,
        LEFT + WHEEL_POSITION,
        LEFT + RADIUS,
        RIGHT + ANGLE,
        RIGHT + WHEEL_POSITION,
        RIGHT + RADIUS,
    ];
    let splines = channel_splines(&x, contacts, channels.into_iter())?;
    let slopes = |y: f64, roll: f64| -> [f64; 2] {
        let i = splines[0].interval(y);
        let (sin_roll, cos_roll) = roll.sin_cos();
        let mut rows = [[0.0; 3]; 2];
        for (k, sigma) in [1.0, -1.0].into_iter().enumerate() {
            let angle = splines[3 * k].value_in(i, y);
            let lateral = tape_circle_lateral + splines[3 * k + 1].value_in(i, y);
            let radius = splines[3 * k + 2].value_in(i, y);
            let (sin_angle, cos_angle) = angle.sin_cos();
            let point_y = sigma * lateral * cos_roll + radius * sin_roll;
            let point_z = sigma * lateral * sin_roll - radius * cos_roll;
            rows[k] = [
                cos_angle,
                point_y * cos_angle + sigma * point_z * sin_angle,
                sigma * sin_angle,
            ];
        }
        let [[a, b, e], [c, d, f]] = rows;
        let det = a * d - b * c;
        [(e * d - b * f) / det, (a * f - e * c) / det]
    };
    let centre = x
        .iter()
        .position(|&y| y == 0.0)
        .ok_or_else(|| GeometryError::NoContact {
            lateral_displacement: 0.0,
            reason: "the quasi-elastic table has no sample at the centre".to_string(),
        })?;
    // Integrates (Z, Φ) from sample `from` to sample `to` (neighbours).
    let step = |state: [f64; 2], from: f64, to: f64| -> [f64; 2] {
        let h = (to - from) / WORKLESS_SUBSTEPS as f64;
        let [mut z, mut phi] = state;
        for n in 0..WORKLESS_SUBSTEPS {
            let y = from + n as f64 * h;
            let k1 = slopes(y, phi);
            let k2 = slopes(y + 0.5 * h, phi + 0.5 * h * k1[1]);
            let k3 = slopes(y + 0.5 * h, phi + 0.5 * h * k2[1]);
            let k4 = slopes(y + h, phi + h * k3[1]);
            z += h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]);
            phi += h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]);
        }
        [z, phi]
    };
    let start = [contacts[centre].axle_height, contacts[centre].roll];
    let outwards = [
        (centre + 1..contacts.len())
            .map(|i| (i - 1, i))
            .collect::<Vec<_>>(),
        (0..centre).rev().map(|i| (i + 1, i)).collect(),
    ];
    for pairs in outwards {
        let mut state = start;
        for (from, to) in pairs {
            state = step(state, x[from], x[to]);
            if !state.iter().all(|v| v.is_finite()) {
                return Err(GeometryError::NoContact {
                    lateral_displacement: x[to],
                    reason: "the two contact normals are parallel, so the workless roll and \
                             axle height are undetermined"
                        .to_string(),
                });
            }
            [contacts[to].axle_height, contacts[to].roll] = state;
        }
    }
    Ok(())
}

impl Functions {
    /// Splines through each smooth segment (consecutive segments meet at a jump), with a
    /// look-up index of cells of width `cell_width`.
    fn new(
        segments: &[Vec<WheelsetContact>],
        cell_width: f64,
        centred_axle_height: f64,
    ) -> Result<Functions, GeometryError> {
        let samples: Vec<WheelsetContact> = segments.iter().flatten().copied().collect();
        let mut knots = Vec::new();
        let mut coefficients = Vec::new();
        for segment in segments {
            if segment.len() < 2 {
                return Err(GeometryError::NoContact {
                    lateral_displacement: segment.first().map_or(0.0, |c| c.lateral_displacement),
                    reason: "two contact jumps closer than the table step; use a finer step"
                        .to_string(),
                });
            }
            let x: Vec<f64> = segment.iter().map(|c| c.lateral_displacement).collect();
            let splines = channel_splines(&x, segment, 0..CHANNELS)?;
            for (interval, &knot) in x.iter().enumerate().take(x.len() - 1) {
                knots.push(knot);
                let mut row = [[0.0; 4]; CHANNELS];
                for (channel, spline) in splines.iter().enumerate() {
                    row[channel] = spline.coefficients()[interval];
                }
                coefficients.push(row);
            }
        }
        knots.push(samples[samples.len() - 1].lateral_displacement);

        let cells = ((knots[knots.len() - 1] - knots[0]) / cell_width).ceil() as usize + 1;
        let mut cell_start = Vec::with_capacity(cells);
        let mut interval = 0usize;
        for cell in 0..cells {
            let cell_low = knots[0] + cell as f64 * cell_width;
            while interval + 1 < coefficients.len() && knots[interval + 1] <= cell_low {
                interval += 1;
            }
            cell_start.push(interval as u32);
        }
        Ok(Functions {
            samples,
            knots,
            coefficients,
            cell_start,
            cell_width,
            centred_axle_height,
        })
    }

    fn range(&self) -> (f64, f64) {
        (self.knots[0], self.knots[self.knots.len() - 1])
    }

    /// Index of the spline interval that holds `y` (in range).
    #[inline]
    fn interval(&self, y: f64) -> usize {
        let cell =
            (((y - self.knots[0]) / self.cell_width) as usize).min(self.cell_start.len() - 1);
        let mut interval = self.cell_start[cell] as usize;
        let last = self.coefficients.len() - 1;
        while interval < last && self.knots[interval + 1] <= y {
            interval += 1;
        }
        interval
    }

    /// The interval and the offset in it of `y` (m); outside the table an error.
    #[inline(always)]
    fn locate(&self, y: f64) -> Result<(usize, f64), OutOfTable> {
        let (low, high) = self.range();
        if !(y >= low && y <= high) {
            return Err(OutOfTable {
                lateral_displacement: y,
                range: (low, high),
            });
        }
        let interval = self.interval(y);
        Ok((interval, y - self.knots[interval]))
    }

    /// Each wheel at its own displacement with its axle end's height (see
    /// [`ContactTable::lookup_wheels`]). The end's polynomial is combined from the roll's and
    /// the axle height's on the interval, so that it is one evaluation, not two.
    #[inline(always)]
    fn lookup_wheels(&self, displacements: [f64; 2], arm: f64) -> Result<WheelsLookup, OutOfTable> {
        let mut wheels = WheelsLookup::default();
        for (k, (base, sigma)) in [(LEFT, 1.0), (RIGHT, -1.0)].into_iter().enumerate() {
            let (interval, t) = self.locate(displacements[k])?;
            let row = &self.coefficients[interval];
            let end_arm = sigma * arm;
            let end =
                std::array::from_fn(|power| row[AXLE_HEIGHT][power] + end_arm * row[ROLL][power]);
            wheels.ends[k] = cubic_with_derivatives(end, t);
            wheels.sides[k] = side_contact(row, base, t);
        }
        Ok(wheels)
    }

    /// Interpolated contact state at `y` (m); outside the table an error.
    #[inline(always)]
    fn lookup(&self, y: f64) -> Result<ContactLookup, OutOfTable> {
        let (interval, t) = self.locate(y)?;
        let row = &self.coefficients[interval];
        let value = |channel: usize| cubic(row[channel], t);
        let derivatives = |channel: usize| {
            let [_, slope, curvature] = cubic_with_derivatives(row[channel], t);
            [slope, curvature]
        };
        let side = |base: usize| side_contact(row, base, t);
        Ok(ContactLookup {
            contact: WheelsetContact {
                lateral_displacement: y,
                roll: value(ROLL),
                axle_height: value(AXLE_HEIGHT),
                left: side(LEFT),
                right: side(RIGHT),
            },
            roll_derivatives: derivatives(ROLL),
            height_derivatives: derivatives(AXLE_HEIGHT),
        })
    }
}

/// One wheel's contact from the channels of `row` from `base` (`LEFT` or `RIGHT`) at offset
/// `t`.
#[inline(always)]
fn side_contact(row: &[[f64; 4]; CHANNELS], base: usize, t: f64) -> SideContact {
    let value = |channel: usize| cubic(row[channel], t);
    SideContact {
        rolling_radius: value(base + RADIUS),
        contact_angle: value(base + ANGLE),
        wheel_position: value(base + WHEEL_POSITION),
        rail_position: value(base + RAIL_POSITION),
        wheel_curvature: value(base + WHEEL_CURVATURE),
        rail_curvature: value(base + RAIL_CURVATURE),
    }
}

/// Adds solved nodes to a smooth segment (no jump inside) wherever its splines miss the solved
/// contact at an interval midpoint by more than [`LENGTH_TOLERANCE`] or [`ANGLE_TOLERANCE`]
/// (near flange contact the contact functions bend within a fraction of the grid step, and a
/// spline through the grid alone would overshoot there).
/// `contact` gives the contact state of a sample, `solve(y, a, b)` solves the sample at `y`
/// between the neighbours `a` and `b`.
fn refine_segment<S: Copy>(
    segment: &mut Vec<S>,
    mut unchecked: Vec<bool>,
    contact: impl Fn(&S) -> &WheelsetContact,
    mut solve: impl FnMut(f64, &S, &S) -> Result<S, GeometryError>,
) -> Result<(), GeometryError> {
    const CHECKED: [(usize, bool); 6] = [
        (ROLL, true),
        (AXLE_HEIGHT, true),
        (LEFT + RADIUS, true),
        (RIGHT + RADIUS, true),
        (LEFT + ANGLE, false),
        (RIGHT + ANGLE, false),
    ];
    for _ in 0..=MAX_REFINEMENTS {
        if segment.len() < 2 || !unchecked.iter().any(|&u| u) {
            return Ok(());
        }
        let x: Vec<f64> = segment
            .iter()
            .map(|c| contact(c).lateral_displacement)
            .collect();
        let contacts: Vec<WheelsetContact> = segment.iter().map(|c| *contact(c)).collect();
        let splines = channel_splines(&x, &contacts, CHECKED.iter().map(|&(channel, _)| channel))?;
        let mut refined = Vec::with_capacity(2 * segment.len());
        let mut refined_unchecked = Vec::with_capacity(2 * unchecked.len());
        refined.push(segment[0]);
        for i in 0..segment.len() - 1 {
            let (a, b) = (segment[i], segment[i + 1]);
            let mut split = None;
            if unchecked[i] {
                let middle_y =
                    0.5 * (contact(&a).lateral_displacement + contact(&b).lateral_displacement);
                let solved = solve(middle_y, &a, &b)?;
                let middle = contact(&solved);
                let radius = 0.5 * (middle.left.rolling_radius + middle.right.rolling_radius);
                let off = CHECKED
                    .iter()
                    .zip(&splines)
                    .any(|(&(channel, length), spline)| {
                        let error = (spline.value(middle_y) - channel_value(middle, channel)).abs();
                        match (length, channel) {
                            (true, ROLL) => error * radius > LENGTH_TOLERANCE,
                            (true, _) => error > LENGTH_TOLERANCE,
                            (false, _) => error > ANGLE_TOLERANCE,
                        }
                    });
                if off {
                    split = Some(solved);
                }
            }
            if let Some(middle) = split {
                refined.push(middle);
                refined_unchecked.extend([true, true]);
            } else {
                refined_unchecked.push(false);
            }
            refined.push(b);
        }
        *segment = refined;
        unchecked = refined_unchecked;
    }
    Ok(())
}

/// Not-a-knot splines through the given channels of `contacts` over the knots `x`.
fn channel_splines(
    x: &[f64],
    contacts: &[WheelsetContact],
    channels: impl Iterator<Item = usize>,
) -> Result<Vec<CubicSpline>, GeometryError> {
    channels
        .map(|channel| {
            let values: Vec<f64> = contacts.iter().map(|c| channel_value(c, channel)).collect();
            CubicSpline::new(x, &values)
        })
        .collect::<Result<_, _>>()
        .map_err(|e| GeometryError::NoContact {
            lateral_displacement: x[0],
            reason: format!("contact functions cannot be interpolated: {e}"),
        })
}

/// The value of one tabulated channel of a solved contact.
fn channel_value(c: &WheelsetContact, channel: usize) -> f64 {
    let side = |s: &SideContact, offset: usize| match offset {
        RADIUS => s.rolling_radius,
        ANGLE => s.contact_angle,
        WHEEL_POSITION => s.wheel_position,
        RAIL_POSITION => s.rail_position,
        WHEEL_CURVATURE => s.wheel_curvature,
        _ => s.rail_curvature,
    };
    match channel {
        ROLL => c.roll,
        AXLE_HEIGHT => c.axle_height,
        ch if ch < RIGHT => side(&c.left, ch - LEFT),
        ch => side(&c.right, ch - RIGHT),
    }
}

/// The largest move of either wheel's contact point on its wheel between two solutions, m.
fn moved(p: &WheelsetContact, q: &WheelsetContact) -> f64 {
    (p.left.wheel_position - q.left.wheel_position)
        .abs()
        .max((p.right.wheel_position - q.right.wheel_position).abs())
}

/// Bisects between the solutions `a` and `b` towards the displacement where the contact point
/// changes most, and returns the two solutions that bracket it to [`JUMP_BISECTIONS`] halvings.
fn bisect_jump(
    solver: &ContactSolver,
    a: WheelsetContact,
    b: WheelsetContact,
) -> Result<(WheelsetContact, WheelsetContact), GeometryError> {
    let (mut low, mut high) = (a, b);
    for _ in 0..JUMP_BISECTIONS {
        let y = 0.5 * (low.lateral_displacement + high.lateral_displacement);
        let middle = solver.solve(y, 0.5 * (low.roll + high.roll))?;
        if moved(&low, &middle) >= moved(&middle, &high) {
            high = middle;
        } else {
            low = middle;
        }
    }
    Ok((low, high))
}

/// Ends the smooth segment `nodes` at a jump with the one-sided solutions `before` and `after`,
/// records the jump of each side whose contact point moves more than [`JUMP_MINIMUM`], and
/// returns the ended segment and the start of the next one. A node closer to the jump than a
/// quarter of its own interval is dropped, so that no spline interval degenerates.
fn split_at_jump(
    mut nodes: Vec<WheelsetContact>,
    before: &WheelsetContact,
    after: &WheelsetContact,
    jumps: &mut Vec<ContactJump>,
) -> (Vec<WheelsetContact>, Vec<WheelsetContact>) {
    let y_jump = 0.5 * (before.lateral_displacement + after.lateral_displacement);
    for (side, s_before, s_after) in [
        (Side::Left, before.left, after.left),
        (Side::Right, before.right, after.right),
    ] {
        if (s_after.wheel_position - s_before.wheel_position).abs() > JUMP_MINIMUM {
            jumps.push(ContactJump {
                lateral_displacement: y_jump,
                side,
                before: s_before,
                after: s_after,
            });
        }
    }
    if let [.., previous, last] = nodes[..] {
        let spacing = last.lateral_displacement - previous.lateral_displacement;
        if y_jump - last.lateral_displacement < JUMP_NODE_CLEARANCE * spacing {
            nodes.pop();
        }
    }
    nodes.push(WheelsetContact {
        lateral_displacement: y_jump,
        ..*before
    });
    let next = vec![WheelsetContact {
        lateral_displacement: y_jump,
        ..*after
    }];
    (nodes, next)
}

/// Refines a smooth segment ([`refine_segment`], checking the intervals marked in
/// `unchecked`) and splits it wherever the refinement reveals a jump: neighbouring nodes closer
/// than an eighth of the grid step whose contact point differs by more than [`JUMP_MINIMUM`] (a
/// contact point moving that fast along the wheel is a jump). Pushes the resulting smooth
/// segments to `out` in order.
fn refine_and_split(
    solver: &ContactSolver,
    mut segment: Vec<WheelsetContact>,
    unchecked: Vec<bool>,
    step: f64,
    out: &mut Vec<Vec<WheelsetContact>>,
    jumps: &mut Vec<ContactJump>,
) -> Result<(), GeometryError> {
    refine_segment(
        &mut segment,
        unchecked,
        |c| c,
        |y, a, b| solver.solve(y, 0.5 * (a.roll + b.roll)),
    )?;
    let hidden = segment.windows(2).position(|pair| {
        pair[1].lateral_displacement - pair[0].lateral_displacement <= step / 8.0
            && moved(&pair[0], &pair[1]) > JUMP_MINIMUM
    });
    let Some(index) = hidden else {
        out.push(segment);
        return Ok(());
    };
    let (before, after) = bisect_jump(solver, segment[index], segment[index + 1])?;
    if moved(&before, &after) <= JUMP_MINIMUM {
        out.push(segment);
        return Ok(());
    }
    let rest = segment.split_off(index + 1);
    let (ended, mut next) = split_at_jump(segment, &before, &after, jumps);
    let y_jump = next[0].lateral_displacement;
    let keep_first = match rest.as_slice() {
        [first, second, ..] => {
            first.lateral_displacement - y_jump
                >= JUMP_NODE_CLEARANCE * (second.lateral_displacement - first.lateral_displacement)
        }
        _ => true,
    };
    next.extend(rest.into_iter().skip(usize::from(!keep_first)));
    // Only the intervals next to the new jump are new; the others were checked already.
    let mut ended_unchecked = vec![false; ended.len().saturating_sub(1)];
    if let Some(last) = ended_unchecked.last_mut() {
        *last = true;
    }
    let mut next_unchecked = vec![false; next.len().saturating_sub(1)];
    if let Some(first) = next_unchecked.first_mut() {
        *first = true;
    }
    refine_and_split(solver, ended, ended_unchecked, step, out, jumps)?;
    refine_and_split(solver, next, next_unchecked, step, out, jumps)
}
