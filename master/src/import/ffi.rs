//! The function table resolved from an FMU's shared library; the C types of FMI 2.0
//! (`fmi2FunctionTypes.h`) are those of `fmi2-sys`, shared with the export layer.

use std::ffi::c_void;
use std::path::Path;

use libloading::Library;

use super::ImportError;

pub(crate) use fmi2_sys::{
    CO_SIMULATION, CallbackFunctions, Component, DISCARD, FATAL, FmuState, LAST_SUCCESSFUL_TIME, OK, PENDING, Status,
    TERMINATED, WARNING, status_name,
};
use fmi2_sys::{
    ComponentFn as Simple, DoStepFn as DoStep, FreeInstanceFn as FreeInstance, GetFmuStateFn as GetFmuState,
    GetIntegerFn as GetInteger, GetIntegerStatusFn as GetBooleanStatus, GetRealFn as GetReal,
    GetRealStatusFn as GetRealStatus, GetStringFn as GetString, InstantiateFn as Instantiate,
    SetDebugLoggingFn as SetDebugLogging, SetFmuStateFn as SetFmuState, SetIntegerFn as SetInteger,
    SetRealFn as SetReal, SetRealInputDerivativesFn as SetRealInputDerivatives, SetStringFn as SetString,
    SetupExperimentFn as SetupExperiment,
};

unsafe extern "C" {
    // The C library's allocator, for FMUs that use the memory callbacks: the signatures are
    // those of fmi2CallbackAllocateMemory (calloc) and fmi2CallbackFreeMemory (free).
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    fn free(obj: *mut c_void);
}

/// The memory callbacks (the C library's `calloc` and `free`).
pub(crate) fn memory_callbacks() -> (
    unsafe extern "C" fn(usize, usize) -> *mut c_void,
    unsafe extern "C" fn(*mut c_void),
) {
    (calloc, free)
}

/// The FMI 2.0 Co-Simulation functions of one shared library.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Functions {
    pub instantiate: Instantiate,
    pub free_instance: FreeInstance,
    pub setup_experiment: SetupExperiment,
    pub enter_initialization_mode: Simple,
    pub exit_initialization_mode: Simple,
    pub terminate: Simple,
    pub reset: Simple,
    pub get_real: GetReal,
    pub set_real: SetReal,
    pub get_integer: GetInteger,
    pub set_integer: SetInteger,
    pub get_boolean: GetInteger,
    pub set_boolean: SetInteger,
    pub get_string: GetString,
    pub set_string: SetString,
    pub do_step: DoStep,
    pub get_real_status: GetRealStatus,
    pub get_boolean_status: GetBooleanStatus,
    /// Resolved when `canInterpolateInputs`.
    pub set_real_input_derivatives: Option<SetRealInputDerivatives>,
    /// Resolved when `canGetAndSetFMUstate`.
    pub get_fmu_state: Option<GetFmuState>,
    /// Resolved when `canGetAndSetFMUstate`.
    pub set_fmu_state: Option<SetFmuState>,
    /// Resolved when `canGetAndSetFMUstate`.
    pub free_fmu_state: Option<GetFmuState>,
    /// Optional (used only to switch debug logging on).
    pub set_debug_logging: Option<SetDebugLogging>,
}

/// A loaded shared library and its resolved functions. The function pointers are valid as
/// long as this value lives; instances hold it in an `Arc`.
#[derive(Debug)]
pub(crate) struct Binding {
    pub functions: Functions,
    /// Kept last so the library is closed after everything else of this value is gone.
    _library: Library,
}

/// What the model description requires of the library beyond the mandatory functions.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Needs {
    pub fmu_state: bool,
    pub input_derivatives: bool,
}

/// Opens a shared library, resolving every symbol at load time (`RTLD_NOW`) so an FMU with a
/// missing dependency fails here, with the loader's message, rather than at its first call.
fn open_library(path: &Path) -> Result<Library, libloading::Error> {
    #[cfg(unix)]
    {
        use libloading::os::unix::{Library as UnixLibrary, RTLD_LOCAL, RTLD_NOW};
        // SAFETY: loading a shared library runs its initialisers; an FMU's binary is trusted
        // code by the nature of co-simulation (the user asked to run it).
        unsafe { UnixLibrary::open(Some(path), RTLD_NOW | RTLD_LOCAL) }.map(Library::from)
    }
    #[cfg(not(unix))]
    {
        // SAFETY: as above.
        unsafe { Library::new(path) }
    }
}

