//! The exported C functions, called exactly as an importer calls them.
#![allow(unsafe_code, clippy::missing_safety_doc)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::ptr::{null, null_mut};

use fmi2_sys::logger::{Collector, LOGGER};
use fmu_export::ffi::CallbackFunctions;
use fmu_export::state::StateError;
use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable};

/// A first-order integrator x' = u with a feedthrough output y = g u.
#[derive(Debug, Clone)]
struct Probe {
    x: f64,
    substeps: i32,
}

const K: u32 = 0;
const GAIN: u32 = 1;
const U: u32 = 2;
const X: u32 = 3;
const Y: u32 = 4;
const DT_MAX: u32 = 5;
const N: u32 = 0;
const SUBSTEPS: u32 = 1;
const PANIC: u32 = 0;
const LABEL: u32 = 0;

impl Model for Probe {
    type Config = f64;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "probe",
            name: "probe",
            description: "test model",
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
            documentation: "",
        }
    }
    fn variables() -> Vec<Variable> {
        vec![
            Variable::parameter(K, "k", "fixed", 2.0).min(0.0),
            Variable::tunable(GAIN, "gain", "tunable", 1.0),
            Variable::parameter(DT_MAX, "dt_max", "max step", 0.01).unit("s"),
            Variable::input(U, "u", "input", 0.0),
            Variable::output(X, "x", "state"),
            Variable::output(Y, "y", "gain * u").feedthrough(&["u"]),
            Variable::parameter(N, "n", "integer", 3).min(0.0).max(10.0),
            Variable::output_of(SUBSTEPS, "substeps", "substeps so far", 0),
            Variable::parameter(PANIC, "panic_in_step", "panic", false),
            Variable::parameter(LABEL, "label", "string", "hello"),
        ]
    }
    fn configure(s: &Store, _c: &mut Ctx<'_>) -> Result<f64, ModelError> {
        if s.integer[N as usize] == 7 {
            return Err(ModelError::Error("n = 7 is refused".into()));
        }
        Ok(s.real[DT_MAX as usize])
    }
    fn new(_s: &Store) -> Self {
        Probe { x: 0.0, substeps: 0 }
    }
    fn initialize(&mut self, dt_max: &f64, s: &mut Store, _c: &mut Ctx<'_>) -> Result<(), ModelError> {
        self.x = 0.0;
        self.substeps = 0;
        self.outputs(dt_max, s, 0.0);
        Ok(())
    }
    fn step(&mut self, _: &f64, s: &mut Store, _t: f64, dt: f64, _c: &mut Ctx<'_>) -> Result<(), ModelError> {
        if s.boolean[PANIC as usize] {
            panic!("model bug on purpose");
        }
        self.x += s.real[U as usize] * dt;
        self.substeps += 1;
        Ok(())
    }
    fn outputs(&mut self, _: &f64, s: &mut Store, _t: f64) {
        s.real[X as usize] = self.x;
        s.real[Y as usize] = s.real[GAIN as usize] * s.real[U as usize];
        s.integer[SUBSTEPS as usize] = self.substeps;
    }
    /// The configuration is the maximum step, read once at initialization.
    fn max_step(&self, dt_max: &f64, _s: &Store) -> f64 {
        *dt_max
    }
    fn save(&self, w: &mut StateWriter) {
        w.f64(self.x);
        w.u32(self.substeps as u32);
    }
    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        self.x = r.f64()?;
        self.substeps = r.u32()? as i32;
        Ok(())
    }
}

fmu_export::export_fmu!(Probe);
use __tern_fmi2_exports::*;

const OK: c_int = 0;
const DISCARD: c_int = 2;
const ERROR: c_int = 3;

struct Inst {
    c: *mut c_void,
    log: Box<Collector>,
    _cb: Box<CallbackFunctions>,
}

// The instance is used by one thread at a time (moved, never shared).
unsafe impl Send for Inst {}

fn guid() -> CString {
    CString::new(fmu_export::describe::describe::<Probe>().unwrap().guid).unwrap()
}

fn instantiate_with(name: &CStr, ty: c_int, guid: &CStr) -> Inst {
    let log = Collector::new();
    let cb = Box::new(CallbackFunctions {
        logger: Some(LOGGER),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log.env(),
    });
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            c"file:///tmp/res%20dir".as_ptr(),
            &*cb,
            0,
            0,
        )
    };
    Inst { c, log, _cb: cb }
}

