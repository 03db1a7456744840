use std::process::ExitCode;

fn main() -> ExitCode {
    restore_default_sigpipe();
    quiet_float_solver_panics();
    certify_grasp::cli::run()
}

/// The float solver (microlp, a hint and the float planner only) can panic on badly scaled
/// LPs; those panics are caught and the solve reported as failed, so their messages are not
/// printed. Every other panic is reported as usual.
fn quiet_float_solver_panics() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !certify_grasp::float::plan::in_float_solve() {
            default(info);
        }
    }));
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
