//! Criterion benchmark `panda` (placeholder, filled below).
fn main() {}
