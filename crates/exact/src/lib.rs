//! steinitz-exact
