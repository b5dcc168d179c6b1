//! Physics of the full vehicle against analytic limits (issue 3, "Tests (physics, not
//! snapshots)"): passivity of the suspension and of the wheel–rail normal forces, quasi-static
//! curving against the cant deficiency, decay below and a bounded flange-contact limit cycle
//! above the critical speed, the linear critical speed against simulation, step-size
//! convergence, Klingel's kinematic frequency, bad input, and no heap allocation in a step.
//!
//! The runs use the S1002/UIC60 1:40 pair at 1360 mm ([`s1002`]): their speeds and amplitudes
//! (a limit cycle at 480 km/h, the kinematic modes at low speed) were chosen for its contact
//! geometry, and the physics they check does not depend on the pair.

use railhunt::analysis::equilibrium::{linear_critical_speed, linear_modes, quasi_static_state};
use railhunt::analysis::oscillation::analyse;
use railhunt::analysis::pairing::{find_pair, S1002_PAIR};
use railhunt::configuration::Configuration;
use railhunt::contact::conicity::equivalent_conicity;
use railhunt::contact::pair::current_directory;
use railhunt::contact::setup::ContactModel;
use railhunt::simulation::{Integrator, Simulation, SimulationFailure};
use railhunt::solve::dopri::Tolerances;
use railhunt::solve::{rk4, OdeSystem};
use railhunt::track::Track;
use railhunt::vehicle::model::{Inputs, ModelFailure, NormalForceStart, VehicleModel};
use railhunt::vehicle::state::{index, State, STATE_COUNT};
use railhunt::vehicle::suspension::{coordinate, PairOffsets, COORDINATE_COUNT, PAIR_COUNT};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::PI;
use std::sync::Arc;