fn instantiate() -> Inst {
    let i = instantiate_with(c"probe1", 1, &guid());
    assert!(!i.c.is_null());
    i
}

impl Inst {
    fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(fmi2ExitInitializationMode(self.c), OK);
        }
    }
    fn set(&self, vr: u32, v: f64) -> c_int {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, OK);
        v
    }
    fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
    fn messages(&self) -> String {
        self.log
            .take()
            .into_iter()
            .map(|m| format!("[{}] {}\n", m.category, m.text))
            .collect()
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

#[test]
fn lifecycle_values_and_exact_time() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, 1.5), OK);
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(i.step(t, 1e-3), OK);
        t += 1e-3; // a summed float, as naive masters do: the FMU keeps ticks
    }
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(i.c, 2, &mut last) }, OK);
    assert_eq!(last, 1.0, "time is kept in integer ticks");
    assert!((i.get(X) - 1.5).abs() < 1e-12);
    assert_eq!(i.get(Y), 1.5);
    unsafe {
        assert_eq!(fmi2Terminate(i.c), OK);
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(i.c, &X, 1, &mut v), OK, "get after terminate is allowed");
    }
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }.to_str().unwrap(), "2.0");
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }.to_str().unwrap(),
        "default"
    );
}

#[test]
fn substeps_respect_max_step_and_variable_steps_are_allowed() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, 1.0), OK);
    assert_eq!(i.step(0.0, 0.035), OK);
    let mut n = 0;
    unsafe { fmi2GetInteger(i.c, &SUBSTEPS, 1, &mut n) };
    assert_eq!(n, 4, "0.035 s with dt_max 0.01 needs 4 substeps");
    assert_eq!(i.step(0.035, 0.001), OK);
    assert_eq!(i.step(0.036, 0.5), OK);
    assert!((i.get(X) - 0.536).abs() < 1e-12);
    // a non-contiguous communication point is refused
    assert_eq!(i.step(0.9, 0.1), ERROR);
    assert!(i.messages().contains("differs from the FMU's time"));
}

#[test]
fn feedthrough_output_follows_inputs_before_the_step() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, 3.0), OK);
    assert_eq!(i.get(Y), 3.0);
    assert_eq!(i.set(GAIN, 2.0), OK, "tunable parameter in step mode");
    assert_eq!(i.get(Y), 6.0);
}

#[test]
fn wrong_call_order_is_refused_and_logged() {
    let i = instantiate();
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    let m = i.messages();
    assert!(m.contains("fmi2DoStep: not allowed in state Instantiated"), "{m}");
    // after the error only the allowed calls work: reset brings it back
    assert_eq!(unsafe { fmi2EnterInitializationMode(i.c) }, ERROR);
    assert!(i.messages().contains("not allowed in state Error"));
    assert_eq!(unsafe { fmi2Reset(i.c) }, OK);
    i.init();
    assert_eq!(unsafe { fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(i.c) }, OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(i.c) }, ERROR);
    assert_eq!(unsafe { fmi2Reset(i.c) }, OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), ERROR);
        assert_eq!(fmi2Reset(i.c), OK);
    }
    i.init();
    unsafe {
        assert_eq!(fmi2Terminate(i.c), OK);
        assert_eq!(fmi2DoStep(i.c, 0.0, 1e-3, 1), ERROR);
        assert_eq!(fmi2CancelStep(i.c), ERROR);
    }
    // Model Exchange functions answer with an error that says why
    assert_eq!(unsafe { fmi2Reset(i.c) }, OK);
    assert_eq!(unsafe { fmi2SetTime(i.c, 0.0) }, ERROR);
    assert!(i.messages().contains("Co-Simulation only"));
}

#[test]
fn bad_value_references_and_types() {
    let i = instantiate();
    i.init();
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(i.c, &999, 1, &mut v) }, ERROR);
    assert!(i.messages().contains("unknown Real value reference 999"));
    unsafe { fmi2Reset(i.c) };
    i.init();
    // value reference 3 is a Real; no Integer has it (2 is the layer's max_substeps)
    let mut n = 0;
    assert_eq!(unsafe { fmi2GetInteger(i.c, &X, 1, &mut n) }, ERROR);
    assert!(i.messages().contains("unknown Integer value reference 3"));
}

