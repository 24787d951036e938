//! Control (thesis ch. 7): pole assignment by the receptance method, and actuator arrangements
//! compared on effort.

pub mod common;

kinds!(pole_placement, actuator_comparison);
