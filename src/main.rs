use std::process::ExitCode;

// Fewer page faults and freed memory reused: see `ProgramAllocator`.
#[global_allocator]
static ALLOC: cempack::alloc::ProgramAllocator = cempack::alloc::ProgramAllocator;

fn main() -> ExitCode {
    restore_default_sigpipe();
    let cli = match cempack::cli::parse_args(std::env::args_os()) {
        Ok(cli) => cli,
        // --help and --version print (to stdout) and exit 0; clap does that.
        Err(e) if !cempack::cli::is_usage_error(&e) => e.exit(),
        Err(e) => {
            eprintln!("error: {}", cempack::cli::one_line(&e));
            return ExitCode::from(2);
        }
    };
    match cempack::cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // One line, whatever the message carries (paths and parser messages may hold
            // newlines).
            eprintln!("error: {}", e.to_string().replace(['\n', '\r'], " "));
            ExitCode::from(2)
        }
    }
}

/// `cempack states | head`: when the reader of stdout goes away, end quietly as Unix filters
/// do (killed by SIGPIPE) instead of panicking in `println!` on EPIPE. Rust's runtime ignores
/// SIGPIPE by default; this puts the default action back before anything is written.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any other thread exists; SIG_DFL is a valid
    // disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
