//! steinitz-dual
