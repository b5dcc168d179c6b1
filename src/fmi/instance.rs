//! One FMU instance: the Co-Simulation state machine of FMI 2.0.4 §4.2.4, variable access with
//! the causality/variability rules, fmi2DoStep, status queries and FMU states.
//!
//! Everything here works on Rust values; [`ffi`](super::ffi) turns the C arguments into them
//! (NULL checks, slices) and catches panics.
//!
//! Errors and the state machine: an fmi2Error caused by the caller (a call in the wrong state, a
//! NULL pointer, an unknown value reference, a variable that may not be set now, NaN, h ≤ 0, a
//! wrong communication point) is detected before anything is changed, so the instance stays in
//! its state and usable, as the Reference FMUs do for illegal call sequences; the standard
//! (§2.1.3) lets the master recover only with fmi2SetFMUstate or fmi2Reset, which also works. An
//! fmi2Error reported by the model itself (initialization or a step failed) moves the instance to
//! the state `error`, from which only getters (for debugging), FMU-state functions, fmi2Reset and
//! fmi2FreeInstance are allowed. A caught panic moves it to `fatal`: only fmi2FreeInstance (and
//! the two version queries) remain.

use std::collections::HashSet;
use std::ffi::{c_char, CString};
use std::path::PathBuf;
use std::ptr::NonNull;

use super::abi::{Fmi2FmuState, Fmi2Status};
use super::bytes::{ByteReader, ByteWriter};
use super::logging::{Logger, LOG_DISCARD, LOG_FATAL, LOG_WARNING};
use super::model::{
    Causality, CoSimModel, Experiment, Initial, ModelError, ModelLog, ModelMessageLevel,
    StepOutcome, Variability, Variable, VariableType,
};
use super::table::VariableTable;

/// Tag at the start of every instance allocation (detects foreign pointers passed as fmi2Component).
pub(crate) const INSTANCE_TAG: u64 = u64::from_le_bytes(*b"RHFMI2IN");
/// Why an fmi2FMUstate is refused that is not one of the instance's live states.
const NOT_A_LIVE_STATE: &str = "FMUstate is not a live FMU state of this instance (it was freed already, was made by another instance, or is no FMU state); states move between instances through fmi2SerializeFMUstate and fmi2DeSerializeFMUstate";
/// First bytes of a serialised FMU state.
const STATE_MAGIC: [u8; 8] = *b"RHFMI2ST";
/// Layout version of the serialised FMU state.
const STATE_FORMAT_VERSION: u32 = 1;
/// magic (8) + format version (4) + GUID hash (8) + payload length (8) + payload CRC-32 (4).
const STATE_HEADER_LENGTH: usize = 32;
/// Relative tolerance of the communication-point check: |tc − t| ≤ 1e-9·max(1, |t|). Masters
/// that accumulate t += h lose about one ulp per step; 1e-9 relative covers 10^6 steps with room
/// to spare while still catching a master that skipped or repeated a step.
pub(crate) const TIME_TOLERANCE: f64 = 1e-9;

/// States of the Co-Simulation state machine (FMI 2.0.4 §4.2.4). `stepInProgress` and
/// `stepCanceled` are never entered because fmi2DoStep is synchronous (canRunAsynchronuously =
/// false), so they are not represented.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    const ALL: [Phase; 7] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepFailed,
        Phase::Terminated,
        Phase::Error,
        Phase::Fatal,
    ];

    pub(crate) fn name(self) -> &'static str {
        match self {
            Self::Instantiated => "instantiated",
            Self::InitializationMode => "initializationMode",
            Self::StepComplete => "stepComplete",
            Self::StepFailed => "stepFailed",
            Self::Terminated => "terminated",
            Self::Error => "error",
            Self::Fatal => "fatal",
        }
    }

    fn code(self) -> u8 {
        Self::ALL
            .iter()
            .position(|phase| *phase == self)
            .unwrap_or(0) as u8
    }

    fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(usize::from(code)).copied()
    }
}

/// A set of phases (bit mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PhaseSet(u8);

impl PhaseSet {
    pub(crate) const fn of(phases: &[Phase]) -> Self {
        let mut bits = 0u8;
        let mut index = 0;
        while index < phases.len() {
            bits |= 1 << phases[index] as u8;
            index += 1;
        }
        Self(bits)
    }

    pub(crate) fn contains(self, phase: Phase) -> bool {
        self.0 & (1 << phase as u8) != 0
    }

    /// The set with `phase` added.
    pub(crate) const fn with(self, phase: Phase) -> Self {
        Self(self.0 | 1 << phase as u8)
    }

    fn describe(self) -> String {
        let names: Vec<&str> = Phase::ALL
            .iter()
            .filter(|phase| self.contains(**phase))
            .map(|phase| phase.name())
            .collect();
        if names.is_empty() {
            "no state of this FMU".to_string()
        } else {
            names.join(", ")
        }
    }
}

/// The states in which each function may be called (FMI 2.0.4 §4.2.4 table, as in the
/// Reference FMUs). Deviation: fmi2FreeInstance is accepted in `fatal` as well, so that the
/// memory of a broken instance can always be released.
pub(crate) mod allowed {
    use super::{Phase as P, PhaseSet};

