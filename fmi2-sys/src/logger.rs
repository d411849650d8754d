//! A logger for Rust importers of FMI 2.0 FMUs (the master, tests, benchmarks); feature `logger`.
//!
//! `fmi2CallbackLogger` is C-variadic; stable Rust can call such a function but not
//! define one, so a ten-line C shim (`src/logger.c`) formats the message and forwards
//! it to [`LogEnv`]'s sink. Pass [`LOGGER`] as `fmi2CallbackFunctions.logger` and a
//! pointer to a live [`LogEnv`] as `componentEnvironment`.

use std::ffi::{CStr, c_char, c_int, c_void};

use crate::LoggerFn;

unsafe extern "C" {
    fn tern_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// The shim, to put in `fmi2CallbackFunctions.logger`.
pub const LOGGER: LoggerFn = tern_fmi2_logger;

/// One formatted log message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Message {
    /// The instance name the FMU gave.
    pub instance: String,
    /// The `fmi2Status` of the message.
    pub status: i32,
    /// The log category.
    pub category: String,
    /// The formatted text.
    pub text: String,
}

/// The non-variadic function the shim hands each formatted message to:
/// `(user, instance, status, category, message)`, all strings NUL-terminated and valid
/// only during the call (any of them may be null if the FMU passed null).
pub type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// The component environment the shim expects: a sink and its user pointer.
#[repr(C)]
#[derive(Debug)]
pub struct LogEnv {
    sink: Sink,
    user: *mut c_void,
}

impl LogEnv {
    /// An environment that forwards every message to `sink` with `user` as its first
    /// argument. Pass a pointer to it as `componentEnvironment`; it (and whatever `user`
    /// points to) must stay at the same address while instances may log to it.
    pub const fn new(sink: Sink, user: *mut c_void) -> Self {
        LogEnv { sink, user }
    }
}

/// Collects messages; give `env()` as `componentEnvironment`. Must outlive the
/// instances that log to it (keep it boxed, do not move it).
#[derive(Debug)]
pub struct Collector {
    env: LogEnv,
    messages: Box<std::sync::Mutex<Vec<Message>>>,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the FMU passes NUL-terminated strings valid during the call.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

unsafe extern "C" fn collect(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `user` is the Mutex owned by the Collector, alive while instances log.
    let m = unsafe { &*(user as *const std::sync::Mutex<Vec<Message>>) };
    let msg = Message {
        instance: lossy(instance),
        status,
        category: lossy(category),
        text: lossy(message),
    };
    if let Ok(mut v) = m.lock() {
        v.push(msg);
    }
}

impl Collector {
    /// A new, empty collector.
    pub fn new() -> Box<Self> {
        let messages = Box::new(std::sync::Mutex::new(Vec::new()));
        let user = &*messages as *const _ as *mut c_void;
        Box::new(Collector {
            env: LogEnv { sink: collect, user },
            messages,
        })
    }
    /// The pointer to pass as `componentEnvironment`.
    pub fn env(&self) -> *mut c_void {
        &self.env as *const LogEnv as *mut c_void
    }
    /// Takes the messages collected so far.
    pub fn take(&self) -> Vec<Message> {
        self.messages
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shim_formats_and_forwards() {
        let c = Collector::new();
        // SAFETY: valid C strings and a live collector env.
        unsafe {
            LOGGER(
                c.env(),
                c"inst".as_ptr(),
                3,
                c"logStatusError".as_ptr(),
                c"%s = %d".as_ptr(),
                c"x".as_ptr(),
                42 as c_int,
            );
            LOGGER(
                c.env(),
                c"inst".as_ptr(),
                1,
                c"logStatusWarning".as_ptr(),
                c"%s".as_ptr(),
                c"100% literal %s".as_ptr(),
            );
        }
        let m = c.take();
        assert_eq!(m.len(), 2);
        assert_eq!(m[0].text, "x = 42");
        assert_eq!(m[0].status, 3);
        assert_eq!(m[1].text, "100% literal %s");
        assert_eq!(m[1].category, "logStatusWarning");
        let long = "y".repeat(5000) + "\0";
        // SAFETY: as above.
        unsafe {
            LOGGER(
                c.env(),
                c"i".as_ptr(),
                0,
                c"logEvents".as_ptr(),
                c"%s".as_ptr(),
                long.as_ptr() as *const c_char,
            )
        };
        assert_eq!(c.take()[0].text.len(), 5000);
    }

    #[test]
    fn custom_sink_through_log_env_new() {
        unsafe extern "C" fn record(
            user: *mut c_void,
            _instance: *const c_char,
            status: c_int,
            _category: *const c_char,
            message: *const c_char,
        ) {
            // SAFETY: `user` is the test's live record; `message` a C string from the shim.
            let seen = unsafe { &mut *(user as *mut (i32, String)) };
            seen.0 = status;
            seen.1 = lossy(message);
        }
        let mut seen = (0i32, String::new());
        let env = LogEnv::new(record, &mut seen as *mut (i32, String) as *mut c_void);
        // SAFETY: a live env; "%d items" with one int argument.
        unsafe {
            LOGGER(
                &env as *const LogEnv as *mut c_void,
                c"i".as_ptr(),
                2,
                c"logEvents".as_ptr(),
                c"%d items".as_ptr(),
                7 as c_int,
            )
        };
        assert_eq!(seen, (2, "7 items".to_owned()));
    }
}
