//! Native mode (`--native`): the FMU's Rust model (an `fmi2_slave::Model`) linked into the
//! orchestrator and driven through its variable table with the same value references, so
//! the results equal the FMI run's bit for bit while skipping the C ABI.
//!
//! A registry maps a modelIdentifier to a native constructor. The FMU file is still
//! imported (its modelDescription drives validation), and the linked model must have the
//! FMU's GUID (fmi2-slave derives it from the variable table), so native and FMI mode run
//! the same model.

use std::path::PathBuf;
use std::sync::RwLock;

use anyhow::{Result, bail};
use fmi2_slave::{Experiment, Model, StepError, Table, Value};

use crate::fmu::Fmu;
use crate::slave::{Failure, Slave, Status};

type Constructor = fn(&Fmu, &str) -> Result<Box<dyn Slave>>;

static REGISTRY: RwLock<Vec<(&'static str, Constructor)>> = RwLock::new(Vec::new());

/// Makes model `M` available to native mode under its modelIdentifier.
pub fn register<M: Model>() {
    let mut r = REGISTRY.write().expect("registry lock");
    if !r.iter().any(|(id, _)| *id == M::MODEL_IDENTIFIER) {
        r.push((M::MODEL_IDENTIFIER, NativeSlave::<M>::create));
    }
}

/// The modelIdentifiers native mode can run.
pub fn registered() -> Vec<&'static str> {
    REGISTRY
        .read()
        .expect("registry lock")
        .iter()
        .map(|(id, _)| *id)
        .collect()
}

pub fn instantiate(fmu: &Fmu, name: &str) -> Result<Box<dyn Slave>> {
    let id = &fmu.description.model_identifier;
    let found = REGISTRY
        .read()
        .expect("registry lock")
        .iter()
        .find(|(i, _)| i == id)
        .map(|(_, c)| *c);
    match found {
        Some(c) => c(fmu, name),
        None => {
            let known = registered();
            bail!(
                "--native: no native model for modelIdentifier `{id}` ({}); linked models: {}",
                fmu.path.display(),
                if known.is_empty() {
                    "none".to_string()
                } else {
                    known.join(", ")
                }
            )
        }
    }
}

/// A Rust model behind the [`Slave`] interface.
pub struct NativeSlave<M: Model> {
    name: String,
    model: M,
    table: Table<M>,
    by_vr: Vec<u32>,
    resources: Option<PathBuf>,
    experiment: Experiment,
}

impl<M: Model> NativeSlave<M> {
    fn create(fmu: &Fmu, name: &str) -> Result<Box<dyn Slave>> {
        let table = M::variables();
        let guid = fmi2_slave::guid_of::<M>(&table);
        if guid != fmu.description.guid {
            bail!(
                "--native: the linked model `{}` has GUID {guid}, the FMU {} has {}: the FMU was built from other code",
                M::MODEL_IDENTIFIER,
                fmu.path.display(),
                fmu.description.guid
            );
        }
        let mut by_vr = Vec::new();
        for (i, v) in table.vars.iter().enumerate() {
            let vr = v.value_reference as usize;
            if by_vr.len() <= vr {
                by_vr.resize(vr + 1, u32::MAX);
            }
            by_vr[vr] = i as u32;
        }
        let resources = Some(fmu.unpacked().join("resources"));
        let mut model = M::new();
        if let Err(e) = model.instantiated(resources.as_deref()) {
            bail!(
                "cannot instantiate `{name}` (native {}): {e}",
                M::MODEL_IDENTIFIER
            );
        }
        Ok(Box::new(NativeSlave {
            name: name.to_string(),
            model,
            table,
            by_vr,
            resources,
            experiment: Experiment {
                start_time: 0.0,
                stop_time: None,
                tolerance: None,
            },
        }))
    }

    fn error(&self, message: String) -> Failure {
        crate::fmu_log::push(&self.name, log::Level::Error, message);
        Failure::Error
    }

    fn var(&self, vr: u32) -> std::result::Result<usize, Failure> {
        match self.by_vr.get(vr as usize) {
            Some(&i) if i != u32::MAX => Ok(i as usize),
            _ => Err(self.error(format!("unknown value reference {vr}"))),
        }
    }
}

impl<M: Model> Slave for NativeSlave<M> {
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        self.experiment = Experiment {
            start_time: start,
            stop_time: stop,
            tolerance,
        };
        Ok(())
    }
    fn enter_initialization_mode(&mut self) -> Status {
        Ok(())
    }
    fn exit_initialization_mode(&mut self) -> Status {
        let e = self.experiment;
        self.model
            .exit_initialization(&e)
            .map_err(|e| self.error(format!("exit_initialization: {e}")))
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        for (vr, out) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Real { lens, .. } => *out = *lens(&mut self.model, v.index),
                _ => return Err(self.error(format!("value reference {vr} is not a Real"))),
            }
        }
        Ok(())
    }
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        for (vr, out) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Integer { lens, .. } => *out = *lens(&mut self.model, v.index),
                Value::Enumeration { get, .. } => *out = get(&mut self.model, v.index),
                _ => return Err(self.error(format!("value reference {vr} is not an Integer"))),
            }
        }
        Ok(())
    }
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Status {
        for (vr, out) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Boolean { lens } => *out = i32::from(*lens(&mut self.model, v.index)),
                _ => return Err(self.error(format!("value reference {vr} is not a Boolean"))),
            }
        }
        Ok(())
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        for (vr, x) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Real { lens, .. } => *lens(&mut self.model, v.index) = *x,
                _ => return Err(self.error(format!("value reference {vr} is not a Real"))),
            }
        }
        Ok(())
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        for (vr, x) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Integer { lens, .. } => *lens(&mut self.model, v.index) = *x,
                Value::Enumeration { set, .. } => set(&mut self.model, v.index, *x),
                _ => return Err(self.error(format!("value reference {vr} is not an Integer"))),
            }
        }
        Ok(())
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        for (vr, x) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::Boolean { lens } => *lens(&mut self.model, v.index) = *x != 0,
                _ => return Err(self.error(format!("value reference {vr} is not a Boolean"))),
            }
        }
        Ok(())
    }
    fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Status {
        for (vr, x) in vrs.iter().zip(values) {
            let v = &self.table.vars[self.var(*vr)?];
            match &v.value {
                Value::String { lens } => *lens(&mut self.model, v.index) = x.clone(),
                _ => return Err(self.error(format!("value reference {vr} is not a String"))),
            }
        }
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Status {
        match self.model.do_step(t, h) {
            Ok(()) => Ok(()),
            Err(StepError::Discard(m) | StepError::Terminate(m)) => {
                crate::fmu_log::push(
                    &self.name,
                    log::Level::Trace,
                    format!("do_step({t}, {h}): {m}"),
                );
                Err(Failure::Discard)
            }
            Err(StepError::Error(m)) => Err(self.error(format!("do_step({t}, {h}): {m}"))),
        }
    }
    fn terminate(&mut self) -> Status {
        self.model.terminate();
        Ok(())
    }
    fn reset(&mut self) -> Status {
        let mut model = M::new();
        match model.instantiated(self.resources.as_deref()) {
            Ok(()) => {
                self.model = model;
                Ok(())
            }
            Err(e) => Err(self.error(format!("reset: {e}"))),
        }
    }
}