    const ALL_BUT_FATAL: PhaseSet = PhaseSet::of(&[
        P::Instantiated,
        P::InitializationMode,
        P::StepComplete,
        P::StepFailed,
        P::Terminated,
        P::Error,
    ]);
    pub(crate) const SET_DEBUG_LOGGING: PhaseSet = ALL_BUT_FATAL;
    pub(crate) const SETUP_EXPERIMENT: PhaseSet = PhaseSet::of(&[P::Instantiated]);
    pub(crate) const ENTER_INITIALIZATION_MODE: PhaseSet = PhaseSet::of(&[P::Instantiated]);
    pub(crate) const EXIT_INITIALIZATION_MODE: PhaseSet = PhaseSet::of(&[P::InitializationMode]);
    pub(crate) const TERMINATE: PhaseSet = PhaseSet::of(&[P::StepComplete, P::StepFailed]);
    pub(crate) const RESET: PhaseSet = ALL_BUT_FATAL;
    pub(crate) const GET: PhaseSet = PhaseSet::of(&[
        P::InitializationMode,
        P::StepComplete,
        P::StepFailed,
        P::Terminated,
        P::Error,
    ]);
    pub(crate) const SET: PhaseSet =
        PhaseSet::of(&[P::Instantiated, P::InitializationMode, P::StepComplete]);
    pub(crate) const FMU_STATE: PhaseSet = ALL_BUT_FATAL;
    pub(crate) const DIRECTIONAL_DERIVATIVE: PhaseSet = GET;
    pub(crate) const SET_REAL_INPUT_DERIVATIVES: PhaseSet =
        PhaseSet::of(&[P::Instantiated, P::InitializationMode, P::StepComplete]);
    pub(crate) const GET_REAL_OUTPUT_DERIVATIVES: PhaseSet =
        PhaseSet::of(&[P::StepComplete, P::StepFailed, P::Terminated, P::Error]);
    pub(crate) const DO_STEP: PhaseSet = PhaseSet::of(&[P::StepComplete]);
    /// fmi2CancelStep is allowed only in stepInProgress, which this synchronous FMU never enters.
    pub(crate) const CANCEL_STEP: PhaseSet = PhaseSet::of(&[]);
    pub(crate) const GET_STATUS: PhaseSet =
        PhaseSet::of(&[P::StepComplete, P::StepFailed, P::Terminated]);
}

/// Worst of two statuses (OK < Warning < Discard < Error < Fatal): the one combinator used
/// wherever several results make one return value.
pub(crate) fn worst(first: Fmi2Status, second: Fmi2Status) -> Fmi2Status {
    fn rank(status: Fmi2Status) -> u8 {
        match status {
            Fmi2Status::Ok => 0,
            Fmi2Status::Warning => 1,
            Fmi2Status::Pending => 2,
            Fmi2Status::Discard => 3,
            Fmi2Status::Error => 4,
            Fmi2Status::Fatal => 5,
        }
    }
    if rank(second) > rank(first) {
        second
    } else {
        first
    }
}

/// Everything an FMU state captures: the model and the layer's simulation bookkeeping.
#[derive(Clone)]
pub(crate) struct InstanceState<M> {
    model: M,
    phase: Phase,
    experiment: Experiment,
    time: f64,
    last_successful_time: f64,
    terminate_requested: bool,
    needs_initialize: bool,
}

impl<M> InstanceState<M> {
    fn fresh(model: M) -> Self {
        Self {
            model,
            phase: Phase::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            terminate_requested: false,
            needs_initialize: true,
        }
    }
}

/// An FMU state handed to the master as fmi2FMUstate.
pub(crate) struct StateBox<M> {
    simulation: InstanceState<M>,
    serialized: Option<Vec<u8>>,
}

/// The FMU states an instance has handed out (fmi2GetFMUstate, fmi2DeSerializeFMUstate) and
/// not yet freed; they belong to the instance and are freed with it at the latest.
///
/// An fmi2FMUstate is accepted only if its address is one of these: the pointer is compared,
/// never read, so a state freed before, a state of another instance or a pointer that is no
/// state at all is refused without touching memory the layer may no longer own. A pointer is
/// only an address, though: once the master has freed a state, the instance may hand out a new
/// state at the same address, and a second free of the stale copy then frees the new state, as
/// nothing can tell the two apart.
pub(crate) struct FmuStates<M> {
    live: HashSet<NonNull<StateBox<M>>>,
}

impl<M> FmuStates<M> {
    fn new() -> Self {
        Self {
            live: HashSet::new(),
        }
    }

    /// Hands out `state`: a new allocation, registered as live.
    fn adopt(&mut self, state: StateBox<M>) -> NonNull<StateBox<M>> {
        let pointer = NonNull::from(Box::leak(Box::new(state)));
        self.live.insert(pointer);
        pointer
    }

    /// The live state at `address`, if there is one.
    fn find(&self, address: Fmi2FmuState) -> Option<NonNull<StateBox<M>>> {
        let pointer = NonNull::new(address.cast::<StateBox<M>>())?;
        self.live.contains(&pointer).then_some(pointer)
    }

    /// Frees the live state at `address`; false (and nothing happens) if there is none.
    fn free(&mut self, address: Fmi2FmuState) -> bool {
        let Some(pointer) = self.find(address) else {
            return false;
        };
        self.live.remove(&pointer);
        // SAFETY: every live pointer comes from `Box::leak` in `adopt` and leaves the set here
        // or in `drop`, so it is freed exactly once.
        drop(unsafe { Box::from_raw(pointer.as_ptr()) });
        true
    }
}

impl<M> Drop for FmuStates<M> {
    fn drop(&mut self) {
        for pointer in self.live.drain() {
            // SAFETY: as in `free`: a live pointer from `adopt`, freed once.
            drop(unsafe { Box::from_raw(pointer.as_ptr()) });
        }
    }
}

/// The type of access an fmi2Get/fmi2Set function provides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Access {
    Real,
    Integer,
    Boolean,
    String,
}