#[test]
fn nan_infinity_and_ranges_are_refused_with_the_name() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, f64::NAN), ERROR);
    assert!(i.messages().contains("'u' is not a finite number"));
    unsafe { fmi2Reset(i.c) };
    assert_eq!(i.set(K, f64::INFINITY), ERROR);
    unsafe { fmi2Reset(i.c) };
    assert_eq!(i.set(K, -1.0), ERROR);
    assert!(i.messages().contains("'k' = -1 is below its minimum 0"));
    unsafe { fmi2Reset(i.c) };
    assert_eq!(unsafe { fmi2SetInteger(i.c, &N, 1, &11) }, ERROR);
    assert!(i.messages().contains("'n' = 11 is outside"));
}

#[test]
fn fixed_parameter_after_initialization_is_refused() {
    let i = instantiate();
    assert_eq!(i.set(K, 3.0), OK, "before initialization");
    i.init();
    assert_eq!(i.set(K, 4.0), ERROR);
    assert!(
        i.messages()
            .contains("fixed parameter 'k' cannot be set in state StepComplete")
    );
    // outputs are never settable
    unsafe { fmi2Reset(i.c) };
    assert_eq!(i.set(X, 1.0), ERROR);
}

#[test]
fn initialization_errors_are_reported() {
    let i = instantiate();
    unsafe {
        assert_eq!(fmi2SetInteger(i.c, &N, 1, &7), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
        assert_eq!(fmi2ExitInitializationMode(i.c), ERROR);
    }
    assert!(i.messages().contains("n = 7 is refused"));
}

#[test]
fn null_pointers_never_dereferenced() {
    let i = instantiate();
    i.init();
    unsafe {
        assert_eq!(fmi2DoStep(null_mut(), 0.0, 1e-3, 1), ERROR);
        assert_eq!(fmi2GetReal(i.c, null(), 1, null_mut()), ERROR);
        assert!(i.messages().contains("argument 'vr' is a null pointer"));
        fmi2Reset(i.c);
    }
    i.init();
    unsafe {
        assert_eq!(
            fmi2GetReal(i.c, null(), 0, null_mut()),
            OK,
            "zero-length arrays may be null"
        );
        assert_eq!(fmi2GetFMUstate(i.c, null_mut()), ERROR);
        fmi2Reset(i.c);
        assert_eq!(fmi2SetFMUstate(i.c, null_mut()), ERROR);
        fmi2FreeInstance(null_mut());
        let cb = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        };
        assert!(fmi2Instantiate(null(), 1, guid().as_ptr(), null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(c"x".as_ptr(), 1, guid().as_ptr(), null(), null(), 0, 0).is_null());
        assert!(fmi2Instantiate(c"x".as_ptr(), 1, null(), null(), &cb, 0, 0).is_null());
    }
}

#[test]
fn instantiate_checks_type_and_guid() {
    let i = instantiate_with(c"me", 0, &guid());
    assert!(i.c.is_null());
    assert!(i.messages().contains("Co-Simulation (1) only"));
    let i = instantiate_with(c"stale", 1, c"{00000000-0000-0000-0000-000000000000}");
    assert!(i.c.is_null());
    assert!(i.messages().contains("does not match"));
    let i = instantiate_with(c"", 1, &guid());
    assert!(i.c.is_null());
}

#[test]
fn a_panicking_model_returns_error_and_the_process_lives() {
    let i = instantiate();
    unsafe { assert_eq!(fmi2SetBoolean(i.c, &PANIC, 1, &1), OK) };
    i.init();
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    let m = i.messages();
    assert!(m.contains("panicked: model bug on purpose"), "{m}");
    assert_eq!(i.step(0.0, 1e-3), ERROR, "Error state");
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(i.c, &X, 1, &mut v) },
        OK,
        "get is allowed in Error state"
    );
}

#[test]
fn strings_get_and_set() {
    let i = instantiate();
    let s = CString::new("world").unwrap();
    let p = s.as_ptr();
    unsafe { assert_eq!(fmi2SetString(i.c, &LABEL, 1, &p), OK) };
    i.init();
    let mut out: *const c_char = null();
    unsafe {
        assert_eq!(fmi2GetString(i.c, &LABEL, 1, &mut out), OK);
        assert_eq!(CStr::from_ptr(out).to_str().unwrap(), "world");
    }
}