impl Binding {
    /// Loads `library` (the binary of the FMU file `fmu`) and resolves the functions.
    pub(crate) fn load(fmu: &Path, library: &Path, needs: Needs) -> Result<Binding, ImportError> {
        // A truncated library would be mapped past its end and kill the process (SIGBUS).
        super::binary::check(library).map_err(|message| ImportError::Load {
            fmu: fmu.to_path_buf(),
            library: library.to_path_buf(),
            message,
        })?;
        let lib = open_library(library).map_err(|e| {
            // libloading keeps the dynamic loader's own words (e.g. "undefined symbol: ...")
            // in the error's source chain: report all of it.
            let mut message = e.to_string();
            let mut src = std::error::Error::source(&e);
            while let Some(s) = src {
                message.push_str(": ");
                message.push_str(&s.to_string());
                src = s.source();
            }
            ImportError::Load {
                fmu: fmu.to_path_buf(),
                library: library.to_path_buf(),
                message,
            }
        })?;
        let missing = |symbol: &'static str, why: &'static str| ImportError::MissingSymbol {
            fmu: fmu.to_path_buf(),
            library: library.to_path_buf(),
            symbol,
            why,
        };
        macro_rules! required {
            ($name:literal) => {{
                // SAFETY: the symbol is declared by FMI 2.0 (fmi2FunctionTypes.h) with the
                // signature of the field it is assigned to; the pointer is copied out and
                // used only while `_library` (stored alongside) keeps the library loaded.
                let sym = unsafe { lib.get(concat!($name, "\0").as_bytes()) };
                *sym.map_err(|_| missing($name, "required by FMI 2.0 Co-Simulation"))?
            }};
        }
        macro_rules! when {
            ($cond:expr, $name:literal, $why:literal) => {{
                if $cond {
                    // SAFETY: as for `required!`.
                    let sym = unsafe { lib.get(concat!($name, "\0").as_bytes()) };
                    Some(*sym.map_err(|_| missing($name, $why))?)
                } else {
                    None
                }
            }};
        }
        macro_rules! optional {
            ($name:literal) => {{
                // SAFETY: as for `required!`.
                let sym = unsafe { lib.get(concat!($name, "\0").as_bytes()) };
                sym.ok().map(|s| *s)
            }};
        }
        let functions = Functions {
            instantiate: required!("fmi2Instantiate"),
            free_instance: required!("fmi2FreeInstance"),
            setup_experiment: required!("fmi2SetupExperiment"),
            enter_initialization_mode: required!("fmi2EnterInitializationMode"),
            exit_initialization_mode: required!("fmi2ExitInitializationMode"),
            terminate: required!("fmi2Terminate"),
            reset: required!("fmi2Reset"),
            get_real: required!("fmi2GetReal"),
            set_real: required!("fmi2SetReal"),
            get_integer: required!("fmi2GetInteger"),
            set_integer: required!("fmi2SetInteger"),
            get_boolean: required!("fmi2GetBoolean"),
            set_boolean: required!("fmi2SetBoolean"),
            get_string: required!("fmi2GetString"),
            set_string: required!("fmi2SetString"),
            do_step: required!("fmi2DoStep"),
            get_real_status: required!("fmi2GetRealStatus"),
            get_boolean_status: required!("fmi2GetBooleanStatus"),
            set_real_input_derivatives: when!(
                needs.input_derivatives,
                "fmi2SetRealInputDerivatives",
                "required because canInterpolateInputs=\"true\""
            ),
            get_fmu_state: when!(
                needs.fmu_state,
                "fmi2GetFMUstate",
                "required because canGetAndSetFMUstate=\"true\""
            ),
            set_fmu_state: when!(
                needs.fmu_state,
                "fmi2SetFMUstate",
                "required because canGetAndSetFMUstate=\"true\""
            ),
            free_fmu_state: when!(
                needs.fmu_state,
                "fmi2FreeFMUstate",
                "required because canGetAndSetFMUstate=\"true\""
            ),
            set_debug_logging: optional!("fmi2SetDebugLogging"),
        };
        Ok(Binding {
            functions,
            _library: lib,
        })
    }
}