impl Access {
    fn name(self) -> &'static str {
        match self {
            Self::Real => "Real",
            Self::Integer => "Integer",
            Self::Boolean => "Boolean",
            Self::String => "String",
        }
    }

    fn accepts(self, variable_type: &VariableType) -> bool {
        matches!(
            (self, variable_type),
            (Self::Real, VariableType::Real)
                | (
                    Self::Integer,
                    VariableType::Integer | VariableType::Enumeration(_)
                )
                | (Self::Boolean, VariableType::Boolean)
                | (Self::String, VariableType::String)
        )
    }
}

/// In which states a variable may be set (FMI 2.0.4 §4.2.4, notes to the table):
/// instantiated — variability ≠ constant with initial exact or approx, and inputs;
/// initializationMode — variability ≠ constant with initial exact, and inputs;
/// stepComplete — inputs and tunable parameters.
pub(crate) fn settable_phases(variable: &Variable) -> PhaseSet {
    let initial = variable.effective_initial();
    let is_input = variable.causality == Causality::Input;
    let not_constant = variable.variability != Variability::Constant;
    // Checked on every value set: a set of bits, no allocation.
    let mut phases = PhaseSet::of(&[]);
    if is_input || (not_constant && matches!(initial, Some(Initial::Exact | Initial::Approx))) {
        phases = phases.with(Phase::Instantiated);
    }
    if is_input || (not_constant && initial == Some(Initial::Exact)) {
        phases = phases.with(Phase::InitializationMode);
    }
    if is_input
        || (variable.causality == Causality::Parameter
            && variable.variability == Variability::Tunable)
    {
        phases = phases.with(Phase::StepComplete);
    }
    phases
}

fn describe(variable: &Variable) -> String {
    format!(
        "'{}' (vr {}, {} {} {})",
        variable.name,
        variable.value_reference,
        variable.causality.as_str(),
        variable.variability.as_str(),
        variable.variable_type.as_str()
    )
}

/// One FMU instance. `#[repr(C)]` keeps the tag at offset 0.
#[repr(C)]
pub(crate) struct Instance<M: CoSimModel> {
    pub(crate) tag: u64,
    pub(crate) logger: Logger,
    table: VariableTable,
    guid_hash: u64,
    resource_dir: Option<PathBuf>,
    simulation: InstanceState<M>,
    strings: Vec<CString>,
    states: FmuStates<M>,
}

impl<M: CoSimModel> Instance<M> {
    pub(crate) fn new(
        logger: Logger,
        table: VariableTable,
        guid_hash: u64,
        resource_dir: Option<PathBuf>,
        model: M,
    ) -> Self {
        Self {
            tag: INSTANCE_TAG,
            logger,
            table,
            guid_hash,
            resource_dir,
            simulation: InstanceState::fresh(model),
            strings: Vec::new(),
            states: FmuStates::new(),
        }
    }

    /// Checks the state machine; logs "… called in state X; allowed in: …" otherwise.
    pub(crate) fn allowed(&self, function: &str, phases: PhaseSet) -> bool {
        let phase = self.simulation.phase;
        if phases.contains(phase) {
            return true;
        }
        let hint = if phases == allowed::CANCEL_STEP {
            "stepInProgress, which is never entered because fmi2DoStep is synchronous".to_string()
        } else {
            phases.describe()
        };
        self.logger.error(&format!(
            "{function} called in state {}; allowed in: {hint}",
            phase.name()
        ));
        false
    }

    /// After a caught panic: the instance is unusable except for fmi2FreeInstance.
    pub(crate) fn mark_fatal(&mut self, function: &str, panic_message: &str) {
        self.simulation.phase = Phase::Fatal;
        self.logger.log(
            Fmi2Status::Fatal,
            LOG_FATAL,
            &format!(
                "{function}: internal fault (panic: {panic_message}); the instance is unusable, only fmi2FreeInstance is allowed"
            ),
        );
    }

    fn fail(&self, message: &str) -> Fmi2Status {
        self.logger.error(message);
        Fmi2Status::Error
    }

    fn model_failed(&mut self, message: &str) -> Fmi2Status {
        self.simulation.phase = Phase::Error;
        self.logger.error(&format!(
            "{message}; the instance is now in state error (fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance)"
        ));
        Fmi2Status::Error
    }

