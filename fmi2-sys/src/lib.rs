//! The C side of FMI 2.0 Co-Simulation, declared once for both sides of the interface: the
//! export layer (`fmu-export`, which implements these functions) and the importer
//! (`tern-master`, which calls them). Types of `fmi2TypesPlatform.h`, the callbacks struct and
//! the function types of `fmi2FunctionTypes.h` (FMI 2.0.4, section 2.1), for the functions of
//! Co-Simulation (Model Exchange is not implemented by either side).
//!
//! With feature `logger`, [`logger`] adds the importers' logger: `fmi2CallbackLogger` is
//! C-variadic, which stable Rust can call but not define, so a small C shim formats the message.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int, c_void};

#[cfg(feature = "logger")]
pub mod logger;

/// `fmi2Component`: the instance pointer an FMU hands out.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's pointer, passed back to the logger.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = u32;
/// `fmi2Real`.
pub type Real = f64;
/// `fmi2Integer`.
pub type Integer = c_int;
/// `fmi2Boolean` (`fmi2True` = 1, `fmi2False` = 0).
pub type Boolean = c_int;
/// `fmi2String`.
pub type FmiString = *const c_char;
/// `fmi2Status` (an enum in C, passed as `int`).
pub type Status = c_int;
/// `fmi2Type` (an enum in C).
pub type FmiType = c_int;
/// `fmi2StatusKind` (an enum in C).
pub type StatusKind = c_int;

/// `fmi2OK`.
pub const OK: Status = 0;
/// `fmi2Warning`.
pub const WARNING: Status = 1;
/// `fmi2Discard`.
pub const DISCARD: Status = 2;
/// `fmi2Error`.
pub const ERROR: Status = 3;
/// `fmi2Fatal`.
pub const FATAL: Status = 4;
/// `fmi2Pending`.
pub const PENDING: Status = 5;

/// `fmi2True`.
pub const TRUE: Boolean = 1;
/// `fmi2False`.
pub const FALSE: Boolean = 0;

/// `fmi2ModelExchange` (`fmi2Type`).
pub const MODEL_EXCHANGE: FmiType = 0;
/// `fmi2CoSimulation` (`fmi2Type`).
pub const CO_SIMULATION: FmiType = 1;

/// `fmi2DoStepStatus` (`fmi2StatusKind`).
pub const DO_STEP_STATUS: StatusKind = 0;
/// `fmi2PendingStatus` (`fmi2StatusKind`).
pub const PENDING_STATUS: StatusKind = 1;
/// `fmi2LastSuccessfulTime` (`fmi2StatusKind`).
pub const LAST_SUCCESSFUL_TIME: StatusKind = 2;
/// `fmi2Terminated` (`fmi2StatusKind`).
pub const TERMINATED: StatusKind = 3;

/// The name of an `fmi2Status` value.
pub fn status_name(s: Status) -> String {
    match s {
        OK => "OK".into(),
        WARNING => "Warning".into(),
        DISCARD => "Discard".into(),
        ERROR => "Error".into(),
        FATAL => "Fatal".into(),
        PENDING => "Pending".into(),
        other => format!("status {other}"),
    }
}

/// `fmi2CallbackLogger` (C-variadic).
pub type LoggerFn = unsafe extern "C" fn(ComponentEnvironment, FmiString, Status, FmiString, FmiString, ...);
/// `fmi2CallbackAllocateMemory` (`calloc` semantics).
pub type AllocateMemoryFn = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// `fmi2CallbackFreeMemory`.
pub type FreeMemoryFn = unsafe extern "C" fn(*mut c_void);
/// `fmi2StepFinished`.
pub type StepFinishedFn = unsafe extern "C" fn(ComponentEnvironment, Status);

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    /// `logger`.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory`.
    pub allocate_memory: Option<AllocateMemoryFn>,
    /// `freeMemory`.
    pub free_memory: Option<FreeMemoryFn>,
    /// `stepFinished` (asynchronous `fmi2DoStep` only).
    pub step_finished: Option<StepFinishedFn>,
    /// `componentEnvironment`: passed back as the logger's first argument.
    pub component_environment: ComponentEnvironment,
}

