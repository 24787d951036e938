//! Response (thesis ch. 4–5): receptances of the gear at a speed, and the forced response to the
//! transmission error of the meshes.

pub mod common;

kinds!(frf, forced_response);
