use thiserror::Error;

/// Invalid environment or sensor parameters; each names the parameter (as the FMU calls it)
/// and the offending value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ContactError {
    #[error("{name} = {value} is invalid: {why}")]
    Invalid {
        name: String,
        value: f64,
        why: &'static str,
    },
}

impl ContactError {
    pub(crate) fn invalid(name: impl Into<String>, value: f64, why: &'static str) -> Self {
        Self::Invalid {
            name: name.into(),
            value,
            why,
        }
    }
}
