//! Integrators (fixed-step RK4, adaptive DOP853 with dense output) and rigid-body dynamics.
