use std::process::ExitCode;

fn main() -> ExitCode {
    certify_grasp::cli::run()
}