#[test]
fn debug_logging_categories() {
    let i = instantiate();
    unsafe {
        let cats = [c"logCalls".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), OK);
    }
    i.init();
    let m = i.messages();
    assert!(m.contains("[logCalls] fmi2EnterInitializationMode"), "{m}");
    unsafe {
        let cats = [c"noSuchCategory".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(i.c, 1, 1, cats.as_ptr()), 1, "warning");
        let cats = [c"logStatusError".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(i.c, 0, 1, cats.as_ptr()), OK);
    }
    assert!(i.messages().contains("unknown log category 'noSuchCategory'"));
    assert_eq!(i.set(U, f64::NAN), ERROR);
    assert!(
        !i.messages().contains("not a finite"),
        "logStatusError was switched off"
    );
}

fn run(i: &Inst, from: f64, n: usize) -> Vec<u64> {
    let mut out = Vec::new();
    let mut t = from;
    for k in 0..n {
        i.set(U, (k as f64 * 0.37).sin());
        assert_eq!(i.step(t, 1e-3), OK);
        t += 1e-3;
        out.push(i.get(X).to_bits());
    }
    out
}

#[test]
fn fmu_state_get_set_and_serialize_round_trip() {
    let i = instantiate();
    i.init();
    run(&i, 0.0, 10);
    let mut s: *mut c_void = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), OK) };
    let a = run(&i, 0.01, 20);
    unsafe { assert_eq!(fmi2SetFMUstate(i.c, s), OK) };
    let b = run(&i, 0.01, 20);
    assert_eq!(a, b, "restored run continues bit-identically");

    let mut size = 0usize;
    unsafe { assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut size), OK) };
    let mut bytes = vec![0 as c_char; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr(), size - 1),
            ERROR,
            "buffer too small"
        );
        fmi2Reset(i.c);
        assert_eq!(fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr(), size), OK);
    }
    let j = instantiate();
    let mut s2: *mut c_void = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(j.c, bytes.as_ptr(), size, &mut s2), OK);
        assert_eq!(fmi2SetFMUstate(j.c, s2), OK);
    }
    assert_eq!(run(&j, 0.01, 20), a, "deserialized in another instance");
    // corrupted and truncated bytes are refused
    let mut bad = bytes.clone();
    bad[size / 2] ^= 1;
    let mut s3: *mut c_void = null_mut();
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(j.c, bad.as_ptr(), size, &mut s3), ERROR);
        fmi2Reset(j.c);
        assert_eq!(fmi2DeSerializeFMUstate(j.c, bytes.as_ptr(), size - 3, &mut s3), ERROR);
        assert!(s3.is_null());
        fmi2Reset(j.c);
        assert_eq!(fmi2FreeFMUstate(j.c, &mut s2), OK);
        assert!(s2.is_null());
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), OK);
    }
    assert!(j.messages().contains("checksum"));
}

#[test]
fn fmu_state_overwrite_reuses_the_snapshot() {
    let i = instantiate();
    i.init();
    let mut s: *mut c_void = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), OK) };
    let first = s;
    run(&i, 0.0, 5);
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), OK) };
    assert_eq!(s, first, "an existing state is overwritten in place");
    let a = run(&i, 0.005, 5);
    unsafe { fmi2SetFMUstate(i.c, s) };
    assert_eq!(run(&i, 0.005, 5), a);
    unsafe { fmi2FreeFMUstate(i.c, &mut s) };
}

#[test]
fn discard_on_non_finite_output() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, 1e308), OK);
    assert_eq!(i.step(0.0, 1.0), OK);
    assert_eq!(i.step(1.0, 10.0), DISCARD, "x overflows to infinity");
    assert!(i.messages().contains("output 'x' is inf"));
    let mut terminated = 0;
    unsafe {
        assert_eq!(fmi2GetBooleanStatus(i.c, 3, &mut terminated), OK);
        assert_eq!(fmi2Terminate(i.c), OK, "terminate is allowed after a discarded step");
    }
}

#[test]
fn two_instances_on_two_threads_match_one_alone() {
    let reference = {
        let i = instantiate();
        i.init();
        run(&i, 0.0, 500)
    };
    let handles: Vec<_> = (0..2)
        .map(|_| {
            let i = instantiate();
            std::thread::spawn(move || {
                i.init();
                run(&i, 0.0, 500)
            })
        })
        .collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), reference);
    }
}

