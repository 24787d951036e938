//! Studies: a grid of parameter cases over speed, each run through the registry, summarised as
//! resonance risks and margins.

mod inner;
kinds!(study);
