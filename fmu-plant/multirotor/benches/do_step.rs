//! What one communication step of the `multirotor` FMU costs through the FMI 2.0 C API.
//!
//! A bench cannot link the `cdylib` of this package, so it expands the same export
//! macro itself and calls the generated `extern "C"` functions exactly as an importer
//! does after `dlsym`: through function pointers (hidden from the optimiser with
//! `black_box`, so nothing is inlined across the C boundary), with a GUID, a callbacks
//! struct and the instantiate / setup / initialize sequence.
//!
//! - `do_step/fmi2DoStep_1ms`: one `fmi2DoStep(c, t, 1e-3, fmi2True)` of a hovering
//!   vehicle (one internal RKMK4 substep at the default h_max = 1 ms), the headline
//!   "ns per 1 ms doStep through the C API";
//! - `do_step/set_step_get_1ms`: what a master does each step: `fmi2SetReal` of f and
//!   tau, `fmi2DoStep`, `fmi2GetReal` of 18 outputs (p, v, euler, omega, a, f_specific);
//! - `do_step/ffi_empty_call`: a call through a function pointer to an empty
//!   `extern "C"` function with the signature of `fmi2DoStep`: the FFI floor.
//!
//! Time advances by exactly 1 ms per iteration and is never reset, so every step is
//! contiguous with the previous one (the FMU refuses anything else).

use std::ffi::{CString, c_char, c_int, c_void};
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fmu_export::ffi::CallbackFunctions;
use multirotor::vr;

fmu_export::export_fmu!(multirotor::Multirotor);

const FMI2_OK: c_int = 0;
const FMI2_TRUE: c_int = 1;
const FMI2_COSIMULATION: c_int = 1;
/// Communication step [s].
const H: f64 = 1e-3;

/// `fmi2Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions,
/// visible, loggingOn)`.
type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> *mut c_void;

/// The subset of `fmi2Functions.h` the benches use, as an importer holds it.
#[derive(Clone, Copy)]
struct Api {
    instantiate: InstantiateFn,
    free_instance: unsafe extern "C" fn(*mut c_void),
    setup_experiment: unsafe extern "C" fn(*mut c_void, c_int, f64, f64, c_int, f64) -> c_int,
    enter_initialization_mode: unsafe extern "C" fn(*mut c_void) -> c_int,
    exit_initialization_mode: unsafe extern "C" fn(*mut c_void) -> c_int,
    set_real: unsafe extern "C" fn(*mut c_void, *const u32, usize, *const f64) -> c_int,
    get_real: unsafe extern "C" fn(*mut c_void, *const u32, usize, *mut f64) -> c_int,
    do_step: unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> c_int,
}

impl Api {
    /// The exported symbols, as `dlsym` would hand them out.
    fn load() -> Self {
        use __tern_fmi2_exports as fmi;
        black_box(Api {
            instantiate: fmi::fmi2Instantiate,
            free_instance: fmi::fmi2FreeInstance,
            setup_experiment: fmi::fmi2SetupExperiment,
            enter_initialization_mode: fmi::fmi2EnterInitializationMode,
            exit_initialization_mode: fmi::fmi2ExitInitializationMode,
            set_real: fmi::fmi2SetReal,
            get_real: fmi::fmi2GetReal,
            do_step: fmi::fmi2DoStep,
        })
    }
}

/// One initialized, hovering instance and its communication time, counted in whole
/// steps so that `t = k H` never accumulates rounding.
struct Slave {
    api: Api,
    c: *mut c_void,
    k: u64,
    /// m g at the start values: the thrust that holds the vehicle still.
    hover_thrust: f64,
}

