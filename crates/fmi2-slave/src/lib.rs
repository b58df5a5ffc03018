//! Generic FMI 2.0 Co-Simulation slave (exporter) layer.
