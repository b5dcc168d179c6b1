//! A wheelset on displaced rails: the contact of each wheel at its position relative to its own
//! rail, and the roll and vertical motion that the rails impose on the wheelset.
//!
//! The contact table describes a wheelset at lateral displacement u on rails in their design
//! position. On an irregular track the left and right rails stand at `y_L`, `z_L` and `y_R`,
//! `z_R` (track frame, [`RailMotion`]), so the left wheel meets its rail at `u_L = y_w − y_L`
//! and the right wheel at `u_R = y_w − y_R`: each wheel's contact geometry (rolling radius,
//! contact angle, contact point, curvatures, creep law) is that of the table's own side at its
//! own relative position.
//!
//! The roll φ_w and the axle height H of the wheelset follow from the heights of its two axle
//! ends, each set by its own wheel on its own rail. In the table at displacement u the left end
//! stands at `e_L(u) = H(u) + b·φ(u)` and the right end at `e_R(u) = H(u) − b·φ(u)`, b the
//! lateral distance of the tape circles from the centre (for coned wheels `e_L`, `e_R` are the
//! two rolling radii, each a function of its own wheel's position alone). On the displaced
//! rails
//!
//! ```text
//! H   = ½·(e_L(u_L) + e_R(u_R)) + ½·(z_L + z_R)
//! φ_w = (e_L(u_L) − e_R(u_R)) / (2b) + (z_L − z_R) / (2b)
//! ```
//!
//! which is the table's H(u) and φ(u) when the rails are only shifted together (u_L = u_R):
//! alignment is exact, a gauge deviation is treated to first order in its effect on each wheel
//! (the two wheels' geometry interacts only through φ_w, small), and level and cross level
//! lift and roll the wheelset rigidly. The rates and accelerations follow by differentiating
//! in time with `u̇_σ = ẏ_w − ẏ_σ`: the terms proportional to ẏ_w and ÿ_w keep the form of the
//! table's (their coefficients are the slopes `½(e_L' + e_R')` and `(e_L' − e_R')/(2b)`), the
//! rest is `RailKinematics`.

use super::wheel_rail::{CreepLaw, InvalidSample, WheelRailContact};
use super::wheelset::RailKinematics;
use crate::contact::solution::WheelsetContact;
use crate::contact::table::{ContactLookup, OutOfTable};
use crate::irregularity::along_track::RailMotion;

/// The contact of a wheelset on displaced rails.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ContactOnRails {
    /// The contact: each side from its own relative position, the roll and axle height (with
    /// their slopes in y_w) from both; the second derivatives are zero, their terms are in
    /// `kinematics`.
    pub lookup: ContactLookup,
    /// The parts of the roll and vertical motion that the rails' motion imposes.
    pub kinematics: RailKinematics,
    /// The position of the left and right wheel relative to its rail, u_L and u_R, m.
    pub relative: [f64; 2],
}

/// The contact of the wheelset at lateral displacement `y` moving at `y_rate` on the rails
/// `rails` (see the module documentation), written into `on_rails`; outside the table an
/// error for the wheel that left it (its relative position).
#[inline(always)]
pub(crate) fn lookup_on_rails(
    contact: &WheelRailContact,
    y: f64,
    y_rate: f64,
    rails: &RailMotion,
    on_rails: &mut ContactOnRails,
) -> Result<(), OutOfTable> {
    let (position, velocity, acceleration) =
        (&rails.position, &rails.velocity, &rails.acceleration);
    let relative = [y - position.left_lateral, y - position.right_lateral];
    let wheels = contact.lookup_wheels(relative)?;
    let inverse_span = contact.inverse_tape_circle_span();
    let [[left_end, left_slope, left_curvature], [right_end, right_slope, right_curvature]] =
        wheels.ends;
    let rate = [
        y_rate - velocity.left_lateral,
        y_rate - velocity.right_lateral,
    ];
    // The ends' accelerations without the ÿ_w terms.
    let left_acceleration =
        -left_slope * acceleration.left_lateral + left_curvature * rate[0] * rate[0];
    let right_acceleration =
        -right_slope * acceleration.right_lateral + right_curvature * rate[1] * rate[1];
    let left_rate = -left_slope * velocity.left_lateral;
    let right_rate = -right_slope * velocity.right_lateral;

    on_rails.lookup = ContactLookup {
        contact: WheelsetContact {
            lateral_displacement: y,
            roll: (left_end - right_end + position.left_vertical - position.right_vertical)
                * inverse_span,
            axle_height: 0.5
                * (left_end + right_end + position.left_vertical + position.right_vertical),
            left: wheels.sides[0],
            right: wheels.sides[1],
        },
        height_derivatives: [0.5 * (left_slope + right_slope), 0.0],
        roll_derivatives: [(left_slope - right_slope) * inverse_span, 0.0],
    };
    on_rails.kinematics = RailKinematics {
        vertical_rate: 0.5
            * (left_rate + right_rate + velocity.left_vertical + velocity.right_vertical),
        roll_rate: (left_rate - right_rate + velocity.left_vertical - velocity.right_vertical)
            * inverse_span,
        vertical_acceleration: 0.5
            * (left_acceleration
                + right_acceleration
                + acceleration.left_vertical
                + acceleration.right_vertical),
        roll_acceleration: (left_acceleration - right_acceleration + acceleration.left_vertical
            - acceleration.right_vertical)
            * inverse_span,
        rail_vertical_rate: [velocity.left_vertical, velocity.right_vertical],
    };
    on_rails.relative = relative;
    Ok(())
}

/// The creep laws of the left and right wheel at their positions `relative` on their rails.
#[inline(always)]
pub(crate) fn creep_laws_on_rails(
    contact: &WheelRailContact,
    relative: [f64; 2],
) -> Result<[CreepLaw; 2], InvalidSample> {
    if relative[1] == relative[0] {
        return contact.creep_laws(relative[0]);
    }
    Ok([
        contact.creep_law(relative[0], 0)?,
        contact.creep_law(relative[1], 1)?,
    ])
}
