//! Sidon sequences.
