//! Hand-built packets.
