//! The C ABI of `fmi2Functions.h` (FMI 2.0) for any [`Model`]: the only `unsafe` code of
//! the export side. Each function converts pointers into safe values (refusing null
//! pointers), then hands over to [`Instance`], which checks the state machine and
//! catches panics. [`crate::export_fmu!`] emits the `#[no_mangle]` symbols.
#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::fsm::Call;
use crate::instance::{Core, Fault, Instance};
use crate::log::{Logger, Status};
use crate::{Model, resources};

/// The C types of FMI 2.0, for the signature checks of [`crate::export_fmu!`].
pub use fmi2_sys as sys;
pub use fmi2_sys::{CallbackFunctions, LoggerFn};

const MAGIC: u64 = 0x5445_524e_464d_5532; // "TERNFMU2"
const FMI2_COSIMULATION: c_int = fmi2_sys::CO_SIMULATION;

#[repr(C)]
struct Handle<M: Model> {
    magic: u64,
    inst: Instance<M>,
}

const OK: c_int = Status::Ok as c_int;
const ERROR: c_int = Status::Error as c_int;

fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

/// A logger that forwards to the importer's callback.
fn callback_logger(cb: CallbackFunctions, instance_name: &str, logging_on: bool) -> Logger {
    let Some(f) = cb.logger else {
        return Logger::new(None, logging_on);
    };
    let env = cb.component_environment;
    let name = c_text(instance_name);
    let sink = move |status: Status, category: &str, msg: &str| {
        let cat = c_text(category);
        let m = c_text(msg);
        // SAFETY: `f` is the importer's logger; all strings are valid NUL-terminated
        // C strings that live across the call; the format is the constant "%s".
        unsafe {
            f(
                env,
                name.as_ptr(),
                status as c_int,
                cat.as_ptr(),
                c"%s".as_ptr(),
                m.as_ptr(),
            )
        };
    };
    Logger::new(Some(Box::new(sink)), logging_on)
}

/// Borrows a C string; `None` for a null pointer or invalid UTF-8.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string valid for `'a`.
unsafe fn text<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated per the caller's contract.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// A slice from an array argument; `None` for a null pointer with `n > 0`.
///
/// # Safety
/// `p` is null or valid for `n` reads of `T` for `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null and valid for n elements per the caller's contract.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from an output array argument.
///
/// # Safety
/// `p` is null or valid for `n` writes of `T` for `'a`, not aliased.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-null and valid for n elements per the caller's contract.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The handle behind a component pointer.
///
/// # Safety
/// `c` is null or a pointer returned by [`instantiate`] for the same `M` and not freed.
unsafe fn handle<'a, M: Model>(c: *mut c_void) -> Option<&'a mut Handle<M>> {
    let h = c as *mut Handle<M>;
    // SAFETY: per the caller's contract `h` is null or a live Handle<M>.
    let h = unsafe { h.as_mut() }?;
    (h.magic == MAGIC).then_some(h)
}

/// Runs an API call on the instance behind `c`: null or foreign pointers give
/// `fmi2Error`, everything else goes through [`Instance::call`].
///
/// # Safety
/// As [`handle`].
unsafe fn with<M: Model>(
    c: *mut c_void,
    call: Call,
    func: &str,
    f: impl FnOnce(&mut Instance<M>) -> Result<(), Fault>,
) -> c_int {
    // SAFETY: forwarded contract.
    let Some(h) = (unsafe { handle::<M>(c) }) else {
        return ERROR;
    };
    match h.inst.call(call, func, f) {
        Ok(((), s)) => s as c_int,
        Err(s) => s as c_int,
    }
}

/// The snapshot behind an FMU state pointer, if this instance handed it out and has not
/// freed it.
///
/// # Safety
/// The addresses in `inst.fmu_states` are live `Box<Core<M>>` allocations.
unsafe fn known_state<'a, M: Model>(inst: &Instance<M>, p: *mut c_void, func: &str) -> Result<&'a mut Core<M>, Fault> {
    if p.is_null() {
        return Err(null_arg(func, "FMUstate"));
    }
    if !inst.fmu_states.contains(&(p as usize)) {
        return Err(Fault::error(format!(
            "{func}: FMUstate {p:?} was not created by this instance or was already freed"
        )));
    }
    // SAFETY: the address is one of ours and still allocated.
    Ok(unsafe { &mut *(p as *mut Core<M>) })
}