impl Slave {
    fn new(api: Api) -> Self {
        let described = fmu_export::describe::describe::<multirotor::Multirotor>().expect("the model describes itself");
        let start = described.table.start_store();
        let hover_thrust = start.real[vr::M as usize] * start.real[vr::G as usize];
        let guid = CString::new(described.guid).expect("GUID without NUL");
        let callbacks = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        let (name, no_resources) = (c"bench".as_ptr(), std::ptr::null());
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the call (the
        // FMU copies them); a null resource location is allowed.
        let c = unsafe { (api.instantiate)(name, FMI2_COSIMULATION, guid.as_ptr(), no_resources, &callbacks, 0, 0) };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        // SAFETY: `c` is a live instance; the value arrays are valid for their lengths.
        unsafe {
            assert_eq!((api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), FMI2_OK);
            assert_eq!((api.enter_initialization_mode)(c), FMI2_OK);
            assert_eq!((api.set_real)(c, &vr::F, 1, &hover_thrust), FMI2_OK);
            assert_eq!((api.exit_initialization_mode)(c), FMI2_OK);
        }
        Slave {
            api,
            c,
            k: 0,
            hover_thrust,
        }
    }

    /// `fmi2DoStep` from `k H` to `(k + 1) H`.
    #[inline(always)]
    fn step(&mut self) -> c_int {
        let t = self.k as f64 * H;
        self.k += 1;
        // SAFETY: `c` is a live, initialized instance.
        unsafe { (self.api.do_step)(self.c, t, H, FMI2_TRUE) }
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: `c` is live and freed exactly once.
        unsafe { (self.api.free_instance)(self.c) }
    }
}

/// Runs `iters` iterations of `body` and returns their wall time; panics on a failed call.
fn timed(iters: u64, mut body: impl FnMut() -> c_int) -> Duration {
    let start = Instant::now();
    for _ in 0..iters {
        let status = body();
        assert_eq!(status, FMI2_OK, "an FMI call failed");
    }
    start.elapsed()
}

/// The outputs a master reads every step: p, v, euler, omega, a, f_specific.
fn output_vrs() -> [u32; 18] {
    let mut out = [0; 18];
    for (i, base) in [vr::P, vr::V, vr::EULER, vr::OMEGA, vr::A, vr::F_SPECIFIC]
        .into_iter()
        .enumerate()
    {
        for j in 0..3 {
            out[3 * i + j] = base + j as u32;
        }
    }
    out
}

fn bench_do_step(c: &mut Criterion) {
    let api = Api::load();
    let mut g = c.benchmark_group("do_step");

    let mut slave = Slave::new(api);
    g.bench_function("fmi2DoStep_1ms", |b| {
        b.iter_custom(|iters| timed(iters, || slave.step()))
    });
    drop(slave);

    let mut slave = Slave::new(api);
    let input_vrs = [vr::F, vr::TAU, vr::TAU + 1, vr::TAU + 2];
    let outputs = output_vrs();
    let mut y = [0.0; 18];
    g.bench_function("set_step_get_1ms", |b| {
        b.iter_custom(|iters| {
            timed(iters, || {
                // Small alternating torques keep the vehicle near hover however long it runs.
                let s = if slave.k.is_multiple_of(2) { 1e-4 } else { -1e-4 };
                let u = [slave.hover_thrust, s, -s, 0.5 * s];
                // SAFETY: live instance; arrays valid for their lengths.
                let set = unsafe { (api.set_real)(slave.c, input_vrs.as_ptr(), input_vrs.len(), u.as_ptr()) };
                let step = slave.step();
                // SAFETY: as above; `y` has room for every output.
                let get = unsafe { (api.get_real)(slave.c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()) };
                black_box(&y);
                set.max(step).max(get)
            })
        })
    });
    drop(slave);

    let empty: unsafe extern "C" fn(*mut c_void, f64, f64, c_int) -> c_int = black_box(empty_do_step);
    let mut k = 0u64;
    g.bench_function("ffi_empty_call", |b| {
        b.iter_custom(|iters| {
            timed(iters, || {
                let t = k as f64 * H;
                k += 1;
                // SAFETY: the function ignores its arguments.
                unsafe { black_box(empty)(black_box(std::ptr::null_mut()), t, H, FMI2_TRUE) }
            })
        })
    });
    g.finish();
}

/// The FFI baseline: an `extern "C"` function with `fmi2DoStep`'s signature that does
/// nothing.
#[inline(never)]
extern "C" fn empty_do_step(_c: *mut c_void, _t: f64, _h: f64, _no_set_prior: c_int) -> c_int {
    FMI2_OK
}

criterion_group!(benches, bench_do_step);
criterion_main!(benches);