#[test]
fn foreign_or_freed_fmu_states_are_refused_and_leftovers_freed_with_the_instance() {
    let i = instantiate();
    i.init();
    let mut s: *mut c_void = null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(i.c, &mut s), OK) };
    let j = instantiate();
    j.init();
    unsafe {
        assert_eq!(fmi2SetFMUstate(j.c, s), ERROR, "a state of another instance");
    }
    assert!(j.messages().contains("was not created by this instance"));
    let mut copy = s;
    unsafe {
        assert_eq!(fmi2FreeFMUstate(i.c, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(i.c, &mut copy), ERROR, "double free is refused");
    }
    // states never freed by the importer are released by fmi2FreeInstance (checked by
    // running this under valgrind/ASan; here: no crash, no double free)
    let k = instantiate();
    k.init();
    for _ in 0..10 {
        let mut t: *mut c_void = null_mut();
        unsafe { assert_eq!(fmi2GetFMUstate(k.c, &mut t), OK) };
    }
    drop(k);
}

#[test]
fn non_finite_feedthrough_output_is_refused_on_get() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(GAIN, 10.0), OK);
    assert_eq!(i.set(U, 1e308), OK);
    let mut v = 0.0;
    assert_eq!(
        unsafe { fmi2GetReal(i.c, &Y, 1, &mut v) },
        DISCARD,
        "y = 10 * 1e308 overflows"
    );
    assert!(i.messages().contains("output 'y' is inf after setting inputs"));
    assert_eq!(i.set(U, 1.0), OK, "the instance stays usable with other inputs");
    assert_eq!(i.get(Y), 10.0);
}

/// Fuzz finding 1: the second get after a discarded one answered fmi2OK with y = inf.
#[test]
fn a_non_finite_output_is_refused_on_every_get_not_only_the_first() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(GAIN, 10.0), OK);
    assert_eq!(i.set(U, 1e308), OK);
    for n in 0..3 {
        let mut v = 0.0;
        assert_eq!(unsafe { fmi2GetReal(i.c, &Y, 1, &mut v) }, DISCARD, "get number {n}");
    }
    assert!(i.messages().contains("'y' is inf"));
    assert_eq!(i.set(U, 1.0), OK);
    assert_eq!(i.get(Y), 10.0);
}

/// Fuzz finding 1, initialization mode: a get answered fmi2Discard, then
/// fmi2ExitInitializationMode answered fmi2OK with the infinite output.
#[test]
fn exit_initialization_after_a_discarded_get_is_refused_too() {
    let i = instantiate();
    unsafe {
        assert_eq!(fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(i.c), OK);
    }
    assert_eq!(i.set(GAIN, 10.0), OK);
    assert_eq!(i.set(U, 1e308), OK);
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(i.c, &Y, 1, &mut v) }, DISCARD);
    assert_ne!(unsafe { fmi2ExitInitializationMode(i.c) }, OK);
    assert_eq!(unsafe { fmi2GetReal(i.c, &Y, 1, &mut v) }, DISCARD, "still refused");
    assert_eq!(i.set(U, 1.0), OK, "still in initialization mode, inputs can be fixed");
    assert_eq!(unsafe { fmi2ExitInitializationMode(i.c) }, OK);
    assert_eq!(i.get(Y), 10.0);
}

/// After a discarded step the values may still be read (for debugging), but a non-finite
/// one never with fmi2OK.
#[test]
fn after_a_discarded_step_a_non_finite_value_is_not_returned_with_ok() {
    let i = instantiate();
    i.init();
    assert_eq!(i.set(U, 1e308), OK);
    assert_eq!(i.step(0.0, 1.0), OK);
    assert_eq!(i.step(1.0, 10.0), DISCARD);
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(i.c, &X, 1, &mut v) }, DISCARD);
    assert_eq!(v, f64::INFINITY);
}

