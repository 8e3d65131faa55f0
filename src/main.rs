//! The `apart` binary: parse, call [`apart::cli::run`], map to an exit code.

use std::process::ExitCode;

fn main() -> ExitCode {
    match apart::cli::run(std::env::args_os()) {
        Ok(outcome) => ExitCode::from(outcome.code()),
        Err(e) => {
            eprintln!("apart: {e}");
            ExitCode::from(2)
        }
    }
}
