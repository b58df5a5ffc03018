use thiserror::Error;

/// What can go wrong in the plant. Every variant names the variable (as the FMU calls it) and
/// the value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlantError {
    #[error("{name} = {value} is invalid: {why}")]
    InvalidParameter {
        name: String,
        value: f64,
        why: String,
    },
    #[error("input {name} = {value} is not finite")]
    NonFiniteInput { name: String, value: f64 },
    #[error("the integration diverged at t = {t} s: {name} = {value} is beyond physical bounds")]
    Diverged { t: f64, name: String, value: f64 },
    /// An output came out non-finite (e.g. a sensor noise or surface offset so large that
    /// the force overflows): the step (or `Plant::new`) fails instead of reporting it.
    #[error(
        "output {name} = {value} at t = {t} s is not finite: the parameters or inputs drive the plant beyond its numeric range"
    )]
    NonFiniteOutput { t: f64, name: String, value: f64 },
    #[error("step size h = {0} must be finite and > 0")]
    BadStep(f64),
    #[error("robot model: {0}")]
    Model(#[from] panda::PandaError),
}

impl From<contact::ContactError> for PlantError {
    fn from(e: contact::ContactError) -> Self {
        let contact::ContactError::Invalid { name, value, why } = e;
        PlantError::InvalidParameter {
            name,
            value,
            why: why.to_string(),
        }
    }
}
