//! The reports of the experiments ([`crate::experiments`]) as JSON and as text; their
//! pictures are in [`crate::io::svg`].

pub mod compare;
pub mod gadget;
pub mod reproduce;
pub mod scaling;
