//! The vehicle: parameters, state layout, equations of motion (Appendix A).

pub mod instruction_set;
#[cfg(target_arch = "x86_64")]
pub(crate) mod lanes;
pub mod model;
pub mod parameters;
pub mod rails;
pub mod safety;
pub mod state;
pub mod suspension;
pub mod wheel_rail;
pub mod wheelset;