    fn emit_model_messages(
        &self,
        entries: Vec<(ModelMessageLevel, &'static str, String)>,
    ) -> Fmi2Status {
        entries.into_iter().fold(
            Fmi2Status::Ok,
            |status, (level, category, message)| match level {
                ModelMessageLevel::Info => {
                    self.logger.log(Fmi2Status::Ok, category, &message);
                    status
                }
                ModelMessageLevel::Warning => {
                    self.logger.log(Fmi2Status::Warning, LOG_WARNING, &message);
                    worst(status, Fmi2Status::Warning)
                }
            },
        )
    }

    pub(crate) fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&str],
    ) -> Fmi2Status {
        match self.logger.filter.configure(logging_on, categories) {
            Ok(()) => Fmi2Status::Ok,
            Err(problem) => self.fail(&format!("fmi2SetDebugLogging: {problem}")),
        }
    }

    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Status {
        const FUNCTION: &str = "fmi2SetupExperiment";
        if !start_time.is_finite() {
            return self.fail(&format!("{FUNCTION}: startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return self.fail(&format!(
                    "{FUNCTION}: stopTime {stop} must be finite and not before startTime {start_time}"
                ));
            }
        }
        if let Some(tolerance) = tolerance {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return self.fail(&format!(
                    "{FUNCTION}: tolerance {tolerance} must be finite and positive"
                ));
            }
        }
        self.simulation.experiment = Experiment {
            start_time,
            stop_time,
            tolerance,
        };
        self.simulation.time = start_time;
        self.simulation.last_successful_time = start_time;
        self.simulation.needs_initialize = true;
        Fmi2Status::Ok
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Fmi2Status {
        self.simulation.phase = Phase::InitializationMode;
        Fmi2Status::Ok
    }

    fn run_initialize(&mut self, function: &str) -> Fmi2Status {
        let mut log = ModelLog::new(&self.logger.filter);
        let result = self
            .simulation
            .model
            .initialize(&self.simulation.experiment, &mut log);
        let entries = std::mem::take(&mut log.entries);
        let status = self.emit_model_messages(entries);
        match result {
            Ok(()) => {
                self.simulation.needs_initialize = false;
                status
            }
            Err(error) => self.model_failed(&format!("{function}: initialization failed: {error}")),
        }
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Fmi2Status {
        let status = if self.simulation.needs_initialize {
            self.run_initialize("fmi2ExitInitializationMode")
        } else {
            Fmi2Status::Ok
        };
        if status == Fmi2Status::Error {
            return status;
        }
        let simulation = &mut self.simulation;
        simulation.phase = Phase::StepComplete;
        simulation.time = simulation.experiment.start_time;
        simulation.last_successful_time = simulation.time;
        simulation.terminate_requested = false;
        status
    }

    pub(crate) fn terminate(&mut self) -> Fmi2Status {
        self.simulation.phase = Phase::Terminated;
        Fmi2Status::Ok
    }

    pub(crate) fn reset(&mut self) -> Fmi2Status {
        match M::new(self.resource_dir.as_deref()) {
            Ok(model) => {
                self.simulation = InstanceState::fresh(model);
                Fmi2Status::Ok
            }
            Err(problem) => self.fail(&format!(
                "fmi2Reset: the model could not be created again: {problem}; the instance is unchanged"
            )),
        }
    }

    /// Finds the variable of a value reference, checking its type; logs what is wrong.
    fn lookup(&self, function: &str, value_reference: u32, access: Access) -> Option<&Variable> {
        let Some(variable) = self.table.get(value_reference) else {
            self.logger.error(&format!(
                "{function}: value reference {value_reference} is not defined by this FMU"
            ));
            return None;
        };
        if !access.accepts(&variable.variable_type) {
            let proper = match variable.variable_type {
                VariableType::Real => "Real",
                VariableType::Integer | VariableType::Enumeration(_) => "Integer",
                VariableType::Boolean => "Boolean",
                VariableType::String => "String",
            };
            self.logger.error(&format!(
                "{function}: value reference {value_reference} is the {} variable '{}', not a {} variable; use fmi2Get{proper}/fmi2Set{proper}",
                variable.variable_type.as_str(),
                variable.name,
                access.name()
            ));
            return None;
        }
        Some(variable)
    }

    fn get_values<T>(
        &mut self,
        function: &str,
        access: Access,
        value_references: &[u32],
        values: &mut [T],
        read: impl Fn(&M, u32) -> Result<T, ModelError>,
    ) -> Fmi2Status {
        let mut needs_model_values = false;
        for &value_reference in value_references {
            let Some(variable) = self.lookup(function, value_reference, access) else {
                return Fmi2Status::Error;
            };
            needs_model_values |= matches!(
                variable.effective_initial(),
                Some(Initial::Approx | Initial::Calculated)
            );
        }
        let mut status = Fmi2Status::Ok;
        if needs_model_values
            && self.simulation.phase == Phase::InitializationMode
            && self.simulation.needs_initialize
        {
            status = self.run_initialize(function);
            if status == Fmi2Status::Error {
                return status;
            }
        }
        for (&value_reference, slot) in value_references.iter().zip(values.iter_mut()) {
            match read(&self.simulation.model, value_reference) {
                Ok(value) => *slot = value,
                Err(error) => {
                    return self.fail(&format!(
                        "{function}: value reference {value_reference}: {error}"
                    ));
                }
            }
        }
        status
    }

    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        access: Access,
        value_references: &[u32],
        values: &[T],
        check: impl Fn(&VariableTable, &Variable, T) -> Result<(), String>,
        write: impl Fn(&mut M, u32, T) -> Result<(), ModelError>,
    ) -> Fmi2Status {
        let phase = self.simulation.phase;
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let Some(variable) = self.lookup(function, value_reference, access) else {
                return Fmi2Status::Error;
            };
            let phases = settable_phases(variable);
            if !phases.contains(phase) {
                let when = if phases == PhaseSet::of(&[]) {
                    "it can never be set by the environment".to_string()
                } else {
                    format!("it can be set in: {}", phases.describe())
                };
                return self.fail(&format!(
                    "{function}: variable {} cannot be set in state {}; {when}",
                    describe(variable),
                    phase.name()
                ));
            }
            if let Err(problem) = check(&self.table, variable, value) {
                return self.fail(&format!(
                    "{function}: variable {}: {problem}; nothing was set",
                    describe(variable)
                ));
            }
        }
        for (&value_reference, &value) in value_references.iter().zip(values) {
            if let Err(error) = write(&mut self.simulation.model, value_reference, value) {
                return self.fail(&format!(
                    "{function}: the model refused the value for vr {value_reference}: {error} (earlier values of this call were set)"
                ));
            }
        }
        if matches!(phase, Phase::Instantiated | Phase::InitializationMode)
            && !value_references.is_empty()
        {
            self.simulation.needs_initialize = true;
        }
        Fmi2Status::Ok
    }

    pub(crate) fn get_real(&mut self, value_references: &[u32], values: &mut [f64]) -> Fmi2Status {
        self.get_values(
            "fmi2GetReal",
            Access::Real,
            value_references,
            values,
            M::get_real,
        )
    }

    pub(crate) fn get_integer(
        &mut self,
        value_references: &[u32],
        values: &mut [i32],
    ) -> Fmi2Status {
        self.get_values(
            "fmi2GetInteger",
            Access::Integer,
            value_references,
            values,
            M::get_integer,
        )
    }

    pub(crate) fn get_boolean(
        &mut self,
        value_references: &[u32],
        values: &mut [i32],
    ) -> Fmi2Status {
        self.get_values(
            "fmi2GetBoolean",
            Access::Boolean,
            value_references,
            values,
            |model, vr| model.get_boolean(vr).map(i32::from),
        )
    }

    /// The returned pointers stay valid until the next fmi2GetString or fmi2FreeInstance.
    pub(crate) fn get_string(
        &mut self,
        value_references: &[u32],
        values: &mut [*const c_char],
    ) -> Fmi2Status {
        const FUNCTION: &str = "fmi2GetString";
        let mut texts = vec![String::new(); value_references.len()];
        let status = self.get_values(
            FUNCTION,
            Access::String,
            value_references,
            &mut texts,
            M::get_string,
        );
        if status == Fmi2Status::Error {
            return status;
        }
        let mut strings = Vec::with_capacity(texts.len());
        for (text, &value_reference) in texts.into_iter().zip(value_references) {
            match CString::new(text) {
                Ok(string) => strings.push(string),
                Err(_) => {
                    return self.fail(&format!(
                        "{FUNCTION}: the value of vr {value_reference} contains a NUL character"
                    ))
                }
            }
        }
        for (slot, string) in values.iter_mut().zip(&strings) {
            *slot = string.as_ptr();
        }
        self.strings = strings;
        status
    }

    pub(crate) fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Fmi2Status {
        self.set_values(
            "fmi2SetReal",
            Access::Real,
            value_references,
            values,
            check_real,
            M::set_real,
        )
    }

    /// fmi2SetRealInputDerivatives: first derivatives of continuous Real inputs, checked as a
    /// whole before any is set.
    pub(crate) fn set_real_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Fmi2Status {
        const FUNCTION: &str = "fmi2SetRealInputDerivatives";
        for ((&value_reference, &order), &value) in value_references.iter().zip(orders).zip(values)
        {
            let Some(variable) = self.lookup(FUNCTION, value_reference, Access::Real) else {
                return Fmi2Status::Error;
            };
            let problem = if variable.causality != Causality::Input
                || variable.variability != Variability::Continuous
            {
                Some("only continuous Real inputs have derivatives".to_string())
            } else if order != 1 {
                Some(format!(
                    "order {order} is not provided: this FMU interpolates its inputs to first \
                     order (order = 1)"
                ))
            } else if !value.is_finite() {
                Some(format!("the derivative {value} is not finite"))
            } else {
                None
            };
            if let Some(problem) = problem {
                return self.fail(&format!(
                    "{FUNCTION}: variable {}: {problem}; nothing was set",
                    describe(variable)
                ));
            }
        }
        for (&value_reference, &value) in value_references.iter().zip(values) {
            if let Err(error) = self
                .simulation
                .model
                .set_real_input_derivative(value_reference, value)
            {
                return self.fail(&format!(
                    "{FUNCTION}: the model refused the derivative for vr {value_reference}: {error} (earlier values of this call were set)"
                ));
            }
        }
        Fmi2Status::Ok
    }

    pub(crate) fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> Fmi2Status {
        self.set_values(
            "fmi2SetInteger",
            Access::Integer,
            value_references,
            values,
            check_integer,
            M::set_integer,
        )
    }

    pub(crate) fn set_boolean(&mut self, value_references: &[u32], values: &[i32]) -> Fmi2Status {
        self.set_values(
            "fmi2SetBoolean",
            Access::Boolean,
            value_references,
            values,
            |_, _, _| Ok(()),
            |model, vr, value| model.set_boolean(vr, value != 0),
        )
    }

    pub(crate) fn set_string(&mut self, value_references: &[u32], values: &[&str]) -> Fmi2Status {
        self.set_values(
            "fmi2SetString",
            Access::String,
            value_references,
            values,
            |_, _, _| Ok(()),
            |model, vr, value| model.set_string(vr, value),
        )
    }

    pub(crate) fn do_step(
        &mut self,
        current_communication_point: f64,
        step_size: f64,
    ) -> Fmi2Status {
        const FUNCTION: &str = "fmi2DoStep";
        let time = self.simulation.time;
        if !current_communication_point.is_finite() || !step_size.is_finite() {
            return self.fail(&format!(
                "{FUNCTION}: currentCommunicationPoint {current_communication_point} and communicationStepSize {step_size} must be finite"
            ));
        }
        if step_size <= 0.0 {
            return self.fail(&format!(
                "{FUNCTION}: communicationStepSize must be > 0, got {step_size}"
            ));
        }
        let tolerance = TIME_TOLERANCE * time.abs().max(1.0);
        if (current_communication_point - time).abs() > tolerance {
            return self.fail(&format!(
                "{FUNCTION}: currentCommunicationPoint {current_communication_point} is not the FMU's current time {time} (tolerance {tolerance:e})"
            ));
        }
        let target = current_communication_point + step_size;
        if let Some(stop) = self.simulation.experiment.stop_time {
            if target > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.fail(&format!(
                    "{FUNCTION}: the step would end at {target}, after the stop time {stop} set by fmi2SetupExperiment"
                ));
            }
        }
        let model_step = target - time;
        if model_step <= 0.0 {
            return self.fail(&format!(
                "{FUNCTION}: the step ends at {target}, not after the FMU's current time {time}"
            ));
        }
        let mut log = ModelLog::new(&self.logger.filter);
        let outcome = self.simulation.model.do_step(time, model_step, &mut log);
        let entries = std::mem::take(&mut log.entries);
        let status = self.emit_model_messages(entries);
        match outcome {
            StepOutcome::Ok => {
                self.simulation.time = target;
                self.simulation.last_successful_time = target;
                status
            }
            StepOutcome::Discard(discard) => {
                let reached = discard.reached_time;
                let slack = TIME_TOLERANCE * target.abs().max(1.0);
                if !(reached.is_finite() && reached >= time - slack && reached <= target + slack) {
                    return self.model_failed(&format!(
                        "{FUNCTION}: the model discarded the step ({}) but reported the time {reached} outside the step [{time}, {target}]",
                        discard.reason
                    ));
                }
                self.simulation.phase = Phase::StepFailed;
                self.simulation.time = reached;
                self.simulation.last_successful_time = reached;
                self.simulation.terminate_requested = discard.terminate_simulation;
                self.logger.log(
                    Fmi2Status::Discard,
                    LOG_DISCARD,
                    &format!(
                        "{FUNCTION}: step from {time} to {target} discarded at t = {reached}: {}{}",
                        discard.reason,
                        if discard.terminate_simulation {
                            " (the simulation cannot go on)"
                        } else {
                            ""
                        }
                    ),
                );
                worst(status, Fmi2Status::Discard)
            }
            StepOutcome::Error(reason) => self.model_failed(&format!(
                "{FUNCTION}: step from {time} to {target} failed: {reason}"
            )),
        }
    }

    fn no_status(&self, function: &str, kind: &str, reason: &str) -> Fmi2Status {
        self.logger.log(
            Fmi2Status::Discard,
            LOG_DISCARD,
            &format!("{function}: {kind}: {reason}"),
        );
        Fmi2Status::Discard
    }

    /// fmi2Get*Status (FMI 2.0.4 §4.2.3). Answers fmi2LastSuccessfulTime (Real) and
    /// fmi2Terminated (Boolean); every other combination is fmi2Discard, which the standard
    /// prescribes when the slave cannot provide the information.
    pub(crate) fn status_query(&self, query: StatusQuery, kind: StatusKind) -> StatusAnswer {
        let function = query.function();
        match (query, kind) {
            (StatusQuery::Real, StatusKind::LastSuccessfulTime) => {
                StatusAnswer::Real(self.simulation.last_successful_time)
            }
            (StatusQuery::Boolean, StatusKind::Terminated) => {
                StatusAnswer::Boolean(self.simulation.terminate_requested)
            }
            (_, StatusKind::DoStepStatus | StatusKind::PendingStatus) => StatusAnswer::None(self.no_status(
                function,
                kind.name(),
                "only defined while an asynchronous fmi2DoStep is pending; this FMU computes steps synchronously",
            )),
            _ => StatusAnswer::None(self.no_status(
                function,
                kind.name(),
                "not answered by this function (fmi2LastSuccessfulTime: fmi2GetRealStatus, fmi2Terminated: fmi2GetBooleanStatus)",
            )),
        }
    }

    fn snapshot(&self) -> StateBox<M> {
        StateBox {
            simulation: self.simulation.clone(),
            serialized: None,
        }
    }

    /// fmi2GetFMUstate with `*FMUstate == NULL`: a new state of the instance as it is now. The
    /// pointer cannot be NULL, so an fmi2OK always comes with a state.
    pub(crate) fn new_fmu_state(&mut self) -> NonNull<StateBox<M>> {
        let state = self.snapshot();
        self.states.adopt(state)
    }

    /// fmi2GetFMUstate with a state: it is overwritten with the instance as it is now.
    pub(crate) fn overwrite_fmu_state(&self, state: &mut StateBox<M>) {
        *state = self.snapshot();
    }

    /// fmi2DeSerializeFMUstate into a new state: hands out `decoded`.
    pub(crate) fn adopt_fmu_state(&mut self, decoded: StateBox<M>) -> NonNull<StateBox<M>> {
        self.states.adopt(decoded)
    }

    /// The live state of this instance at `address`; logs why not otherwise.
    pub(crate) fn live_fmu_state(
        &self,
        function: &str,
        address: Fmi2FmuState,
    ) -> Option<NonNull<StateBox<M>>> {
        if address.is_null() {
            self.logger.error(&format!("{function}: FMUstate is NULL"));
            return None;
        }
        let found = self.states.find(address);
        if found.is_none() {
            self.logger
                .error(&format!("{function}: {NOT_A_LIVE_STATE}"));
        }
        found
    }

    /// fmi2FreeFMUstate of a non-NULL state; false (logged, nothing freed) unless it is live.
    pub(crate) fn free_fmu_state(&mut self, function: &str, address: Fmi2FmuState) -> bool {
        let freed = self.states.free(address);
        if !freed {
            self.logger
                .error(&format!("{function}: {NOT_A_LIVE_STATE}"));
        }
        freed
    }

    pub(crate) fn set_fmu_state(&mut self, state: &StateBox<M>) -> Fmi2Status {
        self.simulation = state.simulation.clone();
        Fmi2Status::Ok
    }

    /// Serialised bytes of a state (computed once per state and kept).
    pub(crate) fn serialized<'s>(&self, state: &'s mut StateBox<M>) -> &'s [u8] {
        let simulation = &state.simulation;
        let guid_hash = self.guid_hash;
        state
            .serialized
            .get_or_insert_with(|| serialize(simulation, guid_hash))
    }

    /// fmi2DeSerializeFMUstate: checks header, identity, length and checksum, then rebuilds the
    /// state on a clone of this instance's model. The instance itself is never changed.
    pub(crate) fn deserialize(&self, bytes: &[u8]) -> Result<StateBox<M>, String> {
        if bytes.len() < STATE_HEADER_LENGTH {
            return Err(format!(
                "{} byte(s) are too few for a serialised FMU state (the header alone has {STATE_HEADER_LENGTH})",
                bytes.len()
            ));
        }
        let mut header = ByteReader::new(&bytes[..STATE_HEADER_LENGTH]);
        let mut magic = [0u8; 8];
        for byte in &mut magic {
            *byte = header.get_u8().map_err(|error| error.to_string())?;
        }
        if magic != STATE_MAGIC {
            return Err(
                "the bytes are not a serialised state of this FMU (wrong magic bytes)".to_string(),
            );
        }
        let version = header.get_u32().map_err(|error| error.to_string())?;
        if version != STATE_FORMAT_VERSION {
            return Err(format!(
                "serialised state has format version {version}; this binary reads version {STATE_FORMAT_VERSION}"
            ));
        }
        let guid_hash = header.get_u64().map_err(|error| error.to_string())?;
        if guid_hash != self.guid_hash {
            return Err(
                "serialised state belongs to a different FMU or model version (GUID mismatch)"
                    .to_string(),
            );
        }
        let payload_length = header.get_u64().map_err(|error| error.to_string())?;
        let checksum = header.get_u32().map_err(|error| error.to_string())?;
        let payload = &bytes[STATE_HEADER_LENGTH..];
        if payload_length != payload.len() as u64 {
            return Err(format!(
                "serialised state has {} payload byte(s) but its header announces {payload_length} (truncated or padded)",
                payload.len()
            ));
        }
        if payload_checksum(payload) != checksum {
            return Err("serialised state is corrupted (payload checksum mismatch)".to_string());
        }
        let simulation = self
            .decode_payload(payload)
            .map_err(|error| error.to_string())?;
        Ok(StateBox {
            simulation,
            serialized: None,
        })
    }

    fn decode_payload(&self, payload: &[u8]) -> Result<InstanceState<M>, ModelError> {
        let mut reader = ByteReader::new(payload);
        let code = reader.get_u8()?;
        let phase = Phase::from_code(code)
            .filter(|phase| *phase != Phase::Fatal)
            .ok_or_else(|| {
                ModelError::new(format!(
                    "serialised state has the invalid state code {code}"
                ))
            })?;
        let experiment = Experiment {
            start_time: reader.get_f64()?,
            stop_time: reader.get_option_f64()?,
            tolerance: reader.get_option_f64()?,
        };
        let time = reader.get_f64()?;
        let last_successful_time = reader.get_f64()?;
        let terminate_requested = reader.get_bool()?;
        let needs_initialize = reader.get_bool()?;
        for (name, value) in [
            ("start time", experiment.start_time),
            ("time", time),
            ("last successful time", last_successful_time),
        ]
        .into_iter()
        .chain(experiment.stop_time.map(|stop| ("stop time", stop)))
        {
            if !value.is_finite() {
                return Err(ModelError::new(format!(
                    "serialised state has the {name} {value}, which is not finite"
                )));
            }
        }
        if let Some(tolerance) = experiment.tolerance {
            if !(tolerance.is_finite() && tolerance > 0.0) {
                return Err(ModelError::new(format!(
                    "serialised state has the tolerance {tolerance}; it must be positive and finite"
                )));
            }
        }
        let mut model = self.simulation.model.clone();
        model.deserialize_state(&mut reader)?;
        reader.finish()?;
        check_settable_values(&self.table, &model)?;
        Ok(InstanceState {
            model,
            phase,
            experiment,
            time,
            last_successful_time,
            terminate_requested,
            needs_initialize,
        })
    }
}