/// A global allocator that counts the allocations of the threads that ask for it (test-only
/// state; the other tests of this binary run on other threads and are not counted).
struct CountingAllocator;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is a
// const-initialised thread-local without destructor, so touching it does not allocate.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|count| count.set(count.get() + 1));
        }
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, pointer: *mut u8, layout: Layout) {
        // SAFETY: the pointer came from `System.alloc` with this layout.
        unsafe { System.dealloc(pointer, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

const KMH: f64 = 1.0 / 3.6;

fn build(configuration: &Configuration) -> Arc<VehicleModel> {
    Arc::new(
        configuration
            .build_model(&current_directory())
            .expect("the configuration builds"),
    )
}

/// The paper's vehicle on its curve with S1002 wheels on UIC60 1:40 rails at 1360 mm.
fn s1002() -> Configuration {
    let pair = find_pair(S1002_PAIR, &[]).expect("a built-in pair");
    Configuration {
        profiles: pair.profiles,
        wheelset_geometry: pair.wheelset_geometry,
        ..Configuration::default()
    }
}

fn straight() -> Configuration {
    Configuration {
        track: Track::Straight,
        ..s1002()
    }
}

fn inputs(speed: f64) -> Inputs {
    Inputs {
        speed,
        speed_rate: 0.0,
        crosswind: 0.0,
        rails: Default::default(),
    }
}

fn simulation(
    model: &Arc<VehicleModel>,
    integrator: Integrator,
    start: State,
    speed: f64,
) -> Simulation {
    Simulation::new(Arc::clone(model), integrator, start, 0.0, inputs(speed))
        .expect("valid settings")
}

/// Contact lever arm d0 of the centred wheelset (tape circle plus contact position), m.
fn centred_lever_arm(model: &VehicleModel) -> f64 {
    let contact = model.contact();
    contact.tape_circle_lateral()
        + contact
            .lookup(0.0)
            .expect("the centre is tabulated")
            .contact
            .left
            .wheel_position
}

/// Mechanical energy on straight level track, J: kinetic energy of all bodies (wheelset roll
/// and vertical rates through the contact table, φ̇_w = Φ'·ẏ, ż_w = Z'·ẏ; the constant spin
/// energy left out), the elastic energy ½·qᵀKq of every spring including the series springs
/// and the geometric stiffness of the preloads (K from `Suspension::generalized_forces`:
/// V = −½·q·Q(q)), and the potential of the axle load on the contact geometry,
/// (m_w·g + 2·P_p)·z_w(y) for each wheelset. The static weights of frames and car body cancel
/// against their preloads (docs/model.md §4.4), so no other gravity term remains.
fn mechanical_energy(model: &VehicleModel, state: &State) -> f64 {
    let p = model.parameters();
    let contact = model.contact();
    let centred = contact.centred_axle_height();
    let axle_load = p.wheelset.mass * p.gravity + 2.0 * model.suspension().primary_static_load();
    let w = &p.wheelset;
    let mut q = [0.0; COORDINATE_COUNT];
    let mut energy = 0.0;
    for i in 0..4 {
        let y = state[index::WHEELSET_Y[i]];
        let rate = state[index::rate(index::WHEELSET_Y[i])];
        let yaw_rate = state[index::rate(index::WHEELSET_PSI[i])];
        let lookup = contact.lookup(y).expect("inside the table");
        let height = lookup.contact.axle_height - centred;
        let base = coordinate::wheelset(i);
        q[base + coordinate::Y] = y;
        q[base + coordinate::Z] = height;
        q[base + coordinate::PHI] = lookup.contact.roll;
        q[base + coordinate::PSI] = state[index::WHEELSET_PSI[i]];
        let vertical_rate = lookup.height_derivatives[0] * rate;
        let roll_rate = lookup.roll_derivatives[0] * rate;
        energy += 0.5 * w.mass * (rate * rate + vertical_rate * vertical_rate)
            + 0.5 * w.roll_inertia * roll_rate * roll_rate
            + 0.5 * w.yaw_inertia * yaw_rate * yaw_rate
            + axle_load * height;
    }
    let (t, c) = (&p.bogie_frame, &p.car_body);
    let frame = (t.mass, [t.roll_inertia, t.yaw_inertia, t.pitch_inertia]);
    let body = (c.mass, [c.roll_inertia, c.yaw_inertia, c.pitch_inertia]);
    for (base, first, (mass, [roll, yaw, pitch])) in [
        (coordinate::frame(0), index::FRAME_Y[0], frame),
        (coordinate::frame(1), index::FRAME_Y[1], frame),
        (coordinate::CARBODY, index::CARBODY_Y, body),
    ] {
        q[base..base + 5].copy_from_slice(&state[first..first + 5]);
        let r = &state[index::rate(first)..index::rate(first) + 5];
        energy += 0.5 * mass * (r[0] * r[0] + r[1] * r[1])
            + 0.5 * (roll * r[2] * r[2] + yaw * r[3] * r[3] + pitch * r[4] * r[4]);
    }
    let series = index::LATERAL_DAMPER[0];
    q[coordinate::SERIES..].copy_from_slice(&state[series..series + 6]);
    let mut forces = [0.0; COORDINATE_COUNT];
    model.suspension().generalized_forces(
        &q,
        &[0.0; COORDINATE_COUNT],
        &[PairOffsets::default(); PAIR_COUNT],
        &mut forces,
    );
    energy - 0.5 * q.iter().zip(&forces).map(|(a, b)| a * b).sum::<f64>()
}

/// The vehicle with its wheelsets held at their initial lateral position and yaw.
struct HeldWheelsets<'a> {
    model: &'a VehicleModel,
    inputs: Inputs,
}

impl OdeSystem<STATE_COUNT> for HeldWheelsets<'_> {
    type Error = ModelFailure;
    type Start = NormalForceStart;

    fn derivatives(
        &self,
        t: f64,
        x: &State,
        start: &mut NormalForceStart,
        dx: &mut State,
    ) -> Result<(), ModelFailure> {
        self.model.derivatives_from(t, x, &self.inputs, start, dx)?;
        for position in index::WHEELSET_Y.into_iter().chain(index::WHEELSET_PSI) {
            dx[position] = 0.0;
            dx[index::rate(position)] = 0.0;
        }
        Ok(())
    }
}

/// A disturbance of every frame and car-body coordinate and rate and of every series point.
fn body_disturbance(scale: f64) -> State {
    let mut x = [0.0; STATE_COUNT];
    for position in index::FRAME_Y[0]..index::rate(0) {
        let k = position as f64;
        x[position] = scale * 2e-3 * (0.37 * k).sin();
        x[index::rate(position)] = scale * 2e-2 * (0.91 * k).cos();
    }
    let series = index::LATERAL_DAMPER[0];
    for (k, point) in (series..series + 6).enumerate() {
        x[point] = scale * 1e-3 * (1.3 * k as f64).cos();
    }
    x
}

/// Largest rise of `energy` over any interval of the run (max over t of E(t) − min_{s≤t} E(s)),
/// and the largest rise in one step, both relative to the initial energy.
fn energy_rises(samples: &[f64]) -> (f64, f64) {
    let initial = samples[0];
    let mut lowest = initial;
    let (mut interval, mut step) = (0.0f64, 0.0f64);
    for pair in samples.windows(2) {
        lowest = lowest.min(pair[1]);
        interval = interval.max(pair[1] - lowest);
        step = step.max(pair[1] - pair[0]);
    }
    (interval / initial, step / initial)
}

#[test]
fn the_suspension_alone_never_gains_energy() {
    let model = build(&straight());
    let system = HeldWheelsets {
        model: &model,
        inputs: inputs(200.0 * KMH),
    };
    let mut x = body_disturbance(1.0);
    let mut samples = vec![mechanical_energy(&model, &x)];
    let mut start = NormalForceStart::default();
    rk4::integrate(&system, 0.0, &mut x, 5.0, 1e-3, &mut start, |_, x| {
        samples.push(mechanical_energy(&model, x))
    })
    .expect("the held vehicle runs");
    let (interval, step) = energy_rises(&samples);
    // Measured: no rise at all (0); the dampers take 99.98 % of the energy in 5 s.
    assert!(interval <= 1e-9, "energy rose by {interval:e} of E0");
    assert!(step <= 1e-9, "energy rose by {step:e} of E0 in one step");
    let last = samples[samples.len() - 1];
    assert!(
        last < 0.01 * samples[0],
        "the dampers dissipate: {last} J of {} J",
        samples[0]
    );
}

#[test]
fn with_the_normal_forces_the_energy_does_not_grow_beyond_integration_error() {
    // Creep off: μ = 1e-9 bounds every creep force by 1e-9·N (≈ 6e-5 N). The gyroscopic pair
    // stays on (it does no work). Rigid contact: its contact angles and lever arms are those
    // of the constraint z_w(y), φ_w(y). Quasi-elastic contact: its roll and axle height are
    // integrated from its contact angles so that the constraint is workless as well
    // (docs/model.md §10). The amplitudes stay on the tread (below the rigid contact jump at
    // 4.86 mm), where the constraint has no kinks; the rigid jumps at ±0.21 mm are crossed.
    for contact_model in [ContactModel::Rigid, ContactModel::default()] {
        let mut configuration = straight();
        configuration.contact.friction_coefficient = 1e-9;
        configuration.wheelset_geometry.contact_model = contact_model;
        let model = build(&configuration);
        let mut x = body_disturbance(0.3);
        for i in 0..4 {
            x[index::WHEELSET_Y[i]] = [0.6e-3, -0.45e-3, 0.3e-3, 0.9e-3][i];
            x[index::WHEELSET_PSI[i]] = [0.3e-3, -0.15e-3, 0.1e-3, -0.3e-3][i];
            x[index::rate(index::WHEELSET_Y[i])] = 0.006 * (i as f64 - 1.5);
        }
        let mut run = simulation(&model, Integrator::Rk4 { step: 1e-3 }, x, 200.0 * KMH);
        let mut samples = vec![mechanical_energy(&model, &x)];
        let mut largest: f64 = 0.0;
        run.advance_to(5.0, |_, x| {
            samples.push(mechanical_energy(&model, x));
            largest = index::WHEELSET_Y
                .iter()
                .fold(largest, |m, &i| m.max(x[i].abs()));
        })
        .expect("the frictionless vehicle runs");
        let (interval, step) = energy_rises(&samples);
        // Measured (RK4 at 1 ms): rigid 2e-7 over any interval, 1e-7 in one step;
        // quasi-elastic 5.2e-7 and 1.2e-7 (before its roll and height were integrated from
        // its angles: 3.7e-3 and 1.7e-4).
        assert!(
            interval <= 2e-6,
            "{contact_model:?}: energy rose by {interval:e} of E0"
        );
        assert!(
            step <= 1e-6,
            "{contact_model:?}: energy rose by {step:e} of E0 in one step"
        );
        assert!(
            largest > 2e-3 && largest < 4.8e-3,
            "{contact_model:?}: the wheelsets moved on the tread: {largest:e} m"
        );
        let last = samples[samples.len() - 1];
        assert!(
            last < 0.1 * samples[0],
            "{contact_model:?}: the dampers dissipate: {last} J of {} J",
            samples[0]
        );
    }
}

/// Quasi-static states on `configuration`'s curve at `speeds` (m/s, ascending), each Newton
/// solution started from the one before.
fn quasi_static_along(model: &VehicleModel, speeds: &[f64]) -> Vec<State> {
    let mut guess = [0.0; STATE_COUNT];
    speeds
        .iter()
        .map(|&speed| {
            guess = quasi_static_state(model, &inputs(speed), 0.0, &guess)
                .expect("a quasi-static state");
            guess
        })
        .collect()
}

fn mean_wheelset_offset(x: &State) -> f64 {
    index::WHEELSET_Y.iter().map(|&i| x[i]).sum::<f64>() / 4.0
}

#[test]
fn curving_offsets_follow_the_cant_deficiency() {
    let configuration = s1002();
    let model = build(&configuration);
    let curve = *model.track().curve_geometry().expect("the paper's curve");
    let p = model.parameters();
    let gravity = p.gravity;
    // Balance speed √(g·R·tan φ) with sin φ = h/(2·d0): 175.2 km/h for R 6000 m, h 0.06 m.
    let balance = curve.balance_speed(gravity).expect("positive cant");
    let approximate =
        (gravity * curve.radius * curve.superelevation / curve.rail_centre_distance).sqrt();
    assert!((balance / approximate - 1.0).abs() < 1e-3);
    assert!(
        (balance / KMH - 175.2).abs() < 0.5,
        "{} km/h",
        balance / KMH
    );
    let speeds: Vec<f64> = [60.0, 100.0, 140.0]
        .iter()
        .map(|v| v * KMH)
        .chain([balance])
        .chain([210.0, 250.0, 300.0].iter().map(|v| v * KMH))
        .collect();
    let states = quasi_static_along(&model, &speeds);
    let at_balance = states[3];
    let cant = (curve.superelevation / curve.rail_centre_distance).asin();
    let total_mass = p.total_mass();
    let half_length = p.secondary.half_bogie_distance;
    let chord = -half_length * half_length / (2.0 * curve.radius);
    // Car body against the chord of its bogie centres: the lateral deflection of the secondary
    // suspension (y +: outwards, the left rail of this right-hand curve).
    let secondary_deflection = |x: &State| {
        x[index::CARBODY_Y] - 0.5 * (x[index::FRAME_Y[0]] + x[index::FRAME_Y[1]]) - chord
    };
    let mut previous: Option<(f64, f64, f64)> = None;
    for (k, (speed, x)) in speeds.iter().zip(&states).enumerate() {
        let deficiency = curve.cant_deficiency(*speed, gravity);
        // Newton's third law through the suspension: the rails carry the whole unbalanced
        // lateral load M·(V²/R·cos φ − g·sin φ) (contact forces on the wheelsets, +y).
        let diagnostics = model
            .diagnostics(0.0, x, &inputs(*speed))
            .expect("diagnostics");
        let contact_force: f64 = diagnostics
            .wheelsets
            .iter()
            .map(|w| w.left.contact.lateral_force + w.right.contact.lateral_force)
            .sum();
        let unbalanced =
            total_mass * (speed * speed / curve.radius * cant.cos() - gravity * cant.sin());
        assert!(
            (contact_force + unbalanced).abs() < 1e-3 * total_mass * gravity * cant.sin(),
            "{:.0} km/h: rails {contact_force:.1} N against the load {unbalanced:.1} N",
            speed / KMH
        );
        let deflection = secondary_deflection(x);
        let shift = mean_wheelset_offset(x) - mean_wheelset_offset(&at_balance);
        if k == 3 {
            // Measured −0.03 mm.
            assert!(
                deflection.abs() < 0.2e-3,
                "secondary deflection {deflection:e} m at balance"
            );
        } else {
            assert_eq!(
                deflection.signum(),
                deficiency.signum(),
                "{:.0} km/h: {deflection:e}",
                speed / KMH
            );
            assert_eq!(
                shift.signum(),
                deficiency.signum(),
                "{:.0} km/h: {shift:e}",
                speed / KMH
            );
        }
        if let Some((last_deficiency, last_deflection, last_shift)) = previous {
            assert!(deficiency > last_deficiency);
            assert!(deflection > last_deflection, "{:.0} km/h", speed / KMH);
            assert!(shift > last_shift, "{:.0} km/h", speed / KMH);
        }
        previous = Some((deficiency, deflection, shift));
    }
    // At the balance speed the offsets are the speed-independent steering offsets, small
    // against the flange clearance (about 6 mm).
    for i in index::WHEELSET_Y {
        assert!(
            at_balance[i].abs() < 1.5e-3,
            "wheelset {}: {:e} m",
            i + 1,
            at_balance[i]
        );
    }
    // The bogie yaw constraint: each bogie's mean offset against the yaw moment of the
    // secondary longitudinal springs, which turn each bogie towards the car body's heading by
    // k_ψ·l_c/R, k_ψ = 2·k_tx1·d_kh². The moment is balanced by longitudinal creep,
    // 2·f11·d0·(λ·Δy/r0) per wheelset, so the leading bogie runs outwards and the trailing
    // bogie inwards of the vehicle's mean by about Δy = k_ψ·l_c/R · r0 / (4·f11·d0²·λ).
    let bogie_mean =
        |x: &State, n: usize| 0.5 * (x[index::WHEELSET_Y[2 * n]] + x[index::WHEELSET_Y[2 * n + 1]]);
    let split = 0.5 * (bogie_mean(&at_balance, 0) - bogie_mean(&at_balance, 1));
    let mut soft = configuration.clone();
    soft.vehicle.secondary.longitudinal_stiffness *= 1e-3;
    let soft_model = build(&soft);
    let soft_state = quasi_static_state(&soft_model, &inputs(balance), 0.0, &at_balance)
        .expect("a quasi-static state");
    let soft_split = 0.5 * (bogie_mean(&soft_state, 0) - bogie_mean(&soft_state, 1));
    let r0 = model.contact().centred_rolling_radius();
    let d0 = centred_lever_arm(&model);
    let conicity = equivalent_conicity(&model.contact().table().equations_only(), &[0.5e-3], r0)
        .expect("conicity")[0]
        .equivalent_conicity;
    let diagnostics = model
        .diagnostics(0.0, &at_balance, &inputs(balance))
        .expect("diagnostics");
    let normal = diagnostics.wheelsets[0].left.contact.normal_force;
    let [law, _] = model.contact().creep_laws(0.0).expect("creep law");
    let f11 = law.k11 * normal.powf(2.0 / 3.0);
    let yaw_stiffness = 2.0 * p.secondary.longitudinal_stiffness * p.secondary.half_width.powi(2);
    let expected =
        yaw_stiffness * half_length / curve.radius * r0 / (4.0 * f11 * d0 * d0 * conicity);
    // Measured: split 0.42 mm, estimate 0.60 mm, 4e-7 m with k_tx1 divided by 1000.
    assert!(
        split > 0.1e-3,
        "leading bogie outwards of the trailing one: {split:e} m"
    );
    assert!(
        split / expected > 0.5 && split / expected < 2.0,
        "split {split:e} m against the estimate {expected:e} m"
    );
    assert!(
        soft_split.abs() < 0.05 * split,
        "without secondary yaw stiffness: {soft_split:e} m"
    );
}

/// Largest contact angle of any wheel in the state, rad.
fn largest_contact_angle(model: &VehicleModel, x: &State) -> f64 {
    index::WHEELSET_Y.iter().fold(0.0, |m: f64, &i| {
        let c = model
            .contact()
            .lookup(x[i])
            .expect("inside the table")
            .contact;
        m.max(c.left.contact_angle.abs())
            .max(c.right.contact_angle.abs())
    })
}

#[test]
fn below_the_critical_speed_a_disturbance_decays_above_it_a_flange_contact_limit_cycle_grows() {
    // The paper's curve with the default quasi-elastic S1002/UIC60 1:40 pair. On straight
    // track this pair's limit cycles stay on the tread (1.6 mm at 1230 km/h); on the curve the
    // cant deficiency presses the wheelsets outwards, and above the critical speed the limit
    // cycle reaches the flange root.
    let model = build(&s1002());
    let speeds = [360.0 * KMH];
    let states = quasi_static_along(&model, &speeds[..1]);
    let (below, equilibrium) = (speeds[0], states[0]);
    let mut start = equilibrium;
    for i in index::WHEELSET_Y {
        start[i] += 1e-3;
    }
    let mut run = simulation(&model, Integrator::default(), start, below);
    run.advance_to(10.0, |_, _| {})
        .expect("runs below the critical speed");
    let rest = index::WHEELSET_Y.iter().fold(0.0f64, |m, &i| {
        m.max((run.state()[i] - equilibrium[i]).abs())
    });
    assert!(rest < 1e-5, "1 mm decays to {rest:e} m at 360 km/h");

    // Above it, from the zero state with every wheelset 3 mm outwards (Newton's method finds
    // no quasi-static state this far above the critical speed from a zero guess).
    let above = 650.0 * KMH;
    let mut start = [0.0; STATE_COUNT];
    for i in index::WHEELSET_Y {
        start[i] = 3e-3;
    }
    let mut run = simulation(&model, Integrator::default(), start, above);
    let (mut times, mut lateral) = (Vec::new(), Vec::new());
    let mut angle: f64 = 0.0;
    // The flange-root cycle settles within about 8 s (measured half peak-to-peak per 2 s:
    // 2.00, 0.27, 1.61, 1.61, 1.43, then 1.46 ± 2 % mm).
    run.advance_to(20.0, |t, x| {
        if t > 8.0 {
            times.push(t);
            lateral.push(x[index::WHEELSET_Y[0]]);
            angle = angle.max(largest_contact_angle(&model, x));
        }
    })
    .expect("the limit cycle stays on the rails");
    let half = times.len() / 2;
    let early = analyse(&times[..half], &lateral[..half]);
    let late = analyse(&times[half..], &lateral[half..]);
    assert!(
        late.half_peak_to_peak > 1e-3,
        "amplitude {:e} m",
        late.half_peak_to_peak
    );
    assert!(
        (late.half_peak_to_peak / early.half_peak_to_peak - 1.0).abs() < 0.05,
        "bounded: {:e} m then {:e} m",
        early.half_peak_to_peak,
        late.half_peak_to_peak
    );
    // Tread contact angles of this pair stay below 0.11 rad up to 4 mm; the flange flank
    // is at about 1.2 rad (70°).
    assert!(angle > 1.0, "largest contact angle {angle} rad");
}

/// Peak |y| of wheelset 1 in the windows [2, 4] s and [14, 16] s from a 0.1 mm disturbance.
fn early_and_late_peaks(model: &Arc<VehicleModel>, speed: f64) -> (f64, f64) {
    let mut start = [0.0; STATE_COUNT];
    start[index::WHEELSET_Y[0]] = 1e-4;
    let mut run = simulation(model, Integrator::default(), start, speed);
    let (mut early, mut late) = (0.0f64, 0.0f64);
    run.advance_to(16.0, |t, x| {
        let y = x[index::WHEELSET_Y[0]].abs();
        if (2.0..4.0).contains(&t) {
            early = early.max(y);
        } else if t >= 14.0 {
            late = late.max(y);
        }
    })
    .expect("runs");
    (early, late)
}

#[test]
fn the_linear_critical_speed_is_where_small_disturbances_stop_decaying() {
    let model = build(&straight());
    let (critical, mode) = linear_critical_speed(
        &model,
        0.0,
        (300.0 * KMH, 1200.0 * KMH),
        50.0 * KMH,
        0.1 * KMH,
        1.0,
    )
    .expect("eigenvalues")
    .expect("a critical speed below 1200 km/h");
    // Speed step of the simulations: 5 km/h on either side. Measured: the peak falls to 0.54
    // of its value in 12 s 5 km/h below, and rises 1.9-fold 5 km/h above (769.5 km/h, 9.2 Hz).
    let step = 5.0 * KMH;
    let (early, late) = early_and_late_peaks(&model, critical - step);
    assert!(
        late < 0.8 * early,
        "{:.1} km/h: {early:e} → {late:e} m",
        (critical - step) / KMH
    );
    let (early, late) = early_and_late_peaks(&model, critical + step);
    assert!(
        late > 1.25 * early,
        "{:.1} km/h: {early:e} → {late:e} m",
        (critical + step) / KMH
    );
    assert!(
        mode.frequency() > 5.0,
        "bogie hunting, {} Hz",
        mode.frequency()
    );
}

#[test]
fn rk4_at_two_steps_and_dormand_prince_agree_over_five_seconds_of_a_limit_cycle() {
    // Straight track at 1000 km/h, above the critical speed: a 1.3 mm limit cycle at 9 Hz.
    let model = build(&straight());
    let speed = 1000.0 * KMH;
    let mut start = [0.0; STATE_COUNT];
    start[index::WHEELSET_Y[0]] = 3e-3;
    let mut settle = simulation(&model, Integrator::default(), start, speed);
    settle.advance_to(10.0, |_, _| {}).expect("settles");
    let on_cycle = *settle.state();
    let tight = Tolerances {
        relative: 1e-10,
        absolute: 1e-13,
        max_step: 1e-3,
        min_step: 1e-12,
    };
    let histories: Vec<Vec<f64>> = [
        Integrator::Rk4 { step: 1e-3 },
        Integrator::Rk4 { step: 5e-4 },
        Integrator::DormandPrince { tolerances: tight },
    ]
    .into_iter()
    .map(|integrator| {
        let mut run = simulation(&model, integrator, on_cycle, speed);
        (1..=500)
            .map(|k| {
                run.advance_to(0.01 * k as f64, |_, _| {}).expect("runs");
                run.state()[index::WHEELSET_Y[0]]
            })
            .collect()
    })
    .collect();
    let reference = &histories[2];
    let amplitude = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(amplitude > 1e-3, "on the limit cycle: {amplitude:e} m");
    let difference = |history: &[f64]| {
        history
            .iter()
            .zip(reference)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
            / amplitude
    };
    let (coarse, fine) = (difference(&histories[0]), difference(&histories[1]));
    // Stated tolerance: 1e-3 of the amplitude over 5 s (measured 4.7e-5 at 1 ms, 8.1e-6 at
    // 0.5 ms), and the error falls with the step.
    assert!(coarse < 1e-3, "RK4 1 ms: {coarse:e} of the amplitude");
    assert!(fine < 1e-3, "RK4 0.5 ms: {fine:e} of the amplitude");
    assert!(fine < coarse / 3.0, "RK4 converges: {coarse:e} → {fine:e}");
}

/// Klingel's kinematic frequency v/(2π·√(r0·d0/λe)), Hz.
fn klingel_frequency(speed: f64, r0: f64, d0: f64, conicity: f64) -> f64 {
    speed / (2.0 * PI * (r0 * d0 / conicity).sqrt())
}

#[test]
fn a_free_wheelset_oscillates_at_klingels_frequency() {
    // The vehicle with every primary element at 1 N/m and no primary damping: four free
    // wheelsets, each under the constant axle-box load 2·P_p (the frames carry their weight on
    // the preloads), guided only by creep and gravity. Wheelset 1 starts 0.5 mm off centre.
    let mut configuration = straight();
    let primary = &mut configuration.vehicle.primary;
    primary.longitudinal_stiffness = 1.0;
    primary.lateral_stiffness = 1.0;
    primary.vertical_stiffness = 1.0;
    primary.vertical_damping = 0.0;
    let model = build(&configuration);
    let r0 = model.contact().centred_rolling_radius();
    let d0 = centred_lever_arm(&model);
    let speed = 20.0 * KMH;
    let mut start = [0.0; STATE_COUNT];
    start[index::WHEELSET_Y[0]] = 0.5e-3;
    let mut run = simulation(&model, Integrator::default(), start, speed);
    let (mut times, mut lateral, mut rail_level) = (Vec::new(), Vec::new(), Vec::new());
    run.advance_to(6.0, |t, x| {
        let y = x[index::WHEELSET_Y[0]];
        let roll = model
            .contact()
            .lookup(y)
            .expect("on the table")
            .contact
            .roll;
        times.push(t);
        lateral.push(y);
        rail_level.push(y + r0 * roll);
    })
    .expect("the free wheelset runs");
    let motion = analyse(&times, &lateral);
    let frequency = 1.0 / motion.period.expect("several cycles");
    // λe of the contact module at the amplitude of the motion in the rail-level coordinate.
    let amplitude = analyse(&times, &rail_level).half_peak_to_peak;
    let conicity = equivalent_conicity(&model.contact().table().equations_only(), &[amplitude], r0)
        .expect("conicity")[0]
        .equivalent_conicity;
    let klingel = klingel_frequency(speed, r0, d0, conicity);
    // Measured 0.725 Hz against 0.726 Hz (0.13 %).
    assert!(
        (frequency / klingel - 1.0).abs() < 0.02,
        "{frequency} Hz against Klingel's {klingel} Hz (λe {conicity})"
    );
}

#[test]
fn at_low_speed_the_kinematic_modes_lie_between_the_rigid_bogie_and_the_free_wheelset() {
    // Rigid-bogie kinematic frequency f_k/√(1 + (l_t/d0)²) (Wickens; Knothe & Stichel, Rail
    // Vehicle Dynamics, 2017, §6). The kinematic modes are those whose frequency moves with
    // the speed; the car-body modes do not.
    let model = build(&straight());
    let r0 = model.contact().centred_rolling_radius();
    let d0 = centred_lever_arm(&model);
    let conicity = equivalent_conicity(&model.contact().table().equations_only(), &[0.2e-3], r0)
        .expect("conicity")[0]
        .equivalent_conicity;
    let half_wheelbase = model.parameters().primary.half_wheelbase;
    let frequencies = |speed: f64| -> Vec<f64> {
        let equilibrium = quasi_static_state(&model, &inputs(speed), 0.0, &[0.0; STATE_COUNT])
            .expect("equilibrium");
        linear_modes(&model, &inputs(speed), &equilibrium)
            .expect("modes")
            .iter()
            .map(|m| m.frequency())
            .filter(|&f| f > 0.05)
            .collect()
    };
    let speed = 20.0 * KMH;
    let at_half_speed = frequencies(0.5 * speed);
    let klingel = klingel_frequency(speed, r0, d0, conicity);
    let bogie = klingel / (1.0 + (half_wheelbase / d0).powi(2)).sqrt();
    let kinematic: Vec<f64> = frequencies(speed)
        .into_iter()
        .filter(|&f| f < 2.0 * klingel)
        .filter(|&f| at_half_speed.iter().all(|&g| (g / f - 1.0).abs() > 0.03))
        .collect();
    // Measured 0.589 and 0.602 Hz between 0.514 and 0.727 Hz.
    assert!(
        !kinematic.is_empty(),
        "no speed-dependent mode below {} Hz",
        2.0 * klingel
    );
    for f in kinematic {
        assert!(
            f > bogie && f < klingel,
            "{f} Hz outside ({bogie}, {klingel}) Hz"
        );
    }
}

#[test]
fn bad_inputs_stop_a_run_before_its_first_step() {
    let model = build(&straight());
    let rest = [0.0; STATE_COUNT];
    let refused = |start: State, inputs: Inputs, what: &str| {
        let mut run = Simulation::new(
            Arc::clone(&model),
            Integrator::default(),
            start,
            0.0,
            inputs,
        )
        .expect("the settings are valid");
        let mut steps = 0;
        let failure = run.advance_to(0.1, |_, _| steps += 1).expect_err("refused");
        assert_eq!(steps, 0, "{what}: no step was taken");
        assert_eq!(run.time(), 0.0, "{what}");
        assert!(
            run.state()
                .iter()
                .zip(&start)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "{what}: the state is kept"
        );
        failure.to_string()
    };
    let message = refused(rest, inputs(0.0), "zero speed");
    assert!(
        message.contains("speed") && message.contains("> 0"),
        "{message}"
    );
    let message = refused(rest, inputs(f64::NAN), "NaN speed");
    assert!(message.contains("speed"), "{message}");
    let windy = Inputs {
        crosswind: f64::NAN,
        ..inputs(50.0)
    };
    let message = refused(rest, windy, "NaN crosswind");
    assert!(message.contains("crosswind"), "{message}");
    let mut state = rest;
    state[index::rate(index::CARBODY_PSI)] = f64::NAN;
    let message = refused(state, inputs(50.0), "NaN state");
    assert!(message.contains("carbody.psi_dot"), "{message}");
    // Settings and parameters are refused when they are made.
    let nan_step = Simulation::new(
        Arc::clone(&model),
        Integrator::Rk4 { step: f64::NAN },
        rest,
        0.0,
        inputs(50.0),
    );
    assert!(matches!(nan_step, Err(SimulationFailure::Setting(_))));
    let mut configuration = straight();
    configuration.vehicle.car_body.mass = f64::NAN;
    let error = configuration
        .build_model(&current_directory())
        .expect_err("NaN mass");
    assert!(error.contains("car_body.mass"), "{error}");
    let mut configuration = straight();
    configuration.contact.friction_coefficient = 0.0;
    let error = configuration
        .build_model(&current_directory())
        .expect_err("no friction");
    assert!(error.contains("friction"), "{error}");
}

#[test]
fn a_simulation_step_allocates_nothing() {
    let model = build(&s1002());
    let speed = 300.0 * KMH;
    let mut start =
        quasi_static_state(&model, &inputs(speed), 0.0, &[0.0; STATE_COUNT]).expect("equilibrium");
    start[index::WHEELSET_Y[0]] += 1e-3;
    for integrator in [
        Integrator::Rk4 { step: 1e-3 },
        Integrator::DormandPrince {
            tolerances: Tolerances::default(),
        },
    ] {
        let mut run = simulation(&model, integrator, start, speed);
        let mut steps = 0u64;
        COUNTING.with(|counting| counting.set(true));
        let before = ALLOCATIONS.with(Cell::get);
        let result = run.advance_to(1.0, |_, _| steps += 1);
        let allocations = ALLOCATIONS.with(Cell::get) - before;
        COUNTING.with(|counting| counting.set(false));
        result.expect("runs");
        assert!(steps > 100, "{integrator:?}: {steps} steps");
        assert_eq!(
            allocations, 0,
            "{integrator:?}: {allocations} allocations in {steps} steps"
        );
    }
}
