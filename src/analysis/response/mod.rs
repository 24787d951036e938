//! Response (thesis ch. 4–5): receptances of the gear at a speed, and the forced response to the
//! transmission error of the meshes.

kinds!(frf, forced_response);