fn null_arg(func: &str, arg: &str) -> Fault {
    Fault::error(format!("{func}: argument '{arg}' is a null pointer"))
}

/// `fmi2GetTypesPlatform`
pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`
pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`.
///
/// # Safety
/// Pointers are null or valid C strings / a valid `fmi2CallbackFunctions`.
pub unsafe fn instantiate<M: Model>(
    name: *const c_char,
    fmu_type: c_int,
    guid: *const c_char,
    resource_location: *const c_char,
    functions: *const CallbackFunctions,
    _visible: c_int,
    logging_on: c_int,
) -> *mut c_void {
    // SAFETY: valid or null per contract; copied, never kept as a pointer.
    let Some(cb) = (unsafe { functions.as_ref() }).copied() else {
        return std::ptr::null_mut();
    };
    // SAFETY: per contract.
    let name_s = unsafe { text(name) };
    let mut logger = callback_logger(cb, name_s.unwrap_or("?"), logging_on != 0);
    let Some(name_s) = name_s else {
        logger.log(Status::Error, "fmi2Instantiate: instanceName is null or not UTF-8");
        return std::ptr::null_mut();
    };
    if fmu_type != FMI2_COSIMULATION {
        logger.log(
            Status::Error,
            &format!("fmi2Instantiate: fmuType {fmu_type} requested; this FMU supports Co-Simulation (1) only"),
        );
        return std::ptr::null_mut();
    }
    // SAFETY: per contract.
    let Some(guid_s) = (unsafe { text(guid) }) else {
        logger.log(Status::Error, "fmi2Instantiate: fmuGUID is null");
        return std::ptr::null_mut();
    };
    // SAFETY: per contract.
    let resources = match unsafe { text(resource_location) } {
        None => None,
        Some(uri) => match resources::resource_path(uri) {
            Ok(p) => Some(p),
            Err(e) => {
                logger.log(Status::Warning, &format!("fmi2Instantiate: {e}; resources unavailable"));
                None
            }
        },
    };
    match catch_unwind(AssertUnwindSafe(|| {
        Instance::<M>::new(name_s, guid_s, resources, logger)
    })) {
        Ok(Ok(inst)) => Box::into_raw(Box::new(Handle { magic: MAGIC, inst })) as *mut c_void,
        Ok(Err((mut logger, msg))) => {
            logger.log(Status::Error, &msg);
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` is null or a live component of this FMU.
pub unsafe fn free_instance<M: Model>(c: *mut c_void) {
    // SAFETY: per contract.
    if unsafe { handle::<M>(c) }.is_none() {
        return;
    }
    // SAFETY: `c` came from Box::into_raw in `instantiate` and is freed once.
    let mut b = unsafe { Box::from_raw(c as *mut Handle<M>) };
    b.magic = 0;
    for addr in std::mem::take(&mut b.inst.fmu_states) {
        // SAFETY: every listed address is a live Box<Core<M>> created by this instance.
        drop(unsafe { Box::from_raw(addr as *mut Core<M>) });
    }
    let _ = catch_unwind(AssertUnwindSafe(move || drop(b)));
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` as for [`free_instance`]; `categories` null or valid for `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: *mut c_void,
    on: c_int,
    n: usize,
    categories: *const *const c_char,
) -> c_int {
    unsafe {
        with::<M>(c, Call::SetDebugLogging, "fmi2SetDebugLogging", |h| {
            let cats = slice(categories, n).ok_or_else(|| null_arg("fmi2SetDebugLogging", "categories"))?;
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                names.push(text(p).ok_or_else(|| null_arg("fmi2SetDebugLogging", "categories[i]"))?);
            }
            let unknown = h.logger.set_categories(on != 0, &names);
            for u in unknown {
                h.logger.log(
                    Status::Warning,
                    &format!("fmi2SetDebugLogging: unknown log category '{u}'"),
                );
            }
            Ok(())
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn setup_experiment<M: Model>(
    c: *mut c_void,
    _tol_defined: c_int,
    _tol: f64,
    start: f64,
    stop_defined: c_int,
    stop: f64,
) -> c_int {
    unsafe {
        with::<M>(c, Call::SetupExperiment, "fmi2SetupExperiment", |h| {
            h.setup_experiment(start, (stop_defined != 0).then_some(stop))
        })
    }
}

macro_rules! simple {
    ($(#[$doc:meta])* $fn:ident, $call:expr, $name:literal, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` is null or a live component of this FMU.
        pub unsafe fn $fn<M: Model>(c: *mut c_void) -> c_int {
            unsafe { with::<M>(c, $call, $name, |h| h.$method()) }
        }
    };
}

simple!(
    /// `fmi2EnterInitializationMode`.
    enter_initialization_mode, Call::EnterInitializationMode, "fmi2EnterInitializationMode", enter_initialization
);
simple!(
    /// `fmi2ExitInitializationMode`.
    exit_initialization_mode, Call::ExitInitializationMode, "fmi2ExitInitializationMode", exit_initialization
);
simple!(
    /// `fmi2Terminate`.
    terminate, Call::Terminate, "fmi2Terminate", terminate
);
simple!(
    /// `fmi2Reset`.
    reset, Call::Reset, "fmi2Reset", reset
);

macro_rules! get_set {
    ($get:ident, $set:ident, $t:ty, $gname:literal, $sname:literal, $gm:ident, $sm:ident) => {
        /// Typed get (`fmi2Get*`).
        ///
        /// # Safety
        /// `c` a live component; `vr` and `value` null or valid for `n` elements.
        pub unsafe fn $get<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *mut $t) -> c_int {
            unsafe {
                with::<M>(c, Call::Get, $gname, |h| {
                    let vr = slice(vr, n).ok_or_else(|| null_arg($gname, "vr"))?;
                    let out = slice_mut(value, n).ok_or_else(|| null_arg($gname, "value"))?;
                    h.$gm(vr, out)
                })
            }
        }
        /// Typed set (`fmi2Set*`).
        ///
        /// # Safety
        /// `c` a live component; `vr` and `value` null or valid for `n` elements.
        pub unsafe fn $set<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *const $t) -> c_int {
            unsafe {
                with::<M>(c, Call::Set, $sname, |h| {
                    let vr = slice(vr, n).ok_or_else(|| null_arg($sname, "vr"))?;
                    let v = slice(value, n).ok_or_else(|| null_arg($sname, "value"))?;
                    h.$sm(vr, v)
                })
            }
        }
    };
}

