//! The meshes (thesis ch. 4–6): kinematics and mesh frequencies, stability under the time-varying mesh
//! stiffness (Floquet), and the dynamic mesh forces.

pub mod common;

kinds!(kinematics, parametric_stability, mesh_forces);
