//! Measured signals (thesis ch. 6): Welch spectra and principal components of recordings, FRF
//! estimation (H1/H2, coherence) and run-up order tracking.

pub mod common;

kinds!(spectra, pca, frf_estimate, run_up, condition_monitoring);
