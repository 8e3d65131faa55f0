//! Contacts from geometry.
