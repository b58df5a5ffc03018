//! Hybrid impedance/admittance switching control law (Formenti et al. 2022).
