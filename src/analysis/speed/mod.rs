//! Speed (thesis ch. 3–4): how the modes move with the carrier speed — the Campbell diagram with its
//! resonance crossings, damping against speed, and the map of the poles.

kinds!(campbell, damping_vs_speed, pole_map);
