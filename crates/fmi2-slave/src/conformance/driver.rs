//! The raw driver: every FMI 2.0 Co-Simulation function of a loaded library through
//! libloading, with a logger that records the messages of each instance.
//!
//! The methods take the `fmi2Component` and `fmi2FMUstate` pointers as a C importer holds
//! them and hand them to the FMU unchecked, on purpose: the tests pass NULL, freed and
//! foreign pointers to check that the FMU refuses them. So they are safe to call only with
//! an FMU built by this layer (which validates every pointer it is given); this is a test
//! driver, not an importer.
#![allow(non_snake_case, clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::Path;
use std::sync::Mutex;

use crate::ffi::{CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2String};

/// One logged message.
#[derive(Clone, Debug)]
pub struct Logged {
    /// The `fmi2Status` the message was logged with.
    pub status: u32,
    pub category: String,
    pub message: String,
}

/// Messages logged by one instance (its `componentEnvironment`).
#[derive(Default)]
pub struct Log(pub Mutex<Vec<Logged>>);

impl Log {
    /// The messages logged so far (and forgets them).
    pub fn take(&self) -> Vec<Logged> {
        std::mem::take(&mut *self.0.lock().unwrap())
    }
}

/// The logger, defined with the one extra argument our layer passes (`"%s"`, message):
/// on x86_64 System V a variadic call with these register arguments reaches it unchanged.
unsafe extern "C" fn record(
    env: *mut c_void,
    _name: fmi2String,
    status: c_uint,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    let format = unsafe { CStr::from_ptr(format) }.to_string_lossy();
    assert_eq!(
        format, "%s",
        "messages must be passed as an argument of a \"%s\" format"
    );
    let message = unsafe { CStr::from_ptr(arg) }
        .to_string_lossy()
        .into_owned();
    let category = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    log.0.lock().unwrap().push(Logged {
        status,
        category,
        message,
    });
}

type F0 = unsafe extern "C" fn(fmi2Component) -> c_uint;

/// A loaded FMU library; each method resolves its FMI function by name and calls it with
/// the arguments as given (no checks: the point is to drive the library exactly as a C
/// importer would, including with wrong call sequences).
pub struct Lib {
    pub lib: libloading::Library,
    /// The `guid` of the library's modelDescription.xml.
    pub guid: String,
}

macro_rules! sym {
    ($self:ident, $name:literal, $t:ty) => {{
        let f: libloading::Symbol<$t> =
            unsafe { $self.lib.get(concat!($name, "\0").as_bytes()) }.expect($name);
        *f
    }};
}

