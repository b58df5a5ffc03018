//! [`Scalar`]: one typed FMI 2.0 value, the value of a `start` attribute or of an
//! fmi2Set<Type> call. Shared by the exporter's conformance harness and by importers (the
//! orchestrator's model descriptions and start values), so that the four cases are written
//! once.

use std::fmt;

/// A typed FMI 2.0 value. Enumerations are fmi2Integer values.
#[derive(Clone, Debug, PartialEq)]
pub enum Scalar {
    Real(f64),
    /// Integer or Enumeration.
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// As in a modelDescription or a TOML file: numbers in Rust's shortest form, booleans
/// `true`/`false`, strings quoted (with Rust's escapes).
impl fmt::Display for Scalar {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Scalar::Real(x) => write!(f, "{x}"),
            Scalar::Integer(i) => write!(f, "{i}"),
            Scalar::Boolean(b) => write!(f, "{b}"),
            Scalar::String(s) => write!(f, "{s:?}"),
        }
    }
}

impl From<f64> for Scalar {
    fn from(x: f64) -> Self {
        Scalar::Real(x)
    }
}
impl From<i32> for Scalar {
    fn from(x: i32) -> Self {
        Scalar::Integer(x)
    }
}
impl From<bool> for Scalar {
    fn from(x: bool) -> Self {
        Scalar::Boolean(x)
    }
}
impl From<&str> for Scalar {
    fn from(x: &str) -> Self {
        Scalar::String(x.to_string())
    }
}
impl From<String> for Scalar {
    fn from(x: String) -> Self {
        Scalar::String(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn displays_like_a_start_attribute() {
        let shown: Vec<String> = [
            Scalar::from(0.5),
            Scalar::from(-3),
            Scalar::from(true),
            Scalar::from("a \"b\""),
        ]
        .iter()
        .map(Scalar::to_string)
        .collect();
        assert_eq!(shown, ["0.5", "-3", "true", "\"a \\\"b\\\"\""]);
    }
}
