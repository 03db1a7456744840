use std::process::ExitCode;

fn main() -> ExitCode {
    restore_default_sigpipe();
    certify_grasp::cli::run()
}

/// Lets a closed pipe end the process quietly (`certify-grasp check P | head -1`), as for
/// other command-line tools, instead of a panic on the next write to stdout.
#[cfg(unix)]
fn restore_default_sigpipe() {
    // SAFETY: setting a signal's disposition to the default has no preconditions; it runs
    // first in main, before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn restore_default_sigpipe() {}
