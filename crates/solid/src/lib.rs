//! steinitz-solid
