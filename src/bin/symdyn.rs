//! The `symdyn` command line: generate, eval, stats, export (see README.md).

use std::process::ExitCode;
use symdyn::cli;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match cli::run(&args) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("symdyn: {e}");
            ExitCode::from(2)
        }
    }
}