get_set!(
    get_real,
    set_real,
    f64,
    "fmi2GetReal",
    "fmi2SetReal",
    get_real,
    set_real
);
get_set!(
    get_integer,
    set_integer,
    c_int,
    "fmi2GetInteger",
    "fmi2SetInteger",
    get_integer,
    set_integer
);

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` a live component; `vr` and `value` null or valid for `n` elements.
pub unsafe fn get_boolean<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *mut c_int) -> c_int {
    unsafe {
        with::<M>(c, Call::Get, "fmi2GetBoolean", |h| {
            let vr = slice(vr, n).ok_or_else(|| null_arg("fmi2GetBoolean", "vr"))?;
            let out = slice_mut(value, n).ok_or_else(|| null_arg("fmi2GetBoolean", "value"))?;
            let mut b = vec![false; n];
            h.get_boolean(vr, &mut b)?;
            for (o, x) in out.iter_mut().zip(b) {
                *o = x as c_int;
            }
            Ok(())
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` a live component; `vr` and `value` null or valid for `n` elements.
pub unsafe fn set_boolean<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *const c_int) -> c_int {
    unsafe {
        with::<M>(c, Call::Set, "fmi2SetBoolean", |h| {
            let vr = slice(vr, n).ok_or_else(|| null_arg("fmi2SetBoolean", "vr"))?;
            let v = slice(value, n).ok_or_else(|| null_arg("fmi2SetBoolean", "value"))?;
            let b: Vec<bool> = v.iter().map(|&x| x != 0).collect();
            h.set_boolean(vr, &b)
        })
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next call on `c`.
///
/// # Safety
/// `c` a live component; `vr` and `value` null or valid for `n` elements.
pub unsafe fn get_string<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *mut *const c_char) -> c_int {
    unsafe {
        with::<M>(c, Call::Get, "fmi2GetString", |h| {
            let vr = slice(vr, n).ok_or_else(|| null_arg("fmi2GetString", "vr"))?;
            let out = slice_mut(value, n).ok_or_else(|| null_arg("fmi2GetString", "value"))?;
            let strings: Vec<CString> = h.get_string(vr)?.into_iter().map(c_text).collect();
            h.string_cache = strings;
            for (o, s) in out.iter_mut().zip(&h.string_cache) {
                *o = s.as_ptr();
            }
            Ok(())
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// `c` a live component; `vr` and `value` null or valid for `n` elements, each string
/// NUL-terminated.
pub unsafe fn set_string<M: Model>(c: *mut c_void, vr: *const u32, n: usize, value: *const *const c_char) -> c_int {
    unsafe {
        with::<M>(c, Call::Set, "fmi2SetString", |h| {
            let vr = slice(vr, n).ok_or_else(|| null_arg("fmi2SetString", "vr"))?;
            let v = slice(value, n).ok_or_else(|| null_arg("fmi2SetString", "value"))?;
            let mut s = Vec::with_capacity(n);
            for &p in v {
                s.push(text(p).ok_or_else(|| Fault::error("fmi2SetString: a value is null or not UTF-8"))?);
            }
            h.set_string(vr, &s)
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` is null or a live component.
pub unsafe fn do_step<M: Model>(c: *mut c_void, t: f64, h: f64, _no_set_prior: c_int) -> c_int {
    unsafe { with::<M>(c, Call::DoStep, "fmi2DoStep", |hd| hd.do_step(t, h)) }
}

/// `fmi2CancelStep`: never allowed (no asynchronous stepping).
///
/// # Safety
/// `c` is null or a live component.
pub unsafe fn cancel_step<M: Model>(c: *mut c_void) -> c_int {
    unsafe { with::<M>(c, Call::CancelStep, "fmi2CancelStep", |_| Ok(())) }
}

/// `fmi2GetFMUstate`: allocates a snapshot, or overwrites `*state` when it is one.
///
/// # Safety
/// `c` a live component; `state` null or valid, `*state` null or a live FMU state of `c`.
pub unsafe fn get_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2GetFMUstate", |h| {
            let slot = state.as_mut().ok_or_else(|| null_arg("fmi2GetFMUstate", "FMUstate"))?;
            if slot.is_null() {
                let p = Box::into_raw(Box::new(h.snapshot())) as *mut c_void;
                h.fmu_states.push(p as usize);
                *slot = p;
            } else {
                let existing = known_state::<M>(h, *slot, "fmi2GetFMUstate")?;
                h.snapshot_into(existing);
            }
            Ok(())
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `c` a live component; `state` null or a live FMU state of `c`.
pub unsafe fn set_fmu_state<M: Model>(c: *mut c_void, state: *mut c_void) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2SetFMUstate", |h| {
            let s = known_state::<M>(h, state, "fmi2SetFMUstate")?;
            h.restore(s);
            Ok(())
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to null.
///
/// # Safety
/// `c` a live component; `state` null or valid, `*state` null or a live FMU state.
pub unsafe fn free_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2FreeFMUstate", |h| {
            let slot = state.as_mut().ok_or_else(|| null_arg("fmi2FreeFMUstate", "FMUstate"))?;
            if !slot.is_null() {
                known_state::<M>(h, *slot, "fmi2FreeFMUstate")?;
                h.fmu_states.retain(|&a| a != *slot as usize);
                drop(Box::from_raw(*slot as *mut Core<M>));
                *slot = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` a live component; `state` a live FMU state or null; `size` null or valid.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: *mut c_void, state: *mut c_void, size: *mut usize) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2SerializedFMUstateSize", |h| {
            let s = known_state::<M>(h, state, "fmi2SerializedFMUstateSize")?;
            let out = size
                .as_mut()
                .ok_or_else(|| null_arg("fmi2SerializedFMUstateSize", "size"))?;
            *out = h.serialize(s).len();
            Ok(())
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `c` a live component; `state` a live FMU state or null; `bytes` null or valid for
/// `size` writes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut c_char,
    size: usize,
) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2SerializeFMUstate", |h| {
            let s = known_state::<M>(h, state, "fmi2SerializeFMUstate")?;
            let data = h.serialize(s);
            if size < data.len() {
                return Err(Fault::error(format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes is smaller than the state's {} bytes",
                    data.len()
                )));
            }
            let out = slice_mut(bytes as *mut u8, data.len())
                .ok_or_else(|| null_arg("fmi2SerializeFMUstate", "serializedState"))?;
            out.copy_from_slice(&data);
            Ok(())
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `c` a live component; `bytes` null or valid for `size` reads; `state` null or valid,
/// `*state` null or a live FMU state.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: *mut c_void,
    bytes: *const c_char,
    size: usize,
    state: *mut *mut c_void,
) -> c_int {
    unsafe {
        with::<M>(c, Call::FmuState, "fmi2DeSerializeFMUstate", |h| {
            let data = slice(bytes as *const u8, size)
                .ok_or_else(|| null_arg("fmi2DeSerializeFMUstate", "serializedState"))?;
            let slot = state
                .as_mut()
                .ok_or_else(|| null_arg("fmi2DeSerializeFMUstate", "FMUstate"))?;
            let core = h
                .deserialize(data)
                .map_err(|e| Fault::error(format!("fmi2DeSerializeFMUstate: {e}")))?;
            if slot.is_null() {
                let p = Box::into_raw(Box::new(core)) as *mut c_void;
                h.fmu_states.push(p as usize);
                *slot = p;
            } else {
                *known_state::<M>(h, *slot, "fmi2DeSerializeFMUstate")? = core;
            }
            Ok(())
        })
    }
}

/// A function this FMU does not provide (capability flag false, or Model Exchange):
/// `fmi2Error` with a log line saying so.
///
/// # Safety
/// `c` is null or a live component.
pub unsafe fn unsupported<M: Model>(c: *mut c_void, func: &str, why: &str) -> c_int {
    // SAFETY: per contract.
    let Some(h) = (unsafe { handle::<M>(c) }) else {
        return ERROR;
    };
    let msg = format!("{func}: {why}");
    h.inst
        .call(Call::Unsupported, func, |_| -> Result<(), Fault> {
            Err(Fault::error(msg))
        })
        .map_or_else(|s| s as c_int, |_| OK)
}

/// `fmi2GetStatus` and its typed variants: `kind` 2 is `fmi2LastSuccessfulTime` (Real),
/// 3 is `fmi2Terminated` (Boolean). Other kinds concern asynchronous steps, which this
/// FMU never makes: `fmi2Discard`.
///
/// # Safety
/// `c` a live component; `out` null or valid.
pub unsafe fn get_status<M: Model, T>(
    c: *mut c_void,
    func: &str,
    kind: c_int,
    out: *mut T,
    read: impl FnOnce(&Instance<M>, c_int) -> Option<T>,
) -> c_int {
    unsafe {
        with::<M>(c, Call::GetStatus, func, |h| {
            let o = out.as_mut().ok_or_else(|| null_arg(func, "value"))?;
            match read(h, kind) {
                Some(v) => {
                    *o = v;
                    Ok(())
                }
                None => Err(Fault {
                    status: Status::Discard,
                    message: format!("{func}: status kind {kind} is not available (no asynchronous stepping)"),
                }),
            }
        })
    }
}

/// The texts [`describe_text`] hands out, built once per library.
#[derive(Debug)]
pub struct DescribeTexts([CString; 3]);

/// The signature of `ternDescribe`, the one symbol of a Tern FMU binary that FMI does not
/// define: `ternDescribe(DESCRIBE_XML)` is the library's modelDescription.xml,
/// `ternDescribe(DESCRIBE_DOCUMENTATION)` its documentation/index.html,
/// `ternDescribe(DESCRIBE_IDENTIFIER)` its modelIdentifier; null when the model's description
/// fails (then `ternDescribe(DESCRIBE_ERROR)` says why) or for any other `what`. The texts
/// live as long as the library. `fmu-pack` packs a built library with them, so the XML in
/// a `.fmu` is the one its binary was built with and the packer needs no list of models.
pub type DescribeFn = extern "C" fn(what: c_int) -> *const c_char;
/// `ternDescribe` argument: modelDescription.xml.
pub const DESCRIBE_XML: c_int = 0;
/// `ternDescribe` argument: documentation/index.html.
pub const DESCRIBE_DOCUMENTATION: c_int = 1;
/// `ternDescribe` argument: the modelIdentifier.
pub const DESCRIBE_IDENTIFIER: c_int = 2;
/// `ternDescribe` argument: why the description failed (null when it did not).
pub const DESCRIBE_ERROR: c_int = 3;

/// `ternDescribe` of model `M`, its texts kept in `cell`.
pub fn describe_text<M: Model>(cell: &std::sync::OnceLock<DescribeTexts>, what: c_int) -> *const c_char {
    let texts = cell.get_or_init(|| {
        let built = std::panic::catch_unwind(|| -> Result<[String; 2], String> {
            Ok([
                crate::describe::describe::<M>()?.xml,
                crate::describe::documentation_html::<M>()?,
            ])
        });
        let c = |s: String| CString::new(s.replace('\0', " ")).unwrap_or_default();
        let id = c(M::info().identifier.to_owned());
        match built {
            Ok(Ok([xml, doc])) => DescribeTexts([c(xml), c(doc), id]),
            Ok(Err(e)) => DescribeTexts([CString::default(), c(e), id]),
            Err(_) => DescribeTexts([
                CString::default(),
                c("the model panicked while describing itself".into()),
                id,
            ]),
        }
    });
    let [xml, doc, id] = &texts.0;
    let ok = !xml.is_empty();
    match what {
        DESCRIBE_XML if ok => xml.as_ptr(),
        DESCRIBE_DOCUMENTATION if ok => doc.as_ptr(),
        DESCRIBE_IDENTIFIER => id.as_ptr(),
        DESCRIBE_ERROR if !ok => doc.as_ptr(),
        _ => std::ptr::null(),
    }
}

/// Emits every `fmi2*` C symbol of FMI 2.0 for a [`Model`] type, and `ternDescribe`
/// ([`DescribeFn`]). Invoke it once, in the model folder's `fmu.rs`: an `[[example]]` target of
/// type `cdylib` named as the modelIdentifier, which holds nothing else (README, "Adding a
/// model").
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[allow(unsafe_code, non_snake_case, clippy::missing_safety_doc)]
        mod __tern_fmi2_exports {
            use super::*;
            use std::ffi::{c_char, c_int, c_void};
            use $crate::ffi as f;
            type M = $model;
            const ME: &str = "Model Exchange is not supported: this FMU is Co-Simulation only";

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                f::types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                f::version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: *mut c_void,
                on: c_int,
                n: usize,
                cats: *const *const c_char,
            ) -> c_int {
                unsafe { f::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: *const c_char,
                ty: c_int,
                guid: *const c_char,
                res: *const c_char,
                cb: *const f::CallbackFunctions,
                visible: c_int,
                logging: c_int,
            ) -> *mut c_void {
                unsafe { f::instantiate::<M>(name, ty, guid, res, cb, visible, logging) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: *mut c_void) {
                unsafe { f::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: *mut c_void,
                td: c_int,
                tol: f64,
                start: f64,
                sd: c_int,
                stop: f64,
            ) -> c_int {
                unsafe { f::setup_experiment::<M>(c, td, tol, start, sd, stop) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: *mut c_void) -> c_int {
                unsafe { f::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: *mut c_void) -> c_int {
                unsafe { f::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: *mut c_void) -> c_int {
                unsafe { f::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: *mut c_void) -> c_int {
                unsafe { f::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(c: *mut c_void, vr: *const u32, n: usize, v: *mut f64) -> c_int {
                unsafe { f::get_real::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(c: *mut c_void, vr: *const u32, n: usize, v: *mut c_int) -> c_int {
                unsafe { f::get_integer::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(c: *mut c_void, vr: *const u32, n: usize, v: *mut c_int) -> c_int {
                unsafe { f::get_boolean::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: *mut c_void,
                vr: *const u32,
                n: usize,
                v: *mut *const c_char,
            ) -> c_int {
                unsafe { f::get_string::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(c: *mut c_void, vr: *const u32, n: usize, v: *const f64) -> c_int {
                unsafe { f::set_real::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: *mut c_void,
                vr: *const u32,
                n: usize,
                v: *const c_int,
            ) -> c_int {
                unsafe { f::set_integer::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: *mut c_void,
                vr: *const u32,
                n: usize,
                v: *const c_int,
            ) -> c_int {
                unsafe { f::set_boolean::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: *mut c_void,
                vr: *const u32,
                n: usize,
                v: *const *const c_char,
            ) -> c_int {
                unsafe { f::set_string::<M>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: *mut c_void, s: *mut *mut c_void) -> c_int {
                unsafe { f::get_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: *mut c_void, s: *mut c_void) -> c_int {
                unsafe { f::set_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: *mut c_void, s: *mut *mut c_void) -> c_int {
                unsafe { f::free_fmu_state::<M>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: *mut c_void,
                s: *mut c_void,
                size: *mut usize,
            ) -> c_int {
                unsafe { f::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: *mut c_void,
                s: *mut c_void,
                b: *mut c_char,
                size: usize,
            ) -> c_int {
                unsafe { f::serialize_fmu_state::<M>(c, s, b, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: *mut c_void,
                b: *const c_char,
                size: usize,
                s: *mut *mut c_void,
            ) -> c_int {
                unsafe { f::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: *mut c_void,
                _u: *const u32,
                _nu: usize,
                _k: *const u32,
                _nk: usize,
                _dk: *const f64,
                _du: *mut f64,
            ) -> c_int {
                unsafe {
                    f::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        "not provided (providesDirectionalDerivative=false)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: *mut c_void,
                _vr: *const u32,
                _n: usize,
                _o: *const c_int,
                _v: *const f64,
            ) -> c_int {
                unsafe {
                    f::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        "inputs are not interpolated (canInterpolateInputs=false)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: *mut c_void,
                _vr: *const u32,
                _n: usize,
                _o: *const c_int,
                _v: *mut f64,
            ) -> c_int {
                unsafe {
                    f::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        "output derivatives are not provided (maxOutputDerivativeOrder=0)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(c: *mut c_void, t: f64, h: f64, nsp: c_int) -> c_int {
                unsafe { f::do_step::<M>(c, t, h, nsp) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: *mut c_void) -> c_int {
                unsafe { f::cancel_step::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(c: *mut c_void, k: c_int, v: *mut c_int) -> c_int {
                unsafe { f::get_status::<M, c_int>(c, "fmi2GetStatus", k, v, |_, _| None) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: *mut c_void, k: c_int, v: *mut f64) -> c_int {
                unsafe {
                    f::get_status::<M, f64>(c, "fmi2GetRealStatus", k, v, |i, k| {
                        (k == 2).then(|| i.last_successful_time())
                    })
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: *mut c_void, k: c_int, v: *mut c_int) -> c_int {
                unsafe { f::get_status::<M, c_int>(c, "fmi2GetIntegerStatus", k, v, |_, _| None) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: *mut c_void, k: c_int, v: *mut c_int) -> c_int {
                unsafe {
                    f::get_status::<M, c_int>(c, "fmi2GetBooleanStatus", k, v, |i, k| {
                        (k == 3).then(|| i.terminate_requested() as c_int)
                    })
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: *mut c_void, k: c_int, v: *mut *const c_char) -> c_int {
                unsafe { f::get_status::<M, *const c_char>(c, "fmi2GetStringStatus", k, v, |_, _| None) }
            }
            // Model Exchange functions: present (some importers resolve every symbol), never allowed.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: *mut c_void) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2EnterEventMode", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: *mut c_void, _e: *mut c_void) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2NewDiscreteStates", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: *mut c_void) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: *mut c_void,
                _n: c_int,
                _e: *mut c_int,
                _t: *mut c_int,
            ) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2CompletedIntegratorStep", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetTime(c: *mut c_void, _t: f64) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2SetTime", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: *mut c_void, _x: *const f64, _n: usize) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2SetContinuousStates", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: *mut c_void, _x: *mut f64, _n: usize) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2GetDerivatives", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: *mut c_void, _x: *mut f64, _n: usize) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2GetEventIndicators", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: *mut c_void, _x: *mut f64, _n: usize) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2GetContinuousStates", ME) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: *mut c_void,
                _x: *mut f64,
                _n: usize,
            ) -> c_int {
                unsafe { f::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", ME) }
            }

            // Every Co-Simulation symbol has the signature of fmi2FunctionTypes.h, as declared
            // once in fmi2-sys for this layer and the importer: a mismatch does not compile.
            const _: () = {
                use $crate::ffi::sys as t;
                let _: t::GetTextFn = fmi2GetTypesPlatform;
                let _: t::GetTextFn = fmi2GetVersion;
                let _: t::SetDebugLoggingFn = fmi2SetDebugLogging;
                let _: t::InstantiateFn = fmi2Instantiate;
                let _: t::FreeInstanceFn = fmi2FreeInstance;
                let _: t::SetupExperimentFn = fmi2SetupExperiment;
                let _: t::ComponentFn = fmi2EnterInitializationMode;
                let _: t::ComponentFn = fmi2ExitInitializationMode;
                let _: t::ComponentFn = fmi2Terminate;
                let _: t::ComponentFn = fmi2Reset;
                let _: t::GetRealFn = fmi2GetReal;
                let _: t::GetIntegerFn = fmi2GetInteger;
                let _: t::GetIntegerFn = fmi2GetBoolean;
                let _: t::GetStringFn = fmi2GetString;
                let _: t::SetRealFn = fmi2SetReal;
                let _: t::SetIntegerFn = fmi2SetInteger;
                let _: t::SetIntegerFn = fmi2SetBoolean;
                let _: t::SetStringFn = fmi2SetString;
                let _: t::GetFmuStateFn = fmi2GetFMUstate;
                let _: t::SetFmuStateFn = fmi2SetFMUstate;
                let _: t::GetFmuStateFn = fmi2FreeFMUstate;
                let _: t::SerializedFmuStateSizeFn = fmi2SerializedFMUstateSize;
                let _: t::SerializeFmuStateFn = fmi2SerializeFMUstate;
                let _: t::DeSerializeFmuStateFn = fmi2DeSerializeFMUstate;
                let _: t::SetRealInputDerivativesFn = fmi2SetRealInputDerivatives;
                let _: t::GetRealOutputDerivativesFn = fmi2GetRealOutputDerivatives;
                let _: t::DoStepFn = fmi2DoStep;
                let _: t::ComponentFn = fmi2CancelStep;
                let _: t::GetStatusFn = fmi2GetStatus;
                let _: t::GetRealStatusFn = fmi2GetRealStatus;
                let _: t::GetIntegerStatusFn = fmi2GetIntegerStatus;
                let _: t::GetIntegerStatusFn = fmi2GetBooleanStatus;
                let _: t::GetStringStatusFn = fmi2GetStringStatus;
            };

            /// Not part of FMI: what the packer reads from the built library (see
            /// [`describe_text`](f::describe_text)).
            #[unsafe(no_mangle)]
            pub extern "C" fn ternDescribe(what: c_int) -> *const c_char {
                static TEXTS: std::sync::OnceLock<f::DescribeTexts> = std::sync::OnceLock::new();
                f::describe_text::<M>(&TEXTS, what)
            }
            const _: f::DescribeFn = ternDescribe;
        }
    };
}
