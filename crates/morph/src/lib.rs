//! steinitz-morph (to be written)