impl Lib {
    /// Loads the FMU library at `path` (a built library, not an archive: see
    /// [`super::Fmu::load`]) and reads its GUID from the modelDescription.xml it describes.
    pub fn load(path: &Path) -> Result<Lib, String> {
        let d = crate::pack::describe(path)?;
        let guid = d
            .model_description
            .split("guid=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .ok_or_else(|| format!("{}: no guid in modelDescription.xml", path.display()))?
            .to_string();
        // SAFETY: an FMU library built with export_fmu! runs no initializers besides std's.
        let lib = unsafe { libloading::Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        Ok(Lib { lib, guid })
    }

    pub fn has(&self, name: &str) -> bool {
        unsafe { self.lib.get::<*const c_void>(name.as_bytes()) }.is_ok()
    }

    /// fmi2Instantiate as CS with this FMU's GUID, recording into `log`.
    pub fn instantiate(&self, log: &Log, logging_on: bool) -> fmi2Component {
        self.instantiate_with(
            log,
            "inst",
            1,
            &self.guid.clone(),
            Some("file:///tmp/resources"),
            logging_on,
        )
    }

    pub fn instantiate_with(
        &self,
        log: &Log,
        name: &str,
        ty: c_uint,
        guid: &str,
        resources: Option<&str>,
        logging_on: bool,
    ) -> fmi2Component {
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let res = resources.map(|r| CString::new(r).unwrap());
        self.instantiate_raw(log, &name, ty, &guid, res.as_deref(), logging_on)
    }

    /// `fmi2Instantiate` with the strings as C strings (any bytes but NUL, also not UTF-8).
    pub fn instantiate_raw(
        &self,
        log: &Log,
        name: &CStr,
        ty: c_uint,
        guid: &CStr,
        res: Option<&CStr>,
        logging_on: bool,
    ) -> fmi2Component {
        let callbacks = CallbackFunctions {
            logger: Some(unsafe {
                std::mem::transmute::<
                    *const (),
                    unsafe extern "C" fn(
                        *mut c_void,
                        fmi2String,
                        c_uint,
                        fmi2String,
                        fmi2String,
                        ...
                    ),
                >(record as *const ())
            }),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: log as *const Log as *mut c_void,
        };
        let f = sym!(
            self,
            "fmi2Instantiate",
            unsafe extern "C" fn(
                fmi2String,
                c_uint,
                fmi2String,
                fmi2String,
                *const CallbackFunctions,
                c_int,
                c_int,
            ) -> fmi2Component
        );
        unsafe {
            f(
                name.as_ptr(),
                ty,
                guid.as_ptr(),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &callbacks,
                0,
                c_int::from(logging_on),
            )
        }
    }

    pub fn free(&self, c: fmi2Component) {
        let f = sym!(
            self,
            "fmi2FreeInstance",
            unsafe extern "C" fn(fmi2Component)
        );
        unsafe { f(c) }
    }

    pub fn call0(&self, name: &str, c: fmi2Component) -> u32 {
        let f: libloading::Symbol<F0> = unsafe { self.lib.get(name.as_bytes()) }.expect(name);
        unsafe { f(c) }
    }

    pub fn setup(&self, c: fmi2Component, start: f64, stop: Option<f64>) -> u32 {
        let f = sym!(
            self,
            "fmi2SetupExperiment",
            unsafe extern "C" fn(fmi2Component, c_int, f64, f64, c_int, f64) -> c_uint
        );
        unsafe {
            f(
                c,
                0,
                0.0,
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// `fmi2SetupExperiment` with every argument (`None`: not defined).
    pub fn setup_with(
        &self,
        c: fmi2Component,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> u32 {
        let f = sym!(
            self,
            "fmi2SetupExperiment",
            unsafe extern "C" fn(fmi2Component, c_int, f64, f64, c_int, f64) -> c_uint
        );
        unsafe {
            f(
                c,
                c_int::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                c_int::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// The getter `name` (`fmi2GetReal`, ...) with raw pointers (NULL allowed).
    pub fn get_raw(
        &self,
        name: &str,
        c: fmi2Component,
        vrs: *const u32,
        n: usize,
        out: *mut c_void,
    ) -> u32 {
        let f: libloading::Symbol<
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut c_void) -> c_uint,
        > = unsafe { self.lib.get(name.as_bytes()) }.expect(name);
        unsafe { f(c, vrs, n, out) }
    }

    /// The setter `name` (`fmi2SetReal`, ...) with raw pointers (NULL allowed).
    pub fn set_raw(
        &self,
        name: &str,
        c: fmi2Component,
        vrs: *const u32,
        n: usize,
        values: *const c_void,
    ) -> u32 {
        let f: libloading::Symbol<
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const c_void) -> c_uint,
        > = unsafe { self.lib.get(name.as_bytes()) }.expect(name);
        unsafe { f(c, vrs, n, values) }
    }

    pub fn enter_init(&self, c: fmi2Component) -> u32 {
        self.call0("fmi2EnterInitializationMode", c)
    }
    pub fn exit_init(&self, c: fmi2Component) -> u32 {
        self.call0("fmi2ExitInitializationMode", c)
    }
    pub fn terminate(&self, c: fmi2Component) -> u32 {
        self.call0("fmi2Terminate", c)
    }
    pub fn reset(&self, c: fmi2Component) -> u32 {
        self.call0("fmi2Reset", c)
    }

    pub fn do_step(&self, c: fmi2Component, t: f64, h: f64) -> u32 {
        let f = sym!(
            self,
            "fmi2DoStep",
            unsafe extern "C" fn(fmi2Component, f64, f64, c_int) -> c_uint
        );
        unsafe { f(c, t, h, 1) }
    }

    pub fn get_real(&self, c: fmi2Component, vrs: &[u32], out: &mut [f64]) -> u32 {
        let f = sym!(
            self,
            "fmi2GetReal",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_real(&self, c: fmi2Component, vrs: &[u32], v: &[f64]) -> u32 {
        let f = sym!(
            self,
            "fmi2SetReal",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_integer(&self, c: fmi2Component, vrs: &[u32], out: &mut [i32]) -> u32 {
        let f = sym!(
            self,
            "fmi2GetInteger",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_integer(&self, c: fmi2Component, vrs: &[u32], v: &[i32]) -> u32 {
        let f = sym!(
            self,
            "fmi2SetInteger",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_boolean(&self, c: fmi2Component, vrs: &[u32], out: &mut [i32]) -> u32 {
        let f = sym!(
            self,
            "fmi2GetBoolean",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_boolean(&self, c: fmi2Component, vrs: &[u32], v: &[i32]) -> u32 {
        let f = sym!(
            self,
            "fmi2SetBoolean",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_string(&self, c: fmi2Component, vrs: &[u32], out: &mut [fmi2String]) -> u32 {
        let f = sym!(
            self,
            "fmi2GetString",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut fmi2String) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }
    }
    pub fn set_string(&self, c: fmi2Component, vrs: &[u32], v: &[&str]) -> u32 {
        let owned: Vec<CString> = v.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        let f = sym!(
            self,
            "fmi2SetString",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const fmi2String) -> c_uint
        );
        unsafe { f(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
    }
    pub fn get_state(&self, c: fmi2Component, s: &mut fmi2FMUstate) -> u32 {
        let f = sym!(
            self,
            "fmi2GetFMUstate",
            unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> c_uint
        );
        unsafe { f(c, s) }
    }
    pub fn set_state(&self, c: fmi2Component, s: fmi2FMUstate) -> u32 {
        let f = sym!(
            self,
            "fmi2SetFMUstate",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> c_uint
        );
        unsafe { f(c, s) }
    }
    pub fn free_state(&self, c: fmi2Component, s: &mut fmi2FMUstate) -> u32 {
        let f = sym!(
            self,
            "fmi2FreeFMUstate",
            unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> c_uint
        );
        unsafe { f(c, s) }
    }
    pub fn state_size(&self, c: fmi2Component, s: fmi2FMUstate, size: &mut usize) -> u32 {
        let f = sym!(
            self,
            "fmi2SerializedFMUstateSize",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> c_uint
        );
        unsafe { f(c, s, size) }
    }
    pub fn serialize(&self, c: fmi2Component, s: fmi2FMUstate, buf: &mut [u8]) -> u32 {
        let f = sym!(
            self,
            "fmi2SerializeFMUstate",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut c_char, usize) -> c_uint
        );
        unsafe { f(c, s, buf.as_mut_ptr() as *mut c_char, buf.len()) }
    }
    pub fn deserialize(&self, c: fmi2Component, buf: &[u8], s: &mut fmi2FMUstate) -> u32 {
        let f = sym!(
            self,
            "fmi2DeSerializeFMUstate",
            unsafe extern "C" fn(fmi2Component, *const c_char, usize, *mut fmi2FMUstate) -> c_uint
        );
        unsafe { f(c, buf.as_ptr() as *const c_char, buf.len(), s) }
    }
    pub fn set_debug_logging(&self, c: fmi2Component, on: bool, cats: &[&str]) -> u32 {
        let owned: Vec<CString> = cats.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        let f = sym!(
            self,
            "fmi2SetDebugLogging",
            unsafe extern "C" fn(fmi2Component, c_int, usize, *const fmi2String) -> c_uint
        );
        unsafe { f(c, c_int::from(on), ptrs.len(), ptrs.as_ptr()) }
    }
    pub fn status(&self, name: &str, c: fmi2Component, kind: u32, out: *mut c_void) -> u32 {
        let f: libloading::Symbol<
            unsafe extern "C" fn(fmi2Component, c_uint, *mut c_void) -> c_uint,
        > = unsafe { self.lib.get(name.as_bytes()) }.expect(name);
        unsafe { f(c, kind, out) }
    }
}
