//! The `symdyn` command line: generate, stats, eval, export (see README.md).

#[cfg(not(target_family = "wasm"))]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[cfg(not(target_family = "wasm"))]
fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match symdyn::cli::run(&args) {
        Ok(out) => {
            // a closed pipe (symdyn ... | head) is not an error of ours
            use std::io::Write;
            let _ = std::io::stdout().write_all(out.as_bytes());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("symdyn: {e}");
            std::process::ExitCode::from(2)
        }
    }
}

// The command line is native only (it reads files); the wasm build is the library.
#[cfg(target_family = "wasm")]
fn main() {}