/// `fmi2InstantiateTYPE`.
pub type InstantiateFn = unsafe extern "C" fn(
    FmiString,
    FmiType,
    FmiString,
    FmiString,
    *const CallbackFunctions,
    Boolean,
    Boolean,
) -> Component;
/// `fmi2FreeInstanceTYPE`.
pub type FreeInstanceFn = unsafe extern "C" fn(Component);
/// `fmi2SetDebugLoggingTYPE`.
pub type SetDebugLoggingFn = unsafe extern "C" fn(Component, Boolean, usize, *const FmiString) -> Status;
/// `fmi2SetupExperimentTYPE`.
pub type SetupExperimentFn = unsafe extern "C" fn(Component, Boolean, Real, Real, Boolean, Real) -> Status;
/// `fmi2EnterInitializationModeTYPE`, `fmi2ExitInitializationModeTYPE`, `fmi2TerminateTYPE`,
/// `fmi2ResetTYPE`, `fmi2CancelStepTYPE`.
pub type ComponentFn = unsafe extern "C" fn(Component) -> Status;
/// `fmi2GetRealTYPE`.
pub type GetRealFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Real) -> Status;
/// `fmi2SetRealTYPE`.
pub type SetRealFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *const Real) -> Status;
/// `fmi2GetIntegerTYPE`, `fmi2GetBooleanTYPE` (both `int`).
pub type GetIntegerFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *mut Integer) -> Status;
/// `fmi2SetIntegerTYPE`, `fmi2SetBooleanTYPE`.
pub type SetIntegerFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer) -> Status;
/// `fmi2GetStringTYPE`.
pub type GetStringFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiString) -> Status;
/// `fmi2SetStringTYPE`.
pub type SetStringFn = unsafe extern "C" fn(Component, *const ValueReference, usize, *const FmiString) -> Status;
/// `fmi2GetFMUstateTYPE`, `fmi2FreeFMUstateTYPE`.
pub type GetFmuStateFn = unsafe extern "C" fn(Component, *mut FmuState) -> Status;
/// `fmi2SetFMUstateTYPE`.
pub type SetFmuStateFn = unsafe extern "C" fn(Component, FmuState) -> Status;
/// `fmi2SerializedFMUstateSizeTYPE`.
pub type SerializedFmuStateSizeFn = unsafe extern "C" fn(Component, FmuState, *mut usize) -> Status;
/// `fmi2SerializeFMUstateTYPE`.
pub type SerializeFmuStateFn = unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> Status;
/// `fmi2DeSerializeFMUstateTYPE`.
pub type DeSerializeFmuStateFn = unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> Status;
/// `fmi2SetRealInputDerivativesTYPE`, `fmi2GetRealOutputDerivativesTYPE` (const-ness of the
/// value array aside).
pub type SetRealInputDerivativesFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer, *const Real) -> Status;
/// `fmi2GetRealOutputDerivativesTYPE`.
pub type GetRealOutputDerivativesFn =
    unsafe extern "C" fn(Component, *const ValueReference, usize, *const Integer, *mut Real) -> Status;
/// `fmi2DoStepTYPE`.
pub type DoStepFn = unsafe extern "C" fn(Component, Real, Real, Boolean) -> Status;
/// `fmi2GetStatusTYPE`.
pub type GetStatusFn = unsafe extern "C" fn(Component, StatusKind, *mut Status) -> Status;
/// `fmi2GetRealStatusTYPE`.
pub type GetRealStatusFn = unsafe extern "C" fn(Component, StatusKind, *mut Real) -> Status;
/// `fmi2GetIntegerStatusTYPE`, `fmi2GetBooleanStatusTYPE`.
pub type GetIntegerStatusFn = unsafe extern "C" fn(Component, StatusKind, *mut Integer) -> Status;
/// `fmi2GetStringStatusTYPE`.
pub type GetStringStatusFn = unsafe extern "C" fn(Component, StatusKind, *mut FmiString) -> Status;
/// `fmi2GetTypesPlatformTYPE`, `fmi2GetVersionTYPE`.
pub type GetTextFn = unsafe extern "C" fn() -> FmiString;
