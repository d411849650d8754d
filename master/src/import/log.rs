//! The per-instance log sink: receives the FMU's messages through the `fmi2-sys` logger shim,
//! keeps the last [`LOG_LINES`] for error reports and prints them live when verbose.

use std::collections::VecDeque;
use std::ffi::{CStr, c_char, c_int, c_void};
use std::io::Write;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::NonNull;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use fmi2_sys::logger::LogEnv;

use super::ffi::{self, CallbackFunctions};

/// How many log lines an instance keeps for error reports.
pub const LOG_LINES: usize = 20;

/// The lines, newest last, with a running count of every line ever received.
#[derive(Debug)]
pub(crate) struct LogState {
    /// Instance name, for live printing.
    name: String,
    /// Print every line to stderr as it arrives.
    verbose: bool,
    lines: Mutex<VecDeque<String>>,
    /// Number of lines received so far (read before each call to find its own lines).
    count: AtomicU64,
}

impl LogState {
    fn push(&self, line: String) {
        if self.verbose {
            // Never panic here (this runs inside a C callback): ignore a closed stderr.
            let _ = writeln!(std::io::stderr().lock(), "[{}] {line}", self.name);
        }
        let mut lines = self.lines.lock().unwrap_or_else(|e| e.into_inner());
        if lines.len() == LOG_LINES {
            lines.pop_front();
        }
        lines.push_back(line);
        self.count.fetch_add(1, Ordering::Release);
    }
}

/// The logger half of an instance: the callbacks struct given to `fmi2Instantiate` and the
/// sink it points to. Each part is a separate heap allocation owned through a raw pointer,
/// so that their addresses never change and no `Box` uniqueness is asserted while the FMU
/// holds pointers into them (some FMUs keep the pointer to the callbacks struct rather
/// than a copy).
#[derive(Debug)]
pub(crate) struct InstanceLog {
    state: NonNull<LogState>,
    env: NonNull<LogEnv>,
    callbacks: NonNull<CallbackFunctions>,
    /// Never free the allocations (see [`InstanceLog::keep_forever`]).
    keep: bool,
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: the shim passes the FMU's NUL-terminated strings (or its own formatted
    // buffer), valid for the duration of this callback; null was handled above.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// The sink the C shim calls with each formatted message.
unsafe extern "C" fn sink(
    user: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // A panic must not unwind into C: catch it and drop the message.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `user` is the `LogState` boxed in the `InstanceLog` whose `LogEnv` the FMU
        // was given; the instance is freed before the `InstanceLog` is dropped.
        let state = unsafe { &*(user as *const LogState) };
        let category = text(category);
        let message = text(message);
        let status = ffi::status_name(status);
        let line = if category.is_empty() {
            format!("{status}: {message}")
        } else {
            format!("{status} [{category}]: {message}")
        };
        state.push(line);
    }));
}

impl InstanceLog {
    /// A sink for instance `name`.
    pub(crate) fn new(name: &str, verbose: bool) -> InstanceLog {
        let state = NonNull::from(Box::leak(Box::new(LogState {
            name: name.to_owned(),
            verbose,
            lines: Mutex::new(VecDeque::with_capacity(LOG_LINES)),
            count: AtomicU64::new(0),
        })));
        let env = NonNull::from(Box::leak(Box::new(LogEnv::new(sink, state.as_ptr().cast()))));
        let (allocate, free) = ffi::memory_callbacks();
        let callbacks = NonNull::from(Box::leak(Box::new(CallbackFunctions {
            logger: Some(fmi2_sys::logger::LOGGER),
            allocate_memory: Some(allocate),
            free_memory: Some(free),
            step_finished: None,
            component_environment: env.as_ptr().cast(),
        })));
        InstanceLog {
            state,
            env,
            callbacks,
            keep: false,
        }
    }

    fn state(&self) -> &LogState {
        // SAFETY: `state` came from `Box::leak` in `new` and is freed only in `drop`; the
        // sink accesses it through shared references too (a Mutex and an atomic).
        unsafe { self.state.as_ref() }
    }

    /// The callbacks struct to pass to `fmi2Instantiate` (valid while `self` lives).
    pub(crate) fn callbacks(&self) -> *const CallbackFunctions {
        self.callbacks.as_ptr()
    }

    /// Lines received so far (a mark for [`InstanceLog::since`]).
    pub(crate) fn mark(&self) -> u64 {
        self.state().count.load(Ordering::Acquire)
    }

    /// The kept lines received after `mark`.
    pub(crate) fn since(&self, mark: u64) -> Vec<String> {
        let state = self.state();
        let lines = state.lines.lock().unwrap_or_else(|e| e.into_inner());
        let total = state.count.load(Ordering::Acquire);
        let new = usize::try_from(total.saturating_sub(mark)).unwrap_or(usize::MAX);
        let skip = lines.len().saturating_sub(new);
        lines.iter().skip(skip).cloned().collect()
    }

    /// The kept lines, oldest first.
    pub(crate) fn lines(&self) -> Vec<String> {
        self.since(0)
    }

    /// Adds a line of the importer's own (e.g. "fmi2DoStep returned Warning").
    pub(crate) fn note(&self, line: String) {
        self.state().push(format!("(tern) {line}"));
    }

    /// Keeps the allocations alive forever (they leak when this value is dropped): used when
    /// an instance cannot be freed (after `fmi2Fatal`), because the FMU may still hold
    /// pointers into them.
    pub(crate) fn keep_forever(&mut self) {
        self.keep = true;
    }
}

impl Drop for InstanceLog {
    fn drop(&mut self) {
        if self.keep {
            return;
        }
        // SAFETY: the three pointers came from `Box::leak` in `new` and are freed exactly
        // once, here; the owner frees the FMU instance (the only other user) before
        // dropping this value.
        unsafe {
            drop(Box::from_raw(self.callbacks.as_ptr()));
            drop(Box::from_raw(self.env.as_ptr()));
            drop(Box::from_raw(self.state.as_ptr()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shim_lines_are_kept_and_bounded() {
        let log = InstanceLog::new("i", false);
        // SAFETY: the callbacks struct and its environment are alive; "%s" with a C string.
        unsafe {
            let cb = &*log.callbacks();
            let logger = cb.logger.unwrap();
            for i in 0..25 {
                let msg = std::ffi::CString::new(format!("line {i}")).unwrap();
                logger(
                    cb.component_environment,
                    c"i".as_ptr(),
                    3,
                    c"logStatusError".as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                );
            }
        }
        let lines = log.lines();
        assert_eq!(lines.len(), LOG_LINES);
        assert_eq!(lines[0], "Error [logStatusError]: line 5");
        assert_eq!(lines[LOG_LINES - 1], "Error [logStatusError]: line 24");
        let mark = log.mark();
        log.note("x".into());
        assert_eq!(log.since(mark), ["(tern) x"]);
        assert_eq!(log.since(log.mark()), Vec::<String>::new());
    }
}
