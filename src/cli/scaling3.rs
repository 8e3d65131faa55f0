//! The polyhedral half of `apart scaling` (see `scaling.rs`).

use super::Error;
use serde_json::Value;

/// Rows of the polyhedral scaling experiment.
pub fn polyhedral(family: &str, _repeat: usize) -> Result<Vec<Value>, Error> {
    Err(Error::new(format!(
        "scaling --dim 3: no polyhedral family '{family}' yet"
    )))
}
