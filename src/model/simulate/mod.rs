//! Simulated measurements: what a test on the model would record — a hammer test (impacts and the
//! responses), a run-up (a swept-speed response with its tacho) and synthetic signals (sources mixed into
//! channels). The spec's `recordings:` ask for them; the file loader never simulates.

pub mod hammer;
pub mod instruments;
pub mod runup;
pub mod sensors;
pub mod signals;
