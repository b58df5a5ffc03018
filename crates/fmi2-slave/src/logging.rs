//! Logging through the environment's callback (FMI 2.0.4 sections 2.1.5 and 2.2.4).
//!
//! The logger's `message` argument is a printf format; we always pass `"%s"` and the text
//! as its argument, so a `%` in a message is harmless. `#` starts a variable reference in
//! the FMI logger syntax (`#r12#`), so a literal `#` is escaped as `##`.
//!
//! Messages with status Warning, Discard, Error and Fatal are always forwarded: they explain
//! a return status. Debug messages (status OK, category `logCalls`) are forwarded only while
//! debug logging is on (`loggingOn` of `fmi2Instantiate`, or `fmi2SetDebugLogging`). With an
//! explicit category list, Warning and Discard messages are filtered by their category too.

use std::ffi::{CString, c_char};

use crate::ffi::{CallbackFunctions, Status};

/// The declared `LogCategories` (name, description).
pub const CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "messages of calls that return fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "messages of calls that return fmi2Discard",
    ),
    ("logStatusError", "messages of calls that return fmi2Error"),
    ("logStatusFatal", "messages of calls that return fmi2Fatal"),
    ("logCalls", "debug: every FMI call with its arguments"),
    ("logAll", "all of the above"),
];

const LOG_CALLS: usize = 4;

/// The per-instance logger: a copy of the callbacks, the instance name and the switches.
pub struct Logger {
    callbacks: CallbackFunctions,
    instance_name: CString,
    debug: bool,
    /// Enabled flags for the first five categories.
    enabled: [bool; 5],
}

// SAFETY: the callbacks are plain C function pointers and the environment pointer is only
// passed back to them; FMI lets an instance be used from any thread (one at a time).
unsafe impl Send for Logger {}

/// `#` -> `##`, NUL -> `\0`.
pub fn escape(message: &str) -> CString {
    let mut s = String::with_capacity(message.len() + 8);
    for c in message.chars() {
        match c {
            '#' => s.push_str("##"),
            '\0' => s.push_str("\\0"),
            c => s.push(c),
        }
    }
    CString::new(s).expect("NUL bytes were replaced")
}

fn category_of(status: Status) -> usize {
    match status {
        Status::Warning => 0,
        Status::Discard => 1,
        Status::Error => 2,
        Status::Fatal => 3,
        Status::Ok | Status::Pending => LOG_CALLS,
    }
}

impl Logger {
    pub fn new(callbacks: CallbackFunctions, instance_name: &str, debug: bool) -> Self {
        Logger {
            callbacks,
            instance_name: escape(instance_name),
            debug,
            enabled: [true; 5],
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Whether a debug message would be forwarded (to skip formatting it otherwise).
    pub fn debug_enabled(&self) -> bool {
        self.debug && self.enabled[LOG_CALLS] && self.callbacks.logger.is_some()
    }

    /// Forward `message` with `status` under the status's category.
    pub fn log(&self, status: Status, message: &str) {
        let cat = category_of(status);
        let forward = match status {
            Status::Error | Status::Fatal => true,
            Status::Warning | Status::Discard => !self.debug || self.enabled[cat],
            Status::Ok | Status::Pending => self.debug && self.enabled[cat],
        };
        if forward {
            self.emit(status, CATEGORIES[cat].0, message);
        }
    }

    /// A debug message (category `logCalls`), formatted only when it will be forwarded.
    pub fn debug(&self, message: impl FnOnce() -> String) {
        if self.debug_enabled() {
            self.emit(Status::Ok, CATEGORIES[LOG_CALLS].0, &message());
        }
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let category = CString::new(category).expect("category names have no NUL");
        let message = escape(message);
        // SAFETY: the callback was given by the environment for this purpose; every string
        // argument is NUL-terminated and outlives the call.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.instance_name.as_ptr(),
                status as u32,
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr() as *const c_char,
            );
        }
    }

    /// `fmi2SetDebugLogging` (section 2.1.5): `categories` empty = all categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut enabled = [categories.is_empty(); 5];
        for c in categories {
            match CATEGORIES.iter().position(|(name, _)| name == c) {
                Some(5) => enabled = [true; 5],
                Some(i) => enabled[i] = true,
                None => {
                    let known: Vec<&str> = CATEGORIES.iter().map(|c| c.0).collect();
                    return Err(format!(
                        "fmi2SetDebugLogging: unknown log category `{c}` (declared: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        self.debug = on;
        if on {
            self.enabled = enabled;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn logger() -> Logger {
        let cb = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        Logger::new(cb, "i", false)
    }

    #[test]
    fn hash_is_escaped() {
        assert_eq!(escape("a#r1# 100%").to_str().unwrap(), "a##r1## 100%");
        assert_eq!(escape("nul\0").to_str().unwrap(), "nul\\0");
    }

    #[test]
    fn categories() {
        let mut l = logger();
        assert!(!l.debug_enabled());
        l.set_debug_logging(true, &["logCalls"]).unwrap();
        assert_eq!(l.enabled, [false, false, false, false, true]);
        l.set_debug_logging(true, &["logAll"]).unwrap();
        assert_eq!(l.enabled, [true; 5]);
        l.set_debug_logging(true, &["logStatusWarning"]).unwrap();
        assert_eq!(l.enabled, [true, false, false, false, false]);
        assert!(
            l.set_debug_logging(true, &["nope"])
                .unwrap_err()
                .contains("unknown log category `nope`")
        );
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.debug);
    }
}
