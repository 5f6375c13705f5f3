//! steinitz-realize (to be written)
