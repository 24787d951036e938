//! Modal analysis (thesis ch. 3): natural frequencies and mode shapes of the gear in the fixed or rotating
//! frame, the two frames compared, and the sensitivity of the frequencies to the parameters.

kinds!(modal, frame_comparison, sensitivity);
