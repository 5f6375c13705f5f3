//! steinitz-io
