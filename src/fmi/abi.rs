//! The C types of the FMI 2.0 ABI: `fmi2TypesPlatform.h` and the callback types of
//! `fmi2FunctionTypes.h` (FMI 2.0.4 §2.1.2, §2.1.5). A leaf module: [`ffi`](super::ffi),
//! `instance` and `logging` build on it, it imports none
//! of them.

use std::ffi::{c_char, c_int, c_uint, c_void};

/// fmi2Component: pointer to an FMU instance.
pub type Fmi2Component = *mut c_void;
/// fmi2ComponentEnvironment: the master's pointer, passed back to the logger.
pub type Fmi2ComponentEnvironment = *mut c_void;
/// fmi2FMUstate: pointer to a stored FMU state.
pub type Fmi2FmuState = *mut c_void;
/// fmi2ValueReference.
pub type Fmi2ValueReference = c_uint;
/// fmi2Real.
pub type Fmi2Real = f64;
/// fmi2Integer.
pub type Fmi2Integer = c_int;
/// fmi2Boolean (fmi2True = 1, fmi2False = 0).
pub type Fmi2Boolean = c_int;
/// fmi2Char.
pub type Fmi2Char = c_char;
/// fmi2String: NUL-terminated UTF-8.
pub type Fmi2String = *const Fmi2Char;
/// fmi2Byte.
pub type Fmi2Byte = c_char;
/// fmi2True.
pub const FMI2_TRUE: Fmi2Boolean = 1;
/// fmi2False.
pub const FMI2_FALSE: Fmi2Boolean = 0;
/// fmi2Type value fmi2ModelExchange.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
/// fmi2Type value fmi2CoSimulation.
pub const FMI2_CO_SIMULATION: c_int = 1;
/// fmi2StatusKind fmi2DoStepStatus.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
/// fmi2StatusKind fmi2PendingStatus.
pub const FMI2_PENDING_STATUS: c_int = 1;
/// fmi2StatusKind fmi2LastSuccessfulTime.
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
/// fmi2StatusKind fmi2Terminated.
pub const FMI2_TERMINATED: c_int = 3;

/// fmi2Status.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi2Status {
    /// All well.
    Ok = 0,
    /// Things are not quite right, the computation can go on.
    Warning = 1,
    /// The step was computed only in part / information not available.
    Discard = 2,
    /// The call failed.
    Error = 3,
    /// The instance is broken.
    Fatal = 4,
    /// Asynchronous step pending (never returned by this FMU).
    Pending = 5,
}

/// fmi2CallbackLogger (C-variadic, printf-like message).
pub type Fmi2CallbackLogger = unsafe extern "C" fn(
    Fmi2ComponentEnvironment,
    Fmi2String,
    Fmi2Status,
    Fmi2String,
    Fmi2String,
    ...
);
/// fmi2CallbackAllocateMemory.
pub type Fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// fmi2CallbackFreeMemory.
pub type Fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// fmi2StepFinished.
pub type Fmi2StepFinished = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status);

/// fmi2CallbackFunctions. Only `logger` is used (required); the memory callbacks may be NULL
/// because the FMU declares canNotUseMemoryManagementFunctions, `stepFinished` because steps
/// are synchronous.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct Fmi2CallbackFunctions {
    /// Logger.
    pub logger: Option<Fmi2CallbackLogger>,
    /// allocateMemory (unused).
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    /// freeMemory (unused).
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    /// stepFinished (unused).
    pub step_finished: Option<Fmi2StepFinished>,
    /// Passed back to the logger.
    pub component_environment: Fmi2ComponentEnvironment,
}