/// Serializes the instance's current state, lets `edit` change the payload, seals it again
/// (as anyone can: FNV-1a is no signature) and answers what fmi2DeSerializeFMUstate says.
fn resealed(i: &Inst, edit: impl FnOnce(&mut Vec<u8>)) -> c_int {
    let mut s: *mut c_void = null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(i.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(i.c, s, &mut size), OK);
    }
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(i.c, s, bytes.as_mut_ptr() as *mut c_char, size),
            OK
        );
        fmi2FreeFMUstate(i.c, &mut s);
    }
    let g = guid();
    let mut payload = fmu_export::state::unseal(g.to_str().unwrap(), &bytes).unwrap().to_vec();
    edit(&mut payload);
    let sealed = fmu_export::state::seal(g.to_str().unwrap(), &payload);
    let j = instantiate();
    let mut t: *mut c_void = null_mut();
    let st = unsafe { fmi2DeSerializeFMUstate(j.c, sealed.as_ptr() as *const c_char, sealed.len(), &mut t) };
    if st == OK {
        unsafe { fmi2FreeFMUstate(j.c, &mut t) };
    } else {
        i.log.take();
        assert!(j.messages().contains("serialized state"), "the message says why");
    }
    st
}

/// Offset of Real value reference `vr` in the layer's payload: FSM state (1), time (8),
/// has-stop (1), stop (8), dirty (1), initialized (1), length of the Reals (8).
fn real_at(vr: u32) -> usize {
    28 + 8 * vr as usize
}

/// Fuzz finding 5: a resealed state with NaN inputs or parameters, out-of-range values or
/// the instance state set to Fatal was accepted.
#[test]
fn resealed_states_are_checked_as_strictly_as_the_setters() {
    let i = instantiate();
    i.init();
    run(&i, 0.0, 3);
    assert_eq!(resealed(&i, |_| {}), OK, "an unedited state is accepted");
    let put =
        |vr: u32, x: f64| move |p: &mut Vec<u8>| p[real_at(vr)..real_at(vr) + 8].copy_from_slice(&x.to_le_bytes());
    assert_eq!(resealed(&i, put(U, f64::NAN)), ERROR, "NaN input");
    assert_eq!(resealed(&i, put(GAIN, f64::INFINITY)), ERROR, "infinite parameter");
    assert_eq!(resealed(&i, put(K, -1.0)), ERROR, "parameter below its minimum 0");
    assert_eq!(
        resealed(&i, put(X, f64::INFINITY)),
        OK,
        "an output may be non-finite (state after a discard)"
    );
    for fsm in [5u8, 6] {
        assert_eq!(resealed(&i, |p| p[0] = fsm), ERROR, "FSM state {fsm} (Error, Fatal)");
    }
    assert_eq!(
        resealed(&i, |p| p[1..9].copy_from_slice(&i64::MAX.to_le_bytes())),
        ERROR,
        "time out of range"
    );
}

/// Fuzz finding 4: one fmi2DoStep had no bound on its work (h = 1e6 s at h_max = 1 ms took
/// minutes). The layer's max_substeps parameter bounds it; the refusal names h, h_max and
/// the limit.
#[test]
fn a_step_needing_more_substeps_than_max_substeps_is_refused() {
    let table = fmu_export::describe::describe::<Probe>().unwrap().table;
    let v = table
        .by_name("max_substeps")
        .expect("the layer adds max_substeps to every FMU");
    assert_eq!(v.start, fmu_export::Value::Integer(100_000));
    let vr = v.vr;

    let i = instantiate();
    i.init();
    let t0 = std::time::Instant::now();
    assert_eq!(i.step(0.0, 1e6), ERROR, "1e8 substeps of 10 ms");
    assert!(t0.elapsed().as_secs_f64() < 1.0, "refused before any work");
    let m = i.messages();
    assert!(
        m.contains("h = 1000000 s") && m.contains("h_max = 0.01 s") && m.contains("max_substeps = 100000"),
        "{m}"
    );

    let j = instantiate();
    unsafe {
        assert_eq!(fmi2SetInteger(j.c, &vr, 1, &10), OK);
        assert_eq!(fmi2SetInteger(j.c, &vr, 1, &0), ERROR, "at least one substep");
    }
    let j = instantiate();
    unsafe { assert_eq!(fmi2SetInteger(j.c, &vr, 1, &10), OK) };
    j.init();
    assert_eq!(j.step(0.0, 0.1), OK, "10 substeps are allowed");
    assert_eq!(j.step(0.1, 0.11), ERROR, "11 are not");
}
