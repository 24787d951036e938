//! Identification (thesis ch. 4–5): modal parameters and bearing stiffness from measured FRFs, pLSCF
//! identification with stabilisation, the MAC, parameter fits, and validation against the model.

pub mod common;
pub mod correlation;

kinds!(modal_parameters, bearing_stiffness, modal_identification, mac, fit, validation);
