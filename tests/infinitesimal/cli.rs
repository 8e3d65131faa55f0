//! `apart partition --motion infinitesimal`: the JSON contract, exit codes, one-line errors.
