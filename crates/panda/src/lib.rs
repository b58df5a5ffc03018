//! Franka Emika Panda rigid-body model (Gaz et al., IEEE RA-L 2019).
