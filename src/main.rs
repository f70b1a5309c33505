//! The `splinefig` command. Everything it does is the library's `cli` module (the Python
//! wheel's `splinefig` command runs the same code).

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(splinefig::cli::run_args(std::env::args_os()))
}
