//! Gear trains: the modes of a whole train with where each mode's energy sits, its Campbell diagram over
//! the input speed with every mesh's and member's excitation, its kinematics, and its steady response to
//! every mesh's transmission error.

pub mod common;
kinds!(train_modal, train_campbell, train_kinematics, train_forced_response);
