//! Variable-stiffness contact environment and force sensor.
