//! The `sdfc` command line: `check`, `compile`, `eval`, `render` and `tasks`.

mod cli;
mod diagnostics;
mod output;
mod render;
mod run;
mod zip;

use std::process::ExitCode;

use clap::Parser;

/// The pipeline recurses over the scene; run it on a thread with a generous stack so that
/// even the deepest scene the parser accepts never overflows.
const STACK_BYTES: usize = 256 << 20;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    let worker = std::thread::Builder::new()
        .stack_size(STACK_BYTES)
        .spawn(move || run::run(args));
    match worker.map(|h| h.join()) {
        Ok(Ok(Ok(()))) => ExitCode::SUCCESS,
        Ok(Ok(Err(failure))) => {
            failure.report();
            ExitCode::from(1)
        }
        _ => {
            eprintln!(
                "error: internal compiler error (the worker thread stopped); please report this with the scene file"
            );
            ExitCode::from(1)
        }
    }
}