/// Every Real, Integer and Enumeration parameter and input of a deserialised `model` passes the
/// checks of fmi2SetReal / fmi2SetInteger (finite, within min/max, an enumeration item), so that
/// a crafted state cannot bring in what a set call would refuse.
fn check_settable_values<M: CoSimModel>(
    table: &VariableTable,
    model: &M,
) -> Result<(), ModelError> {
    for variable in table.variables() {
        if !matches!(variable.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        let reference = variable.value_reference;
        let problem = match &variable.variable_type {
            VariableType::Real => check_real(table, variable, model.get_real(reference)?),
            VariableType::Integer | VariableType::Enumeration(_) => {
                check_integer(table, variable, model.get_integer(reference)?)
            }
            VariableType::Boolean | VariableType::String => Ok(()),
        };
        problem.map_err(|problem| {
            ModelError::new(format!(
                "serialised state refused: {} {problem}",
                variable.name
            ))
        })?;
    }
    Ok(())
}

/// The checksum of a serialised state's payload: the CRC-32 of IEEE 802.3 (polynomial
/// 0x04C11DB7, reflected, ISO/IEC 3309), part of format version 1. Computed by `crc32fast`, a
/// maintained implementation that is faster than a table loop (SIMD where the CPU has it).
fn payload_checksum(payload: &[u8]) -> u32 {
    crc32fast::hash(payload)
}

fn serialize<M: CoSimModel>(simulation: &InstanceState<M>, guid_hash: u64) -> Vec<u8> {
    let mut payload = ByteWriter::new();
    payload.put_u8(simulation.phase.code());
    payload.put_f64(simulation.experiment.start_time);
    payload.put_option_f64(simulation.experiment.stop_time);
    payload.put_option_f64(simulation.experiment.tolerance);
    payload.put_f64(simulation.time);
    payload.put_f64(simulation.last_successful_time);
    payload.put_bool(simulation.terminate_requested);
    payload.put_bool(simulation.needs_initialize);
    simulation.model.serialize_state(&mut payload);
    let payload = payload.into_bytes();
    let mut bytes = ByteWriter::new();
    for byte in STATE_MAGIC {
        bytes.put_u8(byte);
    }
    bytes.put_u32(STATE_FORMAT_VERSION);
    bytes.put_u64(guid_hash);
    bytes.put_u64(payload.len() as u64);
    bytes.put_u32(payload_checksum(&payload));
    let mut bytes = bytes.into_bytes();
    bytes.extend_from_slice(&payload);
    bytes
}

fn check_real(_: &VariableTable, variable: &Variable, value: f64) -> Result<(), String> {
    if !value.is_finite() {
        return Err(format!("the value {value} is not finite"));
    }
    variable.check_range("the value", value)
}

fn check_integer(table: &VariableTable, variable: &Variable, value: i32) -> Result<(), String> {
    if let VariableType::Enumeration(type_name) = &variable.variable_type {
        let items = table.enumeration_values(type_name);
        if !items.contains(&value) {
            return Err(format!(
                "{value} is not an item of the enumeration '{type_name}' (allowed: {})",
                items
                    .iter()
                    .map(i32::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
    }
    variable.check_range("the value", f64::from(value))
}

/// fmi2StatusKind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub(crate) fn from_c(kind: i32) -> Option<Self> {
        match kind {
            0 => Some(Self::DoStepStatus),
            1 => Some(Self::PendingStatus),
            2 => Some(Self::LastSuccessfulTime),
            3 => Some(Self::Terminated),
            _ => None,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::DoStepStatus => "fmi2DoStepStatus",
            Self::PendingStatus => "fmi2PendingStatus",
            Self::LastSuccessfulTime => "fmi2LastSuccessfulTime",
            Self::Terminated => "fmi2Terminated",
        }
    }
}

/// Which fmi2Get*Status function is asking.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum StatusQuery {
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

impl StatusQuery {
    pub(crate) fn function(self) -> &'static str {
        match self {
            Self::Status => "fmi2GetStatus",
            Self::Real => "fmi2GetRealStatus",
            Self::Integer => "fmi2GetIntegerStatus",
            Self::Boolean => "fmi2GetBooleanStatus",
            Self::String => "fmi2GetStringStatus",
        }
    }
}

/// Answer of a status query.
pub(crate) enum StatusAnswer {
    Real(f64),
    Boolean(bool),
    None(Fmi2Status),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_payload_checksum_is_the_ieee_crc32_of_format_version_1() {
        assert_eq!(STATE_FORMAT_VERSION, 1);
        assert_eq!(payload_checksum(b"123456789"), 0xcbf4_3926);
        assert_eq!(payload_checksum(b""), 0);
        let message = b"railhunt serialised state".to_vec();
        let reference = payload_checksum(&message);
        for byte in 0..message.len() {
            for bit in 0..8 {
                let mut flipped = message.clone();
                flipped[byte] ^= 1 << bit;
                assert_ne!(
                    payload_checksum(&flipped),
                    reference,
                    "byte {byte} bit {bit}"
                );
            }
        }
    }

    #[test]
    fn worst_orders_statuses_by_severity() {
        assert_eq!(
            worst(Fmi2Status::Ok, Fmi2Status::Warning),
            Fmi2Status::Warning
        );
        assert_eq!(
            worst(Fmi2Status::Discard, Fmi2Status::Warning),
            Fmi2Status::Discard
        );
        assert_eq!(
            worst(Fmi2Status::Error, Fmi2Status::Discard),
            Fmi2Status::Error
        );
        assert_eq!(
            worst(Fmi2Status::Fatal, Fmi2Status::Error),
            Fmi2Status::Fatal
        );
    }

    #[test]
    fn settable_states_follow_the_fmi2_table_notes() {
        use Phase::*;
        let fixed = Variable::real("m", 1).parameter().start(1.0);
        let tunable = Variable::real("c", 2).parameter().tunable().start(1.0);
        let input = Variable::real("f", 3).input().start(0.0);
        let output = Variable::real("x", 4).output();
        let approx = Variable::real("g", 5)
            .calculated_parameter()
            .initial(Initial::Approx)
            .start(1.0);
        let exact_state = Variable::real("s", 6)
            .local()
            .initial(Initial::Exact)
            .start(0.0);
        assert_eq!(
            settable_phases(&fixed),
            PhaseSet::of(&[Instantiated, InitializationMode])
        );
        assert_eq!(
            settable_phases(&tunable),
            PhaseSet::of(&[Instantiated, InitializationMode, StepComplete])
        );
        assert_eq!(
            settable_phases(&input),
            PhaseSet::of(&[Instantiated, InitializationMode, StepComplete])
        );
        assert_eq!(settable_phases(&output), PhaseSet::of(&[]));
        assert_eq!(settable_phases(&approx), PhaseSet::of(&[Instantiated]));
        assert_eq!(
            settable_phases(&exact_state),
            PhaseSet::of(&[Instantiated, InitializationMode])
        );
    }

    #[test]
    fn phase_codes_round_trip() {
        for phase in Phase::ALL {
            assert_eq!(Phase::from_code(phase.code()), Some(phase));
        }
        assert_eq!(Phase::from_code(7), None);
    }
}
