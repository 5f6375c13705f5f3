//! steinitz-render
